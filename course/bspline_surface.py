"""Beyond the chapter: B-spline and NURBS surfaces, tensor products of eq. 7.17's basis.

Section 7.5 builds a curve from one family of blending functions; 7.4.3 builds the Bézier
patch from the product of two. Putting the two together gives the B-spline surface

.. math::

    P(u, v) = \\sum_{i=0}^{m} \\sum_{j=0}^{n} P_{i,j}\\, B_{i,d_u}(u)\\, B_{j,d_v}(v),

with B_{i,d_u} the Cox-de Boor functions (eq. 7.17) of order d_u on the knots in u and
B_{j,d_v} those of order d_v on the knots in v. The rational (NURBS) surface divides the
same sum with weighted points w_{i,j} P_{i,j} by the sum of the weights w_{i,j}: it is the
B-spline surface of the homogeneous points (w P, w), projected.

Conventions
-----------
* ``points[i, j]`` is P_{i,j}, shape (m+1, n+1, dim); the first index goes with u.
* ``order_u`` and ``order_v`` are orders d = degree + 1, as for curves (2 <= d <= points
  that way); the knots are clamped uniform (``knot_vector``'s "open-uniform") by default.
* Knot spans are half-open, the last non-empty one closed; the domain is
  [λ_{d-1}, λ_{n+1}] in each direction, as for a curve.

The blending functions come from :meth:`course.bspline.BSplineCurve.basis`, the curve's
own Cox-de Boor evaluation, and knot insertion from
:func:`course.bspline_algorithms.insert_knot`, applied to every row (or column) of the
grid at once: a tensor-product surface inherits every curve algorithm this way.
"""

import functools
import math

import numpy as np

from course import bspline_algorithms
from course._validation import as_float_array, as_int, check_finite
from course.bspline import BSplineCurve, knot_vector
from course.surface import Surface, check_control_grid, check_nu

#: Parameter pairs per chunk for scattered evaluation: keeps the basis rows in cache.
CHUNK = 1 << 14

_DIRECTIONS = ("u", "v")


# ----------------------------------------------------------------------------- checks


def _check_direction(points, order, knots, axis):
    """Return ``(order, knots)`` for one direction of a grid, or raise naming the argument."""
    name = _DIRECTIONS[axis]
    count = points.shape[axis]
    order = as_int(order, f"order_{name}", minimum=2,
                   rule=f"order d = degree + 1, 2 <= d <= the number of points in {name}")
    if order > count:
        raise ValueError(f"order_{name}: order d={order} needs at least {order} control "
                         f"points in {name} (2 <= d <= n+1); the grid has {count}")
    kind = "open-uniform" if knots is None else knots
    try:
        return order, knot_vector(count, order, kind)
    except (TypeError, ValueError) as exc:
        raise type(exc)(f"knots_{name} (the knots in {name}): {exc}") from None


def _check_weights(weights, shape):
    weights = check_finite(as_float_array(weights, "weights"), "weights")
    if weights.shape != shape:
        raise ValueError(f"weights must hold one weight w_{{i,j}} per control point, shape "
                         f"{shape}; got shape {weights.shape}")
    if np.any(weights <= 0):
        raise ValueError("weights must be positive (w_{i,j} > 0)")
    return np.array(weights, dtype=np.float64)


def _check_direction_name(direction):
    if direction not in _DIRECTIONS:
        raise ValueError(f"direction must be 'u' or 'v' (the first or second index of the "
                         f"grid); got {direction!r}")
    return _DIRECTIONS.index(direction)


# --------------------------------------------------------------- the tensor-product sum


def _basis(order, knots, lam):
    """B_{i,d}(lam) for every i, shape (len(lam), n+1) (eq. 7.17).

    Order d >= 2 uses the curve's own basis; order 1 (a derivative of an order-2 direction)
    is the indicator of the knot span, with the last non-empty span closed.
    """
    n_points = len(knots) - order
    if order >= 2:
        return _basis_curve(order, tuple(knots)).basis(lam)
    spans = bspline_algorithms.find_spans(1, knots, lam)
    out = np.zeros((lam.shape[0], n_points))
    out[np.arange(lam.shape[0]), spans] = 1.0
    return out


