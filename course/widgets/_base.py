"""What every explorer shares: the backend, the figure built once, errors shown, redraws.

An explorer builds its figure once, keeps the artists that :mod:`course.plotting`
returned, and on every change only moves them. How the figure reaches the student depends
on matplotlib's backend (:func:`backend_mode`):

* ``"ipympl"`` (``%matplotlib widget``): the figure is made inside ``plt.ioff()`` (so it is
  not shown twice) and its canvas, itself a widget, sits in the layout; updates call
  ``canvas.draw_idle()``. Points move with the sliders and the keyboard, as inline: the
  curve explorers that drag are drawn by the browser (:mod:`course.widgets.browser`).
* ``"inline"``: the figure is a plain :class:`~matplotlib.figure.Figure` (never registered
  with pyplot, so the inline backend does not print it again at the end of the cell) shown
  as a PNG in an ``Output`` widget; every update replaces that image in one step (no
  flicker, no stale picture). The PNG has twice the pixels of the figure's nominal size
  and is shown at that size (sharp on high-density screens), and it is drawn by a
  :class:`~course.widgets._frames.FrameRenderer`: axes, ticks, titles and legends once,
  only the moving artists on each update.
* ``"static"`` (Agg and any other backend; tests, the gallery and the benchmarks): the same
  plain figure on an Agg canvas; updates call ``canvas.draw_idle()``, which on Agg draws at
  once.

Errors raised while handling a change (a knot vector that decreases, say) are caught and
shown in the explorer's status line, in the words of the course's ValueError, instead of
vanishing into the widget machinery.
"""

import base64
import html
import io
from types import SimpleNamespace

import numpy as np

__all__ = ["Explorer", "PointsExplorer", "SnapEchoes", "backend_mode", "new_figure"]

_INLINE = ("module://matplotlib_inline.backend_inline", "inline")
_IPYMPL = ("module://ipympl.backend_nbagg", "ipympl", "widget")


def backend_mode(backend=None):
    """Return ``"ipympl"``, ``"inline"`` or ``"static"`` for a matplotlib backend name.

    Parameters
    ----------
    backend : str, optional
        A backend name; default ``matplotlib.get_backend()``. The mode names themselves
        are accepted too.
    """
    if backend is None:
        import matplotlib

        backend = matplotlib.get_backend()
    name = str(backend).lower()
    if name in ("ipympl", "inline", "static"):
        return name
    if name in _IPYMPL:
        return "ipympl"
    if name in _INLINE:
        return "inline"
    return "static"


def new_figure(mode, figsize):
    """A figure for an explorer: pyplot's under ipympl (its canvas is a widget), else plain.

    Inline, the figure has ``SCALE`` (2) times the nominal 100 dpi: its PNG is shown at the
    nominal size (see :mod:`course.widgets._frames`).
    """
    from course.plotting.styles import use_course_style

    use_course_style()  # the course's type sizes, as in the lessons and the gallery
    if mode == "ipympl":
        import matplotlib.pyplot as plt

        with plt.ioff():
            figure = plt.figure(figsize=figsize, layout="constrained")
        canvas = figure.canvas
        for name, value in (("header_visible", False), ("footer_visible", False),
                            ("resizable", False)):
            if hasattr(canvas, name):
                setattr(canvas, name, value)
        return figure
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    options = {}
    if mode == "inline":
        from course.widgets._frames import CSS_DPI, SCALE

        options["dpi"] = CSS_DPI * SCALE
    figure = Figure(figsize=figsize, layout="constrained", **options)
    FigureCanvasAgg(figure)
    return figure


