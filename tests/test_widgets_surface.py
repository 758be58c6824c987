"""The surface explorer (course.widgets.surface_explorer), on the static backend.

A control point is moved the way the keyboard or a cell moves it, and the test reads what
the figure then shows: the vertices of the shaded patch and the arrows of the normals,
projected by the axes as it draws them, against the moved surface built independently
here and evaluated with ``surface(u, v, grid=True)`` and ``surface.normal``.
"""

import json

import numpy as np
import pytest

from course.bezier_surface import BezierSurface
from course.bspline_surface import BSplineSurface, NURBSSurface
from course.quadrics import sphere
from course.widgets.surface import example_grid
from course.widgets.surface_explorer import SurfaceExplorer, surface_explorer

pytestmark = pytest.mark.slow  # draws figures

#: The projected coordinates are a 4 x 4 matrix product and one division of numbers no
#: larger than 10 in size: their rounding error is a few dozen ulps of 10, far below this.
PROJECTION_TOL = 1e-10


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


def _hill_grid():
    x, y = np.meshgrid(np.arange(5.0), np.arange(4.0), indexing="ij")
    heights = np.array([[0.0, 0.3, 0.3, 0.0], [0.3, 1.2, 1.0, 0.3], [0.4, 1.0, 2.2, 0.4],
                        [0.3, 0.8, 1.0, 0.3], [0.0, 0.2, 0.2, 0.0]])
    return np.stack([x, y, heights], axis=-1)


def _weights():
    return 1.0 + 0.5 * np.abs(np.sin(np.arange(20.0))).reshape(5, 4)


# (make the surface from a grid, the grid): each kind the explorer must treat alike.
KINDS = {
    "bezier": (BezierSurface, example_grid("hill")),
    "bspline": (lambda grid: BSplineSurface(grid, order_u=3, order_v=3,
                                            knots_u=[0, 0, 0, 1, 3, 4, 4, 4]), _hill_grid()),
    "nurbs": (lambda grid: NURBSSurface(grid, _weights(), order_u=3, order_v=2), _hill_grid()),
}


def _projected(ax, points):
    """Rows of 3-D points as the axes projects them when it draws (its 2-D data units)."""
    from mpl_toolkits.mplot3d import proj3d

    x, y, _ = proj3d.proj_transform(*np.asarray(points, dtype=float).reshape(-1, 3).T, ax.M)
    return np.column_stack([x, y])


def _drawn_vertices(collection):
    return np.vstack([path.vertices for path in collection.get_paths()])


def _assert_same_points(drawn, expected, tol):
    """Every drawn vertex is an expected point and every expected point is drawn."""
    distance = np.linalg.norm(drawn[:, None, :] - expected[None, :, :], axis=-1)
    assert distance.min(axis=1).max() <= tol, "a drawn vertex is not on the moved surface"
    assert distance.min(axis=0).max() <= tol, "a point of the moved surface is not drawn"


def _check_drawing(explorer, expected_surface):
    explorer.figure.canvas.draw()
    ax = explorer.ax
    (u0, u1), (v0, v1) = expected_surface.domain
    u = np.linspace(u0, u1, explorer.samples[0])
    v = np.linspace(v0, v1, explorer.samples[1])
    points = expected_surface(u, v, grid=True)
    _assert_same_points(_drawn_vertices(explorer.artists.shaded), _projected(ax, points),
                        PROJECTION_TOL)
    u = np.linspace(u0, u1, explorer.normal_samples[0])
    v = np.linspace(v0, v1, explorer.normal_samples[1])
    tails = expected_surface(u, v, grid=True).reshape(-1, 3)
    tips = tails + explorer.normal_length * expected_surface.normal(u, v, grid=True).reshape(-1, 3)
    drawn = np.vstack([np.asarray(s) for s in explorer.artists.normals.get_segments()])
    for ends in (tails, tips):
        distance = np.linalg.norm(drawn[:, None, :] - _projected(ax, ends)[None], axis=-1)
        assert distance.min(axis=0).max() <= PROJECTION_TOL, "a normal is not drawn"


@pytest.mark.parametrize("kind", sorted(KINDS))
def test_moving_a_point_draws_the_moved_surface_and_its_normals(kind):
    make, grid = KINDS[kind]
    explorer = surface_explorer(make(grid), samples=(9, 7), normal_samples=(4, 3),
                                backend="static")
    _check_drawing(explorer, make(grid))
    moved = grid.copy()
    moved[2, 1] = moved[2, 1] + [0.3, -0.2, 1.7]
    explorer.move_point(2, 1, moved[2, 1])
    _check_drawing(explorer, make(moved))
    np.testing.assert_array_equal(explorer.grid, moved)
    with pytest.raises(AssertionError, match="not on the moved surface"):
        _check_drawing(explorer, make(grid))  # the check tells the old surface from the new


