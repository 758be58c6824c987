"""nbgrader metadata, the solutions -> exercises transform, and the metadata validator.

The solution notebooks are the single source. An answer region sits between
``### BEGIN SOLUTION`` and ``### END SOLUTION``; :func:`clear_solutions` replaces it by
nbgrader's stubs (``# YOUR CODE HERE`` + ``raise NotImplementedError()`` in code,
``YOUR ANSWER HERE`` in markdown), indented like the ``BEGIN`` line, exactly as
nbgrader's ``ClearSolutions`` does, and clears outputs and execution counts. A solution
cell without a region becomes the stub as a whole (nbgrader's rule too).

The pattern every exercise follows (see the package README in :mod:`course.grading`):

* answer cell (``solution``): a function, so the stub raises only when called::

      def answer_hermite_matrix():
          ### BEGIN SOLUTION
          return ...
          ### END SOLUTION

* check cell (``grade``, ``locked``, ``points``; its ``grade_id`` is the item id)::

      check("hermite-matrix", answer_hermite_matrix)

* free-text answer: one markdown cell (``solution`` and ``grade``, ``points``; its
  ``grade_id`` is the item id) holding the model answer in a region.

:func:`validate_metadata` enforces this: unique ids, points only on grade cells,
schema 3, regions only in solution cells, no hidden tests, and, against the catalogue,
one check cell per item with the item's points and answer name.
"""

import copy
import pathlib
import re

from course.grading.results import format_points

__all__ = [
    "CODE_STUB",
    "TEXT_STUB",
    "answer_cell",
    "build_exercises",
    "check_cell",
    "clear_solutions",
    "exercise_text",
    "manual_cell",
    "nbgrader_metadata",
    "replace_solution_regions",
    "validate_metadata",
]

BEGIN = "BEGIN SOLUTION"
END = "END SOLUTION"
#: nbgrader's stub for Python code cells.
CODE_STUB = "# YOUR CODE HERE\nraise NotImplementedError()"
#: nbgrader's stub for markdown cells.
TEXT_STUB = "YOUR ANSWER HERE"

_GRADE_ID = re.compile(r"^[A-Za-z0-9_-]+$")


# --------------------------------------------------------------------------- metadata


def nbgrader_metadata(grade_id, *, solution=False, grade=False, points=None, locked=None):
    """Return the ``cell.metadata.nbgrader`` dict nbgrader (schema 3) expects.

    ``points`` goes with ``grade`` only; ``locked`` defaults to True for a grade-only
    cell (a test cell students must not edit) and False otherwise.
    """
    if grade and points is None:
        raise ValueError(f"grade cell {grade_id!r} needs points")
    if points is not None and not grade:
        raise ValueError(f"cell {grade_id!r}: points go only on grade cells")
    meta = {"grade": bool(grade), "grade_id": grade_id,
            "locked": bool(grade and not solution) if locked is None else bool(locked),
            "schema_version": 3, "solution": bool(solution)}
    if grade:
        meta["points"] = points
    return meta


def _cell(cell_type, source, metadata):
    import nbformat.v4 as v4

    maker = v4.new_code_cell if cell_type == "code" else v4.new_markdown_cell
    return maker(source, metadata={"nbgrader": metadata})


def answer_cell(source, grade_id):
    """A code cell that holds an answer region (nbgrader "autograded answer")."""
    return _cell("code", source, nbgrader_metadata(grade_id, solution=True))


def check_cell(item):
    """The locked cell ``check("<id>", <name>)`` worth the item's points."""
    return _cell("code", f'check("{item.id}", {item.name})',
                 nbgrader_metadata(item.id, grade=True, points=item.points))


def manual_cell(item, model_answer):
    """A markdown answer cell graded by hand, holding the model answer in a region."""
    source = f"### {BEGIN}\n{model_answer.strip()}\n### {END}"
    return _cell("markdown", source,
                 nbgrader_metadata(item.id, solution=True, grade=True, points=item.points))


