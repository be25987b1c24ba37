"""The floor receiver: the object's occlusion seen from a grid of points on the floor z = 0.

The floor's shadow ratio depends only on the light (the floor is a plane, its normal +Z):

    ratio(x) = ∫_{ω_z > 0} L(ω) V_x(ω) ω_z dω / ∫_{ω_z > 0} L(ω) ω_z dω      (RGB)

(``docs/method.md``, "The floor's shadow"). It is computed exactly, on the asset's direction
grid, from the binary visibility itself rather than from an SSDF: the SSDF model assumes the
visibility boundary is a great circle, which over-darkens far floor points that see the
object as a small blob and merges the shadows of separate lamps. For a receiver the
visibility is almost everywhere 1 (the object covers a small solid angle), so the asset keeps
only the *occluded* upper-hemisphere directions of each receiver, losslessly, as runs of
consecutive direction indices (the grid's flat order, ``prtar.sg.grids``): the object's blob
crosses a few dozen texel rows, so a receiver needs a few dozen ``[start, stop)`` pairs where
a bit mask would need 3R² bits. Per light update the renderers form the light's
cosine-weighted radiance per direction T(ω) = L(ω) ω_z dΩ(ω) (:func:`floor_light_weights`)
and its running sum C, and then

    ratio = 1 − Σ_runs (C[stop] − C[start]) / Σ_ω T(ω)                      (p, 3)

(:func:`floor_shadow_ratio`: a few milliseconds), then look the (gy, gx, 3) ratio grid up per
pixel.
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from prtar.lighting.envmap import equirect_to_cube
from prtar.sg import grids
from prtar.visibility.bounce import corner_weights


def upper_directions(resolution: int) -> np.ndarray:
    """Which directions of the cube grid lie above the floor (ω_z > 0).

    Parameters
    ----------
    resolution : int
        The grid's R.

    Returns
    -------
    (6R²,) bool
        True above the floor.
    """
    return grids.cube_directions(resolution).reshape(-1, 3)[:, 2] > 0


def occlusion_runs(visible: np.ndarray, upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The occluded upper directions of receivers, as runs of direction indices.

    Parameters
    ----------
    visible : (m, 6R²) bool
        True = open (``Occluder.visible`` with normal +Z).
    upper : (6R²,) bool
        The upper directions (:func:`upper_directions`).

    Returns
    -------
    counts : (m,) int64
        Runs per receiver.
    runs : (r, 2) int64
        ``[start, stop)`` of each run.
    """
    blocked = ~np.asarray(visible, dtype=bool) & np.asarray(upper, dtype=bool)[None, :]
    m, d = blocked.shape
    edges = np.diff(blocked.astype(np.int8), axis=1, prepend=0, append=0)  # (m, d + 1)
    rows, starts = np.nonzero(edges == 1)
    _, stops = np.nonzero(edges == -1)  # row-major order: pairs up with the starts
    counts = np.bincount(rows, minlength=m).astype(np.int64)
    return counts, np.stack([starts, stops], axis=1).astype(np.int64)


def runs_to_mask(indptr: np.ndarray, runs: np.ndarray, directions: int) -> np.ndarray:
    """Expand receivers' runs to a dense mask (tests, inspection).

    Parameters
    ----------
    indptr : (m + 1,) int
        Each receiver's first run.
    runs : (r, 2) int
        ``[start, stop)`` of each run.
    directions : int
        Columns of the mask (6R²).

    Returns
    -------
    (m, directions) bool
        True = blocked.
    """
    m = len(indptr) - 1
    delta = np.zeros((m, directions + 1), np.int32)
    owner = np.repeat(np.arange(m), np.diff(indptr))
    np.add.at(delta, (owner, runs[:, 0]), 1)
    np.add.at(delta, (owner, runs[:, 1]), -1)
    return np.cumsum(delta, axis=1)[:, :directions] > 0


def buried(indptr: np.ndarray, runs: np.ndarray, resolution: int) -> np.ndarray:
    """Which receivers the object closes in every upper direction: those under its
    footprint where it stands on the floor (no gap to see out through).

    Parameters
    ----------
    indptr : (p + 1,) int
    runs : (r, 2) int
        The receivers' occlusion (:func:`occlusion_runs`).
    resolution : int
        The grid's R.

    Returns
    -------
    (p,) bool
    """
    runs = np.asarray(runs, dtype=np.int64).reshape(-1, 2)
    closed = np.add.reduceat(
        np.concatenate([runs[:, 1] - runs[:, 0], [0]]), np.asarray(indptr[:-1], np.int64)
    )
    closed = np.where(np.diff(indptr) > 0, closed, 0)
    return closed >= int(upper_directions(resolution).sum())


