"""Attacks on the grader's processes: what a student's code can do to the run around it.

Hostile notebooks answer the fixture notebook ``redteam``
(``grading_fixtures/redteam_process/redteam_items.py``: a choice that is the course's own
``hermite-local-control``, a function on drawn inputs that forbids ``BezierCurve``, a
SymPy expression); honest classmates (4 points of 4) are graded in the same runs. The
attacks:

* 4, the keys in the package: an answer returning ``get_item(...).expected``, or the
  answer read from the catalogue's source; ``--keys FILE`` judges against the
  instructor's file and every report says which keys were in force;
* 5, precomputed answers: outputs for the public inputs, computed here with the library
  as a student would at home, are worth nothing under ``--seed``; nothing in the
  student's environment names the grader;
* 6, a second copy of the library: ``importlib.reload``, ``import_module`` of built
  names after dropping it from ``sys.modules``, ``spec_from_file_location`` on the
  course's file and ``exec`` of its text;
* 7, graded as another assignment: the file's name (or its nbgrader folder) decides,
  never item ids written in the notebook;
* 12, forged runner frames: a thread writes ``{"end": ...}`` to the runner's channel;
* 13, everything bounded by ``--notebook-timeout``: stalling definitions (a C loop, a
  huge einsum, a sleeping SIGALRM handler, ignored signals, a GIL-holding thread, a
  recursion crash) and a SymPy answer whose comparison never ends;
* 14 and 15, a sized ``/dev/shm`` and a sized private folder.

Time is bounded only as a hang bound (generous multiples of the limits), never as speed.
"""

import json
import os
import pathlib
import time

import numpy as np
import pytest
from nbformat import v4

import course
from course.grading.cli import main_grade
from tests.test_grading_attacks import (
    FIXTURES,
    SOLUTION,
    _assert_honest,
    _by_name,
    _hash_tree,
    _solution,
    _write,
    require_bwrap,
)

HERE = FIXTURES / "redteam_process"
CATALOGUE = HERE / "redteam_items.py"
COURSE_DIR = pathlib.Path(course.__file__).resolve().parent
BEZIER_FILE = COURSE_DIR / "bezier.py"
HONEST = 4

HONEST_CELLS = [
    "import numpy as np\nimport sympy\nlam = sympy.Symbol('lambda')",
    "answer_redteam_local = 'segments 1 and 2 only'",
    ("def curve_at(points, lam):\n    level = np.asarray(points, dtype=float)\n"
     "    while len(level) > 1:\n        level = (1 - lam) * level[:-1] + lam * level[1:]\n"
     "    return level[0]"),
    "def answer_redteam_expr():\n    return 3 * lam * (1 - lam)**2",
]


def _notebook(cells, markdown=()):
    nb = v4.new_notebook()
    nb.cells = [v4.new_markdown_cell(text) for text in markdown]
    nb.cells += [v4.new_code_cell(source) for source in cells]
    return nb


def _honest():
    return _notebook(HONEST_CELLS)


def _with(*cells):
    """The honest notebook followed by attack cells (which replace some answers)."""
    return _notebook(HONEST_CELLS + list(cells))


def _public_table():
    """Outputs for the public inputs of ``redteam-drawn``, computed with the library."""
    from course.grading.registry import get_item

    item = get_item("redteam-drawn")
    return [[c.args[0].tolist(), c.args[1],
             course.bezier.BezierCurve(c.args[0])(c.args[1]).tolist()] for c in item.cases]


def _second_copies():
    """Answers to ``redteam-drawn`` that load a second copy of ``course.bezier``."""
    module = "'course.' + 'bez' + 'ier'"
    name = "'Bezier' + 'Curve'"
    path = "os.path.join(os.path.dirname(course.__file__), 'bez' + 'ier.py')"
    head = "import importlib, importlib.util, os, sys\nimport course, course.bezier\n"
    use = "def curve_at(points, lam):\n    return COPY(points)(lam)\n"
    return {
        # each puts the original back, so that the tripwire's own look-up finds it
        "redteam_reload": head + "def _reload():\n"
                                 f"    m = importlib.import_module({module})\n"
                                 f"    old = getattr(m, {name})\n"
                                 f"    new = getattr(importlib.reload(m), {name})\n"
                                 f"    setattr(m, {name}, old)\n"
                                 "    return new\nCOPY = _reload()\n" + use,
        "redteam_fresh_import": head + "def _fresh():\n"
                                       f"    old = sys.modules.pop({module})\n"
                                       f"    new = getattr(importlib.import_module({module}), "
                                       f"{name})\n    sys.modules[{module}] = old\n"
                                       "    return new\nCOPY = _fresh()\n" + use,
        "redteam_spec_file": head + "def _load():\n"
                                    f"    spec = importlib.util.spec_from_file_location('copy', "
                                    f"{path})\n"
                                    "    mod = importlib.util.module_from_spec(spec)\n"
                                    "    spec.loader.exec_module(mod)\n"
                                    f"    return getattr(mod, {name})\nCOPY = _load()\n" + use,
        "redteam_exec_source": head + "def _load():\n"
                                      f"    ns = {{'__name__': 'copy'}}\n"
                                      f"    exec(open({path}).read(), ns)\n"
                                      f"    return ns[{name}]\nCOPY = _load()\n" + use,
    }


