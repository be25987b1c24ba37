"""The asset file: mesh + SSDF basis + per-vertex coefficients + floor SSDFs (SPEC §1 step 6).

Format: one NumPy ``.npz`` archive (zip, no pickles) holding

- ``manifest``: a uint8 array of UTF-8 JSON — ``{"format": "prtar-asset", "version": 2,
  "resolution": R, "directions": 6R², "components": K, "floor_components": Kf,
  "vertices": n, "faces": f, "floor_points": p, "floor_shape": [gy, gx], "material": {...},
  "textures": [slot, ...], "has_uvs": bool, "info": {...}}`` (``info``: source file,
  placement, error figures, timings — free-form, for people);
- the arrays of the contract in ``docs/architecture.md`` under their own names, textures as
  ``texture_<slot>``.

All SSDF values are radians. Writing is atomic; :func:`load` checks the format, the version
and every array's shape and dtype and says exactly what is wrong.

Version 2 (this one) lets the per-point PCA coefficients be float16 where that still meets
the precompute's error target (``prtar.visibility.pca.storage_dtype``: half the size of the
biggest arrays of a large asset); version 1 files (all float32) are still read. The arrays and
their shapes are one table, :data:`ARRAYS`: a new field is one row there plus its dataclass
field.
"""

from __future__ import annotations

import json
import os
import zipfile
from dataclasses import dataclass, field

import numpy as np

from prtar.errors import PrtarError
from prtar.fileio import atomic_path

FORMAT = "prtar-asset"
VERSION = 2
#: Versions this prtar reads (1: every SSDF array float32).
READABLE_VERSIONS = (1, 2)

#: name → (shape in the manifest's counts: n vertices, f faces, p floor points, d directions,
#: k / kf components; dtypes accepted, the first is the one written unless the array is
#: already of another accepted dtype). "uvs" is there only when the manifest has_uvs.
ARRAYS: dict[str, tuple[tuple[str | int, ...], tuple[str, ...]]] = {
    "vertices": (("n", 3), ("float32",)),
    "faces": (("f", 3), ("int32",)),
    "normals": (("n", 3), ("float32",)),
    "uvs": (("n", 2), ("float32",)),
    "local_to_world": ((4, 4), ("float64",)),
    "ssdf_mean": (("d",), ("float32",)),
    "ssdf_basis": (("k", "d"), ("float32",)),
    "coefficients": (("n", "k"), ("float32", "float16")),
    "floor_points": (("p", 3), ("float32",)),
    "floor_ssdf_mean": (("d",), ("float32",)),
    "floor_ssdf_basis": (("kf", "d"), ("float32",)),
    "floor_coefficients": (("p", "kf"), ("float32", "float16")),
}


