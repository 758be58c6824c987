"""The explorers where students use them: Voilà serves the notebooks, Chromium drives them.

Setting ``.value`` in Python proves the callbacks; it cannot prove that the front end
renders the widgets, re-renders the figure, or passes the mouse on. These tests do what a
student does (keys on a slider handle, a zoom dragged on the canvas, a slider dragged
with many small moves) and read the answer back through the page: the picture the browser
shows, the slider readouts and the explorer's own readout. (Dragging control points is
the browser-drawn explorers', ``test_svg_explorers_browser.py``.)

* the first lesson that calls ``bezier_explorer(`` (today 04): inline backend;
* the lesson that calls ``mandelbrot_explorer(``: the Mandelbrot explorer.

Lessons are found by what they contain, not by their number, so renumbering the course
does not break the tests.

**No races.** An inline explorer's ``<img>`` is *replaced* on every update (its Output
widget gets a new output), so a locator of the image can go stale between being found
and being used ("Element is not attached to the DOM"). The tests therefore hold on to the
Output widget's own element (``.widget-output``), which stays for the life of the page,
read the current picture's ``src`` through it in one JavaScript call, photograph the
container, and wait for conditions by polling with a deadline, never by sleeping a fixed
time. ``python -m tests.browser.stress`` runs this file three times under CPU load.

Screenshots go to ``COURSE_SCREENSHOT_DIR`` (see ``conftest.py``).
"""

import io
import re
import time

import numpy as np
import pytest

from tests.browser.conftest import FONT_AWESOME_CDN, ROOT, is_blank

#: Bounded waits (milliseconds for Playwright, seconds for :func:`wait_until`).
LOAD_TIMEOUT_MS = 120_000  # Voilà runs every cell before the page finishes loading
RENDER_TIMEOUT_MS = 60_000
UPDATE_TIMEOUT = 30.0


# --------------------------------------------------------------------------- helpers


def wait_until(page, probe, timeout=UPDATE_TIMEOUT, what="the condition", interval_ms=100):
    """Poll ``probe()`` until it returns a true value; fail after ``timeout`` seconds."""
    deadline = time.monotonic() + timeout
    while True:
        value = probe()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what}; last "
                                 f"value {value!r}")
        page.wait_for_timeout(interval_ms)


def pixels(png_bytes):
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png_bytes)).convert("RGB"), dtype=np.int16)


def changed_pixels(before, after):
    """How many pixels differ clearly (by more than 24 in some channel) between two PNGs."""
    a, b = pixels(before), pixels(after)
    if a.shape != b.shape:
        return a.shape[0] * a.shape[1]
    return int(np.count_nonzero(np.abs(a - b).max(axis=2) > 24))


def settled_screenshot(page, locator, timeout=UPDATE_TIMEOUT):
    """A screenshot of ``locator`` once two in a row, 250 ms apart, are the same.

    ``locator`` must be an element that stays in the page (an Output widget's container,
    a canvas), never the ``<img>`` that each update replaces.
    """
    last = locator.screenshot()

    def same_again():
        nonlocal last
        page.wait_for_timeout(250)  # the polling interval of a bounded wait
        shot = locator.screenshot()
        same = shot == last
        last = shot
        return shot if same else None

    return wait_until(page, same_again, timeout, "the picture to settle")


def number(text):
    """A slider readout or a number in text: '−0.00900' (a Unicode minus), '1.12e+03'."""
    return float(text.strip().replace("\u2212", "-"))


