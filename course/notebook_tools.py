"""Keep notebooks committed the course's way: outputs stripped except the checked cells.

Lesson, solution and exercise notebooks are code. They are committed without outputs or
execution counts, except the cells marked ``# NBVAL_CHECK_OUTPUT``: those keep their
stored output (and the execution count nbval needs to treat them as run), so that
``pytest --nbval-lax`` fails when a result the chapter prints changes.

``python -m course strip-outputs [--execute] NOTEBOOK...`` applies this to files;
``--execute`` first runs each notebook in a fresh kernel (nbclient) so the checked cells'
outputs are fresh.

The long builds (the book, the slides, the gallery) share two things from here:
:func:`execute`, which keeps a kernel's own warnings out of the terminal, and
:class:`Progress`, which says where a build is, one line per lesson or figure.
"""

import argparse
import os
import pathlib
import re
import sys
import tempfile
import threading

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


#: What a kernel writes to its own stderr that tells the person running a build nothing:
#: ipykernel's warning that it talks over TCP without encryption (nbclient's transport, on
#: the loopback interface of this machine) and debugpy's about frozen modules (no debugger
#: is attached to a build).
KERNEL_NOISE = re.compile(
    r"Kernel is running over TCP without encryption"
    r"|^\s*(?:\d+\.\d+s - )?(?:Debugger warning:|make the debugger miss breakpoints|"
    r"to python to disable frozen modules|Note: Debugging will proceed)"
    r"|^\s*$")


def kernel_messages(text):
    """The lines of a kernel's stderr worth showing: all but :data:`KERNEL_NOISE`."""
    return [line for line in text.splitlines() if not KERNEL_NOISE.search(line)]


def _to_stderr(line):
    print(line, file=sys.stderr, flush=True)


def execute(notebook, path, timeout=120, log=None):
    """Run ``notebook`` top to bottom in a fresh kernel of this Python, in its folder.

    Nobody can click in a notebook run this way, so the kernel gets ``COURSE_PREDICT=reveal``
    (unless it is set already): every ``course.widgets.predict`` shows its answer at once,
    and the figures it reveals reach the slides and pages made from the run.

    The kernel's own stderr (its log, not the cells' output, which stays in the notebook) is
    held back; once the kernel has stopped, its lines that are not :data:`KERNEL_NOISE` are
    passed to ``log`` (default: this process's stderr) as ``<notebook>: kernel: <line>``.
    A cell that raises still raises here (nbclient's ``CellExecutionError``).
    """
    from nbclient import NotebookClient

    path = pathlib.Path(path)
    client = NotebookClient(notebook, timeout=timeout, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    env = dict(os.environ, PYDEVD_DISABLE_FILE_VALIDATION="1")
    env.setdefault("COURSE_PREDICT", "reveal")
    with tempfile.TemporaryFile() as held:
        try:
            client.execute(env=env, stderr=held)
        finally:
            held.seek(0)
            for line in kernel_messages(held.read().decode("utf-8", "replace")):
                (log or _to_stderr)(f"{path.stem}: kernel: {line}")
    return notebook


class Progress:
    """Say where a long build is, one line per lesson or figure.

    ``[3/14] 02-natural-splines 14 s`` when an item has been built, ``[3/14]
    02-natural-splines cached`` when it came from a cache, ``[3/14] name failed: why`` when
    it could not be built. Items are counted as they finish, so the first number says how
    far the build has got whatever order parallel jobs finish in. Safe to call from several
    threads.

    Parameters
    ----------
    total : int
        How many items the build has.
    log : callable, optional
        Receives each line (default: printed to stderr at once).
    """

    def __init__(self, total, log=None):
        if isinstance(total, bool) or not isinstance(total, int) or total < 0:
            raise ValueError(f"total must be a whole number of items, at least 0; got {total!r}")
        self.total = total
        self.count = 0
        self._log = log or _to_stderr
        self._lock = threading.Lock()

    def _line(self, name, what):
        with self._lock:
            self.count += 1
            line = f"[{self.count}/{self.total}] {name} {what}"
            self._log(line)
        return line

    def done(self, name, seconds):
        """Report ``name`` built in ``seconds``; return the line."""
        return self._line(name, f"{seconds:.0f} s")

    def cached(self, name):
        """Report ``name`` taken from a cache; return the line."""
        return self._line(name, "cached")

    def failed(self, name, error):
        """Report ``name`` not built because of ``error``; return the line."""
        return self._line(name, f"failed: {type(error).__name__}: {error}")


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
