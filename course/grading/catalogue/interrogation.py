"""Items of ``12-interrogation-and-more-splines.ipynb`` (beyond the chapter): questions the
tries of lessons 17 and 18 do not ask.

Lesson 17's tries find the turning points of one cubic coordinate and the cusp distance of
a quadratic by a formula; here the student boxes a quadratic in 2D or 3D (the turning
points clipped to the domain, and the ends), finds a cubic's cusp distance where no formula
gives it, and classifies cubics that are not in the canonical frame. Lesson 18 converts
Catmull-Rom to Bézier; here the conversion runs the other way.
"""

import numpy as np

import course.bezier
import course.interrogation
import course.splines_more
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, filed_as, teach

NOTEBOOK = Notebook("12-interrogation-and-more-splines")


# ------------------------------------------------------------------ a quadratic's box

def _quadratic_box(points):
    curve = course.bezier.BezierCurve(np.asarray(points, dtype=float))
    return course.interrogation.bounding_box(curve)


def _control_box(points):
    points = np.asarray(points, dtype=float)
    return points.min(axis=0), points.max(axis=0)


def _ends_box(points):
    points = np.asarray(points, dtype=float)
    ends = points[[0, -1]]
    return ends.min(axis=0), ends.max(axis=0)


def _unclipped_box(points):
    """Every root of the derivative used, even outside 0 <= λ <= 1."""
    points = np.asarray(points, dtype=float)
    p0, p1, p2 = points
    found = [points[0], points[2]]
    for k in range(points.shape[1]):
        bend = p0[k] - 2 * p1[k] + p2[k]
        if bend != 0:
            lam = (p0[k] - p1[k]) / bend
            found.append((1 - lam) ** 2 * p0 + 2 * lam * (1 - lam) * p1 + lam ** 2 * p2)
    found = np.array(found)
    return found.min(axis=0), found.max(axis=0)


def _box_cases(rng):
    cases = [case([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]),          # the middle point sticks out
             case([[0.0, 0.0], [1.0, 0.5], [2.0, 1.0]]),          # a straight climb
             case([[0.0, 0.0], [3.0, 1.0], [2.0, 2.0]]),          # x turns round inside
             case([[0.0, 0.0], [4.0, 1.0], [1.0, 3.0]]),
             case([[0.0, 0.0], [0.5, 1.0], [3.0, 1.2]]),          # the root of y' lies beyond λ = 1
             case([[0.0, 0.0, 0.0], [1.0, 2.0, -1.0], [2.0, 0.0, 1.0]])]
    for _ in range(3):
        cases.append(case(rng.uniform(-2, 2, (3, 2)).round(2).tolist()))
    return cases


teach(NOTEBOOK.function(
    "interrogation-quadratic-box", 3, name="quadratic_box",
    reference=_quadratic_box, cases=_box_cases,
    forbidden=["course.interrogation:bounding_box", "course.interrogation:extrema",
               "course.bezier:BezierCurve"],
    hints=[
        "The smallest axis-aligned box touches the curve either at an end or where one "
        "coordinate turns round; the control points' box is only an upper bound (7.4.2)",
        "For P(λ) = (1-λ)² P_0 + 2λ(1-λ) P_1 + λ² P_2 each coordinate's derivative is "
        "linear, zero at λ = (p_0 - p_1)/(p_0 - 2p_1 + p_2); keep it only inside [0, 1], "
        "evaluate the curve there and at both ends, and take the smallest and largest "
        "coordinates",
    ],
    covers=("7.0.3",),
),
    Misconception(
        "that is the box of the control points: the curve passes through P_0 and P_2 but "
        "not P_1, so where P_1 sticks out the tight box is smaller",
        model=_control_box),
    Misconception(
        "only the end points were boxed: where a coordinate turns round between the ends "
        "the curve goes past them, and that turning point belongs in the box",
        model=_ends_box),
    Misconception(
        "a turning point outside 0 <= λ <= 1 was used: the curve is only the piece on "
        "[0, 1], so a root of the derivative beyond it does not bound the curve",
        model=_unclipped_box),
)


# ------------------------------------------------------------------ a cubic's cusp distance

#: The cubic of the cusp question; it has one inflection, so it bends both ways.
CUSP_CUBIC = [[0.0, 0.0], [2.0, 2.0], [4.0, -1.0], [5.0, 1.5]]


