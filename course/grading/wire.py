"""The wire format between a student's process and the grader: plain data, checked.

:func:`encode` turns a result into JSON-compatible data and :func:`decode` turns it back:
numbers, strings, lists, tuples, dicts, sets, complex numbers, NumPy arrays and scalars,
SymPy objects (as ``srepr`` text). Anything else becomes an :class:`Opaque` record of its
type and repr, which no comparison accepts.

Encoding happens in the student's process, so the decoder trusts nothing it reads: the
text came out of code the student controls (a SymPy subclass can make ``srepr`` print
anything). :func:`decode` is a reader of data only:

* every value is typed and bounded: at most :data:`MAX_ENCODED_SIZE` entries and
  characters in all, :data:`MAX_DEPTH` levels, :data:`MAX_STRING` characters a string,
  NumPy arrays of plain numeric dtypes whose shape matches their entries;
* SymPy text is parsed by :func:`parse_srepr`, a small parser (no ``eval``, no
  ``sympify``) that admits a whitelist of node types, each with typed arguments:
  ``Symbol`` names are identifiers of at most :data:`MAX_NAME` characters, integers
  have at most :data:`MAX_DIGITS` digits, matrices at most :data:`MAX_MATRIX_ENTRIES`
  entries, and a whole expression at most :data:`MAX_SYMPY_NODES` nodes and
  :data:`MAX_SYMPY_DEPTH` levels. No number in it may reach :data:`MAX_NUMBER_DIGITS`
  digits when evaluated (a bound computed on the tree: ``Pow(10, 10**9)`` is refused
  before SymPy tries to compute it), and a power of a symbol has a numeric exponent of
  at most :data:`MAX_EXPONENT`. The tree is rebuilt with ``evaluate=False``: as
  ``srepr`` printed it, so that decoding costs no simplification.

Anything else raises :class:`WireError`, which the grader reports as the student's
error. The module imports only the standard library at module level; NumPy and SymPy
are looked up in ``sys.modules`` (or imported lazily) when a value needs them.
"""

import re
import sys

from course.grading.safe_text import safe_text

__all__ = ["MAX_ENCODED_SIZE", "EncodingError", "Opaque", "WireError", "decode", "encode",
           "parse_srepr", "validate"]

#: Budget for one result, in both directions: numbers and characters counted together.
MAX_ENCODED_SIZE = 100_000
#: Deepest nesting of lists, tuples, dicts and sets in one result.
MAX_DEPTH = 50
#: Longest string in a result (characters).
MAX_STRING = 20_000
#: Longest SymPy ``srepr`` text, and its most nodes and levels.
MAX_SYMPY_TEXT = 200_000
MAX_SYMPY_NODES = 20_000
MAX_SYMPY_DEPTH = 100
#: Most digits of an integer (SymPy's or Python's) and of a float's text.
MAX_DIGITS = 400
#: Longest name of a SymPy symbol.
MAX_NAME = 64
#: Most digits a SymPy number may reach when evaluated (``Pow(10, 10**9)`` would make a
#: billion), and the largest numeric exponent of a power of a symbolic base.
MAX_NUMBER_DIGITS = 10_000
MAX_EXPONENT = 1_000
#: Most entries of a SymPy matrix, and of each of its dimensions.
MAX_MATRIX_ENTRIES = 10_000
MAX_MATRIX_SIDE = 1_000


class EncodingError(ValueError):
    """A result that is too large or too deeply nested to carry back."""


class WireError(ValueError):
    """Data that is not a result the wire format carries: too large, or malformed."""


class Opaque:
    """A result of a type the wire format does not carry: its type name and repr."""

    def __init__(self, type_name, text):
        self.type_name = type_name
        self.text = text

    def __repr__(self):
        return self.text

    def __eq__(self, other):
        return isinstance(other, Opaque) and (self.type_name, self.text) == (other.type_name,
                                                                             other.text)

    __hash__ = None



class _Budget:
    def __init__(self, limit):
        self.left = limit

    def spend(self, amount):
        self.left -= amount
        if self.left < 0:
            raise EncodingError(f"the result is too large to check (over "
                                f"{MAX_ENCODED_SIZE:,} entries and characters)")


def _encode_float(x):
    if x != x:
        return {"$float": "nan"}
    if x in (float("inf"), float("-inf")):
        return {"$float": "inf" if x > 0 else "-inf"}
    return x


