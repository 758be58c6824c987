"""What the lessons and their exercises ask of the browser-drawn explorers (no browser here).

Adding and removing a point, the λ cursor of de Casteljau's construction, a knot vector of
one's own, the state a grader reads, the sentence that describes the state, the picture a
deck shows, the companion curve of 7.2.1. References are the curve classes themselves
(Bernstein values, Cox–de Boor), never numbers copied from the explorer.
"""

import base64

import numpy as np
import pytest

from course.bezier import BezierCurve
from course.bspline import BSplineCurve
from course.grading import check
from course.natural import NaturalSpline
from course.widgets import BROWSER_EXPLORERS
from course.widgets.browser import (
    bezier_explorer,
    bspline_explorer,
    hermite_explorer,
    interpolating_vs_approximating,
    natural_spline_explorer,
)

#: M·P against curve(lam): sums of a few products of size <= 10, rounding about 1e-15.
AGREEMENT = 1e-12
P = [[0.0, 0.0], [1.0, 3.0], [3.0, 3.5], [4.5, 1.0], [6.0, 2.5]]


def test_adding_a_point_raises_the_degree_and_makes_new_matrices():
    explorer = bezier_explorer(P, lam=0.4)
    assert explorer.degree == 4 and "degree 4" in explorer.title
    explorer.add_point()
    assert explorer.degree == 5 and "degree 5" in explorer.title
    assert explorer.labels == [f"P{i}" for i in range(6)]
    assert explorer.segments == [[i, i + 1] for i in range(5)]
    points = np.array(explorer.points)
    np.testing.assert_allclose(points[:5], P)
    np.testing.assert_allclose(explorer.path(), BezierCurve(points)(explorer.lam), rtol=0,
                               atol=AGREEMENT)
    levels = explorer.settings[explorer.setting]["levels"][explorer.lam_index]
    assert [len(level) for level in levels] == [6, 5, 4, 3, 2, 1]
    explorer.add_point([7.0, 0.0])
    np.testing.assert_allclose(explorer.points[-1], [7.0, 0.0])


def test_removing_a_point_keeps_the_others_and_two_at_least():
    explorer = bezier_explorer(P)
    explorer.remove_point(1)
    np.testing.assert_allclose(explorer.points, np.delete(P, 1, axis=0))
    assert explorer.degree == 3
    explorer.remove_point()
    explorer.remove_point()
    with pytest.raises(ValueError, match="at least 2 points"):
        explorer.remove_point()
    with pytest.raises(ValueError, match="index must name a point"):
        bezier_explorer(P).remove_point(7)


def test_only_a_resizable_explorer_changes_its_number_of_points():
    explorer = natural_spline_explorer(P)
    with pytest.raises(ValueError, match="fixed"):
        explorer.add_point()
    with pytest.raises(ValueError, match="keep their number"):
        explorer.points = P[:4]


def test_the_cursor_snaps_to_the_construction_and_is_checked():
    explorer = bezier_explorer(P, lam=0.4)
    assert explorer.cursor == pytest.approx(0.4, abs=1e-15)
    explorer.cursor = 0.75
    assert explorer.state()["lam"] == pytest.approx(0.75, abs=1e-15)
    last = np.array(explorer.settings[explorer.setting]["levels"][explorer.lam_index][-1])
    np.testing.assert_allclose(last @ np.array(P), BezierCurve(P)(0.75)[None], rtol=0,
                               atol=AGREEMENT)
    for bad in (1.5, -0.1, "half"):
        with pytest.raises(ValueError, match=r"λ must be a number in \[0, 1\]"):
            explorer.cursor = bad
    with pytest.raises(AttributeError, match="no construction"):
        natural_spline_explorer(P).cursor = 0.5


def test_the_description_names_every_point_and_the_construction():
    explorer = bezier_explorer(P, lam=0.5)
    text = explorer.describe()
    for name, (x, y) in zip(explorer.labels, P, strict=True):
        assert f"{name} at ({x:.2f}, {y:.2f})" in text
    x, y = BezierCurve(P)(0.5)
    assert text.endswith(f"At λ = 0.50 the construction ends at ({x:.2f}, {y:.2f}).")
    explorer.points = [[-0.001, 0.0]] + P[1:]
    assert "P0 at (0.00, 0.00)" in explorer.describe()  # never "-0.00"


