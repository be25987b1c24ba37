"""``prtar track``: the marker pose per frame, for checking tracking on its own."""

from __future__ import annotations

import json
import sys

from rich.progress import Progress

from prtar.ar import calibration
from prtar.ar.pose import MarkerTracker
from prtar.ar.session import track_records
from prtar.ar.video import FrameSource, write_json
from prtar.cli._common import (
    warn_if_truncated,
)
from prtar.cli._load import parse_marker


def run(args) -> int:
    target = parse_marker(args.marker)
    calib = calibration.load(args.calib)
    source = FrameSource(args.input)

    def make_tracker(width, height):
        c = calib.scaled_to(width, height)
        return MarkerTracker(
            target, c.camera_matrix, c.distortion, args.refinement, filtered=not args.raw
        )

    with Progress(transient=True, disable=args.json or args.quiet) as bar:
        task = bar.add_task("tracking", total=len(source) or None)
        records = track_records(
            source, make_tracker, progress=lambda n: bar.update(task, completed=n)
        )
    warn_if_truncated(source, len(records))
    if args.output:
        write_json(args.output, records)
    if args.json:
        json.dump(records, sys.stdout, indent=1)
        print()
    else:
        print(f"{'frame':>5} {'status':8} {'tx':>8} {'ty':>8} {'tz':>8} {'err px':>7}")
        for r in records:
            t = r["tvec"] or [float("nan")] * 3
            e = r["reprojection_error_px"]
            print(
                f"{r['frame']:5d} {r['status']:8} {t[0]:8.4f} {t[1]:8.4f} {t[2]:8.4f} "
                f"{'' if e is None else f'{e:7.3f}'}"
            )
    return 0
