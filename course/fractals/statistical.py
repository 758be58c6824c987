"""Statistically self-similar and statistically self-affine fractals (section 7.6.1).

The jittered fractal tree is statistically self-similar: its random copies are scaled by the
same factor in every direction. Midpoint displacement, diamond-square and fractional
Brownian motion are statistically self-*affine*: heights scale by r = 2**-H while widths
scale by 1/2.

Here a random displacement is added at every level of the construction, with a spread that
shrinks by a fixed factor from level to level, so a magnified part is not *equal* to the
whole but has the same statistics: mountains, coastlines, terrain, trees. Every generator
takes a ``seed`` for ``numpy.random.default_rng``: the same seed gives the same fractal,
another seed another one.
"""

import numpy as np

from course._validation import as_int
from course.fractals._checks import (
    as_depth,
    as_generator,
    as_real,
    as_roughness,
    check_budget,
    count_text,
    power,
)


def midpoint_displacement(depth, roughness=0.5, seed=None, max_bytes=None):
    """A fractal mountain profile by random midpoint displacement (statistically self-affine).

    Parameters
    ----------
    depth : int
        Number of subdivision levels (>= 0).
    roughness : float
        The factor r in (0, 1] by which the spread of the random displacement shrinks at each
        halving of the interval. r = 1/2 gives a smooth-looking ridge, r near 1 a jagged one.
    seed : None, int or numpy.random.Generator
        Seed of ``numpy.random.default_rng``.
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (2**depth + 1,)
        Heights at x = ``numpy.linspace(0, 1, 2**depth + 1)``; both ends are 0.

    Notes
    -----
    Section 7.6.1, *statistically self-affine*: start with a flat segment; at level k
    (k = 1 ... depth) every midpoint is set to the mean of its two neighbours plus a normal
    displacement of standard deviation r**k. Each level is one vectorised operation.

    Halving x multiplies the spread by r, so with r = 2**-H the profile is statistically
    unchanged by the scaling (x, h) -> (x/2, r h): widths and heights scale by different
    factors, an affine map (approximately a fractional Brownian motion with Hurst exponent
    H = -log2 r, graph dimension 2 - H). Only r = 1/2 (H = 1) scales both alike, and that
    profile has dimension 1: it is not a fractal.

    Examples
    --------
    >>> h = midpoint_displacement(4, 0.6, seed=3)
    >>> h.shape, float(h[0]), float(h[-1])
    ((17,), 0.0, 0.0)
    """
    depth = as_depth(depth)
    roughness = as_roughness(roughness)
    count = power(2, depth) + 1
    check_budget(f"midpoint_displacement(depth={depth})",
                 f"{count_text(count, f'2**{depth} + 1')} heights", count * 8 * 4, max_bytes)
    rng = as_generator(seed)
    heights = np.zeros(2)
    spread = 1.0
    for _ in range(depth):
        spread *= roughness
        middle = 0.5 * (heights[:-1] + heights[1:]) + rng.normal(0.0, spread, heights.size - 1)
        refined = np.empty(2 * heights.size - 1)
        refined[0::2] = heights
        refined[1::2] = middle
        heights = refined
    return heights


