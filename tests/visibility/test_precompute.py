import numpy as np
import pytest

from prtar.sg import grids
from prtar.visibility import floor_grid, load_mesh, precompute
from prtar.visibility.ssdf import ssdf

R = 8


@pytest.fixture
def sphere(sphere_file):
    return load_mesh(sphere_file, up="+Z")


def test_precompute_sphere_against_analytic_visibility(sphere):
    # reference: a convex vertex sees {d·n > 0} minus the floor, except within a facet angle
    # of its tangent plane; the SSDF of that analytic mask, PCA-compressed with K = 48,
    # must match the asset's reconstruction on the directions where the masks agree
    asset = precompute(sphere, resolution=R, components=48, floor_resolution=8, progress=False)
    dirs = grids.cube_directions(R).reshape(-1, 3)
    cos = sphere.normals @ dirs.T
    analytic = (cos > 0) & (dirs[:, 2] >= 0)[None]
    got = asset.ssdf()
    assert got.shape == (len(sphere.vertices), 6 * R * R)
    clear = np.abs(cos) > 0.3
    assert np.mean((got > 0)[clear] == analytic[clear]) > 0.995
    exact = ssdf(analytic, R)
    assert np.sqrt(np.mean((got - exact)[clear] ** 2)) < 0.1
    assert asset.info["rms_error_rad"] < 0.05  # K = 48 on 162 vertices: near exact


def test_floor_receiver_shadow_under_the_sphere(sphere):
    asset = precompute(sphere, resolution=R, floor_resolution=9, progress=False)
    assert asset.floor_shape == (9, 9) and asset.floor_points.shape == (81, 3)
    assert np.all(asset.floor_points[:, 2] == 0)
    f = asset.floor_visibility()
    dirs = asset.directions
    up = dirs[:, 2] > 0.99  # straight up
    centre = np.argmin(np.linalg.norm(asset.floor_points[:, :2], axis=1))
    corner = 0
    assert not f[centre, up].any()  # under the sphere: the zenith is blocked
    assert f[corner, up].all()  # the far corner sees the zenith
    assert not f[:, dirs[:, 2] < 0].any()  # below the floor: closed
    # reference: a fresh Embree ray cast of the receivers (the storage is lossless)
    from prtar.visibility.raycast import Occluder

    occluder = Occluder(sphere.vertices, sphere.faces)
    up_normals = np.broadcast_to([0.0, 0.0, 1.0], asset.floor_points.shape)
    np.testing.assert_array_equal(
        f, occluder.visible(asset.floor_points.astype(float), dirs, up_normals)
    )


def test_chunking_does_not_change_the_result(sphere):
    a = precompute(sphere, resolution=R, components=10, floor_resolution=4, progress=False)
    b = precompute(sphere, resolution=R, components=10, floor_resolution=4, chunk=7, progress=False)
    np.testing.assert_allclose(a.ssdf(), b.ssdf(), atol=1e-4)
    assert a.info["rays"] == b.info["rays"]


def test_error_target_and_no_floor(sphere):
    asset = precompute(sphere, resolution=R, error_target=0.1, floor=False, progress=False)
    assert asset.components <= 48 and asset.info["rms_error_rad"] <= 0.1 * 1.01
    assert len(asset.floor_points) == 0 and len(asset.floor_runs) == 0
    # without the floor a top-hemisphere vertex sees below the horizon too
    dirs = asset.directions
    side = np.argmax(sphere.normals[:, 0])
    assert np.any(asset.ssdf([side])[0][dirs[:, 2] < -0.3] > 0)
    times = asset.info["timings_s"]
    assert set(times) >= {"rays", "embree", "ssdf", "pca", "wall"}


def test_floor_grid_covers_the_footprint():
    v = np.array([[-1.0, -0.5, 0], [1.0, 0.5, 2.0]])
    points, shape = floor_grid(v, extent=2.0, resolution=4, linear_share=1.0)
    assert shape == (4, 4) and points.shape == (16, 3)
    # half-size 2 × 1 m = 2 m: cell centres at ±0.5, ±1.5
    np.testing.assert_allclose(np.unique(points[:, 0]), [-1.5, -0.5, 0.5, 1.5])
    np.testing.assert_allclose(points.reshape(4, 4, 3)[0, :, 1], -1.5)  # row-major over (y, x)


def test_floor_grid_is_fine_near_the_object_and_coarse_far():
    # reference: t = s (a + (1 − a)|s|) at the cell centres s = ±1/8, ±3/8, … of 8 cells
    v = np.array([[-1.0, -1.0, 0], [1.0, 1.0, 1.0]])
    points, shape = floor_grid(v, extent=4.0, resolution=8, linear_share=0.25)
    xs = points.reshape(8, 8, 3)[0, :, 0]
    s = (np.arange(8) + 0.5) / 8 * 2 - 1
    np.testing.assert_allclose(xs, 4.0 * s * (0.25 + 0.75 * np.abs(s)))
    steps = np.diff(xs)
    assert steps[3] < steps[2] < steps[1] < steps[0]  # spacing grows away from the centre


def test_float16_storage_for_big_meshes_agrees(sphere, monkeypatch):
    # reference: the float32 path; float16 keeps angles to ~1e-3 rad
    from prtar.visibility import store

    a = precompute(sphere, resolution=R, components=20, floor_resolution=4, progress=False)
    monkeypatch.setattr(store, "FLOAT32_LIMIT_BYTES", 0)
    b = precompute(sphere, resolution=R, components=20, floor_resolution=4, progress=False)
    assert np.abs(a.ssdf() - b.ssdf()).max() < 5e-3
