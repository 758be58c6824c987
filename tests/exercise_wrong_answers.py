"""Plausible wrong answers to every auto-graded exercise item, kept apart from the tests.

``WRONG[item_id]`` is a list of answers as a student would hand them to ``check``: a
function of no arguments for a value question, the function itself for a function
question. Each one is a mistake a student could make (a sign error, a transposed matrix,
an off-by-one in the knots, the closed base case of eq. 7.17, the wrong fractal type ...);
``tests/test_exercises.py`` asserts that every one of them scores less than full marks.
"""

from math import comb, log

import numpy as np
import sympy

LAM = sympy.Symbol("lambda")


def _as_float(points):
    return np.asarray(points, dtype=float)


# ------------------------------------------------------------------ 01-definitions

def _length_closed(points):                       # closes the polygon back to P_0
    p = _as_float(points)
    return float(np.linalg.norm(np.diff(np.vstack([p, p[:1]]), axis=0), axis=1).sum())


def _length_squared(points):                      # sums squared leg lengths
    return float((np.diff(_as_float(points), axis=0) ** 2).sum())


def _length_end_to_end(points):                   # the chord, not the graph
    p = _as_float(points)
    return float(np.linalg.norm(p[-1] - p[0]))


CLASSES = ("natural spline", "Hermite spline", "Bézier curve", "B-spline curve")

#: The right classification of ``definitions-classify-curves``; each wrong answer changes one.
CURVES = {"Catmull-Rom spline": "interpolating", "control graph": "interpolating",
          "rational Bézier curve": "approximating", "closed B-spline curve": "approximating"}

# ------------------------------------------------------------------ 02-natural-splines


def _natural_matrix(values, clamp=False):
    """Solve the 4n conditions, optionally with zero *first* derivatives at the ends."""
    n = len(values) - 1
    a = sympy.symbols(f"a0:{4 * n}")
    seg = [sum(a[4 * i + k] * LAM**k for k in range(4)) for i in range(n)]
    eqs = []
    for i in range(n):
        eqs += [seg[i].subs(LAM, 0) - values[i], seg[i].subs(LAM, 1) - values[i + 1]]
    for i in range(n - 1):
        for k in (1, 2):
            eqs.append(sympy.diff(seg[i], LAM, k).subs(LAM, 1)
                       - sympy.diff(seg[i + 1], LAM, k).subs(LAM, 0))
    k = 1 if clamp else 2
    eqs += [sympy.diff(seg[0], LAM, k).subs(LAM, 0), sympy.diff(seg[-1], LAM, k).subs(LAM, 1)]
    sol = sympy.solve(eqs, a)
    return sympy.Matrix(n, 4, [sol[s] for s in a])


def _moments(points, diagonal=4.0, scale=6.0):
    p = _as_float(points)
    n = len(p) - 1
    m = np.zeros_like(p)
    if n >= 2:
        system = diagonal * np.eye(n - 1) + np.eye(n - 1, k=1) + np.eye(n - 1, k=-1)
        m[1:-1] = np.linalg.solve(system, scale * (p[2:] - 2 * p[1:-1] + p[:-2]))
    return m


def _natural_point(points, u, coefficient_error=None):
    p = _as_float(points)
    n = len(p) - 1
    m = _moments(p)
    i = min(int(np.floor(u)), n - 1)
    t = u - i
    a0, a2, a3 = p[i], m[i] / 2, (m[i + 1] - m[i]) / 6
    a1 = p[i + 1] - p[i] - (2 * m[i] + m[i + 1]) / 6
    if coefficient_error == "a1":
        a1 = p[i + 1] - p[i] - (m[i] + 2 * m[i + 1]) / 6
    return a0 + a1 * t + a2 * t**2 + a3 * t**3


def _natural_point_swapped_a1(points, u):
    return _natural_point(points, u, "a1")


def _natural_point_no_clamp(points, u):           # u = n falls off the last segment
    p = _as_float(points)
    i = int(np.floor(u))
    if i >= len(p) - 1:
        return p[-1] * 0.0
    return _natural_point(p, u)


def _natural_point_linear(points, u):             # linear interpolation instead
    p = _as_float(points)
    i = min(int(np.floor(u)), len(p) - 2)
    t = u - i
    return (1 - t) * p[i] + t * p[i + 1]


def _clamped_system(points, start, end, diagonal=2.0, sign=1.0, natural=False):
    p = _as_float(points)
    n = len(p) - 1
    a = 4 * np.eye(n + 1) + np.eye(n + 1, k=1) + np.eye(n + 1, k=-1)
    r = np.zeros_like(p)
    r[1:-1] = 6 * (p[2:] - 2 * p[1:-1] + p[:-2])
    if natural:
        a[0], a[-1] = np.eye(n + 1)[0], np.eye(n + 1)[-1]
        return np.linalg.solve(a, r)
    a[0, 0] = a[-1, -1] = diagonal
    r[0] = 6 * sign * (p[1] - p[0] - _as_float(start))
    r[-1] = 6 * (_as_float(end) - (p[-1] - p[-2]))
    return np.linalg.solve(a, r)


def _clamped_as_natural(points, start, end):      # M_0 = M_n = 0 kept
    return _clamped_system(points, start, end, natural=True)


def _clamped_zero_tangents(points, start, end):   # the tangents never used
    zero = np.zeros(_as_float(points).shape[1])
    return _clamped_system(points, zero, zero)


def _clamped_end_diagonal_4(points, start, end):  # 4 on the end rows too
    return _clamped_system(points, start, end, diagonal=4.0)


def _clamped_start_sign(points, start, end):      # the start row's sign flipped
    return _clamped_system(points, start, end, sign=-1.0)


# ------------------------------------------------------------------ 03-hermite

M_H = sympy.Matrix([[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]])
BOUNDARY = sympy.Matrix([[0, 0, 0, 1], [1, 1, 1, 1], [0, 0, 1, 0], [3, 2, 1, 0]])


def _tangents_full_chord(points):                 # forgets the factor 1/2
    p = _as_float(points)
    t = np.empty_like(p)
    t[1:-1] = p[2:] - p[:-2]
    t[0], t[-1] = p[1] - p[0], p[-1] - p[-2]
    return t


def _tangents_zero_ends(points):                  # zero tangents at the ends
    p = _as_float(points)
    t = np.zeros_like(p)
    t[1:-1] = 0.5 * (p[2:] - p[:-2])
    return t


def _tangents_forward(points):                    # one-sided differences everywhere
    p = _as_float(points)
    t = np.empty_like(p)
    t[:-1] = p[1:] - p[:-1]
    t[-1] = p[-1] - p[-2]
    return t


def _hermite_interval(p0, p1, t0, t1, s, scale, m_h=None):
    m_h = HERMITE if m_h is None else m_h
    weights = np.array([s**3, s**2, s, 1.0]) @ m_h
    vectors = [_as_float(p0), _as_float(p1), scale * _as_float(t0), scale * _as_float(t1)]
    return sum(w * v for w, v in zip(weights, vectors))


