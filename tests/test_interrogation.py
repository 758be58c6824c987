"""Tests of course.interrogation: extrema, bounding boxes, inflections, canonical form, y(x).

Oracles: SymPy's exact roots of the derivative and of x'y'' - y'x'' for Bézier curves with
rational points; dense sampling (sign changes bracketed, every sample inside the box, and
the sampled box within h² max|x''| / 8 of the tight one, the error of the sampled maximum
of a smooth function on a grid of step h); the exact box of the NURBS circle; the
Stone-DeRose classes checked against a brute-force classification (cusp: P' vanishes;
loop: the sampled polyline crosses itself; otherwise the count of curvature sign changes).
"""

import itertools

import numpy as np
import pytest
import sympy
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.curve import Curve
from course.geometry import curvature
from course.hermite import catmull_rom
from course.interrogation import (
    bounding_box,
    canonical_point,
    canonical_regions,
    classify_cubic,
    extrema,
    inflections,
    y_given_x,
)
from course.nurbs import NURBSCurve, circle
from tests.geometry_curves import KINDS, every_kind

SETTINGS = settings(deadline=None, max_examples=40)
RNG_POINTS = np.random.default_rng(29).uniform(-3, 3, (7, 2))
coordinate = st.floats(-5, 5, allow_nan=False, width=64)


def points_strategy(n, dim=2):
    return st.lists(st.lists(coordinate, min_size=dim, max_size=dim), min_size=n, max_size=n)


def sampled(curve, per_piece=2001):
    breaks = np.asarray(curve.breaks)
    lam = np.unique(np.concatenate([np.linspace(a, b, per_piece)
                                    for a, b in itertools.pairwise(breaks)]))
    return lam, curve(lam)


def sign_changes(lam, values, breaks=()):
    """Brackets [a, b] of consecutive samples where ``values`` changes sign (exact zeros
    skipped); with ``breaks``, brackets ending at a break are left out (a jump, not a zero).
    """
    keep = np.nonzero(values != 0)[0]
    flips = keep[:-1][np.sign(values[keep[:-1]]) != np.sign(values[keep[1:]])]
    ends = keep[1:][np.sign(values[keep[:-1]]) != np.sign(values[keep[1:]])]
    brackets = [(lam[a], lam[b]) for a, b in zip(flips, ends, strict=True)]
    return [(a, b) for a, b in brackets if not np.any(np.isclose(b, breaks, rtol=0, atol=0))]


# ---------------------------------------------------------------------------- extrema


def test_extrema_are_sympys_exact_roots():
    points = [[0, 0], [1, 3], [sympy.Rational(5, 2), -2], [4, 1]]
    lam = sympy.Symbol("lambda")
    curve = sum((sympy.binomial(3, i) * (1 - lam) ** (3 - i) * lam ** i * sympy.Matrix(p)
                 for i, p in enumerate(points)), sympy.zeros(2, 1))
    exact = sorted(float(r) for k in range(2)
                   for r in sympy.solve(sympy.diff(curve[k], lam), lam)
                   if r.is_real and 0 <= r <= 1)
    got = extrema(BezierCurve(np.array(points, dtype=float)))
    # Simple roots of a cubic with O(1) coefficients: round-off times a modest condition.
    np.testing.assert_allclose(got, exact, atol=1e-12)


@pytest.mark.parametrize("kind", KINDS)
def test_extrema_bracket_every_sampled_sign_change(kind):
    curve = every_kind(RNG_POINTS)[kind]
    found = extrema(curve)
    lam, _ = sampled(curve)
    speed = curve(lam, 1)
    for k in range(2):
        for i in np.nonzero(speed[:-1, k] * speed[1:, k] < 0)[0]:
            assert np.any((found >= lam[i] - 1e-12) & (found <= lam[i + 1] + 1e-12)), \
                (kind, k, lam[i])
    # And every extremum found zeroes some coordinate of P' (to round-off of |P'|).
    at = curve(found, 1)
    assert np.all(np.abs(at).min(axis=1) <= 1e-9 * np.abs(speed).max())


