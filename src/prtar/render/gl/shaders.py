"""Shader modules and their assembly: one set of GLSL sources for desktop GL 3.30 core and for
GLSL ES 3.00 (WebGL2, e.g. a three.js ``RawShaderMaterial``).

The sources in ``shaders/`` are written in the common subset of the two languages (explicit
``float()`` conversions, no sampler arrays, no implicit int → float). A *program* is a vertex
and (except transform-feedback-only ones) a fragment stage, each a list of module files;
``//@NAME`` markers in them are filled with *snippets* (generated GLSL: the PCA coefficient
inputs, the SSDF reconstruction, the material). :func:`assemble` puts a header in front:

- ``"gl330"``: ``#version 330 core``, then the ``defines``;
- ``"es300"``: ``#version 300 es``, the ``defines``, then ``precision highp`` for float, int
  and every sampler type the modules use (ES gives ``sampler2DArray`` no default precision,
  and a fragment shader no default float precision).

Example (what the web viewer generates from)::

    from prtar.render.gl import shaders
    snippets = shaders.object_snippets("material_ggx.glsl", groups=3)
    src = shaders.assemble("object", "es300", defines={...}, snippets=snippets)
    src["vertex"], src["fragment"]

The defines each program needs are listed in :data:`DEFINES`; ``GLRenderer`` fills them
from the asset, light and material (``prtar.render.gl.objects``, ``prtar.render.gl.floor``).
"""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

from prtar.render.gl import layout

SHADER_DIR = Path(__file__).resolve().parent / "shaders"

#: the languages :func:`assemble` writes
TARGETS = ("gl330", "es300")

#: program → stage → module files, concatenated in order
PROGRAMS: dict[str, dict[str, tuple[str, ...]]] = {
    # object pass: per-pixel PRT shading (needs object_snippets)
    "object": {
        "vertex": ("object_options.glsl", "object.vert"),
        "fragment": ("object_options.glsl", "common.glsl", "object.frag"),
    },
    # per-vertex diffuse transfer, captured by transform feedback (object_snippets with
    # program="transfer"); no fragment stage
    "transfer": {"vertex": ("common.glsl", "transfer.vert")},
    # depth pre-pass and multisampled coverage
    "depth": {"vertex": ("depth.vert",), "fragment": ("depth.frag",)},
    # the floor quad: the per-light RGB ratio grid looked up bilinearly
    "floor": {"vertex": ("floor.vert",), "fragment": ("floor_fade.glsl", "floor.frag")},
    # coverage AA resolve: one shading per pixel × multisampled coverage
    "coverage": {"vertex": ("fullscreen.vert",), "fragment": ("coverage.frag",)},
    # adaptive supersampling: statistics, mask, fine depth, resolve, total (STAGE 1–5)
    "refine": {"vertex": ("fullscreen.vert",), "fragment": ("refine.frag",)},
    # the sRGB composite into a window
    "display": {
        "vertex": ("fullscreen.vert",),
        "fragment": ("color.glsl", "tone.glsl", "display.frag"),
    },
    # the AR composite over a camera frame (prtar.ar.compose)
    "composite": {
        "vertex": ("fullscreen.vert",),
        "fragment": ("color.glsl", "tone.glsl", "floor_fade.glsl", "composite.frag"),
    },
    # a textured rectangle in a window (prtar.ar.live)
    "blit": {"vertex": ("blit.vert",), "fragment": ("blit.frag",)},
    # the light's own map behind the object (the web page's ?background=hdri)
    "backdrop": {"vertex": ("fullscreen.vert",), "fragment": ("prefiltered.glsl", "backdrop.frag")},
}

#: the defines each program's modules read (``#if`` / array sizes)
DEFINES: dict[str, tuple[str, ...]] = {
    "object": (
        "MAX_LOBES",
        "LEVELS",
        "COSINE_ACCURATE",
        "DIFFUSE_PER_VERTEX",
        "SPECULAR_AA",  # 0 unless given
        "SPECULAR_AA_SHARED",  # 1 unless given: the taps share the centre's SSDF lookup
        "SPECULAR_AA_TAP_COUNT",  # 4 unless given; 1: one widened lobe
        "VISIBLE_PART",  # 1 unless given; 0: the light at each lobe's own axis
        "VISIBLE_SHIFT_RANGE",  # shading's constants of the lobes' visible part (floats)
        "VISIBLE_SHIFT_MAX",
        "SSDF_GRADIENT_STEP",
        "SAMPLE_SHADING",  # 0 unless given; 1 needs GL_ARB_gpu_shader5 (desktop)
        "SPECULAR_LOBES",
        "GGX_ROWS",  # ggx only
        "NORMAL_MAP",  # a glTF normal map (material_common.glsl)
        "EMISSIVE",  # glTF emission (material_common.glsl)
    ),
    "transfer": (
        "MAX_LOBES",
        "LEVELS",
        "COSINE_ACCURATE",
        "DIFFUSE_PER_VERTEX",
        "NORMAL_MAP",
        "EMISSIVE",
    ),
    "floor": ("FLOOR_FADE",),
    "depth": (),
    "coverage": ("OCCLUSION_EDGES", "COVER_SAMPLES"),  # 0 unless given; 1 needs sampler2DMS
    "refine": ("STAGE", "FACTOR", "STATS_BLOCK"),  # refine.stage_defines
    # optional: a photo texture instead of a colour; a passthrough (WebXR) output
    "display": ("BACKGROUND_MAP", "PASSTHROUGH"),
    "composite": (),
    "blit": (),
    "backdrop": ("LEVELS",),
}

