"""Reference values from geomdl (NURBS-Python) surface tests, as published there.

L. O. R. Bingol, geomdl ``tests/test_NURBS_Surface.py`` and ``tests/test_BSpline_Surface.py``
(MIT licence): a bicubic 6 x 6 grid on the knots 0,0,0,0, 0.33, 0.66, 1,1,1,1 in both
directions. The values are cut to three decimals (truncated, not rounded: -11.40398 is printed
-11.403), so each is within 1e-3 of the surface, which is geomdl's own check.
Points are listed row by row, the second index (v) fastest, as ``points[i, j]`` here.
"""

#: geomdl's own tolerance: the published values are truncated to three decimals.
DELTA = 1e-3

KNOTS = [0.0, 0.0, 0.0, 0.0, 0.33, 0.66, 1.0, 1.0, 1.0, 1.0]

#: (x, y, z) of the 36 control points, u slowest.
POINTS = [
    [-25.0, -25.0, -10.0], [-25.0, -15.0, -5.0], [-25.0, -5.0, 0.0], [-25.0, 5.0, 0.0],
    [-25.0, 15.0, -5.0], [-25.0, 25.0, -10.0],
    [-15.0, -25.0, -8.0], [-15.0, -15.0, -4.0], [-15.0, -5.0, -4.0], [-15.0, 5.0, -4.0],
    [-15.0, 15.0, -4.0], [-15.0, 25.0, -8.0],
    [-5.0, -25.0, -5.0], [-5.0, -15.0, -3.0], [-5.0, -5.0, -8.0], [-5.0, 5.0, -8.0],
    [-5.0, 15.0, -3.0], [-5.0, 25.0, -5.0],
    [5.0, -25.0, -3.0], [5.0, -15.0, -2.0], [5.0, -5.0, -8.0], [5.0, 5.0, -8.0],
    [5.0, 15.0, -2.0], [5.0, 25.0, -3.0],
    [15.0, -25.0, -8.0], [15.0, -15.0, -4.0], [15.0, -5.0, -4.0], [15.0, 5.0, -4.0],
    [15.0, 15.0, -4.0], [15.0, 25.0, -8.0],
    [25.0, -25.0, -10.0], [25.0, -15.0, -5.0], [25.0, -5.0, 2.0], [25.0, 5.0, 2.0],
    [25.0, 15.0, -5.0], [25.0, 25.0, -10.0],
]

#: ((u, v), point) for the grid above with unit weights (geomdl's B-spline and first NURBS
#: surface).
UNIT_WEIGHT_VALUES = [
    ((0.0, 0.0), (-25.0, -25.0, -10.0)),
    ((0.0, 0.2), (-25.0, -11.403, -3.385)),
    ((0.0, 1.0), (-25.0, 25.0, -10.0)),
    ((0.3, 0.0), (-7.006, -25.0, -5.725)),
    ((0.3, 0.4), (-7.006, -3.308, -6.265)),
    ((0.3, 1.0), (-7.006, 25.0, -5.725)),
    ((0.6, 0.0), (3.533, -25.0, -4.224)),
    ((0.6, 0.6), (3.533, 3.533, -6.801)),
    ((0.6, 1.0), (3.533, 25.0, -4.224)),
    ((1.0, 0.0), (25.0, -25.0, -10.0)),
    ((1.0, 0.8), (25.0, 11.636, -2.751)),
    ((1.0, 1.0), (25.0, 25.0, -10.0)),
]

#: geomdl's second NURBS surface gives its points in weighted form (w x, w y, w z, w):
#: the first has w = 0.25 and the last w = 0.5, every other w = 1, with the same weighted
#: coordinates as POINTS. Its corners are therefore POINTS[0] / 0.25 and POINTS[-1] / 0.5.
WEIGHTS_2 = {0: 0.25, 35: 0.5}
WEIGHTED_CORNER_VALUES = [((0.0, 0.0), (-100.0, -100.0, -40.0)),
                          ((1.0, 1.0), (50.0, 50.0, -20.0))]

#: geomdl inserts knots and evaluates again at (0.3, 0.4): (knot_u, times_u, knot_v, times_v).
INSERTIONS = [(0.3, 1, 0.4, 1), (0.3, 2, 0.4, 2), (None, 0, 0.4, 2), (0.3, 2, None, 0)]
