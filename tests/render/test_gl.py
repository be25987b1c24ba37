"""The OpenGL renderer against the numpy reference renderer (the definition) on the same scene.

Scenes are built by the real offline pipeline (``tests/render/scenes.py``: Embree, exact SSDF,
PCA); the light is a ``prtar.lighting.Light`` with the real prefiltered levels of a sample
HDRI. Both renderers get the same asset, light, material and camera; we compare pixels
covered by the object in both (colour) and floor pixels (shadow ratio). Headless EGL works on
this machine and in CI (Mesa llvmpipe), so these tests run; they skip, with the reason, only
where no GL context can be made.
"""

import functools

import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.render import reference
from prtar.render.camera import Camera
from prtar.render.gl import layout

#: Per-pixel GL vs reference, covered pixels: mean abs error / mean colour. Sources of
#: difference: float32 vs float64 arithmetic, GPU bilinear weights quantised to 8 bits (the
#: f_h / cosine tables and the cube maps), and GL's implementation-defined cube-corner texels.
#: Measured ≤ 1.1e-4 on this scene over 7 materials × 2 cosine modes
#: (benchmarks/accuracy_gl.py, docs/accuracy.md).
REL_MEAN_TOL = 1e-3
#: ... and the largest single-pixel difference / mean colour (a few seam/corner pixels;
#: measured ≤ 9.6e-3).
REL_MAX_TOL = 0.03
#: Covered pixels (alpha = 1 in both) whose coverage disagrees: rasteriser tie-breaking on
#: edges vs Embree's watertight ray test; share of all covered pixels.
ALPHA_MISMATCH_TOL = 0.01
#: Floor ratio evaluated per pixel (floor_map=0): max abs difference (measured ~1e-5).
FLOOR_EXACT_TOL = 1e-3
#: Floor ratio from the per-light ratio map (floor_map=8): bilinear of the ratio instead of
#: the ratio of bilinear coefficients; mean / max abs difference over floor pixels, the max
#: on the sun's sharp shadow edge (measured 1e-4 / 0.037; at floor_map=4: 3e-4 / 0.11).
FLOOR_MAP_MEAN_TOL = 1e-3
FLOOR_MAP_MAX_TOL = 0.06
#: diffuse="vertex" (R_d interpolated from vertices): mean abs error / mean colour
#: (measured ≤ 3.1e-3).
VERTEX_REL_MEAN_TOL = 0.01
#: MSAA (one shading per pixel) vs the reference's mean of 2 × 2 sub-pixel shadings, on
#: pixels fully covered in both: mean abs error / mean colour.
MSAA_INSIDE_REL_TOL = 0.02
#: MSAA 4× vs the reference's 2×2 supersampling: mean coverage over the image (relative).
COVERAGE_REL_TOL = 0.02

SIZE = (96, 72)


def _context_or_skip():
    from prtar.render.gl import create_context

    try:
        return create_context()
    except PrtarError as exc:
        pytest.skip(f"no OpenGL context: {exc}")


@pytest.fixture(scope="module")
def ctx():
    ctx = _context_or_skip()
    yield ctx
    ctx.release()


@pytest.fixture(scope="module")
def scene():
    return _scene()


@functools.cache
def _scene():
    """Two spheres on the floor (the small one shadows the big one and the floor), with uvs;
    cached so that every test module of the session shares one precompute."""
    import trimesh

    from prtar.materials.uv import spherical_uv
    from prtar.visibility import Mesh, precompute

    big = trimesh.creation.icosphere(subdivisions=3, radius=0.1)
    small = trimesh.creation.icosphere(subdivisions=2, radius=0.05)
    vertices = np.vstack(
        [np.asarray(big.vertices) + [0, 0, 0.1], np.asarray(small.vertices) + [0.13, 0.06, 0.05]]
    )
    normals = np.vstack([np.asarray(big.vertices) / 0.1, np.asarray(small.vertices) / 0.05])
    faces = np.vstack([big.faces, np.asarray(small.faces) + len(big.vertices)])
    uvs = spherical_uv(vertices)
    mesh = Mesh(vertices, faces.astype(np.int64), normals, uvs)
    asset = precompute(mesh, resolution=16, floor_extent=2.5, floor_resolution=24, progress=False)
    return asset


