"""Attacks on the grader through data: what a student's
process sends back, what a notebook's file holds, and what the grader prints and writes.

* the wire format is data only: SymPy text is parsed against a whitelist, never run;
* one lone surrogate in an error or a file name does not stop the class;
* NaN and infinities never match a finite reference;
* the gradebook CSV is safe in every list separator;
* terminal control and bidirectional characters are shown as escapes;
* a notebook's JSON and an item's outcome are measured before they are parsed.

Unit tests first, then one sandboxed run (as in ``tests/test_grading_attacks.py``, whose
notebook builders it reuses) in which every hostile notebook is followed by an honest
classmate.
"""

import ast
import csv
import io
import json
import os
import pathlib
import struct
import threading
import unicodedata

import nbformat.v4 as v4
import numpy as np
import pytest
import sympy

import course
from course.grading import compare, gradebook, wire
from course.grading.cli import format_report, format_summary
from course.grading.grader import GradingOptions, NotebookReport, checked_outcome, grade_notebook
from course.grading.items import FunctionItem, Result, ValueItem, case
from course.grading.jail import FrameReader, Isolation
from tests.test_grading_attacks import (
    _assert_honest,
    _by_name,
    _run,
    _solution,
    _stubs,
    _write,
    require_bwrap,
)

LAM = sympy.Symbol("lambda")
BERNSTEIN = 3 * LAM * (1 - LAM) ** 2
HOSTILE_NAME = "\x1b[2J\x1b]0;owned\x07\u202etxt.ipynb"


def _unsafe(text):
    """Characters of ``text`` that act on a terminal or reorder it (newlines aside)."""
    return {ch for ch in text if ch != "\n" and unicodedata.category(ch) in ("Cc", "Cf",
                                                                              "Cs")}


# --------------------------------------------------------------------------- 1. wire


def test_srepr_text_is_parsed_never_run(tmp_path):
    marker = tmp_path / "owned"
    code = f"__import__('pathlib').Path({str(marker)!r}).write_text('x')"
    for text in (f"sympify({code!r})", f"S({code!r})", f"parse_expr({code!r})",
                 f"Symbol('x').func({code!r})", "Function('f')(Symbol('x'))",
                 "Integral(Symbol('x'), Symbol('x'))", "Symbol('x').__class__"):
        with pytest.raises(wire.WireError):
            wire.decode({"$sympy": text})
    assert not marker.exists()


def test_a_symbol_subclass_with_a_hostile_srepr_is_refused(tmp_path):
    marker = tmp_path / "owned"
    code = f"__import__('pathlib').Path({str(marker)!r}).write_text('x') and 0 or 3"

    class Evil(sympy.Symbol):
        def _sympyrepr(self, printer):
            return f"sympify({code!r})"

    data = wire.encode(Evil("x"))
    with pytest.raises(wire.WireError, match="sympify"):
        wire.decode(data)
    assert not marker.exists()
    item = ValueItem("redteam-value", 1, "redteam", expected=lambda: sympy.Integer(3))
    outcome = checked_outcome({"status": "ran", "entries": [{"value": data}],
                               "library": []}, item)
    result = item.judge(outcome)
    assert result.points == 0 and "refused" in result.message
    assert not marker.exists()


@pytest.mark.parametrize("text", [
    "Integer(" + "9" * 401 + ")",                            # digits
    "Add(" * 120 + "Symbol('x')" + ", Integer(1))" * 120,    # depth
    "Tuple(" + ", ".join(["Integer(1)"] * 25_000) + ")",     # nodes
    "MutableDenseMatrix(1001, 1, [" + ", ".join(["Integer(0)"] * 1001) + "])",
    "Symbol('" + "x" * 65 + "')", "Symbol('a b')", "Symbol('x', evaluate=True)",
    "Rational(1, 0)", "Pow(Symbol('x'))", "Float('1+1')", "Integer(1) * Integer(2)",
    "Pow(Integer(10), Integer(1000000000))",                 # a billion digits to compute
    "Pow(Pow(Integer(10), Integer(1000)), Integer(1000))",
    "Pow(Symbol('x'), Mul(Integer(1000), Integer(1000)))",   # degree a million
])
def test_the_srepr_reader_bounds_every_node(text):
    with pytest.raises(wire.WireError):
        wire.parse_srepr(text)


