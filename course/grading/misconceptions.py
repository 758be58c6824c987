"""Feedback that names the mistake: typical wrong answers recognised by an item.

A generic "got X, expected Y" tells a student *that* an answer is wrong, not *why*. A
:class:`Misconception` describes one typical mistake in the chapter's terms (the closed base
case of eq. 7.17, the degree taken as the number of points, M_H transposed ...) together
with a way to recognise it:

* ``model``: the mistake itself, made on purpose. For a function item, a function with the
  item's signature that makes the mistake; for a value or choice item, the wrong value (or a
  function of no arguments returning it). An answer that agrees with the model, by the
  item's own comparison and tolerances, has made that mistake.
* ``when``: a predicate on the student's value (``when(got)``; for a function item, on one
  call's result) for mistakes that a single model cannot describe (a tuple whose third
  entry is off, whatever the others are; an array where a tuple was asked for).
* ``raises``: the name of an exception (``"ZeroDivisionError"``) that the mistake causes.

:func:`teach` attaches misconceptions to an item of :mod:`course.grading.items`: a wrong
answer that matches one gets its message instead of the generic comparison. For a function
item the misconception that explains most of the answer's results is named, at the first
input that fails, as a unit test would; for a value item
it never contains the expected value. Everything else about the item (points, hints,
statuses) is unchanged, and an answer that matches no misconception gets the item's
generic message. (``teach`` sets the comparison, and for a function item the per-case
judgement, on the item object itself; the item classes are not changed.)

The models run in the grader's process on the item's own inputs, only for an answer that
is wrong, never in a student's process.
"""

import contextvars
import copy
import unicodedata
import warnings

import numpy as np

from course.grading.sandbox import decode

__all__ = ["Misconception", "chose", "diagnosed_messages", "entry", "filed_as", "includes",
           "item_of", "lacks", "teach"]


class Misconception:
    """One typical wrong answer and what it shows about the student's reasoning.

    Parameters
    ----------
    message : str
        What the mistake is, in the chapter's terms (not the expected value).
    model : callable or object, optional
        The mistake made on purpose (see the module docstring).
    when : callable, optional
        ``when(got) -> bool`` for value items.
    raises : str, optional
        An exception name the mistake raises (function items).
    """

    def __init__(self, message, *, model=None, when=None, raises=None):
        if not isinstance(message, str) or not message.strip():
            raise TypeError("a misconception needs a message (what the mistake is)")
        if model is None and when is None and raises is None:
            raise ValueError(f"misconception {message[:40]!r}...: give a model, a when "
                             "predicate or the exception it raises")
        self.message = message
        self.model = model
        self.when = when
        self.raises = raises

    def __repr__(self):
        return f"<Misconception {self.message[:50]!r}>"

    def matches_value(self, compare, got):
        """Whether a value answer ``got`` shows this mistake (``compare`` is the item's)."""
        if self.when is not None:
            try:
                if self.when(got):
                    return True
            except Exception:   # a predicate that cannot read the answer does not match
                pass
        if self.model is None:
            return False
        wrong = self.model() if callable(self.model) else self.model
        try:
            return not compare(wrong, got)
        except Exception:
            return False

    def matches_case(self, compare, case, entry):
        """Whether one function call's entry shows this mistake on ``case``."""
        if "error" in entry:
            return self.raises is not None and entry["error"] == self.raises
        if "value" not in entry:
            return False
        if self.when is not None:
            try:
                if self.when(decode(entry["value"])):
                    return True
            except Exception:
                pass
        if self.model is None:
            return False
        try:
            # a model of a mistake may divide by zero where the mistake does: that is its
            # answer, not a warning for whoever runs the grader
            with np.errstate(all="ignore"), warnings.catch_warnings():
                warnings.simplefilter("ignore")
                wrong = self.model(*copy.deepcopy(case.args), **copy.deepcopy(case.kwargs))
        except Exception:
            return False
        try:
            return not compare(wrong, decode(entry["value"]))
        except Exception:
            return False


def _fold(text):
    """Case, accents, spaces, hyphens and underscores folded, as choice answers are."""
    plain = "".join(ch for ch in unicodedata.normalize("NFKD", str(text))
                    if not unicodedata.combining(ch))
    return " ".join(plain.replace("_", " ").replace("-", " ").split()).casefold()


