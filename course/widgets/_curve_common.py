"""Shared pieces of the curve explorers: the example points and the selection ring."""

import numpy as np

from course._validation import as_points
from course.widgets._base import PointsExplorer


def _editable(points, default, min_points=2):
    points = default if points is None else points
    return as_points(points, "points", min_points=min_points).copy()

def _axes(figure, dim, slot=111):
    kwargs = {"projection": "3d"} if dim == 3 else {}
    return figure.add_subplot(slot, **kwargs)

class _Selection:
    """A ring around the selected control point, on one or more axes."""

    def __init__(self, explorer, axes):
        from course.plotting import style

        self.explorer = explorer
        ring = style("selection", label=None)
        self.lines = []
        for ax in axes:
            point = explorer.points[explorer.index.value]
            args = [[value] for value in point] if getattr(ax, "name", "") == "3d" \
                else [[point[0]], [point[1]]]
            self.lines.append(ax.plot(*args, **ring)[0])

    def update(self):
        from course.plotting import set_line_points

        point = self.explorer.points[self.explorer.index.value][None, :]
        for line in self.lines:
            set_line_points(line, point if hasattr(line, "set_data_3d") else point[:, :2])

class _CurveExplorer(PointsExplorer):
    """Shared steps: the selection ring follows the selected point; tight views.

    The geometry axes hug the points and the curve with an 8 % margin (not the whole range
    the sliders can reach), grow only when a point is moved out of view, and the figure's
    height follows the data's aspect, so the curve fills the picture.
    """

    def _sync_sliders(self):
        super()._sync_sliders()
        selection = getattr(self, "_selection", None)
        if selection is not None:
            selection.update()
        self._keep_in_view()

    def _fix_limits(self, ax):
        self._view_axes = getattr(self, "_view_axes", []) + [ax]
        self._fit_view(ax, grow_only=False)

    def _keep_in_view(self):
        for ax in getattr(self, "_view_axes", []):
            self._fit_view(ax, grow_only=True)

    def _view_points(self, ax):
        """Everything the view must hold: the control points and the lines drawn."""
        from course.plotting import line_points

        handles = getattr(self, "_handles", None)  # e.g. the Hermite tangents' tips
        parts = [self.points] + ([handles()] if handles is not None else [])
        for line in ax.lines:
            if line.get_visible() and len(line.get_xdata()) > 1:
                parts.append(line_points(line))
        dim = self.points.shape[1] if getattr(ax, "name", "") == "3d" else 2
        return np.vstack([np.asarray(p, dtype=float)[:, :dim] for p in parts])

    def _fit_view(self, ax, grow_only):
        from course.plotting._shared import MARGIN, fit_3d_box

        points = self._view_points(ax)
        lo, hi = points.min(axis=0), points.max(axis=0)
        if getattr(ax, "name", "") == "3d":
            if grow_only:
                shown = np.array([ax.get_xlim3d(), ax.get_ylim3d(), ax.get_zlim3d()])
                if np.all(lo >= shown[:, 0]) and np.all(hi <= shown[:, 1]):
                    return
            fit_3d_box(ax, lo, hi)
            return
        extent = np.maximum(hi - lo, 1e-9)
        pad = MARGIN * extent.max()  # one margin in data units: equal aspect
        if grow_only:
            (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
            if lo[0] >= x0 and hi[0] <= x1 and lo[1] >= y0 and hi[1] <= y1:
                return
            lo = np.minimum(lo - pad, [x0, y0])
            hi = np.maximum(hi + pad, [x1, y1])
            ax.set_xlim(lo[0], hi[0])
            ax.set_ylim(lo[1], hi[1])
            return
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)

    def _finish(self):
        from course.plotting import fit_figure_height

        fit_figure_height(self.figure, min_height=3.0)
        super()._finish()
