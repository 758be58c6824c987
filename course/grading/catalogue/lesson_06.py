"""Graded tries of lesson ``06-bezier-surfaces`` (section 7.4.3, eq. 7.15).

The student writes the table of tensor-product weights, a point of a patch by the double
sum, and the test that two patches meet without a gap or a crease.
"""

import math

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("06-bezier-surfaces", kind="lesson")


def _row(n, t):
    return np.array([math.comb(n, i) * t**i * (1 - t) ** (n - i) for i in range(n + 1)])


def _weight_cases(rng):
    cases = [case(1, 1, 0.0, 0.0), case(1, 1, 0.5, 0.5), case(2, 3, 0.3, 0.8),
             case(3, 3, 1.0, 0.25)]
    cases.append(case(4, 2, float(rng.uniform(0, 1)), float(rng.uniform(0, 1))))
    return cases


LIBRARY = ["course.bezier_surface:BezierSurface", "course.bezier:BezierCurve",
           "course.bezier:bernstein"]

NOTEBOOK.function(
    "lesson06-weights", 2, name="tensor_weights",
    reference=lambda m, n, lam, gam: np.outer(_row(m, lam), _row(n, gam)),
    cases=_weight_cases, forbidden=LIBRARY,
    hint="Entry [i, j] is B_(i,m)(lam) times B_(j,n)(gam): an outer product of two rows",
    covers=("7.8.7",),
)


def _patch_cases(rng):
    u, v = np.meshgrid(np.linspace(0, 3, 4), np.linspace(0, 3, 4), indexing="ij")
    heights = np.array([[0.0, 0.5, 0.5, 0.0], [0.5, 2.5, 1.5, 0.5],
                        [0.5, 1.0, 2.5, 0.5], [0.0, 0.5, 0.5, 0.0]])
    H = np.stack([u, v, heights], axis=-1)
    cases = [case(H, 0.0, 0.0), case(H, 1.0, 0.0), case(H, 0.3, 0.8),
             case(H[:2, :2], 0.5, 0.5)]
    cases.append(case(rng.uniform(-2, 2, (3, 5, 3)), float(rng.uniform(0, 1)),
                      float(rng.uniform(0, 1))))
    return cases


NOTEBOOK.function(
    "lesson06-patch-point", 3, name="patch_point",
    reference=lambda grid, lam, gam: course.bezier_surface.BezierSurface(grid)(lam, gam),
    cases=_patch_cases, forbidden=LIBRARY,
    hint="Eq. 7.15: sum P_(i,j) B_(i,m)(lam) B_(j,n)(gam) over the whole grid",
    covers=("7.8.7",),
)


def _seam(grid_a, grid_b):
    a, b = np.asarray(grid_a, float), np.asarray(grid_b, float)
    return bool(np.allclose(a[:, -1], b[:, 0])
                and np.allclose(a[:, -1] - a[:, -2], b[:, 1] - b[:, 0]))


def _seam_cases(rng):
    a = rng.uniform(-2, 2, (4, 4, 3))
    b = rng.uniform(-2, 2, (4, 4, 3))
    b[:, 0] = a[:, -1]                                     # shared column: no gap
    smooth = b.copy()
    smooth[:, 1] = 2 * a[:, -1] - a[:, -2]                 # legs in line: no crease
    kinked = smooth.copy()
    kinked[2, 1] += [0.0, 0.0, 0.5]
    return [case(a, smooth), case(a, b), case(a, kinked), case(a, rng.uniform(-2, 2, (4, 4, 3)))]


NOTEBOOK.function(
    "lesson06-seam", 2, name="smooth_seam",
    reference=_seam, cases=_seam_cases, forbidden=LIBRARY,
    hint="No gap: the last column of one grid is the first of the other. No crease: on each "
         "row the legs across the seam are equal",
    covers=("7.8.7",),
)
