"""Mesh loading and placement (docs/method.md §1 offline step 1).

A file (glTF/GLB — Draco-compressed too, through DracoPy —, OBJ, PLY) is read with trimesh,
every node's geometry is moved by its scene-graph transform and concatenated, and the result
is placed in the world frame of ``docs/architecture.md``:

- the file's up axis (``up``: glTF's is +Y) is rotated onto world +Z;
- units: the file's units are taken as metres, times ``scale`` (or rescaled so the object is
  ``height`` metres tall); the sample bunny is ~1.8 units tall, so ``height=0.2`` makes it a
  20 cm bunny;
- with ``place_on_floor`` the lowest point sits at z = 0 and the bounding box is centred on the
  origin in x and y.

Parts: every node's geometry (a glTF primitive, an OBJ/PLY object) is one :class:`Part` with its
own material and textures, and its vertices and faces a contiguous range of the concatenated
arrays (``Mesh.parts``); the renderers shade each part with its own material
(``docs/architecture.md``, "Parts"). The file's vertex normals are kept as they are (split
vertices stay split: hard edges stay hard), and so is a glTF ``TANGENT`` attribute
(``Mesh.tangents``) where every part has one; without it the renderers compute MikkTSpace
tangents (``prtar.materials.texture.corner_tangents``), glTF's convention.

The placement applied is kept as ``source_to_local`` (4×4, file coordinates → the stored
vertices); the stored vertices are the object's local frame, which the asset's
``local_to_world`` (identity unless a scene says otherwise) maps to the world.
"""

from __future__ import annotations

import json
import math
import os
import struct
from dataclasses import dataclass, field

import numpy as np
import trimesh

from prtar.errors import PrtarError
from prtar.visibility.gltf import (
    _TANGENT_ATTRIBUTE,
    _TEXTURE_SLOTS,
    _check_textures_loaded,
    _glb_json,
    _rename_tangents,
    apply_texture_transform,
    gltf_document,
    texture_samplers,
    texture_transforms,
)

#: Rotations taking a file's up axis onto world +Z (right-handed, proper rotations).
_UP_TO_Z = {
    "+Z": np.eye(3),
    "+Y": np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]]),  # (x, y, z) → (x, −z, y)
    "-Y": np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]]),
    "-Z": np.array([[1.0, 0, 0], [0, -1, 0], [0, 0, -1]]),
    "+X": np.array([[0, 0, -1.0], [0, 1, 0], [1, 0, 0]]),
    "-X": np.array([[0, 0, 1.0], [0, 1, 0], [-1, 0, 0]]),
}
UP_AXES = tuple(_UP_TO_Z)

#: Mesh formats that are text (checked to be text before trimesh guesses an encoding).
_TEXT_FORMATS = {".obj", ".off", ".gltf"}
#: The placed object's bounding-box diagonal must lie in this range (metres): outside it a
#: unit mistake (--scale, --height) is more likely than a real object, and float32 vertices
#: lose the precision the ray offsets need.
MIN_SIZE, MAX_SIZE = 1e-4, 1e4


def _check_placement(scale, height, path) -> None:
    """``scale`` (metres per file unit) and ``height`` (metres, or None) finite and > 0."""
    if height is not None and not (math.isfinite(height) and height > 0):
        raise PrtarError(f"--height must be a finite number > 0 metres, got {height}", path)
    if not (math.isfinite(scale) and scale > 0):
        raise PrtarError(f"--scale must be a finite number > 0, got {scale}", path)


@dataclass
class Part:
    """One part of an object: a range of the whole mesh's faces and vertices, with its glTF
    metallic-roughness material, textures and samplers.

    Attributes
    ----------
    name : str
        The part's name (its node's geometry's).
    faces : (int, int)
        Its faces ``faces[0]:faces[1]`` of the whole mesh.
    vertices : (int, int)
        Its vertices ``vertices[0]:vertices[1]`` of the whole mesh.
    material : dict
        The glTF material: ``baseColorFactor`` (4,) floats in [0, 1], ``metallicFactor``,
        ``roughnessFactor``, ``emissiveFactor``, ``normalTexture`` info.
    textures : dict
        Slot name → (h, w, c) uint8.
    samplers : dict
        Slot name → ``{"wrapS", "wrapT", "magFilter"}``, the glTF numbers; a slot not named
        repeats, bilinear: glTF's default.
    """

    name: str
    faces: tuple[int, int]
    vertices: tuple[int, int]
    material: dict = field(default_factory=dict)
    textures: dict = field(default_factory=dict)
    samplers: dict = field(default_factory=dict)


