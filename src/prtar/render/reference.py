"""The numpy reference renderer: ``prtar.render.shading`` evaluated at every pixel sample.

Per sample (``samples × samples`` regular sub-pixel positions per pixel, the first at the pixel
centre when ``samples = 1``): an Embree primary ray (``prtar.render.raster``) gives the
triangle and barycentrics; position, shading normal (normalised interpolated vertex normal,
then the material's normal map if it has one, with glTF tangents — the file's, else
MikkTSpace's, per face corner: ``prtar.materials.texture.corner_tangents``), uv and SSDF PCA
coefficients are barycentric interpolations of the vertex values
(perspective-correct, as the GPU's varyings are); the view vector points to the camera
centre. Each part of the asset is shaded with its own material (``prtar.materials.parts``:
the triangle hit says which). A sample that misses the object but meets the floor z = 0 gets
the floor shadow ratio. Per pixel (the average over its samples, as an MSAA resolve does):

- ``color (h, w, 3)`` — linear radiance *premultiplied* by coverage (black where empty),
- ``alpha (h, w)`` — the fraction of samples on the object,
- ``floor_ratio (h, w, 3)`` — mean over samples of the RGB floor ratio (1 for samples on
  the object, off the floor grid or above the horizon),

and with ``terms=True`` also ``diffuse`` and ``specular`` (h, w, 3), premultiplied likewise.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from prtar.materials import for_asset
from prtar.materials.parts import each, face_parts, has_normal_map
from prtar.render import hybrid as hybrid_
from prtar.render import indirect as indirect_
from prtar.render import raster, settings, shading
from prtar.render.camera import Camera
from prtar.render.geometry import (  # noqa: F401 - also reference's API
    asset_mesh,
    asset_tangents,
    truncated_components,
    world_sh_transfer,
    world_to_local_rotation,
)
from prtar.render.shading import SPECULAR_AA_TAPS

#: Pixel samples shaded per batch (bounds memory: ~K × lobes × 4 corners × 4 bytes each).
CHUNK = 8192


def sample_offsets(samples: int) -> np.ndarray:
    """Regular sub-pixel offsets (s², 2) in pixels around the centre (0 for s = 1)."""
    s = int(samples)
    if s < 1:
        raise ValueError(f"samples must be ≥ 1, got {samples}")
    c = (np.arange(s) + 0.5) / s - 0.5
    dv, du = np.meshgrid(c, c, indexing="ij")
    return np.stack([du.ravel(), dv.ravel()], axis=-1)


def sample_pixels(width: int, height: int, samples: int) -> tuple[np.ndarray, np.ndarray]:
    """Every sub-pixel sample of an image: positions (h·w·s², 2) in pixels and the pixel
    (row-major index) each belongs to (h·w·s²,); sample k of pixel p is at index p·s² + k."""
    offsets = sample_offsets(samples)
    v, u = np.meshgrid(np.arange(height), np.arange(width), indexing="ij")
    centres = np.stack([u.ravel(), v.ravel()], axis=-1).astype(float)
    pixels = (centres[:, None, :] + offsets[None, :, :]).reshape(-1, 2)
    return pixels, np.repeat(np.arange(height * width), len(offsets))


def resolve(
    sums: dict, coverage: np.ndarray, ratio_sum: np.ndarray, count: float, width: int, height: int
) -> dict[str, np.ndarray]:
    """Per-pixel sums over ``count`` samples → the renderers' float32 images.

    sums : name → (h·w, 3) summed premultiplied colour;  coverage : (h·w,);
    ratio_sum : (h·w,) or (h·w, 3)
    returns : each name (h, w, 3), alpha (h, w), floor_ratio (h, w) or (h, w, 3)
    """
    out = {k: (v / count).reshape(height, width, 3).astype(np.float32) for k, v in sums.items()}
    out["alpha"] = (coverage / count).reshape(height, width).astype(np.float32)
    # the mean over the samples *not* on the object (each object sample added 1): what the
    # composite's (1 − α) · ratio · background needs at a silhouette; 1 where none is
    ratio_sum = np.asarray(ratio_sum, dtype=float)
    covered = np.asarray(coverage, dtype=float).reshape(-1, *[1] * (ratio_sum.ndim - 1))
    rest = count - covered
    ratio = np.where(rest > 0.5, (ratio_sum - covered) / np.maximum(rest, 1.0), 1.0)
    ratio = ratio.reshape(height, width, *np.shape(ratio_sum)[1:])
    out["floor_ratio"] = ratio.astype(np.float32)
    return out


@dataclass
class Scene:
    """What the renderers precompute once per asset: the Embree scene and the textures."""

    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    uvs: np.ndarray | None
    tangents: np.ndarray | None  # (3f, 4) glTF tangents per face corner, when normal mapped
    coefficients: np.ndarray
    sh_transfer: np.ndarray | None  # (n, 9) per-vertex SH transfer (hybrid) or None
    intersector: raster.MeshIntersector
    ssdf: shading.SSDFTexture
    has_floor: bool  # the asset has floor receivers
    world_to_local: np.ndarray  # (3, 3) rotation: receivers and SSDFs live in the local frame
    asset: object
    face_parts: np.ndarray | None = None  # (f,) the part of each face (None: one part)
    _floor_cache: list = field(default_factory=list, repr=False)  # [(light, floor lighting)]
    _bounce_cache: list = field(default_factory=list, repr=False)  # [(light, material, key, gi)]
    _splits: list = field(default_factory=list, repr=False)  # [hybrid.LightSplits]

    def floor_lighting(self, light) -> tuple[np.ndarray, np.ndarray]:
        """``shading.floor_lighting`` of ``light`` (computed once per light): the receivers'
        RGB ratio (gy·gx, 3) and the floor's unshadowed irradiance (3,)."""
        if not self._floor_cache or self._floor_cache[0][0] is not light:
            lighting = shading.floor_lighting(self.asset, light, self.world_to_local)
            self._floor_cache[:] = [(light, lighting)]
        return self._floor_cache[0][1]

    def floor_ratios(self, light) -> np.ndarray:
        """The receivers' RGB ratio for ``light`` (computed once per light).  (gy·gx, 3)"""
        return self.floor_lighting(light)[0]

    def indirect(
        self, light, albedo, material, bounces: int, cosine=shading.DEFAULT_COSINE
    ) -> indirect_.Indirect:
        """The floor's and the object's bounce light (``prtar.render.indirect.solve``; once
        per light, albedo, material and bounce count): the irradiance it adds at every
        vertex, None without global illumination, and the receivers' ratio."""
        rgb = shading.floor_albedo_rgb(albedo)
        key = (None if rgb is None else tuple(rgb), int(bounces), str(cosine))
        cached = self._bounce_cache[0] if self._bounce_cache else None
        if (
            cached is None
            or cached[0] is not light
            or cached[1] is not material
            or cached[2] != key
        ):
            lighting = self.floor_lighting(light) if self.has_floor else None
            solved = indirect_.solve(
                self.asset, light, material, rgb, bounces, cosine, self.ssdf, lighting
            )
            self._bounce_cache[:] = [(light, material, key, solved)]
        return self._bounce_cache[0][3]

    def ensure_tangents(self, material) -> None:
        """Compute the corner tangents (once) when ``material`` has a normal map."""
        if self.tangents is None and self.uvs is not None and has_normal_map(material):
            tangents = asset_tangents(self.asset, self.vertices, self.faces, self.normals, self.uvs)
            self.tangents = tangents.reshape(-1, 4)

    def hybrid_light(
        self, light, cosine: str = shading.DEFAULT_COSINE, max_lobes=None, hybrid: bool = True
    ):
        """``light`` as the renderers shade it on this asset (``prtar.render.hybrid``:
        split between the SSDF and the SH transfer, then cut to ``max_lobes``; once per
        light). hybrid False: only the cut."""
        if not self._splits:
            self._splits.append(hybrid_.LightSplits(self.asset, self.ssdf))
        return self._splits[0](light, cosine, max_lobes, hybrid)

    @classmethod
    def from_asset(cls, asset, material=None) -> Scene:
        """The scene of ``asset``, its faces assigned to ``material``'s parts (None: the
        asset's own, ``prtar.materials.for_asset``); tangents: :meth:`ensure_tangents`."""
        vertices, faces, normals, uvs = asset_mesh(asset)
        r = int(asset.resolution)
        ssdf = shading.SSDFTexture.from_pca(asset.ssdf_mean, asset.ssdf_basis, r)
        has_floor = getattr(asset, "floor_points", None) is not None and bool(
            len(asset.floor_points)
        )
        local_to_world = np.asarray(getattr(asset, "local_to_world", np.eye(4)), dtype=float)
        world_to_local = world_to_local_rotation(asset)
        if not np.allclose(local_to_world, np.eye(4)):
            # SSDFs and floor receivers live in the local frame: rotate lookups into it
            ssdf.world_to_local = world_to_local
        if material is None:
            material = for_asset(asset)
        tangents = None
        sh_transfer = world_sh_transfer(asset)
        return cls(
            vertices,
            faces,
            normals,
            uvs,
            tangents,
            np.asarray(asset.coefficients, dtype=np.float32),
            sh_transfer,
            raster.MeshIntersector(vertices, faces),
            ssdf,
            has_floor,
            world_to_local,
            asset,
            face_parts(material, len(faces)),
        )


