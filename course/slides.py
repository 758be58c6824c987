"""Lecture slides from the lesson notebooks: ``python -m course slides``.

An instructor teaches from the same notebooks a student studies. Each cell's
``metadata.slideshow.slide_type`` (slide / subslide / fragment / skip / notes) decides its
place in a reveal.js deck, which nbconvert's ``SlidesExporter`` writes.

What never reaches a deck:

* set-up cells (``slide_type`` "skip", or the tag ``setup``);
* solution cells (nbgrader's ``solution`` metadata, the tag ``solution``, or a
  ``BEGIN SOLUTION`` region);
* live widget views, which need a running kernel: an explorer's static image (the
  ``image/png`` it displays beside its widget) is kept in their place.

Every slide fits the screen. The course's deck is a 1280 x 800 slide that reveal.js
scales to the projector (so it fits 1024 x 768 too). Before the deck is written,
:func:`fit_slides` estimates each cell's height on such a slide (text, code that wraps,
figures) and

* starts a new vertical slide (a *subslide*, titled "... (continued)") where a slide
  would run off the bottom;
* splits a markdown cell or a code cell that alone is taller than a slide at a paragraph
  or a blank line;
* sets the size of each figure to the room left on its slide (up to
  :data:`MAX_FIGURE_SCALE` times its natural size; at least :data:`MIN_FIGURE_SCALE` of it
  and :data:`MIN_FIGURE_HEIGHT`, so that its labels stay readable), and where a cell's code
  and its figure do not fit one slide together, shows the figure (and what is printed after
  it) on the next, without the code;
* measures a ``<details>`` (a model answer) as it is once opened, since a lecturer opens
  the answers in class and the slide must still fit then, and keeps a heading, or the
  sentence that introduces a list, with what follows it.

The deck's own script is the safety net for what the estimate misses: it shrinks a
slide's figures, then its type. In the course's decks that net is only ever used a little
(the browser test holds every slide's type at 85 % or more, its figures at 60 % or more
of their full size, with every answer closed and again with every answer opened).

An author can force a break with the usual ``slideshow.slide_type`` ("subslide"), or keep
a cell with the one before it with the tag ``keep-with-previous``.

Offline by default. ``python -m course slides`` copies what the decks load (reveal.js and
its speaker-notes plugin, require.js, jQuery and the parts of MathJax 2 the formulas need)
into ``OUT/vendor/`` from a local copy of the npm packages, so the output folder works with
no network at build or view time, from a USB stick too. The copy is looked for in
``$COURSE_REVEAL_DIR``, then ``build/vendor/node_modules/reveal.js``; without one the
command stops and prints the npm command that makes it (it never falls back to a CDN)::

    npm install --prefix build/vendor reveal.js@4 requirejs@2 jquery@2 mathjax@2
    python -m course slides --execute

``--reveal-prefix DIR`` refers the decks to another local copy (by a relative path, without
copying), and ``--reveal-prefix https://...`` to a CDN, for those who want one.
nbconvert's template is written for reveal.js 4 and MathJax 2, hence the versions.
"""

import argparse
import copy
import math
import os
import pathlib
import sys

from course._paths import ROOT

# The fitting (geometry, estimates, splitting) lives in course._slide_fit; these names are
# part of this module's interface too.
from course._slide_fit import (  # noqa: F401
    CONTENT_WIDTH,
    MAX_FIGURE_SCALE,
    MIN_FIGURE_HEIGHT,
    MIN_FIGURE_SCALE,
    OUTPUT_ONLY_TAG,
    SLIDE_BUDGET,
    SLIDE_HEIGHT,
    SLIDE_WIDTH,
    cell_height,
    figure_scales,
    fit_slides,
    slide_type,
)

#: Output types that only a live kernel can render.
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"

#: Files a reveal.js copy must hold for nbconvert's template (the deck and speaker notes).
REVEAL_FILES = ("dist/reveal.js", "dist/reveal.css", "plugin/notes/notes.js")

