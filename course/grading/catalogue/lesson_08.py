"""Graded tries of lesson ``08-b-spline-properties`` (section 7.5.2).

The student turns properties (a)-(d) into small functions: the continuity at a knot, the
control points that shape one section, and the counts of a B-spline curve.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("08-b-spline-properties", kind="lesson")


def _continuity(order, multiplicity):
    if not 1 <= multiplicity <= order:
        raise ValueError("multiplicity: an interior knot repeats 1 to d times")
    return order - 1 - multiplicity


NOTEBOOK.function(
    "lesson08-continuity", 2, name="continuity_at_knot",
    reference=_continuity,
    cases=lambda rng: [case(4, 1), case(4, 2), case(4, 3), case(4, 4), case(2, 1),
                       case(3, 1), case(6, 2), case(4, 0), case(3, 4)],
    hint="C^(d-1-m) at a knot of multiplicity m: -1 means the curve may jump; raise "
         "ValueError unless 1 <= m <= d",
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
    hint="On span j only B_(j-d+1,d) ... B_(j,d) are non-zero",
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
    hint="(blending functions, knots, degree, continuity at simple knots, non-empty spans "
         "of an open-uniform curve): n+1, n+1+d, d-1, d-2, n-d+2; raise ValueError unless "
         "2 <= d <= n+1",
    covers=("7.8.8", "7.0.4"),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson08-continuity": """\
def continuity_at_knot(order, multiplicity):
    if not 1 <= multiplicity <= order:
        raise ValueError("an interior knot repeats 1 to d times")
    return order - 1 - multiplicity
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
