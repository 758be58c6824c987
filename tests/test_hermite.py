"""Tests for course.hermite (section 7.3.2, eq. 7.3-7.10).

Three kinds: the SymPy derivation against the chapter's printed matrices and against the
boundary conditions derived here independently; the numeric spline against SciPy's
CubicHermiteSpline and against the blending functions; the chapter's properties
(interpolation, C1, local control) as hypothesis tests; and every bad input.
"""

import doctest
import subprocess
import sys

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.interpolate import CubicHermiteSpline

import course.hermite
from course.hermite import (
    HermiteSpline,
    cardinal_tangents,
    catmull_rom,
    hermite_blending,
    hermite_boundary_matrix,
    hermite_matrix,
)

LAM = sympy.Symbol("lambda")

#: The matrix printed in eq. 7.8 of the chapter.
CHAPTER_BOUNDARY_MATRIX = sympy.Matrix([[0, 0, 0, 1], [1, 1, 1, 1], [0, 0, 1, 0], [3, 2, 1, 0]])
#: The standard Hermite matrix for the chapter's orderings (row [λ³ λ² λ 1], geometry
#: vector [P_k, P_{k+1}, DP_k, DP_{k+1}]).
STANDARD_HERMITE_MATRIX = sympy.Matrix(
    [[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]]
)

HYPOTHESIS = settings(deadline=None, max_examples=40)

coordinates = st.floats(-10, 10, allow_nan=False, allow_infinity=False)


@st.composite
def spline_data(draw, max_segments=12):
    """Points and tangents of a Hermite spline: shapes (n+1, dim), n >= 1, dim 2 or 3."""
    n = draw(st.integers(1, max_segments))
    dim = draw(st.sampled_from([2, 3]))
    points = draw(arrays(np.float64, (n + 1, dim), elements=coordinates))
    tangents = draw(arrays(np.float64, (n + 1, dim), elements=coordinates))
    return points, tangents


def parameters(n, fractions):
    """Knots, a grid and hypothesis-drawn fractions of the domain [0, n]."""
    drawn = np.asarray(fractions, dtype=float) * n
    return np.concatenate([np.arange(n + 1.0), np.linspace(0, n, 7 * n + 1), drawn])


fractions = st.lists(st.floats(0, 1), min_size=1, max_size=30)


def geometry(points, tangents, k):
    """The geometry vector [P_k, P_{k+1}, DP_k, DP_{k+1}] of segment k, shape (4, dim)."""
    return np.array([points[k], points[k + 1], tangents[k], tangents[k + 1]])


# ------------------------------------------------------------------ the SymPy derivation


def test_boundary_matrix_equals_the_chapter():
    assert hermite_boundary_matrix() == CHAPTER_BOUNDARY_MATRIX


def test_boundary_matrix_maps_coefficients_to_the_boundary_conditions():
    # Eq. 7.7 for a general cubic, derived here from eq. 7.4 without the module.
    a3, a2, a1, a0 = sympy.symbols("a3 a2 a1 a0")
    cubic = a3 * LAM**3 + a2 * LAM**2 + a1 * LAM + a0
    slope = sympy.diff(cubic, LAM)
    conditions = sympy.Matrix(
        [cubic.subs(LAM, 0), cubic.subs(LAM, 1), slope.subs(LAM, 0), slope.subs(LAM, 1)]
    )
    coefficients = sympy.Matrix([a3, a2, a1, a0])
    assert sympy.expand(hermite_boundary_matrix() * coefficients - conditions) == sympy.zeros(4, 1)


def test_hermite_matrix_equals_the_standard_result():
    assert hermite_matrix() == STANDARD_HERMITE_MATRIX


def test_hermite_matrix_is_the_inverse_of_the_boundary_matrix():
    assert hermite_matrix() * hermite_boundary_matrix() == sympy.eye(4)
    assert hermite_boundary_matrix() * hermite_matrix() == sympy.eye(4)


def test_derivations_are_cached_and_immutable():
    assert hermite_matrix() is hermite_matrix()
    assert hermite_blending() is hermite_blending()
    with pytest.raises(TypeError):
        hermite_matrix()[0, 0] = 5


def test_blending_functions_are_the_row_times_the_hermite_matrix():
    row = sympy.Matrix([[LAM**3, LAM**2, LAM, 1]]) * STANDARD_HERMITE_MATRIX
    blending = hermite_blending()
    assert len(blending) == 4
    for ours, expected in zip(blending, row):
        assert sympy.expand(ours - expected) == 0


