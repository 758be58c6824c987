"""Figures beyond the chapter: de Boor's pyramid, knot insertion, Bézier extraction, rational
curves and their weights, the exact circle's radius, and a curve fitted to data.

Every function takes an optional ``ax``, draws in the course's visual language (the roles
of :data:`course.plotting.styles.ROLE_STYLES`) and returns a dataclass of the artists
with an ``update(...)`` method, like the other figure functions of :mod:`course.plotting`.
"""

from dataclasses import dataclass, field

import numpy as np

from course._validation import as_points, as_single_parameter
from course.plotting._shared import (
    add_legend,
    as_samples,
    axes_for,
    check_ax,
    curve_domain,
    geometry_axes,
    line_points,
    new_axes,
    plot_points,
    relabel_legend,
    set_line_points,
    tidy_axes,
)
from course.plotting.constructions import LevelPyramidArtists, _draw_pyramid
from course.plotting.curves import draw_control
from course.plotting.describe import count_words, curve_words, describe
from course.plotting.styles import _C, BASIS_COLORS, line_style, style

__all__ = ["BezierPiecesArtists", "DeBoorArtists", "FitArtists", "RefinementArtists",
           "WeightArtists", "plot_bezier_pieces", "plot_de_boor", "plot_fit", "plot_radius_error",
           "plot_refinement", "plot_weights"]


def _check_spline(curve, name="curve"):
    for attribute in ("control_points", "order", "knots"):
        if getattr(curve, attribute, None) is None:
            raise TypeError(f"{name} must be a BSplineCurve or NURBSCurve (with control points, "
                            f"order and knots); got {type(curve).__name__}")
    return curve


def _single_lam(curve, lam):
    return as_single_parameter(lam, curve_domain(curve), "lam", "the construction at one λ")


# --------------------------------------------------------------------------- de Boor


def _de_boor_levels(curve, lam):
    """The levels of de Boor's algorithm (projected, for a NURBS curve)."""
    from course.bspline_algorithms import de_boor

    return de_boor(curve, lam)


@dataclass
class DeBoorArtists(LevelPyramidArtists):
    """What :func:`plot_de_boor` drew (see :class:`LevelPyramidArtists`).

    Attributes
    ----------
    active : Line2D or Line3D
        Level 0: the d control points that act on λ, joined (orange).
    levels : list of Line2D or Line3D
        Levels 1 .. d-1; the last one is the point P(λ).
    points, graph : Line2D or Line3D
        All the control points and the control graph.
    """

    active: object = None
    construction = "de Boor's algorithm"

    def update(self, curve, lam):
        """Redraw the pyramid for ``curve`` at ``lam`` (the same order)."""
        lam = _single_lam(curve, lam)
        levels = _de_boor_levels(curve, lam)
        if len(levels) - 1 != len(self.levels):
            raise ValueError("update needs a curve of the same order; draw a new figure for "
                             "another order")
        set_line_points(self.active, levels[0])
        return self._move(curve, levels, np.asarray(curve.control_points), curve_domain(curve),
                          lam)


def plot_de_boor(curve, lam, ax=None, show_curve=True, labels=None, legend=True, samples=300):
    """Draw de Boor's algorithm at one parameter: the B-spline counterpart of de Casteljau.

    Parameters
    ----------
    curve : BSplineCurve or NURBSCurve
    lam : float
        A parameter of the domain [λ_{d-1}, λ_{n+1}].
    ax : matplotlib Axes, optional
    show_curve : bool
        The whole curve faded, and solid from the start of the domain up to λ.
    labels : bool, optional
        Label P_0 ... P_n (default: at most 12 points).
    legend : bool
    samples : int

    Returns
    -------
    DeBoorArtists
        ``update(curve, lam)`` moves everything.

    Notes
    -----
    With λ in the span [λ_j, λ_{j+1}), only P_{j-d+1} ... P_j act (level 0, in orange).
    Level r holds d-r points, each on a segment of level r-1, dividing it in the ratio
    (λ - λ_i) : (λ_{i+d-r} - λ), a ratio that changes from segment to segment (in de
    Casteljau's construction it is λ : 1-λ everywhere). The last level is P(λ). For a
    NURBS curve the construction runs on (w P, w) and every level is projected.
    """
    _check_spline(curve)
    lam = _single_lam(curve, lam)
    samples = as_samples(samples)
    levels = _de_boor_levels(curve, lam)
    points = np.asarray(curve.control_points)
    ax = axes_for(ax, points.shape[1])

    def acting(ax):
        return plot_points(ax, levels[0], **line_style(
            "construction", color=_C["orange"], linewidth=2.2, markersize=9,
            label=f"the d = {len(levels)} points acting on λ"))

    drawn, active = _draw_pyramid(ax, curve, levels, points, lam, curve_domain(curve),
                                  show_curve, labels, legend, samples, before_levels=acting,
                                  construction="de Boor's algorithm")
    return DeBoorArtists(active=active, **drawn)


