"""The tuned projection P = A / W of a NURBS curve: the kernel behind ``NURBSCurve``.

:mod:`course.nurbs` evaluates the homogeneous B-spline H = (A, W) span by span (Horner on
each span, :class:`course._piecewise.PiecewisePolynomial`) and divides. This module does
the same with the division fused into the pass: W first, then each coordinate by
Horner's rule, multiplied by 1 / W while it is still in cache, over chunks of
:data:`course._piecewise.CHUNK` parameters. Sorted parameters (``np.linspace``, the usual
case) take a path without gathers: each span's coefficients are repeated for the run of
parameters in it. ``tests/test_kernels.py`` holds it to the plain quotient.
"""

import numpy as np

from course._piecewise import CHUNK


def projected_points(pieces, dim, lam):
    """P(λ) = A(λ) / W(λ) at the checked 1-D parameters ``lam``; shape ``(m, dim)``.

    Parameters
    ----------
    pieces : course._piecewise.PiecewisePolynomial
        The homogeneous spline (A, W): ``dim + 1`` coordinates, W last (its ``rows``,
        shape (dim + 1, k + 1, n_spans), one contiguous row per coordinate and power).
    dim : int
    lam : numpy.ndarray, shape (m,)
    """
    rows = pieces.rows
    if lam.shape[0] > 1 and bool(np.all(lam[1:] >= lam[:-1])):
        return _sorted_points(pieces.breaks, rows, dim, lam)
    top = rows.shape[1] - 1
    result = np.empty((dim, lam.shape[0]))
    for start in range(0, lam.shape[0], CHUNK):
        xs = lam[start:start + CHUNK]
        span = pieces.locate(xs)
        s = xs - np.take(pieces.breaks, span, mode="wrap")
        scratch = np.empty_like(s)
        weight = np.empty_like(s)
        for k, acc in [(dim, weight)] + [(k, result[k, start:start + CHUNK])
                                          for k in range(dim)]:
            row = rows[k]
            np.take(row[top], span, out=acc, mode="wrap")
            for p in range(top - 1, -1, -1):
                acc *= s
                np.take(row[p], span, out=scratch, mode="wrap")
                acc += scratch
            if k == dim:
                np.divide(1.0, weight, out=weight)
            else:
                acc *= weight
    return result.T


def _sorted_points(breaks, rows, dim, lam):
    top = rows.shape[1] - 1
    count, n_spans = lam.shape[0], breaks.shape[0] - 1
    # starts[j]: the first parameter of span j (half-open spans, the last one closed).
    starts = np.empty(n_spans + 1, dtype=np.intp)
    starts[0], starts[-1] = 0, count
    starts[1:-1] = np.searchsorted(lam, breaks[1:-1], side="left")
    result = np.empty((dim, count))
    for a in range(0, count, CHUNK):
        b = min(a + CHUNK, count)
        first = int(np.searchsorted(starts, a, side="right")) - 1
        last = int(np.searchsorted(starts, b - 1, side="right")) - 1
        runs = (np.minimum(starts[first + 1:last + 2], b)
                - np.maximum(starts[first:last + 1], a))
        s = lam[a:b] - np.repeat(breaks[first:last + 1], runs)
        for k in [dim] + list(range(dim)):  # W first, then each coordinate over W
            row = rows[k][:, first:last + 1]
            acc = np.repeat(row[top], runs)
            for p in range(top - 1, -1, -1):
                acc *= s
                acc += np.repeat(row[p], runs)
            if k == dim:
                weight = np.divide(1.0, acc, out=acc)
            else:
                np.multiply(acc, weight, out=result[k, a:b])
    return result.T
