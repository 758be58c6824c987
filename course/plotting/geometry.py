"""Figures of the geometry of curves (beyond the chapter): combs, derivatives, tubes, crossings.

Each function takes an optional ``ax``, draws, and returns its artists (the comb and the
derivative plot as small dataclasses whose ``update(curve)`` moves them, for the
explorers of :mod:`course.widgets.geometry`):

* :func:`plot_curvature_comb`: a tooth κ(λ) N(λ) long (scaled) at every sample, pointing
  away from the centre of curvature, and the line through the tooth tips. Where the
  outline breaks, the curvature jumps (a C1 join);
* :func:`plot_derivative`: one coordinate of d^ν P/dλ^ν against λ, span by span, so that
  a jump at a break shows as a gap and is not bridged;
* :func:`plot_tube`: a tube swept along a 3-D curve by a frame (Frenet or
  rotation-minimising), with a stripe along the frame's first normal, so a twist shows;
* :func:`plot_crossings`: marks where two curves cross; :func:`equal_3d` gives a 3-D axes
  equal scales.

Styles come from :func:`course.plotting.style`: teeth in the ``construction`` role, the
comb's outline in the ``highlight`` colour, the stripe in the ``tangent`` role, the tube
in the ``hull`` colour, crossings in the ``point`` role.
"""

from dataclasses import dataclass

import numpy as np

from course.geometry import curvature_vectors
from course.plotting._shared import axes_for
from course.plotting.describe import count_words, curve_words, describe
from course.plotting.styles import style

__all__ = ["CombArtists", "DerivativeArtists", "TubeArtists", "equal_3d", "plot_crossings",
           "plot_curvature_comb", "plot_derivative", "plot_tube", "span_samples"]


def span_samples(curve, per_span):
    """Parameters sampling each span of ``curve`` on its own, ends included.

    Returns a list of 1-D arrays, one per span; each span's last parameter is moved just
    inside it (``nextafter``), so that it is evaluated on that span's polynomial (the
    left limit at the break).
    """
    breaks = np.asarray(curve.breaks)
    pieces = []
    for j, (a, b) in enumerate(zip(breaks[:-1], breaks[1:])):
        lam = np.linspace(a, b, per_span)
        if j < len(breaks) - 2:
            lam[-1] = np.nextafter(b, -np.inf)
        pieces.append(lam)
    return pieces


def _comb_geometry(curve, per_span, scale):
    lam = np.concatenate(span_samples(curve, per_span))
    points = curve(lam)
    vectors = curvature_vectors(curve, lam)
    if scale is None:
        size = np.ptp(points, axis=0).max()
        scale = 0.25 * size / max(np.linalg.norm(vectors, axis=1).max(), 1e-300)
    tips = points - scale * vectors  # away from the centre of curvature
    return lam, points, tips, scale


@dataclass
class CombArtists:
    """What :func:`plot_curvature_comb` drew; ``update(curve)`` moves it."""

    teeth: object
    tips: object
    scale: float
    per_span: int

    def update(self, curve):
        _, points, tips, _ = _comb_geometry(curve, self.per_span, self.scale)
        _set_teeth(self.teeth, points, tips)
        _set_line(self.tips, tips)
        describe(self.tips.axes, _comb_words(curve, len(points)), key=("comb", id(self.tips)))
        return self


def _comb_words(curve, teeth):
    return (f"the curvature comb of {curve_words(curve)}: {teeth} teeth along the curve, each "
            "as long as the curvature there, their tips joined by a line")


def _set_teeth(collection, points, tips):
    collection.set_segments(np.stack([points, tips], axis=1))


def _set_line(line, points):
    if hasattr(line, "set_data_3d") and points.shape[1] == 3:
        line.set_data_3d(*points.T)
    else:
        line.set_data(points[:, 0], points[:, 1])


def plot_curvature_comb(curve, ax=None, per_span=40, scale=None, label="curvature comb"):
    """Draw the curvature comb of a 2-D or 3-D curve.

    Parameters
    ----------
    curve : course.curve.Curve
    ax : Axes, optional
        A 2-D axes (3-D for a 3-D curve); created if None.
    per_span : int
        Teeth per span (per curve for a one-span curve).
    scale : float, optional
        Tooth length per unit curvature; by default the longest tooth is a quarter of the
        curve's size. Pass the same scale to compare combs.
    label : str

    Returns
    -------
    CombArtists
        ``teeth`` (a LineCollection), ``tips`` (the line through the tips), ``scale``.
    """
    from matplotlib.collections import LineCollection

    ax = axes_for(ax, curve.dim)
    _, points, tips, scale = _comb_geometry(curve, per_span, scale)
    teeth_style = style("construction", linewidth=0.8, alpha=0.8)
    teeth_style.pop("marker", None)
    segments = np.stack([points, tips], axis=1)
    if curve.dim == 3:
        from mpl_toolkits.mplot3d.art3d import Line3DCollection

        teeth = Line3DCollection(segments, colors=teeth_style["color"],
                                 linewidths=teeth_style["linewidth"])
        ax.add_collection3d(teeth)
    else:
        teeth = LineCollection(segments, colors=teeth_style["color"],
                               linewidths=teeth_style["linewidth"], alpha=0.8)
        ax.add_collection(teeth)
    tip_style = style("highlight", linewidth=1.6, alpha=1.0, label=label)
    tip_style.pop("solid_capstyle", None)
    tips_line = ax.plot(*tips.T, **tip_style)[0]
    ax.autoscale_view()
    describe(ax, _comb_words(curve, len(points)), key=("comb", id(tips_line)))
    return CombArtists(teeth, tips_line, scale, per_span)


