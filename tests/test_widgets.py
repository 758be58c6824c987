"""course.widgets: every explorer, moved through its widgets, shows what the model says.

The oracles are independent of the course's evaluators where one exists (SciPy's
BSpline, CubicSpline and CubicHermiteSpline, a naive de Casteljau, a naive Bernstein
tensor product, the fractal generators called directly); the assertions read what the
figure's artists hold after each change.
"""

import matplotlib

matplotlib.use("Agg")

import base64
import io
import subprocess
import sys
from math import comb

import matplotlib.figure
import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import numpy as np
import pytest
from scipy.interpolate import BSpline, CubicHermiteSpline, CubicSpline
from scipy.spatial import ConvexHull

import course.fractals
from course import widgets
from course.examples import EXAMPLE_POINTS_3D
from course.plotting import line_points
from course.widgets import (
    EXPLORERS,
    apollonian_explorer,
    backend_mode,
    basis_explorer,
    bezier_explorer,
    bezier_surface_explorer,
    bspline_explorer,
    fern_explorer,
    hermite_explorer,
    interpolating_vs_approximating,
    julia_explorer,
    koch_explorer,
    mandelbrot_explorer,
    mountain_explorer,
    natural_spline_explorer,
    parse_knots,
    sierpinski_explorer,
    terrain_explorer,
    tree_explorer,
)

SAMPLES = 200  # enough to compare shapes; the benchmarks use 1000


@pytest.fixture(autouse=True)
def _no_show_and_close(monkeypatch):
    monkeypatch.setattr(plt, "show", lambda *a, **k: pytest.fail("an explorer called plt.show()"))
    plt.close("all")
    yield
    plt.close("all")


@pytest.fixture(autouse=True)
def _count_idle_draws(monkeypatch):
    """Rendering costs ~0.3 s a frame on this machine and the assertions read the artists,
    so ``draw_idle`` (what an explorer's redraw calls on Agg) only counts here. Explicit
    ``canvas.draw()`` and ``savefig`` (the inline PNG) still render."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    calls = []
    monkeypatch.setattr(FigureCanvasAgg, "draw_idle", lambda self, *a, **k: calls.append(self))
    return calls


def naive_de_casteljau(points, lam):
    levels = [np.asarray(points, float)]
    while len(levels[-1]) > 1:
        levels.append((1 - lam) * levels[-1][:-1] + lam * levels[-1][1:])
    return levels


def naive_bezier(points, lam):
    return np.array([naive_de_casteljau(points, t)[-1][0] for t in np.atleast_1d(lam)])


def sweep(slider, count=4):
    """Values across a numeric slider's whole range (ends included)."""
    if hasattr(slider, "options"):
        return list(slider.options)
    values = np.linspace(slider.min, slider.max, count)
    if isinstance(slider.value, int):
        values = sorted({int(round(v)) for v in values})
    return list(values)


# --------------------------------------------------------------------------- all of them


@pytest.mark.parametrize("name", sorted(EXPLORERS))
def test_every_explorer_builds_headlessly_with_a_layout(name):
    import ipywidgets

    explorer = EXPLORERS[name](backend="static")
    assert isinstance(explorer.figure, matplotlib.figure.Figure)
    assert isinstance(explorer.widget, ipywidgets.VBox)
    assert explorer.output in explorer.widget.children
    assert explorer.status in explorer.widget.children
    assert explorer.error is None and explorer.controls
    explorer.figure.canvas.draw()
    image = np.asarray(explorer.figure.canvas.buffer_rgba())[..., :3]
    assert image.std() > 5  # something is drawn


def test_backend_modes_follow_matplotlib_names():
    assert backend_mode("module://ipympl.backend_nbagg") == "ipympl"
    assert backend_mode("widget") == "ipympl"
    assert backend_mode("module://matplotlib_inline.backend_inline") == "inline"
    assert backend_mode("inline") == "inline"
    assert backend_mode("agg") == "static"
    assert backend_mode("TkAgg") == "static"
    assert backend_mode() == "static"  # this test module runs on Agg


# --------------------------------------------------------------------------- 7.2.1


def test_interpolating_vs_approximating_moves_both_curves():
    explorer = interpolating_vs_approximating(samples=SAMPLES, backend="static")
    for i in sweep(explorer.index):
        explorer.index.value = i
        for x in sweep(explorer.x, 3):
            explorer.x.value = x
        for y in sweep(explorer.y, 3):
            explorer.y.value = y
        assert np.allclose(explorer.points[i], [explorer.x.value, explorer.y.value])
    points = explorer.points
    natural = line_points(explorer.artists.natural.curve)
    reference = CubicSpline(np.arange(len(points)), points, bc_type="natural")
    assert np.allclose(natural, reference(np.linspace(0, len(points) - 1, SAMPLES)), atol=1e-9)
    bezier = line_points(explorer.artists.bezier.curve)
    assert np.allclose(bezier, naive_bezier(points, np.linspace(0, 1, SAMPLES)), atol=1e-9)
    assert np.allclose(bezier[0], points[0]) and np.allclose(bezier[-1], points[-1])
    for artists in (explorer.artists.natural, explorer.artists.bezier):
        assert np.allclose(line_points(artists.points), points)


# --------------------------------------------------------------------------- 7.3.1


