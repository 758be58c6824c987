"""High-order touches and true overlaps in course.intersections.

Curves that only touch (with contact of any order) must get their touch points, never the
"overlap along a stretch" error; curves that share a stretch must still get that error.

Oracles: touches built on purpose where the exact touch point is known (the quartic
y = 1/2 - 8 (u - 1/2)^4 and its tangent line, y = x^4 and y = x^6 against the x-axis, a
cubic against its inflection tangent, two curves with third-order contact, random curves
and a bump of order 4 or 5 added across them), the curves' own values (a(λ_a) = b(λ_b)),
and overlaps built on purpose (a sub-piece of a curve by de Casteljau, also across the
spans of a spline, collinear segments sharing a stretch).
"""

import numpy as np
import pytest

from course.bezier import BezierCurve
from course.curve import PiecewiseCurve
from course.intersections import (
    intersections,
    piecewise_from_bezier,
    rational_bezier_pieces,
    self_intersections,
)
from course.nurbs import RationalBezierCurve, circle
from tests.test_intersections_resultant import _subdivided

QUARTIC = [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]]  # y = 1/2 - 8 (u - 1/2)^4, x = 4 u
EPS = np.finfo(float).eps


def _tolerance(curve, lam, order, size, degree, sine=1.0):
    """How far from the exact λ a touch of contact order ``order`` may be reported.

    The points of a span are only known to rounding: a Bézier span of degree n in the
    power form on [0, 1] has coefficients a_p = C(n, p) Σ_i (-1)^(p-i) C(p, i) b_i, whose
    magnitudes add up to at most 3^n times the largest |b_i|, so Horner's rule rounds a
    point by about δ = 3^n ε times the size. Near the touch the curves are c |Δ|^k apart
    (Δ the distance along them, c of the order of 1 / size^(k-1) on these curves), so
    every point with c |Δ|^k below δ is as good as the touch: a touch is determined only
    to about (3^n ε)^(1/k) times the size (ε^(1/k) is 6e-6 for k = 3, 1.2e-4 for k = 4,
    2.5e-3 for k = 6), in λ that divided by the speed |c'(λ)|. A crossing (k = 1) at an
    angle θ is determined to δ / sin θ.
    """
    speed = np.linalg.norm(curve(lam, 1))
    rounding = 3.0 ** degree * EPS
    spread = rounding ** (1.0 / order) * size if order > 1 else rounding * size / sine
    return 4.0 * spread / speed


def _power_curve(domain, *coordinates):
    """A one-span PiecewiseCurve λ -> (c_0(λ), c_1(λ), ...) from power coefficients in λ
    (lowest first), on ``domain``; PiecewiseCurve's own coefficients are in s = λ - λ_0."""
    from numpy.polynomial import Polynomial

    degree = max(len(c) for c in coordinates) - 1
    shift = Polynomial([domain[0], 1.0])  # λ = λ_0 + s
    rows = np.zeros((degree + 1, len(coordinates)))
    for d, c in enumerate(coordinates):
        coef = Polynomial(c)(shift).coef
        rows[:len(coef), d] = coef
    return PiecewiseCurve(list(domain), [rows])


def _check_touch(a, b, expected, order, monkeypatch=None):
    """One row per touch of contact order ``order`` (1: crossings), each within
    :func:`_tolerance` of ``expected`` on both curves, both routes, both orders."""
    points = np.concatenate([c(np.linspace(*c.domain, 201)) for c in (a, b)])
    size = np.linalg.norm(points.max(axis=0) - points.min(axis=0))
    degree = max(a.degree, b.degree)
    for swap in (False, True):
        first, second = (b, a) if swap else (a, b)
        want = np.array(expected, dtype=float)[:, ::-1] if swap else np.array(expected, float)
        atol = np.array([[_tolerance(c, lam, order, size, degree,
                                     _sine(first, second, *row))
                          for c, lam in zip((first, second), row)] for row in want])
        routes = [intersections(first, second)]
        if monkeypatch is not None:
            routes.append(_subdivided(first, second, monkeypatch))
        for hits in routes:
            assert hits.shape == want.shape, hits
            assert np.all(np.abs(hits - want) <= atol), (hits, want, atol)
            for lam_a, lam_b in hits:
                # Far above the rounding of the points (the reported pair is where the
                # curves are closest), far below the size of the curves.
                assert np.linalg.norm(first(lam_a) - second(lam_b)) <= 1e-9


