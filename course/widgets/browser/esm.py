"""The ES modules of the browser-drawn explorers, composed from their shared parts.

anywidget loads a widget's module from a blob URL, where a relative ``import`` has nothing
to resolve against, and the book embeds the same text in a page. So the parts every
explorer shares (``handles.js``: SVG elements, the data-to-view-box map, the throttled
sending of the points, the draggable point handles) are written once and put before each
explorer's own module (``explorer.js``, ``canonical.js``), which uses them as functions of
the same module; only the explorer's own ``export default`` is exported.
"""

import pathlib

HERE = pathlib.Path(__file__).resolve().parent

#: The shared sources, in order, that come before every explorer's module.
SHARED = ("handles.js",)


def module_source(name):
    """The text of the ES module ``name`` (a file here), with the shared parts before it.

    Parameters
    ----------
    name : str
        The explorer's own module, ``"explorer.js"`` or ``"canonical.js"``.

    Returns
    -------
    str
        One ES module: every file of :data:`SHARED`, then ``name``.
    """
    path = HERE / name
    if name in SHARED or path.suffix != ".js" or not path.is_file():
        raise ValueError(f"name={name!r}: not an explorer's module in {HERE} "
                         f"(the shared parts are {', '.join(SHARED)})")
    parts = [(HERE / part).read_text(encoding="utf-8") for part in SHARED]
    return "\n".join(parts + [path.read_text(encoding="utf-8")])
