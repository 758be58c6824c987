"""course.plotting: every figure shows the model's own numbers, on the axes it was given."""

import matplotlib

matplotlib.use("Agg")

import subprocess  # noqa: E402
import sys  # noqa: E402
from math import comb  # noqa: E402

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from scipy.interpolate import BSpline  # noqa: E402
from scipy.spatial import ConvexHull  # noqa: E402

from course import plotting  # noqa: E402
from course.bezier import BezierCurve  # noqa: E402
from course.bezier_surface import BezierSurface  # noqa: E402
from course.bspline import BSplineCurve  # noqa: E402
from course.curve import Curve  # noqa: E402
from course.hermite import HermiteSpline, cardinal_tangents  # noqa: E402
from course.hull import convex_hull, convex_hull_3d  # noqa: E402
from course.natural import NaturalSpline  # noqa: E402
from course.plotting import (  # noqa: E402
    plot_basis,
    plot_box_counting,
    plot_control_graph,
    plot_convex_hull,
    plot_curve,
    plot_de_casteljau,
    plot_escape_time,
    plot_fractal,
    plot_fractal_circles,
    plot_fractal_intervals,
    plot_fractal_points,
    plot_fractal_polyline,
    plot_fractal_segments,
    plot_fractal_triangles,
    plot_height_field,
    plot_highlight,
    plot_surface,
)

POINTS_2D = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.0], [7.0, 3.0]])
POINTS_3D = np.array([[2.0, 0.0, 0.0], [0.0, 2.0, 0.8], [-2.0, 0.0, 1.6], [0.0, -2.0, 2.4],
                      [2.0, 0.0, 3.2]])


@pytest.fixture(autouse=True)
def _no_show_and_close(monkeypatch):
    """plt.show must never be called, and each test starts and ends without figures."""
    def refuse(*args, **kwargs):
        raise AssertionError("plotting called plt.show()")

    monkeypatch.setattr(plt, "show", refuse)
    plt.close("all")
    yield
    plt.close("all")


def axes(dim=2):
    fig = plt.figure()
    return fig.add_subplot(projection="3d") if dim == 3 else fig.add_subplot()


def line_points(line):
    """Read a line back independently of course.plotting.line_points."""
    if hasattr(line, "get_data_3d"):
        return np.column_stack(line.get_data_3d())
    return np.column_stack(line.get_data())


def test_line_points_reads_back_set_line_points():
    line2 = axes().plot([0, 1], [0, 1])[0]
    plotting.set_line_points(line2, POINTS_2D)
    np.testing.assert_allclose(plotting.line_points(line2), POINTS_2D)
    line3 = axes(3).plot([0, 1], [0, 1], [0, 1])[0]
    plotting.set_line_points(line3, POINTS_3D)
    np.testing.assert_allclose(plotting.line_points(line3), POINTS_3D)
    np.testing.assert_allclose(line_points(line3), POINTS_3D)


def make_curve(kind, points):
    if kind == "natural":
        return NaturalSpline(points)
    if kind == "hermite":
        return HermiteSpline(points, cardinal_tangents(points))
    if kind == "bezier":
        return BezierCurve(points)
    return BSplineCurve(points, order=4)


def domain_of(curve):
    return curve.domain


CURVE_KINDS = ["natural", "hermite", "bezier", "bspline"]


# --------------------------------------------------------------------------- plot_curve

@pytest.mark.parametrize("kind", CURVE_KINDS)
@pytest.mark.parametrize("points", [POINTS_2D, POINTS_3D], ids=["2d", "3d"])
def test_plot_curve_draws_the_model_on_the_given_axes(kind, points):
    curve = make_curve(kind, points)
    ax = axes(points.shape[1])
    figures = plt.get_fignums()
    artists = plot_curve(curve, ax=ax, samples=123)
    assert plt.get_fignums() == figures
    assert artists.ax is ax and artists.curve.axes is ax
    lo, hi = domain_of(curve)
    lam = np.linspace(lo, hi, 123)
    np.testing.assert_allclose(artists.lam, lam)
    np.testing.assert_allclose(line_points(artists.curve), curve(lam), atol=1e-12)
    np.testing.assert_allclose(line_points(artists.points), points)
    np.testing.assert_allclose(line_points(artists.graph), points)
    assert len(artists.labels) == len(points)
    assert [t.get_text() for t in artists.labels] == [f"$P_{{{i}}}$" for i in range(len(points))]


@pytest.mark.parametrize("dim", [2, 3])
def test_plot_curve_without_ax_makes_one_figure_of_the_right_kind(dim):
    points = POINTS_2D if dim == 2 else POINTS_3D
    artists = plot_curve(BSplineCurve(points, order=3))
    assert len(plt.get_fignums()) == 1
    assert (artists.ax.name == "3d") == (dim == 3)
    if dim == 2:
        assert artists.ax.get_aspect() == 1.0  # equal aspect for geometry


def test_plot_curve_draws_2d_points_in_the_plane_z0_of_a_3d_axes():
    curve = BezierCurve(POINTS_2D)
    artists = plot_curve(curve, ax=axes(3), samples=50)
    drawn = line_points(artists.curve)
    np.testing.assert_allclose(drawn[:, :2], curve(np.linspace(0, 1, 50)))
    np.testing.assert_array_equal(drawn[:, 2], 0.0)


def test_hermite_tangent_arrows_are_the_tangents_scaled():
    tangents = cardinal_tangents(POINTS_2D)
    artists = plot_curve(HermiteSpline(POINTS_2D, tangents), ax=axes(), tangent_scale=0.5)
    quiver = artists.tangents
    np.testing.assert_allclose(quiver.get_offsets(), POINTS_2D)
    np.testing.assert_allclose(np.column_stack([quiver.U, quiver.V]), 0.5 * tangents)
    assert plot_curve(BezierCurve(POINTS_2D), ax=axes()).tangents is None


def projected(ax, points):
    """Points (m, 3) as the 3-D axes shows them: projected with the public proj3d API."""
    from mpl_toolkits.mplot3d import proj3d

    points = np.asarray(points, dtype=float).reshape(-1, 3)
    x, y, _ = proj3d.proj_transform(points[:, 0], points[:, 1], points[:, 2], ax.get_proj())
    return np.column_stack([x, y])


def drawn_2d(ax, collection):
    """What a 3-D collection put on the canvas: after a draw, its projected 2-D segments."""
    ax.figure.canvas.draw()
    return [np.asarray(segment) for segment in collection.get_segments()]


def test_hermite_tangents_in_3d():
    tangents = cardinal_tangents(POINTS_3D)
    ax = axes(3)
    artists = plot_curve(HermiteSpline(POINTS_3D, tangents), ax=ax)
    shafts = drawn_2d(ax, artists.tangents)[:len(POINTS_3D)]  # then the arrow heads
    for shaft, start, tip in zip(shafts, projected(ax, POINTS_3D),
                                 projected(ax, POINTS_3D + tangents / 3)):
        ends = sorted(map(tuple, shaft))
        np.testing.assert_allclose(ends, sorted([tuple(start), tuple(tip)]), atol=1e-9)


class Circle(Curve):
    """A curve kind the plotting code has never heard of: a circle, without control points."""

    def __init__(self):
        super().__init__(dim=2, domain=(0.0, 2 * np.pi), degree=0)

    def _evaluate(self, lam, nu):
        angle = lam + nu * np.pi / 2  # d/dλ (cos λ, sin λ) turns the vector by 90°
        return np.column_stack([np.cos(angle), np.sin(angle)])


