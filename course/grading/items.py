"""Exercise items: what each one asks for, where its reference comes from, how it is judged.

An *item* is one graded question. It belongs to one notebook, has an id that is also its
nbgrader ``grade_id``, a number of points, and the *name* under which the student's
answer lives in the notebook (a distinct name per item, so answers never clobber each
other). A catalogue module (``course/grading/catalogue/<notebook>.py``) declares its
notebook's items on a plain :class:`Notebook`, one call per item, bound to ``NOTEBOOK``::

    NOTEBOOK = Notebook("03-hermite")
    NOTEBOOK.value("hermite-matrix", 2, expected=lambda: hermite.hermite_matrix(),
                   covers=("7.8.5",))
    NOTEBOOK.function("hermite-segment", 3, name="hermite_segment",
                      reference=_segment, cases=_segment_cases,
                      forbidden=["course.hermite:HermiteSpline"])
    NOTEBOOK.choice("hermite-kind", 1, answer="interpolating",
                    options=("interpolating", "approximating"))
    NOTEBOOK.manual("hermite-explain", 2, covers=("7.8.5",))

This module holds no global state: declaring a notebook registers nothing. Which
notebooks are graded, and the lookup by id, are :mod:`course.grading.registry`'s.

References are callables evaluated on first use in the process that scores (the grader's
own, freshly imported ``course``); they are never read from a notebook.

Judging turns the harness's outcome (:func:`course.grading.sandbox.run_request`) into a
:class:`Result`. A function item earns credit per case (the feedback names the first case
that fails); a value or choice item is right or wrong; a written answer is marked by the
instructor, criterion by criterion of its rubric (:class:`Criterion`). A wrong answer's
message carries the item's first hint; ``check(id, answer, hint=2)`` asks for the next,
more concrete one.
"""

import functools
import re
import zlib
from dataclasses import dataclass, field

import numpy as np

from course.grading import compare
from course.grading.results import Result, format_points
from course.grading.sandbox import DEFAULT_TIME_LIMIT, decode, encode

__all__ = [
    "ChoiceItem",
    "Criterion",
    "ExplorerItem",
    "FunctionItem",
    "Item",
    "ManualItem",
    "Notebook",
    "Result",
    "ValueItem",
    "case",
]

#: Item ids are nbgrader grade_ids: lower-case letters, digits, hyphens, underscores.
ID_PATTERN = re.compile(r"^[a-z0-9][a-z0-9_-]*$")

#: The text of an exercise stub in a markdown answer cell (nbgrader's ``text_stub``).
TEXT_STUB = "YOUR ANSWER HERE"

NOT_ATTEMPTED = "not attempted yet"


@dataclass(frozen=True)
class Case:
    """One input of a function exercise: positional and keyword arguments."""

    args: tuple
    kwargs: dict = field(default_factory=dict)


def case(*args, **kwargs):
    """Return a :class:`Case` (use in an item's ``cases`` function)."""
    return Case(tuple(args), dict(kwargs))


class _Raised:
    """A reference that raised: the student's function should raise the same type."""

    def __init__(self, exc):
        self.type = type(exc)
        self.names = {cls.__name__ for cls in type(exc).__mro__}

    def __repr__(self):
        return self.type.__name__


