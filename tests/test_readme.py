"""The README's library example runs as written."""

import re
from pathlib import Path

import numpy as np

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_python_block_runs(tmp_path, monkeypatch):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert len(blocks) == 1
    monkeypatch.chdir(tmp_path)
    exec(compile(blocks[0], str(README), "exec"), {})
    from prtar.render.image import read_image_linear

    picture = read_image_linear(tmp_path / "bunny.png")
    assert picture.shape == (240, 320, 3)
    # the bunny stands in the middle on the plain grey floor: the centre differs from the corner
    assert np.abs(picture[120, 160] - picture[5, 5]).max() > 0.01


def test_load_mesh_places_the_mesh_as_the_cli_does(tmp_path):
    # reference: the vertices `prtar precompute` stores, from the same file and options
    from prtar import data, visibility
    from prtar.cli import main

    out = tmp_path / "bunny.prtar"
    argv = [str(data.path("bunny.glb")), "-o", str(out), "--height", "0.2", "--quiet"]
    assert main(["precompute", *argv, "--resolution", "4", "--floor-resolution", "4"]) == 0
    stored = visibility.load(out).vertices
    mesh = visibility.load_mesh(data.path("bunny.glb"), height=0.2)
    np.testing.assert_allclose(mesh.vertices.astype(np.float32), stored, atol=1e-7)
    assert abs(mesh.vertices[:, 2].min()) < 1e-9 and abs(np.ptp(mesh.vertices[:, 2]) - 0.2) < 1e-9
