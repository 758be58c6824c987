"""The one place where the course reaches into IPython's, matplotlib-inline's and ipympl's
internals; everything else in ``course`` uses their public interfaces.

Each adapter below checks that what it relies on is there before it touches it, and
otherwise does nothing and returns ``False``: the front end then behaves as it does
without the course (a full PNG per ipympl frame, standard-resolution inline figures, a
figure's alt text missing), which is slower or plainer but never broken. A student who
upgrades one of these packages loses a speed-up, not a lesson.

Tested with (:data:`TESTED_WITH`; ``tests/test_frontends.py`` runs each adapter against
the installed packages, and the floor job runs it at the versions of
``constraints/floors.txt``):

==================  ==========================  =========================================
package             versions                    what is used
==================  ==========================  =========================================
IPython             8.39 - 9.19                 a shell's ``display_formatter`` printers
matplotlib-inline   0.2.2                       ``set_matplotlib_formats("retina")``
ipympl, on          0.9.3 - 0.10.0, on          the canvas's ``get_diff_image`` and the
matplotlib's        matplotlib 3.9.0 - 3.11.2   private ``_png_is_old``, ``_force_full``,
web canvas                                      ``_last_buff`` it reads; ``handle_draw``,
                                                ``draw_idle``, ``send_event``;
                                                ``toolbar.set_message``
==================  ==========================  =========================================

(The lower ends are the floors, ipympl 0.9.3 and matplotlib 3.9.0, with the IPython 8.39
that ipykernel's floor brings; IPython and matplotlib-inline have no floor of their own.)

Which shells and canvases have been adapted is kept here (weak references), never as
attributes written onto IPython's or ipympl's objects.
"""

import types
import weakref

__all__ = ["TESTED_WITH", "adapted", "first_time", "intercept_draws", "quiet_toolbar_message",
           "replace_diff_image", "retina_inline", "wrap_figure_printers"]

#: The versions each adapter was written against and tested with (inclusive ranges).
TESTED_WITH = {"IPython": ("8.39", "9.19"), "matplotlib-inline": ("0.2.2", "0.2.2"),
               "ipympl": ("0.9.3", "0.10.0"), "matplotlib": ("3.9.0", "3.11.2")}

#: The private attributes of ipympl's canvas that :func:`replace_diff_image` reads.
DIFF_IMAGE_NEEDS = ("_png_is_old", "_force_full", "_last_buff", "set_image_mode",
                    "get_diff_image", "get_renderer")
#: The methods of ipympl's canvas that :func:`intercept_draws` replaces or calls.
DRAW_NEEDS = ("handle_draw", "draw_idle", "send_event")

_DONE = {}  # adapter name -> weak set of the objects it adapted


def first_time(name, target):
    """Remember that ``name`` adapted ``target``: True the first time, then False."""
    done = _DONE.setdefault(name, weakref.WeakSet())
    try:
        if target in done:
            return False
        done.add(target)
    except TypeError:  # not weakly referable: adapt it again rather than fail
        return True
    return True


def adapted(name, target):
    """Whether adapter ``name`` (e.g. ``"retina_inline"``) has adapted ``target``."""
    try:
        return target in _DONE.get(name, ())
    except TypeError:
        return False


def retina_inline(shell, after=None):
    """Inline figures at twice the pixels, shown at their size (sharp on high-dpi screens).

    Parameters
    ----------
    shell : IPython InteractiveShell or None
    after : callable, optional
        ``after(shell)``, run once after the switch (the retina printer replaces the one
        that adds each figure's description, which must be wrapped again).

    Returns
    -------
    bool
        Whether the shell's inline figures are retina now (False without a shell or
        without matplotlib-inline).
    """
    if shell is None:
        return False
    if adapted("retina_inline", shell):
        return True
    try:
        from matplotlib_inline.backend_inline import set_matplotlib_formats

        set_matplotlib_formats("retina")
    except Exception:  # noqa: BLE001 - no inline backend here: plain figures
        return False
    first_time("retina_inline", shell)
    if after is not None:
        after(shell)
    return True


