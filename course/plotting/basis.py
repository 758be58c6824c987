"""Blending functions: Bernstein (eq. 7.12), B-spline (eq. 7.17) and Hermite (eq. 7.10)."""

from dataclasses import dataclass

import numpy as np

from course._validation import as_int
from course.plotting._shared import as_samples, check_ax, is_3d, new_axes, tidy_axes
from course.plotting.describe import describe
from course.plotting.styles import (
    _SIZE_BASIS,
    NEUTRALS,
    ROLE_STYLES,
    basis_style,
    line_style,
    style,
)


def _basis_model(curve_or_basis, samples):
    """``(lam, values (m, k), labels, symbol, knots or None, kind, sums_to_one)`` for a basis.

    The protocol: a curve exposes its blending functions by a method ``basis(lam)`` that
    returns their values, shape ``(m, k)``, one column per function, on its
    ``basis_domain``; ``basis_labels(k)`` names them and ``basis_kind`` their family
    (:class:`course.curve.Curve` has the generic b_i). A curve whose basis is built on a
    knot vector also has ``knots``, which are marked. The string ``"hermite"`` stands for
    the four blending functions of one Hermite segment (eq. 7.10).
    """
    from course.curve import Curve
    from course.hermite import HermiteSpline

    obj = curve_or_basis
    if isinstance(obj, str) and obj.lower() == "hermite":
        obj = HermiteSpline  # its blending functions need no spline
    elif not (isinstance(obj, Curve) and callable(getattr(obj, "basis", None))):
        raise TypeError("curve_or_basis must be a curve with blending functions (a Curve with "
                        "a basis(lam) method: BezierCurve, eq. 7.12, or BSplineCurve, eq. 7.17), "
                        f"a HermiteSpline or the string 'hermite' (eq. 7.10); got "
                        f"{type(obj).__name__}")
    lo, hi = (float(v) for v in obj.basis_domain)
    lam = np.linspace(lo, hi, samples)
    values = np.asarray(obj.basis(lam), dtype=float)
    if values.ndim != 2 or values.shape[0] != samples:
        raise ValueError(f"curve_or_basis.basis(lam) must return shape (m, n+1) for m "
                         f"parameters; got {values.shape} for m={samples}")
    symbol, labels = obj.basis_labels(values.shape[1])
    knots = getattr(obj, "knots", None) if isinstance(obj, Curve) else None
    knots = None if knots is None else np.asarray(knots, dtype=float)
    return lam, values, labels, symbol, knots, obj.basis_kind, obj.basis_sums_to_one


