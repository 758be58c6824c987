"""Graded tries of lesson ``03-hermite-splines`` (section 7.3.2, eq. 7.3-7.10).

The student derives the Hermite matrix of a segment of any parameter length by solving its
four end conditions, then writes a point of one Hermite segment and a point of a whole
Hermite spline.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("03-hermite-splines", kind="lesson")


def _m_h():
    return np.array(course.hermite.hermite_matrix(), dtype=float)


def _blending(lam):
    return np.array([lam**3, lam**2, lam, 1.0]) @ _m_h()


def _lam_cases(rng):
    return [case(0.0), case(1.0), case(0.5), case(0.25)] + [
        case(float(x)) for x in rng.uniform(0, 1, 3)]


FORBIDDEN = ["course.hermite:HermiteSpline", "course.hermite:hermite_blending",
             "course.hermite:catmull_rom"]

def _matrix_on(width):
    """M with P(t) = [t^3, t^2, t, 1] M [P_k, P_(k+1), DP_k, DP_(k+1)] for 0 <= t <= width."""
    if not width > 0:
        raise ValueError("width: a segment needs a parameter interval of positive length")
    h = float(width)
    conditions = np.array([[0.0, 0.0, 0.0, 1.0],           # P(0)  = P_k
                           [h**3, h**2, h, 1.0],           # P(h)  = P_(k+1)
                           [0.0, 0.0, 1.0, 0.0],           # P'(0) = DP_k
                           [3 * h**2, 2 * h, 1.0, 0.0]])   # P'(h) = DP_(k+1)
    return np.linalg.solve(conditions, np.eye(4))


def _width_cases(rng):
    return [case(1.0), case(2.0), case(0.5), case(3.7), case(0.0),
            case(float(rng.uniform(0.2, 5.0)))]


NOTEBOOK.function(
    "lesson03-derive-matrix", 3, name="hermite_matrix_on",
    reference=_matrix_on, cases=_width_cases,
    forbidden=FORBIDDEN + ["course.hermite:hermite_matrix",
                           "course.hermite:hermite_boundary_matrix"],
    hints=["Write the four end conditions P(0), P(h), P'(0), P'(h) of the cubic "
           "a_3 t^3 + a_2 t^2 + a_1 t + a_0 as rows of a 4 x 4 matrix acting on the "
           "coefficients, then solve that system for the coefficients",
           "The rows are [0, 0, 0, 1], [h^3, h^2, h, 1], [0, 0, 1, 0], [3h^2, 2h, 1, 0]; the "
           "matrix asked for is the inverse of theirs (np.linalg.solve with the identity). "
           "Raise ValueError when h <= 0"],
    covers=("7.8.5", "7.0.1"),
)


def _segment(p0, p1, t0, t1, lam):
    geometry = np.array([p0, p1, t0, t1], dtype=float)
    return _blending(lam) @ geometry


def _segment_cases(rng):
    cases = [case([0.0, 0.0], [3.0, 0.0], [1.0, 1.0], [1.0, -1.0], 0.0),
             case([0.0, 0.0], [3.0, 0.0], [1.0, 1.0], [1.0, -1.0], 1.0),
             case([0.0, 0.0], [3.0, 0.0], [0.0, 0.0], [0.0, 0.0], 0.5),   # no tangents
             case([0.0, 0.0], [3.0, 0.0], [1.0, 1.0], [1.0, -1.0], 0.5)]
    for dim in (2, 3):
        p0, p1, t0, t1 = rng.uniform(-3, 3, (4, dim))
        cases.append(case(p0, p1, t0, t1, float(rng.uniform(0, 1))))
    return cases


NOTEBOOK.function(
    "lesson03-segment", 3, name="hermite_point",
    reference=_segment, cases=_segment_cases, forbidden=FORBIDDEN,
    hint="Eq. 7.10: the row of powers times M_H times the geometry vector "
         "[P_k, P_(k+1), DP_k, DP_(k+1)]",
    covers=("7.8.5", "7.0.1"),
)


def _spline_point(points, tangents, u):
    return course.hermite.HermiteSpline(points, tangents)(u)


def _spline_cases(rng):
    P = np.array([[0, 0], [1, 2], [3, 2.5], [4.5, 0.5], [6, 1.5]], float)
    T = np.array([[1, 2], [2, 0.5], [1.5, -1], [1, -1], [1, 2]], float)
    cases = [case(P, T, 0.0), case(P, T, 2.0), case(P, T, 4.0),    # u = n: the last segment
             case(P, T, 2.3), case(P[:2], T[:2], 0.5)]
    points = rng.uniform(-3, 3, (6, 3))
    cases.append(case(points, rng.uniform(-2, 2, (6, 3)), float(rng.uniform(0, 5))))
    return cases


NOTEBOOK.function(
    "lesson03-spline", 2, name="hermite_spline_point",
    reference=_spline_point, cases=_spline_cases, forbidden=FORBIDDEN,
    hint="Segment k = floor(u) (but u = n belongs to segment n-1), with lam = u - k",
    covers=("7.8.5",),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson03-derive-matrix": """\
def hermite_matrix_on(width):
    if not width > 0:
        raise ValueError("width must be positive")
    h = float(width)
    conditions = np.array([[0, 0, 0, 1],               # P(0)  = P_k
                           [h**3, h**2, h, 1],         # P(h)  = P_k+1
                           [0, 0, 1, 0],               # P'(0) = DP_k
                           [3 * h**2, 2 * h, 1, 0]])   # P'(h) = DP_k+1
    return np.linalg.solve(conditions, np.eye(4))      # the coefficients per unit of geometry

# At width 1 this is M_H of eq. 7.9.
""",
    "lesson03-segment": """\
def hermite_point(p0, p1, t0, t1, lam):
    geometry = np.array([p0, p1, t0, t1], dtype=float)   # [P_k, P_k+1, DP_k, DP_k+1]
    return np.array([lam**3, lam**2, lam, 1.0]) @ np.array(M_H, dtype=float) @ geometry
""",
    "lesson03-spline": """\
def hermite_spline_point(points, tangents, u):
    k = min(int(np.floor(u)), len(points) - 2)      # u = n belongs to the last segment
    return hermite_point(points[k], points[k + 1], tangents[k], tangents[k + 1], u - k)
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
