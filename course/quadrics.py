"""Beyond the chapter: surfaces of revolution and the exact quadrics as NURBS surfaces.

Lesson 00's modelling step names quadric surfaces; a polynomial patch can only approximate
a sphere, but a rational one draws it exactly. Turning a NURBS profile curve about an axis
gives a NURBS surface: every control point Q_j of the profile sweeps the exact circle of
:func:`course.nurbs.circle` (9 points, weights 1 and √2/2), so

.. math::

    P_{i,j} = O_j + c_{i,x}\\, X_j + c_{i,y}\\, (a \\times X_j), \\qquad
    w_{i,j} = \\omega_i\\, w_j,

where O_j is the foot of Q_j on the axis (direction a), X_j = Q_j - O_j, and (c_i, ω_i)
are the points and weights of the unit circle (*The NURBS Book*, algorithm A8.1).

Conventions: u runs around the axis (a full turn on [0, 1], counter-clockwise seen from
the tip of a), v along the profile. The sphere, cylinder and torus have the z axis as
their axis, and their normals P_u × P_v point outwards.
"""

import numpy as np

from course._validation import as_float_array, as_positive_number, check_finite
from course.bspline_surface import NURBSSurface
from course.nurbs import NURBSCurve, arc, circle

_AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def _check_point(value, name):
    point = check_finite(as_float_array(value, name), name)
    if point.shape != (3,):
        raise ValueError(f"{name} must be one point in 3-D, shape (3,); got shape {point.shape}")
    return point


def _check_axis(axis):
    """Return ``(origin, unit direction)`` of an axis given by name or as (point, direction)."""
    if isinstance(axis, str):
        if axis not in _AXES:
            raise ValueError(f"axis must be 'x', 'y', 'z' or a pair (point, direction); got "
                             f"{axis!r}")
        return np.zeros(3), np.array(_AXES[axis])
    try:
        point, direction = axis
    except (TypeError, ValueError):
        raise TypeError(f"axis must be 'x', 'y', 'z' or a pair (point, direction) of 3-D "
                        f"vectors; got {axis!r}") from None
    point = _check_point(point, "axis point")
    direction = _check_point(direction, "axis direction")
    length = np.linalg.norm(direction)
    if length == 0:
        raise ValueError("axis direction must not be the zero vector")
    return point, direction / length