class QuadraticSpline(Curve):
    """Another new kind: a uniform quadratic B-spline written from scratch, with control
    points, knots and a ``basis`` method (the protocol of basis figures)."""

    def __init__(self, points):
        points = np.asarray(points, dtype=float)
        self.knots = np.arange(len(points) + 3, dtype=float)
        super().__init__(dim=points.shape[1], domain=(2.0, float(len(points))), degree=2,
                         control_points=points)

    def basis(self, lam):
        lam = np.asarray(lam, dtype=float)
        values = np.zeros((lam.size, len(self.control_points)))
        for i in range(len(self.control_points)):
            s = lam - i
            values[:, i] = np.where((s >= 0) & (s < 1), s**2 / 2, 0.0) + \
                np.where((s >= 1) & (s < 2), (-2 * s**2 + 6 * s - 3) / 2, 0.0) + \
                np.where((s >= 2) & (s <= 3), (3 - s) ** 2 / 2, 0.0)
        return values

    def _evaluate(self, lam, nu):
        if nu:
            raise NotImplementedError("only points in this test")
        return self.basis(lam) @ self.control_points


def test_a_curve_kind_plotting_never_heard_of_plots_without_new_code():
    circle = Circle()
    artists = plot_curve(circle, ax=axes(), samples=64)
    lam = np.linspace(0, 2 * np.pi, 64)
    np.testing.assert_allclose(line_points(artists.curve), np.column_stack([np.cos(lam),
                                                                            np.sin(lam)]))
    assert artists.points is None and artists.graph is None and artists.tangents is None

    spline = QuadraticSpline(POINTS_2D)
    ax = axes()
    drawn = plot_curve(spline, ax=ax, samples=50)
    np.testing.assert_allclose(line_points(drawn.curve), spline(np.linspace(2, 6, 50)))
    np.testing.assert_allclose(line_points(drawn.points), POINTS_2D)
    assert len(drawn.labels) == len(POINTS_2D)
    # Its spans by index (its own knots), its hull, its basis with the knots marked.
    band = plot_highlight(spline, [3], ax=ax, samples=9).bands[0]
    np.testing.assert_allclose(line_points(band), spline(np.linspace(3, 4, 9)))
    hull = plot_convex_hull(spline, ax=axes())
    assert set(hull.vertices) == set(ConvexHull(POINTS_2D).vertices)
    basis = plot_basis(spline, ax=axes(), samples=41)
    assert basis.kind == "basis" and len(basis.lines) == len(POINTS_2D)
    assert [line.get_label() for line in basis.lines][:2] == ["$b_{0}$", "$b_{1}$"]
    lam = np.linspace(2, 6, 41)
    for i, line in enumerate(basis.lines):  # SciPy's B-spline of degree 2 on the same knots
        expected = BSpline(spline.knots, np.eye(len(POINTS_2D))[i], 2)(lam)
        np.testing.assert_allclose(line.get_ydata(), expected, atol=1e-12)
    np.testing.assert_allclose(basis.sum.get_ydata(), 1.0, atol=1e-12)
    np.testing.assert_allclose(basis.knots.get_xdata(), spline.knots[2:7])


@pytest.mark.parametrize("dim", [2, 3])
def test_curve_update_moves_the_same_artists(dim):
    points = POINTS_2D if dim == 2 else POINTS_3D
    artists = plot_curve(BSplineCurve(points, order=4), ax=axes(dim), samples=80)
    line = artists.curve
    moved = points.copy()
    moved[2] += 1.5
    new = BSplineCurve(moved, order=4)
    artists.update(new)
    assert artists.curve is line
    np.testing.assert_allclose(line_points(line), new(np.linspace(*new.domain, 80)))
    np.testing.assert_allclose(line_points(artists.points), moved)
    np.testing.assert_allclose(line_points(artists.graph), moved)


def test_hermite_update_moves_the_arrows():
    tangents = cardinal_tangents(POINTS_2D)
    artists = plot_curve(HermiteSpline(POINTS_2D, tangents), ax=axes())
    artists.update(HermiteSpline(POINTS_2D, 2 * tangents))
    np.testing.assert_allclose(np.column_stack([artists.tangents.U, artists.tangents.V]),
                               2 * tangents / 3)


def test_plot_curve_options_hide_the_control_graph():
    artists = plot_curve(BezierCurve(POINTS_2D), ax=axes(), control_graph=False, labels=False)
    assert not artists.graph.get_visible() and artists.points.get_visible()
    assert artists.labels == []


@pytest.mark.parametrize("bad, error, word", [
    (5, TypeError, "curve"),
    ("bezier", TypeError, "curve"),
    (lambda lam: lam, TypeError, "Curve"),
])
def test_plot_curve_refuses_what_is_not_a_curve(bad, error, word):
    with pytest.raises(error, match=word):
        plot_curve(bad, ax=axes())


def test_plot_curve_bad_arguments_name_themselves():
    curve = BezierCurve(POINTS_3D)
    with pytest.raises(ValueError, match="ax"):
        plot_curve(curve, ax=axes(2))
    with pytest.raises(TypeError, match="ax"):
        plot_curve(curve, ax="axes")
    with pytest.raises(ValueError, match="samples"):
        plot_curve(curve, samples=1)
    with pytest.raises(TypeError, match="samples"):
        plot_curve(curve, samples=2.5)
    with pytest.raises(TypeError, match="tangents"):
        plot_curve(curve, ax=axes(3), tangents=True)

    class Flat(Curve):  # a broken curve kind: returns bare parameters, not points
        def __init__(self):
            super().__init__(dim=2, domain=(0.0, 1.0), degree=1)

        def __call__(self, lam, nu=0):
            return np.asarray(lam)

    with pytest.raises(ValueError, match="rows"):
        plot_curve(Flat(), ax=axes())


# --------------------------------------------------------------------------- control graph

@pytest.mark.parametrize("points", [POINTS_2D, POINTS_3D], ids=["2d", "3d"])
def test_plot_control_graph(points):
    ax = axes(points.shape[1])
    figures = plt.get_fignums()
    artists = plot_control_graph(points, ax=ax)
    assert plt.get_fignums() == figures
    np.testing.assert_allclose(line_points(artists.graph), points)
    np.testing.assert_allclose(line_points(artists.points), points)
    assert artists.graph.get_linestyle() != artists.points.get_linestyle()
    moved = points + 1.0
    artists.update(moved)
    np.testing.assert_allclose(line_points(artists.graph), moved)
    if points.shape[1] == 2:
        np.testing.assert_allclose([t.xy for t in artists.labels], moved)


@pytest.mark.parametrize("bad, error", [
    (np.zeros((4, 4)), ValueError),
    (np.zeros(5), ValueError),
    ([[0, 0], [1, np.nan]], ValueError),
    ([["a", "b"]], TypeError),
    ("points", TypeError),
])
def test_plot_control_graph_bad_points(bad, error):
    with pytest.raises(error, match="points"):
        plot_control_graph(bad, ax=axes())


