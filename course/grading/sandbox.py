"""Run a student's answer in a child process with a time limit, and carry its results as data.

This module is the *harness*: the part of the grader that touches the student's objects.
It is used in two places, with the same code, so that what ``check`` shows in the
notebook is what the grader computes:

* ``check(...)`` in the notebook calls :func:`run_request` in the student's own process;
* ``python -m course grade`` sends this file's source text to the student's kernel,
  executes it there in a fresh namespace (so a notebook that monkeypatches
  ``course.grading`` cannot change how its answers are collected) and calls
  :func:`collect_answers`, which writes the outcomes to a JSON file.

Either way the *scoring* happens elsewhere (``course.grading.items``), against references
computed from ``course`` in the scoring process. Nothing here knows the right answers.

For that reason the module imports only the standard library at module level; NumPy and
SymPy are looked up in ``sys.modules`` (or imported lazily) when a value needs them.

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

Wire format
-----------
:func:`encode` turns a result into JSON-compatible data and :func:`decode` turns it back:
numbers, strings, lists, tuples, dicts, sets, complex numbers, NumPy arrays and scalars,
SymPy objects (as ``srepr`` text, parsed back by a restricted reader that admits only
SymPy names, literals and keyword arguments). Anything else becomes an :class:`Opaque`
record of its type and repr, which no comparison accepts.
"""

import builtins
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

__all__ = [
    "DEFAULT_TIME_LIMIT",
    "EncodingError",
    "Opaque",
    "collect_answers",
    "decode",
    "encode",
    "find_library_references",
    "run_request",
]

#: Seconds a student's answer may run, for all its cases together, before it is stopped.
DEFAULT_TIME_LIMIT = 5.0

#: Budget for one encoded result: numbers and characters counted together.
MAX_ENCODED_SIZE = 2_000_000

#: The name under which the child's tripwire handler sits in ``builtins``.
_TRIPWIRE_NAME = "__course_grading_tripwire__"


class EncodingError(ValueError):
    """A result that is too large or too deeply nested to carry back."""


class LibraryCallDetected(BaseException):
    """Raised by a tripwire. A BaseException, so that ``except Exception`` cannot hide it."""


class Opaque:
    """A result of a type the wire format does not carry: its type name and repr."""

    def __init__(self, type_name, text):
        self.type_name = type_name
        self.text = text

    def __repr__(self):
        return self.text

    def __eq__(self, other):
        return isinstance(other, Opaque) and (self.type_name, self.text) == (other.type_name,
                                                                             other.text)

    __hash__ = None


# --------------------------------------------------------------------------- wire format


class _Budget:
    def __init__(self, limit):
        self.left = limit

    def spend(self, amount):
        self.left -= amount
        if self.left < 0:
            raise EncodingError("the result is too large to check (over 2 million entries)")


def _encode_float(x):
    if x != x:
        return {"$float": "nan"}
    if x in (float("inf"), float("-inf")):
        return {"$float": "inf" if x > 0 else "-inf"}
    return x


def _safe_repr(obj, limit=200):
    try:
        text = repr(obj)
    except BaseException:  # a broken __repr__ must not break the grader
        text = f"<{type(obj).__name__} object>"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def encode(obj, _budget=None, _depth=0):
    """Return JSON-compatible data that :func:`decode` turns back into ``obj``.

    Raises
    ------
    EncodingError
        If the object holds more than :data:`MAX_ENCODED_SIZE` entries or nests deeper
        than 50 levels.
    """
    budget = _budget if _budget is not None else _Budget(MAX_ENCODED_SIZE)
    if _depth > 50:
        raise EncodingError("the result nests more than 50 levels deep")
    budget.spend(1)
    if obj is None or isinstance(obj, bool):
        return obj
    if isinstance(obj, int):
        return obj if abs(obj) < 2**63 else {"$bigint": str(obj)}
    if isinstance(obj, float):
        return _encode_float(obj)
    if isinstance(obj, str):
        budget.spend(len(obj))
        return obj
    if isinstance(obj, complex):
        return {"$complex": [_encode_float(obj.real), _encode_float(obj.imag)]}
    np = sys.modules.get("numpy")
    if np is not None:
        if isinstance(obj, np.ndarray):
            return _encode_array(np, obj, budget, _depth)
        if isinstance(obj, np.generic):
            return encode(obj.item(), budget, _depth + 1)
    sympy = sys.modules.get("sympy")
    if sympy is not None and isinstance(obj, (sympy.Basic, sympy.MatrixBase)):
        text = sympy.srepr(obj)
        budget.spend(len(text))
        return {"$sympy": text}
    if isinstance(obj, list):
        return [encode(x, budget, _depth + 1) for x in obj]
    if isinstance(obj, tuple):
        return {"$tuple": [encode(x, budget, _depth + 1) for x in obj]}
    if isinstance(obj, (set, frozenset)):
        return {"$set": [encode(x, budget, _depth + 1) for x in obj]}
    if isinstance(obj, dict):
        return {"$dict": [[encode(k, budget, _depth + 1), encode(v, budget, _depth + 1)]
                          for k, v in obj.items()]}
    return {"$opaque": type(obj).__name__, "repr": _safe_repr(obj)}


