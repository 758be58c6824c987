"""Bézier curves and surfaces (section 7.4, eq. 7.11-7.15).

A Bézier curve of degree n blends its n+1 control points P_0 ... P_n with the Bernstein
polynomials (eq. 7.11-7.13)::

    P(λ) = Σ_{i=0}^{n} P_i B_{i,n}(λ),   B_{i,n}(λ) = nCi λ^i (1-λ)^(n-i),   0 <= λ <= 1

and a Bézier surface blends an (m+1) x (n+1) grid of control points with products of two
such families (eq. 7.15).

The module holds both halves of each idea, so that a reader sees the formula become code:

* SymPy derivations, cached: :func:`bernstein` (eq. 7.12 with the binomial of eq. 7.13),
  :func:`bernstein_recursive` (eq. 7.14) and :func:`bezier_matrix` (the power-basis matrix,
  in the row-vector convention ``[λ^3 λ^2 λ 1]`` of the Hermite form, eq. 7.5).
* Numeric classes: :class:`BezierCurve` (evaluation, Bernstein basis, de Casteljau
  construction, hodograph, splitting, degree elevation) and :class:`BezierSurface`.

How the curve is evaluated quickly
----------------------------------
Lambdifying the Bernstein polynomials in power form is slow (every ``λ**i`` is a call to
``pow``) and loses accuracy at high degree. Instead SymPy rewrites each B_{i,n} as a
monomial ``c_i λ^i μ^(n-i)`` in λ and μ = 1 - λ; dividing by μ^n turns the curve into a
polynomial in t = λ/μ, whose nested (Horner) form SymPy builds and ``lambdify`` compiles::

    P(λ) = μ^n (a_0 + t (a_1 + t (a_2 + ... + t a_n))),   a_i = c_i P_i,   (λ <= 1/2)

For λ > 1/2 the same function runs on the reversed coefficients with t = μ/λ and the
factor λ^n (the symmetry B_{i,n}(λ) = B_{n-i,n}(1-λ)), so that t <= 1 always: every
term is then a Bernstein weight times P_i, and the rounding error stays of the size of
de Casteljau's. For λ < 1/2 the rounding of 1 - λ, which would enter every term n times,
is corrected to first order. This is a variant of the scheme of Volk and Schumaker that
the ``bezier`` package uses: dividing by μ^n first leaves two array operations per
degree and coordinate. The a_i are ``(dim, 1)`` columns, so one call of the lambdified
function serves every coordinate, and the parameters go through in chunks that keep the
temporaries in the CPU cache. At degree 40 the result stays within 2e-15 max|P| of a
50-digit evaluation.

Conventions
-----------
* Control points are rows, shape ``(n+1, dim)`` with ``dim`` 2 or 3; the degree is n.
  Evaluating at ``m`` parameters gives ``(m, dim)``; at a scalar, ``(dim,)``.
* The parameter is ``lam`` (the chapter's λ) on the closed interval [0, 1]; a surface's
  second parameter is ``gam`` (γ). Values outside [0, 1] by more than round-off are refused.
* A single control point (degree 0) is accepted and gives a constant curve, so that the
  hodograph of a line segment is again a curve; the properties of section 7.4.2 need n >= 1.
"""

import functools

import numpy as np

from course._symbols import lam_symbol
from course._validation import (
    as_float_array,
    as_int,
    as_parameters,
    as_points,
    check_finite,
    shape_result,
)

#: Parameters per chunk. 16k doubles (128 KiB) per temporary keep the work in the L2
#: cache and small enough for malloc to recycle the lambdified kernel's temporaries.
CHUNK = 1 << 14

#: The highest degree accepted. The nested form of a higher degree is too deep for
#: Python's parser, and a single curve of such a degree is of no practical use: join
#: several curves instead (a B-spline, section 7.5, does this).
MAX_DEGREE = 100

#: From this degree on, the rounding of 1 - λ (which enters each term n times) is
#: corrected; below it, that error is no larger than the other roundings. At degree 20 the
#: correction halves the worst error, and it keeps degree 40 within 2e-15 of exact.
_COMPENSATE_FROM = 8

_UNIT_INTERVAL = (0.0, 1.0)


# ---------------------------------------------------------------------------------------
# SymPy derivations (eq. 7.12-7.14)
# ---------------------------------------------------------------------------------------