class Item:
    """Base of every item. Subclasses define :meth:`request` and :meth:`judge`.

    Parameters
    ----------
    item_id : str
        Unique id, also the nbgrader ``grade_id`` of the item's check cell.
    points : int or float
    notebook : str
        The exercise notebook's stem (``solutions/<notebook>.ipynb``).
    name : str, optional
        The notebook name that holds the answer; default ``answer_<id>`` with hyphens
        turned into underscores.
    covers : tuple of str
        Sample questions (``"7.8.5"``) and objectives (``"7.0.3"``) the item covers.
    hints : sequence of str, optional
        Advice added to the message of a wrong answer (not to "not attempted"), from
        general to concrete: ``hints[0]`` is conceptual (what to think about) and is
        shown by default; ``check(id, answer, hint=2)`` shows ``hints[1]``, more
        concrete (which step or formula), and so on. The message says when a further
        hint exists.
    hint : str, optional
        A single hint (the same as ``hints=[hint]``).
    forbidden : sequence of str
        Library objects the answer must not call, as ``"module:qualname"``.
    time_limit : float
        Seconds the answer may run for all its inputs together.
    """

    kind = "item"
    auto = True
    #: ``"exercise"`` or ``"lesson"``: set by the :class:`Notebook` that holds the item.
    notebook_kind = "exercise"

    def __init__(self, item_id, points, notebook, *, name=None, covers=(), hint=None,
                 hints=(), forbidden=(), time_limit=DEFAULT_TIME_LIMIT):
        if not isinstance(item_id, str) or not ID_PATTERN.match(item_id):
            raise ValueError(f"item id {item_id!r} must be lower-case letters, digits, "
                             "hyphens and underscores (an nbgrader grade_id)")
        if not isinstance(points, (int, float)) or isinstance(points, bool) or points <= 0:
            raise ValueError(f"item {item_id!r}: points must be a positive number")
        self.id = item_id
        self.points = points
        self.notebook = notebook
        self.name = name or "answer_" + item_id.replace("-", "_")
        if not self.name.isidentifier():
            raise ValueError(f"item {item_id!r}: answer name {self.name!r} is not a "
                             "Python identifier")
        self.covers = tuple(covers)
        if isinstance(hints, str):
            raise TypeError(f"item {item_id!r}: hints must be a list of texts, not one "
                            "string (use hint= for a single hint)")
        hints = ((hint,) if hint else ()) + tuple(hints)
        if not all(isinstance(h, str) and h.strip() for h in hints):
            raise TypeError(f"item {item_id!r}: every hint must be a non-empty string")
        self.hints = hints
        self.forbidden = tuple(forbidden)
        self.time_limit = float(time_limit)

    def __repr__(self):
        return f"<{type(self).__name__} {self.id} ({self.points} points, {self.notebook})>"

    def seeded(self, seed):
        """This item with its drawn inputs taken from ``seed`` (only function items draw).

        ``seed=None`` returns the item itself: the public inputs that ``check`` uses.
        """
        return self

    def keyed(self, expected):
        """A copy of this item whose reference is ``expected`` (an instructor's key)."""
        import copy

        twin = copy.copy(self)
        twin.__dict__["expected"] = expected
        return twin

    # -- results ---------------------------------------------------------------------

    def result(self, status, message="", points=None):
        if points is None:
            points = self.points if status == "passed" else 0
        return Result(self.id, points, self.points, status, message)

    def wrong(self, message, points=0):
        return self.result("failed", message, points)

    def hint_text(self, level=1):
        """The hint shown at ``level`` (1 = the first), with a pointer to the next one.

        Raises
        ------
        ValueError
            When ``level`` is not a whole number of at least 1.
        """
        if isinstance(level, bool) or not isinstance(level, int) or level < 1:
            raise ValueError(f"hint must be a whole number 1, 2, ... (the hint level), "
                             f"got {level!r}")
        if not self.hints:
            return ""
        count = len(self.hints)
        text = self.hints[min(level, count) - 1]
        if count == 1:
            return text
        shown = min(level, count)
        tail = (f" (hint {shown} of {count}; check(\"{self.id}\", ..., hint={shown + 1}) "
                "for a more concrete one)" if shown < count else f" (hint {count} of {count})")
        return text + tail

    def judge(self, outcome, *, hint=1):
        """Turn the harness's outcome into a :class:`Result`; a wrong answer gets hint ``hint``.

        Raises
        ------
        ValueError
            When ``hint`` is not a whole number of at least 1.
        """
        text = self.hint_text(hint)
        result = self._judge(outcome)
        if result.status == "failed" and text:
            result.message = f"{result.message}. Hint: {text}"
        return result

    def _judge(self, outcome):
        raise NotImplementedError

    def _common(self, outcome):
        """Judge the outcomes every kind shares; None when the entries must be looked at."""
        status = outcome.get("status")
        if status == "missing":
            return self.result("missing", f"no answer: `{self.name}` is not defined in the "
                                          "notebook (was its cell deleted or renamed?)")
        if status == "empty":
            return self.result("not-attempted", NOT_ATTEMPTED)
        if status == "harness_error":
            return self.result("error", "the grader could not run your answer: "
                                        + outcome.get("message", ""))
        if status == "not_callable":
            return self.result("failed", f"expected `{self.name}` to be a function, got "
                                         f"{outcome.get('type')}")
        if status != "ran":
            return self.result("error", f"no answer collected ({status})")
        if outcome.get("library"):
            return self._library(outcome["library"][0])
        return None

    def _library(self, spec):
        shown = spec.replace(":", ".")
        return self.result("library", f"your answer calls {shown}, the library's own "
                                      "implementation; write the algorithm yourself "
                                      "(and use the library afterwards to test it)")

    def _entry_problem(self, entry, outcome, where=""):
        """A result for an entry that is not a value, or None."""
        if "not_implemented" in entry:
            return self.result("not-attempted", NOT_ATTEMPTED)
        if "library" in entry:
            return self._library(entry["library"])
        if "error" in entry:
            text = f"{entry['error']}: {entry['message']}" if entry["message"] else \
                entry["error"]
            return self.wrong(f"{where}your answer raised {text}")
        return None

    def _lost(self, outcome, where=""):
        limit = outcome.get("time_limit", self.time_limit)
        if outcome.get("timed_out"):
            return self.result("timeout", f"stopped after {limit:g} s{where}: "
                                          "does it loop forever?")
        if outcome.get("crashed"):
            return self.result("failed", f"your answer ended the process{where}")
        return self.result("error", f"no result{where}")


