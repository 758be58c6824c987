"""``python -m course gallery --out DIR``: every figure of the course rendered to PNG.

The gallery is a quick way to review the course's look (one visual language, see
:data:`course.plotting.ROLE_STYLES`) and a smoke test: each entry builds its figure from
the library's own objects, headlessly, and a test checks that no image comes out blank.

Entries live in the registry :data:`GALLERY`, in rendering order. A function that takes no
argument and returns a matplotlib Figure (or anything with a ``figure`` or ``fig``
attribute, such as an explorer of :mod:`course.widgets` in its starting state, or an
artists object of :mod:`course.plotting`) joins it with the :func:`register` decorator::

    from course.gallery import register

    @register("bezier-explorer", "7.4 Bézier explorer")
    def _bezier_explorer():
        return bezier_explorer()

Every explorer of :mod:`course.widgets` (its :data:`~course.widgets.EXPLORERS`) is an entry
too, in its starting state. The tie runs one way: the gallery is the higher layer and
imports the widgets and the plotting functions; neither of them imports the gallery.
"""

import argparse
import pathlib
import re
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from course.examples import EXAMPLE_POINTS, EXAMPLE_POINTS_3D, EXAMPLE_POINTS_BSPLINE
from course.notebook_tools import Progress

__all__ = ["GALLERY", "GalleryEntry", "GalleryError", "main_gallery", "register",
           "render_gallery"]

_NAME = re.compile(r"^[a-z0-9][a-z0-9_-]*$")


@dataclass(frozen=True)
class GalleryEntry:
    """One figure of the gallery: its file name (without ``.png``), title and builder."""

    name: str
    function: Callable[[], object]
    title: str


#: The registry, in rendering order. Extend it with :func:`register`.
GALLERY = []


class GalleryError(RuntimeError):
    """Raised by :func:`render_gallery` when some entries failed; lists them all."""

    def __init__(self, failures, paths):
        self.failures = failures
        self.paths = paths
        lines = [f"{name}: {type(error).__name__}: {error}" for name, error in failures]
        super().__init__(f"{len(failures)} gallery figure(s) failed:\n  " + "\n  ".join(lines))


def register(name, title=None):
    """Add the decorated function to :data:`GALLERY` under ``name`` (the PNG's file name).

    Parameters
    ----------
    name : str
        Lower-case letters, digits, ``-`` and ``_``. Registering a name again replaces the
        entry in place (so that re-importing a module does not duplicate figures).
    title : str, optional
        A heading for the figure (default: the name).

    Returns
    -------
    callable
        The decorator; it returns the function unchanged.

    Raises
    ------
    ValueError
        If ``name`` is not a valid file name of the gallery.
    """
    if not isinstance(name, str) or not _NAME.match(name):
        raise ValueError(f"name must be lower-case letters, digits, '-' or '_' (a file name); "
                         f"got {name!r}")

    def decorator(function):
        if not callable(function):
            raise TypeError(f"register({name!r}) decorates a function; got "
                            f"{type(function).__name__}")
        entry = GalleryEntry(name=name, function=function, title=title or name)
        for k, existing in enumerate(GALLERY):
            if existing.name == name:
                GALLERY[k] = entry
                break
        else:
            GALLERY.append(entry)
        return function

    return decorator


def _figure_of(result, name):
    from matplotlib.figure import Figure

    if isinstance(result, Figure):
        return result
    for attribute in ("figure", "fig"):
        figure = getattr(result, attribute, None)
        if isinstance(figure, Figure):
            return figure
    ax = getattr(result, "ax", None)
    if ax is not None and isinstance(getattr(ax, "figure", None), Figure):
        return ax.figure
    raise TypeError(f"gallery entry {name!r} must return a matplotlib Figure or an object with "
                    f"a .figure attribute; got {type(result).__name__}")


def _thaw_layout(figure):
    """An explorer lays its figure out once and freezes it (course.widgets._base); let the
    constrained layout run again, so that a new height moves the panels with it."""
    from matplotlib.layout_engine import PlaceHolderLayoutEngine

    if isinstance(figure.get_layout_engine(), PlaceHolderLayoutEngine):
        try:
            figure.set_layout_engine("constrained")
        except RuntimeError:  # a colour bar ties the figure to the engine it has
            pass


