"""Regenerate the validation table of docs/validation.md (issues 7 and 10).

For each sample model × HDRI × material (diffuse, glossy) it runs
``prtar.validate.compare.run`` (the ``prtar validate`` pipeline), writes every figure to
``benchmarks/results/validation.json`` and rewrites the table between the markers in
``docs/validation.md``. Assets are precomputed once into ``--cache``. HDRIs are the committed
samples (``prtar.data.HDRIS``) or, by name, any map of the ``@pmndrs/assets`` package, fetched
with npm into its own cache by ``benchmarks/_hdris.py`` (``--hdris all``: every one of them).

    .venv/bin/python benchmarks/validation_table.py --size 512 --spp 256
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
#: PCA components of the SSDF/PCA ablation asset (the contract's maximum).
PCA_ABLATION_K = 48
#: The label of prtar as it was before issue 10 (``--before``).
BEFORE = "prtar (numpy), before issue 10"
BEGIN = "<!-- validation-table:begin -->"
END = "<!-- validation-table:end -->"
GI_BEGIN = "<!-- validation-gi-table:begin -->"
GI_END = "<!-- validation-gi-table:end -->"


def _asset(
    model: str,
    cache: Path,
    height: float,
    components: int | None = None,
    error_target: float | None = None,
):
    from prtar import data, visibility

    suffix = "" if components is None else f"_k{components}"
    suffix += "" if error_target is None else f"_e{error_target:g}"
    path = cache / f"{model}_{height:g}{suffix}.npz"
    if path.is_file():
        return visibility.load(path)
    mesh = visibility.load_mesh(data.path(f"{model}.glb"), height=height)
    kw = {} if error_target is None else {"error_target": error_target}
    asset = visibility.precompute(mesh, components=components, progress=False, **kw)
    cache.mkdir(parents=True, exist_ok=True)
    asset.save(path)
    return asset


def _pick(rows, method, reference="mitsuba direct", region="all"):
    for r in rows:
        if r["method"] == method and r["reference"] == reference and r["region"] == region:
            return r
    return None


def _psnr(row) -> str:
    return "—" if row is None else f"{row['psnr_db']:.1f}"


def table(results: list[dict]) -> str:
    """Two markdown tables: every method on object + floor (PSNR / SSIM), and PSNR on the
    object's interior (no silhouettes) with the ablations."""
    from prtar.validate import compare

    cols = [
        compare.PRTAR_GL,
        compare.PRTAR_NUMPY,
        compare.GROUND_TRUTH,
        compare.POINT_LIGHTS,
        compare.SH_PRT,
    ]
    if any(r["method"] == BEFORE for res in results for r in res["metrics"]):
        cols.insert(2, BEFORE)
    head = (
        "| model | HDRI | material | Mitsuba noise floor | " + " | ".join(cols) + " | Mitsuba GI |"
    )
    lines = [head, "|" + "---|" * (len(cols) + 5)]
    for res in results:
        rows = res["metrics"]
        cells = []
        for c in cols:
            r = _pick(rows, c)
            cells.append("—" if r is None else f"{r['psnr_db']:.1f} / {r['ssim']:.3f}")
        lines.append(
            f"| {res['model']} | {res['hdri']} | {res['material']} | "
            f"{res['noise_floor_db'].get('mitsuba direct', float('nan')):.1f} | "
            + " | ".join(cells)
            + f" | {_psnr(_pick(rows, 'mitsuba GI'))} |"
        )
    ablations = sorted(
        {r["method"] for res in results for r in res["metrics"]}
        - set(cols)
        - {"mitsuba GI", "mitsuba direct"}
    )
    icols = cols + ablations
    lines += [
        "",
        "PSNR (dB) on the object's interior (fully covered pixels, one pixel in from every "
        "edge) against Mitsuba direct, with the ablations:",
        "",
        "| model | HDRI | material | " + " | ".join(icols) + " | diffuse term err | "
        "specular term err |",
        "|" + "---|" * (len(icols) + 5),
    ]
    for res in results:
        rows = res["metrics"]
        terms = {t["term"]: t["error_over_total"] for t in res.get("terms", [])}
        lines.append(
            f"| {res['model']} | {res['hdri']} | {res['material']} | "
            + " | ".join(_psnr(_pick(rows, c, region="interior")) for c in icols)
            + f" | {_pct(terms.get('diffuse'))} | {_pct(terms.get('specular'))} |"
        )
    return "\n".join(lines)


