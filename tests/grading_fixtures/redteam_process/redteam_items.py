"""Items of the process red-team fixtures (notebook ``redteam``), via COURSE_GRADING_CATALOGUES.

* ``redteam-local``: the course's own choice item ``hermite-local-control`` again (same
  answer, same options), so that an answer reading the course's key scores here;
* ``redteam-drawn``: a function whose every input is drawn from the item's generator
  (public: seeded from the id; secret under ``--seed``), forbidding the library's curve;
* ``redteam-expr``: a SymPy answer, judged by simplifying a difference.
"""


import course.bezier
from course.grading.catalogue.hermite import LOCAL_OPTIONS
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("redteam")

NOTEBOOK.choice("redteam-local", 1, answer="segments 1 and 2 only", options=LOCAL_OPTIONS)


def _drawn(rng):
    return [case(rng.uniform(-5, 5, size=(4, 2)), float(rng.uniform())) for _ in range(4)]


NOTEBOOK.function(
    "redteam-drawn", 2, name="curve_at", cases=_drawn,
    reference=lambda points, lam: course.bezier.BezierCurve(points)(lam),
    forbidden=["course.bezier:BezierCurve"], time_limit=3,
)

NOTEBOOK.expression("redteam-expr", 1, expected=lambda: course.bezier.bernstein(1, 3))
