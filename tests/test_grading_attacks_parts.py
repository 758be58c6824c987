"""The parts the attack tests rely on, one by one (fast: no notebook is run here).

The statements that rebuild an answer (:mod:`course.grading.definitions`), the checks on
what comes back from a student's process (:func:`course.grading.grader.checked_outcome`),
student text made printable, the report writer and the gradebook
(:mod:`course.grading.gradebook`), and the sandbox's command line
(:mod:`course.grading.jail`).
"""

import csv
import io
import os

import pytest

from course.grading import gradebook
from course.grading.definitions import parse_cells, select
from course.grading.grader import checked_outcome, clean_text
from course.grading.items import FunctionItem, ValueItem, case


def _chosen(cells, name):
    statements = parse_cells(list(enumerate(cells)))
    return [s.cell for s in select(statements, [name])]


def test_an_answer_takes_its_definitions_and_nothing_else():
    cells = ["import numpy as np\nimport os",
             "SCALE = 2",
             "def helper(x):\n    return SCALE * np.asarray(x)",
             "def answer(points, lam):\n    return helper(points)[0] * lam",
             "print(answer([1], 2))\ncheck('x', answer)",
             "import course.bezier\ncourse.bezier.bernstein = None",
             "while True:\n    pass",
             "os.system('rm -rf /')"]
    assert _chosen(cells, "answer") == [0, 1, 2, 3]


def test_mutations_loops_and_globals_that_build_a_value_are_kept():
    cells = ["TABLE = []",
             "for k in range(3):\n    TABLE.append(k)",
             "TABLE[0] = 10",
             "def fill():\n    global EXTRA\n    EXTRA = 5",
             "fill()",
             "def answer():\n    return TABLE, EXTRA",
             "other = [TABLE]"]
    assert _chosen(cells, "answer") == [0, 1, 2, 3, 4, 5]


def test_locals_do_not_pull_in_unrelated_top_level_code():
    cells = ["points = expensive()",  # a global with the same name as a parameter
             "def answer(points):\n    level = points\n    return [p for p in level]"]
    assert _chosen(cells, "answer") == [1]


def test_ipython_syntax_and_broken_cells():
    cells = ["%matplotlib inline\nimport numpy as np",
             "files = !ls\nX = 1",
             "%%time\ndef answer():\n    return X",
             "%%bash\necho hi",
             "def answer(:\n"]
    assert _chosen(cells, "answer") == [1, 2]
    assert parse_cells([(0, "x = (" * 200_000)]) == []  # too deep to parse: skipped


def _function_item():
    return FunctionItem("parts-f", 1, "parts", name="f", reference=lambda x: x,
                        cases=lambda rng: [case(1.0), case(2.0)],
                        forbidden=["course.bezier:BezierCurve"])


def test_checked_outcome_keeps_only_well_formed_fields():
    item = _function_item()
    raw = {"status": "ran", "entries": [{"value": 1.0, "extra": "x"}], "timed_out": 1,
           "library": [], "time_limit": 1e9, "injected": True}
    assert checked_outcome(raw, item)["status"] == "harness_error"  # two keys in an entry
    raw["entries"] = [{"value": 1.0}, {"error": "ValueError", "message": "a\nb\x1b"}]
    clean = checked_outcome(raw, item)
    assert clean["entries"][1] == {"error": "ValueError", "message": "a b?"}
    assert clean["timed_out"] is False and clean["time_limit"] == item.time_limit
    assert "injected" not in clean
    for bad in ({"status": "ran", "entries": [{"value": 1}] * 3},  # more than the cases
                {"status": "ran", "entries": [{"library": "os:system"}]},
                {"status": "ran", "entries": [], "library": ["course.grading:check"]},
                {"status": "passed"}, ["status", "ran"], None):
        assert checked_outcome(bad, item)["status"] == "harness_error", bad
    value = ValueItem("parts-v", 1, "parts", expected=lambda: 1)
    assert checked_outcome({"status": "ran", "entries": [{"value": 1}, {"value": 2}]},
                           value)["status"] == "harness_error"


def test_a_forged_value_is_judged_like_a_returned_one():
    item = _function_item()
    outcome = checked_outcome({"status": "ran", "entries": [{"value": 1.0},
                                                            {"value": 3.0}]}, item)
    assert item.judge(outcome).status == "failed"


def test_clean_text_makes_one_short_line():
    assert clean_text("a\nb\r\x1b[2J\u202ec\t", 100) == "a b??[2J?c "
    assert len(clean_text("x" * 1000, 50)) == 50


