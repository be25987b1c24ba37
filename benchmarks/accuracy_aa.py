"""Why one shading per pixel misses the supersampled reference: each hypothesis measured.

Scene and metric as ``accuracy_gl.py --part supersampled`` (the sample bunny, default
precompute, 256×192, views front (30°, 25°) and back (200°, 15°), light ``from_environment``;
relative RMS over interior pixels, ``prtar.validate.metrics``), against ``r4`` = the numpy
reference at ``samples=4`` (4 × 4 shadings per pixel, no widening). Every estimate below is
one shading per pixel centre in numpy (the same ``prtar.render.shading`` functions the GL
shader mirrors), so the terms can be swapped one at a time:

Specular cases (Blinn-Phong n = 200, GGX metal r = 0.1, 0.3):

- ``gl``: GL's one-shading-per-pixel output (coverage AA, specular AA: the default without
  its refinement, ``refine=False``, which shades the pixels this analysis is about again);
- ``r4 vs r8``: the reference's own error against 8 × 8 shadings per pixel;
- ``1 tap``: one lobe per pixel widened by σ² from the derivatives (specular AA before the
  taps); ``1 tap, true σ²``: the same with σ² measured from the 16 sub-sample normals of the
  pixel (is the variance estimate the limit?); ``1 tap, 13 levels``: with the light
  prefiltered at 13 levels 2× apart instead of 7 levels 4× apart, reference included (is the
  interpolation between levels the limit?);
- ``16 true normals``: the specular term averaged over the 16 sub-sample normals (not
  widened), everything else at the centre (is the normal's spread all of the error?);
- ``4 taps``: today's default (``shading.specular_aa_taps``, the taps sharing the centre's
  SSDF lookup); ``4 taps, full``: each tap its own (``specular_aa="full"``).

Lambert cases: the share of the centre shading's squared error on *occlusion-edge* pixels
(two of the pixel's 4 × 4 sub-samples, side by side, hit triangles that share no vertex:
one part in front of another), the error without them, and GL's default (whose coverage
resolve shades each sample by its surface, ``coverage.frag``).

Usage: .venv/bin/python benchmarks/accuracy_aa.py [--json benchmarks/results/accuracy_aa.json]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import _common
from accuracy_gl import AA_MATERIALS, AA_VIEWS, _bunny, _orbit

HERE = Path(__file__).resolve().parent
WIDTH, HEIGHT = 256, 192
#: 13 levels 2× apart over the same range as the 7 of prtar.lighting.prefilter
DENSE_LEVELS = np.exp(np.linspace(np.log(21000.0), np.log(5.0), 13))
SPECULAR_CASES = [
    (hdri, view, name)
    for hdri in ("studio", "sunset")
    for view in AA_VIEWS
    for name in ("blinn-phong n=200", "ggx metal r=0.1", "ggx metal r=0.3")
]


def _centre(scene, camera):
    """Centre fragments of every pixel with the normal's derivatives, and the pixels hit."""
    from prtar.render import reference

    pixels, _ = reference.sample_pixels(camera.width, camera.height, 1)
    origins, directions = camera.pixel_rays(pixels)
    return reference.fragments(scene, origins, directions, camera, pixels, 1.0)


def _sub_normals(scene, camera, s=4):
    """(h·w, s², 3) sub-sample normals (0 where missed) and (h·w, s²) hit mask."""
    from prtar.render import reference

    pixels, _ = reference.sample_pixels(camera.width, camera.height, s)
    frag = reference.fragments(scene, *camera.pixel_rays(pixels))
    normals = np.zeros((len(pixels), 3))
    normals[frag.on_object] = frag.normals
    n = camera.width * camera.height
    return normals.reshape(n, s * s, 3), frag.on_object.reshape(n, s * s)


def _image(camera, hit, values):
    out = np.zeros((camera.width * camera.height, 3))
    out[hit] = values
    return out.reshape(camera.height, camera.width, 3)


def _one_tap(frag, scene, light, material, variance):
    """The specular AA of before the taps: one lobe per pixel widened by ``variance``."""
    from prtar.render import shading

    axes, sharpness, amplitude = material.specular_lobes(frag.normals, frag.views, frag.uvs)
    sharpness, amplitude = shading.widen_lobes(frag.views, axes, sharpness, amplitude, variance)
    return shading.specular_radiance(
        frag.normals, scene.ssdf, frag.coefficients, axes, sharpness, amplitude, light
    )