def _encode_array(np, array, budget, depth):
    budget.spend(array.size)
    kind = array.dtype.kind
    if kind in "biuf":
        flat = [_encode_float(float(x)) if kind == "f" else x
                for x in array.ravel().tolist()]
        return {"$array": flat, "shape": list(array.shape), "dtype": array.dtype.str}
    if kind == "c":
        flat = [[_encode_float(z.real), _encode_float(z.imag)] for z in array.ravel().tolist()]
        return {"$array": flat, "shape": list(array.shape), "dtype": array.dtype.str}
    items = [encode(x, budget, depth + 1) for x in array.ravel().tolist()]
    return {"$objarray": items, "shape": list(array.shape)}


def _decode_float(x):
    if isinstance(x, dict):
        return float(x["$float"])
    return x


def decode(data):
    """Turn data made by :func:`encode` back into Python, NumPy and SymPy objects."""
    if isinstance(data, list):
        return [decode(x) for x in data]
    if not isinstance(data, dict):
        return data
    if "$float" in data:
        return float(data["$float"])
    if "$bigint" in data:
        return int(data["$bigint"])
    if "$complex" in data:
        re, im = data["$complex"]
        return complex(_decode_float(re), _decode_float(im))
    if "$tuple" in data:
        return tuple(decode(x) for x in data["$tuple"])
    if "$set" in data:
        return {_hashable(decode(x)) for x in data["$set"]}
    if "$dict" in data:
        return {_hashable(decode(k)): decode(v) for k, v in data["$dict"]}
    if "$array" in data:
        import numpy as np

        dtype = np.dtype(data["dtype"])
        if dtype.kind == "c":
            values = [complex(_decode_float(a), _decode_float(b)) for a, b in data["$array"]]
        else:
            values = [_decode_float(x) for x in data["$array"]]
        return np.array(values, dtype=dtype).reshape(data["shape"])
    if "$objarray" in data:
        import numpy as np

        out = np.empty(len(data["$objarray"]), dtype=object)
        out[:] = [decode(x) for x in data["$objarray"]]
        return out.reshape(data["shape"])
    if "$sympy" in data:
        return parse_srepr(data["$sympy"])
    if "$opaque" in data:
        return Opaque(data["$opaque"], data["repr"])
    raise ValueError(f"unknown encoded object with keys {sorted(data)}")


def _hashable(x):
    if isinstance(x, list):
        return tuple(_hashable(v) for v in x)
    return x


def parse_srepr(text):
    """Rebuild a SymPy object from its ``srepr`` text, admitting nothing else.

    Only SymPy's public names, literals, brackets, commas, unary minus and keyword
    arguments (``Symbol('x', real=True)``) are allowed; attribute access, dunder names
    and every builtin are refused. This keeps the grader from evaluating arbitrary text
    that came out of a student's kernel.
    """
    import keyword
    import tokenize

    import sympy

    allowed_ops = {"(", ")", "[", "]", ",", "=", "-", "+"}
    tokens = tokenize.generate_tokens(io.StringIO(text).readline)
    previous = None
    for tok in tokens:
        if tok.type == tokenize.NAME:
            name = tok.string
            if name.startswith("_") or keyword.iskeyword(name) and name not in (
                    "True", "False", "None"):
                raise ValueError(f"refused name {name!r} in a SymPy result")
        elif tok.type == tokenize.OP:
            if tok.string not in allowed_ops:
                raise ValueError(f"refused operator {tok.string!r} in a SymPy result")
            if tok.string == "=" and (previous is None or previous.type != tokenize.NAME):
                raise ValueError("malformed keyword argument in a SymPy result")
        elif tok.type not in (tokenize.NUMBER, tokenize.STRING, tokenize.NEWLINE,
                              tokenize.NL, tokenize.ENDMARKER):
            raise ValueError(f"refused token {tok.string!r} in a SymPy result")
        previous = tok
    namespace = {name: getattr(sympy, name) for name in dir(sympy) if not name.startswith("_")}
    namespace.update({"True": True, "False": False, "None": None})
    return eval(compile(text, "<sympy result>", "eval"), {"__builtins__": {}}, namespace)


