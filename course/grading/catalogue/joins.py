"""Items of ``09-joins-and-smoothness.ipynb`` (beyond the chapter: joins, curvature, closest points).

The chapter joins curve pieces (7.3.1's C2 conditions, 7.3.2's shared tangents, Bézier
pieces in 7.4) but never measures a join; these items do, with
:mod:`course.geometry` as the reference.
"""

import numpy as np

from course.grading.items import Notebook, case

NOTEBOOK = Notebook("09-joins-and-smoothness")

#: A cubic Bézier piece the join items extend.
P = [[0.0, 0.0], [1.0, 2.0], [2.5, 2.0], [3.0, 0.5]]

JOIN_CLASSES = ("gap", "C0", "G1", "C1", "C2")


def _bezier(points):
    from course.bezier import BezierCurve

    return BezierCurve(np.asarray(points, dtype=float))


def _curvature_reference(points, lam):
    from course.geometry import curvature

    return abs(float(curvature(_bezier(points), lam)))


def _curvature_cases(rng):
    cases = [case(P, 0.0), case(P, 0.5), case(P, 1.0),
             case([[0, 0], [1, 0], [2, 0], [3, 0]], 0.5),          # straight: κ = 0
             case([[0, 0, 0], [1, 0, 0], [1, 1, 0], [1, 1, 1]], 0.3)]
    for dim in (2, 3, 3):
        cases.append(case(rng.uniform(-3, 3, (4, dim)).tolist(), float(rng.uniform(0, 1))))
    return cases


NOTEBOOK.function(
    "joins-curvature", 3,
    name="bezier_curvature",
    reference=_curvature_reference,
    cases=_curvature_cases,
    forbidden=["course.geometry:curvature", "course.geometry:frenet_frame"],
    hints=[
        "Curvature needs the first and the second derivative of the curve at λ",
        "P'(λ) is the Bézier curve of the points n(P_{i+1} - P_i), P'' that of their "
        "differences again; κ = |P' x P''| / |P'|³ (in 2-D, |x'y'' - y'x''| / |P'|³)",
    ],
    covers=("7.8.6", "7.0.3"),
)


def _classify(first, second):
    from course.continuity import continuity

    return continuity(_bezier(first), _bezier(second)).join_class


def _join_cases(rng):
    p = np.array(P)
    leg, second_difference = p[3] - p[2], p[1] - 2 * p[2] + p[3]
    q1 = p[3] + leg
    cases = [
        case(P, [[3.2, 0.5], [4, 0], [5, 1], [6, 0]]),                         # gap
        case(P, [p[3], [4, 1.5], [5, 1], [6, 0]]),                              # C0
        case(P, [p[3], p[3] + 2 * leg, [5, -1], [6, 0]]),                       # G1
        case(P, [p[3], p[3] - leg, [4, 2], [6, 0]]),              # C0: the leg turns back
        case(P, [p[3], q1, [5, -1], [6, 0]]),                                   # C1
        case(P, [p[3], q1, second_difference - p[3] + 2 * q1, [7, 1]]),         # C2
    ]
    for _ in range(3):
        first = rng.uniform(-2, 2, (4, 2))
        beta = float(rng.choice([0.5, 1.0, 2.0]))
        second = np.vstack([first[3], first[3] + beta * (first[3] - first[2]),
                            rng.uniform(-2, 2, (2, 2))])
        cases.append(case(first.tolist(), second.tolist()))
    return [case(np.asarray(c.args[0]).tolist(), np.asarray(c.args[1]).tolist())
            for c in cases]


NOTEBOOK.function(
    "joins-classify", 3,
    name="classify_join",
    reference=_classify,
    cases=_join_cases,
    forbidden=["course.continuity:continuity", "course.continuity:join_continuity"],
    hints=[
        "Compare the end of the first piece with the start of the second: the points, "
        "then the end legs, then the second differences",
        "gap: P_3 != Q_0. C1: Q_1 - Q_0 = P_3 - P_2. G1: Q_1 - Q_0 = β(P_3 - P_2) with "
        "β > 0. C2: C1 and Q_0 - 2Q_1 + Q_2 = P_1 - 2P_2 + P_3. Answer the strongest.",
    ],
    covers=("7.8.6",),
)


NOTEBOOK.value(
    "joins-collinear-leg", 2,
    expected=lambda: np.asarray(P[3]) + 2.0 * (np.asarray(P[3]) - np.asarray(P[2])),
    hints=[
        "Q_0 = P_3, and Q_1 must lie on the line through P_2 and P_3, beyond P_3",
        "Q_1 = P_3 + β (P_3 - P_2) with β = 2",
    ],
    covers=("7.8.6",),
)

NOTEBOOK.value(
    "joins-c2-point", 2,
    expected=lambda: np.asarray(P[1]) - 4 * np.asarray(P[2]) + 4 * np.asarray(P[3]),
    hints=[
        "C1 fixes Q_1 = 2P_3 - P_2; C2 asks for equal second derivatives at the join",
        "6(Q_0 - 2Q_1 + Q_2) = 6(P_1 - 2P_2 + P_3): solve for Q_2",
    ],
    covers=("7.8.6",),
)


def _newton_reference(points, target, lam):
    from course.geometry import closest_point_newton_step

    return closest_point_newton_step(_bezier(points), target, lam)


def _newton_cases(rng):
    cases = [case(P, [2.0, 3.0], 0.5), case(P, [0.5, 0.0], 0.1), case(P, [3.0, 1.5], 0.9)]
    while len(cases) < 7:
        points = rng.uniform(-3, 3, (4, 2))
        target, lam = rng.uniform(-3, 3, 2), float(rng.uniform(0.1, 0.9))
        curve = _bezier(points)
        gap, d1, d2 = curve(lam) - target, curve(lam, 1), curve(lam, 2)
        slope = d1 @ d1 + gap @ d2
        step = lam - (gap @ d1) / slope
        if slope > 0.1 * (d1 @ d1) and 0 <= step <= 1:  # a plain Newton step, in range
            cases.append(case(points.tolist(), target.tolist(), lam))
    return cases


NOTEBOOK.function(
    "joins-newton-step", 3,
    name="newton_step",
    reference=_newton_reference,
    cases=_newton_cases,
    forbidden=["course.geometry:closest_point", "course.geometry:closest_point_newton_step"],
    hints=[
        "At the nearest point the chord P(λ) - Q is perpendicular to the tangent: "
        "f(λ) = (P(λ) - Q) · P'(λ) = 0",
        "f'(λ) = P'·P' + (P - Q)·P''; the step is λ - f(λ) / f'(λ)",
    ],
    covers=("7.8.6",),
)

COMB_OPTIONS = ("the natural spline", "the Catmull-Rom spline", "the cubic B-spline")

NOTEBOOK.choice(
    "joins-comb", 1, answer="the Catmull-Rom spline", options=COMB_OPTIONS,
    hints=["Which of the three is only C1 at its points?",
           "A C1 join keeps the tangent but not the second derivative, so κ may jump"],
    covers=("7.8.4", "7.8.5", "7.8.8"),
)

FRAME_OPTIONS = ("the Frenet normal flips to the other side",
                 "the rotation-minimising normal flips to the other side",
                 "neither normal changes")

NOTEBOOK.choice(
    "joins-frames", 1, answer="the Frenet normal flips to the other side",
    options=FRAME_OPTIONS,
    hints=["The Frenet normal points to the centre of curvature",
           "At an inflection the centre of curvature moves from one side to the other"],
    covers=("7.8.6",),
)

NOTEBOOK.manual("joins-explain", 3, covers=("7.8.4", "7.8.6"))
