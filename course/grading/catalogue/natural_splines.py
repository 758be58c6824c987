"""Items of ``02-natural-splines.ipynb`` (sections 7.3, 7.3.1, eq. 7.1-7.2)."""

import numpy as np

import course
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, chose, entry, item_of, teach

NOTEBOOK = Notebook("02-natural-splines")

#: The data values of the worked example (one coordinate of four points).
EXAMPLE_VALUES = (1, 3, 2, 0)


def _equation_count():
    system = course.natural.natural_spline_equations(5)
    n = len(system.segments)
    interior = 4 * (n - 1)
    return (n, len(system.unknowns), interior, len(system.equations) - interior)


NOTEBOOK.value(
    "natural-equation-count", 2,
    expected=_equation_count,
    hints=[
        "Count the segments first, then the coefficients of one cubic per segment",
        "Count in this order: segments between consecutive points; coefficients per cubic "
        "(eq. 7.1); at each interior point list the conditions (which positions, which "
        "derivatives); what is left must come from the two ends",
    ],
    covers=("7.8.4", "7.0.1"),
)

NOTEBOOK.value(
    "natural-coefficients", 3,
    expected=lambda: course.natural.solve_natural_spline_symbolically(list(EXAMPLE_VALUES)),
    forbidden=["course.natural:solve_natural_spline_symbolically",
               "course.natural:NaturalSpline"],
    hints=[
        "Write the conditions of 7.3.1 as equations in the 12 unknowns and let SymPy solve"
        " them",
        "Positions x_i(0) = x_i, x_i(1) = x_{i+1}; first and second derivatives equal at "
        "the two interior joints; second derivative 0 at both ends. Row i holds a_0, a_1, "
        "a_2, a_3 of segment i (eq. 7.1)",
    ],
    covers=("7.8.4", "7.0.1"),
)


def _clamped_coefficients(points, start, end):
    """The 4n coefficients of the clamped cubic spline, from the conditions of 7.3.1.

    Unknowns a_{i,0..3} of x_i(λ) = Σ a_{i,k} λ^k (eq. 7.1), one column per coordinate:
    positions at both ends of each segment, first and second derivatives equal at each
    interior point, and the first derivative given at P_0 and P_n (clamped ends).
    """
    points = np.asarray(points, dtype=float)
    n = len(points) - 1
    rows, rhs = [], []

    def row(i, k_values):
        r = np.zeros(4 * n)
        r[4 * i:4 * i + 4] = k_values
        return r

    value = {0: [1, 0, 0, 0], 1: [1, 1, 1, 1]}
    slope = {0: [0, 1, 0, 0], 1: [0, 1, 2, 3]}
    bend = {0: [0, 0, 2, 0], 1: [0, 0, 2, 6]}
    for i in range(n):
        rows += [row(i, value[0]), row(i, value[1])]
        rhs += [points[i], points[i + 1]]
    for i in range(n - 1):
        for kind in (slope, bend):
            rows.append(row(i, kind[1]) - row(i + 1, kind[0]))
            rhs.append(np.zeros(points.shape[1]))
    rows += [row(0, slope[0]), row(n - 1, slope[1])]
    rhs += [np.asarray(start, dtype=float), np.asarray(end, dtype=float)]
    return np.linalg.solve(np.array(rows), np.array(rhs)).reshape(n, 4, -1)


def _clamped_moments(points, start, end):
    a = _clamped_coefficients(points, start, end)
    inner = 2.0 * a[:, 2, :]                                  # x_i''(0) = 2 a_2
    last = 2.0 * a[-1, 2, :] + 6.0 * a[-1, 3, :]              # x_{n-1}''(1)
    return np.vstack([inner, last[None, :]])


def _clamped_cases(rng):
    cases = [case(np.array([[0.0, 0.0], [1.0, 1.0]]), [1.0, 1.0], [1.0, 1.0]),   # a line
             case(np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]), [0.0, 0.0], [0.0, 0.0]),
             case(np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]), [1.0, 3.0], [1.0, -1.0]),
             case(np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 1.0], [3.0, 1.0, 2.0],
                            [4.0, 0.0, 0.0]]), [1.0, 0.0, 0.0], [0.0, -1.0, 1.0])]
    for n_points, dim in ((5, 2), (7, 3), (12, 2)):
        cases.append(case(rng.uniform(-5, 5, size=(n_points, dim)),
                          rng.uniform(-3, 3, dim), rng.uniform(-3, 3, dim)))
    return cases


