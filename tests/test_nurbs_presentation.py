"""The figures and explorers of lessons 11 and 12 (beyond the chapter): what they draw is the
model's own geometry, updates move the artists, and bad input is refused or shown."""


import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.fitting import fit_bspline, parameters
from course.nurbs import NURBSCurve, circle
from course.plotting import line_points
from course.plotting.nurbs import (
    plot_bezier_pieces,
    plot_de_boor,
    plot_fit,
    plot_radius_error,
    plot_refinement,
    plot_weights,
)
from course.widgets.nurbs import fitting_explorer, knot_insertion_explorer, nurbs_explorer

POINTS = np.array([[0, 0], [1, 2], [3, 2.5], [4, 0.5], [6, 1], [7, 3], [8.5, 1]], dtype=float)


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def test_de_boor_figure_draws_every_level():
    curve = BSplineCurve(POINTS, order=4)
    artists = plot_de_boor(curve, 1.6)
    np.testing.assert_allclose(line_points(artists.active), POINTS[1:5])  # span 4 of [1, 2)
    assert [len(line_points(line)) for line in artists.levels] == [3, 2, 1]
    np.testing.assert_allclose(line_points(artists.point)[0], curve(1.6), atol=1e-13)
    artists.update(curve, 3.2)
    np.testing.assert_allclose(line_points(artists.point)[0], curve(3.2), atol=1e-13)
    np.testing.assert_allclose(line_points(artists.traced)[-1], curve(3.2), atol=1e-13)
    assert "3.20" in artists.point.get_label()
    with pytest.raises(ValueError, match="domain"):
        artists.update(curve, 9.0)
    with pytest.raises(ValueError, match="single number"):
        plot_de_boor(curve, [1.0, 2.0])
    with pytest.raises(TypeError, match="numeric"):
        plot_de_boor(curve, "1.0")
    with pytest.raises(TypeError, match="BSplineCurve"):
        plot_de_boor(BezierCurve(POINTS[:4]), 0.5)


def test_de_boor_figure_of_a_nurbs_projects_the_levels():
    curve = circle([0, 0], 1)
    artists = plot_de_boor(curve, 0.1)
    np.testing.assert_allclose(np.linalg.norm(line_points(artists.point)[0]), 1.0, atol=1e-14)


def test_refinement_figure():
    curve = NURBSCurve(POINTS, np.ones(7), order=4)
    refined = curve.insert_knot(1.5).insert_knot(2.5)
    artists = plot_refinement(curve, refined)
    np.testing.assert_allclose(line_points(artists.new_graph), refined.control_points)
    np.testing.assert_allclose(line_points(artists.old_graph), curve.control_points)
    more = refined.insert_knot(3.5)
    artists.update(curve, more)
    assert len(line_points(artists.new_graph)) == 10
    assert "10 points" in artists.new_graph.get_label()


def test_bezier_pieces_figure():
    curve = NURBSCurve(POINTS, np.ones(7), order=4)
    artists = plot_bezier_pieces(curve)
    assert len(artists.graphs) == len(artists.curves) == 4
    np.testing.assert_allclose(line_points(artists.joints), curve(np.arange(5.0)), atol=1e-12)
    with pytest.raises(TypeError, match="to_bezier"):
        plot_bezier_pieces(42)


def test_weights_figure():
    ring = circle([0, 0], 2)
    artists = plot_weights(ring)
    assert [t.get_text().strip() for t in artists.texts][:2] == ["$w$=1", "$w$=0.707"]
    bent = NURBSCurve(ring.control_points, np.r_[1, 3, np.asarray(ring.weights)[2:]], 3,
                      ring.knots)
    artists.update(bent)
    assert artists.texts[1].get_text().strip() == "$w$=3"
    with pytest.raises(TypeError, match="weights"):
        plot_weights(BSplineCurve(POINTS))


def test_radius_error_shows_exact_and_approximate():
    h = 4 * (np.sqrt(2) - 1) / 3
    quarter = BezierCurve([[1, 0], [1, h], [h, 1], [0, 1]])
    lines = plot_radius_error([circle([0, 0], 1), quarter], [0, 0], 1.0, ["NURBS", "Bézier"])
    exact = lines[0].get_ydata()
    approximate = lines[1].get_ydata()
    assert np.nanmax(exact) < 1e-15
    assert 2e-4 < np.nanmax(approximate) < 3e-4


def test_fit_figure():
    t = np.linspace(0, 1, 200)
    data = np.column_stack([t, np.sin(6 * t)])
    artists = plot_fit(data, fit_bspline(data, 8))
    np.testing.assert_allclose(line_points(artists.data), data)
    artists.update(fit_bspline(data, 20))
    assert len(line_points(artists.points)) == 20
    assert artists.points.get_label() == "20 control points"


# ------------------------------------------------------------------------- explorers


def test_nurbs_explorer_weights():
    explorer = nurbs_explorer()
    assert len(explorer.points) == 9
    lam = np.linspace(0, 1, 2001)
    radius = np.linalg.norm(explorer.curve(lam), axis=1)
    np.testing.assert_allclose(radius, 1.0, atol=1e-14)
    explorer.index.value = 1
    explorer.weight.value = 3.0
    assert explorer.weights[1] == pytest.approx(3.0)
    assert np.linalg.norm(explorer.curve(lam), axis=1).max() > 1.05  # pulled to the corner
    np.testing.assert_allclose(line_points(explorer.artists.curve.curve),
                               explorer.curve(np.linspace(0, 1, 600)))
    explorer._run(explorer.set_weight, 2, -1.0)
    assert "positive" in explorer.error
    assert explorer.weights[2] == 1.0           # the bad weight was refused, nothing changed
    explorer.index.value = 0
    assert explorer.weight.value == pytest.approx(1.0)  # the slider shows the new point's w
    explorer.move_point(0, [1.5, 0.0])
    np.testing.assert_allclose(explorer.curve.control_points[0], [1.5, 0.0])


def test_knot_insertion_explorer():
    explorer = knot_insertion_explorer(BSplineCurve(POINTS, order=4))
    explorer.insert_at(1.5)
    explorer.knot.value = 2.5
    explorer.insert.click()
    assert len(explorer.curve.control_points) == 9
    assert "9 control points" in explorer.summary.value
    lam = np.linspace(*explorer.original.domain, 501)
    np.testing.assert_allclose(explorer.curve(lam), explorer.original(lam), atol=1e-13)
    assert len(explorer.artists.basis.lines) == 9
    for _ in range(4):  # 1.5 is a knot once already: three more are allowed, not four
        explorer._run(explorer.insert_at, 1.5)
    assert "past the order" in explorer.error
    explorer.reset.click()
    assert len(explorer.curve.control_points) == 7


def test_fitting_explorer():
    explorer = fitting_explorer()
    first = explorer.distances().max()
    explorer.n_control.value = 60
    assert len(explorer.curve.control_points) == 60
    assert explorer.distances().max() < first
    assert "60 control points" in explorer.readout.value
    explorer.params.value = "centripetal"
    u = parameters(explorer.data, "centripetal", strict=False)
    np.testing.assert_allclose(explorer.distances(),
                               np.linalg.norm(explorer.curve(u) - explorer.data, axis=1))
