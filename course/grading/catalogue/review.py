"""Items of ``08-review.ipynb``: questions that join the sections of the chapter."""

import numpy as np

import course
from course.grading.items import Notebook, case
from course.grading.misconceptions import (
    Misconception,
    entry,
    filed_as,
    includes,
    item_of,
    lacks,
    teach,
)

NOTEBOOK = Notebook("08-review")


def _hermite_to_bezier(p0, p1, t0, t1):
    # One cubic in two bases: [λ³ λ² λ 1] M_B B = [λ³ λ² λ 1] M_H G,
    # so B = M_B⁻¹ M_H G.
    import sympy

    m_b = sympy.Matrix(course.bezier.bezier_matrix(3))
    m_h = sympy.Matrix(course.hermite.hermite_matrix())
    change = np.array((m_b.inv() * m_h).tolist(), dtype=float)
    return change @ np.array([p0, p1, t0, t1], dtype=float)


def _conversion_cases(rng):
    cases = [case([0.0, 0.0], [3.0, 0.0], [3.0, 0.0], [3.0, 0.0]),
             case([0.0, 0.0], [1.0, 0.0], [0.0, 3.0], [0.0, -3.0]),
             case([0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])]
    for dim in (2, 3, 3):
        p0, p1, t0, t1 = rng.uniform(-3, 3, size=(4, dim))
        cases.append(case(p0, p1, t0, t1))
    return cases


NOTEBOOK.function(
    "review-hermite-to-bezier", 3,
    name="hermite_to_bezier",
    reference=_hermite_to_bezier,
    cases=_conversion_cases,
    forbidden=["course.hermite:HermiteSpline"],
    hints=[
        "One cubic, two descriptions: match the end points and the end tangents",
        "The end points are shared; the end tangents of a cubic Bézier curve are a multiple "
        "of its first and last legs (7.4.2): write them down and solve for the two inner "
        "control points",
    ],
    covers=("7.8.5", "7.8.6", "7.0.1", "7.0.3"),
)

CONTINUITY = ("C0", "C1", "C2")

NOTEBOOK.choice(
    "review-continuity", 2,
    answer={"natural spline": "C2", "Hermite spline with given tangents": "C1",
            "cubic B-spline with simple knots": "C2",
            "two cubic Bézier curves joined end to start": "C0"},
    options=CONTINUITY,
    hints=[
        "Ask what neighbouring pieces are made to share",
        "For each family, list the conditions at a joint: which derivatives are made equal "
        "by the construction (7.3.1, 7.3.2, 7.5.2), and what does joining two curves end "
        "to start guarantee by itself?",
    ],
    covers=("7.8.4", "7.8.5", "7.8.6", "7.8.8"),
)

FAMILIES = ("natural spline", "Hermite spline", "Bézier curve", "B-spline curve")

NOTEBOOK.choice(
    "review-local-control", 1,
    answer={"Hermite spline", "B-spline curve"},
    options=FAMILIES,
    hints=[
        "Which families let you move one point without changing the whole curve?",
        "Move one point and ask what changes: a system solved for all segments at once, "
        "segments fixed by their own end data, blending functions non-zero on the whole "
        "parameter range, or on a few knot spans only?",
    ],
    covers=("7.0.1", "7.0.2", "7.0.4"),
)


def _degrees():
    points = np.zeros((6, 2))
    natural = course.natural.NaturalSpline(points + np.arange(6)[:, None])
    return (course.bezier.BezierCurve(points).degree, natural.coefficients.shape[1] - 1,
            course.bspline.BSplineCurve(points, order=3).degree)


NOTEBOOK.value(
    "review-degrees", 2,
    expected=_degrees,
    hints=[
        "Degree is the highest power of λ in one piece",
        "Count with care: how does a Bézier curve's degree follow from its number of "
        "control points, what is the degree of each piece of a natural spline (eq. 7.1), "
        "and how are a B-spline's order and degree related?",
    ],
    covers=("7.0.3", "7.0.4", "7.8.6", "7.8.8"),
)

NOTEBOOK.choice(
    "review-blending-match", 2,
    answer={"nCi λ^i (1-λ)^(n-i)": "Bézier curve",
            "2λ³ - 3λ² + 1": "Hermite spline",
            "the Cox-de Boor recursion": "B-spline curve",
            "a 4n x 4n linear system fixes the coefficients": "natural spline"},
    options=FAMILIES,
    hints=[
        "Recognise each formula or procedure from the section that introduces it",
        "Evaluate the two formulas at λ = 0 and λ = 1, and ask which family needs knots and "
        "which solves one system for every segment at once",
    ],
    covers=("7.8.3", "7.0.1", "7.0.2"),
)

