"""The course website in headless Chromium: every page, offline, typeset, with its figures.

The site is built once for this module with ``execute=True`` (lessons come from the cache
in ``build/book-cache`` when they have not changed) and served on loopback. Skipped with
the reason on a machine without Chromium, Playwright, the ``book`` extra or a local
MathJax 3, unless ``COURSE_REQUIRE_BROWSER=1`` (CI) makes that a failure. Screenshots of
the landing page, one lesson and one static explorer go to ``COURSE_SCREENSHOT_DIR``.
"""

import json
import os
import pathlib
import re

import pytest

from tests.browser.conftest import ROOT, is_blank, serve, unavailable
from tests.test_book import model_answers

LESSONS = sorted((ROOT / "notebooks").glob("*.ipynb"))
EXERCISES = sorted((ROOT / "exercises").glob("*.ipynb"))
#: Bounded waits, in milliseconds.
LOAD_TIMEOUT = 30_000
TYPESET_TIMEOUT = 30_000

#: TeX that MathJax would have replaced: display delimiters and common commands.
RAW_TEX = re.compile(r"\$\$|\\\(|\\\)|\\\[|\\\]|\\(?:frac|lambda|gamma|sum|mathbf|begin|end|"
                     r"left|right|binom|cdot|le|ge|in|dots|quad)\b")

#: The page's visible prose: no code, no scripts, no typeset math.
VISIBLE_TEXT = """() => {
  const copy = document.querySelector('main, article, body').cloneNode(true);
  copy.querySelectorAll('pre, code, script, style, mjx-container, .highlight, textarea, '
                        + '.cell_input, .output.text_plain, .output.stream')
      .forEach(n => n.remove());
  return copy.innerText;
}"""


@pytest.fixture(scope="module")
def book(tmp_path_factory, browser):
    """The built site: (base URL, summary, the executed lessons).

    Asks for ``browser`` first, so that without Chromium the tests skip before the build.
    """
    try:
        import jupyter_book  # noqa: F401
    except ImportError:
        unavailable("Jupyter Book is not installed (python -m pip install -e '.[book]')")
    from course.book.pages import BookError
    from course.book.site import CACHE_DIR, build, executed_lessons, find_mathjax

    try:
        mathjax = find_mathjax(os.environ.get("COURSE_MATHJAX_DIR"))
    except BookError as exc:
        unavailable(str(exc))
    out = tmp_path_factory.mktemp("book") / "site"
    summary = build(out, execute=True, mathjax=mathjax, log=lambda text: None)
    executed = executed_lessons(LESSONS, CACHE_DIR, log=lambda text: None)  # cached now
    with serve(summary["out"]) as url:
        yield url, summary, executed


