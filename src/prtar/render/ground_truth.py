"""Ground truth by brute force: the rendering equation by quadrature over the sphere, with
*raw* ray-cast visibility at the actual shading points and the analytic BRDF, against the
light's source environment map — no SG, no SSDF, no PCA (docs/method.md §5's approximations are what
this measures).

For a surface point x with normal n and view o, over quadrature directions v_k with solid
angles w_k (an equirectangular grid, ``quadrature = (H, W)``) and radiance L_k (the
environment averaged over each quadrature pixel, weighted by solid angle, so ∫ L dω is kept):

    diffuse(x)  = a/π · Σ_k L_k V(x, v_k) max(0, n·v_k) w_k
    specular(x) = Σ_k (ρ(o, v_k) − a/π) L_k V(x, v_k) max(0, n·v_k) w_k

with V from ``prtar.visibility.raycast.Occluder`` (tangent plane closed, the floor z = 0 closing
the lower hemisphere, Embree occlusion rays against the mesh) and ρ = ``material.brdf``. A
floor point's shadow ratio is, per colour channel,

    ratio(x) = Σ_k L_k V_obj(x, v_k) max(0, v_k,z) w_k / Σ_k L_k max(0, v_k,z) w_k,

V_obj the object's occlusion alone. The ratio is computed
wherever the floor is seen (the PRT ratio is 1 off its receiver grid; that is part of its
error). Pixels, samples and outputs are those of ``prtar.render.reference``.

Resolution: a quadrature pixel of the default 64 × 128 grid spans 2.8°, so lobes sharper than
λ ≈ 400 (a Blinn-Phong exponent of a few hundred) are under-resolved: use a finer grid for
sharp highlights. Cost: H·W rays per shading point.
"""

from __future__ import annotations

import numpy as np

from prtar.lighting.envmap import downsample_equirect, sample_equirect
from prtar.render import reference
from prtar.render.camera import Camera
from prtar.sg import grids
from prtar.visibility.raycast import Occluder

#: Default quadrature grid (H, W), equirectangular.
QUADRATURE = (64, 128)
#: Shading points per batch of ray casts (each casts H·W rays).
POINTS_PER_BATCH = 64


