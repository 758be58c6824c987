"""Items of ``10-bspline-algorithms-and-nurbs.ipynb`` (beyond the chapter: de Boor, Boehm's
knot insertion, Bézier extraction, rational curves and the exact arc, fitting data)."""

import math

import numpy as np

import course
import course.bspline_algorithms
import course.fitting
import course.nurbs
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, chose, entry, item_of, teach

NOTEBOOK = Notebook("10-bspline-algorithms-and-nurbs")

#: The quadratic B-spline of the knot insertion done by hand.
HAND_POINTS = [[0.0, 0.0], [2.0, 4.0], [6.0, 4.0], [8.0, 0.0]]
HAND_KNOTS = [0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0]
HAND_KNOT = 1.5

_SPLINE_ONLY = ["course.bspline:BSplineCurve", "course.bspline_algorithms:de_boor",
                "course.bspline_algorithms:de_boor_levels",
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
    hints=["Inserting a knot keeps the curve and adds one control point: only the points "
           "whose blending functions straddle the new knot change, each moving onto a leg "
           "of the old control graph",
           "Boehm: with λ_k <= u < λ_{k+1} and s the multiplicity of u, only Q_i for "
           "k-p+1 <= i <= k-s are new; α_i = (u - λ_i)/(λ_{i+p} - λ_i), p = d-1"],
    covers=("7.0.4",),
)

NOTEBOOK.value(
    "nurbs-insertion-by-hand", 2,
    expected=lambda: course.bspline_algorithms.insert_knot(HAND_POINTS, 3, HAND_KNOTS,
                                                          HAND_KNOT)[0],
    hints=["Inserting a knot keeps the curve; the points far from the new knot stay where "
           "they are, the others move onto the legs of the old control graph",
           "With p = d-1 = 2 and u = 1.5 in the span [λ_3, λ_4), work out which Q_i are new "
           "and the ratio α_i = (u - λ_i)/(λ_{i+p} - λ_i) on each leg"],
    covers=("7.0.4",),
)

NOTEBOOK.value(
    "nurbs-arc-weights", 2,
    expected=lambda: (1.0, math.cos(math.radians(120) / 2), 1.0),  # cos(δ/2), δ = 120°
    hints=["A rational quadratic draws a circular arc when the end weights are equal and the "
           "middle weight matches how far the arc turns",
           "Work it out for the quarter circle first (its middle weight is in the lesson), "
           "then ask how that weight depends on the sweep δ: it is a cosine of part of δ"],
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
    hints=["A weight pulls the curve towards its point; the curve must still be a weighted "
           "average of the points, so the weights of eq. 7.11 are normalised at each λ",
           "Σ w_i P_i B_{i,n}(λ) divided by Σ w_j B_{j,n}(λ), with the Bernstein B_{i,n} of "
           "eq. 7.12"],
    covers=("7.0.3",),
)


def _pieces_counts():
    curve = course.nurbs.NURBSCurve(np.zeros((8, 2)) + np.arange(8.0)[:, None], np.ones(8), 4)
    pieces = curve.to_bezier()
    distinct = np.unique(np.concatenate([p.control_points for p in pieces]).round(12), axis=0)
    return (len(pieces), len(distinct))


NOTEBOOK.value(
    "nurbs-bezier-pieces", 2, expected=_pieces_counts,
    hints=["Bézier extraction gives one cubic piece per section of the curve; think about "
           "what two neighbouring pieces have in common",
           "Count the knot spans of positive width inside the domain λ_{d-1} ... λ_{n+1}, "
           "then the control points: d per piece, the shared end points once"],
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
    hints=["Give the parameter steps the proportions of the distances between the data "
           "points, so that it runs from 0 to 1",
           "ū_0 = 0, ū_k - ū_{k-1} proportional to |D_k - D_{k-1}| (the length, not its "
           "square), and ū_m = 1"],
    covers=("7.0.1",),
)

EQUAL_OPTIONS = ("the B-spline with the same control points and knots",
                 "the B-spline with every control point multiplied by 3",
                 "a circle through the control points",
                 "no curve: the weights must sum to 1")

NOTEBOOK.choice(
    "nurbs-equal-weights", 1, answer=EQUAL_OPTIONS[0], options=EQUAL_OPTIONS,
    hints=["Every weight appears in the numerator and in the denominator of the NURBS "
           "formula",
           "Try it: NURBSCurve(P, np.full(len(P), 3.0)) against BSplineCurve(P)"],
    covers=("7.0.4",),
)

NOTEBOOK.manual(
    "nurbs-explain", 3,
    rubric=[
        ("insertion", 1,
         "a new knot only enlarges the space of piecewise polynomials of degree d-1 (one "
         "continuity condition fewer there), so the old curve is still in it and can be "
         "written in the new basis; Boehm's rule gives the new control points as convex "
         "combinations of the old ones"),
        ("circle", 1,
         "$x(\\lambda)^2 + y(\\lambda)^2 = 1$ cannot hold for polynomials that are not "
         "constant (the leading powers do not cancel), while a rational quadratic with "
         "weights $1, \\cos\\theta, 1$ "
         "satisfies it identically"),
        ("weights", 1,
         "raising $w_i$ pulls the curve towards $P_i$, lowering it pushes the curve away, and "
         "multiplying every weight by the same number changes nothing"),
    ],
    covers=("7.0.2", "7.0.4"),
)


