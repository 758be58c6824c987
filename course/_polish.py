"""Newton's method for crossings, and what a contact between two curves is.

Beyond the chapter; the polishing step of :mod:`course.intersections`. Every start that
the subdivision or the resultant finds is polished here by Newton's method on
A(u) - B(v) = 0 (:func:`polish`, written out for two plane cubics in
:func:`polish_cubics`, through homogeneous points for NURBS pieces in :func:`polish_any`).

Where two pieces lie on each other to within ``CONTACT`` of the curves' size, halving
them again cannot tell a touch of high contact order from a stretch the curves share.
:func:`contact_pair` recognises such a pair (flat pieces along one line, or curved ones
that are parts of one another) and keeps only the part where the pieces are together,
so that the search need not halve its way along the stretch.
:func:`resolve_contacts` decides, on the clusters of such pairs: two polynomial (or rational)
pieces that share an open stretch lie on one irreducible algebraic curve and go on sharing
it until one of them ends, so a shared stretch is bounded by ends of spans that lie on the
other curve; anything else is one isolated touch, put at the middle of where the curves
are closer than ``LEVEL`` of the size.
"""

import bisect
import functools
import math

#: Pieces that lie on each other to within this share of the size are in contact: a
#: touch (of any order) or a shared stretch, told apart by :func:`resolve_contacts`.
CONTACT = 1e-9
#: Where the curves of a contact cluster are closer than this share of the size, the
#: middle is taken as the touch point (just above the rounding of the distance).
LEVEL = 1e-13
#: Curved pieces are compared as parts of one another (:func:`_shared_part`) once each
#: is at most this share of its span (three halvings on): a stretch the curves share
#: keeps its pairs from separating however often they are halved, while the pairs of an
#: ordinary crossing mostly separate before and are spared the comparison.
SHARED_AFTER = 0.125
OVERLAP = ("the curves overlap along a stretch (they share a piece of curve), so their "
           "intersections are not isolated points")


def _gauss_newton(normal_equations, ua, ub):
    """Damped Gauss-Newton iterations on |A(u_a) - B(u_b)|², from (u_a, u_b).

    ``normal_equations(ua, ub)`` returns A'·A', B'·B', A'·B', F·A', F·B' with F = A - B
    at the iterate (:func:`_damped_step` takes them). Returns ``(ua, ub, touch, left)``:
    touch True where the tangents end up parallel (Newton then converges only linearly),
    left True where an iterate left the pieces (a near miss, not a crossing).
    """
    touch = False
    for _ in range(40):
        step = _damped_step(*normal_equations(ua, ub))
        if step is None:
            return ua, ub, True, False
        step_a, step_b, touch = step
        ua, ub = ua - step_a, ub - step_b
        if not (-1.0 < ua < 2.0 and -1.0 < ub < 2.0):
            return ua, ub, False, True
        if abs(step_a) <= 1e-15 and abs(step_b) <= 1e-15:
            break
        if not touch and abs(step_a) <= 1e-9 and abs(step_b) <= 1e-9:
            # Newton squares the error, so the error left is about C * 1e-18 (C the
            # ratio of second to first derivatives): below the rounding of the points.
            break
    return ua, ub, touch, False


def polish(power_a, power_b, ua, ub):
    """Gauss-Newton on A(u) - B(v) = 0 (Newton for plane curves).

    Returns (u, v, residual, touch): touch is True where the tangents are parallel at
    the solution, which Newton then reaches only linearly. The residual is |A - B| at
    the last iterate (a start that wanders to a small step far from any crossing is
    caught here); it is infinite where an iterate left the pieces.

    ``power_a`` holds, per coordinate, the power coefficients highest first.
    """
    def normal_equations(ua, ub):
        aa = bb = ab = fa = fb = 0.0
        for ca, cb in zip(power_a, power_b):
            va, da = ca[0], 0.0
            for c in ca[1:]:  # Horner's rule for the value and the slope together
                da = da * ua + va
                va = va * ua + c
            vb, db = cb[0], 0.0
            for c in cb[1:]:
                db = db * ub + vb
                vb = vb * ub + c
            f = va - vb
            aa += da * da
            bb += db * db
            ab += da * db
            fa += f * da
            fb += f * db
        return aa, bb, ab, fa, fb

    ua, ub, touch, left = _gauss_newton(normal_equations, ua, ub)
    if left:
        return ua, ub, math.inf, False
    residual = 0.0
    for ca, cb in zip(power_a, power_b):
        va, vb = ca[0], cb[0]
        for c in ca[1:]:
            va = va * ua + c
        for c in cb[1:]:
            vb = vb * ub + c
        residual += (va - vb) ** 2
    return ua, ub, math.sqrt(residual), touch


