"""Items of ``bspline.ipynb`` (section 7.5, eq. 7.16-7.17)."""

import numpy as np

import course
from course.grading.items import Notebook, case

nb = Notebook("bspline")


def _basis_reference(i, order, knots, lam):
    n_control = len(knots) - order
    curve = course.bspline.BSplineCurve(np.zeros((n_control, 2)), order=order,
                                        knots=np.asarray(knots, dtype=float))
    return float(curve.basis(lam)[i])


def _basis_cases(rng):
    clamped = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 4.0, 4.0]
    cases = [
        case(0, 4, clamped, 0.0),          # the domain's start: B_0 = 1
        case(3, 4, clamped, 1.0),          # an interior knot: the closed base case counts twice
        case(6, 4, clamped, 4.0),          # the domain's end: the last span is closed
        case(2, 2, [0.0, 1.0, 2.0, 3.0, 4.0, 5.0], 2.5),
    ]
    for order in (3, 4, 5):
        knots = np.concatenate([np.zeros(order), np.sort(rng.uniform(0, 5, 3)),
                                np.full(order, 5.0)]).tolist()
        i = int(rng.integers(0, len(knots) - order))
        cases.append(case(i, order, knots, float(rng.uniform(0, 5))))
    return cases


nb.function(
    "bspline-cox-de-boor", 3, name="cox_de_boor_value",
    reference=_basis_reference, cases=_basis_cases,
    forbidden=["course.bspline:cox_de_boor", "course.bspline:BSplineCurve"],
    hint="Mind the half-open spans and the closed last span",
    covers=("7.8.8", "7.0.4"),
)
