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
#: Floor ratio: the same receiver grid interpolated by the texture unit (8-bit sub-texel
#: weights) instead of float64: max abs difference over floor pixels.
FLOOR_EXACT_TOL = 1e-2
#: ... and its mean (what the 8-bit weights leave on the sharp shadow edges).
FLOOR_MEAN_TOL = 1e-3
#: Floor ratio at silhouette pixels over the shadow, GL (one floor sample at the pixel centre,
#: behind the object too) vs the 2 × 2 reference's mean over its samples off the object: mean
#: and mean |·| measured 0.010 / 0.011 (0.30 when the floor was depth-tested, object samples 1).
SILHOUETTE_RATIO_TOL = 0.05
#: diffuse="vertex" (R_d interpolated from vertices): mean abs error / mean colour
#: (measured ≤ 3.1e-3).
VERTEX_REL_MEAN_TOL = 0.01
#: MSAA (one shading per pixel) vs the reference's mean of 2 × 2 sub-pixel shadings, on
#: pixels fully covered in both: mean abs error / mean colour.
MSAA_INSIDE_REL_TOL = 0.02
#: MSAA 4× vs the reference's 2×2 supersampling: mean coverage over the image (relative).
COVERAGE_REL_TOL = 0.02

#: Specular AA on both sides, one sample per pixel: mean / max abs error / mean colour. The
#: max is GL's dFdx/dFdy (differences across the 2 × 2 pixel quad) against the reference's
#: own quad differences of the same interpolant (measured with the taps: 4.5e-5–6.7e-5 /
#: 1.2e-3–9.4e-3 over 3 materials; specular_aa="full", GGX: 1.4e-4 / 4.6e-2, the closest to
#: the bound — each tap's own SSDF lookup moves with the derivative; "lobe", GGX: 4.8e-5 /
#: 5.8e-3).
AA_REL_MEAN_TOL = 1e-3
AA_REL_MAX_TOL = 0.05
#: GL's default 4-sample output against the 4 × 4 supersampled reference, the bumpy bunny
#: (R = 8) at 96 × 72 under studio, interior pixels (prtar.validate.metrics): relative RMS
#: (measured, Blinn-Phong n = 200, from azimuth 340° — the view that, with the studio map now
#: read as Blender does, faces its lamps as azimuth 200° did when it was read mirrored:
#: 0.55 % with the adaptive supersampling; without it 21.5 % with specular AA, 46.2 % with
#: neither, 28.9 % shading each of 4 samples) — a small, coarse case, see docs/accuracy.md for
#: the full-size figures.
SUPERSAMPLED_REL_RMS_TOL = 0.02
#: ... and without the refinement (specular AA alone)
SPECULAR_AA_REL_RMS_TOL = 0.25
#: The same for Lambert from azimuth 200° at 128 × 96 (legs and ears in front of the body):
#: relative RMS over interior pixels (measured 3.9 % with the resolve's occlusion edges and
#: no refinement, 5.9 % with the centre's shading for every sample; R = 8 is coarse: 1.0–1.5 %
#: at full size, docs/accuracy.md).
OCCLUSION_EDGE_REL_RMS_TOL = 0.05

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
    """Two spheres on the floor (``scenes.two_spheres``), with uvs; cached so that every test
    module of the session shares one precompute."""
    from prtar.materials.uv import spherical_uv
    from prtar.visibility import Mesh, precompute
    from tests.render.scenes import two_spheres

    vertices, faces, normals = two_spheres()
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


def _tolerances(renderer, material, **overrides) -> tuple[float, float | None]:
    """The named tolerances of what ``renderer`` (tests/render/conftest.py) draws ``material``
    with: (mean, max or None) abs error / mean colour."""
    from prtar.render import settings

    shading, sampling = renderer.settings_for(material, **overrides)
    if sampling.diffuse == settings.Diffuse.VERTEX:
        return VERTEX_REL_MEAN_TOL, None
    if shading.specular_aa != settings.SpecularAA.OFF:
        return AA_REL_MEAN_TOL, AA_REL_MAX_TOL
    return REL_MEAN_TOL, REL_MAX_TOL


