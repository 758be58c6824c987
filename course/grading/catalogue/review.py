"""Items of ``08-review.ipynb``: questions that join the sections of the chapter."""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("08-review")


def _hermite_to_bezier(p0, p1, t0, t1):
    # One cubic in two bases: [λ³ λ² λ 1] M_B B = [λ³ λ² λ 1] M_H G,
    # so B = M_B⁻¹ M_H G.
    import sympy

    m_b = sympy.Matrix(course.bezier.bezier_matrix(3))
    m_h = sympy.Matrix(course.hermite.hermite_matrix())
    change = np.array((m_b.inv() * m_h).tolist(), dtype=float)
    return change @ np.array([p0, p1, t0, t1], dtype=float)


def _conversion_cases(rng):
    cases = [case([0.0, 0.0], [3.0, 0.0], [3.0, 0.0], [3.0, 0.0]),
             case([0.0, 0.0], [1.0, 0.0], [0.0, 3.0], [0.0, -3.0]),
             case([0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])]
    for dim in (2, 3, 3):
        p0, p1, t0, t1 = rng.uniform(-3, 3, size=(4, dim))
        cases.append(case(p0, p1, t0, t1))
    return cases


NOTEBOOK.function(
    "review-hermite-to-bezier", 3, name="hermite_to_bezier",
    reference=_hermite_to_bezier, cases=_conversion_cases,
    forbidden=["course.hermite:HermiteSpline"],
    hint="Compare the end tangents of both forms: a cubic Bézier curve has P'(0) = 3 (P_1 - P_0)",
    covers=("7.8.5", "7.8.6", "7.0.1", "7.0.3"),
)

CONTINUITY = ("C0", "C1", "C2")

NOTEBOOK.choice(
    "review-continuity", 2,
    answer={"natural spline": "C2", "Hermite spline with given tangents": "C1",
            "cubic B-spline with simple knots": "C2",
            "two cubic Bézier curves joined end to start": "C0"},
    options=CONTINUITY,
    hint="Ask what neighbouring pieces are made to share",
    covers=("7.8.4", "7.8.5", "7.8.6", "7.8.8"),
)

FAMILIES = ("natural spline", "Hermite spline", "Bézier curve", "B-spline curve")

NOTEBOOK.choice(
    "review-local-control", 1, answer={"Hermite spline", "B-spline curve"},
    options=FAMILIES,
    hint="Sections 7.3.1, 7.3.2 and 7.5 each say it in their last paragraph",
    covers=("7.0.1", "7.0.2", "7.0.4"),
)


def _degrees():
    points = np.zeros((6, 2))
    natural = course.natural.NaturalSpline(points + np.arange(6)[:, None])
    return (course.bezier.BezierCurve(points).degree, natural.coefficients.shape[1] - 1,
            course.bspline.BSplineCurve(points, order=3).degree)


NOTEBOOK.value(
    "review-degrees", 2, expected=_degrees,
    hint="The chapter's d is the order, degree + 1",
    covers=("7.0.3", "7.0.4", "7.8.6", "7.8.8"),
)

NOTEBOOK.choice(
    "review-blending-match", 2,
    answer={"nCi λ^i (1-λ)^(n-i)": "Bézier curve",
            "2λ³ - 3λ² + 1": "Hermite spline",
            "the Cox-de Boor recursion": "B-spline curve",
            "a 4n x 4n linear system fixes the coefficients": "natural spline"},
    options=FAMILIES,
    covers=("7.8.3", "7.0.1", "7.0.2"),
)

NOTEBOOK.manual("review-compare", 3, covers=("7.0.1", "7.0.2", "7.8.2"))
