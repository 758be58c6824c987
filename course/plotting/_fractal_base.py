"""What every fractal figure returns (:class:`FractalArtists`) and the helpers they share."""

from dataclasses import dataclass, field

from course.plotting.axes import axes_for, rescale_axes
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
        return self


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
