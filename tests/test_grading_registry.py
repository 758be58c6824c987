"""course.grading.registry: explicit catalogues, extras from the environment, clear errors.

The registry loads ``CATALOGUES`` plus ``COURSE_GRADING_CATALOGUES``; it counts as loaded
only after a load succeeded, so a broken extra gives the same error on every call. The
item classes in ``items.py`` hold no global state, and imports flow one way.
"""

import ast
import pathlib
import subprocess
import sys

import pytest

from course.grading import registry
from course.grading.items import Notebook
from course.grading.registry import CatalogueError

GRADING = pathlib.Path(registry.__file__).parent
CATALOGUE_DIR = GRADING / "catalogue"


@pytest.fixture
def fresh(monkeypatch):
    """A registry that has never loaded (as in a new kernel), without extras."""
    monkeypatch.delenv(registry.EXTRA_CATALOGUES, raising=False)
    monkeypatch.setattr(registry, "_loaded", None)
    return monkeypatch


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


GOOD = '''
from course.grading.items import Notebook

NOTEBOOK = Notebook("extra-notebook")
NOTEBOOK.choice("extra-choice", 1, answer="yes", options=("yes", "no"))
'''


# --------------------------------------------------------------------------- the list


def test_every_catalogue_module_is_listed_and_defines_a_notebook():
    files = sorted(p.stem for p in CATALOGUE_DIR.glob("*.py") if p.stem != "__init__")
    listed = sorted(entry.rsplit(".", 1)[1] for entry in registry.CATALOGUES)
    assert listed == files  # a new module without its line in CATALOGUES fails here
    for entry in registry.CATALOGUES:
        notebook = registry.load_module(entry)
        assert isinstance(notebook, Notebook) and notebook.items, entry
        assert all(item.notebook == notebook.name for item in notebook.items)


def test_catalogue_order_is_the_listing_order(fresh):
    names = [nb.name for nb in registry.notebooks()]
    assert names == [registry.load_module(e).name for e in registry.CATALOGUES]
    first = registry.all_items()[0]
    assert first.notebook == names[0]


