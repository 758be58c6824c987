"""The cell runner: runs a student's notebook, cell by cell, inside the grader's sandbox.

``python -m course grade`` starts ``python -I -m course.grading.runner`` through
:class:`course.grading.jail.Jailed` and sends it ``{"cells": [[index, source], ...],
"timeout": seconds}`` on stdin. The runner executes each cell in an IPython shell (so
magics work), in file order, carrying on past errors; a cell that runs longer than the
timeout is interrupted (``SIGALRM``). It reports ``{"start": i}`` and ``{"end": i,
"error": ..., "timeout": ...}`` as length-prefixed JSON on the channel that was its
stdout; the cells' own output goes to stderr, which the grader caps.

The runner only tells the instructor which cells failed. Scores never depend on it: the
answers are rebuilt and run in another fresh process (:mod:`course.grading.collector`),
so a cell that forges these messages changes only the list of cell errors. ``check``
is replaced by a stand-in that prints a line and computes nothing, so that no reference
answer is ever computed in the student's process by the grader.
"""

import json
import os
import signal
import sys

from course.grading.jail import write_frame

#: Windows has no SIGALRM: there the grader's wall clock alone stops a long cell.
ALARM = hasattr(signal, "setitimer")


class _CellTimeout(KeyboardInterrupt):
    """Raised in the cell when its time is up (a KeyboardInterrupt, as in Jupyter)."""


def deferred_check(exercise_id, answer=None, **_):
    """Stands for ``check`` while the grader runs a notebook: scores come later."""
    print(f"check({exercise_id!r}): the grader scores this answer separately")


def install_deferred_check():
    """Make ``from course.grading import check`` give :func:`deferred_check`."""
    try:
        import course.grading as grading
        import course.grading.feedback as feedback
    except Exception:  # the sandbox still runs the notebook without the course
        return
    grading.check = feedback.check = deferred_check


def _shell():
    from IPython.core.interactiveshell import InteractiveShell
    from traitlets.config import Config

    config = Config()
    config.HistoryManager.enabled = False
    config.InteractiveShell.colors = "nocolor"
    config.InteractiveShell.autocall = 0
    return InteractiveShell.instance(config=config)


def main():
    channel = os.dup(1)
    os.set_inheritable(channel, False)
    os.dup2(2, 1)  # the cells' printed output joins stderr, which the grader caps
    request = json.loads(sys.stdin.buffer.read().decode("utf-8"))
    sys.stdin = open(os.devnull, encoding="utf-8")
    timeout = float(request.get("timeout", 30))
    install_deferred_check()
    shell = _shell()
    state = {"timed_out": False}

    def on_alarm(signum, frame):
        state["timed_out"] = True
        raise _CellTimeout()

    for index, source in request.get("cells", []):
        write_frame(channel, {"start": index})
        state["timed_out"] = False
        if ALARM:
            signal.signal(signal.SIGALRM, on_alarm)
            signal.setitimer(signal.ITIMER_REAL, timeout)
        error = None
        try:
            result = shell.run_cell(source, store_history=False, silent=False)
            failure = result.error_in_exec or result.error_before_exec
            if failure is not None and not state["timed_out"]:
                value = str(failure)
                value = value[:117] + "..." if len(value) > 120 else value
                error = f"{type(failure).__name__}: {value}"
        except _CellTimeout:
            pass
        finally:
            if ALARM:
                signal.setitimer(signal.ITIMER_REAL, 0)
        sys.stdout.flush()
        write_frame(channel, {"end": index, "error": error, "timeout": state["timed_out"]})
    write_frame(channel, {"done": True})


if __name__ == "__main__":
    main()
