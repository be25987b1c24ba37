"""The numpy reference renderer on scenes with known answers: a white furnace, a sphere's
shadow on the floor against its geometry, coverage against the projected silhouette, and the
PRT images against the brute-force ground truth."""

import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.render import ground_truth, reference, shading
from prtar.render.camera import Camera
from prtar.sg import SGArray
from prtar.sg.core import COSINE_AMPLITUDE, COSINE_SHARPNESS, TWO_PI
from tests.render import scenes

#: white furnace, relative: the R = 16 grid SSDF of an open point at the normal (≈ π/2) and
#: the f_h / cosine tables
FURNACE_REL_TOL = 5e-3
#: floor-shadow edge position (metres): floor receiver spacing 0.025 m, SSDF texel pitch
#: ~0.1 rad at R = 16 seen from ~0.15 m
SHADOW_EDGE_TOL = 0.02
#: coverage of a sphere against its exact silhouette (relative): icosphere facets (level 3)
COVERAGE_REL_TOL = 0.02
#: The hybrid diffuse term on the sphere under sunset with 2 lobes (dB against quadrature):
#: measured 30.6 (lobes only 29.0, order-3 SH PRT 22.7); bounds under those.
HYBRID_PSNR_DB = 29.5
HYBRID_GAIN_DB = 1.0


@pytest.fixture(scope="module")
def sphere():
    return scenes.sphere_on_floor(radius=0.1, resolution=16, components=16)


@pytest.fixture(scope="module")
def plate():
    return scenes.flat_plate()


def _lambert(albedo):
    from prtar.materials.material import BlinnPhong

    return BlinnPhong(kd=albedo, ks=0.0)


def test_white_furnace_sg_cosine(plate):
    # A constant environment (one SG of sharpness 1e-7: constant to 2e-7) over an open plate.
    albedo = np.array([0.8, 0.5, 0.2])
    cam = Camera.orbit(20.0, 60.0, 1.2, width=40, height=30)
    out = reference.render(plate, scenes.constant_light(1.0), _lambert(albedo), cam, cosine="sg")
    covered = out["alpha"] == 1
    assert covered.sum() > 200
    # reference: closed form — the cosine SG's integral over the open hemisphere,
    # 1.170 · 2π/2.133 · (1 − e^(−2.133)) (docs/method.md §3 f_h(π/2, λ)), times a/π
    hemisphere = COSINE_AMPLITUDE * TWO_PI / COSINE_SHARPNESS * -np.expm1(-COSINE_SHARPNESS)
    np.testing.assert_allclose(
        out["color"][covered],
        np.broadcast_to(albedo * hemisphere / np.pi, (covered.sum(), 3)),
        rtol=FURNACE_REL_TOL,
    )


def test_white_furnace_accurate_cosine(plate):
    # The broadest lobe the tables hold (λ = 0.1, within 18 % of constant): a/π · E exactly.
    from prtar.sg import cosine

    albedo = np.array([0.8, 0.5, 0.2])
    light = scenes.sg_world(SGArray([[0.0, 0.0, 1.0]], [0.1], [[1.0, 1.0, 1.0]]))
    cam = Camera.orbit(20.0, 60.0, 1.2, width=40, height=30)
    out = reference.render(plate, light, _lambert(albedo), cam, cosine="accurate")
    covered = out["alpha"] == 1
    # reference: the exact 1-D irradiance integral (prtar.sg.cosine.irradiance_exact)
    e = cosine.irradiance_exact(np.array([[0.0, 0.0, 1.0]]), light.lobes.axes, [0.1], [1.0])[0]
    np.testing.assert_allclose(
        out["color"][covered],
        np.broadcast_to(albedo / np.pi * e, (covered.sum(), 3)),
        rtol=FURNACE_REL_TOL,
    )


@pytest.fixture(scope="module")
def sphere_fine():
    """The sphere at the default direction grid (R = 32) and floor receiver grid: the floor's
    exact occlusion is as sharp as the grid, and R = 16's 5.6° texels blur a sun's shadow edge
    by ~1 cm at 0.2 m."""
    from prtar.visibility.precompute import FLOOR_EXTENT, FLOOR_RESOLUTION

    return scenes.sphere_on_floor(
        radius=0.1,
        resolution=32,
        components=16,
        floor_extent=FLOOR_EXTENT,
        floor_count=FLOOR_RESOLUTION,
    )


