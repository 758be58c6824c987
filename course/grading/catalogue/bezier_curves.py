"""Items of ``04-bezier-curves.ipynb`` (sections 7.4, 7.4.1, 7.4.2, eq. 7.11-7.14)."""

from math import comb

import numpy as np

import course
from course.grading import compare
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, includes, item_of, lacks, teach

NOTEBOOK = Notebook("04-bezier-curves")

NOTEBOOK.expression(
    "bezier-bernstein-1-3", 1,
    expected=lambda: course.bezier.bernstein(1, 3),
    forbidden=["course.bezier:bernstein", "course.bezier:bernstein_recursive"],
    hints=[
        "B_{1,3} is one of the Bernstein polynomials of degree 3 (eq. 7.12)",
        "Eq. 7.12 with n = 3 and i = 1: work out the binomial of eq. 7.13 and which power "
        "goes with λ and which with 1-λ",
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
        "Differentiate eq. 7.11 at λ = 0 and at λ = 1: only two Bernstein polynomials have "
        "a non-zero slope at each end, and the factor in front is the degree (one less "
        "than the number of points)",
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
         "$P(\\lambda) = \\sum_i P_i \\, BZ_{i,n}(\\lambda)$ over $0 \\le \\lambda \\le 1$ with "
         "the Bernstein polynomials and their "
         "binomial (eq. 7.11-7.13); an approximating curve"),
        ("properties", 1.5,
         "the properties of 7.4.2, each with a reason or a use: degree $n$ (at most $n$ when "
         "points repeat), the end points, the end tangents $n(P_1 - P_0)$ and "
         "$n(P_n - P_{n-1})$, the convex hull (weights ≥ 0 summing to 1)"),
        ("limits", 0.5,
         "a drawback: the degree grows with the number of points, or every point moves the"
         " whole curve"),
    ],
    covers=("7.8.6", "7.0.3"),
)


def _no_binomial_matrix():
    import sympy

    lam = sympy.Symbol("lambda")
    return sympy.Matrix(4, 4, lambda r, i: sympy.expand(
        lam**i * (1 - lam) ** (3 - i)).coeff(lam, 3 - r))


def _bernstein_expr(i, n, binomial=True):
    import sympy

    lam = sympy.Symbol("lambda")
    return (comb(n, i) if binomial else 1) * lam**i * (1 - lam) ** (n - i)


teach(item_of(NOTEBOOK, "bezier-bernstein-1-3"),
      Misconception("the powers are the wrong way round: that is B_{2,3}; B_{i,n} has λ to the "
                    "power i and (1-λ) to the power n-i",
                    model=lambda: _bernstein_expr(2, 3)),
      Misconception("the binomial C(3, 1) of eq. 7.13 is missing: without it the four cubics "
                    "do not add up to 1",
                    model=lambda: _bernstein_expr(1, 3, binomial=False)),
      Misconception("the powers add up to 2, not 3: B_{1,3} belongs to a cubic, so λ^i and "
                    "(1-λ)^(n-i) have n = 3 between them",
                    when=lambda got: _degree(got) == 2))


def _degree(expr):
    import sympy

    return sympy.Poly(sympy.expand(expr), sympy.Symbol("lambda")).degree()

teach(item_of(NOTEBOOK, "bezier-matrix"),
      Misconception("the binomials C(3, i) are missing: each column holds the expanded C(3, i) "
                    "λ^i (1-λ)^(3-i), not λ^i (1-λ)^(3-i)",
                    model=_no_binomial_matrix),
      Misconception("the rows are in increasing powers: the matrix multiplies [λ³ λ² λ 1], so "
                    "its first row holds the λ³ coefficients",
                    model=lambda: course.bezier.bezier_matrix(3)[::-1, :]),
      Misconception("every sign is flipped: expand (1-λ)^(3-i) carefully, (1-λ)³ = 1 - 3λ + "
                    "3λ² - λ³",
                    model=lambda: -course.bezier.bezier_matrix(3)))


def _end_tangents_model(mistake):
    def tangents(points):
        p = np.asarray(points, dtype=float)
        n = len(p) - 1
        if mistake == "no-degree":
            return np.array([p[1] - p[0], p[-1] - p[-2]])
        if mistake == "reversed":
            return np.array([n * (p[0] - p[1]), n * (p[-2] - p[-1])])
        return np.array([p[-1] - p[0], p[-1] - p[0]])
    return tangents


teach(item_of(NOTEBOOK, "bezier-end-tangents"),
      Misconception("the factor n is missing: the first leg P_1 - P_0 gives the direction, "
                    "the derivative of eq. 7.11 is n times it",
                    model=_end_tangents_model("no-degree")),
      Misconception("the tangents point backwards: P'(0) points from P_0 towards P_1, and P'(1)"
                    " from P_{n-1} towards P_n",
                    model=_end_tangents_model("reversed")),
      Misconception("the chord P_n - P_0 is not a tangent: the end tangents lie along the first"
                    " and the last leg of the control graph",
                    model=_end_tangents_model("chord")))

