"""The shape of the package: no import cycles, layers that flow one way, small modules.

Every ``import`` in ``course/`` is read from the source (imports inside functions too),
so a cycle that only bites when some function runs is caught here, not by a student.

Layers, lowest first: the mathematics (every module that is not presentation or
grading), then ``course.plotting``, then ``course.widgets``, then what is built from the
widgets (gallery, book). Grading sits beside plotting and widgets: it may use the
mathematics, never the presentation.
"""

import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "course"
MAX_LINES = 800

#: Layer of each top-level part of ``course``; a module may import its own layer or lower.
PRESENTATION = {"plotting": 1, "widgets": 2, "gallery": 3, "book": 3}
GRADING = "grading"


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
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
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
        tree = ast.parse(path.read_text(encoding="utf-8"))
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
    tree = ast.parse(path.read_text(encoding="utf-8"))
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
