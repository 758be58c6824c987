"""Graded exercises with instant feedback, and a grader an instructor can trust.

``from course.grading import check`` is all an exercise notebook needs. The parts:

========================================  =================================================
:mod:`course.grading.items`               the item classes, ``case`` and :class:`Notebook`
:mod:`course.grading.catalogue`           the items of every notebook, one module each
:mod:`course.grading.registry`            loads the catalogues; items by id
:mod:`course.grading.results`             :class:`Result`, the verdict on one item
:mod:`course.grading.compare`             tolerant comparisons and their hints
:mod:`course.grading.sandbox`             runs answers with a time limit (the harness)
:mod:`course.grading.wire`                the plain-data format results cross in
:mod:`course.grading.tripwires`           finds and stops calls to forbidden library code
:mod:`course.grading.feedback`            ``check``
:mod:`course.grading.notebooks`           nbgrader metadata, build-exercises, the validator
:mod:`course.grading.grader`              grades a notebook: run, collect, score
:mod:`course.grading.jail`                isolation (bubblewrap) and limits per process
:mod:`course.grading.runner`              runs the notebook's cells (in the sandbox)
:mod:`course.grading.definitions`         finds the statements that define an answer
:mod:`course.grading.collector`           rebuilds and runs each answer (in the sandbox)
:mod:`course.grading.gradebook`           safe report files, CSV gradebook, feedback pages
:mod:`course.grading.cli`                 ``python -m course grade`` / ``build-exercises``
:mod:`course.grading.listing`             ``python -m course items``: every item, its rubric
========================================  =================================================

The layer sits above the mathematics (``course.hermite``, ``course.bezier`` ...), which
provides every reference; it never reads a solution notebook.
"""

from course.grading.feedback import check
from course.grading.items import Result
from course.grading.registry import all_items, get_item

__all__ = ["Result", "all_items", "check", "get_item"]
