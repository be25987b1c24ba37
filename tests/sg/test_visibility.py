"""prtar.sg.visibility: exact f_h, its table, the SG ⊗ SSDF product, the thesis's fit."""

import numpy as np
import pytest
from scipy import integrate, special

from prtar.sg import quadrature as q
from prtar.sg import table as tbl
from prtar.sg import visibility as vis
from prtar.sg.core import integral

#: f_h against independent numerical integration (both ≲ 1e-9 accurate).
FH_RTOL = 2e-8
#: The table's promise (issue 2): max abs error of the visible fraction.
TABLE_ABS = 1e-3
#: float32 storage of values in [0, 1].
FLOAT32_ABS = 1e-7

SHARPNESS = [0.1, 0.7, 5.0, 60.0, 1e3, 1e4, 1e5]


def sphere(lam):
    return 2 * np.pi / lam * -np.expm1(-2 * lam)


def bessel_fh(theta_d: float, sharpness: float) -> float:
    """reference: coordinates around the half-space normal b (elevation α, azimuth ψ);
    ∫_0^{2π} e^(x cos ψ) dψ = 2π I0(x) gives
    f_h = 2π ∫_0^{π/2} cos α e^(λ(cos(α − θd) − 1)) i0e(λ cos α cos θd) dα (adaptive quad)."""

    def f(a):
        return (
            2
            * np.pi
            * np.cos(a)
            * np.exp(sharpness * (np.cos(a - theta_d) - 1))
            * special.i0e(sharpness * np.cos(a) * np.cos(theta_d))
        )

    pts = [theta_d] if 0 < theta_d < np.pi / 2 else None
    return integrate.quad(f, 0, np.pi / 2, points=pts, epsabs=0, epsrel=1e-12, limit=500)[0]


@pytest.mark.parametrize("sharpness", [0.1, 2.0, 40.0, 3e3])
@pytest.mark.parametrize("theta_d", [-1.4, -0.05, 0.0, 0.02, 0.9, np.pi / 2])
def test_fh_exact_matches_bessel_form(theta_d, sharpness):
    ref = bessel_fh(theta_d, sharpness)
    assert vis.fh_exact(theta_d, sharpness) == pytest.approx(ref, rel=FH_RTOL, abs=1e-300)


def test_fh_exact_matches_2d_quadrature(rng):
    # reference: lobe_quadrature clipped to the half-space, SG evaluated pointwise
    for sharpness in (0.3, 30.0, 3e4):
        p, b = rng.normal(size=(2, 3))
        p /= np.linalg.norm(p)
        b /= np.linalg.norm(b)
        dirs, w = q.lobe_quadrature(p, sharpness, halfspace=b)
        ref = w @ np.exp(sharpness * (dirs @ p - 1))
        got = vis.fh_exact(np.arcsin(p @ b), sharpness)
        assert got == pytest.approx(ref, rel=1e-9)


def test_fh_exact_brute_force_fibonacci():
    # reference: 400k Fibonacci points with the indicator v·b ≥ 0 (crude, ~1e-4)
    dirs, w = q.fibonacci_sphere(400_000)
    b = np.array([0.0, 0.0, 1.0])
    for theta_d in (-0.6, 0.0, 0.4):
        p = np.array([np.cos(theta_d), 0.0, np.sin(theta_d)])  # p·b = sin θd
        for lam in (0.5, 4.0):
            ref = w @ (np.exp(lam * (dirs @ p - 1)) * (dirs @ b >= 0))
            assert vis.fh_exact(theta_d, lam) == pytest.approx(ref, rel=3e-4)


@pytest.mark.parametrize("sharpness", SHARPNESS)
def test_fh_identities(sharpness):
    lam = sharpness
    # reference: closed forms (module docstring; docs/method.md §3 with the sign of eq. 31 fixed)
    hemi = 2 * np.pi / lam * -np.expm1(-lam)
    assert vis.fh_exact(np.pi / 2, lam) == pytest.approx(hemi, rel=1e-9)
    assert vis.fh_exact(np.pi, lam) == pytest.approx(sphere(lam), rel=1e-12)
    assert vis.fh_exact(-np.pi, lam) == pytest.approx(0.0, abs=1e-300)
    # a hemisphere and its complement make the sphere
    t = np.linspace(0, np.pi / 2, 9)
    total = vis.fh_exact(t, lam) + vis.fh_exact(-t, lam)
    assert np.allclose(total, sphere(lam), rtol=1e-9)
    # continuous at ±π/2 where the cap extension takes over
    for edge in (np.pi / 2, -np.pi / 2):
        inside, outside = vis.fh_exact([edge * (1 - 1e-9), edge * (1 + 1e-9)], lam)
        assert outside == pytest.approx(inside, rel=1e-6, abs=1e-300)