@dataclass
class DerivativeArtists:
    """What :func:`plot_derivative` drew: one line per span; ``update(curve)`` moves them."""

    lines: list
    nu: int
    coordinate: int
    per_span: int

    def update(self, curve):
        for line, lam in zip(self.lines, span_samples(curve, self.per_span)):
            line.set_data(lam, curve(lam, self.nu)[:, self.coordinate])


def plot_derivative(curve, nu=1, coordinate=0, ax=None, per_span=60, label=None, **kwargs):
    """Draw coordinate ``coordinate`` of d^ν P/dλ^ν against λ, each span separately.

    A gap between two spans' lines at a break is a jump in that derivative.

    Parameters
    ----------
    curve : course.curve.Curve
    nu : int
        The derivative (0 for the coordinate itself).
    coordinate : int
        0 for x, 1 for y, 2 for z.
    ax : Axes, optional
    per_span : int
    label : str, optional
        Default like ``x'(λ)``.

    Returns
    -------
    DerivativeArtists
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(5, 3), layout="constrained")
    name = "xyz"[coordinate] + "'" * nu if nu <= 3 else f"{'xyz'[coordinate]}^({nu})"
    label = f"${name}(\\lambda)$" if label is None else label
    line_style = style("curve", linewidth=2.0, **kwargs)
    lines = []
    for j, lam in enumerate(span_samples(curve, per_span)):
        lines.append(ax.plot(lam, curve(lam, nu)[:, coordinate], **dict(
            line_style, label=label if j == 0 else None))[0])
    ax.set_xlabel(r"$\lambda$")
    ax.set_ylabel(label)
    of = f"derivative {nu} of " if nu else ""
    describe(ax, f"the {'xyz'[coordinate]} coordinate of {of}{curve_words(curve)} plotted "
             f"against λ, one line per span ({count_words(len(lines), 'span')})")
    return DerivativeArtists(lines, nu, coordinate, per_span)


def _tube_mesh(points, normals, binormals, radius, sides):
    angle = np.linspace(0, 2 * np.pi, sides + 1)
    ring = np.cos(angle)[None, :, None] * normals[:, None] + \
        np.sin(angle)[None, :, None] * binormals[:, None]
    return points[:, None, :] + radius * ring


@dataclass
class TubeArtists:
    """What :func:`plot_tube` drew: the tube surface and the stripe along the first normal."""

    surface: object
    stripe: object


def plot_tube(points, normals, binormals, ax=None, radius=0.2, sides=16,
              color=None, label="stripe along the first normal"):
    """Sweep a circle of ``radius`` along 3-D ``points`` in the planes of two normals.

    Parameters
    ----------
    points, normals, binormals : numpy.ndarray, shape (m, 3)
        The centre line and, at each point, the two unit normals of the frame (N and B
        for Frenet, U and V for a rotation-minimising frame).
    ax : 3-D Axes, optional
    radius : float
    sides : int
    color : str, optional
        The tube's colour (default the ``hull`` role's).

    Returns
    -------
    TubeArtists
        ``surface`` (Poly3DCollection) and ``stripe`` (the line points + 1.05 r N): where
        the frame twists, the stripe winds round the tube.
    """
    ax = axes_for(ax, 3)
    mesh = _tube_mesh(np.asarray(points), np.asarray(normals), np.asarray(binormals),
                      radius, sides)
    hull = style("hull")
    surface = ax.plot_surface(mesh[..., 0], mesh[..., 1], mesh[..., 2],
                              color=color or hull.get("facecolor", "#56B4E9"), alpha=0.45,
                              linewidth=0, shade=True)
    stripe_points = np.asarray(points) + 1.05 * radius * np.asarray(normals)
    stripe = ax.plot(*stripe_points.T, **style("tangent", linewidth=3.0, label=label))[0]
    describe(ax, f"a see-through tube of radius {radius:.3g} around a 3-D curve of "
             f"{len(stripe_points)} points, with a stripe along its first normal that shows "
             "how the frame twists")
    return TubeArtists(surface, stripe)


def equal_3d(ax, points, pad=0.1, thinnest=0.3):
    """Equal scales on x, y and z for a 3-D axes around ``points``, without an empty cube.

    The limits hug the points (plus ``pad`` of the largest extent) and the box takes the
    limits' proportions, so a unit is as long on every axis; no side is thinner than
    ``thinnest`` of the longest (a flat curve keeps some depth to be seen in).
    """
    points = np.asarray(points, dtype=float)
    lo, hi = points.min(axis=0), points.max(axis=0)
    longest = max(float(np.max(hi - lo)), 1e-12)
    half = np.maximum(0.5 * (hi - lo), 0.5 * thinnest * longest) + pad * longest
    centre = 0.5 * (lo + hi)
    ax.set_xlim(centre[0] - half[0], centre[0] + half[0])
    ax.set_ylim(centre[1] - half[1], centre[1] + half[1])
    ax.set_zlim(centre[2] - half[2], centre[2] + half[2])
    ax.set_box_aspect(tuple(half / half.max()))


def plot_crossings(points, ax=None, label="crossings"):
    """Mark crossing points (rows) found by :func:`course.geometry.intersections`."""
    points = np.asarray(points, dtype=float).reshape(-1, np.shape(points)[-1] if
                                                     np.ndim(points) > 1 else 2)
    ax = axes_for(ax, points.shape[1])
    marker = style("point", markersize=9, label=label, linestyle="none")
    describe(ax, f"{count_words(len(points), 'crossing point')} marked as yellow dots")
    return ax.plot(*points.T, **marker)[0]