def _sine(a, b, lam_a, lam_b):
    """|sin| of the angle between the tangents of a at λ_a and b at λ_b."""
    da, db = a(lam_a, 1), b(lam_b, 1)
    cross = np.linalg.norm(np.cross(da, db)) if len(da) == 3 else abs(da[0] * db[1] - da[1] * db[0])
    return cross / (np.linalg.norm(da) * np.linalg.norm(db))


def test_a_quartic_touching_its_tangent_line(monkeypatch):
    """Fourth-order contact at (2, 1/2), u = 1/2: the hardest touch to tell from a miss."""
    quartic = BezierCurve(QUARTIC)
    line = BezierCurve([[-1, 0.5], [5, 0.5]])  # (2, 1/2) at λ = 1/2
    _check_touch(quartic, line, [[0.5, 0.5]], 4, monkeypatch)
    # The same line as a cubic with an uneven speed: x = -1 + 6 (3 t² - 2 t³), so that
    # x = 2 at t = 1/2 still (its Bézier points bunch up at the ends).
    uneven = BezierCurve([[-1, 0.5], [-1, 0.5], [5, 0.5], [5, 0.5]])
    _check_touch(quartic, uneven, [[0.5, 0.5]], 4, monkeypatch)
    # And as a spline: the line cut into spans, the touch inside one of them.
    spans = piecewise_from_bezier([[[-1, 0.5], [0.2, 0.5]], [[0.2, 0.5], [3.5, 0.5]],
                                   [[3.5, 0.5], [5, 0.5]]], [0.0, 1.0, 2.0, 3.0])
    _check_touch(quartic, spans, [[0.5, 1 + 1.8 / 3.3]], 4, monkeypatch)


@pytest.mark.parametrize("power", [4, 6])
def test_even_powers_against_the_x_axis(power, monkeypatch):
    """y = x^k (k = 4, 6) touches y = 0 at the origin with contact of order k."""
    curve = _power_curve((-1.0, 1.0), [0, 1], [0] * power + [1])
    axis = PiecewiseCurve([-1, 1], [[[-1.5, 0.0], [1.5, 0.0]]])  # x = 1.5 (λ + 1) - 1.5
    _check_touch(curve, axis, [[0.0, 0.0]], power, monkeypatch)
    # Moved below the axis, the line misses; moved above it, it crosses twice (there
    # λ = x / 1.5 on the line).
    below = PiecewiseCurve([-1, 1], [[[-1.5, -1e-3], [1.5, 0.0]]])
    assert intersections(curve, below).shape == (0, 2)
    above = PiecewiseCurve([-1, 1], [[[-1.5, 1e-3], [1.5, 0.0]]])
    x = 1e-3 ** (1.0 / power)
    _check_touch(curve, above, [[-x, -x / 1.5], [x, x / 1.5]], 1)


@pytest.mark.parametrize("coefficients, domain", [
    ([0, 0, 0, 0, 1], (-0.7, 1.3)), ([0, 0, 0, 0, 1, 0.5], (-0.6, 1.1)),
    ([0, 0, 0, 0, 0, 0, 1], (-0.37, 1.2)), ([0, 0, 0, 1], (-0.3, 0.9))])
