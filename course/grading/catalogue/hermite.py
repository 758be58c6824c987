"""Items of ``hermite.ipynb`` (section 7.3.2, eq. 7.3-7.10)."""

import numpy as np

import course
from course.grading.items import Notebook, case

nb = Notebook("hermite")

nb.value(
    "hermite-matrix", 2,
    expected=lambda: course.hermite.hermite_matrix(),
    forbidden=["course.hermite:hermite_matrix"],
    hint="Invert the boundary matrix of eq. 7.8",
    covers=("7.8.5", "7.0.1"),
)


def _segment_reference(p0, p1, t0, t1, lam):
    spline = course.hermite.HermiteSpline(np.array([p0, p1]), np.array([t0, t1]))
    return spline(lam)


def _segment_cases(rng):
    unit = ([0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [1.0, 0.0])
    cases = [case(*unit, 0.0), case(*unit, 1.0), case([0.0, 0.0], [1.0, 1.0], [1.0, 0.0],
                                                       [0.0, 1.0], 0.5)]
    for dim in (2, 3, 3):
        p0, p1, t0, t1 = rng.uniform(-3, 3, size=(4, dim))
        cases.append(case(p0, p1, t0, t1, float(rng.uniform(0, 1))))
    return cases


nb.function(
    "hermite-segment", 3, name="hermite_segment",
    reference=_segment_reference, cases=_segment_cases,
    forbidden=["course.hermite:HermiteSpline", "course.hermite:hermite_blending"],
    covers=("7.8.5",),
)
