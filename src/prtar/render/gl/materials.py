"""GPU side of ``prtar.materials``: the GLSL snippet that shades a material, its uniforms and
textures, taken from the material's ``gpu_uniforms()`` / ``gpu_textures()``.

Each snippet (``shaders/material_*.glsl``) defines ``material_setup(uv)``,
``diffuse_albedo()`` and ``specular_lobe(k, n, o, …)`` exactly as the class's numpy
``diffuse_albedo`` / ``specular_lobes`` do (the formulas are in the class docstrings and
``prtar.materials.lobes``). Uniform ``m_<key>`` holds ``gpu_uniforms()[key]``; texture
``<name>`` is bound to ``m_<name>_map`` with the flag ``m_has_<name>``.

Samplers (glTF ``wrapS`` / ``wrapT``, ``magFilter``; ``material.gpu_samplers()``): each
texture is uploaded with its own filter and wrap (:func:`gl_wrap`): REPEAT as GL_REPEAT,
CLAMP_TO_EDGE as GL_CLAMP_TO_EDGE, and MIRRORED_REPEAT as a mirror of the coordinate in the
shader (``material_common.glsl``'s ``mirror_uv``, flag ``m_<name>_mirror`` per axis) before a
GL_CLAMP_TO_EDGE lookup. That is GL's MIRRORED_REPEAT texel for texel — both filters are
symmetric about a texel edge, so reflecting the coordinate about u = 1 (or 0) and clamping
picks the same texels with the same weights as table 8.20's reflected texel indices — and
moderngl sets only REPEAT or CLAMP_TO_EDGE (``Texture.repeat_x`` / ``Sampler.repeat_x`` are
booleans): GL_MIRRORED_REPEAT itself would need a raw ``glTexParameteri`` from outside
moderngl. The web page runs the same shaders (GLSL ES 3.00) with the same sampler states.
"""

from __future__ import annotations

import numpy as np

from prtar.errors import PrtarError
from prtar.materials.texture import MIRRORED_REPEAT, REPEAT, Sampler

#: models the GL renderer shades, and their snippet
SNIPPETS = {
    "blinn-phong": "material_blinn_phong.glsl",
    "svbrdf": "material_blinn_phong.glsl",
    "cook-torrance": "material_cook_torrance.glsl",
    "ggx": "material_ggx.glsl",
    "ward": "material_anisotropic.glsl",
    "ashikhmin-shirley": "material_anisotropic.glsl",
    "lafortune": "material_lafortune.glsl",
}
#: sampler names each snippet declares (every one gets a texture, a 1×1 stand-in if unused,
#: so no two sampler types ever share a texture unit)
SAMPLERS = {
    "material_blinn_phong.glsl": ("exponent_map", "kd_map", "ks_map"),
    "material_cook_torrance.glsl": (),
    "material_ggx.glsl": ("base_color", "metallic_roughness"),
    "material_anisotropic.glsl": (),
    "material_lafortune.glsl": (),
}


def _map_name(name: str) -> str:
    return f"m_{name}" if name.endswith("_map") else f"m_{name}_map"


def _flag_name(name: str) -> str:
    return f"m_has_{name}"


def mirror_name(glsl_map: str) -> str:
    """The mirror flag uniform of a sampler uniform.

    Parameters
    ----------
    glsl_map : str
        ``m_<name>_map``.

    Returns
    -------
    str
        ``m_<name>_mirror``.
    """
    return glsl_map.removesuffix("_map") + "_mirror"


def gl_wrap(sampler: Sampler) -> dict:
    """The GL state of a texture sampled through ``sampler`` (module docstring): repeat_x,
    repeat_y (GL_REPEAT, else GL_CLAMP_TO_EDGE), nearest (GL_NEAREST both ways, else
    GL_LINEAR: no mipmaps) and mirror (the shader's per-axis mirror flags, 1.0 or 0.0)."""
    return {
        "repeat_x": sampler.wrap_s == REPEAT,
        "repeat_y": sampler.wrap_t == REPEAT,
        "nearest": bool(sampler.nearest),
        "mirror": (
            float(sampler.wrap_s == MIRRORED_REPEAT),
            float(sampler.wrap_t == MIRRORED_REPEAT),
        ),
    }


