"""The course in print: ``python -m course book --pdf`` writes ``OUT/course.pdf``.

One PDF of the whole course, printed by the same Chromium the browser tests use (Debian's
``chromium``, driven by Playwright), from the built website:

1. :func:`print_page` joins the article of every page, in the book's order (the landing
   page, the lessons, the exercises without solutions, the glossary), into one HTML page,
   ``OUT/print/index.html``, with the site's style sheets, its local MathJax 3 and
   :data:`PRINT_CSS`: each page starts a new sheet, a figure or a formula is never split
   by a page break (``break-inside: avoid``), a static explorer shows its picture without
   its slider, folded code stays folded;
2. :func:`print_pdf` opens it, waits (bounded) for MathJax to typeset every formula and
   every picture to load, and prints it with ``page.pdf()`` on A4, with the document
   outline made from the headings (one top-level bookmark per page: each lesson's title)
   and a tagged PDF for screen readers.

Nothing is fetched from the network: the page refers to the site's own files.
"""

import html
import pathlib
import re

#: Style for print only: page breaks and what a sheet of paper cannot do.
PRINT_CSS = """
@page { size: A4; margin: 16mm 14mm 18mm 14mm; }
html, body { background: #fff !important; }
body { font-size: 11pt; }
.print-page { break-before: page; }
.print-page:first-child { break-before: auto; }
.print-top { height: 1px; }
figure, img, .cell_output img, .static-explorer, mjx-container[display="true"],
.math.notranslate.nohighlight, table, pre, .admonition {
  break-inside: avoid; page-break-inside: avoid;
}
h1, h2, h3, h4 { break-after: avoid; page-break-after: avoid; }
/* Chromium drops the space where a heading wraps from the bookmark it makes of it
   ("what thechapter"); a preserved space survives the line break. */
h1, h2, h3 { white-space: pre-wrap; }
img { max-width: 100% !important; height: auto !important; }
/* A picture taller than a sheet would be split whatever break-inside says. */
img { max-height: 230mm; object-fit: contain; }
.static-explorer-control, .static-explorer-note, .headerlink, .copybtn,
.toggle-details__summary + *:not(details) { display: none !important; }
a { color: inherit; text-decoration: underline; }
"""

#: The pages of the book in print order, given the lessons' and exercises' stems.
_ARTICLE = re.compile(r'<article class="bd-article"[^>]*>(?P<body>.*)</article>', re.S)
_HEADERLINK = re.compile(r'<a class="headerlink"[^>]*>.*?</a>', re.S)
_HEAD = re.compile(r"<head>(?P<head>.*?)</head>", re.S)
_RELATIVE = re.compile(r'(?P<attr>\b(?:src|href|data-frames))="(?P<url>[^"#][^"]*)"')


class PrintError(RuntimeError):
    """The PDF could not be printed (no Chromium or Playwright, a page that never loaded)."""


def _rebase(body):
    """Make the relative URLs of a page at the site's root work from ``OUT/print/``."""
    def fix(match):
        url = match["url"]
        if re.match(r"[a-z]+:|/|\.\./", url):
            return match[0]
        return f'{match["attr"]}="../{url}"'

    return _RELATIVE.sub(fix, body)


def page_order(site, lessons, exercises):
    """The built pages of the book in print order (paths relative to ``site``)."""
    names = (["index.html"] + [f"notebooks/{stem}.html" for stem in lessons]
             + [f"exercises/{stem}.html" for stem in exercises] + ["glossary.html"])
    return [name for name in names if (pathlib.Path(site) / name).is_file()]


