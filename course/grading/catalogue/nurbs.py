"""Items of ``10-bspline-algorithms-and-nurbs.ipynb`` (beyond the chapter: de Boor, Boehm's
knot insertion, Bézier extraction, rational curves and the exact arc, fitting data)."""

import math

import numpy as np

import course
import course.bspline_algorithms
import course.fitting
import course.nurbs
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, teach

NOTEBOOK = Notebook("10-bspline-algorithms-and-nurbs")

#: The quadratic B-spline of the knot insertion done by hand.
HAND_POINTS = [[0.0, 0.0], [2.0, 4.0], [6.0, 4.0], [8.0, 0.0]]
HAND_KNOTS = [0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0]
HAND_KNOT = 1.5

_SPLINE_ONLY = ["course.bspline:BSplineCurve", "course.bspline:de_boor",
                "course.bspline_algorithms:de_boor", "course.bspline_algorithms:de_boor_levels",
                "course.bspline_algorithms:blossom", "course.nurbs:NURBSCurve",
                "course.bspline:cox_de_boor"]


def _random_spline(rng, n_points, order, dim=2, clamped=True):
    inner = np.sort(rng.uniform(0.5, 4.5, n_points - order)).round(3)
    if clamped:
        knots = np.concatenate([np.zeros(order), inner, np.full(order, 5.0)])
    else:
        knots = np.concatenate([-np.arange(order - 1, 0, -1.0), [0.0], inner, [5.0],
                                5.0 + np.arange(1.0, order)])
    return rng.uniform(-5, 5, (n_points, dim)).round(3), knots.tolist()


def _rational_de_boor_cases(rng):
    quarter = np.array([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    cases = [case(quarter, [1.0, math.sqrt(0.5), 1.0], 3, [0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 0.5),
             case(np.array(HAND_POINTS), [1.0, 2.0, 0.5, 1.0], 3, HAND_KNOTS, 1.25),
             case(np.array(HAND_POINTS), [1.0, 2.0, 0.5, 1.0], 3, HAND_KNOTS, 1.0),
             case(np.array(HAND_POINTS), [1.0, 1.0, 1.0, 1.0], 3, HAND_KNOTS, 0.5)]
    for order, n_points, dim, clamped in ((2, 5, 2, True), (4, 7, 3, True), (4, 8, 2, False),
                                          (5, 9, 3, True)):
        points, knots = _random_spline(rng, n_points, order, dim, clamped)
        weights = rng.uniform(0.3, 3.0, n_points).round(3).tolist()
        lo, hi = knots[order - 1], knots[n_points]
        cases.append(case(points, weights, order, knots, float(rng.uniform(lo, hi))))
        cases.append(case(points, weights, order, knots, float(knots[order])))  # at a knot
    return cases


def _spline_point(points, order, knots, lam):
    return course.bspline.BSplineCurve(np.asarray(points, dtype=float), order=order,
                                       knots=np.asarray(knots, dtype=float))(lam)


def _rational_model(use_weights=True, divide="blended"):
    def point(points, weights, order, knots, lam):
        p, w = np.asarray(points, dtype=float), np.asarray(weights, dtype=float)
        if not use_weights:
            return _spline_point(p, order, knots, lam)
        top = _spline_point(p * w[:, None], order, knots, lam)
        if divide == "none":
            return top
        return top / w.sum()
    return point


teach(NOTEBOOK.function(
    "nurbs-rational-de-boor", 3, name="rational_de_boor_point",
    reference=lambda points, weights, order, knots, lam: course.nurbs.NURBSCurve(
        points, weights, order=order, knots=np.asarray(knots, dtype=float))(lam),
    cases=_rational_de_boor_cases, forbidden=_SPLINE_ONLY,
    hints=[
        "A rational curve is an ordinary B-spline one dimension up: run the de Boor "
        "recursion on points that carry their weight along, and come back down at the end",
        "Lift each P_i to (w_i P_i, w_i), run de Boor's levels on these homogeneous rows "
        "(same span, same α = (λ - λ_i)/(λ_{i+d-r} - λ_i)), then divide the first dim "
        "entries of the result by its last one",
    ],
    covers=("7.0.4", "7.0.2", "7.0.3"),
),
    Misconception(
        "the weights were left out: that is the plain B-spline of the same points; the "
        "weights must ride along as the homogeneous coordinate (w_i P_i, w_i)",
        model=_rational_model(use_weights=False)),
    Misconception(
        "the homogeneous point Σ N_i w_i P_i was returned without dividing by its weight "
        "Σ N_i w_i: project back by dividing by the last coordinate",
        model=_rational_model(divide="none")),
    Misconception(
        "the division is by the sum of all the weights: it must be by the blended weight "
        "Σ N_i(λ) w_i at this λ, which de Boor gives as the last coordinate",
        model=_rational_model(divide="all")),
)


def _insertion_reference(points, order, knots, knot):
    return tuple(course.bspline_algorithms.insert_knot(points, order, knots, knot))


def _insertion_cases(rng):
    cases = [case(np.array(HAND_POINTS), 3, HAND_KNOTS, HAND_KNOT),
             case(np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]]), 4,
                  [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0], 0.5)]
    for order, n_points, dim, clamped in ((2, 5, 2, True), (3, 6, 3, False), (4, 8, 2, True),
                                          (4, 8, 3, True)):
        points, knots = _random_spline(rng, n_points, order, dim, clamped)
        lo, hi = knots[order - 1], knots[n_points]
        cases.append(case(points, order, knots, float(rng.uniform(lo, hi))))
        cases.append(case(points, order, knots, float(knots[order])))  # an existing knot
    return cases


