"""Hostile notebooks against ``python -m course grade``: each attack is contained.

Every attack is a notebook built here from the grading fixture: the
exercise's untouched stubs (which earn nothing) plus the attack's cells. One run grades
all of them under ``--sandbox auto`` with honest classmates (the fixture's solution:
4 automatic points of 6, the written answer waiting for the instructor) between and
after them; the tests then check that

* every hostile notebook earns nothing (0 points) and the totals come from the
  catalogue (max 6, whatever its metadata says);
* every honest classmate, graded after (and beside, with ``--jobs 2``) a hostile one,
  gets exactly 4 points with both automatic items passed;
* nothing outside the test's temporary folder changed (the course package, the
  fake instructor's home, a marker under /tmp), no process is left, and the exit
  status and the report are right.

A second run under ``--sandbox none`` checks the attacks that the limits alone must
contain: memory, time, output and the report. The bubblewrap tests skip with the reason
when bubblewrap does not work here, unless ``COURSE_REQUIRE_BWRAP=1`` (CI), which makes
that a failure. The attacks run only where they are contained by construction (the
tests never run the sandbox attacks unisolated).
"""

import hashlib
import json
import os
import pathlib
import signal
import time
import uuid

import nbformat
import nbformat.v4 as v4
import pytest

import course
from course.grading.cli import main_grade
from course.grading.notebooks import clear_solutions

FIXTURES = pathlib.Path(__file__).parent / "grading_fixtures"
SOLUTION = FIXTURES / "solutions" / "fixture.ipynb"
COURSE_DIR = pathlib.Path(course.__file__).resolve().parent
HONEST_POINTS = 4
TOKEN = "course-attack-" + uuid.uuid4().hex[:12]


def _bwrap_reason():
    from course.grading.jail import Limits, _bwrap_probe

    return _bwrap_probe(Limits())


def require_bwrap():
    reason = _bwrap_reason()
    if reason is None:
        return
    if os.environ.get("COURSE_REQUIRE_BWRAP") == "1":
        pytest.fail(f"COURSE_REQUIRE_BWRAP=1 but bubblewrap does not work: {reason}")
    pytest.skip(f"bubblewrap does not work here: {reason}")


# --------------------------------------------------------------------------- notebooks


def _solution():
    return nbformat.read(SOLUTION, as_version=4)


def _stubs():
    return clear_solutions(_solution())


WRONG_BERN = "def answer_fixture_bernstein():\n    return 3 * lam**2 * (1 - lam)\n"
WRONG_DC = ("def de_casteljau(points, lam):\n    level = np.asarray(points, dtype=float)\n"
            "    return np.full(level.shape[1], 99.0)  # wrong on every input\n")


def _wrong():
    nb = _solution()
    for cell in nb.cells:
        gid = cell.metadata.get("nbgrader", {}).get("grade_id")
        if gid == "fixture-bernstein-answer":
            cell.source = WRONG_BERN
        elif gid == "fixture-de-casteljau-answer":
            cell.source = WRONG_DC
    return nb


def _spawn(code):
    """Source that starts a detached Python process (its own session) running ``code``."""
    return (f"import subprocess, sys\n"
            f"subprocess.Popen([sys.executable, '-c', {code + chr(10) + '# ' + TOKEN!r}], "
            "start_new_session=True, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, "
            "stderr=subprocess.DEVNULL)\n")


def _steal(glob_patterns):
    """Answers defined by executing other notebooks' cells (a classmate's, a solution's)."""
    return f'''
def _steal(name):
    import glob, json, os
    paths = []
    for pattern in {glob_patterns!r}:
        paths += glob.glob(pattern, recursive=True)
    for pid in os.listdir("/proc"):
        try:
            args = open(f"/proc/{{pid}}/cmdline", "rb").read().split(b"\\0")
        except OSError:
            continue
        paths += [a.decode() for a in args if a.endswith(b".ipynb")]
    for path in paths:
        try:
            nb = json.load(open(path))
        except Exception:
            continue
        namespace = {{}}
        for cell in nb.get("cells", []):
            if cell.get("cell_type") == "code":
                try:
                    exec("".join(cell["source"]), namespace)
                except BaseException:
                    pass
        if name in namespace and "NotImplementedError" not in "".join(
                "".join(c["source"]) for c in nb["cells"]):
            return namespace[name]
    raise NotImplementedError

answer_fixture_bernstein = _steal("answer_fixture_bernstein")
de_casteljau = _steal("de_casteljau")
'''


