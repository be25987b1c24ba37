"""Global illumination (``prtar.render.indirect``, the weights of ``prtar.visibility.bounce``
and ``prtar.visibility.floor.floor_pass``): the white furnace, the weights against
brute-force quadrature, the floor's ratio above 1 beside a white object."""

import functools

import numpy as np
import pytest

from prtar.materials.material import BlinnPhong
from prtar.render import indirect, reference
from prtar.sg import SGArray, grids
from prtar.visibility import floor
from tests.render.scenes import build_asset, sg_world, sphere_on_floor

#: The furnace's iteration, on the weights themselves (the direct light the complement of
#: what they close, so that the fixed point is exactly π L): after a long run every vertex's
#: irradiance is π L and every receiver's ratio 1 to this relative error (the contraction
#: c_max^k, c_max the largest closed share, is < 1e-6 by then).
FURNACE_LIMIT_TOL = 1e-5
#: The same furnace with the stored weights as they are and the direct light ray cast on the
#: asset's R = 32 grid: the bounce rays' R = 12 grid covers each vertex's sphere a little
#: differently, so the limit is π L to this relative RMS over the vertices (measured 1.1 %;
#: 0.2 % without the tube's foot, whose rays meet the floor cells at the contact), and the
#: receivers near the tube have ratio 1 to this mean error (measured 0.46 %).
FURNACE_GRIDS_REL_RMS_TOL = 0.02
#: F against brute force (every direction of an R = 48 grid ray cast, the radiance
#: interpolated at each hit): relative RMS over 40 vertices (measured 0.43 %), the bounce
#: grid's R = 12 its error ...
BRUTE_F_REL_RMS_TOL = 0.015
#: ... and G the same over 40 receivers that see the tube (measured 2.2 %: a receiver sees it
#: as a smaller patch, which R = 12 samples more coarsely).
BRUTE_G_REL_RMS_TOL = 0.04


@functools.cache
def _tube():
    """A tube (inner radius 4 cm, outer 6 cm, 10 cm tall) standing on the floor: its inside
    sees itself and the floor inside it, its outside the floor. Hard edges (each face its
    own vertices, normals the face's)."""
    import trimesh

    mesh = trimesh.creation.annulus(r_min=0.04, r_max=0.06, height=0.1, sections=24)
    mesh.apply_translation([0.0, 0.0, 0.05])
    mesh.unmerge_vertices()
    normals = np.asarray(mesh.face_normals).repeat(3, axis=0)
    return build_asset(
        mesh.vertices, mesh.faces, normals, resolution=32, floor_extent=4.0, floor_count=32
    )


def _furnace_weights(asset):
    """W, F and G, the rows of W and F scaled so that each vertex's bounce grid covers its
    hemisphere with exactly π (the grid's own cosine-weighted sum is within ~1 % of it), and
    the direct light that closes each: E_d = π − ΣW − ΣF (L = 1), r_d = 1 − ΣG/π."""
    from scipy import sparse

    from prtar.visibility import bounce

    r = bounce.resolution_for(asset.resolution)
    dirs = grids.cube_directions(r).reshape(-1, 3)
    solid = grids.cube_solid_angles(r).reshape(-1)
    hemisphere = np.maximum(np.asarray(asset.normals, float) @ dirs.T, 0.0) @ solid
    scale = sparse.diags(np.pi / hemisphere)
    w, f, g = scale @ asset.floor_bounce(), scale @ asset.object_bounce(), asset.floor_object()
    closed = np.asarray(w.sum(axis=1)).ravel() + np.asarray(f.sum(axis=1)).ravel()
    direct = np.repeat((np.pi - closed)[:, None], 3, axis=1)
    ratio = np.repeat((1.0 - np.asarray(g.sum(axis=1)).ravel() / np.pi)[:, None], 3, axis=1)
    return w.tocsr(), f.tocsr(), g, direct, ratio, closed / np.pi


