"""Bézier pieces of any course curve: the form :mod:`course.intersections` searches.

Beyond the chapter. Every polynomial curve of the course is, span by span, a Bézier curve
(section 7.4) once its power coefficients are rewritten in the Bernstein basis
(eq. 7.12); a NURBS span is a rational Bézier curve, the projection of a polynomial one in
homogeneous coordinates (w x, w y, w). These functions are re-exported by
:mod:`course.intersections`.
"""

import numpy as np

from course._bernstein import bernstein_to_power
from course._curve_checks import check_curve
from course.curve import PiecewiseCurve


def bezier_pieces(curve):
    r"""The curve as Bézier pieces, one per span.

    Parameters
    ----------
    curve : course.curve.Curve
        A polynomial curve: a PiecewiseCurve (natural, Hermite, B-spline, ...), a Bézier
        curve, or any curve that is a polynomial of its ``degree`` on each span.

    Returns
    -------
    breaks : numpy.ndarray, shape (S + 1,)
        The span ends; piece j runs over ``[breaks[j], breaks[j+1]]``.
    control : numpy.ndarray, shape (S, n + 1, dim)
        The Bézier control points of each span, in the local parameter
        u = (λ - λ_j) / (λ_{j+1} - λ_j).

    Raises
    ------
    TypeError
        If the curve is not a polynomial of its degree on its spans.

    Notes
    -----
    The curve answers itself (:meth:`course.curve.Curve.bernstein_form`): a piecewise
    curve converts its power coefficients, a Bézier curve has its points, a NURBS curve
    extracts its pieces, and any other curve is interpolated at n + 1 points per span and
    checked at further points.

    Examples
    --------
    >>> from course.curve import PiecewiseCurve
    >>> parabola = PiecewiseCurve([0, 2], [[[0, 0], [1, 0], [0, 1]]])
    >>> breaks, control = bezier_pieces(parabola)
    >>> control[0].tolist()
    [[0.0, 0.0], [1.0, 0.0], [2.0, 4.0]]
    """
    check_curve(curve)
    control, weights = curve.bernstein_form()
    if weights is not None and np.any(weights != weights[:, :1]):
        raise TypeError(f"curve: a {type(curve).__name__} with unequal weights is rational, "
                        "not a polynomial on each span; use rational_bezier_pieces")
    return np.asarray(curve.breaks), control


def rational_bezier_pieces(curve):
    r"""The curve as rational Bézier pieces, one per span: points and weights.

    Parameters
    ----------
    curve : course.curve.Curve
        Any polynomial curve (as for :func:`bezier_pieces`), or a NURBS curve
        (:class:`course.nurbs.NURBSCurve`, :class:`course.nurbs.RationalBezierCurve`).

    Returns
    -------
    breaks : numpy.ndarray, shape (S + 1,)
    control : numpy.ndarray, shape (S, n + 1, dim)
        The Bézier points of each span, in the local parameter u in [0, 1].
    weights : numpy.ndarray, shape (S, n + 1), or None
        Their weights (positive); None for a polynomial curve (all weights 1).

    Notes
    -----
    A NURBS span is the projection of a polynomial span in homogeneous coordinates
    (w x, w y, w): its Bézier extraction (:func:`course.bspline_algorithms.extract_bezier`)
    gives the points w_i P_i and weights w_i of a rational Bézier piece. With positive
    weights the piece lies in the convex hull of its points P_i, and its tangent in the
    cone of its polygon legs, which is all the search below needs.

    Examples
    --------
    >>> from course.nurbs import circle
    >>> breaks, control, weights = rational_bezier_pieces(circle([0, 0], 1.0))
    >>> control.shape, weights.shape
    ((4, 3, 2), (4, 3))
    """
    check_curve(curve)
    control, weights = curve.bernstein_form()
    return np.asarray(curve.breaks), control, weights


def piecewise_from_bezier(pieces, breaks=None):
    r"""Join Bézier pieces into one piecewise curve: the inverse of :func:`bezier_pieces`.

    Parameters
    ----------
    pieces : sequence of array_like, each shape (n + 1, dim)
        The control points of each piece, all of one degree n and dimension.
    breaks : array_like, optional
        The span ends, one more than there are pieces; default 0, 1, 2, ..., so that each
        piece keeps its own parameter (piece j runs over [j, j+1] with u = λ - j).

    Returns
    -------
    course.curve.PiecewiseCurve
        Whatever the pieces do at their joins (a gap, a corner, a smooth join) the curve
        does at its breaks, so :func:`course.geometry.join_continuity` classifies them.

    Examples
    --------
    >>> chain = piecewise_from_bezier([[[0, 0], [1, 1], [2, 0]], [[2, 0], [3, -1], [4, 0]]])
    >>> chain.breaks.tolist(), chain(1.5).tolist()
    ([0.0, 1.0, 2.0], [3.0, -0.5])
    """
    from course._validation import as_points

    control = [as_points(p, "pieces", min_points=2) for p in pieces]
    if not control:
        raise ValueError("pieces must hold at least one Bézier piece")
    if len({c.shape for c in control}) != 1:
        raise ValueError("pieces must all have the same degree and dimension; got shapes "
                         f"{sorted({c.shape for c in control})}")
    control = np.array(control)
    n = control.shape[1] - 1
    breaks = np.arange(len(control) + 1, dtype=float) if breaks is None else \
        np.asarray(breaks, dtype=float)
    if breaks.shape != (len(control) + 1,):
        raise ValueError(f"breaks must have one more entry than there are pieces "
                         f"({len(control) + 1}); got shape {breaks.shape}")
    power = bernstein_to_power(n) @ control  # in u, on [0, 1]
    h = np.diff(breaks)[:, None] ** np.arange(n + 1)
    return PiecewiseCurve(breaks, power / h[:, :, None])
