"""prtar — photorealistic AR with precomputed radiance transfer (SSDF visibility, SG lighting).

Layers, in pipeline order (see docs/architecture.md):
``sg`` → ``lighting`` → ``visibility`` → ``materials`` → ``render`` → ``ar`` → ``cli``.

Frames: world = marker frame, metres, right-handed, **+Z up** (the floor is z = 0).
Cameras follow OpenCV (x right, y down, z forward). Transforms are 4×4 arrays named
``a_to_b`` mapping column vectors from frame a to frame b.
"""

__version__ = "0.1.0"

from prtar.errors import PrtarError

__all__ = ["PrtarError", "__version__"]
