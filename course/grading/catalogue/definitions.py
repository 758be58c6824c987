"""Items of ``01-definitions.ipynb`` (sections 7.2, 7.2.1: splines and their vocabulary)."""

import numpy as np

import course
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, filed_as, includes, item_of, lacks, teach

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
        "Go through the derivatives in turn: a gap is a jump in the position, a kink a jump"
        " in the first derivative, a sudden change of bending a jump in the second; which "
        "of these does the strict definition of 7.2 rule out, and would cubic pieces that "
        "also agree in the third derivative still be different cubics?",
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
         "natural cubic spline through three named points: two cubics, $C^2$ at the middle "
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
        "Add each family up as polynomials and evaluate at λ = 1/4: for the Bernstein "
        "polynomials use the binomial theorem on ((1-λ) + λ)^n; for the Hermite functions "
        "add the four cubics of eq. 7.10; for the B-spline functions sum your values on a "
        "clamped knot vector at a point of the domain",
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
         "weighted sum $f(\\lambda) = \\sum_i a_i \\psi_i(\\lambda)$, the weights being "
         "control points (or "
         "tangents)"),
        ("examples", 1,
         "names the blending functions of two families correctly (Bernstein polynomials, "
         "the Hermite cubics of eq. 7.10, the B-spline functions of eq. 7.17)"),
    ],
    covers=("7.8.3",),
)


def _lengths(points, closed=False, squared=False, chord=False):
    p = np.asarray(points, dtype=float)
    if chord:
        return float(np.linalg.norm(p[-1] - p[0]))
    if closed:
        p = np.vstack([p, p[:1]])
    legs = np.linalg.norm(np.diff(p, axis=0), axis=1)
    return float((legs**2).sum() if squared else legs.sum())


teach(item_of(NOTEBOOK, "definitions-spline-continuity"),
      Misconception("cubic pieces that also agree in the third derivative are one and the same"
                    " cubic: a spline asks for continuity up to the second derivative only",
                    when=includes(CONTINUITY_OPTIONS[3])),
      Misconception("pieces that are joined share their end point: the position is the first "
                    "thing that is continuous",
                    when=lacks(CONTINUITY_OPTIONS[0])),
      Misconception("the strict spline of 7.2 also keeps the second derivative continuous: no "
                    "jump in the bending where two pieces meet",
                    when=lacks(CONTINUITY_OPTIONS[2])),
      Misconception("a corner where two pieces meet is a jump in the first derivative, which a "
                    "spline does not allow",
                    when=lacks(CONTINUITY_OPTIONS[1])))

teach(item_of(NOTEBOOK, "definitions-control-graph"),
      Misconception("the control graph is open: it does not join P_n back to P_0",
                    model=lambda points: _lengths(points, closed=True)),
      Misconception("each leg counts with its length |P_{k+1} - P_k|, not the square of it",
                    model=lambda points: _lengths(points, squared=True)),
      Misconception("that is the chord from P_0 to P_n: the control graph goes through every "
                    "control point in order, leg by leg",
                    model=lambda points: _lengths(points, chord=True)))


def _weights(lam, binomial=True, count=4):
    from math import comb

    return np.array([(comb(3, i) if binomial else 1) * lam**i * (1 - lam) ** (3 - i)
                     for i in range(count)])


teach(item_of(NOTEBOOK, "definitions-blending-weights"),
      Misconception("λ and 1-λ are exchanged: B_{i,3}(λ) = C(3, i) λ^i (1-λ)^(3-i), so P_0's "
                    "weight has (1-λ)³",
                    model=lambda: _weights(0.75)),
      Misconception("the binomials C(3, i) of eq. 7.13 are missing: without them the weights "
                    "do not add up to 1",
                    model=lambda: _weights(0.25, binomial=False)),
      Misconception("a cubic Bézier curve has four control points, i = 0 ... 3: the degree is "
                    "one less than the number of points, and each point gets a weight",
                    when=lambda got: np.ndim(got) == 1 and len(got) == 3))

teach(item_of(NOTEBOOK, "definitions-blending-partition"),
      Misconception("H_2 and H_3 weight the tangents, not points: the four Hermite functions "
                    "do not add up to 1",
                    when=includes(PARTITION_OPTIONS[1])),
      Misconception("the monomials 1, λ, λ², λ³ add up to more than 1 for every λ > 0",
                    when=includes(PARTITION_OPTIONS[3])),
      Misconception("the B-spline functions of eq. 7.17 add up to 1 everywhere on the domain "
                    "(with half-open spans), just as the Bernstein polynomials do",
                    when=lacks(PARTITION_OPTIONS[2])),
      Misconception("Σ B_{i,n}(λ) = ((1-λ) + λ)^n = 1 by the binomial theorem",
                    when=lacks(PARTITION_OPTIONS[0])))
