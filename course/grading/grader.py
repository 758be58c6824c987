"""Grade one student notebook: run it isolated, rebuild its answers apart, score them here.

The steps, and what each one does not trust:

1. **Read** the file as JSON and check it is an nbformat-4 notebook with a list of cells,
   no larger than ``--max-bytes``, with at most ``--max-cells`` cells, and whose JSON
   holds at most :data:`MAX_JSON_VALUES` values nested at most :data:`MAX_JSON_DEPTH`
   deep, measured on the bytes before any object is built (else status ``refused``).
   A file that is not a notebook gets status ``unreadable`` and a reason. Text with
   lone surrogates is made encodable here (:mod:`course.grading.safe_text`).
2. **Identify** the exercise notebook from ``--assignment``, else the file's name,
   else its folder's (nbgrader's ``submitted/<student>/<exercise>/``); never from the
   notebook's text, which the student writes. The list of items to score comes from the
   catalogue, not from the notebook, so a deleted cell costs its points instead of
   shrinking the total. No checksums: an edited or copied cell is graded by what its
   answers do.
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
   it reaches a report or the terminal. The references are computed here; the student's
   values are decoded and compared in a forked child (:func:`_judge_all`).

``--notebook-timeout`` bounds the three steps together: the cell run ends by
:data:`RUN_SHARE` of it, the collector by :data:`COLLECT_SHARE`, the judging by the
whole. With ``--seed`` (or a key file's seed) the function items' drawn inputs are the
instructor's secret; with ``--keys`` the choice and value items are judged against the
instructor's file (:mod:`course.grading.keys`); every report says which are in force.
"""

import json
import os
import pathlib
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
#: Times a notebook is graded again, from scratch, when the grader's own machinery failed
#: on it (a runner or collector that did not start): a fault that persists stops the run.
FAULT_RETRIES = 1
#: Bytes the cell runner and the collector may send back.
RUNNER_CHANNEL_LIMIT = 1 << 20
COLLECTOR_CHANNEL_LIMIT = 256 << 20
#: Largest outcome of one item from the collector: bytes, and values in its JSON.
MAX_OUTCOME_BYTES = 4 << 20
MAX_OUTCOME_VALUES = 2 * wire.MAX_ENCODED_SIZE
#: Most values in a notebook's JSON, and its deepest nesting.
MAX_JSON_VALUES = 1_000_000
MAX_JSON_DEPTH = 100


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
    keys: str = ""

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
                "isolation": self.isolation, "keys": self.keys}

    @classmethod
    def from_dict(cls, data):
        results = [Result.from_dict(d) for d in data["items"]]
        return cls(data["notebook"], data["status"], data["message"], data["assignment"],
                   results, data["cell_errors"], data["elapsed"], data.get("isolation", ""),
                   data.get("keys", ""))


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
    """Return the exercise notebook's name from the file's path, or None.

    The file's name decides (``03-hermite.ipynb``, ``alice-03-hermite.ipynb``), else the
    name of a folder it sits in (nbgrader's ``submitted/<student>/<exercise>/``). The
    notebook's text never does: item ids written in it (``check("...")`` calls, nbgrader
    metadata) are the student's to edit, and would let a notebook be graded, and land in
    the gradebook, as another assignment. ``nb`` is accepted and ignored.
    """
    names = sorted({item.notebook for item in all_items()
                    if item.notebook_kind == "exercise"}, key=lambda n: (-len(n), n))
    path = pathlib.Path(path)
    stem = path.stem.lower()
    folders = [folder.name.lower() for folder in list(path.parents)[:3]]
    for matches in (lambda n: stem == n, lambda n: n in folders, stem.startswith,
                    stem.endswith):  # the exact name first, then nbgrader's folder
        for name in names:
            if matches(name):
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
    #: The instructor's secret seed for the function items' drawn inputs (None: public).
    seed: int = None
    #: The instructor's answer keys (:class:`course.grading.keys.Keys`), or None.
    keys: object = None

    @property
    def keys_note(self):
        if self.keys is not None:
            return f"instructor file {self.keys.path}"
        return "public (in the course package: students can read them)"

    @property
    def inputs_note(self):
        return ("secret (the instructor's seed)" if self.seed is not None else
                "public (seeded from each item id)")


