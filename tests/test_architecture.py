"""The shape of the package: no import cycles, layers that flow one way, small modules.

Every ``import`` in ``course/`` is read from the source (imports inside functions too),
so a cycle that only bites when some function runs is caught here, not by a student.

Layers, lowest first: the mathematics (every module that is not presentation or
grading), then ``course.plotting``, then ``course.widgets``, then what is built from the
widgets (gallery, book). Grading sits beside plotting and widgets: it may use the
mathematics, never the presentation.

Then the curve interface (``breaks`` on every kind, the private protocol called only
inside its class), one home for each helper (no private name from another home, no
re-export chain, every curve check through ``check_curve``, single-number checks in
``_validation``, the repository root once), teaching modules without tuning, and comment
hygiene. Each rule's checker is tested on a planted violation, so that it can fail.
"""

import ast
import functools
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "course"
MAX_LINES = 800

#: Layer of each top-level part of ``course``; a module may import its own layer or lower.
PRESENTATION = {"plotting": 1, "widgets": 2, "gallery": 3, "book": 3}
GRADING = "grading"


@functools.cache
def _tree(path):
    return ast.parse(path.read_text(encoding="utf-8"))


def parse(path):
    """The syntax tree of ``path``; the repository's files are parsed once per process
    (the rules below read every module many times over), planted ones each time."""
    if ROOT in path.parents:
        return _tree(path)
    return ast.parse(path.read_text(encoding="utf-8"))


def module_name(path):
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def all_modules():
    return {module_name(path): path for path in sorted(PACKAGE.rglob("*.py"))}


def imported(path, name, modules):
    """The course modules that ``path`` (module ``name``) imports, anywhere in its body."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(parse(path)):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")
                anchor = anchor[:len(anchor) - (node.level - 1)]
                base = ".".join(anchor + ([base] if base else []))
            # `from course.plotting import curves` names a submodule: an edge to it alone.
            subs = [f"{base}.{alias.name}" for alias in node.names]
            targets = subs if all(sub in modules for sub in subs) else [base]
        else:
            continue
        for target in targets:
            # `import course.plotting.curves` is an edge to the deepest course module named.
            while target and target not in modules:
                target = target.rpartition(".")[0]
            if target.startswith("course") and target != name:
                found.add(target)
    return found


def import_graph():
    modules = all_modules()
    return {name: imported(path, name, modules) for name, path in modules.items()}


def find_cycle(graph):
    """Return one import cycle as a list of modules, or None."""
    state, stack = {}, []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for successor in sorted(graph.get(node, ())):
            if state.get(successor) == "open":
                return stack[stack.index(successor):] + [successor]
            if successor not in state:
                cycle = visit(successor)
                if cycle:
                    return cycle
        stack.pop()
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state:
            cycle = visit(node)
            if cycle:
                return cycle
    return None


def part(name):
    pieces = name.split(".")
    return pieces[1] if len(pieces) > 1 else ""


def layer(name):
    return PRESENTATION.get(part(name), 0)


def test_the_cycle_finder_finds_a_cycle():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) is None


def test_no_import_cycles_among_course_modules():
    graph = import_graph()
    assert "course.curve" in graph["course.bspline"]  # the reader sees real imports
    cycle = find_cycle({name: {m for m in targets if m != "course"}
                        for name, targets in graph.items()})
    assert cycle is None, "import cycle: " + " -> ".join(cycle)


def test_layers_flow_one_way():
    wrong = []
    for name, targets in import_graph().items():
        if name == "course" or part(name) == "__main__":
            continue  # the package's lazy attribute table and the command line see all
        for target in targets:
            if target == "course":
                continue
            if part(name) == GRADING or part(target) == GRADING:
                if part(target) == GRADING and part(name) != GRADING:
                    wrong.append(f"{name} imports grading ({target})")
                elif part(name) == GRADING and layer(target) > 0:
                    wrong.append(f"grading imports the presentation ({name} -> {target})")
                continue
            if layer(target) > layer(name):
                wrong.append(f"{name} (layer {layer(name)}) imports {target} "
                             f"(layer {layer(target)})")
    assert not wrong, "\n".join(wrong)


@pytest.mark.parametrize("path", sorted(PACKAGE.rglob("*.py")), ids=lambda p: module_name(p))
def test_no_module_is_over_800_lines(path):
    lines = len(path.read_text(encoding="utf-8").splitlines())
    assert lines <= MAX_LINES, f"{path.relative_to(ROOT)} has {lines} lines"


# ------------------------------------------------------------- the curve interface

#: Private protocol of :class:`course.curve.Curve`: a subclass implements these, and only
#: the class itself (``self``, ``super()``) calls them; everyone else goes through the
#: public interface (``curve(lam, nu)``, ``curve.evaluate_checked(lam, nu)``).
CURVE_PROTOCOL = {"_evaluate", "_evaluate_one"}


def curve_kinds():
    """Every subclass of Curve defined in the package (the package imported in full)."""
    import importlib

    from course.curve import Curve

    for name in all_modules():
        if part(name) in ("widgets", "gallery", "book", "grading", "__main__"):
            continue  # presentation builds on the kinds; none defines one
        importlib.import_module(name)
    found, todo = set(), [Curve]
    while todo:
        for sub in todo.pop().__subclasses__():
            if sub.__module__.startswith("course.") and sub not in found:
                found.add(sub)
                todo.append(sub)
    return sorted(found, key=lambda c: f"{c.__module__}.{c.__qualname__}")


def test_the_curve_kinds_are_found():
    names = {kind.__name__ for kind in curve_kinds()}
    assert {"BezierCurve", "BSplineCurve", "NaturalSpline", "HermiteSpline", "NURBSCurve",
            "RationalBezierCurve", "PiecewiseCurve", "DerivativeCurve"} <= names


@pytest.mark.parametrize("kind", curve_kinds(), ids=lambda k: k.__name__)
def test_every_curve_kind_answers_breaks_as_a_property(kind):
    import inspect

    assert isinstance(inspect.getattr_static(kind, "breaks"), property), \
        f"{kind.__name__}.breaks must be a property (where its pieces meet)"
    assert not hasattr(kind, "span_breaks"), f"{kind.__name__} guesses breaks another way"
    for method in ("evaluate_checked", "derivative", "bernstein_form"):
        assert callable(getattr(kind, method, None)), f"{kind.__name__} has no {method}"


def _protocol_calls(tree):
    """``x._evaluate`` (and the rest of the protocol) where x is not self or super()."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and node.attr in CURVE_PROTOCOL:
            owner = node.value
            if isinstance(owner, ast.Name) and owner.id in ("self", "cls"):
                continue
            if isinstance(owner, ast.Call) and getattr(owner.func, "id", None) == "super":
                continue
            yield node.lineno, ast.unparse(node)