HERMITE = np.array([[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]], float)


def _interval_unscaled(p0, p1, t0, t1, a, b, t):  # dP/dt used as dP/dλ
    return _hermite_interval(p0, p1, t0, t1, (t - a) / (b - a), 1.0)


def _interval_divided(p0, p1, t0, t1, a, b, t):   # tangents over the width
    return _hermite_interval(p0, p1, t0, t1, (t - a) / (b - a), 1.0 / (b - a))


def _interval_global_t(p0, p1, t0, t1, a, b, t):  # t put into eq. 7.10 as it is
    return _hermite_interval(p0, p1, t0, t1, t, b - a)


def _interval_transposed(p0, p1, t0, t1, a, b, t):  # M_H transposed
    return _hermite_interval(p0, p1, t0, t1, (t - a) / (b - a), b - a, HERMITE.T)


# ------------------------------------------------------------------ 04-bezier-curves


def _bernstein_plain(i, n, lam):
    return comb(n, i) * lam**i * (1 - lam) ** (n - i) if 0 <= i <= n else 0.0


def _slope_no_degree(i, n, lam):                  # forgets the chain rule's n
    return _bernstein_plain(i - 1, n - 1, lam) - _bernstein_plain(i, n - 1, lam)


def _slope_points_count(i, n, lam):               # n+1, the number of points
    return (n + 1) * (_bernstein_plain(i - 1, n - 1, lam) - _bernstein_plain(i, n - 1, lam))


def _slope_reversed(i, n, lam):                   # B_{i,n-1} - B_{i-1,n-1}
    return n * (_bernstein_plain(i, n - 1, lam) - _bernstein_plain(i - 1, n - 1, lam))


def _last_level(points, lam):
    level = _as_float(points)
    while len(level) > 2:
        level = (1 - lam) * level[:-1] + lam * level[1:]
    return level


def _tangent_unscaled(points, lam):               # Q_1 - Q_0 without the degree
    q = _last_level(points, lam)
    return ((1 - lam) * q[0] + lam * q[1], q[1] - q[0])


def _tangent_points_count(points, lam):           # len(points) as the degree
    q = _last_level(points, lam)
    return ((1 - lam) * q[0] + lam * q[1], len(points) * (q[1] - q[0]))


def _tangent_end_formula(points, lam):            # the end tangent n(P_1 - P_0) everywhere
    p = _as_float(points)
    q = _last_level(p, lam)
    return ((1 - lam) * q[0] + lam * q[1], (len(p) - 1) * (p[1] - p[0]))


BEZIER_M = sympy.Matrix([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]])
# (M_B is symmetric, so a transposed answer would be right; forgetting the binomials is not.)
BEZIER_NO_BINOMIAL = sympy.Matrix(4, 4, lambda r, i: sympy.expand(
    LAM**i * (1 - LAM) ** (3 - i)).coeff(LAM, 3 - r))


def _end_tangents_no_degree(points):              # forgets the factor n
    p = _as_float(points)
    return np.array([p[1] - p[0], p[-1] - p[-2]])


def _end_tangents_reversed(points):               # P_0 - P_1 (sign error)
    p = _as_float(points)
    n = len(p) - 1
    return np.array([n * (p[0] - p[1]), n * (p[-2] - p[-1])])


def _end_tangents_chord(points):                  # the chord P_n - P_0 at both ends
    p = _as_float(points)
    return np.array([p[-1] - p[0], p[-1] - p[0]])


def _levels(points, lam):
    levels = [_as_float(points)]
    while len(levels[-1]) > 1:
        level = levels[-1]
        levels.append((1 - lam) * level[:-1] + lam * level[1:])
    return levels


def _split_right_not_reversed(points, lam):
    levels = _levels(points, lam)
    return (np.array([lv[0] for lv in levels]), np.array([lv[-1] for lv in levels]))


def _split_swapped(points, lam):
    levels = _levels(points, lam)
    return (np.array([lv[-1] for lv in reversed(levels)]), np.array([lv[0] for lv in levels]))


def _split_as_array(points, lam):                 # one array instead of a tuple
    levels = _levels(points, lam)
    return np.array([[lv[0] for lv in levels], [lv[-1] for lv in reversed(levels)]])


# ------------------------------------------------------------------ 05-bezier-surfaces