def _safe_repr(obj, limit=200):
    try:
        text = repr(obj)
    except BaseException:  # a broken __repr__ must not break the grader
        text = f"<{type(obj).__name__} object>"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def encode(obj, _budget=None, _depth=0):
    """Return JSON-compatible data that :func:`decode` turns back into ``obj``.

    Raises
    ------
    EncodingError
        If the object holds more than :data:`MAX_ENCODED_SIZE` entries or nests deeper
        than 50 levels.
    """
    budget = _budget if _budget is not None else _Budget(MAX_ENCODED_SIZE)
    if _depth > MAX_DEPTH:
        raise EncodingError(f"the result nests more than {MAX_DEPTH} levels deep")
    budget.spend(1)
    if obj is None or isinstance(obj, bool):
        return obj
    if isinstance(obj, int):
        if abs(obj) < 2**63:
            return obj
        if obj.bit_length() > MAX_DIGITS * 3.33:
            raise EncodingError(f"the result holds an integer of over {MAX_DIGITS} digits")
        return {"$bigint": str(obj)}
    if isinstance(obj, float):
        return _encode_float(obj)
    if isinstance(obj, str):
        if len(obj) > MAX_STRING:
            raise EncodingError(f"the result holds a string of over {MAX_STRING:,} "
                                "characters")
        budget.spend(len(obj))
        return obj
    if isinstance(obj, complex):
        return {"$complex": [_encode_float(obj.real), _encode_float(obj.imag)]}
    np = sys.modules.get("numpy")
    if np is not None:
        if isinstance(obj, np.ndarray):
            return _encode_array(np, obj, budget, _depth)
        if isinstance(obj, np.generic):
            return encode(obj.item(), budget, _depth + 1)
    sympy = sys.modules.get("sympy")
    if sympy is not None and isinstance(obj, (sympy.Basic, sympy.MatrixBase)):
        text = sympy.srepr(obj)
        if len(text) > MAX_SYMPY_TEXT:
            raise EncodingError(f"the SymPy result is too large to check (its srepr has "
                                f"over {MAX_SYMPY_TEXT:,} characters)")
        budget.spend(len(text))
        return {"$sympy": text}
    if isinstance(obj, list):
        return [encode(x, budget, _depth + 1) for x in obj]
    if isinstance(obj, tuple):
        return {"$tuple": [encode(x, budget, _depth + 1) for x in obj]}
    if isinstance(obj, (set, frozenset)):
        return {"$set": [encode(x, budget, _depth + 1) for x in obj]}
    if isinstance(obj, dict):
        return {"$dict": [[encode(k, budget, _depth + 1), encode(v, budget, _depth + 1)]
                          for k, v in obj.items()]}
    return {"$opaque": type(obj).__name__, "repr": _safe_repr(obj)}


def _encode_array(np, array, budget, depth):
    budget.spend(array.size)
    kind = array.dtype.kind
    if kind in "biuf":
        flat = [_encode_float(float(x)) if kind == "f" else x
                for x in array.ravel().tolist()]
        return {"$array": flat, "shape": list(array.shape), "dtype": array.dtype.str}
    if kind == "c":
        flat = [[_encode_float(z.real), _encode_float(z.imag)] for z in array.ravel().tolist()]
        return {"$array": flat, "shape": list(array.shape), "dtype": array.dtype.str}
    items = [encode(x, budget, depth + 1) for x in array.ravel().tolist()]
    return {"$objarray": items, "shape": list(array.shape)}




# --------------------------------------------------------------------------- decoding

_FLOAT_WORDS = {"nan", "inf", "-inf"}
_DTYPE = re.compile(r"[<>|=]?(?:b1|[iu][1248]|f[248]|c(?:8|16))")


def _fail(message):
    raise WireError(message)


