"""A lesson saved and opened again shows its explorers' pictures, in real JupyterLab.

What a student does: open a notebook in JupyterLab, run the explorer cell, move nothing,
save, close the notebook (its kernel shut down), come back later and open it again. The
widget's model lived in the old kernel, so without the course's save hook
(:mod:`course.saved_notebooks`) JupyterLab shows "Error displaying widget: model not found".
This test drives that sequence in Chromium, with the server configuration that
``python -m course lab`` installs, and asserts the picture and the hint are there instead.
"""

import contextlib
import json
import os
import pathlib
import subprocess
import sys
import time
import urllib.request

from tests.browser.conftest import (
    _answers,
    free_port,
    install_kernelspec,
    stop_process,
    unavailable,
)

#: Bounded waits (seconds).
SERVER_TIMEOUT = 90.0
PAGE_TIMEOUT = 120.0

NOTEBOOK = {
    "cells": [
        {"cell_type": "markdown", "id": "intro", "metadata": {},
         "source": "# Reopened\n\nAn explorer, saved and opened again."},
        {"cell_type": "code", "id": "explorer", "metadata": {}, "execution_count": None,
         "outputs": [],
         "source": "from course.widgets import bezier_explorer\nbezier_explorer()"},
    ],
    "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                "language": "python"}},
    "nbformat": 4, "nbformat_minor": 5,
}


def poll(probe, timeout, what, page=None, interval=0.25):
    """Return the first true value of ``probe()``; fail after ``timeout`` seconds."""
    deadline = time.monotonic() + timeout
    while True:
        value = probe()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what}")
        if page is not None:
            page.wait_for_timeout(interval * 1000)
        else:
            time.sleep(interval)


@contextlib.contextmanager
def jupyter_lab(root, workdir):
    """JupyterLab on a free loopback port, this interpreter's kernel; yield (url, token)."""
    workdir = pathlib.Path(workdir)
    data = workdir / "data"
    install_kernelspec(data)
    env = dict(os.environ)
    env.pop("MPLBACKEND", None)
    env["JUPYTER_PATH"] = os.pathsep.join(filter(None, [str(data), env.get("JUPYTER_PATH")]))
    env["JUPYTER_CONFIG_DIR"] = str(workdir / "config")  # no student settings leak in
    env["JUPYTER_RUNTIME_DIR"] = str(workdir / "runtime")
    token = "reopen-test"
    port = free_port()
    url = f"http://127.0.0.1:{port}"
    log_path = workdir / "lab.log"
    command = [sys.executable, "-m", "jupyterlab", "--no-browser", "--allow-root",
               f"--port={port}", "--ServerApp.ip=127.0.0.1", "--ServerApp.port_retries=0",
               f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={root}",
               "--LabApp.expose_app_in_browser=True", "--LabApp.news_url=",
               "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"]
    with open(log_path, "wb") as log:
        process = subprocess.Popen(command, cwd=root, env=env, stdout=log,
                                   stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                   start_new_session=True)
    try:
        try:
            poll(lambda: process.poll() is not None or _answers(f"{url}/api/status?token={token}"),
                 SERVER_TIMEOUT, "JupyterLab to answer")
        except AssertionError:
            raise RuntimeError("JupyterLab did not start; its log:\n"
                               + log_path.read_text(errors="replace")[-4000:]) from None
        if process.poll() is not None:
            raise RuntimeError("JupyterLab exited; its log:\n"
                               + log_path.read_text(errors="replace")[-4000:])
        yield url, token, log_path
    finally:
        stop_process(process)


def _api(url, token, path, method="GET"):
    request = urllib.request.Request(f"{url}{path}?token={token}", method=method)
    with urllib.request.urlopen(request, timeout=10) as response:
        body = response.read()
    return json.loads(body) if body else None


def _saved_outputs(path):
    try:
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    except (OSError, ValueError, KeyError):
        return None
    return cells[1].get("outputs", [])


def _saved_picture(outputs):
    pictures = [out["data"]["image/png"] for out in outputs if "image/png" in out.get("data", {})]
    return pictures[0] if pictures else None


