"""Hermite splines (section 7.3.2, eq. 7.3-7.10): cubic segments fixed by end points and tangents.

A Hermite segment joins two neighbouring points P_k and P_{k+1}. It is the cubic
(eq. 7.4) in the local parameter λ ∈ [0, 1] that starts at P_k with tangent DP_k and ends
at P_{k+1} with tangent DP_{k+1} (the boundary conditions of eq. 7.7). Writing those four
conditions as one linear system gives the boundary matrix of eq. 7.8; its inverse is the
Hermite matrix M_H (eq. 7.9), and the row ``[λ³ λ² λ 1] M_H`` holds the four blending
functions (eq. 7.10).

This module derives all three with SymPy (:func:`hermite_boundary_matrix`,
:func:`hermite_matrix`, :func:`hermite_blending`) and evaluates whole splines with NumPy
(:class:`HermiteSpline`). Because tangents are hard to supply by hand, as the chapter
remarks, :func:`cardinal_tangents` estimates them from the neighbouring points
(Catmull-Rom at tension 0, :func:`catmull_rom`).

Beyond the chapter, on the same Hermite form: a :class:`HermiteSpline` on uneven knots
(``knots=``, SciPy's ``CubicHermiteSpline``), the uniform, centripetal and chordal
Catmull-Rom splines (``catmull_rom(points, alpha)``, Yuksel, Schaefer and Keyser,
"Parameterization and applications of Catmull-Rom curves", CAD 43(7), 2011) and the
Kochanek-Bartels spline with tension, continuity and bias (:func:`kochanek_bartels`,
SIGGRAPH 1984).

Conventions
-----------
* Points and tangents are rows, shape ``(n+1, dim)`` with ``dim`` 2 or 3. An evaluator
  given ``m`` parameters returns ``(m, dim)``; given a scalar, ``(dim,)``.
* Global and local λ. The chapter's λ in eq. 7.4-7.10 is local to one segment, over
  [0, 1]. A :class:`HermiteSpline` is a :class:`course.curve.Curve` called with one global
  parameter ``lam`` over ``[0, n]``: segment k covers ``[k, k+1]`` and its local parameter
  is ``lam - k``. Because every segment has unit length, the derivatives with respect to
  the global and the local parameter agree, and the tangents DP_k are derivatives with
  respect to either. (This is also SciPy's
  ``CubicHermiteSpline(np.arange(n+1), points, tangents)``.) Given ``knots``
  λ_0 < ... < λ_n, segment k covers ``[λ_k, λ_{k+1}]`` instead, and the tangents are
  derivatives with respect to the global λ.
* Segments are half-open ``[k, k+1)`` and the last one is closed, so ``lam = n`` belongs
  to segment n-1.
* The geometry vector is ordered ``[P_k, P_{k+1}, DP_k, DP_{k+1}]`` and the power row
  ``[λ³, λ², λ, 1]``, as in the chapter; another ordering gives a different-looking M_H.

Notes on the chapter
--------------------
* Eq. 7.3 writes the sum ``Σ a_i λ^i`` up to ``n``, the number of the last point. A Hermite
  segment is a *cubic*: the sum runs to 3, as its expansion in eq. 7.4 shows.
* Before eq. 7.6 the chapter speaks of "the derivative at point P(u) with respect to u";
  the derivative meant is ``P'(λ) = dP/dλ``, with respect to the segment parameter λ.
"""

import numbers
from functools import cache

import numpy as np

from course._symbols import lam_symbol, lambdify_into
from course._validation import (
    as_float_array,
    as_parameters,
    as_points,
    check_finite,
    shape_result,
)
from course.curve import Curve, PiecewiseCurve, read_only

__all__ = [
    "HermiteSpline",
    "cardinal_tangents",
    "catmull_rom",
    "catmull_rom_knots",
    "hermite_blending",
    "hermite_boundary_matrix",
    "hermite_matrix",
    "kochanek_bartels",
]

