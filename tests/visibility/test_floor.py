"""The floor receiver's exact occlusion: lossless runs, and the shadow ratio they give."""

import numpy as np
import pytest

from prtar.sg import grids
from prtar.visibility import floor

#: float64 sums of float32 radiance: the running-sum ratio against a dense dot product
RATIO_TOL = 1e-6
#: ω_z taken at texel centres (midpoint rule) at R = 16: 0.13 % measured on ∫ ω_z = π
COSINE_REL_TOL = 2e-3


def _random_visibility(rng, m, r):
    """Receivers' visibility with blobs of blocked directions (and the lower half closed)."""
    d = grids.cube_directions(r).reshape(-1, 3)
    centres = rng.normal(size=(m, 3))
    centres[:, 2] = np.abs(centres[:, 2])
    centres /= np.linalg.norm(centres, axis=1, keepdims=True)
    width = rng.uniform(0.7, 0.99, m)
    blocked = (centres @ d.T) > width[:, None]
    return ~blocked & (d[:, 2] > 0)[None, :]


def test_runs_are_lossless(rng):
    r = 8
    visible = _random_visibility(rng, 40, r)
    visible[0] = floor.upper_directions(r)  # nothing blocked: no runs
    upper = floor.upper_directions(r)
    counts, runs = floor.occlusion_runs(visible, upper)
    assert counts[0] == 0 and len(runs) == counts.sum()
    indptr = np.concatenate([[0], np.cumsum(counts)])
    # reference: the blocked upper directions, directly
    np.testing.assert_array_equal(
        floor.runs_to_mask(indptr, runs, 6 * r * r), ~visible & upper[None, :]
    )


def test_shadow_ratio_against_a_dense_sum(rng):
    r = 8
    visible = _random_visibility(rng, 30, r)
    upper = floor.upper_directions(r)
    counts, runs = floor.occlusion_runs(visible, upper)
    indptr = np.concatenate([[0], np.cumsum(counts)])
    env = rng.uniform(0.0, 4.0, (32, 64, 3)).astype(np.float32)
    env[..., 2] *= 0.1  # coloured light: a yellow sky
    weights = floor.floor_light_weights(env, r)
    got = floor.floor_shadow_ratio(indptr, runs, weights)
    # reference: ∫ L V ω_z / ∫ L ω_z as a dense dot product over the grid, per channel
    want = (visible.astype(float) @ weights) / weights.sum(axis=0)
    np.testing.assert_allclose(got, want, atol=RATIO_TOL)
    assert np.ptp(got, axis=1).max() > 0.01  # coloured light, coloured shadows


def test_light_weights_integrate_the_cosine():
    # reference: a constant sky L = 1 gives ∫_{z>0} ω_z dω = π
    r = 16
    weights = floor.floor_light_weights(np.ones((64, 128, 3), np.float32), r)
    np.testing.assert_allclose(weights.sum(axis=0), np.pi, rtol=COSINE_REL_TOL)


def test_two_lamps_cast_two_separate_shadows():
    # Two small lamps 90° apart in azimuth, both 40° above the horizon, over a post standing on
    # the floor: the floor must show two separate shadows, one along each lamp's opposite
    # direction, each lit by the other lamp (ratio ≈ ½ with equal lamps), not one blob.
    import trimesh

    from prtar.visibility.raycast import Occluder

    post = trimesh.creation.cylinder(radius=0.02, height=0.3)
    post.apply_translation([0.0, 0.0, 0.15])
    occluder = Occluder(post.vertices, post.faces)
    r, h = 32, 128
    env = np.full((h, 2 * h, 3), 1e-4, np.float32)
    d = grids.equirect_directions(h, 2 * h)
    elevation = np.radians(40.0)
    lamps = []
    for azimuth in np.radians([0.0, 90.0]):
        lamp = np.array(
            [np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth)]
            + [np.sin(elevation)]
        )
        env[d @ lamp > np.cos(np.radians(2.0))] = 200.0
        lamps.append(lamp)
    weights = floor.floor_light_weights(env, r)
    # sample the floor on a circle of radius 0.2 m around the post
    angles = np.radians(np.arange(0.0, 360.0, 2.0))
    points = np.stack([0.2 * np.cos(angles), 0.2 * np.sin(angles), np.zeros_like(angles)], 1)
    indptr, runs, _ = floor.floor_pass(occluder, points, r)
    ratio = floor.floor_shadow_ratio(indptr, runs, weights)[:, 0]
    dark = ratio < 0.75
    # reference: geometry — the shadow of lamp k lies at azimuth (lamp azimuth + 180°)
    starts = np.flatnonzero(dark & ~np.roll(dark, 1))
    assert len(starts) == 2, f"expected two separate shadows, got {len(starts)}"
    for azimuth in (180.0, 270.0):
        near = np.abs((np.degrees(angles) - azimuth + 180.0) % 360.0 - 180.0) < 2.0
        assert ratio[near].min() == pytest.approx(0.5, abs=0.1)
    between = np.abs((np.degrees(angles) - 225.0 + 180.0) % 360.0 - 180.0) < 4.0
    assert ratio[between].min() > 0.95