@pytest.fixture(scope="module")
def light():
    return _light()


@functools.cache
def _light():
    """The city HDRI (downsampled) prefiltered by the real ``prtar.lighting.prefilter`` for the
    specular term, and a fixed SG mixture (a sun, a sky, a warm bounce) for the diffuse one —
    chosen, not fitted (the L-BFGS-B fit costs seconds here, and GL vs reference needs the
    same light in both, not a faithful one); with the SH residual of the map beyond those
    lobes, so the hybrid diffuse term is compared too."""
    from prtar import data
    from prtar.lighting import Light, envmap, prefilter
    from prtar.lighting.light import residual_sh
    from prtar.sg import SGArray

    env = envmap.downsample_equirect(envmap.read_environment(data.path("city.exr")), 4)
    axes = np.array([[0.4, 0.3, 0.87], [0.0, 0.0, 1.0], [-0.6, 0.2, 0.3], [0.1, -0.9, 0.4]])
    lobes = SGArray(
        axes / np.linalg.norm(axes, axis=1, keepdims=True),
        [400.0, 2.0, 6.0, 30.0],
        [[60.0, 55.0, 45.0], [0.5, 0.6, 0.8], [0.3, 0.2, 0.1], [2.0, 2.0, 2.2]],
    )
    return Light(
        lobes, prefilter.prefilter(env), environment=env, residual_sh=residual_sh(env, lobes)
    )


@pytest.fixture(scope="module")
def camera(scene):
    lo, hi = scene.vertices.min(axis=0), scene.vertices.max(axis=0)
    return Camera.orbit(35, 30, 0.7, target=(lo + hi) / 2, width=SIZE[0], height=SIZE[1])


@functools.cache
def _materials():
    from prtar.materials.samples import one_of_each

    return one_of_each(32)


def _render_gl(ctx, scene, light, material, camera, **kw):
    from prtar.render.gl import GLRenderer

    renderer = GLRenderer(
        scene, light, material, camera.width, camera.height, ctx=ctx, **{"samples": 0, **kw}
    )
    try:
        return renderer.render(camera)
    finally:
        renderer.release()


def _colour_errors(ref, gl):
    both = (ref["alpha"] == 1) & (gl["alpha"] == 1)
    assert both.sum() > 500, "the object must cover a good part of the image"
    diff = np.abs(ref["color"] - gl["color"])[both]
    mean = float(ref["color"][both].mean())
    assert mean > 1e-3
    return both, diff.mean() / mean, diff.max() / mean


@pytest.mark.gl
@pytest.mark.parametrize(
    "model",
    ["blinn-phong", "svbrdf", "cook-torrance", "ggx", "ward", "ashikhmin-shirley", "lafortune"],
)
def test_matches_reference_per_pixel(ctx, scene, light, camera, model):
    material = _materials()[model]
    # reference: prtar.render.reference (numpy, Embree primary rays, one sample per pixel)
    ref = reference.render(scene, light, material, camera, samples=1)
    gl = _render_gl(ctx, scene, light, material, camera, floor_map=0)
    both, rel_mean, rel_max = _colour_errors(ref, gl)
    assert rel_mean < REL_MEAN_TOL, (model, rel_mean)
    assert rel_max < REL_MAX_TOL, (model, rel_max)
    covered = (ref["alpha"] == 1) | (gl["alpha"] == 1)
    assert (ref["alpha"] != gl["alpha"])[covered].mean() < ALPHA_MISMATCH_TOL
    floor = (ref["alpha"] == 0) & (gl["alpha"] == 0)
    assert np.abs(ref["floor_ratio"] - gl["floor_ratio"])[floor].max() < FLOOR_EXACT_TOL
    assert ref["floor_ratio"][floor].min() < 0.8, "the scene must cast a floor shadow"


