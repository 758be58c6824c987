"""The Bernstein blending functions of section 7.4 (eq. 7.12-7.14), derived in SymPy.

Shared by the Bézier curve (:mod:`course.bezier`) and the Bézier surface
(:mod:`course.bezier_surface`), and re-exported by :mod:`course.bezier`, where a reader
finds them beside the curve they blend:

* :func:`bernstein` (eq. 7.12 with the binomial of eq. 7.13), :func:`bernstein_recursive`
  (eq. 7.14) and :func:`bezier_matrix` (the power-basis matrix, in the row-vector
  convention ``[λ^3 λ^2 λ 1]`` of the Hermite form, eq. 7.5), all cached;
* the numeric Bernstein matrix B_{i,n}(λ_j) at many parameters, built from the binomials
  that SymPy reads off :func:`bernstein`.
"""

import functools

import numpy as np

from course._symbols import lam_symbol
from course._validation import as_int

#: The highest degree accepted. The nested form of a higher degree is too deep for
#: Python's parser, and a single curve of such a degree is of no practical use: join
#: several curves instead (a B-spline, section 7.5, does this).
MAX_DEGREE = 100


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


@functools.cache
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


@functools.cache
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


@functools.cache
def _bezier_matrix(n):
    import sympy

    lam = lam_symbol()
    columns = []
    for i in range(n + 1):
        ascending = sympy.Poly(_bernstein(i, n), lam).all_coeffs()[::-1]
        ascending += [0] * (n + 1 - len(ascending))
        columns.append(ascending[::-1])  # descending powers λ^n ... λ^0
    return sympy.ImmutableMatrix(columns).T


@functools.cache
def homogeneous_coefficients(n):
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


@functools.cache
def binomials(n):
    """The c_i = nCi of :func:`homogeneous_coefficients` as a float array (n+1,)."""
    return np.array([float(c) for c in homogeneous_coefficients(n)])


def bernstein_matrix(n, lam):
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
    lam_powers *= binomials(n)[:, None]
    return lam_powers.T


@functools.cache
def power_to_bernstein(n):
    r"""The matrix M with b = M a: Bézier points b from power coefficients a on [0, 1].

    .. math::

        \sum_{p=0}^{n} a_p u^p = \sum_{i=0}^{n} b_i B_{i,n}(u), \qquad
        b_i = \sum_{p=0}^{i} \frac{{}^iC_p}{{}^nC_p} a_p

    (expand u^p = u^p (u + (1-u))^{n-p} in eq. 7.12's basis).
    """
    import math

    m = np.zeros((n + 1, n + 1))
    for i in range(n + 1):
        for p in range(i + 1):
            m[i, p] = math.comb(i, p) / math.comb(n, p)
    m.setflags(write=False)
    return m


@functools.cache
def bernstein_to_power(n):
    """The inverse of :func:`power_to_bernstein`: power coefficients a = M b on [0, 1]."""
    m = np.linalg.inv(power_to_bernstein(n))
    m.setflags(write=False)
    return m



def clear_caches():
    """Forget every cached derivation of this module (for the first-build benchmark)."""
    for cache in (_bernstein, _bernstein_recursive, _bezier_matrix, homogeneous_coefficients,
                  binomials, power_to_bernstein, bernstein_to_power):
        cache.cache_clear()
