import numpy as np
import pytest

from prtar.ar import lightsource, scene
from prtar.errors import PrtarError
from prtar.sg import grids


def _blob(axis, height=64):
    d = grids.equirect_directions(height, 2 * height)
    return np.repeat(np.exp(40.0 * (d @ axis - 1.0))[..., None], 3, axis=2).astype(np.float32)


def test_rotate_environment_moves_the_light_with_the_frame():
    # reference: a lobe at marker +X, seen from a local frame turned +90° about Z
    # (local +X = marker +Y), lies along local −Y.
    env = _blob(np.array([1.0, 0, 0]))
    turn = np.array([[0.0, 1, 0], [-1, 0, 0], [0, 0, 1]])  # marker → local
    out = lightsource.rotate_environment(env, turn)
    d = grids.equirect_directions(*out.shape[:2])
    peak = d.reshape(-1, 3)[np.argmax(out[..., 0])]
    np.testing.assert_allclose(peak, [0, -1, 0], atol=0.05)
    assert lightsource.rotate_environment(env, np.eye(3)) is not None


def test_lens_arguments_from_the_scene(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text(
        "[light]\nkind = 'image'\npath = 'f.jpg'\n"
        "[light.lens]\nmodel = 'equisolid'\nfov_deg = 190\ncentre = [10, 20]\nradius = 300\n"
    )
    s = scene.load(p)
    assert lightsource.lens_arguments(s.light.lens) == {
        "lens": "equisolid",
        "fov": 190.0,
        "center": (10, 20),
        "radius": 300.0,
    }
    with pytest.raises(PrtarError, match="not found"):
        lightsource.build_light(s)  # f.jpg does not exist
