"""What a saved lesson shows when it is opened again without a kernel: the explorer's picture.

A live explorer is a widget. Its output in the notebook holds only the id of a widget
model that lives in the kernel, so a lesson saved and opened again later (the kernel gone)
would show "Error displaying widget: model not found" in JupyterLab and Notebook 7.

So the output of every explorer carries a PNG of its figure beside the widget view (see
:mod:`course.widgets._base`), and as the student moves it, the explorer keeps the latest
picture in a small file of its own, named by its widget model's id, in Jupyter's runtime
folder (:func:`snapshot_path`). When the notebook is saved, the Jupyter server runs
:func:`pre_save_hook`, which rewrites the file on disk (the notebook open in the browser is
not touched): each output that holds both a widget view and a picture becomes a one-line
hint and the latest picture. Opened again, the lesson shows the last figure; running the
cell makes the explorer live again.

The explorers drawn in the browser (:mod:`course.widgets.browser`) and the predictions
(:func:`course.widgets.predict`) keep their state in the page: a dragged point, a chosen
option, a committed guess and what its reveal showed. For them the hook reads the widget
state that JupyterLab and Notebook 7 put into the notebook they save (their setting *Save
widget state automatically*, which :func:`install_server_config` makes the default) and
draws each one's last state as plain outputs (:mod:`course.saved_state`): an SVG picture of
the explorer's curve with the coordinates of its points in words, and the prediction's
question, options, guess, verdict and revealed figures. It then drops from the saved widget
state every model no output shows any more. A prediction saved without widget state keeps
the question it shows beside its widget (marked by :data:`FALLBACK_KEY`).

The picture cannot travel through the notebook itself: JupyterLab only lets a cell's
output change in answer to that cell's own execution, and an explorer redraws in answer
to a slider, long after its cell ran. The kernel and the Jupyter server share the runtime
folder, so the file is the channel.

The hook is registered by this module as a Jupyter server extension, enabled by the file
``etc/jupyter/jupyter_server_config.d/curves-course.json`` in the environment, which the
server behind JupyterLab and Notebook 7 alike reads (both save through it). An editable
install (``pip install -e``) cannot install such a file (setuptools leaves ``data_files``
out of editable installs), so ``python -m course lab`` writes it
(:func:`install_server_config`) before it starts JupyterLab on the lessons; once written,
a plain ``jupyter lab`` or ``jupyter notebook`` in the same environment uses it too.

This module imports nothing heavy: the Jupyter server imports it at start-up.
"""

import argparse
import base64
import contextlib
import json
import os
import pathlib
import re
import sys
import tempfile
import time

from course import saved_state as _state
from course._paths import ROOT

#: The widget view's MIME type (ipywidgets).
WIDGET_MIME = "application/vnd.jupyter.widget-view+json"

#: The saved widget state's MIME type, in a notebook's metadata (ipywidgets).
WIDGET_STATE_MIME = "application/vnd.jupyter.widget-state+json"

#: What the saved picture says, above it.
HINT = "*A saved picture: run the cell to make the explorer live again (Shift+Enter).*"

#: What a widget's saved text says, above it.
HINT_LIVE = "*Saved as it was first shown: run the cell to make it live again (Shift+Enter).*"

#: An output's metadata key saying that the data beside its widget view is the course's own
#: stand-in for it (a prediction's question), to keep when the widget cannot be.
FALLBACK_KEY = "curves-course-fallback"

#: The JupyterLab (and Notebook 7) setting that saves the widgets' state with the notebook,
#: so that the save hook sees what the page showed: the course's default for it.
LAB_SETTINGS = {"@jupyter-widgets/jupyterlab-manager:plugin": {"saveState": True}}

#: Snapshots older than this (seconds) are removed when a new one is written.
SNAPSHOT_MAX_AGE = 7 * 24 * 3600

_MODEL_ID = re.compile(r"^[A-Za-z0-9_-]{1,128}$")


def snapshot_folder():
    """The folder of the explorers' latest pictures: ``curves-course`` in Jupyter's runtime
    folder, which a kernel and the server that started it agree on."""
    from jupyter_core.paths import jupyter_runtime_dir

    return pathlib.Path(jupyter_runtime_dir()) / "curves-course-snapshots"


