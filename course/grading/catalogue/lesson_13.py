"""Graded tries of lesson ``13-fractals`` (sections 7.6, 7.6.1: the types of fractals).

The student writes the procedures: one Koch step, one Sierpinski step, the chaos game, one
rewriting step of the L-system that grows the trees, and sorts examples into the types of
7.6.1.
"""

import numpy as np

import course
from course.grading.items import Notebook, case

NOTEBOOK = Notebook("13-fractals", kind="lesson")


def _koch_step(polyline):
    p = np.asarray(polyline, float)
    a, b = p[:-1], p[1:]
    leg = b - a
    normal = np.column_stack([-leg[:, 1], leg[:, 0]])          # the leg turned to the left
    peak = a + leg / 2 + normal * (np.sqrt(3.0) / 6.0)
    out = np.empty((4 * len(a) + 1, 2))
    out[0:-1:4], out[1::4], out[2::4], out[3::4] = a, a + leg / 3, peak, a + 2 * leg / 3
    out[-1] = p[-1]
    return out


def _koch_cases(rng):
    cases = [case(np.array([[0.0, 0.0], [1.0, 0.0]])),
             case(np.array([[1.0, 0.0], [0.0, 0.0]])),           # reversed: bump downwards
             case(course.fractals.koch_curve(1)),
             case(course.fractals.koch_curve(2, start=(0, 0), end=(0, 3))),
             case(course.fractals.koch_snowflake(1))]
    cases.append(case(rng.uniform(-2, 2, (5, 2))))
    return cases


FORBIDDEN = ["course.fractals:koch_curve", "course.fractals:koch_snowflake",
             "course.fractals:sierpinski_triangle", "course.fractals:chaos_game",
             "course.fractals:ifs"]

NOTEBOOK.function(
    "lesson11-koch-step", 3, name="koch_step",
    reference=_koch_step, cases=_koch_cases, forbidden=FORBIDDEN,
    hint="Each leg a -> b becomes a, a + (b-a)/3, the tip, a + 2(b-a)/3; the tip is the "
         "middle of the leg plus the leg turned left by 90 degrees times sqrt(3)/6",
    covers=("7.8.10", "7.8.11", "7.0.5"),
)


def _sierpinski_step(triangles):
    t = np.asarray(triangles, float)
    mid = (t + np.roll(t, -1, axis=1)) / 2                       # midpoints of the 3 sides
    corner = [np.stack([t[:, k], mid[:, k], mid[:, k - 1]], axis=1) for k in range(3)]
    return np.stack(corner, axis=1).reshape(-1, 3, 2)


def _as_triangle_set(triangles):
    t = np.round(np.asarray(triangles, float), 9).reshape(-1, 3, 2)
    return sorted(tuple(sorted(map(tuple, tri))) for tri in t)


def _compare_triangles(expected, got):
    got = np.asarray(got, dtype=float) if not isinstance(got, np.ndarray) else got
    if got.ndim != 3 or got.shape[1:] != (3, 2):
        return f"expected an array of shape (k, 3, 2), got shape {got.shape}"
    if got.shape[0] != expected.shape[0]:
        return f"expected {expected.shape[0]} triangles, got {got.shape[0]}"
    if _as_triangle_set(got) != _as_triangle_set(expected):
        return "the triangles are not the three half-size corner triangles of each input"
    return None


def _sierpinski_cases(rng):
    unit = np.array([[[0.0, 0.0], [1.0, 0.0], [0.5, np.sqrt(3.0) / 2]]])
    return [case(unit), case(course.fractals.sierpinski_triangle(1)),
            case(rng.uniform(-2, 2, (4, 3, 2)))]


NOTEBOOK.function(
    "lesson11-sierpinski-step", 2, name="sierpinski_step",
    reference=_sierpinski_step, cases=_sierpinski_cases, compare=_compare_triangles,
    forbidden=FORBIDDEN,
    hint="Each triangle keeps its three corner triangles, made of a vertex and the midpoints "
         "of the two sides through it",
    covers=("7.8.11", "7.0.5"),
)

TRIANGLE = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, np.sqrt(3.0) / 2]])


def _validate_chaos(c, got):
    vertices, n_points = np.asarray(c.args[0], float), c.args[1]
    got = np.asarray(got, dtype=float) if not isinstance(got, np.ndarray) else got
    if got.shape != (n_points, 2):
        return f"expected {n_points} points of shape ({n_points}, 2), got shape {got.shape}"
    if not np.isfinite(got).all():
        return "some points are not finite"
    # each point is halfway from the one before to a vertex: 2 p_(k+1) - p_k is a vertex
    targets = 2 * got[1:] - got[:-1]
    distance = np.linalg.norm(targets[:, None, :] - vertices[None], axis=2)
    chosen = distance.argmin(axis=1)
    bad = np.flatnonzero(distance.min(axis=1) > 1e-6)
    if bad.size:
        return (f"point {bad[0] + 1} is not halfway between point {bad[0]} and a vertex")
    counts = np.bincount(chosen, minlength=len(vertices))
    if n_points > 60 and counts.min() < 0.15 * (n_points - 1):
        return (f"the vertices were chosen {counts.tolist()} times: pick each with equal "
                "probability")
    return None


