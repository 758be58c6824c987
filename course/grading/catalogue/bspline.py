"""Items of ``06-bsplines.ipynb`` (sections 7.5, 7.5.1, 7.5.2, eq. 7.16-7.17)."""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("06-bsplines")

#: The clamped cubic knots of PITFALLS' worked example: 7 control points, order 4.
CLAMPED = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 4.0, 4.0]


def _curve(n_control, order, knots="open-uniform"):
    knots = knots if isinstance(knots, str) else np.asarray(knots, dtype=float)
    return course.bspline.BSplineCurve(np.zeros((n_control, 2)), order=order, knots=knots)


def _basis_reference(i, order, knots, lam):
    return float(_curve(len(knots) - order, order, knots).basis(lam)[i])


def _basis_cases(rng):
    cases = [
        case(0, 4, CLAMPED, 0.0),          # the domain's start: B_0 = 1
        case(3, 4, CLAMPED, 1.0),          # an interior knot: the closed base case counts twice
        case(6, 4, CLAMPED, 4.0),          # the domain's end: the last span is closed
        case(2, 2, [0.0, 1.0, 2.0, 3.0, 4.0, 5.0], 2.5),
    ]
    for order in (3, 4, 5):
        knots = np.concatenate([np.zeros(order), np.sort(rng.uniform(0, 5, 3)),
                                np.full(order, 5.0)]).tolist()
        i = int(rng.integers(0, len(knots) - order))
        cases.append(case(i, order, knots, float(rng.uniform(0, 5))))
    return cases


NOTEBOOK.function(
    "bspline-cox-de-boor", 3,
    name="cox_de_boor_value",
    reference=_basis_reference,
    cases=_basis_cases,
    forbidden=["course.bspline:cox_de_boor", "course.bspline:BSplineCurve"],
    hints=[
        "The recursion starts from indicator functions of the knot spans; take care at the"
        " right end of the domain",
        "Order 1: 1 on λ_i <= λ < λ_{i+1}, and also at λ = the last knot for the last span"
        " of positive width; a term whose denominator λ_{i+d-1} - λ_i (or λ_{i+d} - "
        "λ_{i+1}) is 0 counts as 0 (eq. 7.17)",
    ],
    covers=("7.8.8", "7.8.3", "7.0.4"),
)


def _knot_cases(rng):
    return [case(2, 2), case(4, 4), case(7, 4), case(6, 3), case(5, 2), case(10, 5),
            case(3, 5)]   # order d = 5 > n+1 = 3 breaks the rule 2 <= d <= n+1


NOTEBOOK.function(
    "bspline-knot-vector", 2,
    name="open_uniform_knots",
    reference=lambda n_control, order: course.bspline.knot_vector(n_control, order),
    cases=_knot_cases,
    forbidden=["course.bspline:knot_vector", "course.bspline:BSplineCurve"],
    hints=[
        "An open-uniform knot vector repeats its end knots so that the curve reaches its "
        "end points",
        "n+1+d knots: d zeros, then 1, 2, ..., and d copies of the last value n - d + 2",
    ],
    covers=("7.8.8", "7.0.4"),
)


def _domain_cases(rng):
    return [case(CLAMPED, 4), case([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0], 3),
            case([0.0, 0.0, 1.0, 2.0, 2.0], 2), case([0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 3),
            case([0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0], 4)]


NOTEBOOK.function(
    "bspline-domain", 2,
    name="bspline_domain",
    reference=lambda knots, order: _curve(len(knots) - order, order, knots).domain,
    cases=_domain_cases,
    forbidden=["course.bspline:BSplineCurve"],
    hints=[
        "Only part of the knot range has a full set of d blending functions",
        "With n+1 control points and order d the domain runs from λ_{d-1} to λ_{n+1}",
    ],
    covers=("7.8.8", "7.0.4"),
)


def _point_cases(rng):
    square = np.array([[0.0, 0.0], [0.0, 2.0], [2.0, 2.0], [2.0, 0.0]])
    cases = [case(square, 4, [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0], 0.5),
             case(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]), 2,
                  [0.0, 0.0, 1.0, 2.0, 2.0], 1.0),
             case(np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [2.0, 2.0, 1.0],
                            [3.0, 0.0, 1.0], [4.0, 1.0, 0.0], [5.0, 0.0, 2.0],
                            [6.0, 1.0, 1.0]]), 4, CLAMPED, 4.0)]
    for n_points, order in ((6, 3), (8, 4), (9, 5)):
        points = rng.uniform(-5, 5, size=(n_points, 3))
        knots = course.bspline.knot_vector(n_points, order, "uniform").tolist()
        low, high = knots[order - 1], knots[n_points]
        cases.append(case(points, order, knots, float(rng.uniform(low, high))))
    return cases


