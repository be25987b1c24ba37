"""GL renderer vs the numpy reference renderer: the tables in docs/accuracy.md.

Three parts (``--part``, default all):

- ``per-pixel``: one sample per pixel in both (``samples=0`` in GL, the definition). Scene:
  the sample bunny precomputed at R = 16, lit by ``prtar.lighting.from_environment`` of the
  city HDRI, orbit camera at 320×240; each material (Blinn-Phong, the sample SVBRDF,
  Cook-Torrance, glTF GGX, Ward, Ashikhmin-Shirley, Lafortune), cosine mode and GL setting.
- ``supersampled``: GL's default output (4 samples: coverage AA on llvmpipe, with geometric
  specular AA and the adaptive supersampling, ``prtar.render.gl.refine``; each row gives the
  share of the object's pixels refined) and its variants against the reference at
  ``samples=4`` (4 × 4 shadings per pixel, no specular AA): the sample bunny (default
  precompute), studio (small lamps) and sunset (sky) HDRIs, two views, 256×192, Lambert
  0.8, Blinn-Phong n = 200, GGX metal roughness 0.1 and 0.3.
- ``tuning``: the same check on a second set the refinement's thresholds were chosen on: the
  bunny and Suzanne (``prtar.data``), the workshop (lamps) and forest (sun through trees)
  maps of ``benchmarks/_hdris.py``, views from azimuth 110° / elevation 20° and 300° / 5°;
  the default, no refinement, and neither specular AA nor refinement.
- ``held-out``: the same on cases nothing was chosen on: both models, the lab (ceiling
  lamps) and dawn (low sun) maps, views from 45° / 40° and 250° / 30°.
- ``presets``: each named preset of ``prtar.render.settings`` (still, cpu-camera-rate,
  gpu-camera-rate, cpu-interactive, web) as GL draws it, against the 4 × 4 reference: the
  sample bunny, the studio HDRI, the front view, 160×120, the four materials above — every
  object-shader variant the commands draw with, on one small case.
- ``temporal``: a slow orbit of 60 frames (0.25° a frame) at 160×120 under studio: mean
  frame-to-frame change of the object's interior pixels, relative to their RMS colour, and
  the mean over the 1 % of pixels that change most (where sparkle shows), for each GL
  setting and for the supersampled reference.

Errors (``prtar.validate.metrics.pixel_errors``), over *interior* pixels (covered in both and
≥ 2 px from the silhouette, ``metrics.interior``) and, for the supersampled part, also over
all pixels covered in both: relative RMS ‖a − r‖/‖r‖, the mean of the worst 1 % of the
per-pixel errors ‖a_p − r_p‖ / RMS(r), and the bias Σa/Σr − 1 (the mean error).

Usage: .venv/bin/python benchmarks/accuracy_gl.py
       [--part per-pixel|supersampled|tuning|held-out|presets|temporal]
       [--json benchmarks/results/accuracy_gl.json]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

import _common

HERE = Path(__file__).resolve().parent

SETTINGS = {
    "per pixel": {"samples": 0},
    "diffuse per vertex": {"samples": 0, "diffuse": "vertex"},
}
#: GL settings against the supersampled reference ("default" = no options)
AA_SETTINGS = {
    "default (coverage + specular AA + refinement)": {},
    "no refinement (coverage + specular AA)": {"refine": False},
    "no refinement, specular AA full (each tap its own visibility)": {
        "specular_aa": "full",
        "refine": False,
    },
    "coverage AA, specular AA off, no refinement": {"specular_aa": False, "refine": False},
    "per-sample shading (4×)": {"antialias": "sample"},
}
AA_MATERIALS = {
    "lambert 0.8": "blinn-phong:kd=0.8,ks=0",
    "blinn-phong n=200": "blinn-phong:kd=0.2,ks=0.8,exponent=200",
    "ggx metal r=0.1": "ggx:roughness=0.1,metallic=1,color=0.9,0.9,0.9",
    "ggx metal r=0.3": "ggx:roughness=0.3,metallic=1,color=0.9,0.9,0.9",
}
AA_VIEWS = {"front": (30.0, 25.0), "back": (200.0, 15.0)}


def _bunny(**kw):
    from prtar import data
    from prtar.visibility import load_mesh, precompute

    return precompute(load_mesh(data.path("bunny.glb")), progress=False, **kw)


def _orbit(asset, azimuth, elevation, width, height):
    from prtar.render.camera import Camera

    lo, hi = asset.vertices.min(axis=0), asset.vertices.max(axis=0)
    return Camera.orbit(
        azimuth, elevation, 2.4 * float(np.max(hi - lo)), (lo + hi) / 2, width, height
    )


def per_pixel(ctx, names=None) -> list[dict]:
    from prtar import data
    from prtar.lighting import from_environment, read_environment
    from prtar.materials import uv
    from prtar.materials.samples import normal_mapped_ggx, one_of_each
    from prtar.render import reference
    from prtar.render.gl import GLRenderer
    from prtar.validate.metrics import pixel_errors
    from prtar.visibility import load_mesh, precompute

    mesh = load_mesh(data.path("bunny.glb"))
    mesh.uvs = uv.ensure_uv(mesh.vertices, None)
    asset = precompute(mesh, resolution=16, progress=False)
    light = from_environment(read_environment(data.path("city.exr")))
    camera = _orbit(asset, 30, 25, 320, 240)
    rows = []
    materials = {**one_of_each(64), "ggx-normal-map": normal_mapped_ggx()}
    if names:
        materials = {k: materials[k] for k in names}
    else:
        materials.pop("ggx-normal-map")  # the table of docs/accuracy.md: the seven models
    for model, material in materials.items():
        for cosine in ("sg", "accurate"):
            ref = reference.render(asset, light, material, camera, samples=1, cosine=cosine)
            for setting, options in SETTINGS.items():
                with GLRenderer(
                    asset, light, material, 320, 240, ctx=ctx, cosine=cosine, **options
                ) as renderer:
                    gl = renderer.render(camera)
                both = (ref["alpha"] == 1) & (gl["alpha"] == 1)
                diff = np.abs(ref["color"] - gl["color"])[both]
                mean = float(ref["color"][both].mean())
                peak = float(ref["color"][both].max())
                mse = float(np.mean(diff**2))
                floor = (ref["alpha"] == 0) & (gl["alpha"] == 0)
                fdiff = np.abs(ref["floor_ratio"] - gl["floor_ratio"])[floor]
                errors = pixel_errors(gl["color"], ref["color"], both)
                rows.append(
                    {
                        "material": model,
                        "cosine": cosine,
                        "setting": setting,
                        "pixels": int(both.sum()),
                        "rel_mean_abs": float(diff.mean() / mean),
                        "rel_max_abs": float(diff.max() / mean),
                        "rel_rms": errors["rel_rms"],
                        "worst_1pct": errors["worst_1pct"],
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
        "| material | cosine | setting | rel. mean abs | rel. max abs | rel. RMS | worst 1 % "
        "| PSNR dB | floor mean abs | floor max abs |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['material']} | {r['cosine']} | {r['setting']} | {r['rel_mean_abs']:.1e} "
            f"| {r['rel_max_abs']:.1e} | {r['rel_rms']:.1e} | {r['worst_1pct']:.1e} "
            f"| {r['psnr_db']:.1f} | {r['floor_mean_abs']:.1e} | {r['floor_max_abs']:.1e} |"
        )
    return rows


def _refined(renderer) -> np.ndarray:
    """(h, w) bool: the pixels the last frame refined (``refine.RefinePass``'s mask)."""
    shape = (renderer.height, renderer.width)
    if renderer.refinement is None:
        return np.zeros(shape, bool)
    return np.frombuffer(renderer.refinement.mask_texture.read(), np.uint8).reshape(shape) > 0


def _aa_rows(ctx, cases, settings, width, height) -> list[dict]:
    """GL settings against the 4 × 4 reference for each of ``cases``: (labels dict, asset,
    light, camera); one row per case × material × setting."""
    from prtar.errors import PrtarError
    from prtar.materials import from_spec
    from prtar.render import reference
    from prtar.render.gl import GLRenderer
    from prtar.validate.metrics import interior, pixel_errors

    rows = []
    for labels, asset, light, camera in cases:
        for name, spec in AA_MATERIALS.items():
            material = from_spec(spec)
            ref = reference.render(asset, light, material, camera, samples=4)
            for setting, options in settings.items():
                try:
                    with GLRenderer(
                        asset, light, material, width, height, ctx=ctx, **options
                    ) as renderer:
                        gl = renderer.render(camera)
                        refined = _refined(renderer)
                except PrtarError as exc:  # per-sample shading missing on this driver
                    print(f"skipped {setting}: {exc}")
                    continue
                inside = interior(ref["alpha"], gl["alpha"])
                covered = interior(ref["alpha"], gl["alpha"], margin=0)
                e = pixel_errors(gl["color"], ref["color"], inside)
                c = pixel_errors(gl["color"], ref["color"], covered)
                row = {**labels, "material": name, "setting": setting}
                # the share of the object's pixels refined (α > 0 in GL)
                row["refined_share"] = float(refined[gl["alpha"] > 0].mean())
                row.update({f"interior_{k}": v for k, v in e.items()})
                row.update({f"covered_{k}": v for k, v in c.items()})
                rows.append(row)
                print(
                    f"| {' | '.join(str(v) for v in labels.values())} | {name} | {setting} "
                    f"| {100 * e['rel_rms']:.2f} % | {100 * e['worst_1pct']:.1f} % "
                    f"| {100 * e['bias']:+.2f} % | {100 * c['rel_rms']:.2f} % "
                    f"| {100 * c['worst_1pct']:.1f} % | {100 * row['refined_share']:.0f} % |",
                    flush=True,
                )
    return rows


def supersampled(ctx, width=256, height=192) -> list[dict]:
    from prtar import data
    from prtar.lighting import from_environment, read_environment

    asset = _bunny()

    def cases():
        for hdri in ("studio", "sunset"):
            light = from_environment(read_environment(data.path(f"{hdri}.exr")))
            for view, (az, el) in AA_VIEWS.items():
                camera = _orbit(asset, az, el, width, height)
                yield {"hdri": hdri, "view": view}, asset, light, camera

    return _aa_rows(ctx, cases(), AA_SETTINGS, width, height)


#: a second set the refinement's thresholds were chosen on (after ``supersampled``'s): other
#: models, maps and views
TUNING_CASES = {
    "models": ("bunny", "suzi"),
    "hdris": ("workshop", "forest"),  # lamps; sun through trees
    "views": {"side": (110.0, 20.0), "rear-low": (300.0, 5.0)},
}
#: the check on cases nothing was chosen on
HELD_OUT_CASES = {
    "models": ("bunny", "suzi"),
    "hdris": ("lab", "dawn"),  # ceiling lamps; a sky at dawn, low sun
    "views": {"high": (45.0, 40.0), "behind": (250.0, 30.0)},
}
OTHER_SETTINGS = {
    k: AA_SETTINGS[k]
    for k in (
        "default (coverage + specular AA + refinement)",
        "no refinement (coverage + specular AA)",
        "coverage AA, specular AA off, no refinement",
    )
}


def other_cases(ctx, cases, width=256, height=192) -> list[dict]:
    """``OTHER_SETTINGS`` against the 4 × 4 reference on ``cases`` (``TUNING_CASES`` or
    ``HELD_OUT_CASES``): every model × map × view × material."""
    from _hdris import fetch
    from prtar import data
    from prtar.lighting import from_environment, read_environment
    from prtar.visibility import load_mesh, precompute

    maps = fetch()

    def each():
        for model in cases["models"]:
            asset = precompute(load_mesh(data.path(f"{model}.glb")), progress=False)
            for hdri in cases["hdris"]:
                light = from_environment(read_environment(maps[hdri]))
                for view, (az, el) in cases["views"].items():
                    camera = _orbit(asset, az, el, width, height)
                    yield {"model": model, "hdri": hdri, "view": view}, asset, light, camera

    return _aa_rows(ctx, each(), OTHER_SETTINGS, width, height)


#: the named presets the commands draw with (``presets``)
PRESET_NAMES = ("still", "cpu-camera-rate", "gpu-camera-rate", "cpu-interactive", "web")


def presets(ctx, width=160, height=120) -> list[dict]:
    """Each of ``PRESET_NAMES`` in GL against the 4 × 4 reference (bunny, studio, front)."""
    from prtar import data
    from prtar.lighting import from_environment, read_environment
    from prtar.render import settings

    asset = _bunny()
    light = from_environment(read_environment(data.path("studio.exr")))
    camera = _orbit(asset, *AA_VIEWS["front"], width, height)
    chosen = {
        name: {
            "shading": settings.PRESETS[name].shading,
            "sampling": settings.PRESETS[name].sampling,
        }
        for name in PRESET_NAMES
    }
    case = ({"hdri": "studio", "view": "front"}, asset, light, camera)
    return _aa_rows(ctx, [case], chosen, width, height)


def temporal(ctx, width=160, height=120, frames=60, step_deg=0.25) -> list[dict]:
    """Mean |frame_t − frame_{t−1}| over the object's interior, / its RMS colour."""
    from prtar import data
    from prtar.lighting import from_environment, read_environment
    from prtar.materials import from_spec
    from prtar.render import reference
    from prtar.render.gl import GLRenderer
    from prtar.validate.metrics import interior

    asset = _bunny()
    light = from_environment(read_environment(data.path("studio.exr")))
    cameras = [_orbit(asset, 30.0 + step_deg * i, 25.0, width, height) for i in range(frames)]
    rows = []
    for name in ("blinn-phong n=200", "ggx metal r=0.3"):
        material = from_spec(AA_MATERIALS[name])
        sequences = {}
        for setting, options in AA_SETTINGS.items():
            with GLRenderer(asset, light, material, width, height, ctx=ctx, **options) as r:
                sequences[setting] = [r.render(c) for c in cameras]
        sequences["reference, 4 × 4 supersampled"] = [
            reference.render(asset, light, material, c, samples=4) for c in cameras
        ]
        for setting, seq in sequences.items():
            changes, worst = [], []
            for a, b in zip(seq[:-1], seq[1:], strict=True):
                inside = interior(a["alpha"], b["alpha"])
                scale = np.sqrt(np.mean(np.sum(b["color"][inside] ** 2, axis=-1)))
                step = np.sort(np.linalg.norm(b["color"] - a["color"], axis=-1)[inside]) / scale
                changes.append(float(step.mean()))
                worst.append(float(step[int(0.99 * len(step)) :].mean()))  # the flicker
            rows.append(
                {
                    "material": name,
                    "setting": setting,
                    "mean_change": float(np.mean(changes)),
                    "worst_1pct_change": float(np.mean(worst)),
                }
            )
            print(
                f"| {name} | {setting} | {100 * rows[-1]['mean_change']:.2f} % "
                f"| {100 * rows[-1]['worst_1pct_change']:.1f} % |",
                flush=True,
            )
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", default=str(HERE / "results" / "accuracy_gl.json"))
    parser.add_argument(
        "--part",
        choices=("all", "per-pixel", "supersampled", "tuning", "held-out", "presets", "temporal"),
        default="all",
    )
    parser.add_argument(
        "--materials",
        nargs="+",
        default=None,
        help="per-pixel part: only these (one_of_each's names, or ggx-normal-map: glTF GGX "
        "with a normal map)",
    )
    args = parser.parse_args(argv)

    from prtar.render.gl import create_context

    ctx = create_context()
    path = Path(args.json)
    result = json.loads(path.read_text()) if path.exists() else {}
    result["machine"] = _common.machine("moderngl", renderer=ctx.info["GL_RENDERER"])
    if args.part in ("all", "per-pixel"):
        result["rows"] = per_pixel(ctx, args.materials)
    if args.part in ("all", "supersampled"):
        result["supersampled"] = supersampled(ctx)
    if args.part in ("all", "tuning"):
        result["tuning"] = other_cases(ctx, TUNING_CASES)
    if args.part in ("all", "held-out"):
        result["held_out"] = other_cases(ctx, HELD_OUT_CASES)
    if args.part in ("all", "presets"):
        result["presets"] = presets(ctx)
    if args.part in ("all", "temporal"):
        result["temporal"] = temporal(ctx)
    out = _common.write_json(args.json, result, indent=2)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
