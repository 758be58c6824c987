"""Items of ``04-bezier-curves.ipynb`` (sections 7.4, 7.4.1, 7.4.2, eq. 7.11-7.14)."""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("04-bezier-curves")

NOTEBOOK.expression(
    "bezier-bernstein-1-3", 1,
    expected=lambda: course.bezier.bernstein(1, 3),
    forbidden=["course.bezier:bernstein", "course.bezier:bernstein_recursive"],
    hints=[
        "B_{1,3} is one of the Bernstein polynomials of degree 3 (eq. 7.12)",
        "B_{i,n}(λ) = C(n, i) λ^i (1-λ)^(n-i) with n = 3, i = 1: the binomial C(3, 1) = 3",
    ],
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
    "bezier-bernstein-recursive", 2,
    name="bernstein_value",
    reference=_bernstein_value,
    cases=_bernstein_cases,
    forbidden=["course.bezier:bernstein", "course.bezier:bernstein_recursive",
               "course.bezier:BezierCurve"],
    hints=[
        "Each Bernstein polynomial of degree n blends two of degree n-1 (eq. 7.14); stop "
        "at the ends of the index range",
        "B_{i,n} = (1-λ) B_{i,n-1} + λ B_{i-1,n-1}, with B_{0,0} = 1 and B_{i,n} = 0 for i"
        " < 0 or i > n (so B_{n,n} = λ^n and B_{0,n} = (1-λ)^n)",
    ],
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
    "bezier-de-casteljau", 3,
    name="de_casteljau",
    reference=lambda points, lam: course.bezier.BezierCurve(points)(lam),
    cases=_de_casteljau_cases,
    forbidden=["course.bezier:BezierCurve"],
    hints=[
        "Repeat one operation, cutting every leg of the control graph at the same ratio, "
        "until one point is left",
        "Each level replaces the points Q_0 ... Q_k by (1-λ) Q_i + λ Q_{i+1}, i = 0 ... "
        "k-1; after n levels the single point is P(λ)",
    ],
    covers=("7.8.6", "7.0.3", "7.0.2"),
)

NOTEBOOK.value(
    "bezier-matrix", 2,
    expected=lambda: course.bezier.bezier_matrix(3),
    forbidden=["course.bezier:bezier_matrix"],
    hints=[
        "The matrix holds the coefficients of the four Bernstein cubics in the power basis",
        "Column i holds the coefficients of B_{i,3} for λ³, λ², λ, 1 (top to bottom): "
        "expand C(3, i) λ^i (1-λ)^(3-i)",
    ],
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
    "bezier-end-tangents", 2,
    name="end_tangents",
    reference=_end_tangents,
    cases=_tangent_cases,
    forbidden=["course.bezier:BezierCurve"],
    hints=[
        "The end tangents point along the first and the last leg of the control graph",
        "Differentiate eq. 7.11: P'(0) = n (P_1 - P_0), P'(1) = n (P_n - P_{n-1}); the "
        "degree n is the number of points minus one",
    ],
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
    # "For every Bézier curve": lesson 05 shows that the degree drops below n when points
    # repeat or lie evenly on a line, and that with P_0 = P_1 the first leg has no
    # direction, so options 0 and 3 of 7.4.2's list do not hold for every curve.
    answer={PROPERTY_OPTIONS[1], PROPERTY_OPTIONS[4]},
    options=PROPERTY_OPTIONS,
    hints=[
        "'For every Bézier curve' includes curves with repeated control points: test each "
        "statement on those too",
        "Try P = [[0, 0], [0, 0], [1, 1]] and three equally spaced points on a line: what "
        "is the tangent's direction at λ = 0, and what degree does the polynomial really "
        "have?",
    ],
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
    "bezier-split", 3,
    name="split_curve",
    reference=_split,
    cases=_split_cases,
    forbidden=["course.bezier:BezierCurve"],
    hints=[
        "The de Casteljau levels at λ hold both halves of the curve",
        "Left curve: the first point of every level (P_0 first, P(λ) last); right curve: "
        "the last point of every level, read from P(λ) to P_n",
    ],
    covers=("7.8.6", "7.0.3"),
)

NOTEBOOK.manual(
    "bezier-explain", 3,
    rubric=[
        ("definition", 1,
         "P(λ) = Σ P_i B_{i,n}(λ) over 0 ≤ λ ≤ 1 with the Bernstein polynomials and their "
         "binomial (eq. 7.11-7.13); an approximating curve"),
        ("properties", 1.5,
         "the properties of 7.4.2, each with a reason or a use: degree n (at most n when "
         "points repeat), the end points, the end tangents n(P_1 - P_0) and n(P_n - "
         "P_{n-1}), the convex hull (weights ≥ 0 summing to 1)"),
        ("limits", 0.5,
         "a drawback: the degree grows with the number of points, or every point moves the"
         " whole curve"),
    ],
    covers=("7.8.6", "7.0.3"),
)
