"""Fast evaluation of a piecewise polynomial curve, shared by the spline modules.

The natural spline (eq. 7.1), the Hermite spline (eq. 7.10) and the B-spline (eq. 7.16)
all end up, span by span, as a polynomial in the *local* variable ``s = λ - λ_j``::

    P(λ) = c_{j,0} + c_{j,1} s + ... + c_{j,k} s^k      for λ_j <= λ < λ_{j+1}

Each module derives the coefficients c_{j,p} from its own SymPy derivation; this module
only evaluates them, quickly:

* the span of every parameter is found by :class:`SpanLocator` (one truncation for the
  breaks 0, 1, ..., n; otherwise a table of equal-width buckets and a compare-and-step
  pass, which gives exactly what a binary search would, several times faster);
* the coefficients are kept as one contiguous row per (coordinate, power) and gathered
  with ``np.take(..., mode="wrap", out=...)`` (every index is in range already, so the
  bounds check is skipped and nothing is allocated);
* Horner's rule does the rest, over chunks of parameters small enough that the
  temporaries stay in the CPU cache;
* a call on at most :data:`SMALL` parameters takes a shorter path instead (a binary
  search, one gather of every parameter's coefficients and one batched product), since
  there the number of NumPy calls, not the arithmetic, sets the cost.

Conventions: spans are half-open ``[λ_j, λ_{j+1})`` and the last one is closed, so that
the end of the domain belongs to the last span.
"""

import bisect

import numpy as np

#: Parameters per chunk: about 64k doubles (512 KiB) keeps every temporary in L2 cache.
CHUNK = 1 << 16

#: Up to this many parameters a call takes the small-call path: a handful of NumPy calls
#: whatever the degree (each costs about a microsecond, however few values it handles).
SMALL = 256


class SpanLocator:
    """Find the span ``j`` with ``breaks[j] <= x < breaks[j+1]`` (the last span closed).

    For breaks exactly 0, 1, ..., n the span is ``floor(x)``. Otherwise the domain is cut
    into equal buckets; a parameter in bucket g lies in a span at or after ``first[g]``
    (computed with the very same floating-point formula, which is monotone, so no
    round-off can put it past the right span) and at most ``most`` spans further on, the
    largest number of breaks in one bucket; that many compare-and-step passes end the
    search. Breaks so uneven that one bucket holds more than ``MOST`` of them use
    ``np.searchsorted``.

    Parameters
    ----------
    breaks : numpy.ndarray, shape (n_spans + 1,)
        Strictly increasing span ends.
    """

    MOST = 6

    def __init__(self, breaks):
        self.breaks = breaks
        self.n_spans = breaks.shape[0] - 1
        self.unit = bool(np.array_equal(breaks, np.arange(self.n_spans + 1, dtype=np.float64)))
        if self.unit:
            return
        self.origin = breaks[0]
        self.buckets = 4 * self.n_spans
        self.scale = self.buckets / (breaks[-1] - breaks[0])
        counts = np.bincount(self._bucket(breaks[:-1]), minlength=self.buckets + 1)
        self.most = int(counts.max())
        self.first = np.zeros(self.buckets + 1, dtype=np.intp)
        np.cumsum(counts[:-1], out=self.first[1:])
        self.first -= 1
        np.maximum(self.first, 0, out=self.first)
        # ends[j] is where span j ends; +inf after the last, so a step never runs off.
        self.ends = np.concatenate([breaks[1:], [np.inf]])

    def _bucket(self, x):
        bucket = ((x - self.origin) * self.scale).astype(np.intp)
        np.clip(bucket, 0, self.buckets, out=bucket)
        return bucket

    def __call__(self, x):
        """Return the span index of every parameter of the 1-D float array ``x``."""
        if self.unit:
            span = x.astype(np.intp)  # truncation is the floor for x >= 0
        elif self.most <= self.MOST:
            span = np.take(self.first, self._bucket(x), mode="wrap")
            for _ in range(self.most):
                span += x >= np.take(self.ends, span, mode="wrap")
        else:
            span = np.searchsorted(self.breaks, x, side="right")
            span -= 1
        np.clip(span, 0, self.n_spans - 1, out=span)  # the last span is closed
        return span


