"""What a lecturer would see wrong on a slide, measured in the browser with JavaScript.

Used by ``test_slides_browser.py``, and on its own to survey built decks::

    python -m tests.browser.slide_checks build/slides [--size 1280x800 --size 1024x768]

For each slide of each deck (every fragment shown) it reports:

* ``overflow``: elements that run past the slide's box (right or bottom, in px);
* ``hscroll``: code blocks and other boxes whose content is wider than the box itself
  (they scroll sideways or are cut off);
* ``vscroll``: boxes whose content is taller than the box (a scroll bar inside a slide);
* ``tex``: raw TeX left in the rendered prose (``$``, ``\\frac``, ``_{``) and
  plain-text subscripts (``P_k``) outside code;
* ``mathjax``: formulas MathJax has not finished, its preview still showing, errors;
* ``offcentre``: the content's left and right margins differ by more than 5 % of the slide.

Geometry is read with ``getBoundingClientRect`` (no screenshots), so a deck of 30
slides is checked in about a second at each size.
"""

import argparse
import json
import pathlib
import sys

from course.slides import JS_GO_TO, open_deck

#: Tolerance, in CSS pixels of the viewport, for rounding in layouts.
SLACK = 2.0
#: Largest allowed difference between the left and right margins (fraction of the width).
CENTRE_TOLERANCE = 0.05

