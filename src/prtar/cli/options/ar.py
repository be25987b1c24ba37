"""``prtar ar``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.ar`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import (
    AR_TONE,
    TONE_OPERATORS,
    add_command,
    add_component_budget,
    add_force,
    add_option,
    add_quiet,
)


def add_ar_tonemap(parser) -> None:
    """``--tonemap`` of the object in an AR composite (``prtar.ar.compose.tone_object``)."""
    parser.add_argument(
        "--tonemap",
        choices=TONE_OPERATORS,
        default=AR_TONE,
        help="tone map of the object only (the camera's pixels are display-referred already "
        "and stay as they are): clip keeps the object, exposed to the paper's measured "
        "value, matching the camera; neutral (Khronos PBR Neutral), agx, reinhard roll off "
        f"its highlights (default {AR_TONE})",
    )


def register(sub) -> None:
    p = add_command(
        sub,
        "ar",
        "draw the scene's object into a video at the marker, lit by the fisheye's light",
        "Track the marker in every frame, render the asset (lit by the scene's light source, "
        "or --fisheye-video) with its shadow on the floor, composite in linear light, and write "
        "an mp4. A fisheye video updates the light as its frames arrive.",
    )
    p.add_argument("--scene", required=True, help="scene file (prtar init-scene)")
    p.add_argument(
        "--video",
        required=True,
        nargs="+",
        help="the user camera's video (or an image); several: a batch into the -o folder",
    )
    p.add_argument(
        "-o",
        "--output",
        required=True,
        help="output video (.mp4); for a batch, a folder (several videos, or a name ending in /)",
    )
    add_option(
        p,
        "--fisheye-video",
        dest="fisheye",
        metavar="VIDEO",
        help="fisheye video or image (or camera index) overriding the scene's light",
        deprecated=["--fisheye"],
    )
    p.add_argument("--poses", help="write the per-frame poses as JSON here (a folder for a batch)")
    add_force(p, "a batch: redo current outputs too (a single -o is replaced anyway)")
    add_quiet(p)
    p.add_argument(
        "--diffuse",
        choices=("auto", "pixel", "vertex"),
        default="auto",
        help="diffuse transfer: auto = per vertex on a CPU rasteriser (llvmpipe), per pixel "
        "on a GPU; pixel = the reference's definition",
    )
    add_component_budget(p)
    add_ar_tonemap(p)
    p.add_argument(
        "--renderer",
        choices=("auto", "gl", "numpy"),
        default="auto",
        help="auto: OpenGL where a headless context works, else numpy",
    )
    # outputs are checked in run(), before any work: a file, or a folder for a batch