def test_a_reopened_lesson_shows_the_explorers_picture_not_a_missing_widget(
        browser, tmp_path, screenshot_dir):
    try:
        import jupyterlab  # noqa: F401
        import notebook  # noqa: F401  (Notebook 7)
    except ImportError:
        unavailable("JupyterLab or Notebook 7 is not installed (python -m pip install -e "
                    "'.[lab]')")
    from course.saved_notebooks import install_server_config

    install_server_config()  # what `python -m course lab` does first
    root = tmp_path / "root"
    root.mkdir()
    notebook_path = root / "reopen.ipynb"
    notebook_path.write_text(json.dumps(NOTEBOOK), encoding="utf-8")

    with jupyter_lab(root, tmp_path / "work") as (url, token, log_path):
        assert "curves-course: saved lessons keep" in log_path.read_text(errors="replace")
        context = browser.new_context(viewport={"width": 1280, "height": 900})
        page = context.new_page()
        console = []
        page.on("console", lambda message: console.append(message.text))
        page.goto(f"{url}/lab/tree/reopen.ipynb?token={token}", timeout=PAGE_TIMEOUT * 1000)
        app = "window.jupyterapp"
        poll(lambda: page.evaluate(
            f"() => !!({app} && {app}.shell.currentWidget && "
            f"{app}.shell.currentWidget.sessionContext && "
            f"{app}.shell.currentWidget.sessionContext.session && "
            f"{app}.shell.currentWidget.sessionContext.session.kernel && "
            f"{app}.shell.currentWidget.sessionContext.session.kernel.status === 'idle')"),
             PAGE_TIMEOUT, "the notebook's kernel to be idle", page)

        page.evaluate(f"() => {app}.commands.execute('notebook:run-all-cells')")
        slider = page.locator(".jp-OutputArea-output .widget-slider").first
        slider.wait_for(state="visible", timeout=PAGE_TIMEOUT * 1000)
        live_image = page.locator(".jp-OutputArea-output .widget-output img").first
        live_image.wait_for(state="visible", timeout=PAGE_TIMEOUT * 1000)

        page.evaluate(f"() => {app}.commands.execute('docmanager:save')")
        outputs = poll(lambda: (lambda o: o if o and any(
            "image/png" in out.get("data", {}) for out in o) else None)(
                _saved_outputs(notebook_path)), PAGE_TIMEOUT, "the saved notebook", page)
        saved_types = [sorted(out.get("data", {})) for out in outputs]
        assert not any("application/vnd.jupyter.widget-view+json" in types
                       for types in saved_types), saved_types
        assert any("text/markdown" in types for types in saved_types), saved_types
        first_picture = _saved_picture(outputs)

        # Move the λ slider, save again: the file keeps the *last* figure.
        lam_slider = page.locator(".jp-OutputArea-output .widget-slider",
                                  has=page.get_by_text("λ", exact=True)).first
        handle = lam_slider.locator(".noUi-handle").first
        handle.focus()
        for _ in range(8):
            handle.press("ArrowLeft")
        poll(lambda: lam_slider.inner_text().strip().endswith("0.460"), PAGE_TIMEOUT,
             "the λ readout to show 0.460", page)

        def saved_again():  # the kernel redraws a moment after the readout changes
            page.evaluate(f"() => {app}.commands.execute('docmanager:save')")
            page.wait_for_timeout(1000)
            outputs = _saved_outputs(notebook_path)
            return outputs and _saved_picture(outputs) not in (None, first_picture)

        poll(saved_again, PAGE_TIMEOUT, "the moved explorer's picture in the saved file", page)

        # Close the notebook and shut its kernel down: the widget model is gone for good.
        page.evaluate(f"() => {app}.commands.execute('application:close-all')")
        for session in _api(url, token, "/api/sessions"):
            _api(url, token, f"/api/sessions/{session['id']}", method="DELETE")
        poll(lambda: not _api(url, token, "/api/kernels"), SERVER_TIMEOUT,
             "the kernel to shut down", page)
        page.close()

        # Come back later: a fresh page, a fresh kernel.
        page = context.new_page()
        console.clear()
        page.on("console", lambda message: console.append(message.text))
        page.goto(f"{url}/lab/tree/reopen.ipynb?token={token}", timeout=PAGE_TIMEOUT * 1000)
        cell_outputs = page.locator(".jp-Notebook .jp-Cell").nth(1).locator(".jp-OutputArea")
        picture = cell_outputs.locator(".jp-RenderedImage img").first
        picture.wait_for(state="visible", timeout=PAGE_TIMEOUT * 1000)
        hint = cell_outputs.locator(".jp-RenderedMarkdown").first
        hint.wait_for(state="visible", timeout=PAGE_TIMEOUT * 1000)
        assert "run the cell to make the explorer live" in hint.inner_text()
        width = picture.evaluate("image => image.naturalWidth")
        assert width > 200, f"the saved picture is {width} pixels wide"
        # Let the widget manager finish restoring before judging that nothing complains.
        poll(lambda: page.evaluate(
            f"() => !!({app} && {app}.shell.currentWidget && "
            f"{app}.shell.currentWidget.sessionContext.session)"),
             PAGE_TIMEOUT, "the reopened notebook's session", page)
        text = page.locator(".jp-Notebook").inner_text()
        assert "model not found" not in text and "Error displaying widget" not in text
        assert not [line for line in console if "model not found" in line.lower()], console
        (screenshot_dir / "reopened-lesson.png").write_bytes(
            page.locator(".jp-Notebook").screenshot())
        page.close()

        # The same file in Notebook 7, which saves and renders through the same server.
        page = context.new_page()
        page.goto(f"{url}/notebooks/reopen.ipynb?token={token}", timeout=PAGE_TIMEOUT * 1000)
        cell_outputs = page.locator(".jp-Notebook .jp-Cell").nth(1).locator(".jp-OutputArea")
        cell_outputs.locator(".jp-RenderedImage img").first.wait_for(
            state="visible", timeout=PAGE_TIMEOUT * 1000)
        poll(lambda: "make the explorer live" in cell_outputs.inner_text(), PAGE_TIMEOUT,
             "the hint in Notebook 7", page)
        assert "model not found" not in page.locator(".jp-Notebook").inner_text()
        (screenshot_dir / "reopened-lesson-notebook7.png").write_bytes(
            page.locator(".jp-Notebook").screenshot())
        context.close()


