"""prtar.sg.core closed forms against quadrature, plus algebraic properties (hypothesis)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import integrate

from prtar.sg import core
from prtar.sg import quadrature as q

#: Closed forms vs the lobe-aligned quadrature (≲ 1e-10 on its own).
QUAD_RTOL = 1e-8
#: Pointwise identities (product of SGs), round-off only.
POINT_RTOL = 1e-9


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def random_lobes(rng, n, lo=0.1, hi=1e4):
    axes = unit(rng.normal(size=(n, 3)))
    lam = np.exp(rng.uniform(np.log(lo), np.log(hi), n))
    amp = rng.uniform(0.2, 3.0, n)
    return axes, lam, amp


def test_integral_vs_lobe_quadrature(rng):
    # reference: lobe_quadrature of μ e^(λ(v·p − 1)) evaluated pointwise
    axes, lam, amp = random_lobes(rng, 12)
    got = core.integral(lam, amp)
    for p, s, a, g in zip(axes, lam, amp, got, strict=True):
        dirs, w = q.lobe_quadrature(p, s)
        ref = w @ core.evaluate(dirs, p[None], [s], [a])
        assert g == pytest.approx(ref, rel=QUAD_RTOL)


def test_integral_vs_fibonacci_for_broad_lobes(rng):
    # reference: 100k Fibonacci points (independent of the lobe frame)
    dirs, w = q.fibonacci_sphere(100_000)
    axes, lam, amp = random_lobes(rng, 5, 0.1, 5.0)
    ref = w @ core.evaluate(dirs, axes, lam, np.diag(amp))
    assert np.allclose(core.integral(lam, amp), ref, rtol=1e-6)


def test_integral_rgb_and_small_sharpness():
    amp = np.array([[1.0, 2.0, 3.0]])
    assert core.integral(np.array([2.0]), amp).shape == (1, 3)
    # λ → 0: the constant μ over the sphere, 4π μ
    assert core.integral(1e-12, 1.0) == pytest.approx(4 * np.pi, rel=1e-9)


def test_product_pointwise(rng):
    # reference: G1(v) · G2(v) evaluated directly at random directions
    a1, l1, m1 = random_lobes(rng, 50, 0.1, 1e3)
    a2, l2, m2 = random_lobes(rng, 50, 0.1, 1e3)
    axes, lam, amp = core.product(a1, l1, m1, a2, l2, m2)
    # test near both lobes so the values do not all underflow
    for k in range(50):
        v = unit(np.stack([a1[k], a2[k], unit(a1[k] + a2[k]), axes[k]]))
        direct = core.evaluate(v, a1[k][None], [l1[k]], [m1[k]]) * core.evaluate(
            v, a2[k][None], [l2[k]], [m2[k]]
        )
        prod = core.evaluate(v, axes[k][None], [lam[k]], [amp[k]])
        assert np.allclose(prod, direct, rtol=POINT_RTOL, atol=1e-300)


def test_inner_product_vs_quadrature(rng):
    # reference: lobe_quadrature of G1 · G2 (both evaluated pointwise), centred on the
    # product's axis so the rings resolve the peak; λ ∈ [0.1, 1e4]
    a1, l1, m1 = random_lobes(rng, 16)
    a2, l2, m2 = random_lobes(rng, 16)
    # pull half the pairs close together so the product is not vanishingly small
    a2[:8] = unit(a1[:8] + 0.05 * rng.normal(size=(8, 3)))
    got = core.inner_product(a1, l1, m1, a2, l2, m2)
    axes, lam, _ = core.product(a1, l1, m1, a2, l2, m2)
    for k in range(16):
        dirs, w = q.lobe_quadrature(axes[k], max(lam[k], 1e-3))
        ref = w @ (
            core.evaluate(dirs, a1[k][None], [l1[k]], [m1[k]])
            * core.evaluate(dirs, a2[k][None], [l2[k]], [m2[k]])
        )
        assert got[k] == pytest.approx(ref, rel=QUAD_RTOL, abs=1e-300)


def test_cosine_lobe_relative_l2_error():
    # docs/method.md §8: the single cosine SG has ~18 % relative L2 error against max(0, cos).
    # reference: both are functions of t = n·v only, so ∫_S² f = 2π ∫_{-1}^{1} f(t) dt (quad)
    def lobe(t):
        return core.COSINE_AMPLITUDE * np.exp(core.COSINE_SHARPNESS * (t - 1))

    err2 = integrate.quad(lambda t: (lobe(t) - max(t, 0.0)) ** 2, -1, 1, points=[0.0])[0]
    ref2 = integrate.quad(lambda t: max(t, 0.0) ** 2, -1, 1, points=[0.0])[0]
    rel = np.sqrt(err2 / ref2)
    assert 0.15 < rel < 0.21
    n = np.array([[0.0, 0.0, 1.0]])
    axes, lam, amp = core.cosine_lobe(n)
    assert axes.shape == (1, 3) and lam[0] == 2.133 and amp[0] == 1.170


def test_no_overflow_sharp_and_antiparallel():
    p = np.array([[0.0, 0.0, 1.0]])
    for lam in (1e4, 1e5):
        for other in (p, -p, np.array([[1.0, 0.0, 0.0]])):
            axes, sm, amp = core.product(p, [lam], [2.0], other, [lam], [3.0])
            ip = core.inner_product(p, [lam], [2.0], other, [lam], [3.0])
            for x in (axes, sm, amp, ip):
                assert np.all(np.isfinite(x))
            assert np.all(ip >= 0)
            assert np.allclose(np.linalg.norm(axes, axis=-1), 1.0)
    # parallel: ∫ G² = μ1 μ2 · 2π/(2λ) (1 − e^(−4λ)) — reference: closed form of one SG
    ip = core.inner_product(p, [1e5], [2.0], p, [1e5], [3.0])
    assert ip[0] == pytest.approx(6.0 * 2 * np.pi / 2e5, rel=1e-12)
    # exactly anti-parallel, equal λ: the product is the constant μ1 μ2 e^(−2λ) → 4π μ1 μ2 e^(−2λ)
    ip = core.inner_product(p, [2.0], [1.0], -p, [2.0], [1.0])
    assert ip[0] == pytest.approx(4 * np.pi * np.exp(-4.0), rel=1e-9)
    assert np.all(np.isfinite(core.evaluate(-p, p, [1e5], [1.0])))
    assert np.all(np.isfinite(core.integral(np.array([1e5, 1e-9]), np.array([1.0, 1.0]))))


# ------------------------------------------------------------------ hypothesis properties

axis_st = st.tuples(*(st.floats(-1, 1, allow_nan=False),) * 3).filter(
    lambda v: np.linalg.norm(v) > 1e-3
)
sharp_st = st.floats(0.1, 1e4)
amp_st = st.floats(0.01, 10.0)


@settings(max_examples=60, deadline=None)
@given(axis_st, sharp_st, amp_st, axis_st, sharp_st, amp_st)
def test_product_commutative(p1, l1, m1, p2, l2, m2):
    p1, p2 = unit(p1), unit(p2)
    a = core.product(p1, l1, m1, p2, l2, m2)
    b = core.product(p2, l2, m2, p1, l1, m1)
    assert np.allclose(a[1], b[1], rtol=1e-12)
    assert np.allclose(a[2], b[2], rtol=1e-9, atol=1e-300)
    if a[1] > 1e-6 * (l1 + l2):
        assert np.allclose(a[0], b[0], atol=1e-9)


@settings(max_examples=60, deadline=None)
@given(axis_st, sharp_st, amp_st, axis_st, sharp_st, amp_st)
def test_inner_product_symmetric_nonnegative(p1, l1, m1, p2, l2, m2):
    p1, p2 = unit(p1), unit(p2)
    a = core.inner_product(p1, l1, m1, p2, l2, m2)
    b = core.inner_product(p2, l2, m2, p1, l1, m1)
    assert np.isfinite(a) and a >= 0
    assert a == pytest.approx(b, rel=1e-9, abs=1e-300)
    # Cauchy–Schwarz: ⟨G1, G2⟩² ≤ ⟨G1, G1⟩⟨G2, G2⟩
    g11 = core.inner_product(p1, l1, m1, p1, l1, m1)
    g22 = core.inner_product(p2, l2, m2, p2, l2, m2)
    assert a * a <= g11 * g22 * (1 + 1e-9)


rotation_st = st.tuples(*(st.floats(-np.pi, np.pi),) * 3)


def rotation_matrix(angles):
    a, b, c = angles
    rz = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    ry = np.array([[np.cos(b), 0, np.sin(b)], [0, 1, 0], [-np.sin(b), 0, np.cos(b)]])
    rx = np.array([[1, 0, 0], [0, np.cos(c), -np.sin(c)], [0, np.sin(c), np.cos(c)]])
    return rz @ ry @ rx


@settings(max_examples=40, deadline=None)
@given(rotation_st, axis_st, sharp_st, axis_st, sharp_st, axis_st)
def test_rotation_invariance(angles, p1, l1, p2, l2, d):
    r = rotation_matrix(angles)
    p1, p2, d = unit(p1), unit(p2), unit(d)
    # inner products are unchanged by rotating both lobes
    before = core.inner_product(p1, l1, 1.0, p2, l2, 1.0)
    after = core.inner_product(core.rotate(p1, r), l1, 1.0, core.rotate(p2, r), l2, 1.0)
    assert after == pytest.approx(before, rel=1e-8, abs=1e-300)
    # evaluating a rotated lobe at a rotated direction is evaluating the original
    lobes = core.SGArray(np.stack([p1, p2]), [l1, l2], [1.0, 2.0])
    moved = lobes.rotated(np.pad(r, ((0, 1), (0, 1))))  # a 4×4 works too
    assert np.allclose(
        moved.evaluate(core.rotate(d, r)[None]), lobes.evaluate(d[None]), rtol=1e-8, atol=1e-300
    )
    # the product commutes with rotation
    ax, lm, _ = core.product(p1, l1, 1.0, p2, l2, 1.0)
    ax_r, lm_r, _ = core.product(core.rotate(p1, r), l1, 1.0, core.rotate(p2, r), l2, 1.0)
    assert lm_r == pytest.approx(lm, rel=1e-9, abs=1e-9)
    if lm > 1e-6 * (l1 + l2):
        assert np.allclose(ax_r, core.rotate(ax, r), atol=1e-7)


def test_sgarray_checks_shapes():
    with pytest.raises(ValueError, match=r"sharpness must be \(2,\)"):
        core.SGArray(np.eye(3)[:2], [1.0], [1.0, 1.0])
    with pytest.raises(ValueError, match="amplitude"):
        core.SGArray(np.eye(3)[:2], [1.0, 2.0], [1.0])
    lobes = core.SGArray(np.eye(3), [1.0, 2.0, 3.0], np.ones((3, 3)))
    assert len(lobes) == 3 and lobes.integral().shape == (3, 3)
    with pytest.raises(ValueError, match="zero-length"):
        core.normalize(np.zeros(3))
    with pytest.raises(ValueError, match=r"directions must be \(m, 3\)"):
        core.evaluate(np.zeros(3), np.eye(3), [1, 1, 1], [1, 1, 1])


def test_rgb_amplitude_repeats_a_grey_lobe():
    grey = core.SGArray(np.eye(3)[:2], [1.0, 2.0], [0.5, 2.0])
    np.testing.assert_array_equal(grey.rgb_amplitude(), [[0.5] * 3, [2.0] * 3])
    colour = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    rgb = core.SGArray(np.eye(3)[:2], [1.0, 2.0], colour)
    np.testing.assert_array_equal(rgb.rgb_amplitude(), colour)
