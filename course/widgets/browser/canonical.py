"""Browser-drawn explorers beyond the chapter: the cubic's canonical-form map, and offsets.

Both draw a plane cubic Bézier curve C = M P (eq. 7.11) whose four points drag in the page
(``canonical.js``, an anywidget ES module) with no kernel round trip, like the explorers of
:mod:`course.widgets.browser.explorers`: the kernel sends M (and M′, M″), the browser
multiplies.

:func:`canonical_map_explorer`
    The Stone-DeRose map (Stone & DeRose 1989; :func:`course.interrogation.canonical_regions`)
    drawn in the frame of the first three points: the affine map that sends P_0, P_1, P_2
    to (0, 0), (0, 1), (1, 1) is inverted and applied to the map's regions, so the region
    under P_3 is the class of the cubic. Drag any point; the readout names the class.
:func:`offset_drag_explorer`
    The exact offset O = C + d N at a distance set by a slider (N = (-y′, x′)/|C′|), with
    the stretches where d κ >= 1 (the offset turns back between two cusps) marked.

Every point is reached by Tab and moved by the arrow keys (Shift: ten times the step); its
accessible name carries its coordinates, e.g. ``P3 at (1.00, -0.50)``. The kernel keeps
the points (:attr:`points`), and computes the :attr:`status` line from the curve itself
(:func:`course.interrogation.classify_cubic`, or the offset's cusps).
"""

import math

import anywidget
import numpy as np
import traitlets

from course.bezier import BezierCurve
from course.interrogation import canonical_point, classify_cubic
from course.linear_maps import curve_matrices
from course.plotting.styles import OKABE_ITO
from course.widgets.browser.esm import module_source
from course.widgets.browser.explorers import Points, svg_theme

__all__ = ["CanonicalMapExplorer", "CubicExplorer", "OffsetDragExplorer",
           "canonical_map_explorer", "canonical_polygons", "offset_drag_explorer"]

ESM = module_source("canonical.js")

#: The part of the canonical plane the map covers (x from, x to, y from, y to).
MAP_BOX = (-3.0, 2.0, -2.5, 2.0)

#: The theme colour of each class (Okabe-Ito, drawn light; a hatching-free map, so the
#: readout and the accessible names carry the class as text too).
_CLASS_COLOURS = {"arch": "sky_blue", "single inflection": "bluish_green",
                  "double inflection": "orange", "loop": "reddish_purple", "cusp": "black"}


def _rows(matrix):
    return [[float(v) for v in row] for row in np.asarray(matrix)]


def _between(xs, lower, upper):
    """The polygon between two functions of x sampled at ``xs`` (lower left to right)."""
    return [[float(x), float(y)] for x, y in zip(xs, lower, strict=True)] + \
        [[float(x), float(y)] for x, y in zip(xs[::-1], upper[::-1], strict=True)]


def canonical_polygons(samples=121):
    """The regions of the canonical-form map as polygons in the canonical frame.

    Parameters
    ----------
    samples : int, optional
        Points per boundary curve.

    Returns
    -------
    list of dict
        ``{"name": class, "polygon": [[x, y], ...]}`` for each region inside
        :data:`MAP_BOX`, and ``{"name": "cusp", "polyline": ...}`` for the cusp parabola;
        each with an ``anchor``, a point inside it where its name is written.

    Notes
    -----
    The boundaries of :func:`course.interrogation.canonical_regions`: y = 1 (above it one
    inflection), x = 1 (right of it, below y = 1, an arch), the cusp parabola
    y = (-x² + 2x + 3)/4, and the ends of the loop region, y = (-x² + 3x)/3 for x <= 0 and
    y = (√(3(4x - x²)) - x)/2 for 0 <= x <= 1.
    """
    x0, x1, y0, y1 = MAP_BOX
    xs = np.linspace(x0, 1.0, samples)
    floor = np.full_like(xs, y0)
    cusp = np.maximum((-xs ** 2 + 2 * xs + 3) / 4, y0)
    left = (-xs ** 2 + 3 * xs) / 3
    right = (np.sqrt(np.clip(3 * (4 * xs - xs ** 2), 0, None)) - xs) / 2
    loop_end = np.maximum(np.where(xs <= 0, left, right), y0)
    inside = cusp > y0  # the parabola is drawn only where it lies in the box
    return [
        {"name": "single inflection", "anchor": [-1.0, 1.5],
         "polygon": [[x0, 1.0], [x1, 1.0], [x1, y1], [x0, y1]]},
        {"name": "arch", "anchor": [1.5, 0.0],
         "polygon": [[1.0, y0], [x1, y0], [x1, 1.0], [1.0, 1.0]]},
        {"name": "double inflection", "anchor": [-1.6, 0.45],
         "polygon": _between(xs, cusp, np.ones_like(xs))},
        {"name": "loop", "anchor": [-0.9, -0.75], "polygon": _between(xs, loop_end, cusp)},
        {"name": "arch", "anchor": [0.35, -1.6], "polygon": _between(xs, floor, loop_end)},
        {"name": "cusp", "anchor": [-2.45, -1.45],
         "polyline": [[float(x), float(y)] for x, y in zip(xs[inside], cusp[inside],
                                                             strict=True)]},
    ]


