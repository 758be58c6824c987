"""``curve(lam, nu, extrapolate=True)``: the opt-in continuation past the domain.

Oracles are the peers, through the public API:

* the ``bezier`` package's own test value (dhermes/bezier, tests/unit/test_curve.py,
  ``test_evaluate_multi``: nodes (0, 0), (0.375, 0.375), (1, 1) give 1.328125 at
  s = 1.25) and its ``Curve.evaluate_multi`` outside [0, 1] for a cubic;
* SciPy's ``BSpline(extrapolate=True)`` on SciPy's own random test spline
  (scipy/interpolate/tests/test_bsplines.py, ``test_extrap``: 35 coefficients, degree 3,
  sorted random knots, checked from t[k] - dt to t[-k-1] + dt, also against FITPACK's
  ``splev(..., ext=0)``);
* SciPy's ``CubicHermiteSpline`` (a ``PPoly``, which extrapolates by default) on SciPy's
  own uneven case (``test_CubicHermiteSpline_correctness``: x = [0, 2, 7]) and
  ``CubicSpline(bc_type="natural")`` for the natural spline.

The closed B-spline's wrap round the period is tested in tests/test_bspline_periodic.py.
"""

import bezier
import numpy as np
import pytest
from scipy.interpolate import BSpline, CubicHermiteSpline, CubicSpline, splev

from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.curve import Curve, PiecewiseCurve
from course.hermite import HermiteSpline
from course.natural import NaturalSpline
from course.nurbs import NURBSCurve, circle

RNG = np.random.default_rng(29)


def test_bezier_packages_own_value_past_the_end():
    # nodes as columns in the bezier package: [[0, 0.375, 1], [0, 0.375, 1]].
    curve = BezierCurve([[0.0, 0.0], [0.375, 0.375], [1.0, 1.0]])
    s = np.array([0.0, 0.25, 0.5, 1.0, 1.25])
    expected = np.array([0.0, 0.203125, 0.4375, 1.0, 1.328125])
    # Dyadic values of a quadratic: exact in binary, so exact here too (to one rounding).
    np.testing.assert_allclose(curve(s, extrapolate=True), np.column_stack([expected] * 2),
                               rtol=0, atol=1e-15)


def test_a_cubic_bezier_matches_the_bezier_package_outside_0_1():
    control = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    outside = np.array([-0.5, -0.1, 1.2, 2.0])
    reference = bezier.Curve(np.asfortranarray(control.T), degree=3).evaluate_multi(outside).T
    # Values up to ~40 from control points of size 4: the Bernstein sums lose a few ulps.
    np.testing.assert_allclose(BezierCurve(control)(outside, extrapolate=True), reference,
                               rtol=0, atol=1e-12)


def scipy_random_spline():
    """SciPy's ``_make_random_spline`` (n=35, k=3, seed 123), with a second coordinate."""
    legacy = np.random.RandomState(123)  # the stream of SciPy's np.random.seed(123)
    n, k = 35, 3
    t = np.sort(legacy.random_sample(n + k + 1))
    c = legacy.random_sample(n)
    return t, c, k


