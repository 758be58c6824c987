"""Tests of course.bezier (section 7.4, eq. 7.11-7.15).

Three kinds: the SymPy derivations against the chapter's formulas typed in here; the
numeric classes against oracles (a naive de Casteljau, SciPy's BPoly, a naive double sum
of eq. 7.15, a 50-digit evaluation); the properties of section 7.4.2 on hypothesis
inputs; and every bad input.
"""

import math
import subprocess
import sys

import mpmath
import numpy as np
import pytest
import sympy
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.interpolate import BPoly

import course.bezier as bz
from course import _bezier_kernel
from course.bezier import BezierCurve, bernstein, bernstein_recursive, bezier_matrix
from course.bezier_surface import BezierSurface

LAM = sympy.Symbol("lambda")
SETTINGS = settings(deadline=None, max_examples=40)

# ---------------------------------------------------------------------------------------
# Strategies and naive references
# ---------------------------------------------------------------------------------------

coordinate = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
unit = st.floats(0, 1, allow_nan=False)


@st.composite
def control_polygons(draw, min_degree=1, max_degree=14, dims=(2, 3)):
    degree = draw(st.integers(min_degree, max_degree))
    dim = draw(st.sampled_from(dims))
    return draw(arrays(np.float64, (degree + 1, dim), elements=coordinate))


parameters = arrays(np.float64, st.integers(1, 25), elements=unit)


def assert_close(actual, expected, atol):
    np.testing.assert_allclose(actual, expected, rtol=0, atol=atol)


def scale(points):
    return max(1.0, float(np.abs(points).max()))


def naive_de_casteljau(points, lam):
    """The construction written out once, point by point (one parameter)."""
    level = [np.asarray(p, dtype=float) for p in points]
    while len(level) > 1:
        level = [(1 - lam) * a + lam * b for a, b in zip(level[:-1], level[1:])]
    return level[0]


def naive_curve(points, lams):
    return np.array([naive_de_casteljau(points, lam) for lam in lams])


def naive_basis(n, lam):
    """Eq. 7.12 with the binomial of eq. 7.13 typed in from the chapter."""
    return np.array([math.comb(n, i) * lam**i * (1 - lam) ** (n - i) for i in range(n + 1)])


def naive_surface(grid, lam, gam):
    """The double sum of eq. 7.15, term by term."""
    m, n = grid.shape[0] - 1, grid.shape[1] - 1
    bu, bv = naive_basis(m, lam), naive_basis(n, gam)
    return sum(grid[i, j] * bu[i] * bv[j] for i in range(m + 1) for j in range(n + 1))


def mp_curve(points, lams):
    """Eq. 7.11 in 50-digit arithmetic at the exact double parameters."""
    with mpmath.workdps(50):
        n = points.shape[0] - 1
        exact = [[mpmath.mpf(float(v)) for v in row] for row in points]
        out = np.empty((len(lams), points.shape[1]))
        binomials = [mpmath.mpf(math.comb(n, i)) for i in range(n + 1)]
        columns = [[p[k] for p in exact] for k in range(points.shape[1])]
        for row, lam in enumerate(lams):
            lam = mpmath.mpf(float(lam))
            mu = 1 - lam
            lam_powers, mu_powers = [mpmath.mpf(1)], [mpmath.mpf(1)]
            for _ in range(n):
                lam_powers.append(lam_powers[-1] * lam)
                mu_powers.append(mu_powers[-1] * mu)
            weights = [c * a * b for c, a, b in zip(binomials, lam_powers, mu_powers[::-1])]
            for k, column in enumerate(columns):
                out[row, k] = float(mpmath.fdot(weights, column))
    return out


def convex_hull_2d(points):
    """Andrew's monotone chain: hull vertices in counter-clockwise order."""
    pts = sorted(map(tuple, points))

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def half(sequence):
        chain = []
        for p in sequence:
            while len(chain) >= 2 and cross(chain[-2], chain[-1], p) <= 0:
                chain.pop()
            chain.append(p)
        return chain

    lower, upper = half(pts), half(reversed(pts))
    return np.array(lower[:-1] + upper[:-1])


# ---------------------------------------------------------------------------------------
# SymPy derivations against the chapter
# ---------------------------------------------------------------------------------------


