"""A two-material asset (tests/two_boxes.py: a red dielectric box and a blue metal box in one
GLB, made here) through precompute, the asset file and both renderers: each box renders with
its own material."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from prtar.materials import Parts, for_asset, from_gltf
from prtar.render import reference
from prtar.render.camera import Camera
from tests import two_boxes
from tests.asset_files import rewrite
from tests.render.test_gl import (
    REL_MAX_TOL,
    REL_MEAN_TOL,
    _colour_errors,
    _context_or_skip,
    _light,
)

SIZE = (96, 64)


@functools.cache
def _asset_file(folder: str) -> str:
    from prtar.visibility import load_mesh, precompute

    path = f"{folder}/two.glb"
    two_boxes.write(path)
    mesh = load_mesh(path)
    asset = precompute(mesh, resolution=8, floor_extent=2.0, floor_resolution=12, progress=False)
    out = f"{folder}/two.prtar"
    asset.save(out)
    return out


@pytest.fixture(scope="module")
def asset_path(tmp_path_factory):
    return _asset_file(str(tmp_path_factory.mktemp("parts")))


@pytest.fixture(scope="module")
def asset(asset_path):
    from prtar.visibility import load

    return load(asset_path)


@pytest.fixture(scope="module")
def camera(asset):
    lo, hi = asset.vertices.min(axis=0), asset.vertices.max(axis=0)
    return Camera.orbit(-70, 25, 0.55, target=(lo + hi) / 2, width=SIZE[0], height=SIZE[1])


def _part_of_pixels(asset, camera) -> np.ndarray:
    """The part each pixel centre's primary ray meets (−1: none).  (h, w) int"""
    from prtar.materials.parts import face_parts

    material = for_asset(asset)
    scene = reference.Scene.from_asset(asset, material)
    pixels, _ = reference.sample_pixels(camera.width, camera.height, 1)
    frag = reference.fragments(scene, *camera.pixel_rays(pixels))
    out = np.full(len(pixels), -1)
    out[frag.on_object] = face_parts(material, len(asset.faces))[frag.triangles]
    return out.reshape(camera.height, camera.width)


def test_precompute_keeps_every_part_through_the_asset_file(asset_path, asset):
    # reference: the two materials two_boxes.write put in the file (8-bit colour factors)
    from prtar.visibility import asset as asset_
    from prtar.visibility.mesh import load_mesh

    assert asset_.read_manifest(asset_path)["version"] == asset_.VERSION == 4
    mesh = load_mesh(asset_path.replace(".prtar", ".glb"))
    assert [p.name for p in asset.parts] == [p.name for p in mesh.parts]
    assert sorted(p.name for p in asset.parts) == sorted(two_boxes.BOXES)
    for part in asset.parts:
        colour, metal, rough = two_boxes.BOXES[part.name]
        np.testing.assert_allclose(part.material["baseColorFactor"], colour, atol=0.5 / 255)
        assert part.material["metallicFactor"] == metal
        assert part.material["roughnessFactor"] == pytest.approx(rough)
        assert part.faces[1] - part.faces[0] == 12 and part.vertices[1] - part.vertices[0] == 36
    # the ranges cover the mesh in order
    assert asset.parts[0].faces[0] == 0 and asset.parts[-1].faces[1] == len(asset.faces)
    assert asset.parts[0].faces[1] == asset.parts[1].faces[0]
    # hard edges stay hard: 72 unshared vertices, each normal along one axis
    assert len(asset.vertices) == 72
    np.testing.assert_allclose(np.abs(asset.normals).max(axis=1), 1.0, atol=1e-6)


def test_a_version_3_asset_reads_as_one_part(asset_path, tmp_path):
    # reference: a v3 file written here from the v4 one (manifest "material"/"textures",
    # textures as texture_<slot>): the format before parts
    from prtar.visibility import load

    firsts = []

    def to_v3(manifest, arrays):
        first = manifest.pop("parts")[0]
        manifest.pop("has_tangents")
        manifest.update(version=3, material=first["material"], textures=[])
        firsts.append(first)

    old = tmp_path / "v3.prtar"
    rewrite(asset_path, old, to_v3)
    first = firsts[0]
    back = load(old)
    assert len(back.parts) == 1
    assert back.parts[0].faces == (0, len(back.faces))
    assert back.material == first["material"]
    assert for_asset(back).model == "ggx"  # one material, not Parts


def test_a_corrupt_parts_table_is_refused(asset_path, tmp_path):
    from prtar.errors import PrtarError
    from prtar.visibility import load

    def gap(manifest, arrays):
        manifest["parts"][1]["faces"] = [13, 24]  # a gap after the first part's 12 faces

    bad = tmp_path / "bad.prtar"
    rewrite(asset_path, bad, gap)
    with pytest.raises(PrtarError, match="parts table is corrupt"):
        load(bad)


