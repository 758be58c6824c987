"""Explorers of the geometry of curves (beyond the chapter): joins, curvature combs, frames.

* :func:`join_explorer`: two cubic Bézier pieces sharing the point P_3 = Q_0. Drag the
  points next to the joint and watch the class of the join (C0, G1, C1, C2) and the
  plots of x'(λ) and x''(λ), which show where each derivative jumps;
* :func:`curvature_comb_explorer`: the curvature comb of a natural spline, a
  Catmull-Rom curve, a Bézier curve or a cubic B-spline through points you move;
* :func:`frame_explorer`: the Frenet frame and the rotation-minimising frame at a point
  that a slider moves along a 3-D curve, beside tubes swept by each.

Each returns an explorer object (see :mod:`course.widgets._base`): set a widget's value
in a cell (``explorer.x.value = 2``) and read the figure's artists after it.

The figures they are made of are in :mod:`course.plotting.geometry`.
"""

import numpy as np

from course.examples import EXAMPLE_POINTS
from course.plotting.geometry import equal_3d, plot_curvature_comb, plot_derivative, plot_tube
from course.widgets._base import Explorer
from course.widgets._curve_common import _CurveExplorer, _editable, _Selection

__all__ = ["CurvatureCombExplorer", "FrameExplorer", "JoinExplorer", "COMB_KINDS",
           "FRAME_POINTS", "JOIN_POINTS", "comb_curve", "curvature_comb_explorer",
           "frame_explorer", "join_class", "join_explorer"]

#: P_0 ... P_3 of the first piece, then Q_1 ... Q_3 of the second (Q_0 = P_3 is shared).
JOIN_POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [2.5, 2.0], [3.0, 0.5],
                        [4.0, 1.5], [5.0, 1.0], [6.0, 0.0]])
JOIN_POINTS.setflags(write=False)

#: A 3-D path with an inflection in the middle: an S in the tilted plane z = 0.4 x, so
#: the Frenet frame flips there (a plane curve's inflection is a true κ = 0).
FRAME_POINTS = np.array([[0.0, 0.0, 0.0], [2.0, 3.0, 0.8], [4.0, 0.0, 1.6],
                         [6.0, -3.0, 2.4], [8.0, 0.0, 3.2]])
FRAME_POINTS.setflags(write=False)

JOIN_NAMES = ["$P_0$", "$P_1$", "$P_2$", "$P_3 = Q_0$", "$Q_1$", "$Q_2$", "$Q_3$"]


def join_class(continuity):
    """The strongest of gap, C0, G1, C1, C2 that a :class:`~course.geometry.Continuity` meets
    (:attr:`course.continuity.Continuity.join_class`)."""
    return continuity.join_class