def test_many_points_are_not_labelled_by_default():
    points = np.column_stack([np.arange(20.0), np.sin(np.arange(20.0))])
    assert plot_control_graph(points, ax=axes()).labels == []
    assert len(plot_control_graph(points, ax=axes(), labels=True).labels) == 20


# --------------------------------------------------------------------------- highlight

def test_highlight_draws_the_spans_a_control_point_moves():
    points = np.vstack([POINTS_2D, [[8.5, 1.0], [10.0, 2.5]]])
    curve = BSplineCurve(points, order=4)
    ax = axes()
    plot_curve(curve, ax=ax)
    spans = curve.segments_affected_by(2)
    artists = plot_highlight(curve, spans, ax=ax, samples=30)
    assert len(artists.bands) == len(spans)
    for band, j in zip(artists.bands, spans):
        lam = np.linspace(curve.knots[j], curve.knots[j + 1], 30)
        np.testing.assert_allclose(line_points(band), curve(lam))
    artists.update(curve, curve.segments_affected_by(0))
    assert len(artists.bands) == len(curve.segments_affected_by(0))


def test_highlight_update_moves_the_same_bands_when_their_number_stays():
    points = np.vstack([POINTS_2D, [[8.5, 1.0], [10.0, 2.5]]])
    curve = BSplineCurve(points, order=4)
    ax = axes()
    artists = plot_highlight(curve, curve.segments_affected_by(3), ax=ax, samples=20)
    bands = list(artists.bands)
    moved = BSplineCurve(points + [0.0, 1.0], order=4)
    spans = moved.segments_affected_by(4)
    assert len(spans) == len(bands)
    artists.update(moved, spans)
    assert artists.bands == bands and len(ax.lines) == len(bands)  # same artists, no new ones
    for band, j in zip(artists.bands, spans):
        lam = np.linspace(moved.knots[j], moved.knots[j + 1], 20)
        np.testing.assert_allclose(line_points(band), moved(lam))


def test_highlight_accepts_parameter_pairs_and_refuses_bad_spans():
    curve = BezierCurve(POINTS_2D)
    artists = plot_highlight(curve, [(0.2, 0.4)], ax=axes(), samples=10)
    np.testing.assert_allclose(line_points(artists.bands[0]), curve(np.linspace(0.2, 0.4, 10)))
    with pytest.raises(TypeError, match="knots"):
        plot_highlight(curve, [1], ax=axes())
    bspline = BSplineCurve(POINTS_2D, order=4)
    with pytest.raises(ValueError, match="spans"):
        plot_highlight(bspline, [0], ax=axes())  # an empty span at the clamped start
    with pytest.raises(ValueError, match="spans"):
        plot_highlight(curve, [(0.5, 0.1)], ax=axes())


# --------------------------------------------------------------------------- basis

def bernstein(i, n, lam):
    return comb(n, i) * lam**i * (1 - lam) ** (n - i)


@pytest.mark.parametrize("n", [1, 3, 6])
def test_plot_basis_draws_the_bernstein_polynomials(n):
    curve = BezierCurve(np.column_stack([np.arange(n + 1.0), np.ones(n + 1)]))
    ax = axes()
    figures = plt.get_fignums()
    artists = plot_basis(curve, ax=ax, samples=101)
    assert plt.get_fignums() == figures
    assert len(artists.lines) == n + 1
    lam = np.linspace(0, 1, 101)
    for i, line in enumerate(artists.lines):
        x, y = line.get_data()
        np.testing.assert_allclose(x, lam)
        np.testing.assert_allclose(y, bernstein(i, n, lam), atol=1e-13)
        assert line.get_label() == f"$BZ_{{{i},{n}}}$"
    np.testing.assert_allclose(artists.sum.get_ydata(), 1.0)
    assert artists.knots is None


@pytest.mark.parametrize("order, knots", [
    (2, "open-uniform"), (3, "uniform"), (4, "open-uniform"),
    (4, [0, 0, 0, 0, 1, 1, 2, 3, 3, 3, 3]),
])
def test_plot_basis_draws_the_bspline_basis_and_marks_the_knots(order, knots):
    points = np.column_stack([np.arange(7.0), np.zeros(7)])
    curve = BSplineCurve(points, order=order, knots=knots)
    artists = plot_basis(curve, ax=axes(), samples=201)
    assert len(artists.lines) == len(points)
    lam = np.linspace(*curve.domain, 201)
    for i, line in enumerate(artists.lines):
        # SciPy: the curve with coefficient 1 at P_i and 0 elsewhere is B_{i,d} itself.
        expected = BSpline(curve.knots, np.eye(len(points))[i], order - 1)(lam)
        np.testing.assert_allclose(line.get_ydata(), expected, atol=1e-12)
        assert line.get_label() == f"$B_{{{i},{order}}}$"
    np.testing.assert_allclose(artists.sum.get_ydata(), 1.0, atol=1e-12)
    lo, hi = curve.domain
    inside = curve.knots[(curve.knots >= lo) & (curve.knots <= hi)]
    np.testing.assert_allclose(artists.knots.get_xdata(), inside)
    repeated = {float(v) for v, c in zip(*np.unique(inside, return_counts=True)) if c > 1}
    assert len(artists.multiplicity) == len(repeated)


def test_plot_basis_draws_the_hermite_blending_functions():
    lam = np.linspace(0, 1, 50)
    expected = [2 * lam**3 - 3 * lam**2 + 1, -2 * lam**3 + 3 * lam**2,
                lam**3 - 2 * lam**2 + lam, lam**3 - lam**2]  # the rows of M_H (eq. 7.10)
    for source in ("hermite", HermiteSpline(POINTS_2D, cardinal_tangents(POINTS_2D))):
        artists = plot_basis(source, ax=axes(), samples=50)
        assert len(artists.lines) == 4 and artists.sum is None
        for line, values in zip(artists.lines, expected):
            np.testing.assert_allclose(line.get_ydata(), values, atol=1e-13)


def test_basis_update_follows_the_number_of_functions_and_the_order():
    points = np.column_stack([np.arange(6.0), np.zeros(6)])
    ax = axes()
    artists = plot_basis(BSplineCurve(points, order=3), ax=ax, highlight=1)
    more = BSplineCurve(np.vstack([points, [[6.0, 0.0], [7.0, 0.0]]]), order=4)
    artists.update(more)
    assert len(artists.lines) == 8
    assert sum(line in ax.lines for line in artists.lines) == 8
    assert artists.lines[0].get_label() == "$B_{0,4}$"
    np.testing.assert_allclose(artists.knots.get_xdata(), more.knots)
    fewer = BezierCurve(points[:3])
    artists.update(fewer, highlight=None)
    assert len(artists.lines) == 3 and artists.knots is None and artists.fill is None
    assert len([line for line in ax.lines if line.get_label().startswith("$B")]) == 3


def test_plot_basis_bad_input():
    with pytest.raises(TypeError, match="curve_or_basis"):
        plot_basis(NaturalSpline(POINTS_2D), ax=axes())
    with pytest.raises(TypeError, match="curve_or_basis"):
        plot_basis("bernstein", ax=axes())
    with pytest.raises(ValueError, match="highlight"):
        plot_basis(BezierCurve(POINTS_2D), ax=axes(), highlight=6)
    with pytest.raises(ValueError, match="ax"):
        plot_basis(BezierCurve(POINTS_2D), ax=axes(3))


# --------------------------------------------------------------------------- de Casteljau