def _assert_matches(renderer, ref, got, material, **overrides):
    """``got`` (``renderer``'s frame) against ``ref`` (``renderer.reference``): the numpy
    renderer is the reference, image for image; GL within the tolerances of its settings —
    colour on pixels covered in both, coverage, and the floor's shadow ratio."""
    if renderer.kind == "numpy":
        for key in ("color", "alpha", "floor_ratio"):
            np.testing.assert_array_equal(got[key], ref[key], err_msg=key)
        return
    mean_tol, max_tol = _tolerances(renderer, material, **overrides)
    both, rel_mean, rel_max = _colour_errors(ref, got)
    assert rel_mean < mean_tol, rel_mean
    assert max_tol is None or rel_max < max_tol, rel_max
    covered = (ref["alpha"] == 1) | (got["alpha"] == 1)
    assert (ref["alpha"] != got["alpha"])[covered].mean() < ALPHA_MISMATCH_TOL
    floor = (ref["alpha"] == 0) & (got["alpha"] == 0)
    assert got["floor_ratio"].shape == ref["floor_ratio"].shape == (*floor.shape, 3)
    diff = np.abs(ref["floor_ratio"] - got["floor_ratio"])[floor]
    assert diff.max() < FLOOR_EXACT_TOL and diff.mean() < FLOOR_MEAN_TOL
    assert ref["floor_ratio"][floor].min() < 0.8, "the scene must cast a floor shadow"


@pytest.mark.parametrize(
    "model",
    ["blinn-phong", "svbrdf", "cook-torrance", "ggx", "ward", "ashikhmin-shirley", "lafortune"],
)
def test_matches_reference_per_pixel(request, renderer, scene, light, camera, model):
    # each backend (numpy, GL) with each preset's shading (renderer, preset: conftest.py);
    # reference: prtar.render.reference (numpy, Embree primary rays, one sample per pixel)
    # with the same shading
    if (renderer.kind, renderer.preset.name, model) == ("gl", "web", "cook-torrance"):
        # the web preset's specular AA taps (shared lookups) on Cook-Torrance: one silhouette
        # pixel of the upper sphere beyond AA_REL_MAX_TOL (GL's dFdx/dFdy across a partly
        # covered quad against the reference's differences); the mean is within its bound
        request.applymarker(pytest.mark.xfail(strict=True, reason="one rim pixel > max tol"))
    material = _materials()[model]
    ref = renderer.reference(scene, light, material, camera)
    got = renderer.render(scene, light, material, camera)
    with renderer.images_on_failure(reference=ref, **{renderer.kind: got}):
        _assert_matches(renderer, ref, got, material)


def test_normal_map_matches_reference(request, renderer, scene, light, camera):
    # the GL object pass perturbs the normal like material.shading_normals (it once ignored
    # the map: only the numpy path used it); each backend and preset (conftest.py)
    from prtar.materials import MetallicRoughness
    from prtar.materials.samples import normal_mapped_ggx
    from prtar.render import settings

    flat = MetallicRoughness(base_color=(0.7, 0.6, 0.5), metallic=0.0, roughness=0.35)
    bumpy = normal_mapped_ggx()
    shading, _ = renderer.settings_for(bumpy, diffuse="pixel")
    if renderer.kind == "gl" and shading.specular_aa != settings.SpecularAA.OFF:
        # specular AA (the camera-rate and web presets) over a normal map: GL differences the
        # mapped normal (object.frag: dFdx/dFdy after perturb_normal), the reference the
        # interpolated one (reference.normal_derivatives), so the widening and the taps
        # differ all over the bumps, beyond AA_REL_MEAN_TOL
        request.applymarker(pytest.mark.xfail(strict=True, reason="specular AA x normal map"))
    # reference: prtar.render.reference with the same material (glTF tangents of
    # prtar.materials.texture.vertex_tangents, interpolated per pixel)
    ref = renderer.reference(scene, light, bumpy, camera, diffuse="pixel")
    got = renderer.render(scene, light, bumpy, camera, diffuse="pixel")
    # and the map matters: against the flat material the picture moves far beyond that
    plain = renderer.render(scene, light, flat, camera, diffuse="pixel")
    with renderer.images_on_failure(reference=ref, **{renderer.kind: got}, flat=plain):
        _assert_matches(renderer, ref, got, bumpy, diffuse="pixel")
        _, moved, _ = _colour_errors(got, plain)
        assert moved > 20 * REL_MEAN_TOL, moved


def test_the_lobes_own_axis_matches_the_reference_too(renderer, scene, light, camera):
    # visible_part=False (the light at each specular lobe's own axis, the thesis's form)
    # in each backend and preset (conftest.py); reference: prtar.render.reference with the
    # same switch
    material = _materials()["ggx"]
    ref = renderer.reference(scene, light, material, camera, visible_part=False)
    got = renderer.render(scene, light, material, camera, visible_part=False)
    # and the switch matters where lobes meet the SSDF's boundary (the spheres' contact)
    shifted = renderer.render(scene, light, material, camera, visible_part=True)
    with renderer.images_on_failure(reference=ref, **{renderer.kind: got}, shifted=shifted):
        _assert_matches(renderer, ref, got, material, visible_part=False)
        _, moved, _ = _colour_errors(got, shifted)
        assert moved > REL_MEAN_TOL, moved


