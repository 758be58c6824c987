"""7.5 B-spline curves: the Cox-de Boor blending functions (eq. 7.17) and the curve (eq. 7.16).

The model is

.. math::

    P(\\lambda) = \\sum_{i=0}^{n} P_i \\, B_{i,d}(\\lambda),
    \\qquad \\lambda_{d-1} \\le \\lambda \\le \\lambda_{n+1},\\quad 2 \\le d \\le n+1,

with n+1 control points P_i, a non-decreasing knot vector λ_0 ... λ_{n+d} (n+1+d knots)
and blending functions B_{i,d} from the Cox-de Boor recursion (eq. 7.17).

Conventions
-----------
* d is the *order*: degree d-1 (order d = degree + 1). Signatures say ``order=``; SciPy's
  ``k`` and SymPy's ``bspline_basis(d, ...)`` mean the degree instead.
* Points are rows, shape ``(n+1, dim)`` with dim 2 or 3; m parameters give ``(m, dim)``,
  a scalar gives ``(dim,)``. λ is ``lam`` in code and ``sympy.Symbol('lambda')`` in SymPy.
* Knot span j is ``[λ_j, λ_{j+1})``, half-open; the last non-empty span is closed, so the
  end of the domain belongs to it. In eq. 7.17 a term whose denominator is 0 is dropped
  (0/0 := 0): its lower-order blending function is identically zero.
* The domain is ``[λ_{d-1}, λ_{n+1}]`` (SciPy's base interval ``t[k] <= x <= t[n]``).

How the numbers come from the formula
-------------------------------------
On one non-empty span j only d blending functions are non-zero, B_{j-d+1,d} ... B_{j,d}.
:func:`span_basis_coefficients` runs eq. 7.17 once per order in SymPy, on a *generic*
span, as polynomials in the local variable s = λ - λ_j whose coefficients are rational
functions of the knot offsets t_k = λ_{j+k} - λ_j. That d x d coefficient matrix is
lambdified (with common subexpressions shared) and evaluated for all spans of a curve at
once, which gives each span's power coefficients; the shared
:class:`course.curve.PiecewiseCurve` then evaluates them with Horner's rule.
The cost per parameter does not depend on the number of control points.
:func:`cox_de_boor` is the same recursion with the actual knot values, as an exact SymPy
``Piecewise`` for display and for the tests.
"""

import functools
import numbers

import numpy as np

from course import bspline_algorithms
from course._knots import KINDS, check_knot_sequence, check_order, resolve_knots
from course._symbols import lam_symbol, lambdify_into
from course._validation import as_int, as_parameters, as_points, shape_result
from course.curve import Curve, PiecewiseCurve, read_only


def knot_vector(n_control, order, kind="open-uniform"):
    """Return a knot vector λ_0 ... λ_{n+d} for n+1 control points and order d (section 7.5.1).

    Parameters
    ----------
    n_control : int
        The number of control points, n+1 (at least 2).
    order : int
        The order d = degree + 1, with 2 <= d <= n+1.
    kind : {"open-uniform", "uniform"} or sequence of float
        ``"uniform"``: the knots 0, 1, 2, ..., n+d. ``"open-uniform"`` (clamped): the
        ends repeated d times and equally spaced interior knots, normalised to the
        integers, ``0 (d times), 1, 2, ..., n-d+1, n-d+2 (d times)``, so every non-empty
        span has width 1 and the domain is [0, n-d+2]. An explicit non-decreasing
        sequence of n+1+d numbers is checked and returned as a float array.

    Returns
    -------
    numpy.ndarray, shape (n+1+d,)

    Raises
    ------
    ValueError
        If ``order`` is outside 2..n+1, ``kind`` is unknown, or an explicit sequence is
        decreasing, of the wrong length or gives a domain of zero width.
    TypeError
        If an argument is not numeric (or not a string, for ``kind``).

    Notes
    -----
    With open-uniform knots λ_0 = ... = λ_{d-1} and λ_{n+1} = ... = λ_{n+d}; at the
    domain ends only B_{0,d} (respectively B_{n,d}) is non-zero, and it equals 1, so the
    curve starts at P_0 and ends at P_n. Uniform knots give a curve that does not pass
    through its end control points.

    Examples
    --------
    >>> knot_vector(6, 4).tolist()
    [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0]
    >>> knot_vector(4, 2, "uniform").tolist()
    [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    """
    n_points = as_int(n_control, "n_control", minimum=2,
                      rule="a B-spline has n+1 >= 2 control points")
    order = check_order(order, n_points)
    if kind is None or isinstance(kind, numbers.Number):
        raise TypeError(
            f"kind must be one of {', '.join(map(repr, KINDS))} or a sequence of knots; "
            f"got {kind!r}"
        )
    return resolve_knots(kind, n_points, order, name="kind")