@pytest.mark.gl
@pytest.mark.parametrize("cosine", ["sg", "accurate"])
def test_matches_reference_both_cosine_modes(ctx, scene, light, camera, cosine):
    material = _materials()["ggx"]
    ref = reference.render(scene, light, material, camera, samples=1, cosine=cosine)
    gl = _render_gl(ctx, scene, light, material, camera, cosine=cosine)
    _, rel_mean, rel_max = _colour_errors(ref, gl)
    assert rel_mean < REL_MEAN_TOL and rel_max < REL_MAX_TOL, (cosine, rel_mean, rel_max)


@pytest.mark.gl
def test_fast_paths_stay_close(ctx, scene, light, camera):
    """floor_map (ratio map per light) and diffuse="vertex" against the per-pixel reference."""
    material = _materials()["blinn-phong"]
    ref = reference.render(scene, light, material, camera, samples=1)
    gl = _render_gl(ctx, scene, light, material, camera, floor_map=8, diffuse="vertex")
    _, rel_mean, _ = _colour_errors(ref, gl)
    assert rel_mean < VERTEX_REL_MEAN_TOL
    floor = (ref["alpha"] == 0) & (gl["alpha"] == 0)
    diff = np.abs(ref["floor_ratio"] - gl["floor_ratio"])[floor]
    assert diff.mean() < FLOOR_MAP_MEAN_TOL and diff.max() < FLOOR_MAP_MAX_TOL


@pytest.mark.gl
@pytest.mark.parametrize("antialias", ["msaa", "coverage"])
def test_antialiasing(ctx, scene, light, camera, antialias):
    material = _materials()["blinn-phong"]
    # reference: 2 × 2 regular supersampling (4 samples, as 4× MSAA; positions differ)
    ref = reference.render(scene, light, material, camera, samples=2)
    gl = _render_gl(ctx, scene, light, material, camera, samples=4, antialias=antialias)
    edge = (gl["alpha"] > 0) & (gl["alpha"] < 1)
    assert edge.sum() > 20, "MSAA must give fractional coverage on edges"
    assert abs(gl["alpha"].mean() / ref["alpha"].mean() - 1) < COVERAGE_REL_TOL
    # colour is premultiplied: wherever alpha is 0 it is black
    assert np.all(gl["color"][gl["alpha"] == 0] == 0)
    # edge pixels carry the object's colour × coverage (no dark fringe, no halo): the image's
    # total premultiplied colour matches the supersampled reference's
    assert abs(gl["color"].sum() / ref["color"].sum() - 1) < COVERAGE_REL_TOL
    floor_edge = np.abs(gl["floor_ratio"] - ref["floor_ratio"])
    assert floor_edge.mean() < FLOOR_MAP_MEAN_TOL * 5
    inside = (gl["alpha"] == 1) & (ref["alpha"] == 1)
    diff = np.abs(gl["color"] - ref["color"])[inside].mean() / ref["color"][inside].mean()
    # inside, the reference averages 4 sub-pixel shadings, MSAA shades once per pixel
    assert diff < MSAA_INSIDE_REL_TOL


@pytest.mark.gl
def test_update_light_equals_rebuild(ctx, scene, light, camera):
    from prtar.render.gl import GLRenderer
    from prtar.sg import SGArray

    material = _materials()["ggx"]
    from prtar.lighting import Light

    other = Light(
        SGArray(light.lobes.axes * [-1, 1, 1], light.lobes.sharpness, light.lobes.amplitude),
        [level[::-1].copy() for level in light.prefiltered_levels],
        environment=light.environment[:, ::-1].copy(),
    )
    renderer = GLRenderer(scene, light, material, *SIZE, samples=0, ctx=ctx)
    first = renderer.render(camera)
    renderer.update_light(other)
    updated = renderer.render(camera)
    renderer.release()
    rebuilt = _render_gl(ctx, scene, other, material, camera)
    assert np.abs(updated["color"] - first["color"]).max() > 1e-3, "the light must matter"
    np.testing.assert_allclose(updated["color"], rebuilt["color"], atol=1e-6)
    np.testing.assert_allclose(updated["floor_ratio"], rebuilt["floor_ratio"], atol=1e-6)


