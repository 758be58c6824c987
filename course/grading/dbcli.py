"""``python -m course gradebook``: export, one student's history, the class's statistics.

``gradebook --db FILE [--csv OUT [--layout canvas|moodle]] [--student NAME] [--stats]``
reads the gradebook database that ``grade --db FILE`` writes (:mod:`course.grading.db`).

* ``--csv OUT`` writes the LMS import of each student's latest submission per
  assignment, through :func:`course.grading.gradebook.gradebook_csv` (one column per
  item and a total per assignment; the total is after the late penalty). ``--layout
  canvas`` (the default) keeps that writer's Canvas columns; ``--layout moodle`` keeps
  its ``SIS Login ID`` as Moodle's ``Username`` identifier and the grade columns. A
  student with several assignments gets one row.
* ``--student NAME`` prints the student's submissions, late penalties, the grades a
  regrade changed and why, and the hand marks with who gave them and when.
* ``--stats`` (also the default when nothing else is asked) prints, per assignment and
  item, the mean points and how many students missed full marks, and the items most
  students miss.
"""

import argparse
import csv
import io
import json
import sys

__all__ = ["format_history", "format_statistics", "lms_csv", "main_gradebook"]

LAYOUTS = ("canvas", "moodle")
_CANVAS_IDS = ["Student", "ID", "SIS User ID", "SIS Login ID", "Section"]


def _as_writer_report(report):
    """A report dict the gradebook writer names after the student, whatever the file was."""
    import os

    # the writer takes the folder's name when the file is named after the exercise
    # (nbgrader's submitted/<student>/<exercise>.ipynb): exactly the student's name here
    path = os.path.join(os.sep, report["student"], f"{report['assignment'] or 'unknown'}"
                                                   ".ipynb")
    return dict(report, notebook=path)


def lms_csv(reports, layout="canvas"):
    """The LMS CSV of the database's current reports (see the module docstring)."""
    from course.grading import gradebook
    from course.grading.registry import items_for

    if layout not in LAYOUTS:
        raise ValueError(f"--layout must be one of {', '.join(LAYOUTS)}, not {layout!r}")
    text = gradebook.gradebook_csv([_as_writer_report(r) for r in reports], items_for)
    rows = list(csv.reader(io.StringIO(text, newline="")))
    header, body = rows[0], rows[1:]
    merged, order = {}, []
    for row in body:  # one row per student: the writer gives one per submission
        key = row[header.index("SIS Login ID")]
        if key not in merged:
            merged[key] = row
            order.append(key)
        else:
            merged[key] = [old or new for old, new in zip(merged[key], row, strict=True)]
    if len(merged) == len(body) and layout == "canvas":
        return text  # nothing to merge: the writer's own text, byte for byte
    if layout == "moodle":
        keep = [i for i, name in enumerate(header) if name not in _CANVAS_IDS]
        login = header.index("SIS Login ID")
        header = ["Username"] + [header[i] for i in keep]
        for key in order:
            merged[key] = [merged[key][login]] + [merged[key][i] for i in keep]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\r\n")
    writer.writerow(header)
    writer.writerows(merged[key] for key in order)
    return out.getvalue()


def _points(value):
    value = float(value)
    return str(int(value)) if value.is_integer() else f"{value:.2f}".rstrip("0")


def format_history(record):
    """One student's history as lines of text."""
    lines = [f"== {record['student']}"]
    if not record["submissions"]:
        return lines + ["   no submissions in the gradebook"]
    for s in record["submissions"]:
        got, top = s["points"]
        late = (f", {s['late_seconds'] / 3600:.1f} h late, {s['penalty_percent']:g}% off"
                if s["late_seconds"] > 0 else "")
        lines.append(f"   {s['assignment'] or '?'}  submitted {s['submitted_at']}  "
                     f"{s['content_hash'][:12]}  {s['status']}  {_points(got)}/{_points(top)}"
                     f"{late}  (runs {s['first_run']}-{s['last_run']})")
    for c in record["changes"]:
        lines.append(f"   changed {c['at']}: {c['assignment']} {c['item']} "
                     f"{_points(c['old_points'])} -> {_points(c['new_points'])}: {c['reason']}")
    for m in record["manual_marks"]:
        lines.append(f"   hand mark {m['assignment']} {m['item']}: {m['marks']} by "
                     f"{m['marker']} at {m['given_at']}")
    return lines


def format_statistics(stats, most_missed=5):
    """The class's per-item statistics as lines of text."""
    lines = []
    for assignment, rows in sorted(stats.items()):
        lines.append(f"== {assignment}: {max(r['students'] for r in rows)} students")
        width = max(len(r["item"]) for r in rows)
        lines.append(f"   {'item':<{width}}  {'mean':>11}  missed")
        for r in rows:
            lines.append(f"   {r['item']:<{width}}  {_points(r['mean']):>6}/"
                         f"{_points(r['max_points']):<4}  {r['missed']}/{r['students']}")
        worst = sorted((r for r in rows if r["missed"]),
                       key=lambda r: (-r["missed"] / r["students"], r["item"]))[:most_missed]
        if worst:
            lines.append("   most missed: " + ", ".join(
                f"{r['item']} ({100 * r['missed'] / r['students']:.0f}%)" for r in worst))
    return lines or ["no graded submissions in the gradebook"]


def main_gradebook(argv=None):
    """Entry point of ``python -m course gradebook``; returns the exit status."""
    import os

    from course.grading import db, gradebook

    parser = argparse.ArgumentParser(
        prog="python -m course gradebook",
        description="Export the gradebook database to an LMS CSV, show a student's "
                    "history, or the class's per-item statistics.")
    parser.add_argument("--db", required=True, metavar="FILE",
                        help="the database written by python -m course grade --db")
    parser.add_argument("--csv", metavar="OUT", help="write the LMS gradebook CSV")
    parser.add_argument("--layout", choices=LAYOUTS, default="canvas",
                        help="the CSV's columns (default canvas)")
    parser.add_argument("--student", metavar="NAME", action="append", default=[],
                        help="print this student's history (repeatable)")
    parser.add_argument("--stats", action="store_true",
                        help="print each item's mean and the items most students miss")
    parser.add_argument("--json", metavar="FILE",
                        help="write the current reports, histories and statistics as JSON")
    args = parser.parse_args(argv)
    if not os.path.isfile(args.db):
        print(f"python -m course gradebook: {args.db}: no such gradebook", file=sys.stderr)
        return 2
    try:
        connection = db.connect(args.db, create=False)
    except ValueError as exc:
        print(f"python -m course gradebook: {exc}", file=sys.stderr)
        return 2
    try:
        reports = db.current_reports(connection)
        histories = [db.history(connection, name) for name in args.student]
    finally:
        connection.close()
    stats = db.class_statistics(reports)
    try:
        if args.csv:
            gradebook.safe_write(args.csv, lms_csv(reports, args.layout), (".csv",))
            print(f"wrote {args.csv} ({len({r['student'] for r in reports})} students)")
        if args.json:
            gradebook.safe_write(args.json, json.dumps(
                {"reports": reports, "histories": histories, "statistics": stats},
                indent=1, ensure_ascii=False) + "\n", (".json",))
    except (gradebook.OutputRefused, OSError) as exc:
        print(f"python -m course gradebook: {exc}", file=sys.stderr)
        return 2
    for record in histories:
        print("\n".join(format_history(record)))
    if args.stats or not (args.csv or args.student or args.json):
        print("\n".join(format_statistics(stats)))
    return 0
