"""Tolerant comparisons of a student's answer with the reference, and the hints they give.

Every comparison returns ``None`` when the answer is right and otherwise a short hint
that says *what* is wrong without handing over the answer: a wrong shape, which entry of a
matrix is off, a transposed matrix, a sign error, a polynomial of the wrong degree. With
``reveal=True`` (used for function exercises, where the hint quotes one input) the hint
also shows the expected value.

Numbers compare with a relative and an absolute tolerance; NaN and infinities (NumPy's,
Python's, SymPy's ``nan``, ``zoo``, ``oo``) never match a finite reference, since every
comparison with NaN is false and "the difference is not above the tolerance" would
accept it. SymPy answers compare by
simplifying the difference, after renaming the student's symbols to the course's: a
student who writes ``sympy.Symbol('lambda', real=True)`` or ``Symbol('λ')`` means the
chapter's λ, which in the course is ``sympy.Symbol('lambda')`` without assumptions.
"""

import cmath
import numbers
import random
import unicodedata

import numpy as np

from course.grading.sandbox import Opaque

__all__ = [
    "RTOL",
    "ATOL",
    "compare_arrays",
    "compare_choice",
    "compare_expressions",
    "compare_numbers",
    "compare_values",
    "describe",
]

#: Default relative tolerance for numbers.
RTOL = 1e-9
#: Default absolute tolerance for numbers.
ATOL = 1e-12

#: Names a student may use for the chapter's symbols (compared case-sensitively).
SYMBOL_ALIASES = {
    "lambda": {"lambda", "lam", "λ", "l"},
    "gamma": {"gamma", "gam", "γ", "g"},
}


def describe(value, limit=160):
    """Return a short text for a value, for hints: arrays rounded, long text cut."""
    if isinstance(value, np.ndarray) and value.dtype.kind in "biufc":
        text = np.array2string(value, precision=6, separator=", ", threshold=24,
                               suppress_small=True)
        text = " ".join(text.split())
    elif isinstance(value, float):
        text = f"{value:.10g}"
        if text.lstrip("-").isdigit():
            text += ".0"
    elif isinstance(value, Opaque):
        text = f"a {value.type_name} object"
    else:
        text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _type_name(value):
    return type(value).__name__ if not isinstance(value, Opaque) else value.type_name


def _is_sympy(value):
    import sys

    sympy = sys.modules.get("sympy")
    return sympy is not None and isinstance(value, (sympy.Basic, sympy.MatrixBase))


def _is_number(value):
    return isinstance(value, numbers.Number) and not isinstance(value, bool)


def _not_finite_sympy(expr):
    """True when a SymPy object holds NaN or an infinity (``nan``, ``zoo``, ``oo``, ``-oo``)."""
    import sympy

    return bool(expr.has(sympy.S.NaN, sympy.S.ComplexInfinity, sympy.S.Infinity,
                         sympy.S.NegativeInfinity))


def _sympy_number(value):
    """A Python or NumPy number as a SymPy number (floats as the rational they round to)."""
    import sympy

    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, numbers.Integral):
        return sympy.Integer(int(value))
    if isinstance(value, numbers.Rational):
        return sympy.Rational(value.numerator, value.denominator)
    if isinstance(value, numbers.Real):
        return sympy.nsimplify(float(value))
    value = complex(value)
    return sympy.nsimplify(value.real) + sympy.I * sympy.nsimplify(value.imag)


def _as_expr(value):
    import sympy

    return value if isinstance(value, sympy.Basic) else _sympy_number(value)


