"""A hand-made glTF for the texture-sampler tests: one upright quad whose texture coordinates
run from −1 to 2 both ways (three periods of its texture across it), textured through a glTF
``sampler`` of the test's choosing (trimesh's glTF writer, then the sampler written into its
JSON: trimesh writes none and reads none)."""

from __future__ import annotations

import json
import struct

import numpy as np

#: quad edge (file units = metres) and the texture coordinates at its corners (glTF's, v down)
SIZE, UV_RANGE = 0.2, (-1.0, 2.0)
#: the material's name (what the reader matches the glTF material by)
NAME = "sampled"


def texture(seed: int = 0, shape=(4, 4)) -> np.ndarray:
    """A small sRGB texture of distinct, saturated texels.  (h, w, 3) uint8"""
    return np.random.default_rng(seed).integers(30, 256, (*shape, 3)).astype(np.uint8)


def write(
    path, samplers: dict | None = None, textures: dict | None = None, named: bool = True
) -> dict:
    """Write the GLB. ``textures``: glTF slot (``baseColorTexture``,
    ``metallicRoughnessTexture``) → (h, w, 3) uint8 (default: a base colour of
    :func:`texture`); ``samplers``: slot → the glTF sampler object its texture refers to (a
    slot left out names no sampler); ``named``: False leaves the material unnamed. Returns
    the textures written."""
    import trimesh
    from PIL import Image
    from trimesh.visual.material import PBRMaterial

    textures = {"baseColorTexture": texture()} if textures is None else dict(textures)
    h, lo = SIZE / 2, UV_RANGE[0]
    span = UV_RANGE[1] - UV_RANGE[0]
    # file frame: +Y up, the quad in z = 0 facing +Z; uv u along +x, v down (from +y)
    vertices = np.array([[-h, 0, 0], [h, 0, 0], [h, SIZE, 0], [-h, SIZE, 0]], float)
    u = lo + span * (vertices[:, 0] + h) / SIZE
    v = lo + span * (SIZE - vertices[:, 1]) / SIZE
    quad = trimesh.Trimesh(
        vertices, [[0, 1, 2], [0, 2, 3]], vertex_normals=np.tile([0, 0, 1.0], (4, 1)), process=False
    )
    images = {k: Image.fromarray(t) for k, t in textures.items()}
    quad.visual = trimesh.visual.TextureVisuals(
        uv=np.stack([u, 1.0 - v], axis=1),  # trimesh's v up
        material=PBRMaterial(name=NAME, metallicFactor=0.0, roughnessFactor=1.0, **images),
    )
    raw = quad.export(file_type="glb", include_normals=True)
    length, _ = struct.unpack_from("<II", raw, 12)
    doc = json.loads(raw[20 : 20 + length])
    pbr = doc["materials"][0]["pbrMetallicRoughness"]
    if not named:
        del doc["materials"][0]["name"]
    doc["samplers"] = []
    for slot, sampler in (samplers or {}).items():
        doc["textures"][pbr[slot]["index"]]["sampler"] = len(doc["samplers"])
        doc["samplers"].append(sampler)
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + raw[20 + length :]
    with open(path, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)
    return textures