def test_the_private_protocol_is_called_only_inside_its_class():
    wrong = []
    for path in sorted(PACKAGE.rglob("*.py")) + sorted((ROOT / "benchmarks").rglob("*.py")):
        tree = parse(path)
        wrong += [f"{path.relative_to(ROOT)}:{line}: {text}"
                  for line, text in _protocol_calls(tree)]
    assert not wrong, "use curve.evaluate_checked(lam, nu):\n" + "\n".join(wrong)


def test_the_protocol_check_catches_a_call_from_outside():
    tree = ast.parse("def f(curve, lam):\n    return curve._evaluate(lam, 0)\n"
                     "class C:\n    def g(self, lam):\n        return self._evaluate(lam, 0)\n")
    assert [text for _, text in _protocol_calls(tree)] == ["curve._evaluate"]


# ------------------------------------------------------------- private names

def folder(name, modules):
    """The package folder a module lives in (a package's own name for its __init__)."""
    path = modules.get(name)
    if path is not None and path.name == "__init__.py":
        return name
    return name.rpartition(".")[0]


def private_imports(path, name, modules):
    """``(line, target, private name)`` for each private name imported from elsewhere.

    A private name (``_x``) may be imported only between modules of one package folder
    below ``course`` (``course.plotting.*`` among themselves, say). The top-level modules
    of ``course`` are each their own home: they share public names only (a private
    *module*, like ``course._validation``, is imported for its public names). Attribute
    access on an imported module (``styles._line_style``) counts too.
    """
    home = folder(name, modules)
    tree = parse(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]

    def allowed(target):
        there = folder(target, modules)
        return home != "course" and (there == home or there.startswith(home + "."))

    aliases, found = {}, []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")
                anchor = anchor[:len(anchor) - (node.level - 1)]
                base = ".".join(anchor + ([base] if base else []))
            if not base.startswith("course"):
                continue
            for alias in node.names:
                if f"{base}.{alias.name}" in modules:
                    aliases[alias.asname or alias.name] = f"{base}.{alias.name}"
                elif alias.name.startswith("_") and not alias.name.startswith("__") \
                        and not allowed(base):
                    found.append((node.lineno, base, alias.name))
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("course") and alias.asname:
                    aliases[alias.asname] = alias.name
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) \
                and node.value.id in aliases and node.attr.startswith("_") \
                and not node.attr.startswith("__") and not allowed(aliases[node.value.id]):
            found.append((node.lineno, aliases[node.value.id], node.attr))
    return found


