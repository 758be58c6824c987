"""Curves, their control points and control graphs, tangents and highlighted spans.

Every curve is a :class:`course.curve.Curve`: it is sampled over its ``domain`` and its
``control_points`` are drawn, so a curve kind the plotting code has never heard of plots
without new code.
"""

from dataclasses import dataclass

import numpy as np

from course._validation import as_float_array, as_int, as_points
from course.plotting._shared import (
    add_collection3d_fixed,
    add_legend,
    as_curve,
    as_samples,
    axes_for,
    control_points_of,
    curve_domain,
    draw_labels,
    geometry_axes,
    is_3d,
    move_labels,
    pad3,
    plot_points,
    refresh_legend,
    rescale_axes,
    set_line_points,
    want_labels,
)
from course.plotting.describe import count_words, curve_words, describe
from course.plotting.styles import line_style, style


def _tangents(curve):
    """The tangents DP_k at the control points, for a curve that has them (Hermite, 7.3.2).

    The protocol: a curve whose ``tangents`` attribute holds one vector per control point
    gets tangent arrows; every other curve has None.
    """
    tangents = getattr(curve, "tangents", None)
    points = curve.control_points
    if tangents is None or points is None:
        return None
    tangents = np.asarray(tangents, dtype=float)
    return tangents if tangents.shape == points.shape else None


def _sample(curve, samples):
    """``(lam, points)``: the curve at ``samples`` equally spaced parameters of its domain."""
    lo, hi = curve_domain(curve)
    lam = np.linspace(lo, hi, samples)
    points = np.asarray(curve(lam), dtype=float)
    if points.ndim != 2 or points.shape[0] != samples or points.shape[1] not in (2, 3):
        raise ValueError(f"curve must return points as rows, shape (m, 2) or (m, 3) for m "
                         f"parameters; got shape {points.shape} for m={samples}")
    return lam, points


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
            self.labels = move_labels(self.ax, self.labels, points)
        describe(self.ax, control_graph_words(points), key=("control graph", id(self)))
        return self


def draw_control(ax, points, labels, legend_labels=True):
    graph = plot_points(ax, points, **line_style(
        "control_graph", label="control graph" if legend_labels else None))
    markers = plot_points(ax, points, **line_style(
        "control_points", label="control points $P_i$" if legend_labels else None))
    texts = draw_labels(ax, points) if labels else []
    return ControlGraphArtists(points=markers, graph=graph, labels=texts, ax=ax)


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
    ax = axes_for(ax, points.shape[1])
    artists = draw_control(ax, points, want_labels(labels, len(points)))
    geometry_axes(ax, points.shape[1])
    if legend:
        add_legend(ax)
    describe(ax, control_graph_words(points), key=("control graph", id(artists)))
    return artists


def control_graph_words(points):
    """"4 control points P_0 ... P_3 joined by their control graph", in the plane or space."""
    count = len(points)
    where = "in space" if np.shape(points)[1] == 3 else "in the plane"
    return (f"{count_words(count, 'control point')} P_0 … P_{count - 1} {where}, joined in "
            "order by their control graph")


