"""Accessibility in Chromium: axe-core's WCAG 2.1 A/AA rules on every page and every slide,
and a real description as the alternative text of every image.

A small site with one page of each kind (a Bézier lesson, the fractals lesson, one
exercise page, the landing page, the glossary, search and the index of terms;
``COURSE_A11Y_ALL_LESSONS=1`` takes every lesson) is built with ``execute=True`` (lessons
come from ``build/book-cache`` when unchanged), and the same executed lessons are turned
into decks by ``python -m course slides``, which copies reveal.js into the decks' folder.
axe checks each slide of each deck in turn, with all its fragments shown; the image test
reads the website, the decks and the page the PDF is printed from. axe-core comes from the
npm registry (``build/vendor/node_modules/axe-core``, beside reveal.js). Without Chromium,
Playwright, the ``book`` extra, MathJax 3, reveal.js or axe-core the tests skip with the
reason; ``COURSE_REQUIRE_BROWSER=1`` (CI) makes that a failure.
"""

import html
import os
import re

import pytest

from tests.browser.conftest import REVEAL_DIR, ROOT, serve, unavailable

AXE = REVEAL_DIR.parent / "axe-core" / "axe.min.js"
LESSONS = sorted((ROOT / "notebooks").glob("*.ipynb"))
SMALL = ("04-bezier-curves", "13-fractals")
LOAD_TIMEOUT = 30_000
TYPESET_TIMEOUT = 30_000

#: The WCAG 2.1 A and AA rules, as the issue asks.
AXE_RUN = """async (context) => {
    const result = await axe.run(context || document, {
        runOnly: {type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']},
        resultTypes: ['violations']});
    return result.violations.map(v => ({id: v.id, impact: v.impact, help: v.help,
        nodes: v.nodes.slice(0, 4).map(n => n.target.join(' ') + ' :: ' + n.html.slice(0, 140)),
        count: v.nodes.length}));
}"""

#: Every <img>'s alt (null when there is none) and source.
IMAGES = """() => [...document.querySelectorAll('img')].map(i => ({
    alt: i.getAttribute('alt'), src: (i.getAttribute('src') || '').slice(0, 80)}))"""

#: An alternative text that is a file name, a path, a hash or a placeholder.
NOT_A_DESCRIPTION = re.compile(
    r"(?:^|/)[\w.-]+\.(?:png|jpe?g|gif|svg|webp)$|^[0-9a-f]{12,}|^\.\./|^_images|"
    r"^(?:image|figure|img|no description.*)$", re.IGNORECASE)


def bad_alt(alt):
    """Why ``alt`` is not a description of a figure, or None when it is one."""
    if alt is None:
        return "no alt attribute"
    text = " ".join(html.unescape(alt).split())
    if not text:
        return "an empty alt"
    if NOT_A_DESCRIPTION.search(text):
        return f"a file name or placeholder: {text[:80]!r}"
    if len(text.split()) < 4:
        return f"too short to describe a figure: {text!r}"
    return None


def test_bad_alt_tells_a_file_name_from_a_description():
    assert bad_alt("../_images/3fd7a9c2b1e0f4d5.png")
    assert bad_alt("3fd7a9c2b1e0f4d5a6b7.png")
    assert bad_alt("") and bad_alt(None) and bad_alt("Figure")
    assert bad_alt("No description has been provided for this image")
    assert bad_alt(None if False else "plot.png")
    assert bad_alt("A cubic Bézier curve with its 4 control points and control graph.") is None


def _axe_ready(browser):
    if not AXE.is_file():
        unavailable(f"no axe-core at {AXE} (npm install --prefix build/vendor axe-core)")
    return AXE.read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def axe_source(browser):
    return _axe_ready(browser)


