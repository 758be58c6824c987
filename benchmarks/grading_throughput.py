"""Grading throughput in notebooks per minute: ``--jobs 1``, ``--jobs 2``, ``--cluster local:2``.

``python -m benchmarks.grading_throughput [--count 100] [--modes jobs1,jobs2,local:2]
[--notebook solutions/04-bezier-curves.ipynb] [--json FILE]``

The class is ``--count`` copies of one exercise notebook, every other one the model
answers (``solutions/``) and the rest the untouched exercise (``exercises/``), each
under its own student name. Each mode grades the whole class in a fresh
``python -m course grade`` process with the default sandbox; the wall time includes
the self-check and, for ``local:N``, starting and closing the cluster. The machine's
load (``os.getloadavg``) before and after each mode is printed with it, since a shared
machine changes the figures. The modes' reports must be equal (bar ``elapsed``), else
the run fails.
"""

import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
MODES = {"jobs1": ["--jobs", "1"], "jobs2": ["--jobs", "2"]}


def _arguments(mode):
    if mode in MODES:
        return MODES[mode]
    if mode.startswith("local:"):
        return ["--cluster", mode]
    raise SystemExit(f"unknown mode {mode!r}: jobs1, jobs2 or local:N")


def make_class(folder, count, notebook):
    """``count`` student notebooks in ``folder``: model answers and untouched exercises."""
    solution = ROOT / notebook
    exercise = ROOT / "exercises" / solution.name
    paths = []
    for k in range(count):
        path = folder / f"student{k:04d}-{solution.name}"
        shutil.copy(solution if k % 2 == 0 else exercise, path)
        paths.append(str(path))
    return paths


def _reports(path):
    data = json.loads(pathlib.Path(path).read_text())["notebooks"]
    for report in data:
        report.pop("elapsed")
    return data


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m benchmarks.grading_throughput")
    parser.add_argument("--count", type=int, default=100)
    parser.add_argument("--modes", default="jobs1,jobs2,local:2")
    parser.add_argument("--notebook", default="solutions/04-bezier-curves.ipynb")
    parser.add_argument("--json", metavar="FILE")
    args = parser.parse_args(argv)
    rows, reference = [], None
    with tempfile.TemporaryDirectory(prefix="course-throughput-") as tmp:
        tmp = pathlib.Path(tmp)
        paths = make_class(tmp, args.count, args.notebook)
        for mode in args.modes.split(","):
            out = tmp / f"{mode.replace(':', '-')}.json"
            load_before = os.getloadavg()
            started = time.perf_counter()
            result = subprocess.run([sys.executable, "-m", "course", "grade", *paths,
                                     "--json", str(out), *_arguments(mode)],
                                    capture_output=True, text=True, cwd=tmp)
            seconds = time.perf_counter() - started
            load_after = os.getloadavg()
            if result.returncode != 0:
                raise SystemExit(f"{mode}: exit status {result.returncode}\n"
                                 f"{result.stderr[-2000:]}")
            reports = _reports(out)
            if reference is None:
                reference = reports
            elif reports != reference:
                raise SystemExit(f"{mode}: the reports differ from {rows[0]['mode']}'s")
            row = {"mode": mode, "notebooks": args.count, "seconds": round(seconds, 1),
                   "per_minute": round(60 * args.count / seconds, 1),
                   "load_before": [round(x, 2) for x in load_before],
                   "load_after": [round(x, 2) for x in load_after]}
            rows.append(row)
            print(f"{mode:>8}: {args.count} notebooks in {seconds:.1f} s = "
                  f"{row['per_minute']} per minute (load {load_before[0]:.1f} -> "
                  f"{load_after[0]:.1f})", flush=True)
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps({"rows": rows}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