def _moments_model(ends="clamped", diagonal=2.0, start_sign=1.0, tangents=True):
    """The tridiagonal moment system with one mistake switched on."""
    def moments(points, start, end):
        p = np.asarray(points, dtype=float)
        n = len(p) - 1
        t0 = np.asarray(start, dtype=float) * (1.0 if tangents else 0.0)
        t1 = np.asarray(end, dtype=float) * (1.0 if tangents else 0.0)
        system = 4 * np.eye(n + 1) + np.eye(n + 1, k=1) + np.eye(n + 1, k=-1)
        rhs = np.zeros_like(p)
        rhs[1:-1] = 6 * (p[2:] - 2 * p[1:-1] + p[:-2])
        if ends == "natural":
            system[0, :], system[-1, :] = 0, 0
            system[0, 0] = system[-1, -1] = 1
            return np.linalg.solve(system, rhs)
        system[0, 0] = system[-1, -1] = diagonal
        rhs[0] = 6 * start_sign * (p[1] - p[0] - t0)
        rhs[-1] = 6 * (t1 - (p[-1] - p[-2]))
        return np.linalg.solve(system, rhs)
    return moments


teach(NOTEBOOK.function(
    "natural-clamped-moments", 3,
    name="clamped_second_derivatives",
    reference=_clamped_moments,
    cases=_clamped_cases,
    forbidden=["course.natural:NaturalSpline",
               "course.natural:solve_natural_spline_symbolically"],
    hints=[
        "Only the two end conditions change: the interior rows of the moment system stay "
        "as for the natural spline; write the given end tangent with the moments of the "
        "first (and the last) segment",
        "x_0'(0) = P_1 - P_0 - (2 M_0 + M_1)/6 and x_{n-1}'(1) = P_n - P_{n-1} + (M_{n-1} + "
        "2 M_n)/6: set them to the given tangents, which gives two more rows; solve the "
        "(n+1) x (n+1) system",
    ],
    covers=("7.8.4", "7.0.1"),
),
    Misconception(
        "these are the natural ends (M_0 = M_n = 0): clamped ends prescribe the tangent "
        "at P_0 and P_n instead, so M_0 and M_n are unknowns of the system",
        model=_moments_model(ends="natural")),
    Misconception(
        "the given end tangents were ignored (taken as 0): they enter the right-hand side "
        "of the two end rows",
        model=_moments_model(tangents=False)),
    Misconception(
        "an end row has 4 on its diagonal: the end point has a neighbour on one side only, "
        "and its row reads 2 M_0 + M_1 (and M_{n-1} + 2 M_n)",
        model=_moments_model(diagonal=4.0)),
    Misconception(
        "the start row has the wrong sign: at P_0 it is 2 M_0 + M_1 = 6 ((P_1 - P_0) - "
        "T_0), the mirror image of the end row",
        model=_moments_model(start_sign=-1.0)),
)


def _point_cases(rng):
    square = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0], [4.0, 0.0]])
    cases = [case(square, 0.0), case(square, 3.0), case(square, 1.0), case(square, 1.5),
             case(np.array([[0.0, 0.0], [2.0, 2.0]]), 0.25)]
    for n_points, dim in ((5, 2), (6, 3), (9, 3)):
        points = rng.uniform(-5, 5, size=(n_points, dim))
        cases.append(case(points, float(rng.uniform(0, n_points - 1))))
    return cases


NOTEBOOK.function(
    "natural-spline-point", 3,
    name="natural_spline_point",
    reference=lambda points, u: course.natural.NaturalSpline(points)(u),
    cases=_point_cases,
    forbidden=["course.natural:NaturalSpline",
               "course.natural:solve_natural_spline_symbolically"],
    hints=[
        "Find the segment that holds u, then evaluate that segment's cubic at its local "
        "parameter",
        "Segment i = min(floor(u), n-1), λ = u - i; with the M_i: a_0 = P_i, a_1 = P_{i+1}"
        " - P_i - (2 M_i + M_{i+1}) / 6, a_2 = M_i / 2, a_3 = (M_{i+1} - M_i) / 6",
    ],
    covers=("7.8.4", "7.0.1"),
)

LOCAL_OPTIONS = ("only segments 1 and 2", "segments 0 to 3", "every segment",
                 "only segment 2")

NOTEBOOK.choice(
    "natural-local-control", 1,
    answer="every segment",
    options=LOCAL_OPTIONS,
    hints=[
        "The coefficients come from one linear system that couples all the points",
        "Try it: move P_2 of a NaturalSpline and compare each segment's coefficients before "
        "and after",
    ],
    covers=("7.8.4",),
)

END_OPTIONS = ("the first derivative is 0 at P_0 and P_n",
               "the second derivative is 0 at P_0 and P_n",
               "the curve is closed (P_n joins P_0 smoothly)",
               "the third derivative is continuous at P_1 and P_{n-1}")

NOTEBOOK.choice(
    "natural-end-condition", 1,
    answer=END_OPTIONS[1],
    options=END_OPTIONS,
    hints=[
        "What does 'natural' mean for a bent strip that is free at its ends?",
        "The interior conditions fix everything but two conditions; the natural spline "
        "makes the curve straighten out at both ends (no bending there)",
    ],
    covers=("7.8.4",),
)

