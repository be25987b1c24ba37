"""``prtar ar``: composite the scene's object into a video at the marker's pose."""

from __future__ import annotations

from prtar.cli._common import add_command, check_input, declare_outputs, warn_if_truncated
from prtar.suffixes import is_image as suffixes_is_image


def register(sub) -> None:
    p = add_command(
        sub,
        "ar",
        "draw the scene's object into a video at the marker, lit by the fisheye's light",
        "Track the marker in every frame, render the asset (lit by the scene's light source, "
        "or --fisheye) with its shadow on the floor, composite in linear light, and write "
        "an mp4. A fisheye video updates the light as its frames arrive.",
    )
    p.add_argument("--scene", required=True, help="scene file (prtar init-scene)")
    p.add_argument("--video", required=True, help="the user camera's video (or an image)")
    p.add_argument("-o", "--output", required=True, help="output video (.mp4)")
    p.add_argument("--fisheye", help="fisheye image or video overriding the scene's light")
    p.add_argument("--poses", help="write the per-frame poses as JSON here")
    p.add_argument(
        "--diffuse",
        choices=("auto", "pixel", "vertex"),
        default="auto",
        help="diffuse transfer: auto = per vertex on a CPU rasteriser (llvmpipe), per pixel "
        "on a GPU; pixel = the reference's definition",
    )
    p.add_argument(
        "--renderer",
        choices=("auto", "gl", "numpy"),
        default="auto",
        help="auto: OpenGL where a headless context works, else numpy",
    )
    declare_outputs(p, output="video", poses="json")
    p.set_defaults(func=run)


def check_ar_inputs(args) -> None:
    """Before any work: the inputs exist, and an image output goes with a one-image input
    (an mp4 for a video: an image output once kept only the last of its frames)."""
    from prtar import suffixes
    from prtar.errors import PrtarError

    check_input(args.scene, "scene file", "--scene")
    if not str(args.video).isdigit():
        check_input(args.video, "video or image", "--video")
    if args.fisheye is not None and not str(args.fisheye).isdigit():
        check_input(args.fisheye, "fisheye image or video", "--fisheye")
    if suffixes.suffix(args.output) in suffixes.LDR_IMAGE and not suffixes.is_image(args.video):
        raise PrtarError(
            f"-o is an image but --video {args.video} is a video: write an .mp4", args.output
        )


def run(args) -> int:
    from rich.progress import Progress

    from prtar.ar import scene as scene_
    from prtar.ar.session import run_ar

    check_ar_inputs(args)
    scene = scene_.load(args.scene)
    with Progress() as bar:
        task = bar.add_task("compositing", total=None)
        summary = run_ar(
            scene,
            args.video,
            args.output,
            args.fisheye,
            args.poses,
            args.renderer,
            diffuse=args.diffuse,
            progress=lambda done, total: bar.update(task, completed=done, total=total or None),
        )
    summary.pop("light")
    if not suffixes_is_image(args.video) and not str(args.video).isdigit():
        from prtar.ar.video import FrameSource

        source = FrameSource(args.video)
        warn_if_truncated(source, summary["frames"])
        source.close()
    why = f" ({summary['why_not_gl']})" if summary["why_not_gl"] else ""
    print(
        f"wrote {args.output}: {summary['frames']} frames, marker tracked in "
        f"{summary['tracked']}, held {summary['held']}, lost {summary['lost']}; renderer "
        f"{summary['renderer']}{why}; {summary['fps']:.1f} fps end to end, first frame after "
        f"{summary['first_frame_seconds']} s"
    )
    return 0
