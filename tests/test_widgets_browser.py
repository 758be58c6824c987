"""The browser-drawn explorers' model in Python: matrices, traits, state.

What the browser draws is ``M @ P`` with the matrices these models send; here the matrices
are checked against the curve itself (built from the explorer's points and setting), so a
wrong matrix, setting or point order fails. Tolerances: each entry of M P is a sum of n+1
products, within ``(n+1) ε Σ_i |M_ji| |P_i|`` of exact, and the curve's own evaluation in
the power form on a span adds ``ε Σ_p |c_p| |s|^p`` (``tests/test_linear_maps.py``).
"""

import json

import numpy as np
import pytest

from course.bezier import BezierCurve
from course.plotting.styles import OKABE_ITO, ROLE_STYLES, THEME
from course.widgets.browser import (
    ESM,
    CurveExplorer,
    bezier_explorer,
    bspline_explorer,
    catmull_rom_explorer,
    hermite_explorer,
    join_explorer,
    natural_spline_explorer,
    nurbs_explorer,
    svg_theme,
)
from tests.test_linear_maps import power_bound

EPS = np.finfo(float).eps
FACTORIES = [bezier_explorer, bspline_explorer, nurbs_explorer, hermite_explorer,
             catmull_rom_explorer, natural_spline_explorer, join_explorer]


@pytest.mark.parametrize("factory", FACTORIES, ids=lambda f: f.__name__)
def test_every_setting_draws_its_curve(factory):
    explorer = factory(comb=True)
    rng = np.random.default_rng(3)
    explorer.points = (np.array(explorer.points) + rng.uniform(-0.5, 0.5,
                                                               (len(explorer.points), 2)))
    for name in explorer.setting_names:
        explorer.setting = name
        points = np.array(explorer.points)
        curve = explorer.curve()
        terms = len(points) + curve.degree + 1
        for nu in (0, 1, 2):
            m = explorer.matrix(nu)
            expected = curve(explorer.lam, nu)
            tolerance = 8 * terms * EPS * (np.abs(m) @ np.abs(points)
                                           + power_bound(curve, explorer.lam, nu))
            assert np.all(np.abs(m @ points - expected) <= tolerance), (name, nu)


def test_bezier_levels_are_de_casteljau():
    explorer = bezier_explorer()
    points = np.array(explorer.points)
    levels = explorer.settings[explorer.setting]["levels"]
    assert len(levels) == len(explorer.lam_values)
    for index in (0, 10, 37, 50):
        lam = explorer.lam_values[index]
        point, expected = BezierCurve(points).de_casteljau(lam)
        for matrix, level in zip(levels[index], expected, strict=True):
            np.testing.assert_allclose(np.array(matrix) @ points, level, rtol=0,
                                       atol=8 * len(points) * EPS * np.abs(points).max())
        np.testing.assert_allclose(np.array(levels[index][-1]) @ points, [point], rtol=0,
                                   atol=8 * len(points) * EPS * np.abs(points).max())


def test_a_bspline_setting_has_its_own_matrix_and_domain():
    explorer = bspline_explorer()
    assert explorer.setting == "order d = 4, open-uniform knots"
    open_m = explorer.matrix()
    explorer.setting = "order d = 4, uniform knots"
    assert explorer.lam[0] > 0.0  # a uniform knot vector's domain starts at λ_{d-1}
    assert not np.allclose(explorer.matrix(), open_m)
    assert explorer.state()["setting"] == "order d = 4, uniform knots"


def test_points_are_plain_lists_and_checked():
    explorer = natural_spline_explorer()
    explorer.points = np.arange(10.0).reshape(5, 2)
    assert explorer.points == [[0.0, 1.0], [2.0, 3.0], [4.0, 5.0], [6.0, 7.0], [8.0, 9.0]]
    assert all(type(v) is float for row in explorer.points for v in row)
    with pytest.raises(ValueError, match="keep their number"):
        explorer.points = [[0, 0], [1, 1]]
    with pytest.raises(ValueError, match="finite"):
        explorer.points = [[0, 0], [1, np.nan], [2, 0], [3, 1], [4, 0]]
    with pytest.raises(ValueError, match="rows"):
        explorer.points = [[0, 0, 0]] * 5
    with pytest.raises(ValueError, match="setting must be one of"):
        explorer.setting = "order 9"


def test_state_is_plain_data():
    explorer = bezier_explorer()
    explorer.points = [[0, 0], [1, 1], [2, 3], [3, 1], [4, 0]]
    explorer.cursor = 0.2
    state = explorer.state()
    assert json.loads(json.dumps(state)) == state
    assert state == {"kind": "bezier", "setting": "Bézier",
                     "points": [[0.0, 0.0], [1.0, 1.0], [2.0, 3.0], [3.0, 1.0], [4.0, 0.0]],
                     "lam": 0.2}


def test_hermite_handles_are_a_third_of_the_tangent():
    tangents = np.array([[3.0, 0.0], [0.0, 3.0]])
    explorer = hermite_explorer(points=[[0, 0], [2, 1]], tangents=tangents)
    assert explorer.labels == ["P0", "P1", "P0 + DP0/3", "P1 + DP1/3"]
    assert explorer.segments == [[0, 2], [1, 3]]
    np.testing.assert_allclose(explorer.points[2:], [[1.0, 0.0], [2.0, 2.0]])
    np.testing.assert_allclose(explorer.curve().tangents, tangents, rtol=0, atol=4 * EPS * 3)
    assert explorer.point_roles == ["control_points"] * 2 + ["tangent_handle"] * 2


