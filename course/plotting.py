"""Figures for the course: one function per picture, one visual language.

Every function here takes an optional matplotlib ``ax``, draws on it (creating a figure
only when ``ax`` is None), never calls ``plt.show()`` and returns the artists it made as a
small dataclass with named fields (``.curve``, ``.points``, ``.graph`` ...). The
explorers of :mod:`course.widgets` build a figure once with these functions and then only
call the returned object's ``update(...)`` method, which moves the existing artists.

The visual language
-------------------
Each *role* in a figure has one fixed colour and line style, taken from the Okabe-Ito
palette (distinguishable with every common colour-vision deficiency). The styles live in
:data:`ROLE_STYLES`; :func:`style` returns a copy with overrides, so that widgets and
notebooks draw extra artists in the same language:

===================  ==============================================================
role                 drawn as
===================  ==============================================================
``curve``            the curve P(λ): a thick blue line
``control_points``   the control points P_i: vermillion dots with a white rim
``control_graph``    the control graph (control polygon, 7.2.1): a grey dashed line
``construction``     de Casteljau construction lines: thin bluish-green lines
``point``            the evaluated point P(λ): a yellow dot with a black rim
``highlight``        a highlighted span of a curve: a broad translucent orange band
``hull``             the convex hull (7.4.2 d): a pale sky-blue region
``tangent``          Hermite tangents DP_k: reddish-purple arrows
``knots``            knot values λ_i: black ticks on the λ axis, dotted guides
``sum``              the partition of unity Σ B = 1: a black dash-dotted line
===================  ==============================================================

Blending functions take their colours, in order, from :data:`BASIS_COLORS`; surfaces,
height fields and escape-time images use the perceptually uniform colour maps named in
:data:`ROLE_STYLES`. Geometry is drawn with equal aspect; axes and legends use the
chapter's symbols (λ, P_i, B_{i,d}, BZ_{i,n}).

Conventions
-----------
Points are rows, shape ``(n+1, dim)`` with ``dim`` 2 or 3, as everywhere in the course.
A 3-D curve, point set or surface needs a 3-D axes (``projection="3d"``); one is created
when ``ax`` is None. 2-D data drawn on a 3-D axes lies in the plane z = 0.

``import course`` does not import this module; importing it imports NumPy only, and
matplotlib is imported inside the functions that draw.
"""

from dataclasses import dataclass, field
from itertools import combinations

import numpy as np

from course._validation import as_float_array, as_int, as_points, check_finite

# --------------------------------------------------------------------------- example data

#: A wave of six points: the course's running 2-D example (gallery and explorers).
EXAMPLE_POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.0],
                           [7.0, 3.0]])

#: Eight points for B-spline figures: enough spans to see local control.
EXAMPLE_POINTS_BSPLINE = np.vstack([EXAMPLE_POINTS, [[8.5, 1.0], [10.0, 2.5]]])

#: Five points climbing a loose helix: the running 3-D example.
EXAMPLE_POINTS_3D = np.array([[2.0, 0.0, 0.0], [0.0, 2.0, 0.8], [-2.0, 0.0, 1.6],
                              [0.0, -2.0, 2.4], [2.0, 0.0, 3.2], [0.5, 1.8, 4.0]])

__all__ = [
    "BASIS_COLORS",
    "basis_style",
    "OKABE_ITO",
    "ROLE_STYLES",
    "BasisArtists",
    "ControlGraphArtists",
    "CurveArtists",
    "DeCasteljauArtists",
    "FractalArtists",
    "HighlightArtists",
    "HullArtists",
    "SurfaceArtists",
    "convex_hull",
    "convex_hull_3d",
    "curve_domain",
    "plot_basis",
    "plot_box_counting",
    "plot_control_graph",
    "plot_convex_hull",
    "plot_curve",
    "plot_de_casteljau",
    "plot_escape_time",
    "plot_fractal",
    "plot_fractal_circles",
    "plot_fractal_intervals",
    "plot_fractal_points",
    "plot_fractal_polyline",
    "plot_fractal_segments",
    "plot_fractal_triangles",
    "plot_height_field",
    "plot_highlight",
    "plot_surface",
    "line_points",
    "set_line_points",
    "style",
]

# --------------------------------------------------------------------------- palette

#: The Okabe-Ito palette (Okabe & Ito, *Color Universal Design*, 2002): eight colours that
#: stay distinct for deuteranopes, protanopes and tritanopes.
OKABE_ITO = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky_blue": "#56B4E9",
    "bluish_green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "reddish_purple": "#CC79A7",
}

_C = OKABE_ITO
_GREY = "#6F6F6F"

#: Colours of the blending functions B_0, B_1, ... in order (yellow last: it is faint as a
#: thin line on white). Beyond eight functions the colours repeat with a dashed style.
BASIS_COLORS = (
    _C["blue"], _C["orange"], _C["bluish_green"], _C["vermillion"],
    _C["reddish_purple"], _C["sky_blue"], _C["black"], "#B8A800",
)

#: Line styles used for blending functions 0-7, 8-15, 16-23, ...
_BASIS_DASHES = ("-", "--", "-.", ":")

#: One fixed style per role (keyword arguments for matplotlib). Use :func:`style` to get a
#: copy with overrides rather than editing these in place.
ROLE_STYLES = {
    "curve": dict(color=_C["blue"], linewidth=2.6, linestyle="-", solid_capstyle="round",
                  zorder=3),
    "control_points": dict(color=_C["vermillion"], marker="o", markersize=8, linestyle="none",
                           markeredgecolor="white", markeredgewidth=1.3, zorder=5),
    "control_graph": dict(color=_GREY, linewidth=1.3, linestyle=(0, (5, 3)), zorder=2),
    "construction": dict(color=_C["bluish_green"], linewidth=1.4, linestyle="-", marker="o",
                         markersize=5, markeredgecolor="white", markeredgewidth=0.8,
                         zorder=4),
    "point": dict(color=_C["yellow"], marker="o", markersize=12, linestyle="none",
                  markeredgecolor="black", markeredgewidth=1.6, zorder=6),
    "highlight": dict(color=_C["orange"], linewidth=9.0, linestyle="-", alpha=0.45,
                      solid_capstyle="round", zorder=2.5),
    "hull": dict(facecolor=_C["sky_blue"], edgecolor=_C["sky_blue"], alpha=0.22,
                 linewidth=1.5, zorder=1),
    "tangent": dict(color=_C["reddish_purple"], zorder=4.5),
    "knots": dict(color="black", marker="|", markersize=14, markeredgewidth=2.0,
                  linestyle="none", zorder=5, clip_on=False),
    "knot_guides": dict(color="0.6", linewidth=0.8, linestyle=":", zorder=0),
    "sum": dict(color="black", linewidth=1.6, linestyle="-.", zorder=4),
    "basis": dict(linewidth=2.2, zorder=3),
    "basis_highlight": dict(alpha=0.18, zorder=1),
    "surface": dict(cmap="viridis", alpha=0.92, linewidth=0.15, edgecolor="#FFFFFF33",
                    antialiased=True, shade=True, zorder=1),
    "control_net": dict(color=_GREY, linewidth=1.1, linestyle=(0, (5, 3))),
    "fractal_line": dict(color=_C["blue"], linewidth=1.0, solid_joinstyle="round"),
    "fractal_fill": dict(facecolor=_C["sky_blue"], alpha=0.25, edgecolor="none"),
    "fractal_points": dict(color=_C["bluish_green"], marker="o", linestyle="none",
                           markeredgewidth=0.0),
    "fractal_patches": dict(facecolor=_C["blue"], edgecolor="none"),
    "fractal_circles": dict(facecolor="none", edgecolor=_C["blue"], linewidth=0.9),
    "branches": dict(cmap="cividis_r", capstyle="round"),
    "terrain": dict(cmap="gist_earth", linewidth=0, antialiased=False, shade=True),
    "profile": dict(color="#3B3B3B", linewidth=1.4),
    "profile_fill": dict(facecolor=_C["bluish_green"], alpha=0.35, edgecolor="none"),
    "escape": dict(cmap="magma", interior="#000000"),
    "fit": dict(color=_C["vermillion"], linewidth=2.0),
}

#: Default figure sizes (inches) for figures the functions create themselves.
_SIZE_2D = (6.4, 4.8)
_SIZE_3D = (6.4, 5.6)
_SIZE_BASIS = (7.2, 3.8)


def style(role, **overrides):
    """Return a copy of the matplotlib keyword arguments for ``role``, with overrides.

    Parameters
    ----------
    role : str
        A key of :data:`ROLE_STYLES`, e.g. ``"curve"`` or ``"control_points"``.
    **overrides
        Keyword arguments that replace the role's defaults.

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        If ``role`` is not a known role.
    """
    if role not in ROLE_STYLES:
        raise ValueError(f"role must be one of {sorted(ROLE_STYLES)}; got {role!r}")
    kwargs = dict(ROLE_STYLES[role])
    kwargs.update(overrides)
    return kwargs


def _line_style(role, **overrides):
    """The role's style without the keys that ``Axes.plot`` does not take."""
    kwargs = style(role, **overrides)
    for key in ("cmap", "interior", "shade", "antialiased"):
        kwargs.pop(key, None)
    return kwargs