GRID = np.array([
    [[0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [2.0, 0.0, 1.0], [3.0, 0.0, 0.0]],
    [[0.0, 1.0, 1.0], [1.0, 1.0, 3.0], [2.0, 1.0, 3.0], [3.0, 1.0, 1.0]],
    [[0.0, 2.0, 0.0], [1.0, 2.0, 1.0], [2.0, 2.0, 2.0], [3.0, 2.0, 0.5]],
])


def _bern(n, t):
    return np.array([comb(n, k) * t**k * (1 - t) ** (n - k) for k in range(n + 1)])


WEIGHTS = np.outer(_bern(2, 0.5), _bern(3, 0.25))


def _isocurve_wrong_axis(grid, gam):              # collapses the columns instead
    g = _as_float(grid)
    m = g.shape[0] - 1
    return np.einsum("i,ijk->jk", _bern(m, gam), g)


def _isocurve_first_column(grid, gam):            # ignores γ
    return _as_float(grid)[:, 0]


def _isocurve_reversed_weights(grid, gam):        # B_j(1-γ)
    g = _as_float(grid)
    return np.einsum("j,ijk->ik", _bern(g.shape[1] - 1, 1 - gam), g)


def _partial_derivatives(grid, lam, gam):
    g = _as_float(grid)
    m, n = g.shape[0] - 1, g.shape[1] - 1

    def slope(k, x):
        low = np.concatenate([[0.0], _bern(k - 1, x), [0.0]])
        return k * (low[:-1] - low[1:])

    return (np.einsum("i,j,ijk->k", slope(m, lam), _bern(n, gam), g),
            np.einsum("i,j,ijk->k", _bern(m, lam), slope(n, gam), g))


def _normal_flipped(grid, lam, gam):              # ∂P/∂γ × ∂P/∂λ
    a, b = _partial_derivatives(grid, lam, gam)
    v = np.cross(b, a)
    return v / np.linalg.norm(v)


def _normal_unnormalised(grid, lam, gam):         # the cross product as it is
    a, b = _partial_derivatives(grid, lam, gam)
    return np.cross(a, b)


def _normal_of_the_net(grid, lam, gam):           # the control net's corner normal
    g = _as_float(grid)
    v = np.cross(g[1, 0] - g[0, 0], g[0, 1] - g[0, 0])
    return v / np.linalg.norm(v)


# ------------------------------------------------------------------ 06-bsplines


def _cox(i, order, knots, lam, base="half-open"):
    knots = [float(k) for k in knots]
    if order == 1:
        if base == "closed":
            return 1.0 if knots[i] <= lam <= knots[i + 1] else 0.0
        if base == "half-open-everywhere":
            return 1.0 if knots[i] <= lam < knots[i + 1] else 0.0
        last = max(j for j in range(len(knots) - 1) if knots[j] < knots[j + 1])
        if knots[i] <= lam < knots[i + 1]:
            return 1.0
        return 1.0 if i == last and lam == knots[i + 1] else 0.0
    value = 0.0
    if knots[i + order - 1] > knots[i]:
        value += (lam - knots[i]) / (knots[i + order - 1] - knots[i]) * _cox(
            i, order - 1, knots, lam, base)
    if knots[i + order] > knots[i + 1]:
        value += (knots[i + order] - lam) / (knots[i + order] - knots[i + 1]) * _cox(
            i + 1, order - 1, knots, lam, base)
    return value


def _slope(i, order, knots, lam, base="half-open", factor=None, sign=1.0):
    t = [float(k) for k in knots]
    value = 0.0
    if t[i + order - 1] > t[i]:
        value += sign * _cox(i, order - 1, t, lam, base) / (t[i + order - 1] - t[i])
    if t[i + order] > t[i + 1]:
        value -= sign * _cox(i + 1, order - 1, t, lam, base) / (t[i + order] - t[i + 1])
    return (order - 1 if factor is None else factor) * value


def _slope_closed(i, order, knots, lam):          # the chapter's closed base case
    return _slope(i, order, knots, lam, base="closed")


def _slope_order_factor(i, order, knots, lam):    # d in front instead of d-1
    return _slope(i, order, knots, lam, factor=order)


def _slope_signs_swapped(i, order, knots, lam):   # B_{i+1} first
    return _slope(i, order, knots, lam, sign=-1.0)


def _clamped(breaks, order, ends, interior=1):
    b = [float(x) for x in breaks]
    if len(b) < 2 or any(x >= y for x, y in zip(b, b[1:])):
        raise ValueError("breaks must increase")
    return np.array([b[0]] * ends + [x for x in b[1:-1] for _ in range(interior)]
                    + [b[-1]] * ends)


def _clamped_degree_ends(breaks, order):          # ends repeated d-1 times (the degree)
    return _clamped(breaks, order, order - 1)


def _clamped_extra_end(breaks, order):            # d+1 copies of each end
    return _clamped(breaks, order, order + 1)


def _clamped_double_inner(breaks, order):         # interior breaks twice
    return _clamped(breaks, order, order, interior=2)


def _clamped_unit(breaks, order):                 # rescaled to [0, 1]
    b = [float(x) for x in breaks]
    return (_clamped(b, order, order) - b[0]) / (b[-1] - b[0])


def _closed_blend(points, order, lam, extra, knots_kind="uniform", shift=True):
    p = _as_float(points)
    wrapped = np.vstack([p, p[:extra]])
    m = len(wrapped)
    if knots_kind == "uniform":
        t = [float(k) for k in range(m + order)]
        x = lam + (order - 1 if shift else 0)
    else:                                         # clamped on 0 ... m-d+1
        end = m - order + 1
        t = [0.0] * order + [float(k) for k in range(1, end)] + [float(end)] * order
        x = lam * end / len(p)
    return np.array([_cox(i, order, t, x, "half-open-everywhere" if knots_kind == "uniform"
                          else "half-open") for i in range(m)]) @ wrapped


def _closed_clamped_knots(points, order, lam):    # open-uniform knots pin the ends
    return _closed_blend(points, order, lam, order - 1, knots_kind="open-uniform")


def _closed_unwrapped(points, order, lam):        # P_n never blended with P_0
    return _closed_blend(points, order, lam, 0)


def _closed_no_shift(points, order, lam):         # λ not moved to the domain's start
    return _closed_blend(points, order, lam, order - 1, shift=False)


def _domain_off_by_one(knots, order):
    n_control = len(knots) - order
    return (float(knots[order]), float(knots[n_control + 1]))


def _domain_whole(knots, order):
    return (float(knots[0]), float(knots[-1]))


def _domain_ends_at_n(knots, order):             # λ_n instead of λ_{n+1}
    n = len(knots) - order - 1
    return (float(knots[order - 1]), float(knots[n]))


def _affected_all_spans(i, n_control, order):     # forgets the domain
    return list(range(i, i + order))


def _affected_one_short(i, n_control, order):
    n = n_control - 1
    return [j for j in range(i, i + order - 1) if order - 1 <= j <= n]


def _affected_centered(i, n_control, order):      # spans around i, clipped
    n = n_control - 1
    return [j for j in range(i - order // 2, i + order // 2 + 1) if order - 1 <= j <= n]


# ------------------------------------------------------------------ 07-fractals


def _midpoint_fixed_spread(depth, roughness, seed):   # never shrinks the spread
    rng = np.random.default_rng(seed)
    h = np.zeros(2)
    for _ in range(depth):
        mid = 0.5 * (h[:-1] + h[1:]) + rng.normal(0.0, roughness, h.size - 1)
        out = np.empty(2 * h.size - 1)
        out[0::2], out[1::2] = h, mid
        h = out
    return h


def _midpoint_no_mean(depth, roughness, seed):        # displaces from 0, not the mean
    rng = np.random.default_rng(seed)
    h = np.zeros(2)
    for level in range(1, depth + 1):
        mid = rng.normal(0.0, roughness**level, h.size - 1)
        out = np.empty(2 * h.size - 1)
        out[0::2], out[1::2] = h, mid
        h = out
    return h


def _midpoint_off_by_one_level(depth, roughness, seed):   # spread r**(k-1)
    rng = np.random.default_rng(seed)
    h = np.zeros(2)
    for level in range(depth):
        mid = 0.5 * (h[:-1] + h[1:]) + rng.normal(0.0, roughness**level, h.size - 1)
        out = np.empty(2 * h.size - 1)
        out[0::2], out[1::2] = h, mid
        h = out
    return h


FRACTAL_NAMES = ("Cantor set", "Heighway dragon curve",
                 "Koch curve with each tent flipped up or down by a coin toss",
                 "mountain profile by midpoint displacement",
                 "attractor of maps that halve x and quarter y",
                 "limit set of inversions in four touching circles")
FRACTALS = dict(zip(FRACTAL_NAMES, ("self-similar", "self-similar", "statistically self-similar",
                                    "statistically self-affine", "self-affine", "invariant")))


def _power_orbit(z, c, power, max_iter, radius=2.0, first=0):
    for k in range(first, max_iter + first):
        if abs(z) > radius:
            return k
        z = z**power + c
    return max_iter


def _power_squares(z0, c, power, max_iter):               # always z*z
    return _power_orbit(complex(z0), c, 2, max_iter)


def _power_from_zero(z0, c, power, max_iter):             # the Mandelbrot start z = 0
    return _power_orbit(0j, c, power, max_iter)


def _power_one_based(z0, c, power, max_iter):             # counts from 1
    return _power_orbit(complex(z0), c, power, max_iter, first=1)


def _power_radius_one(z0, c, power, max_iter):            # the unit disc
    return _power_orbit(complex(z0), c, power, max_iter, radius=1.0)


# ------------------------------------------------------------------ 08-review


def _to_bezier_no_third(p0, p1, t0, t1):                # tangents not divided by 3
    p0, p1, t0, t1 = (_as_float(v) for v in (p0, p1, t0, t1))
    return np.array([p0, p0 + t0, p1 - t1, p1])


def _to_bezier_sign(p0, p1, t0, t1):                    # + T_1 / 3 at the end
    p0, p1, t0, t1 = (_as_float(v) for v in (p0, p1, t0, t1))
    return np.array([p0, p0 + t0 / 3, p1 + t1 / 3, p1])


def _to_bezier_geometry(p0, p1, t0, t1):                # the geometry vector itself
    return np.array([_as_float(v) for v in (p0, p1, t0, t1)])


# ------------------------------------------------------------------ 09-joins-and-smoothness

def _bezier_derivatives(points, lam):
    p = _as_float(points)
    d1, d2 = 3 * np.diff(p, axis=0), 6 * np.diff(p, 2, axis=0)
    first = (1 - lam) ** 2 * d1[0] + 2 * lam * (1 - lam) * d1[1] + lam**2 * d1[2]
    return first, (1 - lam) * d2[0] + lam * d2[1]


def _cross_norm(a, b):
    return abs(a[0] * b[1] - a[1] * b[0]) if len(a) == 2 else np.linalg.norm(np.cross(a, b))


def _curvature_squared_speed(points, lam):        # |P'|² in the denominator, not |P'|³
    first, second = _bezier_derivatives(points, lam)
    return float(_cross_norm(first, second) / np.linalg.norm(first) ** 2)


def _curvature_polygon(points, lam):              # the legs, without the factors 3 and 6
    p = _as_float(points)
    d1, d2 = np.diff(p, axis=0), np.diff(p, 2, axis=0)
    first = (1 - lam) ** 2 * d1[0] + 2 * lam * (1 - lam) * d1[1] + lam**2 * d1[2]
    second = (1 - lam) * d2[0] + lam * d2[1]
    return float(_cross_norm(first, second) / np.linalg.norm(first) ** 3)


def _classify(first, second, collinear):
    p, q = _as_float(first), _as_float(second)
    if np.linalg.norm(q[0] - p[3]) > 1e-9:
        return "gap"
    leg_p, leg_q = p[3] - p[2], q[1] - q[0]
    if np.allclose(leg_p, leg_q):
        same = np.allclose(p[1] - 2 * p[2] + p[3], q[0] - 2 * q[1] + q[2])
        return "C2" if same else "C1"
    return "G1" if collinear(leg_p, leg_q) else "C0"


def _classify_no_g1(first, second):               # forgets geometric continuity
    return _classify(first, second, lambda a, b: False)


def _classify_either_way(first, second):          # counts a leg that turns back as G1
    return _classify(first, second, lambda a, b: abs(abs(a @ b) - np.linalg.norm(a) *
                                                     np.linalg.norm(b)) < 1e-9)


def _newton_parts(points, target, lam):
    p = _as_float(points)
    weights = [(1 - lam) ** 3, 3 * lam * (1 - lam) ** 2, 3 * lam**2 * (1 - lam), lam**3]
    gap = sum(w * x for w, x in zip(weights, p)) - _as_float(target)
    first, second = _bezier_derivatives(points, lam)
    return gap, first, second


def _curvature_no_cross(points, lam):             # |P''| / |P'|², no cross product
    first, second = _bezier_derivatives(points, lam)
    return float(np.linalg.norm(second) / np.linalg.norm(first) ** 2)


def _classify_weakest(first, second):             # G1 before checking equal legs
    p, q = _as_float(first), _as_float(second)
    if np.linalg.norm(q[0] - p[3]) > 1e-9:
        return "gap"
    a, b = p[3] - p[2], q[1] - q[0]
    if abs(a[0] * b[1] - a[1] * b[0]) < 1e-9 and a @ b > 0:
        return "G1"
    return "C0"


def _newton_correction(points, target, lam):     # returns the step, not the new λ
    gap, first, second = _newton_parts(points, target, lam)
    return float(gap @ first / (first @ first + gap @ second))


def _newton_gauss(points, target, lam):           # drops the (P - Q)·P'' term
    gap, first, _ = _newton_parts(points, target, lam)
    return float(lam - gap @ first / (first @ first))


def _newton_sign(points, target, lam):            # steps the wrong way
    gap, first, second = _newton_parts(points, target, lam)
    return float(lam + gap @ first / (first @ first + gap @ second))


JOIN_P = np.array([[0.0, 0.0], [1.0, 2.0], [2.5, 2.0], [3.0, 0.5]])


WRONG = {
    # 01-definitions
    "definitions-classify-curves": [
        lambda: dict(CURVES, **{"Catmull-Rom spline": "approximating"}),   # "spline" as B-spline
        lambda: dict(CURVES, **{"control graph": "approximating"}),
        lambda: dict(CURVES, **{"rational Bézier curve": "interpolating"}),  # weights pull it on
        lambda: dict(CURVES, **{"closed B-spline curve": "interpolating"}),
    ],
    "definitions-spline-continuity": [
        lambda: {"the position", "the first derivative"},
        lambda: {"the position", "the first derivative", "the second derivative",
                 "the third derivative"},
        lambda: "the second derivative",
    ],
    "definitions-control-graph": [_length_closed, _length_squared, _length_end_to_end],
    "definitions-blending-weights": [
        lambda: np.array([comb(3, i) * 0.75**i * 0.25 ** (3 - i) for i in range(4)]),
        lambda: np.array([0.25**i * 0.75 ** (3 - i) for i in range(4)]),
        lambda: np.array([comb(3, i) * 0.25**i * 0.75 ** (3 - i) for i in range(3)]),
    ],
    "definitions-blending-partition": [
        lambda: {"Bernstein polynomials B_{i,n} (eq. 7.12)"},
        lambda: {"Bernstein polynomials B_{i,n} (eq. 7.12)",
                 "Hermite blending functions H_0 ... H_3 (eq. 7.10)",
                 "B-spline blending functions B_{i,d} on the domain (eq. 7.17)"},
        lambda: {"Bernstein polynomials B_{i,n} (eq. 7.12)", "the monomials 1, λ, λ², λ³ (eq. 7.5)",
                 "B-spline blending functions B_{i,d} on the domain (eq. 7.17)"},
    ],
    # 02-natural-splines
    "natural-equation-count": [
        lambda: (6, 24, 20, 4),          # counts points, not segments
        lambda: (5, 20, 12, 8),          # three conditions per interior point
        lambda: (5, 20, 16),
        lambda: (5, 20, 16, 2),          # the end positions forgotten
    ],
    "natural-coefficients": [
        lambda: _natural_matrix([1, 3, 2, 0]).T,
        lambda: _natural_matrix([1, 3, 2, 0], clamp=True),
        lambda: _natural_matrix([1, 3, 2, 0])[:, ::-1],          # a_3 ... a_0
    ],
    "natural-clamped-moments": [_clamped_as_natural, _clamped_zero_tangents,
                                _clamped_end_diagonal_4, _clamped_start_sign],
    "natural-spline-point": [_natural_point_swapped_a1, _natural_point_no_clamp,
                             _natural_point_linear],
    "natural-local-control": [lambda: "only segments 1 and 2", lambda: "segments 0 to 3",
                              lambda: "only segment 2"],
    "natural-end-condition": [lambda: "the first derivative is 0 at P_0 and P_n",
                              lambda: "the curve is closed (P_n joins P_0 smoothly)",
                              lambda: "the third derivative is continuous at P_1 and P_{n-1}"],
    # 03-hermite
    "hermite-matrix": [lambda: M_H.T, lambda: BOUNDARY, lambda: M_H[::-1, :]],
    "hermite-blending": [
        lambda: tuple(sympy.Matrix([[1, LAM, LAM**2, LAM**3]]) * M_H),
        lambda: (2 * LAM**3 - 3 * LAM**2 + 1, -2 * LAM**3 + 3 * LAM**2,
                 LAM**3 - LAM**2, LAM**3 - 2 * LAM**2 + LAM),       # H_2, H_3 swapped
        lambda: tuple(sympy.Matrix([[LAM**3, LAM**2, LAM, 1]]) * M_H.T),
    ],
    "hermite-segment-interval": [_interval_unscaled, _interval_divided, _interval_global_t,
                                 _interval_transposed],
    "hermite-catmull-rom": [_tangents_full_chord, _tangents_zero_ends, _tangents_forward],
    "hermite-local-control": [lambda: "only segment 2", lambda: "every segment",
                              lambda: "segments 1, 2 and 3"],
    "hermite-continuity": [lambda: "C2", lambda: "C0 only", lambda: "G1 but not C1"],
    # 04-bezier-curves
    "bezier-bernstein-1-3": [lambda: 3 * LAM**2 * (1 - LAM), lambda: LAM * (1 - LAM) ** 2,
                             lambda: 3 * LAM * (1 - LAM)],
    "bezier-bernstein-derivative": [_slope_no_degree, _slope_points_count, _slope_reversed],
    "bezier-point-tangent": [_tangent_unscaled, _tangent_points_count, _tangent_end_formula],
    "bezier-matrix": [lambda: BEZIER_NO_BINOMIAL, lambda: BEZIER_M[::-1, :], lambda: -BEZIER_M],
    "bezier-end-tangents": [_end_tangents_no_degree, _end_tangents_reversed,
                            _end_tangents_chord],
    "bezier-properties": [
        lambda: {"its degree is one less than the number of control points",
                 "it passes through the first and the last control point",
                 "it passes through every control point",
                 "it lies inside the convex hull of its control points"},
        lambda: {"its degree is one less than the number of control points",
                 "it passes through the first and the last control point",
                 "its end tangents lie along the first and the last leg of the control graph",
                 "it lies inside the convex hull of its control points",
                 "moving one control point changes only a part of the curve near that point"},
        lambda: {"it passes through the first and the last control point"},
        # the list of 7.4.2 taken for every curve: degree and end
        # tangents fail for repeated control points
        lambda: {"its degree is one less than the number of control points",
                 "it passes through the first and the last control point",
                 "its end tangents lie along the first and the last leg of the control graph",
                 "it lies inside the convex hull of its control points"},
    ],
    "bezier-split": [_split_right_not_reversed, _split_swapped, _split_as_array],
    # 05-bezier-surfaces
    "surface-normal": [_normal_flipped, _normal_unnormalised, _normal_of_the_net],
    "surface-corners": [
        lambda: {"P_{0,0}", "P_{m,n}"},
        lambda: {"every control point on the border of the grid"},
        lambda: {"P_{0,0}", "P_{0,n}", "P_{m,0}", "P_{m,n}", "P_{1,1}"},
    ],
    "surface-boundary-curve": [lambda: GRID[0], lambda: GRID[:, -1], lambda: GRID[0, :3]],
    "surface-weights": [lambda: WEIGHTS.T, lambda: np.outer(_bern(2, 0.25), _bern(3, 0.5)),
                        lambda: np.add.outer(_bern(2, 0.5), _bern(3, 0.25))],
    "surface-isocurve": [_isocurve_wrong_axis, _isocurve_first_column,
                         _isocurve_reversed_weights],
    # 06-bsplines
    "bspline-basis-derivative": [_slope_closed, _slope_order_factor, _slope_signs_swapped],
    "bspline-clamped-knots": [_clamped_degree_ends, _clamped_extra_end, _clamped_double_inner,
                              _clamped_unit],
    "bspline-domain": [_domain_off_by_one, _domain_whole, _domain_ends_at_n],
    "bspline-closed-point": [_closed_clamped_knots, _closed_unwrapped, _closed_no_shift],
    "bspline-property-counts": [lambda: (3, 1, 0, 5, 3, 2),      # order taken for the degree
                                lambda: (2, 1, 1, 5, 3, 2),      # the double knot as simple
                                lambda: (2, 1, 0, 6, 3, 2),      # the empty span counted
                                lambda: (2, 1, 0, 5, 3, 3)],     # P_3 given d sections
    "bspline-sections-affected": [_affected_all_spans, _affected_one_short,
                                  _affected_centered],
    "bspline-bezier-case": [lambda: "the natural spline through the same points",
                            lambda: "a curve of degree n+1", lambda: "the control graph itself"],
    "bspline-endpoints": [lambda: {"P_0", "P_1", "P_5", "P_6"}, lambda: "none of them",
                          lambda: {"all of them"}],
    # 07-fractals
    "fractals-why": [lambda: "fractals are smooth, so they are easier to shade than polygons",
                     lambda: "a fractal is the exact solution of the physical equations of "
                             "clouds and rivers",
                     lambda: "fractals replace the projection of 3D objects onto the 2D screen"],
    "fractals-properties": [lambda: {"self-similarity"},
                            lambda: {"self-similarity", "infinite detail", "smoothness"},
                            lambda: {"self-similarity", "infinite detail",
                                     "a closed-form equation"}],
    "fractals-type-fern": [lambda: "self-similar", lambda: "statistically self-affine",
                           lambda: "invariant"],
    "fractals-classify": [
        lambda: dict(FRACTALS, **{FRACTAL_NAMES[2]: "self-similar"}),      # randomness missed
        lambda: dict(FRACTALS, **{FRACTAL_NAMES[3]: "statistically self-similar"}),
        lambda: dict(FRACTALS, **{FRACTAL_NAMES[4]: "self-similar"}),      # affine as similar
        lambda: dict(FRACTALS, **{FRACTAL_NAMES[5]: "self-similar"}),      # inversion as copies
        lambda: dict(FRACTALS, **{FRACTAL_NAMES[1]: "self-affine"}),
        lambda: dict(FRACTALS, **{FRACTAL_NAMES[0]: "statistically self-similar"}),
    ],
    "fractals-invariant-kind": [
        # the Mandelbrot set filed as an invariant self-squaring fractal (it is a set of
        # parameters c, not sent onto itself by any one z -> z² + c)
        lambda: {"Mandelbrot set": "self-squaring", "Julia set": "self-squaring",
                 "Apollonian gasket": "self-inverse"},
        lambda: {"Mandelbrot set": "self-squaring", "Julia set": "self-inverse",
                 "Apollonian gasket": "self-inverse"},
        lambda: {"Mandelbrot set": "not invariant", "Julia set": "not invariant",
                 "Apollonian gasket": "self-inverse"},
        lambda: {"Mandelbrot set": "self-inverse", "Julia set": "self-inverse",
                 "Apollonian gasket": "self-squaring"},
    ],
    "fractals-dimensions": [
        lambda: (log(3) / log(4), log(2) / log(3), log(3) / log(2)),   # log s / log N
        lambda: (4 / 3, 3 / 2, 2 / 3),                                 # N s^-1 ratios
        lambda: (log(4) / log(3), log(3) / log(2)),
    ],
    "fractals-midpoint": [_midpoint_fixed_spread, _midpoint_no_mean,
                          _midpoint_off_by_one_level],
    "fractals-power-escape": [_power_squares, _power_from_zero, _power_one_based,
                              _power_radius_one],
    # 08-review
    "review-hermite-to-bezier": [_to_bezier_no_third, _to_bezier_sign, _to_bezier_geometry],
    "review-continuity": [
        lambda: {"natural spline": "C2", "Hermite spline with given tangents": "C2",
                 "cubic B-spline with simple knots": "C2",
                 "two cubic Bézier curves joined end to start": "C0"},
        lambda: {"natural spline": "C2", "Hermite spline with given tangents": "C1",
                 "cubic B-spline with simple knots": "C1",
                 "two cubic Bézier curves joined end to start": "C1"},
        lambda: {"natural spline": "C2", "Hermite spline with given tangents": "C1",
                 "cubic B-spline with simple knots": "C2",
                 "two cubic Bézier curves joined end to start": "C1"},
    ],
    "review-local-control": [lambda: {"B-spline curve"},
                             lambda: {"Hermite spline", "Bézier curve", "B-spline curve"},
                             lambda: {"natural spline", "Hermite spline", "B-spline curve"}],
    "review-degrees": [lambda: (6, 3, 3), lambda: (5, 3, 3), lambda: (5, 4, 2)],
    "review-blending-match": [
        lambda: {"nCi λ^i (1-λ)^(n-i)": "B-spline curve", "2λ³ - 3λ² + 1": "Hermite spline",
                 "the Cox-de Boor recursion": "Bézier curve",
                 "a 4n x 4n linear system fixes the coefficients": "natural spline"},
        lambda: {"nCi λ^i (1-λ)^(n-i)": "Bézier curve", "2λ³ - 3λ² + 1": "natural spline",
                 "the Cox-de Boor recursion": "B-spline curve",
                 "a 4n x 4n linear system fixes the coefficients": "Hermite spline"},
        lambda: {"nCi λ^i (1-λ)^(n-i)": "Bézier curve", "2λ³ - 3λ² + 1": "Hermite spline",
                 "the Cox-de Boor recursion": "natural spline",
                 "a 4n x 4n linear system fixes the coefficients": "B-spline curve"},
    ],
    # 09-joins-and-smoothness
    "joins-curvature": [_curvature_squared_speed, _curvature_polygon, _curvature_no_cross],
    "joins-classify": [_classify_no_g1, _classify_either_way, _classify_weakest],
    "joins-collinear-leg": [lambda: JOIN_P[3] + (JOIN_P[3] - JOIN_P[2]) / 2.0,   # 1/β
                            lambda: JOIN_P[3] - 2.0 * (JOIN_P[3] - JOIN_P[2]),   # backwards
                            lambda: 2 * JOIN_P[3] - JOIN_P[2]],                  # the C1 leg
    "joins-c2-point": [lambda: JOIN_P[1] - 2 * JOIN_P[2] + 2 * JOIN_P[3],  # Q_0 - 2Q_1 forgotten
                       lambda: 2 * JOIN_P[3] - JOIN_P[1],                  # a mirror of P_1
                       lambda: 3 * JOIN_P[3] - 2 * JOIN_P[2]],             # straight on
    "joins-newton-step": [_newton_gauss, _newton_sign, _newton_correction],
    "joins-comb": [lambda: "the natural spline", lambda: "the cubic B-spline",
                   lambda: "all three"],
    "joins-frames": [lambda: "neither normal changes",
                     lambda: "the rotation-minimising normal flips to the other side",
                     lambda: "both normals flip to the other side"],
}


# ------------------------------------------------- 10-bspline-algorithms-and-nurbs


def _span(knots, order, n_points, lam):
    spans = [j for j in range(order - 1, n_points) if knots[j] < knots[j + 1]]
    return max([s for s in spans if knots[s] <= lam] or spans[:1])


def _de_boor(points, order, knots, lam, offset=0, swap=False):
    points, knots = _as_float(points), [float(k) for k in knots]
    j = _span(knots, order, len(points), lam)
    work = [points[i] for i in range(j - order + 1, j + 1)]
    for r in range(1, order):
        alphas = [(lam - knots[i]) / (knots[i + order - r + offset] - knots[i])
                  for i in range(j - order + 1 + r, j + 1)]
        if swap:
            alphas = [1 - a for a in alphas]
        work = [(1 - a) * left + a * right for left, right, a in zip(work[:-1], work[1:], alphas)]
    return work[0]


def _rational_unweighted(points, weights, order, knots, lam):   # weights dropped
    return _de_boor(points, order, knots, lam)


def _rational_not_projected(points, weights, order, knots, lam):  # Σ N w P, undivided
    w = _as_float(weights)
    return _de_boor(_as_float(points) * w[:, None], order, knots, lam)


def _rational_total_weight(points, weights, order, knots, lam):   # divided by Σ w_i
    w = _as_float(weights)
    return _de_boor(_as_float(points) * w[:, None], order, knots, lam) / w.sum()


def _boehm(points, order, knots, knot, offset=0, start=0, keep_knots=False):
    points, knots = _as_float(points), np.asarray(knots, dtype=float)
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


def _boehm_order(points, order, knots, knot):            # λ_{i+d} instead of λ_{i+p}
    return _boehm(points, order, knots, knot, offset=1)


def _boehm_one_early(points, order, knots, knot):      # blends from i = k-p, one too early
    return _boehm(points, order, knots, knot, start=1)


def _boehm_old_knots(points, order, knots, knot):        # forgets to insert the knot
    return _boehm(points, order, knots, knot, keep_knots=True)


def _rational_undivided(points, weights, lam):           # forgets the denominator
    points = _as_float(points)
    n = len(points) - 1
    blend = np.array([comb(n, i) * lam**i * (1 - lam) ** (n - i) for i in range(n + 1)])
    return (blend * np.asarray(weights, dtype=float)) @ points


def _rational_weight_sum(points, weights, lam):          # divides by Σ w_j, not Σ w_j B_j
    return _rational_undivided(points, weights, lam) / np.sum(weights)


def _rational_squared(points, weights, lam):             # squares the weights
    points, weights = _as_float(points), np.asarray(weights, dtype=float) ** 2
    n = len(points) - 1
    blend = np.array([comb(n, i) * lam**i * (1 - lam) ** (n - i) for i in range(n + 1)])
    return (blend * weights) @ points / (blend * weights).sum()


def _chord_unscaled(points):                             # not divided by the total length
    steps = np.linalg.norm(np.diff(_as_float(points), axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(steps)])


def _chord_squared(points):                              # squared distances
    steps = (np.diff(_as_float(points), axis=0) ** 2).sum(axis=1)
    return np.concatenate([[0.0], np.cumsum(steps)]) / steps.sum()


def _chord_uniform(points):                              # equal steps
    return np.linspace(0.0, 1.0, len(points))


WRONG.update({
    "nurbs-rational-de-boor": [_rational_unweighted, _rational_not_projected,
                               _rational_total_weight],
    "nurbs-knot-insertion": [_boehm_order, _boehm_one_early, _boehm_old_knots],
    "nurbs-insertion-by-hand": [
        lambda: np.array([[0.0, 0.0], [1.0, 2.0], [4.0, 4.0], [7.0, 2.0], [8.0, 0.0]]),
        lambda: np.array([[0.0, 0.0], [2.0, 4.0], [4.0, 4.0], [7.0, 2.0], [8.0, 0.0]]),
        lambda: np.array([[0.0, 0.0], [2.0, 4.0], [5.0, 4.0], [8.0, 0.0]]),   # no point added
    ],
    "nurbs-arc-weights": [lambda: (1.0, -0.5, 1.0),                  # cos δ, not cos(δ/2)
                          lambda: (1.0, 2 ** -0.5, 1.0),             # the quarter circle's
                          lambda: (1.0, 0.5, 0.5)],
    "nurbs-rational-bezier-point": [_rational_undivided, _rational_weight_sum,
                                    _rational_squared],
    "nurbs-bezier-pieces": [lambda: (5, 20), lambda: (8, 16), lambda: (4, 13)],
    "nurbs-chord-parameters": [_chord_unscaled, _chord_squared, _chord_uniform],
    "nurbs-equal-weights": [lambda: "the B-spline with every control point multiplied by 3",
                            lambda: "no curve: the weights must sum to 1",
                            lambda: "a circle through the control points"],
})


# ------------------------------------------------- answers given with an explorer

def _hill_with(change):
    u, v = np.meshgrid(np.linspace(0.0, 3.0, 4), np.linspace(0.0, 3.0, 4), indexing="ij")
    heights = np.array([[0.0, 0.5, 0.5, 0.0], [0.5, 2.5, 1.5, 0.5],
                        [0.5, 1.0, 2.5, 0.5], [0.0, 0.5, 0.5, 0.0]])
    grid = np.stack([u, v, heights], axis=-1)
    change(grid)
    return grid.tolist()


_START = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.0], [7.0, 3.0],
          [8.5, 1.0], [10.0, 2.5]]
_J = [[0.0, 0.0], [1.0, 2.0], [2.5, 2.0], [3.0, 0.5]]
_LEG = np.subtract(_J[3], _J[2])
_THROUGH = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.0]])


