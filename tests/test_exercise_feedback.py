"""Feedback on the exercises: it names the mistake, and it never gives a value answer away.

* Every plausible wrong answer of ``tests/exercise_wrong_answers.py`` gets a message of its
  own that names its misconception (one of the item's :class:`Misconception` messages),
  not a generic "got X, expected Y".
* No feedback text of a value, tuple or classification item (its hints, and the message of
  every wrong answer at every hint level) contains the expected value in any of its
  printed forms. Function items may show the first failing input and its expected output,
  as a unit test would.
* Hints go from the idea to the step: every auto item has a conceptual first hint and a
  more concrete second one, and the second is not the first one repeated.
"""

import pathlib
import re
import sys
import unicodedata

import numpy as np
import pytest
import sympy

from course.grading.feedback import evaluate
from course.grading.misconceptions import diagnosed_messages
from course.grading.registry import all_items, get_item

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from exercise_wrong_answers import WRONG

NOTEBOOKS = ["01-definitions", "02-natural-splines", "03-hermite", "04-bezier-curves",
             "05-bezier-surfaces", "06-bsplines", "07-fractals", "08-review",
             "09-joins-and-smoothness", "10-bspline-algorithms-and-nurbs", "11-surfaces",
             "12-interrogation-and-more-splines"]


def _auto_items():
    return [item for item in all_items() if item.notebook in NOTEBOOKS
            and item.notebook_kind == "exercise" and item.auto]


def _fold(text):
    plain = "".join(ch for ch in unicodedata.normalize("NFKD", str(text))
                    if not unicodedata.combining(ch))
    return " ".join(plain.split()).casefold()


# --------------------------------------------------------------------------- misconceptions


def test_every_auto_item_recognises_three_misconceptions():
    thin = {item.id: len(diagnosed_messages(item)) for item in _auto_items()
            if len(diagnosed_messages(item)) < 3}
    assert not thin, f"items that recognise fewer than three typical mistakes: {thin}"


@pytest.mark.parametrize("item_id", sorted(WRONG))
def test_each_wrong_answer_gets_its_own_message_naming_the_mistake(item_id):
    item = get_item(item_id)
    known = diagnosed_messages(item)
    seen = {}
    for index, answer in enumerate(WRONG[item_id]):
        result = evaluate(item, answer)
        assert result.status == "failed", (index, result.line)
        named = [m for m in known if m in result.message]
        assert named, (f"{item_id} wrong answer {index} gets no diagnosis: "
                       f"{result.message}")
        assert "expected" not in named[0] and " got " not in named[0]
        assert named[0] not in seen, (f"{item_id}: wrong answers {seen.get(named[0])} and "
                                      f"{index} get the same message: {named[0]}")
        seen[named[0]] = index


def test_teach_names_the_mistake_that_explains_most_of_a_function_answer():
    from course.grading.items import Notebook, case
    from course.grading.misconceptions import Misconception, teach

    item = Notebook("test-misconceptions").function(
        "test-misconceptions-double", 1, name="double", reference=lambda x: 2 * x,
        cases=lambda rng: [case(0), case(1), case(2), case(3)])
    teach(item,
          Misconception("squared: the first failing input agrees, the others do not",
                        model=lambda x: x * x),
          Misconception("added one: it agrees wherever the answer is wrong",
                        model=lambda x: 2 * x + 1),
          Misconception("a type, not a value", raises="TypeError"))
    assert evaluate(item, lambda x: 2 * x).passed                    # a right answer stays right
    plus_one = evaluate(item, lambda x: 2 * x + 1)
    assert "added one" in plus_one.message and "double(0)" in plus_one.message
    # x*x is right at 0 and 2 and wrong at 1 and 3, where only the squared model agrees
    squared = evaluate(item, lambda x: x * x)
    assert "squared" in squared.message and "double(1)" in squared.message
    assert "a type" in evaluate(item, lambda x: None + 1).message
    assert "got" in evaluate(item, lambda x: 3 * x + 5).message      # no match: generic


def test_teach_on_a_value_item_keeps_the_generic_hint_for_an_unknown_mistake():
    from course.grading.items import Notebook
    from course.grading.misconceptions import Misconception, entry, teach

    item = teach(Notebook("test-misconceptions").value(
        "test-misconceptions-pair", 1, expected=lambda: (3, 4)),
        Misconception("the first count is the number of points", when=entry(0, lambda v: v == 4)),
        Misconception("swapped", model=(4, 3)))
    assert evaluate(item, (3, 4)).passed
    assert evaluate(item, (4, 3)).message.startswith("the first count")   # the first that fits
    assert evaluate(item, (4, 4)).message.startswith("the first count")
    assert "not right" in evaluate(item, (3, 5)).message


