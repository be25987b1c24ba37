"""GPU side of ``prtar.materials``: which GLSL snippet shades a material, and its uniforms and
textures. Each snippet defines ``diffuse_albedo``, ``shading_normal`` and ``specular_lobe``
exactly as the material's numpy ``diffuse_albedo`` / ``specular_lobes`` do."""

from __future__ import annotations

import numpy as np


def prepare(material, asset) -> dict:
    """→ dict(shader: snippet file name, uniforms: {name: value}, textures: {name: (h, w, c)})"""
    kd = np.broadcast_to(np.asarray(getattr(material, "kd", 0.8), float), (3,))
    ks = np.broadcast_to(np.asarray(getattr(material, "ks", 0.04), float), (3,))
    exponent = float(getattr(material, "exponent", 50.0))
    return {
        "shader": "material_blinn_phong.glsl",
        "uniforms": {
            "material_kd": tuple(kd),
            "material_ks": tuple(ks),
            "material_exponent": exponent,
            "material_has_albedo_map": 0,
            "material_has_exponent_map": 0,
        },
        # every sampler the snippet declares gets a texture (a 1×1 stand-in when unused), so
        # no two sampler types ever share a texture unit
        "textures": {
            "material_albedo_map": np.ones((1, 1, 3), np.float32),
            "material_exponent_map": np.ones((1, 1, 1), np.float32),
        },
    }