NOTEBOOK.manual(
    "natural-explain", 3,
    rubric=[
        ("idea", 1,
         "spline interpolation joins low-degree pieces through all $n + 1$ points instead "
         "of one polynomial of degree $n$; each coordinate is handled separately"),
        ("conditions", 1.5,
         "each segment is a cubic in $\\lambda \\in [0, 1]$ ($4n$ unknowns per coordinate); "
         "$4(n - 1)$ "
         "conditions at the interior points (positions, first and second derivatives) and "
         "4 at the ends (end positions, second derivative 0)"),
        ("drawback", 0.5,
         "no local control: moving one point changes every segment"),
    ],
    covers=("7.8.4", "7.0.1"),
)


def _natural_matrix(values, ends="natural"):
    """The n x 4 coefficients of 7.3.1 for one coordinate, solved by SymPy (for models)."""
    import sympy

    lam = sympy.Symbol("lambda")
    n = len(values) - 1
    a = sympy.symbols(f"a0:{4 * n}")
    seg = [sum(a[4 * i + k] * lam**k for k in range(4)) for i in range(n)]
    eqs = []
    for i in range(n):
        eqs += [seg[i].subs(lam, 0) - values[i], seg[i].subs(lam, 1) - values[i + 1]]
    for i in range(n - 1):
        for k in (1, 2):
            eqs.append(sympy.diff(seg[i], lam, k).subs(lam, 1)
                       - sympy.diff(seg[i + 1], lam, k).subs(lam, 0))
    k = 1 if ends == "flat" else 2
    eqs += [sympy.diff(seg[0], lam, k).subs(lam, 0), sympy.diff(seg[-1], lam, k).subs(lam, 1)]
    solution = sympy.solve(eqs, a)
    return sympy.Matrix(n, 4, [solution[s] for s in a])


teach(item_of(NOTEBOOK, "natural-equation-count"),
      Misconception("the points were counted as segments: n+1 points are joined by n "
                    "segments, one cubic each",
                    when=entry(0, lambda v: v == len(EXAMPLE_VALUES) + 2)),
      Misconception("an interior point gives four conditions, not three: the position of the "
                    "segment that ends there, the position of the one that starts there, and "
                    "equal first and second derivatives",
                    when=entry(2, lambda v: v == 3 * 4)),
      Misconception("the ends give four conditions, not two: the two end positions as well as "
                    "the second derivative 0 at P_0 and P_n",
                    when=entry(3, lambda v: v == 2)),
      Misconception("the tuple has four counts: segments, unknowns, interior conditions, end "
                    "conditions (the end conditions are missing)",
                    when=lambda got: isinstance(got, (tuple, list)) and len(got) == 3))

teach(item_of(NOTEBOOK, "natural-coefficients"),
      Misconception("rows and columns are exchanged: row i holds the four coefficients a_0 ... "
                    "a_3 of segment i",
                    when=lambda got: np.shape(got) == (4, len(EXAMPLE_VALUES) - 1)),
      Misconception("a first derivative of 0 at the ends is a clamped spline with flat ends; "
                    "the natural spline sets the second derivative to 0 there",
                    model=lambda: _natural_matrix(list(EXAMPLE_VALUES), ends="flat")),
      Misconception("the columns run from a_3 down to a_0: eq. 7.1 writes x_i(λ) = a_0 + a_1 λ "
                    "+ a_2 λ² + a_3 λ³, increasing powers",
                    model=lambda: _natural_matrix(list(EXAMPLE_VALUES))[:, ::-1]))


def _natural_moments(points):
    return _moments_model(ends="natural")(points, 0.0, 0.0)


def _natural_point_model(mistake):
    def point(points, u):
        p = np.asarray(points, dtype=float)
        n = len(p) - 1
        i = min(int(np.floor(u)), n - 1)
        t = u - i
        if mistake == "linear":
            return (1 - t) * p[i] + t * p[i + 1]
        if mistake == "off-the-end" and int(np.floor(u)) >= n:
            return np.zeros(p.shape[1])
        m = _natural_moments(p)
        a1 = p[i + 1] - p[i] - (2 * m[i] + m[i + 1]) / 6
        if mistake == "a1":
            a1 = p[i + 1] - p[i] - (m[i] + 2 * m[i + 1]) / 6
        return p[i] + a1 * t + m[i] / 2 * t**2 + (m[i + 1] - m[i]) / 6 * t**3
    return point