NOTEBOOK.manual(
    "review-compare", 3,
    rubric=[
        ("choice", 1,
         "when to choose each: interpolating curves for points that must be hit, "
         "approximating curves for handles that shape a design"),
        ("examples", 1,
         "one interpolating and one approximating family of the chapter, correctly "
         "described"),
        ("smoothness-and-control", 1,
         "compares smoothness ($C^2$ natural, $C^1$ Hermite, $C^{d-2}$ B-spline) and local "
         "control (natural and Bézier: none; Hermite and B-spline: yes)"),
    ],
    covers=("7.0.1", "7.0.2", "7.8.2"),
)


def _to_bezier_model(mistake):
    def convert(p0, p1, t0, t1):
        p0, p1, t0, t1 = (np.asarray(v, dtype=float) for v in (p0, p1, t0, t1))
        if mistake == "geometry":
            return np.array([p0, p1, t0, t1])
        if mistake == "no-third":
            return np.array([p0, p0 + t0, p1 - t1, p1])
        return np.array([p0, p0 + t0 / 3, p1 + t1 / 3, p1])
    return convert


teach(item_of(NOTEBOOK, "review-hermite-to-bezier"),
      Misconception("the tangents were added as they are: a cubic Bézier curve's end tangent "
                    "is 3 times its end leg, so each leg is a third of the tangent",
                    model=_to_bezier_model("no-third")),
      Misconception("the last inner point is on the wrong side: the tangent at the end points "
                    "from P_2 to P_3, so P_2 lies behind p1, against t1",
                    model=_to_bezier_model("sign")),
      Misconception("that is the Hermite geometry vector (p0, p1, t0, t1) itself: Bézier "
                    "control points are points, and the tangents become legs",
                    model=_to_bezier_model("geometry")))

teach(item_of(NOTEBOOK, "review-continuity"),
      Misconception("a cubic B-spline (order 4) is C^{d-2} at a simple knot: two derivatives "
                    "are continuous",
                    when=lambda got: not filed_as("cubic B-spline with simple knots", "C2")(got)
                    and isinstance(got, dict)),
      Misconception("a Hermite spline shares the given tangent at a joint, but nothing makes "
                    "the second derivatives of two neighbouring segments equal",
                    when=filed_as("Hermite spline with given tangents", "C2")),
      Misconception("joined end to start, two Bézier curves share the point only: C1 needs the"
                    " legs at the join to be equal and in line",
                    when=lambda got: filed_as("two cubic Bézier curves joined end to start",
                                              "C1")(got)
                    or filed_as("two cubic Bézier curves joined end to start", "C2")(got)),
      Misconception("the natural spline's conditions make the first and the second derivative "
                    "equal at every interior point",
                    when=lambda got: not filed_as("natural spline", "C2")(got)
                    and isinstance(got, dict)))

teach(item_of(NOTEBOOK, "review-local-control"),
      Misconception("every Bernstein polynomial is non-zero on the whole of 0 < λ < 1: moving "
                    "one point of a Bézier curve moves all of it",
                    when=includes("Bézier curve")),
      Misconception("the natural spline solves one system for all segments: moving one point "
                    "changes every segment",
                    when=includes("natural spline")),
      Misconception("a Hermite segment depends only on its own two end points and tangents: "
                    "moving a point changes the two segments that meet there",
                    when=lacks("Hermite spline")),
      Misconception("a B-spline blending function is non-zero on d knot spans only: that is "
                    "local control",
                    when=lacks("B-spline curve")))

teach(item_of(NOTEBOOK, "review-degrees"),
      Misconception("a Bézier curve's degree is one less than the number of its control points",
                    when=entry(0, lambda v: v == 6)),
      Misconception("order d means degree d-1: the order counts the coefficients of a piece, "
                    "the degree its highest power",
                    when=entry(2, lambda v: v == 3)),
      Misconception("a cubic has four coefficients but degree 3: the natural spline's pieces "
                    "are cubics (eq. 7.1)",
                    when=entry(1, lambda v: v == 4)))

teach(item_of(NOTEBOOK, "review-blending-match"),
      Misconception("nCi λ^i (1-λ)^(n-i) is a Bernstein polynomial (eq. 7.12): which family "
                    "blends its points with those?",
                    when=lambda got: isinstance(got, dict) and not filed_as(
                        "nCi λ^i (1-λ)^(n-i)", "Bézier curve")(got)),
      Misconception("2λ³ - 3λ² + 1 is 1 at λ = 0, 0 at λ = 1, with zero slope at both: the "
                    "weight of a segment's start point when the segment is given by its end "
                    "points and tangents",
                    when=lambda got: isinstance(got, dict) and not filed_as(
                        "2λ³ - 3λ² + 1", "Hermite spline")(got)),
      Misconception("the Cox-de Boor recursion (eq. 7.17) builds its functions over a knot "
                    "vector: which family has knots?",
                    when=lambda got: isinstance(got, dict) and not filed_as(
                        "the Cox-de Boor recursion", "B-spline curve")(got)),
      Misconception("a 4n x 4n system fixes the coefficients of every segment at once: which "
                    "family has no local control for that reason?",
                    when=lambda got: isinstance(got, dict) and not filed_as(
                        "a 4n x 4n linear system fixes the coefficients",
                        "natural spline")(got)))
