"""The floor's shadow ratio against Mitsuba 3 (direct lighting), per colour channel.

For each sample HDRI: the bunny (0.2 m, Lambert 0.8 on a 0.5 floor), ``prtar validate``'s
default camera at 192², Mitsuba direct at 256 spp (two independent halves), prtar's numpy
renderer at 2 × 2 samples. The reference ratio is Mitsuba's composite / background where the
floor is seen; the error is the mean absolute difference per channel over the validation's
floor region, beside Mitsuba's own noise (the two halves' MAE / 2) and the display PSNRs.

    .venv/bin/python benchmarks/validation_floor.py            # → results/validation_floor.json

The same script run on an older checkout (``PYTHONPATH=<checkout>/src``) measures that
version in the same way; its Mitsuba export and map reading agree with each other there too.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

import _common

HERE = Path(__file__).resolve().parent


def measure(light_name: str, size: int, spp: int) -> dict:
    from prtar.cli.validate import load_light, load_scene, material_for
    from prtar.validate import compare

    asset = load_scene("bunny", 0.2)
    light = load_light(light_name)
    camera = compare.default_camera(asset.vertices, size)
    result = compare.run(
        asset,
        light,
        material_for("diffuse", None),
        camera,
        spp=spp,
        samples=2,
        gi=False,
        methods=[compare.PRTAR_NUMPY],
    )
    ref = result.references["mitsuba direct"]
    region = result.regions["floor"]
    truth = np.ones_like(ref.composite)
    seen = (ref.alpha <= 0) & (ref.background > 0).all(-1)
    truth[seen] = ref.composite[seen] / ref.background[seen]
    ratio = result.renderings[compare.PRTAR_NUMPY].floor_ratio
    ratio = ratio[..., None] if ratio.ndim == 2 else ratio
    psnr = {
        row["region"]: round(row["psnr_db"], 2)
        for row in result.metrics
        if row["method"] == compare.PRTAR_NUMPY and row["reference"] == "mitsuba direct"
    }
    floor_row = next(
        (r for r in result.metrics if r["region"] == "floor" and "floor_ratio_noise_mae_rgb" in r),
        {},
    )
    return {
        "light": light_name,
        "floor_ratio_mae_rgb": np.abs(ratio - truth)[region].mean(axis=0).round(4).tolist(),
        "mitsuba_noise_mae_rgb": [
            round(v, 4) for v in floor_row.get("floor_ratio_noise_mae_rgb", [])
        ],
        "psnr_db": psnr,
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lights", nargs="+", default=["studio", "sunset", "city"])
    parser.add_argument("--size", type=int, default=192)
    parser.add_argument("--spp", type=int, default=256)
    parser.add_argument("--json", default=str(HERE / "results" / "validation_floor.json"))
    args = parser.parse_args(argv)
    rows = []
    for name in args.lights:
        rows.append(measure(name, args.size, args.spp))
        print(json.dumps(rows[-1]), flush=True)
    out = _common.write_json(args.json, {"machine": _common.machine(), "rows": rows}, indent=2)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
