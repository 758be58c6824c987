"""Grader faults are never marks: each one stops ``grade`` with status 2 and no gradebook.

Each test breaks one part of the grader's own machinery (never the student's code) and
checks that ``python -m course grade`` exits with 2, names the cause, and writes none
of ``--json``, ``--csv`` or ``--db``. The last tests check the other side: a notebook
that kills its own processes is graded (a mark), not taken for a fault.
"""

import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

import nbformat.v4 as v4
import pytest

import course
from course.grading.cli import main_grade
from course.grading.faults import GraderFault, check_catalogue

FIXTURES = pathlib.Path(__file__).parent / "grading_fixtures"
SOLUTION = FIXTURES / "solutions" / "fixture.ipynb"
CATALOGUE = str(FIXTURES / "fixture_items.py")
COURSE_DIR = pathlib.Path(course.__file__).resolve().parent


def _outputs(tmp):
    """The report files, and the exercise the students' files answer (their names are
    the students' own, which never name an exercise)."""
    return ["--json", str(tmp / "grades.json"), "--csv", str(tmp / "grades.csv"),
            "--db", str(tmp / "grades.db"), "--assignment", "fixture"]


def _nothing_written(tmp):
    return not any((tmp / name).exists() for name in ("grades.json", "grades.csv",
                                                        "grades.db"))


def _env(**extra):
    env = dict(os.environ, COURSE_GRADING_CATALOGUES=CATALOGUE)
    env.update(extra)
    return env


def _grade(args, cwd=None, env=None, python=sys.executable, timeout=600):
    return subprocess.run([python, "-m", "course", "grade", *args], cwd=cwd,
                          env=env or _env(), capture_output=True, text=True,
                          timeout=timeout)


def _bwrap_works():
    from course.grading.jail import Limits, _bwrap_probe

    return _bwrap_probe(Limits()) is None


def test_a_checkout_copy_whose_course_the_sandbox_cannot_import(tmp_path):
    """The issue's case: grading from a copy of the checkout that is not the installed one."""
    # A Python with the course's dependencies but not the course: a venv that sees this
    # venv's site-packages as a plain folder, so the editable install's hook never runs.
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    python = venv / "bin" / "python"
    purelib = subprocess.run([str(python), "-c", "import sysconfig; "
                              "print(sysconfig.get_paths()['purelib'])"],
                             capture_output=True, text=True, check=True).stdout.strip()
    import numpy

    deps = pathlib.Path(numpy.__file__).resolve().parent.parent
    pathlib.Path(purelib, "course_deps.pth").write_text(str(deps) + "\n")
    checkout = tmp_path / "checkout"
    shutil.copytree(COURSE_DIR, checkout / "course",
                    ignore=shutil.ignore_patterns("__pycache__"))
    probe = subprocess.run([str(python), "-I", "-c", "import course"], capture_output=True)
    assert probe.returncode != 0, "the copy's python must not see an installed course"
    student = tmp_path / "alice.ipynb"
    shutil.copy(SOLUTION, student)
    for sandbox in ("none", "auto"):
        result = _grade([str(student), *_outputs(tmp_path), "--sandbox", sandbox],
                        cwd=checkout, python=str(python))
        assert result.returncode == 2, result.stdout + result.stderr
        assert "grader fault" in result.stderr
        assert "did not start" in result.stderr and "course" in result.stderr
        assert "0/" not in result.stdout  # no student was reported with a score
        assert _nothing_written(tmp_path)


def _fake_bwrap(folder, fail_after):
    """A bwrap that fails from its ``fail_after``-th grading process (the probe passes)."""
    counter = folder / "count"
    script = folder / "bwrap"
    script.write_text(
        "#!/bin/sh\n"
        "case \"$*\" in\n"
        "  *course.grading.runner*|*course.grading.collector*)\n"
        f"    n=$(cat {counter} 2>/dev/null || echo 0); n=$((n+1)); echo $n > {counter}\n"
        f"    if [ $n -gt {fail_after} ]; then\n"
        "      echo 'bwrap: Creating new namespace failed: Resource temporarily unavailable'"
        " >&2\n      exit 1\n    fi;;\nesac\n"
        f"exec {shutil.which('bwrap')} \"$@\"\n")
    script.chmod(0o755)
    return str(script)


@pytest.mark.parametrize("fail_after, where", [(0, "nothing graded"),
                                               (2, "no gradebook written")])
def test_a_sandbox_that_cannot_be_made(tmp_path, monkeypatch, capsys, fail_after, where):
    """The sandbox binary fails: at the self-check (0), or for the first student (2)."""
    if not _bwrap_works():
        pytest.skip("bubblewrap does not work here")
    from course.grading import jail

    fake = _fake_bwrap(tmp_path, fail_after)
    real = jail.Jailed._bwrap_args
    monkeypatch.setattr(jail.Jailed, "_bwrap_args", lambda self: [fake, *real(self)[1:]])
    monkeypatch.setenv("COURSE_GRADING_CATALOGUES", CATALOGUE)
    students = []
    for name in ("alice", "bob"):
        shutil.copy(SOLUTION, tmp_path / f"{name}.ipynb")
        students.append(str(tmp_path / f"{name}.ipynb"))
    status = main_grade([*students, *_outputs(tmp_path), "--sandbox", "bwrap"])
    captured = capsys.readouterr()
    assert status == 2, captured.out + captured.err
    assert f"grader fault, {where}" in captured.err
    assert "the cell runner did not start" in captured.err
    assert "Creating new namespace failed" in captured.err
    assert "4/6" not in captured.out and "0/6" not in captured.out
    assert _nothing_written(tmp_path)


