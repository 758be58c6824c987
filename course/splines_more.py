"""Catmull-Rom <-> Bézier conversions and circular arcs by cubics.

Beyond the chapter, built on the Hermite form of 7.3.2 (eq. 7.10) and the Bézier form of
7.4:

* :func:`catmull_rom_to_bezier`, :func:`bezier_to_catmull_rom`: the same cubic in both
  forms (Pomax, *A Primer on Bézier Curves*, "Bézier curves and Catmull-Rom curves");
* :func:`arc_cubic`, :func:`arc_cubic_error`: a circular arc by cubic Bézier curves with
  the error bound of T. Dokken et al. and M. Goldapp, "Approximation of circular arcs by
  cubic polynomials", CAGD 8(3), 1991 (Pomax, "Circles and cubic Bézier curves").

The other splines of this family have their homes with the curve classes they build:
Hermite splines on uneven knots are ``course.hermite.HermiteSpline(points, tangents,
knots=...)``; the uniform, centripetal and chordal Catmull-Rom splines are
``course.hermite.catmull_rom(points, alpha)``; the Kochanek-Bartels spline is
``course.hermite.kochanek_bartels``; and a curve continued past its domain is
``curve(lam, extrapolate=True)`` (:meth:`course.curve.Curve.__call__`).
"""

import itertools
import numbers

import numpy as np

from course._validation import as_float_array, as_points, check_finite
from course.bezier import BezierCurve
from course.hermite import cardinal_tangents
from course.intersections import piecewise_from_bezier

__all__ = ["arc_cubic", "arc_cubic_error", "bezier_to_catmull_rom", "catmull_rom_to_bezier"]


def _real(value, name):
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number; got {value!r}")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite; got {value!r}")
    return value


# ------------------------------------------------------------ Catmull-Rom <-> Bézier


def catmull_rom_to_bezier(points):
    """The Bézier points of each segment of the uniform Catmull-Rom spline through ``points``.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)

    Returns
    -------
    numpy.ndarray, shape (n, 4, dim)
        Segment k is the cubic Bézier curve (P_k, P_k + T_k/3, P_{k+1} - T_{k+1}/3, P_{k+1})
        with the tangents of :func:`course.hermite.cardinal_tangents` (t = 0), the same
        curve as :func:`course.hermite.catmull_rom` on [k, k+1].

    Notes
    -----
    A cubic Bézier curve has P'(0) = 3(B_1 - B_0) and P'(1) = 3(B_3 - B_2) (eq. 7.14), so
    a Hermite segment's inner Bézier points are its ends moved by a third of its tangents
    (Pomax, "Bézier curves and Catmull-Rom curves").
    """
    points = as_points(points, "points", min_points=2, rule="a spline needs two points")
    tangents = cardinal_tangents(points)
    return np.stack([points[:-1], points[:-1] + tangents[:-1] / 3,
                     points[1:] - tangents[1:] / 3, points[1:]], axis=1)


def bezier_to_catmull_rom(control):
    """The four Catmull-Rom points whose middle segment is the cubic Bézier curve ``control``.

    Parameters
    ----------
    control : array_like, shape (4, dim)
        B_0 ... B_3.

    Returns
    -------
    numpy.ndarray, shape (4, dim)
        (P_{-1}, P_0, P_1, P_2) with P_0 = B_0, P_1 = B_3, P_{-1} = B_3 - 6 (B_1 - B_0) and
        P_2 = B_0 + 6 (B_3 - B_2): the uniform Catmull-Rom segment between P_0 and P_1
        then has the tangents 3(B_1 - B_0) and 3(B_3 - B_2), so it is the Bézier curve.
    """
    control = as_points(control, "control", min_points=4)
    if len(control) != 4:
        raise ValueError(f"control must be the 4 points of a cubic Bézier curve; got "
                         f"{len(control)}")
    b0, b1, b2, b3 = control
    return np.array([b3 - 6 * (b1 - b0), b0, b3, b0 + 6 * (b3 - b2)])


# --------------------------------------------------------------------------- arcs


def arc_cubic_error(angle):
    r"""The largest radial error of the standard cubic arc of ``angle``, for radius 1.

    .. math::

        e(θ) = \frac{2 \sin^6(θ/4)}{27 \cos^2(θ/4)}

    (Goldapp 1991), for the cubic with inner points at distance k = (4/3) tan(θ/4) along
    the end tangents: 2.7e-4 for a quarter circle. The cubic meets the circle at its ends
    and its middle and lies outside it in between.
    """
    angle = _real(angle, "angle")
    if not 0 < angle <= np.pi:
        raise ValueError(f"angle must lie in (0, π] for one cubic; got {angle:g}")
    return 2 * np.sin(angle / 4) ** 6 / (27 * np.cos(angle / 4) ** 2)


def _arc_piece(center, radius, a, b):
    k = 4.0 / 3.0 * np.tan((b - a) / 4)
    p0 = np.array([np.cos(a), np.sin(a)])
    p3 = np.array([np.cos(b), np.sin(b)])
    t0 = np.array([-np.sin(a), np.cos(a)])
    t3 = np.array([-np.sin(b), np.cos(b)])
    return center + radius * np.array([p0, p0 + k * t0, p3 - k * t3, p3])


def arc_cubic(center, radius, start, stop, tol=None):
    """Cubic Bézier curves approximating the circular arc from angle ``start`` to ``stop``.

    Parameters
    ----------
    center : array_like, shape (2,)
    radius : float
        Positive.
    start, stop : float
        Angles in radians; the arc runs counter-clockwise if stop > start.
    tol : float, optional
        The largest distance allowed from the circle. By default pieces of at most a
        quarter turn (error 2.7e-4 of the radius).

    Returns
    -------
    course.curve.Curve
        A :class:`course.bezier.BezierCurve` for one piece, otherwise a piecewise cubic
        of m equal pieces on [0, m], with m the fewest pieces within ``tol``
        (by :func:`arc_cubic_error`).
    """
    center = check_finite(as_float_array(center, "center"), "center")
    if center.shape != (2,):
        raise ValueError(f"center must be a plane point, shape (2,); got {center.shape}")
    radius = _real(radius, "radius")
    if radius <= 0:
        raise ValueError(f"radius must be positive; got {radius:g}")
    start, stop = _real(start, "start"), _real(stop, "stop")
    sweep = stop - start
    if sweep == 0 or abs(sweep) > 2 * np.pi * (1 + 1e-12):
        raise ValueError("stop - start must be a non-zero angle of at most a full turn (2π); "
                         f"got {sweep:g}")
    if tol is None:
        count = int(np.ceil(abs(sweep) / (np.pi / 2) - 1e-12))
    else:
        tol = _real(tol, "tol")
        if tol <= 0:
            raise ValueError(f"tol must be positive; got {tol:g}")
        count = max(1, int(np.ceil(abs(sweep) / np.pi - 1e-12)))
        while radius * arc_cubic_error(abs(sweep) / count) > tol:
            count += 1
    cuts = np.linspace(start, stop, count + 1)
    pieces = [_arc_piece(center, radius, a, b) for a, b in itertools.pairwise(cuts)]
    if count == 1:
        return BezierCurve(pieces[0])
    return piecewise_from_bezier(pieces)