def _nbgrader(cell):
    meta = cell.get("metadata", {}).get("nbgrader")
    return meta if isinstance(meta, dict) else None


def _source(cell):
    source = cell.get("source", "")
    return "".join(source) if isinstance(source, list) else source


# --------------------------------------------------------------------------- transform


def replace_solution_regions(source, stub):
    """Replace every BEGIN/END SOLUTION region in ``source`` by ``stub``.

    The stub is indented like the ``BEGIN SOLUTION`` line. Returns ``(new_source,
    replaced)``; raises ValueError for a nested or unclosed region.
    """
    lines = source.split("\n")
    out = []
    inside = False
    replaced = False
    for number, line in enumerate(lines, 1):
        if BEGIN in line:
            if inside:
                raise ValueError(f"line {number}: nested {BEGIN}")
            inside = replaced = True
            indent = re.match(r"\s*", line).group(0)
            out.extend(indent + stub_line for stub_line in stub.split("\n"))
        elif END in line:
            if not inside:
                raise ValueError(f"line {number}: {END} without {BEGIN}")
            inside = False
        elif not inside:
            out.append(line)
    if inside:
        raise ValueError(f"{BEGIN} without {END}")
    return "\n".join(out), replaced


def clear_solutions(nb):
    """Return the exercise version of a solution notebook (the input is not changed)."""
    nb = copy.deepcopy(nb)
    for index, cell in enumerate(nb.cells):
        stub = CODE_STUB if cell.cell_type == "code" else TEXT_STUB
        meta = _nbgrader(cell) or {}
        try:
            source, replaced = replace_solution_regions(_source(cell), stub)
        except ValueError as exc:
            raise ValueError(f"cell {index}: {exc}") from None
        if meta.get("solution") and not replaced:
            source = stub
        cell.source = source
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
        cell.metadata.pop("execution", None)
    return nb


#: The markers around a written question's rubric; the lines between them are written by
#: :func:`sync_rubrics` from the item's :class:`~course.grading.items.Criterion` list.
RUBRIC_BEGIN = "<!-- rubric of {id}: written by python -m course build-exercises -->"
RUBRIC_END = "<!-- end of rubric -->"
_RUBRIC_LINE = re.compile(r"^\*Rubric:\*.*$", re.M)


def rubric_markdown(item):
    """The rubric of a written item as markdown: every criterion's points and full text."""
    def cell(text):
        return " ".join(str(text).split()).replace("|", "\\|")

    total = format_points(item.points)
    lines = [RUBRIC_BEGIN.format(id=item.id),
             f"*Rubric* ({total} points; your instructor marks each criterion):", "",
             "| criterion | points | a full-marks answer |", "|:--|--:|:--|"]
    lines += [f"| `{c.id}` | {format_points(c.points)} | {cell(c.text)} |" for c in item.rubric]
    lines.append(RUBRIC_END)
    return "\n".join(lines)


def sync_rubrics(nb, notebook_name):
    """Write each written item's rubric under its question, from the catalogue.

    The question is the markdown cell just before the item's answer cell. Its rubric is
    the region between :data:`RUBRIC_BEGIN` and :data:`RUBRIC_END`, or a line starting
    with ``*Rubric:*`` that marks where the rubric goes; a question with neither is left
    alone. Returns ``(notebook, changed)``; the input is not changed.
    """
    from course.grading.registry import items_for

    manual = {item.id: item for item in items_for(notebook_name)
              if not item.auto and getattr(item, "rubric", ())}
    nb = copy.deepcopy(nb)
    changed = False
    for index, cell in enumerate(nb.cells):
        meta = _nbgrader(cell) or {}
        item = manual.get(meta.get("grade_id"))
        if item is None or cell.cell_type != "markdown" or index == 0:
            continue
        question = nb.cells[index - 1]
        if question.cell_type != "markdown":
            continue
        text, block = _source(question), rubric_markdown(item)
        begin = RUBRIC_BEGIN.format(id=item.id)
        if begin in text and RUBRIC_END in text:
            head, rest = text.split(begin, 1)
            new = head + block + rest.split(RUBRIC_END, 1)[1]
        elif _RUBRIC_LINE.search(text):
            new = _RUBRIC_LINE.sub(lambda match, block=block: block, text, count=1)
        else:
            continue
        if new != text:
            question.source = new
            changed = True
    return nb, changed


