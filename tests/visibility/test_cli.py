"""``prtar precompute`` and ``prtar inspect`` run end to end (tests/visibility: owned here)."""

import numpy as np

from prtar.cli import main
from prtar.visibility import load


def test_precompute_then_inspect(sphere_file, tmp_path, capsys):
    out = tmp_path / "sphere.npz"
    rc = main(
        [
            "precompute",
            str(sphere_file),
            "-o",
            str(out),
            "--resolution",
            "6",
            "--floor-resolution",
            "5",
            "--up",
            "+Z",
            "--height",
            "0.3",
            "--quiet",
        ]
    )
    assert rc == 0
    text = capsys.readouterr().out
    for word in ("vertices", "rays cast", "K", "RMS", "sign flips", "rays", "SSDF", "PCA", "write"):
        assert word in text
    asset = load(out)
    assert asset.resolution == 6 and asset.floor_shape == (5, 5)
    assert np.ptp(asset.vertices[:, 2]) == np.float32(0.3)
    png = tmp_path / "v.png"
    assert main(["inspect", str(out), "--vertex", "3", "--png", str(png)]) == 0
    assert png.stat().st_size > 1000 and png.read_bytes()[:4] == b"\x89PNG"
    text = capsys.readouterr().out
    assert "K =" in text and "vertex 3" in text
    assert main(["inspect", str(out), "--floor-point", "12"]) == 0


def test_errors_are_one_line_exit_2(tmp_path, capsys):
    assert main(["precompute", str(tmp_path / "none.glb"), "-o", str(tmp_path / "a.npz")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no such mesh file" in err
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"garbage")
    assert main(["inspect", str(bad)]) == 2
    assert "not a prtar asset" in capsys.readouterr().err