# --------------------------------------------------------------------------- library targets


def _resolve(spec):
    """Return ``(owner, attribute, object)`` for ``"package.module:Qual.name"``, or None."""
    import importlib

    module_name, _, qualname = spec.partition(":")
    try:
        owner = importlib.import_module(module_name)
    except Exception:
        return None
    if not qualname:
        return None
    parts = qualname.split(".")
    for part in parts[:-1]:
        owner = getattr(owner, part, None)
        if owner is None:
            return None
    obj = getattr(owner, parts[-1], None)
    if obj is None:
        return None
    return owner, parts[-1], obj


def _target_objects(forbidden):
    """Return ``{id(obj): spec}`` for every forbidden object and its wrapped function."""
    targets = {}
    for spec in forbidden:
        resolved = _resolve(spec)
        if resolved is None:
            continue
        obj = resolved[2]
        targets[id(obj)] = spec
        wrapped = getattr(obj, "__wrapped__", None)
        if wrapped is not None:
            targets[id(wrapped)] = spec
    return targets


def _code_objects(code):
    yield code
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            yield from _code_objects(const)


def find_library_references(func, forbidden):
    """Return the forbidden library objects that the student's function refers to.

    The scan follows the names in the function's code (and nested code: lambdas,
    comprehensions, inner functions), looks them up in its globals, closure and default
    arguments, follows attribute chains through modules (``course.bezier.BezierCurve``),
    and descends into helper functions and classes the student defined in the same
    namespace. Aliases (``from course.bezier import BezierCurve as B``) are found
    because objects are compared by identity, not by name.

    Returns
    -------
    list of str
        The forbidden specs found, e.g. ``["course.bezier:BezierCurve"]``.
    """
    targets = _target_objects(forbidden)
    if not targets:
        return []
    found = []
    _scan(func, targets, found, set(), getattr(func, "__globals__", None), 0)
    return sorted(set(found))


def _scan(obj, targets, found, seen, home, depth):
    if depth > 6 or id(obj) in seen:
        return
    seen.add(id(obj))
    if isinstance(obj, type):
        for member in vars(obj).values():
            member = getattr(member, "__func__", member)
            if isinstance(member, types.FunctionType):
                _scan(member, targets, found, seen, home, depth + 1)
        return
    if isinstance(obj, (types.MethodType,)):
        _scan(obj.__func__, targets, found, seen, home, depth + 1)
        return
    if hasattr(obj, "func") and hasattr(obj, "args") and hasattr(obj, "keywords"):
        candidates = [obj.func, *obj.args, *obj.keywords.values()]  # functools.partial
        _check_candidates(candidates, set(), targets, found, seen, home, depth)
        return
    if not isinstance(obj, types.FunctionType):
        return
    names = set()
    for code in _code_objects(obj.__code__):
        names.update(code.co_names)
    env = obj.__globals__
    candidates = [env[n] for n in names if n in env]
    candidates += [getattr(builtins, n) for n in names if n not in env and hasattr(builtins, n)]
    for cell in obj.__closure__ or ():
        try:
            candidates.append(cell.cell_contents)
        except ValueError:  # an empty cell
            pass
    candidates += list(obj.__defaults__ or ())
    candidates += list((obj.__kwdefaults__ or {}).values())
    _check_candidates(candidates, names, targets, found, seen, home, depth)


def _check_candidates(candidates, names, targets, found, seen, home, depth):
    for candidate in candidates:
        if id(candidate) in targets:
            found.append(targets[id(candidate)])
        elif isinstance(candidate, types.ModuleType):
            _scan_module(candidate, names, targets, found, 0)
        elif _defined_by_student(candidate, home):
            _scan(candidate, targets, found, seen, home, depth + 1)
        elif isinstance(candidate, (list, tuple, dict)) and depth < 3:
            values = candidate.values() if isinstance(candidate, dict) else candidate
            _check_candidates(list(values)[:100], names, targets, found, seen, home, depth + 1)


