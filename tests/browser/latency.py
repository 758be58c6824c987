"""Interaction latency in the browser: ``python -m tests.browser.latency``.

What a student waits for, measured in Chromium with Voilà serving the notebooks:

* **inline update** (``pages/bezier-inline.ipynb``: the matplotlib Bézier explorer, inline
  back-end, 1000 samples): from the
  ``keydown`` of an arrow key on the λ slider's handle until the new PNG of the explorer
  is decoded and a frame has been painted with it (a ``MutationObserver`` on the
  explorer's box: a new ``<img>``, or a new ``src``; ``img.decode()``, then two
  ``requestAnimationFrame``). One key press at a time, each after the previous picture
  arrived. Also reported: the CPU time per update of the kernel and of the Voilà server
  (read from ``/proc`` for this script's child processes), and of the same update in
  this process (the kernel's own work: model, drawing, PNG; no messaging).
* **browser-drawn drag** (``pages/svg-explorers.ipynb``, the anywidget explorers of
  ``course/widgets/browser``, 120 moves; ``--only svg``): the same hand at 60 Hz, as pointer
  events dispatched on P_2 of the Bézier explorer at the start of each animation frame (where
  Chromium delivers real moves), once round a circle of 40 px through the point's place (so
  each drag ends where it began, and no drag pushes the point against the drawing's edge,
  where the curve would stop changing). Reported: the median interval between frames in which the
  curve's path changed (a ``requestAnimationFrame`` loop compares the path), the time from
  each move's event to the end of the rendering of the frame it was dispatched in (a task
  posted from the frame's ``requestAnimationFrame`` step runs once style, layout and paint
  are done; the compositor's and the display's own delay are not included),
  the messages sent to the kernel per second of drag (at most ten: the 100 ms sync), and
  the same with ``--load N`` CPU-bound processes running beside it (two in the README).
  ``--only front-ends`` measures the same drag in JupyterLab and Notebook 7 (one server)
  and on a website page (the book's embedding, served from loopback, no kernel).
  ``--only browser-explorers --runs 3`` measures the Bézier explorer (P_2) and the B-spline
  explorer (P_3, order 4) in all four: Voilà, JupyterLab, Notebook 7 and the website page,
  each alone and beside ``--load`` busy processes, ``--runs`` times, with the load average
  and ``uptime`` at each run's start and end, and prints the rows of the README's table.

Timings come from ``performance.now()`` inside the page, so Playwright's own round trips
are not counted. This is a measurement, not a test (the project has no timed tests); the
medians go to ``benchmarks/README.md``, with the load average (start, end), since the
machine may be shared. Options: ``--presses N``, ``--scale 2`` (device
pixel ratio), ``--json FILE``.
"""

import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

from tests.browser.conftest import CHROMIUM, CHROMIUM_FLAGS, FONT_AWESOME_CDN, ROOT, voila

#: Installed in every page before its scripts run: timestamps of canvas paints and of the
#: input events, in the page's own clock.
INIT_SCRIPT = """
window.__draws = []; window.__moves = []; window.__keys = [];
const drawImage = CanvasRenderingContext2D.prototype.drawImage;
CanvasRenderingContext2D.prototype.drawImage = function (...args) {
    window.__draws.push(performance.now());
    return drawImage.apply(this, args);
};
const putImageData = CanvasRenderingContext2D.prototype.putImageData;
CanvasRenderingContext2D.prototype.putImageData = function (...args) {
    window.__draws.push(performance.now());
    return putImageData.apply(this, args);
};
document.addEventListener('mousemove', () => window.__moves.push(performance.now()), true);
window.__sockets = {sent: 0, received: 0};
const send = WebSocket.prototype.send;
WebSocket.prototype.send = function (data) {
    window.__sockets.sent += 1;
    return send.call(this, data);
};
const socketOpen = Object.getOwnPropertyDescriptor(WebSocket.prototype, 'onmessage');
Object.defineProperty(WebSocket.prototype, 'onmessage', {configurable: true,
    get() { return socketOpen.get.call(this); },
    set(handler) { socketOpen.set.call(this, function (event) {
        window.__sockets.received += 1; return handler.call(this, event); }); }});
document.addEventListener('keydown', () => window.__keys.push(performance.now()), true);
"""

