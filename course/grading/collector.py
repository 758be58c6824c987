"""The answer collector: runs each answer in a process the notebook never ran code in.

``python -m course grade`` starts ``python -I -m course.grading.collector`` inside the
sandbox (:mod:`course.grading.jail`), after the notebook's own run, in a fresh private
folder, and sends it ``{"cells": [[index, source], ...], "requests": {item_id: request},
"timeout": seconds}`` on stdin. For each item, in order, the collector

1. forks a child and, in the child only, closes the channel to the grader, sends the
   child's output to ``/dev/null``, sets the item's library tripwires, and executes
   the statements that define the item's answer (:mod:`course.grading.definitions`),
   each under the cell time limit;
2. runs the answer as the item's request says (:func:`course.grading.sandbox.run_request`:
   its own time limit, the library tripwires, one more child for the calls);
3. sends the outcome back to the collector through a pipe of its own; the collector
   relays it to the grader as ``{"item": id, "outcome": ...}`` on its stdout.

The collector itself never runs student code and is not dumpable, so a child cannot
read or write its memory or its descriptors. A child can write what it likes into its
own pipe, but only about its own item, and only values its own code computed: no
reference exists in any of these processes, and the library objects the item forbids
are tripwired before the first student statement. Such a claim is worth no more than
returning the same values. No second copy of a forbidden object can be loaded either:
before the first student statement the child makes the source files of the forbidden
objects, the catalogue (the public keys) and the instructor's files unreadable
(:func:`course.grading.tripwires.hide_files`: Landlock, else an import guard), so
``importlib.reload``, a fresh import, ``spec_from_file_location`` or ``exec`` of the
text read from disk all fail. The grader checks every
outcome's type and size and scores it against references computed in the grader's own
process. A child that hangs while loading is killed after its budget.
"""

import json
import os
import signal
import struct
import sys
import time

from course.grading.jail import write_frame


class _LoadTimeout(BaseException):
    pass


def _not_dumpable():
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(4, 0, 0, 0, 0)  # PR_SET_DUMPABLE, 0
    except Exception:
        pass


def _preload():
    for name in ("numpy", "sympy", "course", "course.grading"):
        try:
            __import__(name)
        except Exception:
            pass
    from course.grading.runner import install_deferred_check

    install_deferred_check()


def _load(statements, timeout):
    """Execute the statements in a fresh ``__main__`` namespace; errors are skipped."""
    import builtins

    namespace = {"__name__": "__main__", "__builtins__": builtins}

    def on_alarm(signum, frame):
        raise _LoadTimeout()

    alarm = hasattr(signal, "setitimer")
    if alarm:
        signal.signal(signal.SIGALRM, on_alarm)
    import ast

    for statement in statements:
        try:
            code = compile(ast.Module(body=[statement.node], type_ignores=[]),
                           f"<cell {statement.cell}>", "exec")
        except (SyntaxError, ValueError, RecursionError, MemoryError):
            continue
        if alarm:
            signal.setitimer(signal.ITIMER_REAL, timeout)
        try:
            exec(code, namespace)
        except BaseException:  # the student's statement may raise anything
            pass
        finally:
            if alarm:
                signal.setitimer(signal.ITIMER_REAL, 0)
    return namespace


def _child(statements, request, timeout, send_fd, hidden=()):
    from course.grading.sandbox import MISSING, run_request
    from course.grading.tripwires import forbidden_sources, hide_files, install_tripwires

    null = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(null, fd)
    forbidden = list(request.get("forbidden", ()))
    install_tripwires(forbidden)  # before any student statement
    hide_files([*hidden, *forbidden_sources(forbidden)],
               modules=[spec.partition(":")[0] for spec in forbidden])
    namespace = _load(statements, timeout)
    try:
        answer = namespace.get(request["name"], MISSING)
        outcome = run_request(answer, request)
    except BaseException as exc:
        outcome = {"status": "harness_error", "message": type(exc).__name__}
    write_frame(send_fd, {"outcome": outcome})


def _run_here(statements, request, timeout):
    from course.grading.sandbox import MISSING, run_request

    try:
        answer = _load(statements, timeout).get(request["name"], MISSING)
        return run_request(answer, request)
    except BaseException as exc:
        return {"status": "harness_error", "message": type(exc).__name__}


def _run_item(statements, request, timeout, channel, hidden=()):
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:
        try:
            os.close(read_fd)
            os.close(channel)
            os.setpgid(0, 0)
            _child(statements, request, timeout, write_fd, hidden)
        finally:
            os._exit(0)
    os.close(write_fd)
    budget = 2 * timeout + float(request.get("time_limit") or 5) + 5
    deadline = time.monotonic() + budget
    buffer = bytearray()
    outcome = None
    import select

    while time.monotonic() < deadline:
        ready, _, _ = select.select([read_fd], [], [], max(0.0, deadline - time.monotonic()))
        if not ready:
            break
        chunk = os.read(read_fd, 1 << 16)
        if not chunk:
            break
        buffer += chunk
        if len(buffer) > 64 << 20:
            break
        if len(buffer) >= 4:
            (size,) = struct.unpack("!I", buffer[:4])
            if len(buffer) >= 4 + size:
                try:
                    outcome = json.loads(bytes(buffer[4:4 + size]))["outcome"]
                except (ValueError, KeyError, TypeError, RecursionError):
                    outcome = None
                break
    timed_out = time.monotonic() >= deadline
    for target in (-pid, pid):
        try:
            os.kill(target, signal.SIGKILL)
        except OSError:
            pass
    try:
        os.waitpid(pid, 0)
    except ChildProcessError:
        pass
    os.close(read_fd)
    if outcome is None:
        message = (f"your notebook's definitions did not finish within {budget:g} s"
                   if timed_out else "the process that ran your answer ended early")
        outcome = {"status": "harness_error", "message": message}
    return outcome


def main():
    _not_dumpable()
    channel = os.dup(1)
    os.set_inheritable(channel, False)
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    request = json.loads(sys.stdin.buffer.read().decode("utf-8"))
    _preload()
    from course.grading.definitions import parse_cells, select

    write_frame(channel, {"ready": True})  # started: any later failure is the notebook's
    statements = parse_cells(request.get("cells", []))
    timeout = float(request.get("timeout", 30))
    for item_id, item_request in request.get("requests", {}).items():
        needed = select(statements, [item_request["name"]])
        if hasattr(os, "fork"):
            outcome = _run_item(needed, item_request, timeout, channel,
                                request.get("hidden", ()))
        else:  # Windows: no fork, so the items share this process (limits only there)
            outcome = _run_here(needed, item_request, timeout)
        write_frame(channel, {"item": item_id, "outcome": outcome})
    write_frame(channel, {"done": True})


if __name__ == "__main__":
    main()
