import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.lighting import hdr


def test_merge_recovers_relative_radiance(rng):
    # Synthetic scene over 4 decades; a camera with a gamma-2.2 response, 5 brackets.
    radiance = np.exp(rng.uniform(np.log(0.01), np.log(100.0), (48, 64, 1))) * [1.0, 0.8, 0.6]
    radiance[:4, :4] = 1e6  # a lamp: saturated in every exposure
    times = [1 / 256, 1 / 64, 1 / 16, 1 / 4, 1.0]
    images = [
        (np.clip(radiance * t, 0, 1) ** (1 / 2.2) * 255 + rng.uniform(0, 1, radiance.shape))
        .clip(0, 255)
        .astype(np.uint8)
        for t in times
    ]
    merged, saturated = hdr.merge_exposures(images, times)
    assert merged.shape == radiance.shape and merged.dtype == np.float32
    assert saturated[:4, :4].all() and saturated.sum() == 16
    good = ~saturated
    # reference: the known radiance, up to one global scale (Debevec recovers relative units)
    ratio = np.log(merged[good] / radiance[good])
    assert np.std(ratio - np.median(ratio)) < 0.15  # ≈ 15 % scatter over 4 decades
    # monotone: brighter truth → brighter estimate (rank correlation)
    a = np.argsort(np.argsort(radiance[good][:, 1]))
    b = np.argsort(np.argsort(merged[good][:, 1]))
    assert np.corrcoef(a, b)[0, 1] > 0.98


def test_bad_exposures():
    im = np.zeros((4, 4, 3), np.uint8)
    with pytest.raises(PrtarError):
        hdr.merge_exposures([im], [1.0])
    with pytest.raises(PrtarError):
        hdr.merge_exposures([im, im], [1.0, -1.0])
    with pytest.raises(PrtarError):
        hdr.merge_exposures([im, np.zeros((5, 4, 3), np.uint8)], [1.0, 2.0])
