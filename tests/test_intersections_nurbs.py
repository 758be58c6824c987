"""Intersections of NURBS curves (course.nurbs) against closed forms and fine grids.

Oracles: the exact NURBS circle and ellipse against lines and circles (crossings in closed
form), sign changes of fine polylines for random rational curves, the subdivision route
against the algebraic one, and brute-force sampling for a rational loop.
"""

import numpy as np
import pytest

from course import _resultant
from course import intersections as module
from course.bezier import BezierCurve
from course.continuity import join_continuity
from course.curve import PiecewiseCurve
from course.geometry import closest_point
from course.intersections import intersections, rational_bezier_pieces, self_intersections
from course.nurbs import NURBSCurve, RationalBezierCurve, circle, ellipse
from tests.geometry_curves import polyline_crossings


def _line(start, stop):
    start = np.asarray(start, dtype=float)
    return PiecewiseCurve([0, 1], [[start, np.asarray(stop, dtype=float) - start]])


def _points(curve, lams):
    return curve(np.asarray(lams, dtype=float))


@pytest.mark.parametrize("height", [-2.5, -1.0, 0.0, 0.7, 2.9])
def test_a_circle_and_a_horizontal_line(height):
    centre, radius = np.array([1.0, -0.5]), 3.0
    round_ = circle(centre, radius)
    line = _line([-5, centre[1] + height], [6, centre[1] + height])
    hits = intersections(round_, line)
    half = np.sqrt(radius**2 - height**2)
    expected = np.array([[centre[0] - half, centre[1] + height],
                         [centre[0] + half, centre[1] + height]])
    found = _points(round_, hits[:, 0])
    np.testing.assert_allclose(_points(line, hits[:, 1]), found, atol=1e-12)
    if height == 0.0:  # through the point where the circle closes: λ = 0 and λ = 1
        assert sorted(hits[:, 0])[0] == 0.0 and sorted(hits[:, 0])[-1] == 1.0
        found = np.unique(found.round(9), axis=0)
    np.testing.assert_allclose(found[np.argsort(found[:, 0])], expected, atol=1e-9)
    assert len(found) == 2


def test_a_line_that_misses_the_circle_and_one_that_touches_it():
    round_ = circle([0.0, 0.0], 1.0)
    assert intersections(round_, _line([-2, 1.5], [2, 1.5])).shape == (0, 2)
    touch = intersections(round_, _line([-2, 1.0], [2, 1.0]))
    assert touch.shape == (1, 2)
    # Second-order contact of quadratic rational spans: determined only to about
    # √(2 3² ε) times the size (4.7 here; see test_intersections_touches._spread).
    bound = 4 * np.sqrt(2 * 9 * np.finfo(float).eps) * 4.7
    np.testing.assert_allclose(_points(round_, touch[:, 0]), [[0.0, 1.0]], atol=bound)


@pytest.mark.parametrize("distance", [0.5, 1.0, 2.0, 3.9])
def test_two_circles(distance):
    r1, r2 = 2.5, 1.7
    first, second = circle([0.0, 0.0], r1), circle([distance, 0.0], r2)
    hits = intersections(first, second)
    x = (distance**2 + r1**2 - r2**2) / (2 * distance)
    if r1**2 < x**2:
        assert hits.shape == (0, 2)
        return
    y = np.sqrt(r1**2 - x**2)
    found = _points(first, hits[:, 0])
    np.testing.assert_allclose(found[np.argsort(found[:, 1])], [[x, -y], [x, y]], atol=1e-12)
    np.testing.assert_allclose(_points(second, hits[:, 1]), found, atol=1e-12)


def test_an_ellipse_and_a_circle_meet_in_four_points():
    a, b, r = 3.0, 1.0, 2.0
    hits = intersections(ellipse([0.0, 0.0], a, b), circle([0.0, 0.0], r))
    assert hits.shape == (4, 2)
    x = np.sqrt(a**2 * (r**2 - b**2) / (a**2 - b**2))
    found = _points(ellipse([0.0, 0.0], a, b), hits[:, 0])
    np.testing.assert_allclose(np.abs(found), [[x, np.sqrt(r**2 - x**2)]] * 4, atol=1e-12)


