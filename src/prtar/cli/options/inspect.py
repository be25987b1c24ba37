"""``prtar inspect``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.inspect`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import FORCE_FILES, add_command, add_force, declare_outputs


def register(sub) -> None:
    p = add_command(
        sub,
        "inspect",
        help="show what a precomputed asset holds, and one vertex's visibility/SSDF/PCA",
    )
    p.add_argument("asset", metavar="ASSET", help="asset file from `prtar precompute`")
    p.add_argument("--vertex", type=int, default=None, metavar="I", help="vertex to examine")
    p.add_argument(
        "--floor-point",
        type=int,
        default=None,
        metavar="J",
        help="floor receiver point to examine instead of a vertex",
    )
    p.add_argument(
        "--png",
        default=None,
        metavar="OUT",
        help="draw the examined point's visibility, exact SSDF and PCA SSDF as cube crosses",
    )
    add_force(p, FORCE_FILES)
    declare_outputs(p, png="png")
