"""``python -m course book``: the pages, the static explorers and a small site built for real.

The rules for pages and the frames of static explorers are checked on the real lessons and
exercises (fast). One small site (a lesson written here, with one explorer, and one
exercise notebook) is built with Jupyter Book and executed twice, to check the hook, the
cache and the offline assets; it needs the ``book`` extra and a local MathJax 3, and is
skipped without them unless ``COURSE_REQUIRE_BOOK=1`` or ``COURSE_REQUIRE_BROWSER=1``
(CI's strict phase) makes that a failure. The whole site, in a browser:
``tests/browser/test_book_browser.py``.
"""

import base64
import io
import json
import os
import re

import nbformat
import numpy as np
import pytest

from course.__main__ import COMMAND_EXTRAS, COMMANDS, ROOT
from course.book import frames
from course.book.pages import (
    KEY_WORDS,
    BookError,
    check_published,
    clear_answers,
    glossary_markdown,
    landing_markdown,
    prepare_exercise,
    prepare_lesson,
    source,
)

LESSONS = sorted((ROOT / "notebooks").glob("*.ipynb"))
EXERCISES = sorted((ROOT / "exercises").glob("*.ipynb"))
SOLUTIONS = sorted((ROOT / "solutions").glob("*.ipynb"))


def _read(path):
    return json.loads(path.read_text(encoding="utf-8"))


def _cell(kind, text, **metadata):
    cell = {"cell_type": kind, "metadata": metadata, "source": text}
    if kind == "code":
        cell.update(outputs=[], execution_count=None)
    return cell


def _image(payload_frame):
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(base64.b64decode(payload_frame["data"])))
                      .convert("RGB"), dtype=float)


def test_book_is_a_registered_command_with_its_extra():
    assert COMMANDS["book"][1] == "course.book:main_book"
    assert COMMAND_EXTRAS["book"] == "book"
    text = (ROOT / "pyproject.toml").read_text()
    assert re.search(r'^book = \[.*"jupyter-book[^"]*<2"', text, re.M)


# --------------------------------------------------------------------------- the cell rule

def test_lesson_page_rule_notes_out_setup_folded_answers_cleared():
    notebook = {"metadata": {"widgets": {"state": {}}}, "nbformat": 4, "nbformat_minor": 5,
                "cells": [
        _cell("markdown", "# A lesson", slideshow={"slide_type": "slide"}),
        _cell("code", "import numpy as np", slideshow={"slide_type": "skip"}),
        _cell("markdown", "Speaker note: ask the room", slideshow={"slide_type": "notes"}),
        _cell("code", "def f():\n    ### BEGIN SOLUTION\n    return 42\n    ### END SOLUTION"),
        _cell("code", "check(f)\n### BEGIN HIDDEN TESTS\nassert f() == 42\n### END HIDDEN TESTS"),
        _cell("markdown", "The model answer", nbgrader={"solution": True, "grade": True}),
        _cell("code", "1 + 1", slideshow={"slide_type": "fragment"}),
    ]}
    page = prepare_lesson(notebook)
    texts = [source(c) for c in page["cells"]]
    assert "Speaker note: ask the room" not in texts
    assert texts[0] == "# A lesson" and texts[-1] == "1 + 1"
    assert "hide-input" in page["cells"][1]["metadata"]["tags"]
    assert "return 42" not in texts[2] and "raise NotImplementedError()" in texts[2]
    assert texts[2].startswith("def f():\n    # YOUR CODE HERE")
    assert "assert f() == 42" not in texts[3] and "check(f)" in texts[3]
    assert texts[4] == "YOUR ANSWER HERE"
    assert "widgets" not in page["metadata"]
    assert "BEGIN SOLUTION" in source(notebook["cells"][3]), "the lesson itself was changed"


def test_check_published_refuses_a_leaking_page():
    leaking = {"cells": [_cell("markdown", "fine"),
                         {"cell_type": "code", "metadata": {}, "source": "x",
                          "outputs": [{"output_type": "stream", "name": "stdout",
                                       "text": "### BEGIN SOLUTION"}]}]}
    with pytest.raises(BookError, match="cell 1 still holds 'BEGIN SOLUTION'"):
        check_published(leaking, "exercises/x.ipynb")


