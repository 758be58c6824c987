"""The lesson notebooks as a set: sections, key words, structure, outputs, links.

These tests read the committed ``notebooks/*.ipynb`` files; they do not run them (nbval does,
through ``pytest notebooks/``). They check what the issue asks of the set as a whole:

* the lessons exist under their expected names;
* every section number of the chapter (7.0 ... 7.8) and every key word of 7.7 appears in the
  Markdown text of some lesson;
* every lesson opens with its learning goals and ends with "Check your understanding", and
  carries slide metadata on every cell, with its set-up (imports) cell skipped;
* no lesson is committed with outputs or execution counts, except the ``# NBVAL_CHECK_OUTPUT``
  cells, which must carry a text output and an execution count;
* relative links between notebooks (and to exercises/) resolve to files that exist;
* a lesson that writes one of the library's algorithms out compares it with ``course``.
"""

import json
import pathlib
import re

import nbformat
import pytest

from course.notebook_tools import is_checked, unstripped_cells

ROOT = pathlib.Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"

#: The lessons, in reading order.
EXPECTED = [
    "00-start-here.ipynb",
    "01-splines-and-definitions.ipynb",
    "02-natural-splines.ipynb",
    "03-hermite-splines.ipynb",
    "04-bezier-curves.ipynb",
    "05-bezier-properties.ipynb",
    "06-bezier-surfaces.ipynb",
    "07-b-splines.ipynb",
    "08-b-spline-properties.ipynb",
    "09-joins-and-smoothness.ipynb",           # beyond the chapter (joins, curvature)
    # beyond the chapter (arc length, frames, crossings)
    "10-arc-length-frames-and-intersections.ipynb",
    "11-bspline-algorithms.ipynb",            # beyond the chapter
    "12-nurbs-and-conics.ipynb",              # beyond the chapter
    "13-fractals.ipynb",
    "14-fractal-dimension-and-zoom.ipynb",
    "15-review.ipynb",
    "16-surfaces-bspline-nurbs.ipynb",        # beyond the chapter (surfaces)
    # beyond the chapter (curve interrogation, more splines)
    "17-interrogating-a-curve.ipynb",
    "18-subdivision-and-more-splines.ipynb",  # beyond the chapter (subdivision, more splines)
]

#: Every numbered section of the chapter's table of contents.
SECTIONS = ["7.0", "7.1", "7.2", "7.2.1", "7.3", "7.3.1", "7.3.2", "7.4", "7.4.1", "7.4.2",
            "7.4.3", "7.5", "7.5.1", "7.5.2", "7.6", "7.6.1", "7.7", "7.8"]

#: The key words of section 7.7, as the chapter spells them.
KEY_WORDS = ["Approximating Curve", "Bezier Curve", "Bezier Surface", "Control Graph",
             "Cubic Spline", "Fractals", "Interpolating Curve", "Natural Spline", "Spline"]

#: The values nbconvert's slides exporter understands.
SLIDE_TYPES = {"slide", "subslide", "fragment", "skip", "notes", "-"}

CHECK_MARKER = "# NBVAL_CHECK_OUTPUT"


def _source(cell):
    source = cell.get("source", "")
    return "".join(source) if isinstance(source, list) else source


def _read(name):
    return nbformat.read(NOTEBOOKS / name, as_version=4)


def _present():
    return [name for name in EXPECTED if (NOTEBOOKS / name).exists()]


def _markdown(notebook):
    return "\n\n".join(_source(c) for c in notebook.cells if c.cell_type == "markdown")


def _all_markdown():
    return {name: _markdown(_read(name)) for name in _present()}


def _headings(notebook):
    """(cell index, level, text) of every Markdown heading line."""
    found = []
    for index, cell in enumerate(notebook.cells):
        if cell.cell_type != "markdown":
            continue
        for line in _source(cell).splitlines():
            match = re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
            if match:
                found.append((index, len(match.group(1)), match.group(2)))
    return found


# ----------------------------------------------------------------------- the set


def test_all_lessons_exist():
    missing = [name for name in EXPECTED if not (NOTEBOOKS / name).exists()]
    assert not missing, f"missing lesson notebooks: {missing}"


def test_no_unexpected_lesson_names():
    # a misspelt file name would otherwise hide beside the expected one
    extra = sorted(p.name for p in NOTEBOOKS.glob("*.ipynb") if p.name not in EXPECTED)
    assert not extra, f"notebooks/ holds files outside the expected set: {extra}"