def basis_style(i):
    """Return ``(color, linestyle)`` of blending function number ``i``."""
    colors = len(BASIS_COLORS)
    return BASIS_COLORS[i % colors], _BASIS_DASHES[(i // colors) % len(_BASIS_DASHES)]


# --------------------------------------------------------------------------- axes

def _is_3d(ax):
    return getattr(ax, "name", "") == "3d"


def _check_ax(ax):
    from matplotlib.axes import Axes

    if not isinstance(ax, Axes):
        raise TypeError(f"ax must be a matplotlib Axes (or None for a new figure); got "
                        f"{type(ax).__name__}")
    return ax


def _new_axes(dim=2, size=None):
    import matplotlib.pyplot as plt

    if dim == 3:
        fig = plt.figure(figsize=size or _SIZE_3D, layout="constrained")
        return fig.add_subplot(projection="3d")
    _, ax = plt.subplots(figsize=size or _SIZE_2D, layout="constrained")
    return ax


def _axes_for(ax, dim, size=None):
    """Return an axes that can show ``dim``-dimensional geometry, creating one if needed."""
    if ax is None:
        ax = _new_axes(dim, size)
    else:
        _check_ax(ax)
        if dim == 3 and not _is_3d(ax):
            raise ValueError("ax is a 2-D axes but the points are 3-D; pass a 3-D axes "
                             "(fig.add_subplot(projection='3d')) or ax=None")
    _tidy(ax)
    return ax


def _tidy(ax):
    """The course's quiet axes: light grid, no top and right frame."""
    if _is_3d(ax):
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_pane_color((0.96, 0.96, 0.96, 1.0))
            axis._axinfo["grid"].update(color=(0.85, 0.85, 0.85, 1.0), linewidth=0.6)
        return
    ax.grid(True, color="0.91", linewidth=0.8)
    ax.set_axisbelow(True)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)
    for side in ("left", "bottom"):
        ax.spines[side].set_color("0.55")
    ax.tick_params(colors="0.3")


def _geometry_axes(ax, dim):
    """Equal aspect and x, y (, z) labels for a geometric figure."""
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    if _is_3d(ax):
        ax.set_zlabel("$z$")
        if dim == 3:
            ax.set_aspect("equal", adjustable="datalim")
    else:
        ax.margins(0.08)  # room for the P_i labels at the edges
        ax.set_aspect("equal", adjustable="box")


def _pad3(points, ax):
    """Points as an (m, 3) array when drawn on a 3-D axes (2-D points get z = 0)."""
    if _is_3d(ax) and points.shape[1] == 2:
        return np.column_stack([points, np.zeros(len(points))])
    return points


def _plot_points(ax, points, **kwargs):
    """``ax.plot`` of a row array of points on a 2-D or 3-D axes; returns the Line."""
    points = _pad3(points, ax)
    if _is_3d(ax):
        (line,) = ax.plot(points[:, 0], points[:, 1], points[:, 2], **kwargs)
    else:
        (line,) = ax.plot(points[:, 0], points[:, 1], **kwargs)
    return line


def set_line_points(line, points):
    """Move a 2-D or 3-D matplotlib line to ``points`` (rows, shape ``(m, dim)``).

    This is how every ``update`` method of this module moves a line; widgets use it too.
    """
    points = np.asarray(points, dtype=float)
    if hasattr(line, "set_data_3d"):
        if points.shape[1] == 2:
            points = np.column_stack([points, np.zeros(len(points))])
        line.set_data_3d(points[:, 0], points[:, 1], points[:, 2])
    else:
        line.set_data(points[:, 0], points[:, 1])


def line_points(line):
    """The data of a 2-D or 3-D matplotlib line as rows, shape ``(m, 2)`` or ``(m, 3)``.

    The inverse of :func:`set_line_points`: what a figure shows, to compare with a model.
    """
    if hasattr(line, "get_data_3d"):
        return np.column_stack(line.get_data_3d())
    return np.column_stack(line.get_data())


def _legend(ax, **kwargs):
    """The course's legend: outside the axes on the right, so that it never hides data."""
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        options = dict(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                       frameon=False, fontsize="small", handlelength=2.2)
        options.update(kwargs)
        ax.legend(**options)


def _relabel_legend(ax, old, new):
    """Change one entry's text in place: an existing legend does not follow set_label."""
    legend = ax.get_legend()
    if legend is None:
        return
    for text in legend.get_texts():
        if text.get_text() == old:
            text.set_text(new)


def _refresh_legend(ax):
    """Rebuild an existing legend so that it lists artists added since."""
    if ax.get_legend() is not None:
        _legend(ax)


def _rescale(ax):
    ax.relim()
    ax.autoscale_view()


# --------------------------------------------------------------------------- curves

_CURVE_CLASSES = "NaturalSpline, HermiteSpline, BezierCurve, BSplineCurve"


def curve_domain(curve):
    """Return the parameter interval ``(lo, hi)`` of a course curve or a callable.

    Every curve class of the course has a ``domain`` attribute (for a B-spline
    ``(λ_{d-1}, λ_{n+1})``, eq. 7.16); a natural spline without one runs over its
    ``knots``; a Bézier curve over [0, 1] (eq. 7.11). Any other callable needs a
    ``domain`` attribute.

    Raises
    ------
    TypeError
        If ``curve`` is not callable or has no domain.
    ValueError
        If the domain is not two finite numbers with lo < hi.
    """
    if not callable(curve) or isinstance(curve, type):
        raise TypeError(f"curve must be a curve of the course ({_CURVE_CLASSES}) or a callable "
                        f"with a domain attribute; got {type(curve).__name__}")
    domain = getattr(curve, "domain", None)
    if domain is None and getattr(curve, "knots", None) is not None and hasattr(curve, "points"):
        knots = np.asarray(curve.knots, dtype=float)
        domain = (knots[0], knots[-1])
    if domain is None and hasattr(curve, "control_points") and hasattr(curve, "degree"):
        domain = (0.0, 1.0)
    if domain is None:
        raise TypeError(f"curve must have a domain attribute (lo, hi) so that it can be sampled; "
                        f"{type(curve).__name__} has none")
    try:
        lo, hi = (float(value) for value in domain)
    except (TypeError, ValueError):
        raise ValueError(f"curve.domain must be two numbers (lo, hi); got {domain!r}") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        raise ValueError(f"curve.domain must be finite with lo < hi; got {domain!r}")
    return lo, hi


def _control_points(curve):
    """The control points of a curve (B-spline, Bézier) or its data points (natural,
    Hermite), or None for a bare callable."""
    for name in ("control_points", "points"):
        points = getattr(curve, name, None)
        if points is not None:
            return np.asarray(points, dtype=float)
    return None


def _sample(curve, samples):
    """``(lam, points)``: the curve at ``samples`` equally spaced parameters of its domain."""
    lo, hi = curve_domain(curve)
    lam = np.linspace(lo, hi, samples)
    points = np.asarray(curve(lam), dtype=float)
    if points.ndim != 2 or points.shape[0] != samples or points.shape[1] not in (2, 3):
        raise ValueError(f"curve must return points as rows, shape (m, 2) or (m, 3) for m "
                         f"parameters; got shape {points.shape} for m={samples}")
    return lam, points


def _as_samples(samples, minimum=2):
    return as_int(samples, "samples", minimum=minimum,
                  rule="a curve is drawn as a polyline through its samples")


def _label_offsets(points):
    """Unit directions (per point) pointing away from the centroid, for P_i labels."""
    centre = points.mean(axis=0)
    away = points - centre
    norms = np.linalg.norm(away, axis=1, keepdims=True)
    default = np.zeros_like(away)
    default[:, 1] = 1.0
    return np.where(norms > 1e-12, away / np.where(norms > 0, norms, 1.0), default)


def _point_label(i, symbol="P"):
    return f"${symbol}_{{{i}}}$"


def _draw_labels(ax, points, symbol="P"):
    """Label every point P_0 ... P_n beside it, away from the centroid."""
    labels = []
    points3 = _pad3(points, ax)
    directions = _label_offsets(points3)
    if _is_3d(ax):
        span = np.ptp(points3, axis=0).max() or 1.0
        for i, (p, d) in enumerate(zip(points3, directions)):
            q = p + 0.05 * span * d
            labels.append(ax.text(q[0], q[1], q[2], _point_label(i, symbol), fontsize=11,
                                  color=_C["vermillion"], ha="center", va="center"))
        return labels
    for i, (p, d) in enumerate(zip(points, directions)):
        labels.append(ax.annotate(
            _point_label(i, symbol), xy=(p[0], p[1]), xytext=(11 * d[0], 11 * d[1]),
            textcoords="offset points", ha="center", va="center", fontsize=11,
            color="#8A3A00", zorder=6,
        ))
    return labels


def _move_labels(ax, labels, points):
    """Move P_i labels to new points; returns the (possibly rebuilt) list."""
    if len(labels) != len(points):
        for text in labels:
            text.remove()
        return _draw_labels(ax, points)
    points3 = _pad3(points, ax)
    directions = _label_offsets(points3)
    if _is_3d(ax):
        span = np.ptp(points3, axis=0).max() or 1.0
        for text, p, d in zip(labels, points3, directions):
            q = p + 0.05 * span * d
            text.set_position((q[0], q[1]))
            text.set_3d_properties(q[2], zdir=None)
    else:
        for text, p, d in zip(labels, points, directions):
            text.xy = (p[0], p[1])
            text.set_position((11 * d[0], 11 * d[1]))
    return labels


@dataclass
class ControlGraphArtists:
    """What :func:`plot_control_graph` drew.

    Attributes
    ----------
    points : Line2D or Line3D
        The control points P_i as markers.
    graph : Line2D or Line3D
        The control graph, the polyline P_0 P_1 ... P_n.
    labels : list of Text
        The labels P_0 ... P_n (empty when not drawn).
    ax : Axes
    """

    points: object
    graph: object
    labels: list
    ax: object

    def update(self, points):
        """Move the control points, graph and labels to ``points`` (shape ``(n+1, dim)``)."""
        points = as_points(points, "points")
        set_line_points(self.points, points)
        set_line_points(self.graph, points)
        if self.labels:
            self.labels = _move_labels(self.ax, self.labels, points)
        return self


def _draw_control(ax, points, labels, legend_labels=True):
    graph = _plot_points(ax, points, **_line_style(
        "control_graph", label="control graph" if legend_labels else None))
    markers = _plot_points(ax, points, **_line_style(
        "control_points", label="control points $P_i$" if legend_labels else None))
    texts = _draw_labels(ax, points) if labels else []
    return ControlGraphArtists(points=markers, graph=graph, labels=texts, ax=ax)


def _want_labels(labels, n_points):
    return n_points <= 12 if labels is None else bool(labels)


def plot_control_graph(points, ax=None, labels=None, legend=True):
    """Draw control points and their control graph (the control polygon of 7.2.1).

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        The control points P_0 ... P_n as rows, ``dim`` 2 or 3.
    ax : matplotlib Axes, optional
        Where to draw (3-D axes for 3-D points); a new figure when None.
    labels : bool, optional
        Write P_0 ... P_n beside the points; by default when there are at most 12.
    legend : bool
        Add a legend.

    Returns
    -------
    ControlGraphArtists
        ``.points`` (markers), ``.graph`` (polyline), ``.labels``; ``update(points)``
        moves them.

    Raises
    ------
    ValueError, TypeError
        If ``points`` is not an ``(n+1, 2)`` or ``(n+1, 3)`` array of finite numbers, or
        ``ax`` is not an Axes (or is 2-D for 3-D points).

    Notes
    -----
    The control graph joins the points in their order, P_0 P_1, P_1 P_2, ..., to show the
    designer the order in which the curve visits (or approaches) them.
    """
    points = as_points(points, "points")
    ax = _axes_for(ax, points.shape[1])
    artists = _draw_control(ax, points, _want_labels(labels, len(points)))
    _geometry_axes(ax, points.shape[1])
    if legend:
        _legend(ax)
    return artists


@dataclass
class CurveArtists:
    """What :func:`plot_curve` drew.

    Attributes
    ----------
    curve : Line2D or Line3D
        The sampled curve P(λ).
    points, graph : Line2D or Line3D or None
        The control points P_i and the control graph (None when not drawn).
    labels : list of Text
        The labels P_0 ... P_n.
    tangents : Quiver or Line3DCollection or None
        The tangent arrows DP_k of a Hermite spline.
    lam : numpy.ndarray
        The parameters at which the curve was sampled.
    ax : Axes
    tangent_scale : float
        Arrows are drawn as ``tangent_scale * DP_k``.
    """

    curve: object
    points: object
    graph: object
    labels: list
    tangents: object
    lam: np.ndarray
    ax: object
    tangent_scale: float = 1.0 / 3.0

    def update(self, curve, rescale=False):
        """Redraw for a new (or changed) ``curve``, reusing the artists.

        The number of samples stays the same; the domain is taken from the new curve.
        With ``rescale`` the axes limits follow the data.
        """
        lam, points = _sample(curve, len(self.lam))
        self.lam = lam
        set_line_points(self.curve, points)
        control = _control_points(curve)
        if control is not None and self.points is not None:
            set_line_points(self.points, control)
            set_line_points(self.graph, control)
            if self.labels:
                self.labels = _move_labels(self.ax, self.labels, control)
        if self.tangents is not None:
            self.tangents = _update_tangents(self.ax, self.tangents, curve, self.tangent_scale)
        if rescale:
            _rescale(self.ax)
        return self


def _draw_tangents(ax, points, tangents, scale):
    points = _pad3(points, ax)
    vectors = _pad3(tangents, ax) * scale
    kwargs = style("tangent")
    if _is_3d(ax):
        return ax.quiver(points[:, 0], points[:, 1], points[:, 2],
                         vectors[:, 0], vectors[:, 1], vectors[:, 2],
                         arrow_length_ratio=0.18, linewidth=1.8, **kwargs)
    return ax.quiver(points[:, 0], points[:, 1], vectors[:, 0], vectors[:, 1],
                     angles="xy", scale_units="xy", scale=1.0, width=0.006,
                     headwidth=4.0, headlength=5.0, headaxislength=4.5,
                     label=_tangent_label(scale),
                     **kwargs)


def _tangent_label(scale):
    if np.isclose(scale, 1.0 / 3.0):
        return r"tangents $DP_k / 3$"
    return r"tangents $DP_k$" if scale == 1 else rf"tangents ${scale:.3g}\,DP_k$"


def _update_tangents(ax, quiver, curve, scale):
    points = np.asarray(curve.points, dtype=float)
    tangents = np.asarray(curve.tangents, dtype=float)
    if _is_3d(ax) or len(quiver.get_offsets()) != len(points):
        quiver.remove()
        return _draw_tangents(ax, points, tangents, scale)
    quiver.set_offsets(points[:, :2])
    quiver.set_UVC(scale * tangents[:, 0], scale * tangents[:, 1])
    return quiver


def plot_curve(curve, ax=None, samples=400, control_graph=True, control_points=True,
               labels=None, tangents=None, tangent_scale=1.0 / 3.0, label=None, legend=True,
               **line_kwargs):
    """Draw a curve of the course with its control points and control graph.

    Parameters
    ----------
    curve : NaturalSpline, HermiteSpline, BezierCurve, BSplineCurve or callable
        The curve. A natural or Hermite spline passes through its points, which are drawn
        as its "control points"; any callable ``curve(lam) -> (m, dim)`` with a ``domain``
        attribute works too (without control points).
    ax : matplotlib Axes, optional
        Where to draw; when None a new figure is made, with a 3-D axes for a 3-D curve.
    samples : int
        Number of equally spaced parameters of ``curve.domain`` at which to sample.
    control_graph : bool
        Draw the control graph (7.2.1) through the control points.
    control_points : bool
        Draw the control points P_i.
    labels : bool, optional
        Write P_0 ... P_n beside the points (default: when there are at most 12).
    tangents : bool, optional
        Draw the tangent arrows DP_k of a Hermite spline (default: when the curve has
        ``tangents``).
    tangent_scale : float
        The arrows are drawn as ``tangent_scale * DP_k``. The default 1/3 makes the arrow
        tip the matching cubic Bézier control point (P_k + DP_k / 3), which keeps arrows
        the size of the curve.
    label : str, optional
        Legend entry of the curve (default ``P(λ)``).
    legend : bool
        Add a legend.
    **line_kwargs
        Overrides of the ``curve`` role's style.

    Returns
    -------
    CurveArtists
        ``.curve``, ``.points``, ``.graph``, ``.labels``, ``.tangents``, ``.lam``; call
        ``update(new_curve)`` to move them.

    Raises
    ------
    TypeError
        If ``curve`` is not a curve (not callable, or without a domain), or ``ax`` is not an
        Axes.
    ValueError
        If ``samples < 2``, ``ax`` is 2-D for a 3-D curve, or the curve returns an array
        that is not ``(m, 2)`` or ``(m, 3)``.

    Notes
    -----
    The curve is drawn as the polyline through ``P(λ_j)`` at ``samples`` equally spaced
    λ_j of the domain: [0, 1] for a Bézier curve (eq. 7.11), [λ_{d-1}, λ_{n+1}] for a
    B-spline (eq. 7.16), [0, n] for a Hermite or uniformly parametrized natural spline.
    """
    samples = _as_samples(samples)
    lam, points = _sample(curve, samples)
    dim = points.shape[1]
    ax = _axes_for(ax, dim)
    kwargs = _line_style("curve", label=label if label is not None else r"$P(\lambda)$")
    kwargs.update(line_kwargs)
    line = _plot_points(ax, points, **kwargs)

    control = _control_points(curve) if (control_graph or control_points) else None
    marker = graph = None
    texts = []
    if control is not None:
        graph = _plot_points(ax, control, **_line_style("control_graph", label="control graph"))
        graph.set_visible(bool(control_graph))
        if not control_graph:
            graph.set_label(None)
        marker = _plot_points(ax, control, **_line_style("control_points",
                                                          label="control points $P_i$"))
        marker.set_visible(bool(control_points))
        if not control_points:
            marker.set_label(None)
        if control_points and _want_labels(labels, len(control)):
            texts = _draw_labels(ax, control)

    arrows = None
    has_tangents = getattr(curve, "tangents", None) is not None and hasattr(curve, "points")
    if (has_tangents if tangents is None else tangents):
        if not has_tangents:
            raise TypeError("tangents=True needs a Hermite spline (a curve with points and "
                            f"tangents DP_k); got {type(curve).__name__}")
        arrows = _draw_tangents(ax, np.asarray(curve.points, float),
                                np.asarray(curve.tangents, float), tangent_scale)

    _geometry_axes(ax, dim)
    if legend:
        _legend(ax)
    return CurveArtists(curve=line, points=marker, graph=graph, labels=texts, tangents=arrows,
                        lam=lam, ax=ax, tangent_scale=tangent_scale)


# --------------------------------------------------------------------------- highlight

@dataclass
class HighlightArtists:
    """What :func:`plot_highlight` drew: one broad band per highlighted span.

    Attributes
    ----------
    bands : list of Line2D or Line3D
        One line per parameter interval, in the ``highlight`` role.
    intervals : list of (float, float)
        The parameter intervals drawn.
    ax : Axes
    """

    bands: list
    intervals: list
    ax: object
    samples: int = 60
    label: str = "highlighted spans"

    def update(self, curve, intervals):
        """Show the bands for ``curve`` over new ``intervals`` (span indices or pairs).

        When the number of bands is unchanged they are moved in place; only a change in
        their number re-plots them (which also rebuilds the legend, a third of an
        explorer's update time).
        """
        pairs = _as_intervals(curve, intervals)
        if len(pairs) == len(self.bands):
            for band, (a, b) in zip(self.bands, pairs):
                set_line_points(band, np.asarray(curve(np.linspace(a, b, self.samples)), dtype=float))
            self.intervals = pairs
            return self
        for band in self.bands:
            band.remove()
        fresh = plot_highlight(curve, intervals, ax=self.ax, samples=self.samples,
                               label=self.label)
        self.bands, self.intervals = fresh.bands, fresh.intervals
        return self


def _as_intervals(curve, spans):
    """Turn span indices or (lo, hi) pairs into parameter intervals inside the domain."""
    lo, hi = curve_domain(curve)
    knots = getattr(curve, "knots", None)
    intervals = []
    for span in spans:
        if np.ndim(span) == 0:
            if knots is None:
                raise TypeError("spans given as indices need a curve with knots (a B-spline "
                                "or natural spline); pass (lo, hi) parameter pairs instead")
            knots = np.asarray(knots, dtype=float)
            j = as_int(span, "spans")
            if not (0 <= j < len(knots) - 1 and knots[j] < knots[j + 1]
                    and lo <= knots[j] and knots[j + 1] <= hi):
                raise ValueError(f"spans must be indices j of non-empty knot spans "
                                 f"[λ_j, λ_(j+1)) inside the domain [{lo:g}, {hi:g}]; got {j}")
            intervals.append((float(knots[j]), float(knots[j + 1])))
        else:
            pair = as_float_array(span, "spans")
            if pair.shape != (2,) or not pair[0] <= pair[1]:
                raise ValueError(f"spans must hold (lo, hi) parameter pairs with lo <= hi; "
                                 f"got {span!r}")
            a, b = np.clip(pair, lo, hi)
            intervals.append((float(a), float(b)))
    return intervals


def plot_highlight(curve, spans, ax=None, samples=60, label="highlighted spans"):
    """Highlight pieces of a curve, e.g. the knot spans one control point moves (7.5.2 d).

    Parameters
    ----------
    curve : a curve of the course or a callable with a domain
        The curve to highlight.
    spans : sequence
        Either knot-span indices j, meaning [λ_j, λ_{j+1}) (what
        ``BSplineCurve.segments_affected_by(i)`` returns; for a natural spline, segment j
        between its points j and j+1), or ``(lo, hi)`` parameter intervals.
    ax : matplotlib Axes, optional
        Where to draw (usually the axes of :func:`plot_curve`).
    samples : int
        Samples per highlighted interval.
    label : str
        Legend entry.

    Returns
    -------
    HighlightArtists
        ``.bands`` (one line per interval) and ``.intervals``; ``update(curve, spans)``.

    Raises
    ------
    ValueError, TypeError
        If a span index is out of range or not an integer, a pair is not (lo, hi) with
        lo <= hi, or ``curve`` is not a curve.
    """
    samples = _as_samples(samples)
    intervals = _as_intervals(curve, spans)
    dim = _sample(curve, 2)[1].shape[1]
    ax = _axes_for(ax, dim)
    bands = []
    for k, (a, b) in enumerate(intervals):
        points = np.asarray(curve(np.linspace(a, b, samples)), dtype=float)
        bands.append(_plot_points(ax, points, **_line_style(
            "highlight", label=label if k == 0 else None)))
    _refresh_legend(ax)
    return HighlightArtists(bands=bands, intervals=intervals, ax=ax, samples=samples,
                            label=label)


# --------------------------------------------------------------------------- basis

def _is_bspline(obj):
    return hasattr(obj, "order") and getattr(obj, "knots", None) is not None and hasattr(obj, "basis")


def _is_bezier(obj):
    return (hasattr(obj, "degree") and hasattr(obj, "basis") and hasattr(obj, "control_points")
            and getattr(obj, "knots", None) is None)


def _is_hermite(obj):
    if isinstance(obj, str):
        return obj.lower() == "hermite"
    return getattr(obj, "tangents", None) is not None and hasattr(obj, "blending")


def _hermite_blending(lam):
    from course.hermite import HermiteSpline

    return HermiteSpline.blending(lam)


def _basis_model(curve_or_basis, samples):
    """``(lam, values (m, k), labels, symbol, knots or None, kind)`` for a basis."""
    obj = curve_or_basis
    if _is_hermite(obj):
        lam = np.linspace(0.0, 1.0, samples)
        values = _hermite_blending(lam)
        labels = [r"$H_0(\lambda)$ of $P_k$", r"$H_1(\lambda)$ of $P_{k+1}$",
                  r"$H_2(\lambda)$ of $DP_k$", r"$H_3(\lambda)$ of $DP_{k+1}$"]
        return lam, values, labels, "H_j", None, "hermite"
    if _is_bspline(obj):
        lo, hi = curve_domain(obj)
        lam = np.linspace(lo, hi, samples)
        values = np.asarray(obj.basis(lam), dtype=float)
        d = int(obj.order)
        labels = [f"$B_{{{i},{d}}}$" for i in range(values.shape[1])]
        return lam, values, labels, f"B_{{i,{d}}}", np.asarray(obj.knots, float), "bspline"
    if _is_bezier(obj):
        lam = np.linspace(0.0, 1.0, samples)
        values = np.asarray(obj.basis(lam), dtype=float)
        n = values.shape[1] - 1
        labels = [f"$BZ_{{{i},{n}}}$" for i in range(n + 1)]
        return lam, values, labels, f"BZ_{{i,{n}}}", None, "bernstein"
    raise TypeError("curve_or_basis must be a BezierCurve (Bernstein basis, eq. 7.12), a "
                    "BSplineCurve (B-spline basis, eq. 7.17), a HermiteSpline or the string "
                    f"'hermite' (eq. 7.10); got {type(obj).__name__}")


@dataclass
class BasisArtists:
    """What :func:`plot_basis` drew.

    Attributes
    ----------
    lines : list of Line2D
        One line per blending function, in order (n+1 of them for n+1 control points).
    knots : Line2D or None
        Ticks at the knot values λ_i (B-splines only); ``knot_values`` holds the values.
    guides : LineCollection or None
        Dotted vertical lines at the distinct knots.
    multiplicity : list of Text
        "×m" labels at repeated knots.
    sum : Line2D or None
        The sum of the functions (partition of unity).
    fill : PolyCollection or None
        The shaded area under the highlighted function.
    lam : numpy.ndarray
        The parameters of the samples.
    kind : str
        ``"bernstein"``, ``"bspline"`` or ``"hermite"``.
    ax : Axes
    """

    lines: list
    knots: object
    guides: object
    multiplicity: list
    sum: object
    fill: object
    lam: np.ndarray
    kind: str
    ax: object
    knot_values: np.ndarray = None
    symbol: str = ""
    highlight: int = None
    partition_of_unity: bool = True
    legend: bool = True

    def update(self, curve_or_basis, highlight="keep"):
        """Redraw for a new basis: lines are reused, added or removed as the count changes."""
        if highlight != "keep":
            self.highlight = highlight
        lam, values, labels, symbol, knots, kind = _basis_model(curve_or_basis, len(self.lam))
        self.lam, self.kind, self.symbol = lam, kind, symbol
        ax = self.ax
        for line in self.lines[values.shape[1]:]:
            line.remove()
        self.lines = self.lines[:values.shape[1]]
        for i in range(values.shape[1]):
            if i < len(self.lines):
                self.lines[i].set_data(lam, values[:, i])
                self.lines[i].set_label(labels[i])
            else:
                self.lines.append(_basis_line(ax, lam, values[:, i], i, labels[i]))
        self._redraw_decorations(values, knots)
        ax.set_ylabel(_basis_ylabel(symbol))
        ax.set_xlim(lam[0], lam[-1])
        if self.legend:
            _basis_legend(ax, len(self.lines))
        return self

    def _redraw_decorations(self, values, knots):
        ax = self.ax
        for artist in [self.knots, self.guides, self.sum, self.fill] + list(self.multiplicity):
            if artist is not None:
                artist.remove()
        self.knots, self.guides, self.multiplicity = _draw_knots(ax, knots, self.lam)
        self.knot_values = knots
        self.sum = None
        if self.partition_of_unity and self.kind != "hermite":
            self.sum = ax.plot(self.lam, values.sum(axis=1),
                               **_line_style("sum", label=rf"$\Sigma_i\, {self.symbol} = 1$"))[0]
        self.fill = None
        if self.highlight is not None:
            i = as_int(self.highlight, "highlight", minimum=0, maximum=values.shape[1] - 1,
                       rule="the index of a blending function")
            color, _ = basis_style(i)
            self.fill = ax.fill_between(self.lam, 0.0, values[:, i], color=color,
                                        **style("basis_highlight"))
            for k, line in enumerate(self.lines):
                line.set_linewidth(3.4 if k == i else ROLE_STYLES["basis"]["linewidth"])
                line.set_alpha(1.0 if k == i else 0.55)
        else:
            for line in self.lines:
                line.set_linewidth(ROLE_STYLES["basis"]["linewidth"])
                line.set_alpha(1.0)


def _basis_ylabel(symbol):
    return rf"blending functions ${symbol}(\lambda)$"


def _basis_line(ax, lam, values, i, label):
    color, dash = basis_style(i)
    return ax.plot(lam, values, color=color, linestyle=dash, label=label, **style("basis"))[0]


def _draw_knots(ax, knots, lam):
    """Ticks at the knots on the λ axis, dotted guides and ×m at repeated knots."""
    if knots is None:
        return None, None, []
    from matplotlib.collections import LineCollection

    lo, hi = lam[0], lam[-1]
    inside = knots[(knots >= lo - 1e-12) & (knots <= hi + 1e-12)]
    values, counts = np.unique(inside, return_counts=True)
    transform = ax.get_xaxis_transform()  # x in data, y in axes fraction
    ticks = ax.plot(inside, np.zeros_like(inside), transform=transform,
                    **_line_style("knots", label=r"knots $\lambda_i$"))[0]
    guides = LineCollection([[(v, 0.0), (v, 1.0)] for v in values], transform=transform,
                            **style("knot_guides"))
    ax.add_collection(guides, autolim=False)
    texts = [ax.text(v, 1.01, f"×{c}", transform=transform, fontsize=9, ha="center",
                     va="bottom", color="0.25")
             for v, c in zip(values, counts) if c > 1]
    return ticks, guides, texts


def _basis_legend(ax, n_functions):
    handles, labels = ax.get_legend_handles_labels()
    if not handles:
        return
    ncol = 1 if n_functions <= 5 else 2 if n_functions <= 12 else 3
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, ncol=ncol,
              frameon=False, fontsize="small", handlelength=1.8)