def _check_index(i, n):
    """Validate the index pair of B_{i,n}; return them as ints."""
    n = as_int(n, "n", minimum=0, rule="the degree n of B_{i,n} is a non-negative integer")
    i = as_int(i, "i", minimum=0, rule="B_{i,n} is defined for 0 <= i <= n")
    if i > n:
        raise ValueError(
            f"i must be at most n (B_{{i,n}} is defined for 0 <= i <= n); got i={i}, n={n}"
        )
    return i, n


def bernstein(i, n):
    r"""The Bernstein blending function B_{i,n}(λ) of eq. 7.12, as a SymPy expression.

    Parameters
    ----------
    i : int
        Index of the control point it weights, 0 <= i <= n.
    n : int
        Degree of the curve (one less than the number of control points).

    Returns
    -------
    sympy.Expr
        ``nCi * λ**i * (1 - λ)**(n - i)`` in ``sympy.Symbol('lambda')``.

    Raises
    ------
    TypeError
        If ``i`` or ``n`` is not an integer.
    ValueError
        If ``n < 0`` or ``i`` is outside ``0 <= i <= n``.

    Notes
    -----
    .. math::

        B_{i,n}(\lambda) = {}^nC_i\, \lambda^i (1-\lambda)^{n-i},
        \qquad {}^nC_i = \frac{n!}{i!\,(n-i)!}

    The binomial is computed from the factorials of eq. 7.13. The expression is cached.

    Examples
    --------
    >>> import sympy
    >>> lam = sympy.Symbol('lambda')
    >>> sympy.expand(bernstein(1, 3) - 3 * lam * (1 - lam)**2)
    0
    """
    return _bernstein(*_check_index(i, n))


@functools.lru_cache(maxsize=None)
def _bernstein(i, n):
    import sympy

    lam = lam_symbol()
    binomial = sympy.factorial(n) / (sympy.factorial(i) * sympy.factorial(n - i))  # eq. 7.13
    return binomial * lam**i * (1 - lam) ** (n - i)


def bernstein_recursive(i, n):
    r"""B_{i,n}(λ) built by the recursion of eq. 7.14, as a SymPy expression (unexpanded).

    Parameters
    ----------
    i : int
        Index, 0 <= i <= n.
    n : int
        Degree, n >= 0.

    Returns
    -------
    sympy.Expr
        The blending function, nested as the recursion builds it; ``sympy.expand`` of its
        difference with :func:`bernstein` is 0.

    Raises
    ------
    TypeError
        If ``i`` or ``n`` is not an integer.
    ValueError
        If ``n < 0`` or ``i`` is outside ``0 <= i <= n``.

    Notes
    -----
    .. math::

        B_{i,n}(\lambda) = (1-\lambda)\, B_{i,n-1}(\lambda)
                          + \lambda\, B_{i-1,n-1}(\lambda), \qquad 1 <= i < n,

    with the end cases :math:`B_{n,n} = \lambda^n` and :math:`B_{0,n} = (1-\lambda)^n`
    (so :math:`B_{0,0} = 1`). Each term of the sum passes the weight of one neighbour
    down a level, as one step of de Casteljau's construction does. Every (i, n) is
    built once and cached, so the cost is O(n^2), not exponential.

    **Note on the chapter.** The recursion is printed correctly in eq. 7.14: the factor
    (1-λ) goes with B_{i,n-1} and λ with B_{i-1,n-1}, and the range ``n > i >= 1`` is
    exactly the interior; the two end cases printed beneath it cover i = n and i = 0.
    The tests check the printed form against eq. 7.12 for every i <= n <= 8. (Equivalently
    one may run the interior formula for all 0 <= i <= n with B_{-1,n-1} = B_{n,n-1} = 0.)

    Examples
    --------
    >>> import sympy
    >>> sympy.expand(bernstein_recursive(2, 4) - bernstein(2, 4))
    0
    """
    return _bernstein_recursive(*_check_index(i, n))


@functools.lru_cache(maxsize=None)
def _bernstein_recursive(i, n):
    lam = lam_symbol()
    if i == n:
        return lam**n
    if i == 0:
        return (1 - lam) ** n
    return (1 - lam) * _bernstein_recursive(i, n - 1) + lam * _bernstein_recursive(i - 1, n - 1)