def test_natural_spline_first_sample_follows_p0_and_the_whole_curve_moves():
    explorer = natural_spline_explorer(samples=SAMPLES, backend="static")
    n = len(explorer.points) - 1
    before = line_points(explorer.artists.curve.curve)
    explorer.index.value = 0
    explorer.x.value, explorer.y.value = 0.6, -0.4
    after = line_points(explorer.artists.curve.curve)
    assert np.allclose(after[0], [0.6, -0.4])
    assert np.allclose(line_points(explorer.artists.previous)[0], [0.6, 0.0])  # one step back
    # No local control (7.3.1): every segment moved, even the last one.
    u = np.linspace(0, n, SAMPLES)
    for k in range(n):
        inside = (u > k + 0.2) & (u < k + 0.8)
        assert np.abs(after[inside] - before[inside]).max() > 1e-4, f"segment {k} did not move"


@pytest.mark.parametrize("parametrization", ["uniform", "chord", "centripetal"])
def test_natural_spline_parametrizations_match_scipy(parametrization):
    explorer = natural_spline_explorer(samples=SAMPLES, backend="static")
    explorer.parametrization.value = parametrization
    explorer.index.value = 3
    explorer.y.value = explorer.y.max
    points = explorer.points
    chords = np.linalg.norm(np.diff(points, axis=0), axis=1)
    steps = {"uniform": np.ones_like(chords), "chord": chords, "centripetal": np.sqrt(chords)}
    knots = np.concatenate([[0.0], np.cumsum(steps[parametrization])])
    reference = CubicSpline(knots, points, bc_type="natural")
    drawn = line_points(explorer.artists.curve.curve)
    assert np.allclose(drawn, reference(np.linspace(knots[0], knots[-1], SAMPLES)), atol=1e-9)


def test_natural_spline_in_3d_is_edited_with_three_sliders():
    explorer = natural_spline_explorer(EXAMPLE_POINTS_3D, samples=SAMPLES, backend="static")
    assert explorer.z is not None
    explorer.index.value = 2
    for z in sweep(explorer.z):
        explorer.z.value = z
        assert np.isclose(explorer.points[2, 2], z)
    reference = CubicSpline(np.arange(len(explorer.points)), explorer.points, bc_type="natural")
    drawn = line_points(explorer.artists.curve.curve)
    assert drawn.shape == (SAMPLES, 3)
    assert np.allclose(drawn, reference(np.linspace(0, len(explorer.points) - 1, SAMPLES)))


# --------------------------------------------------------------------------- 7.3.2


def test_hermite_tangent_sliders_set_dp_i_and_only_two_segments_move():
    explorer = hermite_explorer(samples=SAMPLES + 1, backend="static")
    n = len(explorer.points) - 1
    assert explorer.catmull_rom.value and explorer.angle.disabled
    explorer.catmull_rom.value = False
    assert not explorer.angle.disabled
    i = 2
    explorer.index.value = i
    before = line_points(explorer.artists.curve.curve)
    for angle in sweep(explorer.angle, 5):
        explorer.angle.value = angle
    for length in sweep(explorer.length, 3)[1:]:
        explorer.length.value = length
    expected = explorer.length.value * np.array([np.cos(np.radians(explorer.angle.value)),
                                                 np.sin(np.radians(explorer.angle.value))])
    assert np.allclose(explorer.tangents[i], expected)
    quiver = explorer.artists.curve.tangents
    scale = explorer.artists.curve.tangent_scale
    assert np.allclose(np.column_stack([quiver.U, quiver.V])[i], scale * expected)
    after = line_points(explorer.artists.curve.curve)
    u = np.linspace(0, n, SAMPLES + 1)
    outside = (u < i - 1) | (u > i + 1)
    assert np.allclose(after[outside], before[outside])  # local control
    assert not np.allclose(after[~outside], before[~outside])
    reference = CubicHermiteSpline(np.arange(n + 1), explorer.points, explorer.tangents)
    assert np.allclose(after, reference(u), atol=1e-9)


def test_hermite_catmull_rom_toggle_takes_tangents_from_the_neighbours():
    explorer = hermite_explorer(samples=SAMPLES, catmull_rom=False,
                                tangents=np.ones((6, 2)), backend="static")
    explorer.catmull_rom.value = True
    P = explorer.points
    central = 0.5 * (P[2:] - P[:-2])
    assert np.allclose(explorer.tangents[1:-1], central)
    assert np.allclose(explorer.tangents[0], P[1] - P[0])
    explorer.index.value = 1
    explorer.y.value = 3.0  # moving a point re-derives the tangents
    assert np.allclose(explorer.tangents[2], 0.5 * (explorer.points[3] - explorer.points[1]))


def test_hermite_u_slider_shows_the_blend_of_eq_7_10():
    explorer = hermite_explorer(samples=SAMPLES, backend="static")
    n = len(explorer.points) - 1
    reference = CubicHermiteSpline(np.arange(n + 1), explorer.points, explorer.tangents)
    for u in sweep(explorer.u, 7):
        explorer.u.value = u
        assert np.allclose(line_points(explorer.artists.point)[0], reference(u))
        k = min(int(np.floor(u)), n - 1)
        lam = u - k
        h = np.array([2 * lam**3 - 3 * lam**2 + 1, -2 * lam**3 + 3 * lam**2,
                      lam**3 - 2 * lam**2 + lam, lam**3 - lam**2])
        assert np.allclose(explorer.artists.values.get_ydata(), h)
        assert np.allclose(explorer.artists.guide.get_xdata(), lam)
        assert f"segment k = {k}" in explorer.readout.value


