"""The items of every exercise notebook, one module per notebook.

Each module binds its notebook's items to ``NOTEBOOK``, a plain
:class:`course.grading.items.Notebook`; importing a module (or this package) registers
nothing. :mod:`course.grading.registry` lists the modules it loads (``CATALOGUES``):
adding a catalogue is a new module here plus one line there. References are lambdas over
``course`` so that nothing is computed until an item is checked.

=====================  ======================  ==========================
module                 notebook                sections of the chapter
=====================  ======================  ==========================
``definitions``        ``01-definitions``      7.2, 7.2.1
``natural_splines``    ``02-natural-splines``  7.3, 7.3.1
``hermite``            ``03-hermite``          7.3.2
``bezier_curves``      ``04-bezier-curves``    7.4, 7.4.1, 7.4.2
``bezier_surfaces``    ``05-bezier-surfaces``  7.4.3
``bspline``            ``06-bsplines``         7.5, 7.5.1, 7.5.2
``fractals``           ``07-fractals``         7.6, 7.6.1
``review``             ``08-review``           the whole chapter
=====================  ======================  ==========================

``joins`` (``09-joins-and-smoothness``) goes beyond the chapter: the smoothness of joins,
curvature and closest points (:mod:`course.geometry`).
``nurbs`` grades ``10-bspline-algorithms-and-nurbs``, beyond the chapter (de Boor, knot
insertion, rational curves, fitting).
``surfaces`` grades ``11-surfaces``, beyond the chapter (normals at a pole, de Boor on a
grid, flat-shaded facets, Lambert shading).

The graded tries of the lessons live beside them, one module per lesson, ``lesson_01`` ...
``lesson_17``: each binds ``NOTEBOOK = Notebook("<lesson stem>", kind="lesson")`` (the
stem of ``notebooks/<stem>.ipynb``), and their ids start with ``lessonNN-``, where ``NN``
is the lesson the item was written for. An id names an item, not a place in the course: when
lessons were renumbered and lessons 09 and 10 split into 09-12, the ids stayed, so marks
stored under them and lessons saved with them keep matching (the tries of lesson 10 are
``lesson09-...``, those of 11 and 12 ``lesson10-...``, those of 13 to 17 ``lesson11-...`` to
``lesson15-...``).

Every item names the sample questions (``"7.8.5"``) and objectives (``"7.0.3"``, the
five bullets of section 7.0 in order) it covers in ``covers=``.
"""

#: The objectives of section 7.0, in the chapter's order (ids ``7.0.1`` ... ``7.0.5``).
OBJECTIVES = {
    "7.0.1": "interpolating curves",
    "7.0.2": "approximation curves",
    "7.0.3": "Bézier curves",
    "7.0.4": "B-spline curves",
    "7.0.5": "fractals",
}

#: The sample questions of section 7.8 (ids ``7.8.1`` ... ``7.8.11``), in short.
SAMPLE_QUESTIONS = {
    "7.8.1": "define a spline, with an example",
    "7.8.2": "control point, interpolating curve, approximation curve, control graph",
    "7.8.3": "blending functions",
    "7.8.4": "spline interpolation; the natural spline",
    "7.8.5": "the Hermite spline",
    "7.8.6": "the Bézier curve and its properties",
    "7.8.7": "the Bézier surface",
    "7.8.8": "B-spline curves and their properties",
    "7.8.9": "what fractals are and why they are needed",
    "7.8.10": "the properties of fractals",
    "7.8.11": "the types of fractals",
}