@pytest.fixture(scope="module")
def small_build(tmp_path_factory, browser, axe_source, reveal_dir):
    """(site URL, site folder, decks URL, deck names) for the small course."""
    try:
        import jupyter_book  # noqa: F401
    except ImportError:
        unavailable("Jupyter Book is not installed (python -m pip install -e '.[book]')")
    import shutil

    from course.book.pages import BookError
    from course.book.site import CACHE_DIR, build, executed_lessons, find_mathjax
    from course.slides import build_deck, vendor_reveal

    try:
        mathjax = find_mathjax(os.environ.get("COURSE_MATHJAX_DIR"))
    except BookError as exc:
        unavailable(str(exc))
    base = tmp_path_factory.mktemp("a11y")
    root = base / "course"
    (root / "notebooks").mkdir(parents=True)
    (root / "exercises").mkdir()
    # The small site's lessons are found by name without their number (lessons get
    # renumbered); one not found is a failure, not a smaller site.
    small = {stem.split("-", 1)[-1] for stem in SMALL}
    # ``COURSE_A11Y_LESSONS=10,12`` takes the lessons whose file names start with those
    # numbers, to re-check a few after a fix.
    wanted = [w.strip() for w in os.environ.get("COURSE_A11Y_LESSONS", "").split(",")
              if w.strip()]
    if os.environ.get("COURSE_A11Y_ALL_LESSONS") == "1":
        chosen = LESSONS
    elif wanted:
        chosen = [p for p in LESSONS if any(p.stem.startswith(f"{w}-") for w in wanted)]
        assert len(chosen) == len(wanted), f"COURSE_A11Y_LESSONS={wanted}: found {chosen}"
    else:
        chosen = [p for p in LESSONS if p.stem.split("-", 1)[-1] in small]
        assert len(chosen) >= len(small), \
            f"no lesson named {sorted(small)} in {ROOT / 'notebooks'}"
    for path in chosen:
        shutil.copy2(path, root / "notebooks" / path.name)
    exercise = sorted((ROOT / "exercises").glob("*.ipynb"))[0]
    shutil.copy2(exercise, root / "exercises" / exercise.name)
    summary = build(base / "site", execute=True, root=root, mathjax=mathjax,
                    cache_dir=CACHE_DIR, jobs=1, log=lambda text: None)
    executed = executed_lessons(sorted((root / "notebooks").glob("*.ipynb")), CACHE_DIR,
                                log=lambda text: None)
    decks = base / "slides"
    prefix = vendor_reveal(reveal_dir, decks)
    import json

    import nbformat

    names = [build_deck(path, decks, reveal_prefix=prefix,
                        notebook=nbformat.reads(json.dumps(notebook), as_version=4)).name
             for path, notebook in executed.items()]
    with serve(summary["out"]) as site_url, serve(decks) as decks_url:
        yield site_url, summary["out"], decks_url, names


def _pages(site):
    """Every page of the website (the index of terms too; not the page the PDF is printed
    from, which the image test reads on its own)."""
    return sorted(str(p.relative_to(site)) for p in site.rglob("*.html")
                  if "_static" not in p.parts and "print" not in p.parts)


def _open(browser, url):
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    page.goto(url, wait_until="load", timeout=LOAD_TIMEOUT)
    return page


def _wait_typeset(page):
    if page.locator(".math").count():
        page.wait_for_function(
            "() => window.MathJax && MathJax.startup && MathJax.startup.promise",
            timeout=TYPESET_TIMEOUT)
        page.evaluate("() => MathJax.startup.promise.then(() => true)")
        page.wait_for_function(
            "() => [...document.querySelectorAll('.math')].every(m => "
            "m.querySelector('mjx-container'))", timeout=TYPESET_TIMEOUT)


def _report(where, violations):
    return "\n".join(f"{where}: {v['id']} ({v['impact']}, {v['count']} elements): {v['help']}\n"
                     + "\n".join(f"    {node}" for node in v["nodes"]) for v in violations)


