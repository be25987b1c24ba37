"""Specular light: the environment prefiltered by SG kernels (eqs. 9–10, docs/method.md §1).

    Γ_L(p, λ) = ∫ G(v; p, λ, 1) L(v) dv,   λ ∈ SHARPNESS_LEVELS = {21000, …, 5}

Stored *normalised* (the contract in docs/architecture.md): Γ̄(p, λ) = Γ_L(p, λ) / ∫G, the
kernel-weighted mean radiance, which varies slowly in log λ.

Algorithm (exact for the pixel grid, no sampling noise). On an equirectangular grid with
rows θ_i, columns φ_m = 2π(m + ½)/W and pixel solid angles w_i, the kernel between a source
pixel (θ_j, φ_m) and a target (θ_i, φ_n) is

    exp(λ (sin θ_i sin θ_j cos(φ_n − φ_m) + cos θ_i cos θ_j − 1)) = k_ij(φ_n − φ_m),

a function of the azimuth difference only, so each target row is a sum over source rows of
*circular convolutions* in azimuth, computed with the FFT:

    Γ(θ_i, ·) = Σ_j w_j · IFFT( FFT(k_ij) · FFT(L(θ_j, ·)) ).

Locality makes it cheap: only rows with |θ_j − θ_i| ≤ Δ where e^(λ(cos Δ − 1)) ≥ KERNEL_CUTOFF
contribute (a few rows for sharp λ), and wide kernels run on a solid-angle-averaged source of
matching resolution (pixel ≤ σ / ``PIXELS_PER_SIGMA`` with σ = 1/√λ). The kernel spectra
depend only on (λ, grid) and are cached (``_level_kernels``: in the process and on disk), so
a live feed pays only the source FFTs and the band sums. The normaliser Σ_j w_j Σ_m k_ij(φ_m)
(the DC term) makes the result a weighted mean, so a constant map is reproduced exactly
(white furnace). Each level is then resampled
(bilinear) to a cube map of resolution ≈ its grid's; lookups are bilinear in direction
(seamless across faces) and linear in ln λ, clamped to the level range.

The brute-force reference (tests, docs/accuracy.md) is the same weighted mean summed
directly over every pixel of the full-resolution source.
"""

from __future__ import annotations

from functools import lru_cache

import cv2
import numpy as np
import scipy.fft

from prtar.cache import cached_arrays
from prtar.lighting.envmap import _pad_cube, _pad_equirect, sample_cube
from prtar.sg import grids
from prtar.sg.core import integral
from prtar.sg.grids import equirect_pixel_coords

SHARPNESS_LEVELS = np.array([21000.0, 5250.0, 1312.0, 328.0, 82.0, 20.0, 5.0])
#: Kernel values below this (relative to the peak) are dropped: rows beyond Δ do not contribute.
KERNEL_CUTOFF = 1e-9
#: Grid pixels per kernel width σ = 1/√λ for the wide levels (the sharp ones use the source).
PIXELS_PER_SIGMA = 4.0
#: Smallest grid height of a level.
MIN_LEVEL_HEIGHT = 16


def level_height(sharpness: float, source_height: int) -> int:
    """Equirect grid height of a level: a power of two with pixel π/H ≤ σ/PIXELS_PER_SIGMA,
    at most the source's height.

    Parameters
    ----------
    sharpness : float
        The level's λ.
    source_height : int
        Rows of the source map.

    Returns
    -------
    int
    """
    want = PIXELS_PER_SIGMA * np.pi * np.sqrt(sharpness)
    h = MIN_LEVEL_HEIGHT
    while h < want and h < source_height:
        h *= 2
    return min(h, source_height)


def cube_resolution(height: int) -> int:
    """Cube-map edge for a level on an equirect of ``height`` rows: a face-centre texel
    (2/R rad) no larger than a grid pixel (π/H), rounded up to a multiple of 8.

    Parameters
    ----------
    height : int
        H, rows of the level's equirect grid.

    Returns
    -------
    int
        R, texels per face edge.
    """
    return max(8, int(np.ceil(2.0 * height / np.pi / 8.0)) * 8)


