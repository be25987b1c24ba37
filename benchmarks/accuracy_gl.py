"""GL renderer vs the numpy reference renderer (the definition): the table in docs/accuracy.md.

Scene: the sample bunny precomputed at R = 16 (the real pipeline), lit by
``prtar.lighting.from_environment`` of the city HDRI, seen by an orbit camera at 320×240.
For each material (Blinn-Phong, the sample SVBRDF, Cook-Torrance, glTF GGX, Ward,
Ashikhmin-Shirley, Lafortune) and cosine mode,
and each GL setting, on pixels covered in both images: mean abs error / mean colour, max abs
error / mean colour, PSNR (peak = the reference's max); and on floor pixels the floor ratio's
mean and max abs error.

Usage: .venv/bin/python benchmarks/accuracy_gl.py [--json benchmarks/results/accuracy_gl.json]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import _common

HERE = Path(__file__).resolve().parent

SETTINGS = {
    "per pixel (floor_map=0)": {"samples": 0, "floor_map": 0},
    "default floor map (4×)": {"samples": 0},
    "diffuse per vertex": {"samples": 0, "diffuse": "vertex"},
}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", default=str(HERE / "results" / "accuracy_gl.json"))
    parser.add_argument(
        "--materials",
        nargs="+",
        default=None,
        help="only these (one_of_each's names, or ggx-normal-map: glTF GGX with a normal map)",
    )
    args = parser.parse_args(argv)

    from prtar import data
    from prtar.lighting import from_environment, read_environment
    from prtar.materials import uv
    from prtar.materials.samples import normal_mapped_ggx, one_of_each
    from prtar.render import reference
    from prtar.render.camera import Camera
    from prtar.render.gl import GLRenderer, create_context
    from prtar.visibility import load_mesh, precompute

    ctx = create_context()
    mesh = load_mesh(data.path("bunny.glb"))
    mesh.uvs = uv.ensure_uv(mesh.vertices, None)
    asset = precompute(mesh, resolution=16, progress=False)
    light = from_environment(read_environment(data.path("city.exr")))
    lo, hi = asset.vertices.min(axis=0), asset.vertices.max(axis=0)
    camera = Camera.orbit(30, 25, 2.4 * float(np.max(hi - lo)), (lo + hi) / 2, 320, 240)
    materials = {**one_of_each(64), "ggx-normal-map": normal_mapped_ggx()}
    if args.materials:
        materials = {k: materials[k] for k in args.materials}
    else:
        materials.pop("ggx-normal-map")  # the table of docs/accuracy.md: the seven models
    rows = []
    for model, material in materials.items():
        for cosine in ("sg", "accurate"):
            ref = reference.render(asset, light, material, camera, samples=1, cosine=cosine)
            for setting, options in SETTINGS.items():
                renderer = GLRenderer(
                    asset, light, material, 320, 240, ctx=ctx, cosine=cosine, **options
                )
                gl = renderer.render(camera)
                renderer.release()
                both = (ref["alpha"] == 1) & (gl["alpha"] == 1)
                diff = np.abs(ref["color"] - gl["color"])[both]
                mean = float(ref["color"][both].mean())
                peak = float(ref["color"][both].max())
                mse = float(np.mean(diff**2))
                floor = (ref["alpha"] == 0) & (gl["alpha"] == 0)
                fdiff = np.abs(ref["floor_ratio"] - gl["floor_ratio"])[floor]
                rows.append(
                    {
                        "material": model,
                        "cosine": cosine,
                        "setting": setting,
                        "pixels": int(both.sum()),
                        "rel_mean_abs": float(diff.mean() / mean),
                        "rel_max_abs": float(diff.max() / mean),
                        "psnr_db": float(10 * np.log10(peak**2 / max(mse, 1e-30))),
                        "floor_mean_abs": float(fdiff.mean()),
                        "floor_max_abs": float(fdiff.max()),
                        "alpha_mismatch": float(
                            (ref["alpha"] != gl["alpha"])[
                                (ref["alpha"] > 0) | (gl["alpha"] > 0)
                            ].mean()
                        ),
                    }
                )
    print(
        "| material | cosine | setting | rel. mean abs | rel. max abs | PSNR dB "
        "| floor mean abs | floor max abs |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['material']} | {r['cosine']} | {r['setting']} | {r['rel_mean_abs']:.1e} "
            f"| {r['rel_max_abs']:.1e} | {r['psnr_db']:.1f} | {r['floor_mean_abs']:.1e} "
            f"| {r['floor_max_abs']:.1e} |"
        )
    out = _common.write_json(args.json, {"rows": rows}, indent=2)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
