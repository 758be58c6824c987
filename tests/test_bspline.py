"""B-spline curves (7.5, eq. 7.16-7.17): SymPy vs naive vs NumPy vs SciPy, the properties of
7.5.2 as property tests, and every bad input."""

from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline
from scipy.optimize import linprog

from course import bspline
from course.bspline import BSplineCurve, cox_de_boor, knot_vector
from course.curve import PiecewiseCurve

LAM = sympy.Symbol("lambda")
PITFALL_KNOTS = [0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4]


# ------------------------------------------------------------------ naive references


def naive_basis(i, order, knots, x, closed=False):
    """Eq. 7.17 written out literally (exact with Fractions), 0/0 := 0.

    ``closed=False``: half-open base case with the last non-empty span of the knot
    vector closed. ``closed=True``: the chapter's closed base case, for the pitfall.
    """
    if order == 1:
        if closed:
            return 1 if knots[i] <= x <= knots[i + 1] else 0
        last = max(k for k in range(len(knots) - 1) if knots[k] < knots[k + 1])
        if knots[i] <= x < knots[i + 1] or (i == last and x == knots[i + 1]):
            return 1
        return 0
    total = 0
    left = knots[i + order - 1] - knots[i]
    if left != 0:
        total += (x - knots[i]) / left * naive_basis(i, order - 1, knots, x, closed)
    right = knots[i + order] - knots[i + 1]
    if right != 0:
        total += (knots[i + order] - x) / right * naive_basis(i + 1, order - 1, knots, x, closed)
    return total


@st.composite
def knot_vectors(draw, order, n_points, max_multiplicity=None, clamp=None):
    """A random non-decreasing knot vector of n+1+d knots with a non-empty domain.

    Interior knots repeat up to ``max_multiplicity`` (default d-1) times; a clamped
    (open) vector repeats its two end knots exactly d times.
    """
    top = max_multiplicity or max(order - 1, 1)
    clamped = clamp if clamp is not None else draw(st.booleans())
    total = n_points + order - (2 * order if clamped else 0)
    steps = st.sampled_from([0.25, 0.5, 1.0, 1.5, 2.0, 3.0])
    value = draw(st.integers(-20, 20)) / 4
    knots = []
    while len(knots) < total:
        knots += [value] * draw(st.integers(1, top))
        value += draw(steps)
    knots = knots[:total]
    if clamped:
        first = (knots[0] if knots else value) - draw(steps)
        knots = [first] * order + knots + [value] * order
    assume(knots[order - 1] < knots[n_points])
    return knots


@st.composite
def curves(draw, orders=(2, 6), dims=(2, 3), extra_points=6, clamp=None):
    """(curve, points, knots, order) with a random knot vector and random points."""
    order = draw(st.integers(*orders))
    n_points = draw(st.integers(order, order + extra_points))
    dim = draw(st.sampled_from(dims))
    knots = draw(knot_vectors(order, n_points, clamp=clamp))
    seed = draw(st.integers(0, 2**32 - 1))
    points = np.random.default_rng(seed).uniform(-10, 10, (n_points, dim))
    return BSplineCurve(points, order, knots), points, np.array(knots), order


def sample(curve, m=301):
    """Parameters over the domain, including every knot inside it."""
    lo, hi = curve.domain
    knots = curve.knots[(curve.knots >= lo) & (curve.knots <= hi)]
    return np.unique(np.concatenate([np.linspace(lo, hi, m), knots]))


def scipy_sites(lam, knots, n_points):
    """Where to ask SciPy for the values at ``lam``.

    When λ_n = λ_{n+1} (a repeated knot at the end of the domain, not clamped), SciPy's
    BSpline returns 0 at x = t[n], the end of its base interval: it picks the empty
    span [t[n-1], t[n]). The curve is continuous there, so ask for the left limit.
    """
    at = lam.copy()
    if knots[n_points - 1] == knots[n_points]:
        at[at == knots[n_points]] = np.nextafter(knots[n_points], -np.inf)
    return at


# ---------------------------------------------------------------- eq. 7.17 in SymPy


