"""``prtar init-scene``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.init_scene`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import add_command, add_force, declare_outputs


def register(sub) -> None:
    p = add_command(sub, "init-scene", "write a commented scene file (TOML) template")
    p.add_argument("output", nargs="?", default="scene.toml", help="the scene file to write")
    add_force(p, "replace an existing scene file (refused without it)")
    declare_outputs(p, output="toml")
