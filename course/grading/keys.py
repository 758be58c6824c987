"""Instructor answer keys and the secret seed: ``python -m course keys --out FILE``.

What a key file is for
----------------------
The catalogue (``course/grading/catalogue``) holds the right option of every choice and
classification item, and the reference of every value item is computed from the course:
all of it ships in the package every student installs. That is acceptable for the
instant ``check``; a student could read it anyway. For graded work two things help, and
the grader says in every report which are in force:

* **Keys** (``--keys FILE``): the grader judges the choice, classification and value
  items against the file's answers, not the package's. The file is JSON written by
  :func:`write_keys` from the instructor's checkout. It protects the answers only as far
  as they are *not also in the package the students have*: an instructor who keeps the
  published catalogue's answers gains nothing but a record of them; one who changes the
  answers, the options or the items (an instructor's catalogue through
  ``COURSE_GRADING_CATALOGUES``, kept off the students' machines) gets keys no student
  can read, because the file never enters the sandbox (and the grader refuses to read it
  from any answer, see below).
* **A secret seed** (``--seed N``, or the key file's ``seed``): the function items'
  drawn inputs come from it, so outputs computed at home for the public inputs (seeded
  from the item id) are worth nothing. The fixed edge cases of the chapter stay.

Whatever the mode, while the grader runs an answer the catalogue, the key file and the
folders the sandbox masks cannot be read from it (an empty folder in the sandbox, and a
Landlock rule where the kernel has it: :func:`course.grading.tripwires.hide_files`), so
``registry.get_item(...).expected`` called inside an answer finds nothing to return.
"""

import argparse
import json
import os
import pathlib
import secrets
import sys

__all__ = ["FORMAT", "Keys", "KeysError", "export_keys", "load_keys", "main_keys",
           "write_keys"]

#: The ``format`` field of a key file.
FORMAT = "course-grading-keys/1"


class KeysError(ValueError):
    """A key file that cannot be used; the message names the file and the rule."""


def export_keys(items, seed=None):
    """The key file's content for ``items``: every choice and value answer, and a seed.

    Parameters
    ----------
    items : iterable of Item
        Usually :func:`course.grading.registry.all_items` of the instructor's checkout.
    seed : int, optional
        The secret seed; a fresh 64-bit one by default.
    """
    from course.grading.wire import EncodingError, encode

    answers = {}
    for item in items:
        if item.kind in ("choice", "value"):
            try:
                answers[item.id] = {"kind": item.kind, "answer": encode(item.expected)}
            except EncodingError:  # too large for the wire: judged by the package's
                continue
    return {"format": FORMAT, "seed": secrets.randbits(64) if seed is None else int(seed),
            "answers": answers}


def write_keys(path, items, seed=None):
    """Write the key file (mode 0600: the instructor's alone) and return its content."""
    data = export_keys(items, seed)
    text = json.dumps(data, indent=1, sort_keys=True) + "\n"
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "w", encoding="utf-8") as stream:
        stream.write(text)
    return data


class Keys:
    """A loaded key file: :meth:`apply` gives an item its key, when the file has one."""

    def __init__(self, path, seed, answers):
        self.path = path
        self.seed = seed
        self.answers = answers

    def apply(self, item):
        """The item judged against the file's answer (the item itself when none)."""
        from course.grading.wire import decode

        entry = self.answers.get(item.id)
        if entry is None or item.kind != entry.get("kind"):
            return item
        return item.keyed(decode(entry["answer"]))


def load_keys(path):
    """Read a key file written by :func:`write_keys`.

    Raises
    ------
    KeysError
        When the file cannot be read or is not a key file.
    """
    path = os.path.realpath(path)
    try:
        data = json.loads(pathlib.Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise KeysError(f"--keys {path}: cannot read the key file ({exc})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise KeysError(f"--keys {path}: not a key file (write one with python -m course "
                        "keys --out FILE)")
    seed, answers = data.get("seed"), data.get("answers")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int)
                             or seed < 0):
        raise KeysError(f"--keys {path}: the seed must be a whole number >= 0")
    if not isinstance(answers, dict) or not all(
            isinstance(v, dict) and v.get("kind") in ("choice", "value") and "answer" in v
            for v in answers.values()):
        raise KeysError(f"--keys {path}: answers must map item ids to "
                        '{"kind": "choice" or "value", "answer": ...}')
    return Keys(path, seed, answers)


def main_keys(argv=None):
    """Entry point of ``python -m course keys``; returns the exit status."""
    from course.grading.registry import all_items

    parser = argparse.ArgumentParser(
        prog="python -m course keys",
        description="Write the instructor's answer keys and a secret seed for "
                    "python -m course grade --keys FILE (keep the file off the "
                    "students' machines).")
    parser.add_argument("--out", required=True, metavar="FILE",
                        help="the key file to write (JSON, mode 0600)")
    parser.add_argument("--seed", type=int, metavar="N",
                        help="the secret seed of the drawn inputs (default: a fresh one)")
    args = parser.parse_args(argv)
    if args.seed is not None and args.seed < 0:
        parser.error("--seed must be a whole number >= 0")
    data = write_keys(args.out, all_items(), args.seed)
    print(f"wrote {len(data['answers'])} answer keys and a secret seed to {args.out}",
          file=sys.stderr)
    return 0
