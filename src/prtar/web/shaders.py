"""The web viewer's shaders: GLSL ES 3.00 of the GL renderer's own programs.

Every program the page runs is one the desktop renderer (``prtar.render.gl``) runs, made by
the same functions from the same files in ``prtar/render/gl/shaders/`` — the object pass by
``objects.object_sources``, the floor by ``floor.floor_sources``, the rest by
``shaders.assemble`` — with the target ``"es300"`` instead of ``"gl330"`` (``#version 300
es`` and precision qualifiers: ``prtar.render.gl.shaders``). The page compiles them as
three.js ``RawShaderMaterial``\\ s:

- ``object``: per-pixel PRT shading (diffuse per pixel, as ``prtar render`` draws), its lobes
  widened by the normal's spread over the pixel (specular AA);
- ``object_plain``: the same without specular AA, the refinement's sub-pixel shading;
- ``floor``: the floor quad looking the per-light RGB ratio grid up (the page computes the
  grid from the asset's occlusion runs and the light's floor weights, ``web/src/floor.js``);
- ``depth``: depth only (the floor pass's occlusion by the object) and coverage;
- ``coverage``: coverage anti-aliasing (one shading per pixel, multisampled coverage), what
  the GL renderer does on a software rasteriser;
- ``refine_stats``, ``refine_total``, ``refine_mask``, ``refine_depth``, ``refine_resolve``:
  the adaptive supersampling's five stages (``prtar.render.gl.refine``, ``refine.frag``);
- ``display``: composite and sRGB encoding; ``display_photo`` the same over a photo;
  ``display_passthrough`` for WebXR immersive-ar (the camera feed behind, through α).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from prtar.render import settings
from prtar.render.gl import refine, shaders
from prtar.render.gl.floor import floor_sources
from prtar.render.gl.objects import coefficient_groups, object_sources


def programs(
    coefficient_count: int,
    with_floor: bool,
    prepared_material: dict | list,
    levels: int,
    cosine: str,
) -> dict[str, dict[str, str]]:
    """Every program the page compiles: name → {vertex, fragment} GLSL ES 3.00 sources.

    coefficient_count : K of the asset;  with_floor : whether it has floor receivers
    prepared_material : ``prtar.render.gl.materials.prepare(material)``, or a list of them, one
        per part: the first part's object program is ``object``, part i's ``object_i``
    levels : the light's number of prefiltered levels;  cosine : "sg" | "accurate"
    """
    groups = coefficient_groups(int(coefficient_count))
    prepared = prepared_material if isinstance(prepared_material, list) else [prepared_material]
    out = {}
    # the page's settings (settings.WEB: it always anti-aliases, widening the lobes as
    # GLRenderer does then), resolved as for a GPU: the browser decides coverage or MSAA
    web, sampling = settings.resolve(
        dataclasses.replace(settings.WEB.shading, cosine=cosine),
        settings.WEB.sampling,
        settings.Device(software=False),
    )
    # the refinement's sub-samples are the footprint: no specular AA (RefinePass.refine)
    plain = dataclasses.replace(web, specular_aa=settings.SpecularAA.OFF)
    for i, mat in enumerate(prepared):
        objects = object_sources(mat, groups, levels, web, sampling, "es300")
        out[object_program(i)] = objects["object"]
        out[object_program(i, plain=True)] = object_sources(
            mat, groups, levels, plain, sampling, "es300"
        )["object"]
    if with_floor:
        out["floor"] = floor_sources("es300")
    for name in ("depth", "coverage", "display"):
        out[name] = shaders.assemble(name, "es300")
    for stage in refine.STAGES:
        out[f"refine_{stage}"] = shaders.assemble("refine", "es300", refine.stage_defines(stage))
    out["display_photo"] = shaders.assemble("display", "es300", {"BACKGROUND_MAP": 1})
    out["display_passthrough"] = shaders.assemble("display", "es300", {"PASSTHROUGH": 1})
    out["backdrop"] = shaders.assemble("backdrop", "es300", {"LEVELS": int(levels)})
    return out


def object_program(part: int, plain: bool = False) -> str:
    """The name of part ``part``'s object program in :func:`programs` (``plain``: the one
    without specular AA)."""
    name = "object_plain" if plain else "object"
    return name if part == 0 else f"{name}_{part}"


def refine_settings() -> dict[str, float | int]:
    """The refinement's constants as the page reads them (``scene.json`` ``refine``): the
    desktop renderer's own (``prtar.render.gl.refine``), so both refine the same pixels."""
    return {
        "threshold": float(refine.THRESHOLD),
        "same_surface": float(refine.SAME_SURFACE),
        "factor": int(refine.FACTOR),
        "max_tile": int(refine.MAX_TILE),
        "stats_block": int(refine.STATS_BLOCK),
    }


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
