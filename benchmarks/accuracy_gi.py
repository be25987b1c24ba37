"""Global illumination (``prtar.render.indirect``) against Mitsuba 3's path tracer, per bounce
count, on held-out scenes: the object's relative RMS and the floor ratio's MAE.

Each model as ``prtar precompute`` makes it (R = 32), Lambert 0.8 (Blinn-Phong kd 0.8, ks 0:
Mitsuba's ``diffuse``, exact), on a Lambert floor of albedo 0.5, at ``prtar validate``'s
default camera (azimuth −60°, elevation 30°), 192²:

- Mitsuba ``path`` at depth −1 (every bounce: "GI") and 2 (direct light), as the mean of two
  half-spp renders whose difference gives its noise; prtar's errors have that noise
  subtracted in quadrature;
- prtar numpy (2 × 2 samples) with ``floor_albedo=0.5`` at 0, 1, 2, 3 and 6 bounces against
  Mitsuba GI, and with a black floor (``floor_albedo=None``: the direct light) against
  Mitsuba direct;
- the object region's linear relative RMS (composited over Mitsuba's background as
  ``prtar validate`` does) and the floor ratio's MAE per channel, mean of the channels, on
  ``prtar validate``'s floor region.

    .venv/bin/python benchmarks/accuracy_gi.py [--models bunny suzi] [--lights city studio]
        [--spp 128]     # → results/accuracy_gi.json
"""

from __future__ import annotations

import argparse
import json

import numpy as np

import _common

BOUNCES = (0, 1, 2, 3, 6)
FLOOR_ALBEDO = 0.5


def _denoised(error: float, noise: float) -> float:
    return float(np.sqrt(max(error * error - noise * noise, 0.0)))


def scene(asset, light, spp: int, size: int = 192) -> dict:
    """Every row of the module docstring for one asset and light."""
    from prtar.materials.material import BlinnPhong
    from prtar.render import reference
    from prtar.render.geometry import asset_mesh
    from prtar.render.settings import Shading
    from prtar.validate import compare, metrics
    from prtar.validate import mitsuba_scene as ms

    material = BlinnPhong(kd=0.8, ks=0.0)
    v, f, n, _ = asset_mesh(asset)
    env = np.asarray(light.environment, np.float32)
    camera = compare.default_camera(v, size)
    refs = {}
    for name, depth in (("direct", ms.DIRECT_DEPTH), ("gi", ms.GI_DEPTH)):
        mean, a, b = compare._mitsuba_pair(camera, v, f, n, env, material, spp, depth, None)
        refs[name] = (mean, a, b)
    regions = compare.regions_for(
        camera, v, f, refs["direct"][0].alpha, compare.floor_half_size_for(v)
    )
    obj, floor = refs["gi"][0].alpha >= 0.5, regions["floor"]
    scene_ = reference.Scene.from_asset(asset, material)

    def row(albedo, bounces, against):
        mean, a, b = refs[against]
        img = reference.render(
            asset, light, material, camera, samples=2, scene=scene_, floor_albedo=albedo,
            shading=Shading(specular_aa="off", bounces=bounces),
        )  # fmt: skip
        composite = (
            img["color"] + (1 - img["alpha"][..., None]) * img["floor_ratio"] * mean.background
        )
        error = metrics.compare(composite, mean.composite, obj)["rel_rmse"]
        noise = metrics.compare(a.composite, b.composite, obj)["rel_rmse"] / 2
        ratio = metrics.floor_ratio_mae(img["floor_ratio"], mean.floor_ratio, floor)
        ratio_noise = metrics.floor_ratio_mae(a.floor_ratio, b.floor_ratio, floor) / 2
        return {
            "object_rel_rms": _denoised(error, noise),
            "object_rel_rms_raw": float(error),
            "mitsuba_noise_rel_rms": float(noise),
            "floor_ratio_mae": float(np.mean(ratio)),
            "floor_ratio_mae_raw_rgb": [float(x) for x in ratio],
            "mitsuba_noise_floor_ratio_mae": float(np.mean(ratio_noise)),
            "floor_ratio_max": float(img["floor_ratio"][floor].max()),
        }

    out = {"direct: black floor vs mitsuba direct": row(None, 0, "direct")}
    for k in BOUNCES:
        out[f"gi: bounces={k} vs mitsuba GI"] = row(FLOOR_ALBEDO, k, "gi")
    out["mitsuba GI floor_ratio_max"] = float(refs["gi"][0].floor_ratio[floor].max())
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models", nargs="+", default=["bunny", "suzi"])
    parser.add_argument("--lights", nargs="+", default=["city", "studio"])
    parser.add_argument("--spp", type=int, default=128)
    parser.add_argument("--out", default=str(_common.RESULTS / "accuracy_gi.json"))
    args = parser.parse_args()

    from prtar import data, lighting, visibility

    result = {
        "machine": _common.machine("scipy", "mitsuba"),
        "spp": args.spp,
        "floor_albedo": FLOOR_ALBEDO,
        "scenes": {},
    }
    for model in args.models:
        mesh = visibility.load_mesh(data.path(f"{model}.glb"))
        asset = visibility.precompute(mesh, progress=False)
        for name in args.lights:
            light = lighting.from_environment(data.path(f"{name}.exr"))
            key = f"{model} / {name}"
            result["scenes"][key] = scene(asset, light, args.spp)
            print(key, json.dumps(result["scenes"][key], indent=1), flush=True)
    with open(args.out, "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