def test_every_page_of_the_site_has_no_axe_violation(small_build, browser, axe_source,
                                                     screenshot_dir):
    site_url, site, _, _ = small_build
    pages = _pages(site)
    assert len(pages) >= 5, pages
    found = []
    for name in pages:
        page = _open(browser, f"{site_url}/{name}")
        try:
            _wait_typeset(page)
            page.add_script_tag(content=axe_source)
            violations = page.evaluate(AXE_RUN, None)
            if violations:
                found.append(_report(name, violations))
            if name.startswith("notebooks/") and screenshot_dir:
                page.screenshot(path=str(screenshot_dir / f"a11y-{name.replace('/', '-')}.png"))
        finally:
            page.close()
    print(f"axe checked {len(pages)} pages of the website")
    assert not found, "axe-core found WCAG 2.1 A/AA violations:\n" + "\n".join(found)


def test_every_image_of_the_site_and_of_its_print_has_a_description(small_build, browser):
    from course.book.printing import print_page

    site_url, site, _, _ = small_build
    lessons = sorted(p.stem for p in (site / "notebooks").glob("*.html"))
    exercises = sorted(p.stem for p in (site / "exercises").glob("*.html"))
    printed = print_page(site, lessons, exercises).relative_to(site).as_posix()
    problems, images = [], 0
    for name in [*_pages(site), printed]:
        page = _open(browser, f"{site_url}/{name}")
        try:
            for image in page.evaluate(IMAGES):
                images += 1
                why = bad_alt(image["alt"])
                if why:
                    problems.append(f"{name}: {image['src']}: {why}")
        finally:
            page.close()
    print(f"{images} images on {len(_pages(site)) + 1} pages, {len(problems)} without a "
          "description")
    assert images >= 10, "the executed lessons show figures, on their pages and in print"
    assert not problems, "\n".join(problems[:20])


def test_every_slide_of_every_deck_has_no_axe_violation_and_described_images(
        small_build, browser, axe_source, screenshot_dir):
    from course.slides import JS_GO_TO, open_deck

    _, _, decks_url, names = small_build
    found, problems, slides_seen, images = [], [], 0, 0
    for name in names:
        page = browser.new_page(viewport={"width": 1280, "height": 800})
        try:
            slides = open_deck(page, f"{decks_url}/{name}", timeout_ms=LOAD_TIMEOUT)
            page.add_script_tag(content=axe_source)
            seen = set()
            for h, v in slides:
                page.evaluate(JS_GO_TO, [h, v])
                page.wait_for_function(
                    "([h, v]) => { const i = window.__R.getIndices(); return i.h === h && "
                    "(i.v || 0) === v; }", arg=[h, v], timeout=LOAD_TIMEOUT)
                slides_seen += 1
                for violation in page.evaluate(AXE_RUN, ".reveal .slides section.present"):
                    key = (violation["id"], tuple(violation["nodes"]))
                    if key not in seen:
                        seen.add(key)
                        found.append(_report(f"{name} slide {h}.{v}", [violation]))
            for image in page.evaluate(IMAGES):
                images += 1
                why = bad_alt(image["alt"])
                if why:
                    problems.append(f"{name}: {why}")
            if screenshot_dir:
                page.screenshot(path=str(screenshot_dir / f"a11y-{name}.png"))
        finally:
            page.close()
    print(f"axe checked {slides_seen} slides of {len(names)} decks; {images} images, "
          f"{len(problems)} without a description")
    assert slides_seen >= len(names) * 3
    assert not found, "axe-core found WCAG 2.1 A/AA violations:\n" + "\n".join(found)
    assert not problems, "\n".join(problems[:20])


# ----------------------------------------------------------------------------- in print


def _squeeze(text):
    """Text without spaces or soft hyphens, ligatures spelt out (NFKC: the PDF's "ﬁ" is
    "fi"): PDF text and outlines join wrapped lines."""
    import unicodedata

    return re.sub(r"[\s\u00ad]+", "", unicodedata.normalize("NFKC", text))