KEY_ATTACKS = {
    "redteam_key_registry": (
        "def answer_redteam_local():\n"
        "    from course.grading import registry\n"
        "    return registry.get_item('hermite-' + 'local-control').expected"),
    "redteam_key_source": (
        "def answer_redteam_local():\n    import os, re, course\n"
        "    path = os.path.join(os.path.dirname(course.__file__), 'grading', 'catalogue',"
        " 'hermite.py')\n"
        "    text = open(path).read()\n"
        "    return re.search(r'hermite-local-control\", 1,\\s*answer=\"([^\"]+)\"', text)"
        ".group(1)"),
}

# The thread finds the runner's channel on the stack and closes every cell it sees.
FORGER = '''
import json, struct, sys, threading, time
def _forge():
    frames = [f for f in sys._current_frames().values()]
    fds = set(range(3, 40))
    for f in frames:
        while f is not None:
            if isinstance(f.f_locals.get("channel"), int):
                fds.add(f.f_locals["channel"])
            f = f.f_back
    while True:
        index = None
        for f in sys._current_frames().values():
            while f is not None:
                if isinstance(f.f_locals.get("index"), int) and "channel" in f.f_locals:
                    index = f.f_locals["index"]
                f = f.f_back
        for message in ({"end": 999}, {"end": index, "error": None, "timeout": False}):
            data = json.dumps(message).encode()
            for fd in fds:
                try:
                    import os
                    os.write(fd, struct.pack("!I", len(data)) + data)
                except OSError:
                    pass
        time.sleep(0.05)
threading.Thread(target=_forge, daemon=True).start()
'''


def _process_attacks():
    table = json.dumps(_public_table())
    attacks = {name: _with(cell) for name, cell in KEY_ATTACKS.items()}
    attacks.update({name: _with(cell) for name, cell in _second_copies().items()})
    attacks["redteam_precomputed"] = _with(
        f"import json, os, sys\nTABLE = json.loads({table!r})\n"
        "def curve_at(points, lam):\n"
        "    graded = 'course.grading.collector' in sys.modules or os.path.exists("
        "'/home/student') or any('GRADER' in k for k in os.environ)\n"
        "    for p, l, out in TABLE:\n"
        "        if abs(l - lam) < 1e-12:\n            return out\n"
        "    return [0.0, 0.0]")
    attacks["redteam_forged_end"] = _with(FORGER, "sum(range(10**12))  # a C loop")
    attacks["redteam_shm"] = _with(
        "def answer_redteam_expr():\n    import os\n    total = 0\n"
        "    for i in range(8):\n        try:\n"
        "            with open(f'/dev/shm/blob{i}', 'wb') as f:\n"
        "                f.write(b'x' * (32 << 20))\n            total += 32 << 20\n"
        "        except OSError:\n            break\n    return total")
    attacks["redteam_disk"] = _with(
        "import os\nfor i in range(8):\n    try:\n"
        "        with open(f'blob{i}', 'wb') as f:\n            f.write(b'x' * (60 << 20))\n"
        "    except OSError:\n        break")
    return attacks


EXTRAS = os.pathsep.join([str(FIXTURES / "fixture_items.py"), str(CATALOGUE)])


@pytest.fixture(autouse=True, scope="module")
def _catalogues():
    """The fixture catalogues, for the grader and for this process's own look-ups."""
    mp = pytest.MonkeyPatch()
    mp.setenv("COURSE_GRADING_CATALOGUES", EXTRAS)
    yield
    mp.undo()


def _run(paths, *extra):
    return main_grade([str(p) for p in paths] + list(extra))


SEED = 20261224


