"""Bézier surfaces (eq. 7.15) in 3-D with their control nets (7.4.3)."""

from dataclasses import dataclass, field

import numpy as np

from course.plotting.axes import (add_collection3d_fixed, axes_for, is_3d, add_legend, plot_points, fit_3d_box,
                                  set_line_points)
from course.plotting.curves import as_samples
from course.plotting.describe import describe, surface_words
from course.plotting.styles import line_style, style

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
    grid = getattr(surface, "control_grid", None)
    if grid is None:
        grid = getattr(surface, "control_points", None)
    grid = np.asarray(grid, dtype=float)
    if grid.ndim != 3 or grid.shape[2] != 3:
        raise ValueError(f"surface must have a 3-D control grid of shape (m+1, n+1, 3) to be "
                         f"drawn in space; got shape {grid.shape}")
    return grid


def _net_segments(grid):
    return [row for row in grid] + [grid[:, j] for j in range(grid.shape[1])]


def plot_surface(surface, ax=None, control_net=True, samples=(30, 30), legend=True,
                 **surface_kwargs):
    """Draw a Bézier surface (eq. 7.15) in 3-D with its control net.

    Parameters
    ----------
    surface : BezierSurface
        A surface with ``mesh(nu, nv)`` and ``control_grid`` of shape (m+1, n+1, 3).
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
        If ``surface`` has no ``mesh`` method, or ``ax`` is not an Axes.
    ValueError
        If ``ax`` is a 2-D axes, ``samples`` are not two integers >= 2, or the surface is
        planar (dim 2).

    Notes
    -----
    Each curve of constant γ on the patch is a Bézier curve in λ whose control points are
    themselves moving along Bézier curves in γ; the net shows these control points, and
    the patch lies in their convex hull, like a curve (7.4.3).
    """
    if not hasattr(surface, "mesh"):
        raise TypeError(f"surface must be a BezierSurface (with a mesh method); got "
                        f"{type(surface).__name__}")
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