class JoinExplorer(_CurveExplorer):
    """Two cubic Bézier pieces and the class of their join.

    Attributes
    ----------
    points : numpy.ndarray, shape (7, 2)
        P_0 ... P_3, then Q_1 ... Q_3; point 3 is the joint P_3 = Q_0.
    chain : course.curve.PiecewiseCurve
        The two pieces as one curve on [0, 2] (the second piece's parameter is λ - 1).
    continuity : course.geometry.Continuity
        The join's C^k and G^k.
    label : str
        ``"C0"``, ``"G1"``, ``"C1"``, ``"C2"`` (or ``"gap"``), shown in the title.
    coordinate : ipywidgets.Dropdown
        Which coordinate the derivative plots show, x or y.
    artists : namespace
        ``curve``, ``graph``, ``first`` and ``second`` (the derivative lines),
        ``names`` (the point labels), ``title``.
    """

    title = "Beyond the chapter: the join of two cubic Bézier pieces"

    def __init__(self, points=None, backend=None):
        import ipywidgets as widgets

        from course.plotting import plot_control_graph, plot_curve, style

        super().__init__(figsize=(9.0, 6.2), backend=backend)
        self.points = _editable(points, JOIN_POINTS, min_points=7)
        if self.points.shape != (7, 2):
            raise ValueError("points must be 7 plane points: P_0 ... P_3, then Q_1 ... Q_3 "
                             f"(Q_0 = P_3 is shared); got shape {self.points.shape}")
        grid = self.figure.add_gridspec(2, 2, height_ratios=(1.6, 1.0))
        self.ax = self.figure.add_subplot(grid[0, :])
        self.derivative_axes = [self.figure.add_subplot(grid[1, k]) for k in range(2)]
        self._build_chain()
        self.artists.curve = plot_curve(self.chain, ax=self.ax, control_graph=False,
                                        control_points=False, legend=False)
        self.artists.graph = plot_control_graph(self.points, ax=self.ax, labels=False,
                                                legend=False)
        self.artists.names = [self.ax.annotate(name, p, xytext=(6, 6),
                                               textcoords="offset points")
                              for name, p in zip(JOIN_NAMES, self.points)]
        self.coordinate = widgets.Dropdown(options=[("x", 0), ("y", 1)], value=0,
                                           description="coordinate")
        self.artists.first = plot_derivative(self.chain, 1, 0, ax=self.derivative_axes[0])
        self.artists.second = plot_derivative(self.chain, 2, 0, ax=self.derivative_axes[1])
        from course.plotting._shared import tidy_axes as _tidy

        for ax in self.derivative_axes:
            _tidy(ax)  # the course's quiet axes, as in the curve panel above
            ax.axvline(1.0, **style("knots", linewidth=0.8, marker=None, linestyle=":"))
        self.artists.title = self.ax.set_title(self._title_text())
        self._observe(self.coordinate, lambda change: self._recoordinate())
        self.controls = self._point_controls("point") + [self.coordinate]
        self.index.value = 2
        self._selection = _Selection(self, [self.ax])
        self._sync_sliders()
        self._fix_limits(self.ax)
        self._finish()

    def _build_chain(self):
        from course.continuity import join_continuity
        from course.intersections import piecewise_from_bezier

        self.chain = piecewise_from_bezier([self.points[:4], self.points[3:]])
        self.continuity = join_continuity(self.chain)[0]
        self.label = join_class(self.continuity)

    def _title_text(self):
        return f"the join is {self.label}   ({self.continuity})"

    def _points_changed(self, i):
        self._build_chain()
        self.artists.curve.update(self.chain)
        self.artists.graph.update(self.points)
        for text, p in zip(self.artists.names, self.points):
            text.xy = tuple(p)
        self._update_derivatives()
        self.artists.title.set_text(self._title_text())

    def _update_derivatives(self):
        for artists, ax in zip((self.artists.first, self.artists.second), self.derivative_axes):
            artists.coordinate = self.coordinate.value
            artists.update(self.chain)
            name = "xy"[self.coordinate.value]
            primes = "'" * artists.nu
            ax.set_ylabel(f"${name}{primes}(\\lambda)$")
            ax.relim()
            ax.autoscale_view()

    def _recoordinate(self):
        self._update_derivatives()
        self.redraw()

    def state(self):
        """The explorer's state as plain data: the seven control points of the two cubic
        pieces (P_0 ... P_3, then Q_1 ... Q_3 after the shared P_3 = Q_0) and the join's
        class as shown."""
        return {"explorer": "join", "points": self.points.tolist(), "join": self.label}


def join_explorer(points=None, backend=None):
    """Explore a join: C0, G1, C1 or C2, from the control points next to the joint.

    Parameters
    ----------
    points : array_like, shape (7, 2), optional
        P_0 ... P_3 and Q_1 ... Q_3 (default :data:`JOIN_POINTS`, a C0 join).
    backend : str, optional
        ``"ipympl"``, ``"inline"`` or ``"static"``.

    Returns
    -------
    JoinExplorer
        Put P_2, P_3 and Q_1 on one line for G1; make the legs P_2 P_3 and P_3 Q_1 equal
        for C1; then move Q_2 to Q_2 = P_1 - 4 P_2 + 4 P_3 for C2.
    """
    return JoinExplorer(points, backend=backend)


# --------------------------------------------------------------------------- combs

#: The curve kinds of the comb explorer, by the name its dropdown shows.
COMB_KINDS = ("natural spline", "Catmull-Rom", "Bézier", "cubic B-spline")


def comb_curve(kind, points):
    """The curve of one of :data:`COMB_KINDS` on ``points``."""
    if kind == "natural spline":
        from course.natural import NaturalSpline

        return NaturalSpline(points)
    if kind == "Catmull-Rom":
        from course.hermite import catmull_rom

        return catmull_rom(points)
    if kind == "Bézier":
        from course.bezier import BezierCurve

        return BezierCurve(points)
    if kind == "cubic B-spline":
        from course.bspline import BSplineCurve

        return BSplineCurve(points, order=min(4, len(points)))
    raise ValueError(f"kind must be one of {COMB_KINDS}; got {kind!r}")


