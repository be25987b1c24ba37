"""Texture coordinates for meshes that have none (the bunny): spherical or cylindrical.

Both project around a centre c (default: the centre of the vertices' bounding box) in the
world frame (+Z up), glTF uv convention (v down from the top row):

spherical:    d = x − c;  u = ½ + atan2(d_y, d_x) / (2π);  v = arccos(d_z / |d|) / π
              (v = 0 at the top pole, 1 at the bottom; u = 0 and 1 meet on the −X side)
cylindrical:  u as above;  v = (z_max − z) / (z_max − z_min)  (top of the mesh at v = 0)

u wraps, so a triangle straddling the seam (−X side) interpolates across the whole texture
unless its vertices are split; per-vertex shading (the numpy reference and a vertex-interpolated
GL path) shows that seam as one thin strip. Textures made by ``samples`` repeat an integer
number of times in u so the colours on either side of the seam agree.
"""

from __future__ import annotations

import numpy as np

from prtar.errors import PrtarError


def _centre(vertices: np.ndarray, centre) -> np.ndarray:
    if centre is not None:
        return np.asarray(centre, dtype=float)
    return 0.5 * (vertices.min(axis=0) + vertices.max(axis=0))


def _check(vertices) -> np.ndarray:
    v = np.asarray(vertices, dtype=float)
    if v.ndim != 2 or v.shape[1] != 3 or len(v) == 0:
        raise PrtarError(f"vertices must be (n, 3) with n ≥ 1, got {v.shape}")
    return v


def spherical_uv(vertices: np.ndarray, centre=None) -> np.ndarray:
    """Spherical projection about the centre.

    Parameters
    ----------
    vertices : (n, 3) float
        Mesh vertices.
    centre : (3,) float, optional
        Default: the centre of the bounding box.

    Returns
    -------
    (n, 2) float32
        uv.
    """
    v = _check(vertices)
    d = v - _centre(v, centre)
    r = np.linalg.norm(d, axis=1)
    u = 0.5 + np.arctan2(d[:, 1], d[:, 0]) / (2.0 * np.pi)
    cos = np.divide(d[:, 2], r, out=np.ones_like(r), where=r > 0)
    vv = np.arccos(np.clip(cos, -1.0, 1.0)) / np.pi
    return np.stack([u, vv], axis=1).astype(np.float32)


def cylindrical_uv(vertices: np.ndarray, centre=None) -> np.ndarray:
    """Cylindrical projection about the vertical axis through the centre.

    Parameters
    ----------
    vertices : (n, 3) float
        Mesh vertices.
    centre : (3,) float, optional
        Default: the centre of the bounding box.

    Returns
    -------
    (n, 2) float32
        uv.
    """
    v = _check(vertices)
    d = v - _centre(v, centre)
    u = 0.5 + np.arctan2(d[:, 1], d[:, 0]) / (2.0 * np.pi)
    z0, z1 = v[:, 2].min(), v[:, 2].max()
    vv = (z1 - v[:, 2]) / (z1 - z0) if z1 > z0 else np.zeros(len(v))
    return np.stack([u, vv], axis=1).astype(np.float32)


def project_uv(vertices: np.ndarray, method: str = "spherical", centre=None) -> np.ndarray:
    """``spherical_uv`` or ``cylindrical_uv`` by name.

    Parameters
    ----------
    vertices : (n, 3) float
        Mesh vertices.
    method : {"spherical", "cylindrical"}
    centre : (3,) float, optional
        Default: the centre of the bounding box.

    Returns
    -------
    (n, 2) float32
    """
    if method == "spherical":
        return spherical_uv(vertices, centre)
    if method == "cylindrical":
        return cylindrical_uv(vertices, centre)
    raise PrtarError(f"uv projection must be 'spherical' or 'cylindrical', got {method!r}")


def ensure_uv(
    vertices: np.ndarray, uvs: np.ndarray | None, method: str = "spherical", centre=None
) -> np.ndarray:
    """The mesh's own uvs when it has them, else a projection (``project_uv``).

    Parameters
    ----------
    vertices : (n, 3) float
        Mesh vertices.
    uvs : (n, 2) float, optional
        The mesh's own texture coordinates.
    method, centre
        As for :func:`project_uv`.

    Returns
    -------
    (n, 2) float32
    """
    if uvs is not None:
        return np.asarray(uvs, dtype=np.float32)
    return project_uv(vertices, method, centre)
