"""Beyond the chapter: de Boor's algorithm, knot insertion, refinement, Bézier extraction and
degree elevation for B-splines (and, on homogeneous points, for NURBS).

Section 7.5 of the chapter evaluates a B-spline from its blending functions (eq. 7.16,
7.17). Every algorithm here works on the control points instead. They are plain functions
on arrays, ``points`` of shape ``(n+1, k)`` (any number of coordinates k, so that the
homogeneous points (w P, w) of a NURBS curve go through the same code), ``order`` d =
degree + 1 and ``knots`` λ_0 ... λ_{n+d}. :class:`course.bspline.BSplineCurve` and
:class:`course.nurbs.NURBSCurve` wrap them as methods.

Conventions: knot span j is ``[λ_j, λ_{j+1})``, half-open, the last non-empty span of the
domain closed; the domain is ``[λ_{d-1}, λ_{n+1}]``; p = d - 1 is the degree.

One idea serves all of them: the *blossom*. On a non-empty span μ the curve is a
polynomial of degree p, and de Boor's recursion (below) with p possibly different
parameters u_1 ... u_p in place of λ, λ, ..., λ gives its blossom b_μ(u_1, ..., u_p),
symmetric and affine in each argument, with b_μ(λ, ..., λ) = P(λ). The de Boor-Fix
identity says that the control point P_i of a spline on knots λ is b_μ(λ_{i+1}, ...,
λ_{i+p}) for every non-empty span μ in i ... i+p. So

* **de Boor** (:func:`de_boor_levels`) is the blossom at (λ, ..., λ), keeping every level;
* **refinement** (:func:`refine_knots`, the Oslo algorithm in its blossom form) evaluates
  the blossom at the new knots τ_{j+1} ... τ_{j+p} for every new control point at once;
* **Bézier extraction** (:func:`extract_bezier`) is the blossom at (a, ..., a, b, ..., b)
  on each span [a, b];
* **degree elevation** (:func:`elevate_degree`) averages the p+1 blossoms that leave out
  one of p+1 arguments.

Boehm's algorithm (:func:`insert_knot`), one knot at a time, is kept separately because
it is the one a student does by hand. Its inverse, :func:`remove_knot` (A5.8), takes a
curve and gives one back, refusing when the curve would move by more than a tolerance.
References: W. Boehm, "Inserting new knots into B-spline curves", CAD 12 (1980); L. Piegl
and W. Tiller, *The NURBS Book*, 2nd ed., algorithms A2.1, A5.1, A5.4, A5.6 and A5.8;
E. Cohen, T. Lyche and R. Riesenfeld (1980) for the Oslo algorithm.
"""

import numpy as np

from course._knots import domain_of
from course._validation import (
    DOMAIN_SLACK,
    as_float_array,
    as_int,
    as_single_number,
    as_single_parameter,
    check_finite,
)

# ------------------------------------------------------------------------------- checks


def check_spline(points, order, knots):
    """Check the arrays of a spline; return them as ``(points, order, knots)``.

    Parameters
    ----------
    points : array_like, shape (n+1, k)
        Control points as rows (k >= 1 coordinates; homogeneous points are allowed).
    order : int
        The order d = degree + 1, 2 <= d <= n+1 (order 1 is allowed: a derivative).
    knots : array_like, shape (n+1+d,)
        A non-decreasing knot vector with a domain of positive width.
    """
    points = check_finite(as_float_array(points, "points"), "points")
    if points.ndim != 2 or points.shape[0] < 1:
        raise ValueError(f"points must have shape (n+1, k), one point per row; got {points.shape}")
    order = as_int(order, "order", minimum=1, maximum=points.shape[0],
                   rule="order d = degree + 1 with d <= n+1")
    knots = check_finite(as_float_array(knots, "knots"), "knots")
    n_points = points.shape[0]
    if knots.ndim != 1 or knots.size != n_points + order:
        raise ValueError(f"knots: order d={order} with n+1={n_points} control points needs "
                         f"n+1+d = {n_points + order} knots; got shape {knots.shape}")
    if np.any(np.diff(knots) < 0):
        raise ValueError("knots must be non-decreasing (λ_i <= λ_{i+1}, section 7.5.1)")
    if not knots[order - 1] < knots[n_points]:
        raise ValueError("knots give a domain of zero width: a B-spline needs λ_{d-1} < λ_{n+1}")
    return np.ascontiguousarray(points), order, knots