def whole(
    faces: int,
    vertices: int,
    material: dict,
    textures: dict,
    name: str = "",
    samplers: dict | None = None,
) -> Part:
    """One part covering a whole mesh of ``faces`` faces and ``vertices`` vertices."""
    return Part(
        name,
        (0, int(faces)),
        (0, int(vertices)),
        dict(material),
        dict(textures),
        dict(samplers or {}),
    )


def _first_part(name: str) -> property:
    """The first part's ``name`` (a dict), read and set (set: a copy)."""

    def get(self) -> dict:
        return getattr(self.parts[0], name)

    def put(self, value: dict) -> None:
        setattr(self.parts[0], name, dict(value))

    return property(get, put)


class _FirstPart:
    """``material``, ``textures`` and ``samplers`` of an object with parts: the first part's
    (what a caller that knows one material gets; the renderers use every part's)."""

    material = _first_part("material")
    textures = _first_part("textures")
    samplers = _first_part("samplers")


@dataclass
class Mesh(_FirstPart):
    """A triangle mesh placed in its local frame (metres, +Z up, standing on z = 0).

    Attributes
    ----------
    vertices : (n, 3) float64
    faces : (f, 3) int64
    normals : (n, 3) float64
        Unit.
    uvs : (n, 2) float64 or None
    parts : list of Part
        Contiguous vertex and face ranges in order, covering everything; ``material`` and
        ``textures`` are the first part's.
    tangents : (n, 4) float64 or None
        glTF ``TANGENT`` (xyz, handedness w).
    source_to_local : (4, 4) float
        The placement applied.
    source : str
        The file it was read from.
    """

    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    uvs: np.ndarray | None = None
    parts: list = field(default_factory=list)
    tangents: np.ndarray | None = None
    source_to_local: np.ndarray = field(default_factory=lambda: np.eye(4))
    source: str = ""

    def __post_init__(self):
        if not self.parts:
            self.parts = [whole(len(self.faces), len(self.vertices), {}, {})]

    @property
    def extent(self) -> float:
        """Bounding-box diagonal (metres): the model's size, for ray offsets."""
        return float(np.linalg.norm(np.ptp(self.vertices, axis=0)))


def _material_of(geometry) -> tuple[dict, dict]:
    """glTF PBR factors and textures of a trimesh geometry (defaults for plain materials)."""
    material = {
        "baseColorFactor": [1.0, 1.0, 1.0, 1.0],
        "metallicFactor": 1.0,
        "roughnessFactor": 1.0,
    }
    textures: dict[str, np.ndarray] = {}
    visual = getattr(geometry, "visual", None)
    mat = getattr(visual, "material", None)
    if mat is None:
        # No material at all (a bare PLY/OBJ): grey clay, not glTF's default rough black metal.
        material.update(baseColorFactor=[0.8, 0.8, 0.8, 1.0], metallicFactor=0.0)
        return material, textures
    if hasattr(mat, "baseColorFactor"):  # trimesh PBRMaterial
        if mat.baseColorFactor is not None:
            raw = np.asarray(mat.baseColorFactor)
            factor = raw.astype(float)
            if raw.dtype.kind in "ui" or factor.max() > 1.0:
                factor = factor / 255.0  # trimesh keeps colour factors as uint8
            material["baseColorFactor"] = [float(v) for v in np.resize(factor, 4)]
        for key in ("metallicFactor", "roughnessFactor"):
            value = getattr(mat, key, None)
            if value is not None:
                material[key] = float(value)
        emissive = getattr(mat, "emissiveFactor", None)
        if emissive is not None and np.any(np.asarray(emissive, dtype=float) > 0):
            material["emissiveFactor"] = [float(v) for v in np.resize(emissive, 3)]
        for slot in _TEXTURE_SLOTS:
            image = getattr(mat, slot, None)
            if image is not None:
                textures[slot] = np.ascontiguousarray(np.asarray(image.convert("RGBA")))
    elif hasattr(mat, "diffuse"):  # OBJ/MTL SimpleMaterial: diffuse colour, no metal
        material["baseColorFactor"] = [float(v) / 255.0 for v in np.resize(mat.diffuse, 4)]
        material["metallicFactor"] = 0.0
        image = getattr(mat, "image", None)
        if image is not None:
            textures["baseColorTexture"] = np.ascontiguousarray(np.asarray(image.convert("RGBA")))
    return material, textures