def _check_cubic_points(points):
    array = np.asarray(Points().validate(None, points), dtype=float)
    if array.shape != (4, 2):
        raise ValueError(f"points must be the 4 Bézier points P0 ... P3 of a plane cubic, "
                         f"rows (x, y); got shape {array.shape}")
    return array


class CubicExplorer(anywidget.AnyWidget):
    """A plane cubic Bézier curve dragged in the browser: what both explorers share.

    Four points, the matrices M, M′ and M″ at fixed parameters (the page computes the
    curve and its derivatives as M P), a view box, the theme, and a :attr:`status` line
    that a subclass computes from the curve whenever the points change.
    """

    _esm = ESM

    mode = traitlets.Unicode().tag(sync=True)
    points = Points().tag(sync=True)
    curve_matrix = traitlets.List().tag(sync=True)
    d1_matrix = traitlets.List().tag(sync=True)
    d2_matrix = traitlets.List().tag(sync=True)
    view = traitlets.List().tag(sync=True)
    theme = traitlets.Dict().tag(sync=True)
    title = traitlets.Unicode().tag(sync=True)
    description = traitlets.Unicode().tag(sync=True)
    status = traitlets.Unicode("").tag(sync=True)
    step = traitlets.Float(0.05).tag(sync=True)
    sync_ms = traitlets.Int(100).tag(sync=True)

    def __init__(self, points, *, samples=240, **kwargs):
        points = _check_cubic_points(points)
        _, matrices = curve_matrices(BezierCurve, 4, samples=samples, nus=(0, 1, 2))
        super().__init__(points=_rows(points), curve_matrix=_rows(matrices[0]),
                         d1_matrix=_rows(matrices[1]), d2_matrix=_rows(matrices[2]),
                         theme=svg_theme(), **kwargs)
        self.observe(lambda change: self._update_status(), names=["points"])
        self._update_status()

    @traitlets.validate("points")
    def _keep_four(self, proposal):
        return _rows(_check_cubic_points(proposal["value"]))

    def curve(self):
        """The cubic Bézier curve of the current points."""
        return BezierCurve(np.array(self.points))

    def path(self):
        """The polyline the browser draws: M P, shape ``(samples, 2)``."""
        return np.array(self.curve_matrix) @ np.array(self.points)

    def _update_status(self):
        raise NotImplementedError


class CanonicalMapExplorer(CubicExplorer):
    """A cubic over the canonical-form map drawn in the frame of its first three points.

    Attributes
    ----------
    points : list of [x, y]
        P_0 ... P_3; a drag or a key in the browser updates them.
    regions : list of dict
        The map's regions in the canonical frame (:func:`canonical_polygons`).
    status : str
        The class the kernel finds (:func:`course.interrogation.classify_cubic`) and where
        P_3 lands in the canonical frame.
    """

    regions = traitlets.List().tag(sync=True)
    region_colours = traitlets.Dict().tag(sync=True)

    def __init__(self, points, **kwargs):
        super().__init__(points, mode="canonical", regions=canonical_polygons(),
                         region_colours={name: OKABE_ITO[c] for name, c in
                                         _CLASS_COLOURS.items()}, **kwargs)

    def canonical(self):
        """Where P_3 lands in the canonical frame, or None if P_0, P_1, P_2 are collinear."""
        try:
            return tuple(float(v) for v in canonical_point(np.array(self.points)))
        except ValueError:
            return None

    def cubic_class(self):
        """The class of the cubic (:func:`course.interrogation.classify_cubic`), or None."""
        try:
            return classify_cubic(self.curve())
        except ValueError:
            return None

    def _update_status(self):
        found, where = self.cubic_class(), self.canonical()
        if found is None:
            self.status = "All four points lie on a line: the cubic has no class."
        elif where is None:
            self.status = (f"Class: {found}. P0, P1, P2 are collinear, so the map is read "
                           "from the other end.")
        else:
            self.status = (f"Class: {found}. P3 lands at ({where[0]:.2f}, {where[1]:.2f}) in "
                           "the canonical frame.")

    def state(self):
        """The explorer's state as plain data (for grading and saving).

        Returns
        -------
        dict
            ``kind`` ("canonical"), ``points`` (list of [x, y] floats), ``canonical`` (P_3
            in the canonical frame, or None) and ``class`` (one of
            :data:`course.interrogation.CUBIC_CLASSES`, or None for a straight line).
        """
        where = self.canonical()
        return {"kind": "canonical", "points": [[float(x), float(y)] for x, y in self.points],
                "canonical": None if where is None else list(where),
                "class": self.cubic_class()}


