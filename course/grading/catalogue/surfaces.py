"""Items of ``11-surfaces.ipynb`` (beyond the chapter: B-spline and NURBS surfaces, normals
at a pole, flat-shaded meshes and Lambert's law), questions lesson 16's tries do not ask."""

import math

import numpy as np

import course.bspline_surface
import course.nurbs
import course.quadrics
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, entry, teach

NOTEBOOK = Notebook("11-surfaces")

#: The dome of the pole question: a flat-topped profile (distance from the axis, height)
#: turned about the axis through AXIS_POINT in the direction AXIS_DIRECTION (not a unit
#: vector, and not a coordinate axis).
DOME_PROFILE = [[3.0, 0.0], [3.0, 2.0], [0.0, 2.0]]
DOME_WEIGHTS = [1.0, 0.6, 1.0]
AXIS_POINT = (1.0, 0.0, -1.0)
AXIS_DIRECTION = (0.0, 1.0, 1.0)
#: The parameters of the dome's top pole (v = 1 is the end of the profile on the axis).
POLE_U, POLE_V = 0.3, 1.0


def dome():
    """The surface of revolution of the pole question (a NURBS surface)."""
    profile = course.nurbs.NURBSCurve(DOME_PROFILE, DOME_WEIGHTS, order=3)
    return course.quadrics.revolve(profile, (AXIS_POINT, AXIS_DIRECTION))


def _pole_normal():
    return tuple(float(c) for c in dome().normal(POLE_U, POLE_V))


def _is_vector(got):
    return isinstance(got, (tuple, list, np.ndarray)) and np.shape(got) == (3,)


def _not_a_direction(got):
    if not _is_vector(got):
        return False
    values = np.asarray(got, dtype=float)
    return bool(not np.all(np.isfinite(values)) or np.linalg.norm(values) < 1e-9)


#: A limit taken numerically at v = 1 - h is off by less than h here (the approach is
#: linear in h, and rounding spoils it only below h ~ 1e-8): h = 1e-4 or smaller passes.
POLE_ATOL = 1e-4

teach(NOTEBOOK.value(
    "surfaces-pole-normal", 2, expected=_pole_normal, atol=POLE_ATOL,
    hints=[
        "At a pole a whole edge of the parameter square is one point, so one partial "
        "derivative is zero there and the cross product P_u × P_v gives no direction; the "
        "normal is what the formula tends to as you approach the pole on the surface",
        "Evaluate (P_u × P_v)/|P_u × P_v| at v = 1 - h for h = 1e-2, 1e-4, 1e-6 (same u) "
        "and watch the vectors settle; then check your limit against what symmetry about "
        "the axis allows",
    ],
    covers=("7.8.7", "7.0.3"),
),
    Misconception(
        "that is the formula evaluated at the pole itself: P_u × P_v vanishes there, so it "
        "has no direction; take the limit of the unit normal as v approaches the pole",
        when=_not_a_direction),
    Misconception(
        "the normal points the other way: the orientation is the one of P_u × P_v just "
        "below the pole, which the limit keeps",
        model=lambda: tuple(-c for c in _pole_normal())),
    Misconception(
        "the axis direction was given as it is written, not as a unit vector: a unit normal "
        "has length 1",
        model=lambda: AXIS_DIRECTION),
)


# ------------------------------------------------------------------ de Boor on a grid

def _uneven_knots(rng, n_points, order):
    """Clamped knots on [0, 5] with unevenly spaced inner knots (a double one sometimes)."""
    inner = np.sort(rng.uniform(0.4, 4.6, n_points - order)).round(2)
    if len(inner) >= 2 and rng.random() < 0.5:
        inner[1] = inner[0]  # a double knot
    return np.concatenate([np.zeros(order), inner, np.full(order, 5.0)]).tolist()


