"""JSON from a student, measured before it is parsed.

``json.loads`` builds every list and dict of a text before anyone can look at it: 50 MB
of ``[],[],...`` become sixteen million lists and gigabytes of memory, and brackets
nested ten thousand deep end in a ``RecursionError``. :func:`loads` first scans the raw
bytes (C-speed passes: the strings are cut out, then commas and brackets are counted)
and refuses text whose values or nesting go over the bounds, naming the bound, before a
single Python object is made.
"""

import json
import re

__all__ = ["TooLarge", "loads", "measure"]

# One JSON string literal, possessive so that hostile text cannot make it backtrack.
_STRING = re.compile(rb'"[^"\\]*+(?:\\.[^"\\]*+)*+"', re.DOTALL)
_NOT_BRACKETS = bytes(b for b in range(256) if b not in b"[]{}")


class TooLarge(ValueError):
    """JSON text with more values or deeper nesting than allowed; the message says which."""


def _split(data):
    data = bytes(data)
    bare = _STRING.sub(b"0", data) if b'"' in data else data
    brackets = bare.translate(None, _NOT_BRACKETS)
    return bare.count(b",") + len(brackets) // 2 + 1, brackets


def _depth(brackets):
    if not brackets:
        return 0
    import numpy as np

    codes = np.frombuffer(brackets, dtype=np.uint8)
    steps = np.where((codes == ord("[")) | (codes == ord("{")), 1, -1).astype(np.int32)
    return int(np.cumsum(steps).max())


def measure(data):
    """Return ``(values, depth)`` of JSON text (bytes) without parsing it.

    ``values`` counts the commas and opening brackets outside strings (at least the
    number of values the text holds, less one); ``depth`` is the deepest nesting of
    brackets.
    """
    values, brackets = _split(data)
    return values, _depth(brackets)


def loads(data, *, max_values, max_depth, what="the JSON"):
    """``json.loads`` of ``data`` (bytes), after :func:`measure` says it is within bounds.

    Raises
    ------
    TooLarge
        When ``data`` holds more than ``max_values`` values or nests deeper than
        ``max_depth``, before anything is parsed.
    ValueError
        When ``data`` is not UTF-8 JSON (``UnicodeDecodeError``, ``json.JSONDecodeError``).
    """
    values, brackets = _split(data)
    if values > max_values:
        raise TooLarge(f"{what} holds over {max_values:,} values (about {values:,})")
    depth = _depth(brackets)  # bounded now: at most two brackets per value
    if depth > max_depth:
        raise TooLarge(f"{what} nests {depth:,} levels deep, over {max_depth}")
    return json.loads(bytes(data).decode("utf-8"))
