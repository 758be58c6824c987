"""A browser-drawn explorer's current state as a matplotlib picture, for what has no browser.

A slide deck, nbconvert's HTML, a notebook viewer, the gallery and a printed page cannot
run ``explorer.js``; they show this picture instead. It draws what the page draws, from
the same numbers: the curve M·P, the control graph and points, de Casteljau's levels at the
cursor's λ, the curvature comb and the Frenet frame, in the roles of
:mod:`course.plotting.styles` (which the page's theme is read from too). Its description
(:func:`course.plotting.describe.description`) is the explorer's static text followed by
:meth:`~course.widgets.browser.explorers.CurveExplorer.describe`, the sentence the live
page shows under its figure.
"""

import base64
import io

import numpy as np

from course.plotting.describe import describe
from course.plotting.styles import LEVEL_COLORS, style

__all__ = ["png_bundle", "static_figure"]

#: The picture's size in inches at :data:`DPI`: the page's SVG is 520 x 390 CSS pixels.
SIZE = (5.2, 3.9)
DPI = 100


def _draw_levels(ax, explorer, points):
    levels = explorer.settings[explorer.setting]["levels"][explorer.lam_index]
    for r, rows in enumerate(levels[1:], start=1):
        xy = np.array(rows) @ points
        if len(xy) == 1:
            ax.plot(*xy.T, **style("point"))
        elif len(xy) == 2:
            ax.plot(*xy.T, **style("tangent_segment"))
        else:
            ax.plot(*xy.T, **style("construction", color=LEVEL_COLORS[(r - 1)
                                                                     % len(LEVEL_COLORS)]))


def _draw_comb(ax, explorer, points, curve):
    """Teeth C - s κ N (κ the signed curvature, N the unit normal), as the page draws."""
    d1, d2 = explorer.matrix(1) @ points, explorer.matrix(2) @ points
    speed = np.hypot(d1[:, 0], d1[:, 1])
    safe = np.where(speed > 0, speed, 1.0)
    kappa = np.where(speed > 0, (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / safe ** 3, 0.0)
    normal = np.column_stack([-d1[:, 1], d1[:, 0]]) / safe[:, None]
    longest = np.max(np.abs(kappa))
    x0, x1, y0, y1 = explorer.view
    s = explorer.comb_scale * max(x1 - x0, y1 - y0) / longest if longest > 0 else 0.0
    tips = curve - s * kappa[:, None] * normal
    look = style("construction")
    for (cx, cy), (tx, ty) in zip(curve[::2], tips[::2], strict=True):
        ax.plot([cx, tx], [cy, ty], color=look["color"], linewidth=0.8, alpha=0.8, zorder=2)
    ax.plot(*tips[::2].T, **style("highlight", linewidth=1.6, zorder=2.6))


def _draw_frame(ax, explorer, points):
    j = explorer.frame_index
    c, d1, d2 = (explorer.matrix(nu)[j] @ points for nu in (0, 1, 2))
    speed = float(np.hypot(*d1))
    if speed == 0:
        return
    t = d1 / speed
    n = np.array([-t[1], t[0]])
    kappa = float(d1[0] * d2[1] - d1[1] * d2[0]) / speed ** 3
    x0, x1, y0, y1 = explorer.view
    length = 0.12 * max(x1 - x0, y1 - y0)
    if abs(kappa) > 1e-9:
        circle = _circle(c + n / kappa, 1 / abs(kappa))
        ax.plot(*circle.T, **style("cursor"))
    for vector, role, name in ((t, "tangent_segment", "T"), (n, "construction", "N")):
        color = style(role)["color"]
        ax.annotate("", xy=c + length * vector, xytext=c,
                    arrowprops={"arrowstyle": "->", "color": color, "linewidth": 2})
        ax.text(*(c + 1.25 * length * vector), name, color=color, fontstyle="italic",
                ha="center", va="center")
    ax.plot(*c, **style("point"))


def _circle(centre, radius, count=121):
    angle = np.linspace(0.0, 2 * np.pi, count)
    return centre + radius * np.column_stack([np.cos(angle), np.sin(angle)])


def static_figure(explorer):
    """The explorer's current state as a matplotlib Figure (no pyplot, no backend needed).

    Parameters
    ----------
    explorer : course.widgets.browser.CurveExplorer

    Returns
    -------
    matplotlib.figure.Figure
        Titled as the explorer, described in words (its ``description``).
    """
    from matplotlib.figure import Figure

    figure = Figure(figsize=SIZE, dpi=DPI, layout="constrained")
    ax = figure.add_subplot()
    points = np.array(explorer.points)
    curve = explorer.path()
    ax.plot(*curve.T, **style("curve"))
    companion = explorer.companion_path()
    if companion is not None:
        ax.plot(*companion.T, **style("curve", color=style("construction")["color"],
                                      linewidth=0.8 * style("curve")["linewidth"]))
    derived = explorer.derived_points()
    if derived is not None:
        ax.plot(*derived.T, **style("control_graph", color=style("construction")["color"]))
        ax.plot(*derived.T, "s", color=style("construction")["color"], markersize=4)
    for a, b in explorer.segments:
        ax.plot(*points[[a, b]].T, **style("control_graph"))
    if explorer.lam_values:
        _draw_levels(ax, explorer, points)
    if explorer.comb:
        _draw_comb(ax, explorer, points, curve)
    if explorer.frame:
        _draw_frame(ax, explorer, points)
    for role in ("control_points", "tangent_handle"):
        chosen = [k for k, r in enumerate(explorer.point_roles) if r == role]
        if not chosen:
            continue
        look = style("control_points") if role == "control_points" else style(
            "control_points", color=style("tangent_segment")["color"])
        ax.plot(*points[chosen].T, **look)
    for name, (x, y) in zip(explorer.labels, points, strict=True):
        ax.annotate(name, (x, y), xytext=(5, 5), textcoords="offset points", fontsize=8)
    x0, x1, y0, y1 = explorer.view
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_title(explorer.title, fontsize=10)
    if explorer.status:
        ax.set_xlabel(explorer.status, fontsize=9)
    describe(figure, f"{explorer.description} Now: {explorer.describe()}", key="explorer")
    return figure


def png_bundle(explorer):
    """``(base64 PNG, metadata)`` of :func:`static_figure`, its ``alt`` the description."""
    from course.plotting.describe import description

    figure = static_figure(explorer)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=DPI, facecolor="white")
    width, height = (int(round(v * DPI)) for v in SIZE)
    return (base64.b64encode(buffer.getvalue()).decode("ascii"),
            {"alt": description(figure), "width": width, "height": height})