class CurvatureCombExplorer(_CurveExplorer):
    """The curvature comb of a curve of any kind through (or near) points you move.

    Attributes
    ----------
    curve : course.curve.Curve
    kind : ipywidgets.Dropdown
        One of :data:`COMB_KINDS`.
    length : ipywidgets.FloatLogSlider
        The comb's tooth length per unit of curvature.
    joins : list of course.geometry.Continuity
        The class of every interior join (empty for a Bézier curve).
    artists : namespace
        ``curve`` (CurveArtists), ``comb`` (CombArtists), ``title``.
    """

    title = "Beyond the chapter: curvature combs (a tooth κ long along the normal)"

    def __init__(self, points=None, kind="Catmull-Rom", backend=None):
        import ipywidgets as widgets

        from course.plotting import plot_curve

        super().__init__(figsize=(8.0, 4.8), backend=backend)
        self.points = _editable(points, EXAMPLE_POINTS, min_points=3)
        if self.points.shape[1] != 2:
            raise ValueError("points must be plane points, shape (n+1, 2), for the comb "
                             f"explorer; got shape {self.points.shape}")
        self.kind = widgets.Dropdown(options=COMB_KINDS, value=kind, description="curve")
        self.ax = self.figure.add_subplot(111)
        self.curve = comb_curve(kind, self.points)
        self.artists.curve = plot_curve(self.curve, ax=self.ax, legend=False, tangents=False)
        self.artists.comb = plot_curvature_comb(self.curve, ax=self.ax)
        self.length = widgets.FloatLogSlider(value=self.artists.comb.scale, base=10,
                                             min=np.log10(self.artists.comb.scale) - 2,
                                             max=np.log10(self.artists.comb.scale) + 2,
                                             description="tooth length", readout_format=".2g")
        self.artists.title = self.ax.set_title("")
        self._observe(self.kind, lambda change: self._rebuild())
        self._observe(self.length, lambda change: self._rebuild())
        self.controls = self._point_controls() + [self.kind, self.length]
        self._selection = _Selection(self, [self.ax])
        self._fix_limits(self.ax)
        self._update_title()
        self._finish()

    def _update_title(self):
        from course.continuity import join_continuity
        from course.curve import PiecewiseCurve

        self.joins = join_continuity(self.curve) if isinstance(self.curve, PiecewiseCurve) \
            else []
        classes = sorted({join_class(c) for c in self.joins})
        where = f"joins: {', '.join(classes)}" if classes else "one piece"
        self.artists.title.set_text(f"{self.kind.value} ({where})")

    def _points_changed(self, i):
        self.curve = comb_curve(self.kind.value, self.points)
        self.artists.curve.update(self.curve)
        self.artists.comb.scale = self.length.value
        self.artists.comb.update(self.curve)
        self._update_title()

    def _rebuild(self):
        self._points_changed(self.index.value)
        self.redraw()


def curvature_comb_explorer(points=None, kind="Catmull-Rom", backend=None):
    """Explore curvature combs: where the comb breaks, the curvature jumps.

    Parameters
    ----------
    points : array_like, shape (n+1, 2), optional
        Default: the course's six-point wave.
    kind : str
        One of :data:`COMB_KINDS`.
    backend : str, optional

    Returns
    -------
    CurvatureCombExplorer
        Switch ``kind`` between "Catmull-Rom" (C1: the comb breaks at the points) and
        "natural spline" or "cubic B-spline" (C2: it does not).
    """
    return CurvatureCombExplorer(points, kind=kind, backend=backend)


# --------------------------------------------------------------------------- frames


