"""prtar — photorealistic AR with precomputed radiance transfer (SSDF visibility, SG lighting).

Layers, in pipeline order (see docs/architecture.md):
``sg`` → ``lighting`` → ``visibility`` → ``materials`` → ``render`` → ``ar`` → ``cli``.

Frames: world = marker frame, metres, right-handed, **+Z up** (the floor is z = 0).
Cameras follow OpenCV (x right, y down, z forward). Transforms are 4×4 arrays named
``a_to_b`` mapping column vectors from frame a to frame b.
"""

import os

# OpenBLAS's worker threads make prtar's many small products (the SG fit, shading chunks)
# up to 13× slower on 2 cores (`prtar light city.exr`: fit 3.2 s with 2 threads, 0.25 s with
# 1) and gain nothing on its large ones (the PCA: 2.5 s vs 2.2 s). One thread, unless the user
# says otherwise; it only takes effect if numpy is not loaded yet.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

__version__ = "0.1.0"

from prtar.errors import PrtarError  # noqa: E402

__all__ = ["PrtarError", "__version__"]
