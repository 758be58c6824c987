"""What every fractal figure returns (:class:`FractalArtists`) and the helpers they share."""

from dataclasses import dataclass, field

import numpy as np

from course.plotting._shared import axes_for, rescale_axes
from course.plotting.describe import count_words, describe
from course.plotting.styles import style

#: How ``FractalArtists.update`` redraws each kind; every drawing module adds its own kinds.
_UPDATERS = {}


@dataclass
class FractalArtists:
    """What a ``plot_fractal_*`` function drew.

    Attributes
    ----------
    artist : matplotlib Artist
        The main artist (Line2D, LineCollection, PolyCollection, AxesImage ...).
    kind : str
        ``"points"``, ``"polyline"``, ``"segments"``, ``"triangles"``, ``"intervals"``,
        ``"circles"``, ``"profile"``, ``"terrain"`` or ``"escape"``.
    ax : Axes
    fill : Artist or None
        A filled region drawn with the main artist (profile, closed polyline), or the hill
        shading laid over a terrain image.
    options : dict
        The drawing options, reused by ``update``.
    """

    artist: object
    kind: str
    ax: object
    fill: object = None
    options: dict = field(default_factory=dict)

    def update(self, data, **options):
        """Show new fractal ``data`` of the same kind (e.g. another depth), reusing artists."""
        merged = dict(self.options)
        merged.update(options)
        updater = _UPDATERS[self.kind]
        updater(self, data, merged)
        self.options = merged
        return self.described(data)

    def described(self, data):
        """Record what the figure now shows (:func:`fractal_words`); return self."""
        describe(self.ax, fractal_words(self.kind, data, self.options, self.fill is not None),
                 key=("fractal", id(self.ax)))
        return self


def _count(data):
    try:
        return len(data)
    except TypeError:
        return 0


def fractal_words(kind, data, options=None, filled=False):
    """The description of a fractal figure of ``kind`` showing ``data``."""
    options = options or {}
    shape = np.shape(data) if kind in ("escape", "terrain") else ()
    if kind == "intervals":  # levels of different lengths: not an array
        count = sum(_count(level) for level in data)
        return (f"a Cantor-like set drawn as {count} intervals, one row per depth, "
                f"{_count(data)} depths from the top down")
    size = _count(data)
    words = {
        "points": f"a fractal point set of {count_words(size, 'point')}",
        "polyline": f"a fractal polyline of {size} vertices"
                    + (", closed and shaded inside" if filled else ""),
        "segments": f"a branching fractal of {size} line segments, the longer ones thicker "
                    "and darker",
        "triangles": f"a self-similar figure of {size} filled triangles",
        "circles": f"a packing of {size} circles drawn as outlines",
        "profile": f"a mountain profile through {size} heights, the ground below it shaded",
    }
    if kind in words:
        return words[kind]
    if kind == "terrain":
        rows, cols = (tuple(shape) + (0, 0))[:2]
        return (f"a fractal terrain of {rows} × {cols} heights, coloured from low (green) to "
                "high (brown and white) and lit from the upper left")
    if kind == "escape":
        rows, cols = (tuple(shape) + (0, 0))[:2]
        x0, x1 = options.get("xlim", (None, None))
        y0, y1 = options.get("ylim", (None, None))
        window = (f" for Re c from {x0:.4g} to {x1:.4g} and Im c from {y0:.4g} to {y1:.4g}"
                  if x0 is not None else "")
        return (f"an escape-time image of {cols} × {rows} pixels{window}: the colour of each "
                "point c is how many iterations it takes to escape; points of the set are "
                "the darkest")
    return f"a fractal figure ({kind})"


def _fractal_axes(ax, dim=2, size=None):
    ax = axes_for(ax, dim, size)
    return ax


def _finish_fractal_geometry(ax):
    ax.set_aspect("equal", adjustable="datalim")
    rescale_axes(ax)

def _add_fill(ax, vertices, role):
    """A filled region as a PolyCollection (a Polygon patch with thousands of vertices makes
    matplotlib's limit updates slow); the outline drawn with it sets the limits."""
    from matplotlib.collections import PolyCollection

    fill = PolyCollection([vertices], **style(role))
    ax.add_collection(fill, autolim=False)
    return fill