def _png_bytes(figure):
    """The figure as the bytes of a PNG."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=figure.dpi, facecolor="white")
    return buffer.getvalue()


def _png_output(figure, png=None, metadata=None):
    """The figure (or the PNG bytes ``png`` of it) as one nbformat ``display_data`` output.

    ``metadata`` is the ``image/png`` entry's (e.g. the size it is shown at).
    """
    data = base64.b64encode(_png_bytes(figure) if png is None else png).decode("ascii")
    return {"output_type": "display_data",
            "metadata": {"image/png": dict(metadata)} if metadata else {},
            "data": {"image/png": data, "text/plain": f"<{type(figure).__name__}>"}}


#: Under ipympl a snapshot costs a PNG of its own, so it is refreshed only once the figure
#: has been still for this long (seconds); inline, every redraw makes that PNG anyway.
SNAPSHOT_INTERVAL = 1.0


class Explorer:
    """Base of the explorers: a figure, widgets, a status line, an output area.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        Built once; updates only move its artists.
    artists : types.SimpleNamespace
        What the :mod:`course.plotting` functions returned, by role.
    output : ipywidgets.Output
        Where the figure is shown under the inline backend.
    status : ipywidgets.HTML
        The status line: the error message of the last failed change, else empty.
    error : str or None
        The same message as plain text (None when the last change worked).
    mode : str
        ``"ipympl"``, ``"inline"`` or ``"static"`` (see :func:`backend_mode`).
    redraws : int
        How many times the figure was redrawn.
    frame_renderer : course.widgets._frames.FrameRenderer or None
        Inline, what draws the pictures (its ``backgrounds`` counts the full draws); else
        None.
    controls : list of ipywidgets.Widget
        The controls, in layout order.
    """

    title = ""

    def __init__(self, figsize=(7.0, 4.8), backend=None):
        import ipywidgets as widgets

        self.mode = backend_mode(backend)
        self.figure = new_figure(self.mode, figsize)
        self.output = widgets.Output()
        self.status = widgets.HTML(value="")
        self.error = None
        self.artists = SimpleNamespace()
        self.controls = []
        self.redraws = 0
        self.frame_renderer = None
        self._png = None  # inline: the PNG of the last frame
        if self.mode == "inline":
            from course.widgets._frames import FrameRenderer

            self.frame_renderer = FrameRenderer(self.figure)
        self._muted = 0
        self._widget = None
        self._snapshot_id = None  # the widget model id the saved picture is filed under
        self._snapshot_timer = None

    # ------------------------------------------------------------------ display

    def redraw(self):
        """Show the current state: ``draw_idle`` on a live canvas, a new PNG inline."""
        self.redraws += 1
        if self.mode == "inline":
            png = self._png = self.frame_renderer.png()
            self.output.outputs = (_png_output(self.figure, png, self._png_metadata()),)
            self._refresh_snapshot(png)
        else:
            self.figure.canvas.draw_idle()
            if self._snapshot_id is not None:
                self._schedule_snapshot()

    def _png_metadata(self):
        """How the picture is shown: inline at the figure's nominal size, else as it is."""
        if self.mode != "inline":
            return None
        from course.widgets._frames import display_metadata

        return display_metadata(self.figure)

    def _schedule_snapshot(self):
        """Refresh the snapshot once the figure has been still for SNAPSHOT_INTERVAL."""
        if self._snapshot_timer is None:
            timer = self.figure.canvas.new_timer(interval=int(SNAPSHOT_INTERVAL * 1000))
            timer.single_shot = True
            timer.add_callback(self._refresh_snapshot)
            self._snapshot_timer = timer
        self._snapshot_timer.stop()
        self._snapshot_timer.start()

    def _refresh_snapshot(self, png=None):
        """Keep the latest picture for the saved notebook (:mod:`course.saved_notebooks`).

        Nothing happens before the explorer is displayed in a notebook, and a picture that
        cannot be written (a read-only runtime folder) costs the student nothing but the
        saved picture's freshness.
        """
        if self._snapshot_id is None:
            return
        from course.saved_notebooks import write_snapshot

        try:
            write_snapshot(self._snapshot_id, _png_bytes(self.figure) if png is None else png)
        except OSError:
            self._snapshot_id = None

    def _finish(self):
        """Call at the end of ``__init__``: lay the figure out once, show the first picture.

        The constrained layout is computed here and then frozen: re-running it on every
        redraw would cost about 40 % of each update, for axes that do not move. Changes
        that resize decorations (a legend with more entries) call :meth:`relayout`.
        """
        self._layout = self.figure.get_layout_engine()
        self.relayout()
        try:
            self.figure.set_layout_engine("none")
        except RuntimeError:  # e.g. a colour bar ties the figure to its engine
            self._layout = None
        if self.mode == "inline":
            self.redraw()

    def relayout(self):
        """Run the figure's layout once more (after a change in its decorations)."""
        layout = getattr(self, "_layout", None)
        if layout is not None:
            layout.execute(self.figure)
        if self.frame_renderer is not None:
            self.frame_renderer.invalidate()

    @property
    def widget(self):
        """The layout: the controls, the status line and the figure."""
        if self._widget is None:
            import ipywidgets as widgets

            view = self.figure.canvas if self.mode == "ipympl" else self.output
            if self.mode == "static":  # a picture of the current state, for completeness
                self.output.outputs = (_png_output(self.figure),)
            rows = [widgets.HTML(f"<b>{html.escape(self.title)}</b>")] if self.title else []
            rows += [widgets.VBox(self.controls), self.status, view]
            self._widget = widgets.VBox(rows)
        return self._widget

    def _ipython_display_(self):
        """Show the live widget, with a PNG of the figure beside it in the same output.

        A front end with a widget manager (JupyterLab, Voilà) renders the live view; a
        static copy of the notebook (nbconvert's HTML and slides, a notebook viewer)
        shows the picture instead. From then on every redraw also keeps the latest
        picture where the Jupyter server finds it when the notebook is saved, so that the
        lesson opened again without a kernel shows the figure, not a missing widget
        (:mod:`course.saved_notebooks`).
        """
        from IPython.display import display

        bundle = self.widget._repr_mimebundle_()
        data = dict(bundle[0] if isinstance(bundle, tuple) else bundle)
        png = self._png if self.mode == "inline" and self._png is not None \
            else _png_bytes(self.figure)
        picture = _png_output(self.figure, png, self._png_metadata())
        data["image/png"] = picture["data"]["image/png"]
        if picture["metadata"]:
            display(data, metadata=picture["metadata"], raw=True)
        else:
            display(data, raw=True)
        self._snapshot_id = self.widget.model_id
        self._refresh_snapshot(png)

    def close(self):
        """Release the figure."""
        if self.mode == "ipympl":
            import matplotlib.pyplot as plt

            plt.close(self.figure)

    # ------------------------------------------------------------------ callbacks

    def _observe(self, widget, handler, names="value"):
        """Run ``handler(change)`` when ``widget`` changes, with errors shown, not lost.

        A float slider's value that is only the browser rounding what the kernel set
        (see :class:`SnapEchoes`) runs nothing.
        """
        echoes = SnapEchoes(widget) if SnapEchoes.applies(widget, names) else None

        def run(change):
            if echoes is not None:
                if self._muted:  # the explorer itself is setting the slider
                    echoes.sent(change["new"])
                    return
                if echoes.is_echo(change["old"], change["new"]):
                    return
            self._run(handler, change)

        widget.observe(run, names=names)

    def _run(self, handler, *args):
        if self._muted:
            return None
        try:
            result = handler(*args)
        except Exception as error:  # noqa: BLE001 - shown to the student, see _fail
            self._fail(error)
            return None
        self._ok()
        return result

    def _fail(self, error):
        self.error = f"{type(error).__name__}: {error}"
        self.status.value = ("<span style='color:#D55E00'>&#9888; "
                             f"{html.escape(self.error)}</span>")

    def _ok(self):
        if self.error is not None:
            self.error = None
            self.status.value = ""

    class _Mute:
        def __init__(self, explorer):
            self.explorer = explorer

        def __enter__(self):
            self.explorer._muted += 1

        def __exit__(self, *exc):
            self.explorer._muted -= 1

    def muted(self):
        """A context in which setting widget values runs no handler (to sync sliders)."""
        return Explorer._Mute(self)


