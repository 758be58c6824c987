"""Text that came from a student, made safe once for the grader's files and terminal.

Every string a student controls (an error message, a decoded answer, a file name, the
text of a notebook) can hold what breaks a report or a terminal:

* a lone surrogate (``'\\ud800'``, or the ``'\\udcff'`` Python makes of a file name that
  is not UTF-8), which no UTF-8 file or terminal can encode, so printing it raises;
* control characters (``ESC [2J`` clears the screen, ``ESC ]0;...BEL`` retitles the
  window, a carriage return overwrites a line) and the invisible format characters of
  bidirectional text (U+202E turns the rest of a line around), which forge or hide
  what the instructor reads.

:func:`safe_text` replaces the first kind where the text enters the grader;
:func:`printable` escapes both kinds (``\\x1b``, ``\\u202e``) for what is printed or put
in a page; :func:`clean_text` makes a one-line message of bounded length. The module
imports only the standard library.
"""

import unicodedata

__all__ = ["clean_text", "printable", "safe_text"]

#: Unicode categories shown escaped: controls, format characters (bidirectional marks
#: and embeddings, zero-width characters), surrogates, line and paragraph separators,
#: private and unassigned code points.
_HIDDEN = {"Cc", "Cf", "Cs", "Co", "Cn", "Zl", "Zp"}


def safe_text(text):
    """``text`` as a ``str`` every UTF-8 file and terminal can encode.

    Lone surrogates become the text of their escape (``'\\ud800'`` → ``'\\\\ud800'``);
    everything else is kept.
    """
    text = text if isinstance(text, str) else str(text)
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return text.encode("utf-8", "backslashreplace").decode("utf-8")
    return text


def _escape(ch):
    code = ord(ch)
    if code <= 0xFF:
        return f"\\x{code:02x}"
    return f"\\u{code:04x}" if code <= 0xFFFF else f"\\U{code:08x}"


def printable(text):
    """``text`` with every control, format or unencodable character shown as an escape.

    ``'a\\x1b[2Jb\\u202ec'`` becomes ``'a\\\\x1b[2Jb\\\\u202ec'``: what the instructor sees
    is what the text holds, and nothing reaches the terminal as a command. Spaces of
    other scripts (no-break space, ideographic space) are kept.
    """
    text = text if isinstance(text, str) else str(text)
    if text.isprintable():
        return text
    return "".join(_escape(ch) if not ch.isprintable() and
                   unicodedata.category(ch) in _HIDDEN else ch for ch in text)


def clean_text(text, limit=300):
    """A student-made message on one short line: controls replaced by ``?``, safe to print.

    Newlines and tabs become spaces; the text is cut to ``limit`` characters with
    ``...``.
    """
    text = text if isinstance(text, str) else str(text)
    text = text.replace("\n", " ").replace("\t", " ")
    if not text.isprintable():
        text = "".join("?" if not ch.isprintable() and unicodedata.category(ch) in _HIDDEN
                       else ch for ch in text)
    return text if len(text) <= limit else text[: limit - 3] + "..."
