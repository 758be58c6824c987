"""Benchmarks of the geometry of curves (issue 15, beyond the chapter).

Targets:

* Curvature of a 3-D cubic B-spline (100 control points) at 1e6 parameters costs at most
  4 times one evaluation of the curve at the same parameters (it needs P' and P'').
* The arc length of a 40-span cubic B-spline (43 control points, 3-D) to a relative
  1e-12 costs at most 0.1 times ``scipy.integrate.quad`` at ``epsrel=1e-12`` on the
  same spline: the integrand |P'(λ)| from SciPy's own ``BSpline`` derivative, with the
  knots passed as ``points`` so that quad need not find the breaks itself.
* The intersections of two cubic Bézier curves that cross three times cost no more than
  ``bezier.Curve.intersect`` of the ``bezier`` package on the same control points, in
  two rows. The first reuses the two curves, as the reference reuses its ``bezier.Curve``
  objects, so the course's per-curve cache (search data: lists, power forms) is warm.
  The second ("cold") clears that cache before every call, so each call rebuilds both
  curves' data as a first call on new curves does (the curve objects themselves are not
  rebuilt: their construction is not part of either side's intersection).
"""

import numpy as np

from benchmarks.harness import Case, power_of_ten


def _cubic_bspline(points):
    """A clamped cubic B-spline through the course's own class, and SciPy's twin."""
    from scipy.interpolate import BSpline

    from course.bspline import BSplineCurve, knot_vector

    n = len(points)
    knots = knot_vector(n, 4)
    return BSplineCurve(points, order=4), BSpline(np.asarray(knots, dtype=float), points, 3)


def _three_crossings():
    """Two cubic Bézier polygons whose curves cross three times."""
    first = np.array([[0.0, 0.0], [1.0, 3.0], [2.0, -3.0], [3.0, 0.0]])
    second = np.array([[0.0, 0.4], [1.2, -2.0], [1.9, 2.8], [3.1, -0.3]])
    return first, second


def cases(quick):
    """Return the geometry cases; ``quick`` shrinks them to CI size."""
    from scipy.integrate import quad

    from course.bezier import BezierCurve
    from course.geometry import arc_length, curvature
    from course.intersections import intersections

    try:
        import bezier
    except ImportError:
        bezier = None

    rng = np.random.default_rng(15)
    n_params = 10**4 if quick else 10**6
    lam = np.linspace(0.0, 1.0, n_params)
    curve, _ = _cubic_bspline(np.cumsum(rng.uniform(-1, 1, (100, 3)), axis=0))
    lo, hi = curve.domain
    lam = lo + (hi - lo) * lam
    result = [
        Case(
            name=f"curvature, cubic B-spline 3D, 100 ctrl, {power_of_ten(n_params)} params",
            course=lambda: curvature(curve, lam),
            reference=lambda: curve(lam),
            reference_name="one evaluation of the same curve",
            target=4.0,
        )
    ]

    ours, theirs = _cubic_bspline(np.cumsum(rng.uniform(-1, 1, (43, 3)), axis=0))
    speed = theirs.derivative()
    lo, hi = ours.domain
    knots = np.unique(theirs.t)
    inner = knots[(knots > lo) & (knots < hi)]

    def scipy_length():
        return quad(lambda t: float(np.sqrt(np.dot(speed(t), speed(t)))), lo, hi,
                    points=inner, epsabs=0.0, epsrel=1e-12, limit=1000)[0]

    agreement = abs(arc_length(ours, tol=1e-12) - scipy_length()) / scipy_length()
    result.append(
        Case(
            name="arc length, cubic B-spline 3D, 40 spans, tol 1e-12",
            course=lambda: arc_length(ours, tol=1e-12),
            reference=scipy_length,
            reference_name="scipy quad epsrel=1e-12 on BSpline'",
            target=0.1,
            note=f"relative difference from quad: {agreement:.1e}",
        )
    )

    from course import intersections as module

    first, second = _three_crossings()
    a, b = BezierCurve(first), BezierCurve(second)
    found = len(intersections(a, b))

    def uncached():
        module._CACHE.clear()  # the curves' search data, rebuilt on this call
        return intersections(a, b)

    if bezier is None:
        reference, reference_name = None, "bezier (not installed)"
    else:
        ca = bezier.Curve(np.asfortranarray(first.T), 3)
        cb = bezier.Curve(np.asfortranarray(second.T), 3)
        reference = lambda: ca.intersect(cb)  # noqa: E731
        reference_name = "bezier Curve.intersect"
    result.append(
        Case(
            name="intersections of two cubic Béziers, 2D, 3 crossings",
            course=lambda: intersections(a, b),
            reference=reference,
            reference_name=reference_name,
            target=1.0,
            repeats=200,
            note=f"crossings found: {found}; the curves' cached search data reused",
        )
    )
    result.append(
        Case(
            name="intersections of two cubic Béziers, 2D, 3 crossings, cold",
            course=uncached,
            reference=reference,
            reference_name=reference_name,
            target=1.0,
            repeats=200,
            note="the course's per-curve cache cleared before every call",
        )
    )
    return result
