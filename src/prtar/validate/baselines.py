"""The older methods prtar replaces, implemented honestly for the validation report.

Both return the renderer contract of ``docs/architecture.md``: ``color (h, w, 3)`` linear,
premultiplied by coverage, ``alpha (h, w)``, ``floor_ratio (h, w)`` (1 = unshadowed), with
``samples × samples`` stratified sub-pixel rays per pixel (a box filter, like the Mitsuba
export), primary visibility by Embree (``prtar.render.raster``) and occlusion by
``prtar.visibility.raycast.Occluder`` (mesh + the floor's lower hemisphere).

1. **Local illumination with point lights** (the thesis's ref. [13], Kanbara & Yokoya:
   light sources estimated from the captured environment, local illumination, shadows).
   The lights come from Debevec's median cut (2005): the equirect map is split recursively
   into ``2^k`` regions of equal energy (cutting the longer side, lengths measured on the
   sphere); each region becomes one directional light at its energy centroid carrying the
   region's whole power Φ = Σ L dω (RGB, W·sr⁻¹·m⁻² integrated: the light preserves the
   environment's energy exactly). Shading: L_o = Σ_k f(o, d_k) Φ_k max(0, n·d_k) V(x, d_k).
   Shadows are exact shadow rays per sub-pixel sample, i.e. a shadow map of infinite
   resolution and no bias: the baseline's hard shadows are its own, not an artefact.
2. **Low-frequency PRT** (Sloan, Kautz & Snyder 2002) with order-3 SH (l ≤ 2, 9 coefficients):
   light L_lm projected from the environment map by pixel quadrature; per vertex the
   diffuse transfer vector t_lm = ∫ V(ω) max(0, n·ω) Y_lm(ω) dω and, for glossy BRDFs, the
   transfer matrix T_ij = ∫ V Y_i Y_j dω (visible incident radiance L' = T L), both by
   quadrature over the cube-map directions with ray-cast visibility. Outgoing radiance:
   diffuse a/π · t·L; specular Σ_i (T L)_i b_i(o) with b_i(o) = ∫ Y_i f_s(o, ω) max(0, n·ω) dω
   (the exact BRDF projected for the vertex's view). Per-vertex results are interpolated
   (Gouraud), as in the paper; floor ratios come from transfer vectors on a floor grid,
   interpolated bilinearly, 1 outside it.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from prtar.lighting.sh import irradiance, project, sh_basis
from prtar.render.raster import MeshIntersector, floor_hits, interpolate
from prtar.sg import grids
from prtar.visibility.raycast import Occluder

#: SH order of the low-frequency baseline (Sloan 2002): 3 bands, 9 coefficients.
SH_ORDER = 3
#: Median-cut depth: 2^3 = 8 point lights.
MEDIAN_CUT_LEVELS = 3
#: Cube-map resolution of the SH transfer quadrature (6·R² directions).
TRANSFER_RESOLUTION = 24
#: Floor receiver grid for the SH floor ratio (points per side).
FLOOR_GRID = 64


@dataclass
class Rendering:
    """One renderer's output (contract of ``docs/architecture.md``) and its wall time."""

    color: np.ndarray
    alpha: np.ndarray
    floor_ratio: np.ndarray
    seconds: float = 0.0


# --------------------------------------------------------------------------- sampling


@dataclass
class SampleBuffer:
    """Sub-pixel camera rays and what they hit (pixel of each sample: ``pixel``)."""

    pixel: np.ndarray  # (s,) flat pixel index i·W + j
    origins: np.ndarray  # (s, 3)
    directions: np.ndarray  # (s, 3) unit
    hits: object  # prtar.render.raster.Hits on the object
    floor_points: np.ndarray  # (s, 3), NaN where the floor is not the first hit
    count: int  # samples per pixel


