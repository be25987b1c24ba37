"""``prtar view`` and the GL display pass (the sRGB composite drawn into a window)."""

import os
import subprocess
import sys
import time

import numpy as np
import pytest

from tests.render.test_gl import (  # noqa: F401  (module fixtures)
    SIZE,
    _materials,
    camera,
    ctx,
    light,
    scene,
)

#: display pass vs the numpy composite + sRGB encoding: 8-bit rounding (one code value).
SRGB_TOL = 1.0 / 255.0 + 1e-6


def test_view_without_display_is_one_line_error(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    out = subprocess.run(
        [sys.executable, "-m", "prtar", "view", str(tmp_path / "a.npz"), "--light", "l.exr"],
        capture_output=True,
        text=True,
        env=env,
    )
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "display" in lines[0] and "Traceback" not in out.stderr


@pytest.mark.gl
def test_display_pass_is_the_srgb_composite(ctx, scene, light, camera):  # noqa: F811
    from prtar.render import image
    from prtar.render.composite import composite
    from prtar.render.gl import GLRenderer

    renderer = GLRenderer(scene, light, _materials()["ggx"], *SIZE, samples=0, ctx=ctx)
    out = renderer.render(camera)
    target = ctx.simple_framebuffer(SIZE, components=4)
    target.use()
    grey, exposure = 0.4, 1.5
    renderer.display((0, 0, *SIZE), background=(grey,) * 3, exposure=exposure)
    shown = np.frombuffer(target.read(components=3), np.uint8).reshape(SIZE[1], SIZE[0], 3)
    shown = shown[::-1] / 255.0  # a window's row 0 is its bottom row
    renderer.release()
    # reference: prtar.render.composite (linear) then prtar.render.image.linear_to_srgb
    background = np.full((SIZE[1], SIZE[0], 3), grey, np.float32)
    linear = composite(background, out["color"], out["alpha"], out["floor_ratio"])
    expected = image.linear_to_srgb(exposure * linear)
    assert np.abs(shown - expected).max() <= SRGB_TOL
    assert (out["floor_ratio"] < 0.9).any(), "the composite must show the floor shadow"


@pytest.mark.gl
@pytest.mark.parametrize("operator", ["neutral", "agx", "clip", "reinhard"])
def test_display_pass_tone_maps_as_numpy(ctx, scene, light, camera, operator):  # noqa: F811
    # reference: prtar.render.image.to_srgb8 (numpy) on the same composite; exposures from
    # dark to deep in the shoulder, so every branch of each curve is drawn
    from prtar.render import image
    from prtar.render.composite import composite
    from prtar.render.gl import GLRenderer

    renderer = GLRenderer(scene, light, _materials()["ggx"], *SIZE, samples=0, ctx=ctx)
    out = renderer.render(camera)
    target = ctx.simple_framebuffer(SIZE, components=4)
    target.use()
    grey = 0.4
    background = np.full((SIZE[1], SIZE[0], 3), grey, np.float32)
    linear = composite(background, out["color"], out["alpha"], out["floor_ratio"])
    renderer.display_pass.operator = operator
    worst = 0
    for stops in (-3.0, 0.0, 1.5, 4.0):
        renderer.display((0, 0, *SIZE), background=(grey,) * 3, exposure=2.0**stops)
        shown = np.frombuffer(target.read(components=3), np.uint8).reshape(SIZE[1], SIZE[0], 3)
        expected = image.to_srgb8(linear, stops, operator)
        worst = max(worst, int(np.abs(shown[::-1].astype(int) - expected).max()))
    renderer.release()
    assert worst <= 1, f"{operator}: GLSL and numpy differ by {worst} of 255"


def _expected_window(renderer, view, grey: float) -> np.ndarray:
    """What the view's window shows of ``renderer``'s frame: the composite over the grey
    floor, tone-mapped by the view's default (PBR Neutral) and sRGB-encoded
    (prtar.render.composite, tone.neutral, then image.linear_to_srgb), in [0, 1]."""
    from prtar.render import image, tone
    from prtar.render.composite import composite

    out = renderer.render(view)
    background = np.full((view.height, view.width, 3), grey, np.float32)
    linear = composite(background, out["color"], out["alpha"], out["floor_ratio"])
    return image.linear_to_srgb(tone.neutral(linear))


@pytest.mark.gl
@pytest.mark.slow
def test_view_window_rests_on_the_anti_aliased_frame(display, scene, light, ctx, tmp_path):  # noqa: F811
    # reference: the same camera rendered headless by GLRenderer with its defaults (prtar
    # render's settings), composited and sRGB-encoded in numpy; the interactive frame (no AA on
    # llvmpipe) is the wrong answer the window must have left behind once it rests
    from prtar.cli._load import asset_material
    from prtar.cli.view import Orbit
    from prtar.render import settings
    from prtar.render.gl import GLRenderer
    from prtar.render.gl.renderer import is_software
    from tests.x11 import photograph, quit_app, wait_for_title, wait_for_window, x

    if not is_software(ctx):
        pytest.skip("the interactive settings differ from the still's only on a software GL")
    w, h, fov, grey = 160, 120, 40.0, 0.5
    scene.save(tmp_path / "a.prtar")
    light.save(tmp_path / "l.light")
    argv = [sys.executable, "-m", "prtar", "view", str(tmp_path / "a.prtar")]
    argv += ["--light", str(tmp_path / "l.light"), "--size", f"{w}x{h}", "--still", "0.3"]
    argv += ["--exposure", "0"]  # the default operator (PBR Neutral) at a fixed exposure
    env = {**os.environ, "DISPLAY": display}
    app = subprocess.Popen(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    shots = []
    try:
        wid = wait_for_window(display, app, "prtar view")
        wait_for_title(display, wid, "still")
        shots.append(photograph(display, wid))
        # drag 40 pixels to the right: the orbit turns 0.4° a pixel, then rests on a new still
        x(display, "xdotool", "mousemove", "--window", wid, str(w // 2), str(h // 2))
        x(display, "xdotool", "mousedown", "1")
        x(display, "xdotool", "mousemove", "--window", wid, str(w // 2 + 40), str(h // 2))
        x(display, "xdotool", "mouseup", "1")
        time.sleep(1.5)
        wait_for_title(display, wid, "still")
        shots.append(photograph(display, wid))
        out, err = quit_app(display, wid, app)
    finally:
        if app.poll() is None:
            app.kill()
    assert app.returncode == 0, err.decode()
    material = asset_material(scene, None)
    # the window's floor: its grey, which is also the floor's albedo by default (global
    # illumination, --floor-albedo auto)
    still = GLRenderer(scene, light, material, w, h, ctx=ctx, floor_albedo=grey)
    moving = settings.CPU_INTERACTIVE
    fast = GLRenderer(
        scene, light, material, w, h, ctx=ctx, shading=moving.shading, sampling=moving.sampling,
        floor_albedo=grey,
    )  # fmt: skip
    orbit = Orbit.framing(scene, w, h, fov)
    for k, shot in enumerate(shots):
        view = orbit.camera(w, h, fov)
        assert shot.shape == (h, w, 3)
        shown = shot / 255.0
        err_still = np.abs(shown - _expected_window(still, view, grey))
        err_fast = np.abs(shown - _expected_window(fast, view, grey))
        assert err_still.max() <= SRGB_TOL, (k, err_still.max())
        assert err_fast.max() > 20 * SRGB_TOL, (k, err_fast.max())  # it did leave it behind
        orbit.azimuth -= 0.4 * 40
    still.release()
    fast.release()
