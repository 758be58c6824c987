"""Series approximation: the first iterations that all samples of a small window share.

In a deep zoom every parameter c of the window lies within a tiny distance r of its centre
c_0, and for the first few dozen iterations of z -> z**2 + c (section 7.6.1) their orbits
stay close to the orbit Z_n of c_0. Write c = c_0 + delta. Then z_n is a polynomial in
delta, and its Taylor coefficients a_{k,n} follow from z_{n+1} = z_n**2 + c:

.. math::

    z_n = Z_n + \\sum_{k \\ge 1} a_{k,n} \\delta^k, \\qquad
    a_{1,n+1} = 2 Z_n a_{1,n} + 1, \\qquad
    a_{k,n+1} = 2 Z_n a_{k,n} + \\sum_{i + j = k} a_{i,n} a_{j,n} \\quad (k \\ge 2),

from Z_0 = 0, a_{k,0} = 0 (a_1 = A, a_2 = B, a_3 = C are the coefficients of the usual
"series approximation"). One reference orbit and the coefficients, computed once per
tile, then give z_N for every sample by evaluating a polynomial of ``K`` terms (Horner's
rule: K complex multiplications and additions, against N steps of the map), and each sample
carries on from z_N.

How many iterations to skip (:func:`plan`)
    The coefficients are computed for ``MAX_TERMS`` terms, scaled as b_k = a_k r^k (so that
    |delta / r| <= 1 and nothing overflows). At step n the series of K terms is trusted when
    the terms it leaves out, sum_{k > K} |b_k|, are below the error that direct iteration in
    double precision makes anyway: a rounding error e made at step m reaches step n
    multiplied by the derivative of the map along the orbit, and these products add up to
    about :math:`2^{-53} |dz_n/dc| = 2^{-53} |a_{1,n}|`. N is the step that saves most
    (N minus the K it needs), among the steps before the first at which some term grows
    beyond that bound, at which |Z_n| + sum |b_k| (a bound for every |z_n| of the window)
    exceeds the escape radius, or at which a probe fails:
Probe points
    16 points on each tile's border (the error z_n - series is a polynomial in c, so its
    largest modulus over the tile lies on the border) are iterated directly, and their
    series value at step N must agree with the direct value within 64 times the bound
    above; a tile whose probes do not is iterated from z_0.

The window is cut into ``TILES`` x ``TILES`` tiles, each with its own reference orbit (a
smaller |delta| lets the series run longer), and the coefficients of all tiles are
updated together. The reference orbits are computed in fixed point, as Python integers with
200 fractional bits (an error of 2**-200 a step, against 2**-53 in double precision; one
division rounds each Z_n to the nearest double). The result is not bit for bit that of
iterating every sample from z_0: the deep zoom's orbits are chaotic, and two roundings of
the same orbit, both different from the exact one, can end at different counts. The tests
compare both with a 50-digit reference on random samples (``tests/test_fractals_oracle.py``).
"""

import numpy as np

