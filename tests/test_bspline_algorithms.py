"""B-spline algorithms beyond the chapter: de Boor, Boehm insertion, refinement, Bézier
extraction and degree elevation, against SciPy's BSpline and FITPACK's ``insert``, a naive
evaluation of eq. 7.16-7.17 and a SymPy derivation; and every bad input."""

import doctest
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline, insert

import course.bspline_algorithms
from course import bspline_algorithms as alg
from course.bezier import BezierCurve
from course.bspline import BSplineCurve

RNG = np.random.default_rng(16)


def random_knots(rng, n_points, order, clamped=True):
    """A non-decreasing knot vector of n+1+d knots, interior multiplicities 1 ... d-1."""
    inner = n_points - order
    multiplicities = []
    while sum(multiplicities) < inner:
        multiplicities.append(int(rng.integers(1, order)))
    if multiplicities:
        multiplicities[-1] -= sum(multiplicities) - inner
    values = np.cumsum(rng.choice([0.5, 1.0, 1.5, 2.0], size=len(multiplicities)))
    interior = np.repeat(values, multiplicities)
    hi = (values[-1] if len(values) else 0.0) + 1.0
    if clamped:
        return np.concatenate([np.zeros(order), interior, np.full(order, hi)])
    lead = -0.5 * np.arange(order - 1, 0, -1)
    trail = hi + 0.5 * np.arange(1, order)
    return np.concatenate([lead, [0.0], interior, [hi], trail])


def curves():
    """A few B-splines of different orders, dimensions and knot vectors."""
    result = []
    for order, n_points, dim, clamped in [(2, 5, 2, True), (3, 7, 3, True), (4, 9, 3, True),
                                          (4, 9, 2, False), (5, 8, 3, True), (6, 12, 2, False)]:
        knots = random_knots(RNG, n_points, order, clamped)
        result.append(BSplineCurve(RNG.standard_normal((n_points, dim)), order, knots))
    return result


CURVES = curves()
IDS = [f"d{c.order}-{len(c.control_points)}pts-{c.control_points.shape[1]}D" for c in CURVES]


def samples(curve, count=2001):
    return np.linspace(*curve.domain, count)


def naive_point(points, order, knots, lam):
    """Eq. 7.16 with eq. 7.17 written out (half-open spans, last non-empty one closed)."""
    knots = list(knots)
    lo, hi = knots[order - 1], knots[len(points)]
    last = max(k for k in range(order - 1, len(points)) if knots[k] < knots[k + 1])

    def basis(i, r):
        if r == 1:
            if lam == hi:  # the last non-empty span of the domain is closed
                return 1.0 if i == last else 0.0
            return 1.0 if knots[i] <= lam < knots[i + 1] else 0.0
        total = 0.0
        if knots[i + r - 1] > knots[i]:
            total += (lam - knots[i]) / (knots[i + r - 1] - knots[i]) * basis(i, r - 1)
        if knots[i + r] > knots[i + 1]:
            total += (knots[i + r] - lam) / (knots[i + r] - knots[i + 1]) * basis(i + 1, r - 1)
        return total

    assert lo <= lam <= hi
    return sum(basis(i, order) * np.asarray(p) for i, p in enumerate(points))


def test_doctests():
    assert doctest.testmod(course.bspline_algorithms).failed == 0


# ------------------------------------------------------------------------------ de Boor


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_de_boor_levels(curve):
    order = curve.order
    for lam in np.linspace(*curve.domain, 13):
        levels = alg.de_boor(curve, lam)
        assert [len(level) for level in levels] == list(range(order, 0, -1))
        np.testing.assert_allclose(levels[-1][0], curve(lam), atol=1e-13)
        np.testing.assert_allclose(levels[-1][0],
                                   naive_point(curve.control_points, order, curve.knots, lam),
                                   atol=1e-12)
        span, _ = alg.de_boor_levels(curve.control_points, order, curve.knots, lam)
        np.testing.assert_array_equal(levels[0], curve.control_points[span - order + 1:span + 1])
        assert curve.knots[span] <= lam <= curve.knots[span + 1]
        # every point of level r lies on the segment between two neighbours of level r-1
        for above, below in zip(levels, levels[1:]):
            for q, point in enumerate(below):
                a, b = above[q], above[q + 1]
                if np.allclose(a, b):
                    continue
                t = np.dot(point - a, b - a) / np.dot(b - a, b - a)
                assert -1e-12 <= t <= 1 + 1e-12
                np.testing.assert_allclose(point, a + t * (b - a), atol=1e-12)


