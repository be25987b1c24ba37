import numpy as np
import pytest

from prtar.sg import grids
from prtar.visibility import ssdf as S

#: float32 kernel vs float64 brute force: arccos near 1 in float32 (~1e-6 rad at R = 8)
ANGLE_TOL = 1e-5


def _masks(rng, directions, count):
    """Hard cases for a nearest-boundary search: caps, unions of blobs, noise, constants."""
    out = []
    for _ in range(count):
        axis = rng.normal(size=3)
        out.append(directions @ (axis / np.linalg.norm(axis)) > rng.uniform(-0.9, 0.9))
        centres = rng.normal(size=(3, 3))
        centres /= np.linalg.norm(centres, axis=1, keepdims=True)
        out.append((directions @ centres.T > rng.uniform(0.3, 0.95, size=3)).any(axis=1))
        out.append(rng.random(len(directions)) < rng.uniform(0.05, 0.95))
    out += [np.zeros(len(directions), bool), np.ones(len(directions), bool)]
    return np.array(out)


@pytest.mark.parametrize("resolution", [1, 2, 3, 5, 8])
def test_matches_brute_force(rng, resolution):
    # reference: the definition evaluated over every pair of directions (ssdf_brute_force)
    dirs = grids.cube_directions(resolution).reshape(-1, 3)
    vis = _masks(rng, dirs, 25)
    fast = S.ssdf(vis, resolution)
    slow = S.ssdf_brute_force(vis, dirs)
    assert fast.shape == vis.shape and fast.dtype == np.float32
    np.testing.assert_allclose(fast, slow, atol=ANGLE_TOL, rtol=0)


def test_brute_force_definition_on_a_hemisphere():
    # reference: for the cap z > 0 on a fine grid the SSDF approximates the exact angular
    # distance to the equator, asin(|z|), within a texel pitch
    r = 16
    dirs = grids.cube_directions(r).reshape(-1, 3)
    vis = dirs[:, 2] > 0
    got = S.ssdf(vis[None], r)[0]
    exact = np.arcsin(np.abs(dirs[:, 2])) * np.where(vis, 1, -1)
    assert np.abs(got - exact).max() < 2 * S.half_pitch(r).max()


def test_sign_is_visibility_and_range(rng):
    r = 8
    dirs = grids.cube_directions(r).reshape(-1, 3)
    vis = _masks(rng, dirs, 10)
    out = S.ssdf(vis, r)
    assert np.array_equal(out > 0, vis)
    assert np.all(np.abs(out) <= np.pi)
    assert np.all(np.abs(out) >= S.half_pitch(r)[None, :] - ANGLE_TOL)
    # nothing of the other class: ±π (all closed: under a box)
    assert np.all(out[-2] == np.float32(-np.pi)) and np.all(out[-1] == np.float32(np.pi))


def test_neighbour_table_is_symmetric_and_adjacent():
    r = 6
    nbr = S.cube_neighbours(r)
    dirs = grids.cube_directions(r).reshape(-1, 3)
    assert nbr.shape == (6 * r * r, 8)
    pairs = {(k, int(j)) for k in range(len(nbr)) for j in nbr[k] if j != k}
    # every neighbour relation holds both ways (seams included), except at the 8 cube corners
    # where the 3-face meeting leaves each corner texel 7 distinct neighbours
    asym = [(k, j) for k, j in pairs if (j, k) not in pairs]
    assert len(asym) <= 24
    # neighbours are near: within 2 texel pitches
    angle = np.arccos(np.clip(np.einsum("kd,knd->kn", dirs, dirs[nbr]), -1, 1))
    assert angle.max() < 4 * S.half_pitch(r).max()


def test_bad_shape():
    with pytest.raises(ValueError, match=r"\(m, 384\)"):
        S.ssdf(np.zeros((2, 100), bool), 8)


@pytest.mark.parametrize("resolution", [1, 2, 3, 5, 8])
def test_template_matches_brute_force(rng, resolution):
    # reference: the definition over every pair of directions; rows like a floor point's
    # (upper hemisphere less blobs touching the horizon), the template itself, sparse and
    # dense noise around it (the latter over the kernel's redo limit), and constants
    dirs = grids.cube_directions(resolution).reshape(-1, 3)
    up = dirs[:, 2] > 0
    rows = [up]
    for _ in range(12):
        c = rng.normal(size=3)
        c[2] = abs(c[2]) * 0.2
        c /= np.linalg.norm(c)
        rows.append(up & ~(dirs @ c > rng.uniform(0.6, 0.99)))
        rows.append(up ^ (rng.random(len(dirs)) < rng.uniform(0.01, 0.5)))
    vis = np.concatenate([np.array(rows), _masks(rng, dirs, 3)])
    slow = S.ssdf_brute_force(vis, dirs)
    np.testing.assert_allclose(S.ssdf(vis, resolution, template=up), slow, atol=ANGLE_TOL, rtol=0)
    # a one-class template is ignored (no nearest other class): the general kernel
    flat = S.ssdf(vis, resolution, template=np.ones(len(dirs), bool))
    np.testing.assert_allclose(flat, slow, atol=ANGLE_TOL, rtol=0)
    with pytest.raises(ValueError, match="template"):
        S.ssdf(vis, resolution, template=up[:-1])