def _without_equation_references(text):
    """Drop math and equation references, so that 'eq. 7.8' does not count as section 7.8."""
    text = re.sub(r"\$\$.*?\$\$", " ", text, flags=re.S)
    text = re.sub(r"\$[^$\n]*\$", " ", text)
    reference = r"7\.\d+(?:\.\d+)?"
    series = rf"{reference}(?:\s*(?:[–—-]|,|and|to|or)\s*{reference})*"
    return re.sub(rf"\b(?:eqs?\.?|equations?)\s*\(?{series}\)?", " ", text, flags=re.I)


def _mentions_section(text, number):
    # "7.2" must not be matched inside "7.2.1", "17.2" or "7.25"
    pattern = rf"(?<![\d.]){re.escape(number)}(?!\d|\.\d)"
    return re.search(pattern, text) is not None


def test_section_matcher_is_exact():
    assert _mentions_section("see 7.2.", "7.2")
    assert not _mentions_section("see 7.2.1", "7.2")
    assert _mentions_section("see 7.2.1", "7.2.1")
    assert _mentions_section("by eq. 7.8", "7.8")  # the raw text matches ...
    assert not _mentions_section(_without_equation_references("by eq. 7.8"), "7.8")  # ... not this
    assert not _mentions_section(_without_equation_references("eq. 7.1–7.2 hold"), "7.2")
    assert not _mentions_section(_without_equation_references("$$x \\qquad (7.3)$$"), "7.3")
    assert _mentions_section(_without_equation_references("## 7.3 Spline interpolation"), "7.3")


@pytest.mark.parametrize("number", SECTIONS)
def test_every_section_number_is_taught(number):
    texts = {name: _without_equation_references(text) for name, text in _all_markdown().items()}
    where = [name for name, text in texts.items() if _mentions_section(text, number)]
    assert where, (f"section {number} appears in no lesson's Markdown (outside equation "
                   f"references); lessons present: {sorted(texts)}")


def _normalise(text):
    text = text.lower().replace("é", "e").replace("è", "e")
    text = re.sub(r"</?(?:b|strong|em|i)>|\*\*|__", "", text)  # bold or italic markup
    return re.sub(r"\s+", " ", text)


@pytest.mark.parametrize("word", KEY_WORDS)
def test_every_key_word_appears(word):
    texts = {name: _normalise(text) for name, text in _all_markdown().items()}
    where = [name for name, text in texts.items() if _normalise(word) in text]
    assert where, f"the key word {word!r} of 7.7 appears in no lesson's Markdown"


# --------------------------------------------------------------- each notebook


def _lesson_params():
    return [pytest.param(name, id=name.split("-")[0]) for name in EXPECTED]


def _require(name):
    if not (NOTEBOOKS / name).exists():
        pytest.fail(f"{name} does not exist yet")
    return _read(name)


@pytest.mark.parametrize("name", _lesson_params())
def test_is_valid_nbformat_4_with_python_kernel(name):
    notebook = _require(name)
    nbformat.validate(notebook)
    assert notebook.nbformat == 4
    assert notebook.metadata.get("kernelspec", {}).get("name") == "python3"


@pytest.mark.parametrize("name", _lesson_params())
def test_opens_with_title_and_learning_goals(name):
    notebook = _require(name)
    first = notebook.cells[0]
    assert first.cell_type == "markdown", "the first cell must be the Markdown title"
    lines = [line for line in _source(first).splitlines() if line.strip()]
    # a lesson beyond the chapter says so in its title instead of a section number
    assert re.match(r"^# (7\.\d|Beyond the chapter)", lines[0]), (
        f"the first line must be '# 7.x Title' (or '# Beyond the chapter: ...'), got {lines[0]!r}")
    headings = _headings(notebook)
    goals = [h for h in headings if h[2].strip().lower() == "learning goals"]
    assert goals, "no '## Learning goals' section"
    assert goals[0][0] == 0, "the learning goals belong in the first cell, under the title"


@pytest.mark.parametrize("name", _lesson_params())
def test_ends_with_check_your_understanding(name):
    notebook = _require(name)
    sections = [h for h in _headings(notebook) if h[1] == 2]
    assert sections, "no '##' sections"
    titles = [h[2].strip().lower() for h in sections]
    assert "check your understanding" in titles, "no '## Check your understanding' section"
    assert titles[-1] == "check your understanding", (
        f"'Check your understanding' must be the last section; the last is {sections[-1][2]!r}")
    index = sections[-1][0]
    text = "\n".join(_source(c) for c in notebook.cells[index:] if c.cell_type == "markdown")
    assert "<details>" in text and "Answer" in text, "the answers belong in <details> blocks"


