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

    Parameters
    ----------
    center : (3,) float
        The peak's direction (normalised here).
    width : float
        The peak's width, radians (> 0): θ' panels double from it.
    n_theta : int
        Gauss points per θ' panel.
    n_phi : int
        Azimuth samples.

    Returns
    -------
    directions : (q, 3) float
        Unit directions.
    weights : (q,) float
        Steradians.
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

    Parameters
    ----------
    directions : (n, m, 3) float
        Unit directions per point.
    axes : (n, k, 3) float
        Unit lobe axes per point.
    sharpness : (n, k) float
    amplitude : (n, k, c) float

    Returns
    -------
    (n, m, c) float
    """
    cos = np.einsum("nmd,nkd->nmk", directions, axes)
    return np.einsum("nmk,nkc->nmc", np.exp(sharpness[:, None, :] * (cos - 1.0)), amplitude)


def mirror(normal: np.ndarray, view: np.ndarray) -> np.ndarray:
    """The mirror direction 2(o·n)n − o.

    Parameters
    ----------
    normal, view : (3,) float
        Unit n and o.

    Returns
    -------
    (3,) float
    """
    return 2.0 * np.dot(view, normal) * normal - view


def lobe_fit_errors(
    material, normal, view, uv=None, tangent=None, width=None, rule=None
) -> tuple[float, float]:
    """How well the SG specular lobes match the analytic specular term, both × cos θ_i, over
    incident directions in the upper hemisphere (all colour channels together):

    relative L2 = √( ∫ |ρ*_s cos − ρ_s cos|² di / ∫ |ρ_s cos|² di )   (the shape)
    albedo error = ∫ ρ*_s cos di / ∫ ρ_s cos di − 1                   (the energy, signed)

    Parameters
    ----------
    material : Material
    normal, view : (3,) float
        Unit n and o.
    uv : (2,) float, optional
        Texture coordinates.
    tangent : (3,) or (4,) float, optional
        For anisotropic models.
    width : float, optional
        Quadrature width, radians; default 1/√(max lobe sharpness), the sharpest lobe.
    rule : callable, optional
        ``rule(mirror (3,), max sharpness) -> (directions, weights)`` replacing
        :func:`peak_quadrature` (e.g. ``prtar.sg.quadrature.lobe_quadrature``, for a
        cross-check).

    Returns
    -------
    relative_l2 : float
    albedo_error : float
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
    """The relative L2 part of :func:`lobe_fit_errors`.

    Parameters
    ----------
    material, normal, view, uv, tangent, width, rule
        As for :func:`lobe_fit_errors`.

    Returns
    -------
    float
    """
    return lobe_fit_errors(material, normal, view, uv, tangent, width, rule)[0]


def directional_albedo(
    material, normal, view, uv=None, width=0.05, specular_only=False, center=None
):
    """∫ ρ(o, i) cos θ_i di over the upper hemisphere (the white-furnace reflectance).

    Parameters
    ----------
    material : Material
    normal, view : (3,) float
        Unit n and o.
    uv : (2,) float, optional
        Texture coordinates.
    width : float
        :func:`peak_quadrature`'s width, radians.
    specular_only : bool
        The specular term alone (no a/π).
    center : (3,) float, optional
        Quadrature centre, default the mirror direction; the normal makes the horizon a
        node boundary (exact for a diffuse BRDF).

    Returns
    -------
    (3,) float
    """
    n = np.asarray(normal, dtype=float)[None]
    o = np.asarray(view, dtype=float)[None]
    uvs = None if uv is None else np.asarray(uv, dtype=float)[None]
    c = mirror(n[0], o[0]) if center is None else np.asarray(center, dtype=float)
    d, w = peak_quadrature(c, width)
    cos = np.maximum(d @ n[0], 0.0)
    f = material.specular_brdf if specular_only else material.brdf
    return np.sum((w * cos)[:, None] * f(n, o, d[None], uvs)[0], axis=0)
