"""``prtar validate``: prtar against Mitsuba 3 and the older methods, as an HTML report."""

from __future__ import annotations

import os
from pathlib import Path

from rich.console import Console

from prtar import data, suffixes, visibility
from prtar.cli import _load
from prtar.cli._common import finite
from prtar.cli._load import load_asset
from prtar.errors import PrtarError
from prtar.fileio import atomic_folder
from prtar.materials import Parts
from prtar.materials.material import BlinnPhong, MetallicRoughness
from prtar.progress import display
from prtar.validate import compare, report
from prtar.validate.mitsuba_scene import load_mitsuba

#: --skip / --only names of the methods (``prtar.validate.compare``).
METHOD_NAMES = {
    "gl": "prtar (GL)",
    "numpy": "prtar (numpy)",
    "truth": "ground truth (quadrature)",
    "points": "point lights + shadows [13]",
    "sh": "SH PRT order 3 (Sloan 2002)",
}


def material_for(choice: str, mesh_material: dict | None, asset=None):
    """The named validation material (prtar.materials classes); "model" of an ``asset`` of
    several parts: each part's own glTF factors (``prtar.materials.Parts``)."""
    parts = list(getattr(asset, "parts", None) or [])
    if choice not in ("diffuse", "glossy", "metal") and len(parts) > 1:
        return Parts(
            tuple(material_for(choice, p.material) for p in parts),
            [p.faces for p in parts],
            [p.vertices for p in parts],
            tuple(p.name for p in parts),
        )

    if choice == "diffuse":
        return BlinnPhong(kd=0.8, ks=0.0)
    if choice == "glossy":
        return MetallicRoughness(base_color=(0.8, 0.8, 0.8), metallic=0.0, roughness=0.3)
    if choice == "metal":
        return MetallicRoughness(base_color=(0.9, 0.9, 0.9), metallic=1.0, roughness=0.3)
    m = mesh_material or {}
    return MetallicRoughness(
        base_color=m.get("baseColorFactor", (1.0, 1.0, 1.0, 1.0)),
        metallic=m.get("metallicFactor", 1.0),
        roughness=m.get("roughnessFactor", 1.0),
    )


def load_scene(arg: str, height: float, progress: bool = False):
    """An Asset from an asset file, a mesh file or a sample model name."""
    path = Path(arg)
    if not path.exists() and arg in data.MODELS:
        path = data.path(f"{arg}.glb")
    if not path.exists():
        raise PrtarError("no such asset, mesh or sample model", arg)
    if suffixes.is_mesh(path):
        mesh = visibility.load_mesh(path, height=height)
        return visibility.precompute(mesh, progress=progress)
    return load_asset(str(path), "SCENE_OR_ASSET")


def load_light(arg: str):
    """A Light from a light file, an environment map, or a sample HDRI name."""
    path = Path(arg)
    if not path.exists() and arg in data.HDRIS:
        path = data.path(f"{arg}.exr")
    if not path.exists():
        raise PrtarError("no such light file, environment map or sample HDRI", arg)
    return _load.load_light(str(path))


def run(args) -> int:
    if args.size < 8 or args.spp < 2:
        raise PrtarError(f"need --size ≥ 8 and --spp ≥ 2, got {args.size} and {args.spp}")
    if args.size > 4096:
        raise PrtarError(f"--size must be at most 4096, got {args.size}")
    if not 1 <= args.samples <= 16:
        raise PrtarError(f"--aa-grid must be in 1..16, got {args.samples}")
    if min(args.quadrature) < 2:
        raise PrtarError(
            f"--quadrature H W must both be ≥ 2, got {' '.join(map(str, args.quadrature))}"
        )
    finite(args.height, "--height (metres)", 0.0)
    console = Console(stderr=True)
    load_mitsuba(args.variant)  # fail early, with the install hint, before any precompute
    asset = load_scene(args.scene, args.height, progress=not args.quiet)  # precompute's own
    with display("prtar validate", not args.quiet) as bar:
        # one task over the whole run: loading the light, then each of compare.run's steps
        task = bar.add_task("loading the light (a map is fitted and prefiltered)", total=None)
        light = load_light(args.light)
        material = material_for(args.material, getattr(asset, "material", None), asset)
        camera = compare.default_camera(asset.vertices, args.size)
        skipped = {METHOD_NAMES[s] for s in args.skip}
        methods = [m for m in compare.METHODS if m not in skipped]
        result = compare.run(
            asset,
            light,
            material,
            camera,
            spp=args.spp,
            samples=args.samples,
            gi=not args.no_gi,
            methods=methods,
            quadrature=tuple(args.quadrature),
            variant=args.variant,
            progress=lambda message, done, total: bar.update(
                task, completed=done + 1, total=total + 1, description=message
            ),
        )
    title = f"prtar validate: {os.path.basename(args.scene)} under {args.light}, {args.material}"

    # the report is built beside the output and swapped in whole: a failure part-way leaves
    # the earlier report as it was, never a mix of two runs
    with atomic_folder(args.output) as folder:
        index = Path(args.output) / report.write(result, folder, title).name
    for name, problem in result.errors.items():
        console.print(f"[red]{name} failed:[/] {problem}")
    gi_methods = set(compare.GI_METHODS.values())
    for row in result.metrics:
        # each method against the reference it models: the direct light's or Mitsuba GI
        wanted = "mitsuba GI" if row["method"] in gi_methods else "mitsuba direct"
        if row["reference"] == wanted and row["region"] == "all":
            console.print(
                f"{row['method']:<26} vs {wanted:<15} PSNR {row['psnr_db']:6.2f} dB  "
                f"SSIM {row['ssim']:.4f}"
            )
    console.print(f"report: {index}")
    if result.errors:  # a report whose methods failed is no validation: say so in the status
        console.print(f"[red]{len(result.errors)} method(s) failed; see the report[/]")
        return 1
    return 0
