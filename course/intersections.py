"""Where curves cross: Bézier pieces, subdivision with hull rejection, then Newton.

Beyond the chapter. Every curve of the course is a polynomial on each span, and a
polynomial span is a Bézier curve (section 7.4) once its power coefficients are rewritten
in the Bernstein basis (:func:`bezier_pieces`). Bézier curves have the two properties the
search needs:

* the convex-hull property (7.4.2 d): a piece lies inside the hull of its control points,
  so two pieces whose bounding boxes do not overlap cannot meet, nor two whose control
  points lie on either side of a strip;
* splitting (de Casteljau at λ = 1/2) gives two Bézier pieces whose polygons hug the
  curve ever more closely.

:func:`intersections` splits the pairs of pieces whose boxes overlap until each pair can
meet at most once (their tangent cones are disjoint, the criterion of Sederberg and
Meyers), starts Newton's method from where the pieces' chords cross, and polishes every
crossing to full precision (steps below 1e-12 of the span). :func:`self_intersections`
does the same for one curve against itself, after cutting it into pieces that never turn
back on themselves.

This is the method of the ``bezier`` package's ``Curve.intersect`` (subdivision, then
Newton); Bézier clipping (Sederberg and Nishita, 1990) is the faster-converging cousin.

Plane pieces of low degree take a faster, algebraic route first (:mod:`course._resultant`):
one piece is implicitised (its Bézout resultant, derived in SymPy), the other substituted,
and the roots of the resulting polynomial are isolated in the Bernstein basis; each
becomes a Newton start. Two plane cubic spans (the common case) do this on Python floats
(:func:`course._resultant.cubic_crossing_starts`), and a plain Bézier curve's search data
is read straight from its control points, so that a first call on new curves costs
little more than a repeated one. Wherever that route cannot decide safely (overlapping
pieces, tangential touches, double points) the pair is subdivided as above, so the
answer is never worse than subdivision's. Where pieces lie on each other to within
rounding (a touch of high contact order, or a shared stretch), halving cannot separate
them; :mod:`course._polish` keeps of such a pair only the part where the pieces are
together, and tells the two apart (only a shared stretch raises). NURBS
pieces are rational Bézier pieces: both routes work on their homogeneous points
(w x, w y, w), and with positive weights a piece keeps the convex-hull and tangent-cone
properties the subdivision needs.
"""

import math
import weakref

import numpy as np

from course import _resultant
from course._bernstein import bernstein_to_power, power_to_bernstein
from course._bezier_pieces import bezier_pieces, piecewise_from_bezier, rational_bezier_pieces
from course._curve_checks import check_curve
from course._polish import (
    CONTACT,
    OVERLAP,
    closest_contact,
    cluster_candidates,
    contact_pair,
    one_crossing,
    outside_stretches,
    polish,
    polish_any,
    polish_cubics,
    power_row,
    resolve_contacts,
)

# The Bézier-piece helpers and the Bernstein-to-power change of basis live in private
# modules; this is their public home, where lessons, explorers and tests import them from.
__all__ = ["intersections", "self_intersections", "bezier_pieces", "piecewise_from_bezier",
           "rational_bezier_pieces", "power_to_bernstein"]

#: A pair of pieces smaller than this share of the curves' size goes to Newton as it is.
TINY = 1e-7
#: More live pairs than this means the curves overlap along a stretch.
MAX_PAIRS = 20000
# --------------------------------------------------------------------------- pieces
#
# The search itself works on plain Python floats: a pair of cubic pieces is a dozen
# numbers, and at that size a Python loop is several times faster than NumPy calls.
# NumPy does the bulk work (Bézier form, a first box test on whole spans).