@dataclass
class Fragments:
    """Primary-ray results for a batch of samples: which hit the object, which the floor."""

    on_object: np.ndarray  # (s,) bool
    positions: np.ndarray  # (m, 3) world points on the object
    normals: np.ndarray  # (m, 3) unit shading normals
    views: np.ndarray  # (m, 3) unit, toward the camera
    uvs: np.ndarray | None  # (m, 2)
    tangents: np.ndarray | None  # (m, 4)
    coefficients: np.ndarray  # (m, K)
    sh_transfer: np.ndarray | None  # (m, 9)
    triangles: np.ndarray  # (m,) the face each hit is on
    on_floor: np.ndarray  # (s,) bool (missed the object, met z = 0)
    floor_points: np.ndarray  # (f, 3)
    normal_derivatives: tuple | None = None  # ∂n/∂x, ∂n/∂y (m, 3) each, for specular AA
    bounce: np.ndarray | None = None  # (m, 3) the floor's bounce irradiance, interpolated


def normal_derivatives(
    scene: Scene, hits: raster.Hits, camera: Camera, pixels: np.ndarray, step: float
) -> tuple[np.ndarray, np.ndarray]:
    """∂n/∂x, ∂n/∂y of the normalised interpolated normal at the hits, per ``step`` pixels, as
    GL's ``dFdx``/``dFdy`` take them: differences across the 2 × 2 quad of samples (on the grid
    of ``step``) that the sample belongs to — the quad's top row for x, its left column for y,
    one value for all four ("coarse", what llvmpipe computes; measured against it on the
    bunny: half the per-pixel difference of central differences) — of the hit triangle's
    interpolant (rays met with its plane, as a GPU's helper invocations extrapolate it).

    pixels : (s, 2) the rays' image points;  returns : two (m, 3) for the m hitting rays
    """
    sel = hits.hit
    triangle = hits.triangle[sel]
    corners = np.asarray(scene.faces)[triangle]
    normals = np.asarray(scene.normals, dtype=float)

    def normal_at(points):
        o, d = camera.pixel_rays(points)
        bary = raster.plane_barycentric(scene.vertices, scene.faces, triangle, o, d)
        n = np.einsum("mi,mic->mc", bary, normals[corners])
        length = np.linalg.norm(n, axis=1, keepdims=True)
        return n / np.where(length > 0, length, 1.0)

    step = float(step)
    # sample (column, row) on the grid of `step` (centres at (j + ½) step − ½), its quad's
    # top-left sample
    index = np.round((pixels[sel] + 0.5) / step - 0.5)
    corner = (index - np.mod(index, 2) + 0.5) * step - 0.5
    origin = normal_at(corner)
    dx = normal_at(corner + np.array([step, 0.0])) - origin
    dy = normal_at(corner + np.array([0.0, step])) - origin
    return np.nan_to_num(dx), np.nan_to_num(dy)


