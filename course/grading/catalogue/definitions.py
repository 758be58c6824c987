"""Items of ``01-definitions.ipynb`` (sections 7.2, 7.2.1: splines and their vocabulary)."""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("01-definitions")

NOTEBOOK.choice(
    "definitions-classify-curves", 2,
    answer={"natural spline": "interpolating", "Hermite spline": "interpolating",
            "Bézier curve": "approximating", "B-spline curve": "approximating"},
    options=("interpolating", "approximating"),
    hint="Ask of each family: must the curve go through every control point?",
    covers=("7.8.2", "7.0.1", "7.0.2"),
)

CONTINUITY_OPTIONS = ("the position", "the first derivative", "the second derivative",
                      "the third derivative")

NOTEBOOK.choice(
    "definitions-spline-continuity", 1,
    answer={"the position", "the first derivative", "the second derivative"},
    options=CONTINUITY_OPTIONS,
    hint="Reread the mathematical definition at the start of section 7.2",
    covers=("7.8.1",),
)

NOTEBOOK.manual("definitions-spline", 2, covers=("7.8.1",))


def _polyline_length(points):
    # The control graph (7.2.1) is the polyline P_0 P_1 ... P_n: the sum of its legs.
    return float(np.linalg.norm(np.diff(np.asarray(points, dtype=float), axis=0),
                                axis=1).sum())


def _graph_cases(rng):
    cases = [case(np.array([[0.0, 0.0], [3.0, 4.0]])),           # one leg: 5
             case(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])),  # two legs
             case(np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 2.0], [1.0, 2.0, 2.0]]))]  # repeat
    for n_points, dim in ((4, 2), (6, 3), (9, 3)):
        cases.append(case(rng.uniform(-4, 4, size=(n_points, dim))))
    return cases


NOTEBOOK.function(
    "definitions-control-graph", 2, name="control_graph_length",
    reference=_polyline_length, cases=_graph_cases,
    hint="The control graph joins consecutive control points only",
    covers=("7.8.2",),
)

NOTEBOOK.value(
    "definitions-blending-weights", 2,
    expected=lambda: course.bezier.BezierCurve(np.zeros((4, 2))).basis(0.25),
    forbidden=["course.bezier:BezierCurve", "course.bezier:bernstein"],
    hint="Use eq. 7.12 with n = 3 and the binomial of eq. 7.13",
    covers=("7.8.3",),
)

PARTITION_OPTIONS = ("Bernstein polynomials B_{i,n} (eq. 7.12)",
                     "Hermite blending functions H_0 ... H_3 (eq. 7.10)",
                     "B-spline blending functions B_{i,d} on the domain (eq. 7.17)",
                     "the monomials 1, λ, λ², λ³ (eq. 7.5)")

NOTEBOOK.choice(
    "definitions-blending-partition", 2,
    answer={PARTITION_OPTIONS[0], PARTITION_OPTIONS[2]},
    options=PARTITION_OPTIONS,
    hint="Try λ = 1/4 in each family",
    covers=("7.8.3",),
)

NOTEBOOK.manual("definitions-terms", 2, covers=("7.8.2", "7.0.1", "7.0.2"))
NOTEBOOK.manual("definitions-blending", 2, covers=("7.8.3",))
