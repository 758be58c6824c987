"""Surfaces in 3-D with their control nets (7.4.3), shading by their normals, and normals.

Everything here goes through :class:`course.surface.Surface`: ``surface.mesh`` for the
points, ``surface.control_points`` for the net and ``surface.normal`` for the shading, so a
Bézier patch (eq. 7.15), a B-spline or NURBS surface and an exact sphere draw the same way.
"""

from dataclasses import dataclass, field

import numpy as np

from course.plotting._shared import (
    add_collection3d_fixed,
    add_legend,
    as_samples,
    axes_for,
    fit_3d_box,
    is_3d,
    plot_points,
    set_line_points,
)
from course.plotting.describe import describe, surface_words
from course.plotting.styles import OKABE_ITO, line_style, style
from course.surface import Surface


def _surface_mesh(surface, samples):
    mesh = surface.mesh(*samples)
    if isinstance(mesh, np.ndarray) and mesh.ndim == 3 and mesh.shape[-1] == 3:
        X, Y, Z = (mesh[..., k] for k in range(3))
    else:
        X, Y, Z = (np.asarray(part, dtype=float) for part in mesh)
    return X, Y, Z


@dataclass
class SurfaceArtists:
    """What :func:`plot_surface` drew.

    Attributes
    ----------
    surface : Poly3DCollection
        The shaded patch.
    net : Line3DCollection or None
        The control net: the rows and columns of the control grid joined.
    points : Line3D or None
        The control points P_{i,j}.
    mesh : tuple of numpy.ndarray
        ``(X, Y, Z)`` as drawn, from ``surface.mesh``.
    ax : Axes3D
    """

    surface: object
    net: object
    points: object
    mesh: tuple
    ax: object
    samples: tuple = (30, 30)
    surface_kwargs: dict = field(default_factory=dict)

    def update(self, surface):
        """Redraw for a changed surface: the patch is rebuilt, the net lines moved.

        matplotlib cannot move the vertices of a shaded surface in place, so the patch is
        replaced (on the same axes, keeping the view); everything else is updated.
        """
        self.mesh = _surface_mesh(surface, self.samples)
        self.surface.remove()
        self.surface = self.ax.plot_surface(*self.mesh, **self.surface_kwargs)
        grid = _control_grid(surface)
        if self.net is not None:
            self.net.set_segments(_net_segments(grid))
        if self.points is not None:
            set_line_points(self.points, grid.reshape(-1, 3))
        return self


def _control_grid(surface):
    grid = np.asarray(surface.control_points, dtype=float)
    if grid.ndim != 3 or grid.shape[2] != 3:
        raise ValueError(f"surface must have a 3-D control grid of shape (m+1, n+1, 3) to be "
                         f"drawn in space; got shape {grid.shape}")
    return grid


def _check_surface(surface):
    if not isinstance(surface, Surface):
        raise TypeError(f"surface must be a course.surface.Surface (a BezierSurface, "
                        f"BSplineSurface, NURBSSurface, ...); got {type(surface).__name__}")


def _net_segments(grid):
    return [row for row in grid] + [grid[:, j] for j in range(grid.shape[1])]


def plot_surface(surface, ax=None, control_net=True, samples=(30, 30), legend=True,
                 **surface_kwargs):
    """Draw a surface (a Bézier patch, eq. 7.15, or any other) in 3-D with its control net.

    Parameters
    ----------
    surface : course.surface.Surface
        A surface in 3-D with a control grid of shape (m+1, n+1, 3).
    ax : Axes3D, optional
        A 3-D axes; a new figure when None.
    control_net : bool
        Draw the control points P_{i,j} and the net joining them along rows and columns.
    samples : (int, int)
        Numbers of λ and γ values of the mesh.
    legend : bool
        Add a legend for the net.
    **surface_kwargs
        Overrides of the ``surface`` role's style (for ``Axes3D.plot_surface``).

    Returns
    -------
    SurfaceArtists
        ``.surface``, ``.net``, ``.points``, ``.mesh``; ``update(surface)``.

    Raises
    ------
    TypeError
        If ``surface`` is not a :class:`course.surface.Surface`, or ``ax`` is not an Axes.
    ValueError
        If ``ax`` is a 2-D axes, ``samples`` are not two integers >= 2, or the surface is
        planar (dim 2).

    Notes
    -----
    Each curve of constant γ on the patch is a Bézier curve in λ whose control points are
    themselves moving along Bézier curves in γ; the net shows these control points, and
    the patch lies in their convex hull, like a curve (7.4.3).
    """
    _check_surface(surface)
    try:
        nu, nv = samples
    except (TypeError, ValueError):
        raise ValueError(f"samples must be two integers (nu, nv); got {samples!r}") from None
    samples = (as_samples(nu), as_samples(nv))
    grid = _control_grid(surface)
    ax = axes_for(ax, 3)
    if not is_3d(ax):
        raise ValueError("ax must be a 3-D axes for a surface (projection='3d')")
    kwargs = style("surface")
    kwargs.update(surface_kwargs)
    kwargs.setdefault("rstride", 1)
    kwargs.setdefault("cstride", 1)
    mesh = _surface_mesh(surface, samples)
    patch = ax.plot_surface(*mesh, **kwargs)
    net = markers = None
    if control_net:
        from mpl_toolkits.mplot3d.art3d import Line3DCollection

        net = Line3DCollection(_net_segments(grid), label="control net",
                               **style("control_net"))
        add_collection3d_fixed(ax, net)  # the surface sets the limits
        markers = plot_points(ax, grid.reshape(-1, 3), **line_style(
            "control_points", markersize=6, label=r"control points $P_{i,j}$"))
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    ax.set_zlabel("$z$")
    everything = np.vstack([grid.reshape(-1, 3)] + [np.column_stack([m.ravel() for m in mesh])])
    fit_3d_box(ax, everything.min(axis=0), everything.max(axis=0))
    if legend and control_net:
        add_legend(ax)
    describe(ax, surface_words(surface, control_net), key=("surface", id(ax)))
    return SurfaceArtists(surface=patch, net=net, points=markers, mesh=mesh, ax=ax,
                          samples=samples, surface_kwargs=kwargs)


