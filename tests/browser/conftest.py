"""Shared fixtures for the browser tests: Debian's Chromium driven by Playwright.

On a student's machine without Chromium (or Playwright, or a local reveal.js copy) these
tests are skipped with the reason. ``.ci/run`` sets ``COURSE_REQUIRE_BROWSER=1``, which
turns every such skip into a failure, so CI can never pass without really running them.
"""

import contextlib
import functools
import http.server
import os
import pathlib
import shutil
import socketserver
import threading

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CHROMIUM = os.environ.get("COURSE_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update",
                  "--disable-sync", "--disable-quic"]
REVEAL_DIR = pathlib.Path(os.environ.get("COURSE_REVEAL_DIR",
                                         ROOT / "build" / "vendor" / "node_modules" / "reveal.js"))


def unavailable(reason):
    """Skip, or fail when the browser is required (CI)."""
    if os.environ.get("COURSE_REQUIRE_BROWSER") == "1":
        pytest.fail(f"COURSE_REQUIRE_BROWSER=1 but {reason}")
    pytest.skip(reason)


@pytest.fixture(scope="session")
def browser():
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        unavailable("Playwright is not installed (python -m pip install -e '.[test]')")
    if not (os.path.isfile(CHROMIUM) or shutil.which(CHROMIUM)):
        unavailable(f"Chromium not found at {CHROMIUM} (Debian: apt-get install chromium)")
    with sync_playwright() as playwright:
        launched = playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS)
        yield launched
        launched.close()


@pytest.fixture(scope="session")
def reveal_dir():
    from course.slides import REVEAL_FILES

    if not all((REVEAL_DIR / name).is_file() for name in REVEAL_FILES):
        unavailable(f"no local reveal.js at {REVEAL_DIR} (npm install --prefix build/vendor reveal.js@4)")
    return REVEAL_DIR


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@contextlib.contextmanager
def serve(directory):
    """Serve ``directory`` on a free loopback port; yield the base URL."""
    handler = functools.partial(_QuietHandler, directory=str(directory))
    with socketserver.ThreadingTCPServer(("127.0.0.1", 0), handler) as server:
        thread = threading.Thread(target=server.serve_forever, daemon=True)
        thread.start()
        try:
            yield f"http://127.0.0.1:{server.server_address[1]}"
        finally:
            server.shutdown()


@pytest.fixture(scope="session")
def screenshot_dir(tmp_path_factory):
    """Where screenshots go: ``COURSE_SCREENSHOT_DIR`` if set, else a temporary folder."""
    folder = os.environ.get("COURSE_SCREENSHOT_DIR")
    path = pathlib.Path(folder) if folder else tmp_path_factory.mktemp("screenshots")
    path.mkdir(parents=True, exist_ok=True)
    return path


def is_blank(png_bytes):
    """Return True if a screenshot is one flat colour (nothing rendered)."""
    import io

    import numpy as np
    from PIL import Image

    pixels = np.asarray(Image.open(io.BytesIO(png_bytes)).convert("RGB"), dtype=float)
    return pixels.std() < 2.0 or len(np.unique(pixels.reshape(-1, 3)[::97], axis=0)) < 4
