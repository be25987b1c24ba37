"""Regenerate the ``## BRDF lobes`` tables of docs/accuracy.md.

For each BRDF model: the relative L2 error of its SG lobes (half-vector lobes + the warp of
eqs. 34–39, M_o at the lobe axis) against the analytic specular term, both × cos θ_i,
integrated over incident directions in the upper hemisphere, at several view angles;
plus the GGX NDF table's fit error and the directional albedo of the Blinn-Phong
normalisations. The integrals use ``prtar.materials.quadrature.peak_quadrature``; each is
cross-checked with the independent ``prtar.sg.quadrature.lobe_quadrature`` (clipped to the
hemisphere) and the largest disagreement is reported.

    .venv/bin/python benchmarks/accuracy_brdf.py     # prints markdown, writes JSON
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

import _common
from prtar import materials as M
from prtar.materials import lobes
from prtar.materials import quadrature as q
from prtar.sg import quadrature as sgq

HERE = Path(__file__).resolve().parent
VIEWS_DEG = (0, 30, 60, 75, 85)
N = np.array([0.0, 0.0, 1.0])

CASES = [
    ("Blinn-Phong n = 20", lambda: M.BlinnPhong(kd=0, ks=1, exponent=20)),
    ("Blinn-Phong n = 200", lambda: M.BlinnPhong(kd=0, ks=1, exponent=200)),
    ("Blinn-Phong n = 2000", lambda: M.BlinnPhong(kd=0, ks=1, exponent=2000)),
    ("Cook-Torrance m = 0.1", lambda: M.CookTorrance(kd=0, m=0.1)),
    ("Cook-Torrance m = 0.3", lambda: M.CookTorrance(kd=0, m=0.3)),
    ("GGX r = 0.2 (2 lobes)", lambda: M.MetallicRoughness(roughness=0.2)),
    ("GGX r = 0.5 (2 lobes)", lambda: M.MetallicRoughness(roughness=0.5)),
    ("GGX r = 0.5 (3 lobes)", lambda: M.MetallicRoughness(roughness=0.5, lobe_count=3)),
    ("GGX r = 0.8 (2 lobes)", lambda: M.MetallicRoughness(roughness=0.8)),
    ("Ward αx = αy = 0.15", lambda: M.Ward(kd=0, ks=1, alpha_x=0.15, alpha_y=0.15)),
    ("Ward αx = 0.3, αy = 0.1, φo = 0°", lambda: M.Ward(kd=0, ks=1, alpha_x=0.3, alpha_y=0.1)),
    ("Ward αx = 0.3, αy = 0.1, φo = 90°", lambda: M.Ward(kd=0, ks=1, alpha_x=0.3, alpha_y=0.1)),
    ("A-S nu = 1000, nv = 100, φo = 0°", lambda: M.AshikhminShirley(kd=0, nu=1000, nv=100)),
    ("A-S nu = 1000, nv = 100, φo = 90°", lambda: M.AshikhminShirley(kd=0, nu=1000, nv=100)),
    ("Lafortune (−1, −1, 1, 50)", lambda: M.Lafortune(kd=0, ks=1)),
    (
        "Lafortune (−0.8, −0.8, 1, 10) + (0, 0, 0.5, 2)",
        lambda: M.Lafortune(
            kd=0, ks=1, cosine_lobes=[(-0.8, -0.8, 1.0, 10.0), (0.0, 0.0, 0.5, 2.0)]
        ),
    ),
]


def _view(deg: float, azimuth_deg: float) -> np.ndarray:
    t, p = np.radians(deg), np.radians(azimuth_deg)
    return np.array([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)])


def _sg_rule(center, sharpness):
    return sgq.lobe_quadrature(center, max(sharpness, 1.0), halfspace=N, order=16, n_azimuth=96)


def lobe_errors() -> tuple[list[dict], float]:
    rows, worst = [], 0.0
    for name, make in CASES:
        mat = make()
        azimuth = 90.0 if "90°" in name else 0.0
        tangent = np.array([1.0, 0.0, 0.0])  # t = +x: φo = 0° views along the wide axis
        errs, albedo = [], []
        for deg in VIEWS_DEG:
            o = _view(deg, azimuth)
            e, a = q.lobe_fit_errors(mat, N, o, tangent=tangent)
            e2, a2 = q.lobe_fit_errors(mat, N, o, tangent=tangent, rule=_sg_rule)
            worst = max(worst, abs(e - e2), abs(a - a2))
            errs.append(e)
            albedo.append(a)
        rows.append({"model": name, "lobes": int(mat.lobe_count), "errors": errs, "albedo": albedo})
    return rows, worst


def ggx_ndf_errors() -> list[dict]:
    rows = []
    for k in (1, 2, 3):
        errs = []
        for r in (0.1, 0.3, 0.5, 0.7, 0.9):
            alpha = r * r
            d, w = q.peak_quadrature(N, alpha)
            up = d[:, 2] > 0
            d, w = d[up], w[up]
            axes, sharp, amp = lobes.ggx_ndf_lobes(N[None], r, k)
            fit = q.evaluate_lobes(d[None], axes, sharp, amp[..., None])[0, :, 0]
            exact = lobes.ggx_ndf(d[:, 2], alpha)
            errs.append(float(np.sqrt(np.sum(w * (fit - exact) ** 2) / np.sum(w * exact**2))))
        rows.append({"lobes": k, "roughness": [0.1, 0.3, 0.5, 0.7, 0.9], "errors": errs})
    return rows


def blinn_phong_albedo() -> list[dict]:
    rows = []
    for e in (0.5, 10.0, 100.0, 1000.0):
        row = {"exponent": e}
        for norm in ("energy", "thesis"):
            mat = M.BlinnPhong(kd=0, ks=1, exponent=e, normalization=norm)
            row[norm] = [
                float(
                    q.directional_albedo(
                        mat, N, _view(d, 0), width=min(1 / np.sqrt(e), 1), specular_only=True
                    )[0]
                )
                for d in (0, 60)
            ]
        rows.append(row)
    return rows


def main() -> None:
    t0 = time.time()
    rows, worst = lobe_errors()
    ggx = ggx_ndf_errors()
    alb = blinn_phong_albedo()
    out = {
        "views_deg": VIEWS_DEG,
        "lobe_errors": rows,
        "quadrature_cross_check_max_abs": worst,
        "ggx_ndf": ggx,
        "blinn_phong_albedo": alb,
        "seconds": time.time() - t0,
        "machine": _common.machine(),
    }
    _common.write_json("accuracy_brdf.json", out)

    head = " | ".join(f"θo = {d}°" for d in VIEWS_DEG)
    print(f"| model | lobes | {head} |")
    print("|---|---|" + "---|" * len(VIEWS_DEG))
    for r in rows:
        cells = " | ".join(f"{100 * e:.1f} %" for e in r["errors"])
        print(f"| {r['model']} | {r['lobes']} | {cells} |")
    print("\n| model (albedo error) | " + head + " |")
    print("|---|" + "---|" * len(VIEWS_DEG))
    for r in rows:
        cells = " | ".join(f"{100 * a:+.1f} %" for a in r["albedo"])
        print(f"| {r['model']} | {cells} |")
    print(f"\nquadrature cross-check (peak vs sg.lobe_quadrature): max |Δ| = {worst:.1e}\n")
    print("| GGX NDF lobes | " + " | ".join(f"r = {r}" for r in ggx[0]["roughness"]) + " |")
    print("|---|" + "---|" * len(ggx[0]["roughness"]))
    for g in ggx:
        print(f"| {g['lobes']} | " + " | ".join(f"{100 * e:.1f} %" for e in g["errors"]) + " |")
    print(
        "\n| Blinn-Phong n | energy θo = 0° | energy θo = 60° | thesis θo = 0° | thesis θo = 60° |"
    )
    print("|---|---|---|---|---|")
    for a in alb:
        print(
            f"| {a['exponent']:g} | {a['energy'][0]:.3f} | {a['energy'][1]:.3f} | "
            f"{a['thesis'][0]:.3f} | {a['thesis'][1]:.3f} |"
        )


if __name__ == "__main__":
    main()
