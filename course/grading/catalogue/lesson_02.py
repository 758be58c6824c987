"""Graded tries of lesson ``02-natural-splines`` (sections 7.3, 7.3.1).

The student writes the Thomas algorithm for the tridiagonal system of the second
derivatives, uses it for the natural spline's M_j, and turns the M_j into the coefficients
of eq. 7.1.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("02-natural-splines", kind="lesson")


def _dense_solve(sub, diag, sup, rhs):
    diag = np.asarray(diag, float)
    matrix = np.diag(diag) + np.diag(np.asarray(sup, float), 1) + np.diag(
        np.asarray(sub, float), -1)
    return np.linalg.solve(matrix, np.asarray(rhs, float))


def _thomas_cases(rng):
    cases = [case([], [4.0], [], [8.0]),                              # one unknown
             case([1.0], [4.0, 4.0], [1.0], [5.0, 5.0]),
             case([1.0] * 3, [4.0] * 4, [1.0] * 3, [6.0, 0.0, -6.0, 12.0]),
             case([2.0, -1.0], [3.0, 5.0, 4.0], [1.0, 2.0], [1.0, 2.0, 3.0])]  # not symmetric
    for n in (10, 40):
        sub, sup = rng.uniform(-1, 1, n - 1), rng.uniform(-1, 1, n - 1)
        diag = 2.5 + rng.uniform(0, 2, n)                               # diagonally dominant
        cases.append(case(sub, diag, sup, rng.uniform(-5, 5, n)))
    return cases


NO_SOLVERS = ["numpy.linalg:solve", "numpy.linalg:inv", "scipy.linalg:solve_banded",
              "scipy.linalg:solve", "course.natural:_solve_tridiagonal",
              "course.natural:NaturalSpline"]

NOTEBOOK.function(
    "lesson02-thomas", 3, name="thomas",
    reference=_dense_solve, cases=_thomas_cases, forbidden=NO_SOLVERS,
    hint="Sweep down once, eliminating sub[i] with the row above, then substitute back "
         "from the last row",
    covers=("7.8.4", "7.0.1"),
)


def _moments(y):
    y = np.asarray(y, float)
    spline = course.natural.NaturalSpline(np.column_stack([np.arange(len(y)), y]))
    return np.concatenate([2.0 * spline.coefficients[:, 2, 1], [0.0]])


def _moment_cases(rng):
    cases = [case([0.0, 1.0]), case([0.0, 1.0, 0.0]), case([1.0, 3.0, 2.0, 0.0]),
             case([0.0, 2.0, 1.0, 3.0, 0.5, 1.0])]
    for n in (9, 30):
        cases.append(case(rng.uniform(-5, 5, n)))
    return cases


NOTEBOOK.function(
    "lesson02-moments", 2, name="natural_moments",
    reference=_moments, cases=_moment_cases, forbidden=NO_SOLVERS,
    hint="M_0 = M_n = 0; the n-1 interior M_j solve M_(j-1) + 4 M_j + M_(j+1) = "
         "6 (y_(j-1) - 2 y_j + y_(j+1))",
    covers=("7.8.4", "7.0.1"),
)


def _coefficients(y, M):
    y, M = np.asarray(y, float), np.asarray(M, float)
    a1 = y[1:] - y[:-1] - (2 * M[:-1] + M[1:]) / 6
    return np.column_stack([y[:-1], a1, M[:-1] / 2, (M[1:] - M[:-1]) / 6])


def _coefficient_cases(rng):
    cases = [case([0.0, 1.0], [0.0, 0.0]),
             case([0.0, 1.0, 0.0], [0.0, -3.0, 0.0]),
             case([1.0, 3.0, 2.0, 0.0], [0.0, 1.0, 2.0, 0.0])]
    for n in (5, 12):
        cases.append(case(rng.uniform(-5, 5, n + 1), rng.uniform(-5, 5, n + 1)))
    return cases


NOTEBOOK.function(
    "lesson02-coefficients", 2, name="segment_coefficients",
    reference=_coefficients, cases=_coefficient_cases,
    forbidden=["course.natural:NaturalSpline"],
    hint="Row i is a_0, a_1, a_2, a_3 of segment i; a_2 = M_i / 2",
    covers=("7.8.4",),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson02-thomas": """\
def thomas(sub, diag, sup, rhs):
    n = len(diag)
    c, d = np.zeros(n), np.array(rhs, dtype=float)
    b = np.array(diag, dtype=float)
    for i in range(1, n):                  # sweep down: eliminate sub[i-1]
        w = sub[i - 1] / b[i - 1]
        b[i] -= w * sup[i - 1]
        d[i] -= w * d[i - 1]
    x = np.zeros(n)
    x[-1] = d[-1] / b[-1]
    for i in range(n - 2, -1, -1):         # substitute back, last row first
        x[i] = (d[i] - sup[i] * x[i + 1]) / b[i]
    return x
""",
    "lesson02-moments": """\
def natural_moments(y):
    y = np.asarray(y, dtype=float)
    n = len(y) - 1
    M = np.zeros(n + 1)                    # natural ends: M_0 = M_n = 0
    if n >= 2:
        rhs = 6 * (y[:-2] - 2 * y[1:-1] + y[2:])
        M[1:-1] = thomas(np.ones(n - 2), 4 * np.ones(n - 1), np.ones(n - 2), rhs)
    return M
""",
    "lesson02-coefficients": """\
def segment_coefficients(y, M):
    y, M = np.asarray(y, float), np.asarray(M, float)
    a1 = y[1:] - y[:-1] - (2 * M[:-1] + M[1:]) / 6
    return np.column_stack([y[:-1], a1, M[:-1] / 2, (M[1:] - M[:-1]) / 6])
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
