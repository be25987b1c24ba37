"""Binary visibility by Embree occlusion rays (docs/method.md §1 offline step 2).

V_x(ω) = 1 when direction ω is open from point x. A direction is *closed* when

- it lies on or below the point's tangent plane (ω·n ≤ 0, when a normal is given),
- the floor is on and ω points into the lower world hemisphere (ω_z < 0): every point of
  the object stands at z ≥ 0, so such a ray meets the infinite floor z = 0, or
- an Embree occlusion ray from the point along ω hits the mesh.

Only the directions the first two rules leave open are ray cast (about a quarter of the
sphere for a typical vertex), and for a point outside the mesh's bounding sphere only those
in the cone towards the sphere (the floor receiver points far from the object). The ray
origin is moved off the surface by ``OFFSET_FRACTION`` × the model's bounding-box diagonal,
along the normal when one is given (else along the ray), so that a vertex does not hit its
own triangles.

embreex's ``run`` holds the GIL (so two threads over chunks gain nothing: docs/benchmarks.md,
"Visibility precompute"), so
ray casting runs in the calling thread and :mod:`prtar.visibility.precompute` overlaps it
with the SSDF kernel, which releases the GIL, on the second core.
"""

from __future__ import annotations

import time

import numpy as np
from embreex import rtcore_scene
from embreex.mesh_construction import TriangleMesh

#: Ray origin offset along the normal, as a fraction of the bounding-box diagonal.
OFFSET_FRACTION = 1e-4


