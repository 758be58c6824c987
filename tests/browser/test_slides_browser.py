"""Every lesson deck opens in headless Chromium with a local reveal.js and steps forward."""

import pathlib
import re

import nbformat
import pytest

from course.slides import build_deck, count_slides, prepare
from tests.browser.conftest import ROOT, is_blank, serve

LESSONS = sorted((ROOT / "notebooks").glob("*.ipynb"))


@pytest.fixture(scope="module")
def site(tmp_path_factory, reveal_dir):
    """A folder holding every deck and the reveal.js copy beside them, served on loopback."""
    root = tmp_path_factory.mktemp("site")
    # The whole node_modules folder (reveal.js, require.js, jQuery, MathJax), linked in.
    (root / "node_modules").symlink_to(reveal_dir.resolve().parent, target_is_directory=True)
    for lesson in LESSONS:
        build_deck(lesson, root / "slides", reveal_prefix=root / "node_modules" / "reveal.js")
    with serve(root) as url:
        yield url


def reveal_call(page, module, expression):
    """Evaluate ``expression`` (of ``R``, the deck's Reveal object) through require.js.

    nbconvert's deck loads reveal.js as an AMD module, so there is no global ``Reveal``;
    asking require.js for the module the deck loaded returns that very instance.
    """
    return page.evaluate(
        "([module, body]) => new Promise(done => require([module], R => done(new Function('R', "
        "'return ' + body)(R))))", [module, expression])


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_deck_opens_counts_and_steps(lesson, site, browser, screenshot_dir):
    expected = count_slides(prepare(nbformat.read(lesson, as_version=4)))
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    errors, failed, remote = [], [], []
    page.on("pageerror", lambda exc: errors.append(str(exc)))
    page.on("requestfailed", lambda request: failed.append(request.url))
    page.on("request", lambda request: None if request.url.startswith((site, "data:"))
            else remote.append(request.url))
    try:
        response = page.goto(f"{site}/slides/{lesson.stem}.slides.html", wait_until="load",
                             timeout=30_000)
        module = re.search(r'"([^"]*dist/reveal\.js)"', response.text()).group(1)
        page.wait_for_selector(".reveal.ready", timeout=30_000)
        assert reveal_call(page, module, "R.isReady()")
        assert reveal_call(page, module, "R.getTotalSlides()") == expected
        assert reveal_call(page, module, "R.hasPlugin('notes')"), "speaker notes plugin not loaded"
        reveal_call(page, module, "R.next()")
        page.wait_for_timeout(400)
        indices = reveal_call(page, module, "R.getIndices()")
        assert indices["h"] + indices["v"] >= 1, "Reveal.next() did not move"
        shot = page.screenshot()
        (pathlib.Path(screenshot_dir) / f"{lesson.stem}-slide-2.png").write_bytes(shot)
        assert not is_blank(shot), "the second slide rendered blank"
        assert not failed, f"files of the deck failed to load: {failed}"
        assert not remote, f"the deck reached for the network: {remote}"
        assert not errors, f"JavaScript errors: {errors}"
    finally:
        page.close()
