"""Visibility precompute speed: mesh → rays → SSDF → PCA → asset, at R = 32 (issue 4).

Cases (each in its own child process, so its peak memory is its own):
- ``bunny``: the sample bunny, 2,826 vertices;
- ``remesh5734``: the bunny subdivided once (11,298 vertices) and simplified with
  fast-simplification to the thesis's 5,734 vertices;
- ``big``: the bunny subdivided three times (180k vertices) and simplified to ~100k.

Per case: a warm-up precompute on a 64-vertex submesh (loads the numba kernel from its disk
cache), then the median of ``--repeats`` full precomputes (the default floor receiver: 96 × 96
points, extent 4; floor pass first, its PCA beside the vertex pass) with the stage split
(rays / SSDF / PCA / write), the process CPU time, and the peer: the raw Embree time for the
same rays, cast by one bare ``EmbreeScene.run`` per 256 points with the arrays prepared
outside the timer. Peak memory: ``resource.getrusage`` of the child.

Usage: .venv/bin/python benchmarks/bench_precompute.py [--cases bunny,remesh5734,big]
       [--repeats 3] [--out benchmarks/results/precompute.json]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import _common

CASES = ("bunny", "remesh5734", "big")
RESOLUTION = 32


def make_mesh(case: str):
    from prtar import data
    from prtar.visibility import load_mesh

    if case == "bunny":
        return load_mesh(data.path("bunny.glb"))
    return remeshed_bunny(5734 if case == "remesh5734" else 100_000, f"bunny {case}")


def remeshed_bunny(target: int, source: str | None = None):
    """The sample bunny subdivided until it has at least ``target`` vertices, then simplified
    with fast-simplification to about ``target`` (a closed mesh: ~2 faces per vertex), standing
    on z = 0.  →  a placed :class:`prtar.visibility.Mesh`"""
    import fast_simplification
    import trimesh

    from prtar import data
    from prtar.visibility import Mesh, load_mesh

    bunny = load_mesh(data.path("bunny.glb"))
    tm = trimesh.Trimesh(bunny.vertices, bunny.faces, process=False)
    while len(tm.vertices) < target:
        tm = tm.subdivide()
    if len(tm.vertices) > 1.02 * target:
        # aim at 2·target faces, then correct once
        reduction = 1.0 - 2 * target / len(tm.faces)
        for _ in range(2):
            verts, faces = fast_simplification.simplify(
                tm.vertices.astype(np.float32), tm.faces.astype(np.int32), reduction
            )
            kept = len(np.unique(faces))
            reduction = 1.0 - (1.0 - reduction) * target / kept
        tm = trimesh.Trimesh(verts, faces, process=False)
        tm.remove_unreferenced_vertices()
    v = np.asarray(tm.vertices, dtype=float)
    v[:, 2] -= v[:, 2].min()  # simplification may move the lowest point: back onto z = 0
    normals = np.asarray(tm.vertex_normals, dtype=float)
    return Mesh(v, np.asarray(tm.faces), normals, source=source or f"bunny ~{target} vertices")


def raw_embree_seconds(mesh, floor_points) -> tuple[float, int]:
    """Time bare EmbreeScene.run calls over the same rays precompute casts (each batch's
    arrays built outside the timer; batches of 256 points, ~0.5M rays)."""
    from prtar.sg import grids
    from prtar.visibility import Occluder

    occ = Occluder(mesh.vertices, mesh.faces, floor=True)
    dirs = grids.cube_directions(RESOLUTION).reshape(-1, 3)
    total, rays = 0.0, 0

    def run(points, normals):
        nonlocal total, rays
        for s in range(0, len(points), 256):
            p, n = points[s : s + 256], normals[s : s + 256]
            # the same selection as Occluder.visible, without casting
            keep = (n @ dirs.T > 0) & (dirs[:, 2] >= 0)[None]
            to_c = occ.centre - p
            dist = np.linalg.norm(to_c, axis=1)
            cos_cone = np.sqrt(1 - (occ.radius / np.maximum(dist, occ.radius)) ** 2)
            toward = (to_c / dist[:, None]) @ dirs.T
            keep &= ~((dist > occ.radius)[:, None] & (toward < cos_cone[:, None]))
            pi, di = np.nonzero(keep)
            o = np.ascontiguousarray(p[pi] + occ.offset * n[pi], dtype=np.float32)
            d = np.ascontiguousarray(dirs[di], dtype=np.float32)
            t = time.perf_counter()
            occ.scene.run(o, d, query="OCCLUDED")
            total += time.perf_counter() - t
            rays += len(o)

    run(mesh.vertices, mesh.normals)
    run(floor_points, np.broadcast_to([0.0, 0.0, 1.0], floor_points.shape))
    return total, rays


def child(case: str, repeats: int) -> dict:
    from prtar.visibility import Mesh, floor_grid, precompute

    t = time.perf_counter()
    mesh = make_mesh(case)
    build_s = time.perf_counter() - t
    sub = np.unique(mesh.faces[:40])
    remap = np.full(len(mesh.vertices), -1)
    remap[sub] = np.arange(len(sub))
    warm = Mesh(mesh.vertices[sub], remap[mesh.faces[:40]], mesh.normals[sub])
    precompute(warm, resolution=RESOLUTION, floor_resolution=4, progress=False)  # warm-up

    runs = []
    for _ in range(repeats):
        cpu, wall = time.process_time(), time.perf_counter()
        asset = precompute(mesh, resolution=RESOLUTION, progress=False)
        with tempfile.TemporaryDirectory() as tmp:
            w = time.perf_counter()
            asset.save(Path(tmp) / "asset.npz")
            write_s = time.perf_counter() - w
            size = (Path(tmp) / "asset.npz").stat().st_size
        wall = time.perf_counter() - wall
        cpu = time.process_time() - cpu
        info = asset.info
        runs.append(
            {
                "wall_s": wall,
                "cpu_s": cpu,
                "write_s": write_s,
                **{f"{k}_s": v for k, v in info["timings_s"].items() if k != "wall"},
                "vertex_pass": info["vertex_timings_s"],
                "floor_pass": info["floor_timings_s"],
                "components": asset.components,
                "floor_runs": int(len(asset.floor_runs)),
                "rms_error_rad": info["rms_error_rad"],
                "sign_flips": info["sign_flips"],
                "rays": info["rays"],
                "vertex_rays": info["vertex_rays"],
                # the bounce rays (the floor-bounce W and, with global illumination, the
                # interreflection F in the vertex pass; the receivers' G in the floor pass)
                "floor_bounce_rays": info.get("floor_bounce_rays", 0),
                "floor_object_rays": info.get("floor_object_rays", 0),
                "timings_s": info["timings_s"],
                "asset_bytes": size,
            }
        )
        del asset
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # before the peer
    floor_points, _ = floor_grid(mesh.vertices)
    peer_s, peer_rays = raw_embree_seconds(mesh, floor_points)

    def med(key, sub=None):
        vals = [r[key][sub] if sub else r[key] for r in runs]
        return statistics.median(vals)

    summary = {
        "case": case,
        "vertices": int(len(mesh.vertices)),
        "faces": int(len(mesh.faces)),
        "mesh_build_s": build_s,
        "repeats": repeats,
        "median": {
            k: med(k)
            for k in (
                "wall_s",
                "cpu_s",
                "rays_s",
                "embree_s",
                "ssdf_s",
                "pca_s",
                "pca_tail_s",
                "write_s",
                "rays_cpu_s",
                "ssdf_cpu_s",
                "pca_cpu_s",
            )
        },
        "spread_wall_s": [min(r["wall_s"] for r in runs), max(r["wall_s"] for r in runs)],
        "median_vertex_pass": {k: med("vertex_pass", k) for k in runs[0]["vertex_pass"]},
        "median_floor_pass": {k: med("floor_pass", k) for k in runs[0]["floor_pass"]},
        "peer_raw_embree_s": peer_s,
        "peer_rays": peer_rays,
        "runs": runs,
        "peak_rss_mb": peak_mb,
    }
    m = summary["median"]
    summary["beyond_rays_wall_s"] = m["wall_s"] - m["rays_s"]
    summary["beyond_rays_share_of_rays"] = summary["beyond_rays_wall_s"] / m["rays_s"]
    # CPU seconds of each stage's own threads; on two free cores the ray thread, the SSDF
    # workers and the floor's PCA (beside the vertex pass) share the two cores (the ray
    # thread is one thread), then the vertices' PCA and the write follow: the wall estimate
    # is max(rays, (rays + SSDF + floor PCA) / 2) + vertex PCA + write
    pca_v = summary["median_vertex_pass"]["pca_cpu"]
    pca_f = summary["median_floor_pass"].get("pca_cpu", 0.0)  # the floor pass has no PCA now
    summary["two_free_cores_estimate_s"] = (
        max(m["rays_cpu_s"], (m["rays_cpu_s"] + m["ssdf_cpu_s"] + pca_f) / 2) + pca_v + m["write_s"]
    )
    summary["two_free_cores_beyond_rays_share"] = (
        summary["two_free_cores_estimate_s"] / m["rays_cpu_s"] - 1.0
    )
    summary["beyond_rays_cpu_share"] = (m["ssdf_cpu_s"] + m["pca_cpu_s"] + m["write_s"]) / m[
        "rays_cpu_s"
    ]
    return summary


def machine() -> dict:
    import embreex

    return _common.machine("scipy", "numba", embreex=getattr(embreex, "__version__", "?"))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", default=",".join(CASES))
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--big-repeats", type=int, default=1)
    parser.add_argument("--out", default="benchmarks/results/precompute.json")
    parser.add_argument("--child", default=None, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(json.dumps(child(args.child, args.repeats)))
        return 0
    result = {"benchmark": "precompute", "resolution": RESOLUTION, "machine": machine()}
    result["cases"] = []
    for case in args.cases.split(","):
        repeats = args.big_repeats if case == "big" else args.repeats
        proc = subprocess.run(
            [sys.executable, __file__, "--child", case, "--repeats", str(repeats)],
            capture_output=True,
            text=True,
        )
        if proc.returncode:
            print(proc.stderr, file=sys.stderr)
            return proc.returncode
        summary = json.loads(proc.stdout.strip().splitlines()[-1])
        result["cases"].append(summary)
        m = summary["median"]
        print(
            f"{case}: {summary['vertices']:,} vertices, wall {m['wall_s']:.2f} s "
            f"(rays {m['rays_s']:.2f}, Embree {m['embree_s']:.2f}, raw-Embree peer "
            f"{summary['peer_raw_embree_s']:.2f}; SSDF {m['ssdf_s']:.2f} overlapped; "
            f"PCA {m['pca_s']:.2f}, after the last ray {m['pca_tail_s']:.2f}; "
            f"write {m['write_s']:.2f}); CPU {m['cpu_s']:.2f} s "
            f"(rays {m['rays_cpu_s']:.2f}, SSDF {m['ssdf_cpu_s']:.2f}, PCA {m['pca_cpu_s']:.2f}; "
            f"2-free-core estimate {summary['two_free_cores_estimate_s']:.2f} s); "
            f"peak {summary['peak_rss_mb']:.0f} MB",
            flush=True,
        )
    result["machine"]["load_average_end"] = os.getloadavg()
    out = _common.write_json(args.out, result)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
