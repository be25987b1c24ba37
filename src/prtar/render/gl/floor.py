"""The floor pass: the object's cast-shadow ratio on the floor receiver grid (``floor.frag``).

Uploads: the receivers' PCA coefficients as a 2-D array texture over the grid, the floor
SSDF basis as cube maps, the f_h table. With ``floor_map`` > 0 the ratio is evaluated once per
light on a map ``floor_map`` times finer than the grid and looked up per pixel; with 0 it is
evaluated per pixel, exactly as the reference (~8 lobes × (Kf/4 + 2) fetches per floor pixel).
"""

from __future__ import annotations

import numpy as np

from prtar.render.gl import layout, shaders
from prtar.render.gl.light import MAX_LOBES
from prtar.render.gl.objects import coefficient_groups, ssdf_textures, table_uniforms
from prtar.render.gl.resources import TextureUnits, set_uniforms


def has_floor(asset) -> bool:
    """Whether the asset carries floor receivers."""
    points = getattr(asset, "floor_points", None)
    return points is not None and len(points) > 0


def floor_sources(groups: int, floor_map: int, target: str = "gl330") -> dict:
    """The floor programs' sources: ``ratio`` (per pixel, or the per-light map when
    ``floor_map`` > 0) and ``lookup`` (map mode's per-frame lookup).

    groups : vec4s of floor SSDF coefficients;  target : ``shaders.TARGETS``
    """
    from prtar.render.shading import FLOOR_FADE

    defines = {
        "MAX_LOBES": MAX_LOBES,
        "FLOOR_MAP": int(bool(floor_map)),
        "FLOOR_FADE": repr(float(FLOOR_FADE)),
    }
    ratio = "floor_map" if floor_map else "floor"
    return {
        "ratio": shaders.assemble(ratio, target, defines, shaders.floor_snippets(groups)),
        "lookup": shaders.assemble("floor_lookup", target, defines),
    }


class FloorPass:
    """resources : the renderer's ``Resources``;  asset : with floor receivers
    (:func:`has_floor`);  fh : the f_h table's texture data;  floor_map : map scale (0: per
    pixel)."""

    def __init__(self, resources, asset, fh: dict, floor_map: int):
        self.resources = resources
        self.floor_map = scale = int(floor_map)
        coefficients = np.asarray(asset.floor_coefficients, dtype=np.float32)
        p, kf = coefficients.shape
        groups = coefficient_groups(kf, "floor SSDF")
        frame = layout.floor_frame(asset.floor_points, asset.floor_shape)
        gx, gy = (int(v) for v in frame["count"])
        map_size = (scale * (gx - 1) + 1, scale * (gy - 1) + 1) if scale else (gx, gy)
        sources = floor_sources(groups, scale)
        # the program that evaluates the ratio (per light in map mode, per pixel otherwise)
        self.ratio_program = resources.program(sources["ratio"])
        if scale:
            self.ratio_vao = resources.vertex_array(self.ratio_program, [])
            self.ratio_map = resources.texture(map_size, 1)
            self.ratio_map_fbo = resources.framebuffer([self.ratio_map])
            # per frame: the floor quad looks the map up
            self.program = resources.program(sources["lookup"])
        else:
            self.program = self.ratio_program
        corners = np.array([[0, 0], [1, 0], [0, 1], [1, 1]], np.float32)
        self.vao = resources.vertex_array(
            self.program, [(resources.buffer(corners), "2f", "in_corner")]
        )
        self.uniforms = {
            "floor_origin": tuple(float(v) for v in frame["origin"]),
            "floor_step": tuple(float(v) for v in frame["step"]),
            "floor_count": (float(gx), float(gy)),
            "map_size": tuple(float(v) for v in map_size),
            **table_uniforms("fh", fh),
        }
        for prog in {id(p): p for p in (self.ratio_program, self.program)}.values():
            set_uniforms(prog, self.uniforms)

        self.units = TextureUnits()
        # coefficients over the grid: (groups, gy, gx, 4) → a 2-D array texture
        self.units.add(
            "floor_coefficients",
            resources.array(layout.pack_rgba(coefficients.T.reshape(kf, gy, gx))),
        )
        ssdf_textures(
            self.units,
            resources,
            "floor_ssdf_at",
            asset.floor_ssdf_mean,
            asset.floor_ssdf_basis,
            asset.resolution,
        )
        self.units.add("fh_table", resources.table(fh["values"]))
        if scale:
            self.lookup_units = TextureUnits()
            self.lookup_units.add("floor_ratio_map", self.ratio_map)
        #: the receivers (for the depth range)
        self.points = np.asarray(asset.floor_points, dtype=float)

    def update_light(self, light_uniforms: dict) -> None:
        """New light: the lobes into the ratio program; map mode: the ratio map again."""
        set_uniforms(self.ratio_program, light_uniforms)
        if self.floor_map:
            import moderngl

            self.ratio_map_fbo.use()
            self.resources.ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
            self.units.bind(self.ratio_program)
            self.ratio_vao.render(moderngl.TRIANGLES, vertices=3)

    def draw(self, matrix) -> None:
        """The floor quad into the bound target (depth-tested against the object)."""
        import moderngl

        self.program["world_to_clip"].value = matrix
        (self.lookup_units if self.floor_map else self.units).bind(self.program)
        self.vao.render(moderngl.TRIANGLE_STRIP)
