"""Interrogating a curve: extremities, tight bounds, inflections, the cubic's canonical form.

Beyond the chapter. These are the questions of Pomax's *A Primer on Bézier Curves*
(sections "Extremities", "Bounding boxes", "Curve inflections", "Canonical form" and
"Finding Y, given X"), answered for every :class:`course.curve.Curve`:

* where does a coordinate turn round? :func:`extrema`;
* what is the smallest axis-aligned box around the curve? :func:`bounding_box`;
* where does a plane curve change the way it bends? :func:`inflections`;
* is a cubic an arch, does it have one or two inflections, a loop or a cusp?
  :func:`classify_cubic` (Stone & DeRose 1989);
* where does a plane curve cross the vertical line at x? :func:`y_given_x`.

Every answer is exact per piece: the curve tells its pieces between its ``breaks`` in
Bernstein form (:meth:`course.curve.Curve.bernstein_form`, eq. 7.11-7.12), which is
rewritten in powers of the local parameter u ∈ [0, 1], and the question becomes the real
roots of a polynomial on [0, 1]. A polynomial piece has weights 1; a rational piece
(NURBS) is the projection of a polynomial one in homogeneous coordinates (wx, wy, w), and
the same formulas apply to the homogeneous polynomials X, Y, W, so nothing here asks what
kind of curve it was given. A curve that cannot say its pieces (a derivative of a NURBS
curve, say) is searched numerically instead: its derivative sampled densely per piece and
each sign change bisected to round-off.
"""

import numpy as np
from numpy.polynomial import polynomial as P

from course import _interrogation_kernel as kernel
from course._bernstein import bernstein_to_power
from course._curve_checks import check_curve, curve_size
from course._validation import as_float_array, check_finite

__all__ = ["bounding_box", "canonical_point", "canonical_regions", "classify_cubic",
           "derive_cusp_curve", "extrema", "inflections", "y_given_x"]

#: A polynomial coefficient smaller than this fraction of the largest is round-off.
_NEGLIGIBLE = 1e-12

#: A root whose imaginary part is below this is real (double roots split by ~sqrt(eps)).
_IMAGINARY = 1e-6

#: Samples per piece for the numerical search of a curve that has no Bernstein form.
_SAMPLES = 64


# ----------------------------------------------------------------------------- pieces


def _homogeneous_pieces(curve):
    """The curve's pieces as homogeneous power polynomials in u ∈ [0, 1].

    Returns ``breaks`` (S + 1,) and ``coef`` (S, n + 1, dim + 1): ``coef[j, p, k]``
    multiplies u**p in coordinate k of piece j, the last coordinate being the weight W
    (1 for a polynomial curve); None if the curve cannot say its pieces.
    """
    try:
        control, weights = curve.bernstein_form()
    except TypeError:
        return np.asarray(curve.breaks, dtype=float), None
    control = np.asarray(control, dtype=float)
    weights = np.ones(control.shape[:2]) if weights is None else np.asarray(weights, float)
    homogeneous = np.concatenate([control * weights[:, :, None], weights[:, :, None]], axis=2)
    n = control.shape[1] - 1
    return np.asarray(curve.breaks, dtype=float), bernstein_to_power(n) @ homogeneous


def _trim(c):
    """Drop the leading coefficients that are round-off (the top terms of X'W - XW' cancel)."""
    c = np.asarray(c, dtype=float)
    size = np.abs(c).max() if c.size else 0.0
    if size == 0.0:
        return np.zeros(1)
    keep = np.nonzero(np.abs(c) > _NEGLIGIBLE * size)[0]
    return c[: keep[-1] + 1]


def _unit_roots(c):
    """The real roots in [0, 1] of the power polynomial ``c`` (ascending), sorted.

    An identically zero polynomial has no isolated roots: the caller skips it. Each
    candidate is polished by two Newton steps and kept only if the polynomial is zero
    there to round-off (|p(u)| below 1e-9 of the sum of |coefficients|).
    """
    c = _trim(c)
    if len(c) < 2:
        return np.empty(0)
    roots = P.polyroots(c)
    scale = np.abs(c).sum()
    candidates = roots.real[np.abs(roots.imag) <= _IMAGINARY * np.maximum(1.0, np.abs(roots))]
    candidates = candidates[(candidates > -1e-7) & (candidates < 1 + 1e-7)]
    dc = P.polyder(c)
    found = []
    for u in candidates:
        for _ in range(2):
            slope = P.polyval(u, dc)
            if slope != 0.0:
                step = P.polyval(u, c) / slope
                if abs(step) < 1e-6:
                    u -= step
        u = min(max(u, 0.0), 1.0)
        if abs(P.polyval(u, c)) <= 1e-9 * scale:
            found.append(u)
    return np.unique(np.round(np.asarray(found), 14))