def _damped_step(aa, bb, ab, fa, fb):
    """One Gauss-Newton step for |A(u_a) - B(u_b)|², damped where the tangents are parallel.

    ``aa, bb, ab`` are A'·A', B'·B', A'·B' and ``fa, fb`` are F·A', F·B' with F = A - B.
    Returns ``(step_a, step_b, touch)``, touch True for nearly parallel tangents (a
    tangential touch, where the undamped 2×2 system is singular); None if even the damped
    system is (both tangents zero).
    """
    det = aa * bb - ab * ab
    touch = not det > 1e-6 * aa * bb
    if not det > 1e-10 * aa * bb:  # parallel tangents (a touch): damp the step
        damping = 1e-6 * (aa + bb)
        aa, bb = aa + damping, bb + damping
        det = aa * bb - ab * ab
        if not det > 0.0:
            return None
    return (fa * bb - fb * ab) / det, (fa * ab - fb * aa) / det, touch


def polish_cubics(power_a, power_b, ua, ub):
    """:func:`polish` written out for two plane cubic pieces (the common case)."""
    (a0, a1, a2, a3), (b0, b1, b2, b3) = power_a
    (c0, c1, c2, c3), (d0, d1, d2, d3) = power_b
    touch = False
    for _ in range(40):
        xa = ((a0 * ua + a1) * ua + a2) * ua + a3
        ya = ((b0 * ua + b1) * ua + b2) * ua + b3
        xb = ((c0 * ub + c1) * ub + c2) * ub + c3
        yb = ((d0 * ub + d1) * ub + d2) * ub + d3
        dxa = (3.0 * a0 * ua + 2.0 * a1) * ua + a2
        dya = (3.0 * b0 * ua + 2.0 * b1) * ua + b2
        dxb = (3.0 * c0 * ub + 2.0 * c1) * ub + c2
        dyb = (3.0 * d0 * ub + 2.0 * d1) * ub + d2
        fx, fy = xa - xb, ya - yb
        # Newton on (x, y): [A' -B'] (δa, δb) = F, by Cramer's rule.
        det = dxb * dya - dxa * dyb
        scale = (dxa * dxa + dya * dya) * (dxb * dxb + dyb * dyb)
        if not det * det > 1e-6 * scale:  # nearly parallel tangents: let polish damp
            return polish(power_a, power_b, ua, ub)
        step_a = (dxb * fy - dyb * fx) / det
        step_b = (dxa * fy - dya * fx) / det
        ua, ub = ua - step_a, ub - step_b
        if not (-1.0 < ua < 2.0 and -1.0 < ub < 2.0):
            return ua, ub, math.inf, False  # it left the pieces: a near miss
        if abs(step_a) <= 1e-9 and abs(step_b) <= 1e-9:
            break  # as in polish: the error left is far below rounding
    xa = ((a0 * ua + a1) * ua + a2) * ua + a3
    ya = ((b0 * ua + b1) * ua + b2) * ua + b3
    xb = ((c0 * ub + c1) * ub + c2) * ub + c3
    yb = ((d0 * ub + d1) * ub + d2) * ub + d3
    return ua, ub, math.hypot(xa - xb, ya - yb), touch


def _values(power, u, rational):
    """Point and derivative of one piece at u, from its power coefficients (Horner)."""
    values, slopes = [], []
    for c in power:
        v, d = c[0], 0.0
        for x in c[1:]:
            d = d * u + v
            v = v * u + x
        values.append(v)
        slopes.append(d)
    if rational:  # P = A / W, P' = (A' - P W') / W
        w, dw = values.pop(), slopes.pop()
        values = [v / w for v in values]
        slopes = [(d - v * dw) / w for v, d in zip(values, slopes)]
    return values, slopes


def polish_any(a, span_a, b, span_b, ua, ub):
    """:func:`polish` for pieces of any kind (rational ones through :func:`_values`)."""
    if not (a.rational or b.rational):
        return polish(a.power[span_a], b.power[span_b], ua, ub)
    power_a, power_b = a.power[span_a], b.power[span_b]

    def normal_equations(ua, ub):
        pa, da = _values(power_a, ua, a.rational)
        pb, db = _values(power_b, ub, b.rational)
        f = [x - y for x, y in zip(pa, pb)]
        return (sum(x * x for x in da), sum(x * x for x in db),
                sum(x * y for x, y in zip(da, db)),
                sum(x * y for x, y in zip(f, da)), sum(x * y for x, y in zip(f, db)))

    ua, ub, touch, left = _gauss_newton(normal_equations, ua, ub)
    if left:
        return ua, ub, math.inf, False
    pa, _ = _values(power_a, ua, a.rational)
    pb, _ = _values(power_b, ub, b.rational)
    return ua, ub, math.dist(pa, pb), touch