def test_clear_answers_leaves_ordinary_cells_alone():
    cell = _cell("code", "x = 1")
    assert clear_answers(cell) is False and cell["source"] == "x = 1"


@pytest.mark.parametrize("path", EXERCISES, ids=[p.stem for p in EXERCISES])
def test_exercise_pages_hold_no_solution_and_no_model_answer(path):
    page = prepare_exercise(_read(path))
    text = "\n".join(source(c) for c in page["cells"])
    assert "BEGIN SOLUTION" not in text and "HIDDEN TESTS" not in text
    solution = ROOT / "solutions" / path.name
    if not solution.is_file():
        pytest.skip(f"no solutions/{path.name} to compare with")
    for answer in model_answers(_read(solution)):
        assert answer not in text, f"a model answer of {solution.name} is on the page"


def model_answers(notebook):
    """Lines only the model answers hold: inside BEGIN/END SOLUTION, long enough to be
    telling, and nowhere in the rest of the notebook (the question may quote a hint)."""
    answers, rest = [], []
    for cell in notebook["cells"]:
        inside = False
        for line in source(cell).splitlines():
            if "END SOLUTION" in line:
                inside = False
            elif inside and len(line.strip()) >= 25:
                answers.append(line.strip())
            elif "BEGIN SOLUTION" in line:
                inside = True
            else:
                rest.append(line)
    rest = "\n".join(rest)
    return [line for line in answers if line not in rest]


def test_model_answers_finds_the_answers_it_must_keep_off_the_pages():
    assert any(model_answers(_read(path)) for path in SOLUTIONS)


# --------------------------------------------------------------------------- landing, glossary

def _lessons():
    return [(p.stem, _read(p)) for p in LESSONS]


def test_landing_page_has_objectives_contents_in_order_and_how_to_get_them():
    text = landing_markdown(_lessons(), [(p.stem, _read(p)) for p in EXERCISES])
    assert "(7.0)" in text and "python -m course lab" in text
    positions = [text.index(f"(notebooks/{p.stem}.ipynb)") for p in LESSONS]
    assert positions == sorted(positions)
    for path in EXERCISES:
        assert f"(exercises/{path.stem}.ipynb)" in text


def test_glossary_links_every_key_word_to_a_lesson_that_uses_it():
    lessons = _lessons()
    text = glossary_markdown(lessons)
    by_stem = dict(lessons)
    for word in KEY_WORDS:
        entry = re.search(rf"^{re.escape(word)}\n   (?P<body>.*)$", text, re.M)
        assert entry, f"{word} is not in the glossary"
        stems = re.findall(r"\(notebooks/([^)]+)\.ipynb\)", entry["body"])
        assert stems, f"{word} links to no lesson"
        first = word.split()[0].lower()[:7]  # "interpol" also matches "interpolation"
        for stem in stems:
            body = " ".join(source(c) for c in by_stem[stem]["cells"]).lower()
            assert first in body.replace("é", "e"), (word, stem)


# --------------------------------------------------------------------------- static explorers

def test_bezier_frames_sweep_lam_and_leave_the_explorer_as_it_was():
    from course.widgets import bezier_explorer

    explorer = bezier_explorer(lam=0.4, backend="static")
    points = explorer.points.copy()
    payload = frames.render(explorer)
    assert payload["control"] == "λ"
    assert payload["labels"][0] == "0" and payload["labels"][-1] == "1"
    images = [_image(frame) for frame in payload["frames"]]
    assert len(images) >= 5
    assert all(np.abs(a - b).mean() > 0.05 for a, b in zip(images, images[1:])), \
        "two neighbouring frames are the same picture"
    assert explorer.lam.value == pytest.approx(0.4) and np.array_equal(explorer.points, points)
    assert payload["labels"][payload["initial"]] == "0.4"
    size = sum(len(base64.b64decode(f["data"])) for f in payload["frames"])
    assert size <= 400_000