def _shade(frag, scene, light, material, **kw):
    from prtar.render import shading

    return shading.shade(
        frag.normals, frag.views, frag.uvs, frag.coefficients, scene.ssdf, light, material,
        sh_transfer=frag.sh_transfer, **kw,
    )  # fmt: skip


def _dense(light):
    from prtar.lighting import prefilter
    from prtar.lighting.light import Light

    levels = prefilter.prefilter(light.environment, DENSE_LEVELS)
    return Light(
        light.lobes, levels, DENSE_LEVELS, light.environment, light.source, light.residual_sh
    )


def specular_rows(ctx, asset, lights) -> list[dict]:
    from prtar.materials import from_spec
    from prtar.render import reference, shading
    from prtar.render.gl import GLRenderer
    from prtar.validate.metrics import interior, pixel_errors

    scene = reference.Scene.from_asset(asset)
    rows = []
    for hdri, view, name in SPECULAR_CASES:
        light, dense = lights[hdri]
        camera = _orbit(asset, *AA_VIEWS[view], WIDTH, HEIGHT)
        material = from_spec(AA_MATERIALS[name])
        r4 = reference.render(asset, light, material, camera, samples=4, scene=scene)
        r8 = reference.render(asset, light, material, camera, samples=8, scene=scene)
        r4_dense = reference.render(asset, dense, material, camera, samples=4, scene=scene)
        with GLRenderer(asset, light, material, WIDTH, HEIGHT, ctx=ctx, refine=False) as r:
            gl = r.render(camera)
        frag = _centre(scene, camera)
        hit = frag.on_object
        base = _shade(frag, scene, light, material)  # centre, no widening
        dn_dx, dn_dy = frag.normal_derivatives
        predicted = shading.normal_variance(dn_dx, dn_dy)
        # σ² of the 16 sub-sample normals about their mean, per axis (pixels all on the object)
        normals, sub_hit = _sub_normals(scene, camera)
        mean = normals.mean(axis=1)
        mean /= np.maximum(np.linalg.norm(mean, axis=1, keepdims=True), 1e-30)
        spread = 0.5 * np.sum((normals - mean[:, None]) ** 2, axis=-1).mean(axis=1)
        full = sub_hit.all(axis=1)[hit]
        true = np.where(full, spread[hit], predicted)
        diffuse = base["diffuse"]
        estimates = {
            "gl": gl["color"],
            "1 tap": _image(
                camera, hit, diffuse + _one_tap(frag, scene, light, material, predicted)
            ),
            "1 tap, true σ²": _image(
                camera, hit, diffuse + _one_tap(frag, scene, light, material, true)
            ),
            "4 taps": _image(
                camera, hit, _shade(frag, scene, light, material,
                                    normal_derivatives=frag.normal_derivatives)["color"]
            ),
            "4 taps, full": _image(
                camera, hit, _shade(frag, scene, light, material, shared_visibility=False,
                                    normal_derivatives=frag.normal_derivatives)["color"]
            ),
        }  # fmt: skip
        dense_tap = _image(
            camera,
            hit,
            _shade(frag, scene, dense, material)["diffuse"]
            + _one_tap(frag, scene, dense, material, predicted),
        )
        spec16 = np.zeros((int(hit.sum()), 3))
        for k in range(16):
            tap = np.where(sub_hit[hit, k : k + 1], normals[hit, k], frag.normals)
            a, s, m = material.specular_lobes(tap, frag.views, frag.uvs)
            spec16 += shading.specular_radiance(tap, scene.ssdf, frag.coefficients, a, s, m, light)
        estimates["16 true normals"] = _image(camera, hit, diffuse + spec16 / 16)
        region = interior(r4["alpha"], r8["alpha"], gl["alpha"], _image(camera, hit, 1.0)[..., 0])
        row = {"hdri": hdri, "view": view, "material": name}
        row["r4 vs r8"] = pixel_errors(r4["color"], r8["color"], region)["rel_rms"]
        for key, image in estimates.items():
            row[key] = pixel_errors(image, r4["color"], region)["rel_rms"]
        row["1 tap, 13 levels"] = pixel_errors(dense_tap, r4_dense["color"], region)["rel_rms"]
        row["7 vs 13 levels (r4)"] = pixel_errors(r4["color"], r4_dense["color"], region)["rel_rms"]
        rows.append(row)
        print(
            f"| {hdri} | {view} | {name} | "
            + " | ".join(f"{100 * row[k]:.2f} %" for k in SPECULAR_COLUMNS)
            + " |",
            flush=True,
        )
    return rows


