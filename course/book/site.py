"""Build the site: run the lessons (with a cache), write the Jupyter Book source, build it.

Steps of :func:`build`:

1. each lesson (every ``notebooks/*.ipynb``) is run in a fresh kernel with the hook of
   :mod:`course.book.frames` (only with ``execute=True``); the executed notebook is kept
   in the cache folder under a key made of the notebook and the ``course`` package's
   source, so a second build of unchanged lessons runs nothing; afterwards each built
   lesson keeps only its current entry (:func:`prune_cache`), so old keys do not pile up;
2. the pages are prepared (:mod:`course.book.pages`), each static explorer's frames are
   written as image files and its output becomes an HTML slider;
3. ``jupyter-book build`` (Jupyter Book 1: Sphinx with MyST-NB, execution off) makes the
   HTML; MathJax 3 is copied in from a local npm copy so that nothing comes from the
   network.
"""

import base64
import concurrent.futures
import hashlib
import html
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import time

from course._paths import ROOT
from course.book import frames as _frames
from course.book.pages import (
    WIDGET_VIEW,
    BookError,
    check_published,
    glossary_markdown,
    landing_markdown,
    prepare_exercise,
    prepare_lesson,
    source,
    with_download_box,
)

TEMPLATE = pathlib.Path(__file__).resolve().parent.parent / "templates" / "book"
#: The course's versions of theme templates (Sphinx ``templates_path``): accessible buttons.
THEME_TEMPLATES = TEMPLATE.parent / "book_templates"
#: Where the MathJax 3 copy comes from: the npm package ``mathjax@3`` installed under the
#: alias ``mathjax3`` (the slides keep ``mathjax@2`` under its own name in the same folder).
MATHJAX_DIR = ROOT / "build" / "vendor" / "node_modules" / "mathjax3"
NPM_COMMAND = 'npm install --prefix build/vendor "mathjax3@npm:mathjax@3"'
#: The parts of MathJax's ``es5`` folder the pages use (TeX in, HTML-CSS out, its fonts,
#: the menu and the TeX extensions it loads on demand).
MATHJAX_PARTS = ("tex-chtml-full.js", "input/tex", "output/chtml", "ui", "a11y",
                 "adaptors", "startup.js", "core.js", "loader.js")
CACHE_DIR = ROOT / "build" / "book-cache"
#: The source folder whose files land in the site's ``_static``.
STATIC = "_course_static"


def find_mathjax(directory=None):
    """Return the ``es5`` folder of a local MathJax 3, or raise BookError saying how to get it."""
    base = pathlib.Path(directory) if directory is not None else MATHJAX_DIR
    for candidate in (base, base / "es5"):
        if (candidate / "tex-chtml-full.js").is_file():
            return candidate
    raise BookError(f"--mathjax {base}: no MathJax 3 there (es5/tex-chtml-full.js). The site "
                    f"must not load it from the network; get a local copy with `{NPM_COMMAND}`")


# --------------------------------------------------------------------------- execution

def _local_control_sources(notebook):
    """Sources of the code cells that come right after text about local control."""
    found, text = [], ""
    for cell in notebook["cells"]:
        if cell.get("cell_type") == "markdown":
            text += source(cell).lower()
        elif cell.get("cell_type") == "code":
            if "local control" in text:
                found.append(source(cell))
            text = ""
    return found


def cache_key(path):
    """A key for an executed lesson: its file, the course package and the frame settings.

    The package's ES modules count too: an executed lesson holds the source of the
    browser-drawn explorers it embeds (``explorer.js``). The builder's own modules are left
    out (they do not change what the kernel computes), except :mod:`course.book.frames`,
    which renders the static explorers.
    """
    digest = hashlib.sha256(pathlib.Path(path).read_bytes())
    package = pathlib.Path(__file__).resolve().parents[1]
    for name in sorted([*package.rglob("*.py"), *package.rglob("*.js")]):
        if name.parent.name == "book" and name.name != "frames.py":
            continue
        digest.update(name.relative_to(package).as_posix().encode())
        digest.update(name.read_bytes())
    digest.update(repr((_frames.DPI, _frames.BUDGET, _frames.MAX_FRAMES)).encode())
    return digest.hexdigest()[:20]


