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

    library = importlib.import_module("prtar.visibility.precompute")

    args = build_parser().parse_args(["precompute", "model.glb", "-o", "out.prtar"])
    assert args.floor_extent == library.FLOOR_EXTENT
    assert args.floor_resolution == library.FLOOR_RESOLUTION