def test_extrema_of_a_rational_circle_are_the_quarter_points():
    # The circle's four quarter arcs: x' or y' is zero at their ends, and nowhere else.
    c = circle([0.0, 0.0], 2.0)
    found = extrema(c)
    points = c(found)
    assert np.all(np.isclose(np.abs(points).max(axis=1), 2.0, atol=1e-12))
    assert len(points) >= 4


def test_extrema_of_a_curve_without_bernstein_form_are_searched_numerically():
    # The derivative of a NURBS curve is no polynomial: the numerical path answers.
    d = circle([0.0, 0.0], 1.0).derivative()
    found = extrema(d)
    lam, _ = sampled(d, 4001)
    second = d(lam, 1)
    for k in range(2):
        for a, b in sign_changes(lam, second[:, k], breaks=d.breaks):
            assert np.any((found >= a) & (found <= b))
    assert np.all(np.abs(d(found, 1)).min(axis=1) <= 1e-9)


@pytest.mark.parametrize("kind", [*KINDS, "nurbs", "circle", "3d"])
def test_the_tuned_extrema_are_the_readable_ones(kind):
    from course.interrogation import _extrema_per_piece

    if kind == "nurbs":
        curve = NURBSCurve(RNG_POINTS, [1.0, 2.0, 0.5, 1.0, 3.0, 1.0, 0.7], order=4)
    elif kind == "circle":
        curve = circle([0.5, 0.0], 2.0)
    elif kind == "3d":
        curve = BSplineCurve(np.column_stack([RNG_POINTS, RNG_POINTS[::-1, 0]]), order=4)
    else:
        curve = every_kind(RNG_POINTS)[kind]
    fast, readable = extrema(curve), _extrema_per_piece(curve)
    assert fast.shape == readable.shape
    # Both polish the same companion-matrix roots by Newton's method: round-off apart.
    np.testing.assert_allclose(fast, readable, atol=1e-12 * np.ptp(curve.domain))


def test_a_constant_coordinate_gives_no_extrema():
    flat = BezierCurve([[0.0, 1.0], [1.0, 1.0], [3.0, 1.0]])
    assert extrema(flat).size == 0


# ----------------------------------------------------------------------- bounding box


def assert_box_is_tight(curve):
    lower, upper = bounding_box(curve)
    lam, values = sampled(curve)
    h = np.diff(lam).max()
    bend = np.abs(curve(lam, 2)).max(axis=0)
    slack = h * h * bend / 8 + 1e-12 * (1 + np.abs(values).max())
    assert np.all(values >= lower - 1e-12 * (1 + np.abs(lower)))
    assert np.all(values <= upper + 1e-12 * (1 + np.abs(upper)))
    assert np.all(values.min(axis=0) - lower <= slack)
    assert np.all(upper - values.max(axis=0) <= slack)
    return lower, upper


@pytest.mark.parametrize("kind", KINDS)
def test_bounding_box_is_tight_for_every_kind(kind):
    assert_box_is_tight(every_kind(RNG_POINTS)[kind])


def test_bounding_box_of_the_circle_is_exact():
    lower, upper = bounding_box(circle([1.0, -2.0], 3.0))
    np.testing.assert_allclose(lower, [-2.0, -5.0], atol=1e-13)
    np.testing.assert_allclose(upper, [4.0, 1.0], atol=1e-13)


@SETTINGS
@given(points_strategy(4), st.sampled_from(["bezier", "bspline", "nurbs"]))
def test_bounding_box_is_never_looser_than_the_control_points(points, kind):
    points = np.array(points)
    assume(np.ptp(points, axis=0).min() > 1e-3)
    if kind == "bezier":
        curve = BezierCurve(points)
    elif kind == "bspline":
        curve = BSplineCurve(np.vstack([points, points[::-1] * 0.5]), order=3)
    else:
        curve = NURBSCurve(points, [1.0, 2.0, 0.5, 1.0], order=3)
    lower, upper = assert_box_is_tight(curve)
    tiny = 1e-12 * (1 + np.abs(curve.control_points).max())
    assert np.all(lower >= curve.control_points.min(axis=0) - tiny)
    assert np.all(upper <= curve.control_points.max(axis=0) + tiny)


