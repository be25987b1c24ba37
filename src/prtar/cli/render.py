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
    FORCE_FILES,
    add_asset_and_light,
    add_command,
    add_floor_albedo,
    add_force,
    add_material,
    add_option,
    add_quiet,
    asset_material,
    auto_or_number,
    bounces,
    check_exposure,
    check_fov,
    check_input,
    declare_outputs,
    floor_albedo,
    frame_object,
    load_asset,
    load_light,
    parse_material,
    parse_size,
)
from prtar.errors import PrtarError
from prtar.render import image, metering, shading, tone
from prtar.render.camera import Camera, read_pose
from prtar.render.gl.refine import THRESHOLD as REFINE_THRESHOLD
from prtar.render.picture import PLAIN_GREY, picture

DEFAULT_SIZE = "640x480"


def register(sub) -> None:
    p = add_command(
        sub,
        "render",
        help="render an asset lit by a light (optionally composited over a background)",
        description=(
            "Render ASSET (from `prtar precompute`) lit by LIGHT with soft self-shadows and its "
            "shadow on the floor. Colours are linear inside; PNG/JPG output is tone-mapped "
            "sRGB, EXR output linear. With --background the object goes over the image and "
            "the floor's shadow ratio darkens it (in linear light)."
        ),
    )
    add_asset_and_light(p)
    p.add_argument(
        "-o", "--output", required=True, metavar="OUT", help="image to write (.png/.exr)"
    )
    p.add_argument(
        "--size",
        default=None,
        metavar="WxH",
        help=f"image size in pixels (default: the calibration's with --calib, else {DEFAULT_SIZE})",
    )
    p.add_argument(
        "--camera",
        default="orbit:30,25",
        metavar="orbit:AZ,EL[,DIST]",
        help="orbit camera around the object: azimuth and elevation in degrees, distance in "
        "metres (default: framing the object)",
    )
    p.add_argument("--fov", type=float, default=40.0, help="vertical field of view (degrees)")
    p.add_argument("--pose", metavar="POSE.json", help="camera pose (world_to_camera 4×4)")
    p.add_argument(
        "--calib",
        metavar="CALIB.yaml",
        help="camera calibration: OpenCV YAML/XML (camera_matrix, cameraMatrix or K) or ROS "
        "camera_info",
    )
    add_material(
        p,
        "material for every part (default: each part's own glTF material); e.g. "
        "blinn-phong:exponent=200,kd=0.6,ks=0.3 — see `prtar.materials` for every model",
    )
    p.add_argument(
        "--background",
        metavar="IMG|plain|none",
        default="plain",
        help="image to composite over (sRGB or EXR); plain: a uniform light-grey floor/backdrop "
        "(shows the floor shadow); none: the object alone with alpha (PNG/EXR), no floor",
    )
    p.add_argument(
        "--renderer",
        choices=("auto", "gl", "numpy"),
        default="auto",
        help="auto: OpenGL when a headless context can be made, else the numpy reference",
    )

    add_option(
        p,
        "--aa-samples",
        dest="samples",
        type=int,
        default=4,
        metavar="N",
        help="anti-aliasing samples per pixel",
        deprecated=["--samples"],
    )
    p.add_argument(
        "--refine",
        type=float,
        default=None,
        metavar="T",
        help="GL: shade again on a 4×4 grid each pixel whose colour differs from a "
        "neighbour's by more than T × the object's RMS colour, or that holds an occlusion "
        f"edge (default {REFINE_THRESHOLD}; 0: off, about 1.6× the frame rate on a CPU "
        "rasteriser). The numpy renderer supersamples every pixel",
    )
    p.add_argument(
        "--cosine",
        choices=("accurate", "sg"),
        default=None,
        help="diffuse cosine treatment (prtar.render.shading; default: its DEFAULT_COSINE)",
    )
    add_tone_options(
        p,
        "PNG/JPG output (an EXR stays linear: exposure only when a number "
        "is given, never a tone map)",
    )
    add_floor_albedo(p, "the plain backdrop's own grey with --background plain, else a black floor")
    add_quiet(p, "no progress or summary")
    add_force(p, FORCE_FILES)
    declare_outputs(p, output="image")
    p.set_defaults(func=run)


def add_tone_options(parser, what: str) -> None:
    """``--exposure auto|STOPS`` and ``--tonemap`` (``prtar.render.tone``) for ``what``."""
    parser.add_argument(
        "--exposure",
        default="auto",
        metavar="auto|STOPS",
        help="exposure in stops, or auto: the log-average luminance of the object at its "
        "default framing (or of the background photo) shown at middle grey 0.18, the same at "
        "every view; the stops chosen are printed (default auto)",
    )
    parser.add_argument(
        "--tonemap",
        choices=tone.OPERATORS,
        default=tone.DEFAULT_OPERATOR,
        help=f"mapping of linear light to [0, 1] for {what}: neutral (Khronos PBR Neutral), "
        f"agx (minimal AgX), clip, reinhard (default {tone.DEFAULT_OPERATOR})",
    )


def parse_exposure(text: str) -> float | None:
    """``--exposure``: None for auto, else finite stops within ±64."""
    stops = auto_or_number(text, "--exposure", "a number of stops")
    return None if stops is None else check_exposure(stops)


def gi_words(albedo, count: int) -> str:
    """What a picture's global illumination was, in words."""
    if albedo is None or count <= 0 or not np.any(np.asarray(albedo, float) > 0):
        return "direct light only"
    values = ",".join(f"{v:g}" for v in np.atleast_1d(np.asarray(albedo, float)))
    return f"global illumination (floor albedo {values}, {count} bounces)"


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
