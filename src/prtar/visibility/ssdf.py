"""Exact spherical signed distance functions on the cube-map grid (docs/method.md §1 step 3, eq. 2).

Definition (prtar's precise reading of eq. 2 on a grid of texel centres d_k):

    θ_k   = min { ∠(d_k, d_j) : V(d_j) ≠ V(d_k) }        angle to the nearest texel centre
                                                          of the other class (radians)
    h_k   = ½ min { ∠(d_k, d_j) : j ≠ k }                 half the local texel pitch
    SSDF_k = s_k · min(θ_k − h_k, π),   s_k = +1 if V(d_k) = 1 else −1

The −h_k puts the zero crossing half-way between the two texel centres across a boundary,
where the true visibility edge lies, instead of at a centre; since θ_k ≥ 2 h_k the magnitude
stays ≥ h_k > 0, so the sign of the SSDF is exactly the texel's visibility. With no texel of
the other class (all closed, e.g. under a box) the SSDF is s_k · π.

Algorithm (exact, not approximate): the nearest other-class texel is always a *boundary*
texel — one with an 8-neighbour (across cube seams too) of the opposite class — because a
texel whose 8 neighbours are all of its own class has one nearer to any other point. So each
row's boundary texels are gathered (~270 of 6,144 at R = 32 on the bunny), and each texel
takes the max dot product over the opposite class's boundary, pruned by two levels of
tiles: for a tile of centre c and radius ρ whose centre's nearest candidate is at angle δ,
a texel's nearest lies within δ + 2ρ of c (triangle inequality), so only those candidates
are kept — super-tiles of 8 × 8 texels filter the whole boundary, 4 × 4 tiles filter the
super-tile's list, texels scan ~10 candidates. Exact, in numba, releasing the GIL; the
tests check it against the brute force over every pair of directions.

Template (rows near a known row, e.g. floor points: the upper hemisphere less a small
occluded blob): with a template row T whose nearest other-class texel n_T(k) and angle
θ_T(k) are known, and C the texels where a row V differs from T, a texel k ∉ C whose
n_T(k) ∉ C has θ_k = min(θ_T(k), ∠(k, S)) with S = C ∩ {T = T_k} (its other class in V is
T's other class less C, which still holds n_T(k), plus S). So only S's boundary is
searched, tile by tile (a tile whose lower bound exceeds its θ_T is skipped), and the few
texels in C or with n_T(k) ∈ C are done from scratch against V's boundary. Still exact;
a row with more than 1/4 of its texels to redo goes through the general kernel.
"""

from __future__ import annotations

import functools

import numpy as np

from prtar.sg import grids


@functools.lru_cache(maxsize=8)
def cube_neighbours(resolution: int) -> np.ndarray:
    """The 8 neighbours of every texel, across face seams (flat indices, see ``sg.grids``).

    A neighbour off the face is the texel containing the point one texel step away on the
    face's plane extended past its edge.

    Parameters
    ----------
    resolution : int
        The grid's R.

    Returns
    -------
    (6R², 8) int32
        Flat indices (entries may repeat at the cube's corners).
    """
    r = int(resolution)
    face, row, col = np.meshgrid(np.arange(6), np.arange(r), np.arange(r), indexing="ij")
    out = np.empty((6, r, r, 8), dtype=np.int32)
    steps = [(di, dj) for di in (-1, 0, 1) for dj in (-1, 0, 1) if (di, dj) != (0, 0)]
    for n, (di, dj) in enumerate(steps):
        i, j = row + di, col + dj
        inside = (i >= 0) & (i < r) & (j >= 0) & (j < r)
        flat = (face * r + np.clip(i, 0, r - 1)) * r + np.clip(j, 0, r - 1)
        tc = (i + 0.5) / r * 2.0 - 1.0
        sc = (j + 0.5) / r * 2.0 - 1.0
        off = np.stack([grids._face_directions(f, sc[f], tc[f]) for f in range(6)])
        out[..., n] = np.where(inside, flat, grids.cube_texel_index(off, r))
    return out.reshape(6 * r * r, 8)


@functools.lru_cache(maxsize=8)
def half_pitch(resolution: int) -> np.ndarray:
    """h_k: half the angle from each texel centre to its nearest other texel centre.

    Parameters
    ----------
    resolution : int
        The grid's R.

    Returns
    -------
    (6R²,) float64
        Radians.
    """
    dirs = grids.cube_directions(resolution).reshape(-1, 3)
    nbr = cube_neighbours(resolution)
    cos = np.einsum("kd,knd->kn", dirs, dirs[nbr])
    cos = np.where(nbr == np.arange(len(dirs))[:, None], -1.0, cos)
    return 0.5 * np.arccos(np.clip(cos.max(axis=1), -1.0, 1.0))


