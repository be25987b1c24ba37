"""glTF texture samplers through the whole pipeline: a hand-made glTF (tests/sampled_quad.py: a
quad whose uvs run from −1 to 2, its base colour through a sampler of each wrap mode) read,
precomputed, saved and loaded as an asset, then drawn by the numpy reference and the GL
renderer: GL equals the reference per pixel, as for every other material (the tolerances of
tests/render/test_gl.py), and the wrap modes really differ."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from prtar.materials import for_asset
from prtar.materials import texture as tx
from prtar.render import reference
from prtar.render.camera import Camera
from tests import sampled_quad
from tests.asset_files import rewrite
from tests.render.test_gl import (
    REL_MAX_TOL,
    REL_MEAN_TOL,
    _colour_errors,
    _context_or_skip,
    _light,
)

SIZE = (96, 96)
#: glTF sampler objects of the cases: each wrap mode both ways, one wrap per axis, NEAREST
CASES = {
    "repeat": {},
    "clamp": {"wrapS": tx.CLAMP_TO_EDGE, "wrapT": tx.CLAMP_TO_EDGE},
    "mirror": {"wrapS": tx.MIRRORED_REPEAT, "wrapT": tx.MIRRORED_REPEAT},
    "clamp_mirror": {"wrapS": tx.CLAMP_TO_EDGE, "wrapT": tx.MIRRORED_REPEAT},
    "mirror_nearest": {"wrapS": tx.MIRRORED_REPEAT, "wrapT": tx.REPEAT, "magFilter": tx.NEAREST},
}
#: a case of two textures, each its own sampler: the base colour clamped, the metallic-roughness
#: map (its own texture) mirrored
TWO_SLOTS = {
    "baseColorTexture": CASES["clamp"],
    "metallicRoughnessTexture": CASES["mirror"],
}
#: NEAREST: pixels whose uv lies at a texel edge may pick the neighbour texel in one renderer
#: (float32 interpolation against float64): the share of covered pixels allowed to differ by
#: more than REL_MAX_TOL (measured 0 on llvmpipe: every case's largest difference is
#: 3.5e-5–4.4e-5 of the mean colour, the mean 1.4e-5–1.5e-5)
NEAREST_EDGE_SHARE = 0.03


@functools.cache
def _asset_file(folder: str, case: str) -> str:
    from prtar.visibility import load_mesh, precompute

    path = f"{folder}/{case}.glb"
    if case == "two_slots":
        textures = {
            "baseColorTexture": sampled_quad.texture(0),
            "metallicRoughnessTexture": sampled_quad.texture(1),
        }
        sampled_quad.write(path, TWO_SLOTS, textures)
    else:
        sampled_quad.write(path, {"baseColorTexture": CASES[case]} if CASES[case] else None)
    mesh = load_mesh(path)
    # K = 0: a flat quad's four vertices see alike (the page drew such an asset black until
    # it got a basis map of zeros, layout.basis_maps; tests/web/test_browser.py)
    asset = precompute(mesh, resolution=8, floor_extent=1.0, floor_resolution=8, progress=False)
    assert asset.components == 0
    out = f"{folder}/{case}.prtar"
    asset.save(out)
    return out


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return str(tmp_path_factory.mktemp("samplers"))


def _load(folder, case):
    from prtar.visibility import load

    return load(_asset_file(folder, case))


def _camera(asset):
    lo, hi = asset.vertices.min(axis=0), asset.vertices.max(axis=0)
    # the quad faces −Y (the file's +Z): looked at from in front, a little above
    return Camera.orbit(-90, 10, 0.4, target=(lo + hi) / 2, width=SIZE[0], height=SIZE[1])


@pytest.mark.parametrize("case", sorted(CASES))
def test_the_asset_file_keeps_each_textures_sampler(folder, case):
    # reference: the sampler written into the glTF (the default one is not kept: REPEAT)
    asset = _load(folder, case)
    written = tx.Sampler.from_gltf(CASES[case])
    expected = {} if written == tx.Sampler() else {"baseColorTexture": written.gltf()}
    assert asset.parts[0].samplers == expected
    assert for_asset(asset).sampler("base_color") == written


def test_inspect_shows_the_sampler(folder, capsys):
    from prtar.cli import main

    assert main(["inspect", _asset_file(folder, "mirror_nearest")]) == 0
    text = " ".join(capsys.readouterr().out.split())
    assert "baseColorTexture (4, 4, 4) MIRRORED_REPEAT/REPEAT NEAREST" in text


def test_an_asset_written_before_samplers_loads_and_repeats(folder, tmp_path):
    # reference: the clamped asset's file with its manifest's part "samplers" taken out: the
    # format before this change
    from prtar.visibility import load

    taken = []
    old = tmp_path / "old.prtar"
    rewrite(
        _asset_file(folder, "clamp"), old, lambda m, a: taken.append(m["parts"][0].pop("samplers"))
    )
    assert taken == [{"baseColorTexture": CASES["clamp"] | {"magFilter": tx.LINEAR}}]
    back = load(old)
    assert back.parts[0].samplers == {}
    assert for_asset(back).sampler("base_color") == tx.Sampler()


def test_a_corrupt_sampler_in_an_asset_is_refused(folder, tmp_path):
    from prtar.errors import PrtarError
    from prtar.visibility import load

    def corrupt(manifest, arrays):
        manifest["parts"][0]["samplers"] = {"baseColorTexture": {"wrapS": 7}}

    bad = tmp_path / "bad.prtar"
    rewrite(_asset_file(folder, "clamp"), bad, corrupt)
    with pytest.raises(PrtarError, match="bad.prtar.*parts table is corrupt.*wrap_s 7"):
        load(bad)


def _render_both(asset):
    from prtar.render.gl import GLRenderer

    material, light, camera = for_asset(asset), _light(), _camera(asset)
    # reference: prtar.render.reference (numpy, Embree primary rays, one sample per pixel)
    ref = reference.render(asset, light, material, camera, samples=1)
    ctx = _context_or_skip()
    try:
        with GLRenderer(asset, light, material, *SIZE, ctx=ctx, samples=0) as renderer:
            gl = renderer.render(camera)
    finally:
        ctx.release()
    return ref, gl


@pytest.mark.gl
@pytest.mark.parametrize("case", sorted(CASES))
def test_gl_samples_each_wrap_mode_as_the_reference(folder, case):
    ref, gl = _render_both(_load(folder, case))
    both, rel_mean, rel_max = _colour_errors(ref, gl)
    assert both.mean() > 0.4, "the quad must fill much of the image"
    if CASES[case].get("magFilter") == tx.NEAREST:
        diff = np.abs(ref["color"] - gl["color"])[both].max(axis=-1)
        far = (diff / ref["color"][both].mean() > REL_MAX_TOL).mean()
        assert far < NEAREST_EDGE_SHARE, (case, far)
    else:
        assert rel_max < REL_MAX_TOL, (case, rel_max)
    assert rel_mean < REL_MEAN_TOL, (case, rel_mean)


@pytest.mark.gl
def test_each_texture_of_a_material_keeps_its_own_sampler(folder):
    # reference: the two samplers written into the file; the picture as in the cases above
    asset = _load(folder, "two_slots")
    material = for_asset(asset)
    assert material.sampler("base_color") == tx.Sampler.from_gltf(CASES["clamp"])
    assert material.sampler("metallic_roughness") == tx.Sampler.from_gltf(CASES["mirror"])
    ref, gl = _render_both(asset)
    _, rel_mean, rel_max = _colour_errors(ref, gl)
    assert rel_mean < REL_MEAN_TOL and rel_max < REL_MAX_TOL, (rel_mean, rel_max)
    # and the second sampler matters: with the roughness map repeating instead, the picture
    # moves beyond GL's tolerance (measured 5.7e-3 of the mean colour)
    from prtar.materials import from_gltf

    repeating = from_gltf(asset.material, asset.textures, {"baseColorTexture": CASES["clamp"]})
    other = reference.render(asset, _light(), repeating, _camera(asset), samples=1)["color"]
    assert np.abs(other - ref["color"]).mean() / ref["color"].mean() > 4 * REL_MEAN_TOL


@pytest.mark.gl
def test_the_wrap_modes_draw_different_pictures(folder):
    # the check above cannot pass by both renderers ignoring the sampler: the cases' pictures
    # differ far beyond those tolerances (the reference's own, against itself)
    pictures = {
        case: reference.render(
            (a := _load(folder, case)), _light(), for_asset(a), _camera(a), samples=1
        )["color"]
        for case in ("repeat", "clamp", "mirror")
    }
    scale = pictures["repeat"].mean()
    for a, b in (("repeat", "clamp"), ("repeat", "mirror"), ("clamp", "mirror")):
        assert np.abs(pictures[a] - pictures[b]).mean() / scale > 20 * REL_MEAN_TOL, (a, b)
