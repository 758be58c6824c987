"""Tests of course.splines_more.

Oracles: SciPy's ``CubicHermiteSpline`` on uneven knots; the chapter's Catmull-Rom
(course.hermite.catmull_rom) for α = 0 and t = c = b = 0; the Barry-Goldman pyramid,
written here from Yuksel et al. (2011), for centripetal and chordal segments; the
classical Catmull-Rom matrix for the Bézier conversion; Goldapp's error measured by
SciPy's bounded minimiser; SciPy's ``BSpline(extrapolate=True)`` and the ``bezier``
package outside the domain.
"""

import bezier
import numpy as np
import pytest
from scipy.interpolate import BSpline, CubicHermiteSpline
from scipy.optimize import minimize_scalar

from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.hermite import HermiteSpline
from course.hermite import catmull_rom as chapter_catmull_rom
from course.nurbs import circle
from course.splines_more import (
    arc_cubic,
    arc_cubic_error,
    bezier_to_catmull_rom,
    catmull_rom,
    catmull_rom_knots,
    catmull_rom_to_bezier,
    extrapolate,
    hermite_spline,
    kochanek_bartels,
)

RNG = np.random.default_rng(11)
POINTS = RNG.uniform(-2, 2, (6, 2))
LAM = np.linspace(0, 1, 101)


def test_uneven_hermite_matches_scipy():
    knots = [0.0, 0.3, 1.5, 1.7, 3.0, 4.25]
    tangents = RNG.normal(size=(6, 2))
    ours = hermite_spline(POINTS, tangents, knots)
    ref = CubicHermiteSpline(knots, POINTS, tangents)
    lam = np.linspace(0, 4.25, 501)
    scale = np.abs(POINTS).max() + np.abs(tangents).max() * 1.3
    for nu in range(4):
        np.testing.assert_allclose(ours(lam, nu), ref(lam, nu), atol=1e-13 * scale * 10 ** nu)


def test_hermite_spline_without_knots_is_the_chapters():
    tangents = RNG.normal(size=(6, 2))
    s = hermite_spline(POINTS, tangents)
    assert isinstance(s, HermiteSpline)
    even = hermite_spline(POINTS, tangents, np.arange(6.0))
    np.testing.assert_allclose(even.coefficients, s.coefficients, atol=1e-15)


def test_alpha_zero_is_the_chapters_catmull_rom():
    ours, chapter = catmull_rom(POINTS, 0.0), chapter_catmull_rom(POINTS)
    np.testing.assert_array_equal(ours.coefficients, chapter.coefficients)


def barry_goldman(p, t, lam):
    """The Barry-Goldman pyramid for the segment between p[1] and p[2] (Yuksel et al.)."""
    def lerp(a, b, ta, tb):
        w = ((tb - lam) / (tb - ta))[:, None]
        return w * a + (1 - w) * b
    a1 = lerp(p[0], p[1], t[0], t[1])
    a2 = lerp(p[1], p[2], t[1], t[2])
    a3 = lerp(p[2], p[3], t[2], t[3])
    b1 = lerp(a1, a2, t[0], t[2])
    b2 = lerp(a2, a3, t[1], t[3])
    return lerp(b1, b2, t[1], t[2])


@pytest.mark.parametrize("alpha", [0.0, 0.5, 1.0])
def test_interior_segments_are_the_barry_goldman_pyramid(alpha):
    spline = catmull_rom(POINTS, alpha)
    knots = catmull_rom_knots(POINTS, alpha)
    for k in range(1, len(POINTS) - 2):
        lam = knots[k] + (knots[k + 1] - knots[k]) * LAM
        expected = barry_goldman(POINTS[k - 1:k + 3], knots[k - 1:k + 3], lam)
        np.testing.assert_allclose(spline(lam), expected, atol=1e-12)


def test_centripetal_avoids_the_cusp_that_uniform_makes():
    # Yuksel et al.'s figure: a close pair of points between far ones.
    points = np.array([[0, 0], [1, 1], [1.1, 1], [2.1, 0]])
    def min_speed(curve):
        lo, hi = catmull_rom_knots(points, curve)[1:3]
        lam = np.linspace(lo, hi, 2001)
        return np.linalg.norm(catmull_rom(points, curve)(lam, 1), axis=1).min()
    def loops(alpha):
        spline = catmull_rom(points, alpha)
        lo, hi = catmull_rom_knots(points, alpha)[1:3]
        x = spline(np.linspace(lo, hi, 2001))[:, 0]
        return bool(np.any(np.diff(x) < 0))  # the middle segment turns back in x
    assert loops(0.0)
    assert not loops(0.5)
    assert min_speed(0.5) > 0


def test_tcb_with_zero_parameters_is_catmull_rom():
    np.testing.assert_array_equal(kochanek_bartels(POINTS).coefficients,
                                  chapter_catmull_rom(POINTS).coefficients)


def test_tcb_tangents_follow_kochanek_and_bartels():
    t, c, b = 0.3, -0.5, 0.4
    spline = kochanek_bartels(POINTS, t, c, b)
    k = 2
    before, after = POINTS[k] - POINTS[k - 1], POINTS[k + 1] - POINTS[k]
    out = (1 - t) * (1 + b) * (1 - c) / 2 * before + (1 - t) * (1 - b) * (1 + c) / 2 * after
    into = (1 - t) * (1 + b) * (1 + c) / 2 * before + (1 - t) * (1 - b) * (1 - c) / 2 * after
    np.testing.assert_allclose(spline(float(k), 1), out, atol=1e-12)       # right of k
    np.testing.assert_allclose(spline(k - 1e-12, 1), into, atol=1e-9)      # left of k
    np.testing.assert_allclose(spline(np.arange(6.0)), POINTS, atol=1e-12)
    zero = kochanek_bartels(POINTS, tension=1.0)
    np.testing.assert_allclose(zero(np.arange(6.0), 1), 0.0, atol=1e-15)


