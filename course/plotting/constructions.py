"""Bézier constructions: de Casteljau's levels (eq. 7.14) and the convex hull (7.4.2 d)."""

from dataclasses import dataclass

import numpy as np

from course._validation import as_points, as_single_parameter
from course.hull import convex_hull, convex_hull_3d
from course.plotting._shared import (
    add_legend,
    as_samples,
    axes_for,
    control_points_of,
    geometry_axes,
    is_3d,
    move_labels,
    pad3,
    plot_points,
    refresh_legend,
    relabel_legend,
    rescale_axes,
    set_line_points,
    want_labels,
)
from course.plotting.curves import draw_control
from course.plotting.describe import count_words, curve_words, describe
from course.plotting.styles import LEVEL_COLORS, line_style, style


def _casteljau_levels(curve, lam):
    """Levels 0 .. n of the construction, from the curve's own ``de_casteljau`` (eq. 7.14)."""
    _, levels = curve.de_casteljau(lam)
    return [np.asarray(level, dtype=float) for level in levels]


@dataclass
class LevelPyramidArtists:
    """What a level-by-level construction drew: de Casteljau's (eq. 7.14) or de Boor's.

    Both constructions are pyramids: level 0 is a row of points, each next level holds one
    point fewer, each on a segment of the level before, and the last level is the single
    point P(λ). :func:`plot_de_casteljau` and :func:`course.plotting.plot_de_boor` draw
    them with the same helper (:func:`_draw_pyramid`) and move them with :meth:`_move`.

    Attributes
    ----------
    levels : list of Line2D or Line3D
        ``levels[r-1]`` is level r = 1 .. n of the construction; the last one is the
        single point P(λ).
    point : Line2D or Line3D
        The point P(λ) (the same object as ``levels[-1]``; for a de Casteljau construction
        of degree 0, where there are no levels, the only control point).
    curve, traced : Line2D or Line3D or None
        The whole curve, faded, and its part from the start of the domain to λ.
    points, graph : Line2D or Line3D
        The control points and the control graph.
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
    #: The construction's name in the figure's description.
    construction = "de Casteljau's construction"

    def _move(self, curve, levels, control, domain, lam):
        """Move every artist to ``levels`` (as many as drawn), ``control`` and ``lam``."""
        self.lam = lam
        for line, level in zip(self.levels, levels[1:]):
            set_line_points(line, level)
        set_line_points(self.point, levels[-1])
        set_line_points(self.points, control)
        set_line_points(self.graph, control)
        if self.labels:
            self.labels = move_labels(self.ax, self.labels, control)
        if self.curve is not None:
            lo, hi = domain
            set_line_points(self.curve, curve(np.linspace(lo, hi, self.samples)))
            set_line_points(self.traced, curve(np.linspace(lo, lam, self.samples)))
        old, new = self.point.get_label(), _point_legend(lam)
        self.point.set_label(new)
        relabel_legend(self.ax, old, new)
        describe(self.ax, pyramid_words(curve, levels, lam, self.construction,
                                        self.curve is not None), key=("construction", id(self.ax)))
        return self


def pyramid_words(curve, levels, lam, construction, show_curve=True):
    """The description of a construction's figure: the curve, its levels and P(λ)."""
    control = np.asarray(levels[0])
    text = (f"{curve_words(curve)} with its {count_words(len(control), 'control point')} "
            f"and control graph, and {construction} at λ = {lam:.2f}: "
            f"{count_words(len(levels) - 1, 'level')} of intermediate points joined by "
            "construction lines, down to the point P(λ), which is marked")
    if show_curve:
        text += "; the curve is drawn solid from its start up to P(λ) and faded after it"
    return text


def _draw_pyramid(ax, curve, levels, control, lam, domain, show_curve=True, labels=None,
                  legend=True, samples=300, before_levels=None,
                  construction="de Casteljau's construction"):
    """Draw a construction's pyramid; return the keyword arguments of its artists' dataclass.

    The whole curve over ``domain`` faded and its part up to ``lam`` solid (with
    ``show_curve``), the ``control`` points and graph (labelled as :func:`want_labels`
    decides), then ``before_levels(ax)`` if given (de Boor's acting points), then levels
    1 .. n (:func:`_draw_levels`), the axes and the legend.
    """
    dim = np.asarray(control).shape[1]
    whole = traced = None
    if show_curve:
        lo, hi = domain
        whole = plot_points(ax, np.asarray(curve(np.linspace(lo, hi, samples))),
                             **line_style("faded_curve", label=None))
        traced = plot_points(ax, np.asarray(curve(np.linspace(lo, lam, samples))),
                              **line_style("curve", label=r"$P(\lambda)$"))
    control_artists = draw_control(ax, control, want_labels(labels, len(control)))
    extra = before_levels(ax) if before_levels is not None else None
    lines, point = _draw_levels(ax, levels, lam)
    geometry_axes(ax, dim)
    if legend:
        add_legend(ax)
    drawn = dict(levels=lines, point=point, curve=whole, traced=traced,
                 points=control_artists.points, graph=control_artists.graph,
                 labels=control_artists.labels, lam=lam, ax=ax, samples=samples)
    describe(ax, pyramid_words(curve, levels, lam, construction, show_curve),
             key=("construction", id(ax)))
    return drawn, extra


