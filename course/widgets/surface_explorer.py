"""Move one control point of any surface with a control grid; the shading and normals follow.

The explorer works for every :class:`course.surface.Surface` built from a control grid (a
Bézier patch, eq. 7.15; a B-spline or NURBS surface): it never asks which kind it holds.
A moved surface is made by the surface's own class, from the moved grid and the surface's
other constructor arguments read back from the attributes of the same name (orders,
knots, weights), so a NURBS surface keeps its weights and a B-spline surface its knots.
"""

import inspect

import numpy as np

from course._validation import as_float_array
from course.widgets._base import Explorer, GridPointSliders

__all__ = ["SurfaceExplorer", "rebuild_surface", "surface_explorer"]


def rebuild_surface(surface, grid):
    """The same kind of surface as ``surface`` on the control grid ``grid``.

    The first parameter of the surface's constructor is its control grid; every other
    parameter is read from the surface's attribute of that name (``order_u``, ``knots_v``,
    ``weights``, ...), or left at its default when the surface has no such attribute.

    Parameters
    ----------
    surface : course.surface.Surface
        A surface with a control grid.
    grid : array_like, shape (m+1, n+1, dim)
        The new control points P_{i,j}, the same shape as ``surface.control_points``.

    Raises
    ------
    ValueError
        If ``grid`` has another shape than the surface's control grid.
    TypeError
        If the surface's constructor needs an argument the surface does not hold.
    """
    grid = as_float_array(grid, "grid")
    shape = np.shape(surface.control_points)
    if grid.shape != shape:
        raise ValueError(f"grid must have the shape of the surface's control grid {shape}; "
                         f"got {grid.shape}")
    parameters = list(inspect.signature(type(surface)).parameters.values())
    kwargs = {}
    for parameter in parameters[1:]:
        if hasattr(surface, parameter.name):
            kwargs[parameter.name] = getattr(surface, parameter.name)
        elif parameter.default is inspect.Parameter.empty:
            raise TypeError(f"cannot rebuild a {type(surface).__name__} with a moved control "
                            f"point: it holds no {parameter.name!r} to pass back")
    return type(surface)(grid, **kwargs)


def _net_segments(grid):
    """The control net: every row P_{i,0..n} and every column P_{0..m,j} as a polyline."""
    return list(grid) + [grid[:, j] for j in range(grid.shape[1])]


