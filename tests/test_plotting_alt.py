"""Every figure says what it shows: descriptions recorded by the plotting functions."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from course import fractals, plotting  # noqa: E402
from course.bezier import BezierCurve  # noqa: E402
from course.bezier_surface import BezierSurface  # noqa: E402
from course.bspline import BSplineCurve  # noqa: E402
from course.fitting import fit_bspline  # noqa: E402
from course.nurbs import NURBSCurve, circle  # noqa: E402
from course.plotting.describe import description, install_alt_text  # noqa: E402

CUBIC = BezierCurve([[0, 0], [1, 2], [3, 2], [4, 0]])
SPLINE = BSplineCurve([[0, 0], [1, 2], [2, -1], [3, 2], [4, 0], [5, 1]], order=4)
NURBS = NURBSCurve([[0, 0], [1, 2], [2, -1], [3, 2], [4, 0], [5, 1]], np.ones(6), order=4)
T = np.linspace(0, 1, 40)
DATA = np.column_stack([T, np.sin(6 * T)])
GRID = np.array([[[i, j, np.sin(i + j)] for j in range(4)] for i in range(4)], dtype=float)
LINE3 = np.column_stack([np.cos(T * 6), np.sin(T * 6), T])
FRAME_N = np.column_stack([-np.cos(T * 6), -np.sin(T * 6), 0 * T])
FRAME_B = np.cross(np.gradient(LINE3, axis=0), FRAME_N)
FRAME_B /= np.linalg.norm(FRAME_B, axis=1)[:, None]

#: function name -> (call, words the description must contain)
CASES = {
    "plot_curve": (lambda: plotting.plot_curve(CUBIC), ["cubic Bézier curve", "4 control points",
                                                       "control graph"]),
    "plot_control_graph": (lambda: plotting.plot_control_graph(CUBIC.control_points),
                           ["4 control points", "control graph"]),
    "plot_highlight": (lambda: plotting.plot_highlight(SPLINE, [3]), ["highlighted span"]),
    "plot_de_casteljau": (lambda: plotting.plot_de_casteljau(CUBIC, 0.4),
                          ["cubic Bézier", "de Casteljau", "λ = 0.40", "3 levels", "P(λ)"]),
    "plot_convex_hull": (lambda: plotting.plot_convex_hull(CUBIC.control_points),
                         ["convex hull of 4 points"]),
    "plot_basis": (lambda: plotting.plot_basis(CUBIC), ["4 Bernstein polynomials", "sum"]),
    "plot_surface": (lambda: plotting.plot_surface(BezierSurface(GRID)),
                     ["bicubic Bézier surface", "4 × 4 control points"]),
    "plot_shaded_surface": (lambda: plotting.plot_shaded_surface(BezierSurface(GRID)),
                            ["bicubic Bézier surface", "Lambert"]),
    "plot_normals": (lambda: plotting.plot_normals(BezierSurface(GRID), samples=(3, 4)),
                     ["12 unit normals", "3 × 4 grid"]),
    "plot_fractal_points": (lambda: plotting.plot_fractal_points(fractals.barnsley_fern(500,
                                                                                         seed=1)),
                            ["500 points"]),
    "plot_fractal_polyline": (lambda: plotting.plot_fractal_polyline(fractals.koch_snowflake(2)),
                              ["polyline", "vertices", "shaded"]),
    "plot_fractal_segments": (lambda: plotting.plot_fractal_segments(fractals.fractal_tree(4)),
                              [f"{len(fractals.fractal_tree(4))} line segments"]),
    "plot_fractal_triangles": (lambda: plotting.plot_fractal_triangles(
        fractals.sierpinski_triangle(2)), ["9 filled triangles"]),
    "plot_fractal_intervals": (lambda: plotting.plot_fractal_intervals(
        [fractals.cantor_set(k) for k in range(3)]), ["Cantor", "3 depths"]),
    "plot_fractal_circles": (lambda: plotting.plot_fractal_circles(fractals.apollonian_gasket(1)),
                             [f"{len(fractals.apollonian_gasket(1))} circles"]),
    "plot_fractal": (lambda: plotting.plot_fractal(fractals.koch_curve(2), "polyline"),
                     ["polyline"]),
    "plot_escape_time": (lambda: plotting.plot_escape_time(
        fractals.mandelbrot((-2.0, 0.6), (-1.3, 1.3), 40, 30, max_iter=50), max_iter=50),
        ["escape-time image", "40 × 30 pixels", "Re c from -2"]),
    "plot_box_counting": (lambda: plotting.plot_box_counting([0.5, 0.25, 0.125], [3, 9, 27]),
                          ["log-log", "3 box counts", "D ≈ 1.585"]),
    "plot_height_field": (lambda: plotting.plot_height_field(
        fractals.midpoint_displacement(5, roughness=0.5, seed=1)), ["mountain profile", "33"]),
    "plot_curvature_comb": (lambda: plotting.plot_curvature_comb(SPLINE),
                            ["curvature comb", "cubic B-spline curve"]),
    "plot_derivative": (lambda: plotting.plot_derivative(SPLINE, nu=2, coordinate=1),
                        ["y coordinate", "derivative 2", "3 spans"]),
    "plot_tube": (lambda: plotting.plot_tube(LINE3, FRAME_N, FRAME_B), ["tube", "40 points"]),
    "plot_crossings": (lambda: plotting.plot_crossings([[0, 0], [1, 1]]), ["2 crossing points"]),
    "plot_de_boor": (lambda: plotting.plot_de_boor(SPLINE, 1.5),
                     ["de Boor", "λ = 1.50", "cubic B-spline curve"]),
    "plot_refinement": (lambda: plotting.plot_refinement(NURBS, NURBS.insert_knot(1.5)),
                        ["knot insertion", "6 points", "7 points"]),
    "plot_bezier_pieces": (lambda: plotting.plot_bezier_pieces(SPLINE),
                           ["3 Bézier pieces", "joints"]),
    "plot_weights": (lambda: plotting.plot_weights(NURBS), ["weight", "6 control points"]),
    "plot_radius_error": (lambda: plotting.plot_radius_error([circle([0, 0], 1)], [0, 0], 1.0,
                                                             ["NURBS"]),
                          ["circle of radius 1", "NURBS"]),
    "plot_fit": (lambda: plotting.plot_fit(DATA, fit_bspline(DATA, 8)),
                 ["40 data points", "8 control points"]),
}


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _figure(result):
    for value in (result if isinstance(result, (tuple, list)) else [result]):
        ax = getattr(value, "ax", None) or getattr(value, "axes", None)
        if ax is not None:
            return ax.figure
    return plt.gcf()


def test_every_public_plotting_function_has_a_case():
    public = {name for name in plotting.__all__ if name.startswith("plot_")}
    assert public - set(CASES) == set(), "add a description case for the new function"


@pytest.mark.parametrize("name", sorted(CASES))
def test_each_plotting_function_describes_what_it_drew(name):
    call, words = CASES[name]
    text = plotting.descriptions(_figure(call()))
    assert text, f"{name} recorded no description"
    joined = "; ".join(text)
    for word in words:
        assert word in joined, f"{name}: {word!r} missing from {joined!r}"
    full = description(_figure(call()))
    assert not full[0].islower() and full.endswith(".") and "$" not in full and "\\" not in full


def test_an_explorer_update_replaces_its_own_sentence():
    artists = plotting.plot_de_casteljau(CUBIC, 0.4)
    artists.update(CUBIC, 0.75)
    text = plotting.descriptions(artists.ax)
    assert len(text) == 1 and "λ = 0.75" in text[0] and "0.40" not in text[0]
    hull = plotting.plot_convex_hull(CUBIC.control_points, ax=artists.ax)
    hull.update([[0, 0], [1, 0], [0, 1]])
    text = plotting.descriptions(artists.ax)
    assert len(text) == 2 and "3 corners" in text[1]


def test_a_figure_drawn_without_the_course_gets_a_description_from_its_texts():
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], label="$x(\\lambda)$")
    ax.set_title("a straight line")
    ax.set_xlabel("$\\lambda$")
    ax.legend()
    text = description(fig)
    assert "a straight line" in text and "x(λ)" in text and "$" not in text


def test_describe_refuses_empty_text_and_non_axes():
    fig, ax = plt.subplots()
    with pytest.raises(ValueError, match="what was drawn"):
        plotting.describe(ax, "  ")
    with pytest.raises(TypeError, match="Figure or Axes"):
        plotting.describe([1, 2], "a list")


def test_ipython_shows_each_figure_with_its_description_as_alt():
    from IPython.core.interactiveshell import InteractiveShell
    from IPython.core.pylabtools import select_figure_formats

    shell = InteractiveShell.instance()
    select_figure_formats(shell, {"png"})
    assert install_alt_text(shell)
    artists = plotting.plot_de_casteljau(CUBIC, 0.4)
    data, metadata = shell.display_formatter.format(artists.ax.figure)
    assert data["image/png"], metadata
    alt = metadata["image/png"].get("alt", "")
    assert "de Casteljau's construction at λ = 0.40" in alt, metadata
    assert data["text/plain"] == metadata["image/png"]["alt"]
    # %matplotlib inline registers its printer again: the next cell wraps it again.
    select_figure_formats(shell, {"png"})
    shell.events.trigger("pre_run_cell", None)
    _, metadata = shell.display_formatter.format(artists.ax.figure)
    assert "alt" in metadata["image/png"]


def test_an_explorers_figure_describes_its_current_state():
    from course.widgets import bezier_explorer

    explorer = bezier_explorer(lam=0.5)
    try:
        assert "λ = 0.50" in description(explorer.figure)
        explorer.lam.value = 0.3
        text = description(explorer.figure)
        assert "λ = 0.30" in text and "λ = 0.50" not in text
        assert "convex hull" in text
    finally:
        plt.close(explorer.figure)


def test_gallery_pngs_carry_their_description(tmp_path):
    from PIL import Image

    from course.gallery import GALLERY, render_gallery

    name = GALLERY[0].name
    (path,) = render_gallery(tmp_path, names=[name], dpi=40)
    text = Image.open(path).text
    assert text["Title"] == GALLERY[0].title
    assert len(text["Description"].split()) >= 4 and "$" not in text["Description"]
