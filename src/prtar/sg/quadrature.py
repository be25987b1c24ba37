"""Reference integration over the sphere, for tests and ground truth (independent of the
closed forms in ``prtar.sg.core``).

Three rules, each returning ``directions (m, 3)`` and ``weights (m,)`` with
Σ w f(v) ≈ ∫_S² f(v) dv:

- :func:`fibonacci_sphere` — n near-equal-area points, equal weights 4π/n; for smooth,
  broad integrands (error falls roughly like n^(-3/2) for smooth f).
- :func:`gauss_sphere` — Gauss–Legendre in cos θ × uniform azimuth; exact for spherical
  polynomials of degree ≤ min(2·n_polar − 1, n_azimuth − 1).
- :func:`lobe_quadrature` — for sharp lobes (λ up to 1e5): polar rings around an axis p,
  in the variable u = 1 − cos θ (dv = du dφ, SG = μ e^(−λu)), split into panels at
  u = 2^k/λ so e^(−λu) is resolved at every scale; optionally clipped to a half-space
  {v : v·b ≥ 0}, in which case each ring keeps only its visible arc φ ∈ [−φ0, φ0] (found in
  closed form) and the panels also break where rings touch the boundary circle.

Every panel uses Gauss–Legendre after the substitution u = c − h cos(π s), s ∈ [0, 1]
(:func:`panel_rule`): it clusters nodes at both panel ends, where the arc length φ0(u) has
square-root behaviour (the rings tangent to the boundary circle), making the integrand
smooth in s.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

FOUR_PI = 4.0 * np.pi


@lru_cache(maxsize=32)
def _gauss_legendre01(order: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss–Legendre nodes and weights on [0, 1]."""
    x, w = np.polynomial.legendre.leggauss(int(order))
    return 0.5 * (x + 1.0), 0.5 * w


