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

    Parameters
    ----------
    lobes : prtar.sg.SGArray
        Axes (n, 3), sharpness (n,), amplitude (n, 3) or (n,).

    Returns
    -------
    dict
        ``light_lobes`` (MAX_LOBES, 4) float32 (axis, sharpness), ``light_amplitude``
        (MAX_LOBES, 3) float32, ``light_count`` int.
    """
    count = len(lobes)
    if count > MAX_LOBES:
        raise PrtarError(f"the GL renderer takes ≤ {MAX_LOBES} light lobes, got {count}")
    axes = np.zeros((MAX_LOBES, 4), np.float32)
    amps = np.zeros((MAX_LOBES, 3), np.float32)
    axes[:count, :3] = lobes.axes
    axes[:count, 3] = lobes.sharpness
    amps[:count] = lobes.rgb_amplitude()
    return {"light_lobes": axes, "light_amplitude": amps, "light_count": count}


class LightUpload:
    """The prefiltered levels texture and the uniforms that index it (``prefiltered.glsl``).

    Parameters
    ----------
    resources : prtar.render.gl.resources.Resources
        The renderer's.
    sharpness_levels : (L,) float
        The levels' λ, fixed for this renderer's programs (``LEVELS``).
    """

    def __init__(self, resources, sharpness_levels):
        self.resources = resources
        self.sharpness = np.asarray(sharpness_levels, dtype=float)
        self.texture = None

    def prepare(self, light) -> dict[str, object]:
        """Everything :meth:`update` uploads, packed on the CPU (no GL: any thread may call
        it, e.g. a light feed's worker while the loop renders): the light uniforms and
        ``"stack"``, the levels' array texture data."""
        uniforms = lobe_uniforms(light.lobes)
        levels = list(light.prefiltered_levels)
        sharpness = np.asarray(light.sharpness_levels, dtype=float)
        if sharpness.shape != self.sharpness.shape or not np.allclose(sharpness, self.sharpness):
            raise PrtarError("light's sharpness levels differ from the renderer's; rebuild it")
        if len(levels) != len(sharpness):
            raise PrtarError(f"light has {len(levels)} prefiltered levels for {len(sharpness)}")
        stack, order, resolution = layout.level_layers(levels, sharpness)
        uniforms["level_log_sharpness"] = np.log(sharpness[order]).astype(np.float32)
        uniforms["level_resolution"] = resolution.astype(np.float32)
        uniforms["level_padded_size"] = float(stack.shape[1])
        return {"uniforms": uniforms, "stack": stack}

    def update(self, light, prepared: dict | None = None) -> dict[str, object]:
        """Upload ``light``'s levels (``prepared``: its :meth:`prepare`, made beforehand);
        returns every light uniform (lobes and level indexing)."""
        prepared = self.prepare(light) if prepared is None else prepared
        stack = prepared["stack"]
        size = (stack.shape[2], stack.shape[1], stack.shape[0])
        if self.texture is not None and self.texture.size == size:
            self.texture.write(stack.tobytes())
        else:
            if self.texture is not None:
                self.resources.drop(self.texture)
            self.texture = self.resources.array(stack)
        return dict(prepared["uniforms"])
