"""Graded tries of lesson ``05-bezier-properties`` (section 7.4.2).

The student writes the hodograph, the split of a curve at λ by de Casteljau's construction
(its two halves reproduce the curve), and the direction in which a curve leaves its first
point (which needs care when control points repeat).
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("05-bezier-properties", kind="lesson")

LIBRARY = ["course.bezier:BezierCurve"]


def _bezier_cases(rng):
    P = np.array([[0.0, 0.0], [1.0, 3.0], [3.0, 3.5], [4.5, 1.0], [6.0, 2.5]])
    cases = [case(P[:2]), case(P[:3]), case(P)]
    for n_points, dim in ((4, 3), (7, 2)):
        cases.append(case(rng.uniform(-4, 4, (n_points, dim))))
    return cases


NOTEBOOK.function(
    "lesson05-hodograph", 2, name="hodograph_points",
    reference=lambda points: course.bezier.BezierCurve(points).derivative().control_points,
    cases=_bezier_cases, forbidden=LIBRARY,
    hint="n points for a curve of degree n: n (P_(i+1) - P_i), i = 0 ... n-1",
    covers=("7.8.6", "7.0.3"),
)

def _split(points, lam):
    left, right = course.bezier.BezierCurve(points).split(lam)
    return left.control_points, right.control_points


def _split_cases(rng):
    P = np.array([[0.0, 0.0], [1.0, 3.0], [3.0, 3.5], [4.5, 1.0], [6.0, 2.5]])
    cases = [case(P, 0.4), case(P, 0.5), case(P[:2], 0.25), case(P, 0.9)]
    for n_points, dim in ((4, 3), (7, 2)):
        cases.append(case(rng.uniform(-4, 4, (n_points, dim)), float(rng.uniform(0.1, 0.9))))
    return cases


NOTEBOOK.function(
    "lesson05-split", 3, name="split_points",
    reference=_split, cases=_split_cases, forbidden=LIBRARY,
    hints=["Run de Casteljau's construction at lam and keep every level, not only the last "
           "point: each level has one point fewer",
           "The left half's points are the first point of each level (top to bottom), the "
           "right half's the last point of each level from the bottom level up"],
    covers=("7.8.6", "7.0.3"),
)


def _start_direction(points):
    points = np.asarray(points, float)
    for point in points[1:]:
        leg = point - points[0]
        if np.linalg.norm(leg) > 1e-12:
            return leg / np.linalg.norm(leg)
    raise ValueError("points: all control points coincide, the curve is a single point")


def _direction_cases(rng):
    P = np.array([[0.0, 0.0], [1.0, 3.0], [3.0, 3.5], [4.5, 1.0], [6.0, 2.5]])
    cases = [case(P), case(np.vstack([P[:1], P])),                      # P_0 repeated
             case(np.vstack([P[:1], P[:1], P])),                        # repeated twice
             case(np.array([[1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 4.0, 5.0]])),
             case(np.array([[2.0, 2.0], [2.0, 2.0]]))]                   # no direction
    cases.append(case(rng.uniform(-4, 4, (5, 3))))
    return cases


NOTEBOOK.function(
    "lesson05-start-direction", 2, name="start_direction",
    reference=_start_direction, cases=_direction_cases, forbidden=LIBRARY,
    hint="Property (c) needs P_1 != P_0: walk on to the first point that differs from P_0, "
         "and raise ValueError if there is none",
    covers=("7.8.6",),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson05-start-direction": """\
def start_direction(points):
    points = np.asarray(points, dtype=float)
    for point in points[1:]:
        leg = point - points[0]
        if np.linalg.norm(leg) > 1e-12:
            return leg / np.linalg.norm(leg)
    raise ValueError("all control points coincide: the curve has no direction")
""",
    "lesson05-hodograph": """\
def hodograph_points(points):
    points = np.asarray(points, dtype=float)
    n = len(points) - 1
    return n * (points[1:] - points[:-1])
""",
    "lesson05-split": """\
def split_points(points, lam):
    level = np.asarray(points, dtype=float)
    left, right = [level[0]], [level[-1]]
    while len(level) > 1:
        level = (1 - lam) * level[:-1] + lam * level[1:]     # one de Casteljau level
        left.append(level[0])
        right.append(level[-1])
    return np.array(left), np.array(right[::-1])

# Check the halves: left(mu) = P(lam mu) and right(mu) = P(lam + (1 - lam) mu).
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
