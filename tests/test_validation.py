"""The shared argument checks: every rule answered with a ValueError/TypeError naming the
argument."""

import numpy as np
import pytest

from course import _validation as v


def test_as_points_accepts_rows_and_copies():
    data = [[0, 1], [2, 3], [4, 5]]
    points = v.as_points(data, "points")
    assert points.shape == (3, 2) and points.dtype == np.float64
    points[0, 0] = 99
    assert data[0][0] == 0


@pytest.mark.parametrize(
    "value, error, words",
    [
        ([1, 2, 3], ValueError, "one point per row"),
        ([[1, 2, 3, 4]], ValueError, "coordinates per point"),
        ([[0, 0], [np.nan, 1]], ValueError, "finite"),
        ([[0, 0], [np.inf, 1]], ValueError, "finite"),
        ("points", TypeError, "numeric"),
        ([["a", "b"]], TypeError, "numeric"),
        ([[1 + 1j, 0]], TypeError, "real"),
        ([[0, 1], [2]], ValueError, "rectangular"),
    ],
)
def test_as_points_refuses(value, error, words):
    with pytest.raises(error, match=words) as info:
        v.as_points(value, "control_points")
    assert "control_points" in str(info.value)


def test_as_points_counts_points_with_the_rule():
    with pytest.raises(ValueError, match=r"control_points needs at least 3 points \(order d=3"):
        v.as_points([[0, 0], [1, 1]], "control_points", min_points=3, rule="order d=3")


@pytest.mark.parametrize("value", [2, 2.0, np.int64(2)])
def test_as_int_accepts_whole_numbers(value):
    assert v.as_int(value, "order") == 2


@pytest.mark.parametrize("value", [2.5, "2", None, True, [2]])
def test_as_int_refuses_non_integers(value):
    with pytest.raises(TypeError, match="order must be an integer"):
        v.as_int(value, "order")


def test_as_int_bounds_name_the_rule():
    with pytest.raises(ValueError, match=r"order must be at least 2 \(2 <= d <= n\+1\); got 1"):
        v.as_int(1, "order", minimum=2, rule="2 <= d <= n+1")
    with pytest.raises(ValueError, match="order must be at most 4"):
        v.as_int(5, "order", maximum=4)


def test_as_parameters_clips_round_off_and_keeps_the_shape():
    flat, shape = v.as_parameters(np.array([[-1e-15, 0.5], [1 + 1e-15, 1.0]]), (0.0, 1.0))
    assert shape == (2, 2)
    assert flat.min() == 0.0 and flat.max() == 1.0
    flat, shape = v.as_parameters(0.25, (0.0, 1.0))
    assert shape == () and flat.tolist() == [0.25]


@pytest.mark.parametrize("value, error", [(1.01, ValueError), (-0.5, ValueError),
                                          (np.nan, ValueError), ("x", TypeError)])
def test_as_parameters_refuses(value, error):
    with pytest.raises(error, match="lam"):
        v.as_parameters(value, (0.0, 1.0))


def test_shape_result():
    values = np.arange(6.0).reshape(3, 2)
    assert v.shape_result(values[:1], ()).shape == (2,)
    assert v.shape_result(values, (3,)).shape == (3, 2)


@pytest.mark.parametrize("value, error, words", [
    ([0.2, 0.3], ValueError, "single number"),  # a number breaking the rule: ValueError
    (np.array([[0.5]]), ValueError, "single number"),
    (1.5, ValueError, "domain"),
    (np.nan, ValueError, "finite"),
    ("half", TypeError, "numeric"),  # not a number at all: TypeError
    (None, TypeError, "numeric"),
])
def test_one_parameter_is_refused_by_one_rule_everywhere(value, error, words):
    """de Casteljau, de Boor and both figures of them check their λ with the same rule."""
    from course.bezier import BezierCurve
    from course.bspline import BSplineCurve
    from course.bspline_algorithms import de_boor
    from course.plotting import plot_de_boor, plot_de_casteljau

    bezier = BezierCurve([[0, 0], [1, 2], [3, 1]])
    spline = BSplineCurve([[0, 0], [1, 2], [3, 1], [4, 0]], order=3)
    scaled = value * 2 if isinstance(value, float) and value == 1.5 else value  # outside [0, 2]
    for call in (lambda: bezier.de_casteljau(value), lambda: de_boor(spline, scaled),
                 lambda: plot_de_casteljau(bezier, value), lambda: plot_de_boor(spline, scaled)):
        with pytest.raises(error, match=words):
            call()
