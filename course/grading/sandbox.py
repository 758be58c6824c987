"""Run a student's answer in a child process with a time limit, and carry its results as data.

This module is the *harness*: the part of the grader that touches the student's objects.
It is used in two places, with the same code, so that what ``check`` shows in the
notebook is what the grader computes:

* ``check(...)`` in the notebook calls :func:`run_request` in the student's own process;
* ``python -m course grade`` calls it in a fresh process that never ran the notebook
  (:mod:`course.grading.collector`), inside the sandbox of :mod:`course.grading.jail`,
  and reads the outcomes back through a pipe.

Either way the *scoring* happens elsewhere (``course.grading.items``), against references
computed from ``course`` in the scoring process. Nothing here knows the right answers.
The wire format lives in :mod:`course.grading.wire`, the tripwires in
:mod:`course.grading.tripwires`; this module imports only the standard library at module
level.

How an answer is run
--------------------
* ``None`` or ``...`` is "not attempted"; a function that raises ``NotImplementedError``
  (the exercise stub) is "not attempted" too.
* A value answer (``mode="value"``) that is a Python function is called with no
  arguments; any other object is the value itself.
* A function answer (``mode="function"``) is called on each case (encoded arguments).
* Calls run in a ``fork``-ed child process. It is killed when the time limit passes,
  so an infinite loop costs a few seconds and is reported with the input it hung on.
  The child's results stream back through a pipe as soon as each call returns.
  Where ``fork`` does not exist (Windows) a daemon thread is used instead; it cannot be
  killed, but the grader still reports the time-out and carries on.
* Library tripwires: before the calls, the child replaces the library objects the item
  forbids (``"course.bezier:BezierCurve"``) by functions that record the call and raise.
  Functions have their ``__code__`` swapped, classes their methods, so aliases made with
  ``from course.bezier import BezierCurve as B`` trip too. A static scan of the student's
  function (its names, globals, closures, defaults and helper functions) catches calls
  that the run would not reach. Everything is patched in the child only.
"""

import io
import json
import os
import select
import struct
import sys
import threading
import time
import types
import warnings

from course.grading.tripwires import TRIPPED as _TRIPPED
from course.grading.tripwires import LibraryCallDetected, find_library_references, install_tripwires
from course.grading.wire import (
    MAX_ENCODED_SIZE,
    EncodingError,
    Opaque,
    _safe_repr,
    decode,
    encode,
    parse_srepr,
)

__all__ = [
    "DEFAULT_TIME_LIMIT",
    "EncodingError",
    "MAX_ENCODED_SIZE",
    "Opaque",
    "MISSING",
    "decode",
    "encode",
    "find_library_references",
    "parse_srepr",
    "run_request",
]

#: Seconds a student's answer may run, for all its cases together, before it is stopped.
DEFAULT_TIME_LIMIT = 5.0


# --------------------------------------------------------------------------- running


class _NullWriter(io.TextIOBase):
    """Swallows what a student's function prints while it is being checked."""

    def writable(self):
        return True

    def write(self, text):
        return len(text)


def _is_function(answer):
    return isinstance(answer, (types.FunctionType, types.MethodType, types.BuiltinFunctionType)
                      ) or (hasattr(answer, "func") and hasattr(answer, "keywords")
                            and callable(answer))


def _call_entry(answer, args, kwargs):
    """Call the answer once and describe what happened as wire data."""
    del _TRIPPED[:]
    try:
        value = answer(*args, **kwargs)
    except LibraryCallDetected as exc:
        return {"library": str(exc)}
    except NotImplementedError:
        if _TRIPPED:
            return {"library": _TRIPPED[0]}
        return {"not_implemented": True}
    except BaseException as exc:  # the student's code may raise anything, even SystemExit
        if _TRIPPED:
            return {"library": _TRIPPED[0]}
        try:
            message = str(exc)[:300]
        except BaseException:
            message = ""
        return {"error": type(exc).__name__, "message": message}
    if _TRIPPED:
        return {"library": _TRIPPED[0]}
    try:
        return {"value": encode(value)}
    except EncodingError as exc:
        return {"error": "ResultTooLarge", "message": str(exc)}


def _calls(mode, answer, cases):
    """Yield ``(args, kwargs)`` for each call to make."""
    if mode == "value":
        yield (), {}
        return
    for case in cases:
        yield tuple(decode(case.get("args", []))), decode(case.get("kwargs", {"$dict": []}))


def _child_work(mode, answer, cases, forbidden, send):
    install_tripwires(forbidden)
    for index, (args, kwargs) in enumerate(_calls(mode, answer, cases)):
        entry = _call_entry(answer, args, kwargs)
        send({"index": index, "entry": entry})
        if "not_implemented" in entry or "library" in entry:
            break


def _write_message(fd, message):
    data = json.dumps(message).encode()
    payload = struct.pack("!I", len(data)) + data
    view = memoryview(payload)
    while view:
        written = os.write(fd, view)
        view = view[written:]


