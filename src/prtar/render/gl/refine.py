"""Adaptive supersampling: the pixels that one shading cannot stand for, shaded again.

One shading per pixel — even with its lobes widened by the normal's spread (specular AA) and
its coverage multisampled — misses wherever the shading changes faster than the pixel:
a lamp's highlight on triangles smaller than the pixel, a rim where one part of the object
passes in front of another, the silhouette. Those pixels are a minority of the object's
but hold nearly all of the error against the supersampled reference (their share and the
error: docs/accuracy.md, "Anti-aliasing"; docs/benchmarks.md, "The price of
anti-aliasing"). :class:`RefinePass` finds them and shades them again on a regular
``FACTOR × FACTOR`` grid, exactly the reference's ``samples=FACTOR`` positions
(``layout.tile_clip``), without specular AA (the sub-samples are the footprint):

1. statistics: the RMS colour of the object's pixels — exact sums of |c|² and of the covered
   pixels over blocks of the object's box, then over the blocks (no read-back);
2. the mask: a pixel whose resolved colour differs from one of its 8 neighbours' by more than
   ``threshold`` × that RMS (the contrast test of adaptive supersampling, Mitchell 1987), or
   whose neighbourhood holds an occlusion edge (the pixel centres' depths, ``SAME_SURFACE``);
3. per tile of the object's box: a fine target ``FACTOR`` × the tile, cleared by a pass that
   writes its depth: 0 where the pixel is not refined (the object's fine draws are
   depth-rejected there) and 1 where it is; then the object drawn into it (depth, shading);
4. the resolve: a refined pixel takes the mean of its fine texels (α their covered share),
   the others the first resolve's colour.

The cost is the fine draw over the refined share of the box: ``FACTOR²`` × that share of a
frame's shading, plus the rasterisation of the rejected texels (docs/benchmarks.md).
"""

from __future__ import annotations

import moderngl
import numpy as np

from prtar.render.gl import layout, shaders
from prtar.render.gl.resources import TextureUnits
from prtar.render.settings import REFINE_THRESHOLD

#: sub-samples per axis of a refined pixel (4 × 4: the supersampled reference's samples=4)
FACTOR = 4
#: a pixel is refined where its colour differs from a neighbour's by more than THRESHOLD ×
#: the RMS colour of the object's pixels (``prtar.render.settings.REFINE_THRESHOLD``).
THRESHOLD = REFINE_THRESHOLD
#: ... or where a neighbour's pixel centre is on another surface: their window depths differ
#: by more than SAME_SURFACE × the depth change over a pixel (the smaller of the two pixels'
#: slopes, each from its nearer neighbour per axis) — an occlusion edge where two surfaces of
#: alike colour meet, as Suzanne's brows before its eye sockets, which the contrast test
#: alone leaves unrefined (how 4 was chosen: docs/accuracy.md, "Figures behind the shading
#: constants"). 0: no depth test.
SAME_SURFACE = 4.0
#: the largest fine target per axis (texels): larger boxes are refined tile by tile
MAX_TILE = 2048
#: pixels a side of the blocks the statistics sum first (refine.frag's STAGE 1; STAGE 5 sums
#: the ⌈w/16⌉ × ⌈h/16⌉ block sums in one texel)
STATS_BLOCK = 16
#: refine.frag's stages by name, STAGE 1 … 5 (the order they are run: stats, total, mask,
#: then per tile depth and resolve)
STAGES = ("stats", "mask", "depth", "resolve", "total")


def stage_defines(stage: str, factor: int = FACTOR) -> dict[str, int]:
    """The defines of one of refine.frag's stages (the desktop's and the web page's)."""
    return {"STAGE": STAGES.index(stage) + 1, "FACTOR": int(factor), "STATS_BLOCK": STATS_BLOCK}


