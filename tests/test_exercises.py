"""The exercise notebooks: solutions/ (the source), exercises/ (generated) and their catalogue.

nbval runs every notebook of both folders (pytest's testpaths). This file adds what nbval
cannot see:

* the grader's own verdict on every notebook: full marks for every auto-graded item of
  each solution notebook, 0 and "not attempted yet" for every item of each exercise;
* plausible wrong answers (``tests/exercise_wrong_answers.py``) that must lose points,
  checked with the scoring API directly (fast, no notebooks);
* the nbgrader metadata, ``build-exercises --check``, and nbgrader's own
  ``generate_assignment``, whose student version must have our stubs;
* coverage of the chapter: every sample question 7.8.1-7.8.11 and every objective of 7.0.
"""

import json
import os
import pathlib
import shutil
import subprocess
import sys

import nbformat
import pytest

from course.grading.catalogue import OBJECTIVES, SAMPLE_QUESTIONS
from course.grading.feedback import evaluate
from course.grading.notebooks import validate_metadata
from course.grading.registry import all_items, get_item, items_for
from course.grading.tripwires import _resolve

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from exercise_wrong_answers import WRONG

ROOT = pathlib.Path(__file__).resolve().parent.parent
SOLUTIONS = ROOT / "solutions"
EXERCISES = ROOT / "exercises"
NOTEBOOKS = ["01-definitions", "02-natural-splines", "03-hermite", "04-bezier-curves",
             "05-bezier-surfaces", "06-bsplines", "07-fractals", "08-review",
             "09-joins-and-smoothness", "10-bspline-algorithms-and-nurbs", "11-surfaces",
             "12-interrogation-and-more-splines"]


def _course_items():
    """The exercise catalogue's items (not lesson items, nor test files' own items)."""
    return [item for item in all_items()
            if item.notebook in NOTEBOOKS and item.notebook_kind == "exercise"]


def _auto_items():
    return [item for item in _course_items() if item.auto]


# --------------------------------------------------------------------------- files


def test_one_solution_and_one_exercise_notebook_per_catalogue_notebook():
    assert sorted(p.stem for p in SOLUTIONS.glob("*.ipynb")) == NOTEBOOKS
    assert sorted(p.stem for p in EXERCISES.glob("*.ipynb")) == NOTEBOOKS
    assert sorted({item.notebook for item in _course_items()}) == NOTEBOOKS


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_solution_metadata_is_valid(name):
    nb = nbformat.read(SOLUTIONS / f"{name}.ipynb", as_version=4)
    assert validate_metadata(nb, name) == []


@pytest.mark.parametrize("folder", [SOLUTIONS, EXERCISES])
def test_notebooks_are_committed_without_outputs(folder):
    for path in folder.glob("*.ipynb"):
        nb = nbformat.read(path, as_version=4)
        nbformat.validate(nb)
        for cell in nb.cells:
            if cell.cell_type == "code":
                assert cell.outputs == [] and cell.execution_count is None, path.name