def _signed_curvature(lam):
    curve = course.bezier.BezierCurve(CUSP_CUBIC)
    d1, d2 = curve(lam, 1), curve(lam, 2)
    return (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3


def _extreme_curvature(sign):
    """The largest of sign · κ(λ) on [0, 1]: dense samples, then a golden-section search
    between the neighbours of the best sample (κ is smooth and has one peak there)."""
    lam = np.linspace(0.0, 1.0, 2001)
    j = int(np.argmax(sign * _signed_curvature(lam)))
    lo, hi = lam[max(j - 1, 0)], lam[min(j + 1, len(lam) - 1)]
    ratio = (np.sqrt(5.0) - 1.0) / 2.0
    for _ in range(60):
        a, b = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
        ka, kb = sign * _signed_curvature(np.array([a, b]))
        lo, hi = (a, hi) if kb > ka else (lo, b)
    return float(sign * _signed_curvature(np.array([(lo + hi) / 2]))[0])


def _cusp_distance():
    """The smallest positive d at which the offset to the left cusps: 1 / max κ."""
    return 1.0 / _extreme_curvature(1.0)


#: A numerical answer from a few thousand samples of κ is well within this.
CUSP_RTOL = 1e-3

teach(NOTEBOOK.value(
    "interrogation-cubic-cusp", 2, expected=_cusp_distance, rtol=CUSP_RTOL,
    forbidden=["course.offsets:offset"],
    hints=[
        "The offset at distance d cusps where d κ(λ) = 1 on the side it goes to: a left "
        "offset (d > 0) first cusps where the curve bends left most sharply",
        "Evaluate the signed curvature κ = (x'y'' - y'x'')/|P'|³ on a fine grid of λ in "
        "[0, 1] (BezierCurve(...)(lam, 1) and (lam, 2) give the derivatives), take its "
        "largest positive value, and answer its reciprocal",
    ],
    covers=("7.0.3",),
),
    Misconception(
        "that is the largest curvature κ itself: the offset cusps where the distance "
        "reaches the radius of curvature, 1/κ",
        model=lambda: _extreme_curvature(1.0)),
    Misconception(
        "that is the radius on the curve's other side, where it bends right: a positive "
        "distance offsets to the left, and cusps where the curve bends left",
        model=lambda: 1.0 / _extreme_curvature(-1.0)),
    Misconception(
        "a distance is a length here; the side is given by its sign, and to the left of the "
        "direction of travel it is positive",
        when=lambda got: isinstance(got, (int, float)) and got < 0
        and abs(-got - _cusp_distance()) <= CUSP_RTOL * _cusp_distance()),
)


# ------------------------------------------------------------------ classes of cubics

#: Where P_3 lands in the canonical frame for each cubic, and the affine map (matrix,
#: shift) that then places the whole cubic where the student sees it.
_CANONICAL = {"A": (-0.8, -0.3), "B": (-0.5, 0.9), "C": (0.5, 1.6), "D": (-1.0, -1.8)}
_PLACES = {"A": ([[2.0, 0.5], [-0.3, 1.5]], [1.0, 2.0]),
           "B": ([[-1.0, 1.2], [1.5, 0.4]], [0.0, -1.0]),
           "C": ([[0.8, -1.1], [0.9, 0.7]], [3.0, 0.5]),
           "D": ([[1.4, 0.0], [0.6, -1.2]], [-2.0, 1.0])}


def cubics():
    """The four cubics of the classification question: name -> (4, 2) Bézier points."""
    out = {}
    for name, (x, y) in _CANONICAL.items():
        matrix, shift = (np.asarray(v, dtype=float) for v in _PLACES[name])
        canonical = np.array([[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [x, y]])
        out[name] = (canonical @ matrix.T + shift).round(3)
    return out


def _classes():
    return {name: course.interrogation.classify_cubic(course.bezier.BezierCurve(points))
            for name, points in cubics().items()}


teach(NOTEBOOK.choice(
    "interrogation-cubic-classes", 2, answer=_classes(),
    options=course.interrogation.CUBIC_CLASSES,
    forbidden=["course.interrogation:classify_cubic", "course.interrogation:canonical_regions"],
    hints=[
        "An affine map keeps inflections, loops and cusps, so each cubic has the class of "
        "its canonical form: send P_0, P_1, P_2 to (0, 0), (0, 1), (1, 1) and see where P_3 "
        "lands on the map of lesson 17",
        "Solve for the matrix that sends P_1 - P_0 to (0, 1) and P_2 - P_0 to (1, 1), apply "
        "it to P_3 - P_0, then read the region: above y = 1 one inflection; right of x = 1 "
        "an arch; above the cusp parabola y = (-x² + 2x + 3)/4 two inflections; below it a "
        "loop, unless the point lies below the loop's end curves too (then an arch)",
    ],
    covers=("7.0.3",),
),
    Misconception(
        "cubic A's fourth point lies below the cusp parabola (and above the curves where the "
        "loop leaves [0, 1]): between those, the curve crosses itself, a loop",
        when=filed_as("A", "double inflection")),
    Misconception(
        "cubic D would loop only if the curve went on past its ends: its canonical point "
        "lies below the curves where the loop's crossing leaves 0 <= λ <= 1, so the piece "
        "drawn is an arch",
        when=filed_as("D", "loop")),
    Misconception(
        "cubic C's canonical point lies above y = 1: of the two inflections of the whole "
        "cubic only one falls in 0 <= λ <= 1",
        when=filed_as("C", "double inflection")),
    Misconception(
        "cubic B's canonical point lies above the cusp parabola and below y = 1: the curve "
        "bends one way, then the other, then back, two inflections",
        when=lambda got: filed_as("B", "single inflection")(got) or filed_as("B", "loop")(got)),
)


# ------------------------------------------------------------------ Bézier to Catmull-Rom

def _to_catmull(b0, b1, b2, b3):
    return course.splines_more.bezier_to_catmull_rom(np.array([b0, b1, b2, b3], dtype=float))


def _handle_factor(factor):
    def model(b0, b1, b2, b3):
        b0, b1, b2, b3 = (np.asarray(b, dtype=float) for b in (b0, b1, b2, b3))
        return np.array([b3 - factor * (b1 - b0), b0, b3, b0 + factor * (b3 - b2)])
    return model


def _one_sided(b0, b1, b2, b3):
    b0, b1, b2, b3 = (np.asarray(b, dtype=float) for b in (b0, b1, b2, b3))
    return np.array([b0 - 6 * (b1 - b0), b0, b3, b3 + 6 * (b3 - b2)])


def _catmull_cases(rng):
    return [case([0.0, 0.0], [1.0, 1.0], [2.0, 1.0], [3.0, 0.0]),
            case([0.0, 0.0], [0.5, 1.0], [2.5, 1.5], [3.0, 0.0]),
            case([0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [1.0, 1.0, 2.0], [0.0, 2.0, 2.0]),
            case(*rng.uniform(-3, 3, (4, 2)).round(2).tolist())]


teach(NOTEBOOK.function(
    "interrogation-bezier-to-catmull", 3, name="bezier_to_catmull",
    reference=_to_catmull, cases=_catmull_cases,
    forbidden=["course.splines_more:bezier_to_catmull_rom",
               "course.splines_more:catmull_rom_to_bezier", "course.hermite:catmull_rom",
               "course.hermite:cardinal_tangents"],
    hints=[
        "The uniform Catmull-Rom segment from P_1 to P_2 must have the Bézier curve's end "
        "points and end tangents: P_1 = B_0, P_2 = B_3, and its tangents (P_2 - P_0)/2 and "
        "(P_3 - P_1)/2 must equal 3(B_1 - B_0) and 3(B_3 - B_2) (eq. 7.14)",
        "Solve (P_2 - P_0)/2 = 3(B_1 - B_0) for P_0 and (P_3 - P_1)/2 = 3(B_3 - B_2) for "
        "P_3; return the rows P_0, P_1, P_2, P_3 as an array of shape (4, dim)",
    ],
    covers=("7.0.3",),
),
    Misconception(
        "the Catmull-Rom tangent is half the difference of the two neighbours, "
        "(P_2 - P_0)/2: the outer point lies six Bézier handles away, not three",
        model=_handle_factor(3.0)),
    Misconception(
        "the Bézier end tangent is three times the handle, 3(B_1 - B_0) (eq. 7.14): with the "
        "factor 3 left out the outer point lands two handles away instead of six",
        model=_handle_factor(2.0)),
    Misconception(
        "the tangent at P_1 spans from P_0 to P_2, not from P_0 to P_1: solve "
        "(P_2 - P_0)/2 = 3(B_1 - B_0) for P_0, which starts from P_2 = B_3",
        model=_one_sided),
)


NOTEBOOK.manual(
    "interrogation-explain", 3,
    rubric=[
        ("box", 1,
         "the curve lies in the convex hull of its control points (7.4.2), so the tight box "
         "is never larger than their box; it is equal exactly when the inner control points "
         "lie inside the box of the end points, because the curve reaches only its end "
         "points among the control points"),
        ("offset", 1,
         "the offset moves each point along the unit normal, whose division by the speed "
         "(the square root of a polynomial) makes it neither a polynomial nor a rational "
         "curve, so no B-spline is it exactly and it can only be approximated within a "
         "tolerance; where the distance times the curvature reaches 1 the offset cusps, so "
         "no smooth approximation within that tolerance exists there"),
        ("spacing", 1,
         "uniform Catmull-Rom spends the same parameter interval on a short leg as on a long "
         "one, so its tangents, set by the neighbouring points, are far too long for the "
         "short leg and the curve loops; centripetal spacing (the square root of the "
         "distances) shortens them and never cusps or crosses itself within a segment"),
    ],
    covers=("7.0.3", "7.0.4"),
)
