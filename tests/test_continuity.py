"""Tests of course.continuity: the C^k and G^k of joins (beyond the chapter).

Joins built by hand from the chapter's rules (a shared point, equal or collinear end legs,
equal second differences, the β-constraints of G2), the joins of every curve kind
(natural C2, Catmull-Rom C1, B-splines C^(d-2), C^(d-1-m) at a knot of multiplicity m)
and hypothesis properties.
"""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from course.continuity import Continuity, continuity, join_continuity
from course.curve import PiecewiseCurve
from tests.geometry_curves import WAVE, bezier_piece, every_kind, natural_spline

SETTINGS = settings(deadline=None, max_examples=30)



P = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 1.0], [3.0, 0.0]])


def joined(second_points):
    return continuity(bezier_piece(P), bezier_piece(second_points, (1.0, 2.0)))


def test_continuity_of_bezier_joins_built_by_the_rules():
    leg = P[3] - P[2]
    # A gap.
    assert joined([[3.1, 0], [4, -1], [5, 0], [6, 1]]) == Continuity(-1, -1)
    # C0: the next leg turns away.
    assert joined([[3, 0], [4, 1], [5, 0], [6, 1]]) == Continuity(0, 0)
    # G1: collinear legs, the second one twice as long.
    c = joined([P[3], P[3] + 2 * leg, [5, -1], [6, 0]])
    assert (c.parametric, c.geometric) == (0, 1)
    # C1: equal legs (and second differences that differ).
    c = joined([P[3], P[3] + leg, [5, -1], [6, 0]])
    assert (c.parametric, c.geometric) == (1, 1)
    # C2: also P_1 - 2 P_2 + P_3 = Q_0 - 2 Q_1 + Q_2 (equal second derivatives).
    q1 = P[3] + leg
    q2 = P[1] - 2 * P[2] + P[3] + 2 * q1 - P[3]
    c = joined([P[3], q1, q2, [7, 2]])
    assert (c.parametric, c.geometric) == (2, 2)


def test_g2_without_c1_from_the_beta_constraints():
    """Q' = β1 P', Q'' = β1² P'' + β2 P' at the join is G2 for any β1 > 0 and β2."""
    first = bezier_piece(P)
    d1, d2 = first(1.0, 1), first(1.0, 2)
    beta1, beta2 = 2.0, 0.7
    q1 = P[3] + beta1 * d1 / 3
    q2 = (beta1**2 * d2 + beta2 * d1) / 6 + 2 * q1 - P[3]
    c = continuity(first, bezier_piece([P[3], q1, q2, [8, 3]], (1.0, 2.0)))
    assert (c.parametric, c.geometric) == (0, 2)
    assert str(c) == "C0, G2"


def test_a_zero_tangent_at_the_join_is_c1_but_not_g1():
    """Both pieces stop at the join (doubled end points): C1 with P' = 0, a possible cusp."""
    first = bezier_piece([[0, 0], [1, 1], [2, 0], [2, 0]])
    second = bezier_piece([[2, 0], [2, 0], [3, 1], [4, 0]], (1.0, 2.0))
    c = continuity(first, second)
    assert c.parametric >= 1 and c.geometric == 0


def test_join_continuity_of_a_natural_spline_and_a_polynomial():
    spline = natural_spline([[0, 0], [1, 2], [3, -1], [4, 1], [6, 0]])
    assert [c.parametric for c in join_continuity(spline)] == [2, 2, 2]
    assert all(c.geometric == 2 for c in join_continuity(spline))
    # One polynomial cut into spans is C-infinity at its breaks.
    whole = bezier_piece(P)
    breaks = np.array([0.0, 0.25, 0.5, 1.0])
    coefficients = np.array([[_shifted(whole.coefficients[0], b)] for b in breaks[:-1]])[:, 0]
    cut = PiecewiseCurve(breaks, coefficients)
    assert all(c.parametric == math.inf for c in join_continuity(cut))


def _shifted(coefficients, b):
    """Power coefficients of the same polynomial about λ = b."""
    n = coefficients.shape[0] - 1
    return np.array([sum(math.comb(p, q) * coefficients[p] * b ** (p - q)
                         for p in range(q, n + 1)) for q in range(n + 1)])


@SETTINGS
@given(st.integers(0, 10**6), st.floats(0.2, 5.0))
def test_scaled_tangent_joins_are_g1(seed, factor):
    """Collinear legs with any length ratio give G1, and C1 exactly when the ratio is 1."""
    rng = np.random.default_rng(seed)
    first = rng.uniform(-3, 3, (4, 3))
    leg = first[3] - first[2]
    assume(np.linalg.norm(leg) > 0.1)
    second = np.vstack([first[3], first[3] + factor * leg, rng.uniform(-3, 3, (2, 3))])
    c = continuity(bezier_piece(first), bezier_piece(second, (1.0, 2.0)))
    assert c.geometric >= 1
    assert (c.parametric >= 1) == (abs(factor - 1) < 1e-9)


def test_join_continuity_of_the_curve_kinds():
    from course.bspline import BSplineCurve

    kinds = every_kind(WAVE)
    assert {str(c) for c in join_continuity(kinds["natural"])} == {"C2, G2"}
    assert {c.parametric for c in join_continuity(kinds["catmull-rom"])} == {1}
    assert {str(c) for c in join_continuity(kinds["bspline"])} == {"C2, G2"}
    assert {c.parametric for c in join_continuity(BSplineCurve(WAVE, order=3))} == {1}
    # A knot of multiplicity m leaves C^(d-1-m) for order d = 4.
    double = BSplineCurve(WAVE, order=4, knots=[0, 0, 0, 0, 1, 1, 2, 2, 2, 2])
    seven = np.vstack([WAVE, [[8.0, 1.0]]])
    triple = BSplineCurve(seven, order=4, knots=[0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2])
    assert [c.parametric for c in join_continuity(double)] == [1]
    assert [c.parametric for c in join_continuity(triple)] == [0]


@pytest.mark.parametrize("parametric, geometric, expected", [
    (-1, -1, "gap"), (0, 0, "C0"), (0, 1, "G1"), (0, 3, "G1"), (1, 1, "C1"), (1, 4, "C1"),
    (2, 2, "C2"), (math.inf, math.inf, "C2"),
])
def test_join_class_is_the_strongest_class_of_section_7_2(parametric, geometric, expected):
    assert Continuity(parametric, geometric).join_class == expected
