"""``python -m course grade`` and ``python -m course build-exercises``.

``grade NOTEBOOK... [--json FILE] [--csv FILE] [--feedback DIR] [--sandbox MODE]
[--timeout S] [--notebook-timeout S] [--memory SIZE] [--processes N] [--max-cells N]
[--max-bytes SIZE] [--jobs N] [--manual FILE] [--assignment NAME]`` grades each
notebook isolated and bounded (:func:`course.grading.grader.grade_notebook`), prints a
progress line per notebook on stderr, a table per notebook and a class summary on
stdout, and writes the JSON, the CSV gradebook and the feedback pages
(:mod:`course.grading.gradebook`) once every student process is gone. Exit status: 0,
or 2 when a notebook could not be graded (unreadable, refused, not recognised; the
others are graded anyway), when a report path is refused, or when
``--sandbox bwrap`` finds no working bubblewrap; also, writing nothing at all, on a
grader fault (:mod:`course.grading.faults`: checked before grading with a known-good
notebook, :mod:`course.grading.selfcheck`). ``--db``, ``--late``, ``--marker`` and
``--cluster`` are :mod:`course.grading.course_scale`'s. Unisolated grading says in every
report that it ran unisolated, and whether ``solutions/`` was readable by the notebooks
(the sandbox masks it).

``build-exercises [--check]`` writes ``exercises/`` from ``solutions/``; with
``--check`` it writes nothing and exits 1 when ``exercises/`` differs.
"""

import argparse
import dataclasses
import json
import pathlib
import re
import statistics
import sys

from course._paths import ROOT
from course.grading.safe_text import printable, safe_text

__all__ = ["format_report", "format_summary", "main_build_exercises", "main_grade"]



def _points(value):
    value = float(value)
    return str(int(value)) if value.is_integer() else f"{value:.2f}".rstrip("0")


def format_report(report):
    """The table for one notebook: item, points, feedback.

    Every text in it is :func:`~course.grading.safe_text.printable`: a file name or a
    message holding terminal controls or bidirectional marks shows them as escapes.
    """
    lines = [f"== {printable(report.path)}"]
    if report.status != "graded":
        lines.append(f"   {report.status.upper()}: {printable(report.message)}")
        return "\n".join(lines)
    lines.append(f"   exercise notebook: {printable(report.assignment)}")
    if report.isolation:
        lines.append(f"   sandbox: {printable(report.isolation)}")
    width = max([len(printable(r.item_id)) for r in report.results] + [4])
    lines.append(f"   {'item':<{width}}  {'points':>9}  feedback")
    for r in report.results:
        score = f"{_points(r.points)}/{_points(r.max_points)}"
        feedback = "ok" if r.passed else (r.message or r.status)
        lines.append(f"   {printable(r.item_id):<{width}}  {score:>9}  {printable(feedback)}")
        lines.extend(f"   {'':<{width}}  {'':>9}    {printable(text)}"
                     for text in r.criterion_lines())
    total = f"{_points(report.points)}/{_points(report.max_points)}"
    lines.append(f"   {'total':<{width}}  {total:>9}")
    if report.message:
        lines.append(f"   note: {printable(report.message)}")
    for error in report.cell_errors[:10]:
        lines.append(f"   {printable(error)}")
    if len(report.cell_errors) > 10:
        lines.append(f"   ... and {len(report.cell_errors) - 10} more cell errors")
    return "\n".join(lines)


def format_summary(reports):
    """The class summary: one line per notebook, then statistics and items to grade."""
    lines = ["== class summary"]
    width = max([len(printable(r.path)) for r in reports] + [8])
    for r in reports:
        if r.status == "graded":
            score = f"{_points(r.points)}/{_points(r.max_points)}"
            manual = sum(res.status == "manual" for res in r.results)
            extra = (f"  ({manual} written answer{'' if manual == 1 else 's'} to grade)"
                     if manual else "")
        else:
            score, extra = "-", f"  {r.status}: {printable(r.message)}"
        lines.append(f"   {printable(r.path):<{width}}  {score:>9}{extra}")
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


