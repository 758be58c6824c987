"""Beyond the chapter: B-spline curves through data (interpolation) and near data (least squares).

The chapter builds a B-spline from control points (eq. 7.16). Given *data* points
D_0 ... D_m instead, choose a parameter ū_k for each point and a knot vector, and find the
control points P_0 ... P_n with

* **interpolation** (m = n): P(ū_k) = D_k for every k, the (n+1) x (n+1) system
  N P = D with N_{ki} = B_{i,d}(ū_k) (*The NURBS Book*, section 9.2.1, algorithm A9.1);
* **least squares** (m > n): the P that minimise Σ_k w_k |P(ū_k) - D_k|², from the
  normal equations (Nᵀ W N) P = Nᵀ W D (section 9.4.1, without forcing the ends; the
  same problem as SciPy's ``make_lsq_spline``).

Each row of N has at most d non-zero entries, next to each other, so both systems are
banded: the collocation matrix has bandwidth d-1 on each side and needs no pivoting (it
is totally positive: C. de Boor, "Total positivity of the spline collocation matrix",
1976), and the normal matrix is symmetric positive definite with bandwidth d-1. They are
solved here by banded elimination written in NumPy, O(n d²) work.

Parameters (the ū_k) are ``"chord"`` (proportional to the distance between neighbours,
eq. 9.5), ``"centripetal"`` (to its square root, eq. 9.6, which follows sharp turns more
closely), ``"uniform"`` (equally spaced) or an explicit array. Default knots are made by
averaging the parameters (eq. 9.8) for interpolation and by eq. 9.68-9.69 for least
squares; both are clamped, so the curve starts and ends at its first and last control
points. The matrix entries come from the B-spline span coefficients that SymPy derives
from eq. 7.17 (:func:`course.bspline.span_basis_coefficients`), as for every B-spline of
the course.
"""

import numpy as np

from course._knots import check_knot_sequence
from course._piecewise import SpanLocator
from course._validation import as_float_array, as_int, as_points, check_finite
from course.bspline import BSplineCurve, span_basis_evaluator

#: The parameter kinds of :func:`parameters`.
PARAMETER_KINDS = ("chord", "centripetal", "uniform")


def parameters(points, kind="chord", strict=True):
    """Return one parameter ū_k per data point (*The NURBS Book* eq. 9.4-9.6).

    Parameters
    ----------
    points : array_like, shape (m+1, dim)
        The data points D_0 ... D_m as rows, dim 2 or 3.
    kind : {"chord", "centripetal", "uniform"} or array_like
        ``"chord"``: ū_k - ū_{k-1} proportional to |D_k - D_{k-1}|; ``"centripetal"``:
        to its square root; ``"uniform"``: k / m. Computed kinds run from 0 to 1. An
        array of m+1 non-decreasing finite numbers is checked and returned.
    strict : bool
        Require strictly increasing parameters (interpolation needs them).

    Returns
    -------
    numpy.ndarray, shape (m+1,)

    Raises
    ------
    ValueError
        For an unknown kind, an array of the wrong length or order, or (chord and
        centripetal with ``strict``) two consecutive data points that coincide.
    """
    points = as_points(points, "points", min_points=2)
    count = len(points)
    if isinstance(kind, str):
        if kind == "uniform":
            return np.linspace(0.0, 1.0, count)
        if kind not in PARAMETER_KINDS:
            raise ValueError(f"params must be one of {', '.join(map(repr, PARAMETER_KINDS))} or "
                             f"an array of one parameter per point; got {kind!r}")
        steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
        if kind == "centripetal":
            steps = np.sqrt(steps)
        if strict and np.any(steps == 0):
            k = int(np.flatnonzero(steps == 0)[0])
            raise ValueError(f"points: data points {k} and {k + 1} coincide, so the {kind} "
                             "parameters would repeat and the curve cannot pass through both; "
                             "remove the duplicate")
        total = steps.sum()
        if total == 0:
            raise ValueError("points: all data points coincide; there is no curve to fit")
        values = np.concatenate([[0.0], np.cumsum(steps) / total])
        values[-1] = 1.0
        return values
    values = check_finite(as_float_array(kind, "params"), "params")
    if values.shape != (count,):
        raise ValueError(f"params must hold one parameter per data point, shape ({count},); "
                         f"got {values.shape}")
    steps = np.diff(values)
    if np.any(steps < 0) or (strict and np.any(steps == 0)):
        rule = "strictly increasing" if strict else "non-decreasing"
        raise ValueError(f"params must be {rule} (one parameter per point, in order)")
    if values[0] == values[-1]:
        raise ValueError("params must not all be equal: the curve needs a domain of positive "
                         "width")
    return values.copy()


