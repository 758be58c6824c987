"""Tests of course.geometry: curvature, torsion, frames, arc length, closest points.

Oracles: SymPy's exact curvature and torsion of polynomial curves; the helix and circle
formulas on exact curves (tests/geometry_curves.py); ``scipy.integrate.quad`` for arc
length; dense sampling refined by ``scipy.optimize`` for closest points. Then every curve
kind, hypothesis properties, degree reduction, and every bad input. Joins are tested in
tests/test_continuity.py, crossings in tests/test_intersections.py.
"""

import math

import numpy as np
import pytest
import sympy
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st
from scipy.interpolate import CubicSpline

from course.continuity import continuity, join_continuity
from course.curve import PiecewiseCurve
from course.geometry import (
    arc_length,
    arc_length_parameters,
    closest_point,
    closest_point_newton_step,
    curvature,
    frenet_frame,
    rotation_minimizing_frames,
    torsion,
)
from course.intersections import bezier_pieces, intersections
from tests.geometry_curves import (
    KINDS,
    LAM,
    WAVE,
    WAVE3,
    Circle,
    Helix,
    bezier_piece,
    brute_closest,
    every_kind,
    exact_curvature,
    exact_torsion,
    integer_curve,
    natural_spline,
    quad_length,
    random_piecewise,
    sympy_curve,
)

SETTINGS = settings(deadline=None, max_examples=30)