def test_blending_functions_satisfy_the_boundary_conditions():
    # Eq. 7.7: H_i is 1 in the i-th condition [P(0), P(1), P'(0), P'(1)] and 0 in the others.
    for i, h in enumerate(hermite_blending()):
        slope = sympy.diff(h, LAM)
        values = [h.subs(LAM, 0), h.subs(LAM, 1), slope.subs(LAM, 0), slope.subs(LAM, 1)]
        assert values == [1 if j == i else 0 for j in range(4)]


def test_position_blending_functions_sum_to_one():
    h0, h1, _, _ = hermite_blending()
    assert sympy.expand(h0 + h1) == 1


def test_every_blending_function_is_a_cubic():
    # The "Note on the chapter": eq. 7.3 sums to 3, not to n.
    for h in hermite_blending():
        assert sympy.Poly(h, LAM).degree() == 3


def test_docstring_examples_run():
    result = doctest.testmod(course.hermite, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0
    assert result.failed == 0


def test_import_does_not_load_sympy():
    code = "import sys, course.hermite; assert 'sympy' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True)


# ------------------------------------------------------------------ numeric blending


@HYPOTHESIS
@given(st.lists(st.floats(0, 1), min_size=1, max_size=20))
def test_lambdified_blending_equals_sympy(lams):
    ours = HermiteSpline.basis(lams)
    expected = np.array(
        [[float(h.subs(LAM, sympy.Float(lam, 30))) for h in hermite_blending()] for lam in lams]
    )
    assert ours.shape == (len(lams), 4)
    np.testing.assert_allclose(ours, expected, rtol=0, atol=1e-14)


def test_blending_of_a_scalar_has_shape_4():
    assert HermiteSpline.basis(0.25).shape == (4,)
    np.testing.assert_array_equal(HermiteSpline.basis(0.0), [1.0, 0.0, 0.0, 0.0])


@HYPOTHESIS
@given(spline_data(), fractions)
def test_spline_equals_blending_functions_times_geometry(data, fracs):
    points, tangents = data
    spline = HermiteSpline(points, tangents)
    u = parameters(spline.n, fracs)
    segment = np.minimum(np.floor(u).astype(int), spline.n - 1)
    weights = HermiteSpline.basis(u - segment)
    expected = np.array(
        [w @ geometry(points, tangents, k) for w, k in zip(weights, segment)]
    )
    np.testing.assert_allclose(spline(u), expected, rtol=0, atol=1e-12)


# ------------------------------------------------------------------ SciPy oracle


@HYPOTHESIS
@given(spline_data(), fractions)
def test_matches_scipy_cubic_hermite_spline(data, fracs):
    points, tangents = data
    spline = HermiteSpline(points, tangents)
    n = len(points) - 1
    reference = CubicHermiteSpline(np.arange(n + 1), points, tangents)
    u = parameters(n, fracs)
    np.testing.assert_allclose(spline(u), reference(u), rtol=0, atol=1e-10)
    np.testing.assert_allclose(spline.derivative()(u), reference(u, 1), rtol=0, atol=1e-10)
    second = spline.derivative().derivative()
    np.testing.assert_allclose(second(u), reference(u, 2), rtol=0, atol=1e-9)
    for nu in (1, 2, 3):
        np.testing.assert_allclose(spline(u, nu=nu), reference(u, nu), rtol=0, atol=1e-9)


def test_attributes():
    points = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [2.0, 0.0, 1.0], [4.0, 1.0, 1.0]])
    tangents = np.ones_like(points)
    spline = HermiteSpline(points.tolist(), tangents)
    assert spline.n == 3
    assert spline.domain == (0.0, 3.0)
    assert spline.coefficients.shape == (3, 4, 3)
    np.testing.assert_array_equal(spline.points, points)
    np.testing.assert_array_equal(spline.tangents, tangents)
    # Coefficients are ascending local powers: c_0 = P_k, c_1 = DP_k (eq. 7.4 at λ = 0).
    np.testing.assert_array_equal(spline.coefficients[:, 0], points[:-1])
    np.testing.assert_array_equal(spline.coefficients[:, 1], tangents[:-1])
    assert spline.derivative().degree == 2
    assert spline.derivative().derivative().degree == 1
    assert spline.derivative(2).degree == 1


