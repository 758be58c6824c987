"""Graded tries of lesson ``18-subdivision-and-more-splines`` (beyond the chapter).

The student writes one round of Chaikin's corner cutting, derives the rules of one round of
cubic subdivision on a closed polygon from Lane and Riesenfeld's "double, then average
three times", and derives the quadratic nearest to a cubic with the same ends (degree
reduction, the least-squares inverse of degree elevation). The references are
:mod:`course.subdivision` and :mod:`course.knot_removal`.
"""

import numpy as np

import course
import course.knot_removal
import course.subdivision
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("18-subdivision-and-more-splines", kind="lesson")

LIBRARY = ["course.subdivision:chaikin", "course.subdivision:lane_riesenfeld",
           "course.subdivision:limit_bspline", "course.knot_removal:reduce_bezier",
           "course.knot_removal:reduce_degree"]


def _chaikin(points):
    return course.subdivision.chaikin(np.asarray(points, dtype=float), 1)


def _chaikin_cases(rng):
    return [case([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0]]),
            case([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]]),
            case([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [2.0, 0.0, 2.0]]),
            case(rng.uniform(-2, 2, (6, 2)).tolist())]


NOTEBOOK.function(
    "lesson18-chaikin-step", 2, name="chaikin_step",
    reference=_chaikin, cases=_chaikin_cases, forbidden=LIBRARY,
    hint="Each leg P_i P_(i+1) gives two points, 3/4 P_i + 1/4 P_(i+1) and "
         "1/4 P_i + 3/4 P_(i+1), in order; an open polygon of m points gives 2(m - 1)",
    covers=("7.0.4",),
)


def _cubic_round(points):
    # lane_riesenfeld's closed round starts with the point of the edge P_0 P_1; the try
    # asks for the point that replaces P_0 first
    refined = course.subdivision.lane_riesenfeld(np.asarray(points, dtype=float), 3, 1,
                                                 closed=True)
    return np.roll(refined, 1, axis=0)


def _cubic_cases(rng):
    return [case([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]),
            case([[0.0, 0.0], [2.0, 1.0], [1.0, 3.0]]),
            case([[0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [1.0, 1.0, 0.0], [0.0, 1.0, 1.0],
                  [-1.0, 0.5, 0.0]]),
            case(rng.uniform(-2, 2, (7, 2)).tolist())]


NOTEBOOK.function(
    "lesson18-cubic-round", 3, name="cubic_round",
    reference=_cubic_round, cases=_cubic_cases, forbidden=LIBRARY,
    hints=[
        "Write the doubled sequence P_0, P_0, P_1, P_1, ... and average neighbours (closed: "
        "the last with the first) three times, on paper; each result is a fixed mix of at "
        "most three old points",
        "You should find two rules: the point that replaces P_i is (P_(i-1) + 6 P_i + "
        "P_(i+1)) / 8, and the point on the edge P_i P_(i+1) is its midpoint; list them "
        "as replacement of P_0, edge P_0 P_1, replacement of P_1, ...",
    ],
    covers=("7.0.4",),
)


def _reduce_cubic(b0, b1, b2, b3):
    points = np.array([b0, b1, b2, b3], dtype=float)
    return course.knot_removal.reduce_bezier(points)[0]


def _reduce_cases(rng):
    return [case([0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]),
            case([0.0, 0.0], [1.0, 4.0 / 3.0], [7.0 / 3.0, 4.0 / 3.0], [3.0, 0.0]),  # elevated
            case([0.0, 0.0], [2.0, 1.0], [0.0, 3.0], [2.0, 4.0]),
            case([0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [1.0, 1.0, 2.0], [0.0, 2.0, 2.0]),
            case(*rng.uniform(-3, 3, (4, 2)).round(2).tolist())]


NOTEBOOK.function(
    "lesson18-reduce-cubic", 3, name="reduce_cubic",
    reference=_reduce_cubic, cases=_reduce_cases, forbidden=LIBRARY,
    hints=[
        "Degree elevation gives B_1 = (Q_0 + 2 Q_1)/3 and B_2 = (2 Q_1 + Q_2)/3; with "
        "Q_0 = B_0 and Q_2 = B_3 each of the two equations alone fixes Q_1, and for a true "
        "cubic the two values differ",
        "Least squares over the two equations (2/3) Q_1 = B_1 - B_0/3 and (2/3) Q_1 = "
        "B_2 - B_3/3 picks the mean of the two values, Q_1 = (3 (B_1 + B_2) - B_0 - B_3)/4; "
        "return the rows B_0, Q_1, B_3",
    ],
    covers=("7.0.4",),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson18-chaikin-step": """\
def chaikin_step(points):
    points = np.asarray(points, dtype=float)
    a, b = points[:-1], points[1:]
    new = np.empty((2 * len(a), points.shape[1]))
    new[0::2], new[1::2] = 0.75 * a + 0.25 * b, 0.25 * a + 0.75 * b
    return new
""",
    "lesson18-cubic-round": """\
def cubic_round(points):
    points = np.asarray(points, dtype=float)
    before, after = np.roll(points, 1, axis=0), np.roll(points, -1, axis=0)
    new = np.empty((2 * len(points), points.shape[1]))
    new[0::2] = (before + 6 * points + after) / 8     # the point replacing P_i
    new[1::2] = (points + after) / 2                  # the point on the edge P_i P_(i+1)
    return new
""",
    "lesson18-reduce-cubic": """\
def reduce_cubic(b0, b1, b2, b3):
    b0, b1, b2, b3 = (np.asarray(b, dtype=float) for b in (b0, b1, b2, b3))
    from_start = (3 * b1 - b0) / 2                    # B1 = (Q0 + 2 Q1) / 3 with Q0 = B0
    from_end = (3 * b2 - b3) / 2                      # B2 = (2 Q1 + Q2) / 3 with Q2 = B3
    return np.array([b0, (from_start + from_end) / 2, b3])   # least squares: their mean
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