# --------------------------------------------------------------------------- no leaks


def _number_forms(x):
    x = float(x)
    forms = {repr(x), f"{x:g}", f"{x:.3g}", f"{x:.4g}", f"{x:.6g}", f"{x:.3f}", f"{x:.2f}"}
    if x == int(x):
        forms.add(str(int(x)))
    return forms


def printed_forms(value):
    """The texts in which feedback could show ``value``: (substrings, numbers as regexes)."""
    texts, numbers = set(), set()
    if isinstance(value, str):
        texts.add(value)
    elif isinstance(value, dict):
        texts |= {repr(value), str(value)}
        for key, cls in value.items():
            texts |= {f"{key!r}: {cls!r}", f"{key}: {cls}", f"{key} -> {cls}",
                      f"{key} = {cls}", f"{key} is {cls}", f"{key} is an {cls}",
                      f"{key} is a {cls}"}
    elif isinstance(value, (set, frozenset)):
        items = sorted(map(str, value))
        texts |= {repr(value), str(value), ", ".join(items), " and ".join(items)}
        if len(items) == 1:
            texts.add(items[0])
    elif isinstance(value, sympy.Basic):
        for form in (value, sympy.expand(value), sympy.factor(value)):
            texts |= {str(form), sympy.sstr(form)}
    elif isinstance(value, (tuple, list, np.ndarray)):
        array = np.asarray(value, dtype=object)
        texts |= {repr(value), str(value)}
        if all(isinstance(v, (int, float, np.number)) for v in array.ravel()):
            flat = [float(v) for v in array.ravel()]
            if array.ndim == 0 or len(flat) == 1:
                numbers |= _number_forms(flat[0])
            else:
                for fmt in ("{:g}", "{:.3g}", "{:.4g}", "{!r}"):
                    texts |= {sep.join(fmt.format(v if v != int(v) else int(v)) for v in
                                       flat) for sep in (", ", " ", ",")}
                texts.add(np.array2string(np.asarray(value, dtype=float), separator=", "))
        else:   # symbolic entries: each one is an answer of its own
            for v in array.ravel():
                texts |= printed_forms(v)[0]
    elif isinstance(value, (int, float, np.number)):
        numbers |= _number_forms(value)
    return texts, numbers


def _leaks(text, value):
    # A list of every option (for an answer outside them) shows the answer among the others.
    text = text.split("is not one of the options:")[0]
    texts, numbers = printed_forms(value)
    folded = _fold(text)
    found = [t for t in texts if len(_fold(t)) > 1 and _fold(t) in folded]
    found += [n for n in numbers
              if re.search(rf"(?<![\w.]){re.escape(n)}(?![\w]|\.\d)", text)]
    return found


def _value_items():
    return [item for item in _auto_items() if item.kind in ("value", "choice")]


@pytest.mark.parametrize("item_id", sorted(item.id for item in _value_items()))
def test_no_feedback_text_contains_the_expected_value(item_id):
    item = get_item(item_id)
    expected = item.expected
    texts = list(item.hints) + diagnosed_messages(item)
    for answer in WRONG.get(item_id, []):
        for level in range(1, len(item.hints) + 1):
            texts.append(evaluate(item, answer, hint=level).message)
    for text in texts:
        assert not _leaks(text, expected), (f"{item_id}: feedback shows the answer "
                                            f"({_leaks(text, expected)}): {text}")


def test_the_leak_check_finds_a_value_in_its_printed_forms():
    assert _leaks("the counts are (2, 1, 0, 5, 3, 2) here", (2, 1, 0, 5, 3, 2))
    assert _leaks("try 2, 1, 0, 5, 3, 2", (2, 1, 0, 5, 3, 2))
    assert _leaks("the weight is 0.7071", 0.7071067811865476)
    assert _leaks("Hermite spline is interpolating", {"Hermite spline": "interpolating"})
    assert _leaks("it is 3*lambda*(1 - lambda)**2", 3 * sympy.Symbol("lambda") * (
        1 - sympy.Symbol("lambda")) ** 2)
    assert not _leaks("an order-2 piece", 2.5)
    assert not _leaks("x is not one of the options: 'a', 'b'", "b")


# --------------------------------------------------------------------------- hints


@pytest.mark.parametrize("item_id", sorted(item.id for item in _auto_items()))
def test_hints_go_from_the_idea_to_the_step(item_id):
    item = get_item(item_id)
    assert len(item.hints) >= 2, f"{item_id} needs a conceptual and a concrete hint"
    first, second = item.hints[0], item.hints[1]
    assert _fold(first) != _fold(second) and _fold(first) not in _fold(second)