def test_result_shapes():
    spline = HermiteSpline([[0, 0], [1, 1], [2, 0]], [[1, 0], [1, 0], [1, 0]])
    assert spline(0.5).shape == (2,)
    assert spline([0.5]).shape == (1, 2)
    assert spline(np.linspace(0, 2, 12).reshape(3, 4)).shape == (3, 4, 2)
    assert spline.derivative()(1.5).shape == (2,)
    assert spline(np.array([])).shape == (0, 2)


def test_round_off_outside_the_domain_is_clipped():
    points = np.array([[0.0, 0.0], [1.0, 1.0], [3.0, 0.0]])
    spline = HermiteSpline(points, np.zeros_like(points))
    np.testing.assert_array_equal(spline(2.0 * (1 + 1e-14)), points[-1])
    np.testing.assert_array_equal(spline(-1e-14), points[0])


# ------------------------------------------------------------------ properties


@HYPOTHESIS
@given(spline_data())
def test_interpolates_points_and_tangents(data):
    points, tangents = data
    spline = HermiteSpline(points, tangents)
    knots = np.arange(spline.n + 1.0)
    np.testing.assert_allclose(spline(knots), points, rtol=0, atol=1e-12)
    np.testing.assert_allclose(spline.derivative()(knots), tangents, rtol=0, atol=1e-12)


@HYPOTHESIS
@given(spline_data())
def test_is_c1_at_the_points(data):
    # The left-hand limits at u = k come from segment k-1 at s = 1, which the evaluator
    # (half-open segments) never uses at a knot: check them on the coefficients.
    points, tangents = data
    c = HermiteSpline(points, tangents).coefficients
    powers = np.arange(4.0)[None, :, None]
    end_value = c.sum(axis=1)
    end_slope = (c * powers).sum(axis=1)
    np.testing.assert_allclose(end_value, points[1:], rtol=0, atol=1e-12)
    np.testing.assert_allclose(end_slope, tangents[1:], rtol=0, atol=1e-12)
    np.testing.assert_allclose(end_value[:-1], c[1:, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(end_slope[:-1], c[1:, 1], rtol=0, atol=1e-12)


@HYPOTHESIS
@given(
    spline_data(),
    st.data(),
    st.sampled_from(["points", "tangents"]),
    st.floats(0.5, 5.0),
    st.sampled_from([-1.0, 1.0]),
)
def test_local_control(data, draw, which, size, sign):
    # Moving P_k or DP_k changes segments k-1 and k only (section 7.3.2).
    points, tangents = data
    n = len(points) - 1
    k = draw.draw(st.integers(0, n))
    moved = {"points": points.copy(), "tangents": tangents.copy()}
    moved[which][k] += sign * size
    before = HermiteSpline(points, tangents)
    after = HermiteSpline(moved["points"], moved["tangents"])
    affected = {j for j in (k - 1, k) if 0 <= j < n}
    for j in range(n):
        same = np.array_equal(before.coefficients[j], after.coefficients[j])
        assert same == (j not in affected), f"segment {j} after moving {which}[{k}]"
    u = np.linspace(0, n, 40 * n + 1)
    # Strictly outside: u = k + 1 = n still belongs to the (closed) last segment k.
    outside = (u < k - 1) | (u > k + 1)
    np.testing.assert_array_equal(before(u[outside]), after(u[outside]))
    for j in affected:
        mid = j + 0.5
        assert not np.allclose(before(mid), after(mid), rtol=0, atol=1e-3)


# ------------------------------------------------------------------ cardinal tangents


def naive_cardinal_tangents(points, tension):
    """The cardinal-spline tangents written out point by point."""
    points = np.asarray(points, dtype=float)
    n = len(points) - 1
    tangents = []
    for k in range(n + 1):
        if k == 0:
            tangents.append((1 - tension) * (points[1] - points[0]))
        elif k == n:
            tangents.append((1 - tension) * (points[n] - points[n - 1]))
        else:
            tangents.append((1 - tension) / 2 * (points[k + 1] - points[k - 1]))
    return np.array(tangents)


@HYPOTHESIS
@given(spline_data(), st.floats(0, 1))
def test_cardinal_tangents_match_the_formula(data, tension):
    points, _ = data
    np.testing.assert_allclose(
        cardinal_tangents(points, tension), naive_cardinal_tangents(points, tension),
        rtol=0, atol=1e-12,
    )


def test_cardinal_tangents_default_is_catmull_rom_and_tension_one_is_zero():
    points = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0]])
    np.testing.assert_allclose(cardinal_tangents(points), naive_cardinal_tangents(points, 0.0))
    np.testing.assert_array_equal(cardinal_tangents(points, tension=1), np.zeros_like(points))
    assert cardinal_tangents(points, tension=np.float32(0.5)).shape == points.shape