def render_gallery(out_dir, names=None, dpi=200, log=None):
    """Render every registered figure to ``out_dir/<name>.png``.

    Parameters
    ----------
    out_dir : str or pathlib.Path
        The folder; created if missing.
    names : iterable of str, optional
        Render only these entries (default: all of :data:`GALLERY`).
    dpi : int
        Resolution of the PNGs.
    log : callable, optional
        Receives one line per figure as it is written or fails
        (:class:`course.notebook_tools.Progress`): ``[3/40] bezier-explorer 1 s``.

    Returns
    -------
    list of pathlib.Path
        The files written, in registry order. Each PNG's ``Description`` text chunk holds
        the figure's description (:func:`course.plotting.describe.description`).

    Raises
    ------
    ValueError
        If ``names`` holds a name that is not registered.
    GalleryError
        After rendering all the others, if some entries raised; it lists each failure
        (and carries the written paths in ``.paths``).

    Notes
    -----
    Every figure an entry opens is closed afterwards, so a long gallery does not pile up
    figures; the backend is left as it is (use Agg for a headless run, as
    :func:`main_gallery` does).
    """
    import matplotlib.pyplot as plt

    from course.plotting import fit_figure_height
    from course.plotting.describe import description

    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    entries = list(GALLERY)
    if names is not None:
        wanted = list(names)
        known = {entry.name for entry in entries}
        unknown = [name for name in wanted if name not in known]
        if unknown:
            raise ValueError(f"names must be registered gallery figures; unknown: {unknown} "
                             f"(known: {sorted(known)})")
        entries = [entry for entry in entries if entry.name in wanted]
    paths, failures = [], []
    progress = Progress(len(entries), log or (lambda line: None))
    for entry in entries:
        before = set(plt.get_fignums())
        started = time.monotonic()
        try:
            figure = _figure_of(entry.function(), entry.name)
            _thaw_layout(figure)
            fit_figure_height(figure)  # equal-aspect panels: the height of their data
            path = out / f"{entry.name}.png"
            # The PNG carries what it shows (its tEXt "Description"), for alt text elsewhere.
            figure.savefig(path, dpi=dpi, facecolor="white", bbox_inches="tight",
                           metadata={"Title": entry.title, "Description": description(figure)})
            paths.append(path)
            progress.done(entry.name, time.monotonic() - started)
        except Exception as error:  # noqa: BLE001 - reported together below
            failures.append((entry.name, error))
            progress.failed(entry.name, error)
        finally:
            for number in set(plt.get_fignums()) - before:
                plt.close(number)
    if failures:
        raise GalleryError(failures, paths)
    return paths


def main_gallery(argv=None):
    """``python -m course gallery --out DIR``: render the gallery; returns the exit status."""
    parser = argparse.ArgumentParser(
        prog="python -m course gallery",
        description="Render every figure of the course (plotting functions and explorers in "
                    "their starting state) to PNG files.",
    )
    parser.add_argument("--out", default="gallery", metavar="DIR",
                        help="folder for the PNG files (default: ./gallery)")
    parser.add_argument("--only", action="append", metavar="NAME",
                        help="render only this figure (repeatable)")
    parser.add_argument("--dpi", type=int, default=200, help="resolution (default 200)")
    parser.add_argument("--list", action="store_true", help="list the figures and exit")
    args = parser.parse_args(sys.argv[1:] if argv is None else list(argv))

    import matplotlib

    matplotlib.use("Agg")  # headless: the gallery never opens a window
    if args.list:
        for entry in GALLERY:
            print(f"{entry.name:<28} {entry.title}")
        return 0
    try:
        paths = render_gallery(args.out, names=args.only, dpi=args.dpi,
                               log=lambda line: print(line, file=sys.stderr, flush=True))
    except ValueError as error:
        parser.error(str(error))
    except GalleryError as error:
        for path in error.paths:
            print(path)
        print(error, file=sys.stderr)
        return 1
    for path in paths:
        print(path)
    print(f"{len(paths)} figures written to {pathlib.Path(args.out).resolve()}", file=sys.stderr)
    return 0


