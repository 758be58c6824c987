"""Self-affine fractals (section 7.6.1): iterated function systems and the Barnsley fern.

An iterated function system (IFS) is a finite set of contracting affine maps
w_k(p) = A_k p + t_k. Its attractor is the one compact set F with F = w_1(F) u ... u w_m(F):
a union of affine (not merely similar) copies of itself, each squeezed by a different amount
in different directions, which is the chapter's *self-affine* type.
"""

from typing import NamedTuple

import numpy as np

from course._validation import as_float_array, as_int, check_finite
from course.fractals._checks import as_generator, check_budget, human_bytes

#: Most parallel chains run by :func:`ifs`. Each chain is iterated ``n_points / _CHAINS``
#: times (at least 16), so the Python loop runs a few hundred times even for 10**6 points.
_CHAINS = 8192
#: Steps each chain makes before its points are recorded: the distance to the attractor's
#: invariant measure shrinks like (mean contraction)**_BURN_IN.
_BURN_IN = 64
#: Tolerance on sum(probabilities) == 1.
_PROBABILITY_SUM_TOLERANCE = 1e-9


class IteratedFunctionSystem(NamedTuple):
    """An IFS: ``maps[k]`` is the 2 x 3 matrix [A_k | t_k] of w_k(p) = A_k p + t_k, chosen with
    probability ``probabilities[k]``. Unpack it into :func:`ifs`: ``ifs(*BARNSLEY_FERN, ...)``."""

    maps: np.ndarray
    probabilities: np.ndarray


def _read_only(values):
    array = np.array(values, dtype=float)
    array.setflags(write=False)
    return array


#: Barnsley's fern (M. Barnsley, *Fractals Everywhere*, 1988): the stem, the ever smaller
#: copy of the whole frond (w_2, chosen 85 % of the time), and the two lowest leaflets.
BARNSLEY_FERN = IteratedFunctionSystem(
    maps=_read_only([
        [[0.00, 0.00, 0.00], [0.00, 0.16, 0.00]],
        [[0.85, 0.04, 0.00], [-0.04, 0.85, 1.60]],
        [[0.20, -0.26, 0.00], [0.23, 0.22, 1.60]],
        [[-0.15, 0.28, 0.00], [0.26, 0.24, 0.44]],
    ]),
    probabilities=_read_only([0.01, 0.85, 0.07, 0.07]),
)


def check_ifs(maps, probabilities):
    """Validate an IFS; return ``(maps, probabilities)`` as float arrays.

    Every map must be a contraction (the largest singular value of A_k below 1), otherwise
    the attractor need not exist; the probabilities must be non-negative and sum to 1.
    """
    maps = as_float_array(maps, "maps")
    if maps.ndim != 3 or maps.shape[1:] != (2, 3) or maps.shape[0] < 1:
        raise ValueError(
            "maps must have shape (m, 2, 3), one 2 x 3 matrix [A | t] per affine map "
            f"w(p) = A p + t; got shape {maps.shape}"
        )
    check_finite(maps, "maps")
    norms = np.linalg.norm(maps[:, :, :2], ord=2, axis=(1, 2))
    if np.any(norms >= 1.0):
        k = int(np.argmax(norms >= 1.0))
        raise ValueError(
            f"maps[{k}] is not a contraction: its linear part stretches by {norms[k]:.4g} >= 1, "
            "and an IFS needs every map to shrink distances for its attractor to exist"
        )
    if probabilities is None:
        probabilities = np.full(maps.shape[0], 1.0 / maps.shape[0])
    probabilities = as_float_array(probabilities, "probabilities")
    if probabilities.shape != (maps.shape[0],):
        raise ValueError(
            f"probabilities must hold one number per map ({maps.shape[0]}), got shape "
            f"{probabilities.shape}"
        )
    check_finite(probabilities, "probabilities")
    if np.any(probabilities < 0):
        raise ValueError("probabilities must be non-negative")
    total = float(probabilities.sum())
    if abs(total - 1.0) > _PROBABILITY_SUM_TOLERANCE:
        raise ValueError(f"probabilities must sum to 1, got a sum of {total:.12g}")
    return np.ascontiguousarray(maps), probabilities / total