#: Why a Hermite spline needs two points: each segment joins P_k to P_{k+1} (eq. 7.7).
_TWO_POINTS_RULE = "a Hermite segment joins two points P_k and P_{k+1}, eq. 7.7"


# --------------------------------------------------------------------------- derivation


def _power_basis_row():
    """Return the row ``[λ³, λ², λ, 1]`` of eq. 7.5 as a 1 x 4 SymPy matrix."""
    import sympy

    lam = lam_symbol()
    return sympy.Matrix([[lam**3, lam**2, lam, 1]])


@cache
def hermite_boundary_matrix():
    """Return the 4 x 4 boundary matrix of eq. 7.8, derived from eq. 7.5-7.7.

    Returns
    -------
    sympy.ImmutableMatrix
        The matrix B with ``[P_k, P_{k+1}, DP_k, DP_{k+1}]^T = B [a_3, a_2, a_1, a_0]^T``.

    Notes
    -----
    The rows are the power row of eq. 7.5, ``[λ³ λ² λ 1]``, and its derivative of
    eq. 7.6, ``[3λ² 2λ 1 0]``, each taken at λ = 0 and λ = 1, in the order of the
    geometry vector (eq. 7.7):

    .. math::

        P(0) = P_k,\\quad P(1) = P_{k+1},\\quad P'(0) = DP_k,\\quad P'(1) = DP_{k+1}.

    Nothing is typed in: the matrix is the result of these substitutions.

    Examples
    --------
    >>> hermite_boundary_matrix().tolist()
    [[0, 0, 0, 1], [1, 1, 1, 1], [0, 0, 1, 0], [3, 2, 1, 0]]
    """
    import sympy

    lam = lam_symbol()
    row = _power_basis_row()
    slope = row.diff(lam)
    rows = [row.subs(lam, 0), row.subs(lam, 1), slope.subs(lam, 0), slope.subs(lam, 1)]
    return sympy.ImmutableMatrix(sympy.Matrix.vstack(*rows))


@cache
def hermite_matrix():
    """Return the Hermite matrix M_H of eq. 7.9, the inverse of the boundary matrix.

    Returns
    -------
    sympy.ImmutableMatrix
        M_H, with ``[a_3, a_2, a_1, a_0]^T = M_H [P_k, P_{k+1}, DP_k, DP_{k+1}]^T``.

    Notes
    -----
    SymPy inverts :func:`hermite_boundary_matrix` exactly. With the chapter's orderings
    (power row ``[λ³ λ² λ 1]``, geometry vector ``[P_k, P_{k+1}, DP_k, DP_{k+1}]``) the
    result is the standard matrix

    .. math::

        M_H = \\begin{pmatrix} 2 & -2 & 1 & 1 \\\\ -3 & 3 & -2 & -1 \\\\
              0 & 0 & 1 & 0 \\\\ 1 & 0 & 0 & 0 \\end{pmatrix}.

    Examples
    --------
    >>> hermite_matrix() * hermite_boundary_matrix() == hermite_boundary_matrix().eye(4)
    True
    """
    return hermite_boundary_matrix().inv()


@cache
def hermite_blending():
    """Return the four Hermite blending functions of eq. 7.10 as SymPy expressions in λ.

    Returns
    -------
    tuple of sympy.Expr
        ``(H_0, H_1, H_2, H_3)``, the coefficients of ``P_k, P_{k+1}, DP_k, DP_{k+1}`` in
        ``P(λ) = H_0 P_k + H_1 P_{k+1} + H_2 DP_k + H_3 DP_{k+1}``, in
        ``sympy.Symbol('lambda')``.

    Notes
    -----
    They are the entries of the row ``[λ³ λ² λ 1] M_H``:

    .. math::

        H_0 = 2λ^3 - 3λ^2 + 1,\\quad H_1 = -2λ^3 + 3λ^2,\\quad
        H_2 = λ^3 - 2λ^2 + λ,\\quad H_3 = λ^3 - λ^2.

    Each one is 1 in exactly one of the four boundary conditions of eq. 7.7 and 0 in the
    other three; ``H_0 + H_1 = 1``.

    Examples
    --------
    >>> h0, h1, h2, h3 = hermite_blending()
    >>> h0 + h1
    1
    """
    import sympy

    row = _power_basis_row() * hermite_matrix()
    return tuple(sympy.expand(entry) for entry in row)


