import numpy as np
import pytest

from prtar.materials import lobes
from prtar.materials import quadrature as q
from prtar.sg import core

GEOM = 1e-12
#: GGX NDF: relative L2 over dω_h of the SG mixture (measured ~4.5 % for 2 lobes, ~1.2 % for 3)
GGX_FIT_REL = {1: 0.25, 2: 0.06, 3: 0.02}


def _random_hemisphere(rng, n, normals):
    v = core.normalize(rng.normal(size=(n, 3)))
    return np.where(np.sum(v * normals, 1, keepdims=True) < 0, -v, v)


def test_warp_is_the_mirror_direction(rng):
    # reference: reflection geometry — p_W and o make equal angles with p_D, coplanar with it
    n = core.normalize(rng.normal(size=(50, 3)))
    o = _random_hemisphere(rng, 50, n)
    axes, sharp = lobes.warp(o, n[:, None, :], np.full((50, 1), 100.0))
    p = axes[:, 0]
    assert np.allclose(np.linalg.norm(p, axis=1), 1.0, atol=GEOM)
    assert np.allclose(np.sum(p * n, 1), np.sum(o * n, 1), atol=1e-12)
    assert np.allclose(np.cross(p + o, n), 0.0, atol=1e-12)
    assert np.allclose(sharp[:, 0], 100.0 / (4 * np.sum(o * n, 1).clip(lobes.GRAZING_COS)))


def test_warp_at_normal_incidence_quarters_the_sharpness():
    # reference: dω_h/dω_i = 1/(4 h·o); at o = n the mirror is n itself
    n = np.array([[0.0, 0.0, 1.0]])
    axes, sharp = lobes.warp(n, n[:, None], np.array([[400.0]]))
    assert np.allclose(axes, n[:, None]) and sharp[0, 0] == pytest.approx(100.0)


def test_blinn_phong_half_vector_lobe_is_exact(rng):
    # reference: D(h) = exp(−n(1 − h·n)) is exactly G(h; n, n, 1) (eq. 19)
    n = core.normalize(rng.normal(size=(10, 3)))
    o = _random_hemisphere(rng, 10, n)
    i = np.stack([_random_hemisphere(rng, 20, n[k]) for k in range(10)])
    rho = lobes.blinn_phong_specular(n, o, i, 37.0)
    h = core.normalize(o[:, None] + i)
    sg = (39.0 / (8 * np.pi)) * np.exp(37.0 * (np.sum(h * n[:, None], -1) - 1))
    assert np.allclose(rho, sg, rtol=1e-12)


@pytest.mark.parametrize("normalization, factor", [("energy", 8), ("thesis", 2)])
def test_lobe_peak_equals_analytic_at_the_mirror(normalization, factor):
    # reference: at i = p_W the half vector is n, so SG value = amplitude = M_o = analytic ρs
    n = np.array([[0.0, 0.0, 1.0]])
    o = core.normalize(np.array([[0.5, 0.2, 0.8]]))
    axes, sharp, amp = lobes.blinn_phong_lobes(n, o, 100.0, normalization)
    rho = lobes.blinn_phong_specular(n, o, axes, 100.0, normalization)
    assert rho[0, 0] == pytest.approx(amp[0, 0], rel=1e-12)
    assert amp[0, 0] == pytest.approx(102 / (factor * np.pi))


def test_cook_torrance_gaussian_matches_sg_near_the_peak():
    # reference: exp(−(θ/m)²) vs exp(2/m² (cos θ − 1)); equal to O(θ⁴/m²)
    m = 0.2
    theta = np.linspace(0, 0.1, 11)
    sg = np.exp(2 / m**2 * (np.cos(theta) - 1))
    assert np.allclose(sg, np.exp(-((theta / m) ** 2)), rtol=2e-3)


def test_cook_torrance_energy_normalisation():
    # reference: closed form ∫ exp(λ(c − 1)) c dω over the hemisphere vs quadrature
    d, w = q.peak_quadrature(np.array([0, 0, 1.0]), 0.05)
    c = d[:, 2]
    lam = 2 / 0.2**2
    val = np.sum(w * np.where(c > 0, np.exp(lam * (c - 1)) * c, 0))
    assert lobes.sg_hemisphere_cosine_moment(lam) == pytest.approx(val, rel=1e-6)