@settings(max_examples=25, deadline=None)
@given(data=st.data())
def test_cox_de_boor_equals_naive_recursion_exactly(data):
    order = data.draw(st.integers(1, 4))
    n_points = data.draw(st.integers(order, order + 3))
    knots = [Fraction(k).limit_denominator(8) for k in
             data.draw(knot_vectors(order, n_points, max_multiplicity=order))]
    i = data.draw(st.integers(0, n_points - 1))
    expr = cox_de_boor(i, order, knots)
    sites = sorted(set(knots) | {(a + b) / 2 for a, b in zip(knots, knots[1:])}
                   | {a + Fraction(1, 7) * (b - a) for a, b in zip(knots, knots[1:])})
    for x in sites:
        exact = sympy.Rational(x.numerator, x.denominator)
        assert expr.subs(LAM, exact) == sympy.Rational(str(naive_basis(i, order, knots, x)))


@settings(max_examples=15, deadline=None)
@given(case=curves(orders=(2, 5), extra_points=3))
def test_cox_de_boor_equals_numeric_basis(case):
    curve, _, knots, order = case
    lam = sample(curve, 41)
    numeric = curve.basis(lam)
    for i in range(len(curve.control_points)):
        # 40 digits: global polynomials in λ cancel badly in doubles (PITFALLS).
        exact = sympy.lambdify(LAM, cox_de_boor(i, order, knots), "mpmath")
        with mpmath.workdps(40):
            symbolic = [float(exact(mpmath.mpf(x))) for x in lam]
        np.testing.assert_allclose(numeric[:, i], symbolic, rtol=0, atol=1e-13)


def test_partition_of_unity_exact_in_the_pitfalls_example():
    expressions = [cox_de_boor(i, 4, PITFALL_KNOTS) for i in range(7)]
    for x in [0, sympy.Rational(1, 3), 1, 2, sympy.Rational(5, 2), 3, 4]:
        assert sum(e.subs(LAM, x) for e in expressions) == 1
    curve = BSplineCurve(np.random.default_rng(0).random((7, 3)), 4, PITFALL_KNOTS)
    np.testing.assert_allclose(curve.basis([0, 1, 2, 3, 4]).sum(axis=1), 1, rtol=0, atol=1e-14)


def test_the_chapters_closed_base_case_double_counts_at_interior_knots():
    """The claim in cox_de_boor's Notes: closed order-1 intervals sum to 2 at λ = 1, 2, 3."""
    for x in (1, 2, 3):
        closed = sum(naive_basis(i, 4, PITFALL_KNOTS, Fraction(x), closed=True) for i in range(7))
        ours = sum(cox_de_boor(i, 4, PITFALL_KNOTS).subs(LAM, x) for i in range(7))
        assert closed == 2 and ours == 1


@settings(max_examples=25, deadline=None)
@given(case=curves(orders=(2, 6)))
def test_partition_of_unity_exactly_one_at_knots_and_domain_end(case):
    curve, _, knots, order = case
    lo, hi = curve.domain
    sites = sorted({k for k in knots if lo <= k <= hi})
    exact = [sympy.Rational(k) for k in knots]
    for x in sites:
        total = sum(cox_de_boor(i, order, exact).subs(LAM, sympy.Rational(x))
                    for i in range(len(curve.control_points)))
        assert total == 1
    np.testing.assert_allclose(curve.basis(sites).sum(axis=1), 1, rtol=0, atol=1e-13)


@pytest.mark.parametrize("order, knots", [(2, (0, 1, 2, 3, 4)), (3, (0, 0, 0, 1, 2, 2, 2)),
                                          (3, (0, 1, 1, 3, 4, 6)), (2, (0, 0, 1, 3, 3))])
def test_cox_de_boor_agrees_with_sympy_bspline_basis_away_from_knots(order, knots):
    x = sympy.Symbol("x")
    sites = [sympy.Rational(k) + sympy.Rational(p, 7) for k in range(knots[-1]) for p in (1, 3, 6)]
    for i in range(len(knots) - order):
        reference = sympy.bspline_basis(order - 1, tuple(sympy.Integer(k) for k in knots), i, x)
        ours = cox_de_boor(i, order, list(knots))
        for s in sites:
            assert ours.subs(LAM, s) == reference.subs(x, s)


