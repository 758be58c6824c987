"""Beyond the chapter: rational curves (NURBS) and the exact conics.

A B-spline of section 7.5 (eq. 7.16) is a polynomial on each span, and no polynomial
traces a circle. Giving every control point P_i a weight w_i > 0 and dividing,

.. math::

    P(λ) = \\frac{\\sum_i w_i P_i B_{i,d}(λ)}{\\sum_j w_j B_{j,d}(λ)}
         = \\sum_i P_i R_{i,d}(λ), \\qquad
    R_{i,d} = \\frac{w_i B_{i,d}}{\\sum_j w_j B_{j,d}},

gives a *non-uniform rational B-spline*; with one span it is a rational Bézier curve
(eq. 7.11 with weights). The B_{i,d} are the chapter's Cox-de Boor functions (eq. 7.17).

How it is computed
------------------
Through homogeneous coordinates: the points (w_i P_i, w_i) in one more dimension form an
ordinary B-spline H(λ) = (A(λ), W(λ)), whose span coefficients come from the same SymPy
derivation of eq. 7.17 as :class:`course.bspline.BSplineCurve` (on a generic span,
lambdified once per order) and whose values come from the same piecewise evaluator. The
curve is the projection A / W. Derivatives of every order follow from the quotient rule
(*The NURBS Book*, eq. 4.8 and algorithm A4.2):

.. math::

    P^{(k)} = \\frac{1}{W}\\Bigl(A^{(k)} - \\sum_{i=1}^{k} \\binom{k}{i} W^{(i)} P^{(k-i)}\\Bigr).

Knot insertion, refinement, Bézier extraction and degree elevation are the B-spline
algorithms of :mod:`course.bspline_algorithms` applied to the homogeneous points.

Conventions: knot spans are half-open, the last non-empty one closed; the domain is
[λ_{d-1}, λ_{n+1}]; d is the order (degree d-1); points are rows.
"""

import math

import numpy as np

from course import bspline_algorithms as algorithms
from course._knots import check_order, domain_of, resolve_knots
from course._nurbs_kernel import projected_points
from course._piecewise import PiecewisePolynomial
from course._validation import as_float_array, as_points, as_positive_number, check_finite
from course.bspline import BSplineCurve, span_basis_evaluator
from course.curve import Curve, read_only


def check_weights(weights, n_points, name="weights"):
    """Return the weights as a float array: one per control point, positive and finite.

    Raises
    ------
    ValueError
        If there is not exactly one weight per control point, or a weight is zero,
        negative, NaN or infinite.
    TypeError
        If the weights are not numeric.
    """
    array = as_float_array(weights, name)
    if array.ndim != 1 or array.size != n_points:
        raise ValueError(f"{name}: a rational curve has one weight per control point, "
                         f"{n_points} here; got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite: found NaN or infinite values")
    if np.any(array <= 0):
        bad = int(np.flatnonzero(array <= 0)[0])
        raise ValueError(f"{name} must be positive (w_i > 0 keeps the denominator Σ w_j B_j "
                         f"positive); got w_{bad} = {array[bad]:g}")
    return array.copy()


def span_power_coefficients(points, order, knots):
    """Power coefficients, span by span, of a spline with points of any dimension.

    The same construction as :class:`course.bspline.BSplineCurve` (the lambdified eq. 7.17
    on a generic span), for homogeneous points.

    Returns
    -------
    breaks : numpy.ndarray, shape (m+1,)
    coefficients : numpy.ndarray, shape (m, d, k)
        ``coefficients[q, p]`` multiplies (λ - breaks[q])**p on the q-th non-empty span.
    """
    points, knots = np.asarray(points, dtype=float), np.asarray(knots, dtype=float)
    n_points = len(points)
    candidates = np.arange(order - 1, n_points)
    spans = candidates[knots[candidates] < knots[candidates + 1]]
    rows = np.array([k for k in range(-(order - 2), order) if k], dtype=np.intp)
    offsets = knots[spans[None, :] + rows[:, None]] - knots[spans][None, :]
    basis = span_basis_evaluator(order)(offsets)
    window = points[(spans - (order - 1))[:, None] + np.arange(order)]
    return np.append(knots[spans], knots[n_points]), np.einsum("qbp,qbk->qpk", basis, window)


