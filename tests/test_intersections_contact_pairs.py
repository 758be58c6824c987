"""The pieces of the intersection search near a contact: sub-pieces, the separating
direction, feet on a piece, and contact pairs (course.intersections, course._polish).

Oracles: the Bernstein form summed term by term (eq. 7.12), points placed on purpose at
a known distance from a piece along its normal, and pieces built as parts of one
another by de Casteljau at known parameters.
"""

import math

import numpy as np
import pytest

from course._polish import CONTACT, _foot_finder, contact_pair
from course.intersections import _apart, _Piece, _RationalPiece
from tests.test_intersections_contact import _split


def _bernstein(points, t):
    """Σ_i C(n, i) t^i (1 - t)^(n - i) P_i (eq. 7.12), term by term: (len(t), dim)."""
    points = np.asarray(points, dtype=float)
    n = len(points) - 1
    t = np.asarray(t, dtype=float)[:, None]
    return sum(math.comb(n, i) * t**i * (1 - t) ** (n - i) * points[i] for i in range(n + 1))


def _piece(points, u0=0.0, u1=1.0):
    return _Piece(np.asarray(points, dtype=float).T.tolist(), 0, u0, u1)


def _gentle(rng, dim, degree=3):
    """Bézier points of a gently curved piece: steadily along the first axis (so it has a
    tangent cone), a little across."""
    points = np.zeros((degree + 1, dim))
    points[:, 0] = np.linspace(0.0, 1.0, degree + 1)
    points[1:-1, 1:] = rng.uniform(-0.2, 0.2, (degree - 1, dim - 1))
    return points


def _normal(points, t):
    """A unit normal of the plane piece at t (its tangent turned a quarter)."""
    n = len(points) - 1
    legs = np.diff(points, axis=0) * n
    tangent = _bernstein(legs, [t])[0]
    return np.array([-tangent[1], tangent[0]]) / np.linalg.norm(tangent)


@pytest.mark.parametrize("degree, dim", [(1, 2), (3, 2), (3, 3), (5, 2)])
def test_a_part_of_a_piece_is_the_piece_on_that_range(degree, dim):
    rng = np.random.default_rng(degree * 10 + dim)
    s = np.linspace(0.0, 1.0, 7)
    for _ in range(10):
        points = rng.uniform(-1, 1, (degree + 1, dim))
        piece = _piece(points, 0.25, 0.75)
        t0, t1 = sorted(rng.uniform(0, 1, 2))
        for lo, hi in ((t0, t1), (0.0, t1), (t0, 1.0)):
            part = piece.part(lo, hi)
            got = _bernstein(np.array(part.coords).T, s)
            np.testing.assert_allclose(got, _bernstein(points, lo + s * (hi - lo)),
                                       atol=1e-13)
            assert part.span == piece.span
            np.testing.assert_allclose([part.u0, part.u1], [0.25 + lo / 2, 0.25 + hi / 2],
                                       rtol=0, atol=1e-15)
        # A part from an end keeps that end's parameter exactly (clusters meet there).
        assert piece.part(0.0, t1).u0 == 0.25 and piece.part(t0, 1.0).u1 == 0.75
    assert piece.part(0.0, 1.0) is piece


def test_a_part_of_a_rational_piece_is_the_curve_on_that_range():
    rng = np.random.default_rng(3)
    points, weights = rng.uniform(-1, 1, (3, 2)), rng.uniform(0.5, 2.0, 3)
    homogeneous = np.column_stack([points * weights[:, None], weights])
    piece = _RationalPiece(homogeneous.T.tolist(), 0, 0.0, 1.0)
    part = piece.part(0.2, 0.7)
    assert isinstance(part, _RationalPiece)

    def curve(rows, t):
        h = _bernstein(np.array(rows).T, t)
        return h[:, :-1] / h[:, -1:]

    s = np.linspace(0, 1, 5)
    np.testing.assert_allclose(curve(part.homogeneous, s),
                               curve(piece.homogeneous, 0.2 + 0.5 * s), atol=1e-13)


@pytest.mark.parametrize("dim", [2, 3])
def test_pieces_that_meet_are_never_apart(dim):
    """Two pieces through a common point (b moved so that b(s) = a(t)) are never apart,
    whatever their shapes; the same b moved far across a's chord is."""
    rng = np.random.default_rng(dim)
    far = 0
    for _ in range(200):
        a_points, b_points = rng.uniform(-1, 1, (2, 4, dim))
        t, s = rng.uniform(0, 1, 2)
        b_points += _bernstein(a_points, [t])[0] - _bernstein(b_points, [s])[0]
        a, b = _piece(a_points), _piece(b_points)
        assert not _apart(a, b, 0.0) and not _apart(b, a, 0.0)
        chord = a_points[-1] - a_points[0]
        across = rng.normal(size=dim)
        across -= (across @ chord) / (chord @ chord) * chord
        across /= np.linalg.norm(across)
        reach = np.ptp(a_points @ across) + np.ptp(b_points @ across)
        moved = _piece(b_points + 3.0 * reach * across)
        if a.size >= moved.size:  # then the direction is across a's chord
            assert _apart(a, moved, 0.0) and _apart(moved, a, 0.0)
            far += 1
    assert far > 50


