"""The canonical-form and offset explorers (``course/widgets/browser/canonical.js``) in Chromium.

The ES module runs in a page of its own with a stand-in for anywidget's model (get, set, on,
off, save_changes over the explorer's state as Python made it), so no kernel is needed:
what the page sends back with ``save_changes`` is handed to the Python explorer here, as
the kernel would receive it. The tests drag points with the mouse and move them with the
keyboard, then compare the class the page reports with
:func:`course.interrogation.classify_cubic` of the page's own points, and with the
explorer's ``state()`` once it holds those points. Waits are bounded polls, never sleeps.
"""

import json
import re

import numpy as np
import pytest

from course.bezier import BezierCurve
from course.interrogation import canonical_point, classify_cubic
from course.widgets.browser.canonical import (
    ESM,
    canonical_map_explorer,
    offset_drag_explorer,
)
from tests.browser.conftest import is_blank
from tests.browser.test_explorers_browser import wait_until

STAND_IN = """
const state = JSON.parse(document.getElementById("state").textContent);
const listeners = {};
window.sent = [];
const model = {
  get: (key) => state[key],
  set: (key, value) => {
    state[key] = value;
    for (const listener of (listeners["change:" + key] || []).slice()) listener();
  },
  on: (event, listener) => { (listeners[event] = listeners[event] || []).push(listener); },
  off: (event, listener) => {
    listeners[event] = (listeners[event] || []).filter((other) => other !== listener);
  },
  save_changes: () => { window.sent.push(JSON.parse(JSON.stringify(state))); },
};
window.courseModel = model;
const url = URL.createObjectURL(new Blob([SOURCE], {type: "text/javascript"}));
const module = await import(url);
module.default.render({model, el: document.getElementById("root")});
"""


def _page_html(explorer):
    state = {key: value for key, value in explorer.get_state().items()
             if not key.startswith("_") and key not in ("layout", "tabbable", "tooltip")}
    script = STAND_IN.replace("SOURCE", json.dumps(ESM))
    return ("<!doctype html><html lang='en'><head><meta charset='utf-8'><title>cubic</title>"
            "</head><body><div id='root'></div><script type='application/json' id='state'>"
            + json.dumps(state).replace("<", "\\u003c") + "</script><script type='module'>"
            + script + "</script></body></html>")


@pytest.fixture()
def open_explorer(browser):
    contexts = []

    def open_(explorer):
        context = browser.new_context(viewport={"width": 800, "height": 700})
        contexts.append(context)
        page = context.new_page()
        errors = []
        page.on("pageerror", lambda error: errors.append(str(error)))
        page.set_content(_page_html(explorer))
        root = page.locator(".course-cubic-explorer")
        root.wait_for(state="visible", timeout=30_000)
        page.errors = errors
        return page, root

    yield open_
    for context in contexts:
        context.close()


def page_points(root):
    return np.array(root.evaluate("el => el.courseCubic.points()"))


def kernel_receives(page, explorer):
    """Hand the last state the page sent to the Python explorer, as the kernel would."""
    sent = wait_until(page, lambda: page.evaluate("window.sent.length ? window.sent.at(-1) : 0"),
                      what="the page to send its state")
    explorer.points = sent["points"]
    if "distance" in sent:
        explorer.distance = sent["distance"]
    return sent


def drag(page, root, index, dx, dy):
    handle = root.locator("circle.course-point").nth(index)
    box = handle.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + dx, y + dy, steps=20)
    page.mouse.up()


def test_dragging_p3_across_the_map_reports_the_class_of_classify_cubic(open_explorer,
                                                                         screenshot_dir):
    explorer = canonical_map_explorer()
    page, root = open_explorer(explorer)
    assert not is_blank(root.screenshot())
    labels = root.locator("circle.course-point").evaluate_all(
        "els => els.map(e => [e.getAttribute('role'), e.getAttribute('tabindex'), "
        "e.getAttribute('aria-label')])")
    for (role, tab, label), (x, y) in zip(labels, page_points(root), strict=True):
        assert role == "button" and tab == "0"
        assert re.fullmatch(r"P\d at \(-?\d+\.\d\d, -?\d+\.\d\d\)", label), label
        assert label.endswith(f"({x:.2f}, {y:.2f})")
    assert root.locator("svg desc").text_content().strip()
    scale = root.evaluate("el => el.courseCubic.toScreen(1, 0)[0] "
                          "- el.courseCubic.toScreen(0, 0)[0]")
    # P3 starts at (-1, -0.5), a loop; up by 2.5 it is above y = 1 (one inflection), then
    # right by 2.5 it passes x = 1 and down by 3 below y = 1: an arch
    seen = []
    for dx, dy in ((0.0, -2.5), (0.0, 0.0), (2.5, 0.0), (0.0, 3.0)):
        if dx or dy:
            drag(page, root, 3, dx * scale, dy * scale)
        points = page_points(root)
        region = root.evaluate("el => el.courseCubic.region()")
        assert region == classify_cubic(BezierCurve(points)), (points, region)
        canonical = root.evaluate("el => el.courseCubic.canonical()")
        np.testing.assert_allclose(canonical, canonical_point(points), atol=1e-12)
        assert f"Class: {region}." in root.locator(".course-svg-readout").text_content()
        seen.append(region)
    assert seen[0] == "single inflection" and seen[-1] == "arch", seen
    (screenshot_dir / "canonical-map-dragged.png").write_bytes(root.screenshot())
    kernel_receives(page, explorer)
    np.testing.assert_array_equal(explorer.state()["points"], page_points(root))
    assert explorer.state()["class"] == seen[-1]
    assert explorer.status.startswith(f"Class: {seen[-1]}.")
    assert not page.errors, page.errors


