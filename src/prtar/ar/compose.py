"""Per-frame AR composition: render the asset at the tracked pose and composite it.

In linear light (``prtar.render.composite``): the camera frame is decoded from sRGB, the
floor's shadow ratio multiplies it, the object (premultiplied, anti-aliased coverage) goes
over it, and the result is encoded back to sRGB. ``exposure`` maps the renderer's scene
radiance to the frame's display-linear values (the camera's exposure). ``tonemap``
(``prtar.render.tone``; default ``AR_TONEMAP``, clip) applies to the object alone: the frame
is display-referred already and stays as the camera took it.
"""

from __future__ import annotations

import time

import moderngl
import numpy as np

from prtar.ar import lens as lens_
from prtar.color import linear_to_srgb, srgb_to_linear
from prtar.errors import PrtarError
from prtar.render import backend, settings, tone
from prtar.render.camera import Camera
from prtar.render.composite import composite
from prtar.render.gl import GLRenderer, shaders
from prtar.render.gl.renderer import create_context
from prtar.render.gl.resources import set_uniforms
from prtar.render.shading import FLOOR_FADE, floor_grid_coords


def _tables() -> tuple[np.ndarray, np.ndarray]:
    decode = srgb_to_linear(np.arange(256, dtype=np.float32) / 255.0, np.float32, clip=False)
    levels = (np.arange(ENCODE_LEVELS, dtype=np.float32) + 0.5) / ENCODE_LEVELS
    encode = np.clip(np.rint(linear_to_srgb(levels, np.float32) * 255.0), 0, 255).astype(np.uint8)
    return decode, encode


#: The AR composite's default tone map: clip, so that the object exposed to the paper's
#: display-linear value (``prtar.ar.exposure``) matches the camera's own pixels; PBR Neutral's
#: toe and shoulder would darken it against the paper (docs/accuracy.md, "Tone and exposure").
AR_TONEMAP = "clip"


def tone_object(color: np.ndarray, alpha: np.ndarray, exposure, operator: str = AR_TONEMAP):
    """The object's premultiplied colour exposed to display-linear and tone-mapped, as the
    composite pass does it (composite.frag): clip leaves it to the composite's final clip;
    another operator maps the un-premultiplied colour (α > 0) and premultiplies it again.

    Parameters
    ----------
    color : (h, w, 3) float
        Premultiplied linear radiance.
    alpha : (h, w) float
        Coverage.
    exposure : float or (3,) float
        Radiance → display-linear.
    operator : str
        One of ``prtar.render.tone.OPERATORS``.

    Returns
    -------
    (h, w, 3) float32
        Premultiplied display-linear colour.
    """
    shown = np.asarray(color, dtype=np.float32) * np.asarray(exposure, dtype=np.float32)
    if operator == "clip":
        return shown
    a = np.asarray(alpha, dtype=np.float32)[..., None]
    inside = a > 0
    mapped = tone.apply(np.where(inside, shown / np.where(inside, a, 1.0), 0.0), operator)
    return np.where(inside, a * mapped, 0.0).astype(np.float32)


#: Linear [0, 1] is quantised to this many levels before the sRGB table: the step,
#: 1/4096, is below one 8-bit sRGB level everywhere (12.92/4096 · 255 ≈ 0.8 at black).
ENCODE_LEVELS = 4096
_DECODE, _ENCODE = _tables()


def srgb8_to_linear(rgb: np.ndarray) -> np.ndarray:
    """sRGB bytes to linear values (exact, a 256-entry table).

    Parameters
    ----------
    rgb : (h, w, 3) uint8
        sRGB image.

    Returns
    -------
    (h, w, 3) float32
        Linear values in [0, 1].
    """
    rgb = np.asarray(rgb)
    if rgb.dtype != np.uint8:
        raise ValueError(f"expected uint8 sRGB, got {rgb.dtype}")
    return _DECODE[rgb]


