"""A saved notebook keeps the last state of browser-drawn explorers and predictions.

The save hook (:mod:`course.saved_notebooks`) reads the widget state JupyterLab and
Notebook 7 put into a notebook they save, and turns each explorer's and prediction's widget
output into plain outputs (:mod:`course.saved_state`). These tests build that widget state
from real explorers and predictions (their models' ``get_state()``, which is what the page
holds and saves) and check the outputs against the curve computed independently; the real
front ends are in ``tests/browser/test_reopen_browser.py``.
"""

import json
import re
import sys

import numpy as np
import pytest

from course import saved_notebooks as saved
from course import saved_state
from course.bezier import BezierCurve
from course.saved_notebooks import (
    FALLBACK_KEY,
    WIDGET_MIME,
    WIDGET_STATE_MIME,
    freeze_explorers,
    install_server_config,
    lab_settings_path,
    pre_save_hook,
)

pytest.importorskip("anywidget")
pytest.importorskip("ipywidgets")

from course.widgets.browser import bezier_explorer, bspline_explorer  # noqa: E402
from course.widgets.predict import Prediction  # noqa: E402


def _entry(widget):
    """A model as the front end saves it: name, module and its state (JSON, references
    to other models as ``IPY_MODEL_<id>``)."""
    state = json.loads(json.dumps(widget.get_state()))
    return {"model_name": state.get("_model_name"), "model_module": state.get("_model_module"),
            "model_module_version": state.get("_model_module_version"), "state": state}


def _view(widget):
    return {"output_type": "display_data", "metadata": {},
            "data": {WIDGET_MIME: {"model_id": widget.model_id, "version_major": 2,
                                   "version_minor": 0}, "text/plain": repr(widget)}}


def _notebook(outputs_per_cell, widgets):
    states = {}
    for widget in widgets:
        states[widget.model_id] = _entry(widget)
    cells = [{"cell_type": "code", "source": "", "metadata": {}, "execution_count": k + 1,
              "outputs": list(outputs)} for k, outputs in enumerate(outputs_per_cell)]
    return {"cells": cells, "nbformat": 4, "nbformat_minor": 5,
            "metadata": {"widgets": {WIDGET_STATE_MIME: {
                "version_major": 2, "version_minor": 0, "state": states}}}}


def _path_points(svg, css):
    """The vertices of the SVG path of class ``css``, in SVG pixels."""
    match = re.search(rf'<path class="{css}" d="([^"]+)"', svg)
    assert match, f"no path {css} in the picture"
    return np.array([[float(v) for v in pair.split(",")]
                     for pair in re.split(r"[ML]", match.group(1)) if pair])


def _to_pixels(points, view):
    """Data coordinates to the picture's pixels, the map of explorer.js (its view box)."""
    width, height, pad = 520, 390, 14
    x0, x1, y0, y1 = view
    scale = min((width - 2 * pad) / (x1 - x0), (height - 2 * pad) / (y1 - y0))
    ox, oy = (width - scale * (x1 - x0)) / 2, (height - scale * (y1 - y0)) / 2
    points = np.asarray(points, float)
    return np.column_stack([ox + scale * (points[:, 0] - x0),
                            height - oy - scale * (points[:, 1] - y0)])


