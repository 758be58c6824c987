"""Explorers beyond the chapter: the cubic's canonical-form map and offsets with their cusps.

===================================  ========================================================
explorer                             what the student sees
===================================  ========================================================
:func:`canonical_explorer`           a cubic with P_0, P_1, P_2 fixed at (0, 0), (0, 1),
                                     (1, 1) and P_3 moved by two sliders across the
                                     Stone-DeRose map; the class is named below
:func:`offset_explorer`              a plane curve and its offset at a distance set by a
                                     slider; the stretches where d κ >= 1 (the offset turns
                                     back, with cusps) drawn in red and counted
===================================  ========================================================

Both are driven by sliders (keyboard: Tab to a slider, arrow keys to move it); the website
shows them as frames of their telling slider. The draggable versions, drawn by the browser,
are in :mod:`course.widgets.browser.canonical`.
"""

import numpy as np

from course.widgets._base import Explorer

__all__ = ["CanonicalExplorer", "OffsetExplorer", "canonical_explorer", "offset_explorer"]

#: The region colours of the canonical map, one per class of course.interrogation.
_COLOURS = {"arch": "#fbb4ae", "single inflection": "#ccebc5", "double inflection": "#fed9a6",
            "loop": "#decbe4", "cusp": "#b3b3b3"}


