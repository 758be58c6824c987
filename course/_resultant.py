r"""Where two plane Bézier pieces cross, algebraically: implicitise one, substitute the other.

Beyond the chapter; the fast path of :func:`course.intersections.intersections`.

A plane Bézier piece A(s) of degree n (eq. 7.11; rational ones in homogeneous form
(w x, w y, w)) is part of an algebraic curve F(x, y) = 0 of degree n. With
p(s) = Σ_k w_k (x_k - x) B_{k,n}(s) and q(s) = Σ_k w_k (y_k - y) B_{k,n}(s), a point
(x, y) is on that curve exactly when p and q have a common root s, that is when their
*Bézout resultant* vanishes:

.. math::

    \frac{p(s) q(t) - p(t) q(s)}{s - t} = \sum_{i,j=0}^{n-1} M_{ij}(x, y)\, s^i t^j,
    \qquad F(x, y) = \det M(x, y).

Each entry of M is bilinear in the coefficients of p and q, so ``M = C_0 - x C_x - y C_y``
is linear in x and y; the bilinear forms are derived once per degree in SymPy
(:func:`bezout_tensor`). At a point A(s) of the curve M has the kernel vector
(1, s, s², ...), which gives s back (inversion).

Substituting the other piece B(t) = (U, V) / W of degree m gives
f(t) = W(t)^n F(B(t)) = det (W C_0 - U C_x - V C_y), a polynomial of degree n m in t whose
roots are the parameters of B where it meets the whole algebraic curve of A.
:func:`crossing_starts` samples f at n m + 1 Chebyshev points, rewrites it in the Bernstein
basis of a few sub-intervals of [0, 1] and isolates its roots there by Descartes' rule of
signs for Bernstein coefficients (an interval whose coefficients change sign once holds
exactly one root; no change and coefficients bounded away from zero, none). Each root is
polished by Newton's method on f, and the kernel of M gives the matching s.

Two plane cubics, the common case, take :func:`cubic_crossing_starts`: the same
algebra on Python floats (at this size each NumPy call costs more than the arithmetic).
There the Bézout matrix is written in the power basis of s, where only three of its
entries depend on the point (:func:`cubic_resultant`, derived in SymPy and turned into
straight-line code by ``lambdify``), and f's ten power coefficients come from products of
the entries' cubics in t instead of determinants at sample points; one NumPy product
gives the Bernstein coefficients on the sub-intervals, and the same rule of signs
follows. A start is only dropped for an s beyond the piece once its t has been refined
to the root (:func:`_refine`): next to a double point of A the first guess can give the
other branch's s.

Whatever this cannot decide safely, it hands back as ``None`` so that the caller uses
subdivision instead: f identically zero (the pieces overlap, or A is a straight or
degenerate piece), two roots in one interval (a tangential touch is a double root), a
coefficient near zero without a sign change (a near touch), or a point where the kernel
is not one-dimensional (B passes through a double point of A).
"""

import functools
import math
import operator

import numpy as np

#: Sub-intervals of [0, 1] for the root isolation; their ends are offset from round
#: numbers, so that a root exactly at λ = 1/2 (common in tests) is not at an end.
N_INTERVALS = 16
#: Largest n m for which the algebraic route is used (degree 16: cubic-quintic, quartic).
MAX_DEGREE = 16