#: The checks on the current slide (see the module docstring).
CHECK = r"""([slack, centreTol]) => {
    const R = window.__R, slide = R.getCurrentSlide();
    const box = document.querySelector('.reveal .slides').getBoundingClientRect();
    // The slide's logical box on screen (reveal.js scales 'width' x 'height' to fit).
    const scale = R.getScale ? R.getScale() : 1;
    const cfg = R.getConfig();
    const w = cfg.width * scale, h = cfg.height * scale;
    const left = box.left + (box.width - w) / 2, top = box.top + (box.height - h) / 2;
    const frame = {left, top, right: left + w, bottom: top + h};
    const view = {left: 0, top: 0, right: innerWidth, bottom: innerHeight};
    // What a closed <details> holds is not shown (Chromium still lays it out).
    const closed = el => { const d = el.closest('details:not([open])');
                           return d && d !== el && !el.closest('summary'); };
    const skip = el => (el.closest('aside.notes, script, style, .MJX_Assistive_MathML')
                        || closed(el));
    const label = el => {
        let s = el.tagName.toLowerCase();
        if (el.className && typeof el.className === 'string')
            s += '.' + el.className.trim().split(/\s+/).slice(0, 2).join('.');
        const text = (el.textContent || '').trim().replace(/\s+/g, ' ').slice(0, 50);
        return text ? `${s} "${text}"` : s;
    };
    const overflow = [], hscroll = [], vscroll = [];
    let worst = 0;
    // Code tokens are checked through their <pre> (thousands of spans otherwise).
    const outsideCode = '*:not(pre *):not(mjx-container *):not(.MathJax_CHTML *)';
    for (const el of slide.querySelectorAll(outsideCode)) {
        if (skip(el)) continue;
        const style = getComputedStyle(el);
        if (style.display === 'none' || style.visibility === 'hidden' && !el.closest('.fragment'))
            continue;
        const r = el.getBoundingClientRect();
        if (r.width < 1 || r.height < 1) continue;
        const past = Math.max(r.right - Math.min(frame.right, view.right),
                              r.bottom - Math.min(frame.bottom, view.bottom),
                              Math.max(frame.left, view.left) - r.left,
                              Math.max(frame.top, view.top) - r.top);
        if (past > slack) {
            worst = Math.max(worst, past);
            // report the innermost offenders only
            const below = c => c.getBoundingClientRect().bottom > frame.bottom + slack;
            if (![...el.children].some(below))
                overflow.push(`${label(el)} by ${Math.round(past)} px`);
        }
        if (el.closest('mjx-container, .MathJax_CHTML, .MathJax_Display')) continue;
        if (el.scrollWidth > el.clientWidth + 1 && el.clientWidth > 0 &&
            ['auto', 'scroll', 'hidden'].includes(style.overflowX))
            hscroll.push(`${label(el)}: ${el.scrollWidth} > ${el.clientWidth} px`);
        else if (el.tagName === 'PRE' && el.scrollWidth > el.clientWidth + 1)
            hscroll.push(`${label(el)}: ${el.scrollWidth} > ${el.clientWidth} px`);
        if (el.scrollHeight > el.clientHeight + 1 && el.clientHeight > 0 &&
            ['auto', 'scroll'].includes(style.overflowY))
            vscroll.push(`${label(el)}: ${el.scrollHeight} > ${el.clientHeight} px`);
    }
    // Raw TeX and plain-text subscripts in the rendered prose.
    const tex = [];
    const subRe = /(?<![\w\/.-])[A-Za-z\u0370-\u03ff]{1,3}_[A-Za-z0-9\u0370-\u03ff]+(?![\w\/.])/g;
    const prose = '.jp-RenderedMarkdown, .jp-RenderedHTML, .jp-RenderedText';
    for (const md of slide.querySelectorAll(prose)) {
        if (skip(md)) continue;
        const copy = md.cloneNode(true);
        copy.querySelectorAll('script, style, code, pre, .MathJax, .MathJax_Display, ' +
            '.MathJax_CHTML, .MathJax_Preview, .MJX_Assistive_MathML, mjx-container, ' +
            'a.anchor-link').forEach(n => n.remove());
        if (md.classList.contains('jp-RenderedText')) continue;  // printed output is code
        const text = copy.textContent;
        for (const m of text.matchAll(/\$[^$]*\$?|\\[A-Za-z]+|\\[()[\]]|[\^_]\{[^}]*\}?/g))
            tex.push(`raw TeX ${JSON.stringify(m[0].slice(0, 30))}`);
        for (const m of text.matchAll(subRe))
            tex.push(`plain-text subscript ${JSON.stringify(m[0])}`);
    }
    // MathJax: finished, no preview, no errors.
    const mathjax = [];
    if (window.MathJax && MathJax.Hub) {
        const cfg = MathJax.Hub.config;
        const previewOn = !(cfg['fast-preview'] && cfg['fast-preview'].disabled) &&
                          !(cfg.menuSettings && cfg.menuSettings.CHTMLpreview === false);
        if (previewOn)
            mathjax.push('MathJax fast preview is enabled (formulas show twice while typesetting)');
        for (const script of slide.querySelectorAll('script[type^="math/tex"]')) {
            if (!document.getElementById(script.id + '-Frame'))
                mathjax.push(`formula not typeset: ${script.textContent.slice(0, 40)}`);
        }
        for (const p of slide.querySelectorAll('.MathJax_Preview'))
            if (p.textContent.trim() && getComputedStyle(p).display !== 'none')
                mathjax.push(`preview still showing: ${p.textContent.trim().slice(0, 40)}`);
        for (const e of slide.querySelectorAll('.MathJax_Error, .merror, mjx-merror'))
            mathjax.push(`MathJax error: ${e.textContent.slice(0, 60)}`);
        if (slide.querySelector('.MathJax_Processing, .MathJax_Processed:not(script)') && false)
            mathjax.push('still processing');
    }
    // Centred: the content's left and right margins inside the slide's box.
    const parts = [...slide.querySelectorAll('p, li, h1, h2, h3, h4, h5, h6, pre, img, table, ' +
        '.MathJax_Display, .jp-InputArea-editor, .jp-OutputArea-output')].filter(el => !skip(el))
        .map(el => el.getBoundingClientRect()).filter(r => r.width > 1 && r.height > 1);
    const offcentre = [];
    let content = null;
    if (parts.length) {
        content = {left: Math.min(...parts.map(r => r.left)),
                   right: Math.max(...parts.map(r => r.right)),
                   top: Math.min(...parts.map(r => r.top)),
                   bottom: Math.max(...parts.map(r => r.bottom))};
        const gapL = content.left - frame.left, gapR = frame.right - content.right;
        if (Math.abs(gapL - gapR) > centreTol * w)
            offcentre.push(`left margin ${Math.round(gapL)} px, ` +
                           `right margin ${Math.round(gapR)} px`);
    }
    return {overflow: overflow.slice(0, 8), worst: Math.round(worst), hscroll: hscroll.slice(0, 8),
            vscroll: vscroll.slice(0, 8), tex: [...new Set(tex)].slice(0, 8),
            mathjax: mathjax.slice(0, 8), offcentre, frame, content};
}"""

