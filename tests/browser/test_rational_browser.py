"""Knot insertion and NURBS weights, browser-drawn, in Chromium (``pages/svg-rational.ipynb``).

Knot insertion: the page draws the refined control points Q = A P from the matrix A the
kernel sent; a drag of P_i must move them to A P at once, and the kernel's Boehm points
(``refine_knots`` run on the points it received) must agree. NURBS weights: the weight
slider (keyboard) makes the kernel send a new matrix, and the curve the page then draws
must be the kernel's ``curve(lam)``. On a page made from the book's markup, with no kernel,
the insertions are switched and a point dragged in the page alone. Agreement to 1e-12:
every entry is a convex combination of a few numbers of size ≤ 10 (rounding about 1e-15).
"""

import json

import numpy as np
import pytest

from course.widgets.browser import knot_insertion_explorer
from tests.browser.test_explorers_browser import open_voila, press, slider, wait_until

PAGE = "pages/svg-rational.ipynb"
AGREEMENT = 1e-12


@pytest.fixture(scope="module")
def page(browser, voila_url):
    context, page, console = open_voila(browser, voila_url, PAGE, width=1100, timeout_ms=60_000,
                                        load_timeout_ms=120_000)
    page.locator(".course-svg-explorer").nth(1).wait_for(state="visible")
    page.console = console
    yield page
    context.close()


def kernel(page):
    return json.loads(page.locator(".course-probe").text_content())


def numbers(root):
    points, curve, derived = root.evaluate(
        "el => [el.courseExplorer.points(), el.courseExplorer.curve(), "
        "el.courseExplorer.derived()]")
    return (np.array(points), np.array(curve).reshape(-1, 2),
            None if derived is None else np.array(derived).reshape(-1, 2))


def test_a_drag_moves_the_refined_points_to_a_times_p(page, screenshot_dir):
    root = page.locator(".course-svg-explorer").filter(has_text="Knot insertion").first
    root.scroll_into_view_if_needed()
    before, curve_before, derived_before = numbers(root)
    reference = knot_insertion_explorer()
    reference.setting = reference.setting_names[3]
    matrix = np.array(reference.settings[reference.setting]["derived"])
    np.testing.assert_allclose(derived_before, matrix @ before, rtol=0, atol=AGREEMENT)
    marks = root.locator("path.course-derived-points").get_attribute("d")
    assert marks.count("M") == len(derived_before) == len(before) + 3

    handle = root.locator("circle.course-point").nth(3)
    box = handle.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 40, y - 50, steps=25)
    page.mouse.up()
    points, curve, derived = numbers(root)
    assert np.flatnonzero(np.any(points != before, axis=1)).tolist() == [3]
    np.testing.assert_allclose(derived, matrix @ points, rtol=0, atol=AGREEMENT)
    assert np.max(np.abs(derived - derived_before)) > 0.1
    assert np.max(np.abs(curve - curve_before)) > 0.1

    def kernel_points():
        state = kernel(page)["refine"]
        return state if np.array_equal(state["state"]["points"], points) else None

    state = wait_until(page, kernel_points, what="the kernel to hold the dragged points")
    np.testing.assert_allclose(derived, state["state"]["refined_points"], rtol=0,
                               atol=AGREEMENT)
    np.testing.assert_allclose(curve, state["curve"], rtol=0, atol=AGREEMENT)
    (screenshot_dir / "svg-knot-insertion-dragged.png").write_bytes(root.screenshot())
    page.console.check()


def test_the_keyboard_moves_a_point_and_its_refined_neighbours(page):
    root = page.locator(".course-svg-explorer").filter(has_text="Knot insertion").first
    handles = root.locator("circle.course-point")
    handles.nth(5).focus()
    before, _, derived_before = numbers(root)
    page.keyboard.press("Shift+ArrowDown")
    points, _, derived = numbers(root)
    assert points[5][1] < before[5][1] and np.array_equal(points[5][0], before[5][0])
    moved = np.flatnonzero(np.any(derived != derived_before, axis=1))
    assert 0 < len(moved) < len(derived)  # local: only the refined points that mix P_5
    label = handles.nth(5).get_attribute("aria-label")
    assert label == f"P5 at ({points[5][0]:.2f}, {points[5][1]:.2f})"
    page.console.check()


