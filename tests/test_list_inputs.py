"""Lists, tuples and arrays are the same input: every public function of the mathematics
that takes knots, points, weights or parameters gives the same answer for each.

The functions come from the modules themselves (their ``__all__``, or else every public
name they define), so a new public function fails :func:`test_every_public_function_is_covered`
until it has a case here or a reason in ``EXCLUDED``. Each case gives the arguments as
NumPy arrays; the test passes every array argument as a nested list and as a nested tuple
instead (the same numbers: ``tolist`` keeps each float) and compares the results exactly,
so a silent wrong answer (``np.count_nonzero(list == x)`` compares the list object, not its
elements) shows as a difference.
"""

import dataclasses
import importlib

import numpy as np
import pytest

import course
from course.curve import Curve
from course.surface import Surface

#: The mathematics: the chapter's sections and what lies beyond them on the same curves.
#: (plotting, widgets and grading take axes, widgets and notebooks; the arrays they are
#: given reach the functions below.)
MODULES = [*course.SECTION_MODULES, *course.BEYOND_MODULES, "bezier_surface", "hull"]

#: Public names that take no knots, points, weights or parameters (only integers,
#: scalars, curves, strings or nothing), or are result records.
EXCLUDED = {
    # Result records, built by the functions that return them.
    "natural.NaturalSplineEquations", "fractals.BoxCounting", "continuity.Continuity",
    # Integers, scalars or nothing.
    "hermite.hermite_blending", "hermite.hermite_boundary_matrix", "hermite.hermite_matrix",
    "bezier.bernstein", "bezier.bernstein_recursive", "bezier.bezier_matrix",
    "bspline.knot_vector", "bspline.span_basis_coefficients", "bspline.span_basis_evaluator",
    "fractals.apollonian_gasket", "fractals.apollonian_generators", "fractals.barnsley_fern",
    "fractals.cantor_set", "fractals.diamond_square", "fractals.fractal_tree",
    "fractals.fractional_brownian_motion", "fractals.koch_snowflake",
    "fractals.midpoint_displacement", "fractals.sierpinski_triangle",
    "fractals.similarity_dimension", "nurbs.circular_arc_symbolic",
    "fitting.example_coastline", "intersections.power_to_bernstein",
    # Curves (and scalar parameters) only: their arrays are the curves' own.
    "curve.DerivativeCurve", "geometry.arc_length", "geometry.arc_length_parameters",
    "continuity.continuity", "continuity.join_continuity",
    "intersections.intersections", "intersections.self_intersections",
    "intersections.bezier_pieces", "intersections.rational_bezier_pieces",
    "quadrics.revolve", "surface_mesh.surface_size", "surface_mesh.tessellate",
    "surface_mesh.to_obj", "surface.DerivativeSurface",
    # Functions of functions (a curve built from points) and point counts.
    "linear_maps.construction_matrices", "linear_maps.curve_matrices",
    "linear_maps.curve_matrix", "linear_maps.linear_map",
    # The bare surface base, a result record and an exception.
    "surface.Surface", "surface_mesh.Mesh", "linear_maps.LinearityError",
    # The primer's tools on curves and scalars only.
    "interrogation.bounding_box", "interrogation.classify_cubic", "interrogation.extrema",
    "interrogation.inflections", "interrogation.y_given_x", "interrogation.canonical_regions",
    "interrogation.derive_cusp_curve",
    "flattening.flatten", "flattening.uniform_segments", "offsets.offset",
    "splines_more.arc_cubic_error", "knot_removal.normalize_knots",
    "knot_removal.reduce_degree", "bspline_algorithms.remove_knot",
    # Data, not functions.
    "bezier.MAX_DEGREE", "fractals.MEMORY_BUDGET", "fractals.BARNSLEY_FERN",
}

