"""The one interface every surface of the course stands on.

A surface maps two parameters to a point, P(u, v). The chapter's Bézier patch (7.4.3,
eq. 7.15) calls them λ and γ; the B-spline and NURBS surfaces beyond the chapter call them
u and v. Every surface kind is a :class:`Surface`, shaped like :class:`course.curve.Curve`:

* ``s(u, v, nu=(0, 0))`` is the partial derivative ∂^(a+b) P / ∂u^a ∂v^b with
  ``nu = (a, b)`` (``(0, 0)`` is the point itself). ``u`` and ``v`` broadcast together
  like NumPy arrays (pairs of parameters, or ``u[:, None]`` against ``v[None, :]``);
  with ``grid=True`` every ``u`` is paired with every ``v``;
* ``s.derivative(nu)`` is that partial derivative as a surface of its own;
* ``s.normal(u, v)`` is the unit normal (∂P/∂u × ∂P/∂v) / |∂P/∂u × ∂P/∂v| (3-D only);
* ``s.domain`` is a pair of closed intervals ``((u_min, u_max), (v_min, v_max))``;
  parameters outside are refused with a clear error (round-off at the ends is clipped);
* ``s.dim`` is 2 or 3, ``s.degree`` the pair of polynomial degrees, ``s.control_points``
  the ``(m+1, n+1, dim)`` grid of points and ``s.breaks`` the pair of arrays of parameter
  values where the pieces of the surface join.

Parameter checking and result shaping are written once, here; a subclass only says how to
evaluate checked, flat parameters (:meth:`Surface._evaluate` for pairs and
:meth:`Surface._evaluate_grid` for a grid).

Conventions: ``control_points[i, j]`` is P_{i,j}, the first index going with u (λ);
knot spans are half-open with the last one closed, as for curves.
"""

import numpy as np

from course._validation import DOMAIN_SLACK, as_float_array, as_int, check_finite
from course.curve import read_only

#: The rule quoted when ``nu`` is not a pair of derivative orders.
_NU_RULE = "nu = (a, b) gives ∂^(a+b) P / ∂u^a ∂v^b, with whole numbers a, b >= 0"


def check_nu(nu):
    """Return ``nu`` as a pair of ints ``(a, b)`` with a, b >= 0, or raise.

    Parameters
    ----------
    nu : pair of int
        The orders of the partial derivative in u and in v.

    Raises
    ------
    TypeError
        If ``nu`` is not a pair, or an order is not a whole number.
    ValueError
        If an order is negative.
    """
    if isinstance(nu, (str, bytes)) or not hasattr(nu, "__len__") or len(nu) != 2:
        raise TypeError(f"nu must be a pair (a, b) of derivative orders ({_NU_RULE}); "
                        f"got {nu!r}")
    return (as_int(nu[0], "nu[0]", minimum=0, rule=_NU_RULE),
            as_int(nu[1], "nu[1]", minimum=0, rule=_NU_RULE))


def surface_parameters(values, interval, name):
    """Check parameters of one direction against a closed interval ``[lo, hi]``.

    Values beyond an end by no more than round-off (``DOMAIN_SLACK`` of the width) are
    clipped onto it; anything further out is refused.

    Returns
    -------
    flat : numpy.ndarray
        The parameters as a 1-D float64 array.
    shape : tuple
        The input's shape, ``()`` for a scalar.
    """
    array = as_float_array(values, name)
    flat = array.reshape(-1)
    if not flat.size:
        return flat, array.shape
    smallest, largest = flat.min(), flat.max()
    if not (np.isfinite(smallest) and np.isfinite(largest)):
        raise ValueError(f"{name} must be finite: found NaN or infinite values")
    lo, hi = interval
    slack = DOMAIN_SLACK * max(hi - lo, 1.0)
    if smallest < lo - slack or largest > hi + slack:
        bad = flat[(flat < lo - slack) | (flat > hi + slack)][0]
        raise ValueError(f"{name} must lie in the surface's domain [{lo:g}, {hi:g}] for "
                         f"{name}; got {bad:g}")
    if smallest < lo or largest > hi:
        flat = np.clip(flat, lo, hi)
    return flat, array.shape


