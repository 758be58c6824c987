"""``python -m course``: the course's table of contents and installed versions.

Later parts of the course add sub-commands here (``build-exercises``, ``grade``,
``slides``, ``gallery``); each is a function ``main_<name>(argv)`` registered in
``COMMANDS``.
"""

import argparse
import importlib.metadata
import json
import platform
import sys

import course
from course._paths import ROOT

#: Sub-commands added by later parts of the course: name -> (help, "module:function").
COMMANDS = {
    "build-exercises": ("write exercises/ from solutions/ (--check: fail if they differ)",
                        "course.grading.cli:main_build_exercises"),
    "grade": ("grade student notebooks in fresh kernels", "course.grading.cli:main_grade"),
    "gradebook": ("the gradebook database: LMS CSV export, a student's history, item "
                  "statistics (--db FILE --csv OUT --layout --student --stats)",
                  "course.grading.dbcli:main_gradebook"),
    "similarity": ("compare students' answer cells; HTML report of similar pairs "
                   "(NOTEBOOK... --out DIR --json FILE)",
                   "course.grading.similarity:main_similarity"),
    "keys": ("write the instructor's answer keys and secret seed for grade --keys (--out)",
             "course.grading.keys:main_keys"),
    "items": ("list every graded item: notebook, points, auto/manual, covers, rubric "
              "(--json)", "course.grading.listing:main_items"),
    "strip-outputs": ("clear outputs except # NBVAL_CHECK_OUTPUT cells (--execute first)",
                      "course.notebook_tools:main_strip_outputs"),
    "slides": ("reveal.js decks from the lessons ([NOTEBOOK...] --out --execute --reveal-prefix "
               "--contact-sheet)",
               "course.slides:main_slides"),
    "gallery": ("render every figure and explorer to PNG (--out DIR)",
                "course.gallery:main_gallery"),
    "book": ("the course as a static website, offline (--out DIR --execute)",
             "course.book:main_book"),
    "lab": ("open the lessons in JupyterLab; saved lessons keep their explorers' pictures",
            "course.saved_notebooks:main_lab"),
}

#: The pyproject extra that brings what a sub-command needs beyond the run-time install.
COMMAND_EXTRAS = {"grade": "grade", "gradebook": "grade", "similarity": "grade", "keys": "grade",
                  "build-exercises": "grade", "strip-outputs": "grade",
                  "slides": "slides", "book": "book"}

_VERSIONED = ["numpy", "sympy", "matplotlib", "ipywidgets", "scipy", "jupyterlab", "ipympl"]


def notebook_title(path):
    """Return the first Markdown heading of a notebook, or its file name."""
    try:
        cells = json.loads(path.read_text(encoding="utf-8")).get("cells", [])
    except (OSError, ValueError):
        return path.stem
    for cell in cells:
        if cell.get("cell_type") == "markdown":
            for line in "".join(cell.get("source", "")).splitlines():
                if line.startswith("#"):
                    return line.lstrip("#").strip()
    return path.stem


def table_of_contents(root=ROOT):
    """Return the table of contents as lines of text."""
    lines = ["curves-course " + course.__version__ + ": Three Dimensional Curves", ""]
    lines.append("Library (one module per section of the chapter):")
    for name, title in course.SECTION_MODULES.items():
        lines.append(f"  course.{name:<10} {title}")
    for folder, heading in (("notebooks", "Lessons"), ("exercises", "Exercises")):
        lines.append("")
        lines.append(f"{heading} ({folder}/):")
        paths = sorted((root / folder).glob("*.ipynb")) if (root / folder).is_dir() else []
        if not paths:
            lines.append("  (none yet)")
        width = max((len(path.name) for path in paths), default=0)
        for path in paths:
            lines.append(f"  {path.name:<{width}}  {notebook_title(path)}")
    return lines


def versions():
    """Return ``(package, version)`` pairs for the course and what it runs on."""
    pairs = [("python", platform.python_version()), ("curves-course", course.__version__)]
    for name in _VERSIONED:
        try:
            pairs.append((name, importlib.metadata.version(name)))
        except importlib.metadata.PackageNotFoundError:
            pairs.append((name, "not installed"))
    return pairs


def main(argv=None):
    """Print the table of contents, or run a sub-command."""
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(
        prog="python -m course",
        description="Three Dimensional Curves: table of contents, versions and course tools.",
    )
    known = ", ".join(sorted(COMMANDS)) or "none yet"
    parser.add_argument("command", nargs="?",
                        help=f"a sub-command ({known}); without one, print the table of contents")
    if argv and argv[0] in COMMANDS:
        module_name, function_name = COMMANDS[argv[0]][1].split(":")
        try:
            function = getattr(importlib.import_module(module_name), function_name)
            return function(argv[1:])
        except ModuleNotFoundError as exc:
            if exc.name is None or exc.name.split(".")[0] == "course":
                raise
            extra = COMMAND_EXTRAS.get(argv[0], "grade")
            print(f"python -m course {argv[0]} needs the package {exc.name!r}, which is not "
                  f"installed; install it with: python -m pip install -e \".[{extra}]\"",
                  file=sys.stderr)
            return 2
    args = parser.parse_args(argv)
    if args.command is not None:
        parser.error(f"unknown command {args.command!r} (available: {known})")
    print("\n".join(table_of_contents()))
    print("\nInstalled versions:")
    for name, version in versions():
        print(f"  {name:<14} {version}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