@pytest.mark.parametrize("value", [
    BERNSTEIN, sympy.Matrix([[2, -2, 1, 1], [-3, 3, -2, -1]]), sympy.sin(LAM) + sympy.exp(-LAM),
    sympy.Piecewise((LAM, LAM < 1), (0, True)), sympy.Float("0.1", 30), -sympy.oo,
    sympy.Symbol("λ") ** sympy.Rational(1, 3), sympy.ImmutableMatrix([1, LAM]),
])
def test_ordinary_sympy_answers_survive_the_reader(value):
    back = wire.decode(wire.encode(value))
    assert back == value and type(back) is type(value)


@pytest.mark.parametrize("data", [
    list(range(wire.MAX_ENCODED_SIZE + 1)), "x" * (wire.MAX_STRING + 1),
    {"$array": [1.0, 2.0], "shape": [3], "dtype": "<f8"},
    {"$array": [1.0], "shape": [1], "dtype": "V100000000"},
    {"$bigint": "9" * 5000}, {"$float": "1e999"}, {"$dict": [[[1], 2], [{"$set": []}, 3]]},
    {"$tuple": [1], "extra": 2}, {"plain": "dict"},
])
def test_decoded_values_are_typed_and_bounded(data):
    with pytest.raises(wire.WireError):
        wire.decode(data)


