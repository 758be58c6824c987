"""Configuration for the bare ``pytest``: the library tests and, under nbval, every notebook.

Checked notebook outputs (cells marked ``# NBVAL_CHECK_OUTPUT``) are compared on their
``text/plain`` form only. SymPy's LaTeX printing changes between releases inside the
supported range (1.12 prints ``\\lambda^{2} \\cdot \\left(1 - \\lambda\\right)`` where 1.14
prints ``3 \\lambda^{2} \\left(1 - \\lambda\\right)``), while ``text/plain`` is the same
expression in every release; images were never compared.
"""

#: Output fields a checked cell may show but that nbval does not compare.
UNCOMPARED_OUTPUTS = ("text/latex", "text/html")


def pytest_collection_modifyitems(items):
    try:
        from nbval.plugin import IPyNbFile
    except ImportError:  # nbval not installed: nothing to configure
        return
    for notebook in {item.parent for item in items if isinstance(item.parent, IPyNbFile)}:
        notebook.skip_compare = tuple(notebook.skip_compare) + UNCOMPARED_OUTPUTS
