"""Knot removal (course.bspline_algorithms.remove_knot, A5.8), degree reduction (A5.11) and
knot normalisation (course.knot_removal).

Oracles:

* knot insertion: removing an inserted knot gives back the original points, and A5.8's
  answer solves every insertion equation but the one at its "first control point out"
  (the insertion matrix comes from :func:`insert_knot` on the identity, a separate code
  path);
* dense sampling of the change, which must stay within the removal test's distance;
* degree elevation (reducing an elevated curve gives back the original curve);
* the peers' published cases, through the public API: geomdl (orbingol/NURBS-Python) for
  knot removal on a curve and a surface, degree reduction and knot normalisation.

geomdl's conventions differ in two ways, both stated where its cases are used. Its
``remove_knot`` (geomdl/helpers.py, ``knot_removal``) runs A5.8's removal test with a fixed
absolute tolerance, ``10e-4`` (that is 1e-3), but removes the knot whether or not the test
passes: when it fails, the old control points stay and the one at A5.8's "first control
point out" is dropped. Its cases therefore only count knots and points; here that is
``tol=inf`` (which keeps A5.8's new points), and the default (round-off) refuses the same
removals. Its degree reduction
(``degree_reduction``, eqs. 5.41-5.42 of *The NURBS Book*) computes no error bound (eqs.
5.45-5.46), which here is ``tol=inf`` again.
"""

import numpy as np
import pytest

from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.bspline_algorithms import insert_knot, multiplicity, remove_knot, remove_knot_once
from course.bspline_surface import BSplineSurface
from course.knot_removal import (
    normalize_knot_vector,
    normalize_knots,
    reduce_bezier,
    reduce_degree,
)
from tests import geomdl_surface_data

GEOMDL_POINTS = [[5.0, 5.0], [10.0, 10.0], [20.0, 15.0], [35.0, 15.0], [45.0, 10.0],
                 [50.0, 5.0]]
GEOMDL_KNOTS = [0.0, 0.0, 0.0, 0.0, 0.33, 0.66, 1.0, 1.0, 1.0, 1.0]
GEOMDL_DELTA = 0.001  # the peers' own tolerance for values printed to three decimals
EPS = np.finfo(float).eps


@pytest.fixture
def geomdl_curve():
    """geomdl's ``curve7`` (tests/fixtures/curves.py) and ``spline_curve`` (tests/test_curve.py)."""
    return BSplineCurve(GEOMDL_POINTS, order=4, knots=GEOMDL_KNOTS)


def geomdl_surface5():
    """geomdl's ``surface5`` (tests/fixtures/surfaces.py): the 6 x 6 bicubic grid of
    tests/geomdl_surface_data.py with its two directions exchanged (its list runs along x
    first), on the knots 0,0,0,0, 0.33, 0.66, 1,1,1,1 both ways."""
    grid = np.array(geomdl_surface_data.POINTS).reshape(6, 6, 3).transpose(1, 0, 2)
    return BSplineSurface(grid, 4, 4, GEOMDL_KNOTS, GEOMDL_KNOTS)


def remove_in_surface(surface, direction, knot, times, tol):
    """Knot removal on a surface in u or v through the public curve API: every row (u) or
    column (v) of the grid is a B-spline curve on that direction's knots, and the surface
    is the grid of the curves that removal gives back. A point of the surface is a convex
    combination of points of those curves (7.5.2), so it moves by at most the largest of
    their moves."""
    grid = np.asarray(surface.control_points)
    axis = "uv".index(direction)
    moved = np.moveaxis(grid, axis, 0)  # moved[:, j] is one curve's control points
    knots = [surface.knots_u, surface.knots_v]
    order = [surface.order_u, surface.order_v][axis]
    curves = [remove_knot(BSplineCurve(moved[:, j], order, knots[axis]), knot, times, tol=tol)
              for j in range(moved.shape[1])]
    knots[axis] = curves[0].knots
    new = np.stack([c.control_points for c in curves], axis=1)
    return BSplineSurface(np.moveaxis(new, 0, axis), surface.order_u, surface.order_v, *knots)


