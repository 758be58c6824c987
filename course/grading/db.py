"""The gradebook database: every grading run, every item's grade, hand marks, what changed.

SQLite through the standard library's :mod:`sqlite3`, one file (``--db FILE``). The ideas
of the schema are nbgrader's gradebook: one row per submission and per grade, hand marks
kept beside the automatic ones.

Tables
    ``runs``
        One row per ``grade`` run that recorded anything: when, the course version,
        the grader's settings (JSON).
    ``submissions``
        One row per distinct submission: ``student``, ``assignment``, the SHA-256 of
        the notebook file (``content_hash``), ``submitted_at`` (UTC), its status and
        message, and the late-work columns (seconds late, percent off, the policy).
        Unique on ``(student, assignment, content_hash)``: grading the same file again
        adds no row.
    ``grades``
        One row per submission and item: points, max points, status, feedback, rubric
        criteria (JSON), and ``fingerprint``, a hash of the item's definition (points,
        request, reference values) when it was graded.
    ``manual_marks``
        The instructor's marks, one row per student, assignment and item: the marks as
        given (a number, or rubric criteria and feedback, JSON), who gave them and when.
        ``grade`` uses them for every later run, so they survive every regrade.
    ``late_rules``
        The late-work file of the last run that gave one (:mod:`course.grading.late`),
        used by later runs that give none.
    ``changes``
        One row per grade that a later run changed: old and new points, status and
        feedback, the run, and why (the item's definition changed, the course version
        or the settings changed, a new hand mark).

Concurrency
    Every write is one ``BEGIN IMMEDIATE`` transaction (the write lock is taken at the
    start, so two graders never interleave a read-compare-write), with a busy timeout;
    each process opens its own connection and never keeps one across a fork.
"""

import contextlib
import datetime
import hashlib
import json
import sqlite3

__all__ = ["SCHEMA_VERSION", "class_statistics", "connect", "current_reports",
           "fingerprint", "history", "late_rules", "record_run", "stored_marks"]

SCHEMA_VERSION = 1
#: Seconds a writer waits for another writer's transaction.
BUSY_TIMEOUT = 120

_SCHEMA = """
CREATE TABLE IF NOT EXISTS runs (
    id INTEGER PRIMARY KEY,
    started_at TEXT NOT NULL,
    course_version TEXT NOT NULL,
    settings TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS submissions (
    id INTEGER PRIMARY KEY,
    student TEXT NOT NULL,
    assignment TEXT NOT NULL,
    content_hash TEXT NOT NULL,
    submitted_at TEXT NOT NULL,
    notebook TEXT NOT NULL,
    status TEXT NOT NULL,
    message TEXT NOT NULL,
    late_seconds REAL NOT NULL DEFAULT 0,
    penalty_percent REAL NOT NULL DEFAULT 0,
    late_policy TEXT NOT NULL DEFAULT '',
    first_run INTEGER NOT NULL REFERENCES runs(id),
    last_run INTEGER NOT NULL REFERENCES runs(id),
    UNIQUE (student, assignment, content_hash)
);
CREATE TABLE IF NOT EXISTS grades (
    submission INTEGER NOT NULL REFERENCES submissions(id),
    item TEXT NOT NULL,
    points REAL NOT NULL,
    max_points REAL NOT NULL,
    status TEXT NOT NULL,
    feedback TEXT NOT NULL,
    criteria TEXT,
    fingerprint TEXT NOT NULL,
    changed_in INTEGER NOT NULL REFERENCES runs(id),
    PRIMARY KEY (submission, item)
);
CREATE TABLE IF NOT EXISTS manual_marks (
    student TEXT NOT NULL,
    assignment TEXT NOT NULL,
    item TEXT NOT NULL,
    marks TEXT NOT NULL,
    marker TEXT NOT NULL,
    given_at TEXT NOT NULL,
    PRIMARY KEY (student, assignment, item)
);
CREATE TABLE IF NOT EXISTS late_rules (
    id INTEGER PRIMARY KEY CHECK (id = 1),
    spec TEXT NOT NULL,
    saved_at TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS changes (
    id INTEGER PRIMARY KEY,
    run INTEGER NOT NULL REFERENCES runs(id),
    submission INTEGER NOT NULL REFERENCES submissions(id),
    item TEXT NOT NULL,
    old_points REAL,
    new_points REAL,
    old_status TEXT,
    new_status TEXT,
    old_feedback TEXT,
    new_feedback TEXT,
    reason TEXT NOT NULL
);
"""


def _now():
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")


