"""The compiled SSDF kernel (numba, cached on disk); see :mod:`prtar.visibility.ssdf`."""

import numba
import numpy as np


@numba.njit(nogil=True, fastmath=True, cache=True)
def tile_max_dot(tx, ty, tz, ox, oy, oz, cnt, best):  # pragma: no cover - compiled
    """best[t] = max_j (tx, ty, tz)[t]·(ox, oy, oz)[j] over j < cnt, for every texel t of a
    tile at once (−2 when cnt = 0): the inner loop runs over the tile's texels, with no
    reduction chain, so LLVM vectorises it (SIMD across texels)."""
    bs = tx.shape[0]
    for t in range(bs):
        best[t] = np.float32(-2.0)
    for j in range(cnt):
        qx, qy, qz = ox[j], oy[j], oz[j]
        for t in range(bs):
            dd = tx[t] * qx + ty[t] * qy + tz[t] * qz
            best[t] = dd if dd > best[t] else best[t]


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
def gather_boundary(v, nbr, dirs, bnd, count):  # pragma: no cover - compiled
    """Boundary texels of one visibility row: those with a neighbour of the other class.

    Their directions go to ``bnd[class, xyz, :count[class]]``, per class (0 occluded, 1 open).
    """
    count[0] = 0
    count[1] = 0
    for k in range(v.shape[0]):
        c = v[k]
        for n in range(nbr.shape[1]):
            if v[nbr[k, n]] != c:
                i = count[c]
                bnd[c, 0, i] = dirs[k, 0]
                bnd[c, 1, i] = dirs[k, 1]
                bnd[c, 2, i] = dirs[k, 2]
                count[c] = i + 1
                break


@numba.njit(nogil=True, fastmath=True, cache=True)
def rows(
    vis,
    dirs,
    nbr,
    h,
    tiles,
    tile_dirs,
    tile_centre,
    tile_radius,
    supers,
    super_centre,
    super_radius,
    out,
):  # pragma: no cover - compiled
    """Two-level pruned exact SSDF: super-tiles filter each class's boundary, tiles filter
    the super-tile's list, texels take the max dot over the tile's list."""
    m, d = vis.shape
    ns, ts = supers.shape
    bs = tiles.shape[1]
    bnd = np.empty((2, 3, d), dtype=np.float32)
    count = np.zeros(2, dtype=np.int64)
    dots = np.empty(d, dtype=np.float32)
    tbest = np.empty(bs, dtype=np.float32)
    # 1-D views made once: slicing inside the loops costs a reference count per call
    l1x, l1y, l1z = np.empty(d, np.float32), np.empty(d, np.float32), np.empty(d, np.float32)
    l2x, l2y, l2z = np.empty(d, np.float32), np.empty(d, np.float32), np.empty(d, np.float32)
    b0x, b0y, b0z = bnd[0, 0], bnd[0, 1], bnd[0, 2]
    b1x, b1y, b1z = bnd[1, 0], bnd[1, 1], bnd[1, 2]
    for r in range(m):
        v = vis[r]
        gather_boundary(v, nbr, dirs, bnd, count)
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
                    tile_max_dot(
                        tile_dirs[b, 0], tile_dirs[b, 1], tile_dirs[b, 2], l2x, l2y, l2z, n2, tbest
                    )
                    for t in range(bs):
                        k = tiles[b, t]
                        if k < 0 or v[k] == o:
                            continue
                        best = min(max(tbest[t], np.float32(-1.0)), np.float32(1.0))
                        theta = np.arccos(best) - h[k]
                        out[r, k] = sign * min(theta, np.float32(np.pi))