class Occluder:
    """An Embree scene of a triangle mesh, answering "is direction d open from point x".

    Parameters
    ----------
    vertices : (n, 3) float
        Vertex positions, metres.
    faces : (f, 3) int
        Triangles' vertex indices.
    floor : bool
        The plane z = 0 occludes too.
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray, floor: bool = True):
        vertices = np.asarray(vertices, dtype=np.float32)
        faces = np.asarray(faces, dtype=np.int64)
        self.scene = rtcore_scene.EmbreeScene()
        TriangleMesh(self.scene, np.ascontiguousarray(vertices[faces]))
        self.floor = bool(floor)
        self.extent = float(np.linalg.norm(np.ptp(vertices, axis=0)))
        self.offset = OFFSET_FRACTION * self.extent
        # bounding sphere (bounding-box centre, inflated by the offset) for cone culling
        lo, hi = vertices.min(axis=0).astype(float), vertices.max(axis=0).astype(float)
        self.centre = (lo + hi) / 2
        self.radius = 0.5 * self.extent * (1 + 1e-3) + 2 * self.offset
        self.cull = True
        self.rays_cast = 0
        self.embree_seconds = 0.0  # time inside Embree, for the raw-Embree peer figure

    def cast(
        self, origins: np.ndarray, directions: np.ndarray, lengths: np.ndarray | None = None
    ) -> np.ndarray:
        """Raw occlusion query: True where the ray hits the mesh.

        Parameters
        ----------
        origins, directions : (r, 3) float
            The rays.
        lengths : (r,) float, optional
            Where each ray ends, in units of its direction's length (None: at infinity).

        Returns
        -------
        (r,) bool
            True where the ray is blocked.
        """
        if len(origins) == 0:
            return np.zeros(0, dtype=bool)
        hit = self._run(origins, directions, lengths, query="OCCLUDED")
        return hit != -1  # embreex answers -1 for a ray that reaches infinity

    def intersect(
        self, origins: np.ndarray, directions: np.ndarray, lengths: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Raw intersection query: the first triangle each ray meets, and where on it.

        Parameters
        ----------
        origins, directions : (r, 3) float
            The rays.
        lengths : (r,) float, optional
            Where each ray ends, in units of its direction's length (None: at infinity).

        Returns
        -------
        face : (r,) int64
            The face hit (an index into the mesh's faces), −1 for a miss.
        barycentric : (r, 3) float32
            The hit point's weights of the face's three corners (zeros for a miss).
        """
        if len(origins) == 0:
            return np.zeros(0, np.int64), np.zeros((0, 3), np.float32)
        out = self._run(origins, directions, lengths, query="INTERSECT", output=1)
        face = np.asarray(out["primID"], np.int64)
        u, v = np.asarray(out["u"], np.float32), np.asarray(out["v"], np.float32)
        # Embree's (u, v) weigh the face's second and third corners
        barycentric = np.stack([1 - u - v, u, v], axis=1)
        barycentric[face < 0] = 0
        return face, barycentric

    def _run(self, origins, directions, lengths, **query):
        """embreex's ``run`` on float32 copies of the rays, timed and counted."""
        start = time.perf_counter()
        out = self.scene.run(
            np.ascontiguousarray(origins, dtype=np.float32),
            np.ascontiguousarray(directions, dtype=np.float32),
            None if lengths is None else np.ascontiguousarray(lengths, dtype=np.float32),
            **query,
        )
        self.embree_seconds += time.perf_counter() - start
        self.rays_cast += len(origins)
        return out

    def visible(
        self,
        points: np.ndarray,
        directions: np.ndarray,
        normals: np.ndarray | None = None,
    ) -> np.ndarray:
        """V(x, ω) for every point and direction (module docstring rules).

        Parameters
        ----------
        points : (m, 3) float
            The points.
        directions : (d, 3) or (m, d, 3) float
            Unit directions, shared or per point.
        normals : (m, 3) float, optional
            Unit normals (None: no tangent-plane rule, the offset along the ray).

        Returns
        -------
        (m, d) bool
            True = open.
        """
        points = np.asarray(points, dtype=float)
        if points.ndim != 2 or points.shape[1] != 3:
            raise ValueError(f"points must be (m, 3), got {points.shape}")
        directions = np.asarray(directions, dtype=float)
        shared = directions.ndim == 2
        if shared and directions.shape[1] != 3:
            raise ValueError(f"directions must be (d, 3) or (m, d, 3), got {directions.shape}")
        if not shared and (
            directions.ndim != 3 or directions.shape[0] != len(points) or directions.shape[2] != 3
        ):
            raise ValueError(f"directions must be (d, 3) or (m, d, 3), got {directions.shape}")
        count = directions.shape[-2]
        if normals is not None:
            normals = np.asarray(normals, dtype=float)
            if normals.shape != points.shape:
                raise ValueError(f"normals must be {points.shape}, got {normals.shape}")
        if shared:
            return self._visible_shared(points, directions, normals)
        open_ = np.ones((len(points), count), dtype=bool)
        if normals is not None:
            if shared:
                open_ &= normals @ directions.T > 0
            else:
                open_ &= np.einsum("mdk,mk->md", directions, normals) > 0
        if self.floor:
            open_ &= (directions[:, 2] >= 0)[None, :] if shared else directions[..., 2] >= 0
        if self.cull:
            # outside the bounding sphere, only directions in the cone towards it can hit
            to_centre = self.centre - points
            dist = np.linalg.norm(to_centre, axis=1)
            outside = dist > self.radius
            if outside.any():
                cos_cone = np.sqrt(1.0 - (self.radius / np.maximum(dist, self.radius)) ** 2)
                axis = to_centre / np.maximum(dist, 1e-300)[:, None]
                if shared:
                    toward = axis @ directions.T
                else:
                    toward = np.einsum("mdk,mk->md", directions, axis)
                miss = outside[:, None] & (toward < cos_cone[:, None])
                cast = open_ & ~miss
            else:
                cast = open_
        else:
            cast = open_
        pi, di = np.nonzero(cast)
        # float32 gathers: what Embree takes, and half the memory traffic
        dirs32 = directions.astype(np.float32, copy=False)
        ray_dirs = dirs32[di] if shared else dirs32[pi, di]
        origins = points.astype(np.float32)[pi]
        if normals is not None:
            origins += np.float32(self.offset) * normals.astype(np.float32)[pi]
        else:
            origins += np.float32(self.offset) * ray_dirs
        open_[cast] = ~self.cast(origins, ray_dirs)  # boolean order = nonzero order
        return open_

    def _visible_shared(self, points, directions, normals, hits=None) -> np.ndarray:
        """The (d, 3) case in one compiled pass (``_ray_kernel``); same answer.

        hits : a list that, when given, receives one (flat index into the (m, d) answer
        (h,) int64, face (h,) int64, barycentric (h, 3) float32) per block for the rays that
        hit (:meth:`visible_hits`); the rays are then intersection rays, not occlusion ones
        """
        from prtar.visibility._ray_kernel import select_rays

        m, d = len(points), len(directions)
        open_ = np.empty((m, d), dtype=bool)
        block = max(1, min(m, (1 << 20) // max(d, 1)))  # ≤ ~1M candidate rays at a time
        origins = np.empty((block * d, 3), dtype=np.float32)
        ray_dirs = np.empty((block * d, 3), dtype=np.float32)
        index = np.empty(block * d, dtype=np.int64)
        use_normals = normals is not None
        points = np.ascontiguousarray(points)
        normals = np.ascontiguousarray(normals) if use_normals else np.zeros((m, 3))
        directions = np.ascontiguousarray(directions)
        for start in range(0, m, block):
            part = open_[start : start + block]
            count = select_rays(
                points[start : start + block],
                normals[start : start + block],
                use_normals,
                directions,
                self.floor,
                self.cull,
                self.centre,
                float(self.radius),
                float(self.offset),
                part,
                origins,
                ray_dirs,
                index,
            )
            if hits is None:
                hit = self.cast(origins[:count], ray_dirs[:count])
            else:
                face, barycentric = self.intersect(origins[:count], ray_dirs[:count])
                hit = face >= 0
                hits.append((index[:count][hit] + start * d, face[hit], barycentric[hit]))
            part.reshape(-1)[index[:count]] = ~hit
        return open_

    def visible_hits(
        self, points: np.ndarray, directions: np.ndarray, normals: np.ndarray | None = None
    ) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """:meth:`visible` for shared directions, with where each closed ray meets the mesh.

        Parameters
        ----------
        points : (m, 3) float
        directions : (d, 3) float unit
        normals : (m, 3) float unit, optional

        Returns
        -------
        open : (m, d) bool
            As :meth:`visible` answers.
        hits : tuple
            point (h,) int64, direction (h,) int64, face (h,) int64 and barycentric
            (h, 3) float32 of every ray cast that hits the mesh (the floor and tangent-plane
            rules close directions without a hit).
        """
        points = np.asarray(points, dtype=float)
        directions = np.asarray(directions, dtype=float)
        if points.ndim != 2 or points.shape[1] != 3 or directions.ndim != 2:
            raise ValueError(
                f"points must be (m, 3) and directions (d, 3), got {points.shape}, "
                f"{directions.shape}"
            )
        if normals is not None:
            normals = np.asarray(normals, dtype=float)
        blocks: list = []
        open_ = self._visible_shared(points, directions, normals, blocks)
        flat = np.concatenate([b[0] for b in blocks]) if blocks else np.zeros(0, np.int64)
        face = np.concatenate([b[1] for b in blocks]) if blocks else np.zeros(0, np.int64)
        bary = np.concatenate([b[2] for b in blocks]) if blocks else np.zeros((0, 3), np.float32)
        d = len(directions)
        return open_, (flat // d, flat % d, face, bary)

    def occluded(
        self,
        points: np.ndarray,
        directions: np.ndarray,
        normals: np.ndarray | None = None,
    ) -> np.ndarray:
        """1 − V(x, ω): the complement of :meth:`visible`.

        Parameters
        ----------
        points, directions, normals
            As :meth:`visible`.

        Returns
        -------
        (m, d) bool
            True = blocked.
        """
        return ~self.visible(points, directions, normals)
