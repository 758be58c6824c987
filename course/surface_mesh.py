"""Beyond the chapter: triangle meshes of surfaces, refined to a chord height, and OBJ files.

Lesson 00's rendering chain models a scene, projects it, hides what is behind and shades
what is left; renderers do all of it on triangles. :func:`tessellate` turns any
:class:`course.surface.Surface` into triangles with a unit normal at every vertex (for
smooth shading), and :func:`to_obj` writes them as a Wavefront OBJ file that Blender,
MeshLab and three.js open.

Conventions: a mesh's ``triangles`` index its ``vertices`` from 0 (NumPy's convention);
the OBJ file counts from 1 (the format's). Each triangle is counter-clockwise seen from
the side its normals point to.
"""

from dataclasses import dataclass

import numpy as np

from course._validation import as_single_number
from course.surface import Surface

#: Midpoint errors are kept below this fraction of the tolerance: for a quadratic piece the
#: error anywhere in a triangle is at most 4/3 of the largest error at its edge midpoints.
SAFETY = 0.5

#: Rounds of refinement before giving up; each can double the lines in each direction.
MAX_ROUNDS = 16


@dataclass(frozen=True)
class Mesh:
    """Triangles on a surface, with unit normals at the vertices.

    Attributes
    ----------
    vertices : numpy.ndarray, shape (V, 3)
        Points on the surface.
    triangles : numpy.ndarray of int, shape (T, 3)
        Vertex indices from 0, counter-clockwise seen from the side of the normals.
    normals : numpy.ndarray, shape (V, 3)
        The surface's unit normal at each vertex (:meth:`course.surface.Surface.normal`).
    parameters : numpy.ndarray, shape (V, 2)
        The (u, v) of each vertex.
    """

    vertices: np.ndarray
    triangles: np.ndarray
    normals: np.ndarray
    parameters: np.ndarray


def surface_size(surface):
    """The diagonal of the box around the surface's control points (or a sample of it)."""
    points = surface.control_points
    if points is None:
        points = surface.sample_grid(17, 17)
    points = np.asarray(points).reshape(-1, surface.dim)
    return float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))


def _check_tol(tol):
    value = as_single_number(tol, "tol", "a fraction of the surface's size")
    if not 0 < value < 1:
        raise ValueError(f"tol must be one number with 0 < tol < 1 (a fraction of the "
                         f"surface's size); got {tol!r}")
    return value


def _starting_lines(breaks):
    """The pieces' joins, each piece split in two: no piece is ever skipped over."""
    breaks = np.asarray(breaks, dtype=float)
    return np.unique(np.concatenate([breaks, (breaks[:-1] + breaks[1:]) / 2]))


def _midpoint_errors(surface, u, v, points):
    """Largest chord errors at the midpoints of edges in u, edges in v and cell diagonals."""
    mid_u, mid_v = (u[:-1] + u[1:]) / 2, (v[:-1] + v[1:]) / 2
    along_u = np.linalg.norm(surface(mid_u, v, grid=True)
                             - (points[:-1] + points[1:]) / 2, axis=-1)  # (A-1, B)
    along_v = np.linalg.norm(surface(u, mid_v, grid=True)
                             - (points[:, :-1] + points[:, 1:]) / 2, axis=-1)  # (A, B-1)
    # The shared diagonal of a cell's two triangles runs from (i, j) to (i+1, j+1).
    diagonal = np.linalg.norm(surface(mid_u, mid_v, grid=True)
                              - (points[:-1, :-1] + points[1:, 1:]) / 2, axis=-1)
    error_u = np.maximum(along_u.max(axis=1), diagonal.max(axis=1))
    error_v = np.maximum(along_v.max(axis=0), diagonal.max(axis=0))
    return error_u, error_v


