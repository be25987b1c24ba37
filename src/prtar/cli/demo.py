"""``prtar demo``: the whole pipeline from the embedded data, with an HTML report."""

from __future__ import annotations

import io

from rich.console import Console

from prtar.ar import demo
from prtar.cli._common import add_command, add_force, add_quiet, declare_outputs
from prtar.fileio import atomic_folder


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
    p.set_defaults(func=run)


def run(args) -> int:
    # Built beside the output and swapped in when complete: an interrupted run leaves the
    # earlier folder whole, never a mix of two runs.
    with atomic_folder(args.output) as folder:
        console = None
        if args.quiet:  # the demo's steps and progress go nowhere
            console = Console(file=io.StringIO())
        demo.run(folder, console=console, frames=(16, 6, 10) if args.short else None)
    print(f"report: {args.output}/report.html")
    return 0