#: What the template loads beside reveal.js, as found next to it in npm's node_modules:
#: exporter trait -> (path relative to node_modules, URL suffix, needed to start at all).
COMPANIONS = {
    "require_js_url": ("requirejs/require.js", "", True),
    "jquery_url": ("jquery/dist/jquery.min.js", "", True),
    "mathjax_url": ("mathjax/MathJax.js", "?config=TeX-AMS_CHTML-full,Safe", True),
}

#: The npm command that makes a complete local copy.
NPM_COMMAND = "npm install --prefix build/vendor reveal.js@4 requirejs@2 jquery@2 mathjax@2"

#: The course's deck template (nbconvert's reveal template without the MermaidJS import).
TEMPLATES = pathlib.Path(__file__).resolve().parent / "templates"

#: Where reveal.js comes from for ``build_deck(reveal_prefix=None)`` (nbconvert's default).
REVEAL_CDN = "https://unpkg.com/reveal.js@4.0.2"

#: What is copied into ``OUT/vendor`` (paths inside node_modules): the deck's scripts, its
#: theme and fonts, and the parts of MathJax 2 that CommonHTML output of TeX loads.
VENDORED = ("reveal.js/dist", "reveal.js/plugin/notes", "requirejs/require.js",
            "jquery/dist/jquery.min.js", "mathjax/MathJax.js",
            "mathjax/config/TeX-AMS_CHTML-full.js", "mathjax/extensions",
            "mathjax/jax/input/TeX", "mathjax/jax/output/CommonHTML", "mathjax/jax/element",
            "mathjax/localization/en", "mathjax/fonts/HTML-CSS/TeX/woff")

_REMOVED_TAGS = {"solution", "setup", "remove-cell"}


class SlidesError(ValueError):
    """A deck cannot be built (a missing notebook, a folder without reveal.js)."""



def is_hidden(cell):
    """Return True for cells a deck must not show: set-up and solution cells."""
    metadata = cell.get("metadata", {})
    source = cell.get("source", "")
    source = "".join(source) if isinstance(source, list) else source
    return (
        slide_type(cell) == "skip"
        or bool(_REMOVED_TAGS & set(metadata.get("tags", [])))
        or bool(metadata.get("nbgrader", {}).get("solution"))
        or "BEGIN SOLUTION" in source
    )


def _static_outputs(outputs):
    """Replace widget views by their static image; drop views that have none."""
    kept = []
    for output in outputs:
        data = output.get("data", {})
        if WIDGET_VIEW in data:
            static = {key: value for key, value in data.items()
                      if key not in (WIDGET_VIEW, "text/plain")}
            if not static:
                continue
            output = copy.deepcopy(output)
            output["data"] = static
        kept.append(output)
    return kept


def prepare(notebook, fit=True):
    """Return a copy of ``notebook`` with only what a deck may show.

    With ``fit`` (the default), :func:`fit_slides` also splits it so every slide fits.
    """
    deck = copy.deepcopy(notebook)
    deck["cells"] = [cell for cell in deck["cells"] if not is_hidden(cell)]
    for cell in deck["cells"]:
        if cell.get("cell_type") == "code":
            cell["outputs"] = _static_outputs(cell.get("outputs", []))
    deck.get("metadata", {}).pop("widgets", None)
    if fit:
        deck["cells"] = fit_slides(deck["cells"])
    return deck


def count_slides(notebook):
    """Return how many reveal.js slides (horizontal and vertical) a prepared notebook makes."""
    cells = [cell for cell in notebook["cells"] if slide_type(cell) != "notes"]
    starts = sum(slide_type(cell) in ("slide", "subslide") for cell in cells)
    if cells and slide_type(cells[0]) not in ("slide", "subslide"):
        starts += 1  # nbconvert opens a slide for leading cells without one
    return starts


