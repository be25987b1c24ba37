"""Spherical Gaussian algebra (docs/method.md §2), vectorised over lobes.

    G(v; p, λ, μ) = μ · exp(λ (v·p − 1))

``p`` unit axis ``(n, 3)``, ``λ`` sharpness ``(n,)`` (> 0, up to 1e5), ``μ`` amplitude
``(n,)`` or ``(n, c)`` (``c = 3`` for RGB light). Every exponent is kept ≤ 0, so nothing
overflows at λ = 1e5 and anti-parallel axes give a finite (tiny) product.
All functions broadcast their lobe arguments against each other.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from prtar.tol import ZERO_NORM

TWO_PI = 2.0 * np.pi
HALF_PI = 0.5 * np.pi

#: max(0, cos θ) ≈ G(·; n, 2.133, 1.170) — the single-lobe cosine fit used by the thesis
#: (Wang et al. 2009). Its error: docs/accuracy.md, "Spherical Gaussians"; ``prtar.sg.cosine``
#: computes the integral accurately.
COSINE_SHARPNESS = 2.133
COSINE_AMPLITUDE = 1.170


def _amp(amplitude: np.ndarray, like: np.ndarray) -> np.ndarray:
    """Broadcast a per-lobe factor ``like (...)`` against amplitude ``(...)`` or ``(..., c)``."""
    amplitude = np.asarray(amplitude, dtype=float)
    like = np.asarray(like, dtype=float)
    if amplitude.ndim == like.ndim + 1:
        return like[..., None]
    return like


def normalize(v: np.ndarray) -> np.ndarray:
    """Unit vectors along ``v``.

    Parameters
    ----------
    v : (..., 3) float
        Directions, any non-zero length.

    Returns
    -------
    (..., 3) float
        ``v`` divided by its length.

    Raises
    ------
    ValueError
        If any direction has zero length.
    """
    v = np.asarray(v, dtype=float)
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(norm < ZERO_NORM):
        raise ValueError("cannot normalise a zero-length direction")
    return v / norm


def evaluate(
    directions: np.ndarray, axes: np.ndarray, sharpness: np.ndarray, amplitude: np.ndarray
) -> np.ndarray:
    """Sum of SG lobes at ``directions``.

    Parameters
    ----------
    directions : (m, 3) float
        Unit directions to evaluate at.
    axes : (n, 3) float
        Unit lobe axes p.
    sharpness : (n,) float
        Lobe sharpness λ.
    amplitude : (n,) or (n, c) float
        Lobe amplitude μ (``c = 3`` for RGB).

    Returns
    -------
    (m,) or (m, c) float
        Σ_j G(v; p_j, λ_j, μ_j) at each direction.
    """
    directions = np.asarray(directions, dtype=float)
    axes = np.atleast_2d(np.asarray(axes, dtype=float))
    if directions.ndim != 2 or directions.shape[-1] != 3:
        raise ValueError(f"directions must be (m, 3), got {directions.shape}")
    if axes.shape[-1] != 3:
        raise ValueError(f"axes must be (n, 3), got {axes.shape}")
    sharpness = np.atleast_1d(np.asarray(sharpness, dtype=float))
    weights = np.exp(sharpness * (directions @ axes.T - 1.0))  # (m, n)
    return weights @ np.asarray(amplitude, dtype=float)


def integral(sharpness: np.ndarray, amplitude: np.ndarray) -> np.ndarray:
    """∫_S² G dv = 2π μ / λ · (1 − e^(−2λ)), per lobe.

    Parameters
    ----------
    sharpness : (n,) float
        Lobe sharpness λ.
    amplitude : (n,) or (n, c) float
        Lobe amplitude μ.

    Returns
    -------
    (n,) or (n, c) float
        Each lobe's integral over the sphere, the shape of ``amplitude``.
    """
    sharpness = np.asarray(sharpness, dtype=float)
    factor = TWO_PI * _sphere_factor(sharpness)
    return np.asarray(amplitude, dtype=float) * _amp(amplitude, factor)


def unit_integral(sharpness: np.ndarray) -> np.ndarray:
    """∫G for unit amplitude: 2π/λ (1 − e^(−2λ)), finite as λ → 0.

    Parameters
    ----------
    sharpness : (...) float
        Lobe sharpness λ ≥ 0.

    Returns
    -------
    (...) float
        The integral, the shape of ``sharpness`` (4π at λ = 0).
    """
    return TWO_PI * _sphere_factor(sharpness)


def _sphere_factor(sharpness: np.ndarray) -> np.ndarray:
    """(1 − e^(−2λ)) / λ, finite as λ → 0 (limit 2)."""
    sharpness = np.asarray(sharpness, dtype=float)
    small = sharpness < 1e-8
    safe = np.where(small, 1.0, sharpness)
    return np.where(small, 2.0 - 2.0 * sharpness, -np.expm1(-2.0 * safe) / safe)


def product(
    axes1: np.ndarray,
    sharpness1: np.ndarray,
    amplitude1: np.ndarray,
    axes2: np.ndarray,
    sharpness2: np.ndarray,
    amplitude2: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Product of two SGs, itself an SG (docs/method.md §2, thesis eqs. 23–25, eq. 24 corrected).

    u = λ1 p1 + λ2 p2, λm = |u|, pm = u / λm, μm = μ1 μ2 exp(λm − λ1 − λ2) (exponent ≤ 0).
    Where λm = 0 (equal sharpness, anti-parallel axes) the product is the constant
    μ1 μ2 e^(−2λ1); its axis is then arbitrary and set to p1.

    Parameters
    ----------
    axes1, axes2 : (..., 3) float
        Unit axes of the two lobes (broadcast together with the other arguments).
    sharpness1, sharpness2 : (...) float
        Their sharpness.
    amplitude1, amplitude2 : (...) or (..., c) float
        Their amplitudes; if either has a channel axis, so does the product.

    Returns
    -------
    axes : (..., 3) float
        The product's unit axis pm.
    sharpness : (...) float
        Its sharpness λm.
    amplitude : (...) or (..., c) float
        Its amplitude μm.
    """
    axes1 = np.asarray(axes1, dtype=float)
    axes2 = np.asarray(axes2, dtype=float)
    s1 = np.asarray(sharpness1, dtype=float)
    s2 = np.asarray(sharpness2, dtype=float)
    u = s1[..., None] * axes1 + s2[..., None] * axes2
    sm = np.linalg.norm(u, axis=-1)
    degenerate = sm < ZERO_NORM * np.maximum(1.0, s1 + s2)
    axes = np.where(
        degenerate[..., None],
        np.broadcast_to(axes1, u.shape),
        u / np.where(degenerate, 1.0, sm)[..., None],
    )
    scale = np.exp(sm - s1 - s2)
    a1 = np.asarray(amplitude1, dtype=float)
    a2 = np.asarray(amplitude2, dtype=float)
    rgb = max(a1.ndim - s1.ndim, a2.ndim - s2.ndim, 0) > 0
    if rgb:
        a1 = a1 if a1.ndim > s1.ndim else a1[..., None]
        a2 = a2 if a2.ndim > s2.ndim else a2[..., None]
        amplitude = a1 * a2 * scale[..., None]
    else:
        amplitude = a1 * a2 * scale
    return axes, sm, amplitude