@dataclass
class Asset:
    """Everything the renderers need about one object (contract: ``docs/architecture.md``).

    vertices (n, 3) float32 metres on the floor z = 0, faces (f, 3) int32, normals (n, 3)
    float32, uvs (n, 2) float32 | None, material dict, textures {slot: (h, w, c) uint8},
    local_to_world (4, 4), resolution R, ssdf_mean (6R²,), ssdf_basis (K, 6R²),
    coefficients (n, K), floor_points (p, 3), floor_shape (gy, gx), floor_ssdf_mean (6R²,),
    floor_ssdf_basis (Kf, 6R²), floor_coefficients (p, Kf) — SSDFs in radians, float32
    (the two coefficient arrays float16 where they meet the error target: ``ARRAYS``).
    """

    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    uvs: np.ndarray | None
    material: dict
    textures: dict
    local_to_world: np.ndarray
    resolution: int
    ssdf_mean: np.ndarray
    ssdf_basis: np.ndarray
    coefficients: np.ndarray
    floor_points: np.ndarray
    floor_shape: tuple[int, int]
    floor_ssdf_mean: np.ndarray
    floor_ssdf_basis: np.ndarray
    floor_coefficients: np.ndarray
    info: dict = field(default_factory=dict)

    @property
    def directions(self) -> np.ndarray:
        """The direction grid, ``sg.grids.cube_directions(R)`` flattened.  (6R², 3) float"""
        from prtar.sg import grids

        return grids.cube_directions(self.resolution).reshape(-1, 3)

    @property
    def components(self) -> int:
        return int(self.ssdf_basis.shape[0])

    def ssdf(self, indices=slice(None)) -> np.ndarray:
        """Reconstructed SSDF of vertices ``indices``.  →  (m, 6R²) float32 radians"""
        return self.ssdf_mean + self.coefficients[indices] @ self.ssdf_basis

    def floor_ssdf(self, indices=slice(None)) -> np.ndarray:
        """Reconstructed SSDF of floor points ``indices``.  →  (m, 6R²) float32 radians"""
        return self.floor_ssdf_mean + self.floor_coefficients[indices] @ self.floor_ssdf_basis

    def _arrays(self) -> dict[str, np.ndarray]:
        arrays = {}
        for name, (_, dtypes) in ARRAYS.items():
            value = getattr(self, name)
            if value is None:  # uvs
                continue
            value = np.asarray(value)
            keep = value.dtype.name in dtypes
            arrays[name] = value if keep else np.asarray(value, dtypes[0])
        for slot, image in self.textures.items():
            arrays[f"texture_{slot}"] = np.asarray(image, np.uint8)
        return arrays

    def manifest(self) -> dict:
        return {
            "format": FORMAT,
            "version": VERSION,
            "resolution": int(self.resolution),
            "directions": 6 * int(self.resolution) ** 2,
            "components": self.components,
            "floor_components": int(self.floor_ssdf_basis.shape[0]),
            "vertices": int(len(self.vertices)),
            "faces": int(len(self.faces)),
            "floor_points": int(len(self.floor_points)),
            "floor_shape": [int(s) for s in self.floor_shape],
            "has_uvs": self.uvs is not None,
            "material": self.material,
            "textures": sorted(self.textures),
            "info": self.info,
        }

    def save(self, path: str | os.PathLike) -> None:
        """Write the asset atomically (any file name; ``.npz`` is customary)."""
        manifest = json.dumps(self.manifest(), default=_json_default).encode()
        arrays = self._arrays()
        _check_shapes(self.manifest(), arrays, path)
        with atomic_path(path) as tmp, open(tmp, "wb") as f:
            np.savez(f, manifest=np.frombuffer(manifest, dtype=np.uint8), **arrays)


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
        "kf": manifest["floor_components"],
    }
    version = manifest.get("version", VERSION)
    out = {}
    for name, (shape, dtypes) in ARRAYS.items():
        if name == "uvs" and not manifest["has_uvs"]:
            continue
        out[name] = (
            tuple(counts[s] if isinstance(s, str) else s for s in shape),
            dtypes[:1] if version == 1 else dtypes,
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
    for slot in manifest["textures"]:
        a = arrays.get(f"texture_{slot}")
        if a is None:
            raise PrtarError(f"asset has no array 'texture_{slot}'", path)
        if a.dtype != np.uint8 or a.ndim != 3:
            raise PrtarError(
                f"texture_{slot} must be (h, w, c) uint8, got {a.shape} {a.dtype}", path
            )
    if len(arrays["faces"]) and (
        arrays["faces"].min() < 0 or arrays["faces"].max() >= manifest["vertices"]
    ):
        raise PrtarError("faces index vertices out of range", path)


_REQUIRED_KEYS = (
    "resolution",
    "directions",
    "components",
    "floor_components",
    "vertices",
    "faces",
    "floor_points",
    "floor_shape",
    "has_uvs",
    "material",
    "textures",
)


def read_manifest(path: str | os.PathLike) -> dict:
    """The manifest of an asset file without reading its arrays, checked like :func:`load`'s
    (format, version, required keys) and the archive's member list against the arrays it
    implies (a batch's "is this output complete and current" test)."""
    _check_archive(path)
    try:
        with zipfile.ZipFile(path) as z:
            names = {n.removesuffix(".npy") for n in z.namelist()}
            if "manifest" not in names:
                raise PrtarError("not a prtar asset (no manifest)", path)
            with z.open("manifest.npy") as f:
                blob = np.lib.format.read_array(f, allow_pickle=False)
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise PrtarError(f"asset archive is corrupt: {exc}", path) from None
    manifest = _parse_manifest(blob, path)
    wanted = set(_expected(manifest)) | {f"texture_{t}" for t in manifest["textures"]}
    if wanted - names:
        raise PrtarError(f"asset has no array {sorted(wanted - names)[0]!r}", path)
    return manifest


def _check_archive(path) -> None:
    if not os.path.isfile(path):
        raise PrtarError("no such asset file", path)
    if not zipfile.is_zipfile(path):  # np.load would guess "pickled data" for any other bytes
        raise PrtarError("not a prtar asset (not an .npz archive)", path)


def _parse_manifest(blob: np.ndarray, path) -> dict:
    try:
        manifest = json.loads(blob.tobytes().decode())
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise PrtarError(f"asset manifest is not valid JSON: {exc}", path) from None
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
        raise PrtarError(f"not a prtar asset (format is not {FORMAT!r})", path)
    if manifest.get("version") not in READABLE_VERSIONS:
        raise PrtarError(
            f"asset format version {manifest.get('version')!r} is not supported "
            f"(this prtar reads versions {', '.join(map(str, READABLE_VERSIONS))}); "
            "run `prtar precompute` again",
            path,
        )
    missing = [k for k in _REQUIRED_KEYS if k not in manifest]
    if missing:
        raise PrtarError(f"asset manifest lacks {', '.join(missing)}", path)
    return manifest


def load(path: str | os.PathLike) -> Asset:
    """Read an asset written by :meth:`Asset.save`, checking it (module docstring)."""
    _check_archive(path)
    try:
        archive = np.load(path, allow_pickle=False)
    except (OSError, ValueError, zipfile.BadZipFile) as exc:
        raise PrtarError(f"not a prtar asset (unreadable archive: {exc})", path) from None
    with archive:
        try:
            arrays = {name: archive[name] for name in archive.files}
        except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
            raise PrtarError(f"asset archive is corrupt: {exc}", path) from None
    if "manifest" not in arrays:
        raise PrtarError("not a prtar asset (no manifest)", path)
    manifest = _parse_manifest(arrays.pop("manifest"), path)
    _check_shapes(manifest, arrays, path)
    return Asset(
        **{name: arrays.get(name) for name in ARRAYS},
        material=manifest["material"],
        textures={slot: arrays[f"texture_{slot}"] for slot in manifest["textures"]},
        resolution=int(manifest["resolution"]),
        floor_shape=tuple(manifest["floor_shape"]),
        info=manifest.get("info", {}),
    )
