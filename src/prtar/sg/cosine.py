"""Irradiance from SG lights: Σ_j ∫ G_j(v) max(0, n·v) dv, accurately (docs/method.md §8).

The single cosine SG of the thesis, G(·; n, 2.133, 1.170) (``prtar.sg.core.cosine_lobe``
then ``inner_product``), overshoots the irradiance of a sharp light at normal incidence by
its amplitude's excess (1.170 where the clamped cosine is 1). This module computes the
integral exactly and tabulates it.

Exact value. Let β be the signed elevation of the light axis p above the tangent plane
(n·p = sin β). Rings of polar angle θ around p keep the arc above the plane,
|φ| ≤ φ0(θ) with cos φ0 = −cot θ tan β, and there n·v = cos θ sin β + sin θ cos β cos φ,
whose arc integral is closed-form; so

    E(β, λ) = ∫_0^2 e^(−λu) [2 φ0 (1 − u) sin β + 2 sin θ cos β sin φ0] du,  u = 1 − cos θ,

a 1-D integral (``prtar.sg.quadrature.halfspace_lobe_integral(β, λ, "cosine")``, relative
error ≲ 1e-9). At normal incidence E(π/2, λ) = 2π/λ · (1 − (1 − e^(−λ))/λ).

Table. The *cosine-weighted visible fraction* E(β, λ) / ∫G ∈ [0, 1] is tabulated over
β ∈ [−π/2, π/2] and ln λ ∈ [ln 0.1, ln 1e5] with the same layout and GPU convention as the
f_h table (``prtar.sg.table``); :func:`irradiance` looks it up (bilinear) and multiplies by
∫G. Its accuracy: docs/accuracy.md, "Spherical Gaussians".

Also here, for comparison and for GPU code that wants no texture: Stephen Hill's fitted
normalised irradiance (used in BakingLab; M. Pettineo, "SG Series part 3", 2016),
:func:`irradiance_hill`.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from prtar.sg import table as _table
from prtar.sg.core import HALF_PI, TWO_PI, cosine_lobe, inner_product, integral
from prtar.sg.core import unit_integral as _sphere
from prtar.sg.quadrature import halfspace_lobe_integral
from prtar.tol import MAX_SHARPNESS, MIN_SHARPNESS

#: Default table layout (rows β, columns ln λ), chosen by measuring the lookup's error
#: (docs/accuracy.md, "Spherical Gaussians").
COSINE_TABLE_SHAPE = (129, 96)
#: ε and δ of the β warp asinh(β/ε) + β/δ (radians); see ``prtar.sg.table``.
COSINE_WARP_WIDTH = 0.004
COSINE_WARP_LINEAR = 0.5


def cosine_fraction_exact(elevation: np.ndarray, sharpness: np.ndarray) -> np.ndarray:
    """E(β, λ) / ∫G: exact cosine-weighted fraction of a unit SG above a plane, in [0, 1].

    Parameters
    ----------
    elevation : (...) float
        β, radians, clamped to [−π/2, π/2].
    sharpness : (...) float
        λ > 0, broadcast against ``elevation``.

    Returns
    -------
    (...) float
    """
    beta, lam = np.broadcast_arrays(
        np.clip(np.asarray(elevation, dtype=float), -HALF_PI, HALF_PI),
        np.asarray(sharpness, dtype=float),
    )
    if np.any(lam <= 0):
        raise ValueError("sharpness must be > 0")
    return np.clip(halfspace_lobe_integral(beta, lam, "cosine") / _sphere(lam), 0.0, 1.0)


class CosineTable(_table.LobeTable):
    """E(β, λ) / ∫G tabulated for bilinear lookup (layout: ``prtar.sg.table``).

    ``theta_range = (−π/2, π/2)`` (β: the light axis' elevation above the tangent plane),
    ``log_sharpness_range = (ln 0.1, ln 1e5)``.

    Below the plane the irradiance falls to 0 faster than bilinear interpolation follows, so
    there only the absolute error (relative to the lobe's power ∫G) is small. The default
    table's accuracy against :func:`cosine_fraction_exact`, and the single cosine SG's beside
    it: docs/accuracy.md, "Spherical Gaussians" (``benchmarks/accuracy_sg.py``).
    """

    @classmethod
    def compute(
        cls,
        shape: tuple[int, int] = COSINE_TABLE_SHAPE,
        warp_width: float = COSINE_WARP_WIDTH,
        warp_linear: float = COSINE_WARP_LINEAR,
        sharpness_range: tuple[float, float] = (MIN_SHARPNESS, MAX_SHARPNESS),
    ) -> CosineTable:
        """Tabulate :func:`cosine_fraction_exact` (cached on disk: ``prtar.sg.table.build``).

        Parameters
        ----------
        shape : (int, int)
            (n_beta, n_lambda).
        warp_width, warp_linear : float
            ε and δ of the β warp, radians.
        sharpness_range : (float, float)
            (λ_lo, λ_hi).

        Returns
        -------
        CosineTable
        """
        return cls.tabulate(
            cosine_fraction_exact,
            shape,
            (-HALF_PI, HALF_PI),
            sharpness_range,
            warp_width,
            warp_linear,
        )


@lru_cache(maxsize=1)
def default_table() -> CosineTable:
    """The module-wide cosine table (computed once per process).

    Returns
    -------
    CosineTable
        The default layout (``COSINE_TABLE_SHAPE``).
    """
    return CosineTable.compute()


def _check(normals, axes, sharpness, amplitude):
    normals = np.asarray(normals, dtype=float)
    axes = np.asarray(axes, dtype=float)
    sharpness = np.asarray(sharpness, dtype=float)
    amplitude = np.asarray(amplitude, dtype=float)
    if normals.ndim != 2 or normals.shape[1] != 3:
        raise ValueError(f"normals must be (m, 3), got {normals.shape}")
    if axes.ndim != 2 or axes.shape[1] != 3:
        raise ValueError(f"axes must be (n, 3), got {axes.shape}")
    n = len(axes)
    if sharpness.shape != (n,):
        raise ValueError(f"sharpness must be ({n},), got {sharpness.shape}")
    if amplitude.shape[:1] != (n,) or amplitude.ndim > 2:
        raise ValueError(f"amplitude must be ({n},) or ({n}, c), got {amplitude.shape}")
    return normals, axes, sharpness, amplitude


def _per_lobe(fraction: np.ndarray, sharpness: np.ndarray, amplitude: np.ndarray) -> np.ndarray:
    """fraction (m, n) × ∫G_j (n[, c]) → (m, n[, c])."""
    power = integral(sharpness, amplitude)  # (n,) or (n, c)
    return fraction[..., None] * power[None] if power.ndim == 2 else fraction * power[None]


def irradiance_per_lobe(
    normals: np.ndarray,
    axes: np.ndarray,
    sharpness: np.ndarray,
    amplitude: np.ndarray,
    table: CosineTable | None = None,
) -> np.ndarray:
    """∫ G_j(v) max(0, n_i·v) dv for every (normal, lobe) pair, by table lookup.

    Parameters
    ----------
    normals : (m, 3) float
        Unit surface normals.
    axes : (n, 3) float
        Unit lobe axes.
    sharpness : (n,) float
        Lobe sharpness λ (below the table's range: a series, :func:`_wide_lobe_fraction`).
    amplitude : (n,) or (n, c) float
        Lobe amplitude μ.
    table : CosineTable, optional
        The table to look up (default: :func:`default_table`).

    Returns
    -------
    (m, n) or (m, n, c) float
    """
    normals, axes, sharpness, amplitude = _check(normals, axes, sharpness, amplitude)
    table = default_table() if table is None else table
    beta = np.arcsin(np.clip(normals @ axes.T, -1.0, 1.0))  # (m, n)
    fraction = table.lookup(beta, sharpness[None])
    wide = sharpness < np.exp(table.log_sharpness_range[0])
    if np.any(wide):
        fraction[:, wide] = _wide_lobe_fraction(beta[:, wide], sharpness[wide])
    return _per_lobe(fraction, sharpness, amplitude)


def _wide_lobe_fraction(beta: np.ndarray, sharpness: np.ndarray) -> np.ndarray:
    """E/∫G for lobes wider than the table (λ below its range), by a series in λ.

    e^(λ(v·p − 1)) = e^(−λ) Σ (λ v·p)^k / k!, and with c = n·p = sin β the cosine-weighted
    moments are ∫ max(0, n·v) dv = π, ∫ (v·p) max(0, n·v) dv = 2π c / 3 and
    ∫ (v·p)² max(0, n·v) dv = π (1 + c²) / 4, so
    E ≈ e^(−λ) [π + λ 2π c / 3 + λ² π (1 + c²) / 8]; the next term is below λ³ π / 6
    (relative error < 2e-4 at λ = 0.1). Clamping λ to the table instead would give a
    near-constant light too much irradiance (docs/accuracy.md, "Spherical Gaussians").
    """
    c = np.sin(beta)
    lam = np.broadcast_to(sharpness, beta.shape)
    e = np.exp(-lam) * (np.pi + lam * TWO_PI * c / 3.0 + lam**2 * np.pi * (1.0 + c * c) / 8.0)
    return e / _sphere(lam)


def irradiance(
    normals: np.ndarray,
    axes: np.ndarray,
    sharpness: np.ndarray,
    amplitude: np.ndarray,
    table: CosineTable | None = None,
) -> np.ndarray:
    """Σ_j ∫ G_j(v) max(0, n·v) dv (table lookup).

    Parameters
    ----------
    normals, axes, sharpness, amplitude, table
        As for :func:`irradiance_per_lobe`.

    Returns
    -------
    (m,) or (m, c) float
    """
    return irradiance_per_lobe(normals, axes, sharpness, amplitude, table).sum(axis=1)


def irradiance_exact(
    normals: np.ndarray, axes: np.ndarray, sharpness: np.ndarray, amplitude: np.ndarray
) -> np.ndarray:
    """As :func:`irradiance` but by the exact 1-D integral (slow; ground truth).

    Parameters
    ----------
    normals : (m, 3) float
        Unit surface normals.
    axes : (n, 3) float
        Unit lobe axes.
    sharpness : (n,) float
        Lobe sharpness λ.
    amplitude : (n,) or (n, c) float
        Lobe amplitude μ.

    Returns
    -------
    (m,) or (m, c) float
    """
    normals, axes, sharpness, amplitude = _check(normals, axes, sharpness, amplitude)
    beta = np.arcsin(np.clip(normals @ axes.T, -1.0, 1.0))
    frac = cosine_fraction_exact(beta, np.broadcast_to(sharpness[None], beta.shape))
    return _per_lobe(frac, sharpness, amplitude).sum(axis=1)


def hill_fraction(cos_angle: np.ndarray, sharpness: np.ndarray) -> np.ndarray:
    """Stephen Hill's fitted normalised irradiance (BakingLab ``SGIrradianceFitted``).

    With n·p = t, λ: scale = 1 + 2e^(−2λ) − 1/λ, bias = (e^(−λ) − e^(−2λ))/λ − e^(−2λ),
    x = √(1 − scale), x0 = 0.36 t, x1 = x / 1.44; y = (x0 + x1)²/x if |x0| ≤ x1 else
    clamp(t, 0, 1); result = scale·y + bias. Irradiance = result · 2πμ/λ (note: the
    *approximate* SG integral 2πμ/λ, as in the source). Returned here is that irradiance
    divided by the exact ∫G, to compare with the table's fraction.

    Meant for λ ≳ 1 (its error against the exact integral: docs/accuracy.md, "Spherical
    Gaussians"); it goes negative for wide lobes, e.g. λ = 0.1 (scale = 1 + 2e^(−2λ) − 1/λ < 0).

    Parameters
    ----------
    cos_angle : (...) float
        t = n·p.
    sharpness : (...) float
        λ > 0, broadcast against ``cos_angle``.

    Returns
    -------
    (...) float
        Hill's irradiance over the exact ∫G of a unit lobe.
    """
    t = np.asarray(cos_angle, dtype=float)
    lam = np.asarray(sharpness, dtype=float)
    eml = np.exp(-lam)
    em2l = eml * eml
    scale = 1.0 + 2.0 * em2l - 1.0 / lam
    bias = (eml - em2l) / lam - em2l
    x = np.sqrt(np.maximum(1.0 - scale, 0.0))
    x0 = 0.36 * t
    x1 = x / (4.0 * 0.36)
    smooth = np.abs(x0) <= x1
    y = np.where(smooth, (x0 + x1) ** 2 / np.where(x > 0, x, 1.0), np.clip(t, 0.0, 1.0))
    return (scale * y + bias) / -np.expm1(-2.0 * lam)  # × (2π/λ) / ∫G


def irradiance_hill(
    normals: np.ndarray, axes: np.ndarray, sharpness: np.ndarray, amplitude: np.ndarray
) -> np.ndarray:
    """Σ_j irradiance by Hill's fit (no table; a few flops per pair).

    Parameters
    ----------
    normals, axes, sharpness, amplitude
        As for :func:`irradiance_exact`.

    Returns
    -------
    (m,) or (m, c) float
    """
    normals, axes, sharpness, amplitude = _check(normals, axes, sharpness, amplitude)
    frac = hill_fraction(normals @ axes.T, sharpness[None])
    return _per_lobe(frac, sharpness, amplitude).sum(axis=1)


def irradiance_cosine_sg(
    normals: np.ndarray, axes: np.ndarray, sharpness: np.ndarray, amplitude: np.ndarray
) -> np.ndarray:
    """The thesis's route: Σ_j ⟨G(·; n, 2.133, 1.170), G_j⟩ (for comparison).

    Parameters
    ----------
    normals, axes, sharpness, amplitude
        As for :func:`irradiance_exact`.

    Returns
    -------
    (m,) or (m, c) float
    """
    normals, axes, sharpness, amplitude = _check(normals, axes, sharpness, amplitude)
    cn, cs, ca = cosine_lobe(normals[:, None, :])
    amp = amplitude[None]
    ca = ca[..., None] if amp.ndim == 3 else ca
    return inner_product(cn, cs, ca, axes[None], sharpness[None], amp).sum(axis=1)