class _Piece:
    """A sub-piece of span ``span``, local u in [u0, u1]: coordinate lists and its box."""

    __slots__ = ("coords", "lo", "hi", "size", "span", "u0", "u1", "_cone")
    rational = False

    def __init__(self, coords, span, u0, u1):
        self.coords = coords
        self.lo = [min(c) for c in coords]
        self.hi = [max(c) for c in coords]
        self.size = max(high - low for high, low in zip(self.hi, self.lo))  # the box's widest side
        self.span, self.u0, self.u1 = span, u0, u1
        self._cone = False

    def halves(self):
        """De Casteljau at u = 1/2 (section 7.4), one coordinate list at a time."""
        lefts, rights = [], []
        mid = 0.5 * (self.u0 + self.u1)
        if len(self.coords[0]) == 4:  # the cubic, written out: the common case, and 3x faster
            for p0, p1, p2, p3 in self.coords:
                a, b, c = (p0 + p1) * 0.5, (p1 + p2) * 0.5, (p2 + p3) * 0.5
                d, e = (a + b) * 0.5, (b + c) * 0.5
                m = (d + e) * 0.5
                lefts.append([p0, a, d, m])
                rights.append([m, e, c, p3])
            return (_Piece(lefts, self.span, self.u0, mid),
                    _Piece(rights, self.span, mid, self.u1))
        lefts, rights = _halve_rows(self.coords)
        return (_Piece(lefts, self.span, self.u0, mid), _Piece(rights, self.span, mid, self.u1))

    def cone(self):
        """(axis, cos of half-angle) of the tangent cone, or None if the legs turn back."""
        if self._cone is False:
            self._cone = _cone(self.coords)
        return self._cone

    def part(self, t0, t1):
        """The sub-piece on [t0, t1] of the local parameter (0 <= t0 < t1 <= 1)."""
        if t0 == 0.0 and t1 == 1.0:
            return self
        return type(self)(_part_rows(self.rows(), t0, t1), self.span,
                          self.u0 + t0 * (self.u1 - self.u0) if t0 > 0.0 else self.u0,
                          self.u0 + t1 * (self.u1 - self.u0) if t1 < 1.0 else self.u1)

    def rows(self):
        """The rows de Casteljau works on: the coordinates (homogeneous ones if rational)."""
        return self.coords


def _part_rows(rows, t0, t1):
    """The rows of the sub-piece on [t0, t1]: de Casteljau's construction (eq. 7.14's
    recursion, at λ = t1) keeps the left part, then again at t0 / t1 on that part."""
    if t1 < 1.0:
        rows = [_split_row(c, t1)[0] for c in rows]
    if t0 > 0.0:
        rows = [_split_row(c, t0 / t1)[1] for c in rows]
    return rows


def _split_row(c, t):
    """de Casteljau at t on one coordinate row: the rows of the left and right parts."""
    left, right = [c[0]], [c[-1]]
    s = 1.0 - t
    for _ in range(len(c) - 1):
        c = [s * x + t * y for x, y in zip(c, c[1:])]
        left.append(c[0])
        right.append(c[-1])
    right.reverse()
    return left, right


def _halve_rows(rows):
    """de Casteljau at the middle (eq. 7.14 with λ = 1/2) of each coordinate row: the rows
    of the left half and of the right half."""
    lefts, rights = [], []
    for c in rows:
        left, right = [c[0]], [c[-1]]
        for _ in range(len(c) - 1):
            c = [(x + y) * 0.5 for x, y in zip(c, c[1:])]
            left.append(c[0])
            right.append(c[-1])
        right.reverse()
        lefts.append(left)
        rights.append(right)
    return lefts, rights


class _RationalPiece(_Piece):
    """A rational sub-piece: de Casteljau on the homogeneous points (w x, w y, w), box and
    cone from the points themselves (both hold for positive weights)."""

    __slots__ = ("homogeneous",)
    rational = True

    def __init__(self, homogeneous, span, u0, u1):
        self.homogeneous = homogeneous
        weights = homogeneous[-1]
        super().__init__([[x / w for x, w in zip(c, weights)] for c in homogeneous[:-1]],
                         span, u0, u1)

    def halves(self):
        mid = 0.5 * (self.u0 + self.u1)
        lefts, rights = _halve_rows(self.homogeneous)
        return (_RationalPiece(lefts, self.span, self.u0, mid),
                _RationalPiece(rights, self.span, mid, self.u1))

    def rows(self):
        return self.homogeneous


