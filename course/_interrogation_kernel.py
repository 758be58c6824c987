"""The tuned path of :mod:`course.interrogation`: real roots on [0, 1] of many polynomials.

:func:`course.interrogation.extrema` asks for the roots of one derivative numerator per
coordinate and piece; a 100-span B-spline has 200 of them. Solving them one by one costs
a NumPy call sequence each; here they are solved together: the products of the quotient
rule as array operations over all pieces, and the roots as the eigenvalues of a stack of
companion matrices, one ``numpy.linalg.eigvals`` call per distinct degree. The readable
version is ``course.interrogation._unit_roots``; tests compare the two.
"""

import numpy as np

#: As in course.interrogation: round-off coefficients, real roots, the accepted residual.
NEGLIGIBLE = 1e-12
IMAGINARY = 1e-6
RESIDUAL = 1e-9


def multiply(a, b):
    """Row-wise products of power polynomials: a (R, p), b (R, q) -> (R, p + q - 1)."""
    out = np.zeros((a.shape[0], a.shape[1] + b.shape[1] - 1))
    for j in range(b.shape[1]):
        out[:, j:j + a.shape[1]] += a * b[:, j:j + 1]
    return out


def differentiate(c):
    """Row-wise derivatives of power polynomials (R, p) -> (R, max(p - 1, 1))."""
    if c.shape[1] == 1:
        return np.zeros_like(c)
    return c[:, 1:] * np.arange(1, c.shape[1])


def evaluate(c, u):
    """Horner's rule, row r of ``c`` at every u[r, :]."""
    out = np.zeros_like(u)
    for p in range(c.shape[1] - 1, -1, -1):
        out = out * u + c[:, p:p + 1]
    return out


def derivative_numerators(coef):
    """X_k' W - X_k W' for every piece and coordinate: coef (S, n+1, dim+1) -> (S*dim, 2n)."""
    pieces, length, width = coef.shape
    dim = width - 1
    x = np.moveaxis(coef[:, :, :dim], 2, 1).reshape(pieces * dim, length)
    w = np.repeat(coef[:, :, dim], dim, axis=0)
    return multiply(differentiate(x), w) - multiply(x, differentiate(w))


def unit_roots(c, scales):
    """The real roots in [0, 1] of each row of ``c`` (R, m): (row index, root) pairs.

    Rows whose coefficients are all below ``NEGLIGIBLE * scales[row]`` are skipped (a
    coordinate constant on its piece); each row is trimmed of its negligible leading
    coefficients.
    """
    sizes = np.abs(c).max(axis=1)
    rows_found, roots_found = [], []
    live = sizes > NEGLIGIBLE * scales
    significant = np.abs(c) > NEGLIGIBLE * np.maximum(sizes, 1e-300)[:, None]
    degree = np.where(significant.any(axis=1),
                      c.shape[1] - 1 - np.argmax(significant[:, ::-1], axis=1), 0)
    for d in np.unique(degree[live]):
        if d < 1:
            continue
        rows = np.nonzero(live & (degree == d))[0]
        block = c[rows, :d + 1]
        companion = np.zeros((len(rows), d, d))
        if d > 1:
            companion[:, np.arange(1, d), np.arange(d - 1)] = 1.0
        companion[:, :, -1] = -block[:, :d] / block[:, d:d + 1]
        roots = np.linalg.eigvals(companion)  # (R, d)
        real = np.abs(roots.imag) <= IMAGINARY * np.maximum(1.0, np.abs(roots))
        u = roots.real
        keep = real & (u > -1e-7) & (u < 1 + 1e-7)
        if not keep.any():
            continue
        derivative = differentiate(block)
        for _ in range(2):
            value, slope = evaluate(block, u), evaluate(derivative, u)
            step = np.where(slope != 0, value / np.where(slope != 0, slope, 1.0), 0.0)
            u = np.where(np.abs(step) < 1e-6, u - step, u)
        u = np.clip(u, 0.0, 1.0)
        residual = np.abs(evaluate(block, u))
        keep &= residual <= RESIDUAL * np.abs(block).sum(axis=1)[:, None]
        r, k = np.nonzero(keep)
        rows_found.append(rows[r])
        roots_found.append(u[r, k])
    if not rows_found:
        return np.empty(0, dtype=np.intp), np.empty(0)
    return np.concatenate(rows_found), np.concatenate(roots_found)