class SnapEchoes:
    """The values a browser's float slider sends back after the kernel set it off its grid.

    A slider in the browser (noUiSlider, in every ipywidgets front end) can only stand on
    the grid ``min + j * step``. Given a value off that grid (a coordinate a drag
    produced, a point typed in a cell, a tangent's angle), it snaps to the nearest grid
    value, and a slider with ``continuous_update=True`` sends that value back, once per
    value received. Taken as a move, the echo shifts a control point by up to half a
    step the moment the explorer is shown; during a drag, late echoes of earlier motions
    pull the point back to where it was. The student cannot cause either: from the
    snapped position the smallest move is a whole step.

    So a change is an echo when its value is the old value snapped to the grid, or the
    snap of a value the explorer set and whose echo has not come back yet (echoes
    arrive in the order the values were sent).

    Parameters
    ----------
    slider : ipywidgets.FloatSlider
    """

    def __init__(self, slider, pending=256):
        from collections import deque

        self.slider = slider
        self.pending = deque(maxlen=pending)

    @staticmethod
    def applies(widget, names):
        from ipywidgets import FloatSlider

        return isinstance(widget, FloatSlider) and names == "value"

    def snap(self, value):
        """``value`` on the slider's grid, as the browser shows it."""
        step = self.slider.step
        if not step:
            return float(value)
        lo = self.slider.min
        return lo + round((float(value) - lo) / step) * step

    def _same(self, a, b):
        return abs(a - b) <= 1e-6 * (self.slider.step or 0.0)

    def sent(self, value):
        """The kernel set ``value``: expect the snapped value back if it is off the grid."""
        snapped = self.snap(value)
        if not self._same(snapped, float(value)):
            self.pending.append(snapped)

    def is_echo(self, old, new):
        """True if the change ``old -> new`` is a browser's echo (and consume it)."""
        new = float(new)
        if not self.slider.step:
            return False
        for j, value in enumerate(self.pending):
            if self._same(new, value):
                for _ in range(j + 1):
                    self.pending.popleft()
                return True
        return new != float(old) and self._same(new, self.snap(old))


