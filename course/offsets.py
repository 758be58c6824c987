"""Offset curves: a plane curve moved a constant distance along its normal.

Beyond the chapter. The offset (parallel) curve O(λ) = P(λ) + d N(λ), with N the unit
normal, is the path of a milling cutter's centre or the edge of a stroked line. It is
not a polynomial (nor a rational) curve even when P is: |P'| is a square root. So it is
approximated, here by a cubic B-spline interpolating it, refined until it lies within a
tolerance of the true offset (Pomax, *A Primer on Bézier Curves*, "Curve offsetting";
G. Elber, I.-K. Lee and M.-S. Kim, "Comparing offset curve approximation methods", IEEE
CG&A 17(3), 1997, which surveys this interpolation approach among others).

With the left normal N (the unit tangent T turned by +90°) and the signed curvature κ
(positive where the curve turns left, :func:`course.geometry.curvature`), the Frenet
equation N' = -κ |P'| T gives

.. math::

    O'(λ) = P'(λ) + d N'(λ) = |P'(λ)| (1 - d κ(λ)) T(λ),

so the offset runs parallel to the curve while d κ < 1 and turns back, with a cusp,
where d κ = 1: where the distance reaches the radius of curvature 1/κ on the side the
offset goes to. :func:`offset` refuses those distances.
"""

import itertools

import numpy as np

from course._curve_checks import check_curve, curve_size
from course.fitting import interpolate_bspline

__all__ = ["offset", "offset_points"]

#: Samples per piece at which the cusp condition and the approximation error are checked.
_CHECK = 257


def _check_plane(curve):
    check_curve(curve)
    if curve.dim != 2:
        raise ValueError(f"curve must be a plane curve (dim 2) to be offset along its normal; "
                         f"got dim {curve.dim}")


def _number(value, name, rule):
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a number ({rule}); got {value!r}")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite ({rule}); got {value!r}")
    return value


def offset_points(curve, distance, lam):
    """The exact offset O(λ) = P(λ) + d N(λ) at checked parameters ``lam`` (1-D array).

    N is the left unit normal (-y', x') / |P'|; a positive distance goes to the left of
    the direction of travel.
    """
    _check_plane(curve)
    distance = _number(distance, "distance", "the signed distance along the left normal")
    lo, hi = curve.domain
    lam = np.clip(np.asarray(lam, dtype=float).ravel(), lo, hi)
    point, tangent = curve.evaluate_checked(lam, 0), curve.evaluate_checked(lam, 1)
    speed = np.linalg.norm(tangent, axis=1)
    if np.any(speed <= 1e-14 * curve_size(curve) / (hi - lo)):
        where = lam[np.argmax(speed <= 1e-14 * curve_size(curve) / (hi - lo))]
        raise ValueError(f"curve: the tangent vanishes at lam = {where:g}, so the normal and "
                         "the offset are not defined there")
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]]) / speed[:, None]
    return point + distance * normal


def _samples(breaks, per_piece):
    return np.unique(np.concatenate([np.linspace(a, b, per_piece + 1)
                                     for a, b in itertools.pairwise(breaks)]))


def offset(curve, distance, tol):
    """A cubic B-spline within ``tol`` of the offset of a plane curve at ``distance``.

    Parameters
    ----------
    curve : course.curve.Curve
        A plane curve (dim 2) whose tangent never vanishes and turns continuously.
    distance : float
        The signed distance d: positive to the left of the direction of travel (the side
        of the left normal), negative to the right.
    tol : float
        The largest distance allowed between the B-spline B(λ) and the true offset O(λ),
        at the same parameter, in the curve's units (so the curves are at least this
        close as sets too).

    Returns
    -------
    course.bspline.BSplineCurve
        A cubic B-spline on the curve's domain with |B(λ) - O(λ)| <= tol at 257 samples
        per piece and at the quarter points of every interpolation step.

    Raises
    ------
    ValueError
        If the curve is not plane, its tangent vanishes or jumps in direction at a break
        (the offset would have a gap), the offset cusps (d κ(λ) >= 1 somewhere: the
        distance reaches the radius of curvature 1/κ on that side), ``tol`` is not
        positive, or 2^14 samples per piece are not enough.
    TypeError
        If ``curve`` is not a course curve, or ``distance`` or ``tol`` not a number.

    Notes
    -----
    Interpolation at parameters (*The NURBS Book* A9.1, :func:`course.fitting.\
interpolate_bspline`) at 8, 16, 32, ... equal steps per piece, the curve's breaks among
    them, until the sampled error is within ``tol``. The interpolation error of a cubic
    spline falls as h⁴, so each doubling divides it by about 16. The cusp test samples
    d κ at the check parameters; a cusp narrower than their spacing can be missed.

    Examples
    --------
    >>> from course.nurbs import circle
    >>> ring = offset(circle([0.0, 0.0], 2.0), -0.5, 1e-6)   # outward: 2.5
    >>> bool(abs(np.linalg.norm(ring(0.3)) - 2.5) < 1e-6)
    True
    """
    _check_plane(curve)
    distance = _number(distance, "distance", "the signed distance along the left normal")
    tol = _number(tol, "tol", "the largest distance from the true offset")
    if tol <= 0:
        raise ValueError(f"tol must be positive; got {tol!r}")
    breaks = np.asarray(curve.breaks, dtype=float)
    lo, hi = curve.domain
    if len(breaks) > 2:
        inside = breaks[1:-1]
        width = 1e-9 * (hi - lo)
        left = curve(inside - width, 1)
        right = curve(inside + width, 1)
        turn = np.abs(np.cross(np.column_stack([left, np.zeros(len(left))]),
                               np.column_stack([right, np.zeros(len(right))]))[:, 2])
        turn /= np.linalg.norm(left, axis=1) * np.linalg.norm(right, axis=1)
        if np.any(turn > 1e-6):
            where = inside[np.argmax(turn > 1e-6)]
            raise ValueError(f"curve: the tangent turns at the break lam = {where:g} (a "
                             "corner), so its offset has a gap there and is not one curve")
    check = _samples(breaks, _CHECK)
    offset_points(curve, distance, check)  # refuses a vanishing tangent before κ divides by it
    d1, d2 = curve.evaluate_checked(check, 1), curve.evaluate_checked(check, 2)
    kappa = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3
    if np.any(distance * kappa >= 1.0):
        where = check[np.argmax(distance * kappa >= 1.0)]
        raise ValueError(f"distance: {distance:g} reaches the radius of curvature "
                         f"{1 / abs(kappa[np.argmax(distance * kappa >= 1.0)]):g} at lam = "
                         f"{where:g}, so the offset cusps there (d κ >= 1)")
    per_piece = 8
    while per_piece <= 1 << 14:
        params = _samples(breaks, per_piece)
        spline = interpolate_bspline(offset_points(curve, distance, params), order=4,
                                     params=params)
        # The error of an interpolating cubic is a bump between each two nodes, largest
        # near the middle: check the quarter and middle points of every step as well.
        steps = np.diff(params)[:, None] * np.array([0.25, 0.5, 0.75])
        at = np.unique(np.concatenate([check, (params[:-1, None] + steps).ravel()]))
        error = np.linalg.norm(spline.evaluate_checked(at, 0) -
                               offset_points(curve, distance, at), axis=1).max()
        if error <= tol:
            return spline
        per_piece *= 2
    raise ValueError(f"tol: {tol:g} was not reached with 2^14 samples per piece; the offset "
                     "is nearly cusped or tol is below round-off")
