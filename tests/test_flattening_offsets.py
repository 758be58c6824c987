"""Tests of course.flattening and course.offsets.

Oracles: dense sampling (the distance of every dense sample of an arc from its chord;
the distance of the approximating B-spline from the exact offset P + d N at parameters
the construction never looked at); the circle, whose offset is the concentric circle of
radius r - d; the cusp condition d κ = 1 at a known radius of curvature.
"""

import numpy as np
import pytest

from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.flattening import chord_error, flatten, uniform_segments
from course.hermite import catmull_rom
from course.interrogation import bounding_box
from course.nurbs import circle
from course.offsets import offset, offset_points
from tests.geometry_curves import KINDS, every_kind

POINTS = np.random.default_rng(7).uniform(-2, 2, (7, 2))


def distance_to_segments(points, a, b):
    ab, ap = b - a, points - a
    t = np.clip(np.sum(ap * ab, axis=-1) / np.sum(ab * ab, axis=-1), 0, 1)
    return np.linalg.norm(ap - t[..., None] * ab, axis=-1)


def size(curve):
    lower, upper = bounding_box(curve)
    return float(np.linalg.norm(upper - lower))


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("relative", [1e-2, 1e-4])
def test_flattened_polyline_stays_within_tol_of_dense_samples(kind, relative):
    curve = every_kind(POINTS)[kind]
    tol = relative * size(curve)
    lam = flatten(curve, tol)
    assert lam[0] == curve.domain[0] and lam[-1] == curve.domain[1]
    assert np.all(np.diff(lam) > 0)
    assert set(np.asarray(curve.breaks)) <= set(lam)
    u = np.linspace(0, 1, 1001)
    dense = curve(lam[:-1, None] + np.diff(lam)[:, None] * u)  # (k, 1001, dim)
    ends = curve(lam)
    gap = distance_to_segments(dense, ends[:-1, None], ends[1:, None])
    # 1001 samples per chord miss at most (h/1000)² |P''| / 8 between them: 1e-6 of tol.
    assert gap.max() <= tol * (1 + 1e-6)


@pytest.mark.parametrize("curve", [BezierCurve([[0, 0], [0, 1], [0.05, 1], [1, 1]]),
                                   BSplineCurve(np.random.default_rng(0).uniform(0, 1, (20, 2)))],
                         ids=["sharp cubic", "wiggly B-spline"])
def test_flatten_needs_fewer_segments_than_uniform_steps(curve):
    tol = 1e-4 * size(curve)
    adaptive = len(flatten(curve, tol)) - 1
    uniform = uniform_segments(curve, tol)
    assert adaptive < uniform
    # The uniform steps are set by the worst bend; where the bend varies, far fewer.
    assert adaptive <= 0.75 * uniform


def test_a_straight_curve_is_one_segment_and_a_circle_many():
    assert flatten(BezierCurve([[0, 0], [1, 1], [2, 2]]), 1e-9).tolist() == [0.0, 1.0]
    ring = circle([0.0, 0.0], 1.0)
    lam = flatten(ring, 1e-3)
    # A chord of angle θ of the unit circle is 1 - cos(θ/2) from the arc: θ <= 2 acos(1-tol).
    assert len(lam) - 1 >= 2 * np.pi / (2 * np.arccos(1 - 1e-3))
    assert chord_error(ring, lam).max() <= 1e-3


def test_flatten_refuses_bad_input():
    curve = BezierCurve([[0, 0], [1, 1], [2, 0]])
    with pytest.raises(ValueError, match="tol must be a positive"):
        flatten(curve, 0.0)
    with pytest.raises(ValueError, match="tol must be a positive"):
        flatten(curve, float("nan"))
    with pytest.raises(TypeError, match="tol must be a number"):
        flatten(curve, "0.1")
    with pytest.raises(TypeError, match="curve must be a course curve"):
        flatten([[0, 0], [1, 1]], 0.1)
    with pytest.raises(ValueError, match="increasing"):
        chord_error(curve, [0.5, 0.2])


# ---------------------------------------------------------------------------- offsets


def test_offset_of_a_circle_is_the_concentric_circle():
    ring = circle([1.0, 2.0], 3.0)  # counter-clockwise: the left normal points inward
    for d, radius in ((0.5, 2.5), (-1.0, 4.0)):
        approx = offset(ring, d, 1e-7)
        lam = np.linspace(0, 1, 5003)
        r = np.linalg.norm(approx(lam) - [1.0, 2.0], axis=1)
        assert np.abs(r - radius).max() <= 1e-7 * 1.05


@pytest.mark.parametrize("kind", ["bezier", "bspline", "natural"])
def test_offset_is_within_tol_of_the_exact_offset(kind):
    curve = every_kind(POINTS[:4] * [1.0, 0.3])[kind]
    lam = np.linspace(*curve.domain, 4001)
    d1, d2 = curve(lam, 1), curve(lam, 2)
    kappa = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3
    distance = 0.5 / kappa.max()  # half the smallest radius of curvature: no cusp
    for d in (distance, -distance):
        approx = offset(curve, d, 1e-5)
        exact = offset_points(curve, d, lam)
        # The bump of the interpolation error peaks between nodes, where the construction
        # checked at quarter points; a denser look finds it within a few percent.
        assert np.linalg.norm(approx(lam) - exact, axis=1).max() <= 1e-5 * 1.1
        # And the exact offset is at distance |d| from the curve along the normal.
        np.testing.assert_allclose(np.linalg.norm(exact - curve(lam), axis=1), abs(d))


def test_offset_refuses_a_distance_beyond_the_radius_of_curvature():
    ring = circle([0.0, 0.0], 2.0)
    with pytest.raises(ValueError, match="radius of curvature"):
        offset(ring, 2.0, 1e-4)  # inward by the radius: the offset collapses to the centre
    arch = BezierCurve([[0, 0], [1, 2], [3, 2], [4, 0]])  # turns right: κ < 0
    lam = np.linspace(0, 1, 2001)
    d1, d2 = arch(lam, 1), arch(lam, 2)
    kappa = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3
    radius = 1 / np.abs(kappa).max()
    offset(arch, -0.9 * radius, 1e-4)  # to the right, inside the bend: still smooth
    with pytest.raises(ValueError, match="cusps"):
        offset(arch, -1.1 * radius, 1e-4)
    offset(arch, 5 * radius, 1e-4)  # outside the bend there is no limit


def test_offset_refuses_bad_input():
    with pytest.raises(ValueError, match="plane curve"):
        offset(BezierCurve([[0, 0, 0], [1, 1, 1]]), 0.1, 1e-3)
    with pytest.raises(ValueError, match="corner"):
        offset(BSplineCurve([[0, 0], [1, 0], [1, 1]], order=2), 0.1, 1e-3)
    with pytest.raises(ValueError, match="tol must be positive"):
        offset(catmull_rom([[0, 0], [1, 1], [2, 0]]), 0.1, -1.0)
    with pytest.raises(TypeError, match="distance must be a number"):
        offset(catmull_rom([[0, 0], [1, 1], [2, 0]]), None, 1e-3)
    with pytest.raises(ValueError, match="tangent vanishes"):
        offset(BezierCurve([[0, 0], [0, 0], [1, 1]]), 0.1, 1e-3)
