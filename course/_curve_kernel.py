"""The tuned entry of ``Curve.__call__``: a shortcut for parameters that are plainly fine.

:class:`course.curve.Curve` writes its call as a student reads it: check ``nu``, check
and flatten the parameters (:func:`course._validation.as_parameters`), evaluate, shape the
result. Those checks cost a few microseconds, which is most of a call on one float in a
point-by-point loop, or on a hundred parameters. :func:`shortcut` wraps that readable
call with a path that skips them when two comparisons already show them to be
unnecessary:

* ``nu`` is a plain non-negative ``int`` and ``extrapolate`` is False;
* ``lam`` is a float (or int, or NumPy float64) inside the domain: the curve's
  one-parameter evaluation, ``_evaluate_one``, with no arrays;
* ``lam`` is a non-empty 1-D float64 array whose smallest and largest values lie inside
  the domain: the curve's evaluation of checked parameters, ``_evaluate``, on the array
  itself.

NaN fails every comparison, so it, and every other input, goes to the readable call with
its clear errors. ``tests/test_kernels.py`` holds the shortcut to the readable call.
"""

import functools

import numpy as np

#: Parameter types whose in-domain check is a plain comparison.
SCALARS = (float, int, np.float64)

# The reductions themselves, without the method wrappers (which cost as much again).
_smallest, _largest = np.minimum.reduce, np.maximum.reduce


def shortcut(checked_call):
    """Wrap ``Curve.__call__`` (``checked_call``) with the path for in-domain floats.

    The wrapper gives what ``checked_call`` gives for every input (the readable call stays
    reachable as ``__wrapped__``, for the tests).
    """

    @functools.wraps(checked_call)
    def __call__(self, lam, nu=0, extrapolate=False):
        if nu.__class__ is int and nu >= 0 and extrapolate is False:
            lo, hi = self._domain
            kind = lam.__class__
            if kind in SCALARS:
                if lo <= lam <= hi:
                    return self._evaluate_one(float(lam), nu)
            elif kind is np.ndarray and lam.ndim == 1 and lam.dtype == np.float64 \
                    and lam.size:
                if lo <= _smallest(lam) and _largest(lam) <= hi:
                    return self._evaluate(lam, nu)
        return checked_call(self, lam, nu, extrapolate)

    return __call__
