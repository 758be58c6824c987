"""The geometry of a curve: curvature, torsion, frames, arc length, joins and closest points.

Beyond the chapter. Section 7.3 asks for "paths for a motion object" and 7.4-7.5 join
curve pieces, but the chapter never measures a curve. This module answers the questions
its reader asks next, for every :class:`course.curve.Curve` (2-D or 3-D, any kind):

* how sharply does it bend? :func:`curvature` (signed for a plane curve), :func:`torsion`;
* which way is "up" along it? :func:`frenet_frame`, :func:`rotation_minimizing_frames`;
* how long is it, and where are equal steps along it? :func:`arc_length`,
  :func:`arc_length_parameters`;
* which point of it is nearest? :func:`closest_point`.

How smooth a join is (C^k and G^k) is :mod:`course.continuity`'s question, and where two
curves cross :mod:`course.intersections`'.

Everything is computed from the derivatives ``c(lam, nu)`` of the curve interface, so a
new curve kind gets all of it for free.

Conventions: λ is ``lam``; points are rows, ``(m, dim)`` for m parameters; frames are
always 3-D, ``(m, 3)`` (a plane curve lies in z = 0, with the binormal (0, 0, 1)).
Derivatives are with respect to λ (written P', P'', P'''), not arc length.
"""

import numpy as np

from course._curve_checks import check_curve, check_tol, curve_size
from course._validation import (
    as_float_array,
    as_int,
    as_parameters,
    as_single_parameter,
    check_finite,
    shape_result,
)

__all__ = [
    "arc_length", "arc_length_parameters", "closest_point", "closest_point_newton_step",
    "curvature", "curvature_vectors", "frenet_frame", "rotation_minimizing_frames", "torsion",
]

#: A tangent (or P' x P'') shorter than this fraction of the curve's typical size is zero.
ZERO_TANGENT = 1e-12


# --------------------------------------------------------------------------- checking


def _speed_scale(curve):
    """A typical |P'|: the size over the domain width."""
    lo, hi = curve.domain
    return curve_size(curve) / (hi - lo)


def _parameters(curve, lam):
    flat, shape = as_parameters(lam, curve.domain, "lam")
    return flat, shape


def _shaped(values, shape):
    values = values.reshape(shape)
    return float(values) if values.ndim == 0 else values


def _refuse_zero(length, flat, limit, what):
    bad = length <= limit
    if np.any(bad):
        where = float(flat[np.argmax(bad)])
        raise ValueError(f"lam: {what} at lam = {where:g}")


# --------------------------------------------------------------------------- curvature


def curvature(curve, lam):
    r"""The curvature κ(λ) = |P' × P''| / |P'|³, signed for a plane curve.

    Parameters
    ----------
    curve : course.curve.Curve
        A 2-D or 3-D curve.
    lam : float or array_like
        Parameters in ``curve.domain``.

    Returns
    -------
    float or numpy.ndarray
        κ with the shape of ``lam``. For a 2-D curve it is signed:
        κ = (x'y'' - y'x'') / |P'|³ is positive where the curve turns left
        (anticlockwise). In 3-D it is never negative. 1/|κ| is the radius of the circle
        that fits the curve best at that point (the osculating circle).

    Raises
    ------
    TypeError
        If ``curve`` is not a Curve or ``lam`` is not numeric.
    ValueError
        If a parameter is outside the domain, or the tangent P'(λ) has zero length there
        (a cusp or a stop: the direction of travel, and so the bending, is undefined).

    Notes
    -----
    With s the arc length, the unit tangent is T = P'/|P'| and κ = |dT/ds|. Working it
    out with ds/dλ = |P'| gives the formula above, which needs only the first two
    λ-derivatives, so it holds for any parametrisation (uniform, chord length, ...).
    The tests compare it with SymPy's exact value for polynomial curves and with
    1/r on a circle.

    Examples
    --------
    The parabola P(λ) = (λ, λ²) has κ = 2 / (1 + 4λ²)^{3/2}; at its vertex κ = 2.

    >>> from course.curve import PiecewiseCurve
    >>> parabola = PiecewiseCurve([-1, 1], [[[-1, 1], [1, -2], [0, 1]]])
    >>> curvature(parabola, 0.0)
    2.0
    >>> bool(np.isclose(curvature(parabola, 0.5), 2 / 2**1.5))
    True
    """
    check_curve(curve)
    flat, shape = _parameters(curve, lam)
    limit = (ZERO_TANGENT * _speed_scale(curve)) ** 2
    out = np.empty(flat.shape)
    # In chunks that keep the temporaries in cache, column by column and in place: at a
    # million parameters the arithmetic would otherwise cost as much as a derivative.
    for start in range(0, flat.shape[0], _CHUNK):
        part = flat[start:start + _CHUNK]
        out[start:start + _CHUNK] = _curvature_chunk(curve, part, limit)
    return _shaped(out, shape)


