"""Natural cubic splines: sections 7.3 and 7.3.1 of the chapter, eq. 7.1-7.2.

A natural spline through the points P_0 ... P_n is made of n cubic segments. Segment i
runs from P_i to P_{i+1}; on its own local parameter λ ∈ [0, 1] each coordinate is a cubic
(eq. 7.1, written as a sum in eq. 7.2)::

    x_i(λ) = a_{i,0} + a_{i,1} λ + a_{i,2} λ² + a_{i,3} λ³,     0 <= λ <= 1,

and likewise for y and z, each component on its own. The 4n coefficients of one component
are fixed by 4n linear conditions: at every interior point the two neighbouring segments
meet there with equal first and second derivatives, the curve starts at P_0 and ends at
P_n, and the second derivative is 0 at both ends (the *natural* end condition).

This module has the two halves of that story:

* :func:`natural_spline_equations` writes the 4n conditions out in SymPy, exactly as the
  chapter lists them, so that ``sympy.solve`` can solve them for small n;
  :func:`solve_natural_spline_symbolically` does that for given data values.
* :class:`NaturalSpline` computes the same spline numerically for any number of points. It
  never builds the dense 4n x 4n system: the conditions reduce to one tridiagonal system
  for the second derivatives at the points, solved in O(n) by cyclic reduction.

Conventions
-----------
* Points are rows, shape ``(n+1, dim)`` with dim 2 or 3. Evaluating at m parameters gives
  ``(m, dim)``; at a scalar, ``(dim,)``.
* Global and local λ. The chapter's λ in eq. 7.1 is *local*: it runs over [0, 1] on each
  segment. A :class:`NaturalSpline` is a :class:`course.curve.Curve` and is called with
  one *global* parameter ``lam`` in ``[knots[0], knots[-1]]``: segment i is
  ``knots[i] <= lam <= knots[i+1]``, and there the chapter's local parameter is
  ``t = (lam - knots[i]) / (knots[i+1] - knots[i])`` (written t in this module's numeric
  part to keep the two apart; the SymPy equations keep the chapter's λ). Spans are
  half-open except the last, which is closed. With the default ``"uniform"``
  parametrization the knots are 0, 1, ..., n, so lam = i + t on segment i, as in the
  chapter.
* ``spline(lam, nu)`` and ``spline.derivative(nu)`` differentiate with respect to the
  global λ (for uniform knots that is the same as with respect to the local one).
"""

import dataclasses
import functools
import numbers

import numpy as np

from course._symbols import lam_symbol
from course._validation import as_int, as_points
from course.curve import Curve, PiecewiseCurve

#: The ways of placing the knots u_0 < u_1 < ... < u_n at the points.
PARAMETRIZATIONS = ("uniform", "chord", "centripetal")

_TOO_FEW = "a natural spline needs at least 2 points (n >= 1 segment)"

# ---------------------------------------------------------------------------------------
# The chapter's equations, in SymPy
# ---------------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class NaturalSplineEquations:
    """The 4n linear conditions of a natural spline, for one coordinate component.

    Unpacks as a pair: ``equations, unknowns = natural_spline_equations(n)``.

    Attributes
    ----------
    equations : tuple of sympy.Eq
        The 4n conditions, in the order the chapter lists them (see
        :func:`natural_spline_equations`).
    unknowns : tuple of sympy.Symbol
        The 4n coefficients ``a_{i,k}`` (segment i, power k), segment by segment.
    data : tuple of sympy.Symbol
        The data values x_0 ... x_n of the component (the x coordinates of P_0 ... P_n).
    labels : tuple of str
        One plain-words label per equation, e.g. ``"P_1 lies on segment 0"``.
    segments : tuple of sympy.Expr
        The cubic x_i(λ) of each segment (eq. 7.1) in the unknowns.
    lam : sympy.Symbol
        The chapter's local parameter λ.
    knots : tuple
        The knots u_0 ... u_n the derivative conditions refer to (0, 1, ..., n by default).
    """

    equations: tuple
    unknowns: tuple
    data: tuple
    labels: tuple
    segments: tuple
    lam: object
    knots: tuple

    def __iter__(self):
        yield self.equations
        yield self.unknowns


