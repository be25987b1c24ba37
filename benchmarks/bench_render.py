"""Frames per second of the real-time renderer (``prtar.render.gl``), with the numpy reference's
time per frame as the baseline, measured in the same run.

Models (the visibility benchmark's, ``bench_precompute.make_mesh``), precomputed at R = 32:
``bunny`` (2,826 vertices) and ``remesh5734`` (the bunny subdivided and simplified to 5,734).
Light: ``prtar.lighting.from_environment`` of an HDRI (``--hdri``, default city; lobe count
chosen by fit error unless ``--lobes`` fixes it) + 7 prefiltered levels. Material: the asset's
glTF material (GGX, 2 lobes). Camera: an orbit framing the
object (it covers ~10–15 % of the image, the floor shadow region most of the rest).

Settings per size (640×480, 1280×720):
- ``default``: ``GLRenderer(...)`` with no options — 4 samples of anti-aliasing (``antialias=
  "auto"``: coverage AA on a software rasteriser, MSAA on a GPU), diffuse per pixel (exactly
  the reference's definition), the exact floor ratio grid per light, depth pre-pass;
- ``no-aa``: the same with ``samples=0``;
- ``fast``: ``diffuse="vertex"`` (R_d evaluated at the vertices once per light, interpolated);
- ``fast-no-aa``: both;
- ``no-refine``, ``fast-no-refine``: ``default`` / ``fast`` without the adaptive
  supersampling (``refine=False``), to price it;
- ``no-specular-aa``: ``no-refine`` without the geometric specular anti-aliasing
  (``specular_aa=False``: no widening, no taps), to price it;
- ``plain-coverage``: ``no-specular-aa`` with the coverage resolve of before issue 15's
  occlusion edges (``occlusion_edges=False``, the web page's):
  coverage AA as it was before issue 15;
- ``fast-no-specular-aa``: ``fast-no-refine`` without specular AA (its price where the
  diffuse term is cheap, as in ``prtar ar`` on llvmpipe);
- ``full-taps``, ``fast-full-taps``: ``specular_aa="full"`` (each specular AA tap looks its
  own visibility up) on the default and the fast path;
- ``sample``: ``antialias="sample"``, the object shaded at every one of the 4 samples.
Each: 3 warm-up frames, then the median (and quartiles) of ``--frames`` frames of
``render(camera)`` (draw + resolve + read back as numpy) and of ``draw(camera)`` + ``finish``
(what a window pays), wall time and process CPU time (all llvmpipe threads; on a shared
machine the CPU time is the steadier figure). The camera orbits 2° per frame.

Usage: .venv/bin/python benchmarks/bench_render.py [--json OUT] [--frames 15] [--quick]
[--hdri city] [--lobes N] [--components K] [--max-components K]
[--settings default,no-specular-aa] (a comma-separated subset)
(``--quick``: bunny only, 640×480, 5 frames).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import _common  # noqa: E402

SIZES = ((640, 480), (1280, 720))
SETTINGS = {
    "default": {},
    "no-aa": {"samples": 0},
    "fast": {"diffuse": "vertex"},
    "fast-no-aa": {"samples": 0, "diffuse": "vertex"},
    "no-refine": {"refine": False},
    "fast-no-refine": {"diffuse": "vertex", "refine": False},
    "no-specular-aa": {"specular_aa": False, "refine": False},
    "plain-coverage": {"specular_aa": False, "occlusion_edges": False, "refine": False},
    "fast-no-specular-aa": {"diffuse": "vertex", "specular_aa": False, "refine": False},
    "full-taps": {"specular_aa": "full"},
    "fast-full-taps": {"diffuse": "vertex", "specular_aa": "full"},
    "sample": {"antialias": "sample"},
}


def _quartiles(values) -> dict:
    q1, med, q3 = np.percentile(np.asarray(values) * 1e3, [25, 50, 75])
    return {
        "median_ms": round(float(med), 2),
        "q1_ms": round(float(q1), 2),
        "q3_ms": round(float(q3), 2),
    }


def _time(fn, ctx, frames: int, warmup: int = 3) -> dict:
    for i in range(warmup):
        fn(i)
    ctx.finish()
    wall, cpu = [], []
    for i in range(frames):
        c, t = time.process_time(), time.perf_counter()
        fn(warmup + i)
        ctx.finish()
        wall.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    out = {"wall": _quartiles(wall), "cpu": _quartiles(cpu)}
    out["fps_wall"] = round(1e3 / out["wall"]["median_ms"], 1)
    return out


def build(case: str, components: int | None = None):
    from bench_precompute import make_mesh
    from prtar.visibility import precompute

    start = time.perf_counter()
    asset = precompute(make_mesh(case), resolution=32, components=components, progress=False)
    return asset, time.perf_counter() - start


def metadata(ctx) -> dict:
    meta = _common.machine(
        "moderngl",
        gl_renderer=ctx.info.get("GL_RENDERER"),
        gl_version=ctx.info.get("GL_VERSION"),
        LP_NUM_THREADS=os.environ.get("LP_NUM_THREADS"),
        note="shared machine: other processes were running (see load averages)",
    )
    meta["load_average_start"] = meta.pop("load_average")
    return meta


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", default=str(HERE / "results" / "render.json"))
    parser.add_argument("--frames", type=int, default=None)
    parser.add_argument("--settings", default=",".join(SETTINGS))
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--reference-frames", type=int, default=2)
    parser.add_argument("--hdri", default="city", help="a committed sample HDRI")
    parser.add_argument("--lobes", type=int, default=None, help="fixed lobe count")
    parser.add_argument("--components", type=int, default=None, help="fixed SSDF PCA K")
    parser.add_argument(
        "--max-components", type=int, default=None, help="GLRenderer's component budget"
    )
    args = parser.parse_args(argv)

    from prtar import data
    from prtar.lighting import from_environment, read_environment
    from prtar.materials import from_gltf
    from prtar.render import reference
    from prtar.render.camera import Camera
    from prtar.render.gl import GLRenderer, create_context

    ctx = create_context()
    result = {"benchmark": "render", "machine": metadata(ctx), "cases": []}
    frames = args.frames or (5 if args.quick else 15)
    unknown = set(args.settings.split(",")) - set(SETTINGS)
    if unknown:
        parser.error(f"unknown settings {sorted(unknown)}; known: {', '.join(SETTINGS)}")
    settings = {name: SETTINGS[name] for name in args.settings.split(",")}
    cases = ("bunny",) if args.quick else ("bunny", "remesh5734")
    sizes = SIZES[:1] if args.quick else SIZES
    start = time.perf_counter()
    light = from_environment(read_environment(data.path(f"{args.hdri}.exr")), lobes=args.lobes)
    result["light_seconds"] = round(time.perf_counter() - start, 2)
    result["light"] = {
        "hdri": args.hdri,
        "lobes": len(light.lobes),
        "lamp_lobes": light.source.get("lamp_lobes", 0),
        "hybrid": light.residual_sh is not None,
    }
    print(f"light: {args.hdri}, {len(light.lobes)} lobes", flush=True)
    for case in cases:
        asset, seconds = build(case, args.components)
        material = from_gltf(asset.material, asset.textures)
        lo, hi = asset.vertices.min(axis=0), asset.vertices.max(axis=0)
        centre, size = (lo + hi) / 2, float(np.max(hi - lo))
        entry = {
            "case": case,
            "vertices": int(len(asset.vertices)),
            "components": int(asset.coefficients.shape[1]),
            "floor_runs": int(len(asset.floor_runs)),
            "floor_grid": list(asset.floor_shape),
            "precompute_seconds": round(seconds, 1),
            "runs": [],
        }
        print(f"{case}: {entry['vertices']} vertices, K = {entry['components']}", flush=True)
        for width, height in sizes:

            def camera(i, width=width, height=height, size=size, centre=centre):
                return Camera.orbit(30 + 2 * i, 25, 2.4 * size, centre, width, height)

            for name, options in settings.items():
                r = GLRenderer(
                    asset,
                    light,
                    material,
                    width,
                    height,
                    ctx=ctx,
                    max_components=args.max_components,
                    **options,
                )
                run = {
                    "size": [width, height],
                    "setting": name,
                    "samples": r.samples,
                    "antialias": r.antialias,
                    "diffuse": r.diffuse,
                    "specular_aa": r.specular_aa,
                    "max_components": args.max_components,
                    "render": _time(lambda i, r=r: r.render(camera(i)), ctx, frames),
                    "draw": _time(lambda i, r=r: r.draw(camera(i)), ctx, frames),
                    "update_light": _time(lambda i, r=r: r.update_light(light), ctx, 5, 1),
                }
                renderer = r
                run["coverage"] = round(float(renderer.render(camera(0))["alpha"].mean()), 3)
                renderer.release()
                entry["runs"].append(run)
                print(
                    f"  {width}x{height} {name:14s} render {run['render']['fps_wall']:6.1f} fps "
                    f"(wall {run['render']['wall']['median_ms']:.1f} ms, "
                    f"cpu {run['render']['cpu']['median_ms']:.1f} ms); "
                    f"draw {run['draw']['fps_wall']:.1f} fps",
                    flush=True,
                )
        # baseline: the numpy reference, one sample per pixel, at 640×480, same camera
        cam = Camera.orbit(30, 25, 2.4 * size, centre, 640, 480)
        scene = reference.Scene.from_asset(asset)
        reference.render(asset, light, material, cam.resized(160, 120), scene=scene)  # warm
        times = []
        for _ in range(args.reference_frames):
            t = time.perf_counter()
            reference.render(asset, light, material, cam, scene=scene)
            times.append(time.perf_counter() - t)
        entry["reference_640x480"] = {
            "seconds_median": round(float(np.median(times)), 2),
            "runs": len(times),
        }
        print(f"  numpy reference 640x480: {np.median(times):.2f} s per frame", flush=True)
        result["cases"].append(entry)
    result["machine"]["load_average_end"] = os.getloadavg()
    out = _common.write_json(args.json, result, indent=2)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
