"""The gradebook database (``grade --db``, ``python -m course gradebook``) and late work.

The first tests record made-up reports directly (no grading); the last ones grade the
fixture notebooks with ``python -m course grade --db`` and regrade them: the same rows
again, only the changed item updated (with the reason), the hand marks kept, the late
penalty applied in the export, and two graders writing at once.
"""

import csv
import datetime
import io
import json
import multiprocessing
import os
import pathlib
import shutil
import sqlite3
import subprocess
import sys

import pytest

from course.grading import db, late
from course.grading.cli import main_grade
from course.grading.dbcli import main_gradebook

FIXTURES = pathlib.Path(__file__).parent / "grading_fixtures"
SOLUTION = FIXTURES / "solutions" / "fixture.ipynb"
CATALOGUE = FIXTURES / "fixture_items.py"
UTC = datetime.timezone.utc


def _report(name, points, status="graded"):
    items = [{"item": "a", "points": points[0], "max_points": 1, "status":
              "passed" if points[0] == 1 else "failed", "feedback": "" if points[0] else "no"},
             {"item": "b", "points": points[1], "max_points": 2, "status":
              "passed" if points[1] == 2 else "failed", "feedback": ""}]
    return {"notebook": f"{name}.ipynb", "status": status, "message": "", "assignment":
            "hw", "points": sum(points), "max_points": 3, "items": items,
            "cell_errors": [], "elapsed": 0.1, "isolation": ""}


def _entry(name, points, fingerprints=None, manual=None, digest=None):
    return {"report": _report(name, points), "student": name, "assignment": "hw",
            "content_hash": digest or f"hash-{name}", "submitted_at":
            "2026-10-01T12:00:00+00:00", "fingerprints": fingerprints or {"a": "fa", "b": "fb"},
            "manual": manual or {}, "late": (0.0, 0.0, "")}


def _dump(path):
    connection = sqlite3.connect(path)
    try:
        return {table: connection.execute(f"SELECT * FROM {table} ORDER BY 1, 2").fetchall()
                for table in ("submissions", "grades", "manual_marks", "changes")}
    finally:
        connection.close()


def _record(path, entries, **kw):
    connection = db.connect(str(path))
    try:
        return db.record_run(connection, entries, course_version="1", settings={"t": 30},
                             **kw)
    finally:
        connection.close()


def test_regrading_the_same_submissions_duplicates_nothing(tmp_path):
    path = tmp_path / "g.db"
    _record(path, [_entry("alice", (1, 2)), _entry("bob", (0, 1))])
    first = _dump(path)
    _, changes = _record(path, [_entry("alice", (1, 2)), _entry("bob", (0, 1))])
    assert changes == []
    second = _dump(path)
    # submissions keep their first run; only last_run moves
    assert [row[:-1] for row in second["submissions"]] == \
        [row[:-1] for row in first["submissions"]]
    assert second["grades"] == first["grades"] and len(second["grades"]) == 4
    assert second["changes"] == []


def test_a_changed_item_updates_only_that_grade_and_says_why(tmp_path):
    path = tmp_path / "g.db"
    _record(path, [_entry("alice", (1, 2)), _entry("bob", (0, 1))])
    before = _dump(path)["grades"]
    changed = {"a": "fa", "b": "fb-new"}
    run, changes = _record(path, [_entry("alice", (1, 2), changed),
                                  _entry("bob", (0, 2), changed)])
    assert [(c["student"], c["item"], c["old_points"], c["new_points"]) for c in changes] \
        == [("bob", "b", 1.0, 2.0)]
    assert "definition of item b changed" in changes[0]["reason"]
    after = _dump(path)["grades"]
    differ = [(old, new) for old, new in zip(before, after, strict=True) if old != new]
    # alice's b: same points, new fingerprint only; bob's b: new points, this run
    assert {new[1] for _, new in differ} == {"b"}
    bob_b = [new for _, new in differ if new[0] == 2][0]
    assert bob_b[2] == 2.0 and bob_b[-1] == run
    assert _dump(path)["changes"][0][-1] == changes[0]["reason"]


def test_a_new_submission_is_a_new_row_and_the_export_takes_the_latest(tmp_path):
    path = tmp_path / "g.db"
    _record(path, [_entry("alice", (0, 0))])
    newer = _entry("alice", (1, 2), digest="hash-2")
    newer["submitted_at"] = "2026-10-02T12:00:00+00:00"
    _record(path, [newer])
    connection = db.connect(str(path))
    reports = db.current_reports(connection)
    record = db.history(connection, "alice")
    connection.close()
    assert len(record["submissions"]) == 2
    assert [r["points"] for r in reports] == [3]