def test_a_moved_explorer_is_saved_as_its_last_curve_and_points():
    explorer = bezier_explorer()
    moved = np.array(explorer.points)
    moved[2] += [0.75, -1.25]
    explorer.points = moved  # what a drag in the page leaves in the model
    notebook = _notebook([[_view(explorer)]], [explorer])
    assert freeze_explorers(notebook) == 1
    hint, picture, text = notebook["cells"][0]["outputs"]
    assert "live again" in hint["data"]["text/markdown"]
    assert all(WIDGET_MIME not in out["data"] for out in (hint, picture, text))
    svg = picture["data"]["image/svg+xml"]
    # The drawn curve is the Bézier curve of the moved points, computed here from the
    # curve itself (not from the matrix the state holds), at the explorer's parameters.
    expected = _to_pixels(BezierCurve(moved)(explorer.lam), explorer.view)
    drawn = _path_points(svg, "course-curve")
    # The path is written to 0.01 px; rounding alone moves a vertex at most 0.005 px.
    np.testing.assert_allclose(drawn, expected, rtol=0, atol=0.0051)
    np.testing.assert_allclose(_path_points(svg, "course-polygon")[:2],
                               _to_pixels(moved[:2], explorer.view), rtol=0, atol=0.0051)
    words = text["data"]["text/markdown"]
    assert "P2 at (3.75, 1.35)" in words, words
    assert "λ = 0.50" in words
    assert explorer.title.split(":")[0] in words
    assert "P2 at (3.75, 1.35)" in picture["data"]["text/plain"]  # the alternative text
    assert "<desc>" in svg and "P2 at (3.75, 1.35)" in svg
    # The widget state served its purpose: no model is shown any more, so it is dropped.
    assert "widgets" not in notebook["metadata"]


def test_an_explorer_with_settings_is_saved_at_its_setting():
    explorer = bspline_explorer()
    explorer.setting = explorer.setting_names[0]  # order 2: the curve is the polygon
    notebook = _notebook([[_view(explorer)]], [explorer])
    freeze_explorers(notebook)
    _, picture, text = notebook["cells"][0]["outputs"]
    assert f"order d and knots: {explorer.setting_names[0]}" in text["data"]["text/markdown"]
    drawn = _path_points(picture["data"]["image/svg+xml"], "course-curve")
    expected = _to_pixels(explorer.curve()(explorer.lam), explorer.view)
    np.testing.assert_allclose(drawn, expected, rtol=0, atol=0.0051)


def _prediction(reveal=None):
    prediction = Prediction("Does the curve pass through P_2?", ("yes", "no"), reveal, "no",
                            "a Bézier curve touches only its ends", "ask")
    prediction._build_widget()
    return prediction


def _prediction_widgets(prediction):
    return [prediction.widget, *prediction.widget.children]


PNG = {"output_type": "display_data", "metadata": {},
       "data": {"image/png": "iVBORw0KGgo=", "text/plain": "<Figure size 300x200>"}}


def test_a_committed_prediction_is_saved_with_the_guess_the_verdict_and_the_reveal():
    prediction = _prediction()
    explorer = bezier_explorer()
    prediction.commit("yes")
    # The page's Output widget holds what the reveal showed: a figure and an explorer.
    prediction.output.outputs = (PNG, _view(explorer))
    notebook = _notebook([[_view(prediction.widget)]],
                         [*_prediction_widgets(prediction), explorer])
    assert freeze_explorers(notebook) == 1
    outputs = notebook["cells"][0]["outputs"]
    text = outputs[1]["data"]["text/markdown"]
    assert "**Predict:** Does the curve pass through P\\_2?" in text
    assert "- ◉ yes — *your guess*" in text and "- ○ no" in text
    assert "✘ You predicted yes; it is no." in text, text
    kinds = [sorted(out["data"]) for out in outputs]
    assert ["image/png", "text/plain"] in kinds
    assert any("image/svg+xml" in out["data"] for out in outputs)  # the nested explorer
    assert not any(WIDGET_MIME in out["data"] for out in outputs), kinds
    assert "widgets" not in notebook["metadata"]


def test_an_uncommitted_prediction_keeps_the_answer_hidden():
    prediction = _prediction()
    prediction.choice.value = "no"  # chosen in the page, Commit not pressed
    notebook = _notebook([[_view(prediction.widget)]], _prediction_widgets(prediction))
    freeze_explorers(notebook)
    text = notebook["cells"][0]["outputs"][1]["data"]["text/markdown"]
    assert "- ◉ no — *chosen, not committed yet*" in text
    assert "hidden" in text and "Right" not in text and "You predicted" not in text
    untouched = _prediction()
    notebook = _notebook([[_view(untouched.widget)]], _prediction_widgets(untouched))
    freeze_explorers(notebook)
    assert "No option chosen yet" in notebook["cells"][0]["outputs"][1]["data"]["text/markdown"]


