"""The metals' error budget (docs/accuracy.md, "Metals: where the error comes from").

For a few hundred bunny vertices seen by the validation camera (``prtar.validate.compare.
default_camera``, 128²) the outgoing radiance of the validation's metal (glTF GGX, base 0.9,
metallic 1, roughness 0.3, specular only) under each map, five ways and in between:

    (a) truth: Σ_k ρ(o, v_k) L_k V(x, v_k) max(0, n·v_k) w_k — the analytic BRDF
        (``material.specular_brdf``), the map itself (``ground_truth.environment_quadrature``:
        its texels at 256 rows; bilinear at finer grids), ray-cast V (``visibility.raycast``)
    (b) the same with V = 1
    (c) prtar's specular term with no visibility: ``shading.specular_radiance`` with the
        lobes' visible fraction 1 (its SG lobes × the prefiltered light Γ_L)
    (d) prtar's specular term as rendered (the vertex's SSDF)

and the steps from (b) to (c), each one approximation added, by the same quadrature:
    b0 the GGX NDF replaced by its SG mixture (``lobes.ggx_ndf_lobes``), F(o·h) and Smith V exact
    b1 the warped incident-domain lobes, F and V at the lobe axis (``material.specular_lobes``)
    b2 the lobes times the single cosine SG (what prtar integrates: ``shading.cosine_products``)
    c  b2 through the prefiltered levels instead of the quadrature

Errors are relative RMS over the points and RGB: ‖x − y‖ / ‖y‖. The visibility error is
(d − c) − (a − b) over ‖a‖, so total = lobes + visibility exactly (d − a = (c − b) +
[(d − c) − (a − b)]); "visibility, SSDF model" compares (d − c) with the product lobes' exact
shadowing (d2 − b2), d2 = b2 with the ray-cast V.

The BRDF check: Mitsuba's own BSDF (the validation export ``mitsuba_scene.bsdf_dict``,
evaluated by Mitsuba: ``bsdf.eval``) in the same quadrature, and both against Mitsuba's
rendered pixels (64 spp, cached like ``validation_table.py``) at the pixel-centre hits of
the pixels the points fall in — a mismatch of the two BRDFs shows as a bias of (a) there.

    .venv/bin/python benchmarks/accuracy_metal.py --cache /tmp/vc_metal     # → JSON
    .venv/bin/python benchmarks/accuracy_metal.py --rows 512 ...  # the quadrature, 2× finer
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import _common

HERE = Path(__file__).resolve().parent


def rel(x: np.ndarray, y: np.ndarray) -> float:
    """‖x − y‖ / ‖y‖ over every point and channel."""
    return float(np.linalg.norm(x - y) / np.linalg.norm(y))


def pick_points(asset, camera, occluder, interior: np.ndarray, count: int, seed: int = 0):
    """Vertices seen by the camera (in front, unoccluded towards the eye, in an interior
    pixel): a fixed random ``count`` of them.  →  indices (m,), pixels (m, 2) int (col, row)"""
    v = np.asarray(asset.vertices, dtype=float)
    n = np.asarray(asset.normals, dtype=float)
    eye = np.linalg.inv(camera.world_to_camera)[:3, 3]
    to_eye = eye - v
    dist = np.linalg.norm(to_eye, axis=1)
    o = to_eye / dist[:, None]
    px = np.rint(camera.project(v))
    ok = np.isfinite(px).all(axis=1) & (np.sum(n * o, axis=1) > 0.05)
    inside = ok.copy()
    inside[ok] = (px[ok] >= 0).all(1) & (px[ok, 0] < camera.width) & (px[ok, 1] < camera.height)
    idx = np.nonzero(inside)[0]
    col, row = px[idx, 0].astype(int), px[idx, 1].astype(int)
    idx = idx[interior[row, col]]
    seen = occluder.visible(v[idx], o[idx][:, None, :], n[idx])[:, 0]
    idx = idx[seen]
    rng = np.random.default_rng(seed)
    idx = np.sort(rng.choice(idx, size=min(count, len(idx)), replace=False))
    return idx, px[idx].astype(int)


def quadrature_terms(
    occluder,
    x,
    n,
    o,
    material,
    quad,
    mitsuba_bsdf=None,
    cosine: str = "accurate",
    steps: bool = True,
    batch: int = 8,
) -> dict[str, np.ndarray]:
    """(a), (b), the steps b0, b1, b2, d2 (``steps``) and, with ``mitsuba_bsdf``, (a)/(b) with
    Mitsuba's BSDF.  x, n, o : (m, 3);  quad : directions (k, 3), weights (k,), radiance
    (k, 3);  cosine : prtar's specular cosine (b2, d2)  →  dict of (m, 3)
    """
    from prtar.materials import lobes
    from prtar.render import shading

    dirs, w, radiance = quad
    keys = ["a", "b"] + (["b0", "b1", "b2", "d2"] if steps else [])
    keys += ["a_mitsuba", "b_mitsuba"] if mitsuba_bsdf else []
    out = {k: np.zeros((len(x), 3)) for k in keys}
    base, metal, rough = material.parameters(None, len(x))
    f0 = material._f0(base, metal)
    for s in range(0, len(x), batch):
        sl = slice(s, min(s + batch, len(x)))
        nb, ob = n[sl], o[sl]
        m = len(nb)
        cos = nb @ dirs.T  # (m, k)
        up = np.maximum(cos, 0.0)
        vis = occluder.visible(x[sl], dirs, nb).astype(float)
        lw = radiance * w[:, None]  # (k, 3)
        inc = np.broadcast_to(dirs, (m, *dirs.shape))
        rho = material.specular_brdf(nb, ob, inc)  # (m, k, 3)
        out["b"][sl] = np.einsum("mk,mkc,kc->mc", up, rho, lw)
        out["a"][sl] = np.einsum("mk,mkc,kc->mc", up * vis, rho, lw)
        if mitsuba_bsdf is not None:
            f_mi = mitsuba_eval(mitsuba_bsdf, nb, ob, dirs)  # BSDF × max(0, cos)
            out["b_mitsuba"][sl] = np.einsum("mkc,kc->mc", f_mi, lw)
            out["a_mitsuba"][sl] = np.einsum("mk,mkc,kc->mc", vis, f_mi, lw)
        if not steps:
            continue
        # b0: the NDF's SG mixture, F(o·h) and the Smith term exact
        h = inc + ob[:, None, :]
        h /= np.linalg.norm(h, axis=-1, keepdims=True)
        axes_d, sharp_d, amp_d = lobes.ggx_ndf_lobes(nb, rough[sl], material.lobe_count)
        nh = np.einsum("mkc,mc->mk", h, nb)
        d_sg = np.einsum("mj,mkj->mk", amp_d, np.exp(sharp_d[:, None, :] * (nh[..., None] - 1)))
        alpha = (rough[sl] ** 2)[:, None]
        smith = lobes.smith_ggx_visibility(cos, np.sum(nb * ob, axis=1)[:, None], alpha)
        fres = lobes.schlick_fresnel(f0[sl][:, None, :], np.einsum("mkc,mc->mk", h, ob))
        rho0 = np.where((cos > 0)[..., None], fres * (d_sg * smith)[..., None], 0.0)
        out["b0"][sl] = np.einsum("mk,mkc,kc->mc", up, rho0, lw)
        # b1: the warped lobes over incident directions (F, V at the axes), × the exact cosine
        axes, sharp, amp = material.specular_lobes(nb, ob)
        g = np.exp(sharp[:, None, :] * (inc @ axes.transpose(0, 2, 1) - 1.0))  # (m, k, j)
        out["b1"][sl] = np.einsum("mk,mkj,mjc,kc->mc", up, g, amp, lw)
        # b2: the lobes prtar integrates against the whole sphere's light ("sg": cosine SG ⊗
        # lobe; "accurate": the lobe × its cosine-weighted fraction)
        qa, qs, qm, horizon = shading.specular_lobes_shaded(nb, axes, sharp, amp, cosine)
        gq = np.exp(qs[:, None, :] * (inc @ qa.transpose(0, 2, 1) - 1.0))  # (m, k, j)
        out["b2"][sl] = np.einsum("mkj,mjc,kc->mc", gq, qm, lw)
        # d2: those lobes shadowed exactly — "accurate" divides by the share above the tangent
        # plane, as prtar divides by F(β, λ)
        share = np.ones(qs.shape)
        if horizon is not None:
            above = np.einsum("mkj,mk->mj", gq, (cos > 0) * w[None])
            share = above / np.einsum("mkj,k->mj", gq, w)
        share = np.where(share > 0, share, 1.0)
        out["d2"][sl] = np.einsum("mk,mkj,mjc,kc->mc", vis, gq, qm / share[..., None], lw)
    return out


def mitsuba_eval(bsdf, normals, views, dirs) -> np.ndarray:
    """Mitsuba's BSDF × cosine, f(o, v) max(0, n·v), in each point's tangent frame.

    normals, views : (m, 3);  dirs : (k, 3)  →  (m, k, 3)
    """
    import drjit as dr

    from prtar.materials import lobes
    from prtar.validate.mitsuba_scene import load_mitsuba

    mi = load_mitsuba()
    t, b, n = lobes.tangent_frame(normals)
    m, k = len(normals), len(dirs)
    wo = lobes.to_local(np.broadcast_to(dirs, (m, k, 3)), t, b, n).reshape(-1, 3)
    wi = np.repeat(lobes.to_local(views[:, None, :], t, b, n)[:, 0], k, axis=0)
    si = dr.zeros(mi.SurfaceInteraction3f)
    si.wi = mi.Vector3f(*(np.ascontiguousarray(wi[:, c]) for c in range(3)))
    si.sh_frame = mi.Frame3f(mi.Vector3f(0.0, 0.0, 1.0))
    value = bsdf.eval(
        mi.BSDFContext(), si, mi.Vector3f(*(np.ascontiguousarray(wo[:, c]) for c in range(3)))
    )
    return np.array(value).T.reshape(m, k, 3)


def prtar_terms(scene, light, material, n, o, coefficients, cosine) -> dict[str, np.ndarray]:
    """(c) prtar's specular term unshadowed and (d) as rendered.  →  (m, 3) each"""
    from prtar.render import shading

    axes, sharp, amp = material.specular_lobes(n, o)
    if cosine == "sg":
        open_ = np.full(sharp.shape, np.pi)  # V^d = π: the whole sphere open, F = 1
    else:
        open_ = shading.specular_cosine(n, axes, sharp)[1]  # V^d = the tangent plane's
    unshadowed = (open_, np.zeros((*open_.shape, 3)))
    c = shading.specular_radiance(
        n, scene.ssdf, coefficients, axes, sharp, amp, light, unshadowed, cosine
    )
    d = {
        key: shading.specular_radiance(
            n, scene.ssdf, coefficients, axes, sharp, amp, light, cosine=cosine, shift=shift
        )
        for key, shift in (("d", True), ("d_unshifted", False))
    }
    return {"c": c, **d}


