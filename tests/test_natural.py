"""Tests for course.natural: the chapter's equations (7.3.1), eq. 7.1-7.2, SciPy as oracle."""

import numpy as np
import pytest
import sympy
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from scipy.interpolate import CubicSpline

from course import natural
from course.curve import PiecewiseCurve
from course.natural import (
    PARAMETRIZATIONS,
    NaturalSpline,
    natural_spline_equations,
    solve_natural_spline_symbolically,
)

SETTINGS = settings(max_examples=40, deadline=None)
coordinate = st.floats(-100, 100, allow_nan=False, allow_infinity=False)


@st.composite
def spline_data(draw, min_points=2, max_points=25, parametrizations=PARAMETRIZATIONS):
    """Points (n+1, dim) and a parametrization whose chords are not wildly uneven."""
    dim = draw(st.sampled_from([2, 3]))
    count = draw(st.integers(min_points, max_points))
    points = draw(hnp.arrays(np.float64, (count, dim), elements=coordinate))
    parametrization = draw(st.sampled_from(parametrizations))
    if parametrization != "uniform":
        chords = np.linalg.norm(np.diff(points, axis=0), axis=1)
        assume(chords.min() > 1e-2 * max(chords.max(), 1.0))
    return points, parametrization


def scale_of(points):
    return max(float(np.ptp(points, axis=0).max()), 1.0)


def sample(spline, extra=200):
    """Parameters spread over the domain, the knots and points near the knots."""
    lo, hi = spline.domain
    near = np.clip(np.concatenate([spline.knots - 1e-9, spline.knots + 1e-9]), lo, hi)
    return np.concatenate([np.linspace(lo, hi, extra), spline.knots, near])


def horner(a, lam):
    """Σ_k a_k λ^k for coefficient rows a (4, dim) -- eq. 7.2 written out naively."""
    return sum(a[k] * lam**k for k in range(a.shape[0]))


# ---------------------------------------------------------------------------------------
# The chapter's equations (7.3.1)
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_equations_are_4n_in_4n_unknowns(n):
    system = natural_spline_equations(n)
    equations, unknowns = system
    assert len(equations) == 4 * n and len(set(equations)) == 4 * n
    assert len(unknowns) == 4 * n and len(set(unknowns)) == 4 * n
    assert all(isinstance(eq, sympy.Eq) for eq in equations)
    free = set().union(*(eq.free_symbols for eq in equations))
    assert free <= set(unknowns) | set(system.data)
    assert len(system.data) == n + 1 and len(system.labels) == 4 * n
    matrix, _ = sympy.linear_eq_to_matrix(equations, unknowns)
    assert matrix.rank() == 4 * n


@pytest.mark.parametrize("n", [1, 2, 3])
def test_sympy_solve_equals_numeric_coefficients(n):
    equations, unknowns = natural_spline_equations(n)
    solution = sympy.solve(equations, unknowns, dict=True)
    assert len(solution) == 1 and set(solution[0]) == set(unknowns)
    system = natural_spline_equations(n)
    rng = np.random.default_rng(n)
    points = rng.uniform(-5, 5, size=(n + 1, 3))
    spline = NaturalSpline(points)
    for component in range(3):
        data = dict(zip(system.data, points[:, component]))
        exact = np.array(
            [[float(solution[0][a].subs(data)) for a in unknowns[4 * i:4 * i + 4]]
             for i in range(n)]
        )
        np.testing.assert_allclose(exact, spline.coefficients[:, :, component], atol=1e-12)


def chapter_residuals(n, coefficients, data, steps):
    """The chapter's conditions written out independently: residual and label per equation."""

    def at(i, lam, order):
        a = coefficients[i]
        polynomial = np.polynomial.Polynomial(a)
        polynomial = polynomial.deriv(order) if order else polynomial
        return polynomial(lam) / steps[i] ** order

    rows = []
    for j in range(1, n):
        rows += [
            (at(j - 1, 1, 0) - data[j], f"P_{j} lies on segment {j - 1}"),
            (at(j, 0, 0) - data[j], f"P_{j} lies on segment {j}"),
            (at(j - 1, 1, 1) - at(j, 0, 1), f"equal first derivatives at P_{j}"),
            (at(j - 1, 1, 2) - at(j, 0, 2), f"equal second derivatives at P_{j}"),
        ]
    rows += [
        (at(0, 0, 0) - data[0], "segment 0 starts at P_0"),
        (at(n - 1, 1, 0) - data[n], f"segment {n - 1} ends at P_{n}"),
        (at(0, 0, 2), "second derivative 0 at P_0"),
        (at(n - 1, 1, 2), f"second derivative 0 at P_{n}"),
    ]
    return rows


