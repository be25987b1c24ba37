"""Render targets and the two anti-aliasing schemes, each ending in the same two textures.

Both leave ``color_texture`` (object colour premultiplied by α, linear, RGBA32F) and
``ratio_texture`` (RGB floor shadow ratio) resolved to one value per pixel, read back by
``object_fbo`` / ``floor_fbo``; rows in image order (``layout`` module docstring).

- :class:`MsaaTargets`: everything multisampled (``samples`` ≤ 1: plain targets), resolved by
  a blit. On a GPU the hardware shades once per pixel per triangle; llvmpipe shades every
  sample (~4× the work).
- :class:`CoverageTargets`: the object shaded once per pixel centre into a plain target, its
  depth multisampled (a depth-only pass), the floor one sample per pixel centre (behind the
  object too); ``coverage.frag`` combines them as an MSAA resolve with one shading per pixel
  and surface would, inside the object's projected box: each covered sample takes its
  pixel's shading, or, where its depth puts it on another surface (an occlusion edge inside
  the object, or the silhouette), the shading of the neighbouring pixel centre nearest it in
  depth.

Each has ``coverage`` (the multisampled coverage target, or None), ``shade`` (where the
object is shaded), ``floor`` (where the floor ratio is drawn), ``resolve(box)`` and
``limit(frame_box, object_box)``: clears, draws and resolves only inside rectangles (GL
scissor) — the object's targets inside its own box, the floor's inside the frame box (object
and shadow) — for a frame where they cover a small part of the image (the AR case); the
resolved textures are then valid only inside those boxes. ``clear_shade()`` clears the
shading target, its depth (which the floor pass tests against) over the whole frame box.
"""

from __future__ import annotations

import moderngl

from prtar.render.gl import shaders
from prtar.render.gl.resources import TextureUnits

#: coverage.frag: a sample whose depth is within SAME_SURFACE × the pixel's depth slope
#: (|∂z/∂x| + |∂z/∂y|, window depth per pixel) of its pixel centre's is on the centre's surface;
#: the 4× pattern's samples lie ≤ 0.375 px from the centre per axis, so a plane stays within
#: 0.375 of it. Farther, the sample is on another surface (an occlusion edge inside the
#: object) and takes the shading of the neighbouring centre nearest it in depth.
SAME_SURFACE = 1.0


class MsaaTargets:
    def __init__(self, resources, size: tuple[int, int], samples: int, occlusion_edges=None):
        # occlusion_edges: unused (the blit resolves every sample's own shading)
        self.ctx = resources.ctx
        depth = resources.depth_renderbuffer(size, samples=samples)
        self.coverage = None
        self.depth_texture = None  # multisampled renderbuffers only (refine draws its own)
        self.shade = resources.framebuffer(
            [resources.renderbuffer(size, 4, samples=samples)], depth
        )
        # the floor pass draws behind the object too (GLRenderer.draw): no depth test
        self.floor = resources.framebuffer(
            [resources.renderbuffer(size, 4, samples=samples)], depth
        )
        self.floor.depth_mask = False  # neither its clear nor its quad touch the depth
        self.color_texture = resources.texture(size, 4, clamp=False)
        self.ratio_texture = resources.texture(size, 4, clamp=False)
        self.object_fbo = resources.framebuffer([self.color_texture])
        self.floor_fbo = resources.framebuffer([self.ratio_texture])
        self.object_framebuffers = (self.shade, self.object_fbo)
        self.floor_framebuffers = (self.floor, self.floor_fbo)
        self.frame_box = self.object_box = None

    def limit(self, frame_box, object_box=None) -> None:
        """Scissor the floor's targets to ``frame_box`` and the object's to ``object_box``
        (x, y, w, h) pixels (default: the frame box); None: the whole image."""
        _limit(self, frame_box, object_box)

    def clear_shade(self) -> None:
        _clear_shade(self)

    def resolve(self, box=None) -> None:
        """Multisampled → one value per pixel (``box`` unused: the blit is the whole image)."""
        self.ctx.copy_framebuffer(self.floor_fbo, self.floor)
        self.ctx.copy_framebuffer(self.object_fbo, self.shade)


