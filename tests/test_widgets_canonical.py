"""The browser-drawn canonical-form and offset explorers, kernel side (no browser).

The page is tested in ``tests/browser/test_canonical_browser.py``. Here: the map's polygons
against :func:`course.interrogation.canonical_regions` (the JS fills them, so a wrong
polygon would colour the wrong class), the matrices against the curve, ``state()`` and the
status line against :func:`classify_cubic` and the curvature, and bad input.
"""

import numpy as np
import pytest
from matplotlib.path import Path

from course.bezier import BezierCurve
from course.interrogation import canonical_regions, classify_cubic
from course.widgets.browser.canonical import (
    MAP_BOX,
    canonical_map_explorer,
    canonical_polygons,
    offset_drag_explorer,
)


def test_every_polygon_holds_only_points_of_its_class():
    rng = np.random.default_rng(3)
    x0, x1, y0, y1 = MAP_BOX
    samples = np.column_stack([rng.uniform(x0, x1, 4000), rng.uniform(y0, y1, 4000)])
    polygons = [r for r in canonical_polygons(401) if "polygon" in r]
    covered = np.zeros(len(samples), dtype=bool)
    for region in polygons:
        inside = Path(region["polygon"]).contains_points(samples)
        covered |= inside
        names = {canonical_regions(x, y) for x, y in samples[inside]}
        assert names == {region["name"]}, (region["name"], names)
        assert Path(region["polygon"]).contains_point(region["anchor"]), region["name"]
    assert covered.mean() > 0.995    # the regions tile the box


def test_the_cusp_curve_is_the_cusp_parabola():
    [cusp] = [r for r in canonical_polygons() if "polyline" in r]
    xy = np.array(cusp["polyline"])
    np.testing.assert_allclose(xy[:, 1], (-xy[:, 0] ** 2 + 2 * xy[:, 0] + 3) / 4, atol=1e-12)
    assert {canonical_regions(x, y) for x, y in xy} == {"cusp"}


@pytest.mark.parametrize("points", [
    [[0, 0], [0, 1], [1, 1], [-1, -0.5]],            # loop
    [[0, 0], [0, 1], [1, 1], [1.5, 2.0]],            # single inflection
    [[1, 2], [1.5, 3.5], [3.5, 3.2], [0.2, 0.3]],
    [[0, 0], [1, 1], [2, 2], [1.5, 2]],              # P0, P1, P2 collinear
])
def test_state_and_status_name_the_class_of_classify_cubic(points):
    explorer = canonical_map_explorer(points)
    found = classify_cubic(BezierCurve(points))
    state = explorer.state()
    assert state["kind"] == "canonical" and state["class"] == found
    assert explorer.status.startswith(f"Class: {found}.")
    explorer.points = [[0, 0], [0, 1], [1, 1], [1.5, -1.0]]   # right of x = 1: an arch
    assert explorer.state()["class"] == "arch" and explorer.status.startswith("Class: arch.")


def test_a_straight_line_has_no_class():
    explorer = canonical_map_explorer([[0, 0], [1, 1], [2, 2], [3, 3]])
    assert explorer.state()["class"] is None and "no class" in explorer.status


def test_the_matrix_draws_the_curve():
    explorer = offset_drag_explorer()
    lam = np.linspace(0, 1, len(explorer.curve_matrix))
    curve = explorer.curve()
    np.testing.assert_allclose(explorer.path(), curve(lam), atol=1e-12)
    np.testing.assert_allclose(np.array(explorer.d1_matrix) @ np.array(explorer.points),
                               curve(lam, 1), atol=1e-11)


def test_a_parabola_cusps_once_the_distance_passes_its_radius():
    # y = x^2 as a quadratic elevated to a cubic: the radius of curvature is 1/2 at the
    # vertex, and the parabola bends to the left of its direction of travel
    quadratic = BezierCurve([[-1.0, 1.0], [0.0, -1.0], [1.0, 1.0]])
    points = quadratic.elevate().control_points
    explorer = offset_drag_explorer(points, distance=0.49, limit=1.0)
    assert explorer.radius_on_side() == pytest.approx(0.5, rel=1e-6)
    assert not explorer.state()["cusped"] and "no cusp" in explorer.status
    explorer.distance = 0.51
    assert explorer.state()["cusped"] and "turns back" in explorer.status
    explorer.distance = -0.9          # to the right the parabola never cusps
    assert not explorer.cusped() and explorer.radius_on_side() == np.inf


def test_bad_input_is_refused_in_the_chapter_s_terms():
    with pytest.raises(ValueError, match="4 Bézier points"):
        canonical_map_explorer([[0, 0], [1, 1], [2, 0]])
    with pytest.raises(ValueError, match="distance must lie within the slider"):
        offset_drag_explorer(distance=3.0, limit=2.0)
    with pytest.raises(ValueError, match="limit must be a positive number"):
        offset_drag_explorer(limit=0.0)
    explorer = canonical_map_explorer()
    with pytest.raises(ValueError, match="4 Bézier points"):
        explorer.points = [[0, 0], [1, 1]]
