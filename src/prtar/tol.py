"""Named numerical tolerances, in one place (trimesh's ``tol`` habit).

Tests and kernels refer to these by name; each says what it bounds.
"""

#: Smallest norm accepted for a direction before it is called degenerate.
ZERO_NORM = 1e-12
#: Largest SG sharpness the algebra must handle without overflow (docs/method.md §2).
MAX_SHARPNESS = 1e5
#: Smallest SG sharpness tabulated (f_h table, docs/method.md §3).
MIN_SHARPNESS = 0.1
#: Least PSNR (dB, 8-bit sRGB, whole image) of the web page's canvas against `prtar render`'s
#: GL PNG at the same camera: the page runs the same shaders, so what remains is the
#: anti-aliasing (4× MSAA there, coverage AA on llvmpipe) and 8-bit rounding (docs/web.md).
WEB_PSNR_DB = 40.0
