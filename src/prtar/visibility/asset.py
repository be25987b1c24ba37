"""The asset file: mesh + SSDF basis + per-vertex coefficients + the floor receivers' occlusion
(``docs/method.md``, the offline steps).

Format: one NumPy ``.npz`` archive (zip, no pickles) holding

- ``manifest``: a uint8 array of UTF-8 JSON — ``{"format": "prtar-asset", "version": 4,
  "resolution": R, "directions": 6R², "components": K, "floor_runs": r,
  "vertices": n, "faces": f, "floor_points": p, "floor_shape": [gy, gx], "parts": [{"name":
  str, "faces": [start, stop], "vertices": [start, stop], "material": {...}, "textures":
  [slot, ...], "samplers": {slot: {"wrapS", "wrapT", "magFilter"}}}, ...], "has_uvs": bool,
  "has_tangents": bool, "sh_order": 3, "visibility_sample": s, "info": {...}}``
  (``info``: source file, placement, error figures, timings — free-form, for people);
- the arrays of the contract in ``docs/architecture.md`` under their own names, part i's
  textures as ``texture_<i>_<slot>``.

Parts (version 4): each part of the source file (a glTF primitive) keeps its glTF material and
textures; its faces and vertices are contiguous ranges that together cover the mesh in
order (``prtar.visibility.mesh.Part``). A part's ``samplers`` are its textures' glTF samplers
where the file names one other than glTF's default (wrap modes and filter as glTF numbers,
``prtar.materials.texture.Sampler``); a part without the key — every asset written before it
was kept — samples every texture with REPEAT and bilinear filtering, glTF's default.
``tangents (n, 4)`` is the file's glTF ``TANGENT``
where it has one (``has_tangents``). A version 3 asset (one material, ``"material"`` and
``"textures"`` in its manifest, textures as ``texture_<slot>``) is read as one part.

The floor receivers' occlusion (``prtar.visibility.floor``) is kept losslessly as runs of
blocked direction indices: ``floor_run_indptr (p + 1,) int64`` (receiver i owns runs
``indptr[i]:indptr[i + 1]``) and ``floor_runs (r, 2)`` ``[start, stop)`` (uint16 while
6R² < 65,536, else uint32). Version 3 replaced the floor SSDFs of earlier versions with it;
older assets are refused with what to do. ``sh_transfer (n, sh_order²)`` (``sh_order`` 0 =
none) holds each vertex's order-3 SH diffuse transfer vector t_lm = ∫ V(ω) max(0, n·ω)
Y_lm(ω) dω from its ray-cast visibility (``prtar.visibility.transfer``), for the hybrid
diffuse term that shades what the SG lobes leave of the light (``prtar.render.shading``).
``visibility_sample (s,) int32`` (manifest ``visibility_sample`` = s, 0 or absent = none)
names up to 512 vertices whose exact ray-cast visibility ``visibility_sample_bits (s,
⌈6R²/8⌉) uint8`` (``np.packbits`` of each row, 1 = open) the asset keeps: the renderers fit
the per-lobe split between the SSDF and the SH transfer against it (``prtar.render.hybrid``).
An asset without them (written before) is read as before: every lobe through the SSDF.
``floor_bounce_indptr (n + 1,) int64``, ``floor_bounce_indices (z,)`` (uint16, or int32
beyond 65,536 cells) and ``floor_bounce_weights (z,)`` (float16 or float32; manifest
``floor_bounce`` = z and ``floor_bounce_stride``, 0 = none) are the CSR rows of W, each
vertex's cosine-weighted solid angle of every floor cell it sees below its horizon, for the
floor's bounce light (``prtar.visibility.bounce``; cells of ``floor_bounce_stride`` ×
``floor_bounce_stride`` receivers and one beyond the grid). ``object_bounce_indptr (n + 1,)
int64``, ``object_bounce_indices (z,)`` (uint16, or int32 beyond 65,536 vertices) and
``object_bounce_weights (z,)`` (float16; manifest ``object_bounce`` = z,
``has_object_bounce``) are the CSR rows of F, each vertex's cosine-weighted solid angle of
the object around every vertex it sees (its interreflection, ``prtar.visibility.bounce``);
``floor_object_*`` (manifest ``floor_object``, ``has_floor_object``) the same of G, each floor
receiver's view of the object (``prtar.visibility.floor.floor_pass``). An asset without them
gathers the paths it has (``prtar.render.indirect``); one without any renders the direct
light alone, as before them.

All SSDF values are radians. Writing is atomic; :func:`load` checks the format, the version
and every array's shape and dtype and says exactly what is wrong.

The per-vertex PCA coefficients are float16 where that still meets the precompute's error
target (``prtar.visibility.pca.compact``: half the size of the biggest array of a large
asset). The arrays and their shapes are one table, :data:`ARRAYS`: a new field is one row
there plus its dataclass field.
"""