def test_local_control_sweeps_one_control_point_of_a_bspline():
    from course.widgets import bspline_explorer

    explorer = bspline_explorer(backend="static")
    points = explorer.points.copy()
    order = explorer.order.value
    label, values, _, _, _ = frames.plan(explorer, local_control=True)
    assert label.startswith("y of the control point P_") and len(set(values)) > 3
    assert frames.plan(explorer)[0] == "order d"
    payload = frames.render(explorer, local_control=True)
    assert len(payload["frames"]) == len(values)
    assert np.allclose(explorer.points, points) and explorer.order.value == order


def test_an_unknown_explorer_gets_its_first_slider():
    import ipywidgets as widgets

    from course.widgets import Explorer

    class Dial(Explorer):
        title = "a dial"

        def __init__(self):
            super().__init__(figsize=(2, 2), backend="static")
            self.ax = self.figure.add_subplot()
            (self.line,) = self.ax.plot([0, 1], [0, 0])
            self.ax.set_ylim(-5, 5)
            self.turn = widgets.IntSlider(value=2, min=0, max=4, description="turn")
            self._observe(self.turn, lambda change: self.line.set_ydata([0, change["new"]]))
            self.controls = [widgets.HBox([widgets.Checkbox(), self.turn])]
            self._finish()

    payload = frames.render(Dial())
    assert payload["control"] == "turn" and payload["labels"] == ["0", "1", "2", "3", "4"]
    assert payload["initial"] == 2


def test_staticize_turns_frames_into_a_slider_and_drops_the_live_view(tmp_path):
    from course.book.site import staticize

    pixel = base64.b64encode(b"\x89PNG fake").decode()
    payload = {"title": "T", "control": "λ", "labels": ["0", "0.5", "1"], "initial": 1,
               "explorer": "BezierExplorer", "error": None,
               "frames": [{"mime": "image/png", "data": pixel}] * 3}
    cell = {"cell_type": "code", "metadata": {}, "source": "bezier_explorer()",
            "outputs": [{"output_type": "display_data", "metadata": {},
                         "data": {"application/vnd.jupyter.widget-view+json": {},
                                  "image/png": pixel, "text/plain": "VBox()"}},
                        {"output_type": "display_data", "metadata": {},
                         "data": {frames.MIME: payload}}]}
    notebook = {"cells": [cell]}
    assert staticize(notebook, "04-x", tmp_path, "04-x.ipynb") == 1
    (output,) = cell["outputs"]
    markup = output["data"]["text/html"]
    assert 'type="range"' in markup and 'max="2"' in markup and 'value="1"' in markup
    assert "live explorer" in markup and "04-x.ipynb" in markup
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"04-x-0-1-{k}.png" for k in range(3)]


# --------------------------------------------------------------------------- the cache

def _entry(folder, stem, key, suffix=".ipynb"):
    path = folder / f"{stem}-{key}{suffix}"
    path.write_text("{}", encoding="utf-8")
    return path


def test_prune_cache_keeps_only_each_lessons_current_entry(tmp_path):
    from course.book.site import prune_cache

    old, new, other = "0" * 20, "abcdef0123456789abcd", "f" * 20
    current = [_entry(tmp_path, "01-splines", new),
               _entry(tmp_path, "10-bspline-algorithms-and-nurbs", new)]
    stale = [_entry(tmp_path, "01-splines", old),
             _entry(tmp_path, "01-splines", other, ".partial"),        # an interrupted run
             _entry(tmp_path, "10-bspline-algorithms-and-nurbs", old)]
    kept = [_entry(tmp_path, "01-splines-extra", old),    # another lesson, same prefix
            _entry(tmp_path, "13-review", old),           # a lesson not in this build
            _entry(tmp_path, "01-splines", "notakey"),    # not a cache entry
            tmp_path / "README.txt"]
    kept[-1].write_text("mine")
    assert prune_cache(tmp_path, current) == sorted(stale)
    assert sorted(tmp_path.iterdir()) == sorted(current + kept)
    assert prune_cache(tmp_path, current) == []                   # nothing left to prune
    assert prune_cache(tmp_path / "missing", current) == []
    with pytest.raises(ValueError, match="current: 'lesson.ipynb' is not a cache entry"):
        prune_cache(tmp_path, [tmp_path / "lesson.ipynb"])


