"""Subdivision curves: Chaikin's and Lane-Riesenfeld's corner cutting, and their limits.

Beyond the chapter. Cutting the corners of a polygon again and again gives a smooth
curve in the limit, and that limit is a uniform B-spline (section 7.5):

* :func:`chaikin`: G. Chaikin, "An algorithm for high-speed curve generation", CGIP 3
  (1974): each edge PQ gives the points ¾P + ¼Q and ¼P + ¾Q; the limit is the uniform
  quadratic B-spline of the polygon (R. Riesenfeld, "On Chaikin's algorithm", CGIP 4,
  1975);
* :func:`lane_riesenfeld`: J. Lane and R. Riesenfeld, "A theoretical development for the
  computer generation and display of piecewise polynomial surfaces", IEEE PAMI 2 (1980):
  double every point, then average neighbours ``degree`` times; the limit is the
  uniform B-spline of that degree, and one step is knot insertion at every span's middle;
* :func:`limit_bspline`: that limit, open or closed.

A closed polygon's limit is a closed (periodic) B-spline, which has its home with the
other B-splines: ``course.bspline.BSplineCurve(points, order, periodic=True)``.
"""

import numpy as np

from course._validation import as_int, as_points
from course.bspline import BSplineCurve

__all__ = ["chaikin", "lane_riesenfeld", "limit_bspline"]


def _check_closed(closed):
    if not isinstance(closed, (bool, np.bool_)):
        raise TypeError(f"closed must be True or False; got {closed!r}")
    return bool(closed)


def lane_riesenfeld(points, degree, steps, closed=False):
    """Refine a polygon ``steps`` times by doubling and averaging ``degree`` times.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        The polygon P_0 ... P_n, dim 2 or 3; at least degree + 1 points if open, three if
        closed.
    degree : int
        The degree p >= 1 of the limit B-spline (2 is Chaikin's algorithm).
    steps : int
        How many refinements, >= 0.
    closed : bool, default False
        Treat the polygon as closed (P_n joined to P_0).

    Returns
    -------
    numpy.ndarray
        The refined polygon: for an open polygon of m points, each step gives 2m - p
        points; for a closed one, 2m.

    Notes
    -----
    Lane and Riesenfeld (1980): duplicate each point, then replace the sequence by the
    midpoints of consecutive points, p times. For a uniform B-spline of degree p on the
    polygon this inserts a knot in the middle of every span, so the refined polygon
    describes the same curve (on knots half as far apart) and converges to it.
    """
    points = as_points(points, "points", min_points=2)
    degree = as_int(degree, "degree", minimum=1, rule="the limit B-spline has degree >= 1")
    steps = as_int(steps, "steps", minimum=0, rule="the number of refinements, >= 0")
    closed = _check_closed(closed)
    needed = 3 if closed else degree + 1
    if len(points) < needed:
        raise ValueError(f"points must hold at least {needed} points for a "
                         f"{'closed' if closed else 'open'} polygon of degree {degree}; "
                         f"got {len(points)}")
    for _ in range(steps):
        points = np.repeat(points, 2, axis=0)
        for _ in range(degree):
            if closed:
                points = 0.5 * (points + np.roll(points, -1, axis=0))
            else:
                points = 0.5 * (points[:-1] + points[1:])
    return points


def chaikin(points, steps, closed=False):
    """Chaikin's corner cutting: each edge PQ replaced by ¾P + ¼Q and ¼P + ¾Q, ``steps`` times.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        The polygon, at least three points.
    steps : int
        How many rounds, >= 0.
    closed : bool, default False
        Cut the corner at P_0 and P_n too (the polygon is closed).

    Returns
    -------
    numpy.ndarray
        An open polygon of m points becomes 2(m - 1), a closed one 2m.

    Notes
    -----
    Chaikin (1974); it is :func:`lane_riesenfeld` with degree 2, so its limit is the
    uniform quadratic B-spline of the polygon (Riesenfeld 1975): :func:`limit_bspline`.

    Examples
    --------
    >>> chaikin([[0, 0], [4, 0], [4, 4]], 1).tolist()
    [[1.0, 0.0], [3.0, 0.0], [4.0, 1.0], [4.0, 3.0]]
    """
    return lane_riesenfeld(points, 2, steps, closed)


def limit_bspline(points, degree, closed=False):
    """The curve that :func:`lane_riesenfeld` converges to: the uniform B-spline of ``degree``.

    Returns
    -------
    course.bspline.BSplineCurve
        ``BSplineCurve(points, order=degree + 1, knots="uniform")`` if open, and
        ``BSplineCurve(points, order=degree + 1, periodic=True)`` if closed (on the
        domain [0, n+1], one span per point of the polygon).
    """
    degree = as_int(degree, "degree", minimum=1, rule="the limit B-spline has degree >= 1")
    if _check_closed(closed):
        return BSplineCurve(points, order=degree + 1, periodic=True)
    return BSplineCurve(points, order=degree + 1, knots="uniform")