from __future__ import annotations

import json
import os
import zipfile
from dataclasses import dataclass, field
from typing import Annotated, Any, Literal

import msgspec
import numpy as np
from msgspec import Meta

from prtar import checks
from prtar.errors import PrtarError
from prtar.fileio import atomic_path
from prtar.materials.texture import Sampler
from prtar.sg import grids
from prtar.visibility import bounce
from prtar.visibility.floor import runs_to_mask, upper_directions
from prtar.visibility.mesh import _TEXTURE_SLOTS, Part, _FirstPart, whole

FORMAT = "prtar-asset"
VERSION = 4
#: Versions this prtar reads. 1 and 2 kept the floor receivers as SSDFs (their shadows
#: merged lamps and over-darkened far from the object): refused, with what to do. 3 had one
#: material for the whole mesh: read as one part.
READABLE_VERSIONS = (3, 4)

#: name → (shape in the manifest's counts: n vertices, f faces, p floor points, p1 = p + 1,
#: d directions, k components, r floor runs, t = sh_order²; dtypes accepted, the first is the
#: one written
#: unless the array is already of another accepted dtype — the floor runs are written as
#: :func:`_index_dtype` says). "uvs" is there only when the manifest has_uvs, "tangents"
#: only when it has_tangents.
ARRAYS: dict[str, tuple[tuple[str | int, ...], tuple[str, ...]]] = {
    "vertices": (("n", 3), ("float32",)),
    "faces": (("f", 3), ("int32",)),
    "normals": (("n", 3), ("float32",)),
    "uvs": (("n", 2), ("float32",)),
    "tangents": (("n", 4), ("float32",)),
    "local_to_world": ((4, 4), ("float64",)),
    "ssdf_mean": (("d",), ("float32",)),
    "ssdf_basis": (("k", "d"), ("float32",)),
    "coefficients": (("n", "k"), ("float32", "float16")),
    "floor_points": (("p", 3), ("float32",)),
    "floor_run_indptr": (("p1",), ("int64",)),
    "floor_runs": (("r", 2), ("uint16", "uint32")),
    "sh_transfer": (("n", "t"), ("float32",)),
    "visibility_sample": (("s",), ("int32",)),
    "visibility_sample_bits": (("s", "b"), ("uint8",)),
    "floor_bounce_indptr": (("n1",), ("int64",)),
    "floor_bounce_indices": (("z",), ("uint16", "int32")),
    "floor_bounce_weights": (("z",), ("float16", "float32")),
    "object_bounce_indptr": (("n1",), ("int64",)),
    "object_bounce_indices": (("zo",), ("uint16", "int32")),
    "object_bounce_weights": (("zo",), ("float16", "float32")),
    "floor_object_indptr": (("p1",), ("int64",)),
    "floor_object_indices": (("zf",), ("uint16", "int32")),
    "floor_object_weights": (("zf",), ("float16", "float32")),
}