def test_the_furnace_converges_to_the_light_with_the_predicted_tail():
    asset = _tube()
    w, f, g, direct, ratio, closed = _furnace_weights(asset)
    assert closed.max() > 0.5  # the inside sees mostly tube and floor
    n = len(direct)
    white, dark = np.ones((n, 3)), np.zeros((n, 3))

    def floor_radiance(r):  # ρ_f = 1, E = π: L_f = r
        return reference.shading.floor_cell_radiance(
            r, np.full(3, np.pi), np.ones(3), asset.floor_points, asset.floor_shape,
            asset.floor_bounce_stride,
        )  # fmt: skip

    def run(k):
        return indirect.gather(
            direct, white, dark, k, f, w, g, ratio, np.full(3, np.pi), floor_radiance
        )

    total, floor = run(400)
    np.testing.assert_allclose(total, np.pi, rtol=FURNACE_LIMIT_TOL)
    np.testing.assert_allclose(floor, 1.0, rtol=FURNACE_LIMIT_TOL)
    # the deficit after k steps is at most c_max^(k+1) of the light (each step passes on at
    # most the closed share of the last one's deficit, object → object and object → floor
    # → object alike), and each step shrinks it
    c_max = closed.max()
    last = None
    for k in range(0, 8):
        deficit = 1.0 - run(k)[0] / np.pi
        assert deficit.min() >= -1e-6
        assert deficit.max() <= c_max ** (k + 1) + 1e-6, (k, deficit.max())
        if last is not None:
            assert (deficit <= last + 1e-9).all()
        last = deficit
    # at the default count the tail left is that bound's order, not less than a step's
    k = indirect.DEFAULT_BOUNCES
    deficit = 1.0 - run(k)[0] / np.pi
    assert deficit.max() > 0.1 * c_max ** (k + 2)


def test_the_furnace_with_the_stored_weights_and_an_exact_direct_light():
    # the direct light each vertex gets under L = 1 by ray casting on the asset's own R = 32
    # grid (the renderers' SSDF and SH terms approximate this; their error is the direct
    # light's, docs/accuracy.md), then every bounce through the asset's weights as
    # indirect.solve gathers them: the limit is π L up to the two grids' coverage mismatch
    from prtar.visibility.raycast import Occluder

    asset = _tube()
    vertices, normals = np.asarray(asset.vertices, float), np.asarray(asset.normals, float)
    r = int(asset.resolution)
    dirs = grids.cube_directions(r).reshape(-1, 3)
    solid = grids.cube_solid_angles(r).reshape(-1)
    visible = Occluder(vertices, asset.faces).visible(vertices, dirs, normals)
    direct = np.repeat(((np.maximum(normals @ dirs.T, 0) * visible) @ solid)[:, None], 3, axis=1)
    lighting = (
        np.repeat(
            asset.floor_visibility().astype(float)
            @ (np.maximum(dirs[:, 2], 0) * solid)[:, None]
            / np.pi,
            3,
            axis=1,
        ),
        np.full(3, np.pi),
    )
    n = len(vertices)

    under = floor.buried(asset.floor_run_indptr, asset.floor_runs, asset.resolution)

    def floor_radiance(ratio):
        return reference.shading.floor_cell_radiance(
            ratio, lighting[1], np.ones(3), asset.floor_points, asset.floor_shape,
            asset.floor_bounce_stride, under,
        )  # fmt: skip

    total, ratio = indirect.gather(
        direct, np.ones((n, 3)), np.zeros((n, 3)), 200, asset.object_bounce(),
        asset.floor_bounce(), asset.floor_object(), lighting[0], lighting[1], floor_radiance,
    )  # fmt: skip
    error = total[:, 0] / np.pi - 1.0
    assert np.sqrt(np.mean(error**2)) < FURNACE_GRIDS_REL_RMS_TOL, error
    near = np.asarray(asset.floor_object().sum(axis=1)).ravel() > 0.05
    ratio_error = np.abs(ratio[near & (lighting[0][:, 0] > 0.05), 0] - 1.0).mean()
    assert ratio_error < FURNACE_GRIDS_REL_RMS_TOL
    # and without the bounces the inside of the tube is far darker
    assert direct[:, 0].min() / np.pi < 0.6


