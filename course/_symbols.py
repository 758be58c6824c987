"""The chapter's parameter symbols, created on first use so that ``import course`` stays fast.

λ (``lam`` in code) is the curve parameter of eq. 7.1-7.17. (γ, the second parameter of a
Bézier surface in eq. 7.15, is ``gam`` in code and ``sympy.Symbol('gamma')`` where a
lesson or exercise works with it symbolically.)
"""

from functools import cache


@cache
def lam_symbol():
    """Return ``sympy.Symbol('lambda')``, the chapter's curve parameter λ."""
    import sympy

    return sympy.Symbol("lambda")


def lambdify_into(args, exprs, cse=True):
    """Lambdify expressions for NumPy so that each result is *written into* a given array.

    ``sympy.lambdify`` returns a bare Python number for a constant expression (a degree-0
    basis function, the derivative of a low-degree curve) and an array for any other; the
    course never uses such a result directly but writes it, with NumPy broadcasting, into
    an array of the right shape. This is the one place that does it, for every module that
    lambdifies (Hermite blending functions, Bézier nested form, B-spline span basis).

    Parameters
    ----------
    args : sequence of sympy.Symbol
        The arguments of the generated function.
    exprs : sequence of sympy.Expr
        The expressions; expression i is written into ``out[i]``.
    cse : bool or callable, optional
        Passed to ``sympy.lambdify`` (common subexpressions).

    Returns
    -------
    callable
        ``f(*values, out, factor=None) -> out``: ``out[i]`` receives expression i at the
        values, broadcast to ``out[i].shape``, times ``factor`` when one is given (one
        fused NumPy multiplication instead of a copy and a product).

    Examples
    --------
    >>> import numpy as np, sympy
    >>> x = sympy.Symbol("x")
    >>> f = lambdify_into([x], [x**2, sympy.Integer(3)])
    >>> f(np.array([1.0, 2.0]), out=np.empty((2, 2))).tolist()
    [[1.0, 4.0], [3.0, 3.0]]
    """
    import numpy as np
    import sympy

    exprs = list(exprs)
    raw = sympy.lambdify(args, exprs, modules="numpy", cse=cse)

    def evaluate(*values, out, factor=None):
        for row, value in zip(out, raw(*values)):
            if factor is None:
                np.copyto(row, value)
            else:
                np.multiply(value, factor, out=row)
        return out

    evaluate.__doc__ = f"Evaluate {len(exprs)} expressions at the given {tuple(args)} into out."
    return evaluate
