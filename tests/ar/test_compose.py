"""The GL composite pass against the numpy composite (``prtar.render.composite``)."""

import numpy as np
import pytest

from prtar.ar import compose, scene
from prtar.errors import PrtarError

# GL encodes sRGB with the exact formula and rounds to 8 bits; numpy goes through a
# 4096-level table: the two differ by at most one level (measured max 1)
MAX_LEVELS = 1


@pytest.mark.gl
def test_gl_composite_pass_matches_the_numpy_composite(sequence, ar_inputs):
    from prtar import visibility
    from prtar.ar.session import load_material
    from prtar.lighting.light import load

    d = ar_inputs[0]
    sc = scene.load(d / "scene.toml")
    asset = visibility.load(d / "sphere.prtar")
    light = load(d / "sky.light")
    args = (asset, load_material(sc, asset), light, *sequence.size, sequence.camera_matrix)
    exposure = np.array([0.9, 1.0, 1.2]) * sc.exposure  # per channel, like a measured one
    out = {}
    for gl_composite in (True, False):
        try:
            c = compose.Compositor(*args, 1.0, "gl", 4, gl_composite=gl_composite)
        except PrtarError as exc:
            pytest.skip(f"no GL here: {exc}")
        pose = sequence.marker_to_camera[0]
        out[gl_composite] = [
            c.frame(sequence.frames[0], pose, exposure, shadow).astype(int)
            for shadow in (True, False)
        ]
        c.release()
    for a, b in zip(out[True], out[False], strict=True):
        assert np.abs(a - b).max() <= MAX_LEVELS
    drawn = np.abs(out[True][0] - sequence.frames[0]).max(axis=2) > 30
    assert drawn.sum() > 500  # the sphere is there
