"""The real-time renderer: the rendering equation per pixel with moderngl (GLSL 3.30 core),
mirroring ``prtar.render.shading`` (the definition the numpy reference renderer evaluates).

``GLRenderer`` only wires passes with explicit inputs together; each pass owns its programs
and its named texture units (``resources.TextureUnits``), and every GL object goes through one
``resources.Resources``, released by :meth:`GLRenderer.release` (or leaving a ``with`` block):

- ``objects.ObjectPass`` — the mesh, SSDF, tables and material (one draw per part of a
  ``prtar.materials.Parts``); depth and shading draws;
- ``floor.FloorPass`` — the floor's RGB shadow ratio (the receivers' grid, once per light);
- ``light.LightUpload`` — the light's lobes (uniforms) and prefiltered levels (a texture);
- ``targets.MsaaTargets`` / ``targets.CoverageTargets`` — render targets and anti-aliasing;
- ``refine.RefinePass`` — adaptive supersampling of the pixels one shading misses;
- ``display.DisplayPass`` — the sRGB composite into a window.

The GLSL comes from ``shaders.assemble`` (desktop 3.30 here; the same sources give GLSL ES
3.00). Per frame: a depth pre-pass, the object pass (linear colour), the floor pass (shadow
ratio, *not* depth-tested against the object: at a silhouette pixel the composite's
(1 − α) · ratio · background needs the floor's own ratio there, not 1 for the samples the
object covers — the numpy reference's ``resolve`` likewise), the anti-aliasing resolve, the
refinement of the pixels one shading misses (``refine``, when on), then read back as numpy
arrays: ``color (h, w, 3)`` premultiplied by ``alpha (h, w)``, ``floor_ratio (h, w, 3)``
(1 = unshadowed, and wherever no floor is seen: α = 1 included). Rows come out in image
order (row 0 at the top, OpenCV's convention; ``Camera.gl_projection``).
"""

from __future__ import annotations

import dataclasses

import moderngl
import numpy as np

from prtar.errors import PrtarError
from prtar.materials.parts import has_normal_map
from prtar.render import hybrid, indirect, settings, shading
from prtar.render.frame import Frame
from prtar.render.geometry import truncated_components
from prtar.render.gl import layout
from prtar.render.gl.display import DisplayPass
from prtar.render.gl.fh import cosine_texture_data, fh_texture_data
from prtar.render.gl.floor import FloorPass, has_floor
from prtar.render.gl.light import LightUpload
from prtar.render.gl.objects import ObjectPass
from prtar.render.gl.refine import RefinePass
from prtar.render.gl.resources import GL_TEXTURE_CUBE_MAP_SEAMLESS, Resources
from prtar.render.gl.targets import CoverageTargets, MsaaTargets
from prtar.render.shading import floor_albedo_rgb


def create_context(backend: str = "egl"):
    """A headless OpenGL ≥ 3.3 context (Mesa llvmpipe without a GPU); one-line error if none."""
    try:
        ctx = moderngl.create_standalone_context(backend=backend, require=330)
    except Exception as exc:
        raise PrtarError(
            f"cannot create a headless OpenGL 3.3 context ({backend}): "
            f"{str(exc).splitlines()[0] if str(exc) else type(exc).__name__} "
            "(needs libEGL and Mesa: apt-get install libegl1 libgl1-mesa-dri)"
        ) from exc
    return ctx


def is_software(ctx) -> bool:
    """Whether a context is a CPU rasteriser (Mesa llvmpipe/softpipe), not a GPU."""
    name = ctx.info.get("GL_RENDERER", "").lower()
    return any(k in name for k in ("llvmpipe", "softpipe", "swrast", "software"))


