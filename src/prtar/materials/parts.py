"""One material per part of an object: what an asset made from a multi-material file renders
with (``docs/architecture.md``, "Parts").

An asset's parts (``prtar.visibility.mesh.Part``) are contiguous face and vertex ranges, each
with its own glTF material. :class:`Parts` holds a :class:`~prtar.materials.Material` per
part and those ranges; every renderer shades part i's faces with ``materials[i]``
(:func:`each` gives the pairs for a plain material too: it covers every face). A single
material given by the user (``--material``) overrides every part: it is passed as itself.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from prtar.errors import PrtarError
from prtar.materials.gltf import from_gltf


@dataclass(frozen=True)
class Parts:
    """The materials of an asset of several parts, each over its own faces and vertices.

    Parameters
    ----------
    materials : tuple of Material
        One per part.
    faces, vertices : (p, 2) int
        ``[start, stop)`` ranges of the asset's faces and vertices (contiguous, in order).
    names : tuple of str
        The parts' names (p of them, or none).
    """

    materials: tuple
    faces: np.ndarray
    vertices: np.ndarray
    names: tuple = ()

    def __post_init__(self):
        faces = np.asarray(self.faces, dtype=np.int64).reshape(-1, 2)
        vertices = np.asarray(self.vertices, dtype=np.int64).reshape(-1, 2)
        if not (len(self.materials) == len(faces) == len(vertices)) or not len(faces):
            raise PrtarError(
                f"parts need one material and one face and vertex range each, got "
                f"{len(self.materials)} materials, {len(faces)} and {len(vertices)} ranges"
            )
        object.__setattr__(self, "faces", faces)
        object.__setattr__(self, "vertices", vertices)
        object.__setattr__(self, "materials", tuple(self.materials))

    def __len__(self) -> int:
        return len(self.materials)

    @property
    def needs_uv(self) -> bool:
        """Whether any part's material looks up a texture."""
        return any(m.needs_uv for m in self.materials)

    @property
    def normal_texture(self):
        """The first part's normal map that exists, else None (for "is any part normal
        mapped" tests written for one material)."""
        return next((m.normal_texture for m in self.materials if has_normal_map(m)), None)

    @property
    def model(self) -> str:
        return "parts"


def has_normal_map(material) -> bool:
    """Whether a material (or any part of a :class:`Parts`) has a glTF normal map.

    Parameters
    ----------
    material : Material or Parts

    Returns
    -------
    bool
    """
    if isinstance(material, Parts):
        return any(has_normal_map(m) for m in material.materials)
    return getattr(material, "normal_texture", None) is not None


def each(material, face_count: int) -> list[tuple[int, int, object]]:
    """Each part's faces and material; a plain material covers all faces.

    Parameters
    ----------
    material : Material or Parts
    face_count : int
        The mesh's faces (the parts must cover them).

    Returns
    -------
    list of (int, int, Material)
        (first face, stop face, material) per part.
    """
    if isinstance(material, Parts):
        if int(material.faces[-1, 1]) != int(face_count):
            raise PrtarError(
                f"the parts cover {int(material.faces[-1, 1])} faces, the mesh has {face_count}"
            )
        return [
            (int(a), int(b), m)
            for (a, b), m in zip(material.faces, material.materials, strict=True)
        ]
    return [(0, int(face_count), material)]


def face_parts(material, face_count: int) -> np.ndarray:
    """The part index of every face.

    Parameters
    ----------
    material : Material or Parts
    face_count : int
        f, the mesh's faces.

    Returns
    -------
    (f,) int64
        Zeros for a plain material.
    """
    out = np.zeros(int(face_count), dtype=np.int64)
    for i, (a, b, _) in enumerate(each(material, face_count)):
        out[a:b] = i
    return out


def vertex_parts(material, vertex_count: int) -> np.ndarray:
    """The part index of every vertex.

    Parameters
    ----------
    material : Material or Parts
    vertex_count : int
        n, the mesh's vertices.

    Returns
    -------
    (n,) int64
        Zeros for a plain material.
    """
    out = np.zeros(int(vertex_count), dtype=np.int64)
    if isinstance(material, Parts):
        for i, (a, b) in enumerate(material.vertices):
            out[a:b] = i
    return out


def of_asset(asset) -> Parts | None:
    """The asset's own materials per part (``prtar.materials.from_gltf`` of each part's glTF
    material, textures and samplers).

    Parameters
    ----------
    asset
        A loaded asset (``prtar.visibility.mesh``) with ``parts``.

    Returns
    -------
    Parts or None
        None for an asset of one part.
    """
    parts = list(getattr(asset, "parts", None) or [])
    if len(parts) < 2:
        return None
    return Parts(
        tuple(from_gltf(p.material, p.textures, p.samplers) for p in parts),
        [p.faces for p in parts],
        [p.vertices for p in parts],
        tuple(p.name for p in parts),
    )


def with_factors(asset, factors: dict):
    """The asset's own material per part (:func:`of_asset`, or its one material) with glTF
    ``pbrMetallicRoughness`` factors replaced in every part (``{"baseColorFactor": [r, g,
    b, a], "roughnessFactor": r, "metallicFactor": m}``, any subset) — an AR scene's
    ``[material]`` overrides applied to each part, its textures kept.

    Parameters
    ----------
    asset
        A loaded asset (``prtar.visibility.mesh``).
    factors : dict
        glTF ``pbrMetallicRoughness`` factors, any subset.

    Returns
    -------
    MetallicRoughness or Parts
        One material for an asset of one part, else a :class:`Parts`.
    """

    def one(material: dict, textures: dict, samplers: dict | None):
        material = dict(material or {})
        pbr = dict(material.get("pbrMetallicRoughness", material))
        pbr.update(factors)
        material = {k: v for k, v in material.items() if k not in factors}
        material["pbrMetallicRoughness"] = pbr
        return from_gltf(material, textures, samplers)

    parts = list(getattr(asset, "parts", None) or [])
    if len(parts) < 2:
        return one(asset.material, asset.textures, getattr(asset, "samplers", None))
    return Parts(
        tuple(one(p.material, p.textures, p.samplers) for p in parts),
        [p.faces for p in parts],
        [p.vertices for p in parts],
        tuple(p.name for p in parts),
    )