#: Coefficients computed per step (the series uses the first K of them, K <= MAX_TERMS // 2,
#: so that the next MAX_TERMS // 2 estimate what the series leaves out).
MAX_TERMS = 24
#: The window is cut into TILES x TILES tiles, each with its own reference orbit at its
#: centre: a smaller |delta| lets the series run longer (at zoom 1e5 near the Seahorse
#: valley, 4 x 4 tiles skip about 84 steps net where one reference skips 37).
TILES = 4
#: Windows with a tile's half-diagonal above this are iterated from z_0 (the series would
#: skip few steps there).
MAX_RADIUS = 1e-2
#: Images with fewer samples than this are iterated from z_0.
MIN_SAMPLES = 4096
#: Skips shorter than this are not worth the reference orbit.
MIN_SKIP = 8
#: Probe points on each tile's border.
PROBES = 16
#: A probe may differ from the series by this many times the rounding bound.
PROBE_SLACK = 64.0
#: The unit of double-precision rounding.
UNIT = 2.0**-53
#: Fractional bits of the fixed-point reference orbits.
_BITS = 200
#: The products b_{i+1} b_{j+1} with i + j = s (0-based), s = 0 .. MAX_TERMS - 2, add to the
#: coefficient of delta**(s+2); each pair i < j stands for two (weight 2), i = j for one.
#: _LEFT[p], _RIGHT[p]: the pair p's i and j, grouped by s (group s starts at _STARTS[s]).
_PAIRS = [(i, s - i) for s in range(MAX_TERMS - 1) for i in range(s // 2 + 1)]
_LEFT, _RIGHT = (np.array(side) for side in zip(*_PAIRS))
_WEIGHT = np.where(_LEFT < _RIGHT, 2.0, 1.0)
_STARTS = np.cumsum([0] + [s // 2 + 1 for s in range(MAX_TERMS - 2)])


class Skip:
    """The series of one tile: ``steps`` iterations skipped; :meth:`start` gives z_steps.

    Attributes
    ----------
    steps : int
        N, the iterations the series replaces.
    centre : complex
        c_0, the tile's centre (its reference orbit is computed to 200 bits).
    radius : float
        r, a power of two at least the largest |c - c_0| of the tile.
    coefficients : numpy.ndarray, shape (K,)
        b_k = a_{k,N} r^k, k = 1..K.
    reference : complex
        Z_N, rounded from its 200-bit value.
    """

    def __init__(self, steps, centre, radius, coefficients, reference):
        self.steps, self.centre, self.radius = steps, centre, radius
        self.coefficients, self.reference = coefficients, reference

    def start(self, c):
        """z_N of the parameters ``c`` (complex array): the series, by Horner's rule."""
        u = (c - self.centre) / self.radius  # r a power of two: only c - c_0 may round
        b = self.coefficients
        p = np.full(c.shape, b[-1])
        for coefficient in b[-2::-1]:
            p *= u
            p += coefficient
        p *= u
        p += self.reference
        return p


class Tiles:
    """The window's tiles: pixel rows ``row_edges[i]:row_edges[i+1]`` and columns
    ``col_edges[j]:col_edges[j+1]`` start from ``skips[i][j]`` (a :class:`Skip`, or None:
    iterate from z_0)."""

    def __init__(self, row_edges, col_edges, skips):
        self.row_edges, self.col_edges, self.skips = row_edges, col_edges, skips


def plan(x, y, max_iter, radius, tiles=None):
    """The :class:`Tiles` of the Mandelbrot window with pixel coordinates ``x``, ``y``, or
    None where the window is too wide for the series.

    ``max_iter`` and the escape ``radius`` as in :func:`course.fractals.mandelbrot`: no
    sample may escape within the skipped steps, and at least two steps are left.
    """
    tiles = tiles or TILES
    if x.size * y.size < MIN_SAMPLES:
        return None
    row_edges = np.linspace(0, y.size, min(tiles, y.size) + 1).round().astype(int)
    col_edges = np.linspace(0, x.size, min(tiles, x.size) + 1).round().astype(int)
    x_lo, x_hi = x[col_edges[:-1]], x[col_edges[1:] - 1]
    y_lo, y_hi = y[row_edges[:-1]], y[row_edges[1:] - 1]
    shape = (y_lo.size, x_lo.size)
    xa, xb = np.broadcast_to(x_lo, shape).ravel(), np.broadcast_to(x_hi, shape).ravel()
    ya, yb = np.broadcast_to(y_lo[:, None], shape).ravel(), \
        np.broadcast_to(y_hi[:, None], shape).ravel()
    centre = (xa + xb) / 2 + 1j * (ya + yb) / 2
    reach = np.hypot(np.maximum(xb - centre.real, centre.real - xa),
                     np.maximum(yb - centre.imag, centre.imag - ya))
    if reach.max() > MAX_RADIUS or max_iter < MIN_SKIP + 2:
        return None
    r = 2.0 ** np.ceil(np.log2(np.maximum(reach, 1e-300)))
    steps, coefficients, references = _skips(centre, r, max_iter, radius)
    probes = _border(xa, xb, ya, yb)
    agree = _probes_agree(probes, centre, r, steps, coefficients, references)
    skips = [Skip(int(steps[t]), complex(centre[t]), float(r[t]), coefficients[t],
                  references[t]) if agree[t] else None for t in range(centre.size)]
    return Tiles(row_edges, col_edges, [skips[i * shape[1]:(i + 1) * shape[1]]
                                        for i in range(shape[0])])


def _skips(centre, r, max_iter, radius):
    """Per tile: the step N that saves most, its coefficients (K of them) and Z_N."""
    count = centre.size
    half = MAX_TERMS // 2
    b = np.zeros((count, MAX_TERMS), complex)
    one = 1 << _BITS
    cx = np.array([_fixed(c.real) for c in centre], dtype=object)  # Python integers
    cy = np.array([_fixed(c.imag) for c in centre], dtype=object)
    X, Y = np.zeros(count, dtype=object), np.zeros(count, dtype=object)
    alive = np.ones(count, bool)
    best = np.zeros(count, int)
    gain = np.zeros(count, int)
    terms_at = np.zeros(count, int)
    history = [None]  # b and Z after each step n (the arrays are new at every step)
    Z = np.zeros(count, complex)
    with np.errstate(over="ignore", invalid="ignore"):
        for n in range(1, max_iter - 1):
            products = b[:, _LEFT] * b[:, _RIGHT]
            products *= _WEIGHT
            pairs = np.add.reduceat(products, _STARTS, axis=1)
            b = 2.0 * Z[:, None] * b
            b[:, 1:] += pairs
            b[:, 0] += r
            # Z_n = Z_{n-1}**2 + c_0 in 200-bit fixed point, for the tiles still alive (the
            # others keep their last value, which must not grow); object arrays of Python
            # integers, each rounded once to the nearest double.
            X, Y = (np.where(alive, ((X * X) >> _BITS) - ((Y * Y) >> _BITS) + cx, X),
                    np.where(alive, ((X * Y) >> (_BITS - 1)) + cy, Y))
            Z = (X / one).astype(float) + 1j * (Y / one).astype(float)
            history.append((b, Z))
            size = np.abs(b)
            bound = UNIT * size[:, 0] / r  # 2**-53 |dz_n/dc|
            tails = np.cumsum(size[:, ::-1], axis=1)[:, ::-1]  # tails[:, k]: sum for j >= k
            alive &= np.isfinite(tails[:, 0]) & (tails[:, half] <= bound)
            alive &= np.abs(Z) + tails[:, 0] <= radius  # no sample of the tile escapes yet
            if not alive.any():
                break
            terms = np.maximum(1, np.argmax(tails <= bound[:, None], axis=1))
            better = alive & (n - terms > gain)
            best[better], gain[better], terms_at[better] = n, (n - terms)[better], terms[better]
    best[gain < MIN_SKIP] = 0
    coefficients = [history[best[t]][0][t, :terms_at[t]].copy() if best[t] else None
                    for t in range(count)]
    references = [complex(history[best[t]][1][t]) if best[t] else None for t in range(count)]
    return best, coefficients, references


def _fixed(value):
    """A double as an exact fixed-point integer with _BITS fractional bits."""
    numerator, denominator = float(value).as_integer_ratio()  # denominator a power of two
    return (numerator << _BITS) // denominator


def _border(xa, xb, ya, yb):
    """:data:`PROBES` points on each tile's border (rows: tiles): the corners and points
    along the sides."""
    t = np.linspace(0.0, 1.0, PROBES // 4, endpoint=False)
    xs, ys = xa[:, None] + (xb - xa)[:, None] * t, ya[:, None] + (yb - ya)[:, None] * t
    return np.concatenate([xs + 1j * ya[:, None], xb[:, None] + 1j * ys,
                           (xa + xb)[:, None] - xs + 1j * yb[:, None],
                           xa[:, None] + 1j * ((ya + yb)[:, None] - ys)], axis=1)


def _probes_agree(probes, centre, r, steps, coefficients, references):
    """Per tile: do its probes, iterated directly, end within the slack of its series at
    step N? (False for tiles without a skip.)"""
    agree = np.zeros(centre.size, bool)
    z = probes.copy()
    with np.errstate(over="ignore", invalid="ignore"):
        for n in range(1, int(steps.max()) + 1):  # z_1 = c
            for t in np.flatnonzero(steps == n):
                skip = Skip(n, complex(centre[t]), float(r[t]), coefficients[t],
                            references[t])
                bound = UNIT * abs(coefficients[t][0]) / r[t]
                agree[t] = np.all(np.abs(skip.start(probes[t]) - z[t]) <= PROBE_SLACK * bound)
            z = z * z + probes
    return agree
