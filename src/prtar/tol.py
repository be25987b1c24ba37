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
#: Least gain (dB, the same PSNR) of the page's adaptive supersampling against `prtar
#: render`'s default, which refines too, over the page without it (``?refine=0``), on a
#: glossy metal (GGX, roughness 0.1) under the studio's lamps at 240×180, orbit:60,20
#: (tests/web/test_browser.py; the measured gains: docs/benchmarks.md). What limits it is the pixels
#: at the threshold: the page's first resolve (SwiftShader) and llvmpipe's differ by
#: roundings, so the two refinement masks disagree on a few pixels, some of them bright
#: highlights that one side shades 16 times and the other once.
WEB_REFINE_GAIN_DB = 5.0
#: Least share of the pixels either refines that both the page and ``GLRenderer`` refine
#: (intersection over union of the two masks), 240×180, the studio light: measured
#: 2026-12-16 at 0.955 (orbit:30,25) and 0.974 (orbit:200,40); the rest are pixels at the
#: threshold whose first resolves differ by a rounding (measured when the statistic was a
#: mipmap's 1 × 1 level; it is now an exact sum on both sides).
WEB_REFINE_MASK_AGREEMENT = 0.9
