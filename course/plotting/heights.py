"""Fractal height fields: mountain profiles (1-D) and terrains (2-D), statistically self-affine."""

import numpy as np

from course._validation import as_float_array, check_finite
from course.plotting._fractal_base import _UPDATERS, FractalArtists, _add_fill, _fractal_axes
from course.plotting._shared import axes_for, is_3d, rescale_axes
from course.plotting.styles import colormap, line_style, style


def _as_heights(heights):
    array = check_finite(as_float_array(heights, "heights"), "heights")
    if array.ndim not in (1, 2) or array.size < 2:
        raise ValueError(f"heights must be a 1-D profile (at least 2 values) or a 2-D grid; "
                         f"got shape {array.shape}")
    return array


def _profile_base(heights, base=None):
    if base is not None:
        return float(base)
    return float(heights.min() - 0.1 * (np.ptp(heights) or 1.0))


def _profile_fill_verts(x, y, base):
    return np.vstack([np.column_stack([x, y]), [[x[-1], base], [x[0], base]]])


def plot_height_field(heights, ax=None, extent=None, view=None, base=None):
    """Draw a fractal height field: a mountain profile (1-D) or a terrain (2-D).

    Parameters
    ----------
    heights : array_like, shape (N,) or (N, M)
        Midpoint-displacement or fBm heights (1-D), or a diamond-square grid (2-D).
    ax : matplotlib Axes, optional
        A 2-D axes for a profile or a terrain image; a 3-D axes for a terrain surface.
        When None: a profile, or a 3-D terrain surface.
    extent : (x0, x1) or (x0, x1, y0, y1), optional
        The coordinates of the samples' ends (default 0 .. 1).
    view : {"surface", "image"}, optional
        For 2-D heights: a shaded 3-D surface or a top-down image (default: surface on a
        3-D or new axes, image on a 2-D axes).
    base : float, optional
        For a profile: the height the ground is filled down to (default a tenth of the
        range below the lowest point). Give the same base to panels that share a y scale.

    Returns
    -------
    FractalArtists
        kind ``"profile"`` (``.artist`` the line, ``.fill`` the ground) or ``"terrain"``
        (``.artist`` a Poly3DCollection or AxesImage); ``update(heights)``.

    Notes
    -----
    Statistically self-similar (profile) and statistically self-affine (terrain) fractals
    of 7.6.1: zoom into a piece and it looks, in distribution, like the whole.
    """
    heights = _as_heights(heights)
    if heights.ndim == 1:
        ax = _fractal_axes(ax)
        x0, x1 = (0.0, 1.0) if extent is None else (float(extent[0]), float(extent[1]))
        x = np.linspace(x0, x1, len(heights))
        floor = _profile_base(heights, base)
        ground = _add_fill(ax, _profile_fill_verts(x, heights, floor), "profile_fill")
        line = ax.plot(x, heights, **line_style("profile"))[0]
        ax.set_xlabel("$x$")
        ax.set_ylabel("height")
        rescale_axes(ax)
        ax.set_ylim(floor, None)
        ax.set_xlim(x0, x1)
        return FractalArtists(artist=line, kind="profile", ax=ax, fill=ground,
                              options=dict(extent=(x0, x1), base=base)).described(heights)
    x0, x1, y0, y1 = (0.0, 1.0, 0.0, 1.0) if extent is None else map(float, extent)
    if view is None:
        view = "surface" if ax is None or is_3d(ax) else "image"
    if view not in ("surface", "image"):
        raise ValueError(f"view must be 'surface' or 'image'; got {view!r}")
    options = dict(extent=(x0, x1, y0, y1), view=view)
    if view == "image":
        ax = _fractal_axes(ax)
        kwargs = style("terrain")
        image = ax.imshow(heights, origin="lower", extent=(x0, x1, y0, y1),
                          cmap=colormap(kwargs["cmap"]), interpolation="bilinear")
        relief = ax.imshow(_shaded(heights, options["extent"]), origin="lower",
                           extent=(x0, x1, y0, y1), interpolation="bilinear")
        ax.figure.colorbar(image, ax=ax, shrink=0.8, label="height")
        ax.grid(False)
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")
        return FractalArtists(artist=image, kind="terrain", ax=ax, fill=relief,
                              options=options).described(heights)
    ax = axes_for(ax, 3)
    surface = _terrain_surface(ax, heights, options["extent"])
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    ax.set_zlabel("height")
    # The height axis is short on screen: four ticks at most, or the labels run together.
    from matplotlib.ticker import MaxNLocator

    ax.zaxis.set_major_locator(MaxNLocator(4, steps=[1, 2, 5, 10]))
    return FractalArtists(artist=surface, kind="terrain", ax=ax, options=options).described(heights)