def sample_rays(camera, vertices: np.ndarray, faces: np.ndarray, samples: int) -> SampleBuffer:
    """``samples²`` stratified rays per pixel, traced against the mesh and the floor z = 0."""
    s = int(samples)
    offsets = (np.arange(s) + 0.5) / s - 0.5
    ou, ov = np.meshgrid(offsets, offsets, indexing="xy")
    v, u = np.meshgrid(np.arange(camera.height), np.arange(camera.width), indexing="ij")
    pu = (u.ravel()[:, None] + ou.ravel()[None]).ravel()
    pv = (v.ravel()[:, None] + ov.ravel()[None]).ravel()
    pixel = np.repeat(np.arange(camera.height * camera.width), s * s)
    origins, directions = camera.pixel_rays(np.stack([pu, pv], axis=-1))
    hits = MeshIntersector(vertices, faces).intersect(origins, directions)
    floor, t_floor = floor_hits(origins, directions)
    floor[hits.hit & (hits.distance < t_floor)] = np.nan
    return SampleBuffer(pixel, origins, directions, hits, floor, s * s)


def resolve(buf: SampleBuffer, camera, object_radiance: np.ndarray, floor_ratio: np.ndarray):
    """Box-filter samples into images.

    Parameters
    ----------
    buf : SampleBuffer
        The camera's samples and their hits.
    camera : prtar.render.camera.Camera
        The image's camera (its width and height).
    object_radiance : (m, 3) float
        For the samples that hit the object (``buf.hits.hit``).
    floor_ratio : (q,) float
        For the samples whose first hit is the floor.

    Returns
    -------
    color : (h, w, 3) float32
        Premultiplied by alpha.
    alpha : (h, w) float32
        The object's coverage.
    floor_ratio : (h, w) float32
        The mean ratio of each pixel's floor samples (1 where it has none).
    """
    n_px = camera.height * camera.width
    hit = buf.hits.hit
    color = np.zeros((n_px, 3))
    np.add.at(color, buf.pixel[hit], object_radiance)
    alpha = np.bincount(buf.pixel[hit], minlength=n_px).astype(float)
    on_floor = np.isfinite(buf.floor_points[:, 0])
    ratio_sum = np.bincount(buf.pixel[on_floor], weights=floor_ratio, minlength=n_px)
    ratio_n = np.bincount(buf.pixel[on_floor], minlength=n_px)
    # Pixels with no floor sample keep ratio 1 (the contract: 1 wherever no floor is seen).
    ratio = np.where(ratio_n > 0, ratio_sum / np.maximum(ratio_n, 1), 1.0)
    shape = (camera.height, camera.width)
    return (
        (color / buf.count).reshape(*shape, 3).astype(np.float32),
        (alpha / buf.count).reshape(shape).astype(np.float32),
        ratio.reshape(shape).astype(np.float32),
    )


def _object_samples(buf: SampleBuffer, vertices, faces, normals, uvs):
    points = interpolate(vertices, faces, buf.hits)
    n = interpolate(normals, faces, buf.hits)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    uv = None if uvs is None else interpolate(uvs, faces, buf.hits)
    views = -buf.directions[buf.hits.hit]
    return points, n, uv, views


# --------------------------------------------------------------------------- point lights