#: Parameters per chunk of :func:`curvature` (as in course._piecewise).
_CHUNK = 1 << 16


def _curvature_chunk(curve, lam, limit):
    d1, d2 = curve.evaluate_checked(lam, 1), curve.evaluate_checked(lam, 2)
    if curve.dim == 2:
        (x1, y1), (x2, y2) = d1.T, d2.T
        numerator = x1 * y2
        numerator -= y1 * x2
    else:
        (x1, y1, z1), (x2, y2, z2) = d1.T, d2.T
        numerator = np.square(y1 * z2 - z1 * y2)
        numerator += np.square(z1 * x2 - x1 * z2)
        numerator += np.square(x1 * y2 - y1 * x2)
        np.sqrt(numerator, out=numerator)
    speed2 = np.square(x1)
    speed2 += np.square(y1)
    if curve.dim == 3:
        speed2 += np.square(z1)
    _refuse_zero(speed2, lam, limit,
                 "the tangent P'(λ) has zero length, so the curvature is undefined")
    denominator = np.sqrt(speed2)
    denominator *= speed2
    numerator /= denominator
    return numerator


def curvature_vectors(curve, lam):
    """The curvature vector κN = (P'' - (P''·T) T) / |P'|² at ``lam``, shape ``lam.shape + (dim,)``.

    Unlike the Frenet normal N it is defined at an inflection, where it is zero; its length
    is the curvature κ of :func:`curvature`, and it points to the centre of curvature.
    Where the tangent P'(λ) is zero the curvature is undefined and the vector is NaN (not
    an error: a figure being dragged through a cusp keeps drawing the rest).
    """
    check_curve(curve)
    flat, shape = _parameters(curve, lam)
    d1, d2 = curve.evaluate_checked(flat, 1), curve.evaluate_checked(flat, 2)
    speed2 = np.einsum("ij,ij->i", d1, d1)
    with np.errstate(divide="ignore", invalid="ignore"):
        along = np.einsum("ij,ij->i", d1, d2) / speed2
        vectors = (d2 - along[:, None] * d1) / speed2[:, None]
    vectors[speed2 == 0] = np.nan
    return shape_result(vectors, shape)


def _cross(a, b):
    """Row-wise cross product of (m, 3) arrays, written out (np.cross is slower)."""
    out = np.empty((a.shape[0], 3))
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def torsion(curve, lam):
    r"""The torsion τ(λ) = (P' × P'') · P''' / |P' × P''|² of a 3-D curve.

    Parameters
    ----------
    curve : course.curve.Curve
        A 3-D curve.
    lam : float or array_like
        Parameters in ``curve.domain``.

    Returns
    -------
    float or numpy.ndarray
        τ with the shape of ``lam``: how fast the curve leaves its osculating plane,
        positive for a right-handed twist.

    Raises
    ------
    TypeError
        If ``curve`` is not a Curve.
    ValueError
        If the curve is 2-D (a plane curve has no torsion: it is 0 everywhere), a
        parameter is outside the domain, or P' × P'' vanishes there (a straight stretch
        or an inflection: there is no osculating plane to twist).

    Notes
    -----
    A cubic piece has a constant P''' on each span, so its torsion jumps at the joins
    even where the curve is C². A helix (a cos λ, a sin λ, bλ) has τ = b / (a² + b²).

    Examples
    --------
    The twisted cubic (λ, λ², λ³) has τ = 3 / (1 + 9λ² + 9λ⁴) ... at λ = 0, τ = 3:

    >>> from course.curve import PiecewiseCurve
    >>> cubic = PiecewiseCurve([0, 1], [[[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]])
    >>> torsion(cubic, 0.0)
    3.0
    """
    check_curve(curve)
    if curve.dim != 3:
        raise ValueError("curve: torsion is defined for 3-D curves only; a 2-D curve lies "
                         "in its plane, so its torsion is 0 everywhere")
    flat, shape = _parameters(curve, lam)
    d1, d2, d3 = (curve.evaluate_checked(flat, nu) for nu in (1, 2, 3))
    cross = _cross(d1, d2)
    cross2 = np.einsum("ij,ij->i", cross, cross)
    scale = _speed_scale(curve)
    _refuse_zero(cross2, flat, (ZERO_TANGENT * scale * scale) ** 2,
                 "P'(λ) x P''(λ) is zero (a straight stretch or an inflection), so the "
                 "torsion is undefined")
    return _shaped(np.einsum("ij,ij->i", cross, d3) / cross2, shape)