def _cone(coords, more=()):
    """The cone around the chord that holds every polygon leg (of coords, then more).

    Returns (unit chord, cos of the half-angle), or None if a leg points back across the
    chord's normal plane or has zero length (the tangent may then vanish).
    """
    if len(coords) == 2 and not more:
        return _cone_2d(*coords)
    last = more[-1] if more else coords
    chord = [e[-1] - c[0] for c, e in zip(coords, last)]
    norm = math.hypot(*chord)
    if norm == 0.0:
        return None
    axis = [x / norm for x in chord]
    cos = 1.0
    for piece in (coords, *more):
        for leg in zip(*[[y - x for x, y in zip(c, c[1:])] for c in piece]):
            along = sum(x * y for x, y in zip(leg, axis))
            if along <= 0.0:
                return None
            along /= math.hypot(*leg)
            if along < cos:
                cos = along
    return (axis, cos) if cos > 1e-9 else None


def _cone_2d(xs, ys):
    """:func:`_cone` for a plane piece, written out."""
    cx, cy = xs[-1] - xs[0], ys[-1] - ys[0]
    norm = math.hypot(cx, cy)
    if norm == 0.0:
        return None
    cx, cy = cx / norm, cy / norm
    cos = 1.0
    for i in range(len(xs) - 1):
        dx, dy = xs[i + 1] - xs[i], ys[i + 1] - ys[i]
        along = dx * cx + dy * cy
        if along <= 0.0:
            return None
        along /= math.hypot(dx, dy)
        if along < cos:
            cos = along
    return ((cx, cy), cos) if cos > 1e-9 else None


def _separated(a, b):
    """True if the double cones of a and b are disjoint: they cross at most once."""
    cone_a, cone_b = a.cone(), b.cone()
    if cone_a is None or cone_b is None:
        return False
    (axis_a, ca), (axis_b, cb) = cone_a, cone_b
    cos_sum = ca * cb - math.sqrt(max(1.0 - ca * ca, 0.0)) * math.sqrt(max(1.0 - cb * cb, 0.0))
    between = abs(sum(x * y for x, y in zip(axis_a, axis_b)))
    # (The margin: two collinear straight pieces have cos_sum = 1 and, rounded, between
    # just below it; their cones are the same line, not disjoint.)
    return cos_sum > 0.0 and between < cos_sum - 1e-12


def _overlap(a, b, slack):
    for lo_a, hi_a, lo_b, hi_b in zip(a.lo, a.hi, b.lo, b.hi):
        if lo_a > hi_b + slack or lo_b > hi_a + slack:
            return False
    return True


def _apart(a, b, slack):
    """True if a direction across the larger piece's chord separates the two polygons
    by more than ``slack`` (so their hulls, and the pieces, do too).

    The boxes only look along the coordinate axes; two curves that run close together
    at a slant (near a touch) have boxes that overlap long after the pieces are apart.
    The direction is the chord's normal in the plane, and in space the part of the line
    between the chords' middles that is normal to the chord.
    """
    p, q = (a, b) if a.size >= b.size else (b, a)
    if len(p.coords) == 2:  # the plane, written out
        (xs, ys), (us, vs) = p.coords, q.coords
        nx, ny = ys[0] - ys[-1], xs[-1] - xs[0]
        if not (nx or ny):
            return False
        margin = slack * math.hypot(nx, ny)
        ps = [nx * x + ny * y for x, y in zip(xs, ys)]
        qs = [nx * x + ny * y for x, y in zip(us, vs)]
        return min(qs) > max(ps) + margin or min(ps) > max(qs) + margin
    chord = [c[-1] - c[0] for c in p.coords]
    gap = [e[0] + e[-1] - c[0] - c[-1] for c, e in zip(p.coords, q.coords)]
    norm2 = sum(x * x for x in chord)
    if not norm2 > 0.0:
        return False
    f = sum(x * y for x, y in zip(gap, chord)) / norm2
    normal = [g - f * x for g, x in zip(gap, chord)]
    length = math.hypot(*normal)
    if not length > 0.0:
        return False
    ps = [sum(x * n for x, n in zip(point, normal)) for point in zip(*p.coords)]
    qs = [sum(x * n for x, n in zip(point, normal)) for point in zip(*q.coords)]
    margin = slack * length
    return min(qs) > max(ps) + margin or min(ps) > max(qs) + margin