class _Reader:
    """One decoding pass: a budget of entries and a check of every value's type."""

    def __init__(self, build):
        self.build = build
        self.left = MAX_ENCODED_SIZE

    def spend(self, amount):
        self.left -= amount
        if self.left < 0:
            _fail(f"the result is too large (over {MAX_ENCODED_SIZE:,} entries and "
                  "characters)")

    def number(self, x):
        """A JSON number, or an encoded NaN or infinity."""
        if isinstance(x, dict):
            if x.keys() != {"$float"} or x["$float"] not in _FLOAT_WORDS:
                _fail("malformed number in the result")
            return float(x["$float"])
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            _fail(f"expected a number in the result, found a {type(x).__name__}")
        return x

    def value(self, data, depth=0):
        if depth > MAX_DEPTH * 2 + 2:  # each level of a tuple or dict is two in JSON
            _fail(f"the result nests more than {MAX_DEPTH} levels deep")
        self.spend(1)
        if data is None or isinstance(data, (bool, int, float)):
            return data
        if isinstance(data, str):
            if len(data) > MAX_STRING:
                _fail(f"the result holds a string of over {MAX_STRING:,} characters")
            self.spend(len(data))
            return safe_text(data)
        if isinstance(data, list):
            return [self.value(x, depth + 1) for x in data]
        if not isinstance(data, dict) or len(data) not in (1, 2, 3):
            _fail(f"malformed result: a {type(data).__name__}")
        keys = set(data)
        if keys == {"$float"}:
            return self.number(data)
        if keys == {"$bigint"}:
            text = data["$bigint"]
            if not isinstance(text, str) or not re.fullmatch(
                    rf"-?\d{{1,{MAX_DIGITS}}}", text):
                _fail(f"malformed integer in the result (at most {MAX_DIGITS} digits)")
            return int(text)
        if keys == {"$complex"}:
            pair = data["$complex"]
            if not isinstance(pair, list) or len(pair) != 2:
                _fail("malformed complex number in the result")
            return complex(self.number(pair[0]), self.number(pair[1]))
        if keys in ({"$tuple"}, {"$set"}):
            (key,) = keys
            items = data[key]
            if not isinstance(items, list):
                _fail("malformed tuple or set in the result")
            values = [self.value(x, depth + 1) for x in items]
            return tuple(values) if key == "$tuple" else {self.key(v) for v in values}
        if keys == {"$dict"}:
            pairs = data["$dict"]
            if not isinstance(pairs, list) or not all(
                    isinstance(p, list) and len(p) == 2 for p in pairs):
                _fail("malformed dict in the result")
            return {self.key(self.value(k, depth + 1)): self.value(v, depth + 1)
                    for k, v in pairs}
        if keys == {"$array", "shape", "dtype"}:
            return self.array(data)
        if keys == {"$objarray", "shape"}:
            shape = self.shape(data["shape"], data["$objarray"])
            values = [self.value(x, depth + 1) for x in data["$objarray"]]
            if not self.build:
                return None
            import numpy as np

            out = np.empty(len(values), dtype=object)
            out[:] = values
            return out.reshape(shape)
        if keys == {"$sympy"}:
            text = data["$sympy"]
            if not isinstance(text, str):
                _fail("malformed SymPy result")
            self.spend(len(text))
            tree = _parse_srepr(text)
            return _build(tree) if self.build else None
        if keys == {"$opaque", "repr"}:
            name, text = data["$opaque"], data["repr"]
            if not isinstance(name, str) or not isinstance(text, str) or \
                    len(name) > 200 or len(text) > 400:
                _fail("malformed record of an object in the result")
            return Opaque(safe_text(name), safe_text(text))
        _fail(f"unknown encoded object with keys {sorted(map(safe_text, keys))[:4]}")

    def key(self, value):
        value = _hashable(value)
        try:
            hash(value)
        except TypeError:
            _fail(f"a {type(value).__name__} cannot be a key or a set member")
        return value

    def shape(self, shape, flat):
        if not isinstance(shape, list) or len(shape) > 32 or not all(
                isinstance(n, int) and not isinstance(n, bool) and n >= 0 for n in shape):
            _fail("malformed array shape in the result")
        if not isinstance(flat, list):
            _fail("malformed array in the result")
        size = 1
        for n in shape:
            size *= n
        if size != len(flat):
            _fail(f"an array of shape {tuple(shape)} cannot hold {len(flat)} entries")
        return tuple(shape)

    def array(self, data):
        dtype_text, flat = data["dtype"], data["$array"]
        if not isinstance(dtype_text, str) or not _DTYPE.fullmatch(dtype_text):
            _fail("the result's array has a dtype the grader does not read")
        shape = self.shape(data["shape"], flat)
        self.spend(len(flat))
        if dtype_text.lstrip("<>|=").startswith("c"):
            if not all(isinstance(z, list) and len(z) == 2 for z in flat):
                _fail("malformed complex array in the result")
            values = [complex(self.number(a), self.number(b)) for a, b in flat]
        else:
            values = [self.number(x) for x in flat]
        if not self.build:
            return None
        import numpy as np

        try:
            return np.array(values, dtype=np.dtype(dtype_text)).reshape(shape)
        except (OverflowError, ValueError, TypeError):
            _fail("the result's array does not fit its dtype")


