"""The levers of prtar's shading error, measured against Mitsuba (docs/validation.md, "Levers").

    .venv/bin/python benchmarks/accuracy_levers.py [--size 128] [--spp 64] [--hdris city studio]

For the bunny (diffuse, Lambert 0.8) under each HDRI, the numpy reference renderer with one
thing changed at a time — the hybrid SH term off, the SSDF PCA's K (the old error target and
fixed K), the cube resolution R, the cosine treatment, the old light (8 lobes, no lamps; at
the default K and at the old K = 12) — scored as the validation table scores (display PSNR vs
Mitsuba direct, ``all``, ``interior`` and ``floor`` regions), with order-3 SH PRT and the
quadrature truth beside them. Mitsuba's renders come from ``--cache`` (shared with
``validation_table.py`` at the same size and spp). Writes
benchmarks/results/accuracy_levers.json.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import tempfile
import time
import warnings
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import _common  # noqa: E402


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--size", type=int, default=128)
    p.add_argument("--spp", type=int, default=64)
    p.add_argument("--hdris", nargs="+", default=["city", "studio"])
    p.add_argument("--model", default="bunny")
    p.add_argument(
        "--cache", type=Path, default=Path(tempfile.gettempdir()) / "prtar_validation_cache"
    )
    p.add_argument("--out", default="accuracy_levers.json")
    args = p.parse_args(argv)

    from _hdris import fetch
    from prtar import data, lighting, visibility
    from prtar.cli.validate import material_for
    from prtar.lighting.envmap import read_environment
    from prtar.validate import compare

    files = {n: data.path(f"{n}.exr") for n in data.HDRIS}
    if any(h not in files for h in args.hdris):
        files = {**fetch(), **files}
    mesh = visibility.load_mesh(data.path(f"{args.model}.glb"), height=0.2)

    def build(**kw):
        t = time.perf_counter()
        a = visibility.precompute(mesh, progress=False, **kw)
        return a, time.perf_counter() - t

    base, base_s = build()
    assets = {
        "no hybrid term": (dataclasses.replace(base, sh_transfer=None), 0.0),
        "error target 0.05 rad (the old default, K = 12)": build(error_target=0.05),
        "K = 24": build(components=24),
        "K = 32": build(components=32),
        "R = 48": build(resolution=48),
    }
    info = {
        label: {"components": a.components, "resolution": a.resolution, "precompute_s": s}
        for label, (a, s) in {"base": (base, base_s), **assets}.items()
    }
    material = material_for("diffuse", base.material)
    camera = compare.default_camera(base.vertices, args.size)
    rows = {}
    for hdri in args.hdris:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            env = read_environment(files[hdri])
        light = lighting.from_environment(env)
        old_light = lighting.from_environment(env, lobes=8)
        old_light.lobes = lighting.fit.fit_sg(light.environment, lobes=8, lamps=False).lobes
        old_light.residual_sh = None
        variants = {f"prtar (numpy), {k}": a for k, (a, _) in assets.items()}
        res = compare.run(
            base,
            light,
            material,
            camera,
            spp=args.spp,
            gi=False,
            methods=[compare.PRTAR_NUMPY, compare.SH_PRT, compare.GROUND_TRUTH],
            quadrature=(32, 64),
            cache=args.cache,
            variants=variants,
        )
        old = compare.run(
            base,
            old_light,
            material,
            camera,
            spp=args.spp,
            gi=False,
            methods=[compare.PRTAR_NUMPY],
            cache=args.cache,
            variants={"K = 12": assets["error target 0.05 rad (the old default, K = 12)"][0]},
        )
        renamed = {
            compare.PRTAR_NUMPY: "prtar (numpy), old light: 8 lobes, no lamps, no hybrid",
            "K = 12": "prtar (numpy), old light, K = 12 (before issue 10)",
        }
        table = {}
        for r in res.metrics + [
            {**m, "method": renamed[m["method"]]} for m in old.metrics if m["method"] in renamed
        ]:
            if r["reference"] == "mitsuba direct" and r["region"] in ("all", "interior", "floor"):
                table.setdefault(r["method"], {})[r["region"]] = round(r["psnr_db"], 2)
        rows[hdri] = {
            "lobes": len(light.lobes),
            "lamp_lobes": light.source["lamp_lobes"],
            "noise_floor_db": res.noise_floor_db.get("mitsuba direct"),
            "psnr_db": table,
        }
        print(f"{hdri} ({len(light.lobes)} lobes, {light.source['lamp_lobes']} lamps):")
        for method, v in table.items():
            print(
                f"  {method:60s} all {v.get('all', float('nan')):5.1f}  "
                f"interior {v.get('interior', float('nan')):5.1f}"
            )
    out = _common.write_json(
        args.out,
        {
            "machine": _common.machine(),
            "size": args.size,
            "spp": args.spp,
            "model": args.model,
            "assets": info,
            "results": rows,
        },
    )
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