def _grid_cases(rng):
    cases = []
    for (m, n), (du, dv) in (((5, 4), (3, 3)), ((6, 4), (4, 2)), ((4, 6), (2, 4)),
                             ((7, 5), (4, 3))):
        points = rng.uniform(-3, 3, (m, n, 3)).round(3)
        knots_u, knots_v = _uneven_knots(rng, m, du), _uneven_knots(rng, n, dv)
        for u, v in ((float(rng.uniform(0, 5)), float(rng.uniform(0, 5))),
                     (knots_u[du], float(rng.uniform(0, 5))),      # u on an inner knot
                     (5.0, float(rng.uniform(0, 5))),              # the closed last span
                     (float(rng.uniform(0, 5)), 5.0)):
            cases.append(case(points, du, dv, knots_u, knots_v, u, v))
    return cases


def _surface_point(points, order_u, order_v, knots_u, knots_v, u, v):
    return course.bspline_surface.BSplineSurface(np.asarray(points, dtype=float), order_u,
                                                 order_v, knots_u, knots_v)(u, v)


def _even_knots_model(points, order_u, order_v, knots_u, knots_v, u, v):
    surface = course.bspline_surface.BSplineSurface(np.asarray(points, dtype=float), order_u,
                                                    order_v)
    (u0, u1), (v0, v1) = surface.domain
    return surface(u0 + (u1 - u0) * u / 5.0, v0 + (v1 - v0) * v / 5.0)


def _swapped_model(points, order_u, order_v, knots_u, knots_v, u, v):
    return _surface_point(points, order_u, order_v, knots_u, knots_v, v, u)


def _open_last_span_model(points, order_u, order_v, knots_u, knots_v, u, v):
    if u == knots_u[-1] or v == knots_v[-1]:
        return np.zeros(np.shape(points)[2])
    return _surface_point(points, order_u, order_v, knots_u, knots_v, u, v)


teach(NOTEBOOK.function(
    "surfaces-de-boor-grid", 3, name="bspline_surface_point",
    reference=_surface_point, cases=_grid_cases,
    forbidden=["course.bspline_surface:BSplineSurface", "course.bspline_surface:NURBSSurface",
               "course.bspline:BSplineCurve", "course.bspline_algorithms:de_boor",
               "course.bspline_algorithms:de_boor_levels", "course.nurbs:NURBSCurve",
               "course.bspline:cox_de_boor"],
    hints=[
        "A tensor-product surface is curves of curves: for a fixed u every column of the "
        "grid is the control polygon of a curve, and their points at u are the control "
        "points of one curve in v",
        "Run de Boor's recursion on each column P_{0..m, j} (fixed j) at u with knots_u and "
        "order_u (the span λ_k <= u < λ_{k+1}, the last span closed at the end of the domain); the "
        "n+1 points you get are de Boor's input at v with knots_v and order_v",
    ],
    covers=("7.0.4", "7.0.3"),
),
    Misconception(
        "the knots were taken as evenly spaced: each direction has its own, uneven knot "
        "vector, and the spans and de Boor's ratios come from those knots",
        model=_even_knots_model),
    Misconception(
        "u and v were swapped: the first index i of P_{i,j} goes with u (knots_u, order_u), "
        "the second with v",
        model=_swapped_model),
    Misconception(
        "at the end of the domain the point vanished: spans are half-open except the last "
        "one, which is closed, so u = u_max (or v = v_max) lies in the last span",
        model=_open_last_span_model),
)


# ------------------------------------------------------------------ flat shading

#: The relative chord height allowed in the facet question.
FACET_TOL = 1e-3


def _facets_needed():
    """The fewest facets n around a circle of radius r with r (1 - cos(π/n)) <= FACET_TOL r."""
    return math.ceil(math.pi / math.acos(1.0 - FACET_TOL))


