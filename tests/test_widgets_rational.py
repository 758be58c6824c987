"""The browser-drawn knot insertion and NURBS weights explorers (their Python models).

The matrices the page multiplies are checked against the library's own algorithms run on
the explorer's points: Boehm's refined points (``refine_knots``) and the rational curve
(``NURBSCurve``). Tolerance: each entry of A P or M P is a sum of n+1 products of numbers of
size at most max|P| with weights summing to 1 (convex combinations), so it is within a few
(n+1) ε max|P| of exact; 1e-12 on points of size 10 leaves a factor of ~50.
"""

import numpy as np
import pytest

import course.widgets as mpl_widgets
from course.bspline import BSplineCurve
from course.bspline_algorithms import refine_knots
from course.grading import check
from course.nurbs import NURBSCurve
from course.widgets.browser import (
    EXPLORERS,
    knot_insertion_explorer,
    nurbs_weights_explorer,
)

QUARTER = [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
QUARTER_KNOTS = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]


def test_knot_insertion_draws_boehms_points_and_the_same_curve():
    explorer = knot_insertion_explorer()
    rng = np.random.default_rng(5)
    explorer.points = np.array(explorer.points) + rng.uniform(-0.5, 0.5, (8, 2))
    original = explorer.path()
    for name in explorer.setting_names:
        explorer.setting = name
        inserted = explorer.inserted()
        expected, knots = refine_knots(np.array(explorer.points), 4, explorer._knots, inserted)
        assert explorer.derived_points().shape == (8 + len(inserted), 2)
        np.testing.assert_allclose(explorer.derived_points(), expected, atol=1e-12)
        lam = explorer.lam
        refined = BSplineCurve(explorer.derived_points(), 4, knots)
        np.testing.assert_allclose(refined(lam), original, atol=1e-12)  # the curve stays
    assert len(explorer.setting_names) == 7


def test_a_dragged_point_moves_only_the_refined_points_that_mix_it():
    explorer = knot_insertion_explorer(inserted=(2.5,))
    explorer.setting = explorer.setting_names[1]
    before = explorer.derived_points()
    points = np.array(explorer.points)
    points[0] += [0.0, 1.0]  # P_0 is Q_0 alone: the insertion at 2.5 mixes P_2 ... P_5
    explorer.points = points
    moved = np.flatnonzero(np.any(explorer.derived_points() != before, axis=1))
    assert moved.tolist() == [0]


def test_insert_at_adds_a_setting_and_refuses_a_knot_outside_the_domain():
    explorer = knot_insertion_explorer(inserted=())
    assert explorer.setting_names == ["none"]
    explorer.insert_at(1.25)
    explorer.insert_at(1.25)
    assert explorer.setting == "λ = 1.25, 1.25" and len(explorer.derived_points()) == 10
    state = explorer.state()
    assert state["inserted"] == [1.25, 1.25] and state["refined_knots"].count(1.25) == 2
    assert "Refined control points: Q0 at (0.00, 0.00)" in explorer.describe()
    with pytest.raises(ValueError, match="domain"):
        explorer.insert_at(9.0)
    with pytest.raises(TypeError, match="knot must be a number"):
        explorer.insert_at("1")
    explorer.start_again()
    assert explorer.setting == "none" and explorer.state()["inserted"] == []


def test_knot_insertion_is_registered_and_its_picture_is_described():
    assert EXPLORERS["knot_insertion_explorer"] is knot_insertion_explorer
    from course.plotting.describe import description

    explorer = knot_insertion_explorer()
    explorer.setting = explorer.setting_names[1]
    figure = explorer.figure
    assert "Refined control points: Q0 at (0.00, 0.00)" in description(figure)
    squares = [line for line in figure.axes[0].lines if line.get_marker() == "s"]
    (drawn,) = squares
    np.testing.assert_allclose(np.column_stack(drawn.get_data()), explorer.derived_points())


def test_nurbs_weights_draws_the_rational_curve():
    explorer = nurbs_weights_explorer(QUARTER, weights=[1, 1, 1], order=3, knots=QUARTER_KNOTS)
    explorer.set_weight(1, np.sqrt(0.5))
    curve = NURBSCurve(np.array(QUARTER), [1, np.sqrt(0.5), 1], 3, QUARTER_KNOTS)
    np.testing.assert_allclose(explorer.path(), curve(explorer.lam), atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(explorer.path(), axis=1), 1.0, atol=1e-12)


def test_the_weight_slider_sets_the_chosen_points_weight():
    explorer = nurbs_weights_explorer(QUARTER, order=3, knots=QUARTER_KNOTS)
    explorer.index.value = 1
    explorer.weight.value = 2.0
    assert explorer.weights == [1.0, 2.0, 1.0] and explorer.state()["weights"] == [1, 2, 1]
    explorer.index.value = 0
    assert explorer.weight.value == 1.0 and explorer.weights == [1.0, 2.0, 1.0]
    with pytest.raises(ValueError, match="i must name a control point"):
        explorer.set_weight(3, 1.0)
    with pytest.raises(ValueError):
        explorer.set_weight(1, -1.0)
    assert explorer.weights == [1.0, 2.0, 1.0]


@pytest.mark.parametrize("weight", [1.0, 0.5, np.sqrt(0.5), 0.72, 1.3])
def test_the_quarter_circle_item_grades_both_explorers_alike(weight):
    browser = nurbs_weights_explorer(QUARTER, weights=[1, 1, 1], order=3, knots=QUARTER_KNOTS)
    plain = mpl_widgets.nurbs_explorer(QUARTER, weights=[1, 1, 1], order=3,
                                       knots=QUARTER_KNOTS, backend="static")
    browser.set_weight(1, weight)
    plain.set_weight(1, weight)
    got, want = (check("nurbs-quarter-circle-explorer", e) for e in (browser, plain))
    assert (got.points, got.status, got.message) == (want.points, want.status, want.message)
    assert (got.points == 2) == (weight == np.sqrt(0.5))


def test_a_moved_point_fails_the_quarter_circle_in_both():
    browser = nurbs_weights_explorer(QUARTER, weights=[1, np.sqrt(0.5), 1], order=3,
                                     knots=QUARTER_KNOTS)
    browser.points = [[1.0, 0.0], [1.0, 1.1], [0.0, 1.0]]
    result = check("nurbs-quarter-circle-explorer", browser)
    assert result.points == 0 and "keep the three control points" in result.message


def test_the_weights_explorer_shows_its_sliders_with_the_figure():
    explorer = nurbs_weights_explorer(QUARTER)
    data, metadata = explorer._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in data and "image/png" in data
    assert data["application/vnd.jupyter.widget-view+json"]["model_id"] != explorer.model_id
    assert "w0 = 1, w1 = 1, w2 = 1" in explorer.description
