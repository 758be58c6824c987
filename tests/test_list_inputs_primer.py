"""Lists, tuples and arrays are the same input, for the primer modules (interrogation,
flattening, offsets, splines_more, subdivision, knot_removal).

Shaped to be folded into tests/test_list_inputs.py: ``PRIMER_CASES`` joins its
``_cases()`` dictionary and ``PRIMER_EXCLUDED`` its ``EXCLUDED`` set. Until then this file
runs the same two checks on these modules: every public name has a case or a reason,
and each case gives exactly the same result when its arrays are passed as nested lists
or tuples.
"""

import importlib

import numpy as np
import pytest

from course.curve import Curve

MODULES = ["interrogation", "flattening", "offsets", "splines_more", "subdivision",
           "knot_removal"]

#: Curves and scalars only (their arrays are the curves' own), or scalars alone.
PRIMER_EXCLUDED = {
    "interrogation.bounding_box", "interrogation.classify_cubic", "interrogation.extrema",
    "interrogation.inflections", "interrogation.y_given_x", "interrogation.canonical_regions",
    "interrogation.derive_cusp_curve",
    "flattening.flatten", "flattening.uniform_segments", "offsets.offset",
    "splines_more.arc_cubic_error", "knot_removal.normalize_knots",
    "knot_removal.reduce_degree", "knot_removal.remove_knot",
}

A = np.array
POINTS = A([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.5], [6.0, 1.0], [7.0, -1.0]])
TANGENTS = A([[1.0, 1.0], [1.0, 0.0], [0.5, -1.0], [1.0, 0.5], [0.0, 1.0], [1.0, -1.0]])


def _cubic():
    from course.bezier import BezierCurve

    return BezierCurve(POINTS[:4])


def primer_cases():
    """``name -> (args, kwargs)``; array arguments are NumPy arrays (converted by the test)."""
    return {
        "interrogation.canonical_point": ((POINTS[:4],), {}),
        "flattening.chord_error": ((_cubic(), A([0.0, 0.25, 0.6, 1.0])), {}),
        "offsets.offset_points": ((_cubic(), 0.1, A([0.0, 0.3, 0.9])), {}),
        "splines_more.arc_cubic": ((A([1.0, -0.5]), 2.0, 0.2, 2.5), {"tol": 1e-4}),
        "splines_more.bezier_to_catmull_rom": ((POINTS[:4],), {}),
        "splines_more.catmull_rom": ((POINTS,), {"alpha": 0.5}),
        "splines_more.catmull_rom_knots": ((POINTS,), {"alpha": 1.0}),
        "splines_more.catmull_rom_to_bezier": ((POINTS,), {}),
        "splines_more.extrapolate": ((_cubic(), A([-0.5, 0.5, 1.5])), {"nu": 1}),
        "splines_more.hermite_spline": ((POINTS, TANGENTS, A([0.0, 0.5, 2.0, 2.5, 4.0, 5.0])),
                                        {}),
        "splines_more.kochanek_bartels": ((POINTS,), {"tension": 0.2, "continuity": -0.3,
                                                      "bias": 0.1}),
        "subdivision.chaikin": ((POINTS, 2), {"closed": True}),
        "subdivision.lane_riesenfeld": ((POINTS, 3, 2), {}),
        "subdivision.limit_bspline": ((POINTS, 3), {"closed": True}),
        "subdivision.periodic_bspline": ((POINTS,), {"order": 3}),
        "knot_removal.reduce_bezier": ((POINTS[:5],), {}),
    }


def _public(module_name):
    module = importlib.import_module(f"course.{module_name}")
    return [f"{module_name}.{name}" for name in module.__all__]


def test_every_public_function_is_covered():
    public = {name for module in MODULES for name in _public(module)}
    cases = set(primer_cases())
    assert not public - cases - PRIMER_EXCLUDED, "public functions with no list/array case"
    assert not (cases | PRIMER_EXCLUDED) - public, "cases for names that are not public"
    assert not cases & PRIMER_EXCLUDED


def _convert(value, kind):
    def nested(v):
        return kind(nested(x) for x in v) if isinstance(v, list) else v
    return nested(value.tolist()) if isinstance(value, np.ndarray) else value


def _same(x, y):
    if isinstance(x, Curve):
        assert type(x) is type(y) and x.domain == y.domain
        lam = np.linspace(*x.domain, 17)
        np.testing.assert_array_equal(x(lam), y(lam))
    elif isinstance(x, tuple):
        assert type(y) is tuple and len(x) == len(y)
        for a, b in zip(x, y, strict=True):
            _same(a, b)
    else:
        assert np.shape(x) == np.shape(y)
        np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("kind", [list, tuple])
@pytest.mark.parametrize("name", sorted(primer_cases()))
def test_lists_and_tuples_give_what_arrays_give(name, kind):
    args, kwargs = primer_cases()[name]
    module, attribute = name.split(".")
    function = getattr(importlib.import_module(f"course.{module}"), attribute)
    expected = function(*args, **kwargs)
    got = function(*[_convert(a, kind) for a in args],
                   **{k: _convert(v, kind) for k, v in kwargs.items()})
    _same(expected, got)
