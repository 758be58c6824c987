"""Items of ``01-definitions.ipynb`` (sections 7.2, 7.2.1: splines and their vocabulary)."""

import numpy as np

import course
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, filed_as, teach

NOTEBOOK = Notebook("01-definitions")

#: Curves the lessons do not sort, each described by how it is built.
CLASSIFY = {"Catmull-Rom spline": "interpolating", "control graph": "interpolating",
            "rational Bézier curve": "approximating", "closed B-spline curve": "approximating"}

teach(NOTEBOOK.choice(
    "definitions-classify-curves", 2,
    answer=CLASSIFY,
    options=("interpolating", "approximating"),
    hints=[
        "Ask of each construction, not of its name: must the curve go through every "
        "control point, whatever the points are?",
        "Follow each one back to a family of the chapter: Catmull-Rom is built of Hermite "
        "segments; the control graph is the polyline of 7.2.1; a rational Bézier curve "
        "weights eq. 7.11; a closed B-spline repeats no knot at all",
    ],
    covers=("7.8.2", "7.0.1", "7.0.2"),
),
    Misconception(
        "a Catmull-Rom spline is a Hermite spline whose tangents are computed from the "
        "neighbouring points: each of its segments still runs from one control point to "
        "the next",
        when=filed_as("Catmull-Rom spline", "approximating")),
    Misconception(
        "the control graph is the polyline joining the control points in their order "
        "(7.2.1): it cannot miss one of them",
        when=filed_as("control graph", "approximating")),
    Misconception(
        "weights pull a rational Bézier curve towards a point but do not put it on the "
        "point: like eq. 7.11 it touches only its two end points",
        when=filed_as("rational Bézier curve", "interpolating")),
    Misconception(
        "closing a B-spline (uniform knots, the first points wrapped around) takes away "
        "even the end points an open-uniform B-spline passes through",
        when=filed_as("closed B-spline curve", "interpolating")),
)

CONTINUITY_OPTIONS = ("the position", "the first derivative", "the second derivative",
                      "the third derivative")

NOTEBOOK.choice(
    "definitions-spline-continuity", 1,
    answer={"the position", "the first derivative", "the second derivative"},
    options=CONTINUITY_OPTIONS,
    hints=[
        "Think of the pieces as one curve: what must hold where two of them meet for there"
        " to be no gap, no kink and no sudden jump in bending?",
        "Three things agree at a joint: the pieces meet (the position, implied by 'joined'"
        " in 7.2) and, in the strict definition of 7.2, the first and the second "
        "derivatives",
    ],
    covers=("7.8.1",),
)

NOTEBOOK.manual(
    "definitions-spline", 2,
    rubric=[
        ("loose-and-strict", 1,
         "gives both senses of 7.2: a smooth curve through given points, and a piecewise "
         "polynomial (usually cubic) whose pieces join with the position and the first and"
         " second derivatives continuous"),
        ("example", 1,
         "gives a concrete spline and says what its pieces are and how they join (e.g. a "
         "natural cubic spline through three named points: two cubics, C² at the middle "
         "point)"),
    ],
    covers=("7.8.1",),
)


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
    "definitions-control-graph", 2,
    name="control_graph_length",
    reference=_polyline_length,
    cases=_graph_cases,
    hints=[
        "The control graph joins consecutive control points only, in their order",
        "Sum the Euclidean lengths |P_{k+1} - P_k| for k = 0 ... n-1 (np.diff along axis "
        "0, then np.linalg.norm of each row); do not close the polygon",
    ],
    covers=("7.8.2",),
)

NOTEBOOK.value(
    "definitions-blending-weights", 2,
    expected=lambda: course.bezier.BezierCurve(np.zeros((4, 2))).basis(0.25),
    forbidden=["course.bezier:BezierCurve", "course.bezier:bernstein"],
    hints=[
        "Each weight is one Bernstein polynomial of degree 3 evaluated at λ = 1/4",
        "B_{i,3}(λ) = C(3, i) λ^i (1-λ)^(3-i) (eq. 7.12, 7.13); the four values add up to "
        "1",
    ],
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
    hints=[
        "Sum each family at a parameter inside its domain and see whether you get 1",
        "Try λ = 1/4: the Hermite functions sum to H_0 + H_1 + H_2 + H_3 = 1 + λ³ - λ² ..."
        " and the monomials to 1 + λ + λ² + λ³; only two families give exactly 1",
    ],
    covers=("7.8.3",),
)

NOTEBOOK.manual(
    "definitions-terms", 2,
    rubric=[
        ("control-point", 0.5,
         "a control point is a point given to steer the shape of a curve"),
        ("interpolating", 0.5,
         "an interpolating curve passes through every control point, with a family of the "
         "chapter as example (natural or Hermite spline)"),
        ("approximating", 0.5,
         "an approximation curve follows the control points without passing through all of"
         " them, with an example (Bézier or B-spline curve)"),
        ("control-graph", 0.5,
         "the control graph is the polyline joining the control points in their order"),
    ],
    covers=("7.8.2", "7.0.1", "7.0.2"),
)
NOTEBOOK.manual(
    "definitions-blending", 2,
    rubric=[
        ("definition", 1,
         "blending functions are fixed functions of the parameter; the curve is their "
         "weighted sum f(λ) = Σ a_i ψ_i(λ), the weights being control points (or "
         "tangents)"),
        ("examples", 1,
         "names the blending functions of two families correctly (Bernstein polynomials, "
         "the Hermite cubics of eq. 7.10, the B-spline functions of eq. 7.17)"),
    ],
    covers=("7.8.3",),
)