class _Reader:
    """Reads length-prefixed JSON messages from a pipe until a deadline."""

    def __init__(self, fd):
        self.fd = fd
        self.buffer = b""
        self.closed = False
        self.done = False

    def read_available(self, deadline):
        """Return the messages that arrive before the deadline (or until EOF)."""
        messages = []
        while not self.closed:
            timeout = deadline - time.monotonic()
            if timeout <= 0:
                break
            ready, _, _ = select.select([self.fd], [], [], timeout)
            if not ready:
                break
            chunk = os.read(self.fd, 1 << 16)
            if not chunk:
                self.closed = True
                break
            self.buffer += chunk
            while len(self.buffer) >= 4:
                (size,) = struct.unpack("!I", self.buffer[:4])
                if len(self.buffer) < 4 + size:
                    break
                messages.append(json.loads(self.buffer[4:4 + size]))
                self.buffer = self.buffer[4 + size:]
                if messages[-1].get("done"):
                    self.closed = self.done = True
                    return messages
        return messages


def _run_forked(mode, answer, cases, forbidden, time_limit):
    read_fd, write_fd = os.pipe()
    sys.stdout.flush()
    sys.stderr.flush()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # fork with threads (Jupyter)
        pid = os.fork()
    if pid == 0:  # the child: never returns
        try:
            os.close(read_fd)
            null_fd = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null_fd, 1)
            os.dup2(null_fd, 2)
            sys.stdout = sys.stderr = _NullWriter()
            sys.stdin = io.StringIO("")
            _child_work(mode, answer, cases, forbidden,
                        lambda message: _write_message(write_fd, message))
            _write_message(write_fd, {"done": True})
        except BaseException:
            pass
        finally:
            os._exit(0)
    os.close(write_fd)
    reader = _Reader(read_fd)
    entries = []
    started = time.monotonic()
    deadline = started + time_limit
    try:
        while not reader.closed and time.monotonic() < deadline:
            for message in reader.read_available(deadline):
                if "entry" in message:
                    entries.append(message["entry"])
    finally:
        timed_out = not reader.closed
        if timed_out:
            _kill(pid)
        else:
            _reap(pid)
        os.close(read_fd)
    return entries, timed_out, not timed_out and not reader.done, time.monotonic() - started


def _kill(pid):
    import signal

    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    _reap(pid)


def _reap(pid):
    try:
        os.waitpid(pid, 0)
    except ChildProcessError:
        pass


def _run_threaded(mode, answer, cases, forbidden, time_limit):
    """Fallback without fork: the answer runs in a daemon thread that cannot be killed."""
    entries = []
    started = time.monotonic()
    worker = threading.Thread(
        target=_child_work, daemon=True,
        args=(mode, answer, cases, (), lambda message: entries.append(message["entry"])))
    worker.start()
    worker.join(time_limit)
    return list(entries), worker.is_alive(), False, time.monotonic() - started


def run_request(answer, request):
    """Run ``answer`` as ``request`` describes and return the outcome as wire data.

    Parameters
    ----------
    answer : object
        The student's answer: a value, a function, ``None``/``...``, or
        :data:`MISSING` when the grader could not find the answer's name.
    request : dict
        ``mode`` (``"value"``, ``"function"``, or ``"state"``: the answer is an explorer
        whose ``state()`` is taken as the value), ``cases`` (for functions: a list of
        ``{"args": encoded list, "kwargs": encoded dict}``), ``forbidden`` (library
        specs ``"module:qualname"``) and ``time_limit`` in seconds.

    Returns
    -------
    dict
        ``status`` is one of ``missing``, ``empty`` (None or ...), ``not_callable``,
        ``ran``, ``harness_error``. For ``ran``: ``entries`` (one per call that
        returned: ``value``/``error``/``not_implemented``/``library``), ``timed_out``,
        ``elapsed``, and ``library`` (forbidden objects the code refers to).
    """
    mode = request.get("mode", "value")
    forbidden = list(request.get("forbidden", ()))
    time_limit = float(request.get("time_limit") or DEFAULT_TIME_LIMIT)
    if answer is MISSING:
        return {"status": "missing"}
    if answer is None or answer is Ellipsis:
        return {"status": "empty"}
    if mode == "state":   # an explorer item: its state() is the value, plain data
        mode = "value"
        state = getattr(type(answer), "state", None)
        if callable(state) and not isinstance(answer, dict):
            try:
                answer = answer.state()
            except Exception as exc:
                return {"status": "ran", "entries": [{"error": type(exc).__name__,
                                                      "message": str(exc)[:200]}],
                        "timed_out": False, "elapsed": 0.0, "library": []}
    callable_answer = _is_function(answer) or (mode == "function" and callable(answer))
    if mode == "value" and not callable_answer:
        try:
            return {"status": "ran", "entries": [{"value": encode(answer)}],
                    "timed_out": False, "elapsed": 0.0, "library": []}
        except EncodingError as exc:
            return {"status": "ran", "entries": [{"error": "ResultTooLarge",
                                                  "message": str(exc)}],
                    "timed_out": False, "elapsed": 0.0, "library": []}
    if mode == "function" and not callable_answer:
        return {"status": "not_callable", "type": type(answer).__name__,
                "repr": _safe_repr(answer, 80)}
    library = find_library_references(answer, forbidden) if forbidden else []
    cases = request.get("cases", [])
    runner = _run_forked if hasattr(os, "fork") else _run_threaded
    entries, timed_out, crashed, elapsed = runner(mode, answer, cases, forbidden, time_limit)
    return {"status": "ran", "entries": entries, "timed_out": timed_out, "crashed": crashed,
            "elapsed": round(elapsed, 3), "library": library, "time_limit": time_limit}


class _Missing:
    def __repr__(self):
        return "MISSING"


#: Stands for an answer whose name the notebook never defined.
MISSING = _Missing()