def test_de_boor_bad_input():
    curve = CURVES[2]
    with pytest.raises(ValueError, match="domain"):
        alg.de_boor(curve, curve.domain[1] + 1)
    with pytest.raises(ValueError, match="single number"):
        alg.de_boor(curve, [0.1, 0.2])
    with pytest.raises(TypeError, match="numeric"):
        alg.de_boor(curve, "half")


# ----------------------------------------------------------------------- knot insertion


def scipy_insert(curve, knot, times=1):
    """FITPACK's insertion of ``knot`` into the curve, as (control points, knots)."""
    tck = BSpline(np.array(curve.knots), np.array(curve.control_points), curve.order - 1)
    result = insert(knot, tck, m=times)
    return result.c[:len(result.t) - curve.order], result.t


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_insert_knot_same_curve_and_fitpack(curve):
    lo, hi = curve.domain
    lam = samples(curve)
    for knot in [lo + 0.37 * (hi - lo), lo + 0.81 * (hi - lo), float(curve.knots[curve.order])]:
        present = alg.multiplicity(curve.knots, knot)
        for times in range(1, curve.order - present + 1):
            points, knots = alg.insert_knot(curve.control_points, curve.order, curve.knots,
                                            knot, times)
            assert points.shape == (len(curve.control_points) + times,
                                    curve.control_points.shape[1])
            assert alg.multiplicity(knots, knot) == present + times
            new = BSplineCurve(points, curve.order, knots)
            assert new.domain == curve.domain
            np.testing.assert_allclose(new(lam), curve(lam), atol=1e-13, rtol=0)
            if present + times <= curve.order - 1 and lo < knot < hi:
                ref_points, ref_knots = scipy_insert(curve, knot, times)
                np.testing.assert_array_equal(knots, ref_knots)
                np.testing.assert_allclose(points, ref_points, atol=1e-13, rtol=0)


def test_insert_knot_at_domain_ends_of_unclamped_curve():
    curve = CURVES[3]  # order 4, unclamped
    lam = samples(curve)
    for knot in curve.domain:
        points, knots = alg.insert_knot(curve.control_points, 4, curve.knots, knot)
        np.testing.assert_allclose(BSplineCurve(points, 4, knots)(lam), curve(lam), atol=1e-13)


def test_insert_knot_by_hand():
    """A cubic Bézier segment with the knot 1/2 inserted: the midpoints of the legs."""
    points = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    new, knots = alg.insert_knot(points, 4, [0, 0, 0, 0, 1, 1, 1, 1], 0.5)
    np.testing.assert_array_equal(new, [[0, 0], [0.5, 1], [2, 2], [3.5, 1], [4, 0]])
    np.testing.assert_array_equal(knots, [0, 0, 0, 0, 0.5, 1, 1, 1, 1])


def test_insert_knot_errors():
    curve = CURVES[2]
    args = (curve.control_points, curve.order, curve.knots)
    lo, hi = curve.domain
    with pytest.raises(ValueError, match="domain"):
        alg.insert_knot(*args, hi + 0.5)
    with pytest.raises(ValueError, match="domain"):
        alg.insert_knot(*args, lo - 1e-3)
    with pytest.raises(ValueError, match="past the order"):
        alg.insert_knot(*args, lo)  # already d times
    with pytest.raises(ValueError, match="past the order"):
        alg.insert_knot(*args, (lo + hi) / 3, times=curve.order + 1)
    with pytest.raises(ValueError, match="times"):
        alg.insert_knot(*args, (lo + hi) / 3, times=0)
    with pytest.raises(TypeError, match="times"):
        alg.insert_knot(*args, (lo + hi) / 3, times=1.5)
    with pytest.raises(ValueError, match="finite"):
        alg.insert_knot(*args, np.nan)
    with pytest.raises(TypeError, match="numeric"):
        alg.insert_knot(*args, "middle")
    with pytest.raises(ValueError, match="single number"):
        alg.insert_knot(*args, [0.5, 0.6])
    with pytest.raises(ValueError, match="non-decreasing"):
        alg.insert_knot(curve.control_points, curve.order, curve.knots[::-1], 0.5)
    with pytest.raises(ValueError, match="knots"):
        alg.insert_knot(curve.control_points, curve.order, curve.knots[:-1], 0.5)


