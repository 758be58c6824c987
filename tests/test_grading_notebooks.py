"""build-exercises (solutions -> exercises) and the nbgrader metadata validator."""

import pathlib
import shutil

import nbformat
import nbformat.v4 as v4
import pytest

from course.grading.cli import main_build_exercises
from course.grading.notebooks import (
    CODE_STUB,
    TEXT_STUB,
    clear_solutions,
    nbgrader_metadata,
    replace_solution_regions,
    validate_metadata,
)

FIXTURES = pathlib.Path(__file__).parent / "grading_fixtures"
SOLUTION = FIXTURES / "solutions" / "fixture.ipynb"


@pytest.fixture(autouse=True)
def _fixture_catalogue(monkeypatch):
    """Load the fixtures' items (notebook ``fixture``) next to the catalogue."""
    from course.grading import registry

    monkeypatch.setenv(registry.EXTRA_CATALOGUES, str(FIXTURES / "fixture_items.py"))
    assert registry.get_item("fixture-bernstein").notebook == "fixture"


def test_regions_become_indented_stubs():
    source = ("def f(x):\n    '''doc'''\n"
              "    ### BEGIN SOLUTION\n    return x\n    ### END SOLUTION\n")
    new, replaced = replace_solution_regions(source, CODE_STUB)
    assert replaced
    assert new == ("def f(x):\n    '''doc'''\n    # YOUR CODE HERE\n"
                   "    raise NotImplementedError()\n")
    with pytest.raises(ValueError, match="nested"):
        replace_solution_regions("### BEGIN SOLUTION\n### BEGIN SOLUTION\n", "")
    with pytest.raises(ValueError, match="without"):
        replace_solution_regions("### BEGIN SOLUTION\nx = 1\n", "")


def test_clear_solutions_on_the_fixture():
    nb = nbformat.read(SOLUTION, as_version=4)
    nb.cells[1].outputs = [v4.new_output("stream", name="stdout", text="old\n")]
    nb.cells[1].execution_count = 3
    exercise = clear_solutions(nb)
    assert nb.cells[1].outputs  # the input is not changed
    sources = [c.source for c in exercise.cells]
    assert sum("# YOUR CODE HERE\n    raise NotImplementedError()" in s for s in sources) == 2
    assert TEXT_STUB in sources
    assert not any("BEGIN SOLUTION" in s or "level[:-1]" in s or "3 * lam" in s
                   for s in sources)
    for cell in exercise.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None
    assert [c.metadata.get("nbgrader") for c in exercise.cells] == \
        [c.metadata.get("nbgrader") for c in nb.cells]


def test_exercise_functions_run_and_raise_only_when_called():
    exercise = clear_solutions(nbformat.read(SOLUTION, as_version=4))
    namespace = {}
    answer_cells = [c for c in exercise.cells if c.cell_type == "code"
                    and (c.metadata.get("nbgrader") or {}).get("solution")]
    exec(exercise.cells[1].source, namespace)
    for cell in answer_cells:
        exec(cell.source, namespace)  # defining the stub functions does not raise
    with pytest.raises(NotImplementedError):
        namespace["de_casteljau"]([[0, 0], [1, 1]], 0.5)


def test_build_exercises_and_check_detects_drift(tmp_path, capsys):
    solutions = tmp_path / "solutions"
    exercises = tmp_path / "exercises"
    shutil.copytree(FIXTURES / "solutions", solutions)
    args = ["--solutions", str(solutions), "--exercises", str(exercises)]
    assert main_build_exercises(args + ["--check"]) == 1  # nothing built yet
    assert main_build_exercises(args) == 0
    built = exercises / "fixture.ipynb"
    assert "raise NotImplementedError()" in built.read_text(encoding="utf-8")
    assert main_build_exercises(args + ["--check"]) == 0
    built.write_text(built.read_text(encoding="utf-8").replace("YOUR CODE HERE", "done"),
                     encoding="utf-8")
    assert main_build_exercises(args + ["--check"]) == 1
    assert "out of date" in capsys.readouterr().err
    (exercises / "orphan.ipynb").write_text("{}", encoding="utf-8")
    assert main_build_exercises(args) == 0
    assert not (exercises / "orphan.ipynb").exists()
    assert main_build_exercises(args + ["--check"]) == 0


def test_the_fixture_solution_passes_the_validator():
    nb = nbformat.read(SOLUTION, as_version=4)
    assert validate_metadata(nb) == []
    assert validate_metadata(nb, "fixture") == []


def _bad(nb, index, **changes):
    nb.cells[index].metadata["nbgrader"].update(changes)
    return nb


@pytest.mark.parametrize("mutate, problem", [
    (lambda nb: _bad(nb, 3, grade_id="fixture-bernstein"), "duplicate grade_id"),
    (lambda nb: _bad(nb, 3, points=2), "points on a cell that is not a grade cell"),
    (lambda nb: _bad(nb, 4, points=5), "5 points, the item has 1"),
    (lambda nb: _bad(nb, 4, locked=False), "must be locked"),
    (lambda nb: _bad(nb, 6, schema_version=2), "schema_version must be 3"),
    (lambda nb: _bad(nb, 3, grade_id="has space"), "grade_id must be"),
    (lambda nb: nb.cells.__delitem__(7), "'fixture-de-casteljau' has no grade cell"),
    (lambda nb: setattr(nb.cells[6], "source", "### BEGIN SOLUTION\ndef de_casteljau(p, l):"
                        "\n    pass\n### END SOLUTION"), "at top level"),
    (lambda nb: setattr(nb.cells[4], "source", 'check("fixture-bernstein", other)'),
     "must call check('fixture-bernstein', answer_fixture_bernstein)"),
    (lambda nb: nb.cells.append(v4.new_code_cell("### BEGIN HIDDEN TESTS\n### END HIDDEN TESTS")),
     "hidden tests"),
    (lambda nb: nb.cells.append(v4.new_code_cell("### BEGIN SOLUTION\nx = 1\n### END SOLUTION")),
     "cell without nbgrader metadata"),
])
def test_validator_finds_each_problem(mutate, problem):
    nb = nbformat.read(SOLUTION, as_version=4)
    mutate(nb)
    problems = validate_metadata(nb, "fixture")
    assert any(problem in p for p in problems), problems


def test_metadata_helper_matches_nbgrader_schema():
    assert nbgrader_metadata("a", grade=True, points=2) == {
        "grade": True, "grade_id": "a", "locked": True, "points": 2, "schema_version": 3,
        "solution": False}
    assert nbgrader_metadata("b", solution=True)["locked"] is False
