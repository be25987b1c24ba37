"""A prtar scene exported to Mitsuba 3 (the independent path tracer; docs/method.md §7).

Everything here builds ``mi.load_dict`` dictionaries from plain prtar arrays; nothing in
prtar imports Mitsuba at module level. :func:`load_mitsuba` picks ``llvm_ad_rgb`` (vectorised,
needs Debian's ``libllvm19`` and ``DRJIT_LIBLLVM_PATH``) and falls back to ``scalar_rgb``.

Conventions matched (each one verified in ``tests/validate/test_mitsuba_scene.py``):

* **Environment map.** prtar's equirectangular map is Blender's (``prtar.sg.grids``): row i
  at polar angle θ = π(i + ½)/H from +Z, column j at u = (j + ½)/W with direction
  (−sin θ cos 2πu, sin θ sin 2πu, cos θ), looked up bilinearly with
  ``prtar.lighting.envmap.sample_equirect``. Mitsuba's ``envmap`` looks a world direction d up
  at local v = M⁻¹ d (M = ``to_world``) with u = atan2(v_x, −v_z)/2π (column centres at
  (j + ½)/W, as prtar) and θ = acos(v_y) mapped to rows with the *first and last rows on the
  poles* (row = θ/π · (H_m − 1)). Mitsuba's local direction for (u, θ) is
  (sin θ sin 2πu, cos θ, −sin θ cos 2πu), and prtar's world direction for the same (u, θ) is
  (v_z, v_x, v_y), so

      M = [[0, 0, 1], [1, 0, 0], [0, 1, 0]]   (a rotation: det = +1, no mirroring)

  and a Poly Haven file reads the same way in both (``tests/validate/test_mitsuba_scene.py``
  loads the unmodified file in Mitsuba). Only the rows differ: for an exact match the exported
  bitmap is prtar's map resampled at θ_k = kπ/(2H), k = 0 … 2H (H_m = 2H + 1 rows: every prtar
  row centre and every row edge, so Mitsuba's bilinear interpolation reproduces prtar's
  exactly), with the columns as they are.
* **Camera.** prtar's OpenCV camera (x right, y down, z forward; pixel centres at
  integers) → Mitsuba ``perspective`` (looks along local +z, local +x is image *left*,
  +y image *up*): ``to_world = camera_to_world · diag(−1, −1, 1, 1)``, horizontal field of
  view 2·atan(W / 2fx), and ``principal_point_offset`` = −((c + ½) − size/2) / size on each
  axis (Mitsuba measures it from the film centre, in film sizes, with the opposite sign;
  verified by projecting a point).
* **Depth.** Mitsuba's ``max_depth`` counts path vertices: 1 shows emitters only, 2 is direct
  lighting (one bounce, the PRT model with the floor as an occluder), −1 is unbounded
  global illumination.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass

import numpy as np

from prtar.errors import PrtarError
from prtar.lighting.envmap import sample_equirect
from prtar.materials.lobes import DIELECTRIC_F0, GGX_ROUGHNESS_MIN
from prtar.materials.parts import Parts, each
from prtar.sg.grids import equirect_direction

#: Mitsuba envmap local frame → prtar world (see the module docstring).
ENV_TO_WORLD = np.array(
    [[0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
)
#: OpenCV camera frame → Mitsuba camera frame (x left, y up, z forward).
OPENCV_TO_MITSUBA_CAMERA = np.diag([-1.0, -1.0, 1.0, 1.0])
#: Where Debian and others put libLLVM 19 (Drjit's LLVM backend needs it).
LIBLLVM_CANDIDATES = (
    "/usr/lib/x86_64-linux-gnu/libLLVM.so.19.1",
    "/usr/lib/llvm-19/lib/libLLVM.so.19.1",
    "/usr/lib/aarch64-linux-gnu/libLLVM.so.19.1",
)
#: Mitsuba's ``max_depth`` for direct lighting only, and for full global illumination.
DIRECT_DEPTH = 2
GI_DEPTH = -1
#: The floor's albedo in every scene (Lambert): what prtar's global illumination is given to
#: be compared with Mitsuba's (``prtar.validate.compare``).
FLOOR_ALBEDO = 0.5

_MI = None


def load_mitsuba(variant: str | None = None):
    """Import Mitsuba 3 and set a variant: ``variant``, else ``llvm_ad_rgb``, else ``scalar_rgb``.

    Raises PrtarError with what to install when Mitsuba is missing.
    """
    global _MI
    if "DRJIT_LIBLLVM_PATH" not in os.environ:
        for candidate in LIBLLVM_CANDIDATES:
            if os.path.isfile(candidate):
                os.environ["DRJIT_LIBLLVM_PATH"] = candidate
                break
    try:
        import mitsuba as mi
    except ImportError:
        raise PrtarError(
            "Mitsuba 3 is not installed: pip install 'prtar[reference]' "
            "(its LLVM variant also needs Debian's libllvm19)"
        ) from None
    wanted = [variant] if variant else ["llvm_ad_rgb", "scalar_rgb"]
    last = None
    for name in wanted:
        if name not in mi.variants():
            continue
        try:
            mi.set_variant(name)
            # The LLVM backend fails only when first used, so use it once.
            mi.load_dict({"type": "scene"})
            mi.set_log_level(mi.LogLevel.Error)  # e.g. the sampler's rounding notices
            _MI = mi
            return mi
        except Exception as exc:  # noqa: BLE001 - any backend failure means try the next
            last = exc
    raise PrtarError(f"no usable Mitsuba variant among {wanted}: {last}")


# --------------------------------------------------------------------------- environment


def envmap_bitmap(environment: np.ndarray) -> np.ndarray:
    """prtar equirect map → the bitmap Mitsuba's envmap needs (with :data:`ENV_TO_WORLD`).

    Parameters
    ----------
    environment : (H, W, 3) float
        Equirect radiance, prtar's layout.

    Returns
    -------
    (2H + 1, W, 3) float32
        The bitmap.
    """
    env = np.asarray(environment, dtype=np.float32)
    if env.ndim != 3 or env.shape[2] != 3:
        raise ValueError(f"environment must be (H, W, 3), got {env.shape}")
    h, w = env.shape[:2]
    theta = np.pi * np.arange(2 * h + 1) / (2 * h)
    # At the poles prtar's lookup still depends on φ (the pad row is row 0 turned by 180°):
    # take the limit θ → 0⁺ (π⁻) along each column rather than the φ-less pole direction.
    theta[0], theta[-1] = 1e-7, np.pi - 1e-7
    dirs = equirect_direction(theta[:, None], ((np.arange(w) + 0.5) / w)[None, :])
    return np.ascontiguousarray(sample_equirect(env, dirs), dtype=np.float32)


def envmap_dict(mi, environment: np.ndarray) -> dict:
    """Mitsuba ``envmap`` emitter showing ``environment (H, W, 3)`` in prtar's orientation."""
    return {
        "type": "envmap",
        "bitmap": mi.Bitmap(envmap_bitmap(environment)),
        "to_world": mi.ScalarTransform4f(ENV_TO_WORLD.tolist()),
    }


