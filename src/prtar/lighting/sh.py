"""Real spherical harmonics: basis, projection, and irradiance (Ramamoorthi & Hanrahan 2001).

Convention (Sloan's "order"): ``order`` = number of bands, so order n has n² coefficients,
l = 0 … n − 1, index l² + l + m. "SH-L2" in docs/method.md §8 (9 coefficients) is ``order=3``.

    Y_l0 = K_l0 P_l(cos θ),   Y_lm = √2 K_lm cos(mφ) P_l^m(cos θ),
    Y_l,−m = √2 K_lm sin(mφ) P_l^m(cos θ),   K_lm = √((2l+1)/(4π) · (l−m)!/(l+m)!)

with the associated Legendre functions *without* the Condon–Shortley phase (so Y_11 ∝ +x,
Y_1,−1 ∝ +y, Y_10 ∝ +z). θ, φ are taken from +Z and +X as in :mod:`prtar.sg.grids`; the basis
is orthonormal over the sphere in any case.

Irradiance: E(n) = ∫ L(v) max(0, n·v) dv = Σ_lm Â_l L_lm Y_lm(n), with the clamped-cosine's
zonal coefficients Â_0 = π, Â_1 = 2π/3, Â_2 = π/4, Â_l = 0 for odd l > 1 and, for even l,
Â_l = 2π (−1)^(l/2 − 1) / ((l + 2)(l − 1)) · l! / (2^l ((l/2)!)²)   (Ramamoorthi & Hanrahan 2001).
"""

from __future__ import annotations

from math import factorial, pi, sqrt

import numpy as np

from prtar.sg import grids


def sh_basis(directions: np.ndarray, order: int) -> np.ndarray:
    """Real SH basis functions.

    Parameters
    ----------
    directions : (n, 3) float
        Unit directions.
    order : int
        Number of bands (order² functions).

    Returns
    -------
    (n, order²) float
    """
    d = np.asarray(directions, dtype=float)
    if d.ndim != 2 or d.shape[1] != 3:
        raise ValueError(f"directions must be (n, 3), got {d.shape}")
    order = int(order)
    if order < 1:
        raise ValueError(f"order must be ≥ 1, got {order}")
    x, y, z = d[:, 0], d[:, 1], np.clip(d[:, 2], -1.0, 1.0)
    phi = np.arctan2(y, x)
    sin_theta = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    out = np.empty((len(d), order * order))
    # P_m^m = (2m − 1)!! sin^m θ (no Condon–Shortley phase), then upward recurrence in l.
    pmm = np.ones_like(z)
    for m in range(order):
        if m > 0:
            pmm = pmm * (2 * m - 1) * sin_theta
        p_prev, p = np.zeros_like(z), pmm
        for l in range(m, order):
            if l == m + 1:
                p_prev, p = p, z * (2 * m + 1) * pmm
            elif l > m + 1:
                p_prev, p = p, ((2 * l - 1) * z * p - (l + m - 1) * p_prev) / (l - m)
            k = sqrt((2 * l + 1) / (4 * pi) * factorial(l - m) / factorial(l + m))
            if m == 0:
                out[:, l * l + l] = k * p
            else:
                out[:, l * l + l + m] = sqrt(2.0) * k * np.cos(m * phi) * p
                out[:, l * l + l - m] = sqrt(2.0) * k * np.sin(m * phi) * p
    return out


def project(
    values: np.ndarray, directions: np.ndarray, weights: np.ndarray, order: int
) -> np.ndarray:
    """SH coefficients L_lm = Σ_k w_k L(v_k) Y_lm(v_k) (quadrature with solid-angle weights).

    Parameters
    ----------
    values : (n,) or (n, c) float
        L at the quadrature directions.
    directions : (n, 3) float
        Unit directions.
    weights : (n,) float
        Solid angles, steradians.
    order : int
        Number of bands.

    Returns
    -------
    (order²,) or (order², c) float
    """
    basis = sh_basis(directions, order)
    return (basis * np.asarray(weights, dtype=float)[:, None]).T @ np.asarray(values, dtype=float)


def project_equirect(env: np.ndarray, order: int) -> np.ndarray:
    """:func:`project` of an equirectangular map over all its pixels (``prtar.sg.grids``).

    Parameters
    ----------
    env : (H, W, c) array
        Equirectangular map.
    order : int
        Number of bands.

    Returns
    -------
    (order², c) float
    """
    h, w = env.shape[:2]
    return project(
        env.reshape(h * w, -1),
        grids.equirect_directions(h, w).reshape(-1, 3),
        grids.equirect_solid_angles(h, w).reshape(-1),
        order,
    )


