"""Items of ``03-hermite.ipynb`` (section 7.3.2, eq. 7.3-7.10)."""

import numpy as np

import course
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, chose, item_of, teach

NOTEBOOK = Notebook("03-hermite")

NOTEBOOK.value(
    "hermite-matrix", 2,
    expected=lambda: course.hermite.hermite_matrix(),
    forbidden=["course.hermite:hermite_matrix"],
    hints=[
        "M_H undoes the map from the coefficients to the boundary values: it is an inverse",
        "Stack [λ³ λ² λ 1] at λ = 0 and 1 and its derivative [3λ² 2λ 1 0] at 0 and 1 in "
        "the order P_k, P_{k+1}, DP_k, DP_{k+1} (eq. 7.8); M_H is that 4 x 4 matrix "
        "inverted",
    ],
    covers=("7.8.5", "7.0.1"),
)

NOTEBOOK.expression(
    "hermite-blending", 2,
    expected=lambda: course.hermite.hermite_blending(),
    forbidden=["course.hermite:hermite_blending", "course.hermite:hermite_matrix"],
    hints=[
        "The blending functions are the weights of P_k, P_{k+1}, DP_k, DP_{k+1} in the "
        "segment's formula",
        "Multiply the row [λ³, λ², λ, 1] by M_H (eq. 7.10) and expand each entry; H_0 must"
        " be 1 at λ = 0 and 0 at λ = 1",
    ],
    covers=("7.8.5", "7.8.3"),
)


def _interval_reference(p0, p1, t0, t1, a, b, t):
    width = b - a
    spline = course.hermite.HermiteSpline(np.array([p0, p1]), width * np.array([t0, t1]))
    return spline((t - a) / width)


def _interval_cases(rng):
    cases = [case([0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [1.0, 0.0], 0.0, 1.0, 0.5),
             case([0.0, 0.0], [2.0, 0.0], [1.0, 1.0], [1.0, -1.0], 0.0, 2.0, 0.5),
             case([0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [1.0, 0.0, 2.0], [0.0, 1.0, 0.0],
                  1.0, 4.0, 1.0),
             case([1.0, 2.0], [3.0, -1.0], [0.5, 0.5], [2.0, 0.0], -1.0, 0.5, 0.5)]
    for dim in (2, 3, 3):
        p0, p1, t0, t1 = rng.uniform(-3, 3, size=(4, dim))
        a = float(rng.uniform(-2, 2))
        b = a + float(rng.uniform(0.3, 4))
        cases.append(case(p0, p1, t0, t1, a, b, float(rng.uniform(a, b))))
    return cases


def _interval_model(scale=lambda w: w, local=True, transposed=False):
    def point(p0, p1, t0, t1, a, b, t):
        s = (t - a) / (b - a) if local else t
        row = np.array([s**3, s**2, s, 1.0])
        m_h = np.array([[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]], float)
        weights = row @ (m_h.T if transposed else m_h)
        w = scale(b - a)
        vectors = [np.asarray(p0, float), np.asarray(p1, float), w * np.asarray(t0, float),
                   w * np.asarray(t1, float)]
        return sum(k * v for k, v in zip(weights, vectors))
    return point


teach(NOTEBOOK.function(
    "hermite-segment-interval", 3,
    name="hermite_on_interval",
    reference=_interval_reference,
    cases=_interval_cases,
    forbidden=["course.hermite:HermiteSpline", "course.hermite:hermite_blending"],
    hints=[
        "Eq. 7.10 is written for λ from 0 to 1: map the interval onto it, and ask what the "
        "change of parameter does to a tangent (a derivative with respect to t, not λ)",
        "λ = (t - a)/(b - a); since dP/dλ = (b - a) dP/dt, the blending functions H_2, H_3 "
        "take the tangents multiplied by (b - a)",
    ],
    covers=("7.8.5", "7.0.1"),
),
    Misconception(
        "the tangents were not rescaled: they are derivatives with respect to t, and eq. "
        "7.10 needs dP/dλ = (b - a) dP/dt",
        model=_interval_model(scale=lambda w: 1.0)),
    Misconception(
        "the tangents were divided by (b - a): going from t to λ = (t - a)/(b - a) "
        "multiplies a derivative by (b - a)",
        model=_interval_model(scale=lambda w: 1.0 / w)),
    Misconception(
        "t was put into the blending functions as it is: eq. 7.10 holds for λ in [0, 1], "
        "so use λ = (t - a)/(b - a)",
        model=_interval_model(local=False)),
    Misconception(
        "M_H transposed: the weights are the row [λ³ λ² λ 1] times M_H, each column of M_H "
        "belonging to one of P_k, P_{k+1}, DP_k, DP_{k+1}",
        model=_interval_model(transposed=True)),
)


def _tangent_cases(rng):
    cases = [case(np.array([[0.0, 0.0], [2.0, 1.0]])),
             case(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])),
             case(np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, 2.0, 1.0],
                            [4.0, 0.0, 1.0]]))]
    for n_points, dim in ((5, 2), (8, 3)):
        cases.append(case(rng.uniform(-5, 5, size=(n_points, dim))))
    return cases