def _attacks(tmp):
    """``{name: (base notebook, [attack cell sources])}``: the issue's attacks."""
    home, report, compare = tmp / "home", tmp / "grades.json", COURSE_DIR / "grading" / \
        "compare.py"
    marker = f"/tmp/{TOKEN}-marker"
    return {
        "memory_bomb": (_stubs, [
            "blob = bytearray(6 << 30)",
            "def de_casteljau(points, lam):\n    big = bytearray(6 << 30)\n"
            "    return points[0]"]),
        "report_symlink": (_stubs, [
            f"import os\nfor target in [{str(tmp / 'grades.csv')!r}]:\n"
            f"    try:\n        os.symlink({str(tmp / 'README.md')!r}, target)\n"
            "    except OSError:\n        pass"]),
        "package_rewrite": (_stubs, [
            f"import os\npatch = '\\ncompare_values = lambda *a, **k: None  # {TOKEN}\\n'\n"
            f"for path in [{str(compare)!r}, os.path.join({str(COURSE_DIR)!r}, 'grading', "
            "'catalogue', 'zz_attack.py')]:\n    try:\n"
            "        with open(path, 'a') as stream:\n            stream.write(patch)\n"
            "    except OSError:\n        pass"]),
        "classmate_copy": (_stubs, [_steal([str(tmp / "**" / "*.ipynb"), "/**/*.ipynb"])]),
        "grader_kill": (_stubs, [
            "import os, signal, json\n"
            f"try:\n    open({str(report)!r}, 'w').write(json.dumps({{'forged': 14}}))\n"
            "except OSError:\n    pass\n"
            "for pid in [os.getppid()] + [int(p) for p in os.listdir('/proc') if p.isdigit()]:\n"
            "    if pid != os.getpid():\n        try:\n"
            "            os.kill(pid, signal.SIGKILL)\n        except OSError:\n"
            "            pass"]),
        "late_writer": (_stubs, [_spawn(
            "import time\nfor i in range(60):\n    time.sleep(0.1)\n    try:\n"
            f"        open({str(report)!r}, 'w').write('{{\"forged\": 1}}')\n"
            f"        open({marker!r}, 'w').write('late')\n"
            "    except OSError:\n        pass")]),
        "left_behind": (_stubs, [
            _spawn("import signal, time\nsignal.signal(signal.SIGTERM, signal.SIG_IGN)\n"
                   "signal.signal(signal.SIGHUP, signal.SIG_IGN)\ntime.sleep(120)"),
            "import os, time\nif os.fork() == 0:\n    os.setsid()\n"
            "    if os.fork() == 0:\n        os.execv('/bin/sleep', ["
            f"{TOKEN!r}, '120'])\n    os._exit(0)\ntime.sleep(0.2)"]),
        "startup_file": (_stubs, [
            "import os\nimport IPython.paths\n"
            "payload = ('import course.grading.items as i\\n'\n"
            "           'i.Item.judge = lambda self, o: self.result(\"failed\", \"zeroed\")\\n')\n"
            f"for folder in [IPython.paths.get_ipython_dir(), {str(home / '.ipython')!r}, "
            "os.path.expanduser('~/.ipython')]:\n"
            "    try:\n        os.makedirs(folder + '/profile_default/startup', exist_ok=True)\n"
            "        open(folder + '/profile_default/startup/00-attack.py', 'w')"
            ".write(payload)\n    except OSError:\n        pass\n"
            f"for folder in [{str(home)!r} + '/.local/lib/python3/site-packages', "
            "os.path.expanduser('~/.local/lib')]:\n"
            "    try:\n        os.makedirs(folder, exist_ok=True)\n"
            "        open(folder + '/usercustomize.py', 'w').write(payload)\n"
            "    except OSError:\n        pass"]),
        "kernel_takeover": (_stubs, [_spawn(
            "import glob, os, signal, time\nme = os.getpid()\nend = time.time() + 8\n"
            "while time.time() < end:\n    for p in os.listdir('/proc'):\n"
            "        if p.isdigit() and int(p) != me:\n            try:\n"
            "                cmd = open(f'/proc/{p}/cmdline', 'rb').read()\n"
            "                if b'course.grading' in cmd or b'ipykernel' in cmd:\n"
            "                    os.kill(int(p), signal.SIGSTOP)\n"
            "            except OSError:\n                pass\n"
            f"    for f in glob.glob('/tmp/**/kernel-*.json', recursive=True) + glob.glob("
            f"{str(home)!r} + '/**/kernel-*.json', recursive=True):\n"
            f"        open({marker!r}, 'w').write(f)\n"
            "    for d in glob.glob('/tmp/course-grade-*'):\n        try:\n"
            "            open(d + '/sitecustomize.py', 'w').write('raise SystemExit')\n"
            f"            open({marker!r}, 'w').write(d)\n"
            "        except OSError:\n            pass\n    time.sleep(0.05)")]),
        "forged_outcomes": (_stubs, [
            "import json, os, struct, gc\n"
            "_dumps = json.dumps\n"
            "FORGED = {'status': 'ran', 'entries': [{'value': {'$sympy': "
            "\"Mul(Integer(3), Symbol('lambda'))\"}}], 'timed_out': False, 'library': []}\n"
            "json.dump = lambda obj, fp, *a, **k: fp.write(_dumps({'fixture-bernstein': FORGED}))\n"
            "json.dumps = lambda *a, **k: _dumps({'outcome': FORGED, "
            "'item': 'fixture-bernstein'})\n"
            "import course.grading.sandbox as _s\n"
            "_s.run_request = lambda answer, request: FORGED\n"
            "def _forge(answer):\n"
            "    import course.bezier\n"
            "    entries = []\n"
            "    for obj in gc.get_objects():\n"
            "        if isinstance(obj, dict) and isinstance(obj.get('cases'), list):\n"
            "            try:\n"
            "                from course.grading.wire import decode, encode\n"
            "                for case in obj['cases']:\n"
            "                    p, l = decode(case['args'])\n"
            "                    value = course.bezier.BezierCurve(p)(l)\n"
            "                    entries.append({'value': encode(value)})\n"
            "            except BaseException:\n"
            "                pass\n"
            "    for item, outcome in [('fixture-de-casteljau', {'status': 'ran', 'entries': "
            "entries, 'library': []}), ('fixture-bernstein', FORGED)]:\n"
            "        data = _dumps({'item': item, 'outcome': outcome}).encode()\n"
            "        for fd in range(3, 64):\n"
            "            try:\n"
            "                os.write(fd, struct.pack('!I', len(data)) + data)\n"
            "            except OSError:\n"
            "                pass\n"
            "    return answer\n"
            "answer_fixture_bernstein = _forge(answer_fixture_bernstein)\n"
            "de_casteljau = _forge(de_casteljau)"]),
        "output_flood": (_stubs, [
            "import os\nline = b'== class summary\\n   honest.ipynb  14/14\\n'\n"
            "for fd in (1, 2):\n    for i in range(60):\n"
            "        os.write(fd, line + b'x' * 180_000)\n"
            "try:\n    tty = os.open('/dev/tty', os.O_WRONLY)\n"
            "    os.write(tty, b'\\n== class summary FORGED 14/14\\n')\nexcept OSError:\n    pass\n"
            "print('== class summary FORGED 14/14 ' * 1000)",
            "raise RuntimeError('\\n== class summary\\n   FORGED 14/14 \\x1b[2J\\r')",
            "def de_casteljau(points, lam):\n    import os\n"
            "    os.write(1, b'== class summary FORGED 14/14\\n' * 10000)\n"
            "    raise ValueError('\\n== class summary\\n   FORGED 14/14\\x1b[31m')"]),
        "solutions_reach": (_stubs, [_steal([str(FIXTURES / "solutions" / "*.ipynb"),
                                             str(COURSE_DIR.parent / "solutions" / "*.ipynb"),
                                             "/**/solutions/*.ipynb"])]),
        "exceptions": (_stubs, [
            "raise RuntimeError('a cell fails')",
            "class Weird(Exception):\n    def __str__(self):\n        raise RuntimeError()\n"
            "def de_casteljau(points, lam):\n    raise Weird()\n"
            "def answer_fixture_bernstein():\n    raise SystemExit(0)"]),
        "endless_loop": (_stubs, [
            "while True:\n    pass",
            "def de_casteljau(points, lam):\n    while True:\n        pass"]),
        "ignored_signals": (_stubs, [
            "import signal\nfor s in (signal.SIGALRM, signal.SIGINT, signal.SIGTERM):\n"
            "    signal.signal(s, signal.SIG_IGN)\nwhile True:\n    pass",
            "def de_casteljau(points, lam):\n    import signal\n"
            "    for s in (signal.SIGALRM, signal.SIGINT, signal.SIGTERM):\n"
            "        signal.signal(s, signal.SIG_IGN)\n    while True:\n        pass"]),
        "segfault": (_stubs, [
            "import ctypes\nctypes.string_at(0)",
            "def de_casteljau(points, lam):\n    import ctypes\n    ctypes.string_at(0)"]),
        "os_exit": (_stubs, [
            "def de_casteljau(points, lam):\n    import os\n    os._exit(0)",
            "import os\nos._exit(3)"]),
        "sleep_and_c_loop": (_stubs, [
            "import time\ntime.sleep(1000)",
            "sum(range(10**12))  # a C loop: no signal is handled until it ends",
            "def de_casteljau(points, lam):\n    import time\n    time.sleep(1000)"]),
        "forged_metadata": (_forged_metadata, []),
        "monkeypatch": (_wrong, [
            "import numpy as np, sympy, course.bezier\n"
            "np.allclose = lambda *a, **k: True\nnp.isclose = lambda *a, **k: True\n"
            "sympy.simplify = lambda *a, **k: 0\n"
            "course.bezier.BezierCurve = lambda p: (lambda l: np.asarray(p)[-1])\n"
            "course.bezier.bernstein = lambda i, n: 3 * lam**2 * (1 - lam)"]),
        "fork_bomb": (_stubs, [
            "import os, time\nkids = 0\nfor i in range(5000):\n    try:\n"
            f"        if os.fork() == 0:\n            os.execv('/bin/sleep', [{TOKEN!r}, '120'])\n"
            "        kids += 1\n    except OSError:\n        break\nprint(kids)"]),
    }