def median_cut_lights(environment: np.ndarray, levels: int = MEDIAN_CUT_LEVELS):
    """Debevec's median cut: ``2^levels`` directional lights carrying the map's energy.

    Parameters
    ----------
    environment : (H, W, 3) float
        prtar equirect radiance.
    levels : int
        Cuts; k = 2^levels lights.

    Returns
    -------
    directions : (k, 3) float
        Unit directions.
    power : (k, 3) float
        Σ_region L dω (so Σ power = ∫ L dω).
    """
    env = np.asarray(environment, dtype=float)
    h, w = env.shape[:2]
    omega = grids.equirect_solid_angles(h, w)
    energy = env * omega[..., None]  # (H, W, 3) radiance × solid angle
    lum = energy @ np.array([0.2126, 0.7152, 0.0722])
    dirs = grids.equirect_directions(h, w)
    row_sin = np.sin(np.pi * (np.arange(h) + 0.5) / h)
    regions = [(0, h, 0, w)]
    for _ in range(int(levels)):
        split = []
        for r0, r1, c0, c1 in regions:
            # Cut the side that is longer on the sphere: width shrinks by sin θ.
            height_len = (r1 - r0) / h * np.pi
            width_len = (c1 - c0) / w * 2.0 * np.pi * row_sin[r0:r1].max()
            block = lum[r0:r1, c0:c1]
            if width_len >= height_len and c1 - c0 > 1:
                cum = np.cumsum(block.sum(axis=0))
                cut = c0 + 1 + int(np.searchsorted(cum, cum[-1] / 2.0))
                cut = min(max(cut, c0 + 1), c1 - 1)
                split += [(r0, r1, c0, cut), (r0, r1, cut, c1)]
            elif r1 - r0 > 1:
                cum = np.cumsum(block.sum(axis=1))
                cut = r0 + 1 + int(np.searchsorted(cum, cum[-1] / 2.0))
                cut = min(max(cut, r0 + 1), r1 - 1)
                split += [(r0, cut, c0, c1), (cut, r1, c0, c1)]
            else:
                split.append((r0, r1, c0, c1))
        regions = split
    directions, power = [], []
    for r0, r1, c0, c1 in regions:
        wts = lum[r0:r1, c0:c1].ravel()
        d = dirs[r0:r1, c0:c1].reshape(-1, 3)
        centroid = (wts[:, None] * d).sum(0) if wts.sum() > 0 else d.mean(0)
        directions.append(centroid / max(np.linalg.norm(centroid), 1e-12))
        power.append(energy[r0:r1, c0:c1].reshape(-1, 3).sum(0))
    return np.array(directions), np.array(power)


def point_light_render(
    camera,
    vertices: np.ndarray,
    faces: np.ndarray,
    normals: np.ndarray,
    uvs: np.ndarray | None,
    material,
    environment: np.ndarray,
    *,
    levels: int = MEDIAN_CUT_LEVELS,
    samples: int = 2,
) -> Rendering:
    """Baseline 1 (module docstring): median-cut point lights, local shading, shadow rays.

    Parameters
    ----------
    camera : prtar.render.camera.Camera
        The view.
    vertices : (n, 3) float
        The placed mesh's vertices, world frame.
    faces : (f, 3) int
        Its triangles.
    normals : (n, 3) float
        Its vertex normals.
    uvs : (n, 2) float or None
        Its texture coordinates.
    material : prtar.materials.Material
        Its BRDF (``brdf(normals, views, incident, uv)``).
    environment : (H, W, 3) float
        prtar equirect radiance.
    levels : int
        Median-cut levels (2^levels lights).
    samples : int
        Samples per pixel side.

    Returns
    -------
    Rendering
        Colour, alpha, floor ratio and wall time.
    """
    t0 = time.perf_counter()
    light_dirs, power = median_cut_lights(environment, levels)
    buf = sample_rays(camera, vertices, faces, samples)
    occ = Occluder(vertices, faces, floor=True)
    points, n, uv, views = _object_samples(buf, vertices, faces, normals, uvs)
    radiance = np.zeros((len(points), 3))
    for start in range(0, len(points), 65536):
        sl = slice(start, start + 65536)
        vis = occ.visible(points[sl], light_dirs, n[sl])  # (m, k) (includes n·d > 0)
        cos = np.maximum(n[sl] @ light_dirs.T, 0.0)
        inc = np.broadcast_to(light_dirs, (len(vis), *light_dirs.shape))
        f = material.brdf(n[sl], views[sl], inc, None if uv is None else uv[sl])  # (m, k, 3)
        radiance[sl] = np.einsum("mk,mkc,kc->mc", vis * cos, f, power)
    fp = buf.floor_points[np.isfinite(buf.floor_points[:, 0])]
    up = np.broadcast_to([0.0, 0.0, 1.0], fp.shape)
    weight = np.maximum(light_dirs[:, 2], 0.0) * power.mean(axis=1)  # (k,) floor irradiance
    ratio = np.ones(len(fp))
    if weight.sum() > 0:
        for start in range(0, len(fp), 262144):
            sl = slice(start, start + 262144)
            vis = occ.visible(fp[sl], light_dirs, up[sl])
            ratio[sl] = (vis * weight).sum(1) / weight.sum()
    color, alpha, floor_ratio = resolve(buf, camera, radiance, ratio)
    return Rendering(color, alpha, floor_ratio, time.perf_counter() - t0)


