"""Graded tries of lesson ``08-b-spline-properties`` (section 7.5.2).

The student turns properties (a)-(d) into small functions: the continuity at a knot, the
control points that shape one section, and the counts of a B-spline curve.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("08-b-spline-properties", kind="lesson")


def _continuity(order, knots, knot):
    knots = [float(k) for k in knots]
    n_control = len(knots) - order
    lo, hi = knots[order - 1], knots[n_control]
    if not lo < knot < hi:
        raise ValueError("knot: the continuity rule is for a knot inside the domain "
                         "(lambda_(d-1), lambda_(n+1))")
    multiplicity = knots.count(float(knot))
    if multiplicity == 0:
        raise ValueError("knot: not in the knot vector")
    return order - 1 - multiplicity


def _continuity_cases(rng):
    clamped = [0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 4]
    cases = [case(4, clamped, 1.0), case(4, clamped, 2.0), case(4, clamped, 3.0),
             case(3, [0, 0, 0, 1, 1, 2, 2, 2], 1.0), case(2, [0, 0, 1, 2, 2], 1.0),
             case(5, [0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 2], 1.0),
             case(4, clamped, 0.0),                    # an end knot: not interior
             case(4, clamped, 1.5),                    # not a knot at all
             case(4, [0, 1, 2, 3, 3, 3, 4, 5, 6, 7], 3.0)]   # uniform, with a triple knot
    return cases


NOTEBOOK.function(
    "lesson08-continuity", 2, name="continuity_at_knot",
    reference=_continuity, cases=_continuity_cases,
    forbidden=["course.bspline:BSplineCurve"],
    hints=["Each copy of a knot takes away one order of smoothness. First find how many "
           "times the knot occurs and whether it lies strictly inside the domain",
           "m = the number of copies; C^(d-1-m), where -1 means the curve may fall apart; "
           "the domain is (knots[d-1], knots[n+1]) with n+1 = len(knots) - d; raise "
           "ValueError outside it or when the value is not a knot"],
    covers=("7.8.8", "7.0.4"),
)


def _shaping(span, order, n_control):
    if not order - 1 <= span <= n_control - 1:
        raise ValueError("span: the domain's spans are d-1 ... n")
    return list(range(span - order + 1, span + 1))


NOTEBOOK.function(
    "lesson08-section-controls", 2, name="shaping_points",
    reference=_shaping,
    cases=lambda rng: [case(3, 4, 7), case(6, 4, 7), case(4, 4, 7), case(1, 2, 5),
                       case(2, 3, 3), case(2, 4, 7), case(7, 4, 7)],
    hints=["Property (c): which blending functions are non-zero on one span? Each B_(i,d) "
           "lives on the d spans from lambda_i to lambda_(i+d)",
           "On span j only B_(j-d+1,d) ... B_(j,d) are non-zero; the domain's spans are "
           "d-1 ... n, and a span outside them is a ValueError"],
    covers=("7.8.8", "7.0.4"),
)


def _counts(n_control, order):
    curve = course.bspline.BSplineCurve(np.zeros((n_control, 2)), order=order)
    return (len(curve.control_points), len(curve.knots), curve.degree, order - 2,
            len(curve.spans))


NOTEBOOK.function(
    "lesson08-counts", 2, name="bspline_counts",
    reference=_counts,
    cases=lambda rng: [case(4, 4), case(7, 4), case(7, 2), case(10, 3), case(6, 6),
                       case(3, 5)],
    forbidden=["course.bspline:BSplineCurve", "course.bspline:knot_vector"],
    hints=["Count from the definitions: one blending function per control point, the knot "
           "vector of eq. 7.17, the degree of a piece of order d, property (a) at a simple "
           "knot, and the spans between distinct knots of the clamped vector",
           "(blending functions, knots, degree, continuity at simple knots, non-empty spans "
           "of an open-uniform curve): n+1, n+1+d, d-1, d-2, n-d+2; raise ValueError unless "
           "2 <= d <= n+1"],
    covers=("7.8.8", "7.0.4"),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson08-continuity": """\
def continuity_at_knot(order, knots, knot):
    knots = [float(k) for k in knots]
    n_plus_1 = len(knots) - order                      # number of control points
    if not knots[order - 1] < knot < knots[n_plus_1]:
        raise ValueError("knot must lie inside the domain")
    m = knots.count(float(knot))
    if m == 0:
        raise ValueError("knot is not in the knot vector")
    return order - 1 - m                               # C^(d-1-m); -1: may fall apart
""",
    "lesson08-counts": """\
def bspline_counts(n_control, order):
    n, d = n_control - 1, order
    if not 2 <= d <= n + 1:
        raise ValueError(f"order d={d} needs 2 <= d <= n+1 = {n + 1}")
    return (n + 1, n + 1 + d, d - 1, d - 2, n - d + 2)
""",
    "lesson08-section-controls": """\
def shaping_points(span, order, n_control):
    if not order - 1 <= span <= n_control - 1:
        raise ValueError("the domain's spans are d-1 ... n")
    return list(range(span - order + 1, span + 1))
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
