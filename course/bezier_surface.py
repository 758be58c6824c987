"""Bézier surfaces (section 7.4.3, eq. 7.15): tensor products of two Bernstein families.

A Bézier surface blends an (m+1) x (n+1) grid of control points P_{i,j} with the products
B_{i,m}(λ) B_{j,n}(γ) of the Bernstein polynomials of :mod:`course._bernstein` (the
curve's blending functions, eq. 7.12). Its partial derivatives are again Bézier surfaces,
of the differenced grid (:meth:`BezierSurface.partial`).

Conventions: λ is ``lam`` and γ is ``gam``, both on the closed interval [0, 1];
``control_grid[i, j]`` is P_{i,j}, the first index going with λ. ``BezierSurface`` is also
importable from :mod:`course.bezier`.

The patch is a :class:`course.surface.Surface`, like the B-spline and NURBS surfaces beyond
the chapter: ``surface(lam, gam, nu=(a, b))`` gives a partial derivative,
``surface.normal(lam, gam)`` the unit normal and ``surface(lam, gam, grid=True)`` every
pair of the two parameter arrays.
"""

import numpy as np

from course._bernstein import MAX_DEGREE, bernstein_matrix
from course._validation import as_float_array, as_int, check_finite
from course.surface import Surface, check_nu

#: Parameters per chunk for scattered (λ, γ) pairs: 16k keeps the temporaries in cache.
CHUNK = 1 << 14

_UNIT_INTERVAL = (0.0, 1.0)


