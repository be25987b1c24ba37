"""The display pass: the last frame's sRGB composite drawn into a window's framebuffer.

out = background × floor_ratio × (1 − α) + colour (premultiplied), linear, × exposure, then
tone-mapped (``operator``, ``prtar.render.tone``) and sRGB-encoded (the rule of
``prtar.render.composite`` and ``prtar.render.image.to_srgb8``; ``display.frag``).
"""

from __future__ import annotations

import moderngl

from prtar.render import tone
from prtar.render.gl import shaders
from prtar.render.gl.resources import TextureUnits


class DisplayPass:
    """resources : the renderer's ``Resources``;  color_texture, ratio_texture : the resolved
    targets (``prtar.render.gl.targets``);  operator : the tone-mapping operator
    (``prtar.render.tone.OPERATORS``; ``clip`` unless a caller sets it: a camera frame behind
    the object is display-referred already)."""

    def __init__(self, resources, color_texture, ratio_texture, operator: str = "clip"):
        self.ctx = resources.ctx
        self.program = resources.program(shaders.assemble("display"))
        self.vao = resources.vertex_array(self.program, [])
        self.units = TextureUnits()
        self.units.add("color_alpha", color_texture)
        self.units.add("floor_ratio", ratio_texture)
        self.operator = operator

    @property
    def operator(self) -> str:
        return self._operator

    @operator.setter
    def operator(self, name: str) -> None:
        if name not in tone.GLSL_INDEX:
            raise ValueError(
                f"unknown tone-mapping operator {name!r} ({', '.join(tone.OPERATORS)})"
            )
        self._operator = name

    def draw(self, viewport, background, exposure: float) -> None:
        """Into the bound framebuffer; viewport (x, y, w, h) pixels, background linear RGB,
        exposure a linear scale."""
        self.ctx.viewport = viewport
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
        self.units.bind(self.program)
        self.program["background"].value = tuple(float(v) for v in background)
        self.program["exposure"].value = float(exposure)
        self.program["tone_operator"].value = tone.GLSL_INDEX[self._operator]
        self.vao.render(moderngl.TRIANGLES, vertices=3)
