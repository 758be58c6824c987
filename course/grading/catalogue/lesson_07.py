"""Graded tries of lesson ``07-b-splines`` (sections 7.5, 7.5.1, eq. 7.16-7.17).

The student writes the two standard knot vectors, the Cox-de Boor recursion and a point
of a B-spline curve.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("07-b-splines", kind="lesson")

CLAMPED = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 4.0, 4.0]
LIBRARY = ["course.bspline:BSplineCurve", "course.bspline:cox_de_boor",
           "course.bspline:knot_vector"]


def _knot_cases(rng):
    return [case(4, 4, "open-uniform"), case(7, 4, "open-uniform"), case(7, 4, "uniform"),
            case(4, 2, "uniform"), case(6, 3, "open-uniform"), case(10, 5, "uniform"),
            case(3, 5, "open-uniform")]     # d = 5 > n+1 = 3 breaks 2 <= d <= n+1


NOTEBOOK.function(
    "lesson07-knots", 2, name="make_knots",
    reference=lambda n_control, order, kind: course.bspline.knot_vector(n_control, order, kind),
    cases=_knot_cases, forbidden=LIBRARY,
    hint="n+1+d knots. Uniform: 0, 1, ..., n+d. Open-uniform: d zeros, 1 ... n-d+1, then "
         "n-d+2 repeated d times; raise ValueError unless 2 <= d <= n+1",
    covers=("7.8.8", "7.0.4"),
)


def _basis_reference(i, order, knots, lam):
    n_control = len(knots) - order
    if order < 2 or n_control < order:
        # too few functions for a curve (the hat, the step): the exact Piecewise of eq. 7.17
        import sympy

        function = course.bspline.cox_de_boor(i, order, knots)
        return float(function.subs(sympy.Symbol("lambda"), sympy.nsimplify(lam)))
    curve = course.bspline.BSplineCurve(np.zeros((n_control, 2)), order=order,
                                        knots=np.asarray(knots, float))
    return float(curve.basis(lam)[i])


def _basis_cases(rng):
    cases = [case(0, 2, [0.0, 1.0, 2.0], 0.5),            # the hat
             case(0, 1, [0.0, 1.0, 2.0, 3.0], 0.5),        # order 1: a step
             case(1, 3, [0, 0, 0, 1, 2, 2, 2], 1.0),
             case(0, 4, CLAMPED, 0.0),
             case(3, 4, CLAMPED, 1.0),                     # an interior knot: counted once
             case(6, 4, CLAMPED, 4.0)]                     # the domain's end: closed
    for order in (3, 4):
        knots = np.concatenate([np.zeros(order), np.sort(rng.uniform(0, 5, 3)),
                                np.full(order, 5.0)]).tolist()
        cases.append(case(int(rng.integers(0, len(knots) - order)), order, knots,
                          float(rng.uniform(0, 5))))
    return cases


NOTEBOOK.function(
    "lesson07-cox-de-boor", 3, name="basis_value",
    reference=_basis_reference, cases=_basis_cases, forbidden=LIBRARY,
    hint="Order 1 is 1 on the half-open span [lam_i, lam_(i+1)), and on the last span of "
         "positive width also at its right end; drop a term whose denominator is 0",
    covers=("7.8.8", "7.8.3", "7.0.4"),
)


def _point_cases(rng):
    P = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 2.0], [3.0, 0.0], [4.0, 1.0], [5.0, 0.0],
                  [6.0, 1.0]])
    cases = [case(P, 4, CLAMPED, 0.0), case(P, 4, CLAMPED, 4.0), case(P, 4, CLAMPED, 1.5),
             case(P[:3], 3, [0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 0.5)]   # a Bézier curve
    points = rng.uniform(-4, 4, (6, 3))
    knots = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]
    cases.append(case(points, 3, knots, float(rng.uniform(2, 6))))
    return cases


NOTEBOOK.function(
    "lesson07-curve-point", 2, name="curve_point",
    reference=lambda points, order, knots, lam: course.bspline.BSplineCurve(
        points, order=order, knots=np.asarray(knots, float))(lam),
    cases=_point_cases, forbidden=LIBRARY,
    hint="Eq. 7.16: sum P_i B_(i,d)(lam) over the control points, with your basis_value",
    covers=("7.8.8", "7.0.4"),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson07-cox-de-boor": """\
def basis_value(i, order, knots, lam):
    t = np.asarray(knots, dtype=float)
    if order == 1:
        last = max(j for j in range(len(t) - 1) if t[j] < t[j + 1])   # last span of width > 0
        if t[i] <= lam < t[i + 1] or (i == last and lam == t[i + 1]):
            return 1.0
        return 0.0
    value = 0.0
    if t[i + order - 1] > t[i]:                    # 0/0 terms are dropped
        value += (lam - t[i]) / (t[i + order - 1] - t[i]) * basis_value(i, order - 1, t, lam)
    if t[i + order] > t[i + 1]:
        value += ((t[i + order] - lam) / (t[i + order] - t[i + 1])
                  * basis_value(i + 1, order - 1, t, lam))
    return value
""",
    "lesson07-knots": """\
def make_knots(n_control, order, kind):
    n, d = n_control - 1, order
    if not 2 <= d <= n + 1:
        raise ValueError(f"order d={d} needs 2 <= d <= n+1 = {n + 1}")
    if kind == "uniform":
        return np.arange(n + d + 1, dtype=float)
    inner = np.arange(1, n - d + 2, dtype=float)
    return np.concatenate([np.zeros(d), inner, np.full(d, n - d + 2.0)])
""",
    "lesson07-curve-point": """\
def curve_point(points, order, knots, lam):
    points = np.asarray(points, dtype=float)
    weights = [basis_value(i, order, knots, lam) for i in range(len(points))]
    return np.array(weights) @ points             # eq. 7.16
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