def panel_rule(breakpoints: np.ndarray, order: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """Composite Gauss–Legendre rule over sorted breakpoints, with end clustering.

    On each panel [a, b]: x = (a + b)/2 − (b − a)/2 · cos(π s), s ∈ [0, 1], Jacobian
    (b − a)/2 · π sin(π s) — integrands with √ behaviour at panel ends become smooth.
    Zero-length panels get zero weight, so breakpoint sets may contain duplicates.

    Parameters
    ----------
    breakpoints : (..., k) float
        Panel ends, sorted along the last axis.
    order : int
        Gauss–Legendre nodes per panel.

    Returns
    -------
    nodes : (..., (k − 1)·order) float
    weights : (..., (k − 1)·order) float
    """
    b = np.asarray(breakpoints, dtype=float)
    s, w = _gauss_legendre01(order)
    lo, hi = b[..., :-1, None], b[..., 1:, None]
    mid, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    nodes = mid - half * np.cos(np.pi * s)
    weights = half * np.pi * np.sin(np.pi * s) * w
    shape = b.shape[:-1] + (-1,)
    return nodes.reshape(shape), weights.reshape(shape)


def fibonacci_sphere(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Fibonacci (golden-angle spiral) points, equal area per point.

    Parameters
    ----------
    n : int
        Number of points (≥ 1).

    Returns
    -------
    directions : (n, 3) float
        Unit directions.
    weights : (n,) float
        Each 4π/n.
    """
    n = int(n)
    if n < 1:
        raise ValueError(f"need at least one point, got {n}")
    k = np.arange(n) + 0.5
    z = 1.0 - 2.0 * k / n
    phi = np.pi * (3.0 - np.sqrt(5.0)) * k
    r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    dirs = np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=-1)
    return dirs, np.full(n, FOUR_PI / n)


def gauss_sphere(n_polar: int, n_azimuth: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Product rule: Gauss–Legendre in z = cos θ × uniform trapezoid in azimuth.

    Exact for polynomials in (x, y, z) of degree ≤ min(2·n_polar − 1, n_azimuth − 1).

    Parameters
    ----------
    n_polar : int
        Gauss–Legendre nodes in cos θ.
    n_azimuth : int, optional
        Azimuth samples (default 2 · ``n_polar``).

    Returns
    -------
    directions : (n_polar · n_azimuth, 3) float
        Unit directions.
    weights : (n_polar · n_azimuth,) float
    """
    n_azimuth = 2 * int(n_polar) if n_azimuth is None else int(n_azimuth)
    z, wz = np.polynomial.legendre.leggauss(int(n_polar))
    phi = 2.0 * np.pi * (np.arange(n_azimuth) + 0.5) / n_azimuth
    r = np.sqrt(1.0 - z * z)
    dirs = np.stack(
        np.broadcast_arrays(
            r[:, None] * np.cos(phi)[None], r[:, None] * np.sin(phi)[None], z[:, None]
        ),
        axis=-1,
    ).reshape(-1, 3)
    weights = (wz[:, None] * np.full(n_azimuth, 2.0 * np.pi / n_azimuth)[None]).reshape(-1)
    return dirs, weights


def orthonormal_frame(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit tangents t1, t2 with (t1, t2, axis) right-handed.

    Parameters
    ----------
    axis : (3,) float
        The frame's third axis (normalised here).

    Returns
    -------
    t1, t2 : (3,) float
    """
    p = np.asarray(axis, dtype=float)
    p = p / np.linalg.norm(p)
    helper = np.array([1.0, 0.0, 0.0]) if abs(p[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    t1 = np.cross(helper, p)
    t1 /= np.linalg.norm(t1)
    return t1, np.cross(p, t1)


def lobe_breakpoints(sharpness: float, tangency: float | None = None) -> np.ndarray:
    """Panel ends in u = 1 − cos θ ∈ [0, 2] for a lobe e^(−λu), optionally clipped.

    Always 0, 1, 2 and 2^k/λ (the lobe's scales). With ``tangency = a = 1 − cos β`` (the
    rings at θ = |β| and π − |β| touch the boundary circle): a and 2 − a, a + 2^k/λ (the decay
    just past the boundary), and a·(1 + 2^k), 2 − a·(1 + 2^k) (the arc φ0 changes on a
    θ-scale ~ |β| there, i.e. a u-scale ~ a).

    Parameters
    ----------
    sharpness : float
        λ of the lobe.
    tangency : float, optional
        a = 1 − cos β of a half-space clip; None for the whole sphere.

    Returns
    -------
    (k,) float
        Sorted, in [0, 2].
    """
    lam = float(sharpness)
    steps = 2.0 ** np.arange(-4, 24) / lam
    pts = [np.array([0.0, 1.0, 2.0]), steps]
    if tangency is not None:
        a = float(tangency)
        ratios = 1.0 + 2.0 ** np.arange(-4, 22)
        pts += [np.array([a, 2.0 - a]), a + steps, a * ratios, 2.0 - a * ratios]
    return np.unique(np.clip(np.concatenate(pts), 0.0, 2.0))


def lobe_quadrature(
    axis: np.ndarray,
    sharpness: float,
    halfspace: np.ndarray | None = None,
    order: int = 12,
    n_azimuth: int = 64,
) -> tuple[np.ndarray, np.ndarray]:
    """Quadrature aligned with a (sharp) lobe around ``axis``, optionally clipped.

    Integrates ∫_D f(v) dv where D is the sphere, or the half-space {v : v·b ≥ 0} if
    ``halfspace = b`` is given. Accurate for f = (smooth) × e^(λ(v·p − 1)), λ ∈ [1e-3, 1e5].

    In the lobe frame (t1, t2, p): v = sin θ (cos φ t1' + sin φ t2') + cos θ p with t1' the
    direction of b's tangential part, so v·b = cos θ sin β + sin θ cos φ cos β where
    sin β = p·b (β: signed angle of p above the boundary plane). A ring is visible for
    cos φ ≥ c = −cot θ tan β, i.e. φ ∈ [−φ0, φ0], φ0 = arccos(clip(c, −1, 1)); rings with
    θ < |β| or θ > π − |β| are wholly in or out. Azimuth: trapezoid on full rings,
    Gauss–Legendre (``n_azimuth`` nodes) on arcs.

    Parameters
    ----------
    axis : (3,) float
        The lobe axis p (normalised here).
    sharpness : float
        λ.
    halfspace : (3,) float, optional
        The half-space's unit normal b; None integrates over the whole sphere.
    order : int
        Gauss–Legendre nodes per u-panel.
    n_azimuth : int
        Azimuth nodes per ring.

    Returns
    -------
    directions : (m, 3) float
        Unit directions.
    weights : (m,) float
    """
    p = np.asarray(axis, dtype=float)
    p = p / np.linalg.norm(p)
    lam = float(sharpness)
    if halfspace is None:
        t1, t2 = orthonormal_frame(p)
        u, wu = panel_rule(lobe_breakpoints(lam), order)
        phi = 2.0 * np.pi * (np.arange(n_azimuth) + 0.5) / n_azimuth
        wphi = np.full(n_azimuth, 2.0 * np.pi / n_azimuth)
        phi0 = None
    else:
        b = np.asarray(halfspace, dtype=float)
        b = b / np.linalg.norm(b)
        sin_beta = float(np.clip(p @ b, -1.0, 1.0))
        cos_beta = np.sqrt(max(0.0, 1.0 - sin_beta * sin_beta))
        tangential = b - sin_beta * p
        if np.linalg.norm(tangential) > 1e-12:
            t1 = tangential / np.linalg.norm(tangential)
            t2 = np.cross(p, t1)
        else:
            t1, t2 = orthonormal_frame(p)
        # rings touch the boundary circle at θ = |β| and π − |β|: u = 1 ∓ cos β
        beta = np.arcsin(sin_beta)
        u, wu = panel_rule(lobe_breakpoints(lam, 2.0 * np.sin(0.5 * beta) ** 2), order)
        cos_t = 1.0 - u
        sin_t = np.sqrt(np.maximum(0.0, u * (2.0 - u)))
        num = -cos_t * sin_beta
        den = sin_t * cos_beta
        c = np.where(den > 0, num / np.where(den > 0, den, 1.0), np.where(num > 0, 2.0, -2.0))
        phi0 = np.arccos(np.clip(c, -1.0, 1.0))  # (nu,)
        s, ws = np.polynomial.legendre.leggauss(n_azimuth)
        phi = phi0[:, None] * s[None]  # (nu, n_azimuth), Gauss–Legendre on [−φ0, φ0]
        wphi = phi0[:, None] * ws[None]
    cos_t = 1.0 - u
    sin_t = np.sqrt(np.maximum(0.0, u * (2.0 - u)))
    if phi0 is None:
        phi_grid = np.broadcast_to(phi[None], (len(u), n_azimuth))
        w_grid = wu[:, None] * wphi[None]
    else:
        phi_grid = phi
        w_grid = wu[:, None] * wphi
    st = sin_t[:, None]
    dirs = (
        (st * np.cos(phi_grid))[..., None] * t1
        + (st * np.sin(phi_grid))[..., None] * t2
        + np.broadcast_to(cos_t[:, None], phi_grid.shape)[..., None] * p
    )
    keep = w_grid > 0
    return dirs[keep], w_grid[keep]


def integrate(f, directions: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Σ_k w_k f(v_k).

    Parameters
    ----------
    f : callable
        ``f(directions (m, 3)) -> (m,) or (m, c)``.
    directions : (m, 3) float
        The rule's directions.
    weights : (m,) float
        Its weights.

    Returns
    -------
    float or (c,) float
    """
    values = np.asarray(f(directions), dtype=float)
    return np.tensordot(weights, values, axes=(0, 0))


def halfspace_lobe_integral(
    elevation: np.ndarray, sharpness: np.ndarray, weight: str = "one", order: int = 12
) -> np.ndarray:
    """∫_{v·b ≥ 0} e^(λ(v·p − 1)) w(v) dv with p·b = sin β, as a 1-D integral over rings.

    The rings around p at polar angle θ (u = 1 − cos θ) keep their visible arc
    φ ∈ [−φ0(u), φ0(u)] (see :func:`lobe_quadrature`), whose integral is closed-form:
    w = 1 gives 2 φ0;  w = v·b (``weight="cosine"``, the clamped cosine max(0, b·v)) gives
    2 φ0 cos θ sin β + 2 sin θ cos β sin φ0. What is left is
    ∫_0^2 e^(−λu) A(u) du, done with :func:`panel_rule` on panels at u = 2^k/λ, at the
    tangency points u = a, 2 − a (a = 1 − cos β, where A has √ ends), at a + 2^k/λ, and at
    a·(1 + 2^k), 2 − a·(1 + 2^k) (A varies on a u-scale ~ a near the tangency points).
    Inputs are processed in chunks sorted by (λ, β); panels of zero length in a whole chunk
    are dropped (exact: they carry no weight).

    Parameters
    ----------
    elevation : (...) float
        β, radians in [−π/2, π/2].
    sharpness : (...) float
        λ > 0, broadcast against ``elevation``.
    weight : {"one", "cosine"}
        w(v) = 1, or the clamped cosine max(0, b·v).
    order : int
        Gauss–Legendre nodes per panel.

    Returns
    -------
    (...) float
    """
    beta, lam = np.broadcast_arrays(
        np.asarray(elevation, dtype=float), np.asarray(sharpness, dtype=float)
    )
    out = np.empty(beta.shape)
    order_in = np.lexsort((beta.reshape(-1), lam.reshape(-1)))
    flat_b, flat_l = beta.reshape(-1)[order_in], lam.reshape(-1)[order_in]
    flat_o = np.empty(flat_b.shape)
    steps = 2.0 ** np.arange(-4, 19)
    ratios = 1.0 + 2.0 ** np.arange(-4, 22)
    chunk = 2048
    for start in range(0, flat_b.size, chunk):
        b = flat_b[start : start + chunk, None]
        lm = flat_l[start : start + chunk, None]
        sin_b, cos_b = np.sin(b), np.cos(b)
        ua = 2.0 * np.sin(0.5 * b) ** 2  # 1 − cos β, accurate for small β
        ub = 2.0 - ua
        pts = np.concatenate(
            [
                np.zeros_like(b),
                np.ones_like(b),
                2 * np.ones_like(b),
                ua,
                ub,
                steps / lm,
                ua + steps / lm,
                ua * ratios,
                2.0 - ua * ratios,
            ],
            axis=-1,
        )
        pts = np.sort(np.clip(pts, 0.0, 2.0), axis=-1)
        empty = np.all(pts[:, 1:] == pts[:, :-1], axis=0)
        pts = pts[:, np.concatenate([[True], ~empty])]
        u, wu = panel_rule(pts, order)
        cos_t = 1.0 - u
        sin_t = np.sqrt(np.maximum(0.0, u * (2.0 - u)))
        num = -cos_t * sin_b
        den = sin_t * cos_b
        c = np.where(den > 0, num / np.where(den > 0, den, 1.0), np.where(num > 0, 2.0, -2.0))
        phi0 = np.arccos(np.clip(c, -1.0, 1.0))
        if weight == "one":
            arc = 2.0 * phi0
        elif weight == "cosine":
            arc = 2.0 * phi0 * cos_t * sin_b + 2.0 * sin_t * cos_b * np.sin(phi0)
        else:
            raise ValueError(f"weight must be 'one' or 'cosine', got {weight!r}")
        flat_o[start : start + chunk] = np.sum(wu * np.exp(-lm * u) * arc, axis=-1)
    out.reshape(-1)[order_in] = flat_o
    return out