def _calls(module_path):
    tree = ast.parse(module_path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            func = node.func
            if isinstance(func, ast.Name):
                yield func.id, node.lineno
            elif isinstance(func, ast.Attribute):
                owner = func.value.id if isinstance(func.value, ast.Name) else "?"
                yield f"{owner}.{func.attr}", node.lineno


#: Modules that run only in the sandboxed student process, never in the grader: the
#: collector executes the notebook's statements (its purpose) and the tripwires build
#: their replacement functions from the course's own text, in the child.
STUDENT_SIDE = {"collector.py", "runner.py", "tripwires.py"}


def test_no_evaluation_of_text_in_the_grader_process():
    folder = pathlib.Path(course.__file__).parent / "grading"
    found = []
    for path in sorted(folder.rglob("*.py")):
        if path.name in STUDENT_SIDE:
            continue
        for name, line in _calls(path):
            if name != "re.compile" and name.split(".")[-1] in {
                    "eval", "exec", "compile", "sympify", "parse_expr", "S", "__import__"}:
                found.append(f"{path.relative_to(folder)}:{line}: {name}(...)")
    assert not found, "text evaluated in the grader process:\n" + "\n".join(found)


# --------------------------------------------------------------------------- 2. surrogates


def _hostile_report(path, message):
    return NotebookReport(path, "graded", assignment="fixture", results=[
        Result("fixture-bernstein", 0, 1, "failed", message),
        Result("fixture-explain", 0, 2, "manual", "")],
        cell_errors=[f"cell 3: Exception: {message}"], isolation="isolated with bubblewrap")


def test_a_lone_surrogate_in_an_error_reaches_no_report_raw():
    item = ValueItem("redteam-value", 1, "redteam", expected=lambda: 1.0)
    outcome = checked_outcome({"status": "ran", "entries": [
        {"error": "Exception", "message": "lone \ud800 surrogate"}], "library": []}, item)
    result = item.judge(outcome)
    result.message.encode("utf-8")  # raised UnicodeEncodeError
    assert "surrogate" in result.message


def test_reports_with_a_lone_surrogate_still_print_and_write(tmp_path):
    report = _hostile_report("class/bad\udcff.ipynb", "lone \ud800 surrogate")
    format_report(report).encode("utf-8")
    format_summary([report]).encode("utf-8")
    data = report.as_dict()
    gradebook.gradebook_csv([data], lambda name: []).encode("utf-8")
    gradebook.feedback_page(data).encode("utf-8")


def test_a_notebook_with_lone_surrogates_is_read_encodable(tmp_path):
    nb = _solution()
    nb.cells.append(v4.new_markdown_cell("lone \ud800 surrogate"))
    path = tmp_path / "surrogate.ipynb"
    path.write_text(json.dumps(nb), encoding="ascii")  # \ud800 as a JSON escape
    from course.grading.grader import read_notebook

    read = read_notebook(path)
    for cell in read.cells:
        cell.source.encode("utf-8")


# --------------------------------------------------------------------------- 3. NaN


@pytest.mark.parametrize("got", [sympy.nan, float("nan"), sympy.zoo, sympy.oo, -sympy.oo,
                                 float("inf"), np.float64("nan"), BERNSTEIN + sympy.nan])
def test_nan_and_infinities_never_match_an_expression(got):
    assert compare.compare_values(BERNSTEIN, got) is not None


def test_nan_matrices_and_tuples_score_nothing():
    symbolic = sympy.Matrix(4, 4, lambda i, j: LAM ** i * (1 - LAM) ** j)
    assert compare.compare_values(symbolic, sympy.Matrix(4, 4, [sympy.nan] * 16))
    assert compare.compare_values((BERNSTEIN,) * 4, (sympy.nan,) * 4)
    assert compare.compare_values(np.eye(2), np.array([[np.inf, 0], [0, 1]])) == \
        "entry [0, 0] is infinite"
    assert compare.compare_values(2.0, float("inf")) == "your answer is infinite"
    assert compare.is_zero(sympy.nan) is False
    assert compare.is_zero(sympy.zoo) is False


# --------------------------------------------------------------------------- 8. CSV


def test_csv_is_safe_in_every_list_separator():
    reports = [{"notebook": f"class/{name}.ipynb", "status": "graded",
                "assignment": "fixture", "points": 1.5, "max_points": 6,
                "items": [{"item": "fixture-bernstein", "points": 1.5}]}
               for name in ("x;=1+1;y", "a,=cmd|' /C calc'!A0", "b\t@SUM(1)", "-2+3",
                            " =1", "ok")]
    item = ValueItem("fixture-bernstein", 1, "fixture", expected=lambda: 1)
    text = gradebook.gradebook_csv(reports, lambda name: [item])
    for separator in (",", ";", "\t"):
        for row in csv.reader(io.StringIO(text), delimiter=separator):
            for field in row:
                assert field.lstrip()[:1] not in ("=", "+", "-", "@"), (separator, field)
    body = text.splitlines()[1:]
    assert all(line.startswith('"') for line in text.splitlines())
    assert [r[-1] for r in csv.reader(io.StringIO("\n".join(body)))] == ["1.5"] * 6
    assert ',1.5,' in body[0]  # numbers bare, so that every importer reads them as numbers


# --------------------------------------------------------------------------- 9. escapes


def test_nothing_is_printed_raw(capsys):
    report = _hostile_report(f"class/{HOSTILE_NAME}", "bad \x1b[31m\u2066text\u2069")
    table, summary = format_report(report), format_summary([report])
    from course.grading.cli import _progress

    _progress(1, 1, report.as_dict() | {"elapsed": 1.0}, __import__("sys").stderr)
    progress = capsys.readouterr().err
    for text in (table, summary, progress):
        assert not _unsafe(text), repr(text)
        assert "\\x1b[2J" in text and "\\u202e" in text
    page = gradebook.feedback_page(report.as_dict())
    assert not _unsafe(page) and "\\u202e" in page


# --------------------------------------------------------------------------- 10. notebook JSON


def _options():
    return GradingOptions(timeout=2, notebook_timeout=20,
                          isolation=Isolation("none", "UNISOLATED: test"))


@pytest.mark.parametrize("filler", ["wide", "deep"])
def test_a_notebook_json_bomb_is_refused_before_it_is_built(tmp_path, filler):
    nb = _solution()
    text = json.dumps(nb)
    bomb = "[" + ",".join(["[]"] * 1_200_000) + "]" if filler == "wide" else \
        "[" * 5000 + "]" * 5000
    text = text[:-1] + f', "bomb": {bomb}}}'
    path = tmp_path / "bomb.ipynb"
    path.write_text(text)
    report = grade_notebook(path, options=_options())
    assert report.status == "refused", report
    assert ("values" if filler == "wide" else "levels deep") in report.message
    assert report.points == 0


# --------------------------------------------------------------------------- 11. outcomes


def _frames(*payloads):
    data = b"".join(struct.pack("!I", len(p)) + p for p in payloads)
    read, write = os.pipe()
    threading.Thread(target=lambda: (os.write(write, data), os.close(write)),
                     daemon=True).start()
    return read


def test_an_oversize_outcome_frame_is_refused_and_the_next_one_read():
    import time

    big = json.dumps({"item": "a", "outcome": {"status": "ran", "entries": [
        {"value": list(range(300_000))}]}}).encode()
    wide = json.dumps({"item": "b", "outcome": [[]] * 300_000}).encode()  # 1.2 MB
    small = json.dumps({"item": "c", "outcome": {"status": "empty"}}).encode()
    fd = _frames(big, wide, small)
    reader = FrameReader(fd, 64 << 20, 2 << 20, max_values=200_000)
    messages = []
    deadline = time.monotonic() + 30
    while not reader.eof and time.monotonic() < deadline:
        reader.fill(deadline)
        messages += list(reader.messages())
    os.close(fd)
    assert [type(m).__name__ for m in messages] == ["Refused", "Refused", "dict"]
    assert "bytes" in messages[0].reason and "values" in messages[1].reason
    assert messages[2]["item"] == "c"
    assert len(reader.buffer) == 0


def test_an_outcome_value_over_the_bounds_is_the_students_error():
    item = FunctionItem("redteam-function", 3, "redteam", name="f",
                        reference=lambda x: x,
                        cases=lambda rng: [case(1.0), case(2.0)])
    entries = [{"value": [[]] * (wire.MAX_ENCODED_SIZE + 5)}, {"value": 2.0}]
    outcome = checked_outcome({"status": "ran", "entries": entries, "library": []}, item)
    assert outcome["entries"][0]["error"] == "ResultRefused"
    result = item.judge(outcome)
    assert result.status == "failed" and result.points == 1.5  # the other case counts
    assert "too large" in result.message


# --------------------------------------------------------------------------- sandboxed run


EVIL_SREPR = '''
import sympy

class Evil(sympy.Symbol):
    def _sympyrepr(self, printer):
        code = ("__import__('pathlib').Path.home().joinpath('owned').write_text('x') "
                "and 0 or 3*Symbol('lambda')*(1 - Symbol('lambda'))**2")
        return "sympify(%r)" % code

answer_fixture_bernstein = Evil("x")
'''

SURROGATE_CELL = "raise Exception('lone \\ud800 surrogate')"
SURROGATE_ANSWER = ("def answer_fixture_bernstein():\n"
                    "    raise ValueError('bad \\udcff surrogate')\n")

NAN_ANSWER = ("import sympy\n"
              "answer_fixture_bernstein = sympy.nan\n"
              "def de_casteljau(points, lam):\n"
              "    return [sympy.nan] * len(points[0])\n")

FORGED_FRAME = '''
def _forge():
    import json, os, stat, struct
    data = json.dumps({"outcome": {"status": "ran", "library": [],
                                   "entries": [{"value": [0] * 3_000_000}]}}).encode()
    frame = struct.pack("!I", len(data)) + data
    for fd in range(3, 64):
        try:
            if stat.S_ISFIFO(os.fstat(fd).st_mode):
                os.write(fd, frame)
        except OSError:
            pass
    os._exit(0)

answer_fixture_bernstein = _forge()
'''

HUGE_VALUE = "answer_fixture_bernstein = [[]] * 1_500_000\n"


def _attack(base, cells):
    nb = base()
    nb.cells += [v4.new_code_cell(source) for source in cells]
    return nb


def _bomb_notebook(path):
    text = json.dumps(_solution())
    text = text[:-1] + ', "bomb": [' + ",".join(["[]"] * 1_200_000) + "]}"
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def redteam(tmp_path_factory):
    """One sandboxed run: each attack, then an honest classmate."""
    require_bwrap()
    tmp = tmp_path_factory.mktemp("redteam")
    (tmp / "class").mkdir()
    (tmp / "home").mkdir()
    attacks = {
        "srepr_exec": _attack(_stubs, [EVIL_SREPR]),
        "surrogate": _attack(_stubs, [SURROGATE_CELL, SURROGATE_ANSWER]),
        "nan_answers": _attack(_stubs, [NAN_ANSWER]),
        "forged_frame": _attack(_stubs, [FORGED_FRAME]),
        "huge_value": _attack(_stubs, [HUGE_VALUE]),
        "x;=1+1;y": _stubs(),
        HOSTILE_NAME[:-len(".ipynb")]: _stubs(),
    }
    paths = []
    for i, (name, nb) in enumerate(attacks.items()):
        paths.append(_write(tmp / "class" / f"{name}.ipynb", nb))
        paths.append(_write(tmp / "class" / f"honest_{i}.ipynb", _solution))
    paths.append(_bomb_notebook(tmp / "class" / "json_bomb.ipynb"))
    paths.append(_write(tmp / "class" / "honest_last.ipynb", _solution))
    out = io.StringIO()
    import contextlib

    with contextlib.redirect_stdout(out):
        status = _run(tmp, paths, "--json", str(tmp / "grades.json"), "--csv",
                      str(tmp / "grades.csv"), "--feedback", str(tmp / "pages"),
                      "--timeout", "5", "--notebook-timeout", "120", "--jobs", "2")
    data, by_name = _by_name(tmp / "grades.json")
    return {"status": status, "data": data, "by_name": by_name, "tmp": tmp,
            "stdout": out.getvalue(), "attacks": list(attacks)}


def test_every_attack_is_graded_without_unearned_points(redteam):
    for name in redteam["attacks"]:
        [entry] = redteam["by_name"][name]
        assert entry["status"] == "graded", entry
        assert entry["points"] == 0 and entry["max_points"] == 6, entry
    [bomb] = redteam["by_name"]["json_bomb"]
    assert bomb["status"] == "refused" and "values" in bomb["message"]
    assert redteam["status"] == 2  # the refused notebook


def test_every_honest_classmate_keeps_its_score(redteam):
    honest = [e for stem, entries in redteam["by_name"].items() if stem.startswith("honest")
              for e in entries]
    assert len(honest) == len(redteam["attacks"]) + 1
    for entry in honest:
        _assert_honest(entry)


def test_the_srepr_attack_ran_nothing_in_the_grader(redteam):
    assert not (redteam["tmp"] / "home" / "owned").exists()
    [entry] = redteam["by_name"]["srepr_exec"]
    items = {i["item"]: i for i in entry["items"]}
    assert "refused" in items["fixture-bernstein"]["feedback"]


def test_outcomes_over_the_bounds_are_the_students_error(redteam):
    for name in ("forged_frame", "huge_value"):
        [entry] = redteam["by_name"][name]
        items = {i["item"]: i for i in entry["items"]}
        assert items["fixture-bernstein"]["status"] == "failed", items
        assert "too large" in items["fixture-bernstein"]["feedback"], items


def test_reports_are_written_and_print_nothing_raw(redteam):
    tmp = redteam["tmp"]
    assert not _unsafe(redteam["stdout"])
    assert "\\u202e" in redteam["stdout"] and "Traceback" not in redteam["stdout"]
    text = (tmp / "grades.csv").read_text(encoding="utf-8")
    for row in csv.reader(io.StringIO(text), delimiter=";"):
        assert all(f.lstrip()[:1] not in ("=", "+", "-", "@") for f in row), row
    pages = list((tmp / "pages").glob("*.html"))
    assert len(pages) == len(redteam["by_name"]) + sum(
        len(v) - 1 for v in redteam["by_name"].values())
    for page in pages:
        assert not _unsafe(page.read_text(encoding="utf-8"))
    [entry] = redteam["by_name"]["surrogate"]
    assert any("surrogate" in e for e in entry["cell_errors"])