def compare_values(expected, got, *, rtol=RTOL, atol=ATOL, reveal=False, symbols=None):
    """Compare any answer with the reference by the reference's kind.

    Dispatches to :func:`compare_expressions` (a SymPy reference that is not a plain
    number), :func:`compare_arrays` (an array, a list of numbers, a numeric SymPy
    matrix), :func:`compare_numbers`, string equality, or element by element for tuples
    and dicts.

    Returns
    -------
    str or None
        ``None`` if ``got`` matches, else a hint.
    """
    if isinstance(got, Opaque):
        return f"expected {_kind_of(expected)}, got {describe(got)}"
    if _is_sympy(expected):
        if _symbolic(expected) or _is_sympy(got) or isinstance(got, str):
            return compare_expressions(expected, got, reveal=reveal, symbols=symbols)
        expected = _sympy_to_numeric(expected)
    if isinstance(expected, (np.ndarray, list)) and not _is_ragged(expected):
        return compare_arrays(expected, got, rtol=rtol, atol=atol, reveal=reveal)
    if _is_number(expected) or isinstance(expected, np.generic):
        return compare_numbers(expected, got, rtol=rtol, atol=atol, reveal=reveal)
    if isinstance(expected, str):
        if not isinstance(got, str):
            return f"expected text, got {_type_name(got)}"
        if got.strip() == expected.strip():
            return None
        return f"expected {expected!r}, got {got!r}" if reveal else f"{got!r} is not right"
    if isinstance(expected, bool) or expected is None:
        if got is expected or (isinstance(got, (bool, np.bool_)) and bool(got) == expected):
            return None
        return f"expected {expected!r}, got {describe(got)}" if reveal else (
            f"{describe(got)} is not right")
    if isinstance(expected, (tuple, list)):
        return _compare_sequences(expected, got, rtol, atol, reveal, symbols)
    if isinstance(expected, dict):
        return _compare_dicts(expected, got, rtol, atol, reveal, symbols)
    return None if expected == got else f"{describe(got)} is not right"


def _kind_of(expected):
    if isinstance(expected, (np.ndarray, list)):
        return f"an array of shape {np.shape(expected)}"
    if _is_number(expected):
        return "a number"
    if _is_sympy(expected):
        return "a SymPy expression"
    return f"a {type(expected).__name__}"


def _is_ragged(value):
    try:
        array = np.asarray(value)
    except ValueError:
        return True
    return array.dtype == object


def _symbolic(expr):
    import sympy

    if isinstance(expr, sympy.MatrixBase):
        return bool(expr.free_symbols)
    return not expr.is_number


def _sympy_to_numeric(expr):
    import sympy

    if isinstance(expr, sympy.MatrixBase):
        return np.array(expr.tolist(), dtype=float)
    return complex(expr) if not expr.is_real else float(expr)


def _compare_sequences(expected, got, rtol, atol, reveal, symbols):
    if not isinstance(got, (tuple, list)):
        return f"expected a {type(expected).__name__} of {len(expected)} items, " \
               f"got {_type_name(got)}"
    if len(got) != len(expected):
        return f"expected {len(expected)} items, got {len(got)}"
    for index, (e, g) in enumerate(zip(expected, got)):
        hint = compare_values(e, g, rtol=rtol, atol=atol, reveal=reveal, symbols=symbols)
        if hint:
            return f"item {index}: {hint}"
    return None


def _compare_dicts(expected, got, rtol, atol, reveal, symbols):
    if not isinstance(got, dict):
        return f"expected a dict, got {_type_name(got)}"
    missing = [k for k in expected if k not in got]
    if missing:
        return "missing: " + ", ".join(map(repr, missing))
    extra = [k for k in got if k not in expected]
    if extra:
        return "unexpected keys: " + ", ".join(map(repr, extra))
    for key in expected:
        hint = compare_values(expected[key], got[key], rtol=rtol, atol=atol, reveal=reveal,
                              symbols=symbols)
        if hint:
            return f"{key!r}: {hint}"
    return None


# --------------------------------------------------------------------------- numbers


def compare_numbers(expected, got, *, rtol=RTOL, atol=ATOL, reveal=False):
    """Compare two numbers with a tolerance; booleans and text are not numbers."""
    if _is_sympy(got):
        if not got.is_number:
            return "expected a number, got an expression with symbols " + \
                ", ".join(sorted(map(str, got.free_symbols)))
        got = complex(got) if not got.is_real else float(got)
    if isinstance(got, np.ndarray) and got.size == 1:
        got = got.item()
    if isinstance(got, np.generic):
        got = got.item()
    if not _is_number(got):
        return f"expected a number, got {_type_name(got)}"
    if np.isnan(complex(got).real) or np.isnan(complex(got).imag):
        return "your answer is NaN"
    if not cmath.isfinite(complex(got)) and cmath.isfinite(complex(expected)):
        return "your answer is infinite"
    if abs(got - expected) <= atol + rtol * abs(expected):
        return None
    if expected != 0 and abs(got + expected) <= atol + rtol * abs(expected):
        return "off by a sign"
    if reveal:
        return f"got {describe(got)}, expected {describe(expected)}"
    return f"{describe(got)} is not right"