def test_hand_marks_are_stored_with_who_and_when(tmp_path):
    path = tmp_path / "g.db"
    marks = {"b": {"criteria": {"idea": 1, "reason": 0}, "feedback": "half"}}
    _record(path, [_entry("alice", (1, 1), manual=marks)], marker="prof-x")
    connection = db.connect(str(path))
    assert db.stored_marks(connection, "alice", "hw") == marks
    [row] = connection.execute("SELECT marker, given_at FROM manual_marks").fetchall()
    connection.close()
    assert row[0] == "prof-x"
    assert datetime.datetime.fromisoformat(row[1]).tzinfo is not None


def _writer(args):
    path, worker, count = args
    for run in range(count):
        entries = [_entry(f"s{worker}-{k}", (k % 2, run % 3)) for k in range(5)]
        _record(path, entries)
    return worker


def test_two_writers_at_once_corrupt_nothing(tmp_path):
    path = str(tmp_path / "g.db")
    _record(path, [])  # the schema exists before the writers race
    context = multiprocessing.get_context("spawn")
    with context.Pool(2) as pool:
        assert sorted(pool.map(_writer, [(path, 0, 20), (path, 1, 20)])) == [0, 1]
    connection = sqlite3.connect(path)
    try:
        assert connection.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        assert connection.execute("SELECT COUNT(*) FROM runs").fetchone() == (41,)
        assert connection.execute("SELECT COUNT(*) FROM submissions").fetchone() == (10,)
        assert connection.execute("SELECT COUNT(*) FROM grades").fetchone() == (20,)
        # every run changed item b of each student (run % 3 cycles), nothing lost
        per_student = connection.execute(
            "SELECT COUNT(*) FROM changes GROUP BY submission").fetchall()
        assert per_student == [(19,)] * 10
    finally:
        connection.close()


def test_a_file_that_is_not_a_gradebook_is_refused(tmp_path):
    other = tmp_path / "other.db"
    connection = sqlite3.connect(other)
    connection.execute("CREATE TABLE x (y)")
    connection.commit()
    connection.close()
    with pytest.raises(ValueError, match="not a course gradebook"):
        db.connect(str(other))
    text = tmp_path / "text.db"
    text.write_text("hello, not a database " * 50)
    with pytest.raises(ValueError, match="not an SQLite database"):
        db.connect(str(text))


# ----------------------------------------------------------------------- late work


def _policy(**spec):
    policies, _ = late.load_policies({"assignments": {"hw": {
        "deadline": "2026-10-01T23:59:00+00:00", **spec}}})
    return policies["hw"]


def _at(hours_late):
    return datetime.datetime(2026, 10, 1, 23, 59, tzinfo=UTC) + \
        datetime.timedelta(hours=hours_late)


def test_percent_per_day_counts_each_started_day_up_to_the_cap():
    policy = _policy(policy="percent-per-day", percent=10, cap=25)
    assert late.penalty(_at(-1), policy) == (0.0, 0.0)
    assert late.penalty(_at(1), policy) == (3600.0, 10.0)
    assert late.penalty(_at(24), policy) == (86400.0, 10.0)
    assert late.penalty(_at(25), policy)[1] == 20.0
    assert late.penalty(_at(24 * 9), policy)[1] == 25.0


def test_grace_period_none_policy_and_extensions():
    policy = _policy(policy="percent-per-day", percent=10, grace_minutes=30)
    assert late.penalty(_at(0.25), policy) == (900.0, 0.0)
    assert late.penalty(_at(0.75), policy)[1] == 10.0
    assert late.penalty(_at(48), _policy()) == (48 * 3600.0, 0.0)  # shown, not penalised
    extension = datetime.datetime(2026, 10, 4, 0, 0, tzinfo=UTC)
    assert late.penalty(_at(48), policy, extension) == (0.0, 0.0)


@pytest.mark.parametrize("spec, message", [
    ({"deadline": "2026-10-01T23:59"}, "has no time zone"),
    ({"deadline": "soon"}, "not an ISO 8601 time"),
    ({"deadline": "2026-10-01T23:59Z", "policy": "halve"}, "policy must be one of"),
    ({"deadline": "2026-10-01T23:59Z", "policy": "percent-per-day"}, "needs \"percent\""),
    ({"deadline": "2026-10-01T23:59Z", "cap": 150}, "'cap' must be a number"),
])
def test_bad_policies_are_clear_errors(spec, message):
    with pytest.raises(ValueError, match=message):
        late.load_policies({"assignments": {"hw": spec}})


# ------------------------------------------------------------- the commands, end to end


def _class(tmp):
    """nbgrader's layout: submitted/<student>/fixture/fixture.ipynb and timestamp.txt."""
    paths = []
    for student, source, stamp in (
            ("alice", SOLUTION, "2026-10-01 20:00:00.000000 UTC"),
            ("bob", FIXTURES / "first_cell_error.ipynb", "2026-10-03 01:00:00.000000 UTC")):
        folder = tmp / "submitted" / student / "fixture"
        folder.mkdir(parents=True)
        shutil.copy(source, folder / "fixture.ipynb")
        (folder / "timestamp.txt").write_text(stamp)
        paths.append(str(folder / "fixture.ipynb"))
    return paths


