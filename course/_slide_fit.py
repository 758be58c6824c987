"""How a lesson's cells are arranged so that every slide fits: see :mod:`course.slides`.

The deck's slide is 1280 x 800 CSS px. Each cell's height there is *estimated* from its
text (lines wrapped at the theme's type sizes), its code and its figures' sizes; where a
slide would run past :data:`SLIDE_BUDGET` a subslide starts, headed "<title> (continued)";
cells taller than a slide are split; figures are sized to the room left. The estimates
were calibrated against the heights measured in Chromium (median error about 10 %); the
deck's own script is the safety net for the rest (it shrinks a slide's figures, then its
type, to 70 % at most).
"""

import base64
import copy
import math
import re
import struct


def slide_type(cell):
    """Return a cell's ``slideshow.slide_type`` ("-" when it has none)."""
    return cell.get("metadata", {}).get("slideshow", {}).get("slide_type", "-")


#: The deck's slide, in CSS px (the template's Reveal.initialize width and height).
SLIDE_WIDTH, SLIDE_HEIGHT = 1280, 800
#: The content's width (the theme pads each slide by 56 px left and right).
CONTENT_WIDTH = SLIDE_WIDTH - 2 * 56
#: The height the content of one slide may take (the theme pads 16 px top and bottom;
#: the rest is a margin for the estimate's error).
SLIDE_BUDGET = 740
#: A figure is shrunk to share a slide only so far: to :data:`MIN_FIGURE_SCALE` of its
#: natural size (at most the content's width), and never below this height (a figure less
#: tall than this is not shrunk at all). Otherwise it moves to the next slide.
MIN_FIGURE_HEIGHT = 380
#: How far a figure may shrink (its type with it): its 13 pt labels stay readable.
MIN_FIGURE_SCALE = 0.75
#: The output metadata key (``image/png``) where a figure's full size on the slide, its
#: natural width at most the content's, is kept (what a shown width is measured against).
FULL_WIDTH_KEY = "course_full_width"
#: The size assumed for a picture that does not say (not a readable PNG).
DEFAULT_FIGURE = (640, 480)
#: A figure with room to spare grows to at most this many times its natural size.
MAX_FIGURE_SCALE = 1.5
#: Prose: 30 px type, 1.35 line height; about 100 characters of Source Sans Pro
#: per line (calibrated against Chromium).
TEXT_LINE, TEXT_CHARS = 41.0, 100
#: Code: 22 px DejaVu Sans Mono (13.2 px a character) in a box 1130 px wide; printed
#: output sits in a narrower box (75 characters, measured in Chromium). Both wrap at spaces.
CODE_LINE, CODE_CHARS, OUTPUT_CHARS = 29.7, 84, 75
HEADING_HEIGHT = {1: 80.0, 2: 82.0, 3: 58.0, 4: 52.0}
CELL_GAP = 14.0
KEEP_TAG = "keep-with-previous"


def cell_source(cell):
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
    """Prose as the slide sets it: source lines of one paragraph run together (Markdown's
    soft line breaks), a new line at each list item, answer (``<details>``) and hard break."""
    logical = []
    for line in text.splitlines():
        if not line.strip():
            continue
        starts = (not logical or _ITEM.match(line) or line.lstrip().startswith("\u25b6")
                  or logical[-1].endswith(("  ", "\\", "<br>"))
                  or logical[-1].lstrip().startswith("\u25b6"))
        if starts:
            logical.append(line)
        else:
            logical[-1] += " " + line.strip()
    lines = sum(max(1, math.ceil(len(_plain(line)) / chars)) for line in logical)
    return lines * TEXT_LINE


def _markdown_blocks(source):
    """Split markdown into blocks (paragraphs, whole lists, tables, display maths, fences).

    A ``<details>`` element (an answer) is never cut; an indented block after a list item
    (the item's second paragraph, its answer) stays with the item.
    """
    blocks, current, fence, depth, gap = [], [], False, 0, False
    for line in source.splitlines():
        if line.strip().startswith("```"):
            fence = not fence
        if not line.strip() and not fence and depth <= 0:
            if current:
                blocks.append("\n".join(current))
                current = []
            gap = True
            continue
        if gap and not current and blocks and line[:1] in (" ", "\t") and _ITEM.match(blocks[-1]):
            current = [blocks.pop(), ""]  # a continuation of the item before
        gap = False
        depth += line.count("<details") - line.count("</details>")
        current.append(line)
    if current:
        blocks.append("\n".join(current))
    return blocks


def _open_details(text):
    """Markdown as the slide shows it once every ``<details>`` (an answer) is clicked open:
    the summary line, then what the box holds.

    A lecturer opens the answers in class, and the deck then refits the slide; so a slide's
    room is measured with its answers open (closed, they would fit a slide that the deck
    must shrink to 70 % type, too small for a projector, when they are opened).
    """
    return re.sub(r"</details>", "\n",
                  re.sub(r"<details[^>]*>\s*(?:<summary>(.*?)</summary>)?",
                         lambda m: "\n\u25b6 " + (m.group(1) or "Details") + "\n", text,
                         flags=re.S))


