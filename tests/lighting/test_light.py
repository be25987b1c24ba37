import json

import numpy as np
import pytest

import prtar.lighting as lighting
from prtar import data
from prtar.errors import PrtarError
from prtar.lighting import envmap, fit, light, prefilter
from prtar.sg import grids
from prtar.sg.core import SGArray

# a light cut to a lobe budget: its hybrid irradiance error may grow by at most this much
BUDGET_IRRADIANCE_SLACK = 0.01


@pytest.fixture(scope="module")
def small_light():
    env = envmap.resample_equirect(envmap.read_environment(data.path("sunset.exr")), 64)
    return lighting.from_environment(env, lobes=6, source={"input": "sunset.exr"})


def test_contract(small_light):
    lt = small_light
    assert isinstance(lt.lobes, SGArray) and len(lt.lobes) == 6
    assert lt.lobes.amplitude.shape == (6, 3)
    np.testing.assert_array_equal(lt.sharpness_levels, prefilter.SHARPNESS_LEVELS)
    assert len(lt.prefiltered_levels) == 7
    assert all(level.dtype == np.float32 for level in lt.prefiltered_levels)
    assert lt.environment.shape == (64, 128, 3)
    n = grids.fibonacci_directions(30)
    assert lt.irradiance(n).shape == (30, 3)
    assert lt.specular(n, np.full(30, 100.0)).shape == (30, 3)
    # reference: brute-force quadrature of the map (the SG fit must track it)
    ref = fit.map_irradiance(lt.environment, n)
    assert fit.relative_rms(lt.irradiance(n), ref) < 0.05


def test_save_load_round_trip(small_light, tmp_path):
    path = tmp_path / "sunset.light.npz"
    small_light.save(path)
    back = light.load(path)
    np.testing.assert_array_equal(back.lobes.axes, small_light.lobes.axes)
    np.testing.assert_array_equal(back.lobes.amplitude, small_light.lobes.amplitude)
    for a, b in zip(back.prefiltered_levels, small_light.prefiltered_levels, strict=True):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(back.environment, small_light.environment)
    assert back.source["input"] == "sunset.exr"


def test_bad_light_files(small_light, tmp_path):
    path = tmp_path / "a.npz"
    small_light.save(path)
    with np.load(path) as z:
        arrays = dict(z)
    manifest = json.loads(str(arrays["manifest"]))
    manifest["version"] = 99
    arrays["manifest"] = np.array(json.dumps(manifest))
    np.savez(tmp_path / "v99.npz", **arrays)
    with pytest.raises(PrtarError, match="version 99"):
        light.load(tmp_path / "v99.npz")
    # a version-1 file read its HDRI mirrored: refused, with what to do about it
    manifest["version"] = 1
    arrays["manifest"] = np.array(json.dumps(manifest))
    np.savez(tmp_path / "v1.npz", **arrays)
    with pytest.raises(PrtarError, match="run `prtar light` again") as err:
        light.load(tmp_path / "v1.npz")
    assert "\n" not in str(err.value)
    (tmp_path / "corrupt.npz").write_bytes(path.read_bytes()[:500])
    with pytest.raises(PrtarError, match="corrupt"):
        light.load(tmp_path / "corrupt.npz")
    with pytest.raises(PrtarError):
        light.load(tmp_path / "missing.npz")


def test_warm_start_from_previous_light(small_light):
    env = np.roll(small_light.environment, 2, axis=1)
    warm = lighting.from_environment(env, previous=small_light)
    assert len(warm.lobes) == len(small_light.lobes)
    assert warm.source["fit_iterations"] <= fit.WARM_ITERATIONS


def test_from_fisheye_file(tmp_path):
    env = envmap.resample_equirect(envmap.read_environment(data.path("city.exr")), 64)
    image = lighting.environment_to_fisheye(env, size=(320, 240))
    envmap.write_environment(tmp_path / "fe.exr", image)  # any (h, w, 3) EXR
    lt = lighting.from_file(tmp_path / "fe.exr", fisheye=True, detect=True, floor_albedo=0.3)
    assert lt.source["fisheye"] and lt.environment.shape[1] == 2 * lt.environment.shape[0]
    with pytest.raises(PrtarError, match="--fisheye"):
        lighting.from_file(tmp_path / "fe.exr")


def test_lobe_budget_keeps_lamps_and_energy():
    env = envmap.resample_equirect(envmap.read_environment(data.path("studio.exr")), 64)
    light = lighting.from_environment(env)
    lamps = light.source["lamp_lobes"]
    budget = max(lamps + 1, len(light.lobes) - 3)
    limited = light.limited(budget)
    assert len(limited.lobes) == budget
    np.testing.assert_array_equal(limited.lobes.axes[:lamps], light.lobes.axes[:lamps])
    # the hybrid irradiance barely changes: the dropped lobes live on in the SH residual
    # (reference: the full light's own hybrid irradiance; brute force below)
    n = grids.fibonacci_directions(300)
    reference = fit.map_irradiance(env, n)
    full = fit.relative_rms(light.irradiance(n), reference)
    cut = fit.relative_rms(limited.irradiance(n), reference)
    lobes_only = fit.relative_rms(limited.irradiance(n, hybrid=False), reference)
    assert cut < lobes_only and cut < full + BUDGET_IRRADIANCE_SLACK
    assert light.limited(len(light.lobes)) is light