def plot_basis(curve_or_basis, ax=None, samples=400, partition_of_unity=True, highlight=None,
               legend=True):
    """Draw the blending functions of a curve: Bernstein, B-spline or Hermite.

    Parameters
    ----------
    curve_or_basis : BezierCurve, BSplineCurve, HermiteSpline or "hermite"
        A Bézier curve gives its Bernstein polynomials BZ_{i,n} (eq. 7.12); a B-spline its
        functions B_{i,d} (eq. 7.17) over its domain, with the knots marked; a Hermite
        spline (or the string ``"hermite"``) the four blending functions of eq. 7.10 on
        one segment, 0 <= λ <= 1.
    ax : matplotlib Axes, optional
        A 2-D axes; a new figure when None.
    samples : int
        Number of λ values.
    partition_of_unity : bool
        Also draw the sum of the functions (1 everywhere for Bernstein and B-spline bases).
    highlight : int, optional
        Index of one function to emphasise and shade (e.g. the one of a dragged point).
    legend : bool
        Add a legend naming every function.

    Returns
    -------
    BasisArtists
        ``.lines`` (one per function), ``.knots``, ``.sum``, ...; ``update(new_curve)``.

    Raises
    ------
    TypeError
        If ``curve_or_basis`` has no basis, or ``ax`` is not an Axes.
    ValueError
        If ``ax`` is a 3-D axes, ``samples < 2`` or ``highlight`` is out of range.

    Notes
    -----
    The curve is the weighted sum of these functions, ``P(λ) = Σ P_i B_i(λ)``, so the
    value of function i at λ is how strongly P_i pulls the curve there (7.2.1). For
    Bernstein and B-spline bases the functions are non-negative and sum to 1, which is why
    the curve lies in the convex hull of its control points (7.4.2 d).
    """
    samples = _as_samples(samples)
    lam, values, labels, symbol, knots, kind = _basis_model(curve_or_basis, samples)
    if highlight is not None:
        as_int(highlight, "highlight", minimum=0, maximum=values.shape[1] - 1,
               rule="the index of a blending function")
    if ax is None:
        ax = _new_axes(2, _SIZE_BASIS)
    _check_ax(ax)
    if _is_3d(ax):
        raise ValueError("ax must be a 2-D axes for blending functions; got a 3-D axes")
    _tidy(ax)
    lines = [_basis_line(ax, lam, values[:, i], i, labels[i]) for i in range(values.shape[1])]
    artists = BasisArtists(lines=lines, knots=None, guides=None, multiplicity=[], sum=None,
                           fill=None, lam=lam, kind=kind, ax=ax, symbol=symbol, highlight=highlight,
                           partition_of_unity=partition_of_unity, legend=legend)
    artists._redraw_decorations(values, knots)
    ax.set_xlim(lam[0], lam[-1])
    top = 1.08 if kind != "hermite" else max(1.08, float(values.max()) + 0.08)
    ax.set_ylim(min(-0.04, float(values.min()) - 0.04), top)
    ax.set_xlabel(r"$\lambda$")
    ax.set_ylabel(_basis_ylabel(symbol))
    if legend:
        _basis_legend(ax, len(lines))
    return artists


