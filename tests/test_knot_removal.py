"""Knot removal (course.bspline_algorithms.remove_knot, A5.8), degree reduction (A5.11) and
knot normalisation (course.knot_removal).

Oracles: knot insertion (removing an inserted knot gives back the original points);
degree elevation (reducing an elevated curve gives back the original curve); dense
sampling of the change, which must stay within the returned bound; and geomdl's test
values (orbingol/NURBS-Python, tests/test_BSpline_Curve2D.py: the cubic on knots
0, 0, 0, 0, 0.33, 0.66, 1, 1, 1, 1 and its normalised-knot twin), where geomdl removes
and reduces without a tolerance, which is ``tol=inf`` here.
"""

import numpy as np
import pytest

from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.bspline_algorithms import remove_knot
from course.knot_removal import normalize_knots, reduce_bezier, reduce_degree

GEOMDL_POINTS = [[5.0, 5.0], [10.0, 10.0], [20.0, 15.0], [35.0, 15.0], [45.0, 10.0],
                 [50.0, 5.0]]
GEOMDL_KNOTS = [0.0, 0.0, 0.0, 0.0, 0.33, 0.66, 1.0, 1.0, 1.0, 1.0]
GEOMDL_DELTA = 0.001  # the peers' own tolerance for values printed to three decimals


@pytest.fixture
def geomdl_curve():
    return BSplineCurve(GEOMDL_POINTS, order=4, knots=GEOMDL_KNOTS)


def dense_gap(a, b):
    lam = np.linspace(*a.domain, 4001)
    return float(np.linalg.norm(a(lam) - b(lam), axis=1).max())


# -------------------------------------------------------------------- geomdl's cases


@pytest.mark.parametrize("param, res", [(0.0, (5.0, 5.0)), (0.3, (18.617, 13.377)),
                                        (0.5, (27.645, 14.691)), (0.6, (32.143, 14.328)),
                                        (1.0, (50.0, 5.0))])
def test_geomdl_curve_evaluates_to_geomdls_values(geomdl_curve, param, res):
    assert np.abs(geomdl_curve(param) - res).max() < GEOMDL_DELTA


@pytest.mark.parametrize("knot", [0.33, 0.66])
def test_geomdl_knot_removal_counts(geomdl_curve, knot):
    removed = remove_knot(geomdl_curve, knot, 1, tol=np.inf)
    assert len(removed.control_points) == len(GEOMDL_POINTS) - 1
    assert knot not in removed.knots.tolist()
    assert len(removed.knots) == len(GEOMDL_KNOTS) - 1


def test_geomdl_knot_removal_needs_tol_here(geomdl_curve):
    # The cubic is C2 at 0.33 but not a single cubic across it: removal changes it.
    with pytest.raises(ValueError, match="cannot be removed"):
        remove_knot(geomdl_curve, 0.33)


def test_geomdl_degree_reduction_counts(geomdl_curve):
    reduced = reduce_degree(geomdl_curve, tol=np.inf)
    assert reduced.degree == 2
    assert len(reduced.control_points) == len(GEOMDL_POINTS) - 1


@pytest.mark.parametrize("param, res", [(0.0, (5.0, 5.0)), (0.33333, (19.9998, 13.7499)),
                                        (0.5, (27.5, 14.687)), (0.66666, (34.9997, 13.75)),
                                        (1.0, (50.0, 5.0))])
def test_geomdl_normalised_knots(param, res):
    curve = BSplineCurve(GEOMDL_POINTS, order=4, knots=[0, 0, 0, 0, 1, 2, 3, 3, 3, 3])
    normal = normalize_knots(curve)
    assert normal.domain == (0.0, 1.0)
    assert np.abs(normal(param) - res).max() < GEOMDL_DELTA
    assert np.allclose(normal(param), curve(3 * param), atol=1e-12)


# --------------------------------------------------------------------- round trips


@pytest.mark.parametrize("order, times", [(2, 1), (3, 1), (3, 2), (4, 1), (4, 3), (5, 2)])
def test_removing_an_inserted_knot_gives_the_curve_back(order, times):
    points = np.random.default_rng(order).normal(size=(7, 3))
    curve = BSplineCurve(points, order=order)
    fine = curve.insert_knot(0.37, times)
    back = remove_knot(fine, 0.37, times)
    # Removal solves a well-conditioned least-squares problem: round-off of the points.
    np.testing.assert_allclose(back.control_points, points, atol=1e-12)
    np.testing.assert_allclose(back.knots, curve.knots, atol=1e-15)


def test_removal_stays_within_its_bound(geomdl_curve):
    for tol in (0.35, 1.0):
        removed = remove_knot(geomdl_curve, 0.33, tol=tol)
        assert dense_gap(removed, geomdl_curve) <= tol
    with pytest.raises(ValueError, match=r"move by up to 0\.3"):
        remove_knot(geomdl_curve, 0.33, tol=0.2)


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
    with pytest.raises(ValueError, match="degree at least 2"):
        reduce_degree(BSplineCurve([[0, 0], [1, 1], [2, 0]], order=2))
    with pytest.raises(ValueError, match="clamped"):
        reduce_degree(BSplineCurve(GEOMDL_POINTS, order=3, knots="uniform"))
    with pytest.raises(ValueError, match="degree at least 2"):
        reduce_bezier([[0, 0], [1, 1]])