def ifs(maps, probabilities, n_points, seed=None, max_bytes=None):
    """Points on the attractor of an iterated function system (a self-affine fractal, 7.6.1).

    Parameters
    ----------
    maps : array_like, shape (m, 2, 3)
        ``maps[k] = [[a, b, e], [c, d, f]]`` is the affine map (x, y) -> (a x + b y + e,
        c x + d y + f). Each must be a contraction.
    probabilities : array_like, shape (m,), or None
        How often each map is chosen; they must sum to 1. None chooses uniformly.
    n_points : int
        How many points to return (>= 1).
    seed : None, int or numpy.random.Generator
        Seed of ``numpy.random.default_rng``: the same seed gives the same points.
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (n_points, 2)
        Points as rows, distributed like the IFS's invariant measure.

    Raises
    ------
    ValueError
        For a map that is not a contraction, probabilities that are negative or do not sum to
        1, a wrong shape, NaN, ``n_points < 1``, or a request above the memory budget.

    Notes
    -----
    Section 7.6.1, *self-affine*: the attractor F satisfies F = w_1(F) u ... u w_m(F) with
    affine maps that scale differently along different directions.

    This is the random-iteration ("chaos game") algorithm, vectorised over many independent
    chains instead of looping over points. ``_CHAINS`` chains start at the fixed point of the
    most likely map (a point of F, so every later point is on F too). All the map choices are
    drawn at once, as an array of shape (steps, chains); then each step applies, to every
    chain at the same time, the map it drew, by gathering that map's six coefficients. After
    ``_BURN_IN`` unrecorded steps (which forget the common starting point) every step records
    one point per chain. The Python loop runs n_points / _CHAINS + _BURN_IN times.

    Examples
    --------
    >>> half = [[[0.5, 0, 0], [0, 0.5, 0]], [[0.5, 0, 0.5], [0, 0.5, 0]]]  # two halves of [0, 1]
    >>> p = ifs(half, [0.5, 0.5], 1000, seed=1)
    >>> bool((p[:, 0] >= 0).all() and (p[:, 0] <= 1).all() and (p[:, 1] == 0).all())
    True
    """
    maps, probabilities = check_ifs(maps, probabilities)
    n_points = as_int(n_points, "n_points", minimum=1)
    chains = min(_CHAINS, max(1, n_points // 16))  # small requests: fewer, longer chains
    steps = -(-n_points // chains)
    n_bytes = (steps + _BURN_IN) * chains * 9 + n_points * 16 + chains * 16 * 8
    check_budget(f"ifs(n_points={n_points})",
                 f"{n_points:,} points ({human_bytes(n_points * 16)})", n_bytes, max_bytes)
    rng = as_generator(seed)
    cumulative = np.cumsum(probabilities)
    cumulative[-1] = np.inf  # a uniform draw of exactly the rounded total still picks a map
    choices = np.searchsorted(cumulative, rng.random((_BURN_IN + steps, chains)), side="right")
    choices = choices.astype(np.intp)
    a, b, e = (np.ascontiguousarray(maps[:, 0, j]) for j in range(3))
    c, d, f = (np.ascontiguousarray(maps[:, 1, j]) for j in range(3))
    start = _fixed_point(maps[int(np.argmax(probabilities))])
    x = np.full(chains, start[0])
    y = np.full(chains, start[1])
    out = np.empty((steps, 2, chains))
    for step in range(_BURN_IN + steps):
        k = choices[step]
        x, y = a[k] * x + b[k] * y + e[k], c[k] * x + d[k] * y + f[k]
        if step >= _BURN_IN:
            out[step - _BURN_IN, 0] = x
            out[step - _BURN_IN, 1] = y
    return out.transpose(0, 2, 1).reshape(-1, 2)[:n_points].copy()


def _fixed_point(matrix):
    """The fixed point p = A p + t of one contracting map (I - A is invertible)."""
    return np.linalg.solve(np.eye(2) - matrix[:, :2], matrix[:, 2])


def barnsley_fern(n_points, seed=None, max_bytes=None):
    """Points of Barnsley's fern, the classic self-affine IFS attractor (section 7.6.1).

    Parameters
    ----------
    n_points : int
        How many points (>= 1).
    seed : None, int or numpy.random.Generator
        Seed of ``numpy.random.default_rng``.
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (n_points, 2)
        Points as rows, inside [-2.2, 2.7] x [0, 10].

    Notes
    -----
    ``ifs(*BARNSLEY_FERN, n_points, seed)``: four affine maps, of which one (chosen 85 % of
    the time) turns the whole frond into the slightly smaller, slightly rotated rest of it,
    and two make the lowest pair of leaflets. Each leaflet is an affine, not a similar, copy
    of the whole: the chapter's self-affine fractal, and an example of a natural form that a
    procedure draws and an equation would not.

    Examples
    --------
    >>> p = barnsley_fern(10_000, seed=0)
    >>> bool(p[:, 1].min() >= 0 and p[:, 1].max() <= 10)
    True
    """
    return ifs(*BARNSLEY_FERN, n_points, seed=seed, max_bytes=max_bytes)