# --------------------------------------------------------------------------- contact pairs


def power_row(points):
    """Power coefficients (highest first) of one coordinate of a Bézier piece on [0, 1].

    The inverse of :func:`course._bernstein.power_to_bernstein`: a_p = C(n, p) Σ_{i<=p}
    (-1)^{p-i} C(p, i) b_i (eq. 7.12's basis multiplied out); the cubic written out.
    """
    if len(points) == 4:
        p0, p1, p2, p3 = points
        return [p3 - p0 + 3.0 * (p1 - p2), 3.0 * (p0 + p2) - 6.0 * p1, 3.0 * (p1 - p0), p0]
    n = len(points) - 1
    return [math.comb(n, p) * sum((-1) ** (p - i) * math.comb(p, i) * points[i]
                                  for i in range(p + 1)) for p in range(n, -1, -1)]


def contact_pair(a, b, band, tiny):
    """Where two search pieces lie on each other to within ``band``: a contact pair.

    Returns ``((piece of a, piece of b), rest)``, or None where the pair must be halved
    again. The contact pair covers only where the curves are together, and ``rest``
    holds the pairs of what is left of a and b that could still meet elsewhere.

    * Flat pieces: every control point of both lies within ``band`` of one line (the
      chord of the larger piece), so by the convex-hull property both pieces do. If one
      piece's extent along that line lies within the other's (or both pieces are smaller
      than ``tiny``), the pair is the contact; if the extents only partly overlap and
      both pieces move steadily along the line, both are cut to the common extent
      (:func:`_common_extent`).
    * Curved pieces (each with a tangent cone, so that neither turns back): the ends of
      the stretch they share are ends of a or b lying on the other piece, and there one
      piece is the other's sub-piece under a linear change of parameter, its control
      points within ``band`` of the other's (:func:`_shared_part`).

    Halving a contact pair again could not tell a touch from a shared stretch;
    :func:`resolve_contacts` decides which it is.
    """
    longer = a if a.size >= b.size else b
    start = [c[0] for c in longer.coords]
    chord = [c[-1] - c[0] for c in longer.coords]
    norm2 = sum(x * x for x in chord)
    if not norm2 > 0.0:
        return None
    limit = band * band
    alongs = []
    for piece in (a, b):
        values = []
        for point in zip(*piece.coords):
            d = [p - s for p, s in zip(point, start)]
            along = sum(x * y for x, y in zip(d, chord)) / norm2
            # The perpendicular part itself (not |d|² - along²: that cancels).
            if sum((x - along * y) ** 2 for x, y in zip(d, chord)) > limit:
                return _shared_part(a, b, band)
            values.append(along)
        alongs.append(values)
    if a.size < tiny and b.size < tiny:
        return (a, b), []
    (lo_a, hi_a), (lo_b, hi_b) = [(min(v), max(v)) for v in alongs]
    margin = band / math.sqrt(norm2)
    if (lo_b - margin <= lo_a and hi_a <= hi_b + margin) or \
            (lo_a - margin <= lo_b and hi_b <= hi_a + margin):
        return (a, b), []
    return _common_extent(a, b, alongs, margin)


def _common_extent(a, b, alongs, margin):
    """Flat pieces cut to their common extent along the line: ((a part, b part), []).

    ``alongs`` holds each piece's control points' positions along the line: the Bézier
    coefficients of its position there. Where they rise (or fall) steadily, so does the
    position, and the piece lies along the line in order: the parts outside the common
    extent lie beyond the other piece and meet it at most at the ends of that extent.
    None if a piece is rational or turns back, or the common extent is no longer than
    ``margin``.
    """
    if a.rational or b.rational:
        return None
    for values in alongs:
        steps = [y - x for x, y in zip(values, values[1:])]
        if not (all(s >= 0.0 for s in steps) or all(s <= 0.0 for s in steps)) or \
                values[0] == values[-1]:
            return None
    lo = max(min(v[0], v[-1]) for v in alongs)
    hi = min(max(v[0], v[-1]) for v in alongs)
    if not hi - lo > margin:
        return None
    parts = []
    for piece, values in zip((a, b), alongs):
        t0, t1 = sorted((_along_root(values, lo), _along_root(values, hi)))
        parts.append(piece.part(t0, t1))
    return tuple(parts), []


