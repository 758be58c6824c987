"""Grade one student notebook: run it isolated, rebuild its answers apart, score them here.

The steps, and what each one does not trust:

1. **Read** the file as JSON and check it is an nbformat-4 notebook with a list of cells,
   no larger than ``--max-bytes``, with at most ``--max-cells`` cells, and whose JSON
   holds at most :data:`MAX_JSON_VALUES` values nested at most :data:`MAX_JSON_DEPTH`
   deep, measured on the bytes before any object is built (else status ``refused``).
   A file that is not a notebook gets status ``unreadable`` and a reason. Text with
   lone surrogates is made encodable here (:mod:`course.grading.safe_text`).
2. **Identify** the exercise notebook from the item ids it contains (nbgrader
   ``grade_id`` metadata and ``check("<id>", ...)`` calls), falling back to the file
   name. The list of items to score comes from the catalogue, not from the notebook, so
   a deleted cell costs its points instead of shrinking the total. No checksums: an
   edited or copied cell is graded by what its answers do.
3. **Run** every code cell, in file order, in the cell runner
   (:mod:`course.grading.runner`: IPython, a per-cell time limit, carrying on past
   errors) inside the sandbox and limits of :mod:`course.grading.jail`, with a copy of
   the notebook in a private folder. This only reports which cells failed.
4. **Collect** in a second fresh process (:mod:`course.grading.collector`) that the
   notebook never ran code in: each answer is rebuilt from the statements of the
   notebook's text that define it (:mod:`course.grading.definitions`) and run on inputs
   the grader chose, with the library tripwires and time limits. The values come back
   as plain data through a pipe the grader reads; :func:`checked_outcome` checks their
   types and sizes.
5. **Score** in this process with the freshly imported items: references are computed
   here from ``course`` and never exist in a student's process, so a notebook that
   redefines ``check``, patches the course or the standard library changes nothing but
   its own outputs. Every student-made string is stripped of control characters before
   it reaches a report or the terminal.
"""

import json
import os
import pathlib
import re
import tempfile
import time
from dataclasses import dataclass, field

from course.grading import bounded_json, safe_text, wire
from course.grading.faults import GraderFault
from course.grading.items import Result
from course.grading.jail import FrameReader, Isolation, Jailed, Limits
from course.grading.registry import all_items, items_for

__all__ = ["CELL_TIMEOUT", "GradingOptions", "MAX_BYTES", "MAX_CELLS", "NOTEBOOK_TIMEOUT",
           "NotebookReport", "checked_outcome", "clean_text", "grade_notebook",
           "read_notebook"]

#: Default seconds each cell may run.
CELL_TIMEOUT = 30
#: Default seconds the whole notebook may run (``--notebook-timeout``).
NOTEBOOK_TIMEOUT = 600
#: Default largest notebook, in cells and in bytes.
MAX_CELLS = 2000
MAX_BYTES = 50_000_000
#: Seconds past the cell limit before a cell that ignores its interrupt gets killed.
KILL_GRACE = 2.0
#: Seconds the grader spends comparing one answer with its reference.
JUDGE_TIMEOUT = 60
#: Bytes the cell runner and the collector may send back.
RUNNER_CHANNEL_LIMIT = 1 << 20
COLLECTOR_CHANNEL_LIMIT = 256 << 20
#: Largest outcome of one item from the collector: bytes, and values in its JSON.
MAX_OUTCOME_BYTES = 4 << 20
MAX_OUTCOME_VALUES = 2 * wire.MAX_ENCODED_SIZE
#: Most values in a notebook's JSON, and its deepest nesting.
MAX_JSON_VALUES = 1_000_000
MAX_JSON_DEPTH = 100

_CHECK_CALL = re.compile(r"check\(\s*[\"']([A-Za-z0-9_-]+)[\"']")


class Unreadable(Exception):
    """A file that is not a notebook the grader can run; the message says why."""


class Refused(Unreadable):
    """A notebook over the grader's bounds; the message names the bound."""


