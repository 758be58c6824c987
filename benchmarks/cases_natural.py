"""Benchmarks of the natural spline (section 7.3.1) against SciPy's natural CubicSpline.

Targets (issue 7), on 1e5 random 3-D points: building the spline takes at most as long as
``CubicSpline(knots, points, bc_type="natural")``; 1e6 evaluations take at most as long as
``CubicSpline.__call__`` with uniform knots and at most 1.5 times as long with chord-length
knots. Both sides get the same knots (``NaturalSpline.knots``) and the same parameters.
"""

import numpy as np

from benchmarks.harness import Case, power_of_ten


def cases(quick):
    """Return the natural-spline cases; ``quick`` shrinks them to CI size."""
    from scipy.interpolate import CubicSpline

    from course.natural import NaturalSpline

    n_points, n_params = (10**3, 10**4) if quick else (10**5, 10**6)
    points = np.random.default_rng(11).standard_normal((n_points, 3))
    uniform = NaturalSpline(points)
    knots = uniform.knots.copy()
    result = [
        Case(
            name=f"natural spline build, 3D, {power_of_ten(n_points)} points",
            course=lambda: NaturalSpline(points),
            reference=lambda: CubicSpline(knots, points, bc_type="natural"),
            reference_name='scipy CubicSpline(bc_type="natural")',
            target=1.0,
        )
    ]
    for parametrization, target in (("uniform", 1.0), ("chord", 1.5)):
        ours = NaturalSpline(points, parametrization)
        reference = CubicSpline(ours.knots, points, bc_type="natural")
        u = np.linspace(*ours.domain, n_params)
        result.append(
            Case(
                name=f"natural spline eval {parametrization}, 3D, {power_of_ten(n_points)} points, "
                f"{power_of_ten(n_params)} evaluations",
                course=lambda ours=ours, u=u: ours(u),
                reference=lambda reference=reference, u=u: reference(u),
                reference_name="scipy CubicSpline.__call__",
                target=target,
            )
        )
    return result
