"""``prtar init-scene``: write a commented scene-file template."""

from __future__ import annotations

from prtar.ar import scene
from prtar.cli._common import add_command, add_force, declare_outputs
from prtar.fileio import atomic_write_bytes


def register(sub) -> None:
    p = add_command(sub, "init-scene", "write a commented scene file (TOML) template")
    p.add_argument("output", nargs="?", default="scene.toml", help="the scene file to write")
    add_force(p, "replace an existing scene file (refused without it)")
    declare_outputs(p, output="toml")
    p.set_defaults(func=run)


def run(args) -> int:
    if args.force:
        atomic_write_bytes(args.output, scene.TEMPLATE.encode())
    else:
        scene.write_template(args.output)  # refuses an existing file
    print(f"wrote {args.output}: edit the marker, calibration, asset and light, then `prtar ar`")
    return 0
