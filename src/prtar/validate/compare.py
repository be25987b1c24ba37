"""One validation run: every renderer on one scene, every pair measured.

The AR image is what is compared: ``composite = color + (1 − alpha) · floor_ratio · B``
(``prtar.render.composite``), where B is Mitsuba's render of the floor and environment without
the object — the "real background" an AR composite darkens. Mitsuba's own answer is its
render with the object present (``MitsubaImages.composite``), so every method is judged on the
object's shading *and* on the shadow it casts.

Regions (from geometry, never from a method's output): ``object`` = Mitsuba's coverage ≥ ½;
``interior`` = fully covered pixels eroded by one pixel (shading without silhouette
anti-aliasing, which differs between the renderers: 2×2 samples, 4× MSAA, 1 sample for the
quadrature truth, a box filter in Mitsuba);
``floor`` = camera rays whose first hit is the floor inside the receiver square
|x|, |y| ≤ ``floor_half_size`` (and not the object); ``all`` = the union.

Mitsuba's noise floor: the reference is the mean of two independent half-spp renders a, b
(seeds 0 and 1); since var(a − b) = 4 var(mean − truth), PSNR(mean, truth) ≈ PSNR(a, b) + 6.02
dB, reported as ``noise_floor_db``: no method can be measured better than that.
"""

from __future__ import annotations

import hashlib
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.ndimage import binary_erosion

from prtar.fileio import atomic_path
from prtar.materials import Parts
from prtar.render import ground_truth as gt
from prtar.render import reference, shading
from prtar.render.camera import Camera
from prtar.render.composite import composite
from prtar.render.geometry import asset_mesh
from prtar.render.gl.renderer import GLRenderer
from prtar.render.raster import MeshIntersector, floor_hits
from prtar.validate import baselines, metrics
from prtar.validate import mitsuba_scene as ms
from prtar.validate.baselines import Rendering

#: Method names, in report order.
PRTAR_NUMPY = "prtar (numpy)"
PRTAR_GL = "prtar (GL)"
GROUND_TRUTH = "ground truth (quadrature)"
POINT_LIGHTS = "point lights + shadows [13]"
SH_PRT = "SH PRT order 3 (Sloan 2002)"
PRTAR_SG_COSINE = "prtar (numpy), single-SG cosine"
#: prtar with global illumination (``prtar.render.indirect``), given the scenes' floor albedo
#: (``mitsuba_scene.FLOOR_ALBEDO``): what is compared with Mitsuba GI
PRTAR_NUMPY_GI = "prtar (numpy), GI"
PRTAR_GL_GI = "prtar (GL), GI"
METHODS = (PRTAR_NUMPY, PRTAR_GL, GROUND_TRUTH, POINT_LIGHTS, SH_PRT)
#: The methods that draw global illumination, and the direct method each adds to (a run with
#: ``gi`` renders them with their direct method)
GI_METHODS = {PRTAR_NUMPY: PRTAR_NUMPY_GI, PRTAR_GL: PRTAR_GL_GI}
REFERENCES = ("mitsuba direct", "mitsuba GI")


@dataclass
class Validation:
    """Everything a report needs. Images are linear float32 (h, w, 3)."""

    composites: dict[str, np.ndarray]
    renderings: dict[str, Rendering]
    references: dict[str, ms.MitsubaImages]
    regions: dict[str, np.ndarray]
    metrics: list[dict]
    noise_floor_db: dict[str, float]
    seconds: dict[str, float]
    errors: dict[str, str] = field(default_factory=dict)
    terms: list[dict] = field(default_factory=list)
    settings: dict = field(default_factory=dict)


def default_camera(vertices: np.ndarray, size: int, azimuth=-60.0, elevation=30.0, fov=35.0):
    """A square camera on an orbit that frames the object's bounding sphere with margin."""
    v = np.asarray(vertices, dtype=float)
    lo, hi = v.min(0), v.max(0)
    centre = 0.5 * (lo + hi)
    radius = 0.5 * float(np.linalg.norm(hi - lo))
    distance = 1.25 * radius / np.sin(np.radians(fov) / 2)
    return Camera.orbit(azimuth, elevation, distance, centre, size, size, fov)


