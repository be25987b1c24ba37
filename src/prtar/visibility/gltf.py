"""The glTF JSON prtar reads beside trimesh, which drops it: ``KHR_texture_transform``, texture
samplers, ``TANGENT`` attributes (renamed so that trimesh keeps them), and which texture
images a material names. Only the JSON of a ``.gltf`` or ``.glb`` file is read here; the mesh
itself is trimesh's (``prtar.visibility.mesh``)."""

from __future__ import annotations

import json
import struct
import warnings

import numpy as np

from prtar.errors import PrtarError, PrtarWarning
from prtar.materials.texture import Sampler

#: glTF texture slots kept with the asset. occlusionTexture is read and kept but not applied:
#: it is baked ambient occlusion, which the SSDF visibility already accounts for (applying
#: both would darken creases twice).
_TEXTURE_SLOTS = (
    "baseColorTexture",
    "metallicRoughnessTexture",
    "normalTexture",
    "occlusionTexture",
    "emissiveTexture",
)


def _glb_json(raw: bytes) -> tuple[dict, int] | None:
    """A GLB's JSON chunk, parsed, and its length in bytes; None when ``raw`` is no GLB with a
    JSON first chunk (or it does not parse)."""
    if raw[:4] != b"glTF" or len(raw) < 20:
        return None
    length, kind = struct.unpack_from("<II", raw, 12)
    if kind != 0x4E4F534A:
        return None
    try:
        return json.loads(raw[20 : 20 + length]), length
    except ValueError:
        return None


def gltf_document(path) -> dict:
    """The glTF JSON of a ``.gltf`` or ``.glb`` file, the one reader of it (trimesh drops what
    prtar reads here: ``KHR_texture_transform``, samplers, ``TANGENT``); {} when there is none
    to parse (trimesh's own reading then says what is wrong)."""
    raw = open(path, "rb").read()
    glb = _glb_json(raw)
    if glb is not None:
        doc = glb[0]
    else:
        try:
            doc = json.loads(raw)
        except ValueError:
            return {}
    return doc if isinstance(doc, dict) else {}


def _material_textures(material: dict) -> list[tuple[str, dict]]:
    """A glTF material's texture slots that it fills: (slot name, textureInfo), base colour
    first, in :data:`_TEXTURE_SLOTS`' order."""
    pbr = material.get("pbrMetallicRoughness", {})
    out = []
    for slot in _TEXTURE_SLOTS:
        info = (pbr if slot in ("baseColorTexture", "metallicRoughnessTexture") else material).get(
            slot
        )
        if isinstance(info, dict):
            out.append((slot, info))
    return out


def _named(path, material: dict, index: int, what: str) -> bool:
    """Whether a material has a name its parts can be matched by (trimesh names geometry's
    materials by the glTF name); warns that ``what`` is not applied when it has none."""
    if "name" in material:
        return True
    warnings.warn(
        f"{path}: unnamed material {index} has {what} prtar cannot match to its parts; "
        "it is not applied",
        PrtarWarning,
        stacklevel=4,
    )
    return False


def _check_textures_loaded(path, doc: dict, material_name, textures: dict) -> None:
    """PrtarError when the glTF material ``material_name`` names a texture whose image did not
    load (trimesh drops an image it cannot find or decode without a word, which would draw
    the part without it)."""
    if not doc or material_name is None:
        return
    for material in doc.get("materials", []):
        if not isinstance(material, dict) or material.get("name") != material_name:
            continue
        for slot, info in _material_textures(material):
            if slot in textures:
                continue
            image = "its image"
            try:
                source = doc["textures"][info["index"]]["source"]
                uri = doc["images"][source].get("uri")
                image = f"image {uri!r}" if uri and not uri.startswith("data:") else image
            except (KeyError, IndexError, TypeError, AttributeError):
                pass
            raise PrtarError(
                f"material {material_name!r}: {slot}'s {image} could not be read (missing or "
                "not a PNG/JPEG file?)",
                path,
            )


