"""One renderer interface over the numpy reference and the GL renderer.

A :class:`Renderer` draws an asset in a light with a material into frames of one size:
``render(camera)`` gives a :class:`Frame` (colour premultiplied by α, α, the floor's RGB
shadow ratio), ``update_light`` swaps the light. :class:`NumpyRenderer` is the reference
(``prtar.render.reference.render``, the definition), ``prtar.render.gl.GLRenderer`` the
real-time one. :func:`open_renderer` is the one place where "GL where a context can be made,
else numpy" is decided.
"""

from __future__ import annotations

import dataclasses
from typing import Protocol, runtime_checkable

import numpy as np

from prtar.errors import PrtarError
from prtar.render import reference, settings
from prtar.render.frame import Frame
from prtar.render.gl import GLRenderer

__all__ = ["Frame", "NumpyRenderer", "Renderer", "open_renderer"]

#: What ``open_renderer`` takes as its ``kind``.
KINDS = ("auto", "gl", "numpy")


@runtime_checkable
class Renderer(Protocol):
    """What the AR loop, ``prtar render`` and the tests need of a renderer."""

    name: str
    width: int
    height: int

    def render(self, camera) -> Frame: ...

    def prepare_light(self, light): ...

    def update_light(self, light, prepared=None) -> None: ...

    def set_floor_albedo(self, albedo) -> None: ...

    def release(self) -> None: ...


class NumpyRenderer:
    """The numpy reference renderer behind the :class:`Renderer` interface.

    Parameters
    ----------
    asset, light, material
        The layer contracts (docs/architecture.md).
    width, height : int
        The frames' size in pixels.
    samples : int
        Anti-aliasing samples per pixel: the reference shades the nearest s × s grid.
    shading : prtar.render.settings.Shading, optional
        What the rendering equation evaluates (``reference.render``'s default when None).
    floor_albedo : float or (3,) float, optional
        The floor's albedo (``reference.render``'s): global illumination; None or 0, the
        direct light alone.
    """

    name = "numpy"

    def __init__(
        self, asset, light, material, width, height, samples=1, shading=None, floor_albedo=None
    ):
        self.asset, self.light, self.material = asset, light, material
        self.floor_albedo = floor_albedo
        self.width, self.height = int(width), int(height)
        self.grid = max(1, int(round(np.sqrt(max(int(samples), 1)))))
        self.shading = shading
        self._scene = reference.Scene.from_asset(asset, material)

    def render(self, camera, progress=None) -> Frame:
        images = reference.render(
            self.asset,
            self.light,
            self.material,
            camera,
            samples=self.grid,
            scene=self._scene,
            progress=progress,
            shading=self.shading,
            floor_albedo=self.floor_albedo,
        )
        return Frame.of(images)

    def prepare_light(self, light):
        return None

    def update_light(self, light, prepared=None) -> None:
        self.light = light

    def set_floor_albedo(self, albedo) -> None:
        self.floor_albedo = albedo

    def release(self) -> None:
        self._scene = None

    def __enter__(self) -> NumpyRenderer:
        return self

    def __exit__(self, *exc) -> None:
        self.release()


def open_renderer(
    asset,
    light,
    material,
    width: int,
    height: int,
    kind: str = "auto",
    *,
    samples: int = 4,
    ctx=None,
    preset: settings.Preset | None = None,
    floor_albedo=None,
    **overrides,
) -> tuple[Renderer, str | None]:
    """The GL renderer where a context can be made, else the numpy reference.

    Parameters
    ----------
    kind : str
        "auto" (GL where it runs, else numpy), "gl" (PrtarError where it cannot run) or
        "numpy".
    samples : int
        Multisamples for GL; the numpy renderer shades the nearest s × s grid per pixel.
    ctx : moderngl.Context, optional
        The GL renderer's context (else a headless one).
    preset : prtar.render.settings.Preset, optional
        The GL renderer's settings (default ``settings.STILL``); the numpy renderer takes its
        shading, with ``specular_aa`` "auto" off (it supersamples instead).
    floor_albedo : float or (3,) float, optional
        The floor's albedo, to either renderer (scene data, not a setting): None or 0, a
        black floor.
    **overrides
        Single settings over the preset (``prtar.render.settings`` field names).

    Returns
    -------
    renderer, why_not_gl
        The renderer, and why GL is not used (None when it is).
    """
    if kind not in KINDS:
        raise PrtarError(f"renderer must be one of {', '.join(KINDS)}, got {kind!r}")
    preset = (preset or settings.STILL).replace(**overrides)
    why = "numpy requested"
    if kind in ("auto", "gl"):
        try:
            renderer = GLRenderer(
                asset,
                light,
                material,
                width,
                height,
                samples=samples,
                ctx=ctx,
                shading=preset.shading,
                sampling=preset.sampling,
                floor_albedo=floor_albedo,
            )
            return renderer, None
        except (PrtarError, ImportError) as exc:
            why = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        except Exception as exc:  # moderngl raises plain Exceptions without a context
            why = f"{type(exc).__name__}: {exc}".splitlines()[0]
        if kind == "gl":
            raise PrtarError(f"the GL renderer cannot run here: {why}")
    shading = preset.shading
    if shading.specular_aa == settings.SpecularAA.AUTO:
        shading = dataclasses.replace(shading, specular_aa=settings.SpecularAA.OFF)
    renderer = NumpyRenderer(asset, light, material, width, height, samples, shading, floor_albedo)
    return renderer, why