def floor_pass(
    occluder,
    points: np.ndarray,
    resolution: int,
    chunk: int = 1024,
    on_chunk=None,
    faces: np.ndarray | None = None,
    vertex_normals: np.ndarray | None = None,
):
    """The receivers' occlusion as runs (:func:`occlusion_runs`) and, given the object's faces, the
    weights G with which each receiver sees the object's vertices.

    G[x, y] is the cosine-weighted solid angle (ω_z dΩ) of the directions from receiver x
    whose rays meet the object near vertex y (``prtar.visibility.bounce.corner_weights``): a
    diffuse object of radiance L_o adds (G L_o)[x] to receiver x's irradiance (its bounce
    light onto the floor). The same rays answer both: intersection rays instead of occlusion
    ones.

    Parameters
    ----------
    occluder : prtar.visibility.raycast.Occluder
    points : (p, 3) float
        Receivers on z = 0.
    resolution : int
        The grid's R.
    faces : (f, 3) int, optional
        The object's faces (None: occlusion only, G is None).
    vertex_normals : (n, 3) float, optional
        Its unit vertex normals, with ``faces``.

    Returns
    -------
    indptr : (p + 1,) int64
    runs : (r, 2) int64
        The occlusion (:func:`occlusion_runs`).
    G : scipy.sparse.csr_matrix or None
        (p, n) float32 (sr).
    """
    directions = grids.cube_directions(resolution).reshape(-1, 3)
    upper = directions[:, 2] > 0
    weight = np.maximum(directions[:, 2], 0.0) * grids.cube_solid_angles(resolution).reshape(-1)
    points = np.asarray(points, dtype=float)
    up = np.broadcast_to([0.0, 0.0, 1.0], points.shape)
    counts, runs = [np.zeros(0, np.int64)], [np.zeros((0, 2), np.int64)]
    pieces = []
    for start in range(0, len(points), chunk):
        stop = min(start + chunk, len(points))
        if faces is None:
            vis = occluder.visible(points[start:stop], directions, up[start:stop])
        else:
            vis, (owner, which, face, bary) = occluder.visible_hits(
                points[start:stop], directions, up[start:stop]
            )
            pieces.append(
                corner_weights(
                    owner,
                    face,
                    bary,
                    weight[which],
                    directions[which],
                    faces,
                    vertex_normals,
                    (stop - start, len(vertex_normals)),
                )  # fmt: skip
            )
        c, r = occlusion_runs(vis, upper)
        counts.append(c)
        runs.append(r)
        if on_chunk:
            on_chunk(stop - start)
    indptr = np.concatenate([[0], np.cumsum(np.concatenate(counts))]).astype(np.int64)
    matrix = None
    if faces is not None:
        matrix = (
            sparse.vstack(pieces, format="csr")
            if pieces
            else sparse.csr_matrix((0, len(vertex_normals)), dtype=np.float32)
        )
    return indptr, np.concatenate(runs), matrix


def floor_light_weights(environment: np.ndarray, resolution: int) -> np.ndarray:
    """T(ω) = L(ω) max(0, ω_z) dΩ(ω) on the cube grid: the light a floor point would receive
    from each direction with nothing in the way.

    Parameters
    ----------
    environment : (H, 2H, 3) or (6, R, R, 3) float
        Equirect radiance (``Light.environment``), or a cube map already at ``resolution``.
    resolution : int
        The grid's R.

    Returns
    -------
    (6R², 3) float64
        T per direction.
    """
    env = np.asarray(environment, dtype=np.float32)
    if env.ndim == 4:
        cube = env
    else:
        cube = equirect_to_cube(env, resolution)
    if cube.shape[:3] != (6, resolution, resolution):
        raise ValueError(f"cube must be (6, {resolution}, {resolution}, 3), got {cube.shape}")
    directions = grids.cube_directions(resolution).reshape(-1, 3)
    weight = np.maximum(directions[:, 2], 0.0) * grids.cube_solid_angles(resolution).reshape(-1)
    return cube.reshape(-1, cube.shape[-1]).astype(np.float64) * weight[:, None]


def floor_shadow_ratio(indptr: np.ndarray, runs: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """The RGB shadow ratio of every receiver (module docstring).

    Parameters
    ----------
    indptr : (p + 1,) int
        Each receiver's first run.
    runs : (r, 2) int
        ``[start, stop)`` of each run of blocked directions.
    weights : (6R², c) float
        From :func:`floor_light_weights`.

    Returns
    -------
    (p, c) float32
        In [0, 1], 1 = unshadowed (and under a black sky).
    """
    weights = np.asarray(weights, dtype=np.float64)
    total = weights.sum(axis=0)
    running = np.concatenate([np.zeros((1, weights.shape[1])), np.cumsum(weights, axis=0)])
    runs = np.asarray(runs, dtype=np.intp)
    per_run = running[runs[:, 1]] - running[runs[:, 0]]  # (r, c)
    # each receiver's runs are consecutive: difference of the running sum over runs
    over_runs = np.concatenate([np.zeros((1, weights.shape[1])), np.cumsum(per_run, axis=0)])
    indptr = np.asarray(indptr, dtype=np.intp)
    blocked = over_runs[indptr[1:]] - over_runs[indptr[:-1]]
    safe = np.where(total > 0, total, 1.0)
    ratio = np.where(total > 0, 1.0 - blocked / safe, 1.0)
    return np.clip(ratio, 0.0, 1.0).astype(np.float32)