def _light():
    from matplotlib.colors import LightSource

    return LightSource(azdeg=315, altdeg=40)  # from the upper left, as maps are lit


def _spacing(heights, extent):
    x0, x1, y0, y1 = extent
    rows, cols = heights.shape
    return (x1 - x0) / max(cols - 1, 1), (y1 - y0) / max(rows - 1, 1)


def _shaded(heights, extent):
    """The terrain's colours, hill-shaded by a light from the north-west: RGB, shape
    ``heights.shape + (3,)``. Drawn over the image of the heights (which keeps the data and
    feeds the colour bar)."""
    dx, dy = _spacing(heights, extent)
    return _light().shade(heights, cmap=colormap(style("terrain")["cmap"]), blend_mode="soft",
                          vert_exag=_EXAGGERATION, dx=dx, dy=dy)[..., :3]


#: Vertical exaggeration of the hill shading: slopes read clearly without turning black.
_EXAGGERATION = 0.35


def _terrain_surface(ax, heights, extent):
    x0, x1, y0, y1 = extent
    rows, cols = heights.shape
    X, Y = np.meshgrid(np.linspace(x0, x1, cols), np.linspace(y0, y1, rows))
    kwargs = style("terrain")
    cmap = kwargs.pop("cmap")
    kwargs.pop("shade")
    dx, dy = _spacing(heights, extent)
    colors = _light().shade(heights, cmap=colormap(cmap), blend_mode="soft",
                            vert_exag=_EXAGGERATION, dx=dx, dy=dy)
    stride = max(1, -(-max(rows, cols) // 80))  # at most ~80 quads a side: quick to draw
    return ax.plot_surface(X, Y, heights, facecolors=colors, rstride=stride, cstride=stride,
                           shade=False, **kwargs)


def _update_heights(artists, data, options):
    heights = _as_heights(data)
    ax = artists.ax
    if artists.kind == "profile":
        if heights.ndim != 1:
            raise ValueError(f"heights must be a 1-D profile to update this figure; got shape "
                             f"{heights.shape}")
        x = np.linspace(*options["extent"], len(heights))
        base = _profile_base(heights, options.get("base"))
        artists.artist.set_data(x, heights)
        artists.fill.set_verts([_profile_fill_verts(x, heights, base)])
        # The lower limit pinned last time switched y autoscaling off; without this the top
        # of the axes would stay where the first profile put it.
        ax.set_autoscaley_on(True)
        rescale_axes(ax)
        ax.set_ylim(base, None)
        return
    if heights.ndim != 2:
        raise ValueError(f"heights must be a 2-D grid to update this figure; got shape "
                         f"{heights.shape}")
    if options["view"] == "image":
        artists.artist.set_data(heights)
        artists.artist.set_clim(heights.min(), heights.max())
        if artists.fill is not None:
            artists.fill.set_data(_shaded(heights, options["extent"]))
    else:
        artists.artist.remove()
        artists.artist = _terrain_surface(ax, heights, options["extent"])


_UPDATERS.update({"profile": _update_heights, "terrain": _update_heights})