@pytest.mark.parametrize("n", [1, 2, 3, 5])
@pytest.mark.parametrize("uniform", [True, False])
def test_each_equation_is_the_chapters_condition(n, uniform):
    # Substitute random numbers for every coefficient and data value: each equation's
    # lhs - rhs must equal the residual of the chapter's condition computed here.
    rng = np.random.default_rng(10 * n + uniform)
    knots = None
    if not uniform:
        knots = tuple(sympy.Rational(int(k), 4) for k in np.cumsum(rng.integers(1, 9, n + 1)))
    system = natural_spline_equations(n, knots)
    coefficients = rng.integers(-9, 10, size=(n, 4)).astype(float)
    data = rng.integers(-9, 10, size=n + 1).astype(float)
    steps = np.ones(n) if uniform else np.diff(np.array(knots, dtype=float))
    values = dict(zip(system.unknowns, coefficients.reshape(-1)))
    values.update(zip(system.data, data))
    expected = chapter_residuals(n, coefficients, data, steps)
    assert len(expected) == len(system.equations)
    for eq, label, (residual, kind) in zip(system.equations, system.labels, expected):
        got = float((eq.lhs - eq.rhs).subs(values))
        assert abs(abs(got) - abs(residual)) < 1e-9 * (1 + abs(residual)), label
        assert label == kind


def test_segments_are_eq_7_1():
    system = natural_spline_equations(2)
    lam = system.lam
    assert lam == sympy.Symbol("lambda")
    a = system.unknowns[4:8]
    assert sympy.expand(system.segments[1]
                        - (a[0] + a[1] * lam + a[2] * lam**2 + a[3] * lam**3)) == 0


def test_equations_are_cached():
    assert natural_spline_equations(3) is natural_spline_equations(3)


@SETTINGS
@given(st.lists(st.integers(-20, 20), min_size=2, max_size=6))
def test_solve_symbolically_equals_numeric(values):
    exact = solve_natural_spline_symbolically(values)
    assert exact.shape == (len(values) - 1, 4)
    assert all(entry.is_Rational for entry in exact)  # integer data stay exact
    points = np.column_stack([values, np.arange(len(values))])
    numeric = NaturalSpline(points).coefficients[:, :, 0]
    np.testing.assert_allclose(np.array(exact, dtype=float), numeric, atol=1e-11)


@pytest.mark.parametrize("parametrization", ["chord", "centripetal"])
def test_equations_with_knots_give_the_nonuniform_coefficients(parametrization):
    points = np.array([[0, 0, 0], [1, 2, 0.5], [3, 1, 1], [4, -1, 2], [4.5, 0, 0]])
    spline = NaturalSpline(points, parametrization)
    for component in range(3):
        exact = solve_natural_spline_symbolically(points[:, component], knots=list(spline.knots))
        numeric = spline.segment_coefficients[:, :, component]
        np.testing.assert_allclose(np.array(exact, dtype=float), numeric, atol=1e-10)


def test_docstring_note_on_the_chapter():
    doc = natural_spline_equations.__doc__
    assert "Note on the chapter" in doc and "4n-4" in doc and "P0P1" in doc and "C²" in doc


# ---------------------------------------------------------------------------------------
# SciPy as oracle
# ---------------------------------------------------------------------------------------


def assert_matches_scipy(points, parametrization):
    spline = NaturalSpline(points, parametrization)
    reference = CubicSpline(spline.knots, points, bc_type="natural")
    u = sample(spline)
    scale = scale_of(points)
    step = float(np.diff(spline.knots).min())
    for k in range(4):
        theirs = reference(u, k)
        tolerance = 1e-10 * max(np.abs(theirs).max(), scale / step**k)
        for ours in (spline(u, nu=k), spline.derivative(k)(u)):
            np.testing.assert_allclose(ours, theirs, rtol=0, atol=tolerance,
                                       err_msg=f"derivative {k}")


@SETTINGS
@given(spline_data())
def test_matches_scipy_cubic_spline(data):
    assert_matches_scipy(*data)


@pytest.mark.parametrize("parametrization", PARAMETRIZATIONS)
def test_matches_scipy_on_many_points(parametrization):
    # Enough points for many cyclic-reduction levels and padding.
    points = np.cumsum(np.random.default_rng(7).normal(size=(5001, 3)), axis=0)
    assert_matches_scipy(points, parametrization)