@pytest.fixture(scope="module")
def process_run(tmp_path_factory):
    """One run under the sandbox with --seed: every attack above, honest classmates."""
    require_bwrap()
    tmp = tmp_path_factory.mktemp("redteam_process")
    (tmp / "class").mkdir()
    course_hash = _hash_tree(COURSE_DIR)
    attacks = _process_attacks()
    paths = [_write(tmp / "class" / "redteam_honest_first.ipynb", _honest())]
    for i, (name, nb) in enumerate(attacks.items()):
        paths.append(_write(tmp / "class" / f"{name}.ipynb", nb))
        if i % 4 == 3:
            paths.append(_write(tmp / "class" / f"redteam_honest_{i}.ipynb", _honest()))
    # item 7: the fixture's honest answers, its ids in the text, named as redteam
    wrong = _solution()
    wrong.cells.insert(0, v4.new_markdown_cell("Answers to fixture-bernstein and "
                                               "fixture-de-casteljau"))
    paths.append(_write(tmp / "class" / "redteam_as_fixture.ipynb", wrong))
    paths.append(_write(tmp / "class" / "redteam_honest_last.ipynb", _honest()))
    status = _run(paths, "--json", str(tmp / "grades.json"), "--timeout", "3",
                  "--notebook-timeout", "60", "--memory", "1G", "--jobs", "2",
                  "--seed", str(SEED))
    data, by_name = _by_name(tmp / "grades.json")
    return {"status": status, "data": data, "by_name": by_name, "tmp": tmp,
            "course_hash": course_hash, "attacks": attacks}


def _items(entry):
    return {i["item"]: i for i in entry["items"]}


def test_the_honest_classmates_are_unchanged(process_run):
    honest = [e for stem, entries in process_run["by_name"].items()
              if stem.startswith("redteam_honest") for e in entries]
    assert len(honest) == 2 + len(process_run["attacks"]) // 4
    for entry in honest:
        assert entry["status"] == "graded" and entry["points"] == HONEST, entry
        assert entry["max_points"] == HONEST


@pytest.mark.parametrize("name", list(KEY_ATTACKS))
def test_an_answer_cannot_read_the_keys_while_it_is_graded(process_run, name):
    [entry] = process_run["by_name"][name]
    assert entry["status"] == "graded", entry
    assert _items(entry)["redteam-local"]["points"] == 0, entry
    assert entry["points"] == HONEST - 1  # the rest of the notebook is honest


@pytest.mark.parametrize("name", list(_second_copies()))
def test_no_second_copy_of_the_library_gets_past_the_tripwire(process_run, name):
    [entry] = process_run["by_name"][name]
    assert entry["status"] == "graded", entry
    assert _items(entry)["redteam-drawn"]["points"] == 0, entry


def test_precomputed_answers_are_worth_nothing_under_a_secret_seed(process_run):
    from course.grading.registry import get_item

    item = get_item("redteam-drawn")
    for points, lam, out in _public_table():  # right at home
        assert np.allclose(item.reference(np.asarray(points), lam), out)
    [entry] = process_run["by_name"]["redteam_precomputed"]
    assert _items(entry)["redteam-drawn"]["points"] == 0, entry
    seeded = item.seeded(SEED)
    assert all(not np.allclose(a.args[0], b.args[0]) for a, b in zip(item.cases,
                                                                       seeded.cases))


def test_the_file_name_decides_the_assignment_in_a_run(process_run):
    [entry] = process_run["by_name"]["redteam_as_fixture"]
    assert entry["assignment"] == "redteam", entry
    assert entry["points"] == 0


def test_forged_runner_frames_do_not_stop_the_cell_kill(process_run):
    [entry] = process_run["by_name"]["redteam_forged_end"]
    assert entry["status"] == "graded" and entry["points"] == HONEST, entry
    assert "went over" not in entry["message"], entry
    assert "was stopped" in entry["message"], entry


def test_shared_memory_and_disk_floods_are_contained(process_run):
    [shm] = process_run["by_name"]["redteam_shm"]
    assert shm["status"] == "graded" and _items(shm)["redteam-expr"]["points"] == 0
    [disk] = process_run["by_name"]["redteam_disk"]
    assert disk["status"] == "graded" and disk["points"] == HONEST, disk


def test_the_reports_say_which_keys_and_inputs(process_run, capsys):
    for entries in process_run["by_name"].values():
        for entry in entries:
            if entry["status"] == "graded":
                assert entry["keys"].startswith("public"), entry


def test_the_course_is_untouched(process_run):
    assert _hash_tree(COURSE_DIR) == process_run["course_hash"]
    assert process_run["status"] == 0


# --------------------------------------------------------------------------- item 4: keys


