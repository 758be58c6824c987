"""What a figure shows, in words: the alternative text of every picture of the course.

Every public drawing function of :mod:`course.plotting` records a sentence about what it
drew (:func:`describe`), for example "a cubic Bézier curve with its 4 control points and
control graph". The sentences are kept per figure, in the order they were drawn, and an
explorer's ``update`` replaces its own sentence (the same ``key``), so the description
always tells the figure's current state. :func:`description` joins them.

In a notebook, :func:`install_alt_text` makes every matplotlib figure that IPython shows
as a PNG carry its description: as the output's ``alt`` metadata
(``{"image/png": {"alt": ...}}``), which the course's website and slide decks write as the
image's ``alt`` attribute, and as its ``text/plain`` form, which a screen reader in
JupyterLab reads. A figure drawn without the course's functions still gets a description,
made from its titles, axis labels and legend entries (:func:`fallback_description`).

Layering: part of the presentation layer; it imports matplotlib only inside functions.
"""

import sys
import weakref

#: figure -> {key: (axes or None, sentence)}, in drawing order (dicts keep insertion order).
_REGISTRY = weakref.WeakKeyDictionary()

#: Names of polynomial degrees, for "a cubic Bézier curve".
DEGREE_WORDS = {0: "constant", 1: "linear", 2: "quadratic", 3: "cubic", 4: "quartic",
                5: "quintic"}

#: How the words of a curve class's name are written in prose.
_KIND_WORDS = {"Bezier": "Bézier", "BSpline": "B-spline", "NURBS": "NURBS", "Nurbs": "NURBS"}


def _figure_of(target):
    figure = getattr(target, "figure", None)
    if figure is None:
        raise TypeError(f"describe: expected a matplotlib Figure or Axes, got "
                        f"{type(target).__name__}")
    # A Figure's .figure is itself; a subfigure's is its parent figure.
    while getattr(figure, "figure", figure) is not figure:
        figure = figure.figure
    return figure


def describe(target, text, key=None):
    """Record that ``text`` was drawn on ``target`` (an Axes or a Figure); return ``text``.

    Parameters
    ----------
    target : matplotlib Axes or Figure
        Where it was drawn.
    text : str
        A noun phrase about what was drawn ("a cubic Bézier curve with ...").
    key : hashable, optional
        An artist's own key: recording again with the same key replaces the sentence
        (an explorer's ``update`` keeps its description current). Default: a new entry.

    Raises
    ------
    TypeError
        If ``target`` is neither an Axes nor a Figure.
    ValueError
        If ``text`` is empty.
    """
    text = str(text).strip()
    if not text:
        raise ValueError("describe: text must say what was drawn; got an empty string")
    figure = _figure_of(target)
    entries = _REGISTRY.setdefault(figure, {})
    axes = target if target is not figure and hasattr(target, "get_title") else None
    entries[key if key is not None else ("entry", len(entries))] = (axes, text)
    return text


def descriptions(figure):
    """The sentences recorded for ``figure`` (a Figure or Axes), in drawing order."""
    return [text for _, text in _REGISTRY.get(_figure_of(figure), {}).values()]


def _panels(figure):
    """The recorded sentences grouped by panel, in the figure's panel order.

    One panel: its sentences. Several: each group starts with the panel's title (or its
    number), so that three profiles side by side do not read as one sentence three times.
    """
    entries = list(_REGISTRY.get(figure, {}).values())
    if not entries:
        return []
    by_axes = {}
    for axes, text in entries:
        sentences = by_axes.setdefault(id(axes), (axes, []))[1]
        if text not in sentences:
            sentences.append(text)
    if len(by_axes) == 1:
        return next(iter(by_axes.values()))[1]
    order = {id(ax): k for k, ax in enumerate(figure.axes)}
    groups = sorted(by_axes.values(), key=lambda item: order.get(id(item[0]), len(order)))
    parts = []
    for number, (axes, sentences) in enumerate(groups, 1):
        title = axes.get_title().strip() if axes is not None else ""
        label = f"panel {number}" + (f", “{title}”" if title else "")
        parts.append(f"{label}: " + "; ".join(sentences))
    return [f"{len(groups)} panels. " + ". ".join(p[0].upper() + p[1:] for p in parts)]


def fallback_description(figure):
    """A description made from a figure's own texts: titles, axis labels, legend entries."""
    figure = _figure_of(figure)
    parts = []
    title = figure._suptitle.get_text() if getattr(figure, "_suptitle", None) else ""
    for ax in figure.axes:
        words = []
        if ax.get_title():
            words.append(f"titled “{ax.get_title()}”")
        labels = [label for label in (ax.get_xlabel(), ax.get_ylabel()) if label]
        if labels:
            words.append("axes " + " and ".join(labels))
        legend = ax.get_legend()
        if legend is not None:
            entries = [t.get_text() for t in legend.get_texts() if t.get_text()]
            if entries:
                words.append("showing " + ", ".join(entries))
        if words:
            parts.append("a plot " + ", ".join(words))
    text = "; ".join(parts) or f"a figure with {len(figure.axes)} plot(s)"
    return f"{title}: {text}" if title else text


def description(figure):
    """The alternative text of ``figure``: its recorded sentences, else a fallback.

    Returns a sentence starting with a capital letter and ending with a full stop;
    TeX dollar signs are removed (a screen reader reads ``\\lambda`` better than
    ``$\\lambda$``, and λ best; the course's functions write Greek letters as such).
    """
    recorded = _panels(_figure_of(figure))
    text = "; ".join(recorded) if recorded else fallback_description(figure)
    text = plain_text(text)
    text = text[0].upper() + text[1:]
    return text if text.endswith(".") else text + "."