@HYPOTHESIS
@given(spline_data(), st.floats(0, 1))
def test_cardinal_spline_interpolates_and_is_c1(data, tension):
    points, _ = data
    tangents = naive_cardinal_tangents(points, tension)
    spline = HermiteSpline(points, cardinal_tangents(points, tension))
    n = spline.n
    reference = CubicHermiteSpline(np.arange(n + 1), points, tangents)
    knots = np.arange(n + 1.0)
    np.testing.assert_allclose(spline(knots), points, rtol=0, atol=1e-12)
    # Left and right derivatives agree at each interior point, and equal the tangent.
    left = spline.derivative()(knots[1:-1] - 1e-9)
    right = spline.derivative()(knots[1:-1])
    np.testing.assert_allclose(left, right, rtol=0, atol=1e-6)
    np.testing.assert_allclose(right, tangents[1:-1], rtol=0, atol=1e-12)
    np.testing.assert_allclose(spline.derivative()(knots), reference(knots, 1), atol=1e-10)


#: The classical Catmull-Rom matrix, for P(s) = ½ [1 s s² s³] C [P_{k-1} P_k P_{k+1} P_{k+2}].
CATMULL_ROM = 0.5 * np.array([[0, 2, 0, 0], [-1, 0, 1, 0], [2, -5, 4, -1], [-1, 3, -3, 1]])


@HYPOTHESIS
@given(spline_data(), fractions)
def test_catmull_rom_matches_the_classical_form_on_interior_segments(data, fracs):
    points, _ = data
    spline = catmull_rom(points)
    assert isinstance(spline, HermiteSpline)
    n = spline.n
    for k in range(1, n - 1):
        s = np.asarray(fracs)
        powers = s[:, None] ** np.arange(4)
        expected = powers @ CATMULL_ROM @ points[k - 1:k + 3]
        np.testing.assert_allclose(spline(k + s), expected, rtol=0, atol=1e-10)


@HYPOTHESIS
@given(arrays(np.float64, (2, 3), elements=coordinates), fractions)
def test_catmull_rom_through_two_points_is_the_segment_at_constant_speed(points, fracs):
    s = np.asarray(fracs)
    expected = points[0] + s[:, None] * (points[1] - points[0])
    np.testing.assert_allclose(catmull_rom(points)(s), expected, rtol=0, atol=1e-12)


# ------------------------------------------------------------------ bad input

GOOD_POINTS = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]
GOOD_TANGENTS = [[1.0, 0.0], [1.0, 0.0], [1.0, 0.0]]
SPLINE = HermiteSpline(GOOD_POINTS, GOOD_TANGENTS)

