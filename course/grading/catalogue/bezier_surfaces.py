"""Items of ``05-bezier-surfaces.ipynb`` (section 7.4.3, eq. 7.15)."""

import numpy as np

import course
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, teach

NOTEBOOK = Notebook("05-bezier-surfaces")

#: The 3 x 4 grid of control points P_{i,j} (i = 0..2, j = 0..3) the notebook prints.
GRID = np.array([
    [[0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [2.0, 0.0, 1.0], [3.0, 0.0, 0.0]],
    [[0.0, 1.0, 1.0], [1.0, 1.0, 3.0], [2.0, 1.0, 3.0], [3.0, 1.0, 1.0]],
    [[0.0, 2.0, 0.0], [1.0, 2.0, 1.0], [2.0, 2.0, 2.0], [3.0, 2.0, 0.5]],
])


def _partials(grid, lam, gam):
    """∂P/∂λ and ∂P/∂γ of eq. 7.15, from Bézier curves of the rows and columns."""
    grid = np.asarray(grid, dtype=float)
    columns = np.array([course.bezier.BezierCurve(row)(gam) for row in grid])
    rows = np.array([course.bezier.BezierCurve(grid[:, j])(lam) for j in range(grid.shape[1])])
    return (course.bezier.BezierCurve(columns)(lam, 1), course.bezier.BezierCurve(rows)(gam, 1))


def _normal_reference(grid, lam, gam):
    d_lam, d_gam = _partials(grid, lam, gam)
    normal = np.cross(d_lam, d_gam)
    return normal / np.linalg.norm(normal)


def _normal_cases(rng):
    cases = [case(GRID, 0.5, 0.5), case(GRID, 0.0, 0.0), case(GRID, 1.0, 1.0),
             case(GRID, 0.25, 0.75),
             case([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 1.0]]],
                  0.5, 0.5)]
    kept = 0
    while kept < 4:
        shape = ((2, 3, 3), (4, 3, 3), (3, 5, 3), (5, 6, 3))[kept]
        base = np.stack(np.meshgrid(np.arange(shape[0]), np.arange(shape[1]),
                                    indexing="ij"), axis=-1).astype(float)
        grid = np.concatenate([base, np.zeros(shape[:2] + (1,))], axis=-1)
        grid = grid + rng.uniform(-0.3, 0.3, size=shape)
        lam, gam = (float(x) for x in rng.uniform(0, 1, 2))
        if np.linalg.norm(np.cross(*_partials(grid, lam, gam))) > 0.1:
            cases.append(case(grid, lam, gam))
            kept += 1
    return cases


def _normal_model(order=1.0, unit=True, corner=False):
    def normal(grid, lam, gam):
        from math import comb

        g = np.asarray(grid, dtype=float)
        m, n = g.shape[0] - 1, g.shape[1] - 1
        if corner:
            v = np.cross(g[1, 0] - g[0, 0], g[0, 1] - g[0, 0])
            return v / np.linalg.norm(v)

        def bern(k, i, x):
            return comb(k, i) * x**i * (1 - x) ** (k - i) if 0 <= i <= k else 0.0

        def slope(k, i, x):
            return k * (bern(k - 1, i - 1, x) - bern(k - 1, i, x))

        d_lam = sum(slope(m, i, lam) * bern(n, j, gam) * g[i, j]
                    for i in range(m + 1) for j in range(n + 1))
        d_gam = sum(bern(m, i, lam) * slope(n, j, gam) * g[i, j]
                    for i in range(m + 1) for j in range(n + 1))
        v = order * np.cross(d_lam, d_gam)
        return v / np.linalg.norm(v) if unit else v
    return normal


teach(NOTEBOOK.function(
    "surface-normal", 3,
    name="surface_normal",
    reference=_normal_reference,
    cases=_normal_cases,
    forbidden=["course.bezier:BezierSurface", "course.bezier:BezierCurve"],
    hints=[
        "The normal is perpendicular to the two curves through the point: the curve of "
        "constant γ and the curve of constant λ (eq. 7.15 with one parameter fixed)",
        "∂P/∂λ = Σ_i Σ_j P_{i,j} B'_{i,m}(λ) B_{j,n}(γ) and likewise ∂P/∂γ, with B'_{i,m} = "
        "m (B_{i-1,m-1} - B_{i,m-1}); the normal is ∂P/∂λ × ∂P/∂γ, in that order, divided by "
        "its length",
    ],
    covers=("7.8.7", "7.0.3"),
),
    Misconception(
        "the normal points to the other side: take the cross product in the order ∂P/∂λ × "
        "∂P/∂γ (λ goes with the first index i of the grid)",
        model=_normal_model(order=-1.0)),
    Misconception(
        "the cross product was not divided by its length: a unit normal has length 1",
        model=_normal_model(unit=False)),
    Misconception(
        "that is the normal of the control net at P_{0,0}, the same for every λ, γ: the "
        "surface's normal changes from point to point and comes from its partial "
        "derivatives there",
        model=_normal_model(corner=True)),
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
    forbidden=["course.bezier:BezierSurface"],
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
    forbidden=["course.bezier:BezierSurface", "course.bezier:BezierCurve"],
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