def decode(data):
    """Turn data made by :func:`encode` back into Python, NumPy and SymPy objects.

    Raises
    ------
    WireError
        When ``data`` is not what :func:`encode` makes, or is over the bounds of the
        module docstring.
    """
    return _Reader(build=True).value(data)


def validate(data):
    """Check ``data`` as :func:`decode` does, without building anything; raise WireError."""
    _Reader(build=False).value(data)


def _hashable(x):
    if isinstance(x, list):
        return tuple(_hashable(v) for v in x)
    return x


# --------------------------------------------------------------------------- SymPy text

_TOKEN = re.compile(r"""\s*(?:(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<int>\d+)
                       |(?P<str>'[^'\\\n]*'|"[^"\\\n]*")|(?P<op>[()\[\],=\-]))""",
                    re.VERBOSE)

# Node types: name -> (SymPy attribute, number of arguments (min, max)). Their arguments
# are SymPy objects; they are rebuilt with evaluate=False.
_OPERATIONS = {
    "Add": (2, None), "Mul": (2, None), "Pow": (2, 2),
    "sin": (1, 1), "cos": (1, 1), "tan": (1, 1), "cot": (1, 1), "sec": (1, 1),
    "csc": (1, 1), "asin": (1, 1), "acos": (1, 1), "atan": (1, 1), "acot": (1, 1),
    "atan2": (2, 2), "sinh": (1, 1), "cosh": (1, 1), "tanh": (1, 1), "asinh": (1, 1),
    "acosh": (1, 1), "atanh": (1, 1), "exp": (1, 1), "log": (1, 1), "Abs": (1, 1),
    "sign": (1, 1), "floor": (1, 1), "ceiling": (1, 1), "re": (1, 1), "im": (1, 1),
    "conjugate": (1, 1), "factorial": (1, 1), "binomial": (2, 2), "Heaviside": (1, 2),
    "Min": (1, None), "Max": (1, None), "Piecewise": (1, None), "ExprCondPair": (2, 2),
    "Equality": (2, 2), "Unequality": (2, 2), "StrictLessThan": (2, 2),
    "LessThan": (2, 2), "StrictGreaterThan": (2, 2), "GreaterThan": (2, 2),
    "And": (2, None), "Or": (2, None), "Not": (1, 1), "Tuple": (0, None),
}
# Built without evaluate=False (their constructors take no such argument or need none).
_PLAIN = {"ExprCondPair", "And", "Or", "Not", "Tuple"}
_CONSTANTS = {"pi": "pi", "E": "E", "I": "I", "oo": "oo", "zoo": "zoo", "nan": "nan",
              "true": "true", "false": "false", "EulerGamma": "EulerGamma",
              "GoldenRatio": "GoldenRatio"}
_MATRICES = {"MutableDenseMatrix": "Matrix", "ImmutableDenseMatrix": "ImmutableMatrix",
             "MutableSparseMatrix": "Matrix", "ImmutableSparseMatrix": "ImmutableMatrix"}
_ASSUMPTIONS = frozenset((
    "algebraic", "antihermitian", "commutative", "complex", "composite", "even",
    "extended_negative", "extended_nonnegative", "extended_nonpositive", "extended_nonzero",
    "extended_positive", "extended_real", "finite", "hermitian", "imaginary", "infinite",
    "integer", "irrational", "negative", "noninteger", "nonnegative", "nonpositive",
    "nonzero", "odd", "polar", "positive", "prime", "rational", "real", "transcendental",
    "zero"))
_FLOAT_TEXT = re.compile(r"[-+]?(?:\d+\.?\d*(?:e[-+]?\d{1,7})?|\.\d+(?:e[-+]?\d{1,7})?"
                         r"|inf|nan)", re.IGNORECASE)


