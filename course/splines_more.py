"""More splines: Hermite on uneven knots, α-Catmull-Rom, Kochanek-Bartels, conversions, arcs.

Beyond the chapter, built on the Hermite form of 7.3.2 (eq. 7.10):

* :func:`hermite_spline`: a Hermite spline whose segments have their own lengths in λ
  (the chapter's has unit segments), the form of SciPy's ``CubicHermiteSpline``;
* :func:`catmull_rom`: uniform (α = 0), centripetal (α = ½) and chordal (α = 1)
  Catmull-Rom splines (Yuksel, Schaefer and Keyser, "Parameterization and applications of
  Catmull-Rom curves", CAD 43(7), 2011);
* :func:`kochanek_bartels`: tension, continuity and bias (Kochanek and Bartels,
  "Interpolating splines with local tension, continuity, and bias control", SIGGRAPH 1984);
* :func:`catmull_rom_to_bezier`, :func:`bezier_to_catmull_rom`: the same cubic in both
  forms (Pomax, *A Primer on Bézier Curves*, "Bézier curves and Catmull-Rom curves");
* :func:`arc_cubic`, :func:`arc_cubic_error`: a circular arc by cubic Bézier curves with
  the error bound of T. Dokken et al. and M. Goldapp, "Approximation of circular arcs by
  cubic polynomials", CAGD 8(3), 1991 (Pomax, "Circles and cubic Bézier curves");
* :func:`extrapolate`: a curve's own polynomial continued past its domain, on request.
"""

import itertools
import numbers

import numpy as np

from course._curve_checks import check_curve
from course._validation import as_float_array, as_int, as_points, check_finite
from course.bezier import BezierCurve
from course.curve import PiecewiseCurve
from course.hermite import HermiteSpline, cardinal_tangents
from course.intersections import piecewise_from_bezier

__all__ = ["arc_cubic", "arc_cubic_error", "bezier_to_catmull_rom", "catmull_rom",
           "catmull_rom_knots", "catmull_rom_to_bezier", "extrapolate", "hermite_spline",
           "kochanek_bartels"]


# ------------------------------------------------------------------ uneven Hermite


def _hermite_pieces(points, out_tangents, in_tangents, knots):
    """Power coefficients in s = λ - λ_k of each cubic segment, from eq. 7.10 scaled.

    On [λ_k, λ_{k+1}] with h = λ_{k+1} - λ_k and u = s / h, the segment is eq. 7.10 in u
    with the tangents dP/du = h dP/dλ: a_0 = P_k, a_1 = h T_k, a_2 = 3(P_{k+1} - P_k) -
    h(2 T_k + T⁻_{k+1}), a_3 = -2(P_{k+1} - P_k) + h(T_k + T⁻_{k+1}); dividing a_p by h^p
    gives the coefficients in s.
    """
    h = np.diff(knots)[:, None]
    p0, p1 = points[:-1], points[1:]
    t0, t1 = h * out_tangents[:-1], h * in_tangents[1:]
    a = np.stack([p0, t0, 3 * (p1 - p0) - 2 * t0 - t1, -2 * (p1 - p0) + t0 + t1], axis=1)
    return a / (h[:, :, None] ** np.arange(4)[None, :, None])


def _check_knots(knots, count, name="knots"):
    knots = check_finite(as_float_array(knots, name), name)
    if knots.shape != (count,):
        raise ValueError(f"{name} must hold one parameter per point, shape ({count},); got "
                         f"{knots.shape}")
    if np.any(np.diff(knots) <= 0):
        raise ValueError(f"{name} must be strictly increasing: each segment needs a positive "
                         "length in λ")
    return knots