def averaged_knots(params, order):
    """Clamped knots by averaging d-1 consecutive parameters (*The NURBS Book* eq. 9.8).

    Returns n+1+d knots for n+1 = len(params) control points: ū_0 (d times), then
    (ū_j + ... + ū_{j+d-2}) / (d-1) for j = 1 ... n-d+1, then ū_n (d times).
    """
    degree = order - 1
    count = len(params)
    window = np.cumsum(np.concatenate([[0.0], params]))
    inner = (window[1 + degree:count] - window[1:count - degree]) / degree if degree else (
        np.array([]))
    return np.concatenate([np.full(order, params[0]), inner, np.full(order, params[-1])])


def spread_knots(params, n_control, order):
    """Clamped knots for least squares (*The NURBS Book* eq. 9.68-9.69).

    Each knot span receives about the same number of parameters: with c = (m+1)/(n-d+2),
    the interior knot j (j = 1 ... n-d+1) is (1-α) ū_{i-1} + α ū_i for i = ⌊jc⌋ and
    α = jc - i.
    """
    params = np.asarray(params, dtype=float)
    count = len(params)
    n_inner = n_control - order
    c = count / (n_inner + 1)
    j = np.arange(1, n_inner + 1)
    i = np.floor(j * c).astype(np.intp)
    alpha = j * c - i
    inner = (1 - alpha) * params[i - 1] + alpha * params[i]
    return np.concatenate([np.full(order, params[0]), inner, np.full(order, params[-1])])


def collocation(order, knots, lam):
    """The non-zero blending functions at each parameter: the rows of the matrix N.

    Parameters
    ----------
    order : int
        d.
    knots : numpy.ndarray, shape (n+1+d,)
    lam : numpy.ndarray, shape (m,)
        Parameters inside the domain.

    Returns
    -------
    first : numpy.ndarray of int, shape (m,)
        The index of the first non-zero blending function, B_{first}, at each parameter.
    values : numpy.ndarray, shape (m, d)
        ``values[k, b]`` = B_{first_k + b, d}(ū_k) (eq. 7.17).

    Notes
    -----
    The span coefficients are the SymPy-derived ones that :class:`BSplineCurve` uses,
    evaluated with Horner's rule at each parameter's local variable s = ū_k - λ_j.
    """
    knots, lam = np.asarray(knots, dtype=float), np.asarray(lam, dtype=float)
    n_points = len(knots) - order
    candidates = np.arange(order - 1, n_points)
    spans = candidates[knots[candidates] < knots[candidates + 1]]
    rows = np.array([k for k in range(-(order - 2), order) if k], dtype=np.intp)
    offsets = knots[spans[None, :] + rows[:, None]] - knots[spans][None, :]
    by_power = span_basis_evaluator(order)(offsets).transpose(2, 0, 1).copy()  # (p, q, b)
    breaks = np.append(knots[spans], knots[n_points])
    index = SpanLocator(breaks)(lam)
    s = (lam - np.take(breaks, index))[:, None]
    values = np.take(by_power[order - 1], index, axis=0)
    scratch = np.empty_like(values)
    for p in range(order - 2, -1, -1):
        values *= s
        values += np.take(by_power[p], index, axis=0, out=scratch)
    return np.take(spans, index) - (order - 1), values


# ------------------------------------------------------------------------ banded solves


