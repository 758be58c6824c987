"""Curve explorers drawn by the browser: the kernel sends matrices, the page multiplies.

For fixed parameters every curve of the chapter is C = M P (:mod:`course.linear_maps`).
:class:`CurveExplorer` computes M (and M′, M″ for a curvature comb, and de Casteljau's
level matrices) once per setting, for every setting a slider offers (an order, a weight,
a tension), and sends them with the points to ``explorer.js``. There a drag moves a point,
and the curve, polygon and construction are redrawn as SVG in the same frame, with no
kernel round trip; the points come back to :attr:`CurveExplorer.points` every 100 ms during
a drag and when it ends, so Python always holds the current state.

Every point is an SVG element a keyboard reaches (Tab) and moves (arrow keys, Shift for
larger steps), named by its coordinates, e.g. ``P2 at (1.00, 2.00)``. A caption under the
figure says what it draws and what it shows now (every point, where the construction
ends, the frame's curvature), and is the SVG's accessible description with its static ``<desc>``;
:meth:`CurveExplorer.describe` makes the same sentence in Python.

What the lessons drive from code: :attr:`CurveExplorer.points` (read and set),
:attr:`CurveExplorer.cursor` (the λ of de Casteljau's construction),
:meth:`CurveExplorer.add_point` and :meth:`CurveExplorer.remove_point` (new matrices from
the kernel; the page builds itself again), :meth:`BSplineExplorer.set_knots`, and
:meth:`CurveExplorer.state`, which a grader reads (with each kind's parameters: a
B-spline's order and knots, a Hermite spline's tangents). Where no browser runs (a deck,
the gallery, a printed page) :attr:`CurveExplorer.figure` is a matplotlib picture of the
current state (:mod:`course.widgets.browser.static`), shown beside the live view.

The factories below make one explorer per curve kind of the chapter; each takes the points
as rows ``(n+1, 2)``.
"""

import math

import anywidget
import numpy as np
import traitlets

from course._bezier_pieces import piecewise_from_bezier
from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.continuity import join_continuity
from course.hermite import HermiteSpline, cardinal_tangents
from course.linear_maps import construction_matrices, curve_matrices, linear_map, sample_parameters
from course.natural import NaturalSpline
from course.nurbs import NURBSCurve
from course.plotting.styles import LEVEL_COLORS, NEUTRALS, style
from course.widgets.browser import captions
from course.widgets.browser.esm import module_source

__all__ = ["BSplineExplorer", "BezierExplorer", "CurveExplorer", "bezier_explorer",
           "bspline_explorer", "catmull_rom_explorer", "frame_explorer", "hermite_explorer",
           "interpolating_vs_approximating", "join_explorer", "natural_spline_explorer",
           "nurbs_explorer", "svg_theme"]

ESM = module_source("explorer.js")

#: SVG pixels per typographic point (CSS: 96 px per inch, 72 pt per inch).
PX_PER_PT = 96 / 72
#: The roles the SVG draws, and the name of the plotting role each one takes its look from.
SVG_ROLES = {"curve": "curve", "control_points": "control_points",
             "control_graph": "control_graph", "construction": "construction",
             "point": "point", "tangent_segment": "tangent_segment", "selection": "selection",
             "comb": "construction", "comb_tips": "highlight",
             "tangent_handle": "tangent_segment", "cursor": "cursor", "span": "highlight"}


def _dash(linestyle):
    """A matplotlib line style as an SVG dash pattern in units of the line width."""
    if isinstance(linestyle, tuple):
        return list(linestyle[1])
    return {"--": [3.7, 1.6], "-.": [6.4, 1.6, 1, 1.6], ":": [1, 1.65]}.get(linestyle)


def svg_theme():
    """The course's look for SVG, read from :mod:`course.plotting.styles` (one source).

    Returns
    -------
    dict
        ``roles[name]`` holds ``color``, ``width`` (px), ``dash`` (in widths or None),
        ``size`` (marker radius, px), ``edge`` and ``edgewidth``; also ``level_colors`` and
        ``neutrals``.
    """
    roles = {}
    for name, source in SVG_ROLES.items():
        kw = style(source)
        color = kw.get("color")
        if color in (None, "none"):
            color = kw.get("markeredgecolor", NEUTRALS["dark"])
        roles[name] = {
            "color": color,
            "width": kw.get("linewidth", kw.get("markeredgewidth", 1.0)) * PX_PER_PT,
            "dash": _dash(kw.get("linestyle", "-")),
            "size": kw.get("markersize", 6.0) * PX_PER_PT / 2,
            "edge": kw.get("markeredgecolor", "white"),
            "edgewidth": kw.get("markeredgewidth", 1.0) * PX_PER_PT,
        }
    roles["comb"]["width"] = 0.8 * PX_PER_PT
    roles["comb_tips"]["width"] = 1.6 * PX_PER_PT
    return {"roles": roles, "level_colors": list(LEVEL_COLORS), "neutrals": dict(NEUTRALS)}