def _size(text):
    """Bytes from ``2G``, ``512M``, ``50MB``, ``1000000``."""
    match = re.fullmatch(r"\s*(\d+(?:\.\d+)?)\s*([kmgt]?)i?b?\s*", str(text), re.IGNORECASE)
    if not match:
        raise argparse.ArgumentTypeError(f"{text!r} is not a size such as 2G, 512M or 50MB")
    scale = {"": 1, "k": 1 << 10, "m": 1 << 20, "g": 1 << 30, "t": 1 << 40}
    return int(float(match.group(1)) * scale[match.group(2).lower()])


def _grade_one(args):
    from course.grading.grader import grade_notebook

    path, manual, assignment, options = args
    return grade_notebook(path, manual=manual, assignment=assignment,
                          options=options).as_dict()


def _solutions_dirs(extra=()):
    folders = [ROOT / "solutions", *extra]
    return [str(f) for f in folders if f.is_dir()]


def _progress(done, total, data, stream):
    if data["status"] == "graded":
        score = f"{_points(data['points'])}/{_points(data['max_points'])}"
    else:
        score = data["status"]
    line = (f"[{done}/{total}] {printable(pathlib.Path(data['notebook']).name)}: {score} "
            f"({data['elapsed']:.1f} s)")
    print(line, file=stream, flush=True)