def test_the_sliders_move_the_selected_point_as_the_keyboard_does():
    make, grid = KINDS["bspline"]
    explorer = surface_explorer(make(grid), samples=(8, 6), backend="static")
    explorer.row.value, explorer.col.value = 2, 2
    assert explorer.z.value == pytest.approx(grid[2, 2, 2])
    explorer.z.value = 3.0
    assert explorer.error is None
    moved = grid.copy()
    moved[2, 2, 2] = 3.0
    _check_drawing(explorer, make(moved))


def test_nurbs_keeps_its_weights_and_knots_when_a_point_moves():
    make, grid = KINDS["nurbs"]
    explorer = surface_explorer(make(grid), backend="static")
    explorer.move_point(0, 3, [0.0, 3.0, 1.0])
    np.testing.assert_array_equal(explorer.surface.weights, _weights())
    assert (explorer.surface.order_u, explorer.surface.order_v) == (3, 2)


def test_state_round_trips_through_plain_data():
    make, grid = KINDS["bspline"]
    explorer = surface_explorer(make(grid), samples=(8, 6), backend="static")
    explorer.move_point(1, 2, [1.2, 2.1, -0.5])
    explorer.row.value, explorer.col.value = 1, 2
    state = json.loads(json.dumps(explorer.state()))
    assert state["grid"][1][2] == [1.2, 2.1, -0.5]
    other = surface_explorer(make(grid), samples=(8, 6), backend="static")
    other.load_state(state)
    assert other.state() == state
    assert (other.row.value, other.col.value, other.z.value) == (1, 2, -0.5)
    moved = grid.copy()
    moved[1, 2] = [1.2, 2.1, -0.5]
    _check_drawing(other, make(moved))


@pytest.mark.parametrize("i, j, error, words", [
    (5, 0, ValueError, "i must be between 0 and 4"),
    (0, -1, ValueError, "j must be between 0 and 3"),
    (1.0, 0, TypeError, "i must be a whole number"),
    ("1", 0, TypeError, "i must be a whole number"),
])
def test_a_bad_index_is_refused_by_name(i, j, error, words):
    make, grid = KINDS["bspline"]
    explorer = surface_explorer(make(grid), backend="static")
    with pytest.raises(error, match=words):
        explorer.move_point(i, j, [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(explorer.grid, grid)


def test_bad_coordinates_and_states_are_refused_by_name():
    make, grid = KINDS["bezier"]
    explorer = surface_explorer(make(grid), backend="static")
    with pytest.raises(ValueError, match="coordinates must be three finite numbers"):
        explorer.move_point(0, 0, [0.0, 1.0])
    with pytest.raises(ValueError, match="grid must have the shape"):
        explorer.load_state({"grid": np.zeros((3, 4, 3)).tolist()})
    np.testing.assert_array_equal(explorer.grid, grid)


def test_a_surface_without_a_control_grid_is_refused():
    with pytest.raises(TypeError, match="surface must be a course.surface.Surface"):
        SurfaceExplorer(object(), backend="static")
    planar = BezierSurface(example_grid("hill")[..., :2])
    with pytest.raises(ValueError, match="3-D control grid"):
        SurfaceExplorer(planar, backend="static")


def test_the_exact_sphere_moves_like_any_nurbs_surface():
    exact = sphere((0.0, 0.0, 0.0), 1.0)
    explorer = surface_explorer(exact, samples=(9, 9), backend="static")
    moved = np.array(exact.control_points)
    moved[4, 2] = moved[4, 2] * 1.5
    explorer.move_point(4, 2, moved[4, 2])
    _check_drawing(explorer, NURBSSurface(moved, exact.weights, order_u=exact.order_u,
                                          order_v=exact.order_v, knots_u=exact.knots_u,
                                          knots_v=exact.knots_v))


def test_the_readout_says_what_the_moved_surface_shows():
    make, grid = KINDS["bezier"]
    explorer = surface_explorer(make(grid), backend="static")
    moved = grid.copy()
    moved[1, 2] = [1.0, 2.0, 4.0]
    explorer.row.value, explorer.col.value = 1, 2
    explorer.move_point(1, 2, moved[1, 2])
    normal = make(moved).normal(0.5, 0.5)
    assert "P_{1,2} = (1, 2, 4)" in explorer.readout.value
    assert f"({', '.join(f'{c:.3f}' for c in normal)})" in explorer.readout.value
    before = make(grid).normal(0.5, 0.5)
    assert f"({', '.join(f'{c:.3f}' for c in before)})" not in explorer.readout.value