@dataclass
class Asset(_FirstPart):
    """Everything the renderers need about one object (contract: ``docs/architecture.md``).

    vertices (n, 3) float32 metres on the floor z = 0, faces (f, 3) int32, normals (n, 3)
    float32, uvs (n, 2) float32 | None, parts [``Part``: name, face and vertex ranges, glTF
    material dict, textures {slot: (h, w, c) uint8}] (``material`` and ``textures`` are the
    first part's), tangents (n, 4) float32 | None (the file's glTF TANGENT), local_to_world
    (4, 4), resolution R, ssdf_mean (6R²,), ssdf_basis (K, 6R²), coefficients (n, K),
    floor_points (p, 3), floor_shape (gy, gx), floor_run_indptr (p + 1,) int64 and
    floor_runs (r, 2) int — the upper-hemisphere directions the object blocks from each floor
    point (``prtar.visibility.floor``) — SSDFs in radians, float32 (the coefficients float16
    where they meet the error target: ``ARRAYS``); floor_bounce_indptr / _indices / _weights
    and floor_bounce_stride, the floor-bounce weights as CSR arrays (:meth:`floor_bounce`;
    None and 0 when the asset has none).
    """

    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    uvs: np.ndarray | None
    parts: list
    local_to_world: np.ndarray
    resolution: int
    ssdf_mean: np.ndarray
    ssdf_basis: np.ndarray
    coefficients: np.ndarray
    floor_points: np.ndarray
    floor_shape: tuple[int, int]
    floor_run_indptr: np.ndarray
    floor_runs: np.ndarray
    info: dict = field(default_factory=dict)
    sh_transfer: np.ndarray | None = None
    tangents: np.ndarray | None = None
    visibility_sample: np.ndarray | None = None
    visibility_sample_bits: np.ndarray | None = None
    floor_bounce_indptr: np.ndarray | None = None
    floor_bounce_indices: np.ndarray | None = None
    floor_bounce_weights: np.ndarray | None = None
    floor_bounce_stride: int = 0
    object_bounce_indptr: np.ndarray | None = None
    object_bounce_indices: np.ndarray | None = None
    object_bounce_weights: np.ndarray | None = None
    floor_object_indptr: np.ndarray | None = None
    floor_object_indices: np.ndarray | None = None
    floor_object_weights: np.ndarray | None = None

    def object_bounce(self):
        """F, each vertex's cosine-weighted solid angle of every vertex it sees on the object
        (``prtar.visibility.bounce``).

        Returns
        -------
        scipy.sparse.csr_matrix (n, n) float32 or None
            None when the asset keeps none.
        """
        if self.object_bounce_indptr is None:
            return None
        return bounce.vertex_matrix(
            self.object_bounce_indptr,
            self.object_bounce_indices,
            self.object_bounce_weights,
            len(self.vertices),
        )

    def floor_object(self):
        """G, each floor receiver's cosine-weighted solid angle of every vertex it sees
        (``prtar.visibility.floor.floor_pass``).

        Returns
        -------
        scipy.sparse.csr_matrix (p, n) float32 or None
            None when the asset keeps none.
        """
        if self.floor_object_indptr is None:
            return None
        return bounce.vertex_matrix(
            self.floor_object_indptr,
            self.floor_object_indices,
            self.floor_object_weights,
            len(self.vertices),
        )

    def floor_bounce(self):
        """W, each vertex's cosine-weighted solid angle of every floor cell it sees
        (``prtar.visibility.bounce``).

        Returns
        -------
        scipy.sparse.csr_matrix (n, cells + 1) float32 or None
            None when the asset keeps none.
        """
        if self.floor_bounce_indptr is None or not self.floor_bounce_stride:
            return None
        return bounce.weight_matrix(
            self.floor_bounce_indptr,
            self.floor_bounce_indices,
            self.floor_bounce_weights,
            self.floor_shape,
            self.floor_bounce_stride,
        )

    @property
    def sh_order(self) -> int:
        """SH order (bands) of ``sh_transfer``; 0 when the asset has none."""
        if self.sh_transfer is None:
            return 0
        return int(round(np.sqrt(np.shape(self.sh_transfer)[1])))

    @property
    def directions(self) -> np.ndarray:
        """The direction grid, ``sg.grids.cube_directions(R)`` flattened.  (6R², 3) float"""
        return grids.cube_directions(self.resolution).reshape(-1, 3)

    @property
    def components(self) -> int:
        return int(self.ssdf_basis.shape[0])

    def sample_visibility(self) -> np.ndarray | None:
        """Exact ray-cast visibility of the sample vertices ``visibility_sample``.

        Returns
        -------
        (s, 6R²) bool or None
            True = open; None when the asset keeps none.
        """
        if self.visibility_sample is None or self.visibility_sample_bits is None:
            return None
        d = 6 * int(self.resolution) ** 2
        return np.unpackbits(self.visibility_sample_bits, axis=1, count=d).astype(bool)

    def ssdf(self, indices=slice(None)) -> np.ndarray:
        """Reconstructed SSDF of vertices ``indices``.

        Parameters
        ----------
        indices : slice or (m,) int
            The vertices.

        Returns
        -------
        (m, 6R²) float32
            Radians.
        """
        return self.ssdf_mean + self.coefficients[indices] @ self.ssdf_basis

    def floor_visibility(self, indices=slice(None)) -> np.ndarray:
        """Binary visibility of floor points ``indices``.

        Parameters
        ----------
        indices : slice or (m,) int
            The floor points.

        Returns
        -------
        (m, 6R²) bool
            True = open; below the floor closed.
        """
        rows = np.atleast_1d(np.arange(len(self.floor_points))[indices])
        ptr = self.floor_run_indptr
        runs = [self.floor_runs[ptr[i] : ptr[i + 1]] for i in rows]
        sub_ptr = np.concatenate([[0], np.cumsum([len(r) for r in runs])]).astype(np.int64)
        sub_runs = np.concatenate(runs) if runs else np.zeros((0, 2), np.int64)
        blocked = runs_to_mask(sub_ptr, sub_runs, 6 * int(self.resolution) ** 2)
        return upper_directions(self.resolution)[None, :] & ~blocked

    def _arrays(self) -> dict[str, np.ndarray]:
        arrays = {}
        for name, (_, dtypes) in ARRAYS.items():
            value = getattr(self, name)
            if value is None:  # uvs, sh_transfer, tangents, visibility_sample*
                continue
            value = np.asarray(value)
            keep = value.dtype.name in dtypes
            arrays[name] = value if keep else np.asarray(value, dtypes[0])
        d = 6 * int(self.resolution) ** 2
        arrays["floor_runs"] = np.asarray(self.floor_runs, _index_dtype(d)).reshape(-1, 2)
        for i, part in enumerate(self.parts):
            for slot, image in part.textures.items():
                arrays[f"texture_{i}_{slot}"] = np.asarray(image, np.uint8)
        return arrays

    def manifest(self) -> dict:
        return {
            "format": FORMAT,
            "version": VERSION,
            "resolution": int(self.resolution),
            "directions": 6 * int(self.resolution) ** 2,
            "components": self.components,
            "floor_runs": int(len(self.floor_runs)),
            "vertices": int(len(self.vertices)),
            "faces": int(len(self.faces)),
            "floor_points": int(len(self.floor_points)),
            "floor_shape": [int(s) for s in self.floor_shape],
            "has_uvs": self.uvs is not None,
            "has_tangents": self.tangents is not None,
            "sh_order": self.sh_order,
            "visibility_sample": 0
            if self.visibility_sample is None
            else int(len(self.visibility_sample)),
            "floor_bounce": 0
            if self.floor_bounce_indptr is None
            else int(len(self.floor_bounce_weights)),
            "floor_bounce_stride": int(self.floor_bounce_stride)
            if self.floor_bounce_indptr is not None
            else 0,
            "object_bounce": 0
            if self.object_bounce_indptr is None
            else int(len(self.object_bounce_weights)),
            "has_object_bounce": self.object_bounce_indptr is not None,
            "floor_object": 0
            if self.floor_object_indptr is None
            else int(len(self.floor_object_weights)),
            "has_floor_object": self.floor_object_indptr is not None,
            "parts": [
                {
                    "name": part.name,
                    "faces": [int(v) for v in part.faces],
                    "vertices": [int(v) for v in part.vertices],
                    "material": part.material,
                    "textures": sorted(part.textures),
                    "samplers": {k: dict(v) for k, v in sorted(part.samplers.items())},
                }
                for part in self.parts
            ],
            "info": self.info,
        }

    def save(self, path: str | os.PathLike) -> None:
        """Write the asset atomically (any file name; ``.npz`` is customary)."""
        manifest = json.dumps(self.manifest(), default=_json_default).encode()
        arrays = self._arrays()
        _check_shapes(self.manifest(), arrays, path)
        with atomic_path(path) as tmp, open(tmp, "wb") as f:
            np.savez(f, manifest=np.frombuffer(manifest, dtype=np.uint8), **arrays)