# --------------------------------------------------------------------------- example data

def _figure(title, ncols=1, size=(6.8, 4.6), projection=None, nrows=1):
    """A new figure with ``nrows x ncols`` axes and a heading; returns ``(fig, axes)``."""
    import matplotlib.pyplot as plt

    from course.plotting.styles import use_course_style

    use_course_style()
    # "compressed" is the constrained layout for equal-aspect axes: no empty bands.
    fig = plt.figure(figsize=size, layout="compressed")
    kwargs = {"projection": projection} if projection else {}
    axes = [fig.add_subplot(nrows, ncols, k + 1, **kwargs) for k in range(nrows * ncols)]
    fig.suptitle(title)
    return fig, axes


# --------------------------------------------------------------------------- figures

@register("visual-language", "The course's visual language")
def _visual_language():
    """One swatch per role of ROLE_STYLES, so the palette can be reviewed at a glance."""
    from matplotlib.patches import Rectangle

    from course.plotting import styles as plotting

    fig, (ax,) = _figure("One colour and style per role", size=(10.5, 6.6))
    lines = ["curve", "faded_curve", "control_graph", "tangent_segment", "highlight",
             "cursor", "sum", "basis_muted", "shadow", "drop_lines", "profile", "fit"]
    markers = ["control_points", "point", "selection", "knots"]
    y = 0.0
    for role in lines:
        ax.plot([0, 1], [y, y], **plotting.line_style(role))
        ax.text(1.15, y, role, va="center", fontsize=12)
        y -= 1
    for role in markers:
        ax.plot([0.5], [y], **plotting.line_style(role, clip_on=True))
        ax.text(1.15, y, role, va="center", fontsize=12)
        y -= 1
    ax.add_patch(Rectangle((0, y - 0.3), 1, 0.6, **plotting.style("hull")))
    ax.text(1.15, y, "hull", va="center", fontsize=12)
    for k, color in enumerate(plotting.BASIS_COLORS):
        ax.plot([3.4, 4.4], [-k, -k], color=color, linewidth=2.2)
        ax.text(4.55, -k, f"basis {k}", va="center", fontsize=12)
    for r, color in enumerate(plotting.LEVEL_COLORS, start=1):
        y_r = -len(plotting.BASIS_COLORS) - r
        ax.plot([3.4, 4.4], [y_r, y_r], **plotting.line_style(
            "construction", color=color, linewidth=2.0 - 0.2 * (r - 1)))
        ax.text(4.55, y_r, f"de Casteljau level {r}", va="center", fontsize=12)
    for k, name in enumerate(plotting.COURSE_COLORMAPS):
        ramp = plotting.colormap(name)(np.linspace(0, 1, 256))[None, :, :3]
        top = -k * 1.6
        ax.imshow(ramp, extent=(6.6, 8.6, top - 0.45, top + 0.45), aspect="auto")
        ax.text(8.75, top, name, va="center", fontsize=12)
    ax.set_xlim(-0.2, 10.2)
    ax.set_ylim(y - 0.8, 0.8)
    ax.set_axis_off()
    return fig


@register("control-graph", "7.2.1 Control points and the control graph")
def _control_graph():
    from course.plotting import plot_control_graph

    fig, (ax,) = _figure("7.2.1 Control points $P_i$ and their control graph")
    plot_control_graph(EXAMPLE_POINTS, ax=ax)
    return fig


@register("natural-spline", "7.3.1 Natural spline")
def _natural_spline():
    from course.natural import NaturalSpline
    from course.plotting import plot_curve

    fig, (ax,) = _figure("7.3.1 Natural spline: through every point, $C^2$")
    plot_curve(NaturalSpline(EXAMPLE_POINTS), ax=ax)
    return fig