def test_exercises_are_up_to_date():
    result = subprocess.run([sys.executable, "-m", "course", "build-exercises", "--check"],
                            capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "up to date" in result.stdout


def test_exercises_hold_no_solution_text():
    for path in EXERCISES.glob("*.ipynb"):
        text = path.read_text(encoding="utf-8")
        assert "BEGIN SOLUTION" not in text and "END SOLUTION" not in text, path.name


# --------------------------------------------------------------------------- catalogue


def test_at_least_forty_auto_graded_items_of_every_kind():
    autos = _auto_items()
    assert len(autos) >= 40
    kinds = {item.kind for item in autos}
    assert kinds == {"value", "function", "choice", "explorer"}
    assert any(item.symbols for item in autos if item.kind == "value")  # SymPy answers


def test_grade_ids_are_unique_across_the_course():
    ids = []
    for name in NOTEBOOKS:
        nb = nbformat.read(SOLUTIONS / f"{name}.ipynb", as_version=4)
        ids += [c.metadata["nbgrader"]["grade_id"] for c in nb.cells
                if "nbgrader" in c.metadata]
    assert len(ids) == len(set(ids))
    assert {item.id for item in _course_items()} <= set(ids)


def test_every_sample_question_and_objective_is_covered():
    covered = {}
    for item in _course_items():
        for tag in item.covers:
            assert tag in SAMPLE_QUESTIONS or tag in OBJECTIVES, (item.id, tag)
            covered.setdefault(tag, []).append(item)
    for tag in list(SAMPLE_QUESTIONS) + list(OBJECTIVES):
        assert any(item.auto for item in covered.get(tag, [])), f"{tag} has no auto item"
    # The conceptual questions of 7.8 also get a written answer graded by the instructor.
    for tag in SAMPLE_QUESTIONS:
        assert any(not item.auto for item in covered[tag]), f"{tag} has no written part"


def test_forbidden_library_objects_exist():
    for item in _course_items():
        for spec in item.forbidden:
            assert _resolve(spec) is not None, f"{item.id}: {spec} does not resolve"


def test_algorithm_exercises_forbid_the_library_and_catch_it():
    """A function item's own reference calls the library: answering with it is caught."""
    # The library has no such function: no control-graph length, no clamped knots on given
    # breaks, no clamped spline (the reference solves the 4n conditions of 7.3.1 itself), no
    # escape time for z^p + c.
    without_library = {"definitions-control-graph", "bspline-clamped-knots",
                       "natural-clamped-moments", "fractals-power-escape"}
    caught = 0
    for item in _auto_items():
        if item.kind != "function" or item.id in without_library:
            continue
        assert item.forbidden, f"{item.id} forbids nothing"
        result = evaluate(item, item.reference)
        if item.id == "review-hermite-to-bezier":   # its reference multiplies matrices
            continue
        assert result.status == "library", (item.id, result.line)
        caught += 1
    assert caught >= 15


def test_every_written_item_shows_its_full_rubric_under_the_question():
    """The rubric under each written question is the catalogue's (criterion, points and the
    whole text), in the exercise students get as in the solution."""
    from course.grading.notebooks import RUBRIC_BEGIN, rubric_markdown

    for item in _course_items():
        if item.auto:
            continue
        assert item.rubric, f"{item.id} has no rubric"
        for folder in (SOLUTIONS, EXERCISES):
            nb = nbformat.read(folder / f"{item.notebook}.ipynb", as_version=4)
            ids = [c.metadata.get("nbgrader", {}).get("grade_id") for c in nb.cells]
            question = nb.cells[ids.index(item.id) - 1].source
            assert RUBRIC_BEGIN.format(id=item.id) in question, (folder.name, item.id)
            assert rubric_markdown(item) in question, (folder.name, item.id)
            for criterion in item.rubric:
                assert " ".join(criterion.text.split()).replace("|", "\\|") in question


def test_a_changed_rubric_is_drift_that_build_exercises_check_reports(tmp_path):
    from course.grading.notebooks import build_exercises

    solutions = tmp_path / "solutions"
    solutions.mkdir()
    shutil.copy(SOLUTIONS / "06-bsplines.ipynb", solutions)
    path = solutions / "06-bsplines.ipynb"
    path.write_text(path.read_text(encoding="utf-8").replace(
        "the two Bézier drawbacks it removes", "some drawbacks"), encoding="utf-8")
    report = dict(build_exercises(solutions, tmp_path / "exercises", check=True))
    assert report[path] == "differs"
    build_exercises(solutions, tmp_path / "exercises")
    assert "the two Bézier drawbacks it removes" in path.read_text(encoding="utf-8")
    assert dict(build_exercises(solutions, tmp_path / "exercises", check=True)).get(
        path, "unchanged") == "unchanged"


# --------------------------------------------------------------------------- wrong answers


def test_every_auto_item_has_at_least_two_wrong_answers():
    autos = {item.id for item in _auto_items()}
    assert set(WRONG) == autos
    assert all(len(answers) >= 2 for answers in WRONG.values())


@pytest.mark.parametrize("item_id, index", [(item_id, index) for item_id, answers in
                                            sorted(WRONG.items())
                                            for index in range(len(answers))])
def test_wrong_answer_loses_points(item_id, index):
    item = get_item(item_id)
    result = evaluate(item, WRONG[item_id][index])
    assert result.points < result.max_points
    assert result.status == "failed", result.line
    assert result.message and result.message != "not attempted yet"


def test_the_mandelbrot_set_is_not_filed_as_an_invariant_fractal():
    """7.6.1's invariant fractals are sent onto themselves by their map; the Mandelbrot set is
    a set of parameters c, so filing it as self-squaring loses the point, and the message
    says why."""
    item = get_item("fractals-invariant-kind")
    right = {"Julia set": "self-squaring", "Apollonian gasket": "self-inverse",
             "Mandelbrot set": "not invariant"}
    assert evaluate(item, dict(right)).status == "passed"
    assert evaluate(item, {"julia set": "Self squaring", "Apollonian gasket": "self_inverse",
                           "Mandelbrot set": "Not-Invariant"}).status == "passed"
    as_invariant = dict(right, **{"Mandelbrot set": "self-squaring"})
    result = evaluate(item, as_invariant, hint=2)
    assert result.status == "failed" and result.points == 0
    assert "parameters c" in result.message and "onto itself" in result.message
    assert "Mandelbrot" not in item.hints[0]   # the first hint stays conceptual


# --------------------------------------------------------------------------- grading


@pytest.fixture(scope="module")
def grades(tmp_path_factory):
    """Grade every solution and exercise notebook once, with the CLI, two at a time."""
    out = tmp_path_factory.mktemp("grades") / "grades.json"
    paths = [str(SOLUTIONS / f"{n}.ipynb") for n in NOTEBOOKS] + \
        [str(EXERCISES / f"{n}.ipynb") for n in NOTEBOOKS]
    env = dict(os.environ)
    env.pop("COURSE_GRADING_CATALOGUES", None)
    env.pop("COURSE_CHECK_RAISES", None)
    result = subprocess.run([sys.executable, "-m", "course", "grade", *paths, "--jobs", "2",
                             "--json", str(out)], capture_output=True, text=True, env=env,
                            cwd=ROOT, timeout=900)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    data = json.loads(out.read_text(encoding="utf-8"))
    return {pathlib.Path(nb["notebook"]).parent.name + "/" + pathlib.Path(nb["notebook"]).stem:
            nb for nb in data["notebooks"]}


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_solution_scores_full_marks(grades, name):
    report = grades[f"solutions/{name}"]
    assert report["status"] == "graded" and report["assignment"] == name
    assert report["cell_errors"] == []
    results = {r["item"]: r for r in report["items"]}
    assert set(results) == {item.id for item in items_for(name)}
    for item in items_for(name):
        r = results[item.id]
        if item.auto:
            assert r["status"] == "passed" and r["points"] == item.points, r
        else:  # a model answer is there, waiting for the instructor
            assert r["status"] == "manual", r


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_exercise_scores_zero_not_attempted(grades, name):
    report = grades[f"exercises/{name}"]
    assert report["status"] == "graded" and report["assignment"] == name
    assert report["cell_errors"] == []
    assert report["points"] == 0
    assert len(report["items"]) == len(items_for(name))
    for r in report["items"]:
        assert r["points"] == 0 and r["status"] == "not-attempted", r
        assert r["feedback"] == "not attempted yet"


# --------------------------------------------------------------------------- nbgrader


def _strip_checksums(cell):
    meta = dict(cell.metadata.get("nbgrader", {}))
    meta.pop("checksum", None)
    meta.pop("cell_type", None)
    return cell.cell_type, cell.source, meta


def test_nbgrader_generate_assignment_makes_our_stubs(tmp_path):
    try:
        import nbgrader  # noqa: F401
    except ImportError:
        why = ("nbgrader is not installed: it is an instructor's tool, not part of the test "
               "extras; install it with python -m pip install -e \".[nbgrader]\"")
        if os.environ.get("COURSE_REQUIRE_NBGRADER") == "1":
            pytest.fail(why + " (COURSE_REQUIRE_NBGRADER=1 requires it, as in CI)")
        pytest.skip(why)
    name = "04-bezier-curves"
    source = tmp_path / "source" / "ps1"
    source.mkdir(parents=True)
    shutil.copy(SOLUTIONS / f"{name}.ipynb", source)
    (tmp_path / "nbgrader_config.py").write_text(
        f"c = get_config()\nc.CourseDirectory.root = {str(tmp_path)!r}\n", encoding="utf-8")
    env = dict(os.environ)
    # nbgrader creates its gradebook with the `alembic` script of the same environment.
    env["PATH"] = os.path.dirname(sys.executable) + os.pathsep + env.get("PATH", "")
    result = subprocess.run([sys.executable, "-m", "nbgrader", "generate_assignment", "ps1",
                             "--force"], cwd=tmp_path, env=env, capture_output=True,
                            text=True, timeout=120)
    released = tmp_path / "release" / "ps1" / f"{name}.ipynb"
    assert result.returncode == 0 and released.exists(), result.stderr[-3000:]
    theirs = nbformat.read(released, as_version=4)
    ours = nbformat.read(EXERCISES / f"{name}.ipynb", as_version=4)
    assert len(theirs.cells) == len(ours.cells)
    for index, (a, b) in enumerate(zip(theirs.cells, ours.cells)):
        assert _strip_checksums(a) == _strip_checksums(b), f"cell {index} differs"
