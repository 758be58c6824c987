"""The verdict on one item (:class:`Result`), shared by ``check``, the grader and its reports.

It holds no reference to items or catalogues, so every part of the grading layer can
import it.
"""

from dataclasses import dataclass

__all__ = ["Result", "format_points"]


def format_points(value):
    """A number of points as the reports write it: ``2``, ``1.5``, ``0.67``."""
    value = float(value)
    return str(int(value)) if value.is_integer() else f"{value:g}"


@dataclass
class Result:
    """The verdict on one item: what ``check`` prints and what the grader records.

    Attributes
    ----------
    item_id : str
    points : float
        Points earned.
    max_points : float
    status : str
        ``passed``, ``failed``, ``not-attempted``, ``missing``, ``timeout``,
        ``library``, ``manual`` (needs an instructor), ``error``.
    message : str
        The hint (empty when passed).
    criteria : list of dict, optional
        A written answer marked by its rubric: one ``{"criterion", "points",
        "max_points"}`` per criterion, in the rubric's order.
    """

    item_id: str
    points: float
    max_points: float
    status: str
    message: str = ""
    criteria: list = None

    @property
    def passed(self):
        return self.status == "passed"

    @property
    def score(self):
        """``"n/m"`` with the points written as the report writes them."""
        return f"{format_points(self.points)}/{format_points(self.max_points)}"

    @property
    def line(self):
        """The one line ``check`` prints.

        ``✔ id: n/n points``; ``✘ id: hint``; with partial credit
        ``✘ id: k/n points; hint``.
        """
        if self.passed:
            return f"✔ {self.item_id}: {self.score} points"
        if self.points:
            return f"✘ {self.item_id}: {self.score} points; {self.message}"
        return f"✘ {self.item_id}: {self.message}"

    def criterion_lines(self):
        """One ``"criterion  k/n"`` text per rubric criterion that was marked."""
        return [f"{c['criterion']}  {format_points(c['points'])}/"
                f"{format_points(c['max_points'])}" for c in self.criteria or ()]

    def as_dict(self):
        data = {"item": self.item_id, "points": self.points, "max_points": self.max_points,
                "status": self.status, "feedback": self.message}
        if self.criteria is not None:
            data["criteria"] = [dict(c) for c in self.criteria]
        return data

    @classmethod
    def from_dict(cls, data):
        """The inverse of :meth:`as_dict`."""
        return cls(data["item"], data["points"], data["max_points"], data["status"],
                   data["feedback"], data.get("criteria"))

    def _ipython_display_(self):
        # ``check`` has already printed the line; showing the object again would repeat it.
        pass
