"""The GL composite pass against the numpy composite (``prtar.render.composite``)."""

import numpy as np
import pytest

from prtar.ar import compose, scene
from prtar.errors import PrtarError

# GL encodes sRGB with the exact formula and rounds to 8 bits; numpy goes through a
# 4096-level table: the two differ by at most one level (measured max 1)
MAX_LEVELS = 1


@pytest.mark.gl
def test_gl_composite_pass_matches_the_numpy_composite(sequence, ar_inputs):
    from prtar import visibility
    from prtar.ar.session import load_material
    from prtar.lighting.light import load

    d = ar_inputs[0]
    sc = scene.load(d / "scene.toml")
    asset = visibility.load(d / "sphere.prtar")
    light = load(d / "sky.light")
    args = (asset, load_material(sc, asset), light, *sequence.size, sequence.camera_matrix)
    exposure = np.array([0.9, 1.0, 1.2]) * sc.exposure  # per channel, like a measured one
    out = {}
    for gl_composite in (True, False):
        try:
            c = compose.Compositor(*args, 1.0, "gl", 4, gl_composite=gl_composite)
        except PrtarError as exc:
            pytest.skip(f"no GL here: {exc}")
        pose = sequence.marker_to_camera[0]
        out[gl_composite] = [
            c.frame(sequence.frames[0], pose, exposure, shadow).astype(int)
            for shadow in (True, False)
        ]
        c.release()
    for a, b in zip(out[True], out[False], strict=True):
        assert np.abs(a - b).max() <= MAX_LEVELS
    drawn = np.abs(out[True][0] - sequence.frames[0]).max(axis=2) > 30
    assert drawn.sum() > 500  # the sphere is there


#: FloorLookup's per-axis tables interpolated linearly against the exact piecewise-linear
#: index map, in grid cells (compose.FLOOR_AXIS_SAMPLES's promise; measured 1.9e-3)
AXIS_INDEX_TOL = 3e-3


def test_floor_axis_tables_follow_the_receivers_index_map():
    from prtar.render.shading import floor_grid_coords
    from prtar.visibility import floor_grid

    # the default receiver grid (128², extent 12, fine near the object) of a 13 cm object
    points, shape = floor_grid(np.array([[-0.05, -0.04, 0.0], [0.06, 0.05, 0.13]]))
    lo, hi, index = compose.floor_axis_tables(points, shape)
    n = len(index)
    rng = np.random.default_rng(5)
    at = np.zeros((4000, 3))
    at[:, :2] = lo + rng.random((4000, 2)) * (hi - lo)
    # reference: the reference renderer's own map (prtar.render.shading.floor_grid_coords)
    exact = floor_grid_coords(at, points, shape)
    t = (at[:, :2] - lo) / (hi - lo) * (n - 1)
    got = np.stack([np.interp(t[:, k], np.arange(n), index[:, k]) for k in (0, 1)], axis=1)
    assert np.abs(got - exact).max() < AXIS_INDEX_TOL
    assert exact.min() >= 0 and exact.max() <= shape[0] - 1


def test_pixel_to_floor_inverts_the_projection():
    # reference: a floor point projected with K [R | t] comes back from its pixel
    from prtar.ar.pose import pose_matrix

    k = np.array([[500.0, 0, 320], [0, 500, 240], [0, 0, 1]])
    world_to_camera = pose_matrix(np.array([2.2, 0.1, 0.3]), np.array([0.02, -0.01, 0.5]))
    x = np.array([0.03, -0.04, 0.0, 1.0])
    c = world_to_camera @ x
    uv = (k @ c[:3])[:2] / c[2]
    h = compose.FloorLookup.pixel_to_floor(k, world_to_camera) @ np.array([*uv, 1.0])
    assert h[2] > 0  # in front of the camera
    np.testing.assert_allclose(h[:2] / h[2], x[:2], atol=1e-9)
