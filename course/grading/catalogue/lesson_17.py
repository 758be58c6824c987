"""Graded tries of lesson ``17-interrogating-a-curve`` (beyond the chapter).

The student derives where one coordinate of a cubic Bézier curve turns round (the roots
of its derivative, a quadratic in Bernstein form, eq. 7.11-7.14), the distance at which
the offset of a quadratic Bézier curve cusps (its smallest radius of curvature, signed by
the side it bends to), and the handle length of the cubic that approximates a circular
arc. The references are :mod:`course.interrogation`, :mod:`course.bezier` and
:mod:`course.splines_more`.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("17-interrogating-a-curve", kind="lesson")

LIBRARY = ["course.interrogation:extrema", "course.interrogation:bounding_box",
           "course.offsets:offset", "course.offsets:offset_points",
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


def _cusp_distance(p0, p1, p2):
    """The signed smallest radius of curvature of a quadratic Bézier curve on [0, 1].

    The hodograph P' is the linear Bézier curve (2a, 2b) with a = P_1 - P_0, b = P_2 - P_1
    (eq. 7.14), so |P'|^2 is a quadratic in λ whose smallest value on [0, 1] is at the
    projection of 0 on that segment; there the curvature is largest. The radius is taken
    from the curve's own derivatives at that λ, signed by the way it bends.
    """
    curve = course.bezier.BezierCurve(np.array([p0, p1, p2], dtype=float))
    hodograph = curve.derivative(1).control_points
    e = hodograph[1] - hodograph[0]
    lam = float(np.clip(-(hodograph[0] @ e) / (e @ e), 0.0, 1.0)) if e @ e > 0 else 0.0
    d1, d2 = curve(lam, 1), curve(lam, 2)
    cross = d1[0] * d2[1] - d1[1] * d2[0]
    return float(np.linalg.norm(d1) ** 3 / cross)


def _cusp_cases(rng):
    cases = [case([-1.0, 1.0], [0.0, -1.0], [1.0, 1.0]),    # y = x^2: radius 1/2 at the vertex
             case([1.0, 1.0], [0.0, -1.0], [-1.0, 1.0]),    # the same, run the other way
             case([0.0, 0.0], [2.0, 0.0], [3.0, 1.0]),      # tightest at the end λ = 1
             case([0.0, 0.0], [1.0, 3.0], [3.0, 3.5]),      # tightest at λ = 0
             case([0.0, 0.0], [4.0, 1.0], [1.0, 2.0])]
    while len(cases) < 8:
        p = rng.uniform(-2, 2, (3, 2)).round(2)
        a, b = p[1] - p[0], p[2] - p[1]
        # keep curves that bend clearly, so that the answer does not hinge on rounding
        if abs(a[0] * b[1] - a[1] * b[0]) > 0.5:
            cases.append(case(*p.tolist()))
    return cases


NOTEBOOK.function(
    "lesson15-cusp-distance", 3, name="cusp_distance",
    reference=_cusp_distance, cases=_cusp_cases, forbidden=LIBRARY,
    hints=[
        "The offset at distance d cusps where d κ = 1, so the first cusp comes at the "
        "smallest radius of curvature 1/κ on the side the curve bends to; for a quadratic "
        "P' × P'' = 4 (a × b) for every λ, so κ = 4 (a × b) / |P'|^3 is largest where the "
        "speed is smallest",
        "P'(λ) = 2 (a + λ (b - a)); the λ in [0, 1] nearest to making it zero is "
        "-(a · (b - a)) / |b - a|^2, clipped to [0, 1]. The signed answer is "
        "|P'(λ)|^3 / (4 (a × b))",
    ],
    covers=("7.0.3",),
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
    "lesson15-cusp-distance": """\
def cusp_distance(p0, p1, p2):
    a, b = np.subtract(p1, p0), np.subtract(p2, p1)
    cross = a[0] * b[1] - a[1] * b[0]          # P' x P'' = 4 (a x b), the same for every lambda
    e = b - a                                   # P'(lam) = 2 (a + lam e)
    lam = 0.0 if e @ e == 0 else min(max(-(a @ e) / (e @ e), 0.0), 1.0)
    speed = 2 * np.linalg.norm(a + lam * e)     # the smallest speed on [0, 1]
    return speed**3 / (4 * cross)               # 1 / kappa there, signed by the bend
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