#: Watches an explorer's box: each new picture (a new <img> in its Output widget, or a new
#: ``src`` of its Image widget) sets __arrived, and __painted once decoded and painted.
WATCH_PICTURE = """box => {
    window.__painted = []; window.__arrived = [];
    const seen = img => {
        window.__arrived.push(performance.now());
        img.decode().catch(() => null).then(() => requestAnimationFrame(() =>
            requestAnimationFrame(() => window.__painted.push(performance.now()))));
    };
    new MutationObserver(mutations => {
        for (const mutation of mutations) {
            if (mutation.type === 'attributes') {
                if (mutation.target.tagName === 'IMG') seen(mutation.target);
                continue;
            }
            for (const node of mutation.addedNodes) {
                const img = node.tagName === 'IMG' ? node
                    : node.querySelector && node.querySelector('img');
                if (img) seen(img);
            }
        }
    }).observe(box, {childList: true, subtree: true, attributes: true, attributeFilter: ['src']});
}"""


def _children():
    """pid -> parent pid of every process."""
    parents = {}
    for entry in pathlib.Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
                parents[int(entry.name)] = int(fields[1])
            except (OSError, IndexError, ValueError):
                continue
    return parents


def descendant_cpu(marker):
    """CPU seconds (user + system) used so far by this script's descendants whose command
    line contains ``marker`` (``ipykernel``: the kernels, ``voila``: the server)."""
    import os

    parents, mine, total = _children(), {os.getpid()}, 0.0
    changed = True
    while changed:
        changed = False
        for pid, parent in parents.items():
            if parent in mine and pid not in mine:
                mine.add(pid)
                changed = True
    tick = os.sysconf("SC_CLK_TCK")
    for pid in mine - {os.getpid()}:
        try:
            command = pathlib.Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
            if marker.encode() not in command:
                continue
            fields = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
            total += (int(fields[11]) + int(fields[12])) / tick
        except (OSError, IndexError, ValueError):
            continue
    return total


