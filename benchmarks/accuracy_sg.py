"""Accuracy of prtar.sg's approximations against exact values (docs/accuracy.md, SG section).

    .venv/bin/python benchmarks/accuracy_sg.py

Prints the markdown tables and writes benchmarks/results/accuracy_sg.json. References:
``prtar.sg.cosine.irradiance_exact`` / ``prtar.sg.visibility.fh_exact`` (1-D integrals,
≲ 1e-9 relative, validated in tests/sg against an independent Bessel-I0 reduction and the
2-D lobe quadrature), ``prtar.sg.quadrature.lobe_quadrature`` for the closed forms, and
scipy.integrate.quad for the 1-D cosine-lobe error. Fixed seed; about a minute.
"""

from __future__ import annotations

import time

import numpy as np
from scipy import integrate

import _common
from prtar.sg import core
from prtar.sg import cosine as cos
from prtar.sg import quadrature as q
from prtar.sg import table as tbl
from prtar.sg import visibility as vis

OUT = _common.RESULTS / "accuracy_sg.json"
LAMBDAS = [0.1, 1.0, 10.0, 100.0, 1e3, 1e4, 1e5]


def stats(err: np.ndarray) -> dict:
    err = np.abs(np.asarray(err, dtype=float))
    return {"max": float(err.max()), "rms": float(np.sqrt(np.mean(err**2))), "n": int(err.size)}


def cosine_lobe_fit() -> dict:
    """Single cosine SG vs max(0, cos): both depend on t = n·v only (∫_S² = 2π ∫ dt)."""

    def lobe(t):
        return core.COSINE_AMPLITUDE * np.exp(core.COSINE_SHARPNESS * (t - 1))

    err2 = integrate.quad(lambda t: (lobe(t) - max(t, 0.0)) ** 2, -1, 1, points=[0.0])[0]
    ref2 = integrate.quad(lambda t: max(t, 0.0) ** 2, -1, 1, points=[0.0])[0]
    t = np.linspace(-1, 1, 200_001)
    return {
        "relative_l2": float(np.sqrt(err2 / ref2)),
        "max_abs": float(np.max(np.abs(lobe(t) - np.maximum(t, 0)))),
    }


def irradiance_errors(rng) -> dict:
    """One unit SG light, E(β, λ); β: axis elevation above the tangent plane."""
    n = 20_000
    beta = rng.uniform(-np.pi / 2, np.pi / 2, n)
    lam = np.exp(rng.uniform(np.log(0.1), np.log(1e4), n))
    exact = cos.cosine_fraction_exact(beta, lam)  # E / ∫G
    sphere = core.integral(lam, np.ones_like(lam))
    approx = {
        "cosine SG (2.133, 1.170)": _cosine_sg_fraction(beta, lam, sphere),
        "Hill's fit (BakingLab)": cos.hill_fraction(np.sin(beta), lam),
        "prtar table (CosineTable)": cos.default_table().lookup(beta, lam),
    }
    above = beta >= 0
    out = {}
    for name, a in approx.items():
        out[name] = {
            "relative_above": stats(a[above] / exact[above] - 1),
            "abs_of_power": stats(a - exact),
        }
    # Hill's fit is meant for λ ≳ 1 (it goes negative for λ = 0.1); also report it there
    sel = above & (lam >= 1)
    hill = approx["Hill's fit (BakingLab)"]
    out["Hill's fit (BakingLab), λ ≥ 1"] = {
        "relative_above": stats(hill[sel] / exact[sel] - 1),
        "abs_of_power": stats((hill - exact)[lam >= 1]),
    }
    # per-λ, over a fine β grid in [0, π/2]
    per = {}
    b = np.linspace(0, np.pi / 2, 721)
    for lm in LAMBDAS:
        lv = np.full_like(b, lm)
        ex = cos.cosine_fraction_exact(b, lv)
        sph = core.integral(lv, np.ones_like(lv))
        per[lm] = {
            "cosine SG (2.133, 1.170)": float(
                np.max(np.abs(_cosine_sg_fraction(b, lv, sph) / ex - 1))
            ),
            "Hill's fit (BakingLab)": float(
                np.max(np.abs(cos.hill_fraction(np.sin(b), lv) / ex - 1))
            ),
            "prtar table (CosineTable)": float(
                np.max(np.abs(cos.default_table().lookup(b, lv) / ex - 1))
            ),
            "cosine SG at normal incidence": float(
                _cosine_sg_fraction(np.pi / 2, lm, core.integral(lm, 1.0))
                / cos.cosine_fraction_exact(np.pi / 2, lm)
                - 1
            ),
        }
    out["per_lambda_max_relative_above"] = per
    return out