@numba.njit(nogil=True, fastmath=True, cache=True)
def rows_template(
    vis,
    tmpl,
    t_out,
    t_theta,
    t_near,
    limit,
    dirs,
    nbr,
    h,
    tiles,
    tile_dirs,
    tile_of,
    tile_centre,
    tile_radius,
    out,
    rest,
):  # pragma: no cover - compiled
    """Exact SSDF of rows that differ from a template row in few texels (module
    :mod:`prtar.visibility.ssdf`, "Template"). t_out (D,) the template's SSDF, t_theta (D,)
    its angle to the nearest other-class texel, t_near (D,) that texel. A row needing more
    than ``limit`` texels done from scratch is left to :func:`rows`: rest[r] = 1."""
    m, d = vis.shape
    bs = tiles.shape[1]
    nb = tiles.shape[0]
    # changed-set boundaries by template class, and the whole row's boundaries (for F)
    cb = np.empty((2, 3, d), dtype=np.float32)
    ccount = np.zeros(2, dtype=np.int64)
    bnd = np.empty((2, 3, d), dtype=np.float32)
    count = np.zeros(2, dtype=np.int64)
    redo = np.empty(d, dtype=np.int64)
    fmark = np.zeros(d, dtype=np.uint8)
    tile_has = np.zeros(nb, dtype=np.uint8)
    dots = np.empty(d, dtype=np.float32)
    tbest = np.empty(bs, dtype=np.float32)
    lx, ly, lz = np.empty(d, np.float32), np.empty(d, np.float32), np.empty(d, np.float32)
    for r in range(m):
        v = vis[r]
        changed = 0
        for k in range(d):
            if v[k] != tmpl[k]:
                changed += 1
        if changed == 0:
            for k in range(d):
                out[r, k] = t_out[k]
            continue
        # F: texels that changed, or whose template-nearest texel changed
        nf = 0
        for k in range(d):
            j = t_near[k]
            if v[k] != tmpl[k] or v[j] != tmpl[j]:
                if nf < limit:
                    redo[nf] = k
                nf += 1
        if nf > limit:
            rest[r] = 1
            continue
        # boundaries of S_c = {changed, template class c} (an 8-neighbour outside S_c)
        ccount[0] = 0
        ccount[1] = 0
        for k in range(d):
            c = tmpl[k]
            if v[k] == c:
                continue
            for n in range(nbr.shape[1]):
                j = nbr[k, n]
                if tmpl[j] != c or v[j] == tmpl[j]:
                    i = ccount[c]
                    cb[c, 0, i] = dirs[k, 0]
                    cb[c, 1, i] = dirs[k, 1]
                    cb[c, 2, i] = dirs[k, 2]
                    ccount[c] = i + 1
                    break
        # unchanged texels whose template-nearest is unchanged: min(θ_T, ∠ to S_c)
        for b in range(nb):
            for c in range(2):
                hit = False
                worst = np.float32(0.0)
                for t in range(bs):
                    k = tiles[b, t]
                    if k >= 0 and tmpl[k] == c:
                        hit = True
                        out[r, k] = t_out[k]
                        if t_theta[k] > worst:
                            worst = t_theta[k]
                cnt = ccount[c]
                if not hit or cnt == 0:
                    continue
                cx, cy, cz = tile_centre[b, 0], tile_centre[b, 1], tile_centre[b, 2]
                best = np.float32(-2.0)
                for j in range(cnt):
                    dd = cx * cb[c, 0, j] + cy * cb[c, 1, j] + cz * cb[c, 2, j]
                    dots[j] = dd
                    if dd > best:
                        best = dd
                best = min(max(best, np.float32(-1.0)), np.float32(1.0))
                near = np.arccos(best)
                rho = tile_radius[b]
                if near - rho > worst + np.float32(1e-5):  # no texel here gets nearer
                    continue
                reach = near + np.float32(2.0) * rho
                threshold = np.float32(-2.0)
                if reach < np.float32(np.pi):
                    threshold = np.cos(reach) - np.float32(1e-6)
                kept = 0
                for j in range(cnt):
                    if dots[j] >= threshold:
                        lx[kept] = cb[c, 0, j]
                        ly[kept] = cb[c, 1, j]
                        lz[kept] = cb[c, 2, j]
                        kept += 1
                sign = np.float32(1.0) if c else np.float32(-1.0)
                tile_max_dot(
                    tile_dirs[b, 0], tile_dirs[b, 1], tile_dirs[b, 2], lx, ly, lz, kept, tbest
                )
                for t in range(bs):
                    k = tiles[b, t]
                    if k < 0 or tmpl[k] != c:
                        continue
                    bd = min(max(tbest[t], np.float32(-1.0)), np.float32(1.0))
                    theta = min(np.arccos(bd), t_theta[k]) - h[k]
                    out[r, k] = sign * min(theta, np.float32(np.pi))
        # F texels from scratch against the whole row's boundary of the other class, pruned
        # per tile (as in rows)
        gather_boundary(v, nbr, dirs, bnd, count)
        for f in range(nf):
            fmark[redo[f]] = 1
            tile_has[tile_of[redo[f]]] = 1
        for b in range(nb):
            if not tile_has[b]:
                continue
            tile_has[b] = 0
            for o in range(2):  # o: the class searched, for F texels of class 1 − o
                need = False
                for t in range(bs):
                    k = tiles[b, t]
                    if k >= 0 and fmark[k] and v[k] != o:
                        need = True
                if not need:
                    continue
                sign = np.float32(-1.0) if o else np.float32(1.0)
                cnt = count[o]
                if cnt == 0:
                    for t in range(bs):
                        k = tiles[b, t]
                        if k >= 0 and fmark[k] and v[k] != o:
                            out[r, k] = sign * np.float32(np.pi)
                    continue
                kept = _near_and_filter(
                    tile_centre[b, 0],
                    tile_centre[b, 1],
                    tile_centre[b, 2],
                    tile_radius[b],
                    bnd[o, 0],
                    bnd[o, 1],
                    bnd[o, 2],
                    cnt,
                    dots,
                    lx,
                    ly,
                    lz,
                )
                tile_max_dot(
                    tile_dirs[b, 0], tile_dirs[b, 1], tile_dirs[b, 2], lx, ly, lz, kept, tbest
                )
                for t in range(bs):
                    k = tiles[b, t]
                    if k < 0 or not fmark[k] or v[k] == o:
                        continue
                    bd = min(max(tbest[t], np.float32(-1.0)), np.float32(1.0))
                    out[r, k] = sign * min(np.arccos(bd) - h[k], np.float32(np.pi))
        for f in range(nf):
            fmark[redo[f]] = 0