def in_process_cpu(updates=30, samples=1000):
    """CPU milliseconds per λ update of the Bézier explorer, inline, in this process (the
    kernel's work without the messaging: model, drawing, PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    from course.widgets import bezier_explorer

    explorer = bezier_explorer(samples=samples, backend="inline")
    values = [0.3 + 0.005 * (k % 20) for k in range(updates + 4)]
    for value in values[:4]:  # warm-up
        explorer.lam.value = value
    start = time.process_time()
    for value in values[4:]:
        explorer.lam.value = value
    return 1000.0 * (time.process_time() - start) / updates


def wait_for(page, expression, timeout=30.0, what="the page"):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = page.evaluate(expression)
        if value:
            return value
        page.wait_for_timeout(20)
    raise RuntimeError(f"timed out after {timeout:.0f} s waiting for {what}")


def open_page(browser, url, path, scale):
    context = browser.new_context(viewport={"width": 1280, "height": 1000},
                                  device_scale_factor=scale)
    context.route(FONT_AWESOME_CDN + "**", lambda route: route.fulfill(
        status=200, content_type="text/css", body=""))
    context.add_init_script(INIT_SCRIPT)
    page = context.new_page()
    page.set_default_timeout(120_000)
    page.goto(f"{url}/voila/render/{path}", wait_until="load", timeout=180_000)
    return context, page


def inline_latency(browser, url, presses, scale):
    """Milliseconds from each key press on λ to the painted new picture."""
    context, page = open_page(browser, url, "pages/bezier-inline.ipynb", scale)
    try:
        box = page.locator(".widget-vbox").filter(has=page.get_by_text("7.4 Bézier curve")).first
        box.wait_for(state="visible")
        box.locator("img").first.wait_for(state="visible")
        box.evaluate(WATCH_PICTURE)
        lam = box.locator(".widget-slider").filter(
            has=page.locator(".widget-label", has_text="λ")).locator(".noUi-handle")
        lam.focus()
        times, arrivals, cpu = [], [], {}
        for i in range(presses + 2):  # two warm-up presses
            if i == 2:
                cpu = {m: descendant_cpu(m) for m in ("ipykernel", "-m voila")}
            before = page.evaluate("window.__painted.length")
            page.keyboard.press("ArrowRight" if (i // 10) % 2 == 0 else "ArrowLeft")
            wait_for(page, f"window.__painted.length > {before}", what="the new picture")
            key, arrived, painted = page.evaluate(
                "[window.__keys.at(-1), window.__arrived.at(-1), window.__painted.at(-1)]")
            if i >= 2:
                times.append(painted - key)
                arrivals.append(arrived - key)
            page.wait_for_timeout(50)  # let the kernel go idle between presses
        cpu = {m: 1000.0 * (descendant_cpu(m) - cpu[m]) / presses for m in cpu}
        return times, arrivals, cpu
    finally:
        context.close()


#: The browser-drawn drag: pointer events on one SVG point at the start of each animation
#: frame; a rAF loop records the frames in which the curve's path changed, and for each move
#: the end of the frame that painted it.
SVG_DRAG = """async ([title, index, moves, radius]) => {
    const root = [...document.querySelectorAll('.course-svg-explorer')]
        .find(el => el.textContent.includes(title));
    const target = root.querySelectorAll('circle.course-point')[index];
    const path = root.querySelector('path.course-curve');
    const box = target.getBoundingClientRect();
    const x0 = box.x + box.width / 2, y0 = box.y + box.height / 2;
    const fire = (type, x, y, buttons) => target.dispatchEvent(new PointerEvent(type, {
        clientX: x, clientY: y, button: 0, buttons, pointerId: 1, pointerType: 'mouse',
        isPrimary: true, bubbles: true, cancelable: true, view: window}));
    const frame = () => new Promise(resolve => requestAnimationFrame(resolve));
    const frames = [], painted = [], events = [];
    let running = true, last = path.getAttribute('d');
    const watch = (t) => {
        const d = path.getAttribute('d');
        if (d !== last) { frames.push(t); last = d; }
        if (running) requestAnimationFrame(watch);
    };
    await frame();
    requestAnimationFrame(watch);
    const sent = window.__sockets.sent;
    const start = performance.now();
    fire('pointerdown', x0, y0, 1);
    for (let k = 1; k <= moves; k++) {
        await frame();
        const event = performance.now();
        // Once round a circle through the start: every move changes the curve, and the
        // point never reaches the edge of the drawing (where it would stop, and the frames
        // with it), however many drags the page has had.
        const angle = 2 * Math.PI * k / moves;
        fire('pointermove', x0 + radius * Math.sin(angle), y0 + radius * (1 - Math.cos(angle)), 1);
        events.push(event);
        // This runs inside the frame's requestAnimationFrame step, before its style, layout
        // and paint; a task posted now runs once that rendering is done.
        setTimeout(() => painted.push(performance.now() - event));
    }
    await frame();
    const released = performance.now();
    fire('pointerup', x0, y0, 0);
    await frame(); await frame();
    running = false;
    return {frames, painted, start, released, sent: window.__sockets.sent - sent,
            moveIntervals: events.slice(1).map((t, k) => t - events[k])};
}"""


#: The browser-drawn explorers dragged: the title they are found by, the point dragged.
EXPLORERS = {"bezier": ("7.4 Bézier", 2), "bspline": ("7.5 B-spline", 3)}


def _svg_measure(page, moves, load, explorer="bezier"):
    """Drag one of the page's browser-drawn explorers (:data:`EXPLORERS`; warm-up, then
    ``moves`` moves with ``load`` busy processes running); the summary of
    :data:`SVG_DRAG`'s result."""
    title, index = EXPLORERS[explorer]
    root = page.locator(".course-svg-explorer", has_text=title).first
    root.wait_for(state="visible")
    root.scroll_into_view_if_needed()
    page.evaluate(SVG_DRAG, [title, index, 20, 20])  # warm-up
    busy = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(load)]
    try:
        cpu = {m: descendant_cpu(m) for m in ("ipykernel", "chrom")}
        wall = time.monotonic()
        result = page.evaluate(SVG_DRAG, [title, index, moves, 40])
        wall = time.monotonic() - wall
        cpu = {m: (descendant_cpu(m) - cpu[m]) / wall for m in cpu}
    finally:
        for process in busy:
            process.kill()
            process.wait()
    frames = [t for t in result["frames"] if t <= result["released"] + 1]
    intervals = [b - a for a, b in zip(frames, frames[1:], strict=False)]
    seconds = (result["released"] - result["start"]) / 1000.0
    return {"frame_interval_ms": {"median": statistics.median(intervals), "n": len(intervals),
                                  "p90": sorted(intervals)[int(0.9 * len(intervals))]},
            "move_to_painted_ms": {"median": statistics.median(result["painted"]),
                                   "p90": sorted(result["painted"])[
                                       int(0.9 * len(result["painted"]))]},
            "move_interval_ms": statistics.median(result["moveIntervals"]),
            "frames_per_move": len(frames) / moves,
            "messages_to_kernel_per_s": result["sent"] / seconds,
            "cpu_share": cpu, "busy_processes": load}


