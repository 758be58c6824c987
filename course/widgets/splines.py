"""Explorers of the interpolating curves (7.2.1, 7.3.1, 7.3.2): every point is on the curve.

Each function returns an explorer object whose widgets and figure are attributes, so a
notebook cell (or a test) can write ``explorer.x.value = 2`` and then read what the figure
shows. Control points are moved with the point selector ``index`` and the sliders ``x``,
``y`` (and ``z`` for 3-D points), from the mouse or the keyboard. (The explorers that drag
points with the mouse are drawn by the browser: :mod:`course.widgets.browser`.)
"""

import numpy as np

from course._validation import as_points
from course.examples import EXAMPLE_POINTS
from course.widgets._curve_common import (
    _axes,
    _CurveExplorer,
    _editable,
    _Selection,
)

__all__ = [
    "HermiteExplorer", "InterpolatingVsApproximating", "NaturalSplineExplorer",
    "hermite_explorer", "interpolating_vs_approximating", "natural_spline_explorer",
]


# --------------------------------------------------------------------------- 7.2.1


class InterpolatingVsApproximating(_CurveExplorer):
    """The same control points through a natural spline and as a Bézier curve.

    Attributes
    ----------
    natural : NaturalSpline
        The interpolating curve (7.3.1): it passes through every point.
    bezier : BezierCurve
        The approximating curve (7.4): it passes through P_0 and P_n only.
    curve : dict
        ``{"natural": ..., "bezier": ...}``, the two models.
    axes : list of Axes
        Left: the natural spline; right: the Bézier curve.
    artists : namespace
        ``natural`` and ``bezier``: the :class:`~course.plotting.CurveArtists` of each.
    index, x, y, z : widgets
        The selected point and its coordinates (see :class:`PointsExplorer`).
    """

    title = "Interpolating (7.3.1) and approximating (7.4) curves through the same points"

    def __init__(self, points=None, samples=1000, backend=None):
        from course.bezier import BezierCurve
        from course.natural import NaturalSpline
        from course.plotting import plot_curve

        super().__init__(figsize=(11.0, 4.2), backend=backend)
        self.points = _editable(points, EXAMPLE_POINTS)
        dim = self.points.shape[1]
        self.axes = [_axes(self.figure, dim, 121), _axes(self.figure, dim, 122)]
        self.natural, self.bezier = NaturalSpline(self.points), BezierCurve(self.points)
        self.artists.natural = plot_curve(self.natural, ax=self.axes[0], samples=samples,
                                          legend=False)
        self.artists.bezier = plot_curve(self.bezier, ax=self.axes[1], samples=samples)
        self.axes[0].set_title("natural spline: through every $P_i$", fontsize=12)
        self.axes[1].set_title("Bézier curve: only through $P_0$ and $P_n$", fontsize=12)
        self.controls = self._point_controls()
        self._selection = _Selection(self, self.axes)
        for ax in self.axes:
            self._fix_limits(ax)
        self._finish()

    @property
    def curve(self):
        return {"natural": self.natural, "bezier": self.bezier}

    def _points_changed(self, i):
        from course.bezier import BezierCurve
        from course.natural import NaturalSpline

        natural, bezier = NaturalSpline(self.points), BezierCurve(self.points)
        self.natural, self.bezier = natural, bezier
        self.artists.natural.update(natural)
        self.artists.bezier.update(bezier)


def interpolating_vs_approximating(points=None, samples=1000, backend=None):
    """Explore 7.2.1: one set of points, an interpolating and an approximating curve.

    Parameters
    ----------
    points : array_like, shape (n+1, dim), optional
        The points (default: the course's six-point wave); dim 2 or 3.
    samples : int
        Samples per curve.
    backend : str, optional
        ``"ipympl"``, ``"inline"`` or ``"static"``; default from ``matplotlib.get_backend()``.

    Returns
    -------
    InterpolatingVsApproximating
        Move a point (``explorer.x.value = ...``): the natural spline still
        passes through it, the Bézier curve only leans towards it.
    """
    return InterpolatingVsApproximating(points, samples=samples, backend=backend)


