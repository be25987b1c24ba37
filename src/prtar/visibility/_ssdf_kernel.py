"""The compiled SSDF kernel (numba, cached on disk); see :mod:`prtar.visibility.ssdf`."""

import numba
import numpy as np


@numba.njit(nogil=True, fastmath=True, cache=True)
def max_dot(x, y, z, ox, oy, oz, cnt):  # pragma: no cover - compiled
    """max_j (x, y, z)·(ox, oy, oz)[j] over j < cnt (−2 when cnt = 0). Four independent
    running maxima: LLVM does not vectorise this reduction, so break its dependency chain
    (measured 2× faster than one accumulator)."""
    b0 = b1 = b2 = b3 = np.float32(-2.0)
    j = 0
    while j + 4 <= cnt:
        d0 = x * ox[j] + y * oy[j] + z * oz[j]
        d1 = x * ox[j + 1] + y * oy[j + 1] + z * oz[j + 1]
        d2 = x * ox[j + 2] + y * oy[j + 2] + z * oz[j + 2]
        d3 = x * ox[j + 3] + y * oy[j + 3] + z * oz[j + 3]
        b0 = d0 if d0 > b0 else b0
        b1 = d1 if d1 > b1 else b1
        b2 = d2 if d2 > b2 else b2
        b3 = d3 if d3 > b3 else b3
        j += 4
    best = max(max(b0, b1), max(b2, b3))
    while j < cnt:
        d = x * ox[j] + y * oy[j] + z * oz[j]
        best = d if d > best else best
        j += 1
    return best


@numba.njit(nogil=True, fastmath=True, cache=True)
def _near_and_filter(cx, cy, cz, radius, sx, sy, sz, cnt, dots, tx, ty, tz):
    """Dots of the centre to the cnt points (s*), then keep in t* those that can be the
    nearest of a texel within ``radius`` of the centre; returns the count kept."""
    best = np.float32(-2.0)
    for j in range(cnt):
        d = cx * sx[j] + cy * sy[j] + cz * sz[j]
        dots[j] = d
        if d > best:
            best = d
    best = min(max(best, np.float32(-1.0)), np.float32(1.0))
    # a texel t within `radius` of the centre has its nearest q at
    # ∠(centre, q) ≤ ∠(centre, t) + ∠(t, q) ≤ radius + (radius + ∠(centre, nearest))
    reach = np.arccos(best) + np.float32(2.0) * radius
    if reach >= np.float32(np.pi):
        threshold = np.float32(-2.0)
    else:
        threshold = np.cos(reach) - np.float32(1e-6)  # float32 slack: never drop the nearest
    kept = 0
    for j in range(cnt):
        if dots[j] >= threshold:
            tx[kept] = sx[j]
            ty[kept] = sy[j]
            tz[kept] = sz[j]
            kept += 1
    return kept


@numba.njit(nogil=True, fastmath=True, cache=True)
def rows(
    vis, dirs, nbr, h, tiles, tile_centre, tile_radius, supers, super_centre, super_radius, out
):  # pragma: no cover - compiled
    """Two-level pruned exact SSDF: super-tiles filter each class's boundary, tiles filter
    the super-tile's list, texels take the max dot over the tile's list."""
    m, d = vis.shape
    ns, ts = supers.shape
    bs = tiles.shape[1]
    bnd = np.empty((2, 3, d), dtype=np.float32)
    count = np.zeros(2, dtype=np.int64)
    dots = np.empty(d, dtype=np.float32)
    # 1-D views made once: slicing inside the loops costs a reference count per call
    l1x, l1y, l1z = np.empty(d, np.float32), np.empty(d, np.float32), np.empty(d, np.float32)
    l2x, l2y, l2z = np.empty(d, np.float32), np.empty(d, np.float32), np.empty(d, np.float32)
    b0x, b0y, b0z = bnd[0, 0], bnd[0, 1], bnd[0, 2]
    b1x, b1y, b1z = bnd[1, 0], bnd[1, 1], bnd[1, 2]
    for r in range(m):
        v = vis[r]
        count[0] = 0
        count[1] = 0
        for k in range(d):
            c = v[k]
            for n in range(nbr.shape[1]):
                if v[nbr[k, n]] != c:
                    i = count[c]
                    bnd[c, 0, i] = dirs[k, 0]
                    bnd[c, 1, i] = dirs[k, 1]
                    bnd[c, 2, i] = dirs[k, 2]
                    count[c] = i + 1
                    break
        for s in range(ns):
            for o in range(2):  # o: the class searched, for the texels of class 1 − o
                need = False
                for a in range(ts):
                    b = supers[s, a]
                    if b < 0:
                        continue
                    for t in range(bs):
                        k = tiles[b, t]
                        if k >= 0 and v[k] != o:
                            need = True
                if not need:
                    continue
                sign = np.float32(-1.0) if o else np.float32(1.0)
                cnt = count[o]
                if cnt == 0:
                    for a in range(ts):
                        b = supers[s, a]
                        if b < 0:
                            continue
                        for t in range(bs):
                            k = tiles[b, t]
                            if k >= 0 and v[k] != o:
                                out[r, k] = sign * np.float32(np.pi)
                    continue
                if o == 0:
                    sx, sy, sz = b0x, b0y, b0z
                else:
                    sx, sy, sz = b1x, b1y, b1z
                n1 = _near_and_filter(
                    super_centre[s, 0],
                    super_centre[s, 1],
                    super_centre[s, 2],
                    super_radius[s],
                    sx,
                    sy,
                    sz,
                    cnt,
                    dots,
                    l1x,
                    l1y,
                    l1z,
                )
                for a in range(ts):
                    b = supers[s, a]
                    if b < 0:
                        continue
                    need = False
                    for t in range(bs):
                        k = tiles[b, t]
                        if k >= 0 and v[k] != o:
                            need = True
                    if not need:
                        continue
                    n2 = _near_and_filter(
                        tile_centre[b, 0],
                        tile_centre[b, 1],
                        tile_centre[b, 2],
                        tile_radius[b],
                        l1x,
                        l1y,
                        l1z,
                        n1,
                        dots,
                        l2x,
                        l2y,
                        l2z,
                    )
                    for t in range(bs):
                        k = tiles[b, t]
                        if k < 0 or v[k] == o:
                            continue
                        best = max_dot(dirs[k, 0], dirs[k, 1], dirs[k, 2], l2x, l2y, l2z, n2)
                        best = min(max(best, np.float32(-1.0)), np.float32(1.0))
                        theta = np.arccos(best) - h[k]
                        out[r, k] = sign * min(theta, np.float32(np.pi))