# --------------------------------------------------------------------------- 7.4


def test_bezier_construction_follows_the_lambda_slider():
    explorer = bezier_explorer(samples=SAMPLES, backend="static")
    for lam in sweep(explorer.lam, 6):
        explorer.lam.value = lam
        levels = naive_de_casteljau(explorer.points, lam)
        drawn = explorer.artists.casteljau.levels
        assert len(drawn) == len(explorer.points) - 1 == explorer.curve.degree
        for line, level in zip(drawn, levels[1:]):
            assert np.allclose(line_points(line), level)
        assert np.allclose(line_points(explorer.artists.casteljau.point), levels[-1])
        traced = line_points(explorer.artists.casteljau.traced)
        assert np.allclose(traced[-1], levels[-1][0])


def test_bezier_degree_follows_added_and_removed_points():
    explorer = bezier_explorer(samples=SAMPLES, backend="static")
    start = len(explorer.points)
    explorer.add.click()
    explorer.add_point([7.0, 3.0])
    assert explorer.curve.degree == start + 1 == len(explorer.artists.casteljau.levels)
    assert f"degree n = {start + 1}" in explorer.degree.value
    assert explorer.index.max == start + 1 and explorer.index.value == start + 1
    assert np.allclose(line_points(explorer.artists.casteljau.curve)[-1], [7.0, 3.0])
    explorer.index.value = 0
    explorer.remove.click()  # P_0 goes: the curve now starts at the old P_1
    assert explorer.curve.degree == start
    assert np.allclose(line_points(explorer.artists.casteljau.curve)[0], explorer.points[0])
    while len(explorer.points) > 2:
        explorer.remove_point()
    assert explorer.error is None and explorer.curve.degree == 1
    explorer.remove.click()
    assert "at least 2 control points" in explorer.status.value
    assert explorer.curve.degree == 1
    explorer.lam.value = 0.25  # the next good change clears the message
    assert explorer.status.value == "" and explorer.error is None


def test_bezier_hull_toggle_and_vertices():
    explorer = bezier_explorer(samples=SAMPLES, backend="static")
    explorer.index.value = 2
    explorer.y.value = explorer.y.min  # P_2 moves inside: the hull changes
    hull = explorer.artists.hull
    assert set(hull.vertices) == set(ConvexHull(explorer.points).vertices)
    explorer.hull.value = False
    assert not hull.patch.get_visible()
    explorer.hull.value = True
    assert hull.patch.get_visible()


# --------------------------------------------------------------------------- 7.5


def scipy_basis(curve, lam):
    d = curve.order
    identity = np.eye(len(curve.control_points))
    return BSpline(curve.knots, identity, d - 1)(lam)


def test_bspline_order_slider_redraws_basis_and_curve():
    explorer = bspline_explorer(samples=SAMPLES, backend="static")
    count = len(explorer.points)
    for order in sweep(explorer.order, 10):
        explorer.order.value = order
        curve = explorer.curve
        assert curve.order == order
        lines = explorer.artists.basis.lines
        assert len(lines) == count
        lam = lines[0].get_xdata()
        assert np.allclose(np.column_stack([line.get_ydata() for line in lines]),
                           scipy_basis(curve, lam), atol=1e-9)
        drawn = line_points(explorer.artists.curve.curve)
        reference = BSpline(curve.knots, explorer.points, order - 1)
        assert np.allclose(drawn, reference(np.linspace(*curve.domain, SAMPLES)), atol=1e-9)


@pytest.mark.parametrize("kind", ["open-uniform", "uniform"])
def test_bspline_highlight_is_exactly_the_spans_p_i_affects(kind):
    explorer = bspline_explorer(samples=SAMPLES, backend="static")
    explorer.kind.value = kind
    for i in sweep(explorer.index, 20):
        explorer.index.value = i
        explorer.x.value = explorer.points[i, 0] + 0.1  # bands move with the point too
        curve = explorer.curve
        spans = curve.segments_affected_by(i)
        assert 1 <= len(spans) <= curve.order
        expected = [(curve.knots[j], curve.knots[j + 1]) for j in spans]
        highlight = explorer.artists.highlight
        assert np.allclose(highlight.intervals, expected)
        assert len(highlight.bands) == len(spans)
        for band, (a, b) in zip(highlight.bands, expected):
            assert np.allclose(line_points(band), curve(np.linspace(a, b, len(line_points(band)))))
        assert explorer.artists.basis.highlight == i


def test_bspline_knot_kinds_and_edited_knots():
    explorer = bspline_explorer(samples=SAMPLES, backend="static")
    assert explorer.knots.disabled
    explorer.kind.value = "uniform"
    assert np.allclose(parse_knots(explorer.knots.value), np.arange(len(explorer.points) + 4))
    explorer.kind.value = "edited"
    assert not explorer.knots.disabled
    knots = [0, 0, 0, 0, 1, 1, 2, 4, 5, 5, 5, 5]
    explorer.knots.value = ", ".join(map(str, knots))
    assert explorer.error is None
    assert np.allclose(explorer.curve.knots, knots)
    ticks = explorer.artists.basis.knot_values
    assert np.allclose(ticks, knots)
    drawn = line_points(explorer.artists.curve.curve)
    reference = BSpline(np.array(knots, float), explorer.points, 3)
    assert np.allclose(drawn, reference(np.linspace(0, 5, SAMPLES)), atol=1e-9)


