"""Predict, then run: the student commits to a guess before the figure or number appears.

A lesson asks a question at its key moment ("where does the curve go when :math:`P_2`
moves?"), the student picks one of a few options and commits, and only then does the
figure or the number appear, with a line saying whether the guess was right::

    predict("Does the curve pass through P_2?", ["yes", "no"],
            reveal=lambda: plot_curve(curve), answer="no",
            why="a Bézier curve touches only its first and last control point")

How the question is shown depends on where the notebook runs (:func:`predict_mode`):

* ``"ask"``, in a live Jupyter kernel with ipywidgets: the options as radio buttons and a
  *Commit* button. Nothing is revealed until the student commits; then the options lock,
  ``reveal`` runs (its figures and its value appear under the question) and the verdict
  follows. :meth:`Prediction.commit` does the same from code.
* ``"reveal"``, where nobody can click: the question and its options are printed, then
  ``reveal`` runs at once and the answer is printed. This is the mode under nbval (the
  tests run every lesson top to bottom), in exported pages and slides, and in plain
  Python.

The mode is chosen, in this order, by

1. the environment variable ``COURSE_PREDICT`` (``ask`` or ``reveal``), which always wins;
   set ``COURSE_PREDICT=reveal`` when executing notebooks for slides or web pages;
2. ``reveal`` when the process runs under pytest: nbval starts the notebook's kernel from
   the pytest process, so the kernel inherits pytest's ``PYTEST_CURRENT_TEST`` variable;
3. ``reveal`` when there is no IPython kernel (a script, a terminal IPython) or ipywidgets
   is not installed;
4. otherwise ``ask``.

Layering: this module uses IPython, ipywidgets and matplotlib lazily and no other part of
the course.
"""

import html
import os
import re

__all__ = ["Prediction", "predict", "predict_mode"]

#: Environment variable that forces the mode: ``ask`` or ``reveal``.
MODE_VARIABLE = "COURSE_PREDICT"

_MODES = ("ask", "reveal")

#: The CSS class of the box predict() shows (its parts add ``-question``, ``-choice``,
#: ``-output``, ``-verdict``): how course.saved_notebooks knows a prediction's saved state.
SAVED_CLASS = "course-predict"

#: The output metadata key that marks the text beside the widget as its stand-in
#: (course.saved_notebooks.FALLBACK_KEY).
FALLBACK_KEY = "curves-course-fallback"


def predict_mode():
    """Return ``"ask"`` (a live kernel with widgets) or ``"reveal"`` (show at once).

    See the module docstring for the rules. A value of ``COURSE_PREDICT`` other than
    ``ask`` or ``reveal`` raises ValueError.
    """
    forced = os.environ.get(MODE_VARIABLE, "").strip().lower()
    if forced:
        if forced not in _MODES:
            raise ValueError(f"{MODE_VARIABLE}={forced!r}: the mode must be 'ask' or "
                             "'reveal'")
        return forced
    if "PYTEST_CURRENT_TEST" in os.environ:
        return "reveal"
    if not _in_kernel():
        return "reveal"
    try:
        import ipywidgets  # noqa: F401
    except ImportError:
        return "reveal"
    return "ask"


def _in_kernel():
    try:
        from IPython import get_ipython
    except ImportError:
        return False
    shell = get_ipython()
    return shell is not None and getattr(shell, "kernel", None) is not None


def _is_artists(value):
    """True for what a course.plotting function returns (the figure shows it already)."""
    return type(value).__module__.startswith("course.plotting")


def _display(obj):
    try:
        from IPython.display import display
    except ImportError:
        print(repr(obj))
        return
    display(obj)


def _is_matplotlib(value):
    return type(value).__module__.split(".")[0] == "matplotlib" or (
        isinstance(value, (list, tuple)) and value
        and all(_is_matplotlib(v) for v in value))


def _open_figures():
    import sys

    if "matplotlib.pyplot" not in sys.modules:
        return set()
    return set(sys.modules["matplotlib.pyplot"].get_fignums())


def _show_new_figures(before):
    """Display the pyplot figures made since ``before``; return how many.

    Under the inline backend (and Agg) each is shown as a picture and closed, so that the
    backend does not show it a second time; under ipympl its canvas widget is shown.
    """
    import sys

    if "matplotlib.pyplot" not in sys.modules:
        return 0
    plt = sys.modules["matplotlib.pyplot"]
    live = "ipympl" in str(plt.get_backend()).lower() or "widget" in str(
        plt.get_backend()).lower()
    new = [n for n in plt.get_fignums() if n not in before]
    for number in new:
        figure = plt.figure(number)
        if live:
            _display(figure.canvas)     # ipympl: the canvas is a widget; keep it alive
        else:
            _display(figure)            # a picture; closed so inline does not show it twice
            plt.close(figure)
    return len(new)