# ----------------------------------------------------------------------- refinement


@dataclass
class RefinementArtists:
    """What :func:`plot_refinement` drew.

    Attributes
    ----------
    curve : Line2D or Line3D
    old_points, old_graph : Line2D or Line3D
        The control points and graph before insertion (grey, dashed).
    new_points, new_graph : Line2D or Line3D
        After insertion (bluish green).
    ax : Axes
    """

    curve: object
    old_points: object
    old_graph: object
    new_points: object
    new_graph: object
    ax: object
    samples: int = 400

    def update(self, curve, refined):
        """Show ``curve`` and its refinement ``refined``."""
        lo, hi = curve_domain(curve)
        set_line_points(self.curve, curve(np.linspace(lo, hi, self.samples)))
        for line in (self.old_points, self.old_graph):
            set_line_points(line, np.asarray(curve.control_points))
        for line in (self.new_points, self.new_graph):
            set_line_points(line, np.asarray(refined.control_points))
        for line, when, count in ((self.old_graph, "before", len(curve.control_points)),
                                  (self.new_graph, "after", len(refined.control_points))):
            old, new = line.get_label(), f"{when}: {count} points"
            line.set_label(new)
            relabel_legend(self.ax, old, new)
        describe(self.ax, _refinement_words(curve, refined), key=("refinement", id(self.ax)))
        return self


def _refinement_words(curve, refined):
    return (f"{curve_words(curve)} with its control graph before knot insertion "
            f"({count_words(len(curve.control_points), 'point')}, grey dashed) and after it "
            f"({count_words(len(refined.control_points), 'point')}, green, closer to the curve)")


def plot_refinement(curve, refined, ax=None, legend=True, samples=400):
    """Draw a curve with its control graph before and after knot insertion.

    Parameters
    ----------
    curve, refined : BSplineCurve or NURBSCurve
        The same curve on two knot vectors (``refined = curve.insert_knot(...)`` or
        ``curve.refine(...)``).

    Returns
    -------
    RefinementArtists

    Notes
    -----
    Every new control point lies on a leg of the old control graph (Boehm's rule cuts
    the corners), so the new graph lies inside the old one and, as more knots go in,
    closes in on the curve.
    """
    _check_spline(curve)
    _check_spline(refined, "refined")
    samples = as_samples(samples)
    old = np.asarray(curve.control_points)
    new = np.asarray(refined.control_points)
    ax = axes_for(ax, old.shape[1])
    lo, hi = curve_domain(curve)
    line = plot_points(ax, curve(np.linspace(lo, hi, samples)), **line_style("curve"))
    old_graph = plot_points(ax, old, **line_style("control_graph",
                                                    label=f"before: {len(old)} points"))
    old_points = plot_points(ax, old, **line_style("control_points", color=_C["black"],
                                                     markersize=6, label=None))
    new_graph = plot_points(ax, new, **line_style(
        "construction", linewidth=1.8, markersize=7, label=f"after: {len(new)} points"))
    new_points = new_graph
    geometry_axes(ax, old.shape[1])
    if legend:
        add_legend(ax)
    describe(ax, _refinement_words(curve, refined), key=("refinement", id(ax)))
    return RefinementArtists(curve=line, old_points=old_points, old_graph=old_graph,
                             new_points=new_points, new_graph=new_graph, ax=ax, samples=samples)


# ------------------------------------------------------------------ Bézier extraction


@dataclass
class BezierPiecesArtists:
    """What :func:`plot_bezier_pieces` drew: one control graph and one curve per piece."""

    graphs: list
    curves: list
    joints: object
    ax: object


