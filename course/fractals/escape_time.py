"""Self-squaring fractals (section 7.6.1): the Julia sets, and the Mandelbrot set of their c.

Both come from the non-linear maps z -> z**2 + c. The filled Julia set of c collects the
starting points z whose orbits stay bounded; it is invariant under its map, which makes it an
invariant fractal of 7.6.1. The Mandelbrot set collects the parameters c for which the orbit of
z = 0 stays bounded (the c whose Julia set is connected): it is built from the same maps but is
not invariant under any one of them. The *escape-time* picture counts, for every pixel, how many
iterations the orbit takes to leave the disc |z| <= 2 (after which it is known to run off to
infinity), with ``max_iter`` for the orbits that never leave within the budget.

How the NumPy code keeps up with C
----------------------------------
The counts are computed by :mod:`course.fractals._orbits`: many orbits at once in complex
arithmetic, a batch of steps between two escape tests (exact, because an orbit that has
left the disc never comes back), a fixed set of live orbits refilled with new pixels as
others finish, and shortcuts for the cardioid, the period-2 bulb and exactly periodic
orbits. In a deep zoom a series approximation (:mod:`course.fractals._series`) replaces
the first steps that all samples of a tile share. The results are not bit for bit those of
the plain C loop (``benchmarks/mandelbrot_ref.c``): deep in a zoom the orbits are chaotic,
and two roundings of one orbit can end at different counts. ``tests/test_fractals_oracle.py``
compares both with 50-digit arithmetic: the course's counts are wrong no more often than
the C loop's. In shallow views they equal the C loop's on more than 99.9 % of the pixels.

The distance estimate (``distance=True``) also carries dz/dc; it uses the simpler loop in
this module (:func:`_iterate`), which tests after every step.
"""

import numpy as np

from course._validation import as_int
from course.fractals._checks import as_interval, check_budget, human_bytes
from course.fractals._orbits import escape_counts, known_interior

#: Iterations between two checks for exactly periodic orbits (distance estimates).
_BLOCK = 8
#: Pixels per tile of the distance-estimate loop.
_TILE_PIXELS = 65536
#: Bytes per pixel that a call holds at once (coordinates, output, one tile of work arrays).
_BYTES_PER_PIXEL = 8 + 8
#: Escape radius of the smooth count when none is given: with R = 2 the fractional part of
#: the count is off by up to a few per cent next to the band edges (visible seams); at
#: R = 2**8 the error of the formula is below 1e-4 of a band.
SMOOTH_RADIUS = 256.0
#: Largest supersampling factor (k x k samples per pixel).
MAX_SUPERSAMPLE = 4


def pixel_coordinates(xlim, ylim, width, height):
    """The real and imaginary coordinates of the pixel centres of an escape-time image.

    Parameters
    ----------
    xlim, ylim : (float, float)
        The window [x_min, x_max] x [y_min, y_max] in the complex plane.
    width, height : int
        Pixels along x (columns) and along y (rows).

    Returns
    -------
    x : numpy.ndarray, shape (width,)
        ``numpy.linspace(x_min, x_max, width)``.
    y : numpy.ndarray, shape (height,)
        ``numpy.linspace(y_min, y_max, height)``; row ``i`` of an image is at ``y[i]``, so
        draw it with ``imshow(..., origin="lower")``.
    """
    x_min, x_max = as_interval(xlim, "xlim")
    y_min, y_max = as_interval(ylim, "ylim")
    width = as_int(width, "width", minimum=1)
    height = as_int(height, "height", minimum=1)
    return np.linspace(x_min, x_max, width), np.linspace(y_min, y_max, height)


def _check_image(call, width, height, smooth, max_bytes):
    pixels = width * height
    check_budget(
        call,
        f"{width} x {height} = {pixels:,} pixels "
        f"({human_bytes(pixels * (8 if smooth else 4))} of {'smooth ' if smooth else ''}counts)",
        pixels * _BYTES_PER_PIXEL,
        max_bytes,
    )