def _boehm_model(offset=0, start=0, keep_knots=False):
    def insert(points, order, knots, knot):
        points, knots = np.asarray(points, dtype=float), np.asarray(knots, dtype=float)
        p = order - 1
        k = int(np.searchsorted(knots, knot, side="right")) - 1
        s = int(np.count_nonzero(knots == knot))
        new = []
        for i in range(len(points) + 1):
            if i <= k - p - start:
                new.append(points[i])
            elif i >= k - s + 1:
                new.append(points[i - 1])
            else:
                a = (knot - knots[i]) / (knots[min(i + p + offset, len(knots) - 1)] - knots[i])
                new.append(a * points[i] + (1 - a) * points[i - 1])
        return np.array(new), (knots if keep_knots else np.insert(knots, k + 1, knot))
    return insert


teach(item_of(NOTEBOOK, "nurbs-knot-insertion"),
      Misconception("α_i uses λ_{i+d}: Boehm's ratio is (u - λ_i)/(λ_{i+p} - λ_i) with the "
                    "degree p = d-1, not the order",
                    model=_boehm_model(offset=1)),
      Misconception("one point too many was blended: only Q_{k-p+1} ... Q_{k-s} are new, the "
                    "points before them are kept as they are",
                    model=_boehm_model(start=1)),
      Misconception("the knot vector was returned unchanged: the new knot u goes into it, so "
                    "there is one knot more for the one control point more",
                    model=_boehm_model(keep_knots=True)))

_HAND = (np.array(HAND_POINTS), 3, HAND_KNOTS, HAND_KNOT)

def _midpoints_everywhere():
    """Every leg of the old control graph cut in half (uniform-knot thinking)."""
    points = np.array(HAND_POINTS)
    return np.vstack([points[:1], (points[:-1] + points[1:]) / 2, points[-1:]])


def _ratio_from_next_knot():
    """The new point on the leg P_1 P_2 with α measured from λ_3 instead of λ_2."""
    points = _boehm_model()(*_HAND)[0]
    alpha = (HAND_KNOT - HAND_KNOTS[3]) / (HAND_KNOTS[4] - HAND_KNOTS[3])
    points[2] = alpha * np.array(HAND_POINTS[2]) + (1 - alpha) * np.array(HAND_POINTS[1])
    return points


teach(item_of(NOTEBOOK, "nurbs-insertion-by-hand"),
      Misconception("every leg was cut at its midpoint, as if the knots were uniform, and one "
                    "point too many moved: only the Q_i with k-p+1 <= i <= k-s are new, each "
                    "at its own ratio α_i",
                    model=_midpoints_everywhere),
      Misconception("the ratio on the leg P_1 P_2 is measured from the wrong knot: α_i = (u - "
                    "λ_i)/(λ_{i+p} - λ_i) starts at λ_i",
                    model=_ratio_from_next_knot),
      Misconception("the curve keeps n+1 control points only with the old knots: inserting a "
                    "knot adds exactly one control point",
                    when=lambda got: np.shape(got) == np.shape(HAND_POINTS)))

teach(item_of(NOTEBOOK, "nurbs-arc-weights"),
      Misconception("the middle weight was taken as cos δ: it depends on half the sweep, and "
                    "it must stay positive for an arc",
                    model=lambda: (1.0, math.cos(math.radians(120)), 1.0)),
      Misconception("that is the quarter circle's weight: a different sweep needs a different "
                    "middle weight",
                    model=lambda: (1.0, math.sqrt(0.5), 1.0)),
      Misconception("the two end weights must be equal (and may be 1): a circular arc is "
                    "symmetric about its middle control point",
                    when=lambda got: isinstance(got, (tuple, list)) and len(got) == 3
                    and abs(float(got[0]) - float(got[2])) > 1e-9))


def _rational_model(mistake):
    def point(points, weights, lam):
        from math import comb

        p, w = np.asarray(points, dtype=float), np.asarray(weights, dtype=float)
        n = len(p) - 1
        w = w**2 if mistake == "squared" else w
        blend = np.array([comb(n, i) * lam**i * (1 - lam) ** (n - i) for i in range(n + 1)])
        top = (blend * w) @ p
        if mistake == "undivided":
            return top
        return top / (w.sum() if mistake == "weight-sum" else (blend * w).sum())
    return point


teach(item_of(NOTEBOOK, "nurbs-rational-bezier-point"),
      Misconception("the denominator is missing: Σ w_i P_i B_{i,n} must be divided by Σ w_j "
                    "B_{j,n}(λ), or the curve leaves the convex hull",
                    model=_rational_model("undivided")),
      Misconception("the division is by Σ w_j, a constant: it must be by Σ w_j B_{j,n}(λ), "
                    "which changes with λ",
                    model=_rational_model("weight-sum")),
      Misconception("each weight enters once, as w_i: squaring them changes the curve",
                    model=_rational_model("squared")))

