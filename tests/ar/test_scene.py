import numpy as np
import pytest

from prtar.ar import scene
from prtar.errors import PrtarError


def _write(tmp_path, text):
    p = tmp_path / "scene.toml"
    p.write_text(text)
    return p


def test_template_round_trips(tmp_path):
    p = tmp_path / "s.toml"
    scene.write_template(p)
    s = scene.load(p)
    assert s.target.spec() == "4x4_50:0:0.15"
    assert s.calibration == tmp_path / "calib.yaml"
    assert s.light.kind == "image" and s.light.path == tmp_path / "fisheye.jpg"
    assert s.light.lens["fov_deg"] == 185.0
    np.testing.assert_array_equal(s.local_to_marker, np.eye(4))
    with pytest.raises(PrtarError, match="exists"):
        scene.write_template(p)


def test_frames_compose_as_the_spec_says(tmp_path):
    # M_lw: turn 90° about +Z and slide 0.1 m along x; M_wm: slide 0.05 m along y
    p = _write(
        tmp_path,
        """
[transforms]
local_to_world = [[0, -1, 0, 0.1], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
world_to_marker = [[1, 0, 0, 0], [0, 1, 0, 0.05], [0, 0, 1, 0], [0, 0, 0, 1]]
[light]
kind = "environment"
path = "city.exr"
""",
    )
    s = scene.load(p)
    # reference: a point at local (1, 0, 0) is world (0.1, 1, 0), marker (0.1, 1.05, 0)
    np.testing.assert_allclose(s.local_to_marker @ [1, 0, 0, 1], [0.1, 1.05, 0, 1])
    m_cm = np.eye(4)
    m_cm[2, 3] = 0.5
    np.testing.assert_allclose(s.local_to_camera(m_cm) @ [1, 0, 0, 1], [0.1, 1.05, 0.5, 1])
    # the fisheye's axis (+z, identity M_fm) is still up in the local frame
    np.testing.assert_allclose(s.fisheye_to_local[:3, 2], [0, 0, 1], atol=1e-12)


@pytest.mark.parametrize(
    "text, match",
    [
        ("[marker]\nsize = -1\n", "size"),
        ("[marker]\ndictionary = 'nope'\n", "dictionary"),
        ("[transforms]\nlocal_to_world = [[1, 0], [0, 1]]\n", "4×4"),
        ("[transforms]\nlocal_to_world = [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n", "rigid"),
        ("[transforms]\nlocal_to_world = [[1,0,0,0],[0,1,0,0],[0,0,1,0.2],[0,0,0,1]]\n", "floor"),
        ("[light]\nkind = 'sun'\n", "kind"),
        ("[light]\nkind = 'image'\n", "needs a path"),
        ("[light]\nkind = 'bracketed'\nimages = ['a.jpg']\nexposure_times = [1.0]\n", "≥ 2"),
        ("[lights]\n", "unknown section"),
        ("this is = = not toml", "TOML"),
    ],
)
def test_bad_scene_files_fail_cleanly(tmp_path, text, match):
    with pytest.raises(PrtarError, match=match):
        scene.load(_write(tmp_path, text))


def test_missing_scene_file(tmp_path):
    with pytest.raises(PrtarError, match="not found"):
        scene.load(tmp_path / "none.toml")