# --------------------------------------------------------------------------- curvature


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("degree", [2, 3, 5])
def test_curvature_matches_sympy_exactly(dim, degree):
    rng = np.random.default_rng(degree * 10 + dim)
    curve = integer_curve(rng, degree, dim)
    components = sympy_curve(curve)
    lam = [sympy.Rational(k, 7) for k in range(8)]
    exact = np.array([float(exact_curvature(components, t)) for t in lam])
    ours = curvature(curve, np.array([float(t) for t in lam]))
    np.testing.assert_allclose(ours, exact, rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("degree", [3, 4])
def test_torsion_matches_sympy_exactly(degree):
    rng = np.random.default_rng(degree)
    curve = integer_curve(rng, degree, 3)
    components = sympy_curve(curve)
    lam = [sympy.Rational(k, 5) for k in range(6)]
    exact = np.array([float(exact_torsion(components, t)) for t in lam])
    np.testing.assert_allclose(torsion(curve, [float(t) for t in lam]), exact, rtol=1e-11)


def test_helix_and_circle_formulas():
    helix = Helix(a=2.0, b=0.5)
    lam = np.linspace(0, helix.domain[1], 17)
    np.testing.assert_allclose(curvature(helix, lam), 2.0 / 4.25, rtol=1e-14)
    np.testing.assert_allclose(torsion(helix, lam), 0.5 / 4.25, rtol=1e-14)
    left, right = Circle(3.0), Circle(3.0, clockwise=True)
    np.testing.assert_allclose(curvature(left, lam[:5]), 1 / 3, rtol=1e-14)
    np.testing.assert_allclose(curvature(right, lam[:5]), -1 / 3, rtol=1e-14)


def test_curvature_keeps_the_shape_of_lam():
    curve = bezier_piece([[0, 0], [1, 2], [3, 2], [4, 0]])
    assert isinstance(curvature(curve, 0.5), float)
    assert curvature(curve, np.full((2, 3), 0.5)).shape == (2, 3)
    # Clockwise turn (the arch bends right as it is travelled left to right): κ < 0.
    assert curvature(curve, 0.5) < 0


def test_curvature_does_not_depend_on_the_parametrisation():
    """κ of P(λ) and of P(λ²) agree at matching points (away from λ = 0)."""
    rng = np.random.default_rng(3)
    coefficients = rng.uniform(-1, 1, (1, 3, 3))
    curve = PiecewiseCurve([0, 1], coefficients)
    # P(t²) as a degree-4 polynomial in t: put c_p at power 2p.
    squared = np.zeros((1, 5, 3))
    squared[0, ::2] = coefficients[0]
    slow = PiecewiseCurve([0, 1], squared)
    t = np.linspace(0.2, 1, 9)
    np.testing.assert_allclose(curvature(slow, t), curvature(curve, t**2), rtol=1e-11)


# --------------------------------------------------------------------------- frames


def test_frenet_frame_of_a_helix():
    helix = Helix(a=2.0, b=0.5)
    lam = np.linspace(0, 5, 11)
    T, N, B = frenet_frame(helix, lam)
    speed = math.sqrt(4.25)
    np.testing.assert_allclose(T, np.column_stack([-2 * np.sin(lam), 2 * np.cos(lam),
                                                   np.full_like(lam, 0.5)]) / speed, atol=1e-14)
    np.testing.assert_allclose(N, np.column_stack([-np.cos(lam), -np.sin(lam), 0 * lam]),
                               atol=1e-14)
    np.testing.assert_allclose(np.cross(T, N), B, atol=1e-14)


def test_frenet_frame_is_orthonormal_and_plane_frames_are_signed():
    curve = bezier_piece([[0, 0], [1, 2], [3, -2], [4, 0]])
    T, N, B = frenet_frame(curve, np.linspace(0, 1, 9))
    assert T.shape == N.shape == B.shape == (9, 3)
    for X, Y in ((T, N), (N, B), (T, B)):
        np.testing.assert_allclose(np.einsum("ij,ij->i", X, Y), 0, atol=1e-14)
    np.testing.assert_allclose(np.linalg.norm(N, axis=1), 1, atol=1e-14)
    np.testing.assert_allclose(B, [[0, 0, 1]] * 9)
    # The signed curvature times N is dT/ds, checked by a central difference.
    h, lam = 1e-6, 0.3
    t_plus, t_minus = (frenet_frame(curve, lam + d)[0][0] for d in (h, -h))
    speed = np.linalg.norm(curve(lam, 1))
    dT_ds = (t_plus - t_minus) / (2 * h * speed)
    np.testing.assert_allclose(dT_ds, curvature(curve, lam) * frenet_frame(curve, lam)[1][0],
                               atol=1e-6)


def rmf_angle_oracle(helix, lam):
    """U(s) = cos θ N + sin θ B with θ = -τ s for the rotation-minimising frame."""
    a, b = helix.a, helix.b
    tau, speed = b / (a * a + b * b), math.sqrt(a * a + b * b)
    _, N, B = frenet_frame(helix, lam)
    theta = -tau * speed * (lam - lam[0])
    return np.cos(theta)[:, None] * N + np.sin(theta)[:, None] * B


def test_rotation_minimizing_frames_on_a_helix_match_the_exact_twist():
    helix = Helix(a=2.0, b=0.5)
    lam = np.linspace(0, helix.domain[1], 400)
    T, U, V = rotation_minimizing_frames(helix, lam)
    np.testing.assert_allclose(U, rmf_angle_oracle(helix, lam), atol=1e-6)
    np.testing.assert_allclose(V, np.cross(T, U), atol=1e-14)
    # Fourth order: with twice the steps the error falls by about 16.
    coarse = np.abs(rotation_minimizing_frames(helix, lam[::4])[1] -
                    rmf_angle_oracle(helix, lam[::4])).max()
    fine = np.abs(U - rmf_angle_oracle(helix, lam)).max()
    assert fine < coarse / 30


def test_rotation_minimizing_frames_do_not_flip_where_frenet_does():
    """A 3-D curve through an inflection: Frenet's N jumps, the RMF's U moves smoothly."""
    curve = PiecewiseCurve([-1, 1], [[[-1, 1, -1], [1, -3, 3], [0, 3, -3], [0, -1, 1]]])
    # y = z = λ³ ... its planar shape is an S; at λ = 0 (here u = 0 after the shift) the
    # curvature vanishes.
    lam = np.linspace(-1, 1, 201)
    T, U, V = rotation_minimizing_frames(curve, lam)
    assert np.einsum("ij,ij->i", U[1:], U[:-1]).min() > 0.99
    frenet_lam = lam[np.abs(lam) > 1e-9]
    _, N, _ = frenet_frame(curve, frenet_lam)
    assert np.einsum("ij,ij->i", N[1:], N[:-1]).min() < -0.9
    with pytest.raises(ValueError, match="rotation_minimizing_frames"):
        frenet_frame(curve, 0.0)


def test_rotation_minimizing_frames_of_a_plane_curve_keep_the_plane():
    curve = natural_spline([[0, 0], [1, 2], [3, -1], [4, 1]])
    T, U, V = rotation_minimizing_frames(curve, np.linspace(0, 3, 80), normal=[0, 0, 1])
    np.testing.assert_allclose(U, [[0, 0, 1]] * 80, atol=1e-13)


# --------------------------------------------------------------------------- arc length


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("n_spans,degree", [(1, 3), (7, 3), (12, 5)])
def test_arc_length_matches_quad(dim, n_spans, degree):
    curve = random_piecewise(np.random.default_rng(n_spans + dim), n_spans, degree, dim)
    assert arc_length(curve) == pytest.approx(quad_length(curve), rel=1e-11)
    lo, hi = curve.domain
    start, stop = lo + 0.3 * (hi - lo), lo + 0.71 * (hi - lo)
    assert arc_length(curve, start, stop) == pytest.approx(quad_length(curve, start, stop),
                                                           rel=1e-11)


def test_arc_length_of_a_helix_and_a_circle():
    helix = Helix(a=2.0, b=0.5, turns=1.5)
    assert arc_length(helix) == pytest.approx(3 * np.pi * math.sqrt(4.25), rel=1e-12)
    assert arc_length(Circle(3.0)) == pytest.approx(6 * np.pi, rel=1e-12)


def test_arc_length_through_a_cusp():
    """(λ², λ³) has zero speed at 0; the length ∫|λ|√(4 + 9λ²) dλ is still exact."""
    cusp = PiecewiseCurve([-1, 1], [[[1, -1], [-2, 3], [1, -3], [0, 1]]])
    exact = 2 * float(sympy.integrate(LAM * sympy.sqrt(4 + 9 * LAM**2), (LAM, 0, 1)))
    assert arc_length(cusp) == pytest.approx(exact, rel=1e-11)


@pytest.mark.parametrize("dim", [2, 3])
def test_arc_length_parameters_are_equally_spaced(dim):
    curve = random_piecewise(np.random.default_rng(5), 6, 3, dim)
    lam = arc_length_parameters(curve, 9)
    assert lam[0] == curve.domain[0] and lam[-1] == curve.domain[1]
    assert np.all(np.diff(lam) > 0)
    pieces = [quad_length(curve, a, b) for a, b in zip(lam[:-1], lam[1:])]
    np.testing.assert_allclose(pieces, quad_length(curve) / 8, rtol=1e-10)


def test_arc_length_parameters_on_a_helix_are_uniform():
    helix = Helix()
    np.testing.assert_allclose(arc_length_parameters(helix, 7),
                               np.linspace(*helix.domain, 7), rtol=1e-12, atol=1e-12)


@SETTINGS
@given(st.integers(0, 10**6), st.floats(0.05, 0.95), st.floats(0.05, 0.95))
def test_arc_length_adds_up(seed, x, y):
    curve = random_piecewise(np.random.default_rng(seed), 4, 3, 3)
    lo, hi = curve.domain
    a, b = sorted((lo + x * (hi - lo), lo + y * (hi - lo)))
    total = arc_length(curve, lo, a) + arc_length(curve, a, b) + arc_length(curve, b, hi)
    assert total == pytest.approx(arc_length(curve), rel=1e-12)


# --------------------------------------------------------------------------- closest point


@SETTINGS
@given(st.integers(0, 10**6), st.sampled_from([2, 3]))
@example(21, 2)  # the nearest point is just before a corner at a join
def test_closest_point_matches_brute_force(seed, dim):
    rng = np.random.default_rng(seed)
    curve = random_piecewise(rng, 3, 3, dim, scale=2.0)
    point = rng.uniform(-3, 3, dim)
    lam, foot, distance = closest_point(curve, point)
    np.testing.assert_allclose(foot, curve(lam), atol=1e-14)
    assert distance == pytest.approx(np.linalg.norm(foot - point), abs=1e-14)
    assert distance <= brute_closest(curve, point) + 1e-10


def test_closest_point_is_a_foot_of_the_normal_and_finds_the_far_branch():
    curve = bezier_piece([[0, 0], [1, 3], [2, -3], [3, 0]])
    lam, foot, _ = closest_point(curve, [2.6, -1.0])
    assert 0 < lam < 1
    assert abs((foot - [2.6, -1.0]) @ curve(lam, 1)) < 1e-12
    helix = Helix()
    lam, foot, distance = closest_point(helix, [0.0, 0.0, 1.0])
    assert distance == pytest.approx(2.0, abs=1e-12)  # the axis is 2 from every point
    assert lam == pytest.approx(2.0, abs=1e-9)        # z = 0.5 λ = 1


def test_one_newton_step_of_closest_point_search():
    line = PiecewiseCurve([0, 1], [[[0, 0], [2, 0]]])
    assert closest_point_newton_step(line, [1.0, 5.0], 0.0) == pytest.approx(0.5)
    parabola = PiecewiseCurve([-2, 2], [[[-2, 4], [1, -4], [0, 1]]])
    # f = (P - Q)·P' = λ + 2λ(λ² - 2) for Q = (0, 2); f' = 6λ² - 3; from λ = 1: 1 - (-1)/3.
    assert closest_point_newton_step(parabola, [0.0, 2.0], 1.0) == pytest.approx(4 / 3)


# --------------------------------------------------------------------------- bad input


LINE3 = PiecewiseCurve([0, 1], [[[0, 0, 0], [1, 2, 3]]])
CUSP = PiecewiseCurve([-1, 1], [[[1, -1], [-2, 3], [1, -3], [0, 1]]])


@pytest.mark.parametrize("call", [
    lambda: curvature(np.zeros((4, 2)), 0.5),
    lambda: torsion("curve", 0.5),
    lambda: arc_length(CubicSpline([0, 1, 2], [0, 1, 0])),
    lambda: intersections(LINE3, [[0, 0, 0]]),
    lambda: join_continuity("a circle"),
    lambda: curvature(CUSP, "half"),
    lambda: arc_length(CUSP, tol="small"),
    lambda: arc_length_parameters(CUSP, 2.5),
])
def test_wrong_types_are_refused(call):
    with pytest.raises(TypeError):
        call()


@pytest.mark.parametrize("call,match", [
    (lambda: curvature(CUSP, 1.5), "domain"),
    (lambda: curvature(CUSP, 0.0), "zero length"),
    (lambda: curvature(CUSP, [np.nan]), "finite"),
    (lambda: torsion(CUSP, 0.5), "3-D curves only"),
    (lambda: torsion(LINE3, 0.5), "straight"),
    (lambda: frenet_frame(LINE3, 0.5), "straight"),
    (lambda: frenet_frame(CUSP, 0.0), "zero length"),
    (lambda: rotation_minimizing_frames(CUSP, [0.5, 0.2]), "increasing"),
    (lambda: rotation_minimizing_frames(CUSP, [[0.2, 0.5]]), "1-D"),
    (lambda: rotation_minimizing_frames(LINE3, [0.2, 0.5], normal=[2, 4, 6]), "parallel"),
    (lambda: rotation_minimizing_frames(LINE3, [0.2, 0.5], normal=[1, 0, 0, 0]), "normal"),
    (lambda: arc_length(CUSP, 0.5, 0.2), "start must not come after stop"),
    (lambda: arc_length(CUSP, -2.0), "domain"),
    (lambda: arc_length(CUSP, stop=[0.1, 0.2]), "single"),
    (lambda: arc_length(CUSP, tol=0.0), "tol"),
    (lambda: arc_length_parameters(CUSP, 1), "at least 2"),
    (lambda: continuity(CUSP, LINE3), "same dimension"),
    (lambda: continuity(CUSP, CUSP, tol=2.0), "tol"),
    (lambda: closest_point(CUSP, [1.0, 2.0, 3.0]), "2 coordinates"),
    (lambda: closest_point(CUSP, [1.0, np.inf]), "finite"),
    (lambda: closest_point_newton_step(CUSP, [1.0, 2.0], [0.1, 0.2]), "single"),
    (lambda: intersections(CUSP, LINE3), "same dimension"),
    (lambda: intersections(CUSP, PiecewiseCurve([0, 1], [[[1, 1]]])), "degree at least 1"),
    (lambda: intersections(LINE3, LINE3), "overlap"),
])
def test_bad_values_get_clear_errors(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_arc_length_of_a_single_point_interval_is_zero():
    assert arc_length(CUSP, 0.25, 0.25) == 0.0
    np.testing.assert_allclose(arc_length_parameters(LINE3, 2), [0.0, 1.0])


@pytest.mark.parametrize("name", ["geometry", "continuity", "intersections", "_bezier_pieces",
                                  "_resultant"])
def test_docstring_examples_run(name):
    import doctest
    import importlib

    module = importlib.import_module(f"course.{name}")
    result = doctest.testmod(module)
    assert result.attempted > 0 and result.failed == 0


# --------------------------------------------------------------------------- properties


def _rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    return q * np.sign(np.diag(r))


@SETTINGS
@given(st.integers(0, 10**6))
def test_curvature_and_torsion_survive_a_rigid_motion(seed):
    """κ and τ are properties of the shape: a rotation and a shift change neither."""
    rng = np.random.default_rng(seed)
    curve = random_piecewise(rng, 2, 3, 3)
    rotation = _rotation(rng)
    if np.linalg.det(rotation) < 0:  # a reflection flips the sign of τ
        rotation[:, 0] *= -1
    coefficients = curve.coefficients @ rotation.T    # every power's vector rotates
    coefficients[:, 0] += rng.normal(size=3)           # the constant term also shifts
    shifted = PiecewiseCurve(curve.breaks, coefficients)
    lam = np.linspace(*curve.domain, 9)
    np.testing.assert_allclose(curvature(shifted, lam), curvature(curve, lam), rtol=1e-9)
    np.testing.assert_allclose(torsion(shifted, lam), torsion(curve, lam), rtol=1e-8,
                               atol=1e-10)


@SETTINGS
@given(st.integers(0, 10**6))
def test_rotation_minimizing_frames_are_orthonormal_and_follow_the_tangent(seed):
    curve = random_piecewise(np.random.default_rng(seed), 3, 3, 3)
    lam = np.linspace(*curve.domain, 60)
    speed = np.linalg.norm(curve(lam, 1), axis=1)
    assume(speed.min() > 1e-3 * speed.max())
    T, U, V = rotation_minimizing_frames(curve, lam)
    np.testing.assert_allclose(T, curve(lam, 1) / speed[:, None], atol=1e-12)
    for X, Y in ((T, U), (T, V), (U, V)):
        np.testing.assert_allclose(np.einsum("ij,ij->i", X, Y), 0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(U, axis=1), 1, atol=1e-12)


# --------------------------------------------------------------------------- every curve kind

@pytest.mark.parametrize("points", [WAVE, WAVE3], ids=["2d", "3d"])
@pytest.mark.parametrize("kind", KINDS)
def test_arc_length_of_every_kind_matches_quad(kind, points):
    curve = every_kind(points)[kind]
    assert arc_length(curve) == pytest.approx(quad_length(curve), rel=1e-11)


@pytest.mark.parametrize("points", [WAVE, WAVE3], ids=["2d", "3d"])
@pytest.mark.parametrize("kind", KINDS)
def test_curvature_of_every_kind_matches_sympy_per_span(kind, points):
    """Each span's power form, exactly in SymPy (floats are exact rationals)."""
    curve = every_kind(points)[kind]
    breaks, control = bezier_pieces(curve)
    rng = np.random.default_rng(1)
    for j in range(len(control)):
        u = sympy.Rational(int(rng.integers(1, 99)), 100)
        n = control.shape[1] - 1
        components = [sum(sympy.Rational(float(control[j, i, k])) * sympy.binomial(n, i) *
                          LAM**i * (1 - LAM) ** (n - i) for i in range(n + 1))
                      for k in range(curve.dim)]
        exact = exact_curvature(components, u)  # in u; curvature does not depend on it
        lam = float(breaks[j] + float(u) * (breaks[j + 1] - breaks[j]))
        assert curvature(curve, lam) == pytest.approx(float(exact), rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("kind", KINDS)
def test_closest_point_on_every_kind(kind):
    curve = every_kind(WAVE3)[kind]
    point = np.array([3.5, 1.0, 2.0])
    _, foot, distance = closest_point(curve, point)
    assert distance <= brute_closest(curve, point) + 1e-10


def test_frames_and_torsion_on_a_3d_bspline():
    from course.bspline import BSplineCurve

    curve = BSplineCurve(WAVE3, order=4)
    lam = np.linspace(*curve.domain, 50)
    T, U, V = rotation_minimizing_frames(curve, lam)
    Tf, N, B = frenet_frame(curve, lam)
    np.testing.assert_allclose(T, Tf, atol=1e-14)
    # The Frenet frame turns about T by the torsion: dN/ds · B = τ (central differences).
    h, at = 1e-6, 1.3
    speed = np.linalg.norm(curve(at, 1))
    dN = (frenet_frame(curve, at + h)[1][0] - frenet_frame(curve, at - h)[1][0]) / (2 * h * speed)
    assert dN @ frenet_frame(curve, at)[2][0] == pytest.approx(torsion(curve, at), rel=1e-5)


# --------------------------------------------------------------------------- degree reduction


def test_reduce_undoes_elevate_and_matches_the_bezier_package():
    from course.bezier import BezierCurve

    rng = np.random.default_rng(8)
    import bezier  # the bezier package: an oracle (test extra)
    for degree, dim in ((1, 2), (3, 2), (4, 3), (5, 3), (9, 3)):
        points = rng.uniform(-2, 2, (degree + 1, dim))
        curve = BezierCurve(points)
        np.testing.assert_allclose(curve.elevate().reduce().control_points, points,
                                   atol=1e-12)
        if degree > 4:  # bezier's reduce_ has matrices for degrees 1 to 4 only
            continue
        theirs = bezier.Curve(np.asfortranarray(points.T), degree).reduce_().nodes.T
        np.testing.assert_allclose(curve.reduce().control_points, theirs, atol=1e-12)


def test_reduce_is_the_least_squares_fit_of_the_control_points():
    """No other degree n-1 polygon, elevated, comes nearer to the points."""
    from course.bezier import BezierCurve

    rng = np.random.default_rng(9)
    points = rng.uniform(-1, 1, (5, 2))
    reduced = BezierCurve(points).reduce()

    def misfit(curve):
        return float(((curve.elevate().control_points - points) ** 2).sum())

    best = misfit(reduced)
    for _ in range(20):
        nudged = BezierCurve(reduced.control_points + 1e-3 * rng.normal(size=(4, 2)))
        assert misfit(nudged) > best


def test_reduce_refuses_degree_zero():
    from course.bezier import BezierCurve

    with pytest.raises(ValueError, match="degree n >= 1"):
        BezierCurve(np.array([[1.0, 2.0]])).reduce()


# --------------------------------------------------------------------------- a rational curve


def test_the_nurbs_circle_meets_the_circle_formulas():
    """course.nurbs draws an exact circle: κ = 1/r, length 2πr, nearest point on the ray."""
    from course.nurbs import circle

    curve = circle([1.0, 2.0], 3.0)
    lam = np.linspace(*curve.domain, 17)
    np.testing.assert_allclose(curvature(curve, lam), 1 / 3, rtol=1e-12)
    assert arc_length(curve) == pytest.approx(6 * np.pi, rel=1e-12)
    lam_q, foot, distance = closest_point(curve, [1.0, 10.0])
    np.testing.assert_allclose(foot, [1.0, 5.0], atol=1e-12)
    assert distance == pytest.approx(5.0, abs=1e-12)
    even = arc_length_parameters(curve, 7)
    chords = np.linalg.norm(np.diff(curve(even), axis=0), axis=1)
    np.testing.assert_allclose(chords, 6 * np.sin(np.pi / 6), rtol=1e-10)
    space = circle([0.0, 0.0, 1.0], 2.0)
    np.testing.assert_allclose(torsion(space, lam[1:-1]), 0.0, atol=1e-10)
    # Two circles of radius 3 whose centres are 1 apart meet at x = 1.5, y = 2 ± √(9 - 0.25).
    hits = intersections(curve, circle([2.0, 2.0], 3.0))
    points = np.sort(curve(hits[:, 0])[:, 1])
    np.testing.assert_allclose(curve(hits[:, 0])[:, 0], 1.5, atol=1e-12)
    np.testing.assert_allclose(points, 2 + np.array([-1, 1]) * np.sqrt(8.75), atol=1e-12)
