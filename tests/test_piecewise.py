"""The shared piecewise-polynomial evaluator against a naive span-by-span evaluation."""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from course._piecewise import CHUNK, SMALL, PiecewisePolynomial, SpanLocator


def naive(breaks, coefficients, x):
    """Evaluate span by span with a Python loop: the obvious, slow definition."""
    out = np.empty((len(x), coefficients.shape[2]))
    for row, value in enumerate(x):
        j = len(breaks) - 2
        for candidate in range(len(breaks) - 1):
            if breaks[candidate] <= value < breaks[candidate + 1]:
                j = candidate
                break
        s = value - breaks[j]
        out[row] = sum(coefficients[j, p] * s**p for p in range(coefficients.shape[1]))
    return out


@settings(max_examples=60, deadline=None)
@given(
    n_spans=st.integers(1, 12),
    n_coef=st.integers(1, 6),
    dim=st.sampled_from([2, 3]),
    uniform=st.booleans(),
    seed=st.integers(0, 2**32 - 1),
)
def test_matches_naive_evaluation(n_spans, n_coef, dim, uniform, seed):
    rng = np.random.default_rng(seed)
    if uniform:
        breaks = 0.3 + 0.7 * np.arange(n_spans + 1)
    else:
        breaks = np.cumsum(np.r_[rng.uniform(-2, 2), rng.uniform(0.01, 2, n_spans)])
    coefficients = rng.standard_normal((n_spans, n_coef, dim))
    # Parameters on every break (where span choice matters) and between them.
    x = np.r_[breaks, rng.uniform(breaks[0], breaks[-1], 50)]
    curve = PiecewisePolynomial(breaks, coefficients)
    expected = naive(breaks, coefficients, x)
    np.testing.assert_allclose(curve(x), expected, rtol=1e-12, atol=1e-12)  # small-call path
    # The same parameters repeated past SMALL take the long-array path.
    long = np.tile(x, SMALL // len(x) + 1)
    assert len(long) > SMALL
    np.testing.assert_allclose(curve(long)[:len(x)], expected, rtol=1e-12, atol=1e-12)


def test_breaks_belong_to_the_span_they_start_and_the_end_to_the_last():
    # A discontinuous curve: span j is the constant j, so the value tells the span used.
    breaks = np.linspace(0.0, 1.0, 11)
    coefficients = np.zeros((10, 1, 2))
    coefficients[:, 0, :] = np.arange(10)[:, None]
    curve = PiecewisePolynomial(breaks, coefficients)
    assert curve(breaks)[:, 0].tolist() == list(range(10)) + [9]
    long = np.tile(breaks, SMALL // len(breaks) + 1)  # the long-array path
    assert curve(long)[:len(breaks), 0].tolist() == list(range(10)) + [9]


def test_more_parameters_than_one_chunk():
    breaks = np.array([0.0, 1.0, 3.0])
    coefficients = np.array([[[1.0], [2.0]], [[3.0], [-1.0]]]).repeat(2, axis=2)
    x = np.linspace(0, 3, CHUNK * 2 + 7)
    curve = PiecewisePolynomial(breaks, coefficients)
    expected = np.where(x < 1, 1 + 2 * x, 3 - (x - 1))
    np.testing.assert_allclose(curve(x)[:, 1], expected, atol=1e-14)


def test_derivative_lowers_the_degree():
    breaks = np.array([0.0, 2.0])
    coefficients = np.array([[[1.0, 0.0], [2.0, 1.0], [3.0, 0.5]]])  # 1 + 2s + 3s^2, s + s^2/2
    derivative = PiecewisePolynomial(breaks, coefficients).derivative()
    x = np.array([0.0, 0.5, 2.0])
    np.testing.assert_allclose(derivative(x), np.c_[2 + 6 * x, 1 + x])
    second = derivative.derivative().derivative()
    assert np.all(second(x) == 0)


def test_mismatched_breaks_are_refused():
    with pytest.raises(ValueError, match="breaks"):
        PiecewisePolynomial(np.array([0.0, 1.0]), np.zeros((2, 4, 3)))


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.floats(1e-3, 1e3), min_size=1, max_size=60),
    st.lists(st.floats(0, 1), min_size=1, max_size=50),
)
def test_span_search_equals_searchsorted(steps, fractions):
    breaks = np.concatenate([[0.0], np.cumsum(steps)])
    assume(np.all(np.diff(breaks) > 0))
    locator = SpanLocator(breaks)
    x = np.concatenate([breaks, np.clip(np.array(fractions) * breaks[-1], 0, breaks[-1])])
    expected = np.clip(np.searchsorted(breaks, x, side="right") - 1, 0, len(breaks) - 2)
    np.testing.assert_array_equal(locator(x), expected)


def test_span_search_on_unit_and_uneven_breaks():
    unit = SpanLocator(np.arange(6.0))
    assert unit.unit
    np.testing.assert_array_equal(unit(np.array([0.0, 0.999, 1.0, 4.5, 5.0])), [0, 0, 1, 4, 4])
    uneven = np.concatenate([[0.0], np.cumsum(2.0 ** -np.arange(30))])
    locator = SpanLocator(uneven)
    assert locator.most > locator.MOST  # the binary-search fallback
    np.testing.assert_array_equal(locator(uneven), np.r_[np.arange(30), 29])