@pytest.mark.parametrize("text, message", [
    ("0, 0, 0, 0, 3, 2, 4, 5, 5, 5, 5, 5", "non-decreasing"),
    ("0, 0, 0, 1, 2", "needs 12"),
    ("0, 0, x, 1", "not a number"),
    ("", "got nothing"),
])
def test_bspline_bad_knots_are_shown_in_the_status_line_and_change_nothing(text, message):
    explorer = bspline_explorer(samples=SAMPLES, backend="static")
    explorer.kind.value = "edited"
    curve, drawn = explorer.curve, line_points(explorer.artists.curve.curve)
    explorer.knots.value = text
    assert message in explorer.status.value and message in explorer.error
    assert "ValueError" in explorer.error
    assert explorer.curve is curve
    assert np.array_equal(line_points(explorer.artists.curve.curve), drawn)


def test_bspline_in_3d_moves_with_z():
    explorer = bspline_explorer(EXAMPLE_POINTS_3D, samples=SAMPLES, backend="static")
    explorer.index.value = 0
    explorer.z.value = 1.5
    assert np.allclose(line_points(explorer.artists.curve.curve)[0], explorer.points[0])
    assert np.isclose(explorer.points[0, 2], 1.5)


# --------------------------------------------------------------------------- bases


def test_basis_explorer_counts_functions_and_shows_partition_of_unity():
    explorer = basis_explorer(backend="static")
    for degree in sweep(explorer.degree, 3):
        explorer.degree.value = degree
        lines = explorer.artists.bernstein.lines
        assert len(lines) == degree + 1
        lam = lines[0].get_xdata()
        expected = np.column_stack([comb(degree, i) * lam**i * (1 - lam)**(degree - i)
                                    for i in range(degree + 1)])
        assert np.allclose(np.column_stack([line.get_ydata() for line in lines]), expected)
        assert np.allclose(explorer.artists.bernstein.sum.get_ydata(), 1.0)
    for count in sweep(explorer.n_control, 3):
        explorer.n_control.value = count
        assert explorer.order.max == count
        assert len(explorer.artists.bspline.lines) == count
        for kind in ("uniform", "open-uniform"):
            explorer.kind.value = kind
            assert np.allclose(explorer.artists.bspline.sum.get_ydata(), 1.0)
    explorer.n_control.value = 7
    for order in sweep(explorer.order, 3):
        explorer.order.value = order
        assert explorer.bspline.order == order
        values = np.column_stack([line.get_ydata() for line in explorer.artists.bspline.lines])
        assert np.allclose(values, scipy_basis(explorer.bspline,
                                               explorer.artists.bspline.lines[0].get_xdata()))
    for share in sweep(explorer.lam, 5):
        explorer.lam.value = share
        lo, hi = explorer.bspline.domain
        assert np.allclose(explorer.artists.guides[1].get_xdata(), lo + share * (hi - lo))
        assert explorer.readout.value.count("= 1.000000000000") == 2


# --------------------------------------------------------------------------- 7.4.3


def naive_surface(grid, nu, nv):
    m, n = grid.shape[0] - 1, grid.shape[1] - 1
    lam, gam = np.linspace(0, 1, nu), np.linspace(0, 1, nv)
    A = np.array([[comb(m, i) * t**i * (1 - t)**(m - i) for i in range(m + 1)] for t in lam])
    B = np.array([[comb(n, j) * t**j * (1 - t)**(n - j) for j in range(n + 1)] for t in gam])
    return np.einsum("ai,bj,ijk->abk", A, B, grid)


@pytest.mark.parametrize("example", ["hill", "vase"])
def test_surface_explorer_raises_one_point_and_the_patch_follows(example):
    explorer = bezier_surface_explorer(example=example, samples=(9, 7), backend="static")
    for i in sweep(explorer.row):
        explorer.row.value = i
        for j in sweep(explorer.col):
            explorer.col.value = j
            explorer.z.value = explorer.grid[i, j, 2] + 0.5
    explorer.row.value, explorer.col.value = 0, 0
    for z in sweep(explorer.z, 3):
        explorer.z.value = z
    explorer.x.value = explorer.x.max
    X, Y, Z = explorer.artists.surface.mesh
    expected = naive_surface(explorer.grid, 9, 7)
    assert np.allclose(np.stack([X, Y, Z], axis=-1), expected)
    assert np.allclose([X[0, 0], Y[0, 0], Z[0, 0]], explorer.grid[0, 0])  # corners interpolate
    assert np.allclose(line_points(explorer.artists.selected)[0], explorer.grid[0, 0])
    assert np.allclose(line_points(explorer.artists.surface.points), explorer.grid.reshape(-1, 3))


# --------------------------------------------------------------------------- fractals