class _Parser:
    """Recursive descent over srepr text into ``(kind, ...)`` tuples, bounded."""

    def __init__(self, text):
        self.text = text
        self.pos = 0
        self.nodes = 0

    def next(self):
        match = _TOKEN.match(self.text, self.pos)
        if match is None:
            rest = self.text[self.pos:].strip()
            if not rest:
                return ("end", "")
            _fail(f"refused text in a SymPy result: {safe_text(rest[:20])!r}")
        self.pos = match.end()
        kind = match.lastgroup
        return (kind, match.group(kind))

    def peek(self):
        saved = self.pos
        token = self.next()
        self.pos = saved
        return token

    def expect(self, op):
        token = self.next()
        if token != ("op", op):
            _fail(f"malformed SymPy result: expected {op!r}")

    def count(self, depth):
        self.nodes += 1
        if self.nodes > MAX_SYMPY_NODES:
            _fail(f"the SymPy result has over {MAX_SYMPY_NODES:,} nodes")
        if depth > MAX_SYMPY_DEPTH:
            _fail(f"the SymPy result nests over {MAX_SYMPY_DEPTH} levels deep")

    def value(self, depth):
        """One argument: a node, an integer, a string, a list, or a negated one."""
        self.count(depth)
        kind, text = self.next()
        if kind == "op" and text == "-":
            kind, text = self.next()
            if kind == "int":
                return ("int", -self.integer(text))
            if kind == "name" and text in _CONSTANTS:
                return ("neg", ("const", text))
            _fail("malformed SymPy result: '-' before something that is not a number")
        if kind == "int":
            return ("int", self.integer(text))
        if kind == "str":
            return ("str", text[1:-1])
        if kind == "op" and text == "[":
            items = []
            if self.peek() == ("op", "]"):
                self.next()
                return ("list", items)
            while True:
                items.append(self.value(depth + 1))
                kind, text = self.next()
                if (kind, text) == ("op", "]"):
                    return ("list", items)
                if (kind, text) != ("op", ","):
                    _fail("malformed SymPy result: a list that does not close")
        if kind != "name":
            _fail(f"malformed SymPy result at {safe_text(text)!r}")
        if self.peek() != ("op", "("):
            if text in _CONSTANTS:
                return ("const", text)
            if text in ("True", "False"):
                return ("bool", text == "True")
            _fail(f"refused name {safe_text(text)!r} in a SymPy result")
        self.next()
        args, kwargs = [], {}
        if self.peek() == ("op", ")"):
            self.next()
        else:
            while True:
                kind2, text2 = self.peek()
                if kind2 == "name":
                    saved = self.pos
                    self.next()
                    if self.peek() == ("op", "="):
                        self.next()
                        kwargs[text2] = self.value(depth + 1)
                    else:
                        self.pos = saved
                        args.append(self.value(depth + 1))
                else:
                    if kwargs:
                        _fail("malformed SymPy result: a positional argument after "
                              "a keyword")
                    args.append(self.value(depth + 1))
                kind3, text3 = self.next()
                if (kind3, text3) == ("op", ")"):
                    break
                if (kind3, text3) != ("op", ","):
                    _fail("malformed SymPy result: a call that does not close")
        if self.peek() == ("op", "("):
            _fail("refused call of a call in a SymPy result (an undefined function?)")
        return ("call", text, args, kwargs)

    def integer(self, digits):
        if len(digits) > MAX_DIGITS:
            _fail(f"an integer of over {MAX_DIGITS} digits in a SymPy result")
        return int(digits)


def _parse_srepr(text):
    if len(text) > MAX_SYMPY_TEXT:
        _fail(f"the SymPy result is over {MAX_SYMPY_TEXT:,} characters")
    parser = _Parser(text)
    tree = parser.value(0)
    if parser.next() != ("end", ""):
        _fail("malformed SymPy result: text after the expression")
    _check(tree)
    _magnitude(tree)
    return tree


