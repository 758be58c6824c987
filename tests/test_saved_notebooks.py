"""A saved lesson keeps its explorers' pictures: the save hook, the snapshots, the config.

The real front end is tested in ``tests/browser/test_reopen_browser.py``; these tests pin
the rules the hook follows on plain notebook dictionaries.
"""

import base64
import copy
import json
import os
import sys

import pytest

from course import saved_notebooks as saved
from course.saved_notebooks import (
    HINT,
    WIDGET_MIME,
    freeze_explorers,
    install_server_config,
    pre_save_hook,
    prune_snapshots,
    snapshot_path,
    write_snapshot,
)

PNG_A = b"\x89PNG\r\n\x1a\n" + b"A" * 20
PNG_B = b"\x89PNG\r\n\x1a\n" + b"B" * 20


def _b64(data):
    return base64.b64encode(data).decode("ascii")


def _widget_output(model_id="abc123", png=PNG_A):
    data = {WIDGET_MIME: {"model_id": model_id, "version_major": 2, "version_minor": 0},
            "text/plain": "VBox(...)"}
    if png is not None:
        data["image/png"] = _b64(png)
    return {"output_type": "display_data", "metadata": {}, "data": data}


def _notebook(*outputs):
    return {"cells": [{"cell_type": "markdown", "source": "# Lesson", "metadata": {}},
                      {"cell_type": "code", "source": "explorer()", "metadata": {},
                       "execution_count": 1, "outputs": list(outputs)}],
            "metadata": {}, "nbformat": 4, "nbformat_minor": 5}


def test_an_explorer_output_becomes_the_hint_and_its_picture(tmp_path):
    notebook = _notebook(_widget_output())
    assert freeze_explorers(notebook, folder=tmp_path) == 1
    hint, picture = notebook["cells"][1]["outputs"]
    assert hint["data"]["text/markdown"] == HINT
    assert "live again" in HINT
    assert picture["data"]["image/png"] == _b64(PNG_A)
    assert WIDGET_MIME not in picture["data"]


def test_the_latest_snapshot_wins_over_the_picture_taken_at_display(tmp_path):
    write_snapshot("abc123", PNG_B, folder=tmp_path)
    notebook = _notebook(_widget_output())
    freeze_explorers(notebook, folder=tmp_path)
    assert notebook["cells"][1]["outputs"][1]["data"]["image/png"] == _b64(PNG_B)


def test_a_retina_picture_is_saved_as_wide_as_the_explorer_showed_it(tmp_path):
    """An inline explorer's PNG has twice the pixels it is shown at (its output's
    ``image/png`` metadata says how wide); the saved picture keeps that width, and only
    the width, so that the latest picture keeps its own aspect."""
    write_snapshot("abc123", PNG_B, folder=tmp_path)
    shown = _widget_output()
    shown["metadata"] = {"image/png": {"width": 760, "height": 335}}
    notebook = _notebook(shown, _widget_output(model_id="other"))
    freeze_explorers(notebook, folder=tmp_path)
    _, retina, _, plain = notebook["cells"][1]["outputs"]
    assert retina["data"]["image/png"] == _b64(PNG_B)
    assert retina["metadata"] == {"image/png": {"width": 760}}
    assert plain["metadata"] == {}  # no size given: shown as it is


def test_a_snapshot_that_is_not_a_png_is_ignored(tmp_path):
    snapshot_path("abc123", tmp_path).parent.mkdir(parents=True, exist_ok=True)
    snapshot_path("abc123", tmp_path).write_bytes(b"not a picture")
    notebook = _notebook(_widget_output())
    freeze_explorers(notebook, folder=tmp_path)
    assert notebook["cells"][1]["outputs"][1]["data"]["image/png"] == _b64(PNG_A)


def test_other_outputs_and_plain_widgets_are_left_alone(tmp_path):
    stream = {"output_type": "stream", "name": "stdout", "text": "hello\n"}
    plain_widget = _widget_output(model_id="plain", png=None)
    notebook = _notebook(stream, plain_widget)
    before = copy.deepcopy(notebook)
    assert freeze_explorers(notebook, folder=tmp_path) == 0
    assert notebook == before


def test_the_hook_changes_notebooks_only():
    text_model = {"type": "file", "content": "x = 1\n", "format": "text"}
    pre_save_hook(model=text_model, path="a.py", contents_manager=None)
    assert text_model["content"] == "x = 1\n"
    notebook_model = {"type": "notebook", "content": _notebook(_widget_output("zz9"))}
    pre_save_hook(model=notebook_model, path="a.ipynb", contents_manager=None)
    kinds = [sorted(out["data"]) for out in notebook_model["content"]["cells"][1]["outputs"]]
    assert kinds == [["text/markdown", "text/plain"], ["image/png", "text/plain"]]


@pytest.mark.parametrize("bad", ["../escape", "a/b", "", "x" * 200, None, 7])
def test_a_snapshot_path_needs_a_widget_model_id(bad, tmp_path):
    with pytest.raises(ValueError, match="model_id"):
        snapshot_path(bad, tmp_path)


def test_a_snapshot_is_bytes(tmp_path):
    with pytest.raises(TypeError, match="png"):
        write_snapshot("abc", "iVBORw0KGgo=", folder=tmp_path)


def test_old_snapshots_are_pruned(tmp_path):
    old = write_snapshot("old", PNG_A, folder=tmp_path)
    new = write_snapshot("new", PNG_B, folder=tmp_path)
    os.utime(old, (1_000_000, 1_000_000))
    assert prune_snapshots(folder=tmp_path) == 1
    assert not old.exists() and new.exists()


def test_the_server_config_enables_the_extension_once(tmp_path, monkeypatch):
    monkeypatch.setattr(sys, "prefix", str(tmp_path))
    path = install_server_config()
    assert path == tmp_path / "etc" / "jupyter" / "jupyter_server_config.d" / "curves-course.json"
    config = json.loads(path.read_text())
    assert config == {"ServerApp": {"jpserver_extensions": {"course.saved_notebooks": True}}}
    assert install_server_config() is None  # already there: nothing written
    assert saved.main_lab(["--install-only"]) == 0


def test_the_extension_registers_the_hook():
    registered = []

    class Manager:
        def register_pre_save_hook(self, hook):
            registered.append(hook)

    class Log:
        def info(self, message):
            registered.append(message)

    class App:
        contents_manager = Manager()
        log = Log()

    assert saved._jupyter_server_extension_points() == [{"module": "course.saved_notebooks"}]
    saved._load_jupyter_server_extension(App())
    assert registered[0] is pre_save_hook


def test_an_explorer_keeps_its_latest_picture_as_it_moves(tmp_path, monkeypatch):
    pytest.importorskip("ipywidgets")
    from course.widgets import bezier_explorer

    monkeypatch.setenv("JUPYTER_RUNTIME_DIR", str(tmp_path))
    explorer = bezier_explorer(backend="inline")
    assert not list(tmp_path.rglob("*.png"))  # not displayed yet: nothing kept
    explorer._snapshot_id = explorer.widget.model_id  # what displaying it does
    explorer.lam.value = 0.2
    path = snapshot_path(explorer.widget.model_id)
    first = path.read_bytes()
    assert first.startswith(b"\x89PNG")
    explorer.lam.value = 0.8
    assert path.read_bytes() != first
    explorer.close()
