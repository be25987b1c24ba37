import numpy as np

from prtar import data
from prtar.cli import main
from prtar.lighting import envmap, load


def test_light_on_a_sample_map(tmp_path, capsys):
    out = tmp_path / "city.npz"
    preview = tmp_path / "city.png"
    assert (
        main(["light", str(data.path("city.exr")), "-o", str(out), "--preview", str(preview)]) == 0
    )
    text = capsys.readouterr().out
    light = load(out)
    assert f"{len(light.lobes)} SG lobes" in text and "SH-L2" in text
    # off a terminal (captured) the fit is one progress line when it finishes
    assert text.splitlines()[0].startswith("prtar light: building the light (fit + prefilter) done")
    assert 1 <= len(light.lobes) <= 16  # the count chosen by fit error
    # the summary's claim, re-checked from the file: SG beats SH-L2 on irradiance, and the
    # SH residual only helps
    assert light.source["irradiance_error_sg"] <= light.source["irradiance_error_sh2"]
    assert light.source["irradiance_error_hybrid"] <= light.source["irradiance_error_sg"]
    assert light.residual_sh is not None and light.residual_sh.shape == (9, 3)
    import cv2

    assert cv2.imread(str(preview)).shape[1] > 3 * cv2.imread(str(preview)).shape[0]


def test_light_on_a_fisheye_frame(tmp_path, capsys):
    from prtar.lighting import environment_to_fisheye

    env = envmap.resample_equirect(envmap.read_environment(data.path("studio.exr")), 64)
    frame = tmp_path / "frame.exr"
    envmap.write_environment(frame, environment_to_fisheye(env, size=(320, 240)))
    args = ["light", str(frame), "-o", str(tmp_path / "f.npz"), "--fisheye-input", "--lobes", "5"]
    assert main([*args, "--rotation", "0", "0", "30", "--floor-albedo", "0.2"]) == 0
    assert "5 SG lobes" in capsys.readouterr().out


def test_light_fails_cleanly(tmp_path, capsys):
    bad = tmp_path / "bad.exr"
    bad.write_bytes(data.path("city.exr").read_bytes()[:1000])
    assert main(["light", str(bad), "-o", str(tmp_path / "x.npz")]) == 2
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert err.startswith("prtar light: error:") and str(bad) in err
    assert not (tmp_path / "x.npz").exists()
    nan = tmp_path / "nan.exr"
    envmap.write_environment(nan, np.full((8, 16, 3), np.nan, np.float32))
    assert main(["light", str(nan), "-o", str(tmp_path / "x.npz")]) == 2


def test_light_from_bracketed_fisheye_exposures(tmp_path, capsys):
    import cv2

    from prtar.lighting import environment_to_fisheye

    env = envmap.resample_equirect(envmap.read_environment(data.path("city.exr")), 64)
    frame = environment_to_fisheye(env, size=(320, 240))
    times = [1 / 16, 1 / 4, 1.0]
    paths = []
    for i, t in enumerate(times):
        ldr = (np.clip(frame * t, 0, 1) ** (1 / 2.2) * 255).astype(np.uint8)
        paths.append(str(tmp_path / f"e{i}.png"))
        cv2.imwrite(paths[-1], ldr[..., ::-1])
    out = tmp_path / "hdr.npz"
    args = ["light", *paths, "-o", str(out), "--exposures", *map(str, times), "--detect-circle"]
    assert main(args) == 0
    assert "saturated in every exposure" in capsys.readouterr().out
    assert load(out).source["exposures"][2][1] == 1.0
    assert main(["light", *paths, "-o", str(out), "--exposures", "0.1"]) == 2