def gi_table(results: list[dict]) -> str:
    """The global-illumination table: prtar with the scenes' floor albedo against Mitsuba GI
    (object: linear relative RMS, Mitsuba's noise included; floor: the ratio's MAE, mean of
    the channels, beside Mitsuba's own), and prtar's direct light against the same."""
    from prtar.validate import compare

    cols = [compare.PRTAR_GL_GI, compare.PRTAR_NUMPY_GI, compare.PRTAR_GL]
    lines = [
        "| model | HDRI | material | "
        + " | ".join(f"{c}: object / floor" for c in cols)
        + " | Mitsuba GI's floor noise | the direct light: prtar (GL) vs Mitsuba direct |",
        "|" + "---|" * (len(cols) + 5),
    ]
    for res in results:
        rows = res["metrics"]
        if _pick(rows, compare.PRTAR_GL_GI, "mitsuba GI") is None:
            continue
        cells = []
        noise = "—"
        for c in cols:
            obj = _pick(rows, c, "mitsuba GI", "object")
            floor = _pick(rows, c, "mitsuba GI", "floor")
            if obj is None:
                cells.append("—")
                continue
            mae = "—" if floor is None else f"{np.mean(floor['floor_ratio_mae_rgb']):.4f}"
            if floor is not None:
                noise = f"{np.mean(floor['floor_ratio_noise_mae_rgb']):.4f}"
            cells.append(f"{_pct(obj['rel_rmse'])} / {mae}")
        direct = _pick(rows, compare.PRTAR_GL, "mitsuba direct", "object")
        direct_floor = _pick(rows, compare.PRTAR_GL, "mitsuba direct", "floor")
        plain = "—"
        if direct is not None:
            plain = _pct(direct["rel_rmse"])
            if direct_floor is not None:
                plain += f" / {np.mean(direct_floor['floor_ratio_mae_rgb']):.4f}"
        lines.append(
            f"| {res['model']} | {res['hdri']} | {res['material']} | "
            + " | ".join(cells)
            + f" | {noise} | {plain} |"
        )
    return "\n".join(lines)


def _pct(x) -> str:
    return "—" if x is None else f"{100 * x:.1f} %"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--size", type=int, default=512)
    p.add_argument("--spp", type=int, default=256)
    from prtar.cli._common import add_option

    add_option(
        p,
        "--aa-grid",
        dest="samples",
        type=int,
        default=2,
        metavar="N",
        help="anti-aliasing grid per axis of the numpy renderers, as prtar validate's",
        deprecated=["--samples"],
    )
    p.add_argument("--quadrature", type=int, nargs=2, default=(32, 64))
    p.add_argument("--models", nargs="*", default=None)
    p.add_argument("--hdris", nargs="*", default=None)
    p.add_argument("--materials", nargs="*", default=("diffuse", "glossy"))
    p.add_argument("--no-gi", action="store_true")
    p.add_argument("--skip-truth", action="store_true", help="leave the quadrature truth out")
    p.add_argument(
        "--only",
        nargs="+",
        default=None,
        choices=("gl", "numpy", "truth", "points", "sh"),
        help="render only these methods (to refresh them; merge with --combine)",
    )
    p.add_argument(
        "--cache",
        type=Path,
        default=Path(tempfile.gettempdir()) / "prtar_validation_cache",
        help="assets and Mitsuba renders are kept here between runs",
    )
    p.add_argument(
        "--pca-ablation",
        action="store_true",
        help=f"also render prtar with a {PCA_ABLATION_K}-component SSDF PCA per model",
    )
    p.add_argument(
        "--before",
        action="store_true",
        help=f"also render prtar as it was before issue 10 ({BEFORE}): K = 12 (error target "
        "0.05 rad), 8 lobes without lamp detection, no SH residual",
    )
    p.add_argument(
        "--mitsuba-only",
        action="store_true",
        help="only fill the cache with Mitsuba's renders (no table)",
    )
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        help="write the results as JSON here (--combine: default benchmarks/results/"
        "validation.json; a rendering run writes none unless asked)",
    )
    p.add_argument(
        "--doc",
        type=Path,
        default=None,
        help="replace the table in this Markdown file (--combine: default docs/validation.md; "
        "a rendering run, often of a few scenes, touches no doc unless asked)",
    )
    p.add_argument("--report-dir", type=Path, default=None, help="also write HTML reports here")
    p.add_argument(
        "--combine",
        nargs="+",
        type=Path,
        default=None,
        help="no rendering: merge these earlier JSON outputs into --out and the table",
    )
    args = p.parse_args(argv)
    if args.combine:
        args.out = args.out or ROOT / "benchmarks" / "results" / "validation.json"
        args.doc = args.doc or ROOT / "docs" / "validation.md"
        parts = [json.loads(path.read_text()) for path in args.combine]
        meta = {"combined": [part["meta"] for part in parts]}
        _write(args, meta, _merge([r for part in parts for r in part["results"]]))
        return 0

    from prtar import data
    from prtar.cli.validate import load_light, material_for
    from prtar.validate import compare, report

    models = args.models or list(data.MODELS)
    hdris = args.hdris or list(data.HDRIS)
    hdri_files = {name: data.path(f"{name}.exr") for name in data.HDRIS}
    if any(h not in hdri_files for h in hdris):
        from _hdris import fetch

        fetched = fetch()
        hdri_files = {**fetched, **hdri_files}
        if hdris == ["all"]:
            hdris = list(fetched)
    methods = [m for m in compare.METHODS if not (args.skip_truth and m == compare.GROUND_TRUTH)]
    if args.only:
        from prtar.cli.validate import METHOD_NAMES

        methods = [METHOD_NAMES[m] for m in args.only]
    results = []
    t_all = time.perf_counter()
    for model in models:
        asset = _asset(model, args.cache, 0.2)
        camera = compare.default_camera(asset.vertices, args.size)
        variants = {}
        if args.pca_ablation and not args.mitsuba_only:
            variants[f"prtar (numpy), K = {PCA_ABLATION_K}"] = _asset(
                model, args.cache, 0.2, PCA_ABLATION_K
            )
        before_asset = None
        if args.before and not args.mitsuba_only:
            import dataclasses

            before_asset = dataclasses.replace(
                _asset(model, args.cache, 0.2, error_target=0.05), sh_transfer=None
            )
        for hdri in hdris:
            if args.mitsuba_only:
                from types import SimpleNamespace

                from prtar.lighting.envmap import read_environment

                light = SimpleNamespace(environment=read_environment(hdri_files[hdri]))
            else:
                light_path = args.cache / f"{hdri}.light"
                if light_path.is_file():
                    light = load_light(str(light_path))
                else:
                    light = load_light(str(hdri_files[hdri]))
                    light.save(light_path)
            scene_variants = dict(variants)
            if before_asset is not None:
                from prtar.lighting import fit as fit_

                old = dataclasses.replace(
                    light,
                    lobes=fit_.fit_sg(light.environment, lobes=8, lamps=False).lobes,
                    residual_sh=None,
                    source={},
                    _padded=None,
                )
                scene_variants[BEFORE] = (before_asset, old)
            for mat_name in args.materials:
                t0 = time.perf_counter()
                res = compare.run(
                    asset,
                    light,
                    material_for(mat_name, asset.material),
                    camera,
                    spp=args.spp,
                    samples=args.samples,
                    gi=not args.no_gi,
                    methods=[] if args.mitsuba_only else methods,
                    quadrature=tuple(args.quadrature),
                    cache=args.cache,
                    variants=scene_variants,
                )
                summary = report.summary(res)
                summary.update(model=model, hdri=hdri, material=mat_name)
                results.append(summary)
                if args.report_dir:
                    report.write(res, args.report_dir / f"{model}_{hdri}_{mat_name}")
                print(
                    f"{model} {hdri} {mat_name}: {time.perf_counter() - t0:.0f} s "
                    f"errors={res.errors}",
                    file=sys.stderr,
                )
    if args.mitsuba_only:
        return 0
    meta = {
        "command": "benchmarks/validation_table.py " + " ".join(argv or sys.argv[1:]),
        "size": args.size,
        "spp": args.spp,
        "machine": {
            "python": platform.python_version(),
            "platform": platform.platform(),
            "processor": platform.processor(),
        },
        "wall_s": time.perf_counter() - t_all,
        "numpy": np.__version__,
    }
    _write(args, meta, results)
    return 0