def _through_at(lam):
    """Move P_2 so that the curve passes through (3, 3) at ``lam`` (not at ½)."""
    p = _THROUGH.copy()
    weights = np.array([comb(4, i) * lam**i * (1 - lam) ** (4 - i) for i in range(5)])
    p[2] = (np.array([3.0, 3.0]) - (weights @ p - weights[2] * p[2])) / weights[2]
    return p.tolist()


WRONG.update({
    "joins-g1-explorer": [
        lambda: _J + [(_J[3] + _LEG).tolist(), [5.0, -1.0], [6.0, 0.0]],        # C1
        lambda: _J + [(_J[3] - 2 * _LEG).tolist(), [5.0, -1.0], [6.0, 0.0]],    # a cusp
        lambda: _J + [[4.0, 1.5], [5.0, 1.0], [6.0, 0.0]],                      # as it came
    ],
    "bezier-through-point-explorer": [
        lambda: [[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.5], [6.0, 1.0]],   # P_2 on T
        lambda: _through_at(0.7),                                              # T at λ = 0.7
        lambda: [[3.0, 3.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.0]],   # P_0 moved
    ],
    "bspline-start-explorer": [
        lambda: {"points": _START, "order": 2, "knots": [float(k) for k in range(10)]},
        lambda: [0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],  # d-1 copies
        lambda: [float(k) for k in range(12)],                                 # uniform kept
    ],
    "nurbs-quarter-circle-explorer": [
        lambda: [1.0, 1.0, 1.0],
        lambda: [1.0, 2.0, 1.0],
        lambda: [1.0, 0.5, 1.0],                                               # cos² 45°
    ],
    "surface-centre-explorer": [
        lambda: _hill_with(lambda g: g[1:3, 1:3, 2].fill(2.0)),               # inner at z = 2
        lambda: _hill_with(lambda g: g[1, 1].__setitem__(slice(0, 3), [1.5, 1.5, 6.0])),
        lambda: _hill_with(lambda g: g[0, :, 2].__iadd__(3.0)),                 # border raised
    ],
    "natural-straight-explorer": [
        lambda: [[0.0, 0.0], [1.0, 1.0], [2.5, 2.5], [3.0, 3.0]],              # on the line
        lambda: [[0.0, 0.0], [1.0, 1.0], [2.5, 0.5], [3.0, 3.0]],              # as it came
        lambda: [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 4.0]],              # P_3 moved
    ],
    "hermite-straight-explorer": [
        lambda: [[0.0, 0.0], [0.0, 0.0]],                                      # at rest
        lambda: [[8.0, 4.0], [8.0, 4.0]],                                      # twice as long
        lambda: [[2.0, 2.0], [2.0, -2.0]],                                     # as it came
    ],
    "fractals-minibrot-explorer": [
        lambda: {"center": [-0.6, 0.0], "zoom": 1.0},
        lambda: {"center": [-0.1, 0.2], "zoom": 10.0},                         # main cardioid
        lambda: {"center": [-1.7549, 0.0], "zoom": 1e4},                       # inside the copy
        lambda: {"center": [-1.9408, 0.0], "zoom": 3.0},                       # copies too small
    ],
})


