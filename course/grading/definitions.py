"""Find, in a notebook's text, the statements that define one answer (for the collector).

The grader does not take a student's answers from the process that ran the notebook. It
rebuilds each answer in a fresh process from the notebook's own source: the top-level
statements that bind the answer's name, and, transitively, those that bind the names they
use (imports, ``def``, ``class``, assignments, ``for``/``if``/``with``/``try`` blocks
that assign them, method calls and item assignments that change them, calls of
functions that assign them through ``global``). Everything else — prints, plots,
``check`` calls, loops that assign none of them, code that patches the library or the
standard library — is not run again.

Not found this way (the answer is then reported as not defined): names made through
``exec``, ``globals()[...]``, or a module-level ``__getattr__``.

IPython syntax: ``%line`` magics and ``!shell`` lines become ``pass``, an assignment
from one becomes ``= None``; a cell that starts with ``%%time``, ``%%timeit`` or
``%%capture`` is read without that line, one that starts with another cell magic is
skipped. A cell that does not parse contributes nothing (as it defines nothing when the
notebook runs).

Standard library only; this runs inside the sandbox, before any student code.
"""

import ast
import re

__all__ = ["Statement", "parse_cells", "select"]

_MAGIC_LINE = re.compile(r"^(\s*)[%!].*$")
_MAGIC_ASSIGN = re.compile(r"^(\s*[A-Za-z_][\w., ]*=\s*)[%!].*$")
_TRANSPARENT_CELL_MAGICS = ("time", "timeit", "capture")


class Statement:
    """One top-level statement: its code object source, the names it binds and uses."""

    __slots__ = ("cell", "node", "binds", "uses")

    def __init__(self, cell, node, binds, uses):
        self.cell = cell
        self.node = node
        self.binds = binds
        self.uses = uses


def _clean_ipython(source):
    lines = source.splitlines()
    if lines and lines[0].lstrip().startswith("%%"):
        magic = lines[0].lstrip()[2:].split()
        if not magic or magic[0] not in _TRANSPARENT_CELL_MAGICS:
            return ""
        lines = lines[1:]
    out = []
    for line in lines:
        match = _MAGIC_ASSIGN.match(line)
        if match:
            out.append(match.group(1) + "None")
        elif _MAGIC_LINE.match(line):
            out.append(_MAGIC_LINE.match(line).group(1) + "pass")
        else:
            out.append(line)
    return "\n".join(out)


def _target_names(target, out):
    if isinstance(target, ast.Name):
        out.add(target.id)
    elif isinstance(target, (ast.Tuple, ast.List)):
        for element in target.elts:
            _target_names(element, out)
    elif isinstance(target, ast.Starred):
        _target_names(target.value, out)
    elif isinstance(target, (ast.Attribute, ast.Subscript)):
        base = target.value
        while isinstance(base, (ast.Attribute, ast.Subscript)):
            base = base.value
        if isinstance(base, ast.Name):
            out.add(base.id)


def _function_globals(node):
    """Names a function assigns through ``global``."""
    names = set()
    for sub in ast.walk(node):
        if isinstance(sub, ast.Global):
            names.update(sub.names)
    return names


def _binds(node, assigns_global):
    """Names a top-level statement binds or changes."""
    out = set()
    if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
        out.add(node.name)
        return out
    if isinstance(node, (ast.Import, ast.ImportFrom)):
        for alias in node.names:
            if alias.name == "*":
                out.add("*")
            else:
                out.add(alias.asname or alias.name.split(".")[0])
        return out
    for sub in ast.walk(node):
        if isinstance(sub, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and \
                sub is not node:
            out.add(sub.name)
        elif isinstance(sub, ast.Assign):
            for target in sub.targets:
                _target_names(target, out)
        elif isinstance(sub, (ast.AugAssign, ast.AnnAssign)):
            _target_names(sub.target, out)
        elif isinstance(sub, (ast.For, ast.AsyncFor, ast.comprehension)):
            _target_names(sub.target, out)
        elif isinstance(sub, ast.withitem) and sub.optional_vars is not None:
            _target_names(sub.optional_vars, out)
        elif isinstance(sub, ast.NamedExpr):
            _target_names(sub.target, out)
        elif isinstance(sub, ast.Delete):
            for target in sub.targets:
                _target_names(target, out)
        elif isinstance(sub, (ast.Import, ast.ImportFrom)):
            for alias in sub.names:
                out.add(alias.asname or alias.name.split(".")[0])
        elif isinstance(sub, ast.Call):
            func = sub.func
            if isinstance(func, ast.Attribute):  # x.append(...), x.update(...)
                _target_names(func, out)
            elif isinstance(func, ast.Name) and func.id in assigns_global:
                out.update(assigns_global[func.id])
    return out


def _scope_uses(node):
    """Names a function or class uses from outside: loads minus everything it binds."""
    loads, bound = set(), set()
    declared_global = set()
    for sub in ast.walk(node):
        if isinstance(sub, ast.Name):
            (loads if isinstance(sub.ctx, ast.Load) else bound).add(sub.id)
        elif isinstance(sub, ast.arg):
            bound.add(sub.arg)
        elif isinstance(sub, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and \
                sub is not node:
            bound.add(sub.name)
        elif isinstance(sub, (ast.Import, ast.ImportFrom)):
            for alias in sub.names:
                bound.add(alias.asname or alias.name.split(".")[0])
        elif isinstance(sub, ast.Global):
            declared_global.update(sub.names)
    uses = loads - (bound - declared_global)
    for default in node.args.defaults + node.args.kw_defaults if hasattr(node, "args") \
            else ():
        if default is not None:
            uses |= {n.id for n in ast.walk(default) if isinstance(n, ast.Name)}
    for decorator in getattr(node, "decorator_list", ()):
        uses |= {n.id for n in ast.walk(decorator) if isinstance(n, ast.Name)}
    for base in getattr(node, "bases", ()):
        uses |= {n.id for n in ast.walk(base) if isinstance(n, ast.Name)}
    return uses


def _uses(node):
    if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
        return _scope_uses(node)
    return {n.id for n in ast.walk(node) if isinstance(n, ast.Name)}


def parse_cells(cells):
    """Parse ``[(cell_index, source), ...]`` into a list of :class:`Statement`."""
    nodes = []
    for index, source in cells:
        try:
            tree = ast.parse(_clean_ipython(source))
        except (SyntaxError, ValueError, RecursionError, MemoryError):
            continue
        nodes.extend((index, node) for node in tree.body)
    assigns_global = {}
    for _, node in nodes:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            names = _function_globals(node)
            if names:
                assigns_global[node.name] = names
    statements = []
    for index, node in nodes:
        try:
            statements.append(Statement(index, node, _binds(node, assigns_global),
                                        _uses(node)))
        except RecursionError:
            continue
    return statements


def select(statements, names):
    """Return, in notebook order, the statements needed to define ``names``.

    A work list over names: each name pulls in every statement that binds it, and each
    statement pulls in the names it uses. Linear in the size of the notebook.
    """
    binders = {}
    chosen = set()
    for position, statement in enumerate(statements):
        if "*" in statement.binds:  # a star import may bind any name
            chosen.add(position)
        for name in statement.binds:
            binders.setdefault(name, []).append(position)
    pending = list(names) + [n for p in chosen for n in statements[p].uses]
    seen = set()
    while pending:
        name = pending.pop()
        if name in seen:
            continue
        seen.add(name)
        for position in binders.get(name, ()):
            if position not in chosen:
                chosen.add(position)
                pending.extend(statements[position].uses - seen)
    return [statements[p] for p in sorted(chosen)]
