"""The visual language: one colour and line style per role (Okabe-Ito palette).

:data:`ROLE_STYLES` holds the keyword arguments of every role; :func:`style` returns a copy
with overrides, so that widgets and notebooks draw extra artists in the same language.
"""

#: The Okabe-Ito palette (Okabe & Ito, *Color Universal Design*, 2002): eight colours that
#: stay distinct for deuteranopes, protanopes and tritanopes.
OKABE_ITO = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky_blue": "#56B4E9",
    "bluish_green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "reddish_purple": "#CC79A7",
}

_C = OKABE_ITO
_GREY = "#6F6F6F"

#: Colours of the blending functions B_0, B_1, ... in order (yellow last: it is faint as a
#: thin line on white). Beyond eight functions the colours repeat with a dashed style.
BASIS_COLORS = (
    _C["blue"], _C["orange"], _C["bluish_green"], _C["vermillion"],
    _C["reddish_purple"], _C["sky_blue"], _C["black"], "#B8A800",
)

#: Line styles used for blending functions 0-7, 8-15, 16-23, ...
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
    "highlight": dict(color=_C["orange"], linewidth=9.0, linestyle="-", alpha=0.45,
                      solid_capstyle="round", zorder=2.5),
    "hull": dict(facecolor=_C["sky_blue"], edgecolor=_C["sky_blue"], alpha=0.22,
                 linewidth=1.5, zorder=1),
    "tangent": dict(color=_C["reddish_purple"], zorder=4.5),
    "knots": dict(color="black", marker="|", markersize=14, markeredgewidth=2.0,
                  linestyle="none", zorder=5, clip_on=False),
    "knot_guides": dict(color="0.6", linewidth=0.8, linestyle=":", zorder=0),
    "sum": dict(color="black", linewidth=1.6, linestyle="-.", zorder=4),
    "basis": dict(linewidth=2.2, zorder=3),
    "basis_highlight": dict(alpha=0.18, zorder=1),
    "surface": dict(cmap="viridis", alpha=0.92, linewidth=0.15, edgecolor="#FFFFFF33",
                    antialiased=True, shade=True, zorder=1),
    "control_net": dict(color=_GREY, linewidth=1.1, linestyle=(0, (5, 3))),
    "fractal_line": dict(color=_C["blue"], linewidth=1.0, solid_joinstyle="round"),
    "fractal_fill": dict(facecolor=_C["sky_blue"], alpha=0.25, edgecolor="none"),
    "fractal_points": dict(color=_C["bluish_green"], marker="o", linestyle="none",
                           markeredgewidth=0.0),
    "fractal_patches": dict(facecolor=_C["blue"], edgecolor="none"),
    "fractal_circles": dict(facecolor="none", edgecolor=_C["blue"], linewidth=0.9),
    "branches": dict(cmap="cividis_r", capstyle="round"),
    "terrain": dict(cmap="gist_earth", linewidth=0, antialiased=False, shade=True),
    "profile": dict(color="#3B3B3B", linewidth=1.4),
    "profile_fill": dict(facecolor=_C["bluish_green"], alpha=0.35, edgecolor="none"),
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


def _line_style(role, **overrides):
    """The role's style without the keys that ``Axes.plot`` does not take."""
    kwargs = style(role, **overrides)
    for key in ("cmap", "interior", "shade", "antialiased"):
        kwargs.pop(key, None)
    return kwargs


def basis_style(i):
    """Return ``(color, linestyle)`` of blending function number ``i``."""
    colors = len(BASIS_COLORS)
    return BASIS_COLORS[i % colors], _BASIS_DASHES[(i // colors) % len(_BASIS_DASHES)]