@pytest.mark.parametrize("name", _lesson_params())
def test_slide_metadata_on_every_cell(name):
    notebook = _require(name)
    bad = []
    for index, cell in enumerate(notebook.cells):
        kind = cell.metadata.get("slideshow", {}).get("slide_type")
        if kind not in SLIDE_TYPES:
            bad.append((index, kind))
    assert not bad, f"cells without a valid slideshow.slide_type (index, value): {bad}"
    assert notebook.cells[0].metadata["slideshow"]["slide_type"] == "slide"


@pytest.mark.parametrize("name", _lesson_params())
def test_section_starts_are_slides(name):
    notebook = _require(name)
    starts = sorted({index for index, level, _ in _headings(notebook) if level <= 2})
    wrong = [(index, notebook.cells[index].metadata["slideshow"]["slide_type"])
             for index in starts
             if notebook.cells[index].metadata.get("slideshow", {}).get("slide_type") != "slide"]
    assert not wrong, f"cells opening a '#'/'##' section must be 'slide' (index, type): {wrong}"


@pytest.mark.parametrize("name", _lesson_params())
def test_setup_cell_is_skipped(name):
    notebook = _require(name)
    code = [(i, c) for i, c in enumerate(notebook.cells) if c.cell_type == "code"]
    imports = [(i, c) for i, c in code if re.search(r"^\s*(?:import|from)\s+\S", _source(c), re.M)]
    assert imports, "no set-up cell with the imports"
    index, cell = imports[0]
    assert cell.metadata["slideshow"]["slide_type"] == "skip", (
        f"the set-up (imports) cell {index} must have slide_type 'skip'")
    assert re.search(r"^\s*(?:import\s+course|from\s+course[.\s])", _source(cell), re.M), (
        "the set-up cell must import course")


@pytest.mark.parametrize("name", _lesson_params())
def test_outputs_stripped_except_checked_cells(name):
    notebook = _require(name)
    left = unstripped_cells(notebook)
    assert not left, (f"cells {left} carry outputs or execution counts but are not "
                      f"{CHECK_MARKER} cells; run python -m course strip-outputs --execute")
    assert "widgets" not in notebook.metadata, "widget state must not be committed"


@pytest.mark.parametrize("name", _lesson_params())
def test_checked_cells_carry_text_output_and_count(name):
    notebook = _require(name)
    for index, cell in enumerate(notebook.cells):
        if not is_checked(cell):
            continue
        assert _source(cell).startswith(CHECK_MARKER), (
            f"cell {index}: the marker must be the first line")
        assert cell.execution_count is not None, f"cell {index}: checked but no execution count"
        assert cell.outputs, f"cell {index}: checked but no stored output"
        for output in cell.outputs:
            assert output.output_type != "error", f"cell {index}: the stored output is an error"
            data = output.get("data", {})
            assert not any(key.startswith("image/") for key in data), (
                f"cell {index}: a checked cell must give text, not a figure")
            text = json.dumps(output)
            assert not re.search(r"at 0x[0-9a-f]+", text), (
                f"cell {index}: the output holds a memory address, which changes every run")


def test_the_set_has_checked_cells_for_the_printed_results():
    # the matrix of 7.8 / M_H, the Bernstein polynomials, a Cox-de Boor basis, a dimension
    counts = {name: sum(is_checked(c) for c in _read(name).cells) for name in _present()}
    assert sum(counts.values()) >= 4, f"checked cells per lesson: {counts}"
    for name in ("07-b-splines.ipynb", "14-fractal-dimension-and-zoom.ipynb"):
        if name in counts:
            assert counts[name] >= 1, f"{name} must check its printed result"


# -------------------------------------------------------------------------- links

_LINK = re.compile(r"\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
_HREF = re.compile(r"""href\s*=\s*["']([^"']+)["']""")


def _relative_targets(text):
    targets = _LINK.findall(text) + _HREF.findall(text)
    keep = []
    for target in targets:
        if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) or target.startswith("#"):
            continue  # http:, mailto:, attachment:, an anchor in the same notebook
        keep.append(target.split("#", 1)[0])
    return keep


def test_link_parser():
    text = ("[a](./01-x.ipynb) [b](../exercises/06-y.ipynb#part) [c](https://e.org/z.ipynb) "
            "[d](#goals) <a href='./02-z.ipynb'>e</a>")
    assert _relative_targets(text) == ["./01-x.ipynb", "../exercises/06-y.ipynb", "./02-z.ipynb"]


