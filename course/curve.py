"""The one interface every curve of the course stands on.

Every curve kind of the chapter (the natural spline of 7.3.1, the Hermite spline of 7.3.2,
the Bézier curve of 7.4 and the B-spline of 7.5), and every kind added beyond it, is a
:class:`Curve`:

* ``c(lam, nu=0)`` is the nu-th derivative d^nu P / dλ^nu at the parameters ``lam``
  (nu = 0 is the point itself). A scalar gives shape ``(dim,)``; an array of shape ``s``
  gives ``s + (dim,)``;
* ``c.derivative(nu=1)`` is that derivative as a curve of its own;
* ``c.domain`` is the closed parameter interval ``(lam_min, lam_max)``; parameters outside
  it are refused with a clear error (round-off at the ends is clipped), unless the caller
  opts in with ``c(lam, nu, extrapolate=True)`` (SciPy's option): then a kind made of
  polynomial pieces continues its first and last piece, a closed (periodic) B-spline goes
  round again, and a kind that cannot say how it continues (a rational curve, whose
  weights may vanish past the domain) refuses, naming why
  (:attr:`Curve.extrapolation_refused`);
* ``c.breaks`` are the parameters where the curve's pieces meet, the domain's ends
  included: ``(lam_min, lam_max)`` for a curve of one piece (a Bézier curve), the span
  ends for a spline or a NURBS curve. Sampling span by span means sampling between them;
* ``c.evaluate_checked(lam, nu)`` evaluates a 1-D float array that is already known to lie
  in the domain, without checking or reshaping it again (for library code that checked
  its parameters once and evaluates them many times);
* ``c.dim`` is 2 or 3, ``c.degree`` the polynomial degree, and ``c.control_points`` the
  points that define it (a read-only array of rows), where the curve has them.

Parameter checking and result shaping are written once, here; a subclass only says how to
evaluate checked, flat parameters (:meth:`Curve._evaluate`, reached from outside the class
only through :meth:`Curve.evaluate_checked`). Calls on few parameters are kept cheap
apart from this lesson: :mod:`course._curve_kernel` lets a float or a 1-D float64 array
that two comparisons show to be inside the domain skip the checks, and the evaluators'
kernels switch to a few-NumPy-calls path for few parameters.

:class:`PiecewiseCurve` is a curve given span by span by power coefficients in the local
variable ``s = λ - λ_j``; the natural, Hermite and B-spline curves are piecewise curves.

Conventions: spans are half-open ``[λ_j, λ_{j+1})`` and the last one is closed, so that
the end of the domain belongs to the last span.
"""

import numpy as np

from course._bernstein import bernstein_matrix, power_to_bernstein
from course._curve_kernel import shortcut
from course._piecewise import PiecewisePolynomial
from course._validation import as_float_array, as_int, as_parameters, check_finite, shape_result


def read_only(array):
    """Return ``array`` as a float64 array that cannot be written to."""
    array = np.array(array, dtype=np.float64)
    array.setflags(write=False)
    return array