def svg_drag(browser, url, scale, moves=120, load=0, explorer="bezier"):
    """A browser-drawn explorer under Voilà dragged at 60 Hz, ``load`` busy processes."""
    context, page = open_page(browser, url, "pages/svg-explorers.ipynb", scale)
    try:
        page.locator(".course-svg-explorer").nth(5).wait_for(state="visible")
        return _svg_measure(page, moves, load, explorer)
    finally:
        context.close()


def _measure_explorers(page, load):
    """Every explorer of :data:`EXPLORERS` on ``page``, alone and beside ``load`` busy
    processes."""
    return {name: {"idle": _svg_measure(page, 120, 0, name),
                   "loaded": _svg_measure(page, 120, load, name)} for name in EXPLORERS}


#: A notebook with the browser-drawn Bézier explorer, for JupyterLab and Notebook 7.
LAB_NOTEBOOK = {
    "cells": [{"cell_type": "code", "id": "explorer", "metadata": {}, "execution_count": None,
               "outputs": [], "source": "from course.widgets.browser import bezier_explorer\n"
                                        "bezier_explorer()"},
              {"cell_type": "code", "id": "bspline", "metadata": {}, "execution_count": None,
               "outputs": [], "source": "from course.widgets.browser import bspline_explorer\n"
                                        "bspline_explorer()"}],
    "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                "language": "python"}},
    "nbformat": 4, "nbformat_minor": 5,
}