def test_executed_lessons_prunes_old_keys_after_a_build_from_the_cache(tmp_path):
    from course.book.site import cache_key, executed_lessons

    cache = tmp_path / "cache"
    cache.mkdir()
    lessons = []
    for stem in ("01-a", "02-b"):
        lesson = nbformat.v4.new_notebook()
        lesson.cells = [nbformat.v4.new_markdown_cell(f"# {stem}")]
        nbformat.write(lesson, tmp_path / f"{stem}.ipynb")
        lessons.append(tmp_path / f"{stem}.ipynb")
    for path in lessons:                        # the current runs are cached: nothing runs
        (cache / f"{path.stem}-{cache_key(path)}.ipynb").write_text(
            json.dumps({"ran": path.stem}), encoding="utf-8")
    stale = [_entry(cache, "01-a", "1" * 20), _entry(cache, "02-b", "2" * 20)]
    logs = []
    executed = executed_lessons(lessons, cache, jobs=1, log=logs.append)
    assert executed == {path: {"ran": path.stem} for path in lessons}
    assert not any(p.exists() for p in stale)
    assert sorted(p.name for p in cache.iterdir()) == sorted(
        f"{p.stem}-{cache_key(p)}.ipynb" for p in lessons)
    assert logs == ["[1/2] 01-a cached", "[2/2] 02-b cached",
                    f"pruned 2 old cache entries from {cache}"]


# --------------------------------------------------------------------------- a small real site

def _require_book():
    strict = "1" in (os.environ.get("COURSE_REQUIRE_BOOK"),
                     os.environ.get("COURSE_REQUIRE_BROWSER"))
    try:
        import jupyter_book  # noqa: F401

        from course.book.site import find_mathjax

        return find_mathjax(os.environ.get("COURSE_MATHJAX_DIR"))
    except (ImportError, BookError) as exc:
        reason = f"the book extra or a local MathJax 3 is missing: {exc}"
        if strict:
            pytest.fail(reason)
        pytest.skip(reason)


SMALL_LESSON = [
    ("markdown", "# 98 A small lesson\n\nThe curve $P(\\lambda)$ and\n\n"
                 "$$B_{1,3}(\\lambda) = 3\\lambda(1-\\lambda)^2$$"),
    ("code", "%matplotlib inline\nimport numpy as np"),
    ("markdown", "## Explore"),
    ("code", "from course.widgets import koch_explorer\n"
             "explorer = koch_explorer(depth=2)\nexplorer"),
    ("code", "explorer.depth.value"),
]


def test_a_small_site_builds_offline_and_its_second_build_runs_nothing(tmp_path):
    mathjax = _require_book()
    from course.book.site import build

    root = tmp_path / "course"
    (root / "notebooks").mkdir(parents=True)
    (root / "exercises").mkdir()
    lesson = nbformat.v4.new_notebook()
    lesson.cells = [nbformat.v4.new_markdown_cell(text) if kind == "markdown"
                    else nbformat.v4.new_code_cell(text) for kind, text in SMALL_LESSON]
    lesson.cells[1].metadata["slideshow"] = {"slide_type": "skip"}
    nbformat.write(lesson, root / "notebooks" / "98-small.ipynb")
    (root / "exercises" / EXERCISES[0].name).write_bytes(EXERCISES[0].read_bytes())
    logs = []
    summary = build(tmp_path / "site", execute=True, root=root, mathjax=mathjax,
                    cache_dir=tmp_path / "cache", jobs=1, log=logs.append)
    site = summary["out"]
    assert summary["explorers"] == {"98-small": 1}
    page = (site / "notebooks" / "98-small.html").read_text()
    assert 'class="static-explorer-slider"' in page and "live explorer" in page
    frames_written = sorted((site / "_static" / "explorers").iterdir())
    assert len(frames_written) == 7  # Koch, depth 0 to 6
    assert "Download this notebook" in page and "python -m course lab" in page
    assert (site / "files" / "notebooks" / "98-small.ipynb").read_bytes() == \
        (root / "notebooks" / "98-small.ipynb").read_bytes()
    assert "Show code cell source" in page or "hide-input" in page  # the set-up cell, folded
    assert re.search(r'<script[^>]+src="[^"]*_static/mathjax/tex-chtml-full\.js', page)
    for html_file in site.rglob("*.html"):
        remote = re.findall(r'<(?:script|link|img)[^>]+(?:src|href)="(https?://[^"]+)"',
                            html_file.read_text())
        assert not remote, f"{html_file.name} loads {remote}"
    assert (site / "glossary.html").is_file() and (site / "search.html").is_file()
    assert (site / "exercises" / f"{EXERCISES[0].stem}.html").is_file()
    assert any("running 1 lesson" in line for line in logs)
    logs.clear()
    build(tmp_path / "site", execute=True, root=root, mathjax=mathjax,
          cache_dir=tmp_path / "cache", jobs=1, log=logs.append)
    assert not any("running" in line for line in logs), logs