@pytest.mark.parametrize("order", [1, 2, 3, 4, 5, 6])
def test_span_derivation_equals_cox_de_boor_on_one_span(order):
    """The generic-span matrix (eq. 7.17 with symbolic offsets) vs the concrete Piecewise."""
    rng = np.random.default_rng(order)
    knots = np.cumsum(rng.integers(0, 3, 2 * order + 2)).tolist()
    j = order  # a span with d-1 knots to its left and d to its right
    knots[j + 1] = knots[j] + 2  # non-empty
    knots[j + 2:] = [k + 2 for k in knots[j + 2:]]
    symbols, matrix = bspline.span_basis_coefficients(order)
    names = [k for k in range(-(order - 2), order) if k]
    values = {sym: sympy.Integer(knots[j + k] - knots[j]) for sym, k in zip(symbols, names)}
    s = sympy.Symbol("s")
    exact = matrix.xreplace(values)
    for b in range(order):
        local = sum(exact[b, p] * s**p for p in range(order))
        piece = cox_de_boor(j - order + 1 + b, order, knots)
        for x in (sympy.Rational(1, 3), sympy.Rational(1), sympy.Rational(7, 4)):
            assert sympy.nsimplify(local.subs(s, x)) == piece.subs(LAM, knots[j] + x)
    # The lambdified evaluator gives the same numbers as the explicit matrix.
    offsets = np.array([[float(values[sym])] for sym in symbols]).reshape(len(symbols), 1)
    numeric = bspline.span_basis_evaluator(order)(offsets)[0]
    np.testing.assert_allclose(numeric, np.array(exact, dtype=float), rtol=1e-13, atol=1e-14)


def test_cox_de_boor_accepts_lists_tuples_arrays_and_floats_alike():
    from_list = cox_de_boor(2, 3, [0, 0.5, 1, 1.5, 2, 2.5])
    assert cox_de_boor(2, 3, (0, 0.5, 1, 1.5, 2, 2.5)) == from_list
    assert cox_de_boor(2, 3, np.array([0, 0.5, 1, 1.5, 2, 2.5])) == from_list
    assert cox_de_boor(2, 3, [0, sympy.Rational(1, 2), 1, Fraction(3, 2), 2, 2.5]) == from_list
    # uniform quadratic at a knot
    assert from_list.subs(LAM, sympy.Rational(3, 2)) == sympy.Rational(1, 2)


# ---------------------------------------------------------------- SciPy as the oracle


@settings(max_examples=60, deadline=None)
@given(case=curves())
def test_curve_basis_and_derivative_match_scipy(case):
    curve, points, knots, order = case
    lam = sample(curve)
    reference = BSpline(knots, points, order - 1)
    at = scipy_sites(lam, knots, len(points))
    np.testing.assert_allclose(curve(lam), reference(at), rtol=0, atol=1e-10)
    design = BSpline.design_matrix(at, knots, order - 1).toarray()
    np.testing.assert_allclose(curve.basis(lam), design, rtol=0, atol=1e-12)
    derivative = curve.derivative()
    assert derivative.order == order - 1 and derivative.domain == curve.domain
    slope = reference.derivative()(at)
    scale = max(1.0, np.abs(slope).max())
    np.testing.assert_allclose(derivative(lam), slope, rtol=0, atol=1e-10 * scale)


@settings(max_examples=20, deadline=None)
@given(case=curves(orders=(3, 6), extra_points=3))
def test_second_derivative_matches_scipy(case):
    curve, points, knots, order = case
    lam = sample(curve, 101)
    # nu=2 in __call__: BSpline.derivative(2) refuses a knot of multiplicity d-1 (C^0).
    reference = BSpline(knots, points, order - 1)(scipy_sites(lam, knots, len(points)), nu=2)
    scale = max(1.0, np.abs(reference).max())
    np.testing.assert_allclose(curve.derivative().derivative()(lam), reference, rtol=0,
                               atol=1e-9 * scale)