def _check(tree, in_matrix=False):
    """Check every node's type and arguments (raise WireError); return the tree's kind."""
    kind = tree[0]
    if kind in ("const", "neg"):
        return "basic"
    if kind in ("int", "str", "list", "bool"):
        return kind
    _, name, args, kwargs = tree
    kinds = [_check(a) for a in args]
    if name in ("Symbol", "Dummy"):
        if kinds != ["str"] or not args[0][1].isidentifier() or len(args[0][1]) > MAX_NAME:
            _fail(f"a SymPy symbol's name must be an identifier of at most {MAX_NAME} "
                  "characters")
        for key, value in kwargs.items():
            if key == "dummy_index" and name == "Dummy" and value[0] == "int":
                continue
            if key not in _ASSUMPTIONS or value[0] != "bool":
                _fail(f"refused argument {safe_text(key)!r} of a SymPy symbol")
        return "basic"
    if name == "Integer":
        if kinds != ["int"] or kwargs:
            _fail("malformed SymPy Integer")
        return "basic"
    if name == "Rational":
        if kinds != ["int", "int"] or kwargs or args[1][1] == 0:
            _fail("malformed SymPy Rational")
        return "basic"
    if name == "Float":
        if kinds != ["str"] or not _FLOAT_TEXT.fullmatch(args[0][1]) or \
                len(args[0][1]) > MAX_DIGITS + 12 or set(kwargs) - {"precision"} or \
                "precision" in kwargs and (kwargs["precision"][0] != "int" or
                                           not 1 <= kwargs["precision"][1] <= 4 * MAX_DIGITS):
            _fail("malformed SymPy Float")
        return "basic"
    if name in _MATRICES:
        if kwargs:
            _fail("malformed SymPy matrix")
        if kinds == ["list"]:
            rows = args[0][1]
            if rows and all(r[0] == "list" for r in rows):
                width = len(rows[0][1])
                if any(len(r[1]) != width for r in rows):
                    _fail("a SymPy matrix whose rows differ in length")
                shape, entries = (len(rows), width), [e for r in rows for e in r[1]]
            else:
                shape, entries = (len(rows), 1 if rows else 0), rows
        elif kinds == ["int", "int", "list"]:
            shape, entries = (args[0][1], args[1][1]), args[2][1]
            if min(shape) < 0 or shape[0] * shape[1] != len(entries):
                _fail("a SymPy matrix whose shape does not match its entries")
        else:
            _fail("malformed SymPy matrix")
        if min(shape) < 0 or max(shape) > MAX_MATRIX_SIDE or \
                len(entries) > MAX_MATRIX_ENTRIES:
            _fail(f"a SymPy matrix of shape {shape}: at most {MAX_MATRIX_ENTRIES:,} "
                  f"entries and {MAX_MATRIX_SIDE:,} a side")
        if any(_check(e) != "basic" for e in entries):
            _fail("a SymPy matrix may hold only SymPy expressions")
        return "matrix"
    if name not in _OPERATIONS:
        _fail(f"refused SymPy node type {safe_text(name)!r}")
    low, high = _OPERATIONS[name]
    if kwargs or len(args) < low or high is not None and len(args) > high or \
            any(k != "basic" for k in kinds):
        _fail(f"malformed SymPy {name}: {low}{'+' if high is None else ''} SymPy "
              "arguments expected")
    return "basic"


_BOUNDED = {"sin", "cos", "atan", "acot", "tanh", "sign", "Heaviside", "atan2", "Abs",
            "floor", "ceiling", "re", "im", "conjugate", "Min", "Max", "log", "asinh",
            "Not", "And", "Or", "Equality", "Unequality", "StrictLessThan", "LessThan",
            "StrictGreaterThan", "GreaterThan", "Piecewise", "ExprCondPair", "Tuple"}