@register("hermite-spline", "7.3.2 Hermite spline")
def _hermite_spline():
    from course.hermite import catmull_rom
    from course.plotting import plot_curve

    fig, (ax,) = _figure("7.3.2 Hermite spline with Catmull–Rom tangents $DP_k$")
    plot_curve(catmull_rom(EXAMPLE_POINTS), ax=ax)
    return fig


@register("interpolating-vs-approximating", "7.2.1 Interpolating and approximating curves")
def _interpolating_vs_approximating():
    from course.bezier import BezierCurve
    from course.natural import NaturalSpline
    from course.plotting import plot_curve

    fig, axes = _figure("Interpolating (7.3.1) and approximating (7.4) curves", ncols=2,
                        size=(11.0, 3.8))
    plot_curve(NaturalSpline(EXAMPLE_POINTS), ax=axes[0], legend=False)
    axes[0].set_title("natural spline: passes through every $P_i$")
    plot_curve(BezierCurve(EXAMPLE_POINTS), ax=axes[1])
    axes[1].set_title("Bézier curve: only through $P_0$ and $P_n$")
    return fig


@register("bezier-curve", "7.4 Bézier curve in its convex hull")
def _bezier_curve():
    from course.bezier import BezierCurve
    from course.plotting import plot_convex_hull, plot_curve

    fig, (ax,) = _figure("7.4 Bézier curve of degree 5 inside its convex hull (7.4.2 d)")
    curve = BezierCurve(EXAMPLE_POINTS)
    plot_curve(curve, ax=ax)
    plot_convex_hull(curve.control_points, ax=ax)
    return fig


@register("de-casteljau", "7.4 de Casteljau construction")
def _de_casteljau():
    from course.bezier import BezierCurve
    from course.plotting import plot_de_casteljau

    fig, axes = _figure(r"de Casteljau's construction of $P(\lambda)$", ncols=2,
                        size=(11.0, 4.6))
    curve = BezierCurve(EXAMPLE_POINTS[:5])
    for ax, lam in zip(axes, (0.35, 0.7)):
        plot_de_casteljau(curve, lam, ax=ax, legend=False)
        ax.set_title(rf"$\lambda = {lam:.2f}$")
    # One legend for both panels, below them, so the panels keep the figure's width; the
    # point's entry names no λ (each panel's title gives it).
    handles, labels = axes[1].get_legend_handles_labels()
    labels = [r"$P(\lambda)$ at the panel's $\lambda$" if label.startswith(r"$P(\lambda)$,")
              else label for label in labels]
    fig.legend(handles, labels, loc="outside lower center", ncols=4)
    return fig


@register("bspline-curve", "7.5 B-spline curve and local control")
def _bspline_curve():
    from course.bspline import BSplineCurve
    from course.plotting import plot_curve, plot_highlight

    points = EXAMPLE_POINTS_BSPLINE
    curve = BSplineCurve(points, order=4)
    fig, (ax,) = _figure(r"7.5 Cubic B-spline ($d = 4$): $P_2$ moves at most $d$ spans (7.5.2 d)",
                         size=(8.0, 4.0))
    plot_curve(curve, ax=ax)
    plot_highlight(curve, curve.segments_affected_by(2), ax=ax, label="spans moved by $P_2$")
    return fig


@register("curve-3d", "3-D curves")
def _curve_3d():
    from course.bspline import BSplineCurve
    from course.natural import NaturalSpline
    from course.plotting import plot_curve

    fig, axes = _figure("Curves in space: natural spline and cubic B-spline", ncols=2,
                        size=(10.0, 4.8), projection="3d")
    plot_curve(NaturalSpline(EXAMPLE_POINTS_3D), ax=axes[0], legend=False)
    axes[0].set_title("natural spline")
    plot_curve(BSplineCurve(EXAMPLE_POINTS_3D, order=4), ax=axes[1])
    axes[1].set_title("B-spline, $d = 4$")
    return fig