def snapshot_path(model_id, folder=None):
    """Where the latest picture of the widget ``model_id`` is kept.

    Raises
    ------
    ValueError
        If ``model_id`` is not a widget model id (letters, digits, ``-`` and ``_``).
    """
    if not isinstance(model_id, str) or not _MODEL_ID.match(model_id):
        raise ValueError(f"model_id must be a widget model id, got {model_id!r}")
    return pathlib.Path(folder or snapshot_folder()) / f"{model_id}.png"


def write_snapshot(model_id, png, folder=None):
    """Keep ``png`` (the bytes of a PNG) as the latest picture of widget ``model_id``.

    The file is replaced in one step (a reader never sees half of it).
    """
    if not isinstance(png, (bytes, bytearray)):
        raise TypeError(f"png must be the bytes of a PNG, got {type(png).__name__}")
    path = snapshot_path(model_id, folder)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, suffix=".part")
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(png)
        os.replace(temporary, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temporary)
        raise
    return path


def prune_snapshots(folder=None, max_age=SNAPSHOT_MAX_AGE, now=None):
    """Remove pictures older than ``max_age`` seconds; return how many were removed."""
    folder = pathlib.Path(folder or snapshot_folder())
    now = time.time() if now is None else now
    removed = 0
    for path in folder.glob("*.png"):
        try:
            if now - path.stat().st_mtime > max_age:
                path.unlink()
                removed += 1
        except OSError:
            continue
    return removed


def _frozen_outputs(png_base64, shown=None):
    """The hint and the picture, shown as wide as the explorer showed it (``shown``, its
    ``image/png`` metadata: an inline explorer's PNG has twice the pixels it is shown at;
    the width alone, so that the latest picture keeps its own aspect)."""
    hint = {"output_type": "display_data", "metadata": {},
            "data": {"text/markdown": HINT, "text/plain": HINT}}
    size = {key: shown[key] for key in ("width",)
            if isinstance(shown, dict) and isinstance(shown.get(key), (int, float))}
    picture = {"output_type": "display_data", "metadata": {"image/png": size} if size else {},
               "data": {"image/png": png_base64, "text/plain": "<saved picture of an explorer>"}}
    return [hint, picture]


def _latest_picture(data, folder):
    """The newest picture of a widget output: its snapshot file, else the one it carries."""
    view = data.get(WIDGET_MIME)
    model_id = view.get("model_id") if isinstance(view, dict) else None
    if isinstance(model_id, str) and _MODEL_ID.match(model_id):
        try:
            png = snapshot_path(model_id, folder).read_bytes()
        except OSError:
            pass
        else:
            if png.startswith(b"\x89PNG"):
                return base64.b64encode(png).decode("ascii")
    picture = data.get("image/png")
    return picture if isinstance(picture, str) and picture else None


def widget_states(notebook):
    """The widget models' saved state in ``notebook``, by model id (empty if none).

    JupyterLab and Notebook 7 write it into the notebook's metadata when their widget
    setting *Save widget state automatically* is on (:func:`install_server_config` turns
    it on): ``metadata.widgets["application/vnd.jupyter.widget-state+json"].state``.
    """
    metadata = notebook.get("metadata") if isinstance(notebook, dict) else None
    widgets = metadata.get("widgets") if isinstance(metadata, dict) else None
    saved = widgets.get(WIDGET_STATE_MIME) if isinstance(widgets, dict) else None
    states = saved.get("state") if isinstance(saved, dict) else None
    return {key: value for key, value in states.items()
            if isinstance(key, str) and isinstance(value, dict)} if isinstance(
        states, dict) else {}


