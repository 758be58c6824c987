"""Self-similar fractals (section 7.6.1): Koch curve and snowflake, Sierpinski triangle, Cantor set.

Each is the limit of a *procedure*: replace every piece of the current figure by N copies of
itself scaled by s. A part, enlarged by 1/s, is the whole again, which is the chapter's
self-similarity; the similarity dimension log N / log(1/s) measures how the copies fill space.
Every construction here is vectorised level by level: one NumPy operation per level of
recursion, never a Python loop over the pieces.
"""

import numpy as np

from course.fractals._checks import (
    as_depth,
    as_point2,
    check_budget,
    count_text,
    power,
)

#: Rotation by +60 degrees as a complex factor: the tip of a Koch bump is the middle third
#: turned by this angle.
_TURN_60 = complex(0.5, np.sqrt(3.0) / 2.0)


def koch_curve(depth, start=(0.0, 0.0), end=(1.0, 0.0), max_bytes=None):
    """Vertices of the Koch curve after ``depth`` replacement steps, a self-similar fractal.

    Parameters
    ----------
    depth : int
        Number of times every segment is replaced by four (>= 0; depth 0 is the segment).
    start, end : (float, float)
        End points of the initiator segment; they stay fixed at every depth.
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (4**depth + 1, 2)
        The polyline's vertices as rows, from ``start`` to ``end``; the bumps point to the left
        of the direction start -> end.

    Raises
    ------
    ValueError
        For a negative depth, coincident ``start`` and ``end``, or a polyline above the
        memory budget (``koch_curve(20)`` would need 16 TiB).

    Notes
    -----
    Section 7.6.1, *self-similar*: each segment of length L becomes four of length L/3 (the
    middle third replaced by the two sides of an equilateral bump), so the curve is made of
    N = 4 copies of itself scaled by s = 1/3 and its dimension is
    :math:`\\log 4 / \\log 3 \\approx 1.2619`. Its length grows as (4/3)**depth without bound
    while it stays inside a bounded box: detail at every scale.

    Each level is one vectorised step on complex numbers: for every segment a -> b with
    d = (b - a)/3 the new vertices are a, a + d, a + d + d e^{i pi/3}, a + 2d.

    Examples
    --------
    >>> koch_curve(1).round(3).tolist()
    [[0.0, 0.0], [0.333, 0.0], [0.5, 0.289], [0.667, 0.0], [1.0, 0.0]]
    """
    depth = as_depth(depth)
    start = as_point2(start, "start")
    end = as_point2(end, "end")
    if np.array_equal(start, end):
        raise ValueError("start and end must differ: the initiator is a segment of positive length")
    count = power(4, depth) + 1
    check_budget(f"koch_curve(depth={depth})", f"{count_text(count, f'4**{depth} + 1')} points",
                 count * 16 * 3, max_bytes)
    z = _koch_complex(complex(*start), complex(*end), depth)
    return np.column_stack((z.real, z.imag))


def _koch_complex(a, b, depth):
    z = np.array([a, b])
    for _ in range(depth):
        left = z[:-1]
        third = (z[1:] - left) / 3.0
        pieces = np.empty((left.size, 4), dtype=complex)
        pieces[:, 0] = left
        pieces[:, 1] = left + third
        pieces[:, 2] = pieces[:, 1] + third * _TURN_60
        pieces[:, 3] = left + 2.0 * third
        z = np.append(pieces.reshape(-1), z[-1])
    return z


def koch_snowflake(depth, max_bytes=None):
    """Vertices of the closed Koch snowflake: three Koch curves on an equilateral triangle.

    Parameters
    ----------
    depth : int
        Replacement steps for each side (>= 0; depth 0 is the triangle).
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (3 * 4**depth + 1, 2)
        A closed polyline (the last row equals the first) around the triangle with corners
        (0, 0), (1/2, sqrt(3)/2), (1, 0), traversed clockwise so that every bump points out.

    Notes
    -----
    Section 7.6.1, *self-similar*: each side is a :func:`koch_curve`. The enclosed area
    converges to 8/5 of the triangle's while the perimeter grows as 3 (4/3)**depth: a finite
    region with an infinitely long, infinitely detailed border.

    Examples
    --------
    >>> flake = koch_snowflake(2)
    >>> flake.shape, bool((flake[0] == flake[-1]).all())
    ((49, 2), True)
    """
    depth = as_depth(depth)
    count = 3 * power(4, depth) + 1
    check_budget(f"koch_snowflake(depth={depth})",
                 f"{count_text(count, f'3*4**{depth} + 1')} points", count * 16 * 3, max_bytes)
    corners = [0j, complex(0.5, np.sqrt(3.0) / 2.0), 1 + 0j]
    sides = [_koch_complex(corners[k], corners[(k + 1) % 3], depth)[:-1] for k in range(3)]
    z = np.concatenate(sides + [sides[0][:1]])
    return np.column_stack((z.real, z.imag))


