"""Flattening a curve: the fewest chords that stay within a given distance of it.

Beyond the chapter. A plotter, a laser cutter or a renderer draws a curve as a polyline.
Uniform steps waste segments where the curve is straight and are too coarse where it
bends; :func:`flatten` puts the vertices where they are needed (Pomax, *A Primer on Bézier
Curves*, "Flattening a curve"; the chord error bound is the linear interpolation error of
numerical analysis, as used by R. Levien, "Flattening quadratic Béziers", 2019).

The chord from P(a) to P(b) is the linear interpolant of P on [a, b], and

.. math::

    |P(λ) - L(λ)| \\le \\frac{(λ - a)(b - λ)}{2} \\max_{[a, b]} |P''|
                  \\le \\frac{(b - a)^2}{8} \\max_{[a, b]} |P''| ,

so the distance from the curve to its chord is measured by sampling the arc and bounded
between the samples by the same estimate on the sample step. Every curve goes through
the interface (``curve.evaluate_checked``, ``curve.breaks``): a break is always a vertex,
since the curve may have a corner there.
"""

import numpy as np

from course._curve_checks import check_curve

__all__ = ["chord_error", "flatten", "uniform_segments"]

#: Samples inside each chord at which the distance to it is measured.
_SAMPLES = 32


def _check_tol(tol):
    if isinstance(tol, bool) or not isinstance(tol, (int, float, np.integer, np.floating)):
        raise TypeError(f"tol must be a number, the largest distance allowed between the curve "
                        f"and its polyline; got {tol!r}")
    tol = float(tol)
    if not (np.isfinite(tol) and tol > 0):
        raise ValueError(f"tol must be a positive finite distance; got {tol!r}")
    return tol


def _segment_distance(points, a, b):
    """Distance of each row of ``points`` (k, m, dim) from the segment a-b (k, dim)."""
    ab = (b - a)[:, None, :]
    ap = points - a[:, None, :]
    length2 = np.einsum("kij,kij->ki", ab, ab)
    t = np.clip(np.einsum("kmj,kij->km", ap, ab) / np.where(length2 > 0, length2, 1.0), 0, 1)
    return np.linalg.norm(ap - t[:, :, None] * ab, axis=2)


def _errors(curve, a, b):
    """A bound of the chord error on each [a_k, b_k]: sampled distance + its slack."""
    u = np.linspace(0.0, 1.0, _SAMPLES + 2)
    lam = a[:, None] + (b - a)[:, None] * u
    flat = lam.ravel()
    points = curve.evaluate_checked(flat, 0).reshape(len(a), len(u), curve.dim)
    bend = np.linalg.norm(curve.evaluate_checked(flat, 2), axis=1).reshape(len(a), len(u))
    distance = _segment_distance(points, points[:, 0], points[:, -1]).max(axis=1)
    # Between two samples a step h apart the distance can exceed the sampled one by at
    # most h² max|P''| / 8 (the interpolation bound above, on the sample step).
    step = (b - a) / (_SAMPLES + 1)
    return distance + step * step * bend.max(axis=1) / 8.0


def chord_error(curve, lam):
    """The distance between a curve and the polyline through its points at ``lam``.

    Parameters
    ----------
    curve : course.curve.Curve
    lam : array_like, shape (k+1,)
        Increasing parameters in the domain, the polyline's vertices P(λ_i).

    Returns
    -------
    numpy.ndarray, shape (k,)
        For each chord, the largest distance of the arc over [λ_i, λ_{i+1}] from it
        (measured at samples, plus the h² max|P''| / 8 bound between them).
    """
    check_curve(curve)
    lam = np.asarray(lam, dtype=float)
    if lam.ndim != 1 or lam.size < 2 or np.any(np.diff(lam) <= 0):
        raise ValueError("lam must be an increasing 1-D array of at least 2 parameters")
    lo, hi = curve.domain
    if lam[0] < lo or lam[-1] > hi:
        raise ValueError(f"lam must lie in the curve's domain [{lo:g}, {hi:g}]")
    return _errors(curve, lam[:-1], lam[1:])


def _reach(curve, start, end, tol):
    """The furthest b in (start, end] whose chord from ``start`` is within ``tol``."""
    if _errors(curve, np.array([start]), np.array([end]))[0] <= tol:
        return end
    good, bad = start, end
    # Bisection on the end point: the chord error grows (roughly as (b - a)²) with b.
    for _ in range(48):
        mid = 0.5 * (good + bad)
        if _errors(curve, np.array([start]), np.array([mid]))[0] <= tol:
            good = mid
        else:
            bad = mid
        if bad - good <= 1e-3 * (bad - start):
            break
    return good if good > start else 0.5 * (start + bad)


def flatten(curve, tol):
    """The parameters of a polyline with few segments within ``tol`` of the curve.

    Parameters
    ----------
    curve : course.curve.Curve
        Any curve of the course, 2-D or 3-D.
    tol : float
        The largest distance allowed between each arc and its chord, in the curve's
        units.

    Returns
    -------
    numpy.ndarray
        Parameters λ_0 < λ_1 < ... < λ_k from one end of the domain to the other, every
        break included, with ``chord_error(curve, lam) <= tol`` on every segment.

    Raises
    ------
    ValueError
        If ``tol`` is not a positive finite number.
    TypeError
        If ``curve`` is not a course curve or ``tol`` is not a number.

    Notes
    -----
    Greedy: from each vertex the next is the furthest parameter whose chord stays within
    ``tol`` (bisection on the chord error, estimated as in :func:`chord_error`). For an
    error that grows with the chord's length this gives the fewest segments among
    polylines with vertices on the curve (the greedy choice never falls behind), up to
    the 0.1 % the bisection leaves. The chord error of a smooth arc is about
    h² |P''| / 8, so the segments are about sqrt(8 tol / |P''|) long: short where the curve
    bends, long where it is straight (Pomax, "Flattening a curve").

    Examples
    --------
    >>> from course.bezier import BezierCurve
    >>> line = BezierCurve([[0, 0], [1, 1], [2, 2]])
    >>> flatten(line, 1e-6).tolist()
    [0.0, 1.0]
    """
    check_curve(curve)
    tol = _check_tol(tol)
    breaks = np.asarray(curve.breaks, dtype=float)
    vertices = [breaks[0]]
    for end in breaks[1:]:
        start = vertices[-1]
        while start < end:
            start = _reach(curve, start, end, tol)
            vertices.append(start)
    return np.array(vertices)


def uniform_segments(curve, tol, limit=1 << 20):
    """The fewest equal parameter steps whose polyline is within ``tol`` of the curve.

    For comparison with :func:`flatten`: doubling, then bisection on the count.

    Returns
    -------
    int
        The number of segments.
    """
    check_curve(curve)
    tol = _check_tol(tol)
    lo, hi = curve.domain

    def fits(count):
        lam = np.linspace(lo, hi, count + 1)
        return bool(_errors(curve, lam[:-1], lam[1:]).max() <= tol)

    high = 1
    while not fits(high):
        high *= 2
        if high > limit:
            raise ValueError(f"tol: more than {limit} uniform segments would be needed")
    low = high // 2
    while high - low > 1:
        mid = (low + high) // 2
        if fits(mid):
            high = mid
        else:
            low = mid
    return high