def test_cubic_blending_functions_are_those_of_eq_7_12():
    typed = [(1 - LAM) ** 3, 3 * LAM * (1 - LAM) ** 2, 3 * LAM**2 * (1 - LAM), LAM**3]
    for i, expected in enumerate(typed):
        assert sympy.expand(bernstein(i, 3) - expected) == 0


@pytest.mark.parametrize("n", range(9))
def test_bernstein_is_binomial_times_powers(n):
    for i in range(n + 1):
        expected = math.factorial(n) // (math.factorial(i) * math.factorial(n - i))
        assert sympy.expand(bernstein(i, n) - expected * LAM**i * (1 - LAM) ** (n - i)) == 0
        assert bernstein(i, n).free_symbols <= {LAM}


def test_bernstein_is_a_real_polynomial():
    # Property e of 7.4.2: rational (hence real) coefficients, in the chapter's λ.
    for i in range(6):
        poly = sympy.Poly(bernstein(i, 5), LAM)
        assert all(c.is_rational for c in poly.coeffs())


@pytest.mark.parametrize("n", range(9))
def test_bernstein_recursive_equals_bernstein(n):
    for i in range(n + 1):
        assert sympy.expand(bernstein_recursive(i, n) - bernstein(i, n)) == 0


def test_recursion_as_printed_in_eq_7_14_holds_and_the_swapped_one_does_not():
    for n in range(2, 8):
        for i in range(1, n):
            printed = (1 - LAM) * bernstein(i, n - 1) + LAM * bernstein(i - 1, n - 1)
            swapped = LAM * bernstein(i, n - 1) + (1 - LAM) * bernstein(i - 1, n - 1)
            assert sympy.expand(printed - bernstein(i, n)) == 0
            if 2 * i != n:  # the swap only agrees by symmetry in the middle
                assert sympy.expand(swapped - bernstein(i, n)) != 0
    for n in range(5):  # the end cases printed beneath eq. 7.14
        assert sympy.expand(bernstein_recursive(n, n) - LAM**n) == 0
        assert sympy.expand(bernstein_recursive(0, n) - (1 - LAM) ** n) == 0


def test_cubic_bezier_matrix():
    # The cubic Bézier matrix in the [λ^3 λ^2 λ 1] convention of eq. 7.5.
    expected = sympy.Matrix([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]])
    assert bezier_matrix(3) == expected


@pytest.mark.parametrize("n", range(7))
def test_bezier_matrix_reproduces_the_curve_symbolically(n):
    points = sympy.symbols(f"P0:{n + 1}")
    row = sympy.Matrix([[LAM ** (n - r) for r in range(n + 1)]])
    via_matrix = (row * bezier_matrix(n) * sympy.Matrix(points))[0]
    via_sum = sum(p * bernstein(i, n) for i, p in enumerate(points))
    assert sympy.expand(via_matrix - via_sum) == 0


def test_bezier_matrix_reproduces_the_curve_numerically():
    points = np.random.default_rng(3).uniform(-5, 5, (6, 3))
    lam = np.linspace(0, 1, 17)
    matrix = np.array(bezier_matrix(5), dtype=float)
    powers = lam[:, None] ** np.arange(5, -1, -1)
    assert_close(powers @ matrix @ points, BezierCurve(points)(lam), atol=1e-12)


@pytest.mark.parametrize("n", range(9))
def test_nested_form_is_eq_7_11(n):
    # The fast evaluator's SymPy form, multiplied back by μ^n with t = λ/μ, is eq. 7.11.
    t, a, c, nested = _bezier_kernel.nested_form(n)
    assert list(c) == [math.comb(n, i) for i in range(n + 1)]
    points = sympy.symbols(f"P0:{n + 1}")
    mu = 1 - LAM
    coefficients = {a[i]: c[i] * points[i] for i in range(n + 1)}
    back = sympy.cancel(mu**n * nested.subs(coefficients).subs(t, LAM / mu))
    eq_7_11 = sum(p * bernstein(i, n) for i, p in enumerate(points))
    assert sympy.expand(back - eq_7_11) == 0