@pytest.mark.parametrize("cosine", ["sg", "accurate"])
def test_matches_reference_both_cosine_modes(renderer, scene, light, camera, cosine):
    # each backend and preset (conftest.py) with the cosine mode over the preset's
    material = _materials()["ggx"]
    ref = renderer.reference(scene, light, material, camera, cosine=cosine)
    got = renderer.render(scene, light, material, camera, cosine=cosine)
    with renderer.images_on_failure(reference=ref, **{renderer.kind: got}):
        _assert_matches(renderer, ref, got, material, cosine=cosine)


def test_fast_paths_stay_close(renderer, scene, light, camera):
    """diffuse="vertex" against the per-pixel reference, in each backend and preset (the
    numpy renderer has no per-vertex diffuse: it is the reference there)."""
    material = _materials()["blinn-phong"]
    ref = renderer.reference(scene, light, material, camera)
    got = renderer.render(scene, light, material, camera, diffuse="vertex")
    with renderer.images_on_failure(reference=ref, **{renderer.kind: got}):
        _assert_matches(renderer, ref, got, material, diffuse="vertex")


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
    assert floor_edge.mean() < FLOOR_MEAN_TOL * 5
    # at the silhouette the ratio is the floor's own (the reference: the mean over the
    # samples off the object), not pulled toward 1 by the samples the object covers
    sil = (gl["alpha"] > 0) & (gl["alpha"] < 1) & (ref["alpha"] > 0) & (ref["alpha"] < 1)
    shadowed = sil & (ref["floor_ratio"].mean(-1) < 0.9)
    assert shadowed.sum() > 5, "the scene must have silhouette pixels over its shadow"
    diff = (gl["floor_ratio"] - ref["floor_ratio"])[shadowed]
    assert abs(diff.mean()) < SILHOUETTE_RATIO_TOL and np.abs(diff).mean() < SILHOUETTE_RATIO_TOL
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
    with pytest.raises(PrtarError, match="specular_aa must be"):
        GLRenderer(scene, light, _materials()["ggx"], *SIZE, ctx=ctx, specular_aa="exact")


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


@pytest.mark.gl
@pytest.mark.parametrize(
    "model,mode",
    [("blinn-phong", True), ("ggx", True), ("ward", True), ("ggx", "full"), ("ggx", "lobe")],
)
def test_specular_aa_matches_reference(ctx, scene, light, camera, model, mode):
    material = _materials()[model]
    # reference: prtar.render.reference with the same taps and widening (shading.shade)
    ref = reference.render(scene, light, material, camera, samples=1, specular_aa=mode)
    plain = reference.render(scene, light, material, camera, samples=1)
    gl = _render_gl(ctx, scene, light, material, camera, specular_aa=mode)
    _, rel_mean, rel_max = _colour_errors(ref, gl)
    assert rel_mean < AA_REL_MEAN_TOL and rel_max < AA_REL_MAX_TOL, (model, rel_mean, rel_max)
    # ... and the widening matters here (the test can tell it from no widening)
    _, aa_mean, _ = _colour_errors(ref, plain)
    assert aa_mean > 5 * rel_mean


@pytest.mark.gl
def test_specular_aa_is_on_where_one_shading_stands_for_a_pixel(ctx, scene, light):
    from prtar.render.gl import GLRenderer

    material = _materials()["ggx"]
    for options, expected in (
        ({"samples": 0}, False),
        ({"samples": 4}, True),
        ({"samples": 4, "antialias": "msaa"}, True),
        ({"samples": 4, "specular_aa": False}, False),
    ):
        with GLRenderer(scene, light, material, *SIZE, ctx=ctx, **options) as renderer:
            assert renderer.specular_aa is expected, options


@functools.cache
def _bunny_studio():
    from prtar import data
    from prtar.lighting import from_environment, read_environment
    from prtar.visibility import load_mesh, precompute

    asset = precompute(load_mesh(data.path("bunny.glb")), resolution=8, progress=False)
    return asset, from_environment(read_environment(data.path("studio.exr")))