def test_matches_scipy_with_very_uneven_chords():
    # Chords from 1 to 2**-20: one bucket of the span search holds many knots, so the
    # shared evaluator falls back to a binary search.
    steps = 2.0 ** -np.arange(21)
    x = np.concatenate([[0], np.cumsum(steps)])
    points = np.column_stack([x, x**2])
    spline = NaturalSpline(points, "chord")
    assert spline._pieces[0].locate.most > spline._pieces[0].locate.MOST
    assert_matches_scipy(points, "chord")


@SETTINGS
@given(st.integers(1, 200), st.integers(1, 3), st.integers(0, 2**32 - 1))
def test_tridiagonal_solver_equals_dense_solve(m, dim, seed):
    rng = np.random.default_rng(seed)
    h = rng.uniform(1e-3, 10, size=m + 1)
    a, b, c = h[:-1].copy(), 2 * (h[:-1] + h[1:]), h[1:].copy()
    a[0] = c[-1] = 0.0
    d = rng.normal(size=(dim, m))
    dense = np.diag(b) + np.diag(a[1:], -1) + np.diag(c[:-1], 1)
    expected = np.linalg.solve(dense, d.T).T
    got = natural._solve_tridiagonal(a, b, c, d)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12 * np.abs(expected).max())


# ---------------------------------------------------------------------------------------
# Properties of 7.3.1 and eq. 7.1-7.2
# ---------------------------------------------------------------------------------------


@SETTINGS
@given(spline_data())
def test_interpolates_every_point(data):
    points, parametrization = data
    spline = NaturalSpline(points, parametrization)
    np.testing.assert_allclose(spline(spline.knots), points, rtol=0, atol=1e-12 * scale_of(points))


@SETTINGS
@given(spline_data(min_points=3))
def test_c2_at_interior_points(data):
    # Left and right limits at P_j from the neighbouring segments' coefficients.
    points, parametrization = data
    spline = NaturalSpline(points, parametrization)
    h = np.diff(spline.knots)
    a = spline.segment_coefficients
    poly = np.polynomial.polynomial

    def limit(segment, lam, order):
        return poly.polyval(lam, poly.polyder(a[segment], order))

    for order in range(3):
        left = np.array([limit(j - 1, 1.0, order) for j in range(1, spline.n)])
        right = np.array([limit(j, 0.0, order) for j in range(1, spline.n)])
        left /= h[:-1, None] ** order
        right /= h[1:, None] ** order
        tolerance = 1e-10 * scale_of(points) / h.min() ** order
        np.testing.assert_allclose(left, right, rtol=0, atol=tolerance, err_msg=f"order {order}")


@SETTINGS
@given(spline_data())
def test_natural_end_conditions(data):
    points, parametrization = data
    spline = NaturalSpline(points, parametrization)
    h = np.diff(spline.knots)
    ends = spline.derivative(2)(np.array(spline.domain))
    np.testing.assert_allclose(ends, 0.0, atol=1e-10 * scale_of(points) / h.min() ** 2)
    np.testing.assert_allclose(spline.segment_coefficients[0, 2], 0.0,
                               atol=1e-10 * scale_of(points))


@SETTINGS
@given(spline_data(min_points=4, max_points=11, parametrizations=["uniform"]), st.data())
def test_no_local_control(data, draw):
    # Section 7.3.1: "If one control point is shifted the entire curve is affected."
    points, _ = data
    n = len(points) - 1
    i = draw.draw(st.integers(1, n - 1))
    moved = points.copy()
    moved[i, 0] += 1.0
    midpoints = np.arange(n) + 0.5
    change = np.abs(NaturalSpline(moved)(midpoints) - NaturalSpline(points)(midpoints))[:, 0]
    assert np.all(change > 1e-9), change


@SETTINGS
@given(spline_data(), st.lists(st.floats(0, 1), min_size=1, max_size=8))
def test_coefficients_are_eq_7_1_in_local_lambda(data, lams):
    points, parametrization = data
    spline = NaturalSpline(points, parametrization)
    assert spline.segment_coefficients.shape == (spline.n, 4, spline.dim)
    lams = np.array(lams)
    for i in range(spline.n):
        h = spline.knots[i + 1] - spline.knots[i]
        u = spline.knots[i] + lams * h
        expected = np.array([horner(spline.segment_coefficients[i], lam) for lam in lams])
        np.testing.assert_allclose(spline(u), expected, rtol=0, atol=1e-10 * scale_of(points))
        # The piecewise-curve coefficients are the same polynomial in the global λ - λ_i.
        in_global = np.array([horner(spline.coefficients[i], lam * h) for lam in lams])
        np.testing.assert_allclose(in_global, expected, rtol=0, atol=1e-10 * scale_of(points))