@functools.cache
def bezout_tensor(n):
    r"""T with M_ij = Σ_kl T[i, j, k, l] p_k q_l: the Bézout matrix of two degree-n polynomials.

    Parameters
    ----------
    n : int
        The degree (n >= 1) of p(s) = Σ_k p_k B_{k,n}(s) and q(s) = Σ_l q_l B_{l,n}(s),
        given by their Bernstein coefficients (eq. 7.12).

    Returns
    -------
    numpy.ndarray, shape (n, n, n + 1, n + 1)
        Derived in SymPy: T[..., k, m] holds the coefficients of s^i t^j in
        (B_k(s) B_m(t) - B_k(t) B_m(s)) / (s - t); it is antisymmetric in (k, m).

    Examples
    --------
    For lines, M is 1 x 1 and det M = p_1 q_0 - p_0 q_1 (zero when p and q share a root):

    >>> bezout_tensor(1)[0, 0].tolist()
    [[0.0, -1.0], [1.0, 0.0]]
    """
    import sympy

    s, t = sympy.symbols("s t")
    basis = [sympy.binomial(n, k) * s**k * (1 - s) ** (n - k) for k in range(n + 1)]
    tensor = np.zeros((n, n, n + 1, n + 1))
    for k in range(n + 1):
        for m in range(k + 1, n + 1):
            quotient = sympy.cancel((basis[k] * basis[m].subs(s, t)
                                     - basis[k].subs(s, t) * basis[m]) / (s - t))
            for (i, j), c in sympy.Poly(quotient, s, t).terms():
                tensor[i, j, k, m] = float(c)
                tensor[i, j, m, k] = -float(c)
    tensor.setflags(write=False)
    return tensor


@functools.cache
def _setup(n, m):
    """Constant matrices for pieces of degrees (n, m), built once.

    ``implicit``: ha.ravel() -> the three n x n matrices (as rows of n n) that M is made of,
    in two products; ``basis``: B's Bernstein basis at the n m + 1 Chebyshev nodes;
    ``local``: node values -> Bernstein coefficients on each interval; ``ends``.
    """
    tensor = bezout_tensor(n).reshape(n * n, n + 1, n + 1)
    rows = n + 1
    # stack[r] = sign_r T(ha[:, a_r], ha[:, c_r]): the coefficients of U, V and W in M.
    implicit = np.zeros((3, n * n, rows, 3, rows, 3))
    for r, (a, c, sign) in enumerate(((2, 1, -1.0), (0, 2, -1.0), (0, 1, 1.0))):
        implicit[r, :, :, a, :, c] = sign * tensor
    implicit = implicit.reshape(3 * n * n * rows * 3, rows * 3)
    degree = n * m
    count = degree + 1
    theta = np.pi * (np.arange(count) + 0.5) / count
    basis = _bernstein_matrix(m, 0.5 + 0.5 * np.cos(theta))
    # Values at the nodes -> Chebyshev coefficients on [0, 1] (a discrete cosine transform).
    to_chebyshev = 2.0 / count * np.cos(np.outer(np.arange(count), theta))
    to_chebyshev[0] *= 0.5
    ends = np.array(_ends())
    grid = np.linspace(0.0, 1.0, count)
    to_bernstein = np.linalg.inv(_bernstein_matrix(degree, grid))
    blocks = []
    for lo, hi in zip(ends[:-1], ends[1:]):
        z = 2.0 * (lo + (hi - lo) * grid) - 1.0  # the Chebyshev variable on [-1, 1]
        blocks.append(to_bernstein @ np.polynomial.chebyshev.chebvander(z, degree)
                      @ to_chebyshev)
    return implicit, basis, np.concatenate(blocks), ends.tolist()


def _bernstein_matrix(n, u):
    i = np.arange(n + 1)
    binomials = np.array([math.comb(n, k) for k in i], dtype=float)
    return binomials * u[:, None] ** i * (1 - u[:, None]) ** (n - i)


def implicit_form(ha):
    """The implicit equation of a plane piece: M(x, y, w) = w C_0 - x C_x - y C_y.

    Parameters
    ----------
    ha : numpy.ndarray, shape (n + 1, 3)
        Homogeneous Bernstein control points (w x, w y, w), weights positive, n >= 1.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        ``implicit`` (3, n n): M of a homogeneous point h is ``h @ implicit``, in the
        piece's own frame (its first point at the origin, which keeps the resultant well
        conditioned); ``move`` (3, 3), homogeneous points times it are in that frame
        (``implicit = move @ stack``, ``stack`` the rows of C_x, C_y, C_0 with their
        signs there); ``ha`` moved into it.
    """
    n = len(ha) - 1
    implicit = _setup(n, n)[0]
    x0, y0 = float(ha[0, 0] / ha[0, 2]), float(ha[0, 1] / ha[0, 2])
    move = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-x0, -y0, 1.0]])
    moved = ha @ move
    flat = moved.ravel()
    stack = ((implicit @ flat).reshape(-1, flat.shape[0]) @ flat).reshape(3, n * n)
    return move @ stack, move, moved


