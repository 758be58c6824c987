"""Keep notebooks committed the course's way: outputs stripped except the checked cells.

Lesson, solution and exercise notebooks are code. They are committed without outputs or
execution counts, except the cells marked ``# NBVAL_CHECK_OUTPUT``: those keep their
stored output (and the execution count nbval needs to treat them as run), so that
``pytest --nbval-lax`` fails when a result the chapter prints changes.

``python -m course strip-outputs [--execute] NOTEBOOK...`` applies this to files;
``--execute`` first runs each notebook in a fresh kernel (nbclient) so the checked cells'
outputs are fresh.
"""

import argparse
import pathlib
import sys

#: The marker nbval looks for (``--nbval-lax`` checks only these cells).
CHECK_MARKER = "# NBVAL_CHECK_OUTPUT"


def is_checked(cell):
    """Return True if nbval compares this cell's output (marker comment or tag)."""
    source = cell.get("source", "")
    source = "".join(source) if isinstance(source, list) else source
    tags = cell.get("metadata", {}).get("tags", [])
    return cell.get("cell_type") == "code" and (CHECK_MARKER in source
                                                or "nbval-check-output" in tags)


def strip_outputs(notebook):
    """Clear outputs and execution counts of every code cell that is not checked.

    Parameters
    ----------
    notebook : dict or nbformat.NotebookNode
        Modified in place and returned.
    """
    for cell in notebook.get("cells", []):
        if cell.get("cell_type") != "code" or is_checked(cell):
            continue
        cell["outputs"] = []
        cell["execution_count"] = None
        cell.get("metadata", {}).pop("execution", None)
    notebook.get("metadata", {}).pop("widgets", None)
    return notebook


def unstripped_cells(notebook):
    """Return the indices of unchecked code cells that still carry outputs or counts."""
    return [
        index
        for index, cell in enumerate(notebook.get("cells", []))
        if cell.get("cell_type") == "code" and not is_checked(cell)
        and (cell.get("outputs") or cell.get("execution_count") is not None)
    ]


def execute(notebook, path, timeout=120):
    """Run ``notebook`` top to bottom in a fresh kernel of this Python, in its folder.

    Nobody can click in a notebook run this way, so the kernel gets ``COURSE_PREDICT=reveal``
    (unless it is set already): every ``course.widgets.predict`` shows its answer at once,
    and the figures it reveals reach the slides and pages made from the run.
    """
    import os

    from nbclient import NotebookClient

    client = NotebookClient(notebook, timeout=timeout, kernel_name="python3",
                            resources={"metadata": {"path": str(pathlib.Path(path).parent)}})
    before = os.environ.get("COURSE_PREDICT")
    os.environ.setdefault("COURSE_PREDICT", "reveal")     # inherited by the kernel
    try:
        client.execute()
    finally:
        if before is None:
            os.environ.pop("COURSE_PREDICT", None)
    return notebook


def main_strip_outputs(argv=None):
    """Entry point of ``python -m course strip-outputs``."""
    import nbformat

    parser = argparse.ArgumentParser(prog="python -m course strip-outputs",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="+", metavar="NOTEBOOK")
    parser.add_argument("--execute", action="store_true",
                        help="run each notebook first so the checked cells' outputs are fresh")
    args = parser.parse_args(argv)
    for name in args.notebooks:
        path = pathlib.Path(name)
        notebook = nbformat.read(path, as_version=4)
        if args.execute:
            execute(notebook, path)
        strip_outputs(notebook)
        nbformat.write(notebook, path)
        print(f"stripped {path}", file=sys.stderr)
    return 0