def _to_global(breaks, j, u):
    j = np.asarray(j)
    return breaks[j] + (breaks[j + 1] - breaks[j]) * np.asarray(u)


def _sorted_unique(values, curve):
    """Sort parameters and merge those closer than round-off of the domain (one per break)."""
    values = np.sort(np.asarray(values, dtype=float))
    if values.size < 2:
        return values
    lo, hi = curve.domain
    gap = 1e-10 * (hi - lo)
    keep = np.concatenate([[True], np.diff(values) > gap])
    return values[keep]


def _numerical_roots(curve, breaks, function):
    """Sign changes of ``function(lam)`` (shape (m, k)) per piece, bisected to round-off."""
    found = []
    for j in range(len(breaks) - 1):
        lam = np.linspace(breaks[j], breaks[j + 1], _SAMPLES + 1)
        values = function(lam)
        for k in range(values.shape[1]):
            v = values[:, k]
            found.extend(lam[v == 0.0])
            for i in np.nonzero(v[:-1] * v[1:] < 0)[0]:
                a, b, fa = lam[i], lam[i + 1], v[i]
                for _ in range(60):
                    m = 0.5 * (a + b)
                    fm = function(np.array([m]))[0, k]
                    if fm == 0.0:
                        a = b = m
                        break
                    if (fm < 0) == (fa < 0):
                        a, fa = m, fm
                    else:
                        b = m
                m = 0.5 * (a + b)
                # A jump across zero at a break (a derivative that is not continuous
                # there) brackets a sign change too, but no zero: keep only zeros.
                if abs(function(np.array([m]))[0, k]) <= 1e-8 * np.abs(v).max():
                    found.append(m)
    return _sorted_unique(found, curve)


def _check_plane(curve, what):
    check_curve(curve)
    if curve.dim != 2:
        raise ValueError(f"curve must be a plane curve (dim 2) for {what}; got dim "
                         f"{curve.dim}")


# ---------------------------------------------------------------------------- extrema


def _derivative_numerators(coef_piece):
    """The numerators of dx_k/du for each coordinate k of one homogeneous piece.

    x_k = X_k / W, so by the quotient rule dx_k/du = (X_k' W - X_k W') / W²; W > 0 on a
    piece of positive weights, so the zeros are those of N_k = X_k' W - X_k W'.
    For a polynomial piece W = 1 and N_k = X_k'.
    """
    w = coef_piece[:, -1]
    dw = P.polyder(w)
    return [P.polysub(P.polymul(P.polyder(coef_piece[:, k]), w),
                      P.polymul(coef_piece[:, k], dw)) for k in range(coef_piece.shape[1] - 1)]


