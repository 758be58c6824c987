"""The browser-drawn explorers in Chromium, served by Voilà (``pages/svg-explorers.ipynb``).

The page computes the curve as M·P itself (``course/widgets/browser/explorer.js``); the
kernel only sent M. These tests drag a point with the mouse and move one with the
keyboard, then read back three things and compare them:

* the browser's own numbers (``el.courseExplorer``: the points and the polyline M·P in full
  float64, not the SVG's rounded path strings);
* M·P computed here from the matrices of the same explorer built in this process;
* what the kernel holds after the drag (the hidden ``course-probe`` widget: each
  explorer's state and ``curve(lam)`` evaluated by the curve itself).

The browser's curve and ``curve(lam)`` must agree to 1e-12 (the issue's bound; both are
sums of a few terms of size ≤ 10, so rounding is about 1e-15). Waits are bounded polls on
elements that stay in the page (the explorer's root, the probe), never fixed sleeps.
"""

import json
import re

import numpy as np
import pytest

from course.widgets.browser import bezier_explorer, bspline_explorer
from tests.browser.conftest import is_blank
from tests.browser.test_explorers_browser import open_voila, wait_until

PAGE = "pages/svg-explorers.ipynb"
LOAD_TIMEOUT_MS = 120_000
AGREEMENT = 1e-12
#: A point's accessible name: its label (P2, Q1, P3 = Q0, a Hermite handle P0 + DP0/3), then
#: its coordinates to two decimals.
NAME = r"[PQ]\d+( \+ DP\d+/3)?( = Q0)? at \(-?\d+\.\d\d, -?\d+\.\d\d\)"


@pytest.fixture(scope="module")
def page(browser, voila_url):
    context, page, console = open_voila(browser, voila_url, PAGE, width=1100, timeout_ms=60_000,
                                        load_timeout_ms=LOAD_TIMEOUT_MS)
    page.locator(".course-svg-explorer").nth(7).wait_for(state="visible")
    page.console = console
    yield page
    context.close()


def explorer(page, title):
    return page.locator(".course-svg-explorer").filter(has_text=title).first


def browser_numbers(root):
    """The browser's points and curve polyline, as NumPy arrays (full precision)."""
    points, curve = root.evaluate("el => [el.courseExplorer.points(), el.courseExplorer.curve()]")
    return np.array(points), np.array(curve).reshape(-1, 2)


def kernel(page):
    return json.loads(page.locator(".course-probe").text_content())


def kernel_has(page, name, points):
    """Wait until the kernel's points of explorer ``name`` are ``points``; its state."""
    def probe():
        state = kernel(page)[name]
        return state if np.array_equal(state["state"]["points"], points) else None
    return wait_until(page, probe, what=f"the kernel to hold the {name} explorer's points")


def test_every_explorer_renders_accessible_points(page, screenshot_dir):
    roots = page.locator(".course-svg-explorer")
    assert roots.count() == 8
    for k in range(8):
        root = roots.nth(k)
        shot = root.screenshot()
        (screenshot_dir / f"svg-explorer-{k}.png").write_bytes(shot)
        assert not is_blank(shot)
        labels = root.locator("circle.course-point").evaluate_all(
            "els => els.map(e => [e.getAttribute('role'), e.getAttribute('tabindex'), "
            "e.getAttribute('aria-label')])")
        assert labels and all(role == "button" and tab == "0" for role, tab, _ in labels)
        points, _ = browser_numbers(root)
        for (_, _, label), (x, y) in zip(labels, points, strict=True):
            assert re.fullmatch(NAME, label), label
            assert label.endswith(f" at ({x:.2f}, {y:.2f})"), label
        assert root.locator("svg desc").text_content().strip()
    page.console.check()


