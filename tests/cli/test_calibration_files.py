"""Every command reads calibrations through ``prtar.ar.calibration.read``: ``render --calib``
takes the same files as ``track`` (OpenCV keys, ROS camera_info, no image size)."""

import json

import cv2
import numpy as np
import pytest

from prtar.cli import main

ROS = """image_width: 80
image_height: 60
camera_name: test
camera_matrix:
  rows: 3
  cols: 3
  data: [90.0, 0.0, 39.5, 0.0, 90.0, 29.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.0, 0.0, 0.0, 0.0, 0.0]
"""


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    import trimesh

    from prtar import lighting, visibility
    from prtar.render.camera import Camera

    d = tmp_path_factory.mktemp("calib")
    trimesh.creation.box((0.1, 0.1, 0.1)).export(d / "box.ply")
    mesh = visibility.load_mesh(d / "box.ply", up="+Z")
    visibility.precompute(mesh, resolution=4, floor_resolution=4, components=2).save(d / "a.prtar")
    lighting.from_environment(np.ones((16, 32, 3), np.float32)).save(d / "l.light")
    cam = Camera.orbit(30, 30, 0.6, (0, 0, 0.05), 80, 60)
    (d / "pose.json").write_text(json.dumps({"world_to_camera": cam.world_to_camera.tolist()}))
    (d / "ros.yaml").write_text(ROS)
    fs = cv2.FileStorage(str(d / "kd.yaml"), cv2.FILE_STORAGE_WRITE)
    fs.write("K", np.array([[90.0, 0, 39.5], [0, 90, 29.5], [0, 0, 1]]))
    fs.write("D", np.zeros((1, 5)))
    fs.release()
    return d


def _render(d, calib, out, *extra):
    return main(
        ["render", str(d / "a.prtar"), "--light", str(d / "l.light"), "--pose"]
        + [str(d / "pose.json"), "--calib", str(d / calib), "-o", str(out), "--quiet", *extra]
    )


def test_render_takes_ros_camera_info_at_its_size(scene, tmp_path):
    out = tmp_path / "ros.png"
    assert _render(scene, "ros.yaml", out) == 0
    assert cv2.imread(str(out)).shape[:2] == (60, 80)  # reference: image_width/height in the file


def test_a_calibration_without_size_takes_the_given_size(scene, tmp_path, capsys):
    assert _render(scene, "kd.yaml", tmp_path / "a.png") == 2
    assert "--size" in capsys.readouterr().err
    assert _render(scene, "kd.yaml", tmp_path / "b.png", "--size", "80x60") == 0
    # the same lens and pose through either file: the same picture
    assert _render(scene, "ros.yaml", tmp_path / "c.png") == 0
    np.testing.assert_array_equal(
        cv2.imread(str(tmp_path / "b.png")), cv2.imread(str(tmp_path / "c.png"))
    )


def test_another_aspect_ratio_is_refused_naming_both_sizes(scene, tmp_path, capsys):
    assert _render(scene, "ros.yaml", tmp_path / "w.png", "--size", "160x90") == 2
    err = capsys.readouterr().err
    assert "80×60" in err and "160×90" in err and err.count("\n") == 1
    assert _render(scene, "ros.yaml", tmp_path / "big.png", "--size", "160x120") == 0  # 4:3 too