# ------------------------------------------------------------------------ numeric forms


@cache
def _hermite_matrix_ascending():
    """Return M_H as a read-only float array with its rows in ascending powers [a0..a3].

    ``coefficients[k, p]`` of :class:`HermiteSpline` multiplies ``s**p`` (the layout of
    PiecewiseCurve), while eq. 7.9 produces ``[a3, a2, a1, a0]``; reversing the rows
    of M_H once turns the one into the other.
    """
    matrix = np.array(hermite_matrix().tolist(), dtype=np.float64)[::-1].copy()
    matrix.flags.writeable = False
    return matrix


@cache
def _blending_functions():
    """Return the lambdified blending functions of eq. 7.10: ``f(lam, out=(4, m))``."""
    return lambdify_into([lam_symbol()], hermite_blending())


# ------------------------------------------------------------------------------ splines


class HermiteSpline(PiecewiseCurve):
    """A piecewise cubic Hermite spline through given points with given tangents (eq. 7.10).

    A :class:`course.curve.PiecewiseCurve`: ``spline(lam, nu=0)`` gives the point or its
    nu-th derivative with respect to λ, ``spline.derivative(nu)`` that derivative as a
    curve (P' is piecewise quadratic and continuous, the spline being C1; P'' is
    piecewise linear and generally jumps at the points).

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        The points P_0 ... P_n as rows, ``dim`` 2 or 3, at least two of them.
    tangents : array_like, shape (n+1, dim)
        The tangent DP_k at each point, the derivative dP/dλ of the curve there (the one
        leaving P_k, where ``incoming`` is given).
    knots : array_like, shape (n+1,), optional
        Strictly increasing parameters λ_0 < ... < λ_n of the points (beyond the chapter:
        uneven segments, SciPy's ``CubicHermiteSpline(knots, points, tangents)``). By
        default 0, 1, ..., n, the chapter's unit segments.
    incoming : array_like, shape (n+1, dim), optional
        The tangent arriving at each point, where it differs from the one leaving it (a
        corner, as a Kochanek-Bartels spline with continuity c != 0 makes). By default
        the same as ``tangents``, which makes the spline C1.

    Attributes
    ----------
    points, control_points : numpy.ndarray, shape (n+1, dim)
        The same read-only copy of the points.
    tangents : numpy.ndarray, shape (n+1, dim)
        A read-only copy of the tangents.
    incoming : numpy.ndarray, shape (n+1, dim)
        The tangents arriving at the points (read-only; ``tangents`` unless given).
    knots : numpy.ndarray, shape (n+1,)
        λ_0 ... λ_n, read-only; the same as :attr:`breaks`.
    n : int
        The number of segments (one fewer than the points).
    domain : tuple of float
        ``(λ_0, λ_n)``: ``(0.0, float(n))`` by default.
    coefficients : numpy.ndarray, shape (n, 4, dim)
        ``coefficients[k, p]`` multiplies ``s**p`` on segment k, ``s = lam - λ_k``: for unit
        segments that is ``[a_0, a_1, a_2, a_3]`` of eq. 7.4, the reverse of the chapter's
        vector in eq. 7.5.

    Raises
    ------
    ValueError
        If the shapes differ or are not ``(n+1, dim)`` with ``n >= 1`` and ``dim`` 2 or 3,
        if a coordinate is NaN or infinite, or if ``knots`` is not one strictly increasing
        parameter per point.
    TypeError
        If ``points``, ``tangents``, ``knots`` or ``incoming`` is not numeric.

    Notes
    -----
    Segment k is eq. 7.10 in the local parameter s = λ - k of the global λ ∈ [0, n]:

    .. math::

        P(λ) = [s^3\\ s^2\\ s\\ 1]\\, M_H\\, [P_k\\ P_{k+1}\\ DP_k\\ DP_{k+1}]^T,
        \\qquad k \\le λ \\le k + 1.

    Every segment has unit length in λ, so derivatives with respect to the global and the
    local parameter agree. On uneven knots, segment k has length h_k = λ_{k+1} - λ_k and
    the local parameter is u = (λ - λ_k) / h_k; the chain rule gives dP/du = h_k dP/dλ,
    so eq. 7.10 is used with the tangents h_k DP_k and h_k DP_{k+1}, and its coefficient
    of u^p becomes that of s^p, s = λ - λ_k, on division by h_k^p. The coefficients
    ``M_H G_k`` (eq. 7.9) are computed once per segment when the spline is built, with
    M_H derived by SymPy; evaluation is Horner's rule on the segment each parameter
    falls in. Each segment depends on its own two
    points and tangents only (local control): moving P_k or DP_k changes segments k-1
    and k and nothing else.

    Examples
    --------
    >>> points = [[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]]
    >>> tangents = [[1.0, 1.0], [1.0, 0.0], [0.0, -1.0]]
    >>> spline = HermiteSpline(points, tangents)
    >>> spline.domain
    (0.0, 2.0)
    >>> bool(np.allclose(spline([0.0, 1.0, 2.0]), points))
    True
    >>> bool(np.allclose(spline([0.0, 1.0, 2.0], nu=1), tangents))
    True

    On uneven knots the points are reached at λ_k, with the tangents as dP/dλ there:

    >>> uneven = HermiteSpline(points, tangents, knots=[0.0, 0.5, 2.0])
    >>> uneven.domain, bool(np.allclose(uneven([0.5, 2.0], nu=1), tangents[1:]))
    ((0.0, 2.0), True)
    """

    section = "7.3.2"
    basis_kind = "hermite"
    #: H_0 + H_1 = 1, but the tangents' H_2, H_3 add to that: no partition of unity.
    basis_sums_to_one = False
    #: The four blending functions live on one segment, 0 <= λ <= 1 (eq. 7.10).
    basis_domain = (0.0, 1.0)

    def __init__(self, points, tangents, knots=None, incoming=None):
        points = as_points(points, "points", min_points=2, rule=_TWO_POINTS_RULE)
        tangents = _as_tangents(tangents, points, "tangents")
        arriving = tangents if incoming is None else _as_tangents(incoming, points, "incoming")
        self.n = points.shape[0] - 1
        self.tangents = read_only(tangents)
        self.incoming = self.tangents if incoming is None else read_only(arriving)
        if knots is None:
            knots, h = np.arange(self.n + 1, dtype=np.float64), None
        else:
            knots = _as_knots(knots, self.n + 1)
            h = np.diff(knots)[:, None]
        self.knots = read_only(knots)
        # Geometry vectors G_k = [P_k, P_{k+1}, DP_k, DP_{k+1}] of every segment, (n, 4, dim),
        # with the tangents as dP/du = h_k dP/dλ in the segment's own parameter u.
        leaving, arriving = tangents[:-1], arriving[1:]
        if h is not None:
            leaving, arriving = h * leaving, h * arriving
        geometry = np.stack([points[:-1], points[1:], leaving, arriving], axis=1)
        coefficients = _hermite_matrix_ascending() @ geometry  # in powers of u
        if h is not None:
            coefficients /= h[:, :, None] ** np.arange(4)[None, :, None]  # u^p = s^p / h^p
        self._setup(knots, coefficients, points)

    @property
    def points(self):
        """The points P_0 ... P_n the spline passes through (read-only rows)."""
        return self.control_points

    @staticmethod
    def basis_labels(count=4):
        """The names H_0 ... H_3 of eq. 7.10's functions, each with what it weights."""
        return "H_j", [r"$H_0(\lambda)$ of $P_k$", r"$H_1(\lambda)$ of $P_{k+1}$",
                       r"$H_2(\lambda)$ of $DP_k$", r"$H_3(\lambda)$ of $DP_{k+1}$"][:count]

    @staticmethod
    def basis(lam):
        """Evaluate the four blending functions of eq. 7.10 at local parameters ``lam``.

        Parameters
        ----------
        lam : float or array_like
            Local parameters λ in ``[0, 1]``.

        Returns
        -------
        numpy.ndarray
            Shape ``(m, 4)`` for ``m`` parameters (``(4,)`` for a scalar): the columns are
            the weights of ``P_k, P_{k+1}, DP_k, DP_{k+1}``, for plotting them.

        Notes
        -----
        These are the lambdified :func:`hermite_blending`; on segment k the spline equals
        ``basis(lam - k) @ [P_k, P_{k+1}, DP_k, DP_{k+1}]``.
        """
        flat, shape = as_parameters(lam, (0.0, 1.0), name="lam")
        values = _blending_functions()(flat, out=np.empty((4, flat.shape[0])))
        return shape_result(values.T, shape)

    def _repr_fields(self):
        return [f"n={self.n} segments"] + Curve._repr_fields(self)