def test_feet_on_a_piece():
    """A point a little off the piece along its normal has its foot where it was put
    off; one a little more than the band off, or beyond an end, has none."""
    rng = np.random.default_rng(11)
    band = 1e-9
    for _ in range(20):
        points = _gentle(rng, 2)
        foot = _foot_finder(_piece(points), band)
        for t in rng.uniform(0.05, 0.95, 5):
            on = _bernstein(points, [t])[0]
            normal = _normal(points, t)
            got = foot((on + 0.5 * band * normal).tolist())
            assert got is not None and abs(got - t) <= 1e-9
            assert foot((on + 3.0 * band * normal).tolist()) is None
        beyond = points[-1] + 1e-6 * (points[-1] - points[-2])
        assert foot(beyond.tolist()) is None
        assert foot(points[-1].tolist()) == 1.0


def test_a_sub_piece_is_a_contact_with_its_part_of_the_piece():
    """A piece of an eighth of a span and its part on [0.3, 0.8] (also written
    backwards): the contact is that part of the piece and all of the other; moved off
    by ten bands, they are no contact. A part reaching beyond the piece (to 1.3 of its
    parameter) shares [0.5, 1] of it, and what is left of the two lies beyond opposite
    ends of the shared part."""
    rng = np.random.default_rng(5)
    band, tiny = 1e-9, 1e-7
    for _ in range(10):
        points = _gentle(rng, 2)
        piece = _piece(points, 0.5, 0.625)
        sub = _piece(_split(_split(points, 0.8)[0], 0.3 / 0.8)[1], 0.0, 0.125)
        for other in (sub, _piece(np.array(sub.coords).T[::-1], 0.0, 0.125)):
            found = contact_pair(piece, other, band, tiny)
            assert found is not None
            (part, whole), rest = found
            np.testing.assert_allclose([part.u0, part.u1], [0.5 + 0.3 / 8, 0.5 + 0.8 / 8],
                                       atol=1e-9 / 8)
            assert (whole.u0, whole.u1) == (0.0, 0.125) and rest == []
        normal = _normal(points, 0.55)
        moved = _piece(np.array(sub.coords).T + 10 * band * normal, 0.0, 0.125)
        assert contact_pair(piece, moved, band, tiny) is None
        beyond = _piece(_split(_split(points, 1.3)[0], 0.5 / 1.3)[1], 0.0, 0.125)
        (part, shared), rest = contact_pair(piece, beyond, band, tiny)
        np.testing.assert_allclose([part.u0, part.u1, shared.u0, shared.u1],
                                   [0.5 + 0.5 / 8, 0.625, 0.0, 0.125 * 0.5 / 0.8],
                                   atol=1e-9 / 8)
        ((left, right),) = rest
        assert (left.u0, left.u1) == (0.5, part.u0)
        assert (right.u0, right.u1) == (shared.u1, 0.125)


def test_a_rational_sub_piece_is_a_contact_and_other_weights_are_not():
    """A rational piece of an eighth of a span and its part on [0.2, 0.9] (homogeneous
    de Casteljau, its weights scaled by 3: the same curve): a contact. The same part with
    its middle weight changed by a thousandth (the same points, another curve): none."""
    rng = np.random.default_rng(8)
    band, tiny = 1e-9, 1e-7
    for _ in range(10):
        points, weights = _gentle(rng, 2, degree=2), rng.uniform(0.5, 2.0, 3)
        homogeneous = np.column_stack([points * weights[:, None], weights])
        piece = _RationalPiece(homogeneous.T.tolist(), 0, 0.0, 0.125)
        part = 3.0 * _split(_split(homogeneous, 0.9)[0], 0.2 / 0.9)[1]
        found = contact_pair(piece, _RationalPiece(part.T.tolist(), 0, 0.0, 0.125), band, tiny)
        assert found is not None
        (shared, whole), rest = found
        np.testing.assert_allclose([shared.u0, shared.u1], [0.2 / 8, 0.9 / 8], atol=1e-9 / 8)
        assert (whole.u0, whole.u1) == (0.0, 0.125)
        part[1] *= [1.0, 1.0, 1.001]  # the middle weight, its point kept
        part[1, :2] *= 1.001
        other = _RationalPiece(part.T.tolist(), 0, 0.0, 0.125)
        assert contact_pair(piece, other, band, tiny) is None


def test_collinear_segments_are_cut_to_their_common_stretch():
    """(0, 0)-(2, 1) and (1, 0.5)-(3, 1.5) share the middle half of each; collinear
    segments that only meet end to end share no stretch."""
    first = _piece([[0, 0], [2, 1]])
    second = _piece([[1, 0.5], [3, 1.5]])
    for a, b, want in ((first, second, [0.5, 1, 0, 0.5]), (second, first, [0, 0.5, 0.5, 1])):
        (part_a, part_b), rest = contact_pair(a, b, CONTACT, 1e-7)
        np.testing.assert_allclose([part_a.u0, part_a.u1, part_b.u0, part_b.u1], want,
                                   atol=1e-15)
        assert rest == []
    assert contact_pair(first, _piece([[2, 1], [3, 1.5]]), CONTACT, 1e-7) is None


