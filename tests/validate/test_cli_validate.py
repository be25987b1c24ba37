"""``prtar validate`` end to end on a tiny scene, and its one-line errors."""

import json

import pytest

from prtar.cli import main

pytest.importorskip("mitsuba", reason="Mitsuba 3 not installed (pip install 'prtar[reference]')")


def test_bad_size_is_a_one_line_error(capsys):
    assert main(["validate", "bunny", "--light", "city", "--size", "4", "-o", "x"]) == 2
    err = capsys.readouterr().err.strip()
    assert "--size" in err and "\n" not in err


def test_missing_scene_is_a_one_line_error(tmp_path, capsys):
    rc = main(["validate", str(tmp_path / "nope.npz"), "--light", "city", "-o", str(tmp_path)])
    assert rc == 2
    assert "no such asset" in capsys.readouterr().err


def test_validate_writes_the_report(tmp_path, capsys):
    from tests.validate import scenes

    asset = scenes.sphere_asset(radius=0.1, subdivisions=2, resolution=8)
    asset_path = tmp_path / "sphere.npz"
    asset.save(asset_path)
    # An SG world (a soft sun towards +X and up, a dim sky) saved as a light file: the SG fit
    # of a map is the lighting layer's business and slow; its lobes here are exact.
    light = scenes.sg_world(
        [[0.6, 0.0, 0.8], [0.0, 0.0, 1.0]], [60.0, 1.0], [[20.0] * 3, [0.3] * 3]
    )
    light_path = tmp_path / "sky.light"
    light.save(light_path)
    out = tmp_path / "report"
    rc = main(
        [
            "validate",
            str(asset_path),
            "--light",
            str(light_path),
            "--size",
            "24",
            "--spp",
            "8",
            "--no-gi",
            "--skip",
            "gl",
            "truth",
            "-o",
            str(out),
        ]
    )
    assert rc == 0
    data = json.loads((out / "metrics.json").read_text())
    methods = {r["method"] for r in data["metrics"]}
    assert {
        "prtar (numpy)",
        "SH PRT order 3 (Sloan 2002)",
        "point lights + shadows [13]",
    } <= methods
    assert not data["errors"]
    assert (out / "index.html").is_file() and (out / "mitsuba_direct.png").is_file()
    # off a terminal (captured): one line per finished step, on stdout, with percent and ETA;
    # the steps: the light, Mitsuba direct, three methods and numpy's other cosine
    lines = [x for x in capsys.readouterr().out.splitlines() if x.startswith("prtar validate: ")]
    assert len(lines) == 6, lines
    assert "loading the light" in lines[0] and "Mitsuba: mitsuba direct" in lines[1]
    for k, line in enumerate(lines, start=1):
        assert f"done, {k}/6 ({100 * k / 6:.0f} %)" in line, line
        assert (" ETA " in line) == (k < 6), line


def test_method_names_cover_the_compare_methods():
    from prtar.cli.validate import METHOD_NAMES
    from prtar.validate import compare

    assert set(METHOD_NAMES.values()) == set(compare.METHODS)
