"""The web viewer's shaders: GLSL ES 3.00 made from the GL renderer's own sources.

Every program the page runs is one the desktop renderer (``prtar.render.gl``) runs, from the
same files in ``prtar/render/gl/shaders/`` with the same generated snippets
(``prtar.render.gl.layout``) and material snippet (``prtar.render.gl.materials``); only the
header differs (``#version 300 es`` and precision qualifiers instead of ``#version 330
core``). The page compiles them as three.js ``RawShaderMaterial``\\ s:

- ``object``: object.vert + common/object.frag — per-pixel PRT shading (diffuse per pixel,
  as ``prtar render`` draws);
- ``floor_ratio``: fullscreen_map.vert + common/floor.frag with ``FLOOR_MAP`` — the floor's
  shadow ratio, once per light, on a map ``FLOOR_MAP_SCALE`` times finer than the grid;
- ``floor``: floor.vert + floor_lookup.frag — the floor quad looking that map up;
- ``coverage``: fullscreen.vert + coverage.frag — coverage anti-aliasing (one shading per
  pixel, multisampled coverage), what the GL renderer does on a software rasteriser;
- ``display``: fullscreen.vert + display.frag — composite and sRGB encoding.
"""

from __future__ import annotations

import numpy as np

from prtar.render.gl import layout
from prtar.render.gl import materials as glmat
from prtar.render.gl.renderer import MAX_LOBES, SHADER_DIR

#: the GL renderer's default floor map scale (GLRenderer's ``floor_map``), which `prtar
#: render` uses; the page evaluates the same map
FLOOR_MAP_SCALE = 4

#: GLSL ES 3.00 has no default float precision in fragment shaders and none for
#: sampler2DArray; highp everywhere keeps the desktop renderer's 32-bit arithmetic
ES_HEADER = (
    "#version 300 es",
    "precision highp float;",
    "precision highp int;",
    "precision highp sampler2D;",
    "precision highp sampler2DArray;",
    "precision highp samplerCube;",
)


def _source(name: str) -> str:
    return (SHADER_DIR / name).read_text()


def assemble_es(body: str, defines: dict[str, object], snippets: dict[str, str]) -> str:
    """One GLSL ES 3.00 shader from a source body, its defines and its snippets."""
    for marker, code in snippets.items():
        body = body.replace(marker, code)
    header = list(ES_HEADER) + [f"#define {k} {v}" for k, v in defines.items()]
    return "\n".join(header) + "\n" + body


def object_program(groups: int, material_shader: str, defines: dict) -> dict[str, str]:
    """The object pass (as ``GLRenderer._build_object`` with diffuse="pixel")."""
    snippets = layout.glsl_coefficients(groups)
    snippets["//@SSDF"] = layout.glsl_ssdf("ssdf_at", groups, "v_c")
    snippets["//@PREFILTERED"] = _source("prefiltered.glsl")
    snippets["//@MATERIAL"] = _source("material_common.glsl") + _source(material_shader)
    snippets["//@DIFFUSE"] = _source("diffuse.glsl")
    common = _source("common.glsl")
    return {
        "vertex": assemble_es(_source("object.vert"), defines, snippets),
        "fragment": assemble_es(common + _source("object.frag"), defines, snippets),
    }


def floor_programs(groups: int) -> dict[str, dict[str, str]]:
    """The floor ratio map pass and the floor quad (as ``GLRenderer._build_floor``)."""
    from prtar.render.shading import FLOOR_FADE

    snippets = {
        "//@FLOOR_SSDF": "vec4 "
        + ", ".join(f"fc{i}" for i in range(groups))
        + ";\n"
        + layout.glsl_ssdf("floor_ssdf_at", groups, "fc"),
        "//@FLOOR_COEFFICIENTS": " ".join(
            f"fc{i} = texture(floor_coefficients, vec3(grid, {i}.0));" for i in range(groups)
        ),
    }
    defines = {"MAX_LOBES": MAX_LOBES, "FLOOR_MAP": 1, "FLOOR_FADE": repr(float(FLOOR_FADE))}
    frag = assemble_es(_source("common.glsl") + _source("floor.frag"), defines, snippets)
    return {
        "floor_ratio": {
            "vertex": assemble_es(_source("fullscreen_map.vert"), defines, {}),
            "fragment": frag,
        },
        "floor": {
            "vertex": assemble_es(_source("floor.vert"), defines, {}),
            "fragment": assemble_es(_source("floor_lookup.frag"), defines, {}),
        },
    }


def fullscreen_program(fragment: str) -> dict[str, str]:
    """A fullscreen pass: fullscreen.vert + ``fragment`` (display.frag, coverage.frag)."""
    return {
        "vertex": assemble_es(_source("fullscreen.vert"), {}, {}),
        "fragment": assemble_es(_source(fragment), {}, {}),
    }


def programs(
    coefficient_count: int,
    floor_coefficient_count: int | None,
    prepared_material: dict,
    levels: int,
    cosine: str,
) -> dict[str, dict[str, str]]:
    """Every program the page compiles: name → {vertex, fragment} GLSL ES 3.00 sources.

    coefficient_count : K of the asset;  floor_coefficient_count : Kf, None without a floor
    prepared_material : ``prtar.render.gl.materials.prepare(material)``
    levels : the light's number of prefiltered levels;  cosine : "sg" | "accurate"
    """
    defines = {
        "MAX_LOBES": MAX_LOBES,
        "LEVELS": int(levels),
        "COSINE_ACCURATE": int(cosine == "accurate"),
        "DIFFUSE_PER_VERTEX": 0,
    }
    defines.update(prepared_material["defines"])
    out = {
        "object": object_program(_groups(coefficient_count), prepared_material["shader"], defines)
    }
    if floor_coefficient_count is not None:
        out.update(floor_programs(_groups(floor_coefficient_count)))
    out["display"] = fullscreen_program("display.frag")
    out["coverage"] = fullscreen_program("coverage.frag")
    return out


def _groups(count: int) -> int:
    return max(1, -(-int(count) // 4))


def material_uniforms(prepared_material: dict) -> dict[str, object]:
    """The prepared material's uniforms as JSON values (arrays flattened to lists)."""
    out = {}
    for name, value in prepared_material["uniforms"].items():
        if isinstance(value, np.ndarray):
            out[name] = [float(v) for v in np.asarray(value, np.float32).ravel()]
        elif isinstance(value, tuple | list):
            out[name] = [float(v) for v in value]
        elif isinstance(value, int | np.integer) and not isinstance(value, bool):
            out[name] = int(value)
        else:
            out[name] = float(value)
    return out


__all__ = ["FLOOR_MAP_SCALE", "programs", "material_uniforms", "assemble_es", "glmat"]
