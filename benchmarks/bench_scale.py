"""Scaling of the visibility precompute: time and peak memory against vertex count (10k → 1.5M)
and against Dask workers, asset size and load time, GL frame rate of a big asset (issue 14).

Meshes: the sample bunny subdivided and simplified to each vertex count
(``bench_precompute.remeshed_bunny``), written once as PLY (+Z up, placed) to ``--meshes``.
Each run is the real command, ``prtar precompute MESH -o ASSET --resolution 16 --up +Z
--no-place --quiet`` plus the options under test, in its own process tree, whose peak memory
is sampled with psutil every 0.1 s: the sum of the RSS of the process and all its
descendants (Dask's worker processes included; pages shared between them counted once per
process, so it is an upper bound).

- ``vertices``: every count with ``--memory 4GB`` (the out-of-core path once the rows pass a
  quarter of it); the baseline, the in-memory path without a budget, in the same run for the
  counts up to ``--baseline-max``;
- ``workers``: ``--workers-vertices`` vertices on the local path, ``--workers 1`` and
  ``--workers 2`` (a LocalCluster each);
- ``assets``: each asset's file size and ``prtar.visibility.load`` time (median of 3, in a
  child process);
- ``render``: GL fps of the assets of ``--render-vertices`` (640×480, city light, the asset's
  material; 3 warm-up frames, median of ``--frames``; ``GLRenderer`` default and
  ``diffuse="vertex"``).

The ray floor of each run is its rays cast divided by ``RAY_FLOOR`` (rays/s: the rate
Embree's occlusion queries reach here, docs/benchmarks.md).

Usage: .venv/bin/python benchmarks/bench_scale.py [--vertices 10000,100000,...]
       [--out benchmarks/results/scale.json] [--plot docs/images/scaling.png] [--skip ...]
       (``--plot-only``: redraw the PNG from the JSON)
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import _common

HERE = Path(__file__).resolve().parent
VERTICES = (10_000, 100_000, 300_000, 1_000_000, 1_500_000)
RESOLUTION = 16
#: Embree occlusion rays per second on this machine, one thread (docs/benchmarks.md: ~4 M/s)
RAY_FLOOR = 4e6
PRTAR = str(Path(sys.executable).with_name("prtar"))


def tree_rss(proc) -> int:
    """RSS bytes of a psutil process and all its descendants."""
    import psutil

    total = 0
    for p in [proc, *proc.children(recursive=True)]:
        try:
            total += p.memory_info().rss
        except psutil.Error:
            pass
    return total


def measured(argv: list[str]) -> dict:
    """Run argv; its wall seconds, peak process-tree RSS (psutil, 0.1 s) and exit code."""
    import psutil

    start = time.perf_counter()
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    ps = psutil.Process(proc.pid)
    peak = 0
    while proc.poll() is None:
        try:
            peak = max(peak, tree_rss(ps))
        except psutil.Error:
            pass
        time.sleep(0.1)
    out, err = proc.communicate()
    wall = time.perf_counter() - start
    if proc.returncode:
        print(err, file=sys.stderr)
    return {"wall_s": wall, "peak_tree_rss_mb": peak / 1e6, "rc": proc.returncode}


def mesh_file(folder: Path, target: int) -> Path:
    path = folder / f"bunny_{target}.ply"
    if not path.exists():
        subprocess.run(
            [sys.executable, __file__, "--make-mesh", str(target), str(path)], check=True
        )
    return path


def make_mesh(target: int, path: str) -> None:
    import trimesh

    from bench_precompute import remeshed_bunny
    from prtar.fileio import atomic_path

    mesh = remeshed_bunny(target)
    with atomic_path(path) as tmp:
        trimesh.Trimesh(mesh.vertices, mesh.faces, process=False).export(tmp, file_type="ply")


def precompute_run(mesh: Path, asset: Path, *options: str) -> dict:
    argv = [PRTAR, "precompute", str(mesh), "-o", str(asset), "--resolution", str(RESOLUTION)]
    argv += ["--up", "+Z", "--no-place", "--quiet", "--force", *options]
    run = measured(argv)
    run["options"] = list(options)
    if run["rc"] == 0:
        from prtar.visibility import asset as asset_

        info = asset_.read_manifest(asset)["info"]
        run.update(
            vertices=asset_.read_manifest(asset)["vertices"],
            rays=info["rays"],
            ray_floor_s=info["rays"] / RAY_FLOOR,
            embree_rays_per_s=info["rays"] / max(info["timings_s"]["embree"], 1e-9),
            timings_s=info["timings_s"],
            out_of_core=info["out_of_core"],
            chunk_files=info["chunk_files"],
            coefficient_dtype=info["coefficient_dtype"],
            rms_error_rad=info["rms_error_rad"],
            asset_bytes=asset.stat().st_size,
        )
        run["wall_over_ray_floor"] = run["wall_s"] / run["ray_floor_s"]
    return run


def load_child(asset: str) -> dict:
    import resource
    import statistics

    from prtar.visibility import load

    times = []
    for _ in range(3):
        t = time.perf_counter()
        a = load(asset)
        times.append(time.perf_counter() - t)
        del a
    return {
        "load_s_median": statistics.median(times),
        "load_s": times,
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
    }


def render_child(asset: str, frames: int) -> dict:
    import statistics

    import numpy as np

    from prtar import data
    from prtar.lighting import from_environment, read_environment
    from prtar.materials import from_gltf
    from prtar.render.camera import Camera
    from prtar.render.gl import GLRenderer, create_context
    from prtar.visibility import load

    ctx = create_context()
    a = load(asset)
    light = from_environment(read_environment(data.path("city.exr")))
    material = from_gltf(a.material, a.textures)
    lo, hi = a.vertices.min(axis=0), a.vertices.max(axis=0)
    centre, size = (lo + hi) / 2, float(np.max(hi - lo))
    out = {"gl_renderer": ctx.info.get("GL_RENDERER"), "vertices": int(len(a.vertices))}
    for name, options in (("default", {}), ("vertex-diffuse", {"diffuse": "vertex"})):
        t = time.perf_counter()
        r = GLRenderer(a, light, material, 640, 480, ctx=ctx, **options)
        setup = time.perf_counter() - t
        times = []
        for i in range(3 + frames):
            cam = Camera.orbit(30 + 2 * i, 25, 2.4 * size, centre, 640, 480)
            t = time.perf_counter()
            r.render(cam)
            ctx.finish()
            if i >= 3:
                times.append(time.perf_counter() - t)
        r.release()
        med = statistics.median(times)
        out[name] = {"setup_s": setup, "frame_ms_median": med * 1e3, "fps": 1 / med}
    return out


def child_json(*argv: str) -> dict:
    proc = subprocess.run(
        [sys.executable, __file__, *argv], capture_output=True, text=True, check=False
    )
    if proc.returncode:
        print(proc.stderr, file=sys.stderr)
        return {"error": proc.stderr.strip().splitlines()[-1:]}
    return json.loads(proc.stdout.strip().splitlines()[-1])


def two_free_cores(run: dict) -> float:
    """Wall estimate on two idle cores from a run's CPU seconds: the ray thread (one core)
    beside the SSDF threads, then the PCA tail: max(rays, (rays + SSDF) / 2) + PCA."""
    t = run["timings_s"]
    return max(t["rays_cpu"], (t["rays_cpu"] + t["ssdf_cpu"]) / 2) + t["pca_cpu"]


def plot(result: dict, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4))
    runs = [r for r in result.get("vertices", []) if r.get("rc") == 0]
    base = [r for r in result.get("baseline", []) if r.get("rc") == 0]
    if runs:
        n = [r["vertices"] for r in runs]
        axes[0].loglog(n, [r["wall_s"] for r in runs], "o-", label="--memory 4GB")
        axes[0].loglog(n, [r["ray_floor_s"] for r in runs], "k--", label="ray floor (4 M rays/s)")
        axes[0].loglog(
            n, [two_free_cores(r) for r in runs], "^-.", label="2 free cores (from CPU seconds)"
        )
        axes[1].semilogx(n, [r["peak_tree_rss_mb"] / 1e3 for r in runs], "o-", label="--memory 4GB")
    if base:
        nb = [r["vertices"] for r in base]
        axes[0].loglog(
            nb, [r["wall_s"] for r in base], "s:", color="C2", label="in memory (no budget)"
        )
        axes[1].semilogx(
            nb,
            [r["peak_tree_rss_mb"] / 1e3 for r in base],
            "s:",
            color="C2",
            label="in memory (no budget)",
        )
    axes[1].axhline(4.5, color="r", lw=0.8, label="goal 4.5 GB")
    axes[0].set(
        xlabel="vertices",
        ylabel="wall time (s)",
        title=f"precompute at R = {RESOLUTION} (2 shared cores)",
    )
    axes[1].set(xlabel="vertices", ylabel="peak RSS of the process tree (GB)", title="peak memory")
    workers = [r for r in result.get("workers", []) if r.get("rc") == 0]
    if workers:
        labels = [r["label"] for r in workers]
        axes[2].bar(labels, [r["wall_s"] for r in workers], color="C0")
        for i, r in enumerate(workers):
            axes[2].text(
                i,
                r["wall_s"],
                f"{r['wall_s']:.0f} s\n{r['peak_tree_rss_mb'] / 1e3:.1f} GB",
                ha="center",
                va="bottom",
                fontsize=8,
            )
        axes[2].set_ylim(0, 1.2 * max(r["wall_s"] for r in workers))
        axes[2].set(
            ylabel="wall time (s)",
            title=f"{workers[0]['vertices']:,} vertices: local vs Dask workers",
        )
    for ax in axes[:2]:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vertices", default=",".join(map(str, VERTICES)))
    parser.add_argument("--memory", default="4GB")
    parser.add_argument("--baseline-max", type=int, default=100_000)
    parser.add_argument("--workers-vertices", type=int, default=100_000)
    parser.add_argument("--render-vertices", default="1000000")
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--skip", default="", help="comma list of: vertices,workers,render")
    parser.add_argument("--meshes", default=str(Path(tempfile.gettempdir()) / "prtar-scale"))
    parser.add_argument("--out", default="benchmarks/results/scale.json")
    parser.add_argument("--plot", default="docs/images/scaling.png")
    parser.add_argument("--plot-only", action="store_true")
    parser.add_argument("--make-mesh", nargs=2, default=None, help=argparse.SUPPRESS)
    parser.add_argument("--load", default=None, help=argparse.SUPPRESS)
    parser.add_argument("--render", default=None, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.make_mesh:
        make_mesh(int(args.make_mesh[0]), args.make_mesh[1])
        return 0
    if args.load:
        print(json.dumps(load_child(args.load)))
        return 0
    if args.render:
        print(json.dumps(render_child(args.render, args.frames)))
        return 0
    out = Path(args.out)
    if args.plot_only:
        plot(json.loads(out.read_text()), args.plot)
        return 0

    skip = set(filter(None, args.skip.split(",")))
    folder = Path(args.meshes)
    folder.mkdir(parents=True, exist_ok=True)
    result = json.loads(out.read_text()) if out.exists() else {}
    result.update(benchmark="scale", resolution=RESOLUTION, ray_floor_rays_per_s=RAY_FLOOR)
    result["machine"] = _common.machine("numba", "dask", "distributed")
    counts = [int(v) for v in args.vertices.split(",")]

    def save():
        result["machine"]["load_average_end"] = os.getloadavg()
        _common.write_json(out, result)
        plot(result, args.plot)

    if "vertices" not in skip:
        result["vertices"], result["baseline"], result["assets"] = [], [], []
        for target in counts:
            mesh = mesh_file(folder, target)
            asset = folder / f"bunny_{target}.prtar"
            if target <= args.baseline_max:
                run = precompute_run(mesh, asset)
                result["baseline"].append(run)
                print(
                    f"{target}: in memory {run['wall_s']:.1f} s, {run['peak_tree_rss_mb']:.0f} MB",
                    flush=True,
                )
            run = precompute_run(mesh, asset, "--memory", args.memory)
            result["vertices"].append(run)
            print(
                f"{target}: --memory {args.memory} {run['wall_s']:.1f} s "
                f"(ray floor {run.get('ray_floor_s', 0):.1f} s), "
                f"{run['peak_tree_rss_mb']:.0f} MB",
                flush=True,
            )
            if run["rc"] == 0:
                entry = {"vertices": run["vertices"], "asset_bytes": run["asset_bytes"]}
                entry.update(child_json("--load", str(asset)))
                result["assets"].append(entry)
                print(
                    f"  asset {entry['asset_bytes'] / 1e6:.1f} MB, load "
                    f"{entry.get('load_s_median', float('nan')):.2f} s",
                    flush=True,
                )
            save()
    if "workers" not in skip:
        target = args.workers_vertices
        mesh = mesh_file(folder, target)
        asset = folder / f"bunny_{target}_w.prtar"
        result["workers"] = []
        for label, options in (
            ("local", []),
            ("1 worker", ["--workers", "1"]),
            ("2 workers", ["--workers", "2"]),
        ):
            run = precompute_run(mesh, asset, *options)
            run["label"] = label
            result["workers"].append(run)
            print(
                f"{target} {label}: {run['wall_s']:.1f} s, {run['peak_tree_rss_mb']:.0f} MB",
                flush=True,
            )
            save()
        ok = {r["label"]: r["wall_s"] for r in result["workers"] if r["rc"] == 0}
        if "1 worker" in ok and "2 workers" in ok:
            result["speedup_2_vs_1_workers"] = ok["1 worker"] / ok["2 workers"]
    if "render" not in skip:
        result["render"] = []
        for target in (int(v) for v in args.render_vertices.split(",")):
            asset = folder / f"bunny_{target}.prtar"
            if asset.exists():
                entry = child_json("--render", str(asset), "--frames", str(args.frames))
                result["render"].append(entry)
                print(f"render {target}: {entry}", flush=True)
    save()
    print(f"wrote {out} and {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
