"""Tests of course.splines_more: Catmull-Rom <-> Bézier and arcs by cubics.

Oracles: the chapter's Catmull-Rom (course.hermite.catmull_rom) and the classical
Catmull-Rom matrix for the Bézier conversion; Goldapp's error measured by SciPy's bounded
minimiser. The uneven Hermite, α-Catmull-Rom and TCB splines are tested in
tests/test_hermite_knots.py, evaluation outside the domain in tests/test_curve.py.
"""

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from course.bezier import BezierCurve
from course.hermite import catmull_rom as chapter_catmull_rom
from course.splines_more import (
    arc_cubic,
    arc_cubic_error,
    bezier_to_catmull_rom,
    catmull_rom_to_bezier,
)

RNG = np.random.default_rng(11)
POINTS = RNG.uniform(-2, 2, (6, 2))
LAM = np.linspace(0, 1, 101)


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


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="4 points"):
        bezier_to_catmull_rom(POINTS)
    with pytest.raises(ValueError, match="radius must be positive"):
        arc_cubic([0, 0], -1, 0, 1)
    with pytest.raises(ValueError, match="full turn"):
        arc_cubic([0, 0], 1, 0, 7)
    with pytest.raises(ValueError, match="angle must lie"):
        arc_cubic_error(4.0)


def test_the_moved_names_have_their_homes_only():
    import course.splines_more as module

    for name in ("hermite_spline", "catmull_rom", "catmull_rom_knots", "kochanek_bartels",
                 "extrapolate"):
        assert not hasattr(module, name), f"{name} lives with the curve classes now"
