"""``prtar render``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.render`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import (
    DEFAULT_TONE,
    FORCE_FILES,
    REFINE_THRESHOLD,
    TONE_OPERATORS,
    add_asset_and_light,
    add_command,
    add_floor_albedo,
    add_force,
    add_material,
    add_option,
    add_quiet,
    declare_outputs,
)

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


def add_tone_options(parser, what: str, from_ar_run: bool = False) -> None:
    """``--exposure auto|STOPS`` (``from_ar_run``: or an AR run's ``--poses`` JSON) and
    ``--tonemap`` (``prtar.render.tone``) for ``what``."""
    run = (
        "; or FROM_AR_RUN, a prtar ar (or live) run's --poses JSON: the exposure it measured "
        "on the marker's paper (log2 of the luminance of the frames' median)"
        if from_ar_run
        else ""
    )
    parser.add_argument(
        "--exposure",
        default="auto",
        metavar="auto|STOPS" + ("|FROM_AR_RUN" if from_ar_run else ""),
        help="exposure in stops, or auto: the log-average luminance of the object at its "
        "default framing (or of the background photo) shown at middle grey 0.18, the same at "
        f"every view; the stops chosen are printed{run} (default auto)",
    )
    parser.add_argument(
        "--tonemap",
        choices=TONE_OPERATORS,
        default=DEFAULT_TONE,
        help=f"mapping of linear light to [0, 1] for {what}: neutral (Khronos PBR Neutral), "
        f"agx (minimal AgX), clip, reinhard (default {DEFAULT_TONE})",
    )