def test_bounding_box_in_3d():
    curve = BezierCurve([[0, 0, 0], [1, 2, -1], [2, -1, 3], [3, 0, 0]])
    lower, upper = assert_box_is_tight(curve)
    assert lower.shape == upper.shape == (3,)


# ------------------------------------------------------------------------ inflections


def test_inflections_are_sympys_exact_roots():
    points = [[0, 0], [1, 2], [3, -2], [4, 1]]
    lam = sympy.Symbol("lambda")
    curve = sum((sympy.binomial(3, i) * (1 - lam) ** (3 - i) * lam ** i * sympy.Matrix(p)
                 for i, p in enumerate(points)), sympy.zeros(2, 1))
    d1, d2 = curve.diff(lam), curve.diff(lam, 2)
    cross = sympy.expand(d1[0] * d2[1] - d1[1] * d2[0])
    exact = sorted(float(r) for r in sympy.solve(cross, lam) if r.is_real and 0 < r < 1)
    got = inflections(BezierCurve(np.array(points, dtype=float)))
    np.testing.assert_allclose(got, exact, atol=1e-12)


@pytest.mark.parametrize("kind", KINDS)
def test_inflections_are_the_sampled_curvature_sign_changes(kind):
    curve = every_kind(RNG_POINTS)[kind]
    found = inflections(curve)
    lam, _ = sampled(curve)
    changes = sign_changes(lam, curvature(curve, lam))
    assert len(changes) == len(found), (kind, changes, found)
    for (a, b), f in zip(changes, found, strict=True):
        assert a - 1e-12 <= f <= b + 1e-12


def test_a_touching_zero_of_curvature_is_no_inflection():
    # y = x^4 has curvature 12x^2/(...) >= 0: zero at x = 0, but it never changes sign.
    # As a quartic Bézier on [-1, 1], mapped to u = (x + 1)/2: its Bernstein points.
    lam = np.linspace(0, 1, 5)
    x = 2 * lam - 1
    from course._bernstein import power_to_bernstein

    u = sympy.Symbol("u")
    poly = sympy.Poly(sympy.expand((2 * u - 1) ** 4), u).all_coeffs()[::-1]
    y_points = power_to_bernstein(4) @ np.array([float(c) for c in poly])
    curve = BezierCurve(np.column_stack([np.linspace(-1, 1, 5), y_points]))
    assert np.allclose(curve(lam)[:, 1], x ** 4)
    assert inflections(curve).size == 0


def test_inflections_at_a_hermite_break_where_curvature_jumps_sign():
    # A C1 Hermite spline: a left arc bending one way, then a right arc the other way.
    spline = catmull_rom([[0, 0], [1, 1], [2, 1], [3, 0], [4, 0]])
    found = inflections(spline)
    lam, _ = sampled(spline)
    changes = sign_changes(lam, curvature(spline, lam))
    assert len(changes) == len(found)
    for (a, b), f in zip(changes, found, strict=True):
        assert a - 1e-12 <= f <= b + 1e-12
    # The sign flips across λ = 1 (the second derivative jumps there), found as a break.
    assert np.sign(curvature(spline, 1 - 1e-9)) != np.sign(curvature(spline, 1 + 1e-9)) \
        or 1.0 not in found


# --------------------------------------------------------------------- canonical form


def brute_class(points):
    """Classify a cubic by sampling: cusp, loop, or the number of curvature sign changes."""
    curve = BezierCurve(points)
    lam = np.linspace(0, 1, 4001)
    if polyline_crosses_itself(curve(lam)):
        return "loop"
    speed = np.linalg.norm(curve(lam, 1), axis=1)
    if speed.min() < 1e-3 * speed.max():
        return "cusp"
    d1, d2 = curve(lam, 1), curve(lam, 2)
    cross = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    sign = np.sign(cross[np.abs(cross) > 1e-9 * np.abs(cross).max()])
    changes = int(np.count_nonzero(sign[:-1] != sign[1:]))
    return ["arch", "single inflection", "double inflection"][changes]