def bezier_matrix(n):
    r"""The power-basis matrix M of a degree-n Bézier curve, computed by SymPy.

    Parameters
    ----------
    n : int
        Degree, n >= 0.

    Returns
    -------
    sympy.ImmutableMatrix
        Shape ``(n+1, n+1)``, integer entries, such that

        ``P(λ) = [λ^n ... λ^2 λ 1] · M · [P_0 ... P_n]^T``,

        the same row vector of descending powers as the Hermite form of eq. 7.5 and 7.10.
        Column i holds the power coefficients of B_{i,n}; row r those of λ^(n-r).

    Raises
    ------
    TypeError
        If ``n`` is not an integer.
    ValueError
        If ``n < 0``.

    Notes
    -----
    Expanding eq. 7.12 with the binomial theorem gives

    .. math::

        B_{i,n}(\lambda) = \sum_{k=i}^{n} (-1)^{k-i} {}^nC_k\, {}^kC_i\, \lambda^k,

    so M is upper-left triangular in this ordering; the code does not use this formula but
    reads the coefficients off ``sympy.Poly(bernstein(i, n))``. For n = 3 it is the
    matrix usually printed beside M_H of eq. 7.9.

    Examples
    --------
    >>> bezier_matrix(1)
    Matrix([
    [-1, 1],
    [ 1, 0]])
    """
    n = as_int(n, "n", minimum=0, rule="the degree n of a Bézier curve is a non-negative integer")
    return _bezier_matrix(n)


@functools.lru_cache(maxsize=None)
def _bezier_matrix(n):
    import sympy

    lam = lam_symbol()
    columns = []
    for i in range(n + 1):
        ascending = sympy.Poly(_bernstein(i, n), lam).all_coeffs()[::-1]
        ascending += [0] * (n + 1 - len(ascending))
        columns.append(ascending[::-1])  # descending powers λ^n ... λ^0
    return sympy.ImmutableMatrix(columns).T


@functools.lru_cache(maxsize=None)
def _homogeneous_coefficients(n):
    """The c_i with B_{i,n}(λ) = c_i λ^i μ^(n-i), μ = 1 - λ, read off :func:`bernstein`.

    Returns a tuple of SymPy Integers. The derivation checks that each B_{i,n} is a single
    monomial of degree n in (λ, μ); that is what lets the curve be written in t = λ/μ.
    """
    import sympy

    lam = lam_symbol()
    mu = sympy.Symbol("mu")
    coefficients = []
    for i in range(n + 1):
        poly = sympy.Poly(_bernstein(i, n).subs(1 - lam, mu), lam, mu)
        if len(poly.terms()) != 1 or poly.monoms()[0] != (i, n - i):
            raise AssertionError(f"B_{{{i},{n}}} is not the monomial c λ^{i} μ^{n - i}")
        coefficients.append(poly.coeffs()[0])
    return tuple(coefficients)


@functools.lru_cache(maxsize=None)
def _nested_form(n):
    """The curve divided by μ^n, as a nested (Horner) SymPy expression in t = λ/μ.

    Returns ``(t, a, c, expression)``: the symbol t, the symbols a_0 ... a_n, the
    integers c_0 ... c_n of :func:`_homogeneous_coefficients`, and

    ``a_0 + t (a_1 + t (a_2 + ... + t a_n))``   with   a_i = c_i P_i,

    so that P(λ) = μ^n · expression(t = λ/μ). The tests substitute a_i = c_i P_i and
    t = λ/μ and expand it back into eq. 7.11.
    """
    import sympy

    t = sympy.Symbol("t")
    a = sympy.symbols(f"a0:{n + 1}")
    expression = a[n]
    for i in range(n - 1, -1, -1):
        expression = a[i] + t * expression
    return t, a, _homogeneous_coefficients(n), expression


@functools.lru_cache(maxsize=None)
def _nested_evaluator(n):
    """``f(t, a_0, ..., a_n)``: the lambdified :func:`_nested_form`.

    Each a_i is a ``(dim, 1)`` column c_i P_i, so one call evaluates every coordinate at
    the ``(k,)`` values of t, giving ``(dim, k)``. For n = 0 it returns the column a_0
    itself; the caller writes the result through ``out=`` of a NumPy multiplication,
    which broadcasts it to ``(dim, k)`` (the guard against ``lambdify``'s constant case).
    """
    import sympy

    t, a, _, expression = _nested_form(n)
    return sympy.lambdify((t, *a), expression, modules="numpy")


