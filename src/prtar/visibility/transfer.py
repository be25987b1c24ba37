"""SH diffuse transfer vectors from visibility (Sloan, Kautz & Snyder 2002), kept in the asset.

    t_lm(x) = ∫ V_x(ω) max(0, n_x·ω) Y_lm(ω) dω ≈ Σ_d w_d V_x(d) max(0, n_x·d) Y_lm(d)

over the asset's cube-map direction grid d with solid angles w_d (``prtar.sg.grids``), V_x the
ray-cast visibility — read from the sign of the exact (not PCA-compressed) SSDF: positive
where the direction is open (docs/architecture.md). The hybrid diffuse term then shades the
part of the light the SG lobes leave, R, exactly through this visibility:
∫ R V max(0, n·ω) dω ≈ t · R_lm (``prtar.render.shading``).
"""

from __future__ import annotations

import numpy as np

from prtar.lighting.sh import sh_basis
from prtar.sg import grids

#: SH order (bands) of the stored vectors: 3 bands, 9 coefficients.
ORDER = 3


def sh_transfer(
    ssdf: np.ndarray, normals: np.ndarray, resolution: int, order: int = ORDER, chunk: int = 1024
) -> np.ndarray:
    """Transfer vectors of points from their SSDFs.

    Parameters
    ----------
    ssdf : (n, 6R²) float or prtar.visibility.store.RowStore
        Radians (> 0 = visible); a RowStore keeps the rows on disk.
    normals : (n, 3) float
        Unit.
    resolution : int
        R, the SSDF cube map's resolution per face.
    order : int
        The SH bands (order² coefficients).
    chunk : int
        Points per chunk.

    Returns
    -------
    (n, order²) float32
    """
    if not hasattr(ssdf, "shape"):  # an array, or a RowStore (read chunk by chunk below)
        ssdf = np.asarray(ssdf)
    normals = np.asarray(normals, dtype=np.float32)
    dirs = grids.cube_directions(resolution).reshape(-1, 3).astype(np.float32)
    if len(ssdf.shape) != 2 or ssdf.shape[1] != len(dirs):
        raise ValueError(f"ssdf must be (n, {len(dirs)}), got {ssdf.shape}")
    if normals.shape != (len(ssdf), 3):
        raise ValueError(f"normals must be ({len(ssdf)}, 3), got {normals.shape}")
    weighted = (sh_basis(dirs, order) * grids.cube_solid_angles(resolution).reshape(-1, 1)).astype(
        np.float32
    )
    out = np.empty((len(ssdf), order * order), np.float32)
    for start in range(0, len(ssdf), chunk):
        sl = slice(start, start + chunk)
        cos = np.maximum(normals[sl] @ dirs.T, 0.0) * (ssdf[sl] > 0)
        out[sl] = cos @ weighted
    return out


#: Vertices whose exact visibility an asset keeps for the renderers' hybrid split
#: (``prtar.render.hybrid``): 512 rows of 6R² bits, 393 KB at R = 32.
SAMPLE_VERTICES = 512


def visibility_sample(ssdf, count: int = SAMPLE_VERTICES) -> tuple[np.ndarray, np.ndarray]:
    """Up to ``count`` vertices spread evenly over the vertex order, and their exact
    visibility as packed bits.

    Parameters
    ----------
    ssdf : (n, D) float or prtar.visibility.store.RowStore
        Radians (> 0 = visible).
    count : int
        The most vertices sampled.

    Returns
    -------
    indices : (s,) int32
        The vertices sampled.
    bits : (s, ⌈D/8⌉) uint8
        Their visibility, packed.
    """
    n = int(ssdf.shape[0])
    if n == 0:
        return np.zeros(0, np.int32), np.zeros((0, (int(ssdf.shape[1]) + 7) // 8), np.uint8)
    indices = np.unique(np.linspace(0, n - 1, min(int(count), n)).round().astype(np.int64))
    rows = np.concatenate([np.asarray(ssdf[i : i + 1]) > 0 for i in indices])
    return indices.astype(np.int32), np.packbits(rows, axis=1)
