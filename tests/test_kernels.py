"""The tuned kernels against the readable algorithms they stand in for.

Each private kernel module is how a lesson's algorithm runs fast; here each is held to
the algorithm as the lesson teaches it: Bézier evaluation to de Casteljau's construction
(eq. 7.14), the NURBS projection to the plain quotient A / W of the homogeneous spline,
the bucketed span search to a binary search.
"""

import numpy as np
import pytest

from course import _bezier_kernel as bezier_kernel
from course._bernstein import binomials
from course._nurbs_kernel import projected_points
from course._piecewise import CHUNK, SpanLocator
from course.bezier import BezierCurve
from course.nurbs import NURBSCurve

RNG = np.random.default_rng(2525)
EPS = np.finfo(float).eps


def _de_casteljau(curve, lam):
    return np.array([curve.de_casteljau(float(x))[0] for x in lam])


@pytest.mark.parametrize("n", [0, 1, 3, 7, 8, 12, 20])
@pytest.mark.parametrize("dim", [2, 3])
def test_the_bezier_kernels_agree_with_de_casteljau(n, dim):
    points = RNG.normal(size=(n + 1, dim))
    curve = BezierCurve(points)
    lam = np.concatenate([[0.0, 0.5, np.nextafter(0.5, 1), 1.0], RNG.random(60)])
    expected = _de_casteljau(curve, lam)
    # Both are backward stable: each result is a convex combination of the P_i with
    # weights off by a few n·eps, so the gap is bounded by that times the largest |P_i|.
    atol = 8 * (n + 1) * EPS * np.abs(points).max()
    np.testing.assert_allclose(bezier_kernel.evaluate_curve(points, lam).T, expected,
                               rtol=0, atol=atol)
    weighted = binomials(n)[:, None] * points
    np.testing.assert_allclose(bezier_kernel.evaluate_few(weighted, lam), expected,
                               rtol=0, atol=atol)
    for x, row in zip(lam[:8], expected[:8]):
        np.testing.assert_allclose(bezier_kernel.evaluate_one(weighted, float(x)), row,
                                   rtol=0, atol=atol)


def test_the_bezier_kernel_is_the_same_across_chunks_and_halves():
    points = RNG.normal(size=(6, 3))
    lam = RNG.random(2 * bezier_kernel.CHUNK + 17)  # unsorted: both halves in every chunk
    whole = bezier_kernel.evaluate_curve(points, lam)
    one_by_one = np.concatenate([bezier_kernel.evaluate_curve(points, lam[i:i + 1000])
                                 for i in range(0, lam.size, 1000)], axis=1)
    np.testing.assert_array_equal(whole, one_by_one)


def _nurbs(n_points, order, dim):
    points = RNG.normal(size=(n_points, dim))
    weights = RNG.uniform(0.3, 3.0, n_points)
    inner = np.sort(RNG.uniform(0, 1, n_points - order))
    knots = np.concatenate([np.zeros(order), inner, np.ones(order)])
    return NURBSCurve(points, weights, order=order, knots=knots)


@pytest.mark.parametrize("order, dim", [(2, 2), (3, 2), (4, 3), (5, 3)])
@pytest.mark.parametrize("sort", [True, False])
def test_the_nurbs_kernel_is_the_quotient_of_the_homogeneous_spline(order, dim, sort):
    curve = _nurbs(12, order, dim)
    pieces = curve._pieces[0]  # the homogeneous spline (A, W), W last
    lam = RNG.uniform(*curve.domain, CHUNK + 333)
    lam = np.concatenate([curve.breaks, lam])  # every break, where spans change
    if sort:
        lam.sort()
    values = pieces(lam)
    quotient = values[:, :dim] / values[:, dim:]
    got = projected_points(pieces, curve._rows, dim, lam)
    # Same Horner sums, one division done as a product with 1/W: two roundings apart.
    scale = np.abs(quotient).max()
    np.testing.assert_allclose(got, quotient, rtol=0, atol=16 * EPS * scale)
    np.testing.assert_allclose(curve(lam), quotient, rtol=0, atol=16 * EPS * scale)


@pytest.mark.parametrize("breaks", [
    np.arange(9, dtype=float),                       # the unit breaks: truncation
    np.sort(RNG.uniform(0, 5, 40)),                  # uneven: the bucket table
    np.concatenate([[0.0], np.geomspace(1e-6, 1.0, 30)]),  # crowded: searchsorted
])
def test_the_span_locator_is_a_binary_search(breaks):
    breaks = np.unique(breaks)
    locate = SpanLocator(breaks)
    x = np.concatenate([breaks, np.nextafter(breaks, -np.inf)[1:],
                        RNG.uniform(breaks[0], breaks[-1], 5000)])
    expected = np.clip(np.searchsorted(breaks, x, side="right") - 1, 0, len(breaks) - 2)
    np.testing.assert_array_equal(locate(x), expected)