class ValueItem(Item):
    """An answer that is a value: a matrix, a number, a SymPy expression, a tuple.

    The student's answer is a function of no arguments that returns the value (so the
    exercise stub raises only when called) or the value itself.

    Parameters
    ----------
    expected : callable
        ``expected()`` returns the reference, computed from ``course``.
    rtol, atol : float
        Tolerances for numbers.
    compare : callable, optional
        ``compare(expected, got) -> hint or None`` instead of
        :func:`course.grading.compare.compare_values`.
    symbols : tuple of sympy.Symbol, optional
        Symbols the student may use by another name or with assumptions.
    """

    kind = "value"

    def __init__(self, item_id, points, notebook, *, expected, rtol=compare.RTOL,
                 atol=compare.ATOL, compare=None, symbols=None, **kw):
        super().__init__(item_id, points, notebook, **kw)
        self._expected = expected
        self.rtol = rtol
        self.atol = atol
        self._compare = compare
        self.symbols = symbols

    @functools.cached_property
    def expected(self):
        return self._expected()

    def request(self):
        return {"mode": "value", "forbidden": list(self.forbidden),
                "time_limit": self.time_limit}

    def compare(self, expected, got):
        if self._compare is not None:
            return self._compare(expected, got)
        symbols = self.symbols() if callable(self.symbols) else self.symbols
        return compare.compare_values(expected, got, rtol=self.rtol, atol=self.atol,
                                      symbols=symbols)

    def _answer(self, outcome):
        """``(verdict, None)`` when the outcome holds no value to judge (the student's
        error, a lost outcome), else ``(None, value)``, the one value decoded."""
        verdict = self._common(outcome)
        if verdict is not None:
            return verdict, None
        entries = outcome.get("entries", [])
        if not entries:
            return self._lost(outcome), None
        problem = self._entry_problem(entries[0], outcome)
        if problem is not None:
            return problem, None
        return None, decode(entries[0]["value"])

    def _judge(self, outcome):
        verdict, got = self._answer(outcome)
        if verdict is not None:
            return verdict
        if got is None or got is Ellipsis:
            return self.result("not-attempted", NOT_ATTEMPTED)
        hint = self.compare(self.expected, got)
        if hint:
            return self.wrong(hint)
        return self.result("passed")


