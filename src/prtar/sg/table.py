"""2-D lookup tables over (angle, log sharpness), laid out exactly as the GPU samples them.

A :class:`LobeTable` holds ``values (n_theta, n_lambda) float32``: row i is the angle node
θ_i, column j the sharpness node λ_j. Both axes are uniform in a *warped* coordinate, so
that a GPU 2-D texture with linear filtering reproduces :meth:`LobeTable.lookup` exactly:

- angle warp: ``w(θ) = asinh(θ / ε) + θ / δ`` (ε = ``warp_width``, δ = ``warp_linear``,
  radians), nodes uniform in w between w(θ_lo) and w(θ_hi), i.e. θ_i solves
  ``w(θ_i) = w(θ_lo) + (w(θ_hi) − w(θ_lo)) · i / (n_theta − 1)``.
  Node spacing is ≈ ε·Δw near θ = 0 (where a sharp lobe's visibility changes over
  ~1/√λ radians), ∝ |θ| further out, and never more than δ·Δw.
- sharpness: nodes uniform in ln λ between ``log_sharpness_range``.

Continuous node coordinates (node centres at integers, as numpy indexes them):
``x = (w(θ) − w(θ_lo)) / (w(θ_hi) − w(θ_lo)) · (n_theta − 1)`` and
``y = (ln λ − a) / (b − a) · (n_lambda − 1)``, both clamped to the table.

GPU convention: upload ``values`` row-major with ``glTexImage2D(width=n_lambda,
height=n_theta)`` (so texture s ↔ λ, t ↔ θ), GL_LINEAR, GL_CLAMP_TO_EDGE, and sample at the
texel centres ``s = (y + 0.5) / n_lambda``, ``t = (x + 0.5) / n_theta``. In GLSL::

    float w = asinh(theta / eps) + theta / delta;
    float x = (w - w_lo) / (w_hi - w_lo) * float(n_theta - 1);
    float y = (log(lambda) - a) / (b - a) * float(n_lambda - 1);
    float f = texture(table, vec2((y + 0.5) / n_lambda, (x + 0.5) / n_theta)).r;

(GPUs interpolate with ~8-bit fractional weights, adding up to ~1/512 of one texel step.)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from prtar.cache import cached_arrays


@dataclass(frozen=True)
class LobeTable:
    """Bilinear table over (warped angle, ln sharpness).

    Parameters
    ----------
    values : (n_theta, n_lambda) float32
        The tabulated function at the nodes (row i: θ_i, column j: λ_j).
    theta_range : (float, float)
        (θ_lo, θ_hi), radians.
    log_sharpness_range : (float, float)
        (ln λ_lo, ln λ_hi).
    warp_width : float
        ε of the angle warp, radians.
    warp_linear : float
        δ of the angle warp, radians (∞: asinh alone).
    """

    values: np.ndarray
    theta_range: tuple[float, float]
    log_sharpness_range: tuple[float, float]
    warp_width: float
    warp_linear: float = np.inf

    def __post_init__(self):
        v = np.asarray(self.values, dtype=np.float32)
        if v.ndim != 2 or min(v.shape) < 2:
            raise ValueError(f"values must be (n_theta ≥ 2, n_lambda ≥ 2), got {v.shape}")
        object.__setattr__(self, "values", v)

    @classmethod
    def tabulate(
        cls,
        function,
        shape: tuple[int, int],
        theta_range: tuple[float, float],
        sharpness_range: tuple[float, float],
        warp_width: float,
        warp_linear: float = np.inf,
    ):
        """:func:`build` over ln λ ∈ [ln λ_lo, ln λ_hi] of ``sharpness_range``, as ``cls``.

        Parameters
        ----------
        function : callable
            ``function(theta (n_theta, 1), sharpness (1, n_lambda)) -> (n_theta, n_lambda)``.
        shape : (int, int)
            (n_theta, n_lambda).
        theta_range : (float, float)
            (θ_lo, θ_hi), radians.
        sharpness_range : (float, float)
            (λ_lo, λ_hi).
        warp_width, warp_linear : float
            ε and δ of the angle warp, radians.

        Returns
        -------
        cls
        """
        t = build(
            function,
            shape[0],
            shape[1],
            theta_range,
            (float(np.log(sharpness_range[0])), float(np.log(sharpness_range[1]))),
            warp_width,
            warp_linear,
        )
        return cls(t.values, t.theta_range, t.log_sharpness_range, t.warp_width, t.warp_linear)

    @property
    def shape(self) -> tuple[int, int]:
        return self.values.shape

    def warp(self, theta: np.ndarray) -> np.ndarray:
        """w(θ) = asinh(θ / ε) + θ / δ with this table's ε and δ.

        Parameters
        ----------
        theta : (...) float
            Angles, radians.

        Returns
        -------
        (...) float
        """
        return warp(theta, self.warp_width, self.warp_linear)

    def theta_nodes(self) -> np.ndarray:
        """Angle of each row.

        Returns
        -------
        (n_theta,) float
            Radians.
        """
        return node_angles(self.shape[0], self.theta_range, self.warp_width, self.warp_linear)

    def sharpness_nodes(self) -> np.ndarray:
        """Sharpness of each column.

        Returns
        -------
        (n_lambda,) float
        """
        return np.exp(np.linspace(*self.log_sharpness_range, self.shape[1]))

    def coordinates(
        self, theta: np.ndarray, sharpness: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Continuous (row, column) node coordinates, clamped to the table.

        Parameters
        ----------
        theta : (...) float
            Angles, radians.
        sharpness : (...) float
            Sharpness λ, the shape of ``theta``.

        Returns
        -------
        x, y : (...) float
            Row and column coordinates (node centres at integers).
        """
        n_theta, n_lambda = self.shape
        w_lo, w_hi = self.warp(self.theta_range[0]), self.warp(self.theta_range[1])
        x = (self.warp(theta) - w_lo) / (w_hi - w_lo) * (n_theta - 1)
        a, b = self.log_sharpness_range
        log_s = np.log(np.maximum(np.asarray(sharpness, dtype=float), 1e-300))
        y = (log_s - a) / (b - a) * (n_lambda - 1)
        return np.clip(x, 0.0, n_theta - 1), np.clip(y, 0.0, n_lambda - 1)

    def lookup(self, theta: np.ndarray, sharpness: np.ndarray) -> np.ndarray:
        """Bilinear lookup.

        Parameters
        ----------
        theta : (...) float
            Angles, radians.
        sharpness : (...) float
            Sharpness λ, broadcast against ``theta``.

        Returns
        -------
        (...) float64
        """
        x, y = self.coordinates(*np.broadcast_arrays(theta, sharpness))
        n_theta, n_lambda = self.shape
        i = np.minimum(x.astype(np.intp), n_theta - 2)
        j = np.minimum(y.astype(np.intp), n_lambda - 2)
        fx, fy = x - i, y - j
        v = self.values
        top = v[i, j] * (1.0 - fy) + v[i, j + 1] * fy
        bottom = v[i + 1, j] * (1.0 - fy) + v[i + 1, j + 1] * fy
        return top * (1.0 - fx) + bottom * fx