class PiecewisePolynomial:
    """A curve given span by span by power coefficients in the local variable.

    Parameters
    ----------
    breaks : numpy.ndarray, shape (n_spans + 1,)
        Strictly increasing span ends.
    coefficients : numpy.ndarray, shape (n_spans, k + 1, dim)
        ``coefficients[j, p]`` multiplies ``(λ - breaks[j])**p`` on span j.
    """

    def __init__(self, breaks, coefficients, locate=None):
        breaks = np.ascontiguousarray(breaks, dtype=np.float64)
        coefficients = np.asarray(coefficients, dtype=np.float64)
        n_spans, n_coef, dim = coefficients.shape
        if breaks.shape != (n_spans + 1,) or n_spans < 1:
            raise ValueError("breaks must have one more entry than there are spans")
        self.breaks = breaks
        self.coefficients = coefficients
        self.dim, self.n_coef, self.n_spans = dim, n_coef, n_spans
        #: The coefficients as one contiguous row per (coordinate, power): rows[k, p, j]
        #: (for the Horner passes here and in :mod:`course._nurbs_kernel`).
        self.rows = np.ascontiguousarray(coefficients.transpose(2, 1, 0))
        self.locate = locate if locate is not None else SpanLocator(breaks)
        # For the small-call path: the interior breaks (searchsorted on them is the span
        # index itself, the last span closed).
        self._inner = breaks[1:-1]
        self._lists = None  # (interior breaks, breaks) as lists, made by the first at()

    def __call__(self, x):
        """Evaluate at the float array ``x`` (flattened); return shape ``(x.size, dim)``."""
        return self.evaluate(np.asarray(x, dtype=np.float64).reshape(-1))

    def evaluate(self, x):
        """Evaluate at the 1-D float64 array ``x``; return shape ``(len(x), dim)``.

        Up to :data:`SMALL` parameters take :meth:`_small`; longer arrays the chunked
        Horner passes of :meth:`_many`. Both give the same values to rounding.
        """
        return self._small(x) if x.shape[0] <= SMALL else self._many(x)

    def _many(self, x):
        """The values at a long 1-D float64 array: spans located, Horner per coordinate."""
        result = np.empty((self.dim, x.shape[0]))
        top = self.n_coef - 1
        for start in range(0, x.shape[0], CHUNK):
            xs = x[start:start + CHUNK]
            span = self.locate(xs)
            s = xs - np.take(self.breaks, span, mode="wrap")
            scratch = np.empty_like(s)
            for k in range(self.dim):
                rows = self.rows[k]
                acc = result[k, start:start + CHUNK]
                np.take(rows[top], span, out=acc, mode="wrap")
                for p in range(top - 1, -1, -1):
                    acc *= s
                    np.take(rows[p], span, out=scratch, mode="wrap")
                    acc += scratch
        return result.T

    def _small(self, x):
        """The same values for few parameters, in a few NumPy calls.

        One binary search for the spans, one gather of the ``(m, k+1, dim)`` coefficients,
        the powers s^0 ... s^k of the local variable and one batched product, instead of
        the per-coordinate, per-power passes that pay off on long arrays.
        """
        span = self._inner.searchsorted(x, side="right")
        s = x - self.breaks.take(span)
        # powers[i, 0] = (1, s_i, s_i^2, ...): a product per power is cheaper than ** here.
        powers = np.empty((x.shape[0], 1, self.n_coef))
        powers[:, 0, 0] = 1.0
        if self.n_coef > 1:
            powers[:, 0, 1] = s
        for p in range(2, self.n_coef):
            np.multiply(powers[:, 0, p - 1], s, out=powers[:, 0, p])
        return np.matmul(powers, self.coefficients.take(span, axis=0))[:, 0]

    def at(self, x):
        """The value at one float ``x``, shape ``(dim,)``: a bisection and one dot product."""
        if self._lists is None:
            self._lists = self._inner.tolist(), self.breaks.tolist()
        inner, breaks = self._lists
        span = bisect.bisect_right(inner, x)
        s = x - breaks[span]
        powers = [1.0]
        for _ in range(self.n_coef - 1):
            powers.append(powers[-1] * s)
        return np.dot(powers, self.coefficients[span])

    def derivative(self):
        """Return the derivative as a new PiecewisePolynomial (one degree lower)."""
        if self.n_coef == 1:
            return PiecewisePolynomial(self.breaks, np.zeros_like(self.coefficients), self.locate)
        powers = np.arange(1, self.n_coef, dtype=np.float64)[None, :, None]
        return PiecewisePolynomial(self.breaks, self.coefficients[:, 1:, :] * powers, self.locate)