def hermite_spline(points, tangents, knots=None):
    r"""A cubic Hermite spline through ``points`` with ``tangents`` at parameters ``knots``.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        P_0 ... P_n, dim 2 or 3, at least two.
    tangents : array_like, shape (n+1, dim)
        dP/dλ at each point (in the global parameter λ).
    knots : array_like, shape (n+1,), optional
        Strictly increasing λ_0 < ... < λ_n; by default 0, 1, ..., n, which gives the
        chapter's :class:`course.hermite.HermiteSpline` (returned then).

    Returns
    -------
    course.curve.PiecewiseCurve
        C1, with P(λ_k) = P_k and P'(λ_k) = tangents[k]; on the domain [λ_0, λ_n].

    Raises
    ------
    ValueError
        For shapes that differ, fewer than two points, NaN or infinite values, or knots
        that are not strictly increasing or not one per point.
    TypeError
        For non-numeric input.

    Notes
    -----
    Eq. 7.10 on each segment in u = (λ - λ_k)/h_k, where the tangents scale by h_k
    (dP/du = h_k dP/dλ). SciPy's ``CubicHermiteSpline(knots, points, tangents)`` is the
    same curve.

    Examples
    --------
    >>> s = hermite_spline([[0, 0], [1, 1], [3, 0]], [[1, 1], [1, 0], [1, -1]], [0, 1, 3])
    >>> s.domain, s(3.0).tolist()
    ((0.0, 3.0), [3.0, 0.0])
    """
    points = as_points(points, "points", min_points=2, rule="a spline needs two points")
    tangents = as_points(tangents, "tangents", min_points=1)
    if tangents.shape != points.shape:
        raise ValueError("tangents must have the same shape as points, one per point; got "
                         f"{tangents.shape} for points {points.shape}")
    if knots is None:
        return HermiteSpline(points, tangents)
    knots = _check_knots(knots, len(points))
    return PiecewiseCurve(knots, _hermite_pieces(points, tangents, tangents, knots),
                          control_points=points)


# ------------------------------------------------------------------------ Catmull-Rom


def _alpha(alpha):
    if isinstance(alpha, bool) or not isinstance(alpha, numbers.Real):
        raise TypeError(f"alpha must be a real number in [0, 1]; got {alpha!r}")
    alpha = float(alpha)
    if not 0.0 <= alpha <= 1.0:
        raise ValueError("alpha must lie in [0, 1]: 0 uniform, 0.5 centripetal, 1 chordal; "
                         f"got {alpha!r}")
    return alpha


def catmull_rom_knots(points, alpha=0.0):
    """The parameters λ_0 = 0, λ_{k+1} = λ_k + |P_{k+1} - P_k|^α of a Catmull-Rom spline.

    Raises
    ------
    ValueError
        If two consecutive points coincide and α > 0 (a segment of zero length).
    """
    points = as_points(points, "points", min_points=2, rule="a spline needs two points")
    alpha = _alpha(alpha)
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
    if alpha > 0 and np.any(steps == 0):
        k = int(np.argmax(steps == 0))
        raise ValueError(f"points: P_{k} and P_{k + 1} coincide, so the segment between them "
                         f"has zero length and no parameter step (alpha = {alpha:g})")
    return np.concatenate([[0.0], np.cumsum(steps ** alpha)])


def catmull_rom(points, alpha=0.0):
    r"""The Catmull-Rom spline through ``points`` with knot exponent ``alpha``.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        P_0 ... P_n, dim 2 or 3, at least two.
    alpha : float, default 0
        0: uniform (the chapter's unit segments, :func:`course.hermite.catmull_rom`);
        0.5: centripetal; 1: chordal.

    Returns
    -------
    course.curve.PiecewiseCurve
        Through every point, C1, on [0, λ_n] with the knots of :func:`catmull_rom_knots`.

    Notes
    -----
    Yuksel, Schaefer and Keyser (2011) show that α = ½ is the only choice for which no
    segment has a cusp or crosses itself, and that it stays closer to the control
    polygon. The tangent at an interior point is that of the Barry-Goldman pyramid, the
    derivative at λ_k of the quadratic through the three points,

    .. math::

        T_k = \frac{P_k - P_{k-1}}{λ_k - λ_{k-1}} - \frac{P_{k+1} - P_{k-1}}{λ_{k+1} - λ_{k-1}}
              + \frac{P_{k+1} - P_k}{λ_{k+1} - λ_k},

    which for α = 0 is the chapter's (P_{k+1} - P_{k-1})/2. At the ends the one-sided
    difference (P_1 - P_0)/(λ_1 - λ_0), as in :func:`course.hermite.cardinal_tangents`.
    """
    points = as_points(points, "points", min_points=2, rule="a spline needs two points")
    knots = catmull_rom_knots(points, alpha)
    if _alpha(alpha) == 0.0:
        return HermiteSpline(points, cardinal_tangents(points))
    h = np.diff(knots)[:, None]
    slope = np.diff(points, axis=0) / h
    tangents = np.empty_like(points)
    tangents[0], tangents[-1] = slope[0], slope[-1]
    if len(points) > 2:
        tangents[1:-1] = (slope[:-1] + slope[1:]
                          - (points[2:] - points[:-2]) / (knots[2:] - knots[:-2])[:, None])
    return hermite_spline(points, tangents, knots)


