"""Fitting B-splines to data (beyond the chapter): global interpolation and least squares
against SciPy's make_interp_spline and make_lsq_spline on the same parameters and knots,
the banded solvers against dense NumPy solves, and every bad input."""

import doctest

import numpy as np
import pytest
from scipy.interpolate import make_interp_spline, make_lsq_spline

import course.fitting
from course.bspline import BSplineCurve
from course.fitting import (
    averaged_knots,
    collocation,
    fit_bspline,
    interpolate_bspline,
    parameters,
    solve_banded_collocation,
    solve_banded_spd,
    spread_knots,
)

RNG = np.random.default_rng(9)


def walk(count, dim, seed=0):
    """A random walk: data points with uneven spacing."""
    rng = np.random.default_rng(seed)
    return np.cumsum(rng.uniform(0.1, 1.0, (count, 1)) * rng.standard_normal((count, dim)),
                     axis=0)


def test_doctests():
    assert doctest.testmod(course.fitting).failed == 0


def test_parameters_by_hand():
    data = np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0], [3.0, 9.0]])  # steps 5, 1, 4
    np.testing.assert_allclose(parameters(data, "chord"), [0, 0.5, 0.6, 1.0])
    np.testing.assert_allclose(parameters(data, "centripetal"),
                               np.cumsum([0, np.sqrt(5), 1, 2]) / (np.sqrt(5) + 3))
    np.testing.assert_allclose(parameters(data, "uniform"), [0, 1 / 3, 2 / 3, 1])


def test_averaged_knots_eq_9_8():
    u = np.array([0.0, 0.1, 0.3, 0.35, 0.6, 0.8, 1.0])
    knots = averaged_knots(u, 4)
    expected = [0, 0, 0, 0, (0.1 + 0.3 + 0.35) / 3, (0.3 + 0.35 + 0.6) / 3,
                (0.35 + 0.6 + 0.8) / 3, 1, 1, 1, 1]
    np.testing.assert_allclose(knots, expected)
    np.testing.assert_allclose(averaged_knots(u, 2), np.r_[0, u, 1])


@pytest.mark.parametrize("kind", ["chord", "centripetal", "uniform"])
@pytest.mark.parametrize("order", [2, 3, 4, 5, 6])
@pytest.mark.parametrize("dim", [2, 3])
def test_interpolation_matches_make_interp_spline(kind, order, dim):
    data = walk(40, dim, seed=order)
    curve = interpolate_bspline(data, order, kind)
    u = parameters(data, kind)
    reference = make_interp_spline(u, data, k=order - 1, t=curve.knots)
    np.testing.assert_allclose(curve.control_points, reference.c, atol=1e-9 * np.abs(data).max())
    np.testing.assert_allclose(curve(u), data, atol=1e-12 * np.abs(data).max())
    lam = np.linspace(0, 1, 2001)
    np.testing.assert_allclose(curve(lam), reference(lam), atol=1e-9 * np.abs(data).max())


def test_interpolation_with_explicit_params_and_knots():
    data = walk(12, 3, seed=2)
    u = np.sort(RNG.uniform(0, 4, 12))
    u[0], u[-1] = 0, 4
    knots = np.r_[[0] * 4, np.linspace(0, 4, 10)[1:-1][::1][:8], [4] * 4]
    reference = make_interp_spline(u, data, k=3, t=knots)
    curve = interpolate_bspline(data, 4, u, knots)
    np.testing.assert_allclose(curve.control_points, reference.c, atol=1e-9)


def test_large_interpolation():
    data = walk(20000, 2, seed=5)
    curve = interpolate_bspline(data, 4, "centripetal")
    u = parameters(data, "centripetal")
    assert np.abs(curve(u) - data).max() < 1e-9 * np.abs(data).max()


@pytest.mark.parametrize("order", [2, 3, 4, 5])
@pytest.mark.parametrize("kind", ["chord", "centripetal", "uniform"])
def test_least_squares_matches_make_lsq_spline(order, kind):
    t = np.linspace(0, 1, 500)
    data = np.column_stack([np.cos(6 * t), np.sin(4 * t), t ** 2]) + 0.01 * RNG.standard_normal(
        (500, 3))
    curve = fit_bspline(data, 30, order, kind)
    u = parameters(data, kind, strict=False)
    reference = make_lsq_spline(u, data, curve.knots, k=order - 1)
    np.testing.assert_allclose(curve.control_points, reference.c, atol=1e-9)


