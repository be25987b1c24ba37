"""Diffuse light: fit an SG mixture L*(v) = Σ_j G(v; p_j, λ_j, μ_j) to an environment map.

The fit (docs/method.md §1 run-time step 2, §8) minimises, over a downsampled equirectangular grid
v_k with solid angles w_k (``FIT_HEIGHT`` × 2·``FIT_HEIGHT``),

    f = Σ_k w_k |F_k − L_k|² / Σ_k w_k |L_k|²  +  β Σ_i |E*_i − E_i|² / Σ_i |E_i|²

F_k = Σ_j μ_j exp(λ_j (v_k·p_j − 1)) the mixture's radiance and E_i = Σ_k w_k max(0, n_i·v_k) L_k
the irradiance at ``IRRADIANCE_NORMALS`` Fibonacci normals (E*_i the same sum over F),
evaluated as ‖S_k V_kᵀ (F − L)‖² through the leading singular vectors of the cosine matrix
(irradiance is smooth: the few above ``IRRADIANCE_RANK_CUTOFF`` of the largest carry it; how
many, and what that saves: docs/benchmarks.md, "Lighting"). The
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

**Lamps** (:func:`detect_lamps`). A lamp or the sun covers a few pixels of the working map,
far below the fit grid's 5.6° cells, so a lobe fitted on that grid comes out too wide (its
shadow blurs) and carries the lamp's power poorly. Bright compact sources are therefore taken
out of the map first, at the working resolution: connected regions brighter than
``LAMP_CONTRAST`` × the map's mean luminance, smaller than ``LAMP_MAX_SOLID_ANGLE`` and
carrying at least ``LAMP_MIN_POWER`` of the map's power. Each becomes one SG whose axis is
the region's excess-power centroid, whose power ∫G is the region's excess power over its
local background (the mean of a ring of pixels around it) and whose sharpness follows from
its measured extent: for an SG, E_G[1 − v·p] = 1/λ (λ ≫ 1), so λ = 1 / (E_w[1 − v·p] + δ²/12)
with weights w the excess radiance and δ the pixel's angular size (a one-pixel lamp is as
sharp as the grid can tell). The lamp's pixels are replaced by the background, and the
smooth lobes are fitted (above) to what is left; the final amplitude solve re-solves only
the smooth lobes, on top of the lamps' fixed irradiance.

**Lobe count by fit error** (``lobes=None``, the default): smooth lobes are added
``GROW_STEP`` at a time, each new one seeded at the brightest part of the residual and the
whole mixture refitted from the previous one (warm), until the mixture's irradiance error
on the fit grid is at most ``SH_ERROR_FRACTION`` × that of order-2 SH (9 coefficients,
projected from the same grid: docs/accuracy.md's yardstick) or below ``ERROR_FLOOR``, or the mixture
has ``MAX_LOBES`` lobes (what the GL renderer's uniform arrays hold).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy import ndimage
from scipy.optimize import fmin_l_bfgs_b as _fmin
from scipy.optimize import nnls as _nnls

from prtar.lighting import sh
from prtar.lighting.envmap import downsample_equirect
from prtar.sg import grids
from prtar.sg.core import SGArray, unit_integral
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
#: Lobe count of a fixed-count fit (``lobes=8``, the thesis's 48 parameters) — no longer the
#: default, which picks the count by fit error (module docstring).
DEFAULT_LOBES = 8
#: Most lobes in a light; the GL renderer sizes its uniform arrays by it (``prtar.render.gl``).
MAX_LOBES = 16
#: Adaptive count: first smooth lobes, lobes added per step, and the stopping rule — the
#: mixture's irradiance error ≤ SH_ERROR_FRACTION × order-2 SH's on the same grid, or
#: ≤ ERROR_FLOOR (relative RMS at IRRADIANCE_NORMALS normals).
START_LOBES = 4
GROW_STEP = 2
GROW_ITERATIONS = 40
SH_ERROR_FRACTION = 0.5
ERROR_FLOOR = 0.003
#: Lamp detection (module docstring): contrast over the map's mean luminance, the largest
#: solid angle (steradians; 0.06 sr ≈ a cap of 8° radius), the least share of the map's
#: power, the most lamps, and the sharpness range of a lamp lobe.
LAMP_CONTRAST = 20.0
LAMP_MAX_SOLID_ANGLE = 0.06
LAMP_MIN_POWER = 0.02
MAX_LAMPS = 6
LAMP_SHARPNESS = (50.0, 1.0e4)
#: Rec. 709 luminance weights (linear RGB).
LUMINANCE = np.array([0.2126, 0.7152, 0.0722])


def map_irradiance(env: np.ndarray, normals: np.ndarray, chunk: int = 256) -> np.ndarray:
    """Brute-force irradiance E(n) = Σ_k w_k max(0, n·v_k) L_k over every pixel of ``env``.

    Parameters
    ----------
    env : (H, W, 3) array
        Equirectangular radiance.
    normals : (m, 3) float
        Unit normals.
    chunk : int
        Normals per matrix product (memory).

    Returns
    -------
    (m, 3) float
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

    Parameters
    ----------
    normals : (m, 3) float
        Unit normals.
    axes : (j, 3) float
        Unit lobe axes.
    sharpness : (j,) float
        Lobe sharpness λ.

    Returns
    -------
    (m, j) float
    """
    normals = np.asarray(normals, dtype=float)
    axes = np.asarray(axes, dtype=float)
    sharpness = np.asarray(sharpness, dtype=float)
    return irradiance_per_lobe(normals, axes, sharpness, np.ones_like(sharpness))


@dataclass
class FitProblem:
    """The downsampled map and the fixed matrices of the loss (built once per resolution).

    Attributes
    ----------
    directions : (P, 3) float
        The fit grid's unit directions v_k.
    weights : (P,) float
        Their solid angles w_k.
    radiance : (P, 3) float
        L_k, divided by ``scale``.
    normals : (M, 3) float
        The irradiance term's normals n_i.
    cosine : (M, P) float
        w_k max(0, n_i·v_k).
    irradiance : (M, 3) float
        E_i of the scaled map.
    scale : float
        The mean radiance the map was divided by, for conditioning.
    reduced : (k, P) float
        S Vᵀ of the cosine matrix, ‖reduced r‖ = ‖cosine r‖.
    reduced_t : (P, k) float
        Its contiguous transpose.
    irradiance_norm : float
        ‖reduced · radiance‖².
    """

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
    normals = grids.fibonacci_directions(IRRADIANCE_NORMALS)
    cosine = np.maximum(normals @ dirs.T, 0.0) * wts[None, :]
    # ‖C r‖² = ‖S Vᵀ r‖² (C = U S Vᵀ): irradiance is smooth, so a few singular vectors carry
    # it; keep those above IRRADIANCE_RANK_CUTOFF · S_0 (the saving: docs/benchmarks.md,
    # "Lighting").
    _, sv, vt = np.linalg.svd(cosine, full_matrices=False)
    k = int(np.sum(sv > IRRADIANCE_RANK_CUTOFF * sv[0]))
    reduced = sv[:k, None] * vt[:k]
    return dirs, wts, normals, cosine, reduced, np.ascontiguousarray(reduced.T)


def prepare(env: np.ndarray, fit_height: int = FIT_HEIGHT) -> FitProblem:
    """Downsample a map to the fit grid and build the loss matrices.

    Parameters
    ----------
    env : (H, 2H, 3) array
        Equirectangular radiance.
    fit_height : int
        Rows of the fit grid.

    Returns
    -------
    FitProblem
    """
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

    Parameters
    ----------
    x : (7n,) float
        Per lobe [q (3), ln λ, c (3)] with c = ∫G the lobe's power (μ = c k(λ), which
        decouples power from sharpness and conditions the problem).
    problem : FitProblem
        The fit grid and the loss matrices.
    n : int
        Number of lobes.
    beta : float
        β, the irradiance term's weight.

    Returns
    -------
    f : float
        The loss.
    gradient : (7n,) float
        ∂f/∂x.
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
    """Greedy start from the brightest regions of the residual.

    Parameters
    ----------
    problem : FitProblem
    n : int
        Number of lobes.

    Returns
    -------
    (7n,) float
        Packed parameters, as :func:`loss_and_gradient` takes them.
    """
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
    """Non-negative least-squares amplitudes for fixed axes and sharpness.

    Rows: √(w_k / N_r) g_kj (radiance) and √(β / N_e) · analytic lobe irradiance (normals).

    Parameters
    ----------
    problem : FitProblem
    axes : (n, 3) float
        Unit lobe axes.
    sharpness : (n,) float
        Lobe sharpness λ.
    beta : float
        Weight of the irradiance rows.

    Returns
    -------
    (n, 3) float
        RGB amplitudes, in the problem's scaled units.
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


