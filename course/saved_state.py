"""The last state of a browser-drawn explorer or a prediction, as outputs a notebook keeps.

When a notebook is saved, JupyterLab and Notebook 7 can put the state of every widget model
into the file (the Jupyter widgets setting *Save widget state automatically*, which
``python -m course lab`` switches on). :mod:`course.saved_notebooks` then turns each
explorer's or prediction's widget output into plain outputs that need no kernel and no
widget manager, built here from that state alone:

* a **browser-drawn explorer** (:class:`course.widgets.browser.CurveExplorer`) becomes an
  SVG picture of its curve, drawn as M·P from the matrix and points the page held (the same
  product as ``explorer.js``), and a text: its title, description, current setting and the
  coordinates of every point;
* a **prediction** (:func:`course.widgets.predict`) becomes its question with every option,
  the one the student chose marked, the verdict once committed, and what the reveal showed
  (its pictures and values, as the Output widget held them).

Everything here works on plain JSON data (lists, dicts, strings): the Jupyter server calls
it on save, so it imports nothing beyond the standard library.
"""

import html
import math
import re

#: Where a widget output refers to another model ("IPY_MODEL_" + its id).
MODEL_REFERENCE = "IPY_MODEL_"

#: The widget view's MIME type (ipywidgets).
WIDGET_MIME = "application/vnd.jupyter.widget-view+json"

#: The traits by which a widget state is known as a browser-drawn explorer's.
EXPLORER_KEYS = frozenset({"points", "settings", "setting", "view"})

#: The CSS classes predict() gives its widgets, so the state says which child is which.
PREDICT_CLASS = "course-predict"
PREDICT_PARTS = {"question": "course-predict-question", "choice": "course-predict-choice",
                 "output": "course-predict-output", "verdict": "course-predict-verdict"}

#: What a saved explorer and a saved prediction say above their last state.
EXPLORER_HINT = ("*The explorer as you left it, saved: run the cell to make it live again "
                 "(Shift+Enter).*")
PREDICTION_HINT = ("*The prediction as you left it, saved: run the cell to make it live "
                   "again (Shift+Enter).*")

# The drawing's size and margin, in SVG pixels (as explorer.js draws it).
WIDTH, HEIGHT, PAD = 520, 390, 14

_TAG = re.compile(r"<[^>]*>")


def _text_of(markup):
    """The text of an HTML fragment (tags removed, entities decoded, spaces folded)."""
    return " ".join(html.unescape(_TAG.sub(" ", str(markup))).split())


def _markdown_escape(text):
    """``text`` safe inside Markdown: the characters Markdown reads as markup escaped."""
    return re.sub(r"([\\`*_{}\[\]<>#|~])", r"\\\1", str(text))


def _number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(
        value)


def _points(value):
    """``value`` as a list of (x, y) floats, or None if it is not rows of two numbers."""
    if not isinstance(value, list) or not value:
        return None
    rows = []
    for row in value:
        if not (isinstance(row, list) and len(row) == 2 and all(_number(v) for v in row)):
            return None
        rows.append((float(row[0]), float(row[1])))
    return rows


def _product(matrix, points):
    """M·P for a matrix given as rows (one row per λ_j) and points (x, y): eq. C = M P."""
    if not isinstance(matrix, list):
        return None
    out = []
    for row in matrix:
        if not isinstance(row, list) or len(row) != len(points) or not all(
                _number(v) for v in row):
            return None
        out.append((sum(m * p[0] for m, p in zip(row, points, strict=True)),
                    sum(m * p[1] for m, p in zip(row, points, strict=True))))
    return out


def is_explorer_state(state):
    """True if a widget model's state (its ``state`` dict) is a browser-drawn explorer's."""
    return (isinstance(state, dict) and EXPLORER_KEYS <= state.keys()
            and _points(state.get("points")) is not None
            and isinstance(state.get("settings"), dict)
            and state.get("setting") in state["settings"])


def _role(theme, name, key, default):
    try:
        value = theme["roles"][name][key]
    except (KeyError, TypeError):
        return default
    if isinstance(default, str):
        return value if isinstance(value, str) and re.fullmatch(r"#?[\w(),. %-]{1,40}",
                                                                value) else default
    return value if _number(value) else default


