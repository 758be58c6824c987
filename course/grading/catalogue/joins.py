"""Items of ``09-joins-and-smoothness.ipynb`` (beyond the chapter: joins, curvature, closest
points).

The chapter joins curve pieces (7.3.1's C2 conditions, 7.3.2's shared tangents, Bézier
pieces in 7.4) but never measures a join; these items do, with
:mod:`course.geometry` as the reference.
"""

import numpy as np

from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, chose, item_of, teach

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
        "Write Q_1 = P_3 + β (P_3 - P_2): which sign of β puts Q_1 beyond P_3, and which "
        "size gives the new leg the length the question asks for?",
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

COMB_OPTIONS = ("the natural spline", "the Catmull-Rom spline", "the cubic B-spline",
                "all three")

NOTEBOOK.choice(
    "joins-comb", 1, answer="the Catmull-Rom spline", options=COMB_OPTIONS,
    hints=["Which of the three is only C1 at its points?",
           "A C1 join keeps the tangent but not the second derivative, so κ may jump"],
    covers=("7.8.4", "7.8.5", "7.8.8"),
)

FRAME_OPTIONS = ("the Frenet normal flips to the other side",
                 "the rotation-minimising normal flips to the other side",
                 "neither normal changes",
                 "both normals flip to the other side")

NOTEBOOK.choice(
    "joins-frames", 1, answer="the Frenet normal flips to the other side",
    options=FRAME_OPTIONS,
    hints=["The Frenet normal points to the centre of curvature",
           "At an inflection the centre of curvature moves from one side to the other"],
    covers=("7.8.6",),
)

NOTEBOOK.manual(
    "joins-explain", 3,
    rubric=[
        ("speed", 1,
         "the speed $\\lvert P'(\\lambda) \\rvert$ changes along a B-spline (control points "
         "spaced unevenly make it fast or slow), so equal steps in $\\lambda$ cover unequal "
         "distances"),
        ("arc-length", 1,
         "the arc length $s(\\lambda) = \\int \\lvert P' \\rvert \\, d\\lambda$ measures "
         "distance; reparametrising chooses $\\lambda_i$ with $s(\\lambda_i) = i L / N$, so "
         "that every frame moves the same distance"),
        ("newton", 1,
         "each $\\lambda_i$ solves $s(\\lambda) - s^* = 0$; Newton's method needs "
         "$s'(\\lambda)$, which is the speed $\\lvert P'(\\lambda) \\rvert$ itself, with "
         "$s(\\lambda)$ computed by quadrature of $\\lvert P' \\rvert$"),
    ],
    covers=("7.8.4", "7.8.6"),
)


def _derivatives(points, lam):
    p = np.asarray(points, dtype=float)
    d1, d2 = 3 * np.diff(p, axis=0), 6 * np.diff(p, 2, axis=0)
    first = (1 - lam) ** 2 * d1[0] + 2 * lam * (1 - lam) * d1[1] + lam**2 * d1[2]
    return first, (1 - lam) * d2[0] + lam * d2[1]


def _cross(a, b):
    return abs(a[0] * b[1] - a[1] * b[0]) if len(a) == 2 else np.linalg.norm(np.cross(a, b))


def _curvature_model(mistake):
    def kappa(points, lam):
        first, second = _derivatives(points, lam)
        if mistake == "legs":
            first, second = first / 3, second / 6
        if mistake == "no-cross":
            return float(np.linalg.norm(second) / np.linalg.norm(first) ** 2)
        power = 2 if mistake == "squared" else 3
        return float(_cross(first, second) / np.linalg.norm(first) ** power)
    return kappa


teach(item_of(NOTEBOOK, "joins-curvature"),
      Misconception("the speed is squared, not cubed: κ = |P' x P''| / |P'|³, so the result "
                    "does not depend on how fast λ runs",
                    model=_curvature_model("squared")),
      Misconception("the hodograph's factors are missing: P' has the points 3(P_{i+1} - P_i) "
                    "and P'' the points 6(P_{i+2} - 2P_{i+1} + P_i), not the bare differences",
                    model=_curvature_model("legs")),
      Misconception("|P''| / |P'|² counts the part of P'' along the tangent, which only "
                    "changes the speed: take the cross product P' x P'' to keep the bending",
                    model=_curvature_model("no-cross")))


