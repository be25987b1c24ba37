"""A :class:`~prtar.materials.material.MetallicRoughness` from a glTF 2.0 material dict, its
textures and their samplers (the asset keeps these per part, ``prtar.visibility.mesh``)."""

from __future__ import annotations

import numpy as np

from prtar.materials.material import MetallicRoughness


def _texture_for(textures: dict, slot: str, info) -> np.ndarray | None:
    """Find a slot's texture: by the glTF texture ``index`` or by a slot name."""
    if not textures:
        return None
    names = {
        "baseColorTexture": ("baseColorTexture", "baseColor", "base_color"),
        "metallicRoughnessTexture": (
            "metallicRoughnessTexture",
            "metallicRoughness",
            "metallic_roughness",
        ),
        "normalTexture": ("normalTexture", "normal"),
        "emissiveTexture": ("emissiveTexture", "emissive"),
    }[slot]
    for name in names:
        if name in textures:
            return np.asarray(textures[name])
    if isinstance(info, dict) and "index" in info:
        for key in (info["index"], str(info["index"])):
            if key in textures:
                return np.asarray(textures[key])
    return None


#: glTF material texture slot → the :class:`MetallicRoughness` texture (``gpu_textures``) name
GLTF_TEXTURES = {
    "baseColorTexture": "base_color",
    "metallicRoughnessTexture": "metallic_roughness",
    "normalTexture": "normal",
    "emissiveTexture": "emissive",
}


def from_gltf(
    material: dict | None, textures: dict | None = None, samplers: dict | None = None
) -> MetallicRoughness:
    """A :class:`MetallicRoughness` from a glTF 2.0 material.

    ``emissiveFactor`` (linear RGB) times the sRGB emissive texture is emitted radiance
    (glTF: an emissive texture alone emits nothing, its factor defaults to 0).

    Parameters
    ----------
    material : dict, optional
        The glTF material object (``{"pbrMetallicRoughness": {...}, "normalTexture":
        {...}}``) or its ``pbrMetallicRoughness`` part flattened into the top level; missing
        factors take glTF's defaults (base colour 1, metallic 1, roughness 1). None: glTF's
        default material.
    textures : dict, optional
        Images (h, w, c) uint8 keyed by slot name (``baseColorTexture`` / ``baseColor``,
        ``metallicRoughnessTexture`` / ``metallicRoughness``, ``normalTexture`` /
        ``normal``, ``emissiveTexture`` / ``emissive``) or by the glTF texture index the
        slot refers to.
    samplers : dict, optional
        glTF sampler objects (``wrapS``, ``wrapT``, ``magFilter``) keyed by slot name
        (``prtar.visibility.mesh.Part.samplers``); a slot without one repeats, bilinear.

    Returns
    -------
    MetallicRoughness
    """
    material = dict(material or {})
    pbr = dict(material.get("pbrMetallicRoughness", {}))
    for key in (
        "baseColorFactor",
        "metallicFactor",
        "roughnessFactor",
        "baseColorTexture",
        "metallicRoughnessTexture",
    ):
        if key in material and key not in pbr:
            pbr[key] = material[key]
    normal_info = material.get("normalTexture")
    textures = textures or {}
    normal = (
        _texture_for(textures, "normalTexture", normal_info)
        if normal_info or ("normalTexture" in textures or "normal" in textures)
        else None
    )
    return MetallicRoughness(
        base_color=pbr.get("baseColorFactor", (1.0, 1.0, 1.0, 1.0)),
        metallic=pbr.get("metallicFactor", 1.0),
        roughness=pbr.get("roughnessFactor", 1.0),
        base_color_texture=_texture_for(textures, "baseColorTexture", pbr.get("baseColorTexture")),
        metallic_roughness_texture=_texture_for(
            textures, "metallicRoughnessTexture", pbr.get("metallicRoughnessTexture")
        ),
        normal_texture=normal,
        normal_scale=float((normal_info or {}).get("scale", 1.0)),
        emissive_factor=material.get("emissiveFactor", (0.0, 0.0, 0.0)),
        emissive_texture=_texture_for(textures, "emissiveTexture", material.get("emissiveTexture")),
        samplers={GLTF_TEXTURES[k]: v for k, v in (samplers or {}).items() if k in GLTF_TEXTURES},
    )
