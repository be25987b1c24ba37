"""Speed of prtar.sg's per-lobe kernels (docs/benchmarks.md, "Spherical Gaussians").

    .venv/bin/python benchmarks/bench_sg.py

Times, on the CPU (numpy), with warm-up and the median of several runs:
- irradiance of m normals from n SG lights: the accurate table route
  (``prtar.sg.cosine.irradiance``) against its baseline, the thesis's single cosine SG
  (``irradiance_cosine_sg``), and Hill's fit;
- the visible fraction f_h/∫G: table lookup against the exact 1-D integral;
- building each default table once.
Writes benchmarks/results/sg.json with machine metadata.
"""

from __future__ import annotations

import os
import time

import numpy as np

import _common
from prtar.sg import cosine as cos
from prtar.sg import visibility as vis

OUT = _common.RESULTS / "sg.json"


def main() -> int:
    rng = np.random.default_rng(7)
    results = {}

    t = time.perf_counter()
    vis.FhTable.compute()
    results["build FhTable 257x96"] = {"seconds": time.perf_counter() - t}
    t = time.perf_counter()
    cos.CosineTable.compute()
    results["build CosineTable 129x96"] = {"seconds": time.perf_counter() - t}
    vis.default_table()
    cos.default_table()

    m, n = 100_000, 8
    normals = rng.normal(size=(m, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    axes = rng.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    lam = np.exp(rng.uniform(np.log(1), np.log(1e3), n))
    amp = rng.uniform(0, 2, (n, 3))
    pairs = m * n
    for name, f in (
        ("irradiance, cosine SG (baseline)", cos.irradiance_cosine_sg),
        ("irradiance, table (accurate)", cos.irradiance),
        ("irradiance, Hill's fit", cos.irradiance_hill),
    ):
        r = _common.timeit(lambda f=f: f(normals, axes, lam, amp))
        r["pairs"] = pairs
        r["ns_per_pair"] = 1e9 * r["median_s"] / pairs
        results[f"{name}, {m} normals x {n} RGB lobes"] = r

    k = 1_000_000
    theta = rng.uniform(-np.pi, np.pi, k)
    sharp = np.exp(rng.uniform(np.log(0.1), np.log(1e5), k))
    r = _common.timeit(lambda: vis.visible_fraction(theta, sharp))
    r["ns_per_point"] = 1e9 * r["median_s"] / k
    results[f"visible fraction, table lookup, {k} points"] = r
    k2 = 2_000
    r = _common.timeit(
        lambda: vis.visible_fraction_exact(theta[:k2], sharp[:k2]), repeat=3, warmup=1
    )
    r["ns_per_point"] = 1e9 * r["median_s"] / k2
    results[f"visible fraction, exact 1-D integral, {k2} points"] = r

    results["metadata"] = _common.machine(
        command=".venv/bin/python benchmarks/bench_sg.py",
        note="shared machine, loaded by other jobs while measuring",
    )
    _common.write_json(OUT, results, indent=2)
    for key, r in results.items():
        if key == "metadata":
            continue
        if "median_s" in r:
            extra = r.get("ns_per_pair", r.get("ns_per_point"))
            print(f"{key}: median {1e3 * r['median_s']:.1f} ms ({extra:.0f} ns each)")
        else:
            print(f"{key}: {r['seconds']:.2f} s")
    print(f"load average {os.getloadavg()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
