"""``python -m course grade`` and ``python -m course build-exercises``.

``grade NOTEBOOK... [--json FILE] [--timeout S] [--jobs N] [--manual FILE]
[--assignment NAME]`` grades each notebook in a fresh kernel
(:func:`course.grading.grader.grade_notebook`), prints a table per notebook and a class
summary, and writes JSON. Exit status: 0, or 2 when a notebook could not be graded
(unreadable, not recognised, grader failure); the other notebooks are graded anyway.

``build-exercises [--check]`` writes ``exercises/`` from ``solutions/``; with
``--check`` it writes nothing and exits 1 when ``exercises/`` differs.
"""

import argparse
import json
import pathlib
import statistics
import sys

import course

__all__ = ["format_report", "format_summary", "main_build_exercises", "main_grade"]

#: The repository root (holds solutions/ and exercises/) for an editable install.
ROOT = pathlib.Path(course.__file__).resolve().parent.parent


def _points(value):
    value = float(value)
    return str(int(value)) if value.is_integer() else f"{value:.2f}".rstrip("0")


def format_report(report):
    """The table for one notebook: item, points, feedback."""
    lines = [f"== {report.path}"]
    if report.status != "graded":
        lines.append(f"   {report.status.upper()}: {report.message}")
        return "\n".join(lines)
    lines.append(f"   exercise notebook: {report.assignment}")
    width = max([len(r.item_id) for r in report.results] + [4])
    lines.append(f"   {'item':<{width}}  {'points':>9}  feedback")
    for r in report.results:
        score = f"{_points(r.points)}/{_points(r.max_points)}"
        feedback = "ok" if r.passed else (r.message or r.status)
        lines.append(f"   {r.item_id:<{width}}  {score:>9}  {feedback}")
        lines.extend(f"   {'':<{width}}  {'':>9}    {text}" for text in r.criterion_lines())
    lines.append(f"   {'total':<{width}}  {_points(report.points) + '/' + _points(report.max_points):>9}")
    if report.message:
        lines.append(f"   note: {report.message}")
    for error in report.cell_errors[:10]:
        lines.append(f"   {error}")
    if len(report.cell_errors) > 10:
        lines.append(f"   ... and {len(report.cell_errors) - 10} more cell errors")
    return "\n".join(lines)


def format_summary(reports):
    """The class summary: one line per notebook, then statistics and items to grade."""
    lines = ["== class summary"]
    width = max([len(r.path) for r in reports] + [8])
    for r in reports:
        if r.status == "graded":
            score = f"{_points(r.points)}/{_points(r.max_points)}"
            manual = sum(res.status == "manual" for res in r.results)
            extra = (f"  ({manual} written answer{'' if manual == 1 else 's'} to grade)"
                     if manual else "")
        else:
            score, extra = "-", f"  {r.status}: {r.message}"
        lines.append(f"   {r.path:<{width}}  {score:>9}{extra}")
    graded = [r for r in reports if r.status == "graded" and r.max_points]
    if graded:
        fractions = [r.points / r.max_points for r in graded]
        lines.append(f"   {len(graded)} graded, {len(reports) - len(graded)} not graded; "
                     f"mean {100 * statistics.mean(fractions):.0f}%, median "
                     f"{100 * statistics.median(fractions):.0f}%")
    else:
        lines.append(f"   0 graded, {len(reports)} not graded")
    return "\n".join(lines)


def _load_manual(path):
    """Read the instructor's marks for written answers.

    The file is JSON: ``{notebook file name or path: {item id: marks}}``, where the marks
    of one item are a number (the points for the whole answer), ``{"points": n,
    "feedback": "..."}``, or ``{"criteria": {criterion id: marks}, "feedback": "..."}``
    with every criterion of the item's rubric (``python -m course items`` lists them);
    see :meth:`course.grading.items.ManualItem.judge_text`.
    """
    data = json.loads(pathlib.Path(path).read_text(encoding="utf-8"))
    if not isinstance(data, dict) or not all(isinstance(v, dict) for v in data.values()):
        raise ValueError("the manual scores file must map notebook names to "
                         "{item id: points}")
    return data


def _grade_one(args):
    from course.grading.grader import grade_notebook

    path, timeout, manual, assignment = args
    return grade_notebook(path, timeout=timeout, manual=manual,
                          assignment=assignment).as_dict()


