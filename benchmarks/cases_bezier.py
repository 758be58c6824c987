"""Benchmarks of the Bézier curve and surface (section 7.4) against their usual references.

Targets (issue 7):

* A 3-D Bézier curve of degree 3 / 10 / 20 at 1e6 parameters (``np.linspace(0, 1)``)
  takes at most 0.9 times as long as the compiled ``bezier.Curve.evaluate_multi`` of the
  ``bezier`` package on the same inputs (its nodes as columns, Fortran order); the error
  at degree 40 against a 50-digit evaluation stays within 2e-15 of max |P| (measured here
  and written into the first case's note).
* A call on 100 parameters (degree 3 and 10) takes at most twice as long as SciPy's
  ``BSpline`` on the same curve (issue 12); the ``bezier`` package is shown beside it.
* A Bézier surface with a 10 x 10 control grid on a 1000 x 1000 grid of (λ, γ) (``lam[:,
  None]`` against ``gam[None, :]``) takes at most as long as a NumPy tensor product of two
  Bernstein matrices: ``Bu`` (1000 x 10) and ``Bv`` from the binomial formula, then
  ``Bu @ P[:, :, k] @ Bv.T`` per coordinate, stacked to (1000, 1000, 3).
* The first build of a degree-20 evaluator (SymPy derivation + lambdify) takes under
  0.5 s, a cached rebuild under 1 ms. The "first build" case clears the module's
  ``functools.lru_cache`` caches (``course.bezier.clear_caches``) and SymPy's expression
  cache before each run, then builds a curve and evaluates it at three parameters; the
  SymPy import happens once per process, in the warm-up run.
"""

import math

import numpy as np

from benchmarks.harness import Case, power_of_ten


def _cold_build(points, lam):
    """Build and evaluate a curve after clearing every cache that holds its derivation."""
    from sympy.core.cache import clear_cache

    from course import bezier

    def run():
        bezier.clear_caches()
        clear_cache()
        return bezier.BezierCurve(points)(lam)

    return run


def _tensor_product(grid, lam, gam):
    """The reference surface: two Bernstein matrices from the binomial formula, per coordinate."""
    m, n = grid.shape[0] - 1, grid.shape[1] - 1
    i, j = np.arange(m + 1), np.arange(n + 1)
    binom_u = np.array([math.comb(m, k) for k in i], dtype=float)
    binom_v = np.array([math.comb(n, k) for k in j], dtype=float)
    bu = binom_u * lam[:, None] ** i * (1 - lam[:, None]) ** (m - i)
    bv = binom_v * gam[:, None] ** j * (1 - gam[:, None]) ** (n - j)
    return np.stack([bu @ grid[:, :, k] @ bv.T for k in range(grid.shape[2])], axis=-1)


def _degree_40_error(n_params):
    """Largest error / max |P| of a degree-40 curve against 50-digit arithmetic."""
    import mpmath

    from course.bezier import BezierCurve

    rng = np.random.default_rng(40)
    points = rng.uniform(-1, 1, (41, 3))
    lam = np.concatenate([rng.random(n_params), np.linspace(0, 1, 11)])
    ours = BezierCurve(points)(lam)
    worst = 0.0
    with mpmath.workdps(50):
        binomials = [mpmath.mpf(math.comb(40, i)) for i in range(41)]
        columns = [[mpmath.mpf(float(v)) for v in points[:, k]] for k in range(3)]
        for row, value in enumerate(lam):
            x = mpmath.mpf(float(value))
            weights = [c * x**i * (1 - x) ** (40 - i) for i, c in enumerate(binomials)]
            for k, column in enumerate(columns):
                worst = max(worst, abs(float(mpmath.fdot(weights, column)) - ours[row, k]))
    return worst / np.abs(points).max()


