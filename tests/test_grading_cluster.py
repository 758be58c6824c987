"""``grade --cluster``: a Dask cluster grades the class exactly as a local run, and loses no one.

Each test runs ``python -m course grade`` in a subprocess (Dask's worker processes are
spawned from it): the same class with ``--jobs 1`` and with ``--cluster local:2``
gives the same reports and the same database rows; a worker killed while it grades is
replaced and its notebook graded again; a worker lost on every try is a grader fault.
"""

import json
import os
import pathlib
import shutil
import signal
import sqlite3
import subprocess
import sys
import time

import pytest

from course.grading.cluster import parse_address

pytest.importorskip("distributed", reason="the cluster extra is not installed")

FIXTURES = pathlib.Path(__file__).parent / "grading_fixtures"
CATALOGUE = str(FIXTURES / "fixture_items.py")
CLASS = ["solutions/fixture", "first_cell_error", "deleted_reordered", "calls_library",
         "invalid_json", "redefined_check"]


def _env(**extra):
    return dict(os.environ, COURSE_GRADING_CATALOGUES=CATALOGUE, **extra)


def _class(tmp):
    paths = []
    for k, name in enumerate(CLASS):
        target = tmp / f"student{k}.ipynb"
        shutil.copy(FIXTURES / f"{name}.ipynb", target)
        paths.append(str(target))
    return paths


def _grade(args, env=None):
    return subprocess.run([sys.executable, "-m", "course", "grade", *args,
                           "--assignment", "fixture"],
                          env=env or _env(), capture_output=True, text=True, timeout=900)


def _rows(path):
    connection = sqlite3.connect(path)
    try:
        return (connection.execute("SELECT student, assignment, content_hash, status, "
                                   "message FROM submissions ORDER BY 1").fetchall(),
                connection.execute("SELECT s.student, g.item, g.points, g.max_points, "
                                   "g.status, g.feedback, g.fingerprint FROM grades g JOIN "
                                   "submissions s ON s.id = g.submission ORDER BY 1, 2")
                .fetchall())
    finally:
        connection.close()


def _reports(path):
    reports = json.loads(pathlib.Path(path).read_text())["notebooks"]
    for report in reports:
        assert report.pop("elapsed") >= 0
    return reports


def test_the_cluster_grades_the_class_as_the_local_run_does(tmp_path):
    paths = _class(tmp_path)
    runs = {}
    for label, how in (("local", ["--jobs", "1"]), ("cluster", ["--cluster", "local:2"])):
        result = _grade(paths + how + ["--json", str(tmp_path / f"{label}.json"), "--db",
                                       str(tmp_path / f"{label}.db"), "--timeout", "5"])
        assert result.returncode == 2, result.stderr  # invalid_json is not graded
        assert "grader fault" not in result.stderr
        runs[label] = (_reports(tmp_path / f"{label}.json"), _rows(tmp_path / f"{label}.db"))
    assert runs["cluster"] == runs["local"]
    reports = {pathlib.Path(r["notebook"]).name: r for r in runs["local"][0]}
    assert reports["student0.ipynb"]["points"] == 4  # the solution, the written answer left
    assert reports["student4.ipynb"]["status"] == "unreadable"


def _descendants(pid):
    found, todo = [], [pid]
    while todo:
        parent = todo.pop()
        children = []
        # every thread's children: Dask runs the task, which starts the runner, in a thread
        for task in pathlib.Path(f"/proc/{parent}/task").glob("*"):
            try:
                children += (task / "children").read_text().split()
            except OSError:
                continue
        for child in map(int, children):
            found.append(child)
            todo.append(child)
    return found


def _cmdline(pid):
    try:
        return pathlib.Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
    except OSError:
        return b""


def _kill_a_grading_worker(proc, progress):
    """SIGKILL a Dask worker running a notebook's cells, once a first notebook is graded."""
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None and \
            "[1/4]" not in progress.read_text():  # past the workers' self-checks
        time.sleep(0.1)
    while time.monotonic() < deadline and proc.poll() is None:
        for pid in _descendants(proc.pid):
            line = _cmdline(pid)
            if b"course.grading" in line or b"multiprocessing" not in line:
                continue
            if any(b"course.grading.runner" in _cmdline(c) for c in _descendants(pid)):
                os.kill(pid, signal.SIGKILL)
                return pid
        time.sleep(0.1)
    raise AssertionError("no Dask worker was seen grading")


def _slow_class(tmp):
    paths = []
    for k in range(3):
        target = tmp / f"looper{k}.ipynb"
        shutil.copy(FIXTURES / "infinite_loop.ipynb", target)
        paths.append(str(target))
    shutil.copy(FIXTURES / "solutions" / "fixture.ipynb", tmp / "honest.ipynb")
    return paths + [str(tmp / "honest.ipynb")]


def _start(paths, tmp, env):
    with open(tmp / "stderr.txt", "w") as stderr:
        return subprocess.Popen([sys.executable, "-m", "course", "grade", *paths,
                                 "--cluster", "local:2", "--json", str(tmp / "grades.json"),
                                 "--assignment", "fixture",
                                 "--timeout", "4", "--sandbox", "none"], env=env,
                                stdout=subprocess.PIPE, stderr=stderr, text=True)


def test_a_lost_worker_notebook_is_graded_again_not_zeroed(tmp_path):
    paths = _slow_class(tmp_path)
    proc = _start(paths, tmp_path, _env())
    try:
        _kill_a_grading_worker(proc, tmp_path / "stderr.txt")
        out = proc.communicate(timeout=600)[0]
        err = (tmp_path / "stderr.txt").read_text()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, out + err
    reports = {pathlib.Path(r["notebook"]).stem: r for r in _reports(tmp_path / "grades.json")}
    assert sorted(reports) == ["honest", "looper0", "looper1", "looper2"]
    assert all(r["status"] == "graded" for r in reports.values())
    for k in range(3):  # each looper earns what the infinite-loop fixture earns
        items = {i["item"]: i for i in reports[f"looper{k}"]["items"]}
        assert items["fixture-bernstein"]["points"] == 1
        assert items["fixture-de-casteljau"]["status"] == "timeout"
    assert reports["honest"]["points"] == 4


def test_a_worker_lost_on_every_try_is_a_grader_fault(tmp_path):
    paths = _slow_class(tmp_path)
    env = _env(DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES="0")
    proc = _start(paths, tmp_path, env)
    try:
        _kill_a_grading_worker(proc, tmp_path / "stderr.txt")
        out = proc.communicate(timeout=600)[0]
        err = (tmp_path / "stderr.txt").read_text()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 2, out + err
    assert "grader fault" in err and "worker was lost" in err
    assert not (tmp_path / "grades.json").exists()


@pytest.mark.parametrize("address, message", [("local:0", "worker count"),
                                              ("local:two", "worker count"),
                                              ("cluster", "scheduler address")])
def test_a_malformed_address_is_a_clear_error(address, message):
    with pytest.raises(ValueError, match=message):
        parse_address(address)
    assert parse_address("local:3") == (None, 3)
    assert parse_address("tcp://10.0.0.1:8786") == ("tcp://10.0.0.1:8786", None)
