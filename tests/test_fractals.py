"""Tests for course.fractals (section 7.6): oracles, properties and bad input.

The escape-time counts are compared with a naive pure-Python loop here, and with the plain C
loop of benchmarks/mandelbrot_ref.c and a 50-digit oracle in tests/test_fractals_oracle.py.
Dimensions are checked against log N / log(1/s).
"""

import math
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

import course.fractals as F
from course.fractals import escape_time

KOCH_D = math.log(4) / math.log(3)
SIERPINSKI_D = math.log(3) / math.log(2)
FEW = settings(deadline=None, max_examples=20)


# ---------------------------------------------------------------- naive loops
def naive_count(zx, zy, cx, cy, max_iter):
    """The escape-time loop in plain Python floats (IEEE doubles, the C loop's order)."""
    x, y, n = zx, zy, 0
    while n < max_iter:
        x2, y2 = x * x, y * y
        if x2 + y2 > 4.0:
            return n, math.hypot(x, y)
        y = 2.0 * x * y + cy
        x = x2 - y2 + cx
        n += 1
    return n, None


# ---------------------------------------------------------------- Mandelbrot and Julia
def test_escape_time_equals_a_naive_python_loop():
    xs, ys = F.pixel_coordinates((-2.1, 0.7), (-1.2, 1.2), 13, 9)
    m = F.mandelbrot((-2.1, 0.7), (-1.2, 1.2), 13, 9, 60)
    j = F.julia(-0.4 + 0.6j, (-2.1, 0.7), (-1.2, 1.2), 13, 9, 60)
    for i, y in enumerate(ys):
        for k, x in enumerate(xs):
            assert m[i, k] == naive_count(0.0, 0.0, x, y, 60)[0]
            assert j[i, k] == naive_count(x, y, -0.4, 0.6, 60)[0]


def test_smooth_count_follows_its_formula():
    xlim, ylim = (-2.0, 0.6), (-1.3, 1.3)
    xs, ys = F.pixel_coordinates(xlim, ylim, 31, 23)
    counts = F.mandelbrot(xlim, ylim, 31, 23, 80)
    smooth = F.mandelbrot(xlim, ylim, 31, 23, 80, smooth=True, escape_radius=2)
    assert smooth.dtype == np.float64
    inside = counts == 80
    np.testing.assert_array_equal(smooth[inside], 80.0)
    assert np.all(smooth[~inside] > counts[~inside] - 1)
    assert np.all(smooth[~inside] <= counts[~inside] + 1)
    for i, k in [(3, 4), (11, 9), (20, 30), (0, 0)]:
        n, modulus = naive_count(0.0, 0.0, xs[k], ys[i], 80)
        if modulus is not None:
            assert smooth[i, k] == pytest.approx(n + 1 - math.log2(math.log2(modulus)), abs=1e-12)
    js = F.julia(-0.8 + 0.156j, (-1.5, 1.5), (-1, 1), 20, 20, 50, smooth=True, escape_radius=2)
    jc = F.julia(-0.8 + 0.156j, (-1.5, 1.5), (-1, 1), 20, 20, 50)
    out = jc < 50
    assert np.all(np.abs(js[out] - jc[out]) <= 1.5)


def boundary_point(c_in, c_out, max_iter):
    """Bisect the segment from a bounded c to an escaping c down to 1e-12."""
    for _ in range(45):
        mid = (c_in + c_out) / 2
        count = F.mandelbrot((mid.real, mid.real + 1e-15), (mid.imag, mid.imag + 1e-15),
                             1, 1, max_iter)[0, 0]
        if count == max_iter:
            c_in = mid
        else:
            c_out = mid
    return c_in


@pytest.mark.parametrize("c_out", [0.5 + 0.6j, -0.2 + 1.2j, -1.5 + 0.4j])
def test_zooming_by_a_million_still_shows_both_kinds_of_point(c_out):
    """Infinite detail (7.6): a window 1e6 times smaller than the set, on its boundary."""
    max_iter = 1000
    b = boundary_point(-0.1 + 0.0j, c_out, max_iter)
    half = 1.3e-6  # the full view is 2.6 wide; this window is 1e6 times narrower
    counts = F.mandelbrot((b.real - half, b.real + half), (b.imag - half, b.imag + half),
                          48, 48, max_iter)
    assert np.any(counts == max_iter) and np.any(counts < max_iter)


def test_julia_of_zero_is_the_unit_disc():
    xs, ys = F.pixel_coordinates((-1.5, 1.5), (-1.5, 1.5), 151, 151)
    counts = F.julia(0, (-1.5, 1.5), (-1.5, 1.5), 151, 151, 200)
    radius = np.hypot(xs[None, :], ys[:, None])
    assert np.all(counts[radius < 0.99] == 200)
    assert np.all(counts[radius > 1.01] < 200)


@pytest.mark.parametrize("capacity", [64, 1000, None])
@pytest.mark.parametrize("c", [0.0, -0.8 + 0.156j])
def test_julia_counts_with_batches_where_only_spent_orbits_retire(c, capacity):
    """Many orbits that never escape run out of steps in batches where nothing escapes (the
    unit disc of c = 0): each slot must be retired once, whatever the live set's size."""
    xs, ys = F.pixel_coordinates((-1.5, 1.5), (-1.2, 1.2), 97, 83)
    z = xs[None, :] + 1j * ys[:, None]
    max_iter = 120
    plain = np.full(z.shape, max_iter)
    with np.errstate(over="ignore", invalid="ignore"):
        for n in range(max_iter):
            out = (plain == max_iter) & ~(np.abs(z) <= 2.0)
            plain[out] = n
            z = z * z + c
    counts = F.julia(c, (-1.5, 1.5), (-1.2, 1.2), 97, 83, max_iter,
                     escape_radius=2.0) if capacity is None else \
        _orbits.escape_counts(xs, ys, max_iter, False, 2.0, julia_c=complex(c),
                              capacity=capacity).reshape(z.shape)
    assert np.mean(counts == plain) >= 0.999
    assert np.count_nonzero(counts == max_iter) == np.count_nonzero(plain == max_iter)


