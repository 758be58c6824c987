"""Graded exercises with instant feedback, and a grader an instructor can trust.

``from course.grading import check`` is all an exercise notebook needs. The parts:

========================================  =================================================
:mod:`course.grading.items`               the item classes, ``case`` and :class:`Notebook`
:mod:`course.grading.catalogue`           the items of every notebook, one module each
:mod:`course.grading.registry`            loads the catalogues; items by id
:mod:`course.grading.results`             :class:`Result`, the verdict on one item
:mod:`course.grading.compare`             tolerant comparisons and their hints
:mod:`course.grading.sandbox`             runs answers with a time limit (the harness)
:mod:`course.grading.feedback`            ``check``
:mod:`course.grading.notebooks`           nbgrader metadata, build-exercises, the validator
:mod:`course.grading.grader`              runs a notebook in a fresh kernel and scores it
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
