"""One row per touch: curves that touch (tangent, of any contact order) are reported once,
at the point of closest contact.

Oracles: touches whose point is known exactly (two quadratics with equal curvature at
the touch, the same pair reparametrised, the tangent cases of the ``bezier`` package's
functional fixture ``tests/functional/curve_intersections.json`` with its curves from
``curves.json``, circles touching circles built from the touch point, a line along a
cubic's inflection tangent) and the curves' own values.

How far a reported touch may be from the exact one follows from the conditioning
(:func:`_spread`): near a touch of contact order k the curves are c |Δ|^k apart, and their
points are known only to rounding, so the touch is determined only to about ε^(1/k) times
the size.
"""

from fractions import Fraction

import numpy as np
import pytest

from course.bezier import BezierCurve
from course.intersections import intersections
from course.nurbs import circle

EPS = np.finfo(float).eps


def _size(*curves):
    points = np.concatenate([c(np.linspace(*c.domain, 201)) for c in curves])
    return float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))


def _spread(order, degree, size):
    """How far (a distance along the curves) a touch of contact order ``order`` may be
    reported from the exact one.

    A span of degree n is evaluated in its power form on [0, 1], whose coefficients add
    up to at most 3^n times the largest Bézier coordinate (a_p = C(n, p) Σ_i (-1)^(p-i)
    C(p, i) b_i): a point is rounded by about δ = 3^n ε times the size (a rational span
    rounds its numerator and its weight: twice that). Near the touch the curves are
    c |Δ|^k apart with c of the order of 1 / size^(k-1), so every Δ with c |Δ|^k < δ is as
    good as the touch: (3^n ε)^(1/k) times the size, with a factor 4 for c.
    """
    return 4.0 * (2.0 * 3.0**degree * EPS) ** (1.0 / order) * size


def _check(a, b, expected, order):
    """One row per expected (λ_a, λ_b), within the spread of contact order ``order``
    (over each curve's speed), the curves' points there agreeing; both orders."""
    size, degree = _size(a, b), max(a.degree, b.degree)
    for first, second, want in ((a, b, np.array(expected, dtype=float)),
                                (b, a, np.array(expected, dtype=float)[:, ::-1])):
        hits = intersections(first, second)
        assert hits.shape == want.shape, hits
        want = want[np.argsort(want[:, 0])]
        for (lam_a, lam_b), (exact_a, exact_b) in zip(hits, want):
            for curve, lam, exact in ((first, lam_a, exact_a), (second, lam_b, exact_b)):
                speed = np.linalg.norm(curve(exact, 1))
                assert abs(lam - exact) <= _spread(order, degree, size) / speed, hits
            # The reported pair is where the curves are closest: far closer than the
            # spread (it is there that they are within rounding).
            assert np.linalg.norm(first(lam_a) - second(lam_b)) <= 1e-9 * size


def test_two_quadratics_touching_with_equal_curvature():
    """bezier's case 42: tangent at (1/2, 1/2) with the same curvature -1/8 there (the
    resultants have a triple root): contact of order 3."""
    a = BezierCurve([[12, 4], [-4, -4], [-4, 4]])
    b = BezierCurve([[6, 1], [-2, -1], [-2, 1]])
    _check(a, b, [[0.5, 0.5]], 3)


def test_the_same_touch_reparametrised():
    """bezier's case 45: the curves of case 42 extended to [0, 3/2] of their parameter,
    so that the touch is at (1/3, 1/3)."""
    a = BezierCurve([[12, 4], [-12, -8], [0, 16]])
    b = BezierCurve([[6, 1], [-6, -2], [0, 4]])
    _check(a, b, [[1 / 3, 1 / 3]], 3)


def _number(text):
    if isinstance(text, str) and text.startswith(("0x", "-0x")):
        return float.fromhex(text)
    return float(Fraction(text))


#: bezier's ``curves.json``: control points as rows of x, then of y (its layout).
CURVES = {
    1: [[0, "1/2", 1], [0, 1, 0]], 6: [[0, "1/2", 1], [1, 0, 1]],
    10: [[0, "9/2", 9], [0, 9, 0]], 14: [[0, "3/8", "3/4"], [0, "3/4", "3/8"]],
    15: [["1/4", "5/8", 1], ["5/8", "1/4", 1]], 18: [[1, "3/2", 2], [0, -1, 0]],
    23: [[3, 8], ["9/2", "9/2"]], 28: [[0, "-1/2", 1], [0, "3/2", 1]],
    29: [[-1, "1/2", 0], [1, "1/2", 2]], 38: [["1/2", "5/4", 2], ["1/8", "-1/4", "1/2"]],
    39: [["1/2", 1, "3/2"], ["-1/8", "1/8", "-1/8"]], 55: [[0, 1], ["1/2", "1/2"]],
    56: [[12, -4, -4], [4, -4, 4]], 57: [[6, -2, -2], [1, -1, 1]],
    58: [[1, 1, 0], [0, 1, 1]], 59: [[1, 1, "-1/2"], [0, "3/2", "3/2"]],
    60: [["15/16", "19/16", "7/16"], ["-9/16", "11/16", "15/16"]],
    61: [[12, -12, 0], [4, -8, 16]], 62: [[6, -6, 0], [1, -2, 4]],
    63: [[0, "1/2", 1], [0, 2, 0]], 64: [[1, "-0x1.58313256a7433p-1", 1], ["1/10", "1/2", 1]],
    65: [["-1/2", "1/2", "3/2"], [-3, 5, -3]], 66: [[4, "-3/2", 1], ["-33/8", "11/8", "7/8"]],
}

