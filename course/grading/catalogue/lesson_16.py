"""Graded tries of lesson ``16-surfaces-bspline-nurbs`` (beyond the chapter: after 7.4.3, 7.5).

The student writes a point of a B-spline surface from two rounds of curve evaluation, the
unit normal from the two partial derivatives, and Lambert's brightness from the normal.
The references are :mod:`course.bspline_surface` and :mod:`course.plotting.surfaces`.
"""

import numpy as np

from course.grading.items import Notebook, case

NOTEBOOK = Notebook("16-surfaces-bspline-nurbs", kind="lesson")

LIBRARY = ["course.bspline_surface:BSplineSurface", "course.bspline_surface:NURBSSurface",
           "course.bezier:BezierSurface", "course.bezier_surface:BezierSurface",
           "course.plotting:lambert", "course.plotting.surfaces:lambert"]


def _hill():
    x, y = np.meshgrid(np.linspace(0, 4, 5), np.linspace(0, 3, 4), indexing="ij")
    heights = np.array([[0.0, 0.4, 0.4, 0.0], [0.4, 1.6, 1.2, 0.3], [0.5, 1.1, 2.2, 0.4],
                        [0.3, 0.8, 1.0, 0.3], [0.0, 0.3, 0.4, 0.0]])
    return np.stack([x, y, heights], axis=-1)


def _surface_point(points, order_u, order_v, u, v):
    from course.bspline_surface import BSplineSurface

    return BSplineSurface(np.asarray(points, float), order_u, order_v)(u, v)


def _point_cases(rng):
    hill = _hill()
    cases = [case(hill, 3, 3, 1.5, 1.0), case(hill, 3, 3, 0.0, 0.0),
             case(hill, 3, 3, 3.0, 2.0),                      # the far corner
             case(hill, 4, 2, 0.5, 2.5), case(hill[:3, :3], 3, 3, 0.25, 0.75)]
    cases.append(case(rng.uniform(-2, 2, (5, 6, 3)), 4, 3, float(rng.uniform(0, 2)),
                      float(rng.uniform(0, 4))))
    return cases


NOTEBOOK.function(
    "lesson14-surface-point", 3, name="surface_point",
    reference=_surface_point, cases=_point_cases, forbidden=LIBRARY,
    hints=[
        "Row i of the grid, points[i], is a B-spline curve in v: evaluate every row at v",
        ("Those m+1 points are the control points of a curve in u (order_u, clamped "
         "knots): evaluate it at u"),
    ],
)


def _normal(p_u, p_v):
    cross = np.cross(np.asarray(p_u, float), np.asarray(p_v, float))
    return cross / np.linalg.norm(cross)


def _normal_cases(rng):
    cases = [case([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),             # the z axis
             case([0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),             # order matters: -z
             case([2.0, 0.0, 1.0], [0.0, 3.0, 0.5]),
             case([1e-3, 0.0, 0.0], [0.0, 1e-3, 1e-3])]          # short tangents
    cases.append(case(rng.standard_normal(3), rng.standard_normal(3)))
    return cases


NOTEBOOK.function(
    "lesson14-normal", 2, name="unit_normal",
    reference=_normal, cases=_normal_cases, forbidden=LIBRARY,
    hint="N = (P_u x P_v) / |P_u x P_v|: np.cross, then divide by the length",
)


def _brightness(normal, light):
    light = np.asarray(light, float)
    return max(0.0, float(np.dot(normal, light / np.linalg.norm(light))))


def _brightness_cases(rng):
    up = [0.0, 0.0, 1.0]
    cases = [case(up, [0.0, 0.0, 5.0]),                          # facing the light: 1
             case(up, [1.0, 0.0, 1.0]),                          # 45 degrees
             case(up, [1.0, 0.0, 0.0]),                          # edge-on: 0
             case(up, [0.0, 0.0, -2.0])]                         # turned away: 0, not -1
    normal = rng.standard_normal(3)
    cases.append(case(normal / np.linalg.norm(normal), rng.standard_normal(3)))
    return cases


NOTEBOOK.function(
    "lesson14-lambert", 2, name="brightness",
    reference=_brightness, cases=_brightness_cases, forbidden=LIBRARY,
    hint="Lambert: the cosine of the angle between N and the direction to the light, "
         "N . L / |L|, and 0 when that is negative (the light is behind the surface)",
)


#: Model answers, out of sight in the lesson: ``check(id, answer, show_answer=True)``
#: prints one after a pass or after three failed tries (course.grading.feedback).
MODEL_ANSWERS = {
    "lesson14-surface-point": """\
from course.bspline import BSplineCurve

def surface_point(points, order_u, order_v, u, v):
    points = np.asarray(points, dtype=float)
    rows = [BSplineCurve(row, order=order_v)(v) for row in points]
    return BSplineCurve(np.array(rows), order=order_u)(u)
""",
    "lesson14-normal": """\
def unit_normal(p_u, p_v):
    cross = np.cross(p_u, p_v)
    return cross / np.linalg.norm(cross)

# Swapping the arguments turns the normal round: the cross product changes sign.
""",
    "lesson14-lambert": """\
def brightness(normal, light):
    light = np.asarray(light, dtype=float)
    return max(0.0, float(np.dot(normal, light / np.linalg.norm(light))))

# Turned away, the cosine is negative; the brightness is 0 (no light reaches that side),
# never negative.
""",
}

for _item in NOTEBOOK.items:
    _item.model_answer = MODEL_ANSWERS.get(_item.id)
