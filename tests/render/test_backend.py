"""``prtar.render.backend``: one renderer interface over numpy and GL, and the one "GL, else
numpy" rule. Reference values: ``reference.render`` itself (the numpy renderer must be it,
pixel for pixel), and the GL = numpy tolerance of tests/render/test_gl.py."""

from __future__ import annotations

import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.render import backend, reference
from prtar.render.camera import Camera
from prtar.render.frame import Frame
from tests.render.test_gl import REL_MEAN_TOL, _light, _materials, _scene

W, H = 40, 30


def _camera(scene):
    lo, hi = scene.vertices.min(axis=0), scene.vertices.max(axis=0)
    return Camera.orbit(35, 30, 0.7, target=(lo + hi) / 2, width=W, height=H)


def test_the_numpy_renderer_is_the_reference():
    scene, light, material = _scene(), _light(), _materials()["ggx"]
    renderer, why = backend.open_renderer(scene, light, material, W, H, "numpy", samples=4)
    assert isinstance(renderer, backend.NumpyRenderer) and why == "numpy requested"
    assert isinstance(renderer, backend.Renderer)
    camera = _camera(scene)
    frame = renderer.render(camera)
    expected = reference.render(scene, light, material, camera, samples=2)
    assert isinstance(frame, Frame) and frame.keys() == ["color", "alpha", "floor_ratio"]
    for key, image in expected.items():
        np.testing.assert_array_equal(frame[key], image)


def test_a_frame_reads_as_the_dict_it_replaces():
    color, alpha, ratio = np.zeros((2, 3, 3)), np.ones((2, 3)), np.ones((2, 3, 3))
    frame = Frame(color, alpha, ratio)
    assert dict(frame.items()).keys() == {"color", "alpha", "floor_ratio"}
    assert "alpha" in frame and "diffuse" not in frame
    assert frame["alpha"] is alpha
    with pytest.raises(KeyError):
        frame["colour"]


def test_a_bad_kind_is_one_line():
    scene, light, material = _scene(), _light(), _materials()["ggx"]
    with pytest.raises(PrtarError, match="renderer must be one of auto, gl, numpy"):
        backend.open_renderer(scene, light, material, W, H, "vulkan")


@pytest.mark.gl
def test_auto_opens_gl_where_it_runs_and_both_draw_the_same():
    scene, light, material = _scene(), _light(), _materials()["blinn-phong"]
    try:
        gl, why = backend.open_renderer(scene, light, material, W, H, "gl", samples=0)
    except PrtarError as exc:
        pytest.skip(f"no GL here: {exc}")
    numpy_, _ = backend.open_renderer(scene, light, material, W, H, "numpy", samples=1)
    assert why is None and gl.name == "gl" and isinstance(gl, backend.Renderer)
    camera = _camera(scene)
    with gl:
        a = gl.render(camera)
    b = numpy_.render(camera)
    inside = (a.alpha > 0.999) & (b.alpha > 0.999)
    assert inside.sum() > 100
    rel = np.abs(a.color[inside] - b.color[inside]).mean() / b.color[inside].mean()
    assert rel < REL_MEAN_TOL
