"""BRDF specular terms as SG lobes (docs/method.md §4, eqs. 4–8, 18–19, 34–39): pure functions.

Every model is written ρs(o, i) = M_o(i) D(h), h = (o + i)/|o + i|. D is represented by SG lobes
in the *half-vector* domain, ``D(h) ≈ Σ_j G(h; p_j, λ_j, μ_j)``; each lobe is then *warped* to
the incident domain (eqs. 34–39):

    p_W = 2 (o·p_D) p_D − o          (the mirror of o about the lobe axis)
    λ_W = λ_D / (4 |p_D·o|)          (the Jacobian dω_h/dω_i = 1/(4 |h·o|) at the axis)
    μ_W = μ_D

and multiplied by M_o evaluated *at the lobe axis*, i = p_W, h = p_D (Fresnel and shadowing
included there), so that ρs(o, i) ≈ Σ_j G(i; p_W,j, λ_W,j, M_o(p_W,j) μ_j).

Local frame: ``t`` tangent, ``b`` bitangent, ``n`` normal; anisotropic models stretch along t
(αx / nu) and b (αy / nv). Where no tangents are given, t = normalize(ẑ × n) (horizontal,
world +Z up), falling back to x̂ × n near the poles: anisotropy then runs around the up axis
like brushed metal turned on a lathe.

Normalisation. The thesis (eq. 18) uses M_o = (n+2)/(2π) for Blinn-Phong with the unnormalised
D(h) = exp(−n(1 − h·n)); its directional albedo is then ≈ 4 at normal incidence for large n
(the factor 4 is the half-vector Jacobian), so ks = 0.3 reflects ~1.2 of the light. prtar's
default ``normalization="energy"`` uses M_o = (n+2)/(8π), whose albedo tends to 1 as n grows
(measured in ``docs/accuracy.md``); ``"thesis"`` keeps eq. 18. Likewise Cook-Torrance:
"thesis" is eq. 7, M_o = F S / (π (n·i)(n·o)) with D = exp(−(θ_h/m)²); "energy" is the
microfacet form M_o = F S / (4 (n·i)(n·o)) with D normalised so that ∫ D (h·n) dω_h = 1.

Cosines in M_o are clamped below at ``GRAZING_COS`` at the lobe axis (a warped axis can fall
below the horizon; the renderer's cosine lobe then attenuates it). Analytic BRDFs are 0 for
n·i ≤ 0 and use max(n·o, GRAZING_COS).
"""

from __future__ import annotations

import functools

import numpy as np
from scipy.optimize import least_squares, minimize, nnls

from prtar.cache import cached_arrays
from prtar.errors import PrtarError

#: Smallest cosine used in M_o denominators (at lobe axes and for the view).
GRAZING_COS = 1e-2
#: Dielectric reflectance at normal incidence (glTF 2.0: F0 = 0.04 for non-metals).
DIELECTRIC_F0 = 0.04
#: GGX roughness range of the SG table; roughness outside is clamped (α = roughness²).
GGX_ROUGHNESS_MIN = 0.1
GGX_ROUGHNESS_MAX = 1.0
#: Rows in the GGX table (uniform in roughness).
GGX_TABLE_SIZE = 46


# ----------------------------------------------------------------------------- geometry
def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-300)


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.sum(a * b, axis=-1)


def check_directions(name: str, v: np.ndarray, ndim: int = 2) -> np.ndarray:
    """``v`` as a float array, or ValueError naming ``name`` if it is not (n, 3) / (n, m, 3).

    Parameters
    ----------
    name : str
        The argument's name, for the message.
    v : array
        Directions.
    ndim : int
        2 for (n, 3), 3 for (n, m, 3).

    Returns
    -------
    (n, 3) or (n, m, 3) float
    """
    v = np.asarray(v, dtype=float)
    if v.ndim != ndim or v.shape[-1] != 3:
        want = "(n, 3)" if ndim == 2 else "(n, m, 3)"
        raise ValueError(f"{name} must be {want}, got {v.shape}")
    return v


