"""Items of ``04-bezier-curves.ipynb`` (sections 7.4, 7.4.1, 7.4.2, eq. 7.11-7.14)."""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("04-bezier-curves")

NOTEBOOK.expression(
    "bezier-bernstein-1-3", 1,
    expected=lambda: course.bezier.bernstein(1, 3),
    forbidden=["course.bezier:bernstein", "course.bezier:bernstein_recursive"],
    covers=("7.8.6", "7.0.3"),
)


def _bernstein_value(i, n, lam):
    return float(course.bezier.BezierCurve(np.zeros((n + 1, 2))).basis(lam)[i])


def _bernstein_cases(rng):
    cases = [case(0, 0, 0.3), case(0, 3, 0.0), case(3, 3, 1.0), case(0, 3, 1.0),
             case(1, 3, 0.5), case(2, 5, 0.7)]
    for n in (4, 7, 10):
        cases.append(case(int(rng.integers(0, n + 1)), n, float(rng.uniform(0, 1))))
    return cases


NOTEBOOK.function(
    "bezier-bernstein-recursive", 2, name="bernstein_value",
    reference=_bernstein_value, cases=_bernstein_cases,
    forbidden=["course.bezier:bernstein", "course.bezier:bernstein_recursive",
               "course.bezier:BezierCurve"],
    hint="Eq. 7.14 with its two end cases, B_{n,n} = λ^n and B_{0,n} = (1-λ)^n",
    covers=("7.8.6", "7.8.3", "7.0.3"),
)


def _de_casteljau_cases(rng):
    triangle = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]])
    cases = [case(triangle, 0.0), case(triangle, 1.0), case(triangle, 0.5),
             case(np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]), 0.25)]
    for degree in (3, 5, 8):
        points = rng.uniform(-5, 5, size=(degree + 1, int(rng.integers(2, 4))))
        cases.append(case(points, float(rng.uniform(0, 1))))
    return cases


NOTEBOOK.function(
    "bezier-de-casteljau", 3, name="de_casteljau",
    reference=lambda points, lam: course.bezier.BezierCurve(points)(lam),
    cases=_de_casteljau_cases,
    forbidden=["course.bezier:BezierCurve"],
    covers=("7.8.6", "7.0.3", "7.0.2"),
)

NOTEBOOK.value(
    "bezier-matrix", 2,
    expected=lambda: course.bezier.bezier_matrix(3),
    forbidden=["course.bezier:bezier_matrix"],
    hint="Column i holds the coefficients of B_{i,3} for λ³, λ², λ, 1 (top to bottom)",
    covers=("7.8.6", "7.0.3"),
)


def _end_tangents(points):
    hodograph = course.bezier.BezierCurve(points).derivative()
    return np.array([hodograph(0.0), hodograph(1.0)])


def _tangent_cases(rng):
    cases = [case(np.array([[0.0, 0.0], [1.0, 0.0]])),
             case(np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]])),
             case(np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 1.0, 1.0],
                            [3.0, 0.0, 1.0]]))]
    for n_points, dim in ((5, 2), (7, 3)):
        cases.append(case(rng.uniform(-5, 5, size=(n_points, dim))))
    return cases


NOTEBOOK.function(
    "bezier-end-tangents", 2, name="end_tangents",
    reference=_end_tangents, cases=_tangent_cases,
    forbidden=["course.bezier:BezierCurve"],
    hint="Property (c) of 7.4.2 gives the direction; the degree n gives the length",
    covers=("7.8.6", "7.0.3"),
)

PROPERTY_OPTIONS = (
    "its degree is one less than the number of control points",
    "it passes through the first and the last control point",
    "it passes through every control point",
    "its end tangents lie along the first and the last leg of the control graph",
    "it lies inside the convex hull of its control points",
    "moving one control point changes only a part of the curve near that point",
)

NOTEBOOK.choice(
    "bezier-properties", 2,
    answer={PROPERTY_OPTIONS[0], PROPERTY_OPTIONS[1], PROPERTY_OPTIONS[3],
            PROPERTY_OPTIONS[4]},
    options=PROPERTY_OPTIONS,
    hint="Compare with the list of 7.4.2 and with the first paragraph of 7.5",
    covers=("7.8.6", "7.0.3", "7.0.2"),
)


def _split(points, lam):
    left, right = course.bezier.BezierCurve(points).split(lam)
    return (left.control_points, right.control_points)


def _split_cases(rng):
    triangle = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]])
    cases = [case(triangle, 0.5), case(np.array([[0.0, 0.0], [4.0, 2.0]]), 0.25),
             case(triangle, 0.0)]
    for degree, dim in ((3, 2), (4, 3), (6, 3)):
        cases.append(case(rng.uniform(-5, 5, size=(degree + 1, dim)),
                          float(rng.uniform(0.05, 0.95))))
    return cases


NOTEBOOK.function(
    "bezier-split", 3, name="split_curve",
    reference=_split, cases=_split_cases,
    forbidden=["course.bezier:BezierCurve"],
    hint="Read the left curve down the first points of the de Casteljau levels and the "
         "right one up the last points",
    covers=("7.8.6", "7.0.3"),
)

NOTEBOOK.manual("bezier-explain", 3, covers=("7.8.6", "7.0.3"))
