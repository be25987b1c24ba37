"""The floor pass: the object's cast-shadow ratio on the floor (``floor.vert``/``floor.frag``).

Per light, the receivers' exact RGB ratio (``prtar.render.shading.floor_ratio_grid``: one pass
over the asset's runs of blocked directions, a few milliseconds) is uploaded as a (gy, gx)
RGB texture; per frame the floor is drawn as the receivers' own mesh (the grid is rectilinear,
finer near the object: ``prtar.visibility.floor_grid``), each vertex carrying its grid index,
so the interpolated index is the reference's piecewise-linear one and the texture unit's
bilinear fetch its interpolation; the ratio fades to 1 over the grid's outer edge. No SSDF or
lobe work per pixel.
"""

from __future__ import annotations

import numpy as np

from prtar.render.gl import shaders
from prtar.render.gl.resources import TextureUnits, set_uniforms


def has_floor(asset) -> bool:
    """Whether the asset carries floor receivers."""
    points = getattr(asset, "floor_points", None)
    return points is not None and len(points) > 0


def floor_sources(target: str = "gl330") -> dict:
    """The floor program's source for ``target`` (``shaders.TARGETS``)."""
    from prtar.render.shading import FLOOR_FADE

    return shaders.assemble("floor", target, {"FLOOR_FADE": repr(float(FLOOR_FADE))})


class FloorPass:
    """resources : the renderer's ``Resources``;  asset : with floor receivers
    (:func:`has_floor`)."""

    def __init__(self, resources, asset):
        self.resources = resources
        self.asset = asset
        gy, gx = (int(v) for v in asset.floor_shape)
        self.count = (gx, gy)
        self.program = resources.program(floor_sources())
        xy, index, triangles = floor_mesh(asset.floor_points, asset.floor_shape)
        self.vao = resources.vertex_array(
            self.program,
            [
                (resources.buffer(xy), "2f", "in_position"),
                (resources.buffer(index), "2f", "in_index"),
            ],
            resources.buffer(triangles),
        )
        set_uniforms(self.program, {"floor_count": (float(gx), float(gy))})
        self.ratio = resources.texture((gx, gy), 3)
        self.units = TextureUnits()
        self.units.add("floor_ratio_grid", self.ratio)
        local_to_world = np.asarray(getattr(asset, "local_to_world", np.eye(4)), dtype=float)
        linear = local_to_world[:3, :3]
        self.world_to_local = (linear / np.cbrt(np.linalg.det(linear))).T
        #: the receivers (for the depth range)
        self.points = np.asarray(asset.floor_points, dtype=float)

    def update_light(self, light, ratio: np.ndarray | None = None) -> None:
        """New light: the receivers' ratio grid into the texture.

        ratio : (gy·gx, 3) from ``shading.floor_ratio_grid`` when the caller has it (a light
        feed computes it beside the render loop), else computed here
        """
        from prtar.render import shading

        if ratio is None:
            ratio = shading.floor_ratio_grid(self.asset, light, self.world_to_local)
        gx, gy = self.count
        self.ratio.write(np.ascontiguousarray(ratio, np.float32).reshape(gy, gx, 3).tobytes())

    def draw(self, matrix) -> None:
        """The floor quad into the bound target (depth-tested against the object)."""
        import moderngl

        self.program["world_to_clip"].value = matrix
        self.units.bind(self.program)
        self.vao.render(moderngl.TRIANGLES)


def floor_mesh(floor_points: np.ndarray, floor_shape) -> tuple[np.ndarray, ...]:
    """The receivers as a triangle mesh: positions (gy·gx, 2) float32 metres, grid index
    (gy·gx, 2) float32 (column, row), triangles (2 (gy − 1)(gx − 1) · 3,) uint32."""
    gy, gx = (int(v) for v in floor_shape)
    points = np.asarray(floor_points, dtype=np.float32).reshape(gy * gx, 3)
    rows, cols = np.meshgrid(np.arange(gy), np.arange(gx), indexing="ij")
    index = np.stack([cols.ravel(), rows.ravel()], axis=1).astype(np.float32)
    k = (rows[:-1, :-1] * gx + cols[:-1, :-1]).ravel()
    quads = np.stack([k, k + 1, k + gx + 1, k, k + gx + 1, k + gx], axis=1)
    return points[:, :2].copy(), index, quads.astype(np.uint32).ravel()
