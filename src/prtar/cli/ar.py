"""``prtar ar``: composite the scene's object into a video at the marker's pose."""

from __future__ import annotations

from prtar.cli._common import add_command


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
    p.set_defaults(func=run)


def run(args) -> int:
    from rich.progress import Progress

    from prtar.ar import scene as scene_
    from prtar.ar.session import run_ar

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
    why = f" ({summary['why_not_gl']})" if summary["why_not_gl"] else ""
    print(
        f"wrote {args.output}: {summary['frames']} frames, marker tracked in "
        f"{summary['tracked']}, held {summary['held']}, lost {summary['lost']}; renderer "
        f"{summary['renderer']}{why}; {summary['fps']:.1f} fps end to end, first frame after "
        f"{summary['first_frame_seconds']} s"
    )
    return 0
