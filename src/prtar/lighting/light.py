"""The ``Light``: the diffuse SG mixture L* and the prefiltered specular levels Γ̄ (contract in
docs/architecture.md), built from an environment map and kept in one versioned file.

File format (``.npz``, no pickles): a ``manifest`` entry holding JSON
``{"format": "prtar-light", "version": 2, "lobes": n, "sharpness_levels": [...],
"level_resolutions": [...], "source": {...}}`` and the arrays ``lobe_axes (n, 3)``,
``lobe_sharpness (n,)``, ``lobe_amplitude (n, 3)``, ``level_<l> (6, R_l, R_l, 3)`` float32,
``environment (H, 2H, 3)`` float32 (the working-resolution source, for ground truth) and,
when present, ``residual_sh (9, 3)``: the order-3 SH projection (l ≤ 2, ``prtar.lighting.sh``)
of what the lobes leave, L − L*, for the hybrid diffuse term (``prtar.render.shading``). A
file without it (written before the hybrid) is read as a lobes-only light.
"""

from __future__ import annotations

import json
import os
import time
import zipfile
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Any, Literal

import msgspec
import numpy as np
from msgspec import Meta

from prtar import checks, tol
from prtar.errors import PrtarError
from prtar.fileio import atomic_path
from prtar.lighting import fit as _fit
from prtar.lighting import prefilter as _prefilter
from prtar.lighting import sh as _sh
from prtar.lighting.envmap import resample_equirect, validate_radiance
from prtar.sg import grids
from prtar.sg.core import SGArray, unit_integral

FORMAT = "prtar-light"
#: 2: equirectangular maps read in Blender's orientation (version 1 read them mirrored, so its
#: lobes and levels light the object from the mirror image of the room).
VERSION = 2
#: Working resolution of the map (rows; columns twice that): the fit and prefilter run on it.
WORKING_HEIGHT = 256
#: Working rows for a live fisheye feed: the whole per-frame update (convert + warm fit +
#: prefilter) then fits the live-update target (docs/benchmarks.md, "Lighting"), at the cost of
#: 1.4° instead of 0.7° detail in the two sharpest specular levels.
LIVE_WORKING_HEIGHT = 128
#: SH order of the residual light (3 bands, 9 coefficients: "order-2 SH" in docs/accuracy.md).
RESIDUAL_SH_ORDER = 3
#: A lobe moved to the residual by at least 1 − this share leaves the lobe list (``split``).
MOVED_WHOLE = 1e-6


def _sg_power(lobes: SGArray) -> np.ndarray:
    """∫ G of each lobe, per channel.  →  (n, 3)"""
    return (
        np.asarray(lobes.amplitude, dtype=float).reshape(len(lobes), -1)
        * unit_integral(lobes.sharpness)[:, None]
    )


@lru_cache(maxsize=4)
def _equirect_sh_weights(h: int, w: int) -> np.ndarray:
    """(H·W, 9) solid angle × SH basis of an equirect grid: projection is one product."""
    d = grids.equirect_directions(h, w).reshape(-1, 3)
    wts = grids.equirect_solid_angles(h, w).reshape(-1, 1)
    return np.ascontiguousarray(_sh.sh_basis(d, RESIDUAL_SH_ORDER) * wts)


def residual_sh(env: np.ndarray, lobes: SGArray) -> np.ndarray:
    """SH coefficients of L − L*: the map's projection less the lobes' closed-form one.

    Parameters
    ----------
    env : (H, 2H, 3) array
        Equirectangular radiance L.
    lobes : SGArray
        The SG light L* (grey or RGB amplitudes).

    Returns
    -------
    (9, 3) float
        Order-3 SH coefficients (``RESIDUAL_SH_ORDER`` bands).
    """
    h, w = env.shape[:2]
    mapped = _equirect_sh_weights(h, w).T @ np.asarray(env, dtype=float).reshape(-1, 3)
    amp = np.asarray(lobes.amplitude, dtype=float)
    amp = np.repeat(amp[:, None], 3, axis=1) if amp.ndim == 1 else amp
    if len(lobes) == 0:
        return mapped
    return mapped - _sh.sg_coefficients(lobes.axes, lobes.sharpness, amp, RESIDUAL_SH_ORDER)


