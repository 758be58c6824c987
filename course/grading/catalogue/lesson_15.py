"""Graded tries of lesson ``15-review`` (the whole chapter, sections 7.7 and 7.8)."""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("15-review", kind="lesson")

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


def _counts(n_points, order):
    if not 2 <= order <= n_points:
        raise ValueError("order: a B-spline of order d needs 2 <= d <= n+1")
    system = course.natural.natural_spline_equations(n_points - 1)
    curve = course.bspline.BSplineCurve(np.zeros((n_points, 2)), order=order)
    return (len(system.unknowns), course.bezier.BezierCurve(np.zeros((n_points, 2))).degree,
            len(curve.knots), curve.degree)


NOTEBOOK.function(
    "lesson13-counts", 2, name="chapter_counts",
    reference=_counts,
    cases=lambda rng: [case(10, 4), case(2, 2), case(5, 3), case(8, 8), case(6, 1),
                       case(4, 5), case(int(rng.integers(3, 30)), 3)],
    forbidden=["course.natural:natural_spline_equations", "course.bezier:BezierCurve",
               "course.bspline:BSplineCurve", "course.bspline:knot_vector"],
    hints=["For n + 1 points: how many cubic pieces does a natural spline have, and how many "
           "coefficients has each? What fixes a Bézier curve's degree, and a B-spline's?",
           "4n unknowns per coordinate; Bézier degree n; n + d + 1 knots and degree d - 1 "
           "for order d; raise ValueError unless 2 <= d <= n + 1"],
    covers=("7.8.4", "7.8.6", "7.8.8"),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson13-which-curve": """\
answer_which_curve = {
    "passes through every point; one linear system for the whole curve": "natural spline",
    "passes through every point; a tangent given at each point": "Hermite spline",
    ("passes through its end points, need not pass through the others; "
     "degree at most number of points - 1"): "Bézier curve",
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
def chapter_counts(n_points, order):
    if not 2 <= order <= n_points:
        raise ValueError("order must satisfy 2 <= d <= n + 1")
    n = n_points - 1
    return (4 * n, n, n + order + 1, order - 1)

# Natural spline: n cubic pieces of 4 coefficients; Bezier: degree n; B-spline: n + d + 1
# knots and degree d - 1, whatever the number of points.
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