class ChoiceItem(ValueItem):
    """A multiple choice (one option, or a set for "all that apply") or a classification.

    Parameters
    ----------
    answer : str, set of str, or dict
        The right option(s), or ``{thing: class}`` for a classification.
    options : sequence of str, optional
        The options offered; an answer outside them gets a hint listing them.
    """

    kind = "choice"

    def __init__(self, item_id, points, notebook, *, answer, options=None, **kw):
        if options is not None:
            allowed = {compare._normalise(o) for o in options}
            values = answer.values() if isinstance(answer, dict) else (
                answer if isinstance(answer, (set, frozenset)) else [answer])
            bad = [v for v in values if compare._normalise(v) not in allowed]
            if bad:
                raise ValueError(f"item {item_id!r}: answer {bad[0]!r} is not an option")
        super().__init__(item_id, points, notebook, expected=lambda: answer, **kw)
        self.options = tuple(options) if options is not None else None

    def compare(self, expected, got):
        if isinstance(got, (list, tuple)) and isinstance(expected, (set, frozenset)):
            got = set(got)
        return compare.compare_choice(expected, got, self.options)


class ExplorerItem(ValueItem):
    """An answer given by *doing*: the state of an explorer the student has moved.

    The answer is an explorer of :mod:`course.widgets` (or its ``state()``, plain data:
    control points, weights, knots, a view). ``check(id, explorer)`` grades the live
    explorer; the batch grader rebuilds it from the notebook's cells like any other answer,
    so a saved widget state is never read. The state is judged by ``validate(state)``, a
    property of the result (the join is G1, the arc is a quarter circle) computed in the
    grader, never by trusting what the explorer reports about itself.

    Parameters
    ----------
    validate : callable
        ``validate(state) -> hint or None``; the state is the explorer's ``state()`` dict,
        or the plain data the exercise asks for (the points, the knots, the weights).
    """

    kind = "explorer"

    def __init__(self, item_id, points, notebook, *, validate, **kw):
        super().__init__(item_id, points, notebook, expected=lambda: None, **kw)
        self.validate = validate

    def request(self):
        return {"mode": "state", "forbidden": list(self.forbidden),
                "time_limit": self.time_limit}

    def compare(self, expected, got):
        try:
            return self.validate(got)
        except (KeyError, TypeError, ValueError, IndexError) as exc:
            return f"this explorer state cannot be graded here ({type(exc).__name__}: {exc})"

    def _judge(self, outcome):
        verdict, got = self._answer(outcome)
        if verdict is not None:
            return verdict
        hint = self.compare(None, got)
        return self.wrong(hint) if hint else self.result("passed")