@pytest.mark.gl
def test_bad_input(ctx, scene, light, camera):
    from prtar.materials import Material
    from prtar.render.gl import GLRenderer

    with pytest.raises(PrtarError, match="does not shade"):
        GLRenderer(scene, light, Material(), *SIZE, ctx=ctx)
    renderer = GLRenderer(scene, light, _materials()["ggx"], *SIZE, samples=0, ctx=ctx)
    with pytest.raises(PrtarError, match="camera is"):
        renderer.render(Camera(camera.K, camera.world_to_camera, SIZE[0] + 1, SIZE[1]))
    renderer.release()
    with pytest.raises(PrtarError, match="diffuse"):
        GLRenderer(scene, light, _materials()["ggx"], *SIZE, ctx=ctx, diffuse="corner")


@pytest.mark.gl
def test_textured_material_without_uvs_is_refused_like_the_reference(ctx, scene, light):
    import dataclasses

    from prtar.materials.samples import sample_svbrdf
    from prtar.render.gl import GLRenderer

    bare = dataclasses.replace(scene, uvs=None)  # the same mesh without texture coordinates
    with pytest.raises(PrtarError, match="needs texture coordinates"):
        GLRenderer(bare, light, sample_svbrdf(16), *SIZE, samples=0, ctx=ctx)


@pytest.mark.gl
def test_auto_diffuse_follows_the_rasteriser(ctx, scene, light):
    from prtar.render.gl import GLRenderer

    renderer = GLRenderer(
        scene, light, _materials()["ggx"], *SIZE, samples=0, ctx=ctx, diffuse="auto"
    )
    try:
        assert renderer.diffuse == ("vertex" if renderer.software else "pixel")
    finally:
        renderer.release()


# ---- layout (no GL needed) -----------------------------------------------------------------


def test_pack_rgba_groups_of_four():
    channels = np.arange(6 * 5, dtype=float).reshape(6, 5)
    packed = layout.pack_rgba(channels)
    assert packed.shape == (2, 5, 4)
    np.testing.assert_array_equal(packed[0].T, channels[:4])
    np.testing.assert_array_equal(packed[1, :, :2].T, channels[4:])
    assert np.all(packed[1, :, 2:] == 0)


def test_cube_maps_follow_the_grid_layout():
    from prtar.sg import grids

    r = 3
    dirs = grids.cube_directions(r).reshape(-1, 3)
    maps = layout.cube_maps(dirs.T, r)  # channels x, y, z
    assert maps.shape == (1, 6, r, r, 4)
    np.testing.assert_allclose(maps[0, ..., :3], grids.cube_directions(r), atol=1e-7)
    with pytest.raises(ValueError, match="values must be"):
        layout.cube_maps(np.zeros((2, 10)), r)


def test_clip_matrix_matches_camera(camera):
    """layout.opencv_to_clip and Camera.gl_projection · gl_view are the same map, and a world
    point lands at window x = u + ½, y = v + ½ (reference: Camera.project)."""
    near, far = 0.05, 5.0
    clip = layout.opencv_to_clip(
        camera.K, camera.world_to_camera, camera.width, camera.height, near, far
    )
    point = np.array([[0.02, -0.03, 0.12]])
    h = clip @ np.append(point[0], 1.0)
    ndc = h[:3] / h[3]
    window = (ndc[:2] + 1) / 2 * [camera.width, camera.height]
    np.testing.assert_allclose(window, camera.project(point)[0] + 0.5, atol=1e-9)
    g = camera.gl_projection(near, far) @ camera.gl_view() @ np.append(point[0], 1.0)
    np.testing.assert_allclose(g[:3] / g[3], ndc, atol=1e-9)