def dense_gap(a, b):
    lam = np.linspace(*a.domain, 4001)
    return float(np.linalg.norm(a(lam) - b(lam), axis=1).max())


# --------------------------------------------------------------- geomdl's knot removal


def test_geomdl_curve_evaluates_to_geomdls_values(geomdl_curve):
    # tests/test_curve.py, test_bspline_curve2d_eval: the curve the removals start from.
    for param, res in [(0.0, (5.0, 5.0)), (0.3, (18.617, 13.377)), (0.5, (27.645, 14.691)),
                       (0.6, (32.143, 14.328)), (1.0, (50.0, 5.0))]:
        assert np.abs(geomdl_curve(param) - res).max() < GEOMDL_DELTA


@pytest.mark.parametrize("param, num_remove", [(0.33, 1), (0.66, 1)])
def test_geomdl_curve2d_remove_knot(geomdl_curve, param, num_remove):
    # tests/algorithms/test_knot.py, test_bspline_curve2d_remove_knot (and the same case
    # in tests/test_curve.py): one point and one copy fewer.
    s_pre = multiplicity(geomdl_curve.knots, param)
    removed = remove_knot(geomdl_curve, param, num_remove, tol=np.inf)
    assert len(removed.control_points) == len(GEOMDL_POINTS) - num_remove
    assert multiplicity(removed.knots, param) == s_pre - num_remove


def test_geomdl_curve2d_remove_knot_kv(geomdl_curve):
    # tests/algorithms/test_knot.py, test_bspline_curve2d_remove_knot_kv.
    removed = remove_knot(geomdl_curve, 0.66, 1, tol=np.inf)
    assert 0.66 not in removed.knots.tolist()
    assert multiplicity(removed.knots, 0.66) == 0


@pytest.mark.parametrize("knot", [0.33, 0.66])
def test_geomdls_removals_are_refused_by_default(geomdl_curve, knot):
    # The cubic is C2 at 0.33 and 0.66 but not one cubic across either: A5.8's test fails
    # (geomdl removes anyway), so the default tolerance refuses.
    with pytest.raises(ValueError, match="cannot be removed 1 time"):
        remove_knot(geomdl_curve, knot)


@pytest.mark.parametrize("direction, knot", [("u", 0.33), ("u", 0.66), ("v", 0.33),
                                             ("v", 0.66)])
def test_geomdl_surface_remove_knot(direction, knot):
    # tests/algorithms/test_knot.py, test_bspline_surface_remove_knot_u and _v: a row (u)
    # or a column (v) of control points fewer, one copy fewer in that direction.
    surface = geomdl_surface5()
    removed = remove_in_surface(surface, direction, knot, 1, tol=np.inf)
    axis = "uv".index(direction)
    before = [surface.knots_u, surface.knots_v][axis]
    after = [removed.knots_u, removed.knots_v][axis]
    assert removed.control_points.shape[axis] == surface.control_points.shape[axis] - 1
    assert removed.control_points.shape[1 - axis] == surface.control_points.shape[1 - axis]
    assert multiplicity(after, knot) == multiplicity(before, knot) - 1


@pytest.mark.parametrize("direction, knot", [("u", 0.66), ("v", 0.33)])
def test_geomdl_surface_remove_knot_kv(direction, knot):
    # tests/algorithms/test_knot.py, test_bspline_surface_remove_knot_kv_u (0.66 in u) and
    # _kv_v (0.33 in v).
    removed = remove_in_surface(geomdl_surface5(), direction, knot, 1, tol=np.inf)
    after = [removed.knots_u, removed.knots_v]["uv".index(direction)]
    assert knot not in after.tolist() and multiplicity(after, knot) == 0


