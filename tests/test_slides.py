"""``python -m course slides``: every lesson becomes a deck with no set-up or solution cells."""

import html
import pathlib
import re

import nbformat
import pytest
from nbformat import v4

from course.__main__ import main
from course.slides import (SlidesError, build_deck, check_reveal_prefix, count_slides, prepare,
                           slide_type)

ROOT = pathlib.Path(__file__).resolve().parent.parent
LESSONS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def cell(kind, source, slide, **metadata):
    make = v4.new_code_cell if kind == "code" else v4.new_markdown_cell
    return make(source, metadata={"slideshow": {"slide_type": slide}, **metadata})


def fake_reveal(folder, companions=True):
    names = ["reveal.js/dist/reveal.js", "reveal.js/dist/reveal.css",
             "reveal.js/plugin/notes/notes.js"]
    if companions:
        names += ["requirejs/require.js", "jquery/dist/jquery.min.js", "mathjax/MathJax.js"]
    for name in names:
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_text("/* stub */")
    return folder / "reveal.js"


@pytest.fixture
def teaching_notebook(tmp_path):
    notebook = v4.new_notebook(cells=[
        cell("markdown", "# Title slide", "slide"),
        cell("code", "import secret_setup_module", "skip"),
        cell("markdown", "## Second slide", "slide"),
        cell("code", "answer = 42  # model answer", "-", nbgrader={"solution": True, "grade_id": "a"}),
        cell("code", "x = 1\n### BEGIN SOLUTION\nhidden_region = 1\n### END SOLUTION", "-"),
        cell("markdown", "tagged answer text", "-", tags=["solution"]),
        cell("markdown", "### A vertical slide", "subslide"),
        cell("markdown", "Say this aloud", "notes"),
    ])
    explorer = cell("code", "explorer", "fragment")
    explorer.outputs = [v4.new_output("display_data", {
        "application/vnd.jupyter.widget-view+json": {"model_id": "abc", "version_major": 2,
                                                     "version_minor": 0},
        "image/png": "iVBORw0KGgo=", "text/plain": "Explorer(...)"})]
    notebook.cells.append(explorer)
    path = tmp_path / "lesson.ipynb"
    nbformat.write(notebook, path)
    return path


def test_hidden_cells_never_reach_the_deck(teaching_notebook, tmp_path):
    deck = build_deck(teaching_notebook, tmp_path / "out").read_text()
    for secret in ("secret_setup_module", "model answer", "hidden_region", "tagged answer text"):
        assert secret not in deck
    assert "Second slide" in deck and "Say this aloud" in deck  # speaker notes stay
    assert "widget-view" not in deck and "data:image/png;base64,iVBORw0KGgo=" in deck


def test_slide_count_follows_the_metadata(teaching_notebook):
    prepared = prepare(nbformat.read(teaching_notebook, as_version=4))
    assert count_slides(prepared) == 3  # two slides and one subslide


def test_reveal_prefix_must_hold_reveal(tmp_path, capsys):
    with pytest.raises(SlidesError, match="does not hold reveal.js"):
        check_reveal_prefix(tmp_path)
    assert main(["slides", "--out", str(tmp_path / "o"), "--reveal-prefix", str(tmp_path)]) == 2
    assert "npm install" in capsys.readouterr().err


def test_reveal_prefix_needs_the_companion_libraries(tmp_path):
    reveal = fake_reveal(tmp_path / "vendor", companions=False)
    with pytest.raises(SlidesError, match="requirejs/require.js"):
        check_reveal_prefix(reveal)


def test_local_reveal_is_referenced_relative_to_the_deck(teaching_notebook, tmp_path):
    reveal = fake_reveal(tmp_path / "vendor")
    deck = build_deck(teaching_notebook, tmp_path / "build" / "slides", reveal_prefix=reveal).read_text()
    assert '"../../vendor/reveal.js/dist/reveal.js"' in deck
    assert "../../vendor/reveal.js/plugin/notes/notes.js" in deck
    assert 'src="../../vendor/requirejs/require.js"' in deck
    assert "../../vendor/mathjax/MathJax.js?config=" in deck
    # Offline means offline: no script or style sheet from the network.
    assert not re.findall(r'(?:src|href)="https?://', deck)


def test_missing_notebook_is_a_clear_error(tmp_path, capsys):
    assert main(["slides", str(tmp_path / "nope.ipynb"), "--out", str(tmp_path)]) == 2
    assert "no such notebook" in capsys.readouterr().err


def test_there_are_lessons():
    assert len(LESSONS) >= 11


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_every_lesson_builds_a_deck(lesson, tmp_path):
    notebook = nbformat.read(lesson, as_version=4)
    deck = build_deck(lesson, tmp_path).read_text()
    sections = len(re.findall(r"<section", deck))
    slide_cells = sum(slide_type(c) == "slide" for c in notebook.cells)
    assert slide_cells >= 1
    assert sections >= slide_cells
    assert "BEGIN SOLUTION" not in deck
    text = html.unescape(deck)
    for c in notebook.cells:
        if slide_type(c) == "skip" and c.cell_type == "code" and len(c.source.strip()) > 20:
            assert c.source.strip() not in text, f"a set-up cell of {lesson.name} is in its deck"


def test_execute_puts_figures_in_the_deck(tmp_path):
    lesson = ROOT / "notebooks" / "01-splines-and-definitions.ipynb"
    deck = build_deck(lesson, tmp_path, execute=True).read_text()
    assert "data:image/png;base64," in deck