def execute_lesson(path, timeout=300):
    """Run one lesson with the static-explorer hook; return the executed notebook (dict)."""
    import nbformat

    from course.notebook_tools import execute

    path = pathlib.Path(path)
    notebook = nbformat.read(path, as_version=4)
    hook = nbformat.v4.new_code_cell(
        "from course.book.frames import install as _course_book_install\n"
        f"_course_book_install(get_ipython(), {_local_control_sources(notebook)!r})\n"
        "del _course_book_install\n"
        # Every figure then carries its description as the PNG's alt metadata.
        "import course.plotting as _course_plotting\n"
        "_course_plotting.install_alt_text(get_ipython())\ndel _course_plotting")
    notebook.cells.insert(0, hook)
    env = {"MPLBACKEND": os.environ.pop("MPLBACKEND", None)}
    try:
        execute(notebook, path, timeout=timeout)
    finally:
        if env["MPLBACKEND"] is not None:
            os.environ["MPLBACKEND"] = env["MPLBACKEND"]
    del notebook.cells[0]
    return json.loads(nbformat.writes(notebook))


def _execute_to(args):
    path, target = args
    started = time.monotonic()
    notebook = execute_lesson(path)
    target = pathlib.Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    partial = target.with_suffix(".partial")
    partial.write_text(json.dumps(notebook), encoding="utf-8")
    partial.replace(target)
    return str(path), time.monotonic() - started


#: A cache entry's file name: ``<lesson stem>-<cache_key>.ipynb``, or ``.partial`` while it
#: is being written.
_CACHE_ENTRY = re.compile(r"(?P<stem>.+)-(?P<key>[0-9a-f]{20})\.(?:ipynb|partial)")


def prune_cache(cache_dir, current):
    """Delete the cache entries of the given lessons that are no longer current.

    Parameters
    ----------
    cache_dir : path-like
        The cache folder (missing is fine: nothing to prune).
    current : iterable of path-like
        The current entry of each lesson, ``<stem>-<key>.ipynb`` as
        :func:`executed_lessons` names it. For each of these lessons every other entry
        (an older key, or a ``.partial`` file left by an interrupted run) is deleted.
        Entries of other lessons and files that are not cache entries are left alone, so
        a build of a few lessons does not throw away the others' cache.

    Returns
    -------
    list of pathlib.Path
        The files deleted, sorted.
    """
    cache_dir = pathlib.Path(cache_dir)
    keep = {pathlib.Path(path).name for path in current}
    stems = set()
    for name in keep:
        match = _CACHE_ENTRY.fullmatch(name)
        if not match or not name.endswith(".ipynb"):
            raise ValueError(f"current: {name!r} is not a cache entry <lesson>-<key>.ipynb")
        stems.add(match["stem"])
    if not cache_dir.is_dir():
        return []
    removed = []
    for entry in sorted(cache_dir.iterdir()):
        match = _CACHE_ENTRY.fullmatch(entry.name)
        if match and match["stem"] in stems and entry.name not in keep and entry.is_file():
            entry.unlink()
            removed.append(entry)
    return removed


def executed_lessons(paths, cache_dir=CACHE_DIR, jobs=2, log=print):
    """Return {path: executed notebook}, running only the lessons the cache lacks.

    Once every lesson's entry is in the cache, the lessons' stale entries are pruned
    (:func:`prune_cache`).
    """
    from course.notebook_tools import Progress

    cache_dir = pathlib.Path(cache_dir)
    targets = {path: cache_dir / f"{path.stem}-{cache_key(path)}.ipynb" for path in paths}
    todo = [(str(p), str(t)) for p, t in targets.items() if not t.is_file()]
    progress = Progress(len(targets), log)
    for path, target in targets.items():
        if target.is_file():
            progress.cached(path.stem)
    if todo:
        log(f"running {len(todo)} lesson(s) ({len(paths) - len(todo)} from the cache), "
            f"{jobs} at a time")

        def report(done):
            name, seconds = done
            progress.done(pathlib.Path(name).stem, seconds)

        if jobs > 1 and len(todo) > 1:
            import multiprocessing

            context = multiprocessing.get_context("spawn")
            # The workers import the kernel's packages, and with them debugpy, whose warning
            # about frozen modules (no debugger is attached to a build) would reach the
            # terminal from each worker; the workers inherit this environment.
            os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")
            with concurrent.futures.ProcessPoolExecutor(jobs, mp_context=context) as pool:
                for future in concurrent.futures.as_completed(
                        [pool.submit(_execute_to, item) for item in todo]):
                    report(future.result())
        else:
            for item in todo:
                report(_execute_to(item))
    executed = {path: json.loads(target.read_text(encoding="utf-8"))
                for path, target in targets.items()}
    removed = prune_cache(cache_dir, targets.values())
    if removed:
        log(f"pruned {len(removed)} old cache entr{'y' if len(removed) == 1 else 'ies'} "
            f"from {cache_dir}")
    return executed