@pytest.mark.parametrize("name", _lesson_params())
def test_relative_links_resolve(name):
    notebook = _require(name)
    broken = []
    for target in _relative_targets(_markdown(notebook)):
        if not target:
            continue
        if not (NOTEBOOKS / target).resolve().exists():
            broken.append(target)
    assert not broken, f"relative links to files that do not exist: {broken}"


def test_review_links_every_key_word_to_a_lesson():
    notebook = _require("15-review.ipynb")
    rows = [line for line in _markdown(notebook).splitlines() if line.startswith("|")]
    for word in KEY_WORDS:
        row = [r for r in rows if _normalise(word) in _normalise(r.split("|")[1])]
        assert row, f"15-review has no glossary row for {word!r}"
        assert re.search(r"\]\(\./\d\d-[^)]+\.ipynb\)", row[0]), (
            f"the glossary row of {word!r} links to no lesson")


def test_review_lists_every_sample_question():
    text = _markdown(_require("15-review.ipynb"))
    missing = [f"7.8.{k}" for k in range(1, 12) if not _mentions_section(text, f"7.8.{k}")]
    assert not missing, f"15-review does not list the sample questions {missing}"


# ------------------------------------------- notebooks import, never re-define

_SECTION_MODULES = ["natural", "hermite", "bezier", "bspline", "fractals"]
_GENERIC = {"curve", "curves", "basis", "spline", "splines", "points", "point", "value",
            "values", "derivative", "from", "with", "check", "mesh", "split", "surface"}
_COMPARISON = re.compile(r"np\.(?:allclose|isclose|array_equal|testing)|==|\bassert\b|"
                         r"\.equals\(|sp\.simplify\(|\bsimplify\(|\bcheck\(")


def _snake(name):
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", name).lower()


def _library_algorithms():
    """Distinctive word sets of the public functions, classes and methods of course."""
    import importlib
    import inspect

    words = {}
    for module_name in _SECTION_MODULES:
        module = importlib.import_module(f"course.{module_name}")
        for attr, obj in vars(module).items():
            if attr.startswith("_") or not callable(obj):
                continue
            if getattr(obj, "__module__", "").split(".")[0] != "course":
                continue
            names = [attr]
            if inspect.isclass(obj):
                names += [m for m in vars(obj) if not m.startswith("_")
                          and callable(getattr(obj, m))]
            for name in names:
                key = frozenset(w for w in _snake(name).split("_") if len(w) >= 4) - _GENERIC
                if key:
                    words[key] = name
    return words


def _named_like(function, algorithms):
    tokens = set(_snake(function).split("_"))
    return [name for key, name in algorithms.items() if key <= tokens]


def test_named_like_heuristic():
    algorithms = _library_algorithms()
    assert _named_like("my_casteljau", algorithms)
    assert _named_like("chapter_cox_de_boor", algorithms)
    assert not _named_like("piece_at", algorithms)


def _function_definitions(source):
    """(name, text after the end of its definition) for each top-level def in a code cell."""
    import ast

    lines = source.splitlines()
    python = "\n".join("" if re.match(r"^\s*[%!]", line) else line for line in lines)
    try:
        tree = ast.parse(python)
    except SyntaxError:
        return []
    return [(node.name, "\n".join(lines[node.end_lineno:]))
            for node in tree.body if isinstance(node, ast.FunctionDef)]


def _compared(function, texts):
    # compared when called in a comparison, or handed to check() (a graded try)
    return any((re.search(rf"\b{function}\(", text) and _COMPARISON.search(text))
               or re.search(rf"\bcheck\([^)]*\b{function}\b", text) for text in texts)


def test_comparison_heuristic():
    cell = "def my_casteljau(P, t):\n    if t == 0:\n        return my_casteljau(P, 1)\n"
    [(name, rest)] = _function_definitions(cell)
    assert name == "my_casteljau" and not _compared(name, [rest])  # its own body does not count
    assert _compared(name, [rest, "np.allclose(my_casteljau(P, 0.3), BezierCurve(P)(0.3))"])


@pytest.mark.parametrize("name", _lesson_params())
def test_rewritten_algorithms_are_compared_with_course(name):
    """A heuristic: a function named like one of the library's algorithms must be called in a
    comparison (np.allclose, ==, assert ...) after its definition, in its own cell or one of
    the next three code cells."""
    notebook = _require(name)
    algorithms = _library_algorithms()
    code = [_source(c) for c in notebook.cells if c.cell_type == "code"]
    unchecked = []
    for index, source in enumerate(code):
        for function, rest in _function_definitions(source):
            like = _named_like(function, algorithms)
            if like and not _compared(function, [rest] + code[index + 1:index + 4]):
                unchecked.append((function, like))
    assert not unchecked, (f"functions written out like the library's algorithms but not "
                           f"compared with course nearby (function, like): {unchecked}")