def _fit_range(slider, value):
    """Widen a float slider's range, if needed, so that it can show ``value``."""
    value = float(value)
    if value < slider.min:
        slider.min = value
    if value > slider.max:
        slider.max = value


class GridPointSliders:
    """The x, y and z sliders of the chosen point (``row``, ``col``) of a net of control
    points ``grid``, for the surface explorers: a slider moves the point
    (``move_point(i, j, point)``), and choosing another point sets the sliders to it."""

    def _on_coordinate(self, k, value):
        i, j = self.row.value, self.col.value
        point = self.grid[i, j].copy()
        point[k] = value
        self.move_point(i, j, point)

    def _sync_sliders(self):
        point = self.grid[self.row.value, self.col.value]
        with self.muted():
            for slider, value in zip((self.x, self.y, self.z), point):
                _fit_range(slider, value)
                slider.value = float(value)


class PointsExplorer(Explorer):
    """An explorer of control points: a point selector, coordinate sliders and dragging.

    Subclasses set ``self.points`` (rows), call :meth:`_point_controls` and implement
    ``_points_changed(i)``, which rebuilds the model and moves the artists.

    Attributes
    ----------
    points : numpy.ndarray, shape (n+1, dim)
        The control points as the explorer holds them.
    index : ipywidgets.IntSlider
        The selected point P_i.
    x, y, z : ipywidgets.FloatSlider
        The selected point's coordinates (``z`` only for 3-D points, else None).
    """

    def _point_controls(self, description="point $P_i$"):
        import ipywidgets as widgets

        points = self.points
        lo, hi = points.min(axis=0), points.max(axis=0)
        pad = np.maximum(0.35 * (hi - lo), 0.5)
        self._range = np.stack([lo - pad, hi + pad])
        n = len(points) - 1
        self.index = widgets.IntSlider(value=0, min=0, max=n, description="i (P_i)",
                                       continuous_update=True)
        sliders = []
        for k, name in enumerate("xyz"[:points.shape[1]]):
            span = self._range[1, k] - self._range[0, k]
            slider = widgets.FloatSlider(value=float(points[0, k]), min=float(self._range[0, k]),
                                         max=float(self._range[1, k]), step=float(span / 400),
                                         description=f"{name}_i", readout_format=".3g",
                                         continuous_update=True)
            sliders.append(slider)
            self._observe(slider, lambda change, k=k: self._on_coordinate(k, change["new"]))
        self.x, self.y = sliders[0], sliders[1]
        self.z = sliders[2] if len(sliders) == 3 else None
        self._observe(self.index, lambda change: self._on_select(change["new"]))
        return [self.index] + sliders

    def _sync_sliders(self):
        """Show the selected point's coordinates on the sliders (without moving it)."""
        i = self.index.value
        with self.muted():
            for k, slider in enumerate(self._coordinate_sliders()):
                _fit_range(slider, self.points[i, k])
                slider.value = float(self.points[i, k])

    def _coordinate_sliders(self):
        return [s for s in (self.x, self.y, self.z) if s is not None]

    def _on_select(self, i):
        self._sync_sliders()
        self._selected(i)
        self.redraw()

    def _selected(self, i):
        """Hook: the selected point changed (e.g. move a highlight)."""

    def _on_coordinate(self, k, value):
        point = self.points[self.index.value].copy()
        point[k] = value
        self.move_point(self.index.value, point)

    def move_point(self, i, coordinates, redraw=True):
        """Move control point ``i`` to ``coordinates`` (the first 2 or all dim values).

        This is what the sliders and the mouse do; a notebook cell or a test may call it
        too. The figure shows the new curve when it returns.
        """
        coordinates = np.asarray(coordinates, dtype=float).reshape(-1)
        old = self.points.copy()
        self.points[i, :len(coordinates)] = coordinates
        try:
            self._points_changed(i)
        except Exception:
            self.points[:] = old
            raise
        if i == self.index.value:
            self._sync_sliders()
        if redraw:
            self.redraw()

    def _fix_limits(self, ax):
        """Axes limits that hold everything the sliders can reach, so views do not jump."""
        lo, hi = self._range
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        if getattr(ax, "name", "") == "3d":
            ax.set_zlim(lo[2], hi[2])
