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
