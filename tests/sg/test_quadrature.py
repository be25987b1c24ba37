"""prtar.sg.quadrature against closed-form integrals that owe nothing to prtar.sg.core."""

import numpy as np
import pytest
from scipy import integrate, special

from prtar.sg import quadrature as q

#: Polynomial-exact rules: only round-off.
EXACT_RTOL = 1e-12
#: Fibonacci points, 20 000, on a smooth integrand.
FIBONACCI_RTOL = 1e-6
#: Lobe-aligned rules on sharp lobes and clipped domains.
LOBE_RTOL = 1e-9


def monomial_integral(a: int, b: int, c: int) -> float:
    """∫_S² x^a y^b z^c dv.

    reference: G. B. Folland, "How to integrate a polynomial over a sphere", Amer. Math.
    Monthly 108 (2001): 0 if any exponent is odd, else 2 Γ(β1)Γ(β2)Γ(β3)/Γ(β1+β2+β3),
    βi = (ei + 1)/2.
    """
    if a % 2 or b % 2 or c % 2:
        return 0.0
    g = special.gamma
    b1, b2, b3 = (a + 1) / 2, (b + 1) / 2, (c + 1) / 2
    return 2 * g(b1) * g(b2) * g(b3) / g(b1 + b2 + b3)


def sg_times_power(sharpness: float, power: int) -> float:
    """∫_S² (v·p)^k e^(λ(v·p − 1)) dv = 2π/λ ∫_0^{2λ} (1 − s/λ)^k e^(−s) ds (s = λ(1 − t)).

    reference: scipy.integrate.quad of the 1-D form (azimuthal symmetry); e^(−s) is
    below 1e-300 past s = 700, so the range is cut there. Broad lobes (λ ≤ 10) integrate
    over t directly, avoiding the cancellation of (1 − s/λ)^k.
    """
    if sharpness <= 10:
        val, _ = integrate.quad(
            lambda t: t**power * np.exp(sharpness * (t - 1)), -1, 1, epsrel=1e-12, epsabs=1e-14
        )
        return 2 * np.pi * val
    top = min(2 * sharpness, 700.0)
    val, _ = integrate.quad(
        lambda s: (1 - s / sharpness) ** power * np.exp(-s),
        0,
        top,
        points=[x for x in (1.0, 10.0, 40.0) if x < top] or None,
        epsrel=1e-13,
        epsabs=0,
        limit=400,
    )
    return 2 * np.pi * val / sharpness


def test_weights_sum_to_sphere():
    # reference: the sphere's area, 4π
    for dirs, w in (q.fibonacci_sphere(1001), q.gauss_sphere(7, 13)):
        assert w.sum() == pytest.approx(4 * np.pi, rel=EXACT_RTOL)
        assert np.allclose(np.linalg.norm(dirs, axis=1), 1.0)


@pytest.mark.parametrize(
    "exponents", [(0, 0, 0), (2, 0, 0), (4, 2, 0), (2, 2, 2), (6, 4, 2), (1, 2, 0), (3, 3, 4)]
)
def test_gauss_sphere_exact_for_polynomials(exponents):
    dirs, w = q.gauss_sphere(8, 17)  # exact up to degree 15 (the product of 12 is the most here)
    a, b, c = exponents
    got = w @ (dirs[:, 0] ** a * dirs[:, 1] ** b * dirs[:, 2] ** c)
    assert got == pytest.approx(monomial_integral(a, b, c), rel=EXACT_RTOL, abs=1e-13)


def test_fibonacci_smooth_integrand():
    # reference: ∫ e^(v·a) dv = 4π sinh|a| / |a| (azimuthal symmetry around a)
    a = np.array([0.3, -0.5, 0.8])
    dirs, w = q.fibonacci_sphere(20_000)
    exact = 4 * np.pi * np.sinh(np.linalg.norm(a)) / np.linalg.norm(a)
    assert w @ np.exp(dirs @ a) == pytest.approx(exact, rel=FIBONACCI_RTOL)


def test_fibonacci_bad_count():
    with pytest.raises(ValueError, match="at least one"):
        q.fibonacci_sphere(0)


@pytest.mark.parametrize("sharpness", [0.1, 3.0, 100.0, 1e4, 1e5])
@pytest.mark.parametrize("power", [0, 1, 3])
def test_lobe_quadrature_sharp_lobes(rng, sharpness, power):
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    dirs, w = q.lobe_quadrature(axis, sharpness)
    t = dirs @ axis
    got = w @ (t**power * np.exp(sharpness * (t - 1)))
    assert got == pytest.approx(sg_times_power(sharpness, power), rel=LOBE_RTOL)