# ---------------------------------------------------------------- eq. 7.17 on one span


def _recursion_on_span(order, name_steps):
    """Run eq. 7.17 on a generic span with symbolic knot offsets (shared by the two forms).

    Returns ``(offsets, steps, basis)``: the offset symbols, the assignments made when
    ``name_steps`` is true (each reciprocal denominator and each intermediate coefficient
    bound to its own symbol, in order) and the d x d nested list of coefficients.
    """
    import sympy

    offset = {0: sympy.Integer(0)}  # t_0 = λ_j - λ_j
    for k in range(-(order - 2), order):
        if k:
            offset[k] = sympy.Symbol(f"t_{k}" if k > 0 else f"t_m{-k}")
    steps, named = [], {}

    def bind(expr, label):
        if not name_steps or expr.is_number:
            return expr
        if expr not in named:  # the same reciprocal serves neighbouring terms
            named[expr] = sympy.Symbol(label)
            steps.append((named[expr], expr))
        return named[expr]

    def times_linear(poly, root, scale, sign):
        # Coefficients (ascending powers of s) of sign * (s - root) * scale * poly.
        shifted, lowered = [0] + poly, poly + [0]
        return [sign * (shifted[p] - root * lowered[p]) * scale for p in range(len(shifted))]

    basis = [[sympy.Integer(1)]]  # basis[b] is B_{j-r+1+b, r}; order 1: B_{j,1} = 1 on span j
    for r in range(2, order + 1):
        grown = []
        for b in range(r):
            i = b - (r - 1)  # i - j for B_{i,r}
            poly = [sympy.Integer(0)] * r
            if b >= 1:  # B_{i,r-1} is non-zero on the span
                scale = bind(1 / (offset[i + r - 1] - offset[i]), f"u_{r}_{b}")
                poly = [a + c
                        for a, c in zip(poly, times_linear(basis[b - 1], offset[i], scale, 1))]
            if b <= r - 2:  # B_{i+1,r-1} is non-zero on the span
                scale = bind(1 / (offset[i + r] - offset[i + 1]), f"v_{r}_{b}")
                poly = [a + c
                        for a, c in zip(poly, times_linear(basis[b], offset[i + r], scale, -1))]
            grown.append([bind(c, f"c_{r}_{b}_{p}") if r < order else c
                          for p, c in enumerate(poly)])
        basis = grown
    return tuple(offset[k] for k in sorted(offset) if k), steps, basis


