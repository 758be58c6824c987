"""Input checks at the public boundary.

Every public function of the course checks its arguments here, so that a student gets a
``ValueError`` or ``TypeError`` that names the argument and the rule in the chapter's
terms, never an ``IndexError`` from deep inside NumPy or a silent NaN.
"""

import numbers

import numpy as np

#: Relative slack for "inside the domain": parameters this close to an end are clipped,
#: not refused, so that ``np.linspace`` round-off never raises.
DOMAIN_SLACK = 1e-12


def as_float_array(value, name):
    """Return ``value`` as a float64 array, or raise TypeError if it is not numeric."""
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be numeric, got the string {value!r}")
    if value is None:
        raise TypeError(f"{name} must be numeric, got None")
    try:
        array = np.asarray(value)
    except (ValueError, TypeError) as exc:  # ragged nested lists
        raise ValueError(f"{name} must be a rectangular array of numbers ({exc})") from None
    if array.dtype == object:
        try:
            array = array.astype(float)
        except (TypeError, ValueError):
            raise TypeError(
                f"{name} must be numeric (numbers, not {type(value).__name__} of objects); "
                "for SymPy values call float() first"
            ) from None
    if array.dtype.kind == "c":
        raise TypeError(f"{name} must be real, got complex numbers")
    if array.dtype.kind not in "biuf":
        raise TypeError(f"{name} must be numeric, got an array of dtype {array.dtype}")
    return array.astype(np.float64, copy=False)


def check_finite(array, name):
    """Raise ValueError if ``array`` holds NaN or an infinity."""
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite: found NaN or infinite values")
    return array


def as_points(points, name="points", min_points=1, dims=(2, 3), rule=None):
    """Check a point array: rows are points, shape ``(n+1, dim)`` with ``dim`` in ``dims``.

    Parameters
    ----------
    points : array_like
        The control (or data) points P_0 ... P_n as rows.
    name : str
        The argument's name, for the error message.
    min_points : int
        The fewest points the construction needs.
    dims : tuple of int
        The allowed dimensions.
    rule : str, optional
        The chapter's reason for ``min_points``, quoted in the error message.

    Returns
    -------
    numpy.ndarray
        A C-contiguous float64 copy of shape ``(n+1, dim)``.
    """
    array = as_float_array(points, name)
    if array.ndim != 2:
        raise ValueError(
            f"{name} must be a 2-D array with one point per row, shape (n+1, dim) with dim in "
            f"{dims}; got shape {array.shape}"
        )
    if array.shape[1] not in dims:
        raise ValueError(
            f"{name} must have {' or '.join(map(str, dims))} coordinates per point (one point "
            f"per row); got shape {array.shape}"
        )
    if array.shape[0] < min_points:
        why = f" ({rule})" if rule else ""
        raise ValueError(
            f"{name} needs at least {min_points} points{why}; got {array.shape[0]}"
        )
    check_finite(array, name)
    return np.ascontiguousarray(array, dtype=np.float64).copy()


def as_int(value, name, minimum=None, maximum=None, rule=None):
    """Return ``value`` as an int, refusing bools, floats with a fraction and non-numbers."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        if (isinstance(value, numbers.Real) and not isinstance(value, bool)
                and float(value).is_integer()):
            value = int(value)
        else:
            raise TypeError(f"{name} must be an integer, got {value!r}")
    value = int(value)
    why = f" ({rule})" if rule else ""
    if minimum is not None and value < minimum:
        raise ValueError(f"{name} must be at least {minimum}{why}; got {value}")
    if maximum is not None and value > maximum:
        raise ValueError(f"{name} must be at most {maximum}{why}; got {value}")
    return value


def as_parameters(values, domain, name="lam"):
    """Check curve parameters against a closed domain ``[lo, hi]``.

    Values outside the domain by no more than round-off (``DOMAIN_SLACK`` of its width)
    are clipped onto it; anything further out is refused.

    Returns
    -------
    flat : numpy.ndarray
        The parameters as a 1-D float64 array.
    shape : tuple
        The input's shape, ``()`` for a scalar, to shape the result with.
    """
    array = as_float_array(values, name)
    flat = array.reshape(-1)
    if not flat.size:
        return flat, array.shape
    # min and max carry NaN and infinities, so two passes check everything.
    smallest, largest = flat.min(), flat.max()
    if not (np.isfinite(smallest) and np.isfinite(largest)):
        raise ValueError(f"{name} must be finite: found NaN or infinite values")
    lo, hi = float(domain[0]), float(domain[1])
    slack = DOMAIN_SLACK * max(hi - lo, 1.0)
    if smallest < lo - slack or largest > hi + slack:
        bad = flat[(flat < lo - slack) | (flat > hi + slack)][0]
        raise ValueError(
            f"{name} must lie in the curve's domain [{lo:g}, {hi:g}]; got {bad:g}"
        )
    if smallest < lo or largest > hi:
        flat = np.clip(flat, lo, hi)
    return flat, array.shape


def as_single_number(value, name, why="one number"):
    """Check that ``value`` is one finite real number; return it as a float.

    The rule of every check here: a value that is not a number at all is a ``TypeError``;
    a number that breaks a rule (an array where one number is due, NaN, an infinity) is a
    ``ValueError``.

    Parameters
    ----------
    value : number
    name : str
        The argument's name, for the messages.
    why : str
        What the one number is, said in the message.
    """
    array = as_float_array(value, name)
    if array.ndim != 0:
        raise ValueError(f"{name} must be a single number ({why}); got an array of shape "
                         f"{array.shape}")
    number = float(array)
    if not np.isfinite(number):
        raise ValueError(f"{name} must be finite ({why}); got {number}")
    return number


def as_positive_number(value, name, why="a length"):
    """One finite number > 0 as a float (a radius, a semi-axis); errors as in
    :func:`as_single_number`."""
    number = as_single_number(value, name, why)
    if not number > 0:
        raise ValueError(f"{name} must be a single positive finite number ({why}); got "
                         f"{number:g}")
    return number


def as_single_parameter(value, domain, name="lam", why="one construction at a time"):
    """Check one parameter in the closed ``domain``; return it as a float.

    Errors as in :func:`as_single_number`; a parameter outside the domain by more than
    round-off is a ``ValueError`` too.

    Parameters
    ----------
    value : number
    domain : tuple of float
        ``(lo, hi)``; round-off outside it is clipped as in :func:`as_parameters`.
    name : str
        The argument's name, for the messages.
    why : str
        Why one number is needed, said in the message (de Casteljau's and de Boor's
        constructions take one λ).
    """
    array = as_float_array(value, name)
    if array.ndim != 0:
        raise ValueError(f"{name} must be a single number in [{float(domain[0]):g}, "
                         f"{float(domain[1]):g}] ({why}); got an array of shape {array.shape}")
    flat, _ = as_parameters(array, domain, name)
    return float(flat[0])


def shape_result(values, shape):
    """Shape an evaluator's ``(m, dim)`` result for parameters of ``shape``.

    A scalar parameter gives ``(dim,)``; an array of shape ``s`` gives ``s + (dim,)``.
    """
    return values.reshape(tuple(shape) + values.shape[1:])