def natural_spline_equations(n, knots=None):
    """Return the chapter's 4n equations for the 4n coefficients of a natural spline.

    The equations are for ONE coordinate component (x, say): y and z give the same system
    with other data values (section 7.3: each component "should be determined
    separately"). Segment i (i = 0 ... n-1) is x_i(λ) = Σ_k a_{i,k} λ^k with 0 <= λ <= 1
    (eq. 7.1-7.2) and joins the data values x_i and x_{i+1}.

    Parameters
    ----------
    n : int
        The number of segments, n >= 1 (there are n+1 points).
    knots : sequence of n+1 numbers, optional
        The parameter values u_0 < ... < u_n at the points. The default, 0, 1, ..., n, is
        the chapter's: every segment has λ running over [0, 1] at unit speed, and the
        derivative conditions compare derivatives with respect to λ. With other knots the
        derivatives are taken with respect to u, d/du = (1 / h_i) d/dλ on segment i with
        h_i = u_{i+1} - u_i; this is how :class:`NaturalSpline` treats chord-length and
        centripetal parametrizations.

    Returns
    -------
    NaturalSplineEquations
        ``.equations`` (4n ``sympy.Eq``), ``.unknowns`` (the 4n ``a_{i,k}``), ``.data``
        (x_0 ... x_n), ``.labels``, ``.segments`` and ``.lam``. It unpacks as
        ``(equations, unknowns)``, so ``sympy.solve(*natural_spline_equations(2))``
        works. The result is cached.

    Raises
    ------
    TypeError
        If n is not an integer or a knot is not a number.
    ValueError
        If n < 1, or the knots are not n+1 strictly increasing finite numbers.

    Notes
    -----
    For each of the n-1 interior points P_j (j = 1 ... n-1), four equations:

    .. math::

        x_{j-1}(1) = x_j, \\quad x_j(0) = x_j, \\quad
        \\frac{x'_{j-1}(1)}{h_{j-1}} = \\frac{x'_j(0)}{h_j}, \\quad
        \\frac{x''_{j-1}(1)}{h_{j-1}^2} = \\frac{x''_j(0)}{h_j^2}

    (with h = 1 for the default knots, so simply equal derivatives), and at the two ends:

    .. math::

        x_0(0) = x_0, \\quad x_{n-1}(1) = x_n, \\quad x''_0(0) = 0, \\quad x''_{n-1}(1) = 0.

    That is 4(n-1) + 4 = 4n equations for 4n unknowns.

    **Note on the chapter.** The chapter's figure names its two segments P_1P_2 and P_2P_3,
    while the text numbers the points from P_0; its sentence "For n-1 interior points
    there will be 4n-4 equations" counts the four interior equations per point (it ends
    with "4n-4=4 unknown", meaning equations). "The segment P0P1 will pass through segment
    P0" means: the first segment starts at the point P_0 (and the last one ends at P_n).
    Its definition of "natural" — adjacent sections with equal first and second
    derivatives — is the C² condition that every cubic spline of section 7.2 has; what
    makes this spline *natural* is the end condition, a zero second derivative at P_0 and
    at P_n.

    Examples
    --------
    >>> import sympy
    >>> equations, unknowns = natural_spline_equations(2)
    >>> len(equations), len(unknowns)
    (8, 8)
    >>> solution = sympy.solve(equations, unknowns)
    >>> solution[sympy.Symbol("a_{0,3}")]
    x_0/4 - x_1/2 + x_2/4
    """
    n = as_int(n, "n", minimum=1, rule=_TOO_FEW)
    return _equations(n, _symbolic_knots(knots, n))


def _symbolic_knots(knots, n):
    """Check optional knots for the SymPy system; return a hashable tuple or None."""
    if knots is None:
        return None
    import sympy

    if isinstance(knots, (str, bytes)):
        raise TypeError(f"knots must be a sequence of numbers, got the string {knots!r}")
    try:
        values = tuple(sympy.sympify(k, strict=True) for k in knots)
    except (TypeError, sympy.SympifyError):
        raise TypeError("knots must be a sequence of numbers (u_0 < u_1 < ... < u_n)") from None
    if len(values) != n + 1:
        raise ValueError(f"knots must hold n+1 = {n + 1} values u_0 ... u_n; got {len(values)}")
    if not all(v.is_number and v.is_real and v.is_finite for v in values):
        raise ValueError("knots must be finite real numbers (u_0 < u_1 < ... < u_n)")
    if not all(b > a for a, b in zip(values, values[1:])):
        raise ValueError("knots must be strictly increasing (u_0 < u_1 < ... < u_n)")
    return values


