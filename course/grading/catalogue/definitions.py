"""Items of ``definitions.ipynb`` (sections 7.2, 7.2.1)."""

from course.grading.items import Notebook

nb = Notebook("definitions")

nb.choice(
    "definitions-classify-curves", 2,
    answer={"natural spline": "interpolating", "Hermite spline": "interpolating",
            "Bézier curve": "approximating", "B-spline curve": "approximating"},
    options=("interpolating", "approximating"),
    covers=("7.8.2", "7.0.1", "7.0.2"),
)

nb.manual("definitions-spline", 2, covers=("7.8.1",))
