"""Speed of prtar.lighting (docs/benchmarks.md, "Lighting").

    .venv/bin/python benchmarks/bench_lighting.py

On the 512×256 sample HDRIs and a 1024×768 synthetic fisheye frame, with warm-up and the
median of several runs, baselines timed in the same run:
- SG fit (lobe count by fit error, lamps as sharp lobes): cold (greedy start, growing) and
  warm (previous fit, next frame); the fixed 8-lobe fit without lamps it replaced; and that
  fixed fit by L-BFGS-B with numerical (finite-difference) gradients — the thesis took 27.9 s;
- prefilter of all 7 levels: with the kernel spectra cached (a live feed) and cold (first
  call builds them), against brute-force convolution (every source pixel for every output
  texel), timed on a sample of texels and extrapolated to all of them — the thesis: 1,931 s;
  plus the accuracy against that brute force;
- the whole update from one fisheye frame (city, studio): fisheye → environment, warm fit with
  lamp detection, the SH residual, prefilter.
Writes benchmarks/results/lighting.json with machine metadata.

BLAS threads are pinned to 1 (set before numpy loads): on this shared 2-core machine
OpenBLAS's threads make the fit's small matrix products ~8× slower.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import time  # noqa: E402

import numpy as np  # noqa: E402

import _common  # noqa: E402
from prtar import data  # noqa: E402
from prtar.lighting import envmap, fisheye, fit, light, prefilter, sh  # noqa: E402
from prtar.sg import grids  # noqa: E402

OUT = _common.RESULTS / "lighting.json"


def sh2_error(env, normals, reference):
    c = sh.project_equirect(env, 3)
    return fit.relative_rms(sh.irradiance(c, normals), reference)


def bench_fit(envs: dict) -> dict:
    out = {}
    normals = grids.fibonacci_directions(2000)
    for name, env in envs.items():
        reference = fit.map_irradiance(env, normals)
        cold = fit.fit_sg(env)
        following = np.roll(env, 1, axis=1) * 1.01  # the next frame: turned 0.7°, 1 % brighter
        warm = fit.fit_sg(following, previous=cold.lobes, previous_lamps=cold.lamps)
        t = time.perf_counter()
        numeric = fit.fit_sg(env, lobes=8, lamps=False, numerical_gradient=True)
        numeric_s = time.perf_counter() - t
        out[name] = {
            "cold": _common.timeit(lambda env=env: fit.fit_sg(env), repeat=5),
            "warm": _common.timeit(
                lambda f=following, c=cold: fit.fit_sg(f, previous=c.lobes, previous_lamps=c.lamps)
            ),
            "lobes": len(cold.lobes),
            "lamp_lobes": cold.lamps,
            "fixed_8_no_lamps": _common.timeit(
                lambda env=env: fit.fit_sg(env, lobes=8, lamps=False), repeat=5
            ),
            "baseline_numerical_gradient": {
                "seconds": numeric_s,
                "evaluations": numeric.evaluations,
                "iterations": numeric.iterations,
            },
            "cold_iterations": cold.iterations,
            "cold_evaluations": cold.evaluations,
            "warm_iterations": warm.iterations,
            "irradiance_error_sg_cold": fit.relative_rms(
                fit.sg_irradiance(cold.lobes, normals), reference
            ),
            "irradiance_error_sg_warm": fit.relative_rms(
                fit.sg_irradiance(warm.lobes, normals),
                fit.map_irradiance(following, normals),
            ),
            "irradiance_error_sg_numerical_gradient": fit.relative_rms(
                fit.sg_irradiance(numeric.lobes, normals), reference
            ),
            "irradiance_error_sh2": sh2_error(env, normals, reference),
            "irradiance_normals": len(normals),
            "lobe_sharpness": [round(float(s), 2) for s in cold.lobes.sharpness],
        }
    return out


def bench_prefilter(envs: dict, rng) -> dict:
    out = {}
    for name, env in envs.items():
        # cold: the kernels built, not read from the process's or the disk's cache
        prefilter._level_kernels.cache_clear()
        prefilter._cube_maps.cache_clear()
        saved = os.environ.get("PRTAR_CACHE")
        os.environ["PRTAR_CACHE"] = "off"
        t = time.perf_counter()
        levels = prefilter.prefilter(env)
        cold_s = time.perf_counter() - t
        if saved is None:
            del os.environ["PRTAR_CACHE"]
        else:
            os.environ["PRTAR_CACHE"] = saved
        warm = _common.timeit(lambda env=env: prefilter.prefilter(env), repeat=5)
        texels = sum(6 * level.shape[1] ** 2 for level in levels)
        # Brute force: every source pixel for each output texel, timed on a sample.
        sample = rng.normal(size=(256, 3))
        sample /= np.linalg.norm(sample, axis=1, keepdims=True)
        t = time.perf_counter()
        for s in prefilter.SHARPNESS_LEVELS:
            prefilter.brute_force(env, sample, float(s))
        per_texel = (time.perf_counter() - t) / (len(sample) * len(prefilter.SHARPNESS_LEVELS))
        accuracy = {}
        h = env.shape[0]
        for s in prefilter.SHARPNESS_LEVELS:
            lh = prefilter.level_height(float(s), h)
            grid = prefilter.prefilter_level(env, float(s), lh)
            d = grids.equirect_directions(lh, 2 * lh).reshape(-1, 3)
            idx = rng.choice(len(d), size=min(len(d), 500), replace=False)
            ref = prefilter.brute_force(env, d[idx], float(s))
            grid_rel = np.abs(grid.reshape(-1, 3)[idx] - ref) / ref
            v = rng.normal(size=(500, 3))
            v /= np.linalg.norm(v, axis=1, keepdims=True)
            ref_v = prefilter.brute_force(env, v, float(s))
            got_v = prefilter.lookup(levels, v, float(s))
            rel_v = np.abs(got_v - ref_v) / ref_v
            accuracy[f"{s:g}"] = {
                "grid_height": lh,
                "cube_resolution": int(levels[list(prefilter.SHARPNESS_LEVELS).index(s)].shape[1]),
                "max_rel_error_at_level_grid": float(grid_rel.max()),
                "lookup_random_dirs_median_rel": float(np.median(rel_v)),
                "lookup_random_dirs_p99_rel": float(np.percentile(rel_v, 99)),
                "lookup_random_dirs_max_rel": float(rel_v.max()),
            }
        out[name] = {
            "cached_kernels": warm,
            "cold_first_call_s": cold_s,
            "texels_all_levels": texels,
            "baseline_brute_force_per_texel_s": per_texel,
            "baseline_brute_force_extrapolated_s": per_texel * texels,
            "accuracy_vs_brute_force": accuracy,
        }
    return out


def bench_fisheye_update(env: np.ndarray, working_height: int) -> dict:
    frame = fisheye.environment_to_fisheye(env, size=(1024, 768))
    to_fisheye = _common.timeit(lambda: fisheye.environment_to_fisheye(env, size=(1024, 768)))
    first = light.from_environment(
        fisheye.fisheye_to_environment(frame, height=working_height),
        working_height=working_height,
    )
    frames = [np.roll(frame, k, axis=1) * (1 + 0.01 * k) for k in range(1, 4)]
    state = {"light": first, "k": 0}

    def update():
        f = frames[state["k"] % len(frames)]
        state["k"] += 1
        env_m = fisheye.fisheye_to_environment(f, height=working_height)
        state["light"] = light.from_environment(
            env_m, previous=state["light"], working_height=working_height
        )

    parts = {
        "convert": _common.timeit(
            lambda: fisheye.fisheye_to_environment(frame, height=working_height)
        ),
        "warm_fit": _common.timeit(
            lambda: fit.fit_sg(
                first.environment * 1.01,
                previous=first.lobes,
                previous_lamps=first.source["lamp_lobes"],
            )
        ),
        "prefilter": _common.timeit(lambda: prefilter.prefilter(first.environment), repeat=5),
    }
    n = grids.fibonacci_directions(1000)
    return {
        "frame": [768, 1024],
        "working_height": working_height,
        "environment_to_fisheye_1024x768": to_fisheye,
        "whole_update": _common.timeit(update, repeat=7),
        "parts": parts,
        "irradiance_error_after_updates": fit.relative_rms(
            state["light"].irradiance(n), fit.map_irradiance(state["light"].environment, n)
        ),
    }


def machine() -> dict:
    return _common.machine("scipy", "cv2", openblas_threads=os.environ.get("OPENBLAS_NUM_THREADS"))


def main() -> int:
    rng = np.random.default_rng(11)
    from prtar.sg import cosine

    t = time.perf_counter()
    cosine.default_table()  # one-time per process; the fit's irradiance operator
    table_s = time.perf_counter() - t
    envs = {n: envmap.read_environment(data.path(f"{n}.exr")) for n in data.HDRIS}
    results = {
        "machine_start": machine(),
        "cosine_table_build_s": table_s,
        "fit": bench_fit(envs),
        "prefilter": bench_prefilter(envs, rng),
        "fisheye_update": {
            f"{name}_working_height_{h}": bench_fisheye_update(envs[name], h)
            for name in ("city", "studio")
            for h in (256, 128)
        },
    }
    results["machine_end"] = machine()
    _common.write_json(OUT, results, indent=2)
    for name, r in results["fit"].items():
        print(
            f"fit {name}: cold {r['cold']['median_s'] * 1e3:.0f} ms, warm "
            f"{r['warm']['median_s'] * 1e3:.1f} ms, numerical-gradient baseline "
            f"{r['baseline_numerical_gradient']['seconds']:.2f} s; irradiance error SG "
            f"{r['irradiance_error_sg_cold']:.2%} vs SH-L2 {r['irradiance_error_sh2']:.2%}"
        )
    for name, r in results["prefilter"].items():
        worst = max(a["max_rel_error_at_level_grid"] for a in r["accuracy_vs_brute_force"].values())
        print(
            f"prefilter {name}: {r['cached_kernels']['median_s'] * 1e3:.0f} ms (cold "
            f"{r['cold_first_call_s']:.2f} s), brute force ≈ "
            f"{r['baseline_brute_force_extrapolated_s']:.0f} s; max rel error {worst:.2%}"
        )
    for key, u in results["fisheye_update"].items():
        print(f"fisheye update ({key}): {u['whole_update']['median_s'] * 1e3:.0f} ms per frame")
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