def _along_root(values, target):
    """The t in [0, 1] where the Bézier polynomial with (monotone) coefficients ``values``
    equals ``target``: Newton's method, kept inside a shrinking bracket."""
    if target in (values[0], values[-1]):
        return 0.0 if target == values[0] else 1.0
    rising, power = values[-1] > values[0], [power_row(values)]
    lo, hi = 0.0, 1.0
    t = (target - values[0]) / (values[-1] - values[0])
    for _ in range(60):
        (value,), (slope,) = _values(power, t, False)
        if (value < target) == rising:
            lo = t
        else:
            hi = t
        new = t - (value - target) / slope if slope else -1.0
        if not lo < new < hi:
            new = 0.5 * (lo + hi)
        if abs(new - t) <= 1e-16:
            break
        t = new
    return new


def _shared_part(a, b, band):
    """Curved pieces that share a stretch: ((a part, b part), rest), or None.

    A shared stretch of two pieces ends, at each end, in an end of a or of b lying on
    the other piece (its foot there within ``band``, :func:`_foot_finder`). Between the
    two such ends, the part of b must be the part of a under the linear change of
    parameter that matches their ends: their control points (the lower degree raised,
    :func:`_elevated`) within ``band`` of each other, and for rational pieces their
    weights too (scaled to a first weight of 1), so that by the convex-hull property the
    parts are within ``band`` at every parameter. Both pieces need tangent
    cones: then neither comes back near the shared part, and of what is left only an
    end of a and an end of b beyond opposite ends of the stretch can still meet (``rest``).
    """
    if a.u1 - a.u0 > SHARED_AFTER or b.u1 - b.u0 > SHARED_AFTER or \
            a.cone() is None or b.cone() is None:
        return None
    ends = []  # (t on a, t on b) of the ends lying on the other piece
    a_ends = [[c[0] for c in a.coords], [c[-1] for c in a.coords]]
    on_b = _foot_finder(b, band)
    for t, point in zip((0.0, 1.0), a_ends):
        got = on_b(point)
        if got is not None:
            ends.append((t, got))
    if len(ends) < 2:  # then an end of b lies on a too (both, if no end of a is on b)
        on_a = _foot_finder(a, band)
        for t in (0.0, 1.0):
            point = [c[-1] if t else c[0] for c in b.coords]
            if point in a_ends:
                continue  # an end they share, found above
            got = on_a(point)
            if got is not None:
                ends.append((got, t))
            elif not ends:
                return None
        if len(ends) < 2:
            return None
    (ta0, tb0), (ta1, tb1) = min(ends), max(ends)
    if not (ta1 - ta0 > 1e-9 and abs(tb1 - tb0) > 1e-9):
        return None
    tb_lo, tb_hi = min(tb0, tb1), max(tb0, tb1)
    part_a, part_b = a.part(ta0, ta1), b.part(tb_lo, tb_hi)
    rows_a, rows_b = _weighted(part_a), _weighted(part_b)
    if tb1 < tb0:
        rows_b = [c[::-1] for c in rows_b]
    degree = max(len(rows_a[0]), len(rows_b[0])) - 1
    rows_a, rows_b = _elevated(rows_a, degree), _elevated(rows_b, degree)
    # Points within d and weights within a share r of each other keep the parts within
    # d + 2 r times the polygons' diameter (two averages of the points, weights apart).
    points, weights = 0.0, 0.0
    for p, q in zip(zip(*rows_a), zip(*rows_b)):
        points = max(points, math.dist([x / p[-1] for x in p[:-1]], [y / q[-1] for y in q[:-1]]))
        weights = max(weights, abs(q[-1] - p[-1]) / p[-1])
    reach = math.sqrt(len(a.coords)) * max(part_a.size, part_b.size)
    if points + 2.0 * weights * reach > band:
        return None
    left_a = [a.part(0.0, ta0)] if ta0 > 0.0 else []
    left_a += [a.part(ta1, 1.0)] if ta1 < 1.0 else []
    left_b = [b.part(0.0, tb_lo)] if tb_lo > 0.0 else []
    left_b += [b.part(tb_hi, 1.0)] if tb_hi < 1.0 else []
    return (part_a, part_b), [(x, y) for x in left_a for y in left_b]


