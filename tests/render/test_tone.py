"""``prtar.render.tone``: the tone-mapping curves against their published definitions, the
auto exposure's metering, and the CLI's defaults (EXR output untouched)."""

import numpy as np
import pytest

from prtar.render import tone


def _pbr_neutral_reference(rgb):
    """Khronos PBR Neutral, written out from the specification's equations (Khronos 3D
    Formats Working Group, "PBR Neutral Tone Mapping", 2024), one colour at a time."""
    r, g, b = (float(v) for v in rgb)
    k_s = 0.8 - 0.04  # start of the compression
    k_d = 0.15  # desaturation speed
    x = min(r, g, b)
    f = x - 6.25 * x * x if x < 0.08 else 0.04
    r, g, b = r - f, g - f, b - f
    p = max(r, g, b)
    if p < k_s:
        return [r, g, b]
    d = 1.0 - k_s
    p_n = 1.0 - d * d / (p + d - k_s)
    r, g, b = (c * p_n / p for c in (r, g, b))
    w = 1.0 - 1.0 / (k_d * (p - p_n) + 1.0)
    return [c * (1.0 - w) + p_n * w for c in (r, g, b)]


CASES = [
    [0.0, 0.0, 0.0],
    [0.02, 0.05, 0.07],  # the toe: min < 0.08
    [0.18, 0.18, 0.18],  # middle grey → 0.14
    [0.5, 0.3, 0.1],
    [0.76, 0.76, 0.76],  # the knee
    [1.0, 1.0, 1.0],  # → 1 − 0.24² / 0.44 = 0.869090…
    [4.0, 1.0, 0.25],  # deep in the shoulder, desaturated
    [100.0, 0.0, 0.0],
]


@pytest.mark.parametrize("rgb", CASES)
def test_neutral_is_the_khronos_definition(rgb):
    np.testing.assert_allclose(tone.neutral(np.array(rgb)), _pbr_neutral_reference(rgb), atol=1e-12)


def test_neutral_known_values_and_invariants():
    # reference: the equations by hand — grey 0.18 loses the 0.04 offset; white 1 →
    # 1 − 0.24² / (0.96 + 0.24 − 0.76)
    assert tone.neutral(np.array([0.18] * 3)) == pytest.approx([0.14] * 3)
    assert tone.neutral(np.array([1.0] * 3)) == pytest.approx([1 - 0.24**2 / 0.44] * 3)
    x = np.linspace(0, 50, 2001)[:, None].repeat(3, axis=1)
    y = tone.neutral(x)[:, 0]
    assert np.all(np.diff(y) >= 0) and y.max() < 1.0  # monotone, never reaches white
    assert tone.neutral(np.array([-1.0, 0.5, 0.5])).min() >= 0  # negatives clamp at 0


def _agx_reference(rgb):
    """Minimal AgX (B. Wrensch, "Minimal AgX Implementation", 2023), one colour at a time:
    the matrices as rows of v ↦ M v, written out from the post's column-major GLSL."""
    inset = [
        [0.842479062253094, 0.0784335999999992, 0.0792237451477643],
        [0.0423282422610123, 0.878468636469772, 0.0791661274605434],
        [0.0423756549057051, 0.0784336, 0.879142973793104],
    ]
    outset = [
        [1.19687900512017, -0.0980208811401368, -0.0990297440797205],
        [-0.0528968517574562, 1.15190312990417, -0.0989611768448433],
        [-0.0529716355144438, -0.0980434501171241, 1.15107367264116],
    ]
    lo, hi = -12.47393, 4.026069
    v = [max(float(c), 0.0) for c in rgb]
    v = [sum(row[k] * v[k] for k in range(3)) for row in inset]
    t = [(min(max(np.log2(max(c, 1e-10)), lo), hi) - lo) / (hi - lo) for c in v]
    poly = [
        15.5 * x**6
        - 40.14 * x**5
        + 31.96 * x**4
        - 6.868 * x**3
        + 0.4298 * x**2
        + 0.1191 * x
        - 0.00232
        for x in t
    ]
    out = [sum(row[k] * poly[k] for k in range(3)) for row in outset]
    return [min(max(max(c, 0.0) ** 2.2, 0.0), 1.0) for c in out]


