"""Escape-time counts judged by a high-precision oracle (section 7.6.1).

Deep in a zoom the orbits of z -> z**2 + c are chaotic: a difference in the last binary
digit grows until two double-precision routes end at different counts. The C loop
(benchmarks/mandelbrot_ref.c, every product and sum rounded on its own) is one such route
and the course's (complex arithmetic with fused multiply-adds, a series approximation for
the first steps, smooth counts read a few steps after the escape) is another; neither is
the truth. The truth is the count of the exact orbit, computed here with mpmath at 50
digits and accepted only where 100 digits give the same answer ("decided").

The rule (:func:`judge`): on the decided samples, the course's result may disagree with the
oracle no more often than the exact-rounding route does plus a small slack, ``2 +
decided // 100``, and it may put no more samples on the wrong side of interior/exterior.
A smooth value agrees when it is within 1e-3 of a band of the oracle's (the formula itself
changes by less than 1e-4 between radius 256 and infinity).
"""

import ctypes
import math

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import course.fractals as F
from benchmarks.cases_fractals import c_mandelbrot, load_reference
from course.fractals import _orbits, _series, escape_time

SEAHORSE = (-0.745, 0.113)
#: Random samples per view.
SAMPLES = 300
#: A smooth value agrees with the oracle's within this many bands.
SMOOTH_TOLERANCE = 1e-3


def explorer_window(zoom, width=440, height=360, center=SEAHORSE):
    half_x = 1.5 / zoom
    half_y = half_x * height / width
    return (center[0] - half_x, center[0] + half_x), (center[1] - half_y, center[1] + half_y)


@pytest.fixture(scope="module")
def c_loop():
    """The C loop's counts: ``c_loop(xs, ys, max_iter)``, or of the Julia set of ``c``."""
    lib = load_reference()
    if lib is None:
        pytest.fail("gcc not found: the C reference benchmarks/mandelbrot_ref.c needs gcc")

    def run(xs, ys, max_iter, c=None):
        if c is None:
            return c_mandelbrot(lib, xs, ys, max_iter)
        xs, ys = np.ascontiguousarray(xs, float), np.ascontiguousarray(ys, float)
        out = np.empty((ys.size, xs.size), np.int32)
        dp = ctypes.POINTER(ctypes.c_double)
        lib.julia_counts(xs.ctypes.data_as(dp), xs.size, ys.ctypes.data_as(dp), ys.size,
                         ctypes.c_double(c.real), ctypes.c_double(c.imag), max_iter,
                         out.ctypes.data_as(ctypes.POINTER(ctypes.c_int32)))
        return out

    return run


# ------------------------------------------------------------------------------ the oracle
def oracle(cx, cy, max_iter, radius, smooth, digits, julia_c=None):
    """The escape count of c = cx + i cy (z_0 = 0) in ``digits``-digit arithmetic; the
    smooth count n + 1 - log2 log2 |z_n| if ``smooth``; ``max_iter`` if it never escapes.
    With ``julia_c``: of z_0 = cx + i cy, with c = ``julia_c``."""
    with mpmath.workdps(digits):
        if julia_c is None:
            c, z = mpmath.mpc(cx, cy), mpmath.mpc(0)  # exactly the double coordinates
        else:
            c, z = mpmath.mpc(julia_c.real, julia_c.imag), mpmath.mpc(cx, cy)
        n, limit = 0, mpmath.mpf(radius) ** 2
        while n < max_iter:
            if z.real * z.real + z.imag * z.imag > limit:
                if smooth:
                    return n + 1 - math.log2(math.log2(float(abs(z))))
                return n
            z = z * z + c
            n += 1
        return float(max_iter) if smooth else max_iter


def exact_rounding(cx, cy, max_iter, radius, smooth):
    """The C loop's route in Python floats: each product and sum rounded on its own."""
    x = y = 0.0
    n, limit = 0, radius * radius
    while n < max_iter:
        x2, y2 = x * x, y * y
        if x2 + y2 > limit:
            return n + 1 - math.log2(math.log2(math.hypot(x, y))) if smooth else n
        y = 2.0 * x * y + cy
        x = x2 - y2 + cx
        n += 1
    return float(max_iter) if smooth else max_iter


