"""The two-cubic route of course.intersections (course._resultant.cubic_crossing_starts).

Oracles: SymPy's own resultant of the two cubics (the Bézout determinant is the resultant
up to a constant), NumPy's roots of it, the general (Bernstein, NumPy) route of the same
module, the subdivision route (forced by switching the algebraic route off), the
``bezier`` package, and crossings built on purpose (next to a double point of the
implicitised cubic, a degree-elevated parabola, far-off coordinates).
"""

import gc

import numpy as np
import pytest
import sympy

from course import _resultant
from course import intersections as module
from course.bezier import BezierCurve
from course.curve import PiecewiseCurve
from course.intersections import intersections
from tests.geometry_curves import bezier_piece
from tests.test_intersections_resultant import _subdivided


def _power(points):
    """Per coordinate, the power coefficients (highest first) of a Bézier piece on [0, 1]."""
    points = np.asarray(points, dtype=float)
    b0, b1, b2, b3 = points
    rows = [b3 - 3 * b2 + 3 * b1 - b0, 3 * (b0 - 2 * b1 + b2), 3 * (b1 - b0), b0]
    return np.array(rows).T.tolist()


def _resultant_coefficients(pa, pb):
    entries, resultant, _ = _resultant.cubic_resultant()
    (a3, a2, a1, ax), (b3, b2, b1, by) = _power(pa)
    (x3, x2, x1, x0), (y3, y2, y1, y0) = _power(pb)
    return np.array(resultant(*entries(a1, a2, a3, b1, b2, b3, x0 - ax, x1, x2, x3,
                                       y0 - by, y1, y2, y3)))


@pytest.mark.parametrize("seed", range(3))
def test_the_cubic_resultant_is_sympys_resultant_up_to_a_constant(seed):
    rng = np.random.default_rng(seed)
    pa, pb = rng.integers(-4, 5, (4, 2)), rng.integers(-4, 5, (4, 2))
    s, t = sympy.symbols("s t")

    def bezier(points, u):
        return [sum(sympy.binomial(3, k) * u**k * (1 - u) ** (3 - k) * int(points[k][c])
                    for k in range(4)) for c in range(2)]

    (xa, ya), (xb, yb) = bezier(pa, s), bezier(pb, t)
    exact = sympy.Poly(sympy.resultant(xa - xb, ya - yb, s), t).all_coeffs()[::-1]
    exact = np.array([float(c) for c in exact] + [0.0] * (10 - len(exact)))
    ours = _resultant_coefficients(pa, pb)
    k = int(np.argmax(np.abs(exact)))
    np.testing.assert_allclose(ours, exact * ours[k] / exact[k], atol=1e-9 * abs(ours[k]))
    assert abs(ours[k]) > 1e-6


def test_the_starts_bracket_the_roots_of_the_resultant():
    rng = np.random.default_rng(5)
    checked = 0
    for _ in range(40):
        pa, pb = rng.uniform(0, 1, (4, 2)), rng.uniform(0, 1, (4, 2))
        starts = _resultant.cubic_crossing_starts(_power(pa), _power(pb))
        if starts is None:
            continue
        roots = np.roots(_resultant_coefficients(pa, pb)[::-1])
        real = np.sort(roots[np.abs(roots.imag) < 1e-7].real)
        inside = real[(real >= 0) & (real <= 1)]
        assert len(starts) == len(inside)
        for (_, t, lo, hi), root in zip(starts, inside):
            assert lo <= root <= hi and lo <= t <= hi
        checked += len(starts)
    assert checked > 30


def test_the_cubic_route_agrees_with_the_general_route():
    rng = np.random.default_rng(8)
    compared = 0
    for _ in range(40):
        pa, pb = rng.uniform(0, 1, (4, 2)), rng.uniform(0, 1, (4, 2))
        fast = _resultant.cubic_crossing_starts(_power(pa), _power(pb))
        ha, hb = (np.column_stack([p, np.ones(4)]) for p in (pa, pb))
        general = _resultant.crossing_starts(_resultant.implicit_form(ha), hb)
        assert (fast is None) == (general is None)
        if fast is None:
            continue
        assert len(fast) == len(general)
        for (s, t, lo, hi), (s2, t2, lo2, hi2) in zip(fast, general):
            assert (lo, hi) == (lo2, hi2)
            assert abs(t - t2) <= 1e-6
            if -0.5 < s < 1.5:  # near A's double point s may differ; Newton decides
                assert abs(s - s2) <= 1e-4
        compared += len(fast)
    assert compared > 30


def test_a_crossing_next_to_a_double_point_of_the_implicitised_cubic(monkeypatch):
    """B crosses A where A's algebraic curve has another branch close by (at s = 2.32).

    The start's first guess (t from the Bernstein polygon) gave that branch's s, which
    dropped the crossing; only the s at the refined root may rule a start out.
    """
    pa = [[0.79270125, 0.64266221], [0.09507281, 0.73970207], [0.36924595, 0.34357469],
          [0.74495534, 0.03873927]]
    pb = [[0.77671772, 0.58092925], [0.71161223, 0.76911331], [0.86061136, 0.85590099],
          [0.28278392, 0.55609592]]
    import bezier  # the bezier package: an oracle (test extra)

    theirs = bezier.Curve(np.asfortranarray(np.array(pa).T), 3).intersect(
        bezier.Curve(np.asfortranarray(np.array(pb).T), 3)).T
    a, b = BezierCurve(pa), BezierCurve(pb)
    ours = intersections(a, b)
    np.testing.assert_allclose(ours, theirs, atol=1e-9)
    np.testing.assert_allclose(ours, [[0.0157863501, 0.1264819587]], atol=1e-9)
    np.testing.assert_allclose(ours, _subdivided(a, b, monkeypatch), atol=1e-9)
    starts = _resultant.cubic_crossing_starts(_power(pa), _power(pb))
    assert any(abs(s - ours[0, 0]) < 1e-6 for s, _, _, _ in starts)