class SurfaceExplorer(GridPointSliders, Explorer):
    """A surface shaded by Lambert's law, its unit normals and its control net; move one P_{i,j}.

    Attributes
    ----------
    surface : course.surface.Surface
        The surface as it is now (rebuilt by :func:`rebuild_surface` on every move).
    grid : numpy.ndarray, shape (m+1, n+1, 3)
        The control points P_{i,j} as the explorer holds them.
    row, col : ipywidgets.IntSlider
        i and j of the selected control point (arrow keys move them once focused).
    x, y, z : ipywidgets.FloatSlider
        The selected point's coordinates.
    artists : namespace
        ``shaded`` (the Poly3DCollection of :func:`course.plotting.plot_shaded_surface`),
        ``normals`` (the arrows of :func:`course.plotting.plot_normals`), ``net``,
        ``points`` and ``selected`` (the chosen point).
    u, v : numpy.ndarray
        The parameter values the shaded surface is drawn at: its vertices are
        ``surface(u, v, grid=True)``.
    readout : ipywidgets.HTML
        The figure in words (for a screen reader, and for a student checking a number): the
        selected point, the unit normal at the middle of the domain, the range of the
        Lambert brightness.
    """

    title = "Move one control point P_{i,j}: the shading and the unit normals follow"

    def __init__(self, surface, samples=(30, 30), normal_samples=(6, 6), normal_length=None,
                 backend=None):
        from mpl_toolkits.mplot3d.art3d import Line3DCollection

        from course.plotting import style
        from course.plotting._shared import add_collection3d_fixed, as_samples, plot_points
        from course.plotting.styles import line_style
        from course.surface import Surface

        if not isinstance(surface, Surface):
            raise TypeError(f"surface must be a course.surface.Surface with a control grid "
                            f"(a BezierSurface, BSplineSurface, NURBSSurface); got "
                            f"{type(surface).__name__}")
        grid = surface.control_points
        if grid is None or np.ndim(grid) != 3 or np.shape(grid)[2] != 3:
            raise ValueError(f"surface must have a 3-D control grid of shape (m+1, n+1, 3) to "
                             f"move its points; got {None if grid is None else np.shape(grid)}")
        try:
            nu, nv = samples
            mu, mv = normal_samples
        except (TypeError, ValueError):
            raise ValueError(f"samples and normal_samples must be pairs of integers (nu, nv); "
                             f"got {samples!r} and {normal_samples!r}") from None
        self.samples = (as_samples(nu), as_samples(nv))
        self.normal_samples = (as_samples(mu), as_samples(mv))
        super().__init__(figsize=(7.0, 5.8), backend=backend)
        self.surface = surface
        self.grid = np.array(grid, dtype=float)
        self.ax = self.figure.add_subplot(projection="3d")
        (u0, u1), (v0, v1) = surface.domain
        self.u = np.linspace(u0, u1, self.samples[0])
        self.v = np.linspace(v0, v1, self.samples[1])
        flat = np.vstack([self.grid.reshape(-1, 3),
                          surface(self.u, self.v, grid=True).reshape(-1, 3)])
        lo, hi = flat.min(axis=0), flat.max(axis=0)
        # One arrow length for good: arrows that rescale with every move would hide the
        # change of direction the student is looking for.
        self.normal_length = (0.1 * float(np.linalg.norm(hi - lo)) if normal_length is None
                              else float(normal_length))
        self._box = np.stack([lo, hi])
        self.artists.net = Line3DCollection(_net_segments(self.grid), label="control net",
                                            **style("control_net"))
        add_collection3d_fixed(self.ax, self.artists.net)
        self.artists.points = plot_points(self.ax, self.grid.reshape(-1, 3), **line_style(
            "control_points", markersize=6, label=r"control points $P_{i,j}$"))
        self.artists.selected = plot_points(self.ax, self.grid[0, 0][None],
                                            **style("selection", label=None))
        self.artists.shaded = self.artists.normals = None
        self._draw_surface()
        self.ax.view_init(28, -58)
        m, n = self.grid.shape[0] - 1, self.grid.shape[1] - 1
        import ipywidgets as widgets

        self.row = widgets.IntSlider(value=0, min=0, max=m, description="i of P_ij")
        self.col = widgets.IntSlider(value=0, min=0, max=n, description="j of P_ij")
        reach = np.stack([lo - np.maximum(0.5 * (hi - lo), 0.5),
                          hi + np.maximum(0.5 * (hi - lo), 0.5)])
        self.x, self.y, self.z = (
            widgets.FloatSlider(value=float(self.grid[0, 0, k]), min=float(reach[0, k]),
                                max=float(reach[1, k]),
                                step=float((reach[1, k] - reach[0, k]) / 300),
                                description=f"{name} of P_ij", readout_format=".3g")
            for k, name in enumerate("xyz"))
        for slider in (self.row, self.col):
            self._observe(slider, lambda change: self._on_select())
        for k, slider in enumerate((self.x, self.y, self.z)):
            self._observe(slider, lambda change, k=k: self._on_coordinate(k, change["new"]))
        self.readout = widgets.HTML(value="")
        self._describe()
        self.controls = [self.row, self.col, self.x, self.y, self.z, self.readout]
        self._finish()

    def _draw_surface(self):
        """Draw the shading and the normals of ``self.surface`` anew, the view kept."""
        from course.plotting import plot_normals, plot_shaded_surface
        from course.plotting._shared import fit_3d_box

        for name in ("shaded", "normals"):
            artist = getattr(self.artists, name)
            if artist is not None:
                artist.remove()
        self.artists.shaded = plot_shaded_surface(self.surface, ax=self.ax, samples=self.samples,
                                                  two_sided=True)
        self.artists.normals = plot_normals(self.surface, ax=self.ax, samples=self.normal_samples,
                                            length=self.normal_length)
        # plot_shaded_surface fits the box to the surface alone; the view holds the net too
        # and only grows, so that it does not jump while a point moves.
        points = np.vstack([self.grid.reshape(-1, 3),
                            self.surface(self.u, self.v, grid=True).reshape(-1, 3)])
        self._box = np.stack([np.minimum(self._box[0], points.min(axis=0)),
                              np.maximum(self._box[1], points.max(axis=0))])
        fit_3d_box(self.ax, *self._box)

    def _describe(self):
        """Say in words what the figure shows (the readout under the sliders)."""
        from course.plotting.surfaces import LIGHT, lambert

        if not hasattr(self, "readout"):
            return
        i, j = self.row.value, self.col.value
        (u0, u1), (v0, v1) = self.surface.domain
        middle = self.surface.normal(0.5 * (u0 + u1), 0.5 * (v0 + v1))
        normals = self.surface.normal(self.u, self.v, grid=True)
        normals = np.nan_to_num(normals)
        # both sides lit, as drawn (plot_shaded_surface's two_sided)
        shade = lambert(normals * np.sign(normals @ np.asarray(LIGHT) + 1e-300)[..., None])
        point = ", ".join(f"{c:.3g}" for c in self.grid[i, j])
        self.readout.value = (
            f"Shaded surface, {self.grid.shape[0]} x {self.grid.shape[1]} control points, "
            f"{np.prod(self.normal_samples)} unit normals drawn. Selected P_{{{i},{j}}} = "
            f"({point}). Unit normal at the middle of the domain: "
            f"({', '.join(f'{c:.3f}' for c in middle)}). Lambert brightness from "
            f"{shade.min():.2f} to {shade.max():.2f}.")

    def _check_index(self, i, j):
        m, n = self.grid.shape[0] - 1, self.grid.shape[1] - 1
        for name, value, top in (("i", i, m), ("j", j, n)):
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
                raise TypeError(f"{name} must be a whole number, the index of P_ij; got {value!r}")
            if not 0 <= value <= top:
                raise ValueError(f"{name} must be between 0 and {top} (the control grid is "
                                 f"{m + 1} x {n + 1}); got {value}")
        return int(i), int(j)

    def state(self):
        """The explorer's state as plain data: the control grid P_{i,j}, shape (m+1, n+1, 3)."""
        return {"explorer": "surface", "grid": self.grid.tolist(),
                "selected": [int(self.row.value), int(self.col.value)]}

    def load_state(self, state):
        """Set the control grid (and the selection) from :meth:`state`'s plain data."""
        grid = as_float_array(state["grid"], "state['grid']")
        surface = rebuild_surface(self.surface, grid)
        self.grid, self.surface = np.array(grid, dtype=float), surface
        i, j = self._check_index(*state.get("selected", (0, 0)))
        with self.muted():
            self.row.value, self.col.value = i, j
        self._update()
        self._sync_sliders()
        self.redraw()

    def move_point(self, i, j, coordinates, redraw=True):
        """Move P_{i,j} to ``coordinates`` (x, y, z); the shading and normals are redrawn.

        Raises
        ------
        TypeError, ValueError
            If ``i`` or ``j`` is not an index of the control grid, or ``coordinates`` are
            not three finite numbers.
        """
        i, j = self._check_index(i, j)
        point = as_float_array(coordinates, "coordinates").reshape(-1)
        if point.shape != (3,) or not np.all(np.isfinite(point)):
            raise ValueError(f"coordinates must be three finite numbers (x, y, z); got "
                             f"{np.asarray(coordinates).tolist()}")
        grid = self.grid.copy()
        grid[i, j] = point
        self.surface = rebuild_surface(self.surface, grid)
        self.grid = grid
        self._update()
        if (i, j) == (self.row.value, self.col.value):
            self._sync_sliders()
        if redraw:
            self.redraw()

    def _update(self):
        from course.plotting import set_line_points

        self._draw_surface()
        self._describe()
        self.artists.net.set_segments(_net_segments(self.grid))
        set_line_points(self.artists.points, self.grid.reshape(-1, 3))
        set_line_points(self.artists.selected, self.grid[self.row.value, self.col.value][None])

    def _on_select(self):
        from course.plotting import set_line_points

        self._sync_sliders()
        set_line_points(self.artists.selected, self.grid[self.row.value, self.col.value][None])
        self._describe()
        self.redraw()


def surface_explorer(surface=None, samples=(30, 30), normal_samples=(6, 6), normal_length=None,
                     backend=None):
    """Explore a surface with a control grid: move P_{i,j}, watch the shading and normals.

    Parameters
    ----------
    surface : course.surface.Surface, optional
        A Bézier, B-spline or NURBS surface in 3-D; default the bicubic Bézier hill of
        :func:`course.widgets.surface.example_grid`.
    samples : (int, int)
        The shaded mesh's numbers of u and v values.
    normal_samples : (int, int)
        Where normals are drawn.
    normal_length : float, optional
        The arrows' length; a tenth of the first picture's extent when None.
    backend : str, optional

    Returns
    -------
    SurfaceExplorer
        ``explorer.row.value, explorer.col.value = 2, 2`` then ``explorer.z.value = 3``
        lifts P_{2,2}; for a B-spline surface only the spans within reach of that point
        change their shading.
    """
    if surface is None:
        from course.bezier_surface import BezierSurface
        from course.widgets.surface import example_grid

        surface = BezierSurface(example_grid("hill"))
    return SurfaceExplorer(surface, samples=samples, normal_samples=normal_samples,
                           normal_length=normal_length, backend=backend)
