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

Offline lecture halls: ``--reveal-prefix DIR`` makes the decks load reveal.js (and the
speaker-notes plugin) from a local copy, the ``reveal.js`` package of the npm registry.
nbconvert's template also loads require.js (without which reveal.js never starts), jQuery
and MathJax (for the lessons' formulas) from a CDN; the decks take them from the same
``node_modules`` folder as reveal.js, so nothing is fetched from the network::

    npm install --prefix build/vendor reveal.js@4 requirejs@2 jquery@2 mathjax@2
    python -m course slides --execute --reveal-prefix build/vendor/node_modules/reveal.js

nbconvert's template is written for reveal.js 4 and MathJax 2, hence the versions.
"""

import argparse
import copy
import os
import pathlib
import sys

from course.__main__ import ROOT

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

#: Where reveal.js comes from without --reveal-prefix (nbconvert's own default).
REVEAL_CDN = "https://unpkg.com/reveal.js@4.0.2"

_REMOVED_TAGS = {"solution", "setup", "remove-cell"}


class SlidesError(ValueError):
    """A deck cannot be built (a missing notebook, a folder without reveal.js)."""


def slide_type(cell):
    """Return a cell's ``slideshow.slide_type`` ("-" when it has none)."""
    return cell.get("metadata", {}).get("slideshow", {}).get("slide_type", "-")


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


def prepare(notebook):
    """Return a copy of ``notebook`` with only what a deck may show."""
    deck = copy.deepcopy(notebook)
    deck["cells"] = [cell for cell in deck["cells"] if not is_hidden(cell)]
    for cell in deck["cells"]:
        if cell.get("cell_type") == "code":
            cell["outputs"] = _static_outputs(cell.get("outputs", []))
    deck.get("metadata", {}).pop("widgets", None)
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


def build_deck(path, out_dir, execute=False, reveal_prefix=None, timeout=180):
    """Write the reveal.js deck of one notebook; return its path.

    Parameters
    ----------
    path : path-like
        A lesson notebook.
    out_dir : path-like
        The folder for ``<name>.slides.html`` (created if needed).
    execute : bool
        Run the notebook in a fresh kernel first, so figures are in the slides.
    reveal_prefix : path-like, optional
        A local reveal.js copy; the deck refers to it by a path relative to ``out_dir``.
    """
    import nbformat
    from nbconvert import SlidesExporter

    path = pathlib.Path(path)
    if not path.is_file():
        raise SlidesError(f"NOTEBOOK {path}: no such notebook")
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    notebook = nbformat.read(path, as_version=4)
    if execute:
        from course.notebook_tools import execute as run

        run(notebook, path, timeout=timeout)
    if reveal_prefix is not None:
        # The "white" theme's fonts ship with reveal.js; nbconvert's default, "simple",
        # imports its fonts from Google.
        exporter = SlidesExporter(extra_template_basedirs=[str(TEMPLATES)],
                                  template_name="course_reveal", reveal_theme="white")
        # abspath, not resolve(): a linked node_modules folder must stay where it is linked.
        prefix = os.path.abspath(check_reveal_prefix(reveal_prefix))
        relative = pathlib.Path(os.path.relpath(prefix, os.path.abspath(out_dir)))
        exporter.reveal_url_prefix = relative.as_posix()
        for trait, (name, suffix, _) in COMPANIONS.items():
            setattr(exporter, trait, (relative.parent / name).as_posix() + suffix)
    else:
        exporter = SlidesExporter()
        exporter.reveal_url_prefix = REVEAL_CDN
    body, _ = exporter.from_notebook_node(nbformat.from_dict(prepare(notebook)))
    target = out_dir / f"{path.stem}.slides.html"
    target.write_text(body, encoding="utf-8")
    return target


def main_slides(argv=None):
    """Entry point of ``python -m course slides``; returns the exit status."""
    parser = argparse.ArgumentParser(
        prog="python -m course slides",
        description="Turn lesson notebooks into reveal.js decks (set-up and solution cells left out).")
    parser.add_argument("notebooks", nargs="*", metavar="NOTEBOOK",
                        help="lesson notebooks (default: every notebook in notebooks/)")
    parser.add_argument("--out", default="build/slides", metavar="DIR",
                        help="folder for the decks (default build/slides)")
    parser.add_argument("--execute", action="store_true",
                        help="run each notebook first so its figures are in the slides")
    parser.add_argument("--reveal-prefix", metavar="DIR",
                        help="a local reveal.js copy (npm package reveal.js@4) for offline use")
    args = parser.parse_args(argv)
    notebooks = args.notebooks or sorted(str(p) for p in (ROOT / "notebooks").glob("*.ipynb"))
    if not notebooks:
        print("python -m course slides: no notebooks given and none in notebooks/", file=sys.stderr)
        return 2
    try:
        if args.reveal_prefix is not None:
            check_reveal_prefix(args.reveal_prefix)
        for name in notebooks:
            target = build_deck(name, args.out, execute=args.execute,
                                reveal_prefix=args.reveal_prefix)
            print(f"wrote {target}")
    except SlidesError as exc:
        print(f"python -m course slides: {exc}", file=sys.stderr)
        return 2
    return 0