def freeze_output(output, states=None, folder=None, nested=False):
    """The outputs that replace one widget output in the saved file, or None to keep it.

    In this order, the first that applies:

    1. the saved state of its model is a browser-drawn explorer's: a hint, an SVG picture
       of its last curve and its text (:func:`course.saved_state.explorer_outputs`);
    2. it is a prediction's: a hint, its question with the choice and verdict, and what
       the reveal showed, itself frozen (:func:`course.saved_state.prediction_outputs`);
    3. it carries a picture (a matplotlib explorer): a hint and its latest picture (the
       snapshot file the kernel keeps, else the picture it was shown with);
    4. it carries a stand-in the course put beside the view (output metadata
       :data:`FALLBACK_KEY`: a prediction's question, or an explorer's picture from
       :func:`course.saved_state.explorer_mimebundle`): a hint and that stand-in.

    A widget output none of these fit is kept as it is at the top of a cell (a plain widget
    the student made); inside a prediction's reveal (``nested``) its widget view is left out
    and whatever else it carries is kept.
    """
    data = output.get("data") if isinstance(output, dict) else None
    if not isinstance(data, dict) or WIDGET_MIME not in data:
        return None if not nested else [output]
    states = states or {}
    view = data.get(WIDGET_MIME)
    model_id = view.get("model_id") if isinstance(view, dict) else None
    entry = states.get(model_id) if isinstance(model_id, str) else None
    state = entry.get("state") if isinstance(entry, dict) else None
    if _state.is_explorer_state(state):
        try:
            return _state.explorer_outputs(state)
        except ValueError:
            pass
    if _state.is_prediction_state(state):
        return _state.prediction_outputs(
            state, states, lambda inner: freeze_output(inner, states, folder, nested=True))
    picture = _latest_picture(data, folder)
    if picture is not None:
        shown = (output.get("metadata") or {}).get("image/png")
        return _frozen_outputs(picture, shown)
    rest = {key: value for key, value in data.items() if key != WIDGET_MIME}
    if (output.get("metadata") or {}).get(FALLBACK_KEY) and rest:
        hint = {"text/markdown": HINT_LIVE, "text/plain": HINT_LIVE}
        return [{"output_type": "display_data", "metadata": {}, "data": hint},
                {"output_type": "display_data", "metadata": {}, "data": rest}]
    if nested:
        return [{"output_type": "display_data", "metadata": {}, "data": rest}] if [
            key for key in rest if key != "text/plain"] else []
    return None


def _prune_widget_states(notebook):
    """Keep in the saved widget state only the models a widget output still shows (and the
    models they refer to); drop the widget state when none is left."""
    metadata = notebook.get("metadata")
    widgets = metadata.get("widgets") if isinstance(metadata, dict) else None
    saved = widgets.get(WIDGET_STATE_MIME) if isinstance(widgets, dict) else None
    states = saved.get("state") if isinstance(saved, dict) else None
    if not isinstance(states, dict):
        return
    wanted = set()
    for cell in notebook.get("cells", []) or []:
        if isinstance(cell, dict):
            wanted |= _state.references(cell.get("outputs") or [])
    keep, stack = set(), list(wanted)
    while stack:
        model_id = stack.pop()
        if model_id in keep or model_id not in states:
            continue
        keep.add(model_id)
        stack.extend(_state.references(states[model_id]))
    if keep:
        saved["state"] = {key: value for key, value in states.items() if key in keep}
    else:
        del widgets[WIDGET_STATE_MIME]
        if not widgets:
            del metadata["widgets"]


def freeze_explorers(notebook, folder=None):
    """Turn every explorer's and prediction's widget output into its last state.

    Each widget output is replaced as :func:`freeze_output` says; every other output, and
    a widget output it does not know (a plain widget the student made), is left exactly as
    it is. Then the saved widget state keeps only the models an output still shows.

    Parameters
    ----------
    notebook : dict
        A notebook in nbformat 4 form (the ``content`` of a Jupyter contents model),
        changed in place.
    folder : str or pathlib.Path, optional
        Where the latest pictures are (default :func:`snapshot_folder`).

    Returns
    -------
    int
        How many outputs were frozen.
    """
    states = widget_states(notebook)
    frozen = 0
    for cell in notebook.get("cells", []) or []:
        if not isinstance(cell, dict) or cell.get("cell_type") != "code":
            continue
        kept = []
        for output in cell.get("outputs") or []:
            replaced = freeze_output(output, states, folder)
            if replaced is None:
                kept.append(output)
            else:
                kept.extend(replaced)
                frozen += 1
        if "outputs" in cell:
            cell["outputs"] = kept
    if states:
        _prune_widget_states(notebook)
    return frozen