def test_sphere_shadow_on_the_floor_matches_geometry(sphere_fine):
    r, elevation = 0.1, 45.0
    light = scenes.sun_light(azimuth_deg=0.0, elevation_deg=elevation, sharpness=2000.0)
    scene = reference.Scene.from_asset(sphere_fine)
    xs = np.linspace(-0.35, 0.35, 281)
    line = np.stack([xs, np.zeros_like(xs), np.zeros_like(xs)], axis=1)
    ratio = reference.floor_ratio_at(scene, line, light)
    assert ratio.shape == (len(line), 3)
    np.testing.assert_allclose(ratio, ratio[:, :1].repeat(3, 1), atol=1e-6)  # white light
    ratio = ratio[:, 0]
    # reference: geometry — the sphere (centre (0, 0, r)) projected along the light direction
    # onto z = 0 is an ellipse centred at x = −r cot(e), semi-axes r / sin(e) along x, r along y
    e = np.radians(elevation)
    centre, half = -r / np.tan(e), r / np.sin(e)
    dark = ratio < 0.5
    edges = xs[np.flatnonzero(np.diff(dark.astype(int)))]
    assert len(edges) == 2
    np.testing.assert_allclose(edges, [centre - half, centre + half], atol=SHADOW_EDGE_TOL)
    inside = np.abs(xs - centre) < 0.7 * half
    outside = np.abs(xs - centre) > 1.3 * half
    assert ratio[inside].max() < 0.05 and ratio[outside].min() > 0.97
    # across: the shadow's half-width at its centre is r
    ys = np.linspace(-0.2, 0.2, 161)
    across = np.stack([np.full_like(ys, centre), ys, np.zeros_like(ys)], axis=1)
    dark = reference.floor_ratio_at(scene, across, light)[:, 0] < 0.5
    edges = ys[np.flatnonzero(np.diff(dark.astype(int)))]
    np.testing.assert_allclose(edges, [-r, r], atol=SHADOW_EDGE_TOL)


def test_rendered_floor_ratio_and_coverage(sphere):
    r = 0.1
    light = scenes.sun_light(azimuth_deg=0.0, elevation_deg=45.0, sharpness=2000.0)
    cam = Camera.orbit(-90.0, 50.0, 1.0, target=(0.0, 0.0, r), width=64, height=48, fov_deg=40)
    out = reference.render(sphere, light, _lambert(0.5), cam, samples=3)
    # the shadow centre (−r cot 45°, 0, 0) projects into the dark floor; a far corner is lit
    u, v = np.round(cam.project(np.array([[-r, 0.0, 0.0], [0.3, 0.3, 0.0]]))).astype(int).T
    assert out["alpha"][v[0], u[0]] == 0 and out["floor_ratio"][v[0], u[0]].max() < 0.1
    assert out["floor_ratio"][v[1], u[1]].min() > 0.99
    # reference: the silhouette of a sphere at distance D seen head-on is a circle of angular
    # radius asin(r/D): f · tan(asin(r/D)) pixels
    radius_px = cam.K[0, 0] * np.tan(np.arcsin(r / 1.0))
    np.testing.assert_allclose(out["alpha"].sum(), np.pi * radius_px**2, rtol=COVERAGE_REL_TOL)
    edge = (out["alpha"] > 0) & (out["alpha"] < 1)
    assert edge.sum() > 10  # supersampling gives fractional coverage on the silhouette
    np.testing.assert_array_less(out["color"].max(axis=-1), out["alpha"] + 1e-6)  # premultiplied


def test_prt_against_ground_truth(sphere):
    from prtar.materials.material import BlinnPhong

    # An SG world (environment = L*, Γ_L exact), so the difference is the visibility model
    lobes = SGArray(
        [[0.5, 0.3, 0.81], [0.0, 0.0, 1.0]], [20.0, 2.0], [[6.0, 5.5, 5.0], [0.3, 0.35, 0.4]]
    )
    light = scenes.sg_world(lobes)
    material = BlinnPhong(kd=0.7, ks=0.2, exponent=20.0)
    cam = Camera.orbit(30.0, 30.0, 0.8, target=(0.0, 0.0, 0.08), width=36, height=36, fov_deg=35)
    truth = ground_truth.render(sphere, light, material, cam, quadrature=(48, 96))
    on_object = truth["alpha"] > 0
    # Bounds (dB) 2–3 dB under the values measured when this test was written (diffuse 32.1,
    # specular 31.7, colour 36.0, floor 34.3; the quadrature is converged: 48×96 and 96×192
    # agree to 88 dB). The bunny under real HDRIs is in docs/accuracy.md.
    bounds = {"diffuse": 29.0, "specular": 29.0, "color": 33.0}
    prt = reference.render(sphere, light, material, cam, terms=True, cosine="accurate")
    np.testing.assert_array_equal(prt["alpha"], truth["alpha"])  # the same primary rays
    for term, bound in bounds.items():
        psnr, _ = ground_truth.psnr(prt[term], truth[term], on_object)
        assert psnr > bound, f"{term}: PSNR {psnr:.1f} dB"
    psnr, max_error = ground_truth.psnr(prt["floor_ratio"], truth["floor_ratio"], ~on_object)
    assert psnr > 31.0 and max_error < 0.2, (psnr, max_error)
    # the default cosine treatment is the better one here (sg: 28.4 dB diffuse)
    sg = reference.render(sphere, light, material, cam, terms=True, cosine="sg")
    assert (
        ground_truth.psnr(sg["diffuse"], truth["diffuse"], on_object)[0]
        < ground_truth.psnr(prt["diffuse"], truth["diffuse"], on_object)[0]
    )