def solve_banded_collocation(first, values, rhs):
    """Solve N P = D for the square collocation matrix N, by elimination without pivoting.

    Parameters
    ----------
    first, values : numpy.ndarray
        Row k of N holds ``values[k]`` in the columns ``first[k] ... first[k] + d - 1``.
    rhs : numpy.ndarray, shape (n+1, dim)

    Raises
    ------
    ValueError
        If a pivot vanishes: the parameters and knots break the Schoenberg-Whitney
        condition λ_i < ū_i < λ_{i+d} (the matrix is singular).

    Notes
    -----
    Row k is stored as the 2d-1 entries of columns k-d+1 ... k+d-1. No pivoting is
    needed: the collocation matrix of a B-spline is totally positive.
    """
    first, values = np.asarray(first, dtype=np.intp), np.asarray(values, dtype=float)
    rhs = np.asarray(rhs, dtype=float)
    count, order = values.shape
    degree = order - 1
    width = 2 * degree + 1
    band = np.zeros((count, width))
    columns = (first - np.arange(count) + degree)[:, None] + np.arange(order)
    if columns.min() < 0 or columns.max() >= width:
        raise ValueError(_WHITNEY)
    band[np.arange(count)[:, None], columns] = values
    rhs = rhs.copy()
    scale = np.abs(values).max()
    delta = np.arange(1, degree + 1)
    upper = np.arange(degree, width)
    for k in range(count):
        pivot = band[k, degree]
        if abs(pivot) <= 1e-14 * scale:
            raise ValueError(_WHITNEY)
        below = delta[delta + k < count]
        if below.size:
            rows = k + below
            factor = band[rows, degree - below] / pivot
            targets = (degree - below)[:, None] + np.arange(degree + 1)
            band[rows[:, None], targets] -= factor[:, None] * band[k, upper]
            rhs[rows] -= factor[:, None] * rhs[k]
    solution = np.empty_like(rhs)
    for k in range(count - 1, -1, -1):
        right = min(degree, count - 1 - k)
        total = rhs[k] - band[k, degree + 1:degree + 1 + right] @ solution[k + 1:k + 1 + right]
        solution[k] = total / band[k, degree]
    return solution


_WHITNEY = ("params and knots: the interpolation matrix is singular; every control point "
            "P_i needs a data parameter ū_i with λ_i < ū_i < λ_{i+d} (the Schoenberg-Whitney "
            "condition; equal at the clamped ends)")


def normal_equations(first, values, data, n_control, weights=None):
    """Build the banded normal equations (Nᵀ W N) P = Nᵀ W D.

    Sorted parameters (the usual case) give each span's d x d block as one matrix
    product of its rows; others are scattered with ``np.bincount``.

    Returns
    -------
    band : numpy.ndarray, shape (d, n+1)
        ``band[δ, i]`` is the entry (i, i+δ) of the symmetric matrix Nᵀ W N.
    rhs : numpy.ndarray, shape (n+1, dim)
    """
    first, values = np.asarray(first, dtype=np.intp), np.asarray(values, dtype=float)
    data = np.asarray(data, dtype=float)
    weights = None if weights is None else np.asarray(weights, dtype=float)
    order = values.shape[1]
    weighted = values if weights is None else values * weights[:, None]
    band = np.zeros((order, n_control))
    rhs = np.zeros((n_control, data.shape[1]))
    steps = np.diff(first)
    if np.all(steps >= 0):  # sorted parameters: one small product per span
        ends = np.concatenate([np.flatnonzero(steps) + 1, [len(first)]])
        start = 0
        for end in ends:
            row = first[start]
            block = weighted[start:end].T @ values[start:end]  # d x d
            rhs[row:row + order] += weighted[start:end].T @ data[start:end]
            for delta in range(order):
                band[delta, row:row + order - delta] += np.diagonal(block, delta)
            start = end
        return band, rhs
    for a in range(order):
        index = first + a
        for delta in range(order - a):
            band[delta] += np.bincount(index, weights=weighted[:, a] * values[:, a + delta],
                                       minlength=n_control)[:n_control]
        for k in range(data.shape[1]):
            rhs[:, k] += np.bincount(index, weights=weighted[:, a] * data[:, k],
                                     minlength=n_control)[:n_control]
    return band, rhs