def explorer_svg(state):
    """An SVG picture of a browser-drawn explorer's current curve, from its widget state.

    Draws what ``explorer.js`` draws for the state's setting: the dashed control graph,
    the curve M·P, de Casteljau's levels at the state's λ when it has them, the point at the
    frame's λ, and the control points with their names, in the same view box.

    Parameters
    ----------
    state : dict
        The model's state: ``points``, ``settings`` (each with its ``curve`` matrix),
        ``setting``, ``view`` ``[x0, x1, y0, y1]``, and optionally ``theme``, ``labels``,
        ``segments``, ``lam_index``, ``frame``, ``frame_index``, ``title``, ``description``.

    Returns
    -------
    str
        A standalone SVG document.

    Raises
    ------
    ValueError
        If the state is not a browser-drawn explorer's (see :func:`is_explorer_state`) or
        its matrix does not fit its points.
    """
    if not is_explorer_state(state):
        raise ValueError("state must be a browser-drawn explorer's widget state (points, "
                         "settings, setting and view)")
    points = _points(state["points"])
    entry = state["settings"][state["setting"]]
    curve = _product(entry.get("curve") if isinstance(entry, dict) else None, points)
    if curve is None:
        raise ValueError("state: the current setting's matrix M must have one column per "
                         f"point ({len(points)})")
    view = state.get("view")
    if not (isinstance(view, list) and len(view) == 4 and all(_number(v) for v in view)
            and view[1] > view[0] and view[3] > view[2]):
        xs = [p[0] for p in points + curve]
        ys = [p[1] for p in points + curve]
        span = max(max(xs) - min(xs), max(ys) - min(ys), 1e-9)
        view = [min(xs) - 0.2 * span, max(xs) + 0.2 * span,
                min(ys) - 0.2 * span, max(ys) + 0.2 * span]
    x0, x1, y0, y1 = (float(v) for v in view)
    scale = min((WIDTH - 2 * PAD) / (x1 - x0), (HEIGHT - 2 * PAD) / (y1 - y0))
    ox = (WIDTH - scale * (x1 - x0)) / 2
    oy = (HEIGHT - scale * (y1 - y0)) / 2

    def at(point):
        return (f"{ox + scale * (point[0] - x0):.2f},"
                f"{HEIGHT - oy - scale * (point[1] - y0):.2f}")

    theme = state.get("theme") if isinstance(state.get("theme"), dict) else {}
    title = str(state.get("title") or "A curve explorer")
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {WIDTH} {HEIGHT}" '
             f'width="{WIDTH}" height="{HEIGHT}" role="img" '
             f'aria-label="{html.escape(title)}">',
             f"<title>{html.escape(title)}</title>",
             f"<desc>{html.escape(explorer_text(state, markdown=False))}</desc>",
             f'<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/>']

    graph = _role(theme, "control_graph", "color", "#777777")
    graph_width = _role(theme, "control_graph", "width", 1.3)
    segments = state.get("segments")
    if not isinstance(segments, list):
        segments = [[i, i + 1] for i in range(len(points) - 1)]
    legs = "".join(f"M{at(points[a])}L{at(points[b])}" for a, b in (
        s for s in segments if isinstance(s, list) and len(s) == 2
        and all(isinstance(i, int) and 0 <= i < len(points) for i in s)))
    if legs:
        parts.append(f'<path class="course-polygon" d="{legs}" fill="none" stroke="{graph}" '
                     f'stroke-width="{graph_width:.2f}" stroke-dasharray="'
                     f'{3.7 * graph_width:.2f} {1.6 * graph_width:.2f}"/>')

    colour = _role(theme, "curve", "color", "#0072B2")
    width = _role(theme, "curve", "width", 2.7)
    parts.append(f'<path class="course-curve" d="M{"L".join(at(p) for p in curve)}" '
                 f'fill="none" stroke="{colour}" stroke-width="{width:.2f}" '
                 'stroke-linecap="round" stroke-linejoin="round"/>')

    marker = _role(theme, "point", "color", "#000000")
    marker_size = _role(theme, "point", "size", 4.0)
    levels = entry.get("levels")
    lam_index = state.get("lam_index")
    if isinstance(levels, list) and isinstance(lam_index, int) and 0 <= lam_index < len(
            levels) and isinstance(levels[lam_index], list):
        palette = theme.get("level_colors") if isinstance(theme.get("level_colors"),
                                                          list) else ["#E69F00"]
        for r, level in enumerate(levels[lam_index][1:], start=1):
            flat = _product(level, points)
            if not flat:
                continue
            if len(flat) == 1:
                parts.append(_dot(at(flat[0]), marker_size, marker, "course-lam-point"))
                continue
            tint = (_role(theme, "tangent_segment", "color", "#CC79A7") if len(flat) == 2
                    else str(palette[(r - 1) % len(palette)]))
            parts.append(f'<path class="course-level" d="M{"L".join(at(p) for p in flat)}" '
                         f'fill="none" stroke="{html.escape(tint)}" stroke-width="1.5"/>')
            parts.extend(_dot(at(p), 3.0, html.escape(tint), "course-level-point")
                         for p in flat)
    frame_index = state.get("frame_index")
    if state.get("frame") and isinstance(frame_index, int) and 0 <= frame_index < len(curve):
        parts.append(_dot(at(curve[frame_index]), marker_size, marker, "course-lam-point"))

    labels = state.get("labels") if isinstance(state.get("labels"), list) else []
    roles = state.get("point_roles") if isinstance(state.get("point_roles"), list) else []
    for i, point in enumerate(points):
        role = roles[i] if i < len(roles) and isinstance(roles[i], str) else "control_points"
        fill = _role(theme, role, "color", _role(theme, "control_points", "color", "#D55E00"))
        size = max(_role(theme, role, "size", 5.0), 5.0)
        parts.append(_dot(at(point), size, fill, "course-point"))
        name = str(labels[i]) if i < len(labels) else f"P{i}"
        x, y = (float(v) for v in at(point).split(","))
        parts.append(f'<text x="{x + 7:.2f}" y="{y - 7:.2f}" font-size="12" '
                     f'font-family="DejaVu Sans, Verdana, sans-serif" fill="#333333">'
                     f"{html.escape(name)}</text>")
    parts.append("</svg>")
    return "".join(parts)


