"""Benchmarks of the explorers (issue 6): one update against a bare matplotlib redraw.

Target: one update of an explorer with 1000 curve samples — a slider change, the model
rebuilt, the artists moved and the figure drawn — takes at most 1.2 times as long as a
bare ``line.set_data(...)`` plus ``canvas.draw()`` of the same figure, in the same run, in
2D and in 3D. Both sides draw on the Agg canvas (the inline backend renders the same
image once more to PNG, the same cost on both sides).
"""

import itertools

import numpy as np

from benchmarks.harness import Case

SAMPLES = 1000


def _alternate(*values):
    """A callable that returns the given values in turn (so every call is a real change)."""
    cycle = itertools.cycle(values)
    return lambda: next(cycle)


def _bare_redraw(explorer, line, shifted):
    """The reference: move one line to precomputed data and draw the same figure."""
    from course.plotting import line_points, set_line_points

    states = [line_points(line), line_points(line) + shifted]
    pick = _alternate(0, 1)
    canvas = explorer.figure.canvas

    def run():
        set_line_points(line, states[pick()])
        canvas.draw()

    return run


def _slider_case(name, explorer, slider, values, line, note):
    pick = _alternate(*values)

    def update():
        slider.value = pick()

    shift = np.zeros(line_dim(line))
    shift[-1] = 0.25
    return Case(name=name, course=update, reference=_bare_redraw(explorer, line, shift),
                reference_name="same figure: set_data + canvas.draw()", target=1.2,
                repeats=15, note=note)


def line_dim(line):
    return 3 if hasattr(line, "get_data_3d") else 2


def cases(quick):
    """Return the explorer cases; the figures are the same size in ``quick`` runs."""
    from course.examples import EXAMPLE_POINTS_3D
    from course.widgets import bezier_explorer, bspline_explorer, natural_spline_explorer

    bspline = bspline_explorer(samples=SAMPLES, backend="static")
    y = float(bspline.points[3, 1])
    bspline.index.value = 3
    bezier = bezier_explorer(samples=SAMPLES, backend="static")
    natural = natural_spline_explorer(EXAMPLE_POINTS_3D, samples=SAMPLES, backend="static")
    z = float(natural.points[2, 2])
    natural.index.value = 2
    bspline3 = bspline_explorer(EXAMPLE_POINTS_3D, samples=SAMPLES, backend="static")
    bspline3.index.value = 2
    return [
        _slider_case("explorer update, B-spline 2D (curve + spans + basis), 1000 samples",
                     bspline, bspline.y, (y + 0.4, y - 0.4), bspline.artists.curve.curve,
                     "move P_3: curve rebuilt, highlighted spans redrawn"),
        _slider_case("explorer update, Bézier 2D de Casteljau at λ, 1000 samples",
                     bezier, bezier.lam, (0.3, 0.7), bezier.artists.casteljau.curve,
                     "λ slider: construction, traced curve and point redrawn"),
        _slider_case("explorer update, natural spline 3D, 1000 samples",
                     natural, natural.z, (z + 0.5, z - 0.5), natural.artists.curve.curve,
                     "move z of P_2: whole spline rebuilt"),
        _slider_case("explorer update, B-spline 3D (curve + spans + basis), 1000 samples",
                     bspline3, bspline3.z, (0.2, 1.4), bspline3.artists.curve.curve,
                     "move z of P_2 on a 3-D axes"),
    ]
