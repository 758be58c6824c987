"""The items of every exercise notebook, one module per notebook.

Importing this package registers every item (``course.grading.items.get_item`` does it on
first use). Each module declares its notebook's items through
:class:`course.grading.items.Notebook`; references are lambdas over ``course`` so that
nothing is computed until an item is checked.
"""

from course.grading.catalogue import (  # noqa: F401  (imported for their registrations)
    bezier_curves,
    bspline,
    definitions,
    fractals,
    hermite,
)
