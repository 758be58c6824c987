"""``python -m course slides``: every lesson becomes a deck with no set-up or solution cells."""

import html
import pathlib
import re

import nbformat
import pytest
from nbformat import v4

from course.__main__ import main
from course._slide_fit import cell_source
from course.slides import (
    CONTENT_WIDTH,
    MIN_FIGURE_HEIGHT,
    MIN_FIGURE_SCALE,
    OUTPUT_ONLY_TAG,
    SLIDE_BUDGET,
    SlidesError,
    build_deck,
    cell_height,
    check_reveal_prefix,
    count_slides,
    figure_scales,
    fit_slides,
    prepare,
    slide_type,
)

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
        cell("code", "answer = 42  # model answer", "-",
             nbgrader={"solution": True, "grade_id": "a"}),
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
    deck = build_deck(teaching_notebook, tmp_path / "build" / "slides",
                      reveal_prefix=reveal).read_text()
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


# ------------------------------------------------------------------ slides that fit (issue 14)


def png(width, height):
    """A real PNG of the given size, base64 (what an executed cell holds)."""
    import base64
    import io

    from PIL import Image

    buffer = io.BytesIO()
    Image.new("RGB", (width, height), "white").save(buffer, format="PNG")
    return base64.b64encode(buffer.getvalue()).decode()


def figure_cell(source, width, height, slide="-"):
    made = cell("code", source, slide)
    made.outputs = [v4.new_output("display_data", {"image/png": png(width, height),
                                                   "text/plain": "<Figure>"})]
    return made


def slides_of(cells):
    """The cells grouped by (sub)slide."""
    groups = []
    for each in cells:
        if slide_type(each) in ("slide", "subslide") or not groups:
            groups.append([])
        groups[-1].append(each)
    return groups


def estimated(group):
    total = 0.0
    for each in group:
        height, figures = cell_height(each)
        total += height
        for output, _, natural in figures:
            meta = output.get("metadata", {}).get("image/png", {})
            total += meta.get("height", natural)
    return total


def test_a_long_list_is_split_into_subslides_under_its_title():
    items = "\n".join(f"- item {i}: " + "words that wrap " * 12 for i in range(14))
    cells = [cell("markdown", "## The objectives", "slide"), cell("markdown", items, "-")]
    fitted = fit_slides(cells)
    groups = slides_of(fitted)
    assert len(groups) >= 2
    assert all(estimated(group) <= SLIDE_BUDGET * 1.1 for group in groups)
    assert cell_source(groups[1][0]) == "### The objectives (continued)"
    text = "\n".join(cell_source(c) for c in fitted)
    assert all(f"- item {i}:" in text for i in range(14)), "an item was lost in the split"
    assert text.index("item 3:") < text.index("item 11:")


def test_cells_that_would_run_off_start_a_subslide():
    cells = [cell("markdown", "## Code", "slide")]
    cells += [cell("code", "\n".join(f"x{i}_{j} = {j}" for j in range(8)), "-") for i in range(5)]
    groups = slides_of(fit_slides(cells))
    assert len(groups) >= 2
    assert all(estimated(group) <= SLIDE_BUDGET for group in groups)


def test_a_code_cell_longer_than_a_slide_is_cut_and_keeps_its_output_on_the_last_piece():
    source = "\n".join(f"value_{i} = {i}" for i in range(60))
    long = figure_cell(source, 640, 480, slide="slide")
    fitted = fit_slides([long])
    codes = [c for c in fitted if c["cell_type"] == "code"]
    assert len(codes) >= 3
    pieces = [c for c in codes if OUTPUT_ONLY_TAG not in c["metadata"].get("tags", [])]
    assert "\n".join(cell_source(c) for c in pieces).split("\n") == source.split("\n")
    assert all(not c["outputs"] for c in codes[:-1]) and codes[-1]["outputs"]
    # The last piece and the figure do not fit one slide: the figure goes on, readable.
    figure = codes[-1]["outputs"][0]["metadata"]["image/png"]
    assert figure["height"] >= MIN_FIGURE_HEIGHT
    ids = [c.get("id") for c in fitted if c.get("id")]
    assert len(ids) == len(set(ids)), "split cells must keep unique ids"


