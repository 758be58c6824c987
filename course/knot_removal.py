"""Knot removal, B-spline degree reduction and knot-vector normalisation.

Beyond the chapter; the inverses of :func:`course.bspline_algorithms.insert_knot` and
:func:`course.bspline_algorithms.elevate_degree` (*The NURBS Book*, sections 5.4 and 5.6,
algorithms A5.8 and A5.11). Insertion and elevation never change the curve; their
inverses can only when the curve allows it, so each of them bounds how far the curve
moves and refuses, with a clear error, when that is more than ``tol``.

The bound used throughout is the convex-hull one (7.5.2): two B-splines on the same knots
differ, at every λ, by at most the largest distance between corresponding control points,
because their difference is a B-spline whose blending functions are non-negative and sum
to one.
"""

import numpy as np

from course._curve_checks import curve_size
from course._validation import as_float_array, as_int
from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.bspline_algorithms import extract_bezier, insert_knot, multiplicity

__all__ = ["normalize_knots", "reduce_bezier", "reduce_degree", "remove_knot"]


def _check_bspline(curve, name="curve"):
    if not isinstance(curve, BSplineCurve):
        raise TypeError(f"{name} must be a course.bspline.BSplineCurve (knots and control "
                        f"points are what these algorithms edit); got {type(curve).__name__}")
    return curve


def _check_tol(tol, curve):
    if tol is None:
        # Round-off of the control points' size: the curve is to stay the same.
        return 1e-10 * curve_size(curve)
    if isinstance(tol, bool) or not isinstance(tol, (int, float, np.integer, np.floating)):
        raise TypeError(f"tol must be a distance (a number) or None; got {tol!r}")
    tol = float(tol)
    if np.isnan(tol) or tol < 0:
        raise ValueError(f"tol must be a non-negative distance (inf removes regardless); "
                         f"got {tol!r}")
    return tol


def _removal_matrix(order, knots, knot):
    """The matrix A of inserting ``knot`` once into the spline on ``knots`` minus one copy.

    Insertion is linear in the control points: Q = A R, found by inserting into the
    identity (each column a control point's coordinates).
    """
    coarse = np.delete(knots, int(np.nonzero(knots == knot)[0][-1]))
    n = len(coarse) - order
    matrix, refined = insert_knot(np.eye(n), order, coarse, knot)
    return matrix, coarse, refined


def remove_knot(curve, knot, times=1, tol=None):
    r"""The B-spline with ``knot`` removed ``times`` times, if the curve moves at most ``tol``.

    Parameters
    ----------
    curve : course.bspline.BSplineCurve
    knot : float
        An interior knot of the curve (strictly inside its domain).
    times : int, default 1
        How many copies to remove, at most its multiplicity.
    tol : float or None, default None
        The largest distance the curve may move, in its units. None: 1e-10 of the control
        points' size (remove only knots that are not needed); ``float("inf")``: remove
        regardless, as geomdl's ``remove_knot`` does.

    Returns
    -------
    course.bspline.BSplineCurve
        With ``times`` fewer control points and knots, and
        ``max |new(λ) - curve(λ)| <= tol``.

    Raises
    ------
    ValueError
        If ``knot`` is not an interior knot, ``times`` exceeds its multiplicity, or the
        removal would move the curve by more than ``tol`` (the message says by how much).
    TypeError
        If ``curve`` is not a B-spline curve or an argument is not a number.

    Notes
    -----
    *The NURBS Book* A5.8 solves the insertion equations Q = A R backwards from both ends
    of the affected window and checks the two solutions meet. Here the same equations are
    solved at once in the least-squares sense, R = argmin |A R - Q|, which is exact when
    the knot is removable, and the curve's change is bounded by the convex-hull
    property: the old curve is the refined one with points Q, the new one the refined one
    with points A R, so they differ by at most max_i |(A R)_i - Q_i|. Removals are done
    one copy at a time and their bounds added.

    Examples
    --------
    >>> import numpy as np
    >>> from course.bspline import BSplineCurve
    >>> c = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], order=4)
    >>> fine = c.insert_knot(0.5)
    >>> back = remove_knot(fine, 0.5)
    >>> bool(np.allclose(back.control_points, c.control_points))
    True
    """
    _check_bspline(curve)
    value = as_float_array(knot, "knot")
    if value.ndim != 0 or not np.isfinite(value):
        raise ValueError(f"knot must be one finite number; got {knot!r}")
    value = float(value)
    times = as_int(times, "times", minimum=1, rule="remove the knot at least once")
    tol = _check_tol(tol, curve)
    knots = np.asarray(curve.knots, dtype=float)
    lo, hi = curve.domain
    width = hi - lo
    near = np.abs(knots - value) <= 1e-12 * width
    if not np.any(near) or not lo < value < hi:
        raise ValueError(f"knot must be an interior knot of the curve, strictly inside its "
                         f"domain [{lo:g}, {hi:g}]; {value:g} is not one")
    value = float(knots[near][0])
    present = multiplicity(knots, value)
    if times > present:
        raise ValueError(f"times must be at most the knot's multiplicity {present}; got {times}")
    points, order = np.asarray(curve.control_points, dtype=float), curve.order
    moved = 0.0
    for _ in range(times):
        matrix, knots, _ = _removal_matrix(order, knots, value)
        reduced, *_ = np.linalg.lstsq(matrix, points, rcond=None)
        moved += float(np.linalg.norm(matrix @ reduced - points, axis=1).max())
        points = reduced
    if moved > tol:
        raise ValueError(f"knot {value:g} cannot be removed {times} time(s) within tol = "
                         f"{tol:g}: the curve would move by up to {moved:g}")
    return BSplineCurve(points, order=order, knots=knots)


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
    fixed lets reduced pieces of a B-spline still join (*The NURBS Book* section 5.6
    reduces each Bézier segment with the ends kept and bounds the error in the same way).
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


def reduce_degree(curve, tol=None):
    """The B-spline of one degree less within ``tol`` of ``curve``, with its interior knots.

    Parameters
    ----------
    curve : course.bspline.BSplineCurve
        A clamped B-spline of degree p >= 2.
    tol : float or None, default None
        The largest distance allowed between the two curves (None: round-off, so only a
        curve that truly is of degree p - 1 is reduced; inf: reduce regardless).

    Returns
    -------
    course.bspline.BSplineCurve
        Of order d - 1, on the same domain, each interior knot with its old multiplicity
        (so the continuity at it drops by one, as degree reduction must).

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
    (:func:`remove_knot`, A5.8). The bounds of the two steps are added.
    """
    _check_bspline(curve)
    tol = _check_tol(tol, curve)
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
    return joined


def _removal_bound(before, after):
    """The convex-hull bound of the change made by removing knots (refine ``after`` back)."""
    from course.bspline_algorithms import refine_knots

    missing = []
    old = list(after.knots)
    for value in np.unique(before.knots):
        missing += [value] * (multiplicity(before.knots, value) - multiplicity(after.knots, value))
    refined, _ = refine_knots(after.control_points, after.order, np.asarray(old), missing)
    return float(np.linalg.norm(refined - before.control_points, axis=1).max())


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
    lo, hi = curve.domain
    knots = (np.asarray(curve.knots, dtype=float) - lo) / (hi - lo)
    return BSplineCurve(curve.control_points, order=curve.order, knots=knots)