def tangent_frame(
    normals: np.ndarray, tangents: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Orthonormal (t, b, n) per point.

    Without tangents t = normalize(ẑ × n), or normalize(x̂ × n) where n is within ~8° of ±ẑ.

    Parameters
    ----------
    normals : (n, 3) float
        Surface normals (normalised here).
    tangents : (n, 3) or (n, 4) float, optional
        Tangents; a fourth column is glTF's handedness w.

    Returns
    -------
    t, b, n : (n, 3) float
        Tangent, bitangent b = w · n × t, and the unit normal.
    """
    n = _unit(np.asarray(normals, dtype=float))
    if tangents is None:
        ref = np.where(np.abs(n[:, 2:3]) < 0.99, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
        t = np.cross(ref, n)
        w = 1.0
    else:
        tg = np.asarray(tangents, dtype=float)
        t = tg[:, :3] - n * _dot(tg[:, :3], n)[:, None]
        w = tg[:, 3:4] if tg.shape[1] == 4 else 1.0
    t = _unit(t)
    return t, w * np.cross(n, t), n


def to_world(local: np.ndarray, t: np.ndarray, b: np.ndarray, n: np.ndarray) -> np.ndarray:
    """Local-frame vectors to world, in each point's frame.

    Parameters
    ----------
    local : (k, 3) or (n, k, 3) float
        Vectors in (t, b, n) coordinates (one set for all points, or one per point).
    t, b, n : (n, 3) float
        Each point's frame (:func:`tangent_frame`).

    Returns
    -------
    (n, k, 3) float
    """
    local = np.asarray(local, dtype=float)
    if local.ndim == 2:
        local = local[None]
    return (
        local[..., 0:1] * t[:, None, :]
        + local[..., 1:2] * b[:, None, :]
        + local[..., 2:3] * n[:, None, :]
    )


def to_local(v: np.ndarray, t: np.ndarray, b: np.ndarray, n: np.ndarray) -> np.ndarray:
    """World vectors to local-frame coordinates in each point's (t, b, n).

    Parameters
    ----------
    v : (n, m, 3) float
        World vectors.
    t, b, n : (n, 3) float
        Each point's frame.

    Returns
    -------
    (n, m, 3) float
    """
    return np.stack([_dot(v, t[:, None]), _dot(v, b[:, None]), _dot(v, n[:, None])], axis=-1)


def warp(
    views: np.ndarray, axes: np.ndarray, sharpness: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Half-vector lobes → incident-direction lobes (eqs. 34–39).

    Parameters
    ----------
    views : (n, 3) float
        Unit o, from the surface towards the eye.
    axes : (n, k, 3) float
        Unit half-vector lobe axes p_D.
    sharpness : (n, k) float
        Their sharpness λ_D.

    Returns
    -------
    axes : (n, k, 3) float
        p_W = 2(o·p_D)p_D − o.
    sharpness : (n, k) float
        λ_W = λ_D / (4 |p_D·o|) (|p_D·o| clamped at GRAZING_COS so λ_W stays finite).
    """
    o = np.asarray(views, dtype=float)[:, None, :]
    cos = _dot(o, axes)
    mirror = 2.0 * cos[..., None] * axes - o
    return _unit(mirror), sharpness / (4.0 * np.maximum(np.abs(cos), GRAZING_COS))


def schlick_fresnel(f0: np.ndarray, cos: np.ndarray) -> np.ndarray:
    """Schlick's Fresnel F = F0 + (1 − F0)(1 − cos)^5.

    Parameters
    ----------
    f0 : float, (c,) or (..., c) float
        Reflectance at normal incidence.
    cos : (...) float
        Cosine of the angle of incidence.

    Returns
    -------
    (..., c) float
    """
    f0 = np.asarray(f0, dtype=float)
    x = (1.0 - np.clip(cos, 0.0, 1.0)) ** 5
    if f0.ndim == 0:
        return f0 + (1.0 - f0) * x
    return f0 + (1.0 - f0) * x[..., None]


def smith_ggx_visibility(cos_i: np.ndarray, cos_o: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    """Height-correlated Smith G2 / (4 (n·i)(n·o)) for GGX (Heitz 2014), cosines clamped ≥ 0.

    V = ½ / ((n·o) √((n·i)²(1−α²) + α²) + (n·i) √((n·o)²(1−α²) + α²))

    Parameters
    ----------
    cos_i, cos_o : (...) float
        n·i and n·o.
    alpha : (...) float
        α = roughness², broadcast against the cosines.

    Returns
    -------
    (...) float
    """
    ci = np.maximum(cos_i, 0.0)
    co = np.maximum(cos_o, GRAZING_COS)
    a2 = np.asarray(alpha, dtype=float) ** 2
    lam_i = co * np.sqrt(ci * ci * (1.0 - a2) + a2)
    lam_o = ci * np.sqrt(co * co * (1.0 - a2) + a2)
    return 0.5 / np.maximum(lam_i + lam_o, 1e-300)


def vcavity_over_cosines(
    cos_h: np.ndarray, cos_i: np.ndarray, cos_o: np.ndarray, o_dot_h: np.ndarray
) -> np.ndarray:
    """Cook-Torrance's V-cavity shadowing S divided by (n·i)(n·o), finite at grazing angles.

    S = min(1, 2(n·h)(n·o)/(o·h), 2(n·h)(n·i)/(o·h)), so S / ((n·i)(n·o)) =
    min(1/((n·i)(n·o)), 2(n·h)/((o·h)(n·i)), 2(n·h)/((o·h)(n·o))).

    Parameters
    ----------
    cos_h, cos_i, cos_o : (...) float
        n·h, n·i and n·o.
    o_dot_h : (...) float
        o·h.

    Returns
    -------
    (...) float
        S / ((n·i)(n·o)).
    """
    ci = np.maximum(cos_i, 1e-6)
    co = np.maximum(cos_o, GRAZING_COS)
    oh = np.maximum(o_dot_h, 1e-6)
    nh = np.maximum(cos_h, 0.0)
    return np.minimum(1.0 / (ci * co), np.minimum(2 * nh / (oh * ci), 2 * nh / (oh * co)))


def _half(views: np.ndarray, incident: np.ndarray) -> np.ndarray:
    return _unit(views[:, None, :] + incident)


# ------------------------------------------------------------------------ Blinn-Phong
def blinn_phong_normalization(exponent: np.ndarray, normalization: str = "energy") -> np.ndarray:
    """M_o for Blinn-Phong: (n+2)/(8π) ("energy") or (n+2)/(2π) ("thesis", eq. 18).

    Parameters
    ----------
    exponent : float or (...) float
        The Blinn-Phong exponent n.
    normalization : {"energy", "thesis"}

    Returns
    -------
    float or (...) float
    """
    exponent = np.asarray(exponent, dtype=float)
    if normalization == "energy":
        return (exponent + 2.0) / (8.0 * np.pi)
    if normalization == "thesis":
        return (exponent + 2.0) / (2.0 * np.pi)
    raise PrtarError(f"normalization must be 'energy' or 'thesis', got {normalization!r}")


def blinn_phong_specular(
    normals: np.ndarray,
    views: np.ndarray,
    incident: np.ndarray,
    exponent: np.ndarray,
    normalization: str = "energy",
) -> np.ndarray:
    """Analytic ρs = M_o exp(−n(1 − h·n)) (eqs. 18–19).

    Parameters
    ----------
    normals, views : (n, 3) float
        Unit normals and unit directions towards the eye.
    incident : (n, m, 3) float
        Unit incident directions per point.
    exponent : float or (n,) float
        The Blinn-Phong exponent.
    normalization : {"energy", "thesis"}

    Returns
    -------
    (n, m) float
    """
    h = _half(views, incident)
    e = np.broadcast_to(np.asarray(exponent, dtype=float), (len(normals),))[:, None]
    d = np.exp(-e * (1.0 - _dot(h, normals[:, None])))
    up = _dot(incident, normals[:, None]) > 0.0
    return np.where(up, blinn_phong_normalization(e, normalization) * d, 0.0)


def blinn_phong_lobes(
    normals: np.ndarray, views: np.ndarray, exponent: np.ndarray, normalization: str = "energy"
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Blinn-Phong as one warped SG: D(h) = G(h; n, n_exp, 1) exactly, M_o constant.

    Parameters
    ----------
    normals, views : (n, 3) float
        Unit normals and unit directions towards the eye.
    exponent : float or (n,) float
        The Blinn-Phong exponent.
    normalization : {"energy", "thesis"}

    Returns
    -------
    axes : (n, 1, 3) float
    sharpness : (n, 1) float
    amplitude : (n, 1) float
    """
    n = np.asarray(normals, dtype=float)
    e = np.broadcast_to(np.asarray(exponent, dtype=float), (len(n),))
    axes, sharp = warp(views, n[:, None, :], e[:, None])
    return axes, sharp, blinn_phong_normalization(e, normalization)[:, None]


# ----------------------------------------------------------------------- Cook-Torrance
def sg_hemisphere_cosine_moment(sharpness: np.ndarray) -> np.ndarray:
    """∫_{h·n>0} exp(λ(h·n − 1)) (h·n) dω_h = 2π (1/λ − (1 − e^(−λ))/λ²), closed form.

    Parameters
    ----------
    sharpness : (...) float
        λ > 0.

    Returns
    -------
    (...) float
    """
    lam = np.asarray(sharpness, dtype=float)
    return 2.0 * np.pi * (1.0 / lam + np.expm1(-lam) / lam**2)


def cook_torrance_ndf_scale(m: np.ndarray, normalization: str = "energy") -> np.ndarray:
    """Constant c in D(h) = c·exp(−(θ_h/m)²) ≈ G(h; n, 2/m², c) and the matching M_o factor.

    Parameters
    ----------
    m : float or (...) float
        Cook-Torrance roughness.
    normalization : {"energy", "thesis"}

    Returns
    -------
    float or (...) float
        c: 1/∫G(h·n)dω_h ("energy"), 1 ("thesis").
    """
    m = np.asarray(m, dtype=float)
    if normalization == "energy":
        return 1.0 / sg_hemisphere_cosine_moment(2.0 / m**2)
    if normalization == "thesis":
        return np.ones_like(m)
    raise PrtarError(f"normalization must be 'energy' or 'thesis', got {normalization!r}")


def cook_torrance_denominator(normalization: str) -> float:
    """The constant in M_o = F S / (c (n·i)(n·o)): 4 ("energy", the microfacet form) or π
    ("thesis", eq. 7). The one definition, for the analytic BRDF, its lobes and the GPU.

    Parameters
    ----------
    normalization : {"energy", "thesis"}

    Returns
    -------
    float
    """
    if normalization == "energy":
        return 4.0
    if normalization == "thesis":
        return float(np.pi)
    raise PrtarError(f"normalization must be 'energy' or 'thesis', got {normalization!r}")


def cook_torrance_specular(
    normals: np.ndarray,
    views: np.ndarray,
    incident: np.ndarray,
    m: float,
    f0: np.ndarray,
    normalization: str = "energy",
) -> np.ndarray:
    """Analytic Cook-Torrance (eqs. 6–7): c·exp(−(θ_h/m)²) F(o·h) S / (d (n·i)(n·o)).

    d = 4 ("energy") or π ("thesis"); F Schlick; S the V-cavity term.

    Parameters
    ----------
    normals, views : (n, 3) float
        Unit normals and unit directions towards the eye.
    incident : (n, m, 3) float
        Unit incident directions per point.
    m : float
        Roughness.
    f0 : (3,) float
        RGB reflectance at normal incidence.
    normalization : {"energy", "thesis"}

    Returns
    -------
    (n, m, 3) float
    """
    n = normals[:, None, :]
    h = _half(views, incident)
    nh = _dot(h, n)
    theta = np.arccos(np.clip(nh, -1.0, 1.0))
    c = cook_torrance_ndf_scale(m, normalization)
    d = c * np.exp(-((theta / m) ** 2))
    ci = _dot(incident, n)
    co = _dot(views, normals)[:, None]
    oh = _dot(h, views[:, None, :])
    s = vcavity_over_cosines(nh, ci, co, oh) / cook_torrance_denominator(normalization)
    out = schlick_fresnel(f0, oh) * (d * s)[..., None]
    return np.where((ci > 0.0)[..., None], out, 0.0)


def cook_torrance_lobes(
    normals: np.ndarray, views: np.ndarray, m: float, f0: np.ndarray, normalization: str = "energy"
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One warped SG: D ≈ G(h; n, 2/m², c), times F S / (d (n·i)(n·o)) at the lobe axis.

    Parameters
    ----------
    normals, views : (n, 3) float
        Unit normals and unit directions towards the eye.
    m : float
        Roughness.
    f0 : (3,) float
        RGB reflectance at normal incidence.
    normalization : {"energy", "thesis"}

    Returns
    -------
    axes : (n, 1, 3) float
    sharpness : (n, 1) float
    amplitude : (n, 1, 3) float
    """
    n = np.asarray(normals, dtype=float)
    o = np.asarray(views, dtype=float)
    sharp_d = np.full((len(n), 1), 2.0 / m**2)
    axes, sharp = warp(o, n[:, None, :], sharp_d)
    mo = _cook_torrance_mo(n[:, None, :], o, n[:, None, :], axes, f0, normalization)
    return axes, sharp, cook_torrance_ndf_scale(m, normalization) * mo


def _cook_torrance_mo(n, o, h, i, f0, normalization):
    """M_o at lobe axes.  n, h, i : (n, k, 3);  o : (n, 3)  →  (n, k, 3)"""
    oh = _dot(h, o[:, None, :])
    s = vcavity_over_cosines(_dot(n, h), _dot(n, i), _dot(n, o[:, None, :]), oh)
    return schlick_fresnel(f0, oh) * (s / cook_torrance_denominator(normalization))[..., None]


# ------------------------------------------------------------------------------- GGX
def ggx_ndf(cos_h: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    """Trowbridge-Reitz / GGX NDF D(h) = α² / (π ((n·h)²(α² − 1) + 1)²), 0 below the horizon.

    Parameters
    ----------
    cos_h : (...) float
        n·h.
    alpha : (...) float
        α = roughness², broadcast against ``cos_h``.

    Returns
    -------
    (...) float
    """
    a2 = np.asarray(alpha, dtype=float) ** 2
    c = np.asarray(cos_h, dtype=float)
    d = a2 / (np.pi * (c * c * (a2 - 1.0) + 1.0) ** 2)
    return np.where(c > 0.0, d, 0.0)


def _ggx_fit_nodes(alpha: float) -> tuple[np.ndarray, np.ndarray]:
    """Quadrature over the h hemisphere in t = 1 − h·n ∈ [0, 1]: nodes t (q,), weights dω (q,).

    Composite Gauss-Legendre on breakpoints geometric in α² (the NDF's width in t).
    """
    a2 = alpha * alpha
    brk = np.unique(np.clip(np.concatenate([[0.0], a2 * 4.0 ** np.arange(-3, 12), [1.0]]), 0, 1))
    x, w = np.polynomial.legendre.leggauss(24)
    lo, hi = brk[:-1, None], brk[1:, None]
    t = (0.5 * (hi - lo) * x + 0.5 * (hi + lo)).ravel()
    wt = (0.5 * (hi - lo) * w).ravel() * 2.0 * np.pi
    return t, wt


def _ggx_fit_one(alpha: float, start: np.ndarray) -> np.ndarray:
    """Fit Σ_j (a_j/(πα²)) exp(−(s_j/α²) t) to D_GGX(1 − t): returns params [log s, log a].

    A weak pull towards ``start`` (the previous row) keeps the table continuous where the
    mixture is redundant (near α = 1 the NDF is the constant 1/π).
    """
    a2 = alpha * alpha
    t, w = _ggx_fit_nodes(alpha)
    target = ggx_ndf(1.0 - t, alpha) * np.pi * a2  # scaled: 1 at the peak for small α
    cos = 1.0 - t
    k = len(start) // 2
    sw = np.sqrt(w / a2)  # weights ∝ dω in units of the lobe's width

    def residuals(p):
        s, a = np.exp(p[:k]), np.exp(p[k:])
        fit = np.exp(-np.outer(t / a2, s)) @ a
        # Squared error over dω, plus the NDF's normalisation ∫ D (h·n) dω_h = 1.
        energy = np.sum(w * (fit - target) * cos) / a2
        return np.concatenate([sw * (fit - target), [10.0 * energy], 1e-3 * (p - start)])

    lower = np.concatenate([np.full(k, np.log(0.05)), np.full(k, -12.0)])
    upper = np.concatenate([np.full(k, np.log(50.0)), np.full(k, 3.0)])
    start = np.clip(start, lower + 1e-9, upper - 1e-9)
    return least_squares(
        residuals, start, bounds=(lower, upper), method="trf", xtol=1e-12, ftol=1e-12
    ).x


@functools.cache
def ggx_table(lobe_count: int = 2) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The GGX NDF as an SG mixture around n, tabulated over roughness (shared CPU/GPU).

    D_GGX(h; α) ≈ Σ_j c_j exp(λ_j (h·n − 1)),  λ_j = s_j / α²,  c_j = a_j / (π α²),
    α = roughness². The scaled parameters s_j, a_j vary slowly with roughness; a lookup
    interpolates them *linearly in roughness* between rows (then applies the α scaling), see
    :func:`ggx_ndf_lobes`. Fitted by least squares over dω_h with the normalisation
    ∫ D (h·n) dω_h = 1 held, row by row from smooth to rough, each row warm-started from the
    last so the table is continuous. Lobes are ordered sharpest first.

    Parameters
    ----------
    lobe_count : int
        k, lobes per row.

    Returns
    -------
    roughness : (N,) float
        The rows' roughness.
    scaled_sharpness : (N, k) float
        s.
    scaled_amplitude : (N, k) float
        a.
    """
    if lobe_count not in (1, 2, 3):
        raise PrtarError(f"GGX lobe count must be 1, 2 or 3, got {lobe_count}")
    rough = np.linspace(GGX_ROUGHNESS_MIN, GGX_ROUGHNESS_MAX, GGX_TABLE_SIZE)
    starts = {
        1: ([4.0], [1.0]),
        2: ([6.0, 1.0], [0.8, 0.1]),
        3: ([8.0, 2.0, 0.4], [0.6, 0.3, 0.03]),
    }
    s0, a0 = starts[lobe_count]

    def fit() -> dict[str, np.ndarray]:
        p = np.log(np.concatenate([s0, a0]))
        s_rows, a_rows = [], []
        for r in rough:
            p = _ggx_fit_one(r * r, p)
            s_rows.append(np.exp(p[:lobe_count]))
            a_rows.append(np.exp(p[lobe_count:]))
        return {"sharpness": np.array(s_rows), "amplitude": np.array(a_rows)}

    # The fit takes seconds; it is kept on disk (prtar.cache), keyed by this module's source.
    table = cached_arrays("ggx", (lobe_count, rough.tolist()), fit, (__name__,))
    return rough, table["sharpness"], table["amplitude"]


def ggx_ndf_lobes(
    normals: np.ndarray, roughness: np.ndarray, lobe_count: int = 2
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """GGX NDF lobes around n by table lookup (the GLSL must do the same).

    r = clamp(roughness, 0.1, 1); x = (r − r_0)/(r_1 − r_0)·(N − 1); row i = floor(x), f = x − i;
    s = mix(s[i], s[i+1], f), a = mix(a[i], a[i+1], f); α = r²; λ = s/α²; c = a/(πα²).

    Parameters
    ----------
    normals : (n, 3) float
        Unit normals, the lobes' axis.
    roughness : float or (n,) float
        GGX roughness r.
    lobe_count : int
        k, lobes per point (a table of :func:`ggx_table`).

    Returns
    -------
    axes : (n, k, 3) float
    sharpness : (n, k) float
    amplitude : (n, k) float
    """
    n = np.asarray(normals, dtype=float)
    rough, s_tab, a_tab = ggx_table(lobe_count)
    r = ggx_roughness(roughness, len(n))  # the table spans the same range
    x = (r - rough[0]) / (rough[-1] - rough[0]) * (len(rough) - 1)
    i = np.minimum(np.floor(x).astype(int), len(rough) - 2)
    f = (x - i)[:, None]
    s = s_tab[i] * (1 - f) + s_tab[i + 1] * f
    a = a_tab[i] * (1 - f) + a_tab[i + 1] * f
    alpha2 = (r * r)[:, None] ** 2
    axes = np.broadcast_to(n[:, None, :], (len(n), lobe_count, 3))
    return axes, s / alpha2, a / (np.pi * alpha2)


def ggx_roughness(roughness, count: int) -> np.ndarray:
    """Per-point GGX roughness clamped to the table's range ``[GGX_ROUGHNESS_MIN,
    GGX_ROUGHNESS_MAX]``.

    Parameters
    ----------
    roughness : float or (count,) float
    count : int
        Number of points.

    Returns
    -------
    (count,) float
    """
    r = np.broadcast_to(np.asarray(roughness, dtype=float), (count,))
    return np.clip(r, GGX_ROUGHNESS_MIN, GGX_ROUGHNESS_MAX)


def _f0_per_point(f0) -> np.ndarray:
    """f0 (3,) or (n, 3) shaped to broadcast against (n, k, 3)."""
    f0 = np.asarray(f0, dtype=float)
    return f0[:, None, :] if f0.ndim == 2 else f0


def ggx_specular(
    normals: np.ndarray, views: np.ndarray, incident: np.ndarray, roughness, f0
) -> np.ndarray:
    """Analytic GGX microfacet BRDF D F V (glTF 2.0 metallic-roughness specular).

    Parameters
    ----------
    normals, views : (n, 3) float
        Unit normals and unit directions towards the eye.
    incident : (n, m, 3) float
        Unit incident directions per point.
    roughness : float or (n,) float
        r (α = r²), clamped to the table's range like the lobes.
    f0 : (3,) or (n, 3) float
        RGB reflectance at normal incidence.

    Returns
    -------
    (n, m, 3) float
    """
    nrm = normals[:, None, :]
    r = ggx_roughness(roughness, len(normals))
    alpha = (r * r)[:, None]
    h = _half(views, incident)
    ci = _dot(incident, nrm)
    co = _dot(views, normals)[:, None]
    oh = _dot(h, views[:, None, :])
    f0 = _f0_per_point(f0)
    dv = ggx_ndf(_dot(h, nrm), alpha) * smith_ggx_visibility(ci, co, alpha)
    out = schlick_fresnel(f0, oh) * dv[..., None]
    return np.where((ci > 0.0)[..., None], out, 0.0)


def ggx_lobes(
    normals: np.ndarray, views: np.ndarray, roughness, f0, lobe_count: int = 2
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Warped GGX lobes with F(o·n) and the Smith visibility at each lobe axis.

    Parameters
    ----------
    normals, views : (n, 3) float
        Unit normals and unit directions towards the eye.
    roughness : float or (n,) float
        GGX roughness r.
    f0 : (3,) or (n, 3) float
        RGB reflectance at normal incidence.
    lobe_count : int
        k, lobes per point.

    Returns
    -------
    axes : (n, k, 3) float
    sharpness : (n, k) float
    amplitude : (n, k, 3) float
    """
    n = np.asarray(normals, dtype=float)
    o = np.asarray(views, dtype=float)
    axes_d, sharp_d, amp_d = ggx_ndf_lobes(n, roughness, lobe_count)
    axes, sharp = warp(o, axes_d, sharp_d)
    r = ggx_roughness(roughness, len(n))
    co = _dot(o, n)[:, None]
    vis = smith_ggx_visibility(_dot(axes, n[:, None, :]), co, (r * r)[:, None])
    f0 = _f0_per_point(f0)
    fres = schlick_fresnel(f0, np.broadcast_to(co, vis.shape))
    return axes, sharp, fres * (amp_d * vis)[..., None]


# ------------------------------------------------------------------ anisotropic models
def ward_ndf_local(local_h: np.ndarray, alpha_x: float, alpha_y: float) -> np.ndarray:
    """Ward's exp(−tan²θ_h (cos²φ/αx² + sin²φ/αy²)).

    Parameters
    ----------
    local_h : (..., 3) float
        Unit half vectors in (t, b, n) coordinates.
    alpha_x, alpha_y : float
        Roughness along t and b.

    Returns
    -------
    (...) float
    """
    hz = np.maximum(local_h[..., 2], 1e-12)
    e = ((local_h[..., 0] / alpha_x) ** 2 + (local_h[..., 1] / alpha_y) ** 2) / hz**2
    return np.where(local_h[..., 2] > 0, np.exp(-e), 0.0)


def ashikhmin_shirley_ndf_local(local_h: np.ndarray, nu: float, nv: float) -> np.ndarray:
    """Ashikhmin-Shirley's (n·h)^((nu cos²φ + nv sin²φ)).

    Parameters
    ----------
    local_h : (..., 3) float
        Unit half vectors in (t, b, n) coordinates.
    nu, nv : float
        Exponents along t and b.

    Returns
    -------
    (...) float
    """
    hx, hy, hz = local_h[..., 0], local_h[..., 1], np.clip(local_h[..., 2], 1e-12, 1.0)
    s2 = np.maximum(hx * hx + hy * hy, 1e-300)
    e = (nu * hx * hx + nv * hy * hy) / s2
    return np.where(local_h[..., 2] > 0, np.exp(e * np.log(hz)), 0.0)


def fit_anisotropic_ndf(
    ndf, width_x: float, width_y: float, max_pairs: int = 4
) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Fit isotropic SGs, placed along the wider tangent axis, to an anisotropic NDF.

    The 2M + 1 lobes sit at gnomonic offsets j·δ (j = −M … M) along the wider axis, all with
    one sharpness λ; M = min(max_pairs, ⌈1.5 (ratio − 1)⌉). (δ, λ) are found by Nelder-Mead,
    the amplitudes (equal for ±j) by non-negative least squares for each (δ, λ) — variable
    projection — on a gnomonic grid of ±5 widths weighted by dω_h (trapezoid).

    Parameters
    ----------
    ndf : callable
        ``ndf(local_h (..., 3)) -> (...)``, peaked at +z with Gaussian-like widths.
    width_x, width_y : float
        Its angular widths along t and b, radians, for the grid and the start.
    max_pairs : int
        The most lobe pairs ±j.

    Returns
    -------
    axes : (k, 3) float
        Local-frame lobe axes.
    sharpness : (k,) float
    amplitude : (k,) float
    error : float
        Relative L2 error of the fit over dω_h.
    """
    swap = width_y > width_x
    wide, narrow = (width_y, width_x) if swap else (width_x, width_y)
    pairs = int(min(max_pairs, max(0, np.ceil((wide / narrow - 1.0) * 1.5 - 1e-9))))
    gx = np.linspace(-1, 1, 61) * min(5 * wide, 3.0)
    gy = np.linspace(-1, 1, 41) * min(5 * narrow, 3.0)
    x, y = np.meshgrid(gx, gy, indexing="ij")
    dw = (gx[1] - gx[0]) * (gy[1] - gy[0]) / (1 + x * x + y * y) ** 1.5
    pts = _unit(np.stack([x, y, np.ones_like(x)], -1)).reshape(-1, 3)  # wide axis = x here
    target = ndf(pts[:, [1, 0, 2]] if swap else pts)
    sw = np.sqrt(dw.ravel())
    j = np.arange(-pairs, pairs + 1)
    pair_of = np.abs(j)  # lobes ±j share an amplitude

    def layout(p):
        offs = j * np.exp(p[0])
        axes = _unit(np.stack([offs, np.zeros_like(offs), np.ones_like(offs)], -1))
        return axes, np.full(len(j), np.exp(p[1]))

    def solve(p):
        axes, sh = layout(p)
        basis = np.exp((pts @ axes.T - 1.0) * sh)  # (q, k)
        paired = np.stack([basis[:, pair_of == m].sum(1) for m in range(pairs + 1)], 1)
        amp, res = nnls(sw[:, None] * paired, sw * target)
        return amp[pair_of], res

    spacing = max(wide - narrow, 1e-3 * narrow) / max(pairs, 1)
    p0 = np.log([spacing, 2.0 / narrow**2])
    if pairs:
        p = minimize(
            lambda q: solve(q)[1], p0, method="Nelder-Mead", options={"xatol": 1e-4, "fatol": 1e-10}
        ).x
    else:
        p = minimize(
            lambda q: solve(np.array([p0[0], q[0]]))[1],
            p0[1:],
            method="Nelder-Mead",
            options={"xatol": 1e-4, "fatol": 1e-10},
        ).x
        p = np.array([p0[0], p[0]])
    axes, sh = layout(p)
    amp, res = solve(p)
    if swap:
        axes = axes[:, [1, 0, 2]]
    err = res / np.linalg.norm(sw * target)
    return axes, sh, amp, float(err)


def ward_mo(alpha_x: float, alpha_y: float, ci: np.ndarray, co: np.ndarray) -> np.ndarray:
    """Ward's M_o = 1 / (4π αx αy √((n·i)(n·o))).

    Parameters
    ----------
    alpha_x, alpha_y : float
        Roughness along t and b.
    ci, co : (...) float
        n·i and n·o, already clamped above 0.

    Returns
    -------
    (...) float
    """
    return 1.0 / (4 * np.pi * alpha_x * alpha_y * np.sqrt(ci * co))


def ashikhmin_shirley_mo(nu: float, nv: float, hi, ci, co) -> np.ndarray:
    """Ashikhmin-Shirley's M_o without Fresnel: √((nu+1)(nv+1)) / (8π (h·i) max(n·i, n·o)).

    Parameters
    ----------
    nu, nv : float
        Exponents along t and b.
    hi, ci, co : (...) float
        h·i, n·i and n·o, already clamped above 0.

    Returns
    -------
    (...) float
    """
    return np.sqrt((nu + 1) * (nv + 1)) / (8 * np.pi * hi * np.maximum(ci, co))


def ward_specular(normals, views, incident, alpha_x, alpha_y, tangents=None) -> np.ndarray:
    """Analytic Ward: exp(−tan²θ_h(cos²φ/αx² + sin²φ/αy²)) / (4π αx αy √((n·i)(n·o))).

    Parameters
    ----------
    normals, views : (n, 3) float
        Unit normals and unit directions towards the eye.
    incident : (n, m, 3) float
        Unit incident directions per point.
    alpha_x, alpha_y : float
        Roughness along t and b.
    tangents : (n, 3) or (n, 4) float, optional
        As for :func:`tangent_frame`.

    Returns
    -------
    (n, m) float
    """
    t, b, n = tangent_frame(normals, tangents)
    h = to_local(_half(views, incident), t, b, n)
    ci = _dot(incident, n[:, None])
    co = np.maximum(_dot(views, n), GRAZING_COS)[:, None]
    mo = ward_mo(alpha_x, alpha_y, np.maximum(ci, 1e-12), co)
    return np.where(ci > 0.0, mo * ward_ndf_local(h, alpha_x, alpha_y), 0.0)


def ashikhmin_shirley_specular(normals, views, incident, nu, nv, f0, tangents=None) -> np.ndarray:
    """Analytic Ashikhmin-Shirley specular term (2000):

    √((nu+1)(nv+1)) / (8π) · (n·h)^(nu cos²φ + nv sin²φ) / ((h·i) max(n·i, n·o)) · F(h·i)

    Parameters
    ----------
    normals, views : (n, 3) float
        Unit normals and unit directions towards the eye.
    incident : (n, m, 3) float
        Unit incident directions per point.
    nu, nv : float
        Exponents along t and b.
    f0 : (3,) float
        RGB reflectance at normal incidence.
    tangents : (n, 3) or (n, 4) float, optional
        As for :func:`tangent_frame`.

    Returns
    -------
    (n, m, 3) float
    """
    t, b, n = tangent_frame(normals, tangents)
    hw = _half(views, incident)
    h = to_local(hw, t, b, n)
    ci = _dot(incident, n[:, None])
    co = np.maximum(_dot(views, n), GRAZING_COS)[:, None]
    hi = np.maximum(_dot(hw, incident), 1e-6)
    mo = ashikhmin_shirley_mo(nu, nv, hi, ci, co)
    out = schlick_fresnel(f0, hi) * (mo * ashikhmin_shirley_ndf_local(h, nu, nv))[..., None]
    return np.where((ci > 0.0)[..., None], out, 0.0)


def anisotropic_lobes(
    model: str,
    local_lobes: tuple[np.ndarray, np.ndarray, np.ndarray],
    normals: np.ndarray,
    views: np.ndarray,
    params: dict,
    tangents=None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Warp fitted local lobes (from :func:`fit_anisotropic_ndf`) and apply M_o at each axis.

    Parameters
    ----------
    model : {"ward", "ashikhmin-shirley"}
        The BRDF.
    local_lobes : (axes (k, 3), sharpness (k,), amplitude (k,))
        :func:`fit_anisotropic_ndf`'s lobes, in the local frame.
    normals, views : (n, 3) float
        Unit normals and unit directions towards the eye.
    params : dict
        ``alpha_x``, ``alpha_y`` (Ward) or ``nu``, ``nv``, ``f0`` (Ashikhmin-Shirley).
    tangents : (n, 3) or (n, 4) float, optional
        As for :func:`tangent_frame`.

    Returns
    -------
    axes : (n, k, 3) float
    sharpness : (n, k) float
    amplitude : (n, k, 3) float
    """
    t, b, n = tangent_frame(normals, tangents)
    o = np.asarray(views, dtype=float)
    axes_local, sharp_local, amp_local = local_lobes
    axes_d = to_world(axes_local, t, b, n)
    k = len(sharp_local)
    axes, sharp = warp(o, axes_d, np.broadcast_to(sharp_local, (len(n), k)))
    ci = np.maximum(_dot(axes, n[:, None]), GRAZING_COS)
    co = np.maximum(_dot(o, n), GRAZING_COS)[:, None]
    if model == "ward":
        ax, ay = params["alpha_x"], params["alpha_y"]
        mo = ward_mo(ax, ay, ci, co)[..., None] * np.ones(3)
    elif model == "ashikhmin-shirley":
        nu, nv = params["nu"], params["nv"]
        hi = np.maximum(_dot(axes_d, o[:, None, :]), GRAZING_COS)
        mo = schlick_fresnel(params["f0"], hi) * ashikhmin_shirley_mo(nu, nv, hi, ci, co)[..., None]
    else:
        raise PrtarError(f"unknown anisotropic model {model!r}")
    return axes, np.array(sharp), amp_local[None, :, None] * mo


# --------------------------------------------------------------------------- Lafortune
def lafortune_specular(normals, views, incident, lobes, tangents=None) -> np.ndarray:
    """Analytic Lafortune: Σ_j max(0, Cx o_x i_x + Cy o_y i_y + Cz o_z i_z)^n_j (local frame).

    Parameters
    ----------
    normals, views : (n, 3) float
        Unit normals and unit directions towards the eye.
    incident : (n, m, 3) float
        Unit incident directions per point.
    lobes : (L, 4) float
        Rows (Cx, Cy, Cz, n).
    tangents : (n, 3) or (n, 4) float, optional
        As for :func:`tangent_frame`.

    Returns
    -------
    (n, m) float
    """
    t, b, n = tangent_frame(normals, tangents)
    lo = to_local(np.asarray(views, float)[:, None, :], t, b, n)  # (n, 1, 3)
    li = to_local(incident, t, b, n)  # (n, m, 3)
    out = 0.0
    for cx, cy, cz, e in np.asarray(lobes, dtype=float):
        s = (
            cx * lo[..., 0] * li[..., 0]
            + cy * lo[..., 1] * li[..., 1]
            + cz * lo[..., 2] * li[..., 2]
        )
        out = out + np.maximum(s, 0.0) ** e
    return np.where(li[..., 2] > 0.0, out, 0.0)


def lafortune_lobes(
    normals, views, lobes, tangents=None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each Lafortune cosine lobe as one SG directly in the incident domain (no warp needed).

    With w = Cx o_x t + Cy o_y b + Cz o_z n, the lobe is (w·i)^n = |w|^n (ŵ·i)^n ≈
    G(i; ŵ, n, |w|^n) (cosⁿ ≈ exp(n(cos − 1)), exact in the small-angle limit).
    Parameters
    ----------
    normals, views : (n, 3) float
        Unit normals and unit directions towards the eye.
    lobes : (L, 4) float
        Rows (Cx, Cy, Cz, n).
    tangents : (n, 3) or (n, 4) float, optional
        As for :func:`tangent_frame`.

    Returns
    -------
    axes : (n, L, 3) float
    sharpness : (n, L) float
    amplitude : (n, L) float
    """
    t, b, n = tangent_frame(normals, tangents)
    lo = to_local(np.asarray(views, float)[:, None, :], t, b, n)[:, 0, :]  # (n, 3)
    lob = np.asarray(lobes, dtype=float)
    coeff = lo[:, None, :] * lob[None, :, :3]  # (n, L, 3) local w
    w = to_world(coeff, t, b, n)
    norm = np.linalg.norm(w, axis=-1)
    axes = w / np.maximum(norm, 1e-300)[..., None]
    e = np.broadcast_to(lob[:, 3], norm.shape)
    return axes, np.maximum(e, 1e-3).copy(), norm**e
