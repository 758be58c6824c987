"""Shared fixtures for the browser tests: Debian's Chromium driven by Playwright.

On a student's machine without Chromium (or Playwright, a local reveal.js copy, Voilà or
ipympl) these tests are skipped with the reason. ``.ci/run`` sets
``COURSE_REQUIRE_BROWSER=1``, which turns every such skip into a failure, so CI can never
pass without really running them.
"""

import contextlib
import functools
import http.server
import json
import os
import pathlib
import shutil
import signal
import socket
import socketserver
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request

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
        unavailable(f"no local reveal.js at {REVEAL_DIR} "
                    "(npm install --prefix build/vendor reveal.js@4)")
    return REVEAL_DIR


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


class _Server(socketserver.ThreadingTCPServer):
    """A loopback file server that keeps up with a browser under load.

    socketserver's listen backlog is 5; Chromium opens several connections at once for a
    deck (reveal.js, its CSS, plugins, MathJax), and on a busy machine the sixth was refused
    now and then, which the tests saw as a file of the deck that failed to load.
    """

    request_queue_size = 128
    daemon_threads = True
    allow_reuse_address = True


@contextlib.contextmanager
def serve(directory):
    """Serve ``directory`` on a free loopback port; yield the base URL."""
    handler = functools.partial(_QuietHandler, directory=str(directory))
    with _Server(("127.0.0.1", 0), handler) as server:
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


# --------------------------------------------------------------------------- Voilà

#: Lab extensions that only work inside JupyterLab (they need its file browser and
#: document registry); Voilà would try to load them and log errors that are not ours.
VOILA_EXTENSION_DENYLIST = ("@jupyter/nbgrader", "@jupyter-notebook/lab-extension")
#: Voilà's "lab" template links Font Awesome from a CDN; the pages get an empty stylesheet
#: from the test instead (only icons are missing), so they never reach for the network.
FONT_AWESOME_CDN = "https://cdn.jsdelivr.net/npm/@fortawesome/"
#: Bounded waits, in seconds.
VOILA_START_TIMEOUT = 60.0
VOILA_STOP_TIMEOUT = 20.0


def free_port():
    """A TCP port on 127.0.0.1 that nothing listens on (at the time of asking)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def install_kernelspec(data_dir):
    """A ``python3`` kernel spec under ``data_dir`` that runs *this* interpreter's ipykernel.

    Put first on ``JUPYTER_PATH``, it hides any other ``python3`` spec, so the lessons run
    in the environment under test (where ``course`` is installed), whatever ``python`` is
    first on PATH.
    """
    spec = pathlib.Path(data_dir) / "kernels" / "python3"
    spec.mkdir(parents=True, exist_ok=True)
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "Python 3 (tests)", "language": "python"}))
    return spec


def _answers(url, timeout=2.0):
    try:
        with urllib.request.urlopen(url, timeout=timeout) as response:
            return response.status == 200
    except (urllib.error.URLError, ConnectionError, TimeoutError, OSError):
        return False


def stop_process(process, timeout=VOILA_STOP_TIMEOUT):
    """SIGTERM (Voilà then shuts its kernels down), SIGKILL after ``timeout`` seconds."""
    if process.poll() is not None:
        return
    process.send_signal(signal.SIGTERM)
    try:
        process.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait(timeout=timeout)


@contextlib.contextmanager
def voila(root, workdir, timeout=VOILA_START_TIMEOUT):
    """Run Voilà on ``root`` on a free loopback port; yield the base URL; always stop it.

    The server is this interpreter's Voilà with a kernel spec for this interpreter
    (:func:`install_kernelspec`), no token, no browser, its own Jupyter config and runtime
    folders under ``workdir`` (a student's ``~/.jupyter`` cannot change what is tested), and
    its log in ``workdir/voila.log``, quoted in the error if it does not start.
    """
    workdir = pathlib.Path(workdir)
    data = workdir / "data"
    install_kernelspec(data)
    env = dict(os.environ)
    env.pop("MPLBACKEND", None)  # the notebooks choose (inline, or widget for ipympl)
    env["JUPYTER_PATH"] = os.pathsep.join(filter(None, [str(data), env.get("JUPYTER_PATH")]))
    env["JUPYTER_CONFIG_DIR"] = str(workdir / "config")
    env["JUPYTER_RUNTIME_DIR"] = str(workdir / "runtime")
    env["PYTHONUNBUFFERED"] = "1"
    log_path = workdir / "voila.log"
    for attempt in range(3):  # a port taken between free_port() and Voilà's bind: retry
        port = free_port()
        url = f"http://127.0.0.1:{port}"
        command = [sys.executable, "-m", "voila", str(root), "--no-browser", f"--port={port}",
                   "--Voila.ip=127.0.0.1", "--Voila.port_retries=0", "--Voila.token=",
                   "--VoilaConfiguration.show_tracebacks=True",
                   f"--Voila.connection_dir_root={workdir / 'runtime'}"]
        command += [f"--VoilaConfiguration.extension_denylist={name}"
                    for name in VOILA_EXTENSION_DENYLIST]
        (workdir / "runtime").mkdir(parents=True, exist_ok=True)
        with open(log_path, "wb") as log:
            process = subprocess.Popen(command, cwd=workdir, env=env, stdout=log,
                                       stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                       start_new_session=True)
        try:
            deadline = time.monotonic() + timeout
            while process.poll() is None and time.monotonic() < deadline:
                if _answers(url + "/"):
                    break
                time.sleep(0.2)
            else:
                log_text = log_path.read_text(errors="replace")
                if process.poll() is not None and "already in use" in log_text and attempt < 2:
                    continue
                raise RuntimeError(f"Voilà did not answer on {url} within {timeout:.0f} s "
                                   f"(exit code {process.poll()}); its log:\n{log_text[-4000:]}")
            yield url
            return
        finally:
            stop_process(process)


@pytest.fixture(scope="session")
def voila_url(tmp_path_factory):
    """Voilà serving the lessons (``lessons/``) and the test pages (``pages/``).

    The server's root is a temporary folder holding two links, to ``notebooks/`` and to
    ``tests/browser/notebooks/``; the kernels run in the notebooks' own folders.
    """
    for module, install in (("voila", "voila"), ("ipympl", "ipympl"), ("ipykernel", "ipykernel")):
        try:
            __import__(module)
        except ImportError:
            unavailable(f"{module} is not installed (python -m pip install {install}, or "
                        "python -m pip install -e '.[test]')")
    root = tmp_path_factory.mktemp("voila-root")
    (root / "lessons").symlink_to(ROOT / "notebooks", target_is_directory=True)
    (root / "pages").symlink_to(ROOT / "tests" / "browser" / "notebooks",
                                target_is_directory=True)
    with voila(root, tmp_path_factory.mktemp("voila-work")) as url:
        yield url