def _as_tangents(tangents, points, name):
    """Check one tangent row per point (eq. 7.7)."""
    tangents = as_points(tangents, name, min_points=1)
    if tangents.shape != points.shape:
        raise ValueError(
            f"{name} must have the same shape as points, one tangent DP_k per point P_k "
            f"(eq. 7.7); got {name} {tangents.shape} for points {points.shape}"
        )
    return tangents


def _as_knots(knots, count):
    """Check the parameters λ_0 < ... < λ_n of the points: one each, strictly increasing."""
    knots = check_finite(as_float_array(knots, "knots"), "knots")
    if knots.shape != (count,):
        raise ValueError(f"knots must hold one parameter λ_k per point, shape ({count},); "
                         f"got {knots.shape}")
    if np.any(np.diff(knots) <= 0):
        raise ValueError("knots must be strictly increasing (λ_k < λ_{k+1}): each segment "
                         "needs a positive length in λ")
    return knots


# ----------------------------------------------------------------------------- tangents


def _as_tension(tension):
    """Check the cardinal-spline tension: a real number in [0, 1]."""
    if isinstance(tension, bool) or not isinstance(tension, numbers.Real):
        raise TypeError(f"tension must be a real number in [0, 1], got {tension!r}")
    tension = float(tension)
    if not 0.0 <= tension <= 1.0:  # also refuses NaN
        raise ValueError(
            "tension must lie in [0, 1] (0 is Catmull-Rom, 1 gives zero tangents); "
            f"got {tension!r}"
        )
    return tension