def exercise_text(nb):
    """The exercise notebook for solution notebook ``nb``, as the text written to disk."""
    import nbformat

    text = nbformat.writes(clear_solutions(nb), version=4)
    return text if text.endswith("\n") else text + "\n"


def build_exercises(solutions_dir, exercises_dir, *, check=False):
    """Write ``exercises/`` from ``solutions/`` (or, with ``check``, only compare).

    The rubric under each written question is first brought up to date in the solution
    notebook itself (:func:`sync_rubrics`), so that solutions, exercises and nbgrader's
    release all show the catalogue's criteria.

    Returns
    -------
    list of (pathlib.Path, str)
        Each exercise path with ``written``, ``unchanged``, ``differs`` (check: the
        file is not what would be written), ``missing`` (check: not there) or
        ``stale`` (an exercise without a solution; removed unless checking); and each
        solution whose rubrics were refreshed, ``written`` (or ``differs`` with check).
    """
    import nbformat

    solutions_dir = pathlib.Path(solutions_dir)
    exercises_dir = pathlib.Path(exercises_dir)
    report = []
    sources = sorted(solutions_dir.glob("*.ipynb"))
    if not check:
        exercises_dir.mkdir(parents=True, exist_ok=True)
    for source in sources:
        nb = nbformat.read(source, as_version=4)
        nb, refreshed = sync_rubrics(nb, source.stem)
        if refreshed:   # the rubric under a written question is the catalogue's
            if check:
                report.append((source, "differs"))
            else:
                text = nbformat.writes(nb, version=4)
                source.write_text(text if text.endswith("\n") else text + "\n",
                                  encoding="utf-8")
                report.append((source, "written"))
        try:
            text = exercise_text(nb)
        except ValueError as exc:
            raise ValueError(f"{source.name}: {exc}") from None
        target = exercises_dir / source.name
        current = target.read_text(encoding="utf-8") if target.exists() else None
        if current == text:
            report.append((target, "unchanged"))
        elif check:
            report.append((target, "missing" if current is None else "differs"))
        else:
            target.write_text(text, encoding="utf-8")
            report.append((target, "written"))
    names = {s.name for s in sources}
    if exercises_dir.is_dir():
        for extra in sorted(exercises_dir.glob("*.ipynb")):
            if extra.name not in names:
                if not check:
                    extra.unlink()
                report.append((extra, "stale"))
    return report


# --------------------------------------------------------------------------- validator


