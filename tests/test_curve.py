"""The one curve interface (course/curve.py) across every curve class of the chapter.

Every class is a :class:`course.curve.Curve`; ``c(lam, nu)`` and ``c.derivative(nu)``
agree with SciPy's own derivatives (``CubicSpline``, ``CubicHermiteSpline``, ``BSpline``,
``BPoly``) and with central differences of the next lower derivative, for nu = 1, 2, 3;
bad parameters and bad orders are refused with messages naming them.
"""

import numpy as np
import pytest
from scipy.interpolate import BPoly, BSpline, CubicHermiteSpline, CubicSpline

from course._piecewise import SMALL
from course.bezier import BezierCurve
from course.bezier_surface import BezierSurface
from course.bspline import BSplineCurve
from course.curve import Curve, DerivativeCurve, PiecewiseCurve
from course.hermite import HermiteSpline, catmull_rom
from course.natural import NaturalSpline

RNG = np.random.default_rng(12)
POINTS_3D = np.cumsum(RNG.normal(size=(7, 3)), axis=0)
POINTS_2D = np.cumsum(RNG.normal(size=(6, 2)), axis=0)
TANGENTS_3D = RNG.normal(size=(7, 3))


def _natural(parametrization, points):
    curve = NaturalSpline(points, parametrization)
    return curve, CubicSpline(curve.knots, points, bc_type="natural")


def _hermite():
    curve = HermiteSpline(POINTS_3D, TANGENTS_3D)
    return curve, CubicHermiteSpline(np.arange(len(POINTS_3D)), POINTS_3D, TANGENTS_3D)


def _bezier(points):
    return BezierCurve(points), BPoly(points[:, None, :], [0.0, 1.0])


def _bspline(order, knots, points):
    curve = BSplineCurve(points, order=order, knots=knots)
    return curve, BSpline(curve.knots, points, order - 1)


#: name -> (curve, SciPy reference with ``reference(x, nu)``, its section)
CASES = {
    "natural uniform": (*_natural("uniform", POINTS_3D), "7.3.1"),
    "natural chord": (*_natural("chord", POINTS_2D), "7.3.1"),
    "natural centripetal": (*_natural("centripetal", POINTS_3D), "7.3.1"),
    "hermite": (*_hermite(), "7.3.2"),
    "bezier degree 6": (*_bezier(POINTS_3D), "7.4"),
    "bezier degree 2": (*_bezier(POINTS_2D[:3]), "7.4"),
    "bspline order 4 open-uniform": (*_bspline(4, "open-uniform", POINTS_3D), "7.5"),
    "bspline order 3 uniform": (*_bspline(3, "uniform", POINTS_2D), "7.5"),
    "bspline order 5 uneven knots": (
        *_bspline(5, [0, 0, 0, 0, 0, 0.3, 0.35, 1.2, 2, 2, 2, 2.5], POINTS_3D), "7.5"),
}

NAMES = sorted(CASES)