def test_no_private_name_is_imported_from_another_home():
    modules = all_modules()
    found = {(name, target, private): line for name, path in modules.items()
             for line, target, private in private_imports(path, name, modules)}
    wrong = [f"{name}:{line} imports {private} from {target}"
             for (name, target, private), line in sorted(found.items())]
    assert not wrong, "\n".join(wrong)


def test_the_private_import_check_catches_one(tmp_path):
    package = tmp_path / "course"
    package.mkdir()
    source = package / "nurbs.py"
    source.write_text("from course.bspline import _check_order\n"
                      "from course import styles as s\nx = s._line_style\n"
                      "from course._validation import as_int\n")
    modules = {"course.nurbs": source, "course.bspline": source, "course.styles": source,
               "course._validation": source}
    found = private_imports(source, "course.nurbs", modules)
    assert sorted(private for _, _, private in found) == ["_check_order", "_line_style"]


# ------------------------------------------------------------- one home for each check

def _functions(tree):
    """Every function of a module, with the nodes of its own body (nested ones apart)."""
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield node


def _kind_names(test):
    """The class names a kind test names: ``isinstance(x, A)``, ``(A, B)``, ``type(x) is A``."""
    if isinstance(test, ast.Call) and getattr(test.func, "id", None) == "isinstance" \
            and len(test.args) == 2:
        target = test.args[1]
        items = target.elts if isinstance(target, ast.Tuple) else [target]
        return {item.id if isinstance(item, ast.Name) else getattr(item, "attr", None)
                for item in items} - {None}
    if isinstance(test, ast.Compare) and isinstance(test.left, ast.Call) \
            and getattr(test.left.func, "id", None) == "type" \
            and all(isinstance(op, (ast.Is, ast.Eq, ast.IsNot, ast.NotEq)) for op in test.ops):
        return {c.id if isinstance(c, ast.Name) else getattr(c, "attr", None)
                for c in test.comparators} - {None}
    return set()


def kind_ladders(tree, kinds):
    """``(line, function, kinds)`` for each function that tests two or more curve kinds.

    A function that asks "is it a Bézier curve? a B-spline? a NURBS curve?" and does
    something different for each is a ladder on the kind of curve: the interface
    (``breaks``, ``bernstein_form()``, ``basis(lam)``, ...) should answer instead. One
    kind named alone is a requirement ("this construction needs a B-spline"), not a ladder.
    """
    found = []
    for function in _functions(tree):
        named = set()
        for node in ast.walk(function):
            named |= _kind_names(node) & kinds
        if len(named) >= 2:
            found.append((function.lineno, function.name, sorted(named)))
    return found


def _course_sources():
    for path in sorted(PACKAGE.rglob("*.py")):
        yield module_name(path), path, parse(path)


def test_no_function_ladders_on_the_kind_of_curve():
    kinds = {kind.__name__ for kind in curve_kinds()} | {"Curve"}
    wrong = [f"{name}:{line} {function} tests {', '.join(named)}"
             for name, _, tree in _course_sources()
             for line, function, named in kind_ladders(tree, kinds)]
    assert not wrong, "ask the curve interface instead:\n" + "\n".join(wrong)


