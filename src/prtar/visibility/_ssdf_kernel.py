"""The compiled SSDF kernel (numba, cached on disk); see :mod:`prtar.visibility.ssdf`."""

import numba
import numpy as np


@numba.njit(nogil=True, fastmath=True, cache=True)
def max_dot(x, y, z, ox, oy, oz, cnt):  # pragma: no cover - compiled
    best = np.float32(-2.0)
    for j in range(cnt):
        dot = x * ox[j] + y * oy[j] + z * oz[j]
        if dot > best:
            best = dot
    return best


@numba.njit(nogil=True, fastmath=True, cache=True)
def rows(vis, dirs, nbr, h, members, centre, radius, out):  # pragma: no cover - compiled
    m, d = vis.shape
    nb, bs = members.shape
    # boundary texels of each class, structure-of-arrays
    bnd = np.empty((2, 3, d), dtype=np.float32)
    count = np.zeros(2, dtype=np.int64)
    # the candidates kept for one tile
    cand = np.empty((3, d), dtype=np.float32)
    slack = np.float32(1e-6)  # float32 rounding: never prune a true nearest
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
        for b in range(nb):
            for o in range(2):  # o: the class searched, for the tile's texels of 1 − o
                need = False
                for t in range(bs):
                    k = members[b, t]
                    if k >= 0 and v[k] != o:
                        need = True
                if not need:
                    continue
                sign = np.float32(-1.0) if o else np.float32(1.0)
                cnt = count[o]
                if cnt == 0:
                    for t in range(bs):
                        k = members[b, t]
                        if k >= 0 and v[k] != o:
                            out[r, k] = sign * np.float32(np.pi)
                    continue
                ox, oy, oz = bnd[o, 0], bnd[o, 1], bnd[o, 2]
                cx, cy, cz = centre[b, 0], centre[b, 1], centre[b, 2]
                near = min(max(max_dot(cx, cy, cz, ox, oy, oz, cnt), -1.0), 1.0)
                # a texel's nearest q has ∠(centre, q) ≤ ∠(centre, nearest) + 2 radius
                reach = np.arccos(near) + np.float32(2.0) * radius[b]
                floor_cos = np.float32(-2.0) if reach >= np.pi else np.cos(reach) - slack
                kept = 0
                for j in range(cnt):
                    if cx * ox[j] + cy * oy[j] + cz * oz[j] >= floor_cos:
                        cand[0, kept] = ox[j]
                        cand[1, kept] = oy[j]
                        cand[2, kept] = oz[j]
                        kept += 1
                for t in range(bs):
                    k = members[b, t]
                    if k < 0 or v[k] == o:
                        continue
                    best = max_dot(
                        dirs[k, 0], dirs[k, 1], dirs[k, 2], cand[0], cand[1], cand[2], kept
                    )
                    best = min(max(best, np.float32(-1.0)), np.float32(1.0))
                    theta = np.arccos(best) - h[k]
                    out[r, k] = sign * min(theta, np.float32(np.pi))