def crossing_starts(form, hb):
    """Parameter pairs (s, t) near every crossing of plane pieces A and B, or None.

    Parameters
    ----------
    form : tuple
        :func:`implicit_form` of A, of degree n.
    hb : numpy.ndarray, shape (m + 1, 3)
        Homogeneous Bernstein control points of B, weights positive; n <= m and
        n m <= MAX_DEGREE.

    Returns
    -------
    list of (float, float, float, float) or None
        Starts (s, t, t_lo, t_hi) for Newton's method on A(s) = B(t): one per root t of
        the resultant in [0, 1], which is the only root in [t_lo, t_hi]. Roots whose s
        lies outside [0, 1] are included (Newton tells them apart). None where the
        resultant cannot decide (see the module docstring): use subdivision.
    """
    implicit, _, moved_a = form
    n, m = len(moved_a) - 1, len(hb) - 1
    _, basis, local_maps, ends = _setup(n, m)
    mixed = hb @ implicit  # M's entries in B's Bernstein basis, (m + 1, n n)
    matrices = basis @ mixed
    values = np.linalg.det(matrices.reshape(-1, n, n)) if n > 1 else matrices[:, 0]
    bound = (n * float(np.abs(mixed).max())) ** n  # Hadamard: |det M| <= bound
    count = n * m + 1
    local = local_maps @ values
    guesses = _isolate(local, count, bound)
    if guesses is None:
        return None
    columns = list(zip(*mixed.tolist()))
    starts = []
    for k, u in guesses:
        lo, hi = ends[k], ends[k + 1]
        t = lo + u * (hi - lo)
        s = _inverse(columns, t, n, m, moved_a, hb, form)
        if s is not None and not -1.0 < s < 2.0:  # only an exact t may rule a root out
            t = lo + _refine(local[k * count:(k + 1) * count].tolist(), u) * (hi - lo)
            s = _inverse(columns, t, n, m, moved_a, hb, form)
        if s is None:
            return None
        starts.append((s, t, lo, hi))
    return starts


def _refine(row, u):
    """The root in [0, 1] of the Bernstein polynomial Σ row_i B_{i,N}(u), from the guess u.

    Newton's method safeguarded by bisection: the ends row_0 and row_N have opposite
    signs (one root inside, by Descartes' rule), so the root stays bracketed. Where they do
    not (a root at an end), u is returned as it is.

    A start's s (from the kernel at the guess) says whether B meets A's piece or its
    algebraic curve beyond it; the linear guess is good to a few 1e-3 of the interval,
    and next to a double point of A that can give the other branch's s. So a start is
    dropped only on the s at the root found here.
    """
    n = len(row) - 1
    negative = row[0] < 0.0
    if row[0] == 0.0 or row[-1] == 0.0 or negative == (row[-1] < 0.0):
        return u
    scaled = [c * math.comb(n, i) for i, c in enumerate(row)]
    slopes = [n * math.comb(n - 1, i) * (row[i + 1] - row[i]) for i in range(n)]
    lo, hi = 0.0, 1.0
    for _ in range(100):
        value = _bernstein_value(scaled, u)
        if value == 0.0:
            return u
        if (value < 0.0) == negative:
            lo = u
        else:
            hi = u
        slope = _bernstein_value(slopes, u)
        new = u - value / slope if slope != 0.0 else -1.0
        if not lo < new < hi:
            new = 0.5 * (lo + hi)
        if abs(new - u) <= 1e-15:
            return new
        u = new
    return u