@dataclass
class NotebookReport:
    """The grade of one notebook."""

    path: str
    status: str  # graded | unreadable | unknown | refused | error
    message: str = ""
    assignment: str = None
    results: list = field(default_factory=list)
    cell_errors: list = field(default_factory=list)
    elapsed: float = 0.0
    isolation: str = ""

    @property
    def points(self):
        return sum(r.points for r in self.results)

    @property
    def max_points(self):
        return sum(r.max_points for r in self.results)

    def as_dict(self):
        return {"notebook": self.path, "status": self.status, "message": self.message,
                "assignment": self.assignment, "points": self.points,
                "max_points": self.max_points, "items": [r.as_dict() for r in self.results],
                "cell_errors": self.cell_errors, "elapsed": round(self.elapsed, 2),
                "isolation": self.isolation}

    @classmethod
    def from_dict(cls, data):
        results = [Result.from_dict(d) for d in data["items"]]
        return cls(data["notebook"], data["status"], data["message"], data["assignment"],
                   results, data["cell_errors"], data["elapsed"], data.get("isolation", ""))


# --------------------------------------------------------------------------- reading


def read_notebook(path):
    """Read a notebook for grading, or raise :class:`Unreadable` with a clear reason."""
    import nbformat

    path = pathlib.Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise Unreadable(f"cannot read the file: {exc.strerror or exc}") from None
    try:
        data = bounded_json.loads(raw, max_values=MAX_JSON_VALUES, max_depth=MAX_JSON_DEPTH,
                                  what="the notebook's JSON")
    except bounded_json.TooLarge as exc:
        raise Refused(f"{exc}; not graded") from None
    except UnicodeDecodeError:
        raise Unreadable("not a notebook: the file is not UTF-8 text") from None
    except json.JSONDecodeError as exc:
        raise Unreadable(f"not a notebook: invalid JSON at line {exc.lineno}, column "
                         f"{exc.colno} ({exc.msg})") from None
    if not isinstance(data, dict):
        raise Unreadable(f"not a notebook: the JSON is a {type(data).__name__}, "
                         "not an object")
    version = data.get("nbformat")
    if version not in (3, 4):
        raise Unreadable(f"unsupported nbformat {version!r}: the grader reads version 4 "
                         "notebooks (re-save it in Jupyter)")
    if version == 4:
        cells = data.get("cells")
        if not isinstance(cells, list):
            raise Unreadable("not a notebook: it has no list of cells")
        for index, cell in enumerate(cells):
            if not isinstance(cell, dict) or cell.get("cell_type") not in (
                    "code", "markdown", "raw") or not isinstance(cell.get("source", ""),
                                                                 (str, list)):
                raise Unreadable(f"not a notebook: cell {index} is malformed")
            cell.setdefault("metadata", {})
            cell.setdefault("source", "")
            cell["source"] = safe_text.safe_text(_source(cell))
            if cell["cell_type"] == "code":
                cell.setdefault("outputs", [])
                cell.setdefault("execution_count", None)
        data.setdefault("metadata", {})
        data.setdefault("nbformat_minor", 4)
        from nbformat.v4.rwbase import rejoin_lines

        return rejoin_lines(nbformat.from_dict(data))
    try:
        return nbformat.reads(raw.decode("utf-8"), as_version=4)
    except Exception as exc:
        raise Unreadable(f"not a readable nbformat 3 notebook: {exc}") from None


def _source(cell):
    source = cell.get("source", "")
    return "".join(source) if isinstance(source, list) else source


def detect_assignment(nb, path):
    """Return the exercise notebook's name, from the item ids found in it or its file name."""
    known = {item.id: item.notebook for item in all_items()}
    votes = {}
    for cell in nb.cells:
        ids = set(_CHECK_CALL.findall(_source(cell)))
        meta = cell.get("metadata", {}).get("nbgrader")
        if isinstance(meta, dict) and isinstance(meta.get("grade_id"), str):
            ids.add(meta["grade_id"])
        for item_id in ids:
            if item_id in known:
                votes[known[item_id]] = votes.get(known[item_id], 0) + 1
    if votes:
        return max(sorted(votes), key=votes.get)
    stem = pathlib.Path(path).stem.lower()
    names = sorted({item.notebook for item in all_items()}, key=len, reverse=True)
    for name in names:
        if stem == name or stem.startswith(name) or stem.endswith(name):
            return name
    return None


# --------------------------------------------------------------------------- running


def clean_text(text, limit=300):
    """A student-made string made safe to print: no control characters, one line, short."""
    return safe_text.clean_text(safe_text.safe_text(text), limit)


