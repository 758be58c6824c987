"""The surface interface (course/surface.py): every kind answers the same calls the same way.

Shapes, broadcasting and ``grid=True``, derivative objects, the normal against a cross
product computed here, lists and tuples the same as arrays, and bad input refused with an
error that names the argument.
"""

import numpy as np
import pytest

from course.bezier_surface import BezierSurface
from course.bspline_surface import BSplineSurface, NURBSSurface
from course.quadrics import sphere
from course.surface import DerivativeSurface, Surface

EPS = np.finfo(float).eps


def make_kinds():
    rng = np.random.default_rng(28)
    grid = rng.uniform(-1, 1, (5, 4, 3))
    return {
        "bezier": BezierSurface(grid),
        "bspline": BSplineSurface(grid, order_u=3, order_v=2),
        "nurbs": NURBSSurface(grid, rng.uniform(0.5, 2.0, (5, 4)), order_u=4, order_v=3),
        "sphere": sphere([0.5, -1.0, 2.0], 1.5),
    }


KINDS = make_kinds()


def inside(surface, count, seed=0):
    rng = np.random.default_rng(seed)
    (u0, u1), (v0, v1) = surface.domain
    return rng.uniform(u0, u1, count), rng.uniform(v0, v1, count)


@pytest.mark.parametrize("kind", KINDS)
def test_every_kind_has_the_interface(kind):
    surface = KINDS[kind]
    assert isinstance(surface, Surface)
    assert surface.dim == 3
    (u0, u1), (v0, v1) = surface.domain
    assert u0 < u1 and v0 < v1
    assert len(surface.degree) == 2 and all(isinstance(d, int) for d in surface.degree)
    grid = surface.control_points
    assert grid.ndim == 3 and grid.shape[2] == 3
    with pytest.raises(ValueError):
        grid[0, 0, 0] = 1.0  # read-only
    breaks_u, breaks_v = surface.breaks
    assert breaks_u[0] == u0 and breaks_u[-1] == u1
    assert breaks_v[0] == v0 and breaks_v[-1] == v1
    assert "section" in repr(surface)


@pytest.mark.parametrize("kind", KINDS)
def test_result_shapes(kind):
    surface = KINDS[kind]
    u, v = inside(surface, 6)
    assert surface(u[0], v[0]).shape == (3,)
    assert surface(u, v).shape == (6, 3)
    assert surface(u[:4], v, grid=True).shape == (4, 6, 3)
    assert surface(u[:4, None], v[None, :]).shape == (4, 6, 3)
    assert surface(u[:2].reshape(2, 1, 1), v[:5]).shape == (2, 1, 5, 3)
    assert surface(u[0], v, grid=True).shape == (6, 3)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("nu", [(0, 0), (1, 0), (0, 1), (1, 1), (2, 1)])
def test_grid_pairs_and_broadcast_agree(kind, nu):
    surface = KINDS[kind]
    u, v = inside(surface, 7, seed=1)
    on_grid = surface(u, v[:5], nu=nu, grid=True)
    broadcast = surface(u[:, None], v[None, :5], nu=nu)
    pairs = np.array([[surface(a, b, nu=nu) for b in v[:5]] for a in u])
    scale = np.abs(pairs).max() + 1.0
    # The grid and the pairs sum the same products in a different order: rounding only.
    np.testing.assert_allclose(on_grid, pairs, rtol=0, atol=1e3 * EPS * scale)
    np.testing.assert_allclose(broadcast, on_grid, rtol=0, atol=1e3 * EPS * scale)


@pytest.mark.parametrize("kind", KINDS)
def test_derivative_object_is_the_partial(kind):
    surface = KINDS[kind]
    u, v = inside(surface, 9, seed=2)
    for nu in [(1, 0), (0, 1), (1, 1), (0, 2)]:
        partial = surface.derivative(nu)
        assert isinstance(partial, Surface)
        expected = surface(u, v, nu=nu)
        np.testing.assert_allclose(partial(u, v), expected, rtol=0,
                                   atol=1e3 * EPS * (np.abs(expected).max() + 1))
        # Its own partials continue the count.
        np.testing.assert_allclose(partial(u, v, nu=(1, 0)),
                                   surface(u, v, nu=(nu[0] + 1, nu[1])), rtol=0,
                                   atol=1e4 * EPS * (np.abs(expected).max() + 1))
    assert surface.derivative((0, 0)) is surface


@pytest.mark.parametrize("kind", KINDS)
def test_normal_is_the_normalised_cross_product(kind):
    surface = KINDS[kind]
    u, v = inside(surface, 20, seed=3)
    # The partials by central differences, a computation independent of the surface's
    # own derivative code; step h gives an error of order h² |P'''| / |P'|.
    h = 1e-5
    p_u = (surface(u + h, v) - surface(u - h, v)) / (2 * h)
    p_v = (surface(u, v + h) - surface(u, v - h)) / (2 * h)
    cross = np.cross(p_u, p_v)
    expected = cross / np.linalg.norm(cross, axis=1)[:, None]
    normal = surface.normal(u, v)
    np.testing.assert_allclose(np.linalg.norm(normal, axis=1), 1.0, rtol=0, atol=1e-14)
    np.testing.assert_allclose(normal, expected, rtol=0, atol=1e-6)
    assert surface.normal(u[:3], v[:4], grid=True).shape == (3, 4, 3)