def _dot(centre, radius, fill, css):
    x, y = centre.split(",")
    return (f'<circle class="{css}" cx="{x}" cy="{y}" r="{radius:.2f}" fill="{fill}" '
            'stroke="white" stroke-width="1.3"/>')


def explorer_text(state, markdown=True):
    """A browser-drawn explorer's last state in words: title, description, setting, points.

    Parameters
    ----------
    state : dict
        The model's state (see :func:`explorer_svg`).
    markdown : bool, optional
        Markdown (the title in bold, the text escaped) or plain text.

    Returns
    -------
    str
    """
    points = _points(state.get("points")) or []
    labels = state.get("labels") if isinstance(state.get("labels"), list) else []
    where = "; ".join(
        f"{labels[i] if i < len(labels) else f'P{i}'} at ({x:.2f}, {y:.2f})"
        for i, (x, y) in enumerate(points))
    lines = [str(state.get("title") or "A curve explorer"),
             str(state.get("description") or "").strip()]
    settings = state.get("settings") if isinstance(state.get("settings"), dict) else {}
    last = []
    if len(settings) > 1:
        last.append(f"{state.get('setting_label') or 'setting'}: {state.get('setting')}")
    lam_values, lam_index = state.get("lam_values"), state.get("lam_index")
    if isinstance(lam_values, list) and isinstance(lam_index, int) and 0 <= lam_index < len(
            lam_values) and _number(lam_values[lam_index]):
        last.append(f"λ = {lam_values[lam_index]:.2f}")
    entry = settings.get(state.get("setting"))
    frame_index = state.get("frame_index")
    if state.get("frame") and isinstance(entry, dict) and isinstance(
            entry.get("lam"), list) and isinstance(frame_index, int) and 0 <= frame_index < len(
            entry["lam"]) and _number(entry["lam"][frame_index]):
        last.append(f"λ = {entry['lam'][frame_index]:.2f}")
    if where:
        last.append(f"points: {where}")
    if state.get("status"):
        last.append(str(state["status"]))
    state_line = "Last state: " + "; ".join(last) + "." if last else ""
    if not markdown:
        return " ".join(line for line in (*lines, state_line) if line)
    title, description = lines
    return "\n\n".join(line for line in (
        f"**{_markdown_escape(title)}.** {_markdown_escape(description)}".strip(),
        _markdown_escape(state_line)) if line)


def _output(data):
    return {"output_type": "display_data", "metadata": {}, "data": data}


def explorer_outputs(state):
    """The outputs a saved notebook keeps for a browser-drawn explorer: a hint, the SVG
    picture (with its text as the plain-text alternative) and the text."""
    return [_output({"text/markdown": EXPLORER_HINT, "text/plain": _text_of(EXPLORER_HINT)}),
            _output({"image/svg+xml": explorer_svg(state),
                     "text/plain": explorer_text(state, markdown=False)}),
            _output({"text/markdown": explorer_text(state),
                     "text/plain": explorer_text(state, markdown=False)})]


def _reference(value):
    """The model id an ``IPY_MODEL_`` reference names, or None."""
    if isinstance(value, str) and value.startswith(MODEL_REFERENCE):
        return value[len(MODEL_REFERENCE):]
    return None