def _classify_model(mistake):
    def classify(first, second):
        p, q = np.asarray(first, dtype=float), np.asarray(second, dtype=float)
        if np.linalg.norm(q[0] - p[3]) > 1e-9:
            return "gap"
        a, b = p[3] - p[2], q[1] - q[0]
        parallel = abs(a[0] * b[1] - a[1] * b[0]) < 1e-9 * np.linalg.norm(a) * np.linalg.norm(b)
        same_way = parallel and a @ b > 0
        if mistake == "weakest" and same_way:
            return "G1"
        if np.allclose(a, b):
            c2 = np.allclose(p[1] - 2 * p[2] + p[3], q[0] - 2 * q[1] + q[2])
            return "C2" if c2 else "C1"
        if mistake == "no-g1":
            return "C0"
        if mistake == "either-way":
            return "G1" if parallel else "C0"
        return "G1" if same_way else "C0"
    return classify


teach(item_of(NOTEBOOK, "joins-classify"),
      Misconception("legs that point the same way but differ in length make a G1 join: the "
                    "tangent's direction is continuous, its length is not",
                    model=_classify_model("no-g1")),
      Misconception("a leg that turns back (β < 0) makes a cusp, not a G1 join: the tangent "
                    "must keep its direction, Q_1 - Q_0 = β (P_3 - P_2) with β > 0",
                    model=_classify_model("either-way")),
      Misconception("answer the strongest class that holds: equal legs are C1 (and maybe C2), "
                    "which is more than G1",
                    model=_classify_model("weakest")))

_P = np.asarray(P, dtype=float)

teach(item_of(NOTEBOOK, "joins-collinear-leg"),
      Misconception("β was inverted: the new leg Q_1 - Q_0 is β times the old leg P_3 - P_2, "
                    "so a longer leg needs β > 1",
                    model=lambda: _P[3] + (_P[3] - _P[2]) / 2.0),
      Misconception("Q_1 went back towards P_2: a G1 join needs β > 0, the leg continuing "
                    "beyond P_3 in the same direction",
                    model=lambda: _P[3] - 2.0 * (_P[3] - _P[2])),
      Misconception("that is the C1 leg (β = 1, the same length): the question asks for a leg "
                    "of another length, in line",
                    model=lambda: 2 * _P[3] - _P[2]))

teach(item_of(NOTEBOOK, "joins-c2-point"),
      Misconception("Q_1 was left out of the second difference: C1 first fixes Q_1 = 2P_3 - "
                    "P_2, then Q_0 - 2Q_1 + Q_2 = P_1 - 2P_2 + P_3 gives Q_2",
                    model=lambda: _P[1] - 2 * _P[2] + 2 * _P[3]),
      Misconception("the second difference changed sign: at a C2 join both pieces bend the "
                    "same way, Q_0 - 2Q_1 + Q_2 = P_1 - 2P_2 + P_3 (mirroring P_1 reverses it)",
                    model=lambda: 2 * _P[3] - _P[1]),
      Misconception("a straight continuation makes the second derivative 0 at the join, but C2"
                    " needs it equal to the first piece's, which is not 0 here",
                    model=lambda: 3 * _P[3] - 2 * _P[2]))


def _newton_model(mistake):
    def step(points, target, lam):
        curve = _bezier(points)
        gap = curve(lam) - np.asarray(target, dtype=float)
        d1, d2 = curve(lam, 1), curve(lam, 2)
        f, slope = gap @ d1, d1 @ d1 + (0 if mistake == "gauss" else gap @ d2)
        if mistake == "sign":
            return float(lam + f / slope)
        if mistake == "correction":
            return float(f / slope)
        return float(lam - f / slope)
    return step


teach(item_of(NOTEBOOK, "joins-newton-step"),
      Misconception("the (P - Q)·P'' term of f'(λ) is missing: that is a Gauss-Newton step, "
                    "not Newton's, and it converges more slowly when the curve bends",
                    model=_newton_model("gauss")),
      Misconception("the step goes the wrong way: Newton's method moves to λ - f(λ)/f'(λ)",
                    model=_newton_model("sign")),
      Misconception("that is the correction f(λ)/f'(λ); the function returns the new "
                    "parameter, λ minus the correction",
                    model=_newton_model("correction")))

