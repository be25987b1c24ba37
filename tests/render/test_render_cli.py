"""``prtar render``: the real command on a small asset, and its one-line errors."""

import numpy as np
import pytest

from prtar.cli import main
from tests.render import scenes


@pytest.fixture(scope="module")
def asset_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("render") / "sphere.npz"
    scenes.sphere_on_floor(radius=0.1, resolution=8, components=8, floor_count=16).save(path)
    return path


@pytest.fixture(scope="module")
def light_file(tmp_path_factory):
    from prtar import data, lighting
    from prtar.lighting.envmap import downsample_equirect

    path = tmp_path_factory.mktemp("render") / "city.npz"
    env = downsample_equirect(lighting.read_environment(data.path("city.exr")), 4)  # 64 × 128
    lighting.from_environment(env, lobes=4).save(path)
    return path


def test_render_numpy_png_and_composite(asset_file, light_file, tmp_path, capsys):
    from prtar.render.image import read_image_linear, write_image

    out = tmp_path / "a.png"
    code = main(
        [
            "render",
            str(asset_file),
            "--light",
            str(light_file),
            "-o",
            str(out),
            "--size",
            "48x36",
            "--renderer",
            "numpy",
            "--camera",
            "orbit:30,30,0.9",
            "--aa-samples",
            "1",
        ]
    )
    assert code == 0 and out.is_file()
    assert "renderer numpy" in capsys.readouterr().err
    img = read_image_linear(out)
    assert img.shape == (36, 48, 3) and img.max() > 0.05  # something lit was drawn
    # over a grey background: the floor around the object stays grey, its shadow is darker
    bg = tmp_path / "bg.exr"
    write_image(bg, np.full((36, 48, 3), 0.5, np.float32))
    comp = tmp_path / "c.exr"
    code = main(
        [
            "render",
            str(asset_file),
            "--light",
            str(light_file),
            "-o",
            str(comp),
            "--size",
            "48x36",
            "--renderer",
            "numpy",
            "--camera",
            "orbit:30,30,0.9",
            "--background",
            str(bg),
            "--quiet",
        ]
    )
    assert code == 0
    c = read_image_linear(comp)
    corner = c[0, 0]  # far floor or sky: background untouched
    np.testing.assert_allclose(corner, 0.5, atol=2e-3)
    assert c.min() < 0.45  # a shadow or a darker object somewhere


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--size", "64by48"], "--size"),
        (["--camera", "orbit:1"], "--camera"),
        (["--camera", "pinhole:1,2"], "--camera"),
        (["--pose", "p.json"], "--pose and --calib"),
        (["--aa-samples", "0"], "--aa-samples"),
        (["--refine", "-1"], "--refine"),
        (["--refine", "nan"], "--refine"),
    ],
)
def test_render_bad_options(asset_file, tmp_path, capsys, extra, message):
    code = main(
        [
            "render",
            str(asset_file),
            "--light",
            str(tmp_path / "none.light"),
            "-o",
            str(tmp_path / "x.png"),
            *extra,
        ]
    )
    assert code == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_render_missing_asset(tmp_path, capsys):
    code = main(["render", str(tmp_path / "no.npz"), "--light", "x", "-o", str(tmp_path / "y.png")])
    assert code == 2
    assert "no.npz" in capsys.readouterr().err


def test_render_refuses_a_mesh_with_a_hint(tmp_path, capsys):
    from prtar import data

    code = main(
        ["render", str(data.path("bunny.glb")), "--light", "x", "-o", str(tmp_path / "y.png")]
    )
    assert code == 2
    assert "prtar precompute" in capsys.readouterr().err


@pytest.mark.gl
def test_render_gl_refine_option(asset_file, light_file, tmp_path):
    """``--refine 0`` turns the GL renderer's adaptive supersampling off; by default (and with
    a threshold) the frame differs from it only on the pixels it refined (the sphere's rim and
    highlight), with the same mean colour."""
    from prtar.render.gl import create_context
    from prtar.render.image import read_image_linear

    try:
        create_context().release()
    except Exception as exc:  # pragma: no cover - no EGL here
        pytest.skip(f"no GL context: {exc}")
    images = {}
    for name, extra in (("default", []), ("off", ["--refine", "0"]), ("t", ["--refine", "0.3"])):
        out = tmp_path / f"{name}.exr"
        args = ["render", str(asset_file), "--light", str(light_file), "-o", str(out)]
        args += ["--size", "64x48", "--renderer", "gl", "--camera", "orbit:30,30,0.9"]
        assert main([*args, "--quiet", *extra]) == 0
        images[name] = read_image_linear(out)
    for name in ("default", "t"):
        changed = np.abs(images[name] - images["off"]).max(axis=-1) > 1e-6
        assert 0 < changed.mean() < 0.5, (name, changed.mean())
        np.testing.assert_allclose(images[name].mean(), images["off"].mean(), rtol=0.02)