def fractal_tree(depth, angle=25.0, ratio=0.7, jitter=0.0, seed=None, max_bytes=None):
    """Branch segments of a binary fractal tree (exactly or statistically self-similar).

    Parameters
    ----------
    depth : int
        Number of branching levels (>= 0; depth 0 is the trunk alone).
    angle : float
        Angle in degrees between a branch and each of its two children, in (0, 180).
    ratio : float
        Length of a child over the length of its parent, in (0, 1).
    jitter : float
        Size of the random variation (>= 0): each child's angle is multiplied by
        ``1 + jitter * N(0, 1)`` and its length by ``exp(jitter * N(0, 1))``. 0 gives the exact
        tree.
    seed : None, int or numpy.random.Generator
        Seed of ``numpy.random.default_rng`` (used only when ``jitter > 0``).
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (2**(depth+1) - 1, 2, 2)
        ``segments[i] = (start, end)``. The order is a binary heap: the trunk is segment 0,
        from (0, 0) to (0, 1); the children of segment i are 2i + 1 (turned left) and 2i + 2
        (turned right), and level k is ``segments[2**k - 1 : 2**(k+1) - 1]``.

    Notes
    -----
    Section 7.6.1 says statistically self-similar fractals are the ones used for trees. With
    ``jitter=0`` every branch carries a copy of the whole tree scaled by ``ratio``: exactly
    self-similar. With ``jitter > 0`` the copies differ at random but have the same
    statistics at every level: statistically self-similar, and much more like a real tree.
    Each level is one vectorised step over all its branches.

    Examples
    --------
    >>> tree = fractal_tree(2, angle=90, ratio=0.5)
    >>> tree[1].round(6).tolist()  # the left child of the trunk: from (0, 1) towards -x
    [[0.0, 1.0], [-0.5, 1.0]]
    """
    depth = as_depth(depth)
    angle = as_real(angle, "angle", 0.0, 180.0, low_open=True, high_open=True,
                    rule="degrees between a branch and each child")
    ratio = as_real(ratio, "ratio", 0.0, 1.0, low_open=True, high_open=True,
                    rule="each child is shorter than its parent")
    jitter = as_real(jitter, "jitter", 0.0, rule="0 gives the exactly self-similar tree")
    count = power(2, depth + 1) - 1
    check_budget(f"fractal_tree(depth={depth})",
                 f"{count_text(count, f'2**{depth + 1} - 1')} segments", count * 32 * 3,
                 max_bytes)
    rng = as_generator(seed)
    turn = np.radians(angle)
    segments = np.empty((count, 2, 2))
    segments[0] = [[0.0, 0.0], [0.0, 1.0]]
    direction = np.array([np.pi / 2.0])
    length = np.array([1.0])
    for level in range(1, depth + 1):
        parents = segments[2 ** (level - 1) - 1:2**level - 1]
        turns = np.repeat([[turn, -turn]], parents.shape[0], axis=0).reshape(-1)
        lengths = np.repeat(length * ratio, 2)
        if jitter > 0:
            turns = turns * (1.0 + jitter * rng.standard_normal(turns.size))
            lengths = lengths * np.exp(jitter * rng.standard_normal(lengths.size))
        direction = np.repeat(direction, 2) + turns
        start = np.repeat(parents[:, 1], 2, axis=0)
        children = segments[2**level - 1:2 ** (level + 1) - 1]
        children[:, 0] = start
        children[:, 1, 0] = start[:, 0] + lengths * np.cos(direction)
        children[:, 1, 1] = start[:, 1] + lengths * np.sin(direction)
        length = lengths
    return segments


def diamond_square(depth, roughness=0.5, seed=None, max_bytes=None):
    """A fractal terrain height field by the diamond-square algorithm (statistically self-affine).

    Parameters
    ----------
    depth : int
        Number of subdivision levels (>= 0).
    roughness : float
        The factor r in (0, 1] by which the spread of the displacement shrinks per level.
    seed : None, int or numpy.random.Generator
        Seed of ``numpy.random.default_rng``.
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (2**depth + 1, 2**depth + 1)
        Heights on a square grid over [0, 1] x [0, 1] (row = y, column = x).

    Notes
    -----
    Section 7.6.1, *statistically self-affine*: the four corners get independent normal
    heights of spread 1. Then, at each level with square side 2h and spread r**level:

    * square step: the centre of every square is the mean of its four corners plus noise;
    * diamond step: the midpoint of every edge is the mean of its neighbours at distance h
      (four inside the grid, three on its border) plus noise.

    Shrinking the ground by 2 shrinks heights by 1/r: the horizontal and vertical directions
    scale differently, which is what makes the surface self-affine rather than self-similar.
    Each step is a handful of slicing operations over the whole grid.

    Examples
    --------
    >>> diamond_square(3, 0.5, seed=1).shape
    (9, 9)
    """
    depth = as_depth(depth)
    roughness = as_roughness(roughness)
    side = power(2, depth) + 1
    cells = side * side
    check_budget(f"diamond_square(depth={depth})",
                 f"{count_text(cells, f'(2**{depth} + 1)**2')} heights", cells * 8 * 3,
                 max_bytes)
    rng = as_generator(seed)
    grid = np.zeros((side, side))
    grid[::side - 1, ::side - 1] = rng.standard_normal((2, 2))
    step = side - 1
    spread = 1.0
    while step > 1:
        half = step // 2
        spread *= roughness
        corners = grid[0:-1:step, 0:-1:step] + grid[0:-1:step, step::step]
        corners += grid[step::step, 0:-1:step] + grid[step::step, step::step]
        centres = 0.25 * corners + rng.normal(0.0, spread, corners.shape)
        grid[half::step, half::step] = centres
        _diamond(grid, centres, step, half, spread, rng)
        step = half
    return grid