def test_lists_tuples_and_arrays_are_the_same_input():
    grid = np.random.default_rng(4).random((4, 4, 3))
    weights = np.random.default_rng(5).uniform(0.5, 2, (4, 4))
    for surface_from in (lambda g: BSplineSurface(g, 3, 3),
                         lambda g: NURBSSurface(g, weights.tolist(), 3, 3),
                         BezierSurface):
        as_array, as_list = surface_from(grid), surface_from(grid.tolist())
        as_tuple = surface_from(tuple(tuple(tuple(p) for p in row) for row in grid))
        u = [0.1, 0.5, 0.9]
        v = (0.2, 0.4, 0.6)
        expected = as_array(np.array(u), np.array(v))
        for surface in (as_array, as_list, as_tuple):
            np.testing.assert_array_equal(surface(u, v), expected)
            np.testing.assert_array_equal(surface(u, v, nu=[1, 0]),
                                          as_array(np.array(u), np.array(v), nu=(1, 0)))


def test_bezier_patch_derivative_is_its_partial():
    grid = np.random.default_rng(6).random((4, 3, 3))
    patch = BezierSurface(grid)
    lam, gam = np.linspace(0, 1, 7), np.linspace(1, 0, 7)
    for nu in [(1, 0), (0, 1), (2, 1)]:
        assert isinstance(patch.derivative(nu), BezierSurface)
        np.testing.assert_allclose(patch(lam, gam, nu=nu), patch.partial(*nu)(lam, gam),
                                   rtol=0, atol=1e-13)
    assert patch.breaks[0].tolist() == [0.0, 1.0]


def test_derivative_surface_of_a_plain_subclass():
    class Saddle(Surface):
        """P(u, v) = (u, v, u v) on [0, 1]², implemented only through _evaluate."""

        def __init__(self):
            super().__init__(3, ((0, 1), (0, 1)), (1, 1))

        def _evaluate(self, u, v, nu):
            values = {(0, 0): np.column_stack([u, v, u * v]),
                      (1, 0): np.column_stack([np.ones_like(u), 0 * u, v]),
                      (0, 1): np.column_stack([0 * u, np.ones_like(u), u]),
                      (1, 1): np.column_stack([0 * u, 0 * u, np.ones_like(u)])}
            return values.get(nu, np.zeros((len(u), 3)))

    saddle = Saddle()
    partial = saddle.derivative((1, 0))
    assert isinstance(partial, DerivativeSurface)
    np.testing.assert_array_equal(partial(0.5, 0.25), [1.0, 0.0, 0.25])
    np.testing.assert_array_equal(partial(0.5, 0.25, nu=(0, 1)), [0.0, 0.0, 1.0])
    # N = (1, 0, v) x (0, 1, u) = (-v, -u, 1), normalised.
    np.testing.assert_allclose(saddle.normal(0.5, 0.25), np.array([-0.25, -0.5, 1]) /
                               np.sqrt(1 + 0.25**2 + 0.5**2), rtol=0, atol=1e-15)
    assert saddle.sample_grid(3, 2).shape == (3, 2, 3)


# ---------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize(
    "call, error, words",
    [
        (lambda s: s(-5.0, 0.5), ValueError, "domain"),
        (lambda s: s(np.nan, 0.5), ValueError, "finite"),
        (lambda s: s("a", 0.5), TypeError, "numeric"),
        (lambda s: s(np.zeros(3), np.zeros(4)), ValueError, "broadcast"),
        (lambda s: s(0.5, 0.5, nu=1), TypeError, "nu"),
        (lambda s: s(0.5, 0.5, nu=(1, -1)), ValueError, "nu"),
        (lambda s: s(0.5, 0.5, nu=(0.5, 0)), TypeError, "nu"),
        (lambda s: s.derivative("u"), TypeError, "nu"),
    ],
)
def test_bad_parameters(kind, call, error, words):
    with pytest.raises(error, match=words):
        call(KINDS[kind])


def test_the_error_names_the_parameter():
    surface = KINDS["bspline"]
    (u0, u1), (v0, v1) = surface.domain
    with pytest.raises(ValueError, match="^u must lie"):
        surface(u1 + 1, v0)
    with pytest.raises(ValueError, match="^v must lie"):
        surface(u0, v1 + 1)
    with pytest.raises(ValueError, match="^gam must lie"):
        KINDS["bezier"](0.5, 2.0)


def test_normal_of_a_planar_surface_is_refused():
    planar = BSplineSurface(np.random.default_rng(7).random((3, 3, 2)), 2, 2)
    assert planar.dim == 2
    with pytest.raises(ValueError, match="dim 3"):
        planar.normal(0.5, 0.5)


def test_round_off_beyond_an_end_is_clipped():
    surface = KINDS["nurbs"]
    (_, u1), (v0, _) = surface.domain
    np.testing.assert_array_equal(surface(u1 * (1 + 1e-15), v0), surface(u1, v0))