@pytest.mark.parametrize("rgb", CASES)
def test_agx_is_the_minimal_agx_definition(rgb):
    np.testing.assert_allclose(tone.agx(np.array(rgb)), _agx_reference(rgb), atol=1e-12)


def test_agx_invariants():
    x = np.linspace(0, 50, 2001)[:, None].repeat(3, axis=1)
    y = tone.agx(x)[:, 0]
    assert np.all(np.diff(y) >= -1e-12) and y.max() <= 1.0
    # middle grey lands near the middle of the display range, as AgX's base look places it
    assert 0.1 < tone.agx(np.array([0.18] * 3))[0] < 0.3


def test_clip_and_reinhard():
    x = np.array([[-1.0, 0.5, 3.0]])
    np.testing.assert_allclose(tone.apply(x, "clip"), [[0.0, 0.5, 1.0]])
    np.testing.assert_allclose(tone.apply(x, "reinhard"), [[0.0, 1 / 3, 0.75]])
    with pytest.raises(ValueError, match="neutral"):
        tone.apply(x, "aces")


def test_metering_maps_the_log_average_to_middle_grey():
    # reference: a two-level image, log-average √(0.02 · 0.5) = 0.1 → stops log2(0.18 / 0.1)
    img = np.zeros((2, 2, 3))
    img[0] = 0.02
    img[1] = 0.5
    expected = np.log2(tone.KEY / np.sqrt((0.02 + tone.LOG_FLOOR) * (0.5 + tone.LOG_FLOOR)))
    assert tone.stops_for(img) == pytest.approx(expected, abs=0.005)
    weight = np.array([[0.0, 0.0], [1.0, 1.0]])  # the bright half alone
    assert tone.stops_for(img, weight) == pytest.approx(np.log2(0.18 / 0.5001), abs=0.005)
    assert tone.stops_for(img, np.zeros((2, 2))) == 0.0  # nothing metered
    # scaling the light by 2^k moves the stops by −k
    assert tone.stops_for(img * 8) == pytest.approx(tone.stops_for(img) - 3, abs=0.02)


@pytest.fixture(scope="module")
def sphere_and_light(tmp_path_factory):
    from prtar import data, lighting
    from prtar.lighting.envmap import downsample_equirect
    from tests.render import scenes

    root = tmp_path_factory.mktemp("tone")
    scenes.sphere_on_floor(radius=0.1, resolution=8, components=8, floor_count=16).save(
        root / "sphere.prtar"
    )
    env = downsample_equirect(lighting.read_environment(data.path("city.exr")), 4)
    lighting.from_environment(env, lobes=4).save(root / "city.light")
    return root / "sphere.prtar", root / "city.light"


def test_render_defaults_leave_exr_linear(sphere_and_light, tmp_path, capsys):
    # reference: the same render with --exposure 0, which writes the radiance as it is
    from prtar.cli import main
    from prtar.render.image import read_image_linear

    asset, light = sphere_and_light
    base = ["render", str(asset), "--light", str(light), "--size", "48x36"]
    base += ["--renderer", "numpy", "--samples", "1"]
    assert main([*base, "-o", str(tmp_path / "auto.exr")]) == 0
    assert "exposure auto" not in capsys.readouterr().err  # nothing metered for an EXR
    assert main([*base, "-o", str(tmp_path / "zero.exr"), "--exposure", "0"]) == 0
    auto, zero = (read_image_linear(tmp_path / f"{n}.exr") for n in ("auto", "zero"))
    np.testing.assert_array_equal(auto, zero)
    # a PNG is metered (the stops printed on one line) and tone-mapped
    assert main([*base, "-o", str(tmp_path / "auto.png")]) == 0
    lines = [line for line in capsys.readouterr().err.splitlines() if "exposure auto" in line]
    assert len(lines) == 1 and "stops" in lines[0]
    assert main([*base, "-o", str(tmp_path / "x.png"), "--exposure", "fast"]) == 2
    assert "auto or a number" in capsys.readouterr().err