# --------------------------------------------------------------------------- frames


def _in_3d(values):
    if values.shape[1] == 3:
        return values
    return np.hstack([values, np.zeros((values.shape[0], 1))])


def _unit_tangents(curve, flat):
    d1 = _in_3d(curve.evaluate_checked(flat, 1))
    speed = np.linalg.norm(d1, axis=1)
    _refuse_zero(speed, flat, ZERO_TANGENT * _speed_scale(curve),
                 "the tangent P'(λ) has zero length, so no frame can be built there")
    return d1 / speed[:, None]


def frenet_frame(curve, lam):
    r"""The Frenet frame (T, N, B): unit tangent, principal normal and binormal.

    Parameters
    ----------
    curve : course.curve.Curve
        A 2-D or 3-D curve.
    lam : float or array_like
        Parameters in ``curve.domain``.

    Returns
    -------
    T, N, B : numpy.ndarray
        Each of shape ``(m, 3)`` for m parameters (a scalar counts as m = 1):
        T = P'/|P'|, B = P' × P'' / |P' × P''| and N = B × T. For a 2-D curve (placed in
        z = 0) N is T turned a quarter turn anticlockwise and B = (0, 0, 1), the signed
        convention that matches :func:`curvature`.

    Raises
    ------
    ValueError
        If a parameter is outside the domain, the tangent has zero length, or (3-D)
        P' × P'' vanishes: on a straight stretch or at an inflection the principal normal
        is undefined. :func:`rotation_minimizing_frames` has no such gap.

    Notes
    -----
    N points towards the centre of the osculating circle. Where a 3-D curve passes an
    inflection N flips to the other side, which is why a tube or a camera carried along
    the Frenet frame suddenly twists.

    Examples
    --------
    >>> from course.curve import PiecewiseCurve
    >>> cubic = PiecewiseCurve([0, 1], [[[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]])
    >>> T, N, B = frenet_frame(cubic, 0.0)
    >>> T.tolist(), N.tolist(), B.tolist()
    ([[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]], [[0.0, 0.0, 1.0]])
    """
    check_curve(curve)
    flat, _ = _parameters(curve, lam)
    tangent = _unit_tangents(curve, flat)
    if curve.dim == 2:
        normal = np.column_stack([-tangent[:, 1], tangent[:, 0], np.zeros(len(flat))])
        binormal = np.zeros_like(tangent)
        binormal[:, 2] = 1.0
        return tangent, normal, binormal
    cross = _cross(curve.evaluate_checked(flat, 1), curve.evaluate_checked(flat, 2))
    length = np.linalg.norm(cross, axis=1)
    scale = _speed_scale(curve)
    _refuse_zero(length, flat, ZERO_TANGENT * scale * scale,
                 "P'(λ) x P''(λ) is zero (a straight stretch or an inflection), so the "
                 "Frenet normal is undefined; use rotation_minimizing_frames")
    binormal = cross / length[:, None]
    return tangent, _cross(binormal, tangent), binormal


