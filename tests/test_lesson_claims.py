"""The lessons' mathematical claims, recomputed, so that a lesson cannot state a false one.

Each test states one claim a lesson makes, computes it from the library or from first
principles, and where the lesson states a number or an answer, reads it from the notebook so
that the text and the mathematics cannot drift apart. The last tests scan the lesson text for
the wrong statements that were corrected, so that they cannot come back.
"""

import pathlib
import re

import nbformat
import numpy as np
import pytest
import sympy

from course.bezier import BezierCurve
from course.bezier_surface import BezierSurface
from course.bspline import BSplineCurve, knot_vector
from course.hermite import HermiteSpline, catmull_rom, hermite_matrix
from course.natural import NaturalSpline
from course.nurbs import NURBSCurve

NOTEBOOKS = pathlib.Path(__file__).resolve().parent.parent / "notebooks"


def _cells(stem):
    return nbformat.read(NOTEBOOKS / f"{stem}.ipynb", as_version=4).cells


def _markdown(stem):
    return "\n".join(c.source for c in _cells(stem) if c.cell_type == "markdown")


def _text(stem):
    return "\n".join(c.source for c in _cells(stem))


def _segment_distance(points, a, b):
    """Distance of each row of ``points`` to the segment from a to b."""
    t = np.clip((points - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0)
    return np.linalg.norm(points - (a + t[:, None] * (b - a)), axis=1)


def _stray(curve, control, samples=4001):
    """Largest distance from the curve to its control polygon (sampled)."""
    lo, hi = (0.0, 1.0) if isinstance(curve, BezierCurve) else curve.domain
    points = curve(np.linspace(lo, hi, samples))
    legs = [_segment_distance(points, control[k], control[k + 1])
            for k in range(len(control) - 1)]
    return np.min(legs, axis=0).max()


def _crossings(polyline):
    """Pairs of non-adjacent segments of a 2-D polyline that properly cross."""
    a, b = polyline[:-1], polyline[1:]
    d = b - a

    def cross(u, v):
        return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]

    # the segments i and j cross when each one's ends lie on opposite sides of the other
    side1 = cross(d[:, None], a[None] - a[:, None]) * cross(d[:, None], b[None] - a[:, None])
    side2 = cross(d[None], a[:, None] - a[None]) * cross(d[None], b[:, None] - a[None])
    hits = (side1 < 0) & (side2 < 0)
    i, j = np.nonzero(np.triu(hits, k=2))
    return list(zip(i, j, strict=True))


# ------------------------------------------------ 15: closest to the control graph

REVIEW_POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [2.5, 2.5], [3.5, 0.5], [5.0, 0.0],
                          [6.0, 2.0]])


def test_catmull_rom_strays_least_from_the_control_graph_in_lesson_15():
    P = REVIEW_POINTS
    stray = {"the natural spline": _stray(NaturalSpline(P), P),
             "the Catmull–Rom spline": _stray(catmull_rom(P), P),
             "the Bézier curve": _stray(BezierCurve(P), P),
             "the cubic B-spline": _stray(BSplineCurve(P, order=4), P)}
    # the four values are 0.24, 0.34, 0.39 and 0.77: gaps far wider than sampling error
    assert sorted(stray, key=stray.get) == ["the Catmull–Rom spline", "the natural spline",
                                            "the cubic B-spline", "the Bézier curve"]
    assert stray["the Catmull–Rom spline"] == pytest.approx(0.24, abs=0.01)
    assert stray["the Bézier curve"] == pytest.approx(0.77, abs=0.01)
    source = next(c.source for c in _cells("15-review")
                  if c.cell_type == "code" and "closest to the control graph" in c.source)
    answer = re.search(r'answer="([^"]+)"', source).group(1)
    assert answer == min(stray, key=stray.get)


# ---------------------------------------- 04, 05, 01, 15: the Bézier curve's points

def test_bezier_curve_may_pass_through_inner_points_and_has_nominal_degree():
    on_a_line = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]])
    curve = BezierCurve(on_a_line)
    # equally spaced on a line: P(lam) = 3 lam (1, 1), so P(k/3) is the inner point P_k
    assert np.allclose(curve(np.array([1 / 3, 2 / 3])), on_a_line[1:3])
    lam = sympy.Symbol("lambda")
    x = sum(p[0] * sympy.binomial(3, i) * lam**i * (1 - lam)**(3 - i)
            for i, p in enumerate(on_a_line))
    assert sympy.Poly(sympy.expand(x), lam).degree() == 1 < curve.degree == 3
    for stem in ("01-splines-and-definitions", "04-bezier-curves", "15-review"):
        assert not re.search(r"touches only", _text(stem)), stem


def _inside_hull(points, hull_points):
    """Strictly inside the convex hull of 2-D ``hull_points`` (a triangle here)."""
    a, b, c = hull_points

    def side(p, q, r):
        return (q[0] - p[0]) * (r[:, 1] - p[1]) - (q[1] - p[1]) * (r[:, 0] - p[0])

    s = np.stack([side(a, b, points), side(b, c, points), side(c, a, points)])
    return np.all(s > 0, axis=0) | np.all(s < 0, axis=0)