# --------------------------------------------------------------------------- de Casteljau

def _check_lam(lam):
    if isinstance(lam, (str, bytes)) or np.ndim(lam) != 0:
        raise TypeError(f"lam must be one number in [0, 1]; got {lam!r}")
    value = float(as_float_array(lam, "lam"))
    check_finite(np.asarray(value), "lam")
    if not 0.0 <= value <= 1.0:
        raise ValueError(f"lam must lie in [0, 1], the domain of a Bézier curve (eq. 7.11); "
                         f"got {value:g}")
    return value


def _naive_levels(points, lam):
    """Every level of de Casteljau's construction: level r has n+1-r points."""
    levels = [points]
    while len(levels[-1]) > 1:
        previous = levels[-1]
        levels.append((1.0 - lam) * previous[:-1] + lam * previous[1:])
    return levels


def _casteljau_levels(curve, lam):
    """Levels 0 .. n of the construction, from the curve's own ``de_casteljau``."""
    points = np.asarray(curve.control_points, dtype=float)
    n = len(points) - 1
    result = curve.de_casteljau(lam) if hasattr(curve, "de_casteljau") else None
    levels = None
    if isinstance(result, tuple) and len(result) == 2 and not isinstance(result[1], np.ndarray):
        result = result[1]          # (point, levels)
    if isinstance(result, (list, tuple)):
        levels = [np.asarray(level, dtype=float).reshape(-1, points.shape[1]) for level in result]
        if len(levels) == n:        # without level 0
            levels = [points] + levels
    if levels is None or [len(level) for level in levels] != list(range(n + 1, 0, -1)):
        levels = _naive_levels(points, lam)
    return levels


@dataclass
class DeCasteljauArtists:
    """What :func:`plot_de_casteljau` drew.

    Attributes
    ----------
    levels : list of Line2D or Line3D
        ``levels[r-1]`` is level r = 1 .. n of the construction (n+1-r points joined by
        the construction lines); the last one is the single point P(λ).
    point : Line2D or Line3D
        The point P(λ) (the same object as ``levels[-1]``; for degree 0, where there are no
        levels, the only control point).
    curve, traced : Line2D or Line3D or None
        The whole curve, faint, and its part for parameters 0 .. λ.
    points, graph : Line2D or Line3D
        Level 0: the control points and the control graph.
    labels : list of Text
    lam : float
    ax : Axes
    """

    levels: list
    point: object
    curve: object
    traced: object
    points: object
    graph: object
    labels: list
    lam: float
    ax: object
    samples: int = 300

    def update(self, curve, lam):
        """Redraw the construction for ``curve`` at parameter ``lam`` (any degree)."""
        lam = _check_lam(lam)
        levels = _casteljau_levels(curve, lam)
        self.lam = lam
        if len(levels) - 1 != len(self.levels):  # the degree changed: new construction lines
            for line in set(self.levels) | {self.point}:
                line.remove()
            self.levels, self.point = _draw_levels(self.ax, levels, lam)
        else:
            for line, level in zip(self.levels, levels[1:]):
                set_line_points(line, level)
            set_line_points(self.point, levels[-1])
        set_line_points(self.points, levels[0])
        set_line_points(self.graph, levels[0])
        if self.labels:
            self.labels = _move_labels(self.ax, self.labels, levels[0])
        if self.curve is not None:
            set_line_points(self.curve, curve(np.linspace(0.0, 1.0, self.samples)))
            set_line_points(self.traced, curve(np.linspace(0.0, lam, self.samples)))
        old, new = self.point.get_label(), _point_legend(lam)
        self.point.set_label(new)
        _relabel_legend(self.ax, old, new)
        return self


