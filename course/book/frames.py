"""Static explorers: the frames of one explorer's most telling control, rendered in the kernel.

While ``python -m course book --execute`` runs a lesson, :func:`install` hooks IPython's
``post_run_cell`` event. When a cell's value is an explorer (an object of
:mod:`course.widgets`), the hook sets that explorer's most telling control (see
:data:`SWEEPS`) to a few values, one after the other, saves ``explorer.figure`` after each
(the callbacks run synchronously, so the figure shows that value at once), puts the control
back where the lesson left it, and displays the frames as one output of the MIME type
:data:`MIME`. The builder (:mod:`course.book.site`) turns that output into an HTML slider
over the images.

A browser-drawn explorer (:mod:`course.widgets.browser`) needs no pictures: its output of
type :data:`MIME` carries ``html``, the explorer itself (:func:`embedded_explorer`: the ES
module and the matrices of every setting written into the page), which drags on the
website as in a notebook, with no kernel and no request.

Which control, per explorer (an explorer not listed gets its first slider):

======================================  ==============================================
explorer                                control swept
======================================  ==============================================
Bézier (de Casteljau)                   λ, 0 to 1
B-spline                                the order d; in a cell about *local control*,
                                        the y coordinate of one control point instead
natural spline, interpolating vs        the y coordinate of one control point (moving
approximating                           one point moves the whole natural spline)
Hermite                                 the length of the selected tangent
basis functions                         the B-spline order d
Bézier surface                          the height z of an inner control point P_{1,1}
Koch, Sierpiński, Apollonian, tree      the depth
Mandelbrot                              the zoom, by factors of 4
fern                                    the number of points
mountain, terrain                       the roughness
Julia                                   the real part of c
any other explorer of control points    the y coordinate of one control point
NURBS                                   the weight w_i of an inner control point
knot insertion                          the number of knots inserted (0 to 6)
======================================  ==============================================
"""

import base64
import html
import io
import json
import uuid

import numpy as np

#: The MIME type of a static explorer's frames in a cell's outputs.
MIME = "application/vnd.curves-course.static-explorer+json"

#: Resolution of the frames (dots per inch of the explorer's figure size).
DPI = 80

#: At most this many bytes of images per explorer (the site's rule is 400 KB).
BUDGET = 380_000

#: Explorer class -> (control attribute, label, values(explorer, slider) or None).
#: ``None`` values: every step of an integer slider (at most MAX_FRAMES of them).
MAX_FRAMES = 11


def _linspace(count):
    return lambda explorer, slider: list(np.linspace(slider.min, slider.max, count))


def _int_range(lo=None, hi=None):
    def values(explorer, slider):
        start = slider.min if lo is None else max(lo, slider.min)
        stop = slider.max if hi is None else min(hi, slider.max)
        return list(range(int(start), int(stop) + 1))
    return values


def _zoom(explorer, slider):
    return [float(slider.value) * 4.0 ** k for k in range(8)]


def _options(explorer, slider):
    return list(slider.options)


SWEEPS = {
    "BezierExplorer": ("lam", "λ", _linspace(11)),
    "BSplineExplorer": ("order", "order d", _int_range()),
    "BasisExplorer": ("order", "order d", _int_range()),
    "HermiteExplorer": ("length", "tangent length |T_i|", _linspace(9)),
    "KochExplorer": ("depth", "depth", _int_range(0, 6)),
    "SierpinskiExplorer": ("depth", "depth", _int_range(0, 7)),
    "ApollonianExplorer": ("depth", "depth", _int_range(0, 6)),
    "TreeExplorer": ("depth", "depth", _int_range(1, 10)),
    "MandelbrotExplorer": ("zoom", "zoom", _zoom),
    "FernExplorer": ("n_points", "points", _options),
    "MountainExplorer": ("roughness", "roughness", _linspace(10)),
    "TerrainExplorer": ("roughness", "roughness", _linspace(8)),
    "JuliaExplorer": ("c_re", "Re c", _linspace(9)),
    "SurfaceExplorer": ("z", "height of the chosen P_ij", _linspace(9)),
    "CanonicalExplorer": ("y", "y of P3", _linspace(9)),
    "OffsetExplorer": ("distance", "offset distance d", _linspace(9)),
}

