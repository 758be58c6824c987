"""``check(exercise_id, answer)``: instant feedback in the notebook, one line per check.

``check`` runs the answer through the same harness (:mod:`course.grading.sandbox`) and the
same judge (:mod:`course.grading.items`) as ``python -m course grade``, so the line a
student sees is the score the grader will compute; there are no hidden tests.

For nbgrader's autograder, which gives full points to a test cell that does not raise,
set the environment variable ``COURSE_CHECK_RAISES=1``: ``check`` then raises
``AssertionError`` after printing a ✘ line.
"""

import os

from course.grading.items import ManualItem, Result
from course.grading.registry import get_item
from course.grading.sandbox import run_request

__all__ = ["check", "evaluate"]


def evaluate(item, answer, time_limit=None, *, hint=1):
    """Judge ``answer`` for ``item`` in this process and return the :class:`Result`."""
    item.hint_text(hint)  # a bad hint level is refused before anything runs
    if isinstance(item, ManualItem):
        return item.judge(None)
    request = item.request()
    if time_limit is not None:
        request["time_limit"] = float(time_limit)
    return item.judge(run_request(answer, request), hint=hint)


def check(exercise_id, answer, *, hint=1, time_limit=None):
    """Check an answer and print one line: ``✔ id: n/n points`` or ``✘ id: hint``.

    A function answer earns credit per case: ``✘ id: 2/3 points; 4 of 6 cases right;
    first failing case on input ...``.

    Parameters
    ----------
    exercise_id : str
        The item's id, as written in the exercise notebook.
    answer : object
        The answer: for a value question, a function of no arguments that returns it
        (or the value itself); for a function question, the function. ``None``, ``...``
        and a function that raises ``NotImplementedError`` are "not attempted yet".
    hint : int
        Which hint a wrong answer gets: 1 (the default) is conceptual, 2 and up are more
        concrete. The message says when there is a next one.
    time_limit : float, optional
        Seconds the answer may run (default: the item's, a few seconds).

    Returns
    -------
    Result
        Points earned, maximum points, ``passed`` and the message.

    Raises
    ------
    ValueError
        When ``hint`` is not a whole number of at least 1.
    """
    try:
        item = get_item(exercise_id)
    except KeyError:
        result = Result(str(exercise_id), 0, 0, "error",
                        "unknown exercise id (check its spelling against the exercise)")
    else:
        result = evaluate(item, answer, time_limit, hint=hint)
    print(result.line, flush=True)
    if not result.passed and os.environ.get("COURSE_CHECK_RAISES"):
        raise AssertionError(result.line)
    return result