class Prediction:
    """A question with options, a hidden reveal and the right answer.

    Made by :func:`predict`; its attributes are what a test (or a lesson cell) reads.

    Attributes
    ----------
    question : str
    options : tuple of str
        The labels shown, in order.
    answer : str
        The right option.
    why : str
        One sentence shown with the verdict.
    mode : str
        ``"ask"`` or ``"reveal"``.
    guess : str or None
        The committed option (None until :meth:`commit`, and in ``reveal`` mode).
    revealed : bool
        True once ``reveal`` has run.
    value : object
        What ``reveal`` returned.
    verdict : str
        The verdict line, empty until revealed.
    widget : ipywidgets.VBox or None
        The layout in ``ask`` mode: question, ``choice``, ``button``, ``output``.
    """

    def __init__(self, question, options, reveal, answer, why, mode):
        self.question = question
        self.options = options
        self.answer = answer
        self.why = why
        self.mode = mode
        self._reveal = reveal
        self.guess = None
        self.revealed = False
        self.value = None
        self.verdict = ""
        self.widget = None
        self.choice = self.button = self.output = self.verdict_html = None

    def __repr__(self):
        state = f"guess {self.guess!r}" if self.guess is not None else (
            "revealed" if self.revealed else "waiting for a guess")
        return f"<Prediction {self.question!r}: {state}>"

    def _ipython_display_(self):
        # predict() has already shown the question; showing the object again would repeat it.
        pass

    def _show(self):
        try:
            from IPython.display import display
        except ImportError:
            print(self._text())
            return
        data, metadata = self._repr_mimebundle_()
        display(data, metadata=metadata, raw=True)

    # -- reveal mode -------------------------------------------------------------------

    def _show_directly(self):
        print(f"Predict: {self.question}")
        for letter, option in zip("abcdefghij", self.options):
            print(f"  ({letter}) {option}")
        self._run_reveal()
        self.verdict = f"Answer: {self.answer}." + (f" {self.why}" if self.why else "")
        print(self.verdict, flush=True)

    def _run_reveal(self):
        before = _open_figures()
        value = self._reveal() if callable(self._reveal) else self._reveal
        self.revealed = True
        self.value = value
        _show_new_figures(before)
        if value is not None and not _is_matplotlib(value) and not _is_artists(value):
            _display(value)

    # -- ask mode ----------------------------------------------------------------------

    def _build_widget(self):
        import ipywidgets as widgets

        self.choice = widgets.RadioButtons(options=list(self.options), value=None,
                                           layout=widgets.Layout(width="max-content"))
        self.button = widgets.Button(description="Commit", disabled=True,
                                     button_style="primary",
                                     tooltip="lock in your guess, then see the result")
        self.output = widgets.Output()
        self.verdict_html = widgets.HTML("")
        prompt = widgets.HTML(f"<b>Predict:</b> {html.escape(self.question)}")
        self.choice.observe(self._on_choice, names="value")
        self.button.on_click(lambda _button: self.commit())
        # The classes name each part in the widget state a saved notebook keeps, from which
        # course.saved_notebooks writes the question, the choice and the verdict as text.
        for part, name in ((prompt, "question"), (self.choice, "choice"),
                           (self.output, "output"), (self.verdict_html, "verdict")):
            part.add_class(f"{SAVED_CLASS}-{name}")
        self.widget = widgets.VBox([prompt, self.choice, self.button, self.output,
                                    self.verdict_html])
        self.widget.add_class(SAVED_CLASS)

    def _text(self):
        """The question and its options as Markdown: what a copy of the notebook without a
        widget manager (an export, a notebook saved without widget state) shows."""
        lines = [f"**Predict:** {_markdown_escape(self.question)}", ""]
        lines += [f"- ({letter}) {_markdown_escape(option)}"
                  for letter, option in zip("abcdefghij", self.options, strict=False)]
        lines += ["", "*Run the cell to commit to a guess and see the answer.*"]
        return "\n".join(lines) + "\n"

    def _repr_mimebundle_(self, include=None, exclude=None):
        """The live widget, with the question and its options as Markdown beside it.

        A front end with a widget manager shows the widget; anything else (nbconvert, a
        notebook viewer, a saved notebook the save hook could not draw from the widget
        state) shows the text. The output's metadata marks the text as the course's
        stand-in, so that :mod:`course.saved_notebooks` keeps it when the widget is gone.
        """
        bundle = self.widget._repr_mimebundle_(include=include, exclude=exclude)
        data = dict(bundle[0] if isinstance(bundle, tuple) else bundle)
        data["text/markdown"] = self._text()
        data["text/plain"] = self._text()
        return data, {FALLBACK_KEY: True}

    def _on_choice(self, change):
        if not self.revealed:
            self.button.disabled = change["new"] is None

    def commit(self, guess=None):
        """Lock in a guess (default: the selected option), run ``reveal``, give the verdict.

        Parameters
        ----------
        guess : str, optional
            One of the options; default the one selected in the widget.

        Returns
        -------
        bool
            Whether the guess was right.

        Raises
        ------
        ValueError
            If no option is chosen, or ``guess`` is not one of the options.
        RuntimeError
            If the prediction was already revealed (in ``reveal`` mode there is nothing
            to commit: the answer is shown at once).
        """
        if self.revealed:
            raise RuntimeError("this prediction is already revealed; a guess can be "
                               "committed only once")
        if guess is None and self.choice is not None:
            guess = self.choice.value
        if guess is None:
            raise ValueError("guess: choose one of the options before committing")
        if guess not in self.options:
            raise ValueError(f"guess {guess!r} is not one of the options {list(self.options)}")
        self.guess = guess
        right = guess == self.answer
        if self.choice is not None:
            self.choice.value = guess
            self.choice.disabled = True
            self.button.disabled = True
        if right:
            self.verdict = f"✔ Right: {self.answer}."
        else:
            self.verdict = f"✘ You predicted {guess}; it is {self.answer}."
        if self.why:
            self.verdict += f" {self.why}"
        if self.output is not None:
            with self.output:
                self._run_reveal()
            colour = "#009E73" if right else "#D55E00"
            self.verdict_html.value = (f"<span style='color:{colour}'>"
                                       f"{html.escape(self.verdict)}</span>")
        else:
            self._run_reveal()
            print(self.verdict, flush=True)
        return right


