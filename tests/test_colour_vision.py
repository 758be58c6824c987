"""The course's colours survive colour blindness, and no role is told by colour alone.

Each role of the figures (the curve, the control points and control graph, every
construction level, the tangent segment, a highlighted span, a faded curve) is simulated
as a viewer with protanopia, deuteranopia or tritanopia sees it (Machado, Oliveira and
Fernandes 2009, severity 1, applied to linear RGB), and every pair must stay at least
10 apart in CIEDE2000 (Sharma, Wu and Dalal 2005): a difference seen at a glance, where 1
is the smallest one can notice side by side.
"""

import itertools

import numpy as np
import pytest
from matplotlib.colors import to_rgb

from course.plotting.styles import LEVEL_COLORS, ROLE_STYLES

#: Machado et al. (2009), table 1, severity 1.0: linear RGB -> linear RGB.
SIMULATIONS = {
    "protanopia": [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216],
                   [-0.003882, -0.048116, 1.051998]],
    "deuteranopia": [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413],
                     [-0.011820, 0.042940, 0.968881]],
    "tritanopia": [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602],
                   [0.004733, 0.691367, 0.303900]],
}
MIN_DIFFERENCE = 10.0


def linear(rgb):
    rgb = np.asarray(rgb, dtype=float)
    return np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)


def gamma(rgb):
    rgb = np.clip(rgb, 0.0, 1.0)
    return np.where(rgb <= 0.0031308, 12.92 * rgb, 1.055 * rgb ** (1 / 2.4) - 0.055)


def lab(rgb):
    """CIELAB (D65) of an sRGB colour."""
    xyz = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722],
                    [0.0193, 0.1192, 0.9505]]) @ linear(rgb)
    t = xyz / np.array([0.95047, 1.0, 1.08883])
    f = np.where(t > 216 / 24389, np.cbrt(t), (24389 / 27 * t + 16) / 116)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


def ciede2000(lab1, lab2):
    """CIEDE2000 colour difference (Sharma, Wu and Dalal 2005, eqs. 1-22)."""
    (l1, a1, b1), (l2, a2, b2) = lab1, lab2
    c_bar = (np.hypot(a1, b1) + np.hypot(a2, b2)) / 2
    g = 0.5 * (1 - np.sqrt(c_bar**7 / (c_bar**7 + 25.0**7)))
    a1p, a2p = (1 + g) * a1, (1 + g) * a2
    c1p, c2p = np.hypot(a1p, b1), np.hypot(a2p, b2)
    h1p = np.degrees(np.arctan2(b1, a1p)) % 360 if c1p else 0.0
    h2p = np.degrees(np.arctan2(b2, a2p)) % 360 if c2p else 0.0
    dl, dc = l2 - l1, c2p - c1p
    dh = 0.0 if c1p * c2p == 0 else (h2p - h1p + 180) % 360 - 180
    dh_big = 2 * np.sqrt(c1p * c2p) * np.sin(np.radians(dh / 2))
    l_bar, cp_bar = (l1 + l2) / 2, (c1p + c2p) / 2
    if c1p * c2p == 0:
        h_bar = h1p + h2p
    elif abs(h1p - h2p) <= 180:
        h_bar = (h1p + h2p) / 2
    else:
        h_bar = (h1p + h2p + (360 if h1p + h2p < 360 else -360)) / 2
    t = (1 - 0.17 * np.cos(np.radians(h_bar - 30)) + 0.24 * np.cos(np.radians(2 * h_bar))
         + 0.32 * np.cos(np.radians(3 * h_bar + 6)) - 0.20 * np.cos(np.radians(4 * h_bar - 63)))
    d_theta = 30 * np.exp(-(((h_bar - 275) / 25) ** 2))
    r_c = 2 * np.sqrt(cp_bar**7 / (cp_bar**7 + 25.0**7))
    s_l = 1 + 0.015 * (l_bar - 50) ** 2 / np.sqrt(20 + (l_bar - 50) ** 2)
    s_c, s_h = 1 + 0.045 * cp_bar, 1 + 0.015 * cp_bar * t
    r_t = -np.sin(np.radians(2 * d_theta)) * r_c
    return float(np.sqrt((dl / s_l) ** 2 + (dc / s_c) ** 2 + (dh_big / s_h) ** 2
                         + r_t * (dc / s_c) * (dh_big / s_h)))


