"""The floor's bounce light onto the object (``prtar.visibility.bounce``,
``prtar.render.shading.floor_bounce``): against brute-force quadrature, black floor = today's
images, and what it does to a sphere on a white floor."""

import functools

import numpy as np
import pytest

from prtar.render import indirect, reference, shading
from prtar.sg import SGArray, grids
from tests.render.scenes import build_asset, sg_world, sphere_on_floor, two_spheres

#: The bounce irradiance of the precomputed weights (R = 32 asset: floor rays on the R = 12
#: grid, 2 × 2 receivers a floor cell) against brute-force quadrature (R = 96 grid, every
#: ray cast, the floor's radiance at each hit point from the receivers' interpolated ratio),
#: over 40 vertices that see the floor: relative RMS (measured 1.05 %; 4 × 4 receivers a
#: cell: 4.2 %), and the largest single vertex's error / the mean bounce (measured 5.4 %,
#: a vertex low on the big sphere, over the contact shadow).
BRUTE_REL_RMS_TOL = 0.025
BRUTE_REL_MAX_TOL = 0.10
#: A sphere on a white floor under a sky and a sun: the bounce irradiance / the direct one at
#: the vertices facing down (n_z < −0.5) at least this (measured 0.35 at the least, the
#: median 3.0) …
UNDERSIDE_GAIN_MIN = 0.3
#: … and at the vertices facing up (n_z > 0.9: a normal 25° off the zenith sees a sliver of
#: the floor) at most this (measured 0.050).
TOP_GAIN_MAX = 0.06


@functools.cache
def _two_spheres():
    """The two spheres of ``scenes.two_spheres``, the floor's bounce weights kept."""
    vertices, faces, normals = two_spheres()
    return build_asset(vertices, faces, normals, resolution=32, floor_extent=6.0, floor_count=64)


def _sky_and_sun():
    """A uniform sky (radiance 0.5) and a sun at elevation 50° (its shadow on the floor)."""
    el, az = np.radians(50.0), np.radians(30.0)
    sun = [np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)]
    return sg_world(SGArray([[0.0, 0.0, 1.0], sun], [1e-7, 300.0], [[0.5] * 3, [40.0] * 3]))


def _floor_bounce(asset, lighting, albedo):
    """E_b = W · L_f of the floor's direct light alone (one bounce, no object light)."""
    rgb = shading.floor_albedo_rgb(albedo)
    return shading.floor_bounce(
        asset.floor_bounce(), indirect.floor_cells(asset, lighting[0], lighting[1], rgb)
    )


def test_floor_bounce_against_brute_force():
    from prtar.visibility.raycast import Occluder

    asset = _two_spheres()
    light = _sky_and_sun()
    albedo = np.array([0.5, 0.4, 0.3])
    scene = reference.Scene.from_asset(asset)
    lighting = scene.floor_lighting(light)
    fast = _floor_bounce(asset, lighting, albedo)

    # brute force: every grid direction below the horizon in front of the vertex, ray cast
    # against the object alone (every point of it is above the floor, so a ray that meets it
    # does so before the floor), its floor point's radiance ρ_f/π · E · r(x) from the
    # receivers' ratio as the renderers interpolate it
    r = 96
    dirs = grids.cube_directions(r).reshape(-1, 3)
    solid = grids.cube_solid_angles(r).reshape(-1)
    lower = dirs[:, 2] < 0
    dirs, solid = dirs[lower], solid[lower]
    occluder = Occluder(asset.vertices, asset.faces, floor=False)
    rng = np.random.default_rng(3)
    sees_floor = np.flatnonzero(asset.normals[:, 2] < 0.3)
    picked = rng.choice(sees_floor, 40, replace=False)
    truth = np.zeros((len(picked), 3))
    for row, v in enumerate(picked):
        x, n = asset.vertices[v].astype(float), asset.normals[v].astype(float)
        visible = occluder.visible(x[None], dirs, n[None])[0]
        cosine = np.maximum(dirs @ n, 0.0) * visible
        t = x[2] / -dirs[:, 2]
        hits = x + t[:, None] * dirs
        ratio = reference.floor_ratio_at(scene, hits[cosine > 0], light)
        radiance = albedo / np.pi * lighting[1] * ratio
        truth[row] = (cosine[cosine > 0] * solid[cosine > 0]) @ radiance
    error = fast[picked] - truth
    rel_rms = np.sqrt(np.mean(error**2)) / np.sqrt(np.mean(truth**2))
    rel_max = np.abs(error).max() / np.abs(truth).mean()
    assert rel_rms < BRUTE_REL_RMS_TOL, rel_rms
    assert rel_max < BRUTE_REL_MAX_TOL, rel_max
    # the small sphere takes floor from the big one's side towards it: the weights see that
    towards = picked[asset.vertices[picked] @ [0.13, 0.06, 0.0] > 0.01]
    assert len(towards)


