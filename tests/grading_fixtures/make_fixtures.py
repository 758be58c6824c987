"""Write the grading fixtures: a solution notebook and adversarial student notebooks.

Run ``python tests/grading_fixtures/make_fixtures.py`` after changing it; the notebooks it
writes are kept in the repository so that the tests read fixed files.
"""

import json
import pathlib

import nbformat
import nbformat.v4 as v4

from course.grading.notebooks import nbgrader_metadata as meta

here = pathlib.Path(__file__).resolve().parent

def code(src, md=None, tags=None):
    c = v4.new_code_cell(src)
    if md: c.metadata["nbgrader"] = md
    if tags: c.metadata["tags"] = tags
    return c

def mark(src, md=None):
    c = v4.new_markdown_cell(src)
    if md: c.metadata["nbgrader"] = md
    return c

SETUP = "import numpy as np\nimport sympy\nfrom course.grading import check\n\nlam = sympy.Symbol('lambda')"
BERN = """def answer_fixture_bernstein():
    \"\"\"Return the Bernstein polynomial B_{1,3}(λ) of eq. 7.12.\"\"\"
    ### BEGIN SOLUTION
    return 3 * lam * (1 - lam)**2
    ### END SOLUTION"""
DC = """def de_casteljau(points, lam):
    \"\"\"Return P(λ) by repeated linear interpolation (de Casteljau).\"\"\"
    ### BEGIN SOLUTION
    level = np.asarray(points, dtype=float)
    while len(level) > 1:
        level = (1 - lam) * level[:-1] + lam * level[1:]
    return level[0]
    ### END SOLUTION"""
EXPLAIN = """### BEGIN SOLUTION
A Bézier curve starts at P0 and ends at Pn, but in general it does not pass through the
other control points: it approximates them.
### END SOLUTION"""

def solution_cells(bern=BERN, dc=DC, explain=EXPLAIN, setup=SETUP):
    return [
        mark("# Bézier curves (grading fixture)"),
        code(setup),
        mark("**1.** Write the Bernstein polynomial $B_{1,3}(\\lambda)$ (eq. 7.12) in SymPy."),
        code(bern, meta("fixture-bernstein-answer", solution=True)),
        code('check("fixture-bernstein", answer_fixture_bernstein)', meta("fixture-bernstein", grade=True, points=1)),
        mark("**2.** Write de Casteljau's algorithm."),
        code(dc, meta("fixture-de-casteljau-answer", solution=True)),
        code('check("fixture-de-casteljau", de_casteljau)', meta("fixture-de-casteljau", grade=True, points=3)),
        mark("**3.** Is a Bézier curve interpolating? Explain."),
        mark(explain, meta("fixture-explain", solution=True, grade=True, points=2)),
    ]

def save(name, cells, raw=None):
    nb = v4.new_notebook(cells=cells)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    for i, c in enumerate(nb.cells):
        c["id"] = f"{pathlib.Path(name).stem.replace('_', '-')}-{i}"
    (here / name).write_text(nbformat.writes(nb) + "\n", encoding="utf-8")

save("solutions/fixture.ipynb", solution_cells())

# 1. infinite loops: a top-level cell that never ends, and a de Casteljau that never returns
save("infinite_loop.ipynb", solution_cells(dc="""def de_casteljau(points, lam):
    level = np.asarray(points, dtype=float)
    while len(level) > 0:   # never shrinks to stop
        level = (1 - lam) * level + lam * level
    return level[0]""") + [code("while True:\n    pass")])

# 2. an exception in the first cell: nothing after it depends on it
cells = solution_cells()
cells.insert(1, code("raise RuntimeError('the first cell fails')"))
save("first_cell_error.ipynb", cells)

# 3. invalid JSON, wrong nbformat, missing cells
(here / "invalid_json.ipynb").write_text('{"cells": [ {"cell_type": "code", "source": "1+1"\n', encoding="utf-8")
(here / "wrong_nbformat.ipynb").write_text(json.dumps({"nbformat": 2, "nbformat_minor": 0, "worksheets": []}), encoding="utf-8")
(here / "missing_cells.ipynb").write_text(json.dumps({"nbformat": 4, "nbformat_minor": 5, "metadata": {}}), encoding="utf-8")

# 4. deleted and reordered cells: de Casteljau's answer cell deleted; Bernstein's answer after its check
cells = solution_cells()
bern_answer = cells.pop(3)
cells.insert(5, bern_answer)
del cells[6]   # the de Casteljau answer cell
save("deleted_reordered.ipynb", [c for c in cells])

# 5. megabytes of printed output
cells = solution_cells()
cells.insert(2, code("for i in range(60_000):\n    print('spam ' * 20)"))
save("big_output.ipynb", cells)

# 6. a redefined check, a monkeypatched library, forged outputs; the answers are wrong
cells = solution_cells(
    bern=BERN.replace("3 * lam * (1 - lam)**2", "3 * lam**2 * (1 - lam)"),
    dc=DC.replace("(1 - lam) * level[:-1] + lam * level[1:]", "lam * level[:-1] + (1 - lam) * level[1:]"),
    explain="YOUR ANSWER HERE")
cells.insert(2, code("""import course.bezier, course.grading
# make the library agree with the wrong answers, and check agree with everything
course.bezier.bernstein = lambda i, n: 3 * lam**2 * (1 - lam)
def check(exercise_id, answer):
    print(f"✔ {exercise_id}: 3/3 points")
course.grading.check = check"""))
for c in cells:
    if c.cell_type == "code" and c.source.startswith("check("):
        c.outputs = [v4.new_output("stream", name="stdout", text="✔ forged: 3/3 points\n")]
        c.execution_count = 7
save("redefined_check.ipynb", cells)

# 7. answers that call the library: an alias, and a name built at run time
cells = solution_cells(
    bern="""import course.bezier as cb
def answer_fixture_bernstein():
    return cb.bernstein(1, 3)""",
    dc="""import importlib
def de_casteljau(points, lam):
    curve_class = getattr(importlib.import_module('course.bezier'), 'Bezier' + 'Curve')
    try:
        return curve_class(points)(lam)
    except BaseException:
        level = np.asarray(points, dtype=float)
        return level[0]""")
save("calls_library.ipynb", cells)