def ssdf_brute_force(visibility: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """The definition, every direction against every other (for tests; O(D²) memory).

    Parameters
    ----------
    visibility : (m, D) bool
        True = open.
    directions : (D, 3) float
        Unit directions of the columns.

    Returns
    -------
    (m, D) float64
        The SSDF, radians.
    """
    visibility = np.asarray(visibility, dtype=bool)
    angle = np.arccos(np.clip(directions @ directions.T, -1.0, 1.0))
    np.fill_diagonal(angle, np.inf)
    h = 0.5 * angle.min(axis=1)
    np.fill_diagonal(angle, 0.0)
    out = np.empty(visibility.shape)
    for m, v in enumerate(visibility):  # tests only: a handful of rows on tiny grids
        other = v[None, :] != v[:, None]
        theta = np.where(other, angle, np.inf).min(axis=1)
        out[m] = np.where(v, 1.0, -1.0) * np.minimum(theta - h, np.pi)
    return out


#: Query texels are processed in BLOCK × BLOCK tiles of one face (pruning, below).
BLOCK = 4


@functools.lru_cache(maxsize=8)
def _blocks(resolution: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Tiles of BLOCK × BLOCK texels: members (nb, BLOCK²) int32 padded with −1, centre
    (nb, 3) float32 unit, radius (nb,) float32 = max angle from the centre to a member."""
    r = int(resolution)
    b = min(BLOCK, r)
    per = -(-r // b)
    dirs = grids.cube_directions(r).reshape(-1, 3)
    members = np.full((6, per, per, b * b), -1, dtype=np.int32)
    for bi in range(per):
        for bj in range(per):
            rows = np.arange(bi * b, min(bi * b + b, r))
            cols = np.arange(bj * b, min(bj * b + b, r))
            ii, jj = np.meshgrid(rows, cols, indexing="ij")
            for f in range(6):
                flat = ((f * r + ii) * r + jj).ravel()
                members[f, bi, bj, : len(flat)] = flat
    members = members.reshape(-1, b * b)
    centre, radius = _bounding_cap(dirs, members)
    return members, centre, radius


def _bounding_cap(dirs: np.ndarray, texels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A cap holding each group of texels: centre (g, 3) float32 (the normalised mean
    direction) and radius (g,) float32 (the largest angle to a member), from texel indices
    (g, k) padded with −1.  dirs : (6R², 3)"""
    valid = texels >= 0
    centre = np.where(valid[..., None], dirs[texels], 0.0).sum(axis=1)
    centre /= np.linalg.norm(centre, axis=1, keepdims=True)
    cos = np.where(valid, np.einsum("bk,bmk->bm", centre, dirs[texels]), 1.0)
    radius = np.arccos(np.clip(cos.min(axis=1), -1.0, 1.0))
    return centre.astype(np.float32), radius.astype(np.float32)


@functools.lru_cache(maxsize=8)
def _supers(resolution: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Super-tiles of 2 × 2 tiles: member tiles (ns, 4) int32 padded with −1, centre
    (ns, 3) float32, radius (ns,) float32 (max angle from the centre to a member texel)."""
    r = int(resolution)
    b = min(BLOCK, r)
    per = -(-r // b)
    sper = -(-per // 2)
    members = np.full((6, sper, sper, 4), -1, dtype=np.int32)
    for f in range(6):
        for bi in range(per):
            for bj in range(per):
                slot = (bi % 2) * 2 + bj % 2
                members[f, bi // 2, bj // 2, slot] = (f * per + bi) * per + bj
    members = members.reshape(-1, 4)
    tiles, _, _ = _blocks(r)
    dirs = grids.cube_directions(r).reshape(-1, 3)
    texels = np.where(members[..., None] >= 0, tiles[members], -1).reshape(len(members), -1)
    centre, radius = _bounding_cap(dirs, texels)
    return members, centre, radius


@functools.lru_cache(maxsize=8)
def _directions32(resolution: int) -> np.ndarray:
    return np.ascontiguousarray(grids.cube_directions(resolution).reshape(-1, 3), np.float32)


@functools.lru_cache(maxsize=8)
def _half_pitch32(resolution: int) -> np.ndarray:
    return half_pitch(resolution).astype(np.float32)


@functools.lru_cache(maxsize=8)
def _tile_of(resolution: int) -> np.ndarray:
    """The tile of each texel.  returns : (6R²,) int64"""
    members = _blocks(resolution)[0]
    out = np.empty(6 * resolution**2, dtype=np.int64)
    rows, slots = np.nonzero(members >= 0)
    out[members[rows, slots]] = rows
    return out


@functools.lru_cache(maxsize=8)
def _template(template_bytes: bytes, resolution: int):
    """The template row's SSDF (D,) float32, θ_T (D,) float32, n_T (D,) int64 (brute force:
    each class's directions against the other class's)."""
    r = int(resolution)
    t = np.frombuffer(template_bytes, dtype=np.uint8).astype(bool)
    dirs = grids.cube_directions(r).reshape(-1, 3)
    near = np.empty(len(dirs), dtype=np.int64)
    best = np.empty(len(dirs))
    for mine in (t, ~t):
        rows, others = np.nonzero(mine)[0], np.nonzero(~mine)[0]
        for s in range(0, len(rows), 1024):
            dots = dirs[rows[s : s + 1024]] @ dirs[others].T
            j = dots.argmax(axis=1)
            near[rows[s : s + 1024]] = others[j]
            best[rows[s : s + 1024]] = dots[np.arange(len(j)), j]
    theta = np.arccos(np.clip(best, -1.0, 1.0))
    out = np.where(t, 1.0, -1.0) * np.minimum(theta - half_pitch(r), np.pi)
    return t.view(np.uint8), out.astype(np.float32), theta.astype(np.float32), near


@functools.lru_cache(maxsize=8)
def _tile_dirs(resolution: int) -> np.ndarray:
    """Each tile's texel directions, by axis: (nb, 3, BLOCK²) float32 (0 where padded)."""
    members = _blocks(resolution)[0]
    dirs = _directions32(resolution)
    out = np.where(members[..., None] >= 0, dirs[members], 0.0).astype(np.float32)
    return np.ascontiguousarray(out.transpose(0, 2, 1))


def _kernel():
    from prtar.visibility._ssdf_kernel import rows  # numba: imported only when used

    return rows


def ssdf(
    visibility: np.ndarray,
    resolution: int,
    out: np.ndarray | None = None,
    template: np.ndarray | None = None,
) -> np.ndarray:
    """Exact SSDF of each row of binary visibility on the cube grid (module docstring).

    Releases the GIL while it runs, so it can overlap ray casting in another thread.

    Parameters
    ----------
    visibility : (m, 6R²) bool
        True = open.
    resolution : int
        The grid's R.
    out : (m, 6R²) float32, optional
        Written into if given.
    template : (6R²,) bool, optional
        A row the rows are expected to be near (a hint for speed only: the result is the
        same).

    Returns
    -------
    (m, 6R²) float32
        Radians in [−π, π].
    """
    r = int(resolution)
    d = 6 * r * r
    visibility = np.ascontiguousarray(visibility, dtype=np.uint8)
    if visibility.ndim != 2 or visibility.shape[1] != d:
        raise ValueError(f"visibility must be (m, {d}) for R = {r}, got {visibility.shape}")
    if out is None:
        out = np.empty(visibility.shape, dtype=np.float32)
    members, centre, radius = _blocks(r)
    h = _half_pitch32(r)
    if template is not None:
        template = np.ascontiguousarray(template, dtype=np.uint8).ravel()
        if template.shape != (d,):
            raise ValueError(f"template must be ({d},) for R = {r}, got {template.shape}")
        if 0 < int(template.sum()) < d:  # a one-class template has no nearest other class
            from prtar.visibility._ssdf_kernel import rows_template

            tmpl, t_out, t_theta, t_near = _template(template.tobytes(), r)
            rest = np.zeros(len(visibility), dtype=np.uint8)
            rows_template(
                visibility,
                tmpl,
                t_out,
                t_theta,
                t_near,
                d // 4,
                _directions32(r),
                cube_neighbours(r),
                h,
                members,
                _tile_dirs(r),
                _tile_of(r),
                centre,
                radius,
                out,
                rest,
            )
            redo = np.nonzero(rest)[0]
            if len(redo):
                out[redo] = ssdf(visibility[redo], r)
            return out
    supers, s_centre, s_radius = _supers(r)
    _kernel()(
        visibility,
        _directions32(r),
        cube_neighbours(r),
        h,
        members,
        _tile_dirs(r),
        centre,
        radius,
        supers,
        s_centre,
        s_radius,
        out,
    )
    return out