teach(item_of(NOTEBOOK, "natural-spline-point"),
      Misconception("the slope coefficient has its weights the wrong way round: a_1 = P_{i+1} - "
                    "P_i - (2 M_i + M_{i+1})/6, the 2 going with the segment's own start",
                    model=_natural_point_model("a1")),
      Misconception("u = n fell off the end: it belongs to the last segment i = n-1 at λ = 1, "
                    "not to a segment n that does not exist",
                    model=_natural_point_model("off-the-end"), raises="IndexError"),
      Misconception("that is linear interpolation, the control graph: each segment of the "
                    "spline is a cubic whose a_2 and a_3 come from the moments M_i",
                    model=_natural_point_model("linear")))

teach(item_of(NOTEBOOK, "natural-local-control"),
      Misconception("a Hermite-like view: moving P_2 changes the right-hand side of one "
                    "system that couples all the moments, so its effect does not stop at the "
                    "neighbouring segments",
                    when=chose(LOCAL_OPTIONS[0])),
      Misconception("that is the local control of a cubic B-spline (d sections per point); "
                    "the natural spline has no such limit",
                    when=chose(LOCAL_OPTIONS[1])),
      Misconception("P_2 ends segment 1 as well as starting segment 2, and through the moment "
                    "system it reaches further still",
                    when=chose(LOCAL_OPTIONS[3])))

teach(item_of(NOTEBOOK, "natural-end-condition"),
      Misconception("a first derivative of 0 at the ends would be a clamped spline with flat "
                    "tangents; 'natural' means no bending at the free ends",
                    when=chose(END_OPTIONS[0])),
      Misconception("a closed (periodic) spline has no ends at all; the natural spline is open"
                    " and its two end conditions concern P_0 and P_n",
                    when=chose(END_OPTIONS[2])),
      Misconception("cubic pieces already fix the interior conditions; the two missing "
                    "conditions belong at the ends, not at P_1 and P_{n-1}",
                    when=chose(END_OPTIONS[3])))


#: The natural spline explorer's task: move P_2 only, so that the spline is the straight
#: line from P_0 to P_3 run at constant speed (uniform parameters).
LINE_START = [[0.0, 0.0], [1.0, 1.0], [2.5, 0.5], [3.0, 3.0]]
#: Within 1 % of the line's length of the uniform motion along it (a pixel or two).
LINE_TOLERANCE = 0.01


def _line_points(answer):
    points = answer["points"] if isinstance(answer, dict) else answer
    points = np.asarray(points, dtype=float)
    if points.shape != (4, 2):
        raise ValueError(f"expected the four points P_0 ... P_3, got shape {points.shape}")
    return points


def _others_kept(state):
    points = _line_points(state)
    return bool(np.allclose(np.delete(points, 2, axis=0), np.delete(LINE_START, 2, axis=0)))


def _line_miss(state):
    points = _line_points(state)
    u = np.linspace(0.0, 3.0, 301)
    uniform = points[0] + (u / 3.0)[:, None] * (points[3] - points[0])
    return float(np.max(np.linalg.norm(course.natural.NaturalSpline(points)(u) - uniform,
                                       axis=1)))


def _p2_on_line(state):
    points = _line_points(state)
    chord, offset = points[3] - points[0], points[2] - points[0]
    return abs(chord[0] * offset[1] - chord[1] * offset[0]) <= 1e-3 * (chord @ chord)


def _validate_line(state):
    if isinstance(state, dict) and state.get("parametrization", "uniform") != "uniform":
        return "keep the chapter's uniform parameters (one unit of u per segment)"
    if not _others_kept(state):
        return "move P_2 only; P_0, P_1 and P_3 stay where they are"
    miss = _line_miss(state)
    length = float(np.linalg.norm(np.subtract(LINE_START[3], LINE_START[0])))
    if miss > LINE_TOLERANCE * length:
        return f"the spline is up to {miss:.2f} away from the uniform motion along the line"
    return None


teach(NOTEBOOK.explorer(
    "natural-straight-explorer", 2,
    validate=_validate_line,
    hints=[
        "A motion along a line at constant speed has second derivative 0 everywhere: which "
        "conditions of 7.3.1 does it meet, and so when is it the natural spline?",
        "With uniform parameters each segment takes one unit of u: a constant speed covers "
        "equal distances in equal steps of u",
    ],
    covers=("7.8.4", "7.0.1"),
),
    Misconception("P_2 is on the line but not where it should be: the path is straight, but "
                  "with one unit of u per segment unequal spacing makes the speed change",
                  when=lambda s: _others_kept(s) and _p2_on_line(s)),
    Misconception("P_2 is off the line, and that bends every segment of the natural spline, "
                  "not only the two next to P_2 (no local control)",
                  when=lambda s: _others_kept(s) and not _p2_on_line(s)),
    Misconception("other points were moved: only P_2 may move, P_0, P_1 and P_3 stay",
                  when=lambda s: not _others_kept(s)),
)
