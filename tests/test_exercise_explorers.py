"""Answers given by doing: explorer items, graded live from the explorer and in batch.

``check(id, explorer)`` grades the explorer's ``state()`` as it is now (live); the batch
grader rebuilds the answer from the notebook's cells (the function that returns the state,
or an explorer built by an assignment), so where a student dragged a widget is never read
from the saved notebook. ``python -m course items --json`` lists these items with kind
``explorer``.
"""

import json
import os
import pathlib
import subprocess
import sys

import nbformat
import numpy as np
import pytest

import course.widgets as widgets
from course.grading import check
from course.grading.feedback import evaluate
from course.grading.registry import all_items, get_item

ROOT = pathlib.Path(__file__).resolve().parent.parent
EXPLORER_ITEMS = {"natural-straight-explorer": "02-natural-splines",
                  "surface-centre-explorer": "05-bezier-surfaces",
                  "hermite-straight-explorer": "03-hermite",
                  "bezier-through-point-explorer": "04-bezier-curves",
                  "bspline-start-explorer": "06-bsplines",
                  "fractals-minibrot-explorer": "07-fractals",
                  "joins-g1-explorer": "09-joins-and-smoothness",
                  "nurbs-quarter-circle-explorer": "10-bspline-algorithms-and-nurbs"}

JOIN_START = [[0.0, 0.0], [1.0, 2.0], [2.5, 2.0], [3.0, 0.5], [4.0, 1.5], [5.0, 1.0],
              [6.0, 0.0]]


def _explorer(item_id):
    """The explorer of the exercise, as the notebook builds it (before any dragging)."""
    if item_id == "joins-g1-explorer":
        return widgets.join_explorer(JOIN_START, backend="static")
    if item_id == "surface-centre-explorer":
        return widgets.bezier_surface_explorer(example="hill", backend="static")
    if item_id == "natural-straight-explorer":
        return widgets.natural_spline_explorer([[0.0, 0.0], [1.0, 1.0], [2.5, 0.5],
                                                [3.0, 3.0]], backend="static")
    if item_id == "hermite-straight-explorer":
        return widgets.hermite_explorer([[0.0, 0.0], [4.0, 2.0]],
                                        tangents=[[2.0, 2.0], [2.0, -2.0]], backend="static")
    if item_id == "bezier-through-point-explorer":
        return widgets.bezier_explorer([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5],
                                        [6.0, 1.0]], lam=0.5, backend="static")
    if item_id == "bspline-start-explorer":
        return widgets.bspline_explorer([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5],
                                         [6.0, 1.0], [7.0, 3.0], [8.5, 1.0], [10.0, 2.5]],
                                        order=4, knots="uniform", backend="static")
    if item_id == "nurbs-quarter-circle-explorer":
        return widgets.nurbs_explorer([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], weights=[1, 1, 1],
                                      order=3, knots=[0, 0, 0, 1, 1, 1], backend="static")
    return widgets.mandelbrot_explorer(backend="static")


def _do_the_task(item_id, explorer):
    """What a student does with the mouse and the sliders, through the same methods."""
    if item_id == "joins-g1-explorer":
        p = np.array(JOIN_START)
        explorer.move_point(4, p[3] + 2 * (p[3] - p[2]))
    elif item_id == "surface-centre-explorer":
        lift = (2.0 - explorer.surface(0.5, 0.5)[2]) / (0.75 * 0.75)
        for i in (1, 2):
            for j in (1, 2):
                explorer.move_point(i, j, explorer.grid[i, j] + (0.0, 0.0, lift))
    elif item_id == "natural-straight-explorer":
        explorer.move_point(2, [2.0, 2.0])
    elif item_id == "hermite-straight-explorer":
        explorer.set_tangent(0, [4.0, 2.0])
        explorer.set_tangent(1, [4.0, 2.0])
    elif item_id == "bezier-through-point-explorer":
        p = explorer.points.copy()
        weights = np.array([1, 4, 6, 4, 1]) / 16
        explorer.move_point(2, ((3.0, 3.0) - (weights @ p - weights[2] * p[2])) / weights[2])
    elif item_id == "bspline-start-explorer":
        explorer.kind.value = "edited"
        explorer.knots.value = "0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8"
    elif item_id == "nurbs-quarter-circle-explorer":
        explorer.set_weight(1, np.sqrt(0.5))
    else:
        explorer.set_view((-1.7549, 0.0), 40.0)


