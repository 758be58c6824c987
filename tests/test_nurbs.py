"""NURBS and rational Bézier curves, the exact conics and the SymPy derivations: SciPy's
BSpline on the numerator (w P) and the denominator (w), exact SymPy derivatives, FITPACK's
``insert``; and every bad input."""

import doctest
import math

import numpy as np
import pytest
import sympy
from scipy.interpolate import BSpline, PPoly, insert

import course.nurbs
from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.curve import Curve
from course.nurbs import (
    NURBSCurve,
    RationalBezierCurve,
    arc,
    circle,
    circular_arc_symbolic,
    ellipse,
    rational_basis,
)

RNG = np.random.default_rng(1616)


def scipy_nurbs(curve):
    """The NURBS as SciPy's non-rational BSpline on (w P) divided by BSpline on w."""
    degree = curve.order - 1
    # Copies: SciPy 1.10 (the floor) refuses read-only arrays, and the curve's are read-only.
    w, knots = np.array(curve.weights), np.array(curve.knots)
    numerator = BSpline(knots, np.array(curve.control_points) * w[:, None], degree)
    denominator = BSpline(knots, w, degree)
    return lambda lam: numerator(lam) / denominator(lam)[:, None]


def make(order, n_points, dim, knots="open-uniform", seed=0):
    rng = np.random.default_rng(seed)
    return NURBSCurve(rng.standard_normal((n_points, dim)), rng.uniform(0.2, 5.0, n_points),
                      order, knots)


CASES = [make(2, 6, 2), make(3, 7, 3, seed=1), make(4, 12, 3, seed=2),
         make(4, 10, 2, "uniform", seed=3), make(5, 9, 3, [0, 0, 0, 0, 0, 1, 1.5, 1.5, 3, 4,
                                                             4, 4, 4, 4], seed=4),
         make(6, 14, 2, seed=5)]
IDS = [f"d{c.order}-{len(c.control_points)}pts-{c.dim}D" for c in CASES]


def test_doctests():
    assert doctest.testmod(course.nurbs).failed == 0


@pytest.mark.parametrize("curve", CASES, ids=IDS)
def test_matches_scipy_numerator_over_denominator(curve):
    lam = np.linspace(*curve.domain, 20001)
    np.testing.assert_allclose(curve(lam), scipy_nurbs(curve)(lam), atol=1e-13, rtol=1e-13)
    assert isinstance(curve, Curve)
    assert curve(lam[3]).shape == (curve.dim,)
    assert curve(lam.reshape(3, -1)[:, :5]).shape == (3, 5, curve.dim)


@pytest.mark.parametrize("curve", CASES, ids=IDS)
def test_sorted_and_unsorted_parameters_agree(curve):
    """Sorted parameters take a gather-free path; shuffled ones the general one."""
    lam = np.linspace(*curve.domain, 3001)
    lam = np.concatenate([lam, curve.knots[curve.order - 1:len(curve.control_points) + 1]])
    lam.sort()
    shuffled = RNG.permutation(lam)
    expected = scipy_nurbs(curve)(shuffled)
    np.testing.assert_allclose(curve(shuffled), expected, atol=1e-13, rtol=1e-13)
    order = np.argsort(shuffled)
    np.testing.assert_allclose(curve(lam), expected[order], atol=1e-13, rtol=1e-13)
    np.testing.assert_allclose(curve(lam[::-1]), expected[order][::-1], atol=1e-13, rtol=1e-13)
    many = np.linspace(*curve.domain, 200001)  # more than one chunk
    np.testing.assert_allclose(curve(many), scipy_nurbs(curve)(many), atol=1e-13, rtol=1e-13)


def exact_derivative(curve, lam, nu):
    """d^nu/dλ^nu of A/W on the span of lam, in SymPy, from SciPy's power coefficients."""
    degree = curve.order - 1
    w = np.asarray(curve.weights)
    coords = np.column_stack([np.asarray(curve.control_points) * w[:, None], w])
    pieces = [PPoly.from_spline(BSpline(np.array(curve.knots), np.array(coords[:, k]), degree))
              for k in range(coords.shape[1])]
    x = sympy.Symbol("x")
    interval = min(np.searchsorted(pieces[0].x, lam, side="right") - 1, len(pieces[0].x) - 2)
    while pieces[0].x[interval + 1] == pieces[0].x[interval]:
        interval -= 1
    start = sympy.Rational(float(pieces[0].x[interval]))
    polys = [sum(sympy.Rational(float(p.c[degree - q, interval])) * (x - start) ** q
                 for q in range(degree + 1)) for p in pieces]
    value = sympy.Rational(float(lam))
    return np.array([float(sympy.diff(polys[k] / polys[-1], x, nu).subs(x, value))
                     for k in range(curve.dim)])


