"""The real-time renderer: SPEC §5 per pixel with moderngl (GLSL 3.30 core), mirroring
``prtar.render.shading`` (the definition the numpy reference renderer evaluates).

Uploads (once per asset / per light):

- SSDF PCA basis as RGBA32F cube maps (seamless), four components each (K ≤ 48 → ≤ 12 maps)
  plus the mean; per-vertex coefficients as vertex attributes, interpolated per pixel
  (perspective-correct, i.e. barycentric in 3-D, as the reference interpolates);
- light lobes as uniforms; the 7 prefiltered levels (normalised mean radiance) as one
  seam-padded 2-D array texture (``layout.level_layers``: 2 fetches per lookup, no branches);
- the f_h table and the cosine table as 2-D R32F textures (``prtar.sg.table`` layout);
- material parameters as uniforms, its textures as 2-D textures (``materials.py``);
- floor receiver coefficients as a 2-D array texture over the floor grid, the floor SSDF
  basis as cube maps; with ``floor_map`` the ratio itself is evaluated once per light on a
  map finer than the grid.

Per frame: a depth pre-pass, the object pass (linear colour; diffuse per pixel, or per vertex
by transform feedback once per light), the floor pass (shadow ratio, depth-tested against the
object), anti-aliasing (MSAA, or coverage AA: one shading per pixel + multisampled coverage),
then read back as numpy arrays: ``color (h, w, 3)`` premultiplied by ``alpha (h, w)``,
``floor_ratio (h, w)`` (1 = unshadowed, and wherever no floor is seen). ``display`` draws the
sRGB composite into a window's framebuffer instead. Rows come out in image order (row 0 at
the top, OpenCV's convention; ``Camera.gl_projection``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from prtar.errors import PrtarError
from prtar.render.gl import layout

SHADER_DIR = Path(__file__).resolve().parent / "shaders"
GL_TEXTURE_CUBE_MAP_SEAMLESS = 0x884F
#: uniform array size for light lobes (the Light contract allows ≤ 10)
MAX_LOBES = 16


def create_context(backend: str = "egl"):
    """A headless OpenGL ≥ 3.3 context (Mesa llvmpipe without a GPU); one-line error if none."""
    try:
        import moderngl
    except ImportError as exc:  # pragma: no cover - moderngl is a dependency
        raise PrtarError("the GL renderer needs moderngl: pip install moderngl") from exc
    try:
        ctx = moderngl.create_standalone_context(backend=backend, require=330)
    except Exception as exc:
        raise PrtarError(
            f"cannot create a headless OpenGL 3.3 context ({backend}): "
            f"{str(exc).splitlines()[0] if str(exc) else type(exc).__name__} "
            "(needs libEGL and Mesa: apt-get install libegl1 libgl1-mesa-dri)"
        ) from exc
    return ctx


def _source(name: str) -> str:
    return (SHADER_DIR / name).read_text()


def _assemble(body: str, defines: dict[str, object], snippets: dict[str, str]) -> str:
    header = ["#version 330 core"] + [f"#define {k} {v}" for k, v in defines.items()]
    for marker, code in snippets.items():
        body = body.replace(marker, code)
    return "\n".join(header) + "\n" + body


class GLRenderer:
    """Render an :class:`~prtar.visibility.Asset` lit by a :class:`~prtar.lighting.Light`.

    asset, light, material : the layer contracts (docs/architecture.md)
    width, height : pixels;  samples : MSAA samples (clamped to what the driver allows)
    ctx : an existing moderngl context (a window's), else a headless EGL one is made
    fh_table : the f_h table (``prtar.sg.visibility``); default: the module's standard table
    floor_map : the floor ratio is evaluated once per light on a map ``floor_map`` times finer
        than the receiver grid and looked up per pixel (0: evaluated per pixel, exactly as
        the reference; costs ~8 lobes × (Kf/4 + 2) fetches per floor pixel every frame)
    diffuse : "pixel" evaluates R_d per pixel from the interpolated normal and coefficients
        (the reference's definition); "vertex" evaluates it once per light at the vertices
        (transform feedback) and interpolates it — the fast path, ~half the pixel work
        (0.4–0.5 % mean error against the reference, docs/accuracy.md); "auto": vertex on a
        software rasteriser (llvmpipe), pixel on a GPU — what the real-time paths
        (``prtar view``, ``prtar live``) use
    antialias : with samples > 1: "msaa" (GL multisampling of everything) or "coverage"
        (shade once per pixel centre, multisample the coverage and the floor, combine as a
        one-shading-per-pixel MSAA resolve would); "auto": coverage on a software rasteriser
        (llvmpipe shades every sample under MSAA, ~4× the work), msaa on a GPU
    cosine : the diffuse cosine treatment, "sg" or "accurate" (``prtar.render.shading``;
        default ``shading.DEFAULT_COSINE``)
    """

    def __init__(
        self,
        asset,
        light,
        material,
        width: int,
        height: int,
        samples: int = 4,
        ctx=None,
        fh_table=None,
        cosine: str | None = None,
        floor_map: int = 4,
        diffuse: str = "pixel",
        antialias: str = "auto",
    ):
        if width < 1 or height < 1:
            raise PrtarError(f"image size must be positive, got {width}x{height}")
        self.ctx = ctx if ctx is not None else create_context()
        self.ctx.enable_direct(GL_TEXTURE_CUBE_MAP_SEAMLESS)
        self.width, self.height = int(width), int(height)
        self.samples = int(min(max(samples, 0), self.ctx.max_samples))
        if antialias not in ("auto", "msaa", "coverage"):
            raise PrtarError(f"antialias must be auto, msaa or coverage, got {antialias!r}")
        if antialias == "auto":
            antialias = "coverage" if self.software else "msaa"
        #: coverage AA: shade once per pixel, multisample only the coverage (and the floor)
        self.coverage_aa = antialias == "coverage" and self.samples > 1
        self.antialias = antialias if self.samples > 1 else "none"
        self.asset = asset
        #: draw depth first, then shade only visible fragments (saves the overdraw's shading)
        self.depth_prepass = True
        self.floor_map = max(int(floor_map), 0)
        if diffuse not in ("pixel", "vertex", "auto"):
            raise PrtarError(f"diffuse must be 'pixel', 'vertex' or 'auto', got {diffuse!r}")
        if diffuse == "auto":
            diffuse = "vertex" if self.software else "pixel"
        self.diffuse = diffuse
        self._textures = []
        self._level_sharpness = np.asarray(light.sharpness_levels, dtype=float)
        from prtar.render import shading

        self.cosine = shading.DEFAULT_COSINE if cosine is None else cosine
        if self.cosine not in shading.COSINE_MODES:
            raise PrtarError(f"cosine must be one of {shading.COSINE_MODES}, got {cosine!r}")
        from prtar.render.gl.fh import cosine_texture_data, fh_texture_data

        self._fh = self._upload_table(fh_texture_data(fh_table))
        self._cosine_table = self._upload_table(cosine_texture_data())
        self._build_object(asset, material)
        self._build_floor(asset)
        self._levels = None
        self.update_light(light)
        self._build_targets()

    # ---- uploads -------------------------------------------------------------------------

    def _texture(self, tex):
        self._textures.append(tex)
        return tex

    def _cube(self, rgba: np.ndarray):
        """(6, R, R, 4) or (6, R, R, 3) float → RGBA32F / RGB32F cube map, linear filtering."""
        import moderngl

        r = rgba.shape[1]
        tex = self.ctx.texture_cube(
            (r, r),
            rgba.shape[-1],
            np.ascontiguousarray(rgba, dtype=np.float32).tobytes(),
            dtype="f4",
        )
        tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
        return self._texture(tex)

    def _upload_table(self, data: dict) -> dict:
        """A lobe table (``fh.table_texture_data``) → R32F texture, width n_λ, height n_θ."""
        import moderngl

        n_theta, n_lambda = data["values"].shape
        tex = self.ctx.texture((n_lambda, n_theta), 1, data["values"].tobytes(), dtype="f4")
        tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
        tex.repeat_x = tex.repeat_y = False
        self._texture(tex)
        return dict(data, texture=tex)

    @staticmethod
    def _bind_table(program, prefix: str, table: dict, unit: int) -> None:
        if f"{prefix}_table" not in program:
            return
        table["texture"].use(unit)
        program[f"{prefix}_table"].value = unit
        program[f"{prefix}_range"].value = table["range"]
        program[f"{prefix}_shape"].value = table["shape"]

    def _build_object(self, asset, material) -> None:
        import moderngl

        from prtar.render.gl import materials as glmat
        from prtar.render.reference import asset_mesh

        coefficients = np.asarray(asset.coefficients, dtype=np.float32)
        n, k = coefficients.shape
        groups = max(1, -(-k // 4))
        if groups > 12:
            raise PrtarError(f"the GL renderer takes K ≤ 48 SSDF components, the asset has {k}")
        self._mat = glmat.prepare(material)
        snippets = layout.glsl_coefficients(groups)
        snippets["//@SSDF"] = layout.glsl_ssdf("ssdf_at", groups, "v_c")
        snippets["//@PREFILTERED"] = _source("prefiltered.glsl")
        snippets["//@MATERIAL"] = _source("material_common.glsl") + _source(self._mat["shader"])
        snippets["//@DIFFUSE"] = _source("diffuse.glsl")
        defines = {
            "MAX_LOBES": MAX_LOBES,
            "LEVELS": len(self._level_sharpness),
            "COSINE_ACCURATE": int(self.cosine == "accurate"),
            "DIFFUSE_PER_VERTEX": int(self.diffuse == "vertex"),
        }
        defines.update(self._mat["defines"])
        common = _source("common.glsl")
        vert = _assemble(_source("object.vert"), defines, snippets)
        frag = _assemble(common + _source("object.frag"), defines, snippets)
        self.object_program = self.ctx.program(vertex_shader=vert, fragment_shader=frag)
        self.transfer_program = None
        if self.diffuse == "vertex":
            tf_snippets = dict(snippets, **{"//@SSDF": layout.glsl_ssdf("ssdf_at", groups, "in_c")})
            self.transfer_program = self.ctx.program(
                vertex_shader=_assemble(common + _source("transfer.vert"), defines, tf_snippets),
                varyings=["out_transfer"],
            )

        vertices, faces, normals, uvs = asset_mesh(asset)  # world frame, as the reference
        self._world_vertices = vertices
        if uvs is None and material.needs_uv:  # as the reference refuses it, not flat
            raise PrtarError(
                f"{type(material).__name__} needs texture coordinates and the mesh has "
                "none (make some with prtar.materials.uv)"
            )
        uvs = np.zeros((n, 2)) if uvs is None else uvs
        packed = np.zeros((n, groups * 4), np.float32)
        packed[:, :k] = coefficients
        interleaved = np.hstack([vertices, normals, uvs, packed]).astype(np.float32)
        self._vbo = self.ctx.buffer(np.ascontiguousarray(interleaved).tobytes())
        faces = np.ascontiguousarray(faces, dtype=np.int32)
        self._ibo = self.ctx.buffer(faces.tobytes())
        names = ["in_position", "in_normal", "in_uv"] + [f"in_c{i}" for i in range(groups)]
        fmt = "3f 3f 2f " + " ".join(["4f"] * groups)
        self._transfer = self.ctx.buffer(reserve=n * 12)
        # skip_errors: attributes the compiler dropped (e.g. uv for an untextured material)
        self.object_vao = self.ctx.vertex_array(
            self.object_program,
            [(self._vbo, fmt, *names), (self._transfer, "3f", "in_transfer")],
            index_buffer=self._ibo,
            index_element_size=4,
            skip_errors=True,
        )
        if self.transfer_program is not None:
            self.transfer_vao = self.ctx.vertex_array(
                self.transfer_program, [(self._vbo, fmt, *names)], skip_errors=True
            )
        self._vertex_count = n
        self._depth_program = self.ctx.program(
            vertex_shader="#version 330 core\nuniform mat4 world_to_clip;\nin vec3 in_position;\n"
            "void main() { gl_Position = world_to_clip * vec4(in_position, 1.0); }",
            fragment_shader="#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }",
        )
        self._depth_vao = self.ctx.vertex_array(
            self._depth_program,
            [(self._vbo, fmt, *names)],
            index_buffer=self._ibo,
            index_element_size=4,
            skip_errors=True,
        )

        # SSDF mean and basis cube maps
        r = int(asset.resolution)
        mean = layout.cube_maps(np.asarray(asset.ssdf_mean)[None], r)[0]
        basis = layout.cube_maps(np.asarray(asset.ssdf_basis), r)
        prog = self.object_program
        self._object_units = {}
        unit = 0
        for name, rgba in [("ssdf_at_mean", mean)] + [
            (f"ssdf_at_basis{i}", basis[i]) for i in range(groups)
        ]:
            tex = self._cube(rgba)
            self._object_units[name] = (tex, unit)
            unit += 1
        self._fh_unit_object = unit
        self._cosine_unit = unit + 1
        unit += 2
        self._level_unit = unit
        unit += 1
        self._mat_units = {}
        for name, data in self._mat["textures"].items():
            h, w, c = data.shape  # row 0 = the top row (v = 0), GL's t = v (materials.texture)
            tex = self.ctx.texture(
                (w, h), c, np.ascontiguousarray(data, np.float32).tobytes(), dtype="f4"
            )
            tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
            self._texture(tex)
            self._mat_units[name] = (tex, unit)
            unit += 1
        for name, value in self._mat["uniforms"].items():
            if name not in prog:
                continue
            if isinstance(value, np.ndarray):
                prog[name].write(np.ascontiguousarray(value, np.float32).tobytes())
            else:
                prog[name].value = value

    def _build_floor(self, asset) -> None:
        """Floor receivers: coefficients as a 2-D array texture over the grid, basis cube maps,
        and either the per-pixel ratio program or the ratio map (``floor_map``)."""
        import moderngl

        self.has_floor = (
            getattr(asset, "floor_points", None) is not None
            and len(getattr(asset, "floor_points", [])) > 0
        )
        if not self.has_floor:
            return
        coefficients = np.asarray(asset.floor_coefficients, dtype=np.float32)
        p, kf = coefficients.shape
        groups = max(1, -(-kf // 4))
        if groups > 12:
            raise PrtarError(f"the GL renderer takes ≤ 48 floor SSDF components, got {kf}")
        frame = layout.floor_frame(asset.floor_points, asset.floor_shape)
        gx, gy = (int(v) for v in frame["count"])
        scale = self.floor_map
        self._map_size = (scale * (gx - 1) + 1, scale * (gy - 1) + 1) if scale else (gx, gy)
        snippets = {
            "//@FLOOR_SSDF": "vec4 "
            + ", ".join(f"fc{i}" for i in range(groups))
            + ";\n"
            + layout.glsl_ssdf("floor_ssdf_at", groups, "fc"),
            "//@FLOOR_COEFFICIENTS": " ".join(
                f"fc{i} = texture(floor_coefficients, vec3(grid, {i}.0));" for i in range(groups)
            ),
        }
        from prtar.render.shading import FLOOR_FADE

        defines = {
            "MAX_LOBES": MAX_LOBES,
            "FLOOR_MAP": int(bool(scale)),
            "FLOOR_FADE": repr(float(FLOOR_FADE)),
        }
        frag = _assemble(_source("common.glsl") + _source("floor.frag"), defines, snippets)
        if scale:
            vert = _assemble(_source("fullscreen_map.vert"), defines, {})
        else:
            vert = _assemble(_source("floor.vert"), defines, {})
        # the program that evaluates the ratio (per light in map mode, per pixel otherwise)
        self.floor_ratio_program = self.ctx.program(vertex_shader=vert, fragment_shader=frag)
        prog = self.floor_ratio_program
        corners = np.array([[0, 0], [1, 0], [0, 1], [1, 1]], np.float32)
        self._floor_vbo = self.ctx.buffer(corners.tobytes())
        if scale:
            self._ratio_vao = self.ctx.vertex_array(prog, [])
            self._ratio_map = self.ctx.texture(self._map_size, 1, dtype="f4")
            self._ratio_map.filter = (moderngl.LINEAR, moderngl.LINEAR)
            self._ratio_map.repeat_x = self._ratio_map.repeat_y = False
            self._texture(self._ratio_map)
            self._ratio_map_fbo = self.ctx.framebuffer([self._ratio_map])
            # per frame: the floor quad looks the map up
            lookup = self.ctx.program(
                vertex_shader=_assemble(_source("floor.vert"), defines, {}),
                fragment_shader=_assemble(_source("floor_lookup.frag"), defines, {}),
            )
            self.floor_program = lookup
        else:
            self.floor_program = prog
        for q in {id(prog): prog, id(self.floor_program): self.floor_program}.values():
            for name, value in (
                ("floor_origin", frame["origin"]),
                ("floor_step", frame["step"]),
                ("floor_count", (gx, gy)),
                ("map_size", self._map_size),
            ):
                if name in q:
                    q[name].value = tuple(float(v) for v in value)
        self.floor_vao = self.ctx.vertex_array(
            self.floor_program, [(self._floor_vbo, "2f", "in_corner")]
        )
        # coefficients over the grid: (groups, gy, gx, 4) → a 2-D array texture
        grid = layout.pack_rgba(coefficients.T.reshape(kf, gy, gx))
        tex = self.ctx.texture_array((gx, gy, groups), 4, grid.tobytes(), dtype="f4")
        tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
        tex.repeat_x = tex.repeat_y = False
        self._texture(tex)
        r = int(asset.resolution)
        mean = layout.cube_maps(np.asarray(asset.floor_ssdf_mean)[None], r)[0]
        basis = layout.cube_maps(np.asarray(asset.floor_ssdf_basis), r)
        self._floor_units = {"floor_coefficients": (tex, 0)}
        unit = 1
        for name, rgba in [("floor_ssdf_at_mean", mean)] + [
            (f"floor_ssdf_at_basis{i}", basis[i]) for i in range(groups)
        ]:
            self._floor_units[name] = (self._cube(rgba), unit)
            unit += 1
        self._fh_unit_floor = unit
        self._floor_points_bounds = np.asarray(asset.floor_points, dtype=float)

    def _update_ratio_map(self) -> None:
        """Map mode: evaluate the floor ratio on the map's texels (once per light)."""
        import moderngl

        self._ratio_map_fbo.use()
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
        self._bind_floor(self.floor_ratio_program)
        self._ratio_vao.render(moderngl.TRIANGLES, vertices=3)

    def _build_targets(self) -> None:
        ctx, size = self.ctx, (self.width, self.height)
        s = self.samples
        self._ms_depth = ctx.depth_renderbuffer(size, samples=s)
        if self.coverage_aa:
            # shading once per pixel centre; coverage (and the floor) multisampled
            import moderngl

            self._shade_texture = ctx.texture(size, 4, dtype="f4")
            self._shade_depth = ctx.depth_renderbuffer(size)
            self._shade_fbo = ctx.framebuffer([self._shade_texture], self._shade_depth)
            self._ms_color = ctx.renderbuffer(size, 4, samples=s, dtype="f1")
            self._cover_texture = ctx.texture(size, 4, dtype="f1")
            self._cover_fbo = ctx.framebuffer([self._cover_texture])
            for tex in (self._shade_texture, self._cover_texture):
                tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._coverage_program = ctx.program(
                vertex_shader=_assemble(_source("fullscreen.vert"), {}, {}),
                fragment_shader=_assemble(_source("coverage.frag"), {}, {}),
            )
            self._coverage_vao = ctx.vertex_array(self._coverage_program, [])
        else:
            self._ms_color = ctx.renderbuffer(size, 4, samples=s, dtype="f4")
        self._ms_object = ctx.framebuffer([self._ms_color], self._ms_depth)
        self.color_texture = ctx.texture(size, 4, dtype="f4")
        self.ratio_texture = ctx.texture(size, 4, dtype="f4")
        self._object_fbo = ctx.framebuffer([self.color_texture])
        self._floor_fbo = ctx.framebuffer([self.ratio_texture])
        # the floor pass is depth-tested against the object: samples on the object keep 1
        if self.coverage_aa:  # one floor sample per pixel centre, as the shading
            self._ms_floor = ctx.framebuffer([self.ratio_texture], self._shade_depth)
        else:
            self._ms_ratio = ctx.renderbuffer(size, 4, samples=s, dtype="f4")
            self._ms_floor = ctx.framebuffer([self._ms_ratio], self._ms_depth)
        self._ms_floor.depth_mask = False  # neither its clear nor its quad touch the depth

    # ---- light ---------------------------------------------------------------------------

    def update_light(self, light) -> None:
        """Replace the light: lobes → uniforms, prefiltered levels → cube maps (cheap per frame)."""
        lobes = light.lobes
        count = len(lobes)
        if count > MAX_LOBES:
            raise PrtarError(f"the GL renderer takes ≤ {MAX_LOBES} light lobes, got {count}")
        axes = np.zeros((MAX_LOBES, 4), np.float32)
        amps = np.zeros((MAX_LOBES, 3), np.float32)
        axes[:count, :3] = lobes.axes
        axes[:count, 3] = lobes.sharpness
        amp = np.asarray(lobes.amplitude, dtype=float)
        amps[:count] = amp if amp.ndim == 2 else amp[:, None]
        programs = [self.object_program, self.transfer_program]
        programs += [self.floor_ratio_program] if self.has_floor else []
        for prog in programs:
            if prog is None or "light_count" not in prog:
                continue
            prog["light_lobes"].write(axes.tobytes())
            prog["light_amplitude"].write(amps.tobytes())
            prog["light_count"].value = count
        levels = list(light.prefiltered_levels)
        sharpness = np.asarray(light.sharpness_levels, dtype=float)
        if sharpness.shape != self._level_sharpness.shape or not np.allclose(
            sharpness, self._level_sharpness
        ):
            raise PrtarError("light's sharpness levels differ from the renderer's; rebuild it")
        if len(levels) != len(sharpness):
            raise PrtarError(f"light has {len(levels)} prefiltered levels for {len(sharpness)}")
        stack, order, resolution = layout.level_layers(
            levels, sharpness, getattr(self, "_level_stack", None)
        )
        self._level_stack = stack
        prog = self.object_program
        if "level_log_sharpness" in prog:
            prog["level_log_sharpness"].write(np.log(sharpness[order]).astype(np.float32).tobytes())
            prog["level_resolution"].write(resolution.astype(np.float32).tobytes())
            prog["level_padded_size"].value = float(stack.shape[1])
        size = (stack.shape[2], stack.shape[1], stack.shape[0])
        if self._levels is not None and self._levels.size == size:
            self._levels.write(stack.tobytes())
        else:
            import moderngl

            if self._levels is not None:
                self._textures.remove(self._levels)
                self._levels.release()
            self._levels = self.ctx.texture_array(size, 4, stack.tobytes(), dtype="f4")
            self._levels.filter = (moderngl.LINEAR, moderngl.LINEAR)
            self._levels.repeat_x = self._levels.repeat_y = False
            self._texture(self._levels)
        if self.has_floor and self.floor_map:
            self._update_ratio_map()
        if self.transfer_program is not None:
            self._update_transfer()

    def _update_transfer(self) -> None:
        """diffuse="vertex": R_d at every vertex by transform feedback (once per light)."""
        import moderngl

        # a headless context has no default framebuffer, and a draw (even one that only
        # captures vertices) needs a complete one bound
        if not hasattr(self, "_scratch_fbo"):
            self._scratch_fbo = self.ctx.framebuffer([self.ctx.renderbuffer((1, 1))])
        self._scratch_fbo.use()
        self._bind_object(self.transfer_program)
        self.transfer_vao.transform(self._transfer, moderngl.POINTS, vertices=self._vertex_count)

    # ---- frames --------------------------------------------------------------------------

    def _matrices(self, camera) -> np.ndarray:
        points = self._world_vertices
        if self.has_floor:
            points = np.vstack([points, self._floor_points_bounds])
        world_to_camera = np.asarray(camera.world_to_camera, dtype=float)
        near, far = layout.depth_range(points, world_to_camera)
        if hasattr(camera, "gl_projection"):
            # the Camera's documented matrices: rows in image order, pixel centres as OpenCV's
            return camera.gl_projection(near, far) @ camera.gl_view()
        return layout.opencv_to_clip(camera.K, world_to_camera, self.width, self.height, near, far)

    def _bind_object(self, prog=None) -> None:
        prog = self.object_program if prog is None else prog
        for name, (tex, unit) in self._object_units.items():
            if name in prog:
                tex.use(unit)
                prog[name].value = unit
        self._bind_table(prog, "fh", self._fh, self._fh_unit_object)
        self._bind_table(prog, "cosine", self._cosine_table, self._cosine_unit)
        if "prefiltered_levels" in prog:
            self._levels.use(self._level_unit)
            prog["prefiltered_levels"].value = self._level_unit
        for name, (tex, unit) in self._mat_units.items():
            if name in prog:
                tex.use(unit)
                prog[name].value = unit

    def _bind_floor(self, prog) -> None:
        for name, (tex, unit) in self._floor_units.items():
            if name in prog:
                tex.use(unit)
                prog[name].value = unit
        self._bind_table(prog, "fh", self._fh, self._fh_unit_floor)

    def draw(self, camera) -> None:
        """Render into the multisampled targets and resolve them (no read-back)."""
        import moderngl

        if (camera.width, camera.height) != (self.width, self.height):
            raise PrtarError(
                f"camera is {camera.width}x{camera.height}, renderer {self.width}x{self.height}"
            )
        ctx = self.ctx
        clip = self._matrices(camera)
        matrix = tuple(clip.T.astype(np.float32).ravel())  # GLSL is column-major
        eye = (
            -np.asarray(camera.world_to_camera, float)[:3, :3].T
            @ np.asarray(camera.world_to_camera, float)[:3, 3]
        )
        ctx.disable(moderngl.BLEND | moderngl.CULL_FACE)
        ctx.enable(moderngl.DEPTH_TEST)

        target = self._shade_fbo if self.coverage_aa else self._ms_object
        if self.coverage_aa:
            # multisampled coverage: depth + α = 1 per covered sample, a trivial shader
            self._ms_object.use()
            self._ms_object.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
            self._depth_program["world_to_clip"].value = matrix
            self._depth_vao.render(moderngl.TRIANGLES)
        target.use()
        target.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        if self.depth_prepass:
            # depth only first, then shade each visible sample once (no overdraw shading)
            target.color_mask = (False, False, False, False)
            self._depth_program["world_to_clip"].value = matrix
            self._depth_vao.render(moderngl.TRIANGLES)
            target.color_mask = (True, True, True, True)
            ctx.depth_func = "<="
        prog = self.object_program
        prog["world_to_clip"].value = matrix
        prog["eye"].value = tuple(float(v) for v in eye)
        self._bind_object()
        self.object_vao.render(moderngl.TRIANGLES)
        ctx.depth_func = "<"

        self._ms_floor.use()
        self._ms_floor.clear(1.0, 1.0, 1.0, 1.0)
        if self.has_floor:
            self.floor_program["world_to_clip"].value = matrix
            if self.floor_map:
                self._ratio_map.use(0)
                self.floor_program["floor_ratio_map"].value = 0
            else:
                self._bind_floor(self.floor_program)
            self.floor_vao.render(moderngl.TRIANGLE_STRIP)

        if not self.coverage_aa:
            ctx.copy_framebuffer(self._floor_fbo, self._ms_floor)
        if self.coverage_aa:
            ctx.copy_framebuffer(self._cover_fbo, self._ms_object)
            self._object_fbo.use()
            self._object_fbo.clear(0.0, 0.0, 0.0, 0.0)
            ctx.disable(moderngl.DEPTH_TEST)
            self._shade_texture.use(0)
            self._cover_texture.use(1)
            self._coverage_program["shade"].value = 0
            self._coverage_program["cover"].value = 1
            # only where the object can be: its projected bounding box (+ 2 px)
            self._object_fbo.scissor = self._object_box(clip)
            self._object_fbo.use()  # (moderngl applies a framebuffer's scissor on use)
            self._coverage_vao.render(moderngl.TRIANGLES, vertices=3)
            self._object_fbo.scissor = None
            self._object_fbo.use()
        else:
            ctx.copy_framebuffer(self._object_fbo, self._ms_object)

    def _object_box(self, clip: np.ndarray) -> tuple[int, int, int, int]:
        """Framebuffer rectangle (x, y, w, h) holding the object's projection (or all)."""
        h = np.c_[self._world_vertices, np.ones(len(self._world_vertices))] @ clip.T
        if np.any(h[:, 3] <= 1e-9):
            return (0, 0, self.width, self.height)
        ndc = h[:, :2] / h[:, 3:]
        lo = np.floor((ndc.min(axis=0) + 1) / 2 * [self.width, self.height]) - 2
        hi = np.ceil((ndc.max(axis=0) + 1) / 2 * [self.width, self.height]) + 2
        lo = np.clip(lo, 0, [self.width, self.height]).astype(int)
        hi = np.clip(hi, 0, [self.width, self.height]).astype(int)
        return (int(lo[0]), int(lo[1]), int(max(hi[0] - lo[0], 0)), int(max(hi[1] - lo[1], 0)))

    def render(self, camera) -> dict[str, np.ndarray]:
        """One frame as numpy arrays (the renderer contract).

        camera : a Camera (``K (3, 3)``, ``world_to_camera (4, 4)``, ``width``, ``height``)
        returns : dict(color (h, w, 3) float32 linear, premultiplied by alpha,
                       alpha (h, w) float32, floor_ratio (h, w) float32, 1 = unshadowed)
        """
        self.draw(camera)
        h, w = self.height, self.width
        rgba = np.frombuffer(self._object_fbo.read(components=4, dtype="f4"), np.float32)
        rgba = rgba.reshape(h, w, 4)
        ratio = np.frombuffer(self._floor_fbo.read(components=4, dtype="f4"), np.float32)
        ratio = ratio.reshape(h, w, 4)[..., 0]
        return {
            "color": np.ascontiguousarray(rgba[..., :3]),
            "alpha": np.ascontiguousarray(rgba[..., 3]),
            "floor_ratio": np.ascontiguousarray(ratio),
        }

    def display(
        self, viewport: tuple[int, int, int, int], background=(0.5, 0.5, 0.5), exposure=1.0
    ):
        """Draw the last frame's sRGB composite into the bound framebuffer (a window's).

        out = background × floor_ratio × (1 − α) + colour (premultiplied), linear, × exposure,
        then sRGB-encoded (the rule of ``prtar.render.composite``).
        viewport : (x, y, width, height) pixels of the target;  background : linear RGB
        """
        import moderngl

        if not hasattr(self, "_display_program"):
            self._display_program = self.ctx.program(
                vertex_shader=_assemble(_source("fullscreen.vert"), {}, {}),
                fragment_shader=_assemble(_source("display.frag"), {}, {}),
            )
            self._display_vao = self.ctx.vertex_array(self._display_program, [])
        prog = self._display_program
        self.ctx.viewport = viewport
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
        self.color_texture.use(0)
        self.ratio_texture.use(1)
        prog["color_alpha"].value = 0
        prog["floor_ratio"].value = 1
        prog["background"].value = tuple(float(v) for v in background)
        prog["exposure"].value = float(exposure)
        self._display_vao.render(moderngl.TRIANGLES, vertices=3)

    @property
    def software(self) -> bool:
        """Whether the context is a CPU rasteriser (Mesa llvmpipe/softpipe), not a GPU."""
        name = self.ctx.info.get("GL_RENDERER", "").lower()
        return any(k in name for k in ("llvmpipe", "softpipe", "swrast", "software"))

    def release(self) -> None:
        """Free every GL object this renderer made (textures, buffers, programs, targets);
        the context itself stays (it may be a window's, or shared)."""
        for tex in self._textures:
            tex.release()
        self._textures = []
        for name, value in list(vars(self).items()):
            if name != "ctx" and type(value).__module__.startswith("moderngl"):
                value.release()
                setattr(self, name, None)
