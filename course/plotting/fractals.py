"""Fractal figures of 7.6: each function draws one explicit kind of data.

Points (chaos game, fern), polylines (Koch), segments (trees), triangles (Sierpinski),
intervals (Cantor), circles (Apollonian gasket), escape-time images (Mandelbrot, Julia) and
the log-log plot of a box-counting estimate. Height fields are in
:mod:`course.plotting.heights`.
"""

import numpy as np

from course._validation import as_float_array, as_int, as_points, check_finite
from course.plotting._fractal_base import (
    _UPDATERS,
    FractalArtists,
    _add_fill,
    _finish_fractal_geometry,
    _fractal_axes,
)
from course.plotting._shared import add_legend, rescale_axes
from course.plotting.describe import describe
from course.plotting.heights import plot_height_field
from course.plotting.styles import ROLE_STYLES, colormap, line_style, style


def plot_fractal_points(points, ax=None, size=None, color=None):
    """Draw a fractal point set, e.g. the chaos game or the Barnsley fern (self-affine, 7.6.1).

    Parameters
    ----------
    points : array_like, shape (N, 2)
    ax : matplotlib Axes, optional
    size : float, optional
        Marker size in points (default shrinks with N).
    color : color, optional
        Default: the ``fractal_points`` role's bluish green.

    Returns
    -------
    FractalArtists
        ``.artist`` is a Line2D of markers (rasterized for large N); ``update(points)``.
    """
    points = as_points(points, "points", dims=(2,))
    ax = _fractal_axes(ax)
    size = float(size) if size is not None else float(np.clip(60.0 / np.sqrt(len(points)), 0.3, 4))
    kwargs = line_style("fractal_points", markersize=size)
    if color is not None:
        kwargs["color"] = color
    line = ax.plot(points[:, 0], points[:, 1], rasterized=len(points) > 5000, **kwargs)[0]
    _finish_fractal_geometry(ax)
    return FractalArtists(artist=line, kind="points", ax=ax).described(points)


def _update_points(artists, data, options):
    points = as_points(data, "points", dims=(2,))
    artists.artist.set_data(points[:, 0], points[:, 1])
    rescale_axes(artists.ax)


def plot_fractal_polyline(points, ax=None, closed=False, fill=None, **line_kwargs):
    """Draw a fractal polyline, e.g. the Koch curve or snowflake (self-similar, 7.6.1).

    Parameters
    ----------
    points : array_like, shape (N, 2)
        The vertices in order.
    ax : matplotlib Axes, optional
    closed : bool
        Join the last vertex to the first (not needed when the last row repeats the first,
        as :func:`course.fractals.koch_snowflake` returns it).
    fill : bool, optional
        Shade the inside (default: when the polyline is closed).
    **line_kwargs
        Overrides of the ``fractal_line`` role's style.

    Returns
    -------
    FractalArtists
        ``.artist`` (Line2D), ``.fill`` (PolyCollection or None); ``update(points)``.
    """
    points = as_points(points, "points", dims=(2,), min_points=2)
    ax = _fractal_axes(ax)
    drawn = np.vstack([points, points[:1]]) if closed else points
    kwargs = line_style("fractal_line")
    kwargs.update(line_kwargs)
    line = ax.plot(drawn[:, 0], drawn[:, 1], **kwargs)[0]
    patch = None
    closed_shape = closed or np.array_equal(points[0], points[-1])
    if closed_shape if fill is None else fill:
        patch = _add_fill(ax, points, "fractal_fill")
    _finish_fractal_geometry(ax)
    return FractalArtists(artist=line, kind="polyline", ax=ax, fill=patch,
                          options=dict(closed=closed)).described(points)



def _update_polyline(artists, data, options):
    points = as_points(data, "points", dims=(2,), min_points=2)
    drawn = np.vstack([points, points[:1]]) if options.get("closed") else points
    artists.artist.set_data(drawn[:, 0], drawn[:, 1])
    if artists.fill is not None:
        artists.fill.set_verts([points])
    rescale_axes(artists.ax)


def _as_segments(segments, name="segments"):
    array = check_finite(as_float_array(segments, name), name)
    if array.ndim != 3 or array.shape[1:] != (2, 2):
        raise ValueError(f"{name} must have shape (k, 2, 2): k segments of two 2-D end points; "
                         f"got {array.shape}")
    return array


