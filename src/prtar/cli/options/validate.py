"""``prtar validate``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.validate`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import add_command, add_force, add_option, add_quiet, declare_outputs

MATERIALS = ("diffuse", "glossy", "metal", "model")


def register(sub) -> None:
    p = add_command(
        sub,
        "validate",
        "compare prtar with a Mitsuba 3 path tracer and the SH / point-light baselines",
        description=(
            "Render one scene with prtar (numpy reference and GL), the brute-force ground "
            "truth, Mitsuba 3 (direct lighting and full GI) and two baselines (point lights "
            "with shadows; order-3 SH PRT), and write REPORT/index.html with the images, "
            "error images and PSNR / SSIM / max error per pair (and metrics.json). Needs the "
            "reference extra: pip install 'prtar[reference]'."
        ),
    )
    p.add_argument(
        "scene",
        metavar="SCENE_OR_ASSET",
        help="an asset file (prtar precompute), a mesh file, or a sample model name (bunny, suzi)",
    )
    p.add_argument(
        "--light",
        required=True,
        help="a light file, an environment map (EXR/HDR), or a sample HDRI name "
        "(city, studio, sunset)",
    )
    p.add_argument("--spp", type=int, default=256, help="Mitsuba samples per pixel")
    p.add_argument("--size", type=int, default=512, help="image width and height (pixels)")
    p.add_argument(
        "--material",
        choices=MATERIALS,
        default="diffuse",
        help="diffuse: Lambert, albedo 0.8; glossy: glTF GGX dielectric, base 0.8, "
        "roughness 0.3; metal: glTF GGX metal, base 0.9, roughness 0.3; model: the mesh's "
        "own glTF material",
    )
    p.add_argument(
        "--height", type=float, default=0.2, help="object height (metres) when given a mesh"
    )
    add_option(
        p,
        "--aa-grid",
        dest="samples",
        type=int,
        default=2,
        metavar="N",
        help="anti-aliasing grid per axis of the numpy renderers (N² rays per pixel)",
        deprecated=["--samples"],
    )
    p.add_argument(
        "--quadrature",
        type=int,
        nargs=2,
        default=(32, 64),
        metavar=("H", "W"),
        help="ground-truth quadrature grid (H·W rays per shading point)",
    )
    p.add_argument("--no-gi", action="store_true", help="skip Mitsuba's global-illumination run")
    p.add_argument(
        "--skip",
        nargs="*",
        default=[],
        choices=("gl", "numpy", "truth", "points", "sh"),
        help="methods to leave out",
    )
    p.add_argument("--variant", default=None, help="Mitsuba variant (default: llvm_ad_rgb)")
    p.add_argument("-o", "--output", required=True, help="report folder")
    add_force(p)
    add_quiet(p)
    declare_outputs(p, output="folder")
