"""Graded tries of lesson ``13-review`` (the whole chapter, sections 7.7 and 7.8)."""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("13-review", kind="lesson")

FAMILIES = ("natural spline", "Hermite spline", "Bézier curve", "B-spline curve")

NOTEBOOK.choice(
    "lesson13-which-curve", 2,
    answer={"passes through every point; one linear system for the whole curve":
            "natural spline",
            "passes through every point; a tangent given at each point": "Hermite spline",
            "passes through its end points, need not pass through the others; "
            "degree at most number of points - 1": "Bézier curve",
            "degree chosen freely; one point moves at most d sections": "B-spline curve"},
    options=FAMILIES,
    hint="Sections 7.3.1, 7.3.2, 7.4.2 and 7.5.2",
    covers=("7.0.1", "7.0.2", "7.0.3", "7.0.4"),
)


def _continue(points, ratio=1.0):
    if ratio <= 0:
        raise ValueError("ratio must be positive: a G1 join keeps the direction")
    points = np.asarray(points, float)
    return np.array([points[-1], points[-1] + ratio * (points[-1] - points[-2])])


def _continue_cases(rng):
    Q = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    cases = [case(Q), case(Q, 0.5), case(Q, 2.0), case(Q[:2]), case(Q, -1.0)]
    cases.append(case(rng.uniform(-3, 3, (4, 3)), float(rng.uniform(0.2, 3))))
    return cases


NOTEBOOK.function(
    "lesson13-join", 2, name="next_two_points",
    reference=_continue, cases=_continue_cases,
    forbidden=["course.bezier:BezierCurve"],
    hint="The next curve starts at P_n; its first leg continues the last leg P_(n-1) P_n, "
         "scaled by ratio (1 for C1 between curves of the same degree)",
    covers=("7.8.6", "7.0.3"),
)


def _counts():
    system = course.natural.natural_spline_equations(9)
    curve = course.bspline.BSplineCurve(np.zeros((8, 2)), order=4)
    return (len(system.unknowns), course.bezier.BezierCurve(np.zeros((6, 2))).degree,
            len(curve.knots), curve.degree)


NOTEBOOK.value(
    "lesson13-counts", 2, expected=_counts,
    hint="(unknowns of one coordinate of a natural spline through 10 points, degree of a "
         "Bézier curve with 6 points, knots and degree of an order-4 B-spline with 8 points)",
    covers=("7.8.4", "7.8.6", "7.8.8"),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson13-which-curve": """\
answer_which_curve = {
    "passes through every point; one linear system for the whole curve": "natural spline",
    "passes through every point; a tangent given at each point": "Hermite spline",
    "passes through its end points, need not pass through the others; degree at most number of points - 1": "Bézier curve",
    "degree chosen freely; one point moves at most d sections": "B-spline curve"}
""",
    "lesson13-join": """\
def next_two_points(points, ratio=1.0):
    if ratio <= 0:
        raise ValueError("ratio must be positive: a G1 join keeps the direction")
    points = np.asarray(points, dtype=float)
    return np.array([points[-1], points[-1] + ratio * (points[-1] - points[-2])])
""",
    "lesson13-counts": """\
answer_counts = (36, 5, 12, 3)

# $4n = 36$ with $n = 9$; $6 - 1 = 5$; $n + d + 1 = 7 + 4 + 1 = 12$ knots and degree
# $d - 1 = 3$.
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