@dataclass
class DeCasteljauArtists(LevelPyramidArtists):
    """What :func:`plot_de_casteljau` drew (see :class:`LevelPyramidArtists`).

    ``levels[r-1]`` is level r = 1 .. n (n+1-r points joined by the construction lines);
    level 0 is the control points and graph.
    """

    def update(self, curve, lam):
        """Redraw the construction for ``curve`` at parameter ``lam`` (any degree)."""
        lam = as_single_parameter(lam, (0.0, 1.0), "lam", "the construction at one λ")
        levels = _casteljau_levels(curve, lam)
        if len(levels) - 1 != len(self.levels):  # the degree changed: new construction lines
            for line in set(self.levels) | {self.point}:
                line.remove()
            self.levels, self.point = _draw_levels(self.ax, levels, lam)
        return self._move(curve, levels, levels[0], (0.0, 1.0), lam)


def _draw_levels(ax, levels, lam):
    """Lines of levels 1 .. n (the last is the point P(λ)); for degree 0 only the point.

    Each level has its own hue and a lighter weight than the one before; level n-1, the
    segment whose point at λ is P(λ) and which is tangent to the curve there (7.4.2 c), is
    drawn in the ``tangent_segment`` role.
    """
    n = len(levels) - 1
    lines = []
    for r, level in enumerate(levels[1:-1], start=1):
        lines.append(plot_points(ax, level, **_level_style(r, n)))
    point = plot_points(ax, levels[-1], **line_style("point", label=_point_legend(lam)))
    if n >= 1:
        lines.append(point)
    return lines, point


def _level_style(r, n):
    """The style of construction level r of n: one hue per level, thinning; the last
    (tangent) level emphasised."""
    if r == n - 1:
        return line_style("tangent_segment", label=r"tangent at $P(\lambda)$")
    weight = 2.0 - 0.8 * (r - 1) / max(n - 3, 1)
    return line_style("construction", color=LEVEL_COLORS[(r - 1) % len(LEVEL_COLORS)],
                       linewidth=weight, label=f"level {r}")


def _point_legend(lam):
    return rf"$P(\lambda)$, $\lambda = {lam:.2f}$"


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
    from course.bezier import BezierCurve

    if not isinstance(curve, BezierCurve):
        raise TypeError(f"curve must be a BezierCurve (with control_points); got "
                        f"{type(curve).__name__}")
    lam = as_single_parameter(lam, (0.0, 1.0), "lam", "the construction at one λ")
    samples = as_samples(samples)
    levels = _casteljau_levels(curve, lam)
    ax = axes_for(ax, levels[0].shape[1])
    drawn, _ = _draw_pyramid(ax, curve, levels, levels[0], lam, (0.0, 1.0), show_curve, labels,
                             legend, samples)
    return DeCasteljauArtists(**drawn)


# --------------------------------------------------------------------------- convex hull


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
        if is_3d(self.ax):
            self.vertices = _hull_faces(points)
            points3 = pad3(points, self.ax)
            self.patch.set_verts([points3[face] for face in self.vertices])
        else:
            self.vertices = convex_hull(points)
            self.patch.set_xy(points[self.vertices])
        describe(self.ax, hull_words(points, self.vertices), key=("hull", id(self.patch)))
        return self


def _hull_points(points):
    """The points of a hull: an array, or the control points of a curve."""
    from course.curve import Curve

    if isinstance(points, Curve) or callable(points):
        control = control_points_of(points) if isinstance(points, Curve) else None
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
    ax = axes_for(ax, dim)
    kwargs = style("hull", label=label)
    kwargs.update(patch_kwargs)
    if dim == 3 or is_3d(ax):
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        points3 = pad3(points, ax)
        faces = _hull_faces(points)
        glass = style("hull_3d", label=label)  # see-through: what is inside stays visible
        glass.update(patch_kwargs)
        patch = Poly3DCollection([points3[face] for face in faces], **glass)
        ax.add_collection3d(patch)
        vertices = faces
    else:
        from matplotlib.patches import Polygon

        vertices = convex_hull(points)
        patch = Polygon(points[vertices], closed=True, **kwargs)
        ax.add_patch(patch)
    ax.update_datalim(points[:, :2])
    rescale_axes(ax)
    geometry_axes(ax, dim)
    refresh_legend(ax)
    describe(ax, hull_words(points, vertices), key=("hull", id(patch)))
    return HullArtists(patch=patch, vertices=vertices, ax=ax)


def hull_words(points, vertices):
    """The description of a convex hull: shaded, of how many points, with how many corners."""
    if np.shape(points)[1] == 3:
        return (f"the convex hull of {count_words(len(points), 'point')}, a see-through solid "
                f"with {count_words(len(vertices), 'triangular face')}")
    return (f"the convex hull of {count_words(len(points), 'point')}, shaded: a convex polygon "
            f"with {count_words(len(vertices), 'corner')}")
