"""The registry: which catalogues are graded, and every item looked up by its id.

The registry loads an explicit list of catalogue modules, :data:`CATALOGUES`, plus the
extras named in the environment variable ``COURSE_GRADING_CATALOGUES`` (module names or
``.py`` files, separated by ``os.pathsep``: an instructor's own items, or the test
fixtures'). Each catalogue module binds a plain :class:`~course.grading.items.Notebook`
to the name ``NOTEBOOK``; importing it registers nothing. The registry imports the
modules on first use (:func:`get_item`, :func:`all_items`, ...), takes their
``NOTEBOOK``\\ s and checks that item ids are unique across all of them.

It counts as loaded only once all of that has succeeded. A catalogue that cannot be
loaded (a module that does not exist or raises, no ``NOTEBOOK``, a duplicate id) raises
:class:`CatalogueError` naming the entry and the reason, and it raises the same error on
every later call: nothing half-loaded is kept. When ``COURSE_GRADING_CATALOGUES``
changes, the next call loads again with the new extras.

Imports flow one way: ``registry`` imports the catalogue modules (by name, when it
loads), and they import :mod:`course.grading.items`; ``items`` imports neither.

Adding a catalogue
------------------
1. Write ``course/grading/catalogue/<module>.py`` that builds its notebook's items::

       from course.grading.items import Notebook, case

       NOTEBOOK = Notebook("02-natural-splines", kind="lesson")  # or an exercise stem
       NOTEBOOK.function("lesson-thomas", 2, name="thomas", reference=..., cases=...)

   Use ``kind="lesson"`` for "your turn" items in ``notebooks/<name>.ipynb``, the
   default ``kind="exercise"`` for ``solutions/<name>.ipynb``. A lesson and an exercise
   may share a stem; :func:`items_for` (what ``grade`` scores) returns exercise items
   unless asked for ``kind="lesson"``. Item ids are unique across all catalogues: give
   lesson items their own prefix (``"lesson-natural-thomas"``).
2. Add one line to :data:`CATALOGUES` below: ``"course.grading.catalogue.<module>",``.

That is all; ``tests/test_exercises.py`` and ``tests/test_grading_registry.py`` check the
new items (unique ids, the covers tags, and that each module defines ``NOTEBOOK``).
"""

import importlib
import importlib.util
import os

from course.grading.items import Item, Notebook

__all__ = [
    "CATALOGUES",
    "EXTRA_CATALOGUES",
    "CatalogueError",
    "all_items",
    "build",
    "get_item",
    "items_for",
    "load_module",
    "notebook_names",
    "notebooks",
]

#: The catalogue modules, in the order their items are listed. One line per catalogue.
CATALOGUES = (
    "course.grading.catalogue.definitions",
    "course.grading.catalogue.natural_splines",
    "course.grading.catalogue.hermite",
    "course.grading.catalogue.bezier_curves",
    "course.grading.catalogue.bezier_surfaces",
    "course.grading.catalogue.bspline",
    "course.grading.catalogue.fractals",
    "course.grading.catalogue.review",
    "course.grading.catalogue.joins",
    "course.grading.catalogue.nurbs",
    "course.grading.catalogue.surfaces",
    "course.grading.catalogue.interrogation",
    "course.grading.catalogue.lesson_01",
    "course.grading.catalogue.lesson_02",
    "course.grading.catalogue.lesson_03",
    "course.grading.catalogue.lesson_04",
    "course.grading.catalogue.lesson_05",
    "course.grading.catalogue.lesson_06",
    "course.grading.catalogue.lesson_07",
    "course.grading.catalogue.lesson_08",
    "course.grading.catalogue.lesson_09",
    "course.grading.catalogue.lesson_10",
    "course.grading.catalogue.lesson_11",
    "course.grading.catalogue.lesson_12",
    "course.grading.catalogue.lesson_13",
    "course.grading.catalogue.lesson_14",
    "course.grading.catalogue.lesson_15",
    "course.grading.catalogue.lesson_16",
    "course.grading.catalogue.lesson_17",
    "course.grading.catalogue.lesson_18",
)

#: Environment variable naming extra catalogues (module names or ``.py`` files, separated
#: by ``os.pathsep``).
EXTRA_CATALOGUES = "COURSE_GRADING_CATALOGUES"


class CatalogueError(ValueError):
    """A catalogue that cannot be loaded: the message names the entry and the reason."""


