"""PRT renderer vs brute-force ground truth, per term, for the bunny under the sample HDRIs.

For each HDRI (city, studio, sunset) and material (diffuse: the bunny's glTF grey as a
Lambertian, kd 0.8; glossy: Blinn-Phong exponent 50, kd 0.5, ks 0.3), renders the numpy
reference (``prtar.render.reference``, both diffuse cosine treatments) and the ground truth
(``prtar.render.ground_truth``: ray-cast visibility at every shading point, the analytic BRDF,
the source environment map by quadrature) at the same pixels, and reports PSNR (peak = the
truth's max) and max abs error over the object's pixels (diffuse, specular, colour) and the
floor's (shadow ratio).

    .venv/bin/python benchmarks/accuracy_render.py [--size 96] [--quadrature 64]

Writes ``benchmarks/results/render_accuracy.json`` and prints the markdown table for
``docs/accuracy.md`` (``## Renderer accuracy``).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import _common

HERE = Path(__file__).resolve().parent
MATERIALS = {
    "diffuse": "blinn-phong:kd=0.8,ks=0,exponent=1",
    "glossy": "blinn-phong:exponent=50,kd=0.5,ks=0.3",
}


def bunny_asset(resolution: int, cache: Path):
    from prtar import data, visibility

    path = cache / f"bunny_r{resolution}.npz"
    if path.is_file():
        return visibility.load(path)
    mesh = visibility.load_mesh(data.path("bunny.glb"), height=0.2)
    asset = visibility.precompute(mesh, resolution=resolution, progress=False)
    asset.save(path)
    return asset


def light_of(name: str):
    from prtar import data, lighting

    return lighting.from_environment(lighting.read_environment(data.path(f"{name}.exr")))


def sg_world_of(light, height: int):
    """The same light with its environment replaced by the fitted SG mixture L* itself: a
    ground truth against it has no light-fit error, only the visibility model's."""
    from prtar.lighting import Light
    from prtar.lighting.prefilter import SHARPNESS_LEVELS, prefilter
    from prtar.sg import grids

    dirs = grids.equirect_directions(height, 2 * height).reshape(-1, 3)
    env = light.lobes.evaluate(dirs).reshape(height, 2 * height, 3).astype(np.float32)
    return Light(light.lobes, prefilter(env), SHARPNESS_LEVELS.copy(), env)


def print_table(rows) -> None:
    """The markdown table of docs/accuracy.md from the result rows."""

    def cell(r, key):
        if key not in r:
            return "—"
        return f"{r[key]['psnr_db']:.1f} dB / {r[key]['max_error']:.3g}"

    print(
        "| HDRI | material | cosine | truth | diffuse PSNR / max | specular PSNR / max "
        "| colour PSNR / max | floor ratio PSNR / max |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        cells = " | ".join(cell(r, k) for k in ("diffuse", "specular", "color", "floor_ratio"))
        print(
            f"| {r['hdri']} | {r['material']} | {r['cosine']} | {r.get('truth', 'map')} | {cells} |"
        )


def main(argv=None) -> int:
    from prtar.materials import from_spec
    from prtar.render import ground_truth, reference
    from prtar.render.camera import Camera

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--size", type=int, default=96, help="image width = height, pixels")
    p.add_argument(
        "--quadrature", type=int, default=64, help="ground-truth grid height H (2H wide)"
    )
    p.add_argument("--resolution", type=int, default=32, help="asset cube resolution R")
    p.add_argument("--cache", default=tempfile.gettempdir(), help="folder for the bunny asset")
    p.add_argument("--hdri", nargs="*", default=["city", "studio", "sunset"])
    p.add_argument("-o", "--output", default=str(HERE / "results" / "render_accuracy.json"))
    p.add_argument("--table", action="store_true", help="only print the table of --output")
    args = p.parse_args(argv)
    if args.table:
        print_table(json.loads(Path(args.output).read_text())["rows"])
        return 0

    asset = bunny_asset(args.resolution, Path(args.cache))
    camera = Camera.orbit(
        30.0, 25.0, 0.55, target=(0.0, 0.0, 0.09), width=args.size, height=args.size, fov_deg=35.0
    )
    rows = []
    for hdri in args.hdri:
        light = light_of(hdri)
        for label, spec in MATERIALS.items():
            material = from_spec(spec)
            t = time.perf_counter()
            truth = ground_truth.render(
                asset, light, material, camera, quadrature=(args.quadrature, 2 * args.quadrature)
            )
            t_truth = time.perf_counter() - t
            on_object = truth["alpha"] > 0
            on_floor = ~on_object
            for cosine in ("accurate", "sg"):
                t = time.perf_counter()
                prt = reference.render(asset, light, material, camera, terms=True, cosine=cosine)
                t_prt = time.perf_counter() - t
                row = {
                    "hdri": hdri,
                    "material": label,
                    "cosine": cosine,
                    "truth": "map",
                    "seconds_prt": t_prt,
                    "seconds_truth": t_truth,
                }
                for term in ("diffuse", "specular", "color"):
                    if term == "specular" and label == "diffuse":
                        continue
                    psnr, err = ground_truth.psnr(prt[term], truth[term], on_object)
                    row[term] = {
                        "psnr_db": psnr,
                        "max_error": err,
                        "peak": float(truth[term][on_object].max()),
                    }
                psnr, err = ground_truth.psnr(prt["floor_ratio"], truth["floor_ratio"], on_floor)
                row["floor_ratio"] = {"psnr_db": psnr, "max_error": err}
                rows.append(row)
                print(json.dumps(row), file=sys.stderr, flush=True)
            if label == "diffuse":
                # against the SG world: the visibility model's error alone
                world = sg_world_of(light, 2 * args.quadrature)
                truth = ground_truth.render(
                    asset,
                    world,
                    material,
                    camera,
                    quadrature=(args.quadrature, 2 * args.quadrature),
                )
                prt = reference.render(asset, world, material, camera, terms=True)
                row = {"hdri": hdri, "material": label, "cosine": "accurate", "truth": "SG world"}
                psnr, err = ground_truth.psnr(prt["diffuse"], truth["diffuse"], on_object)
                row["diffuse"] = {
                    "psnr_db": psnr,
                    "max_error": err,
                    "peak": float(truth["diffuse"][on_object].max()),
                }
                row["color"] = row["diffuse"]
                psnr, err = ground_truth.psnr(prt["floor_ratio"], truth["floor_ratio"], on_floor)
                row["floor_ratio"] = {"psnr_db": psnr, "max_error": err}
                rows.append(row)
                print(json.dumps(row), file=sys.stderr, flush=True)
    result = {
        "command": "benchmarks/accuracy_render.py " + " ".join(argv or sys.argv[1:]),
        "size": args.size,
        "quadrature": [args.quadrature, 2 * args.quadrature],
        "asset": {
            "resolution": asset.resolution,
            "components": int(asset.ssdf_basis.shape[0]),
            "floor_runs": int(len(asset.floor_runs)),
        },
        "machine": _common.machine(),
        "rows": rows,
    }
    _common.write_json(args.output, result)
    print_table(rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