@pytest.mark.parametrize("n", [0, 1, 4, 9])
def test_curve_equals_the_sympy_sum_of_eq_7_11(n):
    points = np.random.default_rng(n).uniform(-3, 3, (n + 1, 2))
    lams = [sympy.Rational(k, 11) for k in range(12)]
    exact = [
        [float(sum(sympy.Rational(points[i, k]) * bernstein(i, n)
                   for i in range(n + 1)).subs(LAM, v)) for k in range(2)]
        for v in lams
    ]
    ours = BezierCurve(points)(np.array([float(v) for v in lams]))
    assert_close(ours, exact, atol=1e-13)


@pytest.mark.parametrize("n", [0, 2, 5, 8])
def test_basis_equals_sympy_bernstein(n):
    lam = np.linspace(0, 1, 9)
    expected = [[float(bernstein(i, n).subs(LAM, v)) for i in range(n + 1)] for v in lam]
    assert_close(BezierCurve(np.zeros((n + 1, 2))).basis(lam), expected, atol=1e-15)


def test_first_build_after_clearing_the_caches_gives_the_same_curve():
    points = np.random.default_rng(1).random((21, 3))
    lam = np.linspace(0, 1, 33)
    before = BezierCurve(points)(lam)
    bz.clear_caches()
    np.testing.assert_array_equal(BezierCurve(points)(lam), before)


def test_import_does_not_import_sympy():
    code = "import sys, course.bezier; assert 'sympy' not in sys.modules, 'sympy imported'"
    subprocess.run([sys.executable, "-c", code], check=True)


# ---------------------------------------------------------------------------------------
# Oracles
# ---------------------------------------------------------------------------------------


@SETTINGS
@given(control_polygons(), parameters)
def test_curve_matches_naive_de_casteljau(points, lam):
    assert_close(BezierCurve(points)(lam), naive_curve(points, lam), atol=1e-10 * scale(points))


@SETTINGS
@given(control_polygons(min_degree=0), parameters)
def test_curve_matches_scipy_bpoly(points, lam):
    reference = BPoly(points[:, None, :], [0, 1])(lam)
    assert_close(BezierCurve(points)(lam), reference, atol=1e-10 * scale(points))


@settings(deadline=None, max_examples=25)
@given(control_polygons(), parameters, st.integers(1, 9))
def test_chunks_and_mixed_halves_match_de_casteljau(points, lam, chunk):
    # Tiny chunks put parameters on both sides of 1/2 into one chunk, in any order.
    lam = np.concatenate([lam, 1 - lam[::-1], [0.5, 0.0, 1.0]])
    curve = BezierCurve(points)
    expected = naive_curve(points, lam)
    original = _bezier_kernel.CHUNK
    _bezier_kernel.CHUNK = chunk
    try:
        ours = curve(lam)
    finally:
        _bezier_kernel.CHUNK = original
    assert_close(ours, expected, atol=1e-10 * scale(points))


def test_large_unsorted_input_matches_vectorised_de_casteljau():
    rng = np.random.default_rng(7)
    points = rng.uniform(-1, 1, (13, 3))
    lam = rng.random(3 * _bezier_kernel.CHUNK + 5)
    level = np.repeat(points[None], lam.size, axis=0)  # (m, n+1, dim)
    while level.shape[1] > 1:
        level = (1 - lam)[:, None, None] * level[:, :-1] + lam[:, None, None] * level[:, 1:]
    assert_close(BezierCurve(points)(lam), level[:, 0], atol=1e-13)


@SETTINGS
@given(control_polygons(max_degree=10), parameters)
def test_basis_matches_naive_eq_7_12(points, lam):
    n = points.shape[0] - 1
    curve = BezierCurve(points)
    expected = np.array([naive_basis(n, v) for v in lam])
    assert_close(curve.basis(lam), expected, atol=1e-12)
    assert_close(curve.basis(lam) @ points, curve(lam), atol=1e-10 * scale(points))


@SETTINGS
@given(control_polygons(min_degree=0), parameters)
def test_derivative_matches_bpoly_derivative(points, lam):
    hodograph = BezierCurve(points).derivative()
    assert hodograph.degree == max(points.shape[0] - 2, 0)
    reference = BPoly(points[:, None, :], [0, 1]).derivative()(lam)
    assert_close(hodograph(lam), reference, atol=1e-10 * scale(points) * max(1, points.shape[0]))