@functools.lru_cache(maxsize=64)
def _equations(n, knots):
    import sympy

    lam = lam_symbol()
    data = tuple(sympy.Symbol(f"x_{j}") for j in range(n + 1))
    coefficient = [[sympy.Symbol(f"a_{{{i},{k}}}") for k in range(4)] for i in range(n)]
    segments = tuple(sum(c * lam**k for k, c in enumerate(row)) for row in coefficient)
    if knots is None:
        steps = [sympy.Integer(1)] * n
    else:
        steps = [b - a for a, b in zip(knots, knots[1:])]

    def value(i, at, order=0):
        """d^order x_i / du^order at λ = at (derivatives with respect to u)."""
        return sympy.diff(segments[i], lam, order).subs(lam, at) / steps[i] ** order

    equations, labels = [], []
    for j in range(1, n):
        equations += [
            sympy.Eq(value(j - 1, 1), data[j]),
            sympy.Eq(value(j, 0), data[j]),
            sympy.Eq(value(j - 1, 1, 1), value(j, 0, 1)),
            sympy.Eq(value(j - 1, 1, 2), value(j, 0, 2)),
        ]
        labels += [
            f"P_{j} lies on segment {j - 1}",
            f"P_{j} lies on segment {j}",
            f"equal first derivatives at P_{j}",
            f"equal second derivatives at P_{j}",
        ]
    equations += [
        sympy.Eq(value(0, 0), data[0]),
        sympy.Eq(value(n - 1, 1), data[n]),
        sympy.Eq(value(0, 0, 2), 0),
        sympy.Eq(value(n - 1, 1, 2), 0),
    ]
    labels += [
        "segment 0 starts at P_0",
        f"segment {n - 1} ends at P_{n}",
        "second derivative 0 at P_0",
        f"second derivative 0 at P_{n}",
    ]
    return NaturalSplineEquations(
        equations=tuple(equations),
        unknowns=tuple(c for row in coefficient for c in row),
        data=data,
        labels=tuple(labels),
        segments=segments,
        lam=lam,
        knots=tuple(range(n + 1)) if knots is None else knots,
    )


def solve_natural_spline_symbolically(values, knots=None):
    """Solve the chapter's 4n equations exactly for one component's data values.

    Parameters
    ----------
    values : sequence of n+1 numbers
        One coordinate of the points, x_0 ... x_n (ints and SymPy rationals stay exact).
    knots : sequence of n+1 numbers, optional
        As in :func:`natural_spline_equations`; the default is 0, 1, ..., n.

    Returns
    -------
    sympy.Matrix, shape (n, 4)
        Row i holds a_{i,0} ... a_{i,3} of segment i (eq. 7.1), the same numbers as
        ``NaturalSpline(points, ...).segment_coefficients[i, :, component]`` (for the
        same knots).

    Raises
    ------
    TypeError
        If a value is not a number.
    ValueError
        If there are fewer than 2 values or a value is not finite.

    Notes
    -----
    The data values are substituted into :func:`natural_spline_equations` and the linear
    system is solved by SymPy's exact LU decomposition, which is what ``sympy.solve``
    does for a linear system, only faster. It is dense and meant for lessons (n up to a
    few dozen); :class:`NaturalSpline` is the O(n) numeric route.

    Examples
    --------
    >>> exact = solve_natural_spline_symbolically([0, 1, 0])
    >>> exact
    Matrix([
    [0, 3/2,    0, -1/2],
    [1,   0, -3/2,  1/2]])
    >>> numeric = NaturalSpline([[0, 0], [1, 1], [2, 0]]).segment_coefficients[:, :, 1]
    >>> bool(np.allclose(np.array(exact, dtype=float), numeric))
    True
    """
    import sympy

    exact = _symbolic_values(values)
    system = natural_spline_equations(len(exact) - 1, knots)
    substitution = dict(zip(system.data, exact))
    equations = [eq.subs(substitution) for eq in system.equations]
    matrix, rhs = sympy.linear_eq_to_matrix(equations, system.unknowns)
    solution = matrix.LUsolve(rhs)
    return sympy.Matrix(len(exact) - 1, 4, list(solution))


