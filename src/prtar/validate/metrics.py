"""Image error metrics for the validation report: PSNR, SSIM (scikit-image), max error.

Images are compared as a viewer sees them: both linear images are scaled by one exposure
(the one that maps the *reference's* 99th-percentile luminance inside the region to 0.8, so
no tuning per method), clipped to [0, 1] and sRGB-encoded (IEC 61966-2-1). On that display
image:

* PSNR = 10 log10(1 / MSE) over the region's pixels (all three channels), in dB;
* SSIM = scikit-image's ``structural_similarity`` (Gaussian window σ = 1.5, data range 1,
  per channel), averaged over the region's pixels only;
* max error = the largest absolute channel difference in the region (display units, 0–1).

Also the linear relative RMS error ‖a − r‖ / ‖r‖ over the region (no clipping or encoding).
"""

from __future__ import annotations

import matplotlib
import numpy as np
from scipy.ndimage import binary_erosion

from prtar.render.image import linear_to_srgb

#: The reference's 99th-percentile luminance inside the region is shown at this display level.
EXPOSURE_PERCENTILE = 99.0
EXPOSURE_TARGET = 0.8
_LUMA = np.array([0.2126, 0.7152, 0.0722])


def exposure(reference: np.ndarray, region: np.ndarray) -> float:
    """Scale factor for both images from the reference (module docstring)."""
    lum = (np.asarray(reference, dtype=float) @ _LUMA)[region]
    level = np.percentile(lum, EXPOSURE_PERCENTILE) if lum.size else 0.0
    return float(EXPOSURE_TARGET / level) if level > 0 else 1.0


def display(linear: np.ndarray, scale: float) -> np.ndarray:
    """Scaled linear values to clipped sRGB display values.

    Parameters
    ----------
    linear : (h, w, 3) float
        Linear image.
    scale : float
        Exposure factor applied first.

    Returns
    -------
    (h, w, 3) float
        sRGB display values in [0, 1].
    """
    return linear_to_srgb(np.asarray(linear, dtype=float) * scale)


def compare(image: np.ndarray, reference: np.ndarray, region: np.ndarray) -> dict:
    """PSNR (dB), SSIM, max error (display units) and linear relative RMSE over ``region``.

    Parameters
    ----------
    image, reference : (h, w, 3) float
        Linear images.
    region : (h, w) bool
        The pixels compared.

    Returns
    -------
    dict
        ``psnr_db``, ``ssim``, ``max_error`` and ``rel_rmse``.
    """
    from skimage.metrics import structural_similarity

    image = np.asarray(image, dtype=float)
    reference = np.asarray(reference, dtype=float)
    region = np.asarray(region, dtype=bool)
    if image.shape != reference.shape or image.shape[:2] != region.shape:
        raise ValueError(
            f"image {image.shape}, reference {reference.shape} and region {region.shape} differ"
        )
    if not region.any():
        raise ValueError("empty comparison region")
    scale = exposure(reference, region)
    a, r = display(image, scale), display(reference, scale)
    diff = (a - r)[region]
    mse = float(np.mean(diff**2))
    psnr = float("inf") if mse == 0 else float(10.0 * np.log10(1.0 / mse))
    _, ssim_map = structural_similarity(
        a, r, data_range=1.0, channel_axis=-1, gaussian_weights=True, sigma=1.5, full=True
    )
    lin = (image - reference)[region]
    return {
        "psnr_db": psnr,
        "ssim": float(ssim_map.mean(axis=-1)[region].mean()),
        "max_error": float(np.abs(diff).max()),
        "rel_rmse": float(np.linalg.norm(lin) / max(np.linalg.norm(reference[region]), 1e-30)),
    }


def error_image(image: np.ndarray, reference: np.ndarray, region: np.ndarray) -> np.ndarray:
    """Per-pixel display-space error |a − r| (max over channels) as a heat map (h, w, 3) in
    [0, 1] (black = 0, white = 0.1 display units or more), grey outside the region."""
    scale = exposure(reference, region)
    err = np.abs(display(image, scale) - display(reference, scale)).max(axis=-1)
    rgb = matplotlib.colormaps["inferno"](np.clip(err / 0.1, 0.0, 1.0))[..., :3]
    rgb[~region] = 0.25 * rgb[~region] + 0.2
    return rgb


def floor_ratio_mae(ratio: np.ndarray, reference: np.ndarray, region: np.ndarray) -> np.ndarray:
    """Mean absolute error of a floor shadow ratio per colour channel over a region.

    Parameters
    ----------
    ratio, reference : (h, w, 3) or (h, w) float
        The ratios (grey: the same in every channel).
    region : (h, w) bool
        The pixels compared.

    Returns
    -------
    (3,) float
        The error per channel (NaN where the region is empty).
    """
    r = np.asarray(ratio, dtype=float)
    q = np.asarray(reference, dtype=float)
    r = r[..., None] if r.ndim == 2 else r
    q = q[..., None] if q.ndim == 2 else q
    diff = np.abs(np.broadcast_to(r, q.shape[:2] + (3,)) - np.broadcast_to(q, q.shape[:2] + (3,)))
    region = np.asarray(region, dtype=bool)
    if not region.any():
        return np.full(3, np.nan)
    return diff[region].mean(axis=0)


#: the share of pixels :func:`pixel_errors` calls the worst
WORST_SHARE = 0.01


def interior(*alphas: np.ndarray, margin: int = 2) -> np.ndarray:
    """Pixels fully covered in every image and at least ``margin`` pixels from any pixel
    that is not (the silhouette and its anti-aliased rim excluded).

    Parameters
    ----------
    *alphas : (h, w) float
        Coverage in [0, 1].
    margin : int
        Pixels kept clear of any not fully covered one.

    Returns
    -------
    (h, w) bool
        The interior.
    """
    covered = np.logical_and.reduce([np.asarray(a) >= 1.0 for a in alphas])
    if margin <= 0:
        return covered
    size = 2 * int(margin) + 1
    return binary_erosion(covered, np.ones((size, size), bool), border_value=0)


def pixel_errors(image: np.ndarray, reference: np.ndarray, region: np.ndarray) -> dict:
    """Linear-light errors per pixel over ``region``, relative to the reference's RMS colour
    s = ‖r‖ / √N (N pixels): e_p = ‖a_p − r_p‖ / s (RGB norm).

    Parameters
    ----------
    image, reference : (h, w, 3) float
        Linear images a and r.
    region : (h, w) bool
        The pixels compared.

    Returns
    -------
    dict
        ``rel_rms`` = √mean e_p² (= ‖a − r‖ / ‖r‖), ``worst_1pct`` = mean e_p over the
        WORST_SHARE largest, ``p99`` = 99th percentile of e_p, ``bias`` = Σa / Σr − 1 (the
        mean error), ``pixels``.
    """
    a = np.asarray(image, dtype=float)[region]
    r = np.asarray(reference, dtype=float)[region]
    if len(r) == 0:
        raise ValueError("empty comparison region")
    scale = np.sqrt(np.mean(np.sum(r**2, axis=-1)))
    e = np.sort(np.linalg.norm(a - r, axis=-1)) / max(scale, 1e-30)
    worst = e[min(int(np.floor((1.0 - WORST_SHARE) * len(e))), len(e) - 1) :]
    return {
        "rel_rms": float(np.sqrt(np.mean(e**2))),
        "worst_1pct": float(worst.mean()),
        "p99": float(np.percentile(e, 99)),
        "bias": float(a.sum() / max(r.sum(), 1e-30) - 1.0),
        "pixels": int(len(e)),
    }
