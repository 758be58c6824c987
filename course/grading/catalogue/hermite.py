"""Items of ``03-hermite.ipynb`` (section 7.3.2, eq. 7.3-7.10)."""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("03-hermite")

NOTEBOOK.value(
    "hermite-matrix", 2,
    expected=lambda: course.hermite.hermite_matrix(),
    forbidden=["course.hermite:hermite_matrix"],
    hint="Invert the boundary matrix of eq. 7.8",
    covers=("7.8.5", "7.0.1"),
)

NOTEBOOK.expression(
    "hermite-blending", 2,
    expected=lambda: course.hermite.hermite_blending(),
    forbidden=["course.hermite:hermite_blending", "course.hermite:hermite_matrix"],
    hint="Multiply the row [λ³, λ², λ, 1] by M_H (eq. 7.10)",
    covers=("7.8.5", "7.8.3"),
)


def _segment_reference(p0, p1, t0, t1, lam):
    spline = course.hermite.HermiteSpline(np.array([p0, p1]), np.array([t0, t1]))
    return spline(lam)


def _segment_cases(rng):
    unit = ([0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [1.0, 0.0])
    cases = [case(*unit, 0.0), case(*unit, 1.0), case([0.0, 0.0], [1.0, 1.0], [1.0, 0.0],
                                                       [0.0, 1.0], 0.5)]
    for dim in (2, 3, 3):
        p0, p1, t0, t1 = rng.uniform(-3, 3, size=(4, dim))
        cases.append(case(p0, p1, t0, t1, float(rng.uniform(0, 1))))
    return cases


NOTEBOOK.function(
    "hermite-segment", 3, name="hermite_segment",
    reference=_segment_reference, cases=_segment_cases,
    forbidden=["course.hermite:HermiteSpline", "course.hermite:hermite_blending"],
    covers=("7.8.5", "7.0.1"),
)


def _tangent_cases(rng):
    cases = [case(np.array([[0.0, 0.0], [2.0, 1.0]])),
             case(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])),
             case(np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, 2.0, 1.0],
                            [4.0, 0.0, 1.0]]))]
    for n_points, dim in ((5, 2), (8, 3)):
        cases.append(case(rng.uniform(-5, 5, size=(n_points, dim))))
    return cases


NOTEBOOK.function(
    "hermite-catmull-rom", 2, name="catmull_rom_tangents",
    reference=lambda points: course.hermite.cardinal_tangents(points),
    cases=_tangent_cases,
    forbidden=["course.hermite:cardinal_tangents", "course.hermite:catmull_rom"],
    hint="Interior points use half the chord between their neighbours; the ends use "
         "their one neighbour",
    covers=("7.8.5",),
)

LOCAL_OPTIONS = ("only segment 2", "segments 1 and 2 only", "segments 1, 2 and 3",
                 "every segment")

NOTEBOOK.choice(
    "hermite-local-control", 1, answer="segments 1 and 2 only", options=LOCAL_OPTIONS,
    hint="Which segments have P_2 as one of their two end points?",
    covers=("7.8.5",),
)

CONTINUITY_OPTIONS = ("C0 only", "C1, and in general not C2", "C2")

NOTEBOOK.choice(
    "hermite-continuity", 1, answer="C1, and in general not C2",
    options=CONTINUITY_OPTIONS,
    hint="Neighbouring segments share a point and a tangent; what do they not share?",
    covers=("7.8.5",),
)

NOTEBOOK.manual("hermite-explain", 3, covers=("7.8.5", "7.0.1"))
