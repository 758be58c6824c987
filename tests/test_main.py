"""``python -m course`` and the promise that ``import course`` is light."""

import json
import subprocess
import sys

import course
from course.__main__ import main, notebook_title, table_of_contents


def test_table_of_contents_lists_every_section_module(capsys):
    assert main([]) == 0
    out = capsys.readouterr().out
    for name in course.SECTION_MODULES:
        assert f"course.{name}" in out
    for package in ("numpy", "sympy", "matplotlib", "ipywidgets"):
        assert package in out
    assert "Lessons" in out and "Exercises" in out


def test_table_of_contents_reads_notebook_titles(tmp_path):
    (tmp_path / "notebooks").mkdir()
    notebook = {"cells": [{"cell_type": "markdown", "source": ["# 7.4 Bézier curves\n", "text"]}]}
    path = tmp_path / "notebooks" / "04-bezier-curves.ipynb"
    path.write_text(json.dumps(notebook))
    assert notebook_title(path) == "7.4 Bézier curves"
    lines = table_of_contents(tmp_path)
    assert any("04-bezier-curves.ipynb" in line and "7.4 Bézier curves" in line for line in lines)


def test_titles_start_in_one_column_however_long_the_file_names(tmp_path):
    (tmp_path / "notebooks").mkdir()
    names = ["04-bezier-curves.ipynb", "10-arc-length-frames-and-intersections-and-more.ipynb"]
    for name in names:
        notebook = {"cells": [{"cell_type": "markdown", "source": ["# Title of " + name]}]}
        (tmp_path / "notebooks" / name).write_text(json.dumps(notebook))
    rows = [line for line in table_of_contents(tmp_path) if "Title of" in line]
    assert len(rows) == 2
    assert len({row.index("Title of") for row in rows}) == 1, rows
    assert all(f"{name}  " in row for name, row in zip(names, rows, strict=True))


def test_unknown_command_is_an_error():
    result = subprocess.run([sys.executable, "-m", "course", "no-such-command"],
                            capture_output=True, text=True)
    assert result.returncode == 2
    assert "unknown command 'no-such-command'" in result.stderr


def test_import_course_does_not_import_heavy_packages():
    code = ("import sys, course; heavy = [m for m in ('sympy', 'matplotlib', 'ipywidgets', 'scipy')"
            " if m in sys.modules]; print(heavy)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True)
    assert result.stdout.strip() == "[]"


def test_section_modules_load_lazily_without_heavy_imports():
    code = ("import sys, course; from course import bspline, bezier, natural, hermite, fractals; "
            "print([m for m in ('sympy', 'matplotlib', 'ipywidgets', 'scipy') "
            "if m in sys.modules])")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True)
    assert result.stdout.strip() == "[]"


def test_a_missing_optional_package_is_named(monkeypatch, capsys):
    import course.__main__ as entry

    monkeypatch.setitem(entry.COMMANDS, "needs-missing", ("test", "course.no_such_module_xyz:main"))
    # A module of the course that is missing is a bug and must raise ...
    try:
        entry.main(["needs-missing"])
    except ModuleNotFoundError:
        pass
    else:
        raise AssertionError("a missing course module must not be reported as a missing extra")
    # ... while a missing third-party package is named with the install command.
    monkeypatch.setitem(entry.COMMANDS, "needs-missing",
                        ("test", "nbclient_not_installed_xyz:main"))
    assert entry.main(["needs-missing"]) == 2
    assert "nbclient_not_installed_xyz" in capsys.readouterr().err


def test_grading_commands_are_registered():
    result = subprocess.run([sys.executable, "-m", "course", "build-exercises", "--help"],
                            capture_output=True, text=True)
    assert result.returncode == 0 and "--check" in result.stdout
    result = subprocess.run([sys.executable, "-m", "course", "grade", "--help"],
                            capture_output=True, text=True)
    assert result.returncode == 0 and "--jobs" in result.stdout