def print_page(site, lessons, exercises):
    """Write ``site/print/index.html``, every page's article in order; return its path."""
    site = pathlib.Path(site)
    pages = page_order(site, lessons, exercises)
    if not pages:
        raise PrintError(f"{site}: no built pages to print (build the site first)")
    head = _HEAD.search((site / pages[min(1, len(pages) - 1)]).read_text(encoding="utf-8"))
    head = head["head"] if head else ""
    if "/" not in pages[min(1, len(pages) - 1)]:
        head = _rebase(head)
    head = re.sub(r"<title>.*?</title>", "<title>Three Dimensional Curves: the course</title>",
                  head, flags=re.S)
    sections = []
    for name in pages:
        found = _ARTICLE.search((site / name).read_text(encoding="utf-8"))
        if not found:
            raise PrintError(f"{site / name}: no article to print")
        body = found["body"] if "/" in name else _rebase(found["body"])
        body = _HEADERLINK.sub("", body)  # "#" links beside headings mean nothing on paper
        # The 1-pixel block before the title: without it Chromium writes the first line of a
        # heading that starts a printed page twice into the PDF's outline.
        sections.append(f'<section class="print-page" data-page="{html.escape(name)}">\n'
                        f'<div class="print-top" aria-hidden="true"></div>\n{body}\n</section>')
    target = site / "print" / "index.html"
    target.parent.mkdir(exist_ok=True)
    target.write_text(
        "<!DOCTYPE html>\n<html lang=\"en\" data-theme=\"light\">\n<head>\n" + head
        + f"\n<style media=\"print\">{PRINT_CSS}</style>\n</head>\n<body>\n<main>\n"
        + "\n".join(sections) + "\n</main>\n</body>\n</html>\n", encoding="utf-8")
    return target


#: JavaScript: true once MathJax (if the page has formulas) has typeset and images loaded.
_READY = """() => {
    const images = [...document.images].every(i => i.complete);
    const math = document.querySelectorAll('.math').length === 0 || (window.MathJax
        && MathJax.startup && MathJax.startup.document
        && [...document.querySelectorAll('.math')].every(m => m.querySelector('mjx-container')));
    return images && math;
}"""


def print_pdf(site, lessons, exercises, target=None, timeout_ms=120_000, browser=None):
    """Print the built site as one PDF (``site/course.pdf`` by default); return its path.

    ``browser``: a Playwright Chromium browser to print with (default: launch Debian's
    Chromium, or ``$COURSE_CHROMIUM``, for this call).

    Raises
    ------
    PrintError
        Without Playwright or Chromium, or when the page does not finish typesetting
        within ``timeout_ms``.
    """
    import os
    import shutil

    site = pathlib.Path(site).resolve()
    target = pathlib.Path(target) if target is not None else site / "course.pdf"
    page_file = print_page(site, lessons, exercises)
    if browser is not None:
        _print(browser, page_file, target, timeout_ms)
        return target
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as exc:
        raise PrintError("--pdf needs Playwright (python -m pip install -e '.[book]' "
                         "playwright)") from exc
    chromium = os.environ.get("COURSE_CHROMIUM", "/usr/bin/chromium")
    chromium = chromium if os.path.isfile(chromium) else shutil.which(chromium)
    if not chromium:
        raise PrintError("--pdf prints with Chromium (Debian: apt-get install chromium, or "
                         "set COURSE_CHROMIUM)")
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=chromium, args=[
            "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
            "--allow-file-access-from-files", "--disable-background-networking"])
        try:
            _print(browser, page_file, target, timeout_ms)
        finally:
            browser.close()
    return target


def _print(browser, page_file, target, timeout_ms):
    from playwright.sync_api import Error

    page = browser.new_page()
    try:
        page.emulate_media(media="print")
        page.goto(page_file.as_uri(), wait_until="load", timeout=timeout_ms)
        try:
            page.wait_for_function(_READY, timeout=timeout_ms)
            page.evaluate("() => window.MathJax && MathJax.startup ? "
                          "MathJax.startup.promise.then(() => true) : true")
        except Error as exc:
            raise PrintError(f"{page_file}: the formulas or pictures did not finish "
                             f"loading within {timeout_ms / 1000:.0f} s") from exc
        target.parent.mkdir(parents=True, exist_ok=True)
        page.pdf(path=str(target), format="A4", print_background=True, outline=True,
                 tagged=True, display_header_footer=True,
                 header_template="<span></span>",
                 footer_template='<div style="font-size:8pt;width:100%;text-align:center;'
                                 'color:#444"><span class="pageNumber"></span> / '
                                 '<span class="totalPages"></span></div>',
                 margin={"top": "16mm", "bottom": "18mm", "left": "14mm",
                         "right": "14mm"})
    finally:
        page.close()