def plot_bezier_pieces(curve, ax=None, legend=True, samples=80):
    """Draw the Bézier pieces of a B-spline (or NURBS) curve, each in its own colour.

    Parameters
    ----------
    curve : BSplineCurve or NURBSCurve, or a list of Bézier curves
        A spline is split with ``curve.to_bezier()``.

    Returns
    -------
    BezierPiecesArtists
        ``graphs[q]`` and ``curves[q]`` of piece q; ``joints``: where pieces meet.
    """
    try:
        pieces = curve.to_bezier() if hasattr(curve, "to_bezier") else list(curve)
    except TypeError:
        pieces = []
    if not pieces or not all(hasattr(p, "control_points") for p in pieces):
        raise TypeError("curve must be a B-spline or NURBS curve (with to_bezier) or a list of "
                        "Bézier curves")
    samples = as_samples(samples)
    dim = np.asarray(pieces[0].control_points).shape[1]
    ax = axes_for(ax, dim)
    s = np.linspace(0.0, 1.0, samples)
    graphs, curves = [], []
    for q, piece in enumerate(pieces):
        color = BASIS_COLORS[q % len(BASIS_COLORS)]
        points = np.asarray(piece.control_points)
        graphs.append(plot_points(ax, points, **line_style(
            "construction", color=color, linestyle=(0, (4, 2)), label=None)))
        curves.append(plot_points(ax, piece(s), **line_style(
            "curve", color=color, label=f"piece {q}" if q < 8 else None)))
    ends = np.array([np.asarray(p.control_points)[0] for p in pieces]
                    + [np.asarray(pieces[-1].control_points)[-1]])
    joints = plot_points(ax, ends, **line_style("point", markersize=9,
                                                  label="joints (the knots)"))
    geometry_axes(ax, dim)
    if legend:
        add_legend(ax, fontsize=8)
    describe(ax, f"{count_words(len(pieces), 'Bézier piece')} of "
             + (curve_words(curve) if hasattr(curve, "to_bezier") else "a piecewise curve")
             + ", each piece and its control graph in its own colour, with the "
             f"{count_words(len(ends), 'joint')} between pieces marked")
    return BezierPiecesArtists(graphs=graphs, curves=curves, joints=joints, ax=ax)


# ------------------------------------------------------------------------- weights


@dataclass
class WeightArtists:
    """What :func:`plot_weights` drew: the curve, its control graph and one w_i per point."""

    curve: object
    points: object
    graph: object
    texts: list
    ax: object
    samples: int = 400

    def update(self, curve):
        """Redraw for a NURBS curve with new points or weights (the same count)."""
        lo, hi = curve_domain(curve)
        set_line_points(self.curve, curve(np.linspace(lo, hi, self.samples)))
        points = np.asarray(curve.control_points)
        set_line_points(self.points, points)
        set_line_points(self.graph, points)
        for text, point, w in zip(self.texts, points, curve.weights):
            text.set_position(point[:2])
            text.set_text(_weight_text(w))
        describe(self.ax, _weight_words(curve), key=("weights", id(self.ax)))
        return self


def _weight_words(curve):
    weights = ", ".join(f"{w:.3g}" for w in curve.weights)
    return (f"{curve_words(curve)} with its {count_words(len(curve.weights), 'control point')} "
            f"and control graph, each point labelled with its weight w (weights {weights})")


def _weight_text(w):
    return f"  $w$={w:.3g}"


def plot_weights(curve, ax=None, legend=True, samples=400):
    """Draw a NURBS curve with its control graph and the weight w_i beside every P_i.

    Returns
    -------
    WeightArtists
        ``update(curve)`` after a weight or a point changed.
    """
    _check_spline(curve)
    if getattr(curve, "weights", None) is None:
        raise TypeError(f"curve must be a NURBSCurve (with weights); got {type(curve).__name__}")
    samples = as_samples(samples)
    points = np.asarray(curve.control_points)
    if points.shape[1] != 2:
        raise ValueError("plot_weights draws 2-D curves (the weights are written in the plane)")
    ax = axes_for(ax, 2)
    lo, hi = curve_domain(curve)
    line = plot_points(ax, curve(np.linspace(lo, hi, samples)), **line_style("curve"))
    control = draw_control(ax, points, False)
    texts = [ax.annotate(_weight_text(w), point, fontsize=8, color="0.25",
                         xytext=(4, 4), textcoords="offset points")
             for point, w in zip(points, curve.weights)]
    geometry_axes(ax, 2)
    if legend:
        add_legend(ax)
    describe(ax, _weight_words(curve), key=("weights", id(ax)))
    return WeightArtists(curve=line, points=control.points, graph=control.graph, texts=texts,
                         ax=ax, samples=samples)


# ---------------------------------------------------------------------- the circle


