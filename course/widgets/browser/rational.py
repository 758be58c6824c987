"""Browser-drawn explorers of knot insertion and of a NURBS curve's weights.

Both are linear maps of the control points, so both are :class:`CurveExplorer`\\ s:

* Boehm's knot insertion writes the same curve over a finer knot vector; its new control
  points are Q = A P, with A the matrix of :func:`course.bspline_algorithms.refine_knots`
  (each Q_j a convex combination of two neighbours, *The NURBS Book* eq. 5.15). The page
  draws A P as a second, dashed polygon, which follows a dragged P_i in the same frame.
* A NURBS curve with its weights fixed is Σ_i R_i(λ) P_i with the rational basis
  R_i = w_i B_i / Σ_k w_k B_k: linear in the points again. A weight changes R, so a new
  weight is a new matrix, made by the kernel (a slider beside the figure).
"""

import numpy as np

from course.bspline import BSplineCurve
from course.bspline_algorithms import refine_knots
from course.examples import EXAMPLE_POINTS_BSPLINE
from course.nurbs import NURBSCurve
from course.widgets.browser.explorers import CurveExplorer, _as_rows, _rows

__all__ = ["KnotInsertionExplorer", "NURBSWeightsExplorer", "knot_insertion_explorer",
           "nurbs_weights_explorer"]


def _insertion_name(inserted):
    if not inserted:
        return "none"
    return "λ = " + ", ".join(f"{k:g}" for k in inserted)


class KnotInsertionExplorer(CurveExplorer):
    """Knot insertion: the curve stays, the refined control polygon A P closes in on it.

    The settings are the insertions made so far (a slider steps back through them);
    :meth:`insert_at` adds one, :meth:`start_again` goes back to the original knots.
    """

    def _setup(self, order, knots, inserted):
        self._order, self._knots, self._inserted = order, knots, [list(k) for k in inserted]

    def inserted(self):
        """The knots inserted in the current setting, in the order they were inserted."""
        return list(self._inserted[self.setting_names.index(self.setting)])

    def refined(self):
        """The current setting's curve after insertion: a :class:`BSplineCurve`."""
        points, knots = refine_knots(np.array(self.points), self._order, self._knots,
                                     self.inserted())
        return BSplineCurve(points, self._order, knots)

    def insert_at(self, knot):
        """Insert ``knot`` once more into the current setting's knots, and show the result.

        Raises ValueError (from Boehm's rule) for a knot outside the domain or one whose
        multiplicity would pass the order d.
        """
        if not isinstance(knot, (int, float, np.integer, np.floating)):
            raise TypeError(f"knot must be a number, a parameter λ in the domain; got "
                            f"{type(knot).__name__}")
        chosen = [*self.inserted(), float(knot)]
        refine_knots(np.array(self.points), self._order, self._knots, chosen)  # checks it
        name = _insertion_name(chosen)
        if name not in self._builds:
            self._builds[name] = self._builds[self.setting_names[0]]
            self._derived[name] = _refiner(self._order, self._knots, chosen)
            self._inserted.append(chosen)
            with self.hold_sync():
                self.settings = self._make_settings(len(self.points))
                self.setting_names = list(self.settings)
        self.setting = name

    def start_again(self):
        """Show the original knots (the insertions stay on the slider)."""
        self.setting = self.setting_names[0]

    def state(self):
        """Plain data: the control points P, order, original and refined knots, Q = A P."""
        state = super().state()
        refined = self.refined()
        state.update({"order": int(self._order), "knots": [float(v) for v in self._knots],
                      "inserted": self.inserted(),
                      "refined_knots": [float(v) for v in refined.knots],
                      "refined_points": _rows(refined.control_points)})
        return state


def _refiner(order, knots, chosen):
    def refine(points):
        return refine_knots(points, order, knots, chosen)[0] if chosen else points
    return refine


def knot_insertion_explorer(points=None, order=4, knots=None,
                            inserted=(2.5, 2.5, 0.5, 4.5, 1.5, 3.5)):
    """Boehm's knot insertion on a plane B-spline, drawn in the browser.

    Parameters
    ----------
    points : array_like, shape (n+1, 2), optional
        The control points (default the course's example, 8 points).
    order : int
        The order d.
    knots : array_like, optional
        The knot vector (default open-uniform).
    inserted : sequence of float
        The knots inserted one after another; the slider shows the curve after the first
        k of them, k = 0, 1, ..., and :meth:`KnotInsertionExplorer.insert_at` adds more.

    Returns
    -------
    KnotInsertionExplorer
    """
    points = _as_rows(EXAMPLE_POINTS_BSPLINE if points is None else points)
    original = BSplineCurve(points, order, "open-uniform" if knots is None else knots)
    knots = np.asarray(original.knots, dtype=float)
    inserted = [float(k) for k in inserted]
    steps = [inserted[:k] for k in range(len(inserted) + 1)]
    refine_knots(points, order, knots, inserted)  # a bad knot is refused here, by name

    def build(p):
        return BSplineCurve(p, order, knots)

    explorer = KnotInsertionExplorer(
        {_insertion_name(s): build for s in steps}, points, kind="knot-insertion",
        derived={_insertion_name(s): _refiner(order, knots, s) for s in steps},
        derived_label="Refined control points", setting_label="knots inserted",
        title="Knot insertion (Boehm): the curve stays, the control polygon closes in",
        subject=(f"A B-spline curve of order {order} with {len(points)} control points, and "
                 "its control points after knot insertion"),
        description=(f"A B-spline curve of order {order} with its {len(points)} control points "
                     "joined by a grey dashed polygon, and the control points after inserting "
                     "knots (small squares, joined by a coloured dashed polygon). The slider "
                     "inserts one knot more at each step: the curve does not move, the new "
                     "polygon has one point more and lies closer to the curve. Drag a control "
                     "point: the new points, each a mix of two old ones, follow it."))
    explorer._setup(order, knots, steps)
    return explorer