def test_surface_removal_is_bounded_like_the_curves():
    # Inserting a knot into the surface and removing it again through its rows gives the
    # surface back; removing a needed knot moves it by at most the rows' tested distance.
    surface = geomdl_surface5()
    finer = surface.insert_knot("v", 0.5, 2)
    back = remove_in_surface(finer, "v", 0.5, 2, tol=None)
    growth = (sweep_growth(4, np.sort(GEOMDL_KNOTS + [0.5, 0.5]), 0.5)
              * sweep_growth(4, np.sort(GEOMDL_KNOTS + [0.5]), 0.5))
    np.testing.assert_allclose(back.control_points, surface.control_points,
                               atol=64 * EPS * np.abs(surface.control_points).max() * growth)
    columns = np.asarray(surface.control_points)  # columns[i] is a curve in v
    bound = max(remove_knot_once(columns[i], 4, GEOMDL_KNOTS, 0.33)[2] for i in range(6))
    moved = remove_in_surface(surface, "v", 0.33, 1, tol=np.inf)
    u = v = np.linspace(0, 1, 201)
    gap = np.linalg.norm(moved(u, v, grid=True) - surface(u, v, grid=True), axis=-1).max()
    assert 0 < gap <= bound


# ------------------------------------------------------------------------ A5.8 itself


def sweep_growth(order, knots, knot):
    """How much A5.8's sweeps can magnify rounding: each step divides by α_i (from the left)
    or 1 - α_i (from the right), α_i = (u - λ_i) / (λ_{i+p+1} - λ_i) over the window
    r-p ... r-s, so an error grows by at most the product of 1 / min(α_i, 1 - α_i)."""
    knots = np.asarray(knots, float)
    r = int(np.flatnonzero(knots == knot)[-1])
    s = int(np.count_nonzero(knots == knot))
    i = np.arange(r - (order - 1), r - s + 1)
    alpha = (knot - knots[i]) / (knots[i + order] - knots[i])
    return float(np.prod(1 / np.minimum(alpha, 1 - alpha)))


def insertion_matrix(order, coarse, knot):
    """Q = A R: the control points after inserting ``knot`` into the spline on ``coarse``."""
    matrix, _ = insert_knot(np.eye(len(coarse) - order), order, coarse, knot)
    return matrix


@pytest.mark.parametrize("order, s", [(2, 1), (3, 1), (3, 2), (4, 1), (4, 2), (4, 3),
                                      (5, 1), (5, 2), (5, 4), (6, 3)])
def test_a58_solves_every_insertion_equation_but_one(order, s):
    rng = np.random.default_rng(100 * order + s)
    inner = np.sort(np.concatenate([rng.uniform(0.05, 0.95, 4), [0.5] * s]))
    knots = np.concatenate([[0.0] * order, inner, [1.0] * order])
    points = rng.normal(size=(len(knots) - order, 3))
    new, coarse, bound = remove_knot_once(points, order, knots, 0.5)
    np.testing.assert_array_equal(coarse, np.delete(knots, np.flatnonzero(knots == 0.5)[-1]))
    matrix = insertion_matrix(order, coarse, 0.5)
    residual = np.linalg.norm(matrix @ new - points, axis=1)
    r = int(np.flatnonzero(knots == 0.5)[-1])
    out = (2 * r - s - (order - 1)) // 2  # A5.8's "first control point out"
    # Every other equation holds to round-off of the sweeps: a few ulps of the points,
    # magnified by the sweeps' divisions.
    scale = np.abs(points).max() * sweep_growth(order, knots, 0.5)
    assert np.delete(residual, out).max() <= 64 * EPS * scale
    # The one left over is off by at most the tested distance (equal to it for p - s even),
    # up to the same round-off.
    assert residual[out] <= bound + 64 * EPS * scale
    if (order - 1 - s) % 2 == 0:
        assert abs(residual[out] - bound) <= 64 * EPS * scale
    # And the curve moves by at most that (dense sampling can only see less).
    assert dense_gap(BSplineCurve(new, order, coarse), BSplineCurve(points, order, knots)) \
        <= bound * (1 + 1e-12)