def judge(points, ours, exact, max_iter, radius, smooth, julia_c=None):
    """Compare ``ours`` and ``exact`` (values at ``points``, pairs (cx, cy)) with the oracle.

    Returns a dict: ``decided`` (samples where 50 and 100 digits agree), ``ours`` and
    ``exact`` (how many of those each route gets wrong), ``ours_side`` and ``exact_side``
    (how many it puts on the wrong side of interior/exterior).
    """
    found = dict(decided=0, ours=0, exact=0, ours_side=0, exact_side=0)
    for (cx, cy), mine, theirs in zip(points, ours, exact):
        truth = oracle(cx, cy, max_iter, radius, smooth, 50, julia_c)
        check = oracle(cx, cy, max_iter, radius, smooth, 100, julia_c)
        if abs(truth - check) > 1e-9:
            continue
        found["decided"] += 1
        for name, value in (("ours", mine), ("exact", theirs)):
            if abs(value - truth) > (SMOOTH_TOLERANCE if smooth else 0):
                found[name] += 1
            if (value >= max_iter) != (truth >= max_iter):
                found[name + "_side"] += 1
    return found


def assert_no_worse_than_exact(found, minimum_decided):
    slack = 2 + found["decided"] // 100
    assert found["decided"] >= minimum_decided, found
    assert found["ours"] <= found["exact"] + slack, found
    assert found["ours_side"] <= found["exact_side"], found


def random_pixels(width, height, count, seed):
    rng = np.random.default_rng(seed)
    return rng.integers(0, height, count), rng.integers(0, width, count)


# ------------------------------------------------------------------------ the views themselves
@pytest.mark.parametrize("zoom", [4000.0, 1e5])
def test_the_zoomed_views_agree_with_the_oracle_as_often_as_the_exact_rounding_route(zoom):
    # The explorer's 2 x 2 samples of its 440 x 360 view: an 880 x 720 grid, smooth, R = 256.
    xlim, ylim = explorer_window(zoom)
    max_iter = escape_time.zoom_max_iter(zoom)
    xs, ys = F.pixel_coordinates(xlim, ylim, 880, 720)
    image = F.mandelbrot(xlim, ylim, 880, 720, max_iter=max_iter, smooth=True)
    rows, cols = random_pixels(880, 720, SAMPLES, seed=int(zoom))
    points = [(xs[j], ys[i]) for i, j in zip(rows, cols)]
    ours = image[rows, cols]
    exact = [exact_rounding(cx, cy, max_iter, 256.0, True) for cx, cy in points]
    found = judge(points, ours, exact, max_iter, 256.0, True)
    assert_no_worse_than_exact(found, minimum_decided=SAMPLES - 10)


def test_the_overview_equals_the_c_loop_and_agrees_with_the_oracle(c_loop):
    # Rounding hardly matters at this scale: 99.9 % of the pixels equal the C loop's counts,
    # and the smooth counts those of the exact-rounding route within 1e-5 of a band (they
    # are read up to five steps after the first step outside, see _orbits._smooth_batch).
    xlim, ylim = (-2.0, 0.6), (-1.3, 1.3)
    xs, ys = F.pixel_coordinates(xlim, ylim, 1000, 1000)
    counts = F.mandelbrot(xlim, ylim, 1000, 1000, 256)
    theirs = c_loop(xs, ys, 256)
    assert np.mean(counts == theirs) >= 0.999
    assert 0.2 < np.mean(counts == 256) < 0.25  # the interior is ~22 % of this window
    rows, cols = random_pixels(1000, 1000, SAMPLES, seed=7)
    points = [(xs[j], ys[i]) for i, j in zip(rows, cols)]
    found = judge(points, counts[rows, cols], theirs[rows, cols], 256, 2.0, False)
    assert_no_worse_than_exact(found, minimum_decided=SAMPLES - 3)
    smooth = F.mandelbrot(xlim, ylim, 1000, 1000, 256, smooth=True)[rows, cols]
    exact = np.array([exact_rounding(cx, cy, 256, 256.0, True) for cx, cy in points])
    assert np.mean(np.abs(smooth - exact) <= 1e-5) >= 0.999
    assert np.array_equal(smooth >= 256, exact >= 256)


