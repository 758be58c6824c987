"""Scaling tables: nanoseconds per evaluated point as the inputs grow.

``python -m benchmarks --scaling`` prints, for the course and its reference in the same
run, how the cost per point changes with the number of parameters (B-spline, Bézier) and
with the number of control points (B-spline: it should stay flat, the span search being
the only part that depends on it).
"""

import functools

import numpy as np

from benchmarks.harness import median_time


def _row(label, ours, reference, n_params, repeats):
    course_s = median_time(ours, repeats)
    reference_s = median_time(reference, repeats)
    return (f"| {label} | {course_s / n_params * 1e9:.1f} | {reference_s / n_params * 1e9:.1f} | "
            f"{course_s / reference_s:.2f} |")


def scaling_tables(quick=False):
    """Return the scaling tables as Markdown lines."""
    import bezier
    from scipy.interpolate import BSpline

    from course.bezier import BezierCurve
    from course.bspline import BSplineCurve

    repeats = 3 if quick else 5
    rng = np.random.default_rng(3)
    lines = ["### B-spline, order 4, open-uniform, 3D: ns per point",
             "", "| control points × parameters | course | SciPy BSpline | ratio |",
             "|---|---|---|---|"]
    controls = (10, 1000) if quick else (10, 100, 1000, 10_000, 100_000)
    params = (10**3, 10**4) if quick else (10**4, 10**5, 10**6, 10**7)
    for n_control in controls:
        points = rng.standard_normal((n_control, 3))
        ours = BSplineCurve(points, order=4)
        reference = BSpline(ours.knots, points, 3)
        for n_params in params:
            lam = np.linspace(*ours.domain, n_params)
            lines.append(_row(f"{n_control} × {n_params:.0e}", functools.partial(ours, lam),
                              functools.partial(reference, lam), n_params, repeats))
    lines += ["", "### Bézier, 3D: ns per point", "",
              "| degree × parameters | course | bezier package | ratio |", "|---|---|---|---|"]
    for degree in (3, 10, 20) if not quick else (3,):
        points = rng.standard_normal((degree + 1, 3))
        ours = BezierCurve(points)
        reference = bezier.Curve(np.asfortranarray(points.T), degree=degree)
        for n_params in params:
            lam = np.linspace(0.0, 1.0, n_params)
            lines.append(_row(f"{degree} × {n_params:.0e}", functools.partial(ours, lam),
                              functools.partial(reference.evaluate_multi, lam), n_params,
                              repeats))
    return lines