def test_figures_are_scaled_to_the_room_left_and_never_wider_than_the_slide():
    cells = [cell("markdown", "## A figure\n\n" + "Some prose that wraps. " * 30, "slide"),
             figure_cell("plot()", 2000, 1000)]
    fitted = fit_slides(cells)
    meta = [o["metadata"]["image/png"] for c in fitted if c["cell_type"] == "code"
            for o in c["outputs"]]
    assert meta and all(m["width"] <= CONTENT_WIDTH for m in meta)
    assert meta[0]["height"] == pytest.approx(meta[0]["width"] / 2, abs=1)
    assert all(estimated(group) <= SLIDE_BUDGET * 1.05 for group in slides_of(fitted))
    # A small figure alone on its slide grows (a projector shows it bigger), to 1.5x at most.
    small = fit_slides([figure_cell("plot()", 400, 300, slide="slide")])
    width = small[0]["outputs"][0]["metadata"]["image/png"]["width"]
    assert 400 < width <= 600


def test_a_figure_that_would_be_squeezed_moves_to_the_next_slide_with_its_code():
    prose = cell("markdown", "## Title\n\n" + "A paragraph of text. " * 60, "slide")
    figure = figure_cell("fig", 700, 500)
    groups = slides_of(fit_slides([prose, figure]))
    assert len(groups) == 2
    assert groups[1][-1]["source"] == "fig"
    height = groups[1][-1]["outputs"][0]["metadata"]["image/png"]["height"]
    assert height >= MIN_FIGURE_HEIGHT


def test_a_long_printed_output_continues_on_the_next_slide_without_an_empty_input():
    printed = cell("code", "print(report)", "slide")
    printed.outputs = [v4.new_output("stream", name="stdout",
                                     text="".join(f"line {i} " + "x" * 150 + "\n"
                                                  for i in range(40)))]
    fitted = fit_slides([printed])
    assert len(slides_of(fitted)) >= 2
    continued = [c for c in fitted if OUTPUT_ONLY_TAG in c["metadata"].get("tags", [])]
    assert continued and all(c["source"] == "" for c in continued)
    text = "".join(o["text"] for c in fitted if c["cell_type"] == "code" for o in c["outputs"])
    assert text == printed.outputs[0]["text"]


def test_a_heading_is_never_left_alone_at_the_bottom_of_a_slide():
    text = "## Title\n\n" + "A long paragraph that cannot be cut. " * 45
    fitted = fit_slides([cell("markdown", text, "slide")])
    assert not any(cell_source(c).strip() == "## Title" for c in fitted)


def test_an_author_can_keep_a_cell_with_the_one_before():
    cells = [cell("markdown", "## T\n\n" + "Text. " * 200, "slide"),
             cell("markdown", "the punch line", "-", tags=["keep-with-previous"])]
    assert len(slides_of(fit_slides(cells))) == len(slides_of(fit_slides(cells[:1])))


def retina_figure(width, height):
    """A figure output as the inline back-end writes it at 2x: a PNG twice its CSS size."""
    return v4.new_output("display_data", {"image/png": png(2 * width, 2 * height),
                                          "text/plain": "<Figure>"},
                         metadata={"image/png": {"width": width, "height": height}})


def printed(text):
    return v4.new_output("stream", name="stdout", text=text)


def test_a_prediction_whose_figure_finds_no_room_shows_it_on_the_next_slide_readable():
    """Code and prompt, then the figure and the answer: never the figure squeezed to a
    strip between them (it was shown at 25 % of its size in lesson 00)."""
    heading = cell("markdown", "## Projection in one picture\n\n" + "Some prose. " * 40, "slide")
    code = cell("code", "\n".join(f"predict_line_{i} = {i}  # " + "words " * 8
                                   for i in range(9)), "-")
    code.outputs = [printed("Predict: which one?\n  (a) this\n  (b) that\n  (c) the other\n"),
                    retina_figure(1029, 354), printed("Answer: (c), because.\n")]
    fitted = fit_slides([heading, code])
    scales = figure_scales(fitted)
    assert min(scales) >= MIN_FIGURE_SCALE
    outputs = [o for c in fitted if c["cell_type"] == "code" for o in c["outputs"]]
    assert [o.get("text", "<fig>") for o in outputs] == \
        [o.get("text", "<fig>") for o in code.outputs], "an output was lost or reordered"
    groups = slides_of(fitted)
    with_figure = [g for g in groups if any("image/png" in o.get("data", {})
                                            for c in g for o in c.get("outputs", []))]
    assert len(with_figure) == 1
    shown = [c for c in with_figure[0] if c["cell_type"] == "code"]
    assert all(OUTPUT_ONLY_TAG in c["metadata"].get("tags", []) for c in shown)
    assert cell_source(with_figure[0][0]).endswith("(continued)")