def check_reveal_prefix(directory):
    """Return ``directory`` as a Path, or raise SlidesError if it does not hold reveal.js."""
    path = pathlib.Path(directory)
    missing = [name for name in REVEAL_FILES if not (path / name).is_file()]
    if missing:
        raise SlidesError(
            f"--reveal-prefix {directory}: this folder does not hold reveal.js (missing "
            f"{', '.join(missing)}). Get a local copy with `{NPM_COMMAND}` and pass "
            f"--reveal-prefix build/vendor/node_modules/reveal.js"
        )
    missing = [name for name, _, needed in COMPANIONS.values()
               if needed and not (path.parent / name).is_file()]
    if missing:
        raise SlidesError(
            f"--reveal-prefix {directory}: reveal.js is there, but the deck also needs "
            f"{', '.join(missing)} beside it (in {path.parent}) to work offline. Get them "
            f"with `{NPM_COMMAND}`"
        )
    return path


def find_reveal(directory=None):
    """The local reveal.js copy to vendor: ``directory``, ``$COURSE_REVEAL_DIR`` or the default.

    Raises SlidesError, naming the npm command that makes one, when there is none.
    """
    default = ROOT / "build" / "vendor" / "node_modules" / "reveal.js"
    candidates = [directory] if directory is not None else [
        os.environ.get("COURSE_REVEAL_DIR"), default]
    for candidate in candidates:
        if candidate and (pathlib.Path(candidate) / REVEAL_FILES[0]).is_file():
            return check_reveal_prefix(candidate)
    raise SlidesError(
        "no local reveal.js to copy into the decks' folder (looked in $COURSE_REVEAL_DIR and "
        f"{default}). The decks must work offline; get a local copy once with "
        f"`{NPM_COMMAND}` (or pass --reveal-prefix https://... to load reveal.js from a CDN)")


def vendor_reveal(reveal_dir, out_dir):
    """Copy what the decks load from ``reveal_dir``'s node_modules into ``out_dir/vendor``.

    Returns the vendored reveal.js folder, for :func:`build_deck`'s ``reveal_prefix``.
    """
    import shutil

    modules = pathlib.Path(os.path.abspath(check_reveal_prefix(reveal_dir))).parent
    vendor = pathlib.Path(out_dir) / "vendor"
    for part in VENDORED:
        origin, target = modules / part, vendor / part
        if origin.is_dir():
            shutil.copytree(origin, target, dirs_exist_ok=True)
        elif origin.is_file():
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(origin, target)
    return vendor / "reveal.js"


def _is_url(prefix):
    return isinstance(prefix, str) and prefix.startswith(("http://", "https://"))


def _exporter(reveal_prefix, out_dir):
    from nbconvert import SlidesExporter

    # The "white" theme's fonts ship with reveal.js; nbconvert's default, "simple",
    # imports its fonts from Google. The course's theme sits on top of it.
    from traitlets.config import Config

    config = Config()
    config.TagRemovePreprocessor.remove_input_tags = {OUTPUT_ONLY_TAG}
    exporter = SlidesExporter(config=config, extra_template_basedirs=[str(TEMPLATES)],
                              template_name="course_reveal", reveal_theme="white")
    if reveal_prefix is None or _is_url(reveal_prefix):
        exporter.reveal_url_prefix = (REVEAL_CDN if reveal_prefix is None
                                      else reveal_prefix.rstrip("/"))
        return exporter
    # abspath, not resolve(): a linked node_modules folder must stay where it is linked.
    prefix = os.path.abspath(check_reveal_prefix(reveal_prefix))
    relative = pathlib.Path(os.path.relpath(prefix, os.path.abspath(out_dir)))
    exporter.reveal_url_prefix = relative.as_posix()
    for trait, (name, suffix, _) in COMPANIONS.items():
        setattr(exporter, trait, (relative.parent / name).as_posix() + suffix)
    return exporter