def _symbolic_values(values):
    """Check one component's data values; return them as SymPy numbers."""
    import sympy

    if isinstance(values, (str, bytes)):
        raise TypeError(f"values must be numbers, got the string {values!r}")
    if np.ndim(values) != 1:
        raise ValueError(
            "values must be one coordinate of the points, a 1-D sequence x_0 ... x_n; "
            f"got shape {np.shape(values)}"
        )
    exact = []
    for v in values:
        if isinstance(v, (str, bytes, bool)) or not isinstance(v, (numbers.Number, sympy.Basic)):
            raise TypeError(f"values must be numbers, got {v!r}")
        v = sympy.sympify(v)
        if not (v.is_number and v.is_real and v.is_finite):
            raise ValueError(f"values must be finite real numbers, got {v}")
        exact.append(v)
    if len(exact) < 2:
        raise ValueError(f"values needs at least 2 entries ({_TOO_FEW}); got {len(exact)}")
    return exact


# ---------------------------------------------------------------------------------------
# The numeric spline
# ---------------------------------------------------------------------------------------


class NaturalSpline(PiecewiseCurve):
    """The natural cubic spline through every point (section 7.3.1, eq. 7.1-7.2).

    A :class:`course.curve.PiecewiseCurve`: ``spline(lam, nu=0)`` evaluates the curve or
    its nu-th derivative with respect to the *global* parameter λ.

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        The points P_0 ... P_n as rows, dim 2 or 3, n >= 1.
    parametrization : {"uniform", "chord", "centripetal"}
        Where the knots λ_0 < ... < λ_n (the global parameter at each point) go:
        "uniform" puts them at 0, 1, ..., n (the chapter's choice: the local parameter
        runs over [0, 1] on every segment at unit speed); "chord" spaces them by the
        distances |P_{i+1} - P_i|; "centripetal" by the square roots of those distances.

    Attributes
    ----------
    points, control_points : numpy.ndarray, shape (n+1, dim)
        The same read-only copy of the points (the spline passes through them; they are
        its control points in the sense of :class:`course.curve.Curve`).
    n : int
        The number of segments.
    parametrization : str
    knots : numpy.ndarray, shape (n+1,)
        The global parameter λ_i at each point (read-only); also :attr:`breaks`.
    segment_coefficients : numpy.ndarray, shape (n, 4, dim)
        ``segment_coefficients[i, k]`` is a_k of segment i in eq. 7.1, the coefficient of
        t^k in the chapter's *local* parameter t = (λ - λ_i) / (λ_{i+1} - λ_i) ∈ [0, 1]
        (read-only).
    coefficients : numpy.ndarray, shape (n, 4, dim)
        As for every piecewise curve: the coefficient of (λ - λ_i)^k in the *global* λ,
        a_k / h_i^k with h_i = λ_{i+1} - λ_i (read-only). For the uniform
        parametrization h_i = 1, so both arrays hold the same numbers.
    domain : tuple of float
        ``(knots[0], knots[-1])``.

    Raises
    ------
    TypeError
        If the points or the parametrization are not of the right type.
    ValueError
        If there are fewer than 2 points, the shape is wrong, a coordinate is NaN or
        infinite, the parametrization is unknown, or two consecutive points coincide
        under "chord" or "centripetal" (a zero-length chord gives repeated knots).

    Notes
    -----
    *Global and local λ.* The chapter writes each segment in its own parameter running
    over [0, 1] (eq. 7.1). The spline as a whole uses one global parameter ``lam`` over
    ``[knots[0], knots[-1]]``; on segment i the chapter's local parameter is
    t = (λ - λ_i) / h_i. With uniform knots λ = i + t, so derivatives with respect to
    the global and the local parameter agree; otherwise d/dλ = (1 / h_i) d/dt on segment
    i, and ``spline(lam, nu)`` always means d^nu P / dλ^nu in the global λ.

    With M_i the second derivative (with respect to λ) at P_i, the conditions of
    :func:`natural_spline_equations` reduce to M_0 = M_n = 0 and, at every interior
    point,

    .. math::

        h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
        = 6 \\left( \\frac{P_{i+1} - P_i}{h_i} - \\frac{P_i - P_{i-1}}{h_{i-1}} \\right),

    a strictly diagonally dominant tridiagonal system (one right-hand side per
    coordinate), solved in O(n) by cyclic reduction. The coefficients of eq. 7.1 follow:

    .. math::

        a_0 = P_i, \\quad a_1 = P_{i+1} - P_i - \\frac{h_i^2}{6} (2 M_i + M_{i+1}), \\quad
        a_2 = \\frac{h_i^2}{2} M_i, \\quad a_3 = \\frac{h_i^2}{6} (M_{i+1} - M_i).

    The spline has no local control (section 7.3.1): moving one point changes every M_i
    and so every segment. The third derivative is constant on each segment and jumps at
    the interior points; the fourth and higher are 0.

    Examples
    --------
    >>> spline = NaturalSpline([[0, 0], [1, 2], [3, 1], [4, 0]])
    >>> bool(np.allclose(spline(spline.knots), spline.points))
    True
    >>> bool(np.allclose(spline(spline.domain, nu=2), 0))
    True
    >>> a = spline.segment_coefficients[1]   # segment 1, a_0 ... a_3 as rows
    >>> t = 0.25
    >>> bool(np.allclose(spline(1 + t), a[0] + a[1] * t + a[2] * t**2 + a[3] * t**3))
    True
    """

    section = "7.3.1"

    def __init__(self, points, parametrization="uniform"):
        points = as_points(points, "points", min_points=2, rule=_TOO_FEW)
        self.parametrization = _check_parametrization(parametrization)
        self.n = points.shape[0] - 1
        knots = _knots(points, self.parametrization)
        planar = _natural_coefficients(points, knots, self.parametrization == "uniform")
        # The inputs were checked (and any overflow reported) above: no second check.
        self._setup(knots, _local_coefficients(planar, knots), points)
        planar.setflags(write=False)
        self.segment_coefficients = planar.transpose(2, 1, 0)

    @property
    def points(self):
        """The points P_0 ... P_n the spline passes through (read-only rows)."""
        return self.control_points

    @property
    def knots(self):
        """The global parameter λ_i at each point P_i (read-only); the same as ``breaks``."""
        return self.breaks

    def _repr_fields(self):
        return [f"n={self.n} segments", f"parametrization={self.parametrization!r}"] + \
            Curve._repr_fields(self)


