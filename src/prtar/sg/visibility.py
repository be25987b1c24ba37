"""The SG–visibility integrals of docs/method.md §3 (thesis eqs. 26–31): f_h, its table, G ⊗ V.

Model: near the lobe axis p the visibility boundary is a great circle at signed angular
distance θd = V^d(p) (the SSDF at p, radians, > 0 when p is visible) from p. Then

    f_h(θd, λ) = ∫_{v·b ≥ 0} exp(λ (v·p − 1)) dv,   p·b = sin θd,

the integral of a unit SG over that hemisphere.

Exact value (:func:`fh_exact`), for |θd| ≤ π/2: rings of polar angle θ around p keep the
visible arc |φ| ≤ φ0(θ), cos φ0 = −cot θ tan θd, so

    f_h = ∫_0^2 e^(−λu) 2 φ0(u) du,   u = 1 − cos θ,

a 1-D integral done by composite Gauss–Legendre on panels that resolve both e^(−λu) and
the √-ends of φ0 (``prtar.sg.quadrature.halfspace_lobe_integral``; relative error ≲ 1e-9
against an independent Bessel-I0 reduction, see tests). f_h(π/2, λ) = 2π/λ (1 − e^(−λ))
(the thesis's eq. 31 drops the minus sign) and f_h(θd) + f_h(−θd) = ∫G = 2π/λ (1 − e^(−2λ)).

Beyond |θd| = π/2 no great circle is that far from p (an SSDF can reach ±π: the nearest
occluded direction is farther than a hemisphere away). We extend with the spherical-cap
model: for θd > π/2 the visible set contains the cap of radius θd around p,

    f = 2π/λ (1 − e^(λ(cos θd − 1))),

and for θd < −π/2 only the cap of radius π − |θd| around −p is visible,

    f = 2π/λ (e^(λ(cos|θd| − 1)) − e^(−2λ)).

Both meet the hemisphere formula at ±π/2 (continuous), are monotone in θd, give 0 at
θd = −π and the full integral ∫G at θd = +π.

Normalisation of the product (eq. 30). The thesis scales the amplitude by
f_h(θd, λ) / f_h(π/2, λ) (relative to the hemisphere). prtar scales it by the *visible
fraction* f_h(θd, λ) / ∫G, so that an unoccluded lobe (θd = π) keeps its amplitude exactly
and the result never exceeds 1. The two agree for λ ≫ 1 (f_h(π/2) → ∫G); for wide lobes the
thesis's factor exceeds 1 when θd > π/2 (e.g. 1.9 at λ = 0.1, θd = π).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from prtar.sg import table as _table
from prtar.sg.core import HALF_PI, TWO_PI, _amp
from prtar.sg.core import unit_integral as _sphere
from prtar.sg.quadrature import halfspace_lobe_integral
from prtar.tol import MAX_SHARPNESS, MIN_SHARPNESS

#: Default table layout (rows θd, columns ln λ), chosen so the bilinear lookup's max abs
#: error in the visible fraction is ≤ 1e-3 (measured: docs/accuracy.md, "Spherical Gaussians").
FH_TABLE_SHAPE = (257, 96)
#: Nominal ε of the θd warp asinh(θd/ε) + θd/δ (radians); the table nudges it so that
#: θd = ±π/2 (where the cap extension makes f_h's slope jump) are nodes.
FH_WARP_WIDTH = 0.002
#: δ of the θd warp (radians): caps the node spacing far from θd = 0.
FH_WARP_LINEAR = 0.5


def fh_exact(theta_d: np.ndarray, sharpness: np.ndarray) -> np.ndarray:
    """Exact f_h(θd, λ) (module docstring), with the cap model beyond |θd| > π/2.

    Parameters
    ----------
    theta_d : (...) float
        θd, radians (clamped to [−π, π]).
    sharpness : (...) float
        λ > 0, broadcast against ``theta_d``.

    Returns
    -------
    (...) float
    """
    theta_d, lam = np.broadcast_arrays(
        np.clip(np.asarray(theta_d, dtype=float), -np.pi, np.pi),
        np.asarray(sharpness, dtype=float),
    )
    if np.any(lam <= 0):
        raise ValueError("sharpness must be > 0")
    out = np.empty(theta_d.shape)
    mid = np.abs(theta_d) <= HALF_PI
    out[mid] = halfspace_lobe_integral(theta_d[mid], lam[mid])
    hi = theta_d > HALF_PI
    out[hi] = TWO_PI / lam[hi] * -np.expm1(lam[hi] * (np.cos(theta_d[hi]) - 1.0))
    lo = theta_d < -HALF_PI
    c = np.cos(np.abs(theta_d[lo]))
    # e^(λ(c − 1)) − e^(−2λ) = e^(λ(c − 1)) (1 − e^(−λ(1 + c))), no overflow
    out[lo] = TWO_PI / lam[lo] * np.exp(lam[lo] * (c - 1.0)) * -np.expm1(-lam[lo] * (1.0 + c))
    return out


def visible_fraction_exact(theta_d: np.ndarray, sharpness: np.ndarray) -> np.ndarray:
    """f_h(θd, λ) / ∫G ∈ [0, 1], exact (slow: ~1000 integrand evaluations per point).

    Parameters
    ----------
    theta_d : (...) float
        θd, radians.
    sharpness : (...) float
        λ > 0, broadcast against ``theta_d``.

    Returns
    -------
    (...) float
    """
    theta_d, lam = np.broadcast_arrays(
        np.asarray(theta_d, dtype=float), np.asarray(sharpness, dtype=float)
    )
    return np.clip(fh_exact(theta_d, lam) / _sphere(lam), 0.0, 1.0)


class FhTable(_table.LobeTable):
    """The visible fraction f_h(θd, λ) / ∫G tabulated for bilinear lookup (CPU and GPU).

    ``values (n_theta, n_lambda) float32`` ∈ [0, 1]; ``theta_range = (−π, π)``;
    ``log_sharpness_range = (ln 0.1, ln 1e5)``; θd axis warped by asinh(θd / ε) — the
    layout, the texel-centre convention and the GLSL sampling code are in
    ``prtar.sg.table``. Outside the ranges the lookup clamps (λ < 0.1 uses λ = 0.1, etc.).

    The default table's accuracy against :func:`visible_fraction_exact`, and where its
    largest errors sit: docs/accuracy.md, "Spherical Gaussians" (``benchmarks/accuracy_sg.py``).
    """

    @classmethod
    def compute(
        cls,
        shape: tuple[int, int] = FH_TABLE_SHAPE,
        warp_width: float = FH_WARP_WIDTH,
        warp_linear: float = FH_WARP_LINEAR,
        sharpness_range: tuple[float, float] = (MIN_SHARPNESS, MAX_SHARPNESS),
    ) -> FhTable:
        """Tabulate :func:`visible_fraction_exact` (its time: docs/benchmarks.md, "Spherical
        Gaussians"), ε matched so that θd = ±π/2 are nodes.

        Parameters
        ----------
        shape : (int, int)
            (n_theta, n_lambda); n_theta odd.
        warp_width, warp_linear : float
            The nominal ε and the δ of the θd warp, radians.
        sharpness_range : (float, float)
            (λ_lo, λ_hi).

        Returns
        -------
        FhTable
        """
        eps = _table.matched_warp_width(shape[0], np.pi, HALF_PI, warp_width, warp_linear)
        return cls.tabulate(
            visible_fraction_exact, shape, (-np.pi, np.pi), sharpness_range, eps, warp_linear
        )


@lru_cache(maxsize=1)
def default_table() -> FhTable:
    """The module-wide f_h table (computed once per process).

    Returns
    -------
    FhTable
        The default layout (``FH_TABLE_SHAPE``).
    """
    return FhTable.compute()


def visible_fraction(theta_d: np.ndarray, sharpness: np.ndarray) -> np.ndarray:
    """f_h(θd, λ) / ∫G by table lookup.

    Parameters
    ----------
    theta_d : (...) float
        θd, radians.
    sharpness : (...) float
        λ, broadcast against ``theta_d``.

    Returns
    -------
    (...) float
        In [0, 1].
    """
    return default_table().lookup(theta_d, sharpness)


def ssdf_product(
    axes: np.ndarray, sharpness: np.ndarray, amplitude: np.ndarray, theta_d: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """G ⊗ V (eq. 30, prtar's normalisation): the same lobe, amplitude × visible fraction.

    Parameters
    ----------
    axes : (..., 3) float
        Unit lobe axes.
    sharpness : (...) float
        Lobe sharpness λ.
    amplitude : (...) or (..., c) float
        Lobe amplitude μ.
    theta_d : (...) float
        The SSDF at each axis, radians.

    Returns
    -------
    axes : (..., 3) float
        Unchanged.
    sharpness : (...) float
        Unchanged.
    amplitude : (...) or (..., c) float
        μ · f_h(θd, λ)/∫G.
    """
    frac = visible_fraction(theta_d, sharpness)
    amplitude = np.asarray(amplitude, dtype=float)
    return (
        np.asarray(axes, dtype=float),
        np.asarray(sharpness, dtype=float),
        amplitude * _amp(amplitude, frac),
    )


def ssdf_inner_product(
    sharpness: np.ndarray, amplitude: np.ndarray, theta_d: np.ndarray
) -> np.ndarray:
    """G · V ≈ μ f_h(θd, λ) (eq. 26), via the table.

    Parameters
    ----------
    sharpness : (...) float
        Lobe sharpness λ.
    amplitude : (...) or (..., c) float
        Lobe amplitude μ.
    theta_d : (...) float
        The SSDF at each axis, radians.

    Returns
    -------
    (...) or (..., c) float
        The shape of ``amplitude``.
    """
    frac = visible_fraction(theta_d, sharpness) * _sphere(np.asarray(sharpness, dtype=float))
    amplitude = np.asarray(amplitude, dtype=float)
    return amplitude * _amp(amplitude, frac)


def thesis_sigmoid_k(sharpness: np.ndarray) -> np.ndarray:
    """k_λ ≈ 0.204λ³ − 0.892λ² + 2.995λ + 0.067 (thesis eq. 29).

    Parameters
    ----------
    sharpness : (...) float
        λ.

    Returns
    -------
    (...) float
    """
    lam = np.asarray(sharpness, dtype=float)
    return ((0.204 * lam - 0.892) * lam + 2.995) * lam + 0.067


def fh_thesis_sigmoid(
    theta_d: np.ndarray, sharpness: np.ndarray, reading: str = "sigmoid"
) -> np.ndarray:
    """The thesis's fit of f_h (eqs. 28–29), kept only to report its error.

    As printed: f_h ≈ (1.05 / (1 + k_λ e^θd) + (1 − 1.05)/2) · 2π/λ (1 − e^(−λ)). Read
    literally (``reading="literal"``) it *decreases* with θd, so the intended form is
    surely the logistic ``reading="sigmoid"``: 1.05 / (1 + e^(−k_λ θd)) − 0.025 (= ½ at
    θd = 0). Neither is clamped; both are compared in ``docs/accuracy.md``.

    Parameters
    ----------
    theta_d : (...) float
        θd, radians.
    sharpness : (...) float
        λ, broadcast against ``theta_d``.
    reading : {"sigmoid", "literal"}
        Which reading of eq. 28.

    Returns
    -------
    (...) float
        The fitted f_h.
    """
    theta_d = np.asarray(theta_d, dtype=float)
    lam = np.asarray(sharpness, dtype=float)
    k = thesis_sigmoid_k(lam)
    if reading == "sigmoid":
        s = 1.05 / (1.0 + np.exp(np.clip(-k * theta_d, -700, 700)))
    elif reading == "literal":
        s = 1.05 / (1.0 + k * np.exp(theta_d))
    else:
        raise ValueError(f"reading must be 'sigmoid' or 'literal', got {reading!r}")
    return (s + (1.0 - 1.05) / 2.0) * TWO_PI / lam * -np.expm1(-lam)
