"""``python -m course similarity``: which students' answer cells are alike, for a person to read.

``similarity NOTEBOOK... --out DIR [--json FILE] [--exercise FILE] [--threshold T]``

Each notebook's code cells, less the cells the exercise notebook gives unchanged, are
the student's answers. They are compared pair by pair with ``copydetect``'s winnowing
(Schleimer, Wilkerson and Aiken's document fingerprints, as in MOSS): the code is
tokenised with Pygments, every name becomes one placeholder (so renaming the variables
changes nothing) and comments and layout are dropped; the fingerprints of the
exercise's own code (``exercises/<assignment>.ipynb``, the generated notebook, or
``--exercise``) are the *boilerplate* and never count. A pair's score is the larger of
the two shares of each student's answer found in the other's; the pairs at or above
``--threshold`` (default 0.8) are *flagged*.

``DIR/index.html`` shows the flagged pairs side by side, the shared passages marked,
everything escaped, with no external resource; ``--json`` lists every compared pair
with its score and whether it was flagged. Nothing leaves this machine. A high score
is a reason to read the two notebooks, not a verdict: short answers to the same small
exercise are alike by nature.
"""

import argparse
import html
import io
import itertools
import json
import pathlib
import sys

__all__ = ["DEFAULT_THRESHOLD", "Submission", "compare", "main_similarity", "report_html"]

DEFAULT_THRESHOLD = 0.8
#: copydetect's noise threshold (k, in characters of filtered code) and its window.
NOISE = 25
GUARANTEE = 30


class Submission:
    """One student's answer code, ready to compare."""

    def __init__(self, name, code, boilerplate=()):
        from copydetect import CodeFingerprint

        self.name = name
        self.code = code
        self.fingerprint = CodeFingerprint(name, NOISE, GUARANTEE - NOISE + 1,
                                           boilerplate=list(boilerplate),
                                           fp=io.StringIO(code), language="python")


def _code_cells(path):
    from course.grading.grader import read_notebook

    nb = read_notebook(path)
    return nb, [cell.source for cell in nb.cells if cell.cell_type == "code"]


def answer_code(cells, given):
    """The student's code: the code cells that are not one of the exercise's cells unchanged."""
    given = {cell.strip() for cell in given}
    return "\n\n".join(cell for cell in cells if cell.strip() and cell.strip() not in given)


def boilerplate_hashes(given):
    """The winnowing fingerprints of the exercise's own code (never counted)."""
    from copydetect import CodeFingerprint

    code = "\n\n".join(given)
    if not code.strip():
        return []
    fingerprint = CodeFingerprint("exercise", NOISE, GUARANTEE - NOISE + 1,
                                  fp=io.StringIO(code), language="python")
    return list(fingerprint.hashes)


def compare(submissions, threshold=DEFAULT_THRESHOLD):
    """Every pair's score, highest first: ``[{"a", "b", "score", "share_a", "share_b", ...}]``."""
    from copydetect import compare_files

    pairs = []
    for first, second in itertools.combinations(submissions, 2):
        overlap, (share_a, share_b), slices = compare_files(first.fingerprint,
                                                            second.fingerprint)
        score = float(max(share_a, share_b))
        pairs.append({"a": first.name, "b": second.name, "score": round(score, 4),
                      "share_a": round(float(share_a), 4),
                      "share_b": round(float(share_b), 4),
                      "overlap_tokens": int(overlap), "flagged": bool(score >= threshold),
                      "_slices": slices})
    pairs.sort(key=lambda p: (-p["score"], p["a"], p["b"]))
    return pairs


def _marked(code, slices):
    """The code as escaped HTML with the shared passages in ``<mark>``."""
    if len(slices) == 0 or len(slices[0]) == 0:
        return html.escape(code)
    out, at = [], 0
    for start, end in sorted(zip(slices[0], slices[1], strict=True)):
        start, end = max(int(start), at), int(end)
        if end <= start:
            continue
        out += [html.escape(code[at:start]), "<mark>", html.escape(code[start:end]),
                "</mark>"]
        at = end
    out.append(html.escape(code[at:]))
    return "".join(out)


def report_html(pairs, submissions, threshold, skipped=()):
    """The HTML page of the flagged pairs, side by side (every text escaped)."""
    e = html.escape
    code = {s.name: s.code for s in submissions}
    flagged = [p for p in pairs if p["flagged"]]
    parts = ["<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">",
             "<title>Similar answers</title><style>"
             "body{font-family:sans-serif;margin:2em}"
             ".pair{display:grid;grid-template-columns:1fr 1fr;gap:1em}"
             "pre{background:#f6f6f6;padding:.5em;overflow:auto;white-space:pre-wrap}"
             "mark{background:#ffd580}</style></head><body>",
             "<h1>Similar answers</h1>",
             f"<p>{len(submissions)} notebooks, {len(pairs)} pairs compared; "
             f"{len(flagged)} at or above the threshold {threshold:g}. The exercise's own "
             "code is not counted; renamed variables count as the same code. Marked "
             "passages are shared. A high score is a reason to read both notebooks, not "
             "a verdict.</p>"]
    if skipped:
        parts.append("<h2>Not compared</h2><ul>" + "".join(
            f"<li>{e(name)}: {e(reason)}</li>" for name, reason in skipped) + "</ul>")
    for number, pair in enumerate(flagged, 1):
        slices = pair["_slices"]
        parts += [f"<h2 id=\"pair-{number}\">{e(pair['a'])} and {e(pair['b'])}: "
                  f"{pair['score']:.2f}</h2>",
                  f"<p>{100 * pair['share_a']:.0f}% of {e(pair['a'])}'s answers are in "
                  f"{e(pair['b'])}'s; {100 * pair['share_b']:.0f}% the other way.</p>",
                  "<div class=\"pair\">",
                  f"<div><h3>{e(pair['a'])}</h3><pre>{_marked(code[pair['a']], slices[0])}"
                  "</pre></div>",
                  f"<div><h3>{e(pair['b'])}</h3><pre>{_marked(code[pair['b']], slices[1])}"
                  "</pre></div>", "</div>"]
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