def cosine_zonal(order: int) -> np.ndarray:
    """Â_l of max(0, cos θ) for l = 0 … order − 1 (module docstring).

    Parameters
    ----------
    order : int
        Number of bands.

    Returns
    -------
    (order,) float
    """
    out = np.zeros(int(order))
    for l in range(int(order)):
        if l == 0:
            out[l] = pi
        elif l == 1:
            out[l] = 2.0 * pi / 3.0
        elif l % 2 == 0:
            half = l // 2
            out[l] = (
                2.0
                * pi
                * (-1) ** (half - 1)
                / ((l + 2) * (l - 1))
                * factorial(l)
                / (2**l * factorial(half) ** 2)
            )
    return out


def irradiance(coefficients: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """E(n) = Σ Â_l L_lm Y_lm(n) from SH radiance.

    Parameters
    ----------
    coefficients : (order²,) or (order², c) float
        SH radiance L_lm.
    normals : (n, 3) float
        Unit normals.

    Returns
    -------
    (n,) or (n, c) float
    """
    coefficients = np.asarray(coefficients, dtype=float)
    order = int(round(sqrt(coefficients.shape[0])))
    if order * order != coefficients.shape[0]:
        raise ValueError(f"coefficient count must be a square, got {coefficients.shape[0]}")
    zonal = np.repeat(cosine_zonal(order), 2 * np.arange(order) + 1)
    scaled = coefficients * (zonal if coefficients.ndim == 1 else zonal[:, None])
    return sh_basis(normals, order) @ scaled


def sg_coefficients(
    axes: np.ndarray, sharpness: np.ndarray, amplitude: np.ndarray, order: int = 3
) -> np.ndarray:
    """SH projection of an SG mixture Σ_j μ_j exp(λ_j (v·p_j − 1)), in closed form (order ≤ 3).

    A zonal function f(v·p) has coefficients 2π ∫₋₁¹ f(t) P_l(t) dt · Y_lm(p) (Funk–Hecke);
    for the SG, with e = e^(−2λ):
    I_0 = (1 − e)/λ,  I_1 = 1/λ − 1/λ² + e (1/λ + 1/λ²),
    I_2 = (3 J_2 − I_0)/2,  J_2 = ∫ t² e^(λ(t−1)) dt = 1/λ − 2/λ² + 2/λ³ − e (1/λ + 2/λ² + 2/λ³).

    Parameters
    ----------
    axes : (j, 3) float
        Unit lobe axes.
    sharpness : (j,) float
        Lobe sharpness λ.
    amplitude : (j,) or (j, c) float
        Lobe amplitude μ.
    order : int
        Number of bands, ≤ 3.

    Returns
    -------
    (order²,) or (order², c) float
    """
    order = int(order)
    if not 1 <= order <= 3:
        raise ValueError(f"order must be 1 … 3, got {order}")
    axes = np.asarray(axes, dtype=float).reshape(-1, 3)
    lam = np.asarray(sharpness, dtype=float).reshape(-1)
    amplitude = np.asarray(amplitude, dtype=float)
    e = np.exp(-2.0 * lam)
    i0 = -np.expm1(-2.0 * lam) / lam
    i1 = 1 / lam - 1 / lam**2 + e * (1 / lam + 1 / lam**2)
    j2 = 1 / lam - 2 / lam**2 + 2 / lam**3 - e * (1 / lam + 2 / lam**2 + 2 / lam**3)
    zonal = np.stack([i0, i1, 0.5 * (3.0 * j2 - i0)], axis=1)[:, :order]  # (j, order)
    per_band = np.repeat(zonal, 2 * np.arange(order) + 1, axis=1)  # (j, order²)
    weights = 2.0 * pi * per_band * sh_basis(axes, order)  # (j, order²)
    return weights.T @ amplitude


def rotation_matrix(rotation: np.ndarray, order: int) -> np.ndarray:
    """D (order², order²) with c' = D c: the coefficients of f(Rᵀ ω) from those of f(ω).

    c'_j = ∫ f(Rᵀω) Y_j(ω) dω = ∫ f(u) Y_j(R u) du, and each band spans a rotation-invariant
    space, so Y(R u) = Y(u) M exactly and D = Mᵀ; M is solved from the basis at 4·order²
    Fibonacci directions (least squares, well posed).

    Parameters
    ----------
    rotation : (3, 3) or (4, 4) float
        A proper rotation R (of a 4×4, its upper-left 3×3).
    order : int
        Number of bands.

    Returns
    -------
    (order², order²) float
        D.
    """
    rotation = np.asarray(rotation, dtype=float)[:3, :3]
    d = grids.fibonacci_directions(4 * int(order) ** 2)
    dt, *_ = np.linalg.lstsq(sh_basis(d, order), sh_basis(d @ rotation.T, order), rcond=None)
    return dt.T
