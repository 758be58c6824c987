"""The wire format between a student's process and the grader: plain data, checked.

:func:`encode` turns a result into JSON-compatible data and :func:`decode` turns it back:
numbers, strings, lists, tuples, dicts, sets, complex numbers, NumPy arrays and scalars,
SymPy objects (as ``srepr`` text, parsed back by a restricted reader that admits only
SymPy names, literals and keyword arguments). Anything else becomes an :class:`Opaque`
record of its type and repr, which no comparison accepts.

The module imports only the standard library at module level; NumPy and SymPy are looked
up in ``sys.modules`` (or imported lazily) when a value needs them.
"""

import io
import sys

__all__ = ["EncodingError", "MAX_ENCODED_SIZE", "Opaque", "decode", "encode", "parse_srepr"]

#: Budget for one encoded result: numbers and characters counted together.
MAX_ENCODED_SIZE = 2_000_000


class EncodingError(ValueError):
    """A result that is too large or too deeply nested to carry back."""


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
            raise EncodingError("the result is too large to check (over 2 million entries)")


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
    if _depth > 50:
        raise EncodingError("the result nests more than 50 levels deep")
    budget.spend(1)
    if obj is None or isinstance(obj, bool):
        return obj
    if isinstance(obj, int):
        return obj if abs(obj) < 2**63 else {"$bigint": str(obj)}
    if isinstance(obj, float):
        return _encode_float(obj)
    if isinstance(obj, str):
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


def _decode_float(x):
    if isinstance(x, dict):
        return float(x["$float"])
    return x


def decode(data):
    """Turn data made by :func:`encode` back into Python, NumPy and SymPy objects."""
    if isinstance(data, list):
        return [decode(x) for x in data]
    if not isinstance(data, dict):
        return data
    if "$float" in data:
        return float(data["$float"])
    if "$bigint" in data:
        return int(data["$bigint"])
    if "$complex" in data:
        re, im = data["$complex"]
        return complex(_decode_float(re), _decode_float(im))
    if "$tuple" in data:
        return tuple(decode(x) for x in data["$tuple"])
    if "$set" in data:
        return {_hashable(decode(x)) for x in data["$set"]}
    if "$dict" in data:
        return {_hashable(decode(k)): decode(v) for k, v in data["$dict"]}
    if "$array" in data:
        import numpy as np

        dtype = np.dtype(data["dtype"])
        if dtype.kind == "c":
            values = [complex(_decode_float(a), _decode_float(b)) for a, b in data["$array"]]
        else:
            values = [_decode_float(x) for x in data["$array"]]
        return np.array(values, dtype=dtype).reshape(data["shape"])
    if "$objarray" in data:
        import numpy as np

        out = np.empty(len(data["$objarray"]), dtype=object)
        out[:] = [decode(x) for x in data["$objarray"]]
        return out.reshape(data["shape"])
    if "$sympy" in data:
        return parse_srepr(data["$sympy"])
    if "$opaque" in data:
        return Opaque(data["$opaque"], data["repr"])
    raise ValueError(f"unknown encoded object with keys {sorted(data)}")


def _hashable(x):
    if isinstance(x, list):
        return tuple(_hashable(v) for v in x)
    return x


def parse_srepr(text):
    """Rebuild a SymPy object from its ``srepr`` text, admitting nothing else.

    Only SymPy's public names, literals, brackets, commas, unary minus and keyword
    arguments (``Symbol('x', real=True)``) are allowed; attribute access, dunder names
    and every builtin are refused. This keeps the grader from evaluating arbitrary text
    that came out of a student's kernel.
    """
    import keyword
    import tokenize

    import sympy

    allowed_ops = {"(", ")", "[", "]", ",", "=", "-", "+"}
    tokens = tokenize.generate_tokens(io.StringIO(text).readline)
    previous = None
    for tok in tokens:
        if tok.type == tokenize.NAME:
            name = tok.string
            if name.startswith("_") or keyword.iskeyword(name) and name not in (
                    "True", "False", "None"):
                raise ValueError(f"refused name {name!r} in a SymPy result")
        elif tok.type == tokenize.OP:
            if tok.string not in allowed_ops:
                raise ValueError(f"refused operator {tok.string!r} in a SymPy result")
            if tok.string == "=" and (previous is None or previous.type != tokenize.NAME):
                raise ValueError("malformed keyword argument in a SymPy result")
        elif tok.type not in (tokenize.NUMBER, tokenize.STRING, tokenize.NEWLINE,
                              tokenize.NL, tokenize.ENDMARKER):
            raise ValueError(f"refused token {tok.string!r} in a SymPy result")
        previous = tok
    namespace = {name: getattr(sympy, name) for name in dir(sympy) if not name.startswith("_")}
    namespace.update({"True": True, "False": False, "None": None})
    return eval(compile(text, "<sympy result>", "eval"), {"__builtins__": {}}, namespace)
