"""Items of ``05-bezier-surfaces.ipynb`` (section 7.4.3, eq. 7.15)."""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("05-bezier-surfaces")

#: The 3 x 4 grid of control points P_{i,j} (i = 0..2, j = 0..3) the notebook prints.
GRID = np.array([
    [[0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [2.0, 0.0, 1.0], [3.0, 0.0, 0.0]],
    [[0.0, 1.0, 1.0], [1.0, 1.0, 3.0], [2.0, 1.0, 3.0], [3.0, 1.0, 1.0]],
    [[0.0, 2.0, 0.0], [1.0, 2.0, 1.0], [2.0, 2.0, 2.0], [3.0, 2.0, 0.5]],
])


def _surface_cases(rng):
    cases = [case(GRID, 0.0, 0.0), case(GRID, 1.0, 0.0), case(GRID, 0.0, 1.0),
             case(GRID, 0.5, 0.5), case(GRID, 0.25, 0.75)]
    for shape in ((2, 2, 3), (4, 3, 3), (1, 3, 2), (5, 6, 3)):
        cases.append(case(rng.uniform(-3, 3, size=shape), float(rng.uniform()),
                          float(rng.uniform())))
    return cases


NOTEBOOK.function(
    "surface-point", 3,
    name="surface_point",
    reference=lambda grid, lam, gam: course.bezier_surface.BezierSurface(grid)(lam, gam),
    cases=_surface_cases,
    forbidden=["course.bezier_surface:BezierSurface", "course.bezier:BezierCurve"],
    hints=[
        "A surface point blends all the grid points with products of two Bernstein weights",
        "P(λ, γ) = Σ_i Σ_j grid[i, j] B_{i,m}(λ) B_{j,n}(γ) (eq. 7.15); i goes with λ and "
        "m = rows - 1, j with γ and n = columns - 1",
    ],
    covers=("7.8.7", "7.0.3"),
)

CORNER_OPTIONS = ("P_{0,0}", "P_{0,n}", "P_{m,0}", "P_{m,n}", "P_{1,1}",
                  "every control point on the border of the grid")

NOTEBOOK.choice(
    "surface-corners", 1,
    answer={"P_{0,0}", "P_{0,n}", "P_{m,0}", "P_{m,n}"},
    options=CORNER_OPTIONS,
    hints=[
        "Along each border the surface is a Bézier curve: which of its points does it pass"
        " through?",
        "Set λ and γ to 0 or 1: only one product B_{i,m} B_{j,n} is non-zero at each "
        "corner",
    ],
    covers=("7.8.7", "7.0.3"),
)

NOTEBOOK.value(
    "surface-boundary-curve", 2,
    expected=lambda: GRID[:, 0].copy(),
    hints=[
        "Fix γ = 0 and ask which weights in γ survive",
        "At γ = 0 only B_{0,n}(γ) = 1 is non-zero, so the border curve's control points "
        "are grid[i, 0], one per row i",
    ],
    covers=("7.8.7", "7.0.3"),
)


def _weights():
    b_lam = course.bezier.BezierCurve(np.zeros((3, 2))).basis(0.5)
    b_gam = course.bezier.BezierCurve(np.zeros((4, 2))).basis(0.25)
    return np.outer(b_lam, b_gam)


NOTEBOOK.value(
    "surface-weights", 2,
    expected=_weights,
    forbidden=["course.bezier_surface:BezierSurface"],
    hints=[
        "Each grid point's weight is a product of a weight in λ and a weight in γ",
        "Entry [i, j] is B_{i,2}(0.5) B_{j,3}(0.25): the outer product of the two rows of "
        "Bernstein values",
    ],
    covers=("7.8.7", "7.8.3"),
)


def _isocurve(grid, gam):
    return np.array([course.bezier.BezierCurve(row)(gam) for row in np.asarray(grid)])


def _isocurve_cases(rng):
    cases = [case(GRID, 0.0), case(GRID, 1.0), case(GRID, 0.5)]
    for shape in ((2, 2, 3), (4, 3, 3), (3, 5, 2)):
        cases.append(case(rng.uniform(-3, 3, size=shape), float(rng.uniform())))
    return cases


NOTEBOOK.function(
    "surface-isocurve", 3,
    name="isocurve_control_points",
    reference=_isocurve,
    cases=_isocurve_cases,
    forbidden=["course.bezier_surface:BezierSurface", "course.bezier:BezierCurve"],
    hints=[
        "Fixing γ turns each row i of the grid into one point Q_i",
        "Q_i = Σ_j grid[i, j] B_{j,n}(γ); the isocurve is the Bézier curve of Q_0 ... Q_m "
        "in λ",
    ],
    covers=("7.8.7", "7.0.3"),
)

NOTEBOOK.manual(
    "surface-explain", 2,
    rubric=[
        ("definition", 1,
         "a grid of (m+1) × (n+1) control points P_{i,j}, two parameters λ, γ ∈ [0, 1], "
         "and eq. 7.15 with products of Bernstein polynomials"),
        ("properties", 1,
         "two properties shared with curves, e.g. the four corners, the border curves, the"
         " convex hull, or that fixing one parameter gives a Bézier curve (without calling"
         " the two families of curves orthogonal)"),
    ],
    covers=("7.8.7",),
)
