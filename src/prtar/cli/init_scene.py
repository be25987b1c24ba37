"""``prtar init-scene``: write a commented scene-file template."""

from __future__ import annotations

from prtar.ar import scene
from prtar.fileio import atomic_write_bytes


def run(args) -> int:
    if args.force:
        atomic_write_bytes(args.output, scene.TEMPLATE.encode())
    else:
        scene.write_template(args.output)  # refuses an existing file
    print(f"wrote {args.output}: edit the marker, calibration, asset and light, then `prtar ar`")
    return 0