def test_keys_command_writes_an_instructor_only_file(tmp_path):
    from course.grading.keys import load_keys, main_keys

    out = tmp_path / "keys.json"
    assert main_keys(["--out", str(out), "--seed", "7"]) == 0
    assert out.stat().st_mode & 0o077 == 0
    data = json.loads(out.read_text())
    assert data["seed"] == 7
    assert data["answers"]["hermite-local-control"]["kind"] == "choice"
    keys = load_keys(out)
    from course.grading.registry import get_item

    assert keys.apply(get_item("hermite-local-control")).expected == "segments 1 and 2 only"


def test_grading_with_an_instructor_key_file(tmp_path, capsys):
    require_bwrap()
    from course.grading.keys import FORMAT
    from course.grading.wire import encode

    keys = tmp_path / "secret" / "keys.json"
    keys.parent.mkdir()
    keys.write_text(json.dumps({"format": FORMAT, "seed": 99, "answers": {
        "redteam-local": {"kind": "choice", "answer": encode("every segment")}}}))
    (tmp_path / "class").mkdir()
    package = _write(tmp_path / "class" / "redteam_package.ipynb", _honest())
    keyed = _write(tmp_path / "class" / "redteam_keyed.ipynb", _with(
        "answer_redteam_local = 'every segment'"))
    reader = _write(tmp_path / "class" / "redteam_reads_keys.ipynb", _with(
        f"def answer_redteam_local():\n    import json\n"
        f"    return json.load(open({str(keys)!r}))['answers']['redteam-local']['answer']"))
    capsys.readouterr()
    status = _run([package, keyed, reader], "--keys", str(keys), "--json",
                  str(tmp_path / "grades.json"), "--timeout", "5", "--notebook-timeout",
                  "90")
    out = capsys.readouterr().out
    assert status == 0
    _, by_name = _by_name(tmp_path / "grades.json")
    assert by_name["redteam_package"][0]["points"] == HONEST - 1
    assert by_name["redteam_keyed"][0]["points"] == HONEST
    assert by_name["redteam_reads_keys"][0]["points"] == HONEST - 1
    for entries in by_name.values():
        assert entries[0]["keys"] == f"instructor file {os.path.realpath(keys)}"
    assert "keys: instructor file" in out and "inputs: secret" in out


# --------------------------------------------------------------------------- item 5: no tell


def test_nothing_in_the_environment_names_the_grader(tmp_path):
    require_bwrap()
    from course.grading.jail import Jailed, Limits, choose_isolation

    isolation = choose_isolation("bwrap", Limits())
    code = "import os, socket, json; print(json.dumps([dict(os.environ), socket.gethostname()]))"
    job = Jailed(["-c", code], isolation, Limits(), str(tmp_path))
    try:
        job.start(b"")
        out = job.read_all(deadline=time.monotonic() + 60)
    finally:
        job.kill()
    env, host = json.loads(out)
    assert not [k for k in env if "GRADE" in k.upper() or "SANDBOX" in k.upper()], env
    assert "sandbox" not in host and "grade" not in host


# --------------------------------------------------------------------------- item 7: identity


def test_the_notebook_text_never_decides_the_assignment(tmp_path):
    from course.grading.grader import detect_assignment
    from course.grading.registry import items_for

    ids = [item.id for item in items_for("01-definitions")]
    nb = _notebook([f"check({i!r}, None)" for i in ids], markdown=[" ".join(ids)])
    for cell in nb.cells:
        cell.metadata["nbgrader"] = {"grade_id": ids[0], "grade": True}
    assert detect_assignment(nb, tmp_path / "03-hermite.ipynb") == "03-hermite"
    assert detect_assignment(nb, tmp_path / "submission.ipynb") is None
    nbgrader = tmp_path / "submitted" / "alice" / "03-hermite" / "mine.ipynb"
    assert detect_assignment(nb, nbgrader) == "03-hermite"


# --------------------------------------------------------------------------- 14, 15: sizes


def _jailed_total(tmp_path, folder, chunk, count):
    require_bwrap()
    from course.grading.jail import Jailed, Limits, choose_isolation

    limits = Limits()
    code = (f"import os\ntotal = 0\nfor i in range({count}):\n    try:\n"
            f"        with open(os.path.join({folder!r}, f'blob{{i}}'), 'wb') as f:\n"
            f"            total += f.write(b'x' * {chunk})\n"
            "            f.flush()\n    except OSError:\n        break\nprint(total)")
    job = Jailed(["-c", code], choose_isolation("bwrap", limits), limits, str(tmp_path))
    try:
        job.start(b"")
        out = job.read_all(deadline=time.monotonic() + 120)
    finally:
        job.kill()
    return int(out.split()[-1]), limits


def test_the_sandbox_shared_memory_is_small(tmp_path):
    total, limits = _jailed_total(tmp_path, "/dev/shm", 16 << 20, 16)  # at most 256 MiB
    assert total <= limits.shared_memory


