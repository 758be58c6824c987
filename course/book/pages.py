"""What the site shows of each notebook, and the pages written for it (landing, glossary).

The rule for cells, by their slide metadata and tags (the slides' own rules are in
:mod:`course.slides`):

=====================================================  ==================================
cell                                                   on the page
=====================================================  ==================================
``slide_type`` ``skip`` (the set-up: imports,          shown, folded ("Show code cell
``%matplotlib inline``) or tag ``setup``               source"): a reader copying code
                                                       needs the imports
``slide_type`` ``notes`` (speaker notes)               left out: they speak to a
                                                       lecturer, not to a reader
``slide``, ``subslide``, ``fragment``, ``-``           shown
tag ``remove-cell`` / ``remove-input`` /               as Jupyter Book does (left out /
``remove-output`` / ``hide-input`` ...                 source or output left out / folded)
a ``BEGIN SOLUTION`` region, nbgrader ``solution``     the region replaced by nbgrader's
                                                       stub, outputs cleared
a ``BEGIN HIDDEN TESTS`` region                        left out
``<details><summary>…</summary>text</details>`` on     opened onto lines of their own, so
one line                                               that the text (and its formulas)
                                                       is Markdown, as in JupyterLab
=====================================================  ==================================

Exercise pages come from ``exercises/`` (generated without solutions), never from
``solutions/``; the same clearing runs on them again, and :func:`check_published` refuses
a page that still holds ``BEGIN SOLUTION`` or hidden tests.
"""

import copy
import html
import re

#: Section 7.7 of the chapter: its key words, in its order.
KEY_WORDS = ("Approximating Curve", "Bezier Curve", "Bezier Surface", "Control Graph",
             "Cubic Spline", "Fractals", "Interpolating Curve", "Natural Spline", "Spline")

#: Section 7.0 of the chapter, the objectives, in the course's words.
OBJECTIVES = (
    "tell interpolating curves (through the points: natural and Hermite splines) from "
    "approximating ones (steered by the points: Bézier curves and B-splines);",
    "derive, evaluate and draw Bézier curves and surfaces, and use their properties;",
    "define B-spline curves by the Cox-de Boor recursion and use their local control;",
    "recognise and generate fractals: self-similar, self-affine and invariant ones.",
)

WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
CODE_STUB = "# YOUR CODE HERE\nraise NotImplementedError()"
TEXT_STUB = "YOUR ANSWER HERE"
_REGION = re.compile(r"^([ \t]*)[#\s]*BEGIN SOLUTION.*?^[ \t]*[#\s]*END SOLUTION[^\n]*\n?",
                     re.M | re.S)
_HIDDEN = re.compile(r"^[ \t]*[#\s]*BEGIN HIDDEN TESTS.*?^[ \t]*[#\s]*END HIDDEN TESTS[^\n]*\n?",
                     re.M | re.S)


class BookError(ValueError):
    """The site cannot be built (a missing folder, a page that would leak a solution)."""


def source(cell):
    """A cell's source as one string."""
    text = cell.get("source", "")
    return "".join(text) if isinstance(text, list) else text


def slide_type(cell):
    return cell.get("metadata", {}).get("slideshow", {}).get("slide_type", "-")


def title(notebook, fallback):
    """The first Markdown heading of a notebook."""
    for cell in notebook.get("cells", []):
        if cell.get("cell_type") == "markdown":
            for line in source(cell).splitlines():
                if line.startswith("#"):
                    return line.lstrip("#").strip()
    return fallback


def _is_solution(cell):
    return bool(cell.get("metadata", {}).get("nbgrader", {}).get("solution")) or \
        "solution" in cell.get("metadata", {}).get("tags", [])


def clear_answers(cell):
    """Replace solution regions by stubs and drop hidden tests; return True if changed."""
    text = source(cell)
    new = _HIDDEN.sub("", text)
    stub = CODE_STUB if cell.get("cell_type") == "code" else TEXT_STUB
    if "BEGIN SOLUTION" in new:
        new = _REGION.sub(lambda m: "\n".join(m.group(1) + line for line in stub.split("\n"))
                          + "\n", new)
    elif _is_solution(cell):
        new = stub
    if new == text:
        return False
    cell["source"] = new
    if cell.get("cell_type") == "code":
        cell["outputs"], cell["execution_count"] = [], None
    return True