def main_grade(argv=None):
    """Entry point of ``python -m course grade``; returns the exit status."""
    from course.grading import course_scale, faults, gradebook, selfcheck
    from course.grading.grader import (
        CELL_TIMEOUT,
        MAX_BYTES,
        MAX_CELLS,
        NOTEBOOK_TIMEOUT,
        GradingOptions,
        NotebookReport,
    )
    from course.grading.jail import SANDBOX_CHOICES, Limits, choose_isolation

    parser = argparse.ArgumentParser(
        prog="python -m course grade",
        description="Grade student notebooks: run each isolated and bounded, rebuild its "
                    "answers in a fresh process and score them with the course's checks.")
    parser.add_argument("notebooks", nargs="+", metavar="NOTEBOOK")
    parser.add_argument("--json", metavar="FILE", help="write the grades as JSON")
    parser.add_argument("--csv", metavar="FILE",
                        help="write a gradebook CSV (Canvas / Moodle import)")
    parser.add_argument("--feedback", metavar="DIR",
                        help="write one HTML feedback page per student into DIR")
    parser.add_argument("--timeout", type=int, default=CELL_TIMEOUT, metavar="S",
                        help=f"seconds each cell may run (default {CELL_TIMEOUT})")
    parser.add_argument("--notebook-timeout", type=int, default=NOTEBOOK_TIMEOUT,
                        metavar="S", help="seconds the whole notebook may run, also its "
                        f"CPU seconds (default {NOTEBOOK_TIMEOUT})")
    parser.add_argument("--memory", type=_size, default=Limits.memory, metavar="SIZE",
                        help="address space of each student process (default 2G)")
    parser.add_argument("--processes", type=int, default=Limits.processes, metavar="N",
                        help=f"processes a notebook may run at once (default "
                             f"{Limits.processes})")
    parser.add_argument("--max-cells", type=int, default=MAX_CELLS, metavar="N",
                        help=f"refuse notebooks with more cells (default {MAX_CELLS})")
    parser.add_argument("--max-bytes", type=_size, default=MAX_BYTES, metavar="SIZE",
                        help="refuse larger notebook files (default 50MB)")
    parser.add_argument("--sandbox", choices=SANDBOX_CHOICES, default="auto",
                        help="auto: bubblewrap where it works, else limits only (said in "
                             "the report); bwrap: require it; none: limits only")
    parser.add_argument("--jobs", type=int, default=1, metavar="N",
                        help="notebooks graded in parallel (default 1)")
    parser.add_argument("--manual", metavar="FILE",
                        help="JSON with the instructor's marks for written answers: "
                             '{"notebook.ipynb": {"item-id": points}} or, per rubric '
                             'criterion, {"item-id": {"criteria": {"criterion": marks}, '
                             '"feedback": "..."}} (see python -m course items)')
    parser.add_argument("--assignment", metavar="NAME",
                        help="the exercise notebook the files answer (default: from the "
                             "file's name, else its folder's; never from its text)")
    parser.add_argument("--keys", metavar="FILE",
                        help="the instructor's answer keys and secret seed (written by "
                             "python -m course keys --out FILE); default: the public "
                             "keys in the package")
    parser.add_argument("--seed", type=int, metavar="N",
                        help="secret seed of the function items' drawn inputs (default: "
                             "the key file's, else the public inputs of check)")
    course_scale.add_arguments(parser)
    args = parser.parse_args(argv)
    for flag in ("timeout", "notebook_timeout", "jobs", "processes", "max_cells",
                 "max_bytes", "memory"):
        if getattr(args, flag) <= 0:
            parser.error(f"--{flag.replace('_', '-')} must be positive")
    try:
        manual = _load_manual(args.manual) if args.manual else {}
    except (OSError, ValueError) as exc:
        parser.error(f"--manual: {exc}")
    keys = None
    if args.keys:
        from course.grading.keys import KeysError, load_keys

        try:
            keys = load_keys(args.keys)
        except KeysError as exc:
            parser.error(str(exc))
    if args.seed is not None and args.seed < 0:
        parser.error("--seed must be a whole number >= 0")
    seed = args.seed if args.seed is not None else (keys.seed if keys else None)
    protected = [str(pathlib.Path(n).resolve()) for n in args.notebooks]
    try:
        for flag, suffixes in (("json", (".json",)), ("csv", (".csv",))):
            if getattr(args, flag):
                gradebook.check_target(getattr(args, flag), suffixes, protected)
        if args.feedback:
            _feedback_dir(args.feedback)
    except gradebook.OutputRefused as exc:
        print(f"python -m course grade: {exc}", file=sys.stderr)
        return 2
    try:
        scale = course_scale.prepare(args, protected)
    except (ValueError, OSError) as exc:
        print(f"python -m course grade: {exc}", file=sys.stderr)
        return 2
    limits = Limits(memory=args.memory, cpu=args.notebook_timeout,
                    processes=args.processes)
    masks = _solutions_dirs() + sorted({str(pathlib.Path(n).resolve().parent)
                                        for n in args.notebooks})
    masks += [str(pathlib.Path(p).resolve().parent)
              for p in (args.json, args.csv) if p] + ([args.feedback] if args.feedback else [])
    masks += [keys.path] if keys else []
    try:
        isolation = choose_isolation(args.sandbox, limits, masks)
    except ValueError as exc:
        print(f"python -m course grade: {exc}", file=sys.stderr)
        return 2
    reachable = _solutions_dirs()
    if not isolation.isolated:
        if reachable:  # said in every report; --sandbox bwrap refuses to run unisolated
            isolation = dataclasses.replace(isolation, note=(
                f"{isolation.note}; {reachable[0]} is readable by the notebooks"))
        print(f"python -m course grade: warning: {isolation.note}", file=sys.stderr)
    options = GradingOptions(timeout=args.timeout, notebook_timeout=args.notebook_timeout,
                             limits=limits, isolation=isolation, max_cells=args.max_cells,
                             max_bytes=args.max_bytes, seed=seed, keys=keys)
    try:
        selfcheck.preflight(options, args.assignment)
    except faults.GraderFault as exc:
        print(f"python -m course grade: grader fault, nothing graded or written: {exc}",
              file=sys.stderr)
        return 2
    tasks = []
    for name in args.notebooks:
        path = pathlib.Path(name)
        scores = manual.get(str(path), manual.get(path.name, {}))
        tasks.append((str(path), scores, args.assignment, options))
    given_manual = {task[0]: task[1] for task in tasks}
    tasks = course_scale.with_stored_marks(scale, tasks)
    if args.cluster:
        from course.grading.cluster import grade_on_cluster

        try:
            results = grade_on_cluster(tasks, args.cluster, _progress)
        except (faults.GraderFault, ValueError) as exc:
            print(f"python -m course grade: grader fault, nothing written: {exc}",
                  file=sys.stderr)
            return 2
        for data in results:
            print(format_report(NotebookReport.from_dict(data)), flush=True)
    elif args.jobs == 1 or len(tasks) == 1:
        results = []
        for task in tasks:
            results.append(_grade_one(task))
            _progress(len(results), len(tasks), results[-1], sys.stderr)
            print(format_report(NotebookReport.from_dict(results[-1])), flush=True)
            if results[-1]["status"] in faults.FAULT_STATUSES:
                break  # the rest would meet the same fault
    else:
        results = _grade_parallel(tasks, args.jobs)
        for data in results:
            print(format_report(NotebookReport.from_dict(data)), flush=True)
    reports = [NotebookReport.from_dict(d) for d in results]
    print(format_summary(reports))
    print(f"   keys: {options.keys_note}; inputs: {options.inputs_note}")
    fault = faults.fault_message(results)
    if fault is not None:  # a grader fault is never a mark: no gradebook at all
        print(f"python -m course grade: grader fault, no gradebook written: {fault}",
              file=sys.stderr)
        return 2
    try:
        course_scale.record(scale, tasks, results, options, given_manual, sys.stdout)
        _write_outputs(args, results, protected)
    except (gradebook.OutputRefused, OSError, ValueError) as exc:
        print(f"python -m course grade: {exc}", file=sys.stderr)
        return 2
    return 2 if any(r.status != "graded" for r in reports) else 0