def _as_rows(points, name="points", minimum=2):
    try:
        array = np.asarray(points, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be numbers, rows (x, y) of the control points; got "
                        f"{type(points).__name__}") from None
    if array.ndim != 2 or array.shape[1] != 2 or array.shape[0] < minimum:
        raise ValueError(f"{name} must be rows (x, y), at least {minimum} of them (the "
                         f"browser explorers are planar); got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite numbers (no NaN or infinity)")
    return array


def _rows(matrix):
    return [[float(v) for v in row] for row in np.asarray(matrix)]


class Points(traitlets.TraitType):
    """A trait holding points as plain rows ``[[x, y], ...]``; lists, tuples and arrays in."""

    default_value = []
    info_text = "rows (x, y) of finite numbers"

    def validate(self, obj, value):
        return _rows(_as_rows(value))


class CurveExplorer(anywidget.AnyWidget):
    """A curve that is M·P, drawn and dragged in the browser.

    Parameters
    ----------
    builds : dict
        Setting name -> a function making the curve from the points ``(n+1, 2)`` with that
        setting's parameters fixed (``lambda P: BSplineCurve(P, order=3)``). The first is
        shown first; with more than one, a slider switches between them.
    points : array_like, shape (n+1, 2)
        The starting points.
    title, description : str
        The heading, and the figure's text description (read by screen readers).
    subject : str, optional
        What is drawn, the opening of the caption ("A natural cubic spline through 5
        points"); by default the title without its section number.
    labels : list of str, optional
        The accessible names of the points (default ``P0``, ``P1``, ...).
    segments : list of (int, int), optional
        Pairs of points joined by the dashed control graph (default: the control polygon).
    setting_label : str, optional
        The name of the slider over the settings.
    samples : int, optional
        Parameters λ_j per curve (rows of M).
    comb : bool, optional
        Draw the curvature comb (sends M′ and M″ too).
    casteljau : bool, optional
        Draw de Casteljau's construction at a λ slider (Bézier curves).
    kind : str, optional
        The curve kind, reported by :meth:`state`.
    start : str, optional
        The setting shown first (default the first of ``builds``).
    handles : int, optional
        How many of the last points are tangent handles (drawn in the tangent's colour).
    frame : bool, optional
        Draw the Frenet frame (unit tangent T, unit normal N) and the osculating circle at
        a λ slider (sends M′ and M″ and the λ_j too).
    status : callable, optional
        ``status(curve) -> str``, a line the kernel computes for the current curve (the
        class of a join, say) whenever the points or the setting change.
    parameters : callable, optional
        ``parameters(curve, points) -> dict``, what :meth:`state` reports besides the
        points (a B-spline's order and knots, a Hermite spline's tangents), read from the
        curve, so that a grader judges the curve and not the explorer.
    companion : callable, optional
        A second curve of the same points, drawn with the first in the colour of the
        construction (an approximating curve beside an interpolating one); its matrix is
        sent with each setting's.
    derived : dict, optional
        Setting name -> a linear function of the points (knot insertion's Q = A P); A is
        sent with that setting and the page draws A P as a dashed polygon.
    derived_label : str, optional
        What the derived points are, for the caption ("refined control points").
    lam : float, optional
        Where de Casteljau's construction starts (the nearest of λ = 0, 0.01, ..., 1).
    ghost : bool, optional
        Keep the curve from before a move made in Python, faint and dashed.
    local_control : bool, optional
        Highlight the stretch of curve the focused point moves (its non-zero column of M).
    resizable : bool, optional
        Offer buttons (and :meth:`add_point`, :meth:`remove_point`) that change the number
        of points; the kernel makes the new matrices.

    Attributes
    ----------
    points : list of [x, y]
        The current points; a drag in the browser updates them (at most every 100 ms and
        at the end of the drag), and setting them moves the points in the browser.
    setting : str
        The current setting's name.
    sync_ms : int
        The shortest time between two messages to the kernel during a drag, in milliseconds
        (100, the least the page allows; the end of a drag is always sent at once). Each
        message costs JupyterLab and Notebook 7 work on the page's thread, so a page whose
        frames come late waits longer, up to 1 s (``nextWait`` in ``handles.js``; see
        benchmarks/README.md); a larger value of one's own is kept as it is (set it before
        the explorer is shown).
    """

    _esm = ESM
    _resizing = False

    points = Points().tag(sync=True)
    settings = traitlets.Dict().tag(sync=True)
    setting = traitlets.Unicode().tag(sync=True)
    setting_names = traitlets.List().tag(sync=True)
    setting_label = traitlets.Unicode("setting").tag(sync=True)
    lam_values = traitlets.List().tag(sync=True)
    lam_index = traitlets.Int(0).tag(sync=True)
    title = traitlets.Unicode().tag(sync=True)
    description = traitlets.Unicode().tag(sync=True)
    labels = traitlets.List().tag(sync=True)
    segments = traitlets.List().tag(sync=True)
    view = traitlets.List().tag(sync=True)
    point_roles = traitlets.List().tag(sync=True)
    status = traitlets.Unicode("").tag(sync=True)
    frame = traitlets.Bool(False).tag(sync=True)
    comb = traitlets.Bool(False).tag(sync=True)
    sync_ms = traitlets.Int(100).tag(sync=True)
    frame_index = traitlets.Int(0).tag(sync=True)
    step = traitlets.Float(0.05).tag(sync=True)
    comb_scale = traitlets.Float(0.12).tag(sync=True)
    theme = traitlets.Dict().tag(sync=True)
    ghost = traitlets.Bool(False).tag(sync=True)
    local_control = traitlets.Bool(False).tag(sync=True)
    resizable = traitlets.Bool(False).tag(sync=True)
    derived_label = traitlets.Unicode("derived points").tag(sync=True)
    subject = traitlets.Unicode("").tag(sync=True)

    def __init__(self, builds, points, *, title, description, labels=None, segments=None,
                 setting_label="setting", samples=200, comb=False, casteljau=False,
                 kind="curve", start=None, handles=0, status=None, frame=False,
                 parameters=None, lam=0.5, companion=None, derived=None, **kwargs):
        points = _as_rows(points)
        n_points = len(points)
        if not builds:
            raise ValueError("builds must name at least one setting")
        self._builds = dict(builds)
        self.kind = kind
        self._samples, self._casteljau = samples, casteljau
        self._nus = (0, 1, 2) if comb or frame else (0,)
        self._parameters = parameters
        self._companion = companion
        self._derived = dict(derived or {})
        settings = self._make_settings(n_points)
        lam_values = ([float(v) for v in sample_parameters((0.0, 1.0), LAM_COUNT)]
                      if casteljau else [])
        if segments is None:
            segments = _polygon(n_points)
        super().__init__(
            points=_rows(points), settings=settings,
            setting=next(iter(settings)) if start is None else start,
            point_roles=["control_points"] * (n_points - handles) + ["tangent_handle"] * handles,
            setting_names=list(settings), setting_label=setting_label, title=title,
            description=description, lam_values=lam_values,
            lam_index=_nearest(lam_values, lam) if lam_values else 0,
            labels=list(labels) if labels is not None else _names(n_points),
            segments=[[int(a), int(b)] for a, b in segments],
            view=self._view(points, settings), theme=svg_theme(), frame=frame, comb=comb,
            frame_index=samples // 3 if frame else 0, **kwargs)
        x0, x1, y0, y1 = self.view
        self.step = _nice_step(max(x1 - x0, y1 - y0) / 100)
        self._status = status
        if status is not None:
            self.observe(lambda change: self._update_status(), names=["points", "setting"])
            self._update_status()
        self.on_msg(self._on_message)

    def _make_settings(self, n_points):
        """Every setting's matrices for ``n_points`` points: M (M′, M″), λ_j, the levels."""
        settings, self._lams = {}, {}
        for name, build in self._builds.items():
            self._lams[name], matrices = curve_matrices(build, n_points,
                                                        samples=self._samples, nus=self._nus)
            entry = {"curve": _rows(matrices[0])}
            if self._companion is not None:
                entry["companion"] = _rows(curve_matrices(self._companion, n_points,
                                                          samples=self._samples)[1][0])
            if name in self._derived:
                entry["derived"] = _rows(linear_map(self._derived[name], n_points))
            if len(self._nus) > 1:
                entry["d1"], entry["d2"] = _rows(matrices[1]), _rows(matrices[2])
                entry["lam"] = [float(v) for v in self._lams[name]]
            if self._casteljau:
                entry["levels"] = [
                    [_rows(level) for level in construction_matrices(
                        lambda p, t=t, build=build: build(p).de_casteljau(t)[1], n_points)]
                    for t in sample_parameters((0.0, 1.0), LAM_COUNT)]
            settings[name] = entry
        return settings

    def _update_status(self):
        self.status = self._status(self.curve())

    @staticmethod
    def _view(points, settings):
        """A view box holding the points and every setting's curve, with room to drag."""
        boxes = [points] + [np.asarray(e[key]) @ points for e in settings.values()
                            for key in ("curve", "companion", "derived") if key in e]
        xy = np.concatenate(boxes)
        lo, hi = xy.min(axis=0), xy.max(axis=0)
        span = max(float(np.max(hi - lo)), 1e-9)
        margin = 0.2 * span
        return [float(lo[0] - margin), float(hi[0] + margin),
                float(lo[1] - margin), float(hi[1] + margin)]

    @traitlets.validate("points")
    def _check_points(self, proposal):
        value = proposal["value"]
        if self.points and len(value) != len(self.points) and not self._resizing:
            raise ValueError(f"points must keep their number, {len(self.points)} rows (x, y); "
                             f"got {len(value)}")
        return value

    @traitlets.validate("setting")
    def _check_setting(self, proposal):
        if self.settings and proposal["value"] not in self.settings:
            raise ValueError(f"setting must be one of {list(self.settings)}; got "
                             f"{proposal['value']!r}")
        return proposal["value"]

    @property
    def lam(self):
        """The parameters λ_j at which the current setting's curve is drawn (rows of M).

        Each setting has its own, over its own domain (a uniform knot vector's is not an
        open-uniform one's).
        """
        return self._lams[self.setting].copy()

    def matrix(self, nu=0):
        """The current setting's M (``nu=0``), M′ or M″ as an array ``(samples, n+1)``."""
        key = {0: "curve", 1: "d1", 2: "d2"}.get(nu)
        entry = self.settings[self.setting]
        if key not in entry:
            raise ValueError(f"nu must be one of the derivative orders sent to the browser "
                             f"(0{', 1, 2' if 'd1' in entry else ''}); got {nu!r}")
        return np.array(entry[key])

    def curve(self):
        """The current curve, built from the current points and setting."""
        return self._builds[self.setting](np.array(self.points))

    def path(self):
        """The polyline the browser draws: M P, shape ``(samples, 2)``."""
        return self.matrix() @ np.array(self.points)

    def companion_path(self):
        """The companion curve's polyline, or None without one."""
        entry = self.settings[self.setting]
        return np.array(entry["companion"]) @ np.array(self.points) \
            if "companion" in entry else None

    def derived_points(self):
        """The derived points A P of the current setting (shape ``(k, 2)``), or None."""
        entry = self.settings[self.setting]
        return np.array(entry["derived"]) @ np.array(self.points) if "derived" in entry else None

    def state(self):
        """The explorer's state as plain data (for grading and saving).

        Returns
        -------
        dict
            ``kind``, ``setting``, ``points`` (list of [x, y] floats) and, for de Casteljau's
            construction, ``lam``.
        """
        state = {"kind": self.kind, "setting": self.setting,
                 "points": [[float(x), float(y)] for x, y in self.points]}
        if self.lam_values:
            state["lam"] = float(self.lam_values[self.lam_index])
        if self.frame:
            state["lam"] = float(self.lam[self.frame_index])
        if self._parameters is not None:
            state.update(self._parameters(self.curve(), np.array(self.points)))
        return state

    def describe(self):
        """What the explorer shows now, in words: the sentence the browser's caption shows.

        What is drawn (:attr:`subject`, and the construction or frame at its λ), the
        setting, every point, where the construction ends, the frame's point and
        curvature (:func:`course.widgets.browser.captions.describe`).
        """
        return captions.describe(self)

    @property
    def cursor(self):
        """The λ of de Casteljau's construction; set it to any λ in [0, 1] (to 0.01)."""
        if not self.lam_values:
            raise AttributeError("this explorer draws no construction at a λ (casteljau=False)")
        return float(self.lam_values[self.lam_index])

    @cursor.setter
    def cursor(self, value):
        if not self.lam_values:
            raise AttributeError("this explorer draws no construction at a λ (casteljau=False)")
        if not isinstance(value, (int, float, np.floating, np.integer)) or not 0 <= value <= 1:
            raise ValueError(f"the construction's λ must be a number in [0, 1]; got {value!r}")
        self.lam_index = _nearest(self.lam_values, value)

    @property
    def degree(self):
        """The number of points less one: a Bézier curve's degree n."""
        return len(self.points) - 1

    def add_point(self, coordinates=None):
        """Append a point (default: continuing the last leg by 0.6 of it); new matrices."""
        if not self.resizable:
            raise ValueError("this explorer's number of points is fixed (resizable=False)")
        points = np.array(self.points)
        if coordinates is None:
            x0, x1, y0, y1 = self.view
            coordinates = np.clip(points[-1] + 0.6 * (points[-1] - points[-2]),
                                  [x0, y0], [x1, y1])
        point = _as_rows(np.reshape(np.asarray(coordinates, dtype=float), (1, -1))
                         if np.size(coordinates) == 2 else coordinates, "coordinates", 1)
        self._resize(np.vstack([points, point[:1]]))

    def remove_point(self, index=None):
        """Remove point ``index`` (default the last); at least two points stay."""
        if not self.resizable:
            raise ValueError("this explorer's number of points is fixed (resizable=False)")
        n_points = len(self.points)
        index = n_points - 1 if index is None or index < 0 else index
        if n_points <= 2:
            raise ValueError("a curve here needs at least 2 points (degree n >= 1); add one "
                             "before removing")
        if not isinstance(index, (int, np.integer)) or not 0 <= index < n_points:
            raise ValueError(f"index must name a point, 0 <= index <= {n_points - 1}; got "
                             f"{index!r}")
        self._resize(np.delete(np.array(self.points), index, axis=0))

    def _resize(self, points):
        n_points = len(points)
        settings = self._make_settings(n_points)
        with self.hold_sync():
            self._resizing = True
            try:
                self.settings = settings
                self.points = _rows(points)
            finally:
                self._resizing = False
            self.segments = _polygon(n_points)
            self.point_roles = ["control_points"] * n_points
            self.view = self._view(points, settings)
            self._retitle()
            self.labels = _names(n_points)  # last: the page rebuilds on a change of labels

    def _retitle(self):
        """A hook for explorers whose title counts the points (the Bézier curve's degree)."""

    def _on_message(self, widget, content, buffers):
        action = content.get("action") if isinstance(content, dict) else None
        if action == "add_point":
            self.add_point()
        elif action == "remove_point" and len(self.points) > 2:
            index = content.get("index", -1)
            self.remove_point(index if isinstance(index, int) and index >= 0 else None)

    @property
    def figure(self):
        """A matplotlib picture of the current state (for slides, the gallery and print)."""
        from course.widgets.browser.static import static_figure

        return static_figure(self)

    def _repr_mimebundle_(self, **kwargs):
        """The live view, with a PNG of the current state and its description beside it.

        A front end with a widget manager shows the live SVG; a static copy (a slide
        deck, nbconvert's HTML, a viewer) shows the picture, whose ``alt`` is
        :meth:`describe`.
        """
        from course.widgets.browser.static import png_bundle

        bundle = super()._repr_mimebundle_(**kwargs)
        data, metadata = (bundle if isinstance(bundle, tuple) else (bundle, {}))
        data, metadata = dict(data), dict(metadata or {})
        picture, picture_metadata = png_bundle(self)
        data["image/png"] = picture
        data["text/plain"] = f"{self.title}. {self.description} Now: {self.describe()}"
        metadata["image/png"] = picture_metadata
        return data, metadata


#: How many λ de Casteljau's construction offers: 0, 0.01, ..., 1.
LAM_COUNT = 101


def _nearest(values, value):
    return int(np.argmin(np.abs(np.asarray(values) - float(value))))


def _polygon(n_points):
    return [[i, i + 1] for i in range(n_points - 1)]


def _names(n_points):
    return [f"P{i}" for i in range(n_points)]


def _nice_step(raw):
    """The step of one arrow key: 1, 2 or 5 times a power of ten, near ``raw``."""
    power = 10.0 ** math.floor(math.log10(raw))
    return min((m * power for m in (1, 2, 5, 10)), key=lambda s: abs(s - raw))


# --------------------------------------------------------------------------- factories

_BEZIER_POINTS = [[0.0, 0.0], [1.0, 2.2], [3.0, 2.6], [4.2, 0.4], [5.4, 1.6]]
_BSPLINE_POINTS = [[0.0, 0.0], [1.0, 2.0], [2.4, 2.4], [3.4, 0.4], [4.6, 0.2], [5.6, 2.0],
                   [6.6, 2.2]]


def bezier_explorer(points=None, lam=0.5, comb=False):
    """Bézier curve (7.4, eq. 7.11) with de Casteljau's construction at a λ slider.

    Parameters
    ----------
    points : array_like, shape (n+1, 2), optional
        The control points; the degree is n. Points can be added and removed
        (:meth:`CurveExplorer.add_point`, buttons in the page), which changes the degree.
    lam : float, optional
        Where the construction starts (:attr:`CurveExplorer.cursor`).
    comb : bool, optional
        Draw the curvature comb.
    """
    points = _as_rows(_BEZIER_POINTS if points is None else points)
    return BezierExplorer(
        {"Bézier": BezierCurve}, points, kind="bezier", comb=comb, casteljau=True, lam=lam,
        resizable=True, title=BezierExplorer.heading(len(points) - 1),
        subject=captions.bezier_subject(len(points) - 1),
        description=("A Bézier curve with its control points joined by a dashed control "
                     "polygon. At the parameter λ the construction divides every leg in the "
                     "ratio λ : 1-λ, level by level, down to the point on the curve. Drag a "
                     "point or use the λ slider; add or remove points to change the degree."))


class BezierExplorer(CurveExplorer):
    """The Bézier explorer: its title says the degree, which adding a point changes."""

    @staticmethod
    def heading(degree):
        return f"7.4 Bézier curve of degree {degree}: de Casteljau's construction"

    def _retitle(self):
        self.title = self.heading(self.degree)
        self.subject = captions.bezier_subject(self.degree)


def _bspline_parameters(curve, points):
    return {"order": int(curve.order), "knots": [float(v) for v in curve.knots]}


def bspline_explorer(points=None, orders=(2, 3, 4, 5), knots=("open-uniform", "uniform"),
                     comb=False, order=None):
    """B-spline curve (7.5, eq. 7.16-7.17): a slider over order d and knot vector.

    Each (order, knots) setting has its own precomputed matrix, so the slider switches in
    the browser without the kernel; :meth:`BSplineExplorer.set_knots` adds a knot vector
    of one's own. The focused point's stretch of curve (its d spans at most) is
    highlighted.

    Parameters
    ----------
    points : array_like, shape (n+1, 2), optional
    orders : sequence of int
        The orders d the slider offers.
    knots : str or sequence of str
        The knot vectors ("open-uniform", "uniform") the slider offers; the first is shown.
    order : int, optional
        The order shown first (default 4 if offered).
    """
    points = _as_rows(_BSPLINE_POINTS if points is None else points)
    knots = (knots,) if isinstance(knots, str) else tuple(knots)
    orders = tuple(orders) if order is None or order in orders else (*orders, order)
    first = order if order is not None else (4 if 4 in orders else orders[0])
    builds = {}
    for kind in knots:
        for d in orders:
            builds[_bspline_name(d, kind)] = (
                lambda p, d=d, kind=kind: BSplineCurve(p, order=d, knots=kind))
    return BSplineExplorer(
        builds, points, kind="bspline", comb=comb, setting_label="order d and knots",
        start=_bspline_name(first, knots[0]), parameters=_bspline_parameters,
        local_control=True, title="7.5 B-spline curve: order d and knots",
        subject=f"A B-spline curve with {len(points)} control points",
        description=(f"A B-spline curve of {len(points)} control points joined by a dashed "
                     "control polygon. A slider chooses the order d (degree d-1) and the knot "
                     "vector; the curve follows the polygon more closely for low orders. The "
                     "stretch of curve the focused point moves is highlighted."))


def _bspline_name(order, kind):
    return f"order d = {order}, {kind} knots"


class BSplineExplorer(CurveExplorer):
    """The B-spline explorer, which also takes a knot vector of one's own."""

    def set_knots(self, knots):
        """Add the setting of these knots (n + d + 1 of them fix the order d) and show it.

        Parameters
        ----------
        knots : array_like
            A non-decreasing knot vector (eq. 7.16); its length less the number of points
            is the order d.
        """
        try:
            values = np.asarray(knots, dtype=float)
        except (TypeError, ValueError):
            raise TypeError("knots must be numbers, a non-decreasing knot vector") from None
        order = values.size - len(self.points)
        if values.ndim != 1 or order < 2:
            raise ValueError(f"knots must be one row of n + d + 1 numbers with d >= 2; with "
                             f"{len(self.points)} points that is at least "
                             f"{len(self.points) + 2}; got shape {values.shape}")
        curve = BSplineCurve(np.array(self.points), order=order, knots=values)  # checks them
        name = f"order d = {order}, knots ({', '.join(f'{v:g}' for v in curve.knots)})"
        self._builds[name] = lambda p: BSplineCurve(p, order=order, knots=values)
        with self.hold_sync():
            self.settings = self._make_settings(len(self.points))
            self.setting_names = list(self.settings)
            self.setting = name


def nurbs_explorer(points=None, index=2, weights=(0.25, 0.5, 1.0, 2.0, 4.0), order=3,
                   comb=False):
    """NURBS curve with fixed weights: a slider over the weight w_index of one point."""
    points = _as_rows(_BEZIER_POINTS if points is None else points)
    if not 0 <= index < len(points):
        raise ValueError(f"index must name a control point, 0 <= index <= {len(points) - 1}; "
                         f"got {index}")
    builds = {}
    for w in weights:
        all_weights = np.ones(len(points))
        all_weights[index] = w
        builds[f"w{index} = {w:g}"] = (
            lambda p, ws=all_weights: NURBSCurve(p, ws, order=order))
    return CurveExplorer(
        builds, points, kind="nurbs", comb=comb, setting_label=f"weight w{index}",
        start=f"w{index} = {1.0 if 1.0 in weights else weights[0]:g}",
        title=f"NURBS curve of order {order}: the weight of P{index}",
        subject=f"A NURBS curve of order {order} with {len(points)} control points",
        description=(f"A rational B-spline curve of order {order}; the slider sets the weight "
                     f"of P{index} (the others are 1). A larger weight pulls the curve towards "
                     "that point."))


def hermite_explorer(points=None, tangents=None, comb=False):
    """Hermite spline (7.3.2, eq. 7.10) with draggable tangent handles.

    The handle of P_k sits at P_k + DP_k / 3 (for a single segment, the Bézier point of
    the same cubic) and is named so, so the curve stays linear in all 2(n+1) points: DP_k
    is three times the handle's offset from P_k. ``explorer.points`` holds P_0 ... P_n,
    then the n+1 handles; :meth:`~CurveExplorer.state`
    reports ``points`` (the P_k only), ``tangents`` (the DP_k) and ``handles`` (all).
    """
    points = _as_rows([[0.0, 0.0], [2.0, 1.5], [4.5, 0.5]] if points is None else points)
    n1 = len(points)
    tangents = (cardinal_tangents(points) if tangents is None
                else _as_rows(tangents, "tangents", minimum=n1))
    if len(tangents) != n1:
        raise ValueError(f"tangents must have one row per point ({n1}); got {len(tangents)}")
    handles = np.vstack([points, points + np.asarray(tangents) / 3.0])

    def build(p):
        return HermiteSpline(p[:n1], 3.0 * (p[n1:] - p[:n1]))

    def parameters(curve, p):
        return {"points": _rows(p[:n1]), "tangents": _rows(3.0 * (p[n1:] - p[:n1])),
                "handles": _rows(p)}

    return CurveExplorer(
        {"Hermite": build}, handles, kind="hermite", comb=comb, handles=n1,
        parameters=parameters,
        labels=[f"P{k}" for k in range(n1)] + [f"P{k} + DP{k}/3" for k in range(n1)],
        segments=[[k, n1 + k] for k in range(n1)],
        title="7.3.2 Hermite spline: points and tangents",
        subject=f"A Hermite spline through {n1} points, each with a tangent handle",
        description=(f"A Hermite spline through {n1} points. Each point P_k has a handle at "
                     "P_k + DP_k/3 on its tangent, joined to it by a dashed line: the tangent "
                     "DP_k is three times the handle's offset from P_k. Drag a point or a "
                     "handle."))


def catmull_rom_explorer(points=None, tensions=(0.0, 0.25, 0.5, 0.75), comb=False):
    """Cardinal (Catmull–Rom at tension 0) spline: a slider over the tension."""
    points = _as_rows([[0.0, 0.0], [1.0, 2.0], [2.6, 1.0], [4.0, 2.4], [5.0, 0.4]]
                      if points is None else points)
    builds = {f"tension {t:g}" + (" (Catmull–Rom)" if t == 0 else ""):
              (lambda p, t=t: HermiteSpline(p, cardinal_tangents(p, tension=t)))
              for t in tensions}
    return CurveExplorer(
        builds, points, kind="cardinal", comb=comb, setting_label="tension", segments=[],
        title="Cardinal spline: Catmull–Rom and its tension",
        subject=f"A cardinal spline through {len(points)} points",
        description=(f"A cardinal spline through {len(points)} points, its tangents made from "
                     "the neighbouring points. At tension 0 it is the Catmull–Rom spline; a "
                     "larger tension shortens the tangents."))


def natural_spline_explorer(points=None, comb=False):
    """Natural cubic spline (7.3.1, eq. 7.1-7.2) through the points, uniform parameters."""
    points = _as_rows([[0.0, 0.0], [1.0, 1.8], [2.5, 0.6], [3.6, 2.2], [5.0, 1.0]]
                      if points is None else points)
    return CurveExplorer(
        {"uniform parameters": NaturalSpline}, points, kind="natural", comb=comb,
        segments=[], ghost=True, parameters=lambda curve, p: {"parametrization": "uniform"},
        title="7.3.1 Natural spline: move one point, the whole curve moves",
        subject=f"A natural cubic spline through {len(points)} points",
        description=(f"A natural cubic spline through {len(points)} points, with zero second "
                     "derivative at both ends. Moving one point changes every segment."))


def interpolating_vs_approximating(points=None):
    """7.2.1: the same points, a natural spline through them and a Bézier curve near them."""
    points = _as_rows([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.5, 0.5], [6.0, 1.5]]
                      if points is None else points)
    return CurveExplorer(
        {"natural spline and Bézier curve": NaturalSpline}, points, kind="interpolating",
        companion=BezierCurve,
        title="7.2.1 Interpolating (natural spline) and approximating (Bézier) curves",
        subject=(f"A natural spline through {len(points)} points and the Bézier curve of "
                 "the same points"),
        description=(f"Two curves of the same {len(points)} points, joined by a dashed control "
                     "graph: the natural spline (blue) passes through every point, the Bézier "
                     "curve (green) only through the first and the last, and leans towards "
                     "the others."))