class Console:
    """What a page reported: JavaScript errors, failed and remote requests."""

    def __init__(self, page, base_url):
        self.errors, self.failed, self.remote = [], [], []
        page.on("pageerror", lambda exc: self.errors.append(f"uncaught: {exc}"))
        page.on("console", lambda message: self.errors.append(message.text)
                if message.type == "error" else None)
        page.on("requestfailed", lambda request: self.failed.append(request.url))
        local = (base_url, base_url.replace("http://", "ws://"), "data:", "blob:")
        page.on("request", lambda request: None if request.url.startswith(local)
                or request.url.startswith(FONT_AWESOME_CDN)  # answered by the test
                else self.remote.append(request.url))

    def check(self):
        assert not self.errors, f"JavaScript errors in the console: {self.errors}"
        assert not self.failed, f"requests failed: {self.failed}"
        assert not self.remote, f"the page reached for the network: {self.remote}"


def open_voila(browser, voila_url, path, *, width=1280, timeout_ms=RENDER_TIMEOUT_MS,
               load_timeout_ms=LOAD_TIMEOUT_MS, **options):
    """Open ``path`` rendered by Voilà in a new context: (context, page, console)."""
    context = browser.new_context(viewport={"width": width, "height": 1000}, **options)
    # Voilà's template links Font Awesome from a CDN; answer with an empty stylesheet.
    context.route(FONT_AWESOME_CDN + "**", lambda route: route.fulfill(
        status=200, content_type="text/css", body="/* icons not needed by the tests */"))
    page = context.new_page()
    page.set_default_timeout(timeout_ms)
    console = Console(page, voila_url)
    response = page.goto(f"{voila_url}/voila/render/{path}", wait_until="load",
                         timeout=load_timeout_ms)
    assert response.ok, f"Voilà answered {response.status} for {path}"
    return context, page, console


@pytest.fixture(scope="module")
def open_notebook(browser, voila_url):
    """``open_notebook(path, **context_options)`` -> (page, console), closed at the end."""
    contexts = []

    def open_(path, **options):
        context, page, console = open_voila(browser, voila_url, path, **options)
        contexts.append(context)
        return page, console

    yield open_
    for context in contexts:
        context.close()


def explorer_box(page, title):
    """The explorer's outer box: the VBox whose title line starts with ``title``."""
    box = page.locator(".widget-vbox").filter(has=page.get_by_text(title)).first
    box.wait_for(state="visible", timeout=RENDER_TIMEOUT_MS)
    return box


def slider(box, label):
    """The slider labelled exactly ``label`` inside ``box``."""
    return box.locator(".widget-slider").filter(
        has=box.page.locator(".widget-label", has_text=re.compile(rf"^\s*{re.escape(label)}\s*$")))


def readout(slider_locator):
    return slider_locator.locator(".widget-readout").text_content()


#: The current picture of an Output widget, read in one step inside the page: the
#: ``src`` of its only ``<img>``, or null while it has none or more than one.
_FIGURE_SRC = """area => {
    const images = area.querySelectorAll('img');
    return images.length === 1 ? images[0].getAttribute('src') : null;
}"""


#: The current picture's width in its own pixels and as shown, in one step (or null).
_FIGURE_SIZE = """area => {
    const images = area.querySelectorAll('img');
    if (images.length !== 1 || !images[0].complete || !images[0].naturalWidth) return null;
    return [images[0].naturalWidth, images[0].getBoundingClientRect().width];
}"""


def inline_figure(box):
    """The Output widget an inline explorer shows its PNG in (its container, which stays).

    Waits (bounded) until the container holds exactly one picture.
    """
    area = box.locator(".widget-output")
    area.first.wait_for(state="visible", timeout=RENDER_TIMEOUT_MS)
    assert area.count() == 1, f"expected one output area in the explorer, found {area.count()}"
    wait_until(box.page, lambda: figure_src(area), timeout=RENDER_TIMEOUT_MS / 1000,
               what="exactly one figure in the explorer's output")
    return area


def figure_src(area):
    """The ``src`` of the picture in ``area`` now (None between two pictures)."""
    return area.evaluate(_FIGURE_SRC)


def press(page, slider_locator, key, times):
    handle = slider_locator.locator(".noUi-handle")
    handle.focus()
    for _ in range(times):
        page.keyboard.press(key)