def test_the_asset_gives_one_material_per_part_and_a_given_one_overrides_all(asset):
    parts = for_asset(asset)
    assert isinstance(parts, Parts) and len(parts) == 2
    for part, material in zip(asset.parts, parts.materials, strict=True):
        assert np.allclose(material.base_color, part.material["baseColorFactor"])
        assert material.metallic == part.material["metallicFactor"]
    override = from_gltf({"baseColorFactor": [0.5, 0.5, 0.5, 1.0], "metallicFactor": 0.0})
    assert for_asset(asset, override) is override


def test_each_box_renders_with_its_own_material_numpy(asset, camera):
    # reference: the same asset rendered with each part's material alone, on that part's
    # pixels (which part a pixel sees: its primary ray, ray cast here)
    light = _light()
    parts = for_asset(asset)
    out = reference.render(asset, light, parts, camera)
    owner = _part_of_pixels(asset, camera)
    for i, (part, material) in enumerate(zip(asset.parts, parts.materials, strict=True)):
        alone = reference.render(asset, light, material, camera)
        mine = owner == i
        assert mine.sum() > 200, part.name
        np.testing.assert_allclose(out["color"][mine], alone["color"][mine], rtol=1e-6, atol=1e-7)
        # and red ≠ blue in the right places: the dielectric is red, the metal blue
        r, b = out["color"][mine][:, 0].mean(), out["color"][mine][:, 2].mean()
        assert (r > 2 * b) if part.name == "red_dielectric" else (b > 2 * r), (part.name, r, b)
    np.testing.assert_array_equal(out["alpha"] > 0, owner >= 0)


@pytest.mark.gl
def test_each_box_renders_with_its_own_material_gl(asset, camera):
    # reference: the numpy renderer with the same parts, to the GL renderer's tolerances
    # (tests/render/test_gl.py)
    from prtar.render.gl import GLRenderer

    ctx = _context_or_skip()
    light = _light()
    parts = for_asset(asset)
    ref = reference.render(asset, light, parts, camera)
    with GLRenderer(asset, light, parts, *SIZE, samples=0, ctx=ctx) as renderer:
        assert len(renderer.objects.draws) == 2
        gl = renderer.render(camera)
    _, rel_mean, rel_max = _colour_errors(ref, gl)
    assert rel_mean < REL_MEAN_TOL and rel_max < REL_MAX_TOL, (rel_mean, rel_max)
    owner = _part_of_pixels(asset, camera)
    for i, part in enumerate(asset.parts):
        mine = (owner == i) & (gl["alpha"] == 1)
        r, b = gl["color"][mine][:, 0].mean(), gl["color"][mine][:, 2].mean()
        assert (r > 2 * b) if part.name == "red_dielectric" else (b > 2 * r), (part.name, r, b)
    ctx.release()


@pytest.mark.gl
def test_gl_per_vertex_diffuse_with_parts(asset, camera):
    # the transform-feedback R_d is the material's-free part: one capture serves every part
    from prtar.render.gl import GLRenderer
    from tests.render.test_gl import VERTEX_REL_MEAN_TOL

    ctx = _context_or_skip()
    light = _light()
    parts = for_asset(asset)
    ref = reference.render(asset, light, parts, camera)
    with GLRenderer(asset, light, parts, *SIZE, samples=0, ctx=ctx, diffuse="vertex") as r:
        gl = r.render(camera)
    _, rel_mean, _ = _colour_errors(ref, gl)
    assert rel_mean < VERTEX_REL_MEAN_TOL, rel_mean
    ctx.release()


def test_the_mitsuba_export_has_one_shape_and_bsdf_per_part(asset):
    # reference: bsdf_dict of each part's own material (the mapping tested against prtar's
    # BRDF in tests/validate/test_mitsuba_scene.py); the faces are each part's own
    from prtar.validate import mitsuba_scene as ms

    parts = for_asset(asset)
    vertices, faces, normals, _ = reference.asset_mesh(asset)
    shapes = ms.part_shapes(vertices, faces, normals, parts)
    assert len(shapes) == 2 and len({s["name"] for s in shapes}) == 2
    for shape, part, material in zip(shapes, asset.parts, parts.materials, strict=True):
        assert shape["bsdf"] == ms.bsdf_dict(material) and shape["part"] == part.name
        mine = faces[part.faces[0] : part.faces[1]]
        np.testing.assert_array_equal(shape["vertices"][shape["faces"]], vertices[mine])
    assert shapes[0]["bsdf"] != shapes[1]["bsdf"]


@pytest.mark.mitsuba
def test_mitsuba_renders_each_box_in_its_own_colour(asset, camera):
    # reference: Mitsuba 3 itself, direct light; the dielectric must come out red, the metal
    # blue, on the pixels each part covers (ray cast here)
    pytest.importorskip("mitsuba", reason="Mitsuba 3 not installed (prtar[reference])")
    from prtar.validate import mitsuba_scene as ms

    light = _light()
    vertices, faces, normals, _ = reference.asset_mesh(asset)
    out = ms.render(camera, vertices, faces, normals, light.environment, for_asset(asset), spp=16)
    owner = _part_of_pixels(asset, camera)
    for i, part in enumerate(asset.parts):
        mine = (owner == i) & (out.alpha > 0.99)
        assert mine.sum() > 100
        r, b = out.composite[mine][:, 0].mean(), out.composite[mine][:, 2].mean()
        assert (r > 2 * b) if part.name == "red_dielectric" else (b > 2 * r), (part.name, r, b)