def floor_ratio_of(composite: np.ndarray, background: np.ndarray, alpha: np.ndarray):
    """The RGB shadow ratio composite / background where the floor is seen (alpha = 0 and
    the background lit in every channel), 1 elsewhere.

    Parameters
    ----------
    composite, background : (h, w, 3) float
        The renders with and without the object.
    alpha : (h, w) float
        The object's coverage.

    Returns
    -------
    (h, w, 3) float32
        The ratio.
    """
    ratio = np.ones(composite.shape, np.float32)
    floor_px = (alpha <= 0.0) & (background > 0).all(axis=-1)
    ratio[floor_px] = composite[floor_px] / background[floor_px]
    return ratio


# --------------------------------------------------------------------------- camera


def sensor_dict(
    mi, K: np.ndarray, world_to_camera: np.ndarray, width: int, height: int, spp: int, seed=0
) -> dict:
    """Mitsuba ``perspective`` sensor equal to an OpenCV camera (box pixel filter).

    Parameters
    ----------
    mi : module
        The imported ``mitsuba``, its variant set.
    K : (3, 3) float
        OpenCV intrinsics with fx = fy and no skew.
    world_to_camera : (4, 4) float
        The camera's pose.
    width, height : int
        Image size, pixels.
    spp : int
        Samples per pixel.
    seed : int
        The sampler's seed.

    Returns
    -------
    dict
        The sensor's scene dictionary.
    """
    K = np.asarray(K, dtype=float)
    fx, fy, s = K[0, 0], K[1, 1], K[0, 1]
    if abs(fx - fy) > 1e-6 * fx or abs(s) > 1e-9:
        raise PrtarError(f"Mitsuba's perspective camera needs fx = fy and no skew, got K = {K}")
    cx, cy = K[0, 2], K[1, 2]
    to_world = np.linalg.inv(np.asarray(world_to_camera, dtype=float)) @ OPENCV_TO_MITSUBA_CAMERA
    return {
        "type": "perspective",
        "fov": float(np.degrees(2.0 * np.arctan(width / (2.0 * fx)))),
        "fov_axis": "x",
        "principal_point_offset_x": float(-((cx + 0.5) - width / 2.0) / width),
        "principal_point_offset_y": float(-((cy + 0.5) - height / 2.0) / height),
        "near_clip": 1e-3,
        "far_clip": 1e4,
        "to_world": mi.ScalarTransform4f(to_world.tolist()),
        "film": {
            "type": "hdrfilm",
            "width": int(width),
            "height": int(height),
            "pixel_format": "rgba",
            "rfilter": {"type": "box"},
        },
        # Low-discrepancy samples (a power of two per pixel; seeds decorrelate runs): about
        # half the RMS noise of the independent sampler at equal spp on these scenes.
        "sampler": {"type": "ldsampler", "sample_count": int(spp), "seed": int(seed)},
    }