def cardinal_tangents(points, tension=0.0):
    """Estimate the tangents DP_k from the neighbouring points (cardinal spline).

    The chapter notes that the tangents of a Hermite spline are often hard to supply.
    A cardinal spline takes them from the points themselves.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        The points P_0 ... P_n as rows, ``dim`` 2 or 3, at least two of them.
    tension : float, optional
        In ``[0, 1]``. 0 (the default) gives the Catmull-Rom spline; larger values shorten
        every tangent, and 1 makes them all zero.

    Returns
    -------
    numpy.ndarray, shape (n+1, dim)
        The tangents, ready for ``HermiteSpline(points, tangents)``.

    Raises
    ------
    ValueError
        If ``points`` has the wrong shape, fewer than two points or non-finite values, or
        if ``tension`` lies outside ``[0, 1]``.
    TypeError
        If ``points`` is not numeric or ``tension`` is not a real number.

    Notes
    -----
    Interior points use the central difference over their two neighbours,

    .. math::

        DP_k = \\frac{1 - t}{2} (P_{k+1} - P_{k-1}), \\qquad 0 < k < n,

    which at unit parameter spacing is the slope of the chord through the neighbours.
    An end point has only one neighbour, so it uses the one-sided difference:

    .. math::

        DP_0 = (1 - t)(P_1 - P_0), \\qquad DP_n = (1 - t)(P_n - P_{n-1}).

    With two points and ``t = 0`` the spline is the straight segment P_0P_1 traversed at
    constant speed. Negative tensions, which some texts allow, are refused here: they
    lengthen the tangents and make the curve overshoot and loop.

    Examples
    --------
    >>> cardinal_tangents([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]).tolist()
    [[1.0, 1.0], [1.0, 0.0], [1.0, -1.0]]
    """
    points = as_points(points, "points", min_points=2, rule=_TWO_POINTS_RULE)
    scale = 1.0 - _as_tension(tension)
    tangents = np.empty_like(points)
    tangents[1:-1] = 0.5 * scale * (points[2:] - points[:-2])
    tangents[0] = scale * (points[1] - points[0])
    tangents[-1] = scale * (points[-1] - points[-2])
    return tangents


