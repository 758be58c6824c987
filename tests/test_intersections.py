"""Tests of course.intersections: Bézier pieces, crossings of two curves and of one curve.

Oracles: crossings of fine polylines (sign changes of the orientation tests), the
``bezier`` package's ``Curve.intersect``, exact cases (a parabola and a line), crossings
built on purpose in 3-D, and brute-force sampling for a loop.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from course.curve import PiecewiseCurve
from course.intersections import (
    bezier_pieces,
    intersections,
    piecewise_from_bezier,
    self_intersections,
)
from tests.geometry_curves import (
    KINDS,
    WAVE,
    WAVE3,
    Circle,
    bezier_piece,
    every_kind,
    natural_spline,
    polyline_crossings,
    random_piecewise,
)

SETTINGS = settings(deadline=None, max_examples=30)
P = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 1.0], [3.0, 0.0]])



@pytest.mark.parametrize("seed", range(6))
def test_intersections_match_polyline_sign_changes(seed):
    rng = np.random.default_rng(seed)
    a = random_piecewise(rng, 3, 3, 2, scale=2.0)
    b = random_piecewise(rng, 2, 3, 2, scale=2.0)
    ours = intersections(a, b)
    crossings = polyline_crossings(a, b)
    assert len(ours) == len(crossings)
    size = 4.0
    for lam_a, lam_b in ours:
        assert np.linalg.norm(a(lam_a) - b(lam_b)) <= 1e-12 * size


def test_intersections_match_the_bezier_package():
    import bezier  # the bezier package: an oracle (test extra)
    rng = np.random.default_rng(7)
    checked = 0
    for _ in range(25):
        pa, pb = rng.uniform(0, 1, (4, 2)), rng.uniform(0, 1, (4, 2))
        theirs = bezier.Curve(np.asfortranarray(pa.T), 3).intersect(
            bezier.Curve(np.asfortranarray(pb.T), 3)).T
        theirs = theirs[np.lexsort((theirs[:, 1], theirs[:, 0]))] if len(theirs) else theirs
        ours = intersections(bezier_piece(pa), bezier_piece(pb))
        assert ours.shape == theirs.shape
        np.testing.assert_allclose(ours, theirs, atol=1e-10)
        checked += len(ours)
    assert checked > 5


def test_intersections_exact_cases():
    parabola = PiecewiseCurve([-2, 2], [[[-2, 4], [1, -4], [0, 1]]])
    line = PiecewiseCurve([0, 1], [[[-2, 1], [4, 0]]])
    np.testing.assert_allclose(intersections(parabola, line), [[-1, 0.25], [1, 0.75]],
                               atol=1e-15)
    np.testing.assert_allclose(intersections(line, parabola), [[0.25, -1], [0.75, 1]],
                               atol=1e-15)
    far = PiecewiseCurve([0, 1], [[[-2, 10], [4, 0]]])
    assert intersections(parabola, far).shape == (0, 2)


def test_intersections_in_3d():
    """A line through a chosen point of a 3-D spline meets it there (and a shifted one misses)."""
    curve = random_piecewise(np.random.default_rng(11), 5, 3, 3)
    target = 2.345
    point, tangent = curve(target), curve(target, 1)
    across = np.cross(tangent, [0.3, -0.2, 1.0])
    line = PiecewiseCurve([-1, 1], [[point - across, across]])  # point at λ = 0
    hits = intersections(curve, line)
    np.testing.assert_allclose(hits, [[target, 0.0]], atol=1e-12)
    missing = PiecewiseCurve([-1, 1], [[point - across + 1e-3 * np.cross(tangent, across),
                                        across]])
    assert intersections(curve, missing).shape == (0, 2)


def test_a_tangential_touch_is_found_once():
    parabola = PiecewiseCurve([-1, 1], [[[-1, 1], [1, -2], [0, 1]]])
    tangent_line = PiecewiseCurve([-1, 1], [[[-1, 0], [1, 0]]])  # (λ, 0)
    hits = intersections(parabola, tangent_line)
    assert hits.shape == (1, 2)
    # Second-order contact (y = λ² against y = 0): the curves are within the rounding of
    # their quadratic spans' points (3² ε of the size √5, see test_intersections_touches)
    # for |λ| up to about √(9 ε) √5, so the touch is determined only to that (speed 1).
    bound = 4 * np.sqrt(9 * np.finfo(float).eps) * np.sqrt(5)
    np.testing.assert_allclose(hits, [[0.0, 0.0]], atol=bound)


def test_self_intersections_of_a_loop_and_a_figure_eight():
    loop = bezier_piece([[0, 0], [3, 2], [-1, 2], [2, 0]])
    hits = self_intersections(loop)
    assert hits.shape == (1, 2) and hits[0, 0] < hits[0, 1]
    np.testing.assert_allclose(loop(hits[0, 0]), loop(hits[0, 1]), atol=1e-14)
    # Brute force: the nearest pair of samples far apart in λ.
    t = np.linspace(0, 1, 1501)
    p = loop(t)
    d = np.linalg.norm(p[:, None] - p[None], axis=2) + np.tri(len(t), k=50) * 1e9
    i, j = np.unravel_index(np.argmin(d), d.shape)
    np.testing.assert_allclose(sorted((t[i], t[j])), hits[0], atol=2e-3)
    eight = natural_spline([[0, 0], [1, 1], [2, 0], [1, -1], [0, 0], [-1, 1], [-2, 0],
                            [-1, -1], [0, 0]])
    # It passes through the origin at λ = 0, 4 and 8 (and crosses there).
    hits = self_intersections(eight)
    np.testing.assert_allclose(hits, [[0, 4], [0, 8], [4, 8]], atol=1e-9)
    assert self_intersections(bezier_piece(P)).shape == (0, 2)


def test_bezier_pieces_reproduce_every_span():
    curve = random_piecewise(np.random.default_rng(2), 4, 3, 3)
    breaks, control = bezier_pieces(curve)
    for j in range(4):
        u = np.linspace(0, 1, 7)
        lam = breaks[j] + u * (breaks[j + 1] - breaks[j])
        naive = bezier_piece(control[j])(u)
        np.testing.assert_allclose(naive, curve(lam), atol=1e-13)


def test_piecewise_from_bezier_undoes_bezier_pieces():
    curve = random_piecewise(np.random.default_rng(4), 3, 3, 2)
    breaks, control = bezier_pieces(curve)
    again = piecewise_from_bezier(control, breaks)
    lam = np.linspace(*curve.domain, 31)
    np.testing.assert_allclose(again(lam), curve(lam), atol=1e-13)
    chain = piecewise_from_bezier([P, P + 3])  # unit spans: piece j is u = λ - j
    np.testing.assert_allclose(chain(np.array([0.25, 1.25])),
                               [bezier_piece(P)(0.25), bezier_piece(P + 3)(0.25)], atol=1e-14)
    with pytest.raises(ValueError, match="same degree"):
        piecewise_from_bezier([P, P[:3]])
    with pytest.raises(ValueError, match="one more entry"):
        piecewise_from_bezier([P, P], breaks=[0, 1])


def test_bezier_pieces_of_a_non_polynomial_curve_are_refused():
    with pytest.raises(TypeError, match="not a polynomial"):
        bezier_pieces(Circle())
    with pytest.raises(TypeError, match="not a polynomial"):
        intersections(Circle(), Circle(2.0))


@SETTINGS
@given(st.integers(0, 10**6))
def test_intersections_are_symmetric_and_exact(seed):
    rng = np.random.default_rng(seed)
    a = bezier_piece(rng.uniform(0, 1, (4, 2)))
    b = bezier_piece(rng.uniform(0, 1, (4, 2)))
    ab, ba = intersections(a, b), intersections(b, a)
    assert ab.shape == ba.shape
    np.testing.assert_allclose(ab, ba[np.lexsort((ba[:, 0], ba[:, 1]))][:, ::-1], atol=1e-9)
    for lam_a, lam_b in ab:
        assert np.linalg.norm(a(lam_a) - b(lam_b)) <= 1e-13


@pytest.mark.parametrize("kind", KINDS)
def test_bezier_pieces_of_every_kind(kind):
    curve = every_kind(WAVE3)[kind]
    breaks, control = bezier_pieces(curve)
    for j in range(len(control)):
        u = np.linspace(0, 1, 5)
        lam = breaks[j] + u * (breaks[j + 1] - breaks[j])
        np.testing.assert_allclose(bezier_piece(control[j])(u), curve(lam), atol=1e-12)


def test_intersections_between_kinds_match_polyline_crossings():
    kinds = every_kind(WAVE)
    line = PiecewiseCurve([0, 1], [[[-0.5, 1.5], [8.0, 0.0]]])
    mirrored = every_kind(WAVE[::-1] * [1, -1] + [0, 3])
    for name, curve in kinds.items():
        for other in (line, mirrored["bspline"], mirrored["natural"]):
            found = intersections(curve, other)
            assert len(found) == len(polyline_crossings(curve, other, 2000)), name
            for lam_a, lam_b in found:
                assert np.linalg.norm(curve(lam_a) - other(lam_b)) <= 1e-12 * 8
