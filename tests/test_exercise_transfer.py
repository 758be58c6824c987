"""No exercise repeats a lesson's try: exercise model answers against lesson model answers.

An exercise whose model answer is the code of a lesson's model answer (printed in the
lesson right above the try) measures copying, not learning. Each function of every
solution cell of ``solutions/`` is compared with each function of every lesson try's
model answer (``course.grading.feedback.model_answer`` of each lesson item of the registry,
which the lesson catalogues keep in ``MODEL_ANSWERS``, and any
``<details><summary>Model answer</summary>`` block still in ``notebooks/``), after a
normalisation that ignores what a copy would change: identifiers are renamed to positional
placeholders in the order they first appear, docstrings are dropped, and comments and
layout never reach the syntax tree.

Equality up to names misses a copy with one line rewritten, so a second check compares the
*shape* of the code: the sequence of syntax-node kinds of each normalised function, by
``difflib``'s ratio. Before the exercises were rewritten, six of the function items that
repeated a lesson's try scored 0.82 to 1.0 against it (de Casteljau, the B-spline point,
Cox-de Boor, the escape count, the moments, the Bernstein recursion), while the exercises
that ask for a new function (a slope instead of a value, a point and its tangent, another
power of z) stay at 0.75 or below. The bound ``NEAR_COPY`` sits between the two. It is a
net, not a proof: a repeat rewritten enough (the Hermite segment, de Boor) passes under
it, and value and classification items are not code; those were compared by hand.
"""

import ast
import difflib
import json
import pathlib
import re

import pytest

from course.grading.feedback import model_answer
from course.grading.registry import all_items

ROOT = pathlib.Path(__file__).resolve().parent.parent
FENCE = re.compile(r"```python\n(.*?)```", re.S)
NEAR_COPY = 0.8


class _Placeholders(ast.NodeTransformer):
    """Rename every identifier (names, arguments, functions) to v0, v1, ... by first use."""

    def __init__(self):
        self.names = {}

    def _rename(self, name):
        return self.names.setdefault(name, f"v{len(self.names)}")

    def visit_Name(self, node):
        return ast.copy_location(ast.Name(id=self._rename(node.id), ctx=node.ctx), node)

    def visit_arg(self, node):
        node.arg = self._rename(node.arg)
        node.annotation = None
        return node

    def _function(self, node):
        node.name = self._rename(node.name)
        body = node.body
        if body and isinstance(body[0], ast.Expr) and isinstance(
                getattr(body[0], "value", None), ast.Constant) and isinstance(
                body[0].value.value, str):
            body = body[1:] or [ast.Pass()]
        node.body = body
        node.returns = None
        self.generic_visit(node)
        return node

    visit_FunctionDef = _function
    visit_AsyncFunctionDef = _function


def _normalised_tree(function):
    return _Placeholders().visit(ast.parse(ast.unparse(function)))


def normalised(function):
    """The normalised dump of one function definition (an ``ast.FunctionDef``)."""
    return ast.dump(_normalised_tree(function), annotate_fields=False,
                    include_attributes=False)


def shape(function):
    """The kinds of the syntax nodes of the normalised function, in walking order."""
    return tuple(type(node).__name__ for node in ast.walk(_normalised_tree(function)))


def similarity(a, b):
    """How alike two shapes are, from 0 to 1 (``difflib.SequenceMatcher.ratio``)."""
    return difflib.SequenceMatcher(None, a, b, autojunk=False).ratio()


def _functions(source):
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return []
    return [node for node in tree.body if isinstance(node, ast.FunctionDef)]


def _cells(path):
    return json.loads(path.read_text(encoding="utf-8"))["cells"]


def _answer_functions(text):
    """The functions of a model answer: its ```python blocks, or the whole text if none."""
    return [f for block in (FENCE.findall(text) or [text]) for f in _functions(block)]