@pytest.mark.parametrize("n_points", [10, 1000])
def test_large_open_uniform_cubic_matches_scipy(n_points):
    points = np.random.default_rng(n_points).standard_normal((n_points, 3))
    curve = BSplineCurve(points)
    lam = np.linspace(*curve.domain, 20001)
    np.testing.assert_allclose(curve(lam), BSpline(curve.knots, points, 3)(lam), rtol=0, atol=1e-12)


def test_order_2_derivative_is_piecewise_constant_and_then_zero():
    points = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0]])
    curve = BSplineCurve(points, order=2, knots="uniform")
    slope = curve.derivative()
    assert isinstance(slope, BSplineCurve) and slope.order == 1 and slope.degree == 0
    lam = sample(curve)
    np.testing.assert_allclose(slope(lam), BSpline(curve.knots, points, 1).derivative()(lam),
                               atol=1e-12)
    np.testing.assert_allclose(slope(1.5), points[1] - points[0])
    # Between the knots a piecewise constant curve has derivative 0; beyond the degree the
    # derivative is the zero piecewise curve (as SciPy's BSpline(x, nu) gives).
    for zero in (slope.derivative(), curve.derivative(2)):
        assert not isinstance(zero, BSplineCurve) and isinstance(zero, PiecewiseCurve)
        np.testing.assert_array_equal(zero(lam), np.zeros((len(lam), 2)))
    np.testing.assert_array_equal(curve(lam, nu=2), np.zeros((len(lam), 2)))


def test_shapes_of_results():
    curve = BSplineCurve(np.random.default_rng(1).random((6, 3)), 3)
    assert curve(0.5).shape == (3,)
    assert curve([0.5]).shape == (1, 3)
    assert curve(np.full((2, 4), 0.5)).shape == (2, 4, 3)
    assert curve.basis(0.5).shape == (6,)
    assert curve.basis([0.1, 0.5, 0.9]).shape == (3, 6)
    lo, hi = curve.domain
    # round-off clipped
    np.testing.assert_allclose(curve([lo - 1e-15, hi + 1e-15]), curve([lo, hi]))


# ------------------------------------------------------------- knot vectors


@pytest.mark.parametrize("n_points, order", [(2, 2), (4, 4), (7, 3), (10, 4), (12, 6)])
def test_knot_vectors(n_points, order):
    uniform = knot_vector(n_points, order, "uniform")
    np.testing.assert_array_equal(uniform, np.arange(n_points + order))
    clamped = knot_vector(n_points, order)
    assert clamped.shape == (n_points + order,)
    assert np.all(clamped[:order] == 0) and np.all(clamped[-order:] == n_points - order + 1)
    np.testing.assert_array_equal(np.diff(clamped[order - 1:n_points + 1]), 1)
    np.testing.assert_array_equal(knot_vector(n_points, order, list(uniform)), uniform)
    assert BSplineCurve(np.zeros((n_points, 2)), order).domain == (0.0, n_points - order + 1.0)


# ---------------------------------------------------------------- 7.5.2 properties


def one_sided_derivatives(curve, q):
    """Left and right k-th derivatives (k = 0..d-1) at breaks[q], from the span coefficients."""
    from math import factorial

    d = curve.order
    h = curve.breaks[q] - curve.breaks[q - 1]
    right = [factorial(k) * curve.coefficients[q, k] for k in range(d)]
    left = [sum(factorial(p) // factorial(p - k) * curve.coefficients[q - 1, p] * h ** (p - k)
                for p in range(k, d)) for k in range(d)]
    return left, right


@settings(max_examples=40, deadline=None)
@given(case=curves())
def test_degree_d_minus_1_on_every_span(case):
    curve, _, _, order = case
    assert curve.coefficients.shape == (len(curve.spans), order, curve.control_points.shape[1])
    assert curve.degree == order - 1
    for a, b in zip(curve.breaks, curve.breaks[1:]):
        lam = np.linspace(a + 0.05 * (b - a), b - 0.05 * (b - a), order + 1)
        values = curve(lam)
        difference = np.diff(values, n=order, axis=0)  # vanishes for degree <= d-1
        assert np.abs(difference).max() <= 1e-9 * 2**order * max(1.0, np.abs(values).max())


