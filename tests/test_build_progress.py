"""The long builds say where they are and keep a kernel's own warnings out of the terminal.

The book (``python -m course book --execute``), the slides (``python -m course slides``)
and the gallery share :class:`course.notebook_tools.Progress` (one line per lesson or
figure) and :func:`course.notebook_tools.execute` (the kernel's stderr held back, its
noise dropped, anything else passed on). These tests run small builds with real kernels
and read what reached the terminal (``capfd``: file descriptors, so that what a kernel
process writes is caught too).
"""

import re
import threading

import nbformat
import pytest

from course.notebook_tools import KERNEL_NOISE, Progress, execute, kernel_messages

#: What ipykernel and debugpy write when a kernel starts (the lines the builds drop).
IPYKERNEL_WARNING = ("[IPKernelApp] WARNING | Kernel is running over TCP without encryption. "
                     "All communication (including code and outputs) is sent in plain text "
                     "and is susceptible to eavesdropping.")
DEBUGPY_WARNING = [
    "0.00s - Debugger warning: It seems that frozen modules are being used, which may",
    "0.00s - make the debugger miss breakpoints. Please pass -Xfrozen_modules=off",
    "0.00s - to python to disable frozen modules.",
    "0.00s - Note: Debugging will proceed. Set PYDEVD_DISABLE_FILE_VALIDATION=1 to disable "
    "this validation."]
NOISE_WORDS = ("without encryption", "Debugger warning", "frozen modules", "IPKernelApp")


def _quiet(text):
    """The kernels' warnings found in ``text`` (an empty list when there are none)."""
    return [word for word in NOISE_WORDS if word in text]


def _notebook(path, *cells, title=None):
    notebook = nbformat.v4.new_notebook()
    notebook.cells = ([nbformat.v4.new_markdown_cell(f"# {title or path.stem}")]
                      + [nbformat.v4.new_code_cell(code) for code in cells])
    nbformat.write(notebook, path)
    return path


#: A cell that writes, on the kernel's own stderr (file descriptor 2, not the cell's
#: output), the kernel's warnings and then one line that matters.
NOISY_THEN_REAL = ("import os\n"
                   f"os.write(2, {(IPYKERNEL_WARNING + chr(10)).encode()!r})\n"
                   f"os.write(2, {(chr(10).join(DEBUGPY_WARNING) + chr(10)).encode()!r})\n"
                   "os.write(2, b'the disk is full\\n')")


# ----------------------------------------------------------------------------- the parts

def test_progress_counts_items_as_they_finish_and_marks_cached_and_failed_ones():
    lines = []
    progress = Progress(3, lines.append)
    assert progress.cached("00-start-here") == "[1/3] 00-start-here cached"
    assert progress.done("02-natural-splines", 13.6) == "[2/3] 02-natural-splines 14 s"
    progress.failed("koch", ValueError("depth must be at most 6"))
    assert lines == ["[1/3] 00-start-here cached", "[2/3] 02-natural-splines 14 s",
                     "[3/3] koch failed: ValueError: depth must be at most 6"]


def test_progress_from_several_threads_numbers_every_line_once():
    lines = []
    progress = Progress(200, lines.append)
    workers = [threading.Thread(target=lambda k=k: [progress.done(f"item-{k}-{j}", 0)
                                                     for j in range(50)]) for k in range(4)]
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join(timeout=60)
    assert sorted(int(re.match(r"\[(\d+)/200\]", line)[1]) for line in lines) == \
        list(range(1, 201))


@pytest.mark.parametrize("total", [-1, 2.5, "3", True])
def test_progress_needs_a_whole_number_of_items(total):
    with pytest.raises(ValueError, match="total must be a whole number of items"):
        Progress(total)


def test_kernel_messages_drop_the_kernels_warnings_and_keep_the_rest():
    text = "\n".join([IPYKERNEL_WARNING, *DEBUGPY_WARNING, "",
                      "Traceback (most recent call last):", "MemoryError"])
    assert kernel_messages(text) == ["Traceback (most recent call last):", "MemoryError"]
    assert not KERNEL_NOISE.search("Matplotlib is building the font cache")


# ----------------------------------------------------------------------------- real kernels

def test_execute_holds_back_the_kernels_warnings_and_passes_on_what_matters(tmp_path,
                                                                             capfd):
    path = _notebook(tmp_path / "01-noisy.ipynb", NOISY_THEN_REAL, "print('in the cell')")
    notebook = execute(nbformat.read(path, as_version=4), path, timeout=120)
    captured = capfd.readouterr()
    assert _quiet(captured.out + captured.err) == []
    assert "01-noisy: kernel: the disk is full" in captured.err.splitlines()
    assert notebook.cells[2].outputs[0]["text"] == "in the cell\n"  # outputs stay in cells