@register("basis-bernstein", "7.4 Bernstein blending functions")
def _basis_bernstein():
    from course.bezier import BezierCurve
    from course.plotting import plot_basis

    fig, (ax,) = _figure(r"Bernstein blending functions $BZ_{i,3}$ (eq. 7.12)", size=(7.6, 3.8))
    plot_basis(BezierCurve(EXAMPLE_POINTS[:4]), ax=ax)
    return fig


@register("basis-bspline", "7.5 B-spline blending functions")
def _basis_bspline():
    from course.bspline import BSplineCurve
    from course.plotting import plot_basis

    points = np.vstack([EXAMPLE_POINTS, [[8.5, 1.0]]])
    fig, axes = _figure(r"B-spline blending functions $B_{i,4}$ (eq. 7.17)", nrows=2,
                        size=(8.0, 6.2))
    plot_basis(BSplineCurve(points, order=4, knots="open-uniform"), ax=axes[0], highlight=3)
    axes[0].set_title("open-uniform knots: the ends repeated $d$ times")
    plot_basis(BSplineCurve(points, order=4, knots="uniform"), ax=axes[1])
    axes[1].set_title(r"uniform knots: the domain is $[\lambda_{d-1}, \lambda_{n+1}]$")
    return fig


@register("basis-hermite", "7.3.2 Hermite blending functions")
def _basis_hermite():
    from course.plotting import plot_basis

    fig, (ax,) = _figure("Hermite blending functions of one segment (eq. 7.10)", size=(7.6, 3.8))
    plot_basis("hermite", ax=ax)
    return fig


@register("convex-hull", "7.4.2 d Convex hull")
def _convex_hull():
    from course.plotting import plot_control_graph, plot_convex_hull

    rng = np.random.default_rng(7)
    points = rng.normal(size=(25, 2)) * [2.0, 1.0]
    fig, axes = _figure("Convex hull of control points: 2-D (monotone chain) and 3-D",
                        ncols=2, size=(10.0, 4.4))
    plot_control_graph(points, ax=axes[0], labels=False, legend=False)
    axes[0].lines[0].set_visible(False)
    plot_convex_hull(points, ax=axes[0])
    fig.delaxes(axes[1])
    ax3 = fig.add_subplot(1, 2, 2, projection="3d")
    plot_convex_hull(EXAMPLE_POINTS_3D, ax=ax3)
    plot_control_graph(EXAMPLE_POINTS_3D, ax=ax3, legend=False)
    return fig


@register("bezier-surface", "7.4.3 Bézier surface")
def _bezier_surface():
    from course.bezier_surface import BezierSurface
    from course.plotting import plot_surface

    u, v = np.meshgrid(np.linspace(0.0, 3.0, 4), np.linspace(0.0, 3.0, 4), indexing="ij")
    heights = np.array([[0.0, 0.5, 0.5, 0.0],
                        [0.5, 2.5, 1.5, 0.5],
                        [0.5, 1.0, 2.5, 0.5],
                        [0.0, 0.5, 0.5, 0.0]])
    grid = np.stack([u, v, heights], axis=-1)
    fig, (ax,) = _figure(r"7.4.3 Bicubic Bézier surface $P(\lambda, \gamma)$ and its control net",
                         size=(7.0, 5.6), projection="3d")
    plot_surface(BezierSurface(grid), ax=ax)
    ax.view_init(elev=28, azim=-58)
    return fig


