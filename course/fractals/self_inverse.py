"""Invariant, self-inverse fractals (section 7.6.1): inversion in circles, the Apollonian gasket.

Inversion in the circle with centre c and radius R sends a point p != c to the point p' on the
ray from c through p with |p - c| |p' - c| = R**2. It is a non-linear map (the chapter's
second kind of invariant fractal), it is its own inverse, it fixes the circle itself, and it
maps circles not through c to circles. A *self-inverse* fractal is a set mapped onto itself by
a family of such inversions; the Apollonian gasket is the classic one.
"""

import numpy as np

from course._validation import as_float_array, check_finite
from course.fractals._checks import (
    as_depth,
    as_point2,
    as_real,
    check_budget,
    count_text,
    power,
)


def invert_in_circle(points, center=(0.0, 0.0), radius=1.0):
    """Invert points in a circle: p -> c + R**2 (p - c) / |p - c|**2.

    Parameters
    ----------
    points : array_like, shape (m, 2) or (2,)
        Points as rows (or one point).
    center : (float, float)
        Centre c of the circle of inversion.
    radius : float
        Its radius R > 0.

    Returns
    -------
    numpy.ndarray
        The images, with the shape of ``points``.

    Raises
    ------
    ValueError
        If a point is the centre (its image is the point at infinity), or for NaN, a wrong
        shape or a radius <= 0.

    Notes
    -----
    Section 7.6.1, *self-inverse* fractals are built from this map. Applying it twice gives
    the identity; points on the circle stay put, points inside go outside and vice versa.

    Examples
    --------
    >>> invert_in_circle([[2.0, 0.0], [0.0, 0.5]]).tolist()
    [[0.5, 0.0], [0.0, 2.0]]
    """
    array = as_float_array(points, "points")
    if array.shape[-1:] != (2,) or array.ndim not in (1, 2):
        raise ValueError(f"points must have shape (m, 2) or (2,), got shape {array.shape}")
    check_finite(array, "points")
    center = as_point2(center, "center")
    radius = as_real(radius, "radius", 0.0, low_open=True, rule="the circle of inversion")
    offset = array - center
    squared = np.sum(offset * offset, axis=-1, keepdims=True)
    if np.any(squared == 0):
        raise ValueError("points must not contain the centre of inversion: it maps to infinity")
    return center + radius * radius * offset / squared


def invert_circles(circles, center=(0.0, 0.0), radius=1.0):
    """Invert whole circles ``(x, y, r)`` in a circle; each image is again a circle.

    Parameters
    ----------
    circles : array_like, shape (m, 3) or (3,)
        Circles as rows (x, y, r) with r > 0; none may pass through ``center``.
    center, radius
        The circle of inversion, as in :func:`invert_in_circle`.

    Returns
    -------
    numpy.ndarray
        The image circles, shape of ``circles``.

    Notes
    -----
    With d the distance from the centre of inversion to the circle's centre, the two points of
    the circle on that line, at distances d - r and d + r, go to distances R**2/(d - r) and
    R**2/(d + r). Their midpoint and half-distance give the image:
    centre c + s (p - c) and radius |s| r, with s = R**2 / (d**2 - r**2).

    Examples
    --------
    >>> invert_circles([3.0, 0.0, 1.0]).tolist()  # the circle through 2 and 4 -> through 1/2, 1/4
    [0.375, 0.0, 0.125]
    """
    array = as_float_array(circles, "circles")
    if array.shape[-1:] != (3,) or array.ndim not in (1, 2):
        raise ValueError(
            f"circles must have shape (m, 3) or (3,), rows (x, y, r); got {array.shape}"
        )
    check_finite(array, "circles")
    if np.any(array[..., 2] <= 0):
        raise ValueError("circles must have positive radii r (rows are (x, y, r))")
    center = as_point2(center, "center")
    radius = as_real(radius, "radius", 0.0, low_open=True, rule="the circle of inversion")
    return _invert_circles(array, center, radius)


def _invert_circles(circles, center, radius):
    offset = circles[..., :2] - center
    r = circles[..., 2]
    gap = np.sum(offset * offset, axis=-1) - r * r
    if np.any(np.abs(gap) <= 1e-14 * np.maximum(r * r, 1.0)):
        raise ValueError("circles must not pass through the centre of inversion (the image "
                         "would be a straight line)")
    scale = radius * radius / gap
    out = np.empty_like(circles)
    out[..., :2] = center + scale[..., None] * offset
    out[..., 2] = np.abs(scale) * r
    return out


