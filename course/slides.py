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
  :data:`MAX_FIGURE_SCALE` times its natural size, at least :data:`MIN_FIGURE_HEIGHT`).

An author can force a break with the usual ``slideshow.slide_type`` ("subslide"), or keep
a cell with the one before it with the tag ``keep-with-previous``.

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
import base64
import copy
import math
import os
import pathlib
import re
import struct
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

# ----------------------------------------------------------------- the slide's geometry
#: The deck's slide, in CSS px (the template's Reveal.initialize width and height).
SLIDE_WIDTH, SLIDE_HEIGHT = 1280, 800
#: The content's width (the theme pads each slide by 56 px left and right).
CONTENT_WIDTH = SLIDE_WIDTH - 2 * 56
#: The height the content of one slide may take (the theme pads 16 px top and bottom;
#: the rest is a margin for the estimate's error).
SLIDE_BUDGET = 740
#: A figure is never shrunk below this height to share a slide; it moves to the next.
MIN_FIGURE_HEIGHT = 380
#: The size assumed for a picture that does not say (not a readable PNG).
DEFAULT_FIGURE = (640, 480)
#: A figure with room to spare grows to at most this many times its natural size.
MAX_FIGURE_SCALE = 1.5
#: Prose: 30 px type, 1.35 line height; about 80 characters of Source Sans Pro per line.
TEXT_LINE, TEXT_CHARS = 41.0, 100
#: Code: 22 px DejaVu Sans Mono (13.2 px a character) in a box 1130 px wide.
CODE_LINE, CODE_CHARS = 29.7, 84
HEADING_HEIGHT = {1: 80.0, 2: 82.0, 3: 58.0, 4: 52.0}
CELL_GAP = 14.0
KEEP_TAG = "keep-with-previous"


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


# ----------------------------------------------------------------- fitting the slides


def _source(cell):
    source = cell.get("source", "")
    return "".join(source) if isinstance(source, list) else source


def _set_type(cell, kind):
    cell.setdefault("metadata", {}).setdefault("slideshow", {})["slide_type"] = kind


