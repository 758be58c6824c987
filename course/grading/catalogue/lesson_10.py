"""Graded tries of lesson ``10-arc-length-frames-and-intersections`` (beyond the chapter).

The student writes the arc length of a Bézier curve by Gauss-Legendre quadrature of its
speed, one step of the double-reflection method for rotation-minimising frames, one Newton
step towards the crossing of two curves and one Newton step of the closest-point search. The
references are :mod:`course.geometry` and :mod:`course.bezier`.

The item ids keep the ``lesson09-`` prefix of the lesson they were written for (lesson 09,
before it was split in two): an id names an item, not a place in the course, so marks stored
under it and lessons saved with it keep matching.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("10-arc-length-frames-and-intersections", kind="lesson")

GEOMETRY = ["course.geometry:curvature", "course.geometry:frenet_frame",
            "course.continuity:continuity", "course.continuity:join_continuity",
            "course.geometry:closest_point", "course.geometry:closest_point_newton_step"]



def _quadratic_through(value, d1, d2, lam):
    """The quadratic Bézier curve on [0, 1] with P(lam), P'(lam), P''(lam) as given."""
    value, d1, d2 = (np.asarray(v, dtype=float) for v in (value, d1, d2))
    a2 = d2 / 2
    a1 = d1 - d2 * lam
    a0 = value - d1 * lam + a2 * lam**2
    return course.bezier.BezierCurve(np.array([a0, a0 + a1 / 2, a0 + a1 + a2]))


def _gauss_length(points, n_nodes):
    """n-point Gauss-Legendre rule for the integral of |P'| over [0, 1]."""
    if isinstance(n_nodes, bool) or not isinstance(n_nodes, int) or n_nodes < 1:
        raise ValueError("n_nodes: a Gauss-Legendre rule has a whole number >= 1 of nodes")
    nodes, weights = np.polynomial.legendre.leggauss(n_nodes)
    speed = course.bezier.BezierCurve(np.asarray(points, float)).derivative()
    lam = (nodes + 1) / 2                                # [-1, 1] onto [0, 1]
    return float(np.sum(weights / 2 * np.linalg.norm(speed(lam), axis=1)))


def _length_cases(rng):
    quarter = [[1.0, 0.0], [1.0, 0.5523], [0.5523, 1.0], [0.0, 1.0]]
    cases = [case([[0.0, 0.0], [3.0, 4.0]], 1),            # a segment: exact with one node
             case([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]], 1),
             case([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]], 5),
             case(quarter, 20),                            # close to pi/2
             case(quarter, 0)]                             # no rule with no nodes
    cases.append(case(rng.uniform(-3, 3, (5, 3)).tolist(), int(rng.integers(2, 12))))
    return cases


NOTEBOOK.function(
    "lesson09-arc-length", 3, name="bezier_length",
    reference=_gauss_length, cases=_length_cases,
    forbidden=GEOMETRY + ["course.geometry:arc_length",
                          "course.geometry:arc_length_parameters"],
    hints=[
        "The length is the integral of the speed |P'(lambda)| over [0, 1]; a Gauss-Legendre "
        "rule gives nodes and weights on [-1, 1], so map them onto [0, 1] first",
        "nodes, weights = np.polynomial.legendre.leggauss(n); lam = (nodes + 1) / 2; the sum "
        "of weights / 2 * |P'(lam)|, with P' from BezierCurve(points).derivative(); raise "
        "ValueError for n < 1",
    ],
    covers=("7.8.6", "7.0.3"),
)


def _newton_reference(gap, d1, d2, lam):
    # the curve P(t) = gap + ... with P(lam) - Q = gap for Q = 0
    curve = _quadratic_through(gap, d1, d2, lam)
    return course.geometry.closest_point_newton_step(curve, np.zeros(len(gap)), lam)


