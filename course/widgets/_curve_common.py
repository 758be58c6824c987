"""Shared pieces of the curve explorers: the example points and the selection ring."""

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
        ring = style("point", markerfacecolor="none", markersize=17, markeredgewidth=2.0,
                     markeredgecolor="black", zorder=7, label=None)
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
    """Shared steps: the selection ring follows the selected point."""

    def _sync_sliders(self):
        super()._sync_sliders()
        selection = getattr(self, "_selection", None)
        if selection is not None:
            selection.update()