def _kernel_spectra(
    sharpness: float, height: int, source_height: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Fourier coefficients of k_ij for target rows i (of ``height``) and the source rows j
    (of ``source_height``) in the band around each, weighted by w_j.

    returns : spectra (H, B, W/2 + 1) float64 (zero where j is off the band or grid),
              rows (H, B) int (source row j), phase (W/2 + 1,) complex (half-pixel shift
              between the source and target azimuth grids)
    """
    h, hs = int(height), int(source_height)
    ws, w = 2 * hs, 2 * h
    theta_t = np.pi * (np.arange(h) + 0.5) / h
    theta_s = np.pi * (np.arange(hs) + 0.5) / hs
    # |θ_j − θ_i| ≤ Δ is necessary for the kernel to reach KERNEL_CUTOFF anywhere on a row.
    one_minus_cos = -np.log(KERNEL_CUTOFF) / sharpness
    delta = np.pi if one_minus_cos >= 2.0 else float(np.arccos(1.0 - one_minus_cos))
    if h == hs:
        # Same grid: row j = i + b − b0, so band b is the source shifted by b − b0 (a slice).
        b0 = min(hs - 1, int(np.ceil(delta / (np.pi / hs))))
        rows = np.arange(h)[:, None] + np.arange(-b0, b0 + 1)[None, :]
        valid = (rows >= 0) & (rows < hs)
        rows = np.clip(rows, 0, hs - 1)
    else:
        first = np.searchsorted(theta_s, theta_t - delta - 1e-12)
        last = np.searchsorted(theta_s, theta_t + delta + 1e-12)
        band = int(np.max(last - first))
        rows = first[:, None] + np.arange(band)[None, :]
        valid = rows < last[:, None]
        rows = np.minimum(rows, hs - 1)
    ti, tj = theta_t[:, None], theta_s[rows]
    psi = 2.0 * np.pi * np.arange(ws) / ws  # azimuth differences on the source grid
    exponent = sharpness * (
        (np.sin(ti) * np.sin(tj))[..., None] * np.cos(psi)
        + (np.cos(ti) * np.cos(tj))[..., None]
        - 1.0
    )
    kernel = np.exp(np.minimum(exponent, 0.0))
    # k is even in ψ, so its spectrum is real; keep the target grid's frequencies only (the
    # output of a kernel at least a target pixel wide has nothing above them).
    spectra = np.fft.rfft(kernel, axis=-1).real[..., : w // 2 + 1]
    row_weight = grids.equirect_solid_angles(hs, ws)[:, 0]
    spectra *= (row_weight[rows] * valid)[..., None]
    f = np.arange(w // 2 + 1)
    # Source columns sit at φ_m = 2π(m + ½)/Ws, target columns at 2π(n + ½)/W.
    phase = np.exp(1j * np.pi * f * (1.0 / w - 1.0 / ws)) * (w / ws)
    return spectra, rows, phase


def _dense_spectra(spectra: np.ndarray, rows: np.ndarray, source_height: int) -> np.ndarray:
    """The band spectra (``_kernel_spectra``) scattered into a dense (nf, H, Hs) float32
    matrix."""
    h, _, nf = spectra.shape
    dense = np.zeros((nf, h, source_height), dtype=np.float32)
    target = np.broadcast_to(np.arange(h)[:, None], rows.shape)
    np.add.at(dense, (slice(None), target, rows), np.moveaxis(spectra, 2, 0).astype(np.float32))
    return dense


#: Target rows per block of the block-banded product (sharp levels).
BLOCK_ROWS = 16


def _block_spectra(spectra: np.ndarray) -> tuple[np.ndarray, int]:
    """Same-grid band spectra (``_kernel_spectra``) as dense blocks (k, nf, T, T + 2 b0)
    float64, and b0."""
    h, band, nf = spectra.shape
    b0 = band // 2
    t = min(BLOCK_ROWS, h)
    k = -(-h // t)
    blocks = np.zeros((k, nf, t, t + 2 * b0))
    padded = np.zeros((k * t, band, nf))
    padded[:h] = spectra
    local = np.arange(t)[:, None]
    cols = local + np.arange(band)[None, :]  # window column of (target t, band b)
    for i in range(k):
        blocks[i][:, local, cols] = padded[i * t : (i + 1) * t].transpose(2, 0, 1)
    return blocks, b0


def _compute_level_kernels(sharpness: float, height: int, source_height: int) -> dict:
    spectra, rows, phase = _kernel_spectra(sharpness, height, source_height)
    out = {
        "phase": phase,
        # the normaliser Σ_j w_j Σ_m k_ij(φ_m) is the zero-frequency term of the spectra
        "denominator": spectra[:, :, 0].sum(axis=1, dtype=float),
    }
    if spectra.shape[1] * 3 >= source_height:
        out["dense"] = _dense_spectra(spectra, rows, source_height)
    elif height == source_height:
        out["blocks"], b0 = _block_spectra(spectra)
        out["b0"] = np.array(b0)
    else:
        out["spectra"], out["rows"] = spectra, rows
    return out


@lru_cache(maxsize=16)
def _level_kernels(sharpness: float, height: int, source_height: int) -> dict:
    """What :func:`prefilter_level` needs for one level and grid, built from
    :func:`_kernel_spectra`: the phase shift and the normaliser, and either the dense kernel
    matrix (wide bands), the block-banded one (narrow bands on the source's grid) or the band
    spectra themselves. They depend only on (λ, grid), so they are kept in the process and
    on disk (``prtar.cache``): a fresh ``prtar ar`` or ``prtar light`` reads them instead of
    building them (the time and the size: docs/benchmarks.md, "Lighting").
    """
    parameters = (float(sharpness), int(height), int(source_height), KERNEL_CUTOFF, BLOCK_ROWS)
    return cached_arrays(
        "prefilter",
        parameters,
        lambda: _compute_level_kernels(float(sharpness), int(height), int(source_height)),
        (__name__, "prtar.sg.grids"),
    )


def _source_spectrum(env: np.ndarray) -> np.ndarray:
    """Row-wise real FFT of the source, (Hs, Ws/2 + 1, 3) complex128 (float64: a lamp 10⁴×
    brighter than its surroundings must not drown them in round-off)."""
    return scipy.fft.rfft(np.asarray(env, dtype=np.float64), axis=1)


def prefilter_level(
    env: np.ndarray, sharpness: float, height: int | None = None, spectrum: np.ndarray | None = None
) -> np.ndarray:
    """Normalised prefiltered radiance Γ̄ on an equirect grid of ``height`` rows.

    Parameters
    ----------
    env : (Hs, 2Hs, 3) array
        Equirectangular source (every pixel contributes).
    sharpness : float
        The level's λ.
    height : int, optional
        H, target rows (≤ Hs; the default Hs gives the exact discrete convolution).
    spectrum : array, optional
        A cached ``_source_spectrum(env)``.

    Returns
    -------
    (H, 2H, 3) float32
        The kernel-weighted mean radiance at each grid direction.
    """
    hs = env.shape[0]
    h = hs if height is None else int(height)
    kernels = _level_kernels(float(sharpness), h, hs)
    phase = kernels["phase"]
    nf = len(phase)
    if spectrum is None:
        spectrum = _source_spectrum(env)
    source = spectrum[:, :nf] * phase[None, :, None]  # (Hs, nf, 3)
    if "dense" in kernels:
        # Wide band: one batched real matmul over frequencies with the dense kernel matrix.
        dense = kernels["dense"]  # (nf, H, Hs)
        pairs = np.ascontiguousarray(np.moveaxis(source, 1, 0), dtype=np.complex64)
        pairs = pairs.view(np.float32)  # (nf, Hs, 6): re/im interleaved
        acc = np.moveaxis(np.matmul(dense, pairs).view(np.complex64), 0, 1)  # (H, nf, 3)
    elif "blocks" in kernels:
        # Same grid, narrow band: block-banded matmuls. Target rows in blocks of BLOCK_ROWS
        # read a window of BLOCK_ROWS + 2 b0 source rows (zero-padded at the poles); complex
        # values travel as interleaved float64 pairs (float64: see _source_spectrum).
        blocks, b0 = kernels["blocks"], int(kernels["b0"])  # (k, nf, T, T + 2 b0)
        k, _, t, width = blocks.shape
        pairs = np.zeros((k * t + 2 * b0, nf, 6))
        pairs[b0 : b0 + hs] = np.ascontiguousarray(source).view(np.float64)
        start = np.arange(k)[:, None] * t + np.arange(width)[None, :]  # (k, width)
        windows = pairs[start].transpose(0, 2, 1, 3)  # (k, nf, width, 6)
        acc = np.matmul(blocks, windows)  # (k, nf, T, 6)
        acc = np.ascontiguousarray(acc.transpose(0, 2, 1, 3)).reshape(k * t, nf, 6)[:h]
        acc = acc.view(complex)
    else:
        spectra, rows = kernels["spectra"], kernels["rows"]
        acc = np.zeros((h, nf, 3), dtype=complex)
        for b in range(spectra.shape[1]):
            acc += spectra[:, b, :, None] * source[rows[:, b]]
    numerator = scipy.fft.irfft(acc, n=2 * h, axis=1)
    return (numerator / kernels["denominator"][:, None, None]).astype(np.float32)


@lru_cache(maxsize=16)
def _cube_maps(resolution: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """cv2.remap maps from cube texels (6R, R) into a padded (H, 2H) equirect (cached)."""
    d = grids.cube_directions(resolution).reshape(-1, 3)
    x, y = equirect_pixel_coords(d, height, 2 * height)
    shape = (6 * resolution, resolution)
    return (x + 1.0).astype(np.float32).reshape(shape), (y + 1.0).astype(np.float32).reshape(shape)


def _grid_to_cube(grid: np.ndarray, resolution: int) -> np.ndarray:
    mx, my = _cube_maps(resolution, grid.shape[0])
    out = cv2.remap(
        _pad_equirect(grid), mx, my, interpolation=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE
    )
    return out.reshape(6, resolution, resolution, 3)


def prefilter(env: np.ndarray, levels: np.ndarray = SHARPNESS_LEVELS) -> list[np.ndarray]:
    """All prefiltered levels as normalised cube maps.

    Parameters
    ----------
    env : (H, 2H, 3) array
        Equirectangular radiance (any H; every source pixel contributes to every level).
    levels : (L,) float
        λ of each level.

    Returns
    -------
    list of (6, R_l, R_l, 3) float32
        One per entry of ``levels``.
    """
    env = np.asarray(env, dtype=np.float32)
    h = env.shape[0]
    if env.ndim != 3 or env.shape[1] != 2 * h:
        raise ValueError(f"prefilter needs an (H, 2H, 3) equirect map, got {env.shape}")
    spectrum = _source_spectrum(env)
    out = []
    for sharpness in levels:
        grid = prefilter_level(env, float(sharpness), level_height(float(sharpness), h), spectrum)
        out.append(_grid_to_cube(grid, cube_resolution(grid.shape[0])))
    return out


def lookup(
    levels: list[np.ndarray],
    directions: np.ndarray,
    sharpness: np.ndarray,
    level_sharpness: np.ndarray = SHARPNESS_LEVELS,
    padded: list[np.ndarray] | None = None,
) -> np.ndarray:
    """Normalised Γ̄(p, λ): bilinear in direction, linear in ln λ, clamped to the range.

    Parameters
    ----------
    levels : list of (6, R_l, R_l, 3) float32
        The prefiltered cube maps.
    directions : (n, 3) float
        Lobe axes p.
    sharpness : (n,) float or float
        λ.
    level_sharpness : (L,) float
        λ_l of each level.
    padded : list of (6, R_l + 2, R_l + 2, 3) float32, optional
        :func:`pad_levels` of ``levels``, cached by the caller.

    Returns
    -------
    (n, 3) float32
    """
    directions = np.asarray(directions, dtype=float).reshape(-1, 3)
    n = len(directions)
    log_s = np.log(np.broadcast_to(np.asarray(sharpness, dtype=float), (n,)))
    order = np.argsort(level_sharpness)  # ascending λ
    log_levels = np.log(np.asarray(level_sharpness, dtype=float)[order])
    t = np.clip(log_s, log_levels[0], log_levels[-1])
    upper = np.clip(np.searchsorted(log_levels, t, side="right"), 1, len(log_levels) - 1)
    lower = upper - 1
    frac = ((t - log_levels[lower]) / (log_levels[upper] - log_levels[lower]))[:, None]
    out = np.zeros((n, 3), dtype=np.float32)
    for rank, index in enumerate(order):
        weight = np.where(lower == rank, 1.0 - frac[:, 0], 0.0) + np.where(
            upper == rank, frac[:, 0], 0.0
        )
        use = weight > 0
        if not use.any():
            continue
        pad = None if padded is None else padded[index]
        out[use] += weight[use, None] * sample_cube(levels[index], directions[use], pad)
    return out


def specular(levels, directions, sharpness, level_sharpness=SHARPNESS_LEVELS, padded=None):
    """Γ_L(p, λ) = ∫ G(v; p, λ, 1) L(v) dv = Γ̄(p, λ) · ∫G.

    Parameters
    ----------
    levels, directions, sharpness, level_sharpness, padded
        As for :func:`lookup`.

    Returns
    -------
    (n, 3) float
    """
    directions = np.asarray(directions, dtype=float).reshape(-1, 3)
    s = np.broadcast_to(np.asarray(sharpness, dtype=float), (len(directions),))
    mean = lookup(levels, directions, s, level_sharpness, padded)
    return mean * integral(s, np.ones_like(s))[:, None]


def pad_levels(levels: list[np.ndarray]) -> list[np.ndarray]:
    """Seam-padded copies of the levels, to pass as ``padded`` to repeated lookups.

    Parameters
    ----------
    levels : list of (6, R_l, R_l, 3) float32

    Returns
    -------
    list of (6, R_l + 2, R_l + 2, 3) float32
    """
    return [_pad_cube(level) for level in levels]


def brute_force(env: np.ndarray, directions: np.ndarray, sharpness: float, chunk: int = 64):
    """Reference Γ̄: Σ_k w_k G(v_k; p) L_k / Σ_k w_k G(v_k; p) over every pixel of ``env``.

    Parameters
    ----------
    env : (H, W, 3) array
        Equirectangular radiance.
    directions : (n, 3) float
        Unit lobe axes p.
    sharpness : float
        λ.
    chunk : int
        Directions per matrix product (memory).

    Returns
    -------
    (n, 3) float
    """
    h, w = env.shape[:2]
    dirs = grids.equirect_directions(h, w).reshape(-1, 3)
    wts = grids.equirect_solid_angles(h, w).reshape(-1)
    rad = env.reshape(-1, 3).astype(float)
    directions = np.asarray(directions, dtype=float)
    out = np.empty((len(directions), 3))
    for i in range(0, len(directions), chunk):
        g = np.exp(sharpness * (directions[i : i + chunk] @ dirs.T - 1.0)) * wts
        out[i : i + chunk] = (g @ rad) / g.sum(axis=1, keepdims=True)
    return out