def _code_cells(nb):
    return [[index, _source(cell)] for index, cell in enumerate(nb.cells)
            if cell.cell_type == "code"]


def _private_dir(prefix):
    return tempfile.mkdtemp(prefix=prefix)


#: Seconds a notebook's runner may take to start (IPython) before its first cell.
RUNNER_STARTUP = 30.0
#: Fractions of ``--notebook-timeout`` by which the cell run and the collector must end;
#: judging gets the rest, so that the three together never outlast the notebook's time.
RUN_SHARE, COLLECT_SHARE = 0.45, 0.85


def _run_cells(nb, path, options, workdir, deadline=None):
    """Run the notebook in the cell runner; return (cell errors, note).

    The runner's channel is written by a process that also runs the student's code, so
    its frames are believed only as far as the protocol allows: cells start in file
    order, each once, an end only closes the cell that started, and the clock runs
    between frames as well as within a cell. A forger can at most make the run look
    like an honest one whose every cell uses its whole time limit.
    """
    import shutil

    shutil.copyfile(path, os.path.join(workdir, "notebook.ipynb"))
    job = Jailed(["-m", "course.grading.runner"], options.isolation, options.limits,
                 workdir)
    cells = _code_cells(nb)
    payload = json.dumps({"cells": cells, "timeout": options.timeout}).encode()
    order = [index for index, _ in cells]
    errors, note = [], ""
    started = time.monotonic()
    if deadline is None:
        deadline = started + options.notebook_timeout
    step = options.timeout + KILL_GRACE
    deadline = min(deadline, started + RUNNER_STARTUP + len(order) * step)
    try:
        job.start(payload)
        reader = FrameReader(job.proc.stdout.fileno(), RUNNER_CHANNEL_LIMIT, 1 << 16)
        position, current, done, heard = 0, None, False, False
        last = started + RUNNER_STARTUP - step  # the first cell may wait for IPython
        while not done and not reader.eof:
            now = time.monotonic()
            if now >= deadline:
                note = (f"the notebook's cells went over {deadline - started:.0f} s (their "
                        f"share of --notebook-timeout {options.notebook_timeout:g} s)"
                        + (f" in cell {current}" if current is not None else "")
                        + "; the rest was not run")
                break
            if now - last > step:
                note = ((f"cell {current} ignored the interrupt after {options.timeout:g} s"
                         if current is not None else
                         f"the notebook stopped reporting for {step:g} s")
                        + "; the notebook was stopped")
                break
            if job.over_disk():
                note = (f"the notebook wrote over {options.limits.disk:,} bytes into its "
                        "folder; it was stopped")
                break
            reader.fill(min(deadline, now + 0.5))
            for message in reader.messages():
                heard = True
                if not isinstance(message, dict):
                    continue
                if message.get("done") is True and current is None:
                    done = True
                elif current is None and position < len(order) and \
                        message.get("start") == order[position]:
                    current, last = order[position], time.monotonic()
                    position += 1
                elif current is not None and message.get("end") == current:
                    if message.get("timeout") is True:
                        errors.append(f"cell {current}: stopped after the time limit")
                    elif isinstance(message.get("error"), str) and len(errors) < 200:
                        errors.append(f"cell {current}: "
                                      f"{clean_text(message['error'], 160)}")
                    current, last = None, time.monotonic()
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