# ------------------------------------------------------------------ 11-surfaces

def _dome():
    from course.nurbs import NURBSCurve
    from course.quadrics import revolve

    profile = NURBSCurve([[3.0, 0.0], [3.0, 2.0], [0.0, 2.0]], [1.0, 0.6, 1.0], order=3)
    return revolve(profile, ((1.0, 0.0, -1.0), (0.0, 1.0, 1.0)))


def _pole_cross_product():                        # the formula at the pole itself
    surface = _dome()
    return tuple(np.cross(surface(0.3, 1.0, nu=(1, 0)), surface(0.3, 1.0, nu=(0, 1))))


def _pole_inward():                               # the limit, turned inside out
    surface = _dome()
    n = np.cross(surface(0.3, 1.0 - 1e-7, nu=(1, 0)), surface(0.3, 1.0 - 1e-7, nu=(0, 1)))
    return tuple(-n / np.linalg.norm(n))


def _de_boor(control, order, knots, lam, closed_end=True):
    control, t = np.asarray(control, dtype=float), np.asarray(knots, dtype=float)
    n, p = len(control) - 1, order - 1
    k = int(np.searchsorted(t, lam, side="right")) - 1
    if k > n:
        if not closed_end:                        # half-open last span: nothing there
            return np.zeros(control.shape[1])
        k = n
    k = max(k, p)
    d = [control[j].copy() for j in range(k - p, k + 1)]
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):
            i = j + k - p
            alpha = (lam - t[i]) / (t[i + p - r + 1] - t[i])
            d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j]
    return d[p]


