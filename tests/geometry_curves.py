"""Curves and reference computations shared by the geometry tests (not a test module).

Exact curves the library cannot build (a helix, a circle), Bézier pieces as piecewise
curves, random continuous splines, and the oracles' own code: SciPy's quad for lengths,
dense sampling refined by SciPy for closest points, polyline crossings for intersections.
"""

import numpy as np
import sympy
from scipy.integrate import quad
from scipy.interpolate import CubicSpline
from scipy.optimize import minimize_scalar

from course.curve import Curve, PiecewiseCurve
from course.intersections import power_to_bernstein

LAM = sympy.Symbol("lambda")



def bezier_piece(points, domain=(0.0, 1.0)):
    """A Bézier curve as a one-span PiecewiseCurve (power form from the Bernstein form)."""
    points = np.asarray(points, dtype=float)
    n = len(points) - 1
    power = np.linalg.solve(power_to_bernstein(n), points)  # coefficients in u in [0, 1]
    h = domain[1] - domain[0]
    return PiecewiseCurve(list(domain), (power / h ** np.arange(n + 1)[:, None])[None])


def natural_spline(points):
    """SciPy's natural cubic spline through the points at λ = 0, 1, ..., as a curve."""
    points = np.asarray(points, dtype=float)
    spline = CubicSpline(np.arange(len(points)), points, bc_type="natural")
    return PiecewiseCurve(spline.x, spline.c[::-1].transpose(1, 0, 2))


def random_piecewise(rng, n_spans, degree, dim, scale=1.0):
    """Random spans, each starting where the last one ended (C0, like every curve kind)."""
    breaks = np.concatenate([[0.0], np.cumsum(rng.uniform(0.5, 2.0, n_spans))])
    coefficients = rng.uniform(-scale, scale, (n_spans, degree + 1, dim))
    for j in range(1, n_spans):
        h = breaks[j] - breaks[j - 1]
        coefficients[j, 0] = sum(coefficients[j - 1, p] * h**p for p in range(degree + 1))
    return PiecewiseCurve(breaks, coefficients)


class Helix(Curve):
    """(a cos λ, a sin λ, b λ): κ = a / (a² + b²), τ = b / (a² + b²), exactly."""

    def __init__(self, a=2.0, b=0.5, turns=1.5):
        super().__init__(3, (0.0, 2 * np.pi * turns), degree=8)
        self.a, self.b = a, b

    def _evaluate(self, lam, nu):
        a, b = self.a, self.b
        phase = lam + nu * np.pi / 2
        z = b * lam if nu == 0 else (np.full_like(lam, b) if nu == 1 else np.zeros_like(lam))
        return np.column_stack([a * np.cos(phase), a * np.sin(phase), z])


class Circle(Curve):
    """A circle of radius r, anticlockwise (or clockwise): κ = ±1/r."""

    def __init__(self, r=3.0, clockwise=False):
        super().__init__(2, (0.0, 2 * np.pi), degree=8)
        self.r, self.sign = r, -1.0 if clockwise else 1.0

    def _evaluate(self, lam, nu):
        phase = self.sign * lam + nu * np.pi / 2
        return self.r * self.sign**nu * np.column_stack([np.cos(phase), np.sin(phase)])


def sympy_curve(curve):
    """The exact components of a one-span PiecewiseCurve with exact (float) coefficients."""
    (start,), coefficients = curve.breaks[:1], curve.coefficients[0]
    s = LAM - sympy.Rational(start)
    return [sum(sympy.Rational(float(c)) * s**p for p, c in enumerate(coefficients[:, k]))
            for k in range(curve.dim)]


def exact_curvature(components, at):
    d1 = sympy.Matrix([sympy.diff(x, LAM) for x in components]).subs(LAM, at)
    d2 = sympy.Matrix([sympy.diff(x, LAM, 2) for x in components]).subs(LAM, at)
    if len(components) == 2:
        return (d1[0] * d2[1] - d1[1] * d2[0]) / d1.norm() ** 3
    return d1.cross(d2).norm() / d1.norm() ** 3


def exact_torsion(components, at):
    d1, d2, d3 = (sympy.Matrix([sympy.diff(x, LAM, k) for x in components]).subs(LAM, at)
                  for k in (1, 2, 3))
    cross = d1.cross(d2)
    return cross.dot(d3) / cross.dot(cross)


def integer_curve(rng, degree, dim):
    return PiecewiseCurve([0, 1], rng.integers(-5, 6, (1, degree + 1, dim)).astype(float))


def quad_length(curve, start=None, stop=None):
    lo, hi = curve.domain
    start, stop = lo if start is None else start, hi if stop is None else stop
    breaks = getattr(curve, "breaks", np.array(curve.domain))
    inner = [b for b in breaks if start < b < stop]
    value, _ = quad(lambda t: np.linalg.norm(curve(t, 1)), start, stop, points=inner or None,
                    epsabs=0, epsrel=1e-13, limit=500)
    return value


def brute_closest(curve, point):
    lo, hi = curve.domain
    grid = np.linspace(lo, hi, 20001)
    d = np.linalg.norm(curve(grid) - point, axis=1)
    k = int(np.argmin(d))
    a, b = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    result = minimize_scalar(lambda t: np.linalg.norm(curve(t) - point), bounds=(a, b),
                             method="bounded", options={"xatol": 1e-13})
    return min(float(result.fun), float(d[k]))


def polyline_crossings(a, b, n=4000):
    """Crossings of the two curves' fine polylines: sign changes of the orientation tests."""
    pa, pb = a(np.linspace(*a.domain, n)), b(np.linspace(*b.domain, n))
    found = []
    for i in range(n - 1):
        p, r = pa[i], pa[i + 1] - pa[i]
        q, s = pb[:-1], pb[1:] - pb[:-1]
        denom = r[0] * s[:, 1] - r[1] * s[:, 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = ((q[:, 0] - p[0]) * s[:, 1] - (q[:, 1] - p[1]) * s[:, 0]) / denom
            u = ((q[:, 0] - p[0]) * r[1] - (q[:, 1] - p[1]) * r[0]) / denom
        for j in np.flatnonzero((t >= 0) & (t < 1) & (u >= 0) & (u < 1)):
            found.append((i, j))
    return found


WAVE = np.array([[0, 0], [1, 2], [3, 2.5], [4, 0.5], [6, 1], [7, 3]], dtype=float)
WAVE3 = np.column_stack([WAVE, [0.0, 0.5, 0.2, 1.0, 1.5, 1.1]])


def every_kind(points):
    from course.bezier import BezierCurve
    from course.bspline import BSplineCurve
    from course.hermite import catmull_rom
    from course.natural import NaturalSpline

    return {"natural": NaturalSpline(points), "catmull-rom": catmull_rom(points),
            "bezier": BezierCurve(points), "bspline": BSplineCurve(points, order=4)}


KINDS = ["natural", "catmull-rom", "bezier", "bspline"]