def test_nurbs_weights_pull_the_curve():
    explorer = nurbs_explorer(index=2)
    target = np.array(explorer.points[2])
    distances = []
    for name in explorer.setting_names:  # w2 = 0.25, 0.5, 1, 2, 4
        explorer.setting = name
        distances.append(np.min(np.linalg.norm(explorer.path() - target, axis=1)))
    assert all(a > b for a, b in zip(distances, distances[1:], strict=False))


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="index must name a control point"):
        nurbs_explorer(index=9)
    with pytest.raises(ValueError, match="planar"):
        bezier_explorer(points=[[0, 0, 0], [1, 1, 1]])
    with pytest.raises(TypeError, match="points must be numbers"):
        bezier_explorer(points=[["a", "b"], ["c", "d"]])
    with pytest.raises(ValueError, match="at least one setting"):
        CurveExplorer({}, [[0, 0], [1, 1]], title="t", description="d")


def test_the_view_holds_the_points_and_every_curve():
    explorer = bspline_explorer()
    x0, x1, y0, y1 = explorer.view
    for name in explorer.setting_names:
        explorer.setting = name
        xy = np.vstack([explorer.path(), explorer.points])
        assert np.all((xy[:, 0] > x0) & (xy[:, 0] < x1) & (xy[:, 1] > y0) & (xy[:, 1] < y1))
    assert 0 < explorer.step <= (x1 - x0) / 20


def test_theme_comes_from_the_shared_file():
    theme = svg_theme()
    assert theme["roles"]["curve"]["color"] == THEME["okabe_ito"]["blue"] == OKABE_ITO["blue"]
    assert theme["roles"]["control_points"]["color"] == ROLE_STYLES["control_points"]["color"]
    assert theme["roles"]["curve"]["width"] == pytest.approx(
        ROLE_STYLES["curve"]["linewidth"] * 96 / 72)
    assert theme["level_colors"] == THEME["level_colors"]
    assert theme["roles"]["control_graph"]["dash"] == [5, 3]


def test_the_module_is_shipped_and_keyboard_ready():
    # one module: the shared handles.js first, then explorer.js, which alone exports
    source = ESM
    assert source.count("export default") == 1
    assert source.index("function attachHandles(") < source.index("function build(")
    for needle in ('tabindex: 0', 'role: "button"', '"aria-label"', "ArrowLeft", "shiftKey",
                   "SYNC_MS = 100"):
        assert needle in source, needle


def test_each_module_is_the_shared_handles_then_its_own_text():
    from course.widgets.browser.canonical import ESM as CUBIC_ESM
    from course.widgets.browser.esm import HERE, module_source

    shared = (HERE / "handles.js").read_text(encoding="utf-8")
    assert "export" not in shared  # the explorer's own module alone exports
    for source, own in ((ESM, "explorer.js"), (CUBIC_ESM, "canonical.js")):
        assert source.startswith(shared)
        assert source.endswith((HERE / own).read_text(encoding="utf-8"))
    for name in ("handles.js", "missing.js", "esm.py"):
        with pytest.raises(ValueError, match="not an explorer's module"):
            module_source(name)


def test_the_book_embeds_the_module_and_every_setting():
    import re

    from course.book.frames import embedded_explorer

    explorer = bspline_explorer()
    page = embedded_explorer(explorer)
    state = json.loads(re.search(r'<script type="application/json" id="[^"]+">(.*?)</script>',
                                 page, re.S).group(1))
    assert state["points"] == explorer.points
    assert state["settings"] == explorer.settings  # every order's matrix, exactly
    assert state["setting"] == explorer.setting
    assert page.count("</script>") == 2  # nothing in the data or module closes a script
    module = re.search(r'<script type="module">(.*)</script>', page, re.S).group(1)
    assert "new Blob" in module and "http" not in module.replace("http://www.w3.org", "")


def test_the_join_explorer_reports_the_class_from_the_kernel():
    explorer = join_explorer()
    assert explorer.status.startswith("The join at P3 = Q0 is C0")
    points = np.array(explorer.points)
    points[4] = 2 * points[3] - points[2]  # Q1 - Q0 = P3 - P2: the first derivatives agree
    explorer.points = points
    assert explorer.status.startswith("The join at P3 = Q0 is C1")
    with pytest.raises(ValueError, match="7 plane points"):
        join_explorer(points=np.zeros((8, 2)))


def test_the_book_hook_shows_a_browser_explorer_whole(monkeypatch, tmp_path):
    import types

    import IPython.display

    from course.book import frames, site
    from course.book.pages import WIDGET_VIEW

    shown = []
    monkeypatch.setattr(IPython.display, "display", lambda value, raw=False: shown.append(value))
    hooks = []
    shell = types.SimpleNamespace(events=types.SimpleNamespace(
        register=lambda event, hook: hooks.append((event, hook))))
    frames.install(shell)
    [(event, after)] = hooks
    assert event == "post_run_cell"
    explorer = natural_spline_explorer()
    after(types.SimpleNamespace(result=explorer, info=types.SimpleNamespace(raw_cell="")))
    [output] = shown
    payload = output[frames.MIME]
    assert payload["explorer"] == "CurveExplorer" and payload["title"] == explorer.title
    assert 'class="course-embedded-explorer"' in payload["html"]
    # the site keeps the explorer's markup and drops the live widget view beside it
    notebook = {"cells": [{"cell_type": "code", "source": "natural_spline_explorer()",
                           "outputs": [{"output_type": "display_data",
                                        "data": {WIDGET_VIEW: {"model_id": "x"},
                                                 "text/plain": "CurveExplorer(...)"}},
                                       {"output_type": "display_data", "data": output}]}]}
    assert site.staticize(notebook, "page", tmp_path, "page.ipynb") == 1
    [kept] = notebook["cells"][0]["outputs"]
    assert kept["data"] == {"text/html": payload["html"]}
