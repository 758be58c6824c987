"""The browser-drawn explorers in JupyterLab and in Notebook 7 (one server, both front ends).

The ES module is the same in every front end; what differs is the widget manager that loads
it. In each front end: run a notebook with a Bézier explorer and a probe widget that shows
the kernel's ``explorer.points``, drag P_2 with the mouse, and check that the browser drew
M·P (its own float64 numbers, to 1e-12) and that the kernel received the points the
browser holds; then move a point with the arrow keys (which the notebook must not take for
its own cell navigation). Bounded polls, never fixed sleeps.
"""

import json

import numpy as np
import pytest

from course.widgets.browser import bezier_explorer
from tests.browser.conftest import unavailable
from tests.browser.test_reopen_browser import PAGE_TIMEOUT, jupyter_lab, poll

AGREEMENT = 1e-12

NOTEBOOK = {
    "cells": [
        {"cell_type": "code", "id": "explorer", "metadata": {}, "execution_count": None,
         "outputs": [],
         "source": ("import json\n\nimport ipywidgets as widgets\n\n"
                    "from course.widgets.browser import bezier_explorer\n\n"
                    "explorer = bezier_explorer()\n"
                    "probe = widgets.HTML(json.dumps(explorer.points))\n"
                    "probe.add_class('course-probe')\n"
                    "explorer.observe(lambda change: setattr(probe, 'value', "
                    "json.dumps(change['new'])), names='points')\n"
                    "widgets.VBox([explorer, probe])")},
    ],
    "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                "language": "python"}},
    "nbformat": 4, "nbformat_minor": 5,
}


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    try:
        import jupyterlab  # noqa: F401
        import notebook  # noqa: F401  (Notebook 7)
    except ImportError:
        unavailable("JupyterLab or Notebook 7 is not installed (python -m pip install -e "
                    "'.[lab]')")
    root = tmp_path_factory.mktemp("lab-root")
    for name in ("lab.ipynb", "notebook7.ipynb"):
        (root / name).write_text(json.dumps(NOTEBOOK), encoding="utf-8")
    work = tmp_path_factory.mktemp("lab-work")
    # Notebook 7 exposes its application object (window.jupyterapp) only when asked, as
    # JupyterLab is asked on the command line of jupyter_lab().
    (work / "config").mkdir()
    (work / "config" / "jupyter_server_config.json").write_text(json.dumps(
        {"JupyterNotebookApp": {"expose_app_in_browser": True}}), encoding="utf-8")
    with jupyter_lab(root, work) as (url, token, _):
        yield url, token


#: The page and how to run every cell there (JupyterLab's and Notebook 7's command
#: registries are both exposed as window.jupyterapp).
FRONT_ENDS = {"jupyterlab": "lab/tree/lab.ipynb", "notebook7": "notebooks/notebook7.ipynb"}


@pytest.mark.parametrize("front_end", sorted(FRONT_ENDS))
def test_a_drag_is_drawn_in_the_page_and_reaches_the_kernel(front_end, server, browser,
                                                             screenshot_dir):
    url, token = server
    context = browser.new_context(viewport={"width": 1200, "height": 1000})
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda exc: errors.append(f"{exc}\n{exc.stack}"))
    try:
        page.goto(f"{url}/{FRONT_ENDS[front_end]}?token={token}", timeout=PAGE_TIMEOUT * 1000)
        app = "window.jupyterapp"
        poll(lambda: page.evaluate(
            f"() => !!({app} && {app}.shell.currentWidget && "
            f"{app}.shell.currentWidget.sessionContext && "
            f"{app}.shell.currentWidget.sessionContext.session && "
            f"{app}.shell.currentWidget.sessionContext.session.kernel && "
            f"{app}.shell.currentWidget.sessionContext.session.kernel.status === 'idle')"),
             PAGE_TIMEOUT, "the notebook's kernel to be idle", page)
        page.evaluate(f"() => {app}.commands.execute('notebook:run-all-cells')")
        root = page.locator(".course-svg-explorer").first
        root.wait_for(state="visible", timeout=PAGE_TIMEOUT * 1000)
        root.scroll_into_view_if_needed()
        handle = root.locator("circle.course-point").nth(2)
        box = handle.bounding_box()
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(x - 40, y + 50, steps=25)
        page.mouse.up()
        points, curve = root.evaluate(
            "el => [el.courseExplorer.points(), el.courseExplorer.curve()]")
        points, curve = np.array(points), np.array(curve).reshape(-1, 2)
        model = bezier_explorer()
        assert np.flatnonzero(np.any(points != np.array(model.points), axis=1)).tolist() == [2]
        np.testing.assert_allclose(curve, model.matrix() @ points, rtol=0, atol=AGREEMENT)
        probe = page.locator(".course-probe").first
        poll(lambda: np.array_equal(json.loads(probe.text_content()), points), PAGE_TIMEOUT,
             "the kernel to hold the dragged points", page)
        # The arrow keys move the focused point, not the notebook's cell selection.
        root.locator("circle.course-point").nth(0).focus()
        step = root.evaluate("el => el.courseExplorer.step()")
        for key in ("ArrowUp", "ArrowUp", "ArrowRight", "ArrowDown", "Shift+ArrowUp"):
            page.keyboard.press(key)
        moved, _ = root.evaluate("el => [el.courseExplorer.points(), el.courseExplorer.curve()]")
        np.testing.assert_allclose(np.array(moved[0]) - points[0], [step, 11 * step],
                                   rtol=1e-9)
        assert root.locator("circle.course-point").nth(0).evaluate(
            "el => el === document.activeElement")
        poll(lambda: np.array_equal(json.loads(probe.text_content()), moved), PAGE_TIMEOUT,
             "the kernel to hold the points moved with the keyboard", page)
        (screenshot_dir / f"svg-explorer-{front_end}.png").write_bytes(root.screenshot())
        # Notebook 7.7 with JupyterLab 4.7 raises one error of its own while loading its
        # settings ("reading 'schema'", thrown in /static/notebook/notebook_core.*.js); any
        # error from the explorer's module (loaded by anywidget from a blob: URL) or from
        # anywhere else fails the test.
        ours = [e for e in errors if "blob:" in e or "anywidget" in e
                or "/static/notebook/" not in e]
        assert not ours, ours
    finally:
        context.close()