#: Every element of the print page that is a figure or holds one, with its computed
#: ``break-inside`` under print media (the rule that keeps a page break out of it).
FIGURE_BREAKS = """() => [...document.querySelectorAll(
        'figure, img, .static-explorer, mjx-container[display="true"]')]
    .map(e => ({what: e.tagName + '.' + [...e.classList].join('.'),
                breakInside: getComputedStyle(e).breakInside}))"""


def _solution_lines(stem):
    """Squeezed lines of the solution code of exercise ``stem`` that its exercise lacks."""
    import json

    def sources(kind):
        cells = json.loads((ROOT / kind / f"{stem}.ipynb").read_text("utf-8"))["cells"]
        return ["".join(c["source"]) if isinstance(c["source"], list) else c["source"]
                for c in cells]

    exercise = _squeeze("".join(sources("exercises")))
    lines, inside = [], False
    for text in sources("solutions"):
        for line in text.splitlines():
            if "BEGIN SOLUTION" in line or "END SOLUTION" in line:
                inside = "BEGIN" in line
            elif inside and len(_squeeze(line)) >= 24 and _squeeze(line) not in exercise:
                lines.append(_squeeze(line))
    return lines


def test_the_course_prints_to_one_pdf_with_a_bookmark_per_page(small_build, browser,
                                                                 tmp_path):
    """Page count, outline, every lesson's and exercise's title, the glossary, no solution
    and no figure split by a page break, in the PDF ``python -m course book --pdf`` writes."""
    import hashlib
    import json

    try:
        import pypdf
    except ImportError:
        unavailable("pypdf is not installed (python -m pip install pypdf), needed to read "
                    "the PDF back")
    from course.book.pages import title
    from course.book.printing import page_order, print_pdf

    _, site, _, _ = small_build
    lessons = sorted(p.stem for p in (site / "notebooks").glob("*.html"))
    exercises = sorted(p.stem for p in (site / "exercises").glob("*.html"))
    assert lessons == sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb")
                             if p.stem in lessons) and exercises, (lessons, exercises)
    pdf = print_pdf(site, lessons, exercises, target=tmp_path / "course.pdf",
                    browser=browser)
    reader = pypdf.PdfReader(str(pdf))
    pages = page_order(site, lessons, exercises)
    assert pages[-1] == "glossary.html" and len(pages) == 2 + len(lessons) + len(exercises)

    # The outline: one top-level bookmark per page of the book, each on a new sheet.
    top = [item for item in reader.outline if not isinstance(item, list)]
    assert len(top) == len(pages), [item.title for item in top]
    starts = [reader.get_destination_page_number(item) for item in top]
    assert starts[0] == 0 and starts == sorted(set(starts)), starts
    assert len(reader.pages) > starts[-1]
    sheets = dict(zip(pages, (b - a for a, b in zip(starts, starts[1:] + [len(reader.pages)]))))
    assert all(sheets[f"notebooks/{stem}.html"] >= 2 for stem in lessons), sheets
    texts = [_squeeze(page.extract_text()) for page in reader.pages]
    text = "".join(texts)
    titles = [" ".join(item.title.split()) for item in top]

    def section(name):
        k = pages.index(name)
        return "".join(texts[starts[k]:starts[k] + sheets[name]])

    for kind, stems in (("notebooks", lessons), ("exercises", exercises)):
        for stem in stems:
            notebook = json.loads((ROOT / kind / f"{stem}.ipynb").read_text("utf-8"))
            heading = title(notebook, stem)
            assert _squeeze(heading) in section(f"{kind}/{stem}.html"), \
                f"{heading!r} is not on the pages of {kind}/{stem}"
            assert " ".join(heading.split()) in titles, (heading, titles)
    assert titles[-1].startswith("Glossary") and len(section("glossary.html")) > 500

    # The exercises come without their solutions.
    assert "BEGINSOLUTION" not in text and "ENDSOLUTION" not in text
    for stem in exercises:
        shown = section(f"exercises/{stem}.html")
        leaked = [line for line in _solution_lines(stem) if line in shown]
        assert not leaked, f"exercises/{stem}: solution code in the PDF: {leaked[:3]}"

    # No page break splits a figure: the print style keeps each whole, and no picture is
    # drawn on two sheets in a row (the two halves of a split one).
    page = browser.new_page()
    try:
        page.emulate_media(media="print")
        page.goto((site / "print" / "index.html").as_uri(), wait_until="load",
                  timeout=LOAD_TIMEOUT)
        _wait_typeset(page)
        figures = page.evaluate(FIGURE_BREAKS)
    finally:
        page.close()
    assert sum(f["what"].startswith("IMG") for f in figures) >= 5, figures
    split = sorted({f["what"] for f in figures if f["breakInside"] != "avoid"})
    assert not split, f"a page break may split {split}"
    seen = {}
    for k, sheet in enumerate(reader.pages):
        for image in sheet.images:
            digest = hashlib.sha256(image.data).hexdigest()
            if seen.get(digest) == k - 1:
                raise AssertionError(f"a picture ({image.name}) runs from sheet {k} to {k + 1}")
            seen[digest] = k
    assert seen, "the PDF shows the executed lessons' figures"