def filed_as(thing, wrong_class):
    """A ``when`` predicate: a classification dict that files ``thing`` as ``wrong_class``."""
    def when(got):
        if not isinstance(got, dict):
            return False
        folded = {_fold(k): _fold(v) for k, v in got.items() if isinstance(v, str)}
        return folded.get(_fold(thing)) == _fold(wrong_class)
    return when


def _choices(got):
    if isinstance(got, str):
        return {_fold(got)}
    if isinstance(got, (set, frozenset, list, tuple)):
        return {_fold(x) for x in got if isinstance(x, str)}
    return None


def includes(option):
    """A ``when`` predicate: a choose-all-that-apply answer that picked ``option``."""
    def when(got):
        chosen = _choices(got)
        return chosen is not None and _fold(option) in chosen
    return when


def lacks(option):
    """A ``when`` predicate: a choose-all-that-apply answer that left ``option`` out."""
    def when(got):
        chosen = _choices(got)
        return chosen is not None and _fold(option) not in chosen
    return when


def chose(option):
    """A ``when`` predicate: a single-choice answer that is ``option``."""
    return lambda got: isinstance(got, str) and _fold(got) == _fold(option)


def entry(index, test):
    """A ``when`` predicate on entry ``index`` of a tuple answer: ``test(value)``."""
    def when(got):
        return isinstance(got, (tuple, list)) and len(got) > index and bool(test(got[index]))
    return when


def item_of(notebook, item_id):
    """The item ``item_id`` declared on ``notebook`` (to teach it after its declaration)."""
    for item in notebook.items:
        if item.id == item_id:
            return item
    raise KeyError(f"notebook {notebook.name!r} has no item {item_id!r}")


def teach(item, *misconceptions):
    """Let ``item`` recognise ``misconceptions`` in a wrong answer; return the item.

    A value or choice item's comparison returns the message of the first misconception the
    answer matches. A function item's first failing case carries it, after the input. The
    misconceptions are kept in ``item.misconceptions``.
    """
    for m in misconceptions:
        if not isinstance(m, Misconception):
            raise TypeError(f"item {item.id!r}: teach() takes Misconception objects, got "
                            f"{type(m).__name__}")
    item.misconceptions = tuple(getattr(item, "misconceptions", ())) + tuple(misconceptions)
    if item.kind == "function":
        _teach_function(item)
    else:
        _teach_value(item)
    return item


def _teach_value(item):
    base = type(item).compare.__get__(item)

    def compare(expected, got):
        hint = base(expected, got)
        if not hint:
            return hint
        for m in item.misconceptions:
            if m.matches_value(base, got):
                return m.message
        return hint

    item.compare = compare


#: The judgement of a function answer in progress (one at a time per thread or task): its
#: outcome, and once a case fails, the misconceptions ranked for it.
_JUDGING = contextvars.ContextVar("judging_function_answer", default=None)


def _teach_function(item):
    """Wrap the item's per-case judgement (on this item only, not its class)."""
    judge = type(item)._judge.__get__(item)
    judge_case = type(item)._judge_case.__get__(item)
    base = type(item).compare.__get__(item)

    def ranked(outcome):
        """The misconceptions ordered by how many of the answer's calls they explain."""
        entries = outcome.get("entries", []) if isinstance(outcome, dict) else []
        scores = []
        for order, m in enumerate(item.misconceptions):
            hits = sum(m.matches_case(base, c, e) for c, e in zip(item.cases, entries))
            scores.append((-hits, order, m))
        return tuple(m for hits, _, m in sorted(scores, key=lambda s: s[:2]) if hits < 0)

    def diagnosed_judge(outcome):
        token = _JUDGING.set({"outcome": outcome, "ranked": None})
        try:
            return judge(outcome)
        finally:
            _JUDGING.reset(token)

    def diagnosed_case(c, expected, entry, outcome, where):
        verdict = judge_case(c, expected, entry, outcome, where)
        judging = _JUDGING.get()
        if verdict is None or verdict.status != "failed" or judging is None:
            return verdict
        if judging["ranked"] is None:   # only a wrong answer pays for running the models
            judging["ranked"] = ranked(judging["outcome"])
        for m in judging["ranked"]:
            if m.matches_case(base, c, entry):
                return item.wrong(f"{where}: {m.message}")
        return verdict

    item._judge = diagnosed_judge
    item._judge_case = diagnosed_case


def diagnosed_messages(item):
    """The messages of ``item``'s misconceptions, in the order they are tried."""
    return [m.message for m in getattr(item, "misconceptions", ())]