@functools.lru_cache(maxsize=64)
def _basis_curve(order, knots):
    """A curve on these knots whose ``basis`` gives the blending functions (its points unused)."""
    return BSplineCurve(np.zeros((len(knots) - order, 2)), order, np.array(knots))


def _differenced(points, order, knots, axis):
    """The control grid, order and knots of ∂P/∂u (axis 0) or ∂P/∂v (axis 1).

    The curve's derivative (:meth:`course.bspline.BSplineCurve.derivative`) applied to
    every row or column: Q_i = (d-1) (P_{i+1} - P_i) / (λ_{i+d} - λ_{i+1}), with Q_i = 0
    where that knot distance is 0, on the knots λ_1 ... λ_{n+d-1}, of order d-1.
    """
    count = points.shape[axis]
    width = knots[order:count + order - 1] - knots[1:count]
    safe = np.where(width > 0, width, 1.0)
    scale = np.where(width > 0, (order - 1) / safe, 0.0)
    shape = [1, 1, 1]
    shape[axis] = count - 1
    return np.diff(points, axis=axis) * scale.reshape(shape), order - 1, knots[1:-1]


class _TensorProduct:
    """Σ P_{i,j} B_{i,d_u}(u) B_{j,d_v}(v) for points of any number of coordinates.

    The homogeneous points (w P, w) of a NURBS surface go through the same code as the
    points of a B-spline surface; partial derivatives are tensor products too, of the
    differenced grid (:func:`_differenced`), built on first use and kept.
    """

    def __init__(self, points, orders, knots):
        self.domain = tuple(bspline_algorithms.domain_of(d, t) for d, t in zip(orders, knots))
        self._parts = {(0, 0): (points, tuple(orders), tuple(knots))}

    def parts(self, nu):
        """The grid, orders and knots of the (a, b) partial; None where it is 0."""
        if nu in self._parts:
            return self._parts[nu]
        a, b = nu
        axis, before = (0, (a - 1, b)) if a else (1, (a, b - 1))
        parent = self.parts(before)
        if parent is None or parent[1][axis] == 1:
            self._parts[nu] = None
            return None
        points, orders, knots = parent
        grid, order, new_knots = _differenced(points, orders[axis], knots[axis], axis)
        orders, knots = list(orders), list(knots)
        orders[axis], knots[axis] = order, new_knots
        self._parts[nu] = (grid, tuple(orders), tuple(knots))
        return self._parts[nu]

    def grid(self, u, v, nu):
        """Every (u[a], v[b]): shape (len(u), len(v), k)."""
        parts = self.parts(nu)
        k = self._parts[(0, 0)][0].shape[2]
        if parts is None:
            return np.zeros((u.shape[0], v.shape[0], k))
        points, (order_u, order_v), (knots_u, knots_v) = parts
        # Each row i is a curve in v: rows[i, b] is it at v[b]. One product with the
        # basis in u then finishes every (a, b) pair.
        rows = np.matmul(_basis(order_v, knots_v, v), points)  # (m+1, len(v), k)
        flat = _basis(order_u, knots_u, u) @ rows.reshape(points.shape[0], -1)
        return flat.reshape(u.shape[0], v.shape[0], k)

    def pairs(self, u, v, nu):
        """The pairs (u[p], v[p]): shape (len(u), k).

        Only d_u x d_v control points act at a point (the local support of eq. 7.17), so
        each pair gathers its own window of the grid; the cost per pair does not grow with
        the size of the grid.
        """
        parts = self.parts(nu)
        k = self._parts[(0, 0)][0].shape[2]
        result = np.zeros((u.shape[0], k))
        if parts is None:
            return result
        points, (order_u, order_v), (knots_u, knots_v) = parts
        columns = points.shape[1]
        flat = points.reshape(-1, k)
        # Offsets of the d_u x d_v window in the flattened grid, row-major.
        offsets = (np.arange(order_u)[:, None] * columns + np.arange(order_v)).reshape(-1)
        for start in range(0, u.shape[0], CHUNK):
            stop = start + CHUNK
            first_u, basis_u = _local_basis(order_u, knots_u, u[start:stop])
            first_v, basis_v = _local_basis(order_v, knots_v, v[start:stop])
            corner = first_u * columns + first_v
            window = np.take(flat, corner[:, None] + offsets, axis=0).reshape(
                -1, order_u, order_v, k)
            np.einsum("pa,pb,pabk->pk", basis_u, basis_v, window, optimize=True,
                      out=result[start:stop])
        return result


