"""B-spline degree reduction and knot-vector normalisation.

Beyond the chapter; the inverse of :func:`course.bspline_algorithms.elevate_degree`
(*The NURBS Book*, section 5.6, algorithm A5.11). Elevation never changes the curve;
reduction can only when the curve allows it, so it bounds how far the curve moves and
refuses, with a clear error, when that is more than ``tol``. Its last step removes knots
with :func:`course.bspline_algorithms.remove_knot` (A5.8), the inverse of knot insertion,
whose home is with the other knot algorithms.

The bound used throughout is the convex-hull one (7.5.2): two B-splines on the same knots
differ, at every λ, by at most the largest distance between corresponding control points,
because their difference is a B-spline whose blending functions are non-negative and sum
to one.
"""

import numpy as np

from course._validation import as_float_array, as_int, check_finite
from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.bspline_algorithms import (
    distance_tolerance,
    extract_bezier,
    multiplicity,
    refine_knots,
    remove_knot,
)

__all__ = ["normalize_knot_vector", "normalize_knots", "reduce_bezier", "reduce_degree"]


def _check_bspline(curve, name="curve"):
    if not isinstance(curve, BSplineCurve):
        raise TypeError(f"{name} must be a course.bspline.BSplineCurve (knots and control "
                        f"points are what these algorithms edit); got {type(curve).__name__}")
    return curve


def reduce_bezier(control):
    r"""A Bézier curve of one degree less with the same end points, and its error bound.

    Parameters
    ----------
    control : array_like, shape (n+1, dim)
        The points of a Bézier curve of degree n >= 2.

    Returns
    -------
    points : numpy.ndarray, shape (n, dim)
        R_0 = P_0, R_{n-1} = P_n, and the inner points nearest (least squares) to making
        the elevation of R equal P.
    bound : float
        max_i |(E R)_i - P_i|, an upper bound of the distance between the two curves
        (convex hull of the difference in degree n).

    Notes
    -----
    The elevation matrix E of :meth:`course.bezier.BezierCurve.elevate`; keeping the ends
    fixed lets reduced pieces of a B-spline still join. *The NURBS Book* (section 5.6, eqs.
    5.41-5.46) keeps the ends too, but finds the inner points by two sweeps from the ends
    and bounds the error by the gap where the sweeps meet; here they are the least-squares
    fit of E R = P, and the bound is the convex-hull one of the difference E R - P, a
    Bézier curve of degree n (7.4): both bound the true distance from above, and both are
    0 exactly when P is an elevated curve.
    """
    points = BezierCurve(control).control_points
    n = len(points) - 1
    if n < 2:
        raise ValueError(f"control must describe a curve of degree at least 2 to lower it "
                         f"while keeping both ends; got degree {n}")
    i = np.arange(n + 1)
    elevation = np.zeros((n + 1, n))
    elevation[i[1:], i[1:] - 1] = i[1:] / n
    elevation[i[:-1], i[:-1]] = 1.0 - i[:-1] / n
    reduced = np.empty((n, points.shape[1]))
    reduced[0], reduced[-1] = points[0], points[-1]
    if n > 2:
        rhs = points - np.outer(elevation[:, 0], points[0]) - np.outer(elevation[:, -1], points[-1])
        reduced[1:-1], *_ = np.linalg.lstsq(elevation[:, 1:-1], rhs, rcond=None)
    bound = float(np.linalg.norm(elevation @ reduced - points, axis=1).max())
    return reduced, bound


