"""The tuned kernels against the readable algorithms they stand in for.

Each private kernel module is how a lesson's algorithm runs fast; here each is held to
the algorithm as the lesson teaches it: Bézier evaluation to de Casteljau's construction
(eq. 7.14), the NURBS projection to the plain quotient A / W of the homogeneous spline,
the bucketed span search to a binary search, the few-parameter Horner path to the long
one, and the shortcut of ``Curve.__call__`` to the checked call it wraps.
"""

import numpy as np
import pytest

from course import _bezier_kernel as bezier_kernel
from course._bernstein import binomials
from course._curve_kernel import SCALARS
from course._nurbs_kernel import projected_points
from course._piecewise import CHUNK, SMALL, PiecewisePolynomial, SpanLocator
from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.curve import Curve
from course.hermite import HermiteSpline
from course.natural import NaturalSpline
from course.nurbs import NURBSCurve, RationalBezierCurve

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
    got = projected_points(pieces, dim, lam)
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


@pytest.mark.parametrize("n", [2, 9])
def test_the_bezier_evaluator_takes_each_kernel_by_the_number_of_parameters(n):
    points = RNG.normal(size=(n + 1, 3))
    curve = BezierCurve(points)
    evaluator = bezier_kernel.Evaluator(points)
    atol = 8 * (n + 1) * EPS * np.abs(points).max()
    for count in (1, SMALL, SMALL + 1, 3000):  # the few-parameter kernel, then the long one
        lam = RNG.random(count)
        got = evaluator(lam)
        assert got.shape == (count, 3)
        np.testing.assert_allclose(got[:50], _de_casteljau(curve, lam[:50]), rtol=0, atol=atol)
    np.testing.assert_allclose(evaluator.one(0.3), curve.de_casteljau(0.3)[0], rtol=0,
                               atol=atol)


def test_the_few_parameter_horner_path_is_the_long_one():
    breaks = np.sort(np.concatenate([[0.0, 4.0], RNG.uniform(0, 4, 9)]))
    coefficients = RNG.normal(size=(len(breaks) - 1, 4, 3))
    pieces = PiecewisePolynomial(breaks, coefficients)
    lam = np.concatenate([breaks, RNG.uniform(0, 4, SMALL - len(breaks))])
    few = pieces.evaluate(lam)
    many = pieces._many(lam)
    # The same Horner sums, grouped differently: a few roundings of the largest term.
    scale = np.abs(coefficients).sum(axis=1).max() * 4.0**3
    np.testing.assert_allclose(few, many, rtol=0, atol=16 * EPS * scale)
    np.testing.assert_array_equal(pieces.evaluate(np.repeat(lam, 2)), pieces._many(
        np.repeat(lam, 2)))  # past SMALL: the long path itself
    for x, row in zip(lam[:20], many[:20]):
        np.testing.assert_allclose(pieces.at(float(x)), row, rtol=0, atol=16 * EPS * scale)


def _every_kind():
    points = RNG.normal(size=(6, 3))
    weights = RNG.uniform(0.5, 2.0, 6)
    return [
        BezierCurve(points),
        BSplineCurve(points, order=4),
        NURBSCurve(points, weights, order=3),
        RationalBezierCurve(points[:4], weights[:4]),
        NaturalSpline(points),
        HermiteSpline(points[:3], points[3:]),
        NURBSCurve(points, weights, order=3).derivative(1),
    ]


#: The readable call that ``course._curve_kernel.shortcut`` wraps.
CHECKED_CALL = Curve.__call__.__wrapped__


@pytest.mark.parametrize("curve", _every_kind(), ids=lambda c: type(c).__name__)
def test_the_call_shortcut_gives_what_the_checked_call_gives(curve):
    lo, hi = curve.domain
    inside = np.concatenate([[lo, hi, 0.5 * (lo + hi)], RNG.uniform(lo, hi, 41)])
    scale = np.abs(CHECKED_CALL(curve, inside)).max()
    for nu in (0, 1, 2):
        for lam in [float(inside[3]), np.float64(inside[4]), inside, inside[:1],
                    inside.reshape(2, -1), inside.tolist(), float(lo), float(hi)]:
            # A float goes through the one-parameter evaluation, an array through the
            # array one: the same sums, so a few roundings of the largest value apart.
            np.testing.assert_allclose(curve(lam, nu), CHECKED_CALL(curve, lam, nu),
                                       rtol=0, atol=64 * EPS * max(scale, 1.0) * 10**nu)
            assert np.shape(curve(lam, nu)) == np.shape(CHECKED_CALL(curve, lam, nu))
    assert type(lo) in SCALARS


@pytest.mark.parametrize("lam, nu, extrapolate", [
    (np.nan, 0, False), (np.array([0.1, np.nan]), 0, False), (1e9, 0, False),
    (np.array([-1e9, 0.1]), 0, False), (0.1, -1, False), (0.1, True, False),
    (0.1, 1.5, False), ("0.1", 0, False), (0.1, 0, "yes"), (np.array([], float), 0, False),
])
def test_the_call_shortcut_leaves_every_bad_input_to_the_checked_call(lam, nu, extrapolate):
    curve = BSplineCurve(RNG.normal(size=(6, 2)))
    try:
        expected = CHECKED_CALL(curve, lam, nu, extrapolate)
    except (TypeError, ValueError) as error:
        with pytest.raises(type(error), match="^" + __import__("re").escape(str(error))):
            curve(lam, nu, extrapolate)
    else:
        np.testing.assert_array_equal(curve(lam, nu, extrapolate), expected)