A = np.array
POINTS = A([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.5], [6.0, 1.0], [7.0, -1.0]])
POINTS3 = np.column_stack([POINTS, np.linspace(0.0, 1.5, len(POINTS))])
KNOTS = A([0.0, 0.0, 0.0, 0.0, 1.0, 2.5, 4.0, 4.0, 4.0, 4.0])  # order 4, six points
REPEATED = A([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], dtype=float)  # a peer's test knots
WEIGHTS = A([1.0, 0.5, 2.0, 1.0, 0.75, 1.0])
LAMS = A([0.0, 0.3, 1.7, 2.5, 4.0])
GRID = np.stack([POINTS[:4], POINTS[:4] + [0.5, 1.0], POINTS[:4] + [1.0, -0.5]])
GRID3 = np.concatenate([GRID, np.ones(GRID.shape[:2] + (1,))], axis=2)
MAPS = A([[[0.5, 0.0, 0.0], [0.0, 0.5, 0.0]], [[0.5, 0.0, 0.5], [0.0, 0.5, 0.0]],
          [[0.5, 0.0, 0.25], [0.0, 0.5, 0.5]]])
THIRDS = A([1 / 3, 1 / 3, 1 / 3])
TANGENTS = A([[1.0, 1.0], [1.0, 0.0], [0.5, -1.0], [1.0, 0.5], [0.0, 1.0], [1.0, -1.0]])


def _cubic():
    from course.bezier import BezierCurve

    return BezierCurve(POINTS[:4])


def _bspline():
    from course.bspline import BSplineCurve

    return BSplineCurve(POINTS, order=4, knots=KNOTS)


def _collocation():
    from course.fitting import collocation

    params = np.linspace(0.0, 4.0, 6)
    return collocation(4, KNOTS, params)