def _even(order, count, top):
    inner = np.linspace(0.0, top, count - order + 2)[1:-1]
    return np.concatenate([np.zeros(order), inner, np.full(order, top)])


def _grid_point(points, order_u, order_v, knots_u, knots_v, u, v, closed_end=True):
    grid = np.asarray(points, dtype=float)
    rows = [_de_boor(grid[:, j], order_u, knots_u, u, closed_end) for j in range(grid.shape[1])]
    return _de_boor(rows, order_v, knots_v, v, closed_end)


def _grid_even_knots(points, order_u, order_v, knots_u, knots_v, u, v):
    grid = np.asarray(points, dtype=float)
    return _grid_point(grid, order_u, order_v, _even(order_u, grid.shape[0], knots_u[-1]),
                       _even(order_v, grid.shape[1], knots_v[-1]), u, v)


def _grid_swapped(points, order_u, order_v, knots_u, knots_v, u, v):
    return _grid_point(points, order_u, order_v, knots_u, knots_v, v, u)


def _grid_open_end(points, order_u, order_v, knots_u, knots_v, u, v):
    return _grid_point(points, order_u, order_v, knots_u, knots_v, u, v, closed_end=False)


WRONG.update({
    "surfaces-pole-normal": [_pole_cross_product, _pole_inward,
                             lambda: (0.0, 1.0, 1.0)],                  # the axis as written
    "surfaces-de-boor-grid": [_grid_even_knots, _grid_swapped, _grid_open_end],
    "surfaces-flat-facets": [lambda: 141,                               # cos(2π/n)
                             lambda: 6284,                              # the chord's length
                             lambda: 70],                               # rounded down
    "surfaces-cylinder-lambert": [lambda: (45.0, 1.0),                  # faces the light
                                  lambda: (45.0, float(np.sqrt(2.0 / 3.0))),  # no ambient
                                  lambda: (225.0, 0.2 + 0.8 * float(np.sqrt(2.0 / 3.0)))],
})