def _markdown_escape(text):
    return re.sub(r"([\\`*_{}\[\]<>#|~])", r"\\\1", str(text))


def _as_text(value, name):
    if not isinstance(value, str) or not value.strip():
        raise TypeError(f"{name} must be a non-empty string, got {value!r}")
    return value.strip()


def predict(question, options, reveal, *, answer, why=""):
    """Ask the student to commit to a guess, then reveal the figure or number.

    Parameters
    ----------
    question : str
        The question, one sentence ("Which basis functions change when P_3 moves?").
    options : sequence of str
        Two to ten distinct options; numbers are shown as text.
    reveal : callable or object
        Called with no arguments once the guess is committed. Figures it makes with
        pyplot are shown under the question; a value it returns (other than None or a
        matplotlib object) is shown too. A non-callable is shown as it is.
    answer : str
        The right option; it must be one of ``options``.
    why : str, optional
        One sentence shown with the verdict: why the answer is what it is.

    Returns
    -------
    Prediction
        In ``"ask"`` mode the question is on screen, waiting; in ``"reveal"`` mode it has
        been printed and revealed at once (see :func:`predict_mode`).

    Raises
    ------
    TypeError
        If the question, an option or ``why`` is not a string.
    ValueError
        If there are fewer than two or more than ten options, two are equal, or
        ``answer`` is not one of them.
    """
    question = _as_text(question, "question")
    if isinstance(options, (str, bytes)) or not hasattr(options, "__iter__"):
        raise TypeError(f"options must be a list of strings, got {options!r}")
    labels = []
    for option in options:
        if isinstance(option, (int, float)) and not isinstance(option, bool):
            option = f"{option:g}"
        labels.append(_as_text(option, "each option"))
    if not 2 <= len(labels) <= 10:
        raise ValueError(f"options: give between 2 and 10 options, got {len(labels)}")
    if len(set(labels)) != len(labels):
        raise ValueError(f"options must be distinct, got {labels}")
    if isinstance(answer, (int, float)) and not isinstance(answer, bool):
        answer = f"{answer:g}"
    if answer not in labels:
        raise ValueError(f"answer {answer!r} must be one of the options {labels}")
    if not isinstance(why, str):
        raise TypeError(f"why must be a string, got {why!r}")
    prediction = Prediction(question, tuple(labels), reveal, answer, why.strip(),
                            predict_mode())
    if prediction.mode == "reveal":
        prediction._show_directly()
    else:
        prediction._build_widget()
        prediction._show()
    return prediction
