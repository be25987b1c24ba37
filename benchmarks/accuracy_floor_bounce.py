"""The floor's bounce light (issue 20, first piece) on the sample bunny: what it adds and how
much closer it brings prtar to Mitsuba 3's global illumination.

The bunny as ``prtar precompute src/prtar/data/bunny.glb`` makes it (R = 32), Lambert 0.8
(Blinn-Phong kd 0.8, ks 0: Mitsuba's ``diffuse``, exact), a floor of albedo 0.5, per light:

- per vertex, the floor bounce's irradiance against the direct diffuse irradiance (luminance,
  summed over the vertices facing down n_z < −0.5, down n_z < 0, up n_z > 0.9, all);
- ``prtar validate``'s default camera (azimuth −60°, elevation 30°) and a low one (5°) at
  192²: prtar numpy (2 × 2 samples) with a black floor and with ``floor_albedo=0.5``,
  composited over Mitsuba's background as ``prtar validate`` does, against Mitsuba's path
  tracer at depth 2 (direct) and −1 (GI), the object region, linear relative RMS.

    .venv/bin/python benchmarks/accuracy_floor_bounce.py [--asset bunny.prtar] [--spp 64]
        [--lights city studio]     # → results/accuracy_floor_bounce.json
"""

from __future__ import annotations

import argparse
import json

import numpy as np

import _common

LUMINANCE = np.array([0.2126, 0.7152, 0.0722])


def vertex_gains(asset, light) -> dict:
    """The bounce / direct diffuse irradiance over groups of vertices (module docstring)."""
    from prtar.render import reference, shading

    scene = reference.Scene.from_asset(asset)
    split = scene.hybrid_light(light)
    normals = np.asarray(asset.normals, float)
    direct = shading.diffuse_transfer(
        normals,
        scene.ssdf,
        scene.coefficients,
        split.lobes,
        sh_transfer=scene.sh_transfer,
        residual_sh=split.residual_sh,
    )
    bounce = scene.floor_bounce(split, 0.5)
    d, b = direct @ LUMINANCE, bounce @ LUMINANCE
    groups = {
        "n_z < -0.5": normals[:, 2] < -0.5,
        "n_z < 0": normals[:, 2] < 0,
        "n_z > 0.9": normals[:, 2] > 0.9,
        "all": np.ones(len(normals), bool),
    }
    return {
        k: {"vertices": int(g.sum()), "bounce_over_direct": float(b[g].sum() / d[g].sum())}
        for k, g in groups.items()
    }


def images(asset, light, spp: int) -> dict:
    """Relative RMS against Mitsuba direct and GI, black floor and floor_albedo = 0.5."""
    from prtar.materials.material import BlinnPhong
    from prtar.render import reference
    from prtar.validate import compare, metrics
    from prtar.validate import mitsuba_scene as ms

    material = BlinnPhong(kd=0.8, ks=0.0)
    v, f, n = (np.asarray(a, float) for a in (asset.vertices, asset.faces, asset.normals))
    f = f.astype(np.int64)
    out = {}
    for elevation in (30.0, 5.0):
        camera = compare.default_camera(v, 192, elevation=elevation)
        refs = {
            name: ms.render(
                camera,
                v,
                f,
                n,
                light.environment,
                material,
                spp=spp,
                max_depth=depth,
                floor_albedo=0.5,
            )  # fmt: skip
            for name, depth in (("direct", ms.DIRECT_DEPTH), ("gi", ms.GI_DEPTH))
        }
        region = refs["gi"].alpha >= 0.5
        row = {
            f"mitsuba {k} object mean": float(r.composite[region].mean()) for k, r in refs.items()
        }
        for albedo in (None, 0.5):
            img = reference.render(asset, light, material, camera, samples=2, floor_albedo=albedo)
            row[f"prtar floor_albedo={albedo} object mean"] = float(img["color"][region].mean())
            for k, r in refs.items():
                composite = img["color"] + (1 - img["alpha"][..., None]) * img["floor_ratio"] * (
                    r.background
                )
                m = metrics.compare(composite, r.composite, region)
                row[f"floor_albedo={albedo} vs mitsuba {k}: rel RMS"] = m["rel_rmse"]
        out[f"elevation {elevation:g}"] = row
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--asset", help="a precomputed bunny (default: precompute it here)")
    parser.add_argument("--spp", type=int, default=64)
    parser.add_argument("--lights", nargs="+", default=["city", "studio"])
    parser.add_argument("--out", default=str(_common.RESULTS / "accuracy_floor_bounce.json"))
    args = parser.parse_args()

    from prtar import data, lighting, visibility

    if args.asset:
        asset = visibility.load(args.asset)
    else:
        asset = visibility.precompute(visibility.load_mesh(data.path("bunny.glb")), progress=False)
    result = {"machine": _common.machine("scipy", "mitsuba"), "spp": args.spp, "lights": {}}
    for name in args.lights:
        light = lighting.from_environment(data.path(f"{name}.exr"))
        result["lights"][name] = {
            "vertices": vertex_gains(asset, light),
            "images": images(asset, light, args.spp),
        }
        print(name, json.dumps(result["lights"][name], indent=1), flush=True)
    with open(args.out, "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