def test_pixel_coordinates_and_orientation():
    xs, ys = F.pixel_coordinates((-2, 1), (-1, 1), 4, 3)
    np.testing.assert_array_equal(xs, np.linspace(-2, 1, 4))
    np.testing.assert_array_equal(ys, np.linspace(-1, 1, 3))
    counts = F.mandelbrot((-0.1, 3.0), (-0.1, 3.0), 2, 2, 10)
    assert counts[0, 0] == 10 and counts[0, 1] == 1 and counts[1, 0] == 1  # row = y


# ---------------------------------------------------------------- self-similar
@pytest.mark.parametrize("depth", [0, 1, 2, 5])
def test_koch_curve_counts_ends_and_lengths(depth):
    k = F.koch_curve(depth)
    assert k.shape == (4**depth + 1, 2)
    assert k[0].tolist() == [0.0, 0.0] and k[-1].tolist() == [1.0, 0.0]
    lengths = np.hypot(*np.diff(k, axis=0).T)
    np.testing.assert_allclose(lengths, 3.0**-depth, rtol=1e-12)
    k2 = F.koch_curve(depth, start=(1, 2), end=(-3, 5))
    assert k2[0].tolist() == [1.0, 2.0] and k2[-1].tolist() == [-3.0, 5.0]
    np.testing.assert_allclose(np.hypot(*np.diff(k2, axis=0).T), 5 * 3.0**-depth, rtol=1e-12)


def test_koch_curve_is_made_of_four_scaled_copies():
    whole = F.koch_curve(4)
    part = F.koch_curve(3)
    q = 4**3
    corners = [(0, 0), (1 / 3, 0), (0.5, math.sqrt(3) / 6), (2 / 3, 0), (1, 0)]
    for j in range(4):
        copy = F.koch_curve(3, start=corners[j], end=corners[j + 1])
        np.testing.assert_allclose(whole[j * q:(j + 1) * q + 1], copy, atol=1e-12)
    np.testing.assert_allclose(whole[:q + 1], part / 3, atol=1e-12)


def test_koch_snowflake_is_closed_with_outward_bumps():
    for depth in (0, 1, 3):
        flake = F.koch_snowflake(depth)
        assert flake.shape == (3 * 4**depth + 1, 2)
        assert np.array_equal(flake[0], flake[-1])
    x, y = F.koch_snowflake(4).T
    area = 0.5 * abs(np.dot(x[:-1], y[1:]) - np.dot(x[1:], y[:-1]))
    triangle = math.sqrt(3) / 4
    # area after n steps: triangle * (1 + 3/5 (1 - (4/9)**n)) (geometric series of bumps)
    assert area == pytest.approx(triangle * (1 + 0.6 * (1 - (4 / 9) ** 4)), rel=1e-12)


def test_koch_dimension_by_box_counting():
    result = F.box_counting_dimension(F.koch_curve(7))
    assert abs(result.dimension - KOCH_D) < 0.05
    assert F.similarity_dimension(4, 1 / 3) == pytest.approx(KOCH_D)


@pytest.mark.parametrize("depth", [0, 1, 4, 7])
def test_sierpinski_counts_and_area(depth):
    t = F.sierpinski_triangle(depth)
    assert t.shape == (3**depth, 3, 2)
    a, b, c = t[:, 0], t[:, 1], t[:, 2]
    areas = 0.5 * np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    base = math.sqrt(3) / 4
    np.testing.assert_allclose(areas, base / 4**depth, rtol=1e-9)
    assert areas.sum() / base == pytest.approx(0.75**depth, rel=1e-9)


def test_sierpinski_dimension_by_box_counting():
    corners = F.sierpinski_triangle(8).reshape(-1, 2)
    assert abs(F.box_counting_dimension(corners).dimension - SIERPINSKI_D) < 0.05
    game = F.chaos_game(100_000, seed=3)
    assert abs(F.box_counting_dimension(game).dimension - SIERPINSKI_D) < 0.05


def test_chaos_game_lands_on_the_sierpinski_triangle():
    p = F.chaos_game(20_000, seed=1)
    # every point of the attractor lies in a triangle of any depth: check depth 6
    tris = F.sierpinski_triangle(6)
    a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
    v0, v1 = b - a, c - a
    det = v0[:, 0] * v1[:, 1] - v0[:, 1] * v1[:, 0]
    rel = p[:, None, :] - a[None]
    u = (rel[..., 0] * v1[:, 1] - rel[..., 1] * v1[:, 0]) / det
    v = (v0[:, 0] * rel[..., 1] - v0[:, 1] * rel[..., 0]) / det
    inside = (u >= -1e-9) & (v >= -1e-9) & (u + v <= 1 + 1e-9)
    assert inside.any(axis=1).all()
    np.testing.assert_array_equal(p, F.chaos_game(20_000, seed=1))
    assert not np.array_equal(p, F.chaos_game(20_000, seed=2))


@pytest.mark.parametrize("depth", [0, 1, 3, 10])
def test_cantor_set_counts_and_length(depth):
    intervals = F.cantor_set(depth)
    assert intervals.shape == (2**depth, 2)
    lengths = intervals[:, 1] - intervals[:, 0]
    np.testing.assert_allclose(lengths, 3.0**-depth, rtol=1e-9)
    assert lengths.sum() == pytest.approx((2 / 3) ** depth, rel=1e-9)
    assert np.all(intervals[1:, 0] > intervals[:-1, 1])  # sorted and disjoint
    digits = np.rint(intervals[:, 0] * 3**depth).astype(np.int64)
    for _ in range(depth):
        assert np.all(digits % 3 != 1)  # left ends use the ternary digits 0 and 2 only
        digits //= 3


def test_cantor_dimension_by_box_counting():
    left = F.cantor_set(12)[:, 0]
    assert abs(F.box_counting_dimension(left).dimension - math.log(2) / math.log(3)) < 0.05


# ---------------------------------------------------------------- measuring
def test_similarity_dimension_examples():
    assert F.similarity_dimension(2, 0.5) == pytest.approx(1.0)
    assert F.similarity_dimension(4, 0.5) == pytest.approx(2.0)
    assert F.similarity_dimension(3, 0.5) == pytest.approx(SIERPINSKI_D)
    assert F.similarity_dimension(1, 0.3) == 0.0


