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

Conventions
-----------
* Points and tangents are rows, shape ``(n+1, dim)`` with ``dim`` 2 or 3. An evaluator
  given ``m`` parameters returns ``(m, dim)``; given a scalar, ``(dim,)``.
* Segment k runs over the global parameter ``u ∈ [k, k+1]`` with local parameter
  ``λ = u - k``, so the spline's domain is ``[0, n]``. Because every segment has unit
  length in u, ``dP/du = dP/dλ`` and the tangents DP_k are derivatives with respect to
  either. (This is also SciPy's ``CubicHermiteSpline(np.arange(n+1), points, tangents)``.)
* Segments are half-open ``[k, k+1)`` and the last one is closed, so ``u = n`` belongs to
  segment n-1.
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
from functools import lru_cache

import numpy as np

from course._piecewise import PiecewisePolynomial
from course._symbols import lam_symbol, lambdify_vectorised
from course._validation import as_parameters, as_points, shape_result

__all__ = [
    "HermiteDerivative",
    "HermiteSpline",
    "cardinal_tangents",
    "catmull_rom",
    "hermite_blending",
    "hermite_boundary_matrix",
    "hermite_matrix",
]

#: Why a Hermite spline needs two points: each segment joins P_k to P_{k+1} (eq. 7.7).
_TWO_POINTS_RULE = "a Hermite segment joins two points P_k and P_{k+1}, eq. 7.7"


# --------------------------------------------------------------------------- derivation


def _power_row():
    """Return the row ``[λ³, λ², λ, 1]`` of eq. 7.5 as a 1 x 4 SymPy matrix."""
    import sympy

    lam = lam_symbol()
    return sympy.Matrix([[lam**3, lam**2, lam, 1]])


@lru_cache(maxsize=None)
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
    row = _power_row()
    slope = row.diff(lam)
    rows = [row.subs(lam, 0), row.subs(lam, 1), slope.subs(lam, 0), slope.subs(lam, 1)]
    return sympy.ImmutableMatrix(sympy.Matrix.vstack(*rows))


@lru_cache(maxsize=None)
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


@lru_cache(maxsize=None)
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

    row = _power_row() * hermite_matrix()
    return tuple(sympy.expand(entry) for entry in row)


# ------------------------------------------------------------------------ numeric forms


@lru_cache(maxsize=None)
def _hermite_matrix_ascending():
    """Return M_H as a read-only float array with its rows in ascending powers [a0..a3].

    ``coefficients[k, p]`` of :class:`HermiteSpline` multiplies ``s**p`` (the layout of
    PiecewisePolynomial), while eq. 7.9 produces ``[a3, a2, a1, a0]``; reversing the rows
    of M_H once turns the one into the other.
    """
    matrix = np.array(hermite_matrix().tolist(), dtype=np.float64)[::-1].copy()
    matrix.flags.writeable = False
    return matrix


@lru_cache(maxsize=None)
def _blending_functions():
    """Return the lambdified blending functions of eq. 7.10, one NumPy callable each."""
    lam = lam_symbol()
    return tuple(lambdify_vectorised([lam], expr) for expr in hermite_blending())


def _evaluate(poly, u, domain):
    """Check ``u`` against ``domain``, evaluate ``poly`` and shape the result."""
    flat, shape = as_parameters(u, domain, name="u")
    return shape_result(poly(flat), shape)


# ------------------------------------------------------------------------------ splines


class HermiteSpline:
    """A piecewise cubic Hermite spline through given points with given tangents (eq. 7.10).

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        The points P_0 ... P_n as rows, ``dim`` 2 or 3, at least two of them.
    tangents : array_like, shape (n+1, dim)
        The tangent DP_k at each point, the derivative of the curve there.

    Attributes
    ----------
    points, tangents : numpy.ndarray, shape (n+1, dim)
        Float copies of the input.
    n : int
        The number of segments (one fewer than the points).
    domain : tuple of float
        ``(0.0, float(n))``.
    coefficients : numpy.ndarray, shape (n, 4, dim)
        ``coefficients[k, p]`` multiplies ``s**p`` on segment k, ``s = u - k``: that is
        ``[a_0, a_1, a_2, a_3]`` of eq. 7.4, the reverse of the chapter's vector in eq. 7.5.

    Raises
    ------
    ValueError
        If the shapes differ or are not ``(n+1, dim)`` with ``n >= 1`` and ``dim`` 2 or 3,
        or if a coordinate is NaN or infinite.
    TypeError
        If ``points`` or ``tangents`` is not numeric.

    Notes
    -----
    Segment k is eq. 7.10 with the local parameter λ = u - k:

    .. math::

        P(u) = [λ^3\\ λ^2\\ λ\\ 1]\\, M_H\\, [P_k\\ P_{k+1}\\ DP_k\\ DP_{k+1}]^T,
        \\qquad k \\le u \\le k + 1.

    The coefficients ``M_H G_k`` (eq. 7.9) are computed once per segment when the spline
    is built, with M_H derived by SymPy; evaluation is Horner's rule on the segment each
    parameter falls in. Each segment depends on its own two points and tangents only
    (local control): moving P_k or DP_k changes segments k-1 and k and nothing else.
    Neighbouring segments share a point and a tangent, so the spline is C1; its second
    derivative generally jumps at the points.

    Examples
    --------
    >>> points = [[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]]
    >>> tangents = [[1.0, 1.0], [1.0, 0.0], [0.0, -1.0]]
    >>> spline = HermiteSpline(points, tangents)
    >>> spline.domain
    (0.0, 2.0)
    >>> bool(np.allclose(spline([0.0, 1.0, 2.0]), points))
    True
    >>> bool(np.allclose(spline.derivative()([0.0, 1.0, 2.0]), tangents))
    True
    """

    def __init__(self, points, tangents):
        self.points = as_points(points, "points", min_points=2, rule=_TWO_POINTS_RULE)
        self.tangents = as_points(tangents, "tangents", min_points=1)
        if self.tangents.shape != self.points.shape:
            raise ValueError(
                "tangents must have the same shape as points, one tangent DP_k per point P_k "
                f"(eq. 7.7); got tangents {self.tangents.shape} for points {self.points.shape}"
            )
        self.n = self.points.shape[0] - 1
        self.domain = (0.0, float(self.n))
        # Geometry vectors G_k = [P_k, P_{k+1}, DP_k, DP_{k+1}] of every segment, (n, 4, dim).
        geometry = np.stack(
            [self.points[:-1], self.points[1:], self.tangents[:-1], self.tangents[1:]], axis=1
        )
        self.coefficients = _hermite_matrix_ascending() @ geometry
        self._poly = PiecewisePolynomial(np.arange(self.n + 1, dtype=np.float64), self.coefficients)

    def __call__(self, u):
        """Evaluate the spline at ``u`` in ``[0, n]``.

        Parameters
        ----------
        u : float or array_like
            Global parameters; segment k covers ``[k, k+1]``.

        Returns
        -------
        numpy.ndarray
            Shape ``(dim,)`` for a scalar, ``u.shape + (dim,)`` otherwise.

        Raises
        ------
        ValueError
            If a parameter lies outside ``[0, n]`` by more than round-off, or is NaN/inf.
        TypeError
            If ``u`` is not numeric.
        """
        return _evaluate(self._poly, u, self.domain)

    def derivative(self):
        """Return the first derivative P'(u) as a callable :class:`HermiteDerivative`."""
        return HermiteDerivative(self._poly.derivative(), self.domain, order=1)

    @staticmethod
    def blending(lam):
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
        ``blending(u - k) @ [P_k, P_{k+1}, DP_k, DP_{k+1}]``.
        """
        flat, shape = as_parameters(lam, (0.0, 1.0), name="lam")
        values = np.column_stack([function(flat) for function in _blending_functions()])
        return shape_result(values, shape)

    def __repr__(self):
        return f"HermiteSpline(n={self.n}, dim={self.points.shape[1]}, domain={self.domain})"


class HermiteDerivative:
    """A derivative of a :class:`HermiteSpline`, evaluated like the spline itself.

    Returned by :meth:`HermiteSpline.derivative`; not usually built directly.

    Parameters
    ----------
    poly : course._piecewise.PiecewisePolynomial
        The derivative's coefficients in the local variable ``s = u - k``.
    domain : tuple of float
        The spline's domain ``(0, n)``.
    order : int
        Which derivative this is (1 for P', 2 for P'').

    Notes
    -----
    P' is piecewise quadratic and continuous (the spline is C1); P'' is piecewise linear
    and generally jumps at the points.
    """

    def __init__(self, poly, domain, order):
        self._poly = poly
        self.domain = domain
        self.order = order

    def __call__(self, u):
        """Evaluate at ``u`` in the spline's domain; shapes as :meth:`HermiteSpline.__call__`."""
        return _evaluate(self._poly, u, self.domain)

    def derivative(self):
        """Return the next derivative."""
        return HermiteDerivative(self._poly.derivative(), self.domain, self.order + 1)

    def __repr__(self):
        return f"HermiteDerivative(order={self.order}, domain={self.domain})"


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


def catmull_rom(points):
    """Return the Catmull-Rom spline through ``points``: a Hermite spline with tangents
    ``cardinal_tangents(points, tension=0)``.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        The points P_0 ... P_n as rows, ``dim`` 2 or 3, at least two of them.

    Returns
    -------
    HermiteSpline
        Through every point, C1, on the domain ``[0, n]``.

    Notes
    -----
    On an interior segment this is the classical Catmull-Rom form
    ``P(s) = ½ [1 s s² s³] C [P_{k-1} P_k P_{k+1} P_{k+2}]^T`` with
    ``C = [[0, 2, 0, 0], [-1, 0, 1, 0], [2, -5, 4, -1], [-1, 3, -3, 1]]``.
    """
    return HermiteSpline(points, cardinal_tangents(points, tension=0.0))