def _circle_through(p, q, s):
    """The circle (x, y, r) through three points (the circumcircle of a triangle)."""
    a = np.array([q - p, s - p])
    rhs = 0.5 * np.array([np.dot(q, q) - np.dot(p, p), np.dot(s, s) - np.dot(p, p)])
    centre = np.linalg.solve(a, rhs)
    return np.array([centre[0], centre[1], np.hypot(*(p - centre))])


def _base_circles():
    """The unit circle and three equal circles inside it, all four mutually tangent.

    Returns the circles (x, y, r) and their signed curvatures (the enclosing one negative).
    """
    r = 2.0 * np.sqrt(3.0) - 3.0  # three equal circles of radius r fit in the unit circle
    angles = np.pi / 2.0 + 2.0 * np.pi * np.arange(3) / 3.0
    inner = np.column_stack(((1 - r) * np.cos(angles), (1 - r) * np.sin(angles), np.full(3, r)))
    circles = np.vstack(([0.0, 0.0, 1.0], inner))
    curvatures = np.array([-1.0, 1 / r, 1 / r, 1 / r])
    return circles, curvatures


def apollonian_generators():
    """The four circles whose inversions generate the Apollonian gasket, as rows (x, y, R).

    Returns
    -------
    numpy.ndarray, shape (4, 3)
        Row i is the circle through the three points where the base circles other than
        circle i touch each other. It meets those three at right angles, so inversion in it
        keeps them and swaps base circle i with the other circle tangent to all three.
    """
    circles, curvatures = _base_circles()
    generators = np.empty((4, 3))
    for i in range(4):
        others = [j for j in range(4) if j != i]
        touch = []
        for m in range(3):
            for n in range(m + 1, 3):
                a, b = others[m], others[n]
                # the tangency point of two touching circles, weighted by signed curvature
                touch.append((curvatures[a] * circles[a, :2] + curvatures[b] * circles[b, :2])
                             / (curvatures[a] + curvatures[b]))
        generators[i] = _circle_through(*touch)
    return generators


def apollonian_gasket(depth, max_bytes=None):
    """Circles of the Apollonian gasket, generated by repeated inversions (self-inverse).

    Parameters
    ----------
    depth : int
        Length of the longest word of inversions applied (>= 0; depth 0 is the four base
        circles).
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (2 * 3**depth + 2, 3)
        Circles as rows (x, y, r). Row 0 is the enclosing unit circle, rows 1-3 the three
        equal circles inside it; then 4 circles made by one inversion, 12 by two, 36 by
        three, ... (4 * 3**(k-1) new circles at step k).

    Notes
    -----
    Section 7.6.1, *invariant, self-inverse*: take four mutually tangent circles and, for each
    of them, the circle of :func:`apollonian_generators` that crosses the other three at
    right angles. Inverting in generator i keeps the three and replaces circle i by the other
    circle tangent to them, filling a curvilinear triangle gap. Applying the four inversions
    over and over (never the same one twice in a row, since an inversion undoes itself)
    fills every gap with ever smaller circles. The limit set (the closure of all the circles)
    is mapped onto itself by each of the four inversions; its dimension is about 1.3057.

    Each step inverts all the newest circles at once, one vectorised call per generator.

    Examples
    --------
    >>> gasket = apollonian_gasket(1)
    >>> gasket.shape, round(float(gasket[4, 2]), 6)  # the circle in the middle gap
    ((8, 3), 0.071797)
    """
    depth = as_depth(depth)
    count = 2 * power(3, depth) + 2
    check_budget(f"apollonian_gasket(depth={depth})",
                 f"{count_text(count, f'2*3**{depth} + 2')} circles", count * 24 * 3, max_bytes)
    circles, _ = _base_circles()
    generators = apollonian_generators()
    levels = [circles]
    newest = circles
    last = np.arange(4)  # circle i of the base is the one generator i moves
    for _ in range(depth):
        made, made_by = [], []
        for g in range(4):
            # a base circle j != g is kept by generator g, and undoing the previous step is
            # no progress: only the circles whose last generator differs are inverted
            chosen = newest[last != g] if len(levels) > 1 else newest[last == g]
            made.append(_invert_circles(chosen, generators[g, :2], generators[g, 2]))
            made_by.append(np.full(chosen.shape[0], g))
        newest = np.concatenate(made)
        last = np.concatenate(made_by)
        levels.append(newest)
    return np.concatenate(levels)