def connect(path, *, create=True):
    """Open the gradebook at ``path`` (autocommit mode; writes use :func:`_write`).

    Raises
    ------
    ValueError
        When the file is not a gradebook database of this version.
    """
    connection = sqlite3.connect(path, timeout=BUSY_TIMEOUT, isolation_level=None)
    connection.execute(f"PRAGMA busy_timeout = {BUSY_TIMEOUT * 1000}")
    connection.execute("PRAGMA foreign_keys = ON")
    try:
        version = connection.execute("PRAGMA user_version").fetchone()[0]
        tables = {row[0] for row in connection.execute(
            "SELECT name FROM sqlite_master WHERE type = 'table'")}
    except sqlite3.DatabaseError as exc:
        connection.close()
        raise ValueError(f"{path}: not an SQLite database ({exc})") from None
    if tables and version != SCHEMA_VERSION:
        connection.close()
        raise ValueError(f"{path}: not a course gradebook (schema version {version}, "
                         f"expected {SCHEMA_VERSION})")
    if not tables:
        if not create:
            connection.close()
            raise ValueError(f"{path}: the gradebook is empty (grade with --db first)")
        with _write(connection):
            for statement in _SCHEMA.split(";"):
                if statement.strip():
                    connection.execute(statement)
            connection.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
    return connection


@contextlib.contextmanager
def _write(connection):
    """One write transaction that holds the write lock from its start."""
    connection.execute("BEGIN IMMEDIATE")
    try:
        yield connection
    except BaseException:
        connection.execute("ROLLBACK")
        raise
    connection.execute("COMMIT")


def _stable(value):
    """A text that is the same for equal values in every process (arrays in full)."""
    try:
        import numpy as np
    except ImportError:  # pragma: no cover - numpy is a run-time dependency
        np = None
    if np is not None and isinstance(value, np.ndarray):
        return f"ndarray{value.shape}{value.dtype}:{value.tobytes().hex()}"
    if isinstance(value, (list, tuple)):
        return type(value).__name__ + "[" + ",".join(_stable(v) for v in value) + "]"
    if isinstance(value, (set, frozenset)):  # no order of its own: string hashing varies
        return type(value).__name__ + "{" + ",".join(sorted(_stable(v) for v in value)) + "}"
    if isinstance(value, dict):
        return "{" + ",".join(f"{_stable(k)}:{_stable(v)}"
                              for k, v in sorted(value.items(), key=repr)) + "}"
    if isinstance(value, float):
        return value.hex()
    return repr(value)


def fingerprint(item):
    """A hash of what an item grades against: kind, points, request, reference, rubric."""
    parts = [item.kind, repr(float(item.points)), json.dumps(item.request(), sort_keys=True,
                                                             default=repr)]
    if item.auto:
        parts.append(_stable(item.expected))
    else:
        parts.append(_stable([c.as_dict() for c in getattr(item, "rubric", ())]))
    return hashlib.sha256("\x00".join(parts).encode()).hexdigest()[:16]


def stored_marks(connection, student, assignment):
    """The hand marks kept for one student and assignment: ``{item: marks}``."""
    rows = connection.execute("SELECT item, marks FROM manual_marks WHERE student = ? AND "
                              "assignment = ?", (student, assignment))
    return {item: json.loads(marks) for item, marks in rows}


def _reasons(old_run, new_run, old_fp, new_fp, item_id, manual_changed):
    reasons = []
    if manual_changed:
        reasons.append(manual_changed)
    if old_fp != new_fp:
        reasons.append(f"the definition of item {item_id} changed (points, inputs or "
                       "reference)")
    if old_run["course_version"] != new_run["course_version"]:
        reasons.append(f"course version {old_run['course_version']} -> "
                       f"{new_run['course_version']}")
    old_settings, new_settings = json.loads(old_run["settings"]), new_run["settings"]
    differ = sorted(k for k in set(old_settings) | set(new_settings)
                    if old_settings.get(k) != new_settings.get(k))
    if differ:
        reasons.append("grader settings changed: " + ", ".join(
            f"{k} {old_settings.get(k)} -> {new_settings.get(k)}" for k in differ))
    return "; ".join(reasons) or "the answer gave another result on this run"


def late_rules(connection):
    """The late-work rules saved by an earlier run (the JSON data), or ``None``."""
    row = connection.execute("SELECT spec FROM late_rules WHERE id = 1").fetchone()
    return json.loads(row[0]) if row else None