def build_deck(path, out_dir, execute=False, reveal_prefix=None, timeout=180, notebook=None):
    """Write the reveal.js deck of one notebook; return its path.

    Parameters
    ----------
    path : path-like
        A lesson notebook.
    out_dir : path-like
        The folder for ``<name>.slides.html`` (created if needed).
    execute : bool
        Run the notebook in a fresh kernel first, so figures are in the slides.
    reveal_prefix : path-like or str, optional
        A local reveal.js copy, which the deck refers to by a path relative to ``out_dir``,
        or an ``https://`` URL; None loads it from nbconvert's CDN (the command line
        vendors a local copy instead, :func:`vendor_reveal`).
    notebook : nbformat.NotebookNode, optional
        The notebook's content, if already read (and perhaps executed).
    """
    import nbformat

    path = pathlib.Path(path)
    if notebook is None and not path.is_file():
        raise SlidesError(f"NOTEBOOK {path}: no such notebook")
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    if notebook is None:
        notebook = nbformat.read(path, as_version=4)
    if execute:
        import nbformat.v4

        from course.notebook_tools import execute as run

        # Every figure the lesson shows then carries its description as its alt text.
        notebook.cells.insert(0, nbformat.v4.new_code_cell(
            "import course.plotting as _course_plotting\n"
            "_course_plotting.install_alt_text(get_ipython())\ndel _course_plotting"))
        try:
            run(notebook, path, timeout=timeout)
        finally:
            del notebook.cells[0]
    exporter = _exporter(reveal_prefix, out_dir)
    body, _ = exporter.from_notebook_node(nbformat.from_dict(prepare(notebook)))
    target = out_dir / f"{path.stem}.slides.html"
    target.write_text(body, encoding="utf-8")
    return target


def build_decks(paths, out_dir, execute=False, reveal_prefix=None, timeout=180, jobs=2,
                log=None):
    """Build several decks, running up to ``jobs`` notebooks at once; return their paths.

    ``log``, if given, receives one line per deck as it is written
    (:class:`course.notebook_tools.Progress`): ``[3/14] 02-natural-splines 14 s``.
    """
    import time
    from concurrent.futures import ThreadPoolExecutor, as_completed

    from course.notebook_tools import Progress

    if reveal_prefix is not None and not _is_url(reveal_prefix):
        check_reveal_prefix(reveal_prefix)
    paths = list(paths)
    progress = Progress(len(paths), log or (lambda line: None))

    def one(name):
        started = time.monotonic()
        deck = build_deck(name, out_dir, execute=execute, reveal_prefix=reveal_prefix,
                          timeout=timeout)
        return deck, time.monotonic() - started

    with ThreadPoolExecutor(max(1, int(jobs))) as pool:
        futures = {pool.submit(one, name): k for k, name in enumerate(paths)}
        decks = [None] * len(paths)
        for future in as_completed(futures):
            k = futures[future]
            decks[k], seconds = future.result()
            progress.done(pathlib.Path(paths[k]).stem, seconds)
        return decks


# ----------------------------------------------------------------- stepping through a deck

#: JavaScript: the deck's Reveal object as ``window.__R`` (the course's deck sets
#: ``window.Reveal``; nbconvert's own loads it as an AMD module, found through require.js).
JS_GET_REVEAL = """() => new Promise(done => {
    if (window.__R) return done(true);
    if (window.Reveal && window.Reveal.isReady) { window.__R = window.Reveal; return done(true); }
    const found = [...document.scripts].map(s => s.textContent)
        .join('\\n').match(/"([^"]*dist\\/reveal\\.js)"/);
    require([found[1]], R => { window.__R = R; done(true); });
})"""

