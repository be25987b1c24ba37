import numpy as np
import pytest

from prtar.lighting import sh
from prtar.sg import grids
from prtar.visibility import transfer

# the asset's vectors (SSDF sign) vs an independent ray cast over the same grid: float32 only
RAYCAST_TOLERANCE = 1e-4
# the cube-grid quadrature (R = 16) of an open hemisphere vs the closed form
HEMISPHERE_TOLERANCE = 2e-3


def test_open_hemisphere_closed_form():
    r = 16
    d = grids.cube_directions(r).reshape(-1, 3)
    ssdf = np.where(d[:, 2] > 0, 1.0, -1.0)[None]  # visible above the tangent plane
    t = transfer.sh_transfer(ssdf, np.array([[0.0, 0.0, 1.0]]), r)[0]
    # reference: ∫ max(0, z) Y_lm = Â_l Y_lm(+Z) (Ramamoorthi & Hanrahan; prtar.lighting.sh)
    zonal = np.repeat(sh.cosine_zonal(3), [1, 3, 5])
    expected = zonal * sh.sh_basis(np.array([[0.0, 0.0, 1.0]]), 3)[0]
    np.testing.assert_allclose(t, expected, atol=HEMISPHERE_TOLERANCE)


def test_matches_ray_cast_transfer():
    import trimesh

    from prtar.validate.baselines import sh_transfer as raycast_transfer
    from prtar.visibility import Mesh, precompute
    from prtar.visibility.raycast import Occluder

    big = trimesh.creation.icosphere(subdivisions=2, radius=0.1)
    small = trimesh.creation.icosphere(subdivisions=1, radius=0.05)
    vertices = np.vstack([big.vertices + [0, 0, 0.1], small.vertices + [0.13, 0.0, 0.05]])
    normals = np.vstack([big.vertices / 0.1, small.vertices / 0.05])
    faces = np.vstack([big.faces, small.faces + len(big.vertices)]).astype(np.int64)
    asset = precompute(Mesh(vertices, faces, normals), resolution=16, progress=False)
    # reference: Embree visibility through the SH-PRT baseline's own quadrature, same grid
    occluder = Occluder(vertices, faces, floor=True)
    expected = raycast_transfer(occluder, vertices, normals, 3, 16)
    assert asset.sh_transfer.shape == (len(vertices), 9)
    np.testing.assert_allclose(asset.sh_transfer, expected, atol=RAYCAST_TOLERANCE)
    # the occluded vertices really are occluded (the floor and the neighbour cut the vector)
    open_ = transfer.sh_transfer(np.ones((len(vertices), 6 * 16 * 16)), asset.normals, 16)
    assert np.all(asset.sh_transfer[:, 0] <= open_[:, 0] + RAYCAST_TOLERANCE)
    assert np.mean(asset.sh_transfer[:, 0] < 0.9 * open_[:, 0]) > 0.2
    # the visibility sample the renderers fit the hybrid split to (prtar.render.hybrid): the
    # exact rows of its vertices, as a fresh ray cast over the grid sees them
    index = asset.visibility_sample
    assert len(index) == min(transfer.SAMPLE_VERTICES, len(vertices))
    assert np.all(np.diff(index) > 0) and index[0] == 0 and index[-1] == len(vertices) - 1
    fresh = occluder.visible(vertices[index], grids.cube_directions(16).reshape(-1, 3),
                             normals[index])  # fmt: skip
    np.testing.assert_array_equal(asset.sample_visibility(), fresh)


def test_bad_shapes():
    with pytest.raises(ValueError):
        transfer.sh_transfer(np.ones((2, 10)), np.ones((2, 3)), 16)
    with pytest.raises(ValueError):
        transfer.sh_transfer(np.ones((2, 6 * 16 * 16)), np.ones((3, 3)), 16)