# --------------------------------------------------------------------------- 7.3.1


class NaturalSplineExplorer(_CurveExplorer):
    """A natural spline whose every segment moves when one point moves (7.3.1).

    Attributes
    ----------
    curve : NaturalSpline
    parametrization : ipywidgets.Dropdown
        ``"uniform"`` (the chapter's), ``"chord"`` or ``"centripetal"``.
    artists : namespace
        ``curve`` (CurveArtists) and ``previous`` (a faint line: the curve before the last
        change, so the student sees that all of it moved).
    """

    title = "7.3.1 Natural spline: move one point and the whole curve moves (no local control)"

    def __init__(self, points=None, samples=1000, parametrization="uniform", backend=None):
        import ipywidgets as widgets

        from course.natural import NaturalSpline
        from course.plotting import plot_curve, style

        super().__init__(figsize=(7.4, 4.8), backend=backend)
        self.points = _editable(points, EXAMPLE_POINTS)
        dim = self.points.shape[1]
        self.ax = _axes(self.figure, dim)
        self.curve = NaturalSpline(self.points, parametrization)
        first = self.curve(np.linspace(*self.curve.domain, samples))
        ghost = style("faded_curve", linewidth=1.6, linestyle=(0, (2, 2)),
                      label="before the last move")
        self.artists.previous = self.ax.plot(*first.T, **ghost)[0]
        self.artists.curve = plot_curve(self.curve, ax=self.ax, samples=samples)
        self.parametrization = widgets.Dropdown(options=["uniform", "chord", "centripetal"],
                                                value=self.curve.parametrization,
                                                description="knots u_i")
        self._observe(self.parametrization, lambda change: self._rebuild())
        self.controls = self._point_controls() + [self.parametrization]
        self._selection = _Selection(self, [self.ax])
        self._fix_limits(self.ax)
        self._finish()

    def _points_changed(self, i):
        from course.natural import NaturalSpline
        from course.plotting import line_points, set_line_points

        curve = NaturalSpline(self.points, self.parametrization.value)
        set_line_points(self.artists.previous, line_points(self.artists.curve.curve))
        self.curve = curve
        self.artists.curve.update(curve)

    def _rebuild(self):
        self._points_changed(self.index.value)
        self.redraw()

    def state(self):
        """The explorer's state as plain data: the points and the parametrization."""
        return {"explorer": "natural", "points": self.points.tolist(),
                "parametrization": self.parametrization.value}


def natural_spline_explorer(points=None, samples=1000, parametrization="uniform", backend=None):
    """Explore 7.3.1: the natural spline has no local control.

    Parameters
    ----------
    points : array_like, shape (n+1, dim), optional
        Default: the course's six-point wave. dim 2 or 3 (3-D: edit with the sliders).
    samples : int
    parametrization : {"uniform", "chord", "centripetal"}
    backend : str, optional

    Returns
    -------
    NaturalSplineExplorer
        Move one point and compare with ``artists.previous``: every segment changed,
        because every second derivative M_i depends on every point.
    """
    return NaturalSplineExplorer(points, samples=samples, parametrization=parametrization,
                                 backend=backend)


# --------------------------------------------------------------------------- 7.3.2


def _direction(vector):
    """(azimuth, elevation) in degrees and the length of a 2-D or 3-D vector."""
    length = float(np.linalg.norm(vector))
    azimuth = float(np.degrees(np.arctan2(vector[1], vector[0])))
    elevation = 0.0
    if len(vector) == 3:
        elevation = float(np.degrees(np.arctan2(vector[2], np.hypot(vector[0], vector[1]))))
    return azimuth, elevation, length


def _vector(azimuth, elevation, length, dim):
    a, e = np.radians(azimuth), np.radians(elevation)
    if dim == 2:
        return length * np.array([np.cos(a), np.sin(a)])
    return length * np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