@pytest.mark.parametrize("lobe_count", [1, 2, 3])
@pytest.mark.parametrize("roughness", [0.1, 0.35, 0.7])
def test_ggx_table_fits_the_ndf(lobe_count, roughness):
    # reference: the analytic GGX NDF, integrated by peak quadrature around n
    n = np.array([[0.0, 0.0, 1.0]])
    alpha = roughness**2
    d, w = q.peak_quadrature(n[0], alpha)
    up = d[:, 2] > 0
    d, w = d[up], w[up]
    axes, sharp, amp = lobes.ggx_ndf_lobes(n, roughness, lobe_count)
    fit = q.evaluate_lobes(d[None], axes, sharp, amp[..., None])[0, :, 0]
    exact = lobes.ggx_ndf(d[:, 2], alpha)
    assert np.sum(w * exact * d[:, 2]) == pytest.approx(1.0, rel=1e-4)  # the quadrature itself
    assert np.sum(w * fit * d[:, 2]) == pytest.approx(1.0, rel=2e-3)  # normalisation held
    rel = np.sqrt(np.sum(w * (fit - exact) ** 2) / np.sum(w * exact**2))
    assert rel < GGX_FIT_REL[lobe_count]


def test_ggx_table_is_continuous_in_roughness():
    # a GPU interpolates rows linearly: neighbouring rows must not jump
    rough, s, a = lobes.ggx_table(2)
    assert np.all(np.isfinite(s)) and np.all(s > 0) and np.all(a >= 0)
    r = np.linspace(0.1, 0.99, 400)
    n = np.tile([0.0, 0.0, 1.0], (len(r), 1))
    _, sharp, amp = lobes.ggx_ndf_lobes(n, r, 2)
    peak = amp.sum(1) * np.pi * r**4  # scaled peak value: ~1 for small α, smooth
    assert np.max(np.abs(np.diff(peak))) < 0.02


def test_smith_visibility_against_separable_form():
    # reference: height-correlated Smith equals G2/(4 cos cos) with
    # G2 = 1/(1 + Λ(i) + Λ(o)), Λ(v) = (−1 + √(1 + α² tan²θ))/2  (Heitz 2014, eq. 99)
    alpha, ci, co = 0.3, 0.6, 0.8
    lam = lambda c: (-1 + np.sqrt(1 + alpha**2 * (1 - c * c) / (c * c))) / 2  # noqa: E731
    g2 = 1 / (1 + lam(ci) + lam(co))
    assert lobes.smith_ggx_visibility(ci, co, alpha) == pytest.approx(g2 / (4 * ci * co))


def test_anisotropic_fit_stretches_along_the_tangent():
    # reference: Ward's NDF is wider along t (αx > αy): lobes spread along x only
    axes, sharp, amp, err = lobes.fit_anisotropic_ndf(
        lambda h: lobes.ward_ndf_local(h, 0.3, 0.1), 0.3, 0.1
    )
    assert len(sharp) > 1 and np.allclose(axes[:, 1], 0.0)
    assert err < 0.03
    # evaluate the fit and the NDF at equal gnomonic offsets along t and b
    pts = core.normalize(np.array([[0.2, 0, 1], [0, 0.2, 1], [0.0, 0, 1]]))
    fit = np.exp(sharp * (pts @ axes.T - 1)) @ amp
    exact = lobes.ward_ndf_local(pts, 0.3, 0.1)
    assert np.allclose(fit, exact, atol=0.05)
    assert fit[0] > 10 * fit[1]


def test_lafortune_lobe_is_an_sg_in_incident_directions():
    # reference: (w·i)^n against the SG |w|^n exp(n(ŵ·i − 1)), small angles from ŵ
    n = np.array([[0.0, 0.0, 1.0]])
    o = core.normalize(np.array([[0.4, 0.1, 0.9]]))
    lob = np.array([[-0.9, -0.8, 1.1, 80.0]])
    axes, sharp, amp = lobes.lafortune_lobes(n, o, lob)
    i = core.normalize(axes[0, 0] + np.array([[0, 0, 0], [0.05, 0, 0], [0, 0.08, 0]]))
    exact = lobes.lafortune_specular(n, o, i[None], lob)[0]
    sg = amp[0, 0] * np.exp(sharp[0, 0] * (i @ axes[0, 0] - 1))
    assert np.allclose(sg, exact, rtol=2e-3)