def test_bezier_curve_meets_the_hull_boundary_at_most_at_its_ends():
    # P_0 inside the triangle of the other three: the curve starts inside the hull
    triangle = np.array([[0.0, 0.0], [4.0, 0.0], [2.0, 3.0]])
    P = np.array([[2.0, 1.0], *triangle])
    curve = BezierCurve(P)
    assert _inside_hull(P[:1], triangle).all()
    inner = curve(np.linspace(0.0, 1.0, 401)[1:-1])
    assert _inside_hull(inner, triangle).all()
    text = _markdown("05-bezier-properties")
    assert "only at its two end" not in text and "*at most* at its two end" in text


# ----------------------------------------------- 07: where a uniform B-spline starts

def test_uniform_cubic_b_spline_starts_at_one_sixth_four_sixths_one_sixth():
    P = np.random.default_rng(7).uniform(-3, 3, (7, 2))
    curve = BSplineCurve(P, order=4, knots=knot_vector(7, 4, "uniform"))
    start, end = curve(np.array(curve.domain))
    assert np.allclose(start, (P[0] + 4 * P[1] + P[2]) / 6)
    assert np.allclose(end, (P[4] + 4 * P[5] + P[6]) / 6)
    text = _markdown("07-b-splines")
    assert "P_0 + 4P_1 + P_2" in text and "middle of the first legs" not in text


# ------------------------------------- 02: hooks, not loops, of the uniform natural spline

def test_uniform_natural_spline_hooks_and_overshoots_without_crossing_itself():
    uneven = np.array([[0, 0], [0.3, 0.4], [0.6, 0.5], [4, 1], [4.3, 0.6]], float)
    uniform = NaturalSpline(uneven)
    chord = NaturalSpline(uneven, parametrization="chord")
    lam = np.linspace(*uniform.domain, 3001)
    points = uniform(lam)
    assert not _crossings(points), "the uniform curve crosses itself"
    assert np.min(uniform.derivative()(lam)[:, 0]) < 0       # it turns back: a hook
    assert points[:, 0].max() > uneven[:, 0].max() + 0.1     # and overshoots the last point
    assert np.min(chord.derivative()(np.linspace(*chord.domain, 3001))[:, 0]) > 0
    assert "small loops" not in _markdown("02-natural-splines")


def test_crossing_finder_finds_a_loop():
    loop = HermiteSpline([[0.0, 0.0], [3.0, 0.0]], 16 * np.array([[1.0, 1.0], [1.0, -1.0]]))
    assert _crossings(loop(np.linspace(0, 1, 2001)))


# -------------------------------------------------- 03: the cusp at |DP| = 9 sqrt 2

def _tangent_segment(length):
    return HermiteSpline([[0.0, 0.0], [3.0, 0.0]],
                         length * np.array([[1.0, 1.0], [1.0, -1.0]]))


def test_hermite_cusp_is_at_tangent_length_nine_root_two():
    L, lam = sympy.symbols("L lambda")
    row = sympy.Matrix([[lam**3, lam**2, lam, 1]]) * hermite_matrix()
    x = (row * sympy.Matrix([0, 3, L, L]))[0]
    assert sympy.solve(sympy.diff(x, lam).subs(lam, sympy.Rational(1, 2)), L) == [9]
    velocity = _tangent_segment(9).derivative()(0.5)
    assert np.allclose(velocity, 0.0, atol=1e-12)       # exact zero, up to rounding of O(10)
    for length in (8, 10):
        assert np.linalg.norm(_tangent_segment(length).derivative()(0.5)) > 0.4
    samples = np.linspace(0, 1, 2001)
    assert not _crossings(_tangent_segment(8.5)(samples))
    assert _crossings(_tangent_segment(9.5)(samples))


def test_lesson_03_draws_the_cusp():
    source = next(c.source for c in _cells("03-hermite-splines")
                  if c.cell_type == "code" and "def tangent_lengths" in c.source)
    assert re.search(r"\b9: \"cusp\"", source)
    assert "9\\sqrt2" in _markdown("03-hermite-splines")


# ------------------------------------------------ 06: a G1 seam has no crease

def _normal(surface, lam, gam):
    du = surface.partial(1, 0)(lam, gam)
    dv = surface.partial(0, 1)(lam, gam)
    n = np.cross(du, dv)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


@pytest.mark.parametrize("ratio", [0.4, 1.0, 2.5])
def test_collinear_legs_in_one_ratio_leave_no_crease(ratio):
    from course.grading.registry import get_item

    rng = np.random.default_rng(6)
    a = rng.uniform(-2, 2, (4, 4, 3))
    b = rng.uniform(-2, 2, (4, 4, 3))
    b[:, 0] = a[:, -1]
    b[:, 1] = a[:, -1] + ratio * (a[:, -1] - a[:, -2])
    lam = np.linspace(0, 1, 11)
    left = _normal(BezierSurface(a), lam, 1.0)     # column j = n is gam = 1
    right = _normal(BezierSurface(b), lam, 0.0)
    assert np.allclose(left, right)                # one tangent plane on both sides
    seam = get_item("lesson06-seam").reference
    assert seam(a, b)
    b[2, 1] += [0.0, 0.0, 0.5]
    assert not np.allclose(_normal(BezierSurface(b), lam, 0.0), left)
    assert not seam(a, b)


