"""Library tripwires: find and stop calls to the library objects an item forbids.

:func:`find_library_references` scans a student's function statically (names, globals,
closures, defaults, helper functions); :func:`install_tripwires` replaces each forbidden
object's behaviour by a function that records the call and raises. Functions have their
``__code__`` swapped, classes their methods, so aliases made with ``from course.bezier
import BezierCurve as B`` trip too. Tripwires are installed only in the throw-away child
process that runs the student's answer. There :func:`hide_files` also makes the
forbidden objects' source files unreadable, so that no second copy of them can be loaded
past the tripwires. Standard library only.
"""

import builtins
import types

__all__ = ["TRIPPED", "LibraryCallDetected", "find_library_references", "forbidden_sources",
           "hide_files", "install_tripwires"]

#: The name under which the child's tripwire handler sits in ``builtins``.
_TRIPWIRE_NAME = "__course_grading_tripwire__"


class LibraryCallDetected(BaseException):
    """Raised by a tripwire. A BaseException, so that ``except Exception`` cannot hide it."""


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


TRIPPED = []


def _tripwire_handler(spec):
    TRIPPED.append(spec)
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


def install_tripwires(forbidden):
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


# --------------------------------------------------------------------------- hidden files


def forbidden_sources(forbidden):
    """The files holding the forbidden objects' source: their modules and cached bytecode.

    A student who reads them can load a second copy of the library past the tripwires
    (``importlib.reload``, ``spec_from_file_location``, ``exec`` of the text).
    """
    import os
    import sys

    files = set()
    for spec in forbidden:
        module = sys.modules.get(spec.partition(":")[0])
        source = getattr(module, "__file__", None)
        if not source:
            continue
        files.add(os.path.realpath(source))
        cache = os.path.join(os.path.dirname(source), "__pycache__")
        stem = os.path.splitext(os.path.basename(source))[0] + "."
        try:
            files.update(os.path.realpath(os.path.join(cache, name))
                         for name in os.listdir(cache) if name.startswith(stem))
        except OSError:
            pass
    return sorted(files)


class _Refuser:
    """A ``sys.meta_path`` finder that refuses to import the hidden modules again."""

    def __init__(self, names):
        self.names = frozenset(names)

    def find_spec(self, name, path=None, target=None):
        if name in self.names:
            raise ImportError(f"{name} cannot be loaded again while an answer is graded")


def hide_files(paths, modules=()):
    """Make ``paths`` (files and folders) unreadable to this process and its children.

    With Landlock (Linux 5.13+) the kernel refuses to open them for reading, by any
    route (``open``, ``os.open``, a subprocess, ``/proc/self/root/...``): the process
    keeps read access to every other file and may still write where it could. The
    modules already imported stay usable from ``sys.modules``. Without Landlock only
    Python's import system is guarded (a finder that refuses ``modules`` again), which
    a student can get round by reading the file with ``os.open``; the return value says
    which guard is in force: ``"landlock"`` or ``"import"``.
    """
    import linecache
    import sys

    linecache.clearcache()
    sys.meta_path.insert(0, _Refuser(modules))  # a reload goes through the finders
    try:
        return "landlock" if _landlock_hide(paths) else "import"
    except OSError:
        return "import"


_LANDLOCK_READ_FILE = 1 << 2
_SYSCALLS = {"x86_64": (444, 445, 446), "aarch64": (444, 445, 446)}


def _landlock_hide(paths):
    """Deny reading ``paths`` with a Landlock ruleset; False where Landlock is missing."""
    import ctypes
    import os
    import platform
    import struct

    numbers = _SYSCALLS.get(platform.machine())
    hidden = {os.path.realpath(p) for p in paths if os.path.exists(p)}
    if numbers is None or not hidden or not sys_platform_linux():
        return False
    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    create, add_rule, restrict = numbers
    attr = ctypes.create_string_buffer(struct.pack("=Q", _LANDLOCK_READ_FILE))
    ruleset = libc.syscall(ctypes.c_long(create), attr, ctypes.c_size_t(8),
                           ctypes.c_uint32(0))
    if ruleset < 0:
        return False
    try:
        def allow(path):
            try:
                fd = os.open(path, os.O_PATH | os.O_CLOEXEC)
            except OSError:
                return
            try:
                rule = ctypes.create_string_buffer(struct.pack("=Qi", _LANDLOCK_READ_FILE,
                                                               fd))
                libc.syscall(ctypes.c_long(add_rule), ctypes.c_int(ruleset),
                             ctypes.c_int(1), rule, ctypes.c_uint32(0))
            finally:
                os.close(fd)

        seen = set()

        def walk(folder):
            # Allow everything but the hidden paths: a rule for each sibling of a hidden
            # path's ancestors (Landlock rules cover whole trees, so no rule may sit on
            # a folder that holds something hidden).
            if folder in seen:
                return
            seen.add(folder)
            try:
                names = os.listdir(folder)
            except OSError:
                return
            for name in names:
                path = os.path.join(folder, name)
                real = os.path.realpath(path)
                if real in hidden:
                    continue
                if any(h.startswith(real.rstrip("/") + "/") for h in hidden):
                    walk(real)
                else:
                    allow(path)

        walk("/")
        if libc.prctl(38, 1, 0, 0, 0) != 0:  # PR_SET_NO_NEW_PRIVS, needed unprivileged
            return False
        return libc.syscall(ctypes.c_long(restrict), ctypes.c_int(ruleset),
                            ctypes.c_uint32(0)) == 0
    finally:
        os.close(ruleset)


def sys_platform_linux():
    import sys

    return sys.platform.startswith("linux")
