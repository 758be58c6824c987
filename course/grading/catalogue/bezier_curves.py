"""Items of ``bezier_curves.ipynb`` (section 7.4, eq. 7.11-7.14)."""

import numpy as np

import course
from course.grading.items import Notebook, case

nb = Notebook("bezier_curves")

nb.expression(
    "bezier-bernstein-1-3", 1,
    expected=lambda: course.bezier.bernstein(1, 3),
    forbidden=["course.bezier:bernstein", "course.bezier:bernstein_recursive"],
    covers=("7.8.6", "7.0.3"),
)


def _de_casteljau_cases(rng):
    triangle = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]])
    cases = [case(triangle, 0.0), case(triangle, 1.0), case(triangle, 0.5),
             case(np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]), 0.25)]
    for degree in (3, 5, 8):
        points = rng.uniform(-5, 5, size=(degree + 1, int(rng.integers(2, 4))))
        cases.append(case(points, float(rng.uniform(0, 1))))
    return cases


nb.function(
    "bezier-de-casteljau", 3, name="de_casteljau",
    reference=lambda points, lam: course.bezier.BezierCurve(points)(lam),
    cases=_de_casteljau_cases,
    forbidden=["course.bezier:BezierCurve"],
    covers=("7.8.6", "7.0.3"),
)