def _feedback_dir(folder):
    from course.grading.gradebook import OutputRefused

    path = pathlib.Path(folder)
    if path.is_symlink():
        raise OutputRefused(f"{folder}: is a symbolic link; refusing to follow it")
    if path.exists() and not path.is_dir():
        raise OutputRefused(f"{folder}: exists and is not a folder")
    return path


def _write_outputs(args, results, protected):
    from course.grading import gradebook
    from course.grading.registry import items_for

    if args.json:
        summary = {"graded": sum(r["status"] == "graded" for r in results),
                   "not_graded": sum(r["status"] != "graded" for r in results)}
        gradebook.safe_write(args.json, safe_text(json.dumps(
            {"notebooks": results, "summary": summary}, indent=1, ensure_ascii=False)) + "\n",
            (".json",), protected)
    if args.csv:
        gradebook.safe_write(args.csv, gradebook.gradebook_csv(results, items_for),
                             (".csv",), protected)
    if args.feedback:
        folder = _feedback_dir(args.feedback)
        folder.mkdir(parents=True, exist_ok=True)
        for name, data in zip(gradebook.page_names(results), results):
            gradebook.safe_write(str(folder / name), gradebook.feedback_page(data),
                                 (".html",), protected)


def _grade_parallel(tasks, jobs):
    """Grade in worker processes (spawned: a clean interpreter per worker)."""
    import concurrent.futures
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    results = [None] * len(tasks)
    done = 0
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs,
                                                mp_context=context) as pool:
        futures = {pool.submit(_grade_one, task): i for i, task in enumerate(tasks)}
        for future in concurrent.futures.as_completed(futures):
            i = futures[future]
            try:
                results[i] = future.result()
            except Exception as exc:  # a worker that died must not end the run
                results[i] = {"notebook": safe_text(tasks[i][0]), "status": "error",
                              "message": safe_text(f"the grading worker failed: {exc}"),
                              "assignment": None, "points": 0, "max_points": 0,
                              "items": [], "cell_errors": [], "elapsed": 0.0,
                              "isolation": tasks[i][3].isolation.note}
            done += 1
            _progress(done, len(tasks), results[i], sys.stderr)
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