def _diamond(grid, centres, step, half, spread, rng):
    """The diamond step: edge midpoints from their 3 or 4 neighbours at distance ``half``."""
    # midpoints of vertical edges: rows half::step, columns 0::step
    total = grid[0:-1:step, ::step] + grid[step::step, ::step]
    count = np.full(total.shape, 2.0)
    total[:, 1:] += centres
    total[:, :-1] += centres
    count[:, 1:] += 1
    count[:, :-1] += 1
    grid[half::step, ::step] = total / count + rng.normal(0.0, spread, total.shape)
    # midpoints of horizontal edges: rows 0::step, columns half::step
    total = grid[::step, 0:-1:step] + grid[::step, step::step]
    count = np.full(total.shape, 2.0)
    total[1:, :] += centres
    total[:-1, :] += centres
    count[1:, :] += 1
    count[:-1, :] += 1
    grid[::step, half::step] = total / count + rng.normal(0.0, spread, total.shape)


def fractional_brownian_motion(n, hurst=0.5, seed=None, max_bytes=None):
    """A sample path of fractional Brownian motion with Hurst exponent ``hurst`` (self-affine).

    Parameters
    ----------
    n : int
        Number of increments (>= 1).
    hurst : float
        The Hurst exponent H in (0, 1): H = 1/2 is ordinary Brownian motion, H > 1/2 gives
        persistent (smoother) paths, H < 1/2 anti-persistent (rougher) ones.
    seed : None, int or numpy.random.Generator
        Seed of ``numpy.random.default_rng``.
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (n + 1,)
        B(t_k) at t_k = k/n, k = 0 ... n, with B(0) = 0; the increments over a lag tau have
        variance tau**(2H).

    Notes
    -----
    Section 7.6.1, *statistically self-affine*: B(a t) has the same distribution as
    a**H B(t), so stretching time by a stretches heights by a**H, a different factor (for
    H != 1). The graph has dimension 2 - H.

    The increments (fractional Gaussian noise) have covariance
    :math:`\\gamma(k) = \\tfrac12(|k+1|^{2H} - 2|k|^{2H} + |k-1|^{2H})`. They are drawn exactly,
    not approximately, by the Davies-Harte method: the covariance is embedded in a circulant
    matrix of size 2n, whose eigenvalues are one FFT of its first row; an FFT of complex
    white noise weighted by their square roots has exactly that covariance. The result is
    scaled by n**-H and summed.

    Examples
    --------
    >>> b = fractional_brownian_motion(256, 0.7, seed=0)
    >>> b.shape, float(b[0])
    ((257,), 0.0)
    """
    n = as_int(n, "n", minimum=1)
    hurst = as_real(hurst, "hurst", 0.0, 1.0, low_open=True, high_open=True,
                    rule="the Hurst exponent of fractional Brownian motion lies in (0, 1)")
    check_budget(f"fractional_brownian_motion(n={n})", f"{n + 1:,} values", n * 8 * 12,
                 max_bytes)
    rng = as_generator(seed)
    lags = np.arange(n + 1, dtype=float)
    two_h = 2.0 * hurst
    covariance = 0.5 * ((lags + 1) ** two_h - 2 * lags**two_h + np.abs(lags - 1) ** two_h)
    row = np.concatenate((covariance, covariance[-2:0:-1]))
    eigenvalues = np.fft.fft(row).real
    # The embedding is non-negative definite for fGn; clip the round-off below zero.
    eigenvalues = np.clip(eigenvalues, 0.0, None)
    size = row.size
    noise = rng.standard_normal(size) + 1j * rng.standard_normal(size)
    increments = np.fft.fft(np.sqrt(eigenvalues / size) * noise)[:n].real
    path = np.empty(n + 1)
    path[0] = 0.0
    np.cumsum(increments * float(n) ** -hurst, out=path[1:])
    return path