def _cases():
    """``name -> (args, kwargs)``; array arguments are NumPy arrays (converted by the test)."""
    first, values = _collocation()
    data = np.linspace(0.0, 4.0, 9)
    from course.fitting import collocation
    f9, v9 = collocation(4, KNOTS, data)
    return {
        "natural.natural_spline_equations": ((3,), {"knots": A([0.0, 1.0, 3.0, 4.0])}),
        "natural.solve_natural_spline_symbolically": ((A([0.0, 1.0, 4.0, 2.0]),),
                                                      {"knots": A([0.0, 1.0, 2.5, 3.0])}),
        "natural.NaturalSpline": ((POINTS,), {"parametrization": "chord"}),
        "hermite.HermiteSpline": ((POINTS, TANGENTS), {"knots": A([0.0, 0.5, 2.0, 2.5, 4.0, 5.0]),
                                                       "incoming": TANGENTS[::-1]}),
        "hermite.cardinal_tangents": ((POINTS,), {"tension": 0.25}),
        "hermite.catmull_rom": ((POINTS,), {"alpha": 0.5}),
        "hermite.catmull_rom_knots": ((POINTS,), {"alpha": 1.0}),
        "hermite.kochanek_bartels": ((POINTS,), {"tension": 0.2, "continuity": -0.3,
                                                 "bias": 0.1}),
        "bezier.BezierCurve": ((POINTS[:4],), {}),
        "intersections.piecewise_from_bezier": ((A([POINTS[:4], POINTS[2:]]), A([0.0, 1.0, 3.0])),
                                                {}),
        "bezier_surface.BezierSurface": ((GRID3,), {}),
        "bspline.cox_de_boor": ((1, 3, A([0.0, 1.0, 2.0, 4.0, 5.0])), {}),
        "bspline.BSplineCurve": ((POINTS,), {"order": 4, "knots": KNOTS}),
        "fractals.IteratedFunctionSystem": ((MAPS, THIRDS), {}),
        "fractals.box_counting_dimension": ((np.random.default_rng(1).random((400, 2)),),
                                            {"scales": A([0.5, 0.25, 0.125])}),
        "fractals.chaos_game": ((50,), {"seed": 3, "vertices": POINTS[:3]}),
        "fractals.check_ifs": ((MAPS, THIRDS), {}),
        "fractals.ifs": ((MAPS, THIRDS, 50), {"seed": 2}),
        "fractals.invert_circles": ((A([[3.0, 0.0, 1.0], [0.0, 4.0, 2.0]]),),
                                    {"center": A([0.5, 0.5]), "radius": 2.0}),
        "fractals.invert_in_circle": ((POINTS[1:],), {"center": A([0.5, 0.5])}),
        "fractals.julia": ((-0.8 + 0.156j,), {"xlim": A([-1.5, 1.5]), "ylim": A([-1.0, 1.0]),
                                             "width": 12, "height": 8, "max_iter": 20}),
        "fractals.koch_curve": ((2,), {"start": A([0.0, 1.0]), "end": A([2.0, 0.5])}),
        "fractals.mandelbrot": ((), {"xlim": A([-2.0, 0.5]), "ylim": A([-1.0, 1.0]),
                                     "width": 12, "height": 8, "max_iter": 20}),
        "fractals.pixel_coordinates": ((A([-2.0, 0.5]), A([-1.0, 1.0]), 5, 4), {}),
        "curve.read_only": ((POINTS,), {}),
        "curve.Curve": ((2, A([0.0, 2.0]), 3), {"control_points": POINTS}),
        "curve.PiecewiseCurve": ((A([0.0, 1.0, 3.0]), A([[[0.0, 0.0], [1.0, 2.0]],
                                                          [[1.0, 2.0], [0.5, -1.0]]])), {}),
        "geometry.closest_point": ((_bspline(), A([3.0, 1.0])), {}),
        "geometry.closest_point_newton_step": ((_bspline(), A([3.0, 1.0]), 1.5), {}),
        "geometry.curvature": ((_bspline(), LAMS), {}),
        "geometry.curvature_vectors": ((_bspline(), LAMS), {}),
        "geometry.frenet_frame": ((course.bspline.BSplineCurve(POINTS3, 4, KNOTS), LAMS), {}),
        "geometry.torsion": ((course.bspline.BSplineCurve(POINTS3, 4, KNOTS), LAMS), {}),
        "geometry.rotation_minimizing_frames": (
            (course.bspline.BSplineCurve(POINTS3, 4, KNOTS), LAMS), {}),
        "bspline_algorithms.check_spline": ((POINTS, 4, KNOTS), {}),
        "bspline_algorithms.find_spans": ((4, KNOTS, LAMS), {}),
        "bspline_algorithms.multiplicity": ((REPEATED, 5.0), {}),
        "bspline_algorithms.blossom": ((POINTS, 4, KNOTS, A([3, 4, 5]),
                                        A([[0.5, 0.5, 0.5], [1.0, 2.0, 2.5], [3.0, 3.5, 4.0]])),
                                       {}),
        "bspline_algorithms.de_boor_levels": ((POINTS, 4, KNOTS, 1.7), {}),
        "bspline_algorithms.de_boor": ((_bspline(), 1.7), {}),
        "bspline_algorithms.insert_knot": ((POINTS, 4, KNOTS, 2.5), {"times": 2}),
        "bspline_algorithms.refine_knots": ((POINTS, 4, KNOTS, A([0.5, 2.5, 3.0])), {}),
        "bspline_algorithms.extract_bezier": ((POINTS, 4, KNOTS), {}),
        "bspline_algorithms.clamp": ((POINTS, 4, np.arange(10.0)), {}),
        "bspline_algorithms.distance_tolerance": ((None, POINTS), {}),
        "bspline_algorithms.elevate_degree": ((POINTS, 4, KNOTS), {}),
        "bspline_algorithms.derive_knot_insertion": ((A([0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0]),
                                                      3, 0.5), {}),
        "nurbs.check_weights": ((WEIGHTS, 6), {}),
        "nurbs.span_power_coefficients": ((POINTS, 4, KNOTS), {}),
        "nurbs.NURBSCurve": ((POINTS, WEIGHTS), {"order": 4, "knots": KNOTS}),
        "nurbs.RationalBezierCurve": ((POINTS[:4], WEIGHTS[:4]), {}),
        "nurbs.circle": ((A([1.0, -0.5]), 2.0), {}),
        "nurbs.arc": ((A([1.0, -0.5]), 2.0, 0.2, 2.0), {}),
        "nurbs.ellipse": ((A([1.0, -0.5]), 2.0, 1.0), {"rotation": 0.3}),
        "nurbs.rational_basis": ((1, 3, A([0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0]),
                                  A([1.0, 0.5, 2.0, 1.0])), {}),
        "fitting.parameters": ((POINTS,), {"kind": "centripetal"}),
        "fitting.averaged_knots": ((np.linspace(0.0, 1.0, 6), 4), {}),
        "fitting.spread_knots": ((np.linspace(0.0, 1.0, 9), 6, 4), {}),
        "fitting.collocation": ((4, KNOTS, LAMS), {}),
        "fitting.solve_banded_collocation": ((first, values, POINTS), {}),
        "fitting.normal_equations": ((f9, v9, np.column_stack([data, np.sin(data)]), 6),
                                     {"weights": np.linspace(1.0, 2.0, 9)}),
        "fitting.solve_banded_spd": ((A([[4.0, 4.0, 4.0], [1.0, 1.0, 0.0]]),
                                      A([[1.0, 0.0], [2.0, 1.0], [3.0, 1.0]])), {}),
        "fitting.interpolate_bspline": ((POINTS,), {"params": np.linspace(0.0, 1.0, 6)}),
        "fitting.fit_bspline": ((np.column_stack([data, np.sin(data)]), 5),
                                {"params": np.linspace(0.0, 1.0, 9),
                                 "weights": np.linspace(1.0, 2.0, 9)}),
        "hull.convex_hull": ((POINTS,), {}),
        "interrogation.canonical_point": ((POINTS[:4],), {}),
        "flattening.chord_error": ((_cubic(), A([0.0, 0.25, 0.6, 1.0])), {}),
        "offsets.offset_points": ((_cubic(), 0.1, A([0.0, 0.3, 0.9])), {}),
        "splines_more.arc_cubic": ((A([1.0, -0.5]), 2.0, 0.2, 2.5), {"tol": 1e-4}),
        "splines_more.bezier_to_catmull_rom": ((POINTS[:4],), {}),
        "splines_more.catmull_rom_to_bezier": ((POINTS,), {}),
        "subdivision.chaikin": ((POINTS, 2), {"closed": True}),
        "subdivision.lane_riesenfeld": ((POINTS, 3, 2), {}),
        "subdivision.limit_bspline": ((POINTS, 3), {"closed": True}),
        "knot_removal.reduce_bezier": ((POINTS[:5],), {}),
        "knot_removal.normalize_knot_vector": ((REPEATED,), {"order": 3}),
        "bspline_algorithms.remove_knot_once": ((POINTS, 4, KNOTS, 2.5), {}),
        "linear_maps.sample_parameters": ((A([0.0, 4.0]), 7), {}),
        "bspline_surface.BSplineSurface": ((GRID3,), {"order_u": 3, "order_v": 2}),
        "bspline_surface.NURBSSurface": ((GRID3, np.linspace(0.5, 2.0, GRID3[..., 0].size)
                                          .reshape(GRID3.shape[:2])),
                                         {"order_u": 3, "order_v": 2}),
        "quadrics.sphere": ((A([1.0, 2.0, 3.0]), 2.0), {}),
        "quadrics.cylinder": ((A([1.0, 2.0, 3.0]), 2.0, 1.5), {}),
        "quadrics.torus": ((A([1.0, 2.0, 3.0]), 2.0, 0.5), {}),
        "surface.check_control_grid": ((GRID3,), {}),
        "surface.check_nu": ((A([1, 0]),), {}),
        "surface.surface_parameters": ((A([0.25, 0.5]), A([0.0, 1.0]), "u"), {}),
        "hull.convex_hull_3d": ((np.concatenate([POINTS3, POINTS3[:2] + [0, 0, 2]]),), {}),
    }


