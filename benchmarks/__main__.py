"""``python -m benchmarks [--quick] [--json FILE] [--only TEXT]``: course beside reference.

Every ``benchmarks/cases_*.py`` module contributes ``cases(quick)``. Each case runs the
course's code and the reference library on the same inputs, in this process, and the
table reports the medians (after a warm-up) and the ratio course / reference. The
targets come from the benchmarks issue; CI runs ``--quick`` only to check that every case
still runs and never asserts timings.
"""

import argparse
import importlib
import json
import os
import pathlib
import platform
import sys

from benchmarks.harness import run_case

HERE = pathlib.Path(__file__).resolve().parent


def case_modules():
    """Return the names of the ``benchmarks.cases_*`` modules, sorted."""
    return sorted(f"benchmarks.{p.stem}" for p in HERE.glob("cases_*.py"))


def format_seconds(seconds):
    """Format a duration in a unit a reader takes in at a glance."""
    if seconds is None:
        return "-"
    if seconds < 1e-3:
        return f"{seconds * 1e6:.1f} µs"
    if seconds < 1:
        return f"{seconds * 1e3:.2f} ms"
    return f"{seconds:.3f} s"


def format_target(row):
    """Format a row's target and whether it was met."""
    if row["target"] is None:
        return "-"
    kind = row["target_kind"]
    text = {"ratio": f"<= {row['target']:g}", "seconds": f"< {format_seconds(row['target'])}",
            "extra seconds": f"+{format_seconds(row['target'])}"}[kind]
    mark = {True: "met", False: "MISSED", None: "?"}[row["met"]]
    return f"{text} {mark}"


def format_table(rows):
    """Return the results as a Markdown table."""
    lines = ["| case | course | reference | reference median | ratio | target |",
             "|---|---|---|---|---|---|"]
    for row in rows:
        ratio = "-" if row["ratio"] is None else f"{row['ratio']:.2f}"
        lines.append(
            f"| {row['case']} | {format_seconds(row['course_s'])} | {row['reference']} | "
            f"{format_seconds(row['reference_s'])} | {ratio} | {format_target(row)} |"
        )
    return "\n".join(lines)


def machine():
    """Describe the machine the run is on."""
    return (f"{platform.machine()}, {os.cpu_count()} cores, "
            f"Python {platform.python_version()}, {platform.platform()}")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m benchmarks",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small inputs only (for CI)")
    parser.add_argument("--json", metavar="FILE", help="also write the table as JSON")
    parser.add_argument("--only", metavar="TEXT", help="run only cases whose name contains TEXT")
    parser.add_argument("--scaling", action="store_true",
                        help="print the scaling tables (ns per point as the inputs grow) instead")
    args = parser.parse_args(argv)
    if args.scaling:
        from benchmarks.scaling import scaling_tables

        print(f"Machine: {machine()}")
        print("\n".join(scaling_tables(args.quick)))
        return 0

    rows = []
    for name in case_modules():
        module = importlib.import_module(name)
        for case in module.cases(args.quick):
            if args.only and args.only.lower() not in case.name.lower():
                continue
            if args.quick:
                case.repeats = min(case.repeats, 5)
            row = run_case(case)
            rows.append(row)
            print(f"  {row['case']}: {format_seconds(row['course_s'])}"
                  f" vs {format_seconds(row['reference_s'])}", file=sys.stderr, flush=True)
    print(f"Machine: {machine()}"
          + (" (--quick: small inputs, timings not meaningful)" if args.quick else ""))
    print(format_table(rows))
    for row in rows:
        if row["note"]:  # what a case measures besides time (e.g. a count and its target)
            print(f"* {row['case']}: {row['note']}")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps({"machine": machine(), "quick": args.quick,
                                                       "rows": rows}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
