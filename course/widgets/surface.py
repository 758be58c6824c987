"""The Bézier surface explorer (7.4.3): a patch, its control net, one point raised or lowered."""

import numpy as np

from course._validation import as_float_array
from course.widgets._base import Explorer, GridPointSliders

__all__ = ["BezierSurfaceExplorer", "bezier_surface_explorer", "example_grid"]

#: 4/3 tan(π/8): the cubic Bézier quarter circle through (1, 0) and (0, 1) with these inner
#: control points stays within 0.03 % of the unit circle.
KAPPA = 4.0 / 3.0 * np.tan(np.pi / 8.0)


def example_grid(name="hill"):
    """A ready-made 4 x 4 control grid, shape (4, 4, 3).

    Parameters
    ----------
    name : {"hill", "vase"}
        ``"hill"``: a bicubic height field over [0, 3]²; ``"vase"``: a quarter of a vase, a
        surface of revolution: the rows are a cubic profile (radius r_i, height z_i), the
        columns the quarter circle of :data:`KAPPA`, so P_{i,j} = (r_i c_j, r_i s_j, z_i),
        the construction behind the body of the Utah teapot.
    """
    if name == "hill":
        u, v = np.meshgrid(np.linspace(0.0, 3.0, 4), np.linspace(0.0, 3.0, 4), indexing="ij")
        heights = np.array([[0.0, 0.5, 0.5, 0.0], [0.5, 2.5, 1.5, 0.5],
                            [0.5, 1.0, 2.5, 0.5], [0.0, 0.5, 0.5, 0.0]])
        return np.stack([u, v, heights], axis=-1)
    if name == "vase":
        radius = np.array([1.0, 2.0, 0.6, 1.1])
        height = np.array([0.0, 1.0, 2.2, 3.0])
        quarter = np.array([[1.0, 0.0], [1.0, KAPPA], [KAPPA, 1.0], [0.0, 1.0]])
        return np.stack([radius[:, None] * quarter[None, :, 0],
                         radius[:, None] * quarter[None, :, 1],
                         np.broadcast_to(height[:, None], (4, 4))], axis=-1)
    raise ValueError(f"name must be 'hill' or 'vase'; got {name!r}")


class BezierSurfaceExplorer(GridPointSliders, Explorer):
    """A Bézier surface P(λ, γ) (eq. 7.15) with its control net; move one P_{i,j}.

    Attributes
    ----------
    surface : BezierSurface
    grid : numpy.ndarray, shape (m+1, n+1, 3)
        The control points P_{i,j} as the explorer holds them.
    row, col : ipywidgets.IntSlider
        i and j of the selected control point.
    x, y, z : ipywidgets.FloatSlider
        Its coordinates; ``z`` raises or lowers it.
    artists : namespace
        ``surface`` (SurfaceArtists: ``surface``, ``net``, ``points``, ``mesh``) and
        ``selected`` (the chosen point).
    """

    title = "7.4.3 Bézier surface: raise or lower one control point P_{i,j}"

    def __init__(self, grid=None, example="hill", samples=(24, 24), backend=None):
        import ipywidgets as widgets

        from course.bezier_surface import BezierSurface
        from course.plotting import plot_surface, style
        from course.plotting._shared import fit_3d_box

        super().__init__(figsize=(7.0, 5.8), backend=backend)
        ready_made = grid is None
        grid = example_grid(example) if ready_made else as_float_array(grid, "grid")
        self.surface = BezierSurface(grid)
        self.grid = np.array(self.surface.control_grid, dtype=float)
        if self.grid.shape[2] != 3:
            raise ValueError(f"grid must hold 3-D control points, shape (m+1, n+1, 3); got "
                             f"{self.grid.shape}")
        self.ax = self.figure.add_subplot(projection="3d")
        self.artists.surface = plot_surface(self.surface, ax=self.ax, samples=samples)
        self.artists.selected = self.ax.plot(*[[v] for v in self.grid[0, 0]],
                                             **style("point", label=None))[0]
        # The hill is seen from its front corner, the quarter vase from outside its wall.
        self.ax.view_init(*((18, 40) if example == "vase" and ready_made else (28, -58)))
        m, n = self.grid.shape[0] - 1, self.grid.shape[1] - 1
        self.row = widgets.IntSlider(value=0, min=0, max=m, description="i")
        self.col = widgets.IntSlider(value=0, min=0, max=n, description="j")
        lo, hi = self.grid.reshape(-1, 3).min(axis=0), self.grid.reshape(-1, 3).max(axis=0)
        pad = np.maximum(0.5 * (hi - lo), 0.5)
        self.x, self.y, self.z = (
            widgets.FloatSlider(value=float(self.grid[0, 0, k]), min=float(lo[k] - pad[k]),
                                max=float(hi[k] + pad[k]),
                                step=float((hi[k] - lo[k] + 2 * pad[k]) / 300),
                                description=f"{name} of P_ij", readout_format=".3g")
            for k, name in enumerate("xyz"))
        fit_3d_box(self.ax, lo, hi)  # hug the net (8 %), a box in its proportions
        for slider in (self.row, self.col):
            self._observe(slider, lambda change: self._on_select())
        for k, slider in enumerate((self.x, self.y, self.z)):
            self._observe(slider, lambda change, k=k: self._on_coordinate(k, change["new"]))
        self.controls = [self.row, self.col, self.x, self.y, self.z]
        self._finish()

    def state(self):
        """The explorer's state as plain data: the control grid P_{i,j}, shape (m+1, n+1, 3)."""
        return {"explorer": "bezier-surface", "grid": self.grid.tolist()}

    def move_point(self, i, j, coordinates, redraw=True):
        """Move P_{i,j} to ``coordinates`` (x, y, z); the patch is redrawn around it."""
        from course.bezier_surface import BezierSurface
        from course.plotting import set_line_points

        grid = self.grid.copy()
        grid[i, j] = np.asarray(coordinates, dtype=float)
        surface = BezierSurface(grid)
        self.grid, self.surface = grid, surface
        self.artists.surface.update(surface)
        set_line_points(self.artists.selected, self.grid[self.row.value, self.col.value][None])
        if (i, j) == (self.row.value, self.col.value):
            self._sync_sliders()
        if redraw:
            self.redraw()

    def _on_select(self):
        from course.plotting import set_line_points

        self._sync_sliders()
        set_line_points(self.artists.selected, self.grid[self.row.value, self.col.value][None])
        self.redraw()


def bezier_surface_explorer(grid=None, example="hill", samples=(24, 24), backend=None):
    """Explore 7.4.3: a tensor-product Bézier patch and its control net.

    Parameters
    ----------
    grid : array_like, shape (m+1, n+1, 3), optional
        The control points P_{i,j}; default :func:`example_grid` ``(example)``.
    example : {"hill", "vase"}
    samples : (int, int)
        Mesh resolution in λ and γ.
    backend : str, optional

    Returns
    -------
    BezierSurfaceExplorer
        ``explorer.row.value, explorer.col.value = 1, 1`` then ``explorer.z.value = 3``
        lifts P_{1,1}; the patch follows but, like a curve, only touches its corner points.
    """
    return BezierSurfaceExplorer(grid, example=example, samples=samples, backend=backend)
