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


@functools.lru_cache(maxsize=None)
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
        Derived in SymPy: T[..., k, l] holds the coefficients of s^i t^j in
        (B_k(s) B_l(t) - B_k(t) B_l(s)) / (s - t); it is antisymmetric in (k, l).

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
        for l in range(k + 1, n + 1):
            quotient = sympy.cancel((basis[k] * basis[l].subs(s, t)
                                     - basis[k].subs(s, t) * basis[l]) / (s - t))
            for (i, j), c in sympy.Poly(quotient, s, t).terms():
                tensor[i, j, k, l] = float(c)
                tensor[i, j, l, k] = -float(c)
    tensor.setflags(write=False)
    return tensor


@functools.lru_cache(maxsize=None)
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
    ends = np.linspace(0.0, 1.0, N_INTERVALS + 1)
    ends[1:-1] += 0.0123 * np.sin(np.arange(1, N_INTERVALS))  # not at round numbers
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
    count = n * m + 1
    local = local_maps @ values
    magnitudes = np.abs(local)
    biggest = float(magnitudes.max())
    bound = (n * float(np.abs(mixed).max())) ** n  # Hadamard: |det M| <= bound
    if not biggest > 1e-10 * bound:
        return None  # f vanishes: overlapping pieces, or A is degenerate (straight)
    near = 1e-6 * biggest
    negative = np.signbit(local)
    changes = np.flatnonzero(negative[1:] != negative[:-1]).tolist()
    changes = [i for i in changes if (i + 1) % count]  # not across two intervals
    if float(magnitudes.min()) > near:  # the usual case: nothing near zero but crossings
        rows = [i // count for i in changes]
        if len(set(rows)) < len(rows):
            return None  # two roots in one interval: perhaps a tangential touch
        local = local.tolist()
        guesses = [(k, (i - k * count + local[i] / (local[i] - local[i + 1])) / (count - 1))
                   for i, k in zip(changes, rows)]
    else:
        guesses = _careful_guesses(local.tolist(), magnitudes.tolist(), changes, count,
                                   near)
        if guesses is None:
            return None
    columns = list(zip(*mixed.tolist()))
    starts = []
    for k, u in guesses:
        lo, hi = ends[k], ends[k + 1]
        t = lo + u * (hi - lo)
        s = _inverse(columns, t, n, m, moved_a, hb, form)
        if s is None:
            return None
        starts.append((s, t, lo, hi))
    return starts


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
        a0, a1, a2, d0, d1, d2, e0, e1, e2 = entries
        best, kernel = 0.0, None
        for (x, y, z), (p, q, r) in (((a0, a1, a2), (d0, d1, d2)), ((a0, a1, a2), (e0, e1, e2)),
                                     ((d0, d1, d2), (e0, e1, e2))):
            cross = (y * r - z * q, z * p - x * r, x * q - y * p)
            norm = (cross[0] ** 2 + cross[1] ** 2 + cross[2] ** 2) / (
                (x * x + y * y + z * z) * (p * p + q * q + r * r) or 1.0)
            if norm > best:
                best, kernel = norm, cross
        if not best > 1e-12:  # sin² of the angle between the rows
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
    i = 0 if abs(kernel[0]) >= abs(kernel[1]) else \
        max(range(len(kernel) - 1), key=lambda k: abs(kernel[k]))
    if kernel[i] == 0.0:
        return None
    return kernel[i + 1] / kernel[i]