def test_scipys_random_spline_outside_its_base_interval():
    t, c, k = scipy_random_spline()
    points = np.column_stack([c, c[::-1]])
    curve = BSplineCurve(points, order=k + 1, knots=t)
    reference = BSpline(t, points, k, extrapolate=True)
    dt = t[-1] - t[0]
    xx = np.linspace(t[k] - dt, t[-k - 1] + dt, 50)
    got = curve(xx, extrapolate=True)
    # The end pieces grow like (dt / shortest span)^3 past the domain: compare relatively.
    np.testing.assert_allclose(got, reference(xx), rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(got[:, 0], splev(xx, (t, c, k), ext=0), rtol=1e-9, atol=1e-9)
    inside = (t[k] < xx) & (xx < t[-k - 1])
    np.testing.assert_array_equal(curve(xx[inside], extrapolate=True), curve(xx[inside]))
    for nu in (1, 2, 3):
        np.testing.assert_allclose(curve(xx, nu, extrapolate=True), reference(xx, nu),
                                   rtol=1e-8, atol=1e-8)


def test_scipys_uneven_hermite_case_continues_its_end_cubics():
    x, y, dydx = [0.0, 2.0, 7.0], [-1.0, 2.0, 3.0], [0.0, 3.0, 7.0]
    spline = HermiteSpline(np.column_stack([y, y]), np.column_stack([dydx, dydx]), knots=x)
    reference = CubicHermiteSpline(x, y, dydx)
    outside = np.array([-3.0, -0.5, 7.5, 10.0])
    for nu in range(4):
        np.testing.assert_allclose(spline(outside, nu, extrapolate=True)[:, 0],
                                   reference(outside, nu), rtol=1e-12, atol=1e-12)


def test_the_natural_spline_continues_as_scipys():
    points = np.cumsum(RNG.normal(size=(6, 2)), axis=0)
    spline = NaturalSpline(points)
    reference = CubicSpline(spline.knots, points, bc_type="natural")
    outside = np.array([-1.5, -0.2, 5.3, 7.0])
    np.testing.assert_allclose(spline(outside, extrapolate=True), reference(outside),
                               rtol=1e-12, atol=1e-12)


def test_derivatives_continue_as_their_curves():
    curve = BSplineCurve(RNG.normal(size=(7, 2)), order=4)
    outside = np.array([-0.4, 4.6])
    for nu in (1, 2):
        np.testing.assert_allclose(curve.derivative(nu)(outside, extrapolate=True),
                                   curve(outside, nu, extrapolate=True), atol=1e-12)


def test_shapes_and_the_inside_are_as_without_the_option():
    curve = BezierCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]])
    assert curve(1.5, extrapolate=True).shape == (2,)
    assert curve(np.zeros((2, 3)), extrapolate=True).shape == (2, 3, 2)
    assert curve(np.array([]), extrapolate=True).shape == (0, 2)
    lam = np.linspace(0, 1, 11)
    np.testing.assert_array_equal(curve(lam, extrapolate=True), curve(lam))
    np.testing.assert_array_equal(curve(lam, 1, extrapolate=False), curve(lam, 1))


def test_the_default_still_refuses_outside_the_domain():
    curve = BSplineCurve(RNG.normal(size=(5, 2)))
    with pytest.raises(ValueError, match="lam must lie in the curve's domain"):
        curve(2.5)
    with pytest.raises(ValueError, match="lam must lie in the curve's domain"):
        curve([0.5, -0.1], extrapolate=False)


def test_rational_kinds_refuse_and_say_why():
    ring = circle([0.0, 0.0], 1.0)
    with pytest.raises(ValueError, match="weight function .* may reach 0"):
        ring(1.01, extrapolate=True)
    rational = NURBSCurve([[0, 0], [1, 2], [3, 1], [4, 0]], [1, 2, 1, 1])
    with pytest.raises(ValueError, match="extrapolate=True: a NURBSCurve cannot"):
        rational([-0.1], extrapolate=True)
    with pytest.raises(ValueError, match="weight function"):  # its derivative too
        rational.derivative()(1.1, extrapolate=True)
    assert BezierCurve([[0, 0], [1, 1]]).extrapolation_refused is None
    assert PiecewiseCurve.extrapolation_refused is None


def test_a_kind_that_does_not_say_refuses():
    class Line(Curve):
        def _evaluate(self, lam, nu):
            return np.column_stack([lam, lam]) if nu == 0 else np.ones((lam.size, 2))

    line = Line(2, (0.0, 1.0), 1)
    np.testing.assert_array_equal(line(0.5), [0.5, 0.5])
    with pytest.raises(ValueError, match="does not say how it continues"):
        line(2.0, extrapolate=True)


@pytest.mark.parametrize("value, error, words", [
    ("yes", TypeError, "extrapolate must be True or False"),
    (1, TypeError, "extrapolate must be True or False"),
    (None, TypeError, "extrapolate must be True or False"),
])
def test_bad_option_names_the_argument(value, error, words):
    with pytest.raises(error, match=words):
        BezierCurve([[0, 0], [1, 1]])(0.5, extrapolate=value)


def test_bad_parameters_are_still_refused():
    curve = BezierCurve([[0, 0], [1, 1]])
    with pytest.raises(ValueError, match="lam must be finite"):
        curve([0.5, np.nan], extrapolate=True)
    with pytest.raises(ValueError, match="lam must be finite"):
        curve(np.inf, extrapolate=True)
    with pytest.raises(TypeError, match="lam"):
        curve("far", extrapolate=True)
    with pytest.raises(ValueError, match="nu"):
        curve(2.0, -1, extrapolate=True)
