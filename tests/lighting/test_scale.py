"""``prtar.lighting.scale`` and ``prtar light``'s default scale for inputs without one (an 8-bit
fisheye JPEG, bracketed exposures): with no option, the object `prtar render` draws in them
has a sane brightness, and the command says what to add for true scale."""

import numpy as np
import pytest

from prtar.cli import main

#: mean sRGB level (of 255) of the object's pixels that counts as sane (issue 22)
SANE = (60.0, 200.0)


@pytest.fixture(scope="module")
def asset_file(tmp_path_factory):
    from tests.render import scenes

    path = tmp_path_factory.mktemp("scale") / "sphere.prtar"
    scenes.sphere_on_floor(radius=0.1, resolution=8, components=8, floor_count=16).save(path)
    return path


@pytest.fixture(scope="module")
def fisheye():
    """The studio HDRI seen by an upward fisheye (linear radiance, 0 outside the circle)."""
    from prtar import data
    from prtar.ar import synthetic
    from prtar.lighting import envmap

    env = envmap.resample_equirect(envmap.read_environment(data.path("studio.exr")), 128)
    return synthetic.fisheye_view(env, size=256)


def _srgb8(linear):
    from prtar.color import linear_to_srgb

    return np.round(linear_to_srgb(np.clip(linear, 0, 1)) * 255).astype(np.uint8)


def _object_level(asset_file, light, tmp_path, *extra) -> float:
    """Mean sRGB level of the object's pixels in `prtar render`'s picture with ``extra``
    options (the object's pixels: α ≥ ½ in a --background none render)."""
    import cv2

    base = ["render", str(asset_file), "--light", str(light), "--size", "96x72"]
    base += ["--renderer", "numpy", "--samples", "1", "--quiet"]
    assert main([*base, "-o", str(tmp_path / "shot.png"), *extra]) == 0
    assert main([*base, "-o", str(tmp_path / "mask.png"), "--background", "none"]) == 0
    shot = cv2.imread(str(tmp_path / "shot.png"), cv2.IMREAD_COLOR)
    mask = cv2.imread(str(tmp_path / "mask.png"), cv2.IMREAD_UNCHANGED)[..., 3] >= 128
    assert mask.sum() > 200
    return float(shot[mask].mean())


def test_scaled_light_is_linear_and_reads_one(fisheye):
    from prtar import lighting
    from prtar.lighting import scale

    light = lighting.from_environment(
        lighting.fisheye_to_environment(fisheye, lighting.load_lens("equidistant"), 185.0), lobes=4
    )
    k = scale.default_scale(light)
    bright = scale.scaled(light, k)
    assert scale.card_reading(bright) == pytest.approx(scale.WHITE_CARD, rel=1e-9)
    n = np.array([[0.0, 0.6, 0.8]])
    np.testing.assert_allclose(bright.irradiance(n), k * light.irradiance(n), rtol=1e-9)
    np.testing.assert_allclose(bright.prefiltered_levels[3], k * light.prefiltered_levels[3])
    assert scale.card_reading(light) == pytest.approx(1 / k)  # the original is untouched


def test_jpeg_fisheye_gives_a_sane_object_with_a_warning(asset_file, fisheye, tmp_path, capsys):
    import cv2

    # an auto-exposed camera: the image circle's median at middle grey, clipped to 8 bits
    inside = fisheye.max(axis=2) > 0
    photo = _srgb8(fisheye * 0.18 / np.median(fisheye[inside].mean(axis=1)))
    jpeg = tmp_path / "fisheye.jpg"
    cv2.imwrite(str(jpeg), photo[..., ::-1], [cv2.IMWRITE_JPEG_QUALITY, 92])
    light = tmp_path / "room.light"
    assert main(["light", str(jpeg), "--fisheye", "-o", str(light), "--lobes", "4"]) == 0
    err = capsys.readouterr().err
    assert "no absolute scale" in err and "--scale" in err and "paper" in err
    level = _object_level(asset_file, light, tmp_path)
    assert SANE[0] <= level <= SANE[1], level
    # the default scale alone (no metering) lands in range too
    level_0 = _object_level(asset_file, light, tmp_path, "--exposure", "0")
    assert SANE[0] <= level_0 <= SANE[1], level_0
    print(f"jpeg fisheye: mean sRGB level {level:.1f} (auto), {level_0:.1f} (exposure 0)")


def test_bracketed_fisheye_gives_a_sane_object(asset_file, fisheye, tmp_path, capsys):
    import cv2

    times = [1 / 250, 1 / 60, 1 / 15, 1 / 4]
    paths = []
    for i, t in enumerate(times):
        paths.append(str(tmp_path / f"e{i}.jpg"))
        cv2.imwrite(paths[-1], _srgb8(fisheye * t)[..., ::-1], [cv2.IMWRITE_JPEG_QUALITY, 95])
    light = tmp_path / "hdr.light"
    args = ["light", *paths, "--exposures", *map(str, times), "-o", str(light), "--lobes", "4"]
    assert main(args) == 0
    assert "no absolute scale" in capsys.readouterr().err
    level = _object_level(asset_file, light, tmp_path)
    assert SANE[0] <= level <= SANE[1], level
    level_0 = _object_level(asset_file, light, tmp_path, "--exposure", "0")
    assert SANE[0] <= level_0 <= SANE[1], level_0
    print(f"bracketed fisheye: mean sRGB level {level:.1f} (auto), {level_0:.1f} (exposure 0)")


def test_scale_option_and_hdr_input(fisheye, tmp_path, capsys):
    import cv2

    from prtar import lighting
    from prtar.lighting import scale

    jpeg = tmp_path / "f.png"
    cv2.imwrite(str(jpeg), _srgb8(fisheye * 0.5)[..., ::-1])
    one = tmp_path / "one.light"
    assert main(["light", str(jpeg), "--fisheye", "--scale", "1", "-o", str(one)]) == 0
    assert "no absolute scale" not in capsys.readouterr().err  # a factor given: no warning
    auto = tmp_path / "auto.light"
    assert main(["light", str(jpeg), "--fisheye", "-o", str(auto)]) == 0
    ratio = scale.card_reading(lighting.load(auto)) / scale.card_reading(lighting.load(one))
    assert ratio == pytest.approx(lighting.load(auto).source["radiance_scale"], rel=1e-4)
    assert main(["light", str(jpeg), "--fisheye", "--scale", "0", "-o", str(one)]) == 2