@pytest.mark.gl
def test_default_output_approaches_the_supersampled_reference(ctx):
    from prtar.materials import from_spec
    from prtar.render.gl import GLRenderer
    from prtar.validate.metrics import interior, pixel_errors

    asset, light = _bunny_studio()
    lo, hi = asset.vertices.min(axis=0), asset.vertices.max(axis=0)
    camera = Camera.orbit(340, 15, 2.4 * float(np.max(hi - lo)), (lo + hi) / 2, 96, 72)
    material = from_spec("blinn-phong:kd=0.2,ks=0.8,exponent=200")
    # reference: the numpy renderer at 4 × 4 shadings per pixel, no widening
    ref = reference.render(asset, light, material, camera, samples=4)
    errors = {}
    settings = [
        ("default", {}),
        ("specular AA", {"refine": False}),
        ("off", {"specular_aa": False, "refine": False}),
    ]
    if "GL_ARB_gpu_shader5" in ctx.extensions:
        settings.append(("sample", {"antialias": "sample"}))  # shading every sample
    for name, options in settings:
        with GLRenderer(asset, light, material, 96, 72, ctx=ctx, **options) as renderer:
            gl = renderer.render(camera)
        region = interior(ref["alpha"], gl["alpha"])
        assert region.sum() > 300
        errors[name] = pixel_errors(gl["color"], ref["color"], region)["rel_rms"]
    assert errors["default"] < SUPERSAMPLED_REL_RMS_TOL, errors
    assert errors["specular AA"] < SPECULAR_AA_REL_RMS_TOL, errors
    assert errors["specular AA"] < 0.7 * errors["off"], errors
    # shading every sample beats shading once (how much against the widening depends on the
    # view: 25 % vs 40 % from 200°, 29 % vs 22 % from 340°)
    assert errors.get("sample", 0.0) < errors["off"], errors


@pytest.mark.gl
@pytest.mark.parametrize("antialias", ["coverage", "msaa"])
def test_refining_every_pixel_is_the_supersampled_reference(ctx, scene, light, camera, antialias):
    """With a threshold of ~0 every pixel the object touches is refined: GL's 4 × 4 fine
    shadings sit at the reference's ``samples=4`` positions (``layout.tile_clip``), so colour
    and coverage equal the numpy reference's supersampling, silhouettes included — after
    either anti-aliasing (with MSAA's renderbuffers the refinement draws its own depth)."""
    from prtar.materials import from_spec
    from prtar.render.gl import GLRenderer

    material = from_spec("blinn-phong:kd=0.2,ks=0.8,exponent=200")
    ref = reference.render(scene, light, material, camera, samples=4)
    with GLRenderer(scene, light, material, *SIZE, ctx=ctx, refine=1e-9, antialias=antialias) as r:
        assert (r.refinement.depth_fbo is None) == (antialias == "coverage")
        gl = r.render(camera)
        mask = np.frombuffer(r.refinement.mask_texture.read(), np.uint8).reshape(SIZE[::-1])
    touched = (ref["alpha"] > 0) | (gl["alpha"] > 0)
    assert (mask[touched] > 0).mean() > 0.99  # every pixel the object touches refined
    _, rel_mean, rel_max = _colour_errors(ref, gl)
    assert rel_mean < REL_MEAN_TOL and rel_max < REL_MAX_TOL, (rel_mean, rel_max)
    # silhouettes too: premultiplied colour and α of the 16 sub-samples
    scale = float(ref["color"][ref["alpha"] == 1].mean())
    rim = touched & ((ref["alpha"] < 1) | (gl["alpha"] < 1))
    assert rim.sum() > 50
    assert np.abs(gl["color"] - ref["color"])[rim].mean() / scale < REL_MEAN_TOL * 10
    # a sub-sample on a triangle edge may go either way (rasteriser vs Embree): one in 16
    alpha_off = np.abs(gl["alpha"] - ref["alpha"])[touched] > 1 / 16 + 1e-6
    assert alpha_off.mean() < ALPHA_MISMATCH_TOL