def test_touches_away_from_the_middle_of_the_domain(coefficients, domain, monkeypatch):
    """x^4, x^4 + x^5 / 2, x^6 and x^3 against y = 0, the touch at λ = 0 off the middle
    of an uneven domain, and a line of uneven speed (so no halving lands on the touch)."""
    curve = _power_curve(domain, [0, 1], coefficients)
    line = PiecewiseCurve([0, 1], [[[-1.1, 0.0], [2.5, 0.0]]])  # x = 0 at λ = 1.1 / 2.5
    _check_touch(curve, line, [[0.0, 1.1 / 2.5]], len(coefficients) - 1, monkeypatch)
    uneven = BezierCurve([[-1.1, 0.0], [-1.1, 0.0], [1.4, 0.0], [1.4, 0.0]])
    t = 0.459914115826940  # -1.1 + 2.5 (3 t² - 2 t³) = 0 (SymPy nsolve)
    _check_touch(curve, uneven, [[0.0, t]], len(coefficients) - 1, monkeypatch)


def test_a_cubic_crossing_its_inflection_tangent():
    """y = x³ meets y = 0 with third-order contact (a crossing, tangent there)."""
    cubic = _power_curve((-1.0, 1.0), [0, 1], [0, 0, 0, 1])
    axis = BezierCurve([[-2.0, 0.0], [2.0, 0.0]])
    _check_touch(cubic, axis, [[0.0, 0.5]], 3)


def test_two_curves_with_third_order_contact(monkeypatch):
    """y = x² + x³ and y = x² - x³ share position, tangent and curvature at the origin."""
    up = _power_curve((-0.8, 0.9), [0, 1], [0, 0, 1, 1])
    down = _power_curve((-1.0, 0.7), [0, 1], [0, 0, 1, -1])
    _check_touch(up, down, [[0.0, 0.0]], 3, monkeypatch)
    # 3-D: the same pair lifted onto the plane z = x (the subdivision route only).
    up3 = _power_curve((-0.8, 0.9), [0, 1], [0, 0, 1, 1], [0, 1])
    down3 = _power_curve((-1.0, 0.7), [0, 1], [0, 0, 1, -1], [0, 1])
    _check_touch(up3, down3, [[0.0, 0.0]], 3)


def _bumped(seed, order, dim):
    """A gently curved graph a(λ) = (λ, f(λ)[, g(λ)]) on [0, 1], turned by a random
    rotation, and b = a + n (λ - λ_0)^order / 2 with n a unit vector normal to the first
    axis (turned with it): the first coordinate before the turn is λ on both, so they
    meet only at λ_0, and there with contact of order ``order`` (a crossing if odd)."""
    from numpy.polynomial import Polynomial

    rng = np.random.default_rng(seed)
    lam0 = rng.uniform(0.3, 0.7)
    graph = [np.array([0.0, 1.0] + [0.0] * (order - 1))]
    graph += [np.concatenate([rng.uniform(-0.3, 0.3, 4), np.zeros(order - 3)])
              for _ in range(dim - 1)]
    normal = np.concatenate([[0.0], rng.normal(size=dim - 1)])
    normal /= np.linalg.norm(normal)
    bump = Polynomial.fromroots([lam0] * order).coef / 2
    turn = np.linalg.qr(rng.normal(size=(dim, dim)))[0]
    a = _power_curve((0.0, 1.0), *(turn @ graph))
    b = _power_curve((0.0, 1.0), *(turn @ [g + n * bump for g, n in zip(graph, normal)]))
    return lam0, a, b


@pytest.mark.parametrize("order, dim, seed", [(4, 2, 0), (5, 2, 1), (4, 3, 2), (5, 3, 3)])
def test_touches_of_order_four_and_five_between_random_curves(order, dim, seed,
                                                              monkeypatch):
    """Curves this close keep their pairs from separating through many halvings (the
    distance grows only like |Δλ|^5); it is still one touch (a crossing for order 5),
    never the overlap error."""
    lam0, a, b = _bumped(seed, order, dim)
    _check_touch(a, b, [[lam0, lam0]], order, monkeypatch if dim == 2 else None)