@dataclass
class BasisArtists:
    """What :func:`plot_basis` drew.

    Attributes
    ----------
    lines : list of Line2D
        One line per blending function, in order (n+1 of them for n+1 control points).
    knots : Line2D or None
        Ticks at the knot values λ_i (B-splines only); ``knot_values`` holds the values.
    guides : LineCollection or None
        Dotted vertical lines at the distinct knots.
    multiplicity : list of Text
        "×m" labels at repeated knots.
    sum : Line2D or None
        The sum of the functions (partition of unity).
    fill : PolyCollection or None
        The shaded area under the highlighted function.
    lam : numpy.ndarray
        The parameters of the samples.
    kind : str
        The curve kind's ``basis_kind``: ``"bernstein"``, ``"bspline"``, ``"hermite"``,
        ``"rational"`` (NURBS), or ``"basis"`` for the basis of another curve kind.
    ax : Axes
    """

    lines: list
    knots: object
    guides: object
    multiplicity: list
    sum: object
    fill: object
    lam: np.ndarray
    kind: str
    ax: object
    knot_values: np.ndarray = None
    symbol: str = ""
    highlight: int = None
    partition_of_unity: bool = True
    legend: bool = True
    names: list = None
    sum_name: object = None
    sums_to_one: bool = True

    def update(self, curve_or_basis, highlight="keep"):
        """Redraw for a new basis: lines are reused, added or removed as the count changes."""
        if highlight != "keep":
            self.highlight = highlight
        lam, values, labels, symbol, knots, kind, sums = _basis_model(curve_or_basis,
                                                                       len(self.lam))
        self.lam, self.kind, self.symbol, self.sums_to_one = lam, kind, symbol, sums
        ax = self.ax
        for line in self.lines[values.shape[1]:]:
            line.remove()
        self.lines = self.lines[:values.shape[1]]
        for i in range(values.shape[1]):
            if i < len(self.lines):
                self.lines[i].set_data(lam, values[:, i])
                self.lines[i].set_label(labels[i])
            else:
                self.lines.append(_basis_line(ax, lam, values[:, i], i, labels[i]))
        self._redraw_decorations(values, knots)
        ax.set_ylabel(_basis_ylabel(symbol))
        ax.set_xlabel(_basis_xlabel(knots))
        ax.set_xlim(lam[0], lam[-1])
        if self.legend:
            self._name_functions(values, labels)
        describe(ax, basis_words(self, values, knots), key=("basis", id(ax)))
        return self

    def _name_functions(self, values, labels):
        """Write each function's name on it, at its extreme, in its colour (no legend)."""
        for text in self.names or []:
            text.remove()
        muted = ROLE_STYLES["basis_muted"]["color"]
        self.names = [_name_on_curve(self.ax, self.lam, values[:, i], labels[i],
                                     NEUTRALS["mid"] if self.lines[i].get_color() == muted
                                     else self.lines[i].get_color())
                      for i in range(values.shape[1])]

    def _redraw_decorations(self, values, knots):
        ax = self.ax
        for artist in [self.knots, self.guides, self.sum, self.fill] + list(self.multiplicity):
            if artist is not None:
                artist.remove()
        if self.sum_name is not None:
            self.sum_name.remove()
            self.sum_name = None
        self.knots, self.guides, self.multiplicity = _draw_knots(ax, knots, self.lam)
        self.knot_values = knots
        self.sum = None
        if self.partition_of_unity and self.sums_to_one:
            label = rf"$\Sigma_i\, {self.symbol} = 1$"
            total = values.sum(axis=1)
            self.sum = ax.plot(self.lam, total, **line_style("sum", label=label))[0]
            if self.legend:
                middle = len(self.lam) // 2
                self.sum_name = ax.annotate(
                    label, xy=(self.lam[middle], total[middle]), xytext=(0, 3),
                    textcoords="offset points", ha="center", va="bottom", fontsize=11,
                    color=ROLE_STYLES["sum"]["color"], zorder=6)
        self.fill = None
        muted = style("basis_muted")
        for k, line in enumerate(self.lines):  # the functions' own colours, then mute
            color, dash = basis_style(k)
            line.set_color(color)
            line.set_linestyle(dash)
            line.set_linewidth(ROLE_STYLES["basis"]["linewidth"])
            line.set_zorder(ROLE_STYLES["basis"]["zorder"])
        if self.highlight is not None:
            i = as_int(self.highlight, "highlight", minimum=0, maximum=values.shape[1] - 1,
                       rule="the index of a blending function")
            color, _ = basis_style(i)
            self.fill = ax.fill_between(self.lam, 0.0, values[:, i], color=color,
                                        **style("basis_highlight"))
            for k, line in enumerate(self.lines):
                if k == i:
                    line.set_linewidth(3.4)
                    line.set_zorder(ROLE_STYLES["basis"]["zorder"] + 1)
                else:  # grey, not faded: the highlighted one stands alone in colour
                    line.set_color(muted["color"])
                    if k < len(self.names or []):
                        self.names[k].set_color(NEUTRALS["mid"])
                    line.set_linewidth(muted["linewidth"])
                    line.set_zorder(muted["zorder"])


def _basis_ylabel(symbol):
    return rf"${symbol}(\lambda)$"


def _basis_xlabel(knots):
    return r"$\lambda$" if knots is None else r"$\lambda$  (ticks: the knots $\lambda_i$)"


def _name_on_curve(ax, lam, values, label, color):
    """A function's name beside its largest value (below its lowest, if that is larger)."""
    import matplotlib.patheffects as effects

    k = int(np.argmax(np.abs(values)))
    below = values[k] < 0
    x, y = float(lam[k]), float(values[k])
    width = float(lam[-1] - lam[0]) or 1.0
    share = (x - lam[0]) / width
    ha = "left" if share < 0.06 else "right" if share > 0.94 else "center"
    dx = 4 if ha == "left" else -4 if ha == "right" else 0
    return ax.annotate(label, xy=(x, y), xytext=(dx, -5 if below else 5),
                       textcoords="offset points", ha=ha, va="top" if below else "bottom",
                       fontsize=11, color=color, zorder=6,
                       path_effects=[effects.withStroke(linewidth=3, foreground="white")])


def _basis_line(ax, lam, values, i, label):
    color, dash = basis_style(i)
    return ax.plot(lam, values, color=color, linestyle=dash, label=label, **style("basis"))[0]


def _draw_knots(ax, knots, lam):
    """Ticks at the knots on the λ axis, dotted guides and ×m at repeated knots."""
    if knots is None:
        return None, None, []
    from matplotlib.collections import LineCollection

    lo, hi = lam[0], lam[-1]
    inside = knots[(knots >= lo - 1e-12) & (knots <= hi + 1e-12)]
    values, counts = np.unique(inside, return_counts=True)
    transform = ax.get_xaxis_transform()  # x in data, y in axes fraction
    ticks = ax.plot(inside, np.zeros_like(inside), transform=transform,
                    **line_style("knots", label=r"knots $\lambda_i$"))[0]
    guides = LineCollection([[(v, 0.0), (v, 1.0)] for v in values], transform=transform,
                            **style("knot_guides"))
    ax.add_collection(guides, autolim=False)
    texts = [ax.text(v, 1.01, f"×{c}", transform=transform, fontsize=10, ha="center",
                     va="bottom", color="0.3")
             for v, c in zip(values, counts) if c > 1]
    return ticks, guides, texts


