"""prtar.color: the one sRGB transfer function."""

import numpy as np
import pytest

from prtar import color

# reference: IEC 61966-2-1 — sRGB 0.5 ↔ linear ((0.5 + 0.055) / 1.055)^2.4 = 0.2140411;
# linear 0.5 ↔ 1.055 · 0.5^(1/2.4) − 0.055 = 0.7353570 (evaluated by hand from the standard)
SRGB_HALF_LINEAR = 0.2140411
LINEAR_HALF_SRGB = 0.7353570
TABLE_TOLERANCE = 1e-6
# the two pieces of the curve meet within this at the thresholds (the standard's constants
# are rounded, so they do not meet exactly)
SEAM_TOLERANCE = 1e-6


def test_standard_values():
    assert color.srgb_to_linear(0.5) == pytest.approx(SRGB_HALF_LINEAR, abs=TABLE_TOLERANCE)
    assert color.linear_to_srgb(0.5) == pytest.approx(LINEAR_HALF_SRGB, abs=TABLE_TOLERANCE)
    assert color.srgb_to_linear(1.0) == pytest.approx(1.0, abs=1e-12)
    assert color.linear_to_srgb(0.0) == 0.0


def test_round_trip_and_continuity():
    x = np.linspace(0.0, 1.0, 10001)
    np.testing.assert_allclose(color.srgb_to_linear(color.linear_to_srgb(x)), x, atol=1e-12)
    lo, hi = 0.04045 / 12.92, ((0.04045 + 0.055) / 1.055) ** 2.4
    assert abs(lo - hi) < SEAM_TOLERANCE
    assert abs(color.srgb_to_linear(0.04045) - lo) == 0.0


def test_dtype_and_clipping():
    x = np.array([-0.5, 0.25, 1.5])
    assert color.linear_to_srgb(x, np.float32).dtype == np.float32
    np.testing.assert_allclose(color.linear_to_srgb(x)[[0, 2]], [0.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(color.srgb_to_linear(x)[[0, 2]], [0.0, 1.0], atol=1e-12)
    # unclipped decoding follows the curve's linear piece below 0 and the power above 1
    with np.errstate(invalid="ignore"):  # the power piece, not taken, of a negative value
        raw = color.srgb_to_linear(x, clip=False)
    assert raw[0] == pytest.approx(-0.5 / 12.92)
    assert raw[2] == pytest.approx(((1.5 + 0.055) / 1.055) ** 2.4)