def _draw_levels(ax, levels, lam):
    """Lines of levels 1 .. n (the last is the point P(λ)); for degree 0 only the point."""
    n = len(levels) - 1
    colors = _level_colors(max(n - 1, 1))
    lines = []
    for r, level in enumerate(levels[1:-1], start=1):
        lines.append(_plot_points(ax, level, **_line_style(
            "construction", color=colors[r - 1], label="construction lines" if r == 1 else None)))
    point = _plot_points(ax, levels[-1], **_line_style("point", label=_point_legend(lam)))
    if n >= 1:
        lines.append(point)
    return lines, point


def _point_legend(lam):
    return rf"$P(\lambda)$, $\lambda = {lam:.2f}$"


def _level_colors(n):
    """Construction colours from bluish green (level 1) darkening towards level n-1."""
    from matplotlib.colors import to_rgb

    base = np.array(to_rgb(_C["bluish_green"]))
    return [tuple(base * (1.0 - 0.45 * (r - 1) / max(n - 1, 1))) for r in range(1, n + 1)]


def plot_de_casteljau(curve, lam, ax=None, show_curve=True, labels=None, legend=True,
                      samples=300):
    """Draw de Casteljau's construction of a Bézier curve at one parameter λ.

    Parameters
    ----------
    curve : BezierCurve
        The curve (its control points are level 0).
    lam : float
        The parameter, 0 <= λ <= 1.
    ax : matplotlib Axes, optional
        Where to draw (3-D for a 3-D curve); a new figure when None.
    show_curve : bool
        Draw the whole curve faintly and its part 0 .. λ solid, so that the point is seen
        tracing the curve.
    labels : bool, optional
        Label P_0 ... P_n (default: at most 12 points).
    legend : bool
        Add a legend.
    samples : int
        Samples of the curve.

    Returns
    -------
    DeCasteljauArtists
        ``.levels`` (n lines, level 1 .. n), ``.point``, ``.curve``, ``.traced``, ...;
        ``update(curve, lam)``.

    Raises
    ------
    TypeError
        If ``curve`` is not a Bézier curve or ``lam`` is not one number.
    ValueError
        If ``lam`` is outside [0, 1].

    Notes
    -----
    Level r of the construction holds the points
    ``P_i^r = (1 - λ) P_i^{r-1} + λ P_{i+1}^{r-1}``, i = 0 .. n-r, each dividing a
    construction line of the level before in the ratio λ : 1 - λ. The last level is one
    point, P(λ). This is the recursion of eq. 7.14 read on the points instead of the
    blending functions.
    """
    if not (_is_bezier(curve) and callable(curve)):
        raise TypeError(f"curve must be a BezierCurve (with control_points); got "
                        f"{type(curve).__name__}")
    lam = _check_lam(lam)
    samples = _as_samples(samples)
    levels = _casteljau_levels(curve, lam)
    n = len(levels) - 1
    dim = levels[0].shape[1]
    ax = _axes_for(ax, dim)
    whole = traced = None
    if show_curve:
        whole = _plot_points(ax, np.asarray(curve(np.linspace(0.0, 1.0, samples))),
                             **_line_style("curve", alpha=0.3, label=None))
        traced = _plot_points(ax, np.asarray(curve(np.linspace(0.0, lam, samples))),
                              **_line_style("curve", label=r"$P(\lambda)$"))
    control = _draw_control(ax, levels[0], _want_labels(labels, n + 1))
    lines, point = _draw_levels(ax, levels, lam)
    _geometry_axes(ax, dim)
    if legend:
        _legend(ax)
    return DeCasteljauArtists(levels=lines, point=point, curve=whole, traced=traced,
                              points=control.points, graph=control.graph,
                              labels=control.labels, lam=lam, ax=ax, samples=samples)


# --------------------------------------------------------------------------- convex hull

def _cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def convex_hull(points):
    """Indices of the 2-D convex hull's vertices, counter-clockwise (Andrew's monotone chain).

    Parameters
    ----------
    points : array_like, shape (N, 2)

    Returns
    -------
    numpy.ndarray of int
        Indices into ``points`` of the hull's corners in counter-clockwise order, starting
        at the lowest-x (then lowest-y) point. Points on an edge (collinear) are not
        corners. One index for coincident points, two for collinear ones.

    Raises
    ------
    ValueError, TypeError
        If ``points`` is not an ``(N, 2)`` array of finite numbers with N >= 1.

    Notes
    -----
    Sort the points by x (then y); walk left to right keeping the lower chain, right to
    left keeping the upper chain, dropping the last kept point while it does not make a
    left (counter-clockwise) turn. O(N log N). The 7.4.2 (d) property: a Bézier curve
    lies inside the hull of its control points.
    """
    points = as_points(points, "points", dims=(2,))
    order = np.lexsort((points[:, 1], points[:, 0]))
    unique = [order[0]]
    for index in order[1:]:  # drop duplicates, which would make zero-length edges
        if not np.array_equal(points[index], points[unique[-1]]):
            unique.append(index)
    if len(unique) <= 2:
        return np.array(unique, dtype=int)
    tolerance = 1e-12 * max(float(np.ptp(points, axis=0).max()), 1.0) ** 2

    def chain(indices):
        kept = []
        for index in indices:
            while len(kept) >= 2 and _cross(points[kept[-2]], points[kept[-1]],
                                            points[index]) <= tolerance:
                kept.pop()
            kept.append(index)
        return kept

    lower = chain(unique)
    upper = chain(unique[::-1])
    return np.array(lower[:-1] + upper[:-1], dtype=int)


#: Points beyond which the brute-force 3-D hull would be slow (it tries every triple).
_HULL3D_MAX_POINTS = 80


def convex_hull_3d(points):
    """Faces of the 3-D convex hull of a few points, each a list of point indices.

    Parameters
    ----------
    points : array_like, shape (N, 3)
        At most 80 points (control points, not point clouds).

    Returns
    -------
    list of numpy.ndarray of int
        Each face's corners in order around the face. Coplanar points on one face give
        one polygon. When all points are coplanar the single face is the 2-D hull.

    Raises
    ------
    ValueError, TypeError
        If ``points`` is not ``(N, 3)`` finite numbers, or N > 80.

    Notes
    -----
    Brute force, O(N^4) but vectorised: a plane through three points carries a face of
    the hull when every point lies on one side of it. The points on that plane are then
    ordered by the 2-D monotone chain of :func:`convex_hull` in the plane's coordinates.
    """
    points = as_points(points, "points", dims=(3,))
    if len(points) > _HULL3D_MAX_POINTS:
        raise ValueError(f"points must be at most {_HULL3D_MAX_POINTS} points for the 3-D hull "
                         f"(it is meant for control points); got {len(points)}")
    centre = points.mean(axis=0)
    spread = float(np.ptp(points, axis=0).max()) or 1.0
    local = (points - centre) / spread
    tolerance = 1e-9
    if len(points) < 3:
        return [np.arange(len(points))]
    triples = np.array(list(combinations(range(len(points)), 3)))
    a, b, c = local[triples[:, 0]], local[triples[:, 1]], local[triples[:, 2]]
    normals = np.cross(b - a, c - a)
    lengths = np.linalg.norm(normals, axis=1)
    good = lengths > 1e-12
    if not np.any(good):  # all points on one line: the hull is the segment between its ends
        far = np.argmax(np.linalg.norm(local - local[0], axis=1))
        along = np.argsort(local @ (local[far] - local[0]))
        return [np.array([along[0], along[-1]])]
    triples, a, normals = triples[good], a[good], normals[good] / lengths[good, None]
    # Signed distance of every point from every candidate plane, shape (triples, N).
    distances = np.einsum("tk,tnk->tn", normals, local[None, :, :] - a[:, None, :])
    on_one_side = np.all(distances <= tolerance, axis=1) | np.all(distances >= -tolerance, axis=1)
    faces, seen = [], set()
    for t in np.flatnonzero(on_one_side):
        members = tuple(np.flatnonzero(np.abs(distances[t]) <= tolerance))
        if members in seen:
            continue
        seen.add(members)
        normal = normals[t]
        u = local[triples[t, 1]] - local[triples[t, 0]]
        u /= np.linalg.norm(u)
        v = np.cross(normal, u)
        plane = np.column_stack([local[list(members)] @ u, local[list(members)] @ v])
        order = convex_hull(plane)
        faces.append(np.asarray(members)[order])
    return faces


@dataclass
class HullArtists:
    """What :func:`plot_convex_hull` drew.

    Attributes
    ----------
    patch : Polygon (2-D) or Poly3DCollection (3-D)
        The shaded hull.
    vertices : numpy.ndarray or list
        Hull corner indices (2-D) or faces (3-D), as :func:`convex_hull` /
        :func:`convex_hull_3d` return them.
    ax : Axes
    """

    patch: object
    vertices: object
    ax: object

    def update(self, points):
        """Reshape the hull for new ``points``."""
        points = _hull_points(points)
        if _is_3d(self.ax):
            self.vertices = _hull_faces(points)
            points3 = _pad3(points, self.ax)
            self.patch.set_verts([points3[face] for face in self.vertices])
        else:
            self.vertices = convex_hull(points)
            self.patch.set_xy(points[self.vertices])
        return self


def _hull_points(points):
    """The points of a hull: an array, or the control points of a curve."""
    if callable(points):
        control = _control_points(points)
        if control is None:
            raise TypeError(f"points must be an (N, dim) array or a curve with control points; "
                            f"got {type(points).__name__}")
        points = control
    return as_points(points, "points")


def _hull_faces(points):
    if points.shape[1] == 3:
        return convex_hull_3d(points)
    return [convex_hull(points)]


def plot_convex_hull(points, ax=None, label="convex hull", **patch_kwargs):
    """Shade the convex hull of points (7.4.2 d: a Bézier curve lies inside it).

    Parameters
    ----------
    points : array_like, shape (N, dim), or a curve with control points
        The points, ``dim`` 2 or 3.
    ax : matplotlib Axes, optional
        Where to draw (3-D axes for 3-D points); a new figure when None.
    label : str
        Legend entry.
    **patch_kwargs
        Overrides of the ``hull`` role's style.

    Returns
    -------
    HullArtists
        ``.patch`` and ``.vertices``; ``update(points)``.

    Raises
    ------
    ValueError, TypeError
        If the points are not an ``(N, 2)`` or ``(N, 3)`` array of finite numbers, or more
        than 80 points in 3-D.

    Notes
    -----
    The 2-D hull is Andrew's monotone chain (:func:`convex_hull`); the 3-D hull is a brute
    force over triples (:func:`convex_hull_3d`), fine for control points. Both are
    written here because SciPy is not a run-time dependency of the course.
    """
    points = _hull_points(points)
    dim = points.shape[1]
    ax = _axes_for(ax, dim)
    kwargs = style("hull", label=label)
    kwargs.update(patch_kwargs)
    if dim == 3 or _is_3d(ax):
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        points3 = _pad3(points, ax)
        faces = _hull_faces(points)
        patch = Poly3DCollection([points3[face] for face in faces], **kwargs)
        ax.add_collection3d(patch)
        vertices = faces
    else:
        from matplotlib.patches import Polygon

        vertices = convex_hull(points)
        patch = Polygon(points[vertices], closed=True, **kwargs)
        ax.add_patch(patch)
    ax.update_datalim(points[:, :2])
    _rescale(ax)
    _geometry_axes(ax, dim)
    _refresh_legend(ax)
    return HullArtists(patch=patch, vertices=vertices, ax=ax)


# --------------------------------------------------------------------------- surfaces