def _block_height(block):
    return _shown_height(_open_details(block) if "<details" in block else block)


def _shown_height(block):
    first = block.lstrip()
    heading = re.match(r"(#{1,6})\s", first)
    if heading:
        level = len(heading.group(1))
        title, _, rest = block.partition("\n")
        return HEADING_HEIGHT.get(level, 50.0) + (_shown_height(rest) if rest.strip() else 0.0)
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


def _rows(line, chars=CODE_CHARS):
    """How many rows a line of code or printed text takes, wrapped at spaces (pre-wrap)."""
    if len(line) <= chars:
        return 1
    import textwrap

    return max(1, len(textwrap.wrap(line, chars, drop_whitespace=False, replace_whitespace=False,
                                    break_on_hyphens=False)))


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
        lines = sum(_rows(line, OUTPUT_CHARS) for line in text.splitlines())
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
        blocks = _markdown_blocks(cell_source(cell))
        return sum(_block_height(block) for block in blocks) + CELL_GAP, []
    if cell.get("cell_type") != "code":
        return 0.0, []
    source = cell_source(cell)
    lines = sum(_rows(line) for line in source.splitlines())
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


def _is_heading(block):
    return bool(re.match(r"#{1,6}\s", block.lstrip()))


def _is_lead_in(block):
    """A paragraph that introduces what follows ("... you will be able to", "...:")."""
    text = block.strip()
    return bool(text) and not _ITEM.match(block) and not _is_heading(block) \
        and not text.startswith(("|", "```", "$$", "<")) \
        and (text[-1] == ":" or len(text) < 160 and text[-1].isalnum())


def _break_point(blocks, size, room):
    """Where to end a slide whose ``blocks`` leave no room for one more of ``size`` px.

    The latest place where a section starts (before a heading, or before a list with the
    sentence that introduces it) is taken, if what comes before fills at least a third of
    the slide and what goes on fits the next; else the slide is cut at the end, less any
    headings and introducing sentence there (never last on a slide).
    """
    heights = [_block_height(block) for block in blocks]
    for cut in range(len(blocks) - 1, 0, -1):
        starts = _is_heading(blocks[cut]) or (
            _ITEM.match(blocks[cut]) and not _ITEM.match(blocks[cut - 1])
            and not _is_lead_in(blocks[cut - 1]))
        starts = starts or (_is_lead_in(blocks[cut]) and cut + 1 < len(blocks)
                            and _ITEM.match(blocks[cut + 1]))
        if not starts:
            continue
        if sum(heights[:cut]) < room / 3:
            break
        if sum(heights[cut:]) + size <= SLIDE_BUDGET - 60.0:
            return cut
    cut = len(blocks)
    while cut > 0 and (_is_heading(blocks[cut - 1]) or _is_lead_in(blocks[cut - 1])):
        cut -= 1
    return cut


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
        for block in _small_blocks(cell_source(cell), first):
            size = _block_height(block)
            room = (first if not pieces else SLIDE_BUDGET) - 60.0
            if (current or not pieces and first < SLIDE_BUDGET) and used + size > room:
                cut = _break_point(current, size, room)
                if cut == 0 and pieces:
                    cut = len(current)
                carried = current[cut:]
                pieces.append(current[:cut])
                current, used = carried, sum(map(_block_height, carried))
            current.append(block)
            used += size
        pieces.append(current)
        texts = [_join_blocks(piece) if piece else "" for piece in pieces]
    elif cell.get("cell_type") == "code" and _output_text_height(cell) > SLIDE_BUDGET / 2:
        return _split_output(cell)
    elif cell.get("cell_type") == "code":
        lines = cell_source(cell).splitlines()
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
        rows = lambda line: _rows(line.rstrip("\n"), OUTPUT_CHARS)  # noqa: E731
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
    found = re.findall(r"^#{1,3}\s+(.+?)\s*#*\s*$", cell_source(cell), flags=re.M)
    return found[-1] if found else None


def _continued(title, after):
    """A subslide's heading cell: ``title (continued)``, with an id made from ``after``'s."""
    cell = {"cell_type": "markdown", "metadata": {"slideshow": {"slide_type": "subslide"},
                                                  "course_continued": True},
            "source": f"### {title} (continued)"}
    if "id" in after:
        cell["id"] = f"{after['id']}-cont"[:64]
    return cell


def _smallest(height):
    """The least height a figure of natural ``height`` may be shown at (see
    :data:`MIN_FIGURE_SCALE`)."""
    return min(height, max(MIN_FIGURE_HEIGHT, MIN_FIGURE_SCALE * height))


