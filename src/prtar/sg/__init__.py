"""Spherical Gaussian algebra and the SG–visibility integrals (SPEC §2–§3).

Modules: ``core`` (evaluate, integral, product, inner product, cosine lobe, rotation),
``grids`` (cube-map and equirectangular direction grids with solid angles),
``cosine`` (accurate SG × clamped-cosine integral), ``visibility`` (f_h and the SG ⊗ SSDF
product), ``quadrature`` (reference integration over the sphere for tests and ground truth).
"""

from prtar.sg.core import (
    COSINE_AMPLITUDE,
    COSINE_SHARPNESS,
    SGArray,
    cosine_lobe,
    evaluate,
    inner_product,
    integral,
    normalize,
    product,
    rotate,
)

__all__ = [
    "COSINE_AMPLITUDE",
    "COSINE_SHARPNESS",
    "SGArray",
    "cosine_lobe",
    "evaluate",
    "inner_product",
    "integral",
    "normalize",
    "product",
    "rotate",
]