#: Explorers whose telling control is a moved control point.
POINT_SWEEPS = {"NaturalSplineExplorer", "InterpolatingVsApproximating"}


def _label(value):
    if isinstance(value, (int, np.integer)):
        return f"{int(value):,}"
    value = float(value)
    if value.is_integer() and abs(value) < 1e6:
        return f"{int(value)}"
    return f"{value:.3g}"


def _encode(figure, dpi):
    """The figure as the smaller of a 128-colour PNG and a JPEG: (mime, bytes)."""
    from PIL import Image

    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi, facecolor="white")
    image = Image.open(io.BytesIO(buffer.getvalue())).convert("RGB")
    png = io.BytesIO()
    # method 0 is median cut (the name Image.Quantize.MEDIANCUT is Pillow 9.1 or newer)
    image.quantize(colors=128, method=0).save(png, format="png", optimize=True)
    jpeg = io.BytesIO()
    image.save(jpeg, format="jpeg", quality=80, optimize=True)
    png, jpeg = png.getvalue(), jpeg.getvalue()
    return ("image/png", png) if len(png) <= 1.15 * len(jpeg) else ("image/jpeg", jpeg)


def _sliders(controls):
    """Every slider among the controls (boxes opened), in layout order."""
    import ipywidgets as widgets

    found = []
    for control in controls:
        if isinstance(control, widgets.Box):
            found += _sliders(control.children)
        elif isinstance(control, (widgets.IntSlider, widgets.FloatSlider,
                                  widgets.FloatLogSlider, widgets.SelectionSlider)):
            found.append(control)
    return found


def _point_plan(explorer):
    """Sweep the y coordinate of one control point (the selected one, else a middle one)."""
    if explorer.index.value > 0:
        i = explorer.index.value
    else:
        i = len(explorer.points) // 2
    y0 = float(explorer.points[i, 1])
    half = 0.25 * (explorer.y.max - explorer.y.min)
    values = [float(np.clip(y0 + d, explorer.y.min, explorer.y.max))
              for d in np.linspace(-half, half, 9)]
    start = explorer.index.value

    def setter(value):
        if explorer.index.value != i:
            explorer.index.value = i
        explorer.y.value = value

    def restore():
        explorer.move_point(i, explorer.points[i, :1].tolist() + [y0], redraw=False)
        explorer.index.value = start

    return f"y of the control point P_{i}", values, setter, restore, values.index(
        min(values, key=lambda v: abs(v - y0)))


def _weight_plan(explorer):
    """Sweep the weight w_i of the selected control point (a middle one if P_0 is selected)."""
    start = explorer.index.value
    i = start if start > 0 else len(explorer.points) // 2
    explorer.index.value = i
    slider = explorer.weight
    w0 = float(slider.value)
    values = [float(v) for v in slider.base ** np.linspace(slider.min, slider.max, 9)]

    def setter(value):
        slider.value = value

    def restore():
        slider.value = w0
        explorer.index.value = start

    return (f"weight w_{i}", values, setter, restore,
            int(np.argmin([abs(np.log(v) - np.log(w0)) for v in values])))


def _insertion_plan(explorer):
    """Insert 0, 1, ..., 6 knots (the first where the slider stands, then spread out)."""
    lo, hi = explorer.knot.min, explorer.knot.max
    where = [explorer.knot.value] + [lo + f * (hi - lo) for f in (0.62, 0.2, 0.8, 0.5, 0.1)]
    values = list(range(len(where) + 1))

    def setter(count):
        explorer.start_again()
        for knot in where[:count]:
            explorer.insert_at(knot)

    return "knots inserted", values, setter, explorer.start_again, 0


def _surface_plan(explorer):
    i = min(1, explorer.row.max)
    j = min(1, explorer.col.max)
    start = (explorer.row.value, explorer.col.value)
    explorer.row.value, explorer.col.value = i, j
    z0 = float(explorer.z.value)
    values = list(np.linspace(explorer.z.min, explorer.z.max, 9))

    def setter(value):
        explorer.z.value = value

    def restore():
        explorer.z.value = z0
        explorer.row.value, explorer.col.value = start

    return (f"height z of P_{{{i},{j}}}", values, setter, restore,
            int(np.argmin([abs(v - z0) for v in values])))