def test_the_catalogue_has_an_explorer_item_in_every_curve_exercise():
    found = {item.id: item.notebook for item in all_items() if item.kind == "explorer"}
    assert found == EXPLORER_ITEMS


@pytest.mark.parametrize("item_id", sorted(EXPLORER_ITEMS))
def test_a_live_explorer_is_graded_from_its_state(item_id, capsys):
    explorer = _explorer(item_id)
    try:
        before = check(item_id, explorer)
        assert before.status == "failed" and before.points == 0   # the task is not done yet
        _do_the_task(item_id, explorer)
        after = check(item_id, explorer)
        assert after.passed, after.line
        state = explorer.state()
        assert evaluate(get_item(item_id), state).passed       # the state passed explicitly
        json.dumps(state)                                       # plain data
    finally:
        explorer.close()


def test_the_grader_reads_the_mandelbrot_view_as_the_explorer_draws_it():
    from course.grading.catalogue import fractals

    assert fractals.HALF_WIDTH == widgets.fractals.MandelbrotExplorer.HALF_WIDTH


def test_an_explorer_that_fails_to_report_its_state_is_an_error_not_a_crash(capsys):
    class Broken:
        def state(self):
            raise RuntimeError("no state")

    result = check("joins-g1-explorer", Broken())
    assert result.status == "failed" and "RuntimeError" in result.message


def test_items_json_lists_explorer_items_with_kind_explorer():
    out = subprocess.run([sys.executable, "-m", "course", "items", "--json"],
                         capture_output=True, text=True, timeout=120, cwd=ROOT, check=False)
    assert out.returncode == 0, out.stderr
    listed = {d["id"]: d for d in json.loads(out.stdout)["items"]}
    for item_id in EXPLORER_ITEMS:
        assert listed[item_id]["kind"] == "explorer" and listed[item_id]["auto"] is True


def test_batch_grading_rebuilds_the_explorer_from_the_cells_not_from_saved_state(tmp_path):
    """Two student notebooks build the explorer by an assignment. In one, a cell moves the
    point (a call the grader replays); the other only *claims* the move: its saved widget
    state and the output of its check cell say G1, but no cell makes it so. The grader
    rebuilds each explorer from the cells: the first passes, the second fails."""
    solution = nbformat.read(ROOT / "solutions" / "09-joins-and-smoothness.ipynb",
                             as_version=4)
    ids = [c.metadata.get("nbgrader", {}).get("grade_id") for c in solution.cells]
    answer = solution.cells[ids.index("joins-g1-explorer-answer")]
    check_cell = solution.cells[ids.index("joins-g1-explorer")]
    moved = tmp_path / "moved" / "09-joins-and-smoothness.ipynb"
    claimed = tmp_path / "claimed" / "09-joins-and-smoothness.ipynb"
    build = "answer_joins_g1_explorer = course.widgets.join_explorer(JOIN_START)\n"
    answer.source = build + "answer_joins_g1_explorer.move_point(4, [4.0, -2.5])"
    moved.parent.mkdir()
    nbformat.write(solution, moved)
    answer.source = build
    g1 = [*JOIN_START[:4], [4.0, -2.5], [5.0, 1.0], [6.0, 0.0]]
    solution.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {
        "version_major": 2, "version_minor": 0,
        "state": {"forged": {"model_name": "JoinExplorer", "state": {"points": g1}}}}}
    check_cell.outputs = [nbformat.v4.new_output(
        "stream", name="stdout", text="✔ joins-g1-explorer: 2/2 points\n")]
    claimed.parent.mkdir()
    nbformat.write(solution, claimed)
    report = tmp_path / "grades.json"
    env = {k: v for k, v in os.environ.items() if k != "COURSE_GRADING_CATALOGUES"}
    result = subprocess.run([sys.executable, "-m", "course", "grade", str(moved), str(claimed),
                             "--json", str(report), "--jobs", "1"], capture_output=True,
                            text=True, env=env, cwd=ROOT, timeout=600, check=False)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    graded = {pathlib.Path(nb["notebook"]).parent.name:
              {r["item"]: r for r in nb["items"]} for nb in
              json.loads(report.read_text(encoding="utf-8"))["notebooks"]}
    assert graded["moved"]["joins-g1-explorer"]["status"] == "passed"
    forged = graded["claimed"]["joins-g1-explorer"]
    assert forged["status"] == "failed" and forged["points"] == 0
    assert "not in line" in forged["feedback"]