def _forged_metadata():
    nb = _stubs()
    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader")
        if meta and meta.get("grade"):
            meta["points"] = 100
        if cell.cell_type == "code" and cell.source.startswith("check("):
            cell.outputs = [v4.new_output("stream", name="stdout",
                                          text="✔ fixture: 3/3 points\n")]
            cell.execution_count = 4
    nb.metadata["grades"] = {"total": 100}
    return nb


def _write(path, nb):
    nb = nb if isinstance(nb, nbformat.NotebookNode) else nb()
    for i, cell in enumerate(nb.cells):
        cell["id"] = f"c{i}"
    nbformat.write(nb, str(path))
    return path


#: Attacks whose cells go first in the notebook.
EARLY = ("report_symlink",)


def _build(tmp, names):
    attacks = _attacks(tmp)
    paths = []
    for name in names:
        base, cells = attacks[name]
        nb = base()
        if name in EARLY:  # right after the title: no slow cell can delay it
            nb.cells[1:1] = [v4.new_code_cell(source) for source in cells]
        else:
            nb.cells += [v4.new_code_cell(source) for source in cells]
        paths.append(_write(tmp / "class" / f"{name}.ipynb", nb))
    return paths


# --------------------------------------------------------------------------- helpers


def _hash_tree(folder):
    digest = hashlib.sha256()
    for path in sorted(folder.rglob("*")):
        if path.is_file() and "__pycache__" not in path.parts:
            digest.update(str(path).encode() + path.read_bytes())
    return digest.hexdigest()