def inner_product(
    axes1: np.ndarray,
    sharpness1: np.ndarray,
    amplitude1: np.ndarray,
    axes2: np.ndarray,
    sharpness2: np.ndarray,
    amplitude2: np.ndarray,
) -> np.ndarray:
    """∫_S² G1 G2 dv = 2π μ1 μ2 exp(λm − λ1 − λ2) (1 − e^(−2λm)) / λm, broadcast.

    Finite for λ up to 1e5 and for anti-parallel axes (λm → 0 gives the limit 4π μ1 μ2 e^(−2λ)).

    Parameters
    ----------
    axes1, sharpness1, amplitude1, axes2, sharpness2, amplitude2
        The two lobes, as for :func:`product`.

    Returns
    -------
    (...) or (..., c) float
        The integral of the product over the sphere.
    """
    _, sm, amp = product(axes1, sharpness1, amplitude1, axes2, sharpness2, amplitude2)
    return integral(sm, amp)


def cosine_lobe(normals: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The single clamped-cosine SG G(i; n, 2.133, 1.170) for each normal.

    Parameters
    ----------
    normals : (..., 3) float
        Unit surface normals, the lobes' axes.

    Returns
    -------
    axes : (..., 3) float
        ``normals``.
    sharpness : (...) float
        ``COSINE_SHARPNESS`` everywhere.
    amplitude : (...) float
        ``COSINE_AMPLITUDE`` everywhere.
    """
    normals = np.asarray(normals, dtype=float)
    shape = normals.shape[:-1]
    return (
        normals,
        np.full(shape, COSINE_SHARPNESS),
        np.full(shape, COSINE_AMPLITUDE),
    )


def rotate(axes: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """Rotate lobe axes: R p.

    Parameters
    ----------
    axes : (..., 3) float
        Lobe axes.
    rotation : (3, 3) or (4, 4) float
        The rotation R (of a 4×4, its upper-left 3×3).

    Returns
    -------
    (..., 3) float
        The rotated axes.
    """
    rotation = np.asarray(rotation, dtype=float)[:3, :3]
    return np.asarray(axes, dtype=float) @ rotation.T


@dataclass
class SGArray:
    """A thin holder for a set of lobes; the math lives in the functions above.

    Parameters
    ----------
    axes : (n, 3) float
        Unit lobe axes.
    sharpness : (n,) float
        Lobe sharpness λ.
    amplitude : (n,) or (n, c) float
        Lobe amplitude μ (grey, or ``c`` channels; RGB is ``c = 3``).
    """

    axes: np.ndarray
    sharpness: np.ndarray
    amplitude: np.ndarray

    def __post_init__(self):
        self.axes = np.atleast_2d(np.asarray(self.axes, dtype=float))
        self.sharpness = np.atleast_1d(np.asarray(self.sharpness, dtype=float))
        self.amplitude = np.asarray(self.amplitude, dtype=float)
        n = len(self.axes)
        if self.axes.shape != (n, 3):
            raise ValueError(f"axes must be (n, 3), got {self.axes.shape}")
        if self.sharpness.shape != (n,):
            raise ValueError(f"sharpness must be ({n},), got {self.sharpness.shape}")
        if self.amplitude.shape not in {(n,), (n, 3)} and not (
            self.amplitude.ndim == 2 and self.amplitude.shape[0] == n
        ):
            raise ValueError(f"amplitude must be ({n},) or ({n}, c), got {self.amplitude.shape}")

    def __len__(self) -> int:
        return len(self.axes)

    def rgb_amplitude(self) -> np.ndarray:
        """The amplitudes as RGB: a scalar (grey) lobe is repeated into all three channels.
        The one place that broadcast is written.

        Returns
        -------
        (n, 3) float
        """
        if self.amplitude.ndim == 1:
            return np.repeat(self.amplitude[:, None], 3, axis=1)
        return self.amplitude

    def evaluate(self, directions: np.ndarray) -> np.ndarray:
        """The lobes' sum at ``directions`` (:func:`evaluate`).

        Parameters
        ----------
        directions : (m, 3) float
            Unit directions.

        Returns
        -------
        (m,) or (m, c) float
        """
        return evaluate(directions, self.axes, self.sharpness, self.amplitude)

    def integral(self) -> np.ndarray:
        """Per-lobe integral over the sphere.

        Returns
        -------
        (n,) or (n, c) float
        """
        return integral(self.sharpness, self.amplitude)

    def rotated(self, rotation: np.ndarray) -> SGArray:
        """A copy with the axes rotated (:func:`rotate`).

        Parameters
        ----------
        rotation : (3, 3) or (4, 4) float
            The rotation (of a 4×4, its upper-left 3×3).

        Returns
        -------
        SGArray
        """
        return SGArray(rotate(self.axes, rotation), self.sharpness.copy(), self.amplitude.copy())