_MARKER = re.compile(r"//@[A-Z][A-Z0-9_]*")

_PRECISION_TYPES = ("float", "int", "sampler2D", "sampler2DArray", "samplerCube")


@cache
def source(name: str) -> str:
    """The text of one module in ``shaders/``."""
    return (SHADER_DIR / name).read_text()


def header(
    target: str, defines: dict[str, object] | None = None, extensions: tuple[str, ...] = ()
) -> str:
    """The lines before a stage's modules: version, extensions, defines, (ES) precisions."""
    if target not in TARGETS:
        raise ValueError(f"target must be one of {TARGETS}, got {target!r}")
    lines = ["#version 330 core" if target == "gl330" else "#version 300 es"]
    lines += [f"#extension {name} : require" for name in extensions]
    lines += [f"#define {k} {v}" for k, v in (defines or {}).items()]
    if target == "es300":
        lines += [f"precision highp {t};" for t in _PRECISION_TYPES]
    return "\n".join(lines) + "\n"


def assemble(
    program: str,
    target: str = "gl330",
    defines: dict[str, object] | None = None,
    snippets: dict[str, str] | None = None,
    extensions: tuple[str, ...] = (),
) -> dict[str, str]:
    """The complete sources of one program for one language.

    Parameters
    ----------
    program : str
        A key of :data:`PROGRAMS`.
    target : str
        ``"gl330"`` or ``"es300"``.
    defines : dict, optional
        Name → value, written as ``#define name value`` after the version line.
    snippets : dict, optional
        ``//@MARKER`` → GLSL text substituted into the modules.
    extensions : tuple of str
        GLSL extensions the program requires (``#extension … : require``).

    Returns
    -------
    dict
        Stage (``"vertex"``, ``"fragment"``) → source text.
    """
    if program not in PROGRAMS:
        raise ValueError(f"program must be one of {sorted(PROGRAMS)}, got {program!r}")
    top = header(target, defines, extensions)
    snippets = snippets or {}
    wanted = markers(program)
    if set(snippets) != wanted:
        missing, unused = sorted(wanted - set(snippets)), sorted(set(snippets) - wanted)
        raise ValueError(
            f"{program}: snippets must fill exactly its markers; missing {missing}, "
            f"not in its modules {unused}"
        )
    out = {}
    for stage, modules in PROGRAMS[program].items():
        body = "".join(source(m) for m in modules)
        for marker, code in snippets.items():
            body = body.replace(marker, code)
        out[stage] = top + body
    return out


def markers(program: str) -> set[str]:
    """The ``//@MARKER``s in a program's modules (the snippets :func:`assemble` needs)."""
    return {
        m
        for modules in PROGRAMS[program].values()
        for name in modules
        for m in _MARKER.findall(source(name))
    }


def object_snippets(material_shader: str, groups: int, program: str = "object") -> dict:
    """Snippets of the object or the transfer program (those its modules mark).

    Parameters
    ----------
    material_shader : str
        The material's module (``prtar.render.gl.materials.SNIPPETS``).
    groups : int
        vec4s of SSDF PCA coefficients (K ≤ 4·groups).
    program : str
        ``"object"`` (the SSDF from the fragment varyings ``v_c``) or ``"transfer"`` (from
        the vertex attributes ``in_c``).

    Returns
    -------
    dict
        ``//@MARKER`` → GLSL text, for :func:`assemble`.
    """
    coefficient = {"object": "v_c", "transfer": "in_c"}[program]
    snippets = layout.glsl_coefficients(groups)
    snippets["//@SSDF"] = layout.glsl_ssdf("ssdf_at", groups, coefficient)
    snippets["//@PREFILTERED"] = source("prefiltered.glsl")
    snippets["//@MATERIAL"] = source("material_common.glsl") + source(material_shader)
    snippets["//@DIFFUSE"] = source("diffuse.glsl")
    return {k: v for k, v in snippets.items() if k in markers(program)}
