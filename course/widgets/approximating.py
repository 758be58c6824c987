"""Explorers of the approximating curves (7.4, 7.5) and of their blending functions.

Each function returns an explorer object whose widgets and figure are attributes, so a
notebook cell (or a test) can write ``explorer.order.value = 3`` and then read what the
figure shows. Control points are moved with the point selector ``index`` and the sliders
``x``, ``y`` (and ``z`` for 3-D points), from the mouse or the keyboard. (The explorers that
drag points with the mouse are drawn by the browser: :mod:`course.widgets.browser`.)
"""

import numpy as np

from course.examples import EXAMPLE_POINTS, EXAMPLE_POINTS_BSPLINE
from course.widgets._base import Explorer
from course.widgets._curve_common import (
    _axes,
    _CurveExplorer,
    _editable,
    _Selection,
)

__all__ = [
    "BSplineExplorer", "BasisExplorer", "BezierExplorer", "basis_explorer", "bezier_explorer",
    "bspline_explorer", "parse_knots",
]


# --------------------------------------------------------------------------- 7.4


class BezierExplorer(_CurveExplorer):
    """A Bézier curve (7.4): de Casteljau's construction at λ, the convex hull, the degree.

    Attributes
    ----------
    curve : BezierCurve
    lam : ipywidgets.FloatSlider
        λ in [0, 1]: where the construction is drawn.
    hull : ipywidgets.Checkbox
        Show the convex hull of the control points (7.4.2 d).
    add, remove : ipywidgets.Button
        Add a point after P_n / remove the selected P_i: the degree follows (7.4.2 a).
    degree : ipywidgets.HTML
        "degree n = ...".
    artists : namespace
        ``casteljau`` (DeCasteljauArtists: ``levels``, ``point``, ``curve``, ``traced``),
        ``hull`` (HullArtists).
    """

    title = "7.4 Bézier curve: de Casteljau's construction, the convex hull, the degree"

    def __init__(self, points=None, lam=0.5, samples=1000, hull=True, backend=None):
        import ipywidgets as widgets

        from course.bezier import BezierCurve
        from course.plotting import plot_convex_hull, plot_de_casteljau

        super().__init__(figsize=(7.6, 5.0), backend=backend)
        self.points = _editable(points, EXAMPLE_POINTS[:5])
        dim = self.points.shape[1]
        self.ax = _axes(self.figure, dim)
        self.curve = BezierCurve(self.points)
        self.artists.hull = plot_convex_hull(self.points, ax=self.ax, label="convex hull")
        self.artists.hull.patch.set_visible(bool(hull))
        self.artists.casteljau = plot_de_casteljau(self.curve, lam, ax=self.ax, samples=samples)
        self.lam = widgets.FloatSlider(value=float(lam), min=0.0, max=1.0, step=0.005,
                                       description="λ", readout_format=".3f")
        self.hull = widgets.Checkbox(value=bool(hull), description="convex hull (7.4.2 d)")
        self.add = widgets.Button(description="add a point")
        self.remove = widgets.Button(description="remove P_i")
        self.degree = widgets.HTML()
        self._observe(self.lam, lambda change: self._rebuild())
        self._observe(self.hull, lambda change: self._on_hull(change["new"]))
        self.add.on_click(lambda button: self._run(self.add_point))
        self.remove.on_click(lambda button: self._run(self.remove_point))
        self.controls = self._point_controls() + [
            self.lam, self.hull, widgets.HBox([self.add, self.remove, self.degree])]
        self._selection = _Selection(self, [self.ax])
        self._show_degree()
        self._fix_limits(self.ax)
        self._finish()

    def _points_changed(self, i):
        from course.bezier import BezierCurve

        curve = BezierCurve(self.points)
        self.curve = curve
        self.artists.casteljau.update(curve, self.lam.value)
        if self.hull.value:
            self.artists.hull.update(self.points)

    def _rebuild(self):
        self._points_changed(self.index.value)
        self.redraw()

    def _on_hull(self, on):
        if on:
            self.artists.hull.update(self.points)
        self.artists.hull.patch.set_visible(bool(on))
        self.redraw()

    def _show_degree(self):
        n = len(self.points) - 1
        self.degree.value = f"degree n = {n} ({n + 1} control points)"
        self.ax.set_title(f"degree n = {n}: one less than the {n + 1} control points "
                          "(7.4.2 a)", fontsize=12)

    def _set_points(self, points, select):
        from course.bezier import BezierCurve

        BezierCurve(points)  # refuse before anything changes (e.g. beyond MAX_DEGREE)
        self.points = points
        with self.muted():
            self.index.max = len(points) - 1
            self.index.value = min(select, len(points) - 1)
        self._points_changed(self.index.value)
        self._sync_sliders()
        self._show_degree()
        self.redraw()

    def add_point(self, coordinates=None):
        """Append a control point P_{n+1} (default: continuing the last leg); degree + 1."""
        last, before = self.points[-1], self.points[-2] if len(self.points) > 1 else self.points[-1]
        if coordinates is None:
            coordinates = np.clip(last + 0.6 * (last - before), *self._range)
            if np.allclose(coordinates, last):
                coordinates = last + 0.1 * (self._range[1] - self._range[0])
        point = np.asarray(coordinates, dtype=float).reshape(1, -1)
        if point.shape[1] != self.points.shape[1]:
            raise ValueError(f"coordinates must have {self.points.shape[1]} values, one per "
                             f"coordinate of the control points; got {point.shape[1]}")
        self._set_points(np.vstack([self.points, point]), len(self.points))

    def remove_point(self, i=None):
        """Remove P_i (default: the selected point); degree - 1, at least degree 1."""
        i = self.index.value if i is None else int(i)
        if len(self.points) <= 2:
            raise ValueError("a Bézier curve needs at least 2 control points here (degree "
                             "n >= 1, so that it joins P_0 to P_n); add one before removing")
        if not 0 <= i < len(self.points):
            raise ValueError(f"i must be the index of a control point, 0 <= i <= "
                             f"{len(self.points) - 1}; got {i}")
        self._set_points(np.delete(self.points, i, axis=0), i)

    def state(self):
        """The explorer's state as plain data: the control points and the marked λ."""
        return {"explorer": "bezier", "points": self.points.tolist(),
                "lam": float(self.lam.value)}