def wrap_figure_printers(shell, wrap, mimes=("image/png", "image/jpeg")):
    """Wrap the shell's printers of matplotlib figures with ``wrap(printer) -> printer``.

    A printer already wrapped (it has ``course_wrapped``) is left alone, so this can run
    before every cell (the inline backend installs its printers late). Returns how many
    printers were wrapped; 0 for a shell without IPython's display formatters.
    """
    from matplotlib.figure import Figure

    formatters = getattr(getattr(shell, "display_formatter", None), "formatters", None)
    if not isinstance(formatters, dict):
        return 0
    count = 0
    for mime in mimes:
        formatter = formatters.get(mime)
        if formatter is None or not hasattr(formatter, "lookup_by_type"):
            continue
        try:
            current = formatter.lookup_by_type(Figure)
        except KeyError:
            continue
        if getattr(current, "course_wrapped", False):
            continue
        wrapped = wrap(current)
        wrapped.course_wrapped = True
        formatter.for_type(Figure, wrapped)
        count += 1
    return count


def replace_diff_image(canvas, encode):
    """Let ipympl's canvas encode the pictures it sends with ``encode(rgba) -> png bytes``.

    ipympl's ``get_diff_image`` sends either the whole picture or only the pixels that
    changed (the others transparent), as a PNG made by Pillow at zlib level 6. This gives
    the canvas the same method with another encoder. A canvas without every attribute of
    :data:`DIFF_IMAGE_NEEDS` is left as it is.

    Returns
    -------
    bool
        Whether the method was replaced.
    """
    import numpy as np

    if not all(hasattr(canvas, name) for name in DIFF_IMAGE_NEEDS):
        return False

    def get_diff_image(self):
        if not self._png_is_old:
            return None
        pixels = np.asarray(self.get_renderer().buffer_rgba())
        buff = pixels.view(np.uint32).squeeze(2)
        if (self._force_full or buff.shape != self._last_buff.shape
                or (pixels[:, :, 3] != 255).any()):
            self.set_image_mode("full")
            output = buff
        else:
            self.set_image_mode("diff")
            output = np.where(buff != self._last_buff, buff, 0)
        self._last_buff = buff.copy()
        self._force_full = False
        self._png_is_old = False
        return encode(output.view(dtype=np.uint8).reshape((*output.shape, 4)))

    canvas.get_diff_image = types.MethodType(get_diff_image, canvas)
    first_time("replace_diff_image", canvas)
    return True


def intercept_draws(canvas, handle_draw, draw_idle):
    """Route ipympl's draw requests through the given functions; the originals returned.

    Parameters
    ----------
    canvas : ipympl Canvas
    handle_draw, draw_idle : callable
        Called instead of the canvas's ``handle_draw(event)`` (the browser asks for a
        picture) and ``draw_idle()`` (the kernel has something new to show).

    Returns
    -------
    tuple or None
        ``(handle_draw, draw_idle, send_event)``, the canvas's own methods, or None (and
        nothing replaced) for a canvas without every method of :data:`DRAW_NEEDS`.
    """
    if not all(callable(getattr(canvas, name, None)) for name in DRAW_NEEDS):
        return None
    originals = canvas.handle_draw, canvas.draw_idle, canvas.send_event
    canvas.handle_draw = handle_draw
    canvas.draw_idle = draw_idle
    first_time("intercept_draws", canvas)
    return originals


def quiet_toolbar_message(canvas):
    """Send the toolbar's mouse read-out only while the footer that shows it is visible.

    Returns whether the toolbar's ``set_message`` was wrapped (False without one).
    """
    toolbar = getattr(canvas, "toolbar", None)
    show = getattr(toolbar, "set_message", None)
    if not callable(show) or adapted("quiet_toolbar_message", canvas):
        return False

    def set_message(message):
        if getattr(canvas, "footer_visible", True):
            show(message)

    toolbar.set_message = set_message
    first_time("quiet_toolbar_message", canvas)
    return True