def _inside(curve, count=41):
    """Parameters well inside the spans (not at breaks), where every derivative is smooth."""
    breaks = curve.breaks
    fractions = np.linspace(0.2, 0.8, max(2, count // (len(breaks) - 1)))
    return np.concatenate([lo + fractions * (hi - lo) for lo, hi in zip(breaks, breaks[1:])])


def _expected_breaks(name, curve):
    """The breaks each kind should have, from its definition in the chapter."""
    if name.startswith("natural"):
        return np.asarray(curve.knots)  # a cubic between consecutive knots (eq. 7.1)
    if name == "hermite":
        return np.arange(len(POINTS_3D), dtype=float)  # one segment per pair (eq. 7.10)
    if name.startswith("bezier"):
        return np.array([0.0, 1.0])  # one polynomial (eq. 7.11)
    lo, hi = curve.domain  # B-spline: the distinct knots of the domain (eq. 7.16)
    knots = np.unique(curve.knots)
    return knots[(knots >= lo) & (knots <= hi)]


@pytest.mark.parametrize("name", NAMES)
def test_breaks_are_where_the_pieces_meet(name):
    curve, _, _ = CASES[name]
    breaks = curve.breaks
    np.testing.assert_array_equal(breaks, _expected_breaks(name, curve))
    assert (breaks[0], breaks[-1]) == curve.domain
    with pytest.raises(ValueError):
        breaks[0] = -1.0  # read-only
    for nu in (1, 2):  # a derivative's pieces meet where the curve's do
        np.testing.assert_array_equal(curve.derivative(nu).breaks, breaks)


@pytest.mark.parametrize("name", NAMES)
def test_evaluate_checked_is_the_call_without_the_checks(name):
    curve, _, _ = CASES[name]
    lam = np.linspace(*curve.domain, 300)  # above SMALL and below it, both paths
    for nu in (0, 1, 2):
        np.testing.assert_array_equal(curve.evaluate_checked(lam, nu), curve(lam, nu))
        np.testing.assert_array_equal(curve.evaluate_checked(lam[:7], nu), curve(lam[:7], nu))


def test_a_curve_of_one_piece_has_its_domain_as_breaks():
    class Line(Curve):
        def _evaluate(self, lam, nu):
            return np.column_stack([lam, 2 * lam]) if nu == 0 else \
                np.tile([1.0, 2.0] if nu == 1 else [0.0, 0.0], (len(lam), 1))

    line = Line(2, (-1.0, 3.0), degree=1)
    np.testing.assert_array_equal(line.breaks, [-1.0, 3.0])
    np.testing.assert_array_equal(line.derivative(1).breaks, [-1.0, 3.0])
    control, weights = line.bernstein_form()
    np.testing.assert_allclose(control, [[[-1, -2], [3, 6]]], atol=1e-14)
    assert weights is None


@pytest.mark.parametrize("name", NAMES)
def test_bernstein_form_draws_each_span(name):
    """Each span's Bézier points, blended by eq. 7.12, give the curve on that span."""
    from math import comb

    curve, _, _ = CASES[name]
    control, weights = curve.bernstein_form()
    assert weights is None
    breaks = curve.breaks
    u = np.linspace(0, 1, 11)
    n = control.shape[1] - 1
    basis = np.array([[comb(n, i) * x**i * (1 - x) ** (n - i) for i in range(n + 1)] for x in u])
    for j in range(len(breaks) - 1):
        lam = breaks[j] + u * (breaks[j + 1] - breaks[j])
        lam[-1] = np.nextafter(breaks[j + 1], -np.inf) if j < len(breaks) - 2 else lam[-1]
        # rounding of the power-to-Bernstein change of basis: a few ulps of the size
        scale = _scale(curve.control_points)
        np.testing.assert_allclose(basis @ control[j], curve(lam), atol=1e-12 * scale)


def _scale(values):
    return max(1.0, float(np.abs(values).max()))


@pytest.mark.parametrize("name", NAMES)
def test_every_class_is_a_curve_with_the_common_names(name):
    curve, _, section = CASES[name]
    assert isinstance(curve, Curve)
    assert curve.dim == curve.control_points.shape[1] in (2, 3)
    lo, hi = curve.domain
    assert isinstance(lo, float) and isinstance(hi, float) and lo < hi
    assert isinstance(curve.degree, int)
    with pytest.raises(ValueError):
        curve.control_points[0, 0] = 1.0  # read-only
    assert f"section {section}" in repr(curve) and type(curve).__name__ in repr(curve)
    assert curve.derivative(0) is curve


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("nu", [1, 2, 3])
def test_derivatives_agree_with_scipy(name, nu):
    curve, reference, section = CASES[name]
    lo, hi = curve.domain
    lam = np.concatenate([np.linspace(lo, hi, 201), _inside(curve)])
    expected = reference(lam, nu)
    tolerance = 1e-9 * _scale(expected)
    np.testing.assert_allclose(curve(lam, nu=nu), expected, rtol=0, atol=tolerance)
    derivative = curve.derivative(nu)
    assert isinstance(derivative, Curve) and derivative.domain == curve.domain
    assert f"section {section}" in repr(derivative)
    assert derivative.degree == max(curve.degree - nu, 0)
    np.testing.assert_allclose(derivative(lam), expected, rtol=0, atol=tolerance)
    # Derivatives of derivatives compose.
    np.testing.assert_allclose(curve.derivative(1).derivative(nu - 1)(lam), expected,
                               rtol=0, atol=tolerance)


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("nu", [1, 2, 3])
def test_derivatives_agree_with_central_differences(name, nu):
    curve, _, _ = CASES[name]
    lam = _inside(curve)
    width = curve.domain[1] - curve.domain[0]
    h = 1e-5 * width
    difference = (curve(lam + h, nu=nu - 1) - curve(lam - h, nu=nu - 1)) / (2 * h)
    exact = curve(lam, nu=nu)
    tolerance = 1e-5 * max(_scale(exact), _scale(curve(lam, nu=nu - 1)) / width)
    np.testing.assert_allclose(exact, difference, rtol=0, atol=tolerance)


@pytest.mark.parametrize("name", NAMES)
def test_derivatives_beyond_the_degree_are_zero(name):
    curve, _, _ = CASES[name]
    lam = _inside(curve)
    nu = curve.degree + 1
    np.testing.assert_array_equal(curve(lam, nu=nu), np.zeros((len(lam), curve.dim)))
    np.testing.assert_array_equal(curve.derivative(nu)(lam), np.zeros((len(lam), curve.dim)))


@pytest.mark.parametrize("name", NAMES)
def test_result_shapes(name):
    curve, _, _ = CASES[name]
    lo, hi = curve.domain
    middle = (lo + hi) / 2
    for nu in (0, 2):
        assert curve(middle, nu=nu).shape == (curve.dim,)
        assert curve([middle], nu=nu).shape == (1, curve.dim)
        assert curve(np.full((2, 3), middle), nu=nu).shape == (2, 3, curve.dim)
        assert curve(np.array([]), nu=nu).shape == (0, curve.dim)


BAD_PARAMETERS = [
    ("below", lambda lo, hi: lo - 0.5 * (hi - lo), ValueError, "domain"),
    ("above", lambda lo, hi: [lo, hi + 0.1 * (hi - lo)], ValueError, "domain"),
    ("NaN", lambda lo, hi: [lo, np.nan], ValueError, "finite"),
    ("infinite", lambda lo, hi: np.inf, ValueError, "finite"),
    ("string", lambda lo, hi: "0.5", TypeError, "numeric"),
    ("None", lambda lo, hi: None, TypeError, "numeric"),
    ("complex", lambda lo, hi: lo + 0j, TypeError, "real"),
]


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("case", BAD_PARAMETERS, ids=[case[0] for case in BAD_PARAMETERS])
def test_bad_parameters_are_refused_naming_lam(name, case):
    curve, _, _ = CASES[name]
    _, make, error, words = case
    value = make(*curve.domain)
    for target, nu in ((curve, 0), (curve, 2), (curve.derivative(1), 0)):
        with pytest.raises(error, match=words) as info:
            target(value, nu=nu)
        assert str(info.value).startswith("lam ")


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("kind", [float, np.float64, np.array])
def test_the_cheap_checks_of_small_calls_refuse_what_the_full_ones_do(name, kind):
    # Floats and 1-D float64 arrays skip the general checks when inside the domain; NaN,
    # infinities and values outside must still get the clear errors.
    curve, _, _ = CASES[name]
    lo, hi = curve.domain
    wrap = (lambda v: np.array([lo, v])) if kind is np.array else kind
    for value, words in ((np.nan, "finite"), (-np.inf, "finite"), (hi + 1.0, "domain"),
                         (lo - 1e-3 * (hi - lo), "domain")):
        with pytest.raises(ValueError, match=words):
            curve(wrap(value))


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("nu", [0, 1, 2, 3])
def test_one_float_few_and_many_parameters_give_the_same_values(name, nu):
    # A float, a short array (the small-call path) and a long one (the long-array path).
    curve, _, _ = CASES[name]
    lo, hi = curve.domain
    many = np.linspace(lo, hi, 3 * SMALL + 1)
    few = many[::7].copy()
    assert len(few) <= SMALL < len(many)
    long_values = curve(many, nu=nu)[::7]
    scale = _scale(long_values)
    np.testing.assert_allclose(curve(few, nu=nu), long_values, rtol=0, atol=1e-13 * scale)
    one_by_one = np.array([curve(float(x), nu=nu) for x in few])
    np.testing.assert_allclose(one_by_one, long_values, rtol=0, atol=1e-13 * scale)
    assert curve(int(lo), nu=nu).shape == curve(np.float64(hi), nu=nu).shape == (curve.dim,)


def test_a_call_leaves_the_callers_array_alone():
    for name in NAMES:
        curve, _, _ = CASES[name]
        lam = np.linspace(*curve.domain, 50)
        before = lam.copy()
        curve(lam, nu=1)
        np.testing.assert_array_equal(lam, before)


BAD_ORDERS = [(-1, ValueError, "at least 0"), (1.5, TypeError, "integer"),
              (True, TypeError, "integer"), ("1", TypeError, "integer"),
              (None, TypeError, "integer")]


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("nu, error, words", BAD_ORDERS)
def test_bad_derivative_orders_are_refused_naming_nu(name, nu, error, words):
    curve, _, _ = CASES[name]
    middle = sum(curve.domain) / 2
    with pytest.raises(error, match=words) as info:
        curve(middle, nu=nu)
    assert str(info.value).startswith("nu ")
    with pytest.raises(error, match=words):
        curve.derivative(nu)


def test_a_whole_float_is_a_valid_order():
    curve = CASES["hermite"][0]
    np.testing.assert_array_equal(curve(1.5, nu=2.0), curve(1.5, nu=2))


def test_catmull_rom_is_a_hermite_curve():
    curve = catmull_rom(POINTS_2D)
    assert isinstance(curve, HermiteSpline) and isinstance(curve, PiecewiseCurve)
    assert curve.control_points is curve.points


def test_bezier_derivative_is_a_bezier_curve_the_hodograph():
    curve = CASES["bezier degree 6"][0]
    hodograph = curve.derivative()
    assert isinstance(hodograph, BezierCurve) and hodograph.degree == 5
    np.testing.assert_allclose(hodograph.control_points, 6 * np.diff(POINTS_3D, axis=0))
    second = curve.derivative(2)
    np.testing.assert_allclose(second.control_points,
                               30 * np.diff(POINTS_3D, n=2, axis=0), atol=1e-12)


def test_bspline_derivative_is_a_bspline_of_lower_order():
    curve = CASES["bspline order 4 open-uniform"][0]
    for nu in (1, 2, 3):
        derivative = curve.derivative(nu)
        assert isinstance(derivative, BSplineCurve) and derivative.order == 4 - nu


# --------------------------------------------------------------------- the base itself


class _Parabola(Curve):
    """P(λ) = (λ, λ²) on [-1, 2]: a curve kind with no derivative class of its own."""

    section = "test"

    def __init__(self):
        super().__init__(2, (-1.0, 2.0), 2)

    def _evaluate(self, lam, nu):
        if nu == 0:
            return np.column_stack([lam, lam**2])
        if nu == 1:
            return np.column_stack([np.ones_like(lam), 2 * lam])
        if nu == 2:
            return np.column_stack([np.zeros_like(lam), np.full_like(lam, 2.0)])
        return np.zeros((lam.shape[0], 2))


def test_a_new_curve_kind_gets_checking_shaping_and_derivatives_from_the_base():
    curve = _Parabola()
    assert curve.control_points is None
    np.testing.assert_array_equal(curve(1.5), [1.5, 2.25])
    np.testing.assert_array_equal(curve([[0.5, 1.0]], nu=1), [[[1.0, 1.0], [1.0, 2.0]]])
    derivative = curve.derivative(1)
    assert isinstance(derivative, DerivativeCurve) and derivative.degree == 1
    np.testing.assert_array_equal(derivative(1.0, nu=1), [0.0, 2.0])
    assert "nu=1" in repr(derivative) and "section test" in repr(derivative)
    with pytest.raises(ValueError, match=r"lam must lie in the curve's domain \[-1, 2\]"):
        curve(2.5)
    with pytest.raises(ValueError, match="nu"):
        derivative(0.0, nu=-1)


def test_the_base_refuses_a_bad_dim_or_domain():
    with pytest.raises(ValueError, match="dim"):
        Curve(4, (0, 1), 1)
    with pytest.raises(ValueError, match="domain"):
        Curve(2, (1, 1), 1)
    with pytest.raises(NotImplementedError, match="_evaluate"):
        Curve(2, (0, 1), 1)(0.5)


def test_piecewise_curve_made_directly():
    # P(λ) = (λ, λ²) on [0, 2] as two spans, in the local variable s = λ - λ_j.
    curve = PiecewiseCurve([0, 1, 2], [[[0, 0], [1, 0], [0, 1]], [[1, 1], [1, 2], [0, 1]]])
    lam = np.linspace(0, 2, 9)
    np.testing.assert_allclose(curve(lam), np.column_stack([lam, lam**2]), atol=1e-15)
    np.testing.assert_allclose(curve(lam, nu=1), np.column_stack([np.ones(9), 2 * lam]))
    assert curve.degree == 2 and curve.dim == 2 and curve.domain == (0.0, 2.0)
    assert "2 spans" in repr(curve)
    with pytest.raises(ValueError):
        curve.breaks[0] = 5.0


@pytest.mark.parametrize(
    "breaks, coefficients, words",
    [
        ([0, 0, 1], np.zeros((2, 2, 2)), "strictly increasing"),
        ([0], np.zeros((0, 2, 2)), "at least 2"),
        ([0, 1, 2], np.zeros((1, 2, 2)), "one row of powers per span"),
        ([0, 1], np.zeros((1, 2, 4)), "2 or 3 coordinates"),
        ([0, np.nan], np.zeros((1, 2, 2)), "finite"),
    ],
)
def test_piecewise_curve_refuses_bad_pieces(breaks, coefficients, words):
    with pytest.raises(ValueError, match=words):
        PiecewiseCurve(breaks, coefficients)


# ------------------------------------------------------------------------------- surface


def test_surface_partials_agree_with_central_differences():
    grid = RNG.normal(size=(4, 5, 3))
    surface = BezierSurface(grid)
    assert "section 7.4.3" in repr(surface)
    lam = np.array([0.2, 0.5, 0.7])[:, None]
    gam = np.array([0.3, 0.6])[None, :]
    h = 1e-5
    for a, b in [(1, 0), (0, 1), (1, 1), (2, 1), (0, 3)]:
        partial = surface.partial(a, b)
        assert isinstance(partial, BezierSurface) and partial.degree == (3 - a, 4 - b)
        exact = partial(lam, gam)
        if a:
            lower = surface.partial(a - 1, b)
            difference = (lower(lam + h, gam) - lower(lam - h, gam)) / (2 * h)
        else:
            lower = surface.partial(a, b - 1)
            difference = (lower(lam, gam + h) - lower(lam, gam - h)) / (2 * h)
        np.testing.assert_allclose(exact, difference, rtol=0, atol=1e-5 * _scale(exact))


def test_surface_partial_along_a_boundary_is_the_curve_derivative():
    grid = RNG.normal(size=(4, 3, 3))
    surface = BezierSurface(grid)
    gam = np.linspace(0, 1, 7)
    # At λ = 0 the surface is the Bézier curve of the first row of the grid.
    np.testing.assert_allclose(surface.partial(0, 2)(0.0, gam), BezierCurve(grid[0])(gam, nu=2),
                               atol=1e-12)
    np.testing.assert_array_equal(surface.partial(0, 0)(0.3, gam), surface(0.3, gam))
    np.testing.assert_array_equal(surface.partial(4, 0)(0.3, gam), np.zeros((7, 3)))


@pytest.mark.parametrize("d_lam, d_gam, error", [(-1, 0, ValueError), (0, 1.5, TypeError),
                                                 ("1", 0, TypeError)])
def test_surface_partial_refuses_bad_orders(d_lam, d_gam, error):
    surface = BezierSurface(np.zeros((2, 2, 3)))
    name = "d_lam" if not isinstance(d_lam, int) or d_lam < 0 else "d_gam"
    with pytest.raises(error, match=name):
        surface.partial(d_lam, d_gam)