def fragments(
    scene: Scene,
    origins: np.ndarray,
    directions: np.ndarray,
    camera: Camera | None = None,
    pixels: np.ndarray | None = None,
    aa_step: float | None = None,
    bounce: np.ndarray | None = None,
) -> Fragments:
    """Primary visibility and interpolated attributes of rays (s, 3); with ``camera``,
    ``pixels`` (s, 2) and ``aa_step`` (pixels per sample) also the normal's derivatives per
    sample step, for specular anti-aliasing (``shading.shade``); with ``bounce`` (n, 3) per
    vertex (``Scene.floor_bounce``) its interpolation at the hits, as the SH transfer's."""
    hits = scene.intersector.intersect(origins, directions)
    faces = scene.faces
    positions = raster.interpolate(scene.vertices, faces, hits)
    normals = raster.interpolate(scene.normals, faces, hits)
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    normals = normals / np.where(length > 0, length, 1.0)
    views = origins[hits.hit] - positions
    views /= np.linalg.norm(views, axis=1, keepdims=True)
    uvs = None if scene.uvs is None else raster.interpolate(scene.uvs, faces, hits)
    tangents = None
    if scene.tangents is not None:
        # per corner: xyz interpolated then re-orthonormalised by the normal map
        corners = np.arange(3 * len(faces)).reshape(-1, 3)
        tangents = raster.interpolate(scene.tangents, corners, hits)
        tangents[:, 3] = np.where(tangents[:, 3] < 0, -1.0, 1.0)
    coefficients = raster.interpolate(scene.coefficients, faces, hits)
    sh_transfer = None
    if scene.sh_transfer is not None:
        sh_transfer = raster.interpolate(scene.sh_transfer, faces, hits)
    hit_bounce = None if bounce is None else raster.interpolate(bounce, faces, hits)
    floor_points, t = raster.floor_hits(origins, directions)
    on_floor = ~hits.hit & np.isfinite(t)
    derivatives = None
    if aa_step is not None:
        derivatives = normal_derivatives(scene, hits, camera, pixels, aa_step)
    return Fragments(
        hits.hit,
        positions,
        normals,
        views,
        uvs,
        tangents,
        coefficients,
        sh_transfer,
        np.asarray(hits.triangle)[hits.hit],
        on_floor,
        floor_points[on_floor],
        derivatives,
        hit_bounce,
    )