def _magnitude(tree):
    """An upper bound on log10 of the value's size, or None when it holds a symbol.

    Raises WireError when a number would reach :data:`MAX_NUMBER_DIGITS` digits, or a
    power of a symbolic base has a numeric exponent over :data:`MAX_EXPONENT`.
    """
    import math

    kind = tree[0]
    if kind == "int":
        return math.log10(abs(tree[1])) if abs(tree[1]) > 1 else 0.0
    if kind in ("str", "bool", "const"):
        return 0.0  # nan, zoo, oo are symbols of their own: nothing to compute
    if kind == "neg":
        return _magnitude(tree[1])
    if kind == "list":
        sizes = [_magnitude(x) for x in tree[1]]
        return None if None in sizes else max(sizes, default=0.0)
    _, name, args, _ = tree
    if name in ("Symbol", "Dummy"):
        return None
    if name in ("Integer", "Rational"):
        return _magnitude(args[0])
    if name == "Float":
        try:
            value = abs(float(args[0][1]))
        except ValueError:
            return 0.0
        return math.log10(value) if 1 < value < math.inf else (
            0.0 if value <= 1 or args[0][1].lstrip("+-").lower() in ("inf", "nan")
            else math.inf)
    sizes = [_magnitude(a) for a in args]
    if name == "Pow":
        base, exponent = sizes
        if exponent is None:
            size = None
        elif base is None:
            if exponent > math.log10(MAX_EXPONENT):
                _fail(f"a power of a symbol with an exponent over {MAX_EXPONENT:,}")
            size = None
        else:
            size = max(base, 0.0) * 10.0 ** min(exponent, 300)
    elif None in sizes:
        size = None
    elif name == "Add":
        size = max(sizes) + math.log10(len(sizes))
    elif name == "Mul":
        size = sum(max(x, 0.0) for x in sizes)
    elif name in _BOUNDED or name in _MATRICES:
        size = max(sizes, default=0.0)
    else:  # exp, factorial, binomial, cosh, ...: bounded only by what they compute
        size = max(sizes, default=0.0)
        size = size * 10.0 ** min(size, 300) if size > 0 else 1.0
    if size is not None and size >= MAX_NUMBER_DIGITS:
        _fail(f"a number in the SymPy result would have over {MAX_NUMBER_DIGITS:,} digits")
    return size


def _build(tree):
    import sympy

    kind = tree[0]
    if kind == "const":
        return getattr(sympy.S, {"pi": "Pi", "E": "Exp1", "I": "ImaginaryUnit",
                                 "oo": "Infinity", "zoo": "ComplexInfinity",
                                 "nan": "NaN", "true": "true", "false": "false",
                                 "EulerGamma": "EulerGamma",
                                 "GoldenRatio": "GoldenRatio"}[tree[1]])
    if kind == "neg":
        return -_build(tree[1])
    if kind in ("int", "str", "bool"):
        return tree[1]
    if kind == "list":
        return [_build(x) for x in tree[1]]
    _, name, args, kwargs = tree
    if name in ("Symbol", "Dummy"):
        options = {}
        for key, value in kwargs.items():
            options[key] = value[1]
        return getattr(sympy, name)(args[0][1], **options)
    if name == "Integer":
        return sympy.Integer(args[0][1])
    if name == "Rational":
        return sympy.Rational(args[0][1], args[1][1])
    if name == "Float":
        precision = kwargs.get("precision", ("int", 53))[1]
        return sympy.Float(args[0][1], precision=precision)
    if name in _MATRICES:
        cls = getattr(sympy, _MATRICES[name])
        built = [_build(a) for a in args]
        return cls(*built) if len(built) == 3 else cls(built[0])
    values = [_build(a) for a in args]
    if name == "ExprCondPair":
        from sympy.functions.elementary.piecewise import ExprCondPair as cls
    else:
        cls = getattr(sympy, name)
    if name in ("Add", "Mul"):
        values = _canonical_order(sympy, name, values)
    try:
        return cls(*values) if name in _PLAIN else cls(*values, evaluate=False)
    except (TypeError, ValueError, ArithmeticError) as exc:
        _fail(f"malformed SymPy {name}: {type(exc).__name__}")


def _canonical_order(sympy, name, values):
    """The arguments in the order an evaluated ``Add`` or ``Mul`` keeps them.

    ``srepr`` prints them in printing order, and an unevaluated node keeps the order it
    is given; sorting the commutative ones with ``Basic.compare`` (what SymPy's own
    flattening does) makes the rebuilt node equal to the student's.
    """
    import functools

    key = functools.cmp_to_key(sympy.Basic.compare)
    if name == "Add":
        return sorted(values, key=key)
    commutative = [v for v in values if v.is_commutative]
    return sorted(commutative, key=key) + [v for v in values if not v.is_commutative]


def parse_srepr(text):
    """Rebuild a SymPy object from its ``srepr`` text, admitting data only.

    A parser, not an evaluator: the text must be one of the node types of this module
    (``Symbol``, ``Integer``, ``Rational``, ``Float``, the named constants, ``Add``,
    ``Mul``, ``Pow``, the elementary functions, ``Piecewise``, relations, ``Tuple`` and
    dense or sparse matrices), each with arguments of its own type, within the bounds
    of the module docstring. Nothing in the text is ever run.

    Raises
    ------
    WireError
        For any other text.
    """
    if not isinstance(text, str):
        _fail("a SymPy result must be text")
    return _build(_parse_srepr(text))
