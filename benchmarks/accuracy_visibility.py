"""Visibility precompute accuracy: PCA reconstruction error of the bunny's SSDFs against K.

For the sample bunny at R = 32 (floor on): the exact SSDFs of every vertex and of the
64 × 64 floor receiver, then PCA with K components; per K the RMS angle error (radians)
and the share of (point, direction) entries whose reconstructed sign — the visibility the
renderer sees at a lobe axis — is wrong. Also the exactness of the fast SSDF against the
brute-force definition on small grids, and the float16 storage error.

Usage: .venv/bin/python benchmarks/accuracy_visibility.py [--out FILE.json]
"""

from __future__ import annotations

import argparse

import numpy as np

import _common

KS = (1, 2, 4, 8, 12, 16, 24, 32, 48)
R = 32


def main() -> int:
    from prtar import data
    from prtar.sg import grids
    from prtar.visibility import Occluder, floor_grid, load_mesh, pca
    from prtar.visibility.rows import visibility_ssdf
    from prtar.visibility.ssdf import ssdf, ssdf_brute_force

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="benchmarks/results/accuracy_visibility.json")
    args = parser.parse_args()

    mesh = load_mesh(data.path("bunny.glb"))
    occ = Occluder(mesh.vertices, mesh.faces, floor=True)
    vertex, _ = visibility_ssdf(occ, mesh.vertices, mesh.normals, R)
    fp, _ = floor_grid(mesh.vertices)
    floor, _ = visibility_ssdf(occ, fp, np.broadcast_to([0.0, 0, 1], fp.shape), R)
    result = {"resolution": R, "vertices": len(vertex), "floor_points": len(floor)}
    for name, x in (("vertices", vertex), ("floor", floor)):
        rows = []
        for k in KS:
            fit = pca.fit(x, components=k)
            rows.append({"K": k, "rms_rad": fit.rms_error, "sign_flips": fit.sign_flips})
            print(
                f"{name} K={k:2d}: RMS {fit.rms_error:.4f} rad, flips {100 * fit.sign_flips:.2f} %"
            )
        auto = pca.fit(x)
        result[name] = {
            "by_K": rows,
            "default": {
                "target_rad": pca.DEFAULT_ERROR_TARGET,
                "K": len(auto.basis),
                "rms_rad": auto.rms_error,
                "sign_flips": auto.sign_flips,
            },
            "rms_ssdf_rad": float(np.sqrt(np.mean(x.astype(np.float64) ** 2))),
        }
        print(f"{name} default: K = {len(auto.basis)}, RMS {auto.rms_error:.4f} rad")

    # exactness: the fast kernel against every-pair brute force on small grids
    rng = np.random.default_rng(0)
    worst = 0.0
    for r in (2, 3, 4, 5, 8):
        dirs = grids.cube_directions(r).reshape(-1, 3)
        axes = rng.normal(size=(200, 3))
        vis = (dirs @ axes.T > rng.uniform(-0.8, 0.8, 200)).T | (rng.random((200, len(dirs))) < 0.1)
        worst = max(worst, float(np.abs(ssdf(vis, r) - ssdf_brute_force(vis, dirs)).max()))
    result["fast_vs_brute_force_max_abs_rad"] = worst
    f16 = np.abs(vertex.astype(np.float16).astype(np.float32) - vertex).max()
    result["float16_storage_max_abs_rad"] = float(f16)
    print(f"fast SSDF vs brute force: max |Δ| {worst:.2e} rad; float16 storage {f16:.2e} rad")
    out = _common.write_json(args.out, result)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
