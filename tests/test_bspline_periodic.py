"""Closed (periodic) B-splines: ``BSplineCurve(points, order, periodic=True)``.

Oracles: SciPy's ``BSpline`` on the same wrapped coefficients and periodic knots (and its
``extrapolate="periodic"``, as in SciPy's own ``test_periodic_extrap``); SciPy's
``make_interp_spline(..., bc_type="periodic")``, whose coefficients repeat the same way;
the seam checked through the derivatives; the derivative rule of eq. 7.17 applied to the
wrapped points.
"""

import numpy as np
import pytest
from scipy.interpolate import BSpline, make_interp_spline

from course.bspline import BSplineCurve

POINTS = np.random.default_rng(3).normal(size=(7, 2))
BREAKS = np.array([0.0, 0.4, 1.5, 2.0, 3.25, 4.0, 5.5, 6.0])  # n+2 = 8 for 7 points


def scipy_reference(order, breaks=None):
    """SciPy's BSpline on the wrapped points and the periodically continued knots."""
    d, extra = order, order - 1
    breaks = np.arange(len(POINTS) + 1.0) if breaks is None else breaks
    period = breaks[-1] - breaks[0]
    knots = np.concatenate([breaks[-1 - extra:-1] - period, breaks, breaks[1:extra + 1] + period])
    wrapped = np.concatenate([POINTS, POINTS[:extra]])
    return BSpline(knots, wrapped, d - 1, extrapolate="periodic")


@pytest.mark.parametrize("order", [2, 3, 4, 5])
@pytest.mark.parametrize("breaks", [None, BREAKS], ids=["uniform", "uneven"])
def test_the_closed_curve_is_scipys_on_the_wrapped_points(order, breaks):
    curve = BSplineCurve(POINTS, order=order, periodic=True,
                         knots=None if breaks is None else breaks)
    reference = scipy_reference(order, breaks)
    lam = np.linspace(*curve.domain, 301)
    scale = np.abs(POINTS).max()
    for nu in range(order):
        # The (d-1)-th derivative jumps at the seam: at the domain's end we take the last
        # span's value (the last span is closed) and SciPy wraps round to the first span.
        at = lam[:-1] if nu == order - 1 else lam
        # Spans of width >= 0.4: each derivative may grow round-off by 1/0.4 at most d times.
        np.testing.assert_allclose(curve(at, nu), reference(at, nu),
                                   atol=1e-13 * scale * 4 ** nu)


@pytest.mark.parametrize("order", [2, 3, 4, 5])
def test_the_seam_is_as_smooth_as_every_simple_knot(order):
    curve = BSplineCurve(POINTS, order=order, periodic=True)
    lo, hi = curve.domain
    assert (lo, hi) == (0.0, float(len(POINTS)))  # one span per control point
    scale = np.abs(POINTS).max()
    for nu in range(order - 1):  # C^{d-2}
        np.testing.assert_allclose(curve(lo, nu), curve(hi, nu), atol=1e-12 * scale * 4 ** nu)
    if order >= 2:  # and no smoother: the (d-1)-th derivative jumps there, as at any knot
        jump_seam = np.abs(curve(lo, order - 1) - curve(hi, order - 1)).max()
        jump_inner = np.abs(curve(3.0, order - 1) - curve(3.0 - 1e-12, order - 1)).max()
        assert jump_seam > 1e-6 and jump_inner > 1e-6


def test_breaks_domain_and_derivative_answer_for_the_closed_curve():
    curve = BSplineCurve(POINTS, order=4, periodic=True, knots=BREAKS)
    np.testing.assert_array_equal(curve.breaks, BREAKS)
    assert curve.domain == (0.0, 6.0) and curve.periodic
    first = curve.derivative()
    assert isinstance(first, BSplineCurve) and first.periodic and first.order == 3
    assert first.domain == curve.domain
    np.testing.assert_array_equal(first.breaks, BREAKS)
    lam = np.linspace(0.0, 6.0, 97)
    np.testing.assert_allclose(first(lam), curve(lam, 1), atol=1e-12)
    # The derivative is closed too: its own seam matches.
    np.testing.assert_allclose(first(0.0, 1), first(6.0, 1), atol=1e-11)
    np.testing.assert_allclose(curve.derivative(2)(lam), curve(lam, 2), atol=1e-11)