def find_spans(order, knots, lam):
    """Return the span index j of every parameter: λ_j <= λ < λ_{j+1}, j in d-1 ... n.

    The last non-empty span of the domain is closed, so λ = λ_{n+1} belongs to it (the
    *NURBS Book*'s A2.1, vectorised with ``np.searchsorted``).

    Parameters
    ----------
    order : int
        d.
    knots : numpy.ndarray
        λ_0 ... λ_{n+d}.
    lam : numpy.ndarray
        Parameters in the domain (already checked).
    """
    knots = np.asarray(knots, dtype=float)
    n_points = len(knots) - order
    inner = knots[order - 1:n_points + 1]
    last = order - 1 + int(np.flatnonzero(inner[:-1] < inner[1:])[-1])
    span = np.searchsorted(inner, lam, side="right") - 1 + (order - 1)
    return np.clip(span, order - 1, last)


def multiplicity(knots, knot):
    """Return how many times ``knot`` occurs in ``knots`` (exact comparison)."""
    return int(np.count_nonzero(np.asarray(knots, dtype=float) == knot))


# ------------------------------------------------------------------------- the blossom


def blossom(points, order, knots, span, args, keep_levels=False):
    """Evaluate the blossom of the polynomial piece on ``span`` at ``args`` (de Boor).

    Parameters
    ----------
    points : numpy.ndarray, shape (n+1, k)
    order : int
        d; p = d - 1 arguments per evaluation.
    knots : numpy.ndarray, shape (n+1+d,)
    span : numpy.ndarray of int, shape (N,)
        Non-empty spans μ (λ_μ < λ_{μ+1}) with d-1 <= μ <= n.
    args : numpy.ndarray, shape (N, p)
        The arguments u_1 ... u_p; level r of the recursion uses u_r.
    keep_levels : bool
        Also return every level (for de Boor's pyramid).

    Returns
    -------
    numpy.ndarray, shape (N, k)
        b_μ(u_1, ..., u_p); with ``keep_levels``, the list of levels, level r of shape
        (N, d-r, k).

    Notes
    -----
    De Boor's recursion with the parameter of level r set to u_r:

    .. math::

        P_i^{[r]} = (1 - α_{i,r}) P_{i-1}^{[r-1]} + α_{i,r} P_i^{[r-1]}, \\qquad
        α_{i,r} = \\frac{u_r - λ_i}{λ_{i+d-r} - λ_i}, \\qquad μ-p+r \\le i \\le μ,

    starting from P_i^{[0]} = P_i. Each denominator spans [λ_μ, λ_{μ+1}], so it is
    positive on a non-empty span.
    """
    points, knots = np.asarray(points, dtype=float), np.asarray(knots, dtype=float)
    span, args = np.asarray(span, dtype=np.intp), np.asarray(args, dtype=float)
    degree = order - 1
    offsets = np.arange(order)
    work = points[span[:, None] - degree + offsets]  # (N, d, k)
    levels = [work] if keep_levels else None
    for r in range(1, order):
        index = span[:, None] - degree + r + offsets[:order - r]  # i for level r
        low = knots[index]
        alpha = (args[:, r - 1:r] - low) / (knots[index + order - r] - low)
        alpha = alpha[:, :, None]
        work = work[:, :-1] + alpha * (work[:, 1:] - work[:, :-1])
        if keep_levels:
            levels.append(work)
    return (work[:, 0], levels) if keep_levels else work[:, 0]


def de_boor_levels(points, order, knots, lam):
    """De Boor's algorithm at one parameter, every level kept (the B-spline de Casteljau).

    Parameters
    ----------
    points : array_like, shape (n+1, k)
    order : int
        d = degree + 1.
    knots : array_like, shape (n+1+d,)
    lam : float
        One parameter in the domain [λ_{d-1}, λ_{n+1}].

    Returns
    -------
    span : int
        The knot span j with λ_j <= λ < λ_{j+1} (the last one closed).
    levels : list of numpy.ndarray
        d levels: ``levels[0]`` holds the d control points P_{j-d+1} ... P_j that act on
        λ (property c of 7.5.2), ``levels[r]`` has d-r points, and ``levels[-1]`` is the
        single point P(λ), shape (1, k).
    """
    points, order, knots = check_spline(points, order, knots)
    lam = as_single_parameter(lam, domain_of(order, knots), "lam",
                              "one de Boor construction at a time")
    span = find_spans(order, knots, np.array([lam]))
    _, levels = blossom(points, order, knots, span, np.full((1, order - 1), lam),
                        keep_levels=True)
    return int(span[0]), [level[0].copy() for level in levels]