def _as_flag(value, name):
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def mandelbrot(xlim=(-2.0, 0.6), ylim=(-1.3, 1.3), width=800, height=800, max_iter=256,
               smooth=False, max_bytes=None, escape_radius=None, supersample=1, distance=False):
    """Escape-time counts of the Mandelbrot set, the parameters c of the self-squaring maps.

    Parameters
    ----------
    xlim, ylim : (float, float)
        The window of parameters c = x + iy. The whole set lies in [-2, 0.5] x [-1.15, 1.15].
    width, height : int
        Image size in pixels; see :func:`pixel_coordinates` for where the pixels are.
    max_iter : int
        The most iterations per pixel (>= 1); pixels that never escape get this count.
    smooth : bool
        If True return the fractional ("normalised") count described in the Notes, as floats.
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.
    escape_radius : float, optional
        An orbit has escaped once |z_n| exceeds this (>= 2). Default 2 for integer counts
        (the chapter's test, and the C reference's), :data:`SMOOTH_RADIUS` for smooth
        ones (a large radius makes the fractional count seamless).
    supersample : int
        Samples per pixel along each axis, 1 to :data:`MAX_SUPERSAMPLE`: k x k samples spread
        evenly over the pixel. A pixel is interior (``max_iter``) when most of its samples
        never escape; otherwise it gets the mean count of its escaping samples (float64).
    distance : bool
        Also return the exterior distance estimate (see Notes), per pixel.

    Returns
    -------
    numpy.ndarray, shape (height, width)
        int32 counts (float64 if ``smooth`` or ``supersample > 1``). Row ``i``, column ``j``
        is the pixel c = x[j] + i y[i]; draw with
        ``imshow(counts, origin="lower", extent=(*xlim, *ylim))``.
    distance : numpy.ndarray, shape (height, width)
        Only if ``distance``: the estimated distance from c to the set, in the units of c
        (0 for interior pixels); the mean over escaping samples with ``supersample``.

    Raises
    ------
    ValueError
        For an empty or reversed window, sizes below 1, ``max_iter < 1``, or an image above
        the memory budget (the message states the size).
    TypeError
        For non-numeric arguments.

    Notes
    -----
    Section 7.6.1 names self-squaring fractals as the first example of *invariant* fractals,
    the ones made by a non-linear transformation. The Mandelbrot set is made from the maps
    :math:`z_{n+1} = z_n^2 + c`, iterated from :math:`z_0 = 0`, but it is a set of parameters
    c, not invariant under any one map; the invariant sets are the Julia sets of
    :func:`julia`. Once :math:`|z_n| > 2` the orbit runs
    off to infinity, so the count is the first n with :math:`|z_n|^2 > 4` (``max_iter`` if
    there is none). The boundary of the set has the chapter's *infinite detail*: however far
    one zooms into it, both escaping and bounded parameters stay in view.

    The smooth count replaces the integer n by
    :math:`\\mu = n + 1 - \\log_2 \\log_2 |z_n|`, which varies continuously across the bands of
    equal n; non-escaping pixels keep ``max_iter``. It is exact in the limit of a large
    escape radius R (then :math:`|z_n| \\approx |z_{n-1}|^2` holds to many digits), which is why
    smooth counts default to R = 256: with R = 2 neighbouring bands meet with a small jump.

    The distance estimate tracks the derivative :math:`z_n' = dz_n/dc`, with
    :math:`z_{n+1}' = 2 z_n z_n' + 1`, and returns
    :math:`d = |z_n| \\ln|z_n| / |z_n'|` at escape; the true distance to the set lies
    between d/2 and 2d (Koebe's 1/4 theorem). Shading by d brings out filaments thinner
    than a pixel.

    In shallow views the integer counts equal those of the plain C loop in
    ``benchmarks/mandelbrot_ref.c`` on more than 99.9 % of the pixels. Deep in a zoom,
    where the orbits are chaotic, a last-digit rounding difference (NumPy's complex
    arithmetic may fuse a multiply and an add; the first steps come from a series, see the
    module docstring) can change a count; measured against 50-digit arithmetic the counts
    are wrong no more often than the C loop's. Smooth counts are read up to five steps
    after the first step past R (:func:`course.fractals._orbits._smooth_batch`), which
    changes them by less than 1e-5 of a band.

    Examples
    --------
    >>> counts = mandelbrot((-2, 0.6), (-1.3, 1.3), 5, 5, max_iter=50)
    >>> int(counts[2, 3])  # c = -0.05: inside the main cardioid
    50
    >>> int(counts[0, 0])  # c = -2 - 1.3i escapes after one step
    1
    """
    x, y = pixel_coordinates(xlim, ylim, width, height)
    max_iter = as_int(max_iter, "max_iter", minimum=1)
    smooth = _as_flag(smooth, "smooth")
    distance = _as_flag(distance, "distance")
    radius = _as_radius(escape_radius, smooth)
    k = as_int(supersample, "supersample", minimum=1)
    if k > MAX_SUPERSAMPLE:
        raise ValueError(f"supersample must be 1 to {MAX_SUPERSAMPLE} (samples per pixel along "
                         f"each axis), got {k}")
    _check_image(f"mandelbrot(width={width}, height={height}, supersample={k})",
                 x.size * k, y.size * k, smooth or distance, max_bytes)
    return _sampled(x, y, k, max_iter, smooth, radius, None, distance)