def _surface_mesh(surface, samples):
    mesh = surface.mesh(*samples)
    if isinstance(mesh, np.ndarray) and mesh.ndim == 3 and mesh.shape[-1] == 3:
        X, Y, Z = (mesh[..., k] for k in range(3))
    else:
        X, Y, Z = (np.asarray(part, dtype=float) for part in mesh)
    return X, Y, Z


@dataclass
class SurfaceArtists:
    """What :func:`plot_surface` drew.

    Attributes
    ----------
    surface : Poly3DCollection
        The shaded patch.
    net : Line3DCollection or None
        The control net: the rows and columns of the control grid joined.
    points : Line3D or None
        The control points P_{i,j}.
    mesh : tuple of numpy.ndarray
        ``(X, Y, Z)`` as drawn, from ``surface.mesh``.
    ax : Axes3D
    """

    surface: object
    net: object
    points: object
    mesh: tuple
    ax: object
    samples: tuple = (30, 30)
    surface_kwargs: dict = field(default_factory=dict)

    def update(self, surface):
        """Redraw for a changed surface: the patch is rebuilt, the net lines moved.

        matplotlib cannot move the vertices of a shaded surface in place, so the patch is
        replaced (on the same axes, keeping the view); everything else is updated.
        """
        self.mesh = _surface_mesh(surface, self.samples)
        self.surface.remove()
        self.surface = self.ax.plot_surface(*self.mesh, **self.surface_kwargs)
        grid = _control_grid(surface)
        if self.net is not None:
            self.net.set_segments(_net_segments(grid))
        if self.points is not None:
            set_line_points(self.points, grid.reshape(-1, 3))
        return self


def _control_grid(surface):
    grid = getattr(surface, "control_grid", None)
    if grid is None:
        grid = getattr(surface, "control_points", None)
    grid = np.asarray(grid, dtype=float)
    if grid.ndim != 3 or grid.shape[2] != 3:
        raise ValueError(f"surface must have a 3-D control grid of shape (m+1, n+1, 3) to be "
                         f"drawn in space; got shape {grid.shape}")
    return grid


def _net_segments(grid):
    return [row for row in grid] + [grid[:, j] for j in range(grid.shape[1])]


def plot_surface(surface, ax=None, control_net=True, samples=(30, 30), legend=True,
                 **surface_kwargs):
    """Draw a Bézier surface (eq. 7.15) in 3-D with its control net.

    Parameters
    ----------
    surface : BezierSurface
        A surface with ``mesh(nu, nv)`` and ``control_grid`` of shape (m+1, n+1, 3).
    ax : Axes3D, optional
        A 3-D axes; a new figure when None.
    control_net : bool
        Draw the control points P_{i,j} and the net joining them along rows and columns.
    samples : (int, int)
        Numbers of λ and γ values of the mesh.
    legend : bool
        Add a legend for the net.
    **surface_kwargs
        Overrides of the ``surface`` role's style (for ``Axes3D.plot_surface``).

    Returns
    -------
    SurfaceArtists
        ``.surface``, ``.net``, ``.points``, ``.mesh``; ``update(surface)``.

    Raises
    ------
    TypeError
        If ``surface`` has no ``mesh`` method, or ``ax`` is not an Axes.
    ValueError
        If ``ax`` is a 2-D axes, ``samples`` are not two integers >= 2, or the surface is
        planar (dim 2).

    Notes
    -----
    Each curve of constant γ on the patch is a Bézier curve in λ whose control points are
    themselves moving along Bézier curves in γ; the net shows these control points, and
    the patch lies in their convex hull, like a curve (7.4.3).
    """
    if not hasattr(surface, "mesh"):
        raise TypeError(f"surface must be a BezierSurface (with a mesh method); got "
                        f"{type(surface).__name__}")
    try:
        nu, nv = samples
    except (TypeError, ValueError):
        raise ValueError(f"samples must be two integers (nu, nv); got {samples!r}") from None
    samples = (_as_samples(nu), _as_samples(nv))
    grid = _control_grid(surface)
    ax = _axes_for(ax, 3)
    if not _is_3d(ax):
        raise ValueError("ax must be a 3-D axes for a surface (projection='3d')")
    kwargs = style("surface")
    kwargs.update(surface_kwargs)
    kwargs.setdefault("rstride", 1)
    kwargs.setdefault("cstride", 1)
    mesh = _surface_mesh(surface, samples)
    patch = ax.plot_surface(*mesh, **kwargs)
    net = markers = None
    if control_net:
        from mpl_toolkits.mplot3d.art3d import Line3DCollection

        net = Line3DCollection(_net_segments(grid), label="control net",
                               **style("control_net"))
        ax.add_collection3d(net)
        markers = _plot_points(ax, grid.reshape(-1, 3), **_line_style(
            "control_points", markersize=6, label=r"control points $P_{i,j}$"))
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    ax.set_zlabel("$z$")
    ax.set_aspect("equal", adjustable="datalim")
    if legend and control_net:
        _legend(ax)
    return SurfaceArtists(surface=patch, net=net, points=markers, mesh=mesh, ax=ax,
                          samples=samples, surface_kwargs=kwargs)


# --------------------------------------------------------------------------- fractals

@dataclass
class FractalArtists:
    """What a ``plot_fractal_*`` function drew.

    Attributes
    ----------
    artist : matplotlib Artist
        The main artist (Line2D, LineCollection, PolyCollection, AxesImage ...).
    kind : str
        ``"points"``, ``"polyline"``, ``"segments"``, ``"triangles"``, ``"intervals"``,
        ``"circles"``, ``"profile"``, ``"terrain"`` or ``"escape"``.
    ax : Axes
    fill : Artist or None
        A filled region drawn with the main artist (profile, closed polyline).
    options : dict
        The drawing options, reused by ``update``.
    """

    artist: object
    kind: str
    ax: object
    fill: object = None
    options: dict = field(default_factory=dict)

    def update(self, data, **options):
        """Show new fractal ``data`` of the same kind (e.g. another depth), reusing artists."""
        merged = dict(self.options)
        merged.update(options)
        updater = _FRACTAL_UPDATERS[self.kind]
        updater(self, data, merged)
        self.options = merged
        return self


def _fractal_axes(ax, dim=2, size=None):
    ax = _axes_for(ax, dim, size)
    return ax


def _finish_fractal_geometry(ax):
    ax.set_aspect("equal", adjustable="datalim")
    _rescale(ax)


def plot_fractal_points(points, ax=None, size=None, color=None):
    """Draw a fractal point set, e.g. the chaos game or the Barnsley fern (self-affine, 7.6.1).

    Parameters
    ----------
    points : array_like, shape (N, 2)
    ax : matplotlib Axes, optional
    size : float, optional
        Marker size in points (default shrinks with N).
    color : color, optional
        Default: the ``fractal_points`` role's bluish green.

    Returns
    -------
    FractalArtists
        ``.artist`` is a Line2D of markers (rasterized for large N); ``update(points)``.
    """
    points = as_points(points, "points", dims=(2,))
    ax = _fractal_axes(ax)
    size = float(size) if size is not None else float(np.clip(60.0 / np.sqrt(len(points)), 0.3, 4))
    kwargs = _line_style("fractal_points", markersize=size)
    if color is not None:
        kwargs["color"] = color
    line = ax.plot(points[:, 0], points[:, 1], rasterized=len(points) > 5000, **kwargs)[0]
    _finish_fractal_geometry(ax)
    return FractalArtists(artist=line, kind="points", ax=ax)


def _update_points(artists, data, options):
    points = as_points(data, "points", dims=(2,))
    artists.artist.set_data(points[:, 0], points[:, 1])
    _rescale(artists.ax)


def plot_fractal_polyline(points, ax=None, closed=False, fill=None, **line_kwargs):
    """Draw a fractal polyline, e.g. the Koch curve or snowflake (self-similar, 7.6.1).

    Parameters
    ----------
    points : array_like, shape (N, 2)
        The vertices in order.
    ax : matplotlib Axes, optional
    closed : bool
        Join the last vertex to the first (not needed when the last row repeats the first,
        as :func:`course.fractals.koch_snowflake` returns it).
    fill : bool, optional
        Shade the inside (default: when the polyline is closed).
    **line_kwargs
        Overrides of the ``fractal_line`` role's style.

    Returns
    -------
    FractalArtists
        ``.artist`` (Line2D), ``.fill`` (PolyCollection or None); ``update(points)``.
    """
    points = as_points(points, "points", dims=(2,), min_points=2)
    ax = _fractal_axes(ax)
    drawn = np.vstack([points, points[:1]]) if closed else points
    kwargs = _line_style("fractal_line")
    kwargs.update(line_kwargs)
    line = ax.plot(drawn[:, 0], drawn[:, 1], **kwargs)[0]
    patch = None
    closed_shape = closed or np.array_equal(points[0], points[-1])
    if closed_shape if fill is None else fill:
        patch = _add_fill(ax, points, "fractal_fill")
    _finish_fractal_geometry(ax)
    return FractalArtists(artist=line, kind="polyline", ax=ax, fill=patch,
                          options=dict(closed=closed))


def _add_fill(ax, vertices, role):
    """A filled region as a PolyCollection (a Polygon patch with thousands of vertices makes
    matplotlib's limit updates slow); the outline drawn with it sets the limits."""
    from matplotlib.collections import PolyCollection

    fill = PolyCollection([vertices], **style(role))
    ax.add_collection(fill, autolim=False)
    return fill


def _update_polyline(artists, data, options):
    points = as_points(data, "points", dims=(2,), min_points=2)
    drawn = np.vstack([points, points[:1]]) if options.get("closed") else points
    artists.artist.set_data(drawn[:, 0], drawn[:, 1])
    if artists.fill is not None:
        artists.fill.set_verts([points])
    _rescale(artists.ax)


def _as_segments(segments, name="segments"):
    array = check_finite(as_float_array(segments, name), name)
    if array.ndim != 3 or array.shape[1:] != (2, 2):
        raise ValueError(f"{name} must have shape (k, 2, 2): k segments of two 2-D end points; "
                         f"got {array.shape}")
    return array


def _segment_widths(segments, max_width):
    """``(shade, widths)``: by level for a binary-heap tree, else by segment length.

    :func:`course.fractals.fractal_tree` returns 2**(depth+1) - 1 segments in heap order
    (level k is ``segments[2**k - 1 : 2**(k+1) - 1]``); branches then thin level by level
    however the jitter changed their lengths. Other segment sets thin with length.
    """
    count = len(segments)
    if count and (count + 1) & count == 0:  # 2**(depth+1) - 1 segments: a tree
        level = np.floor(np.log2(np.arange(1, count + 1))).astype(float)
        shade = 1.0 / (1.0 + level)
        return shade, np.clip(max_width * 0.7 ** level, 0.4, max_width)
    lengths = np.linalg.norm(segments[:, 1] - segments[:, 0], axis=1)
    longest = lengths.max() if count and lengths.max() > 0 else 1.0
    return lengths, np.clip(max_width * np.sqrt(lengths / longest), 0.4, max_width)


def plot_fractal_segments(segments, ax=None, max_width=5.0, cmap=None):
    """Draw line segments, e.g. the branches of a fractal tree (statistically self-similar).

    Parameters
    ----------
    segments : array_like, shape (k, 2, 2)
        Each segment's two end points.
    ax : matplotlib Axes, optional
    max_width : float
        Line width of the trunk. A tree in the heap order of
        :func:`course.fractals.fractal_tree` (2**(depth+1) - 1 segments) thins and changes
        colour level by level; other segment sets by length.
    cmap : str, optional
        Colour map (default the ``branches`` role's).

    Returns
    -------
    FractalArtists
        ``.artist`` (LineCollection); ``update(segments)``.
    """
    from matplotlib.collections import LineCollection

    segments = _as_segments(segments)
    ax = _fractal_axes(ax)
    lengths, widths = _segment_widths(segments, max_width)
    kwargs = style("branches")
    cmap = cmap or kwargs.pop("cmap")
    kwargs.pop("cmap", None)
    collection = LineCollection(segments, linewidths=widths, cmap=cmap, **kwargs)
    collection.set_array(lengths)
    ax.add_collection(collection)
    _finish_fractal_geometry(ax)
    return FractalArtists(artist=collection, kind="segments", ax=ax,
                          options=dict(max_width=max_width))