def record_run(connection, submissions, *, course_version, settings, marker=None,
               rules=None):
    """Record one grading run in one transaction; return ``(run id, [change dicts])``.

    Parameters
    ----------
    connection : sqlite3.Connection
        From :func:`connect`.
    submissions : list of dict
        One per notebook: ``report`` (``NotebookReport.as_dict()``), ``student``,
        ``assignment``, ``content_hash``, ``submitted_at`` (ISO text), ``fingerprints``
        (``{item: fingerprint}``), ``manual`` (the marks given on this run, or ``{}``),
        ``late`` (``(seconds, percent, policy text)``).
    course_version : str
    settings : dict
        The grader's settings that can change a grade (time and memory limits, sandbox).
    marker : str, optional
        Who gave this run's hand marks.
    rules : dict, optional
        This run's late-work file, saved for later runs.
    """
    changes = []
    with _write(connection):
        run = connection.execute(
            "INSERT INTO runs (started_at, course_version, settings) VALUES (?, ?, ?)",
            (_now(), course_version, json.dumps(settings, sort_keys=True))).lastrowid
        new_run = {"course_version": course_version, "settings": settings}
        if rules is not None:
            connection.execute(
                "INSERT INTO late_rules (id, spec, saved_at) VALUES (1, ?, ?) ON CONFLICT "
                "(id) DO UPDATE SET spec = excluded.spec, saved_at = excluded.saved_at",
                (json.dumps(rules, sort_keys=True), _now()))
        for entry in submissions:
            changes += _record_one(connection, run, new_run, entry, marker)
    return run, changes


def _record_one(connection, run, new_run, entry, marker):
    report = entry["report"]
    key = (entry["student"], entry["assignment"] or "", entry["content_hash"])
    seconds, percent, policy = entry.get("late", (0.0, 0.0, ""))
    found = connection.execute("SELECT id, last_run FROM submissions WHERE student = ? AND "
                               "assignment = ? AND content_hash = ?", key).fetchone()
    if found is None:
        submission = connection.execute(
            "INSERT INTO submissions (student, assignment, content_hash, submitted_at, "
            "notebook, status, message, late_seconds, penalty_percent, late_policy, "
            "first_run, last_run) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
            (*key, entry["submitted_at"], report["notebook"], report["status"],
             report["message"], seconds, percent, policy, run, run)).lastrowid
        previous_run = None
    else:
        submission, last = found
        previous_run = dict(zip(("course_version", "settings"), connection.execute(
            "SELECT course_version, settings FROM runs WHERE id = ?", (last,)).fetchone(),
            strict=True))
        connection.execute(
            "UPDATE submissions SET status = ?, message = ?, late_seconds = ?, "
            "penalty_percent = ?, late_policy = ?, last_run = ? WHERE id = ?",
            (report["status"], report["message"], seconds, percent, policy, run,
             submission))
    manual_changed = {}
    for item_id, marks in entry.get("manual", {}).items():
        text = json.dumps(marks, sort_keys=True)
        old = connection.execute("SELECT marks FROM manual_marks WHERE student = ? AND "
                                 "assignment = ? AND item = ?", (*key[:2], item_id)).fetchone()
        if old is None or old[0] != text:
            connection.execute(
                "INSERT INTO manual_marks (student, assignment, item, marks, marker, "
                "given_at) VALUES (?, ?, ?, ?, ?, ?) ON CONFLICT (student, assignment, item) "
                "DO UPDATE SET marks = excluded.marks, marker = excluded.marker, "
                "given_at = excluded.given_at", (*key[:2], item_id, text, marker or "",
                                                 _now()))
            manual_changed[item_id] = f"hand mark by {marker or 'the instructor'}"
    changes = []
    for item in report.get("items", []):
        new = (float(item["points"]), float(item["max_points"]), item["status"],
               item["feedback"], json.dumps(item.get("criteria"), sort_keys=True)
               if item.get("criteria") is not None else None)
        fp = entry["fingerprints"].get(item["item"], "")
        old = connection.execute(
            "SELECT points, max_points, status, feedback, criteria, fingerprint FROM grades "
            "WHERE submission = ? AND item = ?", (submission, item["item"])).fetchone()
        if old is None:
            connection.execute(
                "INSERT INTO grades (submission, item, points, max_points, status, "
                "feedback, criteria, fingerprint, changed_in) VALUES (?, ?, ?, ?, ?, ?, ?, "
                "?, ?)", (submission, item["item"], *new, fp, run))
            continue
        if tuple(old[:5]) == new:
            if old[5] != fp:  # same grade under a changed definition: keep it, note the hash
                connection.execute("UPDATE grades SET fingerprint = ? WHERE submission = ? "
                                   "AND item = ?", (fp, submission, item["item"]))
            continue
        reason = _reasons(previous_run or new_run, new_run, old[5], fp, item["item"],
                          manual_changed.get(item["item"]))
        connection.execute(
            "UPDATE grades SET points = ?, max_points = ?, status = ?, feedback = ?, "
            "criteria = ?, fingerprint = ?, changed_in = ? WHERE submission = ? AND "
            "item = ?", (*new, fp, run, submission, item["item"]))
        connection.execute(
            "INSERT INTO changes (run, submission, item, old_points, new_points, "
            "old_status, new_status, old_feedback, new_feedback, reason) VALUES "
            "(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", (run, submission, item["item"], old[0],
                                               new[0], old[2], new[2], old[3], new[3],
                                               reason))
        changes.append({"student": key[0], "assignment": key[1], "item": item["item"],
                        "old_points": old[0], "new_points": new[0], "reason": reason})
    return changes


