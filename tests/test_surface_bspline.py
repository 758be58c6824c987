"""B-spline and NURBS surfaces (course/bspline_surface.py) against independent references.

* SciPy's ``NdBSpline`` (values and partial derivatives, at random pairs and on grids);
* the Bézier patch of eq. 7.15, for a B-spline surface on Bézier knots;
* geomdl's published surface values, including its NURBS-surface cases;
* SymPy: exact partials from ``cox_de_boor`` and their normalised cross product;
* knot insertion leaves the surface unchanged.

Tolerances: a tensor-product value sums d_u d_v products of basis values (each in [0, 1],
summing to 1) and points, so its rounding error is a small multiple of d_u d_v eps max|P|.
Each derivative in a direction multiplies by at most about (d-1) / (shortest span) per
order and differences neighbouring points, which is where the factors below come from.
"""

import math
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import NdBSpline

from course.bezier_surface import BezierSurface
from course.bspline import cox_de_boor
from course.bspline_surface import BSplineSurface, NURBSSurface
from tests import geomdl_surface_data as geomdl

EPS = np.finfo(float).eps


def random_knots(rng, n_points, order, repeat=False):
    """Clamped knots with random interior knots (optionally one repeated)."""
    interior = np.sort(rng.uniform(0.0, 3.0, n_points - order))
    if repeat and interior.size >= 2:
        interior[1] = interior[0]
    return np.concatenate([np.zeros(order), interior, np.full(order, 3.0)])


def tolerance(surface, nu):
    """Rounding bound for the (a, b) partial, from the conditioning argument above."""
    scale = np.abs(surface.control_points).max()
    bound = 64 * EPS * surface.order_u * surface.order_v * scale
    for order, knots, count in ((surface.order_u, surface.knots_u, nu[0]),
                                (surface.order_v, surface.knots_v, nu[1])):
        widths = np.diff(knots)
        shortest = widths[widths > 0].min()
        for step in range(count):
            bound *= 2 * max(order - 1 - step, 1) / shortest
    return bound


CASES = [(3, 3, False), (4, 4, False), (4, 2, True), (5, 3, False), (2, 4, True)]


@pytest.mark.parametrize("order_u, order_v, repeat", CASES)
@pytest.mark.parametrize("nu", [(0, 0), (1, 0), (0, 1), (1, 1), (2, 0), (2, 2)])
def test_matches_scipy_ndbspline(order_u, order_v, repeat, nu):
    rng = np.random.default_rng(order_u * 10 + order_v)
    points = rng.uniform(-2, 2, (7, 6, 3))
    knots_u = random_knots(rng, 7, order_u, repeat)
    knots_v = random_knots(rng, 6, order_v, repeat)
    surface = BSplineSurface(points, order_u, order_v, knots_u, knots_v)
    reference = NdBSpline((knots_u, knots_v), points, (order_u - 1, order_v - 1))
    u, v = rng.uniform(0, 3, 200), rng.uniform(0, 3, 200)
    atol = tolerance(surface, nu)
    # Zero derivatives beyond the degree: SciPy refuses nu > k, the course returns 0.
    if nu[0] >= order_u or nu[1] >= order_v:
        assert np.all(surface(u, v, nu=nu) == 0)
        return
    np.testing.assert_allclose(surface(u, v, nu=nu),
                               reference(np.column_stack([u, v]), nu=nu), rtol=0, atol=atol)
    gu, gv = np.linspace(0, 3, 13), np.linspace(0, 3, 11)
    mesh = np.stack(np.meshgrid(gu, gv, indexing="ij"), axis=-1)
    np.testing.assert_allclose(surface(gu, gv, nu=nu, grid=True), reference(mesh, nu=nu),
                               rtol=0, atol=atol)


