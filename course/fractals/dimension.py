"""Measuring fractals: similarity dimension and box-counting dimension (section 7.6).

A fractal's dimension says how its amount of detail grows as one zooms in. For an exactly
self-similar set made of N copies scaled by s it is log N / log(1/s); for anything else
(a point cloud, an image) it is estimated by counting the boxes of side eps that the set
touches: N(eps) ~ eps**-D, so D is the slope of log N(eps) against log(1/eps).
"""

import itertools
import math
from typing import NamedTuple

import numpy as np

from course._validation import as_float_array, check_finite
from course.fractals._checks import as_real


def similarity_dimension(n_copies, scale):
    """The similarity dimension log N / log(1/s) of a set made of N copies scaled by s.

    Parameters
    ----------
    n_copies : float
        N >= 1, the number of copies of the whole in the set.
    scale : float
        s in (0, 1), the scale factor of each copy.

    Returns
    -------
    float

    Notes
    -----
    Section 7.6: self-similarity made quantitative. A line is 2 copies at scale 1/2
    (dimension 1), a square 4 copies at scale 1/2 (dimension 2); the Koch curve is 4 copies at
    scale 1/3, so its dimension log 4 / log 3 lies between those of a line and a plane.

    Examples
    --------
    >>> round(similarity_dimension(4, 1 / 3), 4)
    1.2619
    """
    n_copies = as_real(n_copies, "n_copies", 1.0, rule="a set holds at least one copy of itself")
    scale = as_real(scale, "scale", 0.0, 1.0, low_open=True, high_open=True,
                    rule="each copy is a shrunken copy of the whole")
    return math.log(n_copies) / math.log(1.0 / scale)


class BoxCounting(NamedTuple):
    """The result of :func:`box_counting_dimension`: the estimate and the data it was fitted to.

    Attributes
    ----------
    dimension : float
        The fitted slope, the box-counting dimension estimate.
    scales : numpy.ndarray
        The box sides eps, as fractions of the set's (or image's) side.
    counts : numpy.ndarray
        N(eps), the number of boxes that contain part of the set.
    log_inverse_scale, log_count : numpy.ndarray
        log(1/eps) and log N(eps): plot one against the other to see the fit.
    slope, intercept : float
        The least-squares line log N = slope * log(1/eps) + intercept.
    """

    dimension: float
    scales: np.ndarray
    counts: np.ndarray
    log_inverse_scale: np.ndarray
    log_count: np.ndarray
    slope: float
    intercept: float


def box_counting_dimension(points_or_mask, scales=None):
    """Estimate the box-counting dimension of a point set or of a binary image.

    Parameters
    ----------
    points_or_mask : array_like
        Either points as rows, shape (m, dim) with dim 1, 2 or 3 (float or int), or a 2-D
        boolean image whose True pixels are the set.
    scales : array_like, optional
        Box sides eps in (0, 1], as fractions of the side of the set's bounding square (points)
        or of the image's longer side (mask; rounded to whole pixels). At least two distinct
        values. By default, powers of 1/2 from 1/8 down to the finest side at which the boxes
        still hold eight points each on average (points), or from one pixel up to a quarter
        of the image (mask).

    Returns
    -------
    BoxCounting
        ``dimension`` and the fitted log-log data.

    Notes
    -----
    Section 7.6: the box-counting dimension is :math:`D = \\lim_{\\varepsilon \\to 0}
    \\log N(\\varepsilon) / \\log(1/\\varepsilon)`. A finite sample only has a range of scales
    where this holds (coarser, and every box is full; finer, and the sample's gaps show), so
    the slope is fitted over that range. For points, the distinct box indices
    floor((p - p_min)/eps) are counted, averaged over grids shifted by half a box; for an
    image, each box is a block of pixels that is counted when any of its pixels is set.

    Examples
    --------
    >>> t = np.linspace(0, 1, 20_000)
    >>> round(box_counting_dimension(np.column_stack((t, t))).dimension, 2)
    1.0
    """
    array = np.asarray(points_or_mask) if not isinstance(points_or_mask, (str, bytes)) else None
    if array is not None and array.dtype == bool:
        return _box_count_mask(array, scales)
    points = as_float_array(points_or_mask, "points_or_mask")
    if points.ndim == 1:
        points = points[:, None]
    if points.ndim != 2 or points.shape[1] not in (1, 2, 3):
        raise ValueError(
            "points_or_mask must be points as rows, shape (m, dim) with dim 1, 2 or 3, or a "
            f"2-D boolean image; got shape {points.shape}"
        )
    check_finite(points, "points_or_mask")
    if points.shape[0] < 2:
        raise ValueError("points_or_mask needs at least 2 points to measure")
    low = points.min(axis=0)
    side = float((points.max(axis=0) - low).max())
    if side == 0:
        raise ValueError("points_or_mask holds a single repeated point: it has no extent")
    unit = (points - low) / side
    if scales is None:
        # Sides 1/8, 1/16, ... while the boxes still hold about 8 points on average (finer,
        # and the gaps between sample points would be counted as gaps in the set).
        scales, counts = [], []
        for k in range(3, max(5, int(math.log2(points.shape[0])) + 1)):
            count = _count_boxes(unit, 0.5**k)
            if len(counts) >= 2 and count * 8 > points.shape[0]:
                break
            scales.append(0.5**k)
            counts.append(count)
        return _fit(np.array(scales), np.array(counts))
    scales = _as_scales(scales)
    return _fit(scales, np.array([_count_boxes(unit, eps) for eps in scales]))


