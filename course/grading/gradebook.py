"""The grader's files: reports that cannot be hijacked, a CSV gradebook, feedback pages.

Writing (:func:`safe_write`)
    Every file is written to a temporary file made with ``mkstemp`` in the target
    folder and moved into place with ``os.replace``, after every student process is
    gone. The target is checked with ``os.lstat``: a symbolic link there, a notebook
    (``.ipynb``), a Python file (``.py``), an existing file of another kind than the
    report, anything but a plain file, or a file inside the ``course`` package is
    refused. ``os.replace`` replaces a link planted at the path instead of following it.

Gradebook (:func:`gradebook_csv`)
    One row per notebook, columns ``Student, ID, SIS User ID, SIS Login ID, Section``
    (Canvas's leading columns) and then one column per item, ``<assignment>: <item id>``,
    and ``<assignment>: total``. The student is the notebook's file name without
    ``.ipynb``, or its folder's name when the file is named after the exercise (as in
    nbgrader's ``submitted/<student>/<assignment>/`` layout). Canvas matches rows on
    ``SIS Login ID`` and makes each new column an assignment; Moodle's "Import grades
    from CSV" maps ``SIS Login ID`` to *username* (or another identifier) and each
    column to a grade item. A notebook that was not graded has empty cells. Every text
    field is quoted (a spreadsheet whose list separator is ``;`` or a tab splits only
    outside quotes), control characters are shown as escapes, and text a spreadsheet
    would run as a formula is neutralised with a leading ``'`` (OWASP's advice): at the
    start of the field and after every ``,`` or ``;`` in it, ``=``, ``+``, ``-``, ``@``,
    a tab or a carriage return, after any spaces.

Feedback pages (:func:`feedback_page`)
    One HTML page per student: each item, its points and the feedback line, the total,
    the cells that failed and whether the notebook ran isolated. Everything is escaped
    (HTML, and control and bidirectional characters shown as ``\\x1b``, ``\\u202e``);
    nothing comes from ``solutions/``: the lines are the ones ``check`` shows.
"""

import csv
import html
import io
import os
import re
import stat
import tempfile

from course.grading.safe_text import printable

__all__ = ["OutputRefused", "check_target", "feedback_page", "gradebook_csv",
           "page_names", "safe_write", "student_id"]

_NEVER = (".ipynb", ".py", ".pyc", ".pyw", ".pth", ".so")


class OutputRefused(ValueError):
    """The grader will not write a report at this path; the message says why."""


def _course_dir():
    import course

    return os.path.realpath(os.path.dirname(course.__file__))


def check_target(path, suffixes, protected=()):
    """Return the absolute path to write, or raise :class:`OutputRefused`.

    Parameters
    ----------
    path : str
        The file the instructor chose.
    suffixes : tuple of str
        The report's own suffixes (``(".json",)``): an existing file with another one
        is refused.
    protected : sequence of str
        Files never to overwrite (the notebooks being graded).
    """
    path = os.path.abspath(path)
    folder, name = os.path.split(path)
    if not name or name in (".", ".."):
        raise OutputRefused(f"{path}: not a file name")
    if name.lower().endswith(_NEVER):
        raise OutputRefused(f"{path}: refusing to write a report over a notebook or a "
                            "Python file")
    if not os.path.isdir(folder):
        raise OutputRefused(f"{path}: the folder {folder} does not exist")
    real_folder = os.path.realpath(folder)
    course_dir = _course_dir()
    if real_folder == course_dir or real_folder.startswith(course_dir + os.sep):
        raise OutputRefused(f"{path}: refusing to write inside the course package")
    try:
        info = os.lstat(path)
    except FileNotFoundError:
        return path
    if stat.S_ISLNK(info.st_mode):
        raise OutputRefused(f"{path}: is a symbolic link; refusing to follow it")
    if not stat.S_ISREG(info.st_mode):
        raise OutputRefused(f"{path}: exists and is not a plain file")
    if not name.lower().endswith(tuple(suffixes)):
        raise OutputRefused(f"{path}: exists and is not a {'/'.join(suffixes)} report; "
                            "refusing to overwrite it")
    for other in protected:
        try:
            if os.path.samefile(other, path):
                raise OutputRefused(f"{path}: is one of the graded notebooks")
        except OSError:
            pass
    return path