@pytest.mark.parametrize("order, times", [(2, 1), (2, 2), (3, 1), (3, 2), (3, 3), (4, 1),
                                          (4, 3), (4, 4), (5, 2), (6, 5)])
def test_removing_an_inserted_knot_gives_the_curve_back(order, times):
    points = np.random.default_rng(order).normal(size=(7, 3))
    curve = BSplineCurve(points, order=order)
    knot = 0.37 * curve.domain[1]
    fine = curve.insert_knot(knot, times)
    growth = 1.0
    for copy in range(times):  # the sweeps of each copy, on the knots it is removed from
        growth *= sweep_growth(order, np.sort(np.append(curve.knots, [knot] * (times - copy))),
                               knot)
    back = remove_knot(fine, knot, times)
    np.testing.assert_allclose(back.control_points, points,
                               atol=64 * EPS * np.abs(points).max() * growth)
    np.testing.assert_allclose(back.knots, curve.knots, atol=1e-15)


def test_removal_is_refused_past_its_bound_and_allowed_within(geomdl_curve):
    _, _, bound = remove_knot_once(geomdl_curve.control_points, 4, geomdl_curve.knots, 0.33)
    removed = remove_knot(geomdl_curve, 0.33, tol=bound * (1 + 1e-9))
    assert dense_gap(removed, geomdl_curve) <= bound
    with pytest.raises(ValueError, match=rf"move by up to {bound:.3f}"):
        remove_knot(geomdl_curve, 0.33, tol=bound * (1 - 1e-9))


def test_removal_stops_at_the_copies_that_fit():
    # A simple knot the curve needs, inserted twice more: two copies go, the third cannot.
    rng = np.random.default_rng(5)
    knots = [0, 0, 0, 0, 0.3, 0.5, 0.8, 1, 1, 1, 1]
    base = BSplineCurve(rng.normal(size=(7, 2)), 4, knots)
    triple = base.insert_knot(0.5, 2)
    with pytest.raises(ValueError, match="only 2 of them fit"):
        remove_knot(triple, 0.5, 3)
    partial = remove_knot(triple, 0.5, 3, partial=True)
    np.testing.assert_allclose(partial.control_points, base.control_points, atol=1e-12)
    assert multiplicity(partial.knots, 0.5) == 1
    # The curve's own method offers the same.
    method = triple.remove_knot(0.5, 3, partial=True)
    np.testing.assert_array_equal(method.control_points, partial.control_points)
    with pytest.raises(ValueError, match="only 2 of them fit"):
        triple.remove_knot(0.5, 3)
    same = remove_knot(base, 0.5, partial=True)  # none fits: the curve as it was
    np.testing.assert_array_equal(same.control_points, base.control_points)
    # The moves of successive copies add up against tol.
    _, _, first = remove_knot_once(base.control_points, 4, base.knots, 0.5)
    with pytest.raises(ValueError, match="not even one fits"):
        remove_knot(base, 0.5, tol=first / 2)


def test_a_full_multiplicity_knot_is_removable_where_the_pieces_meet():
    # Multiplicity d: the curve may jump; one copy can go only where its pieces meet.
    points = np.array([[0, 0], [1, 2], [2, 2], [3, 0], [4, 1], [5, 0]], float)
    knots = [0, 0, 0, 1, 1, 1, 2, 2, 2]
    jump = BSplineCurve(points, 3, knots)
    with pytest.raises(ValueError, match=r"move by up to 2\.23607"):  # |(2, 2) - (3, 0)|
        remove_knot(jump, 1.0, tol=2.0)
    met = points.copy()
    met[3] = met[2]  # the right piece starts where the left one ends
    joined = BSplineCurve(met, 3, knots)
    back = remove_knot(joined, 1.0)
    assert multiplicity(back.knots, 1.0) == 2 and len(back.control_points) == 5
    assert dense_gap(back, joined) <= 64 * EPS * 5  # round-off of points of size 5