def test_lobe_quadrature_halfspace_polynomials(rng):
    # reference: Folland's monomial integrals restricted to a half-space by symmetry:
    # ∫_{v·b ≥ 0} 1 = 2π, ∫_{v·b ≥ 0} (v·b) = π, ∫_{v·b ≥ 0} (v·b)² = 2π/3
    for _ in range(5):
        axis, b = rng.normal(size=(2, 3))
        axis /= np.linalg.norm(axis)
        b /= np.linalg.norm(b)
        dirs, w = q.lobe_quadrature(axis, 2.0, halfspace=b)
        assert np.all(dirs @ b >= -1e-12)
        t = dirs @ b
        assert w.sum() == pytest.approx(2 * np.pi, rel=LOBE_RTOL)
        assert w @ t == pytest.approx(np.pi, rel=LOBE_RTOL)
        assert w @ t**2 == pytest.approx(2 * np.pi / 3, rel=LOBE_RTOL)


def bessel_halfspace(beta: float, sharpness: float, cosine: bool = False) -> float:
    """∫_{v·b ≥ 0} e^(λ(v·p − 1)) [v·b] dv with p·b = sin β, by an independent reduction.

    reference: coordinates around b (elevation α, azimuth ψ): v·p = sin α sin β +
    cos α cos β cos ψ, and ∫_0^{2π} e^(x cos ψ) dψ = 2π I0(x), so the integral is
    2π ∫_0^{π/2} cos α [sin α] e^(λ(cos(α − β) − 1)) i0e(λ cos α cos β) dα
    (i0e(x) = e^(−x) I0(x)), evaluated by adaptive scipy.integrate.quad.
    """

    def f(a):
        base = 2 * np.pi * np.cos(a) * np.exp(sharpness * (np.cos(a - beta) - 1))
        base *= special.i0e(sharpness * np.cos(a) * np.cos(beta))
        return base * (np.sin(a) if cosine else 1.0)

    pts = [beta] if 0 < beta < np.pi / 2 else None
    return integrate.quad(f, 0, np.pi / 2, points=pts, epsabs=0, epsrel=1e-12, limit=500)[0]


@pytest.mark.parametrize("sharpness", [0.1, 1.0, 30.0, 1e3, 1e4])
@pytest.mark.parametrize("beta", [-1.2, -0.2, -0.01, 0.0, 0.003, 0.4, 1.5])
@pytest.mark.parametrize("weight", ["one", "cosine"])
def test_halfspace_integral_matches_bessel_reduction(sharpness, beta, weight):
    ref = bessel_halfspace(beta, sharpness, cosine=weight == "cosine")
    got = q.halfspace_lobe_integral(beta, sharpness, weight)
    # quad's own accuracy on the narrow peak is ~1e-9; absolute floor for underflowing values
    assert got == pytest.approx(ref, rel=2e-8, abs=1e-300)


def test_halfspace_integral_matches_2d_lobe_quadrature(rng):
    # reference: lobe_quadrature (2-D rule, integrand evaluated pointwise)
    for sharpness in (0.5, 50.0, 5e4):
        axis, b = rng.normal(size=(2, 3))
        axis /= np.linalg.norm(axis)
        b /= np.linalg.norm(b)
        beta = np.arcsin(axis @ b)
        dirs, w = q.lobe_quadrature(axis, sharpness, halfspace=b)
        sg = np.exp(sharpness * (dirs @ axis - 1))
        assert q.halfspace_lobe_integral(beta, sharpness) == pytest.approx(w @ sg, rel=LOBE_RTOL)
        assert q.halfspace_lobe_integral(beta, sharpness, "cosine") == pytest.approx(
            w @ (sg * (dirs @ b)), rel=LOBE_RTOL
        )


def test_halfspace_integral_broadcasts_and_rejects_bad_weight():
    out = q.halfspace_lobe_integral(np.zeros((3, 1)), np.ones((1, 4)))
    assert out.shape == (3, 4)
    with pytest.raises(ValueError, match="weight"):
        q.halfspace_lobe_integral(0.0, 1.0, "square")


def test_panel_rule_integrates_sqrt_ends():
    # reference: ∫_0^1 √(x(1 − x)) dx = π/8; the end clustering makes it converge fast
    x, w = q.panel_rule(np.array([0.0, 1.0]), 12)
    assert w @ np.sqrt(x * (1 - x)) == pytest.approx(np.pi / 8, rel=1e-10)