teach(NOTEBOOK.value(
    "surfaces-flat-facets", 2, expected=_facets_needed,
    hints=[
        "A flat facet is a chord of the circle the surface makes around its axis; the "
        "error of the picture is the largest gap between that chord and the arc, and it "
        "shrinks as the facets get narrower",
        "With n facets each chord spans an angle 2π/n; the gap at its middle (the chord "
        "height, or sagitta) is r minus the distance from the centre to the chord. Solve "
        "for the smallest whole n that keeps it within the tolerance",
    ],
    covers=("7.8.7", "7.0.3"),
),
    Misconception(
        "the chord height uses half the angle a facet spans: with n facets the angle at the "
        "centre is 2π/n and the gap is r (1 - cos(π/n)), not r (1 - cos(2π/n))",
        model=lambda: math.ceil(2 * math.pi / math.acos(1.0 - FACET_TOL))),
    Misconception(
        "that bounds the chord's length, not its height: the error of a facet is how far its "
        "middle lies from the arc",
        model=lambda: math.ceil(math.pi / math.asin(FACET_TOL / 2.0))),
    Misconception(
        "n was rounded down: the count of facets must be a whole number at least as large "
        "as the bound, or the gap is a little too big",
        model=lambda: math.floor(math.pi / math.acos(1.0 - FACET_TOL))),
)


# ------------------------------------------------------------------ Lambert on a cylinder

#: The lit cylinder: the axis is z, the light comes from this direction (towards it).
CYLINDER_LIGHT = (1.0, 1.0, 1.0)
AMBIENT = 0.2


def _brightest_side():
    """(φ in degrees where the side x = (cos φ, sin φ, z) is brightest, that brightness)."""
    light = np.asarray(CYLINDER_LIGHT) / np.linalg.norm(CYLINDER_LIGHT)
    phi = math.degrees(math.atan2(light[1], light[0])) % 360.0
    facing = math.hypot(light[0], light[1])  # the best N · L with horizontal normals
    return (phi, AMBIENT + (1.0 - AMBIENT) * facing)


teach(NOTEBOOK.value(
    "surfaces-cylinder-lambert", 2, expected=_brightest_side,
    hints=[
        "Every normal of a cylinder's side is perpendicular to its axis, so no point of the "
        "side faces a light that is not; the brightest line is where the normal comes "
        "closest to the light's direction",
        "With N = (cos φ, sin φ, 0) and the unit vector L towards the light, N · L is a "
        "cosine in φ; find its largest value and where it is, then apply ambient + (1 - "
        "ambient) max(0, N · L)",
    ],
    covers=("7.8.7", "7.0.3"),
),
    Misconception(
        "the side never faces the light squarely: the normals are horizontal and the light "
        "is not, so the largest N · L is less than 1",
        when=entry(1, lambda v: abs(float(v) - 1.0) < 1e-6)),
    Misconception(
        "the ambient part is missing: Lambert's brightness here is ambient + (1 - ambient) "
        "max(0, N · L), not N · L alone",
        when=entry(1, lambda v: abs(float(v) - (_brightest_side()[1] - AMBIENT)
                                    / (1.0 - AMBIENT)) < 1e-6)),
    Misconception(
        "that is the darkest side: the light's direction points towards the light, and the "
        "brightest normal points the same way",
        when=entry(0, lambda v: abs((float(v) - _brightest_side()[0] - 180.0) % 360.0) < 1e-6)),
)


NOTEBOOK.manual(
    "surfaces-explain", 3,
    rubric=[
        ("pole", 1,
         "at a pole one parameter line shrinks to a point, so a partial derivative vanishes "
         "and so does their cross product: the formula fails although the surface is smooth "
         "there; the normal is the limit of the unit normal (or follows from the tangent plane of "
         "the neighbouring points)"),
        ("facets", 1,
         "a flat-shaded mesh gives every facet one normal, so the brightness jumps at the "
         "edges and the facets show even when every vertex lies on the surface; the chord "
         "height falls like one over the square of the number of facets, while the jump in "
         "normal between neighbouring facets falls only like one over that number, which is "
         "why smooth shading interpolates the normals"),
        ("rational", 1,
         "a polynomial patch cannot be an exact sphere (the squared coordinates of "
         "polynomials cannot add up to a constant), the rational NURBS surface can; weights "
         "and knots travel with the control points, so moving a point changes only the "
         "spans it belongs to"),
    ],
    covers=("7.8.7",),
)