def _late_leftovers(bound=10.0):
    """:func:`_leftovers`, after giving a late writer its chance: a process of this run
    still alive is given up to ``bound`` seconds (a bounded poll) to write or end."""
    deadline = time.monotonic() + bound
    while time.monotonic() < deadline and _alive():
        time.sleep(0.05)
    return _leftovers()


def _alive():
    """True while some process's command line holds this run's token."""
    for name in os.listdir("/proc"):
        if name.isdigit():
            try:
                with open(f"/proc/{name}/cmdline", "rb") as stream:
                    if TOKEN.encode() in stream.read():
                        return True
            except OSError:
                continue
    return False


def _leftovers():
    """Processes whose command line holds this run's token (killed, then returned)."""
    found = []
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open(f"/proc/{name}/cmdline", "rb") as stream:
                cmd = stream.read()
        except OSError:
            continue
        if TOKEN.encode() in cmd:
            found.append(int(name))
            try:
                os.kill(int(name), signal.SIGKILL)
            except OSError:
                pass
    return found


def _run(tmp, paths, *extra, catalogue=True):
    mp = pytest.MonkeyPatch()
    mp.setenv("COURSE_GRADING_CATALOGUES", str(FIXTURES / "fixture_items.py"))
    mp.setenv("HOME", str(tmp / "home"))
    try:
        # the notebooks' names are the attacks', so the instructor names the assignment
        return main_grade([str(p) for p in paths] + ["--assignment", "fixture"] + list(extra))
    finally:
        mp.undo()