@pytest.mark.gl
def test_refinement_changes_only_the_pixels_it_refines_and_tiles_alike(
    ctx, scene, light, camera, monkeypatch
):
    """Pixels below the threshold keep the first resolve's colour exactly; a fine target too
    small for the object's box (tiles of 8 pixels) gives the frame one large target gives,
    to the GL-vs-reference tolerances."""
    from prtar.materials import from_spec
    from prtar.render.gl import GLRenderer, refine

    material = from_spec("ggx:roughness=0.1,metallic=1,color=0.9,0.9,0.9")
    with GLRenderer(scene, light, material, *SIZE, ctx=ctx, refine=False) as r:
        plain = r.render(camera)
    with GLRenderer(scene, light, material, *SIZE, ctx=ctx) as r:
        refined = r.render(camera)
        mask = np.frombuffer(r.refinement.mask_texture.read(), np.uint8).reshape(SIZE[::-1]) > 0
        totals = np.frombuffer(r.refinement.total_texture.read(), np.float32)
        assert r.refinement.tile_pixels == SIZE  # one tile
    covered = plain["alpha"] > 0
    assert 0.01 < mask[covered].mean() < 0.9, mask[covered].mean()
    # the statistics are exact: (Σ|c|², N covered) of the first resolve, summed in numpy
    expected = [np.sum(plain["color"].astype(float) ** 2), covered.sum()]
    np.testing.assert_allclose(totals, expected, rtol=1e-5)
    np.testing.assert_array_equal(refined["color"][~mask], plain["color"][~mask])
    np.testing.assert_array_equal(refined["alpha"][~mask], plain["alpha"][~mask])
    assert np.abs(refined["color"][mask] - plain["color"][mask]).max() > 0.01
    monkeypatch.setattr(refine, "MAX_TILE", 32)
    with GLRenderer(scene, light, material, *SIZE, ctx=ctx) as r:
        tiled = r.render(camera)
        assert r.refinement.tile_pixels == (8, 8)
    # another world → clip matrix moves the interpolants by float32 rounding, which the 8-bit
    # texture weights can turn into a texel's step (REL_MEAN_TOL, REL_MAX_TOL)
    _, rel_mean, rel_max = _colour_errors(refined, tiled)
    assert rel_mean < REL_MEAN_TOL and rel_max < REL_MAX_TOL, (rel_mean, rel_max)
    assert np.abs(tiled["alpha"] - refined["alpha"]).max() <= 1 / 16


@pytest.mark.gl
def test_refinement_statistics_follow_an_object_off_the_image_centre(ctx, scene, light, camera):
    """The object in a corner of the image (the principal point moved, as an AR frame puts
    it): the statistics are still the exact sums over the object's pixels — a centre-weighted
    estimate (a mipmap's 1 × 1 level, the first implementation) saw nothing there and
    refined every pixel with any contrast — and the refined share stays what it is centred."""
    import dataclasses

    from prtar.materials import from_spec
    from prtar.render.gl import GLRenderer

    material = from_spec("ggx:roughness=0.3,metallic=1,color=0.9,0.9,0.9")
    K = camera.K.copy()
    K[0, 2] += 0.42 * SIZE[0]
    K[1, 2] += 0.4 * SIZE[1]
    corner = dataclasses.replace(camera, K=K)
    shares = {}
    for name, view in (("centred", camera), ("corner", corner)):
        with GLRenderer(scene, light, material, *SIZE, ctx=ctx, refine=False) as r:
            plain = r.render(view)
        with GLRenderer(scene, light, material, *SIZE, ctx=ctx) as r:
            r.render(view)
            mask = np.frombuffer(r.refinement.mask_texture.read(), np.uint8).reshape(SIZE[::-1])
            totals = np.frombuffer(r.refinement.total_texture.read(), np.float32)
        covered = plain["alpha"] > 0
        assert covered.sum() > 100
        expected = [np.sum(plain["color"].astype(float) ** 2), covered.sum()]
        np.testing.assert_allclose(totals, expected, rtol=1e-5)
        shares[name] = (mask[covered] > 0).mean()
    # a statistic of 0 refines every pixel with any contrast, ~all of the object's; the exact
    # one refines about what it does centred (measured 0.49 centred, 0.56 in the corner,
    # which crops the spheres to half their pixels: 398 of 782)
    assert shares["corner"] < 0.8 and shares["centred"] < 0.8, shares


@pytest.mark.gl
def test_refine_option(ctx, scene, light):
    from prtar.render.gl import GLRenderer, refine

    material = next(iter(_materials().values()))
    for options, expected in (
        ({}, refine.THRESHOLD),  # anti-aliased, one shading per pixel
        ({"samples": 0}, 0.0),
        ({"antialias": "sample"}, 0.0),  # every sample shaded already
        ({"refine": True, "samples": 0}, refine.THRESHOLD),
        ({"refine": 0.3}, 0.3),
        ({"refine": False}, 0.0),
    ):
        if options.get("antialias") == "sample" and "GL_ARB_gpu_shader5" not in ctx.extensions:
            continue
        with GLRenderer(scene, light, material, *SIZE, ctx=ctx, **options) as r:
            assert r.refine == expected, options
            assert (r.refinement is not None) == (expected > 0)
    for bad in (-1.0, "yes", float("nan")):
        with pytest.raises(PrtarError, match="refine"):
            GLRenderer(scene, light, material, *SIZE, ctx=ctx, refine=bad)


