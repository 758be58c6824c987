"""Graded tries of lesson ``11-bspline-algorithms`` (beyond the chapter: eq. 7.16-7.17).

The student writes de Boor's algorithm for one point of a B-spline, Boehm's single knot
insertion (the new control points and knots) and the least-squares control points of a fit
by the normal equations. The references are :mod:`course.bspline`,
:mod:`course.bspline_algorithms` and :mod:`course.fitting`.

The item ids keep the ``lesson10-`` prefix of the lesson they were written for (lesson 10,
before it was split into lessons 11 and 12): an id names an item, not a place in the course,
so marks stored under it and lessons saved with it keep matching.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("11-bspline-algorithms", kind="lesson")

CLAMPED = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 4.0, 4.0]
LIBRARY = ["course.bspline:BSplineCurve", "course.bspline:cox_de_boor",
           "course.bspline_algorithms:de_boor",
           "course.bspline_algorithms:de_boor_levels", "course.bspline_algorithms:blossom",
           "course.bspline_algorithms:insert_knot", "course.bspline_algorithms:refine_knots",
           "course.bspline_algorithms:derive_knot_insertion", "course.nurbs:arc",
           "course.nurbs:circle", "course.nurbs:NURBSCurve",
           "course.nurbs:RationalBezierCurve", "course.nurbs:circular_arc_symbolic"]

P7 = [[0.0, 0.0], [1.0, 2.0], [2.0, 2.0], [3.0, 0.0], [4.0, 1.0], [5.0, 0.0], [6.0, 1.0]]


def _point(points, order, knots, lam):
    return course.bspline.BSplineCurve(np.asarray(points, float), order=order,
                                       knots=np.asarray(knots, float))(lam)


def _point_cases(rng):
    cases = [case(P7, 4, CLAMPED, 1.5), case(P7, 4, CLAMPED, 0.0),
             case(P7, 4, CLAMPED, 4.0),                                   # the domain's end
             case(P7, 4, CLAMPED, 2.0),                                   # on a knot
             case(P7[:3], 3, [0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 0.25),       # a Bézier curve
             case(P7[:5], 2, [0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0], 2.5)]   # a polygon
    points = rng.uniform(-4, 4, (6, 3)).tolist()
    cases.append(case(points, 3, [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0],
                      float(rng.uniform(2, 6))))                          # uniform, in 3-D
    return cases


NOTEBOOK.function(
    "lesson10-de-boor", 3, name="de_boor_point",
    reference=_point, cases=_point_cases, forbidden=LIBRARY,
    hints=[
        "Find the span j with lambda_j <= lambda < lambda_(j+1) (the last span of the domain "
        "also holds its right end); only P_(j-d+1) ... P_j act there. Then d-1 levels of "
        "convex combinations of neighbours leave one point",
        "Level r: P_i = (1 - a) P_(i-1) + a P_i with a = (lam - lambda_i) / "
        "(lambda_(i+d-r) - lambda_i), for i from j down to j-d+1+r (right to left, in place)",
    ],
    covers=("7.8.8", "7.0.4"),
)


def _insert(points, order, knots, u):
    new_points, new_knots = course.bspline_algorithms.insert_knot(points, order, knots, u)
    return new_points, new_knots


def _insert_cases(rng):
    segment = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    single = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    seven = rng.uniform(-3, 3, (7, 2))
    cases = [case(segment, 4, single, 0.5),                             # the lesson's by hand
             case(seven, 4, CLAMPED, 1.5), case(seven, 4, CLAMPED, 0.25),
             case(seven, 4, CLAMPED, 2.0),                              # an existing knot
             case(seven[:4], 3, [0.0, 0.0, 0.0, 1.0, 3.0, 3.0, 3.0], 2.0),  # unequal spans
             case(seven[:3], 2, [0.0, 0.0, 1.0, 2.0, 2.0], 1.5)]        # a polygon: p = 1
    knots = np.concatenate([np.zeros(4), np.sort(rng.uniform(0.5, 4.5, 3)), np.full(4, 5.0)])
    cases.append(case(rng.uniform(-3, 3, (7, 3)), 4, knots.tolist(),
                      float(rng.uniform(0.1, 4.9))))
    return cases


NOTEBOOK.function(
    "lesson10-insert-knot", 3, name="insert_knot_points",
    reference=_insert, cases=_insert_cases, forbidden=LIBRARY,
    hints=[
        "The new curve has one more control point and one more knot. Find the span k of u "
        "first; far from it the old points are kept, next to it p = d-1 points are new",
        "k with lambda_k <= u < lambda_(k+1); Q_i = P_i for i <= k-p, Q_i = P_(i-1) for "
        "i >= k+1, and Q_i = a_i P_i + (1 - a_i) P_(i-1) with a_i = (u - lambda_i) / "
        "(lambda_(i+p) - lambda_i) in between; the new knots are the old ones with u sorted "
        "in",
    ],
    covers=("7.8.8", "7.0.4"),
)


def _least_squares(data, u, order, knots):
    """The control points minimising sum_k |P(u_k) - D_k|^2, by an orthogonal solver."""
    data, u, knots = (np.asarray(v, dtype=float) for v in (data, u, knots))
    n_control = len(knots) - order
    first, values = course.fitting.collocation(order, knots, u)
    matrix = np.zeros((len(u), n_control))
    for row, (start, value) in enumerate(zip(first, values)):
        matrix[row, start:start + order] = value
    return np.linalg.lstsq(matrix, data, rcond=None)[0]


def _least_squares_cases(rng):
    def clamped(inner):
        return [0.0] * 4 + list(inner) + [1.0] * 4

    line = np.linspace(0, 1, 9)
    cases = [
        # data on a cubic B-spline: the fit gives its control points back
        case(course.bspline.BSplineCurve(np.array([[0, 0], [1, 2], [2, -1], [3, 1], [4, 0]],
                                                  float), order=4,
                                         knots=clamped([0.5]))(line).tolist(),
             line.tolist(), 4, clamped([0.5])),
        # as many control points as data points: the interpolant
        case([[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]], [0.0, 0.2, 0.5, 0.8, 1.0], 4,
             clamped([0.5])),
        # order 2 on a noisy line, in 3-D
        case(np.column_stack([line, 2 * line, np.sin(7 * line) / 10]).tolist(),
             line.tolist(), 2, [0.0, 0.0, 0.25, 0.5, 0.75, 1.0, 1.0]),
    ]
    u = np.sort(np.concatenate([[0.0, 1.0], rng.uniform(0, 1, 28)]))
    data = np.column_stack([u, np.sin(5 * u)]) + rng.normal(scale=0.02, size=(30, 2))
    cases.append(case(data.tolist(), u.tolist(), 4, clamped([0.3, 0.6])))
    return cases


NOTEBOOK.function(
    "lesson10-least-squares", 3, name="least_squares_points",
    reference=_least_squares, cases=_least_squares_cases,
    # The normal equations square the condition number of the collocation matrix (below
    # 10 for these cases): about 1e2 eps = 2e-14 apart from lstsq, inside the default rtol.
    forbidden=["course.fitting:fit_bspline", "course.fitting:interpolate_bspline",
               "course.fitting:normal_equations", "course.fitting:solve_banded_spd",
               "course.fitting:solve_banded_collocation"],
    hints=[
        "Stack the equations P(u_k) = sum_i B_i(u_k) P_i into N P = D, with N[k, i] = "
        "B_i(u_k); the sum of squares |N P - D|^2 is smallest where its gradient is 0",
        "N^T N P = N^T D (the normal equations): solve them with np.linalg.solve. Column i "
        "of N is the x coordinate of the B-spline whose control points are all (0, 0) but "
        "P_i = (1, 0)",
    ],
    covers=("7.8.8", "7.0.4"),
)

#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson10-de-boor": """\
def de_boor_point(points, order, knots, lam):
    points, knots = np.asarray(points, dtype=float), np.asarray(knots, dtype=float)
    j = min(np.searchsorted(knots, lam, side="right") - 1, len(points) - 1)
    work = [points[i] for i in range(j - order + 1, j + 1)]
    for r in range(1, order):
        for i in range(j, j - order + r, -1):  # right to left, in place
            a = (lam - knots[i]) / (knots[i + order - r] - knots[i])
            k = i - (j - order + 1)
            work[k] = (1 - a) * work[k - 1] + a * work[k]
    return work[-1]
