"""``prtar live``: the composite in a window from a live camera, with an fps readout."""

from __future__ import annotations

from prtar.cli._common import add_command, check_input


def register(sub) -> None:
    p = add_command(
        sub,
        "live",
        "show the composite live from a camera in a window (fps in the title)",
        "Open the user camera, track the marker, render the scene's object with the GL "
        "renderer on the window's context and show the composite (Esc or q quits). With "
        "--fisheye-camera the light follows a live upward fisheye camera.",
    )
    p.add_argument("--scene", required=True, help="scene file (prtar init-scene)")
    p.add_argument("--camera", type=int, default=0, help="user camera device index")
    p.add_argument(
        "--fisheye-camera",
        type=int,
        default=None,
        help="fisheye camera device index (default: the scene's light)",
    )
    p.set_defaults(func=run)


def run(args) -> int:
    from prtar.ar import scene as scene_
    from prtar.ar.live import run_live
    from prtar.errors import PrtarError

    for option, index in (("--camera", args.camera), ("--fisheye-camera", args.fisheye_camera)):
        if index is not None and index < 0:
            raise PrtarError(f"{option} must be a device index ≥ 0, got {index}")
    check_input(args.scene, "scene file", "--scene")

    fps = run_live(scene_.load(args.scene), args.camera, args.fisheye_camera)
    print(f"mean {fps:.1f} fps")
    return 0