def test_random_cubic_pairs_agree_with_subdivision_and_bezier(monkeypatch):
    import bezier

    rng = np.random.default_rng(21)
    checked = 0
    for _ in range(80):
        pa, pb = rng.uniform(0, 1, (4, 2)), rng.uniform(0, 1, (4, 2))
        a, b = BezierCurve(pa), BezierCurve(pb)
        ours = intersections(a, b)
        np.testing.assert_allclose(ours, _subdivided(a, b, monkeypatch), atol=1e-9)
        try:
            theirs = bezier.Curve(np.asfortranarray(pa.T), 3).intersect(
                bezier.Curve(np.asfortranarray(pb.T), 3)).T
        except NotImplementedError:  # bezier gives up on some tangencies
            theirs = None
        if theirs is not None:
            theirs = theirs[np.lexsort((theirs[:, 1], theirs[:, 0]))] if len(theirs) else \
                theirs.reshape(0, 2)
            np.testing.assert_allclose(ours, theirs, atol=1e-9)
        for lam_a, lam_b in ours:
            assert np.linalg.norm(a(lam_a) - b(lam_b)) <= 1e-13
        checked += len(ours)
    assert checked > 40


def test_a_bezier_curve_and_its_piecewise_twin_give_the_same_crossings():
    rng = np.random.default_rng(4)
    for _ in range(10):
        pa, pb = rng.uniform(0, 1, (4, 2)), rng.uniform(0, 1, (5, 2))
        direct = intersections(BezierCurve(pa), BezierCurve(pb))
        twins = intersections(bezier_piece(pa), bezier_piece(pb))
        np.testing.assert_allclose(direct, twins, atol=1e-12)
    # The search data read straight from the control points equals the NumPy extraction.
    curve = BezierCurve(rng.uniform(-3, 3, (4, 2)))
    fast, general = module._Curve(curve), module._Curve(bezier_piece(curve.control_points))
    np.testing.assert_allclose(fast.power, general.power, atol=1e-13)
    np.testing.assert_allclose(fast.homogeneous, general.homogeneous, rtol=0, atol=1e-13)
    np.testing.assert_allclose(fast.box, general.box, rtol=0, atol=1e-13)
    assert fast.lams == list(general.lams) == [0.0, 1.0]


def test_a_degree_elevated_parabola_falls_back_to_subdivision(monkeypatch):
    parabola = BezierCurve(BezierCurve([[0, 0], [1, 2], [2, 0]]).elevate().control_points)
    line = BezierCurve([[-0.5, 0.5], [0.5, 0.7], [1.5, 0.9], [2.5, 1.1]])  # a cubic too
    # A's cubic coefficients vanish, so does the resultant: the route says it cannot decide.
    power = module._curve_data(parabola).power[0]
    assert _resultant.cubic_crossing_starts(power, module._curve_data(line).power[0]) is None
    hits = intersections(parabola, line)
    assert hits.shape == (2, 2)
    np.testing.assert_allclose(parabola(hits[:, 0]), line(hits[:, 1]), atol=1e-13)
    np.testing.assert_allclose(hits, _subdivided(parabola, line, monkeypatch), atol=1e-9)


def test_far_off_and_tiny_cubics():
    p = np.array([[0.0, 0.0], [1.0, 3.0], [2.0, -3.0], [3.0, 0.0]])
    q = np.array([[0.0, 0.4], [1.2, -2.0], [1.9, 2.8], [3.1, -0.3]])
    near = intersections(BezierCurve(p), BezierCurve(q))
    assert near.shape == (3, 2)
    for offset, scale in (([1e5, -3e5], 1.0), ([0.0, 0.0], 1e-8), ([5e3, 5e3], 1e4)):
        moved = intersections(BezierCurve(p * scale + offset), BezierCurve(q * scale + offset))
        np.testing.assert_allclose(moved, near, atol=1e-8)


def test_the_cache_follows_the_curve():
    first = BezierCurve([[0, 0], [1, 3], [2, -3], [3, 0]])
    second = PiecewiseCurve([0, 1], [[[0, 0.4], [3.1, -0.7]]])
    module._CACHE.clear()
    expected = intersections(first, second)
    key = id(first)
    assert module._CACHE[key][0]() is first
    data = module._curve_data(first)
    assert module._curve_data(first) is data  # reused while the curve lives
    del first, data
    gc.collect()
    assert key not in module._CACHE  # and dropped with it
    # A stale entry under a reused id is never returned for another curve.
    other = BezierCurve([[0, 0], [1, 3], [2, -3], [3, 0]])
    module._CACHE[id(other)] = (lambda: None, "stale")
    assert isinstance(module._curve_data(other), module._Curve)
    np.testing.assert_allclose(intersections(other, second), expected, atol=0)
    module._CACHE.clear()
