"""Stripping notebooks keeps exactly the checked cells' outputs."""

import nbformat
from nbformat import v4

from course.__main__ import main
from course.notebook_tools import is_checked, strip_outputs, unstripped_cells


def make_notebook():
    checked = v4.new_code_cell("# NBVAL_CHECK_OUTPUT\n1 + 1", execution_count=3,
                               outputs=[v4.new_output("execute_result", {"text/plain": "2"},
                                                      execution_count=3)])
    tagged = v4.new_code_cell("2 + 2", execution_count=4, metadata={"tags": ["nbval-check-output"]},
                              outputs=[v4.new_output("execute_result", {"text/plain": "4"},
                                                     execution_count=4)])
    plain = v4.new_code_cell("print('hi')", execution_count=5,
                             outputs=[v4.new_output("stream", name="stdout", text="hi\n")])
    return v4.new_notebook(cells=[v4.new_markdown_cell("# Title"), checked, tagged, plain])


def test_strip_keeps_checked_cells_only():
    notebook = make_notebook()
    assert unstripped_cells(notebook) == [3]
    strip_outputs(notebook)
    assert unstripped_cells(notebook) == []
    checked, tagged, plain = notebook.cells[1:]
    assert is_checked(checked) and is_checked(tagged) and not is_checked(plain)
    assert checked.execution_count == 3 and checked.outputs
    assert tagged.execution_count == 4 and tagged.outputs
    assert plain.execution_count is None and plain.outputs == []


def test_strip_outputs_command_executes_then_strips(tmp_path):
    path = tmp_path / "lesson.ipynb"
    notebook = v4.new_notebook(cells=[v4.new_code_cell("# NBVAL_CHECK_OUTPUT\n6 * 7"),
                                      v4.new_code_cell("print('not kept')")])
    nbformat.write(notebook, path)
    assert main(["strip-outputs", "--execute", str(path)]) == 0
    cells = nbformat.read(path, as_version=4).cells
    assert cells[0].outputs[0]["data"]["text/plain"] == "42"
    assert cells[0].execution_count == 1
    assert cells[1].outputs == [] and cells[1].execution_count is None