def test_a_missing_mathjax_is_a_clear_error(tmp_path):
    from course.book.site import find_mathjax

    with pytest.raises(BookError, match="npm install --prefix build/vendor"):
        find_mathjax(tmp_path)


def test_details_on_one_line_are_opened_so_their_formulas_are_markdown():
    from course.book.pages import open_details

    text = ("1. How many?\n   <details><summary>Answer</summary>$n + 1$ knots,\n"
            "   so $d$.</details>\n2. Next")
    assert open_details(text) == ("1. How many?\n   <details><summary>Answer</summary>\n\n"
                                  "   $n + 1$ knots,\n   so $d$.\n\n   </details>\n2. Next")
    spaced = "<details><summary>Model answer</summary>\n\n```python\nx = 1\n```\n\n</details>"
    assert open_details(spaced) == spaced


# --------------------------------------------------------------------------- the print page

def _built_page(path, body, head='<link rel="stylesheet" href="_static/book.css">'):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"<html><head><title>x</title>{head}</head><body>"
                    f'<article class="bd-article" role="main">{body}</article></body></html>',
                    encoding="utf-8")


def test_the_print_page_joins_every_page_in_order_and_keeps_figures_whole(tmp_path):
    from course.book.printing import PRINT_CSS, PrintError, page_order, print_page

    site = tmp_path / "site"
    _built_page(site / "index.html", '<h1>The course</h1><img src="_static/logo.png" alt="x">')
    for kind, stem in (("notebooks", "01-a"), ("notebooks", "02-b"), ("exercises", "01-e")):
        _built_page(site / kind / f"{stem}.html",
                    f'<h1>{stem}<a class="headerlink" href="#t">#</a></h1>'
                    f'<figure class="course-figure"><img src="../_static/figures/{stem}.png" '
                    f'alt="a curve"></figure>', head='<link href="../_static/book.css">')
    _built_page(site / "glossary.html", "<h1>Glossary</h1>")
    assert page_order(site, ["02-b", "01-a", "03-missing"], ["01-e"]) == [
        "index.html", "notebooks/02-b.html", "notebooks/01-a.html", "exercises/01-e.html",
        "glossary.html"]
    printed = print_page(site, ["01-a", "02-b"], ["01-e"]).read_text(encoding="utf-8")
    assert re.findall(r'data-page="([^"]+)"', printed) == [
        "index.html", "notebooks/01-a.html", "notebooks/02-b.html", "exercises/01-e.html",
        "glossary.html"]
    assert 'class="headerlink"' not in printed
    assert 'src="../_static/logo.png"' in printed                    # from the site's root
    assert 'src="../_static/figures/01-a.png"' in printed            # already one level down
    # Each page starts a sheet; figures, pictures and static explorers are never split,
    # and no picture is taller than a sheet (it would be split whatever the rule says).
    rules = {}
    for selectors, body in re.findall(r"([^{}]+)\{([^}]*)\}",
                                      re.sub(r"/\*.*?\*/", "", PRINT_CSS, flags=re.S)):
        for selector in selectors.split(","):
            rules[selector.strip()] = rules.get(selector.strip(), "") + body
    for selector in ("figure", "img", ".static-explorer", 'mjx-container[display="true"]'):
        assert "break-inside: avoid" in rules[selector], selector
    assert "break-before: page" in rules[".print-page"]
    assert re.search(r"max-height:\s*2[0-4]\dmm", PRINT_CSS)  # under A4's 297 mm less margins
    assert '<style media="print">' in printed
    with pytest.raises(PrintError, match="no built pages to print"):
        print_page(tmp_path / "empty", ["01-a"], [])