class Curve:
    """The base of every curve: evaluation, derivatives, domain and dimension.

    Parameters
    ----------
    dim : int
        2 or 3, the number of coordinates of a point.
    domain : tuple of float
        The closed parameter interval ``(lam_min, lam_max)``.
    degree : int
        The polynomial degree of the curve (on every span, for a piecewise curve).
    control_points : array_like, shape (n+1, dim), optional
        The points that define the curve, where it has them.

    Notes
    -----
    A subclass sets :attr:`section` (the chapter section it teaches, for ``repr``) and
    implements :meth:`_evaluate`; it may override :meth:`derivative` to return a curve of
    a more telling kind (the derivative of a Bézier curve is a Bézier curve, eq. 7.11).
    """

    #: The chapter section the curve kind comes from, named in ``repr``.
    section = "beyond the chapter"

    #: The family of a kind's blending functions, for figures (a kind with a ``basis(lam)``
    #: method, one column per control point, names it: "bernstein", "bspline", ...).
    basis_kind = "basis"

    #: Whether the blending functions sum to 1 at every λ (the partition of unity behind
    #: the convex-hull property, 7.4.2 d).
    basis_sums_to_one = True

    #: Why ``curve(lam, extrapolate=True)`` is refused for this kind; None for a kind that
    #: continues itself past its domain (a polynomial's first and last pieces).
    extrapolation_refused = "its kind does not say how it continues past its domain"

    def __init__(self, dim, domain, degree, control_points=None):
        self._dim = as_int(dim, "dim", minimum=2, maximum=3, rule="points have 2 or 3 coordinates")
        lo, hi = (float(v) for v in domain)
        if not lo < hi:
            raise ValueError(f"domain must be an interval (lam_min, lam_max) with lam_min < "
                             f"lam_max; got ({lo:g}, {hi:g})")
        self._domain = (lo, hi)
        self._degree = as_int(degree, "degree", minimum=0)
        self._control_points = None if control_points is None else read_only(control_points)

    @property
    def dim(self):
        """The number of coordinates of a point, 2 or 3."""
        return self._dim

    @property
    def domain(self):
        """The closed parameter interval ``(lam_min, lam_max)``."""
        return self._domain

    @property
    def breaks(self):
        """The parameters where pieces meet, the domain's ends included (read-only, increasing).

        A curve of one piece has the two ends of its domain; a piecewise curve overrides
        this with its span ends.
        """
        return read_only(self._domain)

    @property
    def basis_domain(self):
        """The interval on which ``basis(lam)`` is drawn: the domain, unless a kind says."""
        return self._domain

    def basis_labels(self, count):
        """The symbol and the LaTeX names of ``count`` blending functions (b_0, b_1, ...).

        Returns
        -------
        symbol : str
            The generic name, ``"b_i"``.
        labels : list of str
        """
        return "b_i", [f"$b_{{{i}}}$" for i in range(count)]

    @property
    def degree(self):
        """The polynomial degree (per span for a piecewise curve)."""
        return self._degree

    @property
    def control_points(self):
        """The defining points as read-only rows, shape ``(n+1, dim)``; None if there are none."""
        return self._control_points

    @shortcut
    def __call__(self, lam, nu=0, extrapolate=False):
        """Evaluate the nu-th derivative d^nu P / dλ^nu at ``lam``.

        Parameters
        ----------
        lam : float or array_like
            Parameters in :attr:`domain`.
        nu : int, optional
            The order of the derivative, ``nu >= 0``; 0 (the default) gives the point.
        extrapolate : bool, optional
            False (the default) refuses parameters outside the domain. True accepts any
            finite parameter: a curve of polynomial pieces continues its first piece
            before the domain and its last piece after it (SciPy's ``extrapolate=True``;
            what the ``bezier`` package gives outside [0, 1]), and a closed B-spline
            wraps the parameter round its period. Kinds whose
            :attr:`extrapolation_refused` gives a reason refuse.

        Returns
        -------
        numpy.ndarray
            Shape ``(dim,)`` for a scalar ``lam``, ``lam.shape + (dim,)`` otherwise.

        Raises
        ------
        ValueError
            If a parameter lies outside the domain by more than round-off, is NaN or
            infinite, or if ``nu`` is negative.
            With ``extrapolate=True``, if the kind cannot extrapolate.
        TypeError
            If ``lam`` is not numeric, ``nu`` is not an integer or ``extrapolate`` is not
            True or False.
        """
        nu = self._check_nu(nu)
        if extrapolate is not False:
            return self._call_extrapolated(lam, nu, extrapolate)
        flat, shape = as_parameters(lam, self._domain, "lam")
        return shape_result(self._evaluate(flat, nu), shape)

    def _call_extrapolated(self, lam, nu, extrapolate):
        """``self(lam, nu, extrapolate=...)`` with the opt-in checked: any finite ``lam``."""
        if not isinstance(extrapolate, (bool, np.bool_)):
            raise TypeError(f"extrapolate must be True or False; got {extrapolate!r}")
        if not extrapolate:
            return self(lam, nu)
        if self.extrapolation_refused is not None:
            raise ValueError(f"extrapolate=True: a {type(self).__name__} cannot be evaluated "
                             f"outside its domain, because {self.extrapolation_refused}")
        array = check_finite(as_float_array(lam, "lam"), "lam")
        flat = np.ascontiguousarray(array.reshape(-1), dtype=np.float64)
        if not flat.size:
            return shape_result(np.empty((0, self._dim)), array.shape)
        return shape_result(self._extrapolate(flat, nu), array.shape)

    def _extrapolate(self, lam, nu):
        """The nu-th derivative at any finite parameters, shape ``(m, dim)``.

        By default the kind's own evaluation, which for polynomial pieces continues the
        first and last piece; a kind whose continuation is something else overrides this.
        """
        return self._evaluate(lam, nu)

    def evaluate_checked(self, lam, nu=0):
        """Return the nu-th derivative at parameters that are already checked, shape ``(m, dim)``.

        Parameters
        ----------
        lam : numpy.ndarray, shape (m,)
            A 1-D float64 array whose values lie in :attr:`domain` (for instance the output
            of :func:`course._validation.as_parameters`). Nothing is checked: a parameter
            outside the domain gives an extrapolated value, not an error.
        nu : int, optional
            ``nu >= 0``, an int.

        Returns
        -------
        numpy.ndarray, shape (m, dim)
        """
        return self._evaluate(lam, nu)

    def _evaluate(self, lam, nu):
        """Return the nu-th derivative at the checked 1-D array ``lam``, shape ``(m, dim)``.

        ``lam`` may be the caller's own array: read it, never write to it.
        """
        raise NotImplementedError(f"{type(self).__name__} must implement _evaluate(lam, nu)")

    def _evaluate_one(self, lam, nu):
        """Return the nu-th derivative at the checked float ``lam``, shape ``(dim,)``.

        A subclass may do this without arrays, for point-by-point loops.
        """
        return self._evaluate(np.array([lam]), nu)[0]

    @staticmethod
    def _check_nu(nu):
        return as_int(nu, "nu", minimum=0, rule="nu is the order of the derivative, nu >= 0")

    def derivative(self, nu=1):
        """Return the nu-th derivative d^nu P / dλ^nu as a :class:`Curve`.

        Parameters
        ----------
        nu : int, optional
            ``nu >= 0``; 0 returns the curve itself.
        """
        nu = self._check_nu(nu)
        if nu == 0:
            return self
        return DerivativeCurve(self, nu)

    def bernstein_form(self):
        """The curve on each span between :attr:`breaks` as Bézier control points (eq. 7.11).

        Returns
        -------
        control : numpy.ndarray, shape (S, n + 1, dim)
            The Bézier points of each of the S spans, in the local parameter
            u = (λ - λ_j) / (λ_{j+1} - λ_j), n = :attr:`degree`.
        weights : numpy.ndarray, shape (S, n + 1), or None
            The weights of a rational curve's pieces (each span the projection of a
            polynomial one in homogeneous coordinates); None for a polynomial curve.

        Raises
        ------
        TypeError
            If the curve is not a polynomial of its degree on each span.

        Notes
        -----
        This generic version interpolates n + 1 points per span (at Chebyshev-Lobatto
        parameters, where the Bernstein system is well conditioned) and checks three
        more; the curve kinds that know their pieces override it.
        """
        breaks = np.asarray(self.breaks)
        n = self.degree
        u = 0.5 - 0.5 * np.cos(np.pi * np.arange(n + 1) / max(n, 1)) if n else np.array([0.5])
        widths = np.diff(breaks)[:, None]
        values = self(breaks[:-1, None] + widths * u).reshape(len(breaks) - 1, n + 1, self.dim)
        control = np.linalg.solve(bernstein_matrix(n, u), values)
        check_u = np.array([0.13, 0.61, 0.97])
        expected = self(breaks[:-1, None] + widths * check_u)
        got = np.einsum("ki,sid->skd", bernstein_matrix(n, check_u), control)
        size = max(float(np.ptp(values.reshape(-1, self.dim), axis=0).max()), 1e-300)
        # The interpolation amplifies rounding by the Lebesgue constant of the nodes, small
        # for the degrees of the course; 1e-9 of the size is far above it.
        if np.abs(got - expected).max() > 1e-9 * size:
            raise TypeError(f"curve: a {type(self).__name__} is not a polynomial of degree "
                            f"{n} on each span, so it has no Bézier pieces")
        return control, None

    def _repr_fields(self):
        """The ``name=value`` parts of ``repr``; a subclass may put its own first."""
        lo, hi = self._domain
        return [f"dim={self._dim}", f"degree={self._degree}", f"domain=[{lo:g}, {hi:g}]"]

    def __repr__(self):
        return (f"{type(self).__name__}({', '.join(self._repr_fields())})"
                f"  # section {self.section}")