def test_render_options(plate):
    cam = Camera.orbit(0.0, 60.0, 1.2, width=8, height=6)
    with pytest.raises(ValueError, match="samples"):
        reference.render(plate, scenes.constant_light(), _lambert(0.5), cam, samples=0)
    with pytest.raises(PrtarError, match="cosine must be one of sg, accurate"):  # as GL's
        reference.render(plate, scenes.constant_light(), _lambert(0.5), cam, cosine="x")
    calls = []
    out = reference.render(
        plate, scenes.constant_light(), _lambert(0.5), cam, progress=lambda d, t: calls.append(d)
    )
    assert calls[-1] == 48
    assert {k: v.dtype for k, v in out.items()} == {
        "color": np.float32,
        "alpha": np.float32,
        "floor_ratio": np.float32,
    }
    assert out["color"].shape == (6, 8, 3) and out["alpha"].shape == (6, 8)
    assert shading.DEFAULT_COSINE in shading.COSINE_MODES


def test_placing_the_asset_equals_moving_camera_and_light(sphere):
    import copy

    from prtar.materials.material import BlinnPhong

    # an asset turned 90° about +Z and moved, against the same scene seen from its own frame
    c, s = 0.0, 1.0
    local_to_world = np.array(
        [[c, -s, 0.0, 0.05], [s, c, 0.0, 0.02], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    )
    placed = copy.copy(sphere)
    placed.local_to_world = local_to_world
    lobes = SGArray([[0.6, 0.0, 0.8], [0.0, 0.0, 1.0]], [300.0, 2.0], [[40.0] * 3, [0.3] * 3])
    material = BlinnPhong(kd=0.6, ks=0.3, exponent=30.0)
    cam = Camera.orbit(10.0, 35.0, 0.9, target=(0.05, 0.02, 0.1), width=40, height=30)
    world = reference.render(placed, scenes.sg_world(lobes), material, cam, terms=True)
    local_cam = Camera(cam.K, cam.world_to_camera @ local_to_world, cam.width, cam.height)
    local_light = scenes.sg_world(lobes.rotated(local_to_world[:3, :3].T))
    local = reference.render(sphere, local_light, material, local_cam, terms=True)
    for key in ("color", "alpha", "floor_ratio"):
        np.testing.assert_allclose(world[key], local[key], atol=2e-3, err_msg=key)
    # the shadow is in the picture (under the lamp the broad sky still lights ~20 %)
    assert world["floor_ratio"].min() < 0.3


def test_normal_map_tilts_the_shading_normal(plate):
    import copy

    from prtar.materials.material import MetallicRoughness

    # a plate with uvs (u along +x, v along −y: tangent +x, bitangent +y) and a uniform
    # tangent-space normal map tilted by 30° toward +x: it must shade like a plate whose
    # normals are tilted so, lit by one lobe from the +x side
    textured = copy.copy(plate)
    xy = np.asarray(plate.vertices)[:, :2]
    textured.uvs = np.stack([xy[:, 0] + 0.5, 0.5 - xy[:, 1]], axis=1).astype(np.float32)
    tilt = np.radians(30.0)
    texel = (np.array([np.sin(tilt), 0.0, np.cos(tilt)]) * 0.5 + 0.5) * 255
    normal_map = np.broadcast_to(np.round(texel).astype(np.uint8), (4, 4, 3)).copy()
    lobes = SGArray([[0.6, 0.0, 0.8]], [10.0], [[2.0, 2.0, 2.0]])
    light = scenes.sg_world(lobes)
    cam = Camera.orbit(0.0, 70.0, 1.0, width=24, height=18)
    flat = MetallicRoughness(base_color=0.8, metallic=0.0, roughness=1.0)
    mapped = MetallicRoughness(
        base_color=0.8, metallic=0.0, roughness=1.0, normal_texture=normal_map
    )
    out = reference.render(textured, light, mapped, cam, terms=True)
    covered = out["alpha"] == 1
    scene = reference.Scene.from_asset(textured)
    # reference: the same SSDF (tangent plane z = 0) with the tilted normal put in directly
    texel_normal = (np.round(texel) / 255 - 0.5) * 2
    n = texel_normal / np.linalg.norm(texel_normal)
    expected = (
        0.8
        / np.pi
        * shading.diffuse_transfer(n[None], scene.ssdf, scene.coefficients[:1], lobes)[0]
    )
    np.testing.assert_allclose(
        out["diffuse"][covered], np.broadcast_to(expected, (covered.sum(), 3)), rtol=1e-3
    )
    plain = reference.render(textured, light, flat, cam, terms=True)
    assert out["diffuse"][covered].mean() > 1.05 * plain["diffuse"][covered].mean()


#: Floor ratio against the brute-force ground truth on points between the receivers: the
#: bilinear interpolation between receivers and the R = 32 direction grid against a 64 × 128
#: quadrature, 400 points around a sphere under sunset (measured MAE 6.2e-4, max 6.8e-3)
FLOOR_RATIO_MAE_TOL = 2e-3


def test_floor_ratio_against_brute_force(sphere_fine):
    # reference: prtar.render.ground_truth.floor_ratio_points — Embree rays from each point
    # over a 64 × 128 quadrature of the map, per colour channel, no grid and no interpolation
    from prtar import data
    from prtar.lighting import from_environment, read_environment
    from prtar.render import ground_truth
    from prtar.visibility.raycast import Occluder

    light = from_environment(read_environment(data.path("sunset.exr")), working_height=64)
    scene = reference.Scene.from_asset(sphere_fine)
    rng = np.random.default_rng(5)
    radius = rng.uniform(0.1, 0.5, 400)
    angle = rng.uniform(0, 2 * np.pi, 400)
    points = np.stack([radius * np.cos(angle), radius * np.sin(angle), 0 * radius], axis=1)
    got = reference.floor_ratio_at(scene, points, light)
    dirs, weights, radiance = ground_truth.environment_quadrature(light.environment, 64, 128)
    occluder = Occluder(sphere_fine.vertices, sphere_fine.faces)
    want = ground_truth.floor_ratio_points(occluder, points, dirs, weights, radiance)
    assert want.min() < 0.5, "the points must include the shadow"
    assert np.abs(got - want).mean() < FLOOR_RATIO_MAE_TOL


#: specular AA's normal derivatives on the icosphere (level 3) against the exact sphere's:
#: median relative error of |∂n/∂x|² + |∂n/∂y|² over hit pixels (facet-linear normals; measured
#: in the test's own output when it fails).
NORMAL_DERIVATIVE_REL_TOL = 0.15


def test_plane_barycentric_is_embree_inside_triangles(sphere):
    from prtar.render import raster

    scene = reference.Scene.from_asset(sphere)
    camera = Camera.orbit(20, 30, 0.6, target=(0, 0, 0.1), width=32, height=24)
    origins, directions = camera.pixel_rays()
    hits = scene.intersector.intersect(origins, directions)
    sel = hits.hit
    assert sel.sum() > 50
    # reference: Embree's own barycentrics of the hits
    bary = raster.plane_barycentric(
        scene.vertices, scene.faces, hits.triangle[sel], origins[sel], directions[sel]
    )
    np.testing.assert_allclose(bary, hits.barycentric[sel], atol=1e-4)


def test_normal_derivatives_match_the_exact_sphere(sphere):
    scene = reference.Scene.from_asset(sphere)
    centre, radius = np.array([0.0, 0.0, 0.1]), 0.1
    camera = Camera.orbit(20, 30, 0.6, target=centre, width=64, height=48)
    pixels = reference.sample_pixels(64, 48, 1)[0]
    origins, directions = camera.pixel_rays(pixels)
    hits = scene.intersector.intersect(origins, directions)
    dx, dy = reference.normal_derivatives(scene, hits, camera, pixels, 1.0)
    got = np.sum(dx**2, axis=1) + np.sum(dy**2, axis=1)

    # reference: the exact sphere, rays at ±½ pixel met analytically, n = (p − c) / R
    def exact_normal(offset):
        o, d = camera.pixel_rays(pixels[hits.hit] + offset)
        oc = o - centre
        bq = np.einsum("mc,mc->m", oc, d)
        t = -bq - np.sqrt(np.maximum(bq**2 - np.einsum("mc,mc->m", oc, oc) + radius**2, 0))
        return (o + t[:, None] * d - centre) / radius

    ex = exact_normal(np.array([0.5, 0])) - exact_normal(np.array([-0.5, 0]))
    ey = exact_normal(np.array([0, 0.5])) - exact_normal(np.array([0, -0.5]))
    want = np.sum(ex**2, axis=1) + np.sum(ey**2, axis=1)
    # away from the rim, where both blow up
    front = np.abs(np.einsum("mc,mc->m", -directions[hits.hit], exact_normal(np.zeros(2)))) > 0.5
    rel = np.abs(got - want)[front] / want[front]
    assert front.sum() > 200
    assert np.median(rel) < NORMAL_DERIVATIVE_REL_TOL, np.median(rel)


def test_specular_aa_option_moves_one_sample_towards_supersampling(sphere):
    from prtar.materials.material import BlinnPhong

    light = scenes.sun_light(azimuth_deg=20.0, elevation_deg=40.0)
    material = BlinnPhong(kd=0.1, ks=0.9, exponent=2000.0)
    camera = Camera.orbit(20, 30, 0.6, target=(0, 0, 0.1), width=48, height=36)
    plain = reference.render(sphere, light, material, camera)
    wide = reference.render(sphere, light, material, camera, specular_aa=True)
    # reference: 4 × 4 supersampling without the widening
    ref = reference.render(sphere, light, material, camera, samples=4)
    on = (plain["alpha"] == 1) & (ref["alpha"] == 1)
    error = {
        k: np.linalg.norm((v["color"] - ref["color"])[on])
        for k, v in [("plain", plain), ("wide", wide)]
    }
    # measured: 0.56 of the plain error
    assert error["wide"] < 0.7 * error["plain"], error


def test_hybrid_against_ground_truth(sphere):
    from prtar import data
    from prtar.lighting import Light, envmap, from_environment
    from prtar.lighting.light import residual_sh

    # A real sky with deliberately few lobes (2), so much of the light is left to the residual
    env = envmap.resample_equirect(envmap.read_environment(data.path("sunset.exr")), 64)
    light = from_environment(env, lobes=2)
    material = _lambert(0.8)
    cam = Camera.orbit(30.0, 30.0, 0.8, target=(0.0, 0.0, 0.08), width=36, height=36, fov_deg=35)
    # reference: brute-force quadrature (ray-cast visibility, the map itself, 32 × 64)
    truth = ground_truth.render(sphere, light, material, cam, quadrature=(32, 64))
    on_object = truth["alpha"] > 0

    def psnr(light_, **kw):
        out = reference.render(sphere, light_, material, cam, terms=True, **kw)
        return ground_truth.psnr(out["diffuse"], truth["diffuse"], on_object)[0]

    hybrid = psnr(light)
    lobes_only = psnr(light, hybrid=False)
    # no lobes at all: the hybrid term alone is order-3 SH PRT (interpolated transfer vectors)
    empty = SGArray(np.zeros((0, 3)), np.zeros(0), np.zeros((0, 3)))
    sh_only = Light(
        empty, light.prefiltered_levels, environment=env, residual_sh=residual_sh(env, empty)
    )
    sh_prt = psnr(sh_only)
    # measured when written: hybrid 30.6 dB, lobes only 29.0, SH PRT 22.7
    assert hybrid > HYBRID_PSNR_DB
    assert hybrid > lobes_only + HYBRID_GAIN_DB
    assert hybrid > sh_prt + HYBRID_GAIN_DB


def test_silhouette_pixels_keep_the_floors_own_ratio():
    # 4 samples per pixel: pixel 0 half on the object (ratio_sum counts its object samples as
    # 1) over floor samples of ratio 0.2; pixel 1 all floor at 0.5; pixel 2 all object. The
    # composite's (1 − α) · ratio · background needs the floor samples' own mean there
    # (0.2), as a path tracer's pixel holds it: α · object + (1 − α) · 0.2 · background.
    from prtar.render.reference import resolve

    coverage = np.array([2.0, 0.0, 4.0])
    ratio_sum = np.array([[2 + 2 * 0.2] * 3, [4 * 0.5] * 3, [4.0] * 3])
    out = resolve({"color": np.zeros((3, 3))}, coverage, ratio_sum, 4.0, 3, 1)
    np.testing.assert_allclose(out["floor_ratio"][0], [[0.2] * 3, [0.5] * 3, [1.0] * 3])
    np.testing.assert_allclose(out["alpha"][0], [0.5, 0.0, 1.0])