def safe_write(path, text, suffixes, protected=()):
    """Write ``text`` to ``path`` atomically, after :func:`check_target`; return the path."""
    path = check_target(path, suffixes, protected)
    folder, name = os.path.split(path)
    fd, temporary = tempfile.mkstemp(dir=folder, prefix=f".{name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, 0o644)
        check_target(path, suffixes, protected)  # again: nothing may have changed since
        os.replace(temporary, path)
    except BaseException:
        try:
            os.unlink(temporary)
        except OSError:
            pass
        raise
    return path


def student_id(report):
    """The student a notebook belongs to: its file stem, or its folder for ``<exercise>.ipynb``."""
    path = os.path.abspath(report["notebook"])
    stem = os.path.splitext(os.path.basename(path))[0]
    assignment = (report.get("assignment") or "").lower()
    if assignment and (stem.lower() == assignment or
                       re.fullmatch(r"\d+-" + re.escape(assignment), stem.lower())):
        folder = os.path.dirname(path)
        if os.path.basename(folder).lower() == assignment:  # submitted/<student>/<exercise>/
            folder = os.path.dirname(folder)
        return os.path.basename(folder) or stem
    return stem


# A formula's first character at the start of a field or after a separator, with the
# spaces a spreadsheet skips before it.
_FORMULA = re.compile(r"(^|[,;])(\s*)(?=[=+\-@\t\r])")


def _cell(text):
    """A text field that no spreadsheet runs as a formula, in any list separator."""
    return _FORMULA.sub(r"\1\2'", printable(text))


def _number(value):
    value = float(value)
    return str(int(value)) if value.is_integer() else f"{value:.2f}".rstrip("0")


class _Number(str):
    """A number already written as text: the CSV writer leaves it unquoted."""


def _csv_number(value):
    return _Number(_number(value))


def gradebook_csv(reports, catalogue):
    """The gradebook as CSV text; ``catalogue`` maps an assignment to its items in order."""
    columns = []
    for report in reports:
        assignment = report.get("assignment")
        if report["status"] == "graded" and assignment and \
                not any(a == assignment for a, _ in columns):
            columns.append((assignment, [item.id for item in catalogue(assignment)]))
    header = ["Student", "ID", "SIS User ID", "SIS Login ID", "Section"]
    for assignment, ids in columns:
        header += [f"{assignment}: {item_id}" for item_id in ids] + [f"{assignment}: total"]
    out = io.StringIO()
    csv.writer(out, lineterminator="\r\n", quoting=csv.QUOTE_ALL).writerow(
        [_cell(h) for h in header])
    for report in reports:
        student = _cell(student_id(report))
        row = [student, "", "", student, ""]
        points = {i["item"]: i["points"] for i in report.get("items", [])}
        for assignment, ids in columns:
            graded = report["status"] == "graded" and report.get("assignment") == assignment
            row += [_csv_number(points[i]) if graded and i in points else "" for i in ids]
            row.append(_csv_number(report["points"]) if graded else "")
        out.write(",".join(_csv_field(value) for value in row) + "\r\n")
    return out.getvalue()


def _csv_field(value):
    """One field as the CSV writer writes it: a number bare, every text quoted."""
    field = io.StringIO()
    writer = csv.writer(field, lineterminator="", quoting=csv.QUOTE_MINIMAL
                        if isinstance(value, _Number) else csv.QUOTE_ALL)
    writer.writerow([value])
    return field.getvalue()


def page_names(reports):
    """One safe, distinct ``<student>.html`` name per report."""
    names, used = [], set()
    for report in reports:
        base = re.sub(r"[^A-Za-z0-9._-]", "_", student_id(report)).strip(".") or "student"
        name, n = f"{base}.html", 2
        while name.lower() in used:
            name, n = f"{base}-{n}.html", n + 1
        used.add(name.lower())
        names.append(name)
    return names


def feedback_page(report):
    """The HTML feedback page for one notebook's report (a dict from ``as_dict``)."""
    def e(text):
        return html.escape(printable(text))

    title = f"Feedback: {student_id(report)}"
    rows = []
    for item in report.get("items", []):
        rows.append(f"<tr class=\"{e(item['status'])}\"><td>{e(item['item'])}</td>"
                    f"<td>{_number(item['points'])}/{_number(item['max_points'])}</td>"
                    f"<td>{e('ok' if item['status'] == 'passed' else item['feedback'])}</td>"
                    "</tr>")
    parts = ["<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">",
             f"<title>{e(title)}</title>",
             "<style>body{font-family:sans-serif;max-width:60em;margin:2em auto}"
             "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:.3em .6em}"
             "tr.passed td:nth-child(2){color:#060}tr.failed td:nth-child(2){color:#a00}"
             "</style></head><body>",
             f"<h1>{e(title)}</h1>",
             f"<p>Notebook: <code>{e(os.path.basename(report['notebook']))}</code>"
             + (f", exercise notebook <code>{e(report['assignment'])}</code>"
                if report.get("assignment") else "") + "</p>"]
    if report["status"] != "graded":
        parts.append(f"<p><strong>Not graded</strong> ({e(report['status'])}): "
                     f"{e(report['message'])}</p>")
    else:
        parts += ["<table><thead><tr><th>item</th><th>points</th><th>feedback</th></tr>"
                  "</thead><tbody>", *rows, "</tbody>",
                  f"<tfoot><tr><th>total</th><th>{_number(report['points'])}/"
                  f"{_number(report['max_points'])}</th><th></th></tr></tfoot></table>"]
        if report.get("message"):
            parts.append(f"<p>Note: {e(report['message'])}</p>")
        if report.get("cell_errors"):
            parts.append("<h2>Cells that failed</h2><ul>")
            parts += [f"<li>{e(error)}</li>" for error in report["cell_errors"][:50]]
            parts.append("</ul>")
    if report.get("isolation"):
        parts.append(f"<p><small>{e(report['isolation'])}</small></p>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"
