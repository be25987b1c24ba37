"""The asset file: mesh + SSDF basis + per-vertex coefficients + floor SSDFs (SPEC §1 step 6).

Format: one NumPy ``.npz`` archive (zip, no pickles) holding

- ``manifest``: a uint8 array of UTF-8 JSON — ``{"format": "prtar-asset", "version": 2,
  "resolution": R, "directions": 6R², "components": K, "floor_components": Kf,
  "vertices": n, "faces": f, "floor_points": p, "floor_shape": [gy, gx], "material": {...},
  "textures": [slot, ...], "has_uvs": bool, "sh_order": 3, "info": {...}}`` (``info``:
  source file, placement, error figures, timings — free-form, for people);
- the arrays of the contract in ``docs/architecture.md`` under their own names, textures as
  ``texture_<slot>``.

Version 2 added ``sh_transfer (n, sh_order²)``: each vertex's order-3 SH diffuse transfer
vector t_lm = ∫ V(ω) max(0, n·ω) Y_lm(ω) dω from its ray-cast visibility
(``prtar.visibility.transfer``), for the hybrid diffuse term that shades what the SG lobes
leave of the light (``prtar.render.shading``); ``sh_order`` 0 = none. All SSDF values are
radians. Writing is atomic; :func:`load` checks the format, the version
and every array's shape and dtype and says exactly what is wrong.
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
#: 2: per-vertex SH transfer vectors (``sh_transfer``) beside the SSDF.
VERSION = 2


@dataclass
class Asset:
    """Everything the renderers need about one object (contract: ``docs/architecture.md``).

    vertices (n, 3) float32 metres on the floor z = 0, faces (f, 3) int32, normals (n, 3)
    float32, uvs (n, 2) float32 | None, material dict, textures {slot: (h, w, c) uint8},
    local_to_world (4, 4), resolution R, ssdf_mean (6R²,), ssdf_basis (K, 6R²),
    coefficients (n, K), floor_points (p, 3), floor_shape (gy, gx), floor_ssdf_mean (6R²,),
    floor_ssdf_basis (Kf, 6R²), floor_coefficients (p, Kf) — SSDFs in radians, float32.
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
    sh_transfer: np.ndarray | None = None

    @property
    def sh_order(self) -> int:
        """SH order (bands) of ``sh_transfer``; 0 when the asset has none."""
        if self.sh_transfer is None:
            return 0
        return int(round(np.sqrt(np.shape(self.sh_transfer)[1])))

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
        arrays = {
            "vertices": np.asarray(self.vertices, np.float32),
            "faces": np.asarray(self.faces, np.int32),
            "normals": np.asarray(self.normals, np.float32),
            "local_to_world": np.asarray(self.local_to_world, np.float64),
            "ssdf_mean": np.asarray(self.ssdf_mean, np.float32),
            "ssdf_basis": np.asarray(self.ssdf_basis, np.float32),
            "coefficients": np.asarray(self.coefficients, np.float32),
            "floor_points": np.asarray(self.floor_points, np.float32),
            "floor_ssdf_mean": np.asarray(self.floor_ssdf_mean, np.float32),
            "floor_ssdf_basis": np.asarray(self.floor_ssdf_basis, np.float32),
            "floor_coefficients": np.asarray(self.floor_coefficients, np.float32),
        }
        if self.uvs is not None:
            arrays["uvs"] = np.asarray(self.uvs, np.float32)
        if self.sh_transfer is not None:
            arrays["sh_transfer"] = np.asarray(self.sh_transfer, np.float32)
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
            "sh_order": self.sh_order,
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


def _expected(manifest: dict) -> dict[str, tuple[tuple[int, ...], str]]:
    """Array name → (shape, dtype kind+size) that the manifest implies."""
    n, f, p = manifest["vertices"], manifest["faces"], manifest["floor_points"]
    d, k, kf = manifest["directions"], manifest["components"], manifest["floor_components"]
    out = {
        "vertices": ((n, 3), "float32"),
        "faces": ((f, 3), "int32"),
        "normals": ((n, 3), "float32"),
        "local_to_world": ((4, 4), "float64"),
        "ssdf_mean": ((d,), "float32"),
        "ssdf_basis": ((k, d), "float32"),
        "coefficients": ((n, k), "float32"),
        "floor_points": ((p, 3), "float32"),
        "floor_ssdf_mean": ((d,), "float32"),
        "floor_ssdf_basis": ((kf, d), "float32"),
        "floor_coefficients": ((p, kf), "float32"),
    }
    if manifest["has_uvs"]:
        out["uvs"] = ((n, 2), "float32")
    if manifest.get("sh_order", 0):
        out["sh_transfer"] = ((n, manifest["sh_order"] ** 2), "float32")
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
    for name, (shape, dtype) in _expected(manifest).items():
        if name not in arrays:
            raise PrtarError(f"asset has no array {name!r}", path)
        a = arrays[name]
        if tuple(a.shape) != shape:
            raise PrtarError(f"{name} has shape {tuple(a.shape)}, expected {shape}", path)
        if a.dtype != np.dtype(dtype):
            raise PrtarError(f"{name} has dtype {a.dtype}, expected {dtype}", path)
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


def load(path: str | os.PathLike) -> Asset:
    """Read an asset written by :meth:`Asset.save`, checking it (module docstring)."""
    if not os.path.isfile(path):
        raise PrtarError("no such asset file", path)
    if not zipfile.is_zipfile(path):  # np.load would guess "pickled data" for any other bytes
        raise PrtarError("not a prtar asset (not an .npz archive)", path)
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
    try:
        manifest = json.loads(arrays.pop("manifest").tobytes().decode())
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise PrtarError(f"asset manifest is not valid JSON: {exc}", path) from None
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
        raise PrtarError(f"not a prtar asset (format is not {FORMAT!r})", path)
    if manifest.get("version") != VERSION:
        raise PrtarError(
            f"asset format version {manifest.get('version')!r} is not supported "
            f"(this prtar reads version {VERSION}); run `prtar precompute` again",
            path,
        )
    missing = [k for k in _REQUIRED_KEYS if k not in manifest]
    if missing:
        raise PrtarError(f"asset manifest lacks {', '.join(missing)}", path)
    _check_shapes(manifest, arrays, path)
    return Asset(
        vertices=arrays["vertices"],
        faces=arrays["faces"],
        normals=arrays["normals"],
        uvs=arrays.get("uvs"),
        material=manifest["material"],
        textures={slot: arrays[f"texture_{slot}"] for slot in manifest["textures"]},
        local_to_world=arrays["local_to_world"],
        resolution=int(manifest["resolution"]),
        ssdf_mean=arrays["ssdf_mean"],
        ssdf_basis=arrays["ssdf_basis"],
        coefficients=arrays["coefficients"],
        floor_points=arrays["floor_points"],
        floor_shape=tuple(manifest["floor_shape"]),
        floor_ssdf_mean=arrays["floor_ssdf_mean"],
        floor_ssdf_basis=arrays["floor_ssdf_basis"],
        floor_coefficients=arrays["floor_coefficients"],
        info=manifest.get("info", {}),
        sh_transfer=arrays.get("sh_transfer"),
    )
