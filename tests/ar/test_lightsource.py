import numpy as np
import pytest

from prtar.ar import lightsource, scene
from prtar.errors import PrtarError
from prtar.sg import grids


def _blob(axis, height=64):
    d = grids.equirect_directions(height, 2 * height)
    return np.repeat(np.exp(40.0 * (d @ axis - 1.0))[..., None], 3, axis=2).astype(np.float32)


def test_rotate_environment_moves_the_light_with_the_frame():
    # reference: a lobe at marker +X, seen from a local frame turned +90° about Z
    # (local +X = marker +Y), lies along local −Y.
    env = _blob(np.array([1.0, 0, 0]))
    turn = np.array([[0.0, 1, 0], [-1, 0, 0], [0, 0, 1]])  # marker → local
    out = lightsource.rotate_environment(env, turn)
    d = grids.equirect_directions(*out.shape[:2])
    peak = d.reshape(-1, 3)[np.argmax(out[..., 0])]
    np.testing.assert_allclose(peak, [0, -1, 0], atol=0.05)
    assert lightsource.rotate_environment(env, np.eye(3)) is not None


def test_lens_arguments_from_the_scene(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text(
        "[light]\nkind = 'image'\npath = 'f.jpg'\n"
        "[light.lens]\nmodel = 'equisolid'\nfov_deg = 190\ncentre = [10, 20]\nradius = 300\n"
    )
    s = scene.load(p)
    assert lightsource.lens_arguments(s.light.lens) == {
        "lens": "equisolid",
        "fov": 190.0,
        "center": (10, 20),
        "radius": 300.0,
    }
    with pytest.raises(PrtarError, match="not found"):
        lightsource.build_light(s)  # f.jpg does not exist


@pytest.mark.parametrize("threaded", [True, False])
def test_light_feed_follows_a_fisheye_video(tmp_path, threaded):
    """Three fisheye frames of a light from +X, then three from −X: the feed's light ends
    where the last frame's own fit is (reference: the same fit of that frame alone)."""
    import time

    from prtar.ar.compose import linear_to_srgb8, srgb8_to_linear
    from prtar.ar.video import FrameSource, VideoWriter
    from prtar.lighting.fisheye import environment_to_fisheye
    from prtar.lighting.light import LIVE_WORKING_HEIGHT, from_environment

    video = tmp_path / "fisheye.mp4"
    frames = []
    for axis in [[0.8, 0, 0.6]] * 3 + [[-0.8, 0, 0.6]] * 3:
        env = 0.05 + 0.5 * _blob(np.array(axis))
        fish = environment_to_fisheye(env, fov=185.0, size=(128, 128))
        frames.append(linear_to_srgb8(fish))
    with VideoWriter(video, 30.0, (128, 128)) as w:
        for f in frames:
            w.write(f)
    p = tmp_path / "s.toml"
    p.write_text(f"[light]\nkind = 'video'\npath = '{video}'\nlobes = 4\n")
    s = scene.load(p)
    light, feed = lightsource.build_light(s, threaded=threaded)
    assert feed is not None
    seen = 0
    for k in range(200):
        seen += feed.poll(k / 30.0) is not None
        if feed.feed is None and (threaded is False or not feed._thread.is_alive()):
            break
        time.sleep(0.02 if threaded else 0)
    seen += feed.poll(10.0) is not None
    feed.close()
    assert seen >= 1 and feed.updates >= 1
    last = list(FrameSource(video))[-1][2]
    env = lightsource.fisheye_environment(srgb8_to_linear(last), s)
    reference = from_environment(env, lobes=4, working_height=LIVE_WORKING_HEIGHT)
    up = np.array([[0.0, 0, 1], [-0.8, 0, 0.6], [0.8, 0, 0.6]])
    got, want = feed.light.irradiance(up), reference.irradiance(up)
    # a warm-started fit against a cold one of the same map: the irradiance agrees closely
    np.testing.assert_allclose(got, want, rtol=0.03)
    first = from_environment(
        lightsource.fisheye_environment(srgb8_to_linear(frames[0]), s), lobes=4
    ).irradiance(up)
    assert got[1, 0] > 1.3 * first[1, 0]  # the light moved to −X (measured ×1.5)


def test_a_still_light_is_kept_on_disk_and_read_back_whole(tmp_path, monkeypatch):
    # a new process with the same map gets the same Light from prtar.cache, no fit
    from prtar.lighting import fit

    monkeypatch.setenv("PRTAR_CACHE", str(tmp_path / "cache"))
    env = 0.05 + 0.5 * _blob(np.array([0.6, 0.0, 0.8]))
    built = lightsource.cached_light(env, 4, {"kind": "environment"})
    assert "cache" not in built.source
    assert len(list((tmp_path / "cache").glob("light-*.light"))) == 1

    def no_fit(*args, **kwargs):
        raise AssertionError("the cached light was fitted again")

    monkeypatch.setattr(fit, "fit_sg", no_fit)
    read = lightsource.cached_light(env, 4, {"kind": "environment"})
    assert read.source["cache"].endswith(".light")
    np.testing.assert_array_equal(read.lobes.axes, built.lobes.axes)
    np.testing.assert_array_equal(read.lobes.amplitude, built.lobes.amplitude)
    for a, b in zip(read.prefiltered_levels, built.prefiltered_levels, strict=True):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(read.residual_sh, built.residual_sh)
    with pytest.raises(AssertionError, match="fitted again"):  # another map is fitted
        lightsource.cached_light(env * 2, 4, {"kind": "environment"})