def _collect(nb, items, options, workdir, deadline=None, hidden=()):
    """Rebuild and run each automatic answer in the collector; return {item_id: outcome}.

    ``deadline`` (monotonic seconds) bounds the whole collection: the items' own budgets
    are cut to it, so the collector never outlives ``--notebook-timeout``. ``hidden``
    names files and folders the answers must not read (see
    :func:`course.grading.tripwires.hide_files`).
    """
    requests = {item.id: dict(item.request(), name=item.name) for item in items if item.auto}
    if not requests:
        return {}, ""
    job = Jailed(["-m", "course.grading.collector"], options.isolation, options.limits,
                 workdir)
    payload = json.dumps({"cells": _code_cells(nb), "requests": requests,
                          "timeout": options.timeout, "hidden": list(hidden)}).encode()
    budget = 30 + sum(2 * options.timeout + r["time_limit"] + 5 for r in requests.values())
    started = time.monotonic()
    stop = started + budget if deadline is None else min(started + budget, deadline)
    outcomes, note = {}, ""
    try:
        job.start(payload)
        reader = FrameReader(job.proc.stdout.fileno(), COLLECTOR_CHANNEL_LIMIT,
                             MAX_OUTCOME_BYTES, max_values=MAX_OUTCOME_VALUES)
        order = list(requests)
        done = heard = over_disk = False
        while not done and not reader.eof and time.monotonic() < stop:
            if job.over_disk():
                over_disk = True
                break
            reader.fill(stop)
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
            if over_disk:
                note = (f"the answers wrote over {options.limits.disk:,} bytes; "
                        "collecting them was stopped")
            elif reader.overflow:
                note = "the answers' results were too large to read"
            elif time.monotonic() >= stop:
                note = (f"collecting the answers went over {budget:g} s"
                        if deadline is None or started + budget <= deadline else
                        "collecting the answers went over the notebook's time "
                        f"(--notebook-timeout {options.notebook_timeout:g} s)")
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

#: Bytes of address space the judging child may add to the grader's own.
JUDGE_MEMORY = 2 << 30


def _judge_all(pairs, deadline):
    """Judge ``[(item, outcome), ...]``; return one :class:`Result` per pair.

    The references are computed here first (the instructor's code, cached on the
    items); then the student's values are decoded and compared in a forked child with a
    deadline and a memory cap, so that an answer whose comparison never ends (a SymPy
    ``Pow(10, 10**9)``, evaluated in C where no signal reaches it) costs the notebook
    its remaining time, not the class's. Without ``fork`` (Windows) the judging runs
    here under :func:`_judge`'s clock.
    """
    for item, _ in pairs:
        try:
            item.expected  # noqa: B018 -- computed once, before the fork
        except Exception:
            pass
    if not pairs or not hasattr(os, "fork"):
        return [_judge(item, outcome) for item, outcome in pairs]
    from course.grading.jail import write_frame

    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: judge, send each result, never return
        try:
            os.close(read_fd)
            _cap_memory(JUDGE_MEMORY)
            for index, (item, outcome) in enumerate(pairs):
                write_frame(write_fd, {"index": index,
                                       "result": _judge(item, outcome).as_dict()})
        finally:
            os._exit(0)
    os.close(write_fd)
    results = [None] * len(pairs)
    reader = FrameReader(read_fd, COLLECTOR_CHANNEL_LIMIT, COLLECTOR_CHANNEL_LIMIT)
    try:
        while not reader.eof and time.monotonic() < deadline and None in results:
            reader.fill(deadline)
            for message in reader.messages():
                index = message.get("index") if isinstance(message, dict) else None
                if isinstance(index, int) and 0 <= index < len(results):
                    results[index] = Result.from_dict(message["result"])
    finally:
        import signal

        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass
        os.waitpid(pid, 0)
        os.close(read_fd)
    for index, (item, _) in enumerate(pairs):
        if results[index] is None:
            results[index] = item.result(
                "error", "comparing your answer with the reference did not finish "
                         "within the notebook's time (--notebook-timeout)")
    return results


