"""Fast evaluation of a piecewise polynomial curve, shared by the spline modules.

The natural spline (eq. 7.1), the Hermite spline (eq. 7.10) and the B-spline (eq. 7.16)
all end up, span by span, as a polynomial in the *local* variable ``s = λ - λ_j``::

    P(λ) = c_{j,0} + c_{j,1} s + ... + c_{j,k} s^k      for λ_j <= λ < λ_{j+1}

Each module derives the coefficients c_{j,p} from its own SymPy derivation; this module
only evaluates them, quickly: the span of every parameter is found with ``searchsorted``
(or one division when the breaks are equally spaced), the coefficients are gathered with
1-D ``np.take`` from a dimension-major layout, Horner's rule does the rest, and the
parameters are processed in chunks so that the temporaries stay in the CPU cache.

Conventions: spans are half-open ``[λ_j, λ_{j+1})`` and the last one is closed, so that
the end of the domain belongs to the last span.
"""

import numpy as np

#: Parameters per chunk: about 64k doubles (512 KiB) keeps every temporary in L2 cache.
CHUNK = 1 << 16


class PiecewisePolynomial:
    """A curve given span by span by power coefficients in the local variable.

    Parameters
    ----------
    breaks : numpy.ndarray, shape (n_spans + 1,)
        Strictly increasing span ends.
    coefficients : numpy.ndarray, shape (n_spans, k + 1, dim)
        ``coefficients[j, p]`` multiplies ``(λ - breaks[j])**p`` on span j.
    """

    def __init__(self, breaks, coefficients):
        breaks = np.ascontiguousarray(breaks, dtype=np.float64)
        coefficients = np.asarray(coefficients, dtype=np.float64)
        n_spans, n_coef, dim = coefficients.shape
        if breaks.shape != (n_spans + 1,) or n_spans < 1:
            raise ValueError("breaks must have one more entry than there are spans")
        self.breaks = breaks
        self.coefficients = coefficients
        self.dim = dim
        self.n_coef = n_coef
        self.n_spans = n_spans
        # Dimension-major and flat, so np.take gathers one contiguous row per dimension.
        self._flat = [np.ascontiguousarray(coefficients[:, :, k]).reshape(-1) for k in range(dim)]
        steps = np.diff(breaks)
        # Equally spaced breaks (uniform knots, the chapter's unit segments) let one
        # division replace the binary search; spans() then corrects the round-off.
        self._uniform = bool(np.allclose(steps, steps[0], rtol=1e-9, atol=0.0))
        self._step = float(steps[0])
        # Breaks exactly 0, 1, ..., n (the chapter's unit segments): floor(λ) is exact.
        self._unit = bool(np.array_equal(breaks, np.arange(n_spans + 1, dtype=np.float64)))

    def spans(self, x):
        """Return the span index of every parameter in ``x`` (1-D float array)."""
        if self._unit:
            index = x.astype(np.intp)
        elif self._uniform:
            index = ((x - self.breaks[0]) * (1.0 / self._step)).astype(np.intp)
            np.clip(index, 0, self.n_spans - 1, out=index)
            # Division round-off can land one span off next to a break: step back or on.
            index -= x < self.breaks[index]
            index += x >= self.breaks[index + 1]
        else:
            index = np.searchsorted(self.breaks, x, side="right") - 1
        # The last span is closed: its right end (and anything clipped there) belongs to it.
        np.clip(index, 0, self.n_spans - 1, out=index)
        return index

    def __call__(self, x, out=None):
        """Evaluate at the 1-D float array ``x``; return shape ``(len(x), dim)``."""
        x = np.asarray(x, dtype=np.float64).reshape(-1)
        m = x.shape[0]
        result = np.empty((self.dim, m)) if out is None else out
        top = self.n_coef - 1
        for start in range(0, m, CHUNK):
            xs = x[start:start + CHUNK]
            index = self.spans(xs)
            s = xs - self.breaks[index]
            base = index * self.n_coef
            gather = [base + p for p in range(self.n_coef)]
            for k in range(self.dim):
                flat = self._flat[k]
                acc = np.take(flat, gather[top])
                for p in range(top - 1, -1, -1):
                    acc *= s
                    acc += np.take(flat, gather[p])
                result[k, start:start + CHUNK] = acc
        return result.T

    def derivative(self):
        """Return the derivative as a new PiecewisePolynomial (one degree lower)."""
        if self.n_coef == 1:
            return PiecewisePolynomial(self.breaks, np.zeros_like(self.coefficients))
        powers = np.arange(1, self.n_coef, dtype=np.float64)[None, :, None]
        return PiecewisePolynomial(self.breaks, self.coefficients[:, 1:, :] * powers)