def _real(value, name):
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number; got {value!r}")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite; got {value!r}")
    return value


def kochanek_bartels(points, tension=0.0, continuity=0.0, bias=0.0):
    r"""The Kochanek-Bartels (TCB) spline through ``points``.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        P_0 ... P_n, dim 2 or 3, at least two, at λ = 0, 1, ..., n.
    tension, continuity, bias : float, default 0
        t: 1 tightens the curve to zero tangents, -1 slackens it; c: 0 keeps the tangent
        continuous, ±1 makes corners; b: +1 leans the tangent towards the incoming chord,
        -1 towards the outgoing one. Each in [-1, 1].

    Returns
    -------
    course.curve.PiecewiseCurve
        A :class:`course.hermite.HermiteSpline` when c = 0 (one tangent per point);
        otherwise a piecewise cubic whose tangent jumps at the points.

    Notes
    -----
    Kochanek and Bartels (1984), with the chords d⁻ = P_k - P_{k-1} and d⁺ = P_{k+1} - P_k,
    take the tangent leaving P_k and the one arriving at it as

    .. math::

        T^{out}_k = \frac{(1-t)(1+b)(1-c)}{2} d^- + \frac{(1-t)(1-b)(1+c)}{2} d^+, \qquad
        T^{in}_k  = \frac{(1-t)(1+b)(1+c)}{2} d^- + \frac{(1-t)(1-b)(1-c)}{2} d^+.

    With t = c = b = 0 both are (P_{k+1} - P_{k-1})/2, the Catmull-Rom tangent; the end
    points use (1 - t) times their one chord, as :func:`course.hermite.cardinal_tangents`.
    """
    points = as_points(points, "points", min_points=2, rule="a spline needs two points")
    t, c, b = (_real(v, n) for v, n in ((tension, "tension"), (continuity, "continuity"),
                                        (bias, "bias")))
    for value, name in ((t, "tension"), (c, "continuity"), (b, "bias")):
        if not -1.0 <= value <= 1.0:
            raise ValueError(f"{name} must lie in [-1, 1]; got {value:g}")
    chords = np.diff(points, axis=0)
    out_t, in_t = np.empty_like(points), np.empty_like(points)
    out_t[0] = in_t[0] = (1 - t) * chords[0]
    out_t[-1] = in_t[-1] = (1 - t) * chords[-1]
    before, after = chords[:-1], chords[1:]
    out_t[1:-1] = (1 - t) / 2 * ((1 + b) * (1 - c) * before + (1 - b) * (1 + c) * after)
    in_t[1:-1] = (1 - t) / 2 * ((1 + b) * (1 + c) * before + (1 - b) * (1 - c) * after)
    if c == 0.0:
        return HermiteSpline(points, out_t)
    knots = np.arange(len(points), dtype=float)
    return PiecewiseCurve(knots, _hermite_pieces(points, out_t, in_t, knots),
                          control_points=points)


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


# ----------------------------------------------------------------------- extrapolate


def extrapolate(curve, lam, nu=0):
    """Evaluate a curve, or its nu-th derivative, at parameters that may lie outside its domain.

    Parameters
    ----------
    curve : course.curve.Curve
    lam : float or array_like
        Finite parameters, anywhere.
    nu : int, default 0

    Returns
    -------
    numpy.ndarray
        As ``curve(lam, nu)``: shape (dim,) for a scalar. Outside the domain, the first
        (or last) piece's own polynomial or rational function continued, which is what
        SciPy's ``extrapolate=True`` and the ``bezier`` package give.

    Notes
    -----
    ``curve(lam)`` refuses parameters outside the domain: a B-spline's blending functions
    are defined only on it, and beyond it a rational piece may reach a pole. This is the
    explicit opt-in, through :meth:`course.curve.Curve.evaluate_checked`.
    """
    check_curve(curve)
    nu = as_int(nu, "nu", minimum=0, rule="nu is the order of the derivative, nu >= 0")
    array = check_finite(as_float_array(lam, "lam"), "lam")
    flat = np.ascontiguousarray(array.reshape(-1), dtype=np.float64)
    values = curve.evaluate_checked(flat, nu)
    return values.reshape(array.shape + (curve.dim,))