teach(item_of(NOTEBOOK, "nurbs-bezier-pieces"),
      Misconception("neighbouring pieces share their end point: count each shared point once",
                    when=entry(1, lambda v: v == 20)),
      Misconception("there is one Bézier piece per section (non-empty knot span in the "
                    "domain), not one per control point",
                    when=entry(0, lambda v: v == 8)),
      Misconception("the number of sections is off by one: with open-uniform knots there are "
                    "n-d+2 spans of positive width in the domain",
                    when=entry(0, lambda v: v in (4, 6))))


def _chord_model(mistake):
    def parameters(points):
        d = np.asarray(points, dtype=float)
        if mistake == "uniform":
            return np.linspace(0.0, 1.0, len(d))
        steps = np.linalg.norm(np.diff(d, axis=0), axis=1)
        steps = steps**2 if mistake == "squared" else steps
        total = np.concatenate([[0.0], np.cumsum(steps)])
        return total if mistake == "unscaled" else total / total[-1]
    return parameters


teach(item_of(NOTEBOOK, "nurbs-chord-parameters"),
      Misconception("the parameters were not scaled: divide the running length by the total "
                    "length so that ū_m = 1",
                    model=_chord_model("unscaled")),
      Misconception("the steps are the distances |D_k - D_{k-1}|, not their squares",
                    model=_chord_model("squared")),
      Misconception("equal steps are the uniform parameters; chord length makes each step "
                    "proportional to the distance between neighbouring data points",
                    model=_chord_model("uniform")))

teach(item_of(NOTEBOOK, "nurbs-equal-weights"),
      Misconception("a common factor cancels between numerator and denominator: it does not "
                    "scale the control points",
                    when=chose(EQUAL_OPTIONS[1])),
      Misconception("a NURBS curve is approximating like the B-spline it generalises; equal "
                    "weights make it exactly that B-spline, not a circle",
                    when=chose(EQUAL_OPTIONS[2])),
      Misconception("the weights need not sum to 1: the denominator Σ w_j B_{j,d}(λ) "
                    "normalises them at every λ",
                    when=chose(EQUAL_OPTIONS[3])))


#: The NURBS explorer's task: one quadratic piece over these points, weights 1, w, 1.
QUARTER_POINTS = [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
QUARTER_KNOTS = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]
#: A radius within 1e-3 of 1 everywhere: the middle weight right to about 0.3 %.
RADIUS_TOLERANCE = 1e-3


def _quarter_state(answer):
    if isinstance(answer, dict):
        return answer
    return {"points": QUARTER_POINTS, "weights": list(answer), "order": 3,
            "knots": QUARTER_KNOTS}


def _radius_error(state):
    state = _quarter_state(state)
    curve = course.nurbs.NURBSCurve(np.asarray(state["points"], float), state["weights"],
                                    order=int(state["order"]),
                                    knots=np.asarray(state["knots"], float))
    radius = np.linalg.norm(curve(np.linspace(*curve.domain, 201)), axis=1)
    return float(np.max(np.abs(radius - 1.0)))


def _middle_weight(state):
    weights = _quarter_state(state)["weights"]
    return float(weights[1]) / float(weights[0])


def _validate_quarter(state):
    state = _quarter_state(state)
    if not np.allclose(np.asarray(state["points"], float), QUARTER_POINTS):
        return "keep the three control points; only the middle weight changes"
    weights = [float(w) for w in state["weights"]]
    if len(weights) != 3 or abs(weights[0] - weights[2]) > 1e-12:
        return "keep the two end weights equal (as they started, at 1)"
    error = _radius_error(state)
    return None if error <= RADIUS_TOLERANCE else (
        f"the arc's distance from the centre is off by up to {error:.3f}")


teach(NOTEBOOK.explorer(
    "nurbs-quarter-circle-explorer", 2,
    validate=_validate_quarter,
    hints=[
        "With all weights 1 the curve is a parabola that bulges outside the circle; the "
        "middle weight controls how hard P_1 pulls",
        "Watch the point at λ = ½: P(½) = (P_0 + 2w P_1 + P_2)/(2 + 2w) must lie at distance "
        "1 from the origin; solve that for w and set the weight of P_1",
    ],
    covers=("7.0.3",),
),
    Misconception("all weights 1 is the plain quadratic Bézier curve, a parabola, which bulges"
                  " outside the circle: lower the middle weight",
                  when=lambda s: abs(_middle_weight(s) - 1.0) < 1e-6),
    Misconception("the middle weight is too large: a larger weight pulls the curve towards "
                  "P_1, further outside the circle",
                  when=lambda s: _middle_weight(s) > 1.0 + 1e-6),
    Misconception("0.5 is the middle weight of a 120° arc (the cosine of half of 120°): a "
                  "quarter circle sweeps 90°",
                  when=lambda s: abs(_middle_weight(s) - 0.5) < 1e-3),
)
