"""The sentence under a browser explorer: what it draws, then where everything is now.

:func:`describe` is :meth:`~course.widgets.browser.explorers.CurveExplorer.describe`, and
``describe(entry)`` in ``explorer.js`` builds the same sentence in the page (tests hold the
two equal). It opens with a sentence naming what is drawn, from the explorer's ``subject``
(its title without the section number when it has none) and what it draws besides the
curve (a curvature comb, de Casteljau's construction or the Frenet frame, at their λ), so
that a screen reader hears what the figure is before the coordinates of its points.
"""

import re

import numpy as np

__all__ = ["bezier_subject", "describe", "opening", "subject"]

#: The names of the low degrees n of a Bézier curve (eq. 7.11).
DEGREE_NAMES = {1: "linear", 2: "quadratic", 3: "cubic", 4: "quartic", 5: "quintic"}


def bezier_subject(degree):
    """What a Bézier explorer draws: "A cubic Bézier curve with 4 control points"."""
    name = DEGREE_NAMES.get(degree, f"degree-{degree}")
    return f"A {name} Bézier curve with {degree + 1} control points"


def _fmt(value):
    """Two decimals, with no "-0.00" (the browser writes the same)."""
    value = float(value)
    return f"{0.0 if abs(value) < 0.005 else value:.2f}"


def subject(explorer):
    """The explorer's ``subject``, or its title without a leading section number."""
    return explorer.subject or re.sub(r"^[\d.]+\s+", "", explorer.title)


def opening(explorer):
    """The first sentence of the caption: what is drawn, and at which λ.

    For example "A cubic Bézier curve with 4 control points; de Casteljau's construction
    at λ = 0.50."
    """
    text = subject(explorer)
    if explorer.comb:
        text += ", with a curvature comb"
    if explorer.lam_values:
        lam = explorer.lam_values[explorer.lam_index]
        text += f"; de Casteljau's construction at λ = {lam:.2f}"
    if explorer.frame:
        text += (f"; its unit tangent, unit normal and osculating circle at "
                 f"λ = {explorer.lam[explorer.frame_index]:.2f}")
    return text + "."


def describe(explorer):
    """What ``explorer`` shows now, in words: the sentence the browser's caption shows.

    What is drawn (:func:`opening`), the setting (when a slider offers several), every
    point's name and coordinates, the end point of de Casteljau's construction, the
    derived points, the frame's point and curvature κ = (x′y″ - y′x″) / |C′|³.
    """
    parts = [opening(explorer)]
    if len(explorer.setting_names) > 1:
        label = explorer.setting_label
        parts.append(f"{label[:1].upper()}{label[1:]}: {explorer.setting}.")
    parts.append(", ".join(f"{name} at ({_fmt(x)}, {_fmt(y)})" for name, (x, y)
                           in zip(explorer.labels, explorer.points, strict=True)) + ".")
    points = np.array(explorer.points)
    if explorer.lam_values:
        entry = explorer.settings[explorer.setting]
        last = np.array(entry["levels"][explorer.lam_index][-1]) @ points
        parts.append(f"At λ = {explorer.lam_values[explorer.lam_index]:.2f} the construction "
                     f"ends at ({_fmt(last[0, 0])}, {_fmt(last[0, 1])}).")
    derived = explorer.derived_points()
    if derived is not None:
        parts.append(f"{explorer.derived_label}: " + ", ".join(
            f"Q{j} at ({_fmt(x)}, {_fmt(y)})" for j, (x, y) in enumerate(derived)) + ".")
    if explorer.frame:
        j = explorer.frame_index
        c, d1, d2 = (explorer.matrix(nu)[j] @ points for nu in (0, 1, 2))
        speed = float(np.hypot(*d1))
        if speed > 0:
            kappa = float(d1[0] * d2[1] - d1[1] * d2[0]) / speed ** 3
            parts.append(f"At λ = {explorer.lam[j]:.2f} the curve is at ({_fmt(c[0])}, "
                         f"{_fmt(c[1])}) with curvature {_fmt(kappa)}.")
    return " ".join(parts)