# --------------------------------------------------------------------------- materials


def _rgb(values) -> dict:
    return {"type": "rgb", "value": [float(c) for c in np.broadcast_to(values, (3,))]}


def bsdf_dict(material) -> dict:
    """The closest Mitsuba BSDF to a prtar material (``prtar.materials.material``).

    Mitsuba has no additive BSDF and rejects reflectances above 1, so a/π + f_spec becomes a
    ``blendbsdf`` with weight w: (1 − w)·diffuse(a/(1 − w)) + w·specular(f_spec / w).

    * Blinn-Phong with ks = 0 → ``diffuse`` with reflectance kd: **exact**.
    * Blinn-Phong ("energy": ks (n+2)/(8π) exp(−n(1 − h·n))) → Beckmann ``roughconductor``
      without Fresnel (``material: none``), α = √(2/(n + 2)) (Walter et al. 2007), reflectance
      ks/w, w = max ks / (max kd + max ks). Agrees at normal incidence; the microfacet form's
      G/(4 cos θi cos θo) brightens it towards grazing where Blinn-Phong stays flat.
    * glTF metallic-roughness (prtar: a = base(1 − metallic), D_GGX F_Schlick V_Smith-corr.)
      → GGX ``roughconductor``, α = r², with w = 1 − max a and a real index η (k = 0) per
      channel such that its normal-incidence reflectance is F0 / w. So w·F(0°) = F0 exactly;
      residuals: Mitsuba's exact dielectric Fresnel vs Schlick, its grazing rise scaled by
      (w − F0)/(1 − F0), and separable vs height-correlated Smith masking.
    """
    model = getattr(material, "model", "")
    if model == "blinn-phong":
        kd, ks = np.asarray(material.kd, float), np.asarray(material.ks, float)
        if material.normalization != "energy" and ks.max() > 0:
            raise PrtarError("Mitsuba export supports Blinn-Phong with normalization='energy'")
        if ks.max() <= 0:
            return {"type": "diffuse", "reflectance": _rgb(kd)}
        if kd.max() + ks.max() > 1.0 + 1e-9:
            raise PrtarError(f"kd + ks exceed 1 ({kd.max():.3g} + {ks.max():.3g})")
        w = ks.max() / (kd.max() + ks.max())
        return {
            "type": "blendbsdf",
            "weight": float(w),
            "diffuse": {"type": "diffuse", "reflectance": _rgb(np.minimum(kd / (1 - w), 1))},
            "specular": {
                "type": "roughconductor",
                "material": "none",
                "distribution": "beckmann",
                "alpha": float(np.sqrt(2.0 / (material.exponent + 2.0))),
                "specular_reflectance": _rgb(np.minimum(ks / w, 1.0)),
            },
        }
    if model == "ggx":
        if material.base_color_texture is not None or material.metallic_roughness_texture:
            raise PrtarError("Mitsuba export of textured metallic-roughness is not supported")

        base = np.asarray(material.base_color[:3], float)
        metal = float(material.metallic)
        albedo = base * (1.0 - metal)
        f0 = DIELECTRIC_F0 * (1.0 - metal) + base * metal
        w = float(np.clip(1.0 - albedo.max(), f0.max(), 1.0))
        f0_w = np.clip(f0 / w, 0.0, 0.999)
        eta = (1.0 + np.sqrt(f0_w)) / (1.0 - np.sqrt(f0_w))  # F(0°) = ((η − 1)/(η + 1))²
        r = max(float(material.roughness), GGX_ROUGHNESS_MIN)
        return {
            "type": "blendbsdf",
            "weight": w,
            "diffuse": {"type": "diffuse", "reflectance": _rgb(np.minimum(albedo / (1 - w), 1))}
            if w < 1
            else {"type": "diffuse", "reflectance": _rgb(0.0)},
            "specular": {
                "type": "roughconductor",
                "distribution": "ggx",
                "alpha": r * r,
                "eta": _rgb(eta),
                "k": _rgb(0.0),
            },
        }
    raise PrtarError(f"no Mitsuba mapping for material model {model!r}")


