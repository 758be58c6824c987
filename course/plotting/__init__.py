"""Figures for the course: one function per picture, one visual language.

Every function here takes an optional matplotlib ``ax``, draws on it (creating a figure
only when ``ax`` is None), never calls ``plt.show()`` and returns the artists it made as a
small dataclass with named fields (``.curve``, ``.points``, ``.graph`` ...). The
explorers of :mod:`course.widgets` build a figure once with these functions and then only
call the returned object's ``update(...)`` method, which moves the existing artists.

The visual language
-------------------
Each *role* in a figure has one fixed colour and line style, taken from the Okabe-Ito
palette (distinguishable with every common colour-vision deficiency), a solid tint of it,
or a neutral grey. The styles live in :data:`ROLE_STYLES`; :func:`style` returns a copy
with overrides, so that widgets and notebooks draw extra artists in the same language:

===================  ==============================================================
role                 drawn as
===================  ==============================================================
``curve``            the curve P(λ): a thick blue line
``control_points``   the control points P_i: vermillion dots with a white rim
``control_graph``    the control graph (control polygon, 7.2.1): a grey dashed line
``construction``     de Casteljau levels: one hue per level (:data:`LEVEL_COLORS`),
                     each thinner than the one before
``tangent_segment``  the last level, tangent to the curve at P(λ): thick reddish purple
``point``            the evaluated point P(λ): a yellow dot with a black rim
``selection``        the explorers' ring around the selected point: dark grey
``highlight``        a highlighted span of a curve: a broad light-orange band (a tint)
``hull``             the convex hull (7.4.2 d): a pale sky-blue region
``tangent``          Hermite tangents DP_k: reddish-purple arrows
``cursor``           a λ cursor: a neutral grey dashed line
``knots``            knot values λ_i: dark grey ticks on the λ axis, dotted guides
``sum``              the partition of unity Σ B = 1: a mid-grey long-dashed line
``basis_muted``      blending functions that are not highlighted: light grey
``shadow``,          depth cues of 3-D curves: the shadow on the floor and dotted drop
``drop_lines``       lines from the control points
===================  ==============================================================

Nothing is faded with alpha (a faded colour leaves the palette); what is not the subject
is grey. Blending functions take their colours, in order, from :data:`BASIS_COLORS` (no
black) and are named on the curves, not in a legend. Surfaces and escape-time images use
perceptually uniform colour maps; trees and terrains the course's own ``course_bark`` and
``course_earth`` (:data:`COURSE_COLORMAPS`). Geometry is drawn with equal aspect and an
8 % margin; :func:`fit_figure_height` gives a figure the height of
its data. Type follows :data:`COURSE_RC` (13 pt, 11 pt legends, 200 dpi when saved),
applied by :func:`use_course_style`. Axes and labels use the chapter's symbols (λ, P_i,
B_{i,d}, BZ_{i,n}).

Conventions
-----------
Points are rows, shape ``(n+1, dim)`` with ``dim`` 2 or 3, as everywhere in the course.
A 3-D curve, point set or surface needs a 3-D axes (``projection="3d"``); one is created
when ``ax`` is None. 2-D data drawn on a 3-D axes lies in the plane z = 0.

Modules
-------
==============================  ==============================================================
:mod:`~course.plotting.describe`  what each figure shows, in words (its alternative text)
:mod:`~course.plotting.styles`  the palette, :data:`ROLE_STYLES`, :func:`style`
``_shared``                      (package-internal) axes, lines, legends, labels, samples
:mod:`~course.plotting.curves`  curves, control graphs, tangents, highlighted spans
:mod:`~course.plotting.basis`   blending functions (Bernstein, B-spline, Hermite)
``constructions``               de Casteljau's construction and the convex hull
:mod:`~course.plotting.surfaces`  surfaces, control nets, normals and Lambert shading
:mod:`~course.plotting.fractals`  points, polylines, segments, ..., escape-time images
:mod:`~course.plotting.heights`   mountain profiles and terrains
:mod:`~course.plotting.geometry`  curvature combs, derivatives by span, tubes, crossings
:mod:`~course.plotting.nurbs`     beyond the chapter: de Boor, knot insertion, NURBS, fitting
==============================  ==============================================================

Every public name is importable from ``course.plotting`` itself. The convex hulls
themselves are computed by :mod:`course.hull`, and the example point sets live in
:mod:`course.examples`.

``import course`` does not import this package; importing it imports NumPy only, and
matplotlib is imported inside the functions that draw.
"""