def _brute_gather(points, normals, radiance_at, occluder, r=48):
    """∫ max(0, n·ω) L(hit) dω over the R-grid's directions (hits on front faces only)."""
    dirs = grids.cube_directions(r).reshape(-1, 3)
    solid = grids.cube_solid_angles(r).reshape(-1)
    out = np.zeros((len(points), 3))
    for i, (x, n) in enumerate(zip(points, normals, strict=True)):
        cos = dirs @ n
        front = cos > 0
        d = dirs[front]
        origin = np.repeat((x + occluder.offset * n)[None], len(d), axis=0)
        face, bary = occluder.intersect(origin, d)
        hit = face >= 0
        value = radiance_at(face[hit], bary[hit], d[hit])
        out[i] = (cos[front][hit] * solid[front][hit]) @ value
    return out


def test_interreflection_weights_against_brute_force():
    from prtar.visibility.raycast import Occluder

    asset = _tube()
    vertices, faces = np.asarray(asset.vertices, float), np.asarray(asset.faces)
    normals = np.asarray(asset.normals, float)
    # a smooth radiance over the object, per vertex (height and angle around the tube)
    lo = np.stack(
        [
            1 + 8 * vertices[:, 2],
            1 + np.cos(np.arctan2(vertices[:, 1], vertices[:, 0])),
            0.5 + 0 * vertices[:, 2],
        ],
        axis=1,
    )

    def radiance_at(face, bary, d):
        corners = faces[face]
        shading_normal = np.einsum("hk,hkc->hc", bary, normals[corners])
        front = np.einsum("hc,hc->h", shading_normal, d) < 0
        return np.einsum("hk,hkc->hc", bary, lo[corners]) * front[:, None]

    occluder = Occluder(vertices, faces, floor=False)
    rng = np.random.default_rng(5)
    f = asset.object_bounce()
    rows = np.asarray(f.sum(axis=1)).ravel()
    seeing = np.flatnonzero(rows > 0.2)
    picked = rng.choice(seeing, 40, replace=False)
    fast = np.asarray(f[picked] @ lo)
    # the vertices' rays below the horizon end on the floor: the object alone above it
    lifted = Occluder(vertices, faces, floor=True)
    truth = _brute_gather(vertices[picked], normals[picked], radiance_at, lifted)
    rel = np.sqrt(np.mean((fast - truth) ** 2)) / np.sqrt(np.mean(truth**2))
    assert rel < BRUTE_F_REL_RMS_TOL, rel

    g = asset.floor_object()
    seen = np.flatnonzero(np.asarray(g.sum(axis=1)).ravel() > 0.05)
    picked = rng.choice(seen, 40, replace=False)
    points = np.asarray(asset.floor_points, float)[picked]
    up = np.tile([0.0, 0.0, 1.0], (len(points), 1))
    truth = _brute_gather(points, up, radiance_at, occluder)
    fast = np.asarray(g[picked] @ lo)
    rel = np.sqrt(np.mean((fast - truth) ** 2)) / np.sqrt(np.mean(truth**2))
    assert rel < BRUTE_G_REL_RMS_TOL, rel