@functools.lru_cache(maxsize=None)
def _binomials(n):
    """The c_i = nCi of :func:`_homogeneous_coefficients` as a float array (n+1,)."""
    return np.array([float(c) for c in _homogeneous_coefficients(n)])


_CACHES = (
    _bernstein,
    _bernstein_recursive,
    _bezier_matrix,
    _homogeneous_coefficients,
    _nested_form,
    _nested_evaluator,
    _binomials,
)


def _clear_caches():
    """Forget every cached derivation (for the first-build benchmark and its test)."""
    for cache in _CACHES:
        cache.cache_clear()


# ---------------------------------------------------------------------------------------
# Numeric kernels
# ---------------------------------------------------------------------------------------


def _power(base, n):
    """``base**n`` for a float array by repeated multiplication.

    ``np.power`` calls ``pow`` per element (about 20 ns); repeated squaring would be
    faster but doubles the relative rounding error at each squaring. n - 1 products keep
    the errors independent, so they do not grow faster than sqrt(n) on average.
    """
    if n < 2:
        return np.ones_like(base) if n == 0 else base.copy()
    result = base * base
    for _ in range(n - 2):
        result *= base
    return result


def _evaluate_half(kernel, n, x, reflect, columns, out):
    """Evaluate the nested form on parameters of one half of [0, 1], into ``out`` (dim, k).

    ``reflect=False``: x <= 1/2, t = x/(1-x), factor (1-x)^n, ``columns`` a_0 ... a_n.
    ``reflect=True``: x > 1/2, t = (1-x)/x, factor x^n, ``columns`` reversed.
    """
    mu = 1.0 - x
    if reflect:  # mu = 1 - x is exact for x >= 1/2 (Sterbenz), so t has one rounding.
        t = mu / x
        factor = _power(x, n)
    elif n < _COMPENSATE_FROM:
        t = x / mu
        factor = _power(mu, n)
    else:
        # 1 - x is rounded for x < 1/2. Its exact error e (1 - x = mu + e, Fast2Sum)
        # enters every term n times through mu^n and t^i; correct both to first order.
        e = (1.0 - mu) - x
        t = x / mu
        rho = e * t  # rho = e / mu, as 1/mu = 1 + t; its own rounding is irrelevant
        rho += e
        t -= t * rho
        factor = _power(mu, n)
        rho *= n
        rho += 1.0
        factor *= rho
    np.multiply(kernel(t, *columns), factor, out=out)


def _evaluate_curve(points, lam):
    """P(λ) of eq. 7.11 at the 1-D parameters ``lam`` (already in [0, 1]); shape (dim, m)."""
    n = points.shape[0] - 1
    dim = points.shape[1]
    kernel = _nested_evaluator(n)
    # a_i = c_i P_i as (dim, 1) columns; c_i = c_{n-i}, so the reflection only reverses them.
    forward = list((_binomials(n)[:, None] * points)[:, :, None])
    backward = forward[::-1]
    result = np.empty((dim, lam.shape[0]))
    for start in range(0, lam.shape[0], CHUNK):
        x = lam[start:start + CHUNK]
        out = result[:, start:start + CHUNK]
        if x.max() <= 0.5:
            _evaluate_half(kernel, n, x, False, forward, out)
        elif x.min() > 0.5:
            _evaluate_half(kernel, n, x, True, backward, out)
        else:  # parameters on both sides of 1/2 (unsorted input, or the middle chunk)
            right = x > 0.5
            for mask, reflect, columns in ((~right, False, forward), (right, True, backward)):
                index = np.flatnonzero(mask)
                part = np.empty((dim, index.shape[0]))
                _evaluate_half(kernel, n, x[index], reflect, columns, part)
                for k in range(dim):  # row by row: 2-D fancy assignment is ~10x slower
                    out[k][index] = part[k]
    return result


def _bernstein_matrix(n, lam):
    """The Bernstein basis (eq. 7.12) at the 1-D parameters ``lam``: shape (m, n+1).

    Row j holds B_{0,n}(λ_j) ... B_{n,n}(λ_j), built from running products of λ and
    1 - λ with the binomials of :func:`bernstein`.
    """
    mu = 1.0 - lam
    lam_powers = np.empty((n + 1, lam.shape[0]))
    mu_powers = np.empty((n + 1, lam.shape[0]))
    lam_powers[0] = 1.0
    mu_powers[0] = 1.0
    for i in range(1, n + 1):
        np.multiply(lam_powers[i - 1], lam, out=lam_powers[i])
        np.multiply(mu_powers[i - 1], mu, out=mu_powers[i])
    lam_powers *= mu_powers[::-1]
    lam_powers *= _binomials(n)[:, None]
    return lam_powers.T


