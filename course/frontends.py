"""The one place where the course reaches into IPython's and matplotlib-inline's
internals; everything else in ``course`` uses their public interfaces.

Each adapter below checks that what it relies on is there before it touches it, and
otherwise does nothing and returns ``False``: the front end then behaves as it does
without the course (standard-resolution inline figures, a figure's alt text missing),
which is plainer but never broken. A student who upgrades one of these packages loses a
nicety, not a lesson.

Tested with (:data:`TESTED_WITH`; ``tests/test_frontends.py`` runs each adapter against
the installed packages, and the floor job runs it at the versions of
``constraints/floors.txt``):

==================  ==========================  =========================================
package             versions                    what is used
==================  ==========================  =========================================
IPython             8.39 - 9.19                 a shell's ``display_formatter`` printers
matplotlib-inline   0.2.2                       ``set_matplotlib_formats("retina")``
==================  ==========================  =========================================

(The lower end is the IPython 8.39 that ipykernel's floor brings; IPython and
matplotlib-inline have no floor of their own.) ipympl's canvas is used only through its
public interface: the curve explorers that drag are drawn by the browser
(:mod:`course.widgets.browser`).

Which shells have been adapted is kept here (weak references), never as attributes written
onto IPython's objects.
"""

import weakref

__all__ = ["TESTED_WITH", "adapted", "first_time", "retina_inline", "wrap_figure_printers"]

#: The versions each adapter was written against and tested with (inclusive ranges).
TESTED_WITH = {"IPython": ("8.39", "9.19"), "matplotlib-inline": ("0.2.2", "0.2.2")}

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
