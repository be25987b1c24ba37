"""``prtar light``: environment map or fisheye frame(s) → a light file (SG lobes + prefiltered
specular levels), with a summary and an optional preview picture."""

from __future__ import annotations

import contextlib
import sys
import time

import numpy as np
from rich.console import Console

from prtar import lighting, suffixes
from prtar.cli._common import (
    auto_or_number,
    check_input,
    finite,
)
from prtar.errors import PrtarError
from prtar.lighting import report
from prtar.lighting.fit import MAX_LOBES
from prtar.lighting.scale import default_scale, scaled
from prtar.progress import status


def rotation_matrix(values: list[float] | None):
    """3 angles (degrees, R = Rz Ry Rx) or 9 row-major numbers → (3, 3); None → None."""
    if values is None:
        return None
    if not np.all(np.isfinite(values)):
        raise PrtarError(f"--rotation must be finite numbers, got {values}")
    if len(values) == 9:
        r = np.asarray(values, dtype=float).reshape(3, 3)
        if not (np.allclose(r @ r.T, np.eye(3), atol=1e-4) and np.linalg.det(r) > 0):
            raise PrtarError("--rotation's 9 numbers are not a rotation (orthonormal, det +1)")
        return r
    if len(values) != 3:
        raise PrtarError(f"--rotation takes 3 angles or 9 numbers, got {len(values)}")
    x, y, z = np.radians(values)
    rx = np.array([[1, 0, 0], [0, np.cos(x), -np.sin(x)], [0, np.sin(x), np.cos(x)]])
    ry = np.array([[np.cos(y), 0, np.sin(y)], [0, 1, 0], [-np.sin(y), 0, np.cos(y)]])
    rz = np.array([[np.cos(z), -np.sin(z), 0], [np.sin(z), np.cos(z), 0], [0, 0, 1]])
    return rz @ ry @ rx


def parse_scale(text: str) -> float | None:
    """``--scale``: None for auto, else a finite factor > 0."""
    value = auto_or_number(text, "--scale", "a number > 0")
    return None if value is None else finite(value, "--scale", 0.0)


def unscaled_input(args) -> bool:
    """The input has no absolute scale: an 8-bit (display-referred) fisheye photo or
    bracketed exposures."""
    return bool(args.exposures) or (
        args.fisheye and suffixes.suffix(args.input[0]) not in suffixes.HDR_IMAGE
    )


def check_light_options(args) -> None:
    """The fisheye and HDR options: finite, in range, the inputs there (before any work)."""
    for path in args.input:
        check_input(path, "image", "INPUT")
    finite(args.fov, "--fov (degrees)", 0.0, 360.0)
    if args.radius is not None:
        finite(args.radius, "--radius (pixels)", 0.0)
    if args.center is not None:
        for v in args.center:
            finite(v, "--center (pixels)")
    if args.floor_albedo is not None:
        finite(args.floor_albedo, "--floor-albedo", 0.0, 1.0, low_open=False)
    for t in args.exposures or ():
        finite(t, "--exposures (seconds)", 0.0)
    parse_scale(args.scale)
    if not args.fisheye and (args.radius is not None or args.center is not None):
        raise PrtarError("--center and --radius describe a fisheye image: add --fisheye-input")


def run(args) -> int:
    console = Console(stderr=True)

    if args.lobes is not None and not 1 <= args.lobes <= MAX_LOBES:
        raise PrtarError(f"--lobes must be 1 … {MAX_LOBES}, got {args.lobes}")
    check_light_options(args)
    exposures = None
    if args.exposures:
        if len(args.exposures) != len(args.input):
            raise PrtarError(f"{len(args.input)} INPUTs but {len(args.exposures)} exposure times")
        exposures = list(zip(args.input, args.exposures, strict=True))
    elif len(args.input) != 1:
        raise PrtarError("several INPUTs need --exposures (one time each)")
    start = time.perf_counter()
    building = (
        contextlib.nullcontext()
        if args.quiet
        else status("prtar light", "building the light (fit + prefilter)", console)
    )
    with building:
        light = lighting.from_file(
            args.input[0],
            fisheye=args.fisheye,
            lens=args.lens,
            fov=args.fov,
            center=None if args.center is None else tuple(args.center),
            radius=args.radius,
            detect=args.detect_circle,
            fisheye_to_marker=rotation_matrix(args.rotation),
            floor_albedo=args.floor_albedo,
            exposures=exposures,
            lobes=args.lobes,
        )
        factor = parse_scale(args.scale)
        warn = factor is None and unscaled_input(args)
        if factor is None:
            factor = default_scale(light) if warn else 1.0
        if factor != 1.0:
            light = scaled(light, factor)
            light.source["radiance_scale"] = factor
        elapsed = time.perf_counter() - start
        errors = report.irradiance_errors(light)
        light.source.update({k: round(v, 5) for k, v in errors.items()})
        light.save(args.output)
        if args.preview:
            report.write_preview(args.preview, light)
    print(
        f"{args.output}: {len(light.lobes)} SG lobes, 7 prefiltered levels "
        f"(cube {', '.join(str(level.shape[1]) for level in light.prefiltered_levels)}), "
        f"{elapsed:.2f} s (fit {light.source['fit_seconds']:.2f} s, "
        f"prefilter {light.source['prefilter_seconds']:.2f} s)"
    )
    print(
        f"irradiance error (relative RMS over {report.CHECK_NORMALS} normals vs brute force): "
        f"SG {errors['irradiance_error_sg']:.2%} ({light.source.get('lamp_lobes', 0)} of the "
        f"lobes on lamps), SG + SH residual {errors['irradiance_error_hybrid']:.2%}, SH-L2 "
        f"{errors['irradiance_error_sh2']:.2%}"
    )
    if warn:
        print(
            f"prtar light: warning: "
            f"{'bracketed exposures have' if args.exposures else 'an 8-bit fisheye photo has'} "
            f"no absolute scale: radiance ×{factor:.4g}, so that a white card reads 1 "
            "(incident metering); for true scale add --scale FACTOR from a reference of "
            "known radiance, or let `prtar ar` meter the marker's white paper",
            file=sys.stderr,
        )
    if "saturated_pixels" in light.source:
        print(f"saturated in every exposure: {light.source['saturated_pixels']} pixels")
    if args.preview:
        print(f"preview: {args.preview}")
    return 0
