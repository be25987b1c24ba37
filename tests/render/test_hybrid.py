"""The hybrid split (``prtar.render.hybrid``): each lobe's share between the SSDF and the SH
transfer, fitted to the asset's exact visibility sample, checked against ray-cast truth on
*every* vertex (the fit sees only the sample)."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from prtar.lighting import sh
from prtar.lighting.light import Light, residual_sh
from prtar.render import ground_truth, hybrid, reference, shading
from prtar.sg import SGArray
from prtar.visibility.raycast import Occluder

from .scenes import build_asset, sg_world

#: exact_irradiance (each map pixel seen through its R = 16 grid texel's visibility) vs a ray
#: per quadrature direction (64 × 128), relative RMS over the sample vertices: measured 2.1 %.
EXACT_IRRADIANCE_TOLERANCE = 0.03
#: Light.split(ones) keeps the unoccluded irradiance up to the lobes' SH truncation (bands
#: ≥ 3 of the cosine are 0 or ≤ 4 % of band 0): measured 0.064 % of the mean here.
SPLIT_IRRADIANCE_TOLERANCE = 0.005


@functools.cache
def _scene():
    """A big sphere with a small one beside it and a slab over both (soft occlusion from
    several sides: where the SSDF's single nearest-boundary distance is least right)."""
    import trimesh

    big = trimesh.creation.icosphere(subdivisions=3, radius=0.1)
    small = trimesh.creation.icosphere(subdivisions=2, radius=0.05)
    slab = trimesh.creation.box(extents=(0.5, 0.08, 0.02))
    parts = [
        (np.asarray(big.vertices) + [0, 0, 0.1], np.asarray(big.vertices) / 0.1, big.faces),
        (np.asarray(small.vertices) + [0.13, 0.06, 0.05], np.asarray(small.vertices) / 0.05,
         small.faces),
        (np.asarray(slab.vertices) + [0.0, -0.05, 0.27], np.asarray(slab.vertex_normals),
         slab.faces),
    ]  # fmt: skip
    vertices, normals, faces, base = [], [], [], 0
    for v, n, f in parts:
        vertices.append(v)
        normals.append(n)
        faces.append(np.asarray(f) + base)
        base += len(v)
    return build_asset(np.vstack(vertices), np.vstack(faces), np.vstack(normals), resolution=16)


def _light(lobes: SGArray) -> Light:
    """An SG world (the map *is* the lobes) with its SH residual (≈ 0), so the split applies."""
    world = sg_world(lobes)
    world.residual_sh = residual_sh(world.environment, world.lobes)
    return world


def _sky_and_sun() -> Light:
    """A broad sky overhead, a mid-width glow low in the west, a sun: every regime."""
    axes = np.array([[0.0, 0.0, 1.0], [-0.9, 0.1, 0.4], [0.5, 0.4, 0.77]])
    return _light(
        SGArray(
            axes / np.linalg.norm(axes, axis=1, keepdims=True),
            [1.0, 6.0, 300.0],
            [[1.0, 1.1, 1.3], [0.8, 0.5, 0.3], [40.0, 38.0, 35.0]],
        )
    )


def _ray_cast_irradiance(asset, light, indices=None):
    """∫ L V max(0, n·ω) dω by a ray per direction of a 64 × 128 quadrature.  (m, 3)"""
    scene = reference.Scene.from_asset(asset)
    v, n = scene.vertices, scene.normals
    if indices is not None:
        v, n = v[indices], n[indices]
    occluder = Occluder(scene.vertices, scene.faces, floor=True)
    dirs, weights, radiance = ground_truth.environment_quadrature(light.environment, 64, 128)
    visible = occluder.visible(v, dirs, n)
    return (np.maximum(n @ dirs.T, 0.0) * visible * weights) @ radiance


def _relative_rms(estimate, truth):
    return float(np.sqrt(np.mean((estimate.mean(1) - truth.mean(1)) ** 2)) / truth.mean())


def test_exact_irradiance_matches_a_ray_cast_quadrature():
    asset, light = _scene(), _sky_and_sun()
    sample = hybrid.HybridSample.from_asset(asset)
    assert sample is not None and len(sample.normals) == len(asset.visibility_sample)
    truth = _ray_cast_irradiance(asset, light, asset.visibility_sample)
    got = hybrid.exact_irradiance(sample, light.environment)
    assert _relative_rms(got, truth) < EXACT_IRRADIANCE_TOLERANCE


def test_split_brings_every_vertex_closer_to_the_ray_cast_truth():
    asset, light = _scene(), _sky_and_sun()
    scene = reference.Scene.from_asset(asset)
    truth = _ray_cast_irradiance(asset, light)

    def error(lt):
        e = shading.diffuse_transfer(
            scene.normals, scene.ssdf, scene.coefficients, lt.lobes, "accurate",
            scene.sh_transfer, lt.residual_sh,
        )  # fmt: skip
        return _relative_rms(e, truth)

    split = scene.hybrid_light(light)
    shares = np.asarray(split.source["hybrid_shares"])
    assert shares[2] == 0.0, "the sun (λ = 300 > MAX_SHARPNESS) stays whole in the SSDF"
    assert shares[0] > 0.5, "the broad sky goes (mostly) to the SH transfer"
    # order-3 SH PRT: every lobe through the transfer vectors
    sh_prt = light.split(np.ones(len(light.lobes)))
    before, after, sh_only = error(light), error(split), error(sh_prt)
    # measured: 17.6 % → 1.9 % relative RMS (order-3 SH PRT: 6.6 %)
    assert after < 0.8 * before, (before, after)
    assert after < sh_only, (after, sh_only)


def test_split_conserves_the_light():
    light = _sky_and_sun()
    assert light.split(np.zeros(3)) is light
    normals = np.random.default_rng(1).normal(size=(200, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    broad = light.split(np.array([1.0, 0.0, 0.0]))  # the sky lobe to SH, whole
    assert len(broad.lobes) == 2
    expected = light.irradiance(normals)
    got = broad.irradiance(normals)
    assert np.abs(got - expected).max() / expected.mean() < SPLIT_IRRADIANCE_TOLERANCE
    half = light.split(np.array([0.5, 0.5, 0.0]))
    np.testing.assert_allclose(
        half.lobes.rgb_amplitude()[:2], 0.5 * light.lobes.rgb_amplitude()[:2]
    )
    moved = sh.sg_coefficients(
        light.lobes.axes[:2], light.lobes.sharpness[:2], 0.5 * light.lobes.rgb_amplitude()[:2], 3
    )
    np.testing.assert_allclose(half.residual_sh, light.residual_sh + moved)


def test_lamps_stay_whole_and_a_light_without_residual_is_kept():
    asset = _scene()
    light = _sky_and_sun()
    light.source = {**light.source, "lamp_lobes": 1}  # the sky lobe declared a lamp
    sample = hybrid.HybridSample.from_asset(asset)
    shares = hybrid.split_shares(sample, light)
    assert shares[0] == 0.0 and shares[2] == 0.0
    bare = sg_world(light.lobes)  # no residual: nothing to move into
    assert hybrid.hybrid_light(bare, sample) is bare


@pytest.mark.parametrize("drop", ["visibility_sample", "sh_transfer"])
def test_an_asset_without_sample_or_transfer_shades_every_lobe_through_the_ssdf(drop):
    import dataclasses

    asset = dataclasses.replace(_scene(), **{drop: None})
    assert hybrid.HybridSample.from_asset(asset) is None
    light = _sky_and_sun()
    assert reference.Scene.from_asset(asset).hybrid_light(light) is light


def test_light_splits_are_made_once_per_light_and_the_sample_once_per_asset():
    import copy

    asset, light = _scene(), _sky_and_sun()
    splits = hybrid.LightSplits(asset)
    first = splits(light)
    assert splits(light) is first  # the same light again: the same split
    sample = splits.sample()
    twin = copy.deepcopy(light)  # another light (by identity) with the same content
    again = splits(twin)
    assert again is not first and splits.sample() is sample
    # reference: the split from hybrid_light itself, with a sample built afresh
    direct = hybrid.hybrid_light(light, hybrid.HybridSample.from_asset(asset))
    np.testing.assert_allclose(again.source["hybrid_shares"], direct.source["hybrid_shares"])
    assert splits(light, hybrid=False) is light  # no split, no cut
    assert len(splits(light, max_lobes=1).lobes) == 1