@pytest.mark.gl
def test_coverage_resolve_shades_each_surface_at_occlusion_edges(ctx):
    """Where a part passes in front of another inside the object (a leg before the body), the
    samples behind take the other surface's shading (coverage.frag, OCCLUSION_EDGES), as the
    supersampled reference averages both surfaces."""
    from prtar.materials import from_spec
    from prtar.render.gl import GLRenderer
    from prtar.validate.metrics import interior, pixel_errors

    asset, light = _bunny_studio()
    lo, hi = asset.vertices.min(axis=0), asset.vertices.max(axis=0)
    camera = Camera.orbit(200, 15, 2.4 * float(np.max(hi - lo)), (lo + hi) / 2, 128, 96)
    material = from_spec("blinn-phong:kd=0.8,ks=0")
    # reference: the numpy renderer at 4 × 4 shadings per pixel
    ref = reference.render(asset, light, material, camera, samples=4)
    errors, shares = {}, {}
    # one sample per pixel is what the resolve gave inside the object before: the centre's
    # shading for every sample; "depth test": the refinement with its contrast test off
    # (a threshold no colour reaches), so only occlusion edges found by depth are refined
    settings = (
        ("resolve", {"refine": False}),
        ("centre", {"samples": 0}),
        ("depth test", {"refine": 1e6}),
    )
    for name, options in settings:
        with GLRenderer(asset, light, material, 128, 96, ctx=ctx, **options) as renderer:
            gl = renderer.render(camera)
            if renderer.refinement is not None:
                mask = renderer.refinement.mask_texture.read()
                shares[name] = np.frombuffer(mask, np.uint8).reshape(96, 128)[gl["alpha"] > 0]
        region = interior(ref["alpha"], gl["alpha"])
        errors[name] = pixel_errors(gl["color"], ref["color"], region)["rel_rms"]
    assert errors["resolve"] < OCCLUSION_EDGE_REL_RMS_TOL, errors
    assert errors["resolve"] < 0.8 * errors["centre"], errors
    # the refinement's depth test finds the same edges and shades them exactly, on part of
    # the object's pixels (measured: 2.2 % from 3.9 %, refining 27 % of this small, coarse
    # bunny's pixels)
    assert errors["depth test"] < 0.7 * errors["resolve"], errors
    assert 0.02 < (shares["depth test"] > 0).mean() < 0.5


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


def test_tile_clip_puts_fine_texels_at_the_sub_pixel_grid(camera):
    """A point at image position (u, v) (pixels, OpenCV) lands in the fine target of a tile at
    f · (u − x0, v − y0): texel centres are the reference's ``sample_offsets(f)``."""
    clip = layout.opencv_to_clip(camera.K, camera.world_to_camera, *SIZE, 0.1, 5.0)
    rng = np.random.default_rng(3)
    points = rng.normal(camera.target if hasattr(camera, "target") else 0, 0.05, (20, 3))
    h = np.c_[points, np.ones(20)] @ clip.T
    pixel = ((h[:, :2] / h[:, 3:]) + 1) / 2 * np.array(SIZE) - 0.5  # window − ½ = u, v
    box, f = (10, 7, 30, 20), 4
    h2 = np.c_[points, np.ones(20)] @ layout.tile_clip(clip, box, *SIZE).T
    fine = ((h2[:, :2] / h2[:, 3:]) + 1) / 2 * np.array([f * box[2], f * box[3]])  # texels
    np.testing.assert_allclose(fine, f * (pixel + 0.5 - np.array(box[:2])), atol=1e-9)
    np.testing.assert_allclose(h2[:, 2:], h[:, 2:])  # the same depth


def test_tiles_cover_the_box_once():
    box = (3, 5, 37, 22)
    tiles = layout.tiles(box, 4, 64)
    cover = np.zeros((40, 50), int)
    for x, y, w, h in tiles:
        assert 0 < w <= 16 and 0 < h <= 16
        cover[y : y + h, x : x + w] += 1
    expected = np.zeros_like(cover)
    expected[5:27, 3:40] = 1
    np.testing.assert_array_equal(cover, expected)
    assert layout.tiles((0, 0, 0, 5), 4, 64) == []