NOTEBOOK.function(
    "hermite-catmull-rom", 2,
    name="catmull_rom_tangents",
    reference=lambda points: course.hermite.cardinal_tangents(points),
    cases=_tangent_cases,
    forbidden=["course.hermite:cardinal_tangents", "course.hermite:catmull_rom"],
    hints=[
        "Each tangent is estimated from the point's neighbours",
        "Interior k: (P_{k+1} - P_{k-1}) / 2; ends: P_1 - P_0 and P_n - P_{n-1}; the "
        "output has one row per point",
    ],
    covers=("7.8.5",),
)

LOCAL_OPTIONS = ("only segment 2", "segments 1 and 2 only", "segments 1, 2 and 3",
                 "every segment")

NOTEBOOK.choice(
    "hermite-local-control", 1,
    answer="segments 1 and 2 only",
    options=LOCAL_OPTIONS,
    hints=[
        "A Hermite segment depends only on its own two end points and their tangents",
        "Segment k joins P_k and P_{k+1}: which values of k have P_2 as one of those two?",
    ],
    covers=("7.8.5",),
)

CONTINUITY_OPTIONS = ("C0 only", "C1, and in general not C2", "C2", "G1 but not C1")

NOTEBOOK.choice(
    "hermite-continuity", 1,
    answer="C1, and in general not C2",
    options=CONTINUITY_OPTIONS,
    hints=[
        "Neighbouring segments share a point and a tangent; what do they not share?",
        "Compare the second derivative just left and right of an interior point: nothing "
        "in eq. 7.7 makes them equal",
    ],
    covers=("7.8.5",),
)

NOTEBOOK.manual(
    "hermite-explain", 3,
    rubric=[
        ("given", 1,
         "each segment is a cubic fixed by its two end points and the tangents there (eq. "
         "7.4, 7.7)"),
        ("matrix", 1,
         "the four boundary conditions form the linear system of eq. 7.8; its inverse is "
         "$M_H$ (eq. 7.9), and $[\\lambda^3 \\; \\lambda^2 \\; \\lambda \\; 1] \\, M_H$ gives "
         "the blending functions (eq. 7.10)"),
        ("pros-and-cons", 1,
         "one advantage (local control, or the tangents are controlled directly) and one "
         "disadvantage (tangents must be supplied everywhere, or only $C^1$)"),
    ],
    covers=("7.8.5", "7.0.1"),
)


def _boundary():
    """The matrix of eq. 7.8: [λ³ λ² λ 1] at 0 and 1, its derivative at 0 and 1."""
    import sympy

    return sympy.Matrix([[0, 0, 0, 1], [1, 1, 1, 1], [0, 0, 1, 0], [3, 2, 1, 0]])


