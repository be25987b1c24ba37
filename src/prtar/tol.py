"""Named numerical tolerances, in one place (trimesh's ``tol`` habit).

Tests and kernels refer to these by name; each says what it bounds.
"""

#: Smallest norm accepted for a direction before it is called degenerate.
ZERO_NORM = 1e-12
#: Largest SG sharpness the algebra must handle without overflow (docs/method.md §2).
MAX_SHARPNESS = 1e5
#: Smallest SG sharpness tabulated (f_h table, docs/method.md §3).
MIN_SHARPNESS = 0.1
