"""Camera convention: OpenCV pixels (centres at integers), rays, GL matrices, files."""

import json

import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.render.camera import Camera, look_at, read_pose, scale_intrinsics

#: float64 round trips of projections and rays (pixels / unit vectors)
PIXEL_TOL = 1e-9


def _camera():
    K = np.array([[500.0, 0.0, 319.5], [0.0, 480.0, 239.5], [0.0, 0.0, 1.0]])
    return Camera(K, look_at([1.0, -2.0, 1.5], [0.0, 0.0, 0.3]), 640, 480)


def test_known_point_lands_on_its_pixel():
    # reference: by hand — a camera at the origin looking along world +y with +Z up has
    # camera axes x = (1, 0, 0) (right), y = (0, 0, −1) (down), z = (0, 1, 0) (forward).
    K = np.array([[100.0, 0.0, 50.0], [0.0, 100.0, 40.0], [0.0, 0.0, 1.0]])
    cam = Camera(K, look_at([0.0, 0.0, 0.0], [0.0, 1.0, 0.0]), 101, 81)
    # world (0.2, 2, 0.1): camera (x, y, z) = (0.2, −0.1, 2) → u = 100·0.1 + 50, v = −5 + 40
    uv = cam.project(np.array([[0.2, 2.0, 0.1]]))
    np.testing.assert_allclose(uv, [[60.0, 35.0]], atol=PIXEL_TOL)


def test_pixel_rays_pass_through_projected_points(rng):
    cam = _camera()
    ij = np.array([[0, 0], [479, 639], [240, 320], [10, 600]])
    origins, dirs = cam.pixel_rays()
    k = ij[:, 0] * cam.width + ij[:, 1]
    points = origins[k] + 2.7 * dirs[k]
    np.testing.assert_allclose(cam.project(points), ij[:, ::-1].astype(float), atol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(dirs, axis=1), 1.0, atol=PIXEL_TOL)
    np.testing.assert_allclose(origins[0], cam.centre, atol=PIXEL_TOL)


def test_orbit_looks_at_target():
    cam = Camera.orbit(30.0, 20.0, 2.0, target=(0.0, 0.0, 0.1), width=64, height=48)
    uv = cam.project(np.array([[0.0, 0.0, 0.1]]))
    np.testing.assert_allclose(uv, [[31.5, 23.5]], atol=PIXEL_TOL)  # image centre
    np.testing.assert_allclose(np.linalg.norm(cam.centre - [0, 0, 0.1]), 2.0, atol=PIXEL_TOL)
    assert cam.centre[2] > 0.1  # above the target
    # world up projects upwards in the image (smaller v)
    up = cam.project(np.array([[0.0, 0.0, 0.3]]))
    assert up[0, 1] < uv[0, 1]


def test_gl_matrices_put_pixel_centres_where_opencv_does(rng):
    cam = _camera()
    cam.K[0, 1] = 3.0  # a little skew, to check that entry too
    points = rng.uniform([-0.5, -0.5, 0.0], [0.5, 0.5, 0.6], size=(50, 3))
    near, far = 0.1, 10.0
    clip = np.c_[points, np.ones(len(points))] @ (cam.gl_projection(near, far) @ cam.gl_view()).T
    ndc = clip[:, :3] / clip[:, 3:]
    # window coordinates (viewport 0, 0, W, H): x_w = u + ½, y_w = v + ½ (rows in image order)
    window = (ndc[:, :2] + 1) / 2 * [cam.width, cam.height]
    np.testing.assert_allclose(window - 0.5, cam.project(points), atol=1e-7)
    depth = cam.to_camera(points)[:, 2]
    expected = (far + near) / (far - near) - 2 * far * near / ((far - near) * depth)
    np.testing.assert_allclose(ndc[:, 2], expected, atol=1e-9)


def test_gl_matrices_agree_with_gl_layout_if_present():
    layout = pytest.importorskip("prtar.render.gl.layout")
    cam = _camera()
    ours = cam.gl_projection(0.2, 5.0) @ cam.gl_view()
    theirs = layout.opencv_to_clip(cam.K, cam.world_to_camera, cam.width, cam.height, 0.2, 5.0)
    np.testing.assert_allclose(ours, theirs, atol=1e-12)


def test_resize_keeps_the_image_geometry():
    cam = _camera()
    half = cam.resized(320, 240)
    p = np.array([[0.1, 0.2, 0.3]])
    # (u + ½) scales with the size
    np.testing.assert_allclose(half.project(p) + 0.5, (cam.project(p) + 0.5) / 2, atol=1e-9)
    K2 = scale_intrinsics(half.K, (320, 240), (640, 480))
    np.testing.assert_allclose(K2, cam.K, atol=1e-12)


def test_read_pose(tmp_path):
    cam = _camera()
    pose = tmp_path / "pose.json"
    pose.write_text(json.dumps({"world_to_camera": cam.world_to_camera.tolist()}))
    np.testing.assert_allclose(read_pose(pose), cam.world_to_camera)
    pose.write_text(json.dumps({"camera_to_world": cam.camera_to_world.tolist()}))
    np.testing.assert_allclose(read_pose(pose), cam.world_to_camera, atol=1e-12)


def test_read_pose_bad_input(tmp_path):
    pose = tmp_path / "pose.json"
    pose.write_text("{not json")
    with pytest.raises(PrtarError, match="pose"):
        read_pose(pose)
    pose.write_text(json.dumps({"world_to_camera": [[1, 2], [3, 4]]}))
    with pytest.raises(PrtarError, match="4×4"):
        read_pose(pose)
    pose.write_text(json.dumps({"camera": 1}))
    with pytest.raises(PrtarError, match="world_to_camera"):
        read_pose(pose)
    with pytest.raises(PrtarError, match="folder"):
        read_pose(tmp_path)


def test_bad_shapes():
    with pytest.raises(ValueError, match="K must be"):
        Camera(np.eye(2), np.eye(4), 10, 10)
    with pytest.raises(ValueError, match="near < far"):
        _camera().gl_projection(1.0, 0.5)
