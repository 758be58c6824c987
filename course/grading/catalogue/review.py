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
    "review-hermite-to-bezier", 3,
    name="hermite_to_bezier",
    reference=_hermite_to_bezier,
    cases=_conversion_cases,
    forbidden=["course.hermite:HermiteSpline"],
    hints=[
        "One cubic, two descriptions: match the end points and the end tangents",
        "A cubic Bézier curve has P'(0) = 3 (P_1 - P_0) and P'(1) = 3 (P_3 - P_2): so P_1 "
        "= p0 + t0/3 and P_2 = p1 - t1/3",
    ],
    covers=("7.8.5", "7.8.6", "7.0.1", "7.0.3"),
)

CONTINUITY = ("C0", "C1", "C2")

NOTEBOOK.choice(
    "review-continuity", 2,
    answer={"natural spline": "C2", "Hermite spline with given tangents": "C1",
            "cubic B-spline with simple knots": "C2",
            "two cubic Bézier curves joined end to start": "C0"},
    options=CONTINUITY,
    hints=[
        "Ask what neighbouring pieces are made to share",
        "The natural spline and the cubic B-spline share two derivatives at a joint, the "
        "Hermite spline one (its given tangent), two Bézier curves only the common point",
    ],
    covers=("7.8.4", "7.8.5", "7.8.6", "7.8.8"),
)

FAMILIES = ("natural spline", "Hermite spline", "Bézier curve", "B-spline curve")

NOTEBOOK.choice(
    "review-local-control", 1,
    answer={"Hermite spline", "B-spline curve"},
    options=FAMILIES,
    hints=[
        "Which families let you move one point without changing the whole curve?",
        "Sections 7.3.1, 7.3.2 and 7.5 each say it in their last paragraph",
    ],
    covers=("7.0.1", "7.0.2", "7.0.4"),
)


def _degrees():
    points = np.zeros((6, 2))
    natural = course.natural.NaturalSpline(points + np.arange(6)[:, None])
    return (course.bezier.BezierCurve(points).degree, natural.coefficients.shape[1] - 1,
            course.bspline.BSplineCurve(points, order=3).degree)


NOTEBOOK.value(
    "review-degrees", 2,
    expected=_degrees,
    hints=[
        "Degree is the highest power of λ in one piece",
        "The natural and Hermite splines are cubic, a Bézier curve of n+1 points has "
        "degree n, a B-spline of order d has degree d-1",
    ],
    covers=("7.0.3", "7.0.4", "7.8.6", "7.8.8"),
)

NOTEBOOK.choice(
    "review-blending-match", 2,
    answer={"nCi λ^i (1-λ)^(n-i)": "Bézier curve",
            "2λ³ - 3λ² + 1": "Hermite spline",
            "the Cox-de Boor recursion": "B-spline curve",
            "a 4n x 4n linear system fixes the coefficients": "natural spline"},
    options=FAMILIES,
    hints=[
        "Recognise each formula or procedure from the section that introduces it",
        "Bernstein polynomials: 7.4; 2λ³ - 3λ² + 1 is H_0 (7.3.2); Cox-de Boor: 7.5; the "
        "4n x 4n system: 7.3.1",
    ],
    covers=("7.8.3", "7.0.1", "7.0.2"),
)

NOTEBOOK.manual(
    "review-compare", 3,
    rubric=[
        ("choice", 1,
         "when to choose each: interpolating curves for points that must be hit, "
         "approximating curves for handles that shape a design"),
        ("examples", 1,
         "one interpolating and one approximating family of the chapter, correctly "
         "described"),
        ("smoothness-and-control", 1,
         "compares smoothness (C² natural, C¹ Hermite, C^{d-2} B-spline) and local control"
         " (natural and Bézier: none; Hermite and B-spline: yes)"),
    ],
    covers=("7.0.1", "7.0.2", "7.8.2"),
)