def _index_dtype(directions: int) -> str:
    return "uint16" if directions < 1 << 16 else "uint32"


def _json_default(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"cannot store {type(value).__name__} in the manifest")


def _expected(manifest: dict) -> dict[str, tuple[tuple[int, ...], tuple[str, ...]]]:
    """Array name → (shape, accepted dtypes) that the manifest implies (``ARRAYS``)."""
    counts = {
        "n": manifest["vertices"],
        "f": manifest["faces"],
        "p": manifest["floor_points"],
        "d": manifest["directions"],
        "k": manifest["components"],
        "p1": manifest["floor_points"] + 1,
        "r": manifest["floor_runs"],
        "t": manifest.get("sh_order", 0) ** 2,
        "s": manifest.get("visibility_sample", 0),
        "b": (manifest["directions"] + 7) // 8,
        "n1": manifest["vertices"] + 1,
        "z": manifest.get("floor_bounce", 0),
        "zo": manifest.get("object_bounce", 0),
        "zf": manifest.get("floor_object", 0),
    }
    out = {}
    for name, (shape, dtypes) in ARRAYS.items():
        if name == "uvs" and not manifest["has_uvs"]:
            continue
        if name == "tangents" and not manifest.get("has_tangents", False):
            continue
        if name == "sh_transfer" and not manifest.get("sh_order", 0):
            continue
        if name.startswith("visibility_sample") and not manifest.get("visibility_sample", 0):
            continue
        if name.startswith("floor_bounce") and not manifest.get("floor_bounce_stride", 0):
            continue
        if name.startswith("object_bounce") and not manifest.get("has_object_bounce", False):
            continue
        if name.startswith("floor_object") and not manifest.get("has_floor_object", False):
            continue
        out[name] = (
            tuple(counts[s] if isinstance(s, str) else s for s in shape),
            dtypes,
        )
    return out