def texture_transforms(path, doc: dict | None = None) -> dict[str, np.ndarray]:
    """glTF material name → the (3, 3) ``KHR_texture_transform`` of its base-colour texture
    (trimesh ignores the extension). Only the glTF JSON is read (``doc``: the file's
    :func:`gltf_document`, read here when None).

    Per the extension: uv' = T R S uv with T the offset, R = [[cos r, sin r], [−sin r, cos r]]
    the rotation r (radians) and S the scale, in glTF's texture space (v down). Materials whose
    textures disagree on the transform warn and use the base colour's.

    Parameters
    ----------
    path : str or os.PathLike
        The glTF or GLB file.
    doc : dict, optional
        Its :func:`gltf_document` (read here when None).

    Returns
    -------
    dict
        Material name → (3, 3) float.
    """
    doc = gltf_document(path) if doc is None else doc
    out = {}
    for i, material in enumerate(doc.get("materials", [])):
        found = [
            t.get("extensions", {}).get("KHR_texture_transform")
            for _, t in _material_textures(material)
        ]
        if not found or found[0] is None:
            continue
        if any(f != found[0] for f in found):
            warnings.warn(
                f"{path}: material {material.get('name', i)!r} has different texture "
                "transforms per texture; using the base colour's for all",
                PrtarWarning,
                stacklevel=3,
            )
        if not _named(path, material, i, "a KHR_texture_transform"):
            continue
        t = found[0]
        (ox, oy), r, (sx, sy) = (
            t.get("offset", (0, 0)),
            t.get("rotation", 0.0),
            t.get("scale", (1, 1)),
        )
        c, s_ = np.cos(r), np.sin(r)
        matrix = np.array([[1, 0, ox], [0, 1, oy], [0, 0, 1.0]])
        matrix = matrix @ np.array([[c, s_, 0], [-s_, c, 0], [0, 0, 1.0]])
        matrix = matrix @ np.diag([sx, sy, 1.0])
        out[material["name"]] = matrix
    return out


def texture_samplers(path, doc: dict | None = None) -> dict[str, dict[str, dict]]:
    """glTF material name → {texture slot → its sampler} for every slot whose texture names a
    sampler other than glTF's default (REPEAT both ways, LINEAR): ``{"wrapS", "wrapT",
    "magFilter"}`` as glTF numbers (``prtar.materials.texture.Sampler``; ``minFilter`` is not
    read: prtar builds no mipmaps). trimesh keeps no sampler; only the glTF JSON is read
    (``doc`` as in :func:`texture_transforms`). A wrap mode or filter glTF does not allow, or
    a texture or sampler index out of range, raises PrtarError naming the file.

    Parameters
    ----------
    path : str or os.PathLike
        The glTF or GLB file.
    doc : dict, optional
        Its :func:`gltf_document` (read here when None).

    Returns
    -------
    dict
        Material name → {slot → ``{"wrapS", "wrapT", "magFilter"}``}.
    """
    doc = gltf_document(path) if doc is None else doc
    textures, samplers = doc.get("textures", []), doc.get("samplers", [])
    default = Sampler().gltf()
    out = {}
    for i, material in enumerate(doc.get("materials", [])):
        found = {}
        for slot, info in _material_textures(material):
            index = info.get("index")
            if not isinstance(index, int) or not 0 <= index < len(textures):
                raise PrtarError(f"material {i}'s {slot} names no texture ({index!r})", path)
            which = textures[index].get("sampler")
            if which is None:
                continue
            if not isinstance(which, int) or not 0 <= which < len(samplers):
                raise PrtarError(f"texture {index} names no sampler ({which!r})", path)
            try:
                sampler = Sampler.from_gltf(samplers[which]).gltf()
            except PrtarError as exc:
                raise PrtarError(f"sampler {which}: {exc}", path) from None
            if sampler != default:
                found[slot] = sampler
        if found and _named(path, material, i, "texture samplers (wrap modes, filters)"):
            out[material["name"]] = found
    return out


def apply_texture_transform(uv: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """Texture coordinates (n, 2), glTF convention, through a glTF texture transform (3, 3)."""
    return np.column_stack([uv, np.ones(len(uv))]) @ matrix.T[:, :2]


#: the name a glTF ``TANGENT`` attribute is read under: trimesh keeps only attributes whose
#: names start with "_", so :func:`_load_scene` renames it in the file's JSON before reading
_TANGENT_ATTRIBUTE = "_PRTAR_TANGENT"


def _rename_tangents(doc) -> bool:
    """Rename every non-Draco primitive's TANGENT attribute in a glTF document (in place)."""
    renamed = False
    for mesh in doc.get("meshes", []) if isinstance(doc, dict) else []:
        for primitive in mesh.get("primitives", []):
            attributes = primitive.get("attributes", {})
            draco = "KHR_draco_mesh_compression" in primitive.get("extensions", {})
            if "TANGENT" in attributes and not draco:
                attributes[_TANGENT_ATTRIBUTE] = attributes.pop("TANGENT")
                renamed = True
    return renamed
