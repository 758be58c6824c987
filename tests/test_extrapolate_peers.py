"""More of the peers' published extrapolation cases, through ``curve(lam, nu, extrapolate=True)``.

tests/test_curve_extrapolate.py holds five: the ``bezier`` package's ``test_evaluate_multi``
value and a cubic against ``bezier.Curve.evaluate_multi``; SciPy's ``test_extrap`` random
B-spline; SciPy's uneven ``CubicHermiteSpline`` case; and ``CubicSpline(bc_type="natural")``.
This file adds four from SciPy (scipy/scipy, scipy/interpolate/tests/):

* test_interpolate.py, ``TestPPoly.test_extrapolate_attr``: 1 - x² on [0, 1], at -0.1 and 1.1;
* test_interpolate.py, ``TestBPoly.test_extrapolate_attr``: Bernstein coefficients 3, 1, 4
  on [0, 2], at -0.1 and 2.1;
* test_bsplines.py, ``TestBSpline.test_default_extrap``: SciPy's random spline one unit past
  either end of its knot vector;
* test_interpolate.py, ``TestPPoly.test_descending``: random cubic pieces on [0, 10],
  evaluated (values and first derivatives) at random points of [-10, 20].

SciPy's convention is that a piecewise polynomial continues its first and last pieces; the
course's ``extrapolate=True`` does the same, so the cases carry over unchanged. Where SciPy
only checks that the values are not NaN, the test here also compares them with SciPy's
object and with the closed form.
"""

import numpy as np
from scipy.interpolate import BPoly, BSpline, PPoly, splev

from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.curve import PiecewiseCurve
from course.intersections import piecewise_from_bezier

EPS = np.finfo(float).eps


def test_scipy_ppoly_extrapolate_attr():
    # c = [[-1, 0, 1]].T on x = [0, 1] is 1 - x²; as a plane curve (x, 1 - x²), the
    # quadratic Bézier curve with points (0, 1), (1/2, 1), (1, 0).
    curve = BezierCurve([[0.0, 1.0], [0.5, 1.0], [1.0, 0.0]])
    lam = np.array([-0.1, 1.1])
    got = curve(lam, extrapolate=True)
    np.testing.assert_allclose(got[:, 0], lam, rtol=0, atol=4 * EPS)
    # SciPy's expected values, [1 - 0.1**2, 1 - 1.1**2]; values of size 1 from points of
    # size 1 at |λ| <= 1.1: a few ulps.
    np.testing.assert_allclose(got[:, 1], [1 - 0.1**2, 1 - 1.1**2], rtol=0, atol=16 * EPS)
    reference = PPoly(np.array([[-1, 0, 1]]).T, np.array([0, 1]), extrapolate=True)
    np.testing.assert_allclose(got[:, 1], reference(lam), rtol=0, atol=16 * EPS)
    # SciPy checks the derivative is finite; it is -2x.
    slope = curve(lam, 1, extrapolate=True)
    np.testing.assert_allclose(slope, [[1.0, 0.2], [1.0, -2.2]], rtol=0, atol=16 * EPS)


def test_scipy_bpoly_extrapolate_attr():
    # BPoly([[3], [1], [4]], [0, 2]): 3 (1-s)² + 2 s (1-s) + 4 s², s = x / 2
    # (test_interval_length writes the same form); as the plane curve (x, y(x)) it is one
    # quadratic Bézier piece on [0, 2] with points (0, 3), (1, 1), (2, 4).
    curve = piecewise_from_bezier([[[0.0, 3.0], [1.0, 1.0], [2.0, 4.0]]], [0.0, 2.0])
    assert curve.domain == (0.0, 2.0)
    lam = np.array([-0.1, 2.1])
    got = curve(lam, extrapolate=True)
    s = lam / 2
    closed = 3 * (1 - s) ** 2 + 2 * s * (1 - s) + 4 * s**2
    reference = BPoly([[3], [1], [4]], [0, 2], extrapolate=True)
    assert np.all(np.isfinite(got))
    # Values of size 4 from a power form at |λ| <= 2.1: round-off of a few ulps of 4·2.1².
    np.testing.assert_allclose(got[:, 0], lam, rtol=0, atol=32 * EPS)
    np.testing.assert_allclose(got[:, 1], closed, rtol=0, atol=64 * EPS)
    np.testing.assert_allclose(got[:, 1], reference(lam), rtol=0, atol=64 * EPS)
    slope = curve(lam, 1, extrapolate=True)
    np.testing.assert_allclose(slope[:, 1], reference.derivative()(lam), rtol=0,
                               atol=64 * EPS)


def scipy_random_spline():
    """SciPy's ``_make_random_spline`` (n=35, k=3, RandomState(123))."""
    rng = np.random.RandomState(123)
    n, k = 35, 3
    t = np.sort(rng.random_sample(n + k + 1))
    c = rng.random_sample(n)
    return t, c, k


def test_scipy_bspline_default_extrap():
    t, c, k = scipy_random_spline()
    points = np.column_stack([c, c[::-1]])
    curve = BSplineCurve(points, order=k + 1, knots=t)
    xx = np.array([t[0] - 1, t[-1] + 1])
    got = curve(xx, extrapolate=True)
    assert np.all(np.isfinite(got))  # SciPy's own check
    reference = BSpline(t, points, k)  # extrapolate=True is SciPy's default
    # One unit past the knots the end cubics are evaluated at up to (1 + 1/h)^3 times
    # their size, h the end spans (about 0.01): values near 1e6, so compare relatively.
    np.testing.assert_allclose(got, reference(xx), rtol=1e-9)
    np.testing.assert_allclose(got[:, 0], splev(xx, (t, c, k), ext=0), rtol=1e-9)


def test_scipy_ppoly_descending():
    # The stream of RandomState(0) as SciPy's test draws it, m = 10, 20, 30 pieces.
    rng = np.random.RandomState(0)
    power = 3
    for m in [10, 20, 30]:
        x = np.sort(rng.uniform(0, 10, m + 1))
        ca = rng.uniform(-2, 2, size=(power + 1, m))
        x_test = rng.uniform(-10, 20, 100)
        rng.uniform(-10, 20, (5, 2))  # SciPy's integration points, drawn after x_test
        reference = PPoly(ca, x, extrapolate=True)
        # PPoly's c[q, j] multiplies (x - x_j)^(3 - q); PiecewiseCurve's [j, p] multiplies
        # (λ - λ_j)^p. The first coordinate is λ itself.
        coefficients = np.zeros((m, power + 1, 2))
        coefficients[:, 0, 0] = x[:-1]
        coefficients[:, 1, 0] = 1.0
        coefficients[:, :, 1] = ca[::-1].T
        curve = PiecewiseCurve(x, coefficients)
        got = curve(x_test, extrapolate=True)
        np.testing.assert_allclose(got[:, 0], x_test, rtol=1e-14, atol=1e-13)
        # SciPy's own tolerance between its two forms, rtol 1e-13, and an absolute floor
        # for values near 0: |c| <= 2 and |λ - λ_j| <= 11 bound the terms of a value by
        # 2 (1 + 11 + 11² + 11³) < 3000 (of a slope by 2 (1 + 2·11 + 3·11²) < 800), and
        # Horner's rule loses a few ulps of that.
        np.testing.assert_allclose(got[:, 1], reference(x_test), rtol=1e-13,
                                   atol=16 * EPS * 3000)
        np.testing.assert_allclose(curve(x_test, 1, extrapolate=True)[:, 1],
                                   reference(x_test, 1), rtol=1e-13, atol=16 * EPS * 800)