_SUMMARY = re.compile(r"^(?P<indent>[ \t]*)(?P<open><details>\s*<summary>.*?</summary>)"
                      r"[ \t]*(?=\S)",
                      re.M)
_CLOSE = re.compile(r"(?<=\S)[ \t]*</details>")


def open_details(text):
    """Put a ``<details>`` block's text on lines of its own, so Markdown (and MathJax) reads it.

    CommonMark treats ``<details><summary>S</summary>$x$ …</details>`` as raw HTML, so its
    formulas would stay as TeX; JupyterLab renders them. A blank line after the summary
    and before ``</details>`` (at the block's indentation, to stay in a list item) makes
    the text Markdown again.
    """
    indents = []

    def opened(match):
        indents.append(match["indent"])
        return f"{match['indent']}{match['open']}\n\n{match['indent']}"

    text = _SUMMARY.sub(opened, text)
    if not indents:
        return text
    indent = indents[0]
    return _CLOSE.sub(lambda m: f"\n\n{indent}</details>", text)


def _add_tag(cell, tag):
    tags = cell.setdefault("metadata", {}).setdefault("tags", [])
    if tag not in tags:
        tags.append(tag)


def prepare_lesson(notebook):
    """Return a copy of a lesson with only what its page shows (see the module's table)."""
    page = copy.deepcopy(notebook)
    cells = []
    for cell in page["cells"]:
        if slide_type(cell) == "notes":
            continue
        clear_answers(cell)
        if cell.get("cell_type") == "markdown" and "<details" in source(cell):
            cell["source"] = open_details(source(cell))
        if cell.get("cell_type") == "code" and (
                slide_type(cell) == "skip" or "setup" in cell["metadata"].get("tags", [])):
            _add_tag(cell, "hide-input")
        cells.append(cell)
    page["cells"] = cells
    page.get("metadata", {}).pop("widgets", None)
    return page


def prepare_exercise(notebook):
    """Return a copy of an exercise notebook for its page: no answers, no outputs."""
    page = copy.deepcopy(notebook)
    for cell in page["cells"]:
        clear_answers(cell)
        if cell.get("cell_type") == "code":
            cell["outputs"], cell["execution_count"] = [], None
    page.get("metadata", {}).pop("widgets", None)
    check_published(page, "exercise")
    return page


def check_published(notebook, name):
    """Raise BookError if a page would show a solution region or hidden tests."""
    for k, cell in enumerate(notebook["cells"]):
        text = source(cell)
        for output in cell.get("outputs", []):
            text += str(output.get("text", "")) + str(output.get("data", {}).get("text/plain", ""))
        for marker in ("BEGIN SOLUTION", "BEGIN HIDDEN TESTS"):
            if marker in text:
                raise BookError(f"{name}: cell {k} still holds {marker!r}; the page would "
                                "publish an answer")


def download_box(kind, filename):
    """The Markdown cell at the top of every notebook page: download, open in JupyterLab."""
    href = f"../files/{kind}/{filename}"
    return {
        "cell_type": "markdown", "id": "course-book-download",
        "metadata": {"tags": ["book-download"]},
        "source": (
            '<div class="course-download admonition tip">\n'
            '<p class="admonition-title">Run this page yourself</p>\n'
            f'<p><a class="course-download-link" href="{href}" download="{filename}">'
            f"Download this notebook ({html.escape(filename)})</a>, or get the whole course "
            "(every lesson and exercise, and the <code>course</code> package they import).</p>\n"
            "<p>To open it in JupyterLab: in the course folder, run "
            '<code>python -m pip install -e ".[lab]"</code> once, then '
            f"<code>python -m course lab</code> and open <code>{kind}/{html.escape(filename)}"
            "</code>. The explorers there are live: every control, and points you can drag.</p>\n"
            "</div>"),
    }


def with_download_box(notebook, kind, filename):
    """The page with the download box after its first heading cell."""
    page = copy.deepcopy(notebook)
    at = 1 if page["cells"] and page["cells"][0].get("cell_type") == "markdown" else 0
    page["cells"].insert(at, download_box(kind, filename))
    return page


# --------------------------------------------------------------------------- glossary

_ROW = re.compile(r"^\|\s*\*\*(?P<word>[^*|]+)\*\*\s*\|(?P<line>[^|]*)\|(?P<where>.*)\|\s*$")
_LINK = re.compile(r"\[(?P<text>[^\]]+)\]\((?P<href>[^)\s]+)\)")