def _check_parametrization(parametrization):
    if not isinstance(parametrization, str):
        raise TypeError(
            f"parametrization must be one of {', '.join(map(repr, PARAMETRIZATIONS))}; "
            f"got {parametrization!r}"
        )
    if parametrization not in PARAMETRIZATIONS:
        raise ValueError(
            f"parametrization must be one of {', '.join(map(repr, PARAMETRIZATIONS))}; "
            f"got {parametrization!r}"
        )
    return parametrization


def _knots(points, parametrization):
    """The parameter u_i at each point: 0..n, cumulative chord, or cumulative sqrt(chord)."""
    n = points.shape[0] - 1
    if parametrization == "uniform":
        return np.arange(n + 1, dtype=np.float64)
    with np.errstate(over="ignore", invalid="ignore"):  # overflow is reported below
        chord = np.diff(points, axis=0)
        lengths = np.sqrt(np.einsum("ij,ij->i", chord, chord))
    steps = lengths if parametrization == "chord" else np.sqrt(lengths)
    knots = np.zeros(n + 1)
    np.cumsum(steps, out=knots[1:])
    if not np.isfinite(knots[-1]):
        raise ValueError(
            f"points: the coordinates are too large for the {parametrization} "
            "parametrization (the chord lengths overflow)"
        )
    flat = np.flatnonzero(np.diff(knots) <= 0)
    if flat.size:
        j = int(flat[0])
        raise ValueError(
            f"points: P_{j} and P_{j + 1} coincide (a zero-length chord), so the "
            f"{parametrization!r} parametrization gives knots that are not strictly "
            "increasing; remove the repeated point or use parametrization='uniform'"
        )
    return knots