def _csv(path):
    return list(csv.DictReader(io.StringIO(pathlib.Path(path).read_text(), newline="")))


def test_grade_regrade_hand_marks_late_work_and_export(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("COURSE_GRADING_CATALOGUES", str(CATALOGUE))
    paths = _class(tmp_path)
    database = str(tmp_path / "course.db")
    manual = tmp_path / "manual.json"
    manual.write_text(json.dumps({paths[0]: {"fixture-explain": {
        "criteria": {"idea": 1, "reason": 0.5}, "feedback": "say why"}}}))
    rules = tmp_path / "late.json"
    rules.write_text(json.dumps({
        "assignments": {"fixture": {"deadline": "2026-10-01T23:59:00+00:00",
                                    "policy": "percent-per-day", "percent": 10}},
        "extensions": {}}))
    common = ["--db", database, "--timeout", "10", "--sandbox", "none", "--assignment", "fixture"]
    assert main_grade(paths + common + ["--manual", str(manual), "--late", str(rules),
                                        "--marker", "prof-x"]) == 0
    out = capsys.readouterr().out
    assert "late: bob fixture: 25.0 h after the deadline, 20% off" in out
    first = _dump(database)

    assert main_grade(paths + common) == 0  # no --manual, no --late: both kept
    assert "0 grades changed" in capsys.readouterr().out
    second = _dump(database)
    assert second["grades"] == first["grades"] and second["manual_marks"] == \
        first["manual_marks"]
    assert [r[:-1] for r in second["submissions"]] == [r[:-1] for r in first["submissions"]]

    exported = tmp_path / "grades.csv"
    assert main_gradebook(["--db", database, "--csv", str(exported)]) == 0
    rows = {row["SIS Login ID"]: row for row in _csv(exported)}
    assert rows["alice"]["fixture: fixture-explain"] == "1.5"
    assert rows["alice"]["fixture: total"] == "5.5"       # on time
    assert rows["bob"]["fixture: total"] == "3.2"         # 4 points, 20% off
    moodle = tmp_path / "moodle.csv"
    assert main_gradebook(["--db", database, "--csv", str(moodle), "--layout",
                           "moodle"]) == 0
    assert list(_csv(moodle)[0])[:2] == ["Username", "fixture: fixture-bernstein"]

    capsys.readouterr()
    assert main_gradebook(["--db", database, "--student", "alice", "--stats"]) == 0
    shown = capsys.readouterr().out
    assert "hand mark fixture fixture-explain" in shown and "by prof-x" in shown
    assert "most missed: fixture-explain (100%)" in shown

    # the catalogue changes one item's points: only that item is regraded, with why
    changed = tmp_path / "fixture_items.py"
    changed.write_text(CATALOGUE.read_text().replace(
        '"fixture-bernstein", 1,', '"fixture-bernstein", 2,'))
    monkeypatch.setenv("COURSE_GRADING_CATALOGUES", str(changed))
    assert main_grade(paths + common) == 0
    third = _dump(database)
    differ = {(a[0], a[1]) for a, b in zip(second["grades"], third["grades"], strict=True)
              if a != b}
    assert differ == {(1, "fixture-bernstein"), (2, "fixture-bernstein")}
    assert [(c[3], c[4], c[5]) for c in third["changes"]] == [("fixture-bernstein", 1.0, 2.0)] * 2
    assert all("definition of item fixture-bernstein changed" in c[-1]
               for c in third["changes"])
    assert third["manual_marks"] == first["manual_marks"]


def test_two_grader_processes_write_one_database(tmp_path):
    env = dict(os.environ, COURSE_GRADING_CATALOGUES=str(CATALOGUE))
    database = str(tmp_path / "course.db")
    groups = []
    for group in ("a", "b"):
        folder = tmp_path / group
        folder.mkdir()
        paths = []
        for k in range(2):
            shutil.copy(SOLUTION, folder / f"{group}{k}.ipynb")
            paths.append(str(folder / f"{group}{k}.ipynb"))
        groups.append(paths)
    procs = [subprocess.Popen([sys.executable, "-m", "course", "grade", *paths, "--db",
                               database, "--sandbox", "none", "--timeout", "10",
                               "--assignment", "fixture"], env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for paths in groups + groups]  # each group twice, all four at once
    for proc in procs:
        out, err = proc.communicate(timeout=600)
        assert proc.returncode == 0, out + err
    connection = sqlite3.connect(database)
    try:
        assert connection.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        assert connection.execute("SELECT COUNT(*) FROM runs").fetchone() == (4,)
        assert connection.execute("SELECT COUNT(*) FROM submissions").fetchone() == (4,)
        assert connection.execute("SELECT COUNT(*) FROM grades").fetchone() == (12,)
        assert connection.execute("SELECT COUNT(*) FROM changes").fetchone() == (0,)
    finally:
        connection.close()