def pixel_check(scene, occluder, camera, material, quad, bsdf, mitsuba, px) -> dict:
    """(a) with prtar's BRDF and with Mitsuba's BSDF, averaged over s × s hits in each pixel
    (s = 4 and, for what the table's 2 × 2 renderers can see, 2), against Mitsuba's pixels."""
    from prtar.render import reference

    truth = {}
    for s in (4, 2):
        offsets = reference.sample_offsets(s)
        points = (px[:, None, :] + offsets[None]).reshape(-1, 2)
        frag = reference.fragments(scene, *camera.pixel_rays(points))
        t = quadrature_terms(
            occluder, frag.positions, frag.normals, frag.views, material, quad, bsdf, steps=False
        )
        for key in ("a", "a_mitsuba"):
            full = np.zeros((len(points), 3))
            full[frag.on_object] = t[key]
            truth[key, s] = full.reshape(len(px), s * s, 3).mean(axis=1)
    pixels = mitsuba[px[:, 1], px[:, 0]].astype(float)
    lum = np.array([0.2126, 0.7152, 0.0722])

    def median_ratio(key):  # robust to the one pixel a sun's reflection crosses
        return float(np.median((pixels @ lum) / np.maximum(truth[key, 4] @ lum, 1e-12)))

    return {
        "pixels": len(px),
        "median over pixels, Mitsuba / (a), 4 × 4": median_ratio("a"),
        "median over pixels, Mitsuba / (a) with Mitsuba's BSDF, 4 × 4": median_ratio("a_mitsuba"),
        "mean Mitsuba / (a), 4 × 4": float(pixels.sum() / truth["a", 4].sum()),
        "mean Mitsuba / (a) with Mitsuba's BSDF, 4 × 4": float(
            pixels.sum() / truth["a_mitsuba", 4].sum()
        ),
        "Mitsuba vs (a), 4 × 4": rel(truth["a", 4], pixels),
        "Mitsuba vs (a) with Mitsuba's BSDF, 4 × 4": rel(truth["a_mitsuba", 4], pixels),
        "Mitsuba vs (a), 2 × 2": rel(truth["a", 2], pixels),
        "(a) 2 × 2 vs (a) 4 × 4": rel(truth["a", 2], truth["a", 4]),
    }