def _public(module_name):
    module = importlib.import_module(f"course.{module_name}")
    names = getattr(module, "__all__", None)
    if names is None:
        names = [name for name, value in vars(module).items() if not name.startswith("_")
                 and getattr(value, "__module__", None) == module.__name__]
    return [f"{module_name}.{name}" for name in names]


def test_every_public_function_is_covered():
    public = {name for module in MODULES for name in _public(module)}
    cases = set(_cases())
    assert not public - cases - EXCLUDED, "public functions with no list/array case"
    assert not (cases | EXCLUDED) - public, "cases for names that are not public"
    assert not cases & EXCLUDED


def _nested(value, kind):
    if isinstance(value, list):
        return kind(_nested(v, kind) for v in value)
    return value


def _convert(value, kind):
    return _nested(value.tolist(), kind) if isinstance(value, np.ndarray) else value


def _same(x, y):
    """Exact equality of two results of any kind the functions return."""
    if type(x) is Curve:  # the base: no evaluation of its own
        assert (x.dim, x.domain, x.degree) == (y.dim, y.domain, y.degree)
        np.testing.assert_array_equal(x.control_points, y.control_points)
    elif isinstance(x, Curve):
        assert type(x) is type(y) and x.domain == y.domain
        lam = np.linspace(*x.domain, 17)
        np.testing.assert_array_equal(x(lam), y(lam))
        for name in ("control_points", "knots", "weights"):
            if getattr(x, name, None) is not None:
                np.testing.assert_array_equal(getattr(x, name), getattr(y, name))
    elif isinstance(x, Surface):
        assert type(x) is type(y) and x.domain == y.domain
        np.testing.assert_array_equal(x.control_points, y.control_points)
        u = np.linspace(*x.domain[0], 5)
        v = np.linspace(*x.domain[1], 4)
        np.testing.assert_array_equal(x(u, v, grid=True), y(u, v, grid=True))
    elif hasattr(x, "control_grid"):
        np.testing.assert_array_equal(x.control_grid, y.control_grid)
        u = np.linspace(0.0, 1.0, 5)
        np.testing.assert_array_equal(x(u, u), y(u, u))
    elif dataclasses.is_dataclass(x):
        for field in dataclasses.fields(x):
            _same(getattr(x, field.name), getattr(y, field.name))
    elif isinstance(x, np.ndarray) or isinstance(y, np.ndarray):
        assert np.shape(x) == np.shape(y)
        np.testing.assert_array_equal(x, y)
    elif isinstance(x, (tuple, list)):
        assert type(x) is type(y) and len(x) == len(y)
        for a, b in zip(x, y):
            _same(a, b)
    elif isinstance(x, dict):
        assert x.keys() == y.keys()
        for key in x:
            _same(x[key], y[key])
    else:
        assert x == y