# ------------------------------------------------- learn by doing

#: At most this many cells in a lesson: a longer one is split, so that a sitting ends.
MAX_CELLS = 60

_CHECK_CALL = re.compile(r"""\bcheck\(\s*["'](lesson\d\d-[a-z0-9-]+)["']\s*,\s*(\w+)""")
_PREDICT_CALL = re.compile(r"^predict\(", re.M)


def _doing_params():
    """The lessons from 01 on, which must have graded tries."""
    return [pytest.param(name, id=name.split("-")[0]) for name in EXPECTED[1:]]


def _every_params():
    return [pytest.param(name, id=name.split("-")[0]) for name in EXPECTED]


def _tries(notebook):
    """(cell index, item id, answer name) of every graded try in a lesson's code cells."""
    return [(index, match.group(1), match.group(2))
            for index, cell in enumerate(notebook.cells) if cell.cell_type == "code"
            for match in _CHECK_CALL.finditer(_source(cell))]


def _catalogue_name(name):
    return name[:-len(".ipynb")]


@pytest.mark.parametrize("name", _doing_params())
def test_at_least_three_graded_tries(name):
    from course.grading.registry import get_item, items_for

    notebook = _require(name)
    tries = _tries(notebook)
    ids = [item_id for _, item_id, _ in tries]
    assert len(set(ids)) >= 3, f"graded tries (check calls on lesson items): {ids}"
    assert len(ids) == len(set(ids)), f"an item is checked twice: {ids}"
    for item_id in ids:
        item = get_item(item_id)
        assert (item.notebook, item.notebook_kind) == (_catalogue_name(name), "lesson"), (
            f"{item_id} is registered for the {item.notebook_kind} {item.notebook}")
    registered = {item.id for item in items_for(_catalogue_name(name), kind="lesson")}
    assert registered == set(ids), f"registered but not in the lesson: {registered - set(ids)}"


@pytest.mark.parametrize("name", _doing_params())
def test_stubs_are_not_attempted_and_model_answers_pass(name):
    """Each try's stub runs cleanly and reports 'not attempted yet'; its model answer, kept
    in the lesson's catalogue (not in the lesson), passes (answers may use earlier ones)."""
    import math

    import numpy as np

    import course
    from course.grading.feedback import evaluate, model_answer
    from course.grading.registry import get_item

    notebook = _require(name)
    namespace = {"np": np, "math": math, "course": course,
                 "M_H": course.hermite.hermite_matrix()}
    for index, item_id, answer_name in _tries(notebook):
        item = get_item(item_id)
        stub = _source(notebook.cells[index])
        stub_only = stub[:stub.index("check(")]
        assert "raise NotImplementedError()" in stub_only or re.search(
            rf"^{answer_name} = None\b", stub_only, re.M), f"{item_id}: the stub gives an answer"
        scratch = dict(namespace)
        exec(stub_only, scratch)
        result = evaluate(item, scratch[answer_name])
        assert result.status == "not-attempted", f"{item_id}: the stub gives {result.line}"
        answer = model_answer(item)
        assert answer is not None, f"{item_id}: its catalogue publishes no model answer"
        exec(answer, namespace)
        result = evaluate(item, namespace[answer_name])
        assert result.passed, f"{item_id}: the model answer fails: {result.line}"


@pytest.mark.parametrize("name", _every_params())
def test_no_model_answer_in_sight(name):
    """Model answers live in the catalogue; check(..., show_answer=True) opens them."""
    notebook = _require(name)
    for index, cell in enumerate(notebook.cells):
        assert not re.search(r"model answer</summary>", _source(cell), re.I), (
            f"cell {index}: a model answer sits in the lesson")
    for index, item_id, _answer in _tries(notebook):
        from course.grading.feedback import model_answer
        from course.grading.registry import get_item

        answer = model_answer(get_item(item_id))
        code = [line.strip() for line in answer.splitlines()
                if line.strip() and not line.lstrip().startswith("#")]
        below = "\n".join(_source(c) for c in notebook.cells[index:])
        shown = [line for line in code if len(line) > 30 and line in below
                 and not line.startswith(("def ", "import ", "return "))]
        assert not shown, f"{item_id}: its model answer is printed below its try: {shown}"


#: Predictions per lesson, at the claims students get wrong.
MIN_PREDICTIONS = 3


