"""``prtar precompute``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.precompute`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import add_command, add_force, add_quiet


def register(sub) -> None:
    p = add_command(
        sub,
        "precompute",
        help="precompute a model's SSDF visibility (ray casting, SSDF, PCA) into an asset",
    )
    p.add_argument(
        "model", metavar="MODEL", nargs="+", help="mesh file(s): GLB/glTF (Draco too), OBJ, PLY"
    )
    p.add_argument(
        "-o",
        "--output",
        metavar="ASSET|FOLDER",
        required=True,
        help="asset file to write; with several models a folder (MODEL stem + .prtar)",
    )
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
        default=0.016,  # = prtar.visibility.pca.DEFAULT_ERROR_TARGET (tested)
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
    p.add_argument(
        "--memory",
        default=None,
        metavar="SIZE",
        help="memory budget, e.g. 4GB (None: all in memory): SSDF rows beyond a quarter of "
        "it stream to disk; with --workers, the workers' total",
    )
    p.add_argument(
        "--scratch",
        default=None,
        metavar="DIR",
        help="folder for the out-of-core SSDF chunk files (None: the temporary folder)",
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument(
        "--cluster",
        default=None,
        metavar="tcp://HOST:PORT",
        help="run on the workers of this Dask scheduler",
    )
    where.add_argument(
        "--workers",
        type=int,
        default=None,
        metavar="N",
        help="run on a local Dask cluster of N worker processes",
    )
    add_force(p, "recompute outputs that are complete and current")
    add_quiet(p, "no progress bar")
