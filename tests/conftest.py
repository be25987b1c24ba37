"""Shared fixtures. Tests check numbers against independent references (quadrature,
brute force, ray tracing, synthetic scenes with known answers)."""

import numpy as np
import pytest


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