teach(item_of(NOTEBOOK, "joins-comb"),
      Misconception("the natural spline is C2 at its points (7.3.1), so its curvature is "
                    "continuous there",
                    when=chose(COMB_OPTIONS[0])),
      Misconception("a cubic B-spline with simple knots is C^{d-2} = C2: its curvature does "
                    "not jump",
                    when=chose(COMB_OPTIONS[2])),
      Misconception("C2 joins keep the second derivative, so the curvature of two of the three"
                    " is continuous at their points",
                    when=chose(COMB_OPTIONS[3])))

teach(item_of(NOTEBOOK, "joins-frames"),
      Misconception("the Frenet normal points to the centre of curvature, which changes sides "
                    "at an inflection",
                    when=chose(FRAME_OPTIONS[2])),
      Misconception("the rotation-minimising frame turns as little as it can about the "
                    "tangent: it has no reason to flip at an inflection",
                    when=chose(FRAME_OPTIONS[1])),
      Misconception("only the Frenet normal follows the centre of curvature; the rotation-"
                    "minimising normal is carried along without turning",
                    when=chose(FRAME_OPTIONS[3])))


#: The join explorer's starting points: two cubic pieces sharing P_3 = Q_0 (a C0 join).
JOIN_START = [[0.0, 0.0], [1.0, 2.0], [2.5, 2.0], [3.0, 0.5], [4.0, 1.5], [5.0, 1.0],
              [6.0, 0.0]]

#: A hand on the sliders or the mouse places a leg to within about a degree; legs within
#: this angle count as in line. Lengths must differ by 5 % for the join not to be C1.
ANGLE_TOLERANCE = np.radians(1.0)
LENGTH_DIFFERENCE = 0.05


def _join_state(answer):
    return answer if isinstance(answer, dict) else {"points": answer}


def _legs(state):
    points = np.asarray(_join_state(state)["points"], dtype=float)
    if points.shape != (7, 2):
        raise ValueError(f"expected the seven points P_0 ... P_3 = Q_0, Q_1 ... Q_3, got an "
                         f"array of shape {points.shape}")
    before, after = points[3] - points[2], points[4] - points[3]
    cos = before @ after / (np.linalg.norm(before) * np.linalg.norm(after))
    return before, after, float(np.arccos(np.clip(cos, -1.0, 1.0)))


def _validate_g1(state):
    before, after, angle = _legs(state)
    ratio = np.linalg.norm(after) / np.linalg.norm(before)
    if angle > ANGLE_TOLERANCE:
        return (f"the two legs at the join meet at {np.degrees(angle):.1f}°: the tangent "
                "turns there")
    if abs(ratio - 1) < LENGTH_DIFFERENCE:
        return "the legs are equal: that join is C1"
    return None


def _in_line(state):
    return _legs(state)[2] <= ANGLE_TOLERANCE


teach(NOTEBOOK.explorer(
    "joins-g1-explorer", 2,
    validate=_validate_g1,
    hints=[
        "G1 keeps the direction of the tangent at the join but not its length",
        "Keep P_2, P_3 and Q_1 on one line with P_3 between them, and make the leg Q_1 - "
        "P_3 clearly longer or shorter than P_3 - P_2",
    ],
    covers=("7.8.6",),
),
    Misconception("the legs are equal and in line: that is C1 (the tangent vectors agree), "
                  "more than G1 asks; make one leg longer or shorter",
                  when=lambda s: _in_line(s) and _validate_g1(s) is not None),
    Misconception("the second leg points back towards P_2: legs in line but opposite make a "
                  "cusp, and G1 needs Q_1 - Q_0 = β (P_3 - P_2) with β > 0",
                  when=lambda s: _legs(s)[2] >= np.pi - ANGLE_TOLERANCE),
    Misconception("the legs at the join are not in line, so the tangent turns there (a C0 "
                  "join): put P_2, P_3 and Q_1 on one straight line",
                  when=lambda s: ANGLE_TOLERANCE < _legs(s)[2] < np.pi - ANGLE_TOLERANCE),
)