def lesson_answers():
    """(lesson, function name, normalised code, shape) for every lesson model answer."""
    out = []
    for item in all_items():
        text = model_answer(item) if item.notebook_kind == "lesson" else None
        if text is not None:
            out += [(item.notebook, f.name, normalised(f), shape(f))
                    for f in _answer_functions(text)]
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        for cell in _cells(path):
            text = "".join(cell["source"])
            if cell["cell_type"] == "markdown" and "Model answer" in text:
                out += [(path.stem, f.name, normalised(f), shape(f))
                        for block in FENCE.findall(text) for f in _functions(block)]
    return out


def exercise_answers():
    """(exercise, function name, normalised code) for every solution cell's function."""
    out = []
    for path in sorted((ROOT / "solutions").glob("*.ipynb")):
        for cell in _cells(path):
            meta = cell["metadata"].get("nbgrader", {})
            if cell["cell_type"] != "code" or not meta.get("solution"):
                continue
            out += [(path.stem, f.name, normalised(f), shape(f))
                    for f in _functions("".join(cell["source"]))]
    return out


def test_the_comparison_sees_the_lessons_and_the_exercises():
    lessons, exercises = lesson_answers(), exercise_answers()
    assert len({(nb, name) for nb, name, *_ in lessons}) >= 25
    # Every lesson with tries shows at least one function among its model answers.
    unseen = ({item.notebook for item in all_items() if item.notebook_kind == "lesson"}
              - {nb for nb, *_ in lessons})
    assert not unseen, f"no model answer of these lessons reaches the comparison: {unseen}"
    assert len({(nb, name) for nb, name, *_ in exercises}) >= 40


def test_a_renamed_copy_with_new_comments_is_caught_and_a_change_is_not():
    original = _functions('def curve_point(points, order, knots, lam):\n'
                          '    points = np.asarray(points, dtype=float)\n'
                          '    weights = [basis_value(i, order, knots, lam) '
                          'for i in range(len(points))]\n'
                          '    return np.array(weights) @ points\n')[0]
    copy = _functions('def bspline_point(P, d, t, x):\n'
                      '    """Eq. 7.16."""\n'
                      '    P = np.asarray(P, dtype=float)   # rows are points\n'
                      '    w = [basis_value(k, d, t, x) for k in range(len(P))]\n'
                      '    return np.array(w) @ P\n')[0]
    changed = _functions('def bspline_point(P, d, t, x):\n'
                         '    P = np.asarray(P, dtype=float)\n'
                         '    w = [basis_value(k, d, t, x) for k in range(len(P) - 1)]\n'
                         '    return np.array(w) @ P\n')[0]
    assert normalised(original) == normalised(copy)
    assert normalised(original) != normalised(changed)
    assert similarity(shape(original), shape(changed)) >= NEAR_COPY


def test_a_new_task_on_the_same_idea_is_not_a_near_copy():
    value = _functions('def bernstein(i, n, lam):\n'
                       '    return comb(n, i) * lam**i * (1 - lam) ** (n - i)\n')[0]
    slope = _functions('def slope(i, n, lam):\n'
                       '    def lower(j):\n'
                       '        if 0 <= j <= n - 1:\n'
                       '            return comb(n - 1, j) * lam**j * (1 - lam) ** (n - 1 - j)\n'
                       '        return 0.0\n'
                       '    return n * (lower(i - 1) - lower(i))\n')[0]
    assert similarity(shape(value), shape(slope)) < NEAR_COPY


EXERCISES = exercise_answers()


@pytest.mark.parametrize("exercise, name, code, form", EXERCISES,
                         ids=[f"{nb}:{name}" for nb, name, *_ in EXERCISES])
def test_no_exercise_model_answer_is_a_lesson_model_answer(exercise, name, code, form):
    lessons = lesson_answers()
    same = [f"{lesson}: {other}" for lesson, other, lesson_code, _ in lessons
            if lesson_code == code]
    assert not same, (f"{exercise}: {name} is the model answer of {', '.join(same)} up to "
                      "names: ask what the lesson's try does not")
    near = [f"{lesson}: {other} ({similarity(form, lesson_form):.2f})"
            for lesson, other, _, lesson_form in lessons
            if similarity(form, lesson_form) >= NEAR_COPY]
    assert not near, f"{exercise}: {name} is nearly the model answer of {', '.join(near)}"