def test_catmull_rom_to_bezier_is_the_same_curve():
    pieces = catmull_rom_to_bezier(POINTS)
    spline = chapter_catmull_rom(POINTS)
    matrix = 0.5 * np.array([[0, 2, 0, 0], [-1, 0, 1, 0], [2, -5, 4, -1], [-1, 3, -3, 1]])
    powers = LAM[:, None] ** np.arange(4)
    for k, control in enumerate(pieces):
        np.testing.assert_allclose(BezierCurve(control)(LAM), spline(k + LAM), atol=1e-12)
        if 0 < k < len(POINTS) - 2:  # the classical matrix form, interior segments
            np.testing.assert_allclose(BezierCurve(control)(LAM),
                                       powers @ matrix @ POINTS[k - 1:k + 3], atol=1e-12)


def test_bezier_to_catmull_rom_round_trip():
    control = RNG.normal(size=(4, 3))
    cr = bezier_to_catmull_rom(control)
    matrix = 0.5 * np.array([[0, 2, 0, 0], [-1, 0, 1, 0], [2, -5, 4, -1], [-1, 3, -3, 1]])
    powers = LAM[:, None] ** np.arange(4)
    np.testing.assert_allclose(powers @ matrix @ cr, BezierCurve(control)(LAM), atol=1e-12)


@pytest.mark.parametrize("angle", [0.3, 1.0, np.pi / 3, np.pi / 2, 2.0, np.pi])
def test_arc_cubic_error_is_goldapps_bound(angle):
    curve = arc_cubic([1.0, -1.0], 2.0, 0.2, 0.2 + angle, tol=1.0)
    assert isinstance(curve, BezierCurve)

    def radius(u):
        return np.linalg.norm(curve(u) - [1.0, -1.0]) / 2.0

    worst = minimize_scalar(lambda u: -radius(u), bounds=(0, 0.5), method="bounded",
                            options={"xatol": 1e-12})
    measured = -worst.fun - 1
    bound = arc_cubic_error(angle)
    # |B(u)| - 1 loses the leading digits: a few units of round-off of 1 (2.2e-16).
    assert measured <= bound + 1e-15
    # Goldapp's value is the leading term; it is tight to (θ/4)² relatively.
    assert measured >= bound * (1 - (angle / 4) ** 2)
    u = np.linspace(0, 1, 2001)
    assert np.linalg.norm(curve(u) - [1.0, -1.0], axis=1).min() >= 2.0 - 1e-12


def test_arc_cubic_with_tol_uses_the_fewest_pieces():
    full = arc_cubic([0.0, 0.0], 1.0, 0.0, 2 * np.pi, tol=1e-6)
    pieces = len(full.breaks) - 1
    assert arc_cubic_error(2 * np.pi / pieces) <= 1e-6 < arc_cubic_error(2 * np.pi / (pieces - 1))
    lam = np.linspace(*full.domain, 20001)
    assert np.abs(np.linalg.norm(full(lam), axis=1) - 1).max() <= 1e-6


def test_extrapolate_matches_scipy_and_bezier():
    control = np.array([[0, 0], [1, 2], [3, 2], [4, 0.0]])
    outside = np.array([-0.5, -0.1, 1.2, 2.0])
    ref = bezier.Curve(control.T, degree=3).evaluate_multi(outside).T
    np.testing.assert_allclose(extrapolate(BezierCurve(control), outside), ref, atol=1e-12)
    spline = BSplineCurve(RNG.normal(size=(7, 2)), order=4)
    sp = BSpline(spline.knots, spline.control_points, 3, extrapolate=True)
    for nu in range(3):
        np.testing.assert_allclose(extrapolate(spline, outside, nu), sp(outside, nu), atol=1e-10)
    np.testing.assert_allclose(extrapolate(spline, 0.5), spline(0.5), atol=1e-15)
    # The default still refuses.
    with pytest.raises(ValueError, match="domain"):
        spline(outside)


def test_extrapolate_a_circle_stays_rational():
    ring = circle([0.0, 0.0], 1.0)
    assert extrapolate(ring, [1.01]).shape == (1, 2)


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="strictly increasing"):
        hermite_spline(POINTS, POINTS, [0, 1, 1, 2, 3, 4])
    with pytest.raises(ValueError, match="one parameter per point"):
        hermite_spline(POINTS, POINTS, [0, 1, 2])
    with pytest.raises(ValueError, match="same shape"):
        hermite_spline(POINTS, POINTS[:3])
    with pytest.raises(ValueError, match="alpha must lie in"):
        catmull_rom(POINTS, 2.0)
    with pytest.raises(TypeError, match="alpha must be a real"):
        catmull_rom(POINTS, "half")
    with pytest.raises(ValueError, match="coincide"):
        catmull_rom([[0, 0], [0, 0], [1, 1]], 0.5)
    with pytest.raises(ValueError, match="tension must lie"):
        kochanek_bartels(POINTS, tension=2)
    with pytest.raises(ValueError, match="4 points"):
        bezier_to_catmull_rom(POINTS)
    with pytest.raises(ValueError, match="radius must be positive"):
        arc_cubic([0, 0], -1, 0, 1)
    with pytest.raises(ValueError, match="full turn"):
        arc_cubic([0, 0], 1, 0, 7)
    with pytest.raises(ValueError, match="angle must lie"):
        arc_cubic_error(4.0)
    with pytest.raises(ValueError, match="finite"):
        extrapolate(BezierCurve([[0, 0], [1, 1]]), [np.nan])
    with pytest.raises(TypeError, match="course curve"):
        extrapolate([[0, 0]], 0.5)