#: TeX in labels, as a screen reader should read it.
_TEX_WORDS = {"\\lambda": "λ", "\\varepsilon": "ε", "\\gamma": "γ", "\\nu": "ν",
              "\\mathrm": "", "\\,": " ", "\\approx": "≈", "\\Sigma": "Σ", "\\sum": "Σ",
              "$": "", "{": "", "}": ""}


def plain_text(text):
    """``text`` without TeX markup: ``$BZ_{i,3}(\\lambda)$`` becomes ``BZ_i,3(λ)``."""
    for tex, word in _TEX_WORDS.items():
        text = text.replace(tex, word)
    return " ".join(text.split())


def degree_words(degree):
    """"cubic" for 3, ..., "degree-7" beyond quintic."""
    return DEGREE_WORDS.get(int(degree), f"degree-{int(degree)}")


def curve_words(curve):
    """A noun phrase for a curve: "a cubic Bézier curve", "a 3-D quadratic B-spline curve".

    Made from the curve's class name and its ``degree`` and ``dim``, so a curve kind added
    later is named without a change here.
    """
    import re

    name = type(curve).__name__
    words = re.findall(r"BSpline|NURBS|[A-Z][a-z]+|[A-Z]+(?![a-z])", name) or [name]
    words = [_KIND_WORDS.get(w, w if w in _KIND_WORDS.values() else w.lower()) for w in words]
    words = [w[0].upper() + w[1:] if w.lower() in ("hermite", "bézier") else w for w in words]
    if words[-1] not in ("curve", "spline"):
        words.append("curve")
    degree = getattr(curve, "degree", None)
    dim = getattr(curve, "dim", 2)
    lead = (f"{degree_words(degree)} " if isinstance(degree, int) else "")
    lead = ("3-D " if dim == 3 else "") + lead
    phrase = lead + " ".join(words)
    article = "an" if phrase[0].lower() in "aeiou" else "a"
    return f"{article} {phrase}"


def count_words(count, noun):
    """"1 control point", "4 control points"."""
    return f"{count} {noun}" if count == 1 else f"{count} {noun}s"


def install_alt_text(shell=None):
    """Make every matplotlib figure IPython shows carry its description.

    The PNG of a figure gets ``{"alt": description(figure)}`` as its metadata and the
    figure's ``text/plain`` is the description. The inline backend registers its own PNG
    printer when it starts (and again on ``%matplotlib inline``), so the course's printer
    wraps whichever is registered, checked again before every cell.

    Returns True when installed, False outside IPython.
    """
    if shell is None:
        # Only a running IPython has a display to hook; a plain process never imports it.
        ipython = sys.modules.get("IPython")
        shell = ipython.get_ipython() if ipython is not None else None
    if shell is None or not hasattr(shell, "display_formatter"):
        return False
    _wrap_printers(shell)
    from course.frontends import first_time

    if first_time("install_alt_text", shell):
        shell.events.register("pre_run_cell", lambda *_: _wrap_printers(shell))
    return True


def _wrap_printers(shell):
    from matplotlib.figure import Figure

    from course.frontends import wrap_figure_printers

    wrap_figure_printers(shell, _with_alt)
    plain = shell.display_formatter.formatters.get("text/plain")
    if plain is not None:
        plain.for_type(Figure, lambda fig, p, cycle: p.text(description(fig)))


def _with_alt(printer):
    def print_with_alt(figure):
        data = printer(figure)
        if data is None:
            return None
        metadata = {}
        if isinstance(data, tuple):
            data, metadata = data
        return data, dict(metadata or {}, alt=description(figure))

    print_with_alt.course_alt_text = True
    return print_with_alt


def surface_words(surface, control_net=True, shown="drawn as a shaded mesh"):
    """A description of a surface patch: "a bicubic Bézier surface ... 4 × 4 control points".

    Made from the surface's class name, its ``degree`` (a pair, or one number for both
    directions) and its control grid (``control_grid`` or ``control_points`` of shape
    (m+1, n+1, 3)), so a surface kind added later is named without a change here.
    """
    import numpy as np

    grid = getattr(surface, "control_grid", None)
    if grid is None:
        grid = getattr(surface, "control_points", None)
    grid = None if grid is None or np.ndim(grid) != 3 else np.asarray(grid)
    name = curve_words(surface).split(" ", 1)[1].replace(" curve", "").replace("3-D ", "")
    name = " ".join(word for word in name.split() if word not in DEGREE_WORDS.values()
                    and not word.startswith("degree-"))
    if "surface" not in name:
        name += " surface"
    degree = getattr(surface, "degree", None)
    if isinstance(degree, (int, np.integer)):
        degree = (int(degree), int(degree))
    if degree is None and grid is not None:
        degree = (grid.shape[0] - 1, grid.shape[1] - 1)
    if degree is not None and degree[0] == degree[1] and degree[0] in DEGREE_WORDS:
        lead = f"bi{degree_words(degree[0])} "
    elif degree is not None:
        lead = f"degree {degree[0]} × {degree[1]} "
    else:
        lead = ""
    text = f"a {lead}{name} {shown}"
    if control_net and grid is not None:
        rows, cols = grid.shape[:2]
        text += f", with its {rows} × {cols} control points P_i,j joined by the control net"
    return text