class NURBSCurve(Curve):
    """A non-uniform rational B-spline P(λ) = Σ w_i P_i B_{i,d} / Σ w_j B_{j,d}.

    Parameters
    ----------
    control_points : array_like, shape (n+1, dim)
        P_0 ... P_n as rows, dim 2 or 3.
    weights : array_like, shape (n+1,)
        w_0 ... w_n, positive and finite. All equal gives the B-spline of eq. 7.16.
    order : int, default 4
        The order d = degree + 1, 2 <= d <= n+1.
    knots : {"open-uniform", "uniform"} or sequence of float
        As for :class:`course.bspline.BSplineCurve`: n+1+d non-decreasing knots.

    Attributes
    ----------
    weights : numpy.ndarray, shape (n+1,)
    order : int
    knots : numpy.ndarray, shape (n+1+d,)
    homogeneous : numpy.ndarray, shape (n+1, dim+1)
        The rows (w_i P_i, w_i).

    Raises
    ------
    ValueError, TypeError
        For bad points, order or knots (as for a B-spline) and for weights that are not
        one positive finite number per control point.

    Notes
    -----
    Evaluation projects the homogeneous B-spline (see the module docstring); a weight
    pulls the curve towards its point as it grows, and scaling every weight by the same
    factor changes nothing. Like a B-spline, the curve lies in the convex hull of the d
    control points of each span and moving P_i changes at most d spans.

    Examples
    --------
    Equal weights give the B-spline itself:

    >>> import numpy as np
    >>> from course.bspline import BSplineCurve
    >>> P = [[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]]
    >>> lam = np.linspace(0, 2, 5)
    >>> bool(np.allclose(NURBSCurve(P, [2, 2, 2, 2, 2])(lam), BSplineCurve(P)(lam)))
    True
    """

    section = "beyond the chapter: NURBS"
    basis_kind = "rational"
    #: Past the knots, the weight function Σ w_i B_i may reach zero: the curve has a pole.
    extrapolation_refused = ("a rational curve's weight function Σ w_i B_i(λ) may reach 0 "
                             "past its domain (a pole), so it has no continuation to offer")

    def __init__(self, control_points, weights, order=4, knots="open-uniform"):
        points = as_points(control_points, "control_points", min_points=2,
                           rule="a B-spline has 2 <= d <= n+1, so at least 2 control points")
        weights = check_weights(weights, len(points))
        order = check_order(order, len(points))
        self._build(points, weights, order, resolve_knots(knots, len(points), order))

    @classmethod
    def _from_homogeneous(cls, homogeneous, order, knots):
        weights = homogeneous[:, -1]
        curve = NURBSCurve.__new__(NURBSCurve)
        curve._build(homogeneous[:, :-1] / weights[:, None], weights, order, knots)
        return curve

    def _build(self, points, weights, order, knots):
        super().__init__(points.shape[1], domain_of(order, knots), order - 1, points)
        self.order = order
        self.knots = read_only(knots)
        self.weights = read_only(weights)
        self.homogeneous = read_only(np.column_stack([points * weights[:, None], weights]))
        # Equal weights cancel: the curve is then exactly the B-spline of eq. 7.16, and is
        # evaluated as one (no rounding in w P and no division).
        self._rational = bool(np.any(weights != weights[0]))
        source = self.homogeneous if self._rational else points
        breaks, coefficients = span_power_coefficients(source, order, self.knots)
        self._pieces = [PiecewisePolynomial(breaks, coefficients)]

    def _repr_fields(self):
        return [f"{len(self.control_points)} control points", f"order={self.order}"] + \
            Curve._repr_fields(self)

    def _homogeneous_derivatives(self, lam, nu):
        """A^(k) and W^(k) for k = 0 ... nu, each as a (dim+1, m) array (equal weights:
        P^(k) itself, (dim, m))."""
        while len(self._pieces) <= nu:
            self._pieces.append(self._pieces[-1].derivative())
        return [self._pieces[k](lam).T for k in range(nu + 1)]

    def _evaluate(self, lam, nu):
        if not self._rational:
            return self._homogeneous_derivatives(lam, nu)[nu].T
        if nu == 0:  # A / W with the divisions fused in (the tuned kernel)
            return projected_points(self._pieces[0], self.dim, lam)
        dim = self.dim
        values = self._homogeneous_derivatives(lam, nu)
        weight = values[0][dim]
        derivatives = [values[0][:dim] / weight]
        for k in range(1, nu + 1):  # the quotient rule, A4.2
            numerator = values[k][:dim].copy()
            for i in range(1, k + 1):
                numerator -= math.comb(k, i) * values[i][dim] * derivatives[k - i]
            derivatives.append(numerator / weight)
        return derivatives[nu].T

    def basis_labels(self, count):
        """The names R_{i,d} of the rational blending functions of order d."""
        d = self.order
        return f"R_{{i,{d}}}", [f"$R_{{{i},{d}}}$" for i in range(count)]

    def basis(self, lam):
        """The rational blending functions R_{0,d} ... R_{n,d} at ``lam``.

        Returns
        -------
        numpy.ndarray
            Shape ``(m, n+1)`` (``(n+1,)`` for a scalar); rows sum to 1 and
            ``basis(lam) @ control_points`` is the curve.
        """
        plain = BSplineCurve._from_checked(np.asarray(self.control_points), self.order,
                                           np.asarray(self.knots)).basis(lam)
        weighted = plain * self.weights
        return weighted / weighted.sum(axis=-1, keepdims=True)

    def _as_arrays(self):
        return np.asarray(self.homogeneous), self.order, np.asarray(self.knots)

    def insert_knot(self, knot, times=1):
        """Return the same curve with ``knot`` inserted ``times`` times (Boehm, on (wP, w)).

        Raises
        ------
        ValueError
            For a knot outside the domain or a multiplicity above the order d.
        """
        homogeneous, knots = algorithms.insert_knot(*self._as_arrays(), knot, times)
        return NURBSCurve._from_homogeneous(homogeneous, self.order, knots)

    def refine(self, knots):
        """Return the same curve with all of ``knots`` inserted (the Oslo algorithm)."""
        homogeneous, new_knots = algorithms.refine_knots(*self._as_arrays(), knots)
        return NURBSCurve._from_homogeneous(homogeneous, self.order, new_knots)

    def elevate(self):
        """Return the same curve as a NURBS of order d+1 (clamped knots, same domain)."""
        homogeneous, knots = algorithms.elevate_degree(*self._as_arrays())
        return NURBSCurve._from_homogeneous(homogeneous, self.order + 1, knots)

    def to_bezier(self):
        """Bézier extraction: one :class:`RationalBezierCurve` per non-empty span.

        Returns
        -------
        list of RationalBezierCurve
            Piece q draws the curve on [breaks[q], breaks[q+1]], reparametrised to [0, 1].
        """
        _, pieces = algorithms.extract_bezier(*self._as_arrays())
        return [RationalBezierCurve(piece[:, :-1] / piece[:, -1:], piece[:, -1])
                for piece in pieces]

    def bernstein_form(self):
        """Bézier extraction on (w P, w): each span as a rational Bézier piece (eq. 7.11).

        Returns the points P_i (shape (S, d, dim)) and weights w_i (shape (S, d)) of each
        span's piece; see :meth:`course.curve.Curve.bernstein_form`.
        """
        _, pieces = algorithms.extract_bezier(*self._as_arrays())
        weights = pieces[:, :, -1]
        return pieces[:, :, :-1] / weights[:, :, None], weights

    @property
    def breaks(self):
        """The ends of the non-empty knot spans of the domain (read-only): where pieces meet."""
        return read_only(self._pieces[0].breaks)