def floor_half_size_for(vertices: np.ndarray) -> float:
    """Receiver square half-size: the object's footprint plus four object heights."""
    v = np.asarray(vertices, dtype=float)
    return float(np.abs(v[:, :2]).max() + 4.0 * v[:, 2].max())


def regions_for(camera, vertices, faces, alpha_ref: np.ndarray, half_size: float) -> dict:
    """The comparison regions (module docstring), each (h, w) bool."""
    origins, dirs = camera.pixel_rays()
    hits = MeshIntersector(vertices, faces).intersect(origins, dirs)
    points, t = floor_hits(origins, dirs)
    on_floor = np.isfinite(t) & ~(hits.hit & (hits.distance < t))
    inside = on_floor & (np.abs(points[:, 0]) <= half_size) & (np.abs(points[:, 1]) <= half_size)
    shape = (camera.height, camera.width)

    obj = alpha_ref >= 0.5
    floor = inside.reshape(shape) & (alpha_ref <= 0.0)
    # Fully covered pixels one pixel away from any edge: shading alone, no anti-aliasing.
    interior = binary_erosion(alpha_ref >= 1.0, iterations=1)
    return {
        "all": obj | floor | (alpha_ref > 0),
        "object": obj,
        "interior": interior,
        "floor": floor,
    }


def _cache_key(camera, v, f, env, material, spp, depth) -> str:
    h = hashlib.sha256()
    for a in (v, f, env, camera.K, camera.world_to_camera):
        h.update(np.ascontiguousarray(a).tobytes())
    h.update(repr((camera.width, camera.height, spp, depth)).encode())
    h.update(repr([sorted(s["bsdf"].items()) for s in ms.part_shapes(v, f, v, material)]).encode())
    return h.hexdigest()[:24]


