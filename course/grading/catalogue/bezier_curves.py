"""Items of ``04-bezier-curves.ipynb`` (sections 7.4, 7.4.1, 7.4.2, eq. 7.11-7.14)."""

from math import comb

import numpy as np

import course
from course.grading import compare
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, teach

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


def _bernstein_slope(i, n, lam):
    """dB_{i,n}/dλ: the x of the hodograph of the curve whose only non-zero point is P_i."""
    points = np.zeros((n + 1, 2))
    points[i, 0] = 1.0
    return float(course.bezier.BezierCurve(points)(lam, 1)[0])


def _bernstein_cases(rng):
    cases = [case(0, 1, 0.3), case(0, 3, 0.0), case(3, 3, 1.0), case(1, 3, 0.0),
             case(1, 3, 0.5), case(2, 5, 0.7)]
    for n in (4, 7, 10):
        cases.append(case(int(rng.integers(0, n + 1)), n, float(rng.uniform(0, 1))))
    return cases


def _bernstein_lower(i, n, lam):
    return comb(n, i) * lam**i * (1 - lam) ** (n - i) if 0 <= i <= n else 0.0


def _slope_model(factor=lambda n: n, sign=1.0):
    def slope(i, n, lam):
        return sign * factor(n) * (_bernstein_lower(i - 1, n - 1, lam)
                                   - _bernstein_lower(i, n - 1, lam))
    return slope


teach(NOTEBOOK.function(
    "bezier-bernstein-derivative", 2,
    name="bernstein_derivative",
    reference=_bernstein_slope,
    cases=_bernstein_cases,
    forbidden=["course.bezier:bernstein", "course.bezier:bernstein_recursive",
               "course.bezier:BezierCurve"],
    hints=[
        "Differentiate eq. 7.12 with the product rule and write both parts with Bernstein "
        "polynomials of one degree less; mind the two ends of the index range",
        "dB_{i,n}/dλ = n (B_{i-1,n-1}(λ) - B_{i,n-1}(λ)), where B_{-1,n-1} = B_{n,n-1} = 0 "
        "(so the end functions have one term only)",
    ],
    covers=("7.8.6", "7.8.3", "7.0.3"),
),
    Misconception(
        "the factor in front is missing: the slope of a degree-n Bernstein polynomial "
        "carries the degree n, as the end tangent n(P_1 - P_0) does",
        model=_slope_model(factor=lambda n: 1)),
    Misconception(
        "the factor is n+1, the number of control points: it is the degree n, one less",
        model=_slope_model(factor=lambda n: n + 1)),
    Misconception(
        "the two terms are the wrong way round: B_{i,n} grows where B_{i-1,n-1} weighs "
        "more, so it is n (B_{i-1,n-1} - B_{i,n-1}), not the reverse",
        model=_slope_model(sign=-1.0)),
)


def _tangent_reference(points, lam):
    curve = course.bezier.BezierCurve(points)
    return (curve(lam), curve(lam, 1))


def _de_casteljau_cases(rng):
    triangle = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]])
    cases = [case(triangle, 0.5), case(triangle, 0.0), case(triangle, 1.0),
             case(np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]), 0.25)]
    for degree in (3, 5, 8):
        points = rng.uniform(-5, 5, size=(degree + 1, 3))
        cases.append(case(points, float(rng.uniform(0, 1))))
    return cases


def _tangent_model(factor=lambda n: n, end_formula=False):
    def point_and_tangent(points, lam):
        level = np.asarray(points, dtype=float)
        n = len(level) - 1
        first = level
        while len(level) > 2:
            level = (1 - lam) * level[:-1] + lam * level[1:]
        point = (1 - lam) * level[0] + lam * level[1]
        if end_formula:
            return (point, n * (first[1] - first[0]))
        return (point, factor(n) * (level[1] - level[0]))
    return point_and_tangent


def _tangent_compare(expected, got):
    if not isinstance(got, (tuple, list)) or len(got) != 2:
        return "expected a tuple (point, tangent) of two arrays"
    for name, e, g in zip(("point", "tangent"), expected, got):
        hint = compare.compare_values(e, g, reveal=True)
        if hint:
            return f"the {name}: {hint}"
    return None


teach(NOTEBOOK.function(
    "bezier-point-tangent", 3,
    name="point_and_tangent",
    reference=_tangent_reference,
    cases=_de_casteljau_cases,
    compare=_tangent_compare,
    forbidden=["course.bezier:BezierCurve"],
    hints=[
        "De Casteljau's construction gives more than the point: the last two points before "
        "the final cut already lie on the tangent line at P(λ)",
        "Stop one level early, at Q_0 and Q_1 (level n-1): P(λ) = (1-λ) Q_0 + λ Q_1 and "
        "P'(λ) = n (Q_1 - Q_0), n the degree",
    ],
    covers=("7.8.6", "7.0.3", "7.0.2"),
),
    Misconception(
        "the tangent lacks the degree: Q_1 - Q_0 of the last level only gives its "
        "direction; P'(λ) = n (Q_1 - Q_0)",
        model=_tangent_model(factor=lambda n: 1)),
    Misconception(
        "the degree was taken as the number of points: the factor is n = len(points) - 1",
        model=_tangent_model(factor=lambda n: n + 1)),
    Misconception(
        "n (P_1 - P_0) is the tangent at λ = 0 only (7.4.2); at other λ the tangent comes "
        "from the last level of the construction",
        model=_tangent_model(end_formula=True)),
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
