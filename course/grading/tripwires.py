"""Library tripwires: find and stop calls to the library objects an item forbids.

:func:`find_library_references` scans a student's function statically (names, globals,
closures, defaults, helper functions); :func:`install_tripwires` replaces each forbidden
object's behaviour by a function that records the call and raises. Functions have their
``__code__`` swapped, classes their methods, so aliases made with ``from course.bezier
import BezierCurve as B`` trip too. Tripwires are installed only in the throw-away child
process that runs the student's answer. Standard library only.
"""

import builtins
import types

__all__ = ["LibraryCallDetected", "TRIPPED", "find_library_references", "install_tripwires"]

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