def test_koch_depth_and_kind():
    explorer = koch_explorer(backend="static")
    for snowflake in (True, False):
        explorer.snowflake.value = snowflake
        for depth in sweep(explorer.depth, 9):
            explorer.depth.value = depth
            drawn = line_points(explorer.artists.fractal.artist)
            expected = (course.fractals.koch_snowflake(depth) if snowflake
                        else course.fractals.koch_curve(depth))
            assert np.allclose(drawn, expected)
            assert f"{(3 if snowflake else 1) * 4 ** depth:,} segments" in explorer.readout.value
    assert len(explorer.ax.lines) == 1  # the kind switch replaced the line, did not pile up


def test_sierpinski_depth():
    explorer = sierpinski_explorer(backend="static")
    for depth in sweep(explorer.depth, 10):
        explorer.depth.value = depth
        paths = explorer.artists.fractal.artist.get_paths()
        assert len(paths) == 3**depth
        expected = course.fractals.sierpinski_triangle(depth)
        assert np.allclose(paths[-1].vertices[:3], expected[-1])


def test_fern_number_of_points():
    explorer = fern_explorer(backend="static")
    assert not explorer.n_points.continuous_update
    for n in explorer.n_points.options[:5]:
        explorer.n_points.value = n
        drawn = line_points(explorer.artists.fractal.artist)
        assert np.array_equal(drawn, course.fractals.barnsley_fern(n, seed=explorer.seed.value))
    explorer.seed.value = 7
    assert np.array_equal(line_points(explorer.artists.fractal.artist),
                          course.fractals.barnsley_fern(explorer.n_points.value, seed=7))


def test_mountain_roughness():
    explorer = mountain_explorer(backend="static")
    for roughness in sweep(explorer.roughness, 5):
        explorer.roughness.value = roughness
        heights = explorer.artists.fractal.artist.get_ydata()
        expected = course.fractals.midpoint_displacement(explorer.depth.value,
                                                         roughness=roughness, seed=0)
        assert np.array_equal(heights, expected)
    for depth in sweep(explorer.depth, 4):
        explorer.depth.value = depth
        assert len(explorer.artists.fractal.artist.get_ydata()) == 2**depth + 1


def test_tree_angle_and_jitter():
    explorer = tree_explorer(backend="static")
    for angle in sweep(explorer.angle, 4):
        explorer.angle.value = angle
        for jitter in sweep(explorer.jitter, 3):
            explorer.jitter.value = jitter
            drawn = np.array(explorer.artists.fractal.artist.get_segments())
            expected = course.fractals.fractal_tree(explorer.depth.value, angle=angle,
                                                    ratio=explorer.ratio.value, jitter=jitter,
                                                    seed=explorer.seed.value)
            assert np.allclose(drawn, expected)
    assert "statistically" in explorer.readout.value
    explorer.jitter.value = 0.0
    assert "exactly" in explorer.readout.value
    explorer.depth.value = 3
    assert len(explorer.artists.fractal.artist.get_segments()) == 2**4 - 1


def test_terrain_image_and_fbm_profile_follow_every_slider():
    explorer = terrain_explorer(backend="static")
    sliders = (explorer.roughness, explorer.depth, explorer.hurst, explorer.seed)
    assert not any(slider.continuous_update for slider in sliders)
    image, line = explorer.artists.terrain.artist, explorer.artists.profile.artist
    relief = explorer.artists.terrain.fill  # the hill shading laid over the heights
    assert list(explorer.ax_terrain.images) == [image, relief]  # a top view, not 3-D

    def shows_terrain():
        expected = course.fractals.diamond_square(explorer.depth.value,
                                                  roughness=explorer.roughness.value,
                                                  seed=explorer.seed.value)
        drawn = np.asarray(image.get_array())
        assert drawn.shape == (2**explorer.depth.value + 1,) * 2
        assert np.array_equal(drawn, expected)
        assert np.allclose(image.get_clim(), (expected.min(), expected.max()))
        shading = np.asarray(relief.get_array())  # hill-shaded colours, lit from the NW
        assert shading.shape == drawn.shape + (3,)
        assert 0.0 <= shading.min() < shading.max() <= 1.0

    def shows_profile():
        expected = course.fractals.fractional_brownian_motion(explorer.n,
                                                              hurst=explorer.hurst.value,
                                                              seed=explorer.seed.value)
        assert np.array_equal(line.get_ydata(), expected)
        low, high = explorer.ax_profile.get_ylim()
        assert low <= expected.min() and expected.max() <= high  # the whole path is in view

    for roughness in sweep(explorer.roughness, 4):
        explorer.roughness.value = roughness
        for depth in sweep(explorer.depth, 9):
            explorer.depth.value = depth
            shows_terrain()
    profile = explorer.path
    assert f"{-np.log2(explorer.roughness.value):.2f}" in explorer.readout.value
    for hurst in sweep(explorer.hurst, 5):
        before, changed = explorer.computations, hurst != explorer.hurst.value
        explorer.hurst.value = hurst
        assert explorer.computations == before + changed  # the profile only
        shows_profile()
        assert f"H = {hurst:.2f}" in explorer.ax_profile.get_title()
    assert not np.array_equal(explorer.path, profile)
    for seed in sweep(explorer.seed, 3):
        before, changed = explorer.computations, seed != explorer.seed.value
        explorer.seed.value = seed
        assert explorer.computations == before + 2 * changed  # one seed, both panels
        shows_terrain()
        shows_profile()
    assert explorer.artists.terrain.artist is image and explorer.artists.profile.artist is line
    assert explorer.error is None