def test_a_catalogue_that_cannot_be_loaded(tmp_path, monkeypatch, capsys):
    broken = tmp_path / "broken_items.py"
    broken.write_text("raise ImportError('the catalogue server is down')\n")
    monkeypatch.setenv("COURSE_GRADING_CATALOGUES", str(broken))
    shutil.copy(SOLUTION, tmp_path / "alice.ipynb")
    status = main_grade([str(tmp_path / "alice.ipynb"), *_outputs(tmp_path),
                         "--sandbox", "none"])
    err = capsys.readouterr().err
    assert status == 2
    assert "the grader's items cannot be loaded" in err and "catalogue server is down" in err
    assert _nothing_written(tmp_path)


def test_a_reference_that_cannot_be_computed(tmp_path, monkeypatch, capsys):
    broken = tmp_path / "broken_reference.py"
    broken.write_text(
        "from course.grading.items import Notebook\nNOTEBOOK = Notebook('broken')\n"
        "NOTEBOOK.value('broken-value', 1, expected=lambda: 1 / 0)\n")
    monkeypatch.setenv("COURSE_GRADING_CATALOGUES",
                       os.pathsep.join([CATALOGUE, str(broken)]))
    with pytest.raises(GraderFault, match="broken-value.*ZeroDivisionError"):
        check_catalogue(["broken"])
    shutil.copy(SOLUTION, tmp_path / "alice.ipynb")
    status = main_grade([str(tmp_path / "alice.ipynb"), *_outputs(tmp_path),
                         "--sandbox", "none", "--assignment", "broken"])
    assert status == 2
    assert "reference of item 'broken-value'" in capsys.readouterr().err
    assert _nothing_written(tmp_path)


def _children(pid):
    try:
        text = pathlib.Path(f"/proc/{pid}/task/{pid}/children").read_text()
    except OSError:
        return []
    return [int(p) for p in text.split()]


def _cmdline(pid):
    try:
        return pathlib.Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
    except OSError:
        return b""


def test_a_lost_worker_stops_the_run(tmp_path):
    students = []
    for name in ("alice", "bob", "carol", "dave"):
        shutil.copy(FIXTURES / "infinite_loop.ipynb", tmp_path / f"{name}.ipynb")
        students.append(str(tmp_path / f"{name}.ipynb"))
    proc = subprocess.Popen([sys.executable, "-m", "course", "grade", *students,
                             *_outputs(tmp_path), "--jobs", "2", "--timeout", "5",
                             "--sandbox", "none"], env=_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        worker = None
        deadline = time.monotonic() + 120
        while worker is None and time.monotonic() < deadline and proc.poll() is None:
            for child in _children(proc.pid):
                # a pool worker that has started grading (it has a runner of its own)
                if b"multiprocessing" in _cmdline(child) and _children(child):
                    worker = child
            time.sleep(0.1)
        assert worker is not None, "no grading worker appeared"
        os.kill(worker, signal.SIGKILL)
        out, err = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 2, out + err
    assert "grader fault, no gradebook written" in err and "worker" in err
    assert _nothing_written(tmp_path)


def _notebook(tmp, name, cells):
    nb = v4.new_notebook(cells=[v4.new_code_cell(c) for c in cells])
    path = tmp / f"{name}.ipynb"
    path.write_text(json.dumps(nb))
    return str(path)


def test_a_notebook_that_kills_the_collector_is_a_mark_not_a_fault(tmp_path, monkeypatch):
    """The collector says it is ready before it reads the notebook: what follows is a mark."""
    monkeypatch.setenv("COURSE_GRADING_CATALOGUES", CATALOGUE)
    killer = _notebook(tmp_path, "mallory", [
        "import os, signal\n"
        "def de_casteljau(points, lam):\n    return points[0]\n"
        "de_casteljau = (os.kill(os.getppid(), signal.SIGKILL), de_casteljau)[1]\n"
        "def answer_fixture_bernstein():\n    return 0\n"])
    honest = str(tmp_path / "alice.ipynb")
    shutil.copy(SOLUTION, honest)
    out = tmp_path / "grades.json"
    status = main_grade([killer, honest, "--json", str(out), "--assignment", "fixture",
                         "--timeout", "5"])
    assert status == 0
    reports = {pathlib.Path(r["notebook"]).stem: r for r in
               json.loads(out.read_text())["notebooks"]}
    assert reports["mallory"]["status"] == "graded" and reports["mallory"]["points"] == 0
    assert "ended early" in reports["mallory"]["message"]
    assert reports["alice"]["points"] == 4