def linear_to_srgb8(linear: np.ndarray) -> np.ndarray:
    """Linear values to sRGB bytes (clipped to [0, 1]; via a 4096-level table).

    Parameters
    ----------
    linear : (h, w, 3) float
        Linear image.

    Returns
    -------
    (h, w, 3) uint8
        sRGB image.
    """
    x = np.asarray(linear, dtype=np.float32) * np.float32(ENCODE_LEVELS)
    index = np.clip(x, 0, ENCODE_LEVELS - 1).astype(np.int32)
    return _ENCODE[index]


#: Pixels the composite pass may read beyond the object rectangle it is given: one of the
#: rectangle's own slack (composite.frag's ``on_object``) and one of a lens's bilinear fetch.
OBJECT_READ_MARGIN = 2

#: Samples of the floor's per-axis index tables (``FloorLookup``): the position → grid index
#: map is piecewise linear between receivers; sampled this finely and interpolated linearly
#: it stays within 2e-3 of a grid cell of the floor pass's exact one on the default 128² grid
#: (tests/ar/test_compose.py; the composites it gives against the floor pass's:
#: docs/benchmarks.md, "Figures behind the code's constants").
FLOOR_AXIS_SAMPLES = 2048


def floor_axis_tables(floor_points: np.ndarray, floor_shape, samples: int = FLOOR_AXIS_SAMPLES):
    """The receivers' grid index along each axis, sampled uniformly between the first and
    the last receiver (``prtar.render.shading.floor_grid_coords``, the reference's map).

    Parameters
    ----------
    floor_points : (gy·gx, 3) float
        The receivers, row-major.
    floor_shape : (2,) int
        (gy, gx).
    samples : int
        Table entries per axis.

    Returns
    -------
    lo, hi : (2,) float
        x, y of the first and last receivers, metres.
    index : (samples, 2) float
        Column at x = lo + t (hi − lo) in [:, 0], row at that y in [:, 1], t = 0 … 1.
    """
    points = np.asarray(floor_points, dtype=float)
    gy, gx = (int(v) for v in floor_shape)
    grid = points.reshape(gy, gx, 3)
    lo, hi = grid[0, 0, :2], grid[-1, -1, :2]
    t = np.linspace(0.0, 1.0, int(samples))
    at = np.zeros((len(t), 3))
    at[:, :2] = lo + t[:, None] * (hi - lo)
    return lo, hi, floor_grid_coords(at, points, floor_shape)


class FloorLookup:
    """The floor ratio looked up in the composite pass instead of drawn by a floor pass.

    The floor pass draws the receivers' own mesh (2 (g − 1)² triangles, 32k for the default
    128² grid), and on llvmpipe its triangle setup, not its pixels, is most of its cost. Here
    each composite pixel's ray is cut with z = 0 (a homography per frame) and the receivers'
    grid index found from two per-axis tables (``prtar.render.shading.floor_grid_coords``
    sampled ``FLOOR_AXIS_SAMPLES`` times), then the same ratio grid texture is read.

    Parameters
    ----------
    ctx : moderngl.Context
        The renderer's context.
    floor : prtar.render.gl.floor.FloorPass
        Its floor pass (the receivers and their ratio grid texture).
    """

    def __init__(self, ctx, floor):
        gy, gx = (int(v) for v in floor.asset.floor_shape)
        n = FLOOR_AXIS_SAMPLES
        lo, hi, index = floor_axis_tables(floor.asset.floor_points, floor.asset.floor_shape, n)
        self.axis = ctx.texture((n, 1), 2, index.astype(np.float32).tobytes(), dtype="f4")
        self.axis.filter = (moderngl.LINEAR, moderngl.LINEAR)
        self.axis.repeat_x = self.axis.repeat_y = False
        self.ratio = floor.ratio
        self.uniforms = {
            "floor_extent": (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])),
            "floor_axis_size": float(n),
            "floor_count": (float(gx), float(gy)),
            "floor_fade": float(FLOOR_FADE),
        }

    @staticmethod
    def pixel_to_floor(camera_matrix, world_to_camera) -> np.ndarray:
        """The homography from OpenCV pixels to the world floor.

        A floor point (x, y, 0) is seen at K [r1 r2 t] (x, y, 1)ᵀ, whose third coordinate is
        its depth.

        Parameters
        ----------
        camera_matrix : (3, 3) float
            Intrinsics K.
        world_to_camera : (4, 4) float
            The camera's pose.

        Returns
        -------
        (3, 3) float
            Pixel (u, v, 1) → world floor point (x, y, 1) up to scale, positive in the third
            coordinate in front of the camera.
        """
        m = np.asarray(world_to_camera, dtype=float)[:3][:, [0, 1, 3]]
        return np.linalg.inv(np.asarray(camera_matrix, dtype=float) @ m)

    def release(self) -> None:
        self.axis.release()


