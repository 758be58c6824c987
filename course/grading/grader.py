"""Grade one student notebook: run it in a fresh kernel, collect its answers, score them here.

The steps, and what each one does not trust:

1. **Read** the file as JSON and check it is an nbformat-4 notebook with a list of cells.
   A file that is not gets status ``unreadable`` and a one-line reason.
2. **Identify** the exercise notebook from the item ids it contains (nbgrader
   ``grade_id`` metadata and ``check("<id>", ...)`` calls), falling back to the file
   name. The list of items to score comes from the catalogue, not from the notebook, so
   a deleted cell costs its points instead of shrinking the total. No checksums: an
   edited or copied cell is graded by what its answers do.
3. **Run** every code cell, in file order, in a fresh kernel of the grader's own Python
   (nbclient), each under a time limit, carrying on past errors. A cell that outlives
   its limit is interrupted; one that ignores the interrupt gets the kernel killed.
   Stored outputs are discarded, and printed output beyond a limit is dropped.
4. **Collect**: the grader sends :mod:`course.grading.sandbox` to the same kernel as
   source text, which looks up each item's answer *by name* and runs it on inputs the
   grader chose (functions on the item's cases, value functions with no arguments),
   with the library tripwires and time limits, writing the outcomes to a file.
5. **Score** in this process with the freshly imported items: references are computed
   here from ``course``, so a notebook that redefines ``check`` or monkeypatches the
   course modules in its kernel changes nothing but its own outputs.

Limits: the student's kernel runs as the instructor's user. The grader keeps scores
honest against notebooks that patch ``check``, edit outputs or call the library; it is
not a security sandbox against code written to attack the grader itself.
"""

import json
import os
import pathlib
import re
import tempfile
import time
from dataclasses import dataclass, field

from course.grading.items import Result
from course.grading.registry import all_items, items_for

__all__ = ["CELL_TIMEOUT", "NotebookReport", "grade_notebook", "read_notebook"]

#: Default seconds each cell may run.
CELL_TIMEOUT = 30
#: Characters of printed output kept per cell; the rest is dropped while it arrives.
OUTPUT_LIMIT = 100_000

_CHECK_CALL = re.compile(r"check\(\s*[\"']([A-Za-z0-9_-]+)[\"']")


class Unreadable(Exception):
    """A file that is not a notebook the grader can run; the message says why."""


@dataclass
class NotebookReport:
    """The grade of one notebook."""

    path: str
    status: str  # graded | unreadable | unknown | error
    message: str = ""
    assignment: str = None
    results: list = field(default_factory=list)
    cell_errors: list = field(default_factory=list)
    elapsed: float = 0.0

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
                "cell_errors": self.cell_errors, "elapsed": round(self.elapsed, 2)}

    @classmethod
    def from_dict(cls, data):
        results = [Result.from_dict(d) for d in data["items"]]
        return cls(data["notebook"], data["status"], data["message"], data["assignment"],
                   results, data["cell_errors"], data["elapsed"])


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
        data = json.loads(raw.decode("utf-8"))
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


# --------------------------------------------------------------------------- the kernel


KERNEL_NAME = "course-grader-current-env"


def _client_classes():
    """The nbclient and jupyter_client classes, made lazily (they import slowly)."""
    from jupyter_client.kernelspec import KernelSpec, KernelSpecManager
    from jupyter_client.manager import AsyncKernelManager
    from nbclient import NotebookClient
    from traitlets import default

    class CurrentEnvSpecs(KernelSpecManager):
        """Kernel specs plus one for the grader's own interpreter (its ``course``)."""

        def get_kernel_spec(self, kernel_name):
            if kernel_name == KERNEL_NAME:
                import ipykernel.kernelspec

                return KernelSpec(resource_dir=ipykernel.kernelspec.RESOURCES,
                                  **ipykernel.kernelspec.get_kernel_dict())
            return super().get_kernel_spec(kernel_name)

    class CurrentEnvKernelManager(AsyncKernelManager):
        @default("kernel_spec_manager")
        def _kernel_spec_manager_default(self):
            return CurrentEnvSpecs(data_dir=self.data_dir)

    class KernelStuck(Exception):
        """A cell went on running after the kernel was interrupted."""

    class GraderClient(NotebookClient):
        """nbclient, with printed output capped and a kernel that ignores interrupts killed."""

        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            self.timed_out = set()
            self._timeouts_in_cell = 0
            self._kept = {}

        async def async_execute_cell(self, cell, cell_index, **kwargs):
            self._timeouts_in_cell = 0
            self._kept[cell_index] = 0
            return await super().async_execute_cell(cell, cell_index, **kwargs)

        async def _async_handle_timeout(self, timeout, cell=None):
            self._timeouts_in_cell += 1
            if self._timeouts_in_cell > 1:
                raise KernelStuck()
            self.timed_out.add(id(cell))
            return await super()._async_handle_timeout(timeout, cell)

        def output(self, outs, msg, display_id, cell_index):
            content = msg.get("content", {})
            size = len(content.get("text", "")) + sum(
                len(v) for v in content.get("data", {}).values() if isinstance(v, str))
            kept = self._kept.get(cell_index, 0)
            if kept > OUTPUT_LIMIT:
                return None
            self._kept[cell_index] = kept + size
            return super().output(outs, msg, display_id, cell_index)

    return GraderClient, CurrentEnvKernelManager, KernelStuck