# --------------------------------------------------------------------------- refinement


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_refine_equals_repeated_insertion_and_fitpack(curve):
    lo, hi = curve.domain
    new_knots = RNG.uniform(lo, hi, 40)
    points, knots = alg.refine_knots(curve.control_points, curve.order, curve.knots, new_knots)
    one_by_one, one_knots = curve.control_points, curve.knots
    tck = BSpline(np.array(curve.knots), np.array(curve.control_points), curve.order - 1)
    for knot in new_knots:
        one_by_one, one_knots = alg.insert_knot(one_by_one, curve.order, one_knots, knot)
        tck = insert(knot, tck)
    np.testing.assert_array_equal(knots, one_knots)
    np.testing.assert_allclose(points, one_by_one, atol=1e-13, rtol=0)
    np.testing.assert_allclose(points, tck.c[:len(points)], atol=1e-13, rtol=0)
    np.testing.assert_allclose(BSplineCurve(points, curve.order, knots)(samples(curve)),
                               curve(samples(curve)), atol=1e-13, rtol=0)


def test_refine_with_repeats_up_to_the_order():
    curve = CURVES[2]
    knot = 1.25 if alg.multiplicity(curve.knots, 1.25) == 0 else 1.3
    points, knots = alg.refine_knots(curve.control_points, 4, curve.knots, [knot] * 4)
    assert alg.multiplicity(knots, knot) == 4
    np.testing.assert_allclose(BSplineCurve(points, 4, knots)(samples(curve)),
                               curve(samples(curve)), atol=1e-13)


def test_refined_polygon_closes_in_on_the_curve():
    """Uniform refinement: the control polygon converges to the curve (corner cutting)."""
    curve = CURVES[2]
    points, knots = curve.control_points, curve.knots
    gaps = []
    for _ in range(5):
        middles = 0.5 * (np.unique(knots)[1:] + np.unique(knots)[:-1])
        points, knots = alg.refine_knots(points, 4, knots, middles)
        greville = np.array([knots[i + 1:i + 4].mean() for i in range(len(points))])
        gaps.append(np.abs(points - curve(greville)).max())
    assert all(b < a / 2 for a, b in zip(gaps, gaps[1:]))
    assert gaps[-1] < gaps[-2] / 3.5  # O(h²): the gap quarters as the spans halve


def test_refine_errors():
    curve = CURVES[1]
    args = (curve.control_points, curve.order, curve.knots)
    with pytest.raises(ValueError, match="domain"):
        alg.refine_knots(*args, [0.5, curve.domain[1] + 2])
    with pytest.raises(ValueError, match="past the order"):
        alg.refine_knots(*args, [0.5] * (curve.order + 1))
    with pytest.raises(ValueError, match="finite"):
        alg.refine_knots(*args, [0.5, np.inf])
    with pytest.raises(TypeError, match="numeric"):
        alg.refine_knots(*args, ["a"])
    points, knots = alg.refine_knots(*args, [])
    np.testing.assert_array_equal(points, curve.control_points)


# ---------------------------------------------------------------------- Bézier extraction


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_bezier_pieces_draw_the_curve(curve):
    breaks, pieces = alg.extract_bezier(curve.control_points, curve.order, curve.knots)
    spans = np.unique(curve.knots[curve.order - 1:len(curve.control_points) + 1])
    np.testing.assert_array_equal(breaks, spans)
    assert pieces.shape == (len(spans) - 1, curve.order, curve.control_points.shape[1])
    s = np.linspace(0, 1, 101)
    for q, piece in enumerate(pieces):
        lam = breaks[q] + s * (breaks[q + 1] - breaks[q])
        np.testing.assert_allclose(BezierCurve(piece)(s), curve(lam), atol=1e-12)
    # neighbouring pieces join: last point of one = first point of the next
    np.testing.assert_allclose(pieces[:-1, -1], pieces[1:, 0], atol=1e-13)