def test_derivative_of_a_point_is_the_origin():
    hodograph = BezierCurve([[1.0, 2.0, 3.0]]).derivative()
    assert hodograph.degree == 0
    np.testing.assert_array_equal(hodograph(np.linspace(0, 1, 4)), np.zeros((4, 3)))


@SETTINGS
@given(control_polygons(), unit, parameters)
def test_split_halves_reproduce_the_curve(points, at, s):
    curve = BezierCurve(points)
    left, right = curve.split(at)
    assert left.degree == right.degree == curve.degree
    atol = 1e-10 * scale(points)
    assert_close(left(s), naive_curve(points, at * s), atol=atol)
    assert_close(right(s), naive_curve(points, at + (1 - at) * s), atol=atol)


@SETTINGS
@given(control_polygons(min_degree=0), parameters)
def test_elevate_gives_the_same_curve(points, lam):
    curve = BezierCurve(points)
    higher = curve.elevate()
    assert higher.degree == curve.degree + 1
    assert_close(higher(lam), naive_curve(points, lam), atol=1e-10 * scale(points))
    np.testing.assert_array_equal(higher.control_points[[0, -1]], points[[0, -1]])


@SETTINGS
@given(control_polygons(max_degree=8), unit)
def test_de_casteljau_levels(points, lam):
    curve = BezierCurve(points)
    point, levels = curve.de_casteljau(lam)
    n = curve.degree
    assert [level.shape for level in levels] == [(n + 1 - r, points.shape[1]) for r in range(n + 1)]
    np.testing.assert_array_equal(levels[0], points)
    np.testing.assert_array_equal(levels[-1][0], point)
    for previous, level in zip(levels[:-1], levels[1:]):
        expected = (1 - lam) * previous[:-1] + lam * previous[1:]
        assert_close(level, expected, atol=1e-12 * scale(points))
    assert_close(point, curve(lam), atol=1e-10 * scale(points))


def test_degree_40_within_2e_15_of_a_50_digit_evaluation():
    left_errors = []
    for seed in range(4):
        rng = np.random.default_rng(seed)
        points = rng.uniform(-1, 1, (41, 3))
        curve = BezierCurve(points)
        size = np.abs(points).max()
        lam = np.concatenate([rng.random(250), np.linspace(0, 1, 101)])
        error = np.abs(curve(lam) - mp_curve(points, lam)) / size
        assert error.max() <= 2e-15
        # Sorted chunks that lie wholly on one side of 1/2, close to it.
        near = np.linspace(0.5, 0.75, 40)[1:]
        assert np.abs(curve(near) - mp_curve(points, near)).max() <= 2e-15 * size
        assert np.abs(curve(1 - near) - mp_curve(points, 1 - near)).max() <= 2e-15 * size
        left_errors.append(error[lam < 0.5])
    # The rounding of 1 - λ (λ < 1/2) is corrected: without the correction, or with it
    # the wrong way round, this pooled root-mean-square error is 1.9e-16; with it 1.2e-16.
    left = np.concatenate(left_errors)
    assert np.sqrt(np.mean(left**2)) <= 1.5e-16


# ---------------------------------------------------------------------------------------
# Properties of section 7.4.2
# ---------------------------------------------------------------------------------------


@SETTINGS
@given(control_polygons(max_degree=8))
def test_a_degree_is_one_less_than_the_number_of_points(points):
    curve = BezierCurve(points)
    n = curve.degree
    assert n == points.shape[0] - 1
    samples = curve(np.linspace(0, 1, n + 2))  # the (n+1)-th difference of a degree-n polynomial
    assert_close(np.diff(samples, n=n + 1, axis=0), 0, atol=1e-12 * 2 ** (n + 1) * scale(points))


def test_a_degree_is_not_lower_for_generic_points():
    points = np.random.default_rng(4).uniform(-1, 1, (7, 3))
    samples = BezierCurve(points)(np.linspace(0, 1, 7))
    assert np.abs(np.diff(samples, n=6, axis=0)).max() > 1e-3


@SETTINGS
@given(control_polygons(min_degree=0))
def test_b_passes_through_first_and_last_points(points):
    curve = BezierCurve(points)
    np.testing.assert_array_equal(curve(0.0), points[0])
    np.testing.assert_array_equal(curve(1.0), points[-1])