# --------------------------------------------------------------------------- static explorers

def static_explorer_html(payload, name, static_dir, download):
    """Write an explorer's frames under ``static_dir``; return the HTML of its slider.

    Parameters
    ----------
    payload : dict
        The :data:`course.book.frames.MIME` output.
    name : str
        A unique stem for the image files.
    static_dir : pathlib.Path
        The site's ``_static/explorers`` folder.
    download : str
        The notebook's file name (for the note that the live explorer is there).
    """
    static_dir.mkdir(parents=True, exist_ok=True)
    sources = []
    for k, frame in enumerate(payload["frames"]):
        extension = "jpg" if frame["mime"] == "image/jpeg" else "png"
        (static_dir / f"{name}-{k}.{extension}").write_bytes(base64.b64decode(frame["data"]))
        sources.append(f"../_static/explorers/{name}-{k}.{extension}")
    initial = payload["initial"]
    labels = payload["labels"]
    control = html.escape(payload["control"])
    escape = lambda value: html.escape(json.dumps(value), quote=True)  # noqa: E731
    return (
        f'<figure class="static-explorer" data-explorer="{html.escape(payload["explorer"])}">\n'
        f'<figcaption class="static-explorer-title">{html.escape(payload["title"])}</figcaption>\n'
        f'<div class="static-explorer-control"><label>{control} = <output>'
        f'{html.escape(labels[initial])}</output><br>\n'
        f'<input type="range" class="static-explorer-slider" min="0" max="{len(sources) - 1}" '
        f'step="1" value="{initial}" aria-label="{control}" data-frames="{escape(sources)}" '
        f'data-labels="{escape(labels)}"></label></div>\n'
        f'<img class="static-explorer-image" src="{sources[initial]}" '
        f'alt="{html.escape(payload["title"])}, {control} = {html.escape(labels[initial])}">\n'
        f'<p class="static-explorer-note">A static explorer: {len(sources)} pictures rendered '
        f'when this site was built, for {control}, the control that shows the idea best. '
        f'Move the slider (or use the arrow keys). The live explorer, with all its controls, '
        f'is in the notebook <code>{html.escape(download)}</code> (see "Run this page '
        f'yourself" above).</p>\n</figure>')


def staticize(notebook, stem, static_dir, download):
    """Turn static-explorer outputs into HTML sliders and drop live widget views.

    Returns the number of static explorers on the page. Raises BookError if an explorer
    could not be rendered, or a cell shows a live widget that no static explorer replaces.
    """
    count, missing = 0, []
    for k, cell in enumerate(notebook["cells"]):
        outputs = cell.get("outputs", [])
        if not outputs:
            continue
        has_static = any(_frames.MIME in o.get("data", {}) for o in outputs)
        kept = []
        for output in outputs:
            data = output.get("data", {})
            if _frames.MIME in data and "failed" in data[_frames.MIME]:
                missing.append(f"cell {k}: {data[_frames.MIME]['failed']}")
            elif _frames.MIME in data and "html" in data[_frames.MIME]:
                count += 1  # a browser-drawn explorer, embedded whole (course.book.frames)
                kept.append({"output_type": "display_data", "metadata": {},
                             "data": {"text/html": data[_frames.MIME]["html"]}})
            elif _frames.MIME in data:
                count += 1
                markup = static_explorer_html(data[_frames.MIME], f"{stem}-{k}-{count}",
                                              static_dir, download)
                kept.append({"output_type": "display_data", "metadata": {},
                             "data": {"text/html": markup}})
            elif WIDGET_VIEW in data:
                if has_static:
                    continue  # the slider above shows this explorer
                missing.append(f"cell {k}: a live widget that is not an explorer's value "
                               f"({source(cell).strip().splitlines()[-1][:60]!r})")
                static = {key: v for key, v in data.items() if key not in (WIDGET_VIEW,)}
                if set(static) - {"text/plain"}:
                    kept.append(dict(output, data=static))
            else:
                kept.append(output)
        cell["outputs"] = kept
    if missing:
        raise BookError(f"{stem}: no static explorer for " + "; ".join(missing))
    return count


