"""Compiled ray selection for :meth:`prtar.visibility.raycast.Occluder.visible` (numba).

One pass over (point, direction) pairs applies the tangent-plane, floor and
bounding-sphere-cone rules and writes the rays left to cast as float32 arrays, which the
numpy version built with several full-size temporaries (what that cost: docs/benchmarks.md,
"Visibility precompute").
"""

import numba
import numpy as np


@numba.njit(nogil=True, cache=True)
def select_rays(
    points,
    normals,
    use_normals,
    dirs,
    floor,
    cull,
    centre,
    radius,
    offset,
    open_,
    origins,
    ray_dirs,
    index,
):  # pragma: no cover - compiled
    """The rules' answer for every (point, direction) pair, and the rays left to cast.

    Parameters
    ----------
    points : (m, 3) float
        The receivers.
    normals : (m, 3) float
        Their unit normals (read only with ``use_normals``).
    use_normals : bool
        Apply the tangent-plane rule and offset the origins along the normal (else along
        each direction).
    dirs : (d, 3) float
        The directions.
    floor : bool
        Directions below the horizon are blocked (the floor).
    cull : bool
        Open, without a ray, a direction that misses the bounding sphere.
    centre : (3,) float
        The bounding sphere's centre.
    radius : float
        Its radius.
    offset : float
        The origins' offset, metres.
    open_ : (m, d) bool
        Written: the rules' answer (True: open unless a ray cast says otherwise).
    origins, ray_dirs : (cap, 3) float32
        Written: the rays to cast.
    index : (cap,) int
        Written: each ray's flat index into ``open_``.

    Returns
    -------
    int
        The number of rays written.
    """
    m, d = open_.shape
    count = 0
    for i in range(m):
        px, py, pz = points[i, 0], points[i, 1], points[i, 2]
        nx, ny, nz = 0.0, 0.0, 0.0
        if use_normals:
            nx, ny, nz = normals[i, 0], normals[i, 1], normals[i, 2]
        ax, ay, az = centre[0] - px, centre[1] - py, centre[2] - pz
        dist = np.sqrt(ax * ax + ay * ay + az * az)
        outside = cull and dist > radius
        cos_cone = 0.0
        if outside:
            cos_cone = np.sqrt(1.0 - (radius / dist) ** 2)
            ax, ay, az = ax / dist, ay / dist, az / dist
        if use_normals:
            ox, oy, oz = px + offset * nx, py + offset * ny, pz + offset * nz
        for j in range(d):
            dx, dy, dz = dirs[j, 0], dirs[j, 1], dirs[j, 2]
            if use_normals and dx * nx + dy * ny + dz * nz <= 0.0:
                open_[i, j] = False
                continue
            if floor and dz < 0.0:
                open_[i, j] = False
                continue
            open_[i, j] = True
            if outside and dx * ax + dy * ay + dz * az < cos_cone:
                continue  # misses the bounding sphere: open without a ray
            if not use_normals:
                ox, oy, oz = px + offset * dx, py + offset * dy, pz + offset * dz
            origins[count, 0] = ox
            origins[count, 1] = oy
            origins[count, 2] = oz
            ray_dirs[count, 0] = dx
            ray_dirs[count, 1] = dy
            ray_dirs[count, 2] = dz
            index[count] = i * d + j
            count += 1
    return count


@numba.njit(nogil=True, cache=True)
def select_hemisphere_rays(
    points, normals, dirs, solid, offset, floor, origins, ray_dirs, lengths, weights, owner, which
):  # pragma: no cover - compiled
    """The rays of ``prtar.visibility.bounce.bounce_weights``: from each point along every
    grid direction in front of its tangent plane, those below the horizon ending on the floor
    z = 0 when ``floor`` (the rest at infinity).

    Parameters
    ----------
    points : (m, 3) float
        The ray origins before the offset.
    normals : (m, 3) float
        Their unit normals.
    dirs : (l, 3) float
        The grid directions.
    solid : (l,) float
        Their solid angles.
    offset : float
        The origins' offset along the normal, metres.
    floor : bool
        Rays below the horizon end on the floor z = 0.
    origins, ray_dirs : (cap, 3) float32
        Written: the rays.
    lengths : (cap,) float32
        Written: each ray's length (inf: none).
    weights : (cap,) float64
        Written: the cosine-weighted solid angles.
    owner : (cap,) int64
        Written: the point each ray belongs to.
    which : (cap,) int64
        Written: its direction.

    Returns
    -------
    int
        The number of rays written.
    """
    m, l = points.shape[0], dirs.shape[0]
    count = 0
    for i in range(m):
        nx, ny, nz = normals[i, 0], normals[i, 1], normals[i, 2]
        ox, oy, oz = (
            points[i, 0] + offset * nx,
            points[i, 1] + offset * ny,
            points[i, 2] + offset * nz,
        )
        height = max(oz, 0.0)
        for j in range(l):
            dx, dy, dz = dirs[j, 0], dirs[j, 1], dirs[j, 2]
            cos = dx * nx + dy * ny + dz * nz
            if cos <= 0.0:
                continue
            origins[count, 0] = ox
            origins[count, 1] = oy
            origins[count, 2] = oz
            ray_dirs[count, 0] = dx
            ray_dirs[count, 1] = dy
            ray_dirs[count, 2] = dz
            if floor and dz < 0.0:
                lengths[count] = max(height / -dz, 1e-12)
            else:
                lengths[count] = np.inf
            weights[count] = cos * solid[j]
            owner[count] = i
            which[count] = j
            count += 1
    return count
