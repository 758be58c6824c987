"""Beyond the chapter, on the Hermite form of 7.3.2: uneven knots, α-Catmull-Rom and TCB.

Oracles: SciPy's ``CubicHermiteSpline`` on uneven knots (and SciPy's own test case for
it); the chapter's unit-knot spline and Catmull-Rom for knots 0, 1, ..., n, α = 0 and
t = c = b = 0; the Barry-Goldman pyramid, written here from Yuksel et al. (2011), for
centripetal and chordal segments; Kochanek and Bartels' (1984) tangent formulas.
"""

import numpy as np
import pytest
from scipy.interpolate import CubicHermiteSpline

from course.hermite import (
    HermiteSpline,
    cardinal_tangents,
    catmull_rom,
    catmull_rom_knots,
    kochanek_bartels,
)

RNG = np.random.default_rng(11)
POINTS = RNG.uniform(-2, 2, (6, 2))
LAM = np.linspace(0, 1, 101)


def test_uneven_hermite_matches_scipy():
    knots = [0.0, 0.3, 1.5, 1.7, 3.0, 4.25]
    tangents = RNG.normal(size=(6, 2))
    ours = HermiteSpline(POINTS, tangents, knots=knots)
    ref = CubicHermiteSpline(knots, POINTS, tangents)
    lam = np.linspace(0, 4.25, 501)
    scale = np.abs(POINTS).max() + np.abs(tangents).max() * 1.3
    for nu in range(4):
        np.testing.assert_allclose(ours(lam, nu), ref(lam, nu), atol=1e-13 * scale * 10 ** nu)


def test_unit_knots_are_the_chapters_spline():
    tangents = RNG.normal(size=(6, 2))
    chapter = HermiteSpline(POINTS, tangents)
    even = HermiteSpline(POINTS, tangents, knots=np.arange(6.0))
    # h = 1 on every segment: the scaling multiplies and divides by 1.0, exactly.
    np.testing.assert_array_equal(even.coefficients, chapter.coefficients)
    np.testing.assert_array_equal(chapter.knots, np.arange(6.0))
    assert chapter.domain == (0.0, 5.0) and chapter.incoming is chapter.tangents


def test_scipys_own_uneven_case():
    # scipy/scipy, scipy/interpolate/tests/test_polyint.py, test_CubicHermiteSpline_correctness:
    # x = [0, 2, 7], y = [-1, 2, 3], dydx = [0, 3, 7], checked at the knots to rtol 1e-15.
    # As a plane curve: (y(x), 0) with tangents (dydx, 0).
    x, y, dydx = [0, 2, 7], [-1, 2, 3], [0, 3, 7]
    spline = HermiteSpline(np.column_stack([y, np.zeros(3)]),
                           np.column_stack([dydx, np.zeros(3)]), knots=x)
    np.testing.assert_allclose(spline(np.array(x, float))[:, 0], y, rtol=1e-15)
    np.testing.assert_allclose(spline(np.array(x, float), 1)[:, 0], dydx, rtol=1e-15)
    ref = CubicHermiteSpline(x, y, dydx)
    lam = np.linspace(0, 7, 71)
    for nu in range(4):
        # Values of size 10 and spans of length 2 and 5: 1e-13 leaves round-off room.
        np.testing.assert_allclose(spline(lam, nu)[:, 0], ref(lam, nu), atol=1e-13)


def test_alpha_zero_is_the_chapters_catmull_rom():
    ours, chapter = catmull_rom(POINTS, 0.0), catmull_rom(POINTS)
    np.testing.assert_array_equal(ours.coefficients, chapter.coefficients)
    np.testing.assert_array_equal(
        chapter.coefficients, HermiteSpline(POINTS, cardinal_tangents(POINTS)).coefficients)


@pytest.mark.parametrize("alpha", [0.5, 1.0])
def test_centripetal_and_chordal_are_hermite_splines_on_their_knots(alpha):
    spline = catmull_rom(POINTS, alpha)
    assert isinstance(spline, HermiteSpline)
    np.testing.assert_array_equal(spline.knots, catmull_rom_knots(POINTS, alpha))
    np.testing.assert_allclose(spline(spline.knots), POINTS, atol=1e-13)
    steps = np.linalg.norm(np.diff(POINTS, axis=0), axis=1) ** alpha
    np.testing.assert_allclose(np.diff(spline.knots), steps, rtol=1e-14)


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
    spline = kochanek_bartels(POINTS)
    assert isinstance(spline, HermiteSpline)
    np.testing.assert_array_equal(spline.coefficients, catmull_rom(POINTS).coefficients)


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
    assert isinstance(spline, HermiteSpline)
    np.testing.assert_allclose(spline.tangents[k], out, atol=1e-15)
    np.testing.assert_allclose(spline.incoming[k], into, atol=1e-15)
    zero = kochanek_bartels(POINTS, tension=1.0)
    np.testing.assert_allclose(zero(np.arange(6.0), 1), 0.0, atol=1e-15)


@pytest.mark.parametrize("make, error, words", [
    (lambda: HermiteSpline(POINTS, POINTS, knots=[0, 1, 1, 2, 3, 4]), ValueError,
     "knots must be strictly increasing"),
    (lambda: HermiteSpline(POINTS, POINTS, knots=[0, 1, 2]), ValueError,
     r"knots must hold one parameter λ_k per point, shape \(6,\)"),
    (lambda: HermiteSpline(POINTS, POINTS, knots=[0, 1, 2, 3, 4, np.nan]), ValueError,
     "knots"),
    (lambda: HermiteSpline(POINTS, POINTS, knots="uneven"), TypeError, "knots"),
    (lambda: HermiteSpline(POINTS, POINTS[:3]), ValueError, "tangents must have the same shape"),
    (lambda: HermiteSpline(POINTS, POINTS, incoming=POINTS[:3]), ValueError,
     "incoming must have the same shape"),
    (lambda: catmull_rom(POINTS, 2.0), ValueError, r"alpha must lie in \[0, 1\]"),
    (lambda: catmull_rom(POINTS, "half"), TypeError, "alpha must be a real number"),
    (lambda: catmull_rom(POINTS, True), TypeError, "alpha must be a real number"),
    (lambda: catmull_rom([[0, 0], [0, 0], [1, 1]], 0.5), ValueError, "P_0 and P_1 coincide"),
    (lambda: kochanek_bartels(POINTS, tension=2), ValueError, r"tension must lie in \[-1, 1\]"),
    (lambda: kochanek_bartels(POINTS, continuity=np.nan), ValueError, "continuity must lie"),
    (lambda: kochanek_bartels(POINTS, bias="left"), TypeError, "bias must be a real number"),
])
def test_bad_input_names_the_argument_and_the_rule(make, error, words):
    with pytest.raises(error, match=words):
        make()