def de_boor(curve, lam):
    """The levels of de Boor's algorithm for a B-spline curve at one parameter.

    The B-spline counterpart of :meth:`course.bezier.BezierCurve.de_casteljau`.

    Parameters
    ----------
    curve : BSplineCurve or NURBSCurve
        Anything with ``control_points``, ``order`` and ``knots``; a curve with
        ``homogeneous`` points (a NURBS curve) runs on (w P, w), and every level is
        projected back by dividing by its weight.
    lam : float
        One parameter in ``curve.domain``.

    Returns
    -------
    list of numpy.ndarray
        d levels for order d: ``levels[0]`` is the d control points that act on λ,
        ``levels[r]`` has d-r points, each on the segment between two points of level
        r-1, and ``levels[-1]`` is the point P(λ), shape (1, dim).

    Examples
    --------
    >>> import numpy as np
    >>> from course.bspline import BSplineCurve
    >>> curve = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], order=3)
    >>> levels = de_boor(curve, 1.5)
    >>> [len(level) for level in levels]
    [3, 2, 1]
    >>> bool(np.allclose(levels[-1][0], curve(1.5)))
    True
    """
    homogeneous = getattr(curve, "homogeneous", None)
    if homogeneous is not None:  # a NURBS curve: run on (w P, w) and project every level
        _, levels = de_boor_levels(homogeneous, curve.order, curve.knots, lam)
        return [level[:, :-1] / level[:, -1:] for level in levels]
    _, levels = de_boor_levels(curve.control_points, curve.order, curve.knots, lam)
    return levels


# ---------------------------------------------------------------------- knot insertion


def insert_knot(points, order, knots, knot, times=1):
    """Boehm's knot insertion: the same curve with ``knot`` added ``times`` times.

    Parameters
    ----------
    points : array_like, shape (n+1, k)
    order : int
        d = degree + 1.
    knots : array_like, shape (n+1+d,)
    knot : float
        The new knot, inside the domain [λ_{d-1}, λ_{n+1}]; within round-off (1e-12 of
        the domain's width) of an existing knot it is taken to be that knot.
    times : int, default 1
        How many copies to insert; the knot's multiplicity afterwards is at most d.

    Returns
    -------
    points : numpy.ndarray, shape (n+1+times, k)
    knots : numpy.ndarray, shape (n+1+d+times,)

    Raises
    ------
    ValueError
        If the knot lies outside the domain, or its multiplicity would exceed the order
        d (a knot of multiplicity d already splits the curve into separate pieces).
    TypeError
        For non-numeric arguments.

    Notes
    -----
    With λ_k <= u < λ_{k+1}, u of multiplicity s, and p = d - 1 (*The NURBS Book*
    A5.1 with r = 1, repeated):

    .. math::

        Q_i = \\begin{cases} P_i & i \\le k-p \\\\
              α_i P_i + (1-α_i) P_{i-1} & k-p+1 \\le i \\le k-s \\\\
              P_{i-1} & i \\ge k-s+1 \\end{cases},
        \\qquad α_i = \\frac{u - λ_i}{λ_{i+p} - λ_i}.

    Each new point lies on a leg of the old control polygon, so the polygon moves towards
    the curve (corner cutting).

    Examples
    --------
    >>> import numpy as np
    >>> P = np.array([[0.0, 0.0], [1, 2], [3, 2], [4, 0]])
    >>> Q, t = insert_knot(P, 4, [0, 0, 0, 0, 1, 1, 1, 1], 0.5)
    >>> t.tolist()
    [0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0]
    >>> Q[1:4].tolist()
    [[0.5, 1.0], [2.0, 2.0], [3.5, 1.0]]
    """
    points, order, knots = check_spline(points, order, knots)
    knot = _check_knot(knot, order, knots, "knot")
    times = as_int(times, "times", minimum=1, rule="insert the knot at least once")
    present = multiplicity(knots, knot)
    if present + times > order:
        raise ValueError(
            f"knot {knot:g} has multiplicity {present}; inserting it {times} more time(s) "
            f"would make {present + times}, past the order d={order} (a knot may appear at "
            f"most d times)")
    for _ in range(times):
        points, knots = _boehm_once(points, order, knots, knot)
    return points, knots


