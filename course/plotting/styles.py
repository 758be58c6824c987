"""The visual language: one colour and line style per role (Okabe-Ito palette).

:data:`ROLE_STYLES` holds the keyword arguments of every role; :func:`style` returns a copy
with overrides, so that widgets and notebooks draw extra artists in the same language.
"""

import json
import pathlib

#: The course's colours, one file shared with the browser-drawn explorers
#: (:mod:`course.widgets.browser`), so that SVG and matplotlib speak the same language.
THEME_FILE = pathlib.Path(__file__).resolve().parent.parent / "data" / "theme.json"
THEME = json.loads(THEME_FILE.read_text(encoding="utf-8"))

#: The Okabe-Ito palette (Okabe & Ito, *Color Universal Design*, 2002): eight colours that
#: stay distinct for deuteranopes, protanopes and tritanopes.
OKABE_ITO = dict(THEME["okabe_ito"])

_C = OKABE_ITO
_GREY = THEME["grey"]


def tint(color, share):
    """``color`` (a ``#RRGGBB`` string) mixed with white: ``share`` of it, ``1 - share`` white.

    A solid tint instead of alpha: it looks the same on white, but what lies beneath
    keeps its own colour, and overlaps do not darken.
    """
    rgb = [int(color[k:k + 2], 16) for k in (1, 3, 5)]
    mixed = [round(255 - share * (255 - value)) for value in rgb]
    return "#{:02X}{:02X}{:02X}".format(*mixed)


#: Neutral greys: for what is not the subject (a λ cursor, knots, the Σ = 1 line, curves
#: that are not highlighted). Black is kept for outlines only.
NEUTRALS = dict(THEME["neutrals"])

#: Colours of the blending functions B_0, B_1, ... in order: the seven Okabe-Ito hues (no
#: black, which is kept for outlines; their yellow darkened, as a thin yellow line on
#: white is faint). Beyond seven functions the colours repeat with a dashed style.
BASIS_COLORS = tuple(THEME["basis_colors"])

#: One hue per level of de Casteljau's construction (level 1, 2, ...); the last level, the
#: segment tangent to the curve at P(λ), is drawn in the ``tangent`` role instead. Levels
#: 4 and 5 are a dark purple and a dark brown (course/data/theme.json): an olive and the
#: curve's blue there matched level 3's orange under protanopia, and the curve
#: (tests/test_colour_vision.py).
LEVEL_COLORS = tuple(THEME["level_colors"])

#: The course's type and resolution: sizes a projector can show (13 pt base, 11 pt
#: legends), 200 dpi saved figures. Applied by :func:`use_course_style`.
COURSE_RC = {
    "font.size": 13.0,
    "axes.titlesize": 13.0,
    "axes.labelsize": 13.0,
    "xtick.labelsize": 11.5,
    "ytick.labelsize": 11.5,
    "legend.fontsize": 11.0,
    "legend.title_fontsize": 11.0,
    "figure.titlesize": 14.0,
    "figure.titleweight": "bold",
    "savefig.dpi": 200,
    "savefig.bbox": "tight",
    "savefig.facecolor": "white",
    "mathtext.fontset": "dejavusans",
}

#: Colour maps of the course (beyond matplotlib's own), as colour stops, dark to light.
#: ``course_earth``: lowland green through sand to snow, its lightness L* rising evenly
#: from 28 to 94 (perceptually uniform; no blue, so low ground is not read as sea).
#: ``course_bark``: a dark ramp for trees, trunk brown to twig green, every colour at least
#: 5:1 against white so that the thinnest twigs stay visible.
COURSE_COLORMAPS = {
    "course_earth": ("#2D4929", "#405D31", "#54723A", "#758445", "#9E9552", "#C0A76A",
                     "#DDBA8B", "#EED2B5", "#F3EDE6"),
    "course_bark": ("#3B2416", "#4A3A1C", "#3E5223", "#2B6233", "#1F6B45"),
}

#: Line styles used for blending functions 0-6, 7-13, 14-20, ...
_BASIS_DASHES = ("-", "--", "-.", ":")

