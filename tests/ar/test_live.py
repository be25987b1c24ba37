"""``prtar live`` in a real window: under Xvfb, on a video file as its camera, driven by keys.

The window is photographed from outside (``xwd`` of the X server's root window) and by the
app's own snapshot key (glReadPixels of the window); both must show the composite: the
sphere where the true pose projects it, the camera frame elsewhere.
"""

import json
import os
import subprocess
import sys
import time

import numpy as np
import pytest

from prtar.ar.video import FrameSource, VideoWriter
from prtar.cli import main
from tests.ar.conftest import SPHERE_RADIUS
from tests.x11 import WINDOW_WAIT_S, photograph, quit_app, wait_for_title, wait_for_window, x
from tests.x11 import title as _title

# the sphere's centre must differ from the camera frame by at least this (8-bit levels)
MIN_DRAWN_LEVELS = 30.0
# away from the sphere and its shadow the window shows the frame: mean |difference| (mp4v
# round trip ~1 level, sensor noise between frames of the still segment ~1.5)
MAX_BACKGROUND_LEVELS = 4.0


@pytest.fixture(scope="module")
def still_clip(sequence, ar_inputs):
    """60 frames of the still segment (one true pose, fresh sensor noise in each)."""
    d = ar_inputs[0]
    still = np.flatnonzero(sequence.segments == "still")
    path = d / "still.mp4"
    with VideoWriter(path, 30.0, sequence.size) as w:
        for k in range(60):
            w.write(sequence.frames[still[k % len(still)]])
    return path, still[0]


@pytest.mark.gl
@pytest.mark.slow
def test_live_window_shows_the_composite(display, sequence, ar_inputs, still_clip, tmp_path):
    d = ar_inputs[0]
    clip, frame_index = still_clip
    env = {**os.environ, "DISPLAY": display}
    poses, record = tmp_path / "poses.json", tmp_path / "rec.mp4"
    argv = [sys.executable, "-m", "prtar", "live", "--scene", str(d / "scene.toml")]
    argv += ["--camera", str(clip), "--poses", str(poses), "--record", str(record)]
    argv += ["--snapshots", str(tmp_path)]
    app = subprocess.Popen(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        wid = wait_for_window(display, app, "prtar live")
        # the window opens saying it is starting, before the scene and GL load
        titles, starting = [_title(display, wid)], None
        deadline = time.monotonic() + WINDOW_WAIT_S
        while "starting" in titles[-1] and (starting is None or starting.max() == 0):
            # (a window just mapped is black until its next frame)
            starting = photograph(display, wid)
            titles.append(_title(display, wid))  # still starting when photographed?
            if time.monotonic() > deadline:
                break
        photographed_starting = starting is not None and "starting" in titles[-1]
        deadline = time.monotonic() + WINDOW_WAIT_S
        while "frame" not in titles[-1] and time.monotonic() < deadline:
            time.sleep(0.1)
            titles.append(_title(display, wid))
        assert "starting" in titles[0], titles
        x(display, "xdotool", "windowfocus", "--sync", wid)
        x(display, "xdotool", "key", "--window", wid, "space")  # pause
        # paused: the frame redrawn once as prtar render would (compose.Compositor.draw's still)
        paused_title = wait_for_title(display, wid, "paused: still")
        time.sleep(0.3)
        shot = photograph(display, wid)
        x(display, "xdotool", "key", "--window", wid, "s")  # snapshot
        deadline = time.monotonic() + 20
        while not (tmp_path / "snapshot_000.png").exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        out, err = quit_app(display, wid, app)
    finally:
        if app.poll() is None:
            app.kill()
    assert app.returncode == 0, err.decode()
    frame = sequence.frames[frame_index]
    h, w = frame.shape[:2]
    assert shot.shape[:2] == (h, w)
    import cv2

    snap = cv2.cvtColor(cv2.imread(str(tmp_path / "snapshot_000.png")), cv2.COLOR_BGR2RGB)
    # reference: the sphere's centre projected with the TRUE pose of the still segment
    truth = sequence.marker_to_camera[frame_index]
    c = truth[:3, :3] @ [0, 0, SPHERE_RADIUS] + truth[:3, 3]
    u, v = (sequence.camera_matrix @ c)[:2] / c[2]
    for image in (shot, snap):
        diff = np.abs(image.astype(float) - frame.astype(float))
        patch = diff[int(v) - 2 : int(v) + 3, int(u) - 2 : int(u) + 3]
        assert patch.mean() > MIN_DRAWN_LEVELS
        # far from the sphere (and below the overlay box): the camera frame itself
        far = diff[h // 2 :, : w // 6] if u > w / 2 else diff[h // 2 :, -w // 6 :]
        assert far.mean() < MAX_BACKGROUND_LEVELS, far.mean()
    # paused: the overlay says so (its text drawn where the overlay box is)
    from prtar.ar.live import OVERLAY_SIZE, overlay_image

    overlay = paused_title.rsplit(" - ", 1)[1]
    assert overlay.startswith("paused")
    ow, oh = OVERLAY_SIZE

    # reference: the overlay drawn here with that text; the window's box against it (its
    # letters over a blended box), and against the running overlay's text (other letters)
    def likeness(text):
        ref = overlay_image(text)[..., 0].astype(float)
        box = shot[:oh, :ow].astype(float).mean(axis=2)
        return np.corrcoef(ref.ravel(), box.ravel())[0, 1]

    assert likeness(overlay) > 0.9
    assert likeness(overlay) > likeness(" 30.0 fps   12.0 ms  frame 0  marker tracked") + 0.2
    if photographed_starting:
        # reference: the first frame, dimmed, under "starting..." in white
        first = sequence.frames[frame_index].astype(float)
        assert starting[oh:].mean() < 0.5 * first[oh:].mean()
        assert (starting[h // 3 : 2 * h // 3].min(axis=2) > 200).sum() > 100
    records = json.loads(poses.read_text())
    recorded = sum(1 for _ in FrameSource(record))
    assert len(records) == recorded > 0  # every frame shown was recorded
    assert records[0]["status"] == "tracked"
    assert "fps" in out.decode()


def test_live_with_a_bad_camera_is_one_clean_line(tmp_path, capsys):
    p = tmp_path / "scene.toml"
    assert main(["init-scene", str(p)]) == 0
    capsys.readouterr()
    cases = [
        ("-1", "camera index must be ≥ 0"),
        ("97", "camera 97 not found"),
        (str(tmp_path / "missing.mp4"), "file not found"),
    ]
    for camera, message in cases:
        assert main(["live", "--scene", str(p), "--camera", camera]) == 2
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err


def test_live_bad_camera_exits_2_in_a_fresh_process(tmp_path):
    # the segfault (exit 139) came from OpenCV itself: run the real command line
    p = tmp_path / "scene.toml"
    assert main(["init-scene", str(p)]) == 0
    r = subprocess.run(
        [sys.executable, "-m", "prtar", "live", "--scene", str(p), "--camera", "-1"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 2 and r.stderr.count("\n") == 1, (r.returncode, r.stderr)