def floor_ratio_at(scene: Scene, points: np.ndarray, light, ratios=None) -> np.ndarray:
    """RGB shadow ratio at floor points (m, 3): 1 off the receiver grid.

    ratios : (p, 3) the receivers' ratio (default: the light's direct one,
    :meth:`Scene.floor_ratios`; ``prtar.render.indirect`` gives the one with the object's
    light)  →  (m, 3)"""
    if not scene.has_floor or len(points) == 0:
        return np.ones((len(points), 3))
    a = scene.asset
    local_to_world = np.asarray(getattr(a, "local_to_world", np.eye(4)), dtype=float)
    if not np.allclose(local_to_world, np.eye(4)):
        world_to_local = np.linalg.inv(local_to_world)
        points = points @ world_to_local[:3, :3].T + world_to_local[:3, 3]
    return shading.floor_ratio_points(
        points,
        a.floor_points,
        a.floor_shape,
        scene.floor_ratios(light) if ratios is None else ratios,
    )


def _take(values, rows):
    return None if values is None else values[rows]


def by_part(scene: Scene, frag: Fragments, material):
    """``(rows, Material)`` per part with hits: which of ``frag``'s hits are on each part
    (``prtar.materials.parts.each``; a plain material: every hit)."""
    pieces = each(material, len(scene.faces))
    if len(pieces) == 1:
        return [(slice(None), pieces[0][2])]
    part = scene.face_parts[frag.triangles]
    out = []
    for i, (_, _, mat) in enumerate(pieces):
        rows = np.flatnonzero(part == i)
        if len(rows):
            out.append((rows, mat))
    return out


def shade_parts(
    scene: Scene,
    frag: Fragments,
    light,
    material,
    cosine,
    hybrid,
    shared_visibility=True,
    taps=shading.SPECULAR_AA_TAPS,
    visible_part: bool = shading.DEFAULT_VISIBLE_SHIFT,
    floor_radiance=None,
) -> dict:
    """``shading.shade`` of every hit with its part's material (``shared_visibility``,
    ``visible_part``, ``floor_radiance`` as there).  →  each (m, 3)"""
    m = len(frag.normals)
    out = {k: np.zeros((m, 3)) for k in ("color", "diffuse", "specular")}
    for rows, mat in by_part(scene, frag, material):
        shaded = shading.shade(
            frag.normals[rows],
            frag.views[rows],
            _take(frag.uvs, rows),
            frag.coefficients[rows],
            scene.ssdf,
            light,
            mat,
            cosine,
            _take(frag.tangents, rows),
            None
            if frag.normal_derivatives is None
            else tuple(d[rows] for d in frag.normal_derivatives),
            _take(frag.sh_transfer, rows) if hybrid else None,
            shared_visibility=shared_visibility,
            taps=taps,
            visible_part=visible_part,
            floor_bounce=_take(frag.bounce, rows),
            floor_radiance=floor_radiance,
        )
        for k in out:
            out[k][rows] = shaded[k]
    return out


