"""How smooth is a join? Parametric (C^k) and geometric (G^k) continuity.

Beyond the chapter. The chapter builds its curves from pieces: the natural spline of
7.3.1 asks for equal first and second derivatives at every knot (C2), the Hermite spline
of 7.3.2 only for equal first derivatives (C1), joined Bézier curves (7.4) for whatever
the designer arranges, and a B-spline of order d (7.5) is C^{d-2} at simple knots. This
module measures the class of any join:

* C^k, *parametric* continuity: the derivatives d^ν P / dλ^ν agree for ν = 0 ... k;
* G^k, *geometric* continuity: the derivatives with respect to arc length agree, so the
  *shape* joins that smoothly whatever the speed of travel (G1: the same tangent
  direction, G2: also the same curvature and osculating plane).

:func:`continuity` classifies the join of two curves; :func:`join_continuity` every
interior break of a piecewise curve.
"""

import dataclasses
import math

import numpy as np

from course._curve_checks import check_curve, check_tol, curve_size


@dataclasses.dataclass(frozen=True)
class Continuity:
    """The smoothness class of a join.

    Attributes
    ----------
    parametric : int or float
        k of C^k: the derivatives d^ν P/dλ^ν agree for ν <= k. -1 for a gap (the pieces
        do not meet); ``math.inf`` if the two pieces are one polynomial.
    geometric : int or float
        k of G^k: the derivatives with respect to arc length agree for orders <= k, i.e.
        the pieces meet in position (G0), tangent direction (G1), curvature and osculating
        plane (G2)... -1 for a gap. A zero tangent at the join leaves it G0 at best. It is
        checked up to order max degree + 1, and reported as that order when all agree.
    """

    parametric: float
    geometric: float

    @property
    def join_class(self):
        """The strongest of "gap", "C0", "G1", "C1", "C2" that the join meets.

        The classes of section 7.2's smoothness vocabulary, in the order a joint climbs
        them: C2 implies C1, which implies G1, which implies C0.
        """
        if self.parametric < 0:
            return "gap"
        if self.parametric >= 2:
            return "C2"
        if self.parametric == 1:
            return "C1"
        return "G1" if self.geometric >= 1 else "C0"

    def __str__(self):
        def name(letter, k):
            return "gap" if k < 0 else f"{letter}{'∞' if k == math.inf else k}"
        return f"{name('C', self.parametric)}, {name('G', self.geometric)}"


def _series_product(a, b, order):
    """Coefficients of a(t) b(t) up to t**order (a, b: (order+1,) or (order+1, dim))."""
    out = np.zeros(order + 1)
    for i in range(order + 1):
        for j in range(order + 1 - i):
            out[i + j] += float(np.sum(a[i] * b[j]))
    return out


def _arc_length_derivatives(derivatives, order):
    """d^j P / ds^j (j = 0 ... order) at a point from d^j P / dλ^j (j = 0 ... order).

    Truncated power series: the speed σ = sqrt(P'·P'), s = ∫σ dt, its inverse t(s) by
    reversion, then P(t(s)). None if the tangent is zero (arc length is then not a
    parameter near the point).
    """
    taylor = np.array([derivatives[j] / math.factorial(j) for j in range(order + 1)])
    dp = np.array([(j + 1) * taylor[j + 1] for j in range(order)])  # P'(t) series
    q = _series_product(dp, dp, order - 1)
    if q[0] <= 0:
        return None
    sigma = np.zeros(order)
    sigma[0] = math.sqrt(q[0])
    for j in range(1, order):
        sigma[j] = (q[j] - sigma[1:j] @ sigma[j - 1:0:-1]) / (2 * sigma[0])
    s = np.zeros(order + 1)  # s(t) = sum sigma_j t^(j+1) / (j+1)
    s[1:] = sigma / np.arange(1, order + 1)
    t = np.zeros(order + 1)  # reversion: t = (u - sum_{j>=2} s_j t^j) / s_1
    t[1] = 1.0 / s[1]
    for _ in range(order):
        power, rest = t.copy(), np.zeros(order + 1)
        for j in range(2, order + 1):
            power = _series_product(power, t, order)
            rest += s[j] * power
        rest[1] -= 1.0
        t = -rest / s[1]
    result = np.zeros_like(taylor)
    power = np.zeros(order + 1)
    power[0] = 1.0
    for j in range(order + 1):
        result += np.outer(power, taylor[j])
        power = _series_product(power, t, order)
    factorials = np.array([math.factorial(j) for j in range(order + 1)], dtype=float)
    return result * factorials[:, None]


def _classify(left, right, size, width, tol, top):
    """Continuity from the λ-derivatives (rows 0 ... top) of both sides at the join."""
    def agree(x, y, scale):
        return np.linalg.norm(x - y) <= tol * max(np.linalg.norm(x), np.linalg.norm(y), scale)

    if not agree(left[0], right[0], size):
        return Continuity(-1, -1)
    parametric = 0
    while parametric < top and agree(left[parametric + 1], right[parametric + 1],
                                     size / width ** (parametric + 1)):
        parametric += 1
    if parametric == top:  # every derivative agrees: one polynomial
        return Continuity(math.inf, math.inf)
    g_left = _arc_length_derivatives(left, top)
    g_right = _arc_length_derivatives(right, top)
    geometric = 0
    if g_left is not None and g_right is not None:
        while geometric < top and agree(g_left[geometric + 1], g_right[geometric + 1],
                                        size ** (-geometric)):
            geometric += 1
    return Continuity(parametric, max(geometric, 0))


