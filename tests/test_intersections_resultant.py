"""The algebraic route of course.intersections (course._resultant) against its oracles.

Oracles: SymPy's own resultant (the Bézout determinant is the resultant up to a constant),
the subdivision route of the same module (forced by switching the algebraic route off),
the ``bezier`` package, and exact crossings built on purpose (shared end points, a
tangent line, far-away coordinates, a line through a loop's double point).
"""

import numpy as np
import pytest
import sympy

from course import _resultant
from course import intersections as module
from course.curve import PiecewiseCurve
from course.intersections import intersections
from tests.geometry_curves import bezier_piece, random_piecewise


def _subdivided(a, b, monkeypatch):
    """The crossings by subdivision alone (the route every fallback takes)."""
    with monkeypatch.context() as patch:
        patch.setattr(_resultant, "MAX_DEGREE", 0)
        module._CACHE.clear()
        result = intersections(a, b)
    module._CACHE.clear()
    return result


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_bezout_determinant_is_the_resultant_up_to_a_constant(n):
    rng = np.random.default_rng(n)
    s = sympy.Symbol("s")
    xs, ys = rng.uniform(-1, 1, n + 1), rng.uniform(-1, 1, n + 1)
    basis = [sympy.binomial(n, k) * s**k * (1 - s) ** (n - k) for k in range(n + 1)]
    tensor = _resultant.bezout_tensor(n)
    ratios = []
    for x, y in rng.uniform(-1, 1, (4, 2)):
        p, q = xs - x, ys - y
        matrix = np.einsum("ijkl,k,l->ij", tensor, p, q)
        exact = sympy.resultant(sum(float(c) * b for c, b in zip(p, basis)),
                                sum(float(c) * b for c, b in zip(q, basis)), s)
        ratios.append(np.linalg.det(matrix) / float(exact))
    np.testing.assert_allclose(ratios, ratios[0], rtol=1e-9)
    assert abs(ratios[0]) > 1e-6
    # On the curve the matrix is singular, with the kernel (1, s, s², ...).
    s0 = 0.37
    u = np.array([float(b.subs(s, s0)) for b in basis])
    matrix = np.einsum("ijkl,k,l->ij", tensor, xs - xs @ u, ys - ys @ u)
    kernel = s0 ** np.arange(n)
    np.testing.assert_allclose(matrix @ kernel, 0.0, atol=1e-12)


def test_the_algebraic_route_agrees_with_subdivision(monkeypatch):
    rng = np.random.default_rng(15)
    checked = 0
    for _ in range(60):
        n, m = rng.integers(1, 5, 2)
        a = bezier_piece(rng.uniform(0, 1, (n + 1, 2)))
        b = bezier_piece(rng.uniform(0, 1, (m + 1, 2)))
        ours, slow = intersections(a, b), _subdivided(a, b, monkeypatch)
        assert ours.shape == slow.shape
        np.testing.assert_allclose(ours, slow, atol=1e-9)
        for lam_a, lam_b in ours:
            assert np.linalg.norm(a(lam_a) - b(lam_b)) <= 1e-13
        checked += len(ours)
    for _ in range(10):
        a = random_piecewise(rng, 3, 3, 2, scale=2.0)
        b = random_piecewise(rng, 2, 3, 2, scale=2.0)
        ours, slow = intersections(a, b), _subdivided(a, b, monkeypatch)
        np.testing.assert_allclose(ours, slow, atol=1e-9)
        checked += len(ours)
    assert checked > 40


def test_the_benchmark_pair_takes_the_algebraic_route_and_matches_bezier(monkeypatch):
    import bezier  # the bezier package: an oracle (test extra)

    first = np.array([[0.0, 0.0], [1.0, 3.0], [2.0, -3.0], [3.0, 0.0]])
    second = np.array([[0.0, 0.4], [1.2, -2.0], [1.9, 2.8], [3.1, -0.3]])
    a, b = bezier_piece(first), bezier_piece(second)
    calls = []
    original = module._search
    monkeypatch.setattr(module, "_search", lambda *args: calls.append(1) or original(*args))
    ours = intersections(a, b)
    assert not calls  # no subdivision was needed
    theirs = bezier.Curve(np.asfortranarray(first.T), 3).intersect(
        bezier.Curve(np.asfortranarray(second.T), 3)).T
    np.testing.assert_allclose(ours, theirs[np.argsort(theirs[:, 0])], atol=1e-12)


def test_crossings_at_shared_end_points(monkeypatch):
    rng = np.random.default_rng(3)
    for _ in range(20):
        p, q = rng.uniform(0, 1, (4, 2)), rng.uniform(0, 1, (4, 2))
        q[0] = p[-1]  # b starts where a ends
        a, b = bezier_piece(p), bezier_piece(q)
        ours = intersections(a, b)
        assert any(np.allclose(row, [1.0, 0.0], atol=1e-12) for row in ours)
        np.testing.assert_allclose(ours, _subdivided(a, b, monkeypatch), atol=1e-9)


def test_far_from_the_origin_and_at_every_scale():
    p = np.array([[0.0, 0.0], [1.0, 3.0], [2.0, -3.0], [3.0, 0.0]])
    q = np.array([[0.0, 0.4], [1.2, -2.0], [1.9, 2.8], [3.1, -0.3]])
    near = intersections(bezier_piece(p), bezier_piece(q))
    for offset, scale in (([1e4, -3e4], 1.0), ([0.0, 0.0], 1e-6), ([5e3, 5e3], 1e3)):
        moved = intersections(bezier_piece(p * scale + offset), bezier_piece(q * scale + offset))
        np.testing.assert_allclose(moved, near, atol=1e-9)


def test_tangent_lines_of_a_parabola_touch_it_once():
    parabola = PiecewiseCurve([-1, 1], [[[-1, 1], [1, -2], [0, 1]]])
    for x0 in (-0.6, 0.0, 0.35):
        tangent = PiecewiseCurve([-1, 1], [[[x0 - 1, x0 * x0 - 2 * x0], [1, 2 * x0]]])
        hits = intersections(parabola, tangent)
        assert hits.shape == (1, 2)
        np.testing.assert_allclose(parabola(hits[0, 0]), [x0, x0 * x0], atol=1e-7)


def test_a_line_through_the_double_point_of_a_loop_crosses_both_branches(monkeypatch):
    loop = bezier_piece([[0, 0], [3, 2], [-1, 2], [2, 0]])
    (first, second), = module.self_intersections(loop)
    node = loop(first)
    line = PiecewiseCurve([0, 1], [[node - [0.3, 1.0], [0.6, 2.0]]])  # through the node
    hits = intersections(loop, line)
    at_node = hits[np.abs(hits[:, 1] - 0.5) < 1e-9]
    np.testing.assert_allclose(sorted(at_node[:, 0]), [first, second], atol=1e-9)
    np.testing.assert_allclose(hits, _subdivided(loop, line, monkeypatch), atol=1e-9)
    assert len(hits) == 3  # and once more, away from the node


def test_overlapping_pieces_still_get_the_clear_error():
    points = np.array([[0, 0], [1, 2], [2, -1], [3, 1]], dtype=float)
    piece = bezier_piece(points)
    with pytest.raises(ValueError, match="overlap along a stretch"):
        intersections(piece, piece)
    homogeneous = np.column_stack([points, np.ones(4)])
    # The resultant vanishes identically, and says so (the caller then subdivides).
    assert _resultant.crossing_starts(_resultant.implicit_form(homogeneous), homogeneous) is None
