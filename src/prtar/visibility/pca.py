"""PCA of SSDFs: mean + K basis functions over the direction grid (docs/method.md §1 step 4).

X (n, D) holds one SSDF per row (radians). With μ the column mean and the SVD
X − μ = U Σ Wᵀ, the basis is the first K rows of Wᵀ and a row's coefficients are
(x − μ) Wᵀ_K. The SVD is randomized (Halko, Martinsson & Tropp 2011, alg. 4.4: a Gaussian
sketch of K + OVERSAMPLE columns, then subspace iterations re-orthonormalised by
CholeskyQR2), over row chunks, so X may be float16 and larger than the float32 working set.
Subspace iterations: none while K ≤ FAST_COMPONENTS, one above — at small K the sketch
alone is as accurate and the iteration would double the PCA's passes over X; at large K it
is not (the figures: docs/accuracy.md and docs/benchmarks.md, "Visibility precompute").

X is any (n, D) float array, or anything with ``shape`` and row slices ``x[a:b]`` (an
out-of-core :class:`prtar.visibility.store.RowStore`): every pass over X reads CHUNK_ROWS
rows at a time.

Error measures, over every (row, direction) entry, unweighted (each texel as the GPU
samples it):
- RMS angle error: sqrt(mean (x̂ − x)²), radians;
- sign flips: the share of entries whose reconstructed SSDF has the other sign, i.e.
  whose reconstructed visibility is wrong.

K by default is the smallest K ≤ MAX_COMPONENTS whose RMS error (from the singular values:
‖X − μ‖²_F − Σ_{k<K} σ_k², divided by nD) meets the target; the reported error is then
measured on the data.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

#: Most components kept (docs/method.md §1: K ≤ 48).
MAX_COMPONENTS = 48
#: Default error target: RMS SSDF error (radians), a third of the texel pitch at R = 32
#: (0.049 rad at a face centre): more components pay under lamps and cost little under an
#: overcast sky (docs/accuracy.md, "Figures behind the shading constants"; docs/validation.md,
#: "Levers"). It gives K = 48 on both sample models; its GL cost: docs/benchmarks.md,
#: "Real-time renderer".
DEFAULT_ERROR_TARGET = 0.016
OVERSAMPLE = 16
POWER_ITERATIONS = 1
#: Up to this K the sketch is used without a subspace iteration (module docstring).
FAST_COMPONENTS = 24
#: Rows converted to float32 at a time (256: a chunk stays in cache; larger chunks were
#: slower: docs/benchmarks.md, "Visibility precompute").
CHUNK_ROWS = 256
#: Rows of the thin (n, l) blocks orthonormalised at a time (float64 copies of this many).
ORTHO_ROWS = 1 << 14


@dataclass
class PCA:
    """mean (D,) float32, basis (K, D) float32 orthonormal rows, singular_values (K,),
    rms_error (radians), sign_flips (share of entries), coefficients (n, K) float32."""

    mean: np.ndarray
    basis: np.ndarray
    singular_values: np.ndarray
    coefficients: np.ndarray
    rms_error: float
    sign_flips: float


def _chunks(n: int):
    for start in range(0, n, CHUNK_ROWS):
        yield slice(start, min(start + CHUNK_ROWS, n))


def sum_of_squares(a: np.ndarray) -> float:
    """Σ a², accumulated in float64.

    Parameters
    ----------
    a : (n, K) float
        Possibly empty (0.0 then).

    Returns
    -------
    float

    Notes
    -----
    The empty case is explicit: over an empty contraction (K = 0 PCA components) numpy's
    einsum has returned uninitialised memory, NaN, in CI.
    """
    a = np.asarray(a)
    if a.size == 0:
        return 0.0
    return float(np.einsum("ij,ij->", a, a, dtype=np.float64))


def _moments(x: np.ndarray, right: np.ndarray | None = None):
    """Column mean (D,) float64 and ‖X − μ‖²_F, in one chunked pass; with ``right`` (D, l)
    also (X − μ) @ right (n, l) float32 in the same pass (one conversion of X's rows fewer)."""
    total = np.zeros(x.shape[1])
    square = 0.0
    product = None if right is None else np.empty((len(x), right.shape[1]), dtype=np.float32)
    for s in _chunks(len(x)):
        c = x[s].astype(np.float32, copy=False)
        if product is not None:
            product[s] = c @ right
        c = c.astype(np.float64)  # float64: the RMS error is a difference of such sums
        total += c.sum(axis=0)
        square += sum_of_squares(c)
    mean = total / max(len(x), 1)
    if product is not None:
        product -= mean.astype(np.float32) @ right
    return mean, max(square - len(x) * float(mean @ mean), 0.0), product


def _sketch_matrix(d: int, width: int, seed: int) -> np.ndarray:
    """The Gaussian test matrix (D, width) float32 of a seed."""
    return np.random.default_rng(seed).standard_normal((d, width)).astype(np.float32)


def _times(x, mean, right):
    """(X − μ) @ right, chunked.  right : (D, l)  →  (n, l) float32"""
    out = np.empty((len(x), right.shape[1]), dtype=np.float32)
    for s in _chunks(len(x)):
        out[s] = x[s].astype(np.float32, copy=False) @ right
    out -= mean @ right
    return out


def _transpose_times(x, mean, left):
    """(X − μ)ᵀ @ left, chunked.  left : (n, l)  →  (D, l) float32"""
    out = np.zeros((x.shape[1], left.shape[1]), dtype=np.float32)
    for s in _chunks(len(x)):
        out += x[s].astype(np.float32, copy=False).T @ left[s]
    out -= np.outer(mean, left.sum(axis=0))
    return out


def _orthonormalise(y: np.ndarray) -> np.ndarray:
    """Orthonormal basis of y's columns by Cholesky-QR, twice (CholeskyQR2; LAPACK's
    Householder QR is much slower on these tall, thin blocks: docs/benchmarks.md, "Visibility
    precompute").  (m, l) → (m, l) float32

    The Gram matrices are summed in float64 over row blocks and the triangular solve applied
    block by block, so beside the float32 result only a block is held in float64 (the (n, l)
    blocks of 1.5M vertices are 0.4 GB in float32, docs/scaling.md).
    """
    q = np.array(y, dtype=np.float32)
    blocks = [slice(s, min(s + ORTHO_ROWS, len(q))) for s in range(0, len(q), ORTHO_ROWS)]
    for _ in range(2):
        gram = np.zeros((q.shape[1], q.shape[1]))
        for s in blocks:
            c = q[s].astype(np.float64)
            gram += c.T @ c
        gram += np.eye(len(gram)) * (1e-12 * np.trace(gram) + 1e-300)
        solve = np.linalg.inv(np.linalg.cholesky(gram)).T
        for s in blocks:
            q[s] = q[s].astype(np.float64) @ solve
    return q


def randomized_svd(
    x: np.ndarray,
    mean: np.ndarray,
    rank: int,
    seed: int = 0,
    iterations: int = POWER_ITERATIONS,
    sketch: np.ndarray | None = None,
):
    """Top ``rank`` singular triplets of X − μ (randomized: a sketch and power iterations).

    Parameters
    ----------
    x : (n, D) float
        X, any float dtype.
    mean : (D,) float
        μ.
    rank : int
        The singular triplets wanted.
    seed : int
        The random sketch Ω's seed.
    iterations : int
        Power iterations.
    sketch : (n, width) float32, optional
        (X − μ) Ω for this seed's Ω (``_sketch_matrix``), if already made (``_moments``),
        width = min(rank + OVERSAMPLE, n, D).

    Returns
    -------
    values : (rank,) float
        The singular values.
    vectors : (rank, D) float32
        The right singular vectors, orthonormal rows.
    """
    n, d = x.shape
    width = min(rank + OVERSAMPLE, n, d)
    mean = mean.astype(np.float32)
    if sketch is None:
        sketch = _times(x, mean, _sketch_matrix(d, width, seed))
    q = _orthonormalise(sketch)
    for _ in range(iterations):
        z = _orthonormalise(_transpose_times(x, mean, q))
        q = _orthonormalise(_times(x, mean, z))
    b = _transpose_times(x, mean, q).T  # (width, D) = Qᵀ (X − μ)
    # SVD of the thin b through its (width × width) Gram matrix: b bᵀ = U Σ² Uᵀ,
    # Vᵀ = Σ⁻¹ Uᵀ b (LAPACK's gesdd on the wide b is much slower here).
    b = b.astype(np.float64)
    eigenvalues, u = np.linalg.eigh(b @ b.T)
    order = np.argsort(eigenvalues)[::-1]
    sigma = np.sqrt(np.maximum(eigenvalues[order], 0.0))
    k = min(rank, int(np.count_nonzero(sigma > 1e-9 * max(sigma[0], 1e-300))))
    vt = _orthonormalise((u[:, order[:k]].T @ b / sigma[:k, None]).T).T
    return sigma[:k], vt


def choose_components(
    singular_values: np.ndarray, total_square: float, entries: int, error_target: float
) -> int:
    """Smallest K whose predicted RMS error sqrt((total − Σ_{k<K} σ²)/entries) ≤ target;
    all of them when none does."""
    residual = total_square - np.concatenate([[0.0], np.cumsum(singular_values**2)])
    rms = np.sqrt(np.maximum(residual, 0.0) / max(entries, 1))
    meets = np.nonzero(rms <= error_target)[0]
    return int(meets[0]) if len(meets) else len(singular_values)


def fit(
    x: np.ndarray,
    components: int | None = None,
    error_target: float = DEFAULT_ERROR_TARGET,
    seed: int = 0,
) -> PCA:
    """PCA of the rows of X (n, D) with K fixed (``components``) or chosen by ``error_target``
    (RMS radians). Memory: X itself plus O((n + D)(K + OVERSAMPLE)) float32.

    The RMS error is measured on the stored (float32) reconstruction, chunk by chunk in the
    pass that projects the rows and counts sign flips. The identity
    ‖X − μ − C B‖² = ‖X − μ‖² − ‖C‖² would spare the subtraction, but it is a difference of
    two large float32-rounded sums: below about √ε₃₂ · RMS(X − μ) it reports rounding noise
    (a different one for each BLAS build), not the fit's error.
    """
    n, d = x.shape
    if n == 0:
        raise ValueError("no rows to compress")
    if components is not None and not 0 <= components <= min(MAX_COMPONENTS, d):
        raise ValueError(f"components must be in [0, {min(MAX_COMPONENTS, d)}], got {components}")
    rank = MAX_COMPONENTS if components is None else components
    rank = min(rank, n, d)
    omega = _sketch_matrix(d, min(rank + OVERSAMPLE, n, d), seed) if rank > 0 else None
    mean, total, sketch = _moments(x, omega)
    mean32 = mean.astype(np.float32)
    if rank > 0:
        fast = components is None or components <= FAST_COMPONENTS
        sigma, basis = randomized_svd(
            x, mean, rank, seed, 0 if fast else POWER_ITERATIONS, sketch=sketch
        )
    else:
        sigma, basis = np.zeros(0), np.zeros((0, d), dtype=np.float32)
    if components is None:
        k = choose_components(sigma, total, n * d, error_target)
        if k > FAST_COMPONENTS:  # a large K: refine with a subspace iteration
            sigma, basis = randomized_svd(x, mean, rank, seed, POWER_ITERATIONS, sketch=sketch)
            k = choose_components(sigma, total, n * d, error_target)
        sigma, basis = sigma[:k], basis[:k]
    basis = np.ascontiguousarray(basis, dtype=np.float32)
    coefficients = np.empty((n, len(basis)), dtype=np.float32)
    shift = mean32 @ basis.T
    flips = 0
    residual = 0.0
    for s in _chunks(n):
        original = x[s].astype(np.float32, copy=False)
        coefficients[s] = original @ basis.T - shift
        recon = coefficients[s] @ basis
        recon += mean32
        flips += int(np.count_nonzero((recon > 0) != (original > 0)))
        recon -= original
        residual += sum_of_squares(recon)
    return PCA(
        mean=mean32,
        basis=basis,
        singular_values=np.asarray(sigma, dtype=float),
        coefficients=coefficients,
        rms_error=float(np.sqrt(residual / (n * d))),
        sign_flips=flips / (n * d),
    )


def compact(fit_: PCA, error_target: float) -> PCA:
    """The fit with float16 coefficients where they still meet ``error_target`` (RMS radians),
    else the fit unchanged.

    The rounding error ΔC lies in the span of the orthonormal basis rows and the PCA residual
    is orthogonal to it, so the error with float16 coefficients is exactly
    sqrt(rms² + ‖ΔC‖²_F / (nD)) — no pass over X. (Sign flips stay those of the float32
    coefficients.) Half the size of the asset's largest arrays: docs/scaling.md.
    """
    c = fit_.coefficients
    if c.size == 0 or fit_.rms_error > error_target:
        return fit_
    half = c.astype(np.float16)
    if not np.all(np.isfinite(half)):
        return fit_
    rounding = 0.0
    for s in _chunks(len(c)):
        delta = half[s].astype(np.float64) - c[s]
        rounding += sum_of_squares(delta)
    rms = float(np.sqrt(fit_.rms_error**2 + rounding / (len(c) * fit_.basis.shape[1])))
    if rms > error_target:
        return fit_
    return replace(fit_, coefficients=half, rms_error=rms)


def reconstruct(mean: np.ndarray, basis: np.ndarray, coefficients: np.ndarray) -> np.ndarray:
    """The rows the PCA stands for: mean + coefficients @ basis.

    Parameters
    ----------
    mean : (D,) float
    basis : (K, D) float
    coefficients : (m, K) float

    Returns
    -------
    (m, D) float32
    """
    return mean + coefficients @ basis