def _single_parameter(lam, name="lam"):
    """Check a single parameter in [0, 1] (de Casteljau and splitting take one λ)."""
    array = as_float_array(lam, name)
    if array.ndim != 0:
        raise ValueError(
            f"{name} must be a single number in [0, 1] (one de Casteljau construction at a "
            f"time); got an array of shape {array.shape}"
        )
    flat, _ = as_parameters(array, _UNIT_INTERVAL, name)
    return float(flat[0])


# ---------------------------------------------------------------------------------------
# Curves
# ---------------------------------------------------------------------------------------


class BezierCurve:
    r"""A Bézier curve of degree n through its first and last control points (eq. 7.11).

    .. math::

        P(\lambda) = \sum_{i=0}^{n} P_i\, B_{i,n}(\lambda), \qquad
        B_{i,n}(\lambda) = {}^nC_i\, \lambda^i (1-\lambda)^{n-i}, \qquad
        0 \le \lambda \le 1

    Parameters
    ----------
    control_points : array_like, shape (n+1, dim)
        P_0 ... P_n as rows, dim 2 or 3. One point (degree 0, a constant curve) is
        accepted; the properties of section 7.4.2 need at least two. At most
        ``MAX_DEGREE + 1`` points.

    Attributes
    ----------
    control_points : numpy.ndarray, shape (n+1, dim)
        A private copy of the control points.
    degree : int
        n, one less than the number of control points (property a of 7.4.2).
    dim : int
        2 or 3.

    Raises
    ------
    TypeError
        If the points are not numeric.
    ValueError
        If the shape is not ``(n+1, dim)``, there is no point or more than
        ``MAX_DEGREE + 1``, or a coordinate is NaN or infinite.

    Notes
    -----
    Conventions: λ (``lam``) runs over the closed interval [0, 1]; points are rows;
    ``m`` parameters give ``(m, dim)`` and a scalar gives ``(dim,)``.

    Evaluation uses the nested form derived by SymPy from :func:`bernstein` (see the
    module docstring): with μ = 1 - λ and t = λ/μ,

    .. math::

        P(\lambda) = \mu^n \bigl(c_0 P_0 + t\,(c_1 P_1 + t\,(\dots + t\, c_n P_n))\bigr),
        \qquad c_i = {}^nC_i,

    for λ <= 1/2, and the mirror image for λ > 1/2. The tests compare it with eq. 7.11
    summed in SymPy, with de Casteljau's construction and with SciPy's ``BPoly``.

    Examples
    --------
    >>> from math import comb
    >>> import numpy as np
    >>> points = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    >>> curve = BezierCurve(points)
    >>> naive = sum(comb(3, i) * 0.3**i * 0.7**(3 - i) * points[i] for i in range(4))
    >>> bool(np.allclose(curve(0.3), naive))
    True
    >>> curve(0.0).tolist(), curve(1.0).tolist()
    ([0.0, 0.0], [4.0, 0.0])
    """

    def __init__(self, control_points):
        points = as_points(
            control_points,
            "control_points",
            min_points=1,
            rule="a Bézier curve of degree n has n+1 control points, n >= 0",
        )
        if points.shape[0] > MAX_DEGREE + 1:
            raise ValueError(
                f"control_points: at most {MAX_DEGREE + 1} points (degree {MAX_DEGREE}) are "
                f"supported; got {points.shape[0]}. The degree of a Bézier curve is the "
                "number of points less one, so join several curves instead (or use a "
                "B-spline, section 7.5)"
            )
        self.control_points = points
        self.degree = points.shape[0] - 1
        self.dim = points.shape[1]

    #: The parameter interval of eq. 7.11, the same attribute as the other curve classes.
    domain = (0.0, 1.0)

    def __repr__(self):
        return f"BezierCurve(degree={self.degree}, dim={self.dim})"

    def __call__(self, lam):
        """Evaluate P(λ) of eq. 7.11.

        Parameters
        ----------
        lam : float or array_like
            Parameters in [0, 1].

        Returns
        -------
        numpy.ndarray
            Shape ``lam.shape + (dim,)``: ``(dim,)`` for a scalar, ``(m, dim)`` for m
            parameters.

        Raises
        ------
        TypeError
            If ``lam`` is not numeric.
        ValueError
            If ``lam`` is NaN, infinite or outside [0, 1] by more than round-off.
        """
        flat, shape = as_parameters(lam, _UNIT_INTERVAL, "lam")
        return shape_result(_evaluate_curve(self.control_points, flat).T, shape)

    def basis(self, lam):
        """The Bernstein blending functions B_{0,n} ... B_{n,n} (eq. 7.12) at ``lam``.

        Parameters
        ----------
        lam : float or array_like
            Parameters in [0, 1].

        Returns
        -------
        numpy.ndarray
            Shape ``lam.shape + (n+1,)``: ``(m, n+1)`` for m parameters, ``(n+1,)`` for
            a scalar. Each row is non-negative and sums to 1 (properties d and e of 7.4.2),
            and ``basis(lam) @ control_points`` is the curve.

        Raises
        ------
        TypeError
            If ``lam`` is not numeric.
        ValueError
            If ``lam`` is NaN, infinite or outside [0, 1] by more than round-off.
        """
        flat, shape = as_parameters(lam, _UNIT_INTERVAL, "lam")
        return shape_result(_bernstein_matrix(self.degree, flat), shape)

    def de_casteljau(self, lam):
        r"""De Casteljau's construction at one parameter: the point and every level.

        Parameters
        ----------
        lam : float
            A single parameter in [0, 1] (one construction, for drawing it).

        Returns
        -------
        point : numpy.ndarray, shape (dim,)
            P(λ).
        levels : list of numpy.ndarray
            ``levels[0]`` is the control polygon ``(n+1, dim)``; ``levels[r]`` has n+1-r
            points, each dividing a segment of level r-1 in the ratio λ : (1-λ); the last
            level is ``(1, dim)``, the point itself.

        Raises
        ------
        TypeError
            If ``lam`` is not numeric.
        ValueError
            If ``lam`` is an array, NaN, infinite or outside [0, 1].

        Notes
        -----
        .. math::

            P_i^{(r)} = (1-\lambda) P_i^{(r-1)} + \lambda P_{i+1}^{(r-1)},
            \qquad P_i^{(0)} = P_i, \qquad P(\lambda) = P_0^{(n)}

        Unrolled, the weights are the recursion of eq. 7.14 (:func:`bernstein_recursive`).
        """
        lam = _single_parameter(lam, "lam")
        levels = [self.control_points.copy()]
        while levels[-1].shape[0] > 1:
            previous = levels[-1]
            levels.append((1.0 - lam) * previous[:-1] + lam * previous[1:])
        return levels[-1][0].copy(), levels

    def derivative(self):
        r"""The hodograph P'(λ), a Bézier curve of degree n-1.

        Returns
        -------
        BezierCurve
            Control points n (P_{i+1} - P_i), i = 0 ... n-1. For degree 0 the derivative
            is the constant zero: a degree-0 curve at the origin.

        Notes
        -----
        Differentiating eq. 7.12 gives
        :math:`B'_{i,n} = n\,(B_{i-1,n-1} - B_{i,n-1})`, hence

        .. math::

            P'(\lambda) = \sum_{i=0}^{n-1} n\,(P_{i+1} - P_i)\, B_{i,n-1}(\lambda),

        and in particular P'(0) = n (P_1 - P_0) and P'(1) = n (P_n - P_{n-1}): the end
        tangents lie along the first and last legs of the polygon (property c of 7.4.2).
        """
        if self.degree == 0:
            return BezierCurve(np.zeros((1, self.dim)))
        return BezierCurve(self.degree * np.diff(self.control_points, axis=0))

    def split(self, lam):
        """Cut the curve at ``lam`` into two Bézier curves of the same degree.

        Parameters
        ----------
        lam : float
            A single parameter in [0, 1]. At 0 or 1 one piece shrinks to a point.

        Returns
        -------
        left, right : BezierCurve
            ``left(s) = self(lam * s)`` and ``right(s) = self(lam + (1 - lam) * s)`` for
            s in [0, 1].

        Raises
        ------
        TypeError
            If ``lam`` is not numeric.
        ValueError
            If ``lam`` is an array, NaN, infinite or outside [0, 1].

        Notes
        -----
        The control points of the left piece are the first points of the de Casteljau
        levels, those of the right piece the last points, read from the bottom up.
        """
        _, levels = self.de_casteljau(lam)
        left = np.array([level[0] for level in levels])
        right = np.array([level[-1] for level in reversed(levels)])
        return BezierCurve(left), BezierCurve(right)

    def elevate(self):
        r"""The same curve written with one more control point (degree n+1).

        Returns
        -------
        BezierCurve
            Control points Q_0 ... Q_{n+1}.

        Raises
        ------
        ValueError
            If the degree would exceed ``MAX_DEGREE``.

        Notes
        -----
        Multiplying eq. 7.11 by λ + (1-λ) = 1 and collecting terms gives

        .. math::

            Q_i = \frac{i}{n+1} P_{i-1} + \Bigl(1 - \frac{i}{n+1}\Bigr) P_i,
            \qquad i = 0 \dots n+1,

        with P_{-1} and P_{n+1} taken as zero (their weights vanish). The new polygon
        cuts the corners of the old one and keeps its end points.
        """
        n = self.degree
        weights = (np.arange(1, n + 1) / (n + 1))[:, None]
        points = self.control_points
        interior = weights * points[:-1] + (1.0 - weights) * points[1:]
        return BezierCurve(np.vstack([points[:1], interior, points[-1:]]))


