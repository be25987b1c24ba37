"""``prtar view`` and the GL display pass (the sRGB composite drawn into a window)."""

import os
import subprocess
import sys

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
