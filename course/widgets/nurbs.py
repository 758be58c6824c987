"""Explorers beyond the chapter: NURBS weights, knot insertion, and fitting data.

===================================  ========================================================
explorer                             what the student sees
===================================  ========================================================
:func:`nurbs_explorer`               a rational curve (by default the exact circle): move
                                     P_i, change its weight w_i, watch the curve follow
:func:`knot_insertion_explorer`      insert knots (slider and button): the curve
                                     stays, the control graph closes in,
                                     the basis below gains a function
:func:`fitting_explorer`             a least-squares B-spline through digitised data: the
                                     number of control points and the parameters
===================================  ========================================================
"""

import numpy as np

from course.widgets._base import Explorer
from course.widgets._curve_common import _CurveExplorer, _editable, _Selection

__all__ = ["FittingExplorer", "KnotInsertionExplorer", "NURBSExplorer", "fitting_explorer",
           "knot_insertion_explorer", "nurbs_explorer"]


# ------------------------------------------------------------------------- weights


class NURBSExplorer(_CurveExplorer):
    """A NURBS curve: the selected control point's coordinates and its weight w_i.

    Attributes
    ----------
    curve : NURBSCurve
    weights : numpy.ndarray
        One per control point, as the explorer holds them.
    weight : ipywidgets.FloatLogSlider
        w_i of the selected point, from 0.05 to 20.
    artists : namespace
        ``curve`` (WeightArtists: the curve, control graph and the w_i labels).
    """

    title = "NURBS: move P_i and change its weight w_i (beyond the chapter)"

    def __init__(self, points=None, weights=None, order=None, knots=None, samples=600,
                 backend=None):
        import ipywidgets as widgets

        from course.nurbs import NURBSCurve, circle
        from course.plotting.nurbs import plot_weights

        super().__init__(figsize=(6.6, 6.0), backend=backend)
        if points is None:
            default = circle([0.0, 0.0], 1.0)
            points, order = np.asarray(default.control_points), 3
            weights = np.asarray(default.weights) if weights is None else weights
            knots = np.asarray(default.knots) if knots is None else knots
        self.points = _editable(points, None)
        order = 3 if order is None else order
        weights = np.ones(len(self.points)) if weights is None else weights
        knots = "open-uniform" if knots is None else knots
        self.curve = NURBSCurve(self.points, weights, order, knots)
        self.weights = np.array(self.curve.weights)
        self._order, self._knots = order, np.asarray(self.curve.knots)
        self.ax = self.figure.add_subplot(111)
        self.artists.curve = plot_weights(self.curve, ax=self.ax, samples=samples)
        legend = self.ax.get_legend()
        if legend is not None:  # clear of the weight labels next to the right-hand points
            legend.set_bbox_to_anchor((1.12, 1.0), transform=self.ax.transAxes)
        self.weight = widgets.FloatLogSlider(value=float(self.weights[0]), base=10, min=-1.3,
                                             max=1.3, step=0.01, description="w_i",
                                             readout_format=".3g")
        self._observe(self.weight, lambda change: self._on_weight(change["new"]))
        self.controls = self._point_controls() + [self.weight]
        self._selection = _Selection(self, [self.ax])
        self._fix_limits(self.ax)
        self._finish()

    def _model(self, weights=None):
        from course.nurbs import NURBSCurve

        weights = self.weights if weights is None else weights
        return NURBSCurve(self.points, weights, self._order, self._knots)

    def _points_changed(self, i):
        self.curve = self._model()
        self.artists.curve.update(self.curve)

    def set_weight(self, i, value):
        """Set w_i (what the slider does for the selected point) and redraw."""
        weights = self.weights.copy()
        weights[i] = value
        self.curve = self._model(weights)  # refuses a bad weight before anything changes
        self.weights = weights
        self.artists.curve.update(self.curve)
        if i == self.index.value:
            with self.muted():
                self.weight.value = float(value)
        self.redraw()

    def _on_weight(self, value):
        self.set_weight(self.index.value, value)

    def _selected(self, i):
        with self.muted():
            self.weight.value = float(self.weights[i])

    def state(self):
        """The explorer's state as plain data: control points, weights, order and knots."""
        return {"explorer": "nurbs", "points": self.points.tolist(),
                "weights": [float(w) for w in self.weights],
                "order": int(self.curve.order),
                "knots": [float(k) for k in self.curve.knots]}