# scipy.optimize is imported where a fit runs, not with the module: its import is a large
# part of a new ``prtar ar`` process's first frame (docs/benchmarks.md, "AR loop"), which a
# cached light does not fit.
def nnls(a, b):
    """``scipy.optimize.nnls``."""
    return _nnls(a, b)


def fmin_l_bfgs_b(*args, **kwargs):
    """``scipy.optimize.fmin_l_bfgs_b``."""
    return _fmin(*args, **kwargs)


def _empty_lobes() -> SGArray:
    return SGArray(np.zeros((0, 3)), np.zeros(0), np.zeros((0, 3)))


def detect_lamps(
    env: np.ndarray, max_lamps: int = MAX_LAMPS, contrast: float = LAMP_CONTRAST
) -> tuple[SGArray, np.ndarray]:
    """Bright compact sources of a map as sharp SG lobes, and the map without them.

    Parameters
    ----------
    env : (H, 2H, 3) array
        Equirectangular radiance.
    max_lamps : int
        The most lamps to take out.
    contrast : float
        Brightness over the map's mean luminance that a lamp's pixels exceed.

    Returns
    -------
    lamps : SGArray
        k ≤ ``max_lamps`` lobes, RGB amplitude in radiance units, brightest first.
    smooth : (H, 2H, 3) float32
        The map with each lamp's pixels set to its local background (module docstring,
        "Lamps").
    """
    env = np.asarray(env, dtype=np.float32)
    h, w = env.shape[:2]
    omega = grids.equirect_solid_angles(h, w)
    lum = env.astype(float) @ LUMINANCE
    total = float(np.sum(lum * omega))
    if total <= 0 or max_lamps < 1:
        return _empty_lobes(), env
    bright = lum > contrast * total / (4.0 * np.pi)
    if not bright.any():
        return _empty_lobes(), env
    # a lamp on the map's seam must not split in two: put an unlit column at the seam
    shift = int(np.argmin(bright.sum(axis=0)))
    bright_r = np.roll(bright, -shift, axis=1)
    labels, count = ndimage.label(bright_r)
    dirs = np.roll(grids.equirect_directions(h, w), -shift, axis=1)
    omega_r = np.roll(omega, -shift, axis=1)
    env_r = np.roll(env, -shift, axis=1).astype(float)
    theta = np.pi * (np.arange(h) + 0.5) / h
    # E[1 − cos] of a uniform pixel about its centre: (δ_row² + δ_col²) / 24
    pixel_spread = ((np.pi / h) ** 2 * (1.0 + np.sin(theta) ** 2) / 24.0)[:, None]
    pixel_spread = np.broadcast_to(pixel_spread, (h, w))
    candidates = []
    for index, region in enumerate(ndimage.find_objects(labels), start=1):
        r0, r1 = max(region[0].start - 2, 0), min(region[0].stop + 2, h)
        c0, c1 = max(region[1].start - 2, 0), min(region[1].stop + 2, w)
        box = (slice(r0, r1), slice(c0, c1))
        mask = labels[box] == index
        solid = float(np.sum(omega_r[box][mask]))
        if solid > LAMP_MAX_SOLID_ANGLE:
            continue  # a broad bright area (sky, window): the smooth lobes' job
        ring = ndimage.binary_dilation(mask, iterations=2) & ~bright_r[box]
        wr = omega_r[box][ring]
        background = (
            (env_r[box][ring] * wr[:, None]).sum(axis=0) / wr.sum() if wr.sum() > 0 else 0.0
        )
        excess = np.maximum(env_r[box][mask] - background, 0.0)  # (m, 3)
        wts = (excess @ LUMINANCE) * omega_r[box][mask]
        if wts.sum() < LAMP_MIN_POWER * total:
            continue
        d = dirs[box][mask]
        axis = (wts[:, None] * d).sum(axis=0)
        axis /= np.linalg.norm(axis)
        spread = (wts * (1.0 - d @ axis + pixel_spread[box][mask])).sum() / wts.sum()
        sharpness = float(np.clip(1.0 / max(spread, 1e-12), *LAMP_SHARPNESS))
        power = (excess * omega_r[box][mask][:, None]).sum(axis=0)  # (3,) ∫ excess dω
        candidates.append((float(wts.sum()), axis, sharpness, power, box, mask, background))
    candidates.sort(key=lambda c: -c[0])
    candidates = candidates[: int(max_lamps)]
    if not candidates:
        return _empty_lobes(), env
    smooth = env_r.copy()
    for _, _, _, _, box, mask, background in candidates:
        smooth[box][mask] = background
    axes = np.array([c[1] for c in candidates])
    sharp = np.array([c[2] for c in candidates])
    amp = np.array([c[3] for c in candidates]) / unit_integral(sharp)[:, None]
    smooth = np.roll(smooth, shift, axis=1).astype(np.float32)
    return SGArray(axes, sharp, amp), smooth