class GLRenderer:
    """Render an :class:`~prtar.visibility.Asset` lit by a :class:`~prtar.lighting.Light`.

    Parameters
    ----------
    asset, light, material
        The layer contracts (docs/architecture.md).
    width, height : int
        The frame's size in pixels.
    samples : int, optional
        Multisamples (``Sampling.samples``; clamped to what the driver allows).
    ctx : moderngl.Context, optional
        An existing context (a window's); else a headless EGL one is made.
    fh_table : optional
        The f_h table (``prtar.sg.visibility``); default: the module's standard table.
    shading : prtar.render.settings.Shading, optional
        What the rendering equation evaluates (default ``settings.STILL``'s).
    sampling : prtar.render.settings.Sampling, optional
        How each pixel is sampled (default ``settings.STILL``'s).
    floor_albedo : float or (3,) float, optional
        The real floor's albedo ρ_f; giving it turns global illumination on
        (``prtar.render.indirect``: the floor's and the object's bounce light on the object,
        per vertex as the SH residual, and the object's light in the floor's ratio, over
        ``shading.bounces`` bounces). None or 0: the direct light alone.
    **overrides
        Any single field of :class:`~prtar.render.settings.Shading` or
        :class:`~prtar.render.settings.Sampling` by name (``cosine="accurate"``,
        ``max_components=24``, ``specular_aa="lobe"``, ``refine=False``…), applied over
        ``shading`` and ``sampling``. Every "auto" is then decided for this context by
        ``settings.resolve``; :attr:`shading` and :attr:`sampling` hold the result.

    A context manager: ``with GLRenderer(...) as r:`` releases its GL objects on leaving.
    """

    #: the renderer's kind (``prtar.render.backend.Renderer``)
    name = "gl"

    def __init__(
        self,
        asset,
        light,
        material,
        width: int,
        height: int,
        samples: int | None = None,
        ctx=None,
        fh_table=None,
        *,
        shading: settings.Shading | None = None,
        sampling: settings.Sampling | None = None,
        floor_albedo=None,
        **overrides,
    ):
        if width < 1 or height < 1:
            raise PrtarError(f"image size must be positive, got {width}x{height}")
        if samples is not None:
            overrides["samples"] = samples
        # None spelled "the default" for these before the settings were typed
        overrides = {
            k: v
            for k, v in overrides.items()
            if not (v is None and k in ("cosine", "occlusion_edges", "visible_part"))
        }
        base = settings.Preset(
            "custom", shading or settings.STILL.shading, sampling or settings.STILL.sampling
        )
        try:
            wanted = base.replace(**overrides)
        except TypeError as exc:
            raise TypeError(f"GLRenderer: {exc}") from None
        self.ctx = ctx if ctx is not None else create_context()
        self.ctx.enable_direct(GL_TEXTURE_CUBE_MAP_SEAMLESS)
        #: the settings drawn with, every "auto" decided for this context
        self.shading, self.sampling = settings.resolve(
            wanted.shading,
            wanted.sampling,
            settings.Device.of_context(self.ctx),
            normal_map=has_normal_map(material),
        )
        #: the floor's albedo as RGB, or None (a black floor: no bounce light)
        self.floor_albedo = floor_albedo_rgb(floor_albedo)
        self.resources = Resources(self.ctx)
        self.width, self.height = int(width), int(height)
        self.samples = self.sampling.samples
        self.antialias = self.sampling.antialias
        self.cosine = self.shading.cosine
        self.diffuse = self.sampling.diffuse
        #: coverage AA: shade once per pixel, multisample only the coverage (and the floor)
        self.coverage_aa = self.antialias == settings.Antialias.COVERAGE
        #: lobes widened by the normal's spread over the pixel (geometric specular AA)
        self.specular_aa = self.shading.specular_aa != settings.SpecularAA.OFF
        #: the adaptive supersampling's threshold (0: off; ``refine.RefinePass``)
        self.refine = self.sampling.refine
        max_lobes, max_components = self.shading.max_lobes, self.shading.max_components
        #: the refinement's sub-samples are the footprint: shaded without specular AA
        self._plain = dataclasses.replace(self.shading, specular_aa=settings.SpecularAA.OFF)
        self.asset = asset
        self.max_lobes = max_lobes
        # the hybrid split's sample sees the SSDF the object pass draws (max_components)
        sample_asset = asset
        if max_components is not None:
            sample_asset = truncated_components(asset, max_components)
        self._splits = hybrid.LightSplits(sample_asset)
        #: what the indirect light is gathered on (``prtar.render.indirect``)
        self._indirect = (sample_asset, material)
        #: draw depth first, then shade only visible fragments (saves the overdraw's shading)
        self.depth_prepass = True
        try:
            fh = fh_texture_data(fh_table)
            self.light_upload = LightUpload(self.resources, light.sharpness_levels)
            tables = {"fh": fh, "cosine": cosine_texture_data()}
            self.objects = ObjectPass(
                self.resources,
                asset,
                material,
                tables,
                self.shading,
                self.sampling,
                len(self.light_upload.sharpness),
            )
            self.has_floor = has_floor(asset)
            self.floor = FloorPass(self.resources, asset) if self.has_floor else None
            size = (self.width, self.height)
            make = CoverageTargets if self.coverage_aa else MsaaTargets
            self.targets = make(self.resources, size, self.samples, self.sampling.occlusion_edges)
            self.refinement = None
            if self.refine > 0:
                self.refinement = RefinePass(
                    self.resources,
                    size,
                    self.targets.color_texture,
                    self.refine,
                    self.targets.depth_texture,
                )
            self.display_pass = DisplayPass(
                self.resources, self.color_texture, self.targets.ratio_texture
            )
            self.update_light(light)
        except BaseException:
            self.resources.release()
            raise
        points = self.objects.world_vertices
        #: what the depth range must enclose: the object and the floor receivers, as the
        #: vertices of their convex hull (the same extremes for every camera, far fewer
        #: points; what that saves a frame: docs/benchmarks.md, "AR loop", the depth range)
        enclosed = np.vstack([points, self.floor.points]) if self.has_floor else points
        self._depth_points = layout.hull_vertices(enclosed)
        #: what a bounded frame must enclose: the corners of the object's bounding box
        lo, hi = points.min(axis=0), points.max(axis=0)
        self._bounds = np.array([[(lo, hi)[i][0], (lo, hi)[j][1], (lo, hi)[k][2]]
                                 for i in (0, 1) for j in (0, 1) for k in (0, 1)])  # fmt: skip

    def __enter__(self) -> GLRenderer:
        return self

    def __exit__(self, *exc) -> None:
        self.release()

    @property
    def software(self) -> bool:
        """Whether the context is a CPU rasteriser (Mesa llvmpipe/softpipe), not a GPU."""
        return is_software(self.ctx)

    @property
    def color_texture(self):
        """The resolved object colour (premultiplied, linear) and α of the last frame."""
        if self.refinement is not None:
            return self.refinement.color_texture
        return self.targets.color_texture

    @property
    def object_fbo(self):
        """The framebuffer reading :attr:`color_texture` back."""
        if self.refinement is not None:
            return self.refinement.object_fbo
        return self.targets.object_fbo

    @property
    def ratio_texture(self):
        """The resolved RGB floor shadow ratio of the last frame."""
        return self.targets.ratio_texture

    def _within_budget(self, light):
        """``light`` split between the SSDF and the SH transfer for this asset
        (``prtar.render.hybrid``, as the numpy renderer does), then cut to ``max_lobes``
        (its lamps kept, the rest into its SH residual). Once per light."""
        return self._splits(light, self.cosine, self.max_lobes, self.shading.hybrid)

    def prepare_light(self, light) -> dict:
        """The CPU half of :meth:`update_light` (packing the levels, the floor receivers'
        ratio grid; no GL, any thread)."""
        light = self._within_budget(light)
        prepared = self.light_upload.prepare(light)
        if self.has_floor:
            prepared.update(self._floor_light(light))
        return prepared

    def _floor_light(self, light) -> dict:
        """The floor's ratio grid for ``light`` and, with a floor albedo, the indirect
        irradiance at every vertex (``prtar.render.indirect``: the floor's and the object's
        bounce light, and the object's light in the floor's ratio)."""
        lighting = shading.floor_lighting(self.asset, light, self.floor.world_to_local)
        asset, material = self._indirect
        sample = self._splits.sample() if self.floor_albedo is not None else None
        gi = indirect.solve(
            asset,
            light,
            material,
            self.floor_albedo,
            self.shading.bounces,
            self.cosine,
            ssdf=None if sample is None else sample.ssdf,  # the split's, made once
            lighting=lighting,
        )
        radiance = np.zeros(3) if gi.floor_radiance is None else gi.floor_radiance
        return {
            "floor_ratio": gi.floor_ratio,
            "floor_bounce": gi.vertex,
            "floor_radiance": np.asarray(radiance, np.float32),
        }

    def update_light(self, light, prepared: dict | None = None) -> None:
        """Replace the light: lobes → uniforms, prefiltered levels → a texture (cheap per frame).

        Parameters
        ----------
        light : prtar.lighting.Light
            The new light.
        prepared : dict, optional
            :meth:`prepare_light` of this light, made beforehand (e.g. on another thread).
        """
        #: the light as given (before the split), for :meth:`set_floor_albedo`
        self.light = light
        light = self._within_budget(light)
        uniforms = self.light_upload.update(light, prepared)
        floor = {}
        if self.has_floor:
            floor = prepared if prepared and "floor_ratio" in prepared else None
            floor = floor or self._floor_light(light)
        uniforms = {**uniforms, "floor_radiance": floor.get("floor_radiance", np.zeros(3))}
        self.objects.update_light(
            uniforms,
            self.light_upload.texture,
            getattr(light, "residual_sh", None),
            floor.get("floor_bounce"),
        )
        if self.has_floor:
            self.floor.update_light(light, floor["floor_ratio"])

    def set_floor_albedo(self, albedo) -> None:
        """A new floor albedo (``floor_albedo``'s forms; None or 0: the direct light alone):
        the indirect light gathered again for the current light."""
        self.floor_albedo = floor_albedo_rgb(albedo)
        self.update_light(self.light)

    # ---- frames --------------------------------------------------------------------------

    def _clip(self, camera) -> np.ndarray:
        """World → clip (4, 4) for ``camera``, near/far enclosing the object and floor."""
        world_to_camera = np.asarray(camera.world_to_camera, dtype=float)
        near, far = layout.depth_range(self._depth_points, world_to_camera)
        if hasattr(camera, "gl_projection"):
            # the Camera's documented matrices: rows in image order, pixel centres as OpenCV's
            return camera.gl_projection(near, far) @ camera.gl_view()
        return layout.opencv_to_clip(camera.K, world_to_camera, self.width, self.height, near, far)

    def draw(self, camera, bounded: bool = False, floor: bool = True):
        """Render into the targets and resolve them (no read-back).

        Parameters
        ----------
        camera : prtar.render.camera.Camera
            The view; its size must be the renderer's.
        bounded : bool
            Clear, draw and resolve only inside the projected bounds of the object (its
            targets) and of the object with the floor it can shadow (the floor's; GL scissor,
            the AR case where they cover part of the frame): ``color_texture`` is then valid
            only inside the object box, ``ratio_texture`` inside the frame box — outside them
            a consumer takes colour 0, α 0, ratio 1.
        floor : bool
            False skips the floor pass (``ratio_texture`` is then stale): for a consumer
            that looks the ratio up itself (``prtar.ar.compose.FloorLookup``).

        Returns
        -------
        (frame box, object box) or None
            Each box (x, y, w, h) framebuffer pixels (= image columns, rows), when bounded;
            else None.
        """
        if (camera.width, camera.height) != (self.width, self.height):
            raise PrtarError(
                f"camera is {camera.width}x{camera.height}, renderer {self.width}x{self.height}"
            )
        ctx, targets = self.ctx, self.targets
        clip = self._clip(camera)
        frame_box = object_box = None
        if bounded or targets.coverage is not None or self.refinement is not None:
            # only where the object can be: its projected bounding box (+ 2 px)
            object_box = layout.object_box(self._bounds, clip, self.width, self.height)
        if bounded:
            # and the part of the floor the light can shadow (map mode: measured on the ratio
            # map once per light; else the whole receiver grid)
            points = self._bounds
            if self.has_floor:
                points = np.vstack([points, self.floor.shadow_corners])
            frame_box = layout.object_box(points, clip, self.width, self.height)
            # without the floor pass nothing is drawn outside the object box
            targets.limit(frame_box if floor else object_box, object_box)
        matrix = layout.glsl_matrix(clip)
        world_to_camera = np.asarray(camera.world_to_camera, float)
        eye = -world_to_camera[:3, :3].T @ world_to_camera[:3, 3]
        ctx.disable(moderngl.BLEND | moderngl.CULL_FACE)
        ctx.enable(moderngl.DEPTH_TEST)

        if targets.coverage is not None:
            # multisampled coverage: depth + α = 1 per covered sample, a trivial shader
            targets.coverage.use()
            targets.coverage.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
            self.objects.draw_depth(matrix)
        targets.clear_shade()
        if self.depth_prepass:
            # depth only first, then shade each visible sample once (no overdraw shading)
            targets.shade.color_mask = (False, False, False, False)
            self.objects.draw_depth(matrix)
            targets.shade.color_mask = (True, True, True, True)
            ctx.depth_func = "<="
        self.objects.draw(matrix, eye)
        ctx.depth_func = "<"

        if floor:
            targets.floor.use()
            targets.floor.clear(1.0, 1.0, 1.0, 1.0)
            if self.has_floor:
                # the floor behind the object too: a silhouette pixel's ratio is the floor's own
                ctx.disable(moderngl.DEPTH_TEST)
                self.floor.draw(matrix)
                ctx.enable(moderngl.DEPTH_TEST)
        targets.resolve(object_box)
        targets.limit(None)
        if self.refinement is not None:
            self.refinement.refine(
                clip,
                object_box,
                self.objects.draw_depth,
                lambda m: self.objects.draw(m, eye, self._plain),
            )
        return None if frame_box is None else (frame_box, object_box)

    def render(self, camera) -> Frame:
        """One frame (the renderer contract, ``prtar.render.backend.Frame``): :meth:`draw`,
        then :meth:`read_frame`.

        Parameters
        ----------
        camera : prtar.render.camera.Camera
            ``K (3, 3)``, ``world_to_camera (4, 4)``, ``width``, ``height``.

        Returns
        -------
        prtar.render.backend.Frame
            color (h, w, 3) float32 linear premultiplied, alpha (h, w) float32, floor_ratio
            (h, w, 3) float32 (:meth:`read_frame`).
        """
        self.draw(camera)
        return self.read_frame()

    def read_frame(self) -> Frame:
        """The last :meth:`draw`'s targets read back: color (h, w, 3) float32 linear,
        premultiplied by alpha, alpha (h, w) float32, floor_ratio (h, w, 3) float32,
        1 = unshadowed (and where the object covers the whole pixel: no floor is seen)."""
        h, w = self.height, self.width
        rgba = np.frombuffer(self.object_fbo.read(components=4, dtype="f4"), np.float32)
        rgba = rgba.reshape(h, w, 4)
        ratio = np.frombuffer(self.targets.floor_fbo.read(components=4, dtype="f4"), np.float32)
        ratio = ratio.reshape(h, w, 4)[..., :3]
        ratio = np.where((rgba[..., 3] >= 1.0)[..., None], np.float32(1.0), ratio)
        return Frame(
            np.ascontiguousarray(rgba[..., :3]),
            np.ascontiguousarray(rgba[..., 3]),
            np.ascontiguousarray(ratio),
        )

    def display(
        self, viewport: tuple[int, int, int, int], background=(0.5, 0.5, 0.5), exposure=1.0
    ):
        """Draw the last frame's sRGB composite into the bound framebuffer (a window's).

        out = background × floor_ratio × (1 − α) + colour (premultiplied), linear, × exposure,
        then sRGB-encoded (the rule of ``prtar.render.composite``).

        Parameters
        ----------
        viewport : (4,) int
            (x, y, width, height) pixels of the target.
        background : (3,) float
            Linear RGB.
        exposure : float
            Linear scale applied before the sRGB encoding.
        """
        self.display_pass.draw(viewport, background, exposure)

    def release(self) -> None:
        """Free every GL object this renderer made (textures, buffers, programs, targets);
        the context itself stays (it may be a window's, or shared). Idempotent."""
        self.resources.release()