def test_the_ladder_check_catches_one():
    tree = ast.parse("def f(curve):\n    if isinstance(curve, BezierCurve):\n        return 1\n"
                     "    elif type(curve) is NURBSCurve:\n        return 2\n"
                     "def g(curve):\n    if not isinstance(curve, BSplineCurve):\n"
                     "        raise TypeError('needs a B-spline')\n")
    kinds = {"BezierCurve", "NURBSCurve", "BSplineCurve"}
    assert kind_ladders(tree, kinds) == [(1, "f", ["BezierCurve", "NURBSCurve"])]


def own_curve_checks(tree):
    """Lines that check "is this a course curve" without :func:`check_curve`.

    ``if not isinstance(x, Curve): raise ...`` written out, or the message itself.
    """
    found = []
    for node in ast.walk(tree):
        negated = isinstance(node, ast.If) and isinstance(node.test, ast.UnaryOp) \
            and isinstance(node.test.op, ast.Not)
        if negated and "Curve" in _kind_names(node.test.operand) \
                and any(isinstance(n, ast.Raise) for n in ast.walk(node)):
            found.append(node.lineno)
        elif isinstance(node, ast.Constant) and isinstance(node.value, str) \
                and "must be a course curve" in node.value:
            found.append(node.lineno)
    return sorted(set(found))


def test_every_course_curve_check_goes_through_check_curve():
    wrong = [f"{name}:{line}" for name, _, tree in _course_sources()
             if name != "course._curve_checks" for line in own_curve_checks(tree)]
    assert not wrong, "use course._curve_checks.check_curve:\n" + "\n".join(wrong)


def test_the_curve_check_check_catches_one():
    tree = ast.parse("def f(a):\n    if not isinstance(a, Curve):\n"
                     "        raise TypeError('a must be a curve')\n"
                     "def g(b):\n    raise TypeError(f'{b} must be a course curve')\n"
                     "def h(c):\n    return check_curve(c)\n")
    assert own_curve_checks(tree) == [2, 5]


def single_number_checks(tree):
    """``(line, function)`` where a function tests ``x.ndim != 0`` (or ``np.ndim(x) != 0``)
    itself: the check that one number was given, which lives in ``course._validation``."""
    found = []
    for function in _functions(tree):
        for node in ast.walk(function):
            if isinstance(node, ast.Compare) and len(node.ops) == 1 \
                    and isinstance(node.ops[0], ast.NotEq) \
                    and isinstance(node.comparators[0], ast.Constant) \
                    and node.comparators[0].value == 0:
                left = node.left
                if (isinstance(left, ast.Attribute) and left.attr == "ndim") or \
                        (isinstance(left, ast.Call) and getattr(left.func, "attr", None) == "ndim"):
                    found.append((node.lineno, function.name))
    return found


#: Checks that other work in progress owns (knot removal is being reworked): each entry
#: must still be needed, so that the set only shrinks.
SINGLE_NUMBER_ELSEWHERE = set()


def test_single_number_checks_live_in_validation():
    found = {(name, function): line for name, _, tree in _course_sources()
             if name != "course._validation" for line, function in single_number_checks(tree)}
    wrong = [f"{name}:{line} {function}" for (name, function), line in sorted(found.items())
             if (name, function) not in SINGLE_NUMBER_ELSEWHERE]
    assert not wrong, ("use course._validation.as_single_number, as_positive_number or "
                       "as_single_parameter:\n" + "\n".join(wrong))
    stale = SINGLE_NUMBER_ELSEWHERE - set(found)
    assert not stale, f"no longer needed, remove: {sorted(stale)}"


def test_the_single_number_check_catches_one():
    tree = ast.parse("def f(x):\n    if x.ndim != 0:\n        raise ValueError('one')\n"
                     "def g(x):\n    return np.ndim(x) != 0\n"
                     "def h(x):\n    return x.ndim == 0\n")
    assert single_number_checks(tree) == [(2, "f"), (5, "g")]