def test_uniform_knots_and_local_lambda():
    spline = NaturalSpline([[0, 0, 0], [1, 0, 1], [2, 1, 0]])
    np.testing.assert_array_equal(spline.knots, [0, 1, 2])
    a = spline.coefficients[1]
    np.testing.assert_allclose(spline(1.3), horner(a, 0.3), atol=1e-14)


@pytest.mark.parametrize("parametrization, power", [("chord", 1.0), ("centripetal", 0.5)])
def test_nonuniform_knots(parametrization, power):
    points = np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0], [0.0, 1.0]])
    spline = NaturalSpline(points, parametrization)
    steps = [5.0**power, 1.0, 5.0**power]  # chords 5, 1, 5
    np.testing.assert_allclose(spline.knots, np.concatenate([[0], np.cumsum(steps)]))


def test_shapes_and_derivative_objects():
    spline = NaturalSpline([[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 0, 2]])
    assert spline.n == 3 and spline.dim == 3 and spline.points.shape == (4, 3)
    assert spline(0.5).shape == (3,)
    assert spline([0.5, 1.5]).shape == (2, 3)
    assert spline(np.zeros((2, 5))).shape == (2, 5, 3)
    assert spline([]).shape == (0, 3)
    np.testing.assert_array_equal(spline.derivative(0)([0.2, 2.9]), spline([0.2, 2.9]))
    third = spline.derivative(3)
    assert isinstance(third, PiecewiseCurve) and third.degree == 0
    assert third.domain == spline.domain
    # The third derivative is constant on each segment: 6 a_3 (uniform knots).
    np.testing.assert_allclose(third([0.1, 0.9]), 6 * spline.coefficients[[0, 0], 3], atol=1e-12)
    # A cubic's fourth derivative is 0.
    np.testing.assert_array_equal(spline([0.1, 2.5], nu=4), np.zeros((2, 3)))
    assert "NaturalSpline" in repr(spline) and "section 7.3.1" in repr(third)


def test_two_points_give_the_straight_segment():
    spline = NaturalSpline([[0, 0], [2, 4]])
    np.testing.assert_allclose(spline([0, 0.25, 1]), [[0, 0], [0.5, 1], [2, 4]], atol=1e-15)


def test_attributes_are_read_only_and_input_is_copied():
    points = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
    spline = NaturalSpline(points)
    points[1, 1] = 10.0
    assert spline(1.0)[1] == 1.0
    for array in (spline.points, spline.knots, spline.coefficients, spline.segment_coefficients,
                  spline.control_points):
        with pytest.raises(ValueError):
            array[0] = 1.0


def test_domain_end_rounding_is_accepted():
    spline = NaturalSpline(np.random.default_rng(3).normal(size=(6, 2)), "chord")
    end = spline.knots[-1]
    np.testing.assert_allclose(spline(end * (1 + 1e-15)), spline.points[-1], atol=1e-12)


def test_repeated_points_are_fine_for_uniform():
    spline = NaturalSpline([[0, 0], [1, 1], [1, 1], [2, 0]])
    np.testing.assert_allclose(spline([1, 2]), [[1, 1], [1, 1]], atol=1e-14)


# ---------------------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "points, error, words",
    [
        ([[0.0, 0.0]], ValueError, "at least 2 points"),
        (np.zeros((0, 3)), ValueError, "at least 2 points"),
        ([0.0, 1.0, 2.0], ValueError, "shape"),
        (np.zeros((3, 4)), ValueError, "2 or 3 coordinates"),
        (np.zeros((3, 1)), ValueError, "2 or 3 coordinates"),
        (np.zeros((2, 3, 3)), ValueError, "2-D"),
        ([[0.0, np.nan], [1.0, 1.0]], ValueError, "finite"),
        ([[0.0, np.inf], [1.0, 1.0]], ValueError, "finite"),
        ([[0.0, 0.0], [1.0]], ValueError, "rectangular"),
        ("points", TypeError, "numeric"),
        ([["a", "b"], ["c", "d"]], TypeError, "numeric"),
        ([[0, 1j], [1, 1]], TypeError, "real"),
        ([[sympy.Symbol("x"), 0], [1, 1]], TypeError, "numeric"),
        ([[1.5e308, 0], [-1.5e308, 0], [1.5e308, 0]], ValueError, "too large"),
    ],
)
def test_bad_points(points, error, words):
    with pytest.raises(error, match="points") as info:
        NaturalSpline(points)
    assert words in str(info.value)


