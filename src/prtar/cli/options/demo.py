"""``prtar demo``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.demo`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import add_command, add_force, add_quiet, declare_outputs


def register(sub) -> None:
    p = add_command(
        sub,
        "demo",
        "run the whole pipeline on the embedded sample data and write an HTML report",
        "Precompute the bunny, light it from a synthetic fisheye view of a sample HDRI, "
        "composite it into a synthetic marker video, and write the video, stills and "
        "report.html (opens offline).",
    )
    p.add_argument("-o", "--output", default="demo_out", help="output folder")
    p.add_argument("--short", action="store_true", help="a short sequence (for a quick check)")
    add_force(p)
    add_quiet(p, "no progress display (the report's path still prints)")
    declare_outputs(p, output="folder")