# ------------------------------------------------------- 12-interrogation-and-more-splines

def _box_of_control_points(points):                # the convex-hull box, not the tight one
    p = _as_float(points)
    return p.min(axis=0), p.max(axis=0)


def _box_of_ends(points):                          # forgets the turning points
    p = _as_float(points)[[0, -1]]
    return p.min(axis=0), p.max(axis=0)


def _box_unclipped(points):                        # keeps roots outside [0, 1]
    p0, p1, p2 = _as_float(points)
    found = [p0, p2]
    bend = p0 - 2 * p1 + p2
    for k in range(len(p0)):
        if bend[k] != 0:
            lam = (p0[k] - p1[k]) / bend[k]
            found.append((1 - lam) ** 2 * p0 + 2 * lam * (1 - lam) * p1 + lam ** 2 * p2)
    found = np.array(found)
    return found.min(axis=0), found.max(axis=0)


def _cusp_kappa(sign):
    from course.bezier import BezierCurve

    curve = BezierCurve([[0.0, 0.0], [2.0, 2.0], [4.0, -1.0], [5.0, 1.5]])
    lam = np.linspace(0.0, 1.0, 100001)
    d1, d2 = curve(lam, 1), curve(lam, 2)
    kappa = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3
    return float((sign * kappa).max())