# --------------------------------------------------------------------------- geometry


def part_shapes(vertices: np.ndarray, faces: np.ndarray, normals: np.ndarray, material):
    """One Mitsuba shape per part of ``material`` (a ``prtar.materials.Parts``: each part its
    own BSDF; a plain material: one shape), as plain arrays.

    Parameters
    ----------
    vertices : (n, 3) float
        The placed mesh's vertices, world frame.
    faces : (f, 3) int
        Its triangles.
    normals : (n, 3) float
        Its vertex normals.
    material : prtar.materials.Material
        The material, or a ``prtar.materials.Parts``.

    Returns
    -------
    list of dict
        Each with ``name``, ``vertices`` (m, 3), ``faces`` (g, 3) indexing them, ``normals``
        (m, 3) and ``bsdf`` (:func:`bsdf_dict`).
    """
    faces = np.asarray(faces)
    names = material.names if isinstance(material, Parts) else ()
    out = []
    for i, (first, stop, mat) in enumerate(each(material, len(faces))):
        mine = faces[first:stop]
        used, local = np.unique(mine, return_inverse=True)
        name = names[i] if i < len(names) and names[i] else f"part_{i}"
        out.append(
            {
                "name": f"prtar_object_{i}" if len(names) else "prtar_object",
                "part": name,
                "vertices": np.asarray(vertices)[used],
                "faces": local.reshape(mine.shape),
                "normals": np.asarray(normals)[used],
                "bsdf": bsdf_dict(mat),
            }
        )
    return out


def mesh_object(
    mi,
    vertices: np.ndarray,
    faces: np.ndarray,
    normals: np.ndarray,
    bsdf: dict,
    name: str = "prtar_object",
):
    """A Mitsuba mesh with prtar's vertices (n, 3), faces (f, 3) and vertex normals (n, 3)."""
    vertices = np.asarray(vertices, dtype=np.float32)
    faces = np.asarray(faces)
    props = mi.Properties()
    props["bsdf"] = mi.load_dict(bsdf)
    mesh = mi.Mesh(name, len(vertices), len(faces), props=props, has_vertex_normals=True)
    params = mi.traverse(mesh)
    params["vertex_positions"] = vertices.ravel()
    params["faces"] = faces.astype(np.uint32).ravel()
    params["vertex_normals"] = np.asarray(normals, dtype=np.float32).ravel()
    params.update()
    return mesh


