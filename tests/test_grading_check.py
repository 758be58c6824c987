"""check(): one line per answer, the harness (time limit, library tripwires) and the wire format."""

import importlib
import pathlib
import time

import numpy as np
import pytest
import sympy

import course
from course.grading import check, registry, sandbox
from course.grading.feedback import evaluate
from course.grading.items import Notebook, case
from course.grading.notebooks import nbgrader_metadata
from course.grading.registry import get_item

LAM = sympy.Symbol("lambda")
FIXTURES = pathlib.Path(__file__).parent / "grading_fixtures"


@pytest.fixture(autouse=True)
def fixture_items(monkeypatch):
    """The harness tests use the fixtures' de Casteljau item: a plain point evaluator whose
    cases stay put while the exercise catalogue changes."""
    monkeypatch.setenv(registry.EXTRA_CATALOGUES, str(FIXTURES / "fixture_items.py"))


def de_casteljau(points, lam):
    level = np.asarray(points, dtype=float)
    while len(level) > 1:
        level = (1 - lam) * level[:-1] + lam * level[1:]
    return level[0]


def test_right_answer_prints_one_tick_line(capsys):
    result = check("hermite-matrix", lambda: sympy.Matrix(
        [[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]]))
    assert capsys.readouterr().out == "✔ hermite-matrix: 2/2 points\n"
    assert result.passed and result.points == result.max_points == 2


@pytest.mark.parametrize("wrong, hint", [
    (lambda: np.array([[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]]).T,
     "transpose"),
    (lambda: np.array([[2, -2, 1, 1], [-3, 3, -2, 1], [0, 0, 1, 0], [1, 0, 0, 0]]),
     "entry [1, 3] is off"),
    (lambda: np.eye(4)[:3], "wrong shape"),
])
def test_wrong_matrix_gets_a_hint(capsys, wrong, hint):
    result = check("hermite-matrix", wrong)
    line = capsys.readouterr().out
    assert line.startswith("✘ hermite-matrix: ") and line.count("\n") == 1
    assert hint in line and not result.passed and result.points == 0


def test_not_attempted_for_none_ellipsis_and_the_stub(capsys):
    def stub(*args):
        # YOUR CODE HERE
        raise NotImplementedError()

    for answer in (None, ..., stub):
        assert check("fixture-de-casteljau", answer).status == "not-attempted"
    assert check("hermite-matrix", stub).message == "not attempted yet"
    assert capsys.readouterr().out.count("not attempted yet") == 4


def test_function_exercise_right_and_wrong(capsys):
    assert check("fixture-de-casteljau", de_casteljau).passed

    def reversed_weights(points, lam):
        return de_casteljau(points, 1 - lam)

    result = check("fixture-de-casteljau", reversed_weights)
    assert "on input de_casteljau([[0., 0.], [1., 2.], [3., 0.]], 0.0)" in result.message
    assert "got [3., 0.], expected [0., 0.]" in result.message


def test_function_that_raises_is_reported_with_its_input(capsys):
    def broken(points, lam):
        return points[len(points)]

    result = check("fixture-de-casteljau", broken)
    assert "your answer raised IndexError" in result.message and "on input" in result.message


def test_sympy_answer_with_assumptions_on_lambda(capsys):
    lam = sympy.Symbol("lambda", positive=True)
    assert check("bezier-bernstein-1-3", lambda: 3 * lam * (1 - lam) ** 2).passed
    assert check("bezier-bernstein-1-3", lambda: 3 * lam * (1 - lam)).message.startswith(
        "your expression has degree 2")


def test_infinite_loop_is_stopped(capsys):
    def forever(points, lam):
        while True:
            pass

    # The loop has no end of its own: that check returns at all shows the limit stopped it.
    result = check("fixture-de-casteljau", forever, time_limit=1)
    assert result.status == "timeout" and "stopped after 1 s" in result.message


def test_loop_that_swallows_interrupts_in_a_value_answer_is_stopped(capsys):
    def stubborn():
        while True:
            try:
                time.sleep(10)
            except BaseException:
                pass

    assert check("hermite-matrix", stubborn, time_limit=0.5).status == "timeout"


def test_library_call_through_an_alias_is_detected(capsys):
    from course.bezier import BezierCurve as Curve

    result = check("fixture-de-casteljau", lambda points, lam: Curve(points)(lam))
    assert result.status == "library" and "course.bezier.BezierCurve" in result.message


