"""The light on the GPU: SG lobes as uniforms, the prefiltered levels as one array texture.

:func:`lobe_uniforms` is pure (arrays in, uniform values out); :class:`LightUpload` keeps the
levels' texture and rewrites it in place when a new light of the same size arrives (a live
light's update every few frames).
"""

from __future__ import annotations

import numpy as np

from prtar.errors import PrtarError
from prtar.lighting import fit as _fit
from prtar.render.gl import layout

#: uniform array size for light lobes: the most a Light has (``prtar.lighting.fit.MAX_LOBES``)
MAX_LOBES = _fit.MAX_LOBES


def lobe_uniforms(lobes) -> dict[str, object]:
    """The diffuse SG mixture as the shaders' ``light_*`` uniforms (``diffuse.glsl``).

    lobes : an ``SGArray`` (axes (n, 3), sharpness (n,), amplitude (n, 3) or (n,))
    returns : light_lobes (MAX_LOBES, 4) float32 (axis, sharpness), light_amplitude
              (MAX_LOBES, 3) float32, light_count int
    """
    count = len(lobes)
    if count > MAX_LOBES:
        raise PrtarError(f"the GL renderer takes ≤ {MAX_LOBES} light lobes, got {count}")
    axes = np.zeros((MAX_LOBES, 4), np.float32)
    amps = np.zeros((MAX_LOBES, 3), np.float32)
    axes[:count, :3] = lobes.axes
    axes[:count, 3] = lobes.sharpness
    amp = np.asarray(lobes.amplitude, dtype=float)
    amps[:count] = amp if amp.ndim == 2 else amp[:, None]
    return {"light_lobes": axes, "light_amplitude": amps, "light_count": count}


class LightUpload:
    """The prefiltered levels texture and the uniforms that index it (``prefiltered.glsl``).

    resources : the renderer's ``Resources``;  sharpness_levels : (L,) the levels' λ, fixed
    for this renderer's programs (``LEVELS``)
    """

    def __init__(self, resources, sharpness_levels):
        self.resources = resources
        self.sharpness = np.asarray(sharpness_levels, dtype=float)
        self.texture = None
        self._stack = None

    def update(self, light) -> dict[str, object]:
        """Upload ``light``'s levels; returns every light uniform (lobes and level indexing)."""
        uniforms = lobe_uniforms(light.lobes)
        levels = list(light.prefiltered_levels)
        sharpness = np.asarray(light.sharpness_levels, dtype=float)
        if sharpness.shape != self.sharpness.shape or not np.allclose(sharpness, self.sharpness):
            raise PrtarError("light's sharpness levels differ from the renderer's; rebuild it")
        if len(levels) != len(sharpness):
            raise PrtarError(f"light has {len(levels)} prefiltered levels for {len(sharpness)}")
        stack, order, resolution = layout.level_layers(levels, sharpness, self._stack)
        self._stack = stack
        uniforms["level_log_sharpness"] = np.log(sharpness[order]).astype(np.float32)
        uniforms["level_resolution"] = resolution.astype(np.float32)
        uniforms["level_padded_size"] = float(stack.shape[1])
        size = (stack.shape[2], stack.shape[1], stack.shape[0])
        if self.texture is not None and self.texture.size == size:
            self.texture.write(stack.tobytes())
        else:
            if self.texture is not None:
                self.resources.drop(self.texture)
            self.texture = self.resources.array(stack)
        return uniforms
