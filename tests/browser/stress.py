"""The explorer browser tests under CPU load: ``python -m tests.browser.stress``.

A CI machine is rarely idle. This runs the explorer suites (:data:`SUITE`) several
times in a row (three by default) while CPU-bound processes (two by default, one per core
of a small CI machine) keep the processor busy, and fails unless every run passes. Run it
before submitting a change to the browser tests or to the explorers::

    COURSE_REVEAL_DIR=$PWD/build/vendor/node_modules/reveal.js python -m tests.browser.stress
    python -m tests.browser.stress --runs 5 --burners 2 -- -x -k mandelbrot

Arguments after ``--`` go to pytest. ``COURSE_REQUIRE_BROWSER=1`` is set for the runs, so a
missing Chromium or Voilà is a failure, not a skip that would pass.
"""

import argparse
import os
import pathlib
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
#: The explorers a student drags or slides: matplotlib (inline) and browser-drawn (SVG).
SUITE = ["tests/browser/test_explorers_browser.py", "tests/browser/test_svg_explorers_browser.py",
         "tests/browser/test_rational_browser.py", "tests/browser/test_canonical_browser.py",
         "tests/browser/test_handles_browser.py"]
#: A busy loop in a fresh interpreter: pure CPU, no memory, no I/O.
BURN = "while True: pass"


def start_burners(count):
    """Start ``count`` CPU-bound processes; return their Popen objects."""
    return [subprocess.Popen([sys.executable, "-c", BURN], stdin=subprocess.DEVNULL,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            for _ in range(count)]


def stop_burners(burners):
    """Stop exactly the processes :func:`start_burners` started (by their pid)."""
    for process in burners:
        if process.poll() is None:
            process.terminate()
    for process in burners:
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(timeout=10)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m tests.browser.stress",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=3, help="runs in a row (default 3)")
    parser.add_argument("--burners", type=int, default=2,
                        help="CPU-bound processes during the runs (default 2)")
    parser.add_argument("--suite", nargs="+", default=SUITE,
                        help=f"test files or folders (default {' '.join(SUITE)})")
    parser.add_argument("pytest_args", nargs="*", help="passed on to pytest (after --)")
    args = parser.parse_args(argv)
    if args.runs < 1 or args.burners < 0:
        parser.error("--runs must be at least 1 and --burners at least 0")

    env = dict(os.environ, COURSE_REQUIRE_BROWSER="1")
    burners = start_burners(args.burners)
    results = []
    try:
        for run in range(1, args.runs + 1):
            started = time.monotonic()
            code = subprocess.call([sys.executable, "-m", "pytest", "-q", "-n", "0",
                                    "-p", "no:cacheprovider", *args.suite, *args.pytest_args],
                                   cwd=ROOT, env=env)
            results.append(code)
            print(f"stress run {run}/{args.runs} with {args.burners} busy processes: "
                  f"{'passed' if code == 0 else f'FAILED (pytest exit code {code})'} "
                  f"in {time.monotonic() - started:.0f} s", flush=True)
    finally:
        stop_burners(burners)
    passed = sum(code == 0 for code in results)
    print(f"stress: {passed}/{args.runs} runs passed")
    return 0 if passed == args.runs else 1


if __name__ == "__main__":
    sys.exit(main())
