"""``prtar light``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.light`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import (
    FORCE_FILES,
    add_command,
    add_force,
    add_option,
    add_quiet,
    declare_outputs,
)


def register(sub) -> None:
    p = add_command(
        sub,
        "light",
        help="build a light file from an HDR environment map or an upward fisheye image",
        description=(
            "Fit the diffuse SG light and prefilter the specular levels of an environment map "
            "(EXR, HDR, PNG/JPEG as sRGB; equirectangular, +Z up) or of a circular fisheye image "
            "(--fisheye-input), or of bracketed 8-bit fisheye exposures (several INPUTs with "
            "--exposures). Prints the lobes, the time and the irradiance error against "
            "brute-force quadrature of the map, beside order-2 spherical harmonics."
        ),
    )
    p.add_argument("input", nargs="+", metavar="INPUT", help="map or fisheye image(s)")
    p.add_argument("-o", "--output", required=True, metavar="OUT", help="light file (.npz)")
    add_option(
        p,
        "--fisheye-input",
        dest="fisheye",
        action="store_true",
        help="INPUT is a circular fisheye image (not an equirectangular map)",
        deprecated=["--fisheye"],
    )
    add_option(
        p,
        "--lens-model",
        dest="lens",
        default="equidistant",
        metavar="MODEL|CALIB",
        help="the fisheye's lens model: equidistant | equisolid | stereographic | an OpenCV "
        "calib .yaml with K and D",
        deprecated=["--lens"],
    )
    p.add_argument("--fov", type=float, default=185.0, help="fisheye field of view, degrees")
    p.add_argument(
        "--center", type=float, nargs=2, metavar=("X", "Y"), help="image-circle centre, px"
    )
    p.add_argument("--radius", type=float, help="image-circle radius, px")
    p.add_argument(
        "--detect-circle", action="store_true", help="find the image circle (threshold + contour)"
    )
    p.add_argument(
        "--rotation",
        type=float,
        nargs="+",
        metavar="R",
        help="fisheye→marker rotation: 3 angles in degrees (x, y, z; R = Rz Ry Rx) or 9 "
        "numbers, a row-major 3×3 matrix (default: identity, camera looks along +Z)",
    )
    p.add_argument(
        "--floor-albedo",
        type=float,
        metavar="A",
        help="fill the unseen lower hemisphere with a diffuse floor of this albedo "
        "(default: black)",
    )
    p.add_argument(
        "--exposures",
        type=float,
        nargs="+",
        metavar="SECONDS",
        help="exposure time of each INPUT: merge them to HDR (Debevec)",
    )
    p.add_argument(
        "--scale",
        default="auto",
        metavar="auto|FACTOR",
        help="multiply the radiance by FACTOR (1: the camera's own units); auto: an 8-bit "
        "fisheye photo or bracketed exposures, which have no absolute scale, are scaled so "
        "that a white diffuse card reads 1 (incident-light metering, prtar.lighting.scale), "
        "with a warning; an HDR input keeps its values (default auto)",
    )
    p.add_argument(
        "--lobes",
        type=int,
        default=None,
        help="number of diffuse SG lobes (1–16); default: chosen by fit error (lamps get "
        "sharp lobes of their own; up to 16)",
    )
    p.add_argument("--preview", metavar="PNG", help="write map | SG reconstruction | irradiance")
    add_force(p, FORCE_FILES)
    add_quiet(p)
    declare_outputs(p, output="file", preview="png")