#: bezier's ``curve_intersections.json``, every case of type "tangent": (id, curve 1,
#: curve 2, its parameters, curve 2's parameters, contact order). Cases 42 and 45 have
#: equal curvature at the touch (order 3); 46 and 47 have two crossings beside a touch
#: (46 tangent only to rounding), bounded here as touches.
TANGENT = [
    (4, 1, 6, ["1/2"], ["1/2"], 2), (11, 14, 15, ["2/3"], ["1/3"], 2),
    (14, 1, 18, [1], [0], 2), (19, 10, 23, ["1/2"], ["3/10"], 2),
    (24, 28, 29, ["1/2"], ["1/2"], 2), (31, 38, 39, ["1/3"], ["1/2"], 2),
    (41, 1, 55, ["1/2"], ["1/2"], 2), (42, 56, 57, ["1/2"], ["1/2"], 3),
    (43, 58, 59, [0], [0], 2), (44, 60, 59, ["1/4"], [0], 2),
    (45, 61, 62, ["1/3"], ["1/3"], 3),
    (46, 63, 64, ["0x1.6225dd18931fap-3", "0x1.554d9c7c45942p-1", "0x1.f1f7f111bebcap-1"],
     ["0x1.1aa1c972f3091p-1", "0x1.c681757f704adp-1", "0x1.0ebde6aa68c39p-7"], 2),
    (47, 65, 66, ["3/8", "0x1.24f40e9aaea56p-1", "0x1.bb0bf165515aap-1"],
     ["3/4", "0x1.d617e2caa2b53p-1", "0x1.53d03a6aba959p-2"], 2),
]


def _fixture_curve(key):
    return BezierCurve(np.array([[_number(v) for v in row] for row in CURVES[key]]).T)


@pytest.mark.parametrize("case", TANGENT, ids=[f"case-{c[0]}" for c in TANGENT])
def test_the_tangent_cases_of_bezier_s_fixture(case):
    _, first, second, params_a, params_b, order = case
    expected = [[_number(s), _number(t)] for s, t in zip(params_a, params_b)]
    _check(_fixture_curve(first), _fixture_curve(second), expected, order)


@pytest.mark.parametrize("angle", [0.3, 2.0, -2.6])
@pytest.mark.parametrize("inside", [False, True])
def test_circles_touching_circles(angle, inside):
    """Two NURBS circles touching at P = r1 (cos φ, sin φ), from outside (centres r1 + r2
    apart) or from inside (r1 - r2 apart): one row, at P on both."""
    r1, r2 = 2.5, 1.1
    direction = np.array([np.cos(angle), np.sin(angle)])
    big = circle([0.0, 0.0], r1)
    small = circle((r1 - r2 if inside else r1 + r2) * direction, r2)
    touch = r1 * direction
    size = _size(big, small)
    for first, second in ((big, small), (small, big)):
        hits = intersections(first, second)
        assert hits.shape == (1, 2), hits
        for curve, lam in zip((first, second), hits[0]):
            # Second-order contact of quadratic rational spans (see _spread).
            assert np.linalg.norm(curve(lam) - touch) <= _spread(2, 2, size)


def test_a_line_along_a_cubic_s_inflection_tangent():
    """A cubic Bézier curve, symmetric about its middle, inflects at λ = 1/2 (the point
    (3/2, 0), slope -1/2 there): the tangent line there meets it with contact of order 3
    (a crossing at zero angle), once."""
    cubic = BezierCurve([[0, 0], [1, 1], [2, -1], [3, 0]])
    np.testing.assert_allclose(cubic(0.5, 2), [0.0, 0.0], atol=1e-12)  # the inflection
    slope = cubic(0.5, 1)
    np.testing.assert_allclose(slope, [3.0, -1.5], atol=1e-12)  # 3/4 (4, -2), eq. 7.11
    # The line through (3/2, 0) along (2, -1), from λ = 0 to 1, at the inflection for
    # λ = 0.4.
    start = np.array([1.5, 0.0]) - 0.4 * 2.0 * np.array([2.0, -1.0])
    line = BezierCurve([start, start + 2.0 * np.array([2.0, -1.0])])
    _check(cubic, line, [[0.5, 0.4]], 3)