def sierpinski_triangle(depth, max_bytes=None):
    """The triangles left after ``depth`` steps of the Sierpinski construction (self-similar).

    Parameters
    ----------
    depth : int
        Number of subdivision steps (>= 0; depth 0 is the whole triangle).
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (3**depth, 3, 2)
        Triangle ``k`` has corners ``result[k, 0]``, ``result[k, 1]``, ``result[k, 2]``; the
        initiator has corners (0, 0), (1, 0), (1/2, sqrt(3)/2).

    Notes
    -----
    Section 7.6.1, *self-similar*: each triangle is replaced by the three half-size copies at
    its corners (the middle one is removed), so N = 3, s = 1/2 and the dimension is
    :math:`\\log 3 / \\log 2 \\approx 1.585`. After ``depth`` steps there are 3**depth
    triangles and the area left is (3/4)**depth of the initiator's, which tends to 0.

    Examples
    --------
    >>> sierpinski_triangle(1)[:, :, 0].tolist()  # x of the corners of the three copies
    [[0.0, 0.5, 0.25], [0.5, 1.0, 0.75], [0.25, 0.75, 0.5]]
    """
    depth = as_depth(depth)
    count = power(3, depth)
    check_budget(f"sierpinski_triangle(depth={depth})",
                 f"{count_text(count, f'3**{depth}')} triangles", count * 48 * 2, max_bytes)
    triangles = np.array([[[0.0, 0.0], [1.0, 0.0], [0.5, np.sqrt(3.0) / 2.0]]])
    for _ in range(depth):
        # copy k: every corner moved halfway towards corner k of its triangle
        copies = 0.5 * (triangles[:, None, :, :] + triangles[:, :, None, :])
        triangles = copies.reshape(-1, 3, 2)
    return triangles


def cantor_set(depth, max_bytes=None):
    """The intervals left after ``depth`` steps of removing middle thirds (self-similar).

    Parameters
    ----------
    depth : int
        Number of removal steps (>= 0; depth 0 is [0, 1]).
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (2**depth, 2)
        Rows ``(left, right)`` in increasing order.

    Notes
    -----
    Section 7.6.1, *self-similar*: N = 2 copies scaled by s = 1/3, dimension
    :math:`\\log 2 / \\log 3 \\approx 0.631`. There are 2**depth intervals of length 3**-depth,
    total length (2/3)**depth: in the limit a set of length zero with as many points as the
    whole interval. The left ends are the numbers whose base-3 digits (to ``depth`` places)
    are only 0 and 2, which is how they are built here, one digit per level.

    Examples
    --------
    >>> (cantor_set(2) * 9).round(6).tolist()
    [[0.0, 1.0], [2.0, 3.0], [6.0, 7.0], [8.0, 9.0]]
    """
    depth = as_depth(depth)
    count = power(2, depth)
    check_budget(f"cantor_set(depth={depth})", f"{count_text(count, f'2**{depth}')} intervals",
                 count * 16 * 2, max_bytes)
    left = np.zeros(1)
    length = 1.0
    for _ in range(depth):
        length /= 3.0
        left = np.column_stack((left, left + 2.0 * length)).reshape(-1)
    return np.column_stack((left, left + length))


def chaos_game(n_points, seed=None, vertices=None, ratio=0.5, max_bytes=None):
    """Points of the Sierpinski triangle by the chaos game (self-similar, section 7.6.1).

    Parameters
    ----------
    n_points : int
        How many points (>= 1).
    seed : None, int or numpy.random.Generator
        Seed of ``numpy.random.default_rng``.
    vertices : array_like, shape (k, 2), optional
        The corners to jump towards (k >= 2); default the triangle (0, 0), (1, 0),
        (1/2, sqrt(3)/2) of :func:`sierpinski_triangle`.
    ratio : float
        In (0, 1): each jump goes to ``vertex + ratio * (point - vertex)``; 1/2 is the
        classic game.
    max_bytes : int, optional
        Memory budget for this call; default ``course.fractals.MEMORY_BUDGET``.

    Returns
    -------
    numpy.ndarray, shape (n_points, 2)

    Notes
    -----
    Repeatedly pick a corner at random and move the point halfway towards it: the points
    settle on the Sierpinski triangle. The game is the iterated function system of the
    k similarities p -> v_i + ratio (p - v_i), each chosen with probability 1/k, so it runs
    through :func:`course.fractals.ifs` (vectorised over many parallel chains).

    Examples
    --------
    >>> p = chaos_game(1000, seed=0)
    >>> bool((p[:, 1] >= 0).all() and (p[:, 1] <= np.sqrt(3) / 2).all())
    True
    """
    from course._validation import as_points
    from course.fractals._checks import as_real
    from course.fractals.self_affine import ifs

    if vertices is None:
        vertices = [[0.0, 0.0], [1.0, 0.0], [0.5, np.sqrt(3.0) / 2.0]]
    vertices = as_points(vertices, "vertices", min_points=2, dims=(2,),
                         rule="the game jumps towards one of at least two corners")
    ratio = as_real(ratio, "ratio", 0.0, 1.0, low_open=True, high_open=True,
                    rule="each jump must bring the point closer to the corner")
    maps = np.zeros((vertices.shape[0], 2, 3))
    maps[:, 0, 0] = maps[:, 1, 1] = ratio
    maps[:, :, 2] = (1.0 - ratio) * vertices
    return ifs(maps, None, n_points, seed=seed, max_bytes=max_bytes)