def src_changed(area, before):
    return lambda: (src := figure_src(area)) is not None and src != before


def lesson_calling(name):
    """The path (as Voilà serves it) of the first lesson whose code calls ``name(``."""
    import nbformat

    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        cells = nbformat.read(path, as_version=4).cells
        if any(cell.cell_type == "code" and f"{name}(" in cell.source for cell in cells):
            return f"lessons/{path.name}"
    raise AssertionError(f"no lesson in notebooks/ calls {name}()")


# --------------------------------------------------------------------------- Bézier, inline


@pytest.fixture(scope="module")
def bezier_lesson(open_notebook, screenshot_dir):
    page, console = open_notebook("pages/bezier-inline.ipynb")
    box = explorer_box(page, "7.4 Bézier curve: de Casteljau")
    image = inline_figure(box)
    page.screenshot(path=str(screenshot_dir / "bezier-inline-lesson.png"), full_page=True)
    return page, console, box, image


def test_bezier_lesson_renders_its_sliders_and_figure_without_javascript_errors(
        bezier_lesson, screenshot_dir):
    page, console, box, image = bezier_lesson
    for label in ("i (P_i)", "x_i", "y_i", "λ"):
        control = slider(box, label)
        assert control.count() == 1, f"no slider labelled {label!r}"
        assert control.locator(".noUi-handle").is_visible(), f"slider {label!r} has no handle"
        assert readout(control).strip(), f"slider {label!r} shows no value"
    assert 0.0 <= number(readout(slider(box, "λ"))) <= 1.0
    shot = settled_screenshot(page, image)
    (screenshot_dir / "bezier-inline-start.png").write_bytes(shot)
    assert not is_blank(shot), "the explorer's figure rendered blank"
    assert figure_src(image).startswith("data:image/png;base64,")
    # Retina: the PNG has twice the pixels it is shown at (CSS pixels).
    natural, shown = wait_until(page, lambda: image.evaluate(_FIGURE_SIZE),
                                what="a decoded picture")
    assert shown > 300 and abs(natural - 2 * shown) <= 2, (natural, shown)
    console.check()


def test_bezier_lambda_slider_moved_with_the_keyboard_redraws_the_figure(
        bezier_lesson, screenshot_dir):
    page, console, box, image = bezier_lesson
    lam = slider(box, "λ")
    lam_before, src_before = number(readout(lam)), figure_src(image)
    shot_before = settled_screenshot(page, image)
    steps = 4 if lam_before <= 0.9 else -4
    press(page, lam, "ArrowRight" if steps > 0 else "ArrowLeft", abs(steps))
    expected = round(lam_before + 0.005 * steps, 3)  # the slider's step is 0.005
    wait_until(page, lambda: np.isclose(number(readout(lam)), expected), what=f"λ = {expected}")
    wait_until(page, src_changed(image, src_before), what="a new picture after λ moved")
    shot_after = settled_screenshot(page, image)
    (screenshot_dir / "bezier-inline-lambda.png").write_bytes(shot_after)
    assert changed_pixels(shot_before, shot_after) > 30, "λ moved but the figure looks the same"
    console.check()


def test_bezier_control_point_sliders_move_the_curve(bezier_lesson, screenshot_dir):
    page, console, box, image = bezier_lesson
    index, x, y = slider(box, "i (P_i)"), slider(box, "x_i"), slider(box, "y_i")

    # Select another point: the sliders show its coordinates, the figure its ring.
    i_before, x_of_first = int(number(readout(index))), readout(x)
    src = figure_src(image)
    press(page, index, "ArrowLeft" if i_before > 0 else "ArrowRight", 1)
    wait_until(page, lambda: int(number(readout(index))) != i_before, what="another P_i")
    wait_until(page, src_changed(image, src), what="a new picture after selecting P_i")
    wait_until(page, lambda: readout(x) != x_of_first, what="x_i to show the new point")

    for coordinate, label in ((x, "x_i"), (y, "y_i")):
        shot_before = settled_screenshot(page, image)
        value_before, src = number(readout(coordinate)), figure_src(image)
        press(page, coordinate, "ArrowRight", 8)
        wait_until(page, lambda c=coordinate, v=value_before: number(readout(c)) > v,
                   what=f"{label} to increase")
        wait_until(page, src_changed(image, src), what=f"a new picture after {label} moved")
        shot_after = settled_screenshot(page, image)
        (screenshot_dir / f"bezier-inline-{label}.png").write_bytes(shot_after)
        assert changed_pixels(shot_before, shot_after) > 30, \
            f"{label} moved the point but the figure looks the same"
    console.check()