@dataclass
class Light:
    """Diffuse SG lobes + normalised prefiltered cube maps + the source map (world frame, +Z up).

    Parameters
    ----------
    lobes : SGArray
        The diffuse lobes, at most ``prtar.lighting.fit.MAX_LOBES``, amplitude (n, 3).
    prefiltered_levels : list of (6, R_l, R_l, 3) float32
        Γ_L(p, λ_l) / ∫G(·; p, λ_l, 1), one cube map per level.
    sharpness_levels : (L,) float
        λ_l of each level (``prtar.lighting.prefilter.SHARPNESS_LEVELS``, sharpest first).
    environment : (H, 2H, 3) float32, optional
        The equirectangular map at the working resolution.
    source : dict
        Metadata: input file, lens, timings, fit error; ``lamp_lobes``: the first so many
        lobes are detected lamps (``prtar.lighting.fit.detect_lamps``).
    residual_sh : (9, 3) float, optional
        SH of L − L* (module docstring); None for a lobes-only light.
    """

    lobes: SGArray
    prefiltered_levels: list[np.ndarray]
    sharpness_levels: np.ndarray = field(default_factory=lambda: _prefilter.SHARPNESS_LEVELS)
    environment: np.ndarray | None = None
    source: dict = field(default_factory=dict)
    residual_sh: np.ndarray | None = None
    _padded: list[np.ndarray] | None = field(default=None, repr=False, compare=False)

    def irradiance(self, normals: np.ndarray, hybrid: bool = True) -> np.ndarray:
        """∫ L(v) max(0, n·v) dv: the SG fit's, plus (``hybrid``, when the light has it) the
        order-3 SH irradiance of the residual L − L*.

        Parameters
        ----------
        normals : (n, 3) float
            Unit normals.
        hybrid : bool
            Add the SH residual's irradiance.

        Returns
        -------
        (n, 3) float
        """
        normals = np.asarray(normals, dtype=float)
        if normals.ndim != 2 or normals.shape[1] != 3:
            raise ValueError(f"normals must be (n, 3), got {normals.shape}")
        e = _fit.sg_irradiance(self.lobes, normals)
        if hybrid and self.residual_sh is not None:
            e = e + _sh.irradiance(self.residual_sh, normals)
        return e

    def limited(self, max_lobes: int) -> Light:
        """This light with at most ``max_lobes`` lobes, for a renderer's frame budget.

        Keeps the lamps (the first ``source["lamp_lobes"]``) and the most powerful other
        lobes; a dropped lobe's closed-form SH projection moves into ``residual_sh``, so its
        energy and low-frequency shape stay in the hybrid diffuse term (only its sharp detail
        is lost). A light without a residual, or within the budget, comes back as it is.

        Parameters
        ----------
        max_lobes : int
            The renderer's lobe budget.

        Returns
        -------
        Light
        """
        n = len(self.lobes)
        if n <= max_lobes or self.residual_sh is None:
            return self
        max_lobes = max(int(max_lobes), 0)
        lamps = min(int(self.source.get("lamp_lobes", 0)), max_lobes)
        power = _sg_power(self.lobes).sum(axis=1)
        rest = np.arange(lamps, n)
        rest = rest[np.argsort(-power[rest], kind="stable")]
        keep = np.concatenate([np.arange(lamps), rest[: max_lobes - lamps]]).astype(int)
        moved = np.ones(n)
        moved[keep] = 0.0
        light = self.split(moved)
        light.source["lobes_dropped_for_budget"] = int(n - len(keep))
        return light

    def split(self, moved: np.ndarray) -> Light:
        """This light with the share ``moved[j]`` of lobe j shaded through the SH residual.

        Lobe j keeps amplitude (1 − moved[j]) as a lobe and adds moved[j] × its closed-form
        SH projection to ``residual_sh`` (the light's total is unchanged to order 3). A lobe
        moved whole leaves the lobe list (the lamps' count follows). Needs a residual (a light
        without one comes back as it is).

        Parameters
        ----------
        moved : (n,) float
            Each lobe's share to move, in [0, 1].

        Returns
        -------
        Light
        """
        moved = np.clip(np.asarray(moved, dtype=float).reshape(-1), 0.0, 1.0)
        n = len(self.lobes)
        if moved.shape != (n,):
            raise ValueError(f"moved must be ({n},), got {moved.shape}")
        if self.residual_sh is None or not moved.any():
            return self
        amp = np.asarray(self.lobes.amplitude, dtype=float)
        amp = np.repeat(amp[:, None], 3, axis=1) if amp.ndim == 1 else amp
        shifted = _sh.sg_coefficients(
            self.lobes.axes, self.lobes.sharpness, amp * moved[:, None], RESIDUAL_SH_ORDER
        )
        keep = moved < 1.0 - MOVED_WHOLE
        lamps = int(np.count_nonzero(keep[: int(self.source.get("lamp_lobes", 0))]))
        lobes = SGArray(
            self.lobes.axes[keep],
            self.lobes.sharpness[keep],
            (amp * (1.0 - moved[:, None]))[keep],
        )
        return Light(
            lobes,
            self.prefiltered_levels,
            self.sharpness_levels,
            self.environment,
            {**self.source, "lamp_lobes": lamps},
            self.residual_sh + shifted,
            self._padded,
        )

    def specular(self, directions: np.ndarray, sharpness: np.ndarray) -> np.ndarray:
        """Γ_L(p, λ) = ∫ G(v; p, λ, 1) L(v) dv from the prefiltered levels.

        Bilinear in direction, linear in ln λ, clamped to the level range.

        Parameters
        ----------
        directions : (n, 3) float
            Unit lobe axes p.
        sharpness : (n,) float or float
            λ.

        Returns
        -------
        (n, 3) float
        """
        directions = np.asarray(directions, dtype=float)
        if directions.ndim != 2 or directions.shape[1] != 3:
            raise ValueError(f"directions must be (n, 3), got {directions.shape}")
        if self._padded is None:
            self._padded = _prefilter.pad_levels(self.prefiltered_levels)
        return _prefilter.specular(
            self.prefiltered_levels, directions, sharpness, self.sharpness_levels, self._padded
        )

    def save(self, path: str | os.PathLike) -> None:
        """Write the light file atomically (format in the module docstring).

        Parameters
        ----------
        path : str or os.PathLike
            The file to write.
        """
        amp = np.asarray(self.lobes.amplitude, dtype=np.float64)
        if amp.ndim == 1:
            amp = np.repeat(amp[:, None], 3, axis=1)
        manifest = {
            "format": FORMAT,
            "version": VERSION,
            "lobes": len(self.lobes),
            "sharpness_levels": [float(s) for s in self.sharpness_levels],
            "level_resolutions": [int(level.shape[1]) for level in self.prefiltered_levels],
            "source": self.source,
        }
        arrays = {
            "manifest": np.array(json.dumps(manifest)),
            "lobe_axes": self.lobes.axes,
            "lobe_sharpness": self.lobes.sharpness,
            "lobe_amplitude": amp,
        }
        for i, level in enumerate(self.prefiltered_levels):
            arrays[f"level_{i}"] = np.asarray(level, dtype=np.float32)
        if self.environment is not None:
            arrays["environment"] = np.asarray(self.environment, dtype=np.float32)
        if self.residual_sh is not None:
            arrays["residual_sh"] = np.asarray(self.residual_sh, dtype=np.float64)
        with atomic_path(path) as tmp:
            with open(tmp, "wb") as f:
                np.savez_compressed(f, **arrays)


