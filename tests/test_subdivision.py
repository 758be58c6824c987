"""Tests of course.subdivision: Chaikin, Lane-Riesenfeld and their limit B-splines.

Oracles: the uniform B-spline of the matching degree (course.bspline, independent of the
subdivision code): one refinement describes the same curve on knots half as far apart,
and the refined polygons converge to it at the rate 4^-k of corner cutting; a hand
computation of one Chaikin step. The closed limit is ``BSplineCurve(..., periodic=True)``,
tested in tests/test_bspline_periodic.py.
"""

import numpy as np
import pytest

from course.subdivision import chaikin, lane_riesenfeld, limit_bspline

POINTS = np.random.default_rng(3).normal(size=(7, 2))


def same_curve(a, b, samples=401):
    """Max distance between two curves, each run over its domain at the same rate."""
    u = np.linspace(0, 1, samples)
    (p, q), (r, s) = a.domain, b.domain
    return float(np.linalg.norm(a(p + (q - p) * u) - b(r + (s - r) * u), axis=1).max())


def test_one_chaikin_step_by_hand():
    got = chaikin([[0, 0], [4, 0], [4, 4], [0, 4]], 1, closed=True)
    expected = [[1, 0], [3, 0], [4, 1], [4, 3], [3, 4], [1, 4], [0, 3], [0, 1]]
    np.testing.assert_array_equal(got, expected)


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("degree", [1, 2, 3, 4])
def test_refinement_describes_the_same_uniform_bspline(degree, closed):
    limit = limit_bspline(POINTS, degree, closed)
    for steps in (1, 3):
        refined = lane_riesenfeld(POINTS, degree, steps, closed)
        # Knot insertion is exact: only round-off of the averaging differs.
        assert same_curve(limit_bspline(refined, degree, closed), limit) <= 1e-12


@pytest.mark.parametrize("closed", [False, True])
def test_chaikin_converges_to_the_uniform_quadratic_bspline(closed):
    gaps = []
    for steps in range(1, 7):
        polygon = chaikin(POINTS, steps, closed)
        # The refined polygon's own B-spline is the limit (tested above); each vertex Q_i
        # sits over the curve point at its Greville abscissa (t_{i+1} + t_{i+2}) / 2.
        curve = limit_bspline(polygon, 2, closed)
        knots = np.asarray(curve.knots)
        greville = 0.5 * (knots[1:-2] + knots[2:-1])[:len(curve.control_points)]
        lo, hi = curve.domain
        inside = (greville >= lo) & (greville <= hi)
        gap = np.linalg.norm(curve.control_points[inside] - curve(greville[inside]), axis=1)
        gaps.append(gap.max())
    ratios = np.array(gaps[:-1]) / np.array(gaps[1:])
    # Q_i - C(g_i) = (Q_{i-1} - 2 Q_i + Q_{i+1}) / 8 for the uniform quadratic, and each
    # step divides second differences by 4: the distance falls by 4 per step.
    np.testing.assert_allclose(ratios, 4.0, rtol=0.15)


def test_open_polygon_sizes():
    assert len(chaikin(POINTS, 1)) == 2 * (len(POINTS) - 1)
    assert len(lane_riesenfeld(POINTS, 3, 1)) == 2 * len(POINTS) - 3
    assert len(chaikin(POINTS, 2, closed=True)) == 4 * len(POINTS)
    assert np.array_equal(chaikin(POINTS, 0), POINTS)


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="at least 3 points"):
        lane_riesenfeld([[0, 0], [1, 1]], 2, 1)
    with pytest.raises(ValueError, match="degree must be at least 1"):
        lane_riesenfeld(POINTS, 0, 1)
    with pytest.raises(ValueError, match="steps must be at least 0"):
        chaikin(POINTS, -1)
    with pytest.raises(TypeError, match="closed must be True or False"):
        chaikin(POINTS, 1, closed="yes")
    with pytest.raises(ValueError, match="at least three control points"):
        limit_bspline([[0, 0], [1, 1]], 2, closed=True)


def test_lists_and_arrays_are_the_same_input():
    np.testing.assert_array_equal(chaikin(POINTS.tolist(), 2), chaikin(POINTS, 2))