def test_floor_frame():
    from prtar.visibility import floor_grid

    points, shape = floor_grid(np.array([[-1.0, -0.5, 0], [1.0, 0.5, 1.0]]), 2.0, 8)
    frame = layout.floor_frame(points, shape)
    gy, gx = shape
    grid = points.reshape(gy, gx, 3)
    np.testing.assert_allclose(frame["origin"], grid[0, 0, :2])
    np.testing.assert_allclose(frame["origin"] + frame["step"] * [gx - 1, gy - 1], grid[-1, -1, :2])


def test_level_layers_hold_the_padded_levels():
    from prtar.lighting.prefilter import pad_levels

    rng = np.random.default_rng(3)
    levels = [rng.random((6, r, r, 3)).astype(np.float32) for r in (4, 2, 3)]
    sharpness = np.array([100.0, 5.0, 20.0])
    stack, order, resolution = layout.level_layers(levels, sharpness)
    np.testing.assert_array_equal(order, [1, 2, 0])  # ascending sharpness
    np.testing.assert_array_equal(resolution, [2, 3, 4])
    assert stack.shape == (18, 6, 6, 4)
    for i, index in enumerate(order):
        padded = pad_levels([levels[index]])[0]
        n = padded.shape[1]
        np.testing.assert_array_equal(stack[6 * i : 6 * i + 6, :n, :n, :3], padded)


@pytest.mark.gl
def test_lobe_budget_matches_the_limited_light(ctx, scene, light, camera):
    material = _materials()["blinn-phong"]
    budget = len(light.lobes) - 2
    # reference: the numpy renderer under the light cut to the same budget
    ref = reference.render(scene, light.limited(budget), material, camera, samples=1)
    gl = _render_gl(ctx, scene, light, material, camera, floor_map=0, max_lobes=budget)
    _, rel_mean, rel_max = _colour_errors(ref, gl)
    assert rel_mean < REL_MEAN_TOL and rel_max < REL_MAX_TOL
    full = _render_gl(ctx, scene, light, material, camera, floor_map=0)
    assert np.abs(full["color"] - gl["color"]).max() > 1e-3, "the budget must change the image"


@pytest.mark.gl
def test_largest_k_fits_the_vertex_inputs(ctx, light, camera):
    # K = 48 takes 12 vec4 inputs; with position, normal, uv and the per-vertex transfer that
    # is the 16 GL 3.3 guarantees (the hybrid term shares the transfer attribute)
    import dataclasses

    scene = _scene()
    k = 48
    rng = np.random.default_rng(3)
    basis = np.zeros((k, scene.ssdf_basis.shape[1]), np.float32)
    basis[: scene.components] = scene.ssdf_basis
    coefficients = np.zeros((len(scene.vertices), k), np.float32)
    coefficients[:, : scene.components] = scene.coefficients
    coefficients[:, scene.components :] = rng.normal(
        size=(len(scene.vertices), k - scene.components)
    )
    wide = dataclasses.replace(scene, ssdf_basis=basis, coefficients=coefficients)
    material = _materials()["blinn-phong"]
    # reference: the same asset (zero extra basis functions: the same SSDFs) in numpy
    ref = reference.render(wide, light, material, camera, samples=1)
    gl = _render_gl(ctx, wide, light, material, camera, floor_map=0)
    _, rel_mean, rel_max = _colour_errors(ref, gl)
    assert rel_mean < REL_MEAN_TOL and rel_max < REL_MAX_TOL


@pytest.mark.gl
def test_component_budget_matches_the_truncated_asset(ctx, scene, light, camera):
    material = _materials()["blinn-phong"]
    k = max(scene.components // 2, 1)
    # reference: the numpy renderer on the asset cut to its first k components
    ref = reference.render(
        reference.truncated_components(scene, k), light, material, camera, samples=1
    )
    gl = _render_gl(ctx, scene, light, material, camera, floor_map=0, max_components=k)
    _, rel_mean, rel_max = _colour_errors(ref, gl)
    assert rel_mean < REL_MEAN_TOL and rel_max < REL_MAX_TOL
    full = _render_gl(ctx, scene, light, material, camera, floor_map=0)
    assert np.abs(full["color"] - gl["color"]).max() > 1e-3, "the budget must change the image"