class RationalBezierCurve(NURBSCurve):
    """A rational Bézier curve of degree n on [0, 1] (eq. 7.11 with weights).

    .. math::

        P(λ) = \\frac{\\sum_i w_i P_i B_{i,n}(λ)}{\\sum_j w_j B_{j,n}(λ)}

    with the Bernstein polynomials B_{i,n} of eq. 7.12. It is the NURBS curve of order
    n+1 on the knots 0 (n+1 times), 1 (n+1 times).

    Parameters
    ----------
    control_points : array_like, shape (n+1, dim)
        At least two points, dim 2 or 3.
    weights : array_like, shape (n+1,)
        Positive and finite.

    Examples
    --------
    A quarter of the unit circle: weights 1, √2/2, 1 on the corner of a square.

    >>> import numpy as np
    >>> quarter = RationalBezierCurve([[1, 0], [1, 1], [0, 1]], [1, np.sqrt(0.5), 1])
    >>> radius = np.linalg.norm(quarter(np.linspace(0, 1, 101)), axis=1)
    >>> bool(np.allclose(radius, 1.0, atol=1e-14, rtol=0))
    True
    """

    section = "beyond the chapter: rational Bézier"

    def __init__(self, control_points, weights):
        points = as_points(control_points, "control_points", min_points=2,
                           rule="a rational Bézier curve of degree n >= 1 has n+1 points")
        n_points = len(points)
        weights = check_weights(weights, n_points)
        knots = np.concatenate([np.zeros(n_points), np.ones(n_points)])
        self._build(points, weights, n_points, knots)


# --------------------------------------------------------------------------- the conics


