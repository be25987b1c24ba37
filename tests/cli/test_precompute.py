"""``prtar precompute``'s word on its own result: a PCA that misses its error target."""

import trimesh

from prtar.cli import main
from prtar.visibility import load


def _run(tmp_path, *options):
    mesh = tmp_path / "bumpy.ply"
    if not mesh.exists():
        # a lumpy sphere: its visibility needs several components
        ico = trimesh.creation.icosphere(subdivisions=2, radius=0.1)
        ico.vertices *= 1 + 0.3 * (ico.vertices[:, :1] > 0.03)
        ico.export(mesh)
    out = tmp_path / f"out{len(list(tmp_path.glob('*.prtar')))}.prtar"
    base = ["precompute", str(mesh), "-o", str(out), "--resolution", "6", "--up", "+Z"]
    return main([*base, "--floor-resolution", "4", "--quiet", *options]), out


def test_a_missed_error_target_is_one_warning_line(tmp_path, capsys):
    # reference: the asset's own RMS against the target it was asked for
    rc, out = _run(tmp_path, "--error-target", "1e-9")
    assert rc == 0
    err = capsys.readouterr().err.strip().splitlines()
    info = load(out).info
    assert info["rms_error_rad"] > 1e-9
    assert len(err) == 1 and err[0].startswith("prtar precompute: warning: ")
    assert "misses its error target" in err[0] and "1e-09 rad" in err[0] and str(out) in err[0]


def test_a_met_or_forced_target_says_nothing(tmp_path, capsys):
    rc, out = _run(tmp_path, "--error-target", "0.5")
    assert rc == 0 and load(out).info["rms_error_rad"] <= 0.5
    assert capsys.readouterr().err == ""
    rc, out = _run(tmp_path, "--components", "1", "--error-target", "1e-9")  # K chosen by hand
    assert rc == 0 and capsys.readouterr().err == ""


def test_progress_off_a_terminal_is_lines(tmp_path, capsys):
    mesh = tmp_path / "ball.ply"
    trimesh.creation.icosphere(subdivisions=2, radius=0.1).export(mesh)
    out = tmp_path / "ball.prtar"
    args = ["precompute", str(mesh), "-o", str(out), "--resolution", "6", "--up", "+Z"]
    assert main([*args, "--floor-resolution", "4"]) == 0
    lines = [x for x in capsys.readouterr().out.splitlines() if x.startswith("prtar precompute")]
    assert lines and all("%" in x for x in lines), lines
    assert "(100 %)" in lines[-1]