@pytest.mark.parametrize("curve", CASES, ids=IDS)
@pytest.mark.parametrize("nu", [1, 2, 3])
def test_derivatives_quotient_rule_against_sympy(curve, nu):
    for lam in np.linspace(*curve.domain, 5)[1:-1] + 0.013:
        exact = exact_derivative(curve, lam, nu)
        np.testing.assert_allclose(curve(lam, nu), exact, rtol=1e-9,
                                   atol=1e-9 * max(1, np.abs(exact).max()))
        np.testing.assert_allclose(curve.derivative(nu)(lam), curve(lam, nu), rtol=1e-15)


def test_derivative_zero_is_the_curve_and_high_orders_vanish_for_polynomials():
    curve = NURBSCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [1, 1, 1, 1], order=4)
    assert curve.derivative(0) is curve
    np.testing.assert_allclose(curve(np.linspace(0, 1, 9), nu=4), 0, atol=1e-12)


@pytest.mark.parametrize("weight", [1.0, 3.7, 1e-3])
@pytest.mark.parametrize("knots", ["open-uniform", "uniform"])
def test_equal_weights_give_the_bspline(weight, knots):
    points = RNG.standard_normal((11, 3))
    plain = BSplineCurve(points, 4, knots)
    rational = NURBSCurve(points, np.full(11, weight), 4, knots)
    lam = np.linspace(*plain.domain, 10001)
    np.testing.assert_array_equal(rational(lam), plain(lam))
    np.testing.assert_allclose(rational(lam, 1), plain.derivative()(lam), atol=1e-12, rtol=0)
    # nearly equal weights: rational, and within rounding of the B-spline
    nearly = NURBSCurve(points, weight * (1 + 1e-15 * np.arange(11)), 4, knots)
    np.testing.assert_allclose(nearly(lam), plain(lam), atol=1e-13, rtol=0)


def test_scaling_all_weights_changes_nothing():
    curve = CASES[2]
    scaled = NURBSCurve(curve.control_points, 7.5 * np.asarray(curve.weights), 4, curve.knots)
    lam = np.linspace(*curve.domain, 1001)
    np.testing.assert_allclose(scaled(lam), curve(lam), atol=1e-14)


def test_a_larger_weight_pulls_the_curve_towards_its_point():
    points = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, -1.0], [3.0, 2.0], [4.0, 0.0]])
    distances = []
    for w in [0.5, 1, 2, 8]:
        curve = NURBSCurve(points, [1, 1, w, 1, 1], order=3)
        lam = np.linspace(*curve.domain, 2001)
        distances.append(np.linalg.norm(curve(lam) - points[2], axis=1).min())
    assert distances == sorted(distances, reverse=True)


@pytest.mark.parametrize("curve", CASES[:4], ids=IDS[:4])
def test_basis_is_rational_and_sums_to_one(curve):
    lam = np.linspace(*curve.domain, 501)
    values = curve.basis(lam)
    np.testing.assert_allclose(values.sum(axis=1), 1, atol=1e-14)
    assert values.min() >= -1e-15
    np.testing.assert_allclose(values @ curve.control_points, curve(lam), atol=1e-13)


def test_rational_basis_sympy_matches_numeric():
    knots = [0, 0, 0, 1, 2, 3, 3, 3]
    weights = [1, 2, sympy.Rational(1, 2), 3, 1]
    curve = NURBSCurve(np.arange(10.0).reshape(5, 2), [float(w) for w in weights], 3, knots)
    lam = sympy.Symbol("lambda")
    grid = np.linspace(0, 3, 37)
    numeric = curve.basis(grid)
    for i in range(5):
        expr = rational_basis(i, 3, knots, weights)
        exact = [float(expr.subs(lam, sympy.Rational(x).limit_denominator(10**6))) for x in grid]
        np.testing.assert_allclose(numeric[:, i], exact, atol=1e-14)


def test_rational_basis_with_symbolic_weights_reduces_to_bspline_when_equal():
    w = sympy.Symbol("w", positive=True)
    knots = [0, 0, 0, 1, 1, 1]
    expr = rational_basis(1, 3, knots, [1, w, 1])
    lam = sympy.Symbol("lambda")
    piece = expr.args[0][0]
    assert sympy.simplify(piece - 2 * w * lam * (1 - lam)
                          / ((1 - lam) ** 2 + 2 * w * lam * (1 - lam) + lam ** 2)) == 0
    assert sympy.simplify(piece.subs(w, 1) - 2 * lam * (1 - lam)) == 0