def julia(c, xlim=(-1.6, 1.6), ylim=(-1.6, 1.6), width=800, height=800, max_iter=256,
          smooth=False, max_bytes=None, escape_radius=None, supersample=1):
    """Escape-time counts of the Julia set of z -> z**2 + c, an invariant self-squaring fractal.

    Parameters
    ----------
    c : complex or float
        The fixed parameter of the map (e.g. ``-0.8 + 0.156j``).
    xlim, ylim : (float, float)
        The window of starting points z_0 = x + iy.
    width, height : int
        Image size in pixels; see :func:`pixel_coordinates`.
    max_iter : int
        The most iterations per pixel (>= 1).
    smooth : bool
        If True return the fractional count of :func:`mandelbrot`'s Notes.
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.
    escape_radius, supersample
        As for :func:`mandelbrot`.

    Returns
    -------
    numpy.ndarray, shape (height, width)
        int32 counts (float64 if ``smooth`` or ``supersample > 1``); a starting point with
        |z_0| > ``escape_radius`` counts 0.

    Notes
    -----
    The same self-squaring map as the Mandelbrot set (section 7.6.1, invariant fractals), but
    with c fixed and the starting point varying: the filled Julia set is the set of z_0 whose
    orbit stays bounded, and the Julia set is its boundary. Both are invariant under the map
    itself: z is in the filled set if and only if z**2 + c is. For c = 0 the filled Julia set
    is the closed unit disc and the Julia set the unit circle (|z_0| < 1 shrinks to 0,
    |z_0| > 1 runs off). The Mandelbrot set is the set of c whose Julia set is connected; it
    is not itself invariant.

    Examples
    --------
    >>> counts = julia(0, (-1.5, 1.5), (-1.5, 1.5), 3, 3, max_iter=40)
    >>> counts.tolist()  # only z_0 = 0 stays bounded; the corners start outside |z| = 2
    [[0, 1, 0], [1, 40, 1], [0, 1, 0]]
    """
    c = _as_complex(c, "c")
    x, y = pixel_coordinates(xlim, ylim, width, height)
    max_iter = as_int(max_iter, "max_iter", minimum=1)
    smooth = _as_flag(smooth, "smooth")
    radius = _as_radius(escape_radius, smooth)
    k = as_int(supersample, "supersample", minimum=1)
    if k > MAX_SUPERSAMPLE:
        raise ValueError(f"supersample must be 1 to {MAX_SUPERSAMPLE} (samples per pixel along "
                         f"each axis), got {k}")
    _check_image(f"julia(width={width}, height={height}, supersample={k})", x.size * k,
                 y.size * k, smooth, max_bytes)
    return _sampled(x, y, k, max_iter, smooth, radius, c, False)


def zoom_max_iter(zoom, base=256):
    """The iteration budget for a Mandelbrot view magnified ``zoom`` times.

    Near the boundary, points escape ever more slowly as one zooms in; with a fixed budget
    they are counted as interior and the picture fills with black specks. The budget
    ``base * (1 + log10(zoom))**1.35`` (rounded to 50, at least ``base``) gives 256 at
    zoom 1, about 2000 at zoom 4000 and 2900 at 1e5, where fewer than 0.05 % of the pixels
    near the Seahorse valley (-0.745 + 0.113i) stay isolated interior specks (see the
    tests).

    Parameters
    ----------
    zoom : float
        Magnification, >= 1.
    base : int
        The budget at zoom 1.
    """
    zoom = float(zoom)
    if not np.isfinite(zoom) or zoom < 1.0:
        raise ValueError(f"zoom must be a finite number >= 1, got {zoom}")
    base = as_int(base, "base", minimum=1)
    return int(max(base, round(base * (1.0 + np.log10(zoom)) ** 1.35 / 50.0) * 50))