def bezier_explorer(points=None, lam=0.5, samples=1000, hull=True, backend=None):
    """Explore 7.4: the de Casteljau construction at λ, the convex hull and the degree.

    Parameters
    ----------
    points : array_like, shape (n+1, dim), optional
        Default: five points of the course's wave (degree 4).
    lam : float
        The starting λ of the construction.
    samples : int
    hull : bool
        Show the convex hull.
    backend : str, optional

    Returns
    -------
    BezierExplorer
        ``explorer.lam.value = 0.3`` draws the construction at λ = 0.3;
        ``explorer.add_point()`` / ``remove_point()`` (or the buttons) change the degree.
    """
    return BezierExplorer(points, lam=lam, samples=samples, hull=hull, backend=backend)


# --------------------------------------------------------------------------- 7.5


def parse_knots(text):
    """Read a knot vector typed by a student: numbers separated by commas or spaces.

    Raises
    ------
    ValueError
        If an entry is not a number (the order is checked by the B-spline itself).
    """
    entries = [entry for entry in str(text).replace(",", " ").replace(";", " ").split()]
    values = []
    for entry in entries:
        try:
            values.append(float(entry))
        except ValueError:
            raise ValueError(f"knots must be numbers separated by commas (λ_0, λ_1, ...); "
                             f"{entry!r} is not a number") from None
    if not values:
        raise ValueError("knots must list n+1+d numbers λ_0 <= λ_1 <= ...; got nothing")
    return np.array(values)


def _format_knots(knots):
    return ", ".join(f"{k:g}" for k in knots)


