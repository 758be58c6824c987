"""The lesson notebooks (issue 5) as a set: sections, key words, structure, outputs, links.

These tests read the committed ``notebooks/*.ipynb`` files; they do not run them (nbval does,
through ``pytest notebooks/``). They check what the issue asks of the set as a whole:

* the eleven lessons exist under their expected names;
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

#: The lessons, in reading order (issue 5's table).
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
    "09-fractals.ipynb",
    "10-review.ipynb",
    "10-bspline-algorithms-and-nurbs.ipynb",  # beyond the chapter (issue 16)
]

#: Lessons other parts of issue 13 add; allowed beside EXPECTED and tested when present.
ADDED_BY_OTHERS = ["09-joins-and-smoothness.ipynb", "10-bspline-algorithms-and-nurbs.ipynb"]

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


def test_all_eleven_lessons_exist():
    missing = [name for name in EXPECTED if not (NOTEBOOKS / name).exists()]
    assert not missing, f"missing lesson notebooks: {missing}"


def test_no_unexpected_lesson_names():
    # a misspelt file name would otherwise hide beside the expected one
    known = EXPECTED + ADDED_BY_OTHERS
    extra = sorted(p.name for p in NOTEBOOKS.glob("*.ipynb") if p.name not in known)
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
    for name in ("07-b-splines.ipynb", "09-fractals.ipynb"):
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
    notebook = _require("10-review.ipynb")
    rows = [line for line in _markdown(notebook).splitlines() if line.startswith("|")]
    for word in KEY_WORDS:
        row = [r for r in rows if _normalise(word) in _normalise(r.split("|")[1])]
        assert row, f"10-review has no glossary row for {word!r}"
        assert re.search(r"\]\(\./\d\d-[^)]+\.ipynb\)", row[0]), (
            f"the glossary row of {word!r} links to no lesson")


def test_review_lists_every_sample_question():
    text = _markdown(_require("10-review.ipynb"))
    missing = [f"7.8.{k}" for k in range(1, 12) if not _mentions_section(text, f"7.8.{k}")]
    assert not missing, f"10-review does not list the sample questions {missing}"


# ------------------------------------------- notebooks import, never re-define

_SECTION_MODULES = ["natural", "hermite", "bezier", "bspline", "fractals"]
_GENERIC = {"curve", "curves", "basis", "spline", "splines", "points", "point", "value",
            "values", "derivative", "from", "with", "check", "mesh", "split", "surface"}
_COMPARISON = re.compile(r"np\.(?:allclose|isclose|array_equal|testing)|==|\bassert\b|"
                         r"\.equals\(|sp\.simplify\(|\bsimplify\(")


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
                names += [m for m in vars(obj) if not m.startswith("_") and callable(getattr(obj, m))]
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
    return any(re.search(rf"\b{function}\(", text) and _COMPARISON.search(text) for text in texts)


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
