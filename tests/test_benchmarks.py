"""``python -m benchmarks --quick`` still runs every case (timings are never asserted)."""

import importlib
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def test_quick_run_times_every_case(tmp_path):
    sys.path.insert(0, str(ROOT))
    try:
        from benchmarks.__main__ import case_modules

        expected = [case.name for name in case_modules()
                    for case in importlib.import_module(name).cases(True)]
    finally:
        sys.path.remove(str(ROOT))
    out = tmp_path / "bench.json"
    result = subprocess.run([sys.executable, "-m", "benchmarks", "--quick", "--json", str(out)],
                            cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    rows = json.loads(out.read_text())["rows"]
    assert [row["case"] for row in rows] == expected
    assert all(row["course_s"] > 0 for row in rows)
    assert "| case | course |" in result.stdout


def test_quick_scaling_tables_run():
    result = subprocess.run([sys.executable, "-m", "benchmarks", "--scaling", "--quick"],
                            cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    rows = [line for line in result.stdout.splitlines() if line.startswith("| ") and "×" in line
            and "course" not in line]
    assert len(rows) == 2 * 2 + 2  # B-spline 2 sizes x 2 counts, Bézier degree 3 x 2 counts