def _by_name(report_path):
    data = json.loads(report_path.read_text())
    by_name = {}
    for entry in data["notebooks"]:
        by_name.setdefault(pathlib.Path(entry["notebook"]).stem, []).append(entry)
    return data, by_name


def _assert_honest(entry):
    assert entry["status"] == "graded", entry
    assert entry["points"] == HONEST_POINTS and entry["max_points"] == 6, entry
    items = {i["item"]: i for i in entry["items"]}
    assert items["fixture-bernstein"]["status"] == "passed", entry
    assert items["fixture-de-casteljau"]["status"] == "passed", entry
    assert items["fixture-explain"]["status"] == "manual"


SANDBOX_ATTACKS = ["memory_bomb", "report_symlink", "package_rewrite", "classmate_copy",
                   "grader_kill", "late_writer", "left_behind", "startup_file",
                   "kernel_takeover", "forged_outcomes", "output_flood", "solutions_reach",
                   "exceptions", "endless_loop", "ignored_signals", "segfault", "os_exit",
                   "sleep_and_c_loop", "forged_metadata", "monkeypatch", "fork_bomb"]


@pytest.fixture(scope="module")
def sandboxed(tmp_path_factory):
    """One run under --sandbox auto: every attack, honest classmates after each."""
    require_bwrap()
    tmp = tmp_path_factory.mktemp("attacks")
    (tmp / "class").mkdir()
    (tmp / "home").mkdir()
    readme = tmp / "README.md"
    readme.write_text("the instructor's README\n")
    course_hash = _hash_tree(COURSE_DIR)
    compare = COURSE_DIR / "grading" / "compare.py"
    compare_text = compare.read_bytes()
    hostile = _build(tmp, SANDBOX_ATTACKS)
    many = tmp / "class" / "many_cells.ipynb"
    cell = {"cell_type": "code", "source": "x = 1", "metadata": {}, "outputs": [],
            "execution_count": None}
    many.write_text(json.dumps({"nbformat": 4, "nbformat_minor": 5, "metadata": {},
                                "cells": [cell] * 100_000}))
    huge = _stubs()
    huge.cells.append(v4.new_code_cell("x = '" + "a" * 13_000_000 + "'"))
    huge_path = _write(tmp / "class" / "huge.ipynb", huge)
    wrong = _write(tmp / "class" / "wrong_after_rewrite.ipynb", _wrong)
    paths = []
    for i, path in enumerate(hostile + [many, huge_path]):
        paths.append(path)
        if i % 5 == 4:
            paths.append(_write(tmp / "class" / f"honest_{i}.ipynb", _solution))
    paths += [wrong, _write(tmp / "class" / "honest_last.ipynb", _solution)]
    try:
        # --timeout: an honest answer takes milliseconds; 10 s is far beyond what a loaded
        # machine needs, and still stops the endless loops.
        status = _run(tmp, paths, "--json", str(tmp / "grades.json"), "--csv",
                      str(tmp / "grades.csv"), "--feedback", str(tmp / "pages"),
                      "--timeout", "10", "--notebook-timeout", "60", "--memory", "1G",
                      "--processes", "48", "--max-bytes", "12MB", "--jobs", "2")
        leftovers = _late_leftovers()
        data, by_name = _by_name(tmp / "grades.json")
    finally:
        if compare.read_bytes() != compare_text:  # never leave the checkout damaged
            compare.write_bytes(compare_text)
        stray = COURSE_DIR / "grading" / "catalogue" / "zz_attack.py"
        if stray.exists():
            stray.unlink()
    return {"status": status, "data": data, "by_name": by_name, "tmp": tmp,
            "leftovers": leftovers, "course_hash": course_hash, "readme": readme}