@functools.cache
def span_basis_coefficients(order):
    """Derive the d non-zero blending functions on a generic knot span (eq. 7.17, in SymPy).

    On the span j = [λ_j, λ_{j+1}) the non-zero functions are B_{j-d+1,d} ... B_{j,d}.
    Each is returned as a polynomial in the local variable s = λ - λ_j, its coefficients
    rational functions of the knot offsets t_k = λ_{j+k} - λ_j, k = -(d-2) ... d-1
    (t_0 = 0 is substituted; the symbol for t_{-k} is named ``t_mk``).

    Parameters
    ----------
    order : int
        The order d = degree + 1, at least 1 (order 1 is the base case; the derivative of
        an order-2 curve uses it).

    Returns
    -------
    offsets : tuple of sympy.Symbol
        t_{-(d-2)}, ..., t_{-1}, t_1, ..., t_{d-1}: the 2d-3 free knot offsets.
    matrix : sympy.Matrix, shape (d, d)
        ``matrix[b, p]`` is the coefficient of s**p in B_{j-d+1+b, d}.

    Notes
    -----
    The recursion keeps only terms whose lower-order function is non-zero on span j: on
    that span B_{i,r-1} is non-zero exactly for j-r+2 <= i <= j. With λ = λ_j + s,

    .. math::

        B_{i,r} = \\frac{s - t_{i-j}}{t_{i-j+r-1} - t_{i-j}} B_{i,r-1}
                + \\frac{t_{i-j+r} - s}{t_{i-j+r} - t_{i-j+1}} B_{i+1,r-1},

    and multiplying a polynomial Σ c_p s^p by (s - a) maps its coefficients to
    c_{p-1} - a c_p. Every denominator left spans the whole of [λ_j, λ_{j+1}], so it is
    at least t_1 = λ_{j+1} - λ_j > 0 on a non-empty span: the 0/0 := 0 rule never has
    to be applied numerically. Offsets instead of raw knots keep the coefficients
    accurate on short spans far from 0 (raw knot values cancel badly there).

    The numeric evaluator lambdifies the same recursion with each intermediate
    coefficient named (the common subexpressions that ``cse=True`` would have to find
    in this matrix are exactly those steps), which is several times faster to build.
    Cached: the derivation runs once per order.
    """
    import sympy

    order = as_int(order, "order", minimum=1, rule="order d = degree + 1")
    offsets, _, basis = _recursion_on_span(order, name_steps=False)
    return offsets, sympy.Matrix(basis)


@functools.cache
def span_basis_evaluator(order):
    """Lambdify the recursion of eq. 7.17 on a span: offsets (2d-3, n_spans) -> (n_spans, d, d)."""

    offsets, steps, basis = _recursion_on_span(order, name_steps=True)
    entries = [c for row in basis for c in row]
    # The recursion's own named steps serve as the common subexpressions.
    raw = lambdify_into(offsets, entries, cse=lambda exprs: (steps, exprs))

    def evaluate(offset_values):
        out = raw(*offset_values, out=np.empty((order * order, offset_values.shape[1])))
        return out.T.reshape(-1, order, order)

    return evaluate


# ------------------------------------------------------------- eq. 7.17 as a Piecewise


def _exact_knots(knots):
    """Return the knots as a hashable tuple of exact SymPy numbers (floats exactly)."""
    import sympy

    array = check_knot_sequence(knots, "knots")  # type, finiteness and order checks
    values = knots.tolist() if isinstance(knots, np.ndarray) else list(knots)
    exact = []
    for value, number in zip(values, array):
        if isinstance(value, sympy.Basic) and value.is_Rational:
            exact.append(value)
        elif isinstance(value, numbers.Integral):
            exact.append(sympy.Integer(int(value)))
        elif isinstance(value, numbers.Rational):  # fractions.Fraction
            exact.append(sympy.Rational(value.numerator, value.denominator))
        else:  # a float: its exact binary value, so that comparisons match NumPy's
            exact.append(sympy.Rational(float(number)))
    return tuple(exact)