def warp(theta: np.ndarray, warp_width: float, warp_linear: float = np.inf) -> np.ndarray:
    """w(θ) = asinh(θ / ε) + θ / δ, strictly increasing.

    Parameters
    ----------
    theta : (...) float
        Angles, radians.
    warp_width : float
        ε, radians.
    warp_linear : float
        δ, radians (∞: asinh alone).

    Returns
    -------
    (...) float
    """
    theta = np.asarray(theta, dtype=float)
    return np.arcsinh(theta / warp_width) + theta / warp_linear


def node_angles(
    n_theta: int, theta_range: tuple[float, float], warp_width: float, warp_linear: float = np.inf
) -> np.ndarray:
    """Row angles θ_i: w(θ_i) uniform in [w(θ_lo), w(θ_hi)] (bisection).

    Parameters
    ----------
    n_theta : int
        Number of rows.
    theta_range : (float, float)
        (θ_lo, θ_hi), radians.
    warp_width, warp_linear : float
        ε and δ of the warp, radians.

    Returns
    -------
    (n_theta,) float
        Radians, from θ_lo to θ_hi exactly.
    """
    lo, hi = float(theta_range[0]), float(theta_range[1])
    target = np.linspace(
        warp(lo, warp_width, warp_linear), warp(hi, warp_width, warp_linear), int(n_theta)
    )
    a, b = np.full(target.shape, lo), np.full(target.shape, hi)
    for _ in range(200):
        m = 0.5 * (a + b)
        below = warp(m, warp_width, warp_linear) < target
        a, b = np.where(below, m, a), np.where(below, b, m)
    theta = 0.5 * (a + b)
    theta[0], theta[-1] = lo, hi
    return theta


