"""Items of the grading fixtures (notebook ``fixture``), loaded through COURSE_GRADING_CATALOGUES.

They reuse the course's references so the fixtures exercise the real comparisons, but
live apart from the catalogue so the catalogue can grow without changing the fixtures.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("fixture")

NOTEBOOK.expression(
    "fixture-bernstein", 1,
    expected=lambda: course.bezier.bernstein(1, 3),
    forbidden=["course.bezier:bernstein", "course.bezier:bernstein_recursive"],
)


def _cases(rng):
    triangle = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]])
    cases = [case(triangle, 0.0), case(triangle, 1.0), case(triangle, 0.5)]
    for degree in (3, 6):
        cases.append(case(rng.uniform(-5, 5, size=(degree + 1, 3)), float(rng.uniform())))
    return cases


NOTEBOOK.function(
    "fixture-de-casteljau", 3, name="de_casteljau",
    reference=lambda points, lam: course.bezier.BezierCurve(points)(lam),
    cases=_cases, forbidden=["course.bezier:BezierCurve"], time_limit=3,
)

NOTEBOOK.manual("fixture-explain", 2, rubric=[
    ("idea", 1, "says that the curve is pulled towards the inner points"),
    ("reason", 1, "says why it does not pass through them (weights below 1)"),
])
