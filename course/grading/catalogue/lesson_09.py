"""Graded tries of lesson ``09-joins-and-smoothness`` (beyond the chapter: 7.3.1, 7.4, 7.5.2).

The student writes the signed curvature of a plane curve from its first two derivatives,
a classifier of the join of two cubic Bézier pieces (its C^k and G^k classes) and one
Newton step of the closest-point search. The references are :mod:`course.geometry` and
:mod:`course.continuity`.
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


def _quadratic_through(value, d1, d2, lam):
    """The quadratic Bézier curve on [0, 1] with P(lam), P'(lam), P''(lam) as given."""
    value, d1, d2 = (np.asarray(v, dtype=float) for v in (value, d1, d2))
    a2 = d2 / 2
    a1 = d1 - d2 * lam
    a0 = value - d1 * lam + a2 * lam**2
    return course.bezier.BezierCurve(np.array([a0, a0 + a1 / 2, a0 + a1 + a2]))


def _signed_curvature(d1, d2):
    # a plane curve with these derivatives at lam = 0.5; curvature() keeps the sign in 2-D
    curve = _quadratic_through([0.0, 0.0], d1, d2, 0.5)
    return float(course.geometry.curvature(curve, 0.5))


def _curvature_cases(rng):
    cases = [case([1.0, 0.0], [0.0, 2.0]),        # the parabola at its vertex: +2 (left)
             case([1.0, 0.0], [0.0, -2.0]),       # turning right: negative
             case([2.0, 1.0], [4.0, 2.0]),        # P'' along P': no turn, 0
             case([0.0, 3.0], [-3.0, 0.0]),       # the circle of radius 3 at speed 3: 1/3
             case([2.0, 0.0], [0.0, 8.0])]        # the same parabola run twice as fast: +2
    for _ in range(3):
        cases.append(case(rng.uniform(-3, 3, 2).tolist(), rng.uniform(-3, 3, 2).tolist()))
    return cases


NOTEBOOK.function(
    "lesson09-signed-curvature", 2, name="signed_curvature",
    reference=_signed_curvature, cases=_curvature_cases, forbidden=GEOMETRY,
    hints=[
        "Curvature is how fast the unit tangent turns per unit of length; in the plane its "
        "sign says left (+) or right (-)",
        "kappa = (x'y'' - y'x'') / (x'^2 + y'^2)^(3/2), with (x', y') = d1 and (x'', y'') = d2",
    ],
    covers=("7.8.6", "7.0.3"),
)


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


def _newton_reference(gap, d1, d2, lam):
    # the curve P(t) = gap + ... with P(lam) - Q = gap for Q = 0
    curve = _quadratic_through(gap, d1, d2, lam)
    return course.geometry.closest_point_newton_step(curve, np.zeros(len(gap)), lam)


def _newton_cases(rng):
    cases = [case([0.0, -1.0], [1.0, 0.0], [0.0, 0.0], 0.5),   # already perpendicular
             case([0.5, -1.0], [1.0, 0.0], [0.0, 0.0], 0.5),   # a line: one step lands
             case([0.2, -1.0], [1.0, 0.0], [0.0, 0.5], 0.4),
             case([0.1, 0.3, -0.2], [1.0, 0.5, 0.0], [0.2, 0.0, 0.4], 0.5)]   # in space
    while len(cases) < 8:
        dim = int(rng.choice([2, 3]))
        gap, d1, d2 = rng.uniform(-1, 1, (3, dim))
        lam = float(rng.uniform(0.3, 0.7))
        slope = d1 @ d1 + gap @ d2
        step = lam - (gap @ d1) / slope if slope > 0 else -1.0
        if slope > 0.2 * (d1 @ d1) and 0 <= step <= 1:   # a plain Newton step, in range
            cases.append(case(gap.tolist(), d1.tolist(), d2.tolist(), lam))
    return cases


NOTEBOOK.function(
    "lesson09-newton-step", 2, name="newton_step",
    reference=_newton_reference, cases=_newton_cases, forbidden=GEOMETRY,
    hints=[
        "At the closest point the chord P(lambda) - Q is perpendicular to the tangent: "
        "solve f(lambda) = (P - Q) . P' = 0 by Newton's method",
        "f' = P' . P' + (P - Q) . P''; return lam - f / f' (gap = P - Q, d1 = P', d2 = P'')",
    ],
    covers=("7.8.6",),
)