def matched_warp_width(
    n_theta: int, theta_max: float, knot: float, warp_width: float, warp_linear: float = np.inf
) -> float:
    """ε near ``warp_width`` for which ±``knot`` falls exactly on a node of a symmetric
    table over [−θ_max, θ_max] with odd ``n_theta`` (so a kink of the tabulated function at
    ±knot is reproduced exactly by linear interpolation).

    Parameters
    ----------
    n_theta : int
        Number of rows (odd).
    theta_max : float
        Half-range of the table, radians.
    knot : float
        The angle that must be a node, radians.
    warp_width, warp_linear : float
        The nominal ε and the δ of the warp, radians.

    Returns
    -------
    float
        The matched ε.
    """
    half = (int(n_theta) - 1) // 2

    def ratio(e):
        return warp(knot, e, warp_linear) / warp(theta_max, e, warp_linear)

    m = round(ratio(warp_width) * half)
    return float(brentq(lambda e: ratio(e) - m / half, warp_width / 20, warp_width * 20))


def build(
    function,
    n_theta: int,
    n_lambda: int,
    theta_range: tuple[float, float],
    log_sharpness_range: tuple[float, float],
    warp_width: float,
    warp_linear: float = np.inf,
) -> LobeTable:
    """Tabulate a function at the nodes of a :class:`LobeTable`.

    Tables cost seconds to build, so the values are cached on disk (``prtar.cache``).

    Parameters
    ----------
    function : callable
        ``function(theta (n_theta, 1), sharpness (1, n_lambda)) -> (n_theta, n_lambda)``.
    n_theta, n_lambda : int
        The table's shape.
    theta_range : (float, float)
        (θ_lo, θ_hi), radians.
    log_sharpness_range : (float, float)
        (ln λ_lo, ln λ_hi).
    warp_width, warp_linear : float
        ε and δ of the angle warp, radians.

    Returns
    -------
    LobeTable
    """
    theta = node_angles(n_theta, theta_range, warp_width, warp_linear)
    sharpness = np.exp(np.linspace(*log_sharpness_range, int(n_lambda)))
    values = cached_arrays(
        "table",
        (
            function.__qualname__,
            n_theta,
            n_lambda,
            theta_range,
            log_sharpness_range,
            warp_width,
            warp_linear,
        ),
        lambda: {"values": function(theta[:, None], sharpness[None, :]).astype(np.float32)},
        (function.__module__, "prtar.sg.quadrature", __name__),
    )["values"]
    return LobeTable(
        values.astype(np.float32),
        (float(theta_range[0]), float(theta_range[1])),
        (float(log_sharpness_range[0]), float(log_sharpness_range[1])),
        float(warp_width),
        float(warp_linear),
    )
