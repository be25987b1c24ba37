"""``prtar.validate.metrics``: the per-pixel error summary and the interior region."""

import numpy as np
import pytest

from prtar.validate import metrics


def test_pixel_errors_by_hand():
    reference = np.ones((10, 10, 3))
    image = reference.copy()
    image[0, 0] = 1.0 + 3.0 / np.sqrt(3)  # one pixel off by 3 (RGB norm); s = √3
    region = np.ones((10, 10), bool)
    e = metrics.pixel_errors(image, reference, region)
    # reference values: e_p = 3/√3 at one pixel of 100, 0 elsewhere
    assert e["rel_rms"] == pytest.approx(np.sqrt(3.0 / 100))
    assert e["rel_rms"] == pytest.approx(
        np.linalg.norm(image - reference) / np.linalg.norm(reference)
    )
    assert e["worst_1pct"] == pytest.approx(np.sqrt(3))  # the worst 1 %: that one pixel
    assert e["bias"] == pytest.approx(3 * np.sqrt(3) / 300)  # Σ(a − r) = 3 channels × √3
    assert e["pixels"] == 100
    with pytest.raises(ValueError, match="empty"):
        metrics.pixel_errors(image, reference, np.zeros((10, 10), bool))


def test_interior_keeps_pixels_away_from_the_silhouette():
    alpha = np.zeros((22, 22))
    alpha[2:20, 2:20] = 1.0
    other = alpha.copy()
    other[5, 5] = 0.5  # a partly covered pixel in the second image
    np.testing.assert_array_equal(metrics.interior(alpha, margin=0), alpha >= 1)
    # reference values: the 18 × 18 block eroded by 2 on each side is 14 × 14; the hole
    # removes its 5 × 5 neighbourhood, of which 4 × 4 lie in the eroded block
    assert metrics.interior(alpha, margin=2).sum() == 14 * 14
    inside = metrics.interior(alpha, other, margin=2)
    assert inside.sum() == 14 * 14 - 4 * 4
    assert not inside[7, 7] and inside[8, 8]