def svg_drag_front_ends(browser, scale, folder, load, save_state=True):
    """The same drag in JupyterLab, in Notebook 7 (one server) and on a website page (the
    book's embedding, served from loopback, no kernel).

    ``save_state=False`` switches off, as a student's own setting, the saving of the widget
    state that ``python -m course lab`` makes the default (to compare the two)."""
    from course.book.frames import embedded_explorer
    from course.widgets.browser import bezier_explorer, bspline_explorer
    from tests.browser.conftest import serve
    from tests.browser.test_reopen_browser import jupyter_lab, poll

    root = pathlib.Path(folder) / "lab-root"
    root.mkdir()
    for name in ("lab.ipynb", "notebook7.ipynb"):
        (root / name).write_text(json.dumps(LAB_NOTEBOOK), encoding="utf-8")
    work = pathlib.Path(folder) / "lab-work"
    (work / "config").mkdir(parents=True)
    (work / "config" / "jupyter_server_config.json").write_text(json.dumps(
        {"JupyterNotebookApp": {"expose_app_in_browser": True}}), encoding="utf-8")
    if not save_state:
        user = work / "config" / "lab" / "user-settings" / "@jupyter-widgets" / (
            "jupyterlab-manager")
        user.mkdir(parents=True)
        (user / "plugin.jupyterlab-settings").write_text(json.dumps({"saveState": False}),
                                                         encoding="utf-8")
    results = {}
    app = "window.jupyterapp"
    with jupyter_lab(root, work) as (url, token, _):
        for front_end, path in (("jupyterlab", "lab/tree/lab.ipynb"),
                                ("notebook7", "notebooks/notebook7.ipynb")):
            context = browser.new_context(viewport={"width": 1200, "height": 1000},
                                          device_scale_factor=scale)
            context.add_init_script(INIT_SCRIPT)
            page = context.new_page()
            try:
                page.goto(f"{url}/{path}?token={token}", timeout=180_000)
                poll(lambda page=page: page.evaluate(
                    f"() => !!({app} && {app}.shell.currentWidget && "
                    f"{app}.shell.currentWidget.sessionContext && "
                    f"{app}.shell.currentWidget.sessionContext.session && "
                    f"{app}.shell.currentWidget.sessionContext.session.kernel && "
                    f"{app}.shell.currentWidget.sessionContext.session.kernel.status === "
                    "'idle')"), 120, "the kernel to be idle", page)
                page.evaluate(f"() => {app}.commands.execute('notebook:run-all-cells')")
                page.locator(".course-svg-explorer").nth(len(EXPLORERS) - 1).wait_for(
                    state="visible", timeout=180_000)
                results[front_end] = _measure_explorers(page, load)
            finally:
                context.close()
    site = pathlib.Path(folder) / "site"
    site.mkdir()
    (site / "index.html").write_text(
        "<!doctype html><html lang='en'><head><meta charset='utf-8'><title>site</title>"
        "</head><body>" + embedded_explorer(bezier_explorer())
        + embedded_explorer(bspline_explorer()) + "</body></html>",
        encoding="utf-8")
    with serve(site) as url:
        context = browser.new_context(viewport={"width": 1200, "height": 1000},
                                      device_scale_factor=scale)
        # the page has no WebSocket: count nothing, but keep the same probe script
        context.add_init_script(INIT_SCRIPT)
        page = context.new_page()
        try:
            page.goto(url + "/index.html")
            results["website"] = _measure_explorers(page, load)
        finally:
            context.close()
    return results