class FunctionItem(Item):
    """A function the student writes: de Casteljau, Cox–de Boor, a Julia iteration.

    Parameters
    ----------
    name : str
        The function's name in the notebook (required: it is in the exercise text).
    reference : callable, optional
        The course's result for the same arguments. A reference that raises means the
        student's function must raise an exception of the same type.
    cases : callable
        ``cases(rng) -> list`` of :func:`case` (or plain argument tuples). Put the
        chapter's edge cases first and small ones before large ones: the hint quotes the
        first input that fails. ``rng`` is a NumPy Generator seeded from the item id
        (and from the instructor's secret seed in batch grading: :meth:`seeded`).
    compare : callable, optional
        ``compare(expected, got) -> hint or None``; by default
        :func:`~course.grading.compare.compare_values` with ``reveal=True``.
    validate : callable, optional
        ``validate(case, got) -> hint or None``: a property the result must have (for
        random constructions that cannot be compared with a reference value).
    """

    kind = "function"

    def __init__(self, item_id, points, notebook, *, name, cases, reference=None,
                 compare=None, validate=None, rtol=compare.RTOL, atol=compare.ATOL, **kw):
        super().__init__(item_id, points, notebook, name=name, **kw)
        if reference is None and validate is None:
            raise ValueError(f"item {item_id!r}: give a reference or a validate function")
        self._cases = cases
        self.reference = reference
        self._compare = compare
        self.validate = validate
        self.rtol = rtol
        self.atol = atol

    #: The instructor's secret seed, mixed into the item id's (None: the public inputs).
    seed = None

    def seeded(self, seed):
        """A copy whose drawn inputs come from ``seed`` and the item id; the fixed cases
        (the chapter's edge cases) stay, the random ones change with the seed, so that
        outputs computed at home for the public inputs are worth nothing."""
        if seed is None:
            return self
        import copy

        twin = copy.copy(self)
        for name in ("cases", "expected"):
            twin.__dict__.pop(name, None)
        twin.seed = int(seed)
        return twin

    @functools.cached_property
    def cases(self):
        entropy = zlib.crc32(self.id.encode())
        rng = np.random.default_rng(entropy if self.seed is None else [entropy, self.seed])
        out = []
        for c in self._cases(rng):
            out.append(c if isinstance(c, Case) else Case(tuple(c)))
        return out

    @functools.cached_property
    def expected(self):
        if self.reference is None:
            return [None] * len(self.cases)
        values = []
        for c in self.cases:
            try:
                values.append(self.reference(*_copy(c.args), **_copy(c.kwargs)))
            except Exception as exc:
                values.append(_Raised(exc))
        return values

    def request(self):
        cases = [{"args": encode(list(c.args)), "kwargs": encode(dict(c.kwargs))}
                 for c in self.cases]
        return {"mode": "function", "cases": cases, "forbidden": list(self.forbidden),
                "time_limit": self.time_limit}

    def call_text(self, c):
        parts = [compare.describe(a, 80) for a in c.args]
        parts += [f"{k}={compare.describe(v, 80)}" for k, v in c.kwargs.items()]
        return f"{self.name}({', '.join(parts)})"

    def compare(self, expected, got):
        if self._compare is not None:
            return self._compare(expected, got)
        return compare.compare_values(expected, got, rtol=self.rtol, atol=self.atol,
                                      reveal=True)

    def _judge(self, outcome):
        """Credit per case: ``points × right cases / all cases``; the message names the
        first case that fails. Calling the library scores 0, whatever else is right."""
        verdict = self._common(outcome)
        if verdict is not None:
            return verdict
        entries = outcome.get("entries", [])
        if entries and "not_implemented" in entries[0]:
            return self.result("not-attempted", NOT_ATTEMPTED)
        right, first, lost = 0, None, None
        for index, (c, expected) in enumerate(zip(self.cases, self.expected)):
            where = f"on input {self.call_text(c)}"
            if index >= len(entries):
                lost = self._lost(outcome, " " + where)
                break
            verdict = self._judge_case(c, expected, entries[index], outcome, where)
            if verdict is None:
                right += 1
            elif verdict.status == "library":
                return verdict
            elif first is None:
                first = verdict
        total = len(self.cases)
        if right == total:
            return self.result("passed")
        points = round(self.points * right / total, 2)
        if first is None:  # every case that ran was right; the rest never ran
            return self.result(lost.status, lost.message if not right else
                               f"{right} of {total} cases right; {lost.message}", points)
        message = first.message if right == 0 and lost is None else (
            f"{right} of {total} cases right; first failing case {first.message}")
        if lost is not None:
            message += f"; then {lost.message}"
        return self.result("failed", message, points)

    def _judge_case(self, c, expected, entry, outcome, where):
        """None when the entry is right for this case, else a failed Result."""
        if "not_implemented" in entry:
            return self.wrong(f"{where}: your function raised NotImplementedError")
        if "error" in entry and isinstance(expected, _Raised):
            if entry["error"] in expected.names:
                return None
            return self.wrong(f"{where}: expected {expected!r}, your function raised "
                              f"{entry['error']}")
        problem = self._entry_problem(entry, outcome, where + ": ")
        if problem is not None:
            return problem
        got = decode(entry["value"])
        if isinstance(expected, _Raised):
            return self.wrong(f"{where}: expected {expected!r} (this input breaks a rule "
                              f"of the chapter), your function returned "
                              f"{compare.describe(got, 80)}")
        hint = self.compare(expected, got) if self.reference is not None else None
        if not hint and self.validate is not None:
            hint = self.validate(c, got)
        return self.wrong(f"{where}: {hint}") if hint else None


def _copy(value):
    import copy

    return copy.deepcopy(value)


@dataclass(frozen=True)
class Criterion:
    """One criterion of a written answer's rubric.

    Attributes
    ----------
    id : str
        A short name, used as the key of the instructor's marks (``"definition"``).
    points : float
        The most the criterion can earn.
    text : str
        What a full-marks answer does for this criterion.
    """

    id: str
    points: float
    text: str

    def as_dict(self):
        return {"criterion": self.id, "points": self.points, "text": self.text}


