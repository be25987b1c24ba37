"""Drive an exported site in a real browser: Debian's ``chromium-headless-shell`` through
playwright, WebGL2 on SwiftShader, served from a loopback ``http.server`` (for the tests,
the benchmarks and ``docs/web.md``'s screenshots).

playwright is used with the system's browser binary (``executable_path``), never with a
browser of its own download.
"""

from __future__ import annotations

import base64
import contextlib
import functools
import http.server
import os
import shutil
import threading
from collections.abc import Iterator
from pathlib import Path

from prtar.errors import PrtarError

#: SwiftShader's WebGL2 in a headless browser without a GPU
CHROMIUM_ARGS = ("--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist")
CANDIDATES = ("chromium-headless-shell", "chromium", "chromium-browser")


def chromium_path() -> str | None:
    """The system's headless Chromium (``$PRTAR_CHROMIUM`` first), or None."""
    explicit = os.environ.get("PRTAR_CHROMIUM")
    if explicit:
        return explicit if Path(explicit).is_file() else None
    for name in CANDIDATES:
        found = shutil.which(name)
        if found:
            return found
    return None


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args) -> None:  # keep the test output clean
        pass


@contextlib.contextmanager
def serve(site: str | os.PathLike) -> Iterator[str]:
    """Serve ``site`` on 127.0.0.1 at a free port; yields the base URL; stopped after."""
    handler = functools.partial(_Quiet, directory=os.fspath(site))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()
        thread.join()


@contextlib.contextmanager
def chromium() -> Iterator[object]:
    """A playwright Browser on the system's headless Chromium (PrtarError if either is absent)."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as exc:
        raise PrtarError("driving a browser needs playwright: pip install playwright") from exc
    path = chromium_path()
    if path is None:
        raise PrtarError(
            "no headless Chromium found (apt-get install chromium-headless-shell, or set "
            "PRTAR_CHROMIUM)"
        )
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=path, args=list(CHROMIUM_ARGS))
        try:
            yield browser
        finally:
            browser.close()


class Page:
    """One page of a site, with what it logged: ``messages`` (console type, text) and
    ``errors`` (uncaught exceptions)."""

    def __init__(self, browser, url: str, viewport=(800, 600), timeout_s: float = 120.0):
        self.page = browser.new_page(viewport={"width": viewport[0], "height": viewport[1]})
        self.messages: list[tuple[str, str]] = []
        self.errors: list[str] = []
        self.page.on("console", lambda m: self.messages.append((m.type, m.text)))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.goto(url)
        self.page.wait_for_function("document.body.dataset.ready", timeout=timeout_s * 1000)
        self.ready = self.page.evaluate("document.body.dataset.ready") == "1"

    @property
    def console_errors(self) -> list[str]:
        return [t for kind, t in self.messages if kind == "error"] + self.errors

    def png(self) -> bytes:
        """The canvas as PNG bytes (``canvas.toDataURL``: drawing-buffer pixels, 8-bit sRGB)."""
        url = self.page.evaluate("window.prtar.pixels()")
        return base64.b64decode(url.split(",", 1)[1])

    def pixels(self):
        """The canvas as (h, w, 3) uint8 RGB."""
        import cv2
        import numpy as np

        image = cv2.imdecode(np.frombuffer(self.png(), np.uint8), cv2.IMREAD_COLOR)
        return image[..., ::-1].copy()

    def evaluate(self, script: str, arg=None):
        return self.page.evaluate(script, arg)

    def close(self) -> None:
        self.page.close()