def render(
    asset,
    light,
    material,
    camera: Camera,
    samples: int = 1,
    cosine: str | None = None,
    terms: bool = False,
    scene: Scene | None = None,
    progress=None,
    specular_aa: bool | str | None = None,
    hybrid: bool | None = None,
    max_lobes: int | None = None,
    visible_part: bool | None = None,
    *,
    shading: settings.Shading | None = None,
    floor_albedo=None,
) -> dict[str, np.ndarray]:
    """Render ``asset`` lit by ``light`` with ``material`` (module docstring for outputs).

    Parameters
    ----------
    samples : int
        Sub-pixel grid per axis (samples² rays per pixel) for anti-aliased coverage.
    terms : bool
        Also return the diffuse and specular terms.
    scene : Scene, optional
        A cached :class:`Scene` of the asset (built when None).
    progress : callable, optional
        ``progress(done, total)`` after each batch.
    shading : prtar.render.settings.Shading, optional
        What the rendering equation evaluates, as the GL renderer takes it (default: the
        still's, without specular AA: the reference supersamples instead). Its
        ``specular_aa`` works over one sample's footprint (1/samples pixel; "auto" is off
        here); ``max_components`` renders ``geometry.truncated_components`` of the asset.
    cosine, specular_aa, hybrid, max_lobes, visible_part
        Single fields of ``shading`` given directly (None: ``shading``'s own).
    floor_albedo : float or (3,) float, optional
        The real floor's albedo ρ_f; giving it turns global illumination on
        (``prtar.render.indirect``: the floor's and the object's bounce light on the object,
        per vertex as the SH residual, and the object's light in the floor's ratio, over
        ``shading.bounces`` bounces). None or 0: the direct light alone.

    Returns
    -------
    dict
        float32 images: color, alpha, floor_ratio[, diffuse, specular].
    """
    given = {
        "cosine": cosine,
        "specular_aa": specular_aa,
        "hybrid": hybrid,
        "max_lobes": max_lobes,
        "visible_part": visible_part,
    }
    chosen = dataclasses.replace(
        shading or settings.Shading(specular_aa=settings.SpecularAA.OFF),
        **{k: v for k, v in given.items() if v is not None},
    )
    aa = chosen.specular_aa
    if aa == settings.SpecularAA.AUTO:
        aa = settings.SpecularAA.OFF
    if chosen.max_components is not None:
        asset = truncated_components(asset, chosen.max_components)
        scene = None if scene is None or scene.asset is not asset else scene
    cosine, hybrid, visible_part = chosen.cosine, chosen.hybrid, chosen.visible_part
    max_lobes = chosen.max_lobes
    scene = scene or Scene.from_asset(asset, material)
    scene.ensure_tangents(material)
    if scene.face_parts is None or len(scene.face_parts) != len(scene.faces):
        scene.face_parts = face_parts(material, len(scene.faces))
    light = scene.hybrid_light(light, cosine, max_lobes, hybrid)
    gi = scene.indirect(light, floor_albedo, material, chosen.bounces, cosine)
    bounce = gi.vertex
    h, w = camera.height, camera.width
    pixels, pixel_of = sample_pixels(w, h, samples)
    n = len(pixels)
    keys = ("color", "diffuse", "specular") if terms else ("color",)
    sums = {k: np.zeros((h * w, 3)) for k in keys}
    coverage = np.zeros(h * w)
    ratio_sum = np.zeros((h * w, 3))
    for start in range(0, n, CHUNK):
        sl = slice(start, min(start + CHUNK, n))
        origins, directions = camera.pixel_rays(pixels[sl])
        if aa != settings.SpecularAA.OFF:
            frag = fragments(
                scene, origins, directions, camera, pixels[sl], 1.0 / int(samples), bounce
            )
        else:
            frag = fragments(scene, origins, directions, bounce=bounce)
        owner = pixel_of[sl]
        ratio = np.ones((len(owner), 3))
        if frag.on_object.any():
            lobe = aa == settings.SpecularAA.LOBE
            taps = ((0.0, 0.0),) if lobe else SPECULAR_AA_TAPS
            shaded = shade_parts(
                scene, frag, light, material, cosine, hybrid, aa != settings.SpecularAA.FULL,
                taps, visible_part, gi.floor_radiance,
            )  # fmt: skip
            hit_owner = owner[frag.on_object]
            for k in keys:
                np.add.at(sums[k], hit_owner, shaded[k])
            np.add.at(coverage, hit_owner, 1.0)
        if frag.on_floor.any():
            ratio[frag.on_floor] = floor_ratio_at(scene, frag.floor_points, light, gi.floor_ratio)
        np.add.at(ratio_sum, owner, ratio)
        if progress is not None:
            progress(sl.stop, n)
    return resolve(sums, coverage, ratio_sum, float(int(samples) ** 2), w, h)
