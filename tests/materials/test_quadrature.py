import numpy as np
import pytest

from prtar.materials import quadrature as q
from prtar.sg import core

QUAD_REL = 1e-9


@pytest.mark.parametrize("width", [0.01, 0.1, 1.0])
def test_weights_cover_the_sphere(width):
    d, w = q.peak_quadrature(np.array([0.3, -0.2, 0.9]), width)
    assert np.sum(w) == pytest.approx(4 * np.pi, rel=QUAD_REL)
    assert np.allclose(np.linalg.norm(d, axis=1), 1.0)


@pytest.mark.parametrize("sharpness", [1.0, 100.0, 1e4])
def test_sg_integral_matches_closed_form(sharpness):
    # reference: ∫ G = 2π/λ (1 − e^(−2λ)) (docs/method.md §2), lobe axis off the quadrature centre
    axis = core.normalize(np.array([0.1, 0.05, 1.0]))
    d, w = q.peak_quadrature(np.array([0.0, 0.0, 1.0]), 1 / np.sqrt(sharpness))
    val = np.sum(w * np.exp(sharpness * (d @ axis - 1)))
    assert val == pytest.approx(core.integral(sharpness, 1.0), rel=1e-6)