def _plain(text):
    """Markdown inline text as it reads: links, emphasis, code and TeX markup dropped."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = re.sub(r"\$([^$]*)\$", lambda m: "x" * max(1, len(m.group(1)) // 3), text)
    return re.sub(r"[*_`]|<[^>]+>", "", text)


def _text_height(text, chars=TEXT_CHARS):
    lines = sum(max(1, math.ceil(len(_plain(line)) / chars)) for line in text.splitlines() if line.strip())
    return lines * TEXT_LINE


def _markdown_blocks(source):
    """Split markdown into blocks (paragraphs, whole lists, tables, display maths, fences)."""
    blocks, current, fence = [], [], False
    for line in source.splitlines():
        if line.strip().startswith("```"):
            fence = not fence
        if not line.strip() and not fence:
            if current:
                blocks.append("\n".join(current))
                current = []
            continue
        current.append(line)
    if current:
        blocks.append("\n".join(current))
    return blocks


def _block_height(block):
    first = block.lstrip()
    heading = re.match(r"(#{1,6})\s", first)
    if heading:
        level = len(heading.group(1))
        title, _, rest = block.partition("\n")
        return HEADING_HEIGHT.get(level, 50.0) + (_block_height(rest) if rest.strip() else 0.0)
    if first.startswith("```"):
        return len(block.splitlines()) * CODE_LINE + 20.0
    if first.startswith("|"):
        rows = [line for line in block.splitlines() if not re.match(r"^\s*\|[\s:|-]+\|\s*$", line)]
        return sum(max(1, math.ceil(len(_plain(row)) / 95)) * 38.0 for row in rows) + 12.0
    if first.startswith("$$") or first.startswith("\\["):
        return 70.0 * max(1, block.count("\\\\") + 1) + 10.0
    items = re.split(r"\n(?=\s*(?:[-*+]|\d+\.)\s)", block)
    if len(items) > 1 or re.match(r"\s*(?:[-*+]|\d+\.)\s", first):
        return sum(_text_height(item, TEXT_CHARS - 3) + 6.0 for item in items) + 12.0
    return _text_height(block) + 12.0 + 30.0 * block.count("$$")


def _png_size(data):
    """(width, height) in px of a base64 PNG, from its IHDR chunk."""
    text = "".join(data) if isinstance(data, list) else data
    try:
        raw = base64.b64decode("".join(text.split())[:64] + "==", validate=False)
        if raw[:8] == b"\x89PNG\r\n\x1a\n" and len(raw) >= 24:
            return struct.unpack(">II", raw[16:24])
    except (ValueError, struct.error):
        pass
    return DEFAULT_FIGURE


def _figures(cell):
    """The PNG outputs of a code cell, with their natural (width, height) on the slide."""
    found = []
    for output in cell.get("outputs", []):
        data = output.get("data", {})
        if "image/png" not in data:
            continue
        width, height = _png_size(data["image/png"])
        meta = output.get("metadata", {}).get("image/png", {})
        if meta.get("width"):
            width, height = float(meta["width"]), float(meta["width"]) * height / width
        scale = min(1.0, CONTENT_WIDTH / width)
        found.append((output, width * scale, height * scale))
    return found


def _output_text_height(cell):
    height = 0.0
    for output in cell.get("outputs", []):
        data = output.get("data", {})
        if output.get("output_type") == "stream":
            text = output.get("text", "")
        elif "image/png" in data:
            continue
        elif "text/latex" in data:
            height += 80.0
            continue
        elif "text/html" in data:
            html = data["text/html"]
            html = "".join(html) if isinstance(html, list) else html
            rows = html.count("<tr")
            height += rows * 38.0 if rows else _text_height(re.sub(r"<[^>]+>", "", html))
            continue
        else:
            text = data.get("text/plain", "")
        text = "".join(text) if isinstance(text, list) else text
        lines = sum(max(1, math.ceil(len(line) / CODE_CHARS)) for line in text.splitlines())
        height += lines * CODE_LINE + 14.0
    return height


def cell_height(cell):
    """Estimated height in CSS px of ``cell`` on the 1280 x 800 slide, without its figures.

    Returns ``(height, figures)`` where ``figures`` lists (output, width, height) of the
    cell's PNG outputs at their natural size (at most the content's width).
    """
    if slide_type(cell) == "notes":
        return 0.0, []
    if cell.get("cell_type") == "markdown":
        blocks = _markdown_blocks(_source(cell))
        return sum(_block_height(block) for block in blocks) + CELL_GAP, []
    if cell.get("cell_type") != "code":
        return 0.0, []
    source = _source(cell)
    lines = sum(max(1, math.ceil(len(line) / CODE_CHARS)) for line in source.splitlines())
    height = (lines * CODE_LINE + 20.0 if source.strip() else 0.0) + CELL_GAP
    return height + _output_text_height(cell), _figures(cell)


_ITEM = re.compile(r"\s*(?:[-*+]|\d+\.)\s")


def _small_blocks(source, first=SLIDE_BUDGET):
    """Markdown blocks, with long lists cut into items and long tables into row groups.

    The first group of a table gets the room left on the first slide (``first``, less what
    the blocks before it take), the others a whole slide.
    """
    result, consumed = [], 0.0
    for block in _markdown_blocks(source):
        consumed += _block_height(block)
        if _block_height(block) <= SLIDE_BUDGET - 60.0:
            result.append(block)
        elif block.lstrip().startswith("|"):
            lines = block.splitlines()
            head, rows = lines[:2], lines[2:]
            chunk, limit = [], first - (consumed - _block_height(block)) - 100.0
            if limit < 200.0:
                limit = SLIDE_BUDGET - 100.0
            for row in rows:
                if chunk and _block_height("\n".join(head + chunk + [row])) > limit:
                    result.append("\n".join(head + chunk))
                    chunk, limit = [], SLIDE_BUDGET - 100.0
                chunk.append(row)
            result.append("\n".join(head + chunk))
        elif _ITEM.match(block):
            result.extend(re.split(r"\n(?=\s{0,1}(?:[-*+]|\d+\.)\s)", block))
        else:
            result.append(block)
    return result


def _join_blocks(blocks):
    """Join blocks back; consecutive list items stay one tight list."""
    text = blocks[0]
    for before, block in zip(blocks, blocks[1:]):
        tight = _ITEM.match(before) and _ITEM.match(block)
        text += ("\n" if tight else "\n\n") + block
    return text


def _split_long(cell, first=SLIDE_BUDGET):
    """Cut a cell taller than a slide into pieces that fit (outputs stay on the last).

    The first piece gets ``first`` px (the room left on the current slide), the others a
    whole slide each.
    """
    height, figures = cell_height(cell)
    if height <= SLIDE_BUDGET or slide_type(cell) == "notes":
        return [cell]
    if cell.get("cell_type") == "markdown":
        pieces, current, used = [], [], 0.0
        for block in _small_blocks(_source(cell), first):
            size = _block_height(block)
            room = (first if not pieces else SLIDE_BUDGET) - 60.0
            if (current or not pieces and first < SLIDE_BUDGET) and used + size > room:
                carried = []  # a heading goes with what follows it, never last on a slide
                while current and re.match(r"#{1,6}\s", current[-1].lstrip()):
                    carried.insert(0, current.pop())
                pieces.append(current)
                current, used = carried, sum(map(_block_height, carried))
            current.append(block)
            used += size
        pieces.append(current)
        texts = [_join_blocks(piece) if piece else "" for piece in pieces]
    elif cell.get("cell_type") == "code" and _output_text_height(cell) > SLIDE_BUDGET / 2:
        return _split_output(cell)
    elif cell.get("cell_type") == "code":
        lines = _source(cell).splitlines()
        room = int((SLIDE_BUDGET - 60.0 - _output_text_height(cell) - 20.0) / CODE_LINE)
        room = max(room, 8)
        texts, start = [], 0
        while start < len(lines):
            end = min(len(lines), start + room)
            if end < len(lines):  # prefer to cut at a blank line in the last third
                blank = [i for i in range(start + room * 2 // 3, end) if not lines[i].strip()]
                end = blank[-1] + 1 if blank else end
            texts.append("\n".join(lines[start:end]).strip("\n"))
            start = end
    else:
        return [cell]
    offset = 1 if texts and not texts[0] else 0  # nothing fitted in the room left
    texts = texts[offset:]
    result = []
    for index, text in enumerate(texts, start=offset):
        piece = copy.deepcopy(cell)
        piece["source"] = text
        if cell.get("cell_type") == "code" and index < len(texts) - 1 + offset:
            piece["outputs"] = []
        if index > 0:
            if "id" in piece:
                piece["id"] = f"{cell['id']}-{index}"[:64]
            _set_type(piece, "subslide")
            piece.setdefault("metadata", {})["course_continued"] = True
        result.append(piece)
    return result


#: Cells made of a long printed output's continuation show no (empty) input box.
OUTPUT_ONLY_TAG = "course-output-only"


def _split_output(cell):
    """A code cell whose printed output is taller than half a slide: the output's lines
    continue on the next slides (input hidden there)."""
    outputs = cell.get("outputs", [])
    code_height = cell_height(dict(cell, outputs=[]))[0]
    room = int((SLIDE_BUDGET - code_height - 40.0) / CODE_LINE)
    pieces, first = [], copy.deepcopy(cell)
    first["outputs"] = []
    current, current_room = first, max(room, 4)
    for output in outputs:
        text = output.get("text") if output.get("output_type") == "stream" else None
        text = "".join(text) if isinstance(text, list) else text
        rows = lambda line: max(1, math.ceil(len(line.rstrip("\n")) / CODE_CHARS))  # noqa: E731
        if text is None or sum(map(rows, text.splitlines())) <= current_room:
            current["outputs"].append(output)
            continue
        lines = text.splitlines(keepends=True)
        while lines:
            take, total = 0, 0
            while take < len(lines) and (take == 0 or total + rows(lines[take]) <= current_room):
                total += rows(lines[take])
                take += 1
            chunk, lines = lines[:take], lines[take:]
            current["outputs"].append(dict(copy.deepcopy(output), text="".join(chunk)))
            if lines:
                pieces.append(current)
                current = copy.deepcopy(cell)
                current["source"], current["outputs"] = "", []
                current.setdefault("metadata", {}).setdefault("tags", []).append(OUTPUT_ONLY_TAG)
                _set_type(current, "subslide")
                current["metadata"]["course_continued"] = True
                if "id" in current:
                    current["id"] = f"{cell['id']}-out{len(pieces)}"[:64]
                current_room = int((SLIDE_BUDGET - HEADING_HEIGHT[3] - 40.0) / CODE_LINE)
    pieces.append(current)
    return pieces


def _title(cell):
    """The last markdown heading (text) in ``cell``, or None."""
    if cell.get("cell_type") != "markdown":
        return None
    found = re.findall(r"^#{1,3}\s+(.+?)\s*#*\s*$", _source(cell), flags=re.M)
    return found[-1] if found else None


def _continued(title, after):
    """A subslide's heading cell: ``title (continued)``, with an id made from ``after``'s."""
    cell = {"cell_type": "markdown", "metadata": {"slideshow": {"slide_type": "subslide"},
                                                  "course_continued": True},
            "source": f"### {title} (continued)"}
    if "id" in after:
        cell["id"] = f"{after['id']}-cont"[:64]
    return cell


def fit_slides(cells):
    """Return ``cells`` arranged so that every slide fits the 1280 x 800 slide.

    Where the next cell would run past :data:`SLIDE_BUDGET`, it starts a subslide headed
    "<title> (continued)"; a cell that alone is too tall is split (:func:`_split_long`);
    figures are shrunk (their ``width`` metadata) to the room left, never below
    :data:`MIN_FIGURE_HEIGHT`, else they move to the next slide with their code.
    """
    result, used, title = [], 0.0, None
    queue = [copy.deepcopy(cell) for cell in cells]
    while queue:
        cell = queue.pop(0)
        kind = slide_type(cell)
        if kind != "notes" and not cell.get("metadata", {}).get("course_split"):
            start = 0.0 if kind in ("slide", "subslide") else used
            room = SLIDE_BUDGET - start
            pieces = _split_long(cell, room if room > 200.0 and cell.get("cell_type") == "markdown"
                                 else SLIDE_BUDGET)
            for piece in pieces:
                piece.setdefault("metadata", {})["course_split"] = True
            if len(pieces) > 1 or pieces[0] is not cell:
                queue[:0] = pieces
                continue
            cell["metadata"]["course_split"] = True
            kind = slide_type(cell)
        if kind == "notes":
            result.append(cell)
            continue
        if kind in ("slide", "subslide"):
            used = 0.0
            if cell.get("metadata", {}).get("course_continued") and title and not _title(cell):
                _set_type(cell, "-")
                result.append(_continued(title, cell))
                used = HEADING_HEIGHT[3]
        height, figures = cell_height(cell)
        natural = sum(h for _, _, h in figures)
        keep = KEEP_TAG in cell.get("metadata", {}).get("tags", [])
        room = SLIDE_BUDGET - used - height
        fits_shrunk = figures and room >= max(MIN_FIGURE_HEIGHT * len(figures), 0.7 * natural)
        # A slide that would keep only a title and a line: the browser's fit (figures, then
        # type, a little smaller) absorbs the estimate's margin of about 12 %.
        nearly_empty = used < 0.3 * SLIDE_BUDGET and used + height + natural <= 1.1 * SLIDE_BUDGET
        if used > 0 and used + height + natural > SLIDE_BUDGET and not keep and not fits_shrunk \
                and not nearly_empty:
            just_headed = result and result[-1].get("metadata", {}).get("course_continued") \
                and _source(result[-1]).endswith("(continued)")
            if just_headed:  # the heading just added is alone on its slide: keep it
                _set_type(cell, "-")
                used = HEADING_HEIGHT[3]
            elif title and not _title(cell):  # a new subslide under the same title
                result.append(_continued(title, cell))
                _set_type(cell, "-")
                used = HEADING_HEIGHT[3]
            else:
                _set_type(cell, "subslide")
                used = 0.0
            room = SLIDE_BUDGET - used - height
        if figures:
            room = max(room, MIN_FIGURE_HEIGHT * len(figures)) if used == 0 or keep else room
            scale = min(1.0, room / natural) if natural > 0 else 1.0
            for output, width, fig_height in figures:
                meta = output.setdefault("metadata", {}).setdefault("image/png", {})
                meta["width"], meta["height"] = int(width * scale), int(fig_height * scale)
            natural *= scale
        used += height + natural
        result.append(cell)
        title = _title(cell) or title
    for cell in result:
        cell.get("metadata", {}).pop("course_split", None)
        cell.get("metadata", {}).pop("course_continued", None)
    _grow_figures(result)
    return result


def _grow_figures(cells):
    """Let the figures of each slide fill the room its content leaves, up to
    :data:`MAX_FIGURE_SCALE` times their natural size and the content's width."""
    groups, current = [], []
    for cell in cells:
        if slide_type(cell) in ("slide", "subslide") and current:
            groups.append(current)
            current = []
        current.append(cell)
    groups.append(current)
    for group in groups:
        used, shown = 0.0, []
        for cell in group:
            height, _ = cell_height(cell)
            used += height
            for output in cell.get("outputs", []):
                meta = output.get("metadata", {}).get("image/png", {})
                if "image/png" in output.get("data", {}) and meta.get("height"):
                    shown.append(meta)
                    used += meta["height"]
        if not shown:
            continue
        tall = sum(meta["height"] for meta in shown)
        widest = max(meta["width"] for meta in shown)
        scale = min(MAX_FIGURE_SCALE, CONTENT_WIDTH / widest, (SLIDE_BUDGET - used + tall) / tall)
        if scale > 1.0:
            for meta in shown:
                meta["width"], meta["height"] = int(meta["width"] * scale), int(meta["height"] * scale)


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