class OffsetDragExplorer(CubicExplorer):
    """A cubic and its exact offset at a distance set in the browser, cusps marked.

    Attributes
    ----------
    points : list of [x, y]
    distance : float
        The signed offset distance d (positive to the left of the direction of travel);
        the browser's slider sets it, in steps of ``distance_step`` within
        ``distance_range``.
    status : str
        Whether the offset turns back (d κ >= 1 somewhere, computed from the curve), and
        the smallest radius of curvature on the offset's side.
    """

    distance = traitlets.Float(0.3).tag(sync=True)
    distance_range = traitlets.List([-2.0, 2.0]).tag(sync=True)
    distance_step = traitlets.Float(0.02).tag(sync=True)
    cusp_colour = traitlets.Unicode(OKABE_ITO["vermillion"]).tag(sync=True)

    def __init__(self, points, distance=0.3, limit=2.0, **kwargs):
        limit = float(limit)
        if not (math.isfinite(limit) and limit > 0):
            raise ValueError(f"limit must be a positive number, the largest |d| of the slider; "
                             f"got {limit!r}")
        distance = float(distance)
        if not abs(distance) <= limit:
            raise ValueError(f"distance must lie within the slider, -{limit:g} <= d <= "
                             f"{limit:g}; got {distance!r}")
        super().__init__(points, mode="offset", distance=distance,
                         distance_range=[-limit, limit], distance_step=limit / 100, **kwargs)
        self.observe(lambda change: self._update_status(), names=["distance"])
        self._update_status()

    def radius_on_side(self):
        """The smallest radius of curvature 1/κ on the side the offset goes (inf if none)."""
        lam = np.linspace(0.0, 1.0, 2001)
        kappa = self._kappa(lam)
        side = kappa[kappa * self.distance > 0]
        return float(1.0 / np.abs(side).max()) if side.size else math.inf

    def _kappa(self, lam):
        curve = self.curve()
        d1, d2 = curve(lam, 1), curve(lam, 2)
        speed = np.maximum(np.linalg.norm(d1, axis=1), 1e-300)
        return (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / speed ** 3

    def cusped(self):
        """Whether the offset turns back somewhere: d κ(λ) >= 1 on a dense sample of λ."""
        return bool(np.any(self.distance * self._kappa(np.linspace(0.0, 1.0, 2001)) >= 1.0))

    def _update_status(self):
        d, radius = self.distance, self.radius_on_side()
        if self.cusped():
            self.status = (f"d = {d:.2f} reaches the smallest radius of curvature on this side, "
                           f"{radius:.2f}: the offset turns back between two cusps.")
        else:
            shown = "none" if math.isinf(radius) else f"{radius:.2f}"
            self.status = (f"d = {d:.2f}: no cusp (smallest radius of curvature on this side: "
                           f"{shown}).")

    def state(self):
        """``kind`` ("offset"), ``points``, ``distance`` and ``cusped`` (bool)."""
        return {"kind": "offset", "points": [[float(x), float(y)] for x, y in self.points],
                "distance": float(self.distance), "cusped": self.cusped()}


def _view(points, margin):
    lo, hi = np.min(points, axis=0) - margin, np.max(points, axis=0) + margin
    return [float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1])]


def canonical_map_explorer(points=None):
    """Drag a cubic across the canonical-form map (Stone & DeRose 1989).

    Parameters
    ----------
    points : array_like, shape (4, 2), optional
        P_0 ... P_3 (default: the canonical frame's (0, 0), (0, 1), (1, 1) and P_3 at
        (-1, -0.5), a loop).

    Returns
    -------
    CanonicalMapExplorer
        ``explorer.points = [...]`` moves the points; ``explorer.state()["class"]`` is the
        class now shown.
    """
    points = _check_cubic_points([[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [-1.0, -0.5]]
                                 if points is None else points)
    explorer = CanonicalMapExplorer(
        points, view=_view(np.vstack([points, [[-3.0, -2.5], [2.0, 2.0]]]), 0.2), step=0.05,
        title="Beyond the chapter: the canonical form of a cubic",
        description=("A cubic Bézier curve over the Stone-DeRose map, drawn in the frame of "
                     "its first three points P0, P1, P2: each coloured region is one class "
                     "(arch, single inflection, double inflection, loop), the black curve "
                     "between two inflections and loops is the cusp parabola. The region "
                     "under P3 is the class of the curve. Drag any point, or Tab to it and "
                     "use the arrow keys."))
    return explorer


def offset_drag_explorer(points=None, distance=0.3, limit=2.0):
    """Drag a cubic and set the distance of its offset; the cusped stretches show in red.

    Parameters
    ----------
    points : array_like, shape (4, 2), optional
        P_0 ... P_3 (default: the arch of lesson 15).
    distance : float, optional
        The starting signed distance d.
    limit : float, optional
        The slider runs over -limit <= d <= limit.
    """
    points = _check_cubic_points([[0.0, 0.0], [1.0, 3.0], [3.5, -1.5], [4.0, 1.0]]
                                 if points is None else points)
    return OffsetDragExplorer(
        points, distance=distance, limit=limit, view=_view(points, limit + 0.3),
        step=0.05, title="Beyond the chapter: an offset and its cusps",
        description=("A cubic Bézier curve (solid) with its control polygon (dashed) and its "
                     "offset at the distance d set by the slider, drawn along the left "
                     "normal (negative d: the right). Where d times the curvature reaches "
                     "1 the offset turns back between two cusps; that stretch is marked "
                     "with round dots. Drag a point, or Tab to it and use the arrow keys."))