@register("shaded-surfaces", "Beyond the chapter: a shaded patch, an exact sphere and a torus")
def _shaded_surfaces():
    from course.bspline_surface import BSplineSurface
    from course.plotting import plot_normals, plot_shaded_surface
    from course.quadrics import sphere, torus

    u, v = np.meshgrid(np.linspace(0.0, 4.0, 5), np.linspace(0.0, 4.0, 5), indexing="ij")
    heights = np.array([[0.0, 0.4, 0.5, 0.4, 0.0],
                        [0.4, 1.8, 1.2, 0.9, 0.3],
                        [0.5, 1.0, 2.4, 1.1, 0.5],
                        [0.3, 0.8, 1.0, 1.9, 0.4],
                        [0.0, 0.3, 0.5, 0.3, 0.0]])
    patch = BSplineSurface(np.stack([u, v, heights], axis=-1), 4, 4)
    fig, axes = _figure("Lambert shading from the normals: a bicubic B-spline patch, an exact "
                        "NURBS sphere and torus", ncols=3, size=(13.5, 4.8), projection="3d")
    plot_shaded_surface(patch, ax=axes[0], samples=(50, 50))
    plot_normals(patch, ax=axes[0], samples=(6, 6), length=0.6)
    axes[0].set_title("B-spline patch with unit normals")
    plot_shaded_surface(sphere([0.0, 0.0, 0.0], 1.0), ax=axes[1], samples=(60, 40))
    axes[1].set_title("exact sphere (NURBS, 9 x 5 points)")
    plot_shaded_surface(torus([0.0, 0.0, 0.0], 2.0, 0.7), ax=axes[2], samples=(80, 40))
    axes[2].set_title("exact torus (NURBS, 9 x 9 points)")
    for ax in axes:
        ax.view_init(elev=30, azim=-60)
    return fig


# --------------------------------------------------------------------------- fractals

@register("koch", "7.6.1 Self-similar: the Koch curve and snowflake")
def _koch():
    from course.fractals import koch_curve, koch_snowflake
    from course.plotting import plot_fractal_polyline

    fig, axes = _figure("Self-similar (7.6.1): each quarter of the Koch curve is the whole, "
                        "scaled by 1/3", ncols=2, size=(11.0, 4.4))
    for row, depth in enumerate((0, 1, 2, 3, 5)):
        points = koch_curve(depth) + [0.0, -0.42 * row]
        plot_fractal_polyline(points, ax=axes[0], linewidth=1.3)
        axes[0].text(-0.04, -0.42 * row, f"depth {depth}", ha="right", va="bottom", fontsize=11)
    axes[0].set_axis_off()
    plot_fractal_polyline(koch_snowflake(6), ax=axes[1], linewidth=0.8)
    axes[1].set_title("snowflake, depth 6: finite area, infinitely long border")
    axes[1].set_axis_off()
    return fig


@register("sierpinski", "7.6.1 Self-similar: Sierpinski triangle and the chaos game")
def _sierpinski():
    from course.fractals import chaos_game, sierpinski_triangle
    from course.plotting import plot_fractal_points, plot_fractal_triangles

    fig, axes = _figure("Sierpinski triangle: three half-size copies of itself", ncols=2,
                        size=(10.0, 4.6))
    plot_fractal_triangles(sierpinski_triangle(7), ax=axes[0])
    axes[0].set_title("removing middle triangles, depth 7")
    plot_fractal_points(chaos_game(60_000, seed=1), ax=axes[1], size=0.6)
    axes[1].set_title("the chaos game, 60 000 points")
    for ax in axes:
        ax.set_axis_off()
    return fig


@register("cantor", "7.6.1 Self-similar: the Cantor set")
def _cantor():
    from course.fractals import cantor_set
    from course.plotting import plot_fractal_intervals

    fig, (ax,) = _figure("Cantor set: keep the outer thirds, again and again", size=(8.0, 3.4))
    plot_fractal_intervals([cantor_set(depth) for depth in range(7)], ax=ax)
    ax.grid(False)
    for side in ("left", "bottom"):
        ax.spines[side].set_visible(False)
    return fig


@register("barnsley-fern", "7.6.1 Self-affine: the Barnsley fern")
def _barnsley_fern():
    from course.fractals import barnsley_fern
    from course.plotting import plot_fractal_points

    fig, (ax,) = _figure("Self-affine (7.6.1): four affine maps draw a fern", size=(5.0, 7.0))
    plot_fractal_points(barnsley_fern(300_000, seed=3), ax=ax, size=0.35)
    ax.set_axis_off()
    return fig


