"""Knot vectors of B-splines and NURBS (section 7.5.1): checked once, here.

Used by :mod:`course.bspline`, :mod:`course.bspline_algorithms`, :mod:`course.nurbs` and
:mod:`course.fitting`, so that every knot vector of the course is refused for the same
reasons in the same words.
"""

import numpy as np

from course._validation import as_float_array, as_int, check_finite

#: The knot-vector kinds that :func:`course.bspline.knot_vector` builds.
KINDS = ("uniform", "open-uniform")

#: The rule on the order, as the messages state it.
ORDER_RULE = "order d = degree + 1, 2 <= d <= n+1"


def check_order(order, n_points, minimum=2):
    """Return ``order`` as an int with ``minimum <= d <= n+1`` (eq. 7.16), or raise."""
    order = as_int(order, "order", minimum=minimum, rule=ORDER_RULE)
    if order > n_points:
        raise ValueError(
            f"order d={order} needs at least {order} control points (2 <= d <= n+1); "
            f"got n+1={n_points}"
        )
    return order


def check_knot_sequence(knots, name):
    """Return an explicit knot vector as a 1-D float array: numeric, finite, non-decreasing."""
    array = as_float_array(knots, name)
    if array.ndim != 1:
        raise ValueError(
            f"{name} must be a 1-D sequence of knots λ_0 <= λ_1 <= ...; got shape {array.shape}"
        )
    check_finite(array, name)
    drops = np.flatnonzero(np.diff(array) < 0)
    if drops.size:
        k = int(drops[0])
        raise ValueError(
            f"{name} must be non-decreasing (λ_i <= λ_{{i+1}}, section 7.5.1); "
            f"got λ_{k} = {array[k]:g} > λ_{k + 1} = {array[k + 1]:g}"
        )
    return array


def resolve_knots(knots, n_points, order, name="knots"):
    """Return the knot vector of a curve: built from a kind string, or checked if explicit."""
    if isinstance(knots, str):
        if knots == "uniform":
            return np.arange(n_points + order, dtype=np.float64)
        if knots == "open-uniform":
            last = n_points - order + 1
            return np.concatenate(
                [np.zeros(order), np.arange(1.0, last), np.full(order, float(last))]
            )
        raise ValueError(
            f"{name} must be one of {', '.join(map(repr, KINDS))} or an explicit non-decreasing "
            f"sequence of n+1+d knots; got {knots!r}"
        )
    array = check_knot_sequence(knots, name)
    if array.size != n_points + order:
        raise ValueError(
            f"{name}: a B-spline of order d with n+1 control points needs n+1+d knots; order "
            f"d={order} with n+1={n_points} control points needs {n_points + order}, "
            f"got {array.size}"
        )
    if array[order - 1] == array[n_points]:
        raise ValueError(
            f"{name} give a domain of zero width: λ_{{d-1}} = λ_{{n+1}} = {array[n_points]:g}; "
            "a B-spline needs λ_{d-1} < λ_{n+1} (at least one non-empty knot span)"
        )
    return array.copy()


def domain_of(order, knots):
    """Return the domain ``(λ_{d-1}, λ_{n+1})`` of a spline of this order on these knots."""
    return float(knots[order - 1]), float(knots[len(knots) - order])