def _check_knot(knot, order, knots, name):
    """One new knot in the domain [λ_{d-1}, λ_{n+1}], moved onto a knot within round-off."""
    lo, hi = domain_of(order, knots)
    value = as_single_parameter(knot, (lo, hi), name, "one knot at a time")
    return float(_snap(np.array([value]), knots, lo, hi)[0])


def _snap(values, knots, lo, hi):
    """Move new knots within round-off of an existing knot onto it.

    A span narrower than about 1e-12 of the domain carries no geometry but makes the
    span's polynomial coefficients overflow; the curve is the same whichever value is
    inserted, so snapping changes nothing it draws.
    """
    slack = DOMAIN_SLACK * (hi - lo)
    nearest = np.clip(np.searchsorted(knots, values), 1, len(knots) - 1)
    for candidate in (knots[nearest - 1], knots[nearest]):
        close = np.abs(values - candidate) <= slack
        values = np.where(close, candidate, values)
    return values


def _boehm_once(points, order, knots, knot):
    degree = order - 1
    k = int(np.searchsorted(knots, knot, side="right")) - 1
    s = multiplicity(knots, knot)
    first, last = k - degree + 1, k - s  # the points that change
    new = np.empty((points.shape[0] + 1, points.shape[1]))
    new[:first] = points[:first]
    new[last + 1:] = points[last:]
    if last >= first:
        i = np.arange(first, last + 1)
        alpha = ((knot - knots[i]) / (knots[i + degree] - knots[i]))[:, None]
        new[first:last + 1] = alpha * points[i] + (1 - alpha) * points[i - 1]
    return new, np.insert(knots, k + 1, knot)


# ------------------------------------------------------------------------ knot removal


def distance_tolerance(tol, points):
    """Check how far an operation may move a curve; return it as a float.

    Parameters
    ----------
    tol : float or None
        A non-negative distance in the curve's units; ``float("inf")`` allows any change.
        None means round-off: 1e-10 of the size of the control points' box, so that only
        an operation that leaves the curve as it is goes through.
    points : array_like, shape (n+1, k)
        The control points that set that size.
    """
    if tol is None:
        points = np.asarray(points, dtype=float)
        size = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
        return 1e-10 * (size if size > 0 else 1.0)
    if isinstance(tol, bool) or not isinstance(tol, (int, float, np.integer, np.floating)):
        raise TypeError(f"tol must be a distance (a number) or None; got {tol!r}")
    tol = float(tol)
    if np.isnan(tol) or tol < 0:
        raise ValueError(f"tol must be a non-negative distance (inf removes regardless); "
                         f"got {tol!r}")
    return tol