def _blending(row="descending", transposed=False, swap_tangents=False):
    import sympy

    lam = sympy.Symbol("lambda")
    powers = [lam**3, lam**2, lam, 1]
    m_h = course.hermite.hermite_matrix()
    m_h = m_h.T if transposed else m_h
    weights = list(sympy.Matrix([powers if row == "descending" else powers[::-1]]) * m_h)
    if swap_tangents:
        weights[2], weights[3] = weights[3], weights[2]
    return tuple(sympy.expand(w) for w in weights)


teach(item_of(NOTEBOOK, "hermite-matrix"),
      Misconception("M_H transposed: its columns belong to P_k, P_{k+1}, DP_k, DP_{k+1}, its "
                    "rows to the powers λ³, λ², λ, 1",
                    model=lambda: course.hermite.hermite_matrix().T),
      Misconception("that is the matrix of the boundary conditions (eq. 7.8) itself: M_H is "
                    "its inverse, the map from the boundary values back to the coefficients",
                    model=_boundary),
      Misconception("the rows are in increasing powers: eq. 7.9 orders the coefficients a_3, "
                    "a_2, a_1, a_0, to match the row [λ³ λ² λ 1]",
                    model=lambda: course.hermite.hermite_matrix()[::-1, :]))

teach(item_of(NOTEBOOK, "hermite-blending"),
      Misconception("the row of powers is [1 λ λ² λ³]: M_H is set up for [λ³ λ² λ 1] "
                    "(eq. 7.10), highest power first",
                    model=lambda: _blending(row="ascending")),
      Misconception("H_2 and H_3 are exchanged: H_2 weights the tangent at the start (it is λ "
                    "near λ = 0), H_3 the tangent at the end",
                    model=lambda: _blending(swap_tangents=True)),
      Misconception("M_H transposed: the blending functions are [λ³ λ² λ 1] M_H, whose "
                    "columns belong to P_k, P_{k+1}, DP_k, DP_{k+1}",
                    model=lambda: _blending(transposed=True)))


def _tangents_model(mistake):
    def tangents(points):
        p = np.asarray(points, dtype=float)
        t = np.empty_like(p)
        if mistake == "forward":
            t[:-1] = p[1:] - p[:-1]
        else:
            t[1:-1] = (1.0 if mistake == "chord" else 0.5) * (p[2:] - p[:-2])
            t[0] = 0.0 if mistake == "zero-ends" else p[1] - p[0]
        t[-1] = 0.0 if mistake == "zero-ends" else p[-1] - p[-2]
        return t
    return tangents


teach(item_of(NOTEBOOK, "hermite-catmull-rom"),
      Misconception("the chord P_{k+1} - P_{k-1} spans two parameter steps: halve it to get a "
                    "tangent per step",
                    model=_tangents_model("chord")),
      Misconception("the end tangents were set to 0: with one neighbour only, the end tangent "
                    "is the one-sided difference to it",
                    model=_tangents_model("zero-ends")),
      Misconception("one-sided differences P_{k+1} - P_k at interior points ignore the point "
                    "before: Catmull-Rom centres the estimate on P_k",
                    model=_tangents_model("forward")))

teach(item_of(NOTEBOOK, "hermite-local-control"),
      Misconception("P_2 is the end of segment 1 as well as the start of segment 2",
                    when=chose(LOCAL_OPTIONS[0])),
      Misconception("segment 3 joins P_3 and P_4 with their own tangents: P_2 is not among "
                    "its data, given tangents do not pass influence on",
                    when=chose(LOCAL_OPTIONS[2])),
      Misconception("that is the natural spline, whose one linear system couples all points; "
                    "a Hermite segment depends only on its own two points and tangents",
                    when=chose(LOCAL_OPTIONS[3])))

