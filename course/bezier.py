"""Bézier curves (section 7.4, eq. 7.11-7.14).

A Bézier curve of degree n blends its n+1 control points P_0 ... P_n with the Bernstein
polynomials (eq. 7.11-7.13)::

    P(λ) = Σ_{i=0}^{n} P_i B_{i,n}(λ),   B_{i,n}(λ) = nCi λ^i (1-λ)^(n-i),   0 <= λ <= 1

and a Bézier surface blends an (m+1) x (n+1) grid of control points with products of two
such families (eq. 7.15).

The module holds both halves of each idea, so that a reader sees the formula become code:

* SymPy derivations, cached: :func:`bernstein` (eq. 7.12 with the binomial of eq. 7.13),
  :func:`bernstein_recursive` (eq. 7.14) and :func:`bezier_matrix` (the power-basis matrix,
  in the row-vector convention ``[λ^3 λ^2 λ 1]`` of the Hermite form, eq. 7.5). They live
  in :mod:`course._bernstein`, which the surface shares, and are re-exported here; the
  nested form the curve is evaluated with is derived here.
* :class:`BezierCurve`, a :class:`course.curve.Curve`: evaluation of the curve and its
  derivatives (``curve(lam, nu)``), Bernstein basis, de Casteljau construction,
  hodograph (``curve.derivative(nu)``, again a Bézier curve), splitting, degree
  elevation.
* :class:`BezierSurface` (section 7.4.3) lives in :mod:`course.bezier_surface`.

How the curve is evaluated
--------------------------
This module is the lesson: the Bernstein form and de Casteljau's construction
(:meth:`BezierCurve.de_casteljau`, eq. 7.14). Evaluating a million parameters quickly
takes a tuned form of the same polynomial, kept apart in :mod:`course._bezier_kernel`
and tested against de Casteljau's construction.

Conventions
-----------
* Control points are rows, shape ``(n+1, dim)`` with ``dim`` 2 or 3; the degree is n.
  Evaluating at ``m`` parameters gives ``(m, dim)``; at a scalar, ``(dim,)``.
* The parameter is ``lam`` (the chapter's λ) on the closed interval [0, 1]; a surface's
  second parameter is ``gam`` (γ). Values outside [0, 1] by more than round-off are refused.
* A single control point (degree 0) is accepted and gives a constant curve, so that the
  hodograph of a line segment is again a curve; the properties of section 7.4.2 need n >= 1.
"""


import numpy as np

from course import _bernstein, _bezier_kernel
from course._bernstein import (
    MAX_DEGREE,
    bernstein,
    bernstein_matrix,
    bernstein_recursive,
    bezier_matrix,
)
from course._validation import as_parameters, as_points, as_single_parameter, shape_result
from course.curve import Curve

__all__ = [
    "MAX_DEGREE",
    "BezierCurve",
    "bernstein",
    "bernstein_recursive",
    "bezier_matrix",
]

_UNIT_INTERVAL = (0.0, 1.0)


def clear_caches():
    """Forget every cached derivation (for the first-build benchmark and its test)."""
    _bernstein.clear_caches()
    _bezier_kernel.clear_caches()


# ---------------------------------------------------------------------------------------
# Curves
# ---------------------------------------------------------------------------------------


