"""The primer explorers (course.widgets.interrogation), on the static backend.

A change is made the way the keyboard makes it (the slider's value), and the test reads
what the explorer then shows, against course.interrogation and the cusp condition d κ >= 1.
"""

import numpy as np
import pytest

from course.bezier import BezierCurve
from course.interrogation import classify_cubic
from course.nurbs import circle
from course.widgets.interrogation import canonical_explorer, offset_explorer


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


@pytest.mark.parametrize("x, y", [(-1.0, -0.5), (0.5, 1.5), (0.0, 0.9), (1.5, -1.0)])
def test_canonical_explorer_names_the_class_of_the_cubic_shown(x, y):
    explorer = canonical_explorer(backend="static")
    explorer.x.value, explorer.y.value = x, y
    expected = classify_cubic(BezierCurve([[0, 0], [0, 1], [1, 1], [x, y]]))
    assert expected in explorer.readout.value
    np.testing.assert_allclose(explorer.artists.marker.get_data(), [[x], [y]])
    np.testing.assert_allclose(explorer.artists.polygon.get_xydata()[-1], [x, y])


def test_offset_explorer_marks_cusps_exactly_past_the_radius():
    ring = circle([0.0, 0.0], 2.0)  # counter-clockwise: left is inward, radius 2
    explorer = offset_explorer(ring, 0.5, backend="static")
    assert not explorer.cusped() and "no cusp" in explorer.readout.value
    radii = np.linalg.norm(np.column_stack(explorer.artists.offset.get_data()), axis=1)
    np.testing.assert_allclose(radii, 1.5, atol=1e-12)
    explorer.distance.value = 0.9 * explorer.distance.max
    assert explorer.distance.value < 2.0 and not explorer.cusped()
    explorer = offset_explorer(BezierCurve([[0, 0], [1, 3], [3.5, -1.5], [4, 1]]), 0.3,
                               backend="static")
    kappa = explorer.kappa
    radius = 1 / kappa.max()
    explorer.distance.value = radius * 1.2
    assert explorer.cusped() and "cusps" in explorer.readout.value
    assert len(explorer.artists.cusped.get_xdata()) == np.count_nonzero(
        explorer.distance.value * kappa >= 1)
    explorer.distance.value = radius * 0.8
    assert not explorer.cusped() and len(explorer.artists.cusped.get_xdata()) == 0


def test_offset_explorer_refuses_a_space_curve():
    with pytest.raises(ValueError, match="plane curve"):
        offset_explorer(BezierCurve([[0, 0, 0], [1, 1, 1]]), backend="static")
