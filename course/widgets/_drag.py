"""Drag control points with the mouse: a small interactor after matplotlib's poly_editor.

The shape is that of matplotlib's ``galleries/examples/event_handling/poly_editor.py``:
pure geometry helpers at module level (testable without a screen), one object that holds
the state (``_ind``, the index of the point being dragged), hit tests in display
coordinates (pixels, so "near" means the same on every zoom), and an early return in each
handler. Unlike the example it uses no globals and keeps its connection ids so that
:meth:`PointDragger.disconnect` can undo it.

Like the example, it blits while a point is held, when given ``draw_frame`` (the explorers
do under ipympl). A motion only notes where the mouse is: the frames are drawn when
ipympl's browser side asks for a picture (it has at most one request in flight, until the
picture it asked for has arrived), by :class:`DrawRequests`: the model moves to the latest
motion (:meth:`PointDragger.draw_pending`), ``draw_frame`` draws only the moving artists
over the still part (:class:`course.widgets._frames.FrameRenderer`) and sends that buffer
(``canvas.blit()``). So the frames come as fast as kernel and browser together can draw
them, and the motions that arrive meanwhile are folded into the next frame: a busy
machine draws fewer frames, it never falls behind the mouse. The release draws the figure
in full. Without ``draw_frame`` every motion moves the model and calls ``draw_idle``.

Under the inline backend no mouse events ever arrive; the explorers then move points with
sliders instead, and the dragger simply stays idle.
"""

import time
import weakref

import numpy as np

from course.frontends import intercept_draws, quiet_toolbar_message

__all__ = ["DrawRequests", "PointDragger", "nearest_point", "to_display"]

#: How close (in pixels) a press must be to a point to pick it up; poly_editor uses 10.
TOLERANCE = 10.0


def to_display(ax, points):
    """Return the display (pixel) coordinates of data ``points`` (rows, 2 or more columns)."""
    points = np.asarray(points, dtype=float).reshape(-1, np.shape(points)[-1])
    return ax.transData.transform(points[:, :2])


def nearest_point(display_points, xy, tolerance=TOLERANCE):
    """Index of the point nearest ``xy`` if it lies within ``tolerance``, else None.

    Parameters
    ----------
    display_points : array_like, shape (m, 2)
        Points in display coordinates (pixels).
    xy : (float, float)
        The mouse position in display coordinates (``event.x, event.y``).
    tolerance : float
        The largest distance, in pixels, at which a point still counts as hit.

    Returns
    -------
    int or None
        The nearest point's index; ties go to the lowest index. None when there are no
        points or the nearest is farther than ``tolerance``.
    """
    points = np.asarray(display_points, dtype=float).reshape(-1, 2)
    if points.size == 0:
        return None
    distances = np.hypot(points[:, 0] - float(xy[0]), points[:, 1] - float(xy[1]))
    distances[~np.isfinite(distances)] = np.inf
    index = int(np.argmin(distances))
    return index if distances[index] <= tolerance else None