def test_scipys_periodic_interpolant_is_a_closed_bspline():
    # make_interp_spline(bc_type="periodic") returns a spline whose last k coefficients
    # repeat its first k on knots that repeat with the period: exactly our construction.
    closed = np.vstack([POINTS, POINTS[:1]])
    x = BREAKS
    spl = make_interp_spline(x, closed, k=3, bc_type="periodic")
    distinct = spl.c[:len(POINTS)]
    np.testing.assert_allclose(spl.c[len(POINTS):len(POINTS) + 3], distinct[:3], atol=1e-12)
    curve = BSplineCurve(distinct, order=4, periodic=True, knots=x)
    np.testing.assert_allclose(curve(x), closed, atol=1e-12)
    lam = np.linspace(x[0], x[-1], 201)
    np.testing.assert_allclose(curve(lam), spl(lam), atol=1e-12)


def test_control_points_pair_with_the_knots():
    curve = BSplineCurve(POINTS, order=4, periodic=True)
    np.testing.assert_array_equal(curve.control_points, np.vstack([POINTS, POINTS[:3]]))
    assert len(curve.knots) == len(curve.control_points) + curve.order
    basis = curve.basis(np.linspace(*curve.domain, 23))
    np.testing.assert_allclose(basis.sum(axis=1), 1.0, atol=1e-14)
    # Every span sees d points, P_0 among them on the first span and the last three.
    assert curve.segments_affected_by(0) == [3, 7, 8, 9]


def test_past_the_domain_a_closed_curve_goes_round_again():
    curve = BSplineCurve(POINTS, order=4, periodic=True, knots=BREAKS)
    lam = np.array([-7.5, -0.25, 6.0, 6.75, 19.1])
    reference = scipy_reference(4, BREAKS)
    np.testing.assert_allclose(curve(lam, extrapolate=True), reference(lam), atol=1e-12)
    np.testing.assert_allclose(curve(lam, 1, extrapolate=True), reference(lam, 1), atol=1e-11)
    with pytest.raises(ValueError, match="domain"):
        curve(lam)


def test_the_open_default_is_unchanged():
    open_curve = BSplineCurve(POINTS)
    assert not open_curve.periodic
    np.testing.assert_array_equal(open_curve.knots, BSplineCurve(POINTS, 4, "open-uniform").knots)


@pytest.mark.parametrize("make, error, words", [
    (lambda: BSplineCurve(POINTS[:2], periodic=True), ValueError, "at least three"),
    (lambda: BSplineCurve(POINTS[:3], order=5, periodic=True), ValueError, "d - 1 = 4"),
    (lambda: BSplineCurve(POINTS, periodic=True, knots="open-uniform"), ValueError,
     'must be "uniform" or its n\\+2 breaks'),
    (lambda: BSplineCurve(POINTS, periodic=True, knots=BREAKS[:-1]), ValueError,
     "n\\+2 = 8 strictly increasing"),
    (lambda: BSplineCurve(POINTS, periodic=True, knots=[0, 1, 1, 2, 3, 4, 5, 6]), ValueError,
     "strictly increasing"),
    (lambda: BSplineCurve(POINTS, periodic="yes"), TypeError, "periodic must be True or False"),
    (lambda: BSplineCurve(POINTS, order=1, periodic=True), ValueError, "order"),
])
def test_bad_input_names_the_argument_and_the_rule(make, error, words):
    with pytest.raises(error, match=words):
        make()


def test_lists_and_arrays_are_the_same_input_for_a_closed_curve():
    by_array = BSplineCurve(POINTS, order=3, periodic=True, knots=BREAKS)
    for kind in (list, tuple):
        other = BSplineCurve(kind(map(kind, POINTS.tolist())), order=3, periodic=True,
                             knots=kind(BREAKS.tolist()))
        np.testing.assert_array_equal(other.knots, by_array.knots)
        np.testing.assert_array_equal(other.control_points, by_array.control_points)


def test_the_interrogation_tools_take_a_closed_curve():
    from course.interrogation import bounding_box

    curve = BSplineCurve(POINTS, order=4, periodic=True)
    lower, upper = bounding_box(curve)
    samples = curve(np.linspace(*curve.domain, 20001))
    # The box is tight: the dense samples touch it to within the sampling step's effect.
    np.testing.assert_allclose(lower, samples.min(axis=0), atol=1e-6)
    np.testing.assert_allclose(upper, samples.max(axis=0), atol=1e-6)
