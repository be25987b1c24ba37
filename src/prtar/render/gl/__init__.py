"""Real-time renderer (moderngl, GLSL 3.30 core, headless EGL by default): the rendering
equation per pixel, mirroring ``prtar.render.shading``.

``GLRenderer(asset, light, material, width, height, samples=4).render(camera)`` returns the
renderer contract's ``color`` (premultiplied linear), ``alpha`` and ``floor_ratio`` arrays;
it must agree with the numpy reference renderer (``tests/render/test_gl.py`` states how well).
It is a context manager (``with GLRenderer(...) as r:`` releases its GL objects).

Modules: ``renderer`` (wiring), ``objects`` / ``floor`` / ``targets`` / ``display`` (the
passes), ``light`` and ``resources`` (uploads, named texture units), ``shaders`` (the GLSL
modules, assembled for ``"gl330"`` or ``"es300"``: WebGL2 uses the same sources), ``layout``
(pure array packing and matrices), ``materials`` and ``fh`` (material and table data).
"""

from prtar.render.gl import shaders
from prtar.render.gl.renderer import GLRenderer, create_context

__all__ = ["GLRenderer", "create_context", "shaders"]
