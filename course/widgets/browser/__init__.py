"""Explorers drawn in the browser (anywidget): the kernel sends matrices, the page drags.

See :mod:`course.widgets.browser.explorers`; the drawing is ``explorer.js`` (shipped as
package data, after the point handles of ``handles.js`` that it shares with ``canonical.js``:
:mod:`course.widgets.browser.esm`), which the book also embeds so that its explorers drag
with no kernel.
"""

from course.widgets.browser.explorers import (
    ESM,
    BezierExplorer,
    BSplineExplorer,
    CurveExplorer,
    bezier_explorer,
    bspline_explorer,
    catmull_rom_explorer,
    frame_explorer,
    hermite_explorer,
    interpolating_vs_approximating,
    join_explorer,
    natural_spline_explorer,
    nurbs_explorer,
    svg_theme,
)
from course.widgets.browser.rational import (
    KnotInsertionExplorer,
    NURBSWeightsExplorer,
    knot_insertion_explorer,
    nurbs_weights_explorer,
)

#: Every browser-drawn explorer factory, by name (the gallery draws each one's picture).
EXPLORERS = {
    "interpolating_vs_approximating": interpolating_vs_approximating,
    "bezier_explorer": bezier_explorer,
    "bspline_explorer": bspline_explorer,
    "nurbs_explorer": nurbs_explorer,
    "hermite_explorer": hermite_explorer,
    "catmull_rom_explorer": catmull_rom_explorer,
    "natural_spline_explorer": natural_spline_explorer,
    "join_explorer": join_explorer,
    "frame_explorer": frame_explorer,
    "knot_insertion_explorer": knot_insertion_explorer,
}

__all__ = ["ESM", "EXPLORERS", "BSplineExplorer", "BezierExplorer", "CurveExplorer",
           "KnotInsertionExplorer", "NURBSWeightsExplorer", "bezier_explorer",
           "bspline_explorer", "catmull_rom_explorer", "frame_explorer",
           "hermite_explorer", "interpolating_vs_approximating", "join_explorer",
           "knot_insertion_explorer", "natural_spline_explorer", "nurbs_explorer",
           "nurbs_weights_explorer", "svg_theme"]