def _as_alpha(alpha):
    """Check the Catmull-Rom knot exponent: a real number in [0, 1]."""
    if isinstance(alpha, bool) or not isinstance(alpha, numbers.Real):
        raise TypeError(f"alpha must be a real number in [0, 1]; got {alpha!r}")
    alpha = float(alpha)
    if not 0.0 <= alpha <= 1.0:  # also refuses NaN
        raise ValueError("alpha must lie in [0, 1]: 0 uniform, 0.5 centripetal, 1 chordal; "
                         f"got {alpha!r}")
    return alpha


def catmull_rom_knots(points, alpha=0.0):
    """The parameters λ_0 = 0, λ_{k+1} = λ_k + |P_{k+1} - P_k|^α of a Catmull-Rom spline.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        P_0 ... P_n, dim 2 or 3, at least two.
    alpha : float, default 0
        In [0, 1]: 0 gives the chapter's 0, 1, ..., n; 0.5 centripetal; 1 chord length.

    Returns
    -------
    numpy.ndarray, shape (n+1,)

    Raises
    ------
    ValueError
        If two consecutive points coincide and α > 0 (a segment of zero length), or for
        the errors of ``points`` and ``alpha``.
    """
    points = as_points(points, "points", min_points=2, rule=_TWO_POINTS_RULE)
    alpha = _as_alpha(alpha)
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
    if alpha > 0 and np.any(steps == 0):
        k = int(np.argmax(steps == 0))
        raise ValueError(f"points: P_{k} and P_{k + 1} coincide, so the segment between them "
                         f"has zero length and no parameter step (alpha = {alpha:g})")
    return np.concatenate([[0.0], np.cumsum(steps ** alpha)])


def catmull_rom(points, alpha=0.0):
    r"""Return the Catmull-Rom spline through ``points`` with knot exponent ``alpha``.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        The points P_0 ... P_n as rows, ``dim`` 2 or 3, at least two of them.
    alpha : float, default 0
        0: uniform, the chapter's unit segments, with the tangents
        ``cardinal_tangents(points, tension=0)``; 0.5: centripetal; 1: chordal (beyond
        the chapter). The knots are :func:`catmull_rom_knots`.

    Returns
    -------
    HermiteSpline
        Through every point, C1, on the domain ``[0, n]`` for α = 0 and ``[0, λ_n]``
        otherwise.

    Raises
    ------
    ValueError
        For fewer than two points, ``alpha`` outside [0, 1], or two consecutive equal
        points with α > 0.
    TypeError
        If ``points`` or ``alpha`` is not numeric.

    Notes
    -----
    On an interior segment the uniform spline is the classical Catmull-Rom form
    ``P(s) = ½ [1 s s² s³] C [P_{k-1} P_k P_{k+1} P_{k+2}]^T`` with
    ``C = [[0, 2, 0, 0], [-1, 0, 1, 0], [2, -5, 4, -1], [-1, 3, -3, 1]]``.

    Yuksel, Schaefer and Keyser (2011) show that α = ½ is the only choice for which no
    segment has a cusp or crosses itself, and that it stays closer to the control
    polygon. The tangent at an interior point is that of the Barry-Goldman pyramid, the
    derivative at λ_k of the quadratic through the three points,

    .. math::

        T_k = \frac{P_k - P_{k-1}}{λ_k - λ_{k-1}} - \frac{P_{k+1} - P_{k-1}}{λ_{k+1} - λ_{k-1}}
              + \frac{P_{k+1} - P_k}{λ_{k+1} - λ_k},

    which for α = 0 is the chapter's (P_{k+1} - P_{k-1})/2. At the ends the one-sided
    difference (P_1 - P_0)/(λ_1 - λ_0), as in :func:`cardinal_tangents`.
    """
    points = as_points(points, "points", min_points=2, rule=_TWO_POINTS_RULE)
    if _as_alpha(alpha) == 0.0:
        return HermiteSpline(points, cardinal_tangents(points, tension=0.0))
    knots = catmull_rom_knots(points, alpha)
    h = np.diff(knots)[:, None]
    slope = np.diff(points, axis=0) / h
    tangents = np.empty_like(points)
    tangents[0], tangents[-1] = slope[0], slope[-1]
    if len(points) > 2:
        tangents[1:-1] = (slope[:-1] + slope[1:]
                          - (points[2:] - points[:-2]) / (knots[2:] - knots[:-2])[:, None])
    return HermiteSpline(points, tangents, knots=knots)