def nurbs_explorer(points=None, weights=None, order=None, knots=None, samples=600,
                   backend=None):
    """Explore a NURBS curve: move P_i, set its weight w_i (sliders; the browser-drawn
    one that drags is :func:`course.widgets.browser.nurbs_weights_explorer`).

    Parameters
    ----------
    points, weights, order, knots : optional
        As for :class:`course.nurbs.NURBSCurve`; by default the exact unit circle of
        :func:`course.nurbs.circle` (9 points, order 3), so that one sees what breaks it.

    Returns
    -------
    NURBSExplorer
        ``explorer.set_weight(1, 2.0)`` (or the slider) changes w_1.
    """
    return NURBSExplorer(points, weights, order, knots, samples=samples, backend=backend)


# -------------------------------------------------------------------- knot insertion


class KnotInsertionExplorer(Explorer):
    """Insert knots into a B-spline: the same curve, more control points, a finer basis.

    Attributes
    ----------
    original, curve : BSplineCurve
        The starting curve and the current one (after every insertion so far).
    knot : ipywidgets.FloatSlider
        Where the next knot goes.
    insert, reset : ipywidgets.Button
    summary : ipywidgets.HTML
        The knot vector and the number of control points.
    artists : namespace
        ``refinement`` (RefinementArtists: the original and the current control graph),
        ``basis`` (BasisArtists of the current curve).

    Notes
    -----
    The browser-drawn :func:`course.widgets.browser.knot_insertion_explorer` draws the
    same refinement and lets the control points be dragged.
    """

    title = "Knot insertion (Boehm): the curve stays, the control graph closes in"

    def __init__(self, curve=None, samples=800, backend=None):
        import ipywidgets as widgets

        from course.bspline import BSplineCurve
        from course.examples import EXAMPLE_POINTS_BSPLINE
        from course.plotting import plot_basis
        from course.plotting.nurbs import plot_refinement

        super().__init__(figsize=(7.6, 7.0), backend=backend)
        self.original = curve if curve is not None else BSplineCurve(EXAMPLE_POINTS_BSPLINE, 4)
        self.curve = self.original
        grid = self.figure.add_gridspec(2, 1, height_ratios=(1.6, 1.0))
        self.ax = self.figure.add_subplot(grid[0])
        self.basis_ax = self.figure.add_subplot(grid[1])
        self.artists.refinement = plot_refinement(self.original, self.curve, ax=self.ax,
                                                  samples=samples)
        self.artists.basis = plot_basis(self.curve, ax=self.basis_ax)
        # The basis panel writes the knot multiplicities (×4) and Σ B = 1 just above its
        # frame; a title with room under it keeps them off the curve panel's x labels.
        self.basis_ax.set_title("the blending functions of the current knots", pad=16,
                                fontsize="medium")
        lo, hi = self.original.domain
        self.knot = widgets.FloatSlider(value=float(lo + 0.37 * (hi - lo)), min=float(lo),
                                        max=float(hi), step=float((hi - lo) / 400),
                                        description="knot", readout_format=".3f")
        self.insert = widgets.Button(description="insert the knot")
        self.reset = widgets.Button(description="start again")
        self.summary = widgets.HTML()
        self.insert.on_click(lambda button: self._run(self.insert_at, self.knot.value))
        self.reset.on_click(lambda button: self._run(self.start_again))
        self.controls = [self.knot, widgets.HBox([self.insert, self.reset]), self.summary]
        self._show_summary()
        self._finish()

    def _show(self):
        self.artists.refinement.update(self.original, self.curve)
        self.artists.basis.update(self.curve)
        self._show_summary()
        self.redraw()

    def _show_summary(self):
        knots = ", ".join(f"{k:g}" for k in self.curve.knots)
        self.summary.value = (f"{len(self.curve.control_points)} control points; knots "
                              f"λ = {knots}")

    def insert_at(self, knot):
        """Insert ``knot`` once into the current curve (Boehm) and redraw."""
        self.curve = self.curve.insert_knot(knot)
        self._show()

    def start_again(self):
        """Go back to the original curve."""
        self.curve = self.original
        self._show()



