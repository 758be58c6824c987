"""``check(exercise_id, answer)``: instant feedback in the notebook, one line per check.

``check`` runs the answer through the same harness (:mod:`course.grading.sandbox`) and the
same judge (:mod:`course.grading.items`) as ``python -m course grade``, so the line a
student sees is the score the grader will compute; there are no hidden tests.

A lesson's graded try keeps its model answer out of sight: ``check(id, answer,
show_answer=True)`` prints it after a pass, or after three failed tries of the same item in
this session (:data:`TRIES_BEFORE_ANSWER`). Instructors read the lessons' model answers
in their catalogues (``MODEL_ANSWERS`` in ``course/grading/catalogue/lesson_*.py``) and the
exercises' in ``solutions/``.

For nbgrader's autograder, which gives full points to a test cell that does not raise,
set the environment variable ``COURSE_CHECK_RAISES=1``: ``check`` then raises
``AssertionError`` after printing a ✘ line.
"""

import os
from collections import Counter

from course.grading.items import ManualItem, Result
from course.grading.registry import get_item
from course.grading.sandbox import run_request

__all__ = ["TRIES_BEFORE_ANSWER", "check", "evaluate", "model_answer"]

#: Failed tries of one item after which ``show_answer=True`` opens its model answer.
TRIES_BEFORE_ANSWER = 3

#: Failed tries per item id in this Python session (one student, one kernel).
_failures = Counter()


def evaluate(item, answer, time_limit=None, *, hint=1):
    """Judge ``answer`` for ``item`` in this process and return the :class:`Result`."""
    item.hint_text(hint)  # a bad hint level is refused before anything runs
    if isinstance(item, ManualItem):
        return item.judge(None)
    request = item.request()
    if time_limit is not None:
        request["time_limit"] = float(time_limit)
    return item.judge(run_request(answer, request), hint=hint)


def model_answer(item):
    """The model answer of ``item`` as text, or ``None`` when the item publishes none.

    A lesson catalogue sets it as ``item.model_answer``; exercise items keep theirs in
    ``solutions/``, which students do not see.
    """
    text = getattr(item, "model_answer", None)
    return text.strip("\n") if isinstance(text, str) and text.strip() else None


def _answer_lines(item, result, failures):
    """What ``show_answer=True`` prints after the result line."""
    text = model_answer(item)
    if text is None:
        return f"No model answer is published for {item.id}; ask your instructor."
    if result.passed or failures >= TRIES_BEFORE_ANSWER:
        return f"Model answer for {item.id}:\n{text}"
    left = TRIES_BEFORE_ANSWER - failures
    tries = "try" if left == 1 else "tries"
    return (f"The model answer for {item.id} opens after a pass or after "
            f"{TRIES_BEFORE_ANSWER} failed tries ({left} more {tries} to go).")


def check(exercise_id, answer, *, hint=1, time_limit=None, show_answer=False):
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
    show_answer : bool
        Also print the item's model answer, if it publishes one: at once after a pass,
        otherwise only once :data:`TRIES_BEFORE_ANSWER` tries of this item have failed in
        this session ("not attempted" does not count as a try).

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
        item = None
    else:
        result = evaluate(item, answer, time_limit, hint=hint)
        if result.status == "failed":
            _failures[item.id] += 1
    line = result.line
    if item is not None and result.passed and not show_answer and model_answer(item):
        line += f" (check(\"{item.id}\", ..., show_answer=True) shows the model answer)"
    print(line, flush=True)
    if item is not None and show_answer:
        print(_answer_lines(item, result, _failures[item.id]), flush=True)
    if not result.passed and os.environ.get("COURSE_CHECK_RAISES"):
        raise AssertionError(result.line)
    return result