def _as_radius(value, smooth):
    if value is None:
        return SMOOTH_RADIUS if smooth else 2.0
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.number)):
        raise TypeError(f"escape_radius must be a number >= 2, got {value!r}")
    value = float(value)
    if not (np.isfinite(value) and value >= 2.0):
        raise ValueError(f"escape_radius must be finite and >= 2 (once |z| > 2 the orbit of "
                         f"z -> z**2 + c runs off to infinity), got {value}")
    return value


def _sampled(x, y, k, max_iter, smooth, radius, julia_c, distance):
    """The image at k x k samples per pixel, combined per pixel (see :func:`mandelbrot`)."""
    if k == 1:
        return _escape_image(x, y, max_iter, smooth, julia_c, radius, distance)
    step_x = (x[-1] - x[0]) / (x.size - 1) if x.size > 1 else 0.0
    step_y = (y[-1] - y[0]) / (y.size - 1) if y.size > 1 else 0.0
    offsets = (np.arange(k) + 0.5) / k - 0.5
    xs = (x[:, None] + offsets * step_x).ravel()
    ys = (y[:, None] + offsets * step_y).ravel()
    found = _escape_image(xs, ys, max_iter, smooth, julia_c, radius, distance)
    counts, dist = found if distance else (found, None)
    inside = counts >= max_iter
    values = np.where(inside, 0.0, counts)
    total, escaped = np.zeros((y.size, x.size)), np.zeros((y.size, x.size), np.intp)
    for a in range(k):  # sample (a, b) of every pixel: a strided view, no 4-d reduction
        for b in range(k):
            total += values[a::k, b::k]
            escaped += ~inside[a::k, b::k]
    with np.errstate(invalid="ignore", divide="ignore"):
        image = np.where(2 * escaped > k * k, total / np.maximum(escaped, 1), float(max_iter))
    if not distance:
        return image
    values = np.where(inside, 0.0, dist)
    near = np.zeros((y.size, x.size))
    for a in range(k):
        for b in range(k):
            near += values[a::k, b::k]
    return image, np.where(image >= max_iter, 0.0, near / np.maximum(escaped, 1))


def _as_complex(value, name):
    if isinstance(value, (bool, np.bool_)) or not isinstance(
        value, (int, float, complex, np.number)
    ):
        raise TypeError(f"{name} must be a complex number such as -0.8+0.156j, got {value!r}")
    value = complex(value)
    if not (np.isfinite(value.real) and np.isfinite(value.imag)):
        raise ValueError(f"{name} must be finite, got {value}")
    return value