def remove_knot_once(points, order, knots, knot):
    r"""One step of *The NURBS Book*'s A5.8: remove one copy of ``knot`` and say how far it moves.

    Parameters
    ----------
    points : array_like, shape (n+1, k)
    order : int
        d = p + 1.
    knots : array_like, shape (n+1+d,)
    knot : float
        An interior knot u, exactly a value of ``knots``, of multiplicity s >= 1.

    Returns
    -------
    points, knots : numpy.ndarray, shapes (n, k) and (n+d,)
        The spline with one copy of u less.
    bound : float
        The removal test's distance (A5.8): an upper bound of max_λ |new(λ) - old(λ)|.

    Notes
    -----
    Let r be the last index of u (λ_r = u) and first = r - p, last = r - s. Inserting u
    into the spline R on the knots without one copy gives back P when (:func:`insert_knot`)

    .. math::

        P_i = α_i R_i + (1 - α_i) R_{i-1}, \qquad
        α_i = \frac{u - λ_i}{λ_{i+p+1} - λ_i}, \qquad first \le i \le last,

    with R_i = P_i before the window and R_i = P_{i+1} after it: p - s + 1 equations for
    the p - s unknowns R_first ... R_{last-1}, all with 0 < α_i < 1 (for s = d the only
    relation is P_{first-1} = P_first). A5.8 solves them from both ends (eq. 5.28):

    .. math::

        R_i = \frac{P_i - (1 - α_i) R_{i-1}}{α_i} \ (i = first, first+1, \dots), \qquad
        R_{j-1} = \frac{P_j - α_j R_j}{1 - α_j} \ (j = last, last-1, \dots),

    until the two sweeps meet, and then tests the one relation left over:

    * p - s even: one equation i is unused; its residual e = P_i - (α_i R_i + (1 - α_i)
      R_{i-1}) is the distance tested.
    * p - s odd: both sweeps computed the middle point, L from the left and M from the
      right; the distance tested is |L - M|. M is kept (A5.8's "first control point out"
      is L), which leaves the residual α_c (M - L) in one equation.

    Either way, inserting u back into R gives P but at one index k, off by at most that
    distance, so old - new = (P_k - Q_k) N_k(λ), 0 <= N_k <= 1 (7.5.2), is no larger (with
    weights, A5.8's TOL is d w_min / (1 + |P|_max), eq. 5.30; here TOL = d).
    """
    points, order, knots = check_spline(points, order, knots)
    lo, hi = domain_of(order, knots)
    if not (np.any(knots == knot) and lo < knot < hi):
        raise ValueError(f"knot must be one of the knots, strictly inside the domain "
                         f"[{lo:g}, {hi:g}]; got {knot!r}")
    degree = order - 1
    r = int(np.nonzero(knots == knot)[0][-1])
    s = multiplicity(knots, knot)
    first, last = r - degree, r - s

    def alpha(i):
        return (knot - knots[i]) / (knots[i + degree + 1] - knots[i])
    left, right = {first - 1: points[first - 1]}, {last: points[last + 1]}  # R_i by sweep
    i, j = first, last
    while j - i > 0:                        # A5.8's while (j - i > t), one copy at a time
        left[i] = (points[i] - (1 - alpha(i)) * left[i - 1]) / alpha(i)
        right[j - 1] = (points[j] - alpha(j) * right[j]) / (1 - alpha(j))
        i, j = i + 1, j - 1
    if j < i:                               # the sweeps crossed: both computed R_j
        bound = float(np.linalg.norm(left[j] - right[j]))
    else:                                   # equation i is the one left over
        residual = points[i] - (alpha(i) * right[i] + (1 - alpha(i)) * left[i - 1])
        bound = float(np.linalg.norm(residual))
    # R_{first-1} ... R_last: from the left before j, from the right from j on.
    window = [left[k] if k < j else right[k] for k in range(first - 1, last + 1)]
    new = np.concatenate([points[:first - 1], window, points[last + 2:]])
    return new, np.delete(knots, r), bound


