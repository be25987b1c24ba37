"""``prtar export``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.export`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import (
    add_command,
    add_floor_albedo,
    add_force,
    add_material,
    add_quiet,
    declare_outputs,
)
from prtar.cli.options.render import add_tone_options


def register(sub) -> None:
    p = add_command(
        sub,
        "export",
        help="write a static web page (three.js, WebGL2) showing an asset in its lights",
        description=(
            "Write a self-contained folder (index.html, the JS bundle, the asset as glTF 2.0 "
            "binary with its SSDF coefficients, textures, lights) that any static server "
            "shows: `python -m http.server -d SITE`. The page draws what `prtar render` draws; "
            "it takes ?camera=orbit:AZ,EL[,DIST]&size=WxH&background=plain|none|photo&light=NAME"
            "&exposure=auto|STOPS&tonemap=neutral|agx|clip|reinhard."
        ),
    )
    p.add_argument("asset", metavar="ASSET", help="asset file (prtar precompute)")
    p.add_argument(
        "--light",
        action="append",
        required=True,
        metavar="LIGHT",
        help="light file (prtar light) or an equirectangular HDR/EXR map; repeat for more "
        "lights (the page offers each)",
    )
    add_material(
        p,
        "material for every part (default: each part's own glTF material); the page's sliders "
        "edit base colour, roughness and metallic of a ggx material of one part",
    )
    p.add_argument(
        "--background",
        metavar="IMG",
        help="photo to composite over (optional; PNG, JPEG or WebP, which browsers show)",
    )
    p.add_argument(
        "--cosine",
        choices=("accurate", "sg"),
        default=None,
        help="diffuse cosine treatment (prtar.render.shading; default: its DEFAULT_COSINE)",
    )

    add_tone_options(
        p, "the page (its default; ?exposure= and ?tonemap= override it)", from_ar_run=True
    )
    p.add_argument("-o", "--output", required=True, metavar="SITE", help="folder to write")
    add_floor_albedo(p, "the plain floor's own grey without --background, else a black floor")
    add_quiet(p, "no progress or summary")
    add_force(p)
    declare_outputs(p, output="folder")