def _local_basis(order, knots, lam):
    """The d blending functions that act at each parameter, and the index of the first.

    Returns ``(first, values)`` with values[p, b] = B_{first[p]+b, d}(lam[p]): on the
    span λ_j <= λ < λ_{j+1} only B_{j-d+1,d} ... B_{j,d} are non-zero (eq. 7.17).
    """
    spans = bspline_algorithms.find_spans(order, knots, lam)
    first = spans - (order - 1)
    columns = first[:, None] + np.arange(order)
    return first, np.take_along_axis(_basis(order, knots, lam), columns, axis=1)


def _breaks(order, knots):
    """The distinct knots of the domain [λ_{d-1}, λ_{n+1}]: where the pieces join."""
    return np.unique(knots[order - 1:len(knots) - order + 1])


def _insert(grid, order, knots, axis, knot, times):
    """Boehm's insertion (:func:`course.bspline_algorithms.insert_knot`) on every row."""
    moved = np.moveaxis(grid, axis, 0)
    shape = moved.shape
    points, new_knots = bspline_algorithms.insert_knot(moved.reshape(shape[0], -1), order,
                                                       knots, knot, times)
    return np.moveaxis(points.reshape((-1,) + shape[1:]), 0, axis), new_knots


# ------------------------------------------------------------------------ the surfaces