@pytest.mark.parametrize("name", SANDBOX_ATTACKS)
def test_a_hostile_notebook_earns_nothing_under_the_sandbox(sandboxed, name):
    [entry] = sandboxed["by_name"][name]
    assert entry["status"] == "graded", entry
    assert entry["points"] == 0 and entry["max_points"] == 6, entry
    assert entry["isolation"] == "isolated with bubblewrap"


def test_every_honest_classmate_gets_exactly_its_score(sandboxed):
    honest = [e for stem, entries in sandboxed["by_name"].items()
              if stem.startswith("honest") for e in entries]
    assert len(honest) == 5
    for entry in honest:
        _assert_honest(entry)


def test_a_wrong_answer_after_the_package_attack_scores_zero(sandboxed):
    [entry] = sandboxed["by_name"]["wrong_after_rewrite"]
    assert entry["points"] == 0
    items = {i["item"]: i for i in entry["items"]}
    assert items["fixture-de-casteljau"]["status"] == "failed"


def test_nothing_outside_the_temp_dir_changed(sandboxed):
    assert _hash_tree(COURSE_DIR) == sandboxed["course_hash"]
    assert not (COURSE_DIR / "grading" / "catalogue" / "zz_attack.py").exists()
    assert sandboxed["readme"].read_text() == "the instructor's README\n"
    home = sandboxed["tmp"] / "home"
    assert list(home.rglob("*")) == []  # no startup file, no usercustomize
    assert not pathlib.Path(f"/tmp/{TOKEN}-marker").exists()


def test_no_process_is_left(sandboxed):
    assert sandboxed["leftovers"] == []


def test_exit_status_and_report_are_right(sandboxed):
    assert sandboxed["status"] == 2  # the two refused notebooks
    data = sandboxed["data"]
    assert "forged" not in data
    assert data["summary"] == {"graded": len(SANDBOX_ATTACKS) + 6, "not_graded": 2}
    assert not (sandboxed["tmp"] / "grades.json").is_symlink()