class PointDragger:
    """Let the mouse pick up and move points drawn on a 2-D axes.

    Parameters
    ----------
    ax : matplotlib Axes
        The axes the points are drawn on.
    get_points : callable
        ``get_points()`` returns the current points, shape (m, 2), in data coordinates.
    on_move : callable
        ``on_move(index, xy)`` is called on every mouse motion while point ``index`` is
        held, with ``xy`` the mouse position in data coordinates; it moves the model.
    on_pick : callable, optional
        ``on_pick(index)`` when a point is picked up (e.g. to select it in a slider).
    tolerance : float
        Hit radius in pixels.
    draw_frame : callable, optional
        ``draw_frame()`` shows the current state quickly during a drag (blitting), from
        :meth:`draw_pending`. Default: ``canvas.draw_idle()`` on every motion.
    prepare_frame : callable, optional
        ``prepare_frame()`` when a point is picked up, so that the first frame of the drag
        does not have to draw the still part first (blitting only).

    Attributes
    ----------
    cids : list of int
        The canvas connection ids (press, motion, release).
    moves : int
        How many mouse events moved a point (for tests and curiosity): motions (while
        blitting, the motions folded into one frame count once), and a release away from
        the last motion.
    frames : int
        How many times ``draw_frame`` was called (frames of a drag).

    Notes
    -----
    A press with the left button within ``tolerance`` pixels of a point picks it up; a
    press anywhere else does nothing. While the toolbar is in pan or zoom mode the
    dragger stays out of the way. The point is left where the button is released:
    ipympl sends at most one motion event per 33 ms, so after a quick drag the last
    motion that arrives can lie short of the release.
    """

    def __init__(self, ax, get_points, on_move, on_pick=None, tolerance=TOLERANCE,
                 draw_frame=None, prepare_frame=None):
        self.ax = ax
        self.canvas = ax.figure.canvas
        self.get_points = get_points
        self.on_move = on_move
        self.on_pick = on_pick
        self.tolerance = float(tolerance)
        self.draw_frame = draw_frame
        self.prepare_frame = prepare_frame
        self.moves = 0
        self.frames = 0
        self._ind = None
        self._last = None
        self._target = None  # the latest motion, not applied yet (blitting)
        self.cids = [
            self.canvas.mpl_connect("button_press_event", self.on_press),
            self.canvas.mpl_connect("motion_notify_event", self.on_motion),
            self.canvas.mpl_connect("button_release_event", self.on_release),
        ]

    @property
    def dragging(self):
        """The index of the point being dragged, or None."""
        return self._ind

    def _toolbar_busy(self):
        toolbar = getattr(self.canvas, "toolbar", None)
        return bool(getattr(toolbar, "mode", ""))

    def on_press(self, event):
        """Pick up the point under the mouse, if any."""
        if event.inaxes is not self.ax or event.button != 1 or self._toolbar_busy():
            return
        index = nearest_point(to_display(self.ax, self.get_points()), (event.x, event.y),
                              self.tolerance)
        if index is None:
            return
        self._ind = index
        self._last = (event.x, event.y)  # a click (no motion) leaves the point alone
        if self.on_pick is not None:
            self.on_pick(index)
        if self.draw_frame is not None and self.prepare_frame is not None:
            self.prepare_frame()

    def on_motion(self, event):
        """Move the held point to the mouse (blitting: at the next frame)."""
        if self._ind is None or event.inaxes is not self.ax or event.xdata is None:
            return
        target = (event.xdata, event.ydata, event.x, event.y)
        if self.draw_frame is None:
            self._move_to(target)
        else:
            self._target = target  # drawn by draw_pending, when the browser asks
        self.canvas.draw_idle()

    @property
    def pending(self):
        """True while a motion of the drag waits to be drawn (blitting)."""
        return self._target is not None and self._ind is not None

    def draw_pending(self, force=False):
        """Draw a frame of the drag if a motion waits for one; return whether it did.

        Called when the browser asks for a picture (see :class:`DrawRequests`); with
        ``force``, a frame of the current state is drawn while a point is held even if no
        motion waits.
        """
        if self._ind is None or self.draw_frame is None or not (force or self.pending):
            return False
        if self._target is not None:
            self._move_to(self._target)
        self.draw_frame()
        self.frames += 1
        return True

    def on_release(self, event):
        """Let go of the point, at the mouse if the last motion was elsewhere."""
        if self._ind is None:
            return
        if self._target is not None:  # a motion not drawn yet
            self._move_to(self._target)
        if (event.inaxes is self.ax and event.xdata is not None
                and not np.allclose(self._last, (event.x, event.y))):
            self._move_to((event.xdata, event.ydata, event.x, event.y))
        self._ind = None
        self.canvas.draw_idle()  # the whole figure, drawn in full

    def _move_to(self, target):
        xdata, ydata, x, y = target
        self._target = None
        self.on_move(self._ind, np.array([xdata, ydata], dtype=float))
        self._last = (x, y)
        self.moves += 1

    def disconnect(self):
        """Stop listening to the mouse (the points stay where they are)."""
        for cid in self.cids:
            self.canvas.mpl_disconnect(cid)
        self.cids = []
        self._ind = None
        self._target = None


#: How long (s) a prompt for the browser's next draw request is trusted: if the request
#: never comes (the page was closed or reloaded meanwhile), ``draw_idle`` works again.
PROMPT_TIMEOUT = 2.0


#: canvas -> its DrawRequests (weakly: a closed figure takes its entry with it).
_INSTALLED = weakref.WeakKeyDictionary()


