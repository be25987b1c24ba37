"""One name per idea across the commands: the renamed options, their deprecated old
spellings (still working for one release, with a one-line warning), ``--force`` and
``--quiet`` where they belong, and the usage-error exit code."""

import re
import subprocess
import sys

import pytest

from prtar.cli import build_parser, main

# command line before the option, the old spelling, the new one, the dest both set, its value
RENAMED = [
    (["light", "in.exr", "-o", "o.light"], ["--fisheye"], ["--fisheye-input"], "fisheye", True),
    (
        ["light", "in.exr", "-o", "o.light"],
        ["--lens", "equisolid"],
        ["--lens-model", "equisolid"],
        "lens",
        "equisolid",
    ),
    (
        ["calibrate", "views", "-o", "c.yaml"],
        ["--fisheye"],
        ["--lens-model", "fisheye"],
        "lens_model",
        "fisheye",
    ),
    (
        ["ar", "--scene", "s.toml", "--video", "v.mp4", "-o", "o.mp4"],
        ["--fisheye", "f.mp4"],
        ["--fisheye-video", "f.mp4"],
        "fisheye",
        "f.mp4",
    ),
    (
        ["view", "a.prtar", "--light", "l.light"],
        ["--background", "0.3"],
        ["--background-grey", "0.3"],
        "background",
        "0.3",
    ),
    (
        ["render", "a.prtar", "--light", "l.light", "-o", "o.png"],
        ["--samples", "2"],
        ["--aa-samples", "2"],
        "samples",
        2,
    ),
    (
        ["view", "a.prtar", "--light", "l.light"],
        ["--samples", "0"],
        ["--aa-samples", "0"],
        "samples",
        0,
    ),
    (
        ["validate", "bunny", "--light", "city", "-o", "report"],
        ["--samples", "3"],
        ["--aa-grid", "3"],
        "samples",
        3,
    ),
]
IDS = [f"{r[0][0]} {r[1][0]}" for r in RENAMED]


@pytest.mark.parametrize("base, old, new, dest, value", RENAMED, ids=IDS)
def test_an_old_spelling_works_as_before_and_warns(base, old, new, dest, value, capsys):
    parser = build_parser()
    by_new = parser.parse_args(base + new)
    assert capsys.readouterr().err == ""  # the new spelling: no warning
    by_old = build_parser().parse_args(base + old)
    assert getattr(by_old, dest) == getattr(by_new, dest) == value
    assert vars(by_old) == vars(by_new)  # nothing else differs
    err = capsys.readouterr().err
    assert err.count("\n") == 1  # one line, naming the old and the new option
    assert f"prtar {base[0]}: warning: {old[0]} is deprecated, use {new[0]}" in err


@pytest.mark.parametrize("base, old, new, dest, value", RENAMED, ids=IDS)
def test_without_the_option_the_default_is_unchanged(base, old, new, dest, value):
    args = build_parser().parse_args(base)
    defaults = {"fisheye": (False, None), "lens": ("equidistant",), "lens_model": ("pinhole",)}
    defaults |= {"background": ("0.5",), "samples": (4, None, 2)}
    assert getattr(args, dest) in defaults[dest]


@pytest.mark.parametrize("base, old, new, dest, value", RENAMED, ids=IDS)
def test_help_shows_the_new_name_and_hides_the_old(base, old, new, dest, value, capsys):
    with pytest.raises(SystemExit):
        main([base[0], "--help"])
    out = capsys.readouterr().out
    assert re.search(rf"^  {re.escape(new[0])}\b", out, re.M)  # listed
    assert not re.search(rf"^  {re.escape(old[0])}\b(?!-)", out, re.M)  # not as an option
    assert f"[{old[0]} " not in out and f"[{old[0]}]" not in out  # nor in the usage
    assert "deprecated name: " + old[0] in " ".join(out.split())  # named in the new one's help


def test_an_old_spelling_runs_a_command_as_before(tmp_path, capsys):
    # view's bad --background is refused with the same code, naming the new option
    code = main(["view", "a.prtar", "--light", "l.light", "--background", "grey"])
    err = capsys.readouterr().err
    assert code == 2
    assert "--background is deprecated, use --background-grey" in err
    assert "--background-grey must be a number" in err