def _newton_cases(rng):
    cases = [case([0.0, -1.0], [1.0, 0.0], [0.0, 0.0], 0.5),   # already perpendicular
             case([0.5, -1.0], [1.0, 0.0], [0.0, 0.0], 0.5),   # a line: one step lands
             case([0.2, -1.0], [1.0, 0.0], [0.0, 0.5], 0.4),
             case([0.1, 0.3, -0.2], [1.0, 0.5, 0.0], [0.2, 0.0, 0.4], 0.5)]   # in space
    while len(cases) < 8:
        dim = int(rng.choice([2, 3]))
        gap, d1, d2 = rng.uniform(-1, 1, (3, dim))
        lam = float(rng.uniform(0.3, 0.7))
        slope = d1 @ d1 + gap @ d2
        step = lam - (gap @ d1) / slope if slope > 0 else -1.0
        if slope > 0.2 * (d1 @ d1) and 0 <= step <= 1:   # a plain Newton step, in range
            cases.append(case(gap.tolist(), d1.tolist(), d2.tolist(), lam))
    return cases


NOTEBOOK.function(
    "lesson09-newton-step", 2, name="newton_step",
    reference=_newton_reference, cases=_newton_cases, forbidden=GEOMETRY,
    hints=[
        "At the closest point the chord P(lambda) - Q is perpendicular to the tangent: "
        "solve f(lambda) = (P - Q) . P' = 0 by Newton's method",
        "f' = P' . P' + (P - Q) . P''; return lam - f / f' (gap = P - Q, d1 = P', d2 = P'')",
    ],
    covers=("7.8.6",),
)



def _rmf_step(p0, t0, u0, p1, t1):
    """Wang et al.'s double reflection: the normal U carried from sample 0 to sample 1."""
    p0, t0, u0, p1, t1 = (np.asarray(v, dtype=float) for v in (p0, t0, u0, p1, t1))
    v1 = p1 - p0
    c1 = v1 @ v1
    if c1 == 0:
        raise ValueError("p0, p1: the two samples coincide, there is no chord to reflect in")
    u_left = u0 - 2 * (v1 @ u0) / c1 * v1            # reflect in the plane bisecting the chord
    t_left = t0 - 2 * (v1 @ t0) / c1 * v1
    v2 = t1 - t_left
    c2 = v2 @ v2
    if c2 == 0:                                       # the reflected tangent is t1 already
        return u_left
    return u_left - 2 * (v2 @ u_left) / c2 * v2      # reflect t_left onto t1


def _helix_sample(theta):
    point = np.array([np.cos(theta), np.sin(theta), theta / 2])
    tangent = np.array([-np.sin(theta), np.cos(theta), 0.5])
    return point, tangent / np.linalg.norm(tangent)


def _rmf_cases(rng):
    line = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.5, 0.0, 0.0], [1.0, 0.0, 0.0])
    (p0, t0), (p1, t1) = _helix_sample(0.0), _helix_sample(0.3)
    u0 = np.array([-1.0, 0.0, 0.0])                   # the helix's inward normal at theta = 0
    cases = [case(*line), case(p0, t0, u0, p1, t1),
             case([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0],      # a plane curve
                  [1.0, 0.2, 0.0], np.array([1.0, 0.4, 0.0]) / np.hypot(1.0, 0.4)),
             case([1.0, 1.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0],      # no chord
                  [1.0, 1.0, 1.0], [1.0, 0.0, 0.0])]
    t = rng.normal(size=3)
    t /= np.linalg.norm(t)
    u = np.cross(t, rng.normal(size=3))
    u /= np.linalg.norm(u)
    t_next = t + 0.2 * rng.normal(size=3)
    cases.append(case(rng.normal(size=3), t, u, rng.normal(size=3),
                      t_next / np.linalg.norm(t_next)))
    return cases


NOTEBOOK.function(
    "lesson09-rmf-step", 2, name="rmf_step",
    reference=_rmf_step, cases=_rmf_cases, forbidden=GEOMETRY,
    hints=[
        "A reflection in the plane through the origin with normal v sends x to "
        "x - 2 (v . x) / (v . v) v. Reflect U and T once in the plane with normal the chord, "
        "then once more in the plane that takes the reflected T onto the new tangent",
        "v1 = p1 - p0; reflect u0 and t0 in v1; v2 = t1 - (reflected t0); reflect the "
        "reflected u0 in v2 (skip that when v2 is 0); raise ValueError when p1 = p0",
    ],
    covers=("7.8.8",),
)