# --------------------------------------------------------------------------- arrays


def compare_arrays(expected, got, *, rtol=RTOL, atol=ATOL, reveal=False):
    """Compare arrays entry by entry: shape first, then which entry is off.

    Without ``reveal`` the hint names the first wrong entry (and how many are wrong) but
    not its value; it also recognises a transposed matrix and a sign error.
    """
    expected = np.asarray(expected)
    if _is_sympy(got):
        import sympy

        if isinstance(got, sympy.MatrixBase):
            if got.free_symbols:
                return "expected numbers, got a matrix with symbols " + \
                    ", ".join(sorted(map(str, got.free_symbols)))
            got = np.array(got.tolist(), dtype=complex if expected.dtype.kind == "c"
                           else float)
        else:
            return f"expected an array of shape {expected.shape}, got a SymPy expression"
    if isinstance(got, (str, dict, set, Opaque)) or got is None:
        return f"expected an array of shape {expected.shape}, got {_type_name(got)}"
    try:
        array = np.asarray(got, dtype=complex if expected.dtype.kind == "c" else float)
    except (TypeError, ValueError):
        return f"expected an array of numbers with shape {expected.shape}, " \
               f"got {_type_name(got)} that is not one"
    if array.shape != expected.shape:
        return f"wrong shape: expected {expected.shape}, got {array.shape}"
    if np.isnan(array).any() and not np.isnan(expected).any():
        index = tuple(int(i) for i in np.argwhere(np.isnan(array))[0])
        return f"entry {_index(index)} is NaN"
    infinite = ~np.isfinite(array) & np.isfinite(expected)
    if infinite.any():
        index = tuple(int(i) for i in np.argwhere(infinite)[0])
        return f"entry {_index(index)} is {'NaN' if np.isnan(array[index]) else 'infinite'}"
    close = np.isclose(array, expected, rtol=rtol, atol=atol, equal_nan=True)
    if close.all():
        return None
    if expected.ndim == 2 and expected.shape[0] == expected.shape[1] and np.allclose(
            array.T, expected, rtol=rtol, atol=atol):
        return "your matrix is the transpose of the expected one"
    if np.allclose(-array, expected, rtol=rtol, atol=atol) and np.abs(expected).max() > 0:
        return "off by a sign"
    wrong = np.argwhere(~close)
    index = tuple(int(i) for i in wrong[0])
    others = len(wrong) - 1
    more = f" (and {others} other {'entry' if others == 1 else 'entries'})" if others else ""
    if reveal:
        if array.ndim == 0:
            return f"got {describe(array.item())}, expected {describe(expected.item())}"
        text = f"got {describe(array)}, expected {describe(expected)}"
        return text + (f": entry {_index(index)} is off{more}" if array.size > 6 else "")
    if array.ndim == 0:
        return f"{describe(array.item())} is not right"
    return f"entry {_index(index)} is off{more}"


def _index(index):
    return "[" + ", ".join(map(str, index)) + "]"


# --------------------------------------------------------------------------- SymPy


def _rename_symbols(got, expected, symbols):
    """Map the student's symbols onto the reference's by name (ignoring assumptions)."""
    import sympy

    targets = {s.name: s for s in expected.free_symbols}
    for s in symbols or ():
        targets.setdefault(s.name, s)
    mapping = {}
    for s in got.free_symbols:
        if not isinstance(s, sympy.Symbol):
            continue
        for name, target in targets.items():
            if s.name in SYMBOL_ALIASES.get(name, {name}) and s != target:
                mapping[s] = target
    return got.xreplace(mapping) if mapping else got