@settings(max_examples=40, deadline=None)
@given(case=curves())
def test_continuity_c_d_minus_1_minus_m_at_a_knot_of_multiplicity_m(case):
    curve, _, knots, order = case
    for q in range(1, len(curve.breaks) - 1):
        multiplicity = int(np.sum(knots == curve.breaks[q]))
        left, right = one_sided_derivatives(curve, q)
        for k in range(order - multiplicity):  # C^{d-1-m}; C^{d-2} at a simple knot
            scale = max(1.0, np.abs(left[k]).max(), np.abs(right[k]).max())
            np.testing.assert_allclose(left[k], right[k], rtol=0, atol=1e-9 * scale)


def test_continuity_is_exactly_c_d_minus_1_minus_m_not_more():
    """A double knot in a cubic: the first derivative is continuous, the second jumps."""
    points = np.array([[0, 0], [1, 3], [2, -1], [4, 2], [5, 0], [6, 1]], dtype=float)
    curve = BSplineCurve(points, 4, [0, 0, 0, 0, 1, 1, 2, 2, 2, 2])
    left, right = one_sided_derivatives(curve, 1)
    np.testing.assert_allclose(left[1], right[1], atol=1e-12)
    assert np.abs(left[2] - right[2]).max() > 1e-3


@settings(max_examples=40, deadline=None)
@given(case=curves())
def test_n_plus_1_blending_functions_d_per_span(case):
    curve, _, _, order = case
    n_points = len(curve.control_points)
    lam = sample(curve, 401)
    basis = curve.basis(lam)
    assert basis.shape == (len(lam), n_points)
    assert np.all(basis >= -1e-14)
    # B_i is non-zero on the domain exactly where P_i has a span to move; with knots
    # repeated at a domain end (not clamped) a support can lie outside the domain.
    used = [bool(curve.segments_affected_by(i)) for i in range(n_points)]
    np.testing.assert_array_equal(basis.max(axis=0) > 0, used)
    middles = (curve.breaks[:-1] + curve.breaks[1:]) / 2
    for j, row in zip(curve.spans, curve.basis(middles)):
        assert set(np.flatnonzero(row > 0)) == set(range(j - order + 1, j + 1))  # d points


@pytest.mark.parametrize("kind", ["uniform", "open-uniform"])
@pytest.mark.parametrize("order", [2, 3, 4, 6])
def test_every_blending_function_is_used_with_the_standard_knots(kind, order):
    curve = BSplineCurve(np.zeros((order + 4, 2)), order, kind)
    assert curve.basis(sample(curve, 401)).max(axis=0).min() > 0
    assert all(len(curve.segments_affected_by(i)) >= 1 for i in range(order + 4))


@settings(max_examples=40, deadline=None)
@given(case=curves(), data=st.data())
def test_local_control(case, data):
    curve, points, knots, order = case
    i = data.draw(st.integers(0, len(points) - 1))
    moved = points.copy()
    step = data.draw(st.sampled_from([[1.0, -2.0, 0.5], [0.0, 0.0, 3.0]]))
    moved[i] += np.array(step)[:points.shape[1]]
    assume(np.any(moved[i] != points[i]))
    other = BSplineCurve(moved, order, knots)
    affected = curve.segments_affected_by(i)
    assert len(affected) <= order
    lam = sample(curve, 601)
    changed = lam[np.abs(other(lam) - curve(lam)).max(axis=1) > 1e-12]
    inside = np.zeros(changed.shape, bool)
    for j in affected:
        inside |= (knots[j] <= changed) & (changed <= knots[j + 1])
        middle = (knots[j] + knots[j + 1]) / 2
        assert np.abs(other(middle) - curve(middle)).max() > 0
    assert inside.all()