class HermiteExplorer(_CurveExplorer):
    """A Hermite spline (7.3.2): tangent direction and length at each point, the blending
    functions of eq. 7.10 underneath.

    Attributes
    ----------
    curve : HermiteSpline
    tangents : numpy.ndarray, shape (n+1, dim)
        DP_0 ... DP_n as the explorer holds them.
    angle, elevation, length : ipywidgets.FloatSlider
        Direction (degrees; ``elevation`` only in 3-D, else None) and length of DP_i for
        the selected point.
    catmull_rom : ipywidgets.Checkbox
        Take the tangents from the neighbours (Catmull-Rom, :func:`cardinal_tangents`).
    u : ipywidgets.FloatSlider
        A parameter u in [0, n]: the point P(u) on the curve, and on the basis axes the
        local λ = u - k of its segment with the four blending values.
    readout : ipywidgets.HTML
        P(u) written as the blend of eq. 7.10.
    artists : namespace
        ``curve`` (CurveArtists, with the tangent arrows), ``basis`` (BasisArtists),
        ``point`` (P(u)), ``guide`` (the λ line), ``values`` (the four blending values).
    """

    title = "7.3.2 Hermite spline: a point and a tangent DP_k at every P_k (eq. 7.10)"

    def __init__(self, points=None, tangents=None, samples=1000, catmull_rom=True, u=0.5,
                 backend=None):
        import ipywidgets as widgets

        from course.hermite import HermiteSpline, cardinal_tangents
        from course.plotting import plot_basis, plot_curve, style

        super().__init__(figsize=(7.6, 7.2), backend=backend)
        self.points = _editable(points, EXAMPLE_POINTS)
        dim = self.points.shape[1]
        if tangents is None:
            self.tangents = cardinal_tangents(self.points)
        else:
            self.tangents = as_points(tangents, "tangents").copy()
            catmull_rom = False
        grid = self.figure.add_gridspec(2, 1, height_ratios=(2.2, 1.0))
        self.ax = _axes(self.figure, dim, grid[0])
        self.basis_ax = self.figure.add_subplot(grid[1])
        self.curve = HermiteSpline(self.points, self.tangents)
        self.artists.curve = plot_curve(self.curve, ax=self.ax, samples=samples, tangents=True)
        self.artists.basis = plot_basis("hermite", ax=self.basis_ax)
        self.basis_ax.set_title("blending functions of one segment, at λ = u − k", fontsize=12)
        marker = style("point", label=None)
        self.artists.point = self.ax.plot(*[[v] for v in self.curve(u)], **marker)[0]
        self.artists.guide = self.basis_ax.axvline(0.0, **style("cursor"))
        self.artists.values = self.basis_ax.plot([0.0] * 4, [0.0] * 4,
                                                 **style("point", markersize=8, label=None))[0]

        n = len(self.points) - 1
        self.catmull_rom = widgets.Checkbox(value=bool(catmull_rom),
                                            description="Catmull–Rom tangents")
        self.angle = widgets.FloatSlider(min=-180.0, max=180.0, step=1.0,
                                         description="angle of DP_i (°)")
        self.elevation = (widgets.FloatSlider(min=-90.0, max=90.0, step=1.0,
                                              description="elevation (°)") if dim == 3 else None)
        scale = float(np.linalg.norm(np.ptp(self.points, axis=0))) or 1.0
        self.length = widgets.FloatSlider(min=0.0, max=2.0 * scale, step=scale / 200,
                                          description="|DP_i|", readout_format=".3g")
        self.u = widgets.FloatSlider(value=float(u), min=0.0, max=float(n), step=n / 400,
                                     description="u", readout_format=".3f")
        self.readout = widgets.HTML()
        for slider in self._tangent_sliders():
            self._observe(slider, lambda change: self._on_tangent_slider())
        self._observe(self.catmull_rom, lambda change: self._on_catmull_rom(change["new"]))
        self._observe(self.u, lambda change: (self._show_u(), self.redraw()))
        self.controls = self._point_controls() + [self.catmull_rom] + \
            self._tangent_sliders() + [self.u, self.readout]
        self._selection = _Selection(self, [self.ax])
        self._sync_sliders()
        self._show_u()
        self._fix_limits(self.ax)
        self._finish()

    def _tangent_sliders(self):
        return [s for s in (self.angle, self.elevation, self.length) if s is not None]

    # the model

    def _rebuild(self):
        from course.hermite import HermiteSpline, cardinal_tangents

        if self.catmull_rom.value:
            self.tangents = cardinal_tangents(self.points)
        self.curve = HermiteSpline(self.points, self.tangents)
        self.artists.curve.update(self.curve)
        self._show_u()

    def _points_changed(self, i):
        self._rebuild()

    def set_tangent(self, i, vector, redraw=True):
        """Set DP_i (this switches Catmull-Rom off: the tangent is now the student's)."""
        if self.catmull_rom.value:
            with self.muted():
                self.catmull_rom.value = False
            self._enable_tangent_sliders(True)
        old = self.tangents.copy()
        self.tangents[i] = np.asarray(vector, dtype=float)
        try:
            self._rebuild()
        except Exception:
            self.tangents = old
            raise
        if i == self.index.value:
            self._sync_sliders()
        if redraw:
            self.redraw()

    # the widgets

    def _sync_sliders(self):
        super()._sync_sliders()
        if getattr(self, "length", None) is None:
            return
        azimuth, elevation, length = _direction(self.tangents[self.index.value])
        with self.muted():
            self.angle.value = azimuth
            if self.elevation is not None:
                self.elevation.value = elevation
            if length > self.length.max:
                self.length.max = length
            self.length.value = length
        self._enable_tangent_sliders(not self.catmull_rom.value)

    def _enable_tangent_sliders(self, enabled):
        for slider in self._tangent_sliders():
            slider.disabled = not enabled

    def _on_tangent_slider(self):
        elevation = self.elevation.value if self.elevation is not None else 0.0
        vector = _vector(self.angle.value, elevation, self.length.value, self.points.shape[1])
        self.set_tangent(self.index.value, vector)

    def _on_catmull_rom(self, on):
        self._rebuild()
        self._sync_sliders()
        self.redraw()

    def _show_u(self):
        from course.plotting import set_line_points

        n = len(self.points) - 1
        u = float(self.u.value)
        k = min(int(np.floor(u)), n - 1)
        lam = u - k
        values = self.curve.basis(lam)
        set_line_points(self.artists.point, self.curve(u)[None, :])
        self.artists.guide.set_xdata([lam, lam])
        self.artists.values.set_data(np.full(4, lam), values)
        names = [f"P<sub>{k}</sub>", f"P<sub>{k + 1}</sub>", f"DP<sub>{k}</sub>",
                 f"DP<sub>{k + 1}</sub>"]
        terms = " + ".join(f"{v:.3f}·{name}" for v, name in zip(values, names))
        self.readout.value = (f"segment k = {k}, λ = u − k = {lam:.3f}: "
                              f"P(u) = {terms}")

    # the view holds the points and the tips of the tangent arrows

    def _handles(self):
        scale = self.artists.curve.tangent_scale
        return np.vstack([self.points, self.points + scale * self.tangents])

    def state(self):
        """The explorer's state as plain data: the points P_k and the tangents DP_k."""
        return {"explorer": "hermite", "points": self.points.tolist(),
                "tangents": self.tangents.tolist()}


def hermite_explorer(points=None, tangents=None, samples=1000, catmull_rom=True, backend=None):
    """Explore 7.3.2: a Hermite spline, its tangents DP_k and its blending functions.

    Parameters
    ----------
    points : array_like, shape (n+1, dim), optional
    tangents : array_like, shape (n+1, dim), optional
        Default: Catmull-Rom tangents (and the Catmull-Rom toggle on).
    samples : int
    catmull_rom : bool
        Start with the tangents taken from the neighbours.
    backend : str, optional

    Returns
    -------
    HermiteExplorer
        Change ``angle``/``length`` and only the two segments
        that meet at P_i move: each segment depends on its own two points and tangents.
    """
    return HermiteExplorer(points, tangents, samples=samples, catmull_rom=catmull_rom,
                           backend=backend)
