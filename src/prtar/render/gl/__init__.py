"""Real-time renderer (moderngl, GLSL 3.30 core, headless EGL by default): SPEC §5 per pixel.

``GLRenderer(asset, light, material, width, height, samples=4).render(camera)`` returns the
renderer contract's ``color`` (premultiplied linear), ``alpha`` and ``floor_ratio`` arrays;
it must agree with the numpy reference renderer (``tests/render/test_gl.py`` states how well).
"""

from prtar.render.gl.renderer import GLRenderer, create_context

__all__ = ["GLRenderer", "create_context"]
