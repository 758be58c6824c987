"""Every slide of every lesson deck, as a lecturer projects it, at 1280x800 and 1024x768.

The lessons are executed once per session (two at a time), so the decks hold the real
figures; one Chromium serves all the tests, and each deck is stepped through once per
size with every fragment shown. What is measured comes from ``slide_checks.CHECK``
(geometry by ``getBoundingClientRect``, no screenshots), and each test asserts one thing
a lecturer would notice, naming the slides where it fails:

* nothing runs off the slide, and no box scrolls (sideways or down);
* the content is centred (prompts hidden);
* MathJax has finished every formula, its fast preview (the double rendering) is off;
* no raw TeX and no plain-text subscripts such as ``P_k`` are left in the prose;
* the deck loads everything locally, has no JavaScript errors, and speaker notes work;
* a slide with answers (``<details>``) still fits with every answer opened, as a lecturer
  clicks them open in class (the deck refits the slide; those findings are named
  ``"... answers open"``);
* no slide fits only by shrinking much: its type is at least :data:`MIN_TYPE_SCALE` of the
  theme's and its figures at least :data:`MIN_SHOWN_FIGURE` of their full size (what
  ``course.slides`` gave them times what the deck's own fit took off).

With ``COURSE_SCREENSHOT_DIR`` set, a PNG of every slide at both sizes is saved there.
"""

import os
import pathlib
import re
from concurrent.futures import ThreadPoolExecutor

import nbformat
import pytest

from course.slides import build_deck, count_slides, figure_scales, open_deck, prepare
from tests.browser.conftest import ROOT, is_blank, serve
from tests.browser.slide_checks import check_slide

#: ``COURSE_SLIDES_ONLY="09 18"`` surveys only the decks whose names start so (a quick look
#: at the decks one is changing; CI surveys every deck).
ONLY = tuple(os.environ.get("COURSE_SLIDES_ONLY", "").split())
LESSONS = [path for path in sorted((ROOT / "notebooks").glob("*.ipynb"))
           if not ONLY or path.stem.startswith(ONLY)]
SIZES = ((1280, 800), (1024, 768))
#: The deck's fit may shrink a slide's type to 70 %; on a projector the course's decks may
#: only ever need a modest shrink.
MIN_TYPE_SCALE = 0.85
#: The least share of a figure's full size (its natural size, at most the slide's width)
#: that it may be shown at: its 13 pt labels are then still about 11 px on the slide.
MIN_SHOWN_FIGURE = 0.6

#: JavaScript: what the deck's fit did to the slide shown (see the template).
JS_FIT = """() => { const s = window.__R.getCurrentSlide();
    return {fit: s.dataset.courseFit || 'unset',
            figures: parseFloat(s.dataset.courseFigureScale || 'NaN'),
            type: parseFloat(s.dataset.courseTypeScale || 'NaN')}; }"""


@pytest.fixture(scope="session")
def site(tmp_path_factory, browser, reveal_dir):
    """Every lesson executed and built once; the folder served on loopback.

    Asks for ``browser`` first, so that without Chromium the tests skip before the lessons
    are executed (75 s of the floors phase, where reveal.js is present but Chromium is not).

    Returns ``(url, {stem: executed notebook})``.
    """
    from course.notebook_tools import execute

    root = tmp_path_factory.mktemp("site")
    (root / "node_modules").symlink_to(reveal_dir.resolve().parent, target_is_directory=True)

    def run(lesson):
        notebook = nbformat.read(lesson, as_version=4)
        execute(notebook, lesson, timeout=300)
        build_deck(lesson, root / "slides", reveal_prefix=root / "node_modules" / "reveal.js",
                   notebook=notebook)
        return lesson.stem, notebook

    with ThreadPoolExecutor(2) as pool:
        notebooks = dict(pool.map(run, LESSONS))
    with serve(root) as url:
        yield url, notebooks