def test_bezier_pieces_equal_insertion_to_multiplicity_d_minus_1():
    curve = CURVES[2]
    breaks, pieces = alg.extract_bezier(curve.control_points, 4, curve.knots)
    inner = breaks[1:-1]
    extra = np.repeat(inner, [3 - alg.multiplicity(curve.knots, k) for k in inner])
    points, _ = alg.refine_knots(curve.control_points, 4, curve.knots, extra)
    joined = np.concatenate([pieces[0]] + [piece[1:] for piece in pieces[1:]])
    np.testing.assert_allclose(joined, points, atol=1e-13)


# ---------------------------------------------------------------- clamping and elevation


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_clamp(curve):
    points, knots = alg.clamp(curve.control_points, curve.order, curve.knots)
    lo, hi = curve.domain
    assert alg.multiplicity(knots, lo) == curve.order == alg.multiplicity(knots, hi)
    assert knots[0] == lo and knots[-1] == hi
    new = BSplineCurve(points, curve.order, knots)
    np.testing.assert_allclose(new(samples(curve)), curve(samples(curve)), atol=1e-13)
    np.testing.assert_allclose(points[0], curve(lo), atol=1e-13)


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_elevate_degree(curve):
    points, knots = alg.elevate_degree(curve.control_points, curve.order, curve.knots)
    new = BSplineCurve(points, curve.order + 1, knots)
    assert new.domain == curve.domain
    np.testing.assert_allclose(new(samples(curve)), curve(samples(curve)), atol=1e-12)
    # every distinct knot gains one multiplicity, so continuity is kept
    _, old_knots = alg.clamp(curve.control_points, curve.order, curve.knots)
    for value in np.unique(old_knots):
        assert alg.multiplicity(knots, value) == alg.multiplicity(old_knots, value) + 1
    # the elevated Bézier pieces are the elevated pieces of the original
    _, pieces = alg.extract_bezier(curve.control_points, curve.order, curve.knots)
    _, raised = alg.extract_bezier(points, curve.order + 1, knots)
    for piece, up in zip(pieces, raised):
        np.testing.assert_allclose(BezierCurve(piece).elevate().control_points, up, atol=1e-12)


def test_elevate_twice_from_linear():
    points = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
    once, knots = alg.elevate_degree(points, 2, [0, 0, 1, 2, 2])
    np.testing.assert_allclose(once, [[0, 0], [0.5, 0.5], [1, 1], [1.5, 0.5], [2, 0]])
    np.testing.assert_array_equal(knots, [0, 0, 0, 1, 1, 2, 2, 2])


# ------------------------------------------------------------------- property-based tests


@settings(max_examples=40, deadline=None)
@given(order=st.integers(2, 5), extra=st.integers(0, 5), seed=st.integers(0, 2**32 - 1),
       position=st.floats(0, 1), clamped=st.booleans())
def test_insertion_keeps_the_curve_property(order, extra, seed, position, clamped):
    rng = np.random.default_rng(seed)
    n_points = order + extra
    knots = random_knots(rng, n_points, order, clamped)
    curve = BSplineCurve(rng.standard_normal((n_points, 2)), order, knots)
    lo, hi = curve.domain
    knot = lo + position * (hi - lo)
    nearby = knots[np.abs(knots - knot) <= 1e-12 * (hi - lo)]  # snapped onto (see below)
    if max([alg.multiplicity(knots, k) for k in nearby] + [0]) >= order:
        with pytest.raises(ValueError, match="past the order"):
            alg.insert_knot(curve.control_points, order, knots, knot)
        return
    points, new_knots = alg.insert_knot(curve.control_points, order, knots, knot)
    lam = samples(curve, 301)
    np.testing.assert_allclose(BSplineCurve(points, order, new_knots)(lam), curve(lam),
                               atol=1e-12)
    # convex combinations: every new point lies in the box of the old ones
    assert np.all(points.min(axis=0) >= curve.control_points.min(axis=0) - 1e-12)
    assert np.all(points.max(axis=0) <= curve.control_points.max(axis=0) + 1e-12)