def test_a_question_with_markup_is_saved_as_text():
    prediction = Prediction("Is *P* <b>bold</b> or `code`?", ("a", "b"), None, "a", "", "ask")
    prediction._build_widget()
    notebook = _notebook([[_view(prediction.widget)]], _prediction_widgets(prediction))
    freeze_explorers(notebook)
    text = notebook["cells"][0]["outputs"][1]["data"]["text/markdown"]
    assert r"Is \*P\* \<b\>bold\</b\> or \`code\`?" in text, text


def test_without_widget_state_a_prediction_keeps_its_question_not_a_missing_widget():
    """A notebook saved without widget state (the setting switched off by the student):
    the question that predict() shows beside its widget stays, with a hint."""
    prediction = _prediction()
    data, metadata = prediction._repr_mimebundle_()
    assert metadata == {FALLBACK_KEY: True}
    output = {"output_type": "display_data", "metadata": metadata, "data": data}
    notebook = {"cells": [{"cell_type": "code", "source": "", "metadata": {},
                           "outputs": [output]}], "metadata": {}}
    assert freeze_explorers(notebook) == 1
    hint, kept = notebook["cells"][0]["outputs"]
    assert "live again" in hint["data"]["text/markdown"]
    assert WIDGET_MIME not in kept["data"]
    assert "(b) no" in kept["data"]["text/markdown"]


def test_the_widget_state_keeps_the_models_a_remaining_widget_shows():
    import ipywidgets as widgets

    explorer = bezier_explorer()
    slider = widgets.IntSlider(3)
    box = widgets.VBox([slider])  # a widget of the student's own: kept, with its child
    notebook = _notebook([[_view(explorer)], [_view(box)]], [explorer, box, slider])
    notebook["metadata"]["widgets"][WIDGET_STATE_MIME]["state"]["stale"] = {"state": {}}
    freeze_explorers(notebook)
    assert notebook["cells"][1]["outputs"] == [_view(box)]
    kept = notebook["metadata"]["widgets"][WIDGET_STATE_MIME]["state"]
    assert set(kept) >= {box.model_id, slider.model_id}
    assert explorer.model_id not in kept and "stale" not in kept
    assert kept[slider.model_id]["state"]["value"] == 3


def test_a_broken_explorer_state_leaves_the_output_as_it_was():
    explorer = bezier_explorer()
    notebook = _notebook([[_view(explorer)]], [explorer])
    state = notebook["metadata"]["widgets"][WIDGET_STATE_MIME]["state"][explorer.model_id]
    setting = state["state"]["setting"]
    state["state"]["settings"][setting]["curve"] = [[1.0, 0.0]]  # two columns, five points
    output = _view(explorer)
    assert freeze_explorers(notebook) == 0
    assert notebook["cells"][0]["outputs"] == [output]
    with pytest.raises(ValueError, match="one column per point"):
        saved_state.explorer_svg(state["state"])


@pytest.mark.parametrize("state", [None, {}, {"points": [[0, 0]], "settings": {}},
                                   {"points": [["x", 0]], "settings": {"a": {}},
                                    "setting": "a", "view": [0, 1, 0, 1]}])
def test_only_an_explorer_state_is_drawn(state):
    assert not saved_state.is_explorer_state(state)
    with pytest.raises(ValueError, match="explorer's widget state"):
        saved_state.explorer_svg(state)


def test_the_hook_freezes_through_the_contents_model():
    explorer = bezier_explorer()
    model = {"type": "notebook", "content": _notebook([[_view(explorer)]], [explorer])}
    pre_save_hook(model=model, path="lesson.ipynb", contents_manager=None)
    assert any("image/svg+xml" in out["data"] for out in model["content"]["cells"][0]["outputs"])