def small_call_cases(rng, bezier):
    """Bézier calls on 100 parameters beside SciPy's ``BSpline`` and the ``bezier`` package.

    The target (issue 12) is at most 2x SciPy ``BSpline`` on the same curve (a Bézier
    curve of degree n is the B-spline of order n+1 on the knots 0 (n+1 times), 1 (n+1
    times)); the ``bezier`` package's time is shown beside it without a target.
    """
    from scipy.interpolate import BSpline

    from benchmarks.cases_bspline import LOOP, REPEATS, repeated
    from course.bezier import BezierCurve

    lam = np.linspace(0.0, 1.0, 100)
    result = []
    for degree in (3, 10):
        points = rng.uniform(-1, 1, (degree + 1, 3))
        ours = BezierCurve(points)
        knots = np.r_[np.zeros(degree + 1), np.ones(degree + 1)]
        scipy_curve = BSpline(knots, points, degree)
        name = f"Bézier curve degree {degree}, 3D, 100 params (small call)"
        course = repeated(lambda ours=ours: ours(lam))
        result.append(Case(name=name, course=course,
                           reference=repeated(lambda c=scipy_curve: c(lam)),
                           reference_name="scipy BSpline.__call__ (same curve)", target=2.0,
                           repeats=REPEATS, note=f"{LOOP} calls per run"))
        if bezier is not None:
            package = bezier.Curve(np.asfortranarray(points.T), degree)
            result.append(Case(name=name, course=course,
                               reference=repeated(lambda c=package: c.evaluate_multi(lam)),
                               reference_name="bezier Curve.evaluate_multi",
                               repeats=REPEATS, note=f"{LOOP} calls per run; no target"))
    return result


def cases(quick):
    """Return the Bézier cases; ``quick`` shrinks them to CI size."""
    from course.bezier import BezierCurve
    from course.bezier_surface import BezierSurface

    try:
        import bezier
    except ImportError:
        bezier = None

    n_params = 10**4 if quick else 10**6
    n_grid = 50 if quick else 1000
    rng = np.random.default_rng(12)
    lam = np.linspace(0.0, 1.0, n_params)
    accuracy = _degree_40_error(20 if quick else 400)
    result = []
    for degree in (3, 10, 20):
        points = rng.uniform(-1, 1, (degree + 1, 3))
        ours = BezierCurve(points)
        if bezier is None:
            reference, reference_name = None, "bezier (not installed)"
        else:
            curve = bezier.Curve(np.asfortranarray(points.T), degree)
            reference = lambda curve=curve: curve.evaluate_multi(lam)  # noqa: E731
            reference_name = "bezier Curve.evaluate_multi"
        result.append(
            Case(
                name=f"Bézier curve degree {degree}, 3D, {power_of_ten(n_params)} params",
                course=lambda ours=ours: ours(lam),
                reference=reference,
                reference_name=reference_name,
                target=0.9,
                note=f"degree-40 error vs 50 digits: {accuracy:.2g} x max|P| (target 2e-15)"
                if degree == 3 else "",
            )
        )
    result += small_call_cases(rng, bezier)
    grid = rng.uniform(-1, 1, (10, 10, 3))
    surface = BezierSurface(grid)
    u = np.linspace(0.0, 1.0, n_grid)
    v = np.linspace(0.0, 1.0, n_grid)
    result.append(
        Case(
            name=f"Bézier surface 10x10 grid, 3D, {n_grid}x{n_grid} params",
            course=lambda: surface(u[:, None], v[None, :]),
            reference=lambda: _tensor_product(grid, u, v),
            reference_name="NumPy tensor product of two Bernstein matrices",
            target=1.0,
        )
    )
    points = rng.uniform(-1, 1, (21, 3))
    few = np.array([0.0, 0.3, 1.0])
    result.append(
        Case(
            name="first Bézier derivation build, degree 20",
            course=_cold_build(points, few),
            target_seconds=0.5,
            repeats=3 if quick else 5,
            note="SymPy derivation + lambdify, caches cleared before each run",
        )
    )
    result.append(
        Case(
            name="cached rebuild, Bézier degree 20",
            course=lambda: BezierCurve(points)(few),
            target_seconds=1e-3,
            repeats=50,
            note="construction and 3 evaluations with the derivation served from cache",
        )
    )
    return result