def _weighted(piece):
    """The homogeneous rows (w x, ..., w) of a piece, scaled to a first weight of 1."""
    if not piece.rational:
        return piece.coords + [[1.0] * len(piece.coords[0])]
    rows = piece.rows()
    return [[x / rows[-1][0] for x in c] for c in rows]


def _elevated(rows, degree):
    """Each coordinate row of Bézier points raised to ``degree``: the same curve with one
    more point at a time, b'_i = (i / (n + 1)) b_(i-1) + (1 - i / (n + 1)) b_i (degree
    elevation, beyond the chapter: multiply eq. 7.12's sum by (1 - λ) + λ = 1)."""
    while len(rows[0]) - 1 < degree:
        m = len(rows[0])
        rows = [[c[0]] + [(i * c[i - 1] + (m - i) * c[i]) / m for i in range(1, m)] + [c[-1]]
                for c in rows]
    return rows


def _foot_finder(piece, band):
    """The feet on a search piece: a function of a point that gives the local
    t in [0, 1] of its foot on the piece, or None if the point is farther than ``band``.

    A point farther than ``band`` from the piece's box, or from the extent of its control
    points along its chord and across it (the signed distance from the chord's line in
    the plane, the distance from it in space), is turned away at once; otherwise
    Gauss-Newton steps on |P(t) - X|² (rational pieces through :func:`_values`) go from
    where the point projects onto the chord, t kept in [0, 1].
    """
    coords = piece.coords
    chord = [c[-1] - c[0] for c in coords]
    norm2 = sum(x * x for x in chord)
    if not norm2 > 0.0:
        return lambda point: None
    length, plane = math.sqrt(norm2), len(coords) == 2

    def frame(p):  # (t along the chord, distance across it)
        d = [x - c[0] for x, c in zip(p, coords)]
        t = sum(x * y for x, y in zip(d, chord)) / norm2
        if plane:
            return t, (d[1] * chord[0] - d[0] * chord[1]) / length
        # The perpendicular part itself (not |d|² - along²: that cancels).
        return t, math.sqrt(sum((x - t * y) ** 2 for x, y in zip(d, chord)))

    @functools.cache
    def hull():  # the extent of the control points, and the power form, once needed
        ts, across = zip(*[frame(p) for p in zip(*coords)])
        return (min(ts) - band / length, max(ts) + band / length,
                min(across) - band if plane else -math.inf, max(across) + band,
                [power_row(c) for c in piece.rows()])

    def foot(point):
        if any(x < lo - band or x > hi + band for x, lo, hi in zip(point, piece.lo, piece.hi)):
            return None
        lo_t, hi_t, lo_x, hi_x, power = hull()
        t, off = frame(point)
        if not (lo_t <= t <= hi_t and lo_x <= off <= hi_x):
            return None
        t = _closest_parameter(power, piece.rational, min(max(t, 0.0), 1.0), point, 30)
        return t if math.dist(_values(power, t, piece.rational)[0], point) <= band else None

    return foot


# --------------------------------------------------------------------------- contacts


def _closest_parameter(power, rational, u, point, steps):
    """Gauss-Newton on |C(u) - point|² from u, kept in [0, 1], at most ``steps`` steps: u."""
    for _ in range(steps):
        value, slope = _values(power, u, rational)
        speed = sum(x * x for x in slope)
        if not speed > 0.0:
            break
        step = sum((p - v) * d for p, v, d in zip(point, value, slope)) / speed
        new = min(max(u + step, 0.0), 1.0)
        if abs(new - u) <= 1e-15:
            return new
        u = new
    return u


def _foot(data, span, u, point):
    """The closest point to ``point`` on span ``span`` of a curve, from the local u.

    Gauss-Newton on |C(u) - point|², u kept in [0, 1]: (u, C(u), distance).
    """
    power, rational = data.power[span], data.rational
    u = _closest_parameter(power, rational, u, point, 50)
    value, _ = _values(power, u, rational)
    return u, value, math.dist(value, point)