def test_library_call_through_a_helper_default_or_module_attribute(capsys):
    def helper(points, lam):
        return course.bezier.BezierCurve(points)(lam)

    def via_helper(points, lam):
        return helper(points, lam)

    def via_default(points, lam, _curve=course.bezier.BezierCurve):
        return _curve(points)(lam)

    for answer in (via_helper, via_default):
        assert check("fixture-de-casteljau", answer).status == "library"


def test_library_call_hidden_from_the_scan_trips_at_run_time(capsys):
    def sneaky(points, lam):
        curve = getattr(importlib.import_module("course.bezier"), "Bezier" + "Curve")
        try:
            return curve(points)(lam)
        except BaseException:  # a tripwire cannot be swallowed
            return de_casteljau(points, lam)

    result = check("fixture-de-casteljau", sneaky)
    assert result.status == "library"
    # the tripwire lived in the child process only: the library still works here
    assert np.allclose(course.bezier.BezierCurve([[0, 0], [1, 1]])(0.5), [0.5, 0.5])


def test_tripwire_on_a_cached_function_and_the_parent_is_untouched(capsys):
    def cheat():
        m = course.hermite.hermite_matrix
        return getattr(course.hermite, "hermite" + "_matrix")() if m else None

    assert check("hermite-matrix", cheat).status == "library"
    assert course.hermite.hermite_matrix()[0, 0] == 2


def test_unknown_id_and_manual_item(capsys):
    assert check("no-such-item", 1).status == "error"
    assert check("definitions-spline", "text").status == "manual"
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("✘ no-such-item: unknown exercise id")


def test_check_raises_for_nbgrader_when_asked(monkeypatch, capsys):
    monkeypatch.setenv("COURSE_CHECK_RAISES", "1")
    with pytest.raises(AssertionError, match="fractals-type-fern"):
        check("fractals-type-fern", lambda: "invariant")
    assert check("fractals-type-fern", lambda: "self-affine").passed


def test_raising_reference_means_the_student_must_raise():
    nb = Notebook("test-raising")
    item = nb.function("test-raising-inverse", 1, name="inverse",
                       reference=lambda x: 1 / x if x else (_ for _ in ()).throw(
                           ZeroDivisionError("0")),
                       cases=lambda rng: [(2.0,), (0.0,)])
    assert evaluate(item, lambda x: 1 / x).passed
    result = evaluate(item, lambda x: 1 / x if x else 0.0)
    assert "expected ZeroDivisionError" in result.message


def test_notebook_rejects_duplicates_and_bad_ids():
    nb = Notebook("test-registry")
    nb.choice("test-registry-a", 1, answer="x", options=("x", "y"))
    with pytest.raises(ValueError, match="duplicate item id"):
        nb.choice("test-registry-a", 1, answer="x")
    with pytest.raises(ValueError, match="answer name"):
        nb.choice("test-registry-b", 1, answer="x", name="answer_test_registry_a")
    with pytest.raises(ValueError, match="grade_id"):
        nb.choice("Bad id!", 1, answer="x")
    with pytest.raises(ValueError, match="not an option"):
        nb.choice("test-registry-c", 1, answer="z", options=("x", "y"))
    assert [item.id for item in nb.items] == ["test-registry-a"]
    with pytest.raises(ValueError, match="points go only on grade cells"):
        nbgrader_metadata("x", points=1)


def test_every_catalogue_item_has_a_working_reference():
    for item_id in ("hermite-matrix", "hermite-segment-interval", "bezier-point-tangent",
                    "bspline-basis-derivative", "bezier-bernstein-1-3"):
        item = get_item(item_id)
        assert item.expected is not None
        if item.kind == "function":
            assert not any(type(e).__name__ == "_Raised" for e in item.expected)


def test_cox_de_boor_with_the_closed_base_case_fails_at_an_interior_knot(capsys):
    def closed_base_case(i, order, knots, lam):
        if order == 1:
            return 1.0 if knots[i] <= lam <= knots[i + 1] else 0.0
        left = right = 0.0
        if knots[i + order - 1] != knots[i]:
            left = (lam - knots[i]) / (knots[i + order - 1] - knots[i]) * \
                closed_base_case(i, order - 1, knots, lam)
        if knots[i + order] != knots[i + 1]:
            right = (knots[i + order] - lam) / (knots[i + order] - knots[i + 1]) * \
                closed_base_case(i + 1, order - 1, knots, lam)
        return left + right

    clamped = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 4.0, 4.0]
    item = Notebook("test-cox").function(
        "test-cox-de-boor", 3, name="basis_value",
        reference=lambda i, order, knots, lam: float(course.bspline.BSplineCurve(
            np.zeros((len(knots) - order, 2)), order=order,
            knots=np.asarray(knots)).basis(lam)[i]),
        cases=lambda rng: [case(0, 4, clamped, 0.0), case(3, 4, clamped, 1.0),
                           case(6, 4, clamped, 4.0)])
    result = evaluate(item, closed_base_case)
    assert not result.passed and ", 1.0)" in result.message