def _segment_widths(segments, max_width):
    """``(shade, widths)``: by level for a binary-heap tree, else by segment length.

    :func:`course.fractals.fractal_tree` returns 2**(depth+1) - 1 segments in heap order
    (level k is ``segments[2**k - 1 : 2**(k+1) - 1]``); branches then thin level by level
    however the jitter changed their lengths. Other segment sets thin with length.
    """
    count = len(segments)
    if count and (count + 1) & count == 0:  # 2**(depth+1) - 1 segments: a tree
        level = np.floor(np.log2(np.arange(1, count + 1))).astype(float)
        shade = level / max(float(level.max()), 1.0)  # 0 at the trunk, 1 at the twigs
        return shade, np.clip(max_width * 0.7 ** level, 0.5, max_width)
    lengths = np.linalg.norm(segments[:, 1] - segments[:, 0], axis=1)
    longest = lengths.max() if count and lengths.max() > 0 else 1.0
    return 1.0 - lengths / longest, np.clip(max_width * np.sqrt(lengths / longest), 0.5,
                                            max_width)


def plot_fractal_segments(segments, ax=None, max_width=5.0, cmap=None):
    """Draw line segments, e.g. the branches of a fractal tree (statistically self-similar).

    Parameters
    ----------
    segments : array_like, shape (k, 2, 2)
        Each segment's two end points.
    ax : matplotlib Axes, optional
    max_width : float
        Line width of the trunk. A tree in the heap order of
        :func:`course.fractals.fractal_tree` (2**(depth+1) - 1 segments) thins and changes
        colour level by level; other segment sets by length.
    cmap : str, optional
        Colour map, read from trunk (0) to twigs (1) (default the ``branches`` role's
        ``course_bark``: a dark ramp, so that the thinnest twigs keep their contrast).

    Returns
    -------
    FractalArtists
        ``.artist`` (LineCollection); ``update(segments)``.
    """
    from matplotlib.collections import LineCollection

    segments = _as_segments(segments)
    ax = _fractal_axes(ax)
    lengths, widths = _segment_widths(segments, max_width)
    kwargs = style("branches")
    cmap = colormap(cmap or kwargs.pop("cmap"))
    kwargs.pop("cmap", None)
    collection = LineCollection(segments, linewidths=widths, cmap=cmap, **kwargs)
    collection.set_clim(0.0, 1.0)
    collection.set_array(lengths)
    ax.add_collection(collection)
    _finish_fractal_geometry(ax)
    return FractalArtists(artist=collection, kind="segments", ax=ax,
                          options=dict(max_width=max_width)).described(segments)


def _update_segments(artists, data, options):
    segments = _as_segments(data)
    lengths, widths = _segment_widths(segments, options.get("max_width", 5.0))
    artists.artist.set_segments(segments)
    artists.artist.set_linewidths(widths)
    artists.artist.set_array(lengths)
    artists.artist.set_clim(0.0, 1.0)
    artists.ax.update_datalim(segments.reshape(-1, 2))
    rescale_axes(artists.ax)


def _as_triangles(triangles):
    array = check_finite(as_float_array(triangles, "triangles"), "triangles")
    if array.ndim != 3 or array.shape[2] != 2 or array.shape[1] < 3:
        raise ValueError(f"triangles must have shape (k, 3, 2): k polygons of 2-D corners; "
                         f"got {array.shape}")
    return array


def plot_fractal_triangles(triangles, ax=None, **patch_kwargs):
    """Draw filled polygons, e.g. the Sierpinski triangle's (3**depth, 3, 2) triangles.

    Returns
    -------
    FractalArtists
        ``.artist`` (PolyCollection); ``update(triangles)``.
    """
    from matplotlib.collections import PolyCollection

    triangles = _as_triangles(triangles)
    ax = _fractal_axes(ax)
    kwargs = style("fractal_patches")
    kwargs.update(patch_kwargs)
    collection = PolyCollection(triangles, **kwargs)
    ax.add_collection(collection)
    ax.update_datalim(triangles.reshape(-1, 2))
    _finish_fractal_geometry(ax)
    return FractalArtists(artist=collection, kind="triangles", ax=ax).described(triangles)


def _update_triangles(artists, data, options):
    triangles = _as_triangles(data)
    artists.artist.set_verts(triangles)
    artists.ax.update_datalim(triangles.reshape(-1, 2))
    rescale_axes(artists.ax)


