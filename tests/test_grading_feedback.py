"""Exercises that teach: credit per case, escalating hints, accent-free choices,
rubrics marked criterion by criterion, and ``python -m course items``."""

import json
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

from course.grading import check, registry
from course.grading.cli import format_report, main_build_exercises, main_grade
from course.grading.feedback import evaluate
from course.grading.grader import NotebookReport
from course.grading.items import Criterion, ManualItem, Notebook, Result
from course.grading.listing import main_items

FIXTURES = pathlib.Path(__file__).parent / "grading_fixtures"
EXERCISE_NOTEBOOKS = ["01-definitions", "02-natural-splines", "03-hermite",
                      "04-bezier-curves", "05-bezier-surfaces", "06-bsplines",
                      "07-fractals", "08-review"]


def _exercise_item(item):
    """An item of an exercise notebook (lessons may share a stem with an exercise)."""
    return item.notebook in EXERCISE_NOTEBOOKS and item.notebook_kind == "exercise"


def _square_item(points=2, **kw):
    nb = Notebook("test-partial")
    return nb.function("test-partial-square", points, name="square",
                       reference=lambda x: x * x,
                       cases=lambda rng: [(0.0,), (1.0,), (2.0,), (-3.0,)], **kw)


# --------------------------------------------------------------------------- partial


def test_half_right_function_earns_half_the_points():
    item = _square_item(points=2)
    # |x| equals x² at 0 and 1, x ≥ 2 is squared: right on 3 of the 4 cases, wrong on -3
    result = evaluate(item, lambda x: abs(x) if x < 2 else x * x)
    assert result.points == 1.5 and result.status == "failed"
    assert result.message.startswith("3 of 4 cases right; first failing case on input "
                                     "square(-3.0)")
    half = evaluate(item, lambda x: x * x if x <= 1 and x >= 0 else 0.0)
    assert half.points == 1.0 and half.max_points == 2
    assert "2 of 4 cases right" in half.message and "square(2.0)" in half.message
    assert half.line.startswith("✘ test-partial-square: 1/2 points; 2 of 4 cases right")
    assert evaluate(item, lambda x: x * x).points == 2


def test_half_right_catalogue_function(capsys):
    """A control graph that ignores the z coordinate is right on the three plane cases."""
    def plane_only(points):
        points = np.asarray(points, dtype=float)[:, :2]
        return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())

    result = check("definitions-control-graph", plane_only)
    assert result.points == 1 and result.max_points == 2 and not result.passed
    assert "3 of 6 cases right" in result.message
    assert "first failing case on input control_graph_length([[0., 0., 0.]," in \
        result.message
    assert capsys.readouterr().out.startswith("✘ definitions-control-graph: 1/2 points")


def test_raising_on_some_cases_is_partial_and_the_library_is_zero():
    item = _square_item(points=4, forbidden=["course.bezier:BezierCurve"])

    def picky(x):
        if x < 0:
            raise ValueError("negative")
        return x * x

    result = evaluate(item, picky)
    assert result.points == 3 and "raised ValueError: negative" in result.message
    from course.bezier import BezierCurve

    def cheat(x):
        return x * x if x else float(BezierCurve([[0, 0], [1, 1]])(0.5)[0]) * 0
    assert evaluate(item, cheat).points == 0 and evaluate(item, cheat).status == "library"


def test_all_wrong_is_zero_with_the_first_case_named():
    result = evaluate(_square_item(), lambda x: x + 1)
    assert result.points == 0 and result.message.startswith("on input square(0.0)")


# --------------------------------------------------------------------------- hints


def test_hints_escalate_with_the_hint_argument():
    item = _square_item(hints=["Think about what squaring does to a sign.",
                               "Return x * x; abs(x) is right only for 0 and 1."])
    first = evaluate(item, lambda x: abs(x))
    assert "Hint: Think about what squaring" in first.message
    assert 'check("test-partial-square", ..., hint=2)' in first.message
    assert "x * x" not in first.message
    second = evaluate(item, lambda x: abs(x), hint=2)
    assert "Return x * x" in second.message and "Think about" not in second.message
    assert "(hint 2 of 2)" in second.message
    assert evaluate(item, lambda x: abs(x), hint=5).message == second.message
    assert "Hint" not in evaluate(item, None).message  # not attempted: no hint
    for bad in (0, -1, 1.5, "2", True):
        with pytest.raises(ValueError, match="hint must be a whole number"):
            evaluate(item, lambda x: x, hint=bad)


def test_check_passes_the_hint_level_for_a_catalogue_item(capsys):
    item = registry.get_item("definitions-spline-continuity")
    assert len(item.hints) >= 2
    wrong = lambda: {"the first derivative", "the second derivative"}  # noqa: E731
    first = check("definitions-spline-continuity", wrong)
    second = check("definitions-spline-continuity", wrong, hint=2)
    assert item.hints[0] in first.message and item.hints[1] in second.message
    assert item.hints[1] not in first.message
    with pytest.raises(ValueError, match="hint"):
        check("definitions-spline-continuity", wrong, hint=0)


