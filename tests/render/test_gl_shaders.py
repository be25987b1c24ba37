"""``prtar.render.gl.shaders``: one set of GLSL sources, assembled for desktop GL 3.30 core and
for GLSL ES 3.00 (WebGL2). The ES output is checked by a real compiler, Khronos' reference
front end ``glslangValidator`` (Debian ``glslang-tools``, installed by ``make``)."""

import shutil
import subprocess

import numpy as np
import pytest

from prtar.render import settings
from prtar.render.gl import shaders

GLSLANG = shutil.which("glslangValidator")
#: prefiltered levels, as every Light has (prtar.lighting.prefilter)
LEVELS = 7


def _every_program(target: str) -> dict[str, dict[str, str]]:
    """Every program the GL renderer compiles, for every material model and option."""
    from prtar.materials.samples import one_of_each
    from prtar.render.gl import materials as glmat
    from prtar.render.gl import refine
    from prtar.render.gl.floor import floor_sources
    from prtar.render.gl.objects import object_sources

    programs = {}
    from prtar.materials.samples import normal_mapped_ggx

    materials = one_of_each(8)
    textured = normal_mapped_ggx(8)
    textured.emissive_factor = np.array([1.0, 0.5, 0.2])  # normal map and emission on
    materials["ggx-normal-emissive"] = textured
    for model, material in materials.items():
        prepared = glmat.prepare(material)
        vertex = settings.Sampling(diffuse="vertex")
        for cosine in ("sg", "accurate"):
            # K = 48 SSDF components, the most a pass takes
            plain = settings.Shading(cosine=cosine, specular_aa="off")
            sources = object_sources(prepared, 12, LEVELS, plain, vertex, target)
            programs[f"object-{model}-{cosine}"] = sources["object"]
            programs[f"transfer-{model}-{cosine}"] = sources["transfer"]
        # specular anti-aliasing (both targets), each variant. Per-sample shading
        # (GL_ARB_gpu_shader5's `sample` qualifier) is desktop-only and beyond glslang's
        # partial support of that extension: Mesa compiles it in tests/render/test_gl.py.
        for aa in ("taps", "full", "lobe"):
            shading = settings.Shading(cosine="accurate", specular_aa=aa)
            sources = object_sources(prepared, 12, LEVELS, shading, settings.Sampling(), target)
            programs[f"object-{model}-specular-aa-{aa}"] = sources["object"]
    programs["floor"] = floor_sources(target)
    # composite and blit: the AR composite over a camera frame and the live window's quads
    for name in ("depth", "coverage", "display", "composite", "blit"):
        programs[name] = shaders.assemble(name, target)
    # the adaptive supersampling's stages (the web page compiles them too)
    for stage in refine.STAGES:
        programs[f"refine-{stage}"] = shaders.assemble(
            "refine", target, refine.stage_defines(stage)
        )
    if target == "gl330":
        # the desktop resolve with occlusion edges reads the multisampled depth (sampler2DMS,
        # which GLSL ES 3.00 lacks; the web page keeps the plain resolve)
        edges = {"OCCLUSION_EDGES": 1, "COVER_SAMPLES": 4}
        programs["coverage-occlusion-edges"] = shaders.assemble("coverage", target, edges)
    programs["display-photo"] = shaders.assemble("display", target, {"BACKGROUND_MAP": 1})
    programs["display-passthrough"] = shaders.assemble("display", target, {"PASSTHROUGH": 1})
    programs["backdrop"] = shaders.assemble("backdrop", target, {"LEVELS": LEVELS})
    return programs


def _body(text: str) -> str:
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("//"))
    return "\n".join(lines[start:])


