"""Time per frame of the numpy reference renderer (docs/benchmarks.md, "Numpy reference
renderer").

    .venv/bin/python benchmarks/bench_render_numpy.py [--repeat 3]

For the bunny (2,826 vertices) and Suzanne (suzi.glb), precomputed at R = 32 with the default
error target, lit by the city HDRI's light (8 SG lobes + prefiltered levels) with the bunny's
glTF material and a glossy Blinn-Phong, at 640×480 and 1280×720, one sample per pixel: the
median of ``--repeat`` frames after one warm-up. Baseline, timed in the same run: the
primary-visibility pass alone (Embree rays + attribute interpolation, no shading), the floor
under any renderer built on ray casting. Writes benchmarks/results/render_numpy.json.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import _common

OUT = _common.RESULTS / "render_numpy.json"
MODELS = {"bunny": 0.2, "suzi": 0.2}  # model → height in metres
SIZES = ((640, 480), (1280, 720))


def asset_of(name: str, cache: Path):
    from prtar import data, visibility

    path = cache / f"{name}_r32.npz"
    if path.is_file():
        return visibility.load(path)
    mesh = visibility.load_mesh(data.path(f"{name}.glb"), height=MODELS[name])
    asset = visibility.precompute(mesh, resolution=32, progress=False)
    asset.save(path)
    return asset


def main(argv=None) -> int:
    from prtar import data, lighting
    from prtar.materials import from_gltf, from_spec
    from prtar.render import reference
    from prtar.render.camera import Camera

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--cache", default=tempfile.gettempdir())
    args = p.parse_args(argv)

    light = lighting.from_environment(lighting.read_environment(data.path("city.exr")))
    results = {}
    for name in MODELS:
        asset = asset_of(name, Path(args.cache))
        scene = reference.Scene.from_asset(asset)
        materials = {
            "gltf": from_gltf(asset.material, asset.textures),
            "glossy": from_spec("blinn-phong:exponent=50,kd=0.5,ks=0.3"),
        }
        for width, height in SIZES:
            camera = Camera.orbit(
                30.0, 25.0, 0.55, target=(0.0, 0.0, 0.09), width=width, height=height, fov_deg=35.0
            )
            origins, directions = camera.pixel_rays()

            def primary(scene=scene, origins=origins, directions=directions):
                for s in range(0, len(origins), reference.CHUNK):
                    reference.fragments(
                        scene, origins[s : s + reference.CHUNK], directions[s : s + reference.CHUNK]
                    )

            key = f"{name} {width}x{height}"
            results[f"{key}, primary rays only (baseline)"] = _common.timeit(
                primary, args.repeat, warmup=1
            )
            for label, material in materials.items():
                r = _common.timeit(
                    lambda m=material, c=camera, a=asset, sc=scene: reference.render(
                        a, light, m, c, scene=sc
                    ),
                    args.repeat,
                    warmup=1,
                )
                covered = reference.render(asset, light, material, camera, scene=scene)["alpha"]
                r["object_pixels"] = int((covered > 0).sum())
                r["fps"] = 1.0 / r["median_s"]
                results[f"{key}, full frame, {label} material"] = r
                print(key, label, f"{r['median_s']:.2f} s", flush=True)
    meta = _common.machine(lobes=len(light.lobes))
    _common.write_json(OUT, {"machine": meta, "results": results})
    for k, v in results.items():
        print(f"| {k} | {v['median_s'] * 1000:.0f} ms |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