def _chord_start(a, b):
    """Where the chords of two pieces come closest, as span-local (u_a, u_b)."""
    da = [c[-1] - c[0] for c in a.coords]
    db = [c[-1] - c[0] for c in b.coords]
    r = [cb[0] - ca[0] for ca, cb in zip(a.coords, b.coords)]
    aa, bb = sum(x * x for x in da), sum(x * x for x in db)
    ab = sum(x * y for x, y in zip(da, db))
    ra, rb = sum(x * y for x, y in zip(r, da)), sum(x * y for x, y in zip(r, db))
    det = aa * bb - ab * ab
    s, t = ((ra * bb - rb * ab) / det, (ra * ab - rb * aa) / det) if det > 0 else (0.5, 0.5)
    s, t = min(max(s, 0.0), 1.0), min(max(t, 0.0), 1.0)
    return a.u0 + s * (a.u1 - a.u0), b.u0 + t * (b.u1 - b.u0)


def _search(pairs, size, adjacent=None, contacts=None):
    """Halve overlapping pairs until each meets at most once; return Newton starts.

    Each start is (span_a, u_a, span_b, u_b). (Bézier clipping, tried here, needed fewer
    pairs but more arithmetic per pair, and was slower in Python on cubic pieces.)
    Pairs whose boxes are apart, or whose hulls are more than ``CONTACT`` of the size
    apart (:func:`_apart`), are dropped. Where pieces lie on each other to within
    ``CONTACT`` of the size (:func:`course._polish.contact_pair`), the part where they
    do is not halved further but appended to ``contacts`` (if given), for
    :func:`resolve_contacts`, and what is left of them goes on being searched.
    """
    slack, tiny, band = 1e-12 * size, TINY * size, CONTACT * size
    starts, splits = [], 0
    while pairs:
        a, b = pairs.pop()
        if not _overlap(a, b, slack):
            continue
        if adjacent is not None and not adjacent(a, b):
            continue
        if _apart(a, b, band):  # (not the slack: a near miss within the band is a touch)
            continue
        if _separated(a, b):
            ua, ub = _chord_start(a, b)
            starts.append((a.span, ua, b.span, ub))
            continue
        if contacts is not None:
            found = contact_pair(a, b, band, tiny)
            if found is not None:
                contacts.append(found[0])
                pairs.extend(found[1])
                continue
        if a.size < tiny and b.size < tiny:
            ua, ub = _chord_start(a, b)
            starts.append((a.span, ua, b.span, ub))
            continue
        splits += 1
        if splits > MAX_PAIRS:
            raise ValueError(OVERLAP)
        a_left, a_right = a.halves() if a.size >= tiny else (a, None)
        b_left, b_right = b.halves() if b.size >= tiny else (b, None)
        for x in (a_left, a_right):
            for y in (b_left, b_right):
                if x is not None and y is not None:
                    pairs.append((x, y))
    return starts


