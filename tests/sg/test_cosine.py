"""prtar.sg.cosine: SG × clamped-cosine irradiance (exact, table, Hill's fit, cosine SG)."""

import numpy as np
import pytest

from prtar.sg import cosine as cos
from prtar.sg import quadrature as q
from prtar.sg import table as tbl

#: Exact 1-D integral vs the 2-D lobe quadrature (both ≲ 1e-9).
EXACT_RTOL = 1e-8
#: Table promise: max abs error of E/∫G.
TABLE_ABS = 1e-3
#: Table: max relative error of the irradiance while the light's axis is above the plane.
TABLE_REL_ABOVE = 1e-2


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def quad_irradiance(normal, axis, sharpness):
    """reference: lobe_quadrature clipped to {v·n ≥ 0}, integrand e^(λ(v·p−1)) (n·v)."""
    dirs, w = q.lobe_quadrature(axis, sharpness, halfspace=normal)
    return w @ (np.exp(sharpness * (dirs @ axis - 1)) * (dirs @ normal))


@pytest.mark.parametrize("sharpness", [0.1, 1.0, 8.0, 200.0, 1e4, 1e5])
def test_exact_matches_lobe_quadrature(rng, sharpness):
    normals = unit(rng.normal(size=(4, 3)))
    axis = unit(rng.normal(size=3))
    got = cos.irradiance_exact(normals, axis[None], np.array([sharpness]), np.array([1.0]))
    ref = [quad_irradiance(n, axis, sharpness) for n in normals]
    assert np.allclose(got, ref, rtol=EXACT_RTOL, atol=1e-300)


def test_exact_brute_force_fibonacci():
    # reference: 300k Fibonacci points of G · max(0, n·v) (broad lobes only)
    dirs, w = q.fibonacci_sphere(300_000)
    n = np.array([0.0, 0.0, 1.0])
    for lam, beta in ((0.3, -0.4), (2.0, 0.2), (4.0, 1.2)):
        p = np.array([np.cos(beta), 0.0, np.sin(beta)])
        ref = w @ (np.exp(lam * (dirs @ p - 1)) * np.maximum(dirs @ n, 0))
        got = cos.irradiance_exact(n[None], p[None], np.array([lam]), np.array([1.0]))[0]
        assert got == pytest.approx(ref, rel=2e-4)


@pytest.mark.parametrize("sharpness", [0.1, 1.0, 30.0, 1e5])
def test_normal_incidence_closed_form(sharpness):
    # reference: 2π ∫_0^1 t e^(λ(t − 1)) dt = 2π/λ (1 − (1 − e^(−λ))/λ)
    lam = sharpness
    ref = 2 * np.pi / lam * (1 - -np.expm1(-lam) / lam)
    got = cos.irradiance_exact(np.array([[0, 0, 1.0]]), np.array([[0, 0, 1.0]]), [lam], [1.0])
    assert got[0] == pytest.approx(ref, rel=1e-9)


@pytest.fixture(scope="module")
def table():
    return cos.default_table()


def test_table_error(table, rng):
    # reference: cosine_fraction_exact at random cell centres (where bilinear error peaks)
    n_beta, n_lambda = table.values.shape
    assert (n_beta, n_lambda) == cos.COSINE_TABLE_SHAPE
    mid_beta = tbl.node_angles(
        2 * n_beta - 1, table.theta_range, table.warp_width, table.warp_linear
    )[1::2]
    log_s = np.log(table.sharpness_nodes())
    mid_lam = np.exp(0.5 * (log_s[1:] + log_s[:-1]))
    i = rng.integers(0, n_beta - 1, 3000)
    j = rng.integers(0, n_lambda - 1, 3000)
    exact = cos.cosine_fraction_exact(mid_beta[i], mid_lam[j])
    got = table.lookup(mid_beta[i], mid_lam[j])
    assert np.max(np.abs(got - exact)) <= TABLE_ABS
    above = mid_beta[i] >= 0
    assert np.max(np.abs(got[above] / exact[above] - 1)) <= TABLE_REL_ABOVE


def test_accurate_beats_single_cosine_sg(rng):
    # Sharp lights (λ ∈ [10, 1e4]) above the plane; reference: irradiance_exact.
    m = 300
    normals = unit(rng.normal(size=(m, 3)))
    axes = unit(rng.normal(size=(m, 3)))
    axes *= np.sign(np.sum(axes * normals, axis=1))[:, None]  # axis above the plane
    lam = np.exp(rng.uniform(np.log(10), np.log(1e4), m))
    exact = np.array(
        [
            cos.irradiance_exact(n[None], a[None], [s], [1.0])[0]
            for n, a, s in zip(normals, axes, lam, strict=True)
        ]
    )
    table_rel, sg_rel = [], []
    for n, a, s, e in zip(normals, axes, lam, exact, strict=True):
        args = (n[None], a[None], np.array([s]), np.array([1.0]))
        table_rel.append(cos.irradiance(*args)[0] / e - 1)
        sg_rel.append(cos.irradiance_cosine_sg(*args)[0] / e - 1)
    table_rms = np.sqrt(np.mean(np.square(table_rel)))
    sg_rms = np.sqrt(np.mean(np.square(sg_rel)))
    assert table_rms < 0.01 * sg_rms
    assert np.max(np.abs(table_rel)) <= TABLE_REL_ABOVE


