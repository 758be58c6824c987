"""Benchmarks of interrogating and flattening a curve (beyond the chapter).

Targets:

* ``bounding_box`` of a 100-span cubic B-spline (2-D) in under 1 ms (an absolute target:
  no reference library computes a tight box of a B-spline).
* ``flatten`` to 1e-4 of the curve's size with no more than half the segments of the
  fewest uniform steps at the same error: a count, reported in the note; the timed
  reference is ``uniform_segments`` on the same curve.
"""

import numpy as np

from benchmarks.harness import Case


def cases(quick):
    """Return the interrogation cases; ``quick`` changes nothing (they are small)."""
    from course.bspline import BSplineCurve
    from course.flattening import flatten, uniform_segments
    from course.interrogation import bounding_box

    rng = np.random.default_rng(29)
    curve = BSplineCurve(np.cumsum(rng.uniform(-1, 1, (103, 2)), axis=0), order=4)
    result = [
        Case(
            name="bounding_box, cubic B-spline 2D, 100 spans",
            course=lambda: bounding_box(curve),
            target_seconds=1e-3,
            repeats=50,
        )
    ]
    wiggly = BSplineCurve(rng.uniform(0, 1, (20, 2)), order=4)
    lower, upper = bounding_box(wiggly)
    tol = 1e-4 * float(np.linalg.norm(upper - lower))
    adaptive = len(flatten(wiggly, tol)) - 1
    uniform = uniform_segments(wiggly, tol)
    result.append(
        Case(
            name="flatten, cubic B-spline 2D, 17 spans, tol 1e-4 of size",
            course=lambda: flatten(wiggly, tol),
            reference=lambda: uniform_segments(wiggly, tol),
            reference_name="fewest uniform steps at the same error",
            note=f"segments: {adaptive} adaptive vs {uniform} uniform "
                 f"(ratio {adaptive / uniform:.2f}, target <= 0.5 "
                 f"{'met' if adaptive <= 0.5 * uniform else 'MISSED'})",
            repeats=3,
        )
    )
    return result