# --------------------------------------------------------------------------- figures

#: matplotlib's own text/plain of a figure, which says nothing about what it shows.
_BARE_FIGURE = re.compile(r"<Figure size [^>]*>")

#: The alternative text of a figure that came without a description (counted and logged).
NO_DESCRIPTION = "A figure drawn by the code above (no description was recorded)"


def figure_alt(output, mime):
    """The alternative text of an image output: its ``alt`` metadata, else its text/plain.

    Returns None when neither says anything (matplotlib's bare ``<Figure size ...>``).
    """
    alt = (output.get("metadata", {}).get(mime) or {}).get("alt")
    if not alt:
        text = output.get("data", {}).get("text/plain", "")
        text = "".join(text) if isinstance(text, list) else text
        alt = None if not text.strip() or _BARE_FIGURE.fullmatch(text.strip()) else text
    return " ".join(alt.split()) if alt else None


def describe_images(notebook, stem, static_dir):
    """Write each image output as a file and show it as ``<img alt=...>``; return the count
    of images that had no description.

    MyST-NB names an image output's file by its hash and writes that as the ``alt`` of the
    ``<img>``; here the description the plotting functions recorded becomes the ``alt``.
    """
    static_dir.mkdir(parents=True, exist_ok=True)
    undescribed = 0
    for cell in notebook["cells"]:
        for k, output in enumerate(cell.get("outputs", [])):
            data = output.get("data", {})
            mime = next((m for m in ("image/png", "image/jpeg") if m in data), None)
            if mime is None or "text/html" in data:
                continue
            raw = data[mime]
            raw = "".join(raw) if isinstance(raw, list) else raw
            content = base64.b64decode(raw)
            name = f"{stem}-{hashlib.sha256(content).hexdigest()[:16]}." + mime.split("/")[1]
            (static_dir / name).write_bytes(content)
            alt = figure_alt(output, mime)
            if alt is None:
                undescribed += 1
                alt = NO_DESCRIPTION
            size = output.get("metadata", {}).get(mime) or {}
            width = f' width="{int(size["width"])}"' if "width" in size else ""
            cell["outputs"][k] = {
                "output_type": "display_data", "metadata": {},
                "data": {"text/html": f'<figure class="course-figure"><img '
                                      f'src="../_static/figures/{name}"{width} '
                                      f'alt="{html.escape(alt, quote=True)}"></figure>'}}
    return undescribed


# --------------------------------------------------------------------------- the book

