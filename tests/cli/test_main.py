import subprocess
import sys

from prtar.cli import build_parser, main


def test_every_command_has_help(capsys):
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    for name in sub.choices:
        try:
            main([name, "--help"])
        except SystemExit as exc:
            assert exc.code == 0, name
        assert "usage:" in capsys.readouterr().out


def test_python_dash_m_runs():
    out = subprocess.run(
        [sys.executable, "-m", "prtar", "--version"], capture_output=True, text=True, check=True
    )
    assert out.stdout.startswith("prtar ")


def test_precompute_cli_defaults_are_the_library_defaults():
    import importlib

    from prtar.visibility.pca import DEFAULT_ERROR_TARGET

    library = importlib.import_module("prtar.visibility.precompute")

    args = build_parser().parse_args(["precompute", "model.glb", "-o", "out.prtar"])
    assert args.floor_extent == library.FLOOR_EXTENT
    assert args.floor_resolution == library.FLOOR_RESOLUTION
    assert args.error_target == DEFAULT_ERROR_TARGET


def test_a_textured_material_gets_uvs_on_an_asset_without_them():
    # reference: prtar.materials.uv.ensure_uv, the documented projection
    from types import SimpleNamespace

    import numpy as np

    from prtar.cli._load import asset_material
    from prtar.materials import from_spec
    from prtar.materials import uv as uv_

    vertices = np.random.default_rng(0).normal(size=(50, 3))
    asset = SimpleNamespace(vertices=vertices, uvs=None)
    material = asset_material(asset, from_spec("svbrdf"))
    assert material.needs_uv
    np.testing.assert_array_equal(asset.uvs, uv_.ensure_uv(vertices, None))
    plain = SimpleNamespace(vertices=vertices, uvs=None)
    asset_material(plain, from_spec("blinn-phong:exponent=50,kd=0.5,ks=0.2"))
    assert plain.uvs is None


def test_help_shows_each_default_once_and_none_on_flags(capsys):
    import re

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    for name in sub.choices:
        try:
            main([name, "--help"])
        except SystemExit:
            pass
        text = " ".join(capsys.readouterr().out.split())
        assert "(default: True)" not in text and "(default: False)" not in text, name
        # one option's help, from its flag to the next: "default:" at most once
        for option in re.split(r" (?=--?[a-z])", text):
            assert option.count("default:") <= 1, (name, option)


def test_the_command_table_lists_every_command_module_with_its_help():
    # reference: prtar.cli.COMMANDS, which `prtar --help` shows without importing a command;
    # each command has its run in prtar.cli and its parser in prtar.cli.options, same name
    import argparse
    import pkgutil

    import prtar.cli
    import prtar.cli.options

    runs = {m.name for m in pkgutil.iter_modules(prtar.cli.__path__) if m.name != "options"}
    parsers = {m.name for m in pkgutil.iter_modules(prtar.cli.options.__path__)}
    table = {module for module, _ in prtar.cli.COMMANDS.values()}
    assert table == {m for m in runs if not m.startswith("_")} == parsers
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    registered = {a.dest: a.help for a in sub._choices_actions}
    assert registered == {name: help for name, (_, help) in prtar.cli.COMMANDS.items()}
    lazy = build_parser([])
    assert lazy.format_help() == build_parser().format_help()
    assert build_parser(["render", "--help"]).format_help() == lazy.format_help()


def test_the_command_line_loads_only_the_command_it_runs(tmp_path):
    # `prtar --help` imports no command module and no numpy (main() sets OPENBLAS_NUM_THREADS
    # before numpy loads); `prtar COMMAND --help` imports that command's parser and neither
    # its run module nor numpy (issue 21: a --help that loaded the library took 1.2 s);
    # running a command imports its run module and no other command's
    code = (
        "import sys\n"
        "from prtar.cli import COMMANDS, main\n"
        "commands = {f'prtar.cli.{p}{m}' for m, _ in COMMANDS.values() for p in ('', 'options.')}\n"
        "try:\n"
        "    main(sys.argv[1:])\n"
        "except SystemExit:\n"
        "    pass\n"
        "print('numpy' in sys.modules, sorted(commands & set(sys.modules)))\n"
    )
    for argv, loaded in (
        (["--help"], "False []"),
        (["board", "--help"], "False ['prtar.cli.options.board']"),
        (["render", "--help"], "False ['prtar.cli.options.render']"),
        (["ar", "--help"], "False ['prtar.cli.options.ar']"),
        (["init-scene", str(tmp_path / "s.toml")], None),
    ):
        out = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True)
        last = out.stdout.strip().splitlines()[-1]
        if loaded is None:  # a run: its own modules, the library with them
            assert last == "True ['prtar.cli.init_scene', 'prtar.cli.options.init_scene']", last
        else:
            assert last == loaded, argv


def test_the_figures_the_options_quote_are_the_library_s():
    # reference: the library's own constants, which prtar.cli._common copies so that a
    # command's parser loads no numpy
    from prtar.ar import compose
    from prtar.cli import _common
    from prtar.render import indirect, settings, tone

    assert _common.DEFAULT_BOUNCES == indirect.DEFAULT_BOUNCES
    assert _common.REFINE_THRESHOLD == settings.REFINE_THRESHOLD
    assert _common.TONE_OPERATORS == tuple(tone.OPERATORS)
    assert _common.DEFAULT_TONE == tone.DEFAULT_OPERATOR
    assert _common.AR_TONE == compose.AR_TONEMAP
    for name, (components, samples) in _common.PRESET_FIGURES.items():
        preset = settings.PRESETS[name]
        assert (preset.shading.max_components, preset.sampling.samples) == (components, samples)