def test_a_drag_moves_the_curve_to_m_times_p(page, screenshot_dir):
    root = explorer(page, "7.4 Bézier")
    root.scroll_into_view_if_needed()
    before_points, before_curve = browser_numbers(root)
    handle = root.locator("circle.course-point").nth(2)
    box = handle.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 60, y + 45, steps=30)
    page.mouse.up()
    points, curve = browser_numbers(root)
    # only P2 moved, by the drag in data units (the SVG's scale: px per data unit)
    moved = np.flatnonzero(np.any(points != before_points, axis=1))
    assert moved.tolist() == [2]
    scale = root.evaluate("el => { const [a] = el.courseExplorer.toScreen(0, 0); "
                          "const [b] = el.courseExplorer.toScreen(1, 0); return b - a; }")
    np.testing.assert_allclose(points[2] - before_points[2], [60 / scale, -45 / scale],
                               atol=1.5 / scale)
    # the curve the browser drew is M P with this process's M, and it moved
    matrix = bezier_explorer().matrix()
    np.testing.assert_allclose(curve, matrix @ points, rtol=0, atol=AGREEMENT)
    assert np.max(np.abs(curve - before_curve)) > 0.1
    path = root.locator("path.course-curve").get_attribute("d")
    first = [float(v) for v in path[1:].split("L")[1].split(",")]
    expected = root.evaluate("(el, p) => el.courseExplorer.toViewBox(p[0], p[1])",
                             curve[1].tolist())
    np.testing.assert_allclose(first, expected, atol=0.006)  # the path rounds to 0.01
    # the kernel got the points at the end of the drag, and its curve(lam) agrees
    state = kernel_has(page, "bezier", points)
    np.testing.assert_allclose(curve, np.array(state["curve"]), rtol=0, atol=AGREEMENT)
    (screenshot_dir / "svg-bezier-dragged.png").write_bytes(root.screenshot())
    page.console.check()


def test_the_keyboard_moves_a_point(page):
    root = explorer(page, "7.3.1 Natural spline")
    handles = root.locator("circle.course-point")
    handles.nth(0).focus()
    page.keyboard.press("Tab")  # the next point in the tab order
    assert handles.nth(1).evaluate("el => el === document.activeElement")
    before, _ = browser_numbers(root)
    for _ in range(3):
        page.keyboard.press("ArrowRight")
    page.keyboard.press("Shift+ArrowUp")
    after, curve = browser_numbers(root)
    delta = after[1] - before[1]
    step = delta[0] / 3
    assert step > 0
    np.testing.assert_allclose(delta, [3 * step, 10 * step], rtol=1e-9)
    label = handles.nth(1).get_attribute("aria-label")
    assert label == f"P1 at ({after[1][0]:.2f}, {after[1][1]:.2f})"
    state = kernel_has(page, "natural", after)
    np.testing.assert_allclose(curve, np.array(state["curve"]), rtol=0, atol=AGREEMENT)
    assert "arrow keys" not in root.locator(".course-svg-readout").text_content()
    page.console.check()


def test_points_set_in_python_move_in_the_page(page):
    root = explorer(page, "7.3.1 Natural spline")
    before = np.array(kernel(page)["natural"]["state"]["points"])
    page.locator(".course-shift button, button.course-shift").first.click()
    expected = before + [0.5, -0.25]
    wait_until(page, lambda: np.allclose(browser_numbers(root)[0], expected, rtol=0,
                                         atol=1e-12), what="the page to move the points")
    points, curve = browser_numbers(root)
    state = kernel_has(page, "natural", points)
    np.testing.assert_allclose(curve, np.array(state["curve"]), rtol=0, atol=AGREEMENT)
    label = root.locator("circle.course-point").nth(0).get_attribute("aria-label")
    assert label == f"P0 at ({points[0][0]:.2f}, {points[0][1]:.2f})"
    page.console.check()


def test_the_order_slider_switches_matrices_in_the_browser(page):
    root = explorer(page, "7.5 B-spline")
    slider = root.locator("input[type=range]")
    slider.focus()
    page.keyboard.press("ArrowRight")  # order 4 -> 5, open-uniform knots
    points, curve = browser_numbers(root)
    model = bspline_explorer()
    model.setting = "order d = 5, open-uniform knots"
    np.testing.assert_allclose(curve, model.matrix() @ points, rtol=0, atol=AGREEMENT)
    assert root.locator(".course-svg-controls").text_content().startswith(
        "order d = 5, open-uniform knots")

    def kernel_setting():
        state = kernel(page)["bspline"]
        return state if state["state"]["setting"] == model.setting else None
    state = wait_until(page, kernel_setting, what="the kernel to switch the setting")
    np.testing.assert_allclose(curve, np.array(state["curve"]), rtol=0, atol=AGREEMENT)
    page.console.check()