def resolve_contacts(a, b, contacts, size):
    """The touches among the contact pairs, as (residual, (λ_a, λ_b), True), and the
    stretches they cover; the overlap error where the curves share a stretch.

    Contact pairs (:func:`contact_pair`) whose parameter ranges meet on both curves form
    a cluster: a stretch where the curves stay within ``CONTACT`` of the size of each
    other. Two polynomial (or rational) pieces that share an open stretch lie on one
    irreducible algebraic curve, so they go on sharing it until one of them ends: a
    genuine overlap is bounded at both ends by ends of spans of a or b that lie on the
    other curve. So a cluster is an overlap when it holds two such span ends more than
    ``1e3 CONTACT`` of the size apart, and otherwise the neighbourhood of one touch. At
    a touch of contact order k the distance grows like |Δλ|^k on both sides, so the touch
    is put at the middle of the cluster on the curve where it is shorter, and at the
    foot of the perpendicular from there on the other (a span end that lies on the other
    curve to rounding, such as a shared end point, is taken as it is).
    """
    if not contacts:
        return [], []
    band = CONTACT * size
    eps_a = 1e-12 * (a.lams[-1] - a.lams[0])
    eps_b = 1e-12 * (b.lams[-1] - b.lams[0])
    clusters = []  # [lo_a, hi_a, lo_b, hi_b, members]
    for pa, pb in contacts:
        new = [a.lam(pa.span, pa.u0), a.lam(pa.span, pa.u1), b.lam(pb.span, pb.u0),
               b.lam(pb.span, pb.u1), [(pa, pb)]]
        kept = []
        for c in clusters:
            if c[0] <= new[1] + eps_a and new[0] <= c[1] + eps_a and \
                    c[2] <= new[3] + eps_b and new[2] <= c[3] + eps_b:
                new = [min(c[0], new[0]), max(c[1], new[1]), min(c[2], new[2]),
                       max(c[3], new[3]), c[4] + new[4]]
            else:
                kept.append(c)
        clusters = kept + [new]
    touches, stretches = [], []
    for lo_a, hi_a, lo_b, hi_b, members in clusters:
        on_other = []  # span ends on the other curve: (distance, λ_a, λ_b, point)
        for lam in a.lams:
            if lo_a - eps_a <= lam <= hi_a + eps_a:
                got = _project(a, b, lam, members, 0)
                if got[0] <= band:
                    on_other.append(got)
        for lam in b.lams:
            if lo_b - eps_b <= lam <= hi_b + eps_b:
                got = _project(b, a, lam, members, 1)
                if got[0] <= band:
                    on_other.append((got[0], got[2], got[1], got[3]))
        for i, first in enumerate(on_other):
            for second in on_other[i + 1:]:
                if math.dist(first[3], second[3]) > 1e3 * band:
                    raise ValueError(OVERLAP)
        exact = [got for got in on_other if got[0] <= 1e-15 * size]
        if exact:
            distance, lam_a, lam_b, _ = min(exact)
        else:
            length_a = math.dist(_point(a, lo_a), _point(a, hi_a))
            length_b = math.dist(_point(b, lo_b), _point(b, hi_b))
            if length_a <= length_b:
                distance, lam_a, lam_b = _middle(a, b, lo_a, hi_a, members, 0, size)
            else:
                distance, lam_b, lam_a = _middle(b, a, lo_b, hi_b, members, 1, size)
            # A crossing at a small angle can also look like a contact: Newton from the
            # middle then reaches it to rounding (at a true touch it cannot do much better
            # than the middle, whose distance is already rounding there).
            span_a, u = _span_of(a, lam_a)
            span_b, v = _span_of(b, lam_b)
            u, v, residual, _ = polish_any(a, span_a, b, span_b, u, v)
            if residual < 1e-3 * distance and -1e-9 <= u <= 1 + 1e-9 and \
                    -1e-9 <= v <= 1 + 1e-9:
                distance = residual
                lam_a = a.lam(span_a, min(max(u, 0.0), 1.0))
                lam_b = b.lam(span_b, min(max(v, 0.0), 1.0))
        if distance <= 1e-9 * size:
            touches.append((distance, (lam_a, lam_b), True))
        stretches.append((lo_a, hi_a, lo_b, hi_b))
    return touches, stretches


def _middle(data, other, lo, hi, members, side, size):
    """(distance, λ, λ_other) at the middle of where a contact cluster's curves are
    closer than ``LEVEL`` of the size: λ on ``data`` in [lo, hi], its foot on ``other``.

    The distance is sampled across the cluster and its crossings of the level found by
    bisection on each side. Near a touch of contact order k it is c |Δλ|^k plus higher
    terms, so the middle of the level set is off the touch only by those (the middle of
    the cluster itself is only as good as its pieces' ends)."""
    level = LEVEL * size

    def distance(lam):
        return _project(data, other, lam, members, side)[0]

    grid = [lo + (hi - lo) * i / 64 for i in range(65)]
    values = [distance(lam) for lam in grid]
    inside = [i for i, d in enumerate(values) if d <= level]
    if not inside:
        best = min(range(65), key=values.__getitem__)
        got = _project(data, other, grid[best], members, side)
        return got[0], got[1], got[2]
    ends = _stretch_ends(distance, level, grid, inside)
    got = _project(data, other, 0.5 * (ends[0] + ends[1]), members, side)
    return got[0], got[1], got[2]