def test_least_squares_weights_and_explicit_knots():
    m = 2000
    u = np.sort(RNG.uniform(0, 2, m))
    u[0], u[-1] = 0, 2
    data = np.column_stack([np.sin(3 * u), np.cos(u)])
    weights = RNG.uniform(0.2, 5, m)
    knots = np.r_[[0] * 4, np.sort(RNG.uniform(0.1, 1.9, 16)), [2] * 4]
    curve = fit_bspline(data, 20, 4, u, knots, weights)
    # SciPy minimises Σ (w_k r_k)², the course Σ w_k r_k²
    reference = make_lsq_spline(u, data, knots, k=3, w=np.sqrt(weights))
    np.testing.assert_allclose(curve.control_points, reference.c, atol=1e-9)
    unweighted = fit_bspline(data, 20, 4, u, knots)
    assert np.abs(unweighted.control_points - curve.control_points).max() > 1e-6


def test_least_squares_1e5_points_100_control():
    m = 100000
    u = np.linspace(0, 1, m)
    data = np.column_stack([np.cos(20 * u), np.sin(13 * u), u]) + 1e-3 * RNG.standard_normal(
        (m, 3))
    curve = fit_bspline(data, 100, 4, u)
    reference = make_lsq_spline(u, data, curve.knots, k=3)
    np.testing.assert_allclose(curve.control_points, reference.c, atol=1e-9)


def test_least_squares_with_every_point_interpolates():
    data = walk(15, 2, seed=3)
    u = parameters(data)
    curve = fit_bspline(data, 15, 4, u, averaged_knots(u, 4))
    np.testing.assert_allclose(curve(u), data, atol=1e-10)


def test_least_squares_minimises():
    """Perturbing the fitted control points never lowers the residual."""
    t = np.linspace(0, 1, 300)
    data = np.column_stack([t, np.sin(7 * t)]) + 0.05 * RNG.standard_normal((300, 2))
    curve = fit_bspline(data, 12, 4, "uniform")
    u = parameters(data, "uniform")
    best = ((curve(u) - data) ** 2).sum()
    for _ in range(20):
        moved = BSplineCurve(curve.control_points + 1e-3 * RNG.standard_normal((12, 2)), 4,
                             curve.knots)
        assert ((moved(u) - data) ** 2).sum() > best


def test_spread_knots_give_every_span_data():
    u = np.linspace(0, 1, 101) ** 2
    knots = spread_knots(u, 20, 4)
    assert knots.size == 24 and np.all(np.diff(knots) >= 0)
    counts = np.histogram(u, bins=np.unique(knots))[0]
    assert counts.min() >= 4


def test_collocation_matches_the_dense_basis():
    knots = np.r_[[0] * 4, [0.2, 0.5, 0.5, 0.7], [1] * 4]
    lam = np.linspace(0, 1, 97)
    first, values = collocation(4, knots, lam)
    dense = BSplineCurve(np.zeros((8, 2)), 4, knots).basis(lam)
    rebuilt = np.zeros_like(dense)
    for row in range(len(lam)):
        rebuilt[row, first[row]:first[row] + 4] = values[row]
    np.testing.assert_allclose(rebuilt, dense, atol=1e-15)


def test_banded_solvers_against_dense():
    n, order = 30, 4
    knots = averaged_knots(np.sort(RNG.uniform(0, 1, n)), order)
    u = np.sort(RNG.uniform(0, 1, n))
    u[0], u[-1] = knots[0], knots[-1]
    first, values = collocation(order, averaged_knots(u, order), u)
    dense = np.zeros((n, n))
    for row in range(n):
        dense[row, first[row]:first[row] + order] = values[row]
    rhs = RNG.standard_normal((n, 3))
    np.testing.assert_allclose(solve_banded_collocation(first, values, rhs),
                               np.linalg.solve(dense, rhs), atol=1e-9)
    spd = dense.T @ dense + np.eye(n)
    band = np.array([np.r_[np.diagonal(spd, delta), np.zeros(delta)] for delta in range(order)])
    np.testing.assert_allclose(solve_banded_spd(band, rhs), np.linalg.solve(spd, rhs),
                               atol=1e-9)


# -------------------------------------------------------------------------- bad inputs


