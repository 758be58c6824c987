"""The example point sets the course draws again and again (gallery, explorers, lessons).

They are data, not drawing: the explorers of :mod:`course.widgets`, the figures of
:mod:`course.gallery`, the lessons and the tests import them from here.
"""

import numpy as np

__all__ = ["EXAMPLE_POINTS", "EXAMPLE_POINTS_3D", "EXAMPLE_POINTS_BSPLINE"]

#: A wave of six points: the course's running 2-D example (gallery and explorers).
EXAMPLE_POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.0],
                           [7.0, 3.0]])

#: Eight points for B-spline figures: enough spans to see local control.
EXAMPLE_POINTS_BSPLINE = np.vstack([EXAMPLE_POINTS, [[8.5, 1.0], [10.0, 2.5]]])

#: Six points climbing a loose helix: the running 3-D example.
EXAMPLE_POINTS_3D = np.array([[2.0, 0.0, 0.0], [0.0, 2.0, 0.8], [-2.0, 0.0, 1.6],
                              [0.0, -2.0, 2.4], [2.0, 0.0, 3.2], [0.5, 1.8, 4.0]])

for _points in (EXAMPLE_POINTS, EXAMPLE_POINTS_BSPLINE, EXAMPLE_POINTS_3D):
    _points.setflags(write=False)  # shared by everyone: copy before editing
