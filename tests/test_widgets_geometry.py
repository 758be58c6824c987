"""The geometry figures and explorers (course.plotting.geometry, course.widgets.geometry).

Built on the static backend; a change is made the way a cell (or the mouse) makes it,
and the test reads what the figure then shows.
"""

import numpy as np
import pytest

from course.bspline import BSplineCurve
from course.continuity import join_continuity
from course.geometry import curvature, curvature_vectors
from course.hermite import catmull_rom
from course.natural import NaturalSpline
from course.plotting.geometry import plot_curvature_comb, plot_derivative, plot_tube, span_samples
from course.widgets.geometry import (
    COMB_KINDS,
    JOIN_POINTS,
    comb_curve,
    curvature_comb_explorer,
    frame_explorer,
    join_class,
    join_explorer,
)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


# --------------------------------------------------------------------------- figures


def test_curvature_comb_teeth_are_kappa_long_along_the_normal():
    curve = NaturalSpline(np.array([[0, 0], [1, 2], [3, 2.5], [4, 0.5]], dtype=float))
    artists = plot_curvature_comb(curve, per_span=10, scale=0.5)
    segments = artists.teeth.get_segments()
    lam = np.concatenate(span_samples(curve, 10))
    assert len(segments) == len(lam)
    lengths = np.array([np.linalg.norm(s[1] - s[0]) for s in segments])
    np.testing.assert_allclose(lengths, 0.5 * np.abs(curvature(curve, lam)), atol=1e-12)
    # The teeth point away from the centre of curvature: against the curvature vector.
    direction = np.array([s[1] - s[0] for s in segments])
    assert np.all(np.einsum("ij,ij->i", direction, curvature_vectors(curve, lam)) <= 1e-12)


def test_comb_update_moves_the_teeth():
    points = np.array([[0, 0], [1, 2], [3, 2.5], [4, 0.5]], dtype=float)
    artists = plot_curvature_comb(catmull_rom(points), per_span=8)
    before = np.array(artists.teeth.get_segments())
    points[1, 1] = 3.0
    artists.update(catmull_rom(points))
    assert not np.allclose(before, np.array(artists.teeth.get_segments()))


def test_derivative_plot_shows_a_jump_as_a_gap():
    """A Catmull-Rom curve is C1: x'' ends one span and starts the next at other values."""
    curve = catmull_rom(np.array([[0, 0], [1, 2], [3, 2.5], [4, 0.5], [6, 1]], dtype=float))
    artists = plot_derivative(curve, nu=2)
    left, right = artists.lines[0].get_ydata()[-1], artists.lines[1].get_ydata()[0]
    assert abs(left - right) > 1e-3
    first = plot_derivative(curve, nu=1)
    assert first.lines[0].get_ydata()[-1] == pytest.approx(first.lines[1].get_ydata()[0])


def test_tube_stripe_follows_the_first_normal():
    lam = np.linspace(0, 1, 20)
    points = np.column_stack([lam, np.zeros(20), np.zeros(20)])
    normals = np.tile([0.0, 1.0, 0.0], (20, 1))
    binormals = np.tile([0.0, 0.0, 1.0], (20, 1))
    artists = plot_tube(points, normals, binormals, radius=0.5)
    x, y, z = artists.stripe.get_data_3d()
    np.testing.assert_allclose(y, 0.525)
    np.testing.assert_allclose(z, 0.0)


# --------------------------------------------------------------------------- explorers


def test_join_explorer_climbs_c0_g1_c1_c2():
    explorer = join_explorer(backend="static")
    assert explorer.label == "C0"
    p = explorer.points
    leg = p[3] - p[2]
    explorer.move_point(4, p[3] + 2 * leg)             # collinear legs, twice as long
    assert explorer.label == "G1"
    explorer.move_point(4, p[3] + leg)                 # equal legs
    assert explorer.label in ("C1", "C2")
    q1 = p[4]
    explorer.move_point(5, p[1] - 2 * p[2] + p[3] - p[3] + 2 * q1)
    assert explorer.label == "C2"
    assert "C2" in explorer.artists.title.get_text()
    # The derivative lines were redrawn for the new chain.
    x_second = explorer.artists.second.lines
    assert x_second[0].get_ydata()[-1] == pytest.approx(x_second[1].get_ydata()[0])


def test_join_explorer_slider_moves_the_selected_point_and_shows_y():
    explorer = join_explorer(backend="static")
    assert explorer.index.value == 2
    explorer.x.value = 2.0
    assert explorer.points[2, 0] == pytest.approx(2.0)
    explorer.coordinate.value = 1
    lam = explorer.artists.first.lines[0].get_xdata()
    np.testing.assert_allclose(explorer.artists.first.lines[0].get_ydata(),
                               explorer.chain(lam, 1)[:, 1])


def test_join_explorer_refuses_the_wrong_number_of_points():
    with pytest.raises(ValueError, match="at least 7 points"):
        join_explorer(JOIN_POINTS[:5], backend="static")
    with pytest.raises(ValueError, match="7 plane points"):
        join_explorer(np.vstack([JOIN_POINTS, [[7.0, 1.0]]]), backend="static")


@pytest.mark.parametrize("kind", COMB_KINDS)
def test_comb_explorer_every_kind(kind):
    explorer = curvature_comb_explorer(kind=kind, backend="static")
    assert type(explorer.curve) is type(comb_curve(kind, explorer.points))
    before = np.array(explorer.artists.comb.teeth.get_segments())
    explorer.move_point(2, explorer.points[2] + [0.0, 1.0])
    assert not np.allclose(before, np.array(explorer.artists.comb.teeth.get_segments()))


def test_comb_explorer_names_the_joins():
    explorer = curvature_comb_explorer(kind="Catmull-Rom", backend="static")
    assert "C1" in explorer.artists.title.get_text()
    explorer.kind.value = "natural spline"
    assert "C2" in explorer.artists.title.get_text()
    assert all(join_class(c) == "C2" for c in explorer.joins)
    explorer.length.value = explorer.length.value * 2
    assert explorer.artists.comb.scale == pytest.approx(explorer.length.value)


def test_frame_explorer_flips_frenet_not_rmf():
    explorer = frame_explorer(backend="static")
    lo, hi = explorer.curve.domain
    explorer.position.value = lo + 0.2 * (hi - lo)
    early = explorer.angle
    explorer.position.value = lo + 0.8 * (hi - lo)
    late = explorer.angle
    # Past the inflection the Frenet normal has turned over relative to the RMF normal.
    assert abs(late - early) > 120
    tip = np.array(explorer.artists.rmf[1].get_data_3d())[:, 1]
    origin = explorer.curve(explorer.position.value)
    assert np.linalg.norm(tip - origin) == pytest.approx(explorer._arrow)


def test_frame_explorer_needs_a_3d_curve():
    with pytest.raises(ValueError, match="3-D"):
        frame_explorer(curve=BSplineCurve(np.array([[0, 0], [1, 1], [2, 0], [3, 1]], float)),
                       backend="static")


def test_join_class_names_the_strongest_class():
    chain_points = np.array(JOIN_POINTS)
    from course.intersections import piecewise_from_bezier

    chain = piecewise_from_bezier([chain_points[:4], chain_points[3:]])
    assert join_class(join_continuity(chain)[0]) == "C0"


def test_geometry_and_nurbs_explorers_are_registered_for_the_gallery():
    from course import widgets

    for name in ("join_explorer", "curvature_comb_explorer", "frame_explorer",
                 "nurbs_explorer", "knot_insertion_explorer", "fitting_explorer"):
        assert widgets.EXPLORERS[name] is getattr(widgets, name)