def naive_levels(points, lam):
    levels = [np.asarray(points, float)]
    while len(levels[-1]) > 1:
        p = levels[-1]
        levels.append(np.array([(1 - lam) * p[i] + lam * p[i + 1] for i in range(len(p) - 1)]))
    return levels


@pytest.mark.parametrize("points", [POINTS_2D, POINTS_3D], ids=["2d", "3d"])
@pytest.mark.parametrize("lam", [0.0, 0.3, 1.0])
def test_plot_de_casteljau_draws_every_level(points, lam):
    curve = BezierCurve(points)
    ax = axes(points.shape[1])
    figures = plt.get_fignums()
    artists = plot_de_casteljau(curve, lam, ax=ax)
    assert plt.get_fignums() == figures
    n = len(points) - 1
    assert len(artists.levels) == n
    expected = naive_levels(points, lam)
    for line, level in zip(artists.levels, expected[1:]):
        np.testing.assert_allclose(line_points(line), level, atol=1e-12)
    np.testing.assert_allclose(line_points(artists.point)[0], curve(lam), atol=1e-12)
    np.testing.assert_allclose(line_points(artists.graph), points)
    np.testing.assert_allclose(line_points(artists.traced)[-1], curve(lam), atol=1e-12)


def test_de_casteljau_update():
    curve = BezierCurve(POINTS_2D)
    artists = plot_de_casteljau(curve, 0.2, ax=axes())
    artists.update(curve, 0.8)
    for line, level in zip(artists.levels, naive_levels(POINTS_2D, 0.8)[1:]):
        np.testing.assert_allclose(line_points(line), level, atol=1e-12)
    ax = artists.ax
    artists.update(BezierCurve(POINTS_2D[:4]), 0.5)  # a point removed: degree 3
    assert len(artists.levels) == 3
    for line, level in zip(artists.levels, naive_levels(POINTS_2D[:4], 0.5)[1:]):
        np.testing.assert_allclose(line_points(line), level, atol=1e-12)
        assert line in ax.lines
    assert len(artists.labels) == 4
    construction = [line for line in ax.lines if line.get_marker() == "o"]
    assert len(construction) == 1 + 3  # the control points and the three levels


def test_de_casteljau_legend_follows_lam():
    curve = BezierCurve(POINTS_2D)
    artists = plot_de_casteljau(curve, 0.25, ax=axes())
    legend = artists.ax.get_legend()
    assert legend is not None
    before = [text.get_text() for text in legend.get_texts()]
    assert any("0.25" in text for text in before)
    artists.update(curve, 0.75)
    after = [text.get_text() for text in artists.ax.get_legend().get_texts()]
    assert any("0.75" in text for text in after) and not any("0.25" in text for text in after)


def test_de_casteljau_of_degree_zero_is_just_the_point():
    artists = plot_de_casteljau(BezierCurve([[1.0, 2.0]]), 0.5, ax=axes())
    assert artists.levels == []
    np.testing.assert_allclose(line_points(artists.point), [[1.0, 2.0]])


@pytest.mark.parametrize("lam, error", [(-0.1, ValueError), (1.5, ValueError),
                                        (np.nan, ValueError), ([0.2, 0.3], ValueError),
                                        ("half", TypeError)])
def test_plot_de_casteljau_refuses_lam_outside_the_domain(lam, error):
    with pytest.raises(error, match="lam"):
        plot_de_casteljau(BezierCurve(POINTS_2D), lam, ax=axes())


def test_plot_de_casteljau_needs_a_bezier_curve():
    with pytest.raises(TypeError, match="BezierCurve"):
        plot_de_casteljau(BSplineCurve(POINTS_2D), 0.5, ax=axes())


# --------------------------------------------------------------------------- convex hull

def assert_convex_and_containing(points, hull):
    corners = points[hull]
    edges = np.roll(corners, -1, axis=0) - corners
    to_next = np.roll(edges, -1, axis=0)
    turns = edges[:, 0] * to_next[:, 1] - edges[:, 1] * to_next[:, 0]
    assert np.all(turns > 0)  # counter-clockwise and strictly convex
    for a, edge in zip(corners, edges):
        rel = points - a
        assert np.all(edge[0] * rel[:, 1] - edge[1] * rel[:, 0] >= -1e-9)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(3, 60))
def test_convex_hull_matches_scipy(seed, n):
    points = np.random.default_rng(seed).normal(size=(n, 2))
    hull = convex_hull(points)
    assert set(hull) == set(ConvexHull(points).vertices)
    assert_convex_and_containing(points, hull)


def test_convex_hull_degenerate_cases():
    np.testing.assert_array_equal(convex_hull([[1.0, 1.0]]), [0])
    assert set(convex_hull([[0, 0], [1, 1], [2, 2], [3, 3]])) == {0, 3}
    assert len(convex_hull([[0, 0], [0, 0], [1, 0]])) == 2
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0], [0.5, 0.5]])
    assert set(convex_hull(square)) == {0, 1, 2, 3}  # collinear and inner points dropped
    with pytest.raises(ValueError, match="points"):
        convex_hull(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="points"):
        convex_hull(np.zeros((0, 2)))


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(4, 30))
def test_convex_hull_3d_matches_scipy(seed, n):
    points = np.random.default_rng(seed).normal(size=(n, 3))
    faces = convex_hull_3d(points)
    reference = ConvexHull(points)
    assert set(np.concatenate(faces)) == set(reference.vertices)
    assert len(faces) == len(reference.simplices)  # general position: all triangles
    for face in faces:
        a, b, c = points[face[:3]]
        normal = np.cross(b - a, c - a)
        side = (points - a) @ normal
        assert np.all(side <= 1e-9) or np.all(side >= -1e-9)


def test_convex_hull_3d_merges_coplanar_points_and_limits_size():
    cube = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    faces = convex_hull_3d(np.vstack([cube, [[0.5, 0.5, 0.5]]]))
    assert len(faces) == 6 and all(len(face) == 4 for face in faces)
    with pytest.raises(ValueError, match="points"):
        convex_hull_3d(np.random.default_rng(0).normal(size=(81, 3)))


def test_plot_convex_hull_2d_and_3d():
    rng = np.random.default_rng(3)
    points = rng.normal(size=(30, 2))
    ax = axes()
    figures = plt.get_fignums()
    artists = plot_convex_hull(points, ax=ax)
    assert plt.get_fignums() == figures
    drawn = artists.patch.get_xy()
    np.testing.assert_allclose(drawn[:-1], points[convex_hull(points)])  # closed polygon
    moved = points * 2
    artists.update(moved)
    np.testing.assert_allclose(artists.patch.get_xy()[:-1], moved[convex_hull(moved)])

    artists3 = plot_convex_hull(POINTS_3D, ax=axes(3))
    assert len(artists3.vertices) == len(ConvexHull(POINTS_3D).simplices)
    curve = BezierCurve(POINTS_2D)
    from_curve = plot_convex_hull(curve, ax=axes())
    assert set(from_curve.vertices) == set(ConvexHull(POINTS_2D).vertices)


# --------------------------------------------------------------------------- surface

