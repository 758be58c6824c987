"""course.widgets._drag: the mouse interactor, driven by synthetic events on an Agg canvas."""

import matplotlib

matplotlib.use("Agg")

from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.backend_bases import MouseEvent
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from course.plotting import line_points
from course.widgets import (
    PointDragger,
    bezier_explorer,
    hermite_explorer,
    interpolating_vs_approximating,
    natural_spline_explorer,
    nearest_point,
    to_display,
)


def event(ax, name, data_xy, button=1, pixels=None):
    """A mouse event at a data position of ``ax`` (or at raw ``pixels``), processed."""
    canvas = ax.figure.canvas
    x, y = ax.transData.transform(data_xy) if pixels is None else pixels
    ev = MouseEvent(name, canvas, x, y, button=button)
    canvas.callbacks.process(name, ev)
    return ev


def drag(ax, start, end, button=1):
    event(ax, "button_press_event", start, button)
    event(ax, "motion_notify_event", end, button)
    event(ax, "button_release_event", end, button)


def naive_bezier(points, lam):
    out = []
    for t in lam:
        level = np.asarray(points, float)
        while len(level) > 1:
            level = (1 - t) * level[:-1] + t * level[1:]
        out.append(level[0])
    return np.array(out)


# --------------------------------------------------------------------------- pure helpers


@settings(deadline=None, max_examples=60)
@given(points=st.lists(st.tuples(st.floats(-500, 500), st.floats(-500, 500)), min_size=1,
                       max_size=12),
       x=st.floats(-500, 500), y=st.floats(-500, 500), tolerance=st.floats(0.5, 50))
def test_nearest_point_is_the_closest_within_tolerance(points, x, y, tolerance):
    found = nearest_point(points, (x, y), tolerance)
    distances = [np.hypot(px - x, py - y) for px, py in points]
    if min(distances) > tolerance:
        assert found is None
    else:
        assert found == int(np.argmin(distances))


def test_nearest_point_edge_cases():
    assert nearest_point(np.empty((0, 2)), (0, 0)) is None
    assert nearest_point([[np.nan, 0.0], [3.0, 4.0]], (0, 0), tolerance=5) == 1
    assert nearest_point([[3.0, 4.0]], (0, 0), tolerance=4.99) is None
    assert nearest_point([[1.0, 0.0], [1.0, 0.0]], (0, 0)) == 0  # ties: the lowest index


def test_to_display_is_the_data_transform():
    figure = Figure()
    FigureCanvasAgg(figure)
    ax = figure.add_subplot()
    ax.set_xlim(0, 10)
    ax.set_ylim(-5, 5)
    points = np.array([[1.0, 2.0, 9.0], [7.0, -3.0, 9.0]])  # a third column is ignored
    assert np.allclose(to_display(ax, points), ax.transData.transform(points[:, :2]))


def test_a_bare_dragger_reports_data_coordinates_and_disconnects():
    figure = Figure()
    FigureCanvasAgg(figure)
    ax = figure.add_subplot()
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 10)
    points = np.array([[2.0, 2.0], [8.0, 5.0]])
    moves, picks = [], []
    dragger = PointDragger(ax, lambda: points, lambda i, xy: moves.append((i, xy)),
                           on_pick=picks.append)
    assert len(dragger.cids) == 3
    figure.canvas.draw()
    drag(ax, (8.0, 5.0), (6.5, 1.25))
    assert picks == [1]
    assert len(moves) == 1 and moves[0][0] == 1
    assert np.allclose(moves[0][1], [6.5, 1.25])
    assert dragger.dragging is None
    event(ax, "motion_notify_event", (5.0, 5.0))  # not held: nothing
    assert len(moves) == 1
    dragger.disconnect()
    assert dragger.cids == []
    drag(ax, (2.0, 2.0), (3.0, 3.0))
    assert len(moves) == 1 and picks == [1]


# --------------------------------------------------------------------------- explorers


@pytest.fixture
def bezier():
    explorer = bezier_explorer(samples=200, backend="static")
    explorer.figure.canvas.draw()  # the transforms a student's screen would have
    return explorer


def test_dragging_a_point_moves_the_models_control_point_by_the_drag(bezier):
    ax = bezier.ax
    before = bezier.points.copy()
    start = before[2]
    end = start + np.array([0.7, -0.4])
    drag(ax, start, end)
    assert bezier.index.value == 2  # pressing selected it
    assert np.allclose(bezier.points[2], end, atol=1e-9)
    assert np.allclose(bezier.points[2] - before[2], [0.7, -0.4], atol=1e-9)
    assert np.array_equal(np.delete(bezier.points, 2, 0), np.delete(before, 2, 0))
    assert np.allclose(bezier.curve.control_points, bezier.points)
    assert np.allclose(line_points(bezier.artists.casteljau.points), bezier.points)
    assert np.allclose(line_points(bezier.artists.casteljau.curve),
                       naive_bezier(bezier.points, np.linspace(0, 1, 200)))
    assert np.isclose(bezier.x.value, end[0]) and np.isclose(bezier.y.value, end[1])
    assert bezier.draggers[0].moves == 1 and bezier.draggers[0].dragging is None