def test_interpolation_bad_inputs():
    data = walk(10, 2)
    with pytest.raises(ValueError, match="coincide"):
        interpolate_bspline(np.vstack([data[:3], data[2:]]), 4)
    with pytest.raises(ValueError, match="order"):
        interpolate_bspline(data[:3], 4)
    with pytest.raises(ValueError, match="params must be one of"):
        interpolate_bspline(data, 4, "arc-length")
    with pytest.raises(ValueError, match="one parameter per data point"):
        interpolate_bspline(data, 4, np.linspace(0, 1, 9))
    with pytest.raises(ValueError, match="strictly increasing"):
        interpolate_bspline(data, 4, np.r_[0, 0.5, 0.5, np.linspace(0.6, 1, 7)])
    with pytest.raises(ValueError, match="knots"):
        interpolate_bspline(data, 4, knots=np.linspace(0, 1, 13))
    with pytest.raises(ValueError, match="contain every parameter"):
        interpolate_bspline(data, 4, knots=np.r_[[0.1] * 4, np.linspace(0.2, 0.8, 6), [1] * 4])
    with pytest.raises(ValueError, match="Schoenberg-Whitney"):
        # every interior knot crowded to the right: early control points get no parameter
        interpolate_bspline(data, 4, "uniform",
                            knots=np.r_[[0] * 4, np.linspace(0.9, 0.95, 6), [1] * 4])
    with pytest.raises(ValueError, match="coordinates"):
        interpolate_bspline(np.zeros((5, 4)), 3)
    with pytest.raises(TypeError, match="points"):
        interpolate_bspline("data", 3)
    with pytest.raises(ValueError, match="finite"):
        interpolate_bspline(np.r_[data, [[np.nan, 0]]], 3)
    with pytest.raises(ValueError, match="all data points coincide"):
        fit_bspline(np.zeros((10, 2)), 4)


def test_least_squares_bad_inputs():
    data = walk(50, 3)
    with pytest.raises(ValueError, match="n_control"):
        fit_bspline(data, 51)
    with pytest.raises(ValueError, match="n_control"):
        fit_bspline(data, 3, order=4)
    with pytest.raises(TypeError, match="n_control"):
        fit_bspline(data, 10.5)
    with pytest.raises(ValueError, match="weights"):
        fit_bspline(data, 10, weights=np.ones(49))
    with pytest.raises(ValueError, match="weights"):
        fit_bspline(data, 10, weights=-np.ones(50))
    with pytest.raises(ValueError, match="finite"):
        fit_bspline(data, 10, weights=np.r_[np.ones(49), np.inf])
    with pytest.raises(ValueError, match="non-decreasing"):
        fit_bspline(data, 10, params=np.linspace(1, 0, 50))
    with pytest.raises(ValueError, match="singular"):
        # all data in the first half: the last control points see no data
        u = np.linspace(0, 0.4, 50)
        u[-1] = 1.0
        fit_bspline(data, 10, params=u, knots=np.r_[[0] * 4, np.linspace(0.5, 0.9, 6), [1] * 4])


def test_example_coastline_is_the_generated_file():
    import importlib.util
    import pathlib

    path = pathlib.Path(course.fitting.__file__).parent / "data" / "make_coastline.py"
    spec = importlib.util.spec_from_file_location("make_coastline", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    np.testing.assert_array_equal(course.fitting.example_coastline(), module.coastline())
    curve = fit_bspline(course.fitting.example_coastline(), 30)
    assert np.abs(curve(parameters(course.fitting.example_coastline()))
                  - course.fitting.example_coastline()).max() < 0.3


def test_normal_equations_sorted_and_unsorted_agree():
    from course.fitting import normal_equations

    u = np.sort(RNG.uniform(0, 1, 3000))
    knots = spread_knots(u, 25, 4)
    data = RNG.standard_normal((3000, 3))
    weights = RNG.uniform(0.5, 2, 3000)
    first, values = collocation(4, knots, u)
    band, rhs = normal_equations(first, values, data, 25, weights)
    order = RNG.permutation(3000)
    band2, rhs2 = normal_equations(first[order], values[order], data[order], 25, weights[order])
    np.testing.assert_allclose(band, band2, rtol=1e-12)
    np.testing.assert_allclose(rhs, rhs2, rtol=1e-10, atol=1e-10)
    dense = np.zeros((3000, 25))
    for row in range(3000):
        dense[row, first[row]:first[row] + 4] = values[row]
    normal = dense.T @ (weights[:, None] * dense)
    for delta in range(4):
        np.testing.assert_allclose(band[delta, :25 - delta], np.diagonal(normal, delta),
                                   rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(rhs, dense.T @ (weights[:, None] * data), rtol=1e-10, atol=1e-10)
