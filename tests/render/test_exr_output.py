"""``write_image`` to EXR keeps linear radiance as it is: half floats where they hold it, full
floats where a value is beyond half's range (65504), which would otherwise become inf."""

import numpy as np

from prtar.render.image import read_image_linear, write_image


def test_radiance_beyond_half_range_stays_finite(tmp_path):
    # reference: the array written, read back through OpenEXR
    img = np.full((4, 5, 3), 2.0, np.float32)
    img[1, 2] = (1.4e5, 7e4, 3.0)  # a sun's worth of radiance
    write_image(tmp_path / "sun.exr", img)
    back = read_image_linear(tmp_path / "sun.exr")
    assert np.all(np.isfinite(back))
    np.testing.assert_allclose(back, img, rtol=1e-6)


def test_ordinary_radiance_is_written_as_half(tmp_path):
    # reference: half's own rounding of the values (float16 has 11 significant bits)
    img = np.linspace(0.0, 100.0, 60, dtype=np.float32).reshape(4, 5, 3)
    write_image(tmp_path / "a.exr", img)
    back = read_image_linear(tmp_path / "a.exr")
    np.testing.assert_array_equal(back, img.astype(np.float16).astype(np.float32))