@dataclass(frozen=True)
class GradingOptions:
    """What bounds the grading of one notebook (the CLI's flags)."""

    timeout: float = CELL_TIMEOUT
    notebook_timeout: float = NOTEBOOK_TIMEOUT
    limits: Limits = Limits()
    isolation: Isolation = None
    max_cells: int = MAX_CELLS
    max_bytes: int = MAX_BYTES


def _code_cells(nb):
    return [[index, _source(cell)] for index, cell in enumerate(nb.cells)
            if cell.cell_type == "code"]


def _private_dir(prefix):
    return tempfile.mkdtemp(prefix=prefix)


def _run_cells(nb, path, options, workdir):
    """Run the notebook in the cell runner; return (cell errors, note)."""
    import shutil

    shutil.copyfile(path, os.path.join(workdir, "notebook.ipynb"))
    job = Jailed(["-m", "course.grading.runner"], options.isolation, options.limits,
                 workdir)
    payload = json.dumps({"cells": _code_cells(nb), "timeout": options.timeout}).encode()
    errors, note = [], ""
    started = time.monotonic()
    deadline = started + options.notebook_timeout
    try:
        job.start(payload)
        reader = FrameReader(job.proc.stdout.fileno(), RUNNER_CHANNEL_LIMIT, 1 << 16)
        current, current_started, done, heard = None, None, False, False
        while not done and not reader.eof:
            now = time.monotonic()
            if now >= deadline:
                note = (f"the notebook went over --notebook-timeout {options.notebook_timeout:g} s"
                        + (f" in cell {current}" if current is not None else "")
                        + "; the rest was not run")
                break
            if current is not None and now - current_started > options.timeout + KILL_GRACE:
                note = (f"cell {current} ignored the interrupt after {options.timeout:g} s; "
                        "the notebook was stopped")
                break
            reader.fill(min(deadline, now + 0.5))
            for message in reader.messages():
                heard = True
                if not isinstance(message, dict):
                    continue
                if message.get("done") is True:
                    done = True
                elif isinstance(message.get("start"), int):
                    current, current_started = message["start"], time.monotonic()
                elif isinstance(message.get("end"), int):
                    if message.get("timeout") is True:
                        errors.append(f"cell {message['end']}: stopped after the time limit")
                    elif isinstance(message.get("error"), str) and len(errors) < 200:
                        errors.append(f"cell {message['end']}: "
                                      f"{clean_text(message['error'], 160)}")
                    current = None
        if not done and not note and not heard and not reader.overflow:
            job.wait(2)  # nothing was heard before the first cell: not the student's code
            raise GraderFault.from_process("the cell runner", job, clean_text)
        if not done and not note:
            where = f" in cell {current}" if current is not None else ""
            note = ("the notebook's output channel overflowed" if reader.overflow
                    else f"the notebook's process ended{where}")
            job.wait(2)
            if not reader.overflow and job.proc.returncode not in (0, None):
                note += f" (exit status {job.proc.returncode})"
            elif job.proc.returncode == 0 and not errors and current is None:
                note += ": " + clean_text(job.stderr_text()[-300:], 300)
    finally:
        job.kill()
    return errors, note