def _merge(results: list[dict]) -> list[dict]:
    """Results of the same scene merged in order; a later run's rows replace earlier ones."""
    merged: dict[tuple, dict] = {}
    for res in results:
        key = (res["model"], res["hdri"], res["material"])
        if key not in merged:
            merged[key] = json.loads(json.dumps(res))
            continue
        old = merged[key]
        new_keys = {(r["method"], r["reference"], r["region"]) for r in res["metrics"]}
        old["metrics"] = [
            r for r in old["metrics"] if (r["method"], r["reference"], r["region"]) not in new_keys
        ] + res["metrics"]
        old["seconds"].update(res["seconds"])
        old["errors"] = {k: v for k, v in old["errors"].items() if k not in res["seconds"]}
        old["errors"].update(res["errors"])
        if res.get("terms"):
            old["terms"] = res["terms"]
    return list(merged.values())


def _runs(meta: dict) -> list[dict]:
    """The runs behind a table: a combined table's parts, themselves perhaps combined."""
    if "combined" not in meta:
        return [meta]
    return [run for part in meta["combined"] for run in _runs(part)]


def _write(args, meta: dict, results: list[dict]) -> None:
    from prtar.fileio import atomic_write_bytes

    if args.out is not None:
        data = json.dumps({"meta": meta, "results": results}, indent=1).encode()
        atomic_write_bytes(args.out, data)
    if args.doc is None:
        print(table(results))
        print(gi_table(results))
        return
    text = args.doc.read_text(encoding="utf-8") if args.doc.is_file() else f"{BEGIN}\n{END}\n"
    runs = _runs(meta)
    note = "".join(
        f"\n_`{m['command']}` — {m['size']}×{m['size']}, {m['spp']} spp, "
        f"{m['wall_s'] / 60:.0f} min_\n"
        for m in runs
    )
    # each table between its own markers, where the document has them
    for begin, end, make in ((BEGIN, END, table), (GI_BEGIN, GI_END, gi_table)):
        if begin in text and end in text:
            a, rest = text.split(begin, 1)
            _, b = rest.split(end, 1)
            text = a + begin + note + "\n" + make(results) + "\n" + end + b
    atomic_write_bytes(args.doc, text.encode("utf-8"))
    print(table(results))
    print(gi_table(results))


if __name__ == "__main__":
    raise SystemExit(main())