# ---------------------------------------------------------------- insertion, extraction


@pytest.mark.parametrize("curve", CASES, ids=IDS)
def test_insert_refine_elevate_keep_the_curve(curve):
    lo, hi = curve.domain
    lam = np.linspace(lo, hi, 5001)
    knot = lo + 0.4142 * (hi - lo)
    inserted = curve.insert_knot(knot, times=2)
    assert len(inserted.control_points) == len(curve.control_points) + 2
    np.testing.assert_allclose(inserted(lam), curve(lam), atol=1e-13)
    # FITPACK on the homogeneous coordinates
    tck = insert(knot, BSpline(curve.knots, np.asarray(curve.homogeneous), curve.order - 1), m=2)
    np.testing.assert_allclose(inserted.homogeneous, tck.c[:len(inserted.homogeneous)],
                               atol=1e-13)
    refined = curve.refine(RNG.uniform(lo, hi, 25))
    np.testing.assert_allclose(refined(lam), curve(lam), atol=1e-13)
    elevated = curve.elevate()
    assert elevated.order == curve.order + 1
    np.testing.assert_allclose(elevated(lam), curve(lam), atol=1e-12)


@pytest.mark.parametrize("curve", CASES, ids=IDS)
def test_to_bezier(curve):
    pieces = curve.to_bezier()
    breaks = curve.breaks
    assert len(pieces) == len(breaks) - 1
    s = np.linspace(0, 1, 201)
    for q, piece in enumerate(pieces):
        assert isinstance(piece, RationalBezierCurve) and piece.degree == curve.order - 1
        np.testing.assert_allclose(piece(s), curve(breaks[q] + s * (breaks[q + 1] - breaks[q])),
                                   atol=1e-12)


def test_rational_bezier_against_bernstein_formula():
    points = RNG.standard_normal((6, 3))
    weights = RNG.uniform(0.3, 3, 6)
    curve = RationalBezierCurve(points, weights)
    lam = np.linspace(0, 1, 999)
    bernstein = BezierCurve(points).basis(lam) * weights
    expected = bernstein @ points / bernstein.sum(axis=1, keepdims=True)
    np.testing.assert_allclose(curve(lam), expected, atol=1e-13)
    assert curve.domain == (0.0, 1.0) and curve.degree == 5


# --------------------------------------------------------------------------- the conics


def test_circle_radius_exact_at_1e5_parameters():
    for center in ([0.0, 0.0], [3.0, -2.0], [1.0, 2.0, 5.0]):
        c = circle(center, 2.5)
        points = c(np.linspace(0, 1, 100000))
        radius = np.linalg.norm(points[:, :2] - np.asarray(center)[:2], axis=1)
        assert np.abs(radius - 2.5).max() < 1e-13
        if len(center) == 3:
            np.testing.assert_allclose(points[:, 2], 5.0, atol=1e-14, rtol=0)
        np.testing.assert_allclose(c(0.0), c(1.0), atol=1e-15)
        # quarter points
        np.testing.assert_allclose(c(0.25)[:2], np.asarray(center)[:2] + [0, 2.5], atol=1e-14)


def test_circle_goes_all_the_way_round():
    angles = np.unwrap(np.arctan2(*circle([0, 0], 1)(np.linspace(0, 1, 4001)).T[::-1]))
    assert np.all(np.diff(angles) > 0)
    assert angles[-1] - angles[0] == pytest.approx(2 * np.pi, abs=1e-12)


@pytest.mark.parametrize("start, stop", [(0.0, 1.0), (0.3, 4.0), (2.0, -1.5), (0, 2 * np.pi),
                                         (-1, -1 + 1e-3)])
def test_arc(start, stop):
    a = arc([1.0, -1.0], 3.0, start, stop)
    lam = np.linspace(0, 1, 50001)
    points = a(lam)
    radius = np.linalg.norm(points - [1.0, -1.0], axis=1)
    assert np.abs(radius - 3.0).max() < 1e-13
    np.testing.assert_allclose(a(0.0), [1 + 3 * math.cos(start), -1 + 3 * math.sin(start)],
                               atol=1e-14)
    np.testing.assert_allclose(a(1.0), [1 + 3 * math.cos(stop), -1 + 3 * math.sin(stop)],
                               atol=1e-14)
    angle = np.unwrap(np.arctan2(points[:, 1] + 1, points[:, 0] - 1))
    assert angle[-1] - angle[0] == pytest.approx(stop - start, abs=1e-12)
    assert np.all(np.sign(np.diff(angle)) == np.sign(stop - start))