def _cap_memory(extra):
    try:
        import resource

        with open("/proc/self/status", encoding="ascii") as stream:
            size = next(int(line.split()[1]) * 1024 for line in stream
                        if line.startswith("VmSize:"))
        resource.setrlimit(resource.RLIMIT_AS, (size + extra, size + extra))
    except (ImportError, OSError, ValueError, StopIteration):
        pass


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
    for attempt in range(1 + FAULT_RETRIES):
        report = NotebookReport(safe_text.safe_text(str(path)), "error",
                                isolation=options.isolation.note)
        try:
            _grade(report, pathlib.Path(path), options, manual or {}, assignment)
        except GraderFault as exc:  # the grader's own machinery: never a mark
            report.status, report.message, report.results = "fault", str(exc), []
            if attempt < FAULT_RETRIES:
                continue  # a process that failed to start on a busy machine: once more
        except Exception as exc:  # the run must go on with the next notebook
            report.status = "error"
            report.message = clean_text(f"the grader failed on this notebook: "
                                        f"{type(exc).__name__}: {exc}", 400)
        break
    report.elapsed = time.monotonic() - started
    return report


def _grade(report, path, options, manual, assignment):
    started = time.monotonic()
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
        report.message = ("cannot tell which exercise notebook this is (neither the file's "
                          "name nor its folder's names one); pass --assignment")
        return
    report.assignment = name
    items = [_prepared(item, options) for item in items]
    report.keys = options.keys_note
    import shutil

    run_dir = _private_dir("course-grade-run-")
    collect_dir = _private_dir("course-grade-answers-")
    deadline = started + options.notebook_timeout
    try:
        report.cell_errors, run_note = _run_cells(
            nb, path, options, run_dir, started + RUN_SHARE * options.notebook_timeout)
        outcomes, collect_note = _collect(
            nb, items, options, collect_dir,
            started + COLLECT_SHARE * options.notebook_timeout, _hidden(options))
    finally:
        shutil.rmtree(run_dir, ignore_errors=True)
        shutil.rmtree(collect_dir, ignore_errors=True)
    pairs = []
    for item in items:
        if not item.auto:
            continue
        if item.id in outcomes:
            outcome = checked_outcome(outcomes[item.id], item)
        else:
            outcome = {"status": "harness_error",
                       "message": collect_note or "no outcome was recorded"}
        pairs.append((item, outcome))
    judged = iter(_judge_all(pairs, deadline))
    for item in items:
        if not item.auto:
            report.results.append(item.judge_text(_manual_text(nb, item.id),
                                                  manual.get(item.id)))
            continue
        result = next(judged)
        result.message = clean_text(result.message, 400)
        report.results.append(result)
    report.status = "graded"
    report.message = "; ".join(n for n in (run_note, collect_note) if n)


_PREPARED = {}


def _prepared(item, options):
    """The item with the run's secret seed and key applied, made once per run (so that
    its references are computed once, not once per notebook)."""
    key = (id(item), options.seed, options.keys.path if options.keys else None)
    if key not in _PREPARED or _PREPARED[key][0] is not item:
        twin = item.seeded(options.seed)
        if options.keys is not None:
            twin = options.keys.apply(twin)
        _PREPARED[key] = (item, twin)
    return _PREPARED[key][1]


def _hidden(options):
    """What the answers may not read: the catalogue (the public keys), the instructor's
    key file and the folders the sandbox masks."""
    import course.grading

    folder = os.path.dirname(os.path.abspath(course.grading.__file__))
    hidden = [os.path.join(folder, "catalogue"), *options.isolation.masks]
    if options.keys is not None:
        hidden.append(options.keys.path)
    from course.grading.jail import _python_paths

    needed = _python_paths()  # a class folder that holds the course itself stays readable
    hidden = [os.path.realpath(p) for p in hidden if os.path.exists(p)]
    return [p for p in hidden
            if not any(n == p or n.startswith(p.rstrip("/") + "/") for n in needed)]
