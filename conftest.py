"""Configuration for the bare ``pytest``: the library tests and, under nbval, every notebook.

Checked notebook outputs (cells marked ``# NBVAL_CHECK_OUTPUT``) are compared on their
``text/plain`` form only. SymPy's LaTeX printing changes between releases inside the
supported range (1.12 prints ``\\lambda^{2} \\cdot \\left(1 - \\lambda\\right)`` where 1.14
prints ``3 \\lambda^{2} \\left(1 - \\lambda\\right)``), while ``text/plain`` is the same
expression in every release; images were never compared.

Every notebook, and every test module that starts kernels, sandboxed graders, a browser
or a whole build, or that renders figures and explorers, is marked ``slow``:
``pytest -m "not slow"`` checks the mathematics alone.
"""

import pathlib

import pytest

#: Output fields a checked cell may show but that nbval does not compare.
UNCOMPARED_OUTPUTS = ("text/latex", "text/html")

#: Test modules whose tests start processes (kernels, the sandboxed grader, Chromium,
#: builds) or draw figures and explorers.
SLOW_MODULES = {
    "test_benchmarks", "test_book", "test_build_progress", "test_drag", "test_exercise_explorers",
    "test_exercise_feedback", "test_exercise_transfer", "test_exercises", "test_gallery",
    "test_grading_attacks", "test_grading_attacks_parts", "test_grading_check",
    "test_grading_cli", "test_grading_cluster", "test_grading_db", "test_grading_faults",
    "test_grading_feedback", "test_grading_notebooks", "test_grading_redteam_data",
    "test_grading_redteam_process", "test_grading_similarity", "test_lesson_claims",
    "test_lessons", "test_main", "test_notebook_tools", "test_nurbs_presentation",
    "test_plotting", "test_plotting_alt", "test_predict", "test_saved_notebooks", "test_slides",
    "test_surface_plotting", "test_widgets", "test_widgets_browser", "test_widgets_frames",
    "test_widgets_geometry", "test_widgets_surface",
}


def _is_slow(item, notebook_type):
    if notebook_type is not None and isinstance(item.parent, notebook_type):
        return True
    path = pathlib.Path(str(item.fspath))
    return path.stem in SLOW_MODULES or "browser" in path.parts


def pytest_ignore_collect(collection_path, config):
    """Under ``-m "not slow"``, test modules and notebooks that hold only slow tests are not
    collected at all: importing them (matplotlib, kernel clients) and parsing every
    notebook took longer than running most of the selection."""
    if config.getoption("markexpr", "") != "not slow":
        return None
    path = pathlib.Path(str(collection_path))
    if path.suffix == ".ipynb" or path.name == "browser" or \
            (path.suffix == ".py" and path.stem in SLOW_MODULES):
        return True
    return None


def pytest_collection_modifyitems(items):
    try:
        from nbval.plugin import IPyNbFile
    except ImportError:  # nbval not installed: no notebook items
        IPyNbFile = None
    for item in items:
        if _is_slow(item, IPyNbFile):
            item.add_marker(pytest.mark.slow)
    if IPyNbFile is None:
        return
    for notebook in {item.parent for item in items if isinstance(item.parent, IPyNbFile)}:
        notebook.skip_compare = tuple(notebook.skip_compare) + UNCOMPARED_OUTPUTS
