"""The floor-bounce weights (``prtar.visibility.bounce``): what a vertex sees of the floor,
and how the asset keeps them."""

import dataclasses

import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.visibility import bounce, load, load_mesh, precompute
from prtar.visibility.precompute import floor_grid
from prtar.visibility.raycast import Occluder
from tests.asset_files import rewrite

#: The cosine-weighted solid angle of the whole open lower hemisphere on the R = 32 grid
#: against π (a point facing the floor) and π/2 (a point facing sideways): the grid's
#: quadrature error, relative (measured 3.2e-4 for both).
HEMISPHERE_REL_TOL = 5e-3
#: The share of a point's floor weight that lands beyond a receiver grid of half-size H, seen
#: from a height of 1e-4 H (only rays within ~0.006° of the horizon leave the grid) at most,
#: and from 100 H (the grid is a cone of ~0.6°) at least (measured 0 and 1.0).
NEAR_OUTSIDE_MAX = 1e-3
FAR_OUTSIDE_MIN = 0.999


@pytest.fixture(scope="module")
def far_occluder():
    """An occluder with nothing near: one small triangle 100 m away."""
    vertices = np.array([[100.0, 0, 0], [100.0, 0.1, 0], [100.0, 0, 0.1]])
    return Occluder(vertices, np.array([[0, 1, 2]]))


def _grid(half=1.0, count=16):
    corners = np.array([[-half, -half, 0.0], [half, half, 0.0]])
    return floor_grid(corners, extent=1.0, resolution=count, linear_share=1.0)


def _floor_weights(occluder, points, normals, resolution, floor_points, floor_shape):
    """W alone: bounce_weights without the object's faces (no F)."""
    return bounce.bounce_weights(occluder, points, normals, resolution, floor_points, floor_shape)[
        0
    ]


def test_an_open_point_sees_the_cosine_weighted_lower_hemisphere(far_occluder):
    # reference: ∫ max(0, n·ω) dω over ω_z < 0 is π for n = −z, π/2 for a horizontal n
    points, shape = _grid()
    weights = _floor_weights(
        far_occluder,
        np.array([[0.0, 0.0, 0.2], [0.0, 0.0, 0.2]]),
        np.array([[0.0, 0.0, -1.0], [1.0, 0.0, 0.0]]),
        32,
        points,
        shape,
    )
    cy, cx = bounce.cell_shape(shape)
    assert weights.shape == (2, cy * cx + 1)
    total = np.asarray(weights.sum(axis=1)).ravel()
    np.testing.assert_allclose(total, [np.pi, np.pi / 2], rtol=HEMISPHERE_REL_TOL)
    # facing +x: every cell it sees lies at x > 0
    row = weights.getrow(1)
    cells = row.indices[row.indices < cy * cx]
    receivers = np.flatnonzero(np.isin(bounce.cell_of_receivers(shape), cells))
    assert points[receivers, 0].max() > 0 and np.median(points[receivers, 0]) > 0


def test_hits_beyond_the_grid_go_to_the_last_cell(far_occluder):
    points, shape = _grid(half=1.0)
    heights = np.array([[0.0, 0.0, 1e-4], [0.0, 0.0, 100.0]])
    down = np.tile([0.0, 0.0, -1.0], (2, 1))
    weights = _floor_weights(far_occluder, heights, down, 32, points, shape)
    dense = weights.toarray()
    outside = dense[:, -1] / dense.sum(axis=1)
    assert outside[0] < NEAR_OUTSIDE_MAX and outside[1] > FAR_OUTSIDE_MIN, outside


def test_the_object_hides_the_floor_behind_it():
    # a point under a horizontal plate, facing down, sees nothing of the floor through it …
    import trimesh

    plate = trimesh.creation.box(extents=(4.0, 4.0, 0.01))
    vertices = np.asarray(plate.vertices) + [0, 0, 0.1]
    occluder = Occluder(vertices, np.asarray(plate.faces))
    points, shape = _grid()
    below = np.array([[0.0, 0.0, 0.2]])  # above the plate: facing down, it sees the plate
    above = _floor_weights(occluder, below, np.array([[0, 0, -1.0]]), 32, points, shape)
    # reference: the plate's top (half-size 2, 0.095 below) leaves only rays within
    # atan(0.095/2) = 2.7° of the horizon, a cosine-weighted solid angle of π sin²(2.7°) ≈
    # 0.007 (0.010 on the R = 32 grid)
    assert above.sum() < 0.01 * np.pi
    # … and under it, the same point sees the whole floor
    under = _floor_weights(
        occluder, np.array([[0.0, 0.0, 0.05]]), np.array([[0, 0, -1.0]]), 32, points, shape
    )
    np.testing.assert_allclose(under.sum(), np.pi, rtol=HEMISPHERE_REL_TOL)


@pytest.fixture(scope="module")
def small_asset(tmp_path_factory):
    import trimesh

    path = tmp_path_factory.mktemp("m") / "sphere.ply"
    trimesh.creation.icosphere(subdivisions=1, radius=0.3).export(path)
    mesh = load_mesh(path, up="+Z")
    return precompute(mesh, resolution=8, floor_resolution=8, progress=False)


def test_the_asset_keeps_the_weights(small_asset, tmp_path):
    weights = small_asset.floor_bounce()
    cy, cx = bounce.cell_shape(small_asset.floor_shape, small_asset.floor_bounce_stride)
    assert weights.shape == (len(small_asset.vertices), cy * cx + 1) and weights.nnz
    assert small_asset.info["floor_bounce_rays"] > 0
    path = tmp_path / "a.prtar"
    small_asset.save(path)
    back = load(path).floor_bounce()
    np.testing.assert_array_equal(back.toarray(), weights.toarray())
    # an asset without them (as written before them) loads as before
    bare = dataclasses.replace(small_asset, floor_bounce_indptr=None, floor_bounce_stride=0)
    bare.save(tmp_path / "bare.prtar")
    assert load(tmp_path / "bare.prtar").floor_bounce() is None


def _negative(m, a):
    a["floor_bounce_weights"] = a["floor_bounce_weights"].copy()
    a["floor_bounce_weights"][0] = -1


def _out_of_range(m, a):
    a["floor_bounce_indices"] = a["floor_bounce_indices"].copy()
    a["floor_bounce_indices"][0] = 60000


def _short_index(m, a):
    a["floor_bounce_indptr"] = a["floor_bounce_indptr"].copy()
    a["floor_bounce_indptr"][-1] -= 1


@pytest.mark.parametrize(
    "change, message",
    [
        (_negative, "floor_bounce_weights must be ≥ 0"),
        (_out_of_range, "floor_bounce_indices index out of range"),
        (_short_index, "floor_bounce_indptr is corrupt"),
        (lambda m, a: a.pop("floor_bounce_weights"), "no array 'floor_bounce_weights'"),
        (lambda m, a: m.update(floor_bounce=1), "floor_bounce_indices has shape"),
    ],
)
def test_corrupt_weights_are_refused(small_asset, tmp_path, change, message):
    good = tmp_path / "good.npz"
    small_asset.save(good)
    bad = tmp_path / "bad.npz"
    rewrite(good, bad, change)
    with pytest.raises(PrtarError, match=message):
        load(bad)