def test_both_targets_share_the_sources():
    defines = {"FLOOR_FADE": "0.25"}
    desktop = shaders.assemble("floor", "gl330", defines)
    es = shaders.assemble("floor", "es300", defines)
    assert set(desktop) == set(es) == {"vertex", "fragment"}
    for stage in desktop:
        assert desktop[stage].startswith("#version 330 core\n#define FLOOR_FADE 0.25\n")
        assert es[stage].startswith("#version 300 es\n#define FLOOR_FADE 0.25\n")
        assert "precision highp sampler2DArray;" in es[stage]
        assert "precision" not in desktop[stage]
        # the same modules after the header, snippets filled in
        assert _body(desktop[stage]) == _body(es[stage])
        assert "//@" not in desktop[stage]
    assert "floor_ratio_grid" in desktop["fragment"]
    transfer = shaders.object_snippets("material_ggx.glsl", 3, program="transfer")
    assert set(shaders.assemble("transfer", snippets=transfer)) == {"vertex"}  # feedback only


def test_bad_input():
    with pytest.raises(ValueError, match="target must be"):
        shaders.assemble("object", "gles2")
    with pytest.raises(ValueError, match="program must be"):
        shaders.assemble("teapot")


def test_every_marker_filled_and_every_snippet_used():
    # reference: the //@ markers written in shaders/object.frag and object.vert
    snippets = shaders.object_snippets("material_ggx.glsl", 3)
    assert set(snippets) == shaders.markers("object")
    assert "//@SSDF" in snippets and "//@COEFFICIENT_ATTRIBUTES" not in snippets
    assert "//@" not in "".join(shaders.assemble("object", snippets=snippets).values())
    missing = dict(snippets)
    del missing["//@SSDF"]
    with pytest.raises(ValueError, match=r"missing \['//@SSDF'\]"):
        shaders.assemble("object", snippets=missing)
    with pytest.raises(ValueError, match=r"not in its modules \['//@SSFD'\]"):
        shaders.assemble("object", snippets={**snippets, "//@SSFD": ""})  # a misspelt one
    with pytest.raises(ValueError, match="missing"):
        shaders.assemble("transfer")


@pytest.mark.parametrize("target", shaders.TARGETS)
def test_every_program_compiles(tmp_path, target):
    if GLSLANG is None:
        pytest.skip("glslangValidator not found (Debian glslang-tools; `make` installs it)")
    paths = []
    for name, stages in _every_program(target).items():
        for stage, text in stages.items():
            paths.append(tmp_path / f"{name}.{'vert' if stage == 'vertex' else 'frag'}")
            paths[-1].write_text(text)
    assert len(paths) > 30
    # one run for all files: it names each file and exits non-zero if any fails
    out = subprocess.run([GLSLANG, *map(str, paths)], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout[-4000:]


def test_glslang_rejects_what_es_forbids(tmp_path):
    """The check above can fail: the validator refuses ES code without a float precision
    and an implicit int → float, both legal in desktop GLSL 3.30."""
    if GLSLANG is None:
        pytest.skip("glslangValidator not found (Debian glslang-tools; `make` installs it)")
    body = "out vec4 c;\nvoid main() { float x = 1; c = vec4(x); }\n"
    for version, ok in (("330 core", True), ("300 es", False)):
        path = tmp_path / f"t{version[:3]}.frag"
        path.write_text(f"#version {version}\n{body}")
        out = subprocess.run([GLSLANG, str(path)], capture_output=True, text=True)
        assert (out.returncode == 0) == ok, out.stdout


@pytest.mark.gl
def test_context_manager_releases_every_gl_object():
    """``with GLRenderer(...) as r`` releases every GL object the renderer made."""
    from prtar.render.camera import Camera
    from prtar.render.gl import GLRenderer
    from tests.render.test_gl import _context_or_skip, _light, _materials, _scene

    ctx = _context_or_skip()
    scene, light = _scene(), _light()
    lo, hi = scene.vertices.min(axis=0), scene.vertices.max(axis=0)
    camera = Camera.orbit(35, 30, 0.7, target=(lo + hi) / 2, width=48, height=36)
    with GLRenderer(scene, light, _materials()["ggx"], 48, 36, ctx=ctx) as renderer:
        out = renderer.render(camera)
        owned = renderer.resources.objects
    assert out["alpha"].max() == 1.0 and np.isfinite(out["color"]).all()
    assert len(owned) > 20
    assert all(type(obj.mglo).__name__ == "InvalidObject" for obj in owned)
    assert renderer.resources.objects == ()
    ctx.release()