def test_a_stretch_shared_across_spans_overlaps():
    """A spline and a piece of it running over parts of three of its spans, with spans
    of its own (its breaks fall inside the spline's spans), either way round, in the
    plane and in space: still the overlap error."""
    rng = np.random.default_rng(7)
    for dim in (2, 3):
        points = rng.uniform(-1, 1, (3, 4, dim))
        points[1:, 0] = points[:-1, -1]  # the spans join
        spline = piecewise_from_bezier(points)  # spans [0, 1], [1, 2], [2, 3]
        first = _split(points[0], 0.6)[1]  # λ in [0.6, 1]
        middle_a, middle_b = _split(points[1], 0.45)  # [1, 1.45], [1.45, 2]
        last = _split(points[2], 0.3)[0]  # [2, 2.3]
        spans = [first, middle_a, middle_b, last]
        stretch = piecewise_from_bezier(spans, [0.0, 0.4, 0.85, 1.4, 1.7])
        backwards = piecewise_from_bezier([s[::-1] for s in spans[::-1]])
        for piece, ends in ((stretch, (0.6, 2.3)), (backwards, (2.3, 0.6))):
            np.testing.assert_allclose(piece(list(piece.domain)), spline(list(ends)), atol=1e-14)
            for a, b in ((spline, piece), (piece, spline)):
                with pytest.raises(ValueError, match="overlap along a stretch"):
                    intersections(a, b)


def test_a_quartic_touching_a_copy_of_itself_turned_over(monkeypatch):
    """Two quartics back to back, y = 1/2 ± 8 (u - 1/2)^4: fourth-order contact of two
    curved pieces (the resultant route, n m = 16, has a fourfold root)."""
    quartic = BezierCurve(QUARTIC)
    flipped = BezierCurve(np.array(QUARTIC, dtype=float) * [1, -1] + [0, 1])
    _check_touch(quartic, flipped, [[0.5, 0.5]], 4, monkeypatch)


def test_a_high_order_self_touch():
    """A curve whose last span runs back along the quartic's tangent line y = 1/2."""
    line_up = np.linspace([4.0, 0.0], [5.0, 0.5], 5)
    line_back = np.linspace([5.0, 0.5], [-1.0, 0.5], 5)
    curve = piecewise_from_bezier([QUARTIC, line_up, line_back])  # spans [0,1], [1,2], [2,3]
    hits = self_intersections(curve)
    # Fourth-order contact of degree-4 spans (see _tolerance): size about 6.4, speed 4
    # on the quartic and 6 on the line.
    np.testing.assert_allclose(hits, [[0.5, 2.5]], atol=4 * (3**4 * EPS) ** 0.25 * 6.4 / 4)
    np.testing.assert_allclose(curve(hits[0, 0]), curve(hits[0, 1]), atol=1e-9)


def test_a_sub_piece_of_a_curve_still_overlaps_it():
    curve = BezierCurve([[0, 0], [1, 2], [2, -1], [3, 1]])
    for lo, hi in ((0.2, 0.7), (0.0, 0.5), (0.3, 1.0)):
        piece = BezierCurve(curve.control_points)
        # The sub-piece by de Casteljau: eq. 7.14 at hi, then at lo / hi on the left part.
        points = np.asarray(curve.control_points, dtype=float)
        left = _split(points, hi)[0]
        sub = BezierCurve(_split(left, lo / hi)[1])
        np.testing.assert_allclose(sub(0.5), piece(lo + 0.5 * (hi - lo)), atol=1e-14)
        with pytest.raises(ValueError, match="overlap along a stretch"):
            intersections(curve, sub)
        with pytest.raises(ValueError, match="overlap along a stretch"):
            intersections(sub, curve)
    quartic = BezierCurve(QUARTIC)
    with pytest.raises(ValueError, match="overlap along a stretch"):
        intersections(quartic, BezierCurve(_split(np.array(QUARTIC, float), 0.6)[0]))