def test_no_figure_is_given_a_size_below_its_readable_one():
    """Whatever the code above it, a figure keeps MIN_FIGURE_SCALE of its full size (or
    MIN_FIGURE_HEIGHT), never a negative or tiny size."""
    for lines in (0, 5, 12, 20, 30):
        for width, height in ((800, 700), (1200, 400), (500, 500), (1000, 900)):
            code = cell("code", "\n".join(f"x_{i} = {i}" for i in range(lines)), "slide")
            code.outputs = [printed("a line\n" * 3), retina_figure(width, height)]
            fitted = fit_slides([cell("markdown", "## T\n\n" + "Text. " * 50, "slide"), code])
            for each in fitted:
                for output in each.get("outputs", []):
                    meta = output.get("metadata", {}).get("image/png")
                    if meta:
                        full = min(width, CONTENT_WIDTH) * height / width
                        assert meta["height"] >= min(full, MIN_FIGURE_HEIGHT, 0.75 * full) - 1, \
                            (lines, width, height, meta)
            assert min(figure_scales(fitted)) >= MIN_FIGURE_SCALE - 0.01


def _questions(answer_words, count=4):
    return "## Check your understanding\n\n" + "\n\n".join(
        f"{i}. A question that takes a line or so to ask, number {i}?\n\n"
        f"   <details><summary>Answer</summary>\n\n   " + "A long answer. " * answer_words +
        "\n\n   More of it.\n   </details>" for i in range(1, count + 1))


def test_short_answers_stay_on_their_questions_slide():
    source = _questions(2)
    fitted = fit_slides([cell("markdown", source, "slide")])
    assert len(slides_of(fitted)) == 1
    assert cell_source(fitted[0]) == source


def test_long_answers_split_the_questions_so_each_slide_fits_with_its_answers_open():
    """Four answers of about nine lines each: closed, they would fit on one slide, but a
    lecturer who opens them in class would see the deck shrink the type to 70 %. The slide's
    room is measured with its answers open."""
    from course._slide_fit import _open_details

    source = _questions(60)
    closed = cell_height(cell("markdown", re.sub(r"<details>.*?</details>", "", source,
                                                 flags=re.S), "slide"))[0]
    assert closed < SLIDE_BUDGET  # (the questions alone fit one slide)
    fitted = fit_slides([cell("markdown", source, "slide")])
    groups = slides_of(fitted)
    assert len(groups) >= 2
    for group in groups:
        text = "\n\n".join(cell_source(c) for c in group)
        assert text.count("<details>") == text.count("</details>") >= 1  # never cut inside
        opened = sum(cell_height(cell("markdown", _open_details(cell_source(c)), "slide"))[0]
                     for c in group)
        assert opened <= SLIDE_BUDGET * 1.05
    every = "".join(cell_source(c) for c in fitted)
    assert all(f"number {i}?" in every for i in range(1, 5))


def test_a_heading_and_the_sentence_that_opens_a_list_go_with_the_list():
    intro = "# Title\n\n" + "An introduction of some length that wraps. " * 12
    goals = "## Learning goals\n\nAfter this notebook you will be able to\n\n" + "\n".join(
        f"- do thing {i}, which is described in " + "several words " * 9 + ";" for i in range(6))
    fitted = fit_slides([cell("markdown", intro + "\n\n" + goals, "slide")])
    texts = [cell_source(c) for c in fitted]
    assert len(texts) == 2
    assert "Learning goals" not in texts[0] and "able to" not in texts[0]
    assert texts[1].startswith(
        "## Learning goals\n\nAfter this notebook you will be able to\n\n- do thing 0")