# -------------------------------------------------- 12: what a weight makes

def _conic_discriminant(curve):
    """B^2 - 4AC of the conic A x^2 + B xy + C y^2 + D x + E y + F = 0 through the curve."""
    x, y = curve(np.linspace(0, 1, 9)).T
    design = np.column_stack([x * x, x * y, y * y, x, y, np.ones_like(x)])
    coefficients = np.linalg.svd(design)[2][-1]
    residual = np.abs(design @ coefficients).max()
    assert residual < 1e-9, "the curve is not a conic"
    A, B, C = coefficients[:3] / np.linalg.norm(coefficients[:3])
    return B * B - 4 * A * C


@pytest.mark.parametrize("weight, kind", [(0.2, "ellipse"), (0.6, "ellipse"),
                                          (np.sqrt(2) / 2, "ellipse"), (0.9, "ellipse"),
                                          (1.0, "parabola"), (1.5, "hyperbola"),
                                          (4.0, "hyperbola")])
def test_any_weight_below_one_gives_an_ellipse(weight, kind):
    quarter = NURBSCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], [1.0, weight, 1.0], order=3)
    disc = _conic_discriminant(quarter)
    # the discriminant of normalised (A, B, C) is O(1) away from zero except at w = 1
    assert {"ellipse": disc < -1e-6, "parabola": abs(disc) < 1e-6,
            "hyperbola": disc > 1e-6}[kind]
    text = _markdown("12-nurbs-and-conics")
    assert "(smaller weight)" not in text and "any** $0 < w < 1$" in text


# ----------------------------------------------------- 14: the Mandelbrot set

def _bounded(c, steps=200):
    z = 0j
    for _ in range(steps):
        z = z * z + c
        if abs(z) > 2:
            return False
    return True


def test_mandelbrot_set_is_not_invariant_under_squaring():
    from course.fractals import mandelbrot

    assert _bounded(-2.0) and not _bounded(4.0)         # c in the set, c² not
    def count(c):  # a one-pixel image sits at the window's lower-left corner, c itself
        return mandelbrot((c, c + 1.0), (0.0, 1.0), 1, 1, max_iter=200).item()

    assert count(-2.0) == 200 and count(4.0) < 200


def test_every_figure_and_lesson_says_the_same_about_the_mandelbrot_set():
    from course import gallery

    entry = next(e for e in gallery.GALLERY if e.name == "mandelbrot")
    for text in (entry.title, _markdown("14-fractal-dimension-and-zoom"),
                 _markdown("13-fractals")):
        assert "self-squaring" in text and "not invariant" in text
    assert "convention" in _markdown("14-fractal-dimension-and-zoom")


# ------------------------------------------------- the corrected wordings stay gone

RETIRED = [
    ("01-splines-and-definitions", r"through the first and the last only"),
    ("04-bezier-curves", r"touches only the first"),
    ("11-bspline-algorithms", r"cannot be refined and cannot be fitted"),
    ("12-nurbs-and-conics", r"cannot be refined and cannot be fitted"),
    ("11-bspline-algorithms", r"de Casteljau's construction for Bézier curves\s*"
                                        r"\(lesson \[05\]"),
    ("09-joins-and-smoothness", r"eq\. 7\.1's conditions"),
    ("10-arc-length-frames-and-intersections", r"eq\. 7\.1's conditions"),
    ("13-fractals", r"\(an IFS\)"),
    ("14-fractal-dimension-and-zoom", r"more than a set of\s+points"),
]


@pytest.mark.parametrize("stem, pattern", RETIRED)
def test_corrected_wordings_do_not_come_back(stem, pattern):
    assert not re.search(pattern, _text(stem)), f"{stem}: {pattern}"


def test_de_casteljau_is_sent_to_lesson_04():
    for path in sorted(NOTEBOOKS.glob("*.ipynb")):
        for match in re.finditer(r"de Casteljau[^.]{0,80}?\(lesson \[?(\d\d)",
                                 _text(path.stem)):
            assert match.group(1) == "04", f"{path.name}: {match.group(0)!r}"


# ----------------------------------------- 10: the double-reflection step of the lesson try

def test_rmf_step_reference_reproduces_the_library_frames():
    from course.geometry import rotation_minimizing_frames
    from course.grading.registry import get_item

    step = get_item("lesson09-rmf-step").reference
    path = BSplineCurve(np.array([[0, 0, 0], [2, 3, 0.8], [4, 0, 1.6], [6, -3, 2.4],
                                  [8, 0, 3.2]], float), order=4)
    lam = np.linspace(*path.domain, 60)
    T, U, _ = rotation_minimizing_frames(path, lam)
    P = path(lam)
    for i in range(len(lam) - 1):
        # reflections are orthogonal maps of unit vectors: agreement to rounding
        assert np.allclose(step(P[i], T[i], U[i], P[i + 1], T[i + 1]), U[i + 1], atol=1e-12)