def root_definitions(tree, depth):
    """Lines that derive the repository root from a file's path.

    ``depth`` is how many folders up the module's own file is from the root
    (``course/x.py``: 2). ``Path(__file__).parent`` climbs one, ``.parents[k]`` k + 1,
    ``os.path.dirname`` one; ``course.__file__`` starts at ``course/__init__.py``.
    """
    def climb(node):
        if isinstance(node, ast.Name) and node.id == "__file__":
            return 0, depth
        if isinstance(node, ast.Attribute) and node.attr == "__file__":
            return 0, ast.unparse(node.value).count(".") + 2
        if isinstance(node, ast.Attribute) and node.attr == "parent":
            inner = climb(node.value)
            return inner and (inner[0] + 1, inner[1])
        if isinstance(node, ast.Subscript) and getattr(node.value, "attr", None) == "parents" \
                and isinstance(node.slice, ast.Constant):
            inner = climb(node.value.value)
            return inner and (inner[0] + node.slice.value + 1, inner[1])
        if isinstance(node, ast.Call):
            name = ast.unparse(node.func)
            if name.endswith("dirname") and node.args:
                inner = climb(node.args[0])
                return inner and (inner[0] + 1, inner[1])
            if name.endswith(("resolve", "absolute")) and isinstance(node.func, ast.Attribute):
                return climb(node.func.value)
            if name.endswith(("Path", "abspath", "realpath")) and node.args:
                return climb(node.args[0])
        return None

    found = set()
    for node in ast.walk(tree):
        got = climb(node)
        if got and got[0] >= got[1]:
            found.add(node.lineno)
    return sorted(found)


#: Other work in progress owns grading; each entry must still be needed.
ROOT_ELSEWHERE = set()


def test_the_repository_root_is_defined_once():
    found = {}
    for name, path, tree in _course_sources():
        depth = len(path.relative_to(ROOT).parts)
        for line in root_definitions(tree, depth):
            found.setdefault(name, line)
    assert list(found).count("course._paths") == 1
    wrong = [f"{name}:{line}" for name, line in sorted(found.items())
             if name != "course._paths" and name not in ROOT_ELSEWHERE]
    assert not wrong, "import ROOT from course._paths:\n" + "\n".join(wrong)
    stale = ROOT_ELSEWHERE - set(found)
    assert not stale, f"no longer needed, remove: {sorted(stale)}"


def test_the_root_check_catches_one():
    tree = ast.parse("import pathlib, os, course\n"
                     "A = pathlib.Path(__file__).resolve().parent.parent\n"
                     "B = pathlib.Path(__file__).resolve().parent / 'templates'\n"
                     "C = pathlib.Path(course.__file__).parents[1]\n"
                     "D = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))\n")
    assert root_definitions(tree, 2) == [2, 4, 5]


# ------------------------------------------------------------- re-export chains

def chained_imports(name, path, tree, modules):
    """``(line, imported name, home)``: a class or function imported from a course module
    that is not its home, where the home is a public module (a package's ``__init__``
    and a private module's public face are homes for what they gather)."""
    import importlib
    import inspect

    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.ImportFrom):
            continue
        base = node.module or ""
        if node.level:
            anchor = package.split(".")
            anchor = anchor[:len(anchor) - (node.level - 1)]
            base = ".".join(anchor + ([base] if base else []))
        source = modules.get(base)
        if source is None or source.name == "__init__.py":
            continue
        module = importlib.import_module(base)
        for alias in node.names:
            value = getattr(module, alias.name, None)
            home = getattr(value, "__module__", None) or ""
            if (inspect.isclass(value) or inspect.isfunction(value)) and home != base \
                    and home.startswith("course.") \
                    and not home.rpartition(".")[2].startswith("_"):
                found.append((node.lineno, alias.name, home))
    return found


def test_names_are_imported_from_their_home():
    """A public name comes from the module that defines it, not through another one.

    Grading is left out: its item and sandbox modules still pass on the wire types and
    the result record, for tests that import them there (issue 25 lists them).
    """
    modules = all_modules()
    wrong = [f"{name}:{line} imports {imported} through a module that is not {home}"
             for name, path, tree in _course_sources() if part(name) != GRADING
             for line, imported, home in chained_imports(name, path, tree, modules)]
    assert not wrong, "\n".join(wrong)


