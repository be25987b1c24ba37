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
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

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
    return sample


def main() -> int:
    from prtar.render import hybrid

    out = {"machine_start": _common.machine("scipy", "cv2"), "working_height": HEIGHT}
    sample = _bunny_sample()
    for name in ("city", "studio"):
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
    out["machine_end"] = _common.machine()
    print(f"wrote {_common.write_json('light_update.json', out)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