@pytest.mark.parametrize("name", _every_params())
def test_at_least_three_predictions(name):
    notebook = _require(name)
    cells = [i for i, c in enumerate(notebook.cells)
             if c.cell_type == "code" and _PREDICT_CALL.search(_source(c))]
    calls = sum(len(_PREDICT_CALL.findall(_source(notebook.cells[i]))) for i in cells)
    assert calls >= MIN_PREDICTIONS, (
        f"{calls} predict(...) calls; a lesson needs {MIN_PREDICTIONS}, so that the student "
        "commits to a guess before each key result")
    for index in cells:
        source = _source(notebook.cells[index])
        assert "reveal=" in source and "answer=" in source, f"cell {index}: {source[:80]!r}"


@pytest.mark.parametrize("name", _every_params())
def test_speaker_notes_are_labelled_and_hold_no_prompts(name):
    notebook = _require(name)
    for index, cell in enumerate(notebook.cells):
        if cell.metadata.get("slideshow", {}).get("slide_type") != "notes":
            continue
        text = _source(cell)
        assert text.startswith("Speaker note:"), f"cell {index}: notes without the label"
        assert not re.search(r"\bask (the|them|students|what|who)\b|\bpredict\b", text, re.I), (
            f"cell {index}: a prompt for the room belongs in the lesson, not the notes")


@pytest.mark.parametrize("name", _every_params())
def test_cell_counts(name):
    notebook = _require(name)
    markdown = sum(c.cell_type == "markdown" for c in notebook.cells)
    code = sum(c.cell_type == "code" for c in notebook.cells)
    assert len(notebook.cells) <= MAX_CELLS, f"{len(notebook.cells)} cells (at most {MAX_CELLS})"
    assert markdown >= code, f"{markdown} markdown cells for {code} code cells"


# ------------------------------------------------------------------ typography

_FENCED = re.compile(r"```.*?```", re.S)
_DISPLAY = re.compile(r"\$\$.*?\$\$", re.S)
_INLINE_MATH = re.compile(r"\$(?:(?!\n\s*\n)[^$])+\$")
_CODE_SPAN = re.compile(r"`[^`\n]*`|<code>.*?</code>", re.S)
_LINK_TARGET = re.compile(r"\]\([^)]*\)|href\s*=\s*[\"'][^\"']*[\"']")
_PLAIN_SUBSCRIPT = re.compile(r"[A-Za-z0-9})λψγ]_[A-Za-z0-9{(]")
_HTML_SCRIPT = re.compile(r"</?su[bp]>", re.I)


def _prose(text):
    """``text`` with fenced code, LaTeX, code spans and link targets blanked out."""
    for pattern in (_FENCED, _DISPLAY, _CODE_SPAN, _INLINE_MATH, _LINK_TARGET):
        text = pattern.sub(" ", text)
    return text


def typography_problems(text):
    """Plain-text subscripts and <sub>/<sup> maths in Markdown, outside code and LaTeX."""
    prose = _prose(text)
    found = [m.group(0) for m in _PLAIN_SUBSCRIPT.finditer(prose)]
    return found + [m.group(0) for m in _HTML_SCRIPT.finditer(prose)]


# Plain-text symbols in running prose ("segment i", "the n+1 points", "order d", "vector λ",
# "C^k", "z²"). The rule: outside code and $...$, a letter standing alone is a symbol, except
# the English words "a", "A" and "I" and what is plainly not maths: a list label "(a)" to
# "(h)" or "(i)" to "(v)", "e.g."/"i.e.", an initial ("W. Boehm"), a letter joined to a word
# by a hyphen or an apostrophe ("x-axis", "B-spline", "SciPy's"). "a"/"A" count when an
# operator touches them ("A a = b"). Also caught: a number glued to a letter ("4n"), the
# continuity classes written "C2"/"G1", Greek letters, "^" and Unicode exponents on a letter.
_HTML_TAG = re.compile(r"</?[A-Za-z][^>\n]*>")
_NOT_A_SYMBOL = re.compile(r"\((?:[a-h]|i{1,3}|iv|v)\)|\b[a-z]\.[a-z]\.|\b[A-Z]\.(?=\s)")
_LONE_LETTER = re.compile(r"(?<![\w'’\-./\\])[b-zB-HJ-Z](?![\w'’\-])")
_SYMBOL_SHAPES = re.compile(
    r"(?<![\w'’\-])[aA]\s*[=+−≤≥≠]|[=+−≤≥≠]\s*[aA](?![\w'’\-])"   # "A a = b", "n + a"
    r"|\b\d+[a-rt-z](?![\w\-])"                                      # "4n" (not "1960s", "1e-9")
    r"|\b[CG][0-9]\b"                                                # "C2", "G1"
    r"|[\u0391-\u03a9\u03b1-\u03c9]"                                 # "λ", "α", "Σ"
    r"|[A-Za-z)}′]\^|[A-Za-z)}′][⁰¹²³⁴⁵⁶⁷⁸⁹⁻]")                      # "C^k", "z²"