class FrameExplorer(Explorer):
    """Frenet against rotation-minimising frames along a 3-D curve.

    Attributes
    ----------
    curve : course.curve.Curve
        The 3-D curve (default a cubic B-spline on :data:`FRAME_POINTS`).
    position : ipywidgets.FloatSlider
        Where along the domain the two frames are drawn.
    samples : numpy.ndarray
        The parameters of the tubes and of the rotation-minimising frames.
    frames : dict
        ``{"frenet": (T, N, B), "rmf": (T, U, V)}`` at :attr:`samples`.
    angle : float
        The angle in degrees between N and U at the slider's position (NaN where N is
        undefined).
    artists : namespace
        ``frenet`` and ``rmf``: three Line3D arrows each; ``tubes``.
    """

    title = "Beyond the chapter: Frenet (left) and rotation-minimising (right) frames"

    def __init__(self, curve=None, samples=160, backend=None):
        import ipywidgets as widgets

        from course.geometry import frenet_frame, rotation_minimizing_frames
        from course.plotting import plot_curve

        super().__init__(figsize=(10.0, 4.6), backend=backend)
        if curve is None:
            from course.bspline import BSplineCurve

            curve = BSplineCurve(np.array(FRAME_POINTS), order=4)
        if getattr(curve, "dim", None) != 3:
            raise ValueError("curve must be a 3-D course curve (frames turn in space)")
        self.curve = curve
        lo, hi = curve.domain
        self.samples = np.linspace(lo, hi, samples)
        T, U, V = rotation_minimizing_frames(curve, self.samples)
        self.frames = {"rmf": (T, U, V), "frenet": self._frenet_or_nan(frenet_frame)}
        self.axes = [self.figure.add_subplot(1, 2, k + 1, projection="3d") for k in range(2)]
        size = np.ptp(curve(self.samples), axis=0).max()
        self._arrow = 0.18 * size
        points = curve(self.samples)
        self.artists.tubes = []
        for ax, key, title in zip(self.axes, ("frenet", "rmf"), ("Frenet T, N, B",
                                                                 "rotation-minimising T, U, V")):
            plot_curve(curve, ax=ax, legend=False, control_graph=False, control_points=False)
            _, first, second = self.frames[key]
            keep = np.all(np.isfinite(first), axis=1)
            self.artists.tubes.append(plot_tube(points[keep], first[keep], second[keep], ax=ax,
                                                radius=0.03 * size))
            equal_3d(ax, points)
            ax.view_init(elev=35, azim=-75)
            ax.set_title(title)
        self.artists.frenet = self._arrows(self.axes[0])
        self.artists.rmf = self._arrows(self.axes[1])
        self.position = widgets.FloatSlider(value=lo, min=lo, max=hi, step=(hi - lo) / 400,
                                            description="λ", readout_format=".3f")
        self._observe(self.position, lambda change: self._move(change["new"]))
        self.controls = [self.position]
        self._move(lo, redraw=False)
        self._finish()

    def _frenet_or_nan(self, frenet_frame):
        """Frenet frames at the samples; rows where N is undefined (κ = 0) are NaN."""
        out = [np.full((len(self.samples), 3), np.nan) for _ in range(3)]
        for j, lam in enumerate(self.samples):
            try:
                frame = frenet_frame(self.curve, lam)
            except ValueError:
                continue
            for k in range(3):
                out[k][j] = frame[k][0]
        return tuple(out)

    def _arrows(self, ax):
        from course.plotting import style

        colors = [style(role)["color"] for role in ("curve", "control_points", "construction")]
        return [ax.plot([0, 0], [0, 0], [0, 0], color=c, linewidth=2.5)[0] for c in colors]

    def _frame_at(self, key, lam):
        j = int(np.clip(np.searchsorted(self.samples, lam), 0, len(self.samples) - 1))
        return j, [vectors[j] for vectors in self.frames[key]]

    def _move(self, lam, redraw=True):
        origin = self.curve(float(lam))
        for key, lines in (("frenet", self.artists.frenet), ("rmf", self.artists.rmf)):
            _, vectors = self._frame_at(key, lam)
            for line, vector in zip(lines, vectors):
                tip = origin + self._arrow * np.nan_to_num(vector)
                line.set_data_3d(*np.stack([origin, tip]).T)
        _, (_, normal, _) = self._frame_at("frenet", lam)
        _, (_, u, _) = self._frame_at("rmf", lam)
        self.angle = float(np.degrees(np.arccos(np.clip(normal @ u, -1, 1)))) \
            if np.all(np.isfinite(normal)) else float("nan")
        if np.isfinite(self.angle):
            self._ok()
        else:
            self._fail(ValueError("the Frenet frame is undefined here: κ = 0"))
        if redraw:
            self.redraw()


def frame_explorer(curve=None, samples=160, backend=None):
    """Explore frames along a 3-D curve: the Frenet normal flips at an inflection.

    Parameters
    ----------
    curve : course.curve.Curve, optional
        A 3-D curve; default a cubic B-spline with an inflection.
    samples : int
        Samples for the tubes and the rotation-minimising frames.
    backend : str, optional

    Returns
    -------
    FrameExplorer
        Move ``position`` through the middle of the curve: the left frame turns over,
        the right one does not.
    """
    return FrameExplorer(curve, samples=samples, backend=backend)
