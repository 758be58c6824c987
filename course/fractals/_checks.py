"""Argument checks shared by the fractal generators: depths, seeds, ranges, the memory budget.

Every generator computes the size of what it would build *before* building it and refuses a
request above the memory budget (``course.fractals.MEMORY_BUDGET`` bytes, or the call's
``max_bytes``), so that ``koch_curve(20)`` raises at once instead of exhausting the machine.
"""

import math
import numbers

import numpy as np

from course._validation import as_float_array, as_int, check_finite

#: Exponents above this are not expanded into Python integers when a size is reported
#: (4**10**9 would itself take a long time to compute); the size is then written as a power.
_LARGEST_EXPANDED_EXPONENT = 4096


def human_bytes(n_bytes):
    """Format a byte count as ``"512.0 MiB"``; huge counts as a power of ten."""
    if n_bytes == math.inf:
        return "over 10**1000 bytes"
    for unit, size in (("TiB", 2**40), ("GiB", 2**30), ("MiB", 2**20), ("KiB", 2**10)):
        if n_bytes >= size:
            value = n_bytes / size
            if value >= 1e6:
                return f"about 10**{int(math.log10(n_bytes))} bytes"
            return f"{value:.1f} {unit}"
    return f"{int(n_bytes)} bytes"


def power(base, exponent):
    """``base**exponent`` as an int, or ``math.inf`` when the exponent is absurdly large."""
    if exponent > _LARGEST_EXPANDED_EXPONENT:
        return math.inf
    return base**exponent


#: Default memory budget of every generator, in bytes (512 MiB); set it through
#: ``course.fractals.MEMORY_BUDGET`` (the package's attribute reads and writes this one).
MEMORY_BUDGET = 512 * 2**20


def count_text(count, formula):
    """``"65,537 points"``-style text for a size report; ``formula`` when ``count`` is inf."""
    if count == math.inf:
        return formula
    return f"{count:,}"


def check_budget(call, produces, n_bytes, max_bytes):
    """Raise ValueError when ``n_bytes`` (the working memory a call needs) exceeds the budget.

    Parameters
    ----------
    call : str
        The call as the user wrote it, e.g. ``"koch_curve(depth=20)"``.
    produces : str
        What it would produce, e.g. ``"1,099,511,627,777 points"``.
    n_bytes : int or float
        Estimated bytes of the result and its temporaries.
    max_bytes : int or None
        The call's budget; None means ``course.fractals.MEMORY_BUDGET``.
    """
    limit = MEMORY_BUDGET if max_bytes is None else max_bytes
    limit = as_int(limit, "max_bytes", minimum=1)
    if n_bytes > limit:
        raise ValueError(
            f"{call} would produce {produces} and needs {human_bytes(n_bytes)}, more than "
            f"the memory budget of {human_bytes(limit)}; ask for less, or raise max_bytes "
            f"(default course.fractals.MEMORY_BUDGET)"
        )


def as_depth(depth, name="depth"):
    """A recursion depth: a non-negative integer (depth 0 is the initiator itself)."""
    return as_int(depth, name, minimum=0, rule="the construction starts at depth 0")


def as_real(value, name, low=None, high=None, low_open=False, high_open=False, rule=None):
    """A finite real number inside an interval; the message names the argument and the rule."""
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, np.floating, np.integer)):
        if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "biuf":
            value = value.item()
        else:
            raise TypeError(f"{name} must be a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    why = f" ({rule})" if rule else ""
    if low is not None and (value < low or (low_open and value == low)):
        sign = ">" if low_open else ">="
        raise ValueError(f"{name} must be {sign} {low:g}{why}; got {value:g}")
    if high is not None and (value > high or (high_open and value == high)):
        sign = "<" if high_open else "<="
        raise ValueError(f"{name} must be {sign} {high:g}{why}; got {value:g}")
    return value


def as_roughness(roughness):
    """Roughness r in (0, 1]: each level's random displacement is r times the previous one."""
    return as_real(
        roughness, "roughness", low=0.0, high=1.0, low_open=True,
        rule="the displacement shrinks by the factor roughness at every level, 0 < r <= 1",
    )


def as_generator(seed):
    """``numpy.random.default_rng(seed)`` with errors that name ``seed``.

    ``seed`` may be None (fresh entropy), a non-negative integer, a ``SeedSequence`` or a
    ``Generator`` (used as it is).
    """
    if isinstance(seed, np.random.Generator):
        return seed
    if seed is not None and not isinstance(seed, (numbers.Integral, np.random.SeedSequence)):
        raise TypeError(
            f"seed must be None, a non-negative integer or a numpy.random.Generator, got {seed!r}"
        )
    if isinstance(seed, bool):
        raise TypeError(f"seed must be an integer, not the bool {seed!r}")
    if isinstance(seed, numbers.Integral) and seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed}")
    return np.random.default_rng(seed)


def as_interval(value, name):
    """A window side ``(low, high)`` with finite ``low < high``."""
    array = as_float_array(value, name)
    if array.shape != (2,):
        raise ValueError(f"{name} must be a pair (low, high), got shape {array.shape}")
    check_finite(array, name)
    if not array[0] < array[1]:
        raise ValueError(f"{name} must satisfy low < high, got ({array[0]:g}, {array[1]:g})")
    return float(array[0]), float(array[1])


def as_point2(value, name):
    """One point of the plane, ``(x, y)``, finite."""
    array = as_float_array(value, name)
    if array.shape != (2,):
        raise ValueError(f"{name} must be one point (x, y), got shape {array.shape}")
    check_finite(array, name)
    return array.copy()