def _split_at_figure(cell, room):
    """Cut ``cell``'s outputs before the first one that does not fit in ``room`` px (with the
    code and the outputs before it, every figure at its least size; a prediction's answer
    printed after its figure counts too); return the rest, a cell of its own that continues
    on the next slide without its input, or None if there is nothing to keep here."""
    outputs = cell.get("outputs", [])
    shown, cut = dict(cell, outputs=[]), None
    for index in range(len(outputs)):
        head = dict(cell, outputs=outputs[:index + 1])
        height, figures = cell_height(head)
        if figures and height + sum(_smallest(h) for _, _, h in figures) > room:
            cut = index
            break
        shown = head
    if cut == 0 and not cell_source(cell).strip():  # the figure alone: the rest goes on
        cut, shown = 1, dict(cell, outputs=outputs[:1])
    if cut is None or cut >= len(outputs):
        return None
    tail = copy.deepcopy(cell)
    tail["source"], tail["outputs"] = "", copy.deepcopy(outputs[cut:])
    tags = tail.setdefault("metadata", {}).setdefault("tags", [])
    if OUTPUT_ONLY_TAG not in tags:
        tags.append(OUTPUT_ONLY_TAG)
    _set_type(tail, "subslide")
    tail["metadata"]["course_continued"] = True
    tail["metadata"]["course_split"] = True
    if "id" in tail:
        tail["id"] = f"{cell['id']}-fig{cut}"[:64]
    cell["outputs"] = shown["outputs"]
    return tail


def fit_slides(cells):
    """Return ``cells`` arranged so that every slide fits the 1280 x 800 slide.

    Where the next cell would run past :data:`SLIDE_BUDGET`, it starts a subslide headed
    "<title> (continued)"; a cell that alone is too tall is split (:func:`_split_long`);
    figures are shrunk (their ``width`` metadata) to the room left, never below their
    readable size (:data:`MIN_FIGURE_SCALE`, :data:`MIN_FIGURE_HEIGHT`), else they move to
    the next slide with their code; where the code and its figure do not fit one slide
    together, the figure (and the outputs after it) continue on the next.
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
        least = sum(_smallest(h) for _, _, h in figures)
        keep = KEEP_TAG in cell.get("metadata", {}).get("tags", [])
        room = SLIDE_BUDGET - used - height
        fits_shrunk = figures and room >= least
        # A slide that would keep only a title and a line: the browser's fit (figures, then
        # type, a little smaller) absorbs the estimate's margin of about 12 %.
        nearly_empty = used < 0.3 * SLIDE_BUDGET and used + height + natural <= 1.1 * SLIDE_BUDGET
        # Nor is a slide left with a line of prose when its code fits: the figure goes on.
        nearly_empty = nearly_empty or (used < 0.3 * SLIDE_BUDGET and figures
                                        and cell_source(cell).strip()
                                        and used + height <= SLIDE_BUDGET - MIN_FIGURE_HEIGHT / 2)
        if used > 0 and used + height + natural > SLIDE_BUDGET and not keep and not fits_shrunk \
                and not nearly_empty:
            just_headed = result and result[-1].get("metadata", {}).get("course_continued") \
                and cell_source(result[-1]).endswith("(continued)")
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
        if figures and room < least and not keep:
            # Even on a slide of their own, the code and its figures do not fit together:
            # the outputs from the first figure that finds no room on go to the next slide.
            tail = _split_at_figure(cell, SLIDE_BUDGET - used)
            if tail is not None:
                queue.insert(0, tail)
                height, figures = cell_height(cell)
                natural = sum(h for _, _, h in figures)
                least = sum(_smallest(h) for _, _, h in figures)
                room = SLIDE_BUDGET - used - height
        if figures:
            room = max(room, MIN_FIGURE_HEIGHT * len(figures)) if used == 0 or keep else room
            # Never below the readable size: a slide that still runs over is for the deck's
            # own fit (and the browser test reports it).
            scale = min(1.0, max(room, least) / natural) if natural > 0 else 1.0
            for output, width, fig_height in figures:
                meta = output.setdefault("metadata", {}).setdefault("image/png", {})
                meta.setdefault(FULL_WIDTH_KEY, int(width))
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
                meta["width"] = int(meta["width"] * scale)
                meta["height"] = int(meta["height"] * scale)



def figure_scales(cells):
    """For each slide of fitted ``cells`` (in deck order), the smallest share of its full
    size that a figure on it is given (1.0 for a slide without figures; above 1 where every
    figure grew). The deck's own fit in the browser may shrink them further (the
    template's ``data-course-figure-scale``)."""
    scales = []
    for cell in cells:
        kind = slide_type(cell)
        if kind == "notes":
            continue
        if kind in ("slide", "subslide") or not scales:
            scales.append(None)
        for output in cell.get("outputs", []):
            meta = output.get("metadata", {}).get("image/png", {})
            if "image/png" in output.get("data", {}) and meta.get(FULL_WIDTH_KEY):
                share = meta["width"] / meta[FULL_WIDTH_KEY]
                scales[-1] = share if scales[-1] is None else min(scales[-1], share)
    return [1.0 if share is None else share for share in scales]