SPECULAR_COLUMNS = (
    "gl",
    "r4 vs r8",
    "1 tap",
    "1 tap, true σ²",
    "1 tap, 13 levels",
    "7 vs 13 levels (r4)",
    "16 true normals",
    "4 taps",
    "4 taps, full",
)


def occlusion_edges(scene, camera, s=4) -> np.ndarray:
    """(h, w) bool: pixels two of whose side-by-side sub-samples hit triangles sharing no
    vertex (an occlusion edge inside the object, or the silhouette)."""
    from prtar.render import reference

    pixels, _ = reference.sample_pixels(camera.width, camera.height, s)
    triangle = scene.intersector.intersect(*camera.pixel_rays(pixels)).triangle
    triangle = triangle.reshape(camera.height, camera.width, s, s)
    faces = np.asarray(scene.faces)

    def apart(a, b):
        va, vb = faces[np.maximum(a, 0)], faces[np.maximum(b, 0)]
        share = (va[..., :, None] == vb[..., None, :]).any(axis=(-1, -2))
        return (a >= 0) & (b >= 0) & ~share

    across = apart(triangle[..., :, :-1], triangle[..., :, 1:]).any(axis=(-1, -2))
    down = apart(triangle[..., :-1, :], triangle[..., 1:, :]).any(axis=(-1, -2))
    return across | down


def diffuse_rows(ctx, asset, lights) -> list[dict]:
    from prtar.materials import from_spec
    from prtar.render import reference
    from prtar.render.gl import GLRenderer
    from prtar.validate.metrics import interior, pixel_errors

    scene = reference.Scene.from_asset(asset)
    material = from_spec(AA_MATERIALS["lambert 0.8"])
    rows = []
    for hdri in ("studio", "sunset"):
        light = lights[hdri][0]
        for view, (az, el) in AA_VIEWS.items():
            camera = _orbit(asset, az, el, WIDTH, HEIGHT)
            r4 = reference.render(asset, light, material, camera, samples=4, scene=scene)
            centre = reference.render(asset, light, material, camera, samples=1, scene=scene)
            with GLRenderer(asset, light, material, WIDTH, HEIGHT, ctx=ctx, refine=False) as r:
                gl = r.render(camera)
            region = interior(r4["alpha"], centre["alpha"], gl["alpha"])
            edge = occlusion_edges(scene, camera) & region
            square = np.sum((centre["color"] - r4["color"]) ** 2, axis=-1)
            norm = np.sum(r4["color"][region] ** 2)
            row = {
                "hdri": hdri,
                "view": view,
                "centre": pixel_errors(centre["color"], r4["color"], region)["rel_rms"],
                "edge_pixels": int(edge.sum()),
                "pixels": int(region.sum()),
                "edge_share": float(square[edge].sum() / square[region].sum()),
                "centre_without_edges": float(np.sqrt(square[region & ~edge].sum() / norm)),
                "gl": pixel_errors(gl["color"], r4["color"], region)["rel_rms"],
            }
            rows.append(row)
            print(
                f"| {hdri} | {view} | {100 * row['centre']:.2f} % | {row['edge_pixels']} of "
                f"{row['pixels']} | {100 * row['edge_share']:.0f} % "
                f"| {100 * row['centre_without_edges']:.2f} % | {100 * row['gl']:.2f} % |",
                flush=True,
            )
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", default=str(HERE / "results" / "accuracy_aa.json"))
    args = parser.parse_args(argv)

    from prtar import data
    from prtar.lighting import from_environment, read_environment
    from prtar.render.gl import create_context

    ctx = create_context()
    asset = _bunny()
    lights = {}
    for hdri in ("studio", "sunset"):
        light = from_environment(read_environment(data.path(f"{hdri}.exr")))
        lights[hdri] = (light, _dense(light))
    result = {"machine": _common.machine("moderngl", renderer=ctx.info["GL_RENDERER"])}
    print("| HDRI | view | centre | occlusion-edge pixels | their share | without them | GL |")
    print("|---|---|---|---|---|---|---|")
    result["diffuse"] = diffuse_rows(ctx, asset, lights)
    print("| HDRI | view | material | " + " | ".join(SPECULAR_COLUMNS) + " |")
    print("|---" * (3 + len(SPECULAR_COLUMNS)) + "|")
    result["specular"] = specular_rows(ctx, asset, lights)
    out = _common.write_json(args.json, result, indent=2)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