def roles():
    found = {name: ROLE_STYLES[name]["color"] for name in (
        "curve", "control_points", "control_graph", "tangent_segment", "highlight")}
    found["faded curve"] = ROLE_STYLES["faded_curve"]["color"]
    found.update({f"level {r}": color for r, color in enumerate(LEVEL_COLORS, start=1)})
    return found


@pytest.mark.parametrize("lab1, lab2, expected", [
    # Sharma, Wu and Dalal (2005), table 1: pairs 1, 7, 17 and 18 (reported to 4 decimals).
    ((50.0, 2.6772, -79.7751), (50.0, 0.0, -82.7485), 2.0425),
    ((50.0, 0.0, 0.0), (50.0, -1.0, 2.0), 2.3669),
    ((50.0, 2.5, 0.0), (73.0, 25.0, -18.0), 27.1492),
    ((50.0, 2.5, 0.0), (61.0, -5.0, 29.0), 22.8977),
])
def test_ciede2000_matches_the_published_test_data(lab1, lab2, expected):
    assert ciede2000(lab1, lab2) == pytest.approx(expected, abs=5e-5)


def test_the_simulations_keep_grey_grey_and_confuse_what_they_should():
    grey = linear([0.5, 0.5, 0.5])
    for matrix in SIMULATIONS.values():
        np.testing.assert_allclose(np.asarray(matrix) @ grey, grey, atol=1e-3)
    red, green = lab(gamma(np.asarray(SIMULATIONS["deuteranopia"]) @ linear(to_rgb("#D55E00")))), \
        lab(gamma(np.asarray(SIMULATIONS["deuteranopia"]) @ linear(to_rgb("#B8A800"))))
    assert ciede2000(red, green) < MIN_DIFFERENCE  # the old level-4 olive: too close


@pytest.mark.parametrize("vision", ["normal"] + sorted(SIMULATIONS))
def test_every_pair_of_roles_stays_distinguishable(vision):
    matrix = np.eye(3) if vision == "normal" else np.asarray(SIMULATIONS[vision])
    seen = {name: lab(gamma(matrix @ linear(to_rgb(color)))) for name, color in roles().items()}
    close = [(a, b, round(ciede2000(seen[a], seen[b]), 1))
             for a, b in itertools.combinations(seen, 2)
             if ciede2000(seen[a], seen[b]) < MIN_DIFFERENCE]
    assert not close, f"{vision}: roles too close in colour (CIEDE2000 < 10): {close}"


def test_no_line_role_is_told_by_colour_alone():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from course.bezier import BezierCurve
    from course.plotting import plot_de_casteljau, plot_highlight

    points = np.column_stack([np.arange(8.0), np.sin(np.arange(8.0))])
    drawn = plot_de_casteljau(BezierCurve(points), 0.4)  # degree 7: every level colour
    band = plot_highlight(BezierCurve(points), [(0.2, 0.6)], ax=drawn.ax)
    lines = {"curve": drawn.traced, "faded curve": drawn.curve, "control graph": drawn.graph,
             "control points": drawn.points, "highlight": band.bands[0]}
    # levels 1-5 in LEVEL_COLORS, level 6 the tangent segment, level 7 the point P(λ)
    lines.update({f"level {r}": line for r, line in enumerate(drawn.levels, start=1)})
    try:
        shapes = {name: (str(line.get_linestyle()), str(line.get_marker()),
                         round(line.get_linewidth(), 2), round(line.get_markersize(), 1))
                  for name, line in lines.items()}
    finally:
        plt.close(drawn.ax.figure)
    same = [(a, b) for a, b in itertools.combinations(shapes, 2) if shapes[a] == shapes[b]]
    assert not same, f"told apart by colour alone: {same} ({shapes})"
