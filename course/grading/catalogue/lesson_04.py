"""Graded tries of lesson ``04-bezier-curves`` (section 7.4.1, eq. 7.11-7.14).

The student writes the Bernstein polynomials from eq. 7.12, again by the recursion of
eq. 7.14, and de Casteljau's construction.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("04-bezier-curves", kind="lesson")


def _bernstein(i, n, lam):
    import math

    if not 0 <= i <= n:
        return 0.0
    return math.comb(n, i) * lam**i * (1 - lam) ** (n - i)


def _bernstein_cases(rng):
    cases = [case(0, 0, 0.3), case(0, 3, 0.0), case(3, 3, 1.0), case(1, 3, 0.5),
             case(2, 4, 0.25), case(5, 10, 0.5), case(0, 6, 1.0)]
    for _ in range(3):
        n = int(rng.integers(1, 12))
        cases.append(case(int(rng.integers(0, n + 1)), n, float(rng.uniform(0, 1))))
    return cases


LIBRARY = ["course.bezier:bernstein", "course.bezier:bernstein_recursive",
           "course.bezier:BezierCurve"]

NOTEBOOK.function(
    "lesson04-bernstein", 2, name="bernstein_formula",
    reference=_bernstein, cases=_bernstein_cases, forbidden=LIBRARY,
    hint="Eq. 7.12 with the binomial coefficient of eq. 7.13 (math.comb or factorials)",
    covers=("7.8.6", "7.0.3"),
)

NOTEBOOK.function(
    "lesson04-recursion", 3, name="bernstein_recursion",
    reference=_bernstein, cases=_bernstein_cases,
    forbidden=LIBRARY + ["math:comb", "math:factorial", "scipy.special:comb",
                         "scipy.special:binom"],
    hint="Eq. 7.14 for every 0 <= i <= n, with B_(0,0) = 1 and B_(i,n-1) = 0 when i < 0 "
         "or i > n-1; no factorials",
    covers=("7.8.6", "7.0.3"),
)


def _casteljau_cases(rng):
    P = np.array([[0.0, 0.0], [1.0, 3.0], [3.0, 3.5], [4.5, 1.0], [6.0, 2.5]])
    cases = [case(P, 0.0), case(P, 1.0), case(P, 0.4), case(P[:2], 0.25),
             case(P[:3], 0.5)]
    for n_points, dim in ((4, 3), (8, 2), (12, 3)):
        cases.append(case(rng.uniform(-4, 4, (n_points, dim)), float(rng.uniform(0, 1))))
    return cases


NOTEBOOK.function(
    "lesson04-de-casteljau", 3, name="de_casteljau_point",
    reference=lambda points, lam: course.bezier.BezierCurve(points)(lam),
    cases=_casteljau_cases, forbidden=LIBRARY,
    hint="Replace the points by the points dividing each leg in the ratio lam : 1 - lam, "
         "until one is left",
    covers=("7.8.6", "7.0.3"),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson04-bernstein": """\
import math

def bernstein_formula(i, n, lam):
    return math.comb(n, i) * lam**i * (1 - lam) ** (n - i)     # eq. 7.12 and 7.13
""",
    "lesson04-recursion": """\
def bernstein_recursion(i, n, lam):
    if i < 0 or i > n:
        return 0.0                                             # outside the row
    if n == 0:
        return 1.0                                             # B_0,0 = 1
    return ((1 - lam) * bernstein_recursion(i, n - 1, lam)
            + lam * bernstein_recursion(i - 1, n - 1, lam))    # eq. 7.14
""",
    "lesson04-de-casteljau": """\
def de_casteljau_point(points, lam):
    points = np.asarray(points, dtype=float)
    while len(points) > 1:
        points = (1 - lam) * points[:-1] + lam * points[1:]
    return points[0]
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