def test_inversion_shape_draws_exactly_a_grid():
    lo, hi, lines = (0.5, -0.5), (1.5, 0.5), 5
    shape = widgets.fractals.inversion_shape(lo, hi, lines)
    xs, ys = np.linspace(lo[0], hi[0], lines), np.linspace(lo[1], hi[1], lines)
    on_column = np.isclose(shape[:, :1], xs).any(axis=1)
    on_row = np.isclose(shape[:, 1:], ys).any(axis=1)
    assert np.all(on_column | on_row)
    steps = np.hypot(*np.diff(shape, axis=0).T)
    assert steps.max() <= 0.011 and steps.min() > 0  # dense, no repeated vertex
    for x in xs:  # every line of the grid is drawn from end to end
        assert np.allclose(np.ptp(shape[np.isclose(shape[:, 0], x), 1]), hi[1] - lo[1])
    for y in ys:
        assert np.allclose(np.ptp(shape[np.isclose(shape[:, 1], y), 0]), hi[0] - lo[0])


def test_apollonian_circles_are_the_gasket_and_the_inversion_is_exact():
    explorer = apollonian_explorer(backend="static")
    assert not explorer.depth.continuous_update and not explorer.radius.continuous_update
    circles = explorer.artists.gasket.artist
    for depth in sweep(explorer.depth, 9):
        explorer.depth.value = depth
        expected = course.fractals.apollonian_gasket(depth)
        assert len(circles.get_offsets()) == len(expected) == 2 * 3**depth + 2
        assert np.allclose(circles.get_offsets(), expected[:, :2])
        assert np.allclose(circles.get_widths(), 2 * np.abs(expected[:, 2]))  # diameters
        assert np.allclose(circles.get_heights(), 2 * np.abs(expected[:, 2]))
        assert f"{len(expected):,} circles" in explorer.ax_gasket.get_title()
    center = np.asarray(explorer.CENTER)
    shape = line_points(explorer.artists.shape.artist)
    assert np.array_equal(shape, explorer.shape)
    for radius in sweep(explorer.radius, 5):
        explorer.radius.value = radius
        image = line_points(explorer.artists.image.artist)
        assert np.allclose(image, course.fractals.invert_in_circle(shape, center, radius))
        # Naively, in complex numbers: p' = c + R**2 / conj(p - c).
        z, c = shape @ [1, 1j], complex(*center)
        naive = c + radius**2 / np.conj(z - c)
        assert np.allclose(image, np.column_stack([naive.real, naive.imag]))
        circle = line_points(explorer.artists.circle.artist)
        assert np.allclose(np.hypot(*(circle - center).T), radius)
        low, high = np.array([explorer.ax_inversion.get_xlim(), explorer.ax_inversion.get_ylim()]).T
        assert np.all(image.min(axis=0) >= low) and np.all(image.max(axis=0) <= high)
    assert explorer.artists.gasket.artist is circles and explorer.error is None
    # An error while handling a change is shown, not lost: a shape through the centre.
    explorer.shape = np.vstack([explorer.shape, center])
    explorer.radius.value = 1.0
    assert "ValueError" in explorer.error and "centre of inversion" in explorer.status.value


def test_julia_c_recomputes_once_per_change():
    explorer = julia_explorer(backend="static")
    assert not explorer.c_re.continuous_update and not explorer.c_im.continuous_update
    start = explorer.computations
    explorer.c_re.value, explorer.c_im.value = 0.0, 0.0
    assert explorer.computations == start + 2
    image = explorer.artists.fractal.artist.get_array()
    # c = 0: the filled Julia set is the unit disc (drawn black, i.e. masked).
    x, y = course.fractals.pixel_coordinates(*explorer.WINDOW, *explorer.size)
    inside = np.hypot(*np.meshgrid(x, y)) < 0.95
    assert np.all(np.ma.getmaskarray(image)[inside])
    assert not np.any(np.ma.getmaskarray(image)[np.hypot(*np.meshgrid(x, y)) > 1.05])


def test_mandelbrot_zoom_recomputes_exactly_once_per_change(monkeypatch):
    calls = []
    original = course.fractals.mandelbrot

    def counting(*args, **kwargs):
        calls.append(kwargs)
        return original(*args, **kwargs)

    # A point of the boundary, by bisection between a bounded and an escaping c.
    c_in, c_out = -0.1 + 0.0j, 0.5 + 0.6j
    for _ in range(45):
        mid = (c_in + c_out) / 2
        escaped = original((mid.real, mid.real + 1e-15), (mid.imag, mid.imag + 1e-15), 1, 1,
                           256)[0, 0] < 256
        c_in, c_out = (c_in, mid) if escaped else (mid, c_out)
    monkeypatch.setattr(course.fractals, "mandelbrot", counting)
    explorer = mandelbrot_explorer(center=(c_in.real, c_in.imag), max_iter=256, backend="static")
    assert len(calls) == 1 and explorer.computations == 1
    assert not explorer.zoom.continuous_update and not explorer.max_iter.continuous_update
    for k, zoom in enumerate([10.0, 1e3, 1e6], start=2):
        explorer.zoom.value = zoom
        assert len(calls) == k == explorer.computations
        xlim, ylim = explorer.window()
        assert np.isclose(xlim[1] - xlim[0], 2 * explorer.HALF_WIDTH / zoom)
        assert np.allclose(explorer.ax.get_xlim(), xlim)
        counts = explorer.counts
        # Infinite detail: at every zoom the view holds both the set and escaping points.
        assert (np.any(counts >= explorer.max_iter.value)
                and np.any(counts < explorer.max_iter.value))
    explorer.zoom_in.click()
    assert len(calls) == 5 and np.isclose(explorer.zoom.value, 4e6)
    explorer.pan["left"].click()
    assert len(calls) == 6
    explorer.set_view((-0.5, 0.0), 1.0)
    assert len(calls) == 7 and explorer.zoom.value == 1.0
    explorer.max_iter.value = 100
    assert len(calls) == 8 and calls[-1]["max_iter"] == 100