# --------------------------------------------------------------------------- the website

@pytest.fixture(scope="module")
def website(browser, tmp_path_factory):
    """A static page with two embedded explorers (the book's markup), served from loopback
    with no kernel anywhere; yields (page, requests that left the site, the models)."""
    from course.book.frames import embedded_explorer
    from tests.browser.conftest import serve

    models = {"bezier": bezier_explorer(), "bspline": bspline_explorer()}
    folder = tmp_path_factory.mktemp("website")
    (folder / "index.html").write_text(
        "<!doctype html>\n<html lang='en'><head><meta charset='utf-8'><title>Explorers</title>"
        "</head><body><main>\n" + "\n".join(embedded_explorer(m) for m in models.values())
        + "\n</main></body></html>", encoding="utf-8")
    with serve(folder) as url:
        context = browser.new_context(viewport={"width": 1000, "height": 1100})
        page = context.new_page()
        page.set_default_timeout(30_000)
        remote, errors = [], []
        page.on("request", lambda request: None if request.url.startswith((url, "blob:", "data:"))
                else remote.append(request.url))
        page.on("pageerror", lambda exc: errors.append(str(exc)))
        page.goto(url + "/index.html", wait_until="load")
        page.locator(".course-svg-explorer").nth(1).wait_for(state="visible")
        yield page, remote, errors, models
        context.close()


def test_the_website_explorer_drags_with_no_kernel(website, screenshot_dir):
    page, remote, errors, models = website
    root = explorer(page, "7.4 Bézier")
    before, _ = browser_numbers(root)
    box = root.locator("circle.course-point").nth(1).bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 50, y - 30, steps=20)
    page.mouse.up()
    points, curve = browser_numbers(root)
    assert np.flatnonzero(np.any(points != before, axis=1)).tolist() == [1]
    np.testing.assert_allclose(curve, models["bezier"].matrix() @ points, rtol=0,
                               atol=AGREEMENT)
    # and the keyboard, and the λ slider of de Casteljau's construction, in the page alone
    handle = root.locator("circle.course-point").nth(3)
    handle.focus()
    page.keyboard.press("ArrowLeft")
    moved, _ = browser_numbers(root)
    assert moved[3][0] < points[3][0] and moved[3][1] == points[3][1]
    lam_point = root.locator("circle.course-lam-point")
    start = lam_point.get_attribute("cx")
    slider = root.locator("input[type=range]")
    slider.focus()
    page.keyboard.press("End")
    assert lam_point.get_attribute("cx") != start
    (screenshot_dir / "website-bezier.png").write_bytes(root.screenshot())
    assert not errors, errors
    assert not remote, f"the page reached beyond the site: {remote}"


def test_the_website_slider_switches_precomputed_matrices(website):
    page, remote, errors, models = website
    root = explorer(page, "7.5 B-spline")
    slider = root.locator("input[type=range]")
    slider.focus()
    page.keyboard.press("End")  # the last setting: order 5, uniform knots
    points, curve = browser_numbers(root)
    model = models["bspline"]
    model.setting = model.setting_names[-1]
    np.testing.assert_allclose(curve, model.matrix() @ points, rtol=0, atol=AGREEMENT)
    np.testing.assert_allclose(curve, model.curve()(model.lam), rtol=0, atol=AGREEMENT)
    assert not errors and not remote