def test_a_failing_cell_still_raises_with_its_error(tmp_path, capfd):
    from nbclient.exceptions import CellExecutionError

    path = _notebook(tmp_path / "01-broken.ipynb", "1 / 0")
    with pytest.raises(CellExecutionError, match="ZeroDivisionError"):
        execute(nbformat.read(path, as_version=4), path, timeout=120)
    captured = capfd.readouterr()
    assert _quiet(captured.out + captured.err) == []


def test_the_slides_say_where_they_are_and_show_no_kernel_warning(tmp_path, capfd):
    from course.slides import main_slides

    paths = [_notebook(tmp_path / f"0{k}-lesson.ipynb", "x = 1", title=f"Lesson {k}")
             for k in range(3)]
    status = main_slides([*map(str, paths), "--execute", "--jobs", "2", "--out",
                          str(tmp_path / "decks"), "--reveal-prefix",
                          "https://unpkg.com/reveal.js@4.6.1"])
    captured = capfd.readouterr()
    assert status == 0, captured.err
    progress = [line for line in captured.err.splitlines() if line.startswith("[")]
    assert len(progress) == 3, captured.err
    assert [re.fullmatch(r"\[(\d)/3\] (0\d-lesson) \d+ s", line)[1] for line in progress] == \
        ["1", "2", "3"]
    assert sorted(re.fullmatch(r"\[\d/3\] (0\d-lesson) \d+ s", line)[1]
                  for line in progress) == [p.stem for p in paths]
    assert _quiet(captured.out + captured.err) == []


def test_a_deck_whose_lesson_fails_still_shows_the_error(tmp_path, capfd):
    from nbclient.exceptions import CellExecutionError

    from course.slides import main_slides

    path = _notebook(tmp_path / "01-broken.ipynb", "raise RuntimeError('no such knot')")
    with pytest.raises(CellExecutionError, match="no such knot"):
        main_slides([str(path), "--execute", "--out", str(tmp_path / "decks"),
                     "--reveal-prefix", "https://unpkg.com/reveal.js@4.6.1"])
    assert _quiet("".join(capfd.readouterr())) == []


@pytest.mark.parametrize("jobs", [1, 2])
def test_the_book_says_where_it_is_marks_cached_lessons_and_hides_kernel_warnings(
        tmp_path, capfd, jobs):
    from course.book.site import executed_lessons

    lessons = [_notebook(tmp_path / "01-a.ipynb", NOISY_THEN_REAL),
               _notebook(tmp_path / "02-b.ipynb", "y = 2")]
    logs = []
    executed_lessons(lessons, tmp_path / "cache", jobs=jobs, log=logs.append)
    captured = capfd.readouterr()
    ran = [line for line in logs if line.startswith("[")]
    assert {re.fullmatch(r"\[(\d)/2\] (0\d-\w) \d+ s", line)[2] for line in ran} == \
        {"01-a", "02-b"}, logs
    assert [line[:6] for line in ran] == ["[1/2] ", "[2/2] "]
    assert _quiet(captured.out + captured.err + "\n".join(logs)) == []
    assert "01-a: kernel: the disk is full" in captured.err  # what matters still shows
    logs.clear()
    executed_lessons(lessons, tmp_path / "cache", jobs=jobs, log=logs.append)
    assert logs == ["[1/2] 01-a cached", "[2/2] 02-b cached"]


def test_the_gallery_says_where_it_is_and_which_figure_failed(tmp_path, capfd):
    import matplotlib

    matplotlib.use("Agg")
    from course.gallery import GALLERY, GalleryError, main_gallery, register, render_gallery

    names = [entry.name for entry in GALLERY[:2]]
    args = [item for name in names for item in ("--only", name)]
    assert main_gallery(["--out", str(tmp_path / "gallery"), *args]) == 0
    err = capfd.readouterr().err.splitlines()
    assert [re.sub(r" \d+ s$", " N s", line) for line in err if line.startswith("[")] == \
        [f"[1/2] {names[0]} N s", f"[2/2] {names[1]} N s"]

    @register("zz-broken-for-a-test")
    def _broken():
        raise ValueError("control points must be finite")

    try:
        lines = []
        with pytest.raises(GalleryError):
            render_gallery(tmp_path / "gallery", names=[names[0], "zz-broken-for-a-test"],
                           log=lines.append)
        assert lines[1] == ("[2/2] zz-broken-for-a-test failed: ValueError: control points "
                            "must be finite")
        assert re.fullmatch(rf"\[1/2\] {names[0]} \d+ s", lines[0])
    finally:
        GALLERY[:] = [entry for entry in GALLERY if entry.name != "zz-broken-for-a-test"]
