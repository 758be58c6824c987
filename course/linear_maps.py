"""Every curve of the chapter is a matrix times its control points.

Fix the parameters λ_0 ... λ_m (and the knots, weights, degree or tension). Then each
curve kind of the chapter is *linear in its control points*:

.. math::

    C(λ_j) = \\sum_{i=0}^{n} M_{ji} P_i, \\qquad\\text{that is}\\qquad C = M P,

with one row of M per parameter and one column per point. For a Bézier curve the columns
are the Bernstein polynomials (eq. 7.12); for a B-spline the Cox-de Boor functions
(eq. 7.16-7.17); for a Hermite spline eq. 7.10's blending functions, and for Catmull-Rom
those applied to tangents that are themselves differences of points; for the natural
spline of 7.3.1 the tridiagonal solve (eq. 7.1-7.2), which is linear in its right-hand side;
for a NURBS curve with fixed weights the rational basis w_i N_i / Σ w_k N_k. Derivatives
(M′, M″) and every level of de Casteljau's construction (eq. 7.13) are linear too.

A linear map is known by what it does to the unit points: column i of M is the curve drawn
with P_i = (1, 0, ...) and every other point at the origin. :func:`linear_map` computes M
that way for *any* function of the points, so nothing here branches on the kind of curve;
:func:`curve_matrix` applies it to a curve built by a function of the points (through the
interface of :mod:`course.curve`: ``curve(lam, nu)`` and ``domain``).

The browser-drawn explorers (:mod:`course.widgets.browser`) use these matrices: the kernel
sends M once per change of knots, weights or degree, and a drag is a small product M P in
the browser.

Examples
--------
The quadratic Bézier curve's matrix at λ = 1/2 holds the Bernstein values 1/4, 1/2, 1/4:

>>> from course.bezier import BezierCurve
>>> curve_matrix(BezierCurve, 3, [0.5])
array([[0.25, 0.5 , 0.25]])
"""

import numpy as np

__all__ = ["LinearityError", "construction_matrices", "curve_matrices", "curve_matrix",
           "linear_map", "sample_parameters"]


class LinearityError(ValueError):
    """The function of the points is not linear in them (so no matrix M describes it)."""


def _unit_points(n_points, i, dim):
    """n_points rows of zeros except row ``i``, which is (1, 0, ...): the unit point e_i."""
    points = np.zeros((n_points, dim))
    points[i, 0] = 1.0
    return points


def _check_n_points(n_points):
    if isinstance(n_points, bool) or not isinstance(n_points, (int, np.integer)):
        raise TypeError(f"n_points must be an integer, the number of control points; got "
                        f"{type(n_points).__name__}")
    if n_points < 1:
        raise ValueError(f"n_points must be at least 1; got {n_points}")
    return int(n_points)


def linear_map(function, n_points, dim=2, check=True, seed=0):
    """The array M with ``function(P) == M @ P`` for every set of points P.

    Parameters
    ----------
    function : callable
        Takes points of shape ``(n_points, dim)`` and returns an array of shape
        ``s + (dim,)`` (any ``s``); it must be linear in the points, coordinate by coordinate
        (the same map for x, y and z).
    n_points : int
        The number of points n+1.
    dim : int, optional
        The dimension of the points the function is given (2 or 3; default 2).
    check : bool, optional
        If True (the default), compare ``M @ P`` with ``function(P)`` for one set of random
        points and raise :class:`LinearityError` if they differ by more than rounding can
        explain (see Notes).
    seed : int, optional
        The seed of the random points used by the check.

    Returns
    -------
    numpy.ndarray, shape ``s + (n_points,)``
        ``M[..., i]`` is the x coordinate of ``function(e_i)``, the image of unit point i.

    Raises
    ------
    LinearityError
        If ``check`` is on and the function is not linear in the points (a natural spline
        with chord-length parameters, whose λ_i depend on the points, is not).

    Notes
    -----
    Linearity, f(Σ_i P_i e_i) = Σ_i P_i f(e_i), is why the columns are the images of the
    unit points. The check is a test of linearity, not of accuracy: it allows
    ``√ε max_j Σ_i |M_ji| |P_i|`` (about 1.5e-8 of the size of the result). Rounding in a
    well-conditioned evaluation stays orders of magnitude below that (a sum of n+1 terms
    is off by at most ``(n+1) ε`` of the bound, a tridiagonal solve or a power form on a
    span by a modest multiple of it), while a function that is not linear misses by an
    amount comparable to the points themselves. The accuracy of M P is tested against each
    curve kind in ``tests/test_linear_maps.py``.
    """
    n_points = _check_n_points(n_points)
    columns = [np.asarray(function(_unit_points(n_points, i, dim)), dtype=float)[..., 0]
               for i in range(n_points)]
    matrix = np.stack(columns, axis=-1)
    if check:
        points = np.random.default_rng(seed).uniform(-1.0, 1.0, (n_points, dim))
        expected = np.asarray(function(points), dtype=float)
        got = matrix @ points
        scale = np.max(np.abs(matrix) @ np.abs(points), initial=0.0)
        bound = np.sqrt(np.finfo(float).eps) * scale
        if expected.shape != got.shape or not np.all(np.abs(got - expected) <= bound):
            raise LinearityError(
                "function must be linear in the points (f(P) = M P for one matrix M); "
                "M P differs from f(P) by more than rounding for random points")
    return matrix