def prepare(material) -> dict:
    """What the GL object pass needs of a material: its shader module, defines, uniforms and
    textures.

    Parameters
    ----------
    material : Material
        A material the GL renderer shades (its ``model`` in :data:`SNIPPETS`).

    Returns
    -------
    dict
        ``shader``, ``defines``, ``uniforms`` {glsl name: value}, ``textures``
        {glsl name: (h, w, c) array}, ``samplers`` {glsl name: ``texture.Sampler``} — each
        texture's; a stand-in's the default.
    """
    model = getattr(material, "model", None)
    if model not in SNIPPETS:
        raise PrtarError(
            f"the GL renderer does not shade {model or type(material).__name__!r} materials "
            f"(it does: {', '.join(sorted(SNIPPETS))}); use the reference renderer"
        )
    shader = SNIPPETS[model]
    params = dict(material.gpu_uniforms())
    textures = {k: np.asarray(v, np.float32) for k, v in material.gpu_textures().items()}
    gpu_samplers = material.gpu_samplers() if hasattr(material, "gpu_samplers") else {}
    defines = {"SPECULAR_LOBES": int(getattr(material, "lobe_count", 1))}
    uniforms: dict[str, object] = {}
    if model in ("blinn-phong", "svbrdf"):
        uniforms["m_kd"] = tuple(params["kd"])
        uniforms["m_ks"] = tuple(params["ks"])
        uniforms["m_exponent"] = float(params.get("exponent", 1.0))
        normalization = params.get("normalization", "energy")
        if model == "blinn-phong":
            # norm_factor = (n + 2) / divisor at the material's constant exponent
            divisor = (params["exponent"] + 2.0) / params["norm_factor"]
        else:
            divisor = 8.0 * np.pi if normalization == "energy" else 2.0 * np.pi
        uniforms["m_norm_divisor"] = float(divisor)
        uniforms["m_n_min"] = float(params.get("n_min", 1.0))
        uniforms["m_n_max"] = float(params.get("n_max", 1.0))
    elif model == "cook-torrance":
        for key in ("kd", "ks", "f0"):
            uniforms[f"m_{key}"] = tuple(params[key])
        for key in ("m", "ndf_scale", "denominator"):
            uniforms[f"m_{key}"] = float(params[key])
    elif model == "ggx":
        rough = np.asarray(params["ggx_roughness"], dtype=float)
        s = np.asarray(params["ggx_scaled_sharpness"], dtype=np.float32)
        a = np.asarray(params["ggx_scaled_amplitude"], dtype=np.float32)
        rows, k = s.shape
        pad = np.zeros((rows, 3), np.float32)
        s3, a3 = pad.copy(), pad.copy()
        s3[:, :k], a3[:, :k] = s, a
        defines["GGX_ROWS"] = rows
        defines["SPECULAR_LOBES"] = k
        uniforms["m_base_color"] = tuple(float(v) for v in params["base_color"])
        uniforms["m_metallic"] = float(params["metallic"])
        uniforms["m_roughness"] = float(params["roughness"])
        uniforms["m_dielectric_f0"] = float(params["dielectric_f0"])
        uniforms["m_ggx_sharpness"] = s3
        uniforms["m_ggx_amplitude"] = a3
        uniforms["m_ggx_range"] = (float(rough[0]), float(rough[-1]))
    elif model in ("ward", "ashikhmin-shirley"):
        uniforms["m_kd"] = tuple(params["kd"])
        uniforms["m_ks"] = tuple(params["ks"])
        uniforms["m_local_axes"] = np.asarray(params["local_axes"], np.float32)
        uniforms["m_local_sharpness"] = np.asarray(params["local_sharpness"], np.float32)
        uniforms["m_local_amplitude"] = np.asarray(params["local_amplitude"], np.float32)
        defines["SPECULAR_LOBES"] = len(params["local_sharpness"])
        uniforms["m_ashikhmin"] = int(model == "ashikhmin-shirley")
        for key in ("alpha_x", "alpha_y", "nu", "nv"):
            uniforms[f"m_{key}"] = float(params.get(key, 1.0))
        uniforms["m_f0"] = tuple(params.get("f0", (0.0, 0.0, 0.0)))
    elif model == "lafortune":
        uniforms["m_kd"] = tuple(params["kd"])
        uniforms["m_ks"] = tuple(params["ks"])
        uniforms["m_lobes"] = np.asarray(params["lobes"], np.float32).reshape(-1, 4)
        defines["SPECULAR_LOBES"] = len(uniforms["m_lobes"])
    glsl_textures = {}
    glsl_samplers = {}
    # a glTF normal map (MetallicRoughness): material_common.glsl's perturb_normal, the
    # GLSL of prtar.materials.texture.perturb_normals, on the interpolated glTF tangents
    normal_map = getattr(material, "normal_texture", None)
    defines["NORMAL_MAP"] = int(normal_map is not None)
    if normal_map is not None:
        uniforms["m_normal_scale"] = float(material.normal_scale)
        data = np.asarray(normal_map, np.float32)
        glsl_textures["m_normal_map"] = data[..., None] if data.ndim == 2 else data
        glsl_samplers["m_normal_map"] = gpu_samplers.get("normal", Sampler())
    # glTF emission (MetallicRoughness): material_common.glsl's material_emission
    emissive = np.asarray(params.get("emissive_factor", (0.0, 0.0, 0.0)), dtype=float)
    defines["EMISSIVE"] = int(bool(np.any(emissive > 0)))
    if defines["EMISSIVE"]:
        uniforms["m_emissive_factor"] = tuple(float(v) for v in emissive)
        data = textures.get("emissive")
        uniforms["m_has_emissive"] = int(data is not None)
        data = np.ones((1, 1, 3), np.float32) if data is None else data
        glsl_textures["m_emissive_map"] = data[..., None] if data.ndim == 2 else data
        glsl_samplers["m_emissive_map"] = gpu_samplers.get("emissive", Sampler())
    for name in SAMPLERS[shader]:
        data = textures.get(name)
        uniforms[_flag_name(name)] = int(data is not None)
        if data is None:
            data = np.ones((1, 1, 1), np.float32)
        elif data.ndim == 2:
            data = data[..., None]
        glsl_textures[_map_name(name)] = data
        glsl_samplers[_map_name(name)] = gpu_samplers.get(name, Sampler())
    for glsl_map, sampler in glsl_samplers.items():
        uniforms[mirror_name(glsl_map)] = gl_wrap(sampler)["mirror"]
    return {
        "shader": shader,
        "defines": defines,
        "uniforms": uniforms,
        "textures": glsl_textures,
        "samplers": glsl_samplers,
    }
