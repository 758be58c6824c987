"""Items of ``fractals.ipynb`` (section 7.6, 7.6.1)."""

from course.grading.items import Notebook

nb = Notebook("fractals")

FRACTAL_TYPES = ("self-similar", "statistically self-similar", "self-affine",
                 "statistically self-affine", "invariant")

nb.choice(
    "fractals-type-fern", 1, answer="self-affine", options=FRACTAL_TYPES,
    hint="Look at how differently the four maps of the fern scale x and y",
    covers=("7.8.11", "7.0.5"),
)

nb.choice(
    "fractals-properties", 1, answer={"self-similarity", "infinite detail"},
    options=("self-similarity", "infinite detail", "smoothness", "a closed-form equation"),
    covers=("7.8.10", "7.0.5"),
)