class Surface:
    """The base of every surface: evaluation, partial derivatives, normals and domain.

    Parameters
    ----------
    dim : int
        2 or 3, the number of coordinates of a point.
    domain : pair of pairs of float
        ``((u_min, u_max), (v_min, v_max))``, each with min < max.
    degree : pair of int
        The polynomial degrees in u and in v (per piece for a piecewise surface).
    control_points : array_like, shape (m+1, n+1, dim), optional
        The grid of points that defines the surface, where it has one.
    breaks : pair of array_like, optional
        The parameter values where the pieces join, in u and in v, ends included; the
        domain's ends when None (a single piece).

    Notes
    -----
    A subclass sets :attr:`section` and implements :meth:`_evaluate`; it may override
    :meth:`_evaluate_grid` (for a faster grid) and :meth:`derivative` (to return a surface
    of its own kind, as the Bézier patch does).
    """

    #: The chapter section the surface kind comes from, named in ``repr``.
    section = "beyond the chapter"

    #: The names of the two parameters, used in error messages.
    parameter_names = ("u", "v")

    def __init__(self, dim, domain, degree, control_points=None, breaks=None):
        self._dim = as_int(dim, "dim", minimum=2, maximum=3, rule="points have 2 or 3 coordinates")
        intervals = []
        for name, interval in zip(self.parameter_names, domain):
            lo, hi = (float(value) for value in interval)
            if not lo < hi:
                raise ValueError(f"domain: the interval of {name} must have min < max; got "
                                 f"({lo:g}, {hi:g})")
            intervals.append((lo, hi))
        if len(intervals) != 2:
            raise ValueError("domain must be two intervals ((u_min, u_max), (v_min, v_max))")
        self._domain = tuple(intervals)
        self._degree = (as_int(degree[0], "degree[0]", minimum=0),
                        as_int(degree[1], "degree[1]", minimum=0))
        self._control_points = None if control_points is None else read_only(control_points)
        if breaks is None:
            breaks = self._domain
        self._breaks = tuple(read_only(b) for b in breaks)

    @property
    def dim(self):
        """The number of coordinates of a point, 2 or 3."""
        return self._dim

    @property
    def domain(self):
        """The closed parameter intervals ``((u_min, u_max), (v_min, v_max))``."""
        return self._domain

    @property
    def degree(self):
        """The pair of polynomial degrees, in u and in v."""
        return self._degree

    @property
    def control_points(self):
        """The defining grid, read-only, shape ``(m+1, n+1, dim)``; None if there is none."""
        return self._control_points

    @property
    def breaks(self):
        """The pair of arrays of parameter values where pieces join, ends included."""
        return self._breaks

    def __call__(self, u, v, nu=(0, 0), grid=False):
        """Evaluate ∂^(a+b) P / ∂u^a ∂v^b at the parameters, ``nu = (a, b)``.

        Parameters
        ----------
        u, v : float or array_like
            Parameters in :attr:`domain`. Without ``grid`` they broadcast together like
            NumPy arrays: equal shapes give pointwise pairs (u[p], v[p]).
        nu : pair of int, optional
            The orders (a, b) of the partial derivative; ``(0, 0)`` gives the point.
        grid : bool, optional
            Pair every ``u`` with every ``v``: the result has shape
            ``u.shape + v.shape + (dim,)``.

        Returns
        -------
        numpy.ndarray
            Shape ``np.broadcast_shapes(u.shape, v.shape) + (dim,)`` (or as above with
            ``grid=True``); ``(dim,)`` for two scalars.

        Raises
        ------
        TypeError
            If a parameter is not numeric, or ``nu`` is not a pair of whole numbers.
        ValueError
            If a parameter is NaN, infinite or outside the domain, the shapes do not
            broadcast, or an order in ``nu`` is negative.
        """
        nu = check_nu(nu)
        name_u, name_v = self.parameter_names
        u_flat, u_shape = surface_parameters(u, self._domain[0], name_u)
        v_flat, v_shape = surface_parameters(v, self._domain[1], name_v)
        if grid:
            return self._evaluate_grid(u_flat, v_flat, nu).reshape(
                u_shape + v_shape + (self._dim,))
        try:
            shape = np.broadcast_shapes(u_shape, v_shape)
        except ValueError:
            raise ValueError(
                f"{name_u} and {name_v} must broadcast together like NumPy arrays (or pass "
                f"grid=True); got shapes {u_shape} and {v_shape}") from None
        # u[:, None] against v[None, :] (or v of shape (b,)) is a grid: evaluate it as one.
        if len(shape) == 2 and u_shape == (shape[0], 1) and v_shape in ((1, shape[1]),
                                                                         (shape[1],)):
            return self._evaluate_grid(u_flat, v_flat, nu)
        u_all = np.broadcast_to(u_flat.reshape(u_shape), shape).reshape(-1)
        v_all = np.broadcast_to(v_flat.reshape(v_shape), shape).reshape(-1)
        return self._evaluate(u_all, v_all, nu).reshape(shape + (self._dim,))

    def evaluate_checked(self, u, v, nu, grid=False):
        """Evaluate at parameters already checked: 1-D float arrays inside the domain and
        ``nu`` a pair of whole numbers (as :meth:`__call__` leaves them).

        Returns shape ``(p, dim)`` for pairs ``(u[p], v[p])``, or
        ``(len(u), len(v), dim)`` with ``grid=True``. The public protocol for code that
        builds on a surface (its derivative, a mesh) without checking twice.
        """
        if grid:
            return self._evaluate_grid(u, v, nu)
        return self._evaluate(u, v, nu)

    def _evaluate(self, u, v, nu):
        """Return the (a, b) partial at checked 1-D pairs ``(u[p], v[p])``, shape ``(p, dim)``."""
        raise NotImplementedError(f"{type(self).__name__} must implement _evaluate(u, v, nu)")

    def _evaluate_grid(self, u, v, nu):
        """Return the (a, b) partial at every ``(u[i], v[j])``, shape ``(len(u), len(v), dim)``."""
        u_all = np.repeat(u, v.shape[0])
        v_all = np.tile(v, u.shape[0])
        return self._evaluate(u_all, v_all, nu).reshape(u.shape[0], v.shape[0], self._dim)

    def derivative(self, nu=(1, 0)):
        """Return the partial derivative ∂^(a+b) P / ∂u^a ∂v^b as a :class:`Surface`.

        Parameters
        ----------
        nu : pair of int, optional
            ``(a, b)``; ``(0, 0)`` returns the surface itself. The default is ∂P/∂u.
        """
        nu = check_nu(nu)
        if nu == (0, 0):
            return self
        return DerivativeSurface(self, nu)

    def normal(self, u, v, grid=False):
        r"""The unit normal N = (P_u × P_v) / |P_u × P_v| of a surface in 3-D.

        Parameters
        ----------
        u, v : float or array_like
            Parameters in the domain, paired as in :meth:`__call__`.
        grid : bool, optional
            Pair every ``u`` with every ``v``.

        Returns
        -------
        numpy.ndarray
            Unit vectors, shaped like the points ``self(u, v, grid=grid)``.

        Raises
        ------
        ValueError
            For a planar (dim 2) surface, or bad parameters as in :meth:`__call__`.

        Notes
        -----
        Where one partial vanishes (the pole of a sphere, where a whole edge of the
        parameter square is one point), P_u × P_v is 0 but the normal has a limit. If
        P_u = 0 at (u, v), then near it P_u(u, v + δ) ≈ δ P_uv, so

        .. math::

            N = \operatorname{sign}(\delta)\,
                \frac{P_{uv} \times P_v}{|P_{uv} \times P_v|},

        with δ pointing into the domain (and likewise with the roles of u and v swapped).
        Where no such limit exists either the normal is NaN.
        """
        if self._dim != 3:
            raise ValueError(f"normal needs a surface in 3-D (dim 3); this one has dim "
                             f"{self._dim}")
        p_u = self(u, v, nu=(1, 0), grid=grid)
        p_v = self(u, v, nu=(0, 1), grid=grid)
        normal = np.cross(p_u, p_v)
        length = np.linalg.norm(normal, axis=-1)
        size_u = np.linalg.norm(p_u, axis=-1)
        size_v = np.linalg.norm(p_v, axis=-1)
        # Relative to the tangents' sizes: what rounding leaves of an exact zero.
        degenerate = length <= 1e-10 * np.maximum(size_u, size_v) ** 2
        if np.any(degenerate):
            normal = self._limit_normal(u, v, grid, (p_u, p_v, normal), degenerate,
                                         size_u <= size_v)
            length = np.linalg.norm(normal, axis=-1)
        with np.errstate(invalid="ignore", divide="ignore"):
            unit = normal / length[..., None]
        return np.where((length > 0)[..., None], unit, np.nan)

    def _limit_normal(self, u, v, grid, partials, degenerate, u_smaller):
        p_u, p_v, normal = partials
        p_uv = self(u, v, nu=(1, 1), grid=grid)
        name_u, name_v = self.parameter_names
        u_flat, u_shape = surface_parameters(u, self._domain[0], name_u)
        v_flat, v_shape = surface_parameters(v, self._domain[1], name_v)
        if grid:
            u_all = np.broadcast_to(u_flat.reshape(u_shape + (1,) * len(v_shape)),
                                    normal.shape[:-1])
            v_all = np.broadcast_to(v_flat.reshape(v_shape), normal.shape[:-1])
        else:
            u_all = np.broadcast_to(u_flat.reshape(u_shape), normal.shape[:-1])
            v_all = np.broadcast_to(v_flat.reshape(v_shape), normal.shape[:-1])
        # δ points into the domain: forwards from the first half, backwards from the second.
        sign_u = np.where(u_all <= sum(self._domain[0]) / 2, 1.0, -1.0)[..., None]
        sign_v = np.where(v_all <= sum(self._domain[1]) / 2, 1.0, -1.0)[..., None]
        along_v = sign_v * np.cross(p_uv, p_v)  # P_u vanishes: move in v
        along_u = sign_u * np.cross(p_u, p_uv)  # P_v vanishes: move in u
        limit = np.where(u_smaller[..., None], along_v, along_u)
        return np.where(degenerate[..., None], limit, normal)

    def mesh(self, n_u=30, n_v=30):
        """Coordinate arrays on an n_u x n_v grid over the domain, ready for ``plot_surface``.

        Parameters
        ----------
        n_u, n_v : int
            Numbers of equally spaced values of u and of v over the domain, at least 2.

        Returns
        -------
        tuple of numpy.ndarray
            ``(X, Y, Z)`` (or ``(X, Y)`` for dim 2), each of shape ``(n_u, n_v)``.
        """
        name_u, name_v = self.parameter_names
        n_u = as_int(n_u, "n_u", minimum=2, rule=f"a mesh needs both ends of {name_u}")
        n_v = as_int(n_v, "n_v", minimum=2, rule=f"a mesh needs both ends of {name_v}")
        points = self.sample_grid(n_u, n_v)
        return tuple(points[:, :, k] for k in range(self._dim))

    def sample_grid(self, n_u, n_v):
        """The points on an n_u x n_v grid of equally spaced parameters, (n_u, n_v, dim)."""
        (u0, u1), (v0, v1) = self._domain
        return self._evaluate_grid(np.linspace(u0, u1, n_u), np.linspace(v0, v1, n_v), (0, 0))

    def _repr_fields(self):
        (u0, u1), (v0, v1) = self._domain
        return [f"dim={self._dim}", f"degree={self._degree}",
                f"domain=[{u0:g}, {u1:g}] x [{v0:g}, {v1:g}]"]

    def __repr__(self):
        return (f"{type(self).__name__}({', '.join(self._repr_fields())})"
                f"  # section {self.section}")