def rotation_minimizing_frames(curve, lam, normal=None):
    r"""Frames (T, U, V) carried along the curve without twisting (double reflection).

    Parameters
    ----------
    curve : course.curve.Curve
        A 2-D or 3-D curve (a 2-D curve is placed in z = 0).
    lam : array_like
        Increasing parameters in ``curve.domain``, at least one; the frames are
        propagated from ``lam[0]`` along them, so the spacing sets the accuracy.
    normal : array_like, shape (3,) or (dim,), optional
        The first frame's U: it is projected onto the plane normal to T(lam[0]) and
        normalised. By default the Frenet normal there, or any normal where it is undefined.

    Returns
    -------
    T, U, V : numpy.ndarray
        Each of shape ``(m, 3)``: the unit tangent and two unit normals, with V = T × U.

    Raises
    ------
    ValueError
        If ``lam`` is not increasing or leaves the domain, a tangent has zero length, or
        ``normal`` is parallel to the first tangent.

    Notes
    -----
    The method of Wang, Jüttler, Zheng and Liu, "Computation of rotation minimizing
    frames", ACM Transactions on Graphics 27(1), 2008. From frame i to i+1 it reflects
    U_i and T_i in the plane bisecting the chord v₁ = P_{i+1} - P_i, then reflects again
    in the plane that takes the reflected tangent onto T_{i+1}:

    .. math::

        U^L = U_i - \frac{2\, v_1 \cdot U_i}{v_1 \cdot v_1} v_1, \quad
        T^L = T_i - \frac{2\, v_1 \cdot T_i}{v_1 \cdot v_1} v_1, \quad
        v_2 = T_{i+1} - T^L, \quad
        U_{i+1} = U^L - \frac{2\, v_2 \cdot U^L}{v_2 \cdot v_2} v_2.

    Two reflections make a rotation; the error is of fourth order in the step. Unlike
    the Frenet frame it is defined on straight stretches and does not flip at an
    inflection: the normal turns about T as little as possible (dU/ds has no V part).

    Examples
    --------
    On a plane curve the rotation-minimising normal stays in the plane:

    >>> from course.curve import PiecewiseCurve
    >>> s_curve = PiecewiseCurve([0, 1], [[[0, 0], [1, 0], [0, 3], [0, -2]]])
    >>> T, U, V = rotation_minimizing_frames(s_curve, np.linspace(0, 1, 50))
    >>> bool(np.allclose(V, [0, 0, 1]) or np.allclose(V, [0, 0, -1]))
    True
    """
    check_curve(curve)
    flat = as_float_array(lam, "lam")
    if flat.ndim != 1 or flat.size < 1:
        raise ValueError("lam must be a 1-D array of increasing parameters (the frames are "
                         f"carried from one to the next); got shape {flat.shape}")
    flat, _ = _parameters(curve, flat)
    if np.any(np.diff(flat) <= 0):
        raise ValueError("lam must be strictly increasing: the frames are carried along "
                         "the curve in order")
    points = _in_3d(curve.evaluate_checked(flat, 0))
    tangent = _unit_tangents(curve, flat)
    first = _first_normal(curve, flat[0], tangent[0], normal)
    u = np.empty_like(tangent)
    u[0] = first
    for i in range(len(flat) - 1):
        v1 = points[i + 1] - points[i]
        c1 = v1 @ v1
        ui, ti = u[i], tangent[i]
        if c1 > 0:
            ui = ui - (2.0 / c1) * (v1 @ ui) * v1
            ti = ti - (2.0 / c1) * (v1 @ ti) * v1
        v2 = tangent[i + 1] - ti
        c2 = v2 @ v2
        if c2 > 0:
            ui = ui - (2.0 / c2) * (v2 @ ui) * v2
        # Re-orthonormalise against round-off drift over many steps.
        ui = ui - (ui @ tangent[i + 1]) * tangent[i + 1]
        u[i + 1] = ui / np.linalg.norm(ui)
    return tangent, u, _cross(tangent, u)


def _first_normal(curve, lam0, t0, normal):
    if normal is None:
        if curve.dim == 2:
            return np.array([-t0[1], t0[0], 0.0])
        cross = np.cross(curve.evaluate_checked(np.array([lam0]), 1)[0],
                         curve.evaluate_checked(np.array([lam0]), 2)[0])
        scale = _speed_scale(curve)
        if np.linalg.norm(cross) > 1e-8 * scale * scale:
            return np.cross(cross / np.linalg.norm(cross), t0)
        axis = np.eye(3)[np.argmin(np.abs(t0))]  # the axis most nearly normal to T
        normal = axis
    else:
        normal = check_finite(as_float_array(normal, "normal"), "normal")
        if normal.shape not in ((3,), (curve.dim,)):
            raise ValueError(f"normal must be one vector of {curve.dim} (or 3) coordinates; "
                             f"got shape {normal.shape}")
        normal = np.append(normal, 0.0) if normal.shape == (2,) else normal
    projected = normal - (normal @ t0) * t0
    length = np.linalg.norm(projected)
    if length <= 1e-9 * max(np.linalg.norm(normal), 1e-300):
        raise ValueError("normal must not be parallel to the tangent at lam[0]: a frame "
                         "needs a direction across the curve")
    return projected / length


