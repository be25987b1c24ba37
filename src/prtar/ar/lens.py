"""Lens distortion for compositing: render undistorted, then warp into the camera's image.

The renderers are pinhole (``prtar.render.camera``). A camera with OpenCV distortion
coefficients D shows the world point whose pinhole pixel is p_u at the distorted pixel
p_d = K · distort(K⁻¹ p_u). The compositor needs the inverse, per output pixel: which
pinhole pixel it shows, p_u = K · undistort(K⁻¹ p_d) (``cv2.undistortImagePoints``,
iterated to 1e-10). Barrel distortion (k1 < 0) sends the image corners outside the pinhole frame, so
the render is made on a larger *canvas*: the pinhole image with margins, its principal
point moved by the left and top margins. The map is made once per camera.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

#: Extra canvas margin (pixels) beyond the farthest mapped pixel, for bilinear lookups.
CANVAS_MARGIN = 2
#: A canvas grows at most this fraction of the image size on each side (beyond that, a
#: wide-angle lens; the rim is left unrendered rather than rendering a huge canvas).
MAX_MARGIN = 0.5


def has_distortion(distortion) -> bool:
    """Whether OpenCV coefficients describe any distortion at all."""
    return distortion is not None and bool(np.any(np.asarray(distortion, float) != 0))


@dataclass(frozen=True)
class LensMap:
    """Where each distorted output pixel looks in the undistorted canvas render.

    map : (h, w, 2) float32 canvas pixel coordinates (OpenCV: pixel centres at integers)
    canvas_matrix : (3, 3) intrinsics of the canvas;  canvas_size : (width, height)
    """

    map: np.ndarray
    canvas_matrix: np.ndarray
    canvas_size: tuple[int, int]

    def warp(self, image: np.ndarray, border: float = 0.0) -> np.ndarray:
        """A canvas-sized image (ch, cw[, c]) resampled into the distorted frame (h, w[, c])."""
        return cv2.remap(
            np.ascontiguousarray(image),
            self.map[..., 0],
            self.map[..., 1],
            cv2.INTER_LINEAR,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=(border,) * 4,  # every channel (a bare float fills only the first)
        )


def lens_map(camera_matrix: np.ndarray, distortion, width: int, height: int) -> LensMap:
    """The :class:`LensMap` of a camera (K (3, 3), OpenCV coefficients) at width × height."""
    k = np.asarray(camera_matrix, float)
    v, u = np.mgrid[0:height, 0:width].astype(np.float64)
    pts = np.stack([u.ravel(), v.ravel()], axis=-1).reshape(-1, 1, 2)
    criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-10)
    und = cv2.undistortImagePoints(pts, k, np.asarray(distortion, float), criteria=criteria)
    und = und.reshape(height, width, 2)
    lo = np.floor(und.reshape(-1, 2).min(axis=0)) - CANVAS_MARGIN
    hi = np.ceil(und.reshape(-1, 2).max(axis=0)) + CANVAS_MARGIN
    size = np.array([width, height], float)
    left_top = np.clip(-lo, 0, MAX_MARGIN * size).astype(int)
    right_bottom = np.clip(hi - (size - 1), 0, MAX_MARGIN * size).astype(int)
    canvas = k.copy()
    canvas[:2, 2] += left_top
    canvas_size = tuple(int(s) for s in size.astype(int) + left_top + right_bottom)
    return LensMap((und + left_top).astype(np.float32), canvas, canvas_size)