def sample_parameters(domain, samples):
    """``samples`` evenly spaced parameters over ``domain`` (both ends included)."""
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 2:
        raise ValueError(f"samples must be an integer of at least 2; got {samples!r}")
    lo, hi = (float(v) for v in domain)
    return np.linspace(lo, hi, int(samples))


def curve_matrix(build, n_points, lam, nu=0, dim=2, check=True):
    """The matrix M^(nu) with ``build(P)(lam, nu) == M^(nu) @ P``.

    Parameters
    ----------
    build : callable
        Makes a curve (:class:`course.curve.Curve`) from control points of shape
        ``(n_points, dim)``, every other setting (knots, weights, order, tension) fixed:
        ``BezierCurve``, ``lambda P: BSplineCurve(P, order=3)``, ``catmull_rom``, ...
    n_points : int
        The number of control points.
    lam : array_like
        The parameters λ_j, inside the curve's domain.
    nu : int, optional
        The order of the derivative (0, the default, is the curve; 1 gives M′, 2 gives M″).
    dim : int, optional
        The dimension of the points ``build`` is given (default 2).
    check : bool, optional
        Check linearity on random points (see :func:`linear_map`).

    Returns
    -------
    numpy.ndarray, shape ``(len(lam), n_points)``

    Examples
    --------
    >>> from course.bspline import BSplineCurve
    >>> M = curve_matrix(lambda P: BSplineCurve(P, order=3), 5, [0.0, 1.0])
    >>> M.sum(axis=1)  # the B-spline basis sums to 1 (partition of unity)
    array([1., 1.])
    """
    lam = np.atleast_1d(np.asarray(lam, dtype=float))
    return linear_map(lambda points: build(points)(lam, nu), n_points, dim=dim, check=check)


def curve_matrices(build, n_points, samples=200, nus=(0, 1, 2), dim=2, check=True):
    """The parameters λ_j over the curve's domain and M, M′, M″ there.

    Parameters
    ----------
    build, n_points, dim, check
        As for :func:`curve_matrix`.
    samples : int, optional
        The number of evenly spaced parameters over the domain (default 200).
    nus : sequence of int, optional
        The derivative orders wanted (default M, M′ and M″).

    Returns
    -------
    lam : numpy.ndarray, shape (samples,)
    matrices : dict
        ``matrices[nu]`` has shape ``(samples, n_points)``.

    Notes
    -----
    The domain is read from a curve built on the unit points; it must not depend on the
    points (true of every kind here when its knots are fixed).
    """
    n_points = _check_n_points(n_points)
    domain = build(_unit_points(n_points, 0, dim)).domain
    lam = sample_parameters(domain, samples)
    return lam, {nu: curve_matrix(build, n_points, lam, nu, dim=dim, check=check)
                 for nu in nus}


def construction_matrices(construction, n_points, dim=2, check=True):
    """The matrices of each level of a construction that is linear in the points.

    Parameters
    ----------
    construction : callable
        Takes points ``(n_points, dim)`` and returns a list of arrays of points (one per
        level), e.g. ``lambda P: BezierCurve(P).de_casteljau(0.3)[1]``: de Casteljau's
        levels at λ = 0.3 (eq. 7.13), level r holding n+1-r points.
    n_points : int
        The number of control points.

    Returns
    -------
    list of numpy.ndarray
        ``levels[r]`` has shape ``(points on level r, n_points)``; ``levels[r] @ P`` is that
        level's points.

    Examples
    --------
    >>> from course.bezier import BezierCurve
    >>> levels = construction_matrices(lambda P: BezierCurve(P).de_casteljau(0.5)[1], 3)
    >>> levels[1]  # the midpoints of the two legs of the control polygon
    array([[0.5, 0.5, 0. ],
           [0. , 0.5, 0.5]])
    """
    n_points = _check_n_points(n_points)
    count = len(construction(_unit_points(n_points, 0, dim)))
    return [linear_map(lambda points, r=r: np.asarray(construction(points)[r]), n_points,
                       dim=dim, check=check)
            for r in range(count)]