NOTEBOOK.function(
    "bspline-curve-point", 3,
    name="bspline_point",
    reference=lambda points, order, knots, lam: course.bspline.BSplineCurve(
        points, order=order, knots=np.asarray(knots, dtype=float))(lam),
    cases=_point_cases,
    forbidden=["course.bspline:BSplineCurve", "course.bspline:cox_de_boor"],
    hints=[
        "A point is the blend of all control points with B-spline weights of one order "
        "(eq. 7.16)",
        "P(λ) = Σ_i P_i B_{i,d}(λ) with your Cox-de Boor values on the given knots; at the"
        " domain's right end use the closed last span",
    ],
    covers=("7.8.8", "7.0.4", "7.0.2"),
)


def _counts():
    curve = _curve(7, 4)
    return (curve.degree, curve.order - 2, len(curve.control_points), curve.order,
            max(len(curve.segments_affected_by(i)) for i in range(7)), len(curve.knots))


NOTEBOOK.value(
    "bspline-property-counts", 3,
    expected=_counts,
    hints=[
        "Read properties (a)-(d) of 7.5.2 for n+1 = 7 points and order d = 4",
        "Degree d-1, continuity C^{d-2}, one blending function per control point, d points"
        " per section, at most d sections per point, and n+1+d knots",
    ],
    covers=("7.8.8", "7.0.4"),
)


def _affected_cases(rng):
    return [case(0, 7, 4), case(6, 7, 4), case(3, 7, 4), case(2, 5, 2), case(4, 10, 3),
            case(5, 6, 6)]


NOTEBOOK.function(
    "bspline-sections-affected", 2,
    name="sections_affected",
    reference=lambda i, n_control, order: _curve(n_control, order).segments_affected_by(i),
    cases=_affected_cases,
    forbidden=["course.bspline:BSplineCurve"],
    hints=[
        "B_{i,d} is non-zero on d consecutive knot spans only",
        "Take the spans [λ_k, λ_{k+1}) for k = i ... i+d-1, keep those of positive width "
        "inside the domain, and number them as sections from the start of the domain",
    ],
    covers=("7.8.8", "7.0.4"),
)

SPECIAL_OPTIONS = ("the Bézier curve of the same control points",
                   "the natural spline through the same points",
                   "the control graph itself",
                   "a curve of degree n+1")

NOTEBOOK.choice(
    "bspline-bezier-case", 1,
    answer=SPECIAL_OPTIONS[0],
    options=SPECIAL_OPTIONS,
    hints=[
        "What happens when the order is as large as it can be, d = n+1?",
        "Try it: compare BSplineCurve(P, order=len(P)) with BezierCurve(P)",
    ],
    covers=("7.8.8", "7.0.3", "7.0.4"),
)

ENDPOINT_OPTIONS = ("P_0", "P_1", "P_5", "P_6", "none of them", "all of them")

NOTEBOOK.choice(
    "bspline-endpoints", 1,
    answer={"P_0", "P_6"},
    options=ENDPOINT_OPTIONS,
    hints=[
        "Which blending functions are non-zero at the two ends of the domain?",
        "With open-uniform knots only B_{0,d} is non-zero (and equals 1) at the start and "
        "only B_{n,d} at the end",
    ],
    covers=("7.8.8", "7.0.2", "7.0.4"),
)

NOTEBOOK.manual(
    "bspline-explain", 3,
    rubric=[
        ("definition", 1,
         "P(λ) = Σ P_i B_{i,d}(λ) on a non-decreasing knot vector, order d, the Cox-de "
         "Boor recursion (eq. 7.16, 7.17) and the domain λ_{d-1} ... λ_{n+1}"),
        ("properties", 1.5,
         "the four properties of 7.5.2 (degree d-1 and C^{d-2}, one function per control "
         "point, d points per section, at most d sections per point) with why each is "
         "useful"),
        ("bezier-drawbacks", 0.5,
         "the two Bézier drawbacks it removes: the degree tied to the number of points and"
         " the global influence of each point"),
    ],
    covers=("7.8.8", "7.0.4"),
)