#: The light of :func:`plot_shaded_surface`: from the front right, above (towards it).
LIGHT = (1.0, -1.0, 2.0)


def lambert(normals, light=LIGHT, ambient=0.2):
    """Lambert's law: brightness ``ambient + (1 - ambient) max(0, N · L)`` per unit normal.

    Parameters
    ----------
    normals : array_like, shape (..., 3)
        Unit normals N.
    light : array_like, shape (3,)
        The direction towards the light (normalised here).
    ambient : float
        The brightness of a surface turned away from the light, in [0, 1].

    Returns
    -------
    numpy.ndarray, shape (...)
        In [ambient, 1]: a surface facing the light is brightest, one edge-on or turned
        away gets only the ambient part.
    """
    light = np.asarray(light, dtype=float)
    light = light / np.linalg.norm(light)
    facing = np.clip(np.asarray(normals, dtype=float) @ light, 0.0, 1.0)
    return ambient + (1.0 - ambient) * facing


def plot_shaded_surface(surface, ax=None, samples=(40, 40), light=LIGHT, ambient=0.2,
                        color=OKABE_ITO["sky_blue"], two_sided=False):
    """Draw a surface shaded by Lambert's law from its own normals.

    Parameters
    ----------
    surface : course.surface.Surface
        A surface in 3-D.
    ax : Axes3D, optional
        A 3-D axes; a new figure when None.
    samples : (int, int)
        Numbers of u and v values.
    light : array_like, shape (3,)
        The direction towards the light.
    ambient : float
        The brightness of faces turned away from the light.
    color : color
        The surface's colour at full light.
    two_sided : bool
        Light both sides alike (``|N · L|``), for an open patch seen from below.

    Returns
    -------
    Poly3DCollection
        The patch; its face colours are ``color`` times :func:`lambert` of the normal.

    Notes
    -----
    The shading is the last step of lesson 00's rendering chain: each small piece of the
    surface is as bright as the cosine of the angle between its normal and the light
    (Lambert), so the picture needs the normal (P_u × P_v)/|P_u × P_v| everywhere.
    """
    from matplotlib.colors import to_rgb

    _check_surface(surface)
    nu, nv = (as_samples(n) for n in samples)
    ax = axes_for(ax, 3)
    if not is_3d(ax):
        raise ValueError("ax must be a 3-D axes for a surface (projection='3d')")
    (u0, u1), (v0, v1) = surface.domain
    u, v = np.linspace(u0, u1, nu), np.linspace(v0, v1, nv)
    points = surface(u, v, grid=True)
    normals = surface.normal(u, v, grid=True)
    if two_sided:
        toward = np.asarray(light, dtype=float)
        normals = normals * np.sign(normals @ toward + 1e-300)[..., None]
    brightness = lambert(np.nan_to_num(normals), light, ambient)
    colors = np.concatenate([brightness[..., None] * np.array(to_rgb(color)),
                             np.ones(brightness.shape + (1,))], axis=-1)
    patch = ax.plot_surface(points[..., 0], points[..., 1], points[..., 2],
                            facecolors=colors, rstride=1, cstride=1, shade=False,
                            linewidth=0, antialiased=False)
    flat = points.reshape(-1, 3)
    fit_3d_box(ax, flat.min(axis=0), flat.max(axis=0))
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    ax.set_zlabel("$z$")
    describe(ax, surface_words(surface, False, "shaded by Lambert's law from its normals"))
    return patch


def plot_normals(surface, ax=None, samples=(7, 7), length=None):
    """Draw unit normals as arrows from points on a grid of the surface.

    Parameters
    ----------
    surface : course.surface.Surface
        A surface in 3-D.
    ax : Axes3D, optional
    samples : (int, int)
        Numbers of u and v values where a normal is drawn.
    length : float, optional
        The arrows' length; a tenth of the surface's extent when None.

    Returns
    -------
    Line3DCollection
        The arrows (``Axes3D.quiver``).
    """
    _check_surface(surface)
    nu, nv = (as_samples(n) for n in samples)
    ax = axes_for(ax, 3)
    if not is_3d(ax):
        raise ValueError("ax must be a 3-D axes for normals (projection='3d')")
    (u0, u1), (v0, v1) = surface.domain
    u, v = np.linspace(u0, u1, nu), np.linspace(v0, v1, nv)
    points = surface(u, v, grid=True).reshape(-1, 3)
    normals = surface.normal(u, v, grid=True).reshape(-1, 3)
    if length is None:
        length = 0.1 * float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
    arrows = ax.quiver(*points.T, *normals.T, length=length, color=OKABE_ITO["vermillion"],
                       linewidth=1.0, arrow_length_ratio=0.25, label="unit normals")
    describe(ax, f"{nu * nv} unit normals drawn as arrows on a {nu} × {nv} grid of the surface")
    return arrows