# The loaded state: (the entries it was loaded from, {id: item}, [Notebook, ...]), set
# only after a load has succeeded.
_loaded = None


def load_module(entry):
    """Import one catalogue entry (a module name or a ``.py`` path) and return its NOTEBOOK.

    Raises
    ------
    CatalogueError
        When the module cannot be found or imported, or defines no ``NOTEBOOK``.
    """
    where = _describe(entry)
    try:
        if entry.endswith(".py"):
            if not os.path.isfile(entry):
                raise CatalogueError(f"{where}: no such file")
            name = "course_grading_extra_" + os.path.splitext(os.path.basename(entry))[0]
            spec = importlib.util.spec_from_file_location(name, entry)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
        else:
            module = importlib.import_module(entry)
    except CatalogueError:
        raise
    except ModuleNotFoundError as exc:
        raise CatalogueError(f"{where}: no module named {exc.name!r} (entries are "
                             f"module names or .py files, separated by "
                             f"{os.pathsep!r})") from exc
    except Exception as exc:
        raise CatalogueError(f"{where}: importing it raised {type(exc).__name__}: "
                             f"{exc}") from exc
    notebook = getattr(module, "NOTEBOOK", None)
    if not isinstance(notebook, Notebook):
        raise CatalogueError(f"{where}: the module must define NOTEBOOK, a "
                             f"course.grading.items.Notebook (got "
                             f"{type(notebook).__name__})")
    return notebook


def _describe(entry):
    if entry in CATALOGUES:
        return f"catalogue {entry!r}"
    return f"catalogue {entry!r} (from {EXTRA_CATALOGUES})"


def build(notebooks):
    """Return ``{id: item}`` for the notebooks' items, checking that ids are unique.

    Raises
    ------
    CatalogueError
        When two notebooks declare the same item id, or two catalogues the same notebook
        (a lesson and an exercise may share a stem: ``notebooks/02-natural-splines`` and
        ``solutions/02-natural-splines``).
    """
    items, seen = {}, set()
    for notebook in notebooks:
        if (notebook.kind, notebook.name) in seen:
            raise CatalogueError(f"{notebook.kind} notebook {notebook.name!r} is declared "
                                 "by two catalogues")
        seen.add((notebook.kind, notebook.name))
        for item in notebook.items:
            if not isinstance(item, Item):
                raise CatalogueError(f"notebook {notebook.name!r} holds {item!r}, "
                                     "not an Item")
            if item.id in items:
                raise CatalogueError(f"duplicate item id {item.id!r}: in notebooks "
                                     f"{items[item.id].notebook!r} and "
                                     f"{notebook.name!r}")
            items[item.id] = item
    return items


def _extras():
    return tuple(filter(None, os.environ.get(EXTRA_CATALOGUES, "").split(os.pathsep)))


def _load():
    global _loaded
    entries = tuple(CATALOGUES) + _extras()
    if _loaded is not None and _loaded[0] == entries:
        return _loaded
    notebooks = [load_module(entry) for entry in entries]
    state = (entries, build(notebooks), notebooks)
    _loaded = state  # only now: a failure above leaves the registry unloaded
    return state


def get_item(item_id):
    """Return the item with this id.

    Raises
    ------
    KeyError
        When no loaded catalogue declares the id.
    CatalogueError
        When a catalogue cannot be loaded (the same error on every call).
    """
    try:
        return _load()[1][item_id]
    except KeyError:
        raise KeyError(f"unknown exercise id {item_id!r}") from None
    except TypeError:
        raise TypeError(f"an item id is a string, got {type(item_id).__name__}") from None


def all_items():
    """Return every item, catalogue by catalogue in declaration order."""
    return list(_load()[1].values())


def notebooks():
    """Return the loaded :class:`~course.grading.items.Notebook`\\ s, in catalogue order."""
    return list(_load()[2])


def items_for(notebook, kind="exercise"):
    """Return the items of one notebook (its stem), in declaration order.

    ``kind`` is ``"exercise"`` (the default: what ``grade`` scores) or ``"lesson"``.
    """
    return [item for item in all_items()
            if item.notebook == notebook and item.notebook_kind == kind]


def notebook_names(kind=None):
    """Return the sorted stems of the notebooks that have items (of one kind, if given)."""
    return sorted({item.notebook for item in all_items()
                   if kind is None or item.notebook_kind == kind})
