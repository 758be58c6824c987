"""Interactive explorers: one per idea the chapter wants seen.

===================================  ========================================================
explorer                             what the student sees
===================================  ========================================================
:func:`interpolating_vs_approximating`  7.2.1: the same points, a natural spline and a
                                     Bézier curve side by side
:func:`natural_spline_explorer`      7.3.1: move one point, the whole curve moves
:func:`hermite_explorer`             7.3.2: tangent direction and length, blending functions,
                                     Catmull-Rom on a toggle
:func:`bezier_explorer`              7.4: de Casteljau at λ, convex hull, degree follows the
                                     points
:func:`bspline_explorer`             7.5: order d, knots, the spans one point moves
:func:`basis_explorer`               Bernstein vs B-spline bases, partition of unity
:func:`bezier_surface_explorer`      7.4.3: a patch and its control net
:func:`koch_explorer`, :func:`sierpinski_explorer`   self-similar, by depth
:func:`fern_explorer`                self-affine, by number of points
:func:`mountain_explorer`            midpoint-displacement roughness
:func:`tree_explorer`                tree angle and jitter
:func:`terrain_explorer`             statistically self-affine: diamond-square terrain
                                     roughness, fBm Hurst exponent
:func:`julia_explorer`               Julia set for c
:func:`mandelbrot_explorer`          zoom and pan: infinite detail
:func:`apollonian_explorer`          self-inverse: Apollonian gasket by depth, inversion
                                     in a circle of radius R
:func:`nurbs_explorer`               beyond the chapter: NURBS weights (the exact circle)
:func:`knot_insertion_explorer`      beyond the chapter: Boehm's knot insertion
:func:`fitting_explorer`             beyond the chapter: least squares, n+1 control points
:func:`join_explorer`                beyond the chapter: C0/G1/C1/C2 at the joint of two
                                     Bézier pieces, x'(λ) and x''(λ) across it
:func:`curvature_comb_explorer`      beyond the chapter: curvature combs, any curve kind
:func:`frame_explorer`               beyond the chapter: Frenet against rotation-minimising
                                     frames along a 3-D curve
===================================  ========================================================

The curve explorers the lessons drag are drawn by the browser (:mod:`course.widgets.browser`,
:data:`BROWSER_EXPLORERS`): the kernel sends the curve's matrix M once, the page draws
M·P at every move with no round trip, and every point is reached and moved from the
keyboard too. The matplotlib explorers of the same names above remain for what the page
does not draw (blending functions, surfaces, fractals, 3-D frames).

:func:`predict` (:mod:`course.widgets.predict`) is not an explorer: it asks a question,
waits for the student's guess, and only then shows the figure or number that answers it.

Every explorer is an object holding its widgets and its figure as attributes::

    explorer = bspline_explorer()
    explorer.order.value = 3            # the callbacks run at once
    explorer.artists.basis.lines        # now the order-3 basis

Show it by ending a cell with it (or ``display(explorer.widget)``). Inline or under
``%matplotlib widget`` (ipympl) it works with its sliders and the keyboard. The figure is
built once and then only its artists move (see :mod:`course.widgets._base`); errors raised
while handling a change are shown in ``explorer.status``.

Layering: this package uses :mod:`course.plotting` and the mathematics, never the
grading or the gallery; nothing below it imports it, and :mod:`course.gallery` (the layer
above) imports it to render every explorer.
"""

from course.widgets._base import Explorer, PointsExplorer, backend_mode
from course.widgets.approximating import (
    BasisExplorer,
    BezierExplorer,
    BSplineExplorer,
    basis_explorer,
    bezier_explorer,
    bspline_explorer,
    parse_knots,
)
from course.widgets.browser import EXPLORERS as BROWSER_EXPLORERS
from course.widgets.fractals import (
    ApollonianExplorer,
    FernExplorer,
    JuliaExplorer,
    KochExplorer,
    MandelbrotExplorer,
    MountainExplorer,
    SierpinskiExplorer,
    TerrainExplorer,
    TreeExplorer,
    apollonian_explorer,
    fern_explorer,
    julia_explorer,
    koch_explorer,
    mandelbrot_explorer,
    mountain_explorer,
    sierpinski_explorer,
    terrain_explorer,
    tree_explorer,
)
from course.widgets.geometry import (
    CurvatureCombExplorer,
    FrameExplorer,
    JoinExplorer,
    curvature_comb_explorer,
    frame_explorer,
    join_explorer,
)
from course.widgets.nurbs import (
    FittingExplorer,
    KnotInsertionExplorer,
    NURBSExplorer,
    fitting_explorer,
    knot_insertion_explorer,
    nurbs_explorer,
)
from course.widgets.predict import Prediction, predict, predict_mode
from course.widgets.splines import (
    HermiteExplorer,
    InterpolatingVsApproximating,
    NaturalSplineExplorer,
    hermite_explorer,
    interpolating_vs_approximating,
    natural_spline_explorer,
)
from course.widgets.surface import BezierSurfaceExplorer, bezier_surface_explorer, example_grid

#: Every explorer factory, by name (:mod:`course.gallery` renders each in its starting state;
#: this package never imports the gallery).
EXPLORERS = {
    "interpolating_vs_approximating": interpolating_vs_approximating,
    "natural_spline_explorer": natural_spline_explorer,
    "hermite_explorer": hermite_explorer,
    "bezier_explorer": bezier_explorer,
    "bspline_explorer": bspline_explorer,
    "basis_explorer": basis_explorer,
    "bezier_surface_explorer": bezier_surface_explorer,
    "koch_explorer": koch_explorer,
    "sierpinski_explorer": sierpinski_explorer,
    "fern_explorer": fern_explorer,
    "mountain_explorer": mountain_explorer,
    "tree_explorer": tree_explorer,
    "terrain_explorer": terrain_explorer,
    "julia_explorer": julia_explorer,
    "mandelbrot_explorer": mandelbrot_explorer,
    "apollonian_explorer": apollonian_explorer,
    "nurbs_explorer": nurbs_explorer,
    "knot_insertion_explorer": knot_insertion_explorer,
    "fitting_explorer": fitting_explorer,
    "join_explorer": join_explorer,
    "curvature_comb_explorer": curvature_comb_explorer,
    "frame_explorer": frame_explorer,
}

__all__ = [
    "BROWSER_EXPLORERS", "EXPLORERS", "Explorer", "PointsExplorer",
    "backend_mode", "example_grid", "parse_knots", "Prediction", "predict", "predict_mode",
    "ApollonianExplorer", "BasisExplorer", "BezierExplorer", "BezierSurfaceExplorer",
    "BSplineExplorer", "FernExplorer", "HermiteExplorer", "InterpolatingVsApproximating",
    "JuliaExplorer", "KochExplorer", "MandelbrotExplorer", "MountainExplorer",
    "NaturalSplineExplorer", "SierpinskiExplorer", "TerrainExplorer", "TreeExplorer",
    "FittingExplorer", "KnotInsertionExplorer", "NURBSExplorer", "CurvatureCombExplorer",
    "FrameExplorer", "JoinExplorer",
    *EXPLORERS,
]