def test_plot_surface_draws_the_mesh_and_the_control_net():
    rng = np.random.default_rng(1)
    u, v = np.meshgrid(np.arange(4.0), np.arange(3.0), indexing="ij")
    grid = np.stack([u, v, rng.normal(size=u.shape)], axis=-1)
    surface = BezierSurface(grid)
    ax = axes(3)
    figures = plt.get_fignums()
    artists = plot_surface(surface, ax=ax, samples=(12, 9))
    assert plt.get_fignums() == figures
    for drawn, expected in zip(artists.mesh, surface.mesh(12, 9)):
        np.testing.assert_allclose(drawn, expected)
    # What is on the canvas (public API: the projected paths after a draw): one quad per
    # mesh cell (stride 1 draws every quad), and every corner is a projected mesh point.
    ax.figure.canvas.draw()
    paths = artists.surface.get_paths()
    assert len(paths) == 11 * 8
    mesh_points = projected(ax, np.column_stack([m.ravel() for m in surface.mesh(12, 9)]))
    corners = np.concatenate([path.vertices[:4] for path in paths])
    distance = np.abs(corners[:, None, :] - mesh_points[None, :, :]).max(axis=2).min(axis=1)
    assert distance.max() < 1e-9
    rows_and_columns = [*grid, *grid.transpose(1, 0, 2)]
    net = drawn_2d(ax, artists.net)
    assert len(net) == len(rows_and_columns)
    for segment, expected in zip(net, rows_and_columns):
        np.testing.assert_allclose(segment, projected(ax, expected), atol=1e-9)
    np.testing.assert_allclose(line_points(artists.points), grid.reshape(-1, 3))

    grid2 = grid.copy()
    grid2[1, 1, 2] += 3.0
    moved = BezierSurface(grid2)
    artists.update(moved)
    np.testing.assert_allclose(artists.mesh[2], moved.mesh(12, 9)[2])
    np.testing.assert_allclose(line_points(artists.points), grid2.reshape(-1, 3))
    assert artists.surface in ax.collections


def test_plot_surface_makes_a_3d_axes_and_refuses_bad_input():
    grid = np.random.default_rng(0).normal(size=(3, 3, 3))
    artists = plot_surface(BezierSurface(grid))
    assert artists.ax.name == "3d"
    with pytest.raises(ValueError, match="ax"):
        plot_surface(BezierSurface(grid), ax=axes(2))
    with pytest.raises(TypeError, match="surface"):
        plot_surface(BezierCurve(POINTS_3D), ax=axes(3))
    with pytest.raises(ValueError, match="samples"):
        plot_surface(BezierSurface(grid), ax=axes(3), samples=5)
    with pytest.raises(ValueError, match="samples"):
        plot_surface(BezierSurface(grid), ax=axes(3), samples=(1, 5))
    with pytest.raises(ValueError, match="surface"):
        plot_surface(BezierSurface(grid[:, :, :2]), ax=axes(3))


# --------------------------------------------------------------------------- fractals

def test_fractal_points_and_polylines_show_the_generators_output():
    from course.fractals import barnsley_fern, koch_curve, koch_snowflake

    ax = axes()
    figures = plt.get_fignums()
    fern = barnsley_fern(5000, seed=1)
    artists = plot_fractal_points(fern, ax=ax)
    np.testing.assert_allclose(line_points(artists.artist), fern)
    artists.update(barnsley_fern(2000, seed=2))
    np.testing.assert_allclose(line_points(artists.artist), barnsley_fern(2000, seed=2))

    koch = koch_curve(3)
    polyline = plot_fractal_polyline(koch, ax=axes())
    np.testing.assert_allclose(line_points(polyline.artist), koch)
    assert polyline.fill is None
    snowflake = plot_fractal_polyline(koch_snowflake(2), ax=axes())
    assert snowflake.fill is not None  # the returned polyline is closed: shade it
    snowflake.update(koch_snowflake(3))
    np.testing.assert_allclose(line_points(snowflake.artist), koch_snowflake(3))
    closed = plot_fractal_polyline(koch, ax=axes(), closed=True)
    np.testing.assert_allclose(line_points(closed.artist)[-1], koch[0])
    assert len(plt.get_fignums()) == len(figures) + 3


def test_fractal_segments_triangles_intervals_circles():
    from course.fractals import apollonian_gasket, cantor_set, fractal_tree, sierpinski_triangle

    tree = fractal_tree(5, jitter=0.2, seed=3)
    artists = plot_fractal_segments(tree, ax=axes())
    np.testing.assert_allclose(np.array(artists.artist.get_segments()), tree)
    widths = artists.artist.get_linewidths()
    levels = [widths[2**k - 1:2**(k + 1) - 1] for k in range(6)]
    assert all(max(deeper) <= min(upper) for upper, deeper in zip(levels, levels[1:]))
    assert widths[0] == max(widths)  # the trunk is the widest
    artists.update(fractal_tree(3))
    assert len(artists.artist.get_segments()) == len(fractal_tree(3))

    triangles = sierpinski_triangle(3)
    drawn = plot_fractal_triangles(triangles, ax=axes())
    paths = drawn.artist.get_paths()
    assert len(paths) == 27
    np.testing.assert_allclose(paths[5].vertices[:3], triangles[5])

    levels = [cantor_set(k) for k in range(4)]
    cantor = plot_fractal_intervals(levels, ax=axes())
    segments = np.array(cantor.artist.get_segments())
    np.testing.assert_allclose(segments[:, :, 0], np.concatenate(levels))
    np.testing.assert_allclose(segments[-8:, 0, 1], -3.0)  # depth 3 on row 3

    circles = apollonian_gasket(2)
    gasket = plot_fractal_circles(circles, ax=axes())
    np.testing.assert_allclose(gasket.artist.get_offsets(), circles[:, :2])
    gasket.update(apollonian_gasket(1))
    assert len(gasket.artist.get_offsets()) == len(apollonian_gasket(1))


def test_height_fields_profile_terrain_surface_and_image():
    from course.fractals import diamond_square, midpoint_displacement

    heights = midpoint_displacement(6, roughness=0.5, seed=4)
    profile = plot_height_field(heights, ax=axes())
    np.testing.assert_allclose(profile.artist.get_ydata(), heights)
    np.testing.assert_allclose(profile.artist.get_xdata(), np.linspace(0, 1, len(heights)))
    other = midpoint_displacement(6, roughness=0.5, seed=5)
    profile.update(other)
    np.testing.assert_allclose(profile.artist.get_ydata(), other)

    terrain = diamond_square(4, roughness=0.5, seed=4)
    image = plot_height_field(terrain, ax=axes())
    assert image.kind == "terrain"
    np.testing.assert_allclose(image.artist.get_array(), terrain)
    surface = plot_height_field(terrain)
    assert surface.ax.name == "3d"
    surface.update(diamond_square(4, roughness=0.5, seed=6))
    assert surface.artist in surface.ax.collections
    with pytest.raises(ValueError, match="heights"):
        plot_height_field(np.zeros((2, 2, 2)), ax=axes())
    with pytest.raises(ValueError, match="view"):
        plot_height_field(terrain, ax=axes(), view="side")


def test_profile_update_rescales_to_taller_heights():
    from course.fractals import midpoint_displacement

    low = midpoint_displacement(6, roughness=0.3, seed=1)
    high = 50 * midpoint_displacement(6, roughness=1.0, seed=1)
    profile = plot_height_field(low, ax=axes())
    profile.update(high)
    bottom, top = profile.ax.get_ylim()
    assert bottom <= high.min() and top >= high.max()


