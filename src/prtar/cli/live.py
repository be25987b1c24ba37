"""``prtar live``: the AR session in a window, from a camera (or a video, folder or stream)."""

from __future__ import annotations

from prtar.ar import scene as scene_
from prtar.ar import video
from prtar.ar.live import run_live
from prtar.cli._common import (
    check_input,
)
from prtar.cli.ar import components_option
from prtar.errors import PrtarError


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

    # before the window opens
    options = {**components_option(args.max_components), "tonemap": args.tonemap}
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
