"""Accuracy of prtar.lighting (docs/accuracy.md, "Lighting").

    .venv/bin/python benchmarks/accuracy_lighting.py

- Diffuse light: relative RMS irradiance error at 2,000 Fibonacci normals against brute-force
  quadrature of each 512×256 map (every pixel) — the 18 HDRIs of ``@pmndrs/assets``, fetched
  by ``_hdris.fetch`` (npm) — for the light ``prtar light`` makes (lobe count by fit error,
  lamps as sharp lobes), the same with its SH residual (the hybrid the renderer shades), the
  old fixed 8-lobe fit without lamp detection, and order-2 SH (Ramamoorthi & Hanrahan)
  projected from the same map.
- Fisheye round trip: the map → a 1024×768 185° fisheye frame (each lens model, a 20°
  tilt) → back to a 256-row map; error over the directions the lens covers.
- Specular prefilter: level values at their grid directions, and lookups (cube map, bilinear)
  at random directions, against the brute-force kernel-weighted mean over every source pixel.
Writes benchmarks/results/accuracy_lighting.json.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


import numpy as np  # noqa: E402

import _common  # noqa: E402
from _hdris import KINDS, fetch  # noqa: E402
from prtar import data  # noqa: E402
from prtar.lighting import envmap, fisheye, fit, prefilter, sh  # noqa: E402
from prtar.lighting.light import from_environment  # noqa: E402
from prtar.sg import grids  # noqa: E402

OUT = _common.RESULTS / "accuracy_lighting.json"


def main() -> int:
    rng = np.random.default_rng(5)
    import warnings

    envs = {n: envmap.read_environment(data.path(f"{n}.exr")) for n in data.HDRIS}
    normals = grids.fibonacci_directions(2000)
    results = {"irradiance": {}, "fisheye_round_trip": {}, "prefilter": {}}
    for name, path in fetch().items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the ringing clamp's note
            env = envmap.read_environment(path)
        ref = fit.map_irradiance(env, normals)
        c = sh.project_equirect(env, 3)
        light = from_environment(env)
        fixed = fit.fit_sg(env, lobes=8, lamps=False).lobes
        results["irradiance"][name] = {
            "kind": KINDS.get(name, ""),
            "sg": fit.relative_rms(light.irradiance(normals, hybrid=False), ref),
            "hybrid": fit.relative_rms(light.irradiance(normals), ref),
            "sg8_fixed": fit.relative_rms(fit.sg_irradiance(fixed, normals), ref),
            "sh2": fit.relative_rms(sh.irradiance(c, normals), ref),
            "lobes": len(light.lobes),
            "lamp_lobes": light.source["lamp_lobes"],
            "max_sharpness": float(light.lobes.sharpness.max()),
            "fit_seconds": light.source["fit_seconds"],
        }
    tilt = np.radians(20.0)
    rot = np.array([[1, 0, 0], [0, np.cos(tilt), -np.sin(tilt)], [0, np.sin(tilt), np.cos(tilt)]])
    env = envs["city"]
    truth = envmap.resample_equirect(env, 256)
    d = grids.equirect_directions(256, 512) @ rot
    covered = np.degrees(np.arccos(np.clip(d[..., 2], -1, 1))) < 90.0
    for lens in fisheye.LENS_MODELS:
        frame = fisheye.environment_to_fisheye(env, lens, 185.0, fisheye_to_marker=rot)
        back = fisheye.fisheye_to_environment(frame, lens, 185.0, fisheye_to_marker=rot)
        err = np.abs(back - truth)[covered]
        rel = err / np.maximum(truth[covered], 1e-3)
        results["fisheye_round_trip"][lens] = {
            "mean_abs_over_mean": float(err.mean() / truth[covered].mean()),
            "median_rel": float(np.median(rel)),
            "p99_rel": float(np.percentile(rel, 99)),
        }
    for name, env in envs.items():
        levels = prefilter.prefilter(env)
        per_level = {}
        for i, s in enumerate(prefilter.SHARPNESS_LEVELS):
            lh = prefilter.level_height(float(s), env.shape[0])
            grid = prefilter.prefilter_level(env, float(s), lh)
            gd = grids.equirect_directions(lh, 2 * lh).reshape(-1, 3)
            idx = rng.choice(len(gd), size=min(len(gd), 1000), replace=False)
            ref = prefilter.brute_force(env, gd[idx], float(s))
            v = rng.normal(size=(1000, 3))
            v /= np.linalg.norm(v, axis=1, keepdims=True)
            ref_v = prefilter.brute_force(env, v, float(s))
            rel_v = np.abs(prefilter.lookup(levels, v, float(s)) - ref_v) / ref_v
            per_level[f"{s:g}"] = {
                "grid_height": lh,
                "cube_resolution": int(levels[i].shape[1]),
                "grid_max_rel": float(np.max(np.abs(grid.reshape(-1, 3)[idx] - ref) / ref)),
                "lookup_median_rel": float(np.median(rel_v)),
                "lookup_p99_rel": float(np.percentile(rel_v, 99)),
                "lookup_max_rel": float(rel_v.max()),
            }
        results["prefilter"][name] = per_level
    _common.write_json(OUT, results, indent=2)
    print("| HDRI | kind | lobes (lamps) | SG | SG + SH residual | SG-8 fixed, no lamps | SH-L2 |")
    print("|---|---|---|---|---|---|---|")
    for name, r in results["irradiance"].items():
        print(
            f"| {name} | {r['kind']} | {r['lobes']} ({r['lamp_lobes']}) | {r['sg']:.2%} | "
            f"{r['hybrid']:.2%} | {r['sg8_fixed']:.2%} | {r['sh2']:.2%} |"
        )
    for lens, r in results["fisheye_round_trip"].items():
        print(
            f"fisheye {lens}: mean |err|/mean {r['mean_abs_over_mean']:.2%}, "
            f"median rel {r['median_rel']:.2%}, p99 {r['p99_rel']:.1%}"
        )
    for name, per in results["prefilter"].items():
        print(
            f"prefilter {name}: grid max "
            + ", ".join(f"{k}: {v['grid_max_rel']:.2%}" for k, v in per.items())
        )
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