class BezierCurve(Curve):
    r"""A Bézier curve of degree n through its first and last control points (eq. 7.11).

    A :class:`course.curve.Curve` on the domain [0, 1]: ``curve(lam, nu=0)`` gives P(λ)
    or its nu-th derivative, ``curve.derivative(nu)`` the hodograph as a Bézier curve.

    .. math::

        P(\lambda) = \sum_{i=0}^{n} P_i\, B_{i,n}(\lambda), \qquad
        B_{i,n}(\lambda) = {}^nC_i\, \lambda^i (1-\lambda)^{n-i}, \qquad
        0 \le \lambda \le 1

    Parameters
    ----------
    control_points : array_like, shape (n+1, dim)
        P_0 ... P_n as rows, dim 2 or 3. One point (degree 0, a constant curve) is
        accepted; the properties of section 7.4.2 need at least two. At most
        ``MAX_DEGREE + 1`` points.

    Attributes
    ----------
    control_points : numpy.ndarray, shape (n+1, dim)
        A private, read-only copy of the control points.
    domain : tuple of float
        (0.0, 1.0), the parameter interval of eq. 7.11.
    degree : int
        n, one less than the number of control points (property a of 7.4.2).
    dim : int
        2 or 3.

    Raises
    ------
    TypeError
        If the points are not numeric.
    ValueError
        If the shape is not ``(n+1, dim)``, there is no point or more than
        ``MAX_DEGREE + 1``, or a coordinate is NaN or infinite.

    Notes
    -----
    Conventions: λ (``lam``) runs over the closed interval [0, 1]; points are rows;
    ``m`` parameters give ``(m, dim)`` and a scalar gives ``(dim,)``.

    Evaluation uses the nested form derived by SymPy from :func:`bernstein` (see the
    module docstring): with μ = 1 - λ and t = λ/μ,

    .. math::

        P(\lambda) = \mu^n \bigl(c_0 P_0 + t\,(c_1 P_1 + t\,(\dots + t\, c_n P_n))\bigr),
        \qquad c_i = {}^nC_i,

    for λ <= 1/2, and the mirror image for λ > 1/2. The tests compare it with eq. 7.11
    summed in SymPy, with de Casteljau's construction and with SciPy's ``BPoly``.

    Examples
    --------
    >>> from math import comb
    >>> import numpy as np
    >>> points = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    >>> curve = BezierCurve(points)
    >>> naive = sum(comb(3, i) * 0.3**i * 0.7**(3 - i) * points[i] for i in range(4))
    >>> bool(np.allclose(curve(0.3), naive))
    True
    >>> curve(0.0).tolist(), curve(1.0).tolist()
    ([0.0, 0.0], [4.0, 0.0])
    """

    section = "7.4"
    basis_kind = "bernstein"
    #: One polynomial (eq. 7.11): it continues past [0, 1], as the ``bezier`` package's does.
    extrapolation_refused = None

    def __init__(self, control_points):
        points = as_points(
            control_points,
            "control_points",
            min_points=1,
            rule="a Bézier curve of degree n has n+1 control points, n >= 0",
        )
        if points.shape[0] > MAX_DEGREE + 1:
            raise ValueError(
                f"control_points: at most {MAX_DEGREE + 1} points (degree {MAX_DEGREE}) are "
                f"supported; got {points.shape[0]}. The degree of a Bézier curve is the "
                "number of points less one, so join several curves instead (or use a "
                "B-spline, section 7.5)"
            )
        super().__init__(points.shape[1], _UNIT_INTERVAL, points.shape[0] - 1, points)
        # _hodographs[nu]: the control points of the nu-th derivative (eq. 7.11 differenced).
        self._hodographs = [self.control_points]
        self._kernels = {}  # the tuned evaluator of each hodograph, made on first use

    def _hodograph_points(self, nu):
        while len(self._hodographs) <= nu:
            previous = self._hodographs[-1]
            if previous.shape[0] == 1:  # degree 0: the derivative is the zero curve
                self._hodographs.append(np.zeros_like(previous))
            else:
                self._hodographs.append((previous.shape[0] - 1) * np.diff(previous, axis=0))
        return self._hodographs[nu]

    def _evaluate(self, lam, nu):
        return self._kernel(nu)(lam)

    def _evaluate_one(self, lam, nu):
        return self._kernel(nu).one(lam)

    def _kernel(self, nu):
        """The tuned evaluator of the nu-th hodograph (:mod:`course._bezier_kernel`)."""
        kernel = self._kernels.get(nu)
        if kernel is None:
            kernel = self._kernels[nu] = _bezier_kernel.Evaluator(self._hodograph_points(nu))
        return kernel

    def basis_labels(self, count):
        """The Bernstein polynomials' names BZ_{i,n} (eq. 7.12), n = count - 1."""
        n = count - 1
        return f"BZ_{{i,{n}}}", [f"$BZ_{{{i},{n}}}$" for i in range(count)]

    def basis(self, lam):
        """The Bernstein blending functions B_{0,n} ... B_{n,n} (eq. 7.12) at ``lam``.

        Parameters
        ----------
        lam : float or array_like
            Parameters in [0, 1].

        Returns
        -------
        numpy.ndarray
            Shape ``lam.shape + (n+1,)``: ``(m, n+1)`` for m parameters, ``(n+1,)`` for
            a scalar. Each row is non-negative and sums to 1 (properties d and e of 7.4.2),
            and ``basis(lam) @ control_points`` is the curve.

        Raises
        ------
        TypeError
            If ``lam`` is not numeric.
        ValueError
            If ``lam`` is NaN, infinite or outside [0, 1] by more than round-off.
        """
        flat, shape = as_parameters(lam, _UNIT_INTERVAL, "lam")
        return shape_result(bernstein_matrix(self.degree, flat), shape)

    def de_casteljau(self, lam):
        r"""De Casteljau's construction at one parameter: the point and every level.

        Parameters
        ----------
        lam : float
            A single parameter in [0, 1] (one construction, for drawing it).

        Returns
        -------
        point : numpy.ndarray, shape (dim,)
            P(λ).
        levels : list of numpy.ndarray
            ``levels[0]`` is the control polygon ``(n+1, dim)``; ``levels[r]`` has n+1-r
            points, each dividing a segment of level r-1 in the ratio λ : (1-λ); the last
            level is ``(1, dim)``, the point itself.

        Raises
        ------
        TypeError
            If ``lam`` is not numeric.
        ValueError
            If ``lam`` is an array, NaN, infinite or outside [0, 1].

        Notes
        -----
        .. math::

            P_i^{(r)} = (1-\lambda) P_i^{(r-1)} + \lambda P_{i+1}^{(r-1)},
            \qquad P_i^{(0)} = P_i, \qquad P(\lambda) = P_0^{(n)}

        Unrolled, the weights are the recursion of eq. 7.14 (:func:`bernstein_recursive`).
        """
        lam = as_single_parameter(lam, _UNIT_INTERVAL, "lam",
                                  "one de Casteljau construction at a time")
        levels = [self.control_points.copy()]
        while levels[-1].shape[0] > 1:
            previous = levels[-1]
            levels.append((1.0 - lam) * previous[:-1] + lam * previous[1:])
        return levels[-1][0].copy(), levels

    def bernstein_form(self):
        """One span, whose Bézier points are the curve's own (weights None)."""
        return np.asarray(self.control_points)[None], None

    def derivative(self, nu=1):
        r"""The hodograph: the nu-th derivative d^nu P / dλ^nu, a Bézier curve of degree n-nu.

        Parameters
        ----------
        nu : int, optional
            ``nu >= 0``; 0 returns the curve itself.

        Returns
        -------
        BezierCurve
            For nu = 1 the control points n (P_{i+1} - P_i), i = 0 ... n-1; each further
            derivative differences those again. Beyond the degree the derivative is the
            constant zero: a degree-0 curve at the origin.

        Notes
        -----
        Differentiating eq. 7.12 gives
        :math:`B'_{i,n} = n\,(B_{i-1,n-1} - B_{i,n-1})`, hence

        .. math::

            P'(\lambda) = \sum_{i=0}^{n-1} n\,(P_{i+1} - P_i)\, B_{i,n-1}(\lambda),

        and in particular P'(0) = n (P_1 - P_0) and P'(1) = n (P_n - P_{n-1}): the end
        tangents lie along the first and last legs of the polygon (property c of 7.4.2).
        """
        nu = self._check_nu(nu)
        if nu == 0:
            return self
        return BezierCurve(self._hodograph_points(nu))

    def split(self, lam):
        """Cut the curve at ``lam`` into two Bézier curves of the same degree.

        Parameters
        ----------
        lam : float
            A single parameter in [0, 1]. At 0 or 1 one piece shrinks to a point.

        Returns
        -------
        left, right : BezierCurve
            ``left(s) = self(lam * s)`` and ``right(s) = self(lam + (1 - lam) * s)`` for
            s in [0, 1].

        Raises
        ------
        TypeError
            If ``lam`` is not numeric.
        ValueError
            If ``lam`` is an array, NaN, infinite or outside [0, 1].

        Notes
        -----
        The control points of the left piece are the first points of the de Casteljau
        levels, those of the right piece the last points, read from the bottom up.
        """
        _, levels = self.de_casteljau(lam)
        left = np.array([level[0] for level in levels])
        right = np.array([level[-1] for level in reversed(levels)])
        return BezierCurve(left), BezierCurve(right)

    def elevate(self):
        r"""The same curve written with one more control point (degree n+1).

        Returns
        -------
        BezierCurve
            Control points Q_0 ... Q_{n+1}.

        Raises
        ------
        ValueError
            If the degree would exceed ``MAX_DEGREE``.

        Notes
        -----
        Multiplying eq. 7.11 by λ + (1-λ) = 1 and collecting terms gives

        .. math::

            Q_i = \frac{i}{n+1} P_{i-1} + \Bigl(1 - \frac{i}{n+1}\Bigr) P_i,
            \qquad i = 0 \dots n+1,

        with P_{-1} and P_{n+1} taken as zero (their weights vanish). The new polygon
        cuts the corners of the old one and keeps its end points.
        """
        n = self.degree
        weights = (np.arange(1, n + 1) / (n + 1))[:, None]
        points = self.control_points
        interior = weights * points[:-1] + (1.0 - weights) * points[1:]
        return BezierCurve(np.vstack([points[:1], interior, points[-1:]]))

    def reduce(self):
        r"""The nearest curve of one degree less, in the least squares (undoes :meth:`elevate`).

        Returns
        -------
        BezierCurve
            Control points R_0 ... R_{n-1}: those whose elevation E R (the formula of
            :meth:`elevate`, a linear map) is nearest to P_0 ... P_n in the sum of squared
            distances. If the curve was itself elevated, that is the original curve.

        Raises
        ------
        ValueError
            If the degree is 0 (one point has no lower degree).

        Notes
        -----
        E is the (n+1) x n matrix with E_{i,i-1} = i/n and E_{i,i} = 1 - i/n; R solves the
        least-squares problem E R ≈ P (``numpy.linalg.lstsq``). It is the reduction of the
        ``bezier`` package's ``Curve.reduce_``. The end points move unless the curve truly
        is of lower degree.

        Examples
        --------
        >>> quadratic = BezierCurve(np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]))
        >>> bool(np.allclose(quadratic.elevate().reduce().control_points, [[0, 0], [1, 2], [2, 0]]))
        True
        """
        n = self.degree
        if n == 0:
            raise ValueError("reduce needs degree n >= 1: a degree-0 curve is one point and "
                             "has no lower degree")
        i = np.arange(n + 1)
        elevation = np.zeros((n + 1, n))
        elevation[i[1:], i[1:] - 1] = i[1:] / n
        elevation[i[:-1], i[:-1]] = 1.0 - i[:-1] / n
        reduced, *_ = np.linalg.lstsq(elevation, self.control_points, rcond=None)
        return BezierCurve(reduced)