def test_the_method_is_the_function(geomdl_curve):
    fine = geomdl_curve.insert_knot(0.5, 2)
    by_method = fine.remove_knot(0.5, times=2)
    by_function = remove_knot(fine, 0.5, 2)
    np.testing.assert_array_equal(by_method.control_points, by_function.control_points)
    np.testing.assert_allclose(by_method.control_points, GEOMDL_POINTS, atol=1e-12)
    with pytest.raises(ValueError, match="cannot be removed 1 time"):
        geomdl_curve.remove_knot(0.66, tol=1e-3)


def test_a_closed_curve_comes_back_open_and_the_same():
    points = np.array([[0, 0], [2, 0], [3, 1], [2, 3], [0, 2], [-1, 1.0]])
    ring = BSplineCurve(points, order=4, periodic=True)
    fine = ring.insert_knot(2.5)
    back = remove_knot(fine, 2.5)
    assert not back.periodic and back.domain == ring.domain
    np.testing.assert_allclose(back.control_points, ring.control_points, atol=1e-12)
    assert dense_gap(back, ring) <= 1e-12
    with pytest.raises(ValueError, match="cannot be removed"):
        remove_knot(ring, 3.0)  # a simple knot of a curve that truly bends there


def test_bad_input_is_refused(geomdl_curve):
    from course.nurbs import NURBSCurve

    with pytest.raises(TypeError, match="BSplineCurve"):
        remove_knot(BezierCurve([[0, 0], [1, 1]]), 0.5)
    with pytest.raises(TypeError, match="curve must be a course.bspline.BSplineCurve"):
        remove_knot(NURBSCurve(GEOMDL_POINTS, [1, 2, 1, 1, 2, 1], knots=GEOMDL_KNOTS), 0.33)
    with pytest.raises(ValueError, match="interior knot"):
        remove_knot(geomdl_curve, 0.5)
    with pytest.raises(ValueError, match="interior knot"):
        remove_knot(geomdl_curve, 0.0)
    with pytest.raises(ValueError, match="multiplicity 1"):
        remove_knot(geomdl_curve, 0.33, times=2, tol=np.inf)
    with pytest.raises(ValueError, match="non-negative"):
        remove_knot(geomdl_curve, 0.33, tol=-1)
    with pytest.raises(TypeError, match="tol must be a distance"):
        remove_knot(geomdl_curve, 0.33, tol="big")
    with pytest.raises(TypeError, match="partial must be True or False"):
        remove_knot(geomdl_curve, 0.33, partial="yes")
    with pytest.raises(TypeError, match="times must be an integer"):
        remove_knot(geomdl_curve, 0.33, times=1.5)
    for knot in (0.5, 0.0, 1.0):
        with pytest.raises(ValueError, match="knot must be one of the knots, strictly inside"):
            remove_knot_once(GEOMDL_POINTS, 4, GEOMDL_KNOTS, knot)
    with pytest.raises(ValueError, match="knots"):
        remove_knot_once(GEOMDL_POINTS, 4, GEOMDL_KNOTS[:-1], 0.33)


# ------------------------------------------------------------------- degree reduction


def test_geomdl_degree_reduce_degree(geomdl_curve):
    # tests/test_algorithms_degree.py, test_bspline_curve_degree_reduce_degree (and
    # tests/test_curve.py, test_bspline_curve2d_degree_reduce_degree): degree 3 -> 2.
    assert reduce_degree(geomdl_curve, tol=np.inf).degree == 2


def test_geomdl_degree_reduce_ctrlpts_size(geomdl_curve):
    # tests/test_algorithms_degree.py, test_bspline_curve_degree_reduce_ctrlpts_size: one
    # control point fewer (each simple interior knot stays simple).
    reduced = reduce_degree(geomdl_curve, tol=np.inf)
    assert len(reduced.control_points) == len(GEOMDL_POINTS) - 1
    np.testing.assert_array_equal(reduced.knots, [0, 0, 0, 0.33, 0.66, 1, 1, 1])