def test_derivative_surface_matches_scipy():
    rng = np.random.default_rng(11)
    points = rng.uniform(-1, 1, (6, 6, 3))
    surface = BSplineSurface(points, 4, 4)
    reference = NdBSpline((np.asarray(surface.knots_u), np.asarray(surface.knots_v)), points,
                          (3, 3))
    partial = surface.derivative((1, 2))
    assert isinstance(partial, BSplineSurface)
    assert (partial.order_u, partial.order_v) == (3, 2)
    u, v = rng.uniform(0, 3, 50), rng.uniform(0, 3, 50)
    np.testing.assert_allclose(partial(u, v), reference(np.column_stack([u, v]), nu=(1, 2)),
                               rtol=0, atol=tolerance(surface, (1, 2)))


@pytest.mark.parametrize("m, n", [(1, 1), (2, 3), (3, 3), (5, 2)])
def test_bezier_knots_give_the_bezier_patch(m, n):
    grid = np.random.default_rng(m * 7 + n).uniform(-1, 1, (m + 1, n + 1, 3))
    surface = BSplineSurface(grid, m + 1, n + 1)
    assert surface.knots_u.tolist() == [0.0] * (m + 1) + [1.0] * (m + 1)
    patch = BezierSurface(grid)
    lam, gam = np.linspace(0, 1, 9), np.linspace(0, 1, 8)
    for nu in [(0, 0), (1, 0), (0, 1), (1, 1)]:
        scale = math.perm(m, nu[0]) * math.perm(n, nu[1]) * 2 ** sum(nu)
        np.testing.assert_allclose(surface(lam, gam, nu=nu, grid=True),
                                   patch(lam, gam, nu=nu, grid=True), rtol=0,
                                   atol=64 * EPS * (m + 1) * (n + 1) * max(scale, 1))


@pytest.mark.parametrize("uv, expected", geomdl.UNIT_WEIGHT_VALUES)
def test_geomdl_bspline_and_unit_weight_nurbs_values(uv, expected):
    u, v = uv
    points = np.array(geomdl.POINTS).reshape(6, 6, 3)
    knots = geomdl.KNOTS
    for surface in (BSplineSurface(points, 4, 4, knots, knots),
                    NURBSSurface(points, np.ones((6, 6)), 4, 4, knots, knots)):
        assert np.abs(surface(u, v) - expected).max() < geomdl.DELTA


def geomdl_weighted_surface():
    weights = np.ones(36)
    for index, weight in geomdl.WEIGHTS_2.items():
        weights[index] = weight
    # geomdl lists weighted coordinates (w x, w y, w z): divide to get the points.
    points = np.array(geomdl.POINTS) / weights[:, None]
    return NURBSSurface(points.reshape(6, 6, 3), weights.reshape(6, 6), 4, 4, geomdl.KNOTS,
                        geomdl.KNOTS)


@pytest.mark.parametrize("uv, expected", geomdl.WEIGHTED_CORNER_VALUES)
def test_geomdl_weighted_nurbs_values(uv, expected):
    u, v = uv
    assert np.abs(geomdl_weighted_surface()(u, v) - expected).max() < geomdl.DELTA


@pytest.mark.parametrize("knot_u, times_u, knot_v, times_v", geomdl.INSERTIONS)
def test_geomdl_knot_insertion_cases(knot_u, times_u, knot_v, times_v):
    points = np.array(geomdl.POINTS).reshape(6, 6, 3)
    surface = NURBSSurface(points, np.ones((6, 6)), 4, 4, geomdl.KNOTS, geomdl.KNOTS)
    if knot_u is not None:
        surface = surface.insert_knot("u", knot_u, times_u)
    if knot_v is not None:
        surface = surface.insert_knot("v", knot_v, times_v)
    assert np.abs(surface(0.3, 0.4) - geomdl.UNIT_WEIGHT_VALUES[4][1]).max() < geomdl.DELTA