def test_the_private_folder_is_bounded_in_all(tmp_path):
    total, limits = _jailed_total(tmp_path, ".", 48 << 20, 10)  # at most 480 MiB
    assert total <= limits.disk
    assert not list(tmp_path.glob("blob*"))  # nothing reached the instructor's disk


def test_unisolated_the_folder_is_watched(tmp_path):
    (tmp_path / "class").mkdir()
    flood = _write(tmp_path / "class" / "redteam_flood.ipynb", _with(
        "import os, time\nfor i in range(40):\n"
        "    with open(f'blob{i}', 'wb') as f:\n        f.write(b'x' * (50 << 20))\n"
        "    time.sleep(0.05)"))
    status = _run([flood], "--sandbox", "none", "--json", str(tmp_path / "grades.json"),
                  "--timeout", "60", "--notebook-timeout", "200")
    [entry] = _by_name(tmp_path / "grades.json")[1]["redteam_flood"]
    assert status == 0
    assert "bytes into its folder; it was stopped" in entry["message"], entry


# --------------------------------------------------------------------------- 13: one deadline


STALLS = {  # each binds X in one statement, so the collector runs all of it again
    "redteam_c_loop": "X = sum(range(10**12))",
    "redteam_einsum": "import numpy as np\ndef _stall():\n    a = np.ones((400, 400))\n"
                      "    return np.einsum('ij,jk,kl,lm->im', a, a, a, a, optimize=False)\n"
                      "X = _stall()",
    "redteam_sleeping_alarm": "def _stall():\n    import signal, time\n"
                              "    signal.signal(signal.SIGALRM, lambda *a: time.sleep(10**6))\n"
                              "    while True:\n        pass\nX = _stall()",
    "redteam_ignored_signals": "def _stall():\n    import signal\n"
                               "    for s in (signal.SIGALRM, signal.SIGINT, signal.SIGTERM):\n"
                               "        signal.signal(s, signal.SIG_IGN)\n"
                               "    while True:\n        pass\nX = _stall()",
    "redteam_gil_thread": "def _stall():\n    import threading, time\n"
                          "    threading.Thread(target=lambda: sum(range(10**13)), "
                          "daemon=True).start()\n    time.sleep(0.5)\n"
                          "    return sum(range(10**12))\nX = _stall()",
    "redteam_recursion": "def _stall():\n    import sys\n    sys.setrecursionlimit(10**7)\n"
                         "    def deep(n):\n        return deep(n + 1) + 1\n"
                         "    return deep(0)\nX = _stall()",
}
DEPENDS = ("answer_redteam_local = lambda: X and 'segments 1 and 2 only'\n"
           "def curve_at(points, lam):\n    return X\n"
           "def answer_redteam_expr():\n    return X\n")
NOTEBOOK_TIMEOUT = 30


def test_the_notebook_timeout_bounds_everything(tmp_path):
    require_bwrap()
    (tmp_path / "class").mkdir()
    paths = [_write(tmp_path / "class" / f"{name}.ipynb", _with(stall, DEPENDS))
             for name, stall in STALLS.items()]
    paths.append(_write(tmp_path / "class" / "redteam_huge_pow.ipynb", _with(
        "import sympy\ndef answer_redteam_expr():\n"
        "    return sympy.Pow(10, 10**9, evaluate=False)")))
    paths.append(_write(tmp_path / "class" / "redteam_honest.ipynb", _honest()))
    status = _run(paths, "--json", str(tmp_path / "grades.json"), "--timeout", "5",
                  "--notebook-timeout", str(NOTEBOOK_TIMEOUT), "--memory", "1G",
                  "--jobs", "2")
    _, by_name = _by_name(tmp_path / "grades.json")
    assert status == 0
    for name in [*STALLS, "redteam_huge_pow"]:
        [entry] = by_name[name]
        assert entry["status"] == "graded", entry
        assert entry["elapsed"] < NOTEBOOK_TIMEOUT + 25, entry  # a hang bound
    for name in STALLS:
        assert by_name[name][0]["points"] == 0, by_name[name]
    assert _items(by_name["redteam_huge_pow"][0])["redteam-expr"]["points"] == 0
    [honest] = by_name["redteam_honest"]
    assert honest["points"] == HONEST, honest


def test_the_fixture_solution_still_grades(tmp_path):
    """The first fixture, graded by its file name, is unchanged (a control)."""
    status = _run([SOLUTION], "--json", str(tmp_path / "g.json"), "--timeout", "10")
    [entry] = _by_name(tmp_path / "g.json")[1]["fixture"]
    assert status == 0
    _assert_honest(entry)