def is_zero(expr, probes=7):
    """Decide whether a SymPy expression is identically zero.

    Tries exact simplification (``expand``, ``cancel``, ``simplify``) and then, for
    expressions SymPy cannot settle, evaluates at random points: an expression that
    vanishes at several random points to 1e-9 is taken to be zero. An expression that
    holds NaN or an infinity, or is not finite at a point, is never zero.
    """
    import sympy

    expr = _as_expr(expr)
    if _not_finite_sympy(expr):
        return False
    if expr == 0:
        return True
    for method in (sympy.expand, sympy.cancel, sympy.simplify):
        try:
            if method(expr) == 0:
                return True
        except Exception:  # SymPy may fail on exotic input; fall back to sampling
            pass
    symbols = sorted(expr.free_symbols, key=str)
    rng = random.Random(20240917)
    for _ in range(probes):
        point = {s: sympy.Rational(rng.randint(-97, 97), rng.randint(1, 31)) for s in symbols}
        try:
            value = complex(expr.xreplace(point).evalf(30))
        except (TypeError, ValueError, ZeroDivisionError):
            return False
        if not cmath.isfinite(value) or abs(value) > 1e-9:
            return False
    return True


def compare_expressions(expected, got, *, reveal=False, symbols=None):
    """Compare SymPy expressions (or matrices of them) by simplifying the difference.

    The student's symbols are renamed onto the reference's first (``Symbol('lambda',
    real=True)``, ``Symbol('λ')`` and ``Symbol('lam')`` all mean λ). Hints: another symbol
    used, a wrong matrix shape, which entry is off, a sign error, a wrong degree.
    """
    import sympy

    if isinstance(got, str):
        return "expected a SymPy expression, not text: build it from " \
               "lam = sympy.Symbol('lambda')"
    if isinstance(got, np.ndarray) or (isinstance(got, list) and isinstance(
            expected, sympy.MatrixBase)):
        try:
            got = sympy.Matrix(got.tolist() if isinstance(got, np.ndarray) else got)
        except (TypeError, ValueError):
            return f"expected a SymPy matrix, got {_type_name(got)}"
    if _is_number(got) or isinstance(got, np.number):
        try:
            got = _sympy_number(got)
        except (TypeError, ValueError, OverflowError):
            return "your answer is not a finite number"
    if not _is_sympy(got):
        return f"expected a SymPy expression, got {_type_name(got)}"
    if _not_finite_sympy(got) and not _not_finite_sympy(expected):
        return "your answer holds NaN or an infinity (nan, zoo, oo)"
    got = _rename_symbols(got, expected, symbols)
    extra = {s for s in got.free_symbols if s not in expected.free_symbols}
    if extra:
        names = ", ".join(sorted(str(s) for s in extra))
        advice = "; write it in λ = sympy.Symbol('lambda')" if any(
            s.name == "lambda" for s in expected.free_symbols) else ""
        return f"your answer uses {names}, which the answer does not{advice}"
    if isinstance(expected, sympy.MatrixBase):
        if not isinstance(got, sympy.MatrixBase):
            return f"expected a {expected.shape[0]}x{expected.shape[1]} matrix, " \
                   "got a single expression"
        if got.shape != expected.shape:
            return f"wrong shape: expected {expected.shape}, got {got.shape}"
        wrong = [(i, j) for i in range(expected.rows) for j in range(expected.cols)
                 if not is_zero(_as_expr(expected[i, j] - got[i, j]))]
        if not wrong:
            return None
        if expected.rows == expected.cols and all(
                is_zero(expected[i, j] - got[j, i]) for i in range(expected.rows)
                for j in range(expected.cols)):
            return "your matrix is the transpose of the expected one"
        if all(is_zero(expected[i, j] + got[i, j]) for i, j in wrong) and len(wrong) == \
                expected.rows * expected.cols:
            return "off by a sign"
        others = len(wrong) - 1
        more = f" (and {others} other {'entry' if others == 1 else 'entries'})" if others \
            else ""
        i, j = wrong[0]
        if reveal:
            return f"entry [{i}, {j}] is {got[i, j]}, expected {expected[i, j]}{more}"
        return f"entry [{i}, {j}] is off{more}"
    if isinstance(got, sympy.MatrixBase):
        return "expected a single expression, got a matrix"
    difference = _as_expr(expected - got)
    if is_zero(difference):
        return None
    if is_zero(_as_expr(expected + got)):
        return "off by a sign"
    if reveal:
        return f"got {got}, expected {expected}"
    return _expression_hint(expected, got)


