"""Benchmarks of the algorithms beyond the chapter (issue 16): NURBS evaluation, least-squares
fitting and knot refinement, each against the SciPy routine people would use instead.

Targets (issue 16):

* a NURBS curve of order 4 in 3-D (1000 control points, random weights in [0.5, 2],
  open-uniform knots) at 1e6 parameters takes at most 0.6 times as long as SciPy's
  *non-rational* ``BSpline(t, c, k=3)`` on the same knots and control points (SciPy has no
  rational evaluator; dividing two BSplines would cost twice as much again);
* a least-squares fit with 1e5 data points and 100 control points (order 4, 3-D, the same
  parameters and knots on both sides) takes at most 0.7 times ``make_lsq_spline``;
* inserting 1000 knots into a curve with 1000 control points (order 4, 3-D) takes at most
  as long as 1000 calls of FITPACK's ``scipy.interpolate.insert``.
"""

import numpy as np

from benchmarks.harness import Case, power_of_ten


def cases(quick):
    """Return the NURBS, fitting and refinement cases; ``quick`` shrinks them to CI size."""
    from scipy.interpolate import BSpline, insert, make_lsq_spline

    from course.bspline_algorithms import refine_knots
    from course.fitting import fit_bspline, parameters, spread_knots
    from course.nurbs import NURBSCurve

    rng = np.random.default_rng(16)
    n_params, n_data, n_control, n_knots = ((10**4, 10**4, 50, 100) if quick
                                            else (10**6, 10**5, 100, 1000))

    points = rng.standard_normal((1000, 3))
    weights = rng.uniform(0.5, 2.0, 1000)
    curve = NURBSCurve(points, weights, order=4)
    plain = BSpline(np.asarray(curve.knots), points, 3)
    lam = np.linspace(*curve.domain, n_params)
    result = [Case(
        name=f"NURBS order 4, 3D, 1000 ctrl, {power_of_ten(n_params)} params",
        course=lambda: curve(lam),
        reference=lambda: plain(lam),
        reference_name="scipy BSpline.__call__ (non-rational)",
        target=0.6,
    )]

    u = np.linspace(0.0, 1.0, n_data)
    data = np.column_stack([np.cos(20 * u), np.sin(13 * u), u]) + 1e-3 * rng.standard_normal(
        (n_data, 3))
    knots = spread_knots(parameters(data, u, strict=False), n_control, 4)
    result.append(Case(
        name=f"least squares, 3D, {power_of_ten(n_data)} points, {n_control} ctrl",
        course=lambda: fit_bspline(data, n_control, 4, params=u, knots=knots),
        reference=lambda: make_lsq_spline(u, data, knots, k=3),
        reference_name="scipy make_lsq_spline",
        target=0.7,
        note="same parameters and knots; the course's time includes its input checks",
    ))

    control = rng.standard_normal((1000, 3))
    base = BSpline(np.r_[[0.0] * 4, np.arange(1.0, 997.0), [997.0] * 4], control, 3)
    new_knots = rng.uniform(0.0, 997.0, n_knots)

    def fitpack():
        tck = base
        for knot in new_knots:
            tck = insert(knot, tck)
        return tck

    result.append(Case(
        name=f"insert {n_knots} knots, order 4, 3D, 1000 ctrl",
        course=lambda: refine_knots(control, 4, base.t, new_knots),
        reference=fitpack,
        reference_name="scipy.interpolate.insert, once per knot",
        target=1.0,
        repeats=5,
    ))
    return result