def _intersection_step(first, second, lam_a, lam_b):
    """One Newton step for A(lam_a) = B(lam_b), two plane Bézier curves."""
    a = course.bezier.BezierCurve(np.asarray(first, float))
    b = course.bezier.BezierCurve(np.asarray(second, float))
    gap = a(lam_a) - b(lam_b)
    jacobian = np.column_stack([a.derivative()(lam_a), -b.derivative()(lam_b)])
    step = np.linalg.solve(jacobian, -gap)       # LinAlgError when the tangents are parallel
    return float(lam_a + step[0]), float(lam_b + step[1])


def _intersection_cases(rng):
    wave = [[0.0, 0.0], [1.0, 3.0], [3.0, -2.0], [4.0, 1.0]]
    arch = [[0.0, 0.5], [2.0, 2.5], [4.0, -1.0]]
    cases = [case([[0.0, 0.0], [2.0, 2.0]], [[0.0, 2.0], [2.0, 0.0]], 0.2, 0.7),  # lines: exact
             case(wave, arch, 0.3, 0.3), case(wave, arch, 0.8, 0.9),
             case([[0.0, 0.0], [2.0, 0.0]], [[0.0, 1.0], [2.0, 1.0]], 0.5, 0.5)]  # parallel
    cases.append(case(rng.uniform(-2, 2, (4, 2)).tolist(), rng.uniform(-2, 2, (3, 2)).tolist(),
                      float(rng.uniform(0.2, 0.8)), float(rng.uniform(0.2, 0.8))))
    return cases


NOTEBOOK.function(
    "lesson09-intersection-step", 2, name="intersection_step",
    reference=_intersection_step, cases=_intersection_cases, forbidden=GEOMETRY,
    hints=[
        "A crossing solves F(lam_a, lam_b) = A(lam_a) - B(lam_b) = 0, two equations in two "
        "unknowns; linearise F at the current pair and solve for the correction",
        "The Jacobian has the columns A'(lam_a) and -B'(lam_b); solve J (da, db) = -F with "
        "np.linalg.solve (it raises LinAlgError when the tangents are parallel) and return "
        "(lam_a + da, lam_b + db)",
    ],
    covers=("7.8.6",),
)
#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson09-arc-length": """\
from course.bezier import BezierCurve


def bezier_length(points, n_nodes):
    if not isinstance(n_nodes, int) or n_nodes < 1:
        raise ValueError("n_nodes must be a whole number >= 1")
    nodes, weights = np.polynomial.legendre.leggauss(n_nodes)
    lam = (nodes + 1) / 2                         # from [-1, 1] onto [0, 1]
    speed = np.linalg.norm(BezierCurve(points).derivative()(lam), axis=1)
    return float(np.sum(weights / 2 * speed))     # dlam = dnode / 2
""",
    "lesson09-newton-step": """\
def newton_step(gap, d1, d2, lam):
    gap, d1, d2 = (np.asarray(v, dtype=float) for v in (gap, d1, d2))
    f = gap @ d1                          # (P - Q) . P'
    slope = d1 @ d1 + gap @ d2            # f' = P' . P' + (P - Q) . P''
    return lam - f / slope
""",
    "lesson09-rmf-step": """\
def rmf_step(p0, t0, u0, p1, t1):
    p0, t0, u0, p1, t1 = (np.asarray(v, dtype=float) for v in (p0, t0, u0, p1, t1))

    def reflect(x, v):                      # in the plane through 0 with normal v
        return x - 2 * (v @ x) / (v @ v) * v

    v1 = p1 - p0
    if not v1 @ v1:
        raise ValueError("p0 and p1 coincide")
    u_left, t_left = reflect(u0, v1), reflect(t0, v1)     # swap the two samples
    v2 = t1 - t_left
    return u_left if not v2 @ v2 else reflect(u_left, v2)  # turn t_left onto t1
""",
    "lesson09-intersection-step": """\
from course.bezier import BezierCurve


def intersection_step(first, second, lam_a, lam_b):
    a, b = BezierCurve(first), BezierCurve(second)
    gap = a(lam_a) - b(lam_b)                                   # F, two components
    jacobian = np.column_stack([a.derivative()(lam_a), -b.derivative()(lam_b)])
    da, db = np.linalg.solve(jacobian, -gap)                    # J (da, db) = -F
    return float(lam_a + da), float(lam_b + db)
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