# --------------------------------------------------------------------------- arc length

#: Gauss-Legendre rules of two orders on [-1, 1]; a piece is accepted when they agree.
_LOW, _HIGH = 10, 20
_X_LOW, _W_LOW = np.polynomial.legendre.leggauss(_LOW)
_X_HIGH, _W_HIGH = np.polynomial.legendre.leggauss(_HIGH)
_X_BOTH = np.concatenate([_X_LOW, _X_HIGH])
#: Bisections of one span before the estimate is taken as it is.
_MAX_DEPTH = 50


def _speeds(curve, lam):
    d1 = curve.evaluate_checked(lam.ravel(), 1)
    return np.sqrt(np.einsum("ij,ij->i", d1, d1)).reshape(lam.shape)


def _length_pieces(curve, lo, hi, tol):
    """Split [lo, hi] into pieces where both Gauss-Legendre orders agree to ``tol``.

    Returns the sorted piece ends a, b and the length of each piece (the higher order).
    """
    breaks = np.asarray(curve.breaks)
    inner = breaks[(breaks > lo) & (breaks < hi)]
    edges = np.concatenate([[lo], inner, [hi]])
    a, b = edges[:-1], edges[1:]
    done_a, done_b, done_q = [], [], []
    floor = None
    for _ in range(_MAX_DEPTH):
        half = 0.5 * (b - a)
        nodes = (0.5 * (a + b))[:, None] + half[:, None] * _X_BOTH
        speed = _speeds(curve, nodes)
        low = half * (speed[:, :_LOW] @ _W_LOW)
        high = half * (speed[:, _LOW:] @ _W_HIGH)
        if floor is None:  # lengths below this share of the whole count as converged
            floor = tol * max(float(high.sum()), 1e-300) / (hi - lo)
        ok = np.abs(high - low) <= np.maximum(tol * np.abs(high), floor * (b - a))
        done_a.append(a[ok]), done_b.append(b[ok]), done_q.append(high[ok])
        if ok.all():
            break
        a, b = a[~ok], b[~ok]
        mid = 0.5 * (a + b)
        a, b = np.concatenate([a, mid]), np.concatenate([mid, b])
    else:
        done_a.append(a), done_b.append(b), done_q.append(high[~ok])
    a, b, q = np.concatenate(done_a), np.concatenate(done_b), np.concatenate(done_q)
    order = np.argsort(a)
    return a[order], b[order], q[order]


def _bound(curve, value, default, name):
    if value is None:
        return default
    return as_single_parameter(value, curve.domain, name, "one end of the stretch measured")


def arc_length(curve, start=None, stop=None, tol=1e-12):
    r"""The length of the curve between two parameters, ∫ |P'(λ)| dλ.

    Parameters
    ----------
    curve : course.curve.Curve
        A 2-D or 3-D curve.
    start, stop : float, optional
        Parameters in the domain with ``start <= stop``; the domain's ends by default.
    tol : float, optional
        Relative accuracy, between 1e-15 and 1 (default 1e-12).

    Returns
    -------
    float
        The arc length.

    Raises
    ------
    TypeError
        If ``curve`` is not a Curve or a bound or ``tol`` is not a number.
    ValueError
        If a bound is outside the domain, ``start > stop``, or ``tol`` is out of range.

    Notes
    -----
    The speed |P'| is the square root of a polynomial on each span, smooth inside a span
    but not across a break, so every span is integrated on its own: Gauss-Legendre with
    10 and with 20 nodes, bisecting any piece where the two disagree by more than ``tol``
    (the 20-node value is kept). All pieces of one round are evaluated in one call of the
    curve. The tests compare with ``scipy.integrate.quad`` to 1e-11.

    Examples
    --------
    A straight segment from (0, 0) to (3, 4), travelled unevenly, is 5 long:

    >>> from course.curve import PiecewiseCurve
    >>> segment = PiecewiseCurve([0, 1], [[[0, 0], [0, 0], [3, 4]]])
    >>> round(arc_length(segment), 12)
    5.0
    >>> round(arc_length(segment, 0.0, 0.5), 12)
    1.25
    """
    check_curve(curve)
    tol = check_tol(tol)
    lo, hi = curve.domain
    start, stop = _bound(curve, start, lo, "start"), _bound(curve, stop, hi, "stop")
    if start > stop:
        raise ValueError(f"start must not come after stop (the length runs from start to "
                         f"stop along the curve); got start={start:g} > stop={stop:g}")
    if start == stop:
        return 0.0
    return float(_length_pieces(curve, start, stop, tol)[2].sum())