def floor_dict(mi, half_size: float, albedo: float) -> dict:
    """The receiver: a diffuse square on z = 0, normal +Z, side 2·half_size metres."""
    return {
        "type": "rectangle",
        "to_world": mi.ScalarTransform4f().scale([half_size, half_size, 1.0]),
        "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": float(albedo)}},
    }


# --------------------------------------------------------------------------- rendering


@dataclass
class MitsubaImages:
    """One Mitsuba rendering of a prtar scene (all linear).

    Attributes
    ----------
    composite : (h, w, 3) float32
        Object + floor + environment, the path tracer's answer to the AR image.
    background : (h, w, 3) float32
        The same without the object (the "real" background of the AR composite).
    alpha : (h, w) float32
        The object's pixel coverage (box filter), from an object-only render.
    floor_ratio : (h, w, 3) float32
        composite / background on the floor where alpha = 0, 1 elsewhere.
    """

    composite: np.ndarray
    background: np.ndarray
    alpha: np.ndarray
    floor_ratio: np.ndarray
    variant: str
    seconds: float


def render(
    camera,
    vertices: np.ndarray,
    faces: np.ndarray,
    normals: np.ndarray,
    environment: np.ndarray,
    material,
    *,
    spp: int = 256,
    max_depth: int = DIRECT_DEPTH,
    floor_half_size: float = 50.0,
    floor_albedo: float = FLOOR_ALBEDO,
    seed: int = 0,
    variant: str | None = None,
) -> MitsubaImages:
    """Render a prtar scene in Mitsuba: with the object, without it, and its coverage.

    Parameters
    ----------
    camera : prtar.render.camera.Camera
        K, world_to_camera, width, height.
    vertices : (n, 3) float
        The placed mesh's vertices, world frame, metres.
    faces : (f, 3) int
        Its triangles.
    normals : (n, 3) float
        Its vertex normals.
    environment : (H, W, 3) float
        prtar equirect radiance.
    material : prtar.materials.Material
        See :func:`bsdf_dict`, or a ``prtar.materials.Parts`` (one shape and BSDF per
        part, :func:`part_shapes`).
    spp : int
        Samples per pixel.
    max_depth : int
        Mitsuba's path depth (:data:`DIRECT_DEPTH`: direct lighting only).
    floor_half_size : float
        Half-width of the floor square, metres.
    floor_albedo : float
        The floor's diffuse reflectance.
    seed : int
        The samplers' seed.
    variant : str, optional
        Mitsuba variant (default: ``llvm_ad_rgb``, else ``scalar_rgb``; :func:`load_mitsuba`).

    Returns
    -------
    MitsubaImages
        The three renders and the floor ratio.
    """
    mi = load_mitsuba(variant)
    t0 = time.perf_counter()
    emitter = envmap_dict(mi, environment)
    shapes = part_shapes(vertices, faces, normals, material)

    def scene(with_object: bool, with_floor: bool, depth: int, hide: bool) -> np.ndarray:
        d = {
            "type": "scene",
            "integrator": {"type": "path", "max_depth": int(depth), "hide_emitters": hide},
            "sensor": sensor_dict(
                mi, camera.K, camera.world_to_camera, camera.width, camera.height, spp, seed
            ),
            "light": emitter,
        }
        if with_object:
            for s in shapes:
                d[s["name"]] = mesh_object(
                    mi, s["vertices"], s["faces"], s["normals"], s["bsdf"], s["name"]
                )
        if with_floor:
            d["floor"] = floor_dict(mi, floor_half_size, floor_albedo)
        return np.asarray(mi.render(mi.load_dict(d)), dtype=np.float32)

    composite = scene(True, True, max_depth, False)[..., :3]
    background = scene(False, True, max_depth, False)[..., :3]
    alpha = scene(True, False, 1, True)[..., 3]
    floor_ratio = floor_ratio_of(composite, background, alpha)
    return MitsubaImages(
        composite, background, alpha, floor_ratio, mi.variant(), time.perf_counter() - t0
    )
