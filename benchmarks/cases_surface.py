"""Benchmarks of the surfaces beyond the chapter: B-spline surface grids against SciPy's
``NdBSpline``, and the tessellation of an exact torus.

Targets (the surfaces issue):

* a bicubic B-spline surface (10 x 10 control points, 3-D, clamped uniform knots) on a
  1000 x 1000 grid of (u, v) takes at most 0.7 times ``NdBSpline`` on the same knots and
  control points, given the 10^6 pairs as one (10^6, 2) array (its only input form);
* a NURBS torus tessellated to tol = 1e-3 (chord height at most 1e-3 of its size) takes
  under 0.5 s, normals included.

Scattered (u, v) pairs have no target; their row shows what the pairwise path costs.
"""

import numpy as np

from benchmarks.harness import Case, power_of_ten


def cases(quick):
    """Return the surface cases; ``quick`` shrinks them to CI size."""
    from scipy.interpolate import NdBSpline

    from course.bspline_surface import BSplineSurface
    from course.quadrics import torus
    from course.surface_mesh import tessellate

    n_grid = 100 if quick else 1000
    points = np.random.default_rng(28).standard_normal((10, 10, 3))
    surface = BSplineSurface(points, 4, 4)
    knots = (np.asarray(surface.knots_u), np.asarray(surface.knots_v))
    reference = NdBSpline(knots, points, (3, 3))
    u = np.linspace(*surface.domain[0], n_grid)
    v = np.linspace(*surface.domain[1], n_grid)
    pairs = np.stack(np.meshgrid(u, v, indexing="ij"), axis=-1).reshape(-1, 2)
    result = [Case(
        name=f"B-spline surface bicubic, 10x10 ctrl, 3D, {n_grid}x{n_grid} grid "
             f"({power_of_ten(n_grid * n_grid)} points)",
        course=lambda: surface(u, v, grid=True),
        reference=lambda: reference(pairs),
        reference_name="scipy NdBSpline.__call__",
        target=0.7,
        note="the reference is given the grid as pairs, built outside the timing",
    )]
    scattered = np.random.default_rng(29).uniform(0.0, 7.0, (n_grid * 100, 2))
    result.append(Case(
        name=f"B-spline surface bicubic, 10x10 ctrl, 3D, {power_of_ten(n_grid * 100)} "
             "scattered (u, v) pairs",
        course=lambda: surface(scattered[:, 0], scattered[:, 1]),
        reference=lambda: reference(scattered),
        reference_name="scipy NdBSpline.__call__",
        note="no target in the issue; shown so the pairwise path is measured too",
    ))
    ring = torus([0.0, 0.0, 0.0], 3.0, 1.0)
    tol = 1e-2 if quick else 1e-3
    result.append(Case(
        name=f"surface mesh: tessellate NURBS torus, tol={tol:g}, with normals",
        course=lambda: tessellate(ring, tol),
        target_seconds=0.5,
    ))
    return result