def remove_knot(curve, knot, times=1, tol=None, *, partial=False):
    r"""The B-spline with ``knot`` removed ``times`` times, if the curve moves at most ``tol``.

    The inverse of :func:`insert_knot`, beyond the chapter: *The NURBS Book*, A5.8.

    Parameters
    ----------
    curve : course.bspline.BSplineCurve
        A polynomial B-spline (a NURBS curve is refused: its weights would change too).
    knot : float
        An interior knot of the curve (strictly inside its domain).
    times : int, default 1
        How many copies to remove, at most its multiplicity.
    tol : float or None, default None
        The largest distance the curve may move, in its units. None: 1e-10 of the control
        points' size (remove only copies the curve does not need); ``float("inf")``:
        remove regardless, as geomdl's ``remove_knot`` does.
    partial : bool, default False
        Remove as many copies as stay within ``tol``, up to ``times``, instead of refusing
        when fewer than ``times`` can go (A5.8 returns that count t; here it is
        ``multiplicity(curve.knots, knot) - multiplicity(new.knots, knot)``).

    Returns
    -------
    course.bspline.BSplineCurve
        With ``times`` fewer control points and knots (or fewer, with ``partial``), and
        ``max |new(λ) - curve(λ)| <= tol``. A closed (periodic) curve comes back as the
        open B-spline on its wrapped points (one knot less breaks the knots' period).

    Raises
    ------
    ValueError
        If ``knot`` is not an interior knot, ``times`` exceeds its multiplicity, or
        removing ``times`` copies would move the curve by more than ``tol`` (the message
        says by how much, and how many copies fit).
    TypeError
        If ``curve`` is not a B-spline curve or an argument is not a number.

    Notes
    -----
    Each copy goes by :func:`remove_knot_once`, A5.8's loop body, whose tested distance
    bounds that copy's move. A5.8 keeps the knot vector and shifts indices by t (its α use
    λ_{i+p+1+t} and λ_{j-t}); dropping the copy after each step is the same arithmetic.
    A5.8 compares each step with TOL alone; moves add up (triangle inequality), so here
    the sum of the distances must stay within ``tol``.

    Examples
    --------
    >>> import numpy as np
    >>> from course.bspline import BSplineCurve
    >>> c = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], order=4)
    >>> back = remove_knot(c.insert_knot(0.5), 0.5)
    >>> bool(np.allclose(back.control_points, c.control_points))
    True
    """
    if (getattr(curve, "knots", None) is None or getattr(curve, "order", None) is None
            or getattr(curve, "homogeneous", None) is not None):
        raise TypeError(f"curve must be a course.bspline.BSplineCurve (knots and control "
                        f"points are what knot removal edits); got {type(curve).__name__}")
    if not isinstance(partial, (bool, np.bool_)):
        raise TypeError(f"partial must be True or False; got {partial!r}")
    points, order, knots = check_spline(curve.control_points, curve.order, curve.knots)
    value = as_single_number(knot, "knot", "one knot value")
    times = as_int(times, "times", minimum=1, rule="remove the knot at least once")
    tol = distance_tolerance(tol, points)
    lo, hi = domain_of(order, knots)
    near = np.abs(knots - value) <= 1e-12 * (hi - lo)
    if not np.any(near) or not lo < value < hi:
        raise ValueError(f"knot must be an interior knot of the curve, strictly inside its "
                         f"domain [{lo:g}, {hi:g}]; {value:g} is not one")
    value = float(knots[near][0])
    present = multiplicity(knots, value)
    if times > present:
        raise ValueError(f"times must be at most the knot's multiplicity {present}; got {times}")
    moved, removed = 0.0, 0
    for _ in range(times):
        fewer, coarser, bound = remove_knot_once(points, order, knots, value)
        if moved + bound > tol:
            if partial:
                break
            fits = (f"only {removed} of them fit" if removed else "not even one fits")
            raise ValueError(f"knot {value:g} cannot be removed {times} time(s) within tol = "
                             f"{tol:g}: the curve would move by up to {moved + bound:g} "
                             f"({fits}; partial=True removes those that do)")
        points, knots, moved, removed = fewer, coarser, moved + bound, removed + 1
    return type(curve)(points, order=order, knots=knots)


def refine_knots(points, order, knots, new_knots):
    """Insert many knots at once (the Oslo algorithm, in its blossom form).

    Parameters
    ----------
    points : array_like, shape (n+1, k)
    order : int
        d = degree + 1.
    knots : array_like, shape (n+1+d,)
    new_knots : array_like, shape (r,)
        The knots to add, in any order, each inside the domain; repeats are allowed as
        long as no knot ends up with multiplicity above d. A new knot within round-off
        (1e-12 of the domain's width) of an existing knot is taken to be that knot.

    Returns
    -------
    points : numpy.ndarray, shape (n+1+r, k)
    knots : numpy.ndarray, shape (n+1+d+r,)
        The merged, sorted knot vector τ.

    Raises
    ------
    ValueError
        For knots outside the domain or a multiplicity above the order d.

    Notes
    -----
    The new control point Q_j is the blossom of the curve at τ_{j+1} ... τ_{j+p}
    (de Boor-Fix), evaluated with the old knots on a non-empty old span that contains a
    non-empty new span ν with j <= ν <= j+p. All r+n+1 blossoms are evaluated together,
    p levels of array arithmetic, so the cost is O((n+r) d²) with no Python loop over the
    knots. The result equals r applications of :func:`insert_knot` (and of *The NURBS
    Book*'s A5.4) up to rounding.
    """
    points, order, knots = check_spline(points, order, knots)
    new_knots = check_finite(as_float_array(new_knots, "new_knots"), "new_knots").reshape(-1)
    lo, hi = domain_of(order, knots)
    if new_knots.size == 0:
        return points.copy(), knots.copy()
    if new_knots.min() < lo or new_knots.max() > hi:
        bad = new_knots[(new_knots < lo) | (new_knots > hi)][0]
        raise ValueError(f"new_knots must lie in the curve's domain [λ_{{d-1}}, λ_{{n+1}}] = "
                         f"[{lo:g}, {hi:g}]; got {bad:g}")
    new_knots = _snap(new_knots, knots, lo, hi)
    tau = np.sort(np.concatenate([knots, new_knots]))
    values, counts = np.unique(tau, return_counts=True)
    if counts.max() > order:
        bad = values[np.argmax(counts)]
        raise ValueError(f"new_knots: knot {bad:g} would have multiplicity {counts.max()}, past "
                         f"the order d={order} (a knot may appear at most d times)")
    return _blossom_at_knots(points, order, knots, tau, order), tau


