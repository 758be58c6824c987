"""Benchmarks of the B-spline curve (section 7.5) against SciPy's ``BSpline.__call__``.

Targets: an order-4 (cubic) curve with open-uniform knots in 3-D, at 10 / 100 / 1000 /
10000 control points and 1e6 parameters (``np.linspace`` over the domain), takes at most
0.7 times as long as ``BSpline(t=knots, c=points, k=3)`` on the same inputs, at every
size. A small call (100 parameters, or one float) takes at most twice as long as SciPy's
on the same inputs, since lessons and explorers make many of them. The first build of the
evaluator for an order (SymPy derivation of eq. 7.17 on a generic span + lambdify) takes
under 0.5 s; a cached rebuild under 1 ms.

The "first build" case clears, before every run, the two ``functools.lru_cache`` caches of
``course.bspline`` that hold the derivation (``span_basis_coefficients`` and
``span_basis_evaluator``) and SymPy's own expression cache
(``sympy.core.cache.clear_cache``), then builds a 10-point order-6 curve. The SymPy
import itself is not part of it (it happens once per process, in the warm-up run).
"""

import numpy as np

from benchmarks.harness import Case, power_of_ten

#: Calls per timed run in the small-call cases, and timed runs (more than the default:
#: runs of a millisecond are easily disturbed on a shared machine).
LOOP, REPEATS = 100, 25


def _cold_build(points, order):
    """Build a curve after clearing every cache that holds the order's derivation."""
    from sympy.core.cache import clear_cache

    from course import bspline

    def run():
        bspline.span_basis_coefficients.cache_clear()
        bspline.span_basis_evaluator.cache_clear()
        clear_cache()
        return bspline.BSplineCurve(points, order)

    return run


def repeated(function, calls=LOOP):
    """Run ``function`` ``calls`` times per timed run, so that microseconds are measurable."""

    def run():
        for _ in range(calls):
            function()

    return run


def small_call_cases(rng):
    """Small calls (100 parameters, and one float at a time): at most 2x SciPy's time.

    The same size in quick and full runs: small calls are what these cases measure.
    """
    from scipy.interpolate import BSpline

    from course.bspline import BSplineCurve

    points = rng.standard_normal((10, 3))
    ours = BSplineCurve(points, order=4, knots="open-uniform")
    reference = BSpline(ours.knots, points, 3)
    lam = np.linspace(*ours.domain, 100)
    return [
        Case(
            name=f"B-spline order 4, open-uniform, 3D, 10 ctrl, {what} (small call)",
            course=repeated(lambda x=x: ours(x)),
            reference=repeated(lambda x=x: reference(x)),
            reference_name="scipy BSpline.__call__",
            target=2.0,
            repeats=REPEATS,
            note=f"{LOOP} calls per run",
        )
        for what, x in (("100 params", lam), ("1 float param", float(lam[37])))
    ]


def cases(quick):
    """Return the B-spline cases; ``quick`` shrinks them to CI size."""
    from scipy.interpolate import BSpline

    from course.bspline import BSplineCurve

    sizes, n_params = ((10, 1000), 10**4) if quick else ((10, 100, 1000, 10000), 10**6)
    rng = np.random.default_rng(7)
    result = []
    for n_points in sizes:
        points = rng.standard_normal((n_points, 3))
        ours = BSplineCurve(points, order=4, knots="open-uniform")
        reference = BSpline(ours.knots, points, 3)
        lam = np.linspace(*ours.domain, n_params)
        result.append(
            Case(
                name=f"B-spline order 4, open-uniform, 3D, {n_points} ctrl, "
                f"{power_of_ten(n_params)} params",
                course=lambda ours=ours, lam=lam: ours(lam),
                reference=lambda reference=reference, lam=lam: reference(lam),
                reference_name="scipy BSpline.__call__",
                target=0.7,
            )
        )
    result += small_call_cases(rng)
    small = rng.standard_normal((10, 3))
    result.append(
        Case(
            name="first B-spline derivation build, order 6",
            course=_cold_build(small, 6),
            target_seconds=0.5,
            repeats=3 if quick else 5,
            note="SymPy derivation + lambdify, caches cleared before each run",
        )
    )
    result.append(
        Case(
            name="cached rebuild, B-spline order 6, 10 ctrl",
            course=lambda: BSplineCurve(small, 6),
            target_seconds=1e-3,
            repeats=50,
            note="whole construction with the derivation served from cache",
        )
    )
    return result
