"""``prtar view``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.view`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import (
    PRESET_FIGURES,
    add_asset_and_light,
    add_command,
    add_component_budget,
    add_floor_albedo,
    add_material,
    add_option,
    add_size,
)
from prtar.cli.options.render import add_tone_options

#: seconds of rest before the still frame (``--still``)
STILL_AFTER_S = 0.3


def register(sub) -> None:
    p = add_command(
        sub,
        "view",
        help="look at an asset in a light interactively (orbit with the mouse, fps shown)",
        description=(
            "Open a window showing ASSET (from `prtar precompute`) lit by LIGHT with the "
            "real-time OpenGL renderer, over a grey floor that receives its shadow. Drag to "
            "orbit, scroll to zoom, Esc or Q to quit. Needs a display."
        ),
    )
    add_asset_and_light(p)
    add_material(
        p, "material for every part (default: each part's own glTF material), as in `prtar render`"
    )
    add_size(p, "960x720", "window")
    p.add_argument("--fov", type=float, default=40.0, help="vertical field of view (degrees)")
    add_option(
        p,
        "--aa-samples",
        dest="samples",
        type=int,
        default=None,
        metavar="N",
        help="anti-aliasing (MSAA) samples per pixel while the view moves (default: "
        f"{PRESET_FIGURES['still'][1]} on a GPU, "
        f"{PRESET_FIGURES['cpu-interactive'][1]} on a software rasteriser such as "
        "llvmpipe)",
        deprecated=["--samples"],
    )
    p.add_argument(
        "--diffuse",
        choices=("auto", "pixel", "vertex"),
        default="auto",
        help="diffuse transfer per pixel (exact) or per vertex (fast); auto: per vertex on a "
        "software rasteriser",
    )
    add_component_budget(p, "cpu-interactive", " while the view moves")

    add_tone_options(p, "the window")
    add_floor_albedo(p, "the floor's own grey (--background-grey)")
    add_option(
        p,
        "--background-grey",
        dest="background",
        default="0.5",
        metavar="GREY",
        help="floor/background grey (linear)",
        deprecated=["--background"],
    )
    p.add_argument(
        "--still",
        type=float,
        default=STILL_AFTER_S,
        metavar="SECONDS",
        help="once the view has rested this long, draw it once at full quality (as `prtar "
        "render`: anti-aliased and refined) and keep it until the next input; 0: never "
        f"(default {STILL_AFTER_S})",
    )
    p.add_argument(
        "--frames",
        type=int,
        default=0,
        help="quit after this many frames, the still included, or once the view rests on its "
        "still (0: run until closed)",
    )
