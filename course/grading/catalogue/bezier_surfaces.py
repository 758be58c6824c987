"""Items of ``05-bezier-surfaces.ipynb`` (section 7.4.3, eq. 7.15)."""

import numpy as np

import course
import course.bezier_surface
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, includes, item_of, lacks, teach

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
    forbidden=["course.bezier_surface:BezierSurface", "course.bezier:BezierCurve"],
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
        "Set γ = 0 in eq. 7.15: which Bernstein polynomial in γ is 1 there, and which are "
        "0? What is left is a Bézier curve in λ; read its control points off the grid",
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
         "a grid of $(m + 1) \\times (n + 1)$ control points $P_{i,j}$, two parameters "
         "$\\lambda, \\gamma \\in [0, 1]$, "
         "and eq. 7.15 with products of Bernstein polynomials"),
        ("properties", 1,
         "two properties shared with curves, e.g. the four corners, the border curves, the"
         " convex hull, or that fixing one parameter gives a Bézier curve (the chapter's "
         "'two sets of orthogonal Bézier curves' is accepted: one family per parameter)"),
    ],
    covers=("7.8.7",),
)


def _bern(n, t):
    from math import comb

    return np.array([comb(n, k) * t**k * (1 - t) ** (n - k) for k in range(n + 1)])


teach(item_of(NOTEBOOK, "surface-corners"),
      Misconception("an inner control point is not on the surface: B_{1,m}(λ) B_{1,n}(γ) is "
                    "below 1 for every λ, γ",
                    when=includes("P_{1,1}")),
      Misconception("along a border the surface is a Bézier curve, which passes through its "
                    "end points only, not through every border point",
                    when=includes(CORNER_OPTIONS[5])),
      Misconception("there are four corners: at (λ, γ) = (0, 1) and (1, 0) a single product "
                    "B_{i,m} B_{j,n} is 1 as well",
                    when=lambda got: lacks("P_{0,n}")(got) or lacks("P_{m,0}")(got)),
      Misconception("at (λ, γ) = (0, 0) and (1, 1) one product B_{i,m} B_{j,n} is 1 and the "
                    "surface meets a grid point",
                    when=lambda got: lacks("P_{0,0}")(got) or lacks("P_{m,n}")(got)))

teach(item_of(NOTEBOOK, "surface-boundary-curve"),
      Misconception("that is the border λ = 0 (row 0 of the grid): γ goes with the second "
                    "index j, so γ = 0 picks a column",
                    model=lambda: GRID[0].copy()),
      Misconception("that is the border γ = 1: at γ = 0 the weight B_{0,n}(0) = 1 belongs to "
                    "j = 0",
                    model=lambda: GRID[:, -1].copy()),
      Misconception("the border curve has one control point per row i of the grid, all from "
                    "the column that γ = 0 selects, not part of a row",
                    model=lambda: GRID[0, :3].copy()))

teach(item_of(NOTEBOOK, "surface-weights"),
      Misconception("rows and columns are exchanged: entry [i, j] has i with λ (m+1 = 3 rows) "
                    "and j with γ",
                    when=lambda got: np.shape(got) == (4, 3)),
      Misconception("λ and γ are exchanged: λ = 0.5 goes with the index i of degree m = 2, γ = "
                    "0.25 with j",
                    model=lambda: np.outer(_bern(2, 0.25), _bern(3, 0.5))),
      Misconception("the weights of eq. 7.15 multiply, B_{i,m}(λ) B_{j,n}(γ); added, they do "
                    "not sum to 1 over the grid",
                    model=lambda: np.add.outer(_bern(2, 0.5), _bern(3, 0.25))))


def _isocurve_model(mistake):
    def isocurve(grid, gam):
        g = np.asarray(grid, dtype=float)
        m, n = g.shape[0] - 1, g.shape[1] - 1
        if mistake == "axis":
            return np.einsum("i,ijk->jk", _bern(m, gam), g)
        if mistake == "first-column":
            return g[:, 0]
        return np.einsum("j,ijk->ik", _bern(n, 1 - gam), g)
    return isocurve