def test_the_weight_slider_sends_a_new_rational_matrix(page, screenshot_dir):
    root = page.locator(".course-svg-explorer").filter(has_text="NURBS curve").first
    controls = page.locator(".widget-hbox").filter(has=page.locator(".widget-label",
                                                                    has_text="w_i")).first
    root.scroll_into_view_if_needed()
    _, curve_before, _ = numbers(root)
    press(page, slider(controls, "i (P_i)"), "ArrowRight", 1)
    wait_until(page, lambda: slider(controls, "i (P_i)").locator(".widget-readout")
               .text_content().strip() == "1", what="i to become 1")
    press(page, slider(controls, "w_i"), "ArrowLeft", 15)  # 10^(-0.15): near cos 45°

    def new_weight():
        state = kernel(page)["quarter"]
        return state if abs(state["state"]["weights"][1] - 10 ** -0.15) < 1e-9 else None

    state = wait_until(page, new_weight, what="the kernel to take the new weight w_1")
    assert state["state"]["weights"][0] == state["state"]["weights"][2] == 1.0

    def drawn_is_kernels():
        _, curve, _ = numbers(root)
        close = np.allclose(curve, state["curve"], rtol=0, atol=AGREEMENT)
        return curve.tolist() if close else None

    curve = np.array(wait_until(page, drawn_is_kernels, what="the page to draw the new matrix"))
    assert np.max(np.abs(curve - curve_before)) > 0.01
    radius = np.linalg.norm(curve, axis=1)
    assert np.max(np.abs(radius - 1.0)) < 1e-3  # the quarter circle, to the item's bound
    (screenshot_dir / "svg-nurbs-weights.png").write_bytes(root.screenshot())
    page.console.check()


@pytest.fixture(scope="module")
def website(browser, tmp_path_factory):
    """The book's markup of the knot insertion explorer, served from loopback, no kernel."""
    from course.book.frames import embedded_explorer
    from tests.browser.conftest import serve

    model = knot_insertion_explorer()
    folder = tmp_path_factory.mktemp("website")
    (folder / "index.html").write_text(
        "<!doctype html>\n<html lang='en'><head><meta charset='utf-8'><title>Knots</title>"
        "</head><body><main>\n" + embedded_explorer(model) + "\n</main></body></html>",
        encoding="utf-8")
    with serve(folder) as url:
        context = browser.new_context(viewport={"width": 1000, "height": 900})
        page = context.new_page()
        page.set_default_timeout(30_000)
        remote, errors = [], []
        page.on("request", lambda request: None if request.url.startswith((url, "blob:", "data:"))
                else remote.append(request.url))
        page.on("pageerror", lambda exc: errors.append(str(exc)))
        page.goto(url + "/index.html", wait_until="load")
        page.locator(".course-svg-explorer").first.wait_for(state="visible")
        yield page, remote, errors, model
        context.close()


def test_the_website_inserts_knots_and_drags_with_no_kernel(website):
    page, remote, errors, model = website
    root = page.locator(".course-svg-explorer").first
    points, _, derived = numbers(root)
    np.testing.assert_allclose(derived, points, rtol=0, atol=0)  # no knot inserted yet
    slider = root.locator("input[type=range]")
    slider.focus()
    page.keyboard.press("End")  # every insertion: precomputed, switched in the page
    model.setting = model.setting_names[-1]
    matrix = np.array(model.settings[model.setting]["derived"])
    _, _, derived = numbers(root)
    assert len(derived) == len(points) + len(model.setting_names) - 1
    np.testing.assert_allclose(derived, matrix @ points, rtol=0, atol=AGREEMENT)
    box = root.locator("circle.course-point").nth(4).bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x - 30, y + 40, steps=15)
    page.mouse.up()
    moved, _, derived = numbers(root)
    assert np.flatnonzero(np.any(moved != points, axis=1)).tolist() == [4]
    np.testing.assert_allclose(derived, matrix @ moved, rtol=0, atol=AGREEMENT)
    assert not errors, errors
    assert not remote, f"the page reached beyond the site: {remote}"