#: JavaScript: every slide's [h, v] indices, in order.
JS_ALL_SLIDES = """() => {
    const R = window.__R, out = [];
    R.getHorizontalSlides().forEach((stack, h) => {
        const inner = stack.querySelectorAll(':scope > section');
        if (inner.length) inner.forEach((_, v) => out.push([h, v]));
        else out.push([h, 0]);
    });
    return out;
}"""

#: JavaScript: show slide [h, v] with every fragment; wait for MathJax (and the deck's fit).
JS_GO_TO = """async ([h, v]) => {
    const R = window.__R;
    R.slide(h, v, 1000);
    if (window.MathJax && MathJax.Hub) await new Promise(done => MathJax.Hub.Queue(done));
    return R.getIndices();
}"""


def open_deck(page, url, timeout_ms=30_000):
    """Load a deck in a Playwright ``page``; return its slides' [h, v] indices."""
    page.goto(url, wait_until="load", timeout=timeout_ms)
    page.wait_for_selector(".reveal.ready", timeout=timeout_ms)
    page.evaluate(JS_GET_REVEAL)
    # No animations, and only the neighbours of the slide shown kept ready (faster steps).
    page.evaluate("() => window.__R.configure({transition: 'none', backgroundTransition: 'none', "
                  "viewDistance: 1})")
    page.add_style_tag(content=".reveal .fragment, .reveal .slides section "
                               "{ transition: none !important; }")
    return page.evaluate(JS_ALL_SLIDES)


def chromium_path():
    """Debian's Chromium (or ``COURSE_CHROMIUM``); SlidesError if there is none."""
    import shutil

    path = os.environ.get("COURSE_CHROMIUM", "/usr/bin/chromium")
    found = path if os.path.isfile(path) else shutil.which(path)
    if not found:
        raise SlidesError(f"--contact-sheet needs Chromium (looked for {path}; Debian: "
                          "apt-get install chromium, or set COURSE_CHROMIUM)")
    return found