def main_grade(argv=None):
    """Entry point of ``python -m course grade``; returns the exit status."""
    from course.grading.grader import CELL_TIMEOUT, NotebookReport

    parser = argparse.ArgumentParser(
        prog="python -m course grade",
        description="Grade student notebooks: run each in a fresh kernel and score its "
                    "answers with the course's own checks.")
    parser.add_argument("notebooks", nargs="+", metavar="NOTEBOOK")
    parser.add_argument("--json", metavar="FILE", help="write the grades as JSON")
    parser.add_argument("--timeout", type=int, default=CELL_TIMEOUT, metavar="S",
                        help=f"seconds each cell may run (default {CELL_TIMEOUT})")
    parser.add_argument("--jobs", type=int, default=1, metavar="N",
                        help="notebooks graded in parallel (default 1)")
    parser.add_argument("--manual", metavar="FILE",
                        help="JSON with the instructor's marks for written answers: "
                             '{"notebook.ipynb": {"item-id": points}} or, per rubric '
                             'criterion, {"item-id": {"criteria": {"criterion": marks}, '
                             '"feedback": "..."}} (see python -m course items)')
    parser.add_argument("--assignment", metavar="NAME",
                        help="the exercise notebook the files answer (default: detected)")
    args = parser.parse_args(argv)
    if args.timeout <= 0 or args.jobs <= 0:
        parser.error("--timeout and --jobs must be positive")
    try:
        manual = _load_manual(args.manual) if args.manual else {}
    except (OSError, ValueError) as exc:
        parser.error(f"--manual: {exc}")
    tasks = []
    for name in args.notebooks:
        path = pathlib.Path(name)
        scores = manual.get(str(path), manual.get(path.name, {}))
        tasks.append((str(path), args.timeout, scores, args.assignment))
    if args.jobs == 1 or len(tasks) == 1:
        results = []
        for task in tasks:
            results.append(_grade_one(task))
            print(format_report(NotebookReport.from_dict(results[-1])), flush=True)
    else:
        results = _grade_parallel(tasks, args.jobs)
        for data in results:
            print(format_report(NotebookReport.from_dict(data)), flush=True)
    reports = [NotebookReport.from_dict(d) for d in results]
    print(format_summary(reports))
    if args.json:
        summary = {"graded": sum(r.status == "graded" for r in reports),
                   "not_graded": sum(r.status != "graded" for r in reports)}
        pathlib.Path(args.json).write_text(
            json.dumps({"notebooks": results, "summary": summary}, indent=1,
                       ensure_ascii=False) + "\n", encoding="utf-8")
    return 2 if any(r.status != "graded" for r in reports) else 0


def _grade_parallel(tasks, jobs):
    """Grade in worker processes (spawned: a clean interpreter per worker)."""
    import concurrent.futures
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    results = [None] * len(tasks)
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs,
                                                mp_context=context) as pool:
        futures = {pool.submit(_grade_one, task): i for i, task in enumerate(tasks)}
        for future in concurrent.futures.as_completed(futures):
            i = futures[future]
            try:
                results[i] = future.result()
            except Exception as exc:  # a worker that died must not end the run
                results[i] = {"notebook": tasks[i][0], "status": "error",
                              "message": f"the grading worker failed: {exc}",
                              "assignment": None, "points": 0, "max_points": 0,
                              "items": [], "cell_errors": [], "elapsed": 0.0}
    return results


def main_build_exercises(argv=None):
    """Entry point of ``python -m course build-exercises``; returns the exit status."""
    from course.grading.notebooks import build_exercises

    parser = argparse.ArgumentParser(
        prog="python -m course build-exercises",
        description="Write exercises/ from solutions/ (answer regions become stubs, "
                    "outputs are cleared).")
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 if exercises/ differs")
    parser.add_argument("--solutions", default=str(ROOT / "solutions"), metavar="DIR")
    parser.add_argument("--exercises", default=str(ROOT / "exercises"), metavar="DIR")
    args = parser.parse_args(argv)
    solutions = pathlib.Path(args.solutions)
    if not solutions.is_dir():
        print(f"no solutions folder: {solutions}", file=sys.stderr)
        return 2
    try:
        report = build_exercises(solutions, args.exercises, check=args.check)
    except ValueError as exc:
        print(f"cannot build the exercises: {exc}", file=sys.stderr)
        return 2
    drift = [(path, status) for path, status in report if status in
             ("differs", "missing", "stale")]
    for path, status in report:
        if status != "unchanged" or not args.check:
            print(f"{status:>9}  {path}")
    if args.check:
        if drift:
            print(f"exercises/ is out of date ({len(drift)} files); run "
                  "python -m course build-exercises", file=sys.stderr)
            return 1
        print("exercises/ is up to date")
    return 0
