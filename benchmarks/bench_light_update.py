"""The per-frame light update of a live fisheye feed (docs/benchmarks.md, "Lighting").

    .venv/bin/python benchmarks/bench_light_update.py

For the city and studio maps seen through a synthetic 1024×768 185° fisheye frame: fisheye →
128-row working map → ``from_environment(previous=...)`` (lamp detection, warm SG fit, SH
residual, prefilter), as ``prtar live`` runs it, for the lobe count chosen by fit error and for
a fixed 8; then, on the renderer's worker thread, the light's hybrid split for the bunny
(``prtar.render.hybrid``: the SSDF/SH shares fitted to its 512-vertex visibility sample).
Median of 9 updates (after 2 warm-up ones) of wall time and of this process's CPU time: BLAS
is pinned to one thread, so on a machine loaded by others the CPU time is what the update
costs when the 2 cores are free. Writes benchmarks/results/light_update.json.

``--floor-albedo A`` (issue 20) adds, on the city map's lights (by fit error), the renderer's
CPU half of the update with global illumination: ``GLRenderer.prepare_light`` (split, level
packing, the floor's ratio grid and ``prtar.render.indirect.solve``'s bounces) without a floor
albedo and with ``A``, in the still and the camera-rate presets (``settings.STILL``,
``CPU_CAMERA_RATE``), the whole ``update_light`` (with the GL upload) beside it, and
``indirect.solve`` alone (the split light and the floor lighting made beforehand): wall
median of 9 after 2 warm-ups (``_common.timeit``) and the CPU median. ``--out`` names the
JSON, ``--lights`` the maps.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402

import numpy as np  # noqa: E402

import _common  # noqa: E402
from prtar import data  # noqa: E402
from prtar.lighting import envmap, fisheye, light  # noqa: E402

HEIGHT = light.LIVE_WORKING_HEIGHT


def _bunny_sample():
    from prtar import visibility
    from prtar.render import hybrid

    mesh = visibility.load_mesh(data.path("bunny.glb"), height=0.2)
    asset = visibility.precompute(mesh, progress=False)
    sample = hybrid.HybridSample.from_asset(asset)
    hybrid.map_transfer(sample)  # built once per asset, not per light
    return sample, asset


def _timed(f) -> dict:
    """``_common.timeit`` of ``f`` (9 after 2 warm-ups), ms, with the CPU median beside it."""
    cpu = []

    def g():
        c = time.process_time()
        f()
        cpu.append(time.process_time() - c)

    t = _common.timeit(g, repeat=9, warmup=2)
    return {
        "wall_median_ms": round(t["median_s"] * 1e3, 2),
        "wall_min_ms": round(t["min_s"] * 1e3, 2),
        "wall_max_ms": round(t["max_s"] * 1e3, 2),
        "cpu_median_ms": round(statistics.median(cpu[2:]) * 1e3, 2),
    }


def gi_update(asset, lights, albedo: float) -> dict:
    """The renderer's light update with and without global illumination (module docstring);
    ``lights``: three lights, taken in turn (a new light every call, as a live feed gives)."""
    from prtar import materials
    from prtar.render import indirect, settings, shading
    from prtar.render.gl.renderer import GLRenderer, create_context

    material = materials.for_asset(asset)
    ctx = create_context()
    out = {"floor_albedo": albedo}
    for preset in (settings.STILL, settings.CPU_CAMERA_RATE):
        for a in (None, albedo):
            r = GLRenderer(
                asset, lights[0], material, 64, 64, ctx=ctx,
                shading=preset.shading, sampling=preset.sampling, floor_albedo=a,
            )  # fmt: skip
            turn = iter(range(10**9))
            key = f"{preset.name}, floor_albedo {a}"
            row = {
                "prepare_light": _timed(lambda r=r, t=turn: r.prepare_light(lights[next(t) % 3])),
                "update_light": _timed(lambda r=r, t=turn: r.update_light(lights[next(t) % 3])),
            }
            if a is not None:
                split = r._within_budget(lights[0])
                lighting = shading.floor_lighting(r.asset, split, r.floor.world_to_local)
                sample_asset, mat = r._indirect

                def solve(split=split, lighting=lighting, sa=sample_asset, mat=mat, r=r, a=a):
                    indirect.solve(
                        sa, split, mat, a, r.shading.bounces, r.cosine, lighting=lighting
                    )

                row["indirect_solve"] = _timed(solve)
                row["bounces"] = r.shading.bounces
            out[key] = row
            print(f"{key}: {row}", flush=True)
            r.release()
    return out


def main() -> int:
    from prtar.render import hybrid

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--floor-albedo", type=float, default=None, help="also time GI (issue 20)")
    ap.add_argument("--lights", default="city,studio")
    ap.add_argument("--out", default="light_update.json")
    args = ap.parse_args()
    out = {"machine_start": _common.machine("scipy", "cv2"), "working_height": HEIGHT}
    sample, asset = _bunny_sample()
    for name in args.lights.split(","):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            env = envmap.read_environment(data.path(f"{name}.exr"))
        frame = fisheye.environment_to_fisheye(env, size=(1024, 768))
        frames = [np.roll(frame, k, axis=1) * (1 + 0.01 * k) for k in range(1, 4)]
        for label, lobes in (("by fit error", None), ("fixed 8", 8)):
            env0 = fisheye.fisheye_to_environment(frame, height=HEIGHT)
            state = {"light": light.from_environment(env0, lobes=lobes, working_height=HEIGHT)}

            def update(f, lobes=lobes, state=state):
                e = fisheye.fisheye_to_environment(f, height=HEIGHT)
                state["light"] = light.from_environment(
                    e, lobes=lobes, previous=state["light"], working_height=HEIGHT
                )

            for f in frames[:2]:
                update(f)
            cpu, wall = [], []
            for i in range(9):
                c, w = time.process_time(), time.perf_counter()
                update(frames[i % 3])
                cpu.append(time.process_time() - c)
                wall.append(time.perf_counter() - w)
            lt = state["light"]
            split_cpu, split_wall = [], []
            for _ in range(9):
                c, w = time.process_time(), time.perf_counter()
                hybrid.hybrid_light(lt, sample)
                split_cpu.append(time.process_time() - c)
                split_wall.append(time.perf_counter() - w)
            row = {
                "lobes": len(lt.lobes),
                "lamp_lobes": lt.source["lamp_lobes"],
                "cpu_median_ms": round(statistics.median(cpu) * 1e3, 1),
                "wall_median_ms": round(statistics.median(wall) * 1e3, 1),
                "hybrid_split_cpu_median_ms": round(statistics.median(split_cpu) * 1e3, 1),
                "hybrid_split_wall_median_ms": round(statistics.median(split_wall) * 1e3, 1),
            }
            out[f"{name}, {label}"] = row
            print(f"{name}, {label}: {row}", flush=True)
            if args.floor_albedo is not None and name == "city" and lobes is None:
                lights = []
                for f in frames:
                    update(f)
                    lights.append(state["light"])
                out["gi, city"] = gi_update(asset, lights, args.floor_albedo)
    out["machine_end"] = _common.machine()
    print(f"wrote {_common.write_json(args.out, out)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