# --------------------------------------------------------------------------- machinery


def test_no_new_figure_is_created_per_update(monkeypatch):
    explorers = [natural_spline_explorer(samples=SAMPLES, backend="static"),
                 bspline_explorer(samples=SAMPLES, backend="static"),
                 bezier_explorer(samples=SAMPLES, backend="static"),
                 koch_explorer(backend="static"), terrain_explorer(backend="static"),
                 apollonian_explorer(backend="static")]
    made = []
    original = matplotlib.figure.Figure.__init__

    def counting(self, *args, **kwargs):
        made.append(self)
        original(self, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "__init__", counting)
    before = plt.get_fignums()
    natural, bspline, bezier, koch, terrain, apollonian = explorers
    natural.y.value = 1.0
    bspline.order.value = 3
    bspline.index.value = 4
    bezier.lam.value = 0.2
    bezier.add.click()
    koch.snowflake.value = False
    terrain.depth.value, terrain.hurst.value, terrain.seed.value = 5, 0.8, 4
    apollonian.depth.value, apollonian.radius.value = 3, 0.5
    assert made == [] and plt.get_fignums() == before
    assert all(e.redraws >= 1 for e in explorers)


def test_inline_backend_shows_a_fresh_png_after_every_update():
    explorer = bezier_explorer(samples=SAMPLES, backend="inline")
    assert explorer.mode == "inline" and plt.get_fignums() == []

    def png():
        (output,) = explorer.output.outputs
        assert output["output_type"] == "display_data"
        return base64.b64decode(output["data"]["image/png"])

    first = png()
    image = mpimg.imread(io.BytesIO(first))
    assert image.shape[0] > 100 and image[..., :3].std() > 0.01
    explorer.lam.value = 0.9
    second = png()
    assert second != first
    explorer.lam.value = 0.5
    third = png()
    # The same state draws the same picture: to the 8-bit rounding of the still layers the
    # frames are composited from (the legend, which prints λ, became a moving artist) ...
    a = mpimg.imread(io.BytesIO(first))
    b = mpimg.imread(io.BytesIO(third))
    assert a.shape == b.shape and np.abs(a - b).max() <= 2.5 / 255
    # ... and exactly, once the frames are drawn the same way.
    explorer.lam.value = 0.9
    assert png() == second or np.abs(mpimg.imread(io.BytesIO(png())) -
                                     mpimg.imread(io.BytesIO(second))).max() <= 2.5 / 255
    explorer.lam.value = 0.5
    assert png() == third


def test_errors_in_callbacks_reach_the_status_line():
    explorer = natural_spline_explorer(samples=SAMPLES, backend="static")
    explorer.parametrization.value = "chord"
    explorer.index.value = 1
    explorer.x.value, explorer.y.value = explorer.points[0]  # P_1 onto P_0: a zero chord
    assert explorer.error is not None and "ValueError" in explorer.status.value
    assert not np.allclose(explorer.points[1], explorer.points[0])  # the move was undone
    explorer.parametrization.value = "uniform"
    assert explorer.error is None and explorer.status.value == ""


def test_ipympl_backend_embeds_the_canvas_widget():
    script = (
        "import matplotlib; matplotlib.use('module://ipympl.backend_nbagg')\n"
        "import ipywidgets, matplotlib.pyplot as plt\n"
        "from course.widgets import bspline_explorer\n"
        "e = bspline_explorer(samples=100)\n"
        "assert e.mode == 'ipympl', e.mode\n"
        "assert isinstance(e.figure.canvas, ipywidgets.DOMWidget)\n"
        "assert e.figure.canvas in e.widget.children\n"
        "before = plt.get_fignums()\n"
        "e.order.value = 3; e.x.value = 1.0\n"
        "assert plt.get_fignums() == before == [e.figure.number]\n"
        "print('ok')\n"
    )
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                            timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "ok"


def test_gallery_registers_every_explorer():
    from course.gallery import GALLERY

    names = {entry.name for entry in GALLERY}
    expected = {"explorer-" + name.replace("_explorer", "").replace("_", "-")
                for name in EXPLORERS}
    assert expected <= names
    assert set(widgets.__all__) >= set(EXPLORERS)