def _escape_image(x, y, max_iter, smooth, julia_c, radius=2.0, distance=False):
    if not distance:
        return escape_counts(x, y, max_iter, smooth, radius, julia_c).reshape(y.size, x.size)
    width, height = x.size, y.size
    out = np.empty(height * width, dtype=np.float64 if smooth else np.int32)
    dist = np.zeros(height * width) if distance else None
    rows_per_tile = max(1, _TILE_PIXELS // width)
    with np.errstate(over="ignore", invalid="ignore"):
        for row0 in range(0, height, rows_per_tile):
            row1 = min(height, row0 + rows_per_tile)
            px = np.tile(x, row1 - row0)
            py = np.repeat(y[row0:row1], width)
            tile = out[row0 * width:row1 * width]
            if julia_c is None:
                interior = known_interior(px, py)
                tile[interior] = max_iter
                rest = np.flatnonzero(~interior)
                cx, cy = px[rest], py[rest]
                # z_1 = 0*0 + c = c exactly, as in C: start from there with one step done
                # (and dz_1/dc = 1).
                found = _iterate(cx.copy(), cy.copy(), cx, cy, 1, max_iter, smooth, radius,
                                 distance)
                if distance:
                    tile[rest], dist[row0 * width:row1 * width][rest] = found
                else:
                    tile[rest] = found
            else:
                tile[:] = _iterate(px, py, julia_c.real, julia_c.imag, 0, max_iter, smooth,
                                   radius)
    if distance:
        return out.reshape(height, width), dist.reshape(height, width)
    return out.reshape(height, width)


def _iterate(x, y, cx, cy, done, max_iter, smooth, radius=2.0, distance=False):
    """Escape counts and distance estimates of the points (x, y) = z_done, which passed the
    tests on z_0..z_{done-1}, testing after every step (used for ``distance=True``).

    ``cx``, ``cy`` are per-point arrays (Mandelbrot) or scalars (Julia). Returns one count
    per point (the smooth count if ``smooth``), ``max_iter`` for those that never escape.

    Bookkeeping: ``index`` maps each live point to its slot in ``result``. A point that
    escapes or turns out periodic is retired: its slot is pointed at a scratch slot past the
    end and its z (and c, for the Mandelbrot set) set to 0, so it stays quietly at rest until
    the next compaction drops it. Compaction runs only when such dead points make up an
    eighth of the live set, so a handful of escapes does not copy every array.

    With ``distance`` it also carries dz/dc (``dx``, ``dy``, from 1 at z_1 = c) and returns
    ``(counts, distance estimates)``; the periodicity shortcut is then off, as a periodic
    orbit's derivative does not repeat.
    """
    n = x.size
    limit = radius * radius
    result = np.full(n + 1, max_iter, dtype=np.float64 if smooth else np.int32)
    dist = np.zeros(n + 1) if distance else None
    dx, dy = (np.ones_like(x), np.zeros_like(x)) if distance else (None, None)
    scratch = n
    index = np.arange(n)
    per_point_c = isinstance(cx, np.ndarray)
    x2, y2, t, s = (np.empty_like(x) for _ in range(4))
    x_ref, y_ref = x.copy(), y.copy()
    checks = 0
    dead = 0

    def retire(which):
        index[which] = scratch
        x[which] = 0.0
        y[which] = 0.0
        if distance:
            dx[which] = 0.0
            dy[which] = 0.0
        if per_point_c:
            cx[which] = 0.0
            cy[which] = 0.0

    while done < max_iter and index.size:
        np.multiply(x, x, out=x2)
        np.multiply(y, y, out=y2)
        np.add(x2, y2, out=s)
        if s.max() > limit:  # the C loop's test on z_done (no NaN is live: |z| <= R so far)
            escaped = np.flatnonzero(s > limit)
            _record(result, index[escaped], done, x[escaped], y[escaped], smooth)
            if distance:
                modulus = np.sqrt(s[escaped])
                dist[index[escaped]] = modulus * np.log(modulus) / np.hypot(dx[escaped],
                                                                            dy[escaped])
            dead += escaped.size
            if dead * 8 >= index.size:
                keep = np.flatnonzero((s <= limit) & (index != scratch))
                x, y, x2, y2, index, x_ref, y_ref = (
                    a[keep] for a in (x, y, x2, y2, index, x_ref, y_ref)
                )
                if distance:
                    dx, dy = dx[keep], dy[keep]
                if per_point_c:
                    cx, cy = cx[keep], cy[keep]
                t, s = t[:keep.size], s[:keep.size]
                dead = 0
                if not index.size:
                    break
            else:
                retire(escaped)
                x2[escaped] = 0.0
                y2[escaped] = 0.0
        if distance:  # dz_{done+1} = 2 z_done dz_done + 1, from the old z
            dx, dy = 2.0 * (x * dx - y * dy) + 1.0, 2.0 * (x * dy + y * dx)
        # z_{done+1} = z_done**2 + c, in the C loop's order of operations
        np.add(x, x, out=t)          # 2*x, exact
        np.multiply(t, y, out=t)     # (2*x)*y
        np.add(t, cy, out=y)
        np.subtract(x2, y2, out=x)
        np.add(x, cx, out=x)
        done += 1
        if done % _BLOCK == 0 and not distance:
            checks += 1
            periodic = (x == x_ref) & (y == y_ref)
            if periodic.any():  # an exactly repeating orbit never escapes: count max_iter
                retire(np.flatnonzero(periodic))
                dead = np.count_nonzero(index == scratch)
            if checks & (checks - 1) == 0:  # a power of two: move the reference (Brent)
                np.copyto(x_ref, x)
                np.copyto(y_ref, y)
    if distance:
        return result[:n], dist[:n]
    return result[:n]


def _record(result, index, counts, x, y, smooth):
    if smooth:
        result[index] = np.maximum(counts + 1.0 - np.log2(np.log2(np.hypot(x, y))), 0.0)
    else:
        result[index] = counts