def solve_banded_spd(band, rhs):
    """Solve a symmetric positive definite banded system by Cholesky (L Lᵀ) factorisation.

    Parameters
    ----------
    band : numpy.ndarray, shape (w+1, n)
        ``band[δ, i]`` is the entry (i, i+δ).
    rhs : numpy.ndarray, shape (n, dim)

    Raises
    ------
    ValueError
        If the matrix is not positive definite: some control point has no data
        parameter where its blending function is non-zero (Schoenberg-Whitney).
    """
    band, rhs = np.asarray(band, dtype=float), np.asarray(rhs, dtype=float)
    width, count = band.shape[0] - 1, band.shape[1]
    lower = np.zeros((width + 1, count))  # lower[δ, i] = L[i+δ, i]
    scale = band[0].max()
    for i in range(count):
        r = np.arange(1, min(width, i) + 1)
        previous = lower[r, i - r]  # L[i, i-r]
        diagonal = band[0, i] - previous @ previous
        if diagonal <= 1e-13 * scale:
            raise ValueError(
                "params and knots: the least-squares matrix is singular; every control "
                f"point needs data parameters where its blending function is non-zero "
                f"(control point {i} has too few; use fewer control points or other knots)")
        lower[0, i] = np.sqrt(diagonal)
        for delta in range(1, min(width, count - 1 - i) + 1):
            # L[i+δ, i] = (A[i+δ, i] - Σ_r L[i+δ, i-r] L[i, i-r]) / L[i, i], with δ = delta
            reach_row = min(width - delta, i)
            r = np.arange(1, reach_row + 1)
            total = band[delta, i] - lower[delta + r, i - r] @ lower[r, i - r]
            lower[delta, i] = total / lower[0, i]
    solution = rhs.copy()
    for i in range(count):  # L y = b
        r = np.arange(1, min(width, i) + 1)
        solution[i] = (solution[i] - lower[r, i - r] @ solution[i - r]) / lower[0, i]
    for i in range(count - 1, -1, -1):  # Lᵀ x = y
        r = np.arange(1, min(width, count - 1 - i) + 1)
        solution[i] = (solution[i] - lower[r, i] @ solution[i + r]) / lower[0, i]
    return solution


# ---------------------------------------------------------------------- the public fits


def _check_knots_for(knots, n_control, order, params, name="knots"):
    knots = check_knot_sequence(knots, name)
    if knots.size != n_control + order:
        raise ValueError(f"{name}: {n_control} control points of order d={order} need "
                         f"n+1+d = {n_control + order} knots; got {knots.size}")
    lo, hi = knots[order - 1], knots[n_control]
    if params[0] < lo or params[-1] > hi:
        raise ValueError(f"{name}: the domain [λ_{{d-1}}, λ_{{n+1}}] = [{lo:g}, {hi:g}] must "
                         f"contain every parameter, [{params[0]:g}, {params[-1]:g}]")
    return knots