def _as_interval_levels(intervals):
    """A list of levels, each (k, 2) intervals; a single (k, 2) array is one level."""
    if isinstance(intervals, np.ndarray) or (
            isinstance(intervals, (list, tuple)) and intervals and np.ndim(intervals[0]) == 1):
        intervals = [intervals]
    levels = []
    for level in intervals:
        array = check_finite(as_float_array(level, "intervals"), "intervals")
        if array.ndim != 2 or array.shape[1] != 2:
            raise ValueError(f"intervals must have shape (k, 2): k intervals [a, b]; "
                             f"got {array.shape}")
        levels.append(array)
    return levels


def _interval_segments(levels):
    segments = []
    for row, level in enumerate(levels):
        y = -float(row)
        segments.extend([[(a, y), (b, y)] for a, b in level])
    return np.array(segments, dtype=float).reshape(-1, 2, 2)


def plot_fractal_intervals(intervals, ax=None, linewidth=9.0):
    """Draw intervals, e.g. the Cantor set: one row per level when given a list of levels.

    Parameters
    ----------
    intervals : array_like (k, 2), or a list of such arrays
        One set of intervals [a, b], or several (depth 0, 1, 2, ... drawn top to bottom).

    Returns
    -------
    FractalArtists
        ``.artist`` (LineCollection); ``update(intervals)``.
    """
    from matplotlib.collections import LineCollection

    levels = _as_interval_levels(intervals)
    ax = _fractal_axes(ax)
    collection = LineCollection(_interval_segments(levels), linewidths=linewidth,
                                colors=ROLE_STYLES["fractal_line"]["color"], capstyle="butt")
    ax.add_collection(collection)
    _interval_axes(ax, levels)
    return FractalArtists(artist=collection, kind="intervals", ax=ax).described(levels)


def _interval_axes(ax, levels):
    lo = min(float(level.min()) for level in levels if level.size)
    hi = max(float(level.max()) for level in levels if level.size)
    pad = 0.03 * (hi - lo or 1.0)
    ax.set_xlim(lo - pad, hi + pad)
    ax.set_ylim(-len(levels) + 0.5, 0.5)
    ax.set_yticks(-np.arange(len(levels)))
    ax.set_yticklabels([f"depth {k}" for k in range(len(levels))] if len(levels) > 1 else [""])
    ax.set_xlabel("$x$")


def _update_intervals(artists, data, options):
    levels = _as_interval_levels(data)
    artists.artist.set_segments(_interval_segments(levels))
    _interval_axes(artists.ax, levels)


def _as_circles(circles):
    array = check_finite(as_float_array(circles, "circles"), "circles")
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"circles must have shape (k, 3): rows (x, y, r); got {array.shape}")
    return array


def plot_fractal_circles(circles, ax=None, **kwargs):
    """Draw circles given as rows (x, y, r), e.g. an Apollonian gasket (self-inverse, 7.6.1).

    A negative radius (the outer circle, of negative curvature) is drawn with its absolute
    value.

    Returns
    -------
    FractalArtists
        ``.artist`` (EllipseCollection, sizes in data units); ``update(circles)``.
    """
    from matplotlib.collections import EllipseCollection

    circles = _as_circles(circles)
    ax = _fractal_axes(ax)
    options = style("fractal_circles")
    options.update(kwargs)
    diameters = 2.0 * np.abs(circles[:, 2])
    collection = EllipseCollection(diameters, diameters, np.zeros(len(circles)), units="xy",
                                   offsets=circles[:, :2], offset_transform=ax.transData,
                                   **options)
    ax.add_collection(collection)
    _circle_limits(ax, circles)
    return FractalArtists(artist=collection, kind="circles", ax=ax).described(circles)


def _circle_limits(ax, circles):
    r = np.abs(circles[:, 2])
    lo = (circles[:, :2] - r[:, None]).min(axis=0)
    hi = (circles[:, :2] + r[:, None]).max(axis=0)
    pad = 0.03 * float((hi - lo).max() or 1.0)
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal", adjustable="box")


def _update_circles(artists, data, options):
    circles = _as_circles(data)
    diameters = 2.0 * np.abs(circles[:, 2])
    artists.artist.set_offsets(circles[:, :2])
    artists.artist.set_widths(diameters)
    artists.artist.set_heights(diameters)
    artists.artist.set_angles(np.zeros(len(circles)))
    _circle_limits(artists.ax, circles)


