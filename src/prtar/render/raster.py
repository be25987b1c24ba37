"""Primary visibility: which triangle (and where on it) each camera ray hits first, and where
rays meet the floor plane z = 0.

Embree primary rays (embreex ``INTERSECT``) are exact up to float32 and give the triangle
id and the barycentrics directly: a hit on triangle (v0, v1, v2) with Embree's (u, v) is
x = (1 − u − v) v0 + u v1 + v v2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from embreex import rtcore_scene as rtcs
from embreex.mesh_construction import TriangleMesh


@dataclass
class Hits:
    """First hits of n rays on a mesh.

    Attributes
    ----------
    triangle : (n,) int
        The triangle hit (−1 = miss).
    barycentric : (n, 3) float
        Weights of v0, v1, v2.
    distance : (n,) float
        Along the ray (inf on a miss).
    """

    triangle: np.ndarray
    barycentric: np.ndarray
    distance: np.ndarray

    @property
    def hit(self) -> np.ndarray:
        return self.triangle >= 0


class MeshIntersector:
    """An Embree scene over one triangle mesh, built once and queried many times.

    Parameters
    ----------
    vertices : (n, 3) float
        Vertex positions.
    faces : (f, 3) int
        Triangles' vertex indices.
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray):
        vertices = np.asarray(vertices, dtype=np.float32)
        faces = np.asarray(faces, dtype=np.int64)
        if vertices.ndim != 2 or vertices.shape[1] != 3:
            raise ValueError(f"vertices must be (n, 3), got {vertices.shape}")
        if faces.ndim != 2 or faces.shape[1] != 3:
            raise ValueError(f"faces must be (f, 3), got {faces.shape}")
        self.scene = rtcs.EmbreeScene()
        self._mesh = TriangleMesh(self.scene, np.ascontiguousarray(vertices[faces]))

    def intersect(self, origins: np.ndarray, directions: np.ndarray) -> Hits:
        """First hit along each ray (t > 0).

        Parameters
        ----------
        origins, directions : (n, 3) float
            The rays.

        Returns
        -------
        Hits
            The first hits.
        """
        o = np.ascontiguousarray(origins, dtype=np.float32)
        d = np.ascontiguousarray(directions, dtype=np.float32)
        res = self.scene.run(o, d, query="INTERSECT", output=1)
        tri = res["primID"].astype(np.int64)
        u, v = res["u"].astype(float), res["v"].astype(float)
        bary = np.stack([1.0 - u - v, u, v], axis=-1)
        hit = tri >= 0
        bary[~hit] = 0.0
        dist = np.where(hit, res["tfar"].astype(float), np.inf)
        return Hits(tri, bary, dist)

    def occluded(self, origins: np.ndarray, directions: np.ndarray) -> np.ndarray:
        """Whether each ray (t > 0) hits the mesh at all.

        Parameters
        ----------
        origins, directions : (n, 3) float
            The rays.

        Returns
        -------
        (n,) bool
            True where the ray hits.
        """
        o = np.ascontiguousarray(origins, dtype=np.float32)
        d = np.ascontiguousarray(directions, dtype=np.float32)
        return self.scene.run(o, d, query="OCCLUDED") >= 0


def floor_hits(origins: np.ndarray, directions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where rays meet the floor z = 0 in front of their origin.

    Parameters
    ----------
    origins, directions : (n, 3) float
        The rays.

    Returns
    -------
    points : (n, 3) float
        The floor points (NaN where missed).
    distance : (n,) float
        Along the ray (inf where missed).
    """
    o = np.asarray(origins, dtype=float)
    d = np.asarray(directions, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -o[:, 2] / d[:, 2]
    ok = np.isfinite(t) & (t > 0)
    t = np.where(ok, t, np.inf)
    points = np.where(ok[:, None], o + np.where(ok, t, 0.0)[:, None] * d, np.nan)
    points[ok, 2] = 0.0
    return points, t


def interpolate(values: np.ndarray, faces: np.ndarray, hits: Hits) -> np.ndarray:
    """Barycentric interpolation of per-vertex values at the hit points of the rays that
    hit (``hits.hit``).

    Parameters
    ----------
    values : (n, c) float
        Per-vertex values.
    faces : (f, 3) int
        Triangles' vertex indices.
    hits : Hits
        The rays' hits.

    Returns
    -------
    (m, c) float
        The values at the m hitting rays.
    """
    sel = hits.hit
    corners = np.asarray(faces)[hits.triangle[sel]]  # (m, 3)
    values = np.asarray(values)
    bary = hits.barycentric[sel]
    out = bary[:, 0, None] * values[corners[:, 0]]
    out = out + bary[:, 1, None] * values[corners[:, 1]]
    return out + bary[:, 2, None] * values[corners[:, 2]]


def plane_barycentric(
    vertices: np.ndarray,
    faces: np.ndarray,
    triangle: np.ndarray,
    origins: np.ndarray,
    directions: np.ndarray,
) -> np.ndarray:
    """Barycentrics where rays meet the *plane* of given triangles, extrapolated outside them
    (what a rasteriser's perspective-correct interpolants give a helper pixel of the quad).

    Parameters
    ----------
    vertices : (n, 3) float
        Vertex positions.
    faces : (f, 3) int
        Triangles' vertex indices.
    triangle : (m,) int
        The triangle of each ray.
    origins, directions : (m, 3) float
        The rays.

    Returns
    -------
    (m, 3) float
        Weights of v0, v1, v2 (NaN where a ray is parallel to the plane).
    """
    corners = np.asarray(vertices, dtype=float)[np.asarray(faces)[triangle]]  # (m, 3, 3)
    v0 = corners[:, 0]
    e1, e2 = corners[:, 1] - v0, corners[:, 2] - v0
    d = np.asarray(directions, dtype=float)
    # Möller–Trumbore without the inside test: o + t d = v0 + u e1 + v e2
    p = np.cross(d, e2)
    det = np.einsum("mc,mc->m", e1, p)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = np.where(np.abs(det) > 0, 1.0 / det, np.nan)
        s = np.asarray(origins, dtype=float) - v0
        u = np.einsum("mc,mc->m", s, p) * inv
        q = np.cross(s, e1)
        v = np.einsum("mc,mc->m", d, q) * inv
    return np.stack([1.0 - u - v, u, v], axis=-1)
