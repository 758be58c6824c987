"""The course as a website: ``python -m course book [--out build/book] [--execute]``.

A static HTML site, built with Jupyter Book 1 (Sphinx with MyST-NB) from the lesson
notebooks (``notebooks/*.ipynb``, in order) and the exercise notebooks (``exercises/*.ipynb``,
generated without solutions), with a landing page (the objectives of 7.0, the contents, how
to get the notebooks), a glossary of the key words of 7.7 and Sphinx's search. Every page
has a "Download this notebook" link and says how to open it in JupyterLab.

*Offline.* Building and reading fetch nothing from the network: MathJax 3 is copied in from a
local npm copy (``npm install --prefix build/vendor "mathjax3@npm:mathjax@3"``), the theme's
fonts and scripts are its own files, and no widget or Thebe script is loaded. The folder
works from a USB stick, opened as ``file://`` or served by any static server.

*Static explorers.* With ``--execute`` each lesson runs in a fresh kernel; every explorer a
cell shows is swept over its most telling control (see
:mod:`course.book.frames`) and appears as an HTML slider over those pictures, with the note
that the live explorer is in the notebook. Executed lessons are cached (``build/book-cache``)
under a key of the notebook and the ``course`` package, so a rebuild runs only what changed.

*In print.* ``--pdf`` also writes ``OUT/course.pdf``, printed from the built pages by
Chromium (:mod:`course.book.printing`).

*Which cells are shown* (the slide metadata decides): see :mod:`course.book.pages`.

Layering: the presentation layer. It uses :mod:`course.widgets` (in the kernel) and nothing
imports it.
"""

import argparse
import sys

__all__ = ["main_book"]


def main_book(argv=None):
    """Entry point of ``python -m course book``; returns the exit status."""
    parser = argparse.ArgumentParser(
        prog="python -m course book",
        description="Build the course as a static website (Jupyter Book 1), offline.")
    parser.add_argument("--out", default="build/book", metavar="DIR",
                        help="folder for the site (default build/book); open DIR/index.html")
    parser.add_argument("--execute", action="store_true",
                        help="run the lessons (cached) so figures and static explorers are shown")
    parser.add_argument("--mathjax", metavar="DIR",
                        help="a local MathJax 3 (default build/vendor/node_modules/mathjax3)")
    parser.add_argument("--jobs", type=int, default=2, metavar="N",
                        help="lessons run at the same time (default 2)")
    parser.add_argument("--pdf", action="store_true",
                        help="also print the whole course to DIR/course.pdf with Chromium "
                             "(lessons, exercises without solutions, glossary; best with "
                             "--execute)")
    args = parser.parse_args(argv)
    from course.book.pages import BookError
    from course.book.site import build

    if args.jobs < 1:
        parser.error(f"--jobs must be at least 1, got {args.jobs}")
    try:
        summary = build(args.out, execute=args.execute, mathjax=args.mathjax, jobs=args.jobs,
                        log=lambda text: print(text, file=sys.stderr))
    except BookError as exc:
        print(f"python -m course book: {exc}", file=sys.stderr)
        return 2
    explorers = sum(summary["explorers"].values())
    print(f"wrote {summary['out'] / 'index.html'}: {len(summary['lessons'])} lessons, "
          f"{len(summary['exercises'])} exercise notebooks, {explorers} static explorers, "
          f"{summary['bytes'] / 1e6:.1f} MB, {summary['seconds']:.0f} s")
    if args.pdf:
        from course.book.printing import PrintError, print_pdf

        try:
            pdf = print_pdf(summary["out"], summary["lessons"], summary["exercises"])
        except PrintError as exc:
            print(f"python -m course book --pdf: {exc}", file=sys.stderr)
            return 2
        print(f"wrote {pdf}: the whole course in print ({pdf.stat().st_size / 1e6:.1f} MB)")
    if not args.execute:
        print("(without --execute the pages show no outputs; add --execute for figures "
              "and static explorers)")
    return 0
