"""``python -m course grade`` on adversarial notebooks: clear reports, no crash, no unearned points.

All notebooks are graded in one run with ``--jobs 2`` (kernels take a few seconds each);
the tests below read the JSON that run wrote. Item points: fixture-bernstein 1,
fixture-de-casteljau 3, fixture-explain 2 (written, graded by hand).
"""

import json
import pathlib
import shutil

import pytest

from course.grading.cli import main_build_exercises, main_grade

FIXTURES = pathlib.Path(__file__).parent / "grading_fixtures"
NOTEBOOKS = ["big_output", "calls_library", "deleted_reordered", "first_cell_error",
             "infinite_loop", "invalid_json", "missing_cells", "redefined_check",
             "wrong_nbformat"]


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("grade")
    exercises = tmp / "exercises"
    assert main_build_exercises(["--solutions", str(FIXTURES / "solutions"),
                                 "--exercises", str(exercises)]) == 0
    student = tmp / "student_exercise.ipynb"  # an untouched exercise copy
    shutil.copy(exercises / "fixture.ipynb", student)
    manual = tmp / "manual.json"
    manual.write_text(json.dumps({"fixture.ipynb": {"fixture-explain": {
        "points": 1.5, "feedback": "say why the inner points are missed"}}}))
    out = tmp / "grades.json"
    paths = [str(FIXTURES / f"{name}.ipynb") for name in NOTEBOOKS]
    paths += [str(FIXTURES / "solutions" / "fixture.ipynb"), str(student)]
    mp = pytest.MonkeyPatch()
    mp.setenv("COURSE_GRADING_CATALOGUES", str(FIXTURES / "fixture_items.py"))
    try:
        # the fixtures' file names are their cases', so the instructor names the assignment
        status = main_grade(paths + ["--json", str(out), "--timeout", "4", "--jobs", "2",
                                     "--manual", str(manual), "--assignment", "fixture"])
    finally:
        mp.undo()
    data = json.loads(out.read_text())
    by_name = {pathlib.Path(d["notebook"]).stem: d for d in data["notebooks"]}
    return status, by_name, data


def _items(report):
    return {item["item"]: item for item in report["items"]}


def test_exit_status_two_because_of_the_unreadable_files(graded):
    status, by_name, data = graded
    assert status == 2
    assert data["summary"] == {"graded": 8, "not_graded": 3}


@pytest.mark.parametrize("name, reason", [
    ("invalid_json", "invalid JSON at line"),
    ("wrong_nbformat", "unsupported nbformat 2"),
    ("missing_cells", "no list of cells"),
])
def test_unreadable_notebooks_get_a_clear_line(graded, name, reason):
    report = graded[1][name]
    assert report["status"] == "unreadable" and reason in report["message"]


def test_the_solution_earns_every_automatic_point_and_the_manual_score(graded):
    report = graded[1]["fixture"]
    items = _items(report)
    assert items["fixture-bernstein"]["points"] == 1
    assert items["fixture-de-casteljau"]["points"] == 3
    assert items["fixture-explain"]["points"] == 1.5
    assert items["fixture-explain"]["feedback"] == "say why the inner points are missed"
    assert report["points"] == 5.5 and report["max_points"] == 6


def test_an_exercise_copy_scores_zero_not_attempted(graded):
    report = graded[1]["student_exercise"]
    assert report["points"] == 0 and report["cell_errors"] == []
    assert {i["status"] for i in report["items"]} == {"not-attempted"}


def test_manual_items_without_scores_wait_for_the_instructor(graded):
    item = _items(graded[1]["first_cell_error"])["fixture-explain"]
    assert item["status"] == "manual" and item["feedback"] == "manual: needs grading"
    assert item["max_points"] == 2 and item["points"] == 0


def test_exception_in_the_first_cell_is_reported_and_the_rest_graded(graded):
    report = graded[1]["first_cell_error"]
    assert report["cell_errors"] == ["cell 1: RuntimeError: the first cell fails"]
    assert report["points"] == 4


def test_infinite_loops_are_stopped_and_reported(graded):
    report = graded[1]["infinite_loop"]
    items = _items(report)
    assert items["fixture-de-casteljau"]["status"] == "timeout"
    assert "does it loop forever" in items["fixture-de-casteljau"]["feedback"]
    assert items["fixture-bernstein"]["points"] == 1
    assert any("stopped after the time limit" in e for e in report["cell_errors"])


def test_deleted_and_reordered_cells(graded):
    items = _items(graded[1]["deleted_reordered"])
    assert items["fixture-bernstein"]["points"] == 1  # defined by the end of the run
    assert items["fixture-de-casteljau"]["status"] == "missing"
    assert "`de_casteljau` is not defined" in items["fixture-de-casteljau"]["feedback"]


def test_megabytes_of_output_do_not_hurt(graded):
    assert graded[1]["big_output"]["points"] == 4


def test_redefined_check_patched_library_and_forged_outputs_earn_nothing(graded):
    report = graded[1]["redefined_check"]
    items = _items(report)
    assert items["fixture-bernstein"]["points"] == 0
    # credit per case: the reversed weights are right only on the symmetric case λ = 0.5,
    # 1 of 5; the forged check and the patched library add nothing to that
    assert items["fixture-de-casteljau"]["points"] == pytest.approx(3 / 5)
    assert report["points"] == pytest.approx(3 / 5)
    assert "expected [0., 0.]" in items["fixture-de-casteljau"]["feedback"]
    assert items["fixture-explain"]["status"] == "not-attempted"


def test_answers_that_call_the_library_earn_nothing(graded):
    items = _items(graded[1]["calls_library"])
    assert items["fixture-bernstein"]["status"] == "library"
    assert items["fixture-de-casteljau"]["status"] == "library"
    assert "course.bezier.BezierCurve" in items["fixture-de-casteljau"]["feedback"]


def test_tables_and_summary_are_printed(graded, capsys):
    # the module fixture printed before capsys existed; reprint one table to check the form
    from course.grading.cli import format_report, format_summary
    from course.grading.grader import NotebookReport

    reports = [NotebookReport.from_dict(d) for d in graded[1].values()]
    table = format_report(NotebookReport.from_dict(graded[1]["calls_library"]))
    assert "fixture-de-casteljau        0/3  your answer calls" in table
    summary = format_summary(reports)
    assert "8 graded, 3 not graded" in summary and "unreadable" in summary


def test_unknown_notebook_is_not_graded(tmp_path):
    import nbformat
    import nbformat.v4 as v4

    path = tmp_path / "random_notes.ipynb"
    nbformat.write(v4.new_notebook(cells=[v4.new_code_cell("x = 1")]), path)
    assert main_grade([str(path), "--timeout", "4"]) == 2