def _check_shapes(manifest: dict, arrays: dict, path) -> None:
    if manifest["directions"] != 6 * manifest["resolution"] ** 2:
        raise PrtarError(
            f"manifest says {manifest['directions']} directions for resolution "
            f"{manifest['resolution']} (expected {6 * manifest['resolution'] ** 2})",
            path,
        )
    gy, gx = manifest["floor_shape"]
    if gy * gx != manifest["floor_points"]:
        raise PrtarError(
            f"floor_shape {gy}×{gx} does not match {manifest['floor_points']} floor points", path
        )
    for name, (shape, dtypes) in _expected(manifest).items():
        if name not in arrays:
            raise PrtarError(f"asset has no array {name!r}", path)
        a = arrays[name]
        if tuple(a.shape) != shape:
            raise PrtarError(f"{name} has shape {tuple(a.shape)}, expected {shape}", path)
        if a.dtype.name not in dtypes:
            raise PrtarError(f"{name} has dtype {a.dtype}, expected {' or '.join(dtypes)}", path)
    for name in _texture_names(manifest):
        a = arrays.get(name)
        if a is None:
            raise PrtarError(f"asset has no array {name!r}", path)
        if a.dtype != np.uint8 or a.ndim != 3:
            raise PrtarError(f"{name} must be (h, w, c) uint8, got {a.shape} {a.dtype}", path)
    _check_parts(manifest, path)
    if len(arrays["faces"]) and (
        arrays["faces"].min() < 0 or arrays["faces"].max() >= manifest["vertices"]
    ):
        raise PrtarError("faces index vertices out of range", path)


def _texture_names(manifest: dict) -> list[str]:
    """The texture arrays a manifest implies: ``texture_<i>_<slot>`` (v4), ``texture_<slot>``
    (v3)."""
    if "parts" not in manifest:
        return [f"texture_{slot}" for slot in manifest["textures"]]
    return [f"texture_{i}_{s}" for i, p in enumerate(manifest["parts"]) for s in p["textures"]]