def test_every_auto_item_has_a_conceptual_and_a_concrete_hint():
    for item in registry.all_items():
        if item.auto and _exercise_item(item):
            assert len(item.hints) >= 2, item.id
            assert len(set(item.hints)) == len(item.hints), item.id


def test_a_single_string_is_not_a_list_of_hints():
    with pytest.raises(TypeError, match="hints must be a list"):
        _square_item(hints="one hint")


# --------------------------------------------------------------------------- accents


@pytest.mark.parametrize("spelling", ["rational Bezier curve", "rational bezier curve",
                                      "RATIONAL BEZIER CURVE", "rational Bézier curve",
                                      "rational_bézier_curve", " Rational  Bezier  Curve "])
def test_classification_accepts_spellings_without_accents_in_any_case(capsys, spelling):
    answer = {"catmull rom spline": "interpolating", "CONTROL GRAPH": "Interpolating",
              spelling: "approximating", "closed b-spline curve": "APPROXIMATING"}
    assert check("definitions-classify-curves", lambda: answer).passed


def test_choice_option_accents_and_case_do_not_matter():
    nb = Notebook("test-accents")
    item = nb.choice("test-accents-one", 1, answer="Bézier curve",
                     options=("Bézier curve", "Hermite spline"))
    assert evaluate(item, lambda: "BEZIER CURVE").passed
    assert evaluate(item, lambda: "hermite spline").status == "failed"
    assert "not one of the options" in evaluate(item, lambda: "Bezir curve").message


# --------------------------------------------------------------------------- rubrics


def test_every_written_answer_has_a_rubric_that_adds_up():
    manual = [item for item in registry.all_items()
              if not item.auto and _exercise_item(item)]
    assert len(manual) >= 11
    for item in manual:
        assert len(item.rubric) >= 2, item.id
        assert sum(c.points for c in item.rubric) == pytest.approx(item.points), item.id
        assert all(c.text.strip() and c.points > 0 for c in item.rubric), item.id


def test_a_rubric_that_does_not_add_up_is_refused():
    nb = Notebook("test-rubric")
    with pytest.raises(ValueError, match="add up to 2 points, the item has 3"):
        nb.manual("test-rubric-a", 3, rubric=[("idea", 1, "the idea"),
                                               ("example", 1, "an example")])
    with pytest.raises(ValueError, match="appears twice"):
        nb.manual("test-rubric-b", 2, rubric=[("idea", 1, "x"), ("idea", 1, "y")])
    with pytest.raises(ValueError, match="positive points"):
        nb.manual("test-rubric-c", 1, rubric=[("idea", 0, "x"), ("more", 1, "y")])


def _manual_item():
    return ManualItem("test-manual", 3, "test", rubric=[
        Criterion("definition", 2, "defines it"), ("example", 1, "gives an example")])


def test_marks_per_criterion_add_up_and_are_listed():
    item = _manual_item()
    result = item.judge_text("an answer", {"criteria": {"definition": 1.5, "example": 1},
                                           "feedback": "say which pieces join"})
    assert result.points == 2.5 and result.status == "failed"
    assert result.message == "say which pieces join"
    assert result.criteria == [
        {"criterion": "definition", "points": 1.5, "max_points": 2},
        {"criterion": "example", "points": 1.0, "max_points": 1}]
    assert Result.from_dict(result.as_dict()) == result
    full = item.judge_text("an answer", {"criteria": {"definition": 2, "example": 1}})
    assert full.passed and full.points == 3


@pytest.mark.parametrize("marks, problem", [
    ({"criteria": {"definition": 2}}, "no marks for criterion 'example'"),
    ({"criteria": {"definition": 2, "example": 1, "style": 1}}, "unknown criterion 'style'"),
    ({"criteria": {"definition": 2.5, "example": 1}}, "'definition': 2.5 is not a number "
                                                      "from 0 to 2"),
    ({"criteria": {"definition": True, "example": 1}}, "is not a number"),
    ({"criteria": [2, 1]}, "must map criterion ids"),
    ({"criteria": {"definition": 2, "example": 1}, "points": 3}, "not both"),
    (4, "is not a number from 0 to 3"),
])
def test_bad_marks_are_an_error_that_names_the_problem(marks, problem):
    result = _manual_item().judge_text("an answer", marks)
    assert result.status == "error" and result.points == 0
    assert problem in result.message


