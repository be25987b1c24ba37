"""``prtar live``: the AR session in a window, from a camera (or a video, folder or stream)."""

from __future__ import annotations

from prtar.ar import scene as scene_
from prtar.ar import video
from prtar.ar.live import run_live
from prtar.cli._common import (
    FORCE_FILES,
    add_command,
    add_component_budget,
    add_force,
    check_input,
    declare_outputs,
)
from prtar.cli.ar import components_option
from prtar.errors import PrtarError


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
    add_force(p, FORCE_FILES)
    declare_outputs(p, record="recording", poses="json")
    p.set_defaults(func=run)


def run(args) -> int:
    check_input(args.scene, "scene file", "--scene")
    if args.max_frames is not None and args.max_frames < 1:
        raise PrtarError(f"--max-frames must be ≥ 1, got {args.max_frames}")
    scene = scene_.load(args.scene)
    for option, source in (("--camera", args.camera), ("--fisheye-camera", args.fisheye_camera)):
        if source is not None and video.source_kind(source) == "device":
            try:  # before OpenCV sees it (an index of -1 once crashed it)
                video.check_device_index(source)
            except PrtarError as exc:
                raise PrtarError(f"{option}: {exc.problem}") from None

    options = components_option(args.max_components)  # before the window opens
    summary = run_live(
        scene,
        args.camera,
        args.fisheye_camera,
        args.max_frames,
        args.record,
        args.poses,
        args.snapshots,
        compositor_options=options,
    )
    print(
        f"{summary['frames']} frames, {summary['fps']:.1f} fps, latency "
        f"{summary['latency_median_ms']} ms (median); marker tracked in {summary['tracked']}"
    )
    return 0
