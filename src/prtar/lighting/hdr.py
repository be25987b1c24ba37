"""HDR radiance from bracketed 8-bit exposures (docs/method.md §6): OpenCV's Debevec response
calibration + Debevec merge. (``MergeMertens`` is exposure fusion, not radiance — not used.)

Pixels saturated in every exposure (a lamp, the sun) have no measured radiance, only a lower
bound; they are flagged so callers can report or treat them.
"""

from __future__ import annotations

import cv2
import numpy as np

from prtar.errors import PrtarError

#: 8-bit value at or above which a channel counts as saturated.
SATURATION_LEVEL = 250


def merge_exposures(
    images: list[np.ndarray], times: list[float], samples: int = 70
) -> tuple[np.ndarray, np.ndarray]:
    """Merge bracketed exposures into linear radiance (relative units).

    Parameters
    ----------
    images : list of k (h, w, 3) uint8
        RGB exposures of the same scene (k ≥ 2).
    times : list of k float
        Their exposure times, seconds.
    samples : int
        Sample points of Debevec's response calibration.

    Returns
    -------
    radiance : (h, w, 3) float32
        Linear RGB.
    saturated : (h, w) bool
        Pixels saturated in every exposure.
    """
    if len(images) != len(times) or len(images) < 2:
        raise PrtarError(f"need ≥ 2 exposures with one time each, got {len(images)}/{len(times)}")
    shapes = {np.shape(im) for im in images}
    if len(shapes) != 1:
        raise PrtarError(f"exposures differ in size: {sorted(shapes)}")
    if any(np.asarray(im).dtype != np.uint8 for im in images):
        raise PrtarError("exposures must be 8-bit images")
    t = np.asarray(times, dtype=np.float32)
    if np.any(~np.isfinite(t)) or np.any(t <= 0):
        raise PrtarError(f"exposure times must be positive seconds, got {list(times)}")
    h, w = np.shape(images[0])[:2]
    # the response calibration samples an x_points × y_points grid (OpenCV's calibrate.cpp)
    x_points = int(np.sqrt(samples * w / h)) if h else 0
    y_points = samples // x_points if x_points else 0
    if not (0 < x_points <= w and 0 < y_points <= h):
        raise PrtarError(
            f"exposures of {w}×{h} pixels are too small to calibrate the camera's response "
            f"({samples} sample points)"
        )
    bgr = [np.ascontiguousarray(np.asarray(im)[..., ::-1]) for im in images]
    response = cv2.createCalibrateDebevec(samples=samples).process(bgr, t)
    radiance = cv2.createMergeDebevec().process(bgr, t, response)[..., ::-1]
    saturated = np.all([np.asarray(im).max(axis=2) >= SATURATION_LEVEL for im in images], axis=0)
    return np.ascontiguousarray(radiance, dtype=np.float32), saturated