def _escape_image(counts, max_iter):
    """Counts as a masked array: points that never escaped (the set itself) are masked."""
    counts = as_float_array(counts, "counts")
    if counts.ndim != 2 or counts.size == 0:
        raise ValueError(f"counts must be a 2-D array of escape-time counts; got shape "
                         f"{counts.shape}")
    finite = np.isfinite(counts)
    if max_iter is not None:
        top = float(as_int(max_iter, "max_iter", minimum=1))
    elif finite.any():
        top = float(counts[finite].max())
    else:
        top = 1.0
    inside = ~finite | (counts >= top)
    return np.ma.masked_array(np.where(inside, 0.0, counts), mask=inside), top


def _escape_colormap(cmap):
    """The role's colour map without its darkest eighth, so that the black set stands out."""
    import matplotlib
    from matplotlib.colors import ListedColormap

    role = ROLE_STYLES["escape"]
    base = matplotlib.colormaps[cmap or role["cmap"]]
    colors = base(np.linspace(0.12 if cmap is None else 0.0, 1.0, 256))
    return ListedColormap(colors, name=base.name).with_extremes(bad=role["interior"])


#: Histogram equalisation spreads the counts up to this quantile over the colour map; the
#: slowest-escaping 0.5 % (thin filaments next to the set) all take the top colour instead
#: of stretching the map so that everything else looks alike.
EQUALIZE_CLIP = 0.995


def _equalizing_norm(image_data, clip=EQUALIZE_CLIP):
    """A colour norm that spreads the escaping counts evenly over the colour map.

    Escape counts pile up near the low end and thin out near the set; mapping each count
    through their empirical distribution (histogram equalisation) shows the structure at
    every zoom without tuning. The distribution is clipped at its ``clip`` quantile (counts
    above it get the top colour). The image keeps the counts themselves as its data.
    """
    from matplotlib.colors import FuncNorm

    values = image_data.compressed()
    levels = np.linspace(0.0, 1.0, 257)
    if values.size == 0:
        values = np.array([0.0, 1.0])
    quantiles = np.quantile(values, levels * clip)
    # Ties (integer counts) would make the map flat; nudge to strictly increasing.
    scale = max(float(np.ptp(quantiles)), 1.0)
    quantiles = quantiles + levels * 1e-9 * scale

    def forward(x):  # keep the mask: masked pixels (the set) take the "bad" colour
        return np.ma.masked_array(np.interp(np.ma.getdata(x), quantiles, levels),
                                  mask=np.ma.getmask(x))

    def inverse(y):
        return np.ma.masked_array(np.interp(np.ma.getdata(y), levels, quantiles),
                                  mask=np.ma.getmask(y))

    return FuncNorm((forward, inverse), vmin=float(quantiles[0]), vmax=float(quantiles[-1]))


def plot_escape_time(counts, xlim=(-2.0, 0.6), ylim=(-1.3, 1.3), ax=None, max_iter=None,
                     cmap=None, colorbar=False, distance=None):
    """Draw an escape-time image of the Mandelbrot or a Julia set (self-squaring, 7.6.1).

    Parameters
    ----------
    counts : array_like, shape (height, width)
        Iterations before escape (smooth counts allowed); row 0 is ``ylim[0]``. Points
        that never escaped (``counts >= max_iter``, or NaN/inf) belong to the set and are
        drawn black.
    xlim, ylim : (float, float)
        The window of the complex plane (real and imaginary parts) that the counts were
        computed on: pixel centres at ``linspace(*xlim, width)`` and
        ``linspace(*ylim, height)``, as :func:`course.fractals.mandelbrot` places them.
    ax : matplotlib Axes, optional
    max_iter : int, optional
        The iteration limit; default the largest count.
    cmap : str, optional
        Default the ``escape`` role's "magma" (without its darkest shades). Colours are
        spread by histogram equalisation of the escaping counts, so every zoom shows its
        structure; the image's data stay the counts.
    colorbar : bool
        Add a colour bar of the counts.
    distance : array_like, shape (height, width), optional
        Distance estimates (``mandelbrot(..., distance=True)``): escaping pixels closer to
        the set than about two pixels are darkened towards the set's colour, so filaments
        thinner than a pixel stay visible.

    Returns
    -------
    FractalArtists
        ``.artist`` (AxesImage); ``update(counts, xlim=..., ylim=..., max_iter=...,
        distance=...)`` for a zoom or pan; ``.fill`` (AxesImage or None), the shading.
    """
    image_data, top = _escape_image(counts, max_iter)
    window = _check_window(xlim, ylim)
    ax = _fractal_axes(ax)
    image = ax.imshow(image_data, origin="lower", extent=_pixel_extent(window, image_data.shape),
                      cmap=_escape_colormap(cmap), norm=_equalizing_norm(image_data),
                      interpolation="nearest", aspect="equal")
    shade = None
    if distance is not None:
        shade = ax.imshow(*_distance_shade(distance, image_data, window), origin="lower",
                          extent=_pixel_extent(window, image_data.shape),
                          interpolation="nearest", aspect="equal")
    if colorbar:
        ax.figure.colorbar(image, ax=ax, shrink=0.8, label="iterations before escape")
    ax.set_xlabel(r"$\mathrm{Re}\,c$")
    ax.set_ylabel(r"$\mathrm{Im}\,c$")
    ax.grid(False)
    ax.set_xlim(window[:2])
    ax.set_ylim(window[2:])
    return FractalArtists(artist=image, kind="escape", ax=ax, fill=shade,
                          options=dict(xlim=window[:2], ylim=window[2:],
                                       max_iter=max_iter)).described(image_data)


