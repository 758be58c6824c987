"""Items of ``07-fractals.ipynb`` (sections 7.6, 7.6.1)."""

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("07-fractals")

FRACTAL_TYPES = ("self-similar", "statistically self-similar", "self-affine",
                 "statistically self-affine", "invariant")

WHY_OPTIONS = (
    "natural objects are rough and broken up at every scale, equations describe them "
    "poorly, and a procedure can generate them",
    "fractals are smooth, so they are easier to shade than polygons",
    "a fractal is the exact solution of the physical equations of clouds and rivers",
    "fractals replace the projection of 3D objects onto the 2D screen",
)

NOTEBOOK.choice(
    "fractals-why", 1, answer=WHY_OPTIONS[0], options=WHY_OPTIONS,
    covers=("7.8.9", "7.0.5"),
)

NOTEBOOK.manual("fractals-why-explain", 2, covers=("7.8.9", "7.0.5"))

NOTEBOOK.choice(
    "fractals-properties", 1, answer={"self-similarity", "infinite detail"},
    options=("self-similarity", "infinite detail", "smoothness", "a closed-form equation"),
    covers=("7.8.10", "7.0.5"),
)

NOTEBOOK.choice(
    "fractals-type-fern", 1, answer="self-affine", options=FRACTAL_TYPES,
    hint="Look at how differently the four maps of the fern scale x and y",
    covers=("7.8.11", "7.0.5"),
)

NOTEBOOK.choice(
    "fractals-classify", 3,
    answer={"Koch snowflake": "self-similar",
            "Sierpinski triangle": "self-similar",
            "tree with randomly jittered branches": "statistically self-similar",
            "fractional Brownian motion terrain": "statistically self-affine",
            "Julia set": "invariant",
            "Apollonian gasket": "invariant"},
    options=FRACTAL_TYPES,
    hint="Ask two questions: is there randomness, and is the scaling the same in every "
         "direction (or is the map non-linear)?",
    covers=("7.8.11", "7.0.5"),
)

NOTEBOOK.choice(
    "fractals-invariant-kind", 1,
    answer={"Mandelbrot set": "self-squaring", "Julia set": "self-squaring",
            "Apollonian gasket": "self-inverse"},
    options=("self-squaring", "self-inverse"),
    hint="z -> z² + c squares; an inversion in a circle inverts",
    covers=("7.8.11", "7.0.5"),
)


def _dimensions():
    dim = course.fractals.similarity_dimension
    return (dim(4, 1 / 3), dim(3, 1 / 2), dim(2, 1 / 3))


NOTEBOOK.value(
    "fractals-dimensions", 2, expected=_dimensions,
    forbidden=["course.fractals:similarity_dimension"],
    hint="N copies scaled by s: log N / log(1/s)",
    covers=("7.8.10", "7.0.5"),
)


def _midpoint_cases(rng):
    return [case(0, 0.5, 1), case(1, 0.5, 7), case(2, 0.5, 3), case(3, 0.7, 11),
            case(6, 0.5, 2024), case(9, 0.8, 5)]


NOTEBOOK.function(
    "fractals-midpoint", 3, name="midpoint_displacement",
    reference=lambda depth, roughness, seed: course.fractals.midpoint_displacement(
        depth, roughness, seed=seed),
    cases=_midpoint_cases,
    forbidden=["course.fractals:midpoint_displacement",
               "course.fractals:fractional_brownian_motion"],
    hint="One rng.normal call per level, with standard deviation roughness**level and one "
         "draw per new midpoint, left to right",
    covers=("7.8.11", "7.8.10", "7.0.5"),
)


def _escape(z0, c, max_iter):
    z0 = complex(z0)
    counts = course.fractals.julia(c, (z0.real, z0.real + 1), (z0.imag, z0.imag + 1), 1, 1,
                                   max_iter=max_iter)
    return int(counts[0, 0])


def _escape_cases(rng):
    cases = [case(3 + 0j, 0j, 20), case(1.5 + 0j, 0j, 20), case(0j, 0j, 20),
             case(0.5 + 0.5j, 0j, 20), case(1j, -1 + 0j, 30)]
    kept = 0
    while kept < 6:
        z0 = complex(rng.uniform(-1.6, 1.6), rng.uniform(-1.6, 1.6))
        c = complex(-0.8, 0.156)
        # Keep only starting points whose count does not hinge on the last bit of rounding.
        if _escape(z0, c, 40) == _escape(z0 + 1e-9, c, 40) == _escape(z0 - 1e-9j, c, 40):
            cases.append(case(z0, c, 40))
            kept += 1
    return cases


NOTEBOOK.function(
    "fractals-julia-escape", 3, name="escape_count",
    reference=_escape, cases=_escape_cases,
    forbidden=["course.fractals:julia", "course.fractals:mandelbrot"],
    hint="Test |z| > 2 before each step; a point that starts outside counts 0, one that "
         "never leaves counts max_iter",
    covers=("7.8.11", "7.0.5"),
)

NOTEBOOK.manual("fractals-types-explain", 3, covers=("7.8.11", "7.8.10", "7.0.5"))