#: One fixed style per role (keyword arguments for matplotlib). Use :func:`style` to get a
#: copy with overrides rather than editing these in place.
ROLE_STYLES = {
    "curve": dict(color=_C["blue"], linewidth=2.6, linestyle="-", solid_capstyle="round",
                  zorder=3),
    "control_points": dict(color=_C["vermillion"], marker="o", markersize=8, linestyle="none",
                           markeredgecolor="white", markeredgewidth=1.3, zorder=5),
    "control_graph": dict(color=_GREY, linewidth=1.3, linestyle=(0, (5, 3)), zorder=2),
    "construction": dict(color=_C["bluish_green"], linewidth=1.4, linestyle="-", marker="o",
                         markersize=5, markeredgecolor="white", markeredgewidth=0.8,
                         zorder=4),
    "point": dict(color=_C["yellow"], marker="o", markersize=12, linestyle="none",
                  markeredgecolor="black", markeredgewidth=1.6, zorder=6),
    "selection": dict(color="none", marker="o", markersize=18, linestyle="none",
                      markerfacecolor="none", markeredgecolor=NEUTRALS["dark"],
                      markeredgewidth=2.0, zorder=7),
    # Solid tints (orange and sky blue mixed with white), not alpha: what lies beneath keeps
    # its own colour, and the colour stays one of the palette's.
    "highlight": dict(color=tint(_C["orange"], 0.45), linewidth=9.0, linestyle="-",
                      solid_capstyle="round",
                      zorder=2.5),
    "hull": dict(facecolor=tint(_C["sky_blue"], 0.16), edgecolor=tint(_C["sky_blue"], 0.55),
                 linewidth=1.5, zorder=1),
    # In 3-D the hull's faces lie in front of what they enclose: a glass, see-through.
    "hull_3d": dict(facecolor=_C["sky_blue"], edgecolor=tint(_C["sky_blue"], 0.7), alpha=0.16,
                    linewidth=1.0, zorder=1),
    "tangent": dict(color=_C["reddish_purple"], zorder=4.5),
    "tangent_segment": dict(color=_C["reddish_purple"], linewidth=3.2, linestyle="-",
                            marker="o", markersize=6, markeredgecolor="white",
                            markeredgewidth=0.9, solid_capstyle="round", zorder=4.6),
    "faded_curve": dict(color=tint(_C["blue"], 0.3), linewidth=2.2, linestyle="-",
                        solid_capstyle="round",
                        zorder=2.8),
    "cursor": dict(color=NEUTRALS["cursor"], linewidth=1.5, linestyle=(0, (4, 2)), zorder=2),
    "knots": dict(color=NEUTRALS["dark"], marker="|", markersize=13, markeredgewidth=1.8,
                  linestyle="none", zorder=5, clip_on=False),
    "knot_guides": dict(color=NEUTRALS["light"], linewidth=0.8, linestyle=":", zorder=0),
    "sum": dict(color=NEUTRALS["mid"], linewidth=1.4, linestyle=(0, (7, 3)), zorder=4),
    "basis": dict(linewidth=2.2, zorder=3),
    "basis_muted": dict(color=NEUTRALS["light"], linewidth=1.6, zorder=2),
    "basis_highlight": dict(alpha=0.18, zorder=1),
    "drop_lines": dict(color=NEUTRALS["light"], linewidth=0.9, linestyle=(0, (2, 2)),
                       zorder=1),
    "shadow": dict(color="#D6D6D6", linewidth=2.4, linestyle="-",
                   solid_capstyle="round", zorder=0.5),
    "surface": dict(cmap="viridis", alpha=0.92, linewidth=0.15, edgecolor="#FFFFFF33",
                    antialiased=True, shade=True, zorder=1),
    "control_net": dict(color=_GREY, linewidth=1.1, linestyle=(0, (5, 3))),
    "fractal_line": dict(color=_C["blue"], linewidth=1.0, solid_joinstyle="round"),
    "fractal_fill": dict(facecolor=tint(_C["sky_blue"], 0.25), edgecolor="none"),
    "fractal_points": dict(color=_C["bluish_green"], marker="o", linestyle="none",
                           markeredgewidth=0.0),
    "fractal_patches": dict(facecolor=_C["blue"], edgecolor="none"),
    "fractal_circles": dict(facecolor="none", edgecolor=_C["blue"], linewidth=0.9),
    "branches": dict(cmap="course_bark", capstyle="round"),
    "terrain": dict(cmap="course_earth", linewidth=0, antialiased=False, shade=True),
    "profile": dict(color="#3B3B3B", linewidth=1.4),
    "profile_fill": dict(facecolor=tint(_C["bluish_green"], 0.35), edgecolor="none"),
    "escape": dict(cmap="magma", interior="#000000"),
    "fit": dict(color=_C["vermillion"], linewidth=2.0),
}

#: Default figure sizes (inches) for figures the functions create themselves.
_SIZE_2D = (6.4, 4.8)
_SIZE_3D = (6.4, 5.6)
_SIZE_BASIS = (7.2, 3.8)


def style(role, **overrides):
    """Return a copy of the matplotlib keyword arguments for ``role``, with overrides.

    Parameters
    ----------
    role : str
        A key of :data:`ROLE_STYLES`, e.g. ``"curve"`` or ``"control_points"``.
    **overrides
        Keyword arguments that replace the role's defaults.

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        If ``role`` is not a known role.
    """
    if role not in ROLE_STYLES:
        raise ValueError(f"role must be one of {sorted(ROLE_STYLES)}; got {role!r}")
    kwargs = dict(ROLE_STYLES[role])
    kwargs.update(overrides)
    return kwargs


def use_course_style():
    """Apply :data:`COURSE_RC` to matplotlib, and retina output to IPython's inline backend.

    Called by every function that makes a figure or draws, so that a figure looks the same in
    a lesson, an explorer and the gallery; a notebook may call it once at the top. The sizes
    apply to text created afterwards.
    """
    import matplotlib

    matplotlib.rcParams.update(COURSE_RC)
    _retina_inline()


def _retina_inline():
    """Inline figures at twice the pixels, shown at their size (sharp on high-dpi screens)."""
    import sys

    if "IPython" not in sys.modules:
        return
    from IPython import get_ipython

    from course.frontends import retina_inline
    from course.plotting.describe import install_alt_text

    # The retina printer replaces the one that adds each figure's description.
    retina_inline(get_ipython(), after=install_alt_text)


def colormap(name):
    """The matplotlib colour map ``name``: one of :data:`COURSE_COLORMAPS` or matplotlib's."""
    import matplotlib
    from matplotlib.colors import Colormap, LinearSegmentedColormap

    if isinstance(name, Colormap):
        return name
    if name in COURSE_COLORMAPS:
        return LinearSegmentedColormap.from_list(name, COURSE_COLORMAPS[name], N=256)
    return matplotlib.colormaps[name]


def line_style(role, **overrides):
    """The role's style without the keys that ``Axes.plot`` does not take."""
    kwargs = style(role, **overrides)
    for key in ("cmap", "interior", "shade", "antialiased"):
        kwargs.pop(key, None)
    return kwargs


def basis_style(i):
    """Return ``(color, linestyle)`` of blending function number ``i``."""
    colors = len(BASIS_COLORS)
    return BASIS_COLORS[i % colors], _BASIS_DASHES[(i // colors) % len(_BASIS_DASHES)]