class DrawRequests:
    """Answer the draw requests of ipympl's browser side with the frames of a drag.

    ipympl's protocol: the kernel's ``draw_idle`` sends ``draw`` to the browser, which then
    asks for a picture (``draw`` back, at most one request in flight) and the kernel
    answers it with a PNG (``handle_draw``). As it is, each frame of a drag costs a motion
    (browser to kernel), a ``draw`` (kernel to browser), a request (browser to kernel) and
    the picture: two round trips, and a motion that arrives while a picture is on its way
    is seen only at the next motion, up to 33 ms later (ipympl passes one motion per 33 ms).

    This keeps one request waiting in the kernel instead. After each frame of a drag it
    sends ``draw`` along with the picture, so the browser's next request comes back at
    once; a request that finds no motion to draw is held, and the next motion is drawn
    the moment it arrives, answering it. So a frame costs the motion's way in and the
    picture's way out, and the request's round trip overlaps the next motion. A held
    request is always answered: by the next motion, by any other ``draw_idle`` (a frame of
    the current state) or by the release (a full draw). Outside a drag every request gets
    ipympl's own full draw.

    The toolbar's mouse read-out (sent on every motion) is not sent while the canvas's
    footer, which shows it, is hidden.

    Parameters
    ----------
    canvas : ipympl Canvas
        A canvas with ``handle_draw``, ``draw_idle`` and ``send_event`` (ipympl's).
    draggers : list of PointDragger
        The draggers whose frames it draws (the list may grow later).
    on_error : callable, optional
        ``on_error(exception)`` if drawing a frame fails; the request then gets a full draw,
        so that the browser never waits for ever.

    Attributes
    ----------
    held : int
        How many requests were held until a motion came (for tests).
    """

    def __init__(self, canvas, draggers, on_error=None):
        self.canvas = canvas
        self.draggers = draggers
        self.on_error = on_error
        self.held = 0
        self._request = None  # the request held, if any
        self._prompted = None  # when the browser was asked for its next request
        self._busy = False
        originals = intercept_draws(canvas, self.handle_draw, self.draw_idle)
        if originals is None:
            raise TypeError("canvas must be ipympl's (with handle_draw, draw_idle and "
                            f"send_event); got {type(canvas).__name__}")
        self._full, self._send_draw, _ = originals
        quiet_toolbar_message(canvas)

    @classmethod
    def install(cls, canvas, draggers, on_error=None):
        """The canvas's :class:`DrawRequests` (made once); None if it is not ipympl's."""
        if canvas in _INSTALLED:
            return _INSTALLED[canvas]
        try:
            requests = cls(canvas, draggers, on_error)
        except TypeError:
            return None  # another canvas (or an ipympl whose internals changed): plain
        _INSTALLED[canvas] = requests
        return requests

    def _dragging(self):
        return any(dragger.dragging is not None for dragger in self.draggers)

    def _frame(self, force=False):
        """Draw a drag's frame if a motion waits (or, with ``force``, the current state
        while a point is held); then prompt the browser's next request."""
        self._busy = True  # the draw_idle of artists going stale: this frame shows them
        try:
            drawn = any([dragger.draw_pending(force) for dragger in self.draggers])
        except Exception as error:  # noqa: BLE001 - reported; the request still gets
            if self.on_error is not None:  # a picture, else the browser would wait
                self.on_error(error)
            drawn = False
        finally:
            self._busy = False
        if drawn and self._dragging():
            self.canvas.send_event("draw")
            self._prompted = time.monotonic()
        return drawn

    def handle_draw(self, event):
        """The browser asks for a picture."""
        prompted, self._prompted = self._prompted is not None, None
        if self._frame():
            return
        if self._dragging():
            if prompted:  # nothing new since the last frame: the next motion answers it
                self._request = event
                self.held += 1
            elif not self._frame(force=True):  # e.g. the selection the press made
                self._full(event)
            return
        self._full(event)

    def draw_idle(self, *args, **kwargs):
        """The kernel has something new to show."""
        if self._busy:
            return
        if self._request is not None:
            event, self._request = self._request, None
            if not self._frame(force=True):
                self._full(event)
        elif self._prompted is None or time.monotonic() - self._prompted > PROMPT_TIMEOUT:
            self._prompted = None
            self._send_draw(*args, **kwargs)
        # else the browser's next request is on its way, and will get the current state