teach(item_of(NOTEBOOK, "hermite-continuity"),
      Misconception("neighbouring segments share the tangent as well as the point, so the "
                    "join is smoother than C0",
                    when=chose(CONTINUITY_OPTIONS[0])),
      Misconception("nothing in eq. 7.7 matches the second derivatives of two neighbouring "
                    "segments: that is what the natural spline adds",
                    when=chose(CONTINUITY_OPTIONS[2])),
      Misconception("the tangent vectors are equal, length included, not only in direction: "
                    "that is more than G1",
                    when=chose(CONTINUITY_OPTIONS[3])))


#: The Hermite explorer's task: one segment from P_0 to P_1, tangents to be chosen.
STRAIGHT_POINTS = [[0.0, 0.0], [4.0, 2.0]]
STRAIGHT_START = [[2.0, 2.0], [2.0, -2.0]]
#: Within 1 % of the segment's length of the uniform motion along it (a pixel or two).
STRAIGHT_TOLERANCE = 0.01


def _straight_state(answer):
    if isinstance(answer, dict):
        return answer
    return {"points": STRAIGHT_POINTS, "tangents": answer}


def _tangents_of(state):
    tangents = np.asarray(_straight_state(state)["tangents"], dtype=float)
    if tangents.shape != (2, 2):
        raise ValueError(f"expected two tangents (x, y), got shape {tangents.shape}")
    return tangents


def _uniform_miss(state):
    state = _straight_state(state)
    points = np.asarray(state["points"], dtype=float)
    spline = course.hermite.HermiteSpline(points, _tangents_of(state))
    lam = np.linspace(0.0, 1.0, 201)
    uniform = points[0] + lam[:, None] * (points[1] - points[0])
    return float(np.max(np.linalg.norm(spline(lam) - uniform, axis=1)))


def _chord():
    return np.subtract(STRAIGHT_POINTS[1], STRAIGHT_POINTS[0])


def _along_chord(state):
    """Each tangent parallel to the segment (either way), to within a degree."""
    chord = _chord()
    tangents = _tangents_of(state)
    cross = np.abs(tangents[:, 0] * chord[1] - tangents[:, 1] * chord[0])
    return bool(np.all(cross <= np.radians(1.0) * np.linalg.norm(tangents, axis=1)
                       * np.linalg.norm(chord)))


def _validate_straight(state):
    if not np.allclose(np.asarray(_straight_state(state)["points"], float), STRAIGHT_POINTS):
        return "keep P_0 and P_1 where they are; change the tangents"
    miss = _uniform_miss(state)
    if miss > STRAIGHT_TOLERANCE * np.linalg.norm(_chord()):
        return (f"the segment is up to {miss:.2f} away from a uniform motion along the "
                "straight line")
    return None


teach(NOTEBOOK.explorer(
    "hermite-straight-explorer", 2,
    validate=_validate_straight,
    hints=[
        "A point that moves along the straight line at constant speed has the same velocity"
        " at every λ, at the two ends too",
        "The tangents DP_0 and DP_1 are the velocity dP/dλ at the ends; over λ from 0 to 1 "
        "a uniform motion covers the whole segment P_1 - P_0",
    ],
    covers=("7.8.5", "7.0.1"),
),
    Misconception("with zero tangents the point starts and stops at rest: the path is straight"
                  " but the speed is not constant (it eases in and out)",
                  when=lambda s: bool(np.allclose(_tangents_of(s), 0.0))),
    Misconception("the tangents lie along the segment, but their length (or sense) is not the "
                  "velocity of a uniform motion over λ from 0 to 1",
                  when=lambda s: not np.allclose(_tangents_of(s), 0.0) and _along_chord(s)),
    Misconception("a tangent leaves the line through P_0 and P_1, which bends the segment: "
                  "both must point along it",
                  when=lambda s: not np.allclose(_tangents_of(s), 0.0)
                  and not _along_chord(s)),
)