@pytest.mark.parametrize("value", [
    None, True, 3, 2**80, 1.5, float("nan"), float("-inf"), 1 + 2j, "text",
    [1, [2, 3]], (1, "a"), {"a": (1, 2)}, {1, 2}, np.arange(6.0).reshape(2, 3),
    np.array([1 + 1j]), np.int64(4), sympy.Matrix([[LAM, 1]]),
    sympy.Symbol("lambda", real=True) ** 2 / 3 + sympy.Float("0.25"),
])
def test_wire_format_round_trip(value):
    back = sandbox.decode(sandbox.encode(value))
    if isinstance(value, np.ndarray):
        assert back.dtype == value.dtype and np.array_equal(back, value)
    elif isinstance(value, float) and value != value:
        assert back != back
    else:
        assert back == value
        assert type(back) is (type(value.item()) if isinstance(value, np.generic)
                              else type(value))


@pytest.mark.parametrize("text", [
    "__import__('os').system('true')", "Symbol('x').__class__", "Integer(1) * Integer(2)",
    "open('f')", "lambda: 1",
])
def test_srepr_reader_refuses_anything_but_sympy(text):
    with pytest.raises((ValueError, NameError, SyntaxError)):
        sandbox.parse_srepr(text)


def test_oversized_result_is_refused():
    with pytest.raises(sandbox.EncodingError):
        sandbox.encode(np.zeros(3_000_000))


# ------------------------------------------- model answers out of sight (show_answer)


@pytest.fixture
def fresh_tries(monkeypatch):
    """Count failed tries from zero, as in a new kernel."""
    from collections import Counter

    from course.grading import feedback

    monkeypatch.setattr(feedback, "_failures", Counter())


def counts_right(n_points, order):
    if not 2 <= order <= n_points:
        raise ValueError("order")
    return (4 * (n_points - 1), n_points - 1, n_points + order, order - 1)


def counts_wrong(n_points, order):
    return (4 * n_points, n_points, n_points + order, order)


MODEL_LINE = "return (4 * n, n, n + order + 1, order - 1)"


def test_pass_offers_the_model_answer_and_shows_it_on_request(capsys, fresh_tries):
    result = check("lesson13-counts", counts_right)
    out = capsys.readouterr().out
    assert result.passed and out.count("\n") == 1
    assert "show_answer=True" in out and MODEL_LINE not in out
    check("lesson13-counts", counts_right, show_answer=True)
    out = capsys.readouterr().out
    assert "Model answer for lesson13-counts" in out and MODEL_LINE in out


def test_model_answer_opens_only_after_three_failed_tries(capsys, fresh_tries):
    for left in (2, 1):
        check("lesson13-counts", counts_wrong, show_answer=True)
        out = capsys.readouterr().out
        assert out.startswith("✘ lesson13-counts") and MODEL_LINE not in out
        assert f"{left} more" in out
    check("lesson13-counts", None, show_answer=True)  # not attempted is not a try
    assert MODEL_LINE not in capsys.readouterr().out
    check("lesson13-counts", counts_wrong, show_answer=True)
    out = capsys.readouterr().out
    assert out.startswith("✘ lesson13-counts") and MODEL_LINE in out


def test_failed_tries_of_one_item_do_not_open_another(capsys, fresh_tries):
    for _ in range(3):
        check("lesson13-counts", counts_wrong)
    check("lesson03-derive-matrix", lambda width: np.eye(4), show_answer=True)
    out = capsys.readouterr().out
    assert "opens after" in out and "def hermite_matrix_on" not in out


def test_item_without_model_answer_says_so(capsys, fresh_tries):
    check("hermite-matrix", None, show_answer=True)
    assert "No model answer is published for hermite-matrix" in capsys.readouterr().out


def test_every_lesson_try_publishes_a_model_answer():
    from course.grading.feedback import model_answer
    from course.grading.registry import all_items

    lessons = [item for item in all_items() if item.notebook_kind == "lesson"]
    assert lessons
    missing = [item.id for item in lessons if model_answer(item) is None]
    assert not missing, f"lesson tries with no model answer: {missing}"