def _check_parts(manifest: dict, path) -> None:
    """The parts' face and vertex ranges: contiguous, in order, covering the mesh."""
    if "parts" not in manifest:
        return
    parts = manifest["parts"]
    ok = isinstance(parts, list) and len(parts) > 0
    for key, total in (("faces", manifest["faces"]), ("vertices", manifest["vertices"])):
        if not ok:
            break
        try:
            ranges = [(int(p[key][0]), int(p[key][1])) for p in parts]
            ok = all(isinstance(p["material"], dict) for p in parts)
        except (KeyError, TypeError, IndexError, ValueError):
            ok = False
            break
        stops = [0] + [b for _, b in ranges]
        ok = ok and all(a == s and b >= a for (a, b), s in zip(ranges, stops, strict=False))
        ok = ok and stops[-1] == total
    if not ok:
        raise PrtarError("the parts table is corrupt (ranges must cover the mesh in order)", path)


def _samplers(samplers, path) -> dict:
    """A part's manifest ``samplers`` checked (``prtar.materials.texture.Sampler``) and in
    glTF's form; PrtarError naming the file when they are not glTF samplers."""
    if not isinstance(samplers, dict):
        raise PrtarError(f"the parts table is corrupt (samplers {samplers!r})", path)
    try:
        return {str(slot): Sampler.from_gltf(value).gltf() for slot, value in samplers.items()}
    except PrtarError as exc:
        raise PrtarError(f"the parts table is corrupt ({exc})", path) from None


def _parts(manifest: dict, arrays: dict, path=None) -> list[Part]:
    """The manifest's parts with their textures (a v3 asset: one part)."""
    if "parts" not in manifest:
        textures = {slot: arrays[f"texture_{slot}"] for slot in manifest["textures"]}
        return [whole(manifest["faces"], manifest["vertices"], manifest["material"], textures)]
    return [
        Part(
            str(p.get("name", "")),
            tuple(p["faces"]),
            tuple(p["vertices"]),
            dict(p["material"]),
            {slot: arrays[f"texture_{i}_{slot}"] for slot in p["textures"]},
            _samplers(p.get("samplers", {}), path),
        )
        for i, p in enumerate(manifest["parts"])
    ]


#: Largest direction-grid resolution R an asset may declare (6R² directions a vertex).
MAX_RESOLUTION = 1024
#: Largest SH order of the transfer vectors (``sh_transfer``: order² coefficients).
MAX_SH_ORDER = 8
#: Largest texture a part may hold, bytes (a 16K RGBA texture).
MAX_TEXTURE_BYTES = 4 * checks.PIXEL_BUDGET
#: Largest manifest member, bytes.
MAX_MANIFEST_BYTES = 64 << 20

_Unit = Annotated[float, Meta(ge=0.0, le=1.0)]
_Slot = Literal[_TEXTURE_SLOTS]


class _Material(msgspec.Struct):
    """The glTF factors of a part's material a renderer reads (other keys are kept as they
    are): colours and factors in [0, 1], emission ≥ 0."""

    baseColorFactor: Annotated[tuple[_Unit, ...], Meta(min_length=3, max_length=4)] = (1.0,) * 4
    metallicFactor: _Unit = 1.0
    roughnessFactor: _Unit = 1.0
    emissiveFactor: tuple[checks.NonNegative, checks.NonNegative, checks.NonNegative] = (0.0,) * 3
    normalTexture: dict[str, Any] = {}


class _Part(msgspec.Struct, forbid_unknown_fields=True):
    faces: tuple[checks.Count, checks.Count]
    vertices: tuple[checks.Count, checks.Count]
    material: _Material
    textures: list[_Slot]
    name: str = ""
    samplers: dict[str, Any] = {}


