"""``prtar export ASSET --light L [--light L2 …] -o site/``: the asset as a static web page.

Parses options and calls ``prtar.web.export_site``; the page is described in ``docs/web.md``.
"""

from __future__ import annotations

import contextlib
import re
import sys
import time
from pathlib import Path

from prtar import progress, suffixes, visibility, web
from prtar.cli._common import (
    add_command,
    add_floor_albedo,
    add_force,
    add_material,
    add_quiet,
    asset_material,
    bounces,
    declare_outputs,
    floor_albedo,
    load_light,
    parse_material,
)
from prtar.cli.render import add_tone_options, auto_exposure, exposure_line, parse_exposure
from prtar.errors import PrtarError
from prtar.render.image import read_image_linear
from prtar.render.picture import PLAIN_GREY
from prtar.web.export import background_image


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

    add_tone_options(p, "the page (its default; ?exposure= and ?tonemap= override it)")
    p.add_argument("-o", "--output", required=True, metavar="SITE", help="folder to write")
    add_floor_albedo(p, "the plain floor's own grey without --background, else a black floor")
    add_quiet(p, "no progress or summary")
    add_force(p)
    declare_outputs(p, output="folder")
    p.set_defaults(func=run)


def _light_name(path: str, taken: set[str]) -> str:
    base = re.sub(r"[^A-Za-z0-9_-]+", "-", Path(path).stem).strip("-") or "light"
    name, i = base, 2
    while name in taken:
        name, i = f"{base}-{i}", i + 1
    return name


def run(args) -> int:
    if suffixes.is_mesh(args.asset):
        raise PrtarError(
            f"this is a mesh; make an asset first: prtar precompute {args.asset} -o ASSET",
            args.asset,
        )
    exposure = parse_exposure(args.exposure)
    albedo = floor_albedo(args.floor_albedo, PLAIN_GREY if args.background is None else None)
    gathered = bounces(args.bounces)
    metered = exposure is None
    if args.background is not None:
        background_image(args.background)  # before the loading: a bad one fails at once
    material = parse_material(args.material)
    asset = visibility.load(args.asset)
    material = asset_material(asset, material)
    lights = {}
    for path in args.light:
        lights[_light_name(path, set(lights))] = load_light(path)
    if exposure is None:  # auto: metered on the photo, else on each light's object
        photo = None
        if args.background is not None:
            photo = read_image_linear(args.background)
        exposure = {
            name: auto_exposure(
                asset, light, material, photo, floor_albedo=albedo, bounces=gathered
            )
            for name, light in lights.items()
        }
    start = time.perf_counter()
    # a spinner on a terminal, one line when done off one (prtar.progress)
    writing = (
        contextlib.nullcontext()
        if args.quiet
        else progress.status("prtar export", "writing the site")
    )
    with writing:
        report = web.export_site(
            asset,
            lights,
            material,
            args.output,
            background=args.background,
            cosine=args.cosine,
            plain_grey=PLAIN_GREY,
            exposure=exposure,
            tonemap=args.tonemap,
            floor_albedo=albedo,
            bounces=gathered,
            asset_name=Path(args.asset).name,
        )
    seconds = time.perf_counter() - start
    if not args.quiet:
        # each file on disk (the containers compressed) and what the page decodes it to
        sizes = ", ".join(
            f"{k} {v / 1e6:.2f} MB"
            + (f" (decoded {report['decoded'][k] / 1e6:.2f})" if report["decoded"][k] != v else "")
            for k, v in report["files"].items()
        )
        print(
            f"wrote {args.output}: {report['total'] / 1e6:.2f} MB in {len(report['files'])} "
            f"files ({sizes}), {report['vertices']} vertices, K = {report['components']}, "
            f"{seconds:.2f} s",
            file=sys.stderr,
        )
        if metered:
            stops = ", ".join(f"{name} {v:+.2f}" for name, v in exposure.items())
            print(exposure_line(stops, args.background is not None), file=sys.stderr)
    return 0
