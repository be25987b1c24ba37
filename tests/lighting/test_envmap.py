import numpy as np
import pytest

from prtar import data
from prtar.errors import PrtarError
from prtar.lighting import envmap
from prtar.sg import grids

# reference: exact float32 storage (EXR ZIP is lossless) and RGBE's 8-bit mantissa (~1 %)
RGBE_TOLERANCE = 0.01
# bilinear reconstruction of a smooth (degree-1) field; error is O(h²)
SMOOTH_TOLERANCE = 3e-3


def test_sample_maps_load():
    for name in data.HDRIS:
        env = envmap.read_environment(data.path(f"{name}.exr"))
        assert env.shape == (256, 512, 3) and env.dtype == np.float32
        assert np.all(np.isfinite(env)) and env.min() >= 0.0 and env.max() > 1.0


def test_exr_round_trip(tmp_path, rng):
    env = rng.uniform(0, 50, (8, 16, 3)).astype(np.float32)
    envmap.write_environment(tmp_path / "a.exr", env)
    np.testing.assert_array_equal(envmap.read_environment(tmp_path / "a.exr"), env)


def test_hdr_and_png(tmp_path, rng):
    import cv2

    env = rng.uniform(0.1, 20, (8, 16, 3)).astype(np.float32)
    cv2.imwrite(str(tmp_path / "a.hdr"), env[..., ::-1])
    got = envmap.read_environment(tmp_path / "a.hdr")
    # RGBE shares one exponent per pixel: the error is relative to the pixel's largest channel
    assert np.all(np.abs(got - env) <= RGBE_TOLERANCE * env.max(axis=2, keepdims=True))
    cv2.imwrite(str(tmp_path / "a.png"), np.full((4, 8, 3), 128, np.uint8))
    # reference: IEC 61966-2-1, ((128/255 + 0.055)/1.055)^2.4 = 0.21586
    np.testing.assert_allclose(envmap.read_environment(tmp_path / "a.png"), 0.21586, atol=1e-4)


@pytest.mark.parametrize(
    "case", ["corrupt", "nan", "negative", "aspect", "missing", "suffix", "empty"]
)
def test_bad_files(tmp_path, case):
    path = tmp_path / "bad.exr"
    good = np.ones((8, 16, 3), np.float32)
    if case == "corrupt":
        path.write_bytes(data.path("city.exr").read_bytes()[:2000])
    elif case == "nan":
        good[2, 3, 1] = np.nan
        envmap.write_environment(path, good)
    elif case == "negative":
        envmap.write_environment(path, -good)
    elif case == "aspect":
        envmap.write_environment(path, np.ones((8, 8, 3), np.float32))
    elif case == "suffix":
        path = tmp_path / "bad.tiff"
        path.write_bytes(b"x")
    elif case == "empty":
        path.write_bytes(b"")
    with pytest.raises(PrtarError) as err:
        envmap.read_environment(path)
    assert str(path) in str(err.value) and "\n" not in str(err.value)


def test_ringing_is_clamped_with_one_warning():
    from prtar.errors import PrtarWarning

    env = np.ones((4, 8, 3), np.float32)
    env[0, 0, 0] = -2.0  # 2 / 95 = 2.1 % of the positive energy, as studio-like DWAB ringing
    with pytest.warns(PrtarWarning, match=r"2\.105% of the positive energy") as record:
        assert envmap.validate_radiance(env, "ring.exr").min() == 0.0
    assert len(record) == 1 and "ring.exr" in str(record[0].message)


@pytest.mark.parametrize("name", ["city.exr", "studio.exr", "sunset.exr"])
def test_the_bundled_maps_load_in_silence_and_a_copy_of_one_warns(name, tmp_path):
    import shutil
    import warnings

    from prtar.errors import PrtarWarning

    bundled = data.path(name)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # any warning at all fails
        image = envmap.read_environment(bundled)
    assert image.min() >= 0.0
    # the same file as a user's own: clamped the same, and said so when it rings
    copy = tmp_path / name
    shutil.copyfile(bundled, copy)
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        again = envmap.read_environment(copy)
    np.testing.assert_array_equal(again, image)
    raw = envmap._read_exr(bundled)
    rings = [w for w in record if issubclass(w.category, PrtarWarning)]
    if (raw < 0).any() and -raw[raw < 0].sum() / raw[raw > 0].sum() > envmap.NEGATIVE_ENERGY_QUIET:
        assert len(rings) == 1 and "compression ringing" in str(rings[0].message)
    else:
        assert not rings
    if name == "studio.exr":
        assert rings  # the map whose ringing a user saw: the test checks both sides


@pytest.mark.parametrize(
    ("case", "message"),
    [("black", "holds no light"), ("negative", "holds no light"), ("mostly", "energy is negative")],
)
def test_what_is_not_radiance_is_refused(case, message):
    env = {"black": np.zeros((4, 8, 3)), "negative": -np.ones((4, 8, 3))}.get(case)
    if env is None:
        env = -np.ones((4, 8, 3))
        env[:, :2] = 1.0  # a quarter positive: three quarters of the energy negative
    with pytest.raises(PrtarError, match=message) as err:
        envmap.validate_radiance(env, "x.exr")
    assert str(err.value).startswith("x.exr: ") and "\n" not in str(err.value)


def test_downsample_preserves_energy(rng):
    env = rng.uniform(0, 5, (32, 64, 3)).astype(np.float32)
    small = envmap.downsample_equirect(env, 4)
    energy = lambda e: np.sum(e * grids.equirect_solid_angles(*e.shape[:2])[..., None], (0, 1))  # noqa: E731
    np.testing.assert_allclose(energy(small), energy(env), rtol=1e-5)


def _linear_field(d):
    return 2.0 + d @ np.array([[0.5, 0.1, 0.0], [0.2, -0.3, 0.4], [0.1, 0.2, -0.6]])


def test_equirect_cube_resampling():
    # A degree-1 field is reproduced by bilinear lookup up to O(h²), across faces and poles.
    env = _linear_field(grids.equirect_directions(64, 128)).astype(np.float32)
    cube = envmap.equirect_to_cube(env, 32)
    np.testing.assert_allclose(
        cube, _linear_field(grids.cube_directions(32)), atol=SMOOTH_TOLERANCE
    )
    d = grids.equirect_directions(40, 80)
    np.testing.assert_allclose(
        envmap.cube_to_equirect(cube, 40, 80), _linear_field(d), atol=SMOOTH_TOLERANCE
    )

    # exact at pixel centres
    np.testing.assert_allclose(
        envmap.sample_equirect(env, grids.equirect_directions(64, 128)), env, atol=1e-5
    )


def test_cube_lookup_converges_across_seams(rng):
    # Bilinear lookup in face coordinates, seamless across edges and corners: the worst error
    # must shrink with resolution (measured 2.0e-3 → 8.5e-4 from R = 32 to 64; the typical
    # error falls 4× as O(h²), the three-face corners about 2.4×).
    d = rng.normal(size=(20000, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    errors = []
    for r in (32, 64):
        cube = _linear_field(grids.cube_directions(r)).astype(np.float32)
        errors.append(np.abs(envmap.sample_cube(cube, d) - _linear_field(d)).max())
    assert errors[0] < SMOOTH_TOLERANCE and errors[1] < errors[0] / 2