class _Curve:
    """A curve's Bézier pieces: NumPy arrays for the resultant, Python lists for the
    search, and each span's power form (per coordinate, highest power first) for Newton.

    Rational pieces (NURBS) keep homogeneous coordinates (w x, w y, w) throughout. A
    plain :class:`~course.bezier.BezierCurve` is one piece already: its lists are read
    straight from the control points (no NumPy), and the arrays only built if needed.
    """

    def __init__(self, curve):
        self._forms, self._pieces, self._homogeneous = {}, None, None
        control, weights = curve.bernstein_form()
        if len(control) == 1 and weights is None:  # one span: its lists straight away
            columns = control[0].T.tolist()
            self.lams = self.breaks = list(curve.domain)
            self.degree, self.dim, self.rational = len(columns[0]) - 1, len(columns), False
            self.power = [[power_row(c) for c in columns]]
            self.lo, self.hi = [[min(c) for c in columns]], [[max(c) for c in columns]]
            self.box = self.lo[0], self.hi[0]
            self._control, self._weights = control[0], None
            return
        breaks = np.asarray(curve.breaks)
        self.breaks, self.lams = breaks, breaks.tolist()
        self.degree, self.dim = control.shape[1] - 1, control.shape[2]
        self.rational = weights is not None and bool(np.any(weights != weights[:, :1]))
        self._control, self._weights = control, weights
        source = self.homogeneous if self.rational else control
        self.power = (bernstein_to_power(self.degree) @ source)[:, ::-1] \
            .transpose(0, 2, 1).tolist()
        self.lo, self.hi = control.min(axis=1).tolist(), control.max(axis=1).tolist()
        self.box = [min(c) for c in zip(*self.lo)], [max(c) for c in zip(*self.hi)]

    @property
    def control(self):
        """(S, n + 1, dim): the Bézier points of every span."""
        control = self._control
        return control[None] if control.ndim == 2 else control

    @property
    def homogeneous(self):
        """(S, n + 1, dim + 1): the homogeneous points, rows (w x, w y, w)."""
        if self._homogeneous is None:
            control, weights = self.control, self._weights
            if weights is None:
                weights = np.ones(control.shape[:2])
            self._homogeneous = np.concatenate(
                [control * weights[:, :, None], weights[:, :, None]], axis=2)
        return self._homogeneous

    @property
    def pieces(self):
        """One search piece per span (built on first use)."""
        if self._pieces is None:
            if self.rational:
                self._pieces = [_RationalPiece(h, j, 0.0, 1.0) for j, h in
                                enumerate(self.homogeneous.transpose(0, 2, 1).tolist())]
            else:
                self._pieces = [_Piece(c, j, 0.0, 1.0) for j, c in
                                enumerate(self.control.transpose(0, 2, 1).tolist())]
        return self._pieces

    def form(self, span):
        """The implicit equation of span ``span`` (:func:`course._resultant.implicit_form`)."""
        if span not in self._forms:
            self._forms[span] = _resultant.implicit_form(self.homogeneous[span])
        return self._forms[span]

    def lam(self, span, u):
        lo, hi = self.lams[span], self.lams[span + 1]
        return lo + u * (hi - lo)


def _polished(a, b, starts, size, accept=None):
    """The starts polished by Newton: (residual, (λ_a, λ_b), touch) of the true crossings."""
    found = []
    slack = 1e-9
    for span_a, ua, span_b, ub in starts:
        ua, ub, residual, touch = polish_any(a, span_a, b, span_b, ua, ub)
        if residual <= 1e-9 * size and -slack <= ua <= 1 + slack and -slack <= ub <= 1 + slack:
            pair = (a.lam(span_a, min(max(ua, 0.0), 1.0)), b.lam(span_b, min(max(ub, 0.0), 1.0)))
            if accept is None or accept(pair):
                found.append((residual, pair, touch))
    return found


def _merge(found, a, b, size):
    """Sorted pairs, one per crossing or touch: (k, 2) of λ.

    ``found`` holds (residual, (λ_a, λ_b), touch). Candidates are grouped by where the
    curves stay within rounding of each other between them
    (:func:`course._polish.cluster_candidates`),
    not by a distance in the parameters: at a touch of contact order k the candidates
    spread over about (ε / c)^(1/k). A group of transversal candidates is one crossing,
    reported by its smallest residual; a group with a touch is reported at its point of
    closest contact (:func:`course._polish.closest_contact`).
    """
    if not found:
        return np.empty((0, 2))
    if not any(entry[2] for entry in found):  # crossings only: one_crossing, written out
        near_a, near_b = 1e-7 * (a.lams[-1] - a.lams[0]), 1e-7 * (b.lams[-1] - b.lams[0])
        kept = []
        for entry in sorted(found):
            lam_a, lam_b = entry[1]
            for other in kept:
                if abs(lam_a - other[1][0]) <= near_a and abs(lam_b - other[1][1]) <= near_b \
                        and one_crossing(a, b, entry, other, size):
                    break
            else:
                kept.append(entry)
        return np.array(sorted(entry[1] for entry in kept))
    rows = []
    for members in cluster_candidates(found, a, b, size):
        best = min(members)[1]
        if len(members) > 1 and any(m[2] for m in members):
            best = closest_contact(a, b, members, size) or best
        rows.append(best)
    rows.sort()
    return np.array(rows)


#: The search data of the course's own curves (immutable: their arrays are read-only),
#: kept while the curve lives, so that intersecting the same curve again starts at once.
#: Keyed by ``id(curve)``, with a weak reference that checks the entry and removes it
#: when the curve goes (a plain dict lookup: cheaper than a WeakKeyDictionary's).
_CACHE = {}