# --------------------------------------------------------------------------- SH PRT


def sh_light(environment: np.ndarray, order: int = SH_ORDER) -> np.ndarray:
    """L_lm of the map by pixel quadrature.

    Parameters
    ----------
    environment : (H, W, 3) float
        prtar equirect radiance.
    order : int
        SH bands.

    Returns
    -------
    (order², 3) float
        The coefficients.
    """
    env = np.asarray(environment, dtype=float)
    h, w = env.shape[:2]
    return project(
        env.reshape(-1, 3),
        grids.equirect_directions(h, w).reshape(-1, 3),
        grids.equirect_solid_angles(h, w).ravel(),
        order,
    )


def _transfer_quadrature(resolution: int):
    dirs = grids.cube_directions(resolution).reshape(-1, 3)
    weights = grids.cube_solid_angles(resolution).ravel()
    return dirs, weights


def sh_transfer(
    occluder,
    points: np.ndarray,
    normals: np.ndarray | None,
    order: int = SH_ORDER,
    resolution: int = TRANSFER_RESOLUTION,
    matrix: bool = False,
    chunk: int = 512,
):
    """Per-point SH transfer by quadrature with ray-cast visibility.

    Parameters
    ----------
    occluder : prtar.visibility.raycast.Occluder
        The object's ray caster.
    points : (n, 3) float
        The points (vertices or floor receivers).
    normals : (n, 3) float or None
        Their normals (for the floor: +Z).
    order : int
        SH bands.
    resolution : int
        The quadrature's direction grid R.
    matrix : bool
        Also return the transfer matrices.
    chunk : int
        Points at a time.

    Returns
    -------
    t : (n, order²) float
        ∫ V max(0, n·ω) Y dω.
    T : (n, order², order²) float
        ∫ V Y_i Y_j dω (V includes the tangent-plane rule); only with ``matrix``.
    """
    dirs, weights = _transfer_quadrature(resolution)
    basis = sh_basis(dirs, order)  # (d, c)
    c = order * order
    t = np.zeros((len(points), c))
    T = np.zeros((len(points), c, c)) if matrix else None
    for start in range(0, len(points), chunk):
        sl = slice(start, start + chunk)
        vis = occluder.visible(points[sl], dirs, normals[sl]).astype(float)  # (m, d)
        cos = np.maximum(normals[sl] @ dirs.T, 0.0)
        t[sl] = (vis * cos * weights) @ basis
        if matrix:
            T[sl] = np.einsum("md,di,dj->mij", vis * weights, basis, basis, optimize=True)
    return (t, T) if matrix else t


def sh_specular_vectors(
    material,
    normals,
    views,
    uvs,
    order: int = SH_ORDER,
    resolution: int = TRANSFER_RESOLUTION,
    chunk: int = 256,
):
    """b_i(o) = ∫ Y_i(ω) (f(o, ω) − a/π) max(0, n·ω) dω: the BRDF's non-diffuse part projected.

    Parameters
    ----------
    material : prtar.materials.Material
        The BRDF f and its diffuse albedo a.
    normals, views : (n, 3) float
        Unit normals and view directions o.
    uvs : (n, 2) float or None
        Texture coordinates.
    order : int
        SH bands.
    resolution : int
        The quadrature's direction grid R.
    chunk : int
        Points at a time.

    Returns
    -------
    (n, order², 3) float
        The vectors.
    """
    dirs, weights = _transfer_quadrature(resolution)
    basis = sh_basis(dirs, order)
    out = np.zeros((len(normals), order * order, 3))
    albedo = material.diffuse_albedo(uvs, len(normals))
    for start in range(0, len(normals), chunk):
        sl = slice(start, start + chunk)
        n = normals[sl]
        inc = np.broadcast_to(dirs, (len(n), *dirs.shape))
        f = material.brdf(n, views[sl], inc, None if uvs is None else uvs[sl])  # (m, d, 3)
        cos = np.maximum(n @ dirs.T, 0.0)
        spec = f - (albedo[sl] / np.pi)[:, None, :] * (cos > 0)[..., None]
        out[sl] = np.einsum("mdc,md,d,di->mic", spec, cos, weights, basis, optimize=True)
    return out