def join_explorer(points=None, comb=True):
    """Two cubic Bézier pieces sharing P_3 = Q_0, the class of their join, a curvature comb.

    The chain on [0, 2] (the second piece's parameter is λ - 1) is linear in the seven
    points P_0 ... P_3, Q_1 ... Q_3. The comb shows what the class says: a jump in the
    comb's height at the joint is a join that is not G2. The class (C0, G1, C1, C2) is
    computed by the kernel (:func:`course.geometry.join_continuity`) when the points arrive.
    """
    points = _as_rows([[0.0, 0.0], [1.0, 2.0], [2.5, 2.0], [3.0, 0.5], [4.0, 1.5],
                       [5.0, 1.0], [6.0, 0.0]] if points is None else points, minimum=7)
    if len(points) != 7:
        raise ValueError("points must be 7 plane points: P_0 ... P_3, then Q_1 ... Q_3 "
                         f"(Q_0 = P_3 is shared); got {len(points)}")

    def build(p):
        return piecewise_from_bezier([p[:4], p[3:]])

    def status(curve):
        found = join_continuity(curve)[0]
        return f"The join at P3 = Q0 is {found.join_class} ({found})."

    return CurveExplorer(
        {"two cubic pieces": build}, points, kind="join", comb=comb, status=status,
        labels=["P0", "P1", "P2", "P3 = Q0", "Q1", "Q2", "Q3"],
        title="Beyond the chapter: the join of two cubic Bézier pieces",
        subject="Two cubic Bézier pieces joined at P3 = Q0",
        description=("Two cubic Bézier curves meet at the shared point P3 = Q0; their control "
                     "polygons are dashed. The teeth of the curvature comb show the curvature "
                     "along the chain: a step at the joint means the curvature jumps there."))


def frame_explorer(points=None, order=4):
    """The Frenet frame of a plane B-spline curve at a λ slider, with its osculating circle.

    At C(λ) the unit tangent is T = C′/|C′| and the unit normal N is T turned by a
    quarter turn; the signed curvature is κ = (x′y″ - y′x″) / |C′|³ and the osculating
    circle, of radius 1/|κ|, has its centre at C + N/κ. All three come from M, M′ and M″
    in the browser, so they follow a dragged point in the same frame.
    """
    points = _as_rows(_BSPLINE_POINTS if points is None else points)
    return CurveExplorer(
        {f"order d = {order}": lambda p: BSplineCurve(p, order=order)}, points, kind="frame",
        frame=True, title="Beyond the chapter: the Frenet frame and the osculating circle",
        subject=f"A B-spline curve of order {order} with {len(points)} control points",
        description=("A B-spline curve with, at the parameter λ chosen by the slider, its unit "
                     "tangent T and unit normal N drawn as arrows from the point on the curve, "
                     "and the osculating circle, whose radius is 1 over the curvature."))
