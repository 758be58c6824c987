"""Graded tries of lesson ``05-bezier-properties`` (section 7.4.2).

The student writes the hodograph, degree elevation, and the direction in which a curve
leaves its first point (which needs care when control points repeat).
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

NOTEBOOK.function(
    "lesson05-elevate", 2, name="elevate_points",
    reference=lambda points: course.bezier.BezierCurve(points).elevate().control_points,
    cases=_bezier_cases, forbidden=LIBRARY,
    hint="Q_0 = P_0 and Q_(n+1) = P_n; in between Q_i = i/(n+1) P_(i-1) + (1 - i/(n+1)) P_i",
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
    "lesson05-elevate": """\
def elevate_points(points):
    P = np.asarray(points, dtype=float)
    n = len(P) - 1
    Q = np.empty((n + 2, P.shape[1]))
    Q[0], Q[-1] = P[0], P[-1]
    for i in range(1, n + 1):
        Q[i] = i / (n + 1) * P[i - 1] + (1 - i / (n + 1)) * P[i]
    return Q
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