def _count_boxes(unit, eps):
    """Boxes of side eps that the points (scaled into the unit cube) fall in.

    The count is averaged over the 2**dim grids shifted by 0 or half a box along each axis:
    one grid alone over-counts or under-counts by where its lines happen to fall, which makes
    the log-log points zig-zag (badly so for the Koch curve's base-3 structure). The grids
    wrap around the unit cube (indices modulo the boxes per side), so that a shifted grid
    still has exactly 1/eps boxes per side and a filled square still counts 1/eps**2.
    """
    per_side = max(1, int(round(1.0 / eps)))
    dim = unit.shape[1]
    total = 0
    for shift in itertools.product((0.0, 0.5), repeat=dim):
        boxes = np.floor(unit / eps + np.array(shift)).astype(np.int64) % per_side
        code = boxes[:, 0]
        for column in range(1, dim):
            code = code * per_side + boxes[:, column]
        code = np.sort(code)  # sorting and counting steps is faster than numpy.unique here
        total += 1 + np.count_nonzero(code[1:] != code[:-1])
    return total / 2**dim


def _box_count_mask(mask, scales):
    if mask.ndim != 2 or mask.size == 0:
        raise ValueError(f"a boolean points_or_mask must be a 2-D image, got shape {mask.shape}")
    if not mask.any():
        raise ValueError("points_or_mask is an empty image: no pixel is set")
    longest = max(mask.shape)
    if scales is None:
        sizes = 2 ** np.arange(0, max(2, int(math.log2(longest)) - 1))
        scales = sizes / longest
    scales = _as_scales(scales)
    sizes = np.unique(np.maximum(1, np.rint(scales * longest).astype(int)))
    if sizes.size < 2:
        raise ValueError("scales must give at least two different box sizes in whole pixels")
    counts = []
    for size in sizes:
        rows = -(-mask.shape[0] // size) * size
        cols = -(-mask.shape[1] // size) * size
        padded = np.zeros((rows, cols), dtype=bool)
        padded[: mask.shape[0], : mask.shape[1]] = mask
        blocks = padded.reshape(rows // size, size, cols // size, size).any(axis=(1, 3))
        counts.append(int(np.count_nonzero(blocks)))
    return _fit(sizes / longest, np.array(counts))


def _as_scales(scales):
    scales = as_float_array(scales, "scales").reshape(-1)
    check_finite(scales, "scales")
    if np.any(scales <= 0) or np.any(scales > 1):
        raise ValueError("scales must lie in (0, 1]: box sides as fractions of the set's side")
    scales = np.unique(scales)[::-1]
    if scales.size < 2:
        raise ValueError("scales needs at least two different box sides to fit a slope")
    return scales


def _fit(scales, counts):
    x = np.log(1.0 / scales)
    y = np.log(counts.astype(float))
    slope, intercept = np.polyfit(x, y, 1)
    return BoxCounting(float(slope), scales, counts, x, y, float(slope), float(intercept))