@register("fractal-tree", "7.6.1 Statistically self-similar: trees")
def _fractal_tree():
    from course.fractals import fractal_tree
    from course.plotting import plot_fractal_segments

    fig, axes = _figure("Trees: exactly self-similar (left) and statistically self-similar "
                        "(right)", ncols=2, size=(10.0, 5.0))
    plot_fractal_segments(fractal_tree(10, angle=24.0, ratio=0.72, jitter=0.0), ax=axes[0])
    plot_fractal_segments(fractal_tree(10, angle=24.0, ratio=0.72, jitter=0.15, seed=5),
                          ax=axes[1])
    axes[0].set_title("jitter = 0")
    axes[1].set_title("jitter = 0.15")
    for ax in axes:
        ax.set_axis_off()
    return fig


@register("mountain-profiles", "7.6.1 Statistically self-similar: mountain profiles")
def _mountain_profiles():
    from course.fractals import fractional_brownian_motion, midpoint_displacement
    from course.plotting import plot_height_field

    # One height scale for all three, and each named by both r and H (r = 2^-H): the two
    # rough profiles (H = 0.3) look alike whichever way they were made.
    rows = [(midpoint_displacement(10, roughness=2**-0.8, seed=11),
             r"midpoint displacement, $r = 2^{-0.8} = 0.57$ ($H = 0.8$)"),
            (midpoint_displacement(10, roughness=2**-0.3, seed=11),
             r"midpoint displacement, $r = 2^{-0.3} = 0.81$ ($H = 0.3$)"),
            (fractional_brownian_motion(1024, hurst=0.3, seed=11),
             r"fractional Brownian motion, $H = 0.3$ ($r = 2^{-H} = 0.81$)")]
    fig, axes = _figure(r"Mountain profiles on one height scale: roughness $r = 2^{-H}$, "
                        "Hurst exponent $H$", nrows=3, size=(8.6, 7.0))
    low = min(float(h.min()) for h, _ in rows)
    high = max(float(h.max()) for h, _ in rows)
    base = low - 0.06 * (high - low)
    for ax, (heights, title) in zip(axes, rows):
        plot_height_field(heights, ax=ax, base=base)
        ax.set_title(title, loc="left")
    for ax in axes:
        ax.sharey(axes[0])
        ax.set_ylim(base, high + 0.06 * (high - low))
    for ax in axes[:-1]:
        ax.set_xlabel("")
        ax.tick_params(labelbottom=False)
    return fig


@register("terrain", "7.6.1 Statistically self-affine: diamond-square terrain")
def _terrain():
    from course.fractals import diamond_square
    from course.plotting import plot_height_field

    heights = diamond_square(7, roughness=0.55, seed=2)
    fig, axes = _figure("Statistically self-affine (7.6.1): diamond-square terrain",
                        size=(11.0, 5.0), ncols=2)
    for ax in axes:
        fig.delaxes(ax)
    grid = fig.add_gridspec(1, 2, width_ratios=(1.6, 1.0))
    ax3 = fig.add_subplot(grid[0], projection="3d")
    plot_height_field(heights, ax=ax3)
    ax3.view_init(elev=40, azim=-62)
    ax3.set_box_aspect((1, 1, 0.4), zoom=1.25)
    ax3.set_zlabel("")  # the colour bar on the right names the height
    ax2 = fig.add_subplot(grid[1])
    plot_height_field(heights, ax=ax2, view="image")
    ax2.set_title("seen from above")
    return fig


@register("mandelbrot", "7.6.1 Listed as self-squaring, not invariant: the Mandelbrot set")
def _mandelbrot():
    from matplotlib.patches import Rectangle

    from course.fractals import mandelbrot
    from course.plotting import OKABE_ITO, plot_escape_time

    fig, axes = _figure(r"Mandelbrot set: parameters $c$ of $z \mapsto z^2 + c$ (listed as "
                        r"self-squaring, 7.6.1; not invariant), with infinite detail",
                        ncols=2, size=(11.0, 4.8))
    whole = ((-2.2, 0.6), (-1.25, 1.25))
    zoom = ((-0.80, -0.70), (0.08, 0.155))
    # Smooth counts everywhere: whole-number counts show the iteration bands.
    overview = mandelbrot(*whole, width=560, height=500, max_iter=200, smooth=True)
    plot_escape_time(overview, *whole, ax=axes[0], max_iter=200)
    (x0, x1), (y0, y1) = zoom
    axes[0].add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False,
                                edgecolor=OKABE_ITO["sky_blue"], linewidth=2.0))
    axes[0].set_title("the Mandelbrot set (black)")
    plot_escape_time(mandelbrot(*zoom, width=560, height=420, max_iter=600, smooth=True),
                     *zoom, ax=axes[1], max_iter=600)
    axes[1].set_title("zoomed 28x into the blue box: more structure")
    return fig


