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


#: The GL composite pass: the camera frame (sRGB, decoded here), the renderer's resolved
#: object (premultiplied linear colour + α) and floor ratio, optionally through the lens map
#: (``prtar.ar.lens``), composited by the rule of ``prtar.render.composite`` with the
#: exposure on the object only, and sRGB-encoded. Output row 0 (GL's bottom row, the first
#: row read back) is image row 0, as in the renderer's targets.
_COMPOSITE_VERTEX = """
#version 330 core
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
"""
_COMPOSITE_FRAGMENT = """
#version 330 core
uniform sampler2D frame;        // camera frame, sRGB 8-bit, texel row 0 = image row 0
uniform sampler2D color_alpha;  // object: premultiplied linear colour, α (canvas size)
uniform sampler2D floor_ratio;  // floor shadow ratio (canvas size)
uniform sampler2D lens;         // canvas pixel shown at each output pixel (use_lens)
uniform bool use_lens;
uniform vec2 canvas;            // canvas size, pixels
uniform vec4 object_rect;       // canvas pixels x0, y0, x1, y1 where color_alpha is valid
uniform vec3 exposure;          // radiance -> display-linear, per channel
uniform bool shadow;            // darken the background by the floor ratio
out vec4 frag_color;

vec3 srgb_to_linear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c));
}
vec3 linear_to_srgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
void main() {
    ivec2 ij = ivec2(gl_FragCoord.xy);
    vec3 background = srgb_to_linear(texelFetch(frame, ij, 0).rgb);
    // the canvas position shown here; without a lens the texel itself (no filtering)
    vec2 p = use_lens ? texelFetch(lens, ij, 0).xy + 0.5 : gl_FragCoord.xy;
    bool on_object = all(greaterThanEqual(p, object_rect.xy - 1.0))
                     && all(lessThanEqual(p, object_rect.zw + 1.0));
    vec4 object = vec4(0.0);
    float ratio = 1.0;
    if (use_lens) {
        if (on_object) object = texture(color_alpha, p / canvas);
        if (shadow) ratio = texture(floor_ratio, p / canvas).r;
    } else {
        if (on_object) object = texelFetch(color_alpha, ij, 0);
        if (shadow) ratio = texelFetch(floor_ratio, ij, 0).r;
    }
    vec3 linear = exposure * object.rgb + (1.0 - object.a) * ratio * background;
    frag_color = vec4(linear_to_srgb(linear), 1.0);
}
"""


class GLComposite:
    """The composite as a GL pass on the renderer's context: upload the frame (0.9 MB at
    640×480), composite into an RGBA8 target inside ``box`` only (where the object and its
    floor are; elsewhere the output is the frame itself), read back that box once (or show
    the target's ``texture`` in a window without reading it at all)."""

    def __init__(self, ctx, width: int, height: int, lens=None):
        import moderngl

        self.ctx, self.width, self.height = ctx, int(width), int(height)
        self.program = ctx.program(
            vertex_shader=_COMPOSITE_VERTEX, fragment_shader=_COMPOSITE_FRAGMENT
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
    ) -> None:
        """Composite into ``self.texture`` inside ``box`` (x, y, w, h) pixels of the output
        (None: all of it), no read-back. ``object_box`` (x, y, w, h) canvas pixels: where
        ``color_alpha`` is valid (None: everywhere)."""
        import moderngl

        self.frame.write(np.ascontiguousarray(rgb, dtype=np.uint8))
        self.box = (0, 0, self.width, self.height) if box is None else tuple(box)
        self.fbo.scissor = self.box
        self.fbo.use()
        self.ctx.viewport = (0, 0, self.width, self.height)
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
        prog = self.program
        for unit, (name, tex) in enumerate(
            [("frame", self.frame), ("color_alpha", color_alpha), ("floor_ratio", floor_ratio)]
            + ([("lens", self.lens)] if self.lens is not None else [])
        ):
            tex.use(unit)
            prog[name].value = unit
        prog["exposure"].value = tuple(float(e) for e in np.broadcast_to(exposure, (3,)))
        prog["shadow"].value = bool(shadow)
        x, y, w, h = (0, 0, *prog["canvas"].value) if object_box is None else object_box
        prog["object_rect"].value = (float(x), float(y), float(x + w), float(y + h))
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
        for obj in (self.vao, self.program, self.frame, self.texture, self.fbo, self.lens):
            if obj is not None:
                obj.release()