def plot_radius_error(curves, center, radius, labels=None, ax=None, samples=4000, floor=1e-17):
    """Plot the largest | |P(λ) - c| - r | in each degree of the angle of P(λ), log scale.

    Parameters
    ----------
    curves : sequence of curves
        Curves that should lie on the circle (a NURBS circle, Bézier approximations).
    center : array_like, shape (2,)
    radius : float
    labels : sequence of str, optional
    floor : float
        Errors below it (exact zeros) are drawn at ``floor``, so a log scale can show them.

    Returns
    -------
    list of Line2D
    """
    center = np.asarray(center, dtype=float)[:2]
    if ax is None:
        ax = new_axes(2, size=(7.2, 3.6))
    else:
        check_ax(ax)
    tidy_axes(ax)
    labels = labels or [type(c).__name__ for c in curves]
    lines = []
    for q, (curve, label) in enumerate(zip(curves, labels)):
        lo, hi = curve_domain(curve)
        points = np.asarray(curve(np.linspace(lo, hi, samples)))[:, :2] - center
        angle = np.degrees(np.mod(np.arctan2(points[:, 1], points[:, 0]), 2 * np.pi))
        error = np.abs(np.hypot(points[:, 0], points[:, 1]) - radius)
        # the largest error in each degree of angle: rounding noise drawn as its envelope
        bins = np.minimum(angle.astype(np.intp), 359)
        worst = np.full(360, np.nan)
        np.fmax.at(worst, bins, error)
        (line,) = ax.semilogy(np.arange(360) + 0.5, np.maximum(worst, floor),
                              color=BASIS_COLORS[q], linewidth=1.8, label=label)
        lines.append(line)
    ax.set_xlabel("angle of $P(\\lambda)$ (degrees)")
    ax.set_ylabel("$|\\,|P(\\lambda) - c| - r\\,|$")
    ax.set_xlim(0, 360)
    ax.axhline(np.finfo(float).eps * radius, **style("knot_guides", label="machine ε · r"))
    add_legend(ax)
    describe(ax, "a log-scale plot of how far each curve strays from the circle of radius "
             f"{radius:.3g}, the largest | |P(λ) − c| − r | in each degree of angle from 0 to "
             f"360°, for {', '.join(labels)}; a grey line marks machine ε · r")
    return lines


# ----------------------------------------------------------------------- fitting


@dataclass
class FitArtists:
    """What :func:`plot_fit` drew: the data, the fitted curve and its control graph."""

    data: object
    curve: object
    points: object
    graph: object
    ax: object
    samples: int = 1000
    extra: dict = field(default_factory=dict)

    def update(self, curve):
        """Show another fit of the same data."""
        lo, hi = curve_domain(curve)
        set_line_points(self.curve, curve(np.linspace(lo, hi, self.samples)))
        points = np.asarray(curve.control_points)
        set_line_points(self.points, points)
        set_line_points(self.graph, points)
        old = self.points.get_label()
        new = _fit_label(len(points))
        self.points.set_label(new)
        relabel_legend(self.ax, old, new)
        describe(self.ax, _fit_words(len(line_points(self.data)), curve), key=("fit", id(self.ax)))
        return self


def _fit_words(count, curve):
    return (f"{count_words(count, 'data point')} as black dots and {curve_words(curve)} fitted "
            f"to them, with its {count_words(len(curve.control_points), 'control point')} and "
            "control graph")


def _fit_label(count):
    return f"{count} control points"


def plot_fit(data, curve, ax=None, legend=True, samples=1000):
    """Draw data points and the B-spline fitted to them, with its control graph.

    Parameters
    ----------
    data : array_like, shape (m+1, dim)
    curve : BSplineCurve
        From :func:`course.fitting.fit_bspline` or :func:`course.fitting.interpolate_bspline`.

    Returns
    -------
    FitArtists
        ``update(curve)`` shows another fit of the same data.
    """
    data = as_points(data, "data")
    _check_spline(curve)
    samples = as_samples(samples)
    ax = axes_for(ax, data.shape[1])
    dots = plot_points(ax, data, color="black", marker=".", markersize=3.5, linestyle="none",
                        zorder=4, label=f"data ({len(data)} points)")
    lo, hi = curve_domain(curve)
    line = plot_points(ax, curve(np.linspace(lo, hi, samples)),
                        **line_style("curve", label="fitted B-spline"))
    points = np.asarray(curve.control_points)
    graph = plot_points(ax, points, **line_style("control_graph", alpha=0.7, label=None))
    markers = plot_points(ax, points, **line_style("control_points", markersize=5,
                                                     label=_fit_label(len(points))))
    geometry_axes(ax, data.shape[1])
    if legend:
        add_legend(ax)
    describe(ax, _fit_words(len(data), curve), key=("fit", id(ax)))
    return FitArtists(data=dots, curve=line, points=markers, graph=graph, ax=ax,
                      samples=samples)
