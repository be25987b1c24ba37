"""Global illumination: the light the floor and the object bounce, gathered per light update.

The direct light is what the renderers shade per pixel (the SSDF lobes and the SH transfer,
``prtar.render.shading``). A real floor of albedo ρ_f and a diffuse object of albedo a add
three paths of indirect light, all through weights the precompute stores in the asset
(``prtar.visibility.bounce``, ``prtar.visibility.floor.floor_pass``; docs/method.md,
"Global illumination"):

- the floor onto the object: W[x, c], the cosine-weighted solid angle of floor cell c seen
  from vertex x, times the cell's radiance L_f = ρ_f/π · E · r (E the floor's unshadowed
  irradiance, r its RGB ratio);
- the object onto itself: F[x, y], the cosine-weighted solid angle with which vertex x sees
  the surface around vertex y, times that surface's radiance L_o(y) = a(y)/π · E_o(y) + e(y)
  (E_o its irradiance, direct and indirect; e its glTF emission);
- the object onto the floor: G[x, y], the same from floor receiver x, which adds
  (G L_o)[x] / E to the receiver's ratio (differential rendering, Debevec 1998: the ratio
  is the floor's radiance with the object over its radiance without it, and may exceed 1
  beside a bright object).

The paths feed each other, so they are gathered together, one bounce per step (a Jacobi
iteration of the radiosity equations restricted to the object's vertices and the floor):

    r₀ = r_d,  E₀ = E_d
    r_k = r_d + G L_o(E_{k−1}) / E
    E_k = E_d + W L_f(r_k) + F L_o(E_{k−1})

after ``bounces`` steps the object's irradiance is E_k and the floor's ratio r_{k+1}. Each
step adds one more bounce; the light left out after k steps is the geometric tail of the
series, which a furnace test measures (tests/render/test_indirect.py). The paths carry the
object's radiance as if it were diffuse (:func:`vertex_albedo`): its reflected energy, not
its direction, so a glossy object's mirror image of itself is not gathered (docs/accuracy.md,
"Global illumination").

The direct irradiance E_d at the vertices is the renderers' own diffuse term evaluated at
each vertex (:func:`vertex_direct`), so the bounce sees the same shadows the pixels show.

The specular lobes reflect the floor too: the part of each lobe below the horizon sees the
floor's mean radiance as the object sees it (``Indirect.floor_radiance``, the W-weighted mean
of L_f), so a metal's lower half mirrors a lit floor, not a black one
(``shading.specular_radiance``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from prtar.materials.parts import Parts
from prtar.render import shading
from prtar.render.geometry import asset_mesh, world_sh_transfer, world_to_local_rotation
from prtar.sg import core as sgc
from prtar.visibility import floor

#: Bounces gathered by default (docs/accuracy.md, "Global illumination": what each bounce
#: adds on the sample models; the furnace's tail after two is the albedo-weighted square of
#: the closed fraction of the sphere).
DEFAULT_BOUNCES = 2


@dataclass(frozen=True)
class Indirect:
    """The indirect light of one light on one asset.

    Attributes
    ----------
    vertex : (n, 3) float or None
        The irradiance the floor and the object add at every vertex; the renderers add it
        to the diffuse term as they add the SH residual (None: none).
    floor_ratio : (p, 3) float32
        The receivers' RGB ratio with the object's light on the floor (≥ 0; may exceed 1).
    floor_radiance : (3,) float or None
        The floor's mean radiance as the object sees it (W-weighted over every vertex): what
        the specular lobes below the horizon reflect (``shading.specular_radiance``).
    """

    vertex: np.ndarray | None
    floor_ratio: np.ndarray | None
    floor_radiance: np.ndarray | None = None


def vertex_albedo(asset, material, count: int) -> tuple[np.ndarray, np.ndarray]:
    """The albedo the bounce paths carry and the emission at every vertex, each part with
    its material.

    The albedo is the diffuse albedo plus the specular lobes' reflectance seen along the
    normal, Σ_k μ_k ∫G_k (a metal's F0, a dielectric's few per cent), clipped to 1: the paths
    carry the object's radiance as if it were diffuse, so its total reflected energy, not its
    direction, reaches the floor and the object's other parts.

    Parameters
    ----------
    asset : the asset (its uvs)
    material : a Material or a ``prtar.materials.parts.Parts``
    count : int
        The vertex count n.

    Returns
    -------
    albedo : (n, 3) float
        a, in [0, 1] (textures sampled at each vertex's uv).
    emission : (n, 3) float
        e, the emitted radiance.
    """
    uvs = getattr(asset, "uvs", None)
    uvs = None if uvs is None else np.asarray(uvs, dtype=float)
    albedo, emission = np.zeros((count, 3)), np.zeros((count, 3))
    if isinstance(material, Parts):
        pieces = [
            (int(a), int(b), m)
            for (a, b), m in zip(material.vertices, material.materials, strict=True)
        ]
    else:
        pieces = [(0, count, material)]
    _, _, normals, _ = asset_mesh(asset)
    for start, stop, part in pieces:
        uv = None if uvs is None else uvs[start:stop]
        albedo[start:stop] = np.asarray(part.diffuse_albedo(uv, stop - start), float)
        n = normals[start:stop]
        _, sharpness, amplitude = part.specular_lobes(n, n, uv)
        if np.size(sharpness):
            albedo[start:stop] += np.einsum(
                "mk,mkc->mc", sgc.unit_integral(np.asarray(sharpness, float)), amplitude
            )
        emission[start:stop] = np.asarray(part.emission(uv, stop - start), float)
    return np.clip(albedo, 0.0, 1.0), emission


def vertex_direct(asset, light, cosine=shading.DEFAULT_COSINE, ssdf=None) -> np.ndarray:
    """The direct diffuse irradiance R_d at every vertex, as the renderers shade it.

    Parameters
    ----------
    asset : the asset (its PCA coefficients as the renderer truncated them)
    light : the Light as the renderer shades it (split, ``prtar.render.hybrid``)
    cosine : the diffuse cosine's model
    ssdf : shading.SSDFTexture, optional
        The asset's, when the caller has it (world lookups).

    Returns
    -------
    (n, 3) float
    """
    _, _, normals, _ = asset_mesh(asset)
    if ssdf is None:
        ssdf = shading.SSDFTexture.from_pca(asset.ssdf_mean, asset.ssdf_basis, asset.resolution)
        rotation = world_to_local_rotation(asset)
        if not np.allclose(rotation, np.eye(3)):
            ssdf.world_to_local = rotation
    return shading.diffuse_transfer(
        normals,
        ssdf,
        np.asarray(asset.coefficients, dtype=np.float32),
        light.lobes,
        cosine,
        world_sh_transfer(asset),
        getattr(light, "residual_sh", None),
    )


def gather(
    direct: np.ndarray,
    albedo: np.ndarray,
    emission: np.ndarray,
    bounces: int,
    object_weights=None,
    floor_weights=None,
    floor_object=None,
    ratio: np.ndarray | None = None,
    irradiance: np.ndarray | None = None,
    floor_radiance=None,
) -> tuple[np.ndarray, np.ndarray | None]:
    """The iteration of the module docstring.

    Parameters
    ----------
    direct : (n, 3) float
        E_d, the vertices' direct irradiance.
    albedo, emission : (n, 3) float
        a and e at the vertices.
    bounces : int
        Steps (≥ 0).
    object_weights : sparse (n, n), optional
        F (None: no interreflection).
    floor_weights : sparse (n, c), optional
        W (None: a black floor).
    floor_object : sparse (p, n), optional
        G (None: the object does not light the floor).
    ratio : (p, 3) float, optional
        r_d, the receivers' direct ratio (with ``floor_object`` or ``floor_weights``).
    irradiance : (3,) float, optional
        E, the floor's unshadowed irradiance.
    floor_radiance : callable, optional
        ratio (p, 3) → L_f (c, 3), with ``floor_weights``.

    Returns
    -------
    E : (n, 3) float
        The vertices' irradiance after ``bounces`` steps.
    ratio : (p, 3) float or None
        The receivers' ratio with the object's light (None without ``ratio``).
    """
    direct = np.asarray(direct, dtype=float)
    reflect = np.asarray(albedo, dtype=float) / np.pi
    emission = np.asarray(emission, dtype=float)
    total = direct
    e = None if irradiance is None else np.asarray(irradiance, dtype=float)
    safe = None if e is None else np.where(e > 0, e, np.inf)

    def floor_ratio(radiance):
        if ratio is None:
            return None
        if floor_object is None or safe is None:
            return np.asarray(ratio, dtype=float)
        return np.asarray(ratio, dtype=float) + np.asarray(floor_object @ radiance) / safe

    for _ in range(int(bounces)):
        radiance = reflect * total + emission
        step = direct.copy()
        if floor_weights is not None and floor_radiance is not None:
            step += shading.floor_bounce(floor_weights, floor_radiance(floor_ratio(radiance)))
        if object_weights is not None:
            step += np.asarray(object_weights @ radiance)
        total = step
    return total, floor_ratio(reflect * total + emission)


def floor_cells(asset, ratio, irradiance, albedo, buried=None) -> np.ndarray:
    """L_f of the asset's floor cells (``shading.floor_cell_radiance`` on its receivers).

    Parameters
    ----------
    asset : the asset (its receivers and ``floor_bounce_stride``)
    ratio : (p, 3) float
        The receivers' ratio.
    irradiance : (3,) float
        The floor's unshadowed irradiance E.
    albedo : (3,) float
        ρ_f.
    buried : (p,) bool, optional
        The receivers under the object's foot (``prtar.visibility.floor.buried``; None:
        found from the asset's occlusion runs).

    Returns
    -------
    (cells + 1, 3) float
    """
    if buried is None:
        buried = floor.buried(asset.floor_run_indptr, asset.floor_runs, asset.resolution)
    return shading.floor_cell_radiance(
        ratio, irradiance, albedo, asset.floor_points, asset.floor_shape,
        asset.floor_bounce_stride, buried,
    )  # fmt: skip


def solve(
    asset,
    light,
    material,
    floor_albedo,
    bounces: int = DEFAULT_BOUNCES,
    cosine=shading.DEFAULT_COSINE,
    ssdf=None,
    lighting=None,
) -> Indirect:
    """The indirect light of ``light`` on ``asset`` (module docstring).

    Parameters
    ----------
    asset : the asset, with the weights its precompute stored (an asset without some of
        them gathers the paths it has)
    light : the Light as the renderer shades it (split, ``prtar.render.hybrid``)
    material : the asset's Material or Parts
    floor_albedo : float or (3,) float or None
        ρ_f. None or 0: no global illumination at all (the direct light alone, as a black
        floor and a black world would give).
    bounces : int
        Steps of the iteration (0: none).
    cosine : the renderer's diffuse cosine model
    ssdf : shading.SSDFTexture, optional
        The asset's, when the caller has it.
    lighting : tuple, optional
        ``shading.floor_lighting`` of the light, when the caller has it.

    Returns
    -------
    Indirect
    """
    rgb = shading.floor_albedo_rgb(floor_albedo)
    has_floor = getattr(asset, "floor_points", None) is not None and len(asset.floor_points) > 0
    if has_floor and lighting is None:
        lighting = shading.floor_lighting(asset, light, world_to_local_rotation(asset))
    ratio = None if lighting is None else lighting[0]
    if rgb is None or int(bounces) <= 0:
        return Indirect(None, ratio)
    n = len(asset.vertices)
    direct = vertex_direct(asset, light, cosine, ssdf)
    albedo, emission = vertex_albedo(asset, material, n)
    weights = asset.floor_bounce() if has_floor and hasattr(asset, "floor_bounce") else None
    object_weights = asset.object_bounce() if hasattr(asset, "object_bounce") else None
    floor_object = asset.floor_object() if has_floor and hasattr(asset, "floor_object") else None

    under = (
        floor.buried(asset.floor_run_indptr, asset.floor_runs, asset.resolution)
        if has_floor
        else None
    )

    def floor_radiance(r):
        return floor_cells(asset, r, lighting[1], rgb, under)

    total, floor_ratio = gather(
        direct,
        albedo,
        emission,
        bounces,
        object_weights,
        weights,
        floor_object,
        None if ratio is None else ratio,
        None if lighting is None else lighting[1],
        floor_radiance if weights is not None else None,
    )
    vertex = total - direct
    floor_ratio = None if floor_ratio is None else np.maximum(floor_ratio, 0).astype(np.float32)
    seen = None
    if weights is not None and floor_ratio is not None:
        # the floor the object sees, its shadow and the object's light on it included
        solid = float(weights.sum())
        if solid > 0:
            seen = np.asarray(weights @ floor_radiance(floor_ratio)).sum(axis=0) / solid
    return Indirect(vertex, floor_ratio, seen)
