"""Graded tries of lesson ``18-subdivision-and-more-splines`` (beyond the chapter).

The student writes one round of Chaikin's corner cutting, derives the rules of one round of
cubic subdivision on a closed polygon from Lane and Riesenfeld's "double, then average
three times", and derives the Bézier points of a uniform Catmull-Rom segment from the
Hermite form (eq. 7.10) and the Bézier end tangents (eq. 7.14). The references are
:mod:`course.subdivision` and :mod:`course.hermite`.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("18-subdivision-and-more-splines", kind="lesson")

LIBRARY = ["course.subdivision:chaikin", "course.subdivision:lane_riesenfeld",
           "course.subdivision:limit_bspline", "course.splines_more:catmull_rom_to_bezier",
           "course.splines_more:bezier_to_catmull_rom", "course.hermite:catmull_rom",
           "course.hermite:cardinal_tangents"]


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


def _catmull_bezier(p0, p1, p2, p3):
    points = np.array([p0, p1, p2, p3], dtype=float)
    return course.splines_more.catmull_rom_to_bezier(points)[1]


def _catmull_cases(rng):
    return [case([0.0, 0.0], [1.0, 1.0], [2.0, 1.0], [3.0, 0.0]),
            case([0.0, 0.0], [0.0, 0.0], [1.0, 2.0], [3.0, 2.0]),
            case([0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [1.0, 1.0, 2.0], [0.0, 2.0, 2.0]),
            case(*rng.uniform(-3, 3, (4, 2)).round(2).tolist())]


NOTEBOOK.function(
    "lesson18-catmull-bezier", 3, name="catmull_rom_bezier",
    reference=_catmull_bezier, cases=_catmull_cases, forbidden=LIBRARY,
    hints=[
        "The segment from P_1 to P_2 is a Hermite segment whose tangents are the "
        "Catmull-Rom ones, DP_1 = (P_2 - P_0)/2 and DP_2 = (P_3 - P_1)/2 (lesson 03); a "
        "cubic Bézier curve has the end tangents 3(B_1 - B_0) and 3(B_3 - B_2) (eq. 7.14)",
        "Match the two: B_0 = P_1, B_1 = P_1 + DP_1/3, B_2 = P_2 - DP_2/3, B_3 = P_2; "
        "return the four rows as an array of shape (4, dim)",
    ],
    covers=("7.0.3",),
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
    "lesson18-catmull-bezier": """\
def catmull_rom_bezier(p0, p1, p2, p3):
    p0, p1, p2, p3 = (np.asarray(p, dtype=float) for p in (p0, p1, p2, p3))
    dp1, dp2 = (p2 - p0) / 2, (p3 - p1) / 2           # the Catmull-Rom tangents
    return np.array([p1, p1 + dp1 / 3, p2 - dp2 / 3, p2])
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