@settings(max_examples=30, deadline=None)
@given(case=curves(clamp=True))
def test_open_uniform_curve_starts_at_p0_and_ends_at_pn(case):
    curve, points, _, _ = case
    np.testing.assert_allclose(curve(curve.domain[0]), points[0], atol=1e-12)
    np.testing.assert_allclose(curve(curve.domain[1]), points[-1], atol=1e-12)


@pytest.mark.parametrize("order", [2, 3, 4, 5])
def test_open_uniform_knot_kind_interpolates_the_ends(order):
    points = np.random.default_rng(order).random((order + 3, 3))
    curve = BSplineCurve(points, order)
    np.testing.assert_allclose(curve(list(curve.domain)), points[[0, -1]], atol=1e-14)


def in_hull(point, vertices):
    """Whether ``point`` is a convex combination of the rows of ``vertices`` (an LP)."""
    a_eq = np.vstack([vertices.T, np.ones(len(vertices))])
    result = linprog(np.zeros(len(vertices)), A_eq=a_eq, b_eq=np.append(point, 1.0),
                     bounds=(0, None), method="highs")
    return result.status == 0


@settings(max_examples=15, deadline=None)
@given(case=curves(extra_points=4))
def test_convex_hull_span_by_span(case):
    curve, points, _, order = case
    for j, a, b in zip(curve.spans, curve.breaks, curve.breaks[1:]):
        for point in curve(np.linspace(a, b, 4)[1:-1]):
            assert in_hull(point, points[j - order + 1:j + 1])


# ------------------------------------------------------------------------ bad input

GOOD = np.random.default_rng(2).random((5, 3))