def plain_symbols(text):
    """Mathematical symbols written as plain text in Markdown prose, outside code and LaTeX."""
    prose = _NOT_A_SYMBOL.sub(" ", _HTML_TAG.sub(" ", _prose(text)))
    hits = [(m.start(), m.group(0)) for pattern in (_LONE_LETTER, _SYMBOL_SHAPES)
            for m in pattern.finditer(prose)]
    return [found for _, found in sorted(hits)]


def test_typography_detector():
    assert typography_problems("the point P_k and P_{k+1}") == ["P_k", "P_{"]
    assert typography_problems("B<sub>i,d</sub> and C<sup>2</sup>") == ["<sub>", "</sub>",
                                                                        "<sup>", "</sup>"]
    assert not typography_problems("$P_k$, $$B_{i,d}(\\lambda)$$, `a_b`, <code>x_y</code>")
    assert not typography_problems("a formula $P_{k} +\nP_{k+1}$ over two lines")
    assert not typography_problems("```python\nx_1 = 2\n```\n[link](./my_file.ipynb)")
    assert typography_problems("$P_k$ and then x_j") == ["x_j"]


def test_plain_symbol_detector_finds_the_common_patterns():
    assert plain_symbols("On segment i, the point k") == ["i", "k"]
    assert plain_symbols("a curve of degree n through the n+1 points") == ["n", "n"]
    assert plain_symbols("order d, degree d − 1, so 2 ≤ d ≤ n+1") == ["d", "d", "d", "n"]
    assert plain_symbols("the n control points and the 4n unknowns") == ["n", "4n"]
    assert plain_symbols("the vector λ and the two α") == ["λ", "α"]
    assert plain_symbols("the class C^k, and z ↦ z² + c") == ["C", "C^", "k", "z", "z²", "c"]
    assert plain_symbols("written A a = b; a C2 or a G1 join") == ["a =", "b", "C2", "G1"]
    assert plain_symbols("**d** is the order; P(u) is a point") == ["d", "P", "u"]
    assert plain_symbols("<details><summary>Answer</summary>at most d sections.</details>") == ["d"]


def test_plain_symbol_detector_leaves_english_code_and_latex_alone():
    assert not plain_symbols("A B-spline is a curve, and I think a spline's x-axis is fine.")
    assert not plain_symbols("Properties (a)–(e) and (iv) hold, e.g. here, i.e. always.")
    assert not plain_symbols("W. Boehm and C. de Boor wrote in the 1960s; a tolerance of 1e-9.")
    assert not plain_symbols("$n+1$ points, $$B_{i,d}(\\lambda)$$, `lam`, `(n+1, dim)`, "
                             "<code>d</code>")
    assert not plain_symbols("```python\nd = 4\n```\nsee [lesson 7](./07-b-splines.ipynb#d)")
    assert not plain_symbols("a 3D curve, 10 points, 3 × 4 grid, in [0, 1]")


#: Markdown scanned for typography: the lessons, the graded exercise sources and the
#: exercises generated from them.
TYPOGRAPHY_FOLDERS = ["notebooks", "solutions", "exercises"]


def _typography_params():
    return [pytest.param(path, id=f"{path.parent.name}/{path.name.split('-')[0]}")
            for folder in TYPOGRAPHY_FOLDERS
            for path in sorted((ROOT / folder).glob("*.ipynb"))]


@pytest.mark.parametrize("path", _typography_params())
def test_mathematics_is_latex(path):
    notebook = nbformat.read(path, as_version=4)
    bad = [(index, typography_problems(_source(cell)))
           for index, cell in enumerate(notebook.cells) if cell.cell_type == "markdown"]
    bad = [(index, found) for index, found in bad if found]
    assert not bad, f"plain subscripts or <sub>/<sup> outside code and $...$ (cell, found): {bad}"


@pytest.mark.parametrize("path", _typography_params())
def test_symbols_in_prose_are_latex(path):
    notebook = nbformat.read(path, as_version=4)
    bad = [(index, plain_symbols(_source(cell)))
           for index, cell in enumerate(notebook.cells) if cell.cell_type == "markdown"]
    bad = [(index, found) for index, found in bad if found]
    assert not bad, ("symbols written as plain text in prose, e.g. 'segment i' for 'segment $i$'; "
                     f"write them as $...$ or, for code, in backticks (cell, found): {bad}")