def environment_quadrature(environment: np.ndarray, height: int, width: int):
    """Directions, solid angles and radiance of the quadrature grid.

    Parameters
    ----------
    environment : (He, We, 3) float
        Equirectangular radiance.
    height, width : int
        The grid; it must divide the map evenly, or the map is sampled bilinearly at the
        grid's pixel centres instead.

    Returns
    -------
    directions : (k, 3) float
        Unit directions, k = height · width.
    weights : (k,) float
        Solid angles, steradians.
    radiance : (k, 3) float
        The map's radiance there.
    """
    env = np.asarray(environment, dtype=np.float32)
    he, we = env.shape[:2]
    dirs = grids.equirect_directions(height, width)
    if he % height == 0 and we % width == 0 and he // height == we // width:
        radiance = downsample_equirect(env, he // height)
    else:
        radiance = sample_equirect(env, dirs)
    weights = grids.equirect_solid_angles(height, width)
    return dirs.reshape(-1, 3), weights.reshape(-1), np.asarray(radiance, float).reshape(-1, 3)


def shade_points(
    occluder,
    positions: np.ndarray,
    normals: np.ndarray,
    views: np.ndarray,
    uvs: np.ndarray | None,
    material,
    directions: np.ndarray,
    weights: np.ndarray,
    radiance: np.ndarray,
    shading_normals: np.ndarray | None = None,
) -> dict[str, np.ndarray]:
    """Ground-truth diffuse and specular radiance of surface points (module docstring).

    Parameters
    ----------
    occluder : prtar.visibility.raycast.Occluder
        The object's ray caster.
    positions, normals, views : (m, 3) float
        The points, their geometric normals and unit view directions.
    uvs : (m, 2) float or None
        Texture coordinates.
    material : prtar.materials.Material
        The BRDF.
    directions : (k, 3) float
        The quadrature's directions (:func:`environment_quadrature`).
    weights : (k,) float
        Their solid angles.
    radiance : (k, 3) float
        The light's radiance along them.
    shading_normals : (m, 3) float, optional
        Normal-mapped normals for the cosine and the BRDF (the geometric ``normals`` still
        close the tangent plane); None = ``normals``.

    Returns
    -------
    dict of str to (m, 3) float
        ``diffuse``, ``specular`` and ``color``.
    """
    m = len(positions)
    shading_normals = normals if shading_normals is None else shading_normals
    out = {key: np.zeros((m, 3)) for key in ("diffuse", "specular", "color")}
    for start in range(0, m, POINTS_PER_BATCH):
        sl = slice(start, min(start + POINTS_PER_BATCH, m))
        visible = occluder.visible(positions[sl], directions, normals[sl])  # (b, k)
        n = shading_normals[sl]
        cosine = np.maximum(n @ directions.T, 0.0) * visible * weights  # (b, k)
        uv = None if uvs is None else uvs[sl]
        albedo = np.asarray(material.diffuse_albedo(uv, len(n)), dtype=float).reshape(-1, 3)
        irradiance = cosine @ radiance  # (b, 3)
        out["diffuse"][sl] = albedo / np.pi * irradiance
        b = len(n)
        incident = np.broadcast_to(directions, (b, *directions.shape))
        rho = np.asarray(material.brdf(n, views[sl], incident, uv), dtype=float)  # (b, k, 3)
        specular = rho - albedo[:, None, :] / np.pi
        out["specular"][sl] = np.einsum("bk,bkc,kc->bc", cosine, specular, radiance)
    # glTF emission: radiance leaving the surface by itself, in neither diffuse nor specular
    emitted = np.asarray(material.emission(uvs, m), dtype=float).reshape(m, 3)
    out["color"] = out["diffuse"] + out["specular"] + emitted
    return out


def floor_ratio_points(occluder, points: np.ndarray, directions, weights, radiance):
    """Ground-truth RGB shadow ratio at floor points.

    Parameters
    ----------
    occluder : prtar.visibility.raycast.Occluder
        The object's ray caster.
    points : (m, 3) float
        Floor points.
    directions, weights, radiance
        The quadrature (:func:`environment_quadrature`).

    Returns
    -------
    (m, 3) float
        The ratio.
    """
    m = len(points)
    if m == 0:
        return np.ones((0, 3))
    cosine = (np.maximum(directions[:, 2], 0.0) * weights)[:, None] * radiance  # (k, 3)
    up = np.broadcast_to([0.0, 0.0, 1.0], (m, 3))
    ratio = np.ones((m, 3))
    total = cosine.sum(axis=0)
    lit = total > 0
    for start in range(0, m, POINTS_PER_BATCH):
        sl = slice(start, min(start + POINTS_PER_BATCH, m))
        visible = occluder.visible(points[sl], directions, up[sl]).astype(np.float64)
        ratio[sl, lit] = (visible @ cosine)[:, lit] / total[lit]
    return ratio


def render(
    asset,
    light,
    material,
    camera: Camera,
    samples: int = 1,
    quadrature: tuple[int, int] = QUADRATURE,
    progress=None,
) -> dict[str, np.ndarray]:
    """Ground-truth images of the scene ``prtar.render.reference.render`` draws, term by term.

    Parameters
    ----------
    asset : prtar.visibility.Asset
        The object.
    light : prtar.lighting.light.Light
        The light (its environment map is the truth's).
    material : prtar.materials.Material
        The object's material.
    camera : Camera
        The view.
    samples : int
        Samples per pixel side.
    quadrature : (2,) int
        The environment quadrature's (height, width).
    progress : callable(done, total), optional
        Called as pixels are shaded.

    Returns
    -------
    dict of str to float32 images
        ``color``, ``diffuse``, ``specular`` (h, w, 3) premultiplied, ``alpha`` (h, w),
        ``floor_ratio`` (h, w, 3).
    """
    scene = reference.Scene.from_asset(asset, material)
    scene.ensure_tangents(material)
    # the floor closes the lower hemisphere unless the asset was precomputed without one
    has_floor = bool((getattr(asset, "info", None) or {}).get("floor", True))
    occluder = Occluder(scene.vertices, scene.faces, floor=has_floor)
    dirs, weights, radiance = environment_quadrature(light.environment, *quadrature)
    h, w = camera.height, camera.width
    pixels, pixel_of = reference.sample_pixels(w, h, samples)
    origins, directions = camera.pixel_rays(pixels)
    frag = reference.fragments(scene, origins, directions)
    keys = ("color", "diffuse", "specular")
    sums = {k: np.zeros((h * w, 3)) for k in keys}
    shaded = {k: np.zeros((len(frag.normals), 3)) for k in keys}
    for rows, mat in reference.by_part(scene, frag, material):  # each part its own material
        uvs = None if frag.uvs is None else frag.uvs[rows]
        mapped = None
        if frag.tangents is not None and getattr(mat, "normal_texture", None) is not None:
            mapped = mat.shading_normals(frag.normals[rows], frag.tangents[rows], uvs)
        part = shade_points(
            occluder,
            frag.positions[rows],
            frag.normals[rows],
            frag.views[rows],
            uvs,
            mat,
            dirs,
            weights,
            radiance,
            mapped,
        )
        for k in keys:
            shaded[k][rows] = part[k]
    owner = pixel_of[frag.on_object]
    for k in keys:
        np.add.at(sums[k], owner, shaded[k])
    coverage = np.bincount(owner, minlength=h * w).astype(float)
    ratio = np.ones((len(pixels), 3))
    if has_floor:
        ratio[frag.on_floor] = floor_ratio_points(
            occluder, frag.floor_points, dirs, weights, radiance
        )
    ratio_sum = np.stack(
        [np.bincount(pixel_of, weights=ratio[:, c], minlength=h * w) for c in range(3)], axis=1
    )
    if progress is not None:
        progress(len(pixels), len(pixels))
    return reference.resolve(sums, coverage, ratio_sum, float(int(samples) ** 2), w, h)


def psnr(estimate: np.ndarray, reference_image: np.ndarray, mask: np.ndarray | None = None):
    """Peak signal-to-noise ratio (dB) with the reference's maximum as the peak, and the max
    absolute error, over ``mask`` (all pixels when None).

    Parameters
    ----------
    estimate, reference_image : (h, w, ...) float
        The images.
    mask : (h, w) bool, optional
        The pixels compared.

    Returns
    -------
    psnr : float
        dB.
    max_error : float
        The largest absolute difference.
    """
    est = np.asarray(estimate, dtype=float)
    ref = np.asarray(reference_image, dtype=float)
    if mask is not None:
        est, ref = est[mask], ref[mask]
    err = est - ref
    mse = float(np.mean(err**2)) if err.size else 0.0
    peak = float(np.max(np.abs(ref))) if ref.size else 0.0
    value = np.inf if mse == 0 else 10.0 * np.log10(peak**2 / mse) if peak > 0 else -np.inf
    return value, float(np.max(np.abs(err))) if err.size else 0.0