@SETTINGS
@given(control_polygons())
def test_c_end_tangents_along_the_first_and_last_legs(points):
    n = points.shape[0] - 1
    hodograph = BezierCurve(points).derivative()
    atol = 1e-12 * n * scale(points)
    assert_close(hodograph(0.0), n * (points[1] - points[0]), atol=atol)
    assert_close(hodograph(1.0), n * (points[-1] - points[-2]), atol=atol)


@SETTINGS
@given(control_polygons(), parameters)
def test_d_inside_the_convex_hull_barycentric(points, lam):
    weights = BezierCurve(points).basis(lam)
    assert np.all(weights >= 0)
    assert_close(weights.sum(axis=1), 1.0, atol=1e-14)


@SETTINGS
@given(control_polygons(dims=(2,)), parameters)
def test_d_inside_the_convex_hull_geometric(points, lam):
    hull = convex_hull_2d(points)
    assume(len(hull) >= 3)
    curve_points = BezierCurve(points)(lam)
    size = scale(points)
    for a, b in zip(hull, np.roll(hull, -1, axis=0)):
        edge = b - a
        # Counter-clockwise hull: every point is on the left of every edge, or on it.
        cross = edge[0] * (curve_points[:, 1] - a[1]) - edge[1] * (curve_points[:, 0] - a[0])
        assert np.all(cross >= -1e-9 * size * np.hypot(*edge))


@SETTINGS
@given(st.integers(0, 20), parameters)
def test_e_basis_real_non_negative_partition_of_unity(n, lam):
    weights = BezierCurve(np.zeros((n + 1, 3))).basis(lam)
    assert weights.dtype == np.float64 and np.all(np.isfinite(weights))
    assert np.all(weights >= 0)
    assert_close(weights.sum(axis=1), 1.0, atol=1e-14)


# ---------------------------------------------------------------------------------------
# Shapes
# ---------------------------------------------------------------------------------------


def test_result_shapes():
    curve = BezierCurve(np.random.default_rng(0).random((4, 3)))
    assert curve(0.3).shape == (3,)
    assert curve([0.3]).shape == (1, 3)
    assert curve(np.zeros((2, 5))).shape == (2, 5, 3)
    assert curve(np.array([])).shape == (0, 3)
    assert curve.basis(0.3).shape == (4,)
    assert curve.basis(np.zeros((2, 5))).shape == (2, 5, 4)
    assert curve.degree == 3 and curve.dim == 3


def test_degree_zero_is_a_point():
    curve = BezierCurve([[1.0, -2.0]])
    np.testing.assert_array_equal(curve(np.linspace(0, 1, 5)), np.tile([1.0, -2.0], (5, 1)))
    np.testing.assert_array_equal(curve.basis([0.0, 0.4]), [[1.0], [1.0]])


def test_parameters_rounded_past_the_ends_are_clipped():
    points = np.random.default_rng(2).random((5, 2))
    curve = BezierCurve(points)
    np.testing.assert_array_equal(curve([-1e-14, 1 + 1e-14]), points[[0, -1]])


def test_control_points_are_copied():
    points = np.zeros((3, 2))
    curve = BezierCurve(points)
    points[:] = 1
    assert np.all(curve.control_points == 0)


# ---------------------------------------------------------------------------------------
# Surfaces (eq. 7.15)
# ---------------------------------------------------------------------------------------


@st.composite
def control_grids(draw):
    rows, cols = draw(st.integers(1, 6)), draw(st.integers(1, 6))
    dim = draw(st.sampled_from((2, 3)))
    return draw(arrays(np.float64, (rows, cols, dim), elements=coordinate))


@SETTINGS
@given(control_grids(), parameters, parameters)
def test_surface_grid_matches_naive_double_sum(grid, lam, gam):
    surface = BezierSurface(grid)
    expected = np.array([[naive_surface(grid, u, v) for v in gam] for u in lam])
    assert_close(surface(lam[:, None], gam[None, :]), expected, atol=1e-10 * scale(grid))
    assert_close(surface(lam[:, None], gam), expected, atol=1e-10 * scale(grid))