def test_a_long_drag_follows_every_motion(bezier):
    ax = bezier.ax
    path = [bezier.points[0] + step for step in ([0.2, 0.1], [0.5, 0.4], [0.9, 0.3])]
    event(ax, "button_press_event", bezier.points[0])
    for xy in path:
        event(ax, "motion_notify_event", xy)
        assert np.allclose(bezier.points[0], xy, atol=1e-9)
        assert np.allclose(line_points(bezier.artists.casteljau.curve)[0], xy, atol=1e-9)
    event(ax, "button_release_event", path[-1])
    event(ax, "motion_notify_event", bezier.points[0] + 1.0)
    assert np.allclose(bezier.points[0], path[-1], atol=1e-9)


def test_pressing_away_from_every_point_does_nothing(bezier):
    before = bezier.points.copy()
    pixels = to_display(bezier.ax, before)
    away = bezier.ax.transData.inverted().transform(pixels.mean(axis=0) + [0.0, 60.0])
    assert min(np.hypot(*(pixels - bezier.ax.transData.transform(away)).T)) > 10
    drag(bezier.ax, away, away + 0.5)
    assert np.array_equal(bezier.points, before)
    assert bezier.draggers[0].moves == 0


def test_other_buttons_the_toolbar_and_outside_motion_are_ignored(bezier):
    before = bezier.points.copy()
    drag(bezier.ax, before[1], before[1] + 0.5, button=3)
    assert np.array_equal(bezier.points, before)
    bezier.figure.canvas.toolbar = SimpleNamespace(mode="zoom rect")
    drag(bezier.ax, before[1], before[1] + 0.5)
    assert np.array_equal(bezier.points, before)
    bezier.figure.canvas.toolbar = None
    event(bezier.ax, "button_press_event", before[1])
    event(bezier.ax, "motion_notify_event", None, pixels=(1.0, 1.0))  # the figure's corner
    assert np.array_equal(bezier.points, before)


def test_disconnect_stops_the_dragging(bezier):
    dragger = bezier.draggers[0]
    bezier.close()
    assert dragger.cids == []
    before = bezier.points.copy()
    drag(bezier.ax, before[2], before[2] + 0.5)
    assert np.array_equal(bezier.points, before)


def test_dragging_on_either_axes_moves_both_curves():
    explorer = interpolating_vs_approximating(samples=100, backend="static")
    explorer.figure.canvas.draw()
    right = explorer.axes[1]
    end = explorer.points[3] + np.array([0.0, 1.0])
    drag(right, explorer.points[3], end)
    assert np.allclose(explorer.points[3], end, atol=1e-9)
    assert np.allclose(explorer.natural.points, explorer.points)
    assert np.allclose(explorer.bezier.control_points, explorer.points)


def test_dragging_a_tangent_tip_sets_the_tangent():
    explorer = hermite_explorer(samples=100, backend="static")
    explorer.figure.canvas.draw()
    scale = explorer.artists.curve.tangent_scale
    tip = explorer.points[1] + scale * explorer.tangents[1]
    end = tip + np.array([0.3, 0.6])
    drag(explorer.ax, tip, end)
    assert not explorer.catmull_rom.value  # the tangent is now the student's
    assert np.allclose(explorer.tangents[1], (end - explorer.points[1]) / scale, atol=1e-8)
    assert explorer.index.value == 1
    quiver = explorer.artists.curve.tangents
    assert np.allclose([quiver.U[1], quiver.V[1]], scale * explorer.tangents[1])


def test_an_error_during_a_drag_is_shown_and_the_point_stays(monkeypatch):
    explorer = natural_spline_explorer(samples=100, backend="static")
    explorer.figure.canvas.draw()
    before = explorer.points.copy()

    def refuse(i):
        raise ValueError(f"points: P_{i} may not move today")

    monkeypatch.setattr(explorer, "_points_changed", refuse)
    drag(explorer.ax, before[1], before[1] + 0.5)
    assert explorer.error == "ValueError: points: P_1 may not move today"
    assert "may not move today" in explorer.status.value
    assert np.array_equal(explorer.points, before)  # the move was undone