def _slider_plan(slider, label, values):
    start = slider.value
    if not values:
        values = [start]

    def setter(value):
        slider.value = value

    def restore():
        slider.value = start

    try:
        initial = values.index(start)
    except ValueError:
        initial = int(np.argmin([abs(float(v) - float(start)) for v in values])) \
            if not isinstance(start, str) else 0
    return label, values, setter, restore, initial


def plan(explorer, local_control=False, slider_index=0):
    """Return ``(label, values, set_value, restore, initial)`` for an explorer's sweep.

    Parameters
    ----------
    explorer : course.widgets.Explorer
    local_control : bool
        The lesson cell is about local control: a B-spline explorer then sweeps one
        control point instead of its order.
    """
    from course.widgets import PointsExplorer

    name = type(explorer).__name__
    points = isinstance(explorer, PointsExplorer) and getattr(explorer, "y", None) is not None
    if points and (name in POINT_SWEEPS or local_control or (
            name not in SWEEPS and name not in ("NURBSExplorer", "KnotInsertionExplorer"))):
        return _point_plan(explorer)
    if name == "BezierSurfaceExplorer":
        return _surface_plan(explorer)
    if name == "NURBSExplorer" and hasattr(explorer, "weight"):
        return _weight_plan(explorer)
    if name == "KnotInsertionExplorer" and hasattr(explorer, "start_again"):
        return _insertion_plan(explorer)
    if name in SWEEPS:
        attribute, label, values = SWEEPS[name]
        slider = getattr(explorer, attribute)
    else:
        sliders = _sliders(explorer.controls)
        if len(sliders) <= slider_index:
            raise ValueError(f"{name} has no slider whose sweep changes the picture")
        slider = sliders[slider_index]
        label = slider.description or "value"
        values = None
    if values is None:
        values = _linspace(9) if not hasattr(slider, "options") else _options
        import ipywidgets as widgets

        if isinstance(slider, widgets.IntSlider):
            values = _int_range()
    values = values(explorer, slider)
    if len(values) > MAX_FRAMES:
        keep = np.unique(np.linspace(0, len(values) - 1, MAX_FRAMES).round().astype(int))
        values = [values[k] for k in keep]
    if isinstance(values[0], (float, np.floating)):
        values = [float(v) for v in values]
    return _slider_plan(slider, label, values)


def render(explorer, local_control=False, dpi=DPI, budget=BUDGET):
    """Render the sweep of an explorer; return the payload of a :data:`MIME` output.

    The explorer is left as it was (every control back at its starting value). Frames
    that together would exceed ``budget`` bytes are rendered again at a lower resolution.
    An explorer not in :data:`SWEEPS` whose first slider leaves the picture unchanged is
    swept over its next slider.
    """
    for slider_index in range(64):
        payload = _render(explorer, local_control, dpi, budget, slider_index)
        known = type(explorer).__name__ in SWEEPS or "P_" in payload["control"] \
            or type(explorer).__name__ in ("KnotInsertionExplorer", "BezierSurfaceExplorer")
        if known or len({frame["data"] for frame in payload["frames"]}) > 1:
            return payload
    return payload


def _render(explorer, local_control, dpi, budget, slider_index):
    label, values, setter, restore, initial = plan(explorer, local_control, slider_index)
    explorer.redraw = lambda: None  # each frame is saved once, by _encode
    frames, error = [], None
    try:
        scale = 1.0
        for _ in range(4):
            frames = []
            for value in values:
                setter(value)
                if explorer.error is not None:
                    error = explorer.error
                frames.append(_encode(explorer.figure, dpi * scale))
            if sum(len(data) for _, data in frames) <= budget:
                break
            scale *= 0.8
    finally:
        restore()
        del explorer.redraw
        explorer.redraw()
    return {"title": explorer.title or type(explorer).__name__, "control": label,
            "labels": [_label(v) for v in values], "initial": int(initial),
            "explorer": type(explorer).__name__, "error": error,
            "frames": [{"mime": mime, "data": base64.b64encode(data).decode("ascii")}
                       for mime, data in frames]}