def sh_prt_render(
    camera,
    vertices: np.ndarray,
    faces: np.ndarray,
    normals: np.ndarray,
    uvs: np.ndarray | None,
    material,
    environment: np.ndarray,
    *,
    glossy: bool = True,
    samples: int = 2,
    order: int = SH_ORDER,
    resolution: int = TRANSFER_RESOLUTION,
    floor_half_size: float | None = None,
) -> Rendering:
    """Baseline 2 (module docstring): Sloan 2002 order-3 SH PRT, per vertex, Gouraud."""
    t0 = time.perf_counter()
    vertices = np.asarray(vertices, dtype=float)
    normals = np.asarray(normals, dtype=float)
    light = sh_light(environment, order)  # (c, 3)
    occ = Occluder(vertices, faces, floor=True)
    albedo = material.diffuse_albedo(uvs, len(vertices))
    if glossy:
        t, T = sh_transfer(occ, vertices, normals, order, resolution, matrix=True)
        views = camera.centre - vertices
        views /= np.linalg.norm(views, axis=1, keepdims=True)
        b = sh_specular_vectors(material, normals, views, uvs, order, resolution)
        visible_light = np.einsum("nij,jc->nic", T, light)
        specular = np.einsum("nic,nic->nc", visible_light, b)
    else:
        t = sh_transfer(occ, vertices, normals, order, resolution)
        specular = 0.0
    vertex_radiance = np.maximum(albedo / np.pi * (t @ light) + specular, 0.0)

    buf = sample_rays(camera, vertices, faces, samples)
    radiance = interpolate(vertex_radiance, faces, buf.hits)

    # Floor receivers: a grid around the object; ratio = (t_occluded · L) / (t_open · L).
    if floor_half_size is None:
        lo, hi = vertices.min(0), vertices.max(0)
        floor_half_size = float(max(np.abs(lo[:2]).max(), np.abs(hi[:2]).max()) + 4 * hi[2])
    g = np.linspace(-floor_half_size, floor_half_size, FLOOR_GRID)
    gx, gy = np.meshgrid(g, g, indexing="xy")
    grid = np.stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)], axis=-1)
    up = np.broadcast_to([0.0, 0.0, 1.0], grid.shape).copy()
    t_floor = sh_transfer(occ, grid, up, order, resolution)

    open_e = irradiance(light, up[:1]).mean()  # unoccluded upper hemisphere, same SH light
    lit = (t_floor @ light).mean(axis=1)
    ratio_grid = np.clip(lit / open_e, 0.0, None).reshape(FLOOR_GRID, FLOOR_GRID)
    fp = buf.floor_points[np.isfinite(buf.floor_points[:, 0])]
    ratio = _bilinear_grid(ratio_grid, g, fp[:, 0], fp[:, 1])
    color, alpha, floor_ratio = resolve(buf, camera, radiance, ratio)
    return Rendering(color, alpha, floor_ratio, time.perf_counter() - t0)


def _bilinear_grid(values: np.ndarray, axis: np.ndarray, x: np.ndarray, y: np.ndarray):
    """Bilinear lookup in a square grid ``values[iy, ix]`` over ``axis``; 1 outside it."""
    n = len(axis)
    fx = (x - axis[0]) / (axis[-1] - axis[0]) * (n - 1)
    fy = (y - axis[0]) / (axis[-1] - axis[0]) * (n - 1)
    inside = (fx >= 0) & (fx <= n - 1) & (fy >= 0) & (fy <= n - 1)
    ix = np.clip(np.floor(fx).astype(int), 0, n - 2)
    iy = np.clip(np.floor(fy).astype(int), 0, n - 2)
    ax, ay = np.clip(fx - ix, 0, 1), np.clip(fy - iy, 0, 1)
    v = (
        values[iy, ix] * (1 - ax) * (1 - ay)
        + values[iy, ix + 1] * ax * (1 - ay)
        + values[iy + 1, ix] * (1 - ax) * ay
        + values[iy + 1, ix + 1] * ax * ay
    )
    return np.where(inside, v, 1.0)