def revolve(profile_curve, axis="z"):
    """The surface swept by a NURBS profile turning a full turn about an axis.

    Parameters
    ----------
    profile_curve : course.nurbs.NURBSCurve
        The profile. A 3-D profile is used as it is; a 2-D one is read as (distance from
        the axis, height along it) in a half-plane bounded by the axis; for the z axis
        through the origin that is the xz plane, (x, y) becoming (x, 0, y).
    axis : {"x", "y", "z"} or (point, direction), default "z"
        The axis of revolution: a coordinate axis through the origin, or any line.

    Returns
    -------
    NURBSSurface
        Order (3, profile order) on [0, 1] x the profile's domain; u goes around the axis,
        v along the profile. Every circle of constant v is exact (to rounding).

    Raises
    ------
    TypeError
        If the profile is not a NURBS curve (make a B-spline one with unit weights:
        ``NURBSCurve(points, np.ones(n + 1), order, knots)``), or the axis is malformed.
    ValueError
        For a zero axis direction or malformed points.

    Examples
    --------
    A segment parallel to the z axis sweeps a cylinder of radius 2:

    >>> import numpy as np
    >>> from course.nurbs import NURBSCurve
    >>> wall = revolve(NURBSCurve([[2, 0, 0], [2, 0, 1]], [1, 1], order=2))
    >>> points = wall(np.linspace(0, 1, 50), np.linspace(0, 1, 5), grid=True)
    >>> bool(np.allclose(np.hypot(points[..., 0], points[..., 1]), 2))
    True
    """
    if not isinstance(profile_curve, NURBSCurve):
        raise TypeError(f"profile_curve must be a course.nurbs.NURBSCurve (a B-spline profile "
                        f"is a NURBS curve with unit weights); got "
                        f"{type(profile_curve).__name__}")
    origin, direction = _check_axis(axis)
    profile = np.asarray(profile_curve.control_points)
    if profile_curve.dim == 2:
        side = np.array([1.0, 0.0, 0.0]) if abs(direction[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        side -= side.dot(direction) * direction
        side /= np.linalg.norm(side)
        profile = origin + profile[:, :1] * side + profile[:, 1:] * direction
    unit = circle([0.0, 0.0], 1.0)
    corners = np.asarray(unit.control_points)  # (9, 2)
    height = (profile - origin) @ direction
    feet = origin + height[:, None] * direction  # O_j
    radial = profile - feet  # X_j
    turned = np.cross(direction, radial)  # a x X_j
    grid = (feet[None] + corners[:, :1, None] * radial[None]
            + corners[:, 1:, None] * turned[None])
    weights = np.outer(unit.weights, profile_curve.weights)
    return NURBSSurface(grid, weights, unit.order, profile_curve.order, unit.knots,
                        profile_curve.knots)


def _in_xz(center, profile):
    """Lift a 2-D profile (distance from the z axis, height) into 3-D about ``center``."""
    points = np.asarray(profile.control_points)
    lifted = np.column_stack([points[:, 0], np.zeros(len(points)), points[:, 1]])
    return NURBSCurve(center + lifted, profile.weights, profile.order, profile.knots)


def sphere(center, radius):
    """The exact sphere |P - center| = radius, as a NURBS surface of order (3, 3).

    Parameters
    ----------
    center : array_like, shape (3,)
    radius : float
        Positive.

    Returns
    -------
    NURBSSurface
        The half circle from the south pole to the north pole (:func:`course.nurbs.arc`,
        two quarter arcs) turned about the vertical axis through ``center``: a 9 x 5
        grid on [0, 1] x [0, 1]. The rows v = 0 and v = 1 are the poles (a whole edge of
        the parameter square is one point there).

    Examples
    --------
    >>> import numpy as np
    >>> ball = sphere([1, 2, 3], 2.0)
    >>> points = ball(np.linspace(0, 1, 30), np.linspace(0, 1, 30), grid=True)
    >>> bool(np.allclose(np.linalg.norm(points - [1, 2, 3], axis=-1), 2.0))
    True
    """
    center = _check_point(center, "center")
    radius = as_positive_number(radius, "radius", "the radius")
    meridian = arc([0.0, 0.0], radius, -np.pi / 2, np.pi / 2)
    return revolve(_in_xz(center, meridian), (center, (0.0, 0.0, 1.0)))


def cylinder(center, radius, height):
    """The exact cylinder x² + y² = radius² (about ``center``) of the given height.

    Parameters
    ----------
    center : array_like, shape (3,)
        The middle of the axis segment: z runs over center_z ± height/2.
    radius, height : float
        Positive.

    Returns
    -------
    NURBSSurface
        Order (3, 2): a vertical segment turned about the z axis through ``center``.
    """
    center = _check_point(center, "center")
    radius = as_positive_number(radius, "radius", "the radius")
    height = as_positive_number(height, "height", "the height")
    wall = NURBSCurve([[radius, -height / 2], [radius, height / 2]], [1.0, 1.0], order=2)
    return revolve(_in_xz(center, wall), (center, (0.0, 0.0, 1.0)))


def torus(center, major_radius, minor_radius):
    """The exact ring torus (√(x² + y²) - R)² + z² = r², as a NURBS surface of order (3, 3).

    Parameters
    ----------
    center : array_like, shape (3,)
    major_radius : float
        R, from the axis to the centre of the tube.
    minor_radius : float
        r, the radius of the tube; 0 < r < R (a ring torus, which does not cross itself).

    Returns
    -------
    NURBSSurface
        The circle of radius r about (R, 0) in the xz plane (:func:`course.nurbs.circle`)
        turned about the z axis through ``center``: a 9 x 9 grid on [0, 1] x [0, 1].
    """
    center = _check_point(center, "center")
    major = as_positive_number(major_radius, "major_radius", "a radius")
    minor = as_positive_number(minor_radius, "minor_radius", "a radius")
    if not minor < major:
        raise ValueError(f"minor_radius must be less than major_radius for a ring torus "
                         f"(0 < r < R); got r = {minor:g}, R = {major:g}")
    tube = circle([major, 0.0], minor)
    return revolve(_in_xz(center, tube), (center, (0.0, 0.0, 1.0)))