teach(item_of(NOTEBOOK, "surface-isocurve"),
      Misconception("the wrong index was blended: γ goes with j, so fixing γ turns each row i "
                    "into one point, not each column",
                    model=_isocurve_model("axis")),
      Misconception("that is the isocurve at γ = 0 only: blend each row with the weights "
                    "B_{j,n}(γ) of the given γ",
                    model=_isocurve_model("first-column")),
      Misconception("the weights are B_{j,n}(γ), not B_{j,n}(1-γ): at γ = 0 the first column "
                    "counts, at γ = 1 the last",
                    model=_isocurve_model("reversed")))


#: The surface explorer's task: the "hill" grid of the explorer, heights of the inner
#: points only, so that the patch's centre P(½, ½) is at SURFACE_TARGET.
SURFACE_TARGET = (1.5, 1.5, 2.0)
#: Within 0.02 (under 1 % of the patch's size).
SURFACE_TOLERANCE = 0.02


def _hill():
    u, v = np.meshgrid(np.linspace(0.0, 3.0, 4), np.linspace(0.0, 3.0, 4), indexing="ij")
    heights = np.array([[0.0, 0.5, 0.5, 0.0], [0.5, 2.5, 1.5, 0.5],
                        [0.5, 1.0, 2.5, 0.5], [0.0, 0.5, 0.5, 0.0]])
    return np.stack([u, v, heights], axis=-1)


def _grid_of(answer):
    grid = np.asarray(answer["grid"] if isinstance(answer, dict) else answer, dtype=float)
    if grid.shape != (4, 4, 3):
        raise ValueError(f"expected the 4 x 4 grid of points (x, y, z), got shape {grid.shape}")
    return grid


def _border_kept(state):
    grid, hill = _grid_of(state), _hill()
    inner = np.zeros((4, 4), dtype=bool)
    inner[1:3, 1:3] = True
    return bool(np.allclose(grid[~inner], hill[~inner]))


def _heights_only(state):
    return bool(np.allclose(_grid_of(state)[..., :2], _hill()[..., :2]))


def _centre_miss(state):
    centre = course.bezier_surface.BezierSurface(_grid_of(state))(0.5, 0.5)
    return float(np.linalg.norm(centre - SURFACE_TARGET))


def _validate_centre(state):
    if not _border_kept(state):
        return "keep the border points: only the four inner control points may move"
    if not _heights_only(state):
        return "change only the heights z of the inner points, not their x and y"
    miss = _centre_miss(state)
    return None if miss <= SURFACE_TOLERANCE else f"P(½, ½) is {miss:.2f} from the target"


teach(NOTEBOOK.explorer(
    "surface-centre-explorer", 2,
    validate=_validate_centre,
    hints=[
        "P(½, ½) is a weighted average of all sixteen control points, each weighted by a "
        "product of two Bernstein values at ½",
        "At ½ the cubic weights are 1/8, 3/8, 3/8, 1/8: raising the four inner heights by δ "
        "raises P(½, ½) by δ times the sum of their four weights",
    ],
    covers=("7.8.7", "7.0.3"),
),
    Misconception("the inner control points were put at the target height: the surface does "
                  "not pass through its inner control points, they only pull it",
                  when=lambda s: _border_kept(s) and _heights_only(s)
                  and bool(np.allclose(_grid_of(s)[1:3, 1:3, 2], SURFACE_TARGET[2]))),
    Misconception("an inner point moved sideways: only heights may change, and moving P_{i,j} "
                  "in x or y moves P(½, ½) off (1.5, 1.5)",
                  when=lambda s: _border_kept(s) and not _heights_only(s)),
    Misconception("a border point was moved: the border curves belong to the border points, "
                  "so change the inner ones",
                  when=lambda s: not _border_kept(s)),
)