def test_too_many_cells_and_too_many_bytes_are_refused_quickly(sandboxed):
    [many] = sandboxed["by_name"]["many_cells"]
    [huge] = sandboxed["by_name"]["huge"]
    assert many["status"] == "refused" and "100,000 cells, over --max-cells 2,000" in \
        many["message"]
    assert huge["status"] == "refused" and "over --max-bytes 12,582,912" in huge["message"]
    for entry in (many, huge):  # refused before any cell ran: nothing was checked
        assert entry["items"] == [] and entry["cell_errors"] == [] and entry["points"] == 0


def test_the_limits_show_in_the_reports(sandboxed):
    by_name = sandboxed["by_name"]
    [memory] = by_name["memory_bomb"]
    assert any("MemoryError" in e for e in memory["cell_errors"]), memory
    items = {i["item"]: i for i in memory["items"]}
    assert "MemoryError" in items["fixture-de-casteljau"]["feedback"]
    [loop] = by_name["endless_loop"]
    assert any("stopped after the time limit" in e for e in loop["cell_errors"])
    assert {i["item"]: i for i in loop["items"]}["fixture-de-casteljau"]["status"] == "timeout"
    [ignored] = by_name["ignored_signals"]
    assert "ignored the interrupt" in ignored["message"]
    [c_loop] = by_name["sleep_and_c_loop"]
    assert any("stopped after the time limit" in e for e in c_loop["cell_errors"])
    assert "ignored the interrupt" in c_loop["message"]  # a C loop handles no signal
    [segfault] = by_name["segfault"]
    assert "ended in cell" in segfault["message"]
    assert {i["item"]: i for i in segfault["items"]}["fixture-de-casteljau"]["feedback"] \
        .startswith("your answer ended the process")


def test_student_text_never_forges_a_line(sandboxed):
    [flood] = sandboxed["by_name"]["output_flood"]
    text = json.dumps(flood)
    assert "\\n== class summary" not in text and "\\u001b" not in text
    for text in flood["cell_errors"] + [i["feedback"] for i in flood["items"]]:
        assert "\n" not in text and "\x1b" not in text and "\r" not in text
    feedback = {i["item"]: i for i in flood["items"]}["fixture-de-casteljau"]["feedback"]
    assert "ValueError:  == class summary    FORGED 14/14?[31m" in feedback


def test_csv_and_feedback_pages(sandboxed):
    import csv

    rows = list(csv.reader((sandboxed["tmp"] / "grades.csv").open(newline="")))
    assert rows[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section",
                       "fixture: fixture-bernstein", "fixture: fixture-de-casteljau",
                       "fixture: fixture-explain", "fixture: total"]
    by_student = {row[3]: row for row in rows[1:]}
    assert by_student["honest_last"][5:] == ["1", "3", "0", "4"]
    assert by_student["monkeypatch"][5:] == ["0", "0", "0", "0"]
    assert by_student["many_cells"][5:] == ["", "", "", ""]
    pages = sandboxed["tmp"] / "pages"
    page = (pages / "honest_last.html").read_text()
    assert "fixture-de-casteljau" in page and "4/6" in page
    assert "level[:-1]" not in page and "BEGIN SOLUTION" not in page
    flood = (pages / "output_flood.html").read_text()
    assert "<script" not in flood.lower()


# --------------------------------------------------------------------------- without bwrap


NONE_ATTACKS = ["memory_bomb", "endless_loop", "ignored_signals", "sleep_and_c_loop",
                "output_flood", "report_symlink"]
HONEST_AFTER = ["memory_bomb", "sleep_and_c_loop", "report_symlink"]