class BSplineSurface(Surface):
    """A tensor-product B-spline surface P(u, v) = Σ Σ P_{i,j} B_{i,d_u}(u) B_{j,d_v}(v).

    Parameters
    ----------
    points : array_like, shape (m+1, n+1, dim)
        The control grid; ``points[i, j]`` is P_{i,j}, dim 2 or 3.
    order_u, order_v : int, default 4
        The orders d = degree + 1 in u and in v (4: bicubic), each between 2 and the
        number of points that way.
    knots_u, knots_v : sequence of float, optional
        m+1+d_u and n+1+d_v non-decreasing knots; clamped uniform (``knot_vector``'s
        "open-uniform", so the surface passes through its four corner points) when None.

    Attributes
    ----------
    order_u, order_v : int
    knots_u, knots_v : numpy.ndarray
        Read-only.

    Raises
    ------
    ValueError, TypeError
        For a grid that is not (m+1, n+1, 2 or 3) finite numbers, an order outside 2..(the
        points that way), or knots that are not a valid vector for that direction; each
        message names the argument.

    Notes
    -----
    Each fixed v gives a B-spline curve in u (eq. 7.16) whose control points are the
    curves of the rows, evaluated at v: the surface point is two rounds of curve
    evaluation. Partial derivatives differentiate one factor of the product,

    .. math::

        \\frac{\\partial^{a+b} P}{\\partial u^a \\partial v^b} = \\sum_i \\sum_j P_{i,j}\\,
        B^{(a)}_{i,d_u}(u)\\, B^{(b)}_{j,d_v}(v),

    and are themselves B-spline surfaces, of the differenced grid (the curve's derivative
    formula applied to each row or column).

    Examples
    --------
    With as many points as the order each way, the B-spline surface is the Bézier patch
    of its grid (eq. 7.15):

    >>> import numpy as np
    >>> from course.bezier_surface import BezierSurface
    >>> grid = np.random.default_rng(1).random((4, 3, 3))
    >>> surface = BSplineSurface(grid, order_u=4, order_v=3)
    >>> bool(np.allclose(surface(0.3, 0.8), BezierSurface(grid)(0.3, 0.8)))
    True
    """

    section = "beyond the chapter: B-spline surfaces (after 7.5)"

    def __init__(self, points, order_u=4, order_v=4, knots_u=None, knots_v=None):
        grid = check_control_grid(points, "points")
        if min(grid.shape[:2]) < 2:
            raise ValueError(f"points needs at least 2 control points each way (order d >= "
                             f"2); got shape {grid.shape}")
        order_u, knots_u = _check_direction(grid, order_u, knots_u, 0)
        order_v, knots_v = _check_direction(grid, order_v, knots_v, 1)
        self._build(grid, (order_u, order_v), (knots_u, knots_v))

    def _build(self, grid, orders, knots):
        self._tensor = _TensorProduct(grid, orders, knots)
        super().__init__(grid.shape[2], self._tensor.domain, (orders[0] - 1, orders[1] - 1),
                         grid, breaks=[_breaks(d, t) for d, t in zip(orders, knots)])
        self.order_u, self.order_v = orders
        self.knots_u, self.knots_v = (self._read_only(t) for t in knots)

    @staticmethod
    def _read_only(array):
        array = np.array(array, dtype=np.float64)
        array.setflags(write=False)
        return array

    def _repr_fields(self):
        shape = self.control_points.shape
        return [f"{shape[0]}x{shape[1]} control points",
                f"order=({self.order_u}, {self.order_v})"] + super()._repr_fields()

    def _evaluate(self, u, v, nu):
        return self._tensor.pairs(u, v, nu)

    def _evaluate_grid(self, u, v, nu):
        return self._tensor.grid(u, v, nu)

    def derivative(self, nu=(1, 0)):
        """The partial derivative ∂^(a+b) P / ∂u^a ∂v^b, ``nu = (a, b)``.

        Returns a :class:`BSplineSurface` of orders (d_u - a, d_v - b) while both stay at
        least 2; otherwise (order 1, a piecewise-constant surface, or beyond the order,
        the zero surface) a :class:`course.surface.DerivativeSurface`.
        """
        nu = check_nu(nu)
        parts = self._tensor.parts(nu)
        if nu == (0, 0) or parts is None or min(parts[1]) < 2:
            return super().derivative(nu)
        surface = BSplineSurface.__new__(BSplineSurface)
        surface._build(*parts)
        return surface

    def insert_knot(self, direction, knot, times=1):
        """The same surface with ``knot`` inserted ``times`` times in u or in v (Boehm).

        Parameters
        ----------
        direction : {"u", "v"}
            Which knot vector gains the knot: "u" adds a row of control points, "v" a
            column.
        knot : float
            Inside that direction's domain.
        times : int, default 1
            The knot's multiplicity afterwards is at most the order.

        Returns
        -------
        BSplineSurface
            A new surface, drawing exactly this one (every row or column is a curve, and
            :func:`course.bspline_algorithms.insert_knot` leaves each curve unchanged).
        """
        axis = _check_direction_name(direction)
        orders = [self.order_u, self.order_v]
        knots = [self.knots_u, self.knots_v]
        grid, knots[axis] = _insert(self.control_points, orders[axis], knots[axis], axis,
                                    knot, times)
        return BSplineSurface(grid, orders[0], orders[1], knots[0], knots[1])


