"""curves-course: the chapter *Three Dimensional Curves*, derived in SymPy and evaluated in NumPy.

One module per section of the chapter:

========================  ===========================================================
``course.natural``        7.3, 7.3.1  natural cubic splines (eq. 7.1-7.2)
``course.hermite``        7.3.2       Hermite splines (eq. 7.3-7.10)
``course.bezier``         7.4         Bézier curves (eq. 7.11-7.14)
``course.bezier_surface`` 7.4.3       Bézier surfaces (eq. 7.15)
``course.bspline``        7.5         B-spline curves (eq. 7.16-7.17)
``course.fractals``       7.6         fractals
========================  ===========================================================

Beyond the chapter, on the same curve interface:

============================  ========================================================
``course.geometry``           curvature, torsion, frames, arc length, closest points
``course.continuity``         the C^k and G^k class of a join
``course.intersections``      where two curves cross
``course.bspline_algorithms`` de Boor, knot insertion/removal, refinement, extraction
``course.nurbs``              rational Bézier and NURBS curves, exact conics
``course.fitting``            interpolating and least-squares B-splines through data
``course.linear_maps``        a curve as a matrix on its points, C = M P (the explorers)
``course.surface``            the one surface interface (:class:`~course.surface.Surface`)
``course.bspline_surface``    B-spline and NURBS tensor-product surfaces
``course.quadrics``           exact spheres, cylinders, tori and surfaces of revolution
``course.surface_mesh``       crack-free meshes with a chord-error bound; Wavefront OBJ
``course.interrogation``      extrema, tight bounding boxes, inflections, cubic classes
``course.flattening``         polylines within a distance of a curve
``course.offsets``            offset curves as B-splines within a tolerance
``course.splines_more``       Catmull-Rom <-> Bézier conversions, arcs by cubics
``course.subdivision``        Chaikin, Lane-Riesenfeld and their limit B-splines
``course.knot_removal``       degree reduction, knot normalisation
============================  ========================================================

Every curve is a :class:`course.curve.Curve`: ``c(lam, nu=0)`` (the point or its nu-th
derivative), ``c.derivative(nu)``, ``c.domain``, ``c.dim``, ``c.degree`` and
``c.control_points``. ``course.curve`` also holds :class:`~course.curve.PiecewiseCurve`
(the natural, Hermite and B-spline curves are piecewise curves); ``course._bernstein``
the Bernstein basis shared by the Bézier curve and surface.

Conventions used everywhere
---------------------------
* Points are rows: an array of shape ``(n+1, dim)`` with ``dim`` 2 or 3 holds P_0 ... P_n.
  An evaluator given ``m`` parameters returns ``(m, dim)``; given a scalar, ``(dim,)``.
* The chapter's λ is ``lam`` in code and ``sympy.Symbol('lambda')`` in derivations;
  γ is ``gam``.
* The chapter's d is the B-spline *order*: degree d-1, with 2 <= d <= n+1. Signatures say
  ``order=``.
* Knot spans are half-open [λ_i, λ_{i+1}); the last non-empty span is closed; 0/0 := 0 in
  the Cox-de Boor recursion (eq. 7.17).

``import course`` is fast: SymPy, matplotlib and ipywidgets are imported only by the
functions that need them. The submodules load on first attribute access
(``course.bezier.BezierCurve``) or by ``from course.bezier import BezierCurve``.
"""

import importlib

__version__ = "0.1.0"

#: The mathematics, one module per section of the chapter.
SECTION_MODULES = {
    "natural": "7.3, 7.3.1 Natural splines",
    "hermite": "7.3.2 Hermite splines",
    "bezier": "7.4 Bézier curves and surfaces",
    "bspline": "7.5 B-spline curves",
    "fractals": "7.6 Fractals",
}

#: Beyond the chapter: the geometry of curves, B-spline algorithms, NURBS and fitting.
BEYOND_MODULES = ("curve", "geometry", "continuity", "intersections", "bspline_algorithms",
                  "nurbs", "fitting", "linear_maps", "surface", "bspline_surface", "quadrics",
                  "surface_mesh", "interrogation", "flattening", "offsets", "splines_more",
                  "subdivision", "knot_removal")

#: Modules of a section that has more than one: the surfaces of 7.4.3.
PART_MODULES = ("bezier_surface",)

_LAZY = set(SECTION_MODULES) | set(BEYOND_MODULES) | set(PART_MODULES) | {"plotting", "widgets",
                                                                          "grading"}

__all__ = sorted(_LAZY) + ["__version__"]


def __getattr__(name):
    if name in _LAZY:
        module = importlib.import_module(f"{__name__}.{name}")
        globals()[name] = module
        return module
    raise AttributeError(f"module 'course' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | _LAZY)
