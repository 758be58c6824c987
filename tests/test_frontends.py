"""course.frontends: the one adapter to IPython's internals, and its fallbacks.

Each adapter is run against the installed packages (the floor job runs this file at the
versions of constraints/floors.txt), and against objects that lack what it relies on, where
it must leave them as they are and say so. No module may touch ipympl's canvas internals.
"""

import pathlib
import re
import subprocess
import sys
import textwrap
import types

from course import frontends

ROOT = pathlib.Path(__file__).resolve().parent.parent


def run(code):
    """Run ``code`` in a fresh interpreter (a backend or a shell of its own); its stdout."""
    result = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                            text=True, cwd=ROOT, timeout=300)
    assert result.returncode == 0, result.stderr
    return result.stdout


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


#: What no module may touch: ipympl's private canvas state, IPython shells given attributes
#: of the course's own, canvas methods replaced by assignment.
_INTERNALS = re.compile(r"_png_is_old|_force_full|_last_buff|shell\._course|"
                        r"canvas\._course|\.(handle_draw|draw_idle|get_diff_image|"
                        r"set_message)\s*=[^=]")


def test_no_other_module_touches_the_front_ends_internals():
    found = []
    for path in sorted((ROOT / "course").rglob("*.py")):
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if _INTERNALS.search(line):
                found.append(f"{path.relative_to(ROOT)}:{number}: {line.strip()}")
    assert not found, "\n".join(found)


def test_the_adapter_says_what_it_was_tested_with():
    doc = frontends.__doc__
    for package, (low, high) in frontends.TESTED_WITH.items():
        assert package in doc and low in doc and high in doc, package
