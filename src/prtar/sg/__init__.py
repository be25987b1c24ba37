"""Spherical Gaussian algebra and the SG–visibility integrals (docs/method.md §2–§3).

Modules: ``core`` (evaluate, integral, product, inner product, cosine lobe, rotation),
``grids`` (cube-map and equirectangular direction grids with solid angles),
``cosine`` (accurate SG × clamped-cosine integral: exact, tabulated, Hill's fit),
``visibility`` (exact f_h, its table, the SG ⊗ SSDF product, the thesis's sigmoid fit),
``table`` (the (warped angle, ln λ) lookup-table layout shared with the GPU),
``quadrature`` (reference integration over the sphere for tests and ground truth).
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
from prtar.sg.cosine import (
    CosineTable,
    cosine_fraction_exact,
    irradiance,
    irradiance_cosine_sg,
    irradiance_exact,
    irradiance_hill,
    irradiance_per_lobe,
)
from prtar.sg.table import LobeTable
from prtar.sg.visibility import (
    FhTable,
    fh_exact,
    fh_thesis_sigmoid,
    ssdf_inner_product,
    ssdf_product,
    visible_fraction,
    visible_fraction_exact,
)

__all__ = [
    "COSINE_AMPLITUDE",
    "COSINE_SHARPNESS",
    "CosineTable",
    "FhTable",
    "LobeTable",
    "SGArray",
    "cosine_fraction_exact",
    "cosine_lobe",
    "evaluate",
    "fh_exact",
    "fh_thesis_sigmoid",
    "inner_product",
    "integral",
    "irradiance",
    "irradiance_cosine_sg",
    "irradiance_exact",
    "irradiance_hill",
    "irradiance_per_lobe",
    "normalize",
    "product",
    "rotate",
    "ssdf_inner_product",
    "ssdf_product",
    "visible_fraction",
    "visible_fraction_exact",
]