class GLComposite:
    """The composite as a GL pass on the renderer's context: upload the frame (0.9 MB at
    640×480), composite into an RGBA8 target inside ``box`` only (where the object and its
    floor are; elsewhere the output is the frame itself), read back that box once (or show
    the target's ``texture`` in a window without reading it at all).

    Parameters
    ----------
    ctx : moderngl.Context
        The renderer's context.
    width, height : int
        The frame's size, pixels.
    lens : prtar.ar.lens.LensMap, optional
        Render on a larger undistorted canvas, warp here.
    floor : FloorLookup, optional
        The floor ratio computed here (no floor pass).
    tonemap : str
        The object's tone map (:func:`tone_object`; ``prtar.render.tone.OPERATORS``).
    """

    def __init__(
        self, ctx, width: int, height: int, lens=None, floor=None, tonemap: str = AR_TONEMAP
    ):
        self.ctx, self.width, self.height = ctx, int(width), int(height)
        source = shaders.assemble("composite")  # shaders/composite.frag
        self.program = ctx.program(
            vertex_shader=source["vertex"], fragment_shader=source["fragment"]
        )
        self.vao = ctx.vertex_array(self.program, [])
        self.frame = ctx.texture((self.width, self.height), 3, alignment=1)
        self.frame.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.texture = ctx.texture((self.width, self.height), 4)
        self.fbo = ctx.framebuffer([self.texture])
        self.lens = None
        if lens is not None:
            self.lens = ctx.texture((self.width, self.height), 2, lens.map.tobytes(), dtype="f4")
            self.lens.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self.program["canvas"].value = tuple(float(c) for c in lens.canvas_size)
        else:
            self.program["canvas"].value = (float(self.width), float(self.height))
        self.program["use_lens"].value = self.lens is not None
        self.floor = floor
        self.program["floor_in_pass"].value = floor is not None
        if tonemap not in tone.GLSL_INDEX:
            raise ValueError(f"unknown tone-mapping operator {tonemap!r}")
        self.program["tone_operator"].value = tone.GLSL_INDEX[tonemap]
        if floor is not None:
            set_uniforms(self.program, floor.uniforms)
        self.box = None

    def draw(
        self,
        rgb: np.ndarray,
        color_alpha,
        floor_ratio,
        exposure,
        shadow=True,
        box=None,
        object_box=None,
        pixel_to_floor=None,
    ) -> None:
        """Composite into ``self.texture`` inside ``box`` (x, y, w, h) pixels of the output
        (None: all of it), no read-back. ``object_box`` (x, y, w, h) canvas pixels: where
        ``color_alpha`` is valid (None: everywhere). ``floor_ratio``: the renderer's ratio
        target (unused with a :class:`FloorLookup`, which takes ``pixel_to_floor`` (3, 3)
        instead: :meth:`FloorLookup.pixel_to_floor` of the canvas camera)."""
        self.frame.write(np.ascontiguousarray(rgb, dtype=np.uint8))
        self.box = (0, 0, self.width, self.height) if box is None else tuple(box)
        self.fbo.scissor = self.box
        self.fbo.use()
        self.ctx.viewport = (0, 0, self.width, self.height)
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
        prog = self.program
        textures = [("frame", self.frame), ("color_alpha", color_alpha)]
        if self.floor is None:
            textures.append(("floor_ratio", floor_ratio))
        else:
            textures += [("floor_axis", self.floor.axis), ("floor_ratio_grid", self.floor.ratio)]
            # GLSL matrices are column-major
            set_uniforms(prog, {"pixel_to_floor": np.asarray(pixel_to_floor, dtype=float).T})
        if self.lens is not None:
            textures.append(("lens", self.lens))
        for unit, (name, tex) in enumerate(textures):
            tex.use(unit)
            set_uniforms(prog, {name: unit})
        prog["exposure"].value = tuple(float(e) for e in np.broadcast_to(exposure, (3,)))
        prog["shadow"].value = bool(shadow)
        if object_box is None:
            rect = (0.0, 0.0, *prog["canvas"].value)
        else:
            # composite.frag takes the object within object_rect grown by a pixel, and with a
            # lens samples it bilinearly (a texel further): inside the object box only, since
            # color_alpha outside it holds an earlier frame's object (the renderer clears and
            # resolves inside the box alone). The box's own margin (layout.object_box) keeps
            # the whole object inside the rect. A side on the canvas's edge stays (nothing
            # lies beyond it to read).
            x, y, w, h = object_box
            cw, ch = prog["canvas"].value
            m = OBJECT_READ_MARGIN
            x0, y0 = x + (m if x > 0 else 0), y + (m if y > 0 else 0)
            x1, y1 = x + w - (m if x + w < cw else 0), y + h - (m if y + h < ch else 0)
            rect = (x0, y0, max(x0, x1), max(y0, y1))
        prog["object_rect"].value = tuple(float(v) for v in rect)
        self.vao.render(moderngl.TRIANGLES, vertices=3)

    def read(self, rgb: np.ndarray) -> np.ndarray:
        """The last composite as (h, w, 3) uint8 RGB, image row 0 first: ``rgb`` (the frame
        it was drawn on) with the box read back into it."""
        x, y, w, h = self.box
        out = np.array(rgb, dtype=np.uint8, copy=True)
        if w > 0 and h > 0:
            data = self.fbo.read(viewport=self.box, components=3, alignment=1)
            out[y : y + h, x : x + w] = np.frombuffer(data, np.uint8).reshape(h, w, 3)
        return out

    def release(self) -> None:
        for obj in (self.vao, self.program, self.frame, self.texture, self.fbo, self.lens,
                    self.floor):  # fmt: skip
            if obj is not None:
                obj.release()