def contact_sheet(deck, target, browser, size=(1280, 800), columns=5, thumb_width=300):
    """Write a PNG of every slide of ``deck`` as thumbnails, in order, numbered; return it."""
    import io

    from PIL import Image, ImageDraw, ImageFont

    page = browser.new_page(viewport={"width": size[0], "height": size[1]})
    try:
        slides = open_deck(page, pathlib.Path(deck).resolve().as_uri())
        shots = []
        for h, v in slides:
            page.evaluate(JS_GO_TO, [h, v])
            shots.append(Image.open(io.BytesIO(page.screenshot())).convert("RGB"))
    finally:
        page.close()
    thumb_height = round(thumb_width * size[1] / size[0])
    gap, label, head = 12, 26, 56
    rows = max(1, math.ceil(len(shots) / columns))
    sheet = Image.new("RGB", (columns * (thumb_width + gap) + gap,
                              head + rows * (thumb_height + label + gap) + gap), "#e8ecf0")
    draw = ImageDraw.Draw(sheet)
    try:
        font = ImageFont.truetype("DejaVuSans.ttf", 18)
        big = ImageFont.truetype("DejaVuSans-Bold.ttf", 26)
    except OSError:
        font = big = ImageFont.load_default()
    name = pathlib.Path(deck).name.replace(".slides.html", "")
    draw.text((gap, 14), f"{name}: {len(shots)} slides at {size[0]}x{size[1]}",
              fill="#1d232b", font=big)
    for index, ((h, v), shot) in enumerate(zip(slides, shots)):
        x = gap + (index % columns) * (thumb_width + gap)
        y = head + (index // columns) * (thumb_height + label + gap)
        sheet.paste(shot.resize((thumb_width, thumb_height), Image.LANCZOS), (x, y))
        draw.rectangle((x - 1, y - 1, x + thumb_width, y + thumb_height), outline="#9aa5b1")
        draw.text((x, y + thumb_height + 3), f"{index + 1}  ({h}.{v})", fill="#1d232b", font=font)
    target = pathlib.Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(target)
    return target


def contact_sheets(decks, out_dir, size=(1280, 800)):
    """One contact sheet per deck in ``out_dir``; return their paths."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as exc:
        raise SlidesError("--contact-sheet needs Playwright (python -m pip install -e "
                          "'.[slides]')") from exc
    executable = chromium_path()
    written = []
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=executable, args=[
            "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
            "--allow-file-access-from-files"])
        try:
            for deck in decks:
                name = pathlib.Path(deck).name.replace(".slides.html", "")
                written.append(contact_sheet(deck, pathlib.Path(out_dir) / f"{name}.contact.png",
                                             browser, size=size))
        finally:
            browser.close()
    return written


def main_slides(argv=None):
    """Entry point of ``python -m course slides``; returns the exit status."""
    parser = argparse.ArgumentParser(
        prog="python -m course slides",
        description="Turn lesson notebooks into reveal.js decks (set-up and solution "
                    "cells left out).")
    parser.add_argument("notebooks", nargs="*", metavar="NOTEBOOK",
                        help="lesson notebooks (default: every notebook in notebooks/)")
    parser.add_argument("--out", default="build/slides", metavar="DIR",
                        help="folder for the decks (default build/slides)")
    parser.add_argument("--execute", action="store_true",
                        help="run each notebook first so its figures are in the slides")
    parser.add_argument("--reveal-prefix", metavar="DIR|URL",
                        help="refer the decks to this reveal.js (a local copy, or an https:// "
                             "CDN) instead of copying build/vendor/node_modules/reveal.js "
                             "into DIR/vendor (the default, which works offline)")
    parser.add_argument("--contact-sheet", action="store_true",
                        help="also write <DIR>/<deck>.contact.png: every slide as a thumbnail "
                             "(needs Chromium, Playwright and --reveal-prefix, or the copy in "
                             "build/vendor/node_modules/reveal.js)")
    parser.add_argument("--jobs", type=int, default=2, metavar="N",
                        help="notebooks run at once with --execute (default 2)")
    args = parser.parse_args(argv)
    notebooks = args.notebooks or sorted(str(p) for p in (ROOT / "notebooks").glob("*.ipynb"))
    if not notebooks:
        print("python -m course slides: no notebooks given and none in notebooks/", file=sys.stderr)
        return 2
    if args.jobs < 1:
        parser.error("--jobs must be at least 1")
    reveal_prefix = args.reveal_prefix
    try:
        missing = [name for name in notebooks if not pathlib.Path(name).is_file()]
        if missing:
            raise SlidesError(f"NOTEBOOK {missing[0]}: no such notebook")
        if reveal_prefix is None:
            reveal_prefix = find_reveal()
            vendored = True
        else:
            vendored = False
        if args.contact_sheet:
            if _is_url(reveal_prefix):
                raise SlidesError("--contact-sheet renders the decks offline: leave out "
                                  f"--reveal-prefix (get a copy with `{NPM_COMMAND}`)")
            chromium_path()
        if vendored:
            reveal_prefix = vendor_reveal(reveal_prefix, args.out)
        decks = build_decks(notebooks, args.out, execute=args.execute,
                            reveal_prefix=reveal_prefix, jobs=args.jobs,
                            log=lambda line: print(line, file=sys.stderr, flush=True))
        for target in decks:
            print(f"wrote {pathlib.Path(target).resolve()}")
        if args.contact_sheet:
            for sheet in contact_sheets(decks, args.out):
                print(f"wrote {pathlib.Path(sheet).resolve()}")
        where = pathlib.Path(args.out).resolve()
        print(f"{len(decks)} deck(s) in {where}"
              + (f" (reveal.js, MathJax and the theme copied into {where / 'vendor'}; the "
                 "folder works offline)" if vendored else f" (reveal.js from {reveal_prefix})"))
    except SlidesError as exc:
        print(f"python -m course slides: {exc}", file=sys.stderr)
        return 2
    return 0
