"""``prtar precompute MODEL -o ASSET``: visibility → SSDF → PCA, in one asset file."""

from __future__ import annotations

from prtar.cli._common import add_command, declare_outputs


def register(sub) -> None:
    p = add_command(
        sub,
        "precompute",
        help="precompute a model's SSDF visibility (ray casting, SSDF, PCA) into an asset",
    )
    p.add_argument("model", metavar="MODEL", help="mesh file: GLB/glTF (Draco too), OBJ, PLY")
    p.add_argument("-o", "--output", metavar="ASSET", required=True, help="asset file to write")
    p.add_argument(
        "--resolution", type=int, default=32, help="cube-map texels per face edge R (6R² dirs)"
    )
    p.add_argument(
        "--components",
        type=int,
        default=None,
        metavar="K",
        help="PCA components (≤ 48); default: the smallest K meeting --error-target",
    )
    p.add_argument(
        "--error-target",
        type=float,
        default=0.05,
        metavar="RAD",
        help="RMS SSDF reconstruction error (radians) that picks K",
    )
    p.add_argument(
        "--no-floor",
        dest="floor",
        action="store_false",
        help="no floor plane: the lower hemisphere is not occluded and no floor receiver",
    )
    p.add_argument(
        "--floor-extent",
        type=float,
        default=12.0,  # = prtar.visibility.precompute.FLOOR_EXTENT (tested)
        help="floor receiver half-size, in units of the footprint's larger half-size",
    )
    p.add_argument(
        "--floor-resolution",
        type=int,
        default=128,  # = FLOOR_RESOLUTION (tested)
        help="floor receiver points per side",
    )
    p.add_argument(
        "--up",
        default="+Y",
        choices=("+X", "-X", "+Y", "-Y", "+Z", "-Z"),
        help="the file's up axis (glTF: +Y), rotated onto world +Z",
    )
    size = p.add_mutually_exclusive_group()
    size.add_argument("--scale", type=float, default=1.0, help="metres per file unit")
    size.add_argument(
        "--height",
        type=float,
        default=None,
        metavar="M",
        help="rescale so the object is this tall (metres)",
    )
    p.add_argument(
        "--no-place",
        dest="place",
        action="store_false",
        help="keep the file's position instead of standing the object on z = 0, centred",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    declare_outputs(p, output="file")
    p.set_defaults(func=run)


def memory_needed(points: int, resolution: int) -> int:
    """Bytes the SSDF matrix of ``points`` points on the 6R² grid takes (float32), the part
    of a precompute that grows with both: a lower bound on its peak memory."""
    return 4 * int(points) * 6 * int(resolution) ** 2


def physical_memory() -> int:
    """This machine's memory in bytes (0 where the OS does not say)."""
    import os

    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return 0


def run(args) -> int:
    import time

    from rich.console import Console
    from rich.table import Table

    from prtar.errors import PrtarError
    from prtar.visibility import load_mesh, pca, precompute

    if args.resolution < 1:
        raise PrtarError(f"--resolution must be ≥ 1, got {args.resolution}")
    if args.components is not None and not 0 <= args.components <= pca.MAX_COMPONENTS:
        raise PrtarError(f"--components must be in [0, {pca.MAX_COMPONENTS}]")
    if not args.error_target > 0:
        raise PrtarError(f"--error-target must be > 0 radians, got {args.error_target}")
    if args.floor_resolution < 1 or not args.floor_extent > 0:
        raise PrtarError("--floor-resolution must be ≥ 1 and --floor-extent > 0")
    mesh = load_mesh(
        args.model, place_on_floor=args.place, up=args.up, scale=args.scale, height=args.height
    )
    points = len(mesh.vertices) + (args.floor_resolution**2 if args.floor else 0)
    need = memory_needed(points, args.resolution)
    have = physical_memory()
    if have and need > 0.8 * have:
        raise PrtarError(
            f"--resolution {args.resolution} needs about {need / 2**30:,.1f} GiB "
            f"({points:,} points × {6 * args.resolution**2:,} directions × 4 bytes); this "
            f"machine has {have / 2**30:.1f} GiB: lower --resolution or --floor-resolution"
        )
    asset = precompute(
        mesh,
        resolution=args.resolution,
        components=args.components,
        error_target=args.error_target,
        floor=args.floor,
        floor_extent=args.floor_extent,
        floor_resolution=args.floor_resolution,
        progress=not args.quiet,
    )
    t = time.perf_counter()
    asset.save(args.output)
    write = time.perf_counter() - t
    info, times = asset.info, asset.info["timings_s"]
    console = Console(stderr=False)
    table = Table(title=f"prtar precompute → {args.output}", show_header=False)
    table.add_row("vertices", f"{len(asset.vertices):,} ({len(asset.faces):,} triangles)")
    lo, hi = asset.vertices.min(axis=0), asset.vertices.max(axis=0)
    table.add_row("size", " × ".join(f"{v:.3g}" for v in hi - lo) + " m (x × y × z)")
    table.add_row("directions", f"{asset.directions.shape[0]:,} (R = {asset.resolution})")
    table.add_row("rays cast", f"{info['rays']:,} of {info['directions_total']:,} directions")
    table.add_row(
        "K",
        f"{asset.components}"
        + (" (forced)" if args.components is not None else f" (target {args.error_target} rad)"),
    )
    table.add_row(
        "error", f"RMS {info['rms_error_rad']:.4f} rad, sign flips {100 * info['sign_flips']:.2f} %"
    )
    if len(asset.floor_points):
        gy, gx = asset.floor_shape
        table.add_row(
            "floor",
            f"{gy}×{gx} points, exact occlusion ({len(asset.floor_runs):,} runs of blocked "
            "directions)",
        )
    table.add_row(
        "time (s)",
        f"rays {times['rays']:.2f} (Embree {times['embree']:.2f}) / SSDF "
        f"{times['ssdf']:.2f} (worker threads, overlapping the rays) / PCA {times['pca']:.2f} / "
        f"write {write:.2f}; total {times['wall'] + write:.2f}",
    )
    table.add_row(
        "CPU (s)",
        f"rays {times['rays_cpu']:.2f} / SSDF {times['ssdf_cpu']:.2f} / PCA {times['pca_cpu']:.2f}",
    )
    console.print(table)
    return 0