class Compositor:
    """Renders ``asset`` with ``material`` and ``light`` into frames of one size.

    ``timings`` holds the last frame's render / readback / composite seconds.

    Parameters
    ----------
    asset : prtar.visibility.Asset
        The precomputed object.
    material : prtar.materials.Material
        Its material.
    light : prtar.lighting.Light
        The light.
    width, height : int
        The frames' size, pixels.
    camera_matrix : (3, 3) float
        The camera's intrinsics.
    exposure : float or (3,) float
        Radiance → display-linear (``prtar.ar.exposure`` measures it).
    renderer : prtar.render.backend.Renderer or str
        A renderer made for the canvas (:attr:`render_size`), or its kind for
        ``backend.open_renderer``: "auto" (OpenGL when a headless context works, else
        numpy), "gl" or "numpy".
    samples : int
        Coverage samples per pixel of the camera-rate preset.
    ctx : moderngl.Context, optional
        A GL context to render on.
    diffuse : str
        Where the diffuse term is shaded ("pixel" or "vertex").
    distortion : (k,) float, optional
        OpenCV coefficients of the camera; the object is rendered undistorted on a larger
        canvas and warped into the distorted image (``prtar.ar.lens``).
    gl_composite : bool
        With the GL renderer, composite in a GL pass and read back the 8-bit result once,
        instead of reading the float targets and compositing in numpy.
    bounded : bool
        With ``gl_composite``, render, composite and read back only inside the projected
        bounds of the object and its floor (``GLRenderer.draw(bounded=True)``).
    floor_lookup : bool
        With ``gl_composite``, the floor ratio computed in the composite pass
        (:class:`FloorLookup`) instead of by the renderer's floor pass.
    max_components : int, None or "auto"
        The frame budget in SSDF components over the preset's (None: all; "auto": the
        preset's own).
    preset : prtar.render.settings.Preset, optional
        The renderer's settings; None: the camera-rate preset for the device and
        ``samples`` (``settings.camera_rate``).
    floor_albedo : float or (3,) float, optional
        The real floor's albedo (global illumination, ``prtar.render.indirect``; None: the
        direct light alone; :meth:`set_floor_albedo` changes it).
    bounces : int, optional
        The bounces gathered (None: the preset's).
    tonemap : str
        The object's tone map (:func:`tone_object`; default ``AR_TONEMAP``).
    """

    def __init__(
        self,
        asset,
        material,
        light,
        width: int,
        height: int,
        camera_matrix: np.ndarray,
        exposure=1.0,
        renderer="auto",
        samples: int = 4,
        ctx=None,
        diffuse: str = "pixel",
        distortion=None,
        gl_composite: bool = True,
        bounded: bool = True,
        floor_lookup: bool = True,
        max_components="auto",
        preset: settings.Preset | None = None,
        floor_albedo=None,
        bounces: int | None = None,
        tonemap: str = AR_TONEMAP,
    ):
        if tonemap not in tone.OPERATORS:
            raise PrtarError(
                f"unknown tone-mapping operator {tonemap!r} ({', '.join(tone.OPERATORS)})"
            )
        self.tonemap = tonemap
        self.asset, self.material, self.light = asset, material, light
        self.width, self.height = int(width), int(height)
        self.camera_matrix = np.asarray(camera_matrix, float)
        self.exposure = np.broadcast_to(np.asarray(exposure, float), (3,)).copy()
        self.samples = int(samples)
        self.bounded = bool(bounded)
        self.lens = (
            lens_.lens_map(self.camera_matrix, distortion, self.width, self.height)
            if lens_.has_distortion(distortion)
            else None
        )
        if self.lens is None:
            self.render_matrix, self.render_size = self.camera_matrix, (self.width, self.height)
        else:
            self.render_matrix, self.render_size = self.lens.canvas_matrix, self.lens.canvas_size
        self.timings = {"render": 0.0, "readback": 0.0, "composite": 0.0}
        self._still = self._still_light = None  # draw(still=True)'s renderer and its light
        self.floor_albedo = floor_albedo
        extra = {} if bounces is None else {"bounces": int(bounces)}
        self._still_options = extra
        self._composite = None
        self.why_not_gl = None
        if isinstance(renderer, str):
            if ctx is None and renderer != "numpy":
                try:  # the context the GL renderer draws on, and whose device picks the preset
                    ctx = create_context()
                except PrtarError:
                    ctx = None  # open_renderer says why
            if preset is None:  # without a context: numpy, which draws the still's shading
                preset = settings.STILL
                if ctx is not None:
                    preset = settings.camera_rate(settings.Device.of_context(ctx), samples)
            renderer, self.why_not_gl = backend.open_renderer(
                asset,
                light,
                material,
                *self.render_size,
                renderer,
                samples=samples,
                ctx=ctx,
                preset=preset,
                diffuse=diffuse,
                floor_albedo=floor_albedo,
                **extra,
                **({} if max_components == "auto" else {"max_components": max_components}),
            )
        #: the renderer (``prtar.render.backend.Renderer``)
        self.renderer = renderer
        #: the GL renderer when it is one (its passes drawn here directly), else None
        self._gl = renderer if renderer.name == "gl" else None
        self._floor = None
        if self._gl is not None and gl_composite:
            if floor_lookup and self._gl.has_floor:
                self._floor = FloorLookup(self._gl.ctx, self._gl.floor)
            self._composite = GLComposite(
                self._gl.ctx, self.width, self.height, self.lens, self._floor, tonemap
            )
        self.name = renderer.name

    def prepare_light(self, light):
        """The CPU half of a light swap (``Renderer.prepare_light``; any thread), or None."""
        return self.renderer.prepare_light(light)

    def update_light(self, light, prepared=None) -> None:
        """Swap in ``light`` (``prepared``: its :meth:`prepare_light`, made beforehand)."""
        self.light = light
        self.renderer.update_light(light, prepared)

    def set_floor_albedo(self, albedo) -> None:
        """A new floor albedo (``prtar.ar.floor`` measures it): the indirect light gathered
        again (``Renderer.set_floor_albedo``)."""
        self.floor_albedo = albedo
        self.renderer.set_floor_albedo(albedo)
        if self._still is not None:
            self._still.set_floor_albedo(albedo)

    def _camera(self, local_to_camera):
        return Camera(self.render_matrix, local_to_camera, *self.render_size)

    def render(self, local_to_camera: np.ndarray):
        """The renderer contract's color / alpha / floor_ratio for one pose, undistorted
        (canvas size: ``render_size`` with intrinsics ``render_matrix``)."""
        return self.renderer.render(self._camera(local_to_camera))

    def draw(
        self,
        rgb: np.ndarray,
        local_to_camera: np.ndarray,
        exposure=None,
        shadow=True,
        *,
        still=False,
    ):
        """GL composite pass only: render and composite into ``composite_texture`` (a
        window shows it without a read-back).

        Parameters
        ----------
        rgb : (h, w, 3) uint8
            The camera frame.
        local_to_camera : (4, 4) float
            The object's pose in the camera.
        exposure : float or (3,) float, optional
            This frame's exposure (default: the compositor's).
        shadow : bool
            False leaves the background undarkened (no cast shadow).
        still : bool
            Render with the GL renderer's own defaults — ``prtar render``'s: anti-aliased
            with the adaptive supersampling, per-pixel diffuse, every SSDF component —
            instead of the camera-rate settings (a paused frame; that renderer is made at
            the first call).
        """
        if self._composite is None:
            raise PrtarError("draw() needs the GL renderer with gl_composite")
        t0 = time.perf_counter()
        renderer = self._still_renderer() if still else self._gl
        camera = self._camera(local_to_camera)
        boxes = renderer.draw(camera, bounded=self.bounded, floor=self._floor is None)
        frame_box, object_box = (None, None) if boxes is None else boxes
        t1 = time.perf_counter()
        e = self.exposure if exposure is None else exposure
        textures = (renderer.color_texture, renderer.ratio_texture)
        box = self._output_box(frame_box)
        to_floor = None
        if self._floor is not None:
            to_floor = FloorLookup.pixel_to_floor(self.render_matrix, local_to_camera)
        self._composite.draw(rgb, *textures, e, shadow, box, object_box, to_floor)
        self.timings["render"] = t1 - t0
        self.timings["composite"] = time.perf_counter() - t1

    def _still_renderer(self):
        """The GLRenderer of :meth:`draw`'s ``still`` frames (its defaults), kept in the
        compositor's light."""
        if self._still is None:
            w, h = self.render_size
            self._still = GLRenderer(
                self.asset, self.light, self.material, w, h, ctx=self._gl.ctx,
                floor_albedo=self.floor_albedo, **self._still_options,
            )  # fmt: skip
            self._still_light = self.light
        elif self._still_light is not self.light:
            self._still.update_light(self.light)
            self._still_light = self.light
        return self._still

    def _output_box(self, render_box):
        """The output rectangle (x, y, w, h) showing the render's ``render_box`` (canvas
        pixels): the same without a lens; through the lens map otherwise."""
        if render_box is None or self.lens is None:
            return render_box
        x, y, w, h = render_box
        m = self.lens.map
        inside = (m[..., 0] >= x - 1) & (m[..., 0] <= x + w) & (m[..., 1] >= y - 1)
        inside &= m[..., 1] <= y + h
        rows, cols = np.flatnonzero(inside.any(axis=1)), np.flatnonzero(inside.any(axis=0))
        if len(rows) == 0:
            return (0, 0, 0, 0)
        return (
            int(cols[0]),
            int(rows[0]),
            int(cols[-1] - cols[0] + 1),
            int(rows[-1] - rows[0] + 1),
        )

    def read(self, rgb: np.ndarray) -> np.ndarray:
        """The last :meth:`draw`'s composite on ``rgb`` as (h, w, 3) uint8 (one read-back
        of the drawn box)."""
        return self._composite.read(rgb)

    @property
    def composite_box(self):
        """The output rectangle (x, y, w, h) the last :meth:`draw` composited."""
        return None if self._composite is None else self._composite.box

    @property
    def composite_texture(self):
        return None if self._composite is None else self._composite.texture

    def frame(
        self, rgb: np.ndarray, local_to_camera: np.ndarray | None, exposure=None, shadow=True
    ):
        """Composite one camera frame; unchanged when there is no pose.

        Parameters
        ----------
        rgb : (h, w, 3) uint8
            The camera frame, RGB.
        local_to_camera : (4, 4) float or None
            The object's pose in the camera; None: the frame is returned as it is.
        exposure : float or (3,) float, optional
            This frame's exposure (default: the compositor's).
        shadow : bool
            False leaves the background undarkened (no cast shadow).

        Returns
        -------
        (h, w, 3) uint8
            The composite.
        """
        self.timings = {"render": 0.0, "readback": 0.0, "composite": 0.0}
        if local_to_camera is None:
            return rgb
        if rgb.shape[:2] != (self.height, self.width):
            raise PrtarError(
                f"frame is {rgb.shape[1]}×{rgb.shape[0]}, compositor {self.width}×{self.height}"
            )
        e = (self.exposure if exposure is None else np.broadcast_to(exposure, (3,))).astype(
            np.float32
        )
        if self._composite is not None:
            self.draw(rgb, local_to_camera, e, shadow)
            t0 = time.perf_counter()
            out = self._composite.read(rgb)
            self.timings["readback"] = time.perf_counter() - t0
            return out
        t0 = time.perf_counter()
        if self._gl is not None:
            self._gl.draw(self._camera(local_to_camera))
            t1 = time.perf_counter()
            out = self._gl.read_frame()
        else:
            out = self.render(local_to_camera)
            t1 = time.perf_counter()
        t2 = time.perf_counter()
        color, alpha, ratio = out["color"], out["alpha"], out["floor_ratio"]
        if self.lens is not None:
            color, alpha = self.lens.warp(color), self.lens.warp(alpha)
            ratio = self.lens.warp(ratio, border=1.0)
        if not shadow:
            ratio = np.ones_like(alpha)
        shown = tone_object(color, alpha, e, self.tonemap)
        linear = composite(srgb8_to_linear(rgb), shown, alpha, ratio)
        result = linear_to_srgb8(linear)
        self.timings = {
            "render": t1 - t0,
            "readback": t2 - t1,
            "composite": time.perf_counter() - t2,
        }
        return result

    def release(self) -> None:
        if self._composite is not None:
            self._composite.release()
            self._composite = None
        for renderer in (self.renderer, self._still):
            if renderer is not None:
                renderer.release()
        self.renderer = self._gl = self._still = None