class CanonicalExplorer(Explorer):
    """The canonical-form map of a plane cubic (Stone & DeRose 1989), with P_3 on sliders.

    Attributes
    ----------
    x, y : ipywidgets.FloatSlider
        The fourth control point in the canonical frame.
    readout : ipywidgets.HTML
        The class of the cubic (:func:`course.interrogation.classify_cubic`) and its
        inflection parameters.
    """

    title = "The canonical form of a cubic: where P3 lands decides its shape"

    def __init__(self, x=-1.0, y=-0.5, backend=None):
        import ipywidgets as widgets

        from course.interrogation import canonical_regions

        super().__init__(figsize=(8.6, 4.2), backend=backend)
        self.map_ax = self.figure.add_subplot(121)
        self.curve_ax = self.figure.add_subplot(122)
        xs, ys = np.meshgrid(np.linspace(-3, 2, 201), np.linspace(-2.5, 2, 181))
        names = list(_COLOURS)
        index = np.vectorize(lambda a, b: names.index(canonical_regions(a, b)))(xs, ys)
        from matplotlib.colors import ListedColormap

        self.map_ax.contourf(xs, ys, index, levels=np.arange(len(names) + 1) - 0.5,
                             cmap=ListedColormap(list(_COLOURS.values())))
        self.map_ax.plot([0, 0, 1], [0, 1, 1], "ko-", ms=4)
        (self.artists.marker,) = self.map_ax.plot([x], [y], "o", color="#d62728", ms=8)
        self.map_ax.set_title("where P3 lies", fontsize=9)
        (self.artists.curve,) = self.curve_ax.plot([], [], lw=2)
        (self.artists.polygon,) = self.curve_ax.plot([], [], "o--", color="grey")
        self.curve_ax.set_xlim(-3.2, 2.2)
        self.curve_ax.set_ylim(-2.7, 2.2)
        self.curve_ax.set_aspect("equal")
        self.curve_ax.set_title("the cubic", fontsize=9)
        self.x = widgets.FloatSlider(value=x, min=-3.0, max=2.0, step=0.01, description="x of P3")
        self.y = widgets.FloatSlider(value=y, min=-2.5, max=2.0, step=0.01, description="y of P3")
        self.readout = widgets.HTML()
        self._observe(self.x, lambda change: self._update())
        self._observe(self.y, lambda change: self._update())
        self.controls = [self.x, self.y, self.readout]
        self._update(draw=False)
        self._finish()

    def points(self):
        """The four control points of the cubic now shown."""
        return np.array([[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [self.x.value, self.y.value]])

    def cubic_class(self):
        """The class of the cubic now shown (course.interrogation.classify_cubic)."""
        from course.bezier import BezierCurve
        from course.interrogation import classify_cubic

        return classify_cubic(BezierCurve(self.points()))

    def _update(self, draw=True):
        from course.bezier import BezierCurve
        from course.interrogation import inflections

        points = self.points()
        curve = BezierCurve(points)
        self.artists.marker.set_data([points[3, 0]], [points[3, 1]])
        self.artists.curve.set_data(*curve(np.linspace(0, 1, 300)).T)
        self.artists.polygon.set_data(*points.T)
        found = ", ".join(f"{u:.3f}" for u in inflections(curve)) or "none"
        self.readout.value = (f"class: <b>{self.cubic_class()}</b>; inflections at λ = "
                              f"{found}")
        if draw:
            self.redraw()


def canonical_explorer(x=-1.0, y=-0.5, backend=None):
    """Explore the canonical-form map: move P_3 and watch the cubic change class.

    Returns
    -------
    CanonicalExplorer
        ``explorer.y.value = 1.5`` moves P_3 into the single-inflection region.
    """
    return CanonicalExplorer(x, y, backend=backend)


class OffsetExplorer(Explorer):
    """A plane curve and its exact offset P + d N, with the cusped stretches marked.

    Attributes
    ----------
    curve : course.curve.Curve
    distance : ipywidgets.FloatSlider
        The signed distance d (positive to the left of the direction of travel).
    readout : ipywidgets.HTML
        Whether the offset cusps, and the smallest radius of curvature on that side.
    """

    title = "Offsetting a curve: when does the offset cusp?"

    def __init__(self, curve=None, distance=0.3, backend=None):
        import ipywidgets as widgets

        from course.bezier import BezierCurve

        super().__init__(figsize=(7.0, 4.2), backend=backend)
        self.curve = curve if curve is not None else BezierCurve(
            [[0.0, 0.0], [1.0, 3.0], [3.5, -1.5], [4.0, 1.0]])
        if self.curve.dim != 2:
            raise ValueError(f"curve must be a plane curve (dim 2) to be offset; got dim "
                             f"{self.curve.dim}")
        self.lam = np.linspace(*self.curve.domain, 1201)
        d1, d2 = self.curve(self.lam, 1), self.curve(self.lam, 2)
        self.kappa = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3
        self.ax = self.figure.add_subplot(111)
        self.ax.plot(*self.curve(self.lam).T, color="black", lw=2, label="curve")
        (self.artists.offset,) = self.ax.plot([], [], color="#1f77b4", label="offset")
        (self.artists.cusped,) = self.ax.plot([], [], ".", color="#d62728", ms=3,
                                              label="d κ ≥ 1: turned back")
        self.ax.set_aspect("equal")
        self.ax.legend(loc="upper left", fontsize=8)
        size = float(np.ptp(self.curve(self.lam), axis=0).max())
        self.distance = widgets.FloatSlider(value=distance, min=-size / 2, max=size / 2,
                                            step=size / 200, description="d")
        self.readout = widgets.HTML()
        self._observe(self.distance, lambda change: self._update())
        self.controls = [self.distance, self.readout]
        self._update(draw=False)
        # Room for every offset the slider reaches: the curve's box widened by |d| max.
        lower, upper = self.curve(self.lam).min(axis=0), self.curve(self.lam).max(axis=0)
        self.ax.set_xlim(lower[0] - size / 2, upper[0] + size / 2)
        self.ax.set_ylim(lower[1] - size / 2, upper[1] + size / 2)
        self._finish()

    def cusped(self):
        """Whether the offset at the current distance turns back somewhere (d κ >= 1)."""
        return bool(np.any(self.distance.value * self.kappa >= 1.0))

    def _update(self, draw=True):
        from course.offsets import offset_points

        d = self.distance.value
        points = offset_points(self.curve, d, self.lam)
        self.artists.offset.set_data(*points.T)
        bad = d * self.kappa >= 1.0
        self.artists.cusped.set_data(*points[bad].T)
        side = self.kappa[self.kappa * d > 0]
        radius = 1 / np.abs(side).max() if side.size else np.inf
        if bad.any():
            self.readout.value = (f"d = {d:.3g} reaches the radius of curvature "
                                  f"{radius:.3g} on this side: the offset cusps and "
                                  "turns back (red)")
        else:
            self.readout.value = (f"d = {d:.3g}: no cusp (the smallest radius of curvature on "
                                  f"this side is {radius:.3g})")
        if draw:
            self.redraw()


def offset_explorer(curve=None, distance=0.3, backend=None):
    """Explore offsets: the exact offset of a plane curve at a distance set by a slider.

    Returns
    -------
    OffsetExplorer
        ``explorer.distance.value = 2.0`` shows a cusped offset.
    """
    return OffsetExplorer(curve, distance, backend=backend)