def test_escape_time_image_shows_the_counts_with_the_set_masked():
    from course.fractals import mandelbrot

    xlim, ylim = (-2.0, 0.6), (-1.3, 1.3)
    counts = mandelbrot(xlim, ylim, 40, 30, max_iter=50)
    ax = axes()
    figures = plt.get_fignums()
    artists = plot_escape_time(counts, xlim, ylim, ax=ax, max_iter=50)
    assert plt.get_fignums() == figures
    data = artists.artist.get_array()
    np.testing.assert_array_equal(data.mask, counts >= 50)
    np.testing.assert_allclose(data.data[~data.mask], counts[counts < 50])
    # Pixel centres sit at linspace(*xlim, width), as the generator computed them.
    x0, x1, y0, y1 = artists.artist.get_extent()
    dx = (xlim[1] - xlim[0]) / 39
    assert np.isclose(x0, xlim[0] - dx / 2) and np.isclose(x1, xlim[1] + dx / 2)
    assert ax.get_xlim() == pytest.approx(xlim)
    zoom = ((-0.8, -0.7), (0.05, 0.15))
    artists.update(mandelbrot(*zoom, 40, 30, max_iter=50), xlim=zoom[0], ylim=zoom[1])
    assert ax.get_xlim() == pytest.approx(zoom[0])
    with pytest.raises(ValueError, match="counts"):
        plot_escape_time(np.zeros(5), ax=axes())
    with pytest.raises(ValueError, match="xlim"):
        plot_escape_time(counts, (1.0, 0.0), ylim, ax=axes())


def test_plot_fractal_draws_the_kind_it_is_told():
    from course.fractals import fractal_tree, koch_curve, sierpinski_triangle

    assert plot_fractal(koch_curve(2), "polyline", ax=axes()).kind == "polyline"
    assert plot_fractal(fractal_tree(3), "segments", ax=axes()).kind == "segments"
    assert len(plot_fractal(sierpinski_triangle(2), "triangles", ax=axes()).artist.get_paths()) == 9
    assert plot_fractal(np.arange(9.0), "profile", ax=axes()).kind == "profile"
    assert plot_fractal(np.ones((5, 5)), "terrain", ax=axes()).kind == "terrain"
    assert plot_fractal(np.ones((5, 5)), kind="escape", ax=axes()).kind == "escape"
    with pytest.raises(ValueError, match="kind"):
        plot_fractal(koch_curve(1), kind="spiral", ax=axes())
    with pytest.raises(ValueError, match="kind"):
        plot_fractal(np.ones((5, 5)), None, ax=axes())
    with pytest.raises(TypeError):
        plot_fractal(koch_curve(1), ax=axes())  # the kind is never guessed
    with pytest.raises(ValueError, match="profile"):
        plot_fractal(np.ones((5, 5)), "profile", ax=axes())
    with pytest.raises(ValueError, match="terrain"):
        plot_fractal(np.arange(9.0), "terrain", ax=axes())


def test_chaos_game_points_are_drawn_as_points_not_joined():
    """Issue 12: plot_fractal(chaos_game(5000)) used to join the random points by a line."""
    from course.fractals import chaos_game

    points = chaos_game(5000, seed=2)
    artists = plot_fractal(points, "points", ax=axes())
    assert artists.artist.get_linestyle() in ("None", "none", "")
    assert artists.artist.get_marker() not in (None, "None", "none", "")
    np.testing.assert_allclose(line_points(artists.artist), points)
    joined = plot_fractal(points, "polyline", ax=axes())  # said explicitly: a polyline
    assert joined.artist.get_linestyle() == "-"


def test_plot_box_counting_fits_the_slope():
    scales = 0.5 ** np.arange(2, 8)
    counts = 3.0 * scales ** -1.5
    data, fit = plot_box_counting(scales, counts, ax=axes())
    np.testing.assert_allclose(data.get_xdata(), np.log(1 / scales))
    slope = np.diff(fit.get_ydata()) / np.diff(fit.get_xdata())
    np.testing.assert_allclose(slope, 1.5)
    from course.fractals import box_counting_dimension, koch_curve

    result = box_counting_dimension(koch_curve(6))
    data, fit = plot_box_counting(result, ax=axes())
    np.testing.assert_allclose(np.exp(data.get_ydata()), result.counts)
    with pytest.raises(ValueError, match="scales"):
        plot_box_counting([0.5], [2.0], ax=axes())


# --------------------------------------------------------------------------- style, imports

def test_style_is_a_copy_with_overrides():
    kwargs = plotting.style("curve", linewidth=9)
    assert kwargs["linewidth"] == 9
    assert plotting.ROLE_STYLES["curve"]["linewidth"] != 9
    with pytest.raises(ValueError, match="role"):
        plotting.style("sparkles")


def _palette_or_tint_or_grey(color):
    """True if ``color`` is an Okabe-Ito colour, one of them mixed with white, or a grey."""
    from matplotlib.colors import to_rgb

    rgb = np.array(to_rgb(color))
    if np.ptp(rgb) < 1e-9:
        return True  # a neutral grey
    for base in plotting.OKABE_ITO.values():
        base = np.array(to_rgb(base))
        if np.allclose(base, 1.0):
            continue
        share = np.dot(1.0 - rgb, 1.0 - base) / np.dot(1.0 - base, 1.0 - base)
        if 0.0 < share <= 1.0 and np.allclose(1.0 - share * (1.0 - base), rgb, atol=2.5 / 255):
            return True
    return False


def test_every_role_colour_is_from_the_palette_a_tint_of_it_or_grey():
    palette = {c.lower() for c in plotting.OKABE_ITO.values()}
    for role in ("curve", "control_points", "construction", "point", "tangent"):
        assert plotting.ROLE_STYLES[role]["color"].lower() in palette
    for role, spec in plotting.ROLE_STYLES.items():
        for key in ("color", "facecolor", "edgecolor", "markeredgecolor"):
            value = spec.get(key)
            if isinstance(value, str) and value.startswith("#") and len(value) == 7:
                assert _palette_or_tint_or_grey(value), (role, key, value)
    assert not _palette_or_tint_or_grey("#123456")  # the check can fail
    # Nothing is faded by alpha but the shading layers (basis fill, hill shading, surface).
    faded = {role for role, spec in plotting.ROLE_STYLES.items() if "alpha" in spec}
    assert faded <= {"basis_highlight", "surface", "hull_3d"}
    # The neutral roles are grey and distinct from each other and from the basis colours.
    neutral = [plotting.ROLE_STYLES[r]["color"] for r in ("cursor", "knots", "sum")]
    assert len(set(neutral)) == 3 and all(_palette_or_tint_or_grey(c) for c in neutral)
    assert not set(neutral) & set(plotting.BASIS_COLORS)
    assert "#000000" not in {c.upper() for c in plotting.BASIS_COLORS}


def test_import_course_does_not_import_matplotlib():
    code = ("import sys, course, course.plotting; "
            "assert 'matplotlib' not in sys.modules, 'matplotlib imported'")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_plot_curve_samples_a_chord_parametrized_spline_over_its_knots():
    curve = NaturalSpline(POINTS_2D, parametrization="chord")
    artists = plot_curve(curve, ax=axes(), samples=77)
    np.testing.assert_allclose(artists.lam, np.linspace(curve.knots[0], curve.knots[-1], 77))
    np.testing.assert_allclose(line_points(artists.curve)[[0, -1]], POINTS_2D[[0, -1]],
                               atol=1e-12)