def _collect(nb, items, options, workdir):
    """Rebuild and run each automatic answer in the collector; return {item_id: outcome}."""
    requests = {item.id: dict(item.request(), name=item.name) for item in items if item.auto}
    if not requests:
        return {}, ""
    job = Jailed(["-m", "course.grading.collector"], options.isolation, options.limits,
                 workdir)
    payload = json.dumps({"cells": _code_cells(nb), "requests": requests,
                          "timeout": options.timeout}).encode()
    budget = 30 + sum(2 * options.timeout + r["time_limit"] + 5 for r in requests.values())
    deadline = time.monotonic() + budget
    outcomes, note = {}, ""
    try:
        job.start(payload)
        reader = FrameReader(job.proc.stdout.fileno(), COLLECTOR_CHANNEL_LIMIT,
                             MAX_OUTCOME_BYTES, max_values=MAX_OUTCOME_VALUES)
        order = list(requests)
        done = heard = False
        while not done and not reader.eof and time.monotonic() < deadline:
            reader.fill(deadline)
            for message in reader.messages():
                heard = True
                if isinstance(message, FrameReader.Refused):
                    # The collector sends the items in request order: the refused frame
                    # is the next item's. Its size is the student's doing.
                    pending = [i for i in order if i not in outcomes]
                    if pending:
                        outcomes[pending[0]] = {"status": "ran", "entries": [{
                            "error": "ResultTooLarge",
                            "message": "the grader refused the result as too large: "
                                       f"{message.reason}"}],
                            "library": []}
                elif isinstance(message, dict) and message.get("done") is True:
                    done = True
                elif isinstance(message, dict) and message.get("item") in requests and \
                        message["item"] not in outcomes:
                    outcomes[message["item"]] = message.get("outcome")
        if not done:
            if reader.overflow:
                note = "the answers' results were too large to read"
            elif time.monotonic() >= deadline:
                note = f"collecting the answers went over {budget:g} s"
            elif not heard:  # it ended before it was ready: no student code had run
                job.wait(2)
                raise GraderFault.from_process("the answer collector", job, clean_text)
            else:
                job.wait(2)
                note = ("the process that collected the answers ended early: "
                        + clean_text(job.stderr_text()[-300:], 300))
    finally:
        job.kill()
    return outcomes, note


_ENTRY_KEYS = {"value", "error", "not_implemented", "library"}


def checked_outcome(raw, item):
    """Rebuild an outcome from the collector with only well-typed, bounded fields.

    Anything else becomes a ``harness_error``: the outcome came out of a process that
    ran student code, so its shape is checked here before any judge sees it.
    """
    bad = {"status": "harness_error", "message": "the answer's result was malformed"}
    if not isinstance(raw, dict):
        return bad
    status = raw.get("status")
    if status in ("missing", "empty"):
        return {"status": status}
    if status == "harness_error":
        return {"status": status, "message": clean_text(raw.get("message", ""), 200)}
    if status == "not_callable":
        return {"status": status, "type": clean_text(raw.get("type", "?"), 60),
                "repr": clean_text(raw.get("repr", ""), 80)}
    if status != "ran":
        return bad
    entries = raw.get("entries")
    allowed = len(getattr(item, "cases", [None])) if item.kind == "function" else 1
    if not isinstance(entries, list) or len(entries) > allowed:
        return bad
    clean_entries = []
    for entry in entries:
        if not isinstance(entry, dict) or len(entry.keys() & _ENTRY_KEYS) != 1 or \
                not entry.keys() <= _ENTRY_KEYS | {"message"}:
            return bad
        if "value" in entry:
            try:
                wire.validate(entry["value"])
            except wire.WireError as exc:
                clean_entries.append({"error": "ResultRefused",
                                      "message": clean_text(f"the grader refused the value "
                                                            f"your answer returned: {exc}",
                                                            300)})
            else:
                clean_entries.append({"value": entry["value"]})
        elif "not_implemented" in entry:
            clean_entries.append({"not_implemented": True})
        elif "library" in entry:
            if entry["library"] not in item.forbidden:
                return bad
            clean_entries.append({"library": entry["library"]})
        else:
            if not isinstance(entry["error"], str):
                return bad
            clean_entries.append({"error": clean_text(entry["error"], 80),
                                  "message": clean_text(entry.get("message", ""), 300)})
    library = raw.get("library", [])
    if not isinstance(library, list) or not all(x in item.forbidden for x in library):
        return bad
    return {"status": "ran", "entries": clean_entries,
            "timed_out": raw.get("timed_out") is True, "crashed": raw.get("crashed") is True,
            "library": list(library), "time_limit": item.time_limit,
            "elapsed": raw.get("elapsed") if isinstance(raw.get("elapsed"), (int, float))
            else 0.0}


def _judge(item, outcome):
    """``item.judge`` under a wall clock (a huge SymPy answer must not stall the class)."""
    import signal
    import threading

    use_alarm = hasattr(signal, "setitimer") and \
        threading.current_thread() is threading.main_thread()
    if use_alarm:
        def on_alarm(signum, frame):
            raise TimeoutError("judging took too long")

        previous = signal.signal(signal.SIGALRM, on_alarm)
        signal.setitimer(signal.ITIMER_REAL, JUDGE_TIMEOUT)
    try:
        return item.judge(outcome)
    except TimeoutError:
        return item.result("error", f"your answer took over {JUDGE_TIMEOUT} s to compare "
                                    "with the reference")
    except Exception as exc:  # a malformed outcome scores 0, it does not crash
        return item.result("error", f"could not judge the answer: {type(exc).__name__}")
    finally:
        if use_alarm:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)

