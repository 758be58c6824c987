"""Fractals (section 7.6): an example of every type of 7.6.1, generated, measured and fast.

Section 7.6 says that natural objects need *procedures*, not equations, and names two
properties: self-similarity (a part looks like the whole) and infinite detail (zooming in never
runs out of structure). Section 7.6.1 names the types, and this package builds each one:

=============================  ===============================================================
type (7.6.1)                   generators
=============================  ===============================================================
self-similar                   :func:`koch_curve`, :func:`koch_snowflake`,
                               :func:`sierpinski_triangle`, :func:`chaos_game`,
                               :func:`cantor_set`
statistically self-similar     :func:`midpoint_displacement`, :func:`fractal_tree`
self-affine                    :func:`ifs`, :data:`BARNSLEY_FERN`, :func:`barnsley_fern`
statistically self-affine      :func:`diamond_square`, :func:`fractional_brownian_motion`
invariant, self-squaring       :func:`julia` (and :func:`mandelbrot`, the set of parameters c
                               of the same maps, which is not itself invariant)
invariant, self-inverse        :func:`invert_in_circle`, :func:`invert_circles`,
                               :func:`apollonian_gasket`
=============================  ===============================================================

Measuring: :func:`similarity_dimension` and :func:`box_counting_dimension`.

Conventions
-----------
* Pure NumPy; points are rows, shape (m, 2). Each level of a recursive construction is one
  vectorised step, never a Python loop over the pieces.
* Every random construction takes ``seed`` and draws from ``numpy.random.default_rng(seed)``:
  the same seed gives the same fractal.
* Every generator computes the size of its result first and refuses, with a ValueError that
  states that size, a request needing more than ``max_bytes`` (default
  :data:`MEMORY_BUDGET`, which may be changed).
"""

import sys as _sys
import types as _types

from course.fractals import _checks


class _FractalsPackage(_types.ModuleType):
    """``course.fractals`` itself, so that its ``MEMORY_BUDGET`` is the one the checks read."""

    @property
    def MEMORY_BUDGET(self):
        """Default memory budget of every generator, in bytes (512 MiB).

        A call that would need more raises ValueError; pass ``max_bytes=`` to one call, or
        set this attribute, to change it. It lives in ``course.fractals._checks``, which
        every generator consults, so the package never has to be imported back.
        """
        return _checks.MEMORY_BUDGET

    @MEMORY_BUDGET.setter
    def MEMORY_BUDGET(self, value):
        _checks.MEMORY_BUDGET = value


_sys.modules[__name__].__class__ = _FractalsPackage

from course.fractals.dimension import (  # noqa: E402
    BoxCounting,
    box_counting_dimension,
    similarity_dimension,
)
from course.fractals.escape_time import julia, mandelbrot, pixel_coordinates  # noqa: E402
from course.fractals.self_affine import (  # noqa: E402
    BARNSLEY_FERN,
    IteratedFunctionSystem,
    barnsley_fern,
    check_ifs,
    ifs,
)
from course.fractals.self_inverse import (  # noqa: E402
    apollonian_gasket,
    apollonian_generators,
    invert_circles,
    invert_in_circle,
)
from course.fractals.self_similar import (  # noqa: E402
    cantor_set,
    chaos_game,
    koch_curve,
    koch_snowflake,
    sierpinski_triangle,
)
from course.fractals.statistical import (  # noqa: E402
    diamond_square,
    fractal_tree,
    fractional_brownian_motion,
    midpoint_displacement,
)

__all__ = [
    "MEMORY_BUDGET",
    "BARNSLEY_FERN",
    "BoxCounting",
    "IteratedFunctionSystem",
    "apollonian_gasket",
    "apollonian_generators",
    "barnsley_fern",
    "box_counting_dimension",
    "cantor_set",
    "chaos_game",
    "check_ifs",
    "diamond_square",
    "fractal_tree",
    "fractional_brownian_motion",
    "ifs",
    "invert_circles",
    "invert_in_circle",
    "julia",
    "koch_curve",
    "koch_snowflake",
    "mandelbrot",
    "midpoint_displacement",
    "pixel_coordinates",
    "sierpinski_triangle",
    "similarity_dimension",
]