def _cosine_sg_fraction(beta, lam, sphere):
    """⟨G(·; n, 2.133, 1.170), G(·; p, λ, 1)⟩ / ∫G with n·p = sin β."""
    n = np.array([0.0, 0.0, 1.0])
    p = np.stack(np.broadcast_arrays(np.cos(beta), 0.0 * beta, np.sin(beta)), axis=-1)
    lam = np.asarray(lam, dtype=float)
    ip = core.inner_product(n, core.COSINE_SHARPNESS, core.COSINE_AMPLITUDE, p, lam, 1.0)
    return ip / sphere


def _cell_centres(table):
    n_theta, _ = table.values.shape
    mid = tbl.node_angles(2 * n_theta - 1, table.theta_range, table.warp_width, table.warp_linear)
    log_s = np.log(table.sharpness_nodes())
    return mid[1::2], np.exp(0.5 * (log_s[1:] + log_s[:-1]))


def fh_errors(rng) -> dict:
    table = vis.default_table()
    th, lm = _cell_centres(table)
    th, lm = np.meshgrid(th, lm, indexing="ij")
    centre_err = table.lookup(th, lm) - vis.visible_fraction_exact(th, lm)
    n = 20_000
    t = rng.uniform(-np.pi, np.pi, n)
    t[: n // 2] *= np.abs(rng.uniform(-1, 1, n // 2)) ** 4  # half of them near θd = 0
    lam = np.exp(rng.uniform(np.log(0.1), np.log(1e5), n))
    random_err = table.lookup(t, lam) - vis.visible_fraction_exact(t, lam)
    return {
        "shape": list(table.values.shape),
        "warp_width": table.warp_width,
        "warp_linear": table.warp_linear,
        "cell_centres": stats(centre_err),
        "random": stats(random_err),
    }


def sigmoid_errors(rng) -> dict:
    """Thesis fit vs exact, as a fraction of the full integral, θd ∈ [−π/2, π/2]."""
    out = {}
    t = np.linspace(-np.pi / 2, np.pi / 2, 1441)
    for reading in ("sigmoid", "literal"):
        per = {}
        for lm in LAMBDAS[:-1]:
            ex = vis.fh_exact(t, lm)
            per[lm] = float(
                np.max(np.abs(vis.fh_thesis_sigmoid(t, lm, reading) - ex)) / core.integral(lm, 1.0)
            )
        n = 20_000
        tr = rng.uniform(-np.pi / 2, np.pi / 2, n)
        lam = np.exp(rng.uniform(np.log(0.1), np.log(1e4), n))
        err = (vis.fh_thesis_sigmoid(tr, lam, reading) - vis.fh_exact(tr, lam)) / core.integral(
            lam, np.ones_like(lam)
        )
        out[reading] = {"per_lambda_max": per, "random": stats(err)}
    return out


def closed_form_errors(rng) -> dict:
    """integral / inner product vs lobe_quadrature; product pointwise."""
    n = 200
    a1 = rng.normal(size=(n, 3))
    a1 /= np.linalg.norm(a1, axis=1, keepdims=True)
    a2 = a1 + rng.uniform(0, 0.3, (n, 1)) * rng.normal(size=(n, 3))
    a2 /= np.linalg.norm(a2, axis=1, keepdims=True)
    l1 = np.exp(rng.uniform(np.log(0.1), np.log(1e4), n))
    l2 = np.exp(rng.uniform(np.log(0.1), np.log(1e4), n))
    integral_err, inner_err, product_err = [], [], []
    axes, lam, amp = core.product(a1, l1, 1.0, a2, l2, 1.0)
    ip = core.inner_product(a1, l1, 1.0, a2, l2, 1.0)
    for k in range(n):
        dirs, w = q.lobe_quadrature(a1[k], l1[k])
        ref = w @ core.evaluate(dirs, a1[k][None], [l1[k]], [1.0])
        integral_err.append(core.integral(l1[k], 1.0) / ref - 1)
        dirs, w = q.lobe_quadrature(axes[k], max(lam[k], 1e-3))
        g1 = core.evaluate(dirs, a1[k][None], [l1[k]], [1.0])
        g2 = core.evaluate(dirs, a2[k][None], [l2[k]], [1.0])
        ref = w @ (g1 * g2)
        if ref > 1e-280:
            inner_err.append(ip[k] / ref - 1)
        peak = core.evaluate(axes[k][None], axes[k][None], [lam[k]], [amp[k]])
        direct = core.evaluate(axes[k][None], a1[k][None], [l1[k]], [1.0]) * core.evaluate(
            axes[k][None], a2[k][None], [l2[k]], [1.0]
        )
        if direct[0] > 1e-280:
            product_err.append(peak[0] / direct[0] - 1)
    return {
        "integral": stats(integral_err),
        "inner_product": stats(inner_err),
        "product_pointwise": stats(product_err),
    }


def pct(x: float) -> str:
    if x >= 0.01:
        return f"{100 * x:.1f} %"
    return f"{x:.1e}"


def markdown(r: dict) -> str:
    lines = []
    c = r["cosine_lobe"]
    lines += [
        "| approximation | reference | max error | RMS error |",
        "|---|---|---|---|",
        f"| cosine SG G(·; n, 2.133, 1.170) vs max(0, n·v) | 1-D quad | "
        f"{c['max_abs']:.3f} abs | {pct(c['relative_l2'])} relative L2 |",
    ]
    irr = r["irradiance"]
    for name in (
        "cosine SG (2.133, 1.170)",
        "Hill's fit (BakingLab)",
        "Hill's fit (BakingLab), λ ≥ 1",
        "prtar table (CosineTable)",
    ):
        e = irr[name]
        lines.append(
            f"| irradiance, {name}, axis above the plane | exact 1-D | "
            f"{pct(e['relative_above']['max'])} rel. | {pct(e['relative_above']['rms'])} rel. |"
        )
        lines.append(
            f"| irradiance, {name}, all β, error / ∫G | exact 1-D | "
            f"{e['abs_of_power']['max']:.1e} | {e['abs_of_power']['rms']:.1e} |"
        )
    f = r["fh_table"]
    lines.append(
        f"| f_h table {f['shape'][0]}×{f['shape'][1]}, visible fraction, cell centres | "
        f"exact 1-D | {f['cell_centres']['max']:.1e} abs | {f['cell_centres']['rms']:.1e} abs |"
    )
    lines.append(
        f"| f_h table, visible fraction, 20k random (θd, λ) | exact 1-D | "
        f"{f['random']['max']:.1e} abs | {f['random']['rms']:.1e} abs |"
    )
    for reading, e in r["thesis_sigmoid"].items():
        lines.append(
            f"| thesis f_h fit (eqs. 28–29, {reading} reading), error / ∫G, θd ∈ [−π/2, π/2] | "
            f"exact 1-D | {pct(e['random']['max'])} | {pct(e['random']['rms'])} |"
        )
    cf = r["closed_forms"]
    for name, label in (
        ("integral", "SG integral 2πμ/λ (1 − e^(−2λ))"),
        ("inner_product", "inner product ∫G1G2"),
        ("product_pointwise", "product G1G2 (at the product axis)"),
    ):
        lines.append(
            f"| {label} | lobe quadrature / direct | {cf[name]['max']:.1e} rel. | "
            f"{cf[name]['rms']:.1e} rel. |"
        )
    lines += [
        "",
        "Max relative irradiance error over β ∈ [0, π/2] (axis above the plane), by λ:",
        "",
    ]
    per = irr["per_lambda_max_relative_above"]
    names = ["cosine SG (2.133, 1.170)", "Hill's fit (BakingLab)", "prtar table (CosineTable)"]
    lines.append("| λ | " + " | ".join(names) + " | cosine SG at normal incidence |")
    lines.append("|---" * (len(names) + 2) + "|")
    for lm, row in per.items():
        cells = [pct(row[nm]) for nm in names]
        cells.append(f"{100 * row['cosine SG at normal incidence']:+.1f} %")
        lines.append(f"| {lm:g} | " + " | ".join(cells) + " |")
    lines += ["", "Thesis f_h fit, max |error| / ∫G over θd ∈ [−π/2, π/2], by λ:", ""]
    lines.append("| λ | sigmoid reading | literal reading |")
    lines.append("|---|---|---|")
    ts = r["thesis_sigmoid"]
    for lm in ts["sigmoid"]["per_lambda_max"]:
        lines.append(
            f"| {float(lm):g} | {pct(ts['sigmoid']['per_lambda_max'][lm])} | "
            f"{pct(ts['literal']['per_lambda_max'][lm])} |"
        )
    return "\n".join(lines)


def main() -> int:
    t0 = time.time()
    rng = np.random.default_rng(20240601)
    results = {
        "cosine_lobe": cosine_lobe_fit(),
        "irradiance": irradiance_errors(rng),
        "fh_table": fh_errors(rng),
        "thesis_sigmoid": sigmoid_errors(rng),
        "closed_forms": closed_form_errors(rng),
    }
    results["metadata"] = _common.machine(
        "scipy",
        command=".venv/bin/python benchmarks/accuracy_sg.py",
        seconds=round(time.time() - t0, 1),
    )
    _common.write_json(OUT, results, indent=2, default=str)
    print(markdown(results))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