def _exercise_cells(nbs, exercise):
    """The given code cells: from ``--exercise`` or the generated exercise notebook."""
    from course._paths import ROOT as root
    from course.grading.grader import detect_assignment

    if exercise:
        return _code_cells(exercise)[1]
    names = {detect_assignment(nb, path) for path, nb in nbs}
    names.discard(None)
    given = []
    for name in sorted(names):
        path = root / "exercises" / f"{name}.ipynb"
        if path.is_file():
            given += _code_cells(path)[1]
    return given


def _unique_names(paths):
    """Short distinct labels: the file stems; the student folders of nbgrader's layout
    (``submitted/<student>/<exercise>/<exercise>.ipynb``) when the stems are all alike;
    else the paths."""
    from course.grading import gradebook

    for labels in ([p.stem for p in paths],
                   [gradebook.student_id({"notebook": str(p), "assignment": p.stem})
                    for p in paths]):
        if len(set(labels)) == len(labels):
            return labels
    return [str(p) for p in paths]


def main_similarity(argv=None):
    """Entry point of ``python -m course similarity``; returns the exit status."""
    from course.grading import gradebook
    from course.grading.grader import Unreadable

    parser = argparse.ArgumentParser(
        prog="python -m course similarity",
        description="Compare the students' answer cells (copydetect's winnowing, the "
                    "exercise's code ignored) and report the similar pairs. Nothing is "
                    "uploaded.")
    parser.add_argument("notebooks", nargs="+", metavar="NOTEBOOK")
    parser.add_argument("--out", required=True, metavar="DIR",
                        help="write DIR/index.html: the flagged pairs side by side")
    parser.add_argument("--json", metavar="FILE",
                        help="write every compared pair with its score and flag")
    parser.add_argument("--exercise", metavar="FILE",
                        help="the exercise notebook whose code is given (default: "
                             "exercises/<detected assignment>.ipynb)")
    parser.add_argument("--threshold", type=float, default=DEFAULT_THRESHOLD, metavar="T",
                        help=f"flag pairs with this score or more (default "
                             f"{DEFAULT_THRESHOLD:g}, from 0 to 1)")
    args = parser.parse_args(argv)
    if not 0 < args.threshold <= 1:
        parser.error("--threshold must be above 0 and at most 1")
    paths = [pathlib.Path(p) for p in args.notebooks]
    out = pathlib.Path(args.out)
    if out.is_symlink() or (out.exists() and not out.is_dir()):
        print(f"python -m course similarity: --out {out}: not a folder", file=sys.stderr)
        return 2
    read, skipped = [], []
    for path, label in zip(paths, _unique_names(paths), strict=True):
        try:
            nb, cells = _code_cells(path)
        except Unreadable as exc:
            skipped.append((label, str(exc)))
            continue
        read.append((path, nb, cells, label))
    try:
        given = _exercise_cells([(p, nb) for p, nb, _, _ in read], args.exercise)
    except Unreadable as exc:
        print(f"python -m course similarity: --exercise: {exc}", file=sys.stderr)
        return 2
    boilerplate = boilerplate_hashes(given)
    submissions = [Submission(label, answer_code(cells, given), boilerplate)
                   for _, _, cells, label in read]
    pairs = compare(submissions, args.threshold)
    protected = [str(p.resolve()) for p in paths]
    try:
        out.mkdir(parents=True, exist_ok=True)
        gradebook.safe_write(str(out / "index.html"),
                             report_html(pairs, submissions, args.threshold, skipped),
                             (".html",), protected)
        if args.json:
            public = [{k: v for k, v in p.items() if not k.startswith("_")} for p in pairs]
            gradebook.safe_write(args.json, json.dumps(
                {"threshold": args.threshold, "pairs": public,
                 "skipped": [{"notebook": n, "reason": r} for n, r in skipped]},
                indent=1, ensure_ascii=False) + "\n", (".json",), protected)
    except (gradebook.OutputRefused, OSError) as exc:
        print(f"python -m course similarity: {exc}", file=sys.stderr)
        return 2
    flagged = [p for p in pairs if p["flagged"]]
    print(f"{len(submissions)} notebooks, {len(pairs)} pairs; {len(flagged)} at or above "
          f"{args.threshold:g}")
    for pair in flagged:
        print(f"   {pair['score']:.2f}  {pair['a']}  {pair['b']}")
    print(f"report: {out / 'index.html'}")
    return 0