def _expression_hint(expected, got):
    import sympy

    variables = sorted(expected.free_symbols, key=str)
    if len(variables) == 1:
        x = variables[0]
        try:
            e_degree = sympy.Poly(expected, x).degree()
            g_degree = sympy.Poly(got, x).degree()
        except sympy.PolynomialError:
            e_degree = g_degree = None
        if e_degree is not None and e_degree != g_degree:
            return f"your expression has degree {g_degree} in {x}; " \
                   f"this one should have degree {e_degree}"
        for point in (0, 1, sympy.Rational(1, 2)):
            try:
                if not is_zero(_as_expr((expected - got).subs(x, point))):
                    return f"your expression differs from the expected one at {x} = {point}"
            except (TypeError, ValueError):
                break
    return "your expression differs from the expected one"


# --------------------------------------------------------------------------- choices


def _normalise(text):
    """Fold what an answer's spelling may vary in: case, accents, spaces, - and _.

    ``"Bezier curve"``, ``"BÉZIER CURVE"`` and ``"bézier_curve"`` all fold to
    ``"bezier curve"``; a Greek letter such as λ is kept.
    """
    decomposed = unicodedata.normalize("NFKD", str(text))
    plain = "".join(ch for ch in decomposed if not unicodedata.combining(ch))
    return " ".join(plain.replace("_", " ").replace("-", " ").split()).casefold()


def compare_choice(expected, got, options=None, *, wrong_hint=None):
    """Compare a multiple-choice or classification answer.

    ``expected`` is one option, a set of options (choose all that apply) or a dict that
    classifies several things (``{"natural spline": "interpolating", ...}``). Case,
    accents, spaces, hyphens and underscores do not matter (``"Bezier curve"`` is
    ``"Bézier curve"``). The hint names an answer that is not
    one of the options, and for a classification says how many entries are wrong without
    saying which (with two classes, naming them would give the answer away).
    """
    if isinstance(expected, dict):
        if not isinstance(got, dict):
            return f"expected a dict that classifies {len(expected)} items, " \
                   f"got {_type_name(got)}"
        got_norm = {_normalise(k): v for k, v in got.items()}
        missing = [k for k in expected if _normalise(k) not in got_norm]
        if missing:
            return "not classified: " + ", ".join(map(repr, missing))
        for key in expected:
            hint = _option_hint(got_norm[_normalise(key)], options)
            if hint:
                return f"{key!r}: {hint}"
        wrong = sum(_normalise(got_norm[_normalise(k)]) != _normalise(v)
                    for k, v in expected.items())
        if not wrong:
            return None
        return f"{wrong} of {len(expected)} classifications are wrong" + (
            f"; {wrong_hint}" if wrong_hint else "")
    if isinstance(expected, (set, frozenset)):
        if isinstance(got, str):
            got = {got}
        if not isinstance(got, (set, frozenset, list, tuple)):
            return f"expected a set of options, got {_type_name(got)}"
        for choice in got:
            hint = _option_hint(choice, options)
            if hint:
                return hint
        want = {_normalise(x) for x in expected}
        have = {_normalise(x) for x in got}
        if want == have:
            return None
        wrong = len(have - want)
        missed = len(want - have)
        parts = []
        if wrong:
            parts.append(f"{wrong} of your choices {'is' if wrong == 1 else 'are'} wrong")
        if missed:
            parts.append(f"{missed} right {'choice is' if missed == 1 else 'choices are'} "
                         "missing")
        return "; ".join(parts) + (f"; {wrong_hint}" if wrong_hint else "")
    if not isinstance(got, str):
        return f"expected one of the options as text, got {_type_name(got)}"
    hint = _option_hint(got, options)
    if hint:
        return hint
    if _normalise(got) == _normalise(expected):
        return None
    return f"{got!r} is not right" + (f"; {wrong_hint}" if wrong_hint else "")


def _option_hint(choice, options):
    if options is None:
        return None
    if not isinstance(choice, str) or _normalise(choice) not in {_normalise(o) for o in options}:
        return f"{choice!r} is not one of the options: " + ", ".join(map(repr, options))
    return None