def _natural_coefficients(points, knots, uniform):
    """Solve for the second derivatives and return eq. 7.1's a_k as shape (dim, 4, n)."""
    y = np.ascontiguousarray(points.T)  # (dim, n+1): one row per coordinate
    dim, n = y.shape[0], y.shape[1] - 1
    with np.errstate(over="ignore", invalid="ignore"):  # overflow is reported below
        dy = np.diff(y, axis=1)  # P_{i+1} - P_i
    if uniform:
        h2 = 1.0
        slope = dy
        a = np.ones(n - 1)
        b = np.full(n - 1, 4.0)
    else:
        h = np.diff(knots)
        h2 = h * h
        slope = dy / h
        a = h[:-1].copy()
        b = 2.0 * (h[:-1] + h[1:])
    second = np.zeros((dim, n + 1))  # M_0 = M_n = 0: the natural end condition
    if n > 1:
        c = np.ones(n - 1) if uniform else h[1:].copy()
        a[0] = 0.0
        c[-1] = 0.0
        with np.errstate(over="ignore", invalid="ignore"):  # reported just below
            rhs = slope[:, 1:] - slope[:, :-1]
            rhs *= 6.0
            second[:, 1:-1] = _solve_tridiagonal(a, b, c, rhs)
    if not (np.all(np.isfinite(second)) and np.all(np.isfinite(dy))):
        raise ValueError("points: the coordinates are too large; the spline's derivatives overflow")
    left, right = second[:, :-1], second[:, 1:]
    planar = np.empty((dim, 4, n))
    planar[:, 0] = y[:, :-1]
    np.multiply(left, h2 / 2.0, out=planar[:, 2])
    np.subtract(right, left, out=planar[:, 3])
    planar[:, 3] *= h2 / 6.0
    np.add(left, left, out=planar[:, 1])
    planar[:, 1] += right
    planar[:, 1] *= -h2 / 6.0
    planar[:, 1] += dy
    return planar


def _local_coefficients(planar, knots):
    """Rescale eq. 7.1's a_p (in λ = s / h_i) to powers of s = u - u_i: c_p = a_p / h_i^p.

    Returns shape (n, 4, dim), the layout of :class:`course.curve.PiecewiseCurve`.
    """
    scale = (1.0 / np.diff(knots))[None, None, :] ** np.arange(4.0)[None, :, None]
    return (planar * scale).transpose(2, 1, 0)


def _solve_tridiagonal(a, b, c, d):
    """Solve a_r x_{r-1} + b_r x_r + c_r x_{r+1} = d_r for every row r, by cyclic reduction.

    Parameters
    ----------
    a, b, c : numpy.ndarray, shape (m,)
        Sub-, main and super-diagonal; ``a[0]`` and ``c[-1]`` must be 0.
    d : numpy.ndarray, shape (dim, m)
        One right-hand side per row of ``d``.

    Returns
    -------
    numpy.ndarray, shape (dim, m)

    Notes
    -----
    Each reduction step eliminates the even-numbered unknowns from the odd-numbered rows,
    which leaves a tridiagonal system of half the size; once it is small (fewer than 16
    rows) it is solved directly and the even unknowns are recovered level by level.
    Every step is a handful of whole-array NumPy operations, so the total work is O(m)
    with only about log2(m) Python-level steps (a Python loop over the rows would be far
    slower). For a strictly diagonally dominant matrix, as here, cyclic reduction
    is stable and keeps the dominance at every level. The system is padded with
    identity rows to a size q 2^k - 1 (q <= 16) so that every level has odd size.
    """
    m = b.shape[0]
    levels = 0
    while (16 << levels) - 1 < m:
        levels += 1
    size = (-(-(m + 1) // (1 << levels)) << levels) - 1
    if size > m:
        pad = size - m
        a = np.concatenate([a, np.zeros(pad)])
        b = np.concatenate([b, np.ones(pad)])
        c = np.concatenate([c, np.zeros(pad)])
        d = np.concatenate([d, np.zeros((d.shape[0], pad))], axis=1)
    stack = []
    for _ in range(levels):
        a_even, b_even, c_even, d_even = a[0::2], b[0::2], c[0::2], d[:, 0::2]
        inverse = 1.0 / b_even
        alpha = a[1::2] * inverse[:-1]  # multiple of the row above
        gamma = c[1::2] * inverse[1:]  # multiple of the row below
        stack.append((a_even, inverse, c_even, d_even))
        b = b[1::2] - alpha * c_even[:-1] - gamma * a_even[1:]
        d = d[:, 1::2] - alpha * d_even[:, :-1] - gamma * d_even[:, 1:]
        a = -alpha * a_even[:-1]
        c = -gamma * c_even[1:]
    # The last level has fewer than 16 rows: a tiny dense solve is the quickest there.
    tail = np.diag(b) + np.diag(a[1:], -1) + np.diag(c[:-1], 1)
    x = np.linalg.solve(tail, d.T).T if b.shape[0] else d
    for a_even, inverse, c_even, d_even in reversed(stack):
        full = np.empty((d_even.shape[0], 2 * inverse.shape[0] - 1))
        full[:, 1::2] = x
        even = full[:, 0::2]
        even[:] = d_even
        even[:, 1:] -= a_even[1:] * x
        even[:, :-1] -= c_even[:-1] * x
        even *= inverse
        x = full
    return x[:, :m]
