"""course.frontends: the one adapter to IPython's and ipympl's internals, and its fallbacks.

Each adapter is run against the installed packages (the floor job runs this file at the
versions of constraints/floors.txt, ipympl 0.9.3 on matplotlib 3.9.0), and against objects
that lack what it relies on, where it must leave them as they are and say so.
"""

import pathlib
import re
import subprocess
import sys
import textwrap
import types

import pytest

from course import frontends

ROOT = pathlib.Path(__file__).resolve().parent.parent


def run(code):
    """Run ``code`` in a fresh interpreter (a backend or a shell of its own); its stdout."""
    result = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                            text=True, cwd=ROOT, timeout=300)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_ipympl_canvas_sends_pictures_through_the_given_encoder():
    pytest.importorskip("ipympl")
    out = run("""
        import io
        import matplotlib; matplotlib.use("module://ipympl.backend_nbagg")
        import matplotlib.pyplot as plt, numpy as np
        from PIL import Image
        from course import frontends
        from course.widgets._frames import PngEncoder
        fig = plt.figure(figsize=(2, 1.5), dpi=50)
        fig.add_subplot().plot([0, 1], [0, 1])
        canvas = fig.canvas
        encoder = PngEncoder()
        calls = []
        print(frontends.replace_diff_image(canvas,
              lambda rgba: calls.append(1) or encoder.encode(rgba)))
        canvas.draw()
        calls.clear()
        canvas._png_is_old = canvas._force_full = True
        png = canvas.get_diff_image()
        got = np.asarray(Image.open(io.BytesIO(png)).convert("RGBA"))
        want = np.asarray(canvas.get_renderer().buffer_rgba())
        print(len(calls), np.array_equal(got, want), frontends.adapted("replace_diff_image",
                                                                        canvas))
        print(canvas.get_diff_image())  # nothing new to send
    """).split()
    assert out == ["True", "1", "True", "True", "None"]


def test_ipympl_draw_requests_are_intercepted_and_the_originals_kept():
    pytest.importorskip("ipympl")
    out = run("""
        import matplotlib; matplotlib.use("module://ipympl.backend_nbagg")
        import matplotlib.pyplot as plt
        from course import frontends
        fig = plt.figure()
        canvas = fig.canvas
        own = canvas.handle_draw, canvas.draw_idle, canvas.send_event
        seen = []
        originals = frontends.intercept_draws(canvas, lambda e: seen.append("h"),
                                              lambda *a, **k: seen.append("d"))
        print(originals == own)
        canvas.handle_draw({"type": "draw"}); canvas.draw_idle()
        print("".join(seen))
        print(frontends.quiet_toolbar_message(canvas), frontends.quiet_toolbar_message(canvas))
    """).split()
    assert out == ["True", "hd", "True", "False"]


def test_a_canvas_without_the_internals_is_left_as_it_is():
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from course.widgets._drag import DrawRequests

    canvas = FigureCanvasAgg(Figure())
    before = dict(vars(canvas))
    assert frontends.replace_diff_image(canvas, lambda rgba: b"") is False
    assert frontends.intercept_draws(canvas, print, print) is None
    assert DrawRequests.install(canvas, []) is None
    assert frontends.quiet_toolbar_message(canvas) is False
    assert vars(canvas) == before


def test_a_web_canvas_that_lost_one_private_attribute_falls_back():
    # as if a new ipympl had renamed _last_buff: every other name is there
    names = [n for n in frontends.DIFF_IMAGE_NEEDS if n != "_last_buff"]
    canvas = types.SimpleNamespace(**{n: (lambda *a: None) for n in names})
    own = canvas.get_diff_image
    assert frontends.replace_diff_image(canvas, lambda rgba: b"") is False
    assert canvas.get_diff_image is own


def test_retina_and_printers_on_a_real_shell_and_none_without_one():
    assert frontends.retina_inline(None) is False
    out = run("""
        from IPython.core.interactiveshell import InteractiveShell
        from matplotlib.figure import Figure
        from course import frontends
        shell = InteractiveShell.instance()
        after = []
        print(frontends.retina_inline(shell, after=after.append),
              frontends.retina_inline(shell, after=after.append), len(after))
        png = shell.display_formatter.formatters["image/png"]
        printer = png.lookup_by_type(Figure)
        figure = Figure(figsize=(1, 1), dpi=100)
        figure.add_subplot().plot([0, 1])
        data, shown = printer(figure)  # retina: the PNG and the size it is shown at
        import base64, struct
        data = base64.b64decode(data) if isinstance(data, str) else data
        print(abs(struct.unpack(">I", data[16:20])[0] - 2 * shown["width"]) <= 1)  # halved
        wrap = lambda p: (lambda fig: p(fig))
        print(frontends.wrap_figure_printers(shell, wrap),
              frontends.wrap_figure_printers(shell, wrap))
    """).split()
    assert out == ["True", "True", "1", "True", "1", "0"]


def test_a_shell_without_formatters_gets_no_printers():
    assert frontends.wrap_figure_printers(types.SimpleNamespace(), lambda p: p) == 0


#: What only the adapter may touch: ipympl's private canvas state, IPython shells given
#: attributes of the course's own, canvas methods replaced by assignment.
_INTERNALS = re.compile(r"_png_is_old|_force_full|_last_buff|shell\._course|"
                        r"canvas\._course|\.(handle_draw|draw_idle|get_diff_image|"
                        r"set_message)\s*=[^=]")


def test_no_other_module_touches_the_front_ends_internals():
    found = []
    for path in sorted((ROOT / "course").rglob("*.py")):
        if path.name == "frontends.py":
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if _INTERNALS.search(line):
                found.append(f"{path.relative_to(ROOT)}:{number}: {line.strip()}")
    assert not found, "\n".join(found)


def test_the_adapter_says_what_it_was_tested_with():
    doc = frontends.__doc__
    for package, (low, high) in frontends.TESTED_WITH.items():
        assert package in doc and low in doc and high in doc, package