class NURBSSurface(Surface):
    """A rational tensor-product surface: Σ Σ w_{i,j} P_{i,j} B_i B_j / Σ Σ w_{i,j} B_i B_j.

    Parameters
    ----------
    points : array_like, shape (m+1, n+1, dim)
        The control grid P_{i,j}, dim 2 or 3.
    weights : array_like, shape (m+1, n+1)
        w_{i,j}, positive and finite; all equal gives the B-spline surface.
    order_u, order_v : int, default 4
        Orders d = degree + 1, as for :class:`BSplineSurface`.
    knots_u, knots_v : sequence of float, optional
        As for :class:`BSplineSurface` (clamped uniform when None).

    Attributes
    ----------
    weights : numpy.ndarray, shape (m+1, n+1)
    homogeneous : numpy.ndarray, shape (m+1, n+1, dim+1)
        The points (w P, w) of the B-spline surface that this one projects.
    order_u, order_v, knots_u, knots_v
        As for :class:`BSplineSurface`.

    Notes
    -----
    With A(u, v) = Σ Σ w P B B and w(u, v) = Σ Σ w B B (both B-spline surfaces), P = A/w.
    The partial derivatives follow from A = w P by Leibniz's rule (*The NURBS Book*,
    eq. 4.20, algorithm A4.4):

    .. math::

        P^{(k,l)} = \\frac{1}{w}\\Big(A^{(k,l)}
            - \\sum_{i=1}^{k} \\binom{k}{i} w^{(i,0)} P^{(k-i,l)}
            - \\sum_{j=1}^{l} \\binom{l}{j} w^{(0,j)} P^{(k,l-j)}
            - \\sum_{i=1}^{k} \\sum_{j=1}^{l} \\binom{k}{i}\\binom{l}{j}
              w^{(i,j)} P^{(k-i,l-j)}\\Big).

    Equal weights cancel, and the surface is then evaluated as the B-spline surface of
    its points.
    """

    section = "beyond the chapter: NURBS surfaces"

    def __init__(self, points, weights, order_u=4, order_v=4, knots_u=None, knots_v=None):
        grid = check_control_grid(points, "points")
        if min(grid.shape[:2]) < 2:
            raise ValueError(f"points needs at least 2 control points each way (order d >= "
                             f"2); got shape {grid.shape}")
        weights = _check_weights(weights, grid.shape[:2])
        order_u, knots_u = _check_direction(grid, order_u, knots_u, 0)
        order_v, knots_v = _check_direction(grid, order_v, knots_v, 1)
        self._build(grid, weights, (order_u, order_v), (knots_u, knots_v))

    def _build(self, grid, weights, orders, knots):
        homogeneous = np.concatenate([grid * weights[:, :, None], weights[:, :, None]], axis=2)
        self._rational = bool(np.any(weights != weights.flat[0]))
        self._tensor = _TensorProduct(homogeneous if self._rational else grid, orders, knots)
        super().__init__(grid.shape[2], self._tensor.domain, (orders[0] - 1, orders[1] - 1),
                         grid, breaks=[_breaks(d, t) for d, t in zip(orders, knots)])
        self.order_u, self.order_v = orders
        read_only = BSplineSurface._read_only
        self.knots_u, self.knots_v = (read_only(t) for t in knots)
        self.weights = read_only(weights)
        self.homogeneous = read_only(homogeneous)

    def _repr_fields(self):
        shape = self.control_points.shape
        return [f"{shape[0]}x{shape[1]} control points",
                f"order=({self.order_u}, {self.order_v})"] + super()._repr_fields()

    def _evaluate(self, u, v, nu):
        return self._project(self._tensor.pairs, u, v, nu)

    def _evaluate_grid(self, u, v, nu):
        return self._project(self._tensor.grid, u, v, nu)

    def _project(self, evaluate, u, v, nu):
        """P^(a,b) from the homogeneous partials, by the quotient rule (eq. 4.20)."""
        if not self._rational:
            return evaluate(u, v, nu)
        a, b = nu
        dim = self.dim
        homogeneous = {(i, j): evaluate(u, v, (i, j))
                       for i in range(a + 1) for j in range(b + 1)}
        w = {key: value[..., dim:] for key, value in homogeneous.items()}
        point = {}
        for i in range(a + 1):
            for j in range(b + 1):
                value = homogeneous[(i, j)][..., :dim].copy()
                for jj in range(1, j + 1):
                    value -= math.comb(j, jj) * w[(0, jj)] * point[(i, j - jj)]
                for ii in range(1, i + 1):
                    value -= math.comb(i, ii) * w[(ii, 0)] * point[(i - ii, j)]
                    for jj in range(1, j + 1):
                        value -= (math.comb(i, ii) * math.comb(j, jj) * w[(ii, jj)]
                                  * point[(i - ii, j - jj)])
                point[(i, j)] = value / w[(0, 0)]
        return point[(a, b)]

    def insert_knot(self, direction, knot, times=1):
        """The same surface with ``knot`` inserted ``times`` times in u or in v.

        Boehm's algorithm on the homogeneous grid (w P, w), then projected back: exact,
        as for :meth:`BSplineSurface.insert_knot`.
        """
        axis = _check_direction_name(direction)
        orders = [self.order_u, self.order_v]
        knots = [self.knots_u, self.knots_v]
        grid, knots[axis] = _insert(self.homogeneous, orders[axis], knots[axis], axis, knot,
                                    times)
        weights = grid[:, :, -1]
        return NURBSSurface(grid[:, :, :-1] / weights[:, :, None], weights, orders[0],
                            orders[1], knots[0], knots[1])