# --------------------------------------------------------------------------- Mandelbrot


def computations(readout_locator):
    match = re.search(r"(\d+) images computed", readout_locator.text_content())
    assert match, f"no count in the readout {readout_locator.text_content()!r}"
    return int(match.group(1))


def view_width(readout_locator):
    """The width of the view the explorer last computed, from its readout."""
    match = re.search(r"view width ([-+0-9.e\u2212]+)", readout_locator.text_content())
    assert match, f"no view width in the readout {readout_locator.text_content()!r}"
    return number(match.group(1))


def test_mandelbrot_zoom_drag_recomputes_exactly_once(open_notebook, screenshot_dir):
    page, console = open_notebook(lesson_calling("mandelbrot_explorer"))
    box = explorer_box(page, "7.6 Mandelbrot set")
    image = inline_figure(box)
    text = box.locator(".widget-html").filter(has_text="images computed")
    zoom = slider(box, "zoom")
    count, zoom_before, src = computations(text), readout(zoom), figure_src(image)
    width_before = view_width(text)
    before = settled_screenshot(page, image)
    (screenshot_dir / "mandelbrot-before-zoom.png").write_bytes(before)
    zoom.scroll_into_view_if_needed()  # the mouse works in the viewport's coordinates

    # Drag the handle a quarter of the track to the right in 40 small moves, and look
    # halfway: the readout follows the handle, the picture stays.
    handle = zoom.locator(".noUi-handle").bounding_box()
    track = zoom.locator(".noUi-target").bounding_box()
    x, y = handle["x"] + handle["width"] / 2, handle["y"] + handle["height"] / 2
    distance = 0.25 * track["width"]
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + distance / 2, y, steps=20)
    wait_until(page, lambda: readout(zoom) != zoom_before, what="the zoom readout to follow")
    assert computations(text) == count, "the Mandelbrot set was recomputed during the drag"
    assert figure_src(image) == src, "the figure changed during the drag"
    page.mouse.move(x + distance, y, steps=20)
    page.mouse.up()

    wait_until(page, lambda: computations(text) > count, what="the recomputation")
    wait_until(page, src_changed(image, src), what="the new picture")
    zoom_dragged = readout(zoom)
    assert number(zoom_dragged) > number(zoom_before)
    # The kernel handles messages in order, so once the readout shows the view of the
    # click below (its width a quarter of the dragged one), every image the drag caused
    # (during the drag or on release) has been counted: a barrier, not a sleep.
    box.get_by_role("button", name="zoom in ×4").click()
    width_dragged = width_before * number(zoom_before) / number(zoom_dragged)
    wait_until(page, lambda: np.isclose(view_width(text), width_dragged / 4, rtol=0.02),
               what="the readout to show the zoom-in's view")
    assert computations(text) == count + 2, \
        f"{computations(text) - count} images for one drag and one click (expected 2)"
    assert np.isclose(number(readout(zoom)), 4 * number(zoom_dragged), rtol=0.01)
    after = settled_screenshot(page, image)
    (screenshot_dir / "mandelbrot-after-zoom.png").write_bytes(after)
    assert changed_pixels(before, after) > 1000, "zoomed in but the picture looks the same"
    console.check()