def knot_insertion_explorer(curve=None, samples=800, backend=None):
    """Explore Boehm's knot insertion on a B-spline curve (the course's example by default).

    Returns
    -------
    KnotInsertionExplorer
        ``explorer.insert_at(2.5)`` inserts λ = 2.5; ``start_again()`` undoes everything.
    """
    return KnotInsertionExplorer(curve, samples=samples, backend=backend)


# --------------------------------------------------------------------------- fitting


class FittingExplorer(Explorer):
    """A least-squares B-spline through data: the number of control points, the parameters.

    Attributes
    ----------
    data : numpy.ndarray
    curve : BSplineCurve
    n_control : ipywidgets.IntSlider
        n+1, from the order d up to the number of data points (at most 120).
    params : ipywidgets.Dropdown
        "chord", "centripetal" or "uniform".
    readout : ipywidgets.HTML
        The largest and the root-mean-square distance from the data to the curve at the
        data's parameters.
    """

    title = "Fitting a B-spline to data: how many control points?"

    def __init__(self, data=None, n_control=12, order=4, params="chord", backend=None):
        import ipywidgets as widgets

        from course.fitting import example_coastline, fit_bspline
        from course.plotting.nurbs import plot_fit

        super().__init__(figsize=(8.6, 4.2), backend=backend)
        self.data = _editable(data if data is not None else example_coastline(), None)
        self.order = order
        self.curve = fit_bspline(self.data, n_control, order, params)
        self.ax = self.figure.add_subplot(111)
        self.artists.fit = plot_fit(self.data, self.curve, ax=self.ax)
        self.n_control = widgets.IntSlider(value=n_control, min=order,
                                           max=min(len(self.data), 120),
                                           description="n+1")
        self.params = widgets.Dropdown(options=["chord", "centripetal", "uniform"],
                                       value=params, description="params")
        self.readout = widgets.HTML()
        self._observe(self.n_control, lambda change: self._refit())
        self._observe(self.params, lambda change: self._refit())
        self.controls = [self.n_control, self.params, self.readout]
        self._show_error()
        self._finish()

    def _refit(self):
        from course.fitting import fit_bspline

        self.curve = fit_bspline(self.data, self.n_control.value, self.order, self.params.value)
        self.artists.fit.update(self.curve)
        self._show_error()
        self.redraw()

    def distances(self):
        """|P(ū_k) - D_k| for every data point, at the parameters used for the fit."""
        from course.fitting import parameters

        u = parameters(self.data, self.params.value, strict=False)
        return np.linalg.norm(self.curve(u) - self.data, axis=1)

    def _show_error(self):
        d = self.distances()
        self.readout.value = (f"largest distance {d.max():.3g}, RMS {np.sqrt(np.mean(d**2)):.3g} "
                            f"({self.n_control.value} control points for {len(self.data)} "
                            "data points)")


def fitting_explorer(data=None, n_control=12, order=4, params="chord", backend=None):
    """Explore least-squares fitting (the lesson's coastline by default).

    Returns
    -------
    FittingExplorer
        ``explorer.n_control.value = 40`` refits with 40 control points.
    """
    return FittingExplorer(data, n_control, order, params, backend=backend)