def _update_segments(artists, data, options):
    segments = _as_segments(data)
    lengths, widths = _segment_widths(segments, options.get("max_width", 5.0))
    artists.artist.set_segments(segments)
    artists.artist.set_linewidths(widths)
    artists.artist.set_array(lengths)
    artists.artist.autoscale()
    artists.ax.update_datalim(segments.reshape(-1, 2))
    _rescale(artists.ax)


def _as_triangles(triangles):
    array = check_finite(as_float_array(triangles, "triangles"), "triangles")
    if array.ndim != 3 or array.shape[2] != 2 or array.shape[1] < 3:
        raise ValueError(f"triangles must have shape (k, 3, 2): k polygons of 2-D corners; "
                         f"got {array.shape}")
    return array


def plot_fractal_triangles(triangles, ax=None, **patch_kwargs):
    """Draw filled polygons, e.g. the Sierpinski triangle's (3**depth, 3, 2) triangles.

    Returns
    -------
    FractalArtists
        ``.artist`` (PolyCollection); ``update(triangles)``.
    """
    from matplotlib.collections import PolyCollection

    triangles = _as_triangles(triangles)
    ax = _fractal_axes(ax)
    kwargs = style("fractal_patches")
    kwargs.update(patch_kwargs)
    collection = PolyCollection(triangles, **kwargs)
    ax.add_collection(collection)
    ax.update_datalim(triangles.reshape(-1, 2))
    _finish_fractal_geometry(ax)
    return FractalArtists(artist=collection, kind="triangles", ax=ax)


def _update_triangles(artists, data, options):
    triangles = _as_triangles(data)
    artists.artist.set_verts(triangles)
    artists.ax.update_datalim(triangles.reshape(-1, 2))
    _rescale(artists.ax)


def _as_interval_levels(intervals):
    """A list of levels, each (k, 2) intervals; a single (k, 2) array is one level."""
    if isinstance(intervals, np.ndarray) or (
            isinstance(intervals, (list, tuple)) and intervals and np.ndim(intervals[0]) == 1):
        intervals = [intervals]
    levels = []
    for level in intervals:
        array = check_finite(as_float_array(level, "intervals"), "intervals")
        if array.ndim != 2 or array.shape[1] != 2:
            raise ValueError(f"intervals must have shape (k, 2): k intervals [a, b]; "
                             f"got {array.shape}")
        levels.append(array)
    return levels


def _interval_segments(levels):
    segments = []
    for row, level in enumerate(levels):
        y = -float(row)
        segments.extend([[(a, y), (b, y)] for a, b in level])
    return np.array(segments, dtype=float).reshape(-1, 2, 2)


def plot_fractal_intervals(intervals, ax=None, linewidth=9.0):
    """Draw intervals, e.g. the Cantor set: one row per level when given a list of levels.

    Parameters
    ----------
    intervals : array_like (k, 2), or a list of such arrays
        One set of intervals [a, b], or several (depth 0, 1, 2, ... drawn top to bottom).

    Returns
    -------
    FractalArtists
        ``.artist`` (LineCollection); ``update(intervals)``.
    """
    from matplotlib.collections import LineCollection

    levels = _as_interval_levels(intervals)
    ax = _fractal_axes(ax)
    collection = LineCollection(_interval_segments(levels), linewidths=linewidth,
                                colors=ROLE_STYLES["fractal_line"]["color"], capstyle="butt")
    ax.add_collection(collection)
    _interval_axes(ax, levels)
    return FractalArtists(artist=collection, kind="intervals", ax=ax)


def _interval_axes(ax, levels):
    lo = min(float(level.min()) for level in levels if level.size)
    hi = max(float(level.max()) for level in levels if level.size)
    pad = 0.03 * (hi - lo or 1.0)
    ax.set_xlim(lo - pad, hi + pad)
    ax.set_ylim(-len(levels) + 0.5, 0.5)
    ax.set_yticks(-np.arange(len(levels)))
    ax.set_yticklabels([f"depth {k}" for k in range(len(levels))] if len(levels) > 1 else [""])
    ax.set_xlabel("$x$")


def _update_intervals(artists, data, options):
    levels = _as_interval_levels(data)
    artists.artist.set_segments(_interval_segments(levels))
    _interval_axes(artists.ax, levels)


def _as_circles(circles):
    array = check_finite(as_float_array(circles, "circles"), "circles")
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"circles must have shape (k, 3): rows (x, y, r); got {array.shape}")
    return array


def plot_fractal_circles(circles, ax=None, **kwargs):
    """Draw circles given as rows (x, y, r), e.g. an Apollonian gasket (self-inverse, 7.6.1).

    A negative radius (the outer circle, of negative curvature) is drawn with its absolute
    value.

    Returns
    -------
    FractalArtists
        ``.artist`` (EllipseCollection, sizes in data units); ``update(circles)``.
    """
    from matplotlib.collections import EllipseCollection

    circles = _as_circles(circles)
    ax = _fractal_axes(ax)
    options = style("fractal_circles")
    options.update(kwargs)
    diameters = 2.0 * np.abs(circles[:, 2])
    collection = EllipseCollection(diameters, diameters, np.zeros(len(circles)), units="xy",
                                   offsets=circles[:, :2], offset_transform=ax.transData,
                                   **options)
    ax.add_collection(collection)
    _circle_limits(ax, circles)
    return FractalArtists(artist=collection, kind="circles", ax=ax)


def _circle_limits(ax, circles):
    r = np.abs(circles[:, 2])
    lo = (circles[:, :2] - r[:, None]).min(axis=0)
    hi = (circles[:, :2] + r[:, None]).max(axis=0)
    pad = 0.03 * float((hi - lo).max() or 1.0)
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal", adjustable="box")


def _update_circles(artists, data, options):
    circles = _as_circles(data)
    diameters = 2.0 * np.abs(circles[:, 2])
    artists.artist.set_offsets(circles[:, :2])
    artists.artist.set_widths(diameters)
    artists.artist.set_heights(diameters)
    artists.artist.set_angles(np.zeros(len(circles)))
    _circle_limits(artists.ax, circles)


def _as_heights(heights):
    array = check_finite(as_float_array(heights, "heights"), "heights")
    if array.ndim not in (1, 2) or array.size < 2:
        raise ValueError(f"heights must be a 1-D profile (at least 2 values) or a 2-D grid; "
                         f"got shape {array.shape}")
    return array


def _profile_fill_verts(x, y, base):
    return np.vstack([np.column_stack([x, y]), [[x[-1], base], [x[0], base]]])


def plot_height_field(heights, ax=None, extent=None, view=None):
    """Draw a fractal height field: a mountain profile (1-D) or a terrain (2-D).

    Parameters
    ----------
    heights : array_like, shape (N,) or (N, M)
        Midpoint-displacement or fBm heights (1-D), or a diamond-square grid (2-D).
    ax : matplotlib Axes, optional
        A 2-D axes for a profile or a terrain image; a 3-D axes for a terrain surface.
        When None: a profile, or a 3-D terrain surface.
    extent : (x0, x1) or (x0, x1, y0, y1), optional
        The coordinates of the samples' ends (default 0 .. 1).
    view : {"surface", "image"}, optional
        For 2-D heights: a shaded 3-D surface or a top-down image (default: surface on a
        3-D or new axes, image on a 2-D axes).

    Returns
    -------
    FractalArtists
        kind ``"profile"`` (``.artist`` the line, ``.fill`` the ground) or ``"terrain"``
        (``.artist`` a Poly3DCollection or AxesImage); ``update(heights)``.

    Notes
    -----
    Statistically self-similar (profile) and statistically self-affine (terrain) fractals
    of 7.6.1: zoom into a piece and it looks, in distribution, like the whole.
    """
    heights = _as_heights(heights)
    if heights.ndim == 1:
        ax = _fractal_axes(ax)
        x0, x1 = (0.0, 1.0) if extent is None else (float(extent[0]), float(extent[1]))
        x = np.linspace(x0, x1, len(heights))
        base = float(heights.min() - 0.1 * (np.ptp(heights) or 1.0))
        ground = _add_fill(ax, _profile_fill_verts(x, heights, base), "profile_fill")
        line = ax.plot(x, heights, **_line_style("profile"))[0]
        ax.set_xlabel("$x$")
        ax.set_ylabel("height")
        _rescale(ax)
        ax.set_ylim(base, None)
        return FractalArtists(artist=line, kind="profile", ax=ax, fill=ground,
                              options=dict(extent=(x0, x1)))
    x0, x1, y0, y1 = (0.0, 1.0, 0.0, 1.0) if extent is None else map(float, extent)
    if view is None:
        view = "surface" if ax is None or _is_3d(ax) else "image"
    if view not in ("surface", "image"):
        raise ValueError(f"view must be 'surface' or 'image'; got {view!r}")
    options = dict(extent=(x0, x1, y0, y1), view=view)
    if view == "image":
        ax = _fractal_axes(ax)
        kwargs = style("terrain")
        image = ax.imshow(heights, origin="lower", extent=(x0, x1, y0, y1), cmap=kwargs["cmap"],
                          interpolation="nearest")
        ax.figure.colorbar(image, ax=ax, shrink=0.8, label="height")
        ax.grid(False)
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")
        return FractalArtists(artist=image, kind="terrain", ax=ax, options=options)
    ax = _axes_for(ax, 3)
    surface = _terrain_surface(ax, heights, options["extent"])
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    ax.set_zlabel("height")
    return FractalArtists(artist=surface, kind="terrain", ax=ax, options=options)


