import numpy as np
import pytest

from prtar.visibility import pca

#: float32 arithmetic on O(1) data
FLOAT32_TOL = 1e-4


def _low_rank(rng, n=400, d=300, rank=6, noise=0.0):
    x = rng.normal(size=(n, rank)) @ rng.normal(size=(rank, d)) * 0.3 + rng.normal(size=d)
    return (x + noise * rng.normal(size=(n, d))).astype(np.float32)


def test_exact_low_rank_is_reconstructed(rng):
    x = _low_rank(rng)
    fit = pca.fit(x, components=6)
    recon = pca.reconstruct(fit.mean, fit.basis, fit.coefficients)
    assert np.abs(recon - x).max() < FLOAT32_TOL
    np.testing.assert_allclose(fit.basis @ fit.basis.T, np.eye(6), atol=FLOAT32_TOL)
    assert fit.rms_error < FLOAT32_TOL


def test_singular_values_match_lapack(rng):
    # reference: numpy's full SVD of the centred matrix (rank-20 signal + noise). The plain
    # sketch (K ≤ 24) is within 1 %; with the subspace iteration (K > 24) the signal's
    # singular values are within 0.1 %
    x = _low_rank(rng, rank=20, noise=0.05)
    exact = np.linalg.svd(x - x.mean(axis=0), compute_uv=False)
    fast = pca.fit(x, components=10)
    np.testing.assert_allclose(fast.singular_values, exact[:10], rtol=1e-2)
    refined = pca.fit(x, components=30)
    np.testing.assert_allclose(refined.singular_values[:20], exact[:20], rtol=1e-3)


def test_reported_errors_equal_direct_measurement(rng):
    # reference: RMS and sign flips computed directly from the reconstruction
    x = _low_rank(rng, rank=30, noise=0.1)
    fit = pca.fit(x, components=8)
    recon = pca.reconstruct(fit.mean, fit.basis, fit.coefficients)
    assert fit.rms_error == pytest.approx(np.sqrt(np.mean((recon - x) ** 2)), rel=1e-3)
    assert fit.sign_flips == pytest.approx(np.mean((recon > 0) != (x > 0)), abs=1e-6)


@pytest.mark.parametrize("target", [0.2, 0.08, 0.03])
def test_error_target_picks_the_smallest_k(rng, target):
    x = _low_rank(rng, rank=40, noise=0.02)
    fit = pca.fit(x, error_target=target)
    k = len(fit.basis)
    assert k <= pca.MAX_COMPONENTS
    assert fit.rms_error <= target * 1.01
    if k > 1:  # one component fewer misses the target
        fewer = pca.fit(x, components=k - 1)
        assert fewer.rms_error > target * 0.99


def test_float16_storage_and_bad_input(rng):
    x = _low_rank(rng)
    fit16 = pca.fit(x.astype(np.float16), components=6)
    assert fit16.rms_error < 2e-3  # float16 rounding of O(1) values
    with pytest.raises(ValueError, match="components"):
        pca.fit(x, components=49)
    with pytest.raises(ValueError, match="no rows"):
        pca.fit(np.zeros((0, 10), np.float32))


def test_fit_reports_the_measured_error_not_rounding_noise(rng):
    # reference: the RMS error measured directly on the float32 reconstruction. Exact rank 6
    # with large values: the error is float32 rounding (~1e-5 here), far below the ~1e-2 that
    # ‖X − μ‖² − ‖C‖² gives from two float32-rounded sums of ~3e8
    x = _low_rank(rng) * 40
    fit = pca.fit(x, components=6)
    recon = pca.reconstruct(fit.mean, fit.basis, fit.coefficients)
    measured = np.sqrt(np.mean((recon.astype(np.float64) - x) ** 2))
    assert fit.rms_error == pytest.approx(measured, rel=1e-6)
    assert fit.rms_error < 1e-4


def test_compact_coefficients_report_their_true_error(rng):
    # reference: the RMS error measured directly on the reconstruction from the float16
    # coefficients; compact keeps float16 only where that meets the target
    x = _low_rank(rng) * 40  # exact rank 6, large coefficients: the rounding is the error
    fit = pca.fit(x, components=6)
    half = pca.compact(fit, error_target=1.0)
    assert half.coefficients.dtype == np.float16
    recon = pca.reconstruct(half.mean, half.basis, half.coefficients.astype(np.float32))
    assert half.rms_error == pytest.approx(np.sqrt(np.mean((recon - x) ** 2)), rel=1e-3)
    assert half.rms_error > fit.rms_error
    # a target between the two errors keeps float32
    between = (fit.rms_error + half.rms_error) / 2
    assert pca.compact(fit, between).coefficients.dtype == np.float32
    assert pca.compact(fit, fit.rms_error / 2) is fit  # already over the target: unchanged


def test_sum_of_squares_against_float64_sum(rng):
    # reference: numpy's float64 sum of the squares; no components (K = 0) sums to 0 exactly
    a = rng.normal(size=(300, 5)).astype(np.float32)
    assert pca.sum_of_squares(a) == pytest.approx(float(np.sum(a.astype(np.float64) ** 2)))
    for _ in range(20):  # freed NaN memory nearby: an empty contraction must not pick it up
        del_me = np.full(300, np.nan)
        del del_me
        assert pca.sum_of_squares(np.zeros((300, 0), np.float32)) == 0.0