#: A prediction whose reveal draws a figure, and a browser-drawn explorer.
STATE_NOTEBOOK = {
    "cells": [
        {"cell_type": "markdown", "id": "intro", "metadata": {},
         "source": "# Reopened\n\nA prediction and a browser-drawn explorer."},
        {"cell_type": "code", "id": "predict", "metadata": {}, "execution_count": None,
         "outputs": [],
         "source": ("import os\n\nimport matplotlib.pyplot as plt\n\n"
                    "from course.widgets import predict\n\n"
                    "os.environ['COURSE_PREDICT'] = 'ask'  # the server was started by pytest\n\n"
                    "def draw():\n    figure, axes = plt.subplots(figsize=(3, 2))\n"
                    "    axes.plot([0, 1, 2], [0, 1, 0])\n"
                    "    axes.set_title('the revealed figure')\n\n"
                    "predict('Does the Bézier curve pass through its middle control point?',\n"
                    "        ['it passes through it', 'it only passes near it'], reveal=draw,\n"
                    "        answer='it only passes near it',\n"
                    "        why='A Bézier curve meets only its first and last point.');")},
        {"cell_type": "code", "id": "explorer", "metadata": {}, "execution_count": None,
         "outputs": [],
         "source": "from course.widgets.browser import bezier_explorer\n\nbezier_explorer()"},
    ],
    "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                "language": "python"}},
    "nbformat": 4, "nbformat_minor": 5,
}

#: Each front end's page for a notebook, and the CSS of its notebook panel.
PAGES = {"jupyterlab": "lab/tree/{name}", "notebook7": "notebooks/{name}"}
#: The same, opened again: JupyterLab without the tabs of the last visit (``reset``).
REOPEN = {"jupyterlab": "lab/tree/{name}?reset&", "notebook7": "notebooks/{name}?"}

WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
WIDGET_STATE_MIME = "application/vnd.jupyter.widget-state+json"


