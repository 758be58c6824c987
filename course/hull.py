"""Convex hulls of control points (7.4.2 d: a Bézier curve lies inside the hull of its points).

Written here because SciPy is not a run-time dependency of the course: Andrew's monotone
chain in the plane (:func:`convex_hull`) and a brute force over triples in space
(:func:`convex_hull_3d`), fine for control points.
"""

from itertools import combinations

import numpy as np

from course._validation import as_points

__all__ = ["convex_hull", "convex_hull_3d"]


def _cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def convex_hull(points):
    """Indices of the 2-D convex hull's vertices, counter-clockwise (Andrew's monotone chain).

    Parameters
    ----------
    points : array_like, shape (N, 2)

    Returns
    -------
    numpy.ndarray of int
        Indices into ``points`` of the hull's corners in counter-clockwise order, starting
        at the lowest-x (then lowest-y) point. Points on an edge (collinear) are not
        corners. One index for coincident points, two for collinear ones.

    Raises
    ------
    ValueError, TypeError
        If ``points`` is not an ``(N, 2)`` array of finite numbers with N >= 1.

    Notes
    -----
    Sort the points by x (then y); walk left to right keeping the lower chain, right to
    left keeping the upper chain, dropping the last kept point while it does not make a
    left (counter-clockwise) turn. O(N log N). The 7.4.2 (d) property: a Bézier curve
    lies inside the hull of its control points.
    """
    points = as_points(points, "points", dims=(2,))
    order = np.lexsort((points[:, 1], points[:, 0]))
    unique = [order[0]]
    for index in order[1:]:  # drop duplicates, which would make zero-length edges
        if not np.array_equal(points[index], points[unique[-1]]):
            unique.append(index)
    if len(unique) <= 2:
        return np.array(unique, dtype=int)
    tolerance = 1e-12 * max(float(np.ptp(points, axis=0).max()), 1.0) ** 2

    def chain(indices):
        kept = []
        for index in indices:
            while len(kept) >= 2 and _cross(points[kept[-2]], points[kept[-1]],
                                            points[index]) <= tolerance:
                kept.pop()
            kept.append(index)
        return kept

    lower = chain(unique)
    upper = chain(unique[::-1])
    return np.array(lower[:-1] + upper[:-1], dtype=int)


#: Points beyond which the brute-force 3-D hull would be slow (it tries every triple).
_HULL3D_MAX_POINTS = 80


def convex_hull_3d(points):
    """Faces of the 3-D convex hull of a few points, each a list of point indices.

    Parameters
    ----------
    points : array_like, shape (N, 3)
        At most 80 points (control points, not point clouds).

    Returns
    -------
    list of numpy.ndarray of int
        Each face's corners in order around the face. Coplanar points on one face give
        one polygon. When all points are coplanar the single face is the 2-D hull.

    Raises
    ------
    ValueError, TypeError
        If ``points`` is not ``(N, 3)`` finite numbers, or N > 80.

    Notes
    -----
    Brute force, O(N^4) but vectorised: a plane through three points carries a face of
    the hull when every point lies on one side of it. The points on that plane are then
    ordered by the 2-D monotone chain of :func:`convex_hull` in the plane's coordinates.
    """
    points = as_points(points, "points", dims=(3,))
    if len(points) > _HULL3D_MAX_POINTS:
        raise ValueError(f"points must be at most {_HULL3D_MAX_POINTS} points for the 3-D hull "
                         f"(it is meant for control points); got {len(points)}")
    centre = points.mean(axis=0)
    spread = float(np.ptp(points, axis=0).max()) or 1.0
    local = (points - centre) / spread
    tolerance = 1e-9
    if len(points) < 3:
        return [np.arange(len(points))]
    triples = np.array(list(combinations(range(len(points)), 3)))
    a, b, c = local[triples[:, 0]], local[triples[:, 1]], local[triples[:, 2]]
    normals = np.cross(b - a, c - a)
    lengths = np.linalg.norm(normals, axis=1)
    good = lengths > 1e-12
    if not np.any(good):  # all points on one line: the hull is the segment between its ends
        far = np.argmax(np.linalg.norm(local - local[0], axis=1))
        along = np.argsort(local @ (local[far] - local[0]))
        return [np.array([along[0], along[-1]])]
    triples, a, normals = triples[good], a[good], normals[good] / lengths[good, None]
    # Signed distance of every point from every candidate plane, shape (triples, N).
    distances = np.einsum("tk,tnk->tn", normals, local[None, :, :] - a[:, None, :])
    on_one_side = np.all(distances <= tolerance, axis=1) | np.all(distances >= -tolerance, axis=1)
    faces, seen = [], set()
    for t in np.flatnonzero(on_one_side):
        members = tuple(np.flatnonzero(np.abs(distances[t]) <= tolerance))
        if members in seen:
            continue
        seen.add(members)
        normal = normals[t]
        u = local[triples[t, 1]] - local[triples[t, 0]]
        u /= np.linalg.norm(u)
        v = np.cross(normal, u)
        plane = np.column_stack([local[list(members)] @ u, local[list(members)] @ v])
        order = convex_hull(plane)
        faces.append(np.asarray(members)[order])
    return faces