def test_escape_time_pictures_in_lessons_and_solutions_use_smooth_counts():
    """Whole-number counts draw iteration bands; every escape-time picture a
    student sees uses the smooth (continuous) count."""
    calls = re.compile(r"plot_escape_time\(\s*(?:mandelbrot|julia)\(([^)]*)\)")
    found = []
    for folder in (NOTEBOOKS, ROOT / "solutions"):
        for path in sorted(folder.glob("*.ipynb")):
            for cell in nbformat.read(path, as_version=4).cells:
                found += [(path.name, args) for args in calls.findall(_source(cell))]
    assert found, "no escape-time picture found: the pattern is out of date"
    banded = [(name, args) for name, args in found if "smooth=True" not in args]
    assert not banded, f"escape-time pictures without smooth=True: {banded}"


# ------------------------------------------------------- one notation

#: What lesson 00's notation page must define, as it is written there.
NOTATION_ENTRIES = [r"\lambda", "BZ_{i,n}", "B_{i,d}", "n + 1", "order", "G^2", r"\kappa",
                    r"\tau", "torsion", r"\mathcal{H}", "arc length"]

#: Usages the course retired because one symbol meant two things: (pattern, why).
RETIRED_NOTATION = [
    (r"\\kappa\s*=\s*\\tfrac\s*43|\\kappa\s*\\approx\s*0\.55",
     "kappa is curvature, not a handle length"),
    (r"(?<![A-Za-z])B_\{(?:i|j|0|n|i-1),(?:n|m|n-1)\}", "Bernstein polynomials are BZ_{i,n}"),
    (r"\$T_[01]\$|P_0 \+ T_0", "a Hermite tangent is DP_k, not T"),
    (r"the matrix `T`", "the tridiagonal matrix is A"),
    (r"\$T = P'", "the unit tangent is bold T"),
    (r"tension\*? \$t\$|\\frac\{1 - t\}\{2\}", "a tension is c"),
    (r"factor \$s\$|scale \$s\$|\(1/s\)", "s is arc length; a scale factor is r"),
    (r"\$H = -\\log|Hurst exponent\)?[^$]{0,20}\$H\$|\\tau\^H", "the Hurst exponent is mathcal H"),
    (r"motion\*\* \$B\(t\)\$", "B is a blending function; a Brownian path is X(t)"),
    (r"running example \$H\$|patch_point\(H,", "H is the Hermite functions; the grid is `net`"),
]


def test_notation_page_exists():
    notebook = _require("00-start-here.ipynb")
    pages = [_source(c) for c in notebook.cells
             if c.cell_type == "markdown" and _source(c).startswith("## Notation")]
    assert len(pages) == 1, "lesson 00 needs exactly one '## Notation' page"
    missing = [entry for entry in NOTATION_ENTRIES if entry not in pages[0]]
    assert not missing, f"the notation page does not define {missing}"


def test_retired_notation_matcher():
    samples = {0: r"$\kappa = \tfrac43 \tan(\pi/8)$", 1: r"weights $B_{i,n}(\lambda)$",
               2: r"$P_1 = P_0 + T_0/3$", 6: r"$\log N / \log(1/s)$", 7: r"$H = -\log_2 r$"}
    for index, text in samples.items():
        assert re.search(RETIRED_NOTATION[index][0], text), text
    for text in (r"$BZ_{i,n}(\lambda)$", r"$B_{i,d}(\lambda)$", r"$\kappa = 1/r$",
                 r"$\mathbf{T} = P'/|P'|$", r"$\log N / \log(1/r)$"):
        assert not any(re.search(pattern, text) for pattern, _ in RETIRED_NOTATION), text


@pytest.mark.parametrize("name", _every_params())
def test_no_retired_notation(name):
    notebook = _require(name)
    found = []
    retired = list(RETIRED_NOTATION)
    if name.startswith(("04", "05", "06")):  # here a B with a number is a Bernstein polynomial
        retired.append((r"(?<![A-Za-z])B_\{\d,\d\}", "Bernstein polynomials are BZ_{i,n}"))
    for index, cell in enumerate(notebook.cells):
        if cell.cell_type != "markdown":
            continue
        for pattern, why in retired:
            match = re.search(pattern, _source(cell))
            if match:
                found.append(f"cell {index}: {match.group(0)!r} ({why})")
    assert not found, "; ".join(found)
