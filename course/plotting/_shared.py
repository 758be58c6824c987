"""The helpers every figure module of :mod:`course.plotting` shares (package-internal).

Axes (creating, checking and tidying them, equal scales, figure heights), lines (points
on 2-D and 3-D axes, moving them), legends, the P_i labels, and what a figure asks of a
curve (that it is a course curve, its domain, its control points, a number of samples).
A figure module draws with these; only :func:`fit_figure_height`, :func:`line_points`,
:func:`set_line_points` and :func:`curve_domain` are public, from :mod:`course.plotting`.
matplotlib is imported inside the functions.
"""

import numpy as np

from course._curve_checks import check_curve
from course._validation import as_int
from course.plotting.styles import _SIZE_2D, _SIZE_3D, use_course_style

#: The margin around the data, as a share of its extent on each axis: tight, with room for
#: the markers and their labels.
MARGIN = 0.08


def is_3d(ax):
    return getattr(ax, "name", "") == "3d"


def check_ax(ax):
    from matplotlib.axes import Axes

    if not isinstance(ax, Axes):
        raise TypeError(f"ax must be a matplotlib Axes (or None for a new figure); got "
                        f"{type(ax).__name__}")
    return ax


def new_axes(dim=2, size=None):
    import matplotlib.pyplot as plt

    use_course_style()
    if dim == 3:
        fig = plt.figure(figsize=size or _SIZE_3D, layout="constrained")
        return fig.add_subplot(projection="3d")
    _, ax = plt.subplots(figsize=size or _SIZE_2D, layout="constrained")
    return ax


def axes_for(ax, dim, size=None):
    """Return an axes that can show ``dim``-dimensional geometry, creating one if needed."""
    if ax is None:
        ax = new_axes(dim, size)
    else:
        check_ax(ax)
        use_course_style()
        if dim == 3 and not is_3d(ax):
            raise ValueError("ax is a 2-D axes but the points are 3-D; pass a 3-D axes "
                             "(fig.add_subplot(projection='3d')) or ax=None")
    tidy_axes(ax)
    return ax


def tidy_axes(ax):
    """The course's quiet axes: light grid, no top and right frame."""
    if is_3d(ax):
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


def geometry_axes(ax, dim):
    """Equal aspect and x, y (, z) labels for a geometric figure.

    In 2-D the limits hug the data with a :data:`MARGIN` of 8 % and the axes box takes the
    data's aspect (``adjustable="box"``; :func:`fit_figure_height` then sizes the figure to
    it). In 3-D the box takes the data's proportions (``set_box_aspect``), so that one unit
    is as long on every axis without a cube of empty space around a flat curve.
    """
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    if is_3d(ax):
        ax.set_zlabel("$z$")
        fit_3d_box(ax)
    else:
        ax.margins(MARGIN + 0.04)  # the data, and the P_i labels 16 pt beside the points
        ax.set_aspect("equal", adjustable="box")


def fit_3d_box(ax, lo=None, hi=None, margin=MARGIN):
    """Limits that hug the 3-D data (or ``lo``, ``hi``) and a box in their proportions.

    The box aspect equals the extents, so the scale is the same along x, y and z; a flat
    extent is given a little height so that the box never collapses.
    """
    if lo is None or hi is None:  # the data limits matplotlib collected as things were drawn
        xy, zz = ax.xy_dataLim, ax.zz_dataLim
        lo = (xy.x0, xy.y0, zz.x0)
        hi = (xy.x1, xy.y1, zz.x1)
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    extent = np.maximum(hi - lo, 0.0)
    floor = 0.2 * float(extent.max() or 1.0)
    grow = np.maximum(floor - extent, 0.0) / 2
    lo, hi = lo - grow, hi + grow
    extent = hi - lo
    lo, hi = lo - margin * extent, hi + margin * extent
    ax.set_xlim3d(lo[0], hi[0])
    ax.set_ylim3d(lo[1], hi[1])
    ax.set_zlim3d(lo[2], hi[2])
    ax.set_box_aspect(tuple(hi - lo), zoom=0.92)
    _thin_3d_ticks(ax, hi - lo)
    return lo, hi


def _thin_3d_ticks(ax, extent, most=6):
    """As many ticks on each 3-D axis as its share of the box has room for (a short axis
    of a tall vase had its tick labels run into each other)."""
    from matplotlib.ticker import MaxNLocator

    longest = float(np.max(extent)) or 1.0
    for axis, length in zip((ax.xaxis, ax.yaxis, ax.zaxis), extent):
        bins = int(max(2, min(most, round(most * float(length) / longest))))
        axis.set_major_locator(MaxNLocator(nbins=bins, steps=[1, 2, 2.5, 5, 10]))