from course.plotting._shared import curve_domain, fit_figure_height, line_points, set_line_points
from course.plotting.basis import BasisArtists, plot_basis
from course.plotting.constructions import (
    DeCasteljauArtists,
    HullArtists,
    plot_convex_hull,
    plot_de_casteljau,
)
from course.plotting.curves import (
    ControlGraphArtists,
    CurveArtists,
    HighlightArtists,
    plot_control_graph,
    plot_curve,
    plot_highlight,
)
from course.plotting.describe import describe, description, descriptions, install_alt_text
from course.plotting.fractals import (
    FRACTAL_KINDS,
    FractalArtists,
    plot_box_counting,
    plot_escape_time,
    plot_fractal,
    plot_fractal_circles,
    plot_fractal_intervals,
    plot_fractal_points,
    plot_fractal_polyline,
    plot_fractal_segments,
    plot_fractal_triangles,
)
from course.plotting.geometry import (
    CombArtists,
    DerivativeArtists,
    TubeArtists,
    equal_3d,
    plot_crossings,
    plot_curvature_comb,
    plot_derivative,
    plot_tube,
)
from course.plotting.heights import plot_height_field
from course.plotting.nurbs import (
    BezierPiecesArtists,
    DeBoorArtists,
    FitArtists,
    RefinementArtists,
    WeightArtists,
    plot_bezier_pieces,
    plot_de_boor,
    plot_fit,
    plot_radius_error,
    plot_refinement,
    plot_weights,
)
from course.plotting.styles import (
    BASIS_COLORS,
    COURSE_COLORMAPS,
    COURSE_RC,
    LEVEL_COLORS,
    OKABE_ITO,
    ROLE_STYLES,
    basis_style,
    colormap,
    style,
    tint,
    use_course_style,
)
from course.plotting.surfaces import (
    SurfaceArtists,
    lambert,
    plot_normals,
    plot_shaded_surface,
    plot_surface,
)

# In a notebook every figure shown carries its description as alternative text.
install_alt_text()

__all__ = [
    "describe",
    "description",
    "descriptions",
    "install_alt_text",
    "CombArtists",
    "DerivativeArtists",
    "TubeArtists",
    "equal_3d",
    "plot_crossings",
    "plot_curvature_comb",
    "plot_derivative",
    "plot_tube",
    "BASIS_COLORS",
    "COURSE_COLORMAPS",
    "COURSE_RC",
    "FRACTAL_KINDS",
    "LEVEL_COLORS",
    "basis_style",
    "OKABE_ITO",
    "ROLE_STYLES",
    "BasisArtists",
    "ControlGraphArtists",
    "CurveArtists",
    "DeCasteljauArtists",
    "FractalArtists",
    "HighlightArtists",
    "HullArtists",
    "SurfaceArtists",
    "curve_domain",
    "plot_basis",
    "plot_box_counting",
    "plot_control_graph",
    "plot_convex_hull",
    "plot_curve",
    "plot_de_casteljau",
    "plot_escape_time",
    "plot_fractal",
    "plot_fractal_circles",
    "plot_fractal_intervals",
    "plot_fractal_points",
    "plot_fractal_polyline",
    "plot_fractal_segments",
    "plot_fractal_triangles",
    "plot_height_field",
    "plot_highlight",
    "plot_surface",
    "plot_shaded_surface",
    "plot_normals",
    "lambert",
    "line_points",
    "set_line_points",
    "style",
    "colormap",
    "fit_figure_height",
    "tint",
    "use_course_style",
    "BezierPiecesArtists",
    "DeBoorArtists",
    "FitArtists",
    "RefinementArtists",
    "WeightArtists",
    "plot_bezier_pieces",
    "plot_de_boor",
    "plot_fit",
    "plot_radius_error",
    "plot_refinement",
    "plot_weights",
]
