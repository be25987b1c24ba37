"""What parts and MikkTSpace tangents cost (``docs/architecture.md``, "Parts").

1. A frame of the GL renderer (``render(camera)``, 640×480, no AA) of the two-box asset
   (``tests/two_boxes.py``: a red dielectric and a blue metal box, one GLB) with its two
   parts' materials (two draws) against the same asset with one material (one draw),
   measured in the same run.
2. MikkTSpace tangents (``prtar.materials.texture.corner_tangents``, the ``pymikktspace``
   binding) of the sample bunny with projected uvs (5,648 faces), and what a normal map adds
   to ``GLRenderer`` start-up: the same asset and material with and without the sample
   normal map (``prtar.materials.samples.normal_mapped_ggx``), in the same run.

Each timing: 2 warm-ups, then the median, min and max of ``--repeat`` runs, wall time and
process CPU time (every llvmpipe thread; on a shared machine the steadier figure).

Usage: .venv/bin/python benchmarks/bench_parts.py [--json parts.json] [--repeat 7]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

import _common  # noqa: E402


def timed(f, repeat: int) -> dict:
    """``_common.timeit`` (wall) plus the median process CPU seconds of the same calls."""
    import statistics
    import time

    cpu = []

    def run():
        t = time.process_time()
        f()
        cpu.append(time.process_time() - t)

    out = _common.timeit(run, repeat)
    out["median_cpu_s"] = statistics.median(cpu[-repeat:])
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--json", default="parts.json")
    p.add_argument("--repeat", type=int, default=7)
    args = p.parse_args(argv)

    from tests import two_boxes

    from prtar import data
    from prtar.lighting import from_environment
    from prtar.lighting.envmap import downsample_equirect, read_environment
    from prtar.materials import for_asset, from_gltf, samples
    from prtar.materials import uv as uv_
    from prtar.materials.texture import corner_tangents
    from prtar.render.camera import Camera
    from prtar.render.gl import GLRenderer
    from prtar.visibility import load_mesh, precompute

    light = from_environment(downsample_equirect(read_environment(data.path("city.exr")), 2))
    result = {"machine": _common.machine("moderngl", "mikktspace")}

    # 1. two parts, two draws, against one material, one draw
    with tempfile.TemporaryDirectory() as tmp:
        two_boxes.write(f"{tmp}/two.glb")
        boxes = precompute(load_mesh(f"{tmp}/two.glb"), resolution=16, progress=False)
    lo, hi = boxes.vertices.min(axis=0), boxes.vertices.max(axis=0)
    camera = Camera.orbit(-70, 25, 0.55, target=(lo + hi) / 2, width=640, height=480)
    parts = for_asset(boxes)
    frames = {}
    for name, material in (("two parts", parts), ("one material", parts.materials[0])):
        with GLRenderer(boxes, light, material, 640, 480, samples=0) as renderer:
            frames[name] = timed(lambda r=renderer: r.render(camera), args.repeat)
    result["frame_640x480"] = frames

    # 2. MikkTSpace on the bunny, and a normal map's start-up cost
    mesh = load_mesh(data.path("bunny.glb"), height=0.2)
    uvs = uv_.ensure_uv(mesh.vertices, None)
    result["mikktspace_bunny"] = timed(
        lambda: corner_tangents(mesh.vertices, mesh.faces, mesh.normals, uvs), args.repeat
    )
    result["mikktspace_bunny"]["faces"] = int(len(mesh.faces))
    bunny = precompute(mesh, resolution=16, progress=False)
    bunny.uvs = uvs.astype("float32")
    plain = from_gltf(bunny.material, bunny.textures)
    bumpy = samples.normal_mapped_ggx()
    startup = {}
    for name, material in (("normal map", bumpy), ("no normal map", plain)):

        def start(m=material):
            GLRenderer(bunny, light, m, 64, 48, samples=0).release()

        startup[name] = timed(start, max(3, args.repeat // 2))
    result["glrenderer_startup_bunny"] = startup
    out = _common.write_json(args.json, result)
    for key in ("frame_640x480", "glrenderer_startup_bunny"):
        for name, t in result[key].items():
            print(f"{key} {name}: {1e3 * t['median_s']:.1f} ms, CPU {1e3 * t['median_cpu_s']:.1f}")
    t = result["mikktspace_bunny"]
    print(f"mikktspace bunny: {1e3 * t['median_s']:.1f} ms, CPU {1e3 * t['median_cpu_s']:.1f}")
    print(out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