def interpolate_bspline(points, order=4, params="chord", knots=None):
    """The B-spline of order d that passes through every data point (global interpolation).

    Parameters
    ----------
    points : array_like, shape (n+1, dim)
        The data points D_0 ... D_n, at least d of them, dim 2 or 3.
    order : int, default 4
        d = degree + 1 (4: cubic), 2 <= d <= n+1.
    params : {"chord", "centripetal", "uniform"} or array_like, default "chord"
        The parameter ū_k of each point (see :func:`parameters`).
    knots : array_like, optional
        n+1+d knots; by default the averaged knots of eq. 9.8.

    Returns
    -------
    BSplineCurve
        With n+1 control points, and ``curve(ū_k) == D_k``.

    Raises
    ------
    ValueError, TypeError
        For bad points, order, parameters or knots, and for parameters and knots that
        make the system singular (Schoenberg-Whitney).

    Notes
    -----
    *The NURBS Book* A9.1: solve Σ_i B_{i,d}(ū_k) P_i = D_k, k = 0 ... n, a banded
    system (:func:`solve_banded_collocation`). SciPy's ``make_interp_spline(ū, D, k=d-1,
    t=knots)`` solves the same system.

    Examples
    --------
    >>> import numpy as np
    >>> data = np.array([[0, 0], [1, 1], [3, 1], [4, 0], [5, 2]], dtype=float)
    >>> curve = interpolate_bspline(data, order=4)
    >>> u = parameters(data, "chord")
    >>> bool(np.allclose(curve(u), data))
    True
    """
    data = as_points(points, "points", min_points=2)
    order = as_int(order, "order", minimum=2, maximum=len(data),
                   rule="order d = degree + 1, 2 <= d <= n+1: d data points at least")
    u = parameters(data, params, strict=True)
    knots = averaged_knots(u, order) if knots is None else _check_knots_for(
        knots, len(data), order, u)
    first, values = collocation(order, knots, u)
    control = solve_banded_collocation(first, values, data)
    return BSplineCurve(control, order, knots)


def fit_bspline(points, n_control, order=4, params="chord", knots=None, weights=None):
    """The B-spline with ``n_control`` control points nearest the data in least squares.

    Parameters
    ----------
    points : array_like, shape (m+1, dim)
        The data points D_0 ... D_m, at least ``n_control`` of them.
    n_control : int
        n+1, the number of control points: d <= n+1 <= m+1.
    order : int, default 4
        d = degree + 1.
    params : {"chord", "centripetal", "uniform"} or array_like, default "chord"
        The parameter ū_k of each point (non-decreasing; repeats allowed).
    knots : array_like, optional
        n+1+d knots whose domain contains every parameter; by default the clamped knots
        of eq. 9.68-9.69 (:func:`spread_knots`).
    weights : array_like, optional
        One positive weight w_k per data point (default all 1).

    Returns
    -------
    BSplineCurve
        The minimiser of Σ_k w_k |P(ū_k) - D_k|².

    Raises
    ------
    ValueError, TypeError
        For bad arguments, and when the normal matrix is singular (some control point
        has no data in the support of its blending function).

    Notes
    -----
    The normal equations (Nᵀ W N) P = Nᵀ W D are built directly in band form, d² sums
    over the data (:func:`normal_equations`), and solved by banded Cholesky
    (:func:`solve_banded_spd`). Unlike *The NURBS Book* 9.4.1 the ends are not forced
    through D_0 and D_m, which makes the result SciPy's ``make_lsq_spline`` for the same
    parameters and knots.
    """
    data = as_points(points, "points", min_points=2)
    order = as_int(order, "order", minimum=2, rule="order d = degree + 1, d >= 2")
    n_control = as_int(n_control, "n_control", minimum=order, maximum=len(data),
                       rule=f"order d={order} needs at least d control points, and a fit "
                       f"needs no more control points than the {len(data)} data points")
    u = parameters(data, params, strict=False)
    knots = spread_knots(u, n_control, order) if knots is None else _check_knots_for(
        knots, n_control, order, u)
    if weights is not None:
        weights = check_finite(as_float_array(weights, "weights"), "weights")
        if weights.shape != (len(data),) or np.any(weights <= 0):
            raise ValueError(f"weights must hold one positive weight per data point, shape "
                             f"({len(data)},)")
    first, values = collocation(order, knots, u)
    band, rhs = normal_equations(first, values, data, n_control, weights)
    return BSplineCurve(solve_banded_spd(band, rhs), order, knots)


def example_coastline():
    """The synthetic digitised coastline of lesson 11, shape (m, 2) with m <= 240, in km.

    Generated (not traced from any map) by ``course/data/make_coastline.py`` with a fixed
    seed: a smooth bay and headland plus fractal-like wiggles, sampled unevenly and
    rounded to three decimals. Public domain.
    """
    from importlib import resources

    with resources.files("course").joinpath("data/coastline.csv").open() as handle:
        return np.loadtxt(handle, delimiter=",")