def test_3d_hull_update_and_bad_hull_input():
    artists = plot_convex_hull(POINTS_3D, ax=axes(3))
    moved = POINTS_3D * [1.0, 1.0, 3.0]
    artists.update(moved)
    assert len(artists.vertices) == len(ConvexHull(moved).simplices)
    with pytest.raises(TypeError, match="points"):
        plot_convex_hull(lambda lam: lam, ax=axes())
    with pytest.raises(ValueError, match="points"):
        plot_convex_hull(np.zeros((3, 4)), ax=axes())


def test_plot_fractal_draws_levels_of_intervals():
    from course.fractals import cantor_set

    artists = plot_fractal([cantor_set(k) for k in range(3)], "intervals", ax=axes())
    assert artists.kind == "intervals"
    assert len(artists.artist.get_segments()) == 1 + 2 + 4


def test_every_public_name_imports_from_course_plotting_and_modules_stay_small():
    import pathlib

    names = plotting.__all__
    assert {"plot_curve", "plot_basis", "plot_de_casteljau", "plot_convex_hull", "plot_surface",
            "plot_fractal", "plot_escape_time", "plot_height_field", "style", "ROLE_STYLES",
            "line_points", "set_line_points", "FRACTAL_KINDS"} <= set(names)
    for name in names:
        assert getattr(plotting, name) is not None, name
    package = pathlib.Path(plotting.__file__).parent
    modules = sorted(package.glob("*.py"))
    assert len(modules) >= 8  # style, axes, curves, basis, constructions, surfaces, fractals
    for path in modules:
        assert len(path.read_text().splitlines()) < 800, path.name
    assert not (package.parent / "plotting.py").exists()


def test_hulls_and_example_points_live_outside_plotting():
    from course import examples, hull

    assert hull.convex_hull is convex_hull
    assert not hasattr(plotting, "convex_hull") and not hasattr(plotting, "EXAMPLE_POINTS")
    assert examples.EXAMPLE_POINTS.shape == (6, 2) and examples.EXAMPLE_POINTS_3D.shape[1] == 3
    with pytest.raises(ValueError):
        examples.EXAMPLE_POINTS[0, 0] = 9.0  # shared data are read-only


# --------------------------------------------------------------------------- visual language