def _curve_data(curve):
    key = id(curve)
    entry = _CACHE.get(key)
    if entry is not None and entry[0]() is curve:
        return entry[1]
    data = _Curve(curve)
    if type(curve).__module__.startswith("course."):  # the course's curves are immutable

        def forget(ref, key=key):
            if _CACHE.get(key, (None,))[0] is ref:
                del _CACHE[key]

        _CACHE[key] = (weakref.ref(curve, forget), data)
    return data


def _box_pairs(first, second, candidates=None):
    """Pairs of pieces whose boxes overlap, tested with NumPy (for many pieces)."""
    lo_a = np.array([p.lo for p in first])
    hi_a = np.array([p.hi for p in first])
    lo_b = np.array([p.lo for p in second])
    hi_b = np.array([p.hi for p in second])
    if candidates is None:
        i, j = np.nonzero(np.all((lo_a[:, None] <= hi_b[None]) & (lo_b[None] <= hi_a[:, None]),
                                 axis=2))
    else:
        i, j = candidates
        keep = np.all((lo_a[i] <= hi_b[j]) & (lo_b[j] <= hi_a[i]), axis=1)
        i, j = i[keep], j[keep]
    return [(first[x], second[y]) for x, y in zip(i.tolist(), j.tolist())]


def _check_pair(a, b):
    check_curve(a, "a")
    check_curve(b, "b")
    if a.dim != b.dim:
        raise ValueError(f"a and b must have the same dimension; got {a.dim} and {b.dim}")
    for name, curve in (("a", a), ("b", b)):
        _check_degree(curve, name)


def _check_degree(curve, name):
    if curve.degree < 1:
        raise ValueError(f"{name} must have degree at least 1; a degree-0 curve is a single "
                         "point, not a path that can cross another")


def _size(first, second=None):
    """The diagonal of the box around the curves' Bézier points."""
    (lo, hi), other = first.box, second.box if second is not None else first.box
    return math.hypot(*[max(hi_a, hi_b) - min(lo_a, lo_b)
                        for lo_a, hi_a, lo_b, hi_b in zip(lo, hi, *other)]) or 1.0


def _algebraic(a, span_a, b, span_b, size):
    """The crossings of two plane spans by the resultant (:mod:`course._resultant`).

    Returns a list of (residual, (λ_a, λ_b), touch) for :func:`_merge`, or None where the
    resultant cannot decide or a Newton start does not end where it should; the caller
    then subdivides.
    """
    swap = a.degree > b.degree  # implicitise the lower degree: an n x n matrix
    if swap:
        a, span_a, b, span_b = b, span_b, a, span_a
    plain = not (a.rational or b.rational)
    cubics = plain and a.degree == b.degree == 3
    if cubics:  # the common case, on Python floats
        starts = _resultant.cubic_crossing_starts(a.power[span_a], b.power[span_b])
    else:
        form = a._forms.get(span_a) or a.form(span_a)
        starts = _resultant.crossing_starts(form, b.homogeneous[span_b])
    if starts is None:
        return None
    found = []
    slack, tol = 1e-9, 1e-9 * size
    a_lo, b_lo = a.lams[span_a], b.lams[span_b]
    a_h, b_h = a.lams[span_a + 1] - a_lo, b.lams[span_b + 1] - b_lo
    newton = polish_cubics if cubics else polish
    for s, t, lo, hi in starts:
        if not -1.0 < s < 2.0:  # (an s the resultant found at the refined root)
            continue  # B meets A's algebraic curve far beyond the piece
        u, v, residual, touch = newton(a.power[span_a], b.power[span_b], s, t) if plain \
            else polish_any(a, span_a, b, span_b, s, t)
        margin = 1e-6 * (hi - lo)
        if not (residual <= tol and lo - margin <= v <= hi + margin):
            return None  # Newton went elsewhere: let subdivision decide
        if -slack <= u <= 1 + slack and -slack <= v <= 1 + slack:
            pair = (a_lo + a_h * min(max(u, 0.0), 1.0), b_lo + b_h * min(max(v, 0.0), 1.0))
            found.append((residual, (pair[1], pair[0]) if swap else pair, touch))
    return found


