"""Graded tries of lesson ``12-nurbs-and-conics`` (beyond the chapter: eq. 7.11, 7.16-7.17).

The student evaluates a NURBS point through homogeneous coordinates, writes the control
points and weights of a circular arc as a rational quadratic, and derives the tangent at the
start of a rational Bézier curve by the quotient rule. The reference is :mod:`course.nurbs`.

The item ids keep the ``lesson10-`` prefix of the lesson they were written for (lesson 10,
before it was split into lessons 11 and 12): an id names an item, not a place in the course,
so marks stored under it and lessons saved with it keep matching.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("12-nurbs-and-conics", kind="lesson")

#: What the tries must not call: the rational curves and the conics of the library.
RATIONAL = ["course.nurbs:arc", "course.nurbs:circle", "course.nurbs:ellipse",
            "course.nurbs:NURBSCurve", "course.nurbs:RationalBezierCurve",
            "course.nurbs:rational_basis", "course.nurbs:circular_arc_symbolic"]

QUARTER = [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]


def _nurbs_point(points, weights, order, knots, lam):
    weights = np.asarray(weights, dtype=float)
    if np.any(weights <= 0):
        raise ValueError("weights: every weight of a NURBS curve must be positive")
    curve = course.nurbs.NURBSCurve(np.asarray(points, float), weights, order=order,
                                    knots=np.asarray(knots, float))
    return curve(lam)


def _nurbs_point_cases(rng):
    bezier3 = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]
    seven = [[0.0, 0.0], [1.0, 2.0], [2.0, 2.0], [3.0, 0.0], [4.0, 1.0], [5.0, 0.0], [6.0, 1.0]]
    clamped = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 4.0, 4.0]
    cases = [case(QUARTER, [1.0, np.sqrt(2) / 2, 1.0], 3, bezier3, 0.5),   # on the circle
             case(QUARTER, [1.0, 4.0, 1.0], 3, bezier3, 0.25),
             case(QUARTER, [2.0, 2.0, 2.0], 3, bezier3, 0.7),               # equal weights
             case(seven, [1.0, 0.5, 2.0, 1.0, 3.0, 0.5, 1.0], 4, clamped, 2.5),
             case(seven, [1.0, 0.5, 2.0, 1.0, 3.0, 0.5, 1.0], 4, clamped, 4.0),   # the end
             case(QUARTER, [1.0, 0.0, 1.0], 3, bezier3, 0.5)]               # a zero weight
    weights = rng.uniform(0.2, 3.0, 7)
    cases.append(case(rng.uniform(-3, 3, (7, 2)).tolist(), weights.tolist(), 3,
                      [0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 5.0, 5.0],
                      float(rng.uniform(0, 5))))
    return cases


NOTEBOOK.function(
    "lesson10-nurbs-point", 3, name="nurbs_point",
    reference=_nurbs_point, cases=_nurbs_point_cases, forbidden=RATIONAL,
    hints=[
        "Lift: the B-spline of the points (w_i x_i, w_i y_i, w_i) is the numerator and the "
        "denominator of the NURBS formula side by side; divide at the end",
        "lifted = np.column_stack([weights[:, None] * points, weights]); h = "
        "BSplineCurve(lifted, order=order, knots=knots)(lam); return h[:2] / h[2]; raise "
        "ValueError for a weight <= 0",
    ],
    covers=("7.0.4",),
)


def _arc(radius, angle):
    curve = course.nurbs.arc([0.0, 0.0], radius, 0.0, angle)
    return curve.control_points, curve.weights


NOTEBOOK.function(
    "lesson10-arc", 3, name="arc_quadratic",
    reference=_arc,
    cases=lambda rng: [case(1.0, np.pi / 2), case(2.0, np.pi / 3), case(1.0, np.pi / 6),
                       case(0.5, 1.0), case(3.0, 0.1)],
    forbidden=RATIONAL,
    hints=[
        "Three control points: the two ends of the arc and the corner where the tangents "
        "at the ends meet. The middle weight is what makes it round",
        "From (r, 0) to (r cos t, r sin t): the corner is at distance r / cos(t/2) on the "
        "bisector, angle t/2; the weights are 1, cos(t/2), 1",
    ],
    covers=("7.0.2", "7.0.4"),
)


def _start_tangent(points, weights):
    points = np.asarray(points, dtype=float)
    curve = course.nurbs.NURBSCurve(points, np.asarray(weights, float), order=len(points))
    return curve.derivative()(0.0)


def _tangent_cases(rng):
    cases = [case(QUARTER, [1.0, np.sqrt(2) / 2, 1.0]),
             case(QUARTER, [1.0, 1.0, 1.0]),                          # polynomial: 2 (P1 - P0)
             case(QUARTER, [2.0, 2.0, 2.0]),                          # only ratios matter
             case([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]], [0.5, 3.0, 1.0, 1.0]),
             case([[0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [1.0, 1.0, 2.0], [0.0, 2.0, 1.0],
                   [2.0, 2.0, 0.0]], [1.0, 0.25, 4.0, 1.0, 2.0])]      # degree 4, in space
    n = int(rng.integers(2, 6))
    cases.append(case(rng.uniform(-3, 3, (n + 1, 2)).tolist(),
                      rng.uniform(0.2, 3.0, n + 1).tolist()))
    return cases


NOTEBOOK.function(
    "lesson10-rational-tangent", 2, name="rational_start_tangent",
    reference=_start_tangent, cases=_tangent_cases, forbidden=RATIONAL,
    hints=[
        "P = A / w, so P' = (A' w - A w') / w^2 = (A' - P w') / w. At lambda = 0 a Bézier "
        "curve's value and derivative come from its first two control points",
        "A(0) = w_0 P_0, A'(0) = n (w_1 P_1 - w_0 P_0), w(0) = w_0, w'(0) = n (w_1 - w_0); "
        "the quotient simplifies to n (w_1 / w_0) (P_1 - P_0)",
    ],
    covers=("7.0.3", "7.0.4"),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson10-nurbs-point": """\
from course.bspline import BSplineCurve


def nurbs_point(points, weights, order, knots, lam):
    points, weights = np.asarray(points, dtype=float), np.asarray(weights, dtype=float)
    if np.any(weights <= 0):
        raise ValueError("every weight must be positive")
    lifted = np.column_stack([weights[:, None] * points, weights])   # (w P, w)
    h = BSplineCurve(lifted, order=order, knots=knots)(lam)
    return h[:-1] / h[-1]                                            # project back
""",
    "lesson10-arc": """\
def arc_quadratic(radius, angle):
    half = angle / 2
    points = np.array([[radius, 0.0],
                       [radius, radius * np.tan(half)],        # the tangents meet here
                       [radius * np.cos(angle), radius * np.sin(angle)]])
    return points, np.array([1.0, np.cos(half), 1.0])
""",
    "lesson10-rational-tangent": """\
def rational_start_tangent(points, weights):
    P, w = np.asarray(points, dtype=float), np.asarray(weights, dtype=float)
    n = len(P) - 1                     # the degree
    # P' = (A' - P w') / w at 0, with A(0) = w0 P0, A'(0) = n (w1 P1 - w0 P0), w'(0) = n (w1 - w0)
    return n * w[1] / w[0] * (P[1] - P[0])
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