def curve_phrase(curve, control=True, graph=True, tangents=False):
    """"a cubic Bézier curve with its 4 control points and control graph"."""
    text = curve_words(curve)
    points = control_points_of(curve)
    shown = []
    if points is not None and control:
        shown.append(f"its {count_words(len(points), 'control point')}")
    if points is not None and graph:
        shown.append("control graph")
    if tangents:
        shown.append("tangent arrows")
    if shown:
        text += " with " + (", ".join(shown[:-1]) + " and " + shown[-1] if len(shown) > 1
                            else shown[0])
    lo, hi = curve.domain
    return text + f", drawn for λ from {lo:.3g} to {hi:.3g}"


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
    shadow, drops : Line3D, Line3DCollection or None
        Depth cues of a 3-D curve: its shadow on the floor ``z = floor`` and the dotted
        drop lines from its control points (or ends) down to it.
    floor : float or None
        The height of that floor (the lowest point drawn).
    """

    curve: object
    points: object
    graph: object
    labels: list
    tangents: object
    lam: np.ndarray
    ax: object
    tangent_scale: float = 1.0 / 3.0
    shadow: object = None
    drops: object = None
    floor: float = None

    def update(self, curve, rescale=False):
        """Redraw for a new (or changed) ``curve``, reusing the artists.

        The number of samples stays the same; the domain is taken from the new curve.
        With ``rescale`` the axes limits follow the data.
        """
        lam, points = _sample(curve, len(self.lam))
        self.lam = lam
        set_line_points(self.curve, points)
        control = control_points_of(curve)
        if control is not None and self.points is not None:
            set_line_points(self.points, control)
            set_line_points(self.graph, control)
            if self.labels:
                self.labels = move_labels(self.ax, self.labels, control)
        if self.tangents is not None:
            self.tangents = _update_tangents(self.ax, self.tangents, curve, self.tangent_scale)
        if self.shadow is not None:
            self.floor = min(self.floor, float(points[:, 2].min()),
                             *(() if control is None else (float(control[:, 2].min()),)))
            _move_depth_cues(self, points, control)
        if rescale:
            rescale_axes(self.ax)
        describe(self.ax, curve_phrase(curve, control=self.points is not None
                                       and self.points.get_visible(),
                                       graph=self.graph is not None and self.graph.get_visible(),
                                       tangents=self.tangents is not None),
                 key=("curve", id(self.curve)))
        return self


def _drop_segments(points, floor):
    return [[(x, y, z), (x, y, floor)] for x, y, z in points]


def _draw_depth_cues(ax, points, control):
    """The shadow of a 3-D curve on the floor below it, and drop lines to that floor."""
    from mpl_toolkits.mplot3d.art3d import Line3DCollection

    tops = control if control is not None else points[[0, -1]]
    floor = float(min(points[:, 2].min(), tops[:, 2].min()))
    shadow = ax.plot(points[:, 0], points[:, 1], np.full(len(points), floor),
                     **line_style("shadow", label=None))[0]
    drops = Line3DCollection(_drop_segments(tops, floor), **style("drop_lines"))
    add_collection3d_fixed(ax, drops)
    return shadow, drops, floor


def _move_depth_cues(artists, points, control):
    tops = control if control is not None else points[[0, -1]]
    set_line_points(artists.shadow, np.column_stack([points[:, :2],
                                                     np.full(len(points), artists.floor)]))
    artists.drops.set_segments(_drop_segments(tops, artists.floor))


def _draw_tangents(ax, points, tangents, scale):
    points = pad3(points, ax)
    vectors = pad3(tangents, ax) * scale
    kwargs = style("tangent")
    if is_3d(ax):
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
    points, tangents = control_points_of(curve), _tangents(curve)
    if is_3d(ax) or len(quiver.get_offsets()) != len(points):
        quiver.remove()
        return _draw_tangents(ax, points, tangents, scale)
    quiver.set_offsets(points[:, :2])
    quiver.set_UVC(scale * tangents[:, 0], scale * tangents[:, 1])
    return quiver


def plot_curve(curve, ax=None, samples=400, control_graph=True, control_points=True,
               labels=None, tangents=None, tangent_scale=1.0 / 3.0, label=None, legend=True,
               depth_cues=True, **line_kwargs):
    """Draw a curve of the course with its control points and control graph.

    Parameters
    ----------
    curve : course.curve.Curve
        Any curve of the course (NaturalSpline, HermiteSpline, BezierCurve, BSplineCurve)
        or of a kind written later: it is sampled over ``curve.domain`` and its
        ``control_points`` are drawn (a natural or Hermite spline passes through them).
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
        ``tangents``, one vector per control point).
    tangent_scale : float
        The arrows are drawn as ``tangent_scale * DP_k``. The default 1/3 makes the arrow
        tip the matching cubic Bézier control point (P_k + DP_k / 3), which keeps arrows
        the size of the curve.
    label : str, optional
        Legend entry of the curve (default ``P(λ)``).
    legend : bool
        Add a legend.
    depth_cues : bool
        For a 3-D curve: draw its shadow on the floor below it and dotted drop lines from
        the control points to that floor, so that heights can be read.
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
        If ``curve`` is not a :class:`course.curve.Curve`, or ``ax`` is not an Axes.
    ValueError
        If ``samples < 2``, ``ax`` is 2-D for a 3-D curve, or the curve returns an array
        that is not ``(m, 2)`` or ``(m, 3)``.

    Notes
    -----
    The curve is drawn as the polyline through ``P(λ_j)`` at ``samples`` equally spaced
    λ_j of the domain: [0, 1] for a Bézier curve (eq. 7.11), [λ_{d-1}, λ_{n+1}] for a
    B-spline (eq. 7.16), [0, n] for a Hermite or uniformly parametrized natural spline.
    """
    samples = as_samples(samples)
    lam, points = _sample(curve, samples)
    dim = points.shape[1]
    ax = axes_for(ax, dim)
    kwargs = line_style("curve", label=label if label is not None else r"$P(\lambda)$")
    kwargs.update(line_kwargs)
    line = plot_points(ax, points, **kwargs)

    control = control_points_of(curve) if (control_graph or control_points) else None
    marker = graph = None
    texts = []
    if control is not None:
        graph = plot_points(ax, control, **line_style("control_graph", label="control graph"))
        graph.set_visible(bool(control_graph))
        if not control_graph:
            graph.set_label(None)
        marker = plot_points(ax, control, **line_style("control_points",
                                                          label="control points $P_i$"))
        marker.set_visible(bool(control_points))
        if not control_points:
            marker.set_label(None)
        if control_points and want_labels(labels, len(control)):
            texts = draw_labels(ax, control)

    arrows = None
    vectors = _tangents(curve)
    if (vectors is not None if tangents is None else tangents):
        if vectors is None:
            raise TypeError("tangents=True needs a curve with tangents DP_k at its points (a "
                            f"Hermite spline, 7.3.2); got {type(curve).__name__}")
        arrows = _draw_tangents(ax, control_points_of(curve), vectors, tangent_scale)
        if not is_3d(ax):  # the arrow tips are in view too (a quiver does not autoscale)
            ax.update_datalim(control_points_of(curve) + tangent_scale * vectors)
            ax.autoscale_view()

    shadow = drops = floor = None
    if dim == 3 and depth_cues:
        shadow, drops, floor = _draw_depth_cues(ax, points, control_points_of(curve))
    geometry_axes(ax, dim)
    if legend:
        add_legend(ax)
    describe(ax, curve_phrase(curve, control=control is not None and bool(control_points),
                              graph=control is not None and bool(control_graph),
                              tangents=arrows is not None)
             + ("; its shadow on the floor and drop lines show heights" if shadow is not None
                else ""), key=("curve", id(line)))
    return CurveArtists(curve=line, points=marker, graph=graph, labels=texts, tangents=arrows,
                        lam=lam, ax=ax, tangent_scale=tangent_scale, shadow=shadow,
                        drops=drops, floor=floor)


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
                samples = np.linspace(a, b, self.samples)
                set_line_points(band, np.asarray(curve(samples), dtype=float))
            self.intervals = pairs
            describe(self.ax, _highlight_words(pairs), key=("highlight", id(self.ax)))
            return self
        for band in self.bands:
            band.remove()
        fresh = plot_highlight(curve, intervals, ax=self.ax, samples=self.samples,
                               label=self.label)
        self.bands, self.intervals = fresh.bands, fresh.intervals
        return self


def _span_ends(curve):
    """The λ values that span indices count: a curve's ``knots`` (B-spline: with repeats,
    as ``segments_affected_by`` counts them), else a piecewise curve's ``breaks``."""
    from course.curve import PiecewiseCurve

    knots = getattr(curve, "knots", None)
    if knots is None and isinstance(curve, PiecewiseCurve):
        knots = curve.breaks
    return None if knots is None else np.asarray(knots, dtype=float)