@FEW
@given(angle=st.floats(0, 2 * math.pi), n=st.integers(2_000, 30_000))
def test_box_counting_a_straight_line_is_one(angle, n):
    t = np.linspace(0, 1, n)
    line = np.column_stack((t * math.cos(angle), t * math.sin(angle)))
    assert abs(F.box_counting_dimension(line).dimension - 1.0) < 0.05


def test_box_counting_a_filled_square_is_two():
    square = np.random.default_rng(0).random((100_000, 2))
    assert abs(F.box_counting_dimension(square).dimension - 2.0) < 0.05
    assert abs(F.box_counting_dimension(np.ones((256, 256), bool)).dimension - 2.0) < 0.05
    assert abs(F.box_counting_dimension(np.eye(256, dtype=bool)).dimension - 1.0) < 0.05


def test_box_counting_returns_the_fit():
    result = F.box_counting_dimension(F.koch_curve(6), scales=[1 / 4, 1 / 8, 1 / 16, 1 / 32])
    assert isinstance(result, F.BoxCounting)
    np.testing.assert_allclose(result.log_inverse_scale, np.log(1 / result.scales))
    np.testing.assert_allclose(result.log_count, np.log(result.counts))
    slope, intercept = np.polyfit(result.log_inverse_scale, result.log_count, 1)
    assert result.slope == pytest.approx(slope) and result.intercept == pytest.approx(intercept)
    assert result.dimension == result.slope
    assert result.scales.tolist() == [1 / 4, 1 / 8, 1 / 16, 1 / 32]
    assert np.all(np.diff(result.counts) > 0)


# ---------------------------------------------------------------- statistically self-similar
def test_midpoint_displacement_shape_and_seeds():
    h = F.midpoint_displacement(10, 0.6, seed=5)
    assert h.shape == (2**10 + 1,) and h[0] == 0 and h[-1] == 0
    np.testing.assert_array_equal(h, F.midpoint_displacement(10, 0.6, seed=5))
    assert not np.allclose(h, F.midpoint_displacement(10, 0.6, seed=6))
    np.testing.assert_array_equal(F.midpoint_displacement(0, 0.5, seed=1), [0.0, 0.0])


def test_midpoint_displacement_keeps_coarse_points_and_roughness_scales_detail():
    coarse = F.midpoint_displacement(3, 0.7, seed=np.random.default_rng(9))
    fine = F.midpoint_displacement(6, 0.7, seed=np.random.default_rng(9))
    np.testing.assert_array_equal(fine[::8], coarse)  # later levels only add midpoints
    # spread of the finest displacements is r**depth: compare r = 0.9 with r = 0.5
    rough = [np.std(np.diff(F.midpoint_displacement(12, 0.9, seed=s))) for s in range(5)]
    smooth = [np.std(np.diff(F.midpoint_displacement(12, 0.5, seed=s))) for s in range(5)]
    assert np.mean(rough) > 20 * np.mean(smooth)


def branch_lengths(tree):
    return np.hypot(*(tree[:, 1] - tree[:, 0]).T)


