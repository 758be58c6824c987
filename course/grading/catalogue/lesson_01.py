"""Graded tries of lesson ``01-splines-and-definitions`` (sections 7.2, 7.2.1).

The student sorts curves into interpolating and approximating, and writes two definitions
as code: the kinds of continuity at a joint (C0, C1, C2, G1) and the curvature of a curve.
"""

import numpy as np

from course.grading.items import Notebook, case

NOTEBOOK = Notebook("01-splines-and-definitions", kind="lesson")

NOTEBOOK.choice(
    "lesson01-interpolating", 1,
    answer={"natural spline": "interpolating", "Hermite spline": "interpolating",
            "Bézier curve": "approximating", "B-spline curve": "approximating"},
    options=("interpolating", "approximating"),
    hint="Ask whether the curve has to pass through every control point",
    covers=("7.8.2", "7.0.1", "7.0.2"),
)


def _join_reference(left, right, tol=1e-9):
    left, right = np.asarray(left, float), np.asarray(right, float)
    if not np.allclose(left[0], right[0], atol=tol):
        return "none"
    if np.allclose(left[1], right[1], atol=tol):
        return "C2" if np.allclose(left[2], right[2], atol=tol) else "C1"
    a, b = left[1], right[1]
    na, nb_ = np.linalg.norm(a), np.linalg.norm(b)
    if na > tol and nb_ > tol and np.allclose(a / na, b / nb_, atol=1e-9):
        return "G1"
    return "C0"


def _join_cases(rng):
    p = [1.0, 2.0]
    return [
        case([p, [1, 1], [0, 2]], [p, [1, 1], [0, 2]]),          # C2
        case([p, [1, 1], [0, 2]], [p, [1, 1], [3, -1]]),         # C1 only
        case([p, [1, 1], [0, 2]], [p, [2, 2], [0, 2]]),          # G1: same direction, longer
        case([p, [1, 1], [0, 2]], [p, [-1, -1], [0, 2]]),        # opposite direction: C0
        case([p, [1, 0], [0, 0]], [p, [0, 1], [0, 0]]),          # a corner: C0
        case([p, [1, 1], [0, 0]], [[1.0, 2.5], [1, 1], [0, 0]]),  # a gap
        case([[0, 0, 0], [0, 0, 3], [1, 0, 0]], [[0, 0, 0], [0, 0, 1], [5, 5, 5]]),  # G1 in 3D
    ]


NOTEBOOK.function(
    "lesson01-join", 3, name="join_kind",
    reference=_join_reference, cases=_join_cases,
    hint="Test the strongest condition first; G1 asks for the same direction, not the "
         "same length",
    covers=("7.8.1", "7.0.1"),
)


def _curvature_reference(velocity, acceleration):
    v = np.asarray(velocity, float)
    a = np.asarray(acceleration, float)
    if v.shape == (2,):
        cross = abs(v[0] * a[1] - v[1] * a[0])
    else:
        cross = np.linalg.norm(np.cross(v, a))
    return float(cross / np.linalg.norm(v) ** 3)


def _curvature_cases(rng):
    cases = [case([0.0, 2.0], [-2.0, 0.0]),           # circle of radius 2: 1/2
             case([1.0, 1.0], [0.0, 0.0]),            # a straight line: 0
             case([3.0, 0.0], [0.0, 9.0]),            # radius 1 traced at speed 3: 1
             case([0.0, 1.0, 1.0], [-1.0, 0.0, 0.0])]  # a helix
    for dim in (2, 3, 3):
        cases.append(case(rng.uniform(-2, 2, dim) + 0.5, rng.uniform(-2, 2, dim)))
    return cases


NOTEBOOK.function(
    "lesson01-curvature", 2, name="curvature",
    reference=_curvature_reference, cases=_curvature_cases,
    hint="kappa = |P' x P''| / |P'|^3; in the plane the cross product is x'y'' - y'x''",
    covers=("7.8.1",),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson01-join": """\
def join_kind(left, right):
    left, right = np.asarray(left, float), np.asarray(right, float)
    same = lambda a, b: np.allclose(a, b, atol=1e-9)
    if not same(left[0], right[0]):
        return "none"
    if same(left[1], right[1]):
        return "C2" if same(left[2], right[2]) else "C1"
    a, b = np.linalg.norm(left[1]), np.linalg.norm(right[1])
    if a > 0 and b > 0 and same(left[1] / a, right[1] / b):
        return "G1"
    return "C0"
""",
    "lesson01-curvature": """\
def curvature(velocity, acceleration):
    v, a = np.asarray(velocity, float), np.asarray(acceleration, float)
    if len(v) == 2:
        cross = abs(v[0] * a[1] - v[1] * a[0])
    else:
        cross = np.linalg.norm(np.cross(v, a))
    return cross / np.linalg.norm(v) ** 3
""",
    "lesson01-interpolating": """\
answer_interpolating = {"natural spline": "interpolating", "Hermite spline": "interpolating",
                        "Bézier curve": "approximating", "B-spline curve": "approximating"}

# Natural and Hermite splines pass through every point (lessons 02 and 03); Bézier and
# B-spline curves only approach them (lessons 04 to 08).
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