@pytest.mark.parametrize("order", [3, 4, 5])
def test_reducing_an_elevated_curve_gives_it_back(order):
    points = np.random.default_rng(10 + order).normal(size=(6, 2))
    curve = BSplineCurve(points, order=order, knots=np.concatenate(
        [[0] * order, np.linspace(0, 1, 6 - order + 2)[1:-1], [1] * order]))
    reduced = reduce_degree(curve.elevate())
    assert reduced.order == order
    assert dense_gap(reduced, curve) <= 1e-9


def test_reduce_degree_stays_within_tol(geomdl_curve):
    reduced = reduce_degree(geomdl_curve, tol=1.0)
    assert dense_gap(reduced, geomdl_curve) <= 1.0
    with pytest.raises(ValueError, match="cannot be reduced"):
        reduce_degree(geomdl_curve, tol=0.01)


def test_reduce_degree_reports_a_bound_that_holds(geomdl_curve):
    reduced, bound = reduce_degree(geomdl_curve, tol=np.inf, with_bound=True)
    assert 0 < dense_gap(reduced, geomdl_curve) <= bound
    same = reduce_degree(geomdl_curve, tol=bound, with_bound=True)
    np.testing.assert_array_equal(same[0].control_points, reduced.control_points)
    with pytest.raises(ValueError, match=rf"move by up to {bound:.4g}"):
        reduce_degree(geomdl_curve, tol=bound * (1 - 1e-9))
    quadratic = BSplineCurve(GEOMDL_POINTS[:4], order=3, knots=[0, 0, 0, 0.5, 1, 1, 1])
    _, zero = reduce_degree(quadratic.elevate(), with_bound=True)
    assert zero <= 1e-12 * 50  # round-off of points of size 50
    with pytest.raises(TypeError, match="with_bound must be True or False"):
        reduce_degree(geomdl_curve, with_bound="yes")


def test_one_piece_reduces_as_its_bezier_curve():
    control = np.array([[0, 0], [1, 3], [3, -1], [4, 2], [5, 0]], dtype=float)
    curve = BSplineCurve(control, order=5)  # no interior knot: one Bézier piece
    reduced, bound = reduce_degree(curve, tol=np.inf, with_bound=True)
    points, piece_bound = reduce_bezier(control)
    # Extraction of the one piece gives its points back to round-off (blossoms at 0 and 1).
    np.testing.assert_allclose(reduced.control_points, points, atol=64 * EPS * 5)
    assert bound == pytest.approx(piece_bound, rel=1e-12)


def test_reduce_bezier_bound_holds_and_keeps_the_ends():
    control = np.array([[0, 0], [1, 3], [3, -1], [4, 2], [5, 0]], dtype=float)
    reduced, bound = reduce_bezier(control)
    assert np.array_equal(reduced[0], control[0]) and np.array_equal(reduced[-1], control[-1])
    lam = np.linspace(0, 1, 2001)
    gap = np.linalg.norm(BezierCurve(reduced)(lam) - BezierCurve(control)(lam), axis=1).max()
    assert gap <= bound
    cubic = BezierCurve(control[:4])
    again, zero = reduce_bezier(cubic.elevate().control_points)
    assert zero <= 1e-12
    np.testing.assert_allclose(again, control[:4], atol=1e-12)


def test_reduce_degree_bad_input():
    with pytest.raises(ValueError, match="degree at least 2"):
        reduce_degree(BSplineCurve([[0, 0], [1, 1], [2, 0]], order=2))
    with pytest.raises(ValueError, match="clamped"):
        reduce_degree(BSplineCurve(GEOMDL_POINTS, order=3, knots="uniform"))
    with pytest.raises(ValueError, match="degree at least 2"):
        reduce_bezier([[0, 0], [1, 1]])
    with pytest.raises(TypeError, match="BSplineCurve"):
        reduce_degree(BezierCurve(GEOMDL_POINTS))