class CoverageTargets:
    def __init__(
        self, resources, size: tuple[int, int], samples: int, occlusion_edges: bool = True
    ):
        #: the resolve's occlusion edges (coverage.frag, OCCLUSION_EDGES); False gives the web
        #: page's resolve (WebGL2 cannot read a multisampled depth)
        self.occlusion_edges = bool(occlusion_edges)
        self.ctx = resources.ctx
        self.shade_texture = resources.texture(size, 4, nearest=True, clamp=False)
        # the shading's depth, read back by coverage.frag (which surface each centre is on)
        shade_depth = resources.depth_texture(size)
        self.shade = resources.framebuffer([self.shade_texture], shade_depth)
        #: the window depth at the pixel centres (1 where the centre missed the object)
        self.depth_texture = shade_depth
        # multisampled depth only: a sample is covered where it is < 1, and its depth says
        # which surface it is on (coverage.frag, OCCLUSION_EDGES)
        cover_depth = resources.depth_texture(size, samples=samples)
        self.coverage = resources.framebuffer([], cover_depth)
        self.color_texture = resources.texture(size, 4, clamp=False)
        self.ratio_texture = resources.texture(size, 4, clamp=False)
        self.object_fbo = resources.framebuffer([self.color_texture])
        self.floor_fbo = resources.framebuffer([self.ratio_texture])
        # one floor sample per pixel centre, as the shading, tested against its depth
        self.floor = resources.framebuffer([self.ratio_texture], shade_depth)
        self.floor.depth_mask = False
        self.units = TextureUnits()
        self.units.add("shade", self.shade_texture)
        if self.occlusion_edges:
            defines = {"OCCLUSION_EDGES": 1, "COVER_SAMPLES": int(samples)}
            self.program = resources.program(shaders.assemble("coverage", defines=defines))
            self.program["same_surface"].value = SAME_SURFACE
            self.units.add("shade_depth", shade_depth)
            self.units.add("cover_depth", cover_depth)
            self.cover_fbo = None
        else:
            # the plain resolve reads the resolved coverage (α = 1 per covered sample)
            self.coverage = resources.framebuffer(
                [resources.renderbuffer(size, 4, samples=samples, dtype="f1")], cover_depth
            )
            cover = resources.texture(size, 4, nearest=True, clamp=False, dtype="f1")
            self.cover_fbo = resources.framebuffer([cover])
            self.program = resources.program(shaders.assemble("coverage"))
            self.units.add("cover", cover)
        self.vao = resources.vertex_array(self.program, [])
        self.object_framebuffers = (self.shade, self.coverage, self.object_fbo)
        self.floor_framebuffers = (self.floor, self.floor_fbo)
        self.frame_box = self.object_box = None

    def limit(self, frame_box, object_box=None) -> None:
        """Scissor the floor's targets to ``frame_box`` and the object's to ``object_box``
        (x, y, w, h) pixels (default: the frame box); None: the whole image."""
        _limit(self, frame_box, object_box)

    def clear_shade(self) -> None:
        _clear_shade(self)

    def resolve(self, box: tuple[int, int, int, int]) -> None:
        """Shading × coverage into ``color_texture``, only inside ``box`` (x, y, w, h) pixels."""
        if self.cover_fbo is not None:
            self.ctx.copy_framebuffer(self.cover_fbo, self.coverage)
        self.object_fbo.use()
        if box is None or self.object_box is None or tuple(box) != self.object_box:
            # the pass writes only inside box; the rest of the target must read 0
            self.object_fbo.clear(0.0, 0.0, 0.0, 0.0)
        self.ctx.disable(moderngl.DEPTH_TEST)
        self.units.bind(self.program)
        self.object_fbo.scissor = box
        self.object_fbo.use()  # (moderngl applies a framebuffer's scissor on use)
        self.vao.render(moderngl.TRIANGLES, vertices=3)
        self.object_fbo.scissor = self.object_box
        self.object_fbo.use()


def _limit(targets, frame_box, object_box) -> None:
    # a framebuffer's scissor applies on use(); the clears and blits honour it too
    targets.frame_box = None if frame_box is None else tuple(int(v) for v in frame_box)
    object_box = frame_box if object_box is None else object_box
    targets.object_box = None if object_box is None else tuple(int(v) for v in object_box)
    for fbo in targets.object_framebuffers:
        fbo.scissor = targets.object_box
    for fbo in targets.floor_framebuffers:
        fbo.scissor = targets.frame_box


def _clear_shade(targets) -> None:
    shade = targets.shade
    if targets.object_box != targets.frame_box:
        # the object's depth over the whole frame box (the floor pass does not test it)
        shade.scissor = targets.frame_box
        shade.use()
        shade.color_mask = (False, False, False, False)
        shade.clear(depth=1.0)
        shade.color_mask = (True, True, True, True)
        shade.scissor = targets.object_box
    shade.use()
    shade.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
