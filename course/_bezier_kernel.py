"""The tuned evaluation of a Bézier curve (eq. 7.11): the kernels behind ``BezierCurve``.

:mod:`course.bezier` teaches the curve as the chapter does (the Bernstein form, de
Casteljau's construction); this module is how it is evaluated quickly, and
``tests/test_kernels.py`` holds every kernel to de Casteljau's construction:

* many parameters: a nested (Horner) form that SymPy derives from the Bernstein basis, in
  t = λ/(1 - λ) and mirrored for λ > 1/2, lambdified once per degree and run over chunks
  that stay in cache;
* few parameters: the Bernstein weights as two arrays of powers and one matrix product;
* one float: the same without arrays.

How the nested form works
-------------------------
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
50-digit evaluation. A call on few parameters (up to ``course._piecewise.SMALL``) forms
the Bernstein weights λ^i (1-λ)^(n-i) directly, as two arrays of powers, and finishes with
one matrix product: a handful of NumPy calls whatever the degree (a single float is done
without arrays), just as accurate.
"""

import functools

import numpy as np

from course._bernstein import binomials, homogeneous_coefficients
from course._piecewise import SMALL
from course._symbols import lambdify_into

#: Parameters per chunk. 16k doubles (128 KiB) per temporary keep the work in the L2
#: cache and small enough for malloc to recycle the lambdified kernel's temporaries.
CHUNK = 1 << 14

#: From this degree on, the rounding of 1 - λ (which enters each term n times) is
#: corrected; below it, that error is no larger than the other roundings. At degree 20 the
#: correction halves the worst error, and it keeps degree 40 within 2e-15 of exact.
COMPENSATE_FROM = 8

# --------------------------------------------------- the nested form, derived from eq. 7.12


@functools.cache
def nested_form(n):
    """The curve divided by μ^n, as a nested (Horner) SymPy expression in t = λ/μ.

    Returns ``(t, a, c, expression)``: the symbol t, the symbols a_0 ... a_n, the
    integers c_0 ... c_n of :func:`homogeneous_coefficients`, and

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
    return t, a, homogeneous_coefficients(n), expression


@functools.cache
def nested_evaluator(n):
    """``f(t, a_0, ..., a_n, out=(1, dim, k), factor=...)``: the lambdified :func:`nested_form`.

    Each a_i is a ``(dim, 1)`` column c_i P_i, so one call evaluates every coordinate at
    the ``(k,)`` values of t and writes ``factor`` times the ``(dim, k)`` result into
    ``out[0]`` (:func:`course._symbols.lambdify_into`; for n = 0 the expression is the
    column a_0 itself, which that broadcasts).
    """
    t, a, _, expression = nested_form(n)
    return lambdify_into((t, *a), [expression], cse=False)


# ------------------------------------------------------------------------- the kernels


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
    elif n < COMPENSATE_FROM:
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
    kernel(t, *columns, out=out[None], factor=factor)


def evaluate_curve(points, lam):
    """P(λ) of eq. 7.11 at the 1-D parameters ``lam`` (already in [0, 1]); shape (dim, m)."""
    n = points.shape[0] - 1
    dim = points.shape[1]
    kernel = nested_evaluator(n)
    # a_i = c_i P_i as (dim, 1) columns; c_i = c_{n-i}, so the reflection only reverses them.
    forward = list((binomials(n)[:, None] * points)[:, :, None])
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


@functools.cache
def _exponents(n):
    """The powers (0, 1, ..., n) and (n, ..., 1, 0) as floats, for :func:`evaluate_few`."""
    up = np.arange(n + 1, dtype=np.float64)
    down = up[::-1].copy()
    up.setflags(write=False)
    down.setflags(write=False)
    return up, down


def evaluate_few(weighted, x):
    """P(λ) at few parameters ``x`` (in [0, 1]) in a constant number of NumPy calls: (m, dim).

    ``weighted`` holds the rows c_i P_i (c_i = nCi). For few parameters the cost is the
    number of NumPy calls, not the arithmetic, so the Bernstein weights of eq. 7.12 are
    formed directly, λ^i μ^(n-i) with μ = 1 - λ as one array of powers each, and one
    matrix product with the c_i P_i finishes. Every weight is a product of two correctly
    rounded powers of positive numbers, so nothing cancels; from degree
    ``COMPENSATE_FROM`` on, the rounding of μ (exact for λ >= 1/2) is corrected to first
    order, as in :func:`_evaluate_half`.
    """
    n = weighted.shape[0] - 1
    up, down = _exponents(n)
    mu = 1.0 - x
    basis = x[:, None] ** up
    basis *= mu[:, None] ** down
    if n >= COMPENSATE_FROM:
        # 1 - x = mu + e exactly; e = 0 where x >= 1/2, and mu > 1/2 where it is not.
        rho = (1.0 - mu) - x
        rho /= np.maximum(mu, 0.5)
        basis *= 1.0 + rho[:, None] * down
    return basis @ weighted


def evaluate_one(weighted, x):
    """P(λ) at one float ``x`` in [0, 1], shape (dim,): :func:`evaluate_few` without arrays."""
    n = weighted.shape[0] - 1
    mu = 1.0 - x
    weights = [x**i * mu ** (n - i) for i in range(n + 1)]
    if n >= COMPENSATE_FROM:
        rho = ((1.0 - mu) - x) / max(mu, 0.5)
        weights = [w * (1.0 + rho * (n - i)) for i, w in enumerate(weights)]
    return np.dot(weights, weighted)


class Evaluator:
    """The tuned evaluation of one Bézier curve, for ``BezierCurve``'s interface.

    Parameters
    ----------
    points : numpy.ndarray, shape (n+1, dim)
        The control points (of the curve, or of one of its hodographs).

    Calling it on checked 1-D parameters in [0, 1] gives ``(m, dim)``: up to
    :data:`course._piecewise.SMALL` of them through :func:`evaluate_few`, more through
    :func:`evaluate_curve`; :meth:`one` takes one float (:func:`evaluate_one`).
    """

    __slots__ = ("points", "_weighted")

    def __init__(self, points):
        self.points = points
        self._weighted = None

    @property
    def weighted(self):
        """The rows c_i P_i (c_i = nCi) of the few-parameter kernels, made on first use."""
        if self._weighted is None:
            self._weighted = binomials(self.points.shape[0] - 1)[:, None] * self.points
        return self._weighted

    def __call__(self, lam):
        if lam.shape[0] <= SMALL:
            return evaluate_few(self.weighted, lam)
        return evaluate_curve(self.points, lam).T

    def one(self, lam):
        return evaluate_one(self.weighted, lam)


def clear_caches():
    """Forget the derived nested forms and their lambdified evaluators."""
    for cache in (nested_form, nested_evaluator, _exponents):
        cache.cache_clear()
