"""The sRGB transfer function (IEC 61966-2-1), once for every layer.

A shared bottom piece like ``prtar.fileio``: lighting (LDR maps), materials (sRGB textures),
render (image files) and ar (camera frames, the synthetic sequence) all decode and encode
with these two functions. ``dtype`` is the precision the curve is evaluated in (and the
result's); ``clip=False`` on decoding leaves values outside [0, 1] on the extended curve.
"""

from __future__ import annotations

import numpy as np


def linear_to_srgb(linear: np.ndarray, dtype=np.float64) -> np.ndarray:
    """Encode linear light, clipped to [0, 1] first, to sRGB [0, 1].

    Parameters
    ----------
    linear : (...) float
    dtype : numpy dtype
        The result's.

    Returns
    -------
    (...) ``dtype``
    """
    x = np.clip(np.asarray(linear, dtype=dtype), 0.0, 1.0)
    out = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)
    return out.astype(dtype, copy=False)


def srgb_to_linear(srgb: np.ndarray, dtype=np.float64, clip: bool = True) -> np.ndarray:
    """Decode sRGB (clipped to [0, 1] unless ``clip=False``) to linear.

    Parameters
    ----------
    srgb : (...) float
        Encoded values, [0, 1].
    dtype : numpy dtype
        The result's.
    clip : bool
        Clip to [0, 1] first.

    Returns
    -------
    (...) ``dtype``
    """
    x = np.asarray(srgb, dtype=dtype)
    if clip:
        x = np.clip(x, 0.0, 1.0)
    out = np.where(x <= 0.04045, x / 12.92, np.power((x + 0.055) / 1.055, 2.4))
    return out.astype(dtype, copy=False)