CASES = sorted(_cases())


@pytest.mark.parametrize("kind", [list, tuple])
@pytest.mark.parametrize("name", CASES)
def test_lists_and_tuples_give_what_arrays_give(name, kind):
    args, kwargs = _cases()[name]
    module, attribute = name.split(".")
    function = getattr(importlib.import_module(f"course.{module}"), attribute)
    expected = function(*args, **kwargs)
    got = function(*[_convert(a, kind) for a in args],
                   **{k: _convert(v, kind) for k, v in kwargs.items()})
    _same(expected, got)


def test_multiplicity_counts_the_knot_in_a_list():
    """A peer's (geomdl's) test value: 2 occurs once in 0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5."""
    from course.bspline_algorithms import multiplicity

    knots = [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5]
    assert [multiplicity(knots, k) for k in (0, 2, 4, 5, 6)] == [3, 1, 2, 3, 0]


@pytest.mark.parametrize("kind", [list, tuple])
def test_curves_take_parameters_as_lists(kind):
    """Evaluating a curve at a list of parameters is evaluating it at the array."""
    from course.nurbs import NURBSCurve

    for curve in (_bspline(), NURBSCurve(POINTS, WEIGHTS, order=4, knots=KNOTS),
                  course.bezier.BezierCurve(POINTS[:4]),
                  course.hermite.HermiteSpline(POINTS[:3], POINTS[1:4])):
        lam = np.linspace(*curve.domain, 7)
        for nu in (0, 1):
            np.testing.assert_array_equal(curve(kind(lam.tolist()), nu), curve(lam, nu))
