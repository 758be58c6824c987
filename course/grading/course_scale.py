"""``grade``'s flags for a whole course: ``--db``, ``--marker``, ``--late``, ``--cluster``.

:func:`add_arguments` adds them to ``python -m course grade``'s parser; the rest of this
module runs them: the gradebook database (:mod:`course.grading.db`), late work
(:mod:`course.grading.late`) and a Dask cluster (:mod:`course.grading.cluster`).
"""

__all__ = ["add_arguments"]


def add_arguments(parser):
    """Add the course-scale flags to ``python -m course grade``'s parser."""
    parser.add_argument("--db", metavar="FILE",
                        help="record the run in a gradebook database (SQLite): "
                             "submissions, item grades, hand marks, what changed and why")
    parser.add_argument("--marker", metavar="NAME",
                        help="who gave the --manual marks (default: the login name)")
    parser.add_argument("--late", metavar="FILE",
                        help="JSON with each assignment's deadline and late-work policy, "
                             "and per-student extensions (needs --db)")
    parser.add_argument("--cluster", metavar="ADDRESS",
                        help="grade on a Dask distributed cluster (tcp://host:8786), or "
                             "local:N for N worker processes on this machine")


class Scale:
    """What the course-scale flags of one ``grade`` run decided (see :func:`prepare`)."""

    def __init__(self, db_path=None, marker=None, rules=None, given_rules=False):
        self.db_path = db_path
        self.marker = marker
        self.rules = rules
        self.given_rules = given_rules
        self.keys = {}  # notebook path -> (student, assignment)


def prepare(args, protected):
    """Check ``--db``, ``--late`` and ``--marker`` before grading; return a :class:`Scale`.

    Raises
    ------
    ValueError
        A flag that cannot work, naming it (the caller exits with status 2).
    """
    import getpass
    import json
    import pathlib

    from course.grading import db, gradebook, late

    if args.late and not args.db:
        raise ValueError("--late needs --db (the penalties are kept in the gradebook)")
    if args.db is None:
        return Scale()
    path = gradebook.check_target(args.db, (".db", ".sqlite", ".sqlite3"), protected)
    rules, given = None, False
    if args.late:
        try:
            rules = json.loads(pathlib.Path(args.late).read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            raise ValueError(f"--late {args.late}: {exc}") from None
        late.load_policies(rules)  # raises with the assignment and the rule
        given = True
    if pathlib.Path(path).exists():
        connection = db.connect(path, create=False)
        try:
            if rules is None:
                rules = db.late_rules(connection)
        finally:
            connection.close()
    try:
        marker = args.marker or getpass.getuser()
    except (KeyError, OSError):
        marker = "instructor"
    return Scale(path, marker, rules, given)


def _key(path, assignment):
    """The student and assignment of a notebook, before it is graded."""
    from course.grading import gradebook
    from course.grading.grader import Unreadable, detect_assignment, read_notebook

    try:
        name = assignment or detect_assignment(read_notebook(path), path)
    except Unreadable:
        name = assignment
    return gradebook.student_id({"notebook": path, "assignment": name}), name


def with_stored_marks(scale, tasks):
    """The grading tasks with each student's hand marks from the database added.

    A mark given in this run's ``--manual`` file wins over the stored one (and replaces
    it when the run is recorded); the others are kept, so a regrade keeps them.
    """
    if scale.db_path is None:
        return tasks
    import os

    from course.grading import db

    if not os.path.exists(scale.db_path):
        for path, _, assignment, _ in tasks:
            scale.keys[path] = _key(path, assignment)
        return tasks
    connection = db.connect(scale.db_path, create=False)
    try:
        out = []
        for path, given, assignment, options in tasks:
            student, name = scale.keys[path] = _key(path, assignment)
            stored = db.stored_marks(connection, student, name or "") if name else {}
            out.append((path, {**stored, **given}, assignment, options))
    finally:
        connection.close()
    return out


def settings_of(options):
    """The grader's settings that can change a grade, as the database records them."""
    return {"timeout": options.timeout, "notebook_timeout": options.notebook_timeout,
            "memory": options.limits.memory, "cpu": options.limits.cpu,
            "processes": options.limits.processes, "max_cells": options.max_cells,
            "max_bytes": options.max_bytes, "sandbox": options.isolation.mode}


def record(scale, tasks, results, options, given_manual, stream):
    """Record the run in the database and print what changed and who was late.

    ``given_manual`` maps each notebook path to the marks its ``--manual`` entry gave.
    """
    if scale.db_path is None:
        return
    import hashlib

    import course
    from course.grading import db, late
    from course.grading.registry import items_for

    policies, extensions = late.load_policies(scale.rules) if scale.rules else ({}, {})
    entries, prints, fingerprints = [], {}, {}
    for (path, _, _, _), report in zip(tasks, results, strict=True):
        student, name = scale.keys.get(path) or _key(path, None)
        name = report.get("assignment") or name
        try:
            with open(path, "rb") as stream_in:
                digest = hashlib.sha256(stream_in.read()).hexdigest()
            submitted = late.submission_time(path)
        except OSError:
            digest, submitted = "unreadable", None
        when = submitted.isoformat() if submitted else ""
        lateness = (0.0, 0.0, "")
        if submitted and name in policies:
            policy = policies[name]
            seconds, percent = late.penalty(submitted, policy,
                                            extensions.get(student, {}).get(name))
            text = policy.describe() + (" (extension)" if extensions.get(student, {})
                                        .get(name) else "")
            lateness = (seconds, percent, text)
            if seconds > 0:
                prints[path] = (f"   late: {student} {name}: {seconds / 3600:.1f} h after "
                                f"the deadline, {percent:g}% off ({text})")
        if name not in fingerprints:
            fingerprints[name] = ({item.id: db.fingerprint(item) for item in items_for(name)}
                                  if name else {})
        entries.append({"report": report, "student": student, "assignment": name,
                        "content_hash": digest, "submitted_at": when,
                        "fingerprints": fingerprints[name],
                        "manual": given_manual.get(path, {}), "late": lateness})
    import sqlite3

    try:
        connection = db.connect(scale.db_path)
        try:
            run, changes = db.record_run(
                connection, entries, course_version=course.__version__,
                settings=settings_of(options), marker=scale.marker,
                rules=scale.rules if scale.given_rules else None)
        finally:
            connection.close()
    except sqlite3.Error as exc:
        raise OSError(f"--db {scale.db_path}: {exc}") from exc
    for path in (t[0] for t in tasks):
        if path in prints:
            print(prints[path], file=stream)
    for change in changes:
        print(f"   changed: {change['student']} {change['item']}: "
              f"{change['old_points']:g} -> {change['new_points']:g} ({change['reason']})",
              file=stream)
    print(f"   recorded in {scale.db_path} (run {run}, {len(entries)} submissions, "
          f"{len(changes)} grades changed)", file=stream)