@SETTINGS
@given(control_grids(), parameters, st.data())
def test_surface_paired_parameters_match_naive_double_sum(grid, lam, data):
    gam = data.draw(arrays(np.float64, lam.shape, elements=unit))
    expected = np.array([naive_surface(grid, u, v) for u, v in zip(lam, gam)])
    surface = BezierSurface(grid)
    assert_close(surface(lam, gam), expected, atol=1e-10 * scale(grid))
    # A grid the other way round, (1, a) against (1, 1), takes the general path too.
    across = surface(lam[None, :], gam[:1, None])[0]
    assert_close(across, [naive_surface(grid, u, gam[0]) for u in lam], atol=1e-10 * scale(grid))


@SETTINGS
@given(control_grids())
def test_surface_passes_through_the_four_corners(grid):
    surface = BezierSurface(grid)
    for lam, i in ((0.0, 0), (1.0, -1)):
        for gam, j in ((0.0, 0), (1.0, -1)):
            assert_close(surface(lam, gam), grid[i, j], atol=1e-12 * scale(grid))


@SETTINGS
@given(control_grids(), parameters)
def test_surface_edges_are_bezier_curves(grid, lam):
    surface = BezierSurface(grid)
    atol = 1e-10 * scale(grid)
    assert_close(surface(lam, 0.0), BezierCurve(grid[:, 0])(lam), atol=atol)
    assert_close(surface(1.0, lam), BezierCurve(grid[-1, :])(lam), atol=atol)


def test_surface_broadcast_shapes():
    surface = BezierSurface(np.random.default_rng(0).random((3, 4, 3)))
    assert surface(0.2, 0.7).shape == (3,)
    assert surface(np.zeros(5), 0.3).shape == (5, 3)
    assert surface(np.zeros((5, 1)), np.zeros((1, 6))).shape == (5, 6, 3)
    assert surface(np.zeros((2, 5, 1)), np.zeros(6)).shape == (2, 5, 6, 3)
    assert surface.degree == (2, 3) and surface.dim == 3


def test_mesh_is_the_surface_on_a_grid():
    grid = np.random.default_rng(5).random((4, 3, 3))
    surface = BezierSurface(grid)
    x, y, z = surface.mesh(7, 5)
    assert x.shape == y.shape == z.shape == (7, 5)
    expected = surface(np.linspace(0, 1, 7)[:, None], np.linspace(0, 1, 5)[None, :])
    np.testing.assert_array_equal(np.stack([x, y, z], axis=-1), expected)


def test_mesh_of_a_planar_surface_gives_two_arrays():
    arrays_2d = BezierSurface(np.random.default_rng(5).random((2, 3, 2))).mesh(4, 6)
    assert len(arrays_2d) == 2 and arrays_2d[0].shape == (4, 6)


# ---------------------------------------------------------------------------------------
# Bad input: the type, and a message that names the argument
# ---------------------------------------------------------------------------------------

GOOD = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]])


@pytest.mark.parametrize(
    "points, error",
    [
        ([1.0, 2.0, 3.0], ValueError),  # 1-D
        (np.zeros((3, 4)), ValueError),  # 4 coordinates
        (np.zeros((3, 1)), ValueError),  # 1 coordinate
        (np.zeros((0, 2)), ValueError),  # no point
        (np.zeros((2, 3, 2)), ValueError),  # 3-D
        ([[0, 0], [1, np.nan]], ValueError),
        ([[0, 0], [np.inf, 1]], ValueError),
        ([[0, 0], [1]], ValueError),  # ragged
        ("points", TypeError),
        ([["a", "b"], ["c", "d"]], TypeError),
        ([[0, 1j], [1, 2]], TypeError),
        ([[sympy.Symbol("x"), 0], [1, 2]], TypeError),
        (np.zeros((bz.MAX_DEGREE + 2, 2)), ValueError),  # beyond the supported degree
    ],
)
def test_bad_control_points(points, error):
    with pytest.raises(error, match="control_points"):
        BezierCurve(points)


@pytest.mark.parametrize(
    "lam, error",
    [
        (1.5, ValueError),
        (-0.1, ValueError),
        ([0.2, 1.0 + 1e-6], ValueError),
        (np.nan, ValueError),
        ([0.5, np.inf], ValueError),
        ("half", TypeError),
        ([0.1, "x"], TypeError),
        (0.5 + 0.1j, TypeError),
        (None, TypeError),
    ],
)
@pytest.mark.parametrize("method", ["__call__", "basis"])
def test_bad_parameters(lam, error, method):
    with pytest.raises(error, match="lam"):
        getattr(BezierCurve(GOOD), method)(lam)