# --------------------------------------------------------------------- SymPy derivation


def test_derived_insertion_matches_boehm():
    knots = [0, 0, 0, 0, Fraction(1, 2), 2, 3, 3, 3, 3]
    u = Fraction(5, 4)
    result = alg.derive_knot_insertion(knots, 4, u)
    k = 4  # λ_4 = 1/2 <= u < λ_5 = 2
    expected = {i: sympy.Rational(u - knots[i]) / sympy.Rational(knots[i + 3] - knots[i])
                for i in range(k - 2, k + 1)}
    assert result["alpha"] == expected
    points = np.eye(6)[:, :3] + np.arange(6)[:, None]
    numeric, _ = alg.insert_knot(points, 4, [float(x) for x in knots], float(u))
    for q, expr in enumerate(result["new"]):
        coefficients = np.array([float(expr.coeff(p)) for p in result["old"]])
        np.testing.assert_allclose(coefficients @ points, numeric[q], atol=1e-15)


def test_derive_knot_insertion_refuses_outside():
    with pytest.raises(ValueError, match="domain"):
        alg.derive_knot_insertion([0, 0, 0, 1, 1, 1], 3, 2)


def test_a_knot_within_round_off_of_a_knot_is_that_knot():
    curve = CURVES[3]  # unclamped, domain starts at 0
    lo, hi = curve.domain
    points, knots = alg.insert_knot(curve.control_points, 4, curve.knots, lo + 1e-300)
    assert alg.multiplicity(knots, lo) == alg.multiplicity(curve.knots, lo) + 1
    lam = samples(curve)
    np.testing.assert_allclose(BSplineCurve(points, 4, knots)(lam), curve(lam), atol=1e-13)
    inner = float(curve.knots[5])
    points, knots = alg.refine_knots(curve.control_points, 4, curve.knots,
                                     [inner + 1e-14, inner - 1e-14])
    assert alg.multiplicity(knots, inner) == alg.multiplicity(curve.knots, inner) + 2


# ------------------------------------------------------- the methods of BSplineCurve


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_bspline_methods(curve):
    lo, hi = curve.domain
    lam = samples(curve)
    knot = lo + 0.3 * (hi - lo)
    inserted = curve.insert_knot(knot, times=2)
    assert isinstance(inserted, BSplineCurve) and inserted.order == curve.order
    np.testing.assert_allclose(inserted(lam), curve(lam), atol=1e-13)
    ref_points, ref_knots = scipy_insert(curve, knot, 2) if alg.multiplicity(
        curve.knots, knot) + 2 < curve.order else (None, None)
    if ref_points is not None:
        np.testing.assert_allclose(inserted.control_points, ref_points, atol=1e-13)
    refined = curve.refine(np.linspace(lo, hi, 7)[1:-1])
    np.testing.assert_allclose(refined(lam), curve(lam), atol=1e-13)
    pieces = curve.to_bezier()
    assert all(isinstance(piece, BezierCurve) for piece in pieces)
    assert len(pieces) == len(curve.breaks) - 1
    breaks = curve.breaks
    s = np.linspace(0, 1, 51)
    for q, piece in enumerate(pieces):
        np.testing.assert_allclose(piece(s), curve(breaks[q] + s * (breaks[q + 1] - breaks[q])),
                                   atol=1e-12)
    elevated = curve.elevate()
    assert elevated.order == curve.order + 1
    np.testing.assert_allclose(elevated(lam), curve(lam), atol=1e-12)
    np.testing.assert_allclose(elevated(lam, 1), curve(lam, 1), atol=1e-10)


def test_de_boor_ends_on_the_curve():
    curve = CURVES[2]
    np.testing.assert_allclose(alg.de_boor(curve, 0.7)[-1][0], curve(0.7), atol=1e-14)


def test_bspline_method_errors():
    curve = CURVES[2]
    with pytest.raises(ValueError, match="domain"):
        curve.insert_knot(curve.domain[1] + 1)
    with pytest.raises(ValueError, match="past the order"):
        curve.insert_knot(curve.domain[0])
    with pytest.raises(ValueError, match="past the order"):
        curve.refine([1.1] * 5)