NOTEBOOK.function(
    "lesson11-chaos-game", 3, name="chaos_game_points",
    validate=_validate_chaos,
    cases=lambda rng: [case(TRIANGLE, 2, 0), case(TRIANGLE, 500, 1),
                       case(np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]), 400, 7)],
    forbidden=FORBIDDEN,
    hint="Start anywhere; then, n_points - 1 times, pick a vertex at random with "
         "numpy.random.default_rng(seed) and move halfway towards it",
    covers=("7.8.10", "7.8.11", "7.0.5"),
)

TYPES = ("self-similar", "statistically self-similar", "self-affine",
         "statistically self-affine", "invariant")

NOTEBOOK.choice(
    "lesson11-types", 2,
    answer={"Sierpinski triangle": "self-similar",
            "tree with randomly jittered branches": "statistically self-similar",
            "Barnsley fern": "self-affine",
            "midpoint-displacement ridge with r = 0.7": "statistically self-affine",
            "filled Julia set of c = -1": "invariant"},
    options=TYPES,
    hint="Is there randomness? Are heights and widths scaled by the same factor? Is the "
         "map non-linear?",
    covers=("7.8.11", "7.0.5"),
)


def _rewrite(word, rules):
    """One parallel rewriting step of an L-system: every symbol at once."""
    return "".join(rules.get(symbol, symbol) for symbol in word)


PLANT = {"F": "F[+F]F[-F]F"}


def _rewrite_cases(rng):
    return [case("F", PLANT), case("F+F", PLANT), case("[+F]-", PLANT),
            case("AB", {"A": "AB", "B": "A"}),                   # str.replace one by one fails
            case("X", {"X": "F[+X][-X]FX", "F": "FF"}),          # the rules feed each other
            case("FX", {"X": "F[+X][-X]FX", "F": "FF"}),
            case("", PLANT),
            case("".join(rng.choice(list("AB+-"), 12)), {"A": "B-A-B", "B": "A+B+A"})]


NOTEBOOK.function(
    "lesson11-lsystem", 2, name="rewrite",
    reference=_rewrite, cases=_rewrite_cases,
    hints=["Every symbol of the old word is rewritten once, by the rules of the old word, and "
           "the results are joined in order; a symbol without a rule stays as it is",
           "Build the new word symbol by symbol: rules.get(symbol, symbol) for each symbol of "
           "word, joined with ''. Repeated str.replace rewrites the new symbols again"],
    covers=("7.8.9", "7.8.11", "7.0.5"),
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson11-koch-step": """\
def koch_step(polyline):
    p = np.asarray(polyline, dtype=float)
    out = [p[0]]
    for a, b in zip(p[:-1], p[1:]):
        leg = b - a
        left = np.array([-leg[1], leg[0]])                 # the leg turned by 90 degrees
        tip = a + leg / 2 + left * np.sqrt(3) / 6
        out += [a + leg / 3, tip, a + 2 * leg / 3, b]
    return np.array(out)
""",
    "lesson11-sierpinski-step": """\
def sierpinski_step(triangles):
    out = []
    for a, b, c in np.asarray(triangles, dtype=float):
        ab, bc, ca = (a + b) / 2, (b + c) / 2, (c + a) / 2
        out += [[a, ab, ca], [ab, b, bc], [ca, bc, c]]
    return np.array(out)
""",
    "lesson11-chaos-game": """\
def chaos_game_points(vertices, n_points, seed):
    vertices = np.asarray(vertices, dtype=float)
    rng = np.random.default_rng(seed)
    points = np.empty((n_points, 2))
    points[0] = vertices.mean(axis=0)                      # start anywhere
    for k in range(1, n_points):
        corner = vertices[rng.integers(len(vertices))]
        points[k] = (points[k - 1] + corner) / 2           # halfway to the corner
    return points
""",
    "lesson11-types": """\
answer_types = {"Sierpinski triangle": "self-similar",
                "tree with randomly jittered branches": "statistically self-similar",
                "Barnsley fern": "self-affine",
                "midpoint-displacement ridge with r = 0.7": "statistically self-affine",
                "filled Julia set of c = -1": "invariant"}

# Two questions decide: is there randomness, and is the scaling the same in every
# direction? The Julia set is made by a non-linear map (lesson 12).
""",
    "lesson11-lsystem": """\
def rewrite(word, rules):
    return "".join(rules.get(symbol, symbol) for symbol in word)   # all symbols at once

# Sequential str.replace would rewrite the symbols that an earlier rule just produced.
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)