def test_importing_catalogues_loads_nothing():
    code = ("import importlib, course.grading.registry as r\n"
            "for e in r.CATALOGUES: importlib.import_module(e)\n"
            "assert r._loaded is None, 'importing a catalogue loaded the registry'\n"
            "print(len(r.all_items()))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert int(out.stdout) > 50


def test_adding_a_catalogue_is_one_entry(fresh, tmp_path):
    _write(tmp_path, "my_new_catalogue.py", GOOD)
    fresh.syspath_prepend(str(tmp_path))
    with pytest.raises(KeyError, match="extra-choice"):
        registry.get_item("extra-choice")
    fresh.setattr(registry, "CATALOGUES", registry.CATALOGUES + ("my_new_catalogue",))
    assert registry.get_item("extra-choice").notebook == "extra-notebook"
    assert registry.get_item("hermite-matrix").points == 2


def test_notebook_kind_reaches_its_items():
    nb = Notebook("02-natural-splines", kind="lesson")
    item = nb.choice("lesson-kind", 1, answer="a", options=("a", "b"))
    assert item.notebook_kind == "lesson"
    assert registry.get_item("hermite-matrix").notebook_kind == "exercise"
    with pytest.raises(ValueError, match="kind must be one of"):
        Notebook("x", kind="homework")


# --------------------------------------------------------------------------- extras


def test_extra_module_from_the_environment_comes_and_goes(fresh, tmp_path):
    path = _write(tmp_path, "extra.py", GOOD)
    fresh.setenv(registry.EXTRA_CATALOGUES, path)
    assert registry.get_item("extra-choice").notebook == "extra-notebook"
    assert "extra-notebook" in registry.notebook_names()
    fresh.delenv(registry.EXTRA_CATALOGUES)
    with pytest.raises(KeyError):
        registry.get_item("extra-choice")


def _error_twice(call):
    messages = []
    for _ in range(2):
        with pytest.raises(CatalogueError) as info:
            call()
        messages.append(str(info.value))
    assert messages[0] == messages[1]
    return messages[0]


def test_missing_module_gives_the_same_error_every_time(fresh):
    """A missing catalogue module must not let a second get_item return the other items
    quietly."""
    fresh.setenv(registry.EXTRA_CATALOGUES, "no_such_module")
    message = _error_twice(lambda: registry.get_item("hermite-matrix"))
    assert "'no_such_module'" in message and registry.EXTRA_CATALOGUES in message
    assert "no module named" in message
    assert _error_twice(registry.all_items) == message
    assert _error_twice(lambda: registry.items_for("03-hermite")) == message
    assert registry._loaded is None
    fresh.delenv(registry.EXTRA_CATALOGUES)  # fixed: the registry loads again
    assert registry.get_item("hermite-matrix").points == 2


def test_missing_module_in_a_new_process_fails_twice_the_same_way():
    code = ("from course.grading.registry import get_item\n"
            "msgs = []\n"
            "for _ in range(2):\n"
            "    try:\n"
            "        get_item('hermite-matrix')\n"
            "    except ValueError as exc:\n"
            "        msgs.append(str(exc))\n"
            "assert len(msgs) == 2 and msgs[0] == msgs[1], msgs\n"
            "print(msgs[0])")
    env = {**__import__("os").environ, registry.EXTRA_CATALOGUES: "no_such_module"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "no_such_module" in out.stdout


@pytest.mark.parametrize("text, reason", [
    ("raise RuntimeError('half-written catalogue')",
     "importing it raised RuntimeError: half-written catalogue"),
    ("x = 1 +", "importing it raised SyntaxError"),
    ("from course.grading.items import Notebook\nnb = Notebook('x')\n",
     "must define NOTEBOOK"),
    ("from course.grading.items import Notebook\nNOTEBOOK = Notebook('dup')\n"
     "NOTEBOOK.choice('hermite-matrix', 1, answer='a', options=('a', 'b'))\n",
     "duplicate item id 'hermite-matrix': in notebooks '03-hermite' and 'dup'"),
    ("from course.grading.items import Notebook\nNOTEBOOK = Notebook('03-hermite')\n",
     "exercise notebook '03-hermite' is declared by two catalogues"),
])
def test_broken_extra_file_gives_the_same_clear_error(fresh, tmp_path, text, reason):
    path = _write(tmp_path, "broken.py", text)
    fresh.setenv(registry.EXTRA_CATALOGUES, path)
    message = _error_twice(lambda: registry.get_item("hermite-matrix"))
    assert reason in message
    if "duplicate" not in reason and "two catalogues" not in reason:
        assert path in message


def test_missing_file_and_good_extra_after_a_bad_one(fresh, tmp_path):
    good = _write(tmp_path, "good.py", GOOD)
    missing = str(tmp_path / "missing.py")
    fresh.setenv(registry.EXTRA_CATALOGUES, good + ":" + missing)
    message = _error_twice(lambda: registry.get_item("extra-choice"))
    assert "missing.py" in message and "no such file" in message
    fresh.setenv(registry.EXTRA_CATALOGUES, good)
    assert registry.get_item("extra-choice").points == 1


def test_get_item_rejects_an_unknown_or_non_string_id():
    with pytest.raises(KeyError, match="unknown exercise id 'no-such-id'"):
        registry.get_item("no-such-id")
    with pytest.raises(TypeError, match="item id is a string"):
        registry.get_item(["hermite-matrix"])


def test_build_rejects_duplicates_across_notebooks():
    a, b = Notebook("a"), Notebook("b")
    a.choice("same-id", 1, answer="x", options=("x", "y"))
    b.choice("same-id", 1, answer="x", options=("x", "y"))
    with pytest.raises(CatalogueError, match="duplicate item id 'same-id'"):
        registry.build([a, b])
    assert list(registry.build([a])) == ["same-id"]


# --------------------------------------------------------------------------- structure


def _imports(path, package):
    """Module names imported anywhere in a file (inside functions too)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            base = node.module
            if node.level:
                base = ".".join(package.split(".")[:len(package.split(".")) + 1 - node.level]
                                + [node.module])
            found.add(base)
            found.update(f"{base}.{alias.name}" for alias in node.names)
    return found


def _grading_modules():
    modules = {}
    for path in sorted(GRADING.rglob("*.py")):
        parts = path.relative_to(GRADING.parent.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        package = name if parts[-1] == "__init__" else name.rsplit(".", 1)[0]
        modules[name] = (path, package)
    return modules


def test_no_import_cycle_in_grading():
    modules = _grading_modules()
    graph = {name: sorted(m for m in _imports(path, pkg) if m in modules and m != name)
             for name, (path, pkg) in modules.items()}
    # ``from course.grading import compare`` is an edge to the submodule, not the package
    for name, (path, _pkg) in modules.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module in modules and all(
                    f"{node.module}.{a.name}" in modules for a in node.names):
                graph[name] = [m for m in graph[name] if m != node.module]
    state, stack = {}, []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for nxt in graph[node]:
            if state.get(nxt) == "open":
                cycle = stack[stack.index(nxt):] + [nxt]
                pytest.fail("import cycle: " + " -> ".join(cycle))
            if nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = "done"

    for node in graph:
        if node not in state:
            visit(node)
    assert "course.grading.items" in graph["course.grading.registry"]
    assert not any(m.startswith(("course.grading.registry", "course.grading.catalogue"))
                   for m in graph["course.grading.items"])


def test_items_module_has_no_global_state():
    tree = ast.parse((GRADING / "items.py").read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        assert not isinstance(node, ast.Global), f"`global` at line {node.lineno}"
    for node in tree.body:
        if isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            if [getattr(t, "id", None) for t in targets] == ["__all__"]:
                continue
            value = node.value
            assert not isinstance(value, (ast.Dict, ast.List, ast.Set, ast.DictComp,
                                          ast.ListComp, ast.SetComp)), \
                f"a mutable module-level value at line {node.lineno}"
            if isinstance(value, ast.Call):
                func = value.func
                called = func.id if isinstance(func, ast.Name) else getattr(func, "attr", "")
                assert called in {"compile"}, f"module-level call at line {node.lineno}"
    before = [item.id for item in registry.all_items()]
    nb = Notebook("scratch")
    nb.choice("scratch-choice", 1, answer="a", options=("a", "b"))
    assert [item.id for item in registry.all_items()] == before


def test_a_lesson_may_share_its_stem_with_an_exercise(fresh, tmp_path):
    """Lesson items of notebooks/02-natural-splines do not join the exercise's grade."""
    _write(tmp_path, "lesson_natural.py",
           "from course.grading.items import Notebook\n"
           "NOTEBOOK = Notebook('02-natural-splines', kind='lesson')\n"
           "NOTEBOOK.choice('lesson-natural-try', 1, answer='a', options=('a', 'b'))\n")
    fresh.syspath_prepend(str(tmp_path))
    # just the exercise and this lesson (the course's own lesson 02 uses the stem too)
    fresh.setattr(registry, "CATALOGUES", ("course.grading.catalogue.natural_splines",
                                           "lesson_natural"))
    exercise = registry.items_for("02-natural-splines")
    assert exercise and all(item.notebook_kind == "exercise" for item in exercise)
    assert "lesson-natural-try" not in {item.id for item in exercise}
    lesson = registry.items_for("02-natural-splines", kind="lesson")
    assert [item.id for item in lesson] == ["lesson-natural-try"]
    assert registry.get_item("lesson-natural-try").notebook_kind == "lesson"
    assert "02-natural-splines" in registry.notebook_names("lesson")