def _mitsuba_pair(camera, v, f, n, env, material, spp, depth, variant, cache=None):
    """Two half-spp Mitsuba renders (seeds 0, 1) and their mean; cached as .npz when asked."""
    path = None
    if cache is not None:
        path = Path(cache) / f"mitsuba_{_cache_key(camera, v, f, env, material, spp, depth)}.npz"
    runs = []
    if path is not None and path.is_file():
        with np.load(path) as z:
            for s in (0, 1):
                runs.append(
                    ms.MitsubaImages(
                        z[f"composite{s}"],
                        z[f"background{s}"],
                        z[f"alpha{s}"],
                        z[f"floor_ratio{s}"],
                        str(z["variant"]),
                        float(z[f"seconds{s}"]),
                    )
                )
    else:
        half = max(spp // 2, 1)
        runs = [
            ms.render(
                camera, v, f, n, env, material, spp=half, max_depth=depth, seed=s, variant=variant
            )
            for s in (0, 1)
        ]
        if path is not None:
            arrays = {"variant": np.array(runs[0].variant)}
            for s, r in enumerate(runs):
                arrays.update(
                    {
                        f"composite{s}": r.composite,
                        f"background{s}": r.background,
                        f"alpha{s}": r.alpha,
                        f"floor_ratio{s}": r.floor_ratio,
                        f"seconds{s}": np.array(r.seconds),
                    }
                )
            with atomic_path(path) as tmp:
                np.savez_compressed(tmp, **arrays)
    a, b = runs
    mean = ms.MitsubaImages(
        0.5 * (a.composite + b.composite),
        0.5 * (a.background + b.background),
        0.5 * (a.alpha + b.alpha),
        None,
        a.variant,
        a.seconds + b.seconds,
    )
    mean.floor_ratio = ms.floor_ratio_of(mean.composite, mean.background, mean.alpha)
    return mean, a, b


def run(
    asset,
    light,
    material,
    camera,
    *,
    spp: int = 256,
    samples: int = 2,
    gi: bool = True,
    methods=METHODS,
    quadrature=(64, 128),
    variant: str | None = None,
    progress=None,
    cache=None,
    variants: dict | None = None,
) -> Validation:
    """Render ``asset`` under ``light`` with ``material`` by every method and Mitsuba.

    asset : prtar.visibility.Asset;  light : prtar.lighting.Light (``environment`` is the map
    Mitsuba and the baselines use);  camera : prtar.render.camera.Camera
    samples : sub-pixel grid per axis for the numpy renderers (s² rays per pixel)
    progress : optional callable(message, done, total) as each step starts (``done`` of
        ``total`` steps finished: each Mitsuba render and each method's), and once more
        with ``done == total`` at the end
    cache : a folder to keep Mitsuba's renders in (keyed by every input), or None
    variants : {label: asset or (asset, light)} more assets of the same mesh (e.g. more PCA
        components), optionally with their own light, that the numpy renderer also draws —
        the ablations
    """
    baselines_only = (POINT_LIGHTS, SH_PRT)
    steps = (
        (2 if gi else 1)
        + sum(1 for m in methods if not (isinstance(material, Parts) and m in baselines_only))
        + (sum(1 for m in methods if m in GI_METHODS) if gi else 0)
        + (1 if PRTAR_NUMPY in methods else 0)
        + len(variants or {})
    )
    done = [0]

    def say(message):
        if progress is not None:
            progress(message, done[0], steps)
        done[0] += 1

    v, f, n, uv = asset_mesh(asset)
    env = np.asarray(light.environment, dtype=np.float32)
    seconds: dict[str, float] = {}
    errors: dict[str, str] = {}
    references = {}
    noise = {}
    depths = [("mitsuba direct", ms.DIRECT_DEPTH)] + ([("mitsuba GI", ms.GI_DEPTH)] if gi else [])
    for name, depth in depths:
        say(f"Mitsuba: {name} ({spp} spp)")
        mean, a, b = _mitsuba_pair(camera, v, f, n, env, material, spp, depth, variant, cache)
        references[name] = mean
        seconds[name] = mean.seconds
        noise[name] = a, b
    direct = references["mitsuba direct"]
    half = floor_half_size_for(v)
    regions = regions_for(camera, v, f, direct.alpha, half)
    noise_floor = {
        name: metrics.compare(a.composite, b.composite, regions["all"])["psnr_db"] + 6.02
        for name, (a, b) in noise.items()
    }
    # the floor ratio's own noise: two independent half-spp ratios a, b differ by a − b, whose
    # spread is 2× that of their mean's error (a + b)/2 − truth, hence MAE(a, b) / 2
    ratio_noise = {
        name: (metrics.floor_ratio_mae(a.floor_ratio, b.floor_ratio, regions["floor"]) / 2.0)
        for name, (a, b) in noise.items()
    }

    renderings: dict[str, Rendering] = {}
    terms_images = {}

    def timed(name, fn):
        say(f"render: {name}")
        t0 = time.perf_counter()
        try:
            out = fn()
        except Exception as exc:  # noqa: BLE001 - a failing method is reported, not fatal
            errors[name] = f"{type(exc).__name__}: {exc}".splitlines()[0]
            return None
        seconds[name] = time.perf_counter() - t0
        if isinstance(out, dict):
            out = Rendering(out["color"], out["alpha"], out["floor_ratio"], seconds[name])
            return out
        out.seconds = seconds[name]
        return out

    def numpy_prtar(cosine=None, floor_albedo=None):
        kwargs = {} if cosine is None else {"cosine": cosine}
        return reference.render(
            asset, light, material, camera, samples=samples, floor_albedo=floor_albedo, **kwargs
        )

    def gl_prtar(floor_albedo=None):
        renderer = GLRenderer(
            asset, light, material, camera.width, camera.height, samples=4,
            floor_albedo=floor_albedo,
        )  # fmt: skip
        try:
            return renderer.render(camera)
        finally:
            renderer.release()

    def ground_truth():
        out = gt.render(asset, light, material, camera, samples=1, quadrature=quadrature)
        terms_images[GROUND_TRUTH] = out
        if PRTAR_NUMPY in methods:  # the same single centre sample per pixel, term by term
            terms_images[PRTAR_NUMPY] = reference.render(
                asset, light, material, camera, samples=1, terms=True
            )
        return out

    table = {
        PRTAR_NUMPY: numpy_prtar,
        PRTAR_GL: gl_prtar,
        GROUND_TRUTH: ground_truth,
        POINT_LIGHTS: lambda: baselines.point_light_render(
            camera, v, f, n, uv, material, env, samples=samples
        ),
        SH_PRT: lambda: baselines.sh_prt_render(
            camera,
            v,
            f,
            n,
            uv,
            material,
            env,
            samples=samples,
            glossy=_is_glossy(material),
            floor_half_size=half,
        ),
    }
    for name in methods:
        if isinstance(material, Parts) and name in baselines_only:
            errors[name] = f"the baselines take one material; this asset has {len(material)} parts"
            continue
        r = timed(name, table[name])
        if r is not None:
            renderings[name] = r
        if gi and name in GI_METHODS:
            render = numpy_prtar if name == PRTAR_NUMPY else gl_prtar
            r = timed(GI_METHODS[name], lambda f=render: f(floor_albedo=ms.FLOOR_ALBEDO))
            if r is not None:
                renderings[GI_METHODS[name]] = r
    if PRTAR_NUMPY in methods:
        other = "sg" if shading.DEFAULT_COSINE != "sg" else "accurate"
        label = f"prtar (numpy), cosine={other}"
        r = timed(label, lambda: numpy_prtar(other))
        if r is not None:
            renderings[label] = r

    for label, other in (variants or {}).items():
        other_asset, other_light = other if isinstance(other, tuple) else (other, light)
        r = timed(
            label,
            lambda a=other_asset, lt=other_light: reference.render(
                a, lt, material, camera, samples=samples
            ),
        )
        if r is not None:
            renderings[label] = r

    if progress is not None:
        progress("comparing", steps, steps)

    composites = {name: ref.composite for name, ref in references.items()}
    for name, r in renderings.items():
        composites[name] = composite(direct.background, r.color, r.alpha, r.floor_ratio)

    rows = []
    for ref_name in references:
        ref = composites[ref_name]
        for name, image in composites.items():
            if name in references and name == ref_name:
                continue
            if name in references and ref_name != "mitsuba direct":
                continue
            for region in ("all", "object", "interior", "floor"):
                if not regions[region].any():
                    continue
                m = metrics.compare(image, ref, regions[region])
                if region == "floor":
                    mine = renderings[name].floor_ratio if name in renderings else None
                    if name in references:
                        mine = references[name].floor_ratio
                    m["floor_ratio_mae_rgb"] = metrics.floor_ratio_mae(
                        mine, references[ref_name].floor_ratio, regions["floor"]
                    ).tolist()
                    m["floor_ratio_noise_mae_rgb"] = ratio_noise[ref_name].tolist()
                rows.append({"method": name, "reference": ref_name, "region": region, **m})

    terms = _term_rows(terms_images, regions["object"])
    return Validation(
        composites,
        renderings,
        references,
        regions,
        rows,
        noise_floor,
        seconds,
        errors,
        terms,
        {
            "spp": spp,
            "samples": samples,
            "quadrature": list(quadrature),
            "floor_half_size": half,
            "mitsuba_variant": direct.variant,
        },
    )


def _is_glossy(material) -> bool:
    ks = getattr(material, "ks", None)
    if ks is not None:
        return float(np.max(ks)) > 0
    return True


def _term_rows(terms_images: dict, region: np.ndarray) -> list[dict]:
    """prtar's diffuse and specular terms against the ground truth's, on the object: which
    half of docs/method.md §5 carries the error (linear relative RMSE, premultiplied images)."""
    rows = []
    if PRTAR_NUMPY not in terms_images or GROUND_TRUTH not in terms_images:
        return rows
    mine, truth = terms_images[PRTAR_NUMPY], terms_images[GROUND_TRUTH]
    total = np.linalg.norm(truth["color"][region])
    for term in ("diffuse", "specular"):
        if term not in mine or term not in truth:
            continue
        diff = np.linalg.norm((mine[term] - truth[term])[region])
        rows.append(
            {
                "term": term,
                "error_over_total": float(diff / max(total, 1e-30)),
                "term_share_of_total": float(
                    np.linalg.norm(truth[term][region]) / max(total, 1e-30)
                ),
            }
        )
    return rows
