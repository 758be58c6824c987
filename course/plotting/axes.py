"""Axes of the course's figures: creating and tidying them, lines, legends, point labels.

Shared by every drawing module of :mod:`course.plotting`; matplotlib is imported inside the
functions.
"""

import numpy as np

from course.plotting.styles import _C, _SIZE_2D, _SIZE_3D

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