def open_page(browser, url, site_url):
    """Open ``url``; return (page, JavaScript errors, requests that left the site)."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    errors, remote = [], []
    page.on("pageerror", lambda exc: errors.append(str(exc)))
    page.on("console", lambda message: errors.append(message.text)
            if message.type == "error" else None)
    # A blob: URL is made in the page (the embedded explorer's module), never fetched.
    page.on("request", lambda request: None if request.url.startswith((site_url, "data:", "blob:"))
            else remote.append(request.url))
    page.goto(url, wait_until="load", timeout=LOAD_TIMEOUT)
    return page, errors, remote


def wait_typeset(page):
    """Wait (bounded) until MathJax has typeset the page, if the page has formulas."""
    if page.locator(".math").count() == 0:
        return
    page.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise",
                           timeout=TYPESET_TIMEOUT)
    page.evaluate("() => MathJax.startup.promise.then(() => true)")
    page.wait_for_function(
        "() => [...document.querySelectorAll('.math')]"
        ".every(m => m.querySelector('mjx-container'))",
        timeout=TYPESET_TIMEOUT)


def check_page(page, errors, remote):
    wait_typeset(page)
    untypeset = page.evaluate(
        "() => [...document.querySelectorAll('.math')].filter(m => !m.querySelector("
        "'mjx-container')).map(m => m.textContent.slice(0, 60))")
    assert not untypeset, f"formulas not typeset: {untypeset[:3]}"
    raw = RAW_TEX.findall(page.evaluate(VISIBLE_TEXT))
    assert not raw, f"raw TeX visible on the page: {sorted(set(raw))}"
    assert not page.locator("mjx-merror").count(), "MathJax reported a TeX error"
    assert not remote, f"the page reached for the network: {remote}"
    assert not errors, f"JavaScript errors: {errors}"


def _expected_figures(notebook):
    """Pictures a lesson page must show: its image outputs (widget views excepted) and
    its static explorers; and how many browser-drawn explorers it embeds (drawn as SVG)."""
    from course.book.frames import MIME
    from course.book.pages import WIDGET_VIEW

    count = embedded = 0
    for cell in notebook["cells"]:
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            if MIME in data and "html" in data[MIME]:
                embedded += 1
            elif MIME in data or (WIDGET_VIEW not in data and
                                  any(key.startswith("image/") for key in data)):
                count += 1
    return count, embedded


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_lesson_page_is_offline_typeset_and_has_its_figures(lesson, book, browser,
                                                            screenshot_dir):
    url, summary, executed = book
    page, errors, remote = open_page(browser, f"{url}/notebooks/{lesson.stem}.html", url)
    try:
        check_page(page, errors, remote)
        expected, embedded = _expected_figures(executed[lesson])
        assert expected + embedded >= 1, f"{lesson.name} ran without making a single figure"
        shown = page.evaluate(
            "() => [...document.querySelectorAll('article img, main img')].filter("
            "i => i.complete && i.naturalWidth > 0 && i.closest('.cell_output, .output, figure'))"
            ".length")
        assert shown >= expected, f"{shown} figures shown, {expected} expected"
        page.wait_for_function(
            "n => [...document.querySelectorAll('.course-embedded-explorer')].filter("
            "e => e.querySelector('svg path')).length >= n", arg=embedded, timeout=LOAD_TIMEOUT)
        assert (page.locator("figure.static-explorer").count()
                + page.locator(".course-embedded-explorer").count()
                == summary["explorers"][lesson.stem])
        assert page.get_by_text("Download this notebook").count() >= 1
        assert page.get_by_text("python -m course lab").count() >= 1
        if lesson == LESSONS[min(4, len(LESSONS) - 1)]:
            shot = page.screenshot(full_page=False)
            (pathlib.Path(screenshot_dir) / f"book-lesson-{lesson.stem}.png").write_bytes(shot)
            assert not is_blank(shot)
    finally:
        page.close()


def _explorer_pages(summary):
    """One (page, explorer class) per kind of static explorer on the site."""
    seen = {}
    for stem in summary["lessons"]:
        text = (summary["out"] / "notebooks" / f"{stem}.html").read_text(encoding="utf-8")
        for name in re.findall(r'class="static-explorer" data-explorer="([^"]+)"', text):
            seen.setdefault(name, stem)
    return seen


def test_every_kind_of_static_explorer_moves_with_the_keyboard(book, browser, screenshot_dir):
    url, summary, _ = book
    kinds = _explorer_pages(summary)
    for name in ("BasisExplorer", "FittingExplorer", "KochExplorer", "MandelbrotExplorer"):
        assert name in kinds, f"no static {name} on any page"
    for name, stem in kinds.items():
        page, errors, remote = open_page(browser, f"{url}/notebooks/{stem}.html", url)
        try:
            figure = page.locator(f'figure.static-explorer[data-explorer="{name}"]').first
            figure.scroll_into_view_if_needed()
            image = figure.locator("img.static-explorer-image")
            slider = figure.locator("input.static-explorer-slider")
            page.wait_for_function("img => img.complete && img.naturalWidth > 0",
                                   arg=image.element_handle(), timeout=LOAD_TIMEOUT)
            before_src, before_png = image.get_attribute("src"), image.screenshot()
            at_end = slider.get_attribute("value") == slider.get_attribute("max")
            slider.focus()
            slider.press("ArrowLeft" if at_end else "ArrowRight")
            page.wait_for_function(
                "([img, old]) => img.getAttribute('src') !== old && img.complete "
                "&& img.naturalWidth > 0", arg=[image.element_handle(), before_src],
                timeout=LOAD_TIMEOUT)
            after_png = image.screenshot()
            assert after_png != before_png, f"{name}: the picture did not change"
            readout = figure.locator("output").inner_text()
            labels = json.loads(slider.get_attribute("data-labels"))
            assert readout == labels[int(slider.input_value())]
            assert "live explorer" in figure.inner_text()
            if name == "BasisExplorer":
                (pathlib.Path(screenshot_dir) / "book-static-explorer.png").write_bytes(
                    figure.screenshot())
            assert not remote and not errors, (remote, errors)
        finally:
            page.close()


def test_landing_glossary_and_exercise_pages(book, browser, screenshot_dir):
    url, summary, _ = book
    pages = ["index.html", "glossary.html"] + [f"exercises/{p.stem}.html" for p in EXERCISES]
    for name in pages:
        page, errors, remote = open_page(browser, f"{url}/{name}", url)
        try:
            check_page(page, errors, remote)
            text = page.inner_text("body")
            if name == "index.html":
                shot = page.screenshot()
                (pathlib.Path(screenshot_dir) / "book-landing.png").write_bytes(shot)
                assert not is_blank(shot)
                links = page.locator("article a[href^='notebooks/']")
                assert links.count() >= len(LESSONS)
            elif name == "glossary.html":
                from course.book.pages import KEY_WORDS

                for word in KEY_WORDS:
                    term = page.locator("dl.glossary dt", has_text=word).first
                    assert term.count(), f"{word} missing from the glossary"
                links = page.locator("dl.glossary dd a[href*='notebooks/']")
                assert links.count() >= len(KEY_WORDS)
                href = links.first.get_attribute("href")
                assert page.request.get(f"{url}/{href.split('#')[0]}").ok
            else:
                assert "BEGIN SOLUTION" not in text and "HIDDEN TESTS" not in text
                solution = ROOT / "solutions" / pathlib.Path(name).with_suffix(".ipynb").name
                if solution.is_file():
                    notebook = json.loads(solution.read_text(encoding="utf-8"))
                    leaked = [a for a in model_answers(notebook) if a in text]
                    assert not leaked, f"model answers on {name}: {leaked[:2]}"
                link = page.locator("a.course-download-link").first
                assert page.request.get(f"{url}/exercises/{link.get_attribute('href')}").ok
        finally:
            page.close()


def test_search_finds_cox(book, browser):
    url, _, _ = book
    page, errors, remote = open_page(browser, f"{url}/search.html?q=Cox", url)
    try:
        results = page.locator("#search-results ul.search li")
        results.first.wait_for(timeout=LOAD_TIMEOUT)
        hrefs = [results.nth(k).locator("a").first.get_attribute("href")
                 for k in range(results.count())]
        assert any("b-spline" in href for href in hrefs), hrefs
        assert not remote and not errors, (remote, errors)
    finally:
        page.close()


def test_a_lesson_opened_from_the_folder_works_without_a_server(book, browser):
    """file:// (a USB stick): the formulas are typeset and the slider works."""
    _, summary, _ = book
    stem = next(iter(_explorer_pages(summary).values()))  # a page with a static explorer
    target = (summary["out"] / "notebooks" / f"{stem}.html").as_uri()
    page, errors, remote = open_page(browser, target, "file://")
    try:
        check_page(page, errors, remote)
        image = page.locator("img.static-explorer-image").first
        slider = page.locator("input.static-explorer-slider").first
        before = image.get_attribute("src")
        slider.focus()
        slider.press("End" if slider.get_attribute("value") != slider.get_attribute("max")
                     else "Home")
        page.wait_for_function("([img, old]) => img.getAttribute('src') !== old",
                               arg=[image.element_handle(), before], timeout=LOAD_TIMEOUT)
    finally:
        page.close()


def test_the_site_stays_small(book):
    _, summary, _ = book
    assert summary["bytes"] <= 30_000_000, f"{summary['bytes'] / 1e6:.1f} MB"
    sizes = {}
    for path in (summary["out"] / "_static" / "explorers").iterdir():
        stem = path.name.rsplit("-", 1)[0]
        sizes[stem] = sizes.get(stem, 0) + path.stat().st_size
    assert sizes and max(sizes.values()) <= 400_000, max(sizes.items(), key=lambda kv: kv[1])