def arc_length_parameters(curve, n, tol=1e-12):
    r"""n parameters that cut the curve into n - 1 pieces of equal arc length.

    Parameters
    ----------
    curve : course.curve.Curve
        A curve whose tangent vanishes at most at isolated points.
    n : int
        The number of parameters, at least 2; the first and last are the domain's ends.
    tol : float, optional
        Relative accuracy of the lengths (default 1e-12).

    Returns
    -------
    numpy.ndarray, shape (n,)
        Increasing λ_0 ... λ_{n-1} with ``arc_length(curve, λ_0, λ_i) = i L / (n-1)``.
        ``curve(result)`` moves a "motion object" (section 7.3) at constant speed.

    Raises
    ------
    TypeError, ValueError
        For a non-curve, a non-integer or ``n < 2``, or a bad ``tol``.

    Notes
    -----
    The inverse of s(λ) = ∫_{λ_0}^{λ} |P'| is found by Newton's method, whose derivative
    is simply the speed: λ ← λ - (s(λ) - s*) / |P'(λ)|. The pieces of :func:`arc_length`
    give the starting guess and a bracket; a step that would leave the bracket (or a
    zero speed) is replaced by bisection. s(λ) inside a piece is one 20-node
    Gauss-Legendre sum from the piece's start.

    Examples
    --------
    >>> from course.curve import PiecewiseCurve
    >>> segment = PiecewiseCurve([0, 1], [[[0, 0], [0, 0], [3, 4]]])
    >>> lam = arc_length_parameters(segment, 3)
    >>> bool(np.allclose(segment(lam), [[0, 0], [1.5, 2], [3, 4]]))
    True
    """
    check_curve(curve)
    n = as_int(n, "n", minimum=2, rule="the two ends and the points between them")
    tol = check_tol(tol)
    lo, hi = curve.domain
    a, b, q = _length_pieces(curve, lo, hi, tol)
    cumulative = np.concatenate([[0.0], np.cumsum(q)])
    targets = np.linspace(0.0, cumulative[-1], n)[1:-1]
    k = np.clip(np.searchsorted(cumulative, targets, side="right") - 1, 0, len(q) - 1)
    left, right, base = a[k].copy(), b[k].copy(), cumulative[k]
    # Linear interpolation of s inside the piece gives the first guess.
    lam = left + (targets - base) / np.maximum(q[k], 1e-300) * (right - left)
    start = a[k]
    for _ in range(60):
        half = 0.5 * (lam - start)
        nodes = (0.5 * (lam + start))[:, None] + half[:, None] * _X_HIGH
        length = base + half * (_speeds(curve, nodes) @ _W_HIGH)
        error = length - targets
        left = np.where(error < 0, lam, left)
        right = np.where(error > 0, lam, right)
        speed = _speeds(curve, lam)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = lam - error / speed
        bisect = ~((step > left) & (step < right))
        new = np.where(bisect, 0.5 * (left + right), step)
        moved = np.abs(new - lam)
        lam = new
        if np.all(moved <= 4e-16 * max(abs(lo), abs(hi), hi - lo)):
            break
    return np.concatenate([[lo], lam, [hi]])


# --------------------------------------------------------------------------- closest point


def _check_point(curve, point):
    point = check_finite(as_float_array(point, "point"), "point")
    if point.shape != (curve.dim,):
        raise ValueError(f"point must be one point of {curve.dim} coordinates, like the "
                         f"curve; got shape {point.shape}")
    return point


def _newton_step(curve, point, lam):
    """One safeguarded Newton step on f(λ) = (P(λ) - Q) · P'(λ) for each λ (1-D array)."""
    p0, p1, p2 = (curve.evaluate_checked(lam, nu) for nu in (0, 1, 2))
    gap = p0 - point
    f = np.einsum("ij,ij->i", gap, p1)
    speed2 = np.einsum("ij,ij->i", p1, p1)
    slope = speed2 + np.einsum("ij,ij->i", gap, p2)
    # Where f' <= 0 the full Newton step climbs; the Gauss-Newton slope |P'|² never does.
    slope = np.where(slope > 0, slope, speed2)
    with np.errstate(divide="ignore", invalid="ignore"):
        step = np.where(slope > 0, f / slope, 0.0)
    return lam - step


