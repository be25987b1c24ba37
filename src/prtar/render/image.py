"""Image boundaries: linear light ↔ sRGB, exposure and tone mapping, PNG/EXR files (atomic).

Inside prtar colours are linear RGB float; sRGB appears only here, at file boundaries.
"""

from __future__ import annotations

import os
from pathlib import Path

import cv2
import numpy as np
import OpenEXR

from prtar import checks
from prtar.color import linear_to_srgb, srgb_to_linear
from prtar.errors import PrtarError
from prtar.fileio import atomic_path, atomic_write_image, no_room_in_words
from prtar.render import tone
from prtar.suffixes import LDR_IMAGE as LDR_SUFFIXES  # what OpenCV writes

__all__ = ["linear_to_srgb", "srgb_to_linear"]  # prtar.color's, float64, clipped (re-exported)


def tonemap(
    linear: np.ndarray, exposure: float = 0.0, operator: str = tone.DEFAULT_OPERATOR
) -> np.ndarray:
    """Scale by 2^exposure (stops), then map to [0, 1] by ``operator`` (``prtar.render.tone``:
    ``neutral``, Khronos PBR Neutral; ``clip``; ``reinhard``, x / (1 + x)).

    Parameters
    ----------
    linear : (..., 3) float
        Linear light.
    exposure : float
        Stops.
    operator : str
        One of ``prtar.render.tone.OPERATORS``.

    Returns
    -------
    (..., 3) float
        In [0, 1], still linear.
    """
    return tone.apply(np.asarray(linear, dtype=float) * (2.0**exposure), operator)


def to_srgb8(
    linear: np.ndarray, exposure: float = 0.0, operator: str = tone.DEFAULT_OPERATOR
) -> np.ndarray:
    """Linear float image → 8-bit sRGB (:func:`tonemap`, then the sRGB encoding).

    Parameters
    ----------
    linear : (h, w, c) float
        Linear light.
    exposure : float
        Stops.
    operator : str
        One of ``prtar.render.tone.OPERATORS``.

    Returns
    -------
    (h, w, c) uint8
    """
    return np.round(linear_to_srgb(tonemap(linear, exposure, operator)) * 255.0).astype(np.uint8)


def write_image(
    path: str | os.PathLike,
    linear: np.ndarray,
    alpha: np.ndarray | None = None,
    exposure: float = 0.0,
    operator: str = tone.DEFAULT_OPERATOR,
) -> Path:
    """Write a linear image atomically: ``.exr`` keeps linear float (half), scaled by the
    exposure alone (no tone mapping: the numbers stay radiance); anything OpenCV writes
    (``.png``, ``.jpg``…) gets exposure, tone mapping and sRGB. Optional ``alpha`` (h, w)
    becomes a fourth channel (PNG/EXR).

    Parameters
    ----------
    path : str or os.PathLike
        The file; its suffix picks the format.
    linear : (h, w, 3) float
        Linear light.
    alpha : (h, w) float, optional
        Coverage, a fourth channel.
    exposure : float
        Stops.
    operator : str
        The tone mapping of an 8-bit format (``prtar.render.tone.OPERATORS``).

    Returns
    -------
    Path
        The file written.
    """
    path = Path(path)
    linear = np.asarray(linear, dtype=np.float32)
    if linear.ndim != 3 or linear.shape[2] != 3:
        raise ValueError(f"image must be (h, w, 3), got {linear.shape}")
    suffix = path.suffix.lower()
    if suffix == ".exr":
        data = linear * np.float32(2.0**exposure)
        # half floats where they hold the radiance (OpenEXR's usual output, half the size);
        # full floats where a value is beyond half's range, which would turn it into inf
        half = bool(np.all(np.abs(data[np.isfinite(data)]) <= np.finfo(np.float16).max))
        kind = np.float16 if half else np.float32
        channels = {"RGB": data.astype(kind)}
        if alpha is not None:
            channels["A"] = np.asarray(alpha, dtype=kind)
        header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
        with atomic_path(path) as tmp:
            try:
                OpenEXR.File(header, channels).write(str(tmp))
            except RuntimeError as exc:  # OpenEXR reports a failed write in words only
                error = no_room_in_words(str(exc), path)
                if error is None:
                    raise
                raise error from None
        return path
    if suffix not in LDR_SUFFIXES:
        raise PrtarError(f"unknown image type {suffix!r} (use .png, .jpg or .exr)", path)

    rgb8 = to_srgb8(linear, exposure, operator)
    bgr = rgb8[..., ::-1]
    if alpha is not None and suffix in {".png", ".tif", ".tiff"}:
        a8 = np.round(np.clip(alpha, 0, 1) * 255).astype(np.uint8)
        bgr = np.concatenate([bgr, a8[..., None]], axis=-1)
    atomic_write_image(path, bgr)
    return path


def read_image_linear(path: str | os.PathLike) -> np.ndarray:
    """Read an image as linear RGB float32 (h, w, 3): EXR as stored, 8/16-bit files as sRGB."""
    path = Path(path)
    if not path.is_file():
        raise PrtarError("no such image file", path)
    checks.check_image_size(path)
    if path.suffix.lower() == ".exr":
        try:
            channels = OpenEXR.File(str(path)).channels()
        except Exception as exc:  # OpenEXR raises plain exceptions on bad files
            raise PrtarError(f"cannot read EXR: {exc}", path) from None
        if "RGB" in channels:
            rgb = channels["RGB"].pixels
        elif all(c in channels for c in "RGB"):
            rgb = np.stack([channels[c].pixels for c in "RGB"], axis=-1)
        else:
            raise PrtarError(f"EXR has no RGB channels (has {sorted(channels)})", path)
        return np.asarray(rgb, dtype=np.float32)[..., :3]

    img = checks.read_image(path, cv2.IMREAD_UNCHANGED)
    if img.ndim == 2:
        img = np.repeat(img[..., None], 3, axis=2)
    scale = 65535.0 if img.dtype == np.uint16 else 255.0
    rgb = img[..., :3][..., ::-1].astype(float) / scale
    return srgb_to_linear(rgb).astype(np.float32)