def _as_intervals(curve, spans):
    """Turn span indices or (lo, hi) pairs into parameter intervals inside the domain."""
    lo, hi = curve_domain(curve)
    knots = _span_ends(curve)
    intervals = []
    for span in spans:
        if np.ndim(span) == 0:
            if knots is None:
                raise TypeError("spans given as indices need a curve with knots (a B-spline "
                                "or a piecewise curve); pass (lo, hi) parameter pairs instead")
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


def _highlight_words(intervals):
    spans = ", ".join(f"[{a:.3g}, {b:.3g}]" for a, b in intervals)
    return f"{count_words(len(intervals), 'highlighted span')} of the curve: λ in {spans}"


def plot_highlight(curve, spans, ax=None, samples=60, label="highlighted spans"):
    """Highlight pieces of a curve, e.g. the knot spans one control point moves (7.5.2 d).

    Parameters
    ----------
    curve : course.curve.Curve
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
    samples = as_samples(samples)
    intervals = _as_intervals(curve, spans)
    dim = as_curve(curve).dim
    ax = axes_for(ax, dim)
    bands = []
    for k, (a, b) in enumerate(intervals):
        points = np.asarray(curve(np.linspace(a, b, samples)), dtype=float)
        bands.append(plot_points(ax, points, **line_style(
            "highlight", label=label if k == 0 else None)))
    refresh_legend(ax)
    describe(ax, _highlight_words(intervals), key=("highlight", id(ax)))
    return HighlightArtists(bands=bands, intervals=intervals, ax=ax, samples=samples,
                            label=label)