def _config(mathjax):
    return {
        "title": "Three Dimensional Curves",
        "author": "curves-course",
        "copyright": "the curves-course authors",
        "only_build_toc_files": True,
        "exclude_patterns": ["_build", "_extra", "_templates", STATIC, "**.ipynb_checkpoints"],
        "execute": {"execute_notebooks": "off"},
        "parse": {"myst_enable_extensions": ["colon_fence", "dollarmath", "amsmath",
                                             "substitution", "tasklist", "html_image"],
                  "myst_dmath_double_inline": True},
        "html": {"use_repository_button": False, "use_issues_button": False,
                 "use_edit_page_button": False, "use_multitoc_numbering": False,
                 "home_page_in_navbar": True,
                 "extra_footer": "Built by <code>python -m course book</code>; works "
                                 "offline, from a folder or a USB stick."},
        "launch_buttons": {"notebook_interface": "jupyterlab", "binderhub_url": "",
                           "jupyterhub_url": "", "thebe": False, "colab_url": ""},
        "repository": {"url": "", "path_to_book": "", "branch": "main"},
        "sphinx": {"config": {
            "mathjax_path": f"{mathjax}/tex-chtml-full.js",
            "mathjax3_config": {"options": {"menuOptions": {"settings": {
                "assistiveMml": False, "collapsible": False, "explorer": False}}}},
            "nb_ipywidgets_js": {},
            # Jupyter Book's extensions without sphinx_thebe (Thebe runs the code on a
            # remote Binder; its script is the one the pages would load from unpkg) and
            # intersphinx (inventories from the network).
            "extensions": ["sphinx_togglebutton", "sphinx_copybutton", "myst_nb",
                           "jupyter_book", "sphinx_comments", "sphinx_external_toc",
                           "sphinx_design", "sphinx_book_theme"],
            # Not "_static": Jupyter Book would add every .js file there (all of MathJax's
            # components) to every page.
            "html_static_path": [STATIC],
            "templates_path": ["_templates"],
            "html_extra_path": ["_extra"],
            "html_context": {"default_mode": "light"},
            "html_favicon": f"{STATIC}/favicon.svg",
            "html_css_files": ["book.css"],
            "html_js_files": ["static-explorer.js"],
            "html_show_sourcelink": False,
            "html_theme_options": {
                "use_download_button": False, "use_fullscreen_button": False,
                "use_repository_button": False, "use_issues_button": False,
                "use_edit_page_button": False, "home_page_in_navbar": True,
                "show_navbar_depth": 1, "navigation_with_keys": False,
                "extra_footer": "Built by <code>python -m course book</code>.",
                "launch_buttons": {}},
            "nb_merge_streams": True,
            "myst_heading_anchors": 3,
            "suppress_warnings": ["myst.header", "mystnb.unknown_mime_type",
                                  "misc.highlighting_failure"],
        }},
    }


def _toc(lessons, exercises):
    return {"format": "jb-book", "root": "index",
            "parts": [{"caption": "Lessons",
                       "chapters": [{"file": f"notebooks/{p.stem}"} for p in lessons]},
                      {"caption": "Exercises",
                       "chapters": [{"file": f"exercises/{p.stem}"} for p in exercises]},
                      {"caption": "Reference", "chapters": [{"file": "glossary"}]}]}


def _yaml(data):
    """JSON is YAML: write the configuration without needing a YAML writer."""
    return json.dumps(data, indent=1, ensure_ascii=False) + "\n"


def write_source(src, lessons, exercises, mathjax, executed=None):
    """Write the Jupyter Book source folder.

    Returns ``({stem: static explorers on its page}, {stem: figures without a description})``.
    """
    import nbformat

    src = pathlib.Path(src)
    if src.exists():
        shutil.rmtree(src)
    (src / "notebooks").mkdir(parents=True)
    (src / "exercises").mkdir()
    shutil.copytree(TEMPLATE, src / STATIC)
    shutil.copytree(THEME_TEMPLATES, src / "_templates")
    vendor = src / STATIC / "mathjax"
    for part in MATHJAX_PARTS:
        origin = mathjax / part
        if origin.is_dir():
            shutil.copytree(origin, vendor / part)
        elif origin.is_file():
            vendor.mkdir(parents=True, exist_ok=True)
            shutil.copy2(origin, vendor / part)
    for kind, paths in (("notebooks", lessons), ("exercises", exercises)):
        (src / "_extra" / "files" / kind).mkdir(parents=True)
        for path in paths:
            shutil.copy2(path, src / "_extra" / "files" / kind / path.name)
    counts, loaded, undescribed = {}, [], {}
    for path in lessons:
        notebook = (executed or {}).get(path) or json.loads(path.read_text(encoding="utf-8"))
        page = prepare_lesson(notebook)
        counts[path.stem] = staticize(page, path.stem, src / STATIC / "explorers", path.name)
        undescribed[path.stem] = describe_images(page, path.stem, src / STATIC / "figures")
        page = with_download_box(page, "notebooks", path.name)
        check_published(page, f"notebooks/{path.name}")
        nbformat.write(nbformat.from_dict(page), src / "notebooks" / path.name)
        loaded.append((path.stem, page))
    exercise_pages = []
    for path in exercises:
        page = with_download_box(prepare_exercise(json.loads(path.read_text("utf-8"))),
                                 "exercises", path.name)
        undescribed[path.stem] = describe_images(page, path.stem, src / STATIC / "figures")
        nbformat.write(nbformat.from_dict(page), src / "exercises" / path.name)
        exercise_pages.append((path.stem, page))
    (src / "index.md").write_text(landing_markdown(loaded, exercise_pages), encoding="utf-8")
    (src / "glossary.md").write_text(glossary_markdown(loaded), encoding="utf-8")
    (src / "_config.yml").write_text(_yaml(_config("mathjax")), encoding="utf-8")
    (src / "_toc.yml").write_text(_yaml(_toc(lessons, exercises)), encoding="utf-8")
    return counts, {stem: n for stem, n in undescribed.items() if n}