def polyline_crosses_itself(xy, block=100):
    """Whether two segments of the polyline ``xy`` that share no end point cross.

    The segments are taken a block at a time; only pairs of blocks whose bounding boxes
    overlap are tested, every segment of one against every segment of the other.
    """
    a, b = xy[:-1], xy[1:]
    blocks = [slice(start, start + block) for start in range(0, len(a), block)]
    boxes = [(np.minimum(a[s], b[s]).min(axis=0), np.maximum(a[s], b[s]).max(axis=0))
             for s in blocks]
    for i, first in enumerate(blocks):
        for j in range(i, len(blocks)):
            second = blocks[j]
            if np.any(boxes[i][1] < boxes[j][0]) or np.any(boxes[j][1] < boxes[i][0]):
                continue
            index = np.arange(len(a))
            k, m = np.meshgrid(index[first], index[second], indexing="ij")
            keep = m >= k + 2  # neighbours share an end point
            k, m = k[keep], m[keep]
            p, r = a[k], b[k] - a[k]
            q, s = a[m], b[m] - a[m]
            denom = r[:, 0] * s[:, 1] - r[:, 1] * s[:, 0]
            ok = np.abs(denom) > 0
            safe = np.where(ok, denom, 1)
            qp = q - p
            t = (qp[:, 0] * s[:, 1] - qp[:, 1] * s[:, 0]) / safe
            w = (qp[:, 0] * r[:, 1] - qp[:, 1] * r[:, 0]) / safe
            if np.any(ok & (t >= 0) & (t <= 1) & (w >= 0) & (w <= 1)):
                return True
    return False


def test_the_crossing_oracle_sees_a_figure_eight_and_not_a_circle():
    angle = np.linspace(0, 2 * np.pi, 801)
    eight = np.column_stack([np.sin(angle), np.sin(2 * angle)])[:-1]  # not closed
    circle = np.column_stack([np.cos(angle), np.sin(angle)])[:-1]
    assert polyline_crosses_itself(eight)
    assert not polyline_crosses_itself(circle)


def near_a_boundary(x, y):
    # The regions narrow where the parabolas steepen: a margin growing with x² keeps the
    # sampled oracle (4001 samples) clear of loops too small for it to see.
    margin = 0.05 * (1 + x * x)
    cusp = (-x * x + 2 * x + 3) / 4
    loop = (-x * x + 3 * x) / 3 if x <= 0 else (np.sqrt(max(3 * (4 * x - x * x), 0)) - x) / 2
    return (abs(y - 1) < margin or abs(x - 1) < margin or
            (x <= 1 and (abs(y - cusp) < margin or abs(y - loop) < margin)))


@settings(deadline=None, max_examples=60)
@given(st.floats(-4, 3), st.floats(-4, 3))
def test_classify_cubic_agrees_with_brute_force(x, y):
    assume(not near_a_boundary(x, y))
    points = np.array([[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [x, y]])
    # Any affine image keeps the class: rotate, shear and move it.
    matrix = np.array([[2.0, 0.5], [-0.7, 1.5]])
    moved = points @ matrix.T + [3.0, -1.0]
    np.testing.assert_allclose(canonical_point(moved), [x, y], atol=1e-10)
    assert classify_cubic(BezierCurve(moved)) == brute_class(moved)


@pytest.mark.parametrize("xy, expected", [((0.5, 2.0), "single inflection"),
                                          ((0.0, 0.9), "double inflection"),
                                          ((-1.0, 0.0), "cusp"), ((-1.0, -0.5), "loop"),
                                          ((0.5, 0.0), "arch"), ((2.0, 0.0), "arch")])
def test_canonical_regions_of_known_points(xy, expected):
    assert canonical_regions(*xy) == expected
    if expected != "cusp":
        assert brute_class(np.array([[0, 0], [0, 1], [1, 1], xy], dtype=float)) == expected


def test_the_cusp_parabola_is_derived_by_sympy():
    from course.interrogation import derive_cusp_curve

    x = sympy.Symbol("x", real=True)
    assert sympy.simplify(derive_cusp_curve() - (-x**2 + 2 * x + 3) / 4) == 0
    # and a point on it gives a cubic whose derivative vanishes somewhere in [0, 1]
    for xv in (-2.0, -0.5, 0.5):
        yv = float(derive_cusp_curve().subs(x, xv))
        assert canonical_regions(xv, yv) == "cusp"
        curve = BezierCurve([[0, 0], [0, 1], [1, 1], [xv, yv]])
        u = 2 / (3 - xv)
        np.testing.assert_allclose(curve(u, 1), 0.0, atol=1e-12)


def test_classify_cubic_uses_the_reversed_curve_when_the_first_three_are_collinear():
    points = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 2.0]])
    assert classify_cubic(BezierCurve(points)) == brute_class(points)


