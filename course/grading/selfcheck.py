"""The grader checks itself: one known-good notebook, fully scored, before any student's.

:func:`self_check` grades a small notebook shipped here, with the options of the real
run (the same sandbox, limits and time limits), through the same path a student's
notebook takes: the cell runner, the answer collector, the judges. The notebook imports
``course`` as a student's does and answers two items whose references come from
``course``: the Bernstein polynomial :math:`B_{1,2}(\\lambda) = 2\\lambda(1-\\lambda)`
(eq. 7.12) as a SymPy expression, and de Casteljau's algorithm (repeated linear
interpolation, the recursion of eq. 7.14) as a function called on the grader's inputs.

Anything short of full marks with no cell error is a grader fault
(:class:`~course.grading.faults.GraderFault`): no student could have caused it.

The items are a catalogue of their own (``NOTEBOOK``), added to the registry only
while the check runs, through ``COURSE_GRADING_CATALOGUES``.
"""

import contextlib
import json
import os
import pathlib
import shutil
import tempfile

import numpy as np

from course.grading.faults import GraderFault, check_catalogue
from course.grading.items import Notebook, case

__all__ = ["NAME", "NOTEBOOK", "known_good_notebook", "preflight", "self_check"]

#: The exercise notebook's name; its item ids start with it.
NAME = "grader-self-check"

NOTEBOOK = Notebook(NAME)


def _bernstein_1_2():
    import course

    return course.bezier.bernstein(1, 2)


def _de_casteljau(points, lam):
    import course

    return course.bezier.BezierCurve(points)(lam)


def _cases(rng):
    triangle = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]])
    return [case(triangle, 0.0), case(triangle, 0.5), case(triangle, 1.0),
            case(rng.uniform(-2, 2, size=(5, 3)), float(rng.uniform()))]


NOTEBOOK.expression(f"{NAME}-bernstein", 1, expected=_bernstein_1_2)
NOTEBOOK.function(f"{NAME}-de-casteljau", 2, name="de_casteljau",
                  reference=_de_casteljau, cases=_cases, time_limit=20)

_CELLS = [
    "import numpy as np\nimport sympy\n\nimport course\nfrom course.grading import check\n\n"
    "lam = sympy.Symbol('lambda')",
    "def answer_grader_self_check_bernstein():\n    return 2 * lam * (1 - lam)",
    f"check('{NAME}-bernstein', answer_grader_self_check_bernstein)",
    "def de_casteljau(points, lam):\n    level = np.asarray(points, dtype=float)\n"
    "    while len(level) > 1:\n        level = (1 - lam) * level[:-1] + lam * level[1:]\n"
    "    return level[0]",
    f"check('{NAME}-de-casteljau', de_casteljau)",
]


def known_good_notebook():
    """The known-good notebook as nbformat-4 JSON (a dict)."""
    cells = [{"cell_type": "markdown", "metadata": {}, "source": "# The grader's self-check"}]
    cells += [{"cell_type": "code", "metadata": {}, "source": source, "outputs": [],
               "execution_count": None} for source in _CELLS]
    return {"nbformat": 4, "nbformat_minor": 5, "cells": cells,
            "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                        "language": "python"}}}


@contextlib.contextmanager
def _registered():
    from course.grading.registry import EXTRA_CATALOGUES

    before = os.environ.get(EXTRA_CATALOGUES)
    os.environ[EXTRA_CATALOGUES] = os.pathsep.join(filter(None, [before, __name__]))
    try:
        yield
    finally:
        if before is None:
            os.environ.pop(EXTRA_CATALOGUES, None)
        else:
            os.environ[EXTRA_CATALOGUES] = before


#: Seconds per cell the self-check allows, whatever the run's ``--timeout``.
SELF_CHECK_TIMEOUT = 30


def self_check(options):
    """Grade the known-good notebook with ``options``; :class:`GraderFault` unless full marks.

    Parameters
    ----------
    options : course.grading.grader.GradingOptions
        The options of the run about to start.

    Returns
    -------
    dict
        The self-check's report (``NotebookReport.as_dict()``).
    """
    import dataclasses

    from course.grading.grader import grade_notebook

    # The same sandbox and limits as the run, but time enough for a loaded machine: a
    # short --timeout is a bound on students' cells, and a busy machine that needs longer
    # to start IPython is not a fault of the grader's machinery.
    options = dataclasses.replace(
        options, timeout=max(options.timeout, SELF_CHECK_TIMEOUT),
        notebook_timeout=max(options.notebook_timeout, 4 * SELF_CHECK_TIMEOUT))
    folder = tempfile.mkdtemp(prefix="course-self-check-")
    try:
        path = pathlib.Path(folder) / f"{NAME}.ipynb"
        path.write_text(json.dumps(known_good_notebook()), encoding="utf-8")
        with _registered():
            report = grade_notebook(path, assignment=NAME, options=options)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    prefix = "the self-check (a known-good notebook) failed: "
    if report.status != "graded":
        raise GraderFault(prefix + report.message)
    problems = [f"{r.item_id}: {r.status} {r.message}".strip() for r in report.results
                if not r.passed]
    problems += report.cell_errors
    if report.message:
        problems.append(report.message)
    if problems or not report.results or report.points != report.max_points:
        raise GraderFault(prefix + "; ".join(problems[:3]))
    return report.as_dict()


def preflight(options, assignment=None):
    """Before any student's notebook: the catalogue, every reference, then the self-check.

    Raises
    ------
    GraderFault
        Naming the cause; nothing has been graded or written.
    """
    check_catalogue([assignment] if assignment else None)
    return self_check(options)