def test_nurbs_matches_the_quotient_of_two_scipy_splines():
    rng = np.random.default_rng(12)
    points = rng.uniform(-1, 1, (6, 5, 3))
    weights = rng.uniform(0.5, 2.0, (6, 5))
    surface = NURBSSurface(points, weights, 4, 3)
    knots = (np.asarray(surface.knots_u), np.asarray(surface.knots_v))
    numerator = NdBSpline(knots, points * weights[:, :, None], (3, 2))
    denominator = NdBSpline(knots, weights, (3, 2))
    u, v = rng.uniform(*surface.domain[0], 100), rng.uniform(*surface.domain[1], 100)
    x = np.column_stack([u, v])
    a, w = numerator(x), denominator(x)[:, None]
    # The weights' spread (max/min = 4 at most) amplifies the rounding of A and w.
    atol = 4 * tolerance(surface, (0, 0)) * (weights.max() / weights.min())
    np.testing.assert_allclose(surface(u, v), a / w, rtol=0, atol=atol)
    # First partials by the quotient rule, written out here: (A_u - w_u P) / w.
    for nu in [(1, 0), (0, 1)]:
        expected = (numerator(x, nu=nu) - denominator(x, nu=nu)[:, None] * a / w) / w
        np.testing.assert_allclose(surface(u, v, nu=nu), expected, rtol=0,
                                   atol=16 * atol * tolerance(surface, nu)
                                   / tolerance(surface, (0, 0)))


def test_equal_weights_give_the_bspline_surface():
    rng = np.random.default_rng(13)
    points = rng.uniform(-1, 1, (5, 5, 3))
    plain = BSplineSurface(points, 3, 4)
    rational = NURBSSurface(points, np.full((5, 5), 2.5), 3, 4)
    u, v = rng.uniform(*plain.domain[0], 30), rng.uniform(*plain.domain[1], 30)
    for nu in [(0, 0), (1, 1), (2, 0)]:
        np.testing.assert_allclose(rational(u, v, nu=nu), plain(u, v, nu=nu), rtol=0,
                                   atol=tolerance(plain, nu))


# ----------------------------------------------------------------- SymPy exact partials


def exact_surface(points, weights, order_u, order_v, knots_u, knots_v):
    """P(u, v) as an exact SymPy expression from the chapter's Cox-de Boor functions."""
    lam = sympy.Symbol("lambda")
    u, v = sympy.symbols("u v")
    basis_u = [cox_de_boor(i, order_u, knots_u).subs(lam, u) for i in range(len(points))]
    basis_v = [cox_de_boor(j, order_v, knots_v).subs(lam, v) for j in range(len(points[0]))]
    numerator = sympy.zeros(1, 3)
    denominator = 0
    for i, row in enumerate(points):
        for j, point in enumerate(row):
            term = weights[i][j] * basis_u[i] * basis_v[j]
            numerator += term * sympy.Matrix([point]).T.T
            denominator += term
    return u, v, numerator / denominator


@pytest.mark.parametrize("rational", [False, True])
def test_normal_is_the_cross_product_of_sympy_partials(rational):
    rng = np.random.default_rng(14 + rational)
    points = [[[Fraction(int(x), 8) for x in rng.integers(-16, 17, 3)] for _ in range(4)]
              for _ in range(4)]
    weights = [[Fraction(int(w), 4) if rational else 1 for w in rng.integers(2, 9, 4)]
               for _ in range(4)]
    knots = [0, 0, 0, Fraction(1, 2), 1, 1, 1]
    u, v, exact = exact_surface(points, weights, 3, 3, knots, knots)
    to_float = np.array(points, dtype=float)
    w_float = np.array(weights, dtype=float)
    surface = (NURBSSurface(to_float, w_float, 3, 3, [float(k) for k in knots],
                            [float(k) for k in knots])
               if rational else BSplineSurface(to_float, 3, 3, [float(k) for k in knots],
                                               [float(k) for k in knots]))
    p_u, p_v = exact.diff(u), exact.diff(v)
    for a, b in [(Fraction(1, 5), Fraction(3, 4)), (Fraction(2, 3), Fraction(1, 7)),
                 (Fraction(1, 2), Fraction(1, 2))]:
        at = {u: sympy.Rational(a.numerator, a.denominator),
              v: sympy.Rational(b.numerator, b.denominator)}
        tangent_u = np.array([float(sympy.nsimplify(c.subs(at))) for c in p_u])
        tangent_v = np.array([float(sympy.nsimplify(c.subs(at))) for c in p_v])
        cross = np.cross(tangent_u, tangent_v)
        expected = cross / np.linalg.norm(cross)
        np.testing.assert_allclose(surface(float(a), float(b), nu=(1, 0)), tangent_u,
                                   rtol=0, atol=1e-12 * np.abs(tangent_u).max())
        # The normal's error is the tangents' relative error over sin(angle between them).
        sine = np.linalg.norm(cross) / (np.linalg.norm(tangent_u) * np.linalg.norm(tangent_v))
        np.testing.assert_allclose(surface.normal(float(a), float(b)), expected, rtol=0,
                                   atol=1e-12 / sine)