def test_too_few_points_message_says_why():
    with pytest.raises(ValueError,
                       match=r"natural spline needs at least 2 points \(n >= 1 segment\)"):
        NaturalSpline([[1.0, 2.0, 3.0]])


@pytest.mark.parametrize("parametrization", ["chord", "centripetal"])
def test_repeated_points_with_chord_lengths(parametrization):
    with pytest.raises(ValueError, match="points") as info:
        NaturalSpline([[0, 0], [1, 1], [1, 1], [2, 0]], parametrization)
    message = str(info.value)
    assert ("P_1 and P_2" in message and "zero-length chord" in message
            and "not strictly increasing" in message)


def test_huge_coordinates_with_chord_lengths():
    with pytest.raises(ValueError, match="points.*too large"):
        NaturalSpline([[0, 0], [1e200, 1e200], [0, 1]], "chord")


@pytest.mark.parametrize(
    "parametrization, error",
    [("arc", ValueError), ("Uniform", ValueError), (None, TypeError), (1, TypeError)]
)
def test_bad_parametrization(parametrization, error):
    with pytest.raises(error,
                       match="parametrization must be one of 'uniform', 'chord', 'centripetal'"):
        NaturalSpline([[0, 0], [1, 1]], parametrization)


@pytest.mark.parametrize(
    "u, error, words",
    [
        (-0.1, ValueError, "domain"),
        (3.5, ValueError, "domain"),
        ([0.5, 4.0], ValueError, "domain"),
        (np.nan, ValueError, "finite"),
        (np.inf, ValueError, "finite"),
        ("1", TypeError, "numeric"),
        ([0.5, "a"], TypeError, "numeric"),
        (1 + 2j, TypeError, "real"),
    ],
)
def test_bad_parameters(u, error, words):
    spline = NaturalSpline([[0, 0], [1, 2], [3, 1], [4, 0]])
    for curve in (spline, spline.derivative(2)):
        with pytest.raises(error, match="lam") as info:
            curve(u)
        assert words in str(info.value)


@pytest.mark.parametrize(
    "nu, error",
    [(-1, ValueError), (1.5, TypeError), ("1", TypeError), (True, TypeError), (None, TypeError)],
)
def test_bad_derivative_order(nu, error):
    spline = NaturalSpline([[0, 0], [1, 2], [3, 1]])
    with pytest.raises(error, match="nu"):
        spline.derivative(nu)
    with pytest.raises(error, match="nu"):
        spline(0.5, nu=nu)


@pytest.mark.parametrize(
    "n, knots, error, words",
    [
        (0, None, ValueError, "n must be at least 1"),
        (-2, None, ValueError, "n must be at least 1"),
        (1.5, None, TypeError, "n must be an integer"),
        ("2", None, TypeError, "n must be an integer"),
        (2, [0, 1], ValueError, "knots must hold n+1 = 3"),
        (2, [0, 2, 1], ValueError, "knots must be strictly increasing"),
        (2, [0, 1, 1], ValueError, "knots must be strictly increasing"),
        (2, [0, 1, float("nan")], ValueError, "knots must be finite"),
        (2, [0, 1, sympy.Symbol("t")], ValueError, "knots must be finite real numbers"),
        (2, "012", TypeError, "knots must be a sequence of numbers"),
        (2, [0, 1, "2"], TypeError, "knots must be a sequence of numbers"),
    ],
)
def test_bad_equation_arguments(n, knots, error, words):
    with pytest.raises(error) as info:
        natural_spline_equations(n, knots)
    assert words in str(info.value)


@pytest.mark.parametrize(
    "values, error, words",
    [
        ([1], ValueError, "values needs at least 2"),
        ([], ValueError, "values needs at least 2"),
        ([[0, 1], [1, 2]], ValueError, "values must be one coordinate"),
        ("01", TypeError, "values must be numbers"),
        ([0, "1"], TypeError, "values must be numbers"),
        ([0, sympy.Symbol("x")], ValueError, "values must be finite real numbers"),
        ([0, float("inf")], ValueError, "values must be finite real numbers"),
        ([0, 1j], ValueError, "values must be finite real numbers"),
    ],
)
def test_bad_symbolic_values(values, error, words):
    with pytest.raises(error) as info:
        solve_natural_spline_symbolically(values)
    assert words in str(info.value)