def test_fractal_tree_without_jitter_is_exactly_self_similar():
    depth, ratio, angle = 6, 0.7, 30.0
    tree = F.fractal_tree(depth, angle, ratio)
    assert tree.shape == (2 ** (depth + 1) - 1, 2, 2)
    lengths = branch_lengths(tree)
    for level in range(depth + 1):
        np.testing.assert_allclose(lengths[2**level - 1:2 ** (level + 1) - 1], ratio**level,
                                   rtol=1e-12)
    parents = np.arange((tree.shape[0] - 1) // 2)
    for child in (2 * parents + 1, 2 * parents + 2):
        np.testing.assert_allclose(tree[child, 0], tree[parents, 1], atol=1e-12)
        d_p = tree[parents, 1] - tree[parents, 0]
        d_c = tree[child, 1] - tree[child, 0]
        cos = np.sum(d_p * d_c, axis=1) / (np.hypot(*d_p.T) * np.hypot(*d_c.T))
        np.testing.assert_allclose(cos, math.cos(math.radians(angle)), atol=1e-12)
    # the left subtree is the whole tree scaled by ratio (self-similarity)
    left = F.fractal_tree(depth - 1, angle, ratio)
    ids = [2**level - 1 + j for level in range(1, depth + 1) for j in range(2 ** (level - 1))]
    sub = tree[ids]
    np.testing.assert_allclose(branch_lengths(sub), ratio * branch_lengths(left), rtol=1e-12)


def test_fractal_tree_with_jitter_varies_with_the_seed():
    a = F.fractal_tree(5, jitter=0.2, seed=1)
    np.testing.assert_array_equal(a, F.fractal_tree(5, jitter=0.2, seed=1))
    assert not np.allclose(a, F.fractal_tree(5, jitter=0.2, seed=2))
    lengths = branch_lengths(a)
    assert np.std(lengths[31:63]) > 0  # the same level no longer has one length
    parents = np.arange(31)
    np.testing.assert_allclose(a[2 * parents + 1, 0], a[parents, 1], atol=1e-12)


# ---------------------------------------------------------------- self-affine
def test_ifs_samples_the_invariant_measure():
    halves = [[[0.5, 0, 0], [0, 0.5, 0]], [[0.5, 0, 0.5], [0, 0.5, 0]]]
    p = F.ifs(halves, [0.3, 0.7], 200_000, seed=0)
    assert p.shape == (200_000, 2) and np.all(p[:, 1] == 0)
    assert np.all((p[:, 0] >= 0) & (p[:, 0] <= 1))
    assert np.mean(p[:, 0] < 0.5) == pytest.approx(0.3, abs=0.01)  # mass of w_1(F) is p_1
    assert np.mean(p[:, 0] < 0.25) == pytest.approx(0.09, abs=0.01)


def naive_fern(n, seed):
    rng = np.random.default_rng(seed)
    maps, probs = F.BARNSLEY_FERN
    x = y = 0.0
    out = np.empty((n, 2))
    for i, k in enumerate(rng.choice(4, size=n + 50, p=probs)):
        (a, b, e), (c, d, f) = maps[k]
        x, y = a * x + b * y + e, c * x + d * y + f
        if i >= 50:
            out[i - 50] = x, y
    return out


def test_barnsley_fern_matches_a_naive_single_chain():
    ours = F.barnsley_fern(200_000, seed=4)
    naive = naive_fern(100_000, seed=5)
    np.testing.assert_allclose(ours.mean(axis=0), naive.mean(axis=0), atol=0.05)
    np.testing.assert_allclose(ours.std(axis=0), naive.std(axis=0), atol=0.05)
    assert ours[:, 1].min() >= 0 and ours[:, 1].max() <= 10.0


def test_barnsley_fern_is_mapped_into_itself():
    fern = F.barnsley_fern(200_000, seed=0)
    tree = cKDTree(fern)
    maps = F.BARNSLEY_FERN.maps
    for matrix in maps[1:]:  # the stem map squashes onto a segment: its image is sparse
        image = fern[:2000] @ matrix[:, :2].T + matrix[:, 2]
        distance, _ = tree.query(image)
        assert np.quantile(distance, 0.99) < 0.05


def test_barnsley_fern_seeds():
    a = F.barnsley_fern(5000, seed=1)
    np.testing.assert_array_equal(a, F.barnsley_fern(5000, seed=1))
    assert not np.allclose(a, F.barnsley_fern(5000, seed=2))
    assert F.barnsley_fern(1, seed=0).shape == (1, 2)
    assert not F.BARNSLEY_FERN.maps.flags.writeable


# ---------------------------------------------------------------- statistically self-affine
def naive_diamond_square(depth, roughness, seed):
    """The same algorithm with loops over points, drawing the same random arrays."""
    rng = np.random.default_rng(seed)
    n = 2**depth + 1
    g = np.zeros((n, n))
    g[::n - 1, ::n - 1] = rng.standard_normal((2, 2))
    step, spread = n - 1, 1.0
    while step > 1:
        half = step // 2
        spread *= roughness
        m = (n - 1) // step
        noise = rng.normal(0, spread, (m, m))
        for i in range(m):
            for j in range(m):
                r, c = i * step, j * step
                g[r + half, c + half] = (g[r, c] + g[r, c + step] + g[r + step, c]
                                         + g[r + step, c + step]) / 4 + noise[i, j]
        for rows, cols in ((range(half, n, step), range(0, n, step)),
                           (range(0, n, step), range(half, n, step))):
            noise = rng.normal(0, spread, (len(rows), len(cols)))
            for a, r in enumerate(rows):
                for b, c in enumerate(cols):
                    near = [g[r + dr, c + dc] for dr, dc in ((-half, 0), (half, 0), (0, -half),
                                                             (0, half))
                            if 0 <= r + dr < n and 0 <= c + dc < n]
                    g[r, c] = sum(near) / len(near) + noise[a, b]
        step = half
    return g


@pytest.mark.parametrize("depth, roughness", [(0, 0.5), (1, 0.5), (4, 0.7), (5, 1.0)])
def test_diamond_square_equals_a_naive_loop(depth, roughness):
    np.testing.assert_allclose(F.diamond_square(depth, roughness, seed=11),
                               naive_diamond_square(depth, roughness, seed=11), atol=1e-12)


def test_diamond_square_shape_and_seeds():
    g = F.diamond_square(6, 0.6, seed=2)
    assert g.shape == (65, 65)
    np.testing.assert_array_equal(g, F.diamond_square(6, 0.6, seed=2))
    assert not np.allclose(g, F.diamond_square(6, 0.6, seed=3))


def hurst_estimate(path):
    lags = np.array([1, 2, 4, 8, 16, 32])
    variances = [np.var(path[lag:] - path[:-lag]) for lag in lags]
    return np.polyfit(np.log(lags), np.log(variances), 1)[0] / 2


@pytest.mark.parametrize("hurst", [0.2, 0.5, 0.75, 0.9])
def test_fbm_has_the_hurst_exponent_asked_for(hurst):
    path = F.fractional_brownian_motion(2**14, hurst, seed=7)
    assert path.shape == (2**14 + 1,) and path[0] == 0
    assert abs(hurst_estimate(path) - hurst) < 0.1


@pytest.mark.parametrize("hurst", [0.3, 0.9])
def test_fbm_increments_have_the_fgn_covariance(hurst):
    """Over many paths the increments' covariance is gamma(k) of the Davies-Harte Notes."""
    n = 64
    rng = np.random.default_rng(0)
    noise = np.array([np.diff(F.fractional_brownian_motion(n, hurst, seed=rng)) * n**hurst
                      for _ in range(3000)])
    for k in range(4):
        empirical = np.mean(noise[:, :n - k] * noise[:, k:])
        theory = 0.5 * ((k + 1) ** (2 * hurst) - 2 * k ** (2 * hurst) + abs(k - 1) ** (2 * hurst))
        assert empirical == pytest.approx(theory, abs=0.04)


def test_fbm_seeds():
    a = F.fractional_brownian_motion(500, 0.3, seed=1)
    np.testing.assert_array_equal(a, F.fractional_brownian_motion(500, 0.3, seed=1))
    assert not np.allclose(a, F.fractional_brownian_motion(500, 0.3, seed=2))
    assert F.fractional_brownian_motion(1, 0.5, seed=0).shape == (2,)


# ---------------------------------------------------------------- self-inverse
@FEW
@given(st.lists(st.tuples(st.floats(-5, 5), st.floats(-5, 5)), min_size=1, max_size=20),
       st.floats(-2, 2), st.floats(-2, 2), st.floats(0.1, 3))
def test_inversion_is_an_involution(points, cx, cy, radius):
    p = np.array(points)
    d = np.hypot(p[:, 0] - cx, p[:, 1] - cy)
    p = p[d > 0.05]
    if not p.size:
        return
    image = F.invert_in_circle(p, (cx, cy), radius)
    np.testing.assert_allclose(np.hypot(image[:, 0] - cx, image[:, 1] - cy)
                               * np.hypot(p[:, 0] - cx, p[:, 1] - cy), radius**2, rtol=1e-9)
    np.testing.assert_allclose(F.invert_in_circle(image, (cx, cy), radius), p, atol=1e-9)


def test_inversion_fixes_its_circle_and_maps_circles_to_circles():
    t = np.linspace(0, 2 * np.pi, 50)
    on = np.column_stack((1 + 2 * np.cos(t), -1 + 2 * np.sin(t)))
    np.testing.assert_allclose(F.invert_in_circle(on, (1, -1), 2), on, atol=1e-12)
    assert F.invert_in_circle([3.0, 0.0]).shape == (2,)
    circle = np.array([0.7, 0.4, 0.3])
    points = circle[:2] + circle[2] * np.column_stack((np.cos(t), np.sin(t)))
    image = F.invert_in_circle(points, (0.1, -0.2), 1.3)
    x, y, r = F.invert_circles(circle, (0.1, -0.2), 1.3)
    np.testing.assert_allclose(np.hypot(image[:, 0] - x, image[:, 1] - y), r, rtol=1e-10)


def contains(circles, candidates, tol=1e-9):
    scale = np.array([1.0, 1.0, 1.0])
    distance, _ = cKDTree(circles * scale).query(candidates * scale)
    return distance <= tol * np.maximum(1.0, np.abs(candidates).max(axis=1))


def test_apollonian_gasket_maps_onto_itself_under_its_inversions():
    depth = 5
    small, large = F.apollonian_gasket(depth - 1), F.apollonian_gasket(depth)
    for x, y, radius in F.apollonian_generators():
        image_small = F.invert_circles(small, (x, y), radius)
        assert contains(large, image_small).all()           # D(G_{d-1}) inside G_d
        image_large = F.invert_circles(large, (x, y), radius)
        assert contains(image_large, small).all()           # G_{d-1} inside D(G_d): onto


def test_apollonian_gasket_circles_are_tangent_or_apart():
    gasket = F.apollonian_gasket(5)
    assert gasket.shape == (2 * 3**5 + 2, 3)
    assert gasket[0].tolist() == [0.0, 0.0, 1.0]
    inner = gasket[1:]
    assert np.all(np.hypot(inner[:, 0], inner[:, 1]) + inner[:, 2] <= 1 + 1e-12)
    gaps = np.hypot(*(inner[:, None, :2] - inner[None, :, :2]).transpose(2, 0, 1))
    gaps -= inner[:, None, 2] + inner[None, :, 2]
    np.fill_diagonal(gaps, 1.0)
    assert gaps.min() > -1e-12  # no two circles overlap
    assert len({tuple(np.round(c, 9)) for c in gasket}) == gasket.shape[0]  # all distinct
    # generation k adds 4 * 3**(k-1) circles
    assert [F.apollonian_gasket(d).shape[0] for d in range(4)] == [4, 8, 20, 56]


def test_apollonian_generators_meet_three_base_circles_at_right_angles():
    base = F.apollonian_gasket(0)
    for i, (x, y, radius) in enumerate(F.apollonian_generators()):
        for j in range(4):
            if j != i:
                d2 = (base[j, 0] - x) ** 2 + (base[j, 1] - y) ** 2
                assert d2 == pytest.approx(base[j, 2] ** 2 + radius**2, rel=1e-12)


# ---------------------------------------------------------------- memory budget
@pytest.mark.parametrize("call, words", [
    (lambda: F.koch_curve(20), "1,099,511,627,777 points"),
    (lambda: F.koch_curve(10**9), "4**1000000000 + 1 points"),
    (lambda: F.koch_snowflake(20), "points"),
    (lambda: F.sierpinski_triangle(30), "triangles"),
    (lambda: F.cantor_set(40), "intervals"),
    (lambda: F.midpoint_displacement(40, 0.5), "heights"),
    (lambda: F.fractal_tree(40), "segments"),
    (lambda: F.diamond_square(20, 0.5), "heights"),
    (lambda: F.fractional_brownian_motion(10**10, 0.5), "values"),
    (lambda: F.ifs(*F.BARNSLEY_FERN, n_points=10**10), "points"),
    (lambda: F.barnsley_fern(10**10), "points"),
    (lambda: F.chaos_game(10**10), "points"),
    (lambda: F.mandelbrot(width=10**5, height=10**5), "pixels"),
    (lambda: F.julia(0, width=10**5, height=10**5), "pixels"),
    (lambda: F.apollonian_gasket(40), "circles"),
])
def test_every_generator_refuses_a_request_above_the_budget(call, words):
    with pytest.raises(ValueError, match="memory budget") as info:
        call()
    assert words in str(info.value)


def test_budget_can_be_set_per_call_and_for_the_module(monkeypatch):
    F.koch_curve(6)
    with pytest.raises(ValueError, match="4,097 points"):
        F.koch_curve(6, max_bytes=1000)
    monkeypatch.setattr(F, "MEMORY_BUDGET", 1000)
    with pytest.raises(ValueError, match="memory budget of 1000 bytes"):
        F.koch_curve(6)
    assert F.koch_curve(6, max_bytes=10**7).shape == (4097, 2)


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize("function", [F.koch_curve, F.koch_snowflake, F.sierpinski_triangle,
                                      F.cantor_set, F.midpoint_displacement, F.fractal_tree,
                                      F.diamond_square, F.apollonian_gasket])
def test_depth_is_checked(function):
    with pytest.raises(ValueError, match="depth must be at least 0"):
        function(-1)
    for bad in (2.5, "3", None, True):
        with pytest.raises(TypeError, match="depth"):
            function(bad)


@pytest.mark.parametrize("function", [F.midpoint_displacement, F.diamond_square])
def test_roughness_is_checked(function):
    for bad in (0.0, -0.2, 1.5):
        with pytest.raises(ValueError, match="roughness"):
            function(3, bad)
    with pytest.raises(ValueError, match="roughness must be finite"):
        function(3, float("nan"))
    with pytest.raises(TypeError, match="roughness"):
        function(3, "rough")
    assert function(2, 1.0, seed=0).size > 0  # roughness 1 is allowed


@pytest.mark.parametrize("seed, error", [(-1, ValueError), ("a", TypeError), (1.5, TypeError),
                                         (True, TypeError)])
def test_seed_is_checked(seed, error):
    with pytest.raises(error, match="seed"):
        F.midpoint_displacement(3, 0.5, seed=seed)
    with pytest.raises(error, match="seed"):
        F.barnsley_fern(10, seed=seed)


def test_ifs_rejects_bad_maps_and_probabilities():
    maps, probs = F.BARNSLEY_FERN
    stretched = np.array(maps)
    stretched[1, 0, 0] = 1.2
    with pytest.raises(ValueError, match=r"maps\[1\] is not a contraction"):
        F.ifs(stretched, probs, 10)
    rotation = [[[0.0, -1.0, 0.0], [1.0, 0.0, 0.0]]]  # an isometry: norm exactly 1
    with pytest.raises(ValueError, match="not a contraction"):
        F.ifs(rotation, [1.0], 10)
    with pytest.raises(ValueError, match="sum to 1"):
        F.ifs(maps, [0.1, 0.8, 0.05, 0.07], 10)
    with pytest.raises(ValueError, match="non-negative"):
        F.ifs(maps, [-0.1, 0.95, 0.08, 0.07], 10)
    with pytest.raises(ValueError, match="one number per map"):
        F.ifs(maps, [0.5, 0.5], 10)
    with pytest.raises(ValueError, match=r"shape \(m, 2, 3\)"):
        F.ifs(np.zeros((2, 2, 2)), None, 10)
    nan_maps = np.array(maps)
    nan_maps[0, 0, 0] = np.nan
    with pytest.raises(ValueError, match="maps must be finite"):
        F.ifs(nan_maps, probs, 10)
    with pytest.raises(ValueError, match="probabilities must be finite"):
        F.ifs(maps, [np.nan, 0.85, 0.07, 0.07], 10)
    with pytest.raises(ValueError, match="n_points must be at least 1"):
        F.ifs(maps, probs, 0)
    with pytest.raises(TypeError, match="maps must be numeric"):
        F.ifs("fern", probs, 10)


def test_window_arguments_are_checked():
    with pytest.raises(ValueError, match="xlim must satisfy low < high"):
        F.mandelbrot((1, -1))
    with pytest.raises(ValueError, match="ylim must be finite"):
        F.mandelbrot(ylim=(0, np.nan))
    with pytest.raises(ValueError, match="xlim must be a pair"):
        F.mandelbrot(xlim=(0, 1, 2))
    with pytest.raises(ValueError, match="width must be at least 1"):
        F.mandelbrot(width=0)
    with pytest.raises(TypeError, match="height must be an integer"):
        F.mandelbrot(height=2.5)
    with pytest.raises(ValueError, match="max_iter must be at least 1"):
        F.mandelbrot(max_iter=0)
    with pytest.raises(TypeError, match="smooth must be True or False"):
        F.mandelbrot(width=2, height=2, smooth="yes")
    with pytest.raises(TypeError, match="c must be a complex number"):
        F.julia("0.3")
    with pytest.raises(ValueError, match="c must be finite"):
        F.julia(complex(np.nan, 0))
    with pytest.raises(TypeError, match="xlim must be numeric"):
        F.julia(0, xlim="ab")


def test_other_arguments_are_checked():
    with pytest.raises(ValueError, match="start and end must differ"):
        F.koch_curve(2, start=(1, 1), end=(1, 1))
    with pytest.raises(ValueError, match="start must be one point"):
        F.koch_curve(2, start=(1, 1, 1))
    with pytest.raises(ValueError, match="angle"):
        F.fractal_tree(3, angle=0)
    with pytest.raises(ValueError, match="ratio"):
        F.fractal_tree(3, ratio=1.0)
    with pytest.raises(ValueError, match="jitter"):
        F.fractal_tree(3, jitter=-0.1)
    with pytest.raises(ValueError, match="hurst"):
        F.fractional_brownian_motion(10, 1.0)
    with pytest.raises(ValueError, match="hurst must be finite"):
        F.fractional_brownian_motion(10, float("nan"))
    with pytest.raises(ValueError, match="n must be at least 1"):
        F.fractional_brownian_motion(0, 0.5)
    with pytest.raises(ValueError, match="ratio"):
        F.chaos_game(10, ratio=1.0)
    with pytest.raises(ValueError, match="vertices needs at least 2 points"):
        F.chaos_game(10, vertices=[[0, 0]])
    with pytest.raises(ValueError, match="centre of inversion"):
        F.invert_in_circle([[1.0, 1.0], [0.0, 0.0]])
    with pytest.raises(ValueError, match="radius must be > 0"):
        F.invert_in_circle([1.0, 1.0], radius=0)
    with pytest.raises(ValueError, match="points must have shape"):
        F.invert_in_circle([[1.0, 2.0, 3.0]])
    with pytest.raises(ValueError, match="points must be finite"):
        F.invert_in_circle([[np.nan, 1.0]])
    with pytest.raises(ValueError, match="straight line"):
        F.invert_circles([1.0, 0.0, 1.0])
    with pytest.raises(ValueError, match="positive radii"):
        F.invert_circles([1.0, 0.0, -1.0])
    with pytest.raises(ValueError, match="n_copies"):
        F.similarity_dimension(0.5, 0.5)
    with pytest.raises(ValueError, match="scale"):
        F.similarity_dimension(2, 1.0)
    with pytest.raises(TypeError, match="scale"):
        F.similarity_dimension(2, "half")


def test_box_counting_rejects_bad_input():
    with pytest.raises(ValueError, match="points_or_mask must be points as rows"):
        F.box_counting_dimension(np.zeros((10, 4)))
    with pytest.raises(ValueError, match="points_or_mask must be finite"):
        F.box_counting_dimension([[0.0, 0.0], [np.nan, 1.0]])
    with pytest.raises(ValueError, match="single repeated point"):
        F.box_counting_dimension(np.ones((5, 2)))
    with pytest.raises(ValueError, match="at least 2 points"):
        F.box_counting_dimension([[0.0, 1.0]])
    with pytest.raises(ValueError, match="empty image"):
        F.box_counting_dimension(np.zeros((8, 8), bool))
    with pytest.raises(ValueError, match="2-D image"):
        F.box_counting_dimension(np.ones((2, 2, 2), bool))
    with pytest.raises(ValueError, match=r"scales must lie in \(0, 1\]"):
        F.box_counting_dimension(F.koch_curve(3), scales=[0.5, 2.0])
    with pytest.raises(ValueError, match="at least two"):
        F.box_counting_dimension(F.koch_curve(3), scales=[0.5])
    with pytest.raises(TypeError, match="points_or_mask must be numeric"):
        F.box_counting_dimension("koch")


def test_importing_fractals_stays_light():
    code = ("import sys, course.fractals; bad = {'sympy', 'matplotlib', 'scipy'} & "
            "set(m.split('.')[0] for m in sys.modules); print(sorted(bad))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


# ------------------------------------------------------------------ escape time, zoomed

SEAHORSE = (-0.745, 0.113)


def explorer_window(zoom, width=440, height=360, center=SEAHORSE):
    """The Mandelbrot explorer's view (half width 1.5 / zoom) around ``center``."""
    half_x = 1.5 / zoom
    half_y = half_x * height / width
    return (center[0] - half_x, center[0] + half_x), (center[1] - half_y, center[1] + half_y)


def isolated_interior(counts, max_iter):
    """Fraction of the pixels (border excluded) counted interior while all 8 neighbours escape."""
    inside = counts >= max_iter
    core = inside[1:-1, 1:-1]
    neighbours = np.zeros(core.shape, dtype=int)
    rows, cols = inside.shape
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            if dy or dx:
                neighbours += inside[1 + dy:rows - 1 + dy, 1 + dx:cols - 1 + dx]
    return float(np.mean(core & (neighbours == 0)))


def test_isolated_interior_counts_a_lone_speck_and_not_a_solid_region():
    counts = np.zeros((10, 10))
    counts[4, 4] = 50          # a speck
    counts[1:4, 6:9] = 50      # a 3 x 3 block: not isolated
    assert isolated_interior(counts, 50) == pytest.approx(1 / 64)


@pytest.mark.parametrize("zoom", [4000, 1e5])
def test_the_zoomed_explorer_view_has_almost_no_interior_specks(zoom):
    xlim, ylim = explorer_window(zoom)
    max_iter = escape_time.zoom_max_iter(zoom)
    counts = F.mandelbrot(xlim, ylim, 440, 360, max_iter=max_iter, smooth=True, supersample=2)
    assert isolated_interior(counts, max_iter) <= 0.0005
    # ... where the fixed budget of 256 leaves them everywhere (about 2 % and 1 % of pixels).
    fixed = F.mandelbrot(xlim, ylim, 440, 360, max_iter=256, smooth=True)
    assert isolated_interior(fixed, 256) > 0.001


def test_zoom_max_iter_grows_with_the_zoom_and_checks_its_input():
    budgets = [escape_time.zoom_max_iter(z) for z in (1, 10, 4000, 1e5, 1e12)]
    assert budgets[0] == 256
    assert budgets == sorted(budgets) and len(set(budgets)) == len(budgets)
    assert 1500 <= budgets[2] <= 3000
    with pytest.raises(ValueError, match="zoom must be a finite number >= 1"):
        escape_time.zoom_max_iter(0.5)


def test_a_large_escape_radius_makes_the_smooth_count_seamless():
    xlim, ylim = (-0.8, -0.7), (0.05, 0.15)
    reference = F.mandelbrot(xlim, ylim, 60, 60, 400, smooth=True, escape_radius=2.0**16)
    default = F.mandelbrot(xlim, ylim, 60, 60, 400, smooth=True)
    small = F.mandelbrot(xlim, ylim, 60, 60, 400, smooth=True, escape_radius=2)
    out = reference < 400
    assert escape_time.SMOOTH_RADIUS >= 100
    # With R = 2 the count is off by a visible fraction of a band; at the default it is not.
    assert np.max(np.abs(small[out] - reference[out])) > 0.02
    assert np.max(np.abs(default[out] - reference[out])) < 1e-3


def test_supersampling_averages_the_samples_of_each_pixel():
    xlim, ylim = (-2.0, 0.6), (-1.3, 1.3)
    fine = F.mandelbrot(xlim, ylim, 40, 30, 100, smooth=True, supersample=3)
    assert fine.shape == (30, 40) and fine.dtype == np.float64
    # The 3 x 3 samples of pixel (i, j), computed one by one.
    xs, ys = F.pixel_coordinates(xlim, ylim, 40, 30)
    i, j = 17, 25
    step_x, step_y = xs[1] - xs[0], ys[1] - ys[0]
    offsets = (np.arange(3) + 0.5) / 3 - 0.5
    # (a window of width 1 and 2 pixels puts pixel (0, 0) exactly at its lower-left end)
    samples = [F.mandelbrot((xs[j] + a * step_x, xs[j] + a * step_x + 1),
                            (ys[i] + b * step_y, ys[i] + b * step_y + 1), 2, 2, 100,
                            smooth=True)[0, 0] for b in offsets for a in offsets]
    escaped = [v for v in samples if v < 100]
    expected = np.mean(escaped) if 2 * len(escaped) > 9 else 100.0
    assert fine[i, j] == pytest.approx(expected, rel=1e-12)
    with pytest.raises(ValueError, match="supersample must be 1 to 4"):
        F.mandelbrot(width=4, height=4, supersample=5)
    with pytest.raises(ValueError, match="supersample must be"):
        F.mandelbrot(width=4, height=4, supersample=0)


def test_distance_estimate_is_within_koebe_bounds_of_a_known_distance():
    # Left of the set the nearest point is its tip c = -2 (the set ends there along the real
    # axis), so the distance from c = x < -2 is -2 - x. Koebe's theorem bounds it by half and
    # twice the estimate |z| ln|z| / |dz/dc|.
    for x in (-2.05, -2.5, -3.0):
        counts, dist = F.mandelbrot((x, x + 1), (0.0, 1.0), 2, 2, 5000, smooth=True,
                                    distance=True)
        true = -2.0 - x
        assert dist[0, 0] / 2 <= true <= 2 * dist[0, 0]
    counts, dist = F.mandelbrot((-0.1, 0.9), (0.0, 1.0), 2, 2, 100, distance=True)
    assert counts[0, 0] == 100 and dist[0, 0] == 0.0  # interior
    with pytest.raises(ValueError, match="escape_radius must be finite and >= 2"):
        F.mandelbrot(width=2, height=2, escape_radius=1.5)
    with pytest.raises(TypeError, match="escape_radius must be a number"):
        F.mandelbrot(width=2, height=2, escape_radius="big")


def test_counts_at_radius_two_still_match_the_c_loop_order():
    # The defaults of integer counts did not change: R = 2, one sample, the C reference's counts.
    a = F.mandelbrot((-2, 0.6), (-1.3, 1.3), 64, 48, 200)
    b = F.mandelbrot((-2, 0.6), (-1.3, 1.3), 64, 48, 200, escape_radius=2.0, supersample=1)
    assert a.dtype == np.int32
    np.testing.assert_array_equal(a, b)


# ------------------------------------------------- the batched engine (course.fractals._orbits)
from course.fractals import _orbits  # noqa: E402

#: Settings that make every path of the engine run on a small image: a tiny live set (many
#: refills and compactions), replays of a few orbits at a time, batches of other lengths.
TUNINGS = [
    dict(batch=1, spacing=1),                       # a test after every step: the plain loop
    dict(batch=16, spacing=4, capacity=97, replay_at=5),
    dict(batch=8, spacing=8, capacity=1000),
    dict(batch=32, spacing=4, capacity=333, period_every=1),
    dict(batch=16, spacing=4, period_every=10**9),  # periodicity never checked
]


def seahorse_grid(zoom, width=90, height=70):
    xlim, ylim = explorer_window(zoom, width, height)
    return F.pixel_coordinates(xlim, ylim, width, height)


def assert_nearly_equal(tuned, plain, max_iter, tolerance):
    """All but 0.1 % of the samples within ``tolerance`` and on the same side of max_iter."""
    assert np.mean(np.abs(tuned - plain) <= tolerance) >= 0.999
    assert np.mean((tuned >= max_iter) == (plain >= max_iter)) >= 0.999


@pytest.mark.parametrize("tuning", TUNINGS)
@pytest.mark.parametrize("smooth, radius", [(False, 2.0), (True, 256.0), (True, 2.0)])
def test_the_batches_replays_and_refills_change_almost_no_count(tuning, smooth, radius):
    # Every step is the same array operation whatever the batch, but NumPy's complex
    # multiplication may round an element differently with the array's length and
    # alignment (its vector loop fuses with FMA, its remainder loop may not): measured on
    # 1 sample in 6300 here, by 1e-11 to 1e-9. At R >= 4 smooth counts are also read at the
    # batch's end, a few steps late (below 1e-5). The oracle tests say neither matters.
    for xs, ys, max_iter in [(*seahorse_grid(4000), 2000),
                             (*F.pixel_coordinates((-2.1, 0.7), (-1.3, 1.3), 70, 60), 300)]:
        plain = _orbits.escape_counts(xs, ys, max_iter, smooth, radius, batch=1, spacing=1,
                                      workers=1)
        tuned = _orbits.escape_counts(xs, ys, max_iter, smooth, radius, workers=1, **tuning)
        assert_nearly_equal(tuned, plain, max_iter, 1e-5 if smooth else 0)
        replayed = _orbits.escape_counts(xs, ys, max_iter, smooth, radius, workers=1,
                                         replay=True, **tuning)
        assert_nearly_equal(replayed, plain, max_iter, 1e-8 if smooth else 0)


def test_threads_share_the_rows_without_changing_the_counts(monkeypatch):
    monkeypatch.setattr(_orbits, "_SERIAL_PIXELS", 1000)  # share out even this small image
    xs, ys = seahorse_grid(1e5, 260, 210)
    for smooth in (False, True):
        one = _orbits.escape_counts(xs, ys, 2900, smooth, 256.0 if smooth else 2.0, workers=1)
        two = _orbits.escape_counts(xs, ys, 2900, smooth, 256.0 if smooth else 2.0, workers=2,
                                    capacity=500)
        assert_nearly_equal(two, one, 2900, 1e-5 if smooth else 0)
    # With the same capacity the threads change nothing (measured: identical counts).
    one = _orbits.escape_counts(xs, ys, 2900, False, 2.0, workers=1)
    three = _orbits.escape_counts(xs, ys, 2900, False, 2.0, workers=3)
    np.testing.assert_array_equal(three, one)


def test_periodic_orbits_are_retired_but_only_exactly_periodic_ones():
    # Inside a period-3 bulb (not the cardioid or the 2-bulb): counted max_iter, as the C
    # loop would, with or without the periodicity check.
    xs, ys = F.pixel_coordinates((-0.13, -0.11), (0.73, 0.76), 30, 30)
    with_check = _orbits.escape_counts(xs, ys, 5000, False, 2.0, period_every=1, workers=1)
    without = _orbits.escape_counts(xs, ys, 5000, False, 2.0, period_every=10**9, workers=1)
    np.testing.assert_array_equal(with_check, without)
    assert np.mean(with_check == 5000) > 0.5


def test_the_window_shortcut_only_skips_the_cardioid_test_far_from_it():
    far = _orbits._far_from_known_interior
    assert far(-0.7451, -0.7449, 0.1129, 0.1131)        # the Seahorse valley, zoomed
    assert not far(-2.0, 0.6, -1.3, 1.3)                # the overview
    assert not far(-0.1, 0.1, -0.1, 0.1)                # inside the cardioid
    assert not far(-1.05, -0.95, -0.05, 0.05)           # inside the 2-bulb
    b = np.exp(2.4j) / 2 - np.exp(4.8j) / 4             # on the cardioid's boundary
    assert not far(b.real + 1e-4, b.real + 2e-4, b.imag, b.imag + 1e-4)
    # Wherever it says "far", no pixel of the window is in the cardioid or the bulb.
    rng = np.random.default_rng(3)
    for _ in range(300):
        x0, y0, w = rng.uniform(-1.5, 0.5), rng.uniform(-0.8, 0.8), 10 ** rng.uniform(-4, -1)
        if far(x0, x0 + w, y0, y0 + w):
            gx, gy = np.meshgrid(np.linspace(x0, x0 + w, 25), np.linspace(y0, y0 + w, 25))
            assert not _orbits.known_interior(gx, gy).any()