def tessellate(surface, tol=1e-3):
    """Triangulate a surface until every triangle is within ``tol`` of it (chord height).

    Parameters
    ----------
    surface : course.surface.Surface
        Any surface in 3-D.
    tol : float, default 1e-3
        The largest chord height allowed, as a fraction of the surface's size (the
        diagonal of the box around its control points), 0 < tol < 1.

    Returns
    -------
    Mesh
        Vertices on a grid of parameter lines, two triangles per cell (triangles that
        collapse to a segment, at a pole, are left out), and unit normals.

    Raises
    ------
    TypeError
        If ``surface`` is not a :class:`course.surface.Surface`.
    ValueError
        If the surface is planar (dim 2) or ``tol`` is out of range.

    Notes
    -----
    The refinement is adaptive in each direction: it starts from the lines u = const and
    v = const through the joins of the pieces (:attr:`~course.surface.Surface.breaks`),
    halves every interval of u whose cells are too far from their triangles somewhere
    along it (measured at the midpoints of the edges and of the diagonals), likewise for
    v, and repeats. Whole lines are split, so neighbouring cells always share their
    vertices and the mesh has no cracks. Midpoint errors are kept below ``SAFETY * tol``
    (a half): on a piece where the surface is close to quadratic the error inside a
    triangle is at most 4/3 of the largest at its edge midpoints.
    """
    if not isinstance(surface, Surface):
        raise TypeError(f"surface must be a course.surface.Surface; got "
                        f"{type(surface).__name__}")
    if surface.dim != 3:
        raise ValueError(f"tessellate needs a surface in 3-D (dim 3); got dim {surface.dim}")
    tol = _check_tol(tol)
    limit = SAFETY * tol * surface_size(surface)
    u, v = (_starting_lines(b) for b in surface.breaks)
    for _ in range(MAX_ROUNDS):
        points = surface(u, v, grid=True)
        error_u, error_v = _midpoint_errors(surface, u, v, points)
        split_u, split_v = error_u > limit, error_v > limit
        if not (split_u.any() or split_v.any()):
            break
        u = np.sort(np.concatenate([u, ((u[:-1] + u[1:]) / 2)[split_u]]))
        v = np.sort(np.concatenate([v, ((v[:-1] + v[1:]) / 2)[split_v]]))
    else:
        points = surface(u, v, grid=True)
    return _grid_mesh(surface, u, v, points)


def _grid_mesh(surface, u, v, points):
    rows, columns = len(u), len(v)
    index = np.arange(rows * columns).reshape(rows, columns)
    a, b = index[:-1, :-1].ravel(), index[1:, :-1].ravel()  # (i, j) and (i+1, j)
    c, d = index[1:, 1:].ravel(), index[:-1, 1:].ravel()  # (i+1, j+1) and (i, j+1)
    # (P_u du) x (P_u du + P_v dv) is along P_u x P_v: counter-clockwise about the normal.
    triangles = np.concatenate([np.column_stack([a, b, c]), np.column_stack([a, c, d])])
    vertices = points.reshape(-1, 3)
    corners = vertices[triangles]
    area = np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0],
                                   corners[:, 2] - corners[:, 0]), axis=1)
    size = surface_size(surface)
    triangles = triangles[area > 1e-14 * size * size]
    parameters = np.column_stack([np.repeat(u, columns), np.tile(v, rows)])
    normals = surface.normal(u, v, grid=True).reshape(-1, 3)
    return Mesh(vertices=vertices, triangles=triangles, normals=normals,
                parameters=parameters)


def to_obj(mesh, path):
    """Write a mesh as a Wavefront OBJ file: ``v`` and ``vn`` lines, then ``f`` lines.

    Parameters
    ----------
    mesh : Mesh
        From :func:`tessellate`.
    path : str or os.PathLike
        The file to write (overwritten).

    Returns
    -------
    pathlib.Path
        The file written.

    Notes
    -----
    Face ``f a//a b//b c//c`` joins vertices a, b and c counted from 1, each with the
    normal of the same number. Coordinates are written with 17 significant digits, so
    reading the file back gives the same floats.
    """
    import pathlib

    if not isinstance(mesh, Mesh):
        raise TypeError(f"mesh must be a course.surface_mesh.Mesh (from tessellate); got "
                        f"{type(mesh).__name__}")
    path = pathlib.Path(path)
    lines = [(f"# curves-course mesh: {len(mesh.vertices)} vertices, "
              f"{len(mesh.triangles)} triangles")]
    lines += [f"v {x:.17g} {y:.17g} {z:.17g}" for x, y, z in mesh.vertices]
    lines += [f"vn {x:.17g} {y:.17g} {z:.17g}" for x, y, z in mesh.normals]
    lines += ["f " + " ".join(f"{k}//{k}" for k in face) for face in mesh.triangles + 1]
    path.write_text("\n".join(lines) + "\n", encoding="ascii")
    return path