class BSplineExplorer(_CurveExplorer):
    """A B-spline curve (7.5): order d, knot vector, local control, the basis below.

    Attributes
    ----------
    curve : BSplineCurve
    order : ipywidgets.IntSlider
        d = degree + 1, 2 <= d <= n+1.
    kind : ipywidgets.Dropdown
        ``"open-uniform"``, ``"uniform"`` or ``"edited"`` (then ``knots`` is read).
    knots : ipywidgets.Text
        The knot vector λ_0, ..., λ_{n+d} (editable when ``kind`` is "edited"; it is read
        when the student presses Enter or leaves the box).
    artists : namespace
        ``curve`` (CurveArtists), ``highlight`` (HighlightArtists: the spans moved by the
        selected P_i, exactly ``curve.segments_affected_by(i)``), ``basis`` (BasisArtists,
        the selected B_{i,d} shaded).
    """

    title = "7.5 B-spline: order d, knots, and local control (7.5.2 d)"
    KINDS = ("open-uniform", "uniform", "edited")

    def __init__(self, points=None, order=4, knots="open-uniform", samples=1000, backend=None):
        import ipywidgets as widgets

        from course.bspline import BSplineCurve
        from course.plotting import plot_basis, plot_curve, plot_highlight

        super().__init__(figsize=(8.0, 7.0), backend=backend)
        self.points = _editable(points, EXAMPLE_POINTS_BSPLINE)
        dim = self.points.shape[1]
        grid = self.figure.add_gridspec(2, 1, height_ratios=(1.7, 1.0))
        self.ax = _axes(self.figure, dim, grid[0])
        self.basis_ax = self.figure.add_subplot(grid[1])
        self.curve = BSplineCurve(self.points, order=order, knots=knots)
        self.artists.curve = plot_curve(self.curve, ax=self.ax, samples=samples)
        self.artists.highlight = plot_highlight(self.curve, self.curve.segments_affected_by(0),
                                                ax=self.ax, label="spans moved by $P_i$")
        self.artists.basis = plot_basis(self.curve, ax=self.basis_ax, highlight=0)
        kind = knots if isinstance(knots, str) else "edited"
        self.order = widgets.IntSlider(value=self.curve.order, min=2, max=len(self.points),
                                       description="order d")
        self.kind = widgets.Dropdown(options=list(self.KINDS), value=kind, description="knots")
        self.knots = widgets.Text(value=_format_knots(self.curve.knots),
                                  continuous_update=False, disabled=kind != "edited",
                                  description="λ_i", layout=widgets.Layout(width="95%"))
        self._observe(self.order, lambda change: self._rebuild())
        self._observe(self.kind, lambda change: self._on_kind(change["new"]))
        self._observe(self.knots, lambda change: self._rebuild())
        self.controls = self._point_controls() + [self.order, self.kind, self.knots]
        self._selection = _Selection(self, [self.ax])
        self._fix_limits(self.ax)
        self._finish()

    def _knot_spec(self):
        if self.kind.value == "edited":
            return parse_knots(self.knots.value)
        return self.kind.value

    def _model(self):
        from course.bspline import BSplineCurve

        return BSplineCurve(self.points, order=self.order.value, knots=self._knot_spec())

    def _points_changed(self, i):
        curve = self._model()
        self.curve = curve
        self.artists.curve.update(curve)
        self._highlight(curve)

    def _highlight(self, curve):
        """Show the spans P_i moves (property d of 7.5.2)."""
        self.artists.highlight.update(curve, curve.segments_affected_by(self.index.value))

    def _selected(self, i):
        self._highlight(self.curve)
        self.artists.basis.update(self.curve, highlight=i)

    def _rebuild(self):
        curve = self._model()
        self.curve = curve
        self.artists.curve.update(curve)
        self._highlight(curve)
        self.artists.basis.update(curve, highlight=self.index.value)
        if self.kind.value != "edited":
            with self.muted():
                self.knots.value = _format_knots(curve.knots)
        self.redraw()

    def _on_kind(self, kind):
        self.knots.disabled = kind != "edited"
        self._rebuild()

    def state(self):
        """The explorer's state as plain data: control points, order and knot vector."""
        return {"explorer": "bspline", "points": self.points.tolist(),
                "order": int(self.curve.order),
                "knots": [float(k) for k in self.curve.knots]}


def bspline_explorer(points=None, order=4, knots="open-uniform", samples=1000, backend=None):
    """Explore 7.5: order, knot vector and local control of a B-spline curve.

    Parameters
    ----------
    points : array_like, shape (n+1, dim), optional
        Default: eight points (the course's wave, extended).
    order : int
        d = degree + 1.
    knots : {"open-uniform", "uniform"} or sequence of float
    samples : int
    backend : str, optional

    Returns
    -------
    BSplineExplorer
        ``explorer.order.value = 3``; ``explorer.kind.value = "edited"`` and then
        ``explorer.knots.value = "0, 0, 0, 1, 1, 2, 3, 4, 4, 4"``. A knot vector the
        chapter refuses (decreasing, wrong count) is reported in ``explorer.status``.
    """
    return BSplineExplorer(points, order=order, knots=knots, samples=samples, backend=backend)


# --------------------------------------------------------------------------- bases


def _dummy_points(count):
    """Points on a line: a basis does not depend on the control points."""
    return np.column_stack([np.arange(count, dtype=float), np.zeros(count)])