#: Most rows of a light file's map (its working resolution; ``WORKING_HEIGHT`` is written).
MAX_WORKING_HEIGHT = 2048
#: Largest prefiltered level a light file may declare (cube face side, pixels): the
#: prefilter's for the largest map.
MAX_LEVEL_RESOLUTION = _prefilter.cube_resolution(MAX_WORKING_HEIGHT)
#: Most prefiltered levels a light file may declare, and most bytes they may take together.
MAX_LEVELS = 16
MAX_LEVEL_BYTES = 1 << 30
#: Largest manifest member, bytes.
MAX_MANIFEST_BYTES = 16 << 20
#: Negative values in a level or the map down to this share of its largest are the
#: prefilter's rounding (its sums of positive kernels over positive radiance), read as 0.
LEVEL_ROUNDING = 1e-6
#: Largest departure of a stored lobe axis's norm from 1 (a unit direction written by hand
#: with a few digits, e.g. [0.3, 0.2, 0.93], is within it; a zero or scaled axis is not).
AXIS_NORM_TOLERANCE = 1e-2


class _Manifest(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    """The light file's manifest (module docstring): counts bounded, so that no array is
    allocated before its size is known and within reason."""

    format: Literal["prtar-light"]
    version: int
    lobes: Annotated[int, Meta(ge=0, le=_fit.MAX_LOBES)]
    sharpness_levels: Annotated[list[checks.Positive], Meta(min_length=1, max_length=MAX_LEVELS)]
    level_resolutions: Annotated[
        list[Annotated[int, Meta(ge=1, le=MAX_LEVEL_RESOLUTION)]],
        Meta(min_length=1, max_length=MAX_LEVELS),
    ]
    source: dict[str, Any] = {}


def _read_light_manifest(path) -> dict:
    raw = checks.read_members(
        path, {"manifest": ((), ("str",))}, "light file", MAX_MANIFEST_BYTES
    ).get("manifest")
    if raw is None:
        raise PrtarError("corrupt light file (no manifest)", path)
    try:
        manifest = json.loads(str(raw))
    except (json.JSONDecodeError, RecursionError) as exc:
        raise PrtarError(f"corrupt light file (manifest: {exc})", path) from None
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
        what = manifest.get("format") if isinstance(manifest, dict) else manifest
        raise PrtarError(f"not a prtar light file (format {what!r})", path)
    version = manifest.get("version")
    if type(version) is int and version < VERSION:
        raise PrtarError(
            f"light file version {version} is from an older prtar (this one reads "
            f"version {VERSION}; version 1 read HDRIs mirrored): run `prtar light` "
            "again on its source",
            path,
        )
    if type(version) is not int or version != VERSION:
        raise PrtarError(
            f"light file version {version!r} is not supported (this prtar reads version {VERSION})",
            path,
        )
    m = msgspec.to_builtins(checks.decode(manifest, _Manifest, path, "light manifest"))
    if len(m["level_resolutions"]) != len(m["sharpness_levels"]):
        raise PrtarError(
            f"light manifest: {len(m['sharpness_levels'])} sharpness_levels but "
            f"{len(m['level_resolutions'])} level_resolutions",
            path,
        )
    if np.any(np.diff(m["sharpness_levels"]) >= 0):
        raise PrtarError("light manifest: sharpness_levels must decrease", path)
    declared = sum(6 * r * r * 3 * 4 for r in m["level_resolutions"])
    if declared > MAX_LEVEL_BYTES:
        raise PrtarError(
            f"light manifest: level_resolutions {m['level_resolutions']} declare "
            f"{declared / 2**30:.1f} GiB of levels (at most {MAX_LEVEL_BYTES / 2**30:.0f})",
            path,
        )
    return m


def load(path: str | os.PathLike) -> Light:
    """Read a light file written by :meth:`Light.save`; PrtarError if it is not one.

    The manifest is checked against its schema, every array's shape and dtype before it is
    decompressed, then the values: unit lobe axes, sharpness in (0, MAX_SHARPNESS],
    amplitudes, levels and the map finite and ≥ 0, the SH residual finite.

    Parameters
    ----------
    path : str or os.PathLike
        The light file.

    Returns
    -------
    Light
    """
    path = Path(path)
    if not path.is_file():
        raise PrtarError("no such light file", path)
    if not zipfile.is_zipfile(path):  # np.load would guess "pickled data" for any other bytes
        raise PrtarError("not a prtar light file (not an .npz archive)", path)
    manifest = _read_light_manifest(path)
    n = manifest["lobes"]
    floats = ("float32", "float64")
    wanted = {
        "lobe_axes": ((n, 3), floats),
        "lobe_sharpness": ((n,), floats),
        "lobe_amplitude": ((n, 3), floats),
        "environment": ((None, None, 3), floats),
        "residual_sh": ((RESIDUAL_SH_ORDER**2, 3), floats),
    }
    for i, r in enumerate(manifest["level_resolutions"]):
        wanted[f"level_{i}"] = ((6, r, r, 3), floats)
    # the map is the one member of open shape: at most MAX_WORKING_HEIGHT rows of float32
    map_bytes = 2 * MAX_WORKING_HEIGHT**2 * 3 * 4
    arrays = checks.read_members(path, wanted, "light file", map_bytes)
    for name in wanted:
        if name not in arrays and name not in ("environment", "residual_sh"):
            raise PrtarError(f"corrupt light file (no array {name!r})", path)
    axes = checks.finite(arrays["lobe_axes"], "lobe_axes", path)
    if n and np.any(np.abs(np.linalg.norm(axes, axis=1) - 1.0) > AXIS_NORM_TOLERANCE):
        raise PrtarError("lobe_axes must be unit vectors", path)
    sharpness = checks.nonnegative(arrays["lobe_sharpness"], "lobe_sharpness", path, True)
    if np.any(sharpness > tol.MAX_SHARPNESS):
        raise PrtarError(f"lobe_sharpness must be ≤ {tol.MAX_SHARPNESS:g}", path)
    amplitude = checks.nonnegative(arrays["lobe_amplitude"], "lobe_amplitude", path)
    levels = [
        checks.nonnegative(
            arrays[f"level_{i}"], f"level_{i}", path, rounding=LEVEL_ROUNDING
        ).astype(np.float32)
        for i in range(len(manifest["level_resolutions"]))
    ]
    env = arrays.get("environment")
    if env is not None:
        h, w = env.shape[:2]
        if w != 2 * h or not 0 < h <= MAX_WORKING_HEIGHT:
            raise PrtarError(f"corrupt light file (environment shape {env.shape})", path)
        env = checks.nonnegative(env, "environment", path, rounding=LEVEL_ROUNDING)
        env = env.astype(np.float32)
    residual = arrays.get("residual_sh")
    if residual is not None:
        residual = checks.finite(residual, "residual_sh", path).astype(float)
    levels_s = np.asarray(manifest["sharpness_levels"], dtype=float)
    lobes = SGArray(axes, sharpness, amplitude)
    return Light(lobes, levels, levels_s, env, manifest["source"], residual)


def working_environment(env: np.ndarray, height: int = WORKING_HEIGHT) -> np.ndarray:
    """The map at the working resolution, validated (:func:`validate_radiance`).

    Parameters
    ----------
    env : (H, 2H, 3) array
        Equirectangular radiance.
    height : int
        The working rows; a smaller map gets the largest power-of-two height below its own
        (at least 16).

    Returns
    -------
    (h, 2h, 3) float32
    """
    env = validate_radiance(env)
    h = env.shape[0]
    target = int(height)
    while target > h and target > 16:
        target //= 2
    return resample_equirect(env, target)


def from_environment(
    env: np.ndarray,
    lobes: int | None = None,
    previous: Light | SGArray | None = None,
    source: dict | None = None,
    working_height: int = WORKING_HEIGHT,
) -> Light:
    """Fit the diffuse lobes and prefilter the specular levels of an equirect map.

    Parameters
    ----------
    env : (H, 2H, 3) array
        Linear radiance, world frame.
    lobes : int, optional
        A fixed lobe count, or None to choose it by fit error (``prtar.lighting.fit``).
    previous : Light or SGArray, optional
        An earlier light (or its lobes) for a warm start of the fit (a live feed).
    source : dict, optional
        Metadata to keep in the light's ``source``.
    working_height : int
        Rows of the map the fit and prefilter run on: ``WORKING_HEIGHT``, or
        ``LIVE_WORKING_HEIGHT`` for a live feed (cheaper, at the price of 1.4° instead of
        0.7° detail in the sharpest specular levels; its cost: docs/benchmarks.md,
        "Lighting").

    Returns
    -------
    Light
    """
    env = working_environment(env, working_height)
    start = time.perf_counter()
    prev = previous.lobes if isinstance(previous, Light) else previous
    prev_lamps = int(previous.source.get("lamp_lobes", 0)) if isinstance(previous, Light) else 0
    result = _fit.fit_sg(env, lobes=lobes, previous=prev, previous_lamps=prev_lamps)
    residual = residual_sh(env, result.lobes)
    fitted = time.perf_counter()
    levels = _prefilter.prefilter(env)
    done = time.perf_counter()
    meta = dict(source or {})
    meta.update(
        {
            "working_resolution": [int(env.shape[0]), int(env.shape[1])],
            "fit_iterations": result.iterations,
            "lobes": len(result.lobes),
            "lamp_lobes": result.lamps,
            "fit_irradiance_error": round(result.irradiance_error, 5),
            "sh2_irradiance_error": round(result.sh2_error, 5),
            "fit_seconds": round(fitted - start, 4),
            "prefilter_seconds": round(done - fitted, 4),
        }
    )
    return Light(result.lobes, levels, _prefilter.SHARPNESS_LEVELS.copy(), env, meta, residual)