def test_display_carries_a_static_picture_for_slides_and_viewers(monkeypatch):
    import base64

    import IPython.display

    from course.widgets import bezier_explorer

    shown = []
    monkeypatch.setattr(IPython.display, "display", lambda obj, raw=False, metadata=None:
                        shown.append((obj, raw, metadata)))
    explorer = bezier_explorer()
    explorer._ipython_display_()
    (data, raw, metadata), = shown
    assert raw and "application/vnd.jupyter.widget-view+json" in data
    assert base64.b64decode(data["image/png"]).startswith(b"\x89PNG")
    assert metadata is None  # Agg: the picture is shown as it is

    shown.clear()
    inline = bezier_explorer(backend="inline")
    inline._ipython_display_()
    (data, raw, metadata), = shown
    png = base64.b64decode(data["image/png"])
    width, height = inline.figure.get_size_inches() * 100  # CSS pixels at 100 dpi
    assert metadata == {"image/png": {"width": round(width), "height": round(height)}}
    picture = mpimg.imread(io.BytesIO(png))  # retina: twice the pixels it is shown at
    assert picture.shape[:2] == (round(2 * height), round(2 * width))


# --------------------------------------------------------------------------- browser sliders


def browser_snap(slider, value):
    """What a browser's slider (noUiSlider) shows for ``value``: the nearest grid value.

    The grid is ``min, min + step, ...`` up to ``max``; this walks it, independently of
    the formula in :class:`course.widgets._base.SnapEchoes`.
    """
    grid = slider.min + slider.step * np.arange(int((slider.max - slider.min) / slider.step) + 1)
    return float(grid[np.argmin(np.abs(grid - value))])


def echo(slider, value):
    """Do what the front end does on receiving ``value``: send back its snapped value."""
    slider.value = browser_snap(slider, value)


def test_a_slider_echo_on_display_does_not_move_the_selected_point():
    explorer = bezier_explorer(samples=SAMPLES, backend="static")
    before, redraws = explorer.points.copy(), explorer.redraws
    x0 = explorer.x.value
    assert browser_snap(explorer.x, x0) != x0  # P_0 = (0, 0) lies off the sliders' grid
    echo(explorer.x, x0)
    echo(explorer.y, explorer.y.value)
    assert np.array_equal(explorer.points, before) and explorer.redraws == redraws
    # The student's smallest move, one step from where the handle stands, is a move.
    explorer.x.value = browser_snap(explorer.x, x0) + explorer.x.step
    assert np.isclose(explorer.points[0, 0], browser_snap(explorer.x, x0) + explorer.x.step)
    assert np.array_equal(explorer.points[1:], before[1:])


def test_late_echoes_of_moves_do_not_pull_the_point_back():
    explorer = bezier_explorer(samples=SAMPLES, backend="static")
    explorer.index.value = 2
    path = explorer.points[2] + np.linspace(0.1, 1.3, 7)[:, None] * [1.0, 0.6]
    sent = []
    for xy in path:  # moves made in code; the kernel sends each position to the sliders
        explorer.move_point(2, xy, redraw=False)
        sent.append((explorer.x.value, explorer.y.value))
    for x, y in sent:  # the browser's echoes arrive afterwards, in order
        echo(explorer.x, x)
        echo(explorer.y, y)
    assert np.allclose(explorer.points[2], path[-1], atol=1e-12)
    assert np.allclose(explorer.curve.control_points, explorer.points)


def test_an_echo_of_a_tangent_angle_keeps_catmull_rom_on():
    explorer = hermite_explorer(samples=SAMPLES, backend="static")
    explorer.index.value = 2
    tangents = explorer.tangents.copy()
    assert explorer.catmull_rom.value
    assert browser_snap(explorer.angle, explorer.angle.value) != explorer.angle.value
    echo(explorer.angle, explorer.angle.value)
    echo(explorer.length, explorer.length.value)
    assert explorer.catmull_rom.value and np.array_equal(explorer.tangents, tangents)


def test_a_mouse_drag_on_a_matplotlib_explorer_moves_nothing():
    """The matplotlib explorers move points with sliders only; the browser ones drag."""
    from matplotlib.backend_bases import MouseEvent

    explorer = bezier_explorer(samples=SAMPLES, backend="static")
    ax, canvas = explorer.ax, explorer.figure.canvas
    before = explorer.points.copy()
    for name, xy in (("button_press_event", before[1]), ("motion_notify_event", before[1] + 0.5),
                     ("button_release_event", before[1] + 0.8)):
        x, y = ax.transData.transform(xy)
        canvas.callbacks.process(name, MouseEvent(name, canvas, x, y, button=1))
    assert np.array_equal(explorer.points, before) and explorer.index.value == 0


def test_mandelbrot_explorer_max_iter_follows_the_zoom_until_set_by_hand():
    from course.fractals.escape_time import zoom_max_iter

    explorer = mandelbrot_explorer(center=(-0.745, 0.113), zoom=10.0, backend="static")
    assert explorer.auto_iter.value and explorer.max_iter.value == zoom_max_iter(10.0)
    assert explorer.supersample == 2
    explorer.zoom.value = 4000.0
    assert explorer.max_iter.value == zoom_max_iter(4000.0) >= 1500
    assert explorer.computations == 2, "following the zoom must not compute a second image"
    explorer.max_iter.value = 600          # by hand: the explorer stops following
    assert not explorer.auto_iter.value and explorer.computations == 3
    explorer.zoom.value = 1e5
    assert explorer.max_iter.value == 600
    explorer.auto_iter.value = True        # and follows again
    assert explorer.max_iter.value == zoom_max_iter(1e5)
    assert explorer.computations == 5