class BezierSurface(Surface):
    r"""A tensor-product Bézier surface (eq. 7.15).

    .. math::

        P(\lambda, \gamma) = \sum_{i=0}^{m} \sum_{j=0}^{n}
        P_{i,j}\, B_{i,m}(\lambda)\, B_{j,n}(\gamma),
        \qquad 0 \le \lambda, \gamma \le 1

    Parameters
    ----------
    control_grid : array_like, shape (m+1, n+1, dim)
        ``control_grid[i, j]`` is P_{i,j}; dim 2 or 3. Row i varies with γ, column j
        with λ. At least one point each way and at most ``MAX_DEGREE + 1``.

    Attributes
    ----------
    control_grid : numpy.ndarray, shape (m+1, n+1, dim)
        A private copy (also ``control_points``, read-only, as for every surface).
    degree : tuple of int
        (m, n): the degree in λ and in γ.
    dim : int
        2 or 3.

    Raises
    ------
    TypeError
        If the grid is not numeric.
    ValueError
        If it is not 3-D with 2 or 3 coordinates, is empty or too large, or holds NaN or
        infinite values.

    Notes
    -----
    Each fixed γ gives a Bézier curve in λ whose control points are the curves of the
    rows evaluated at γ; the surface has the curves' properties in each direction (it
    passes through the four corner points and lies in the convex hull of the grid).

    When ``lam`` and ``gam`` form a grid (shapes ``(a, 1)`` and ``(1, b)`` or ``(b,)``),
    the evaluation uses that structure: the rows are evaluated once at the b values of
    γ, then one matrix product with the (a, m+1) Bernstein matrix of λ finishes all
    a x b points.

    Examples
    --------
    >>> import numpy as np
    >>> grid = np.random.default_rng(0).random((3, 4, 3))
    >>> surface = BezierSurface(grid)
    >>> corners = surface([[0], [1]], [[0, 1]])
    >>> bool(np.allclose(corners, grid[[0, -1]][:, [0, -1]]))
    True
    """

    def __init__(self, control_grid):
        grid = as_float_array(control_grid, "control_grid")
        if grid.ndim != 3 or grid.shape[2] not in (2, 3):
            raise ValueError(
                "control_grid must be a 3-D array of shape (m+1, n+1, dim) with dim 2 or 3 "
                f"(eq. 7.15: an (m+1) x (n+1) grid of points); got shape {grid.shape}"
            )
        if grid.shape[0] < 1 or grid.shape[1] < 1:
            raise ValueError(
                "control_grid needs at least one point each way (m, n >= 0); got shape "
                f"{grid.shape}"
            )
        if max(grid.shape[:2]) > MAX_DEGREE + 1:
            raise ValueError(
                f"control_grid: at most {MAX_DEGREE + 1} points each way (degree "
                f"{MAX_DEGREE}); got shape {grid.shape}"
            )
        check_finite(grid, "control_grid")
        self.control_grid = np.array(grid, dtype=np.float64, order="C")
        super().__init__(grid.shape[2], (_UNIT_INTERVAL, _UNIT_INTERVAL),
                         (grid.shape[0] - 1, grid.shape[1] - 1), self.control_grid)
        self._partials = {(0, 0): self}

    #: The chapter section of the surface, named in ``repr``.
    section = "7.4.3"

    #: The chapter's names of the two parameters.
    parameter_names = ("lam", "gam")

    def __repr__(self):
        return f"BezierSurface(degree={self.degree}, dim={self.dim})  # section {self.section}"

    def partial(self, d_lam=1, d_gam=0):
        r"""The partial derivative ∂^(a+b) P / ∂λ^a ∂γ^b, itself a Bézier surface.

        Parameters
        ----------
        d_lam, d_gam : int, optional
            The orders a and b of the derivative in λ and in γ, both ``>= 0``; the default
            is ∂P/∂λ. ``partial(0, 0)`` is the surface itself.

        Returns
        -------
        BezierSurface
            Of degree (m-a, n-b), called like any surface: ``surface.partial(1, 0)(lam,
            gam)``. Beyond the degree in either direction it is the zero surface (a single
            control point at the origin).

        Raises
        ------
        TypeError
            If an order is not an integer.
        ValueError
            If an order is negative.

        Notes
        -----
        The curve's hodograph (eq. 7.11 differentiated) applies in each direction of
        eq. 7.15: with the forward difference Δ_i P_{i,j} = P_{i+1,j} - P_{i,j},

        .. math::

            \frac{\partial P}{\partial \lambda} = m \sum_{i=0}^{m-1} \sum_{j=0}^{n}
            \Delta_i P_{i,j}\, B_{i,m-1}(\lambda)\, B_{j,n}(\gamma),

        and likewise in γ along the second index; repeating gives the higher orders.
        """
        rule = "the order of a partial derivative is a whole number >= 0"
        d_lam = as_int(d_lam, "d_lam", minimum=0, rule=rule)
        d_gam = as_int(d_gam, "d_gam", minimum=0, rule=rule)
        grid = self.control_grid
        for axis, order in ((0, d_lam), (1, d_gam)):
            for _ in range(order):
                size = grid.shape[axis]
                if size == 1:  # degree 0 in this direction: the derivative is 0
                    grid = np.zeros_like(grid)
                    break
                grid = (size - 1) * np.diff(grid, axis=axis)
        return BezierSurface(grid)

    def __call__(self, lam, gam, nu=(0, 0), grid=False):
        """Evaluate P(λ, γ) of eq. 7.15 (or a partial), broadcasting ``lam`` against ``gam``.

        Parameters
        ----------
        lam, gam : float or array_like
            Parameters in [0, 1], of shapes that broadcast together (or any shapes with
            ``grid=True``).
        nu : pair of int, optional
            ``(a, b)`` gives ∂^(a+b) P / ∂λ^a ∂γ^b (:meth:`partial`); ``(0, 0)`` the point.
        grid : bool, optional
            Pair every ``lam`` with every ``gam``.

        Returns
        -------
        numpy.ndarray
            Shape ``np.broadcast_shapes(lam.shape, gam.shape) + (dim,)``, or
            ``lam.shape + gam.shape + (dim,)`` with ``grid=True``.

        Raises
        ------
        TypeError
            If ``lam`` or ``gam`` is not numeric, or ``nu`` not a pair of whole numbers.
        ValueError
            If they do not broadcast, or a value is NaN, infinite or outside [0, 1].
        """
        return Surface.__call__(self, lam, gam, nu=nu, grid=grid)

    def derivative(self, nu=(1, 0)):
        """The partial derivative ∂^(a+b) P / ∂λ^a ∂γ^b, ``nu = (a, b)``, as a Bézier surface.

        The same as :meth:`partial` ``(a, b)``.
        """
        return self._partial(check_nu(nu))

    def _partial(self, nu):
        if nu not in self._partials:
            self._partials[nu] = self.partial(*nu)
        return self._partials[nu]

    def _evaluate(self, lam, gam, nu):
        if nu != (0, 0):
            return self._partial(nu)._scattered(lam, gam)
        return self._scattered(lam, gam)

    def _evaluate_grid(self, lam, gam, nu):
        if nu != (0, 0):
            return self._partial(nu)._grid(lam, gam)
        return self._grid(lam, gam)

    def _grid(self, lam, gam):
        """P(lam[a], gam[b]) for every pair: shape (len(lam), len(gam), dim)."""
        (m, n), dim = self.degree, self.dim
        # Rows first: each row i is a degree-n curve in γ; rows[i, b] is it at gam[b].
        rows = np.matmul(bernstein_matrix(n, gam), self.control_grid)  # (m+1, b, dim)
        # Then one product with the λ basis finishes every (a, b) pair at once.
        flat = bernstein_matrix(m, lam) @ rows.reshape(m + 1, -1)
        return flat.reshape(lam.shape[0], gam.shape[0], dim)

    def _scattered(self, lam, gam):
        """P(lam[p], gam[p]) for paired 1-D parameters: shape (len(lam), dim)."""
        (m, n), dim = self.degree, self.dim
        by_row = self.control_grid.reshape(m + 1, (n + 1) * dim)
        result = np.empty((lam.shape[0], dim))
        for start in range(0, lam.shape[0], CHUNK):
            stop = start + CHUNK
            weighted = (bernstein_matrix(m, lam[start:stop]) @ by_row).reshape(-1, n + 1, dim)
            np.einsum("pj,pjk->pk", bernstein_matrix(n, gam[start:stop]), weighted,
                      out=result[start:stop])
        return result

    def mesh(self, nu=30, nv=30):
        """Coordinate arrays on an nu x nv grid of (λ, γ), ready for ``plot_surface``.

        Parameters
        ----------
        nu, nv : int
            Numbers of equally spaced values of λ and of γ on [0, 1], at least 2.

        Returns
        -------
        tuple of numpy.ndarray
            ``(X, Y, Z)``, each of shape ``(nu, nv)``, for a 3-D surface; ``(X, Y)`` for a
            planar (dim 2) one, e.g. for ``pcolormesh``. Entry [a, b] is the point at
            λ = a/(nu-1), γ = b/(nv-1).

        Raises
        ------
        TypeError
            If ``nu`` or ``nv`` is not an integer.
        ValueError
            If ``nu`` or ``nv`` is less than 2.
        """
        nu = as_int(nu, "nu", minimum=2, rule="a mesh needs both ends of λ in [0, 1]")
        nv = as_int(nv, "nv", minimum=2, rule="a mesh needs both ends of γ in [0, 1]")
        points = self.sample_grid(nu, nv)
        return tuple(points[:, :, k] for k in range(self.dim))