def plot_basis(curve_or_basis, ax=None, samples=400, partition_of_unity=True, highlight=None,
               legend=True):
    """Draw the blending functions of a curve: Bernstein, B-spline or Hermite.

    Parameters
    ----------
    curve_or_basis : Curve with a ``basis`` method, HermiteSpline or "hermite"
        A Bézier curve gives its Bernstein polynomials BZ_{i,n} (eq. 7.12); a B-spline its
        functions B_{i,d} (eq. 7.17) over its domain, with the knots marked; a Hermite
        spline (or the string ``"hermite"``) the four blending functions of eq. 7.10 on
        one segment, 0 <= λ <= 1. Any other curve kind that exposes ``basis(lam)`` (one
        column per control point) is drawn too, its functions named b_i, and its
        ``knots``, if it has them, marked.
    ax : matplotlib Axes, optional
        A 2-D axes; a new figure when None.
    samples : int
        Number of λ values.
    partition_of_unity : bool
        Also draw the sum of the functions (1 everywhere for Bernstein and B-spline bases).
    highlight : int, optional
        Index of one function to emphasise and shade (e.g. the one of a dragged point).
    legend : bool
        Name every function on the curve itself, at its largest value, in its colour (and
        the Σ = 1 line on it): no legend box to read across.

    Returns
    -------
    BasisArtists
        ``.lines`` (one per function), ``.knots``, ``.sum``, ...; ``update(new_curve)``.

    Raises
    ------
    TypeError
        If ``curve_or_basis`` has no basis, or ``ax`` is not an Axes.
    ValueError
        If ``ax`` is a 3-D axes, ``samples < 2`` or ``highlight`` is out of range.

    Notes
    -----
    The curve is the weighted sum of these functions, ``P(λ) = Σ P_i B_i(λ)``, so the
    value of function i at λ is how strongly P_i pulls the curve there (7.2.1). For
    Bernstein and B-spline bases the functions are non-negative and sum to 1, which is why
    the curve lies in the convex hull of its control points (7.4.2 d).
    """
    samples = as_samples(samples)
    lam, values, labels, symbol, knots, kind, sums = _basis_model(curve_or_basis, samples)
    if highlight is not None:
        as_int(highlight, "highlight", minimum=0, maximum=values.shape[1] - 1,
               rule="the index of a blending function")
    if ax is None:
        ax = new_axes(2, _SIZE_BASIS)
    check_ax(ax)
    if is_3d(ax):
        raise ValueError("ax must be a 2-D axes for blending functions; got a 3-D axes")
    tidy_axes(ax)
    lines = [_basis_line(ax, lam, values[:, i], i, labels[i]) for i in range(values.shape[1])]
    artists = BasisArtists(lines=lines, knots=None, guides=None, multiplicity=[], sum=None,
                           fill=None, lam=lam, kind=kind, ax=ax, symbol=symbol, highlight=highlight,
                           partition_of_unity=partition_of_unity, legend=legend,
                           sums_to_one=sums)
    artists._redraw_decorations(values, knots)
    ax.set_xlim(lam[0], lam[-1])
    top = max(1.0, float(values.max())) + 0.16  # room for the names above the peaks
    ax.set_ylim(min(-0.04, float(values.min()) - 0.12), top)
    ax.set_xlabel(_basis_xlabel(knots))
    ax.set_ylabel(_basis_ylabel(symbol))
    if legend:
        artists._name_functions(values, labels)
    describe(ax, basis_words(artists, values, knots), key=("basis", id(ax)))
    return artists


#: How each family of blending functions is named in a figure's description.
BASIS_NAMES = {"bernstein": "Bernstein polynomials", "bspline": "B-spline blending functions",
               "hermite": "Hermite blending functions", "rational": "rational blending functions"}


def basis_words(artists, values, knots):
    """The description of a plot of blending functions: which, how many, over what."""
    count = values.shape[1]
    name = BASIS_NAMES.get(artists.kind, "blending functions")
    lam = artists.lam
    text = (f"{count} {name} {artists.symbol.replace('$', '')} plotted against λ from "
            f"{lam[0]:.3g} to {lam[-1]:.3g}, each in its own colour and named on its curve")
    if knots is not None:
        text += f"; ticks mark the {len(knots)} knots"
    if artists.highlight is not None:
        text += f"; function {artists.highlight} is highlighted and the others are grey"
    if artists.sum is not None:
        text += ("; a dashed line shows their sum, 1 everywhere" if artists.sums_to_one
                 else "; a dashed line shows their sum")
    return text