def test_the_lab_setting_that_saves_widget_state_is_installed(tmp_path, monkeypatch):
    monkeypatch.setattr(sys, "prefix", str(tmp_path))
    assert install_server_config() is not None
    path = lab_settings_path()
    assert path == (tmp_path / "share" / "jupyter" / "lab" / "settings" / "overrides.d"
                    / "curves-course.json")
    assert json.loads(path.read_text()) == {
        "@jupyter-widgets/jupyterlab-manager:plugin": {"saveState": True}}
    assert install_server_config() is None
    path.unlink()  # an environment configured before the setting existed
    assert install_server_config() is not None and path.exists()


def test_predict_marks_its_parts_as_the_hook_reads_them():
    prediction = _prediction()
    assert saved_state.is_prediction_state(prediction.widget.get_state())
    classes = {part: child._dom_classes for part, child in (
        ("question", prediction.widget.children[0]), ("choice", prediction.choice),
        ("output", prediction.output), ("verdict", prediction.verdict_html))}
    assert classes == {part: (css,) for part, css in saved_state.PREDICT_PARTS.items()}
    assert saved.FALLBACK_KEY == __import__("course.widgets.predict",
                                            fromlist=["FALLBACK_KEY"]).FALLBACK_KEY


@pytest.mark.parametrize("states", [
    {"m": "not a model"},
    {"m": {"state": {"_dom_classes": ["course-predict"], "children": "IPY_MODEL_m"}}},
    {"m": {"state": {"_dom_classes": ["course-predict"], "children": ["IPY_MODEL_x", 3]}},
     "x": {"state": {"_dom_classes": ["course-predict-output"], "outputs": "none"}}},
    {"m": {"state": {"_dom_classes": ["course-predict"], "children": ["IPY_MODEL_c"]}},
     "c": {"state": {"_dom_classes": ["course-predict-choice"], "index": 7,
                     "_options_labels": ["a"]}}},
    {"m": {"state": {"points": [[0, 0], [1, 1]], "settings": {"s": {"curve": "M"}},
                     "setting": "s", "view": "wide"}}},
])
def test_a_malformed_widget_state_never_breaks_a_save(states):
    output = {"output_type": "display_data", "metadata": {},
              "data": {WIDGET_MIME: {"model_id": "m"}, "text/plain": "Box()"}}
    notebook = {"cells": [{"cell_type": "code", "source": "", "metadata": {},
                           "outputs": [output]}],
                "metadata": {"widgets": {WIDGET_STATE_MIME: {"state": states}}}}
    freeze_explorers(notebook)
    outputs = notebook["cells"][0]["outputs"]
    assert outputs == [output] or not any(WIDGET_MIME in o.get("data", {}) for o in outputs)


def test_an_explorer_shown_with_its_picture_keeps_it_without_widget_state():
    """What CurveExplorer._repr_mimebundle_ could return (saved_state.explorer_mimebundle):
    saved without widget state, the notebook keeps the picture of the curve as shown."""
    import anywidget

    explorer = bezier_explorer()
    # The widget's own bundle (the view alone), whatever the explorer adds to it itself.
    data, metadata = saved_state.explorer_mimebundle(
        anywidget.AnyWidget._repr_mimebundle_(explorer), explorer.get_state())
    assert WIDGET_MIME in data and metadata[FALLBACK_KEY] is True
    notebook = {"cells": [{"cell_type": "code", "source": "", "metadata": {}, "outputs": [
        {"output_type": "display_data", "metadata": metadata, "data": data}]}],
        "metadata": {}}
    assert freeze_explorers(notebook) == 1
    hint, kept = notebook["cells"][0]["outputs"]
    assert WIDGET_MIME not in kept["data"]
    drawn = _path_points(kept["data"]["image/svg+xml"], "course-curve")
    expected = _to_pixels(BezierCurve(np.array(explorer.points))(explorer.lam), explorer.view)
    np.testing.assert_allclose(drawn, expected, rtol=0, atol=0.0051)
