"""Benchmark of the Hermite spline (section 7.3.2) against SciPy's CubicHermiteSpline.

Target (issue 7): evaluating 1e6 parameters on a 1e4-segment spline takes at most 1.5
times as long as ``scipy.interpolate.CubicHermiteSpline.__call__`` on the same input.
"""

import numpy as np

from benchmarks.harness import Case, power_of_ten


def cases(quick):
    """Return the Hermite benchmark cases; ``quick`` shrinks them to CI size."""
    from scipy.interpolate import CubicHermiteSpline

    from course.hermite import HermiteSpline

    n_segments, n_params = (100, 10**4) if quick else (10**4, 10**6)
    rng = np.random.default_rng(7)
    points = rng.standard_normal((n_segments + 1, 3))
    tangents = rng.standard_normal((n_segments + 1, 3))
    ours = HermiteSpline(points, tangents)
    reference = CubicHermiteSpline(np.arange(n_segments + 1), points, tangents)
    u = np.linspace(0.0, n_segments, n_params)
    name = (f"Hermite spline, 3D, {power_of_ten(n_segments)} segments, "
            f"{power_of_ten(n_params)} evaluations")
    return [
        Case(
            name=name,
            course=lambda: ours(u),
            reference=lambda: reference(u),
            reference_name="scipy CubicHermiteSpline.__call__",
            target=1.5,
        )
    ]
