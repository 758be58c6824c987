"""Items of ``02-natural-splines.ipynb`` (sections 7.3, 7.3.1, eq. 7.1-7.2)."""

import numpy as np

import course
from course.grading.items import Notebook, case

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


def _second_derivatives(points):
    spline = course.natural.NaturalSpline(points)
    inner = 2.0 * spline.coefficients[:, 2, :]        # a_2 = M_i / 2 at unit spacing
    return np.vstack([inner, np.zeros((1, spline.dim))])   # M_n = 0 (natural end)


def _spline_cases(rng):
    cases = [case(np.array([[0.0, 0.0], [1.0, 1.0]])),           # one segment: a line
             case(np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])),
             case(np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 1.0], [3.0, 1.0, 2.0],
                            [4.0, 0.0, 0.0]]))]
    for n_points, dim in ((5, 2), (7, 3), (12, 2)):
        cases.append(case(rng.uniform(-5, 5, size=(n_points, dim))))
    return cases


NOTEBOOK.function(
    "natural-second-derivatives", 3,
    name="second_derivatives",
    reference=_second_derivatives,
    cases=_spline_cases,
    forbidden=["course.natural:NaturalSpline",
               "course.natural:solve_natural_spline_symbolically"],
    hints=[
        "Work with the second derivatives M_i at the points: the conditions of 7.3.1 link "
        "each one to its two neighbours only, so the system is tridiagonal",
        "M_0 = M_n = 0; for 0 < i < n, M_{i-1} + 4 M_i + M_{i+1} = 6 (P_{i+1} - 2 P_i + "
        "P_{i-1}), one right-hand side column per coordinate; solve the (n-1) x (n-1) "
        "system",
    ],
    covers=("7.8.4", "7.0.1"),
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