def _uptime():
    try:
        return subprocess.run(["uptime"], capture_output=True, text=True,
                              timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def browser_explorers(browser, url, scale, folder, load, run=0, save_state=True):
    """One run of every browser-drawn drag: Voilà (``url``), JupyterLab, Notebook 7 and the
    website page, each explorer of :data:`EXPLORERS` alone and beside ``load`` busy
    processes; with the load average and ``uptime`` at its start and end."""
    import os

    start = {"load_average": [round(v, 2) for v in os.getloadavg()], "uptime": _uptime(),
             "utc": time.strftime("%H:%M:%S", time.gmtime())}
    context, page = open_page(browser, url, "pages/svg-explorers.ipynb", scale)
    try:
        page.locator(".course-svg-explorer").nth(5).wait_for(state="visible")
        measured = {"voila": _measure_explorers(page, load)}
    finally:
        context.close()
    run_folder = pathlib.Path(folder) / f"run-{run}"
    run_folder.mkdir()
    measured.update(svg_drag_front_ends(browser, scale, run_folder, load, save_state))
    end = {"load_average": [round(v, 2) for v in os.getloadavg()], "uptime": _uptime(),
           "utc": time.strftime("%H:%M:%S", time.gmtime())}
    return {"start": start, "end": end, "busy_processes": load, "save_widget_state": save_state,
            "front_ends": measured}


def summary_table(runs):
    """The runs of :func:`browser_explorers` as Markdown table rows, for the README."""
    rows = ["| run (UTC, load average 1 min start → end) | front end | explorer | frame "
            "interval, median (p90) | move to painted, median | with busy processes: frame "
            "interval | move to painted | messages to kernel |",
            "|---|---|---|---|---|---|---|---|"]
    for k, run in enumerate(runs, start=1):
        when = (f"{k} ({run['start']['utc']}, {run['start']['load_average'][0]:.1f} → "
                f"{run['end']['load_average'][0]:.1f})"
                + ("" if run.get("save_widget_state", True) else ", widget state not saved"))
        for front_end, explorers in run["front_ends"].items():
            for name, both in explorers.items():
                idle, loaded = both["idle"], both["loaded"]
                sent = (f"{idle['messages_to_kernel_per_s']:.1f}-"
                        f"{loaded['messages_to_kernel_per_s']:.1f} / s"
                        if front_end != "website" else "none")
                rows.append(
                    f"| {when} | {front_end} | {name} | "
                    f"{idle['frame_interval_ms']['median']:.1f} ms "
                    f"({idle['frame_interval_ms']['p90']:.1f}) | "
                    f"{idle['move_to_painted_ms']['median']:.1f} ms | "
                    f"{loaded['frame_interval_ms']['median']:.1f} ms "
                    f"({loaded['frame_interval_ms']['p90']:.1f}) | "
                    f"{loaded['move_to_painted_ms']['median']:.1f} ms | {sent} |")
    return "\n".join(rows)


def main(argv=None):
    from playwright.sync_api import sync_playwright

    parser = argparse.ArgumentParser(prog="python -m tests.browser.latency",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--presses", type=int, default=30)
    parser.add_argument("--scale", type=float, default=1.0, help="device pixel ratio")
    parser.add_argument("--json", metavar="FILE")
    parser.add_argument("--only", choices=("inline", "svg", "front-ends",
                                           "browser-explorers"),
                        help="measure only one part (browser-explorers: the browser-drawn "
                             "drags in Voilà, JupyterLab, Notebook 7 and on a website page)")
    parser.add_argument("--runs", type=int, default=1,
                        help="how many times --only browser-explorers measures everything")
    parser.add_argument("--alternate-save-state", action="store_true",
                        help="with --only browser-explorers: every second run has JupyterLab's "
                             "'save widget state' switched off, to compare")
    parser.add_argument("--load", type=int, default=2,
                        help="busy processes beside the browser-drawn drag's second run")
    args = parser.parse_args(argv)
    import os

    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as folder:
        root = pathlib.Path(folder) / "root"
        root.mkdir()
        (root / "lessons").symlink_to(ROOT / "notebooks", target_is_directory=True)
        (root / "pages").symlink_to(ROOT / "tests" / "browser" / "notebooks",
                                    target_is_directory=True)
        work = pathlib.Path(folder) / "work"
        work.mkdir()
        with voila(root, work) as url, sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS)
            if args.only in (None, "inline"):
                inline, arrivals, cpu = inline_latency(browser, url, args.presses, args.scale)
            if args.only in (None, "svg"):
                svg = {"idle": svg_drag(browser, url, args.scale),
                       "loaded": svg_drag(browser, url, args.scale, load=args.load)}
            if args.only in (None, "front-ends"):
                front_ends = svg_drag_front_ends(browser, args.scale, folder, args.load)
            if args.only == "browser-explorers":
                runs = [browser_explorers(browser, url, args.scale, folder, args.load, k,
                                          save_state=not (args.alternate_save_state and k % 2))
                        for k in range(args.runs)]
            browser.close()
    result = {}
    if args.only == "browser-explorers":
        result["browser_explorers"] = runs
        print(summary_table(runs), file=sys.stderr)
    if args.only in (None, "svg"):
        result["svg_drag"] = svg
    if args.only in (None, "front-ends"):
        result["svg_drag_front_ends"] = front_ends
    if args.only in (None, "inline"):
        result.update({
            "inline_update_ms": {"median": statistics.median(inline), "min": min(inline),
                                 "max": max(inline), "n": len(inline)},
            "inline_picture_arrives_ms": {"median": statistics.median(arrivals)},
            "inline_cpu_per_update_ms": {"kernel": cpu["ipykernel"], "server": cpu["-m voila"],
                                         "in_process": in_process_cpu()}})
    result.update({"device_pixel_ratio": args.scale,
                   "load_average": [round(load_before, 2), round(os.getloadavg()[0], 2)]})
    print(json.dumps(result, indent=2))
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