class RefinePass:
    """The adaptive supersampling pass (the module's steps). Leaves ``color_texture`` (read
    back by ``object_fbo``) and ``mask_texture`` (r = 1 where refined) valid inside the box of
    the last :meth:`refine`.

    Parameters
    ----------
    resources : prtar.render.gl.resources.Resources
        The renderer's.
    size : (int, int)
        (w, h) pixels.
    color_texture : moderngl.Texture
        The first resolve (``targets``), premultiplied.
    threshold, factor, max_tile, same_surface : float, int, int or None, float or None
        As the module's constants (``THRESHOLD``, ``FACTOR``, ``MAX_TILE``,
        ``SAME_SURFACE``).
    depth_texture : moderngl.Texture, optional
        The window depth at the pixel centres (``CoverageTargets.depth_texture``), or None:
        drawn here (one depth pass).
    """

    def __init__(
        self,
        resources,
        size: tuple[int, int],
        color_texture,
        threshold: float = THRESHOLD,
        depth_texture=None,
        factor: int = FACTOR,
        max_tile: int | None = None,
        same_surface: float | None = None,
    ):
        self.ctx = resources.ctx
        self.size = (int(size[0]), int(size[1]))
        self.threshold = float(threshold)
        self.factor = int(factor)
        w, h = self.size
        blocks = (-(-w // STATS_BLOCK), -(-h // STATS_BLOCK))
        self.stats_texture = resources.texture(blocks, 2, nearest=True)
        self.stats_fbo = resources.framebuffer([self.stats_texture])
        #: (Σ|c|², N covered) over the object's box, one texel
        self.total_texture = resources.texture((1, 1), 2, nearest=True)
        self.total_fbo = resources.framebuffer([self.total_texture])
        #: the centres' depth: the renderer's, or drawn by :meth:`refine` into ``depth_fbo``
        self.depth_fbo = None
        if depth_texture is None:
            depth_texture = resources.depth_texture(self.size)
            self.depth_fbo = resources.framebuffer([], depth_texture)
        self.mask_texture = resources.texture(self.size, 1, nearest=True, dtype="f1")
        self.mask_fbo = resources.framebuffer([self.mask_texture])
        self.color_texture = resources.texture(self.size, 4, clamp=False)
        self.object_fbo = resources.framebuffer([self.color_texture])
        most = max(self.factor, int(MAX_TILE if max_tile is None else max_tile))
        #: the fine target: at most ``max_tile`` texels a side, no larger than the image needs
        self.fine_size = (min(self.factor * w, most), min(self.factor * h, most))
        self.tile_pixels = (self.fine_size[0] // self.factor, self.fine_size[1] // self.factor)
        self.fine_texture = resources.texture(self.fine_size, 4, nearest=True)
        self.fine_fbo = resources.framebuffer(
            [self.fine_texture], resources.depth_renderbuffer(self.fine_size)
        )
        self.programs = {
            stage: resources.program(
                shaders.assemble("refine", defines=stage_defines(stage, self.factor))
            )
            for stage in STAGES
        }
        self.programs["mask"]["threshold"].value = self.threshold
        self.programs["mask"]["same_surface"].value = float(
            SAME_SURFACE if same_surface is None else same_surface
        )
        self.vaos = {k: resources.vertex_array(p, []) for k, p in self.programs.items()}
        self.units = {
            "stats": _units(color=color_texture),
            "total": _units(stats=self.stats_texture),
            "mask": _units(color=color_texture, total=self.total_texture, depth=depth_texture),
            "depth": _units(mask=self.mask_texture),
            "resolve": _units(color=color_texture, mask=self.mask_texture, fine=self.fine_texture),
        }

    def _pass(self, stage: str, fbo, box, viewport=None) -> None:
        if viewport is not None:
            fbo.viewport = viewport
        fbo.scissor = None if box is None else tuple(int(v) for v in box)
        fbo.use()
        self.units[stage].bind(self.programs[stage])
        self.vaos[stage].render(moderngl.TRIANGLES, vertices=3)
        fbo.scissor = None
        if viewport is not None:
            fbo.viewport = (0, 0, *fbo.size)

    def refine(self, clip: np.ndarray, box, draw_depth, draw_shading) -> None:
        """Refine the frame inside ``box`` (x, y, w, h) pixels (None: the whole image).

        Parameters
        ----------
        clip : (4, 4) float
            World → clip of the frame.
        box : (4,) int or None
            (x, y, w, h) pixels.
        draw_depth, draw_shading : callable
            ``f(matrix)``: draw the object's depth / its plain shading (no specular AA) with
            a world → clip matrix (16 floats, column-major) into the bound framebuffer.
        """
        ctx = self.ctx
        w, h = self.size
        box = (0, 0, w, h) if box is None else tuple(int(v) for v in box)
        ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
        self.object_fbo.scissor = None
        self.object_fbo.clear(0.0, 0.0, 0.0, 0.0)
        if box[2] <= 0 or box[3] <= 0:
            return
        if self.depth_fbo is not None:
            self.depth_fbo.scissor = None
            self.depth_fbo.use()
            self.depth_fbo.clear(depth=1.0)
            ctx.enable(moderngl.DEPTH_TEST)
            draw_depth(layout.glsl_matrix(clip))
            ctx.disable(moderngl.DEPTH_TEST)
        # the statistics: block sums over the box, then their sum
        blocks = (-(-box[2] // STATS_BLOCK), -(-box[3] // STATS_BLOCK))
        self.programs["stats"]["box"].value = box
        self._pass("stats", self.stats_fbo, None, (0, 0, *blocks))
        self.programs["total"]["count"].value = blocks
        self._pass("total", self.total_fbo, None)
        self._pass("mask", self.mask_fbo, box)
        for tile in layout.tiles(box, self.factor, min(self.fine_size)):
            self._fine_tile(clip, tile, draw_depth, draw_shading)
            self.programs["resolve"]["origin"].value = tile[:2]
            ctx.disable(moderngl.DEPTH_TEST)
            self._pass("resolve", self.object_fbo, tile)

    def _fine_tile(self, clip, tile, draw_depth, draw_shading) -> None:
        ctx, fbo, f = self.ctx, self.fine_fbo, self.factor
        viewport = (0, 0, f * tile[2], f * tile[3])
        fbo.viewport = viewport
        fbo.scissor = viewport
        fbo.use()
        # the mask into the depth: 0 (the object's draws rejected) where not refined; the
        # colour cleared to 0 by the same pass (a texel the object misses reads α = 0)
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.depth_func = "1"  # always: write every texel's depth
        self.programs["depth"]["origin"].value = tile[:2]
        self.units["depth"].bind(self.programs["depth"])
        self.vaos["depth"].render(moderngl.TRIANGLES, vertices=3)
        matrix = layout.glsl_matrix(layout.tile_clip(clip, tile, *self.size))
        ctx.depth_func = "<"
        fbo.color_mask = (False, False, False, False)
        draw_depth(matrix)
        fbo.color_mask = (True, True, True, True)
        ctx.depth_func = "<="
        draw_shading(matrix)
        ctx.depth_func = "<"
        fbo.scissor = None
        fbo.viewport = (0, 0, *self.fine_size)


def _units(**textures) -> TextureUnits:
    units = TextureUnits()
    for name, texture in textures.items():
        units.add(name, texture)
    return units