# -------------------------------------------------------------- where the two routes differ
def assert_like_the_c_loop(c_loop, xlim, ylim, width, height, max_iter, min_equal,
                           julia_c=None):
    """At least ``min_equal`` of the pixels (but one) equal the C loop's counts, and where
    they differ the oracle sides with the course as often as with the C loop (within the
    slack). ``julia_c``: the Julia set of that c instead of the Mandelbrot set."""
    xs, ys = F.pixel_coordinates(xlim, ylim, width, height)
    if julia_c is None:
        ours = F.mandelbrot(xlim, ylim, width, height, max_iter)
    else:
        ours = F.julia(julia_c, xlim, ylim, width, height, max_iter)
    theirs = c_loop(xs, ys, max_iter, julia_c)
    assert ours.dtype == np.int32 and ours.shape == (height, width)
    differ = np.argwhere(ours != theirs)
    allowed = (1 - min_equal) * ours.size + (1 if min_equal < 1 else 0)
    assert len(differ) <= allowed, f"{len(differ)} of {ours.size} pixels differ"
    if len(differ):
        points = [(xs[j], ys[i]) for i, j in differ]
        found = judge(points, ours[tuple(differ.T)], theirs[tuple(differ.T)], max_iter, 2.0,
                      False, julia_c)
        assert_no_worse_than_exact(found, minimum_decided=len(differ) // 2)
    return ours


@pytest.mark.parametrize("xlim, ylim, max_iter, min_equal", [
    ((0.24, 0.26), (-0.01, 0.01), 3000, 0.999),           # the cusp of the main cardioid
    ((-0.76, -0.74), (-0.01, 0.01), 3000, 0.999),         # the cardioid meets the 2-bulb
    ((-1.26, -1.24), (-0.01, 0.01), 2000, 0.999),         # the 2-bulb's edge, the 4-bulb
    ((-2.1, -1.9), (-0.05, 0.05), 500, 0.999),            # the tip at c = -2 (|c| near 2)
    ((-2.5, 1.0), (-1.5, 1.5), 1, 1.0),                   # max_iter 1 and 2: the first
    ((-2.5, 1.0), (-1.5, 1.5), 2, 1.0),                   # tests only, exactly
    ((-0.7454, -0.7452), (0.1130, 0.1132), 2000, 0.98),   # the seahorse valley, zoom 1e4
])
def test_near_the_boundary_the_counts_are_the_c_loops_or_the_oracles(c_loop, xlim, ylim,
                                                                      max_iter, min_equal):
    assert_like_the_c_loop(c_loop, xlim, ylim, 61, 47, max_iter, min_equal)


@pytest.mark.parametrize("theta", [1.0, 2.0, 2.4, 3.0])
def test_on_the_cardioid_boundary_the_counts_are_the_c_loops_or_the_oracles(c_loop, theta):
    # 4000 iterations next to a parabolic point: the orbits creep, and rounding decides.
    b = np.exp(1j * theta) / 2 - np.exp(2j * theta) / 4
    assert_like_the_c_loop(c_loop, (b.real - 1e-4, b.real + 1e-4),
                           (b.imag - 1e-4, b.imag + 1e-4), 40, 40, 4000, 0.99)


FEW = settings(deadline=None, max_examples=20)


@FEW
@given(x0=st.floats(-2.5, 0.9), y0=st.floats(-1.5, 1.4), w=st.floats(1e-6, 1.0),
       width=st.integers(1, 30), height=st.integers(1, 30), max_iter=st.integers(1, 300))
def test_random_windows_are_the_c_loops_or_the_oracles(c_loop, x0, y0, w, width, height,
                                                       max_iter):
    assert_like_the_c_loop(c_loop, (x0, x0 + w), (y0, y0 + w), width, height, max_iter, 0.99)


@FEW
@given(cr=st.floats(-2.2, 2.2), ci=st.floats(-2.2, 2.2), max_iter=st.integers(1, 200),
       width=st.integers(1, 25))
def test_julia_sets_are_the_c_loops_or_the_oracles(c_loop, cr, ci, max_iter, width):
    assert_like_the_c_loop(c_loop, (-2.5, 2.5), (-2.5, 2.5), width, 17, max_iter, 0.99,
                           julia_c=complex(cr, ci))


@pytest.mark.parametrize("c", [0, -0.8 + 0.156j, 1j, -2, 2.5, -0.123 + 0.745j])
def test_named_julia_sets_equal_the_c_loop(c_loop, c):
    # Julia sets are never series-approximated; at 300 iterations rounding decides nothing
    # here: 99.9 % of the pixels (measured: all) equal the C loop's counts.
    assert_like_the_c_loop(c_loop, (-1.8, 1.8), (-1.8, 1.8), 120, 90, 300, 0.999,
                           julia_c=complex(c))


# ------------------------------------------------------------------ the series approximation
@pytest.mark.parametrize("zoom, least", [(4000.0, 20), (1e5, 60)])
def test_the_series_gives_z_n_within_the_rounding_bound_of_the_exact_orbit(zoom, least):
    """For every tile: the series' z_N at random parameters of the tile (and its corners)
    is within 64 * 2**-53 |dz_N/dc| of the 50-digit z_N, and it skips many steps."""
    xlim, ylim = explorer_window(zoom)
    xs, ys = F.pixel_coordinates(xlim, ylim, 880, 720)
    tiles = _series.plan(xs, ys, escape_time.zoom_max_iter(zoom), 256.0)
    rng = np.random.default_rng(5)
    gains = []
    for i, row in enumerate(tiles.skips):
        for j, skip in enumerate(row):
            assert skip is not None
            gains.append(skip.steps - skip.coefficients.size)
            x_lo, x_hi = xs[tiles.col_edges[j]], xs[tiles.col_edges[j + 1] - 1]
            y_lo, y_hi = ys[tiles.row_edges[i]], ys[tiles.row_edges[i + 1] - 1]
            c = np.concatenate([rng.uniform(x_lo, x_hi, 6) + 1j * rng.uniform(y_lo, y_hi, 6),
                                [complex(x_lo, y_lo), complex(x_hi, y_hi)]])
            series = skip.start(c)
            bound = 64 * 2.0**-53 * abs(skip.coefficients[0]) / skip.radius
            with mpmath.workdps(50):
                for value, point in zip(series, c):
                    cm = mpmath.mpc(point.real, point.imag)
                    z = cm
                    for _ in range(skip.steps - 1):
                        z = z * z + cm
                    assert abs(complex(z) - value) <= bound, (i, j, skip.steps)
    assert np.mean(gains) >= least


def test_the_series_is_not_used_where_it_would_not_pay():
    xs, ys = F.pixel_coordinates((-2.0, 0.6), (-1.3, 1.3), 200, 200)
    assert _series.plan(xs, ys, 256, 2.0) is None                  # the overview
    xs, ys = F.pixel_coordinates(*explorer_window(1e5), 20, 20)
    assert _series.plan(xs, ys, 2900, 256.0) is None               # too few samples


def test_without_the_series_the_deep_view_changes_only_where_rounding_decides():
    # Measured: 0.5 % of the samples change by more than half a band (as between the C loop
    # and the oracle), none changes side; the oracle tests above say which is nearer.
    xlim, ylim = explorer_window(1e5)
    xs, ys = F.pixel_coordinates(xlim, ylim, 220, 180)
    with_series = _orbits.escape_counts(xs, ys, 2900, True, 256.0)
    without = _orbits.escape_counts(xs, ys, 2900, True, 256.0, series=False)
    assert np.mean(np.abs(with_series - without) > 0.5) < 0.01
    assert np.array_equal(with_series >= 2900, without >= 2900)


# ------------------------------------------------------- smooth counts read at a batch's end
def test_reading_the_smooth_count_a_few_steps_late_changes_it_by_under_1e_5():
    for xlim, ylim, max_iter in [((-2.0, 0.6), (-1.3, 1.3), 300),
                                 ((-0.8, -0.7), (0.05, 0.15), 1000)]:
        xs, ys = F.pixel_coordinates(xlim, ylim, 120, 100)
        late = _orbits.escape_counts(xs, ys, max_iter, True, 256.0)
        first = _orbits.escape_counts(xs, ys, max_iter, True, 256.0, replay=True)
        assert np.array_equal(late >= max_iter, first >= max_iter)
        assert np.max(np.abs(late - first)) < 1e-5


def test_the_smooth_batch_keeps_z_below_overflow():
    for radius in (4.0, 256.0, 2.0**16, 1e30, 1e300):
        k = _orbits._smooth_batch(radius) - 1  # steps after the first step outside
        assert 2.0**k * (2 * math.log2(radius) + 1) <= 1020 or k == 0
    assert _orbits._smooth_batch(256.0) == _orbits.SMOOTH_BATCH
    # A radius so large that no batch is safe: the counts are those of the replayed route.
    xs, ys = F.pixel_coordinates((-2.0, 0.6), (-1.3, 1.3), 60, 50)
    big = _orbits.escape_counts(xs, ys, 200, True, 1e300)
    assert np.all(np.isfinite(big)) and np.any(big < 200)