def _catmull_factor(factor):
    def answer(b0, b1, b2, b3):
        b0, b1, b2, b3 = (_as_float(b) for b in (b0, b1, b2, b3))
        return np.array([b3 - factor * (b1 - b0), b0, b3, b0 + factor * (b3 - b2)])
    return answer


def _catmull_one_sided(b0, b1, b2, b3):            # P_0 from P_1, not from P_2
    b0, b1, b2, b3 = (_as_float(b) for b in (b0, b1, b2, b3))
    return np.array([b0 - 6 * (b1 - b0), b0, b3, b3 + 6 * (b3 - b2)])


_RIGHT_CLASSES = {"A": "loop", "B": "double inflection", "C": "single inflection", "D": "arch"}

WRONG.update({
    "interrogation-quadratic-box": [_box_of_control_points, _box_of_ends, _box_unclipped],
    "interrogation-cubic-cusp": [lambda: _cusp_kappa(1.0),                 # κ, not 1/κ
                                 lambda: 1.0 / _cusp_kappa(-1.0),          # the other side
                                 lambda: -1.0 / _cusp_kappa(1.0)],         # a negative length
    "interrogation-cubic-classes": [lambda: dict(_RIGHT_CLASSES, A="double inflection"),
                                    lambda: dict(_RIGHT_CLASSES, D="loop"),
                                    lambda: dict(_RIGHT_CLASSES, C="double inflection")],
    "interrogation-bezier-to-catmull": [_catmull_factor(3.0), _catmull_factor(2.0),
                                        _catmull_one_sided],
})