def validate_metadata(nb, notebook_name=None):
    """Return the problems with a solution notebook's nbgrader metadata (empty if none).

    Generic rules: ``schema_version`` 3; ``grade_id`` present, made of letters, digits,
    ``-`` and ``_``, and unique; ``points`` only on grade cells and positive there;
    solution cells unlocked, grade-only cells locked; BEGIN/END SOLUTION only in solution
    cells, balanced; code answer regions indented inside a function (so the exercise runs
    top to bottom) unless the cell is tagged ``raises-exception``; a markdown answer
    is a graded cell; no hidden tests (what ``check`` shows is the whole grade).

    With ``notebook_name``, also against the catalogue: every check cell's id is an item
    of that notebook, with the item's points and a ``check("<id>", <name>)`` call; every
    item has exactly one such cell (a markdown one for a manual item); every answer name
    is defined in a solution cell.
    """
    problems = []
    seen = {}
    grade_cells = {}
    solution_sources = []
    for index, cell in enumerate(nb.get("cells", [])):
        where = f"cell {index}"
        meta = _nbgrader(cell)
        source = _source(cell)
        if "HIDDEN TESTS" in source:
            problems.append(f"{where}: hidden tests are not used in this course")
        if meta is None:
            if BEGIN in source or END in source:
                problems.append(f"{where}: a solution region in a cell without nbgrader "
                                "metadata")
            continue
        grade_id = meta.get("grade_id")
        where = f"cell {index} ({grade_id!r})"
        if meta.get("schema_version") != 3:
            problems.append(f"{where}: schema_version must be 3")
        if not isinstance(grade_id, str) or not _GRADE_ID.match(grade_id):
            problems.append(f"{where}: grade_id must be letters, digits, '-' or '_'")
        elif grade_id in seen:
            problems.append(f"{where}: duplicate grade_id (also cell {seen[grade_id]})")
        else:
            seen[grade_id] = index
        solution, grade = bool(meta.get("solution")), bool(meta.get("grade"))
        if "points" in meta and not grade:
            problems.append(f"{where}: points on a cell that is not a grade cell")
        if grade:
            points = meta.get("points")
            if not isinstance(points, (int, float)) or isinstance(points, bool) or points <= 0:
                problems.append(f"{where}: a grade cell needs positive points")
            grade_cells[grade_id] = (index, cell, meta)
        if solution and meta.get("locked"):
            problems.append(f"{where}: a solution cell must not be locked")
        if grade and not solution and not meta.get("locked"):
            problems.append(f"{where}: a check cell must be locked")
        try:
            _, replaced = replace_solution_regions(source, "")
        except ValueError as exc:
            problems.append(f"{where}: {exc}")
            continue
        if replaced and not solution:
            problems.append(f"{where}: a solution region in a cell not marked solution")
        if solution and cell.get("cell_type") == "markdown" and not grade:
            problems.append(f"{where}: a markdown answer must be graded (solution and grade)")
        if solution and cell.get("cell_type") == "code":
            solution_sources.append(source)
            if not replaced:
                problems.append(f"{where}: a code answer cell needs a ### {BEGIN} region")
            elif _top_level_region(source) and "raises-exception" not in cell.get(
                    "metadata", {}).get("tags", []):
                problems.append(f"{where}: the answer region is at top level, so the "
                                "exercise stub raises when the cell runs; put it inside a "
                                "function")
    if notebook_name is not None:
        problems += _against_catalogue(notebook_name, grade_cells, solution_sources)
    return problems


def _top_level_region(source):
    return any(BEGIN in line and not line[:1].isspace() for line in source.split("\n"))


def _against_catalogue(notebook_name, grade_cells, solution_sources):
    from course.grading.registry import items_for

    problems = []
    items = {item.id: item for item in items_for(notebook_name)}
    if not items:
        return [f"no items are declared for notebook {notebook_name!r}"]
    for grade_id, (index, cell, meta) in grade_cells.items():
        item = items.get(grade_id)
        where = f"cell {index} ({grade_id!r})"
        if item is None:
            problems.append(f"{where}: a grade cell that is not an item of "
                            f"{notebook_name!r}")
            continue
        if meta.get("points") != item.points:
            problems.append(f"{where}: {meta.get('points')} points, the item has "
                            f"{item.points}")
        if item.auto:
            call = re.compile(r"check\(\s*[\"']" + re.escape(item.id) + r"[\"']\s*,\s*"
                              + re.escape(item.name) + r"\b")
            if cell.get("cell_type") != "code" or not call.search(_source(cell)):
                problems.append(f"{where}: must call check({item.id!r}, {item.name})")
        elif cell.get("cell_type") != "markdown" or not meta.get("solution"):
            problems.append(f"{where}: a written answer must be a markdown answer cell")
    for item in items.values():
        if item.id not in grade_cells:
            problems.append(f"item {item.id!r} has no grade cell in the notebook")
        if item.auto:
            defined = re.compile(r"^(def\s+" + re.escape(item.name) + r"\s*\(|"
                                 + re.escape(item.name) + r"\s*=)", re.M)
            if not any(defined.search(s) for s in solution_sources):
                problems.append(f"item {item.id!r}: no solution cell defines {item.name}")
    return problems