def cox_de_boor(i, order, knots):
    """Return the blending function B_{i,d}(λ) of eq. 7.17 as a SymPy ``Piecewise``.

    Parameters
    ----------
    i : int
        The index of the blending function, 0 <= i <= len(knots) - d - 1.
    order : int
        The order d = degree + 1 (d >= 1; d = 1 is the base case of the recursion).
    knots : sequence of numbers
        A non-decreasing knot vector (list, tuple or array); floats are taken at their
        exact binary value, integers and fractions exactly.

    Returns
    -------
    sympy.Piecewise
        One exact polynomial in ``Symbol('lambda')`` per non-empty span of
        [λ_i, λ_{i+d}), then 0. Spans are half-open, except the last non-empty span of the
        whole knot vector, which is closed.

    Raises
    ------
    ValueError, TypeError
        For a non-integer or out-of-range ``i`` or ``order`` and for knots that are not
        numeric, not finite or decreasing.

    Notes
    -----
    Eq. 7.17 with d the *order* (degree d-1):

    .. math::

        B_{i,1}(\\lambda) = 1 \\text{ on } [\\lambda_i, \\lambda_{i+1}),\\ 0 \\text{ otherwise};
        \\qquad
        B_{i,d} = \\frac{\\lambda - \\lambda_i}{\\lambda_{i+d-1} - \\lambda_i} B_{i,d-1}
                + \\frac{\\lambda_{i+d} - \\lambda}{\\lambda_{i+d} - \\lambda_{i+1}} B_{i+1,d-1},

    where a term with denominator 0 is dropped (0/0 := 0: its B_{.,d-1} is zero).

    Why not the chapter's closed base case? With B_{i,1} = 1 on the *closed* interval
    [λ_i, λ_{i+1}], two neighbouring order-1 functions are both 1 at an interior knot,
    and the recursion carries that double count upwards. For the knots
    [0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4] and order 4 (seven cubic blending functions),
    B_{3,1} and B_{4,1} are both 1 at λ = 1, and the seven B_{i,4}(1) sum to 2 instead
    of 1 (likewise at λ = 2 and 3); the curve point would be wrong there. Half-open spans
    fix the interior but make every function 0 at the right end of the domain; closing
    the last span of positive width (not the last index: for clamped knots that span is
    empty) restores the partition of unity there too.

    The result is built span by span with exact rational arithmetic and cached on
    ``(i, order, tuple(knots))``. For fast numbers use :class:`BSplineCurve`; lambdifying
    this Piecewise evaluates every piece at every parameter.

    Examples
    --------
    >>> cox_de_boor(0, 2, [0, 1, 2])  # doctest: +NORMALIZE_WHITESPACE
    Piecewise((lambda, (lambda >= 0) & (lambda < 1)),
              (2 - lambda, (lambda >= 1) & (lambda <= 2)), (0, True))
    >>> knots = [0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4]
    >>> sum(cox_de_boor(i, 4, knots).subs("lambda", 1) for i in range(7))
    1
    """
    exact = _exact_knots(knots)
    order = as_int(order, "order", minimum=1, rule="order d = degree + 1")
    if len(exact) < order + 1:
        raise ValueError(
            f"knots: B_{{i,d}} of order d={order} needs at least d+1 = {order + 1} knots; "
            f"got {len(exact)}"
        )
    i = as_int(i, "i", minimum=0, maximum=len(exact) - order - 1,
               rule="B_{i,d} uses the knots λ_i ... λ_{i+d}, so i <= len(knots)-d-1")
    return _cox_de_boor(i, order, exact)


@functools.cache
def _cox_de_boor(i, order, knots):
    """Cached body of :func:`cox_de_boor`; ``knots`` is a tuple of exact SymPy numbers."""
    import sympy

    lam = lam_symbol()
    non_empty = [k for k in range(len(knots) - 1) if knots[k] < knots[k + 1]]
    last = non_empty[-1] if non_empty else -1
    pieces = []
    for k in range(i, i + order):
        if knots[k] < knots[k + 1]:
            poly = _on_span(i, order, k, knots)
            right = lam <= knots[k + 1] if k == last else lam < knots[k + 1]
            pieces.append((poly.as_expr(), sympy.And(lam >= knots[k], right)))
    pieces.append((sympy.Integer(0), True))
    return sympy.Piecewise(*pieces)


def _on_span(i, order, k, knots):
    """B_{i,order} restricted to the non-empty span k, as an exact ``sympy.Poly`` in λ."""
    import sympy

    lam = lam_symbol()

    @functools.cache
    def basis(i, r):
        # On span k, B_{i,r} is non-zero only for k-r+1 <= i <= k (base case: i == k).
        if not k - r + 1 <= i <= k:
            return sympy.Poly(0, lam, domain="QQ")
        if r == 1:
            return sympy.Poly(1, lam, domain="QQ")
        total = sympy.Poly(0, lam, domain="QQ")
        if i >= k - r + 2:  # B_{i,r-1} non-zero here, so λ_{i+r-1} > λ_i
            total += sympy.Poly(lam - knots[i], lam, domain="QQ") * basis(i, r - 1) * (
                1 / (knots[i + r - 1] - knots[i]))
        if i <= k - 1:  # B_{i+1,r-1} non-zero here, so λ_{i+r} > λ_{i+1}
            total += sympy.Poly(knots[i + r] - lam, lam, domain="QQ") * basis(i + 1, r - 1) * (
                1 / (knots[i + r] - knots[i + 1]))
        return total

    return basis(i, order)


# ------------------------------------------------------------------------- the curve