def _blossom_at_knots(points, order, knots, tau, new_order):
    """Control points on knots ``tau`` (order ``new_order``), each as blossom arguments.

    For ``new_order == order`` this is refinement. For ``new_order == order + 1`` it is
    degree elevation: the degree-(p+1) blossom is the average of the degree-p blossoms
    that leave out one argument.
    """
    degree, new_degree = order - 1, new_order - 1
    n_new = len(tau) - new_order
    j = np.arange(n_new)
    # A non-empty new span ν in j ... j+new_degree inside the new domain, for every j.
    inner = np.arange(new_degree, n_new)  # new domain spans
    nonempty = inner[tau[inner] < tau[inner + 1]]
    pick = np.searchsorted(nonempty, np.clip(j, new_degree, None))
    nu = nonempty[np.minimum(pick, nonempty.size - 1)]
    # The old span that contains it (at its midpoint, away from knots).
    middle = 0.5 * (tau[nu] + tau[nu + 1])
    mu = find_spans(order, knots, middle)
    args = tau[j[:, None] + 1 + np.arange(new_degree)]  # (n_new, new_degree)
    if new_degree == degree:
        return blossom(points, order, knots, mu, args)
    total = 0.0
    for leave_out in range(new_degree):
        keep = np.delete(args, leave_out, axis=1)
        total = total + blossom(points, order, knots, mu, keep)
    return total / new_degree


# ---------------------------------------------------------------- extraction, elevation


def extract_bezier(points, order, knots):
    """Bézier extraction: the control points of the curve on each non-empty span.

    Parameters
    ----------
    points : array_like, shape (n+1, k)
    order : int
        d = degree + 1.
    knots : array_like, shape (n+1+d,)

    Returns
    -------
    breaks : numpy.ndarray, shape (m+1,)
        The ends of the m non-empty spans of the domain.
    pieces : numpy.ndarray, shape (m, d, k)
        ``pieces[q]`` are the d Bézier control points (degree d-1, eq. 7.11) of the curve
        on [breaks[q], breaks[q+1]], reparametrised to [0, 1].

    Notes
    -----
    On the span [a, b] the i-th Bézier point is the blossom b(a, ..., a, b, ..., b) with
    i arguments equal to b: the same points that inserting every interior knot until it
    has multiplicity d-1 (*The NURBS Book* A5.6) would give.
    """
    points, order, knots = check_spline(points, order, knots)
    degree = order - 1
    n_points = len(points)
    candidates = np.arange(order - 1, n_points)
    spans = candidates[knots[candidates] < knots[candidates + 1]]
    a, b = knots[spans], knots[spans + 1]
    count_b = np.arange(order)  # Bézier point i has i arguments equal to b
    columns = np.arange(degree)
    use_b = columns[None, :] >= (degree - count_b)[:, None]  # (d, p)
    args = np.where(use_b[None], b[:, None, None], a[:, None, None])  # (m, d, p)
    mu = np.repeat(spans, order)
    flat = blossom(points, order, knots, mu, args.reshape(-1, degree)) if degree else (
        points[mu])
    return np.append(a, b[-1]), flat.reshape(len(spans), order, points.shape[1])


def clamp(points, order, knots):
    """Rewrite a spline on knots whose ends have multiplicity d (the same curve).

    Returns
    -------
    points, knots : numpy.ndarray
        With λ_0 = ... = λ_{d-1} and λ_{n+1} = ... = λ_{n+d}; the curve starts at the
        first control point and ends at the last.
    """
    points, order, knots = check_spline(points, order, knots)
    lo, hi = domain_of(order, knots)
    extra = [lo] * (order - multiplicity(knots, lo)) + [hi] * (order - multiplicity(knots, hi))
    points, knots = refine_knots(points, order, knots, extra)
    first = int(np.searchsorted(knots, lo, side="left"))
    last = int(np.searchsorted(knots, hi, side="right"))
    keep = slice(first, last)
    return points[first:last - order], knots[keep]


