"""Shared fixtures. Tests check numbers against independent references (quadrature,
brute force, ray tracing, synthetic scenes with known answers)."""

import os

# One OpenBLAS thread, as the command line uses (prtar.cli.main): prtar's many small products
# are slower with more on this 2-core machine. Set before numpy loads.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

#: the X display fixture (``display``) for window tests
pytest_plugins = ["tests.x11"]


def pytest_addoption(parser):
    # here, at the tests' root, so that pytest knows it however the tests are picked
    parser.addoption(
        "--prtar-failures",
        metavar="DIR",
        default=None,
        help="write the images of failed render comparisons (tests/render/conftest.py) "
        "under DIR, one folder per test (default: the test's tmp_path)",
    )


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