def _check_center(center):
    center = check_finite(as_float_array(center, "center"), "center")
    if center.shape not in ((2,), (3,)):
        raise ValueError(f"center must be one point with 2 or 3 coordinates; got shape "
                         f"{center.shape}")
    return center


def _in_plane(center, xy):
    """Place 2-D offsets ``xy`` around ``center`` (in the plane z = center z for 3-D)."""
    if center.shape[0] == 3:
        xy = np.column_stack([xy, np.zeros(len(xy))])
    return center + xy


def circle(center, radius):
    """The exact circle as a NURBS of order 3 (quadratic): 9 points, 4 quarter arcs.

    Parameters
    ----------
    center : array_like, shape (2,) or (3,)
        In 3-D the circle lies in the plane z = center[2].
    radius : float
        Positive.

    Returns
    -------
    NURBSCurve
        Domain [0, 1], starting and ending at center + (radius, 0); knots
        0,0,0, ¼,¼, ½,½, ¾,¾, 1,1,1; weights 1 on the circle and √2/2 on the corners of
        the circumscribed square. P(λ) lies at distance exactly ``radius`` (to rounding),
        but it does not run at constant speed: the angle is not proportional to λ.

    Examples
    --------
    >>> import numpy as np
    >>> c = circle([0, 0], 2)
    >>> bool(np.allclose(np.linalg.norm(c(np.linspace(0, 1, 1000)), axis=1), 2))
    True
    """
    center = _check_center(center)
    radius = as_positive_number(radius, "radius", "the radius")
    corners = np.array([[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1],
                        [1, -1], [1, 0]], dtype=np.float64)
    corner_weight = math.sqrt(0.5)
    weights = np.array([1, corner_weight] * 4 + [1])
    knots = np.array([0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1])
    return NURBSCurve(_in_plane(center, radius * corners), weights, order=3, knots=knots)


def arc(center, radius, start, stop):
    """An exact circular arc from angle ``start`` to ``stop`` (radians), as a quadratic NURBS.

    Parameters
    ----------
    center : array_like, shape (2,) or (3,)
    radius : float
        Positive.
    start, stop : float
        Angles in radians, measured from the x axis; ``stop < start`` runs clockwise.
        0 < |stop - start| <= 2π.

    Returns
    -------
    NURBSCurve
        Order 3 on [0, 1], one rational quadratic piece per at most 90°: a piece of
        sweep δ has its middle point at distance r / cos(δ/2) on the bisector, with
        weight cos(δ/2).

    Raises
    ------
    ValueError
        For a radius that is not positive, angles that are not finite, or a sweep that
        is zero or more than a full turn.
    """
    center = _check_center(center)
    radius = as_positive_number(radius, "radius", "the radius")
    start, stop = (float(check_finite(as_float_array(v, name), name))
                   for v, name in ((start, "start"), (stop, "stop")))
    sweep = stop - start
    if sweep == 0 or abs(sweep) > 2 * math.pi * (1 + 1e-12):
        raise ValueError(f"the sweep stop - start must satisfy 0 < |stop - start| <= 2π; got "
                         f"{sweep:g}")
    pieces = max(1, math.ceil(abs(sweep) / (math.pi / 2) - 1e-9))
    delta = sweep / pieces
    ends = start + delta * np.arange(pieces + 1)
    middles = ends[:-1] + delta / 2
    half = math.cos(delta / 2)
    angle = np.empty(2 * pieces + 1)
    angle[0::2], angle[1::2] = ends, middles
    distance = np.full(2 * pieces + 1, radius)
    distance[1::2] = radius / half
    xy = distance[:, None] * np.column_stack([np.cos(angle), np.sin(angle)])
    weights = np.ones(2 * pieces + 1)
    weights[1::2] = half
    inner = np.repeat(np.arange(1, pieces) / pieces, 2)
    knots = np.concatenate([[0, 0, 0], inner, [1, 1, 1]])
    return NURBSCurve(_in_plane(center, xy), weights, order=3, knots=knots)


def ellipse(center, a, b, rotation=0.0):
    """The exact ellipse with semi-axes ``a`` and ``b``, as a quadratic NURBS.

    Parameters
    ----------
    center : array_like, shape (2,) or (3,)
    a, b : float
        The semi-axes, positive: along the x axis and the y axis before the rotation.
    rotation : float, default 0
        The angle (radians) of the a axis from the x axis.

    Returns
    -------
    NURBSCurve
        The unit circle of :func:`circle`, scaled and rotated. Rational curves are
        invariant under affine maps when the map is applied to the control points and the
        weights are kept, so the image is exact.
    """
    center = _check_center(center)
    a, b = as_positive_number(a, "a", "a semi-axis"), as_positive_number(b, "b", "a semi-axis")
    rotation = float(check_finite(as_float_array(rotation, "rotation"), "rotation"))
    unit = circle([0.0, 0.0], 1.0)
    cos, sin = math.cos(rotation), math.sin(rotation)
    matrix = np.array([[cos, -sin], [sin, cos]]) @ np.diag([a, b])
    xy = np.asarray(unit.control_points) @ matrix.T
    return NURBSCurve(_in_plane(center, xy), unit.weights, order=3, knots=unit.knots)