def elevate_degree(points, order, knots):
    """Degree elevation: the same curve as a B-spline of order d+1.

    Parameters
    ----------
    points : array_like, shape (n+1, k)
    order : int
        d = degree + 1.
    knots : array_like, shape (n+1+d,)

    Returns
    -------
    points : numpy.ndarray
    knots : numpy.ndarray
        A clamped knot vector on the same domain in which every distinct knot of the
        domain appears once more, so the continuity at each knot is unchanged; order d+1.

    Notes
    -----
    The curve is first clamped (:func:`clamp`). A polynomial of degree p is also one of
    degree p+1, whose blossom is

    .. math::

        b^{+}(u_1, \\dots, u_{p+1}) = \\frac{1}{p+1} \\sum_{l=1}^{p+1}
            b(u_1, \\dots, u_{l-1}, u_{l+1}, \\dots, u_{p+1}),

    and by de Boor-Fix the new control points are b^+ at the new knots. This is the
    B-spline counterpart of :meth:`course.bezier.BezierCurve.elevate`.
    """
    _, order, _ = check_spline(points, order, knots)
    points, knots = clamp(points, order, knots)
    values = np.unique(knots)
    tau = np.sort(np.concatenate([knots, values]))
    return _blossom_at_knots(points, order, knots, tau, order + 1), tau


# --------------------------------------------------------------------- SymPy derivation


def derive_knot_insertion(knots, order, knot):
    """Derive, in SymPy, the control points after inserting ``knot`` once.

    The new control points Q_0 ... Q_{n+1} are unknowns. On every non-empty span of the
    new knot vector, the old curve and the new one must be the same polynomial in λ
    (each piece written out by de Boor's recursion with symbolic control points
    P_0 ... P_n); equating the coefficients of every power of λ gives a linear system,
    which SymPy solves exactly.

    Parameters
    ----------
    knots : sequence of numbers
        The old knots (ints, fractions or SymPy rationals keep the result exact).
    order : int
        d.
    knot : number
        The knot to insert, inside the domain.

    Returns
    -------
    dict
        ``"old"``: the symbols P_i; ``"new"``: the expression of each Q_j in the P_i;
        ``"alpha"``: for every Q_j that is a blend α P_j + (1-α) P_{j-1} of two old points,
        the exact α (Boehm's coefficient (u - λ_j)/(λ_{j+d-1} - λ_j)).

    Examples
    --------
    >>> result = derive_knot_insertion([0, 0, 0, 1, 2, 2, 2], 3, 1.5)
    >>> result["alpha"]
    {2: 3/4, 3: 1/2}
    """
    import sympy

    exact = [sympy.nsimplify(k) for k in knots]
    u = sympy.nsimplify(knot)
    n_points = len(exact) - order
    _check_knot(float(u), order, np.array([float(k) for k in exact]), "knot")
    tau = sorted(exact + [u])
    lam = sympy.Symbol("lambda")
    old = sympy.symbols(f"P_0:{n_points}")
    new = sympy.symbols(f"Q_0:{n_points + 1}")
    equations = []
    for mu in range(order - 1, n_points + 1):
        if not tau[mu] < tau[mu + 1]:
            continue
        middle = (tau[mu] + tau[mu + 1]) / 2
        old_span = max(j for j in range(order - 1, n_points) if exact[j] <= middle)
        difference = (_symbolic_piece(old, order, exact, old_span, lam)
                      - _symbolic_piece(new, order, tau, mu, lam))
        equations.extend(sympy.Poly(sympy.expand(difference), lam).all_coeffs())
    solution = sympy.solve(equations, new, dict=True)[0]
    expressions = [sympy.expand(solution.get(q, q)) for q in new]
    alpha = {}
    for j, expr in enumerate(expressions):
        if 1 <= j < n_points:
            a = expr.coeff(old[j])
            if sympy.simplify(expr - a * old[j] - (1 - a) * old[j - 1]) == 0 and a not in (0, 1):
                alpha[j] = a
    return {"old": old, "new": expressions, "alpha": alpha}


def _symbolic_piece(points, order, knots, span, lam):
    """The curve on ``span`` as a SymPy expression in λ (de Boor's recursion)."""
    degree = order - 1
    work = [points[span - degree + a] for a in range(order)]
    for r in range(1, order):
        nxt = []
        for a in range(order - r):
            i = span - degree + r + a
            alpha = (lam - knots[i]) / (knots[i + order - r] - knots[i])
            nxt.append((1 - alpha) * work[a] + alpha * work[a + 1])
        work = nxt
    return work[0]
