"""``prtar live``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.live`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import (
    FORCE_FILES,
    add_command,
    add_component_budget,
    add_force,
    declare_outputs,
)
from prtar.cli.options.ar import add_ar_tonemap


def register(sub) -> None:
    p = add_command(
        sub,
        "live",
        "show the composite live from a camera in a window, with an fps/latency overlay",
        "Open the user camera, track the marker, render the scene's object on the window's "
        "OpenGL context and show the composite. CAMERA may be a device index, a video file, "
        "an image folder, or a URL / GStreamer pipeline that OpenCV opens. Keys: q or Esc "
        "quit, space pause (the paused frame is redrawn at prtar render's quality), s "
        "snapshot (snapshot_NNN.png), h shadow on/off, l light update on/off. With "
        "--fisheye-camera the light follows an upward fisheye camera.",
    )
    p.add_argument("--scene", required=True, help="scene file (prtar init-scene)")
    p.add_argument("--camera", default="0", help="user camera: index, video, folder or URL")
    p.add_argument(
        "--fisheye-camera",
        default=None,
        help="fisheye camera (index, video, folder or URL; default: the scene's light)",
    )
    p.add_argument("--record", help="also write the composite as a video (.mp4) here")
    p.add_argument("--poses", help="write the per-frame poses as JSON here")
    p.add_argument("--max-frames", type=int, default=None, help="stop after N frames")
    p.add_argument("--snapshots", default=".", help="folder for the s key's snapshots")
    add_component_budget(p)
    add_ar_tonemap(p)
    add_force(p, FORCE_FILES)
    declare_outputs(p, record="recording", poses="json")
