"""``prtar render ASSET --light LIGHT -o out.png``: one picture of an asset in a light.

Parses options and calls the library: ``prtar.render.gl.GLRenderer`` (default where a headless
OpenGL context can be made) or ``prtar.render.reference`` (numpy), then
``prtar.render.composite`` over an optional background and ``prtar.render.image`` to write.
"""

from __future__ import annotations

import contextlib
import sys

import numpy as np
from rich.progress import Progress

from prtar.ar import calibration
from prtar.cli._common import (
    auto_or_number,
    bounces,
    check_exposure,
    check_fov,
    check_input,
    floor_albedo,
    gi_words,
    parse_size,
)
from prtar.cli._load import asset_material, frame_object, load_asset, load_light, parse_material
from prtar.cli.options.render import DEFAULT_SIZE
from prtar.errors import PrtarError
from prtar.render import image, metering, shading, tone
from prtar.render.camera import Camera, read_pose
from prtar.render.picture import PLAIN_GREY, picture


def parse_exposure(text: str) -> float | None:
    """``--exposure``: None for auto, else finite stops within ±64."""
    stops = auto_or_number(text, "--exposure", "a number of stops")
    return None if stops is None else check_exposure(stops)


def auto_exposure(
    asset, light, material, background=None, ctx=None, floor_albedo=None, bounces=None
) -> float:
    """``--exposure auto``'s stops (``prtar.render.metering.meter``)."""
    return metering.meter(
        asset, light, material, background, ctx=ctx, floor_albedo=floor_albedo, bounces=bounces
    )


def exposure_line(stops: str, photo: bool) -> str:
    """The one line that says which stops ``--exposure auto`` chose (after the output is
    written, so that a failure stays one line)."""
    what = "the background photo" if photo else "the object"
    return (
        f"exposure auto: {stops} stops (log-average luminance of {what} at middle grey {tone.KEY})"
    )


def parse_orbit(text: str) -> tuple[float, float, float | None]:
    if not text.startswith("orbit:"):
        raise PrtarError(f"--camera must be orbit:AZ,EL[,DIST], got {text!r}")
    try:
        values = [float(v) for v in text[len("orbit:") :].split(",")]
    except ValueError:
        raise PrtarError(f"--camera must be orbit:AZ,EL[,DIST] (numbers), got {text!r}") from None
    if len(values) not in (2, 3) or (len(values) == 3 and not values[2] > 0):
        raise PrtarError(f"--camera must be orbit:AZ,EL[,DIST] with DIST > 0, got {text!r}")
    return values[0], values[1], values[2] if len(values) == 3 else None


def run(args) -> int:

    width, height = parse_size(args.size or DEFAULT_SIZE)
    check_fov(args.fov)
    exposure = parse_exposure(args.exposure)
    albedo = floor_albedo(args.floor_albedo, PLAIN_GREY if args.background == "plain" else None)
    gathered = bounces(args.bounces)
    if (args.pose is None) != (args.calib is None):
        raise PrtarError("--pose and --calib go together")
    if args.samples < 1 or args.samples > 16:
        raise PrtarError(f"--aa-samples must be in 1..16, got {args.samples}")
    if args.refine is not None and not (0.0 <= args.refine < float("inf")):
        raise PrtarError(f"--refine must be a number ≥ 0, got {args.refine}")
    orbit = None if args.pose else parse_orbit(args.camera)
    material = parse_material(args.material)
    asset = load_asset(args.asset)
    light = load_light(args.light)
    material = asset_material(asset, material)
    if args.pose:
        calib = calibration.load(args.calib)
        if args.size is None and calib.image_size is None:
            raise PrtarError("--size WxH is needed: the calibration has no image size", args.calib)
        if args.size is None:
            width, height = calib.image_size
        calib = calib.scaled_to(width, height)
        camera = Camera(calib.camera_matrix, read_pose(args.pose), width, height, calib.distortion)
    else:
        camera = frame_object(asset, *orbit, width, height, args.fov)
    background = None
    photo = None
    if args.background not in ("plain", "none"):
        check_input(args.background, "background image", "--background")
        photo = background = image.read_image_linear(args.background)
    metered = exposure is None and not args.output.lower().endswith(".exr")
    if metered:
        exposure = auto_exposure(
            asset, light, material, photo, floor_albedo=albedo, bounces=gathered
        )
    elif exposure is None:  # auto: an EXR keeps its radiance unscaled
        exposure = 0.0
    if args.background == "plain":
        # the plain backdrop is a display grey: the exposure moves the object, not it
        background = np.full((height, width, 3), PLAIN_GREY * 2.0**-exposure, np.float32)
    cosine = args.cosine or shading.DEFAULT_COSINE
    with contextlib.ExitStack() as stack:
        progress = None
        if not args.quiet:
            bar = stack.enter_context(Progress(transient=True))
            task = bar.add_task("numpy reference", total=None)
            progress = lambda done, total: bar.update(task, completed=done, total=total)  # noqa: E731
        pic = picture(
            asset,
            light,
            material,
            camera,
            background=background,
            renderer=args.renderer,
            samples=args.samples,
            cosine=cosine,
            progress=progress,
            refine=args.refine,
            floor_albedo=albedo,
            bounces=gathered,
        )
    alpha = pic.alpha if background is None else None
    image.write_image(args.output, pic.image, alpha=alpha, exposure=exposure, operator=args.tonemap)
    if not args.quiet:
        reason = f" ({pic.why_not_gl})" if pic.why_not_gl else ""
        print(
            f"wrote {args.output}: {width}×{height}, renderer {pic.renderer}{reason}, "
            f"{pic.seconds:.2f} s, cosine {cosine}, {gi_words(albedo, gathered)}",
            file=sys.stderr,
        )
        if metered:
            print(exposure_line(f"{exposure:+.2f}", photo is not None), file=sys.stderr)
    return 0