# --------------------------------------------------------------------- SymPy derivations


def rational_basis(i, order, knots, weights):
    """The rational blending function R_{i,d} = w_i B_{i,d} / Σ_j w_j B_{j,d} in SymPy.

    Parameters
    ----------
    i : int
        0 <= i <= n.
    order : int
        d.
    knots : sequence of numbers
        n+1+d knots (exact numbers are kept exact).
    weights : sequence
        n+1 weights: numbers or SymPy symbols.

    Returns
    -------
    sympy.Piecewise
        One rational function of λ per non-empty span of the domain (then 0), from the
        exact Cox-de Boor functions :func:`course.bspline.cox_de_boor` (eq. 7.17).
        :meth:`NURBSCurve.basis` evaluates the same quotient numerically.
    """
    import sympy

    from course._symbols import lam_symbol
    from course.bspline import cox_de_boor

    weights = [sympy.nsimplify(w) if not isinstance(w, sympy.Basic) else w for w in weights]
    n_points = len(weights)
    if len(knots) != n_points + order:
        raise ValueError(f"knots: order d={order} with n+1={n_points} weights needs "
                         f"{n_points + order} knots; got {len(knots)}")
    basis = [cox_de_boor(j, order, knots) for j in range(n_points)]
    lam = lam_symbol()
    exact = [sympy.nsimplify(k) for k in knots]
    pieces = []
    spans = [j for j in range(order - 1, n_points) if exact[j] < exact[j + 1]]
    for j in spans:
        point = (exact[j] + exact[j + 1]) / 2
        local = [_piece_at(b, point) for b in basis]
        expr = sympy.cancel(weights[i] * local[i] / sum(w * b for w, b in zip(weights, local)))
        right = lam <= exact[j + 1] if j == spans[-1] else lam < exact[j + 1]
        pieces.append((expr, sympy.And(lam >= exact[j], right)))
    pieces.append((sympy.Integer(0), True))
    return sympy.Piecewise(*pieces)


def _piece_at(piecewise, point):
    """The expression of a Piecewise in λ on the piece that contains ``point``."""
    from course._symbols import lam_symbol

    lam = lam_symbol()
    for expr, condition in piecewise.args:
        if condition == True or bool(condition.subs(lam, point)):  # noqa: E712 (SymPy true)
            return expr
    raise AssertionError("a Piecewise ending in (0, True) always has a matching piece")


def circular_arc_symbolic():
    """Derive the rational quadratic arc and prove that it lies on the circle, in SymPy.

    The arc of half-angle θ around the x axis has the control points
    P_0 = r(cos θ, -sin θ), P_1 = (r / cos θ, 0), P_2 = r(cos θ, sin θ) and the weights
    1, cos θ, 1.

    Returns
    -------
    dict
        ``"x"``, ``"y"``: the coordinates as rational functions of λ (symbols
        ``lambda``, ``r``, ``theta``); ``"residual"``: x² + y² - r² simplified, which is
        0 for every λ and every θ: the proof.
    """
    import sympy

    from course._symbols import lam_symbol

    lam = lam_symbol()
    r, theta = sympy.symbols("r theta", positive=True)
    points = [(r * sympy.cos(theta), -r * sympy.sin(theta)), (r / sympy.cos(theta), 0),
              (r * sympy.cos(theta), r * sympy.sin(theta))]
    weights = [1, sympy.cos(theta), 1]
    bernstein = [(1 - lam) ** 2, 2 * lam * (1 - lam), lam ** 2]
    denominator = sum(w * b for w, b in zip(weights, bernstein))
    x = sum(w * b * p[0] for w, b, p in zip(weights, bernstein, points)) / denominator
    y = sum(w * b * p[1] for w, b, p in zip(weights, bernstein, points)) / denominator
    x, y = sympy.simplify(x), sympy.simplify(y)
    residual = sympy.simplify(sympy.together(x ** 2 + y ** 2 - r ** 2))
    return {"x": x, "y": y, "residual": residual}