def _criteria(item_id, points, rubric):
    out = []
    for entry in rubric:
        criterion = entry if isinstance(entry, Criterion) else Criterion(*entry)
        if not isinstance(criterion.id, str) or not ID_PATTERN.match(criterion.id):
            raise ValueError(f"item {item_id!r}: rubric criterion {criterion.id!r} must be "
                             "lower-case letters, digits, hyphens and underscores")
        if isinstance(criterion.points, bool) or not isinstance(
                criterion.points, (int, float)) or criterion.points <= 0:
            raise ValueError(f"item {item_id!r}: criterion {criterion.id!r} must have "
                             "positive points")
        if not isinstance(criterion.text, str) or not criterion.text.strip():
            raise ValueError(f"item {item_id!r}: criterion {criterion.id!r} needs a text")
        if criterion.id in {c.id for c in out}:
            raise ValueError(f"item {item_id!r}: criterion {criterion.id!r} appears twice")
        out.append(criterion)
    total = sum(c.points for c in out)
    if out and abs(total - points) > 1e-9:
        raise ValueError(f"item {item_id!r}: the rubric's criteria add up to "
                         f"{format_points(total)} points, the item has "
                         f"{format_points(points)}")
    return tuple(out)


class ManualItem(Item):
    """A free-text answer in a markdown cell, graded by the instructor.

    The answer cell is a markdown cell whose nbgrader ``grade_id`` is the item id, with
    ``solution`` and ``grade`` true; its model answer sits between ``### BEGIN
    SOLUTION`` and ``### END SOLUTION`` in the solution notebook.

    Parameters
    ----------
    rubric : sequence of Criterion or of (id, points, text)
        The criteria the instructor marks; their points add up to the item's points.
    """

    kind = "manual"
    auto = False

    def __init__(self, item_id, points, notebook, *, rubric=(), **kw):
        super().__init__(item_id, points, notebook, **kw)
        self.rubric = _criteria(item_id, points, rubric)

    def request(self):
        return None

    def judge_text(self, text, score=None):
        """Judge the text of the answer cell, with an instructor's marks if there are any.

        ``text`` is None when the cell was not found. ``score`` is one of

        * a number: the points for the whole answer;
        * ``{"points": n, "feedback": "..."}``: the same, with feedback;
        * ``{"criteria": {criterion id: marks, ...}, "feedback": "..."}``: marks per
          rubric criterion (every criterion, each from 0 to its points); the item's
          points are their sum and the result lists them.
        """
        if text is None:
            return self.result("missing", f"no answer cell with grade_id {self.id!r} "
                                          "(was it deleted?)")
        body = text.strip()
        if not body or body == TEXT_STUB:
            return self.result("not-attempted", NOT_ATTEMPTED)
        if score is None:
            return Result(self.id, 0, self.points, "manual", "manual: needs grading")
        feedback, criteria = "", None
        if isinstance(score, dict):
            feedback = str(score.get("feedback", ""))
            if "criteria" in score:
                if "points" in score:
                    return self._bad_marks("give either points or criteria, not both")
                criteria, problem = self._marks(score["criteria"])
                if problem:
                    return self._bad_marks(problem)
                score = sum(c["points"] for c in criteria)
            else:
                score = score.get("points")
        if not _is_number(score) or not (0 <= score <= self.points):
            return self._bad_marks(f"manual score {score!r} is not a number from 0 to "
                                   f"{format_points(self.points)}")
        status = "passed" if score == self.points else "failed"
        return Result(self.id, float(score), self.points, status,
                      feedback or "graded by the instructor", criteria)

    def _bad_marks(self, problem):
        return Result(self.id, 0, self.points, "error", f"manual marks: {problem}")

    def _marks(self, marks):
        """Return (criteria list, None) or (None, problem)."""
        if not self.rubric:
            return None, f"item {self.id!r} has no rubric; give its points instead"
        if not isinstance(marks, dict):
            return None, "criteria must map criterion ids to marks"
        known = [c.id for c in self.rubric]
        unknown = [k for k in marks if k not in known]
        if unknown:
            return None, (f"unknown criterion {unknown[0]!r} (the rubric's criteria: "
                          f"{', '.join(known)})")
        missing = [k for k in known if k not in marks]
        if missing:
            return None, f"no marks for criterion {', '.join(map(repr, missing))}"
        out = []
        for c in self.rubric:
            value = marks[c.id]
            if not _is_number(value) or not (0 <= value <= c.points):
                return None, (f"criterion {c.id!r}: {value!r} is not a number from 0 to "
                              f"{format_points(c.points)}")
            out.append({"criterion": c.id, "points": float(value),
                        "max_points": c.points})
        return out, None

    def judge(self, outcome, *, hint=1):
        return Result(self.id, 0, self.points, "manual",
                      "written answer: your instructor grades it")


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and \
        value == value