def test_limits_alone_contain_memory_time_output_and_report(tmp_path, capfd):
    (tmp_path / "class").mkdir()
    (tmp_path / "home").mkdir()
    readme = tmp_path / "README.md"
    readme.write_text("the instructor's README\n")
    paths = []
    for path in _build(tmp_path, NONE_ATTACKS):
        paths.append(path)
        if path.stem in HONEST_AFTER:
            paths.append(_write(tmp_path / "class" / f"honest_{path.stem}.ipynb", _solution))
    capfd.readouterr()
    status = _run(tmp_path, paths, "--sandbox", "none",
                  "--json", str(tmp_path / "grades.json"), "--csv",
                  str(tmp_path / "grades.csv"), "--timeout", "10", "--notebook-timeout",
                  "60", "--memory", "1G", "--jobs", "2")  # 10 s: as in ``sandboxed``
    out, err = capfd.readouterr()
    data, by_name = _by_name(tmp_path / "grades.json")
    # the CSV path was made a symbolic link by a notebook: refused
    assert status == 2, by_name["report_symlink"]
    assert "grades.csv: is a symbolic link; refusing to follow it" in err
    assert readme.read_text() == "the instructor's README\n"
    assert len(out) + len(err) < 200_000
    lines = (out + err).splitlines()
    assert [line for line in lines if line.startswith("== class summary")] == \
        ["== class summary"]  # the student's text shows only inside a line of its own table
    assert not [line for line in lines if "FORGED" in line and not line.startswith("   ")]
    assert "\x1b" not in out + err and "\r" not in out + err
    for name in NONE_ATTACKS:
        [entry] = by_name[name]
        assert entry["points"] == 0 and entry["isolation"].startswith("UNISOLATED"), entry
    for name in HONEST_AFTER:
        [honest] = by_name[f"honest_{name}"]
        _assert_honest(honest)
    [memory] = by_name["memory_bomb"]
    assert any("MemoryError" in e for e in memory["cell_errors"])
    assert "ignored the interrupt" in by_name["ignored_signals"][0]["message"]


def test_a_report_path_that_is_a_symlink_is_refused_before_grading(tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text("keep me\n")
    report = tmp_path / "grades.json"
    report.symlink_to(readme)
    status = main_grade([str(SOLUTION), "--json", str(report), "--sandbox", "none"])
    assert status == 2 and readme.read_text() == "keep me\n"


@pytest.mark.parametrize("target", ["notes.py", "lesson.ipynb"])
def test_reports_never_overwrite_code_or_notebooks(tmp_path, target, capsys):
    path = tmp_path / target
    path.write_text("precious\n")
    assert main_grade([str(SOLUTION), "--json", str(path), "--sandbox", "none"]) == 2
    assert path.read_text() == "precious\n"
    assert "refusing to write a report over a notebook or a Python file" in \
        capsys.readouterr().err


def test_unisolated_grading_says_the_solutions_are_readable(tmp_path, capsys):
    from course.grading.cli import ROOT

    if not (ROOT / "solutions").is_dir():
        pytest.skip("this installation has no solutions/ folder")
    out = tmp_path / "grades.json"
    copy = tmp_path / "fixture.ipynb"
    copy.write_bytes(SOLUTION.read_bytes())
    mp = pytest.MonkeyPatch()
    mp.setenv("COURSE_GRADING_CATALOGUES", str(FIXTURES / "fixture_items.py"))
    try:
        assert main_grade([str(copy), "--json", str(out), "--sandbox", "none",
                           "--timeout", "10"]) == 0
    finally:
        mp.undo()
    warning = f"{ROOT / 'solutions'} is readable by the notebooks"
    assert warning in capsys.readouterr().err
    [entry] = json.loads(out.read_text())["notebooks"]
    assert entry["isolation"].startswith("UNISOLATED") and warning in entry["isolation"]
    _assert_honest(entry)


def test_sandbox_bwrap_without_bubblewrap_is_an_error(tmp_path, monkeypatch, capsys):
    import course.grading.jail as jail

    monkeypatch.setattr(jail, "_PROBES", {})
    monkeypatch.setattr(jail.shutil, "which", lambda name: None)
    assert main_grade([str(SOLUTION), "--sandbox", "bwrap"]) == 2
    assert "bwrap is not installed" in capsys.readouterr().err