teach(item_of(NOTEBOOK, "bezier-properties"),
      Misconception("a Bézier curve is approximating: it touches its first and last control "
                    "point only, not the inner ones",
                    when=includes(PROPERTY_OPTIONS[2])),
      Misconception("every Bernstein polynomial is non-zero on all of 0 < λ < 1: moving one "
                    "control point moves the whole curve (no local control)",
                    when=includes(PROPERTY_OPTIONS[5])),
      Misconception("the Bernstein weights are ≥ 0 and sum to 1, so every point of the curve "
                    "is a convex combination of the control points",
                    when=lacks(PROPERTY_OPTIONS[4])),
      Misconception("'for every Bézier curve' includes repeated control points: with P_0 = P_1"
                    " the first leg has no direction, and points evenly on a line give a lower "
                    "degree",
                    when=lambda got: includes(PROPERTY_OPTIONS[0])(got)
                    or includes(PROPERTY_OPTIONS[3])(got)),
      Misconception("eq. 7.11 at λ = 0 and λ = 1 gives P_0 and P_n: those two it always "
                    "passes through",
                    when=lacks(PROPERTY_OPTIONS[1])))


def _split_model(mistake):
    def split(points, lam):
        levels = [np.asarray(points, dtype=float)]
        while len(levels[-1]) > 1:
            levels.append((1 - lam) * levels[-1][:-1] + lam * levels[-1][1:])
        left = np.array([level[0] for level in levels])
        right = np.array([level[-1] for level in reversed(levels)])
        if mistake == "not-reversed":
            return (left, right[::-1])
        return (right, left)
    return split


teach(item_of(NOTEBOOK, "bezier-split"),
      Misconception("the right half's points run backwards: read the last point of every "
                    "level from P(λ) up to P_n, so that the right curve starts at P(λ)",
                    model=_split_model("not-reversed")),
      Misconception("the halves are exchanged: the left curve runs over 0 ... λ and starts at "
                    "P_0, the right one over λ ... 1 and ends at P_n",
                    model=_split_model("swapped")),
      Misconception("the two halves are two curves: return them as a tuple (left points, right"
                    " points), each of shape (n+1, dim)",
                    when=lambda got: isinstance(got, np.ndarray)))


#: The Bézier explorer's task: a curve from P_0 to P_4 (kept fixed) through TARGET at λ = ½.
THROUGH_START = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.0]]
TARGET = (3.0, 3.0)
#: Within 0.05 of TARGET (under 1 % of the curve's size, a pixel or two on screen).
TARGET_TOLERANCE = 0.05


def _through_points(state):
    points = np.asarray(state["points"] if isinstance(state, dict) else state, dtype=float)
    if points.ndim != 2 or points.shape[1] != 2 or len(points) < 2:
        raise ValueError(f"expected control points as rows (x, y), got shape {points.shape}")
    return points


def _ends_kept(state):
    points = _through_points(state)
    return bool(np.allclose(points[0], THROUGH_START[0]) and
                np.allclose(points[-1], THROUGH_START[-1]))


def _miss(state):
    points = _through_points(state)
    return float(np.linalg.norm(course.bezier.BezierCurve(points)(0.5) - TARGET))


def _validate_through(state):
    if not _ends_kept(state):
        return "P_0 and the last control point must stay where they started"
    miss = _miss(state)
    if miss > TARGET_TOLERANCE:
        return f"P(½) is {miss:.2f} away from the target"
    return None


def _control_point_on_target(state):
    points = _through_points(state)
    return bool(np.any(np.linalg.norm(points[1:-1] - TARGET, axis=1) < TARGET_TOLERANCE))


def _passes_elsewhere(state):
    curve = course.bezier.BezierCurve(_through_points(state))
    samples = curve(np.linspace(0.0, 1.0, 401))
    return bool(np.min(np.linalg.norm(samples - TARGET, axis=1)) <= TARGET_TOLERANCE)


teach(NOTEBOOK.explorer(
    "bezier-through-point-explorer", 2,
    validate=_validate_through,
    hints=[
        "P(½) is a weighted average of all the control points; the inner ones weigh most",
        "At λ = ½ the weights are C(n, i)/2^n: moving P_i by a vector moves P(½) by C(n, i)/2^n "
        "times that vector, so the middle point moves it most",
    ],
    covers=("7.8.6", "7.0.3"),
),
    Misconception("an inner control point was put on the target: a Bézier curve does not pass "
                  "through its inner control points, it is only pulled towards them",
                  when=lambda s: _ends_kept(s) and _control_point_on_target(s)
                  and _miss(s) > TARGET_TOLERANCE),
    Misconception("the curve passes through the target, but at another λ: the task asks for "
                  "P(½) itself",
                  when=lambda s: _ends_kept(s) and _passes_elsewhere(s)
                  and _miss(s) > TARGET_TOLERANCE),
    Misconception("an end point was moved: the curve must still start at P_0 and end at the "
                  "last control point where they were, only the inner points may move",
                  when=lambda s: not _ends_kept(s)),
)