def _distance_shade(distance, image_data, window, pixels=2.0):
    """An RGBA overlay in the set's colour, opaque where the estimated distance to the set
    is 0 and clear from ``pixels`` pixel widths on (a square-root ramp between)."""
    from matplotlib.colors import to_rgba

    distance = as_float_array(distance, "distance")
    if distance.shape != image_data.shape:
        raise ValueError(f"distance must have the shape of counts {image_data.shape}; got "
                         f"{distance.shape}")
    rows, cols = image_data.shape
    pixel = (window[1] - window[0]) / max(cols - 1, 1)
    closeness = 1.0 - np.sqrt(np.clip(distance / (pixels * pixel), 0.0, 1.0))
    alpha = np.where(np.ma.getmaskarray(image_data) | ~np.isfinite(distance), 0.0,
                     0.85 * closeness)
    rgba = np.empty((rows, cols, 4))
    rgba[...] = to_rgba(ROLE_STYLES["escape"]["interior"])
    rgba[..., 3] = alpha
    return (rgba,)


def _check_window(xlim, ylim):
    try:
        window = tuple(float(v) for v in (*xlim, *ylim))
    except (TypeError, ValueError):
        raise TypeError(f"xlim and ylim must be pairs of numbers; got {xlim!r}, {ylim!r}") from None
    if len(window) != 4 or not (window[0] < window[1] and window[2] < window[3]):
        raise ValueError(f"xlim and ylim must be increasing pairs (lo, hi); got {xlim!r}, {ylim!r}")
    return window


def _pixel_extent(window, shape):
    """The image extent that puts pixel centres at linspace(lo, hi, n) (as the generators do)."""
    x0, x1, y0, y1 = window
    rows, cols = shape
    dx = (x1 - x0) / (cols - 1) if cols > 1 else (x1 - x0)
    dy = (y1 - y0) / (rows - 1) if rows > 1 else (y1 - y0)
    return (x0 - dx / 2, x1 + dx / 2, y0 - dy / 2, y1 + dy / 2)


def _update_escape(artists, data, options):
    image_data, top = _escape_image(data, options.get("max_iter"))
    window = _check_window(options["xlim"], options["ylim"])
    artists.artist.set_data(image_data)
    artists.artist.set_norm(_equalizing_norm(image_data))
    artists.artist.set_extent(_pixel_extent(window, image_data.shape))
    shade = artists.fill
    if shade is not None and options.get("distance") is not None:
        shade.set_data(_distance_shade(options.pop("distance"), image_data, window)[0])
        shade.set_extent(_pixel_extent(window, image_data.shape))
    artists.ax.set_xlim(window[:2])
    artists.ax.set_ylim(window[2:])
    options["xlim"], options["ylim"] = window[:2], window[2:]


_UPDATERS.update({
    "points": _update_points,
    "polyline": _update_polyline,
    "segments": _update_segments,
    "triangles": _update_triangles,
    "intervals": _update_intervals,
    "circles": _update_circles,
    "escape": _update_escape,
})

def _plot_profile(heights, ax=None, **kwargs):
    if np.ndim(heights) != 1:
        raise ValueError(f"data must be a 1-D array of heights for kind='profile'; got shape "
                         f"{np.shape(heights)} (a 2-D grid is kind='terrain')")
    return plot_height_field(heights, ax=ax, **kwargs)


def _plot_terrain(heights, ax=None, **kwargs):
    if np.ndim(heights) != 2:
        raise ValueError(f"data must be a 2-D grid of heights for kind='terrain'; got shape "
                         f"{np.shape(heights)} (a 1-D profile is kind='profile')")
    return plot_height_field(heights, ax=ax, **kwargs)