class DerivativeSurface(Surface):
    """The (a, b) partial derivative of a surface, evaluated through the surface itself.

    Returned by :meth:`Surface.derivative` for kinds whose derivative is not a surface of
    their own kind; not usually built directly.
    """

    def __init__(self, surface, nu):
        degree = tuple(max(d - k, 0) for d, k in zip(surface.degree, nu))
        self.parameter_names = surface.parameter_names
        super().__init__(surface.dim, surface.domain, degree, breaks=surface.breaks)
        self.surface = surface
        self.nu = nu
        self.section = surface.section

    def _evaluate(self, u, v, nu):
        return self.surface.evaluate_checked(u, v, (self.nu[0] + nu[0], self.nu[1] + nu[1]))

    def _evaluate_grid(self, u, v, nu):
        return self.surface.evaluate_checked(u, v, (self.nu[0] + nu[0], self.nu[1] + nu[1]),
                                             grid=True)

    def __repr__(self):
        return f"DerivativeSurface(nu={self.nu}, of {self.surface!r})"


def check_control_grid(points, name="control_points", dims=(2, 3)):
    """Check a grid of control points: shape (m+1, n+1, dim), finite numbers.

    Returns
    -------
    numpy.ndarray
        A C-contiguous float64 copy.
    """
    grid = as_float_array(points, name)
    if grid.ndim != 3 or grid.shape[2] not in dims:
        raise ValueError(f"{name} must be a 3-D array of shape (m+1, n+1, dim) with dim "
                         f"{' or '.join(map(str, dims))} (a grid of points P_{{i,j}}); got "
                         f"shape {grid.shape}")
    check_finite(grid, name)
    return np.array(grid, dtype=np.float64, order="C")
