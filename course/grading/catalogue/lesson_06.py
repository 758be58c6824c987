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
    """No gap (a shared column) and no crease: on every row the leg that leaves the seam is
    the leg that arrives, times one ratio t > 0 for the whole seam (G1; t = 1 is C1)."""
    a, b = np.asarray(grid_a, float), np.asarray(grid_b, float)
    if not np.allclose(a[:, -1], b[:, 0]):
        return False
    arriving, leaving = a[:, -1] - a[:, -2], b[:, 1] - b[:, 0]
    ratio = np.sum(arriving * leaving) / np.sum(arriving * arriving)
    return bool(ratio > 0 and np.allclose(leaving, ratio * arriving))


def _seam_cases(rng):
    a = rng.uniform(-2, 2, (4, 4, 3))
    b = rng.uniform(-2, 2, (4, 4, 3))
    b[:, 0] = a[:, -1]                                     # shared column: no gap
    smooth = b.copy()
    smooth[:, 1] = 2 * a[:, -1] - a[:, -2]                 # legs in line: no crease
    kinked = smooth.copy()
    kinked[2, 1] += [0.0, 0.0, 0.5]
    shorter, longer, folded = b.copy(), b.copy(), b.copy()
    shorter[:, 1] = a[:, -1] + 0.5 * (a[:, -1] - a[:, -2])  # G1, not C1: still no crease
    longer[:, 1] = a[:, -1] + 2.5 * (a[:, -1] - a[:, -2])
    folded[:, 1] = a[:, -1] - (a[:, -1] - a[:, -2])        # legs in line but turned back
    return [case(a, smooth), case(a, b), case(a, kinked), case(a, rng.uniform(-2, 2, (4, 4, 3))),
            case(a, shorter), case(a, longer), case(a, folded)]


NOTEBOOK.function(
    "lesson06-seam", 2, name="smooth_seam",
    reference=_seam, cases=_seam_cases, forbidden=LIBRARY,
    hints=["No gap: the last column of one grid is the first of the other. No crease: on each "
           "row the leg leaving the seam points the same way as the leg arriving (G1)",
           "Legs in line in one fixed ratio t > 0 for the whole seam: "
           "b[:, 1] - b[:, 0] = t (a[:, -1] - a[:, -2]); equal legs (t = 1) is only the C1 case"],
    covers=("7.8.7",),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson06-weights": """\
import math

def tensor_weights(m, n, lam, gam):
    row = lambda k, t: np.array([math.comb(k, i) * t**i * (1 - t)**(k - i) for i in range(k + 1)])
    return np.outer(row(m, lam), row(n, gam))         # [i, j] = B_i,m(lam) B_j,n(gam)
""",
    "lesson06-patch-point": """\
def patch_point(grid, lam, gam):
    grid = np.asarray(grid, dtype=float)
    m, n = grid.shape[0] - 1, grid.shape[1] - 1
    weights = tensor_weights(m, n, lam, gam)
    return np.einsum("ij,ijk->k", weights, grid)      # eq. 7.15: the double sum
""",
    "lesson06-seam": """\
def smooth_seam(grid_a, grid_b):
    a, b = np.asarray(grid_a, float), np.asarray(grid_b, float)
    if not np.allclose(a[:, -1], b[:, 0]):              # a gap
        return False
    arriving, leaving = a[:, -1] - a[:, -2], b[:, 1] - b[:, 0]
    t = np.sum(arriving * leaving) / np.sum(arriving * arriving)   # best single ratio
    return bool(t > 0 and np.allclose(leaving, t * arriving))      # G1: no crease
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
