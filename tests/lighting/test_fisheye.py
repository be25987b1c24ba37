import numpy as np
import pytest

from prtar import data
from prtar.errors import PrtarError
from prtar.lighting import envmap, fisheye
from prtar.sg import grids

# round trip env → fisheye → env: two bilinear resamplings of a 64×128 map
ROUND_TRIP_TOLERANCE = 0.03  # mean |error| / mean radiance over the covered directions
CIRCLE_TOLERANCE_PX = 2.0


def _rotation_x(degrees):
    a = np.radians(degrees)
    return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])


def _map():
    return envmap.resample_equirect(envmap.read_environment(data.path("city.exr")), 64)


@pytest.mark.parametrize("lens", fisheye.LENS_MODELS)
def test_round_trip(lens):
    env = _map()
    rot = _rotation_x(15.0)
    image = fisheye.environment_to_fisheye(env, lens, 185.0, fisheye_to_marker=rot, size=(320, 240))
    back = fisheye.fisheye_to_environment(image, lens, 185.0, fisheye_to_marker=rot, height=64)
    d = grids.equirect_directions(64, 128) @ rot  # fisheye-frame directions
    covered = np.degrees(np.arccos(np.clip(d[..., 2], -1, 1))) < 90.0  # well inside 92.5°
    # reference: the source map itself
    err = np.abs(back - env)[covered].mean() / env[covered].mean()
    assert err < ROUND_TRIP_TOLERANCE
    assert np.all(back[~(np.degrees(np.arccos(np.clip(d[..., 2], -1, 1))) <= 92.5)] == 0)


def test_lens_projection_geometry():
    # A single bright texel at a known direction lands where r = f θ puts it (equidistant).
    env = np.zeros((64, 128, 3), np.float32)
    env[16, 0] = 1000.0
    theta = np.pi * 16.5 / 64  # row 16 centre
    # column 0 centre, u = 1/256: Blender's equirect puts it at azimuth φ = π − 2πu from +X
    # towards +Y (the image centre looks along +X)
    phi = np.pi - 2 * np.pi / 256
    size = (401, 401)
    image = fisheye.environment_to_fisheye(env, "equidistant", 180.0, size=size)
    y, x = np.unravel_index(np.argmax(image.sum(axis=2)), image.shape[:2])
    f = 200.5 / (np.pi / 2)  # radius (half the shorter side) = f · 90°
    # reference: pinhole-free geometry of the equidistant model, image x along +X, y along +Y
    assert abs(x - (200 + f * theta * np.cos(phi))) <= 1.0
    assert abs(y - (200 + f * theta * np.sin(phi))) <= 1.0


@pytest.mark.parametrize("model", [*fisheye.LENS_MODELS, "calibrated"])
def test_radius_theta_inverse(model):
    lens = fisheye.Lens(model, (300.0, 300.0, 320.0, 240.0), (0.02, -0.01, 0.003, -0.0005))
    theta = np.linspace(0, np.radians(95), 50)  # beyond 90°: cv2.fisheye cannot, we must
    np.testing.assert_allclose(lens.theta(lens.radius(theta)), theta, atol=1e-9)


def test_calibrated_lens_from_yaml(tmp_path):
    import cv2

    path = tmp_path / "calib.yaml"
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
    fs.write("K", np.array([[70.0, 0, 160], [0, 70.0, 120], [0, 0, 1]]))
    fs.write("D", np.array([[0.01], [-0.002], [0.0], [0.0]]))
    fs.release()
    lens = fisheye.load_lens(path)
    assert lens.model == "calibrated" and lens.K == (70.0, 70.0, 160.0, 120.0)
    image = fisheye.environment_to_fisheye(_map(), lens, 185.0, size=(320, 240))
    back = fisheye.fisheye_to_environment(image, lens, 185.0, height=64)
    env = _map()
    top = grids.equirect_directions(64, 128)[..., 2] > 0.3
    assert np.abs(back - env)[top].mean() / env[top].mean() < ROUND_TRIP_TOLERANCE
    with pytest.raises(PrtarError):
        fisheye.load_lens(tmp_path / "missing.yaml")


def test_calibrated_lens_under_calibration_names(tmp_path):
    # the names `prtar calibrate --fisheye` writes (OpenCV's calibration samples)
    import cv2

    path = tmp_path / "fisheye.yaml"
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
    fs.write("camera_matrix", np.array([[70.0, 0, 160], [0, 71.0, 120], [0, 0, 1]]))
    fs.write("distortion_coefficients", np.array([[0.01], [-0.002], [0.0], [0.0]]))
    fs.release()
    lens = fisheye.load_lens(path)
    assert lens.K == (70.0, 71.0, 160.0, 120.0) and lens.D == (0.01, -0.002, 0.0, 0.0)


def test_detect_circle():
    image = fisheye.environment_to_fisheye(
        _map(), "equidistant", 185.0, center=(170.0, 110.0), radius=95.0, size=(320, 240)
    )
    cx, cy, r = fisheye.detect_circle(image)
    assert abs(cx - 170) < CIRCLE_TOLERANCE_PX and abs(cy - 110) < CIRCLE_TOLERANCE_PX
    assert abs(r - 95) < CIRCLE_TOLERANCE_PX


def test_floor_fill():
    # Uniform sky L = 1 over the upper hemisphere: E_up = π, so the floor radiance is the albedo.
    image = np.ones((200, 200, 3), np.float32)
    env = fisheye.fisheye_to_environment(image, "equidistant", 180.0, lower_fill=0.4, height=64)
    lower = grids.equirect_directions(64, 128)[..., 2] < -0.05
    # reference: a/π · π = a (Lambertian floor under a uniform unit sky); pixels at the
    # 90° rim are half-covered, hence the tolerance
    np.testing.assert_allclose(env[lower], 0.4, rtol=0.02)
    black = fisheye.fisheye_to_environment(image, "equidistant", 180.0, height=64)
    assert np.all(black[lower] == 0)


def test_a_sun_in_the_fisheye_lights_from_its_azimuth():
    # reference: the equidistant lens by hand — a sun drawn at angle θ = 50° from the axis and
    # azimuth φ = 120° (image x along the fisheye frame's +X, image y along +Y) must become
    # the light's brightest lobe at that direction, through the equirect map in between.
    from prtar.lighting import from_environment

    size, fov = 401, 180.0
    f = 200.5 / np.radians(fov / 2)
    theta, phi = np.radians(50.0), np.radians(120.0)
    image = np.full((size, size, 3), 0.05, np.float32)
    x = 200 + f * theta * np.cos(phi)
    y = 200 + f * theta * np.sin(phi)
    v, u = np.mgrid[0:size, 0:size]
    image[(u - x) ** 2 + (v - y) ** 2 <= 4.0**2] = 500.0
    env = fisheye.fisheye_to_environment(image, "equidistant", fov, height=64)
    light = from_environment(env)
    brightest = light.lobes.axes[np.argmax(light.lobes.amplitude.sum(-1))]
    sun = np.array([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)])
    assert brightest @ sun > np.cos(np.radians(5.0))