def _load_scene(path, kind: str):
    """trimesh's scene of a mesh file, a glTF's ``TANGENT`` attributes kept (renamed to
    :data:`_TANGENT_ATTRIBUTE`: trimesh drops TANGENT). Draco-compressed primitives keep
    their attribute names (the extension maps them itself): their tangents are recomputed."""
    if kind == ".glb":
        with open(path, "rb") as f:
            raw = f.read()
        glb = _glb_json(raw)
        if glb is not None:
            doc, length = glb
            if _rename_tangents(doc):
                text = json.dumps(doc).encode()
                text += b" " * (-len(text) % 4)
                rest = raw[20 + length :]
                body = struct.pack("<II", len(text), 0x4E4F534A) + text + rest
                header = struct.pack("<III", 0x46546C67, 2, 12 + len(body))
                stream = trimesh.util.wrap_as_stream(header + body)
                return trimesh.load(stream, file_type="glb", force="scene", process=False)
    return trimesh.load(os.fspath(path), force="scene", process=False)


def _part_name(geometry, index: int) -> str:
    """A part's name: its material's, else its geometry's, else its index."""
    material = getattr(getattr(geometry, "visual", None), "material", None)
    for name in (getattr(material, "name", None), geometry.metadata.get("name")):
        if isinstance(name, str) and name:
            return name
    return f"part {index}"


def _join_uvs(uvs: list, table: list) -> np.ndarray | None:
    """The parts' uvs concatenated; a part without uvs gets zeros (its material has no
    texture, so they are never looked up); None when no part has any."""
    if all(u is None for u in uvs):
        return None
    out = []
    for uv, part in zip(uvs, table, strict=True):
        count = part.vertices[1] - part.vertices[0]
        out.append(np.zeros((count, 2)) if uv is None else np.asarray(uv, dtype=float))
    return np.concatenate(out)