# ------------------------------------------------------------------------ knot insertion


@settings(max_examples=25, deadline=None)
@given(knot=st.floats(0.0, 3.0), times=st.integers(1, 2), direction=st.sampled_from("uv"),
       rational=st.booleans())
def test_knot_insertion_leaves_the_surface_unchanged(knot, times, direction, rational):
    rng = np.random.default_rng(15)
    points = rng.uniform(-1, 1, (6, 6, 3))
    surface = (NURBSSurface(points, rng.uniform(0.5, 2, (6, 6)), 4, 4) if rational
               else BSplineSurface(points, 4, 4))
    # Within round-off of a knot (1e-12 of the domain) the new knot is that knot.
    knots = surface.knots_u if direction == "u" else surface.knots_v
    present = np.count_nonzero(np.abs(knots - knot) <= 3e-12)
    if present + times > 4:
        with pytest.raises(ValueError, match="multiplicity"):
            surface.insert_knot(direction, knot, times)
        return
    refined = surface.insert_knot(direction, knot, times)
    axis = "uv".index(direction)
    assert refined.control_points.shape[axis] == 6 + times
    assert refined.control_points.shape[1 - axis] == 6
    u, v = np.linspace(0, 3, 25), np.linspace(0, 3, 23)
    np.testing.assert_allclose(refined(u, v, grid=True), surface(u, v, grid=True),
                               rtol=0, atol=1e-12)


def test_insert_knot_bad_input():
    surface = BSplineSurface(np.zeros((4, 4, 3)), 3, 3)
    with pytest.raises(ValueError, match="direction"):
        surface.insert_knot("w", 0.5)
    with pytest.raises(ValueError, match="domain"):
        surface.insert_knot("u", 7.0)
    with pytest.raises(TypeError, match="times"):
        surface.insert_knot("v", 0.5, times=1.5)


# ----------------------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    "build, error, words",
    [
        (lambda: BSplineSurface(np.zeros((4, 3))), ValueError, "points"),
        (lambda: BSplineSurface(np.zeros((4, 4, 4))), ValueError, "points"),
        (lambda: BSplineSurface(np.zeros((1, 4, 3)), 2, 2), ValueError, "at least 2"),
        (lambda: BSplineSurface(np.full((4, 4, 3), np.nan)), ValueError, "finite"),
        (lambda: BSplineSurface("grid"), TypeError, "points"),
        (lambda: BSplineSurface(np.zeros((4, 4, 3)), order_u=5), ValueError, "order_u"),
        (lambda: BSplineSurface(np.zeros((4, 4, 3)), order_v=1), ValueError, "order_v"),
        (lambda: BSplineSurface(np.zeros((4, 4, 3)), order_u=2.5), TypeError, "order_u"),
        (lambda: BSplineSurface(np.zeros((4, 4, 3)), 2, 2, knots_u=[0, 1, 2]), ValueError,
         "knots_u"),
        (lambda: BSplineSurface(np.zeros((4, 4, 3)), 2, 2, knots_v=[0, 0, 2, 1, 3, 3]),
         ValueError, "knots_v"),
        (lambda: NURBSSurface(np.zeros((4, 4, 3)), np.ones((4, 3))), ValueError, "weights"),
        (lambda: NURBSSurface(np.zeros((4, 4, 3)), -np.ones((4, 4))), ValueError, "positive"),
        (lambda: NURBSSurface(np.zeros((4, 4, 3)), "w"), TypeError, "weights"),
    ],
)
def test_bad_construction(build, error, words):
    with pytest.raises(error, match=words):
        build()