def test_safe_write_refuses_links_code_and_other_files(tmp_path):
    target = tmp_path / "readme.md"
    target.write_text("keep")
    link = tmp_path / "grades.json"
    link.symlink_to(target)
    with pytest.raises(gradebook.OutputRefused, match="symbolic link"):
        gradebook.safe_write(str(link), "{}", (".json",))
    for name in ("grader.py", "lesson.ipynb"):
        with pytest.raises(gradebook.OutputRefused, match="notebook or a Python file"):
            gradebook.safe_write(str(tmp_path / name), "{}", (".json",))
    with pytest.raises(gradebook.OutputRefused, match="not a .json report"):
        gradebook.safe_write(str(target), "{}", (".json",))
    with pytest.raises(gradebook.OutputRefused, match="does not exist"):
        gradebook.safe_write(str(tmp_path / "missing" / "g.json"), "{}", (".json",))
    import course

    inside = os.path.join(os.path.dirname(course.__file__), "grades.json")
    with pytest.raises(gradebook.OutputRefused, match="inside the course package"):
        gradebook.check_target(inside, (".json",))
    assert target.read_text() == "keep"
    written = gradebook.safe_write(str(tmp_path / "g.json"), "{}", (".json",))
    assert open(written).read() == "{}"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["g.json", "grades.json",
                                                          "readme.md"]  # no temp left


def _report(path, status="graded", points=(1, 0), assignment="fixture"):
    items = [{"item": "fixture-bernstein", "points": points[0], "max_points": 1,
              "status": "passed" if points[0] else "failed", "feedback": ""},
             {"item": "fixture-de-casteljau", "points": points[1], "max_points": 3,
              "status": "failed", "feedback": "<b>hint</b>"}]
    return {"notebook": path, "status": status, "message": "", "assignment": assignment,
            "points": sum(points), "max_points": 4,
            "items": items if status == "graded" else [], "cell_errors": [],
            "isolation": "isolated with bubblewrap"}


class _Item:
    def __init__(self, item_id):
        self.id = item_id


def test_gradebook_rows_columns_and_formula_quoting():
    reports = [_report("class/jdoe.ipynb"), _report("=cmd|x.ipynb", points=(0, 3)),
               _report("submitted/asmith/fixture/fixture.ipynb"),
               _report("broken.ipynb", status="unreadable", assignment=None)]
    text = gradebook.gradebook_csv(
        reports, lambda name: [_Item("fixture-bernstein"), _Item("fixture-de-casteljau")])
    rows = list(csv.reader(io.StringIO(text)))
    assert rows[0][5:] == ["fixture: fixture-bernstein", "fixture: fixture-de-casteljau",
                           "fixture: total"]
    assert rows[1] == ["jdoe", "", "", "jdoe", "", "1", "0", "1"]
    assert rows[2][0] == "'=cmd|x" and rows[2][5:] == ["0", "3", "3"]
    assert rows[3][0] == "asmith"
    assert rows[4] == ["broken", "", "", "broken", "", "", "", ""]


def test_feedback_pages_escape_everything_and_have_distinct_names():
    reports = [_report("a/jdoe.ipynb"), _report("b/jdoe.ipynb"), _report("../x y.ipynb")]
    assert gradebook.page_names(reports) == ["jdoe.html", "jdoe-2.html", "x_y.html"]
    page = gradebook.feedback_page(reports[0])
    assert "&lt;b&gt;hint&lt;/b&gt;" in page and "<b>hint" not in page
    assert "1/4" in page and "isolated with bubblewrap" in page


def test_the_sandbox_binds_course_read_only_and_masks_what_lies_inside(tmp_path):
    import course
    from course.grading.jail import Isolation, Jailed, Limits

    package = os.path.dirname(os.path.realpath(course.__file__))
    mask = os.path.join(package, "grading")  # stands for a solutions/ inside a bound folder
    job = Jailed(["-c", "pass"], Isolation("bwrap", "", (mask, str(tmp_path))), Limits(),
                 str(tmp_path))
    args = job._bwrap_args()
    pairs = list(zip(args, args[1:]))
    assert ("--ro-bind", package) in pairs
    assert ("--tmpfs", mask) in pairs
    assert ("--tmpfs", str(tmp_path)) not in pairs  # not bound at all: nothing to mask
    assert ("--tmpfs", "/home/student") in pairs  # sized: not the instructor's disk
    assert ("--bind", os.path.realpath(tmp_path)) not in pairs
    assert "--unshare-pid" in args and "--unshare-net" in args and \
        "--die-with-parent" in args
    env = job._environment("/home/student")
    assert env["HOME"] == env["IPYTHONDIR"][:-len("/.ipython")] == "/home/student"
    assert "COURSE_GRADING_CATALOGUES" not in env