def _as_tcb(value, name):
    """Check a Kochanek-Bartels parameter: a real number in [-1, 1]."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number in [-1, 1]; got {value!r}")
    value = float(value)
    if not -1.0 <= value <= 1.0:  # also refuses NaN
        raise ValueError(f"{name} must lie in [-1, 1]; got {value!r}")
    return value


def kochanek_bartels(points, tension=0.0, continuity=0.0, bias=0.0):
    r"""Return the Kochanek-Bartels (TCB) spline through ``points``.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        P_0 ... P_n, dim 2 or 3, at least two, at λ = 0, 1, ..., n.
    tension, continuity, bias : float, default 0
        Each in [-1, 1]. t: 1 tightens the curve to zero tangents, -1 slackens it;
        c: 0 keeps the tangent continuous, ±1 makes corners; b: +1 leans the tangent
        towards the incoming chord, -1 towards the outgoing one.

    Returns
    -------
    HermiteSpline
        On [0, n]; with c != 0 its ``incoming`` tangents differ from ``tangents``, so the
        tangent jumps at the interior points.

    Raises
    ------
    ValueError
        For fewer than two points or a parameter outside [-1, 1].
    TypeError
        If ``points`` or a parameter is not numeric.

    Notes
    -----
    Kochanek and Bartels (1984), with the chords d⁻ = P_k - P_{k-1} and d⁺ = P_{k+1} - P_k,
    take the tangent leaving P_k and the one arriving at it as

    .. math::

        T^{out}_k = \frac{(1-t)(1+b)(1-c)}{2} d^- + \frac{(1-t)(1-b)(1+c)}{2} d^+, \qquad
        T^{in}_k  = \frac{(1-t)(1+b)(1+c)}{2} d^- + \frac{(1-t)(1-b)(1-c)}{2} d^+.

    With t = c = b = 0 both are (P_{k+1} - P_{k-1})/2, the Catmull-Rom tangent; the end
    points use (1 - t) times their one chord, as :func:`cardinal_tangents`.
    """
    points = as_points(points, "points", min_points=2, rule=_TWO_POINTS_RULE)
    t, c, b = (_as_tcb(tension, "tension"), _as_tcb(continuity, "continuity"),
               _as_tcb(bias, "bias"))
    chords = np.diff(points, axis=0)
    leaving, arriving = np.empty_like(points), np.empty_like(points)
    leaving[0] = arriving[0] = (1 - t) * chords[0]
    leaving[-1] = arriving[-1] = (1 - t) * chords[-1]
    before, after = chords[:-1], chords[1:]
    leaving[1:-1] = (1 - t) / 2 * ((1 + b) * (1 - c) * before + (1 - b) * (1 + c) * after)
    arriving[1:-1] = (1 - t) / 2 * ((1 + b) * (1 + c) * before + (1 - b) * (1 - c) * after)
    return HermiteSpline(points, leaving, incoming=None if c == 0.0 else arriving)