def exact_ssdf_terms(occluder, x, n, o, light, material, cosine, resolutions=(32, 64)):
    """(d) with each point's exact SSDF (ray cast on the cube grid of R, no PCA) in place of
    the asset's PCA: the visibility error split into PCA, grid and the SSDF model itself.
    →  {"d_exact_R": (m, 3)}"""
    from prtar.render import shading
    from prtar.visibility.rows import visibility_ssdf

    out = {}
    axes, sharp, amp = material.specular_lobes(n, o)
    for r in resolutions:
        rows, _ = visibility_ssdf(occluder, x, n, r)
        none = np.zeros((0, rows.shape[1]))
        out[f"d_exact_{r}"] = np.concatenate(
            [
                shading.specular_radiance(
                    n[i : i + 1],
                    shading.SSDFTexture.from_pca(rows[i], none, r),  # its SSDF as the mean
                    np.zeros((1, 0)),
                    axes[i : i + 1],
                    sharp[i : i + 1],
                    amp[i : i + 1],
                    light,
                    cosine=cosine,
                )
                for i in range(len(x))
            ]
        )
    return out


def albedo_check(material, views_deg=(0, 30, 45, 60, 70, 80, 85), count=400_000) -> dict:
    """Directional albedo ∫ f(o, v) max(0, n·v) dv of Mitsuba's BSDF over prtar's, per view
    angle (degrees from the normal), for the validation's export and for Mitsuba's
    ``principled`` (metallic 1, base colour = F0, roughness r: Schlick on the microfacet
    normal, as prtar), by a Fibonacci hemisphere of ``count`` directions."""
    from prtar.sg.quadrature import fibonacci_sphere
    from prtar.validate.mitsuba_scene import bsdf_dict, load_mitsuba

    mi = load_mitsuba()
    dirs, w = fibonacci_sphere(2 * count)
    up = dirs[:, 2] > 0
    dirs, w = dirs[up], w[up]
    f0 = material._f0(*material.parameters(None, 1)[:2])[0]
    exports = {
        "exported (roughconductor, real η)": mi.load_dict(bsdf_dict(material)),
        "principled": mi.load_dict(
            {
                "type": "principled",
                "base_color": {"type": "rgb", "value": [float(c) for c in f0]},
                "metallic": 1.0,
                "roughness": float(material.roughness),
            }
        ),
    }
    n = np.array([[0.0, 0.0, 1.0]])
    out = {}
    for deg in views_deg:
        o = np.array([[np.sin(np.radians(deg)), 0.0, np.cos(np.radians(deg))]])
        ours = (material.specular_brdf(n, o, dirs[None])[0, :, 0] * dirs[:, 2]) @ w
        out[str(deg)] = {
            name: float((mitsuba_eval(bsdf, n, o, dirs)[0, :, 0] @ w) / ours)
            for name, bsdf in exports.items()
        }
    return out


