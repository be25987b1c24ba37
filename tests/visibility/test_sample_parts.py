"""A real multi-material file: Khronos' TextureTransformTest (CC0, tests/data/
texture_transform_test/README.md), nine materials on twelve quads, six with their own
KHR_texture_transform."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from prtar.materials import Parts, for_asset, from_gltf
from prtar.visibility.gltf import apply_texture_transform, texture_transforms
from prtar.visibility.mesh import load_mesh

SAMPLE = Path(__file__).parents[1] / "data" / "texture_transform_test" / "TextureTransformTest.gltf"
#: the quarters of UV.png the "Offset" quads must show (the model's README): linear RGB
#: signs of the colour — green "U", blue "V", cyan "UV"; yellow = the offset not applied
EXPECTED = {"Offset U": "green", "Offset V": "blue", "Offset UV": "cyan"}


def _colour(rgb) -> str:
    r, g, b = rgb
    if g > 2 * r and g > 2 * b:
        return "green"
    if b > 2 * r and b > 2 * g:
        return "blue"
    if g > 2 * r and b > 2 * r:
        return "cyan"
    if r > 2 * b and g > 2 * b:
        return "yellow"
    return "other"


def _interior_colour(mesh, part, material, uvs) -> str:
    """The colour most points inside the part's quad show (its white glyph and grey border
    left out: "other").  → a :func:`_colour` name"""
    faces = mesh.faces[part.faces[0] : part.faces[1]]
    steps = np.linspace(0.05, 0.9, 12)
    weights = np.array([[a, b, 1 - a - b] for a in steps for b in steps if a + b < 0.95])
    points = np.einsum("kc,fcd->fkd", weights, uvs[faces]).reshape(-1, 2)
    albedo = material.diffuse_albedo(points, len(points))
    names = [_colour(c) for c in albedo]
    coloured = [n for n in names if n != "other"]
    best = max(set(coloured), key=coloured.count)
    assert coloured.count(best) > 0.8 * len(coloured), (part.name, names)
    return best


def test_every_part_keeps_its_own_material_and_texture_transform():
    mesh = load_mesh(SAMPLE)
    names = [p.name for p in mesh.parts]
    assert len(mesh.parts) == 12 and set(EXPECTED) <= set(names)
    assert {"Rotation", "Scale", "All", "Correct", "NotSupported", "Error"} <= set(names)
    transforms = texture_transforms(SAMPLE)
    for part in mesh.parts:
        if part.name not in EXPECTED:
            continue
        material = from_gltf(part.material, part.textures)
        # reference: the model's own promise (its README), the colour of UV.png's quarters
        assert _interior_colour(mesh, part, material, mesh.uvs) == EXPECTED[part.name]
        # and the file's uvs without the transform show the yellow "not applied" quarter
        raw = apply_texture_transform(mesh.uvs, np.linalg.inv(transforms[part.name]))
        assert _interior_colour(mesh, part, material, raw) == "yellow", part.name
    # the label quads: their own textures, not the first part's
    textures = {p.name: p.textures["baseColorTexture"] for p in mesh.parts}
    assert not np.array_equal(textures["Correct"], textures["Error"])


@pytest.fixture(scope="module")
def sample_asset():
    from prtar.visibility import precompute

    mesh = load_mesh(SAMPLE, height=0.3)
    return precompute(mesh, resolution=8, floor_extent=1.0, floor_resolution=8, progress=False)


@pytest.mark.gl
def test_the_sample_renders_part_by_part_in_numpy_and_gl(sample_asset):
    # reference: the numpy renderer with the same parts, to the GL renderer's tolerances
    # (tests/render/test_gl.py); each part's own texture reaches both
    from prtar.render import reference
    from prtar.render.camera import Camera
    from prtar.render.gl import GLRenderer
    from tests.render.test_gl import REL_MAX_TOL, REL_MEAN_TOL, _context_or_skip, _light

    parts = for_asset(sample_asset)
    assert isinstance(parts, Parts) and len(parts) == 12
    lo, hi = sample_asset.vertices.min(axis=0), sample_asset.vertices.max(axis=0)
    # the quads face −y (the file's +z, turned +Y up → +Z): look at them from −y
    camera = Camera.orbit(-90, 10, 0.8, target=(lo + hi) / 2, width=96, height=64)
    light = _light()
    ref = reference.render(sample_asset, light, parts, camera)
    ctx = _context_or_skip()
    with GLRenderer(sample_asset, light, parts, 96, 64, samples=0, ctx=ctx) as renderer:
        gl = renderer.render(camera)
    ctx.release()
    both = (ref["alpha"] == 1) & (gl["alpha"] == 1)
    assert both.sum() > 400
    diff = np.abs(ref["color"] - gl["color"])[both]
    mean = ref["color"][both].mean()
    assert diff.mean() / mean < REL_MEAN_TOL, diff.mean() / mean
    assert diff.max() / mean < REL_MAX_TOL, diff.max() / mean
