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


def _models(tmp_path):
    import trimesh

    folder = tmp_path / "models"
    folder.mkdir()
    trimesh.creation.icosphere(subdivisions=1, radius=0.3).export(folder / "ball.ply")
    trimesh.creation.box(extents=(0.3, 0.2, 0.1)).export(folder / "brick.ply")
    (folder / "broken.ply").write_bytes(b"ply\nformat nonsense\n")
    return sorted(str(p) for p in folder.iterdir())


BATCH = ["--resolution", "4", "--floor-resolution", "3", "--up", "+Z", "--quiet"]


def test_batch_reports_the_failing_model_and_finishes_the_rest(tmp_path, capsys):
    models = _models(tmp_path)
    out = tmp_path / "assets"
    assert main(["precompute", *models, "-o", str(out), *BATCH]) == 2
    captured = capsys.readouterr()
    assert "broken.ply" in captured.err and "ball.ply" not in captured.err
    assert "2 computed, 0 current (skipped), 1 failed" in captured.out
    assert sorted(p.name for p in out.iterdir()) == ["ball.prtar", "brick.prtar"]
    assert load(out / "ball.prtar").info["options"]["resolution"] == 4

    # a rerun skips the two current outputs (the files are not rewritten)
    stamp = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    assert main(["precompute", *models[:2], "-o", str(out), *BATCH]) == 0
    assert "0 computed, 2 current (skipped), 0 failed" in capsys.readouterr().out
    assert {p.name: p.stat().st_mtime_ns for p in out.iterdir()} == stamp

    # another option, a changed model or --force: computed again
    assert (
        main(
            ["precompute", *models[:2], "-o", str(out), *BATCH[:-1], "--components", "3", "--quiet"]
        )
        == 0
    )
    assert "2 computed" in capsys.readouterr().out
    import trimesh

    trimesh.creation.icosphere(subdivisions=1, radius=0.25).export(models[0])  # ball changed
    assert main(["precompute", *models[:2], "-o", str(out), *BATCH, "--components", "3"]) == 0
    assert "1 computed, 1 current" in capsys.readouterr().out
    (out / "brick.prtar").write_bytes(b"half an archive")  # incomplete: computed again
    assert main(["precompute", *models[:2], "-o", str(out), *BATCH, "--components", "3"]) == 0
    assert "1 computed, 1 current" in capsys.readouterr().out
    assert load(out / "brick.prtar").components == 3


def test_memory_budget_runs_out_of_core(sphere_file, tmp_path, capsys):
    out = tmp_path / "s.prtar"
    # 162 vertices × 1,536 directions × 4 bytes = 1 MB of rows: beyond a quarter of 1 MB
    args = ["precompute", str(sphere_file), "-o", str(out), *BATCH, "--resolution", "16"]
    assert main([*args, "--memory", "1MB", "--scratch", str(tmp_path)]) == 0
    assert "out of core" in capsys.readouterr().out
    assert load(out).info["out_of_core"]
    assert main([*args, "--memory", "lots"]) == 2
    assert "--memory" in capsys.readouterr().err