class DerivativeCurve(Curve):
    """The nu-th derivative of a curve, evaluated through the curve itself.

    Returned by :meth:`Curve.derivative` for curve kinds whose derivative is not a curve of
    their own kind; not usually built directly.
    """

    def __init__(self, curve, nu):
        super().__init__(curve.dim, curve.domain, max(curve.degree - nu, 0))
        self.curve = curve
        self.nu = nu
        self.section = curve.section

    @property
    def breaks(self):
        """The breaks of the curve differentiated: its derivative jumps only there."""
        return self.curve.breaks

    @property
    def extrapolation_refused(self):
        """The differentiated curve's answer: a derivative continues as its curve does."""
        return self.curve.extrapolation_refused

    def _evaluate(self, lam, nu):
        return self.curve.evaluate_checked(lam, self.nu + nu)

    def _extrapolate(self, lam, nu):
        return self.curve(lam, self.nu + nu, extrapolate=True)

    def __repr__(self):
        return f"DerivativeCurve(nu={self.nu}, of {self.curve!r})"


class PiecewiseCurve(Curve):
    """A curve given span by span by power coefficients in the local variable.

    .. math::

        P(λ) = \\sum_{p=0}^{k} c_{j,p} (λ - λ_j)^p, \\qquad λ_j \\le λ < λ_{j+1},

    with the last span closed, so that the end of the domain belongs to it.

    Parameters
    ----------
    breaks : array_like, shape (n_spans + 1,)
        Strictly increasing span ends λ_0 < λ_1 < ... ; the domain is
        ``(breaks[0], breaks[-1])``.
    coefficients : array_like, shape (n_spans, k + 1, dim)
        ``coefficients[j, p]`` multiplies ``(λ - breaks[j])**p`` on span j.
    control_points : array_like, optional
        The points the coefficients were made from, if any.

    Examples
    --------
    A parabola P(λ) = (λ, λ²) on [0, 2], as two spans:

    >>> c = PiecewiseCurve([0, 1, 2], [[[0, 0], [1, 0], [0, 1]], [[1, 1], [1, 2], [0, 1]]])
    >>> bool(np.allclose(c(1.5), [1.5, 2.25])), bool(np.allclose(c(1.5, nu=1), [1, 3]))
    (True, True)
    """

    #: The first and last pieces are polynomials: they continue past the domain.
    extrapolation_refused = None

    def __init__(self, breaks, coefficients, control_points=None):
        breaks = check_finite(as_float_array(breaks, "breaks"), "breaks")
        coefficients = check_finite(as_float_array(coefficients, "coefficients"),
                                    "coefficients")
        if breaks.ndim != 1 or breaks.shape[0] < 2 or np.any(np.diff(breaks) <= 0):
            raise ValueError("breaks must be a strictly increasing 1-D array of at least 2 "
                             "span ends")
        if coefficients.ndim != 3 or coefficients.shape[0] != breaks.shape[0] - 1:
            raise ValueError(
                "coefficients must have shape (n_spans, k + 1, dim) with one row of powers "
                f"per span; got {coefficients.shape} for {breaks.shape[0] - 1} spans")
        self._setup(breaks, coefficients,
                    None if control_points is None else read_only(control_points))

    def _setup(self, breaks, coefficients, control_points):
        """Initialise from checked breaks and coefficients and a private array of points.

        For subclasses that have checked their own input: nothing is checked or copied
        again (a natural spline through 1e5 points would pay for it in build time).
        """
        Curve.__init__(self, coefficients.shape[2], (breaks[0], breaks[-1]),
                       coefficients.shape[1] - 1)
        if control_points is not None:
            control_points.setflags(write=False)
            self._control_points = control_points
        self._set_pieces(PiecewisePolynomial(breaks, coefficients))

    def _set_pieces(self, pieces):
        self._pieces = [pieces]  # _pieces[nu] is the nu-th derivative, filled on demand

    @classmethod
    def _from_pieces(cls, pieces, control_points=None):
        curve = cls.__new__(cls)
        Curve.__init__(curve, pieces.dim, (pieces.breaks[0], pieces.breaks[-1]),
                       pieces.n_coef - 1, control_points)
        curve._set_pieces(pieces)
        return curve

    @property
    def breaks(self):
        """The span ends λ_0 < λ_1 < ... (read-only)."""
        return _read_only_view(self._pieces[0].breaks)

    @property
    def coefficients(self):
        """``coefficients[j, p]`` multiplies ``(λ - breaks[j])**p`` on span j (read-only)."""
        return _read_only_view(self._pieces[0].coefficients)

    def _derivative_pieces(self, nu):
        while len(self._pieces) <= nu:
            self._pieces.append(self._pieces[-1].derivative())
        return self._pieces[nu]

    def _evaluate(self, lam, nu):
        return self._derivative_pieces(nu).evaluate(lam)

    def _evaluate_one(self, lam, nu):
        return self._derivative_pieces(nu).at(lam)

    def bernstein_form(self):
        """The Bézier points of each span (see :meth:`Curve.bernstein_form`); weights None.

        On span j the curve is Σ_p c_p s^p with s = λ - λ_j = h u, so its power
        coefficients in u are a_p = c_p h^p, and :func:`course._bernstein.power_to_bernstein`
        turns them into Bézier points.
        """
        breaks, coefficients = self._pieces[0].breaks, self._pieces[0].coefficients
        n = coefficients.shape[1] - 1
        h = np.diff(breaks)[:, None] ** np.arange(n + 1)  # (S, n+1)
        return power_to_bernstein(n) @ (coefficients * h[:, :, None]), None

    def derivative(self, nu=1):
        """Return the nu-th derivative as a :class:`PiecewiseCurve` (degree lowered by nu).

        Its coefficients are those of this curve differentiated term by term, on the same
        breaks; beyond the degree it is the zero curve. Its ``section`` is this curve's.
        """
        nu = self._check_nu(nu)
        if nu == 0:
            return self
        curve = PiecewiseCurve._from_pieces(self._derivative_pieces(nu))
        curve.section = self.section
        return curve

    def _repr_fields(self):
        return [f"{self._pieces[0].n_spans} spans"] + super()._repr_fields()


def _read_only_view(array):
    view = array.view()
    view.setflags(write=False)
    return view