def test_the_whole_item_forms_still_work():
    item = _manual_item()
    assert item.judge_text("text", 2).points == 2
    assert item.judge_text("text", {"points": 3, "feedback": "good"}).passed
    assert item.judge_text("text", None).status == "manual"
    assert item.judge_text("YOUR ANSWER HERE", 3).status == "not-attempted"
    no_rubric = ManualItem("test-no-rubric", 2, "test")
    assert "has no rubric" in no_rubric.judge_text("t", {"criteria": {"x": 1}}).message


def test_the_report_shows_the_criteria():
    result = _manual_item().judge_text("t", {"criteria": {"definition": 1, "example": 0.5}})
    report = NotebookReport("nb.ipynb", "graded", assignment="test", results=[result])
    back = NotebookReport.from_dict(report.as_dict())
    text = format_report(back)
    assert "test-manual" in text and "1.5/3" in text
    assert "definition  1/2" in text and "example  0.5/1" in text


def test_grade_manual_file_with_marks_per_criterion(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv(registry.EXTRA_CATALOGUES, str(FIXTURES / "fixture_items.py"))
    exercises = tmp_path / "exercises"
    assert main_build_exercises(["--solutions", str(FIXTURES / "solutions"),
                                 "--exercises", str(exercises)]) == 0
    solution = tmp_path / "fixture.ipynb"
    shutil.copy(FIXTURES / "solutions" / "fixture.ipynb", solution)
    item = registry.get_item("fixture-explain")
    criteria = {c.id: c.points for c in item.rubric}
    first = item.rubric[0].id
    criteria[first] = item.rubric[0].points / 2
    manual = tmp_path / "manual.json"
    manual.write_text(json.dumps({"fixture.ipynb": {"fixture-explain": {
        "criteria": criteria, "feedback": "half of the first criterion"}}}))
    out = tmp_path / "grades.json"
    assert main_grade([str(solution), "--json", str(out), "--timeout", "20",
                       "--manual", str(manual)]) == 0
    printed = capsys.readouterr().out
    data = json.loads(out.read_text())
    explain = {r["item"]: r for r in data["notebooks"][0]["items"]}["fixture-explain"]
    assert explain["points"] == item.points - item.rubric[0].points / 2
    assert [c["criterion"] for c in explain["criteria"]] == [c.id for c in item.rubric]
    assert f"{first}  " in printed and "half of the first criterion" in printed


# --------------------------------------------------------------------------- listing


def test_items_json_lists_every_item_with_its_rubric(capsys):
    assert main_items(["--json"]) == 0
    table = json.loads(capsys.readouterr().out)
    listed = {d["id"]: d for d in table["items"]}
    items = registry.all_items()
    assert set(listed) == {item.id for item in items}
    assert table["total_points"] == sum(item.points for item in items)
    for item in items:
        d = listed[item.id]
        assert d["notebook"] == item.notebook and d["points"] == item.points
        assert d["notebook_kind"] in ("lesson", "exercise")
        assert d["kind"] == ("explorer" if item.kind == "explorer" else
                             "auto" if item.auto else "manual")
        assert d["auto"] == item.auto
        assert set(d["sample_questions"]) | set(d["objectives"]) == set(item.covers)
        assert all(q.startswith("7.8.") for q in d["sample_questions"])
        assert all(o.startswith("7.0.") for o in d["objectives"])
        if item.auto:
            assert "rubric" not in d
        else:
            assert [c["criterion"] for c in d["rubric"]] == [c.id for c in item.rubric]
    spline = listed["definitions-spline"]
    assert spline["notebook"] == "01-definitions" and spline["kind"] == "manual"
    assert spline["sample_questions"] == ["7.8.1"]
    for nb in table["notebooks"]:
        assert nb["points"] == nb["auto_points"] + nb["manual_points"]


def test_items_text_and_the_notebook_filter(capsys):
    assert main_items(["--notebook", "03-hermite"]) == 0
    text = capsys.readouterr().out
    count = len(registry.items_for("03-hermite"))
    assert text.startswith(f"03-hermite (exercise): {count} items") and count >= 7
    assert "hermite-explain" in text and "manual" in text and "bezier" not in text
    for criterion in registry.get_item("hermite-explain").rubric:
        assert f"- {criterion.id} ({criterion.points:g}): " in text
    with pytest.raises(SystemExit):
        main_items(["--notebook", "no-such-notebook"])
    assert "notebooks with items: 01-definitions" in capsys.readouterr().err


def test_items_command_from_the_shell():
    out = subprocess.run([sys.executable, "-m", "course", "items", "--json"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert len(json.loads(out.stdout)["items"]) == len(registry.all_items())
    env_bad = subprocess.run([sys.executable, "-m", "course", "items"], capture_output=True,
                             text=True, timeout=120,
                             env={**__import__("os").environ,
                                  registry.EXTRA_CATALOGUES: "no_such_module"})
    assert env_bad.returncode == 2 and "no_such_module" in env_bad.stderr


def _solution(name):
    import nbformat

    return nbformat.read(pathlib.Path(__file__).parent.parent / "solutions" / f"{name}.ipynb",
                         as_version=4)


def test_each_written_question_shows_its_rubric():
    from course.grading.notebooks import rubric_markdown

    for name in EXERCISE_NOTEBOOKS:
        cells = _solution(name).cells
        for index, cell in enumerate(cells):
            meta = cell.metadata.get("nbgrader", {})
            if cell.cell_type == "markdown" and meta.get("grade"):
                item = registry.get_item(meta["grade_id"])
                question = cells[index - 1].source
                assert rubric_markdown(item) in question, item.id   # every criterion in full


# --------------------------------------------------------------------------- errors


def test_issue_13_error_4_bezier_properties_key_holds_for_every_curve():
    from course.bezier import BezierCurve
    from course.grading.catalogue.bezier_curves import PROPERTY_OPTIONS

    item = registry.get_item("bezier-properties")
    assert item.expected == {PROPERTY_OPTIONS[1], PROPERTY_OPTIONS[4]}
    # the two statements left out fail on a curve with a repeated first point
    curve = BezierCurve([[0.0, 0.0], [0.0, 0.0], [1.0, 1.0]])
    assert np.allclose(curve(0.0, nu=1) if _takes_nu() else curve.derivative()(0.0), 0)
    line = BezierCurve([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]])  # degree 1, not 2
    second = line.derivative().derivative()
    assert np.allclose(second(np.linspace(0, 1, 5)), 0)


def _takes_nu():
    import inspect

    from course.bezier import BezierCurve

    return "nu" in inspect.signature(BezierCurve.__call__).parameters


def test_issue_13_error_5_no_orthogonal_bezier_curves_in_the_model_answer():
    for cell in _solution("05-bezier-surfaces").cells:
        text = " ".join(cell.source.split())
        # the chapter's word is accepted (the rubric says so) and the model answer says
        # why the two families do not cross at right angles in general
        if "orthogonal" in text:
            assert "not at right angles in general" in text or "is accepted" in text


def test_issue_13_error_7_the_continuity_hints_lead_to_the_position():
    item = registry.get_item("definitions-spline-continuity")
    assert "the position" in item.expected
    assert all("7.2" not in h or "position" in h for h in item.hints)
    assert "position" in item.hints[1]


def test_issue_13_error_1_midpoint_displacement_is_statistically_self_affine():
    cells = _solution("07-fractals").cells
    answer = next(" ".join(c.source.split()) for c in cells
                  if c.metadata.get("nbgrader", {}).get("grade_id") == "fractals-types-explain")
    similar = answer[answer.index("(2) statistically self-similar"):answer.index("(3)")]
    affine = answer[answer.index("(4) statistically self-affine"):answer.index("(5)")]
    assert "midpoint" not in similar and "Brownian" not in similar
    assert "midpoint" in affine and "Brownian" in affine


def test_a_timeout_after_some_cases_keeps_their_credit_and_says_so():
    import time as _time

    item = _square_item(points=4, time_limit=1)

    def slow_on_two(x):
        if x == 2.0:
            while True:
                _time.sleep(0.05)
        return x * x

    result = evaluate(item, slow_on_two)
    assert result.status == "timeout" and result.points == 2
    assert result.message.startswith("2 of 4 cases right; stopped after 1 s on input "
                                     "square(2.0)")

    def wrong_then_slow(x):
        if x == 2.0:
            while True:
                _time.sleep(0.05)
        return 0.0 if x == 1.0 else x * x

    result = evaluate(item, wrong_then_slow)
    assert result.status == "failed" and result.points == 1
    assert "first failing case on input square(1.0)" in result.message
    assert "then stopped after 1 s on input square(2.0)" in result.message


def test_items_shows_each_lesson_model_answer_only_when_asked(capsys):
    """The instructor sees every lesson try's model answer with ``--answers``; the plain
    listing keeps them out of sight."""
    lesson_items = [item for item in registry.all_items()
                    if item.notebook_kind == "lesson" and getattr(item, "model_answer", None)]
    assert lesson_items, "no lesson item carries a model answer"
    assert main_items(["--json"]) == 0
    plain = json.loads(capsys.readouterr().out)
    assert all("model_answer" not in d for d in plain["items"])
    assert main_items(["--json", "--answers"]) == 0
    shown = {d["id"]: d.get("model_answer") for d in json.loads(capsys.readouterr().out)["items"]}
    for item in lesson_items:
        assert shown[item.id] == item.model_answer
    notebook = lesson_items[0].notebook
    assert main_items(["--answers", "--notebook", notebook]) == 0
    text = capsys.readouterr().out
    first_line = lesson_items[0].model_answer.strip().splitlines()[0].strip()
    assert "model answer:" in text and first_line in text