# --------------------------------------------------------------------------- y given x


@pytest.mark.parametrize("kind", KINDS)
def test_y_given_x_finds_every_sampled_crossing(kind):
    curve = every_kind(RNG_POINTS)[kind]
    lam, values = sampled(curve)
    for x in (-1.0, 0.0, 0.7):
        ys = y_given_x(curve, x)
        side = np.sign(values[:, 0] - x)
        crossings = np.nonzero(side[:-1] * side[1:] < 0)[0]
        assert len(ys) == len(crossings), (kind, x)
        # y at each sampled crossing, by linear interpolation: error h² |P''| / 8.
        t = (x - values[crossings, 0]) / (values[crossings + 1, 0] - values[crossings, 0])
        approx = values[crossings, 1] + t * (values[crossings + 1, 1] - values[crossings, 1])
        h = np.diff(lam).max() * np.abs(curve(lam, 1)).max()
        np.testing.assert_allclose(ys, approx, atol=h * h * 10 + 1e-9)


def test_y_given_x_of_the_circle():
    ys = y_given_x(circle([0.0, 0.0], 1.0), 0.6)
    np.testing.assert_allclose(np.sort(ys), [-0.8, 0.8], atol=1e-13)


# --------------------------------------------------------------------------- bad input


def test_bad_input_is_refused_clearly():
    with pytest.raises(TypeError, match="curve must be a course curve"):
        extrema([[0, 0], [1, 1]])
    with pytest.raises(TypeError, match="curve must be a course curve"):
        bounding_box(np.zeros((3, 2)))
    space = BezierCurve([[0, 0, 0], [1, 1, 1], [2, 0, 1]])
    with pytest.raises(ValueError, match="plane curve"):
        inflections(space)
    with pytest.raises(ValueError, match="plane curve"):
        y_given_x(space, 0.0)
    with pytest.raises(ValueError, match="degree 3"):
        classify_cubic(BezierCurve([[0, 0], [1, 1], [2, 0]]))
    with pytest.raises(ValueError, match="single cubic piece"):
        classify_cubic(BSplineCurve(RNG_POINTS, order=4))
    with pytest.raises(ValueError, match="collinear"):
        classify_cubic(BezierCurve([[0, 0], [1, 1], [2, 2], [3, 3]]))
    with pytest.raises(TypeError, match="rational"):
        classify_cubic(NURBSCurve([[0, 0], [0, 1], [1, 1], [1, 0]], [1, 2, 1, 1], order=4))
    with pytest.raises(TypeError, match="x must be a number"):
        y_given_x(BezierCurve([[0, 0], [1, 1]]), "1")
    with pytest.raises(ValueError, match="x must be finite"):
        y_given_x(BezierCurve([[0, 0], [1, 1]]), float("nan"))
    with pytest.raises(ValueError, match="runs along the line"):
        y_given_x(BezierCurve([[1, 0], [1, 1], [1, 3]]), 1.0)
    with pytest.raises(ValueError, match=r"shape \(4, 2\)"):
        canonical_point([[0, 0], [1, 1]])


def test_lists_and_arrays_are_the_same_input():
    as_list = [[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [-1.0, -0.5]]
    np.testing.assert_array_equal(canonical_point(as_list), canonical_point(np.array(as_list)))
    assert isinstance(BezierCurve(as_list), Curve)