@pytest.mark.parametrize(
    "lam, error",
    [([0.1, 0.2], ValueError), (np.array([0.5]), ValueError), (1.2, ValueError),
     (np.nan, ValueError), ("x", TypeError)],
)
@pytest.mark.parametrize("method", ["de_casteljau", "split"])
def test_bad_single_parameter(lam, error, method):
    with pytest.raises(error, match="lam"):
        getattr(BezierCurve(GOOD), method)(lam)


def test_elevate_beyond_the_supported_degree():
    curve = BezierCurve(np.zeros((bz.MAX_DEGREE + 1, 2)))
    with pytest.raises(ValueError, match="control_points"):
        curve.elevate()


@pytest.mark.parametrize("function", [bernstein, bernstein_recursive])
@pytest.mark.parametrize(
    "i, n, error, name",
    [
        (4, 3, ValueError, "i"),
        (-1, 3, ValueError, "i"),
        (0, -1, ValueError, "n"),
        (1.5, 3, TypeError, "i"),
        ("1", 3, TypeError, "i"),
        ([1], 3, TypeError, "i"),
        (1, 3.5, TypeError, "n"),
        (True, 3, TypeError, "i"),
    ],
)
def test_bad_bernstein_indices(function, i, n, error, name):
    with pytest.raises(error, match=rf"\b{name}\b"):
        function(i, n)


def test_integral_floats_are_accepted_as_indices():
    assert bernstein(1.0, 3.0) == bernstein(1, 3)


@pytest.mark.parametrize("n, error", [(-1, ValueError), (2.5, TypeError), ("3", TypeError)])
def test_bad_bezier_matrix_degree(n, error):
    with pytest.raises(error, match=r"\bn\b"):
        bezier_matrix(n)


@pytest.mark.parametrize(
    "grid, error",
    [
        (np.zeros((3, 2)), ValueError),  # 2-D, not a grid
        (np.zeros((2, 2, 2, 3)), ValueError),  # 4-D
        (np.zeros((2, 2, 4)), ValueError),  # 4 coordinates
        (np.zeros((0, 3, 3)), ValueError),
        (np.zeros((3, 0, 3)), ValueError),
        (np.full((2, 2, 3), np.nan), ValueError),
        (np.zeros((bz.MAX_DEGREE + 2, 2, 3)), ValueError),
        ("grid", TypeError),
        (np.zeros((2, 2, 3), dtype=complex), TypeError),
    ],
)
def test_bad_control_grid(grid, error):
    with pytest.raises(error, match="control_grid"):
        BezierSurface(grid)


@pytest.mark.parametrize(
    "lam, gam, error, name",
    [
        (1.5, 0.5, ValueError, "lam"),
        (0.5, -0.5, ValueError, "gam"),
        (np.nan, 0.5, ValueError, "lam"),
        (0.5, [np.inf], ValueError, "gam"),
        ("x", 0.5, TypeError, "lam"),
        (0.5, "y", TypeError, "gam"),
        (np.zeros(3), np.zeros(4), ValueError, "lam and gam"),
    ],
)
def test_bad_surface_parameters(lam, gam, error, name):
    surface = BezierSurface(np.zeros((2, 3, 3)))
    with pytest.raises(error, match=name):
        surface(lam, gam)


@pytest.mark.parametrize(
    "nu, nv, error, name",
    [(1, 5, ValueError, "nu"), (5, 0, ValueError, "nv"), (2.5, 5, TypeError, "nu"),
     (5, "7", TypeError, "nv")],
)
def test_bad_mesh_sizes(nu, nv, error, name):
    with pytest.raises(error, match=name):
        BezierSurface(np.zeros((2, 3, 3))).mesh(nu, nv)


def test_domain_is_the_unit_interval_like_every_curve_class():
    curve = BezierCurve([[0.0, 0.0], [1.0, 1.0]])
    assert curve.domain == (0.0, 1.0)
    np.testing.assert_allclose(curve(np.array(curve.domain)), [[0.0, 0.0], [1.0, 1.0]])