def test_floor_mesh_is_the_receiver_grid():
    from prtar.render.gl.floor import floor_mesh
    from prtar.visibility import floor_grid

    points, shape = floor_grid(np.array([[-1.0, -0.5, 0], [1.0, 0.5, 1.0]]), 2.0, 8)
    xy, index, triangles = floor_mesh(points, shape)
    gy, gx = shape
    np.testing.assert_array_equal(xy, points[:, :2].astype(np.float32))
    # each vertex's index is its place in the row-major grid
    np.testing.assert_array_equal(index[:, 0] + gx * index[:, 1], np.arange(gx * gy))
    # two triangles a cell, covering the grid's rectangle exactly once (areas add up)
    tri = xy[triangles.reshape(-1, 3)].astype(float)
    u, v = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    area = 0.5 * np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]).sum()
    span = xy.max(0) - xy.min(0)
    assert len(tri) == 2 * (gx - 1) * (gy - 1)
    assert area == pytest.approx(span[0] * span[1])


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


def test_emission_matches_reference(renderer, scene, light, camera):
    # glTF emission in the GL object pass, as material.emission in the reference; each
    # backend and preset (conftest.py)
    from prtar.materials import MetallicRoughness

    checker = np.zeros((8, 8, 3), np.uint8)
    checker[::2, ::2] = checker[1::2, 1::2] = (255, 180, 60)
    glowing = MetallicRoughness(
        base_color=(0.5, 0.5, 0.5),
        roughness=0.5,
        emissive_factor=(3.0, 2.0, 1.0),
        emissive_texture=checker,
    )
    ref = renderer.reference(scene, light, glowing, camera, diffuse="pixel")
    got = renderer.render(scene, light, glowing, camera, diffuse="pixel")
    dark = MetallicRoughness(base_color=(0.5, 0.5, 0.5), roughness=0.5)
    plain = renderer.render(scene, light, dark, camera, diffuse="pixel")
    with renderer.images_on_failure(reference=ref, **{renderer.kind: got}, dark=plain):
        _assert_matches(renderer, ref, got, glowing, diffuse="pixel")
        _, moved, _ = _colour_errors(got, plain)
        assert moved > 20 * REL_MEAN_TOL, moved


@pytest.mark.gl
@pytest.mark.parametrize("antialias", ["coverage", "msaa"])
def test_bounded_draw_matches_the_whole_frame_inside_its_boxes(
    ctx, scene, light, camera, antialias
):
    """``draw(camera, bounded=True)`` (the AR path): inside the object box the colour, inside
    the frame box the floor ratio equal a whole-frame draw; outside the frame box the ratio
    a consumer takes (1) is within ``floor.SHADOW_BOUND`` of the whole frame's."""
    from prtar.render.gl import GLRenderer
    from prtar.render.gl.floor import SHADOW_BOUND

    material = next(iter(_materials().values()))
    r = GLRenderer(scene, light, material, *SIZE, ctx=ctx, samples=4, antialias=antialias)
    try:
        full = r.render(camera)
        # dirty the targets first: a bounded frame must not rely on earlier clears
        other = Camera.orbit(100, 50, 0.9, target=(0, 0, 0.1), width=SIZE[0], height=SIZE[1])
        r.render(other)
        (fx, fy, fw, fh), (ox, oy, ow, oh) = r.draw(camera, bounded=True)
        h, w = SIZE[1], SIZE[0]
        rgba = np.frombuffer(r.color_texture.read(), np.float32).reshape(h, w, 4)
        ratio = np.frombuffer(r.ratio_texture.read(), np.float32).reshape(h, w, 4)[..., :3]
    finally:
        r.release()
    assert 0 < ow * oh < fw * fh <= w * h
    obj = (slice(oy, oy + oh), slice(ox, ox + ow))
    np.testing.assert_array_equal(rgba[obj][..., :3], full["color"][obj])
    np.testing.assert_array_equal(rgba[obj][..., 3], full["alpha"][obj])
    outside_object = np.ones((h, w), bool)
    outside_object[obj] = False
    assert full["alpha"][outside_object].max() == 0.0  # the object box holds the object
    frame = (slice(fy, fy + fh), slice(fx, fx + fw))
    # render() reports 1 where the object covers the whole pixel (no floor seen there); the
    # texture holds the floor behind it, which the composite's (1 − α) weighs by 0
    ratio = np.where(rgba[..., 3:4] >= 1.0, np.float32(1.0), ratio)
    np.testing.assert_array_equal(ratio[frame], full["floor_ratio"][frame])
    outside = np.ones((h, w), bool)
    outside[frame] = False
    assert np.all(full["floor_ratio"][outside] >= 1.0 - SHADOW_BOUND)