def test_ellipse():
    e = ellipse([1.0, 2.0], 3.0, 1.5, rotation=0.4)
    p = e(np.linspace(0, 1, 100000)) - [1.0, 2.0]
    c, s = math.cos(0.4), math.sin(0.4)
    x = p[:, 0] * c + p[:, 1] * s  # rotate back by -0.4
    y = -p[:, 0] * s + p[:, 1] * c
    np.testing.assert_allclose((x / 3.0) ** 2 + (y / 1.5) ** 2, 1.0, atol=1e-13)


def test_circle_beats_the_cubic_bezier_quarter():
    """The usual cubic Bézier quarter circle (handle 0.5523) is off by ~2.7e-4; NURBS is exact."""
    k = 4 * (math.sqrt(2) - 1) / 3
    quarter = BezierCurve([[1, 0], [1, k], [k, 1], [0, 1]])
    lam = np.linspace(0, 1, 10001)
    bezier_error = np.abs(np.linalg.norm(quarter(lam), axis=1) - 1).max()
    assert 2e-4 < bezier_error < 3e-4
    assert np.abs(np.linalg.norm(circle([0, 0], 1)(lam), axis=1) - 1).max() < 1e-15 * 10


# ------------------------------------------------------------------------ SymPy proofs


def test_circular_arc_symbolic_proves_the_circle():
    result = circular_arc_symbolic()
    assert result["residual"] == 0
    free = {s.name: s for s in result["x"].free_symbols}
    x = result["x"].subs({free["lambda"]: sympy.Rational(1, 3), free["r"]: 2,
                          free["theta"]: sympy.pi / 5})
    y = result["y"].subs({free["lambda"]: sympy.Rational(1, 3), free["r"]: 2,
                          free["theta"]: sympy.pi / 5})
    assert float(x ** 2 + y ** 2) == pytest.approx(4.0, abs=1e-14)
    # and the numeric arc of half-angle pi/5 agrees with it
    numeric = RationalBezierCurve([[2 * math.cos(math.pi / 5), -2 * math.sin(math.pi / 5)],
                                   [2 / math.cos(math.pi / 5), 0],
                                   [2 * math.cos(math.pi / 5), 2 * math.sin(math.pi / 5)]],
                                  [1, math.cos(math.pi / 5), 1])
    np.testing.assert_allclose(numeric(1 / 3), [float(x), float(y)], atol=1e-14)


# -------------------------------------------------------------------------- bad inputs


@pytest.mark.parametrize("weights, match", [
    ([1, 1, -1, 1, 1], "positive"), ([1, 1, 0, 1, 1], "positive"),
    ([1, 1, np.nan, 1, 1], "finite"), ([1, 1, np.inf, 1, 1], "finite"),
    ([1, 1, 1, 1], "one weight per control point"), ([[1, 1, 1, 1, 1]], "one weight"),
])
def test_bad_weights(weights, match):
    points = np.arange(10.0).reshape(5, 2)
    with pytest.raises(ValueError, match=match):
        NURBSCurve(points, weights, 3)
    if len(np.ravel(weights)) == 5 or match != "one weight":
        with pytest.raises(ValueError, match=match):
            RationalBezierCurve(points, weights)


def test_bad_weight_types_and_other_inputs():
    points = np.arange(10.0).reshape(5, 2)
    with pytest.raises(TypeError, match="weights"):
        NURBSCurve(points, "heavy", 3)
    with pytest.raises(TypeError, match="weights"):
        NURBSCurve(points, None, 3)
    with pytest.raises(ValueError, match="order"):
        NURBSCurve(points, np.ones(5), 6)
    with pytest.raises(ValueError, match="knots"):
        NURBSCurve(points, np.ones(5), 3, knots=[0, 1, 2])
    with pytest.raises(ValueError, match="coordinates"):
        NURBSCurve(np.arange(20.0).reshape(5, 4), np.ones(5), 3)
    curve = NURBSCurve(points, np.ones(5), 3)
    with pytest.raises(ValueError, match="domain"):
        curve(curve.domain[1] + 1)
    with pytest.raises(ValueError, match="nu"):
        curve(0.5, nu=-1)
    with pytest.raises(ValueError, match="domain"):
        curve.insert_knot(-1)
    with pytest.raises(ValueError, match="past the order"):
        curve.insert_knot(1.0, times=4)


