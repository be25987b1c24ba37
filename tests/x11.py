"""A real X display for window tests (``prtar live``, ``prtar view``): an Xvfb server, xdotool
to find windows and send them input, and xwd to photograph them from outside the app.

Debian's xvfb, xdotool and x11-apps (``make`` installs them); a test that needs them is
skipped where they are missing.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

TOOLS = ("Xvfb", "xdotool", "xwd")
#: how long an app may take to map its window or to reach a state its title names
WINDOW_WAIT_S = 60.0


def read_xwd(data: bytes) -> np.ndarray:
    """An X window dump (``xwd``, ZPixmap, 24/32 bits per pixel TrueColor) as RGB uint8."""
    header = np.frombuffer(data[:100], ">u4")
    header_size, width, height = int(header[0]), int(header[4]), int(header[5])
    bits_per_pixel, bytes_per_line, colors = int(header[11]), int(header[12]), int(header[19])
    masks = header[14:17]  # red, green, blue
    byte_order = int(header[7])  # 0 LSBFirst
    if bits_per_pixel != 32:
        raise ValueError(f"expected 32 bits per pixel, got {bits_per_pixel}")
    start = header_size + 12 * colors
    raw = np.frombuffer(
        data[start : start + bytes_per_line * height], "<u4" if byte_order == 0 else ">u4"
    )
    pixels = raw.reshape(height, bytes_per_line // 4)[:, :width]
    out = []
    for mask in masks:
        shift = (int(mask) & -int(mask)).bit_length() - 1
        out.append(((pixels & mask) >> shift).astype(np.uint8))
    return np.stack(out, axis=-1)


@pytest.fixture
def display():
    """The name (":N") of a fresh 800×600 Xvfb display, stopped afterwards."""
    missing = [t for t in TOOLS if shutil.which(t) is None]
    if missing:
        pytest.skip(f"needs {missing} (Debian xvfb xdotool x11-apps; make installs them)")
    number = next(
        n
        for n in range(90, 200)
        if not Path(f"/tmp/.X{n}-lock").exists() and not Path(f"/tmp/.X11-unix/X{n}").exists()
    )
    server = subprocess.Popen(
        ["Xvfb", f":{number}", "-screen", "0", "800x600x24", "-nolisten", "tcp"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    deadline = time.monotonic() + 20
    while not Path(f"/tmp/.X11-unix/X{number}").exists() and server.poll() is None:
        if time.monotonic() > deadline:
            break
        time.sleep(0.05)
    yield f":{number}"
    assert server.poll() is None, server.stderr.read().decode()[-2000:]
    server.terminate()
    server.wait(timeout=10)


def x(display, *args, timeout=20.0) -> str:
    """Run an X client (xdotool, xwd, …) on ``display``; its stdout."""
    env = {**os.environ, "DISPLAY": display}
    done = subprocess.run(args, env=env, capture_output=True, timeout=timeout)
    if done.returncode != 0:
        pytest.fail(f"{' '.join(args)} exited {done.returncode}: {done.stderr.decode()[-500:]}")
    return done.stdout.decode(errors="replace")


def wait_for_window(display, app, name: str) -> str:
    """The id of ``app``'s window titled ``name…`` once it is mapped (fails with the app's
    error if it exits first)."""
    env = {**os.environ, "DISPLAY": display}
    deadline = time.monotonic() + WINDOW_WAIT_S
    while time.monotonic() < deadline:
        if app.poll() is not None:
            pytest.fail(f"{name} exited {app.returncode}: {app.stderr.read().decode()}")
        found = subprocess.run(
            ["xdotool", "search", "--onlyvisible", "--name", name], env=env, capture_output=True
        )
        if found.returncode == 0 and found.stdout.split():
            return found.stdout.split()[0].decode()
        time.sleep(0.2)
    pytest.fail(f"no {name} window appeared")


def title(display, wid: str) -> str:
    return x(display, "xdotool", "getwindowname", wid).strip()


def wait_for_title(display, wid: str, text: str) -> str:
    """The window's title once it contains ``text`` (fails after WINDOW_WAIT_S)."""
    deadline = time.monotonic() + WINDOW_WAIT_S
    while time.monotonic() < deadline:
        now = title(display, wid)
        if text in now:
            return now
        time.sleep(0.1)
    pytest.fail(f"the window's title never showed {text!r} (last: {now!r})")


def photograph(display, wid: str) -> np.ndarray:
    """What the window shows, from outside the app (xwd): (h, w, 3) uint8 RGB, top row first."""
    env = {**os.environ, "DISPLAY": display}
    dump = subprocess.run(["xwd", "-silent", "-id", wid], env=env, capture_output=True, check=True)
    return read_xwd(dump.stdout)


def quit_app(display, wid: str, app, key: str = "q", timeout: float = 60.0):
    """Press ``key`` in the app's window and wait for it to exit: (stdout, stderr) bytes.

    The press alone (no release): an app that closes its window on the press leaves the
    release nowhere to go (xdotool then fails with BadWindow)."""
    x(display, "xdotool", "keydown", "--window", wid, key)
    return app.communicate(timeout=timeout)
