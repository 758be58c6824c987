"""Items of ``02-natural-splines.ipynb`` (sections 7.3, 7.3.1, eq. 7.1-7.2)."""

import numpy as np

import course
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, teach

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
        "n+1 points give n segments and 4n unknowns; each of the n-1 interior points gives"
        " four conditions (two positions, two derivatives), the two ends the remaining "
        "ones",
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

LOCAL_OPTIONS = ("only segments 1 and 2", "segments 0 to 3", "every segment")

NOTEBOOK.choice(
    "natural-local-control", 1,
    answer="every segment",
    options=LOCAL_OPTIONS,
    hints=[
        "The coefficients come from one linear system that couples all the points",
        "Try it: move P_2 of a NaturalSpline and compare the coefficients of every segment",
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
         "spline interpolation joins low-degree pieces through all n+1 points instead of "
         "one polynomial of degree n; each coordinate is handled separately"),
        ("conditions", 1.5,
         "each segment is a cubic in λ ∈ [0, 1] (4n unknowns per coordinate); 4(n-1) "
         "conditions at the interior points (positions, first and second derivatives) and "
         "4 at the ends (end positions, second derivative 0)"),
        ("drawback", 0.5,
         "no local control: moving one point changes every segment"),
    ],
    covers=("7.8.4", "7.0.1"),
)