def test_an_old_spelling_warns_on_the_command_line():
    out = subprocess.run(
        [sys.executable, "-m", "prtar", "render", "a.prtar", "--light", "l", "-o", "x.png"]
        + ["--samples", "99"],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 2
    lines = out.stderr.splitlines()
    assert lines[0].startswith("prtar render: warning: --samples is deprecated, use --aa-samples")
    assert "--aa-samples must be in 1..16" in lines[-1]


#: every command that writes an output takes --force; every one with a progress display --quiet
WRITES = {
    "ar", "board", "calibrate", "demo", "export", "init-scene", "inspect", "light", "live",
    "precompute", "render", "track", "validate",
}  # fmt: skip
PROGRESS = {"ar", "calibrate", "demo", "export", "light", "precompute", "render", "track"}
PROGRESS |= {"validate"}


def _commands():
    sub = next(a for a in build_parser()._actions if a.dest == "command")
    return sub.choices


def test_every_command_that_writes_has_force_and_every_one_with_progress_quiet(capsys):
    commands = _commands()
    assert WRITES | PROGRESS <= set(commands)
    for name in commands:
        with pytest.raises(SystemExit):
            main([name, "--help"])
        out = capsys.readouterr().out
        assert bool(re.search(r"^  --force\b", out, re.M)) == (name in WRITES), name
        assert bool(re.search(r"^  --quiet\b", out, re.M)) == (name in PROGRESS), name


def test_every_command_that_writes_declares_an_output():
    # the list above is the commands with an output option
    for name, parser in _commands().items():
        dests = {a.dest for a in parser._actions}
        writes = bool(dests & {"output", "png", "record", "poses"})
        assert writes == (name in WRITES), name


def test_the_component_budgets_are_the_presets():
    from prtar.render import settings

    texts = {}
    for name in ("ar", "live", "view"):
        action = next(a for a in _commands()[name]._actions if a.dest == "max_components")
        assert action.default is None  # the preset decides
        texts[name] = action.help
    camera = settings.CPU_CAMERA_RATE.shading.max_components
    moving = settings.CPU_INTERACTIVE.shading.max_components
    assert f"default: {camera} on a CPU" in texts["ar"] and texts["ar"] == texts["live"]
    assert f"default: {moving} on a CPU" in texts["view"]


def test_init_scene_force_replaces_the_scene_file(tmp_path, capsys):
    path = tmp_path / "scene.toml"
    path.write_text("edited")
    assert main(["init-scene", str(path)]) == 2  # refused, as before
    assert path.read_text() == "edited"
    assert main(["init-scene", str(path), "--force"]) == 0
    assert "[marker]" in path.read_text()


@pytest.mark.parametrize(
    "argv",
    [
        ["render", "a.prtar"],  # --light is required
        ["render", "a.prtar", "--light", "l", "-o", "o.png", "--no-such-option"],
        ["calibrate", "views", "-o", "c.yaml", "--lens-model", "spherical"],
        ["view", "a.prtar", "--light", "l", "--aa-samples", "many"],
        ["frobnicate"],
    ],
)
def test_a_usage_error_exits_2_with_one_line(argv, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and ": error: " in err


def test_no_command_prints_the_help_and_exits_2(capsys):
    assert main([]) == 2
    assert "usage:" in capsys.readouterr().out


def test_old_and_new_spellings_make_the_same_light_and_quiet_drops_the_progress(tmp_path, capsys):
    import numpy as np

    from prtar import data
    from prtar.lighting import environment_to_fisheye, envmap, load

    env = envmap.resample_equirect(envmap.read_environment(data.path("studio.exr")), 32)
    frame = tmp_path / "frame.exr"
    envmap.write_environment(frame, environment_to_fisheye(env, size=(160, 120)))
    base = ["light", str(frame), "--lobes", "2", "--fov", "180"]
    old, new = tmp_path / "old.light", tmp_path / "new.light"
    assert main([*base, "--fisheye", "--lens", "equisolid", "-o", str(old)]) == 0
    captured = capsys.readouterr()
    assert "prtar light: building the light" in captured.out  # progress, off a terminal
    assert "--fisheye is deprecated, use --fisheye-input" in captured.err
    assert "--lens is deprecated, use --lens-model" in captured.err
    argv = [*base, "--fisheye-input", "--lens-model", "equisolid", "-o", str(new), "--quiet"]
    assert main(argv) == 0
    captured = capsys.readouterr()
    assert "deprecated" not in captured.err
    assert "building the light" not in captured.out  # --quiet: no progress
    assert "2 SG lobes" in captured.out  # the result still prints
    a, b = load(old), load(new)
    np.testing.assert_array_equal(a.lobes.amplitude, b.lobes.amplitude)
    np.testing.assert_array_equal(a.lobes.axes, b.lobes.axes)