def _span_of(data, lam):
    lams = data.lams
    span = min(max(bisect.bisect_right(lams, lam) - 1, 0), len(lams) - 2)
    lo, hi = lams[span], lams[span + 1]
    return span, (lam - lo) / (hi - lo)


def _point(data, lam):
    """The point at λ of a curve's search data."""
    span, u = _span_of(data, lam)
    return _values(data.power[span], u, data.rational)[0]


def _project(data, other, lam, members, side):
    """(distance, λ, λ_other, point): the point at λ and its foot on ``other``, started
    from the contact pair of ``members`` (pairs (piece of a, piece of b); ``data`` is
    side ``side`` of them) nearest to λ."""
    span, u = _span_of(data, lam)
    point = _values(data.power[span], u, data.rational)[0]

    def gap(pair):
        piece = pair[side]
        lo, hi = data.lam(piece.span, piece.u0), data.lam(piece.span, piece.u1)
        return max(lo - lam, lam - hi, 0.0)

    piece = min(members, key=gap)[1 - side]
    u_other, _, distance = _foot(other, piece.span, 0.5 * (piece.u0 + piece.u1), point)
    return distance, lam, other.lam(piece.span, u_other), point


def _nearest(data, lam, point):
    """(distance, λ): the foot of ``point`` on a curve, started from λ (on the span of λ,
    and on its neighbour where the foot runs into the end they share)."""
    span, u = _span_of(data, lam)
    u, _, distance = _foot(data, span, u, point)
    best = (distance, data.lam(span, u))
    for neighbour, end in ((span - 1, 0.0), (span + 1, 1.0)):
        if u == end and 0 <= neighbour < len(data.lams) - 1:
            v, _, far = _foot(data, neighbour, 1.0 - end, point)
            if far < best[0]:
                best = (far, data.lam(neighbour, v))
    return best


#: Where between two candidates the curves are compared: the middle first (two distinct
#: crossings are furthest apart there), then the quarters and eighths.
_SAMPLES = (0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875)


def _together(a, b, first, second, tol):
    """True if the curves stay within ``tol`` of each other between two candidates
    (λ_a, λ_b): along a (each sample's foot on b) and along b (its foot on a).

    A sample counts as near when the point of the other curve at the interpolated
    parameter is near already (an upper bound on the distance); otherwise its foot
    decides. Two distinct crossings have the curves apart between them; the candidates
    of one touch have them within the larger residual (the distance grows monotonically
    away from the touch on both sides)."""
    for data, other, (p, q), (p2, q2) in ((a, b, first, second),
                                          (b, a, first[::-1], second[::-1])):
        for f in _SAMPLES:
            guess = q + f * (q2 - q)
            point = _point(data, p + f * (p2 - p))
            if math.dist(point, _point(other, guess)) > tol and \
                    _nearest(other, guess, point)[0] > tol:
                return False
    return True


def one_crossing(a, b, first, second, size):
    """True if two candidates (residual, (λ_a, λ_b), touch) are one crossing or touch:
    the curves stay within rounding (``LEVEL`` of the size), or within twice the larger
    residual, of each other between them (:func:`_together`).

    Two transversal ones (Newton converged to far below 1e-9 of a span) that differ by
    more than 1e-7 of a domain are distinct without evaluating anything: the curves cross
    at an angle there, so they separate between them.
    """
    (r1, p1, t1), (r2, p2, t2) = first, second
    if not (t1 or t2) and (abs(p1[0] - p2[0]) > 1e-7 * (a.lams[-1] - a.lams[0]) or
                           abs(p1[1] - p2[1]) > 1e-7 * (b.lams[-1] - b.lams[0])):
        return False
    return _together(a, b, p1, p2, 2.0 * max(r1, r2) + LEVEL * size)


def cluster_candidates(found, a, b, size):
    """The candidates (residual, (λ_a, λ_b), touch) grouped by the curves' geometry
    (:func:`one_crossing`), each compared with its neighbours in the order of λ_a and in
    the order of λ_b."""
    parent = list(range(len(found)))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for key in (0, 1):
        order = sorted(range(len(found)), key=lambda i: found[i][1][key])
        for i, j in zip(order, order[1:]):
            first, second = root(i), root(j)
            if first != second and one_crossing(a, b, found[i], found[j], size):
                parent[first] = second
    groups = {}
    for i, entry in enumerate(found):
        groups.setdefault(root(i), []).append(entry)
    return list(groups.values())