def test_the_keyboard_moves_a_point_and_the_map_follows_the_first_three(open_explorer,
                                                                       screenshot_dir):
    explorer = canonical_map_explorer()
    page, root = open_explorer(explorer)
    handles = root.locator("circle.course-point")
    handles.nth(0).focus()
    page.keyboard.press("Tab")
    assert handles.nth(1).evaluate("el => el === document.activeElement")
    step = root.evaluate("el => el.courseCubic.step()")
    before = page_points(root)
    region_before = root.evaluate("el => el.courseCubic.region()")
    map_before = root.locator("path.course-region").first.get_attribute("d")
    for _ in range(4):
        page.keyboard.press("ArrowLeft")          # P1 moves left by 4 steps
    page.keyboard.press("Shift+ArrowUp")          # and up by 10
    after = page_points(root)
    np.testing.assert_allclose(after[1] - before[1], [-4 * step, 10 * step], atol=1e-12)
    assert np.array_equal(np.delete(after, 1, axis=0), np.delete(before, 1, axis=0))
    label = handles.nth(1).get_attribute("aria-label")
    assert label == f"P1 at ({after[1][0]:.2f}, {after[1][1]:.2f})"
    # the map is drawn in the frame of P0, P1, P2, so it moved with P1
    assert root.locator("path.course-region").first.get_attribute("d") != map_before
    region = root.evaluate("el => el.courseCubic.region()")
    assert region == classify_cubic(BezierCurve(after))
    # walk P3 by keys across the cusp parabola: loop below it, two inflections above
    page.keyboard.press("Tab")
    page.keyboard.press("Tab")
    assert handles.nth(3).evaluate("el => el === document.activeElement")
    classes = set()
    for _ in range(40):
        page.keyboard.press("ArrowUp")
        points = page_points(root)
        region = root.evaluate("el => el.courseCubic.region()")
        assert region == classify_cubic(BezierCurve(points)), (points, region)
        classes.add(region)
    assert len(classes) >= 2, (region_before, classes)
    (screenshot_dir / "canonical-map-keyboard.png").write_bytes(root.screenshot())
    kernel_receives(page, explorer)
    assert explorer.state()["class"] == root.evaluate("el => el.courseCubic.region()")
    assert not page.errors, page.errors


def test_the_offset_cusps_where_the_distance_reaches_the_radius_of_curvature(open_explorer,
                                                                            screenshot_dir):
    explorer = offset_drag_explorer(distance=0.2)
    page, root = open_explorer(explorer)
    curve = explorer.curve()
    lam = np.linspace(0, 1, len(explorer.curve_matrix))
    # the page's offset is C + d N at the explorer's parameters
    d1 = curve(lam, 1)
    normal = np.column_stack([-d1[:, 1], d1[:, 0]]) / np.linalg.norm(d1, axis=1)[:, None]
    offset = np.array(root.evaluate("el => el.courseCubic.offset()"))
    np.testing.assert_allclose(offset, curve(lam) + 0.2 * normal, atol=1e-12)
    assert root.evaluate("el => el.courseCubic.cusped()") is False
    slider = root.locator("input.course-distance")
    slider.focus()
    for _ in range(60):                      # the keyboard moves the slider up to d = 1.4
        page.keyboard.press("ArrowRight")
    wait_until(page, lambda: root.evaluate("el => el.courseCubic.cusped()"),
               what="the offset to cusp")
    assert root.locator("circle.course-cusp-dot:not([display])").count() > 0
    kernel_receives(page, explorer)
    assert explorer.distance == pytest.approx(1.4, abs=1e-9)
    assert explorer.state()["cusped"] is True
    assert explorer.radius_on_side() < explorer.distance
    (screenshot_dir / "offset-cusped.png").write_bytes(root.screenshot())
    # a drag that flattens the curve: the cusps go once the radius exceeds d
    drag(page, root, 1, 0, 200)
    drag(page, root, 2, 0, -160)
    kernel_receives(page, explorer)
    assert root.evaluate("el => el.courseCubic.cusped()") == explorer.cusped()
    assert not page.errors, page.errors