@pytest.fixture(scope="session")
def survey(site, browser):
    """``survey(stem)`` -> {"slides", "findings", "total", "notes", "errors", ...} (cached).

    One page per size, reused for every deck; every slide visited once per size.
    """
    url, _ = site
    folder = os.environ.get("COURSE_SCREENSHOT_DIR")
    shots = pathlib.Path(folder) / "slides" if folder else None
    if shots:
        shots.mkdir(parents=True, exist_ok=True)
    pages, cache = {}, {}

    def page_for(size):
        if size not in pages:
            page = browser.new_page(viewport={"width": size[0], "height": size[1]})
            log = {"errors": [], "failed": [], "remote": []}
            page.on("pageerror", lambda exc: log["errors"].append(str(exc)))
            # (Chromium asks every new page's server for /favicon.ico; the decks have none.)
            page.on("console", lambda m: log["errors"].append(m.text) if m.type == "error"
                    and not m.location.get("url", "").endswith("/favicon.ico") else None)
            page.on("requestfailed", lambda request: log["failed"].append(
                f"{request.url} ({request.failure})"))
            page.on("response", lambda response: log["failed"].append(
                f"{response.status} {response.url}") if response.status >= 400
                and not response.url.endswith("/favicon.ico") else None)
            page.on("request", lambda request: None if request.url.startswith((url, "data:"))
                    else log["remote"].append(request.url))
            pages[size] = (page, log)
        return pages[size]

    def measure(stem):
        if stem in cache:
            return cache[stem]
        result = {"findings": {}, "errors": [], "failed": [], "remote": []}
        for size in SIZES:
            page, log = page_for(size)
            for key in log:
                log[key].clear()
            slides = open_deck(page, f"{url}/slides/{stem}.slides.html")
            result["slides"] = slides
            result["total"] = page.evaluate("() => window.__R.getTotalSlides()")
            result["notes_plugin"] = page.evaluate("() => window.__R.hasPlugin('notes')")
            notes = []
            for h, v in slides:
                name = f"{size[0]}x{size[1]} slide {h}.{v}"
                result["findings"][name] = check_slide(page, h, v)
                result.setdefault("fit", {})[name] = page.evaluate(JS_FIT)
                text = page.evaluate("() => window.__R.getSlideNotes() || ''")
                if text.strip():
                    notes.append(text)
                if shots:
                    shot = f"{stem}-{size[0]}x{size[1]}-{h:02d}-{v:02d}.png"
                    page.screenshot(path=str(shots / shot))
                if open_answers(page):
                    # The lecturer clicks every answer open: the deck refits the slide.
                    opened = f"{name} answers open"
                    result["findings"][opened] = check_slide(page, h, v, go=False)
                    result["fit"][opened] = page.evaluate(JS_FIT)
                    result["opened"] = result.get("opened", 0) + 1
                    if shots:
                        shot = f"{stem}-{size[0]}x{size[1]}-{h:02d}-{v:02d}-open.png"
                        page.screenshot(path=str(shots / shot))
            result["notes"] = notes
            result["blank"] = is_blank(page.screenshot()) if size == SIZES[0] else False
            for key in ("errors", "failed", "remote"):
                result[key] += log[key]
        cache[stem] = result
        return result

    yield measure
    for page, _ in pages.values():
        page.close()


#: JavaScript: open every closed <details> of the slide shown; returns the deck fit's run
#: count before, or -1 when there is nothing to open.
JS_OPEN_ANSWERS = """() => { const s = window.__R.getCurrentSlide();
    const closed = [...s.querySelectorAll('details:not([open])')];
    if (!closed.length) return -1;
    const runs = Number(s.dataset.courseFitRuns || 0);
    closed.forEach(d => { d.open = true; });
    return runs; }"""


def open_answers(page):
    """Open the answers (``<details>``) on the slide shown and wait for the deck to refit.

    Returns False when the slide has none. The wait is a bounded poll on the fit's run
    count, which the deck's ``toggle`` handler raises once per opened box.
    """
    runs = page.evaluate(JS_OPEN_ANSWERS)
    if runs < 0:
        return False
    page.wait_for_function(
        "runs => Number(window.__R.getCurrentSlide().dataset.courseFitRuns || 0) > runs",
        arg=runs, timeout=10_000)
    return True


def slide_index(name):
    """``(h, v)`` from a finding's name such as ``"1280x800 slide 3.0 answers open"``."""
    h, v = re.search(r"slide (\d+)\.(\d+)", name).groups()
    return int(h), int(v)


def failures(result, *kinds):
    """``{slide: [problems]}`` for the slides with any of ``kinds`` of problem."""
    found = {}
    for slide, findings in result["findings"].items():
        problems = [f"{kind}: {item}" for kind in kinds for item in findings[kind]]
        if problems:
            found[slide] = problems[:4]
    return found