# ---------------------------------------------------------------------------------------
# Surfaces
# ---------------------------------------------------------------------------------------


class BezierSurface:
    r"""A tensor-product Bézier surface (eq. 7.15).

    .. math::

        P(\lambda, \gamma) = \sum_{i=0}^{m} \sum_{j=0}^{n}
        P_{i,j}\, B_{i,m}(\lambda)\, B_{j,n}(\gamma),
        \qquad 0 \le \lambda, \gamma \le 1

    Parameters
    ----------
    control_grid : array_like, shape (m+1, n+1, dim)
        ``control_grid[i, j]`` is P_{i,j}; dim 2 or 3. Row i varies with γ, column j
        with λ. At least one point each way and at most ``MAX_DEGREE + 1``.

    Attributes
    ----------
    control_grid : numpy.ndarray, shape (m+1, n+1, dim)
        A private copy.
    degree : tuple of int
        (m, n): the degree in λ and in γ.
    dim : int
        2 or 3.

    Raises
    ------
    TypeError
        If the grid is not numeric.
    ValueError
        If it is not 3-D with 2 or 3 coordinates, is empty or too large, or holds NaN or
        infinite values.

    Notes
    -----
    Each fixed γ gives a Bézier curve in λ whose control points are the curves of the
    rows evaluated at γ; the surface has the curves' properties in each direction (it
    passes through the four corner points and lies in the convex hull of the grid).

    When ``lam`` and ``gam`` form a grid (shapes ``(a, 1)`` and ``(1, b)`` or ``(b,)``),
    the evaluation uses that structure: the rows are evaluated once at the b values of
    γ, then one matrix product with the (a, m+1) Bernstein matrix of λ finishes all
    a x b points.

    Examples
    --------
    >>> import numpy as np
    >>> grid = np.random.default_rng(0).random((3, 4, 3))
    >>> surface = BezierSurface(grid)
    >>> corners = surface([[0], [1]], [[0, 1]])
    >>> bool(np.allclose(corners, grid[[0, -1]][:, [0, -1]]))
    True
    """

    def __init__(self, control_grid):
        grid = as_float_array(control_grid, "control_grid")
        if grid.ndim != 3 or grid.shape[2] not in (2, 3):
            raise ValueError(
                "control_grid must be a 3-D array of shape (m+1, n+1, dim) with dim 2 or 3 "
                f"(eq. 7.15: an (m+1) x (n+1) grid of points); got shape {grid.shape}"
            )
        if grid.shape[0] < 1 or grid.shape[1] < 1:
            raise ValueError(
                "control_grid needs at least one point each way (m, n >= 0); got shape "
                f"{grid.shape}"
            )
        if max(grid.shape[:2]) > MAX_DEGREE + 1:
            raise ValueError(
                f"control_grid: at most {MAX_DEGREE + 1} points each way (degree "
                f"{MAX_DEGREE}); got shape {grid.shape}"
            )
        check_finite(grid, "control_grid")
        self.control_grid = np.array(grid, dtype=np.float64, order="C")
        self.degree = (grid.shape[0] - 1, grid.shape[1] - 1)
        self.dim = grid.shape[2]

    def __repr__(self):
        return f"BezierSurface(degree={self.degree}, dim={self.dim})"

    def __call__(self, lam, gam):
        """Evaluate P(λ, γ) of eq. 7.15, broadcasting ``lam`` against ``gam`` like NumPy.

        Parameters
        ----------
        lam, gam : float or array_like
            Parameters in [0, 1], of shapes that broadcast together.

        Returns
        -------
        numpy.ndarray
            Shape ``np.broadcast_shapes(lam.shape, gam.shape) + (dim,)``.

        Raises
        ------
        TypeError
            If ``lam`` or ``gam`` is not numeric.
        ValueError
            If they do not broadcast, or a value is NaN, infinite or outside [0, 1].
        """
        lam_flat, lam_shape = as_parameters(lam, _UNIT_INTERVAL, "lam")
        gam_flat, gam_shape = as_parameters(gam, _UNIT_INTERVAL, "gam")
        try:
            shape = np.broadcast_shapes(lam_shape, gam_shape)
        except ValueError:
            raise ValueError(
                f"lam and gam must broadcast together like NumPy arrays; got shapes "
                f"{lam_shape} and {gam_shape}"
            ) from None
        grid_like = len(shape) == 2 and lam_shape == (shape[0], 1)
        if grid_like and gam_shape in ((1, shape[1]), (shape[1],)):
            return self._grid(lam_flat, gam_flat)
        lam_all = np.broadcast_to(lam_flat.reshape(lam_shape), shape).reshape(-1)
        gam_all = np.broadcast_to(gam_flat.reshape(gam_shape), shape).reshape(-1)
        return self._scattered(lam_all, gam_all).reshape(shape + (self.dim,))

    def _grid(self, lam, gam):
        """P(lam[a], gam[b]) for every pair: shape (len(lam), len(gam), dim)."""
        (m, n), dim = self.degree, self.dim
        # Rows first: each row i is a degree-n curve in γ; rows[i, b] is it at gam[b].
        rows = np.matmul(_bernstein_matrix(n, gam), self.control_grid)  # (m+1, b, dim)
        # Then one product with the λ basis finishes every (a, b) pair at once.
        flat = _bernstein_matrix(m, lam) @ rows.reshape(m + 1, -1)
        return flat.reshape(lam.shape[0], gam.shape[0], dim)

    def _scattered(self, lam, gam):
        """P(lam[p], gam[p]) for paired 1-D parameters: shape (len(lam), dim)."""
        (m, n), dim = self.degree, self.dim
        by_row = self.control_grid.reshape(m + 1, (n + 1) * dim)
        result = np.empty((lam.shape[0], dim))
        for start in range(0, lam.shape[0], CHUNK):
            stop = start + CHUNK
            weighted = (_bernstein_matrix(m, lam[start:stop]) @ by_row).reshape(-1, n + 1, dim)
            np.einsum("pj,pjk->pk", _bernstein_matrix(n, gam[start:stop]), weighted,
                      out=result[start:stop])
        return result

    def mesh(self, nu=30, nv=30):
        """Coordinate arrays on an nu x nv grid of (λ, γ), ready for ``plot_surface``.

        Parameters
        ----------
        nu, nv : int
            Numbers of equally spaced values of λ and of γ on [0, 1], at least 2.

        Returns
        -------
        tuple of numpy.ndarray
            ``(X, Y, Z)``, each of shape ``(nu, nv)``, for a 3-D surface; ``(X, Y)`` for a
            planar (dim 2) one, e.g. for ``pcolormesh``. Entry [a, b] is the point at
            λ = a/(nu-1), γ = b/(nv-1).

        Raises
        ------
        TypeError
            If ``nu`` or ``nv`` is not an integer.
        ValueError
            If ``nu`` or ``nv`` is less than 2.
        """
        nu = as_int(nu, "nu", minimum=2, rule="a mesh needs both ends of λ in [0, 1]")
        nv = as_int(nv, "nv", minimum=2, rule="a mesh needs both ends of γ in [0, 1]")
        points = self._grid(np.linspace(0.0, 1.0, nu), np.linspace(0.0, 1.0, nv))
        return tuple(points[:, :, k] for k in range(self.dim))
