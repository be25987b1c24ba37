"""The display pass: the last frame's sRGB composite drawn into a window's framebuffer.

out = background × floor_ratio × (1 − α) + colour (premultiplied), linear, × exposure, then
sRGB-encoded (the rule of ``prtar.render.composite``; ``display.frag``).
"""

from __future__ import annotations

from prtar.render.gl import shaders
from prtar.render.gl.resources import TextureUnits


class DisplayPass:
    """resources : the renderer's ``Resources``;  color_texture, ratio_texture : the resolved
    targets (``prtar.render.gl.targets``)."""

    def __init__(self, resources, color_texture, ratio_texture):
        self.ctx = resources.ctx
        self.program = resources.program(shaders.assemble("display"))
        self.vao = resources.vertex_array(self.program, [])
        self.units = TextureUnits()
        self.units.add("color_alpha", color_texture)
        self.units.add("floor_ratio", ratio_texture)

    def draw(self, viewport, background, exposure: float) -> None:
        """Into the bound framebuffer; viewport (x, y, w, h) pixels, background linear RGB."""
        import moderngl

        self.ctx.viewport = viewport
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
        self.units.bind(self.program)
        self.program["background"].value = tuple(float(v) for v in background)
        self.program["exposure"].value = float(exposure)
        self.vao.render(moderngl.TRIANGLES, vertices=3)