BAD_INPUTS = {
    "tangents one row short": (lambda: HermiteSpline(GOOD_POINTS, GOOD_TANGENTS[:2]),
                               ValueError, "tangents"),
    "tangents 3-D for 2-D points": (lambda: HermiteSpline(GOOD_POINTS, np.ones((3, 3))),
                                    ValueError, "tangents"),
    "one point": (lambda: HermiteSpline([[0.0, 0.0]], [[1.0, 0.0]]), ValueError, "points"),
    "no points": (lambda: HermiteSpline(np.empty((0, 2)), np.empty((0, 2))), ValueError, "points"),
    "points 1-D": (lambda: HermiteSpline([0.0, 1.0, 2.0], [1.0, 1.0, 1.0]), ValueError, "points"),
    "points with 4 coordinates": (lambda: HermiteSpline(np.ones((3, 4)), np.ones((3, 4))),
                                  ValueError, "points"),
    "points with 1 coordinate": (lambda: HermiteSpline(np.ones((3, 1)), np.ones((3, 1))),
                                 ValueError, "points"),
    "tangents with 4 coordinates": (lambda: HermiteSpline(GOOD_POINTS, np.ones((3, 4))),
                                    ValueError, "tangents"),
    "ragged points": (lambda: HermiteSpline([[0.0, 0.0], [1.0]], GOOD_TANGENTS[:2]),
                      ValueError, "points"),
    "NaN in points": (lambda: HermiteSpline([[0.0, np.nan], [1.0, 1.0]], GOOD_TANGENTS[:2]),
                      ValueError, "points"),
    "inf in tangents": (lambda: HermiteSpline(GOOD_POINTS, [[1.0, 0.0], [np.inf, 0], [1, 0]]),
                        ValueError, "tangents"),
    "string points": (lambda: HermiteSpline("points", GOOD_TANGENTS), TypeError, "points"),
    "None tangents": (lambda: HermiteSpline(GOOD_POINTS, None), TypeError, "tangents"),
    "symbolic points": (lambda: HermiteSpline([[LAM, 0], [1, 1]], GOOD_TANGENTS[:2]),
                        TypeError, "points"),
    "complex tangents": (lambda: HermiteSpline(GOOD_POINTS, np.ones((3, 2)) * 1j),
                         TypeError, "tangents"),
    "lam above the domain": (lambda: SPLINE(2.1), ValueError, "lam"),
    "lam below the domain": (lambda: SPLINE([0.5, -0.001]), ValueError, "lam"),
    "lam NaN": (lambda: SPLINE(np.nan), ValueError, "lam"),
    "lam infinite": (lambda: SPLINE([np.inf]), ValueError, "lam"),
    "lam a string": (lambda: SPLINE("1.0"), TypeError, "lam"),
    "lam complex": (lambda: SPLINE(1 + 0j), TypeError, "lam"),
    "lam None": (lambda: SPLINE(None), TypeError, "lam"),
    "derivative lam outside": (lambda: SPLINE.derivative()(3.0), ValueError, "lam"),
    "derivative lam a string": (lambda: SPLINE.derivative()("a"), TypeError, "lam"),
    "nu negative": (lambda: SPLINE(0.5, nu=-1), ValueError, "nu"),
    "nu a float": (lambda: SPLINE(0.5, nu=1.5), TypeError, "nu"),
    "derivative nu negative": (lambda: SPLINE.derivative(-2), ValueError, "nu"),
    "blending lam above 1": (lambda: HermiteSpline.basis(1.5), ValueError, "lam"),
    "blending lam a string": (lambda: HermiteSpline.basis("x"), TypeError, "lam"),
    "tension negative": (lambda: cardinal_tangents(GOOD_POINTS, -0.1), ValueError, "tension"),
    "tension above 1": (lambda: cardinal_tangents(GOOD_POINTS, 1.5), ValueError, "tension"),
    "tension NaN": (lambda: cardinal_tangents(GOOD_POINTS, float("nan")), ValueError, "tension"),
    "tension infinite": (lambda: cardinal_tangents(GOOD_POINTS, np.inf), ValueError, "tension"),
    "tension a string": (lambda: cardinal_tangents(GOOD_POINTS, "0.5"), TypeError, "tension"),
    "tension None": (lambda: cardinal_tangents(GOOD_POINTS, None), TypeError, "tension"),
    "tension a bool": (lambda: cardinal_tangents(GOOD_POINTS, True), TypeError, "tension"),
    "tension complex": (lambda: cardinal_tangents(GOOD_POINTS, 0.5j), TypeError, "tension"),
    "tension an array": (lambda: cardinal_tangents(GOOD_POINTS, [0.5]), TypeError, "tension"),
    "cardinal one point": (lambda: cardinal_tangents([[0.0, 0.0]]), ValueError, "points"),
    "cardinal NaN": (lambda: cardinal_tangents([[0.0, 0.0], [np.nan, 1]]), ValueError, "points"),
    "cardinal strings": (lambda: cardinal_tangents([["a", "b"], ["c", "d"]]), TypeError, "points"),
    "catmull_rom one point": (lambda: catmull_rom([[0.0, 0.0, 0.0]]), ValueError, "points"),
}


@pytest.mark.parametrize("case", sorted(BAD_INPUTS))
def test_bad_input_is_refused_with_a_message_naming_the_argument(case):
    call, error, name = BAD_INPUTS[case]
    with pytest.raises(error) as info:
        call()
    assert str(info.value).startswith(f"{name} "), str(info.value)


def test_too_few_points_cites_the_rule():
    with pytest.raises(ValueError, match="two points"):
        HermiteSpline([[0.0, 0.0]], [[1.0, 0.0]])


def test_shape_mismatch_cites_eq_7_7():
    with pytest.raises(ValueError, match="one tangent DP_k per point P_k"):
        HermiteSpline(GOOD_POINTS, GOOD_TANGENTS[:2])