def continuity(first, second, tol=1e-9):
    r"""The smoothness of the join where ``first`` ends and ``second`` begins.

    Parameters
    ----------
    first, second : course.curve.Curve
        Two curves of the same dimension; the join is first's P(λ_max) and second's
        P(λ_min).
    tol : float, optional
        Relative tolerance for "equal", against the size of the curves (default 1e-9).

    Returns
    -------
    Continuity
        ``.parametric`` is k of C^k (derivatives in λ agree up to order k) and
        ``.geometric`` k of G^k (derivatives in arc length agree, i.e. the shape joins
        that smoothly whatever the speeds), -1 for both if there is a gap; ``math.inf``
        when the two pieces are the same polynomial.

    Raises
    ------
    TypeError
        If either is not a Curve.
    ValueError
        If the dimensions differ or ``tol`` is out of range.

    Notes
    -----
    C1 needs equal tangent *vectors*; G1 only equal directions, which for two Bézier
    pieces is the collinear-legs rule: P_{n-1}, P_n = Q_0 and Q_1 on one line, in that
    order (eq. 7.11's end tangents n(P_n - P_{n-1}) and n(Q_1 - Q_0)). G2 adds equal
    curvature vectors. A join is G^k whenever it is C^k with a non-zero tangent; the
    converse fails when the speeds differ. The G^k test compares the Taylor series of
    both pieces rewritten in arc length (power-series reversion), to order
    ``max degree + 1``.

    Examples
    --------
    One straight line cut in two is C∞; a second piece that sets off along the same
    direction twice as fast, and bends, is G1 but only C0.

    >>> from course.curve import PiecewiseCurve
    >>> left = PiecewiseCurve([0, 1], [[[0, 0], [1, 0]]])
    >>> right = PiecewiseCurve([0, 1], [[[1, 0], [1, 0]]])
    >>> str(continuity(left, right))
    'C∞, G∞'
    >>> faster = PiecewiseCurve([0, 1], [[[1, 0], [2, 0], [0, 1]]])
    >>> c = continuity(left, faster)
    >>> c.parametric, c.geometric
    (0, 1)
    """
    check_curve(first, "first")
    check_curve(second, "second")
    if first.dim != second.dim:
        raise ValueError(f"first and second must have the same dimension; got {first.dim} "
                         f"and {second.dim}")
    tol = check_tol(tol)
    top = max(first.degree, second.degree) + 1
    end, begin = np.array([first.domain[1]]), np.array([second.domain[0]])
    left = np.array([first.evaluate_checked(end, nu)[0] for nu in range(top + 1)])
    right = np.array([second.evaluate_checked(begin, nu)[0] for nu in range(top + 1)])
    size = max(curve_size(first), curve_size(second))
    width = math.sqrt((first.domain[1] - first.domain[0]) *
                      (second.domain[1] - second.domain[0]))
    return _classify(left, right, size, width, tol, top)


def join_continuity(curve, tol=1e-9):
    """The :class:`Continuity` at every interior break of a piecewise curve.

    Parameters
    ----------
    curve : course.curve.Curve
        Any course curve: natural, Hermite, B-spline, NURBS...; its joins are its interior
        ``curve.breaks`` (a curve of one piece has none).
    tol : float, optional
        As in :func:`continuity`.

    Returns
    -------
    list of Continuity
        One per interior break ``curve.breaks[1:-1]``, in order; empty for one span.

    Raises
    ------
    TypeError
        If ``curve`` is not a course curve.

    Notes
    -----
    Both sides come from the curve's own derivatives (for a NURBS curve, the quotient rule
    of :mod:`course.nurbs`), the left one just below the break.

    Examples
    --------
    A natural cubic spline is C2 at every knot (eq. 7.1's conditions):

    >>> from course.curve import PiecewiseCurve
    >>> spline = PiecewiseCurve([0, 1, 2], [[[0, 0], [1, 1], [0, 0], [0, -1]],
    ...                                     [[1, 0], [1, -2], [0, -3], [0, 1]]])
    >>> [c.parametric for c in join_continuity(spline)]
    [2]
    """
    check_curve(curve)
    tol = check_tol(tol)
    breaks = np.asarray(curve.breaks)
    inner = breaks[1:-1]
    top = curve.degree + 1
    size = curve_size(curve)
    # Spans are half-open: a break belongs to the span on its right, and the float just
    # below it to the span on its left, so the two evaluations are the two one-sided
    # limits (up to one rounding step of λ, far below any tolerance).
    below = np.nextafter(inner, -np.inf)
    left = np.array([curve.evaluate_checked(below, nu) for nu in range(top + 1)])
    right = np.array([curve.evaluate_checked(inner, nu) for nu in range(top + 1)])
    result = []
    for j in range(len(inner)):
        h_left, h_right = breaks[j + 1] - breaks[j], breaks[j + 2] - breaks[j + 1]
        result.append(_classify(left[:, j], right[:, j], size, math.sqrt(h_left * h_right),
                                tol, top))
    return result
