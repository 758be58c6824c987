"""Graded tries of lesson ``14-fractal-dimension-and-zoom`` (section 7.6: dimension,
invariant fractals, infinite detail).

The student writes the escape-time iteration, counts boxes, fits a box-counting dimension,
and says which sets z -> z² + c maps onto themselves.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("14-fractal-dimension-and-zoom", kind="lesson")


def _escape(c, max_iter):
    c = complex(c)
    counts = course.fractals.mandelbrot((c.real, c.real + 1), (c.imag, c.imag + 1), 1, 1,
                                        max_iter=max_iter)
    return int(counts[0, 0])


def _escape_cases(rng):
    cases = [case(0j, 20), case(1 + 0j, 20), case(3 + 0j, 20), case(-2 + 0j, 20),
             case(0.26 + 0j, 50), case(-1 + 0.3j, 50)]
    kept = 0
    while kept < 5:
        c = complex(rng.uniform(-2, 0.6), rng.uniform(-1.2, 1.2))
        # keep only parameters whose count does not hinge on the last bit of rounding
        if _escape(c, 60) == _escape(c + 1e-9, 60) == _escape(c - 1e-9j, 60):
            cases.append(case(c, 60))
            kept += 1
    return cases


NOTEBOOK.function(
    "lesson12-escape-time", 3, name="escape_count",
    reference=_escape, cases=_escape_cases,
    forbidden=["course.fractals:mandelbrot", "course.fractals:julia"],
    hint="Start from z = 0; before each step z -> z*z + c test |z| > 2 and return the number "
         "of steps taken; max_iter if it never leaves",
    covers=("7.8.11", "7.0.5"),
)


def _box_count(points, eps):
    points = np.asarray(points, float)
    return int(len(np.unique(np.floor(points / eps).astype(np.int64), axis=0)))


def _box_cases(rng):
    cases = [case(np.array([[0.1, 0.1]]), 0.5),
             case(np.array([[0.1, 0.1], [0.2, 0.3], [0.7, 0.1]]), 0.5),
             case(np.array([[0.1, 0.1], [0.2, 0.3], [0.7, 0.1]]), 0.1),
             case(np.column_stack([np.linspace(0.01, 0.99, 500), np.full(500, 0.33)]), 0.125)]
    points = course.fractals.chaos_game(2000, seed=3)
    for eps in (0.25, 0.07, 0.013):
        cases.append(case(points, eps))
    return cases


NOTEBOOK.function(
    "lesson12-box-count", 2, name="box_count",
    reference=_box_count, cases=_box_cases,
    forbidden=["course.fractals:box_counting_dimension"],
    hint="The box of a point p is floor(p / eps), one integer per coordinate; count the "
         "distinct boxes",
    covers=("7.8.10", "7.0.5"),
)


def _fit(eps, counts):
    eps, counts = np.asarray(eps, float), np.asarray(counts, float)
    return float(np.polyfit(np.log(1 / eps), np.log(counts), 1)[0])


def _fit_cases(rng):
    eps = 2.0 ** -np.arange(1, 7)
    return [case(eps, 4.0 ** np.arange(1, 7)),               # a filled square: 2
            case(eps, 2.0 ** np.arange(1, 7)),               # a line: 1
            case(3.0 ** -np.arange(1, 6), 4.0 ** np.arange(1, 6)),   # Koch: 1.2619
            case(eps, np.round(3.0 ** np.arange(1, 7) * rng.uniform(0.9, 1.1, 6)))]


NOTEBOOK.function(
    "lesson12-dimension-fit", 2, name="fit_dimension",
    reference=_fit, cases=_fit_cases,
    forbidden=["course.fractals:box_counting_dimension"],
    hint="The slope of log N(eps) against log(1/eps), by least squares (numpy.polyfit)",
    covers=("7.8.10", "7.0.5"),
)

INVARIANT_OPTIONS = ("the filled Julia set of c", "the Julia set of c",
                     "the Mandelbrot set", "the unit disc, for every c")

NOTEBOOK.choice(
    "lesson12-invariant", 1,
    answer={"the filled Julia set of c", "the Julia set of c"},
    options=INVARIANT_OPTIONS,
    hint="Invariant means: z is in the set exactly when z² + c is. The Mandelbrot set is "
         "listed as self-squaring by convention, but it is a set of parameters c, not of "
         "points z, and no one map sends it onto itself",
    covers=("7.8.11", "7.0.5"),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson12-escape-time": """\
def escape_count(c, max_iter):
    z = 0j
    for k in range(max_iter):
        if abs(z) > 2:
            return k                         # left the disc |z| <= 2 after k steps
        z = z * z + c
    return max_iter
""",
    "lesson12-invariant": """\
answer_invariant = {"the filled Julia set of c", "the Julia set of c"}

# A point is in the filled Julia set exactly when its image is, and the boundary of an
# invariant set is invariant too. The Mandelbrot set collects parameters $c$, not
# points $z$; the unit disc is the filled Julia set only for $c = 0$.
""",
    "lesson12-box-count": """\
def box_count(points, eps):
    boxes = np.floor(np.asarray(points, dtype=float) / eps).astype(int)
    return len(np.unique(boxes, axis=0))     # distinct boxes touched
""",
    "lesson12-dimension-fit": """\
def fit_dimension(eps, counts):
    x = np.log(1 / np.asarray(eps, dtype=float))
    return np.polyfit(x, np.log(counts), 1)[0]   # the slope of the log-log line
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
