"""Checks and scales shared by the geometry modules (course.geometry, continuity, intersections)."""

import numpy as np

from course.curve import Curve


def check_curve(curve, name="curve"):
    """Return ``curve`` if it is a :class:`course.curve.Curve`, else raise a clear TypeError.

    The one test the course makes of what it was given as a curve: every kind of the
    chapter and beyond, and any subclass of ``Curve`` written later, has the interface
    (``curve(lam, nu)``, ``domain``, ``breaks``, ``dim``), and that is all anyone needs.
    """
    if not isinstance(curve, Curve):
        raise TypeError(f"{name} must be a course curve (a course.curve.Curve: natural, "
                        f"Hermite, Bézier, B-spline, NURBS or any subclass of Curve); got "
                        f"{type(curve).__name__}")
    return curve


def curve_size(curve):
    """The diagonal of the curve's bounding box (of its control points where it has them).

    It sets the scale for "zero" and for tolerances, so that they do not depend on units.
    """
    points = curve.control_points
    if points is None or len(points) < 2:
        breaks = curve.breaks
        lam = np.linspace(breaks[:-1], breaks[1:], 9).ravel()
        points = curve(lam)
    size = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
    return size if size > 0 else 1.0


def check_tol(tol):
    if isinstance(tol, bool) or not isinstance(tol, (int, float, np.floating)):
        raise TypeError(f"tol must be a number, got {tol!r}")
    if not 1e-15 <= tol < 1:
        raise ValueError(f"tol must be a relative tolerance with 1e-15 <= tol < 1; got {tol!r}")
    return float(tol)
