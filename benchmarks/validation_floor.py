"""The floor's shadow ratio against Mitsuba 3 (direct lighting), per colour channel.

For each HDRI (the committed samples, or by name any map of ``@pmndrs/assets`` as
``benchmarks/validation_table.py`` takes them) and model: the object (0.2 m, Lambert 0.8 on a
0.5 floor), ``prtar validate``'s
default camera at 192², Mitsuba direct at 256 spp (two independent halves), prtar's numpy
renderer at 2 × 2 samples. The reference ratio is Mitsuba's composite / background where the
floor is seen; the error is the mean absolute difference per channel over the validation's
floor region, beside Mitsuba's own noise (the two halves' MAE / 2) and the display PSNRs.

    .venv/bin/python benchmarks/validation_floor.py            # → results/validation_floor.json
    .venv/bin/python benchmarks/validation_floor.py --models bunny suzi \
        --lights city studio sunset forest night workshop apartment sky warehouse park \
        --json benchmarks/results/validation_floor_all.json   # every validation scene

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


def _light_file(name: str) -> str:
    """A committed sample's name as it is, any other map by name from ``@pmndrs/assets``."""
    from prtar import data

    if name in data.HDRIS:
        return name
    from _hdris import fetch

    return str(fetch()[name])


def measure(light_name: str, size: int, spp: int, model: str = "bunny") -> dict:
    from prtar.cli.validate import load_light, load_scene, material_for
    from prtar.validate import compare

    asset = load_scene(model, 0.2)
    light = load_light(_light_file(light_name))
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
        "model": model,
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
    parser.add_argument("--models", nargs="+", default=["bunny"])
    parser.add_argument("--size", type=int, default=192)
    parser.add_argument("--spp", type=int, default=256)
    parser.add_argument("--json", default=str(HERE / "results" / "validation_floor.json"))
    args = parser.parse_args(argv)
    rows = []
    for model in args.models:
        for name in args.lights:
            rows.append(measure(name, args.size, args.spp, model))
            print(json.dumps(rows[-1]), flush=True)
    out = _common.write_json(args.json, {"machine": _common.machine(), "rows": rows}, indent=2)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
