"""``prtar export ASSET --light L [--light L2 …] -o site/``: the asset as a static web page.

Parses options and calls ``prtar.web.export_site``; the page is described in ``docs/web.md``.
"""

from __future__ import annotations

import contextlib
import os
import re
import sys
import time
from pathlib import Path

from prtar import progress, suffixes, visibility, web
from prtar.ar.exposure import measured_exposures, run_stops
from prtar.cli._common import (
    bounces,
    check_exposure,
    check_input,
    floor_albedo,
)
from prtar.cli._load import asset_material, load_light, parse_material
from prtar.cli.render import auto_exposure, exposure_line, parse_exposure
from prtar.errors import PrtarError
from prtar.render.image import read_image_linear
from prtar.render.picture import PLAIN_GREY
from prtar.web.export import background_image


def _light_name(path: str, taken: set[str]) -> str:
    base = re.sub(r"[^A-Za-z0-9_-]+", "-", Path(path).stem).strip("-") or "light"
    name, i = base, 2
    while name in taken:
        name, i = f"{base}-{i}", i + 1
    return name


def ar_run_exposure(text: str) -> tuple[float, int] | None:
    """``--exposure FROM_AR_RUN``: the stops an AR run metered on the marker's paper
    (``prtar.ar.exposure.run_stops`` of its ``--poses`` JSON) and its metered frames; None
    where ``text`` names no such file (auto or a number of stops)."""
    if text.strip().lower() == "auto" or not (
        os.path.isfile(text) or suffixes.suffix(text) == ".json"
    ):
        return None
    path = check_input(text, "prtar ar run (its --poses JSON)", "--exposure")
    measured = measured_exposures(path)
    return check_exposure(run_stops(measured)), len(measured)


def run(args) -> int:
    if suffixes.is_mesh(args.asset):
        raise PrtarError(
            f"this is a mesh; make an asset first: prtar precompute {args.asset} -o ASSET",
            args.asset,
        )
    from_run = ar_run_exposure(args.exposure)
    exposure = parse_exposure(args.exposure) if from_run is None else from_run[0]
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
        elif from_run is not None:
            print(
                f"exposure {from_run[0]:+.2f} stops, as the AR run {args.exposure} metered the "
                f"marker's paper (median of {from_run[1]} frames)",
                file=sys.stderr,
            )
    return 0