def _stretch_ends(distance, level, grid, inside):
    """The two ends of the stretch where ``distance(lam) <= level``: from the first and
    last grid points inside it, bisected outwards against their outside neighbours (a
    grid end inside the stretch is its own end)."""
    ends = []
    for i, step in ((inside[0], -1), (inside[-1], 1)):
        j = i + step
        if not 0 <= j < len(grid):
            ends.append(grid[i])
            continue
        near, far = grid[i], grid[j]  # distance(near) <= level < distance(far)
        for _ in range(60):
            mid = 0.5 * (near + far)
            if mid in (near, far):
                break
            if distance(mid) <= level:
                near = mid
            else:
                far = mid
        ends.append(near)
    return ends


def closest_contact(a, b, members, size):
    """(λ_a, λ_b) of the point of closest contact of one touch's candidates.

    Near a touch of contact order k the distance between the curves is c |Δλ|^k plus
    higher terms, so it is within rounding on a stretch of width about (ε / c)^(1/k)
    around the touch, and the touch is only determined to about that. The middle of the
    stretch where the distance is below ``LEVEL`` of the size is the best estimate: it
    is found on the curve where the candidates spread less (widened until both ends are
    outside, zoomed in where the candidates all lie outside), its ends by bisection. A
    candidate at an end of a domain lying on the other curve is the touch as it is.
    None where no parameter of the candidates' stretch comes that close.
    """
    level = LEVEL * size
    ends = [m for m in members if m[0] <= level and
            (m[1][0] in (a.lams[0], a.lams[-1]) or m[1][1] in (b.lams[0], b.lams[-1]))]
    if ends:
        return min(ends)[1]
    pairs = sorted(m[1] for m in members)
    lams_a, lams_b = [p[0] for p in pairs], [p[1] for p in pairs]
    length_a = math.dist(_point(a, lams_a[0]), _point(a, lams_a[-1]))
    length_b = math.dist(_point(b, min(lams_b)), _point(b, max(lams_b)))
    if length_a <= length_b and lams_a[0] < lams_a[-1]:
        data, other, side, lams, guesses = a, b, 0, lams_a, lams_b
    else:
        pairs.sort(key=lambda p: p[1])
        data, other, side = b, a, 1
        lams, guesses = [p[1] for p in pairs], [p[0] for p in pairs]
    if not lams[0] < lams[-1]:
        return None

    def guess(lam):
        i = min(max(bisect.bisect_right(lams, lam), 1), len(lams) - 1)
        lo, hi = lams[i - 1], lams[i]
        f = min(max((lam - lo) / (hi - lo), 0.0), 1.0) if hi > lo else 0.0
        return guesses[i - 1] + f * (guesses[i] - guesses[i - 1])

    def distance(lam):
        return _nearest(other, guess(lam), _point(data, lam))[0]

    start, stop = data.lams[0], data.lams[-1]
    lo, hi = lams[0], lams[-1]
    step = hi - lo
    while lo > start and distance(lo) <= level:
        lo, step = max(lo - step, start), 2.0 * step
    step = hi - lo
    while hi < stop and distance(hi) <= level:
        hi, step = min(hi + step, stop), 2.0 * step
    for _ in range(12):
        grid = [lo + (hi - lo) * i / 32 for i in range(33)]
        values = [distance(lam) for lam in grid]
        inside = [i for i, d in enumerate(values) if d <= level]
        if inside:
            break
        best = min(range(33), key=values.__getitem__)
        lo, hi = grid[max(best - 1, 0)], grid[min(best + 1, 32)]
    else:
        return None
    bounds = _stretch_ends(distance, level, grid, inside)
    lam = 0.5 * (bounds[0] + bounds[1])
    lam_other = _nearest(other, guess(lam), _point(data, lam))[1]
    return (lam, lam_other) if side == 0 else (lam_other, lam)


def outside_stretches(found, stretches):
    """The polished crossings that are not inside (within their own width) a contact
    stretch: a start polished into a touch is that touch, reported once by
    :func:`resolve_contacts`."""
    if not stretches:
        return found
    kept = []
    for entry in found:
        lam_a, lam_b = entry[1]
        for lo_a, hi_a, lo_b, hi_b in stretches:
            wa, wb = hi_a - lo_a, hi_b - lo_b
            if lo_a - wa <= lam_a <= hi_a + wa and lo_b - wb <= lam_b <= hi_b + wb:
                break
        else:
            kept.append(entry)
    return kept