def test_the_deck_uses_the_course_theme_hides_prompts_and_turns_off_the_mathjax_preview(
        teaching_notebook, tmp_path):
    deck = build_deck(teaching_notebook, tmp_path / "out",
                      reveal_prefix=fake_reveal(tmp_path / "node_modules")).read_text()
    assert "The course's deck theme" in deck
    assert re.search(r"\.jp-InputPrompt,\s*\.reveal \.jp-OutputPrompt", deck)
    assert '"fast-preview": {disabled: true}' in deck
    assert "width: 1280" in deck and "height: 800" in deck
    assert "white-space: pre-wrap" in deck
    assert "MathJax.Hub.Rerender" not in deck, "re-rendering on every slide change flickers"


def test_contact_sheet_needs_a_local_reveal(tmp_path, capsys, monkeypatch):
    import course.slides as slides

    monkeypatch.setattr(slides, "ROOT", tmp_path)  # no build/vendor copy there
    lesson = LESSONS[0]
    monkeypatch.delenv("COURSE_REVEAL_DIR", raising=False)
    assert main(["slides", str(lesson), "--out", str(tmp_path), "--contact-sheet"]) == 2
    assert "npm install" in capsys.readouterr().err


# ------------------------------------------------------------------ offline by default


def test_slides_without_a_prefix_vendor_a_local_copy_into_the_output(tmp_path, monkeypatch,
                                                                      capsys):
    import course.slides as slides

    modules = tmp_path / "node_modules"
    fake_reveal(modules)
    monkeypatch.setenv("COURSE_REVEAL_DIR", str(modules / "reveal.js"))
    monkeypatch.setattr(slides, "ROOT", tmp_path / "elsewhere")
    out = tmp_path / "decks"
    assert main(["slides", str(LESSONS[0]), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    deck = out / f"{LESSONS[0].stem}.slides.html"
    assert str(deck.resolve()) in printed and "works offline" in printed
    text = deck.read_text()
    assert '"vendor/reveal.js/dist/reveal.js"' in text
    assert 'src="vendor/requirejs/require.js"' in text
    assert not re.findall(r'(?:src|href)="https?://', text)
    for name in ("reveal.js/dist/reveal.js", "reveal.js/plugin/notes/notes.js",
                 "requirejs/require.js", "jquery/dist/jquery.min.js", "mathjax/MathJax.js"):
        assert (out / "vendor" / name).is_file(), name


def test_slides_without_any_local_copy_stop_and_say_how_to_get_one(tmp_path, monkeypatch,
                                                                   capsys):
    import course.slides as slides

    monkeypatch.delenv("COURSE_REVEAL_DIR", raising=False)
    monkeypatch.setattr(slides, "ROOT", tmp_path)
    assert main(["slides", str(LESSONS[0]), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "npm install --prefix build/vendor reveal.js@4" in err and "offline" in err
    assert not (tmp_path / "o" / f"{LESSONS[0].stem}.slides.html").exists()


def test_a_cdn_prefix_is_still_possible(teaching_notebook, tmp_path):
    deck = build_deck(teaching_notebook, tmp_path, reveal_prefix="https://cdn.example/reveal.js@4/")
    assert '"https://cdn.example/reveal.js@4/dist/reveal.js"' in deck.read_text()


def test_every_figure_of_a_deck_has_its_description_as_alt(tmp_path):
    lesson = ROOT / "notebooks" / "04-bezier-curves.ipynb"
    deck = build_deck(lesson, tmp_path, execute=True).read_text()
    images = re.findall(r"<img\b[^>]*>", deck)
    assert images, "the executed lesson shows figures"
    for tag in images:
        alt = re.search(r'\balt="([^"]*)"', tag)
        assert alt, f"an image without alt: {tag[:120]}"
        text = html.unescape(alt[1]).strip()
        assert len(text) > 20 and not re.search(r"\.(png|jpe?g|svg)$|^[0-9a-f]{16,}", text), text
    assert any("control point" in html.unescape(tag) for tag in images)
