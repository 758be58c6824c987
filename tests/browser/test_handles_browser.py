"""The browser explorers' throttle (``course/widgets/browser/handles.js``), run in Chromium.

During a drag the page sends the points to the kernel at most every ``sync_ms``; when its
own frames come late it waits longer between messages (``nextWait``), since each message
costs a notebook front end work on the page's thread. These tests run the shared script on
a blank page: the arithmetic of ``nextWait``, and a drag whose every frame is held up by
50 ms of work, which must send far fewer messages than one every 100 ms, and the last
points at once when the drag ends.
"""

import pathlib

import pytest

HANDLES = pathlib.Path(__file__).resolve().parents[2] / "course" / "widgets" / "browser" / (
    "handles.js")


@pytest.fixture
def page(browser):
    context = browser.new_context()
    page = context.new_page()
    page.set_content("<!doctype html><html lang='en'><title>handles</title><body></body></html>")
    page.add_script_tag(content=HANDLES.read_text(encoding="utf-8"))
    yield page
    context.close()


def test_next_wait_doubles_after_a_late_frame_and_returns_to_the_least(page):
    waits = page.evaluate("""() => {
        const frame = FRAME_MS;
        return {
            late: nextWait(100, 3 * frame, 100),
            capped: nextWait(800, 3 * frame, 100),
            longer: nextWait(2000, 3 * frame, 2000),
            onTime: nextWait(400, frame, 100),
            least: nextWait(100, frame, 100),
            slightlyLate: nextWait(100, 1.4 * frame, 100),
            max: MAX_SYNC_MS,
        };
    }""")
    assert waits["late"] == 200
    assert waits["capped"] == waits["max"] == 1000
    assert waits["longer"] == 2000  # a longer sync_ms of one's own is never shortened
    assert waits["onTime"] == pytest.approx(380)
    assert waits["least"] == 100
    assert waits["slightlyLate"] == 100  # within half a frame counts as on time


def test_a_page_that_drops_frames_sends_less_and_the_end_at_once(page):
    result = page.evaluate("""async () => {
        let sent = 0;
        const { sync, wait, cancel } = throttle(() => { sent += 1; }, 100);
        const frame = () => new Promise(resolve => requestAnimationFrame(resolve));
        const start = performance.now();
        for (let k = 0; k < 60; k++) {
            await frame();
            const until = performance.now() + 50;  // 50 ms of other work in every frame
            while (performance.now() < until) { /* busy */ }
            sync(false);
        }
        const seconds = (performance.now() - start) / 1000;
        const during = sent;
        const waited = wait();
        sync(true);
        const after = sent;
        cancel();
        return { during, after, seconds, waited };
    }""")
    # One message every 100 ms would be 10 a second. With every frame late the wait has
    # doubled to its cap of 1 s within four frames: the first message at once, at most two
    # timers set while the wait was still short (200 and 400 ms), then one a second.
    assert result["waited"] == 1000
    assert 1 <= result["during"] <= 4 + result["seconds"], result
    assert result["during"] < 10 * result["seconds"] / 2, result
    assert result["after"] == result["during"] + 1