def test_black_floor_renders_todays_pixels():
    from prtar.materials import MetallicRoughness
    from prtar.render.camera import Camera

    asset = _two_spheres()
    light = _sky_and_sun()
    material = MetallicRoughness(base_color=(0.8, 0.8, 0.8), metallic=0.0, roughness=0.5)
    camera = Camera.orbit(35, 10, 0.7, target=(0.03, 0.02, 0.08), width=48, height=36)
    today = reference.render(asset, light, material, camera)
    for albedo in (None, 0, 0.0, (0, 0, 0)):
        got = reference.render(asset, light, material, camera, floor_albedo=albedo)
        for key in today:
            np.testing.assert_array_equal(got[key], today[key])
    # an asset without the weights (written before them) renders as before, whatever the
    # albedo, and so does any asset with no bounce gathered
    import dataclasses

    from prtar.render.settings import Shading

    bare = dataclasses.replace(
        asset,
        floor_bounce_indptr=None,
        floor_bounce_stride=0,
        object_bounce_indptr=None,
        floor_object_indptr=None,
    )
    got = reference.render(bare, light, material, camera, floor_albedo=0.5)
    np.testing.assert_array_equal(got["color"], today["color"])
    none = Shading(specular_aa="off", bounces=0)
    got = reference.render(asset, light, material, camera, floor_albedo=0.5, shading=none)
    for key in today:
        np.testing.assert_array_equal(got[key], today[key])
    lit = reference.render(asset, light, material, camera, floor_albedo=0.5)
    assert (lit["color"] > today["color"] + 1e-6).any()
    assert (lit["color"] >= today["color"] - 1e-6).all()
    # the object's light only adds to the floor's
    assert (lit["floor_ratio"] > today["floor_ratio"] + 1e-4).any()
    assert (lit["floor_ratio"] >= today["floor_ratio"] - 1e-6).all()


@pytest.mark.parametrize("albedo", [-0.1, 1.5, (0.5, 0.5), float("nan")])
def test_floor_albedo_refuses_nonsense(albedo):
    with pytest.raises(ValueError, match="floor_albedo"):
        shading.floor_albedo_rgb(albedo)


def test_bounce_brightens_the_underside_not_the_top():
    asset = sphere_on_floor(radius=0.1, subdivisions=3, resolution=32)
    light = _sky_and_sun()
    scene = reference.Scene.from_asset(asset)
    bounce = _floor_bounce(asset, scene.floor_lighting(light), 1.0)
    normals = np.asarray(asset.normals, float)
    direct = shading.diffuse_transfer(
        normals, scene.ssdf, scene.coefficients, light.lobes, sh_transfer=None
    )
    gain = bounce.mean(axis=1) / direct.mean(axis=1)
    assert gain[normals[:, 2] < -0.5].min() > UNDERSIDE_GAIN_MIN, gain[normals[:, 2] < -0.5]
    assert gain[normals[:, 2] > 0.9].max() < TOP_GAIN_MAX, gain[normals[:, 2] > 0.9]