def _harness_source(request_path, result_path):
    import course.grading.sandbox as sandbox

    return "\n".join([
        "import builtins as __course_builtins",
        "__course_harness = {'__name__': 'course_grading_harness'}",
        f"with __course_builtins.open({sandbox.__file__!r}, encoding='utf-8') as __f:",
        f"    __course_builtins.exec(__course_builtins.compile(__f.read(), "
        f"{sandbox.__file__!r}, 'exec'), __course_harness)",
        f"__course_harness['collect_answers'](__course_builtins.globals(), "
        f"{str(request_path)!r}, {str(result_path)!r})",
    ])


def _cell_error(index, cell, timed_out):
    if id(cell) in timed_out:
        return f"cell {index}: stopped after the time limit"
    for output in cell.get("outputs", []):
        if output.get("output_type") == "error":
            value = str(output.get("evalue", ""))
            value = value if len(value) <= 120 else value[:117] + "..."
            return f"cell {index}: {output.get('ename')}: {value}"
    return None


def _run_and_collect(nb, path, items, timeout):
    """Run the notebook's cells and the harness; return (outcomes or None, errors, note)."""
    from nbclient.exceptions import DeadKernelError

    GraderClient, KernelManager, KernelStuck = _client_classes()
    requests = {item.id: dict(item.request(), name=item.name) for item in items if item.auto}
    client = GraderClient(
        nb, timeout=timeout, allow_errors=True, interrupt_on_timeout=True,
        kernel_name=KERNEL_NAME, kernel_manager_class=KernelManager,
        shutdown_kernel="immediate", iopub_timeout=10,
        resources={"metadata": {"path": str(pathlib.Path(path).resolve().parent)}})
    env = dict(os.environ, MPLBACKEND="Agg")
    env.pop("COURSE_CHECK_RAISES", None)
    errors = []
    with tempfile.TemporaryDirectory(prefix="course-grade-") as tmp:
        request_path = pathlib.Path(tmp, "requests.json")
        result_path = pathlib.Path(tmp, "outcomes.json")
        request_path.write_text(json.dumps(requests), encoding="utf-8")
        try:
            with client.setup_kernel(env=env):
                for index, cell in enumerate(nb.cells):
                    if cell.cell_type != "code":
                        continue
                    try:
                        client.execute_cell(cell, index)
                    except DeadKernelError:
                        return None, errors, f"the kernel died in cell {index}"
                    except KernelStuck:
                        return None, errors, (f"cell {index} ignored the interrupt after "
                                              f"{timeout} s; the kernel was stopped")
                    error = _cell_error(index, cell, client.timed_out)
                    if error:
                        errors.append(error)
                    cell.outputs = []  # the grader never reads them
                if requests:
                    import nbformat.v4 as v4

                    harness = v4.new_code_cell(_harness_source(request_path, result_path))
                    client.timeout = int(sum(r["time_limit"] for r in requests.values())
                                         + 2 * len(requests) + 30)
                    nb.cells.append(harness)
                    try:
                        client.execute_cell(harness, len(nb.cells) - 1)
                    except (DeadKernelError, KernelStuck):
                        return None, errors, "the kernel died while the answers were collected"
        except DeadKernelError:
            return None, errors, "the kernel died"
        if not requests:
            return {}, errors, ""
        try:
            outcomes = json.loads(result_path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None, errors, "the answers could not be collected from the kernel"
        if not isinstance(outcomes, dict):
            return None, errors, "the answers could not be collected from the kernel"
        return outcomes, errors, ""


def _manual_text(nb, item_id):
    for cell in nb.cells:
        meta = cell.get("metadata", {}).get("nbgrader")
        if isinstance(meta, dict) and meta.get("grade_id") == item_id and \
                cell.cell_type == "markdown":
            return _source(cell)
    return None


def grade_notebook(path, *, timeout=CELL_TIMEOUT, manual=None, assignment=None):
    """Grade one notebook and return its :class:`NotebookReport`; never raises.

    Parameters
    ----------
    path : str or pathlib.Path
    timeout : int
        Seconds each cell may run.
    manual : dict, optional
        Instructor scores for the written answers: ``{item_id: points}`` or
        ``{item_id: {"points": p, "feedback": "..."}}``.
    assignment : str, optional
        The exercise notebook's name, when the file does not reveal it.
    """
    started = time.monotonic()
    report = NotebookReport(str(path), "error")
    try:
        _grade(report, pathlib.Path(path), timeout, manual or {}, assignment)
    except Exception as exc:  # the run must go on with the next notebook
        report.status = "error"
        report.message = f"the grader failed on this notebook: {type(exc).__name__}: {exc}"
    report.elapsed = time.monotonic() - started
    return report


def _grade(report, path, timeout, manual, assignment):
    try:
        nb = read_notebook(path)
    except Unreadable as exc:
        report.status, report.message = "unreadable", str(exc)
        return
    name = assignment or detect_assignment(nb, path)
    items = items_for(name) if name else []
    if not items:
        report.status = "unknown"
        report.message = ("cannot tell which exercise notebook this is (no known item ids, "
                          "file name not recognised); pass --assignment")
        return
    report.assignment = name
    outcomes, report.cell_errors, note = _run_and_collect(nb, path, items, timeout)
    for item in items:
        if not item.auto:
            report.results.append(item.judge_text(_manual_text(nb, item.id),
                                                  manual.get(item.id)))
        elif outcomes is None:
            report.results.append(item.result("error", f"{note}; the answers could not "
                                                       "be collected"))
        else:
            outcome = outcomes.get(item.id)
            if not isinstance(outcome, dict):
                outcome = {"status": "harness_error", "message": "no outcome was recorded"}
            try:
                report.results.append(item.judge(outcome))
            except Exception as exc:  # a malformed outcome scores 0, it does not crash
                report.results.append(item.result("error", "could not judge the answer: "
                                                           f"{type(exc).__name__}"))
    report.status = "graded"
    report.message = note