#: What :func:`plot_fractal` draws for each kind; the kind is always said, never guessed.
FRACTAL_KINDS = {
    "points": plot_fractal_points,
    "polyline": plot_fractal_polyline,
    "segments": plot_fractal_segments,
    "triangles": plot_fractal_triangles,
    "intervals": plot_fractal_intervals,
    "circles": plot_fractal_circles,
    "profile": _plot_profile,
    "terrain": _plot_terrain,
    "escape": plot_escape_time,
}


def plot_fractal(data, kind, ax=None, **kwargs):
    """Draw fractal data as the ``kind`` of figure it is, with the matching function.

    Parameters
    ----------
    data : array_like
        What a generator of :mod:`course.fractals` returned.
    kind : str
        What the data are, one of :data:`FRACTAL_KINDS`: ``"points"`` (chaos game, fern:
        unconnected dots), ``"polyline"`` (Koch: vertices joined in order), ``"segments"``
        (tree), ``"triangles"`` (Sierpinski), ``"intervals"`` (Cantor), ``"circles"``
        (Apollonian gasket), ``"profile"`` (1-D heights), ``"terrain"`` (2-D heights) or
        ``"escape"`` (an escape-time image of the Mandelbrot or a Julia set). It is never
        guessed from the shape of the array: a ``(N, 2)`` array is points for the chaos
        game and a polyline for the Koch curve.
    ax : matplotlib Axes, optional
    **kwargs
        Passed to the ``plot_fractal_*`` function.

    Returns
    -------
    FractalArtists

    Raises
    ------
    ValueError
        If ``kind`` is not one of the kinds, or the data do not fit it.
    """
    if not isinstance(kind, str) or kind not in FRACTAL_KINDS:
        raise ValueError(f"kind must be one of {sorted(FRACTAL_KINDS)} (what the data are: "
                         f"e.g. 'points' for the chaos game); got {kind!r}")
    return FRACTAL_KINDS[kind](data, ax=ax, **kwargs)


def plot_box_counting(result, counts=None, ax=None):
    """Draw the log-log data of a box-counting estimate and its fitted line.

    Parameters
    ----------
    result : BoxCounting or array_like
        What :func:`course.fractals.box_counting_dimension` returned (its ``scales``,
        ``counts``, ``slope`` and ``intercept`` are used), or the box sides ε themselves.
    counts : array_like, optional
        N(ε), the boxes that meet the set, when ``result`` holds the sides ε.
    ax : matplotlib Axes, optional

    Returns
    -------
    tuple of Line2D
        ``(data, fit)``: the measured points and the least-squares line.

    Raises
    ------
    ValueError
        If the sides and counts differ in length, are fewer than 2, or are not positive.

    Notes
    -----
    For a fractal N(ε) ~ ε^{-D}, so log N against log(1/ε) is a line whose slope is the
    box-counting dimension D (7.6).
    """
    if counts is None and hasattr(result, "scales") and hasattr(result, "counts"):
        scales, counts = result.scales, result.counts
    else:
        scales = result
    if counts is None:
        raise TypeError("counts must be given with box sides (or pass a BoxCounting result)")
    scales = check_finite(as_float_array(scales, "scales"), "scales").reshape(-1)
    counts = check_finite(as_float_array(counts, "counts"), "counts").reshape(-1)
    if scales.shape != counts.shape or len(scales) < 2:
        raise ValueError(f"scales and counts must be two equal-length 1-D arrays of at least "
                         f"2 values; got {scales.shape} and {counts.shape}")
    if np.any(scales <= 0) or np.any(counts <= 0):
        raise ValueError("scales and counts must be positive (their logarithms are fitted)")
    x, y = np.log(1.0 / scales), np.log(counts)
    slope, intercept = np.polyfit(x, y, 1)
    ax = _fractal_axes(ax)
    data = ax.plot(x, y, **line_style("control_points", label=r"boxes $N(\varepsilon)$"))[0]
    fit = ax.plot(x, intercept + slope * x,
                  **line_style("fit", label=f"slope $D \\approx {slope:.3f}$"))[0]
    ax.set_xlabel(r"$\log(1/\varepsilon)$")
    ax.set_ylabel(r"$\log N(\varepsilon)$")
    add_legend(ax)
    describe(ax, f"a log-log plot of {len(x)} box counts, log N(ε) against log(1/ε), and the "
             f"least-squares line through them, of slope D ≈ {slope:.3f} (the box-counting "
             "dimension)")
    return data, fit