def _bernstein_value(scaled, u):
    """Σ scaled_i u^i (1 - u)^(N - i): Horner's rule in u / (1 - u) (or its inverse)."""
    n = len(scaled) - 1
    total = 0.0
    if u <= 0.5:
        ratio = u / (1.0 - u)
        for c in reversed(scaled):
            total = total * ratio + c
        return total * (1.0 - u) ** n
    ratio = (1.0 - u) / u
    for c in scaled:
        total = total * ratio + c
    return total * u**n


_largest, _smallest = np.maximum.reduce, np.minimum.reduce


def _isolate(local, count, bound):
    """Isolate the resultant's roots in the sub-intervals of [0, 1] by Descartes' rule.

    ``local`` holds its Bernstein coefficients on each of the ``N_INTERVALS`` intervals
    (``count`` each), ``bound`` a bound on its size. Returns (interval, u) per root, u
    the root's guess in that interval's own parameter, or None if the resultant vanishes
    or an interval may hold two roots (see :func:`crossing_starts`).
    """
    magnitudes = np.abs(local)
    biggest = float(_largest(magnitudes))
    if not biggest > 1e-10 * bound:
        return None  # f vanishes: overlapping pieces, or A is degenerate (straight)
    near = 1e-6 * biggest
    negative = np.signbit(local)
    changes = (negative[1:] != negative[:-1]).nonzero()[0].tolist()
    changes = [i for i in changes if (i + 1) % count]  # not across two intervals
    if float(_smallest(magnitudes)) > near:  # the usual case: nothing near zero
        rows = [i // count for i in changes]
        if len(set(rows)) < len(rows):
            return None  # two roots in one interval: perhaps a tangential touch
        item = local.item
        guesses = []
        for i, k in zip(changes, rows):
            b0 = item(i)
            guesses.append((k, (i - k * count + b0 / (b0 - item(i + 1))) / (count - 1)))
        return guesses
    return _careful_guesses(local.tolist(), magnitudes.tolist(), changes, count, near)


def _careful_guesses(bern, magnitudes, changes, count, near):
    """:func:`crossing_starts`'s interval analysis when some coefficient is near zero.

    A coefficient at an end of an interval near zero is a root there (the value at the
    end); Descartes' rule then counts the roots inside on the other coefficients (f / t
    has the Bernstein coefficients b_1 ... b_N up to positive factors).
    """
    guesses = []
    for k in range(N_INTERVALS):
        first = k * count
        tail = magnitudes[first:first + count]
        at_start, at_end = tail[0] <= near, tail[-1] <= near
        inner = [i - first for i in changes
                 if first + at_start <= i < first + count - 1 - at_end]
        if len(inner) >= 2 or (inner and (at_start or at_end)):
            return None  # two roots close together: perhaps a tangential touch
        if inner:
            i = inner[0]
            others = tail[1:i] + tail[i + 2:-1]
            b0, b1 = bern[first + i], bern[first + i + 1]
            guesses.append((k, (i + b0 / (b0 - b1)) / (count - 1)))
        else:
            others = tail[1:-1]
        if others and min(others) <= near:
            return None  # the resultant nearly touches zero: a (near) tangency
        if at_start:
            guesses.append((k, 0.0))
        if at_end:
            guesses.append((k, 1.0))
    return guesses


def _inverse(columns, t, n, m, moved_a, hb, form):
    """The s with A(s) = B(t), from the kernel (1, s, s², ...) of M(B(t)); None if the
    kernel is not one-dimensional (B(t) is a double point of A)."""
    mu = 1.0 - t
    if m == 3:
        beta = [mu * mu * mu, 3.0 * t * mu * mu, 3.0 * t * t * mu, t * t * t]
    else:
        beta = [math.comb(m, k) * t**k * mu ** (m - k) for k in range(m + 1)]
    if n == 1:  # a line: M is 1 x 1; s is the root of p(s) (or of q(s)), linear in s
        moved_b = hb @ form[1]
        u, v, w = (sum(map(operator.mul, beta, c)) for c in zip(*moved_b.tolist()))
        (x0, y0, w0), (x1, y1, w1) = moved_a.tolist()
        p0, p1, q0, q1 = x0 * w - u * w0, x1 * w - u * w1, y0 * w - v * w0, y1 * w - v * w1
        if abs(p0 - p1) >= abs(q0 - q1):
            return p0 / (p0 - p1) if p0 != p1 else None
        return q0 / (q0 - q1)
    if m == 3:
        b0, b1, b2, b3 = beta
        entries = [b0 * c0 + b1 * c1 + b2 * c2 + b3 * c3 for c0, c1, c2, c3 in columns]
    else:
        entries = [sum(map(operator.mul, beta, column)) for column in columns]
    if n == 3:
        kernel = _kernel3(entries)
        if kernel is None:
            return None
    elif n == 2:
        rows = [entries[:2], entries[2:]]
        kernel = max([(-r[1], r[0]) for r in rows], key=lambda k: abs(k[0]) + abs(k[1]))
        if not abs(kernel[0]) + abs(kernel[1]) > 1e-8 * max(map(abs, entries)):
            return None
    else:
        rows = [entries[i * n:(i + 1) * n] for i in range(n)]
        _, values, vectors = np.linalg.svd(np.array(rows))
        kernel = vectors[-1].tolist()
        if not values[-2] > 1e-6 * values[0]:
            return None
    return _kernel_parameter(kernel)


def _kernel3(entries):
    """The kernel of a 3 x 3 matrix (row-major entries), as the cross product of its two
    most independent rows; None if no two rows are independent (rank below 2).

    Rows r, r' count as independent when sin² of their angle, |r × r'|² / (|r|² |r'|²),
    exceeds 1e-12 (written out: this runs once per crossing)."""
    a0, a1, a2, d0, d1, d2, e0, e1, e2 = entries
    na, nd, ne = a0 * a0 + a1 * a1 + a2 * a2, d0 * d0 + d1 * d1 + d2 * d2, \
        e0 * e0 + e1 * e1 + e2 * e2
    k0, k1, k2 = a1 * d2 - a2 * d1, a2 * d0 - a0 * d2, a0 * d1 - a1 * d0
    best = (k0 * k0 + k1 * k1 + k2 * k2) / (na * nd or 1.0)
    u0, u1, u2 = a1 * e2 - a2 * e1, a2 * e0 - a0 * e2, a0 * e1 - a1 * e0
    sin2 = (u0 * u0 + u1 * u1 + u2 * u2) / (na * ne or 1.0)
    if sin2 > best:
        best, k0, k1, k2 = sin2, u0, u1, u2
    u0, u1, u2 = d1 * e2 - d2 * e1, d2 * e0 - d0 * e2, d0 * e1 - d1 * e0
    sin2 = (u0 * u0 + u1 * u1 + u2 * u2) / (nd * ne or 1.0)
    if sin2 > best:
        best, k0, k1, k2 = sin2, u0, u1, u2
    return (k0, k1, k2) if best > 1e-12 else None  # sin² of the angle between the rows


def _kernel_parameter(kernel):
    """s from a kernel vector proportional to (1, s, s², ...); None if it is not."""
    i = 0 if abs(kernel[0]) >= abs(kernel[1]) else \
        max(range(len(kernel) - 1), key=lambda k: abs(kernel[k]))
    if kernel[i] == 0.0:
        return None
    return kernel[i + 1] / kernel[i]


# --------------------------------------------------------------------------- two cubics
#
# Two plane cubic pieces are the common case (and the benchmark's). At this size every
# NumPy call (1-3 µs) costs more than the arithmetic, so this route works on Python
# floats: power forms instead of Bernstein ones, the Bézout matrix written in the power
# basis of s (where it is sparse), and the resultant's ten power coefficients as
# straight-line code that SymPy derives and lambdify writes. One NumPy product is left:
# the Bernstein coefficients on the sub-intervals.


def _power_bezout(p, q, s, t):
    """The Bézout matrix of p(s) = Σ p_k s^k and q(s) = Σ q_k s^k (SymPy, power basis)."""
    import sympy

    n = len(p) - 1
    ps, qs = (sympy.Poly(sum(c * s**k for k, c in enumerate(r)), s, t) for r in (p, q))
    pt, qt = (sympy.Poly(sum(c * t**k for k, c in enumerate(r)), s, t) for r in (p, q))
    quotient, remainder = (ps * qt - pt * qs).div(sympy.Poly(s - t, s, t))
    assert remainder.is_zero  # s = t is a root of the numerator
    return sympy.Matrix(n, n, lambda i, j: quotient.coeff_monomial(s**i * t**j))


@functools.cache
def cubic_resultant():
    r"""The resultant of two plane cubics in power form, derived once in SymPy.

    A is a cubic Bézier piece moved so that A(0) is the origin, with power coefficients
    A(s) = Σ_{k=1}^{3} (a_k, b_k) s^k (eq. 7.11 multiplied out); B(t) = Σ_{k=0}^{3}
    (X_k, Y_k) t^k in the same frame. With p(s) = x(s) - x and q(s) = y(s) - y the
    Bézout matrix of the module docstring, in the power basis of s and t,

    .. math::

        \frac{p(s) q(t) - p(t) q(s)}{s - t} = \sum_{i,j=0}^{2} M_{ij}(x, y)\, s^i t^j,
        \qquad M = \begin{pmatrix} m_1 & m_2 & m_3 \\ m_2 & m_3 + [21] & [31] \\
        m_3 & [31] & [32] \end{pmatrix},

    has m_l = b_l x - a_l y and the constant minors [kl] = a_k b_l - a_l b_k: only three
    entries depend on the point, and the kernel at a point A(s) is (1, s, s²). The
    resultant f(t) = det M(B(t)) is a polynomial of degree 9 in t.

    Returns
    -------
    entries : callable
        ``entries(a1, a2, a3, b1, b2, b3, X0, X1, X2, X3, Y0, Y1, Y2, Y3)``: the power
        coefficients in t of the distinct non-zero entries of M(B(t)), as a list.
    resultant : callable
        ``resultant(*entries(...))``: [f_0, ..., f_9], f(t) = Σ f_k t^k.
    matrix : callable
        ``matrix(a1, a2, a3, b1, b2, b3, x, y)``: the nine entries of M(x, y), row-major.

    Examples
    --------
    The cubic y = x³ (A(s) = (s, s³)) meets the line y = 0, x = t - 1/2 where t = 1/2:

    >>> entries, resultant, matrix = cubic_resultant()
    >>> f = resultant(*entries(1, 0, 0, 0, 0, 1, -0.5, 1, 0, 0, 0, 0, 0, 0))
    >>> [round(c, 12) for c in f][:4]
    [0.125, -0.75, 1.5, -1.0]
    """
    import sympy

    s, t, x, y = sympy.symbols("s t x y")
    a, b = sympy.symbols("a1:4"), sympy.symbols("b1:4")
    xs, ys = sympy.symbols("X0:4"), sympy.symbols("Y0:4")
    matrix = _power_bezout((-x, *a), (-y, *b), s, t)
    on_b = {x: sum(c * t**k for k, c in enumerate(xs)),
            y: sum(c * t**k for k, c in enumerate(ys))}
    # Each distinct entry of M(B(t)) is a cubic in t; a symbol stands for each coefficient.
    symbols, values = [], []
    entries = sympy.zeros(3, 3)
    for i in range(3):
        for j in range(i, 3):
            column = sympy.Poly(sympy.expand(matrix[i, j].subs(on_b)), t).all_coeffs()[::-1]
            for k, c in enumerate(column):
                if c != 0:
                    symbol = sympy.Symbol(f"e{i}{j}_{k}")
                    symbols.append(symbol)
                    values.append(c)
                    entries[i, j] += symbol * t**k
            entries[j, i] = entries[i, j]
    f = sympy.Poly(entries.det(method="berkowitz"), t)
    coefficients = [f.coeff_monomial(t**k) for k in range(10)]
    return (sympy.lambdify([*a, *b, *xs, *ys], values, modules="math"),
            sympy.lambdify(symbols, coefficients, modules="math", cse=True),
            sympy.lambdify([*a, *b, x, y], list(matrix), modules="math"))


@functools.cache
def _power_map(degree):
    """Power coefficients (lowest first) of a polynomial on [0, 1] -> its Bernstein
    coefficients on each sub-interval (eq. 7.12's basis), stacked: (N_INTERVALS (d+1), d+1)."""
    count = degree + 1
    to_bernstein = np.array([[math.comb(i, p) / math.comb(degree, p) for p in range(count)]
                             for i in range(count)])
    blocks = []
    ends = _ends()
    for lo, hi in zip(ends[:-1], ends[1:]):
        h = hi - lo  # f(lo + h u) = Σ_p f_p (lo + h u)^p: the shift and the scaling
        shift = np.array([[math.comb(p, k) * lo ** (p - k) * h**k if p >= k else 0.0
                           for p in range(count)] for k in range(count)])
        blocks.append(to_bernstein @ shift)
    return np.concatenate(blocks)


@functools.cache
def _ends():
    """The ends of the sub-intervals of [0, 1] (N_INTERVALS + 1 floats)."""
    ends = np.linspace(0.0, 1.0, N_INTERVALS + 1)
    ends[1:-1] += 0.0123 * np.sin(np.arange(1, N_INTERVALS))  # not at round numbers
    return ends.tolist()


def cubic_crossing_starts(power_a, power_b):
    """:func:`crossing_starts` for two plane cubic pieces in power form, on Python floats.

    Parameters
    ----------
    power_a, power_b : sequence of two sequences of four floats
        Per coordinate (x, then y), the power coefficients of each piece on [0, 1],
        highest first.

    Returns
    -------
    list of (float, float, float, float) or None
        As :func:`crossing_starts`: (s, t, t_lo, t_hi) per root t of the resultant of
        :func:`cubic_resultant`, or None where it cannot decide (use subdivision).

    Examples
    --------
    y = x³ and the line y = x/4 (x from -1 to 1) cross at x = -1/2, 0, 1/2:

    >>> starts = cubic_crossing_starts([[0, 0, 2, -1], [8, -12, 6, -1]],
    ...                                [[0, 0, 2, -1], [0, 0, 0.5, -0.25]])
    >>> [round(t, 2) for _, t, _, _ in starts]
    [0.25, 0.5, 0.75]
    """
    (a3, a2, a1, ax), (b3, b2, b1, by) = power_a
    (x3, x2, x1, x0), (y3, y2, y1, y0) = power_b
    x0, y0 = x0 - ax, y0 - by  # B in A's frame (A(0) at the origin)
    entries, resultant, matrix = cubic_resultant()
    values = entries(a1, a2, a3, b1, b2, b3, x0, x1, x2, x3, y0, y1, y2, y3)
    # Hadamard: |det M| <= (3 E)³, E >= |any entry| on [0, 1] (at most 4 coefficients).
    bound = (12.0 * max(map(abs, values))) ** 3
    local = _power_map(9).dot(resultant(*values))
    guesses = _isolate(local, 10, bound)
    if guesses is None:
        return None
    ends = _ends()
    starts = []
    for k, u in guesses:
        lo, hi = ends[k], ends[k + 1]
        t = lo + u * (hi - lo)
        kernel = _kernel3(matrix(a1, a2, a3, b1, b2, b3, ((x3 * t + x2) * t + x1) * t + x0,
                                 ((y3 * t + y2) * t + y1) * t + y0))
        s = None if kernel is None else _kernel_parameter(kernel)
        if s is not None and not -1.0 < s < 2.0:  # only an exact t may rule a root out
            t = lo + _refine(local[k * 10:k * 10 + 10].tolist(), u) * (hi - lo)
            kernel = _kernel3(matrix(a1, a2, a3, b1, b2, b3,
                                     ((x3 * t + x2) * t + x1) * t + x0,
                                     ((y3 * t + y2) * t + y1) * t + y0))
            s = None if kernel is None else _kernel_parameter(kernel)
        if s is None:
            return None
        starts.append((s, t, lo, hi))
    return starts
