"""Render-test fixtures: one test body through both renderers and every named preset.

As Mitsuba's ``variants_*`` fixtures run a test once per variant, ``preset`` runs it once per
named preset of ``prtar.render.settings`` (:data:`PRESETS`) and ``renderer`` once per
backend (:data:`RENDERERS`: the numpy reference and the GL renderer, through
``backend.open_renderer``), so a test taking both runs for every pair::

    def test_something(renderer, scene, light, camera):
        frame = renderer.render(scene, light, material, camera)
        expected = renderer.reference(scene, light, material, camera)
        with renderer.images_on_failure(expected=expected, got=frame):
            assert ...

Both draw one sample per pixel, where the two renderers evaluate the same equation: the
preset's shading as it resolves without anti-aliasing (specular AA "auto" off; an explicit
mode, as the camera-rate and web presets set, stays on) and its diffuse placement.
``renderer.reference`` is ``reference.render`` with those settings, the definition the GL
renderer is held to and the numpy renderer must equal.

On a failed assertion inside ``images_on_failure`` the frames and their differences are
written as PNGs under the test's ``tmp_path``, or under ``--prtar-failures DIR`` (one folder
per test), and the folder is printed and added to the failure message.
"""

from __future__ import annotations

import contextlib
import re
from pathlib import Path

import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.render import settings

#: the presets a render test runs through (the commands' named ones)
PRESETS = (
    settings.STILL,
    settings.CPU_CAMERA_RATE,
    settings.GPU_CAMERA_RATE,
    settings.CPU_INTERACTIVE,
    settings.WEB,
)
#: the backends a render test runs through (``backend.open_renderer``'s kinds)
RENDERERS = ("numpy", "gl")

#: the frame's images written on a failure (α goes with the colour)
_IMAGES = ("color", "floor_ratio")


@pytest.fixture(scope="session")
def gl_context():
    """One headless GL context for the session's ``renderer`` fixtures (skips without one)."""
    from prtar.render.gl import create_context

    try:
        ctx = create_context()
    except PrtarError as exc:
        pytest.skip(f"no OpenGL context: {exc}")
    yield ctx
    ctx.release()


@pytest.fixture(params=[p.name for p in PRESETS])
def preset(request) -> settings.Preset:
    """Each of :data:`PRESETS` in turn."""
    return settings.PRESETS[request.param]


@pytest.fixture(
    params=[pytest.param(k, marks=[pytest.mark.gl] if k == "gl" else []) for k in RENDERERS]
)
def renderer(request, preset, tmp_path) -> PresetRenderer:
    """Each of :data:`RENDERERS` in turn, drawing with ``preset``."""
    ctx = request.getfixturevalue("gl_context") if request.param == "gl" else None
    folder = request.config.getoption("prtar_failures", None)
    if folder:
        failures = Path(folder) / re.sub(r"[^\w.-]+", "_", request.node.nodeid).strip("_")
    else:
        failures = tmp_path / "failed"
    opened = PresetRenderer(request.param, preset, ctx, failures)
    yield opened
    opened.release()


class PresetRenderer:
    """One backend drawing with one preset's settings, one sample per pixel.

    kind : "numpy" or "gl";  preset : a ``settings.Preset``;  ctx : the GL context (gl only)
    failures : the folder ``images_on_failure`` writes to
    """

    def __init__(self, kind: str, preset: settings.Preset, ctx, failures: Path):
        self.kind, self.preset, self.ctx, self.failures = kind, preset, ctx, failures
        self.device = settings.Device.of_context(ctx) if ctx is not None else settings.Device(False)
        self._opened = []

    def __repr__(self) -> str:
        return f"PresetRenderer({self.kind!r}, {self.preset.name!r})"

    def settings_for(self, material, **overrides) -> tuple[settings.Shading, settings.Sampling]:
        """The resolved settings this backend draws ``material`` with (``settings.resolve``
        at one sample per pixel, on this backend's device; the numpy renderer's diffuse is
        per pixel whatever the sampling says)."""
        from prtar.materials.parts import has_normal_map

        preset = self.preset.replace(samples=0, **overrides)
        return settings.resolve(
            preset.shading, preset.sampling, self.device, normal_map=has_normal_map(material)
        )

    def render(self, asset, light, material, camera, **overrides):
        """The frame this backend draws (``backend.open_renderer`` with the preset at one
        sample per pixel; ``overrides``: single settings over it)."""
        from prtar.render import backend

        opened, why = backend.open_renderer(
            asset,
            light,
            material,
            camera.width,
            camera.height,
            self.kind,
            samples=0,
            ctx=self.ctx,
            preset=self.preset,
            **overrides,
        )
        assert opened.name == self.kind, why
        self._opened.append(opened)
        try:
            return opened.render(camera)
        finally:
            opened.release()
            self._opened.remove(opened)

    def reference(self, asset, light, material, camera, **overrides) -> dict:
        """``reference.render`` at one sample per pixel with the shading :meth:`render`
        draws with: the images the frame is compared with."""
        from prtar.render import reference

        shading, _ = self.settings_for(material, **overrides)
        return reference.render(asset, light, material, camera, samples=1, shading=shading)

    @contextlib.contextmanager
    def images_on_failure(self, **frames):
        """On an AssertionError inside, write ``frames`` (name → frame or dict of images)
        and the differences of the first to each other one as PNGs, print the folder and
        add it to the failure message."""
        try:
            yield
        except AssertionError as exc:
            folder = write_failure_images(self.failures, frames)
            print(f"{self!r}: images of the failed comparison in {folder}")
            message = exc.args[0] if exc.args else ""
            exc.args = (f"{message}\nimages: {folder}", *exc.args[1:])
            raise

    def release(self) -> None:
        for opened in self._opened:
            opened.release()
        self._opened = []


def write_failure_images(folder: Path, frames: dict) -> Path:
    """``<name>_<image>.png`` for each frame (colour with its α, tone mapped at the first
    frame's exposure; the floor ratio as it is) and ``difference_<first>_<other>_<image>.png``
    (|a − b| scaled by its largest value, named in the file). → the folder"""
    from prtar.render import image, tone

    folder.mkdir(parents=True, exist_ok=True)
    names = list(frames)
    first = frames[names[0]]
    stops = tone.stops_for(np.asarray(first["color"]), np.asarray(first["alpha"]))
    for name, frame in frames.items():
        image.write_image(
            folder / f"{name}_color.png", frame["color"], frame["alpha"], exposure=stops
        )
        image.write_image(folder / f"{name}_floor_ratio.png", frame["floor_ratio"], operator="clip")
    for other in names[1:]:
        for key in _IMAGES:
            diff = np.abs(np.asarray(first[key], float) - np.asarray(frames[other][key], float))
            top = float(diff.max())
            scaled = diff / top if top > 0 else diff
            path = folder / f"difference_{names[0]}_{other}_{key}_max_{top:.3g}.png"
            image.write_image(path, scaled, operator="clip")
    return folder