# ---------------------------------------------------------------- knot normalisation


def test_geomdl_normalize_knot_vector():
    # tests/test_knotvector.py, test_normalize_knot_vector1, compared exactly as there
    # (each quotient k/10 is correctly rounded, as the literal is).
    out = normalize_knot_vector((-5, -5, -3, -2, 2, 3, 5, 5))
    assert out.tolist() == [0.0, 0.0, 0.2, 0.3, 0.7, 0.8, 1.0, 1.0]


@pytest.mark.parametrize("param, res", [(0.0, (5.0, 5.0)), (0.33333, (19.9998, 13.7499)),
                                        (0.5, (27.5, 14.687)), (0.66666, (34.9997, 13.75)),
                                        (1.0, (50.0, 5.0))])
def test_geomdl_normalised_knots(param, res):
    # tests/test_curve.py, test_bspline_curve2d_eval_kv_norm1: knots 0,0,0,0,1,2,3,3,3,3
    # normalised to [0, 1]; test_bspline_curve2d_eval_kv_norm2 is the same curve at 3 u.
    curve = BSplineCurve(GEOMDL_POINTS, order=4, knots=[0, 0, 0, 0, 1, 2, 3, 3, 3, 3])
    normal = normalize_knots(curve)
    assert normal.domain == (0.0, 1.0)
    assert np.abs(normal(param) - res).max() < GEOMDL_DELTA
    assert np.abs(curve(3 * param) - res).max() < GEOMDL_DELTA
    # The same polynomial pieces in u = λ / 3: values agree to round-off of size 50.
    np.testing.assert_allclose(normal(param), curve(3 * param), atol=1e-12)


def test_normalising_keeps_the_curve_and_scales_its_derivatives():
    rng = np.random.default_rng(8)
    knots = np.concatenate([[-2.0] * 3, np.sort(rng.uniform(-2, 5, 4)), [5.0] * 3])
    curve = BSplineCurve(rng.normal(size=(7, 2)), 3, knots)
    normal = normalize_knots(curve)
    u = np.linspace(0, 1, 101)
    lam = -2 + 7 * u
    np.testing.assert_allclose(normal(u), curve(lam), atol=1e-12)
    np.testing.assert_allclose(normal(u, 1), 7 * curve(lam, 1), atol=1e-10)
    np.testing.assert_array_equal(normalize_knot_vector(knots, 3), normal.knots)


def test_normalising_by_the_domain_of_an_unclamped_vector():
    knots = np.arange(8.0)  # order 3: domain [2, 5]
    np.testing.assert_allclose(normalize_knot_vector(knots, 3), (knots - 2) / 3, rtol=1e-15)
    np.testing.assert_allclose(normalize_knot_vector(knots), knots / 7, rtol=1e-15)


@pytest.mark.parametrize("args, error, words", [
    (([0, 1, 0.5, 2],), ValueError, "non-decreasing"),
    (([1, 1, 1],), ValueError, "zero width"),
    (([0, 1, np.nan],), ValueError, "knots"),
    (([3.0],), ValueError, "at least two knots"),
    (("knots",), TypeError, "knots"),
    (([0, 0, 1, 1], 1.5), TypeError, "order must be an integer"),
    (([0, 0, 1, 1], 3), ValueError, "order must be at most 2"),
    (([0, 0, 1, 1, 1, 1], 3), ValueError, "zero width"),
])
def test_normalize_knot_vector_bad_input(args, error, words):
    with pytest.raises(error, match=words):
        normalize_knot_vector(*args)


def test_normalize_knots_wants_a_bspline():
    with pytest.raises(TypeError, match="BSplineCurve"):
        normalize_knots(BezierCurve(GEOMDL_POINTS))