def test_circles_in_3d():
    first = circle([0.0, 0.0, 1.0], 2.0)  # in the plane z = 1
    line = _line([-3.0, 1.0, 1.0], [3.0, 1.0, 1.0])
    hits = intersections(first, line)
    found = _points(first, hits[:, 0])
    np.testing.assert_allclose(np.sort(found[:, 0]), [-np.sqrt(3), np.sqrt(3)], atol=1e-12)
    above = _line([-3.0, 1.0, 1.1], [3.0, 1.0, 1.1])
    assert intersections(first, above).shape == (0, 2)


@pytest.mark.parametrize("seed", range(5))
def test_random_rational_curves_match_polyline_sign_changes(seed, monkeypatch):
    rng = np.random.default_rng(seed)
    a = NURBSCurve(rng.uniform(0, 4, (6, 2)), rng.uniform(0.3, 3.0, 6), order=4)
    b = NURBSCurve(rng.uniform(0, 4, (5, 2)), rng.uniform(0.3, 3.0, 5), order=3)
    ours = intersections(a, b)
    assert len(ours) == len(polyline_crossings(a, b, 3000))
    for lam_a, lam_b in ours:
        assert np.linalg.norm(a(lam_a) - b(lam_b)) <= 1e-12 * 4
    with monkeypatch.context() as patch:  # the subdivision route agrees
        patch.setattr(_resultant, "MAX_DEGREE", 0)
        module._CACHE.clear()
        np.testing.assert_allclose(intersections(a, b), ours, atol=1e-9)
    module._CACHE.clear()
    polynomial = BezierCurve(rng.uniform(0, 4, (4, 2)))
    mixed = intersections(a, polynomial)
    assert len(mixed) == len(polyline_crossings(a, polynomial, 3000))


def test_a_rational_loop_crosses_itself_once():
    loop = RationalBezierCurve([[0, 0], [3, 2], [-1, 2], [2, 0]], [1.0, 2.0, 0.5, 1.5])
    hits = self_intersections(loop)
    assert hits.shape == (1, 2) and hits[0, 0] < hits[0, 1]
    np.testing.assert_allclose(loop(hits[0, 0]), loop(hits[0, 1]), atol=1e-13)
    t = np.linspace(0, 1, 1501)
    p = loop(t)
    d = np.linalg.norm(p[:, None] - p[None], axis=2) + np.tri(len(t), k=50) * 1e9
    i, j = np.unravel_index(np.argmin(d), d.shape)
    np.testing.assert_allclose(sorted((t[i], t[j])), hits[0], atol=2e-3)
    # A closed circle meets itself only where it closes.
    np.testing.assert_allclose(self_intersections(circle([0, 0], 1.0)), [[0.0, 1.0]],
                               atol=1e-12)


def test_rational_bezier_pieces_reproduce_the_curve():
    curve = NURBSCurve([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], [1, 3, 0.5, 2, 1])
    breaks, control, weights = rational_bezier_pieces(curve)
    for j in range(len(control)):
        u = np.linspace(0, 1, 7)
        piece = RationalBezierCurve(control[j], weights[j])
        np.testing.assert_allclose(piece(u), curve(breaks[j] + u * (breaks[j + 1] - breaks[j])),
                                   atol=1e-13)
    assert rational_bezier_pieces(BezierCurve([[0, 0], [1, 1], [2, 0]]))[2] is None
    with pytest.raises(TypeError, match="rational"):
        module.bezier_pieces(curve)


def test_the_rest_of_geometry_takes_nurbs():
    round_ = circle([1.0, 2.0], 3.0)
    joins = join_continuity(round_)
    assert len(joins) == len(round_.breaks) - 2
    # The quarter arcs meet with one tangent direction and one curvature: G2 at least.
    assert all(join.parametric >= 1 and join.geometric >= 2 for join in joins)
    kinked = NURBSCurve([[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]], [1, 2, 1, 2, 1], order=3,
                        knots=[0, 0, 0, 1, 1, 2, 2, 2])
    assert [join.parametric for join in join_continuity(kinked)] == [0]
    lam, foot, distance = closest_point(round_, [1.0, -4.0])
    np.testing.assert_allclose(foot, [1.0, -1.0], atol=1e-12)
