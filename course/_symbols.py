"""The chapter's parameter symbols, created on first use so that ``import course`` stays fast.

λ (``lam`` in code) is the curve parameter of eq. 7.1-7.17. (γ, the second parameter of a
Bézier surface in eq. 7.15, is ``gam`` in code and ``sympy.Symbol('gamma')`` where a
lesson or exercise works with it symbolically.)
"""

from functools import lru_cache


@lru_cache(maxsize=None)
def lam_symbol():
    """Return ``sympy.Symbol('lambda')``, the chapter's curve parameter λ."""
    import sympy

    return sympy.Symbol("lambda")


def lambdify_vectorised(args, expr):
    """Lambdify ``expr`` for NumPy so that it always returns an array of its input's shape.

    ``sympy.lambdify`` returns a Python scalar for a constant expression (a degree-0
    basis function, the derivative of a low-degree curve); this wrapper broadcasts such a
    result to the shape of the first argument.

    Parameters
    ----------
    args : sequence of sympy.Symbol
        The arguments of the generated function.
    expr : sympy.Expr
        The expression to evaluate.

    Returns
    -------
    callable
        ``f(*arrays) -> numpy.ndarray``.
    """
    import numpy as np
    import sympy

    raw = sympy.lambdify(args, expr, modules="numpy", cse=True)

    def evaluate(*values):
        result = raw(*values)
        return np.broadcast_to(np.asarray(result, dtype=float), np.shape(values[0])).copy()

    evaluate.__doc__ = f"Evaluate {expr} at the given {tuple(args)}."
    return evaluate