@pytest.mark.parametrize(
    "call, error, words",
    [
        (lambda: BSplineCurve(GOOD, order=6), ValueError,
         "order d=6 needs at least 6 control points"),
        (lambda: BSplineCurve(GOOD, order=1), ValueError, "order must be at least 2"),
        (lambda: BSplineCurve(GOOD, order=2.5), TypeError, "order"),
        (lambda: BSplineCurve(GOOD, order="4"), TypeError, "order"),
        (lambda: BSplineCurve(GOOD[:1], order=2), ValueError, "control_points needs at least 2"),
        (lambda: BSplineCurve(np.zeros((5, 4))), ValueError, "control_points"),
        (lambda: BSplineCurve(np.zeros(5)), ValueError, "control_points"),
        (lambda: BSplineCurve([[0, 0], [1, np.nan], [2, 0], [3, 1]]), ValueError,
         "control_points must be finite"),
        (lambda: BSplineCurve([[0, 0], [1, np.inf], [2, 0], [3, 1]]), ValueError,
         "control_points must be finite"),
        (lambda: BSplineCurve("abcd"), TypeError, "control_points"),
        (lambda: BSplineCurve(GOOD, 2, [0, 1, 3, 2, 4, 5, 6]), ValueError,
         "knots must be non-decreasing"),
        (lambda: BSplineCurve(GOOD, 2, [0, 1, 2, 3, 4, 5]), ValueError,
         "knots: a B-spline of order d with n+1 control points needs n+1+d knots"),
        (lambda: BSplineCurve(GOOD, 2, "clamped"), ValueError, "knots must be one of"),
        (lambda: BSplineCurve(GOOD, 2, [0, 1, 2, np.nan, 4, 5, 6]), ValueError,
         "knots must be finite"),
        (lambda: BSplineCurve(GOOD, 2, [0, 1, 2, "x", 4, 5, 6]), TypeError, "knots"),
        (lambda: BSplineCurve(GOOD, 2, [[0, 1, 2, 3, 4, 5, 6]]), ValueError, "knots must be a 1-D"),
        (lambda: BSplineCurve(GOOD, 3, [0, 0, 1, 1, 1, 1, 1, 2]), ValueError,
         "knots give a domain of zero width"),
        (lambda: BSplineCurve(GOOD, 2, object()), TypeError, "knots must be numeric"),
        (lambda: BSplineCurve(GOOD)(2.5), ValueError, "lam must lie in the curve's domain"),
        (lambda: BSplineCurve(GOOD)([0.5, -0.1]), ValueError, "lam must lie in the curve's domain"),
        (lambda: BSplineCurve(GOOD)(np.nan), ValueError, "lam must be finite"),
        (lambda: BSplineCurve(GOOD)("half"), TypeError, "lam"),
        (lambda: BSplineCurve(GOOD).basis(3.0), ValueError, "lam must lie in the curve's domain"),
        (lambda: BSplineCurve(GOOD).basis(["x"]), TypeError, "lam"),
        (lambda: BSplineCurve(GOOD).segments_affected_by(5), ValueError, "i must be at most 4"),
        (lambda: BSplineCurve(GOOD).segments_affected_by(-1), ValueError, "i must be at least 0"),
        (lambda: BSplineCurve(GOOD).segments_affected_by(1.5), TypeError, "i must be an integer"),
        (lambda: knot_vector(1, 2), ValueError, "n_control must be at least 2"),
        (lambda: knot_vector("5", 4), TypeError, "n_control"),
        (lambda: knot_vector(5, 6), ValueError, "order d=6 needs at least 6 control points"),
        (lambda: knot_vector(5, 0), ValueError, "order must be at least 2"),
        (lambda: knot_vector(5, 4, "open"), ValueError, "kind must be one of"),
        (lambda: knot_vector(5, 4, 3), TypeError, "kind"),
        (lambda: knot_vector(5, 2, [0, 1, 2]), ValueError, "kind: a B-spline of order d"),
        (lambda: cox_de_boor(4, 3, [0, 1, 2, 3, 4, 5]), ValueError, "i must be at most 2"),
        (lambda: cox_de_boor(-1, 3, [0, 1, 2, 3, 4, 5]), ValueError, "i must be at least 0"),
        (lambda: cox_de_boor("0", 3, [0, 1, 2, 3, 4, 5]), TypeError, "i must be an integer"),
        (lambda: cox_de_boor(0, 0, [0, 1, 2, 3]), ValueError, "order must be at least 1"),
        (lambda: cox_de_boor(0, 4, [0, 1, 2]), ValueError,
         "knots: B_{i,d} of order d=4 needs at least"),
        (lambda: cox_de_boor(0, 2, [0, 2, 1, 3]), ValueError, "knots must be non-decreasing"),
        (lambda: cox_de_boor(0, 2, [0, 1, np.inf, 3]), ValueError, "knots must be finite"),
        (lambda: cox_de_boor(0, 2, ["a", "b", "c"]), TypeError, "knots"),
        (lambda: cox_de_boor(0, 2, [0, sympy.Symbol("t"), 2]), TypeError, "knots"),
    ],
)
def test_bad_input_raises_naming_the_argument(call, error, words):
    with pytest.raises(error) as info:
        call()
    assert words in str(info.value)


def test_domain_slack_is_only_round_off():
    curve = BSplineCurve(GOOD)
    lo, hi = curve.domain
    curve([lo - 1e-14, hi + 1e-14])  # clipped, not refused
    with pytest.raises(ValueError, match="lam"):
        curve(hi + 1e-6)


# ---------------------------------------------------------------------------- caching


def test_the_derivation_is_built_once_per_order():
    bspline.span_basis_evaluator.cache_clear()
    bspline.span_basis_coefficients.cache_clear()
    BSplineCurve(GOOD, 5)
    first = bspline.span_basis_evaluator.cache_info()
    assert (first.misses, first.hits) == (1, 0)
    BSplineCurve(GOOD[::-1], 5, "uniform")
    second = bspline.span_basis_evaluator.cache_info()
    assert (second.misses, second.hits) == (1, 1)
    assert bspline.span_basis_coefficients(5) is bspline.span_basis_coefficients(5)


def test_cox_de_boor_is_cached_on_tuple_knots():
    knots = [0, 0, 1, 2, 3, 3]
    cox_de_boor(1, 3, knots)
    before = bspline._cox_de_boor.cache_info().hits
    assert cox_de_boor(1, 3, np.array(knots, dtype=float)) is cox_de_boor(1, 3, tuple(knots))
    assert bspline._cox_de_boor.cache_info().hits == before + 2