def _wait_for_idle_kernel(page):
    app = "window.jupyterapp"
    poll(lambda: page.evaluate(
        f"() => !!({app} && {app}.shell.currentWidget && "
        f"{app}.shell.currentWidget.sessionContext && "
        f"{app}.shell.currentWidget.sessionContext.session && "
        f"{app}.shell.currentWidget.sessionContext.session.kernel && "
        f"{app}.shell.currentWidget.sessionContext.session.kernel.status === 'idle')"),
         PAGE_TIMEOUT, "the notebook's kernel to be idle", page)


def _saved_state(path):
    """The saved file's outputs of the prediction and of the explorer, and its metadata."""
    try:
        saved = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    cells = saved.get("cells", [])
    return cells[1].get("outputs", []), cells[2].get("outputs", []), saved.get("metadata", {})


def _texts(outputs, mime):
    """Each output's ``mime`` data as one string (a saved file splits text into lines)."""
    return ["".join(out["data"][mime]) if isinstance(out["data"][mime], list)
            else out["data"][mime] for out in outputs if mime in out.get("data", {})]


def test_a_reopened_notebook_shows_the_last_prediction_and_explorer(
        browser, tmp_path, screenshot_dir):
    """Run a prediction and a browser-drawn explorer, commit a guess, move a point, save,
    shut the kernel down and open the file again, in JupyterLab and in Notebook 7: the saved
    file and both front ends show the question, the guess, the verdict, the revealed
    figure, the explorer's last curve and the point's new coordinates, and never a missing
    widget model."""
    try:
        import jupyterlab  # noqa: F401
        import notebook  # noqa: F401  (Notebook 7)
    except ImportError:
        unavailable("JupyterLab or Notebook 7 is not installed (python -m pip install -e "
                    "'.[lab]')")
    from course.saved_notebooks import install_server_config

    install_server_config()  # what `python -m course lab` does first
    root = tmp_path / "root"
    root.mkdir()
    for front_end in PAGES:
        (root / f"{front_end}.ipynb").write_text(json.dumps(STATE_NOTEBOOK), encoding="utf-8")
    work = tmp_path / "work"
    (work / "config").mkdir(parents=True)
    (work / "config" / "jupyter_server_config.json").write_text(json.dumps(
        {"JupyterNotebookApp": {"expose_app_in_browser": True}}), encoding="utf-8")
    app = "window.jupyterapp"

    with jupyter_lab(root, work) as (url, token, _log):
        for front_end, page_path in PAGES.items():
            name = f"{front_end}.ipynb"
            notebook_path = root / name
            context = browser.new_context(viewport={"width": 1280, "height": 1000})
            page = context.new_page()
            page.goto(f"{url}/{page_path.format(name=name)}?token={token}",
                      timeout=PAGE_TIMEOUT * 1000)
            _wait_for_idle_kernel(page)
            page.evaluate(f"() => {app}.commands.execute('notebook:run-all-cells')")

            # The prediction: choose, commit, and the revealed figure appears.
            choice = page.locator(".course-predict-choice label",
                                  has_text="it only passes near it").first
            choice.wait_for(state="visible", timeout=PAGE_TIMEOUT * 1000)
            choice.click()
            page.locator(".course-predict button", has_text="Commit").first.click()
            verdict = page.locator(".course-predict-verdict").first
            poll(lambda verdict=verdict: "Right" in verdict.inner_text(), PAGE_TIMEOUT,
                 "the verdict", page)
            page.locator(".course-predict-output img").first.wait_for(
                state="visible", timeout=PAGE_TIMEOUT * 1000)

            # The explorer: move P0 with the keyboard, where the page alone draws it.
            explorer = page.locator(".course-svg-explorer").first
            explorer.wait_for(state="visible", timeout=PAGE_TIMEOUT * 1000)
            explorer.locator("circle.course-point").nth(0).focus()
            for key in ("Shift+ArrowUp", "Shift+ArrowRight"):
                page.keyboard.press(key)
            moved = explorer.evaluate("el => el.courseExplorer.points()")
            assert moved[0] != [0.0, 0.0], moved
            where = f"P0 at ({moved[0][0]:.2f}, {moved[0][1]:.2f})"

            def saved(where=where, notebook_path=notebook_path, page=page):
                page.evaluate(f"() => {app}.commands.execute('docmanager:save')")
                page.wait_for_timeout(500)
                state = _saved_state(notebook_path)
                if not state:
                    return None
                explorer_outputs = state[1]
                return state if any(where in text for text in _texts(
                    explorer_outputs, "text/markdown")) else None

            predicted, explored, metadata = poll(saved, PAGE_TIMEOUT,
                                                 f"{where} in the saved file", page)
            for outputs in (predicted, explored):
                assert not any(WIDGET_MIME in out.get("data", {}) for out in outputs), outputs
            prediction = "\n".join(_texts(predicted, "text/markdown"))
            assert "Does the Bézier curve pass through its middle control point?" in prediction
            assert "◉ it only passes near it — *your guess*" in prediction, prediction
            assert "○ it passes through it" in prediction, prediction
            assert "✔ Right: it only passes near it." in prediction, prediction
            assert _texts(predicted, "image/png"), "the revealed figure is not in the file"
            svg = _texts(explored, "image/svg+xml")
            assert len(svg) == 1 and 'class="course-curve"' in svg[0], explored
            assert WIDGET_STATE_MIME not in (metadata.get("widgets") or {}), metadata.keys()

            # Leave, and shut the kernel down: its widget models are gone for good.
            page.close()
            for session in _api(url, token, "/api/sessions"):
                _api(url, token, f"/api/sessions/{session['id']}", method="DELETE")
            poll(lambda: not _api(url, token, "/api/kernels"), SERVER_TIMEOUT,
                 "the kernel to shut down")

            # Open the file again, in this front end and in the other.
            for reader, reader_path in REOPEN.items():
                page = context.new_page()
                console = []
                page.on("console", lambda message, console=console: console.append(
                    message.text))
                page.goto(f"{url}/{reader_path.format(name=name)}token={token}",
                          timeout=PAGE_TIMEOUT * 1000)
                shown_notebook = page.locator(
                    ".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook").first
                cells = shown_notebook.locator(".jp-Cell")
                predict_cell, explorer_cell = cells.nth(1), cells.nth(2)
                poll(lambda cell=predict_cell: "your guess" in cell.inner_text(),
                     PAGE_TIMEOUT, f"the saved guess in {reader}", page)
                text = predict_cell.inner_text()
                assert "✔ Right: it only passes near it." in text, text
                assert "Does the Bézier curve pass through its middle control point?" in text
                predict_cell.locator(".jp-RenderedImage img").first.wait_for(
                    state="visible", timeout=PAGE_TIMEOUT * 1000)
                picture = explorer_cell.locator(".jp-RenderedSVG img, .jp-RenderedSVG svg")
                picture.first.wait_for(state="visible", timeout=PAGE_TIMEOUT * 1000)
                width = picture.first.evaluate(
                    "el => el.naturalWidth || el.getBoundingClientRect().width")
                assert width > 200, f"the saved explorer picture is {width} pixels wide"
                poll(lambda cell=explorer_cell, where=where: where in cell.inner_text(),
                     PAGE_TIMEOUT, f"the moved point's coordinates in {reader}", page)
                poll(lambda page=page: page.evaluate(
                    f"() => !!({app} && {app}.shell.currentWidget && "
                    f"{app}.shell.currentWidget.sessionContext.session)"),
                     PAGE_TIMEOUT, "the reopened notebook's session", page)
                shown = page.locator("body").inner_text()
                assert "model not found" not in shown and "Error displaying widget" not in shown
                assert not [line for line in console if "model not found" in line.lower()], (
                    console)
                for cell, part in ((predict_cell, "prediction"), (explorer_cell, "explorer")):
                    cell.scroll_into_view_if_needed()
                    (screenshot_dir / f"reopened-{part}-{front_end}-in-{reader}.png"
                     ).write_bytes(cell.screenshot())
                page.close()
                for session in _api(url, token, "/api/sessions"):
                    _api(url, token, f"/api/sessions/{session['id']}", method="DELETE")
            context.close()