class _Manifest(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    """The manifest's schema (module docstring), common to versions 3 and 4."""

    format: Literal["prtar-asset"]
    version: int
    resolution: Annotated[int, Meta(ge=1, le=MAX_RESOLUTION)]
    directions: Annotated[int, Meta(ge=6, le=6 * MAX_RESOLUTION**2)]
    components: Annotated[int, Meta(ge=0, le=6 * MAX_RESOLUTION**2)]
    floor_runs: checks.Count
    vertices: Annotated[int, Meta(ge=1, le=2**31 - 1)]
    faces: Annotated[int, Meta(ge=1, le=2**31 - 1)]
    floor_points: checks.Count
    floor_shape: tuple[checks.Count, checks.Count]
    has_uvs: bool
    has_tangents: bool = False
    sh_order: Annotated[int, Meta(ge=0, le=MAX_SH_ORDER)] = 0
    visibility_sample: checks.Count = 0
    floor_bounce: checks.Count = 0
    floor_bounce_stride: Annotated[int, Meta(ge=0, le=MAX_RESOLUTION)] = 0
    object_bounce: checks.Count = 0
    has_object_bounce: bool = False
    floor_object: checks.Count = 0
    has_floor_object: bool = False
    info: dict[str, Any] = {}


class _ManifestV4(_Manifest):
    parts: Annotated[list[_Part], Meta(min_length=1)]


class _ManifestV3(_Manifest):
    material: _Material
    textures: list[_Slot]


_SCHEMAS = {3: _ManifestV3, 4: _ManifestV4}


def read_manifest(path: str | os.PathLike) -> dict:
    """The manifest of an asset file without reading its arrays, checked like :func:`load`'s
    (format, version, schema) and the archive's member list against the arrays it implies (a
    batch's "is this output complete and current" test)."""
    _check_archive(path)
    manifest = _read_manifest(path)
    try:
        with zipfile.ZipFile(path) as z:
            names = {n.removesuffix(".npy") for n in z.namelist()}
    except (OSError, ValueError, zipfile.BadZipFile) as exc:
        raise PrtarError(f"asset archive is corrupt: {exc}", path) from None
    wanted = set(_expected(manifest)) | set(_texture_names(manifest))
    if wanted - names:
        raise PrtarError(f"asset has no array {sorted(wanted - names)[0]!r}", path)
    return manifest


def _read_manifest(path) -> dict:
    blob = checks.read_members(
        path, {"manifest": ((None,), ("uint8",))}, "asset archive", MAX_MANIFEST_BYTES
    )
    if "manifest" not in blob:
        raise PrtarError("not a prtar asset (no manifest)", path)
    return _parse_manifest(blob["manifest"], path)


def _check_archive(path) -> None:
    if not os.path.isfile(path):
        raise PrtarError("no such asset file", path)
    if not zipfile.is_zipfile(path):  # np.load would guess "pickled data" for any other bytes
        raise PrtarError("not a prtar asset (not an .npz archive)", path)


def _parse_manifest(blob: np.ndarray, path) -> dict:
    """The manifest's JSON checked against its version's schema, as a dict with every
    optional key filled in."""
    try:
        manifest = json.loads(blob.tobytes().decode())
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        raise PrtarError(f"asset manifest is not valid JSON: {exc}", path) from None
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
        raise PrtarError(f"not a prtar asset (format is not {FORMAT!r})", path)
    version = manifest.get("version")
    if type(version) is int and version < min(READABLE_VERSIONS):
        raise PrtarError(
            f"asset format version {version} is from an older prtar (its floor shadows were "
            f"SSDFs; this prtar reads version {VERSION}): run `prtar precompute` again",
            path,
        )
    if type(version) is not int or version not in READABLE_VERSIONS:
        raise PrtarError(
            f"asset format version {manifest.get('version')!r} is not supported "
            f"(this prtar reads versions {', '.join(map(str, READABLE_VERSIONS))}); "
            "run `prtar precompute` again",
            path,
        )
    checked = checks.decode(manifest, _SCHEMAS[version], path, "asset manifest")
    out = msgspec.to_builtins(checked)
    # the materials as the file has them (the schema checks the factors a renderer reads)
    if version == 3:
        out["material"] = dict(manifest["material"])
    else:
        for part, raw in zip(out["parts"], manifest["parts"], strict=True):
            part["material"] = dict(raw["material"])
    return out


def _floor_runs(manifest: dict, arrays: dict, path) -> np.ndarray:
    """The floor runs as int64, after checking they index what they claim to."""
    indptr, runs = arrays["floor_run_indptr"], arrays["floor_runs"].astype(np.int64)
    bad = (
        len(indptr) == 0
        or indptr[0] != 0
        or indptr[-1] != len(runs)
        or np.any(np.diff(indptr) < 0)
        or (len(runs) and (runs.min() < 0 or runs.max() > manifest["directions"]))
        or np.any(runs[:, 1] <= runs[:, 0])
    )
    if bad:
        raise PrtarError("floor_runs is corrupt (runs and their index disagree)", path)
    return runs


#: Arrays whose values must be finite (every float array of the contract).
_FINITE = (
    "vertices",
    "normals",
    "uvs",
    "tangents",
    "local_to_world",
    "ssdf_mean",
    "ssdf_basis",
    "coefficients",
    "floor_points",
    "sh_transfer",
    "floor_bounce_weights",
    "object_bounce_weights",
    "floor_object_weights",
)


def _check_values(manifest: dict, arrays: dict, path) -> None:
    """Every array's values: finite floats, indices in range, textures of 1–4 channels."""
    for name in _FINITE:
        if name in arrays:
            checks.finite(arrays[name], name, path)
    checks.indices(arrays["faces"], manifest["vertices"], "faces", path)
    if "visibility_sample" in arrays:
        checks.indices(arrays["visibility_sample"], manifest["vertices"], "visibility_sample", path)
    if "floor_bounce_indptr" in arrays:
        _check_floor_bounce(manifest, arrays, path)
    for prefix in ("object_bounce", "floor_object"):
        if f"{prefix}_indptr" in arrays:
            _check_csr(arrays, prefix, manifest[prefix], manifest["vertices"], path)
    for name in _texture_names(manifest):
        a = arrays[name]
        if a.ndim != 3 or not 1 <= a.shape[2] <= 4 or 0 in a.shape:
            raise PrtarError(
                f"{name} must be (h, w, c) uint8 with 1–4 channels, got {a.shape}", path
            )


def _check_csr(arrays: dict, prefix: str, nonzeros: int, columns: int, path) -> None:
    """A CSR matrix's arrays ``prefix``_indptr / _indices / _weights: an index that runs from
    0 to the nonzeros, columns in range, weights ≥ 0 (solid angles)."""
    indptr = arrays[f"{prefix}_indptr"]
    if indptr[0] != 0 or indptr[-1] != nonzeros or np.any(np.diff(indptr) < 0):
        raise PrtarError(f"{prefix}_indptr is corrupt (it must run from 0 to the nonzeros)", path)
    checks.indices(arrays[f"{prefix}_indices"], columns, f"{prefix}_indices", path)
    checks.nonnegative(arrays[f"{prefix}_weights"], f"{prefix}_weights", path)


def _check_floor_bounce(manifest: dict, arrays: dict, path) -> None:
    """The floor-bounce CSR arrays (:func:`_check_csr`), columns the floor cells."""
    cy, cx = bounce.cell_shape(manifest["floor_shape"], manifest["floor_bounce_stride"])
    _check_csr(arrays, "floor_bounce", manifest["floor_bounce"], cy * cx + 1, path)


def load(path: str | os.PathLike) -> Asset:
    """Read an asset written by :meth:`Asset.save`, checking it (module docstring): the
    manifest against its schema, each member's shape and dtype before it is decompressed,
    then the values (finite, indices in range)."""
    _check_archive(path)
    manifest = _read_manifest(path)
    if manifest["directions"] != 6 * manifest["resolution"] ** 2:
        raise PrtarError(
            f"manifest says {manifest['directions']} directions for resolution "
            f"{manifest['resolution']} (expected {6 * manifest['resolution'] ** 2})",
            path,
        )
    wanted = dict(_expected(manifest))
    for name in _texture_names(manifest):
        wanted[name] = ((None, None, range(1, 5)), ("uint8",))
    arrays = checks.read_members(path, wanted, "asset archive", MAX_TEXTURE_BYTES)
    _check_shapes(manifest, arrays, path)
    _check_values(manifest, arrays, path)
    arrays["floor_runs"] = _floor_runs(manifest, arrays, path)
    return Asset(
        **{name: arrays.get(name) for name in ARRAYS},
        parts=_parts(manifest, arrays, path),
        resolution=int(manifest["resolution"]),
        floor_shape=tuple(manifest["floor_shape"]),
        info=manifest.get("info", {}),
        floor_bounce_stride=int(manifest.get("floor_bounce_stride", 0)),
    )