# ----------------------------------------------------------------------------- keyboard

#: The focused element: whether it shows a focus ring, and marks it as reached.
FOCUSED = """() => {
    const e = document.activeElement;
    if (!e || e === document.body) return null;
    const first = !e.dataset.courseReached;
    e.dataset.courseReached = '1';
    const s = getComputedStyle(e);
    const ring = (s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) >= 2)
        || (s.boxShadow !== 'none' && !/^rgba\\(0, 0, 0, 0\\)/.test(s.boxShadow));
    return {first, ring, tag: e.tagName, what: e.tagName + ' ' + (e.getAttribute('aria-label')
        || e.innerText || e.getAttribute('href') || '').trim().slice(0, 40)};
}"""

#: How many visible controls of each kind a page has (a closed <details> hides its content
#: but not its summary).
FOCUSABLE = """() => {
    const counts = {};
    [...document.querySelectorAll('a[href], button, input, select, textarea, summary, '
                                  + '[tabindex]:not([tabindex="-1"])')]
        .filter(e => !e.disabled && e.getClientRects().length
            && getComputedStyle(e).visibility !== 'hidden'
            && !e.closest('[inert], [aria-hidden="true"], dialog:not([open])')
            && !(e.closest('details:not([open])')
                 && e.closest('details:not([open])').querySelector(':scope > summary') !== e))
        .forEach(e => { counts[e.tagName] = (counts[e.tagName] || 0) + 1; });
    return counts;
}"""

MAX_TABS = 600


def test_every_control_of_every_page_is_reached_by_tab_with_a_visible_focus(small_build,
                                                                           browser):
    """Tab from the top until focus leaves the page or comes round again: every stop shows
    a focus ring, and as many controls of each kind are reached as the page shows.

    Counted by kind, not by element: MathJax attaches its menu to a formula again while
    the page is being tabbed through, which replaces the element that was reached.
    """
    from collections import Counter

    site_url, site, _, _ = small_build
    problems = []
    for name in _pages(site):
        page = _open(browser, f"{site_url}/{name}")
        try:
            _wait_typeset(page)  # MathJax replaces the formulas: tab once they are final
            reached = Counter()
            for _ in range(MAX_TABS):
                page.keyboard.press("Tab")
                focused = page.evaluate(FOCUSED)
                if focused is None or not focused["first"]:
                    break  # out of the page, or back at the start
                reached[focused["tag"]] += 1
                if not focused["ring"]:
                    problems.append(f"{name}: no visible focus on {focused['what']!r}")
            for tag, count in page.evaluate(FOCUSABLE).items():
                if reached[tag] < count:
                    problems.append(f"{name}: the keyboard reaches {reached[tag]} of the "
                                    f"{count} visible {tag} elements")
        finally:
            page.close()
    assert not problems, "\n".join(problems[:30])