def budget(t: dict) -> dict:
    """The error budget of one map (module docstring)."""
    a, b, c, d = t["a"], t["b"], t["c"], t["d"]
    scale = np.linalg.norm(a)
    out = {
        "total (d) vs (a)": rel(d, a),
        "lobes + prefilter (c) vs (b)": rel(c, b),
        "visibility ((d) − (c)) vs ((a) − (b)), over ‖a‖": float(
            np.linalg.norm((d - c) - (a - b)) / scale
        ),
        "steps, each over ‖b‖": {
            "NDF as SGs (b0 vs b)": rel(t["b0"], b),
            "warp, F and V at the lobe axis (b1 vs b0)": float(
                np.linalg.norm(t["b1"] - t["b0"]) / np.linalg.norm(b)
            ),
            "prtar's cosine (b2 vs b1)": float(
                np.linalg.norm(t["b2"] - t["b1"]) / np.linalg.norm(b)
            ),
            "prefiltered levels (c vs b2)": float(np.linalg.norm(c - t["b2"]) / np.linalg.norm(b)),
        },
        "visibility, SSDF model: ((d) − (c)) vs (d2 − b2), over ‖a‖": float(
            np.linalg.norm((d - c) - (t["d2"] - t["b2"])) / scale
        ),
        "visibility, lobe shape: (d2 − b2) vs ((a) − (b)), over ‖a‖": float(
            np.linalg.norm((t["d2"] - t["b2"]) - (a - b)) / scale
        ),
        "mean (d) / (a)": float(d.sum() / a.sum()),
        "mean (c) / (b)": float(c.sum() / b.sum()),
        "shadowed share (1 − a/b)": float(1 - a.sum() / b.sum()),
    }
    out["total, the light read at the lobe's axis (no visible-part shift)"] = rel(
        t["d_unshifted"], a
    )
    out["visibility, no visible-part shift, over ‖a‖"] = float(
        np.linalg.norm((t["d_unshifted"] - c) - (a - b)) / scale
    )
    for key in sorted(k for k in t if k.startswith("d_exact_")):
        r = key.rsplit("_", 1)[1]
        out[f"visibility with the exact SSDF at R = {r} (no PCA), over ‖a‖"] = float(
            np.linalg.norm((t[key] - c) - (a - b)) / scale
        )
        out[f"total with the exact SSDF at R = {r}"] = rel(t[key], a)
    if "b_mitsuba" in t:
        out["Mitsuba BSDF vs prtar BRDF: (b_mitsuba) vs (b)"] = rel(t["b_mitsuba"], b)
        out["mean (b_mitsuba) / (b)"] = float(t["b_mitsuba"].sum() / b.sum())
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", nargs="+", default=["sunset", "park", "city"])
    ap.add_argument("--points", type=int, default=300)
    ap.add_argument("--rows", type=int, default=256, help="quadrature rows (columns 2×)")
    ap.add_argument("--size", type=int, default=128, help="the validation image size")
    ap.add_argument("--spp", type=int, default=64, help="Mitsuba's samples (its cache key)")
    ap.add_argument("--cache", type=Path, default=Path("/tmp/prtar_validation_cache"))
    ap.add_argument("--no-mitsuba", action="store_true", help="skip the BRDF check")
    ap.add_argument("--cosine", choices=("sg", "accurate"), default=None, help="prtar's")
    ap.add_argument("--pixels", type=int, default=100, help="pixels in the BRDF check")
    ap.add_argument("--out", default="accuracy_metal.json")
    args = ap.parse_args(argv)

    from prtar.cli.validate import load_light, material_for
    from prtar.render import ground_truth, reference, shading
    from prtar.validate import compare
    from prtar.visibility.raycast import Occluder
    from validation_table import _asset

    cosine = args.cosine or shading.SPECULAR_COSINE
    t0 = time.perf_counter()
    asset = _asset("bunny", args.cache, 0.2)
    camera = compare.default_camera(asset.vertices, args.size)
    material = material_for("metal", None)
    scene = reference.Scene.from_asset(asset, material)
    occluder = Occluder(scene.vertices, scene.faces, floor=True)
    mitsuba_bsdf = None
    if not args.no_mitsuba:
        from prtar.validate.mitsuba_scene import bsdf_dict, load_mitsuba

        mitsuba_bsdf = load_mitsuba().load_dict(bsdf_dict(material))
    results = {}
    for name in args.maps:
        light_path = args.cache / f"{name}.light"
        if light_path.is_file():
            light = load_light(str(light_path))
        else:
            from prtar import data

            light = load_light(str(data.path(f"{name}.exr")))
            light.save(light_path)
        val = compare.run(
            asset, light, material, camera, spp=args.spp, gi=False, methods=[], cache=args.cache
        )
        mitsuba = val.references["mitsuba direct"].composite
        idx, px = pick_points(asset, camera, occluder, val.regions["interior"], args.points)
        x = np.asarray(scene.vertices, dtype=float)[idx]
        n = np.asarray(scene.normals, dtype=float)[idx]
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        eye = np.linalg.inv(camera.world_to_camera)[:3, 3]
        o = eye - x
        o /= np.linalg.norm(o, axis=1, keepdims=True)
        quad = ground_truth.environment_quadrature(light.environment, args.rows, 2 * args.rows)
        t_map = time.perf_counter()
        terms = quadrature_terms(occluder, x, n, o, material, quad, mitsuba_bsdf, cosine)
        terms.update(prtar_terms(scene, light, material, n, o, scene.coefficients[idx], cosine))
        terms.update(exact_ssdf_terms(occluder, x, n, o, light, material, cosine))
        row = {"budget": budget(terms), "points": len(idx)}
        if name == args.maps[0]:  # the truth's convergence: the quadrature at twice the rows
            fine = ground_truth.environment_quadrature(
                light.environment, 2 * args.rows, 4 * args.rows
            )
            twice = quadrature_terms(occluder, x, n, o, material, fine, steps=False)
            row["truth at twice the rows"] = {
                "(a) moves by": rel(twice["a"], terms["a"]),
                "(b) moves by": rel(twice["b"], terms["b"]),
            }
        # the BRDF check: the truth box-filtered over each point's pixel (4 × 4 hits; one hit
        # per pixel is 20 % off a metal's pixels), against Mitsuba's pixels
        if mitsuba_bsdf is not None:
            row["against Mitsuba's pixels"] = pixel_check(
                scene, occluder, camera, material, quad, mitsuba_bsdf, mitsuba, px[: args.pixels]
            )
        row["seconds"] = round(time.perf_counter() - t_map, 1)
        results[name] = row
        print(name, _common.json.dumps(row, indent=1))
    out = {
        "command": "benchmarks/accuracy_metal.py " + " ".join(argv or __import__("sys").argv[1:]),
        "material": {
            "model": material.model,
            "base_color": list(material.base_color[:3]),
            "metallic": material.metallic,
            "roughness": material.roughness,
            "lobe_count": material.lobe_count,
            "mitsuba": None if args.no_mitsuba else bsdf_dict(material),
        },
        "albedo, Mitsuba's over prtar's, by view angle": None
        if args.no_mitsuba
        else albedo_check(material),
        "quadrature": [args.rows, 2 * args.rows],
        "cosine": cosine,
        "results": results,
        "seconds": round(time.perf_counter() - t0, 1),
        "machine": _common.machine("scipy"),
    }
    print(_common.write_json(args.out, out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
