"""The matrix layer: C(λ_j) = Σ_i M_ji P_i for every curve kind, its derivatives and levels.

The oracle is the curve itself: ``M @ P`` must equal ``curve(lam, nu)`` for points that
were not used to build M. The tolerance is the rounding of the two computations, from the
mathematics: each is a sum of n+1 terms, so both lie within ``c (n+1) ε Σ_i |M_ji| |P_i|``
of the exact value, with c a few operations per term. For the piecewise kinds evaluated
in the power form on a span (natural, Hermite, B-spline, NURBS) the curve's own rounding is
bounded by ``ε Σ_p |c_p| |s|^p`` over its power coefficients instead, which the conversion
from control points may make larger; :func:`power_bound` adds that term.
"""

import numpy as np
import pytest

from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.hermite import HermiteSpline, catmull_rom
from course.linear_maps import (
    LinearityError,
    construction_matrices,
    curve_matrices,
    curve_matrix,
    linear_map,
)
from course.natural import NaturalSpline
from course.nurbs import NURBSCurve

EPS = np.finfo(float).eps


def hermite(points):
    """Hermite spline whose draggable points are the n+1 points, then the n+1 tangent tips
    Q_k = P_k + DP_k / 3 (DP_k = 3 (Q_k - P_k), linear in all 2n+2 points)."""
    half = len(points) // 2
    return HermiteSpline(points[:half], 3.0 * (points[half:] - points[:half]))


WEIGHTS = [1.0, 0.5, 2.0, 1.0, 3.0, 1.0]
KINDS = {
    "bezier": (BezierCurve, 6),
    "bspline-order3": (lambda p: BSplineCurve(p, order=3), 7),
    "bspline-uniform": (lambda p: BSplineCurve(p, order=4, knots="uniform"), 7),
    "nurbs": (lambda p: NURBSCurve(p, WEIGHTS, order=3), 6),
    "hermite": (hermite, 8),
    "catmull-rom": (catmull_rom, 6),
    "natural": (NaturalSpline, 6),
}


def power_bound(curve, lam, nu):
    """ε Σ_p |c_p| |s|^p at each λ, for a curve with power coefficients (else zero)."""
    if not hasattr(curve, "coefficients"):
        return np.zeros((len(lam), curve.dim))
    piece = curve.derivative(nu) if nu else curve
    breaks, coefficients = piece.breaks, np.abs(piece.coefficients)
    span = np.clip(np.searchsorted(breaks, lam, side="right") - 1, 0, len(breaks) - 2)
    s = np.abs(lam - breaks[span])
    powers = s[:, None] ** np.arange(coefficients.shape[1])
    return np.einsum("mp,mpd->md", powers, coefficients[span])


@pytest.mark.parametrize("kind", sorted(KINDS))
@pytest.mark.parametrize("nu", [0, 1, 2])
def test_matrix_times_points_is_the_curve(kind, nu):
    build, n_points = KINDS[kind]
    lam, matrices = curve_matrices(build, n_points, samples=97, nus=(nu,))
    rng = np.random.default_rng(7)
    for offset in (0.0, 100.0):  # far from the origin the sums grow, and so the bound
        points = offset + rng.uniform(-3, 3, (n_points, 2))
        curve = build(points)
        expected = curve(lam, nu)
        got = matrices[nu] @ points
        sums = np.abs(matrices[nu]) @ np.abs(points)
        terms = n_points + curve.degree + 1
        bound = 8 * terms * EPS * (sums + power_bound(curve, lam, nu))
        assert np.all(np.abs(got - expected) <= bound), (
            kind, nu, float(np.max(np.abs(got - expected) / bound)))


def test_bezier_matrix_is_bernstein():
    lam = np.array([0.0, 0.3, 1.0])
    m = curve_matrix(BezierCurve, 4, lam)
    exact = np.array([[(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t ** 2 * (1 - t), t ** 3]
                      for t in lam])
    np.testing.assert_allclose(m, exact, rtol=0, atol=4 * EPS)


@pytest.mark.parametrize("kind", ["bezier", "bspline-order3", "nurbs", "catmull-rom", "natural"])
def test_rows_sum_to_one_and_derivative_rows_to_zero(kind):
    # Moving every point by the same vector moves the curve by it: Σ_i M_ji = 1, and the
    # derivatives do not move: Σ_i M'_ji = 0 (affine invariance).
    build, n_points = KINDS[kind]
    _, matrices = curve_matrices(build, n_points, samples=33)
    np.testing.assert_allclose(matrices[0].sum(axis=1), 1.0, rtol=0, atol=64 * EPS)
    scale = np.abs(matrices[1]).sum(axis=1)
    assert np.all(np.abs(matrices[1].sum(axis=1)) <= 64 * EPS * (1 + scale))


def test_de_casteljau_levels():
    points = np.array([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], dtype=float)
    for lam in (0.0, 0.25, 0.7):
        levels = construction_matrices(lambda p, t=lam: BezierCurve(p).de_casteljau(t)[1], 5)
        _, expected = BezierCurve(points).de_casteljau(lam)
        assert [m.shape for m in levels] == [(5 - r, 5) for r in range(5)]
        for m, level in zip(levels, expected, strict=True):
            np.testing.assert_allclose(m @ points, level, rtol=0,
                                       atol=8 * 5 * EPS * np.abs(points).max())


def test_a_map_that_is_not_linear_is_refused():
    with pytest.raises(LinearityError, match="linear in the points"):
        curve_matrix(lambda p: BezierCurve(p * np.abs(p)), 4, [0.5])
    with pytest.raises(LinearityError):
        linear_map(lambda p: p + 1.0, 3)


@pytest.mark.parametrize("bad, error", [(0, ValueError), (2.0, TypeError), (True, TypeError)])
def test_bad_number_of_points(bad, error):
    with pytest.raises(error, match="n_points"):
        linear_map(lambda p: p, bad)


def test_three_dimensional_points_give_the_same_matrix():
    m2 = curve_matrix(BezierCurve, 4, [0.2, 0.6])
    m3 = curve_matrix(BezierCurve, 4, [0.2, 0.6], dim=3)
    np.testing.assert_array_equal(m2, m3)