# --------------------------------------------------------------------------- weights


class NURBSWeightsExplorer(CurveExplorer):
    """A NURBS curve with per-point weights; a weight slider beside the figure.

    :attr:`weights` holds w_0 ... w_n; :meth:`set_weight` changes one (new matrices from
    the kernel). Shown in a notebook, the explorer comes with a slider choosing i and a
    logarithmic slider for w_i (Tab to them, arrow keys).
    """

    def _setup(self, weights, order, knots):
        import ipywidgets as widgets

        self.weights = [float(w) for w in weights]
        self._order, self._knots = order, knots
        self.index = widgets.IntSlider(value=0, min=0, max=len(self.points) - 1,
                                       description="i (P_i)")
        self.weight = widgets.FloatLogSlider(value=self.weights[0], base=10, min=-1.3,
                                             max=1.3, step=0.01, description="w_i",
                                             readout_format=".4g")
        self.index.observe(lambda change: self._show_weight(), names="value")
        self.weight.observe(lambda change: self._from_slider(change["new"]), names="value")
        self._quiet = False

    def _show_weight(self):
        self._quiet = True
        try:
            self.weight.value = self.weights[self.index.value]
        finally:
            self._quiet = False

    def _from_slider(self, value):
        if not self._quiet:
            self.set_weight(self.index.value, value)

    def set_weight(self, i, value):
        """Set w_i and send the new matrix (what the slider does for the chosen point)."""
        if not isinstance(i, (int, np.integer)) or not 0 <= i < len(self.weights):
            raise ValueError(f"i must name a control point, 0 <= i <= {len(self.weights) - 1}; "
                             f"got {i!r}")
        weights = list(self.weights)
        weights[i] = float(value)
        NURBSCurve(np.array(self.points), weights, self._order, self._knots)  # checks it
        self.weights = weights
        name = self.setting_names[0]
        self._builds[name] = _nurbs_build(weights, self._order, self._knots)
        self.settings = self._make_settings(len(self.points))
        self.description = _weights_description(weights)
        if i == self.index.value:
            self._show_weight()

    def controls(self):
        """The i and w_i sliders, as an ipywidgets box."""
        import ipywidgets as widgets

        return widgets.HBox([self.index, self.weight])

    def _repr_mimebundle_(self, **kwargs):
        import ipywidgets as widgets

        bundle = super()._repr_mimebundle_(**kwargs)
        data, metadata = bundle if isinstance(bundle, tuple) else (bundle, {})
        box = widgets.VBox([self.controls(), self])
        view = box._repr_mimebundle_(**kwargs)
        view_data = view[0] if isinstance(view, tuple) else view
        data = {**data, **{k: v for k, v in view_data.items() if "widget-view" in k}}
        return data, metadata


def _nurbs_build(weights, order, knots):
    return lambda p: NURBSCurve(p, weights, order, knots)


def _weights_description(weights):
    return ("A rational B-spline curve and its dashed control polygon; the weights are "
            + ", ".join(f"w{i} = {w:.4g}" for i, w in enumerate(weights))
            + ". Choose a point i and set its weight w_i with the sliders: a larger weight "
            "pulls the curve towards P_i. Drag a point, or Tab to it and use the arrow keys.")


def _nurbs_parameters(curve, points):
    return {"weights": [float(w) for w in curve.weights], "order": int(curve.order),
            "knots": [float(v) for v in curve.knots]}


def nurbs_weights_explorer(points, weights=None, order=3, knots=None):
    """A NURBS curve with a weight per control point, drawn in the browser.

    Parameters
    ----------
    points : array_like, shape (n+1, 2)
    weights : array_like, shape (n+1,), optional
        Positive weights w_i (default all 1).
    order : int
        The order d.
    knots : array_like, optional
        The knot vector (default open-uniform).

    Returns
    -------
    NURBSWeightsExplorer
        ``state()`` gives ``points``, ``weights``, ``order`` and ``knots`` (what a grader
        reads); ``set_weight(1, 0.7)`` changes w_1.
    """
    points = _as_rows(points)
    weights = np.ones(len(points)) if weights is None else weights
    curve = NURBSCurve(points, weights, order, "open-uniform" if knots is None else knots)
    weights, knots = [float(w) for w in curve.weights], np.asarray(curve.knots, dtype=float)
    explorer = NURBSWeightsExplorer(
        {f"order d = {order}": _nurbs_build(weights, order, knots)}, points, kind="nurbs",
        parameters=_nurbs_parameters, title=f"NURBS curve of order {order}: move P_i, "
        "set its weight w_i",
        subject=f"A NURBS curve of order {order} with {len(points)} weighted control points",
        description=_weights_description(weights))
    explorer._setup(weights, order, knots)
    return explorer
