"""``prtar demo``: the whole pipeline from the embedded data, with an HTML report."""

from __future__ import annotations

import io

from rich.console import Console

from prtar.ar import demo
from prtar.fileio import atomic_folder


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