PROBLEMS = ("overflow", "hscroll", "vscroll", "tex", "mathjax", "offcentre")


def check_slide(page, h, v, go=True):
    """Go to slide (h, v) with all fragments shown and return the check's findings.

    With ``go=False`` the slide already shown is checked as it is (after opening its
    answers, say).
    """
    if go:
        page.evaluate(JS_GO_TO, [h, v])
    return page.evaluate(CHECK, [SLACK, CENTRE_TOLERANCE])


def survey(browser, base_url, decks, sizes, screenshot_dir=None):
    """Check every slide of ``decks`` (file names under ``base_url``) at every size.

    Returns ``{(deck, size, h, v): findings}``; with ``screenshot_dir``, also saves
    ``<deck>-<W>x<H>-<h>-<v>.png`` for every slide.
    """
    results = {}
    for width, height in sizes:
        page = browser.new_page(viewport={"width": width, "height": height})
        try:
            for deck in decks:
                slides = open_deck(page, f"{base_url}/{deck}")
                for h, v in slides:
                    findings = check_slide(page, h, v)
                    results[(deck, f"{width}x{height}", h, v)] = findings
                    if screenshot_dir is not None:
                        stem = pathlib.Path(deck).name.split('.')[0]
                        name = f"{stem}-{width}x{height}-{h:02d}-{v:02d}.png"
                        page.screenshot(path=str(pathlib.Path(screenshot_dir) / name))
        finally:
            page.close()
    return results


def summary(results):
    """Counts per problem: how many slides have it."""
    counts = {name: sum(bool(f[name]) for f in results.values()) for name in PROBLEMS}
    counts["slides"] = len(results)
    counts["clean"] = sum(not any(f[name] for name in PROBLEMS) for f in results.values())
    return counts


def main(argv=None):
    from playwright.sync_api import sync_playwright

    from tests.browser.conftest import CHROMIUM, CHROMIUM_FLAGS, serve

    parser = argparse.ArgumentParser(prog="python -m tests.browser.slide_checks")
    parser.add_argument("folder",
                        help="a folder of *.slides.html decks (node_modules beside or above)")
    parser.add_argument("--root", help="the folder to serve (default: the parent of FOLDER)")
    parser.add_argument("--size", action="append", help="WxH (default 1280x800 and 1024x768)")
    parser.add_argument("--verbose", "-v", action="store_true")
    parser.add_argument("--screenshots", help="save a PNG of every slide here")
    args = parser.parse_args(argv)
    folder = pathlib.Path(args.folder).resolve()
    root = pathlib.Path(args.root).resolve() if args.root else folder.parent
    sizes = [tuple(map(int, s.split("x"))) for s in (args.size or ["1280x800", "1024x768"])]
    decks = sorted(p.relative_to(root).as_posix() for p in folder.glob("*.slides.html"))
    if args.screenshots:
        pathlib.Path(args.screenshots).mkdir(parents=True, exist_ok=True)
    with sync_playwright() as playwright, serve(root) as url:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS)
        results = survey(browser, url, decks, sizes, args.screenshots)
        browser.close()
    for key, findings in results.items():
        bad = {k: findings[k] for k in PROBLEMS if findings[k]}
        if bad and args.verbose:
            print(key, json.dumps(bad, ensure_ascii=False))
    print(json.dumps(summary(results)))
    for size in {k[1] for k in results}:
        part = {k: f for k, f in results.items() if k[1] == size}
        print(size, json.dumps(summary(part)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
