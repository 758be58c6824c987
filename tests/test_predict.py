"""course.widgets.predict: the guess comes first, the reveal only after it is committed."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

from course.widgets import predict, predict_mode
from course.widgets.predict import MODE_VARIABLE

OPTIONS = ["it passes through P_2", "it moves towards P_2 but misses it", "it does not move"]


class Reveal:
    """A reveal that records how often it ran."""

    def __init__(self, value=None):
        self.calls = 0
        self.value = value

    def __call__(self):
        self.calls += 1
        return self.value


@pytest.fixture
def ask(monkeypatch):
    monkeypatch.setenv(MODE_VARIABLE, "ask")


@pytest.fixture
def reveal_mode(monkeypatch):
    monkeypatch.setenv(MODE_VARIABLE, "reveal")


# ------------------------------------------------------------------------- the mode


def test_mode_follows_the_environment_variable(monkeypatch):
    monkeypatch.setenv(MODE_VARIABLE, "ask")
    assert predict_mode() == "ask"
    monkeypatch.setenv(MODE_VARIABLE, "REVEAL")
    assert predict_mode() == "reveal"
    monkeypatch.setenv(MODE_VARIABLE, "later")
    with pytest.raises(ValueError, match="'ask' or 'reveal'"):
        predict_mode()


def test_mode_is_reveal_under_pytest_and_outside_a_kernel(monkeypatch):
    monkeypatch.delenv(MODE_VARIABLE, raising=False)
    # pytest sets PYTEST_CURRENT_TEST, which an nbval kernel inherits
    assert predict_mode() == "reveal"
    monkeypatch.delenv("PYTEST_CURRENT_TEST")
    assert predict_mode() == "reveal"       # no IPython kernel in this process


# ---------------------------------------------------------------------- ask mode


def test_nothing_is_revealed_before_the_guess(ask):
    reveal = Reveal()
    prediction = predict("Where does the curve go?", OPTIONS, reveal, answer=OPTIONS[1])
    assert prediction.mode == "ask"
    assert reveal.calls == 0 and not prediction.revealed
    assert list(prediction.choice.options) == OPTIONS
    assert prediction.choice.value is None and prediction.button.disabled
    assert prediction.verdict == "" and prediction.verdict_html.value == ""


def test_choosing_enables_commit_and_a_right_guess_says_so(ask):
    reveal = Reveal(value=42)
    prediction = predict("Where does the curve go?", OPTIONS, reveal, answer=OPTIONS[1],
                         why="Bézier curves only pass through their end points.")
    prediction.choice.value = OPTIONS[1]
    assert not prediction.button.disabled
    prediction.button.click()
    assert reveal.calls == 1 and prediction.revealed and prediction.value == 42
    assert prediction.guess == OPTIONS[1]
    assert prediction.verdict.startswith("✔ Right")
    assert "end points" in prediction.verdict
    assert "Right" in prediction.verdict_html.value
    assert prediction.choice.disabled and prediction.button.disabled


def test_a_wrong_guess_names_the_answer(ask):
    prediction = predict("Where does the curve go?", OPTIONS, Reveal(), answer=OPTIONS[1])
    assert prediction.commit(OPTIONS[0]) is False
    assert prediction.verdict.startswith("✘ You predicted it passes through P_2")
    assert OPTIONS[1] in prediction.verdict


def test_a_guess_is_committed_once(ask):
    reveal = Reveal()
    prediction = predict("Where does the curve go?", OPTIONS, reveal, answer=OPTIONS[1])
    with pytest.raises(ValueError, match="choose one of the options"):
        prediction.commit()
    with pytest.raises(ValueError, match="not one of the options"):
        prediction.commit("somewhere else")
    assert reveal.calls == 0
    prediction.commit(OPTIONS[2])
    with pytest.raises(RuntimeError, match="only once"):
        prediction.commit(OPTIONS[1])
    assert reveal.calls == 1 and prediction.guess == OPTIONS[2]


def test_a_figure_made_by_the_reveal_appears_only_after_the_guess(ask):
    plt.close("all")

    def reveal():
        fig, ax = plt.subplots()
        ax.plot([0, 1], [0, 1])
        return ax

    prediction = predict("Is it a line?", ["yes", "no"], reveal, answer="yes")
    assert plt.get_fignums() == []
    prediction.commit("yes")
    # shown and closed, so the inline backend does not print it a second time
    assert prediction.revealed and plt.get_fignums() == []


# --------------------------------------------------------------------- reveal mode


def test_reveal_mode_prints_question_options_reveal_and_answer(reveal_mode, capsys):
    reveal = Reveal(value=1.26)
    prediction = predict("What is the Koch curve's dimension?", [1, 1.26, 1.5, 2], reveal,
                         answer=1.26, why="log 4 / log 3.")
    out = capsys.readouterr().out
    assert reveal.calls == 1 and prediction.revealed and prediction.widget is None
    assert out.index("Predict: What is the Koch") < out.index("(b) 1.26") < out.index(
        "Answer: 1.26. log 4 / log 3.")
    assert prediction.options == ("1", "1.26", "1.5", "2")
    with pytest.raises(RuntimeError):
        prediction.commit("1")


def test_reveal_may_be_a_plain_value(reveal_mode, capsys):
    prediction = predict("2 + 2?", ["3", "4"], 4, answer="4")
    assert prediction.value == 4
    assert "Answer: 4." in capsys.readouterr().out


# ----------------------------------------------------------------------- bad input


@pytest.mark.parametrize("question, options, answer, error, words", [
    ("", ["a", "b"], "a", TypeError, "question"),
    ("Q?", "ab", "a", TypeError, "options must be a list"),
    ("Q?", ["a"], "a", ValueError, "between 2 and 10"),
    ("Q?", ["a", "a"], "a", ValueError, "distinct"),
    ("Q?", ["a", "b"], "c", ValueError, "must be one of the options"),
    ("Q?", ["a", None], "a", TypeError, "each option"),
])
def test_bad_input_is_named(reveal_mode, question, options, answer, error, words):
    reveal = Reveal()
    with pytest.raises(error, match=words):
        predict(question, options, reveal, answer=answer)
    assert reveal.calls == 0


def test_notebooks_executed_for_slides_reveal_at_once(tmp_path, monkeypatch):
    # course.notebook_tools.execute (slides --execute, strip-outputs --execute) has no one
    # to click: its kernel must show the reveal, so that the figure reaches the deck.
    nbformat = pytest.importorskip("nbformat")
    pytest.importorskip("nbclient")
    from course.notebook_tools import execute

    monkeypatch.delenv(MODE_VARIABLE, raising=False)
    monkeypatch.delenv("PYTEST_CURRENT_TEST", raising=False)   # as in a plain CLI run
    notebook = nbformat.v4.new_notebook()
    notebook.cells = [nbformat.v4.new_code_cell(
        'from course.widgets import predict\n'
        'predict("2 + 2?", ["3", "4"], reveal=lambda: print("revealed"), answer="4");')]
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                       "language": "python"}
    path = tmp_path / "p.ipynb"
    execute(notebook, path)
    text = "".join(output.get("text", "") for output in notebook.cells[0].outputs)
    assert "revealed" in text and "Answer: 4." in text
    import os

    assert MODE_VARIABLE not in os.environ      # the process environment is restored