def current_reports(connection):
    """The latest submission of each student and assignment, as report dicts.

    Each has the keys ``NotebookReport.as_dict()`` gives plus ``student``,
    ``submitted_at``, ``late_seconds``, ``penalty_percent``, ``late_policy`` and
    ``raw_points``; ``points`` is the total after the late penalty:
    ``points = raw_points * (1 - penalty_percent / 100)``.
    """
    rows = connection.execute(
        "SELECT s.id, s.student, s.assignment, s.submitted_at, s.notebook, s.status, "
        "s.message, s.late_seconds, s.penalty_percent, s.late_policy FROM submissions s "
        "WHERE s.id = (SELECT t.id FROM submissions t WHERE t.student = s.student AND "
        "t.assignment = s.assignment ORDER BY t.submitted_at DESC, t.id DESC LIMIT 1) "
        "ORDER BY s.assignment, s.student").fetchall()
    reports = []
    for (sid, student, assignment, submitted, notebook, status, message, late, percent,
         policy) in rows:
        items = [{"item": item, "points": points, "max_points": top, "status": st,
                  "feedback": feedback} for item, points, top, st, feedback in
                 connection.execute("SELECT item, points, max_points, status, feedback FROM "
                                    "grades WHERE submission = ? ORDER BY rowid", (sid,))]
        raw = sum(i["points"] for i in items)
        reports.append({"notebook": notebook, "student": student,
                        "assignment": assignment or None, "status": status,
                        "message": message, "items": items, "raw_points": raw,
                        "points": raw * (1 - percent / 100.0),
                        "max_points": sum(i["max_points"] for i in items),
                        "submitted_at": submitted, "late_seconds": late,
                        "penalty_percent": percent, "late_policy": policy,
                        "cell_errors": [], "elapsed": 0.0, "isolation": ""})
    return reports


def history(connection, student):
    """One student's record: submissions (oldest first), changes, hand marks."""
    submissions = [dict(zip(("id", "assignment", "content_hash", "submitted_at", "status",
                             "late_seconds", "penalty_percent", "first_run", "last_run"),
                            row, strict=True)) for row in connection.execute(
        "SELECT id, assignment, content_hash, submitted_at, status, late_seconds, "
        "penalty_percent, first_run, last_run FROM submissions WHERE student = ? "
        "ORDER BY submitted_at, id", (student,))]
    for entry in submissions:
        entry["points"] = connection.execute(
            "SELECT COALESCE(SUM(points), 0), COALESCE(SUM(max_points), 0) FROM grades "
            "WHERE submission = ?", (entry["id"],)).fetchone()
    changes = [dict(zip(("at", "assignment", "item", "old_points", "new_points", "reason"),
                        row, strict=True)) for row in connection.execute(
        "SELECT r.started_at, s.assignment, c.item, c.old_points, c.new_points, c.reason "
        "FROM changes c JOIN submissions s ON s.id = c.submission JOIN runs r ON "
        "r.id = c.run WHERE s.student = ? ORDER BY c.id", (student,))]
    marks = [dict(zip(("assignment", "item", "marks", "marker", "given_at"), row,
                       strict=True))
             for row in connection.execute(
        "SELECT assignment, item, marks, marker, given_at FROM manual_marks WHERE "
        "student = ? ORDER BY assignment, item", (student,))]
    return {"student": student, "submissions": submissions, "changes": changes,
            "manual_marks": marks}


def class_statistics(reports):
    """Per assignment and item: students, mean points, and how many missed full marks.

    Returns ``{assignment: [{"item", "students", "mean", "max_points", "missed"}, ...]}``
    with the items in the gradebook's order; ``missed`` counts the graded submissions
    that did not earn the item's full points.
    """
    table = {}
    for report in reports:
        if report["status"] != "graded":
            continue
        rows = table.setdefault(report["assignment"], {})
        for item in report["items"]:
            row = rows.setdefault(item["item"], {"item": item["item"], "students": 0,
                                                 "total": 0.0, "missed": 0,
                                                 "max_points": item["max_points"]})
            row["students"] += 1
            row["total"] += item["points"]
            row["missed"] += item["points"] < item["max_points"]
    return {assignment: [{"item": r["item"], "students": r["students"],
                          "mean": r["total"] / r["students"], "max_points": r["max_points"],
                          "missed": r["missed"]} for r in rows.values()]
            for assignment, rows in table.items()}
