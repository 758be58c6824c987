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
    "surface-point", 3, name="surface_point",
    reference=lambda grid, lam, gam: course.bezier.BezierSurface(grid)(lam, gam),
    cases=_surface_cases,
    forbidden=["course.bezier:BezierSurface", "course.bezier:BezierCurve"],
    hint="P_{i,j} is grid[i, j]; i goes with λ and B_{i,m}, j with γ and B_{j,n}",
    covers=("7.8.7", "7.0.3"),
)

CORNER_OPTIONS = ("P_{0,0}", "P_{0,n}", "P_{m,0}", "P_{m,n}", "P_{1,1}",
                  "every control point on the border of the grid")

NOTEBOOK.choice(
    "surface-corners", 1, answer={"P_{0,0}", "P_{0,n}", "P_{m,0}", "P_{m,n}"},
    options=CORNER_OPTIONS,
    hint="Along each border the surface is a Bézier curve: which of its points does it "
         "pass through?",
    covers=("7.8.7", "7.0.3"),
)

NOTEBOOK.value(
    "surface-boundary-curve", 2,
    expected=lambda: GRID[:, 0].copy(),
    hint="At γ = 0 only the weights B_{0,n}(γ) survive; the result has one point per i",
    covers=("7.8.7", "7.0.3"),
)


def _weights():
    b_lam = course.bezier.BezierCurve(np.zeros((3, 2))).basis(0.5)
    b_gam = course.bezier.BezierCurve(np.zeros((4, 2))).basis(0.25)
    return np.outer(b_lam, b_gam)


NOTEBOOK.value(
    "surface-weights", 2, expected=_weights,
    forbidden=["course.bezier:BezierSurface"],
    hint="Entry [i, j] is B_{i,2}(λ) B_{j,3}(γ) at λ = 0.5, γ = 0.25",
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
    "surface-isocurve", 3, name="isocurve_control_points",
    reference=_isocurve, cases=_isocurve_cases,
    forbidden=["course.bezier:BezierSurface", "course.bezier:BezierCurve"],
    hint="Fixing γ turns each row i of the grid into one point Q_i",
    covers=("7.8.7", "7.0.3"),
)

NOTEBOOK.manual("surface-explain", 2, covers=("7.8.7",))