def _split(points, u):
    """de Casteljau at u (eq. 7.14's recursion; u > 1 extends the piece): the control
    points of the two halves."""
    points = np.asarray(points, dtype=float)
    left, right, row = [points[0]], [points[-1]], points
    while len(row) > 1:
        row = (1 - u) * row[:-1] + u * row[1:]
        left.append(row[0])
        right.append(row[-1])
    return np.array(left), np.array(right[::-1])


def test_collinear_segments_sharing_a_stretch_overlap():
    first = BezierCurve([[0, 0], [2, 1]])
    second = BezierCurve([[1, 0.5], [3, 1.5]])
    for a, b in ((first, second), (second, first)):
        with pytest.raises(ValueError, match="overlap along a stretch"):
            intersections(a, b)
    # The same stretch as cubics with uneven speeds, and in 3-D.
    cubic = BezierCurve([[1, 0.5], [1, 0.5], [3, 1.5], [3, 1.5]])
    with pytest.raises(ValueError, match="overlap along a stretch"):
        intersections(first, cubic)
    with pytest.raises(ValueError, match="overlap along a stretch"):
        intersections(BezierCurve([[0, 0, 0], [2, 1, 3]]), BezierCurve([[1, 0.5, 1.5],
                                                                       [3, 1.5, 4.5]]))
    # Collinear segments that only share an end point meet there once; apart, never.
    touching = BezierCurve([[2, 1], [3, 1.5]])
    np.testing.assert_allclose(intersections(first, touching), [[1.0, 0.0]], atol=1e-12)
    apart = BezierCurve([[2.5, 1.25], [3, 1.5]])
    assert intersections(first, apart).shape == (0, 2)


def test_a_curve_against_itself_overlaps():
    for curve in (BezierCurve(QUARTIC), BezierCurve([[0, 0], [1, 2], [2, -1], [3, 1]]),
                  BezierCurve([[0, 0], [4, 0]]), circle([0, 0], 1.0)):
        with pytest.raises(ValueError, match="overlap along a stretch"):
            intersections(curve, curve)


def test_a_rational_arc_of_a_circle_overlaps_it():
    """The arc of the NURBS circle's first span on [0.3, 0.8], by de Casteljau on its
    homogeneous points (w x, w y, w): the overlap error, either way round."""
    round_ = circle([1.0, -0.5], 2.0)
    breaks, control, weights = rational_bezier_pieces(round_)
    homogeneous = np.column_stack([control[0] * weights[0][:, None], weights[0]])
    part = _split(_split(homogeneous, 0.8)[0], 0.3 / 0.8)[1]
    arc = RationalBezierCurve(part[:, :2] / part[:, 2:], part[:, 2])
    np.testing.assert_allclose(arc([0.0, 1.0]), round_(breaks[0] + (breaks[1] - breaks[0])
                                                       * np.array([0.3, 0.8])), atol=1e-14)
    for a, b in ((round_, arc), (arc, round_)):
        with pytest.raises(ValueError, match="overlap along a stretch"):
            intersections(a, b)


def test_a_curve_running_back_over_itself_overlaps():
    """A parabola arc, then the same arc backwards (and a segment that turns back half
    way): the curve covers a stretch twice. A plain S-curve does not cross itself."""
    there_and_back = piecewise_from_bezier([[[0, 0], [1, 1], [2, 0]], [[2, 0], [1, 1], [0, 0]]])
    half_back = piecewise_from_bezier([[[0, 0], [2, 0]], [[2, 0], [1, 0]]])
    for curve in (there_and_back, half_back):
        with pytest.raises(ValueError, match="overlap along a stretch"):
            self_intersections(curve)
    s_curve = piecewise_from_bezier([[[0, 0], [1, 1], [2, 0]], [[2, 0], [3, -1], [4, 0]]])
    assert self_intersections(s_curve).shape == (0, 2)