NOTEBOOK.function(
    "nurbs-knot-insertion", 3, name="insert_knot_once",
    reference=_insertion_reference, cases=_insertion_cases,
    forbidden=_SPLINE_ONLY + ["course.bspline_algorithms:insert_knot",
                              "course.bspline_algorithms:refine_knots"],
    hint="Boehm: with λ_k <= u < λ_{k+1} and s the multiplicity of u, only Q_i for "
         "k-p+1 <= i <= k-s are new; α_i = (u - λ_i)/(λ_{i+p} - λ_i)",
    covers=("7.0.4",),
)

NOTEBOOK.value(
    "nurbs-insertion-by-hand", 2,
    expected=lambda: course.bspline_algorithms.insert_knot(HAND_POINTS, 3, HAND_KNOTS,
                                                          HAND_KNOT)[0],
    hint="Two points change; each lies on a leg of the control graph",
    covers=("7.0.4",),
)

NOTEBOOK.value(
    "nurbs-arc-weights", 2,
    expected=lambda: (1.0, math.cos(math.radians(120) / 2), 1.0),  # cos(δ/2), δ = 120°
    hint="For a single rational quadratic piece of sweep δ the middle weight is cos(δ/2)",
    covers=("7.0.3",),
)


def _rational_cases(rng):
    quarter = np.array([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    cases = [case(quarter, [1.0, math.sqrt(0.5), 1.0], 0.5),
             case(quarter, [1.0, math.sqrt(0.5), 1.0], 0.0),
             case(quarter, [1.0, 1.0, 1.0], 0.3)]
    for n_points, dim in ((3, 2), (4, 3), (6, 2)):
        points = rng.uniform(-3, 3, (n_points, dim)).round(3)
        weights = rng.uniform(0.2, 4.0, n_points).round(3).tolist()
        cases.append(case(points, weights, float(rng.uniform(0, 1))))
    return cases


NOTEBOOK.function(
    "nurbs-rational-bezier-point", 3, name="rational_bezier_point",
    reference=lambda points, weights, lam: course.nurbs.RationalBezierCurve(points, weights)(lam),
    cases=_rational_cases,
    forbidden=["course.nurbs:RationalBezierCurve", "course.nurbs:NURBSCurve",
               "course.bezier:BezierCurve"],
    hint="Σ w_i P_i B_{i,n}(λ) divided by Σ w_j B_{j,n}(λ), with the Bernstein B_{i,n} of "
         "eq. 7.12",
    covers=("7.0.3",),
)


def _pieces_counts():
    curve = course.nurbs.NURBSCurve(np.zeros((8, 2)) + np.arange(8.0)[:, None], np.ones(8), 4)
    pieces = curve.to_bezier()
    distinct = np.unique(np.concatenate([p.control_points for p in pieces]).round(12), axis=0)
    return (len(pieces), len(distinct))


NOTEBOOK.value(
    "nurbs-bezier-pieces", 2, expected=_pieces_counts,
    hint="One piece per non-empty span; neighbouring pieces share their end point",
    covers=("7.0.3", "7.0.4"),
)


def _chord_cases(rng):
    return [case(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0], [3.0, 9.0]])),
            case(np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 1.0]])),
            case(rng.uniform(-2, 2, (12, 2)).round(3)),
            case(np.cumsum(rng.uniform(0, 1, (30, 3)), axis=0).round(3))]


NOTEBOOK.function(
    "nurbs-chord-parameters", 2, name="chord_parameters",
    reference=lambda points: course.fitting.parameters(points, "chord"),
    cases=_chord_cases, forbidden=["course.fitting:parameters"],
    hint="ū_0 = 0, ū_k - ū_{k-1} proportional to |D_k - D_{k-1}|, and ū_m = 1",
    covers=("7.0.1",),
)

EQUAL_OPTIONS = ("the B-spline with the same control points and knots",
                 "the B-spline with every control point multiplied by 3",
                 "a circle through the control points",
                 "no curve: the weights must sum to 1")

NOTEBOOK.choice(
    "nurbs-equal-weights", 1, answer=EQUAL_OPTIONS[0], options=EQUAL_OPTIONS,
    hint="Try it: NURBSCurve(P, np.full(len(P), 3.0)) against BSplineCurve(P)",
    covers=("7.0.4",),
)

NOTEBOOK.manual("nurbs-explain", 3, covers=("7.0.2", "7.0.4"))