def _scan_module(module, names, targets, found, depth):
    """Follow ``module.name`` chains for the names used in the code (already loaded only)."""
    if depth > 2:
        return
    attributes = vars(module)
    for name in names:
        if name not in attributes:
            continue
        value = attributes[name]
        if id(value) in targets:
            found.append(targets[id(value)])
        elif isinstance(value, types.ModuleType):
            _scan_module(value, names, targets, found, depth + 1)


def _defined_by_student(obj, home):
    """True for functions and classes defined in the student's namespace (``home``)."""
    if isinstance(obj, types.FunctionType):
        return home is not None and obj.__globals__ is home
    if isinstance(obj, (type, types.MethodType)) or hasattr(obj, "keywords"):
        module = getattr(obj, "__module__", None)
        return module in ("__main__", None) or (
            home is not None and module == home.get("__name__"))
    return False


# --------------------------------------------------------------------------- tripwires


_TRIPPED = []


def _tripwire_handler(spec):
    _TRIPPED.append(spec)
    raise LibraryCallDetected(spec)


def _tripwire_code(spec, freevars):
    """Code for ``def f(*args, **kwargs): tripwire(spec)`` with the given free variables."""
    lines = ["def _outer():"]
    for name in freevars:
        lines.append(f"    {name} = None")
    lines.append("    def _tripwire(*args, **kwargs):")
    for name in freevars:
        lines.append(f"        {name}")
    lines.append(f"        return {_TRIPWIRE_NAME}({spec!r})")
    lines.append("    return _tripwire")
    namespace = {}
    exec("\n".join(lines), namespace)
    return namespace["_outer"]().__code__


def _plain_tripwire(spec):
    def tripwire(*args, **kwargs):
        return _tripwire_handler(spec)

    return tripwire


def _install_tripwires(forbidden):
    """Replace each forbidden object's behaviour by a tripwire (child process only)."""
    setattr(builtins, _TRIPWIRE_NAME, _tripwire_handler)
    for spec in forbidden:
        resolved = _resolve(spec)
        if resolved is None:
            continue
        owner, attribute, obj = resolved
        target = obj
        if hasattr(obj, "cache_clear") and isinstance(getattr(obj, "__wrapped__", None),
                                                      types.FunctionType):
            obj.cache_clear()
            target = obj.__wrapped__
        try:
            if isinstance(target, types.FunctionType):
                target.__code__ = _tripwire_code(spec, target.__code__.co_freevars)
            elif isinstance(target, type):
                for name, member in list(vars(target).items()):
                    if isinstance(member, (types.FunctionType, staticmethod, classmethod)) and (
                            not name.startswith("_") or name in ("__init__", "__call__")):
                        setattr(target, name, _plain_tripwire(spec))
            else:
                setattr(owner, attribute, _plain_tripwire(spec))
        except (AttributeError, TypeError, ValueError):
            try:
                setattr(owner, attribute, _plain_tripwire(spec))
            except (AttributeError, TypeError):
                pass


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
    _install_tripwires(forbidden)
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
        ``mode`` (``"value"`` or ``"function"``), ``cases`` (for functions: a list of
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


def collect_answers(namespace, request_path, result_path):
    """Kernel-side entry point of ``python -m course grade``.

    Reads ``{item_id: {"name": ..., **request}}`` from ``request_path``, runs each answer
    found by name in ``namespace`` (the notebook's globals) and writes
    ``{item_id: outcome}`` to ``result_path``.
    """
    with open(request_path, encoding="utf-8") as stream:
        requests = json.load(stream)
    outcomes = {}
    for item_id, request in requests.items():
        try:
            answer = namespace.get(request["name"], MISSING)
            outcomes[item_id] = run_request(answer, request)
        except BaseException as exc:  # a broken answer must not lose the others
            outcomes[item_id] = {"status": "harness_error",
                                 "message": f"{type(exc).__name__}: {_safe_repr(exc, 200)}"}
    with open(result_path, "w", encoding="utf-8") as stream:
        json.dump(outcomes, stream)