def report(found):
    return "\n".join(f"  {slide}: {problems}" for slide, problems in list(found.items())[:12])


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_deck_loads_locally_counts_its_slides_and_keeps_speaker_notes(lesson, site, survey):
    _, notebooks = site
    result = survey(lesson.stem)
    assert result["total"] == count_slides(prepare(notebooks[lesson.stem]))
    assert result["total"] == len(result["slides"]) >= 2
    assert not result["blank"], "the last slide rendered blank"
    assert result["notes_plugin"], "speaker notes plugin not loaded"
    expected_notes = sum(cell.get("metadata", {}).get("slideshow", {}).get("slide_type") == "notes"
                         for cell in prepare(notebooks[lesson.stem])["cells"])
    if expected_notes:
        assert result["notes"], "the lesson has speaker notes, but no slide shows any"
    assert not result["failed"], f"files of the deck failed to load: {result['failed']}"
    assert not result["remote"], f"the deck reached for the network: {result['remote']}"
    assert not result["errors"], f"JavaScript errors: {result['errors']}"


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_every_slide_fits_the_screen_and_nothing_scrolls(lesson, survey):
    found = failures(survey(lesson.stem), "overflow", "hscroll", "vscroll")
    assert not found, f"{len(found)} slides run off the screen or scroll:\n{report(found)}"


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_every_slide_is_centred(lesson, survey):
    found = failures(survey(lesson.stem), "offcentre")
    assert not found, f"{len(found)} slides are off centre:\n{report(found)}"


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_mathjax_finished_every_formula_without_a_preview(lesson, survey):
    found = failures(survey(lesson.stem), "mathjax")
    assert not found, f"{len(found)} slides with MathJax problems:\n{report(found)}"


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_no_raw_tex_or_plain_text_subscripts_in_the_prose(lesson, survey):
    found = failures(survey(lesson.stem), "tex")
    assert not found, f"{len(found)} slides show raw TeX or P_k-style subscripts:\n{report(found)}"


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_no_slide_fits_only_by_shrinking_its_type_or_figures_much(lesson, site, survey):
    _, notebooks = site
    result = survey(lesson.stem)
    given = figure_scales(prepare(notebooks[lesson.stem])["cells"])
    assert len(given) == len(result["slides"])
    found = {}
    for name, fit in result["fit"].items():
        index = result["slides"].index(list(slide_index(name)))
        problems = []
        if not fit["type"] >= MIN_TYPE_SCALE:  # (NaN: the deck's fit never ran)
            problems.append(f"type at {fit['type']:.0%} ({fit['fit']})")
        shown = given[index] * fit["figures"] * fit["type"]
        if not shown >= MIN_SHOWN_FIGURE:
            problems.append(f"a figure at {shown:.0%} of its full size ({given[index]:.0%} "
                            f"from course.slides, then {fit['figures']:.0%} and type "
                            f"{fit['type']:.0%} in the deck)")
        if problems:
            found[name] = problems
    assert not found, f"{len(found)} slides shrink to fit:\n{report(found)}"


def test_the_checks_catch_what_they_look_for(browser, tmp_path, reveal_dir):
    """The measuring itself: a deck built to break every rule is caught on every count."""
    from nbformat.v4 import new_markdown_cell, new_notebook

    long_line = "x = [" + ", ".join(str(i) for i in range(60)) + "]"
    notebook = new_notebook(cells=[
        new_markdown_cell("# Title\n\nThe points P_k and $P_{k+1}$ and raw \\frac{a}{b}.",
                          metadata={"slideshow": {"slide_type": "slide"}}),
        new_markdown_cell("\n\n".join(f"Paragraph {i} " + "word " * 60 for i in range(12)),
                          metadata={"slideshow": {"slide_type": "slide"}}),
        new_markdown_cell("A question?\n\n<details><summary>Answer</summary>\n\n"
                          + "\n\n".join(f"Line {i} " + "word " * 60 for i in range(12))
                          + "\n\n</details>",
                          metadata={"slideshow": {"slide_type": "slide"}}),
    ])
    root = tmp_path
    (root / "node_modules").symlink_to(reveal_dir.resolve().parent, target_is_directory=True)
    path = root / "broken.ipynb"
    nbformat.write(notebook, path)
    # Built with fit=False and the default nbconvert look, so nothing is fixed for it.
    import course.slides as slides

    exporter = slides._exporter(root / "node_modules" / "reveal.js", root)
    body, _ = exporter.from_notebook_node(slides.prepare(notebook, fit=False))
    body = re.sub(r"<style type=\"text/css\">\s*/\* The course's deck theme.*?</style>", "",
                  body, flags=re.S)
    body = body.replace('"fast-preview": {disabled: true},', "").replace(
        "menuSettings: {CHTMLpreview: false},", "")
    broken = body.replace("</section>", f"<pre>{long_line * 3}</pre></section>", 1)
    (root / "broken.slides.html").write_text(broken)
    page = browser.new_page(viewport={"width": 1024, "height": 768})
    try:
        with serve(root) as url:
            slides_found = open_deck(page, f"{url}/broken.slides.html")
            first = check_slide(page, *slides_found[0])
            second = check_slide(page, *slides_found[1])
            squeezed = page.evaluate(JS_FIT)
            closed = check_slide(page, *slides_found[2])
            assert open_answers(page), "the answer box was not found"
            opened = check_slide(page, *slides_found[2], go=False)
            refit = page.evaluate(JS_FIT)
    finally:
        page.close()
    assert any("P_k" in item for item in first["tex"]), first["tex"]
    assert any("frac" in item for item in first["tex"]), first["tex"]
    assert first["hscroll"] or first["overflow"], "a 900-character line went unnoticed"
    assert first["mathjax"], "MathJax's preview was left on but not reported"
    assert second["overflow"], "twelve long paragraphs on one slide went unnoticed"
    assert squeezed["fit"] == "zoomed" and squeezed["type"] < MIN_TYPE_SCALE, squeezed
    assert not closed["overflow"], "a closed answer box was measured as if open"
    assert opened["overflow"], "an opened answer box that runs off the slide went unnoticed"
    assert refit["fit"] == "zoomed", f"the deck did not refit when the answer opened: {refit}"