def test_the_description_opens_by_naming_what_is_drawn():
    explorer = bezier_explorer(P[:4], lam=0.5)
    assert explorer.describe().startswith(
        "A cubic Bézier curve with 4 control points; de Casteljau's construction at "
        "λ = 0.50. P0 at (0.00, 0.00), ")
    explorer.add_point()
    explorer.cursor = 0.25
    assert explorer.describe().startswith("A quartic Bézier curve with 5 control points; "
                                          "de Casteljau's construction at λ = 0.25. P0 at (")
    assert natural_spline_explorer(P).describe().startswith(
        "A natural cubic spline through 5 points. P0 at (")


def test_a_knot_vector_of_ones_own_becomes_a_setting():
    explorer = bspline_explorer(P, order=4, knots="uniform")
    assert explorer.state()["order"] == 4
    np.testing.assert_allclose(explorer.state()["knots"], np.arange(9.0))
    knots = [0, 0, 0, 0, 1, 2, 2, 2, 2]
    explorer.set_knots(knots)
    state = explorer.state()
    assert state["order"] == 4 and state["knots"] == [float(v) for v in knots]
    np.testing.assert_allclose(explorer.path(), BSplineCurve(P, order=4, knots=knots)(
        explorer.lam), rtol=0, atol=AGREEMENT)
    assert explorer.setting in explorer.setting_names
    with pytest.raises(ValueError, match="d >= 2"):
        explorer.set_knots([0, 1, 2, 3, 4, 5])
    with pytest.raises(ValueError):
        explorer.set_knots([0, 0, 0, 0, 3, 2, 1, 1, 1])  # decreasing
    with pytest.raises(TypeError, match="knots must be numbers"):
        explorer.set_knots(["a"] * 9)


def test_the_graders_read_the_browser_explorers():
    # The exercises' items judge the state's curve: the right moves pass, the start fails.
    hermite = hermite_explorer([[0.0, 0.0], [4.0, 2.0]], tangents=[[2.0, 2.0], [2.0, -2.0]])
    assert check("hermite-straight-explorer", hermite).status == "failed"
    handles = np.array(hermite.points)
    handles[2:] = handles[:2] + np.array([4.0, 2.0]) / 3  # DP = 3 (T - P) = P_1 - P_0
    hermite.points = handles
    assert check("hermite-straight-explorer", hermite).status == "passed"

    start = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.0], [7.0, 3.0],
             [8.5, 1.0], [10.0, 2.5]]
    bspline = bspline_explorer(start, order=4, knots="uniform")
    assert check("bspline-start-explorer", bspline).status == "failed"
    bspline.set_knots([0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8])
    assert check("bspline-start-explorer", bspline).status == "passed"

    line = natural_spline_explorer([[0.0, 0.0], [1.0, 1.0], [2.5, 0.5], [3.0, 3.0]])
    assert check("natural-straight-explorer", line).status == "failed"
    moved = np.array(line.points)
    moved[2] = [2.0, 2.0]
    line.points = moved
    assert check("natural-straight-explorer", line).status == "passed"


def test_the_companion_is_the_bezier_curve_of_the_same_points():
    explorer = interpolating_vs_approximating(P)
    np.testing.assert_allclose(explorer.path(), NaturalSpline(P)(explorer.lam), rtol=0,
                               atol=AGREEMENT)
    lam = np.linspace(0.0, 1.0, len(explorer.companion_path()))
    np.testing.assert_allclose(explorer.companion_path(), BezierCurve(P)(lam), rtol=0,
                               atol=AGREEMENT)


@pytest.mark.parametrize("name", sorted(BROWSER_EXPLORERS))
def test_the_display_carries_a_picture_of_the_state_and_its_description(name):
    explorer = BROWSER_EXPLORERS[name]()
    data, metadata = explorer._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in data
    png = base64.b64decode(data["image/png"])
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    alt = metadata["image/png"]["alt"]
    assert explorer.description in alt and explorer.describe() in alt
    assert explorer.describe() in data["text/plain"]