def _exporter(reveal_prefix, out_dir):
    from nbconvert import SlidesExporter

    # The "white" theme's fonts ship with reveal.js; nbconvert's default, "simple",
    # imports its fonts from Google. The course's theme sits on top of it.
    from traitlets.config import Config

    config = Config()
    config.TagRemovePreprocessor.remove_input_tags = {OUTPUT_ONLY_TAG}
    exporter = SlidesExporter(config=config, extra_template_basedirs=[str(TEMPLATES)],
                              template_name="course_reveal", reveal_theme="white")
    if reveal_prefix is None:
        exporter.reveal_url_prefix = REVEAL_CDN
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
    reveal_prefix : path-like, optional
        A local reveal.js copy; the deck refers to it by a path relative to ``out_dir``.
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
        from course.notebook_tools import execute as run

        run(notebook, path, timeout=timeout)
    exporter = _exporter(reveal_prefix, out_dir)
    body, _ = exporter.from_notebook_node(nbformat.from_dict(prepare(notebook)))
    target = out_dir / f"{path.stem}.slides.html"
    target.write_text(body, encoding="utf-8")
    return target


def build_decks(paths, out_dir, execute=False, reveal_prefix=None, timeout=180, jobs=2):
    """Build several decks, running up to ``jobs`` notebooks at once; return their paths."""
    from concurrent.futures import ThreadPoolExecutor

    if reveal_prefix is not None:
        check_reveal_prefix(reveal_prefix)
    with ThreadPoolExecutor(max(1, int(jobs))) as pool:
        return list(pool.map(lambda name: build_deck(name, out_dir, execute=execute,
                                                     reveal_prefix=reveal_prefix,
                                                     timeout=timeout), paths))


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
    page.add_style_tag(content=".reveal .fragment, .reveal .slides section { transition: none !important; }")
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
    draw.text((gap, 14), f"{name}: {len(shots)} slides at {size[0]}x{size[1]}", fill="#1d232b", font=big)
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
        description="Turn lesson notebooks into reveal.js decks (set-up and solution cells left out).")
    parser.add_argument("notebooks", nargs="*", metavar="NOTEBOOK",
                        help="lesson notebooks (default: every notebook in notebooks/)")
    parser.add_argument("--out", default="build/slides", metavar="DIR",
                        help="folder for the decks (default build/slides)")
    parser.add_argument("--execute", action="store_true",
                        help="run each notebook first so its figures are in the slides")
    parser.add_argument("--reveal-prefix", metavar="DIR",
                        help="a local reveal.js copy (npm package reveal.js@4) for offline use")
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
    default_copy = ROOT / "build" / "vendor" / "node_modules" / "reveal.js"
    if args.contact_sheet and reveal_prefix is None and (default_copy / REVEAL_FILES[0]).is_file():
        reveal_prefix = default_copy
    try:
        if args.contact_sheet:
            if reveal_prefix is None:
                raise SlidesError("--contact-sheet renders the decks offline: pass --reveal-prefix "
                                  f"(get a copy with `{NPM_COMMAND}`)")
            chromium_path()
        missing = [name for name in notebooks if not pathlib.Path(name).is_file()]
        if missing:
            raise SlidesError(f"NOTEBOOK {missing[0]}: no such notebook")
        decks = build_decks(notebooks, args.out, execute=args.execute,
                            reveal_prefix=reveal_prefix, jobs=args.jobs)
        for target in decks:
            print(f"wrote {target}")
        if args.contact_sheet:
            for sheet in contact_sheets(decks, args.out):
                print(f"wrote {sheet}")
    except SlidesError as exc:
        print(f"python -m course slides: {exc}", file=sys.stderr)
        return 2
    return 0