def test_fh_monotone_and_bounded():
    theta = np.linspace(-np.pi, np.pi, 721)[:, None]
    lam = np.array(SHARPNESS)[None]
    frac = vis.visible_fraction_exact(theta, lam)
    assert np.all(np.diff(frac, axis=0) >= -1e-9)  # quadrature noise on the plateaus
    assert np.all((frac >= 0) & (frac <= 1))
    # sharp lobes: half visible when the boundary passes through the axis
    assert vis.visible_fraction_exact(0.0, 1e5) == pytest.approx(0.5, abs=2e-3)


def test_fh_no_overflow_and_bad_input():
    out = vis.fh_exact(np.linspace(-np.pi, np.pi, 11), 1e5)
    assert np.all(np.isfinite(out)) and np.all(out >= 0)
    with pytest.raises(ValueError, match="sharpness"):
        vis.fh_exact(0.0, -1.0)


@pytest.fixture(scope="module")
def table():
    return vis.default_table()


def test_table_layout(table):
    n_theta, n_lambda = table.values.shape
    assert (n_theta, n_lambda) == vis.FH_TABLE_SHAPE
    assert table.values.dtype == np.float32
    assert table.theta_range == (-np.pi, np.pi)
    assert table.log_sharpness_range == pytest.approx((np.log(0.1), np.log(1e5)))
    theta = table.theta_nodes()
    assert theta[0] == -np.pi and theta[-1] == np.pi and np.all(np.diff(theta) > 0)
    # θd = 0 and ±π/2 (the cap model's kink) are nodes
    for knot in (0.0, np.pi / 2, -np.pi / 2):
        assert np.min(np.abs(theta - knot)) < 1e-9
    # values are the exact fraction at the nodes
    rows = np.array([0, n_theta // 3, n_theta // 2, n_theta - 1])
    cols = np.array([0, n_lambda // 2, n_lambda - 1])
    exact = vis.visible_fraction_exact(theta[rows][:, None], table.sharpness_nodes()[cols][None])
    assert np.allclose(table.values[np.ix_(rows, cols)], exact, atol=FLOAT32_ABS)
    assert np.allclose(
        table.lookup(theta[rows][:, None], table.sharpness_nodes()[cols][None]),
        exact,
        atol=FLOAT32_ABS,
    )


def test_table_error_at_cell_centres(table, rng):
    # Bilinear error peaks near cell centres; check a random third of them.
    # reference: visible_fraction_exact (validated above against independent quadrature)
    n_theta, n_lambda = table.values.shape
    mid_theta = tbl.node_angles(
        2 * n_theta - 1, table.theta_range, table.warp_width, table.warp_linear
    )[1::2]
    log_s = np.log(table.sharpness_nodes())
    mid_lam = np.exp(0.5 * (log_s[1:] + log_s[:-1]))
    i = rng.integers(0, n_theta - 1, 4000)
    j = rng.integers(0, n_lambda - 1, 4000)
    err = np.abs(
        table.lookup(mid_theta[i], mid_lam[j])
        - vis.visible_fraction_exact(mid_theta[i], mid_lam[j])
    )
    assert err.max() <= TABLE_ABS


def test_table_clamps_outside_range(table):
    assert table.lookup(0.3, 1e-3) == pytest.approx(table.lookup(0.3, 0.1))
    assert table.lookup(0.3, 1e7) == pytest.approx(table.lookup(0.3, 1e5))
    assert table.lookup(7.0, 5.0) == pytest.approx(1.0, abs=FLOAT32_ABS)


def test_table_matches_gl_linear_filtering(table, rng):
    # reference: OpenGL 4.6 spec §8.14.2 — GL_LINEAR with CLAMP_TO_EDGE samples texel
    # coordinates u' = s·width − ½, i0 = ⌊u'⌋, α = frac(u'), clamping indices to the edge;
    # written here from the spec, fed the texture coordinates the docstring's GLSL computes.
    n_theta, n_lambda = table.values.shape
    theta = rng.uniform(-np.pi, np.pi, 500)
    lam = np.exp(rng.uniform(np.log(0.05), np.log(2e5), 500))
    w_lo, w_hi = table.warp(-np.pi), table.warp(np.pi)
    w = np.arcsinh(theta / table.warp_width) + theta / table.warp_linear
    x = np.clip((w - w_lo) / (w_hi - w_lo), 0, 1) * (n_theta - 1)
    a, b = table.log_sharpness_range
    y = np.clip((np.log(lam) - a) / (b - a), 0, 1) * (n_lambda - 1)
    s, t = (y + 0.5) / n_lambda, (x + 0.5) / n_theta

    def gl_linear(tex, s, t):
        h, wd = tex.shape
        us, ut = s * wd - 0.5, t * h - 0.5
        i0, j0 = np.floor(ut).astype(int), np.floor(us).astype(int)
        al, be = us - j0, ut - i0
        i1, j1 = np.clip(i0 + 1, 0, h - 1), np.clip(j0 + 1, 0, wd - 1)
        i0, j0 = np.clip(i0, 0, h - 1), np.clip(j0, 0, wd - 1)
        return (
            (1 - al) * (1 - be) * tex[i0, j0]
            + al * (1 - be) * tex[i0, j1]
            + (1 - al) * be * tex[i1, j0]
            + al * be * tex[i1, j1]
        )

    assert np.allclose(
        gl_linear(table.values.astype(float), s, t), table.lookup(theta, lam), atol=1e-12
    )


def test_visible_fraction_and_products_shapes(rng):
    axes = rng.normal(size=(5, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    lam = np.array([0.5, 3.0, 30.0, 300.0, 3e4])
    theta_d = np.array([-0.2, 0.0, 0.1, 2.0, -3.0])
    frac = vis.visible_fraction(theta_d, lam)
    assert frac.shape == (5,)
    for amp in (rng.uniform(0.1, 2, 5), rng.uniform(0.1, 2, (5, 3))):
        out_axes, out_lam, out_amp = vis.ssdf_product(axes, lam, amp, theta_d)
        assert np.array_equal(out_axes, axes) and np.array_equal(out_lam, lam)
        expect = amp * (frac[:, None] if amp.ndim == 2 else frac)
        assert np.allclose(out_amp, expect)
        inner = vis.ssdf_inner_product(lam, amp, theta_d)
        assert inner.shape == amp.shape
        # μ f_h = (amplitude after ⊗) × ∫G  (eq. 26 and eq. 30 agree)
        assert np.allclose(inner, integral(lam, out_amp))


def test_ssdf_inner_product_vs_quadrature(rng):
    # reference: lobe_quadrature over the half-space whose boundary is at θd from p
    for lam, theta_d in ((0.8, 0.3), (25.0, -0.1), (2e3, 0.01)):
        p = np.array([0.0, 0.0, 1.0])
        b = np.array([np.cos(theta_d), 0.0, np.sin(theta_d)])  # p·b = sin θd
        dirs, w = q.lobe_quadrature(p, lam, halfspace=b)
        ref = 1.7 * (w @ np.exp(lam * (dirs @ p - 1)))
        got = vis.ssdf_inner_product(np.array([lam]), np.array([1.7]), np.array([theta_d]))[0]
        assert abs(got - ref) <= TABLE_ABS * 1.7 * sphere(lam)


def test_normalisation_differs_from_thesis_for_wide_lobes():
    # prtar: unoccluded lobe keeps its amplitude; the thesis's f_h/f_h(π/2) exceeds 1.
    lam = 0.1
    assert vis.visible_fraction(np.pi, lam) == pytest.approx(1.0, abs=FLOAT32_ABS)
    thesis = vis.fh_exact(np.pi, lam) / vis.fh_exact(np.pi / 2, lam)
    # reference: (1 − e^(−0.2)) / (1 − e^(−0.1)) = 1.9048
    assert thesis == pytest.approx(-np.expm1(-0.2) / -np.expm1(-0.1), rel=1e-9)


def test_thesis_sigmoid():
    lam = np.array([0.1, 1.0, 10.0])
    hemi = 2 * np.pi / lam * -np.expm1(-lam)
    # (1.05/2 − 0.025) = ½ at θd = 0 (sigmoid reading)
    assert np.allclose(vis.fh_thesis_sigmoid(0.0, lam), 0.5 * hemi)
    # k_λ = 0.204λ³ − 0.892λ² + 2.995λ + 0.067 (eq. 29)
    assert vis.thesis_sigmoid_k(1.0) == pytest.approx(0.204 - 0.892 + 2.995 + 0.067)
    # the literal reading decreases with θd — the reason it cannot be what was meant
    lit = vis.fh_thesis_sigmoid(np.array([-1.0, 1.0]), 5.0, reading="literal")
    assert lit[0] > lit[1]
    with pytest.raises(ValueError, match="reading"):
        vis.fh_thesis_sigmoid(0.0, 1.0, reading="other")