""",
    "lesson10-insert-knot": """\
def insert_knot_points(points, order, knots, u):
    P = np.asarray(points, dtype=float)
    knots = np.asarray(knots, dtype=float)
    p = order - 1
    k = int(np.searchsorted(knots, u, side="right")) - 1     # lambda_k <= u < lambda_(k+1)
    k = min(k, len(P) - 1)                                   # u at the domain's right end
    Q = [P[i] for i in range(k - p + 1)]                     # unchanged before the span
    for i in range(k - p + 1, k + 1):                        # the p new points
        alpha = (u - knots[i]) / (knots[i + p] - knots[i])
        Q.append(alpha * P[i] + (1 - alpha) * P[i - 1])
    Q.extend(P[k:])                                          # unchanged after it
    return np.array(Q), np.insert(knots, k + 1, u)
""",
    "lesson10-least-squares": """\
from course.bspline import BSplineCurve


def least_squares_points(data, u, order, knots):
    data, u = np.asarray(data, dtype=float), np.asarray(u, dtype=float)
    n_control = len(knots) - order
    N = np.zeros((len(u), n_control))
    for i in range(n_control):             # column i: the blending function B_i at every u_k
        unit = np.zeros((n_control, 2))
        unit[i, 0] = 1.0
        N[:, i] = BSplineCurve(unit, order=order, knots=knots)(u)[:, 0]
    return np.linalg.solve(N.T @ N, N.T @ data)    # the normal equations
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
