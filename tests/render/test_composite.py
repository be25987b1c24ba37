"""Compositing in linear light and the image boundary (sRGB, files)."""

import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.render.composite import composite
from prtar.render.image import (
    linear_to_srgb,
    read_image_linear,
    srgb_to_linear,
    to_srgb8,
    write_image,
)

#: float32 arithmetic on values of order 1
F32_TOL = 1e-6


def test_composite_rules(rng):
    h, w = 4, 5
    bg = rng.uniform(0, 1, (h, w, 3))
    color = np.zeros((h, w, 3))
    alpha = np.zeros((h, w))
    ratio = np.ones((h, w))
    # nothing rendered, no shadow → background unchanged
    np.testing.assert_allclose(composite(bg, color, alpha, ratio), bg, atol=F32_TOL)
    # a shadow multiplies the background (thesis eqs. 16–17)
    ratio[1, 2] = 0.25
    out = composite(bg, color, alpha, ratio)
    np.testing.assert_allclose(out[1, 2], 0.25 * bg[1, 2], atol=F32_TOL)
    # full coverage: the object replaces the background
    color[0, 0] = [0.3, 0.2, 0.1]
    alpha[0, 0] = 1.0
    np.testing.assert_allclose(composite(bg, color, alpha, ratio)[0, 0], color[0, 0], atol=F32_TOL)
    # half coverage (premultiplied colour): half object, half shadowed background
    color[3, 4] = 0.5 * np.array([1.0, 0.0, 0.0])
    alpha[3, 4] = 0.5
    ratio[3, 4] = 0.5
    expected = color[3, 4] + 0.5 * 0.5 * bg[3, 4]
    np.testing.assert_allclose(composite(bg, color, alpha, ratio)[3, 4], expected, atol=F32_TOL)


def test_composite_bad_shapes():
    with pytest.raises(ValueError, match="background"):
        composite(np.zeros((2, 2, 3)), np.zeros((3, 3, 3)), np.zeros((3, 3)), np.ones((3, 3)))
    with pytest.raises(ValueError, match="alpha"):
        composite(np.zeros((3, 3, 3)), np.zeros((3, 3, 3)), np.zeros(3), np.ones((3, 3)))


def test_srgb_round_trip_and_known_values():
    x = np.linspace(0, 1, 101)
    np.testing.assert_allclose(srgb_to_linear(linear_to_srgb(x)), x, atol=1e-12)
    # reference: IEC 61966-2-1 — linear 0.5 ↔ sRGB 0.735357, sRGB 0.5 ↔ linear 0.214041
    np.testing.assert_allclose(linear_to_srgb(0.5), 0.735357, atol=1e-6)
    np.testing.assert_allclose(srgb_to_linear(0.5), 0.214041, atol=1e-6)
    clipped = to_srgb8(np.array([[[2.0, -1.0, 0.5]]]), exposure=-1.0, operator="clip")
    assert clipped.tolist() == [[[255, 0, 137]]]


def test_png_and_exr_files(tmp_path):
    from prtar.render import tone

    img = np.zeros((6, 7, 3), np.float32)
    img[..., 0] = np.linspace(0, 1, 7)
    img[2, 3] = [4.0, 0.25, 0.0]
    write_image(tmp_path / "a.exr", img)
    back = read_image_linear(tmp_path / "a.exr")
    np.testing.assert_allclose(back, img, rtol=1e-3, atol=1e-3)  # half floats
    write_image(tmp_path / "a.png", img, alpha=np.ones((6, 7)), operator="clip")
    png = read_image_linear(tmp_path / "a.png")
    np.testing.assert_allclose(png, np.clip(img, 0, 1), atol=0.01)  # 8-bit sRGB steps
    # the default operator (PBR Neutral) in the PNG, never in the EXR
    write_image(tmp_path / "n.png", img)
    np.testing.assert_allclose(read_image_linear(tmp_path / "n.png"), tone.neutral(img), atol=0.01)
    assert not list(tmp_path.glob(".*"))  # the atomic temporaries are gone
    with pytest.raises(PrtarError, match="unknown image type"):
        write_image(tmp_path / "a.xyz", img)
    with pytest.raises(PrtarError, match="no such"):
        read_image_linear(tmp_path / "missing.png")