def _relative_luminance(color):
    from matplotlib.colors import to_rgb

    rgb = np.array(to_rgb(color))
    linear = np.where(rgb <= 0.03928, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    return float(linear @ [0.2126, 0.7152, 0.0722])


def _contrast_on_white(color):
    return 1.05 / (_relative_luminance(color) + 0.05)


def test_de_casteljau_levels_have_their_own_hue_thinning_and_the_tangent_stands_out():
    points = np.array([[0, 0], [1, 2], [3, 2.5], [4, 0.5], [6, 1], [7, 3.0]])
    curve = BezierCurve(points)
    lam = 0.4
    artists = plot_de_casteljau(curve, lam, ax=axes())
    construction, tangent = artists.levels[:-2], artists.levels[-2]
    colours = [line.get_color() for line in construction]
    assert len(set(colours)) == len(colours) == 3  # levels 1..3 of degree 5, one hue each
    widths = [line.get_linewidth() for line in construction]
    assert widths == sorted(widths, reverse=True) and widths[0] > widths[-1]
    assert tangent.get_color() == plotting.ROLE_STYLES["tangent"]["color"]
    assert tangent.get_linewidth() > max(widths)
    # The emphasised segment is the tangent: P(λ) on it, along dP/dλ (central difference).
    a, b = line_points(tangent)
    h = 1e-6
    velocity = (curve(lam + h) - curve(lam - h)) / (2 * h)
    direction = (b - a) / np.linalg.norm(b - a)
    cross = direction[0] * velocity[1] - direction[1] * velocity[0]
    assert abs(cross) < 1e-6 * np.linalg.norm(velocity)
    np.testing.assert_allclose(a + lam * (b - a), curve(lam), atol=1e-12)
    assert artists.curve.get_alpha() in (None, 1.0)  # the untraced part: a tint, not alpha


def test_de_boor_and_de_casteljau_draw_their_pyramids_alike():
    """One level-drawing helper: the same roles for the faded and traced curve, the
    levels and P(λ), whichever construction (the de Boor curve was alpha-faded once)."""
    from course.plotting.nurbs import plot_de_boor

    points = np.array([[0, 0], [1, 2], [3, 2.5], [4, 0.5], [6, 1], [7, 3.0]])
    casteljau = plot_de_casteljau(BezierCurve(points[:4]), 0.4, ax=axes())
    boor = plot_de_boor(BSplineCurve(points, order=4), 2.2, ax=axes())
    for artists in (casteljau, boor):
        assert artists.curve.get_alpha() in (None, 1.0)
        assert artists.curve.get_color() == plotting.ROLE_STYLES["faded_curve"]["color"]
        assert artists.traced.get_color() == plotting.ROLE_STYLES["curve"]["color"]
        assert artists.point is artists.levels[-1]
    assert [line.get_color() for line in casteljau.levels] == \
        [line.get_color() for line in boor.levels]  # degree 3 and order 4: three levels each
    boor.update(BSplineCurve(points, order=4), 1.5)
    assert "1.50" in boor.point.get_label()
    np.testing.assert_allclose(line_points(boor.traced)[-1],
                               BSplineCurve(points, order=4)(1.5), atol=1e-12)


def test_basis_functions_are_named_on_the_curves_and_the_others_are_grey():
    points = np.column_stack([np.arange(8.0), np.zeros(8)])
    ax = axes()
    artists = plot_basis(BSplineCurve(points, order=4), ax=ax, highlight=3)
    assert ax.get_legend() is None  # no eight-entry legend
    assert [t.get_text() for t in artists.names] == [f"$B_{{{i},4}}$" for i in range(8)]
    for i, (line, name) in enumerate(zip(artists.lines, artists.names)):
        x, y = name.xy
        assert np.isclose(y, np.max(line.get_ydata()))  # at the function's peak
        if i == 3:
            assert line.get_color() == plotting.BASIS_COLORS[3]
        else:  # grey, not faded
            assert line.get_color() == plotting.ROLE_STYLES["basis_muted"]["color"]
            assert line.get_alpha() in (None, 1.0)
    assert artists.sum_name is not None and "= 1" in artists.sum_name.get_text()
    knots, total = artists.knots.get_color(), artists.sum.get_color()
    assert knots != total and knots not in plotting.BASIS_COLORS
    assert all(c.upper() != "#000000" for c in (knots, total))
    artists.update(BSplineCurve(points, order=4), highlight=None)  # all in colour again
    assert [line.get_color() for line in artists.lines] == \
        [plotting.basis_style(i)[0] for i in range(8)]


def test_3d_curves_have_a_floor_shadow_drop_lines_and_a_box_in_their_proportions():
    curve = BSplineCurve(POINTS_3D, order=4)
    ax = axes(3)
    artists = plot_curve(curve, ax=ax, samples=60)
    shadow = line_points(artists.shadow)
    drawn = line_points(artists.curve)
    np.testing.assert_allclose(shadow[:, :2], drawn[:, :2])
    np.testing.assert_allclose(shadow[:, 2], min(drawn[:, 2].min(), POINTS_3D[:, 2].min()))
    assert len(drawn_2d(ax, artists.drops)) == len(POINTS_3D)
    limits = np.array([ax.get_xlim3d(), ax.get_ylim3d(), ax.get_zlim3d()])
    extents = limits[:, 1] - limits[:, 0]
    box = np.asarray(ax.get_box_aspect())
    np.testing.assert_allclose(box / box.max(), extents / extents.max(), rtol=1e-6)
    lo, hi = POINTS_3D.min(axis=0), POINTS_3D.max(axis=0)
    assert np.all(limits[:, 0] <= lo) and np.all(limits[:, 1] >= hi)
    assert np.all(extents <= 1.35 * np.maximum(hi - lo, 0.2 * (hi - lo).max()))  # tight
    moved = POINTS_3D - [0.0, 0.0, 1.0]
    artists.update(BSplineCurve(moved, order=4))
    assert np.isclose(line_points(artists.shadow)[0, 2], moved[:, 2].min())


def test_point_labels_clear_the_marker_and_the_selection_ring():
    ax = axes()
    artists = plot_control_graph(POINTS_2D, ax=ax)
    fig = ax.figure
    fig.canvas.draw()
    ring = plotting.ROLE_STYLES["selection"]["markersize"] / 2 * fig.dpi / 72  # radius, px
    renderer = fig.canvas.get_renderer()
    for text, point in zip(artists.labels, POINTS_2D):
        box = text.get_window_extent(renderer)
        cx, cy = ax.transData.transform(point)
        nearest_x = min(max(cx, box.x0), box.x1)
        nearest_y = min(max(cy, box.y0), box.y1)
        assert np.hypot(nearest_x - cx, nearest_y - cy) >= ring, text.get_text()


def test_course_type_sizes_and_saved_resolution():
    plot_curve(BezierCurve(POINTS_2D), ax=axes())
    rc = matplotlib.rcParams
    assert rc["font.size"] == 13 and rc["legend.fontsize"] == 11 and rc["savefig.dpi"] == 200


def test_figure_height_follows_the_data_aspect():
    from course.plotting import fit_figure_height

    fig = plt.figure(figsize=(7.0, 6.0), layout="constrained")  # the wave is 7 wide, 3 tall
    ax = fig.add_subplot()
    plot_curve(BezierCurve(POINTS_2D), ax=ax, legend=False)
    fig.draw_without_rendering()
    before = ax.get_position(original=False).height / ax.get_position(original=True).height
    assert before < 0.7  # the empty bands above and below the equal-aspect box
    height = fit_figure_height(fig)
    assert height < 4.0
    fig.draw_without_rendering()
    given, shown = ax.get_position(original=True), ax.get_position(original=False)
    assert shown.height >= 0.95 * given.height and shown.width >= 0.95 * given.width


def test_tree_twigs_stay_dark_and_the_terrain_map_is_uniform_without_sea():
    from matplotlib.colors import to_hex

    from course.fractals import fractal_tree
    from course.plotting.styles import colormap

    artists = plot_fractal_segments(fractal_tree(9), ax=axes())
    colours = artists.artist.to_rgba(artists.artist.get_array())
    assert min(_contrast_on_white(to_hex(c)) for c in colours) >= 4.5
    earth = colormap(plotting.ROLE_STYLES["terrain"]["cmap"])
    rgb = earth(np.linspace(0, 1, 64))[:, :3]
    # CIE L* (lightness) rises evenly: perceptually uniform in lightness.
    y = np.array([_relative_luminance(to_hex(c)) for c in rgb])
    lightness = np.where(y > 0.008856, 116 * np.cbrt(y) - 16, 903.3 * y)
    steps = np.diff(lightness)
    assert np.all(steps > 0) and steps.max() < 2.0 * steps.min()
    assert np.all(rgb[:, 2] <= np.maximum(rgb[:, 0], rgb[:, 1]) + 1e-9)  # never blue: no sea


def test_escape_time_equalisation_is_clipped_at_a_high_percentile():
    from course.plotting.fractals import EQUALIZE_CLIP, _equalizing_norm

    assert 0.99 <= EQUALIZE_CLIP < 1.0
    values = np.concatenate([np.linspace(1.0, 100.0, 9990), np.full(10, 1e6)])  # 0.1 % outliers
    norm = _equalizing_norm(np.ma.masked_array(values, mask=np.zeros(values.size, bool)))
    mapped = np.ma.getdata(norm(values))
    assert mapped[-1] == pytest.approx(1.0)
    # The outliers do not stretch the map: count 100 already reaches the top colour...
    assert norm(np.array([100.0]))[0] == pytest.approx(1.0, abs=0.01)
    # ... and the bulk is spread evenly (the median in the middle).
    assert norm(np.array([np.median(values)]))[0] == pytest.approx(0.5, abs=0.02)


def test_escape_time_distance_shading_darkens_pixels_next_to_the_set():
    from course.fractals import mandelbrot

    xlim, ylim = (-0.76, -0.73), (0.1, 0.125)
    counts, distance = mandelbrot(xlim, ylim, 60, 50, 800, smooth=True, distance=True)
    ax = axes()
    artists = plot_escape_time(counts, xlim, ylim, ax=ax, max_iter=800, distance=distance)
    alpha = artists.fill.get_array()[..., 3]
    pixel = (xlim[1] - xlim[0]) / 59
    near = (counts < 800) & (distance < 0.5 * pixel)
    far = (counts < 800) & (distance > 3 * pixel)
    assert near.any() and far.any()
    assert np.all(alpha[far] == 0.0) and np.all(alpha[near] > 0.3)
    assert np.all(alpha[counts >= 800] == 0.0)  # the set keeps its own colour
    counts2, distance2 = mandelbrot((-0.75, -0.74), (0.11, 0.118), 60, 50, 800, smooth=True,
                                    distance=True)
    artists.update(counts2, xlim=(-0.75, -0.74), ylim=(0.11, 0.118), distance=distance2)
    assert not np.array_equal(artists.fill.get_array()[..., 3], alpha)
    with pytest.raises(ValueError, match="distance must have the shape of counts"):
        plot_escape_time(counts, xlim, ylim, ax=axes(), max_iter=800, distance=distance[:5])


def test_a_short_3d_axis_gets_few_ticks_so_its_labels_do_not_collide():
    """A tall patch (1 wide, 6 high) in a box of its proportions: the short x and y axes
    carry few ticks, the long z axis more (the vase's x and y labels ran together)."""
    lam = np.linspace(0.0, 1.0, 3)
    grid = np.array([[[x, y, 6.0 * x * y + 3.0 * y] for y in lam] for x in lam])
    ax = axes(3)
    plotting.plot_surface(BezierSurface(grid), ax=ax, legend=False)

    def shown(axis, lo, hi):
        return [t for t in axis.get_major_locator()() if lo - 1e-9 <= t <= hi + 1e-9]

    x_ticks = shown(ax.xaxis, *ax.get_xlim())
    z_ticks = shown(ax.zaxis, *ax.get_zlim())
    assert 2 <= len(x_ticks) <= 4, x_ticks
    assert len(z_ticks) >= len(x_ticks) + 2, (x_ticks, z_ticks)