def _terrain_surface(ax, heights, extent):
    from matplotlib.colors import LightSource

    x0, x1, y0, y1 = extent
    rows, cols = heights.shape
    X, Y = np.meshgrid(np.linspace(x0, x1, cols), np.linspace(y0, y1, rows))
    kwargs = style("terrain")
    cmap = kwargs.pop("cmap")
    kwargs.pop("shade")
    import matplotlib

    light = LightSource(azdeg=315, altdeg=45)
    low, high = float(heights.min()), float(heights.max())
    colors = light.shade(heights, cmap=matplotlib.colormaps[cmap], blend_mode="soft",
                         vert_exag=1.0, vmin=low - 0.15 * (high - low), vmax=high)
    stride = max(1, -(-max(rows, cols) // 80))  # at most ~80 quads a side: quick to draw
    return ax.plot_surface(X, Y, heights, facecolors=colors, rstride=stride, cstride=stride,
                           shade=False, **kwargs)


def _update_heights(artists, data, options):
    heights = _as_heights(data)
    ax = artists.ax
    if artists.kind == "profile":
        if heights.ndim != 1:
            raise ValueError(f"heights must be a 1-D profile to update this figure; got shape "
                             f"{heights.shape}")
        x = np.linspace(*options["extent"], len(heights))
        base = float(heights.min() - 0.1 * (np.ptp(heights) or 1.0))
        artists.artist.set_data(x, heights)
        artists.fill.set_verts([_profile_fill_verts(x, heights, base)])
        # The lower limit pinned last time switched y autoscaling off; without this the top
        # of the axes would stay where the first profile put it.
        ax.set_autoscaley_on(True)
        _rescale(ax)
        ax.set_ylim(base, None)
        return
    if heights.ndim != 2:
        raise ValueError(f"heights must be a 2-D grid to update this figure; got shape "
                         f"{heights.shape}")
    if options["view"] == "image":
        artists.artist.set_data(heights)
        artists.artist.set_clim(heights.min(), heights.max())
    else:
        artists.artist.remove()
        artists.artist = _terrain_surface(ax, heights, options["extent"])


def _escape_image(counts, max_iter):
    """Counts as a masked array: points that never escaped (the set itself) are masked."""
    counts = as_float_array(counts, "counts")
    if counts.ndim != 2 or counts.size == 0:
        raise ValueError(f"counts must be a 2-D array of escape-time counts; got shape "
                         f"{counts.shape}")
    finite = np.isfinite(counts)
    if max_iter is not None:
        top = float(as_int(max_iter, "max_iter", minimum=1))
    elif finite.any():
        top = float(counts[finite].max())
    else:
        top = 1.0
    inside = ~finite | (counts >= top)
    return np.ma.masked_array(np.where(inside, 0.0, counts), mask=inside), top


def _escape_colormap(cmap):
    """The role's colour map without its darkest eighth, so that the black set stands out."""
    import matplotlib
    from matplotlib.colors import ListedColormap

    role = ROLE_STYLES["escape"]
    base = matplotlib.colormaps[cmap or role["cmap"]]
    colors = base(np.linspace(0.12 if cmap is None else 0.0, 1.0, 256))
    return ListedColormap(colors, name=base.name).with_extremes(bad=role["interior"])


def _equalizing_norm(image_data):
    """A colour norm that spreads the escaping counts evenly over the colour map.

    Escape counts pile up near the low end and thin out near the set; mapping each count
    through their empirical distribution (histogram equalisation) shows the structure at
    every zoom without tuning. The image keeps the counts themselves as its data.
    """
    from matplotlib.colors import FuncNorm

    values = image_data.compressed()
    levels = np.linspace(0.0, 1.0, 257)
    if values.size == 0:
        values = np.array([0.0, 1.0])
    quantiles = np.quantile(values, levels)
    # Ties (integer counts) would make the map flat; nudge to strictly increasing.
    scale = max(float(np.ptp(quantiles)), 1.0)
    quantiles = quantiles + levels * 1e-9 * scale

    def forward(x):  # keep the mask: masked pixels (the set) take the "bad" colour
        return np.ma.masked_array(np.interp(np.ma.getdata(x), quantiles, levels),
                                  mask=np.ma.getmask(x))

    def inverse(y):
        return np.ma.masked_array(np.interp(np.ma.getdata(y), levels, quantiles),
                                  mask=np.ma.getmask(y))

    return FuncNorm((forward, inverse), vmin=float(quantiles[0]), vmax=float(quantiles[-1]))


def plot_escape_time(counts, xlim=(-2.0, 0.6), ylim=(-1.3, 1.3), ax=None, max_iter=None,
                     cmap=None, colorbar=False):
    """Draw an escape-time image of the Mandelbrot or a Julia set (self-squaring, 7.6.1).

    Parameters
    ----------
    counts : array_like, shape (height, width)
        Iterations before escape (smooth counts allowed); row 0 is ``ylim[0]``. Points
        that never escaped (``counts >= max_iter``, or NaN/inf) belong to the set and are
        drawn black.
    xlim, ylim : (float, float)
        The window of the complex plane (real and imaginary parts) that the counts were
        computed on: pixel centres at ``linspace(*xlim, width)`` and
        ``linspace(*ylim, height)``, as :func:`course.fractals.mandelbrot` places them.
    ax : matplotlib Axes, optional
    max_iter : int, optional
        The iteration limit; default the largest count.
    cmap : str, optional
        Default the ``escape`` role's "magma" (without its darkest shades). Colours are
        spread by histogram equalisation of the escaping counts, so every zoom shows its
        structure; the image's data stay the counts.
    colorbar : bool
        Add a colour bar of the counts.

    Returns
    -------
    FractalArtists
        ``.artist`` (AxesImage); ``update(counts, xlim=..., ylim=..., max_iter=...)`` for
        a zoom or pan.
    """
    image_data, top = _escape_image(counts, max_iter)
    window = _check_window(xlim, ylim)
    ax = _fractal_axes(ax)
    image = ax.imshow(image_data, origin="lower", extent=_pixel_extent(window, image_data.shape),
                      cmap=_escape_colormap(cmap), norm=_equalizing_norm(image_data),
                      interpolation="nearest", aspect="equal")
    if colorbar:
        ax.figure.colorbar(image, ax=ax, shrink=0.8, label="iterations before escape")
    ax.set_xlabel(r"$\mathrm{Re}\,c$")
    ax.set_ylabel(r"$\mathrm{Im}\,c$")
    ax.grid(False)
    ax.set_xlim(window[:2])
    ax.set_ylim(window[2:])
    return FractalArtists(artist=image, kind="escape", ax=ax,
                          options=dict(xlim=window[:2], ylim=window[2:], max_iter=max_iter))


def _check_window(xlim, ylim):
    try:
        window = tuple(float(v) for v in (*xlim, *ylim))
    except (TypeError, ValueError):
        raise TypeError(f"xlim and ylim must be pairs of numbers; got {xlim!r}, {ylim!r}") from None
    if len(window) != 4 or not (window[0] < window[1] and window[2] < window[3]):
        raise ValueError(f"xlim and ylim must be increasing pairs (lo, hi); got {xlim!r}, {ylim!r}")
    return window


def _pixel_extent(window, shape):
    """The image extent that puts pixel centres at linspace(lo, hi, n) (as the generators do)."""
    x0, x1, y0, y1 = window
    rows, cols = shape
    dx = (x1 - x0) / (cols - 1) if cols > 1 else (x1 - x0)
    dy = (y1 - y0) / (rows - 1) if rows > 1 else (y1 - y0)
    return (x0 - dx / 2, x1 + dx / 2, y0 - dy / 2, y1 + dy / 2)


def _update_escape(artists, data, options):
    image_data, top = _escape_image(data, options.get("max_iter"))
    window = _check_window(options["xlim"], options["ylim"])
    artists.artist.set_data(image_data)
    artists.artist.set_norm(_equalizing_norm(image_data))
    artists.artist.set_extent(_pixel_extent(window, image_data.shape))
    artists.ax.set_xlim(window[:2])
    artists.ax.set_ylim(window[2:])
    options["xlim"], options["ylim"] = window[:2], window[2:]


_FRACTAL_UPDATERS = {
    "points": _update_points,
    "polyline": _update_polyline,
    "segments": _update_segments,
    "triangles": _update_triangles,
    "intervals": _update_intervals,
    "circles": _update_circles,
    "profile": _update_heights,
    "terrain": _update_heights,
    "escape": _update_escape,
}

_FRACTAL_KINDS = {
    "points": plot_fractal_points,
    "polyline": plot_fractal_polyline,
    "segments": plot_fractal_segments,
    "triangles": plot_fractal_triangles,
    "intervals": plot_fractal_intervals,
    "circles": plot_fractal_circles,
    "height": plot_height_field,
    "escape": plot_escape_time,
}


def _guess_kind(data):
    if isinstance(data, (list, tuple)) and data and np.ndim(data[0]) == 2:
        return "intervals"  # a list of levels, e.g. [cantor_set(k) for k in range(5)]
    array = np.asarray(data)
    if array.ndim == 1:
        return "height"
    if array.ndim == 3:
        return "segments" if array.shape[1:] == (2, 2) else "triangles"
    if array.ndim == 2 and array.shape[1] == 2:
        return "points" if len(array) > 20000 else "polyline"
    if array.ndim == 2 and array.shape[1] == 3:
        return "circles"
    raise ValueError(f"data of shape {array.shape} is not a fractal the course can guess; "
                     f"pass kind= one of {sorted(_FRACTAL_KINDS)}")


def plot_fractal(data, kind=None, ax=None, **kwargs):
    """Draw fractal data with the matching ``plot_fractal_*`` function.

    Parameters
    ----------
    data : array_like
        What a generator of :mod:`course.fractals` returned.
    kind : str, optional
        One of ``"points"`` (chaos game, fern), ``"polyline"`` (Koch), ``"segments"``
        (tree), ``"triangles"`` (Sierpinski), ``"intervals"`` (Cantor), ``"circles"``
        (Apollonian gasket), ``"height"`` (profile or terrain), ``"escape"`` (Mandelbrot,
        Julia). When None it is guessed from the shape: (N,) height; (k, 2, 2) segments;
        (k, 3, 2) triangles; (N, 2) polyline, or points when N > 20000; (k, 3) circles;
        a list of (k, 2) arrays intervals. Give ``kind`` for 2-D grids (height or escape).
    ax : matplotlib Axes, optional
    **kwargs
        Passed to the ``plot_fractal_*`` function.

    Returns
    -------
    FractalArtists

    Raises
    ------
    ValueError
        If ``kind`` is unknown or cannot be guessed.
    """
    if kind is None:
        kind = _guess_kind(data)
    if kind not in _FRACTAL_KINDS:
        raise ValueError(f"kind must be one of {sorted(_FRACTAL_KINDS)}; got {kind!r}")
    return _FRACTAL_KINDS[kind](data, ax=ax, **kwargs)


def plot_box_counting(result, counts=None, ax=None):
    """Draw the log-log data of a box-counting estimate and its fitted line.

    Parameters
    ----------
    result : BoxCounting or array_like
        What :func:`course.fractals.box_counting_dimension` returned (its ``scales``,
        ``counts``, ``slope`` and ``intercept`` are used), or the box sides ε themselves.
    counts : array_like, optional
        N(ε), the boxes that meet the set, when ``result`` holds the sides ε.
    ax : matplotlib Axes, optional

    Returns
    -------
    tuple of Line2D
        ``(data, fit)``: the measured points and the least-squares line.

    Raises
    ------
    ValueError
        If the sides and counts differ in length, are fewer than 2, or are not positive.

    Notes
    -----
    For a fractal N(ε) ~ ε^{-D}, so log N against log(1/ε) is a line whose slope is the
    box-counting dimension D (7.6).
    """
    if counts is None and hasattr(result, "scales") and hasattr(result, "counts"):
        scales, counts = result.scales, result.counts
    else:
        scales = result
    if counts is None:
        raise TypeError("counts must be given with box sides (or pass a BoxCounting result)")
    scales = check_finite(as_float_array(scales, "scales"), "scales").reshape(-1)
    counts = check_finite(as_float_array(counts, "counts"), "counts").reshape(-1)
    if scales.shape != counts.shape or len(scales) < 2:
        raise ValueError(f"scales and counts must be two equal-length 1-D arrays of at least "
                         f"2 values; got {scales.shape} and {counts.shape}")
    if np.any(scales <= 0) or np.any(counts <= 0):
        raise ValueError("scales and counts must be positive (their logarithms are fitted)")
    x, y = np.log(1.0 / scales), np.log(counts)
    slope, intercept = np.polyfit(x, y, 1)
    ax = _fractal_axes(ax)
    data = ax.plot(x, y, **_line_style("control_points", label=r"boxes $N(\varepsilon)$"))[0]
    fit = ax.plot(x, intercept + slope * x,
                  **_line_style("fit", label=f"slope $D \\approx {slope:.3f}$"))[0]
    ax.set_xlabel(r"$\log(1/\varepsilon)$")
    ax.set_ylabel(r"$\log N(\varepsilon)$")
    _legend(ax)
    return data, fit