def _boxes_meet(a, i, b, j, slack):
    return all(lo_a <= hi_b + slack and lo_b <= hi_a + slack for lo_a, hi_a, lo_b, hi_b in
               zip(a.lo[i], a.hi[i], b.lo[j], b.hi[j]))


def intersections(a, b):
    r"""Every parameter pair (λ_a, λ_b) where two curves meet: a(λ_a) = b(λ_b).

    Parameters
    ----------
    a, b : course.curve.Curve
        Two curves of the same dimension: any polynomial kind (see :func:`bezier_pieces`)
        or NURBS (:func:`rational_bezier_pieces`).

    Returns
    -------
    numpy.ndarray, shape (k, 2)
        One row (λ_a, λ_b) per crossing, sorted by λ_a; ``(0, 2)`` if they do not meet.
        A closed curve (a NURBS circle) that is crossed where it closes gives two rows
        there, one for each end of its domain.
        Each is polished by Newton's method until a step is below 1e-9 in the local
        parameter (Newton squares the error, so what is left is far below rounding), so
        ``a(λ_a)`` and ``b(λ_b)`` agree to about 1e-15 of the curves' size.
        Where the curves only touch (parallel tangents, contact of any order), there is
        one row per touch, the middle of the stretch where they are closer than 1e-13 of
        their size (:mod:`course._polish`), and the two points agree to that. A touch of
        contact order k is determined only to about ε^(1/k) times the size (the curves
        are within rounding of each other that far from it), and so is that row.

    Raises
    ------
    TypeError
        If either is not a polynomial or NURBS Curve.
    ValueError
        If the dimensions differ, or the curves overlap along a stretch (infinitely many
        common points): a stretch where they lie within ``CONTACT`` (1e-9) of their size
        of each other and which ends, at both ends, in an end of a span of a or b lying
        on the other curve (see :func:`course._polish.resolve_contacts`). A touch never raises.

    Notes
    -----
    1. Each span of each curve becomes a Bézier piece (:func:`bezier_pieces`).
    2. Pairs of pieces whose bounding boxes (which contain the convex hulls) do not
       overlap are dropped, and so are pairs whose control polygons lie more than
       ``CONTACT`` of the size apart across the larger piece's chord.
    3. A pair whose tangent cones are disjoint (the directions of one piece's polygon
       legs never parallel to the other's) meets at most once: it goes to Newton, started
       where the chords cross. Any other pair is halved by de Casteljau and its four
       sub-pairs go back to step 2. Where a pair's pieces lie on each other to within
       ``CONTACT`` of the size (all control points near one line; or, for curved pieces,
       one piece's part between the ends they share is the other's part under a linear
       change of parameter, control points within ``CONTACT``), that part is a contact:
       a touch or a shared stretch, decided on the clusters of such pairs
       (:func:`course._polish.contact_pair`). A pair smaller than ``TINY`` of the size
       goes to Newton as it is.
    4. Gauss-Newton on A(u) - B(v) = 0 (exact Newton for plane curves); a start whose
       residual stays above 1e-9 of the size is a near miss and is dropped (in 3-D most
       pairs of curves pass each other by). Duplicates from neighbouring pieces merge.

    Examples
    --------
    A parabola crosses a line twice:

    >>> from course.curve import PiecewiseCurve
    >>> parabola = PiecewiseCurve([-2, 2], [[[-2, 4], [1, -4], [0, 1]]])
    >>> line = PiecewiseCurve([0, 1], [[[-2, 1], [4, 0]]])
    >>> hits = intersections(parabola, line)
    >>> hits.round(12).tolist()
    [[-1.0, 0.25], [1.0, 0.75]]
    """
    _check_pair(a, b)
    first, second = _curve_data(a), _curve_data(b)
    size = _size(first, second)
    algebraic = first.dim == 2 and first.degree * second.degree <= _resultant.MAX_DEGREE
    if len(first.lams) == 2 and len(second.lams) == 2:
        span_pairs = [(0, 0)]
    else:
        span_pairs = [(i, j) for i in range(len(first.lams) - 1)
                      for j in range(len(second.lams) - 1)
                      if _boxes_meet(first, i, second, j, 1e-12 * size)]
    found, rest = [], []
    for i, j in span_pairs:
        got = _algebraic(first, i, second, j, size) if algebraic else None
        if got is None:
            rest.append((first.pieces[i], second.pieces[j]))
        else:
            found.extend(got)
    if rest:
        contacts = []
        starts = _search(rest, size, contacts=contacts)
        touches, stretches = resolve_contacts(first, second, contacts, size)
        found.extend(outside_stretches(_polished(first, second, starts, size), stretches))
        found.extend(touches)
    return _merge(found, first, second, size)