class BasisExplorer(Explorer):
    """Bernstein (eq. 7.12) and B-spline (eq. 7.17) blending functions, partition of unity.

    Attributes
    ----------
    bezier : BezierCurve
        Carries the Bernstein basis BZ_{i,n} of the chosen degree.
    bspline : BSplineCurve
        Carries the basis B_{i,d} for ``n_control`` functions of order ``order``.
    degree, n_control, order : ipywidgets.IntSlider
    kind : ipywidgets.Dropdown
        The B-spline's knots: ``"open-uniform"`` or ``"uniform"``.
    lam : ipywidgets.FloatSlider
        A position as a share of each domain (λ itself for Bernstein; λ_{d-1} + share ×
        width for the B-spline); the guides and ``readout`` show the sums there.
    readout : ipywidgets.HTML
        Σ_i BZ_{i,n}(λ) and Σ_i B_{i,d}(λ): both 1.
    artists : namespace
        ``bernstein`` and ``bspline`` (BasisArtists), ``guides`` (two vertical lines).
    """

    title = "Blending functions: Bernstein (7.4) and B-spline (7.5), both sum to 1"

    def __init__(self, degree=3, n_control=7, order=4, knots="open-uniform", lam=0.3,
                 backend=None):
        import ipywidgets as widgets

        from course.bezier import BezierCurve
        from course.bspline import BSplineCurve
        from course.plotting import plot_basis, style

        super().__init__(figsize=(8.4, 6.4), backend=backend)
        self.bezier = BezierCurve(_dummy_points(degree + 1))
        self.bspline = BSplineCurve(_dummy_points(n_control), order=order, knots=knots)
        self.axes = [self.figure.add_subplot(211), self.figure.add_subplot(212)]
        self.artists.bernstein = plot_basis(self.bezier, ax=self.axes[0])
        self.artists.bspline = plot_basis(self.bspline, ax=self.axes[1])
        guide = style("cursor", label=None)
        self.artists.guides = [ax.axvline(0.0, **guide) for ax in self.axes]
        self.degree = widgets.IntSlider(value=degree, min=1, max=15, description="degree n")
        self.n_control = widgets.IntSlider(value=n_control, min=2, max=15,
                                           description="n+1 (B-spline)")
        self.order = widgets.IntSlider(value=order, min=2, max=n_control, description="order d")
        self.kind = widgets.Dropdown(options=["open-uniform", "uniform"], value=knots,
                                     description="knots")
        self.lam = widgets.FloatSlider(value=float(lam), min=0.0, max=1.0, step=0.005,
                                       description="λ (share)", readout_format=".3f")
        self.readout = widgets.HTML()
        self._observe(self.degree, lambda change: self._rebuild_bernstein())
        self._observe(self.n_control, lambda change: self._on_n_control(change["new"]))
        self._observe(self.order, lambda change: self._rebuild_bspline())
        self._observe(self.kind, lambda change: self._rebuild_bspline())
        self._observe(self.lam, lambda change: (self._show_lam(), self.redraw()))
        self.controls = [self.degree, self.n_control, self.order, self.kind, self.lam,
                         self.readout]
        self._titles()
        self._show_lam()
        self._finish()

    def _titles(self):
        n, d = self.bezier.degree, self.bspline.order
        self.axes[0].set_title(f"Bernstein $BZ_{{i,{n}}}$: {n + 1} functions, all of [0, 1]",
                               fontsize=12)
        self.axes[1].set_title(f"B-spline $B_{{i,{d}}}$ ({self.kind.value}): "
                               f"{self.bspline.control_points.shape[0]} functions, each on "
                               f"{d} spans", fontsize=12)

    def _rebuild_bernstein(self):
        from course.bezier import BezierCurve

        self.bezier = BezierCurve(_dummy_points(self.degree.value + 1))
        self.artists.bernstein.update(self.bezier)
        self._titles()
        self._show_lam()
        self.relayout()  # the legend may have gained or lost a column
        self.redraw()

    def _on_n_control(self, count):
        with self.muted():
            self.order.max = count
        self._rebuild_bspline()

    def _rebuild_bspline(self):
        from course.bspline import BSplineCurve

        self.bspline = BSplineCurve(_dummy_points(self.n_control.value), order=self.order.value,
                                    knots=self.kind.value)
        self.artists.bspline.update(self.bspline)
        self._titles()
        self._show_lam()
        self.relayout()  # the legend may have gained or lost a column
        self.redraw()

    def _show_lam(self):
        share = float(self.lam.value)
        lo, hi = self.bspline.domain
        lam_b = lo + share * (hi - lo)
        self.artists.guides[0].set_xdata([share, share])
        self.artists.guides[1].set_xdata([lam_b, lam_b])
        bernstein = float(np.sum(self.bezier.basis(share)))
        bspline = float(np.sum(self.bspline.basis(lam_b)))
        n, d = self.bezier.degree, self.bspline.order
        self.readout.value = (
            f"Σ<sub>i</sub> BZ<sub>i,{n}</sub>({share:.3f}) = {bernstein:.12f} &nbsp;|&nbsp; "
            f"Σ<sub>i</sub> B<sub>i,{d}</sub>({lam_b:.3f}) = {bspline:.12f}"
            " &nbsp;(partition of unity)")


def basis_explorer(degree=3, n_control=7, order=4, knots="open-uniform", lam=0.3, backend=None):
    """Explore the blending functions: Bernstein vs B-spline, and their partition of unity.

    Parameters
    ----------
    degree : int
        Degree n of the Bernstein basis (n+1 functions, eq. 7.12).
    n_control : int
        Number n+1 of B-spline functions.
    order : int
        Order d = degree + 1 of the B-splines, 2 <= d <= n+1.
    knots : {"open-uniform", "uniform"}
    lam : float
        Starting position, as a share of each domain.
    backend : str, optional

    Returns
    -------
    BasisExplorer
    """
    return BasisExplorer(degree, n_control, order, knots, lam, backend=backend)