def _plain(word):
    return re.sub(r"[^a-z]", "", word.lower().replace("é", "e"))


def key_word_rows(lessons):
    """Definitions and links for the key words, from a lesson's table of 7.7 (if any).

    Parameters
    ----------
    lessons : list of (stem, notebook)

    Returns
    -------
    dict
        plain key word -> (definition, [(text, lesson stem)]).
    """
    found = {}
    stems = {stem for stem, _ in lessons}
    for _, notebook in lessons:
        for cell in notebook["cells"]:
            if cell.get("cell_type") != "markdown" or "7.7" not in source(cell):
                continue
            for line in source(cell).splitlines():
                match = _ROW.match(line.strip())
                if not match:
                    continue
                links = []
                for link in _LINK.finditer(match["where"]):
                    stem = link["href"].rsplit("/", 1)[-1].split("#")[0].removesuffix(".ipynb")
                    if stem in stems:
                        links.append((link["text"], stem))
                found.setdefault(_plain(match["word"]),
                                 (match["line"].strip(), links))
    return found


def _mentions(notebook, word):
    pattern = re.compile(r"\b" + r"\s+".join(re.escape(w) for w in word.lower().split()),
                         re.I)
    text = " ".join(source(c) for c in notebook["cells"] if c.get("cell_type") == "markdown")
    return bool(pattern.search(text.replace("é", "e").replace("É", "E")))


def glossary_markdown(lessons):
    """The glossary page (MyST Markdown): every key word of 7.7, where it is taught.

    A definition and its links come from the review lesson's table of 7.7 when a lesson
    has one; a key word it does not cover links to the first lesson (in order) whose text
    uses it.
    """
    rows = key_word_rows(lessons)
    titles = {stem: title(nb, stem) for stem, nb in lessons}
    lines = ["# Glossary: the key words of 7.7", "",
             "Section 7.7 of the chapter lists these key words. Each links to the lessons "
             "that teach it.", "", ":::{glossary}"]
    for word in KEY_WORDS:
        definition, links = rows.get(_plain(word), ("", []))
        if not links:
            links = [(titles[stem], stem) for stem, nb in lessons if _mentions(nb, word)][:2]
        lines.append(word)
        text = definition or "A key word of section 7.7."
        where = ", ".join(f"[{titles.get(stem, text_)}](notebooks/{stem}.ipynb)"
                          for text_, stem in links)
        lines.append(f"   {text} *Taught in:* {where or 'the lessons'}.")
        lines.append("")
    lines.append(":::")
    return "\n".join(lines) + "\n"


def landing_markdown(lessons, exercises):
    """The landing page: the objectives of 7.0, the contents, how to get the notebooks."""
    lines = ["# Three Dimensional Curves", "",
             "A course on one textbook chapter: splines and their vocabulary, natural and "
             "Hermite splines, Bézier curves and surfaces, B-splines, and fractals. Every "
             "page here is a Jupyter notebook of the course, run once when the site was "
             "built; the explorers are static copies (a slider over pictures), and the "
             "live ones are in the notebooks.", "",
             "## What you will learn (7.0)", "",
             "The chapter's objectives, in the course's words. After the course you can:", ""]
    lines += [f"- {item}" for item in OBJECTIVES]
    lines += ["", "## Contents", "", "Lessons, in order:", ""]
    lines += [f"1. [{title(nb, stem)}](notebooks/{stem}.ipynb)" for stem, nb in lessons]
    lines += ["", "Graded exercises (the answers are checked as you go when you run them):", ""]
    lines += [f"- [{title(nb, stem)}](exercises/{stem}.ipynb)" for stem, nb in exercises]
    lines += ["", "And the [glossary](glossary.md) of the key words of 7.7. The search box "
              "(top of every page) finds any word in the course.", "",
              "## Get the notebooks", "",
              "Every page has a *Download this notebook* link. To run the notebooks, get "
              "the whole course folder (it holds the `course` package the notebooks import), "
              "and in it, inside a virtual environment with Python 3.10 or newer:", "",
              "```bash", 'python -m pip install -e ".[lab]"', "python -m course lab", "```",
              "", "JupyterLab opens on the lessons; the explorers there are live. The "
              "notebooks of this site are also in its folder: `files/notebooks/` (lessons) "
              "and `files/exercises/` (exercises).", ""]
    return "\n".join(lines)