def pre_save_hook(model, **kwargs):
    """A Jupyter server pre-save hook: freeze the explorers of a notebook being saved.

    Only notebooks are changed; any other file, or a model without content, passes
    through untouched.
    """
    if model.get("type") == "notebook" and isinstance(model.get("content"), dict):
        freeze_explorers(model["content"])


#: The server configuration that switches the hook on: this module is a Jupyter server
#: extension (see :func:`_load_jupyter_server_extension`).
SERVER_CONFIG = {"ServerApp": {"jpserver_extensions": {__name__: True}}}


def _jupyter_server_extension_points():
    """Tell the Jupyter server that this module is a server extension."""
    return [{"module": __name__}]


def _load_jupyter_server_extension(serverapp):
    """Register :func:`pre_save_hook` with the server's contents manager."""
    serverapp.contents_manager.register_pre_save_hook(pre_save_hook)
    with contextlib.suppress(OSError, ImportError):
        prune_snapshots()
    serverapp.log.info("curves-course: saved lessons keep their explorers' pictures")


def server_config_path(prefix=None):
    """Where :func:`install_server_config` writes the configuration, under ``prefix``.

    Parameters
    ----------
    prefix : str or pathlib.Path, optional
        The environment's root; default ``sys.prefix`` (the virtual environment).
    """
    root = pathlib.Path(sys.prefix if prefix is None else prefix)
    return root / "etc" / "jupyter" / "jupyter_server_config.d" / "curves-course.json"


def lab_settings_path(prefix=None):
    """Where :func:`install_server_config` writes the course's JupyterLab setting defaults
    (read by JupyterLab and Notebook 7 alike), under ``prefix`` (default ``sys.prefix``)."""
    root = pathlib.Path(sys.prefix if prefix is None else prefix)
    return (root / "share" / "jupyter" / "lab" / "settings" / "overrides.d"
            / "curves-course.json")


def _write_if_changed(path, text):
    try:
        if path.read_text(encoding="utf-8") == text:
            return False
    except OSError:
        pass
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return True


def install_server_config(prefix=None):
    """Enable the server extension that freezes explorers on save, in this environment.

    Writes the server configuration (:func:`server_config_path`) and the JupyterLab
    default that saves the widgets' state with a notebook (:func:`lab_settings_path`,
    :data:`LAB_SETTINGS`; a student's own setting still wins), from which the hook draws
    the browser explorers and the predictions as they were left.

    Returns the server configuration's path if anything was written, else None.

    Raises
    ------
    PermissionError
        If the environment cannot be written to (a system-wide Python): use a virtual
        environment, as the README says.
    """
    path = server_config_path(prefix)
    wrote = _write_if_changed(path, json.dumps(SERVER_CONFIG, indent=2) + "\n")
    wrote = _write_if_changed(lab_settings_path(prefix),
                              json.dumps(LAB_SETTINGS, indent=2) + "\n") or wrote
    return path if wrote else None


def main_lab(argv=None):
    """Entry point of ``python -m course lab``: configure Jupyter, then open the lessons."""
    parser = argparse.ArgumentParser(
        prog="python -m course lab",
        description="Open the lessons in JupyterLab, with saved lessons keeping their "
                    "explorers' pictures. Arguments after the options go to jupyter lab.")
    parser.add_argument("--install-only", action="store_true",
                        help="only write the Jupyter configuration (for Notebook 7: then run "
                             "jupyter notebook)")
    args, rest = parser.parse_known_args(argv)
    written = install_server_config()
    if written is not None:
        print(f"wrote {written} and {lab_settings_path()}: saved lessons keep their "
              "explorers' and predictions' last state", file=sys.stderr)
    if args.install_only:
        return 0
    if not rest:
        lessons = ROOT / "notebooks"
        rest = [str(lessons)] if lessons.is_dir() else []
    command = [sys.executable, "-m", "jupyterlab", *rest]
    try:
        import jupyterlab  # noqa: F401
    except ImportError:
        print("python -m course lab needs JupyterLab; install it with: "
              'python -m pip install -e ".[lab]"', file=sys.stderr)
        return 2
    os.execv(sys.executable, command)
    return 0  # not reached: execv replaces this process