def test_single_cosine_sg_overshoots_sharp_light_at_normal_incidence():
    # docs/method.md §8: ~17 % at normal incidence. reference: for parallel axes the SG inner
    # product is 1.170 · 2π/(λ + 2.133) (1 − e^(−2(λ + 2.133))), the exact
    # E = 2π/λ (1 − (1 − e^(−λ))/λ)
    lam = 1e4
    n = np.array([[0.0, 0.0, 1.0]])
    ratio = (
        cos.irradiance_cosine_sg(n, n, [lam], [1.0])[0]
        / cos.irradiance_exact(n, n, [lam], [1.0])[0]
    )
    ref = 1.170 * lam / (lam + 2.133) / (1 - 1 / lam)
    assert ratio == pytest.approx(ref, rel=1e-6)
    assert ratio == pytest.approx(1.17, abs=0.001)


def test_hill_fit_limits():
    # Hill's normalised irradiance at normal incidence: scale + bias, which equals the exact
    # 1 − (1 − e^(−λ))/λ up to O(e^(−2λ)); reference: the closed form
    for lam in (5.0, 50.0, 1e4):
        n = np.array([[0.0, 0.0, 1.0]])
        exact = cos.irradiance_exact(n, n, [lam], [1.0])[0]
        assert cos.irradiance_hill(n, n, [lam], [1.0])[0] == pytest.approx(exact, rel=1e-4)
    # far below the plane it clamps to the (tiny) bias, never negative for sharp lobes
    assert cos.hill_fraction(-1.0, 100.0) >= -1e-12


def test_shapes_rgb_and_linearity(rng):
    normals = unit(rng.normal(size=(7, 3)))
    axes = unit(rng.normal(size=(4, 3)))
    lam = np.array([0.5, 5.0, 50.0, 5e3])
    amp_rgb = rng.uniform(0, 2, (4, 3))
    per = cos.irradiance_per_lobe(normals, axes, lam, amp_rgb)
    assert per.shape == (7, 4, 3)
    total = cos.irradiance(normals, axes, lam, amp_rgb)
    assert total.shape == (7, 3) and np.allclose(total, per.sum(axis=1))
    mono = cos.irradiance(normals, axes, lam, amp_rgb[:, 1])
    assert mono.shape == (7,) and np.allclose(mono, total[:, 1])
    for f in (cos.irradiance_exact, cos.irradiance_hill, cos.irradiance_cosine_sg):
        out = f(normals, axes, lam, amp_rgb)
        assert out.shape == (7, 3)
        assert np.allclose(f(normals, axes, lam, 2 * amp_rgb), 2 * out)
    assert np.all(per >= 0)


def test_bad_input_names_shapes():
    n = np.zeros((2, 3))
    with pytest.raises(ValueError, match=r"normals must be \(m, 3\), got \(3,\)"):
        cos.irradiance(np.zeros(3), n, [1.0, 1.0], [1.0, 1.0])
    with pytest.raises(ValueError, match=r"sharpness must be \(2,\)"):
        cos.irradiance(n, n, [1.0], [1.0, 1.0])
    with pytest.raises(ValueError, match="amplitude"):
        cos.irradiance(n, n, [1.0, 1.0], [1.0])
    with pytest.raises(ValueError, match="sharpness must be > 0"):
        cos.cosine_fraction_exact(0.0, 0.0)


def test_lobes_wider_than_the_table_use_the_series():
    # reference: exact 1-D integral (irradiance_exact) and, for λ → 0, the constant light's π
    from prtar.sg import cosine

    normals = np.array([[0.0, 0.0, 1.0]] * 3)
    axes = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 0.6, -0.8]])
    for lam in (1e-7, 1e-3, 0.05, 0.099):
        sharpness = np.full(3, lam)
        got = np.diag(cosine.irradiance_per_lobe(normals, axes, sharpness, np.ones(3)))
        want = [
            cosine.irradiance_exact(n[None], a[None], [lam], [1.0])[0]
            for n, a in zip(normals, axes, strict=True)
        ]
        assert np.allclose(got, want, rtol=2e-4)
    constant = cosine.irradiance(normals[:1], axes[:1], np.array([1e-9]), np.array([1.0]))
    assert constant[0] == pytest.approx(np.pi, rel=1e-6)