def test_lobe_budget_matches_the_limited_light(renderer, scene, light, camera):
    material = _materials()["blinn-phong"]
    # one lobe fewer than the renderers shade after the hybrid split (prtar.render.hybrid)
    budget = len(reference.Scene.from_asset(scene).hybrid_light(light).lobes) - 1
    # reference: the numpy renderer with the light cut to the same budget; each backend and
    # preset (conftest.py)
    ref = renderer.reference(scene, light, material, camera, max_lobes=budget)
    got = renderer.render(scene, light, material, camera, max_lobes=budget)
    full = renderer.render(scene, light, material, camera)
    with renderer.images_on_failure(reference=ref, **{renderer.kind: got}, full=full):
        _assert_matches(renderer, ref, got, material, max_lobes=budget)
        assert np.abs(full["color"] - got["color"]).max() > 1e-3, "the budget must matter"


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
    gl = _render_gl(ctx, wide, light, material, camera)
    _, rel_mean, rel_max = _colour_errors(ref, gl)
    assert rel_mean < REL_MEAN_TOL and rel_max < REL_MAX_TOL


def test_component_budget_matches_the_truncated_asset(renderer, scene, light, camera):
    material = _materials()["blinn-phong"]
    k = max(scene.components // 2, 1)
    # reference: the numpy renderer on the asset cut to its first k components (the
    # preset's budget replaced by k); each backend and preset (conftest.py)
    ref = reference.render(
        reference.truncated_components(scene, k),
        light,
        material,
        camera,
        samples=1,
        shading=renderer.settings_for(material, max_components=None)[0],
    )
    got = renderer.render(scene, light, material, camera, max_components=k)
    full = renderer.render(scene, light, material, camera, max_components=None)
    with renderer.images_on_failure(reference=ref, **{renderer.kind: got}, full=full):
        _assert_matches(renderer, ref, got, material, max_components=k)
        assert np.abs(full["color"] - got["color"]).max() > 1e-3, "the budget must matter"


def test_hull_vertices_keep_every_cameras_depth_range():
    # reference: the depth range over all the points (what the renderer used per frame)
    from prtar.ar.pose import pose_matrix
    from prtar.render.gl import layout
    from prtar.visibility import floor_grid

    rng = np.random.default_rng(4)
    blob = rng.normal(size=(3000, 3)) * [0.03, 0.02, 0.04] + [0, 0, 0.05]
    floor, _ = floor_grid(blob, 12.0, 64)
    points = np.vstack([blob, floor])
    hull = layout.hull_vertices(points)
    assert len(hull) < len(points) // 100
    for _ in range(100):
        m = pose_matrix(rng.normal(size=3), np.array([0.0, 0.0, 0.6]) + 0.1 * rng.normal(size=3))
        assert layout.depth_range(hull, m) == layout.depth_range(points, m)
    flat = floor  # all on z = 0: no volume, every point kept
    assert len(layout.hull_vertices(flat)) == len(flat)


#: The floor's albedo of the floor-bounce comparisons (RGB: the channels must not mix).
FLOOR_ALBEDO = (0.5, 0.4, 0.3)


@pytest.mark.gl
@pytest.mark.parametrize("diffuse", ["pixel", "vertex"])
def test_floor_bounce_matches_reference(ctx, scene, light, camera, diffuse):
    # reference: prtar.render.reference with the same floor albedo (the bounce irradiance at
    # the vertices, interpolated per pixel as the SH transfer is); GL carries it per vertex in
    # in_transfer, so the tolerances are the ones without it
    material = _materials()["blinn-phong"]
    ref = reference.render(scene, light, material, camera, samples=1, floor_albedo=FLOOR_ALBEDO)
    gl = _render_gl(ctx, scene, light, material, camera, diffuse=diffuse, floor_albedo=FLOOR_ALBEDO)
    both, rel_mean, rel_max = _colour_errors(ref, gl)
    if diffuse == "pixel":
        assert rel_mean < REL_MEAN_TOL, rel_mean
        assert rel_max < REL_MAX_TOL, rel_max
    else:
        assert rel_mean < VERTEX_REL_MEAN_TOL, rel_mean
    # the bounce is there (the camera sees the spheres' lower halves from 30° up) …
    black = reference.render(scene, light, material, camera, samples=1)
    assert ref["color"][both].mean() > 1.01 * black["color"][both].mean()
    # … and a black floor is today's image exactly
    today = _render_gl(ctx, scene, light, material, camera, diffuse=diffuse)
    for albedo in (None, 0.0):
        got = _render_gl(ctx, scene, light, material, camera, diffuse=diffuse, floor_albedo=albedo)
        np.testing.assert_array_equal(got["color"], today["color"])
        np.testing.assert_array_equal(got["floor_ratio"], today["floor_ratio"])