#: Runs an embedded browser-drawn explorer: a stand-in for anywidget's model (get, set, on,
#: off, save_changes over the state written into the page), and the ES module imported from
#: a blob: URL made from its inlined source, so the page needs no kernel and no request.
_EMBED_SCRIPT = """
const root = document.getElementById(%(id)s);
const state = JSON.parse(document.getElementById(%(state_id)s).textContent);
const listeners = {};
const model = {
  get: (key) => state[key],
  set: (key, value) => {
    state[key] = value;
    for (const listener of (listeners["change:" + key] || []).slice()) listener();
  },
  on: (event, listener) => { (listeners[event] = listeners[event] || []).push(listener); },
  off: (event, listener) => {
    listeners[event] = (listeners[event] || []).filter((other) => other !== listener);
  },
  save_changes: () => {},
};
const url = URL.createObjectURL(new Blob([%(source)s], {type: "text/javascript"}));
const explorer = await import(url);
URL.revokeObjectURL(url);
explorer.default.render({model, el: root});
"""


def _script_json(value):
    """JSON that is safe inside a ``<script>`` element (no ``</script>`` can appear)."""
    return json.dumps(value, ensure_ascii=True).replace("<", "\\u003c")


def embedded_explorer(explorer):
    """The HTML of a browser-drawn explorer that runs with no kernel (the website's).

    Parameters
    ----------
    explorer : CurveExplorer or CubicExplorer (of course.widgets.browser)
        Its current state (points, every setting's matrices, theme) is written into the
        page with its ES module (``explorer.js``, or ``canonical.js``); the slider over
        settings switches between the precomputed matrices and the points drag as in a
        notebook, with no kernel.

    Returns
    -------
    str
        A ``<div>`` and two ``<script>`` elements (the state as JSON, and a module script).
    """
    from course.widgets.browser import ESM
    from course.widgets.browser.canonical import ESM as CUBIC_ESM
    from course.widgets.browser.canonical import CubicExplorer

    module = CUBIC_ESM if isinstance(explorer, CubicExplorer) else ESM
    state = {key: value for key, value in explorer.get_state().items()
             if not key.startswith("_") and key not in ("layout", "tabbable", "tooltip")}
    state["status"] = ""  # computed by a kernel, which the website does not have
    ident = "course-explorer-" + uuid.uuid4().hex[:12]
    script = _EMBED_SCRIPT % {"id": json.dumps(ident), "state_id": json.dumps(ident + "-state"),
                              "source": _script_json(module)}
    return (f'<div class="course-embedded-explorer" id="{ident}" '
            f'data-explorer="{html.escape(type(explorer).__name__)}"></div>\n'
            f'<script type="application/json" id="{ident}-state">{_script_json(state)}'
            f'</script>\n<script type="module">{script}</script>')


def install(shell, local_control_cells=()):
    """Hook ``shell`` so that every cell whose value is an explorer also shows its frames.

    Parameters
    ----------
    shell : IPython.core.interactiveshell.InteractiveShell
    local_control_cells : collection of str
        Sources of the cells that are about local control (see :func:`plan`).
    """
    from IPython.display import display

    from course.widgets import Explorer
    from course.widgets.browser import CurveExplorer
    from course.widgets.browser.canonical import CubicExplorer

    local = set(local_control_cells)

    def after(result):
        value = getattr(result, "result", None)
        if isinstance(value, (CurveExplorer, CubicExplorer)):
            display({MIME: {"html": embedded_explorer(value), "title": value.title,
                            "explorer": type(value).__name__}}, raw=True)
        elif isinstance(value, Explorer):
            source = getattr(result.info, "raw_cell", "") or ""
            try:
                payload = render(value, local_control=source in local)
            except Exception as error:  # noqa: BLE001 - reported by the builder
                payload = {"failed": f"{type(value).__name__}: {type(error).__name__}: {error}"}
            display({MIME: payload}, raw=True)

    shell.events.register("post_run_cell", after)
    return after