def test_the_kernel_answers_a_drag_with_the_class_of_the_join(page):
    root = explorer(page, "the join of two cubic")
    root.scroll_into_view_if_needed()
    status = root.locator(".course-svg-status")
    assert status.text_content().startswith("The join at P3 = Q0 is C0")
    points, _ = browser_numbers(root)
    target = 2 * points[3] - points[2]  # Q1 - Q0 = P3 - P2: the first derivatives agree
    step = root.evaluate("el => el.courseExplorer.step()")
    assert np.allclose((target - points[4]) / step, np.round((target - points[4]) / step))
    root.locator("circle.course-point").nth(4).focus()
    for axis, (minus, plus) in enumerate((("ArrowLeft", "ArrowRight"), ("ArrowDown", "ArrowUp"))):
        count = int(round((target - points[4])[axis] / step))
        key = plus if count > 0 else minus
        for _ in range(abs(count) // 10):
            page.keyboard.press("Shift+" + key)
        for _ in range(abs(count) % 10):
            page.keyboard.press(key)
    moved, _ = browser_numbers(root)
    np.testing.assert_allclose(moved[4], target, atol=1e-12)
    kernel_has(page, "join", moved)
    wait_until(page, lambda: status.text_content().startswith("The join at P3 = Q0 is C1"),
               what="the kernel's new class of the join")
    page.console.check()


def test_the_frenet_frame_follows_the_slider_and_agrees_with_geometry(page):
    from course.bspline import BSplineCurve
    from course.geometry import curvature

    root = explorer(page, "the Frenet frame")
    root.scroll_into_view_if_needed()
    start = kernel(page)["frame"]["state"]["lam"]
    before = root.evaluate("el => el.courseExplorer.frame()")
    root.locator("input[type=range]").focus()
    for _ in range(7):
        page.keyboard.press("ArrowRight")
    frame = root.evaluate("el => el.courseExplorer.frame()")
    assert frame["point"] != before["point"]
    assert frame["lam"] != start
    state = wait_until(page, lambda: kernel(page)["frame"]["state"]["lam"] == frame["lam"]
                       and kernel(page)["frame"]["state"],
                       what="the kernel to hear of the frame's new λ")
    curve = BSplineCurve(state["points"], order=4)
    lam = state["lam"]
    speed = np.linalg.norm(curve(lam, 1))
    tangent = curve(lam, 1) / speed
    # C, C' and C'' are sums of a few terms of size ≤ 10 (rounding about 1e-15); T and N
    # divide by |C'|, which is of order 1 here
    np.testing.assert_allclose(frame["point"], curve(lam), rtol=0, atol=AGREEMENT)
    np.testing.assert_allclose(frame["tangent"], tangent, rtol=0, atol=AGREEMENT / speed)
    np.testing.assert_allclose(frame["normal"], [-tangent[1], tangent[0]], rtol=0,
                               atol=AGREEMENT / speed)
    assert frame["curvature"] == pytest.approx(float(curvature(curve, lam)), rel=1e-9)
    page.console.check()


# --------------------------------------------------------------------------- the lessons' needs

def drawn_curve(root):
    """The polyline the page drew, from the path's own ``data-curve`` (shortest round-trip
    decimal of each float64, so it is the browser's number exactly)."""
    text = root.locator("path.course-curve").get_attribute("data-curve")
    return np.array([float(v) for v in text.split()]).reshape(-1, 2)


def caption(root):
    return root.locator(".course-svg-caption").text_content()


def test_the_drawn_path_is_the_curve_at_its_parameters(page):
    # Every explorer's path numbers against curve(lam) of the same kind built here from the
    # browser's points: sums of a few terms of size <= 10, so 1e-12 is rounding's bound.
    from course.widgets.browser import EXPLORERS

    names = {"bezier": "bezier_explorer", "bspline": "bspline_explorer",
             "natural": "natural_spline_explorer", "frame": "frame_explorer"}
    for kind, factory in names.items():
        state = kernel(page)[kind]["state"]
        root = page.locator(".course-svg-explorer").nth(list(kernel(page)).index(kind))
        points, _ = browser_numbers(root)
        here = EXPLORERS[factory](points)
        here.setting = state["setting"]
        np.testing.assert_allclose(drawn_curve(root), here.curve()(here.lam), rtol=0,
                                   atol=AGREEMENT, err_msg=kind)


def test_the_caption_describes_the_state_as_python_does(page):
    from course.widgets.browser import bspline_explorer as make

    root = explorer(page, "7.5 B-spline")
    root.locator("circle.course-point").nth(3).focus()
    page.keyboard.press("Shift+ArrowDown")
    points, _ = browser_numbers(root)
    here = make(points)
    here.setting = kernel_has(page, "bspline", points)["state"]["setting"]
    assert caption(root) == here.describe()
    # the caption first says what is drawn, then where the points are
    assert caption(root).startswith("A B-spline curve with 7 control points. Order d and "
                                    f"knots: {here.setting}. P0 at (")
    # the SVG names both its static description and the caption as its description
    ids = root.locator("svg").get_attribute("aria-describedby").split()
    assert root.locator(f"#{ids[1]}").text_content() == caption(root)
    assert root.locator("svg desc").get_attribute("id") == ids[0]


def test_the_frames_caption_names_the_frame_at_its_lam_as_python_does(page):
    from course.widgets.browser import frame_explorer

    root = explorer(page, "Frenet frame")
    points, _ = browser_numbers(root)
    lam = kernel(page)["frame"]["state"]["lam"]
    here = frame_explorer(points)
    here.frame_index = int(np.argmin(np.abs(here.lam - lam)))
    assert caption(root) == here.describe()
    opening = ("A B-spline curve of order 4 with 7 control points; its unit tangent, unit "
               f"normal and osculating circle at λ = {lam:.2f}. P0 at (")
    assert caption(root).startswith(opening), caption(root)


def test_the_focused_point_highlights_the_spans_it_moves(page, screenshot_dir):
    root = explorer(page, "7.5 B-spline")
    root.scroll_into_view_if_needed()
    handle = root.locator("circle.course-point").nth(3)
    handle.focus()
    span = root.locator("path.course-span")
    wait_until(page, lambda: span.get_attribute("d"), what="the highlighted spans")
    # the highlight runs over the samples whose row of M weighs P3: d spans of the curve
    state = kernel(page)["bspline"]["state"]
    points, curve = browser_numbers(root)
    here = bspline_explorer(points)
    here.setting = state["setting"]
    weighed = np.abs(here.matrix()[:, 3]) > 1e-12
    drawn = np.array([[float(v) for v in pair.split(",")]
                      for pair in re.split("[ML]", span.get_attribute("d"))[1:]])
    expected = np.array([root.evaluate("(el, p) => el.courseExplorer.toViewBox(p[0], p[1])",
                                       xy.tolist()) for xy in curve[weighed]])
    np.testing.assert_allclose(drawn, expected, atol=0.006)
    assert 0 < weighed.sum() < len(weighed)
    (screenshot_dir / "svg-bspline-span.png").write_bytes(root.screenshot())
    handle.evaluate("el => el.blur()")
    wait_until(page, lambda: not span.get_attribute("d"), what="the highlight to go")


def test_adding_and_removing_a_point_rebuilds_the_explorer(page):
    root = explorer(page, "7.4 Bézier")
    root.scroll_into_view_if_needed()
    count = root.locator("circle.course-point").count()
    root.locator("button.course-svg-add-point").click()
    wait_until(page, lambda: root.locator("circle.course-point").count() == count + 1,
               what="the page to draw the added point")
    assert f"degree {count}" in root.locator(".course-svg-title").text_content()
    points, curve = browser_numbers(root)
    state = kernel_has(page, "bezier", points)
    np.testing.assert_allclose(curve, np.array(state["curve"]), rtol=0, atol=AGREEMENT)
    np.testing.assert_allclose(curve, bezier_explorer(points).matrix() @ points, rtol=0,
                               atol=AGREEMENT)
    # the new point is a keyboard stop with its name, like every other
    label = root.locator("circle.course-point").nth(count).get_attribute("aria-label")
    assert label.startswith(f"P{count} at (")
    root.locator("circle.course-point").nth(count).focus()
    root.locator("button.course-svg-remove-point").click()
    wait_until(page, lambda: root.locator("circle.course-point").count() == count,
               what="the page to drop the focused point")
    kernel_has(page, "bezier", browser_numbers(root)[0])
    page.console.check()


def test_a_move_from_python_leaves_the_old_curve_as_a_ghost(page):
    root = explorer(page, "7.3.1 Natural spline")
    before = root.locator("path.course-curve").get_attribute("d")
    page.locator("button.course-shift").click()
    wait_until(page, lambda: root.locator("path.course-curve").get_attribute("d") != before,
               what="the natural spline to move")
    assert root.locator("path.course-ghost").get_attribute("d") == before


LESSON = "lessons/04-bezier-curves.ipynb"


def test_the_keyboard_path_in_the_bezier_lesson(browser, voila_url, screenshot_dir):
    # Lesson 04 as a student opens it under Voilà: Tab reaches the points, arrows move one,
    # Shift moves ten steps, and the name, the caption and the path follow.
    context, lesson, _ = open_voila(browser, voila_url, LESSON, width=1100, timeout_ms=60_000,
                                    load_timeout_ms=4 * LOAD_TIMEOUT_MS)
    try:
        root = lesson.locator(".course-svg-explorer").first
        root.wait_for(state="visible", timeout=4 * LOAD_TIMEOUT_MS)
        handles = root.locator("circle.course-point")
        # the lesson's cell added a sixth point: degree 5, and λ moved to 0.75
        wait_until(lesson, lambda: handles.count() == 6, what="the lesson's sixth point")
        handles.nth(0).focus()
        lesson.keyboard.press("Tab")
        assert handles.nth(1).evaluate("el => el === document.activeElement")
        before, _ = browser_numbers(root)
        step = root.evaluate("el => el.courseExplorer.step()")
        for _ in range(3):
            lesson.keyboard.press("ArrowRight")
        lesson.keyboard.press("Shift+ArrowUp")
        points, _ = browser_numbers(root)
        np.testing.assert_allclose(points[1] - before[1], [3 * step, 10 * step], atol=1e-12)
        np.testing.assert_array_equal(np.delete(points, 1, 0), np.delete(before, 1, 0))
        x, y = points[1]
        assert handles.nth(1).get_attribute("aria-label") == f"P1 at ({x:.2f}, {y:.2f})"
        here = bezier_explorer(points, lam=0.75)
        assert caption(root) == here.describe()
        assert "At λ = 0.75" in caption(root)
        np.testing.assert_allclose(drawn_curve(root), here.curve()(here.lam), rtol=0,
                                   atol=AGREEMENT)
        (screenshot_dir / "svg-lesson-04-keyboard.png").write_bytes(root.screenshot())
    finally:
        context.close()


def test_a_printed_page_shows_each_explorer_with_its_description(browser, tmp_path):
    # The book prints its pages from Chromium once they have loaded: by then the module has
    # drawn every embedded explorer, whose caption (the state in words) is in the PDF's text.
    pypdf = pytest.importorskip("pypdf")
    from course.book.frames import embedded_explorer
    from course.widgets.browser import hermite_explorer

    models = [bezier_explorer(), hermite_explorer()]
    page_file = tmp_path / "page.html"
    page_file.write_text("<!doctype html>\n<html lang='en'><head><meta charset='utf-8'>"
                         "<title>Print</title></head><body><main>\n"
                         + "\n".join(embedded_explorer(m) for m in models)
                         + "\n</main></body></html>", encoding="utf-8")
    page = browser.new_page()
    try:
        page.goto(page_file.as_uri(), wait_until="load")
        assert page.locator(".course-svg-explorer svg").count() == len(models)
        page.pdf(path=str(tmp_path / "page.pdf"), format="A4")
    finally:
        page.close()
    text = " ".join(p.extract_text() for p in pypdf.PdfReader(tmp_path / "page.pdf").pages)
    words = " ".join(text.split())
    for model in models:
        assert model.title in words
        assert " ".join(model.describe().split()) in words