@pytest.mark.parametrize("call, match", [
    (lambda: circle([0, 0], 0), "radius"), (lambda: circle([0, 0], -1), "radius"),
    (lambda: circle([0, 0], np.nan), "radius"), (lambda: circle([0], 1), "center"),
    (lambda: circle([0, 0, 0, 0], 1), "center"), (lambda: arc([0, 0], 1, 0, 0), "sweep"),
    (lambda: arc([0, 0], 1, 0, 7), "sweep"), (lambda: arc([0, 0], 1, np.inf, 1), "finite"),
    (lambda: ellipse([0, 0], 1, 0), "b"), (lambda: ellipse([0, 0], -2, 1), "a"),
])
def test_bad_conics(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_control_points_and_weights_are_read_only():
    curve = CASES[0]
    with pytest.raises(ValueError):
        curve.weights[0] = 2
    with pytest.raises(ValueError):
        curve.control_points[0, 0] = 2


def test_de_boor_of_a_nurbs_projects_every_level():
    from course.bspline_algorithms import de_boor

    ring = circle([0.0, 0.0], 2.0)
    for lam in (0.0, 0.1, 0.3, 0.62, 1.0):
        levels = de_boor(ring, lam)
        assert [len(level) for level in levels] == [3, 2, 1]
        np.testing.assert_allclose(levels[-1][0], ring(lam), atol=1e-14)
        np.testing.assert_allclose(np.linalg.norm(levels[-1][0]), 2.0, atol=1e-14)
    # level 0 are the control points themselves
    span = np.searchsorted(ring.knots, 0.3, side="right") - 1
    np.testing.assert_allclose(de_boor(ring, 0.3)[0], ring.control_points[span - 2:span + 1])


def test_a_circle_is_sampled_by_its_spans_everywhere():
    """The four quarter arcs of :func:`circle` are its pieces for every caller."""
    from course._curve_checks import curve_size
    from course.continuity import join_continuity
    from course.geometry import arc_length
    from course.intersections import rational_bezier_pieces
    from course.plotting.geometry import span_samples

    round_ = circle([0, 0], 2.0)
    quarters = [0.0, 0.25, 0.5, 0.75, 1.0]  # the knots 0, ¼, ½, ¾, 1 of the construction
    np.testing.assert_array_equal(round_.breaks, quarters)
    np.testing.assert_array_equal(round_.derivative(1).breaks, quarters)
    samples = span_samples(round_, 5)
    assert [(s[0], s[-1]) for s in samples] == \
        [(a, np.nextafter(b, -np.inf)) for a, b in zip(quarters[:-2], quarters[1:-1])] + \
        [(0.75, 1.0)]
    breaks, control, weights = rational_bezier_pieces(round_)
    np.testing.assert_array_equal(breaks, quarters)
    assert control.shape == (4, 3, 2)
    np.testing.assert_allclose(weights, [[1, math.sqrt(0.5), 1]] * 4, rtol=1e-15)
    # three joins, each a quarter-to-quarter meeting: the circle is G-smooth there
    joins = join_continuity(round_)
    assert len(joins) == 3 and all(j.geometric >= 2 for j in joins)
    assert curve_size(round_) == pytest.approx(4 * math.sqrt(2), rel=1e-12)  # the hull box
    assert arc_length(round_) == pytest.approx(4 * math.pi, rel=1e-12)


@pytest.mark.parametrize("nu", [1, 2, 3])
def test_the_derivative_of_a_nurbs_curve_is_exact_on_its_own_breaks(nu):
    """P^(nu) of the circle against SymPy's exact derivative of the rational quarter."""
    quarter = RationalBezierCurve([[1, 0], [1, 1], [0, 1]], [1, math.sqrt(0.5), 1])
    lam = sympy.Symbol("lam")
    w = sympy.sqrt(2) / 2
    basis = [(1 - lam) ** 2, 2 * lam * (1 - lam), lam ** 2]
    weights = [1, w, 1]
    points = [(1, 0), (1, 1), (0, 1)]
    denominator = sum(wi * b for wi, b in zip(weights, basis))
    exact = [sympy.lambdify(lam, sympy.diff(
        sum(wi * b * p[k] for wi, b, p in zip(weights, basis, points)) / denominator, lam, nu))
        for k in range(2)]
    derivative = quarter.derivative(nu)
    np.testing.assert_array_equal(derivative.breaks, [0.0, 1.0])
    s = np.linspace(0, 1, 33)
    expected = np.column_stack([exact[0](s), exact[1](s)])
    # P^(nu) grows like nu! on the quarter; 1e-12 of it is well above the quotient rule's
    # rounding (a few ulps per term, nu terms)
    np.testing.assert_allclose(derivative(s), expected, atol=1e-12 * math.factorial(nu) * 4)