#: MyST-NB's folded code cells: a <summary> named "Toggle hidden content" that shows
#: "Show code cell source". The name must hold the visible text (WCAG 2.5.3), so the
#: summary is named by what it shows.
_TOGGLE_SUMMARY = '<summary aria-label="Toggle hidden content">'


def accessible_names(page):
    """Name MyST-NB's folded cells by their visible text in the built ``page`` (in place)."""
    text = page.read_text(encoding="utf-8")
    if _TOGGLE_SUMMARY in text:
        page.write_text(text.replace(_TOGGLE_SUMMARY, "<summary>"), encoding="utf-8")


def build(out="build/book", execute=False, root=ROOT, mathjax=None, cache_dir=CACHE_DIR,
          jobs=2, log=print):
    """Build the site into ``out``; return a summary dict (pages, explorers, bytes, seconds).

    Parameters
    ----------
    out : path-like
        The site's folder (replaced); open ``out/index.html``.
    execute : bool
        Run the lessons (from the cache when unchanged) so that figures and static
        explorers are on the pages; without it the pages show the notebooks as stored.
    root : path-like
        The folder holding ``notebooks/`` and ``exercises/``.
    mathjax : path-like, optional
        A local MathJax 3 (default ``build/vendor/node_modules/mathjax3``).
    """
    started = time.monotonic()
    root, out = pathlib.Path(root), pathlib.Path(out).resolve()
    mathjax = find_mathjax(mathjax)
    lessons = sorted((root / "notebooks").glob("*.ipynb"))
    exercises = sorted((root / "exercises").glob("*.ipynb"))
    if not lessons:
        raise BookError(f"no lessons: {root / 'notebooks'} holds no .ipynb")
    executed = executed_lessons(lessons, cache_dir, jobs, log) if execute else None
    work = out.parent / (out.name + ".work")
    counts, undescribed = write_source(work / "src", lessons, exercises, mathjax, executed)
    for stem, count in undescribed.items():
        log(f"{stem}: {count} figure(s) without a description (alt: {NO_DESCRIPTION!r})")
    command = [sys.executable, "-c", "import sys; from jupyter_book.cli.main import main; "
               "sys.argv[0] = 'jupyter-book'; sys.exit(main())", "build", str(work / "src"),
               "--path-output", str(work), "--builder", "html", "--all", "-q"]
    env = dict(os.environ, PYDEVD_DISABLE_FILE_VALIDATION="1")
    result = subprocess.run(command, capture_output=True, text=True, env=env)
    if result.returncode != 0 or not (work / "_build" / "html" / "index.html").is_file():
        raise BookError(f"jupyter-book build failed ({result.returncode}):\n"
                        f"{result.stdout[-3000:]}\n{result.stderr[-3000:]}")
    if out.exists():
        shutil.rmtree(out)
    shutil.move(str(work / "_build" / "html"), str(out))
    for leftover in (".buildinfo", "objects.inv", ".doctrees", "_sources"):
        path = out / leftover
        if path.is_dir():
            shutil.rmtree(path)
        elif path.exists():
            path.unlink()
    for source_map in out.rglob("*.map"):  # the theme's source maps, for its developers
        source_map.unlink()
    for page in out.rglob("*.html"):
        accessible_names(page)
    size = sum(p.stat().st_size for p in out.rglob("*") if p.is_file())
    return {"out": out, "lessons": [p.stem for p in lessons],
            "exercises": [p.stem for p in exercises], "explorers": counts, "bytes": size,
            "undescribed": undescribed,
            "seconds": time.monotonic() - started, "warnings": result.stderr.strip()}
