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

import moderngl
import numpy as np

from prtar.render import shading
from prtar.render.geometry import world_to_local_rotation
from prtar.render.gl import shaders
from prtar.render.gl.resources import TextureUnits, set_uniforms
from prtar.render.shading import FLOOR_FADE

#: Receivers whose ratio is above 1 − this in every channel count as unshadowed when
#: bounding where the shadow can be (``FloorPass.shadow_corners``). Outside those bounds a
#: bounded frame takes ratio 1: an error ≤ 0.2 % of the background's linear value, under half
#: an 8-bit sRGB level everywhere above 0.25 % grey.
SHADOW_BOUND = 2e-3


def has_floor(asset) -> bool:
    """Whether the asset carries floor receivers."""
    points = getattr(asset, "floor_points", None)
    return points is not None and len(points) > 0


def floor_sources(target: str = "gl330") -> dict:
    """The floor program's source for ``target`` (``shaders.TARGETS``)."""
    return shaders.assemble("floor", target, {"FLOOR_FADE": repr(float(FLOOR_FADE))})


class FloorPass:
    """The floor pass: the receivers' shadow-ratio grid drawn as the floor's mesh.

    Parameters
    ----------
    resources : prtar.render.gl.resources.Resources
        The renderer's.
    asset : prtar.visibility.Asset
        With floor receivers (:func:`has_floor`).
    """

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
        #: (k, 3) world points (z = 0) whose bounding box holds every floor point with a ratio
        #: below 1 − SHADOW_BOUND for the current light (set by :meth:`update_light`)
        self.shadow_corners = _grid_corners(asset.floor_points, asset.floor_shape, None)
        self.units = TextureUnits()
        self.units.add("floor_ratio_grid", self.ratio)

        self.world_to_local = world_to_local_rotation(asset)
        #: the receivers (for the depth range)
        self.points = np.asarray(asset.floor_points, dtype=float)

    def update_light(self, light, ratio: np.ndarray | None = None) -> None:
        """New light: the receivers' ratio grid into the texture.

        Parameters
        ----------
        light : prtar.lighting.Light
            The new light.
        ratio : (gy·gx, 3) float, optional
            From ``shading.floor_ratio_grid`` when the caller has it (a light feed computes
            it beside the render loop), else computed here.
        """
        if ratio is None:
            ratio = shading.floor_ratio_grid(self.asset, light, self.world_to_local)
        gx, gy = self.count
        grid = np.ascontiguousarray(ratio, np.float32).reshape(gy, gx, 3)
        self.ratio.write(grid.tobytes())
        shadowed = (grid < 1.0 - SHADOW_BOUND).any(axis=2)
        self.shadow_corners = _grid_corners(
            self.asset.floor_points, self.asset.floor_shape, shadowed
        )

    def draw(self, matrix) -> None:
        """The receivers' mesh into the bound target (the caller turns the depth test off: the
        floor's ratio is wanted behind the object's silhouette too)."""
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


def _grid_corners(floor_points, floor_shape, shadowed) -> np.ndarray:
    """World corners (4, 3), z = 0, of the receivers' rectangle that holds every shadowed
    receiver (``shadowed`` (gy, gx) bool) with one receiver of margin; the whole grid when
    ``shadowed`` is None; none (0, 3) when nothing is shadowed."""
    gy, gx = (int(v) for v in floor_shape)
    grid = np.asarray(floor_points, dtype=float).reshape(gy, gx, 3)
    if shadowed is None:
        i, j = (0, gy - 1), (0, gx - 1)
    else:
        rows, cols = np.flatnonzero(shadowed.any(axis=1)), np.flatnonzero(shadowed.any(axis=0))
        if len(rows) == 0:
            return np.zeros((0, 3))
        i = (max(rows[0] - 1, 0), min(rows[-1] + 1, gy - 1))
        j = (max(cols[0] - 1, 0), min(cols[-1] + 1, gx - 1))
    corners = [grid[i[0], j[0]], grid[i[0], j[1]], grid[i[1], j[0]], grid[i[1], j[1]]]
    return np.array([[c[0], c[1], 0.0] for c in corners])
