"""Per-frame AR composition: render the asset at the tracked pose and composite it.

In linear light (``prtar.render.composite``): the camera frame is decoded from sRGB, the
floor's shadow ratio multiplies it, the object (premultiplied, anti-aliased coverage) goes
over it, and the result is encoded back to sRGB. ``exposure`` maps the renderer's scene
radiance to the frame's display-linear values (the camera's exposure).
"""

from __future__ import annotations

import numpy as np

from prtar.errors import PrtarError


def _tables() -> tuple[np.ndarray, np.ndarray]:
    from prtar.color import linear_to_srgb, srgb_to_linear

    decode = srgb_to_linear(np.arange(256, dtype=np.float32) / 255.0, np.float32, clip=False)
    levels = (np.arange(ENCODE_LEVELS, dtype=np.float32) + 0.5) / ENCODE_LEVELS
    encode = np.clip(np.rint(linear_to_srgb(levels, np.float32) * 255.0), 0, 255).astype(np.uint8)
    return decode, encode


#: Linear [0, 1] is quantised to this many levels before the sRGB table: the step,
#: 1/4096, is below one 8-bit sRGB level everywhere (12.92/4096 · 255 ≈ 0.8 at black).
ENCODE_LEVELS = 4096
_DECODE, _ENCODE = _tables()


def srgb8_to_linear(rgb: np.ndarray) -> np.ndarray:
    """(h, w, 3) uint8 sRGB → float32 linear [0, 1] (exact, a 256-entry table)."""
    rgb = np.asarray(rgb)
    if rgb.dtype != np.uint8:
        raise ValueError(f"expected uint8 sRGB, got {rgb.dtype}")
    return _DECODE[rgb]


def linear_to_srgb8(linear: np.ndarray) -> np.ndarray:
    """float linear (h, w, 3) → uint8 sRGB (clipped to [0, 1]; via a 4096-level table)."""
    x = np.asarray(linear, dtype=np.float32) * np.float32(ENCODE_LEVELS)
    index = np.clip(x, 0, ENCODE_LEVELS - 1).astype(np.int32)
    return _ENCODE[index]


class Compositor:
    """Renders ``asset`` with ``material`` and ``light`` into frames of one size.

    renderer : "auto" (OpenGL when a headless context works, else numpy), "gl" or "numpy"
    """

    def __init__(
        self,
        asset,
        material,
        light,
        width: int,
        height: int,
        camera_matrix: np.ndarray,
        exposure: float = 1.0,
        renderer: str = "auto",
        samples: int = 4,
        ctx=None,
        diffuse: str = "pixel",
    ):
        self.asset, self.material, self.light = asset, material, light
        self.width, self.height = int(width), int(height)
        self.camera_matrix = np.asarray(camera_matrix, float)
        self.exposure = float(exposure)
        self.samples = int(samples)
        self._gl = None
        self.why_not_gl = None
        if renderer not in ("auto", "gl", "numpy"):
            raise PrtarError(f"renderer must be auto, gl or numpy, got {renderer!r}")
        if renderer in ("auto", "gl"):
            try:
                from prtar.render.gl import GLRenderer

                self._gl = GLRenderer(
                    asset,
                    light,
                    material,
                    self.width,
                    self.height,
                    samples=samples,
                    ctx=ctx,
                    diffuse=diffuse,
                )
            except Exception as exc:  # moderngl raises plain Exceptions without a context
                self.why_not_gl = f"{type(exc).__name__}: {exc}".splitlines()[0]
                if renderer == "gl":
                    raise PrtarError(
                        f"the GL renderer cannot run here: {self.why_not_gl}"
                    ) from None
        self.name = "gl" if self._gl is not None else "numpy"

    def update_light(self, light) -> None:
        self.light = light
        if self._gl is not None:
            self._gl.update_light(light)

    def render(self, local_to_camera: np.ndarray) -> dict[str, np.ndarray]:
        """The renderer contract's color / alpha / floor_ratio for one pose."""
        from prtar.render.camera import Camera

        camera = Camera(self.camera_matrix, local_to_camera, self.width, self.height)
        if self._gl is not None:
            return self._gl.render(camera)
        from prtar.render import reference

        grid = max(1, int(round(np.sqrt(self.samples))))
        return reference.render(self.asset, self.light, self.material, camera, samples=grid)

    def frame(self, rgb: np.ndarray, local_to_camera: np.ndarray | None) -> np.ndarray:
        """Composite one camera frame (RGB uint8); unchanged when there is no pose."""
        from prtar.render.composite import composite

        if local_to_camera is None:
            return rgb
        if rgb.shape[:2] != (self.height, self.width):
            raise PrtarError(
                f"frame is {rgb.shape[1]}×{rgb.shape[0]}, compositor {self.width}×{self.height}"
            )
        out = self.render(local_to_camera)
        color = out["color"] * np.float32(self.exposure)
        linear = composite(srgb8_to_linear(rgb), color, out["alpha"], out["floor_ratio"])
        return linear_to_srgb8(linear)

    def release(self) -> None:
        if self._gl is not None:
            self._gl.release()
            self._gl = None