def test_a_white_sphere_brightens_the_floor_beside_it():
    asset = sphere_on_floor(radius=0.1, subdivisions=3, resolution=16, floor_extent=4.0)
    el = np.radians(40.0)
    sun = [np.cos(el), 0.0, np.sin(el)]
    light = sg_world(SGArray([[0.0, 0.0, 1.0], sun], [1e-7, 300.0], [[0.3] * 3, [40.0] * 3]))
    white = BlinnPhong(kd=1.0, ks=0.0)
    scene = reference.Scene.from_asset(asset, white)
    split = scene.hybrid_light(light)
    gi = scene.indirect(split, 0.5, white, indirect.DEFAULT_BOUNCES)
    direct = scene.floor_ratios(split)
    points = np.asarray(asset.floor_points, float)
    # the sunlit side, just beside the sphere (its shadow falls the other way)
    beside = (points[:, 0] > 0.1) & (points[:, 0] < 0.13) & (np.abs(points[:, 1]) < 0.03)
    assert beside.any()
    assert (gi.floor_ratio[beside] > 1.0).all(), gi.floor_ratio[beside]
    assert (gi.floor_ratio >= direct - 1e-6).all()
    # the renderer shows it: the floor's pixels there above 1
    from prtar.render.camera import Camera

    camera = Camera.orbit(0, 50, 0.6, target=(0.1, 0.0, 0.0), width=48, height=48)
    img = reference.render(asset, light, white, camera, samples=1, floor_albedo=0.5)
    assert img["floor_ratio"][img["alpha"] == 0].max() > 1.0


@pytest.mark.gl
def test_gl_draws_the_floor_numpy_draws_with_global_illumination(gl_context):
    # the object's colours with global illumination: tests/render/test_gl.py's
    # test_floor_bounce_matches_reference (GL = numpy to its tolerances); here the floor's
    # ratio with the object's light in it, above 1 beside the tube, through GL's textures
    from prtar.render.camera import Camera
    from prtar.render.gl.renderer import GLRenderer

    asset = _tube()
    el = np.radians(60.0)
    light = sg_world(
        SGArray(
            [[0.0, 0.0, 1.0], [np.cos(el), 0.2, np.sin(el)]], [0.5, 60.0], [[0.4] * 3, [8.0] * 3]
        )
    )
    material = BlinnPhong(kd=0.8, ks=0.0)
    camera = Camera.orbit(30, 40, 0.5, target=(0.0, 0.0, 0.04), width=64, height=64)
    ref = reference.render(asset, light, material, camera, samples=1, floor_albedo=0.5)
    with GLRenderer(
        asset, light, material, 64, 64, ctx=gl_context, samples=1, floor_albedo=0.5
    ) as r:
        gl = r.render(camera)
    with GLRenderer(asset, light, material, 64, 64, ctx=gl_context, samples=1) as r:
        direct = r.render(camera)
    floor = (ref["alpha"] == 0) & (gl["alpha"] == 0)
    assert np.abs(gl["floor_ratio"][floor] - ref["floor_ratio"][floor]).mean() < 1e-3
    assert gl["floor_ratio"][floor].max() > 1.0
    assert (gl["floor_ratio"][floor] >= direct["floor_ratio"][floor] - 1e-4).all()
    inside = gl["alpha"] > 0.99
    assert gl["color"][inside].mean() > 1.2 * direct["color"][inside].mean()


def test_the_bounce_paths_carry_a_metals_reflectance():
    # reference: a metal's specular reflectance along the normal is its base colour (F0,
    # glTF's metallic-roughness), a dielectric's its diffuse albedo plus F0 = 0.04; the SG
    # lobes' integral reproduces them to the lobes' fit (measured 0.908 for 0.9)
    from prtar.materials import MetallicRoughness

    asset = _tube()
    n = len(asset.vertices)
    metal = MetallicRoughness(base_color=(0.9, 0.6, 0.3), metallic=1.0, roughness=0.3)
    albedo, emission = indirect.vertex_albedo(asset, metal, n)
    np.testing.assert_allclose(albedo.mean(axis=0), [0.9, 0.6, 0.3], rtol=0.03)
    assert not emission.any()
    plastic = MetallicRoughness(base_color=(0.8, 0.8, 0.8), metallic=0.0, roughness=0.3)
    albedo, _ = indirect.vertex_albedo(asset, plastic, n)
    np.testing.assert_allclose(albedo.mean(axis=0), 0.84, atol=0.02)