# --------------------------------------------------------------------------- notebooks


class Notebook:
    """The items of one notebook, declared one method call per item.

    A plain object: declaring items changes nothing outside it. A catalogue module binds
    one to the name ``NOTEBOOK`` and :mod:`course.grading.registry` collects it.

    Parameters
    ----------
    name : str
        The notebook's stem: ``solutions/<name>.ipynb`` and ``exercises/<name>.ipynb``
        for an exercise, ``notebooks/<name>.ipynb`` for a lesson.
    kind : {"exercise", "lesson"}
        Whether the items are graded in an exercise notebook or tried in a lesson.

    Raises
    ------
    ValueError
        When an item repeats an id or an answer name already declared in this notebook.
    """

    KINDS = ("exercise", "lesson")

    def __init__(self, name, *, kind="exercise"):
        if not isinstance(name, str) or not name:
            raise ValueError(f"notebook name must be a non-empty string, got {name!r}")
        if kind not in self.KINDS:
            raise ValueError(f"notebook {name!r}: kind must be one of {self.KINDS}, "
                             f"got {kind!r}")
        self.name = name
        self.kind = kind
        self.items = []

    def __repr__(self):
        return f"<Notebook {self.name} ({self.kind}, {len(self.items)} items)>"

    def add(self, item):
        """Add a constructed item; ids and answer names are unique within the notebook."""
        if not isinstance(item, Item):
            raise TypeError(f"notebook {self.name!r}: add() takes an Item, got "
                            f"{type(item).__name__}")
        if item.notebook != self.name:
            raise ValueError(f"item {item.id!r} belongs to notebook {item.notebook!r}, "
                             f"not {self.name!r}")
        for other in self.items:
            if other.id == item.id:
                raise ValueError(f"duplicate item id {item.id!r} in notebook "
                                 f"{self.name!r}")
            if other.name == item.name:
                raise ValueError(f"items {other.id!r} and {item.id!r} both use the answer "
                                 f"name {item.name!r} in notebook {self.name!r}")
        item.notebook_kind = self.kind
        self.items.append(item)
        return item

    def value(self, item_id, points, *, expected, **kw):
        """A value answer (matrix, number, tuple, SymPy expression); see :class:`ValueItem`."""
        return self.add(ValueItem(item_id, points, self.name, expected=expected, **kw))

    def expression(self, item_id, points, *, expected, symbols=None, **kw):
        """A SymPy answer in λ (and γ): compared by simplifying the difference."""
        if symbols is None:
            def symbols():
                import sympy

                return (sympy.Symbol("lambda"), sympy.Symbol("gamma"))
        return self.add(ValueItem(item_id, points, self.name, expected=expected,
                                  symbols=symbols, **kw))

    def function(self, item_id, points, *, name, cases, reference=None, **kw):
        """A function the student writes; see :class:`FunctionItem`."""
        return self.add(FunctionItem(item_id, points, self.name, name=name, cases=cases,
                                     reference=reference, **kw))

    def choice(self, item_id, points, *, answer, options=None, **kw):
        """A multiple choice, or a classification when ``answer`` is a dict."""
        return self.add(ChoiceItem(item_id, points, self.name, answer=answer,
                                   options=options, **kw))

    def explorer(self, item_id, points, *, validate, **kw):
        """An answer read from an explorer's state; see :class:`ExplorerItem`."""
        return self.add(ExplorerItem(item_id, points, self.name, validate=validate, **kw))

    def manual(self, item_id, points, **kw):
        """A free-text answer graded by the instructor; see :class:`ManualItem`."""
        return self.add(ManualItem(item_id, points, self.name, **kw))
