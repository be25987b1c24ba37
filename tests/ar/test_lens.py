"""Lens distortion: the composite lands in the distorted image (k1 = −0.3)."""

import cv2
import numpy as np
import pytest

from prtar.ar import lens, synthetic
from prtar.ar.markers import MarkerTarget
from prtar.errors import PrtarError
from prtar.render.camera import look_at

K1 = -0.3
DISTORTION = np.array([K1, 0.0, 0.0, 0.0, 0.0])
# the goal: the composite's marker corner error
MAX_CORNER_ERROR_PX = 0.5
# the inverse map against OpenCV's forward model (iterated to 1e-10)
MAX_MAP_ERROR_PX = 1e-3
BALL = 0.006  # radius of the balls marking the marker's corners, metres
MARKER = MarkerTarget(size=0.15)


def test_lens_map_inverts_opencvs_distortion():
    k = synthetic.default_camera_matrix()
    m = lens.lens_map(k, DISTORTION, 640, 480)
    assert m.canvas_size[0] > 640 and m.canvas_size[1] > 480  # barrel: corners leave
    rng = np.random.default_rng(0)
    pinhole = rng.uniform([-60, -40], [700, 520], (500, 2))
    rays = np.c_[(pinhole - k[:2, 2]) / k[0, 0], np.ones(len(pinhole))]
    # reference: OpenCV's forward distortion model
    distorted = cv2.projectPoints(rays, np.zeros(3), np.zeros(3), k, DISTORTION)[0].reshape(-1, 2)
    inside = np.all((distorted >= 0) & (distorted <= [639, 479]), axis=1)
    looked_up = np.stack(
        [
            cv2.remap(m.map[..., c], *distorted[inside].T[:, None].astype(np.float32), 1)
            for c in range(2)
        ],
        axis=-1,
    ).reshape(-1, 2)
    offset = m.canvas_matrix[:2, 2] - k[:2, 2]
    # bilinear interpolation of a smooth map: error of order the map's curvature
    err = np.abs(looked_up - (pinhole[inside] + offset))
    assert inside.sum() > 300 and err.max() < 0.05, err.max()
    exact = np.stack(np.meshgrid(np.arange(0, 640, 80), np.arange(0, 480, 60)), -1).reshape(-1, 2)
    back = m.map[exact[:, 1], exact[:, 0]] - offset
    rays = np.c_[(back - k[:2, 2]) / k[0, 0], np.ones(len(back))]
    again = cv2.projectPoints(rays, np.zeros(3), np.zeros(3), k, DISTORTION)[0].reshape(-1, 2)
    assert np.abs(again - exact).max() < MAX_MAP_ERROR_PX
    assert not lens.has_distortion(np.zeros(5)) and lens.has_distortion(DISTORTION)


@pytest.fixture(scope="module")
def corner_balls(tmp_path_factory):
    """An asset of four small balls standing on the marker's corners (real precompute)."""
    import trimesh

    from prtar.visibility import Mesh, precompute

    parts = []
    for x, y, _ in MARKER.object_points()[0]:
        ball = trimesh.creation.icosphere(subdivisions=2, radius=BALL)
        ball.apply_translation([x, y, BALL])
        parts.append(ball)
    mesh = trimesh.util.concatenate(parts)
    normals = np.asarray(mesh.vertex_normals)
    asset = precompute(
        Mesh(np.asarray(mesh.vertices), np.asarray(mesh.faces), normals),
        resolution=8,
        floor_resolution=4,
        progress=False,
    )
    return asset


def _light():
    from prtar.lighting import prefilter
    from prtar.lighting.light import Light
    from prtar.sg import SGArray, evaluate, grids

    lobes = SGArray([[0, 0, 1.0]], [1.0], [[2.0] * 3])
    dirs = grids.equirect_directions(16, 32).reshape(-1, 3)
    sky = evaluate(dirs, lobes.axes, lobes.sharpness, lobes.amplitude).reshape(16, 32, 3)
    return Light(lobes, prefilter.prefilter(sky.astype(np.float32)), environment=sky)


def _coverage(compositor, pose):
    """α of the composite itself: composited over black and over white (no shadow),
    out_white − out_black = (1 − α) in linear light."""
    from prtar.ar.compose import srgb8_to_linear

    h, w = compositor.height, compositor.width
    black = compositor.frame(np.zeros((h, w, 3), np.uint8), pose, 1.0, shadow=False)
    white = compositor.frame(np.full((h, w, 3), 255, np.uint8), pose, 1.0, shadow=False)
    return 1.0 - (srgb8_to_linear(white) - srgb8_to_linear(black)).mean(axis=2)


def _blob_centres(alpha, guesses, radius=25):
    out = []
    v, u = np.mgrid[0 : alpha.shape[0], 0 : alpha.shape[1]]
    for gu, gv in guesses:
        near = (np.abs(u - gu) < radius) & (np.abs(v - gv) < radius)
        a = np.where(near, alpha, 0.0)
        out.append([(a * u).sum() / a.sum(), (a * v).sum() / a.sum()])
    return np.array(out)


@pytest.mark.gl
@pytest.mark.parametrize("gl_composite", [True, False])
def test_composite_corners_land_in_the_distorted_image(corner_balls, gl_composite):
    from prtar.ar.compose import Compositor
    from prtar.materials import from_gltf

    k = synthetic.default_camera_matrix()
    # the marker in the image's upper-left quarter, where k1 = −0.3 moves it most
    pose = look_at([0.1, -0.42, 0.38], [0.2, 0.12, 0.0])
    centres = np.array([[x, y, BALL] for x, y, _ in MARKER.object_points()[0]])
    # reference: OpenCV's projection of the balls' centres through the distorted lens
    rvec = cv2.Rodrigues(pose[:3, :3])[0]
    truth = cv2.projectPoints(centres, rvec, pose[:3, 3], k, DISTORTION)[0].reshape(-1, 2)
    pinhole = cv2.projectPoints(centres, rvec, pose[:3, 3], k, None)[0].reshape(-1, 2)
    assert np.all(truth > 5) and np.all(truth < [634, 474])
    assert np.linalg.norm(truth - pinhole, axis=1).max() > 10  # distortion matters here
    options = {"gl_composite": gl_composite}
    try:
        c = Compositor(corner_balls, from_gltf(None), _light(), 640, 480, k, 1.0, "gl", 4,
                       distortion=DISTORTION, **options)  # fmt: skip
    except PrtarError as exc:
        pytest.skip(f"no GL here: {exc}")
    try:
        found = _blob_centres(_coverage(c, pose), truth)
    finally:
        c.release()
    err = np.linalg.norm(found - truth, axis=1)
    assert err.max() <= MAX_CORNER_ERROR_PX, err
    # without the warp the same balls miss by the distortion (the test can fail)
    plain = Compositor(corner_balls, from_gltf(None), _light(), 640, 480, k, 1.0, "gl", 4,
                       **options)  # fmt: skip
    try:
        undistorted = _blob_centres(_coverage(plain, pose), truth)
    finally:
        plain.release()
    assert np.linalg.norm(undistorted - truth, axis=1).max() > 5 * MAX_CORNER_ERROR_PX