def _periodic_parts(control_points, order, knots):
    """The wrapped points, the order and the periodic knots of a closed B-spline.

    With breaks τ_0 < ... < τ_{n+1} and period T = τ_{n+1} - τ_0, the knots are
    λ_{d-1+i} = τ_i continued by the period on both sides (λ_{k-(n+1)} = λ_k - T), and the
    control points P_0 ... P_n, P_0 ... P_{d-2}: on knots that repeat with the period
    the blending functions do too, so the last d - 1 spans are the first ones again.
    """
    points = as_points(control_points, "control_points", min_points=3,
                       rule="a closed (periodic) curve needs at least three control points")
    order = as_int(order, "order", minimum=2, rule="order d = degree + 1, at least 2")
    n_points = len(points)
    if n_points < order - 1:
        raise ValueError(f"control_points: a closed curve of order d={order} wraps d - 1 = "
                         f"{order - 1} of its points round, so it needs at least that many; "
                         f"got {n_points}")
    if knots is None or (isinstance(knots, str) and knots == "uniform"):
        breaks = np.arange(n_points + 1, dtype=np.float64)
    elif isinstance(knots, str):
        raise ValueError(f"knots of a periodic curve must be \"uniform\" or its n+2 breaks; "
                         f"got {knots!r}")
    else:
        breaks = check_knot_sequence(knots, "knots")
        if breaks.shape != (n_points + 1,) or np.any(np.diff(breaks) <= 0):
            raise ValueError(f"knots of a periodic curve are the n+2 = {n_points + 1} strictly "
                             f"increasing parameters where its n+1 spans meet; got "
                             f"{breaks.shape[0]} values")
    period = breaks[-1] - breaks[0]
    extra = order - 1
    full = np.concatenate([breaks[n_points - extra:n_points] - period, breaks,
                           breaks[1:extra + 1] + period])
    return np.concatenate([points, points[:extra]]), order, full


