"""``python -m course similarity``: a copied pair and a renamed copy are flagged, honest pairs not.

The students answer the grading fixture's exercise (the notebook ``build-exercises``
makes from ``tests/grading_fixtures/solutions``): each notebook is that exercise with its
two answer cells written by the student.
"""

import json
import pathlib

import nbformat
import pytest

pytest.importorskip("copydetect", reason="the grade extra (copydetect) is not installed")

from course.grading.cli import main_build_exercises
from course.grading.similarity import main_similarity

FIXTURES = pathlib.Path(__file__).parent / "grading_fixtures"

ANN = ('''def answer_fixture_bernstein():
    """Return the Bernstein polynomial B_{1,3}(λ) of eq. 7.12."""
    n, i = 3, 1
    coefficient = sympy.binomial(n, i)
    return coefficient * lam**i * (1 - lam)**(n - i)
''', '''def de_casteljau(points, lam):
    """Return P(λ) by repeated linear interpolation (de Casteljau)."""
    def lerp(a, b, t):
        return [(1 - t) * x + t * y for x, y in zip(a, b)]
    rows = [list(map(float, p)) for p in points]
    while len(rows) > 1:
        rows = [lerp(rows[k], rows[k + 1], lam) for k in range(len(rows) - 1)]
    return np.array(rows[0])
''')

# ANN's code with every name changed, other comments and spacing: the same code
CAT = ('''def answer_fixture_bernstein():
    """Return the Bernstein polynomial B_{1,3}(λ) of eq. 7.12."""
    deg, idx = 3, 1   # the degree and the index
    c = sympy.binomial(deg, idx)
    return c * lam**idx * (1 - lam)**(deg - idx)
''', '''def de_casteljau(points, lam):
    """Return P(λ) by repeated linear interpolation (de Casteljau)."""
    # blend two points
    def mix(p, q, s):
        return [(1 - s) * u + s * v for u, v in zip(p, q)]
    level = [list(map(float, pt)) for pt in points]
    while len(level) > 1:
        level = [mix(level[j], level[j + 1], lam) for j in range(len(level) - 1)]
    return np.array(level[0])
''')

DAN = ('''def answer_fixture_bernstein():
    """Return the Bernstein polynomial B_{1,3}(λ) of eq. 7.12."""
    return sympy.expand(3 * lam * (1 - lam) * (1 - lam))
''', '''def de_casteljau(points, lam):
    """Return P(λ) by repeated linear interpolation (de Casteljau)."""
    pts = np.asarray(points, dtype=float)
    if len(pts) == 1:
        return pts[0]
    left = de_casteljau(pts[:-1], lam)
    right = de_casteljau(pts[1:], lam)
    return (1 - lam) * left + lam * right
''')

EVE = ('''def answer_fixture_bernstein():
    """Return the Bernstein polynomial B_{1,3}(λ) of eq. 7.12."""
    terms = sympy.Poly((lam + (1 - lam))**3, lam)
    return sympy.factor(3 * lam - 6 * lam**2 + 3 * lam**3)
''', '''def de_casteljau(points, lam):
    """Return P(λ) by repeated linear interpolation (de Casteljau)."""
    table = np.array(points, dtype=float).copy()
    n = table.shape[0] - 1
    for r in range(1, n + 1):
        for i in range(n - r + 1):
            table[i] = table[i] + lam * (table[i + 1] - table[i])
    return table[0]
''')


@pytest.fixture(scope="module")
def reported(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("similarity")
    exercises = tmp / "exercises"
    assert main_build_exercises(["--solutions", str(FIXTURES / "solutions"),
                                 "--exercises", str(exercises)]) == 0
    exercise = exercises / "fixture.ipynb"
    students = {"ann": ANN, "ben": ANN, "cat": CAT, "dan": DAN, "eve": EVE}
    paths = []
    for name, answers in students.items():
        nb = nbformat.read(exercise, as_version=4)
        answer_cells = [c for c in nb.cells if c.get("metadata", {}).get("nbgrader", {})
                        .get("grade_id", "").endswith("-answer")]
        assert len(answer_cells) == 2
        for cell, source in zip(answer_cells, answers, strict=True):
            cell.source = source
        if name == "ben":  # student text that must stay text in the report
            nb.cells.append(nbformat.v4.new_code_cell(
                "note = '</pre><script>alert(1)</script>'"))
        path = tmp / f"{name}.ipynb"
        nbformat.write(nb, path)
        paths.append(str(path))
    for name in ("untouched1", "untouched2"):  # the exercise as given, twice
        (tmp / f"{name}.ipynb").write_bytes(exercise.read_bytes())
        paths.append(str(tmp / f"{name}.ipynb"))
    out = tmp / "report"
    data = tmp / "pairs.json"
    assert main_similarity(paths + ["--out", str(out), "--json", str(data),
                                    "--exercise", str(exercise)]) == 0
    result = json.loads(data.read_text())
    scores = {frozenset((p["a"], p["b"])): p for p in result["pairs"]}
    return scores, (out / "index.html").read_text(), result


def test_every_pair_is_in_the_json(reported):
    scores, _, result = reported
    assert len(result["pairs"]) == 7 * 6 // 2
    assert all(set(p) >= {"a", "b", "score", "flagged"} for p in result["pairs"])
    assert all(p["flagged"] == (p["score"] >= result["threshold"]) for p in result["pairs"])


def test_a_copied_pair_is_flagged(reported):
    pair = reported[0][frozenset(("ann", "ben"))]
    assert pair["flagged"] and pair["score"] == pytest.approx(1.0)


@pytest.mark.parametrize("other", ["ann", "ben"])
def test_renamed_variables_are_still_flagged(reported, other):
    assert reported[0][frozenset(("cat", other))]["flagged"]


@pytest.mark.parametrize("pair", [("dan", "eve"), ("ann", "dan"), ("ann", "eve"),
                                  ("cat", "dan"), ("cat", "eve")])
def test_honest_pairs_stay_below_the_threshold(reported, pair):
    assert not reported[0][frozenset(pair)]["flagged"]


def test_the_exercise_own_code_does_not_count(reported):
    pair = reported[0][frozenset(("untouched1", "untouched2"))]
    assert pair["score"] == 0 and not pair["flagged"]


def test_the_html_shows_the_flagged_pairs_side_by_side_escaped_and_offline(reported):
    _, page, result = reported
    flagged = [p for p in result["pairs"] if p["flagged"]]
    assert page.count('<div class="pair">') == len(flagged) == 3
    assert "ann and ben" in page and "<mark>" in page
    assert "dan and eve" not in page
    assert "<script>" not in page and "&lt;/pre&gt;&lt;script&gt;" in page
    assert "http://" not in page and "https://" not in page and "src=" not in page
