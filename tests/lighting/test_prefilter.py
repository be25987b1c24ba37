import numpy as np
import pytest

from prtar.lighting import prefilter as pf
from prtar.sg import grids
from prtar.sg.core import SGArray, inner_product, integral

# the prefilter at its own grid directions vs the direct sum over every source pixel
GRID_TOLERANCE = 0.01
# lookup at a level's λ (two bilinear resamplings) vs the closed form: error relative to the
# peak, and relative to the value wherever it exceeds 1 % of the peak (measured ≤ 0.9 % / 4 %)
LOOKUP_PEAK_TOLERANCE = 0.01
LOOKUP_RELATIVE_TOLERANCE = 0.05


def _spots(height=64):
    """A dim sky with two small bright lamps (dynamic range 10⁴) and a floor."""
    d = grids.equirect_directions(height, 2 * height)
    env = 0.05 + 0.2 * np.maximum(d[..., 2:3], 0) * np.array([0.6, 0.8, 1.0])
    lamps = SGArray(
        np.array([[0.6, 0.0, 0.8], [-0.3, -0.9, 0.3]]) / np.linalg.norm([[0.6, 0, 0.8]], axis=1),
        np.array([3000.0, 800.0]),
        np.array([[500.0, 450.0, 400.0], [80.0, 90.0, 100.0]]),
    )
    return (env + lamps.evaluate(d.reshape(-1, 3)).reshape(env.shape)).astype(np.float32)


def test_white_furnace():
    levels = pf.prefilter(np.full((32, 64, 3), 2.5, np.float32))
    for level in levels:
        np.testing.assert_allclose(level, 2.5, rtol=1e-5)


@pytest.mark.parametrize("sharpness", list(pf.SHARPNESS_LEVELS))
def test_level_matches_brute_force(sharpness, rng):
    env = _spots()
    h = pf.level_height(sharpness, env.shape[0])
    grid = pf.prefilter_level(env, sharpness, h)
    d = grids.equirect_directions(h, 2 * h).reshape(-1, 3)
    idx = rng.choice(len(d), size=min(len(d), 400), replace=False)
    # reference: Σ_k w_k G(v_k; p) L_k / Σ_k w_k G(v_k; p) over all 8,192 source pixels
    ref = pf.brute_force(env, d[idx], sharpness)
    rel = np.abs(grid.reshape(-1, 3)[idx] - ref) / ref
    assert rel.max() <= GRID_TOLERANCE


def test_specular_of_an_sg_light_matches_closed_form(rng):
    # A map that is one SG; Γ_L(p, λ) = ∫ G(v; p, λ, 1) G_L(v) dv in closed form.
    axis, lam_l, mu = np.array([0.0, 0.6, 0.8]), 30.0, np.array([5.0, 4.0, 3.0])
    d = grids.equirect_directions(128, 256)
    env = SGArray(axis[None], [lam_l], mu[None]).evaluate(d.reshape(-1, 3)).reshape(d.shape)
    levels = pf.prefilter(env.astype(np.float32))
    p = rng.normal(size=(2000, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    for lam in pf.SHARPNESS_LEVELS:
        got = pf.specular(levels, p, lam)
        # reference: SG inner product (docs/method.md §2), prtar.sg.core
        ref = inner_product(p, lam, 1.0, axis, lam_l, mu)
        assert np.abs(got - ref).max() <= LOOKUP_PEAK_TOLERANCE * ref.max(), lam
        m = ref > 0.01 * ref.max()
        assert np.max(np.abs(got - ref)[m] / ref[m]) <= LOOKUP_RELATIVE_TOLERANCE, lam


def test_lookup_clamps_and_interpolates(rng):
    levels = pf.prefilter(_spots(32))
    p = rng.normal(size=(50, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    sharpest = pf.lookup(levels, p, 1e6)
    np.testing.assert_allclose(sharpest, pf.lookup(levels, p, 21000.0))
    np.testing.assert_allclose(pf.lookup(levels, p, 0.5), pf.lookup(levels, p, 5.0))
    mid = pf.lookup(levels, p, np.sqrt(20.0 * 82.0))  # halfway in ln λ
    expect = 0.5 * (pf.lookup(levels, p, 20.0) + pf.lookup(levels, p, 82.0))
    np.testing.assert_allclose(mid, expect, rtol=1e-5)
    # Γ_L = normalised value × ∫G
    np.testing.assert_allclose(
        pf.specular(levels, p, 82.0), pf.lookup(levels, p, 82.0) * integral(82.0, 1.0), rtol=1e-6
    )


def test_level_resolutions_follow_kernel_width():
    levels = pf.prefilter(_spots(64))
    sizes = [level.shape[1] for level in levels]
    assert sizes == sorted(sizes, reverse=True) and sizes[-1] < sizes[0]
    assert all(level.shape[0] == 6 and level.shape[3] == 3 for level in levels)


def test_level_kernels_from_the_disk_cache_give_the_same_levels(tmp_path, monkeypatch):
    # a fresh process reads the kernels prtar.cache kept (docs/benchmarks.md, "AR loop"):
    # the levels must be bit for bit those of kernels built in the process
    from prtar.lighting import prefilter

    rng = np.random.default_rng(2)
    env = rng.random((32, 64, 3)).astype(np.float32) + 0.1
    monkeypatch.setenv("PRTAR_CACHE", str(tmp_path))
    prefilter._level_kernels.cache_clear()
    built = prefilter.prefilter(env)
    assert len(list(tmp_path.glob("prefilter-*.npz"))) == len(prefilter.SHARPNESS_LEVELS)
    prefilter._level_kernels.cache_clear()
    read = prefilter.prefilter(env)  # every level from disk now
    for a, b in zip(built, read, strict=True):
        np.testing.assert_array_equal(a, b)
    prefilter._level_kernels.cache_clear()