@dataclass
class FitResult:
    """What :func:`fit_sg` returns.

    Attributes
    ----------
    lobes : SGArray
        Axes (n, 3), sharpness (n,), amplitude (n, 3), in radiance units.
    loss : float
        The final loss f.
    iterations, evaluations : int
        L-BFGS-B's iterations and loss evaluations.
    lamps : int
        The first ``lamps`` lobes are detected lamps (module docstring).
    irradiance_error : float
        Relative RMS irradiance error on the fit grid (the stopping rule).
    sh2_error : float
        Order-2 SH's on the same grid.
    """

    lobes: SGArray  # axes (n, 3), sharpness (n,), amplitude (n, 3), in radiance units
    loss: float
    iterations: int
    evaluations: int
    lamps: int = 0  # the first ``lamps`` lobes are detected lamps (module docstring)
    irradiance_error: float = float("nan")  # relative RMS on the fit grid (stopping rule)
    sh2_error: float = float("nan")  # order-2 SH's on the same grid


def _sh2_grid_error(problem: FitProblem) -> float:
    """Order-2 SH irradiance error on the fit grid (the adaptive count's yardstick)."""
    c = sh.project(problem.radiance, problem.directions, problem.weights, 3)
    return relative_rms(sh.irradiance(c, problem.normals), problem.irradiance)


