"""Graded tries of lesson ``09-joins-and-smoothness`` (beyond the chapter: 7.3.1, 7.4, 7.5.2).

The student writes a classifier of the join of two cubic Bézier pieces (its C^k and G^k
classes), the signed curvature at the start of a plane Bézier curve from its control points,
and the centre of curvature of a plane Bézier curve at a parameter. The references are
:mod:`course.continuity`, :mod:`course.geometry` and :mod:`course.bezier`.

The tries of lesson 10 (arc length, frames, crossings) were written for this lesson before it
was split, and keep their ``lesson09-`` ids (:mod:`course.grading.catalogue.lesson_10`).
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("09-joins-and-smoothness", kind="lesson")

#: The first cubic piece of the lesson's four joins.
P = [[0.0, 0.0], [1.0, 2.0], [2.5, 2.0], [3.0, 0.5]]

GEOMETRY = ["course.geometry:curvature", "course.geometry:frenet_frame",
            "course.continuity:continuity", "course.continuity:join_continuity",
            "course.geometry:closest_point", "course.geometry:closest_point_newton_step"]

def _join_orders(first, second):
    c = course.continuity.continuity(course.bezier.BezierCurve(np.asarray(first, float)),
                                     course.bezier.BezierCurve(np.asarray(second, float)))
    return (int(min(c.parametric, 2)), int(min(c.geometric, 1)))


def _join_cases(rng):
    p = np.array(P)
    leg, bend = p[3] - p[2], p[1] - 2 * p[2] + p[3]
    q1 = p[3] + leg
    cases = [
        case(P, [[3.2, 0.5], [4, 0], [5, 1], [6, 0]]),                  # a gap: (-1, -1)
        case(P, [p[3], [4, 1.5], [5, 1], [6, 0]]),                       # a corner: (0, 0)
        case(P, [p[3], p[3] + 2 * leg, [5, -1], [6, 0]]),                # G1 only: (0, 1)
        case(P, [p[3], p[3] - leg, [4, 2], [6, 0]]),                     # turns back: (0, 0)
        case(P, [p[3], q1, [5, -1], [6, 0]]),                            # C1: (1, 1)
        case(P, [p[3], q1, bend - p[3] + 2 * q1, [7, 1]]),               # C2: (2, 1)
    ]
    for beta in (0.5, 1.0, 3.0):
        first = rng.uniform(-2, 2, (4, 2))
        second = np.vstack([first[3], first[3] + beta * (first[3] - first[2]),
                            rng.uniform(-2, 2, (2, 2))])
        cases.append(case(first, second))
    return [case(np.asarray(c.args[0], float).tolist(), np.asarray(c.args[1], float).tolist())
            for c in cases]


NOTEBOOK.function(
    "lesson09-join-orders", 3, name="join_orders",
    reference=_join_orders, cases=_join_cases, forbidden=GEOMETRY,
    hints=[
        "Work outwards from the joint: first the points, then the end legs, then the "
        "second differences; answer (k of C^k, k of G^k), -1 for a gap",
        "Gap: P_3 != Q_0. G1: Q_1 - Q_0 = beta (P_3 - P_2) with beta > 0; C1: beta = 1; "
        "C2: C1 and Q_0 - 2Q_1 + Q_2 = P_1 - 2P_2 + P_3. C^k is capped at 2, G^k at 1",
    ],
    covers=("7.8.6",),
)

def _end_curvature(points):
    """Signed curvature at lambda = 0 of a plane Bézier curve (kappa of a plane curve)."""
    curve = course.bezier.BezierCurve(np.asarray(points, float))
    if np.allclose(curve.derivative()(0.0), 0.0, rtol=0.0, atol=1e-12):
        raise ValueError("points: P_0 = P_1, the curve has no tangent at its start")
    return float(course.geometry.curvature(curve, 0.0))


def _end_cases(rng):
    cases = [case([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]),                  # 1/2, turning left
             case([[0.0, 0.0], [1.0, 0.0], [1.0, -1.0]]),                 # -1/2, turning right
             case(P),                                                     # the lesson's piece
             case([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [0.0, 5.0]]),      # straight start: 0
             case([[0.0, 0.0], [2.0, 0.0], [3.0, 1.0], [3.0, 3.0], [1.0, 4.0]]),  # quartic
             case([[1.0, 1.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]])]      # no tangent
    while len(cases) < 8:
        points = rng.uniform(-3, 3, (int(rng.integers(3, 7)), 2))
        if np.linalg.norm(points[1] - points[0]) > 0.5:                  # well away from 0/0
            cases.append(case(points.tolist()))
    return cases


NOTEBOOK.function(
    "lesson09-end-curvature", 2, name="end_curvature",
    reference=_end_curvature, cases=_end_cases, forbidden=GEOMETRY,
    hints=[
        "At lambda = 0 only P_0, P_1 and P_2 act: differentiate eq. 7.11 twice there, then use "
        "kappa = (x'y'' - y'x'') / (x'^2 + y'^2)^(3/2)",
        "P'(0) = n (P_1 - P_0) and P''(0) = n (n - 1) (P_2 - 2 P_1 + P_0), with n the degree "
        "(len(points) - 1); raise ValueError when P_1 = P_0",
    ],
    covers=("7.8.6", "7.0.3"),
)


def _curvature_centre(points, lam):
    """Centre of the osculating circle: P + N / kappa, N the unit tangent turned left."""
    curve = course.bezier.BezierCurve(np.asarray(points, float))
    kappa = float(course.geometry.curvature(curve, lam))
    if abs(kappa) < 1e-12:
        raise ValueError("lam: the curvature is 0 there, so there is no osculating circle")
    d1 = curve.derivative()(lam)
    normal = np.array([-d1[1], d1[0]]) / np.linalg.norm(d1)
    return curve(lam) + normal / kappa


def _centre_cases(rng):
    h = 4 * (np.sqrt(2) - 1) / 3                  # a quarter circle's handle, nearly round
    cases = [case([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], 0.0),          # centre (0, 2)
             case([[0.0, 0.0], [1.0, 0.0], [1.0, -1.0]], 0.0),         # turning right
             case([[1.0, 0.0], [1.0, h], [h, 1.0], [0.0, 1.0]], 0.5),  # close to the origin
             case(P, 0.3), case(P, 1.0),
             case([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]], 0.5)]           # a line: no circle
    while len(cases) < 8:
        points = rng.uniform(-3, 3, (4, 2))
        lam = float(rng.uniform(0.1, 0.9))
        kappa = course.geometry.curvature(course.bezier.BezierCurve(points), lam)
        if abs(kappa) > 0.05:                     # a radius below 20: a well-posed centre
            cases.append(case(points.tolist(), lam))
    return cases


NOTEBOOK.function(
    "lesson09-curvature-centre", 2, name="curvature_centre",
    reference=_curvature_centre, cases=_centre_cases, forbidden=GEOMETRY,
    hints=[
        "The centre lies on the normal through P(lambda), at the distance 1/|kappa|, on the "
        "side the curve turns to; the signed kappa of a plane curve tells the side",
        "T = P'/|P'|; N = (-T_y, T_x) (a quarter turn anticlockwise); centre = P + N / kappa "
        "with the signed kappa = (x'y'' - y'x'') / |P'|^3; raise ValueError where kappa = 0",
    ],
    covers=("7.8.6",),
)

#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson09-join-orders": """\
def join_orders(P, Q, tol=1e-9):
    P, Q = np.asarray(P, dtype=float), np.asarray(Q, dtype=float)
    if not np.allclose(P[3], Q[0], atol=tol):
        return (-1, -1)                            # a gap
    leg_p, leg_q = P[3] - P[2], Q[1] - Q[0]
    if np.allclose(leg_p, leg_q, atol=tol):        # the same end vector: C1
        same_bend = np.allclose(P[1] - 2 * P[2] + P[3], Q[0] - 2 * Q[1] + Q[2], atol=tol)
        return (2 if same_bend else 1, 1)
    cross = leg_p[0] * leg_q[1] - leg_p[1] * leg_q[0]
    parallel = abs(cross) <= tol * np.linalg.norm(leg_p) * np.linalg.norm(leg_q)
    return (0, 1 if parallel and leg_p @ leg_q > 0 else 0)   # G1 needs beta > 0
""",
    "lesson09-end-curvature": """\
def end_curvature(points):
    P = np.asarray(points, dtype=float)
    n = len(P) - 1                                # the degree
    d1 = n * (P[1] - P[0])                        # P'(0), eq. 7.11 differentiated
    d2 = n * (n - 1) * (P[2] - 2 * P[1] + P[0])   # P''(0)
    speed = np.hypot(*d1)
    if speed == 0:
        raise ValueError("P_0 = P_1: no tangent at the start")
    return float((d1[0] * d2[1] - d1[1] * d2[0]) / speed**3)
""",
    "lesson09-curvature-centre": """\
from course.bezier import BezierCurve


def curvature_centre(points, lam):
    curve = BezierCurve(points)
    d1, d2 = curve.derivative()(lam), curve.derivative(2)(lam)
    cross = d1[0] * d2[1] - d1[1] * d2[0]         # the sign says which way the curve turns
    if abs(cross) < 1e-12 * np.hypot(*d1) ** 3:
        raise ValueError("the curvature is 0 here: no osculating circle")
    kappa = cross / np.hypot(*d1) ** 3
    normal = np.array([-d1[1], d1[0]]) / np.hypot(*d1)   # T turned a quarter to the left
    return curve(lam) + normal / kappa
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