@pytest.mark.gl
def test_a_mirrored_uv_seam_flips_the_tangent_in_numpy_and_gl():
    # reference: geometry. A plate whose uvs are mirrored at x = 0 (u = |x|): MikkTSpace's
    # tangent (+u) is +x on the right half and −x on the left, so a normal map tilted toward
    # +u tilts the normals away from x = 0 on both sides; under a light from +x the right
    # half is brighter than the left. The seam's vertices have two tangents: GL must split
    # them (texture.split_corners) to draw what the reference draws.
    import copy

    from prtar.materials import MetallicRoughness
    from prtar.render.gl import GLRenderer
    from prtar.sg import SGArray
    from tests.render import scenes

    plate = copy.copy(scenes.flat_plate(count=8 + 1))
    xy = np.asarray(plate.vertices)[:, :2]
    plate.uvs = np.stack([np.abs(xy[:, 0]) + 0.1, 0.5 - xy[:, 1]], axis=1).astype(np.float32)
    tilt = np.radians(30.0)
    texel = np.round((np.array([np.sin(tilt), 0.0, np.cos(tilt)]) * 0.5 + 0.5) * 255)
    mapped = MetallicRoughness(
        base_color=0.8,
        metallic=0.0,
        roughness=1.0,
        normal_texture=np.broadcast_to(texel.astype(np.uint8), (4, 4, 3)).copy(),
    )
    light = scenes.sg_world(SGArray([[0.8, 0.0, 0.6]], [8.0], [[2.0, 2.0, 2.0]]))
    camera = Camera.orbit(-90.0, 60.0, 1.0, width=64, height=48)
    ref = reference.render(plate, light, mapped, camera)
    x = (np.arange(camera.width) - camera.K[0, 2]) / camera.K[0, 0]  # image x ~ world x here
    covered = ref["alpha"] == 1
    right = covered & (x[None, :] > 0.05)
    left = covered & (x[None, :] < -0.05)
    assert ref["color"][right].mean() > 1.2 * ref["color"][left].mean()
    ctx = _context_or_skip()
    with GLRenderer(plate, light, mapped, camera.width, camera.height, samples=0, ctx=ctx) as r:
        assert r.objects.vertex_count > len(plate.vertices)  # the seam column, split
        gl = r.render(camera)
    ctx.release()
    _, rel_mean, rel_max = _colour_errors(ref, gl)
    assert rel_mean < REL_MEAN_TOL and rel_max < REL_MAX_TOL, (rel_mean, rel_max)


def test_factor_overrides_apply_to_every_part_and_keep_the_rest(asset):
    # what an AR scene's [material] overrides do to each part (prtar.materials.parts)
    from prtar.materials.parts import with_factors

    same = with_factors(asset, {})
    assert isinstance(same, Parts)
    for a, b in zip(same.materials, for_asset(asset).materials, strict=True):
        assert np.allclose(a.base_color, b.base_color) and a.metallic == b.metallic
    rough = with_factors(asset, {"roughnessFactor": 0.9})
    assert [m.roughness for m in rough.materials] == [0.9, 0.9]
    # the colours stay each part's own
    assert not np.allclose(rough.materials[0].base_color, rough.materials[1].base_color)


def test_validate_takes_each_parts_own_factors(asset):
    # `prtar validate --material model`: each part's glTF factors (the Mitsuba scene then
    # has one BSDF per part); the named materials stay one material for all
    from prtar.cli.validate import material_for

    own = material_for("model", asset.material, asset)
    assert isinstance(own, Parts) and len(own) == 2
    for part, material in zip(asset.parts, own.materials, strict=True):
        assert np.allclose(material.base_color, part.material["baseColorFactor"])
        assert material.metallic == part.material["metallicFactor"]
    assert not isinstance(material_for("glossy", asset.material, asset), Parts)


def test_an_ar_scene_keeps_each_parts_material_and_applies_its_overrides_to_all(asset):
    # prtar ar / live (prtar.ar.session.load_material): the scene's [material] keys override
    # every part; without them each part keeps the material two_boxes.write gave it
    from types import SimpleNamespace

    from prtar.ar.session import load_material
    from prtar.materials.parts import Parts

    own = load_material(SimpleNamespace(material={}, path="scene.toml"), asset)
    assert isinstance(own, Parts) and len(own.materials) == 2
    names = [p.name for p in asset.parts]
    for name, material in zip(names, own.materials, strict=True):
        colour, metallic, roughness = two_boxes.BOXES[name]
        assert material.metallic == pytest.approx(metallic)
        assert material.roughness == pytest.approx(roughness)
    over = load_material(SimpleNamespace(material={"roughness": 0.9}, path="s.toml"), asset)
    assert [m.roughness for m in over.materials] == pytest.approx([0.9, 0.9])
    assert [m.metallic for m in over.materials] == [m.metallic for m in own.materials]