def fit_figure_height(figure, min_height=2.4, max_height=None, rounds=10):
    """Set the figure's height from the aspect of its equal-aspect axes (no empty bands).

    An equal-aspect 2-D axes (``adjustable="box"``) only fills the height its data's aspect
    allows; the rest of the figure stays empty. This runs the figure's layout, measures
    the spare height of every such axes, and takes the smallest off the figure (or adds
    the missing height), a few times until it settles. Figures without such axes, or
    without a layout engine, are left alone.

    Returns
    -------
    float
        The new height in inches.
    """
    axes = [ax for ax in figure.axes if not is_3d(ax) and ax.get_aspect() != "auto"
            and ax.get_adjustable() == "box" and ax.get_visible()]
    width, height = figure.get_size_inches()
    others = [ax for ax in figure.axes if is_3d(ax) or ax.get_label() == "<colorbar>"]
    if not axes or others or figure.get_layout_engine() is None:
        return float(height)  # 3-D boxes and colour bars keep the size they were given
    max_height = max_height or 2.0 * height
    tried = []  # (spare height, figure height): the tick labels change with the height, so
    for _ in range(rounds):  # the search is damped and the best height is kept
        figure.draw_without_rendering()
        spare = []
        for ax in axes:
            given = ax.get_position(original=True)
            (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
            needed = given.width * width * abs((y1 - y0) / (x1 - x0)) * ax.get_aspect()
            spare.append(given.height * height - needed)
        change = min(spare)
        tried.append((change, height))
        if 0.0 <= change < 0.02 * height:  # a little spare height is fine; too little is not
            break
        step = 0.7 * change if change > 0 else change - 0.01 * height
        new = float(np.clip(height - step, min_height, max_height))
        if new == height:
            break
        height = new
        figure.set_size_inches(width, height)
    fitting = [(change, h) for change, h in tried if change >= 0.0]
    best = min(fitting)[1] if fitting else max(h for _, h in tried)
    if best != height:
        height = best
        figure.set_size_inches(width, height)
    return float(height)


def pad3(points, ax):
    """Points as an (m, 3) array when drawn on a 3-D axes (2-D points get z = 0)."""
    if is_3d(ax) and points.shape[1] == 2:
        return np.column_stack([points, np.zeros(len(points))])
    return points


def plot_points(ax, points, **kwargs):
    """``ax.plot`` of a row array of points on a 2-D or 3-D axes; returns the Line."""
    points = pad3(points, ax)
    if is_3d(ax):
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


def add_legend(ax, **kwargs):
    """The course's legend: outside the axes on the right, so that it never hides data."""
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        options = dict(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                       frameon=False, fontsize=11, handlelength=2.2)
        options.update(kwargs)
        ax.legend(**options)


def relabel_legend(ax, old, new):
    """Change one entry's text in place: an existing legend does not follow set_label."""
    legend = ax.get_legend()
    if legend is None:
        return
    for text in legend.get_texts():
        if text.get_text() == old:
            text.set_text(new)


def refresh_legend(ax):
    """Rebuild an existing legend so that it lists artists added since."""
    if ax.get_legend() is not None:
        add_legend(ax)


def rescale_axes(ax):
    ax.relim()
    ax.autoscale_view()




#: How far a point's label sits from the point, in typographic points, measured to the
#: label's nearest edge (it is aligned away from the point): beyond the marker and the
#: selection ring (18 pt across) of the explorers.
LABEL_OFFSET = 12.5


def _alignment(d):
    """Text alignment that puts a label's near edge (not its centre) at the offset."""
    ha = "left" if d[0] > 0.38 else "right" if d[0] < -0.38 else "center"
    va = "bottom" if d[1] > 0.38 else "top" if d[1] < -0.38 else "center"
    return ha, va


def _label_offsets(points):
    """Unit directions (per point) for the P_i labels: outside the control graph's corner.

    A point's label goes opposite to the mean of the unit vectors towards its neighbours in
    the control graph (for an end point, away from its one neighbour), so that it sits off
    the polygon and, usually, off the curve. Where that is undefined (a straight run), it
    goes away from the centroid.
    """
    points = np.asarray(points, dtype=float)
    count = len(points)
    centre = points.mean(axis=0)
    directions = np.zeros_like(points)
    for i in range(count):
        toward = []
        for j in (i - 1, i + 1):
            if 0 <= j < count:
                step = points[j] - points[i]
                length = np.linalg.norm(step)
                if length > 1e-12:
                    toward.append(step / length)
        away = -np.sum(toward, axis=0) if toward else np.zeros(points.shape[1])
        if len(toward) == 1 and points.shape[1] == 2:
            # An end point: the curve leaves it along its one leg, in either direction, so
            # the label goes beside the leg, on the side away from the centroid (and a
            # little back), not in line with it.
            normal = np.array([-toward[0][1], toward[0][0]])
            side = normal if normal @ (points[i] - centre) >= 0 else -normal
            away = side - 0.5 * toward[0]
        if np.linalg.norm(away) < 0.3:  # a straight run: go off to the side of the centroid
            away = away + (points[i] - centre)
            if len(toward) == 2 and points.shape[1] == 2:
                normal = np.array([-toward[0][1], toward[0][0]])
                away = normal if normal @ (points[i] - centre) >= 0 else -normal
        norm = np.linalg.norm(away)
        directions[i] = away / norm if norm > 1e-12 else np.eye(points.shape[1])[1]
    if points.shape[1] == 2 and count > 1:
        # A label pointing up from the highest points (down from the lowest) would leave
        # the axes and run into a title or the tick labels: put it beside the point.
        low, high = points[:, 1].min(), points[:, 1].max()
        near = 0.05 * max(high - low, 1e-12)
        for i in range(count):
            d = directions[i]
            at_edge = (points[i, 1] >= high - near and d[1] > 0.5) or \
                      (points[i, 1] <= low + near and d[1] < -0.5)
            if at_edge:
                side = np.sign(d[0]) or np.sign(points[i, 0] - centre[0]) or 1.0
                directions[i] = np.array([side * 0.96, 0.28 * np.sign(d[1])])
    return directions


def _point_label(i, symbol="P"):
    return f"${symbol}_{{{i}}}$"


def _label_3d_position(p, span):
    """Where a 3-D label is anchored: the point itself (the offset is added on screen)."""
    return p


def _screen_offset(ax, dx=7.0, dy=6.0):
    """A transform that shifts projected 3-D text by (dx, dy) points: beside its marker."""
    from matplotlib.transforms import offset_copy

    return offset_copy(ax.transData, fig=ax.figure, x=dx, y=dy, units="points")


def draw_labels(ax, points, symbol="P"):
    """Label every point P_0 ... P_n beside it, off the control graph's corner."""
    labels = []
    points3 = pad3(points, ax)
    if is_3d(ax):
        span = np.ptp(points3, axis=0).max() or 1.0
        for i, p in enumerate(points3):
            q = _label_3d_position(p, span)
            labels.append(ax.text(q[0], q[1], q[2], _point_label(i, symbol), fontsize=12,
                                  color="#8A3A00", ha="left", va="bottom", zorder=8,
                                  transform=_screen_offset(ax)))
        return labels
    directions = _label_offsets(points)
    for i, (p, d) in enumerate(zip(points, directions)):
        ha, va = _alignment(d)
        labels.append(ax.annotate(
            _point_label(i, symbol), xy=(p[0], p[1]),
            xytext=(LABEL_OFFSET * d[0], LABEL_OFFSET * d[1]),
            textcoords="offset points", ha=ha, va=va, fontsize=12,
            color="#8A3A00", zorder=8,
        ))
    return labels


def move_labels(ax, labels, points):
    """Move P_i labels to new points; returns the (possibly rebuilt) list."""
    if len(labels) != len(points):
        for text in labels:
            text.remove()
        return draw_labels(ax, points)
    points3 = pad3(points, ax)
    if is_3d(ax):
        span = np.ptp(points3, axis=0).max() or 1.0
        for text, p in zip(labels, points3):
            q = _label_3d_position(p, span)
            text.set_position((q[0], q[1]))
            text.set_3d_properties(q[2], zdir=None)
    else:
        for text, p, d in zip(labels, points, _label_offsets(points)):
            text.xy = (p[0], p[1])
            text.set_position((LABEL_OFFSET * d[0], LABEL_OFFSET * d[1]))
            ha, va = _alignment(d)
            text.set_horizontalalignment(ha)
            text.set_verticalalignment(va)
    return labels


def add_collection3d_fixed(ax, collection):
    """Add a 3-D collection without letting it change the axes' limits.

    matplotlib 3.9.1 and newer autoscale to a new 3-D collection unless told
    ``autolim=False`` (and that autoscale breaks on a ragged control net), while 3.9.0 has
    no ``autolim`` argument and never autoscales; both end up here the same way.
    """
    import inspect

    if "autolim" in inspect.signature(ax.add_collection3d).parameters:
        return ax.add_collection3d(collection, autolim=False)
    return ax.add_collection3d(collection)


# ------------------------------------------------------------------ what a figure asks of a curve


def as_curve(curve, name="curve"):
    """Return ``curve`` if it is a :class:`course.curve.Curve`, else raise a clear TypeError.

    The only test the figures make of what they were given
    (:func:`course._curve_checks.check_curve`): a ``domain``, a ``dim`` and, where it has
    them, ``control_points`` are all a figure needs.
    """
    return check_curve(curve, name)


def curve_domain(curve):
    """Return the parameter interval ``(lo, hi)`` of a curve: its :attr:`Curve.domain`.

    [0, 1] for a Bézier curve (eq. 7.11), ``(λ_{d-1}, λ_{n+1})`` for a B-spline (eq. 7.16),
    the knots' ends for a natural spline, [0, n] for a Hermite spline.

    Raises
    ------
    TypeError
        If ``curve`` is not a :class:`course.curve.Curve`.
    """
    lo, hi = as_curve(curve).domain
    return float(lo), float(hi)


def control_points_of(curve):
    """The control points of a curve (for a natural or Hermite spline its data points, which
    it passes through), or None for a curve defined without points."""
    points = curve.control_points
    return None if points is None else np.asarray(points, dtype=float)


def as_samples(samples, minimum=2):
    return as_int(samples, "samples", minimum=minimum,
                  rule="a curve is drawn as a polyline through its samples")


def want_labels(labels, n_points):
    return n_points <= 12 if labels is None else bool(labels)
