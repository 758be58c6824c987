"""Graded tries of lesson ``15-interrogating-curves-and-more-splines`` (beyond the chapter).

The student derives where one coordinate of a cubic Bézier curve turns round (the roots
of its derivative, a quadratic in Bernstein form, eq. 7.11-7.14), writes one round of
Chaikin's corner cutting, and derives the handle length of the cubic that approximates a
circular arc. The references are :mod:`course.interrogation`, :mod:`course.subdivision`
and :mod:`course.splines_more`.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("15-interrogating-curves-and-more-splines", kind="lesson")

LIBRARY = ["course.interrogation:extrema", "course.interrogation:bounding_box",
           "course.subdivision:chaikin", "course.subdivision:lane_riesenfeld",
           "course.splines_more:arc_cubic"]


def _turning(p0, p1, p2, p3):
    values = np.array([p0, p1, p2, p3], dtype=float)
    curve = course.bezier.BezierCurve(np.column_stack([values, np.zeros(4)]))
    return course.interrogation.extrema(curve)


def _turning_cases(rng):
    cases = [case(0.0, 2.0, -1.0, 1.0),        # two turning points
             case(0.0, 1.0, 1.0, 0.0),         # one, at the middle
             case(0.0, 1.0, 2.0, 3.0),         # none: a straight climb
             case(0.0, 3.0, -1.0, 2.0),        # two, symmetric about the middle
             case(1.0, -1.0, 4.0, 0.5)]
    for _ in range(4):
        values = rng.uniform(-3, 3, 4)
        # keep only cubics whose turning points are not near a double root or an end, so
        # that the answer does not hinge on rounding
        found = _turning(*values)
        d0, d1, d2 = 3 * np.diff(values)
        a, b = d0 - 2 * d1 + d2, 2 * (d1 - d0)   # P'(u) = a u^2 + b u + d0
        if all(0.02 < u < 0.98 and abs(2 * a * u + b) > 0.5 for u in found):
            cases.append(case(*values.tolist()))
    return cases


NOTEBOOK.function(
    "lesson15-turning-points", 3, name="turning_points",
    reference=_turning, cases=_turning_cases, forbidden=LIBRARY,
    hints=[
        "The derivative of a cubic Bézier coordinate is a quadratic Bézier with the values "
        "3(p1 - p0), 3(p2 - p1), 3(p3 - p2) (eq. 7.14); write it as a u^2 + b u + c",
        "With d0, d1, d2 those values: a = d0 - 2 d1 + d2, b = 2 (d1 - d0), c = d0. Solve "
        "the quadratic (or the linear equation when a = 0) and keep the real roots in "
        "[0, 1], sorted",
    ],
    covers=("7.0.3",),
)


def _chaikin(points):
    return course.subdivision.chaikin(np.asarray(points, dtype=float), 1)


def _chaikin_cases(rng):
    return [case([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0]]),
            case([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]]),
            case([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [2.0, 0.0, 2.0]]),
            case(rng.uniform(-2, 2, (6, 2)).tolist())]


NOTEBOOK.function(
    "lesson15-chaikin-step", 2, name="chaikin_step",
    reference=_chaikin, cases=_chaikin_cases, forbidden=LIBRARY,
    hint="Each leg P_i P_(i+1) gives two points, 3/4 P_i + 1/4 P_(i+1) and "
         "1/4 P_i + 3/4 P_(i+1), in order; an open polygon of m points gives 2(m - 1)",
    covers=("7.0.4",),
)


def _handle(angle):
    return 4.0 / 3.0 * np.tan(angle / 4.0)


NOTEBOOK.function(
    "lesson15-arc-handle", 2, name="arc_handle",
    reference=_handle,
    cases=lambda rng: [case(np.pi / 2), case(np.pi / 3), case(0.1), case(1.0), case(np.pi)],
    forbidden=LIBRARY,
    hint="Put the arc symmetric about the x-axis, from angle -t/2 to t/2; the cubic's "
         "middle point (P0 + 3 P1 + 3 P2 + P3) / 8 must be the arc's middle point (1, 0). "
         "Solve that for the handle length k",
    covers=("7.0.3",),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson15-turning-points": """\
def turning_points(p0, p1, p2, p3):
    d0, d1, d2 = 3 * (p1 - p0), 3 * (p2 - p1), 3 * (p3 - p2)
    a, b, c = d0 - 2 * d1 + d2, 2 * (d1 - d0), d0
    if abs(a) < 1e-12 * (abs(b) + abs(c) + 1e-300):
        roots = [] if b == 0 else [-c / b]
    else:
        disc = b * b - 4 * a * c
        roots = [] if disc < 0 else [(-b - np.sqrt(disc)) / (2 * a), (-b + np.sqrt(disc)) / (2 * a)]
    return np.array(sorted(u for u in roots if 0 <= u <= 1))
""",
    "lesson15-arc-handle": """\
def arc_handle(angle):
    # x of the middle point: cos(t/2) + (3/4) k sin(t/2) = 1
    return 4 / 3 * (1 - np.cos(angle / 2)) / np.sin(angle / 2)   # = 4/3 tan(t/4)
""",
    "lesson15-chaikin-step": """\
def chaikin_step(points):
    points = np.asarray(points, dtype=float)
    a, b = points[:-1], points[1:]
    new = np.empty((2 * len(a), points.shape[1]))
    new[0::2], new[1::2] = 0.75 * a + 0.25 * b, 0.25 * a + 0.75 * b
    return new
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