def reduce_degree(curve, tol=None, *, with_bound=False):
    """The B-spline of one degree less within ``tol`` of ``curve``, with its interior knots.

    Parameters
    ----------
    curve : course.bspline.BSplineCurve
        A clamped B-spline of degree p >= 2.
    tol : float or None, default None
        The largest distance allowed between the two curves (None: round-off, so only a
        curve that truly is of degree p - 1 is reduced; inf: reduce regardless).
    with_bound : bool, default False
        Also return the error bound.

    Returns
    -------
    course.bspline.BSplineCurve
        Of order d - 1, on the same domain, each interior knot with its old multiplicity
        (so the continuity at it drops by one, as degree reduction must).
    bound : float
        Only with ``with_bound``: an upper bound of max_λ |new(λ) - curve(λ)|, the sum of
        the Bézier pieces' largest bound and the knot removals' bounds (below).

    Raises
    ------
    ValueError
        If the degree is below 2, the knots are not clamped, or the bound of the change is
        above ``tol`` (the message gives it).
    TypeError
        If ``curve`` is not a B-spline curve.

    Notes
    -----
    The steps of *The NURBS Book* A5.11: extract the Bézier segments (A5.6), reduce each
    with its ends kept (:func:`reduce_bezier`), join them with interior knots of
    multiplicity p - 1 (C0), then remove each interior knot down to its old multiplicity
    (:func:`course.bspline_algorithms.remove_knot`, A5.8). The bounds of the two steps are added.
    """
    _check_bspline(curve)
    if not isinstance(with_bound, (bool, np.bool_)):
        raise TypeError(f"with_bound must be True or False; got {with_bound!r}")
    tol = distance_tolerance(tol, curve.control_points)
    order = curve.order
    if order < 3:
        raise ValueError(f"curve must have degree at least 2 to reduce it; got degree "
                         f"{order - 1}")
    knots = np.asarray(curve.knots, dtype=float)
    lo, hi = curve.domain
    if multiplicity(knots, lo) != order or multiplicity(knots, hi) != order:
        raise ValueError("curve must be clamped (its end knots repeated d times); "
                         "course.bspline_algorithms.clamp rewrites it so")
    breaks, pieces = extract_bezier(curve.control_points, order, knots)
    reduced, bounds = zip(*(reduce_bezier(piece) for piece in pieces), strict=True)
    degree = order - 2
    points = [reduced[0]] + [piece[1:] for piece in reduced[1:]]
    points = np.concatenate(points)
    inner = breaks[1:-1]
    new_knots = np.concatenate([[lo] * (degree + 1), np.repeat(inner, degree),
                                [hi] * (degree + 1)])
    joined = BSplineCurve(points, order=order - 1, knots=new_knots)
    moved = max(bounds)
    for value in inner:
        extra = degree - multiplicity(knots, value)
        if extra > 0:
            before = joined
            joined = remove_knot(joined, value, extra, tol=np.inf)
            moved += _removal_bound(before, joined)
    if moved > tol:
        raise ValueError(f"curve cannot be reduced to degree {degree} within tol = {tol:g}: "
                         f"it would move by up to {moved:g}")
    return (joined, moved) if with_bound else joined


def _removal_bound(before, after):
    """The convex-hull bound of the change made by removing knots (refine ``after`` back)."""
    missing = []
    old = list(after.knots)
    for value in np.unique(before.knots):
        missing += [value] * (multiplicity(before.knots, value) - multiplicity(after.knots, value))
    refined, _ = refine_knots(after.control_points, after.order, np.asarray(old), missing)
    return float(np.linalg.norm(refined - before.control_points, axis=1).max())


def normalize_knot_vector(knots, order=None):
    """A knot vector mapped linearly onto [0, 1].

    Parameters
    ----------
    knots : array_like, shape (m+1,)
        Non-decreasing, finite.
    order : int, optional
        d. Given, the curve's domain [λ_{d-1}, λ_{n+1}] goes to [0, 1] (as
        :func:`normalize_knots` does, so knots outside it fall below 0 or above 1);
        without it the whole vector, λ_0 to λ_m, does (geomdl's ``knotvector.normalize``).
        The two agree on a clamped vector.

    Returns
    -------
    numpy.ndarray, shape (m+1,)
        (λ_i - a) / (b - a) for the interval [a, b] that is mapped; every span keeps its
        share of the whole, so a curve on the new knots is the old one reparametrised by
        λ = a + u (b - a).

    Raises
    ------
    ValueError
        If the knots decrease somewhere, are not finite, or the interval mapped has zero
        width; if ``order`` leaves fewer than two knots on each side of the domain.
    TypeError
        If ``knots`` is not numeric or ``order`` not an integer.
    """
    knots = check_finite(as_float_array(knots, "knots"), "knots")
    if knots.ndim != 1 or knots.size < 2:
        raise ValueError(f"knots must be a 1-D knot vector λ_0 ... λ_m with at least two "
                         f"knots; got shape {knots.shape}")
    if np.any(np.diff(knots) < 0):
        raise ValueError("knots must be non-decreasing (λ_i <= λ_{i+1}, section 7.5.1)")
    if order is None:
        lo, hi = knots[0], knots[-1]
    else:
        order = as_int(order, "order", minimum=1, maximum=knots.size // 2,
                       rule="order d with at least 2d knots (n+1 >= d control points)")
        lo, hi = knots[order - 1], knots[knots.size - order]
    if not lo < hi:
        raise ValueError(f"knots span an interval of zero width [{lo:g}, {hi:g}]: there is "
                         f"nothing to map onto [0, 1]")
    return (knots - lo) / (hi - lo)


def normalize_knots(curve):
    """The same curve on knots mapped linearly so that its domain is [0, 1].

    Parameters
    ----------
    curve : course.bspline.BSplineCurve

    Returns
    -------
    course.bspline.BSplineCurve
        Knots (λ - λ_lo) / (λ_hi - λ_lo), same control points: new(u) = curve(λ_lo + u
        (λ_hi - λ_lo)), and derivatives scaled by (λ_hi - λ_lo)^nu.
    """
    _check_bspline(curve)
    knots = normalize_knot_vector(curve.knots, curve.order)
    return BSplineCurve(curve.control_points, order=curve.order, knots=knots)