def closest_point_newton_step(curve, point, lam):
    r"""One Newton step of the closest-point search from ``lam``.

    Parameters
    ----------
    curve : course.curve.Curve
        A curve.
    point : array_like, shape (dim,)
        The point Q to project.
    lam : float
        The current parameter.

    Returns
    -------
    float
        λ - f(λ) / f'(λ), clipped onto the domain, where f(λ) = (P(λ) - Q) · P'(λ) is
        zero at the closest point and f'(λ) = |P'|² + (P - Q) · P''.

    Examples
    --------
    >>> from course.curve import PiecewiseCurve
    >>> line = PiecewiseCurve([0, 1], [[[0, 0], [2, 0]]])
    >>> closest_point_newton_step(line, [1.0, 5.0], 0.0)
    0.5
    """
    check_curve(curve)
    point = _check_point(curve, point)
    flat, _ = _parameters(curve, lam)
    if flat.size != 1:
        raise ValueError("lam must be a single parameter")
    lo, hi = curve.domain
    return float(np.clip(_newton_step(curve, point, flat), lo, hi)[0])


def closest_point(curve, point):
    r"""The point of the curve nearest to ``point``.

    Parameters
    ----------
    curve : course.curve.Curve
        A 2-D or 3-D curve.
    point : array_like, shape (dim,)
        The point Q, with as many coordinates as the curve.

    Returns
    -------
    lam : float
        The parameter of the nearest point (the first one, if several are equally near).
    point_on_curve : numpy.ndarray, shape (dim,)
        P(lam).
    distance : float
        |P(lam) - Q|.

    Raises
    ------
    TypeError
        If ``curve`` is not a Curve or ``point`` is not numeric.
    ValueError
        If ``point`` has the wrong shape or is not finite.

    Notes
    -----
    A global search first: 8(degree + 1) samples per span, and every sample nearer than
    both its neighbours in the span starts a local search inside that span (so do the
    ends of each span: a join may be a corner, where the distance has a kink). The local
    search is Newton's method on f(λ) = (P - Q) · P' (the nearest point sees Q along the
    normal), kept inside the samples' bracket; where f' <= 0 it falls back to the
    Gauss-Newton slope |P'|². The nearest of all results wins. The tests compare with
    dense sampling refined by ``scipy.optimize.minimize_scalar``.

    Examples
    --------
    >>> from course.curve import PiecewiseCurve
    >>> parabola = PiecewiseCurve([-2, 2], [[[-2, 4], [1, -4], [0, 1]]])
    >>> lam, foot, distance = closest_point(parabola, [0.0, 2.0])
    >>> round(abs(lam), 9), round(distance, 9)
    (1.224744871, 1.322875656)
    """
    check_curve(curve)
    point = _check_point(curve, point)
    breaks = np.asarray(curve.breaks)
    # The squared distance on a piece of degree n has at most 2n - 1 extrema: 8(n + 1)
    # samples per piece put several between any two of them.
    per_span = 8 * (curve.degree + 1)
    # Each span on its own (a join may be a corner): its samples, the last one just
    # inside it, so that every local search sees one polynomial.
    grid = np.linspace(breaks[:-1], breaks[1:], per_span + 1).T
    grid[:-1, -1] = np.nextafter(breaks[1:-1], -np.inf)
    gap = curve.evaluate_checked(grid.ravel(), 0) - point
    d2 = np.einsum("ij,ij->i", gap, gap).reshape(grid.shape)
    padded = np.pad(d2, ((0, 0), (1, 1)), constant_values=np.inf)
    span, k = np.nonzero((d2 <= padded[:, :-2]) & (d2 <= padded[:, 2:]))
    low = grid[span, np.maximum(k - 1, 0)]
    high = grid[span, np.minimum(k + 1, per_span)]
    lam = grid[span, k]
    for _ in range(50):
        new = np.clip(_newton_step(curve, point, lam), low, high)
        done = np.all(np.abs(new - lam) <= 1e-15 * max(1.0, abs(breaks[0]), abs(breaks[-1])))
        lam = new
        if done:
            break
    lam = np.concatenate([lam, grid[span, k]])
    gap = curve.evaluate_checked(lam, 0) - point
    distances = np.sqrt(np.einsum("ij,ij->i", gap, gap))
    best = int(np.argmin(distances))
    return float(lam[best]), gap[best] + point, float(distances[best])