def extrema(curve):
    r"""The parameters where some coordinate of the curve has zero derivative.

    Parameters
    ----------
    curve : course.curve.Curve
        Any curve of the course, 2-D or 3-D.

    Returns
    -------
    numpy.ndarray
        The sorted parameters λ in ``curve.domain`` (its ends included when a derivative
        vanishes there) where dx_k/dλ = 0 for some coordinate k. A coordinate that is
        constant on a piece (every λ would do) gives no parameter there.

    Raises
    ------
    TypeError
        If ``curve`` is not a course curve.

    Notes
    -----
    Pomax, *A Primer on Bézier Curves*, "Component functions" and "Extremities": on each
    piece between consecutive ``breaks`` the coordinate x_k is a polynomial (or, for a
    rational piece, X_k / W with homogeneous polynomials from eq. 7.11), and its derivative
    is zero where the numerator of the quotient rule

    .. math::

        N_k(u) = X_k'(u) W(u) - X_k(u) W'(u)

    is (W = 1 for a polynomial piece, so N_k = X_k'). The real roots of N_k on [0, 1] are
    found from its power form (companion-matrix eigenvalues, polished by Newton's method)
    and mapped to λ = λ_j + (λ_{j+1} - λ_j) u. A curve whose pieces are not polynomials of
    its degree is searched numerically (sign changes of ``curve(lam, 1)``, bisected).

    Examples
    --------
    >>> from course.bezier import BezierCurve
    >>> extrema(BezierCurve([[0, 0], [1, 2], [2, 0]])).tolist()
    [0.5]
    """
    check_curve(curve)
    breaks, coef = _homogeneous_pieces(curve)
    if coef is None:
        return _numerical_roots(curve, breaks, lambda lam: curve.evaluate_checked(lam, 1))
    # All pieces and coordinates at once (course._interrogation_kernel); the same
    # computation piece by piece is _extrema_per_piece, which the tests compare with it.
    numerators = kernel.derivative_numerators(coef)
    dim = curve.dim
    piece_scale = np.abs(numerators).max(axis=1).reshape(len(coef), dim).max(axis=1)
    rows, roots = kernel.unit_roots(numerators, np.repeat(piece_scale, dim))
    return _sorted_unique(_to_global(breaks, rows // dim, roots), curve)


def _extrema_per_piece(curve):
    """:func:`extrema` written piece by piece and coordinate by coordinate (readable)."""
    breaks, coef = _homogeneous_pieces(curve)
    found = []
    for j, piece in enumerate(coef):
        numerators = _derivative_numerators(piece)
        # A coordinate constant on the piece has a numerator of round-off only.
        scale = max(np.abs(n).max() for n in numerators)
        for numerator in numerators:
            if np.abs(numerator).max() > _NEGLIGIBLE * scale:
                found.extend(_to_global(breaks, j, _unit_roots(numerator)))
    return _sorted_unique(found, curve)


def bounding_box(curve):
    """The tight axis-aligned box of the curve: its lower and upper corners.

    Parameters
    ----------
    curve : course.curve.Curve
        Any curve of the course, 2-D or 3-D.

    Returns
    -------
    lower, upper : numpy.ndarray, shape (dim,)
        The smallest and largest value of each coordinate over the domain.

    Raises
    ------
    TypeError
        If ``curve`` is not a course curve.

    Notes
    -----
    Pomax, *A Primer on Bézier Curves*, "Bounding boxes": a coordinate takes its extreme
    values at the ends of the domain or where its derivative is zero, so the box of the
    points at the domain's ends, at the breaks (where a derivative may jump) and at
    :func:`extrema` is the tight box. For a curve with the convex-hull property
    (Bézier, B-spline, NURBS of positive weights, 7.4.2 d) it lies inside the box of the
    control points, usually strictly: the control points of a cubic rarely all lie on it.

    Examples
    --------
    >>> from course.bezier import BezierCurve
    >>> lower, upper = bounding_box(BezierCurve([[0, 0], [1, 2], [2, 0]]))
    >>> lower.tolist(), upper.tolist()
    ([0.0, 0.0], [2.0, 1.0])
    """
    check_curve(curve)
    lam = np.concatenate([np.asarray(curve.breaks, dtype=float), extrema(curve)])
    lo, hi = curve.domain
    points = curve.evaluate_checked(np.clip(lam, lo, hi), 0)
    return points.min(axis=0), points.max(axis=0)


# ------------------------------------------------------------------------ inflections


def _curvature_numerator(piece):
    r"""det[H, H', H''] of one homogeneous plane piece H = (X, Y, W), a power polynomial.

    For x = X/W, y = Y/W: x'y'' - y'x'' = det[H, H', H''] / W³ (W > 0), so the signed
    curvature has the sign of this determinant; for W = 1 it is X'Y'' - Y'X''.
    """
    h = [piece[:, k] for k in range(3)]
    d1 = [P.polyder(c) for c in h]
    d2 = [P.polyder(c, 2) for c in h]

    def minor(a, b):  # a[0]*b[1] - a[1]*b[0] of two rows, as polynomials
        return P.polysub(P.polymul(a[0], b[1]), P.polymul(a[1], b[0]))

    # Expand along the weight column (index 2): det = W (X'Y''-Y'X'') - W' (XY''-YX'')
    #                                               + W'' (XY'-YX').
    total = P.polymul(h[2], minor(d1, d2))
    total = P.polysub(total, P.polymul(d1[2], minor(h, d2)))
    return P.polyadd(total, P.polymul(d2[2], minor(h, d1)))


def inflections(curve):
    r"""The parameters where a plane curve's signed curvature changes sign.

    Parameters
    ----------
    curve : course.curve.Curve
        A plane curve (dim 2) of the course.

    Returns
    -------
    numpy.ndarray
        The sorted parameters in the open domain where the curvature changes sign: the
        odd-multiplicity zeros of x'y'' - y'x'' inside a piece, and the breaks where the
        curvature has one sign on the left and the other on the right (a C1 Hermite
        spline's curvature may jump across zero there).

    Raises
    ------
    ValueError
        If the curve is not a plane curve.
    TypeError
        If ``curve`` is not a course curve.

    Notes
    -----
    Pomax, *A Primer on Bézier Curves*, "Curve inflections". The signed curvature
    κ = (x'y'' - y'x'') / |P'|³ (:func:`course.geometry.curvature`) has the sign of its
    numerator, which on a rational piece is det[H, H', H''] / W³ with H = (X, Y, W) the
    homogeneous polynomials (W = 1 for a polynomial piece). A double zero (the curvature
    touches zero and keeps its sign) is not an inflection: each zero is kept only if the
    numerator's sign differs on its two sides.

    Examples
    --------
    >>> from course.bezier import BezierCurve
    >>> inflections(BezierCurve([[0, 0], [1, 1], [2, -1], [3, 0]])).tolist()
    [0.5]
    """
    _check_plane(curve, "inflections")
    breaks, coef = _homogeneous_pieces(curve)
    lo, hi = curve.domain
    if coef is None:
        def cross(lam):
            d1, d2 = curve.evaluate_checked(lam, 1), curve.evaluate_checked(lam, 2)
            return (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])[:, None]
        found = _numerical_roots(curve, breaks, cross)
        return found[(found > lo) & (found < hi)]
    found, signs = [], []
    for j, piece in enumerate(coef):
        numerator = _trim(_curvature_numerator(piece))
        scale = np.abs(numerator).sum()
        roots = _unit_roots(numerator) if len(numerator) > 1 else np.empty(0)
        cuts = np.concatenate([[0.0], roots, [1.0]])
        mids = P.polyval(0.5 * (cuts[:-1] + cuts[1:]), numerator)
        side = np.where(np.abs(mids) <= 1e-12 * max(scale, 1e-300), 0.0, np.sign(mids))
        for i, u in enumerate(roots):
            if side[i] * side[i + 1] < 0:
                found.append(_to_global(breaks, j, u))
        signs.append((side[0], side[-1]))
    for j in range(len(signs) - 1):
        if signs[j][1] * signs[j + 1][0] < 0:
            found.append(breaks[j + 1])
    found = _sorted_unique(found, curve)
    return found[(found > lo) & (found < hi)]


# ------------------------------------------------------------------- canonical form


#: The names :func:`classify_cubic` returns.
CUBIC_CLASSES = ("arch", "single inflection", "double inflection", "loop", "cusp")


def canonical_point(points):
    """The fourth control point of a cubic in the Stone-DeRose canonical frame.

    Parameters
    ----------
    points : array_like, shape (4, 2)
        The Bézier points P_0 ... P_3 of a plane cubic.

    Returns
    -------
    numpy.ndarray, shape (2,)
        The image of P_3 under the affine map that sends P_0, P_1, P_2 to (0, 0), (0, 1)
        and (1, 1) (Stone & DeRose 1989; Pomax, "Canonical form").

    Raises
    ------
    ValueError
        If the points are not four plane points, or P_0, P_1, P_2 are collinear (no such
        map exists).
    """
    points = check_finite(as_float_array(points, "points"), "points")
    if points.shape != (4, 2):
        raise ValueError(f"points must be the 4 Bézier points of a plane cubic, shape (4, 2); "
                         f"got {points.shape}")
    # The affine map sends P1 - P0 to (0, 1) and P2 - P0 to (1, 1): solve for its matrix.
    frame = np.column_stack([points[1] - points[0], points[2] - points[0]])
    size = max(np.abs(points - points[0]).max(), 1e-300)
    if abs(np.linalg.det(frame)) <= 1e-12 * size * size:
        raise ValueError("points: P_0, P_1 and P_2 are collinear, so the cubic has no "
                         "canonical form from this end")
    target = np.array([[0.0, 1.0], [1.0, 1.0]])  # columns: images of P1-P0, P2-P0
    matrix = target @ np.linalg.inv(frame)
    return matrix @ (points[3] - points[0])


def canonical_regions(x, y):
    """The class of a cubic whose canonical fourth point is (x, y) (Pomax, "Canonical form").

    Parameters
    ----------
    x, y : float
        The canonical fourth point (see :func:`canonical_point`).

    Returns
    -------
    str
        One of :data:`CUBIC_CLASSES`.

    Notes
    -----
    The map of Stone & DeRose (1989), for the curve on 0 <= u <= 1, as drawn in Pomax's
    primer: above y = 1 one inflection; below it and right of x = 1 an arch; otherwise the
    cusp parabola y = (-x² + 2x + 3)/4 separates two inflections (above) from loops, and
    the loop region ends at the curves where the loop's crossing reaches u = 0,
    y = (-x² + 3x)/3 for x <= 0, and u = 1, y = (√(3(4x - x²)) - x)/2 for 0 <= x <= 1;
    below them the curve is an arch.
    """
    if y > 1.0:
        return "single inflection"
    if x > 1.0:
        return "arch"
    cusp = (-x * x + 2.0 * x + 3.0) / 4.0
    if abs(y - cusp) <= 1e-9 * max(1.0, abs(cusp)):
        return "cusp"
    if y > cusp:
        return "double inflection"
    loop = (-x * x + 3.0 * x) / 3.0 if x <= 0.0 else (np.sqrt(3.0 * (4.0 * x - x * x)) - x) / 2.0
    return "loop" if y >= loop else "arch"


def derive_cusp_curve():
    r"""Derive, in SymPy, where the canonical fourth point gives the cubic a cusp.

    Returns
    -------
    sympy.Expr
        y as a function of the symbol x (``sympy.Symbol("x", real=True)``): the cusp
        parabola (-x² + 2x + 3)/4 of :func:`canonical_regions`.

    Notes
    -----
    With P_0, P_1, P_2 = (0, 0), (0, 1), (1, 1) and P_3 = (x, y), eq. 7.14 gives

    .. math::

        \tfrac13 P'(u) = (1-u)^2 (0, 1) + 2u(1-u) (1, 0) + u^2 (x - 1, y - 1).

    A cusp is a u with P'(u) = 0. The first coordinate, divided by u, is
    2(1 - u) + u(x - 1); eliminating u between it and the second coordinate (their
    resultant) leaves one equation in x and y, solved here for y.
    """
    import sympy as sp

    x, y, u = sp.symbols("x y u", real=True)
    first = 2 * (1 - u) + u * (x - 1)  # x-coordinate of P'(u)/3, divided by u
    second = (1 - u) ** 2 + u ** 2 * (y - 1)
    (solution,) = sp.solve(sp.resultant(first, second, u), y)
    return sp.expand(solution)


def classify_cubic(bezier):
    """Whether a plane cubic is an arch, has one or two inflections, a loop or a cusp.

    Parameters
    ----------
    bezier : course.curve.Curve
        A plane curve of degree 3 and one piece (a cubic :class:`course.bezier.BezierCurve`
        or any single-span cubic), on its whole domain.

    Returns
    -------
    str
        ``"arch"``, ``"single inflection"``, ``"double inflection"``, ``"loop"`` or
        ``"cusp"``.

    Raises
    ------
    ValueError
        If the curve is not plane, not a cubic, has more than one piece, or its control
        points all lie on a line.
    TypeError
        If ``bezier`` is not a course curve or is rational.

    Notes
    -----
    Stone & DeRose, "A geometric characterization of parametric cubic curves", ACM TOG 8
    (1989); Pomax, *A Primer on Bézier Curves*, "Canonical form". An affine map changes
    neither inflections, loops nor cusps, so a cubic is classified by where its fourth
    point lands once the first three are sent to (0, 0), (0, 1), (1, 1)
    (:func:`canonical_point`, :func:`canonical_regions`). If P_0, P_1, P_2 are collinear
    the reversed curve (P_3, P_2, P_1, P_0), which has the same shape, is used.

    Examples
    --------
    >>> from course.bezier import BezierCurve
    >>> classify_cubic(BezierCurve([[0, 0], [0, 1], [1, 1], [1, 0]]))
    'arch'
    >>> classify_cubic(BezierCurve([[0, 0], [3, 2], [-1, 2], [2, 0]]))
    'loop'
    """
    _check_plane(bezier, "classify_cubic")
    if bezier.degree != 3:
        raise ValueError(f"bezier must be a cubic (degree 3); got degree {bezier.degree}")
    if len(bezier.breaks) != 2:
        raise ValueError(f"bezier must be a single cubic piece; got {len(bezier.breaks) - 1} "
                         "pieces (classify each piece on its own)")
    control, weights = bezier.bernstein_form()
    if weights is not None and np.any(np.asarray(weights) != np.asarray(weights)[:, :1]):
        raise TypeError("bezier: a rational cubic (unequal weights) has no Stone-DeRose "
                        "canonical form; it is for polynomial cubics")
    points = np.asarray(control[0], dtype=float)
    for candidate in (points, points[::-1]):
        try:
            x, y = canonical_point(candidate)
        except ValueError:
            continue
        return canonical_regions(float(x), float(y))
    raise ValueError("bezier: the control points are collinear, so the cubic is a straight "
                     "line traced back and forth and has no canonical form")


# ---------------------------------------------------------------------------- y given x


def y_given_x(curve, x):
    """Every y where a plane curve meets the vertical line at ``x``, in order along it.

    Parameters
    ----------
    curve : course.curve.Curve
        A plane curve (dim 2) of the course.
    x : float
        The abscissa of the line.

    Returns
    -------
    numpy.ndarray
        The ordinates y(λ) at the parameters λ where x(λ) = x, sorted by λ (a curve may
        cross the line many times, or never: then the array is empty).

    Raises
    ------
    ValueError
        If the curve is not plane, ``x`` is not finite, or a piece of the curve runs along
        the line (then y is not isolated).
    TypeError
        If ``curve`` is not a course curve or ``x`` is not a number.

    Notes
    -----
    Pomax, *A Primer on Bézier Curves*, "Finding Y, given X": on each piece x(u) = X/W,
    so the crossings are the real roots in [0, 1] of X(u) - x W(u), a polynomial of the
    piece's degree (a cubic for a CSS timing curve), and y is evaluated there.

    Examples
    --------
    >>> from course.bezier import BezierCurve
    >>> y_given_x(BezierCurve([[0, 0], [1, 2], [2, 0]]), 1.0).tolist()
    [1.0]
    """
    _check_plane(curve, "y_given_x")
    if isinstance(x, bool) or not isinstance(x, (int, float, np.integer, np.floating)):
        raise TypeError(f"x must be a number, the abscissa of the vertical line; got {x!r}")
    x = float(x)
    if not np.isfinite(x):
        raise ValueError(f"x must be finite; got {x!r}")
    breaks, coef = _homogeneous_pieces(curve)
    size = curve_size(curve)
    if coef is None:
        lam = _numerical_roots(curve, breaks,
                               lambda t: curve.evaluate_checked(t, 0)[:, :1] - x)
    else:
        found = []
        for j, piece in enumerate(coef):
            line = P.polysub(piece[:, 0], x * piece[:, 2])
            if np.abs(line).max() <= 1e-13 * max(size, abs(x)) * np.abs(piece[:, 2]).max():
                raise ValueError(f"x: the curve runs along the line x = {x:g} for λ in "
                                 f"[{breaks[j]:g}, {breaks[j + 1]:g}], so y is not isolated")
            found.extend(_to_global(breaks, j, _unit_roots(line)))
        lam = _sorted_unique(found, curve)
    if not lam.size:
        return np.empty(0)
    lo, hi = curve.domain
    return curve.evaluate_checked(np.clip(lam, lo, hi), 0)[:, 1]
