"""Reference integration for BRDF checks: a sphere quadrature concentrated around a peak.

Sharp specular lobes (sharpness up to ~10⁴) defeat uniform grids, so the nodes are polar
around a chosen centre c (the mirror direction): polar angle θ' ∈ [0, π] by composite
Gauss-Legendre on breakpoints 0, w, 2w, 4w, … , π (w the lobe's angular width), azimuth φ'
by the periodic trapezoid rule (spectrally accurate). Weights are sin θ' dθ' dφ', so
Σ weights = 4π to rounding, and an SG of sharpness λ ≤ 1/w² integrates to ~1e-10.
Used by the tests and by ``benchmarks/accuracy_brdf.py``.

Kept separate from ``prtar.sg.quadrature.lobe_quadrature`` on purpose (a different rule:
panels in θ' with a plain Gauss rule, not in u = 1 − cos θ with end clustering) so that the
two can cross-check each other (``accuracy_brdf.py`` reports their max difference).
"""

from __future__ import annotations

import numpy as np

from prtar.materials.lobes import tangent_frame


def peak_quadrature(
    center: np.ndarray, width: float, n_theta: int = 24, n_phi: int = 96
) -> tuple[np.ndarray, np.ndarray]:
    """Nodes and weights over the whole sphere, dense near ``center``.

    center : (3,) unit;  width : radians (> 0);  n_theta : Gauss points per θ' segment
    returns : directions (q, 3) unit, weights (q,) steradians
    """
    c = np.asarray(center, dtype=float)
    c = c / np.linalg.norm(c)
    w = float(np.clip(width, 1e-4, 1.0))
    brk = np.concatenate([[0.0], w * 2.0 ** np.arange(0, 30)])
    brk = np.unique(np.append(brk[brk < np.pi], [np.pi / 2, np.pi]))  # π/2: a horizon at c
    x, gw = np.polynomial.legendre.leggauss(n_theta)
    lo, hi = brk[:-1, None], brk[1:, None]
    theta = (0.5 * (hi - lo) * x + 0.5 * (hi + lo)).ravel()
    wt = (0.5 * (hi - lo) * gw).ravel() * np.sin(theta)
    phi = 2.0 * np.pi * np.arange(n_phi) / n_phi
    t, b, n = tangent_frame(c[None])
    st, ct = np.sin(theta)[:, None], np.cos(theta)[:, None]
    d = (
        (st * np.cos(phi))[..., None] * t[0]
        + (st * np.sin(phi))[..., None] * b[0]
        + ct[..., None] * n[0]
    )
    weights = (wt[:, None] * np.full(n_phi, 2.0 * np.pi / n_phi)).ravel()
    return d.reshape(-1, 3), weights


def evaluate_lobes(
    directions: np.ndarray, axes: np.ndarray, sharpness: np.ndarray, amplitude: np.ndarray
) -> np.ndarray:
    """Σ_k G(i; p_k, λ_k, μ_k) per point.

    directions : (n, m, 3);  axes : (n, k, 3);  sharpness : (n, k);  amplitude : (n, k, c)
    returns : (n, m, c)
    """
    cos = np.einsum("nmd,nkd->nmk", directions, axes)
    return np.einsum("nmk,nkc->nmc", np.exp(sharpness[:, None, :] * (cos - 1.0)), amplitude)


def mirror(normal: np.ndarray, view: np.ndarray) -> np.ndarray:
    """2(o·n)n − o for single vectors (3,)."""
    return 2.0 * np.dot(view, normal) * normal - view


def lobe_fit_errors(
    material, normal, view, uv=None, tangent=None, width=None, rule=None
) -> tuple[float, float]:
    """How well the SG specular lobes match the analytic specular term, both × cos θ_i, over
    incident directions in the upper hemisphere (all colour channels together):

    relative L2 = √( ∫ |ρ*_s cos − ρ_s cos|² di / ∫ |ρ_s cos|² di )   (the shape)
    albedo error = ∫ ρ*_s cos di / ∫ ρ_s cos di − 1                   (the energy, signed)

    normal, view : (3,) unit;  uv : (2,) or None;  tangent : (3,) / (4,) or None
    width : quadrature width (radians); default 1/√(max lobe sharpness), the sharpest lobe.
    rule : optional callable(mirror (3,), max sharpness) → (directions, weights) replacing
    :func:`peak_quadrature` (e.g. ``prtar.sg.quadrature.lobe_quadrature``, for a cross-check)
    returns : (relative L2, albedo error)
    """
    n = np.asarray(normal, dtype=float)[None]
    o = np.asarray(view, dtype=float)[None]
    uvs = None if uv is None else np.asarray(uv, dtype=float)[None]
    tg = None if tangent is None else np.asarray(tangent, dtype=float)[None]
    axes, sharp, amp = material.specular_lobes(n, o, uvs, tangents=tg)
    if width is None:
        width = 1.0 / np.sqrt(max(float(sharp.max()), 1.0))
    if rule is None:
        d, w = peak_quadrature(mirror(n[0], o[0]), width)
    else:
        d, w = rule(mirror(n[0], o[0]), float(sharp.max()))
    cos = d @ n[0]
    up = cos > 0
    d, w, cos = d[up], w[up], cos[up]
    approx = evaluate_lobes(d[None], axes, sharp, amp)[0] * cos[:, None]
    exact = material.specular_brdf(n, o, d[None], uvs, tangents=tg)[0] * cos[:, None]
    num = np.sum(w[:, None] * (approx - exact) ** 2)
    den = np.sum(w[:, None] * exact**2)
    albedo = np.sum(w[:, None] * approx) / np.sum(w[:, None] * exact) - 1.0
    return float(np.sqrt(num / den)), float(albedo)


def lobe_fit_error(material, normal, view, uv=None, tangent=None, width=None, rule=None):
    """The relative L2 part of :func:`lobe_fit_errors`."""
    return lobe_fit_errors(material, normal, view, uv, tangent, width, rule)[0]


def directional_albedo(
    material, normal, view, uv=None, width=0.05, specular_only=False, center=None
):
    """∫ ρ(o, i) cos θ_i di over the upper hemisphere (the white-furnace reflectance), (3,).

    center : quadrature centre, default the mirror direction; the normal makes the horizon a
    node boundary (exact for a diffuse BRDF).
    """
    n = np.asarray(normal, dtype=float)[None]
    o = np.asarray(view, dtype=float)[None]
    uvs = None if uv is None else np.asarray(uv, dtype=float)[None]
    c = mirror(n[0], o[0]) if center is None else np.asarray(center, dtype=float)
    d, w = peak_quadrature(c, width)
    cos = np.maximum(d @ n[0], 0.0)
    f = material.specular_brdf if specular_only else material.brdf
    return np.sum((w * cos)[:, None] * f(n, o, d[None], uvs)[0], axis=0)