@register("julia", "7.6.1 Self-squaring: Julia sets")
def _julia():
    from course.fractals import julia
    from course.plotting import plot_escape_time

    fig, axes = _figure(r"Julia sets $z \mapsto z^2 + c$ for two values of $c$", ncols=2,
                        size=(11.0, 4.4))
    window = ((-1.6, 1.6), (-1.0, 1.0))
    for ax, c in zip(axes, (-0.8 + 0.156j, 0.285 + 0.01j)):
        counts = julia(c, *window, width=560, height=350, max_iter=300, smooth=True)
        plot_escape_time(counts, *window, ax=ax, max_iter=300)
        ax.set_title(f"$c = {c.real:g} {'+' if c.imag >= 0 else '-'} {abs(c.imag):g}i$",
                     fontsize=11)
        ax.set_xlabel(r"$\mathrm{Re}\,z$")
        ax.set_ylabel(r"$\mathrm{Im}\,z$")
    return fig


@register("apollonian-gasket", "7.6.1 Self-inverse: the Apollonian gasket")
def _apollonian_gasket():
    from course.fractals import apollonian_gasket
    from course.plotting import plot_fractal_circles

    fig, (ax,) = _figure("Self-inverse (7.6.1): circles mapped into the gaps by inversions",
                         size=(5.6, 5.8))
    plot_fractal_circles(apollonian_gasket(6), ax=ax)
    ax.set_axis_off()
    return fig


@register("box-counting", "7.6 Measuring a fractal: box counting")
def _box_counting():
    from course.fractals import box_counting_dimension, koch_curve, sierpinski_triangle
    from course.plotting import plot_box_counting

    fig, axes = _figure("Box-counting dimension: the slope of log N against log 1/ε",
                        ncols=2, size=(10.0, 4.0))
    koch = box_counting_dimension(koch_curve(7))
    plot_box_counting(koch, ax=axes[0])
    axes[0].set_title(f"Koch curve (log 4 / log 3 = {np.log(4) / np.log(3):.3f})")
    corners = sierpinski_triangle(8).reshape(-1, 2)
    sierpinski = box_counting_dimension(corners)
    plot_box_counting(sierpinski, ax=axes[1])
    axes[1].set_title(f"Sierpinski (log 3 / log 2 = {np.log(3) / np.log(2):.3f})")
    return fig


# --------------------------------------------------------------------------- explorers

def _register_explorers():
    """Add every explorer of :mod:`course.widgets`, in its starting state (static backend),
    and every browser-drawn one (:data:`course.widgets.BROWSER_EXPLORERS`) as its picture."""
    from course.widgets import BROWSER_EXPLORERS, EXPLORERS, bezier_surface_explorer

    for name, factory in EXPLORERS.items():
        slug = "explorer-" + name.replace("_explorer", "").replace("_", "-")
        title = (factory.__doc__ or name).strip().splitlines()[0]
        register(slug, title)(lambda factory=factory: factory(backend="static"))
    # A browser-drawn explorer's .figure is a picture of its state (what a deck shows).
    for name, factory in BROWSER_EXPLORERS.items():
        slug = "explorer-svg-" + name.replace("_explorer", "").replace("_", "-")
        title = (factory.__doc__ or name).strip().splitlines()[0]
        register(slug, title)(factory)
    register("explorer-bezier-surface-vase", "7.4.3 Bézier surface explorer: a quarter vase")(
        lambda: bezier_surface_explorer(example="vase", backend="static"))


_register_explorers()