def load_mesh(
    path: str | os.PathLike,
    place_on_floor: bool = True,
    up: str = "+Y",
    scale: float = 1.0,
    height: float | None = None,
) -> Mesh:
    """Read a mesh file and place it (module docstring). Bad files raise PrtarError.

    Parameters
    ----------
    path : str or os.PathLike
        The mesh file.
    place_on_floor : bool
        Put the lowest point at z = 0 and centre the bounding box on the origin in x and y.
    up : str
        The file's up axis, one of ``UP_AXES`` (glTF: "+Y").
    scale : float
        Metres per file unit; ignored when ``height`` is given.
    height : float, optional
        Scale the mesh to this height, metres.

    Returns
    -------
    Mesh
    """
    if up not in _UP_TO_Z:
        raise PrtarError(f"up axis must be one of {', '.join(UP_AXES)}, got {up!r}", path)
    if os.path.isdir(path):
        raise PrtarError("this is a folder, not a mesh file", path)
    if not os.path.isfile(path):
        raise PrtarError("no such mesh file", path)
    _check_placement(scale, height, path)
    kind = os.path.splitext(os.fspath(path))[1].lower()
    if kind in _TEXT_FORMATS:
        # trimesh guesses the encoding of non-UTF-8 text with an optional package, and says
        # "No module named 'charset_normalizer'" for a file that is simply not a mesh.
        with open(path, "rb") as f:
            head = f.read(1 << 16)
        try:
            head.decode("utf-8")
        except UnicodeDecodeError as exc:
            if exc.start < len(head) - 4:  # not a multi-byte character cut at the end
                raise PrtarError(f"not a mesh: a {kind} file is text, this is not", path) from None
    try:
        scene = _load_scene(path, kind)
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise PrtarError(f"cannot read mesh: {exc}".splitlines()[0], path) from None

    parts = []
    for node in scene.graph.nodes_geometry:
        transform, name = scene.graph[node]
        geometry = scene.geometry.get(name)
        if not isinstance(geometry, trimesh.Trimesh) or len(geometry.faces) == 0:
            continue
        parts.append((np.asarray(transform, dtype=float), geometry))
    if not parts:
        raise PrtarError("mesh has no triangles", path)

    doc = gltf_document(path) if kind in (".glb", ".gltf") else {}
    transforms = texture_transforms(path, doc) if doc else {}
    samplers = texture_samplers(path, doc) if doc else {}
    vertices, faces, normals, uvs, tangents, table = [], [], [], [], [], []
    offset = face_offset = 0
    for index, (transform, geometry) in enumerate(parts):
        v = np.asarray(geometry.vertices, dtype=float)
        if not np.isfinite(v).all():
            raise PrtarError("mesh has NaN or infinite vertex coordinates", path)
        linear = transform[:3, :3]
        vertices.append(v @ linear.T + transform[:3, 3])
        # the file's own normals (trimesh keeps a glTF NORMAL as it is; it computes them only
        # for a file without), moved as normals are: by the inverse transpose
        nrm = np.asarray(geometry.vertex_normals, dtype=float) @ np.linalg.inv(linear)
        normals.append(nrm)
        tangent = getattr(geometry, "vertex_attributes", {}).get(_TANGENT_ATTRIBUTE)
        if tangent is not None and np.shape(tangent) == (len(v), 4):
            tangent = np.asarray(tangent, dtype=float)
            tangent = np.column_stack([tangent[:, :3] @ linear.T, tangent[:, 3]])
        else:
            tangent = None
        tangents.append(tangent)
        material, textures = _material_of(geometry)
        material_name = getattr(getattr(geometry.visual, "material", None), "name", None)
        _check_textures_loaded(path, doc, material_name, textures)
        table.append(
            Part(
                _part_name(geometry, index),
                (face_offset, face_offset + len(geometry.faces)),
                (offset, offset + len(v)),
                material,
                textures,
                {k: v for k, v in samplers.get(material_name, {}).items() if k in textures},
            )
        )
        faces.append(np.asarray(geometry.faces, dtype=np.int64) + offset)
        uv = getattr(geometry.visual, "uv", None)
        if uv is not None:
            # trimesh turns every format's uvs to v up (origin bottom-left); prtar's textures
            # are looked up in glTF's convention, v down from the top row
            # (prtar.materials.texture.sample_texture): turn them back, as the file has them.
            uv = np.asarray(uv, dtype=float) * [1.0, -1.0] + [0.0, 1.0]
            if material_name in transforms:
                uv = apply_texture_transform(uv, transforms[material_name])
        uvs.append(uv)
        offset += len(v)
        face_offset += len(geometry.faces)
    vertices = np.concatenate(vertices)
    faces = np.concatenate(faces)
    normals = np.concatenate(normals)
    uvs = _join_uvs(uvs, table)
    tangents = np.concatenate(tangents) if all(t is not None for t in tangents) else None

    if faces.min() < 0 or faces.max() >= len(vertices):
        raise PrtarError("mesh has face indices out of range", path)
    a, b, c = (vertices[faces[:, i]] for i in range(3))
    areas = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    size = float(np.linalg.norm(np.ptp(vertices, axis=0)))
    if not size > 0 or not areas.max() > 1e-12 * size * size:
        raise PrtarError("mesh is degenerate (all triangles have zero area)", path)

    rotation = _UP_TO_Z[up]
    if height is not None:
        extent_up = np.ptp(vertices @ rotation.T, axis=0)[2]
        if not extent_up > 0:
            raise PrtarError("mesh is flat along its up axis: give --scale, not --height", path)
        scale = height / extent_up
    linear = scale * rotation
    with np.errstate(over="ignore", invalid="ignore"):
        placed = vertices @ linear.T
        placed_size = float(np.linalg.norm(np.ptp(placed, axis=0)))
    if not MIN_SIZE <= placed_size <= MAX_SIZE:
        raise PrtarError(
            f"the placed object would be {placed_size:.3g} m across; prtar takes "
            f"{MIN_SIZE:g} … {MAX_SIZE:g} m (check --scale / --height: metres per file unit)",
            path,
        )
    translation = np.zeros(3)
    if place_on_floor:
        lo, hi = placed.min(axis=0), placed.max(axis=0)
        translation = -np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2]])
        placed = placed + translation
    source_to_local = np.eye(4)
    source_to_local[:3, :3] = linear
    source_to_local[:3, 3] = translation

    normals = normals @ rotation.T
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    # Unreferenced or degenerate vertices have no normal: point them up (documented fallback).
    normals = np.where(length > 1e-12, normals / np.where(length > 0, length, 1.0), [0, 0, 1.0])
    if tangents is not None:  # directions, moved with the vertices (then made unit)
        xyz = tangents[:, :3] @ rotation.T
        xyz /= np.maximum(np.linalg.norm(xyz, axis=1, keepdims=True), 1e-12)
        tangents = np.column_stack([xyz, np.where(tangents[:, 3] < 0, -1.0, 1.0)])
    return Mesh(
        vertices=placed,
        faces=faces,
        normals=normals,
        uvs=uvs,
        parts=table,
        tangents=tangents,
        source_to_local=source_to_local,
        source=os.fspath(path),
    )
