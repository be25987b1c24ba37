"""GL objects of one renderer and the texture units of each pass, named, not counted by hand.

- :class:`Resources` makes every texture, buffer, program, vertex array and framebuffer
  through one place and releases them all (in reverse order) when the renderer is released.
- :class:`TextureUnits` is one pass's sampler table: ``add(name, texture)`` gives the sampler
  uniform ``name`` the next free unit; ``bind(program)`` binds each texture the program
  declares to its unit and points the uniform at it. Every sampler of a pass has its own
  unit, so no two sampler types ever share one within a draw.
- :func:`set_uniforms` writes a dict of values (numpy arrays as raw float32 bytes) into the
  uniforms a program declares, skipping those the compiler dropped.
"""

from __future__ import annotations

import moderngl
import numpy as np

from prtar.materials.texture import Sampler
from prtar.render.gl.materials import gl_wrap

GL_TEXTURE_CUBE_MAP_SEAMLESS = 0x884F


class Resources:
    """Factory and owner of one renderer's GL objects (moderngl context ``ctx``)."""

    def __init__(self, ctx):
        self.ctx = ctx
        self._owned = []

    @property
    def objects(self) -> tuple:
        """The GL objects owned now, oldest first."""
        return tuple(self._owned)

    def keep(self, obj):
        """Own ``obj`` (released by :meth:`release`); returns it."""
        self._owned.append(obj)
        return obj

    def drop(self, obj) -> None:
        """Release one owned object now (a texture replaced by a larger one)."""
        self._owned.remove(obj)
        obj.release()

    def release(self) -> None:
        for obj in reversed(self._owned):
            obj.release()
        self._owned = []

    # ---- programs and buffers ------------------------------------------------------------

    def program(self, sources: dict[str, str], varyings=()):
        """A program from :func:`prtar.render.gl.shaders.assemble`'s output."""
        return self.keep(
            self.ctx.program(
                vertex_shader=sources["vertex"],
                fragment_shader=sources.get("fragment"),
                varyings=list(varyings),
            )
        )

    def buffer(self, data: np.ndarray | None = None, reserve: int = 0):
        if data is None:
            return self.keep(self.ctx.buffer(reserve=reserve))
        return self.keep(self.ctx.buffer(np.ascontiguousarray(data).tobytes()))

    def vertex_array(self, program, content, index_buffer=None):
        # skip_errors: attributes the compiler dropped (e.g. uv for an untextured material)
        return self.keep(
            self.ctx.vertex_array(
                program,
                content,
                index_buffer=index_buffer,
                index_element_size=4,
                skip_errors=True,
            )
        )

    def framebuffer(self, color, depth=None):
        return self.keep(self.ctx.framebuffer(color, depth))

    def renderbuffer(self, size, components=4, samples=0, dtype="f4"):
        return self.keep(self.ctx.renderbuffer(size, components, samples=samples, dtype=dtype))

    def depth_renderbuffer(self, size, samples=0):
        return self.keep(self.ctx.depth_renderbuffer(size, samples=samples))

    def depth_texture(self, size, samples=0):
        """A depth attachment a shader can read (``texelFetch``: window depth, 1 = cleared):
        no comparison, nearest; multisampled (``sampler2DMS``) with ``samples`` > 1."""
        tex = self.ctx.depth_texture(size, samples=samples)
        if samples <= 1:
            tex.compare_func = ""
            tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
        return self.keep(tex)

    # ---- textures (float32, linear filtering unless nearest) -----------------------------

    def _filtered(self, tex, nearest=False, clamp=True):
        f = moderngl.NEAREST if nearest else moderngl.LINEAR
        tex.filter = (f, f)
        if clamp:
            tex.repeat_x = tex.repeat_y = False
        return self.keep(tex)

    def texture(self, size, components, data=None, nearest=False, clamp=True, dtype="f4"):
        """A 2-D texture of ``size (w, h)``; ``data`` float32 rows in image order."""
        raw = None if data is None else np.ascontiguousarray(data, np.float32).tobytes()
        tex = self.ctx.texture(size, components, raw, dtype=dtype)
        return self._filtered(tex, nearest, clamp)

    def image(self, data: np.ndarray, sampler=None):
        """A 2-D texture of an image, row 0 = texture row 0 (``t = v``).

        Parameters
        ----------
        data : (h, w, c) float
            The texels.
        sampler : prtar.materials.texture.Sampler, optional
            Its wrapping and filtering (through ``materials.gl_wrap``; None: repeating,
            bilinear).

        Returns
        -------
        moderngl.Texture
            The texture, kept until the resources are released.
        """
        state = gl_wrap(Sampler() if sampler is None else sampler)
        h, w, c = data.shape
        tex = self.texture((w, h), c, data, nearest=state["nearest"], clamp=False)
        tex.repeat_x, tex.repeat_y = state["repeat_x"], state["repeat_y"]
        return tex

    def table(self, values: np.ndarray):
        """A lobe table as an R32F texture (``prtar.sg.table``).

        Parameters
        ----------
        values : (n_θ, n_λ) float
            The table.

        Returns
        -------
        moderngl.Texture
            Width n_λ, height n_θ.
        """
        n_theta, n_lambda = values.shape
        return self.texture((n_lambda, n_theta), 1, values)

    def cube(self, data: np.ndarray):
        """A cube map with seamless filtering.

        Parameters
        ----------
        data : (6, R, R, c) float
            The faces, ``prtar.sg.grids`` layout.

        Returns
        -------
        moderngl.TextureCube
            The cube map.
        """
        r = data.shape[1]
        raw = np.ascontiguousarray(data, np.float32).tobytes()
        tex = self.ctx.texture_cube((r, r), data.shape[-1], raw, dtype="f4")
        return self._filtered(tex, clamp=False)

    def array(self, data: np.ndarray):
        """A 2-D array texture.

        Parameters
        ----------
        data : (layers, h, w, c) float
            The layers.

        Returns
        -------
        moderngl.TextureArray
            The texture.
        """
        layers, h, w, c = data.shape
        raw = np.ascontiguousarray(data, np.float32).tobytes()
        return self._filtered(self.ctx.texture_array((w, h, layers), c, raw, dtype="f4"))


class TextureUnits:
    """One pass's samplers: uniform name → (texture, unit), units given out in order."""

    def __init__(self):
        self._units: dict[str, tuple[object, int]] = {}

    def add(self, name: str, texture) -> None:
        """Give sampler ``name`` a unit (its own, kept if the texture is replaced)."""
        unit = self._units[name][1] if name in self._units else len(self._units)
        self._units[name] = (texture, unit)

    def items(self):
        """(name, (texture, unit)) in the order the units were given."""
        return self._units.items()

    def bind(self, program) -> None:
        """Bind every texture ``program`` declares a sampler for, and set the samplers."""
        for name, (texture, unit) in self._units.items():
            if name in program:
                texture.use(unit)
                program[name].value = unit


def set_uniforms(program, values: dict[str, object]) -> None:
    """Write ``values`` into ``program``'s uniforms; names it lacks are skipped.

    Parameters
    ----------
    program : moderngl.Program
        The program.
    values : dict of str to number, tuple or numpy.ndarray
        Uniform name → value (arrays written as float32 bytes).
    """
    for name, value in values.items():
        if name not in program:
            continue
        if isinstance(value, np.ndarray):
            program[name].write(np.ascontiguousarray(value, np.float32).tobytes())
        else:
            program[name].value = value
