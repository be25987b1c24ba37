"""Diffuse light: fit an SG mixture L*(v) = Σ_j G(v; p_j, λ_j, μ_j) to an environment map.

The fit (docs/method.md §1 run-time step 2, §8) minimises, over a downsampled equirectangular grid
v_k with solid angles w_k (``FIT_HEIGHT`` × 2·``FIT_HEIGHT``),

    f = Σ_k w_k |F_k − L_k|² / Σ_k w_k |L_k|²  +  β Σ_i |E*_i − E_i|² / Σ_i |E_i|²

F_k = Σ_j μ_j exp(λ_j (v_k·p_j − 1)) the mixture's radiance and E_i = Σ_k w_k max(0, n_i·v_k) L_k
the irradiance at ``IRRADIANCE_NORMALS`` Fibonacci normals (E*_i the same sum over F),
evaluated as ‖S_k V_kᵀ (F − L)‖² through the leading singular vectors of the cosine matrix
(irradiance is smooth: 31 of 256 carry it to 1 %; the fit's error is unchanged). The
first term keeps the lobes where the light is (directional detail for shadows); the second
is what a diffuse surface sees, which a pure radiance fit gets wrong (docs/method.md §8). Both are
quadratic in F, so with R = ∂f/∂F the analytic gradient is

    ∂f/∂μ_j = Σ_k g_kj R_k,   ∂f/∂λ_j = Σ_k g_kj (R_k·μ_j)(v_k·p_j − 1),
    ∂f/∂p_j = λ_j Σ_k g_kj (R_k·μ_j) v_k,   g_kj = exp(λ_j (v_k·p_j − 1)).

Parameters per lobe: an unnormalised axis q (p = q/|q|, ∂p/∂q = (I − p pᵀ)/|q|), log λ
bounded to [log ``MIN_SHARPNESS``, log ``MAX_SHARPNESS``] (sharper lobes are not resolved by
the grid), and RGB μ ≥ 0 — L-BFGS-B (scipy) with bounds. Initialisation: greedily from the
brightest regions of the residual, λ from each region's half-maximum solid angle. A warm start
reuses the previous lobes (a live feed changes little between frames).

Finally the amplitudes are re-solved with non-negative least squares (scipy ``nnls``; f is
linear in μ given axes and sharpness) using the *analytic* SG irradiance that
:meth:`prtar.lighting.Light.irradiance` evaluates, so the stored light is optimal for the
operator the renderer uses, not only for the grid quadrature.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.optimize import fmin_l_bfgs_b, nnls

from prtar.lighting.envmap import downsample_equirect
from prtar.sg import grids
from prtar.sg.core import SGArray
from prtar.sg.cosine import irradiance_per_lobe

#: Fit grid height (width is twice this); 32 → 5.6° pixels, 2,048 directions.
FIT_HEIGHT = 32
#: Number of normals for the irradiance term of the loss.
IRRADIANCE_NORMALS = 256
#: Singular values of the cosine matrix kept in the irradiance term (relative to the largest).
IRRADIANCE_RANK_CUTOFF = 1e-2
#: Weight β of the irradiance term against the radiance term.
IRRADIANCE_WEIGHT = 30.0
#: Weight of the irradiance rows in the final amplitude solve.
POLISH_IRRADIANCE_WEIGHT = 30.0
#: Sharpness bounds of fitted lobes (the upper one ~ a lobe of 2 fit-grid pixels).
MIN_SHARPNESS = 0.3
MAX_SHARPNESS = 150.0
#: Smallest angle (radians) between greedy initial axes.
SUPPRESSION_RADIUS = np.radians(20.0)
#: Iteration caps for a cold fit and a warm start.
COLD_ITERATIONS = 100
WARM_ITERATIONS = 10
DEFAULT_LOBES = 8
MAX_LOBES = 10


def fibonacci_directions(n: int) -> np.ndarray:
    """n near-uniform unit directions on the sphere (golden spiral).  →  (n, 3) float"""
    k = np.arange(int(n)) + 0.5
    z = 1.0 - 2.0 * k / n
    r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    phi = np.pi * (3.0 - np.sqrt(5.0)) * k
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=-1)


def map_irradiance(env: np.ndarray, normals: np.ndarray, chunk: int = 256) -> np.ndarray:
    """Brute-force irradiance E(n) = Σ_k w_k max(0, n·v_k) L_k over every pixel of ``env``.

    env : (H, W, 3) equirect;  normals : (m, 3)  →  (m, 3) float
    """
    h, w = env.shape[:2]
    dirs = grids.equirect_directions(h, w).reshape(-1, 3)
    weighted = env.reshape(-1, 3).astype(float) * grids.equirect_solid_angles(h, w).reshape(-1, 1)
    normals = np.asarray(normals, dtype=float)
    out = np.empty((len(normals), 3))
    for i in range(0, len(normals), chunk):
        out[i : i + chunk] = np.maximum(normals[i : i + chunk] @ dirs.T, 0.0) @ weighted
    return out


def lobe_irradiance(normals: np.ndarray, axes: np.ndarray, sharpness: np.ndarray) -> np.ndarray:
    """Irradiance of unit-amplitude SG lobes: ∫ G(v; p_j, λ_j, 1) max(0, n_i·v) dv.

    By ``prtar.sg.cosine`` (the exact SG × clamped-cosine integral, tabulated; docs/method.md §8).
    normals : (m, 3);  axes : (j, 3);  sharpness : (j,)  →  (m, j) float
    """
    normals = np.asarray(normals, dtype=float)
    axes = np.asarray(axes, dtype=float)
    sharpness = np.asarray(sharpness, dtype=float)
    return irradiance_per_lobe(normals, axes, sharpness, np.ones_like(sharpness))


@dataclass
class FitProblem:
    """The downsampled map and the fixed matrices of the loss (built once per resolution)."""

    directions: np.ndarray  # (P, 3)
    weights: np.ndarray  # (P,)
    radiance: np.ndarray  # (P, 3)
    normals: np.ndarray  # (M, 3)
    cosine: np.ndarray  # (M, P): w_k max(0, n_i·v_k)
    irradiance: np.ndarray  # (M, 3)
    scale: float  # radiance was divided by this (mean radiance) for conditioning
    reduced: np.ndarray  # (k, P): S Vᵀ of the cosine matrix, ‖reduced r‖ = ‖cosine r‖
    reduced_t: np.ndarray  # (P, k) contiguous transpose
    irradiance_norm: float  # ‖reduced · radiance‖²


@lru_cache(maxsize=4)
def _fit_geometry(h: int, w: int):
    """Directions, solid angles, normals and the cosine matrix of a fit grid (cached)."""
    dirs = grids.equirect_directions(h, w).reshape(-1, 3)
    wts = grids.equirect_solid_angles(h, w).reshape(-1)
    normals = fibonacci_directions(IRRADIANCE_NORMALS)
    cosine = np.maximum(normals @ dirs.T, 0.0) * wts[None, :]
    # ‖C r‖² = ‖S Vᵀ r‖² (C = U S Vᵀ): irradiance is smooth, so a few singular vectors carry
    # it; keep those above IRRADIANCE_RANK_CUTOFF · S_0 (the loss's matrix products shrink ~4×).
    _, sv, vt = np.linalg.svd(cosine, full_matrices=False)
    k = int(np.sum(sv > IRRADIANCE_RANK_CUTOFF * sv[0]))
    reduced = sv[:k, None] * vt[:k]
    return dirs, wts, normals, cosine, reduced, np.ascontiguousarray(reduced.T)


def prepare(env: np.ndarray, fit_height: int = FIT_HEIGHT) -> FitProblem:
    """Downsample ``env (H, W, 3)`` to the fit grid and build the loss matrices."""
    env = np.asarray(env, dtype=np.float32)
    factor = 1
    while (
        env.shape[0] // factor > fit_height
        and env.shape[0] % (2 * factor) == 0
        and env.shape[1] % (2 * factor) == 0
    ):
        factor *= 2
    env = downsample_equirect(env, factor)  # one pass
    h, w = env.shape[:2]
    dirs, wts, normals, cosine, reduced, reduced_t = _fit_geometry(h, w)
    radiance = env.reshape(-1, 3).astype(float)
    scale = float(np.sum(radiance * wts[:, None]) / (4 * np.pi * 3)) or 1.0
    radiance = radiance / scale
    return FitProblem(
        dirs,
        wts,
        radiance,
        normals,
        cosine,
        cosine @ radiance,
        scale,
        reduced,
        reduced_t,
        float(np.sum((reduced @ radiance) ** 2)),
    )


def _power_factor(sharpness: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """k(λ) = λ / (2π (1 − e^(−2λ))) (so μ = c·k has ∫G = c) and d ln k / d ln λ."""
    e = np.exp(-2.0 * sharpness)
    k = sharpness / (2.0 * np.pi * -np.expm1(-2.0 * sharpness))
    return k, 1.0 - 2.0 * sharpness * e / -np.expm1(-2.0 * sharpness)


def _unpack(x: np.ndarray, n: int):
    """Packed x → q, |q|, axes p, sharpness λ, amplitude μ = c k(λ), k, d ln k / d ln λ."""
    x = x.reshape(n, 7)
    q, log_s, power = x[:, :3], x[:, 3], x[:, 4:]
    qn = np.linalg.norm(q, axis=1, keepdims=True)
    sharpness = np.exp(log_s)
    k, dk = _power_factor(sharpness)
    return q, qn, q / qn, sharpness, power * k[:, None], k, dk


def loss_and_gradient(x: np.ndarray, problem: FitProblem, n: int, beta: float = IRRADIANCE_WEIGHT):
    """The loss f of the module docstring and its analytic gradient, for packed parameters.

    x : (7n,) = per lobe [q (3), ln λ, c (3)] with c = ∫G the lobe's power (μ = c k(λ), which
    decouples power from sharpness and conditions the problem)  →  (f float, ∂f/∂x (7n,))
    """
    _, qn, axes, sharpness, amp, k, dk = _unpack(x, n)
    cos = problem.directions @ axes.T  # (P, n)
    g = np.exp(sharpness * (cos - 1.0))
    residual = g @ amp - problem.radiance  # (P, 3)
    wr = problem.weights[:, None] * residual
    e_res = problem.reduced @ residual  # (k, 3): irradiance residual in the singular basis
    nr = np.sum(problem.weights[:, None] * problem.radiance**2)
    ne = problem.irradiance_norm
    f = np.sum(wr * residual) / nr + beta * np.sum(e_res**2) / ne
    dfdF = 2.0 * wr / nr + (2.0 * beta / ne) * (problem.reduced_t @ e_res)  # (P, 3)
    d_amp = (g.T @ dfdF) * k[:, None]
    u = g * (dfdF @ amp.T)  # (P, n)
    d_sharp = np.sum(u * (cos - 1.0), axis=0) * sharpness + np.sum(u, axis=0) * dk
    d_axis = sharpness[:, None] * (u.T @ problem.directions)
    d_axis = (d_axis - np.sum(d_axis * axes, axis=1, keepdims=True) * axes) / qn
    grad = np.concatenate([d_axis, d_sharp[:, None], d_amp], axis=1).reshape(-1)
    return f, grad


def initial_lobes(problem: FitProblem, n: int) -> np.ndarray:
    """Greedy start from the brightest regions of the residual → packed x (7n,)."""
    residual = problem.radiance.copy()
    dirs, wts = problem.directions, problem.weights
    blocked = np.zeros(len(dirs), dtype=bool)
    x = np.zeros((n, 7))
    for j in range(n):
        lum = np.where(blocked, 0.0, residual.mean(axis=1))
        k = int(np.argmax(lum))
        peak = lum[k]
        if peak <= 0:
            blocked[:] = False  # every direction taken: allow overlapping lobes
            lum = residual.mean(axis=1)
            k = int(np.argmax(lum))
            peak = max(lum[k], 1e-6)
        # Half-maximum region near the peak → λ = 2π ln 2 / Ω (an SG's half-max solid angle).
        near = (dirs @ dirs[k] > 0.5) & (lum > 0.5 * peak)
        omega = float(np.sum(wts[near]))
        sharp = np.clip(2 * np.pi * np.log(2.0) / max(omega, 1e-6), MIN_SHARPNESS, MAX_SHARPNESS)
        amp = np.maximum(residual[k], 0.0)
        x[j, :3] = dirs[k]
        x[j, 3] = np.log(sharp)
        x[j, 4:] = amp / _power_factor(sharp)[0]
        lobe = np.exp(sharp * (dirs @ dirs[k] - 1.0))[:, None] * amp
        residual = np.maximum(residual - lobe, 0.0)
        # Non-maximum suppression: the next lobe starts outside this one's core.
        radius = max(SUPPRESSION_RADIUS, 2.0 / np.sqrt(sharp))
        blocked |= dirs @ dirs[k] > np.cos(radius)
    return x.reshape(-1)


def _pack(lobes: SGArray, scale: float) -> np.ndarray:
    amp = np.asarray(lobes.amplitude, dtype=float)
    amp = np.repeat(amp[:, None], 3, axis=1) if amp.ndim == 1 else amp
    sharp = np.clip(lobes.sharpness, MIN_SHARPNESS, MAX_SHARPNESS)
    power = np.maximum(amp / scale, 0.0) / _power_factor(sharp)[0][:, None]
    return np.concatenate([lobes.axes, np.log(sharp)[:, None], power], axis=1).reshape(-1)


def _bounds(n: int):
    one = [(None, None)] * 3 + [(np.log(MIN_SHARPNESS), np.log(MAX_SHARPNESS))] + [(0.0, None)] * 3
    return one * n


def polish_amplitudes(
    problem: FitProblem, axes: np.ndarray, sharpness: np.ndarray, beta: float
) -> np.ndarray:
    """Non-negative least-squares amplitudes (n, 3) for fixed axes and sharpness.

    Rows: √(w_k / N_r) g_kj (radiance) and √(β / N_e) · analytic lobe irradiance (normals).
    """
    g = np.exp(sharpness[None, :] * (problem.directions @ axes.T - 1.0))
    irr = lobe_irradiance(problem.normals, axes, sharpness)
    nr = np.sum(problem.weights[:, None] * problem.radiance**2)
    ne = np.sum(problem.irradiance**2)
    a = np.vstack([np.sqrt(problem.weights / nr)[:, None] * g, np.sqrt(beta / ne) * irr])
    amp = np.empty((len(axes), 3))
    for c in range(3):
        b = np.concatenate(
            [
                np.sqrt(problem.weights / nr) * problem.radiance[:, c],
                np.sqrt(beta / ne) * problem.irradiance[:, c],
            ]
        )
        amp[:, c], _ = nnls(a, b)
    return amp


@dataclass
class FitResult:
    lobes: SGArray  # axes (n, 3), sharpness (n,), amplitude (n, 3), in radiance units
    loss: float
    iterations: int
    evaluations: int


def fit_sg(
    env: np.ndarray,
    lobes: int = DEFAULT_LOBES,
    previous: SGArray | None = None,
    problem: FitProblem | None = None,
    max_iterations: int | None = None,
    numerical_gradient: bool = False,
) -> FitResult:
    """Fit ``lobes`` SGs to an equirectangular map ``env (H, W, 3)``.

    previous : lobes of an earlier fit for a warm start (its lobe count wins).
    problem : a prepared :class:`FitProblem` (skips the downsampling).
    numerical_gradient : use L-BFGS-B's finite differences instead (the benchmark baseline).
    """
    if problem is None:
        problem = prepare(env)
    if previous is not None and len(previous) > 0:
        n = len(previous)
        x0 = _pack(previous, problem.scale)
        iterations = WARM_ITERATIONS if max_iterations is None else max_iterations
    else:
        n = int(lobes)
        if not 1 <= n <= MAX_LOBES:
            raise ValueError(f"lobes must be 1 … {MAX_LOBES}, got {n}")
        x0 = initial_lobes(problem, n)
        iterations = COLD_ITERATIONS if max_iterations is None else max_iterations
    if numerical_gradient:
        x, f, info = fmin_l_bfgs_b(
            lambda v: loss_and_gradient(v, problem, n)[0],
            x0,
            approx_grad=True,
            bounds=_bounds(n),
            maxiter=iterations,
        )
    else:
        x, f, info = fmin_l_bfgs_b(
            loss_and_gradient, x0, args=(problem, n), bounds=_bounds(n), maxiter=iterations
        )
    _, _, axes, sharpness, *_ = _unpack(x, n)
    amp = polish_amplitudes(problem, axes, sharpness, POLISH_IRRADIANCE_WEIGHT)
    return FitResult(
        SGArray(axes, sharpness, amp * problem.scale), float(f), info["nit"], info["funcalls"]
    )


def sg_irradiance(lobes: SGArray, normals: np.ndarray) -> np.ndarray:
    """∫ L*(v) max(0, n·v) dv of an SG mixture at ``normals (m, 3)``  →  (m, 3)."""
    amp = np.asarray(lobes.amplitude, dtype=float)
    amp = np.repeat(amp[:, None], 3, axis=1) if amp.ndim == 1 else amp
    return lobe_irradiance(normals, lobes.axes, lobes.sharpness) @ amp


def relative_rms(estimate: np.ndarray, reference: np.ndarray) -> float:
    """‖estimate − reference‖ / ‖reference‖ over all entries (the irradiance error of
    docs/method.md §8)."""
    return float(np.sqrt(np.sum((estimate - reference) ** 2) / np.sum(reference**2)))