def self_intersections(curve):
    r"""Every pair λ_1 < λ_2 with curve(λ_1) = curve(λ_2): loops and crossings of one curve.

    Parameters
    ----------
    curve : course.curve.Curve
        A polynomial curve (any kind) or a NURBS curve.

    Returns
    -------
    numpy.ndarray, shape (k, 2)
        Rows (λ_1, λ_2) with λ_1 < λ_2, sorted. A closed curve reports its ends
        (λ_min, λ_max) too: they are the same point.

    Raises
    ------
    TypeError
        If the curve is not a polynomial or NURBS Curve.
    ValueError
        If the curve runs over a stretch of itself twice (see :func:`intersections`).

    Notes
    -----
    The curve is first cut until every piece is *monotone*: all its polygon legs point
    into one open half-space, so the piece moves steadily along one direction and cannot
    cross itself. The pieces are then paired with each other as in :func:`intersections`
    (a piece with its neighbour only while their union turns back), and the trivial
    solutions λ_1 = λ_2 at shared ends are dropped. A place where the curve touches
    itself (contact of any order) is found as in :func:`intersections`; a curve that
    runs back over a stretch of itself gets the overlap error.

    Examples
    --------
    A cubic Bézier curve with a loop (its polygon crosses itself):

    >>> from course.curve import PiecewiseCurve
    >>> from course.intersections import power_to_bernstein
    >>> points = np.array([[0, 0], [3, 2], [-1, 2], [2, 0]], dtype=float)
    >>> power = np.linalg.solve(power_to_bernstein(3), points)
    >>> loop = PiecewiseCurve([0, 1], power[None])
    >>> hits = self_intersections(loop)
    >>> hits.shape, bool(np.allclose(loop(hits[0, 0]), loop(hits[0, 1])))
    ((1, 2), True)
    """
    check_curve(curve)
    _check_degree(curve, "curve")
    whole = _curve_data(curve)
    size = _size(whole)
    tiny = TINY * size
    monotone, live = [], list(whole.pieces)
    while live:
        piece = live.pop()
        if piece.cone() is not None or piece.size < tiny:
            monotone.append(piece)
        else:
            live.extend(piece.halves())
    monotone.sort(key=lambda p: (p.span, p.u0))
    width = whole.breaks[-1] - whole.breaks[0]

    def adjacent(a, b):
        """False for neighbouring pieces whose legs, together, never turn back."""
        touching = (a.span == b.span and (a.u1 == b.u0 or b.u1 == a.u0)) or \
            (b.span == a.span + 1 and a.u1 == 1.0 and b.u0 == 0.0) or \
            (a.span == b.span + 1 and b.u1 == 1.0 and a.u0 == 0.0)
        return not touching or _cone(a.coords, (b.coords,)) is None

    i, j = np.triu_indices(len(monotone), k=1)
    if len(i) <= 64:
        pairs = [(monotone[x], monotone[y]) for x, y in zip(i.tolist(), j.tolist())]
    else:
        pairs = _box_pairs(monotone, monotone, (i, j))

    def accept(pair):
        return abs(pair[0] - pair[1]) > 1e-9 * width

    contacts = []
    starts = _search(pairs, size, adjacent, contacts)
    touches, stretches = resolve_contacts(whole, whole, contacts, size)
    found = outside_stretches(_polished(whole, whole, starts, size, accept), stretches)
    found += [entry for entry in touches if accept(entry[1])]
    found = _merge(found, whole, whole, size)
    return _merge([(0.0, tuple(sorted(row)), False) for row in found.tolist()],
                  whole, whole, size)
