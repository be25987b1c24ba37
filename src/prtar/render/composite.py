"""AR compositing in linear light (docs/method.md §5 cast shadow, thesis eqs. 16–17).

The renderers return ``color`` *premultiplied* by coverage (the object's linear radiance over
a black background, as an MSAA resolve gives it), ``alpha`` the coverage and ``floor_ratio``
the floor's shadow ratio, RGB or grey (1 = unshadowed, 1 also wherever no floor is seen). The real
background is darkened by the ratio (multiplicative blending) and the object goes over it:

    out = color + (1 − alpha) · floor_ratio · background
"""

from __future__ import annotations

import numpy as np


def composite(
    background_linear: np.ndarray,
    color: np.ndarray,
    alpha: np.ndarray,
    floor_ratio: np.ndarray,
) -> np.ndarray:
    """Object over a shadowed background, all linear.

    background_linear : (h, w, 3) float;  color : (h, w, 3) float, premultiplied
    alpha : (h, w) float in [0, 1];  floor_ratio : (h, w, 3) or (h, w) float ≥ 0
    returns : (h, w, 3) float32
    """
    bg = np.asarray(background_linear, dtype=np.float32)
    color = np.asarray(color, dtype=np.float32)
    alpha = np.asarray(alpha, dtype=np.float32)
    ratio = np.asarray(floor_ratio, dtype=np.float32)
    h, w = color.shape[:2]
    if color.shape != (h, w, 3):
        raise ValueError(f"color must be (h, w, 3), got {color.shape}")
    if bg.shape != (h, w, 3):
        raise ValueError(f"background must be {(h, w, 3)} like color, got {bg.shape}")
    if alpha.shape != (h, w) or ratio.shape not in {(h, w), (h, w, 3)}:
        raise ValueError(
            f"alpha must be {(h, w)} and floor_ratio {(h, w)} or {(h, w, 3)}, got "
            f"{alpha.shape} and {ratio.shape}"
        )
    if ratio.ndim == 2:
        ratio = ratio[..., None]
    return color + (1.0 - alpha)[..., None] * ratio * bg