def test_the_chain_check_catches_one(tmp_path):
    source = tmp_path / "geometry.py"
    source.write_text("from course.bezier import BezierCurve\n"
                      "from course.geometry import curvature\n"
                      "from course.intersections import bezier_pieces\n")
    modules = {"course.bezier": PACKAGE / "bezier.py", "course.geometry": PACKAGE / "geometry.py",
               "course.intersections": PACKAGE / "intersections.py"}
    tree = ast.parse(source.read_text())
    assert chained_imports("course.other", source, tree, modules) == []
    source.write_text("from course.bezier import BezierSurface\n")
    import course.bezier

    course.bezier.BezierSurface = __import__("course.bezier_surface").bezier_surface.BezierSurface
    try:
        found = chained_imports("course.other", source, ast.parse(source.read_text()), modules)
    finally:
        del course.bezier.BezierSurface
    assert found == [(1, "BezierSurface", "course.bezier_surface")]


# ------------------------------------------------------------- hygiene

def comment_faults(text):
    """``(line, why)`` for a ``# noqa`` that names no rule, and a comment that says when.

    A comment says why; "(issue 16)", "as before" or "used to" say when, and go stale.
    """
    import io
    import re
    import tokenize

    found = []
    for token in tokenize.generate_tokens(io.StringIO(text).readline):
        if token.type != tokenize.COMMENT:
            continue
        comment = token.string
        if re.search(r"#\s*noqa(?!:\s*[A-Z]+[0-9]+)", comment, re.IGNORECASE):
            found.append((token.start[0], "noqa without a rule"))
        if re.search(r"\(issue \d+\)|\bas before\b|\bused to\b|\bno longer\b", comment,
                     re.IGNORECASE):
            found.append((token.start[0], "says when"))
    return found


@pytest.mark.parametrize("folder", ["course", "benchmarks", "tests"])
def test_comments_name_their_rule_and_say_why(folder):
    wrong = []
    for path in sorted((ROOT / folder).rglob("*.py")):
        if "grading_fixtures" in path.parts:
            continue  # the grader's adversarial notebooks are data
        text = path.read_text(encoding="utf-8")
        faults = comment_faults(text)
        if folder == "tests":  # tests may say "no longer" of what they check
            faults = [f for f in faults if f[1] == "noqa without a rule"]
        wrong += [f"{path.relative_to(ROOT)}:{line}: {why}" for line, why in faults]
    assert not wrong, "\n".join(wrong)


def test_the_comment_check_catches_both():
    text = ("x = 1  # noqa\ny = 2  # noqa: E731 - a lambda reads better here\n"
            "z = 3  # as before, the slow path (issue 16)\nw = 4  # why: the span is closed\n"
            "s = '# noqa'\n")
    assert comment_faults(text) == [(1, "noqa without a rule"), (3, "says when")]


# ------------------------------------------------------------- teaching code first

#: The modules a student opens to read an algorithm of the lesson.
TEACHING = ("course.curve", "course.bezier", "course.bspline", "course.nurbs")
#: What tuning looks like: the kernels' size thresholds and span tables, and exact type
#: tests (``x.__class__ is int``) that skip a check.
TUNING_NAMES = {"SMALL", "CHUNK", "SpanLocator"}


def tuning_in(tree):
    """``(line, what)`` for each piece of tuning in a teaching module."""
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            found += [(node.lineno, alias.name) for alias in node.names
                      if alias.name in TUNING_NAMES]
        elif isinstance(node, ast.Attribute) and node.attr in TUNING_NAMES:
            found.append((node.lineno, ast.unparse(node)))
        elif isinstance(node, ast.Compare) and isinstance(node.left, ast.Attribute) \
                and node.left.attr == "__class__":
            found.append((node.lineno, ast.unparse(node)))
    return found


@pytest.mark.parametrize("name", TEACHING)
def test_teaching_modules_leave_the_tuning_to_their_kernels(name):
    path = all_modules()[name]
    wrong = [f"{name}:{line}: {what}"
             for line, what in tuning_in(parse(path))]
    assert not wrong, "move it to a private kernel module:\n" + "\n".join(wrong)


def test_the_tuning_check_catches_one():
    tree = ast.parse("from course._piecewise import SMALL, PiecewisePolynomial\n"
                     "def f(self, lam, nu):\n    if nu.__class__ is int and lam.size < SMALL:\n"
                     "        return _piecewise.CHUNK\n")
    assert tuning_in(tree) == [(1, "SMALL"), (3, "nu.__class__ is int"),
                               (4, "_piecewise.CHUNK")]