def _run(problem, n, x0, iterations, numerical_gradient):
    if numerical_gradient:
        return fmin_l_bfgs_b(
            lambda v: loss_and_gradient(v, problem, n)[0],
            x0,
            approx_grad=True,
            bounds=_bounds(n),
            maxiter=iterations,
        )
    return fmin_l_bfgs_b(
        loss_and_gradient, x0, args=(problem, n), bounds=_bounds(n), maxiter=iterations
    )


def fit_sg(
    env: np.ndarray,
    lobes: int | None = None,
    previous: SGArray | None = None,
    problem: FitProblem | None = None,
    max_iterations: int | None = None,
    numerical_gradient: bool = False,
    lamps: bool = True,
    previous_lamps: int = 0,
    max_lobes: int = MAX_LOBES,
) -> FitResult:
    """Fit an SG mixture to an equirectangular map (module docstring).

    Parameters
    ----------
    env : (H, 2H, 3) array
        Equirectangular radiance.
    lobes : int, optional
        A fixed total lobe count (1 … ``MAX_LOBES``); None picks it by fit error, up to
        ``max_lobes``.
    previous : SGArray, optional
        Lobes of an earlier fit for a warm start (its smooth-lobe count wins; lamps are
        detected afresh).
    problem : FitProblem, optional
        A prepared problem (skips the downsampling and the lamps).
    max_iterations : int, optional
        L-BFGS-B's iteration cap (default ``COLD_ITERATIONS``, ``WARM_ITERATIONS`` or
        ``GROW_ITERATIONS`` as the fit starts).
    numerical_gradient : bool
        Use L-BFGS-B's finite differences instead (the benchmark baseline).
    lamps : bool
        Take bright compact sources out first as sharp lobes (:func:`detect_lamps`).
    previous_lamps : int
        How many of ``previous``'s first lobes were lamps.
    max_lobes : int
        The adaptive count's cap (at most ``MAX_LOBES``).

    Returns
    -------
    FitResult
        Lamps first, in radiance units.
    """
    if lobes is not None and not 1 <= int(lobes) <= MAX_LOBES:
        raise ValueError(f"lobes must be 1 … {MAX_LOBES}, got {lobes}")
    max_lobes = int(lobes) if lobes is not None else min(int(max_lobes), MAX_LOBES)
    lamp_lobes = _empty_lobes()
    if problem is None:
        env = np.asarray(env, dtype=np.float32)
        smooth = env
        if lamps:
            lamp_lobes, smooth = detect_lamps(env, max_lamps=min(MAX_LAMPS, max_lobes - 1))
        problem = prepare(smooth)
        full = prepare(env) if len(lamp_lobes) else problem
    else:
        full = problem
    n_lamps = len(lamp_lobes)
    lamp_irradiance = sg_irradiance(lamp_lobes, full.normals) / full.scale if n_lamps else 0.0
    sh2 = _sh2_grid_error(full)

    def finish(x, n):
        _, _, axes, sharpness, *_ = _unpack(x, n)
        amp = polish_amplitudes(problem, axes, sharpness, POLISH_IRRADIANCE_WEIGHT)
        smooth_lobes = SGArray(axes, sharpness, amp * problem.scale)
        e = sg_irradiance(smooth_lobes, full.normals) / full.scale + lamp_irradiance
        return smooth_lobes, relative_rms(e, full.irradiance)

    warm = previous is not None and len(previous) > int(previous_lamps)
    if warm:
        k = int(previous_lamps)
        prev = SGArray(
            previous.axes[k:], previous.sharpness[k:], np.asarray(previous.amplitude)[k:]
        )
        n = len(prev)
        x0 = _pack(prev, problem.scale)
        iterations = WARM_ITERATIONS if max_iterations is None else max_iterations
    else:
        n = max_lobes - n_lamps if lobes is not None else min(START_LOBES, max_lobes - n_lamps)
        n = max(n, 1)
        x0 = initial_lobes(problem, n)
        iterations = COLD_ITERATIONS if max_iterations is None else max_iterations
    x, f, info = _run(problem, n, x0, iterations, numerical_gradient)
    nit, calls = info["nit"], info["funcalls"]
    smooth_lobes, error = finish(x, n)
    target = max(SH_ERROR_FRACTION * sh2, ERROR_FLOOR)
    while lobes is None and not warm and error > target and n_lamps + n < max_lobes:
        k = min(GROW_STEP, max_lobes - n_lamps - n)
        _, _, axes, sharpness, amp, *_ = _unpack(x, n)
        fitted = np.exp(sharpness[None, :] * (problem.directions @ axes.T - 1.0)) @ amp
        residual = FitProblem(**{**problem.__dict__, "radiance": problem.radiance - fitted})
        seeds = initial_lobes(residual, k)
        n += k
        grow_iterations = GROW_ITERATIONS if max_iterations is None else max_iterations
        x, f, info = _run(
            problem, n, np.concatenate([x, seeds]), grow_iterations, numerical_gradient
        )
        nit, calls = nit + info["nit"], calls + info["funcalls"]
        smooth_lobes, error = finish(x, n)
    if n_lamps:
        all_lobes = SGArray(
            np.concatenate([lamp_lobes.axes, smooth_lobes.axes]),
            np.concatenate([lamp_lobes.sharpness, smooth_lobes.sharpness]),
            np.concatenate([lamp_lobes.amplitude, smooth_lobes.amplitude]),
        )
    else:
        all_lobes = smooth_lobes
    return FitResult(all_lobes, float(f), nit, calls, n_lamps, error, sh2)


def sg_irradiance(lobes: SGArray, normals: np.ndarray) -> np.ndarray:
    """∫ L*(v) max(0, n·v) dv of an SG mixture.

    Parameters
    ----------
    lobes : SGArray
        The mixture (grey or RGB amplitudes).
    normals : (m, 3) float
        Unit normals.

    Returns
    -------
    (m, 3) float
    """
    amp = np.asarray(lobes.amplitude, dtype=float)
    amp = np.repeat(amp[:, None], 3, axis=1) if amp.ndim == 1 else amp
    return lobe_irradiance(normals, lobes.axes, lobes.sharpness) @ amp


def relative_rms(estimate: np.ndarray, reference: np.ndarray) -> float:
    """‖estimate − reference‖ / ‖reference‖ over all entries (the irradiance error of
    docs/method.md §8).

    Parameters
    ----------
    estimate, reference : array
        The same shape.

    Returns
    -------
    float
    """
    return float(np.sqrt(np.sum((estimate - reference) ** 2) / np.sum(reference**2)))