class BSplineCurve(PiecewiseCurve):
    """A B-spline curve P(λ) = Σ P_i B_{i,d}(λ) of order d = degree + 1 (eq. 7.16).

    A :class:`course.curve.PiecewiseCurve`: ``curve(lam, nu=0)`` evaluates P or its nu-th
    derivative with respect to λ; ``curve.derivative(nu)`` is again a B-spline (of order
    d - nu). Parameters in the domain [λ_{d-1}, λ_{n+1}]; round-off beyond an end is
    clipped, anything further out is refused.

    Parameters
    ----------
    control_points : array_like, shape (n+1, dim)
        The control points P_0 ... P_n as rows, dim 2 or 3.
    order : int, default 4
        The order d = degree + 1, 2 <= d <= n+1 (4: cubic).
    knots : {"open-uniform", "uniform"} or sequence of float, optional
        A kind for :func:`knot_vector`, or an explicit non-decreasing sequence of n+1+d
        knots λ_0 ... λ_{n+d}; by default "open-uniform". For a periodic curve: "uniform"
        (the default) or the n+2 strictly increasing parameters τ_0 < ... < τ_{n+1}
        where its n+1 spans meet, τ_{n+1} - τ_0 being the period.
    periodic : bool, default False
        Beyond the chapter: a closed curve through the polygon P_0 ... P_n, P_0, as
        smooth at the seam as at every other simple knot (C^{d-2}). It is built by
        wrapping the first d - 1 control points round after P_n on knots that repeat with
        the period (*The NURBS Book*, section 12.2); at least 3 control points and
        n+1 >= d-1.

    Attributes
    ----------
    control_points : numpy.ndarray, shape (n+1, dim)
        For a periodic curve, the n+1 points given followed by the first d - 1 of them
        again (n+d rows): the points that pair with :attr:`knots` in eq. 7.16.
    order : int
        d.
    degree : int
        d - 1.
    knots : numpy.ndarray, shape (n+1+d,)
        For a periodic curve, the n+2d knots that continue the period on both sides.
    periodic : bool
        Whether the curve is closed (``periodic=True``).
    domain : tuple of float
        (λ_{d-1}, λ_{n+1}), where the curve is defined; for a periodic curve (τ_0,
        τ_{n+1}), which is (0, n+1) on uniform knots: one span per control point.
    spans : numpy.ndarray of int
        The knot-span indices j of the non-empty spans [λ_j, λ_{j+1}) in the domain
        (d-1 <= j <= n), in order.
    breaks : numpy.ndarray
        Their starts, followed by λ_{n+1}.
    coefficients : numpy.ndarray, shape (len(spans), d, dim)
        ``coefficients[q, p]`` multiplies (λ - breaks[q])**p on span ``spans[q]``.

    Raises
    ------
    ValueError, TypeError
        For wrong shapes, NaN/inf, too few control points or an order outside 2..n+1,
        a bad knot vector (unknown kind, decreasing, not n+1+d knots, or a domain of zero
        width) and non-numeric arguments; for a periodic curve, fewer than 3 or d-1
        points, or knots that are not "uniform" or n+2 strictly increasing breaks.

    Notes
    -----
    Conventions: knot span j is [λ_j, λ_{j+1}), the last non-empty span of the domain is
    closed; the domain is [λ_{d-1}, λ_{n+1}].

    On span j the curve is a polynomial of degree d-1 in s = λ - λ_j,

    .. math::

        P(\\lambda) = \\sum_{b=0}^{d-1} P_{j-d+1+b} \\sum_{p=0}^{d-1} C_{bp}(t) \\, s^p,

    where C(t) is :func:`span_basis_coefficients` at this span's knot offsets t. The
    construction evaluates C for all spans at once and stores the curve's power
    coefficients; evaluation (:class:`course.curve.PiecewiseCurve`) finds each
    parameter's span and applies Horner's rule, at a cost per parameter that does not
    grow with the number of control points. Only d control points enter a
    span (property c of 7.5.2), so P_i moves at most d spans (property d).

    Examples
    --------
    With n+1 = d and open-uniform knots the B-spline is the Bézier curve of its points:

    >>> import numpy as np
    >>> points = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    >>> curve = BSplineCurve(points, order=4)
    >>> curve.domain
    (0.0, 1.0)
    >>> lam = 0.3
    >>> bezier = ((1 - lam)**3 * points[0] + 3 * (1 - lam)**2 * lam * points[1]
    ...           + 3 * (1 - lam) * lam**2 * points[2] + lam**3 * points[3])
    >>> bool(np.allclose(curve(lam), bezier))
    True

    A closed cubic through a square's corners meets itself with equal first and second
    derivatives:

    >>> ring = BSplineCurve([[0, 0], [1, 0], [1, 1], [0, 1]], periodic=True)
    >>> ring.domain
    (0.0, 4.0)
    >>> all(bool(np.allclose(ring(0.0, nu), ring(4.0, nu))) for nu in range(3))
    True
    """

    section = "7.5"
    basis_kind = "bspline"

    def __init__(self, control_points, order=4, knots=None, periodic=False):
        if not isinstance(periodic, (bool, np.bool_)):
            raise TypeError(f"periodic must be True or False; got {periodic!r}")
        if periodic:
            points, order, knots = _periodic_parts(control_points, order, knots)
            self._build(points, order, knots, periodic=True)
            return
        points = as_points(control_points, "control_points", min_points=2,
                           rule="a B-spline has 2 <= d <= n+1, so at least 2 control points")
        order = check_order(order, len(points))
        kind = "open-uniform" if knots is None else knots
        self._build(points, order, resolve_knots(kind, len(points), order))

    @classmethod
    def _from_checked(cls, points, order, knots, periodic=False):
        """Build from already-checked parts; allows order 1 (derivatives of order-2 curves)."""
        curve = cls.__new__(cls)
        curve._build(points, order, knots, periodic)
        return curve

    def _build(self, points, order, knots, periodic=False):
        n_points = len(points)
        self.periodic = periodic
        self.order = order
        self.knots = read_only(knots)
        candidates = np.arange(order - 1, n_points)
        spans = candidates[knots[candidates] < knots[candidates + 1]]
        self.spans = spans
        self.spans.setflags(write=False)
        rows = np.array([k for k in range(-(order - 2), order) if k], dtype=np.intp)
        offsets = knots[spans[None, :] + rows[:, None]] - knots[spans][None, :]
        # _basis[q, b, p]: coefficient of s**p in B_{spans[q]-d+1+b, d} on span q.
        self._basis = span_basis_evaluator(order)(offsets)
        self._first = spans - (order - 1)  # index of the first control point of each span
        window = points[self._first[:, None] + np.arange(order)]  # (n_spans, d, dim)
        self._setup(np.append(knots[spans], knots[n_points]),
                    np.einsum("qbp,qbk->qpk", self._basis, window), points)
        # Powers-major copies, so basis() gathers contiguous rows.
        self._basis_by_power = [np.ascontiguousarray(self._basis[:, :, p]) for p in range(order)]

    def _repr_fields(self):
        closed = ["periodic"] if self.periodic else []
        return [f"{len(self.control_points)} control points", f"order={self.order}"] + \
            closed + Curve._repr_fields(self)

    def _extrapolate(self, lam, nu):
        """Past the domain: a closed curve goes round again; an open one continues its ends."""
        if not self.periodic:
            return self._evaluate(lam, nu)
        lo, hi = self.domain
        wrapped = lo + np.mod(lam - lo, hi - lo)
        return self._evaluate(np.clip(wrapped, lo, hi), nu)  # mod may round up to hi

    def basis_labels(self, count):
        """The names B_{i,d} of the Cox-de Boor functions (eq. 7.17) of order d."""
        d = self.order
        return f"B_{{i,{d}}}", [f"$B_{{{i},{d}}}$" for i in range(count)]

    def basis(self, lam):
        """Return the n+1 blending functions B_{0,d} ... B_{n,d} at ``lam`` (eq. 7.17).

        Parameters
        ----------
        lam : float or array_like
            Parameters in the domain.

        Returns
        -------
        numpy.ndarray
            Shape ``(m, n+1)`` for m parameters, ``(n+1,)`` for a scalar. Row sums are 1
            (partition of unity) and ``basis(lam) @ control_points == self(lam)``.
        """
        flat, shape = as_parameters(lam, self.domain, "lam")
        index = self._pieces[0].locate(flat)
        s = (flat - self.breaks[index])[:, None]
        top = self.order - 1
        values = np.take(self._basis_by_power[top], index, axis=0)
        for p in range(top - 1, -1, -1):
            values *= s
            values += np.take(self._basis_by_power[p], index, axis=0)
        n_points = len(self.control_points)
        out = np.zeros((flat.size, n_points))
        columns = self._first[index][:, None] + np.arange(self.order)
        rows = np.arange(flat.size)[:, None] * n_points
        out.reshape(-1)[rows + columns] = values
        return shape_result(out, shape)

    def derivative(self, nu=1):
        """Return d^nu P / dλ^nu as a BSplineCurve of order d-nu on the same domain.

        Parameters
        ----------
        nu : int, optional
            ``nu >= 0``; 0 returns the curve itself.

        Returns
        -------
        BSplineCurve or course.curve.PiecewiseCurve
            For nu < d, a B-spline of order d-nu: one step gives control points
            Q_0 ... Q_{n-1} and knots λ_1 ... λ_{n+d-1}. For nu = d-1 the result has order
            1, which the public constructor refuses (the chapter's d >= 2) but which is
            allowed here: a piecewise constant curve, right-continuous at knots
            (half-open spans), whose ``__call__`` and ``basis`` work as usual. For
            nu >= d the derivative is 0 between the knots, and the result is the zero
            piecewise curve.

        Notes
        -----
        Differentiating eq. 7.17 gives the standard formula

        .. math::

            P'(\\lambda) = \\sum_{i=0}^{n-1} Q_i B_{i+1,d-1}(\\lambda), \\qquad
            Q_i = (d-1) \\frac{P_{i+1} - P_i}{\\lambda_{i+d} - \\lambda_{i+1}},

        with Q_i := 0 when λ_{i+d} = λ_{i+1} (then B_{i+1,d-1} is identically zero).
        """
        nu = self._check_nu(nu)
        if nu >= self.order:
            return PiecewiseCurve.derivative(self, nu)
        curve = self
        for _ in range(nu):
            curve = curve._first_derivative()
        return curve

    def _first_derivative(self):
        d, n = self.order, len(self.control_points) - 1
        width = self.knots[d:n + d] - self.knots[1:n + 1]
        safe = np.where(width > 0, width, 1.0)
        steps = np.diff(self.control_points, axis=0) * ((d - 1) / safe)[:, None]
        steps[width == 0] = 0.0
        # A closed curve's steps wrap as its points do: the derivative is closed too.
        return BSplineCurve._from_checked(steps, d - 1, self.knots[1:-1].copy(), self.periodic)

    # ------------------------------------------------ beyond the chapter

    def insert_knot(self, knot, times=1):
        """Return the same curve with ``knot`` inserted ``times`` times (Boehm's algorithm).

        The new curve has n+1+times control points and draws exactly this curve; see
        :func:`course.bspline_algorithms.insert_knot` (the rule, and why the control graph
        moves towards the curve).

        Raises
        ------
        ValueError
            If ``knot`` lies outside the domain, or its multiplicity would exceed the
            order d.
        """
        points, knots = bspline_algorithms.insert_knot(self.control_points, self.order,
                                                       self.knots, knot, times)
        return BSplineCurve(points, self.order, knots)

    def remove_knot(self, knot, times=1, tol=None, *, partial=False):
        """Return the curve with ``knot`` removed ``times`` times, if it moves at most ``tol``.

        See :func:`course.bspline_algorithms.remove_knot` (A5.8), the inverse of
        :meth:`insert_knot`; ``tol=None`` removes only a knot the curve does not need, and
        ``partial=True`` removes as many of the ``times`` copies as stay within ``tol``.

        Raises
        ------
        ValueError
            If ``knot`` is not an interior knot, ``times`` exceeds its multiplicity, or
            the curve would move by more than ``tol``.
        """
        return bspline_algorithms.remove_knot(self, knot, times, tol, partial=partial)

    def refine(self, knots):
        """Return the same curve with every knot of ``knots`` inserted (the Oslo algorithm).

        See :func:`course.bspline_algorithms.refine_knots`; equal to repeated
        :meth:`insert_knot`, in one vectorised pass.
        """
        points, new_knots = bspline_algorithms.refine_knots(self.control_points, self.order,
                                                            self.knots, knots)
        return BSplineCurve(points, self.order, new_knots)

    def to_bezier(self):
        """Bézier extraction: one :class:`course.bezier.BezierCurve` per non-empty span.

        Returns
        -------
        list of BezierCurve
            Piece q, of degree d-1 (eq. 7.11), draws the curve on the span
            [breaks[q], breaks[q+1]], reparametrised to [0, 1]; see
            :func:`course.bspline_algorithms.extract_bezier`.
        """
        from course.bezier import BezierCurve

        _, pieces = bspline_algorithms.extract_bezier(self.control_points, self.order,
                                                     self.knots)
        return [BezierCurve(piece) for piece in pieces]

    def elevate(self):
        """Return the same curve as a B-spline of order d+1 (degree elevation).

        The knots come back clamped on the same domain, every distinct knot once more, so
        the continuity at each knot is kept; see
        :func:`course.bspline_algorithms.elevate_degree`.
        """
        points, knots = bspline_algorithms.elevate_degree(self.control_points, self.order,
                                                          self.knots)
        return BSplineCurve(points, self.order + 1, knots)

    def segments_affected_by(self, i):
        """Return the knot spans on which control point P_i influences the curve (7.5.2 d).

        Parameters
        ----------
        i : int
            A control-point index, 0 <= i <= n.

        Returns
        -------
        list of int
            Knot-span indices j (span j = [λ_j, λ_{j+1})) of the non-empty spans inside
            the support [λ_i, λ_{i+d}) of B_{i,d} and inside the domain: i <= j <= i+d-1
            and j in :attr:`spans`. At most d of them.
        """
        n_points = len(self.control_points)
        i = as_int(i, "i", minimum=0, maximum=n_points - 1,
                   rule="control points are P_0 ... P_n")
        copies = [i]
        if self.periodic:  # P_i of a closed curve is also the wrapped row i ± (n+1)
            distinct = n_points - (self.order - 1)
            copies = [k for k in (i - distinct, i, i + distinct) if 0 <= k < n_points]
        return [int(j) for j in self.spans
                if any(k <= j <= k + self.order - 1 for k in copies)]