def _manual_text(nb, item_id):
    for cell in nb.cells:
        meta = cell.get("metadata", {}).get("nbgrader")
        if isinstance(meta, dict) and meta.get("grade_id") == item_id and \
                cell.cell_type == "markdown":
            return _source(cell)
    return None


def grade_notebook(path, *, timeout=CELL_TIMEOUT, manual=None, assignment=None,
                   options=None):
    """Grade one notebook and return its :class:`NotebookReport`; never raises.

    Parameters
    ----------
    path : str or pathlib.Path
    timeout : int
        Seconds each cell may run (ignored when ``options`` is given).
    manual : dict, optional
        Instructor scores for the written answers: ``{item_id: points}`` or
        ``{item_id: {"points": p, "feedback": "..."}}``.
    assignment : str, optional
        The exercise notebook's name, when the file does not reveal it.
    options : GradingOptions, optional
        Time, memory and size limits and the isolation (default: the defaults, with
        ``--sandbox auto``).
    """
    started = time.monotonic()
    if options is None:
        from course.grading.jail import choose_isolation

        limits = Limits()
        options = GradingOptions(timeout=timeout, limits=limits,
                                 isolation=choose_isolation("auto", limits))
    report = NotebookReport(safe_text.safe_text(str(path)), "error",
                            isolation=options.isolation.note)
    try:
        _grade(report, pathlib.Path(path), options, manual or {}, assignment)
    except GraderFault as exc:  # the grader's own machinery: never a mark
        report.status, report.message, report.results = "fault", str(exc), []
    except Exception as exc:  # the run must go on with the next notebook
        report.status = "error"
        report.message = clean_text(f"the grader failed on this notebook: "
                                    f"{type(exc).__name__}: {exc}", 400)
    report.elapsed = time.monotonic() - started
    return report


def _grade(report, path, options, manual, assignment):
    try:
        size = path.stat().st_size
    except OSError as exc:
        report.status, report.message = "unreadable", \
            f"cannot read the file: {exc.strerror or exc}"
        return
    if size > options.max_bytes:
        report.status = "refused"
        report.message = (f"the file has {size:,} bytes, over --max-bytes "
                          f"{options.max_bytes:,}; not graded")
        return
    try:
        nb = read_notebook(path)
    except Refused as exc:
        report.status, report.message = "refused", str(exc)
        return
    except Unreadable as exc:
        report.status, report.message = "unreadable", clean_text(exc, 400)
        return
    if len(nb.cells) > options.max_cells:
        report.status = "refused"
        report.message = (f"the notebook has {len(nb.cells):,} cells, over --max-cells "
                          f"{options.max_cells:,}; not graded")
        return
    name = assignment or detect_assignment(nb, path)
    items = items_for(name) if name else []
    if not items:
        report.status = "unknown"
        report.message = ("cannot tell which exercise notebook this is (no known item ids, "
                          "file name not recognised); pass --assignment")
        return
    report.assignment = name
    import shutil

    run_dir = _private_dir("course-grade-run-")
    collect_dir = _private_dir("course-grade-answers-")
    try:
        report.cell_errors, run_note = _run_cells(nb, path, options, run_dir)
        outcomes, collect_note = _collect(nb, items, options, collect_dir)
    finally:
        shutil.rmtree(run_dir, ignore_errors=True)
        shutil.rmtree(collect_dir, ignore_errors=True)
    for item in items:
        if not item.auto:
            report.results.append(item.judge_text(_manual_text(nb, item.id),
                                                  manual.get(item.id)))
            continue
        if item.id in outcomes:
            outcome = checked_outcome(outcomes[item.id], item)
        else:
            outcome = {"status": "harness_error",
                       "message": collect_note or "no outcome was recorded"}
        result = _judge(item, outcome)
        result.message = clean_text(result.message, 400)
        report.results.append(result)
    report.status = "graded"
    report.message = "; ".join(n for n in (run_note, collect_note) if n)