def _classes(state):
    classes = state.get("_dom_classes") if isinstance(state, dict) else None
    return list(classes) if isinstance(classes, (list, tuple)) else []


def is_prediction_state(state):
    """True if a widget model's state is the box predict() shows."""
    return PREDICT_CLASS in _classes(state)


def _parts(state, states):
    """predict()'s children, by the class each carries: ``{"question": state, ...}``."""
    found = {}
    for child in state.get("children") or []:
        child_state = (states.get(_reference(child)) or {}).get("state")
        for part, css in PREDICT_PARTS.items():
            if css in _classes(child_state):
                found[part] = child_state
    return found


def prediction_markdown(state, states):
    """A prediction's last state in Markdown: question, options (the choice marked), verdict.

    Parameters
    ----------
    state : dict
        The state of the box predict() shows.
    states : dict
        Every model's entry of the saved widget state, by model id (to read its children).
    """
    parts = _parts(state, states)
    question = _text_of((parts.get("question") or {}).get("value", "")) or "Predict"
    choice = parts.get("choice") or {}
    labels = choice.get("_options_labels") if isinstance(choice.get("_options_labels"),
                                                        list) else []
    index = choice.get("index")
    chosen = index if isinstance(index, int) and 0 <= index < len(labels) else None
    verdict = _text_of((parts.get("verdict") or {}).get("value", ""))
    if question.lower().startswith("predict:"):
        question = question[len("predict:"):].strip()
    lines = [f"**Predict:** {_markdown_escape(question)}", ""]
    for i, label in enumerate(labels):
        mark = "◉" if i == chosen else "○"
        note = ""
        if i == chosen:
            note = " — *your guess*" if verdict else " — *chosen, not committed yet*"
        lines.append(f"- {mark} {_markdown_escape(label)}{note}")
    lines.append("")
    if verdict:
        lines.append(f"**{_markdown_escape(verdict)}**")
    elif chosen is None:
        lines.append("*No option chosen yet.*")
    else:
        lines.append("*Not committed: the answer is still hidden.*")
    return "\n".join(lines).strip() + "\n"


def prediction_outputs(state, states, freeze):
    """The outputs a saved notebook keeps for a prediction: a hint, its Markdown and, once
    revealed, what the reveal showed.

    ``freeze(output)`` turns one output the reveal showed into the outputs to keep (a
    nested explorer into its picture); see :func:`course.saved_notebooks.freeze_output`.
    """
    text = prediction_markdown(state, states)
    kept = [_output({"text/markdown": PREDICTION_HINT, "text/plain": _text_of(PREDICTION_HINT)}),
            _output({"text/markdown": text, "text/plain": text})]
    revealed = (_parts(state, states).get("output") or {}).get("outputs")
    for output in revealed if isinstance(revealed, list) else []:
        if isinstance(output, dict) and output.get("output_type") in (
                "display_data", "execute_result", "stream", "error"):
            kept.extend(freeze(output))
    return kept


def references(value):
    """Every model id that ``value`` (a model's state) refers to, at any depth."""
    found = set()
    stack = [value]
    while stack:
        item = stack.pop()
        if isinstance(item, dict):
            view = item.get(WIDGET_MIME) if isinstance(item.get(WIDGET_MIME), dict) else None
            if view and isinstance(view.get("model_id"), str):
                found.add(view["model_id"])
            stack.extend(item.values())
        elif isinstance(item, list):
            stack.extend(item)
        else:
            target = _reference(item)
            if target:
                found.add(target)
    return found


def explorer_mimebundle(bundle, state, fallback_key="curves-course-fallback"):
    """A browser-drawn explorer's display data with its picture beside the widget view.

    For an explorer's own ``_repr_mimebundle_``: ``bundle`` is what the widget returns
    (``anywidget.AnyWidget._repr_mimebundle_``), ``state`` its ``get_state()``. A front end
    with a widget manager still shows the live view; an export, or a notebook saved without
    widget state, shows the SVG picture of the curve as it was displayed, and the save hook
    keeps it (the output's metadata ``fallback_key``,
    :data:`course.saved_notebooks.FALLBACK_KEY`).

    Returns
    -------
    tuple of dict
        ``(data, metadata)``.
    """
    data, metadata = bundle if isinstance(bundle, tuple) else (bundle, {})
    data = dict(data or {})
    data["image/svg+xml"] = explorer_svg(state)
    data["text/plain"] = explorer_text(state, markdown=False)
    return data, {**(metadata or {}), fallback_key: True}
