"""Renderers: Asset + Light + Material + Camera → linear-light images (docs/method.md §5).

- ``camera`` — the OpenCV pinhole camera shared by all renderers, with its GL matrices.
- ``raster`` — primary visibility (Embree rays: triangle id + barycentrics; floor hits).
- ``shading`` — THE DEFINITION of a shaded point (diffuse, specular, floor shadow ratio);
  ``prtar.render.gl`` mirrors it line by line.
- ``reference`` — the numpy reference renderer built on ``shading``.
- ``ground_truth`` — brute-force quadrature with ray-cast visibility and analytic BRDFs.
- ``composite`` — AR compositing in linear light;  ``image`` — sRGB, tone mapping, files.

Heavy modules are imported where used; ``import prtar.render`` stays light.
"""

from prtar.render.camera import Camera
from prtar.render.composite import composite

__all__ = ["Camera", "composite"]