class Compositor:
    """Renders ``asset`` with ``material`` and ``light`` into frames of one size.

    renderer : "auto" (OpenGL when a headless context works, else numpy), "gl" or "numpy"
    exposure : scalar or (3,) radiance → display-linear (``prtar.ar.exposure`` measures it)
    distortion : OpenCV coefficients of the camera; the object is rendered undistorted on a
        larger canvas and warped into the distorted image (``prtar.ar.lens``)
    gl_composite : with the GL renderer, composite in a GL pass and read back the 8-bit
        result once, instead of reading the float targets and compositing in numpy
    bounded : with ``gl_composite``, render, composite and read back only inside the
        projected bounds of the object and its floor (``GLRenderer.draw(bounded=True)``)
    ``timings`` holds the last frame's render / readback / composite seconds.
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
        renderer: str = "auto",
        samples: int = 4,
        ctx=None,
        diffuse: str = "pixel",
        distortion=None,
        gl_composite: bool = True,
        bounded: bool = True,
        **gl_options,
    ):
        from prtar.ar import lens as lens_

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
        self._gl = None
        self._composite = None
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
                    *self.render_size,
                    samples=samples,
                    ctx=ctx,
                    diffuse=diffuse,
                    **gl_options,
                )
            except Exception as exc:  # moderngl raises plain Exceptions without a context
                self.why_not_gl = f"{type(exc).__name__}: {exc}".splitlines()[0]
                if renderer == "gl":
                    raise PrtarError(
                        f"the GL renderer cannot run here: {self.why_not_gl}"
                    ) from None
        if self._gl is not None and gl_composite:
            self._composite = GLComposite(self._gl.ctx, self.width, self.height, self.lens)
        self.name = "gl" if self._gl is not None else "numpy"

    def prepare_light(self, light):
        """The CPU half of a light swap (``GLRenderer.prepare_light``; any thread), or None."""
        return None if self._gl is None else self._gl.prepare_light(light)

    def update_light(self, light, prepared=None) -> None:
        """Swap in ``light`` (``prepared``: its :meth:`prepare_light`, made beforehand)."""
        self.light = light
        if self._gl is not None:
            self._gl.update_light(light, prepared)

    def _camera(self, local_to_camera):
        from prtar.render.camera import Camera

        return Camera(self.render_matrix, local_to_camera, *self.render_size)

    def render(self, local_to_camera: np.ndarray) -> dict[str, np.ndarray]:
        """The renderer contract's color / alpha / floor_ratio for one pose, undistorted
        (canvas size: ``render_size`` with intrinsics ``render_matrix``)."""
        camera = self._camera(local_to_camera)
        if self._gl is not None:
            return self._gl.render(camera)
        from prtar.render import reference

        grid = max(1, int(round(np.sqrt(self.samples))))
        return reference.render(self.asset, self.light, self.material, camera, samples=grid)

    def draw(self, rgb: np.ndarray, local_to_camera: np.ndarray, exposure=None, shadow=True):
        """GL composite pass only: render and composite into ``composite_texture`` (a
        window shows it without a read-back)."""
        import time

        if self._composite is None:
            raise PrtarError("draw() needs the GL renderer with gl_composite")
        t0 = time.perf_counter()
        camera = self._camera(local_to_camera)
        boxes = self._gl.draw(camera, bounded=self.bounded)
        frame_box, object_box = (None, None) if boxes is None else boxes
        t1 = time.perf_counter()
        e = self.exposure if exposure is None else exposure
        textures = (self._gl.color_texture, self._gl.ratio_texture)
        box = self._output_box(frame_box)
        self._composite.draw(rgb, *textures, e, shadow, box, object_box)
        self.timings["render"] = t1 - t0
        self.timings["composite"] = time.perf_counter() - t1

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
        """Composite one camera frame (RGB uint8); unchanged when there is no pose.

        exposure : this frame's (3,) or scalar exposure (default: the compositor's)
        shadow : False leaves the background undarkened (no cast shadow)
        """
        import time

        from prtar.render.composite import composite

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
            out = self._read_gl()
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
        linear = composite(srgb8_to_linear(rgb), color * e, alpha, ratio)
        result = linear_to_srgb8(linear)
        self.timings = {
            "render": t1 - t0,
            "readback": t2 - t1,
            "composite": time.perf_counter() - t2,
        }
        return result

    def _read_gl(self) -> dict[str, np.ndarray]:
        """The float targets after ``draw`` (what ``GLRenderer.render`` returns)."""
        w, h = self.render_size
        rgba = np.frombuffer(self._gl.color_texture.read(), np.float32).reshape(h, w, 4)
        ratio = np.frombuffer(self._gl.ratio_texture.read(), np.float32).reshape(h, w, 4)
        return {"color": rgba[..., :3], "alpha": rgba[..., 3], "floor_ratio": ratio[..., 0]}

    def release(self) -> None:
        if self._composite is not None:
            self._composite.release()
            self._composite = None
        if self._gl is not None:
            self._gl.release()
            self._gl = None
